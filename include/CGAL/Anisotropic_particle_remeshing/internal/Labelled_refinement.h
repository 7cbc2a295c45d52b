// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LABELLED_REFINEMENT_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LABELLED_REFINEMENT_H

#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/assertions.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Discrete restricted anisotropic Voronoi diagram (RVD_DUAL_NOTES.md, section 2,
// "labelled refinement"): the input faces are refined by metric longest-edge bisection
// (new points are edge midpoints, so the geometry never changes), and every small face
// is labelled with its nearest particle in the Du-Wang distance (Eq. 4, metric at the
// point being classified) by a front propagation from the particles' own faces.

/// runs `body(i)` for `i` in `[0, n)`, in parallel with TBB when `ConcurrencyTag` is
/// `Parallel_tag`; `body` must only write to slots owned by `i`, so that the result does
/// not depend on the number of threads.
template <class ConcurrencyTag, class Body>
void rvd_parallel_for(std::size_t n, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && n > 256)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                      [&](const tbb::blocked_range<std::size_t>& r)
                      { for(std::size_t i = r.begin(); i != r.end(); ++i) body(i); });
    return;
  }
#else
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
  for(std::size_t i = 0; i < n; ++i)
    body(i);
}

/// The classification metric of a face: the tangent part of `M` plus `lambda_max n n^T`,
/// so that a point across a thin part (far along the normal) is never close
/// (PROTOTYPE_LESSONS.md, lesson 1).
inline Matrix3 guarded_metric(const Matrix3& M, const Vector3& n)
{
  const Matrix3 T = restrict_to_tangent(M, n);
  const double lmax = tangent_eigenvalues(T).second;
  return T + std::max(lmax, 0.0) * n * n.transpose();
}

/// Topology of a closed or bordered triangulated surface, per connected component.
struct Surface_topology
{
  std::vector<long> euler;           // V - E + F of each component
  std::vector<int> boundary_loops;   // number of boundary cycles of each component
  std::size_t number_of_components() const { return euler.size(); }
};

/// A refined copy of the input surface with one label (a particle) per small face.
/// Triangles are stored as three vertex indices (counterclockwise for the input
/// orientation) and three packed neighbours `3 * triangle + edge` (`-1` on the border);
/// edge `k` of a triangle joins its corners `k` and `k+1`.
template <class SurfaceTraits, class MetricField, class ConcurrencyTag>
class Labelled_refinement
{
public:
  typedef typename SurfaceTraits::Point_3 Point_3;
  typedef typename SurfaceTraits::Location Location;
  typedef typename SurfaceTraits::face_descriptor face_descriptor;
  typedef std::array<int, 3> Triple;

  Labelled_refinement(const SurfaceTraits& surface, const MetricField& metric)
    : m_surface(surface), m_metric(metric)
  {}

  // ---------------------------------------------------------------- access
  const SurfaceTraits& surface() const { return m_surface; }
  std::size_t number_of_triangles() const { return m_tv.size(); }
  std::size_t number_of_vertices() const { return m_points.size(); }
  std::size_t number_of_sites() const { return m_site.size(); }
  const Triple& triangle(int t) const { return m_tv[t]; }
  int neighbor(int t, int k) const { return m_tn[t][k]; }   // packed, -1 on the border
  int parent(int t) const { return m_parent[t]; }           // input face index
  const Vector3& vertex(int v) const { return m_points[v]; }
  const Vector3& centroid(int t) const { return m_centroid[t]; }
  const Vector3& face_normal(int t) const { return m_surface.face_normal(m_parent[t]); }
  int label(int t) const { return m_label[t]; }
  double label_distance(int t) const { return m_dist[t]; }
  const std::vector<int>& labels() const { return m_label; }
  const Vector3& site(int s) const { return m_site[s]; }
  const Vector3& site_normal(int s) const { return m_site_normal[s]; }
  const Matrix3& site_metric(int s) const { return m_site_metric[s]; }
  const Location& site_location(int s) const { return m_site_location[s]; }
  int site_face(int s) const { return m_site_face[s]; }
  bool holds_a_site(int t) const { return m_face_site[t] >= 0; }
  const Surface_topology& input_topology() const { return m_input_topology; }
  /// the input connected component of input face `f`
  int input_component(int f) const { return m_input_component[f]; }

