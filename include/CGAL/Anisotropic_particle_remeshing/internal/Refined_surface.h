// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_REFINED_SURFACE_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_REFINED_SURFACE_H

#include <CGAL/use.h>   // before parallel.h, which uses CGAL_USE without including it
#include <CGAL/Anisotropic_particle_remeshing/internal/metric_field_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Surface_features.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/assertions.h>
#include <CGAL/tags.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The refined surface of the labelled refinement (RVD_DUAL_NOTES.md, section 2): a copy of
// the input mesh whose faces are bisected along their longest metric edge (Rivara's
// longest-edge propagation path; new points are edge midpoints, so the geometry never
// changes), with the particles tracked through the splits, and per small face what the
// classification by the Du-Wang distance (Eq. 4, metric at the point being classified)
// needs.  The labelling itself is in Labelled_refinement.h.

/// The classification metric of a face: the tangent part `P M P` of `M` plus
/// `lambda_max n n^T`, so that a point across a thin part (far along the normal) is never
/// close (PROTOTYPE_LESSONS.md, lesson 1).  For a symmetric `M` and a unit `n`,
/// P M P = M - n v^T - v n^T + (n.v) n n^T with v = M n (no matrix product).
inline Matrix3 guarded_metric(const Matrix3& M, const Vector3& n)
{
  const Vector3 v = M * n;
  const Matrix3 T = M - n * v.transpose() - v * n.transpose() + n.dot(v) * n * n.transpose();
  const double tr = T.trace(), det = tangent_determinant(T);
  const double lmax = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  return T + std::max(lmax, 0.0) * n * n.transpose();
}

/// determinant of the restriction of the symmetric `M` to the plane orthogonal to the
/// unit `n`: n^T adj(M) n
inline double plane_determinant(const Matrix3& M, const Vector3& n)
{
  const double a00 = M(1,1) * M(2,2) - M(1,2) * M(1,2), a11 = M(0,0) * M(2,2) - M(0,2) * M(0,2),
               a22 = M(0,0) * M(1,1) - M(0,1) * M(0,1), a01 = M(0,2) * M(1,2) - M(0,1) * M(2,2),
               a02 = M(0,1) * M(1,2) - M(0,2) * M(1,1), a12 = M(0,1) * M(0,2) - M(0,0) * M(1,2);
  return a00 * n[0] * n[0] + a11 * n[1] * n[1] + a22 * n[2] * n[2]
         + 2.0 * (a01 * n[0] * n[1] + a02 * n[0] * n[2] + a12 * n[1] * n[2]);
}

/// Topology of a closed or bordered triangulated surface, per connected component.
struct Surface_topology
{
  std::vector<long> euler;           // V - E + F of each component
  std::vector<int> boundary_loops;   // number of boundary cycles of each component
  std::size_t number_of_components() const { return euler.size(); }
};

/// A refined copy of the input surface, with the particles and one label per small face
/// (the labels are computed by `Labelled_refinement`; splits keep them).
/// Triangles are stored as three vertex indices (counterclockwise for the input
/// orientation) and three packed neighbours `3 * triangle + edge` (`-1` on the border);
/// edge `k` of a triangle joins its corners `k` and `k+1`.
template <class SurfaceTraits, class MetricField, class ConcurrencyTag>
class Refined_surface
{
public:
  typedef typename SurfaceTraits::Point_3 Point_3;
  typedef typename SurfaceTraits::Location Location;
  typedef typename SurfaceTraits::face_descriptor face_descriptor;
  typedef std::array<int, 3> Triple;
  // with an explicit embedding phi = [x, s n] the cells are those of |phi(y) - phi(x_i)|
  static constexpr bool with_embedding = Has_embedding<MetricField, Location, Point_3>::value;

  Refined_surface(const SurfaceTraits& surface, const MetricField& metric)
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
  const Vector3& centroid(int t) const { return m_fdata[t].c; }
  const Vector3& face_normal(int t) const { return m_surface.face_normal(m_parent[t]); }
  int label(int t) const { return m_label[t]; }
  double label_distance(int t) const { return m_dist[t]; }
  const std::vector<int>& labels() const { return m_label; }
  const Vector3& site(int s) const { return m_site[s]; }
  const Vector3& site_normal(int s) const { return m_site_normal[s]; }
  const Matrix3& site_metric(int s) const { return m_site_metric[s]; }
  /// the image of site `s` by the explicit embedding (only `with_embedding`)
  const Vector6& site_embedding(int s) const { return m_site_phi[s]; }
  const Location& site_location(int s) const { return m_site_location[s]; }
  int site_face(int s) const { return m_site_face[s]; }
  bool holds_a_site(int t) const { return m_face_site[t] >= 0; }
  const Surface_topology& input_topology() const { return m_input_topology; }
  /// the input connected component of input face `f`
  int input_component(int f) const { return m_input_component[f]; }
  /// whether the refinement follows features (`set_features()`)
  bool with_features() const { return m_fs != nullptr; }
  /// the feature particle that triangle `t` belongs to (it touches a feature curve or
  /// corner), or -1; only with features
  int fixed_label(int t) const { return m_fixed.empty() ? -1 : m_fixed[t]; }
  /// the patch of site `s`, or -1 for a feature particle (only with features)
  int site_patch(int s) const { return m_site_patch.empty() ? 0 : m_site_patch[s]; }
  /// the patch of triangle `t` (only with features)
  int patch(int t) const { return m_fs == nullptr ? 0 : m_fs->features->patch_of_face(std::size_t(m_parent[t])); }
  const Feature_sites* feature_sites() const { return m_fs; }

  static Point_3 to_point(const Vector3& p) { return Point_3(p.x(), p.y(), p.z()); }

  /// the location of `p` (a point of input face `f`) in `f`.  Written out rather than
  /// calling PMP::locate_in_face: it runs once per small face and per new vertex.
  Location locate(const Vector3& p, int f) const
  {
    const std::array<Point_3, 3>& c = m_surface.face_points(std::size_t(f));
    const Vector3 a = to_eigen(c[0]), e0 = to_eigen(c[1]) - a, e1 = to_eigen(c[2]) - a, d = p - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    typename Location::second_type b = {{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}};
    if(den > 0.0)
    {
      b[1] = (d11 * d20 - d01 * d21) / den;
      b[2] = (d00 * d21 - d01 * d20) / den;
      b[0] = 1.0 - b[1] - b[2];
    }
    return Location(m_surface.face(std::size_t(f)), b);
  }
  static Vector3 to_eigen(const Point_3& p)
  { return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }

  // ------------------------------------------------------------- features
  /// makes the refinement follow the features of `fs` (call it right after `build()` and
  /// before `set_sites()`, whose first `fs->size()` sites are then the feature particles):
  /// the triangles that touch a feature curve or corner belong to the feature particle
  /// closest along the curve (`fixed_label()`), and a surface particle's distance is
  /// infinite outside its patch, so no cell of a surface particle crosses a feature
  void set_features(const Feature_sites* fs)
  {
    m_fs = (fs != nullptr && fs->features != nullptr && !fs->features->empty()) ? fs : nullptr;
    if(m_fs == nullptr) return;
    const Surface_features& F = *m_fs->features;
    m_te.resize(m_tv.size());
    for(std::size_t t = 0; t < m_tv.size(); ++t) m_te[t] = Triple{{F.edge_curve[t][0], F.edge_curve[t][1], F.edge_curve[t][2]}};
    m_vcurve = F.vertex_curve;
    m_vanchor = F.vertex_anchor;
    m_vs = F.vertex_u;
  }

  /// bisects the triangles that touch a feature until their longest metric edge is at most
  /// a quarter of the spacing of the feature particles there, so that the triangles owned
  /// by feature particles form a thin strip along the curves and each curve particle owns
  /// the pieces of curve next to it; false if `max_triangles` would be exceeded
  bool refine_near_features(std::size_t max_triangles)
  {
    if(m_fs == nullptr) return true;
    for(int round = 0; round < 60; ++round)
    {
      std::vector<int> work;
      for(std::size_t t = 0; t < m_tv.size(); ++t)
      {
        const double g = feature_gap(int(t));
        if(g > 0.0 && longest_edge_length2(int(t)) > 0.0625 * g * g) work.push_back(int(t));
      }
      if(work.empty()) return true;
      for(int t : work)
      {
        if(m_tv.size() + 4 > max_triangles || m_degenerate) return false;
        lepp_bisect(t);
      }
    }
    return true;
  }

  /// makes every site own the triangle that holds it: a feature particle whose triangle
  /// belongs to another feature particle takes it, and a surface particle that stands on
  /// the strip of triangles along a feature moves to the centroid of the closest triangle
  /// of its patch off the strip (in the number of triangles crossed, then the metric);
  /// returns how many sites moved or took their triangle
  std::size_t claim_site_faces()
  {
    std::size_t changed = 0;
    for(std::size_t s = 0; s < m_site.size() && !m_fixed.empty(); ++s)
    {
      const int t = m_site_face[s];
      if(m_fixed[t] < 0 || m_fixed[t] == int(s)) continue;
      ++changed;
      if(m_site_patch[s] < 0) { m_fixed[t] = int(s); continue; }
      const int u = closest_free_triangle(int(s));
      if(u >= 0) move_site(int(s), u);
      else m_fixed[t] = -1;   // no room off the strip: the particle keeps its triangle
    }
    return changed;
  }