  static Point_3 to_point(const Vector3& p) { return Point_3(p.x(), p.y(), p.z()); }
  static Vector3 to_eigen(const Point_3& p)
  { return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }

  // ------------------------------------------------------- level 0 (the input)
  /// copies the input mesh; fails on an empty or non-manifold input
  bool build(std::string& failure)
  {
    const auto& tm = m_surface.mesh();
    const std::size_t nf = m_surface.number_of_faces();
    if(nf == 0) { failure = "the input surface has no face"; return false; }
    auto vimap = CGAL::get_initialized_vertex_index_map(tm);
    m_points.assign(num_vertices(tm), Vector3::Zero());
    for(auto v : vertices(tm))
      m_points[get(vimap, v)] = to_eigen(get(m_surface.vertex_point_map(), v));
    m_tv.resize(nf); m_tn.resize(nf); m_parent.resize(nf);
    rvd_parallel_for<ConcurrencyTag>(nf, [&](std::size_t i) {
      const face_descriptor f = m_surface.face(i);
      auto h = halfedge(f, tm);
      m_parent[i] = int(i);
      for(int k = 0; k < 3; ++k, h = next(h, tm))
      {
        m_tv[i][k] = int(get(vimap, source(h, tm)));
        m_tn[i][k] = -1;
        const auto o = opposite(h, tm);
        if(is_border(o, tm)) continue;
        const auto g = face(o, tm);
        const int j = int(m_surface.face_index(g));
        auto hg = halfedge(g, tm);
        for(int kg = 0; kg < 3; ++kg, hg = next(hg, tm))
          if(hg == o) { m_tn[i][k] = 3 * j + kg; break; }
      }
    });
    if(!check_input_manifold(failure)) return false;
    compute_vertex_metrics();
    compute_input_topology();
    return true;
  }

  /// |Omega bar|: the area of the surface in the metric (Eq. 26)
  double metric_area() const
  {
    std::vector<double> a(m_tv.size());
    rvd_parallel_for<ConcurrencyTag>(m_tv.size(), [&](std::size_t t) {
      const Triple& v = m_tv[t];
      const Vector3& n = face_normal(int(t));
      const Matrix3 M = restrict_to_tangent((m_vmetric[v[0]] + m_vmetric[v[1]] + m_vmetric[v[2]]) / 3.0, n);
      const double area = 0.5 * (m_points[v[1]] - m_points[v[0]]).cross(m_points[v[2]] - m_points[v[0]]).norm();
      a[t] = std::sqrt(std::max(0.0, tangent_determinant(M))) * area;
    });
    double s = 0.0;
    for(double x : a) s += x;   // fixed order: deterministic
    return s;
  }

  // ------------------------------------------------------------ refinement
  /// squared metric length of the edge (a, b), with the mean of the two vertex metrics;
  /// symmetric bit for bit, so that both sides of an edge agree (LEPP terminates)
  double edge_length2(int a, int b) const
  {
    if(a > b) std::swap(a, b);
    const Vector3 e = m_points[b] - m_points[a];
    return 0.5 * (e.dot(m_vmetric[a] * e) + e.dot(m_vmetric[b] * e));
  }

  double longest_edge_length2(int t) const
  {
    const Triple& v = m_tv[t];
    return std::max({edge_length2(v[0], v[1]), edge_length2(v[1], v[2]), edge_length2(v[2], v[0])});
  }

  /// bisects (longest-edge propagation path, Rivara) every triangle whose longest metric
  /// edge exceeds `h`; returns false if `max_triangles` would be exceeded
  bool refine_to(double h, std::size_t max_triangles)
  {
    const double h2 = h * h;
    std::vector<char> big(m_tv.size());
    rvd_parallel_for<ConcurrencyTag>(m_tv.size(), [&](std::size_t t) {
      big[t] = longest_edge_length2(int(t)) > h2; });
    std::vector<int> work;
    for(std::size_t t = 0; t < big.size(); ++t) if(big[t]) work.push_back(int(t));
    return refine_list(work, h2, max_triangles);
  }

  /// bisects each triangle of `list` once, then every triangle created on the way whose
  /// longest metric edge exceeds that of the triangle it came from halved
  bool split_each(const std::vector<int>& list, std::size_t max_triangles)
  {
    for(int t : list)
    {
      if(m_tv.size() + 4 > max_triangles) return false;
      lepp_bisect(t);
    }
    return true;
  }

  /// triangles modified or created by splits since the last call
  std::vector<int> take_touched()
  {
    std::vector<int> r;
    r.swap(m_touched);
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  }

  // ----------------------------------------------------------------- sites
  /// registers the particles (triangle = the input face of their location); call it on
  /// the unrefined copy (right after `build()`): splits then keep track of the particles
  void set_sites(const std::vector<Point_3>& sites, const std::vector<Location>& locations)
  {
    CGAL_precondition(m_tv.size() == m_surface.number_of_faces());
    m_face_site.assign(m_tv.size(), -1);
    m_site_next.clear();
    m_site.clear(); m_site_normal.clear(); m_site_metric.clear(); m_site_face.clear(); m_site_location.clear();
    for(std::size_t s = 0; s < sites.size(); ++s)
      add_site(to_eigen(sites[s]), locations[s], int(m_surface.face_index(locations[s].first)));
  }

  /// splits triangles holding two particles or more (LEPP) until none does
  bool separate_sites(std::size_t max_triangles, std::string& failure)
  {
    for(int round = 0; ; ++round)
    {
      std::vector<int> shared;
      for(std::size_t t = 0; t < m_face_site.size(); ++t)
        if(m_face_site[t] >= 0 && m_site_next[m_face_site[t]] >= 0) shared.push_back(int(t));
      if(shared.empty()) return true;
      if(round > 200 || m_tv.size() + 4 * shared.size() > max_triangles)
      {
        const int s = m_face_site[shared.front()];
        failure = "particles " + std::to_string(s) + " and " + std::to_string(m_site_next[s])
                  + " coincide (they cannot be separated by refinement)";
        return false;
      }
      for(int t : shared)
        if(m_face_site[t] >= 0 && m_site_next[m_face_site[t]] >= 0)
          lepp_bisect(t);
    }
  }

  /// the Du-Wang distance (Eq. 4) from the centroid of `t` to site `s`, with the guarded
  /// metric of `t`; +infinity when the site faces the other way (n_s . n <= 0)
  double distance(int t, int s) const
  {
    if(!(m_site_normal[s].dot(face_normal(t)) > 0.0))
      return std::numeric_limits<double>::infinity();
    const Vector3 d = m_centroid[t] - m_site[s];
    return d.dot(m_gmetric[t] * d);
  }

  /// centroids and classification metrics of all triangles (parallel)
  void compute_classification_data()
  {
    m_centroid.resize(m_tv.size());
    m_gmetric.resize(m_tv.size());
    rvd_parallel_for<ConcurrencyTag>(m_tv.size(), [&](std::size_t t) { compute_data(int(t)); });
    m_data_ready = true;
  }

  // -------------------------------------------------------------- labelling
  /// labels every triangle by front propagation from the sites' own triangles
  void label_all()
  {
    m_label.assign(m_tv.size(), -1);
    m_dist.assign(m_tv.size(), std::numeric_limits<double>::infinity());
    std::vector<int> frontier;
    for(std::size_t s = 0; s < m_site.size(); ++s)
    {
      const int t = m_site_face[s];
      m_label[t] = int(s);
      m_dist[t] = distance(t, int(s));
      frontier.push_back(t);
    }
    m_labels_ready = true;
    fill(frontier);
  }