  /// confines feature particle `s` to the triangles it owns on the strips: its region no
  /// longer reaches into the patches (a topology repair, see
  /// `Restricted_voronoi_dual_builder::choose_repair()`)
  void confine_to_strip(int s)
  {
    if(m_confined.size() < m_site.size()) m_confined.resize(m_site.size(), 0);
    m_confined[s] = 1;
  }

  /// the same for every particle of the curve of feature particle `s` (not its corners),
  /// or for `s` alone if it is a corner: a particle confined alone lets its neighbours on
  /// the curve meet over its strip
  void confine_curve_to_strip(int s)
  {
    const int c = m_fs->curve[std::size_t(s)];
    if(c < 0) { confine_to_strip(s); return; }
    for(const auto& p : m_curve_sites[std::size_t(c)])
      if(m_fs->curve[std::size_t(p.second)] == c) confine_to_strip(p.second);
  }
  bool confined(int s) const { return std::size_t(s) < m_confined.size() && m_confined[s] != 0; }

  /// makes every feature particle's strip one run of triangles around each vertex.
  /// `feature_owner()` decides per triangle; where two pieces of feature come closer than
  /// the triangles (curves meeting at a small angle, a triangle touching a curve at two
  /// places) a particle can own two runs around a vertex: a pinched region, and since strip
  /// triangles are fixed no insertion can repair it (most of the 22 data-set meshes that
  /// failed with `--sharp-angle 60` only, session 10, failed so).  A run that does not hold the particle's own triangle goes to
  /// the owner of a run next to it (the shorter run first), until no vertex is pinched or
  /// after a few passes; returns the triangles whose owner changed
  std::vector<int> make_strips_consistent()
  {
    std::vector<int> changed;
    if(m_fixed.empty()) return changed;
    std::vector<int> corner(m_points.size(), -1), star;
    std::vector<std::array<int, 3> > runs;   // [owner, first, length] along `star`
    for(std::size_t t = 0; t < m_tv.size(); ++t)
      if(m_fixed[t] >= 0)
        for(int k = 0; k < 3; ++k)
          if(corner[m_tv[t][k]] < 0) corner[m_tv[t][k]] = int(3 * t + k);
    for(int pass = 0; pass < 8; ++pass)
    {
      bool any = false;
      for(std::size_t v = 0; v < corner.size(); ++v)
      {
        if(corner[v] < 0) continue;
        star.clear();
        const bool border = visit_star(corner[v], [&](int c) { star.push_back(c / 3); });
        strip_runs(star, border, runs);
        if(give_away_a_run(star, runs, changed)) any = true;
      }
      if(join_strip_pieces(changed)) any = true;
      if(!any) break;
    }
    return changed;
  }

  // the pieces of a strip cut off from its particle's triangle (the largest piece if none
  // holds it) go to the owner they share the most edges with; false if none moved
  bool join_strip_pieces(std::vector<int>& changed)
  {
    const int nt = int(m_tv.size());
    std::vector<int> piece(nt, -1), stack;
    std::vector<std::vector<int> > pieces_of(m_site.size());   // per owner: its pieces
    std::vector<std::vector<int> > tris;                       // per piece: its triangles
    for(int t0 = 0; t0 < nt; ++t0)
    {
      if(m_fixed[t0] < 0 || piece[t0] >= 0) continue;
      const int o = m_fixed[t0], id = int(tris.size());
      tris.emplace_back();
      stack.assign(1, t0);
      piece[t0] = id;
      while(!stack.empty())
      {
        const int t = stack.back();
        stack.pop_back();
        tris[id].push_back(t);
        for(int k = 0; k < 3; ++k)
        {
          const int nb = m_tn[t][k];
          if(nb >= 0 && piece[nb / 3] < 0 && m_fixed[nb / 3] == o) { piece[nb / 3] = id; stack.push_back(nb / 3); }
        }
      }
      pieces_of[o].push_back(id);
    }
    bool moved = false;
    for(std::size_t o = 0; o < pieces_of.size(); ++o)
    {
      const std::vector<int>& ps = pieces_of[o];
      if(ps.size() < 2) continue;
      int keep = ps[0];
      for(int id : ps) if(tris[id].size() > tris[keep].size()) keep = id;
      const int own = m_site_face[o];
      if(m_fixed[own] == int(o)) keep = piece[own];
      for(int id : ps)
      {
        if(id == keep) continue;
        std::vector<std::pair<int, int> > next;   // (owner, shared edges)
        for(int t : tris[id])
          for(int k = 0; k < 3; ++k)
          {
            const int nb = m_tn[t][k];
            if(nb < 0 || m_fixed[nb / 3] < 0 || m_fixed[nb / 3] == int(o)) continue;
            auto it = std::find_if(next.begin(), next.end(), [&](const std::pair<int, int>& x) { return x.first == m_fixed[nb / 3]; });
            if(it == next.end()) next.emplace_back(m_fixed[nb / 3], 1); else ++it->second;
          }
        if(next.empty()) continue;
        std::pair<int, int> to = next[0];
        for(const auto& x : next) if(x.second > to.second || (x.second == to.second && x.first < to.first)) to = x;
        for(int t : tris[id]) { m_fixed[t] = to.first; changed.push_back(t); }
        moved = true;
      }
    }
    return moved;
  }

  /// the feature edges of the dual: consecutive feature particles of every curve, as keys
  /// (min, max), sorted
  std::vector<std::uint64_t> feature_edge_keys() const
  {
    std::vector<std::uint64_t> keys;
    for(const auto& l : m_curve_sites)
      for(std::size_t i = 1; i < l.size(); ++i)
      {
        const int a = std::min(l[i - 1].second, l[i].second), b = std::max(l[i - 1].second, l[i].second);
        if(a != b) keys.push_back((std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b));
      }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    return keys;
  }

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
    parallel_for_each_index<ConcurrencyTag>(nf, [&](std::size_t i) {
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
    m_unsplit.assign(nf, 1);
    if(!check_input_manifold(failure)) return false;
    compute_vertex_metrics();
    compute_input_topology();
    return true;
  }

  /// the area of triangle `t` in the mean metric of its vertices (Eq. 26); with an
  /// explicit embedding, the area of the triangle of R^6 spanned by their images
  double metric_area(int t) const
  {
    const Triple& v = m_tv[t];
    if constexpr(with_embedding)
      return 0.5 * twice_area_6d(m_vphi[v[1]] - m_vphi[v[0]], m_vphi[v[2]] - m_vphi[v[0]]);
    const Matrix3 M = (m_vmetric[v[0]] + m_vmetric[v[1]] + m_vmetric[v[2]]) / 3.0;
    const double area = 0.5 * (m_points[v[1]] - m_points[v[0]]).cross(m_points[v[2]] - m_points[v[0]]).norm();
    return std::sqrt(std::max(0.0, plane_determinant(M, face_normal(t)))) * area;
  }

  /// |Omega bar|: the area of the surface in the metric (Eq. 26)
  double metric_area() const
  {
    std::vector<double> a(m_tv.size());
    parallel_for_each_index<ConcurrencyTag>(m_tv.size(), [&](std::size_t t) { a[t] = metric_area(int(t)); });
    double s = 0.0;
    for(double x : a) s += x;   // fixed order: deterministic
    return s;
  }

  // -------------------------------------------------- merging flat input faces
  /// Merges, where the surface is flat, the input faces that are far finer than a cell
  /// across the cells (a coarser level 0, so that the refinement follows the number of
  /// cells rather than the size of the input: the unit square as a 160 x 160 grid under
  /// diag(1000^2, 1) has faces 110 times thinner than a cell).  Half-edge collapses of
  /// the input vertices whose star is flat (all its faces coplanar, unit normals within
  /// 1 - 1e-13), along an edge of metric length at most `width max_edge`, when every face
  /// they make keeps its orientation and is at most `width max_edge` across in the metric
  /// (twice its metric area over its longest metric edge); a vertex on the border or on a
  /// feature curve only moves along it, to a neighbour in a straight line with its two
  /// border or curve edges, and corners never move.  The geometry is unchanged (the merged
  /// faces cover the same plane), and every point where the metric is evaluated later is
  /// located in the input face under it (`face_under()`).  Rounds of collapses, where a
  /// vertex next to one collapsed waits for the next round (the merged faces double in
  /// width per round), sequential: the same for any number of threads.  Call it after
  /// `set_features()` and before `set_sites()`; returns how many input vertices it removed
  /// (0: nothing changed, the copy of the input is untouched)
  std::size_t merge_flat_faces(double max_edge, double width)
  {
    if(m_split_done || !m_face_site.empty() || !m_merged.empty()) return 0;
    const double wmax = width * max_edge;
    if(!(wmax > 0.0) || !std::isfinite(wmax)) return 0;
    const int nf = int(m_tv.size()), nv = int(m_points.size());
    const double flat = 1.0 - 1e-13;
    std::vector<Vector3> fn(nf);
    for(int f = 0; f < nf; ++f) fn[f] = unit_normal(m_tv[f]);
    // a face thinner than half the bound, coplanar with its neighbours, or nothing to do: a
    // collapse about doubles the width of the faces it merges (the 160 x 160 square at
    // s = 10, faces 0.6 of the bound wide, spent 0.03 s finding no valid collapse)
    bool any = false;
    for(int f = 0; f < nf && !any; ++f)
    {
      if(!(metric_width(m_tv[f], fn[f]) <= 0.5 * wmax)) continue;
      bool ok = fn[f].squaredNorm() > 0.0;
      for(int k = 0; k < 3 && ok; ++k)
        if(m_tn[f][k] >= 0 && !(fn[f].dot(fn[m_tn[f][k] / 3]) >= flat)) ok = false;
      any = ok;
    }
    if(!any) return 0;
    std::vector<Triple> F(m_tv), E(std::size_t(nf), Triple{{-1, -1, -1}});
    if(m_fs != nullptr) E = m_te;
    std::vector<char> alive(nf, 1), modified(nf, 0);
    std::vector<std::vector<int> > vf(nv);
    for(int f = 0; f < nf; ++f) for(int k = 0; k < 3; ++k) vf[F[f][k]].push_back(f);
    std::vector<int> into(nv, -1), lock(nv, -1);
    struct Nb { int w, count, curve; };
    std::vector<Nb> nbs, nbv;
    auto corner_of = [&](int f, int x) { return F[f][0] == x ? 0 : (F[f][1] == x ? 1 : (F[f][2] == x ? 2 : -1)); };
    // the neighbours of x with, per edge, its faces in the star (1: a border edge) and curve
    auto gather = [&](int x, std::vector<Nb>& out) {
      out.clear();
      auto add = [&](int w, int curve) {
        for(Nb& n : out) if(n.w == w) { ++n.count; n.curve = std::max(n.curve, curve); return; }
        out.push_back(Nb{w, 1, curve});
      };
      for(int f : vf[x])
      {
        const int k = corner_of(f, x);
        add(F[f][(k + 1) % 3], E[f][k]);
        add(F[f][(k + 2) % 3], E[f][(k + 2) % 3]);
      }
    };
    auto constrained = [](const Nb& n) { return n.count == 1 || n.curve >= 0; };
    auto entry = [](const std::vector<Nb>& l, int w) -> const Nb* {
      for(const Nb& n : l) if(n.w == w) return &n;
      return nullptr; };
    std::vector<int> opposite;
    // the collapse of u into v (nbs: the neighbours of u) keeps the surface a manifold
    // (the link condition), no border or curve edge disappears, and the faces that stay
    // keep their orientation and are thin enough
    auto valid = [&](int u, int v, const Vector3& n0) {
      gather(v, nbv);
      opposite.clear();
      for(int f : vf[u])
      {
        const int kv = corner_of(f, v);
        if(kv < 0) continue;
        const int ku = corner_of(f, u);
        opposite.push_back(F[f][3 - ku - kv]);
      }
      for(const Nb& a : nbs)
        if(a.w != v && entry(nbv, a.w) != nullptr
           && std::find(opposite.begin(), opposite.end(), a.w) == opposite.end()) return false;
      for(int w : opposite)
      {
        const Nb* a = entry(nbs, w);
        const Nb* b = entry(nbv, w);
        if(a == nullptr || b == nullptr || constrained(*a) || constrained(*b)) return false;
      }
      for(int f : vf[u])
      {
        if(corner_of(f, v) >= 0) continue;
        Triple g = F[f];
        g[corner_of(f, u)] = v;
        const Vector3 &p = m_points[g[0]], &q = m_points[g[1]], &r = m_points[g[2]];
        if(!((q - p).cross(r - p).dot(n0) > 1e-9 * (q - p).norm() * (r - p).norm())) return false;
        if(!(metric_width(g, n0) <= wmax)) return false;
      }
      return true;
    };
    std::size_t removed = 0;
    std::vector<int> candidates;
    for(int round = 0; round < 64; ++round)
    {
      std::size_t in_round = 0;
      for(int u = 0; u < nv; ++u)
      {
        if(into[u] >= 0 || lock[u] == round || vf[u].empty()) continue;
        if(m_fs != nullptr && m_vanchor[u] >= 0) continue;
        const Vector3& n0 = fn[vf[u][0]];
        bool ok = n0.squaredNorm() > 0.0;
        for(int f : vf[u]) if(!(fn[f].dot(n0) >= flat)) { ok = false; break; }
        if(!ok) continue;
        gather(u, nbs);
        candidates.clear();
        int nc = 0, c1 = -1, c2 = -1;
        for(int i = 0; i < int(nbs.size()); ++i)
          if(constrained(nbs[i])) { ++nc; (c1 < 0 ? c1 : c2) = i; }
        if(nc == 0)
        {
          if(m_fs != nullptr && m_vcurve[u] >= 0) continue;
          for(const Nb& n : nbs) candidates.push_back(n.w);
        }
        else if(nc == 2)
        {
          const Nb &a = nbs[c1], &b = nbs[c2];
          if(a.curve != b.curve || (a.count == 1) != (b.count == 1)) continue;
          const Vector3 da = m_points[a.w] - m_points[u], db = m_points[b.w] - m_points[u];
          if(!(da.cross(db).norm() <= 1e-12 * da.norm() * db.norm()) || !(da.dot(db) < 0.0)) continue;
          candidates.push_back(a.w);
          candidates.push_back(b.w);
        }
        else continue;
        std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
          const double la = edge_length2(u, a), lb = edge_length2(u, b);
          return la < lb || (la == lb && a < b); });
        int target = -1;
        for(int v : candidates)
        {
          if(!(edge_length2(u, v) <= wmax * wmax)) break;
          if(valid(u, v, n0)) { target = v; break; }
        }
        if(target < 0) continue;
        const int v = target;
        const std::vector<int> star = vf[u];
        for(int f : star)
        {
          const int kv = corner_of(f, v);
          if(kv >= 0)
          {
            alive[f] = 0;
            for(int x : F[f])
              if(x != u) vf[x].erase(std::remove(vf[x].begin(), vf[x].end(), f), vf[x].end());
            continue;
          }
          F[f][corner_of(f, u)] = v;
          modified[f] = 1;
          fn[f] = unit_normal(F[f]);
          vf[v].push_back(f);
        }
        vf[u].clear();
        into[u] = v;
        for(const Nb& n : nbs) lock[n.w] = round;
        ++removed;
        ++in_round;
      }
      if(in_round == 0) break;
    }
    if(removed == 0) return 0;
    m_level0_size = 0;
    for(int f = 0; f < nf; ++f) if(alive[f]) ++m_level0_size;
    // the new level 0: the faces left, in their order, and their adjacency
    m_in_tv.swap(m_tv);
    m_in_tn.swap(m_tn);
    std::vector<int> index(nf, -1);
    int n = 0;
    for(int f = 0; f < nf; ++f) if(alive[f]) index[f] = n++;
    m_tv.assign(std::size_t(n), Triple{{-1, -1, -1}});
    m_tn.assign(std::size_t(n), Triple{{-1, -1, -1}});
    m_parent.assign(std::size_t(n), -1);
    m_merged.assign(std::size_t(n), 0);
    m_unsplit.assign(std::size_t(n), 1);
    if(m_fs != nullptr) m_te.assign(std::size_t(n), Triple{{-1, -1, -1}});
    for(int f = 0; f < nf; ++f)
    {
      const int t = index[f];
      if(t < 0) continue;
      m_tv[t] = F[f];
      if(m_fs != nullptr) m_te[t] = E[f];
      m_merged[t] = modified[f];
      m_unsplit[t] = modified[f] ? 0 : 1;
      m_parent[t] = modified[f] ? input_face_at(centroid_of(t), f) : f;
    }
    std::vector<std::pair<std::uint64_t, int> > half(3 * std::size_t(n));
    for(int t = 0; t < n; ++t)
      for(int k = 0; k < 3; ++k)
      {
        const int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3];
        half[3 * std::size_t(t) + k] = std::make_pair((std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b)), 3 * t + k);
      }
    std::sort(half.begin(), half.end());
    for(std::size_t i = 0; i + 1 < half.size(); )
      if(half[i].first == half[i + 1].first)
      {
        CGAL_assertion(i + 2 >= half.size() || half[i + 2].first != half[i].first);
        link(half[i].second / 3, half[i].second % 3, half[i + 1].second);
        i += 2;
      }
      else ++i;
    // per input face: its level-0 triangle, or one around the vertex its first corner went to
    m_level0_of.assign(std::size_t(nf), 0);
    for(int f = 0; f < nf; ++f)
    {
      if(index[f] >= 0) { m_level0_of[f] = index[f]; continue; }
      for(int x : m_in_tv[f])
      {
        while(into[x] >= 0) x = into[x];
        if(!vf[x].empty()) { m_level0_of[f] = index[vf[x][0]]; break; }
      }
    }
    return removed;
  }

  /// the input faces merged by `merge_flat_faces()`: the input's faces less the level 0's
  std::size_t merged_faces() const { return m_in_tv.empty() ? 0 : m_in_tv.size() - m_level0_size; }

  // ------------------------------------------------------------ refinement
  /// squared metric length of the edge (a, b), with the mean of the two vertex metrics;
  /// symmetric bit for bit, so that both sides of an edge agree (LEPP terminates).  With
  /// an explicit embedding, the squared chord |phi(b) - phi(a)|^2 in R^6: the metric
  /// J^T J of such a field depends on the face a vertex is evaluated in (the normal is
  /// only C0), and with face-dependent vertex metrics a median can be longer than the
  /// edge it splits, so that a longest-edge path never ends (fandisk, 6D)
  double edge_length2(int a, int b) const
  {
    if(a > b) std::swap(a, b);
    if constexpr(with_embedding)
      return (m_vphi[b] - m_vphi[a]).squaredNorm();
    const Vector3 e = m_points[b] - m_points[a];
    return 0.5 * (e.dot(m_vmetric[a] * e) + e.dot(m_vmetric[b] * e));
  }

  double longest_edge_length2(int t) const
  {
    const Triple& v = m_tv[t];
    return std::max({edge_length2(v[0], v[1]), edge_length2(v[1], v[2]), edge_length2(v[2], v[0])});
  }

  /// bisects (longest-edge propagation path, Rivara) every triangle whose metric area
  /// exceeds `max_area` or whose longest metric edge exceeds `max_edge`; returns false if
  /// `max_triangles` would be exceeded.  Called on the unrefined copy, it first cuts the
  /// input faces that are needles in the metric into strips (`slice_needles()`)
  bool refine_to(double max_area, double max_edge, std::size_t max_triangles)
  {
    if(!m_split_done && !slice_needles(max_edge, max_triangles)) return false;
    const double h2 = max_edge * max_edge;
    std::vector<char> big(m_tv.size());
    parallel_for_each_index<ConcurrencyTag>(m_tv.size(), [&](std::size_t t) {
      big[t] = too_big(int(t), max_area, h2); });
    std::vector<int> work;
    for(std::size_t t = 0; t < big.size(); ++t) if(big[t]) work.push_back(int(t));
    return refine_list(work, max_area, h2, max_triangles);
  }

  /// bisects each triangle of `list` once (LEPP: neighbours may be split too); returns
  /// false if `max_triangles` would be exceeded
  bool split_each(const std::vector<int>& list, std::size_t max_triangles)
  {
    for(int t : list)
    {
      if(m_tv.size() + 4 > max_triangles || m_degenerate) return false;
      lepp_bisect(t);
    }
    return !m_degenerate;
  }

  /// true if a bisection was abandoned (the refinement is then unusable)
  bool degenerate() const { return m_degenerate; }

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
    CGAL_precondition(!m_split_done);
    m_face_site.assign(m_tv.size(), -1);
    m_site_next.clear();
    m_site.clear(); m_site_normal.clear(); m_site_metric.clear(); m_site_face.clear(); m_site_location.clear();
    m_site_phi.clear();
    for(std::size_t s = 0; s < sites.size(); ++s)
      add_site(to_eigen(sites[s]), locations[s], level0_triangle(to_eigen(sites[s]), int(m_surface.face_index(locations[s].first))));
    if(m_fs != nullptr) init_feature_sites();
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
      for(int t : shared)
      {
        // two particles closer than 1e-9 of the bounding box are the same point
        const int s = m_face_site[t];
        const double tol = 1e-9 * m_surface.bbox_diagonal();
        for(int o = m_site_next[s]; o >= 0; o = m_site_next[o])
          if((m_site[o] - m_site[s]).squaredNorm() <= tol * tol || round > 200)
          {
            if(round <= 200 && move_off_feature_particle(s, o)) break;
            failure = "particles " + std::to_string(std::min(s, o)) + " and " + std::to_string(std::max(s, o))
                      + " coincide (they cannot be separated by refinement)";
            return false;
          }
      }
      if(m_tv.size() + 4 * shared.size() > max_triangles || m_degenerate)
      { failure = "separating the particles needs more than max_refined_faces faces"; return false; }
      for(int t : shared)
        if(m_face_site[t] >= 0 && m_site_next[m_face_site[t]] >= 0)
          lepp_bisect(t);
    }
  }

  /// the Du-Wang distance (Eq. 4) from the centroid of `t` to site `s`, with the guarded
  /// metric of `t` (with an explicit embedding: the squared distance in R^6 of their
  /// images); +infinity when the site faces the other way (n_s . n at most
  /// `thin_part_cosine`, unless one of the two normals is null: degenerate face)
  double distance(int t, int s) const
  {
    if(!m_fixed.empty())
    {
      if(m_fixed[t] >= 0 && m_fixed[t] != s) return std::numeric_limits<double>::infinity();
      const int ps = m_site_patch[s];
      if(ps < 0)   // a feature particle is seen from both sides, unless confined to its strip
        return confined(s) && m_fixed[t] != s ? std::numeric_limits<double>::infinity() : raw_distance(t, s);
      if(patch(t) != ps) return std::numeric_limits<double>::infinity();
    }
    const Vector3& n = face_normal(t);
    const double c = m_site_normal[s].dot(n);
    if(!(c > thin_part_cosine) && n.squaredNorm() > 0.0 && m_site_normal[s].squaredNorm() > 0.0)
      return std::numeric_limits<double>::infinity();
    return raw_distance(t, s);
  }

  /// the same without the guards
  double raw_distance(int t, int s) const
  {
    if constexpr(with_embedding)
      return (m_fdata[t].phi - m_site_phi[s]).squaredNorm();
    else
      return quadratic_form(m_fdata[t].g, m_fdata[t].c - m_site[s]);
  }

  /// the squared distance between the centroids of `t` and `u`, with the metric of `t`
  /// (with an explicit embedding: the squared distance in R^6 of their images)
  double face_distance(int t, int u) const
  {
    if constexpr(with_embedding)
      return (m_fdata[t].phi - m_fdata[u].phi).squaredNorm();
    else
      return quadratic_form(m_fdata[t].g, m_fdata[t].c - m_fdata[u].c);
  }

  // d^T G d with G symmetric, stored as its upper triangle g = (G00, G01, G02, G11, G12, G22)
  static double quadratic_form(const double* g, const Vector3& d)
  {
    return g[0] * d[0] * d[0] + g[3] * d[1] * d[1] + g[5] * d[2] * d[2]
           + 2.0 * (g[1] * d[0] * d[1] + g[2] * d[0] * d[2] + g[4] * d[1] * d[2]);
  }

  /// centroids and classification metrics of all triangles (parallel)
  void compute_classification_data()
  {
    m_fdata.resize(m_tv.size());
    parallel_for_each_index<ConcurrencyTag>(m_tv.size(), [&](std::size_t t) { compute_data(int(t)); });
    m_data_ready = true;
  }

  /// calls `f(corner)` for the corners (packed `3 t + k`) around the vertex of `corner`,
  /// counterclockwise, starting at the clockwise-most one for a border vertex;
  /// returns true if the vertex is on the border
  template <class F>
  bool visit_star(int corner, const F& f) const
  {
    // counterclockwise from `corner`; if the fan closes, the vertex is interior
    thread_local std::vector<int> ccw, cw;
    ccw.clear(); cw.clear();
    int c = corner;
    bool border = false;
    for(std::size_t guard = 0; guard <= m_tv.size(); ++guard)
    {
      ccw.push_back(c);
      const int nb = m_tn[c / 3][(c % 3 + 2) % 3];   // across edge (v-1, v): counterclockwise
      if(nb < 0) { border = true; break; }
      c = nb;                                          // the edge starts at v in the neighbour
      if(c == corner) break;
    }
    if(border)   // the clockwise part, from `corner` to the border
      for(c = corner; ; )
      {
        const int nb = m_tn[c / 3][c % 3];             // across edge (v, v+1): clockwise
        if(nb < 0) break;
        c = 3 * (nb / 3) + (nb % 3 + 1) % 3;
        cw.push_back(c);
        if(cw.size() > m_tv.size()) break;
      }
    for(auto it = cw.rbegin(); it != cw.rend(); ++it) f(*it);
    for(int x : ccw) f(x);
    return border;
  }