  /// the nearest site of `t` by exhaustive search (reference for tests; ties: smaller index)
  int nearest_site_brute_force(int t) const
  {
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for(std::size_t s = 0; s < m_site.size(); ++s)
    {
      const double d = distance(t, int(s));
      if(d < bd) { bd = d; best = int(s); }
    }
    return best;
  }

  /// relabels the triangles of `dirty` (site triangles keep their site) from their
  /// labelled surroundings, keeping every region connected
  void relabel(const std::vector<int>& dirty)
  {
    std::vector<int> lost;
    for(int t : dirty)
    {
      if(m_face_site[t] >= 0) continue;
      if(m_label[t] >= 0) lost.push_back(m_label[t]);
      m_label[t] = -1;
      m_dist[t] = std::numeric_limits<double>::infinity();
    }
    drop_orphans_and_fill(lost);
  }

  /// appends a site at the centroid of triangle `t` and gives it the triangles it is
  /// closer to than their current site (front propagation from `t`); returns its index
  int insert_site_at(int t)
  {
    const Vector3 c = m_centroid[t];
    const Location loc = m_surface.locate_in_face(to_point(c), m_surface.face(m_parent[t]));
    const int s = add_site(c, loc, t);
    std::vector<int> lost;
    steal(s, lost);
    drop_orphans_and_fill(lost);
    return s;
  }

  /// the same for several triangles at once (in the given order)
  std::vector<int> insert_sites_at(const std::vector<int>& faces)
  {
    std::vector<int> lost, added;
    for(int t : faces)
    {
      if(m_face_site[t] >= 0) continue;
      const Vector3 c = m_centroid[t];
      const Location loc = m_surface.locate_in_face(to_point(c), m_surface.face(m_parent[t]));
      const int s = add_site(c, loc, t);
      steal(s, lost);
      added.push_back(s);
    }
    drop_orphans_and_fill(lost);
    return added;
  }

  /// the first unlabelled triangle (in a component without site), or -1
  int first_unlabelled() const
  {
    for(std::size_t t = 0; t < m_label.size(); ++t)
      if(m_label[t] < 0) return int(t);
    return -1;
  }

private:
  // ------------------------------------------------------------ level 0 helpers
  bool check_input_manifold(std::string& failure) const
  {
    for(std::size_t t = 0; t < m_tv.size(); ++t)
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[t][k];
        if(nb >= 0 && m_tn[nb / 3][nb % 3] != int(3 * t + k))
        { failure = "the input mesh is not a consistent manifold triangle mesh"; return false; }
      }
    // vertex manifoldness: the corners around each vertex form one fan
    std::vector<int> corner(m_points.size(), -1), valence(m_points.size(), 0);
    for(std::size_t t = 0; t < m_tv.size(); ++t)
      for(int k = 0; k < 3; ++k)
      {
        ++valence[m_tv[t][k]];
        if(corner[m_tv[t][k]] < 0) corner[m_tv[t][k]] = int(3 * t + k);
      }
    for(std::size_t v = 0; v < m_points.size(); ++v)
    {
      if(corner[v] < 0) continue;
      int n = 0;
      visit_star(corner[v], [&](int) { ++n; });
      if(n != valence[v])
      { failure = "the input mesh has a non-manifold vertex"; return false; }
    }
    return true;
  }

public:
  /// calls `f(corner)` for the corners (packed `3 t + k`) around the vertex of `corner`,
  /// counterclockwise, starting at the clockwise-most one for a border vertex;
  /// returns true if the vertex is on the border
  template <class F>
  bool visit_star(int corner, const F& f) const
  {
    // rotate clockwise to the first corner of an open fan (or back to the start)
    int c = corner;
    bool border = false;
    for(std::size_t guard = 0; guard < m_tv.size() + 1; ++guard)
    {
      const int nb = m_tn[c / 3][c % 3];             // across edge (v, v+1): clockwise
      if(nb < 0) { border = true; break; }
      const int cc = 3 * (nb / 3) + (nb % 3 + 1) % 3;
      if(cc == corner) break;
      c = cc;
    }
    const int start = c;
    for(std::size_t guard = 0; guard < m_tv.size() + 1; ++guard)
    {
      f(c);
      const int nb = m_tn[c / 3][(c % 3 + 2) % 3];   // across edge (v-1, v): counterclockwise
      if(nb < 0) break;
      c = nb;                                          // the edge starts at v in the neighbour
      if(c == start) break;
    }
    return border;
  }

private:
  void compute_vertex_metrics()
  {
    std::vector<int> corner(m_points.size(), -1);
    for(std::size_t t = 0; t < m_tv.size(); ++t)
      for(int k = 0; k < 3; ++k)
        if(corner[m_tv[t][k]] < 0) corner[m_tv[t][k]] = int(3 * t + k);
    m_vmetric.assign(m_points.size(), Matrix3::Zero());
    rvd_parallel_for<ConcurrencyTag>(m_points.size(), [&](std::size_t v) {
      if(corner[v] < 0) return;
      typename Location::second_type b = {{0.0, 0.0, 0.0}};
      b[corner[v] % 3] = 1.0;
      const Location loc(m_surface.face(corner[v] / 3), b);
      m_vmetric[v] = Matrix3(m_metric(loc, to_point(m_points[v])));
    });
  }

  void compute_input_topology()
  {
    const std::size_t nf = m_tv.size();
    m_input_component.assign(nf, -1);
    int nc = 0;
    std::vector<int> stack;
    for(std::size_t f0 = 0; f0 < nf; ++f0)
    {
      if(m_input_component[f0] >= 0) continue;
      m_input_component[f0] = nc;
      stack.assign(1, int(f0));
      while(!stack.empty())
      {
        const int f = stack.back(); stack.pop_back();
        for(int k = 0; k < 3; ++k)
        {
          const int nb = m_tn[f][k];
          if(nb >= 0 && m_input_component[nb / 3] < 0) { m_input_component[nb / 3] = nc; stack.push_back(nb / 3); }
        }
      }
      ++nc;
    }
    m_input_topology.euler.assign(nc, 0);
    m_input_topology.boundary_loops.assign(nc, 0);
    std::vector<long> half(nc, 0);   // 3F + (border edges) = 2E
    std::vector<int> vcomp(m_points.size(), -1);
    std::vector<int> bnext(m_points.size(), -1);
    for(std::size_t f = 0; f < nf; ++f)
    {
      const int c = m_input_component[f];
      m_input_topology.euler[c] += 1;          // + F
      for(int k = 0; k < 3; ++k)
      {
        const int v = m_tv[f][k];
        if(vcomp[v] < 0) { vcomp[v] = c; m_input_topology.euler[c] += 1; }   // + V
        half[c] += m_tn[f][k] < 0 ? 2 : 1;
        if(m_tn[f][k] < 0) bnext[v] = m_tv[f][(k + 1) % 3];
      }
    }
    for(int c = 0; c < nc; ++c) m_input_topology.euler[c] -= half[c] / 2;    // - E
    std::vector<char> seen(m_points.size(), 0);
    for(std::size_t v = 0; v < m_points.size(); ++v)
    {
      if(bnext[v] < 0 || seen[v]) continue;
      ++m_input_topology.boundary_loops[vcomp[v]];
      for(int w = int(v); !seen[w]; w = bnext[w]) seen[w] = 1;
    }
  }

  // --------------------------------------------------------------- splitting
  struct Edge_key
  {
    double len2; int lo, hi;
    bool operator<(const Edge_key& o) const
    { return len2 < o.len2 || (len2 == o.len2 && (lo < o.lo || (lo == o.lo && hi < o.hi))); }
  };

  Edge_key edge_key(int t, int k) const
  {
    const int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3];
    return Edge_key{edge_length2(a, b), std::min(a, b), std::max(a, b)};
  }

  // the longest edge under a strict total order, the same seen from both sides
  int longest_edge(int t) const
  {
    int best = 0;
    Edge_key kb = edge_key(t, 0);
    for(int k = 1; k < 3; ++k)
    {
      const Edge_key kk = edge_key(t, k);
      if(kb < kk) { kb = kk; best = k; }
    }
    return best;
  }

  bool refine_list(std::vector<int> work, double h2, std::size_t max_triangles)
  {
    for(std::size_t i = 0; i < work.size(); ++i)
    {
      const int t = work[i];
      while(longest_edge_length2(t) > h2)
      {
        if(m_tv.size() + 4 > max_triangles) return false;
        const std::size_t before = m_tv.size();
        lepp_bisect(t);
        for(std::size_t u = before; u < m_tv.size(); ++u)
          if(longest_edge_length2(int(u)) > h2) work.push_back(int(u));
      }
    }
    return true;
  }

  // bisects `t0` once along its longest-edge propagation path
  void lepp_bisect(int t0)
  {
    std::vector<int> stack(1, t0);
    while(!stack.empty())
    {
      const int t = stack.back();
      const int k = longest_edge(t);
      const int nb = m_tn[t][k];
      if(nb < 0) { split(t, k, -1, -1); stack.pop_back(); continue; }
      const int u = nb / 3, ku = nb % 3;
      if(longest_edge(u) == ku) { split(t, k, u, ku); stack.pop_back(); continue; }
      stack.push_back(u);
    }
  }

  void link(int t, int k, int packed)
  {
    m_tn[t][k] = packed;
    if(packed >= 0) m_tn[packed / 3][packed % 3] = 3 * t + k;
  }

  int new_vertex(int a, int b, int parent_face)
  {
    const Vector3 p = 0.5 * (m_points[a] + m_points[b]);
    m_points.push_back(p);
    const Location loc = m_surface.locate_in_face(to_point(p), m_surface.face(parent_face));
    m_vmetric.push_back(Matrix3(m_metric(loc, to_point(p))));
    return int(m_points.size()) - 1;
  }

  int new_triangle(int parent_face)
  {
    m_tv.push_back(Triple{{-1, -1, -1}});
    m_tn.push_back(Triple{{-1, -1, -1}});
    m_parent.push_back(parent_face);
    if(!m_face_site.empty()) m_face_site.push_back(-1);
    if(m_data_ready) { m_centroid.push_back(Vector3::Zero()); m_gmetric.push_back(Matrix3::Zero()); }
    if(m_labels_ready) { m_label.push_back(-1); m_dist.push_back(std::numeric_limits<double>::infinity()); }
    return int(m_tv.size()) - 1;
  }

  // splits edge k of t (and edge ku of its neighbour u, if any) at its midpoint m:
  // t = (a,b,c) -> t = (a,m,c), t2 = (m,b,c); u = (b,a,d) -> u = (b,m,d), u2 = (m,a,d)
  void split(int t, int k, int u, int ku)
  {
    const int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3], c = m_tv[t][(k + 2) % 3];
    const int n1 = m_tn[t][(k + 1) % 3], n2 = m_tn[t][(k + 2) % 3];
    const int m = new_vertex(a, b, m_parent[t]);
    const int t2 = new_triangle(m_parent[t]);
    m_tv[t] = Triple{{a, m, c}};
    m_tv[t2] = Triple{{m, b, c}};
    link(t, 1, 3 * t2 + 2);
    link(t, 2, n2);
    link(t2, 1, n1);
    if(u >= 0)
    {
      const int d = m_tv[u][(ku + 2) % 3];
      const int m1 = m_tn[u][(ku + 1) % 3], m2 = m_tn[u][(ku + 2) % 3];
      const int u2 = new_triangle(m_parent[u]);
      m_tv[u] = Triple{{b, m, d}};
      m_tv[u2] = Triple{{m, a, d}};
      link(u, 1, 3 * u2 + 2);
      link(u, 2, m2);
      link(u2, 1, m1);
      link(t, 0, 3 * u2 + 0);
      link(t2, 0, 3 * u + 0);
      after_split(u, u2);
    }
    else
    {
      m_tn[t][0] = -1;
      m_tn[t2][0] = -1;
    }
    after_split(t, t2);
  }

  // keeps sites, classification data and labels up to date after t was split into (t, t2)
  void after_split(int t, int t2)
  {
    m_touched.push_back(t);
    m_touched.push_back(t2);
    if(!m_face_site.empty())
    {
      int s = m_face_site[t];
      m_face_site[t] = -1;
      while(s >= 0)
      {
        const int next = m_site_next[s];
        push_site(s, in_triangle(t, m_site[s]) ? t : t2);
        s = next;
      }
    }
    if(m_data_ready) { compute_data(t); compute_data(t2); }
    if(m_labels_ready)
    {
      m_label[t2] = m_label[t];
      if(m_label[t] >= 0) { m_dist[t] = distance(t, m_label[t]); m_dist[t2] = distance(t2, m_label[t2]); }
    }
  }

  // true if p is on the inner side of edge (1, 2) of t = (a, m, c), i.e. in t rather than t2
  bool in_triangle(int t, const Vector3& p) const
  {
    const Vector3& m = m_points[m_tv[t][1]];
    const Vector3& c = m_points[m_tv[t][2]];
    return (c - m).cross(p - m).dot(face_normal(t)) >= 0.0;
  }

  void compute_data(int t)
  {
    const Triple& v = m_tv[t];
    const Vector3 c = (m_points[v[0]] + m_points[v[1]] + m_points[v[2]]) / 3.0;
    const Location loc = m_surface.locate_in_face(to_point(c), m_surface.face(m_parent[t]));
    m_centroid[t] = c;
    m_gmetric[t] = guarded_metric(Matrix3(m_metric(loc, to_point(c))), face_normal(t));
  }

  int add_site(const Vector3& p, const Location& loc, int t)
  {
    const int s = int(m_site.size());
    m_site.push_back(p);
    m_site_location.push_back(loc);
    const Vector3 n = m_surface.normal(loc);
    m_site_normal.push_back(n);
    m_site_metric.push_back(guarded_metric(Matrix3(m_metric(loc, to_point(p))), n));
    m_site_face.push_back(-1);
    m_site_next.push_back(-1);
    if(m_face_site.empty()) m_face_site.assign(m_tv.size(), -1);
    push_site(s, t);
    return s;
  }

  void push_site(int s, int t)
  {
    m_site_face[s] = t;
    m_site_next[s] = m_face_site[t];
    m_face_site[t] = s;
  }

  // ------------------------------------------------------- front propagation
  struct Item
  {
    double d; int t; int s;
    bool operator>(const Item& o) const
    { return d > o.d || (d == o.d && (t > o.t || (t == o.t && s > o.s))); }
  };
  typedef std::priority_queue<Item, std::vector<Item>, std::greater<Item> > Heap;

  // Dijkstra-like growth into the unlabelled triangles from the labelled ones of
  // `frontier`: a triangle is finalized with the best offer of a finalized neighbour,
  // so each region stays connected to its site.
  void fill(const std::vector<int>& frontier)
  {
    m_tent_d.resize(m_tv.size(), 0.0);
    m_tent_s.resize(m_tv.size(), -1);
    std::vector<int> touched;
    Heap heap;
    auto offer = [&](int from) {
      const int s = m_label[from];
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[from][k];
        if(nb < 0) continue;
        const int g = nb / 3;
        if(m_label[g] >= 0) continue;
        const double d = distance(g, s);
        if(m_tent_s[g] < 0 || d < m_tent_d[g] || (d == m_tent_d[g] && s < m_tent_s[g]))
        {
          if(m_tent_s[g] < 0) touched.push_back(g);
          m_tent_d[g] = d; m_tent_s[g] = s;
          heap.push(Item{d, g, s});
        }
      }
    };
    for(int f : frontier) if(m_label[f] >= 0) offer(f);
    while(!heap.empty())
    {
      const Item it = heap.top(); heap.pop();
      if(m_label[it.t] >= 0 || m_tent_s[it.t] != it.s || !(m_tent_d[it.t] == it.d || std::isinf(it.d)))
        continue;
      m_label[it.t] = it.s;
      m_dist[it.t] = it.d;
      offer(it.t);
    }
    for(int g : touched) m_tent_s[g] = -1;
  }

  // site s grows from its triangle into the triangles closer to it than to their site
  void steal(int s, std::vector<int>& lost)
  {
    const int t0 = m_site_face[s];
    Heap heap;
    auto take = [&](int t, double d) {
      if(m_label[t] >= 0) lost.push_back(m_label[t]);
      m_label[t] = s;
      m_dist[t] = d;
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[t][k];
        if(nb < 0 || m_face_site[nb / 3] >= 0 || m_label[nb / 3] == s) continue;
        const double dg = distance(nb / 3, s);
        if(dg < m_dist[nb / 3]) heap.push(Item{dg, nb / 3, s});
      }
    };
    take(t0, distance(t0, s));
    while(!heap.empty())
    {
      const Item it = heap.top(); heap.pop();
      if(m_label[it.t] == s || !(it.d < m_dist[it.t])) continue;
      take(it.t, it.d);
    }
  }

  // regions that lost triangles may have split: the pieces not connected to their site
  // are unlabelled and filled again from their surroundings
  void drop_orphans_and_fill(std::vector<int> lost)
  {
    std::sort(lost.begin(), lost.end());
    lost.erase(std::unique(lost.begin(), lost.end()), lost.end());
    lost.erase(std::remove(lost.begin(), lost.end(), -1), lost.end());
    std::vector<char> affected(m_site.size(), 0), reached(m_tv.size(), 0);
    std::vector<int> stack;
    for(int l : lost)
    {
      affected[l] = 1;
      const int t0 = m_site_face[l];
      reached[t0] = 1;
      stack.assign(1, t0);
      while(!stack.empty())
      {
        const int t = stack.back(); stack.pop_back();
        for(int k = 0; k < 3; ++k)
        {
          const int nb = m_tn[t][k];
          if(nb >= 0 && !reached[nb / 3] && m_label[nb / 3] == l) { reached[nb / 3] = 1; stack.push_back(nb / 3); }
        }
      }
    }
    std::vector<int> frontier;
    for(std::size_t t = 0; t < m_tv.size(); ++t)
    {
      const int l = m_label[t];
      if(l >= 0 && affected[l] && !reached[t]) { m_label[t] = -1; m_dist[t] = std::numeric_limits<double>::infinity(); }
    }
    for(std::size_t t = 0; t < m_tv.size(); ++t)
    {
      if(m_label[t] < 0) continue;
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[t][k];
        if(nb >= 0 && m_label[nb / 3] < 0) { frontier.push_back(int(t)); break; }
      }
    }
    fill(frontier);
  }

  const SurfaceTraits& m_surface;
  const MetricField& m_metric;
  // refined mesh
  std::vector<Vector3> m_points;
  std::vector<Matrix3> m_vmetric;          // metric at the vertices (edge lengths)
  std::vector<Triple> m_tv, m_tn;
  std::vector<int> m_parent;
  std::vector<Vector3> m_centroid;
  std::vector<Matrix3> m_gmetric;          // guarded classification metric at the centroid
  bool m_data_ready = false;
  std::vector<int> m_touched;
  // input topology
  std::vector<int> m_input_component;
  Surface_topology m_input_topology;
  // sites
  std::vector<Vector3> m_site, m_site_normal;
  std::vector<Matrix3> m_site_metric;
  std::vector<Location> m_site_location;
  std::vector<int> m_site_face, m_site_next, m_face_site;   // per-triangle lists of sites
  // labels
  std::vector<int> m_label;
  std::vector<double> m_dist;
  bool m_labels_ready = false;
  std::vector<double> m_tent_d;
  std::vector<int> m_tent_s;
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LABELLED_REFINEMENT_H