protected:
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

  void compute_vertex_metrics()
  {
    std::vector<int> corner(m_points.size(), -1);
    for(std::size_t t = 0; t < m_tv.size(); ++t)
      for(int k = 0; k < 3; ++k)
        if(corner[m_tv[t][k]] < 0) corner[m_tv[t][k]] = int(3 * t + k);
    if constexpr(with_embedding) m_vphi.assign(m_points.size(), Vector6::Zero());
    else m_vmetric.assign(m_points.size(), Matrix3::Zero());
    parallel_for_each_index<ConcurrencyTag>(m_points.size(), [&](std::size_t v) {
      if(corner[v] < 0) return;
      typename Location::second_type b = {{0.0, 0.0, 0.0}};
      b[corner[v] % 3] = 1.0;
      const Location loc(m_surface.face(corner[v] / 3), b);
      if constexpr(with_embedding) m_vphi[v] = m_metric.embedding(loc, to_point(m_points[v]));
      else m_vmetric[v] = Matrix3(m_metric(loc, to_point(m_points[v])));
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

  // ------------------------------------------------- merged level 0 helpers
  Vector3 unit_normal(const Triple& v) const
  {
    const Vector3 c = (m_points[v[1]] - m_points[v[0]]).cross(m_points[v[2]] - m_points[v[0]]);
    const double l = c.norm();
    return l > 0.0 ? Vector3(c / l) : Vector3(Vector3::Zero());
  }

  // the metric area of the triangle of vertices v (normal n), as `metric_area(t)`
  double triangle_metric_area(const Triple& v, const Vector3& n) const
  {
    if constexpr(with_embedding)
      return 0.5 * twice_area_6d(m_vphi[v[1]] - m_vphi[v[0]], m_vphi[v[2]] - m_vphi[v[0]]);
    const Matrix3 M = (m_vmetric[v[0]] + m_vmetric[v[1]] + m_vmetric[v[2]]) / 3.0;
    const double area = 0.5 * (m_points[v[1]] - m_points[v[0]]).cross(m_points[v[2]] - m_points[v[0]]).norm();
    return std::sqrt(std::max(0.0, plane_determinant(M, n))) * area;
  }

  // how wide the triangle is in the metric: twice its metric area over its longest edge
  double metric_width(const Triple& v, const Vector3& n) const
  {
    const double l2 = std::max({edge_length2(v[0], v[1]), edge_length2(v[1], v[2]), edge_length2(v[2], v[0])});
    if(!(l2 > 0.0)) return std::numeric_limits<double>::infinity();
    return 2.0 * triangle_metric_area(v, n) / std::sqrt(l2);
  }

  bool is_merged(int t) const { return !m_merged.empty() && m_merged[t] != 0; }

  // the triangle of (tv, tn) under p (a point of the plane of t), by a walk from t across
  // the edge of the most negative barycentric coordinate; the best one met if the walk
  // leaves the mesh or does not end
  int walk(const std::vector<Triple>& tv, const std::vector<Triple>& tn, const Vector3& p, int t) const
  {
    int best = t;
    double best_b = -std::numeric_limits<double>::infinity();
    for(int step = 0; step < 4096; ++step)
    {
      const Vector3& a = m_points[tv[t][0]];
      const Vector3 e0 = m_points[tv[t][1]] - a, e1 = m_points[tv[t][2]] - a, d = p - a;
      const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
      const double den = d00 * d11 - d01 * d01;
      if(!(den > 0.0)) return best_b > -std::numeric_limits<double>::infinity() ? best : t;
      double b[3];
      b[1] = (d11 * d20 - d01 * d21) / den;
      b[2] = (d00 * d21 - d01 * d20) / den;
      b[0] = 1.0 - b[1] - b[2];
      int k = 0;
      for(int i = 1; i < 3; ++i) if(b[i] < b[k]) k = i;
      if(b[k] > best_b) { best_b = b[k]; best = t; }
      if(b[k] >= -1e-12) return t;
      const int nb = tn[t][(k + 1) % 3];   // the edge opposite corner k
      if(nb < 0) return best;
      t = nb / 3;
    }
    return best;
  }

  // the input face under p, a point of the plane of input face f near it
  int input_face_at(const Vector3& p, int f) const { return walk(m_in_tv, m_in_tn, p, f); }

  // the input face under p, a point of triangle t
  int face_under(const Vector3& p, int t) const
  { return is_merged(t) ? input_face_at(p, m_parent[t]) : m_parent[t]; }

  // the level-0 triangle under p, a point of input face f
  int level0_triangle(const Vector3& p, int f) const
  {
    if(m_level0_of.empty()) return f;
    const int t = m_level0_of[f];
    if(!m_merged[t] && m_parent[t] == f) return t;
    return walk(m_tv, m_tn, p, t);
  }

  // --------------------------------------------------------------- splitting
  // A strict total order on edges: metric length, then the older edge (smaller vertex
  // indices) first, so that an edge created by a split never wins a tie (else, where
  // lengths vanish, each split would make a new longest edge and LEPP would not end).
  struct Edge_key
  {
    double len2; int lo, hi;
    bool operator<(const Edge_key& o) const
    { return len2 < o.len2 || (len2 == o.len2 && (hi > o.hi || (hi == o.hi && lo > o.lo))); }
  };

  Edge_key edge_order_key(int t, int k) const
  {
    const int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3];
    return Edge_key{edge_length2(a, b), std::min(a, b), std::max(a, b)};
  }

  // the longest edge under a strict total order, the same seen from both sides
  int longest_edge(int t) const
  {
    int best = 0;
    Edge_key kb = edge_order_key(t, 0);
    for(int k = 1; k < 3; ++k)
    {
      const Edge_key kk = edge_order_key(t, k);
      if(kb < kk) { kb = kk; best = k; }
    }
    return best;
  }

  bool too_big(int t, double max_area, double h2) const
  {
    return longest_edge_length2(t) > h2 || metric_area(t) > max_area;
  }

  bool refine_list(std::vector<int> work, double max_area, double h2, std::size_t max_triangles)
  {
    for(std::size_t i = 0; i < work.size(); ++i)
    {
      const int t = work[i];
      while(too_big(t, max_area, h2))
      {
        if(m_tv.size() + 4 > max_triangles || m_degenerate) return false;
        const std::size_t before = m_tv.size();
        lepp_bisect(t);
        for(std::size_t u = before; u < m_tv.size(); ++u)
          if(too_big(int(u), max_area, h2)) work.push_back(int(u));
      }
    }
    return true;
  }

  // bisects `t0` once along its longest-edge propagation path; a path longer than any
  // sane refinement allows marks the refinement as degenerate and stops
  void lepp_bisect(int t0)
  {
    std::vector<int>& stack = m_lepp_stack;   // kept: one allocation, not one per bisection
    stack.assign(1, t0);
    for(std::size_t steps = 0; !stack.empty(); ++steps)
    {
      if(steps > 100000) { m_degenerate = true; return; }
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

  // the midpoint of edge (a, b) of triangle t, as a new vertex
  int new_vertex(int a, int b, int t, int curve = -1)
  {
    const Vector3 p = 0.5 * (m_points[a] + m_points[b]);
    const int parent_face = face_under(p, t);
    m_points.push_back(p);
    if(m_fs != nullptr)
    {
      // the midpoint of a piece of curve is on the curve, half-way in arc length (the
      // metric is affine along a refined edge, as in measure_curves())
      m_vcurve.push_back(curve);
      m_vanchor.push_back(-1);
      m_vs.push_back(curve >= 0 ? 0.5 * (arc_length(curve, a, b) + arc_length(curve, b, a)) : 0.0);
    }
    if constexpr(with_embedding) m_vphi.push_back(m_metric.embedding(locate(p, parent_face), to_point(p)));
    else m_vmetric.push_back(Matrix3(m_metric(locate(p, parent_face), to_point(p))));
    return int(m_points.size()) - 1;
  }

  int new_triangle(int parent_face)
  {
    m_tv.push_back(Triple{{-1, -1, -1}});
    m_tn.push_back(Triple{{-1, -1, -1}});
    m_parent.push_back(parent_face);
    if(m_fs != nullptr) m_te.push_back(Triple{{-1, -1, -1}});
    if(!m_fixed.empty()) m_fixed.push_back(-1);
    if(!m_face_site.empty()) m_face_site.push_back(-1);
    if(m_data_ready) m_fdata.push_back(Face_data());
    if(m_labels_ready) { m_label.push_back(-1); m_dist.push_back(std::numeric_limits<double>::infinity()); }
    if(!m_merged.empty()) m_merged.push_back(0);
    return int(m_tv.size()) - 1;
  }

  // splits edge k of t (and edge ku of its neighbour u, if any) at its midpoint m:
  // t = (a,b,c) -> t = (a,m,c), t2 = (m,b,c); u = (b,a,d) -> u = (b,m,d), u2 = (m,a,d)
  void split(int t, int k, int u, int ku)
  {
    const int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3], c = m_tv[t][(k + 2) % 3];
    const int n1 = m_tn[t][(k + 1) % 3], n2 = m_tn[t][(k + 2) % 3];
    const int cid = m_fs != nullptr ? m_te[t][k] : -1;
    const int m = new_vertex(a, b, t, cid);
    const int t2 = new_triangle(m_parent[t]);
    if(!m_merged.empty()) m_merged[t2] = m_merged[t];
    if(m_fs != nullptr)
    {
      const Triple e = m_te[t];
      m_te[t] = Triple{{cid, -1, e[(k + 2) % 3]}};
      m_te[t2] = Triple{{cid, e[(k + 1) % 3], -1}};
    }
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
      if(!m_merged.empty()) m_merged[u2] = m_merged[u];
      if(m_fs != nullptr)
      {
        const Triple e = m_te[u];
        m_te[u] = Triple{{cid, -1, e[(ku + 2) % 3]}};
        m_te[u2] = Triple{{cid, e[(ku + 1) % 3], -1}};
      }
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

  // ---------------------------------------------------------- needle slicing
  // Longest-edge bisection of a needle (two long edges of length L, a short one) makes
  // three needles of length L / 2, so cutting it down to edges of length h takes
  // 3^ceil(log2(L / h)) ~ (L / h)^1.585 triangles (81 per input face for the unit square as
  // a 160 x 160 grid under diag(1000^2, 1), L = 14.7 h), where a strip of rungs across it
  // takes 2 ceil(L / h) - 1 (29).  An input face is a needle here when its shortest metric
  // edge is at most h and the two others exceed `needle_ratio` h (4: bisection would make
  // 27 triangles or more, the strip at most 15; with 3, needles of 3 to 4 h on CAD meshes
  // were cut for no gain and the corpus figures moved, blade 4,000 isotropic theta_min
  // 8.9 -> 6.3): these two edges are cut into ceil(length / h) equal pieces (the same from
  // both sides: the edge length is symmetric), and every face with cut edges is
  // triangulated again inside itself (new points on its edges or at its centroid: the
  // geometry does not change): two cut edges, a strip of rungs from their common vertex,
  // each rung step taken on the side whose next point is the nearer in arc fraction; one
  // cut edge, a fan from the opposite vertex; three, a fan from the centroid.  The
  // longest-edge bisection then goes on from there.  Sequential: the same for any number
  // of threads.
  static constexpr double needle_ratio = 4.0;

  // room for `n` triangles (and about half as many vertices) in every per-triangle array
  void reserve_triangles(std::size_t n)
  {
    m_tv.reserve(n); m_tn.reserve(n); m_parent.reserve(n);
    if(m_fs != nullptr) m_te.reserve(n);
    if(!m_fixed.empty()) m_fixed.reserve(n);
    if(!m_face_site.empty()) m_face_site.reserve(n);
    const std::size_t nv = m_points.size() + (n - std::min(n, m_tv.size())) / 2 + 16;
    m_points.reserve(nv);
    if constexpr(with_embedding) m_vphi.reserve(nv); else m_vmetric.reserve(nv);
    if(m_fs != nullptr) { m_vcurve.reserve(nv); m_vanchor.reserve(nv); m_vs.reserve(nv); }
  }

  // the point of edge (a, b) of triangle t at fraction `lambda` from a, as a new vertex
  // (on curve `curve`, or -1)
  int new_vertex_at(int a, int b, double lambda, int t, int curve)
  {
    const Vector3 p = (1.0 - lambda) * m_points[a] + lambda * m_points[b];
    const int parent_face = face_under(p, t);
    m_points.push_back(p);
    if(m_fs != nullptr)
    {
      m_vcurve.push_back(curve);
      m_vanchor.push_back(-1);
      m_vs.push_back(curve >= 0 ? (1.0 - lambda) * arc_length(curve, a, b) + lambda * arc_length(curve, b, a) : 0.0);
    }
    if constexpr(with_embedding) m_vphi.push_back(m_metric.embedding(locate(p, parent_face), to_point(p)));
    else m_vmetric.push_back(Matrix3(m_metric(locate(p, parent_face), to_point(p))));
    return int(m_points.size()) - 1;
  }

  bool slice_needles(double max_edge, std::size_t max_triangles)
  {
    const int nf = int(m_tv.size());
    const double h = max_edge;
    if(!(h > 0.0) || !std::isfinite(h)) return true;
    // pieces of each face edge (packed 3 t + k); 1: not cut
    std::vector<int> pieces(3 * std::size_t(nf), 1);
    bool any = false;
    for(int t = 0; t < nf; ++t)
    {
      const Triple& v = m_tv[t];
      double l[3];
      for(int k = 0; k < 3; ++k) l[k] = std::sqrt(edge_length2(v[k], v[(k + 1) % 3]));
      int ks = 0;
      for(int k = 1; k < 3; ++k) if(l[k] < l[ks]) ks = k;
      const double lo = std::min(l[(ks + 1) % 3], l[(ks + 2) % 3]);
      if(!(l[ks] <= h) || !(lo > needle_ratio * h)) continue;
      for(int k = 0; k < 3; ++k)
      {
        if(k == ks) continue;
        const double n = std::ceil(l[k] / h);
        if(!(n < double(max_triangles))) return false;
        const int c = 3 * t + k, nb = m_tn[t][k];
        pieces[c] = std::max(pieces[c], int(n));
        if(nb >= 0) pieces[nb] = std::max(pieces[nb], int(n));
        any = true;
      }
    }
    if(!any) return true;
    // the faces to triangulate again, and how many triangles they make
    std::size_t total = std::size_t(nf);
    std::vector<char> cut(nf, 0);
    for(int t = 0; t < nf; ++t)
    {
      int c = 0, sum = 0;
      for(int k = 0; k < 3; ++k) { if(pieces[3 * t + k] > 1) ++c; sum += pieces[3 * t + k]; }
      if(c == 0) continue;
      cut[t] = 1;
      total += std::size_t(c == 1 ? sum - 2 - 1 : (c == 2 ? sum - 1 - 2 : sum - 1));
      if(total > max_triangles) return false;
    }
    m_split_done = true;
    reserve_triangles(total);
    const std::vector<Triple> tn0(m_tn.begin(), m_tn.end());   // the input's adjacency
    // the vertices along each cut edge, from its smaller vertex index to its larger one,
    // made once (by the first face that has it)
    std::vector<int> chain_at(3 * std::size_t(nf), -1), chain;
    for(int t = 0; t < nf; ++t)
      for(int k = 0; k < 3; ++k)
      {
        const int c = 3 * t + k, n = pieces[c];
        if(n <= 1) continue;
        const int nb = tn0[t][k];
        if(nb >= 0 && chain_at[nb] >= 0) { chain_at[c] = chain_at[nb]; continue; }
        int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3];
        if(a > b) std::swap(a, b);
        const int curve = m_fs != nullptr ? m_te[t][k] : -1;
        chain_at[c] = int(chain.size());
        chain.push_back(a);
        for(int j = 1; j < n; ++j) chain.push_back(new_vertex_at(a, b, double(j) / double(n), t, curve));
        chain.push_back(b);
      }
    // the j-th vertex of edge k of t, from its corner k
    auto along = [&](int t, int k, int j) {
      const int c = 3 * t + k, n = pieces[c];
      if(n <= 1) return j == 0 ? m_tv[t][k] : m_tv[t][(k + 1) % 3];
      const int a = m_tv[t][k], b = m_tv[t][(k + 1) % 3];
      return a < b ? chain[std::size_t(chain_at[c] + j)] : chain[std::size_t(chain_at[c] + n - j)];
    };
    // per face edge: the packed corners of the new triangles along it, from its corner k
    std::vector<int> seg_at(3 * std::size_t(nf), -1), seg;
    struct Local_edge { int a, b, corner; };
    std::vector<Triple> tris, tags;
    std::vector<int> index;
    std::vector<Local_edge> inner;
    for(int t = 0; t < nf; ++t)
    {
      if(!cut[t]) continue;
      const Triple v = m_tv[t];
      const Triple te = m_fs != nullptr ? m_te[t] : Triple{{-1, -1, -1}};
      int n[3], c = 0, uncut = -1, lone = -1;
      for(int k = 0; k < 3; ++k)
      {
        n[k] = pieces[3 * t + k];
        if(n[k] > 1) { ++c; lone = k; } else uncut = k;
      }
      // the new triangles, and for each of their edges the piece (edge k of t, piece j,
      // packed n_max k + j) it is, or -1 inside t
      tris.clear();
      tags.clear();
      const int nm = std::max({n[0], n[1], n[2]});
      auto piece = [&](int k, int j) { return nm * k + j; };
      if(c == 1)   // a fan from the opposite vertex
        for(int j = 0; j < n[lone]; ++j)
        {
          tris.push_back(Triple{{along(t, lone, j), along(t, lone, j + 1), v[(lone + 2) % 3]}});
          tags.push_back(Triple{{piece(lone, j), j + 1 == n[lone] ? piece((lone + 1) % 3, 0) : -1,
                                 j == 0 ? piece((lone + 2) % 3, 0) : -1}});
        }
      else if(c == 2)   // a strip from the vertex opposite the uncut edge
      {
        const int ka = (uncut + 2) % 3, kb = (uncut + 1) % 3, na = n[ka], nb = n[kb];
        auto A = [&](int i) { return along(t, ka, i); };
        auto B = [&](int j) { return along(t, kb, nb - j); };
        tris.push_back(Triple{{A(0), A(1), B(1)}});
        tags.push_back(Triple{{piece(ka, 0), -1, piece(kb, nb - 1)}});
        for(int i = 1, j = 1; i < na || j < nb; )
        {
          if(j == nb || (i < na && double(i + 1) * nb <= double(j + 1) * na))
          {
            tris.push_back(Triple{{A(i), A(i + 1), B(j)}});
            tags.push_back(Triple{{piece(ka, i), i + 1 == na && j == nb ? piece(uncut, 0) : -1, -1}});
            ++i;
          }
          else
          {
            tris.push_back(Triple{{A(i), B(j + 1), B(j)}});
            tags.push_back(Triple{{i == na && j + 1 == nb ? piece(uncut, 0) : -1, piece(kb, nb - j - 1), -1}});
            ++j;
          }
        }
      }
      else   // a fan from the centroid
      {
        const Vector3 g = (m_points[v[0]] + m_points[v[1]] + m_points[v[2]]) / 3.0;
        m_points.push_back(g);
        if(m_fs != nullptr) { m_vcurve.push_back(-1); m_vanchor.push_back(-1); m_vs.push_back(0.0); }
        typename Location::second_type third = {{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}};
        const Location loc = is_merged(t) ? locate(g, face_under(g, t)) : Location(m_surface.face(std::size_t(m_parent[t])), third);
        if constexpr(with_embedding) m_vphi.push_back(m_metric.embedding(loc, to_point(g)));
        else m_vmetric.push_back(Matrix3(m_metric(loc, to_point(g))));
        const int gi = int(m_points.size()) - 1;
        for(int k = 0; k < 3; ++k)
          for(int j = 0; j < n[k]; ++j)
          {
            tris.push_back(Triple{{along(t, k, j), along(t, k, j + 1), gi}});
            tags.push_back(Triple{{piece(k, j), -1, -1}});
          }
      }
      // the sites of t, taken off it
      std::vector<int> sites;
      for(int s = m_face_site.empty() ? -1 : m_face_site[t]; s >= 0; s = m_site_next[s]) sites.push_back(s);
      if(!m_face_site.empty()) m_face_site[t] = -1;
      index.assign(tris.size(), t);
      for(std::size_t i = 1; i < tris.size(); ++i)
      {
        index[i] = new_triangle(m_parent[t]);
        if(!m_merged.empty()) m_merged[index[i]] = m_merged[t];
      }
      for(int k = 0; k < 3; ++k) { seg_at[3 * t + k] = int(seg.size()); seg.resize(seg.size() + std::size_t(n[k]), -1); }
      inner.clear();
      for(std::size_t i = 0; i < tris.size(); ++i)
      {
        const int x = index[i];
        m_tv[x] = tris[i];
        if(m_fs != nullptr) m_te[x] = Triple{{-1, -1, -1}};
        for(int e = 0; e < 3; ++e)
        {
          const int a = tris[i][e], b = tris[i][(e + 1) % 3], g = tags[i][e];
          if(g < 0) { inner.push_back(Local_edge{std::min(a, b), std::max(a, b), 3 * x + e}); continue; }
          const int k = g / nm, j = g % nm;
          CGAL_assertion(along(t, k, j) == a && along(t, k, j + 1) == b);
          seg[std::size_t(seg_at[3 * t + k] + j)] = 3 * x + e;
          if(m_fs != nullptr) m_te[x][e] = te[k];
        }
      }
      std::sort(inner.begin(), inner.end(), [](const Local_edge& p, const Local_edge& q) {
        return p.a < q.a || (p.a == q.a && (p.b < q.b || (p.b == q.b && p.corner < q.corner))); });
      for(std::size_t i = 0; i + 1 < inner.size(); i += 2)
      {
        CGAL_assertion(inner[i].a == inner[i + 1].a && inner[i].b == inner[i + 1].b);
        link(inner[i].corner / 3, inner[i].corner % 3, inner[i + 1].corner);
      }
      if(std::size_t(t) < m_unsplit.size()) m_unsplit[t] = 0;
      for(int x : index) m_touched.push_back(x);
      if(is_merged(t))   // each piece of a merged face: the input face under its centroid
      {
        const int f0 = m_parent[t];
        for(int x : index) m_parent[x] = input_face_at(centroid_of(x), f0);
      }
      // each site goes to the new triangle it is the most inside of
      const Vector3& nt = face_normal(t);
      for(int s : sites)
      {
        int best = index[0];
        double bv = -std::numeric_limits<double>::infinity();
        for(std::size_t i = 0; i < tris.size(); ++i)
        {
          double w = std::numeric_limits<double>::infinity();
          for(int e = 0; e < 3; ++e)
          {
            const Vector3& p = m_points[tris[i][e]];
            const Vector3& q = m_points[tris[i][(e + 1) % 3]];
            const double len = (q - p).norm();
            w = std::min(w, len > 0.0 ? (q - p).cross(m_site[s] - p).dot(nt) / len : -std::numeric_limits<double>::infinity());
          }
          if(w > bv) { bv = w; best = index[i]; }
        }
        push_site(s, best);
      }
    }
    // the pieces of the input edges, linked across
    for(int t = 0; t < nf; ++t)
    {
      if(!cut[t]) continue;
      for(int k = 0; k < 3; ++k)
      {
        const int n = pieces[3 * t + k], nb = tn0[t][k];
        for(int j = 0; j < n; ++j)
        {
          const int corner = seg[std::size_t(seg_at[3 * t + k] + j)];
          CGAL_assertion(corner >= 0);
          if(nb < 0) { m_tn[corner / 3][corner % 3] = -1; continue; }
          const int u = nb / 3;
          if(cut[u]) { if(u > t) link(corner / 3, corner % 3, seg[std::size_t(seg_at[nb] + n - 1 - j)]); }
          else link(corner / 3, corner % 3, nb);
        }
      }
    }
    if(!m_fixed.empty())
      for(std::size_t x = 0; x < m_tv.size(); ++x)
        if(std::size_t(x) >= std::size_t(nf) || cut[x]) m_fixed[x] = feature_owner(int(x));
    return true;
  }

  // keeps sites, classification data and labels up to date after t was split into (t, t2)
  void after_split(int t, int t2)
  {
    m_split_done = true;
    if(is_merged(t))   // the input faces under the centroids of the two halves
    {
      const int f0 = m_parent[t];
      m_parent[t] = input_face_at(centroid_of(t), f0);
      m_parent[t2] = input_face_at(centroid_of(t2), f0);
    }
    if(std::size_t(t) < m_unsplit.size()) m_unsplit[t] = 0;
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
    if(!m_fixed.empty()) { m_fixed[t] = feature_owner(t); m_fixed[t2] = feature_owner(t2); }
    if(m_labels_ready)
    {
      m_label[t2] = m_label[t];
      for(int x : {t, t2})
        if(!m_fixed.empty() && m_fixed[x] >= 0) m_label[x] = m_fixed[x];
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
    const std::size_t f = std::size_t(m_parent[t]);
    typename Location::second_type third = {{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}};
    const Location loc = std::size_t(t) < m_unsplit.size() && m_unsplit[t] ? Location(m_surface.face(f), third)
                                                                           : locate(c, int(f));
    Face_data& F = m_fdata[t];
    F.c = c;
    if constexpr(with_embedding)
      F.phi = m_metric.embedding(loc, to_point(c));
    else
    {
      const Matrix3 G = guarded_metric(Matrix3(m_metric(loc, to_point(c))), face_normal(t));
      F.g[0] = G(0,0); F.g[1] = 0.5 * (G(0,1) + G(1,0)); F.g[2] = 0.5 * (G(0,2) + G(2,0));
      F.g[3] = G(1,1); F.g[4] = 0.5 * (G(1,2) + G(2,1)); F.g[5] = G(2,2);
    }
  }

  int add_site(const Vector3& p, const Location& loc, int t)
  {
    const int s = int(m_site.size());
    m_site.push_back(p);
    m_site_location.push_back(loc);
    const Vector3 n = m_surface.normal(loc);
    m_site_normal.push_back(n);
    m_site_metric.push_back(guarded_metric(Matrix3(m_metric(loc, to_point(p))), n));
    if constexpr(with_embedding)
      m_site_phi.push_back(m_metric.embedding(loc, to_point(p)));
    m_site_face.push_back(-1);
    m_site_next.push_back(-1);
    if(m_fs != nullptr)
      m_site_patch.push_back(std::size_t(s) < m_fs->size() ? -1
                             : m_fs->features->patch_of_face(m_surface.face_index(loc.first)));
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

  // ------------------------------------------------------- feature helpers
  // the runs of equal owners (m_fixed, -1 for a free triangle) along `star`, the first
  // and the last merged around an interior vertex
  void strip_runs(const std::vector<int>& star, bool border, std::vector<std::array<int, 3> >& runs) const
  {
    runs.clear();
    for(std::size_t i = 0; i < star.size(); ++i)
    {
      const int o = m_fixed[star[i]];
      if(!runs.empty() && runs.back()[0] == o) ++runs.back()[2];
      else runs.push_back({{o, int(i), 1}});
    }
    if(!border && runs.size() > 1 && runs.front()[0] == runs.back()[0])
    {
      runs.front()[1] = runs.back()[1];
      runs.front()[2] += runs.back()[2];
      runs.pop_back();
    }
  }

  // among the owners with two runs around a vertex: gives the shortest run that does not
  // hold its owner's own triangle to the owner of a neighbouring run (a feature particle);
  // false if there is none to give
  bool give_away_a_run(const std::vector<int>& star, const std::vector<std::array<int, 3> >& runs,
                       std::vector<int>& changed)
  {
    const int k = int(runs.size()), n = int(star.size());
    int best = -1, to = -1;
    for(int a = 0; a < k; ++a)
    {
      const int o = runs[a][0];
      if(o < 0) continue;
      bool twice = false, own = false;
      for(int b = 0; b < k; ++b) if(b != a && runs[b][0] == o) twice = true;
      for(int i = 0; i < runs[a][2]; ++i) if(star[(runs[a][1] + i) % n] == m_site_face[o]) own = true;
      if(!twice || own) continue;
      const int prev = runs[(a + k - 1) % k][0], next = runs[(a + 1) % k][0];
      const int r = prev >= 0 && prev != o ? prev : (next >= 0 && next != o ? next : -1);
      if(r < 0 || (best >= 0 && runs[a][2] >= runs[best][2])) continue;
      best = a; to = r;
    }
    if(best < 0) return false;
    for(int i = 0; i < runs[best][2]; ++i)
    {
      const int t = star[(runs[best][1] + i) % n];
      m_fixed[t] = to;
      changed.push_back(t);
    }
    return true;
  }

  // with features, a surface particle can stand exactly on another particle: its
  // projection clamped to the border of its patch at a corner, where the Gaussian force of
  // the corner particle vanishes (its gradient is zero at distance 0).  The surface
  // particle of the pair (the later one if both are) moves to the closest free triangle of
  // its patch; false if neither is a surface particle or there is no room
  bool move_off_feature_particle(int a, int b)
  {
    if(m_fs == nullptr || m_fixed.empty()) return false;
    const int mover = m_site_patch[b] >= 0 ? b : (m_site_patch[a] >= 0 ? a : -1);
    if(mover < 0) return false;
    const int u = closest_free_triangle(mover);
    if(u < 0) return false;
    move_site(mover, u);
    return true;
  }

  // breadth-first search from the triangle of site s over its patch for triangles off the
  // strips without site; the closest in the metric among those of the first ring found
  int closest_free_triangle(int s) const
  {
    std::vector<int> ring(1, m_site_face[s]), next;
    std::vector<char> seen(m_tv.size(), 0);
    seen[ring[0]] = 1;
    for(int depth = 0; depth < 64 && !ring.empty(); ++depth)
    {
      int best = -1;
      double bd = std::numeric_limits<double>::infinity();
      next.clear();
      for(int t : ring)
      {
        if(m_fixed[t] < 0 && m_face_site[t] < 0)
        {
          const double d = quadratic_form_or_chord(t, s);
          if(d < bd) { bd = d; best = t; }
        }
        for(int k = 0; k < 3; ++k)
        {
          const int nb = m_tn[t][k];
          if(nb < 0 || seen[nb / 3] || patch(nb / 3) != m_site_patch[s]) continue;
          seen[nb / 3] = 1;
          next.push_back(nb / 3);
        }
      }
      if(best >= 0) return best;
      ring.swap(next);
    }
    return -1;
  }

  double quadratic_form_or_chord(int t, int s) const
  {
    if(m_data_ready) return raw_distance(t, s);
    return (centroid_of(t) - m_site[s]).squaredNorm();
  }

  Vector3 centroid_of(int t) const
  {
    const Triple& v = m_tv[t];
    return (m_points[v[0]] + m_points[v[1]] + m_points[v[2]]) / 3.0;
  }

  // moves site s to the centroid of triangle u (off the strips, without site)
  void move_site(int s, int u)
  {
    // unlink s from the list of its triangle
    const int t = m_site_face[s];
    if(m_face_site[t] == s) m_face_site[t] = m_site_next[s];
    else
      for(int o = m_face_site[t]; o >= 0; o = m_site_next[o])
        if(m_site_next[o] == s) { m_site_next[o] = m_site_next[s]; break; }
    const Vector3 c = centroid_of(u);
    const Location loc = locate(c, m_parent[u]);
    m_site[s] = c;
    m_site_location[s] = loc;
    m_site_normal[s] = m_surface.normal(loc);
    m_site_metric[s] = guarded_metric(Matrix3(m_metric(loc, to_point(c))), m_site_normal[s]);
    if constexpr(with_embedding) m_site_phi[s] = m_metric.embedding(loc, to_point(c));
    push_site(s, u);
  }

  // the feature sites of every curve sorted by arc length, with its anchors at 0 and L;
  // the spacing of the feature particles; the owners of the triangles
  void init_feature_sites()
  {
    const Surface_features& F = *m_fs->features;
    m_site_patch.assign(m_site.size(), 0);
    for(std::size_t s = 0; s < m_site.size(); ++s)
      m_site_patch[s] = s < m_fs->size() ? -1 : F.patch_of_face(m_surface.face_index(m_site_location[s].first));
    m_anchor_site.assign(F.anchors.size(), -1);
    m_curve_sites.assign(F.curves.size(), {});
    for(std::size_t k = 0; k < m_fs->size(); ++k)
    {
      if(m_fs->anchor[k] >= 0) m_anchor_site[m_fs->anchor[k]] = int(k);
      else m_curve_sites[m_fs->curve[k]].push_back(std::make_pair(m_fs->s[k], int(k)));
    }
    m_anchor_gap.assign(F.anchors.size(), std::numeric_limits<double>::infinity());
    for(std::size_t c = 0; c < F.curves.size(); ++c)
    {
      std::vector<std::pair<double, int> >& l = m_curve_sites[c];
      l.push_back(std::make_pair(0.0, m_anchor_site[F.curves[c].first_anchor]));
      l.push_back(std::make_pair(F.curves[c].length(), m_anchor_site[F.curves[c].last_anchor]));
      std::sort(l.begin(), l.end());
      m_anchor_gap[F.curves[c].first_anchor] = std::min(m_anchor_gap[F.curves[c].first_anchor], l[1].first - l[0].first);
      m_anchor_gap[F.curves[c].last_anchor] = std::min(m_anchor_gap[F.curves[c].last_anchor],
                                                       l[l.size() - 1].first - l[l.size() - 2].first);
    }
    m_fixed.assign(m_tv.size(), -1);
    for(std::size_t t = 0; t < m_tv.size(); ++t) m_fixed[t] = feature_owner(int(t));
  }

  // the arc length of vertex v on curve c, v a vertex of a piece of c whose other end is w
  double arc_length(int c, int v, int w) const
  {
    const int a = m_vanchor[v];
    if(a < 0) return m_vs[v];
    const Feature_curve& fc = m_fs->features->curves[c];
    if(fc.first_anchor != fc.last_anchor) return a == fc.first_anchor ? 0.0 : fc.length();
    // the seam of a loop: the end next to w
    return m_vanchor[w] < 0 && m_vs[w] > 0.5 * fc.length() ? fc.length() : 0.0;
  }

  // the feature site of curve c closest to arc length s
  int curve_owner(int c, double s) const
  {
    const std::vector<std::pair<double, int> >& l = m_curve_sites[c];
    auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(s, -1));
    if(it == l.end()) return l.back().second;
    if(it == l.begin()) return it->second;
    const auto prev = it - 1;
    return (s - prev->first) <= (it->first - s) ? prev->second : it->second;
  }

  // the feature particle triangle t belongs to: the anchor of a corner it touches, else the
  // owner of a piece of curve it has as an edge, else of a curve vertex it touches
  int feature_owner(int t) const
  {
    const Triple& v = m_tv[t];
    for(int k = 0; k < 3; ++k)
      if(m_vanchor[v[k]] >= 0) return m_anchor_site[m_vanchor[v[k]]];
    for(int k = 0; k < 3; ++k)
    {
      const int c = m_te[t][k];
      if(c < 0) continue;
      const int a = v[k], b = v[(k + 1) % 3];
      return curve_owner(c, 0.5 * (arc_length(c, a, b) + arc_length(c, b, a)));
    }
    for(int k = 0; k < 3; ++k)
      if(m_vcurve[v[k]] >= 0) return curve_owner(m_vcurve[v[k]], m_vs[v[k]]);
    return -1;
  }

  // the spacing of the feature particles next to triangle t, 0 if it touches no feature
  double feature_gap(int t) const
  {
    double g = std::numeric_limits<double>::infinity();
    for(int v : m_tv[t])
    {
      if(m_vanchor[v] >= 0) g = std::min(g, m_anchor_gap[m_vanchor[v]]);
      else if(m_vcurve[v] >= 0) g = std::min(g, local_gap(m_vcurve[v], m_vs[v]));
    }
    return std::isfinite(g) ? g : 0.0;
  }

  // the interval between the feature particles of curve c around arc length s
  double local_gap(int c, double s) const
  {
    const std::vector<std::pair<double, int> >& l = m_curve_sites[c];
    auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(s, -1));
    if(it == l.end()) --it;
    if(it == l.begin()) ++it;
    return it->first - (it - 1)->first;
  }

protected:
  const SurfaceTraits& m_surface;
  const MetricField& m_metric;
  // features
  const Feature_sites* m_fs = nullptr;
  std::vector<Triple> m_te;                // per triangle edge: its curve, or -1
  std::vector<int> m_vcurve, m_vanchor;    // per vertex: its curve (inside it) or -1, its anchor or -1
  std::vector<double> m_vs;                // arc length on its curve
  std::vector<std::vector<std::pair<double, int> > > m_curve_sites;
  std::vector<int> m_anchor_site;
  std::vector<double> m_anchor_gap;
  std::vector<int> m_fixed;                // per triangle: the feature particle it belongs to, or -1
  std::vector<int> m_site_patch;           // per site: its patch, -1 for a feature particle
  std::vector<char> m_confined;            // per site: a feature particle confined to its strip
  // refined mesh
  std::vector<Vector3> m_points;
  std::vector<Matrix3> m_vmetric;          // metric at the vertices (edge lengths)
  std::vector<Vector6> m_vphi;             // or their images, with an explicit embedding
  std::vector<Triple> m_tv, m_tn;
  std::vector<int> m_parent;
  // what classifying a small face needs, contiguous: its centroid and the upper triangle
  // (00 01 02 11 12 22) of its guarded metric at the centroid, or with an explicit
  // embedding the image phi of the centroid (72 bytes either way: a separate array of phi
  // cost 48 more per small face, 75 MB on the 50,000-particle 6D benchmark)
  struct Metric_face_data { Vector3 c = Vector3::Zero(); double g[6] = {0, 0, 0, 0, 0, 0}; };
  struct Embedding_face_data
  {
    Vector3 c = Vector3::Zero();
    Eigen::Matrix<double, 6, 1, Eigen::DontAlign> phi = Vector6::Zero();   // unaligned: no padding
  };
  typedef std::conditional_t<with_embedding, Embedding_face_data, Metric_face_data> Face_data;
  std::vector<Face_data> m_fdata;
  std::vector<Vector6> m_site_phi;         // phi of the sites (explicit embedding only)
  std::vector<char> m_unsplit;             // input faces never split (centroid at (1/3, 1/3, 1/3))
  // after `merge_flat_faces()` (else empty): per triangle, whether it covers merged input
  // faces (its parent is then the input face under its centroid, and the metric at a
  // point of it is taken in the input face under that point); the input's faces and
  // adjacency; per input face, the level-0 triangle it became or one next to where it was
  std::vector<char> m_merged;
  std::vector<Triple> m_in_tv, m_in_tn;
  std::vector<int> m_level0_of;
  std::size_t m_level0_size = 0;
  bool m_data_ready = false;
  bool m_degenerate = false;               // a bisection did not end (degenerate geometry)
  bool m_split_done = false;               // a triangle was split or sliced
  std::vector<int> m_lepp_stack;           // the path of lepp_bisect()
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
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_REFINED_SURFACE_H
