// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_MESH_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_MESH_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Fuzzy_ellipsoid.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Refined_surface.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/Kd_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/intersections.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The dual mesh as an indexed triangle set (vertex i = particle i), with the checks that
// decide whether it is a valid output (RVD_DUAL_NOTES.md, sections 4 and 5).

struct Dual_mesh
{
  std::vector<Vector3> points;     // the particles
  std::vector<Vector3> normals;    // input normal at each particle
  std::vector<Matrix3> metrics;    // guarded metric at each particle
  // the metric field at each particle, as the quality measures of Sec. 4.5 take it (the
  // post-pass with features measures angles in it), or empty
  std::vector<Matrix3> field_metrics;
  std::vector<Vector6> phi;        // its image by an explicit embedding (Sec. 4.4), or empty
  std::vector<std::array<int, 3> > triangles;
  // per triangle, a refined face at the junction it is dual to (where its regions meet),
  // or empty once the triangles no longer follow the junctions (post-pass)
  std::vector<int> junction_faces;
  // per particle, the input faces under its cell, `cell_faces[cell_first[i]]` to
  // `cell_faces[cell_first[i + 1]]` (or empty): the sheet of the input it stands on, as the
  // input's connectivity gives it
  std::vector<int> cell_first, cell_faces;
  // the rounds of the topology control (the validations of a dual that follows the
  // junctions) that found a triangle flipped against the input normal; from
  // `own_sheet_after_rounds` on, a triangle near a self-intersection of the input is judged
  // on its own sheet (`flipped_on_own_sheet()`).  Counted by `validate_dual()`, hence
  // mutable; copied with the mesh, so the post-pass judges as the last round did.  Before,
  // the insertions may fix it: CGAL's data set at 4,000 vertices (60 repair rounds at most)
  // has inputs that self-intersect and are valid after many such rounds, diplodocus 43,
  // camel without features 36 (`Dual.NoTriangleFacesAwayFromTheInputAtItsClosestPoint`),
  // mannequin-devil 30; the rule earlier turns those into meshes with triangles facing
  // away from the input at their closest point (camel, 10: 2).  bones and cow are valid
  // with the 15 rounds left (and with 10)
  mutable int rounds_with_flips = 0;
  int own_sheet_after_rounds = 45; // restricted_voronoi_dual(): 45 of 60, 3/4 of fewer
  bool judges_own_sheet() const { return rounds_with_flips >= own_sheet_after_rounds; }
  // the number of degenerate and flipped triangles that the last `validate_dual()` found
  // (all of them, not only the issues it returns), 0 when it did not get to the geometry:
  // the topology control goes on past its budget while this still falls
  // (`Dual_options::stall_rounds`)
  mutable std::size_t bad_triangles = 0;
  // with features: the features, the patch of each vertex (-1 for a feature particle) and
  // the feature edges of the output (consecutive particles of a curve, keys (min, max))
  const Surface_features* features = nullptr;
  const Feature_sites* feature_sites = nullptr;   // the curve and arc length of each feature particle
  std::vector<int> patch;
  std::vector<std::uint64_t> feature_edges;
  bool is_feature_edge(int a, int b) const;
};

inline std::uint64_t edge_key(int a, int b)
{
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

inline bool Dual_mesh::is_feature_edge(int a, int b) const
{
  return !feature_edges.empty()
         && std::binary_search(feature_edges.begin(), feature_edges.end(), edge_key(std::min(a, b), std::max(a, b)));
}

/// The checks of a conforming dual (with features): each feature curve is the chain of
/// output edges between its consecutive particles, and no triangle has two vertices in
/// different patches (it would straddle a feature).  Returns the problems found, the
/// particles to blame with each.
template <class Issue>
void validate_features(const Dual_mesh& m, const std::vector<std::uint64_t>& directed, std::vector<Issue>& issues,
                       std::size_t max_issues)
{
  if(m.patch.empty()) return;
  for(std::uint64_t e : m.feature_edges)
  {
    const int a = int(e >> 32), b = int(e & 0xffffffffu);
    if(!std::binary_search(directed.begin(), directed.end(), edge_key(a, b))
       && !std::binary_search(directed.begin(), directed.end(), edge_key(b, a)) && issues.size() < max_issues)
      issues.push_back(Issue{"the feature edge between particles " + std::to_string(a) + " and " + std::to_string(b)
                             + " is not an edge of the dual", {a, b}});
  }
  for(const auto& t : m.triangles)
  {
    int p = -1;
    for(int v : t)
    {
      if(m.patch[v] < 0) continue;
      if(p >= 0 && m.patch[v] != p && issues.size() < max_issues)
        issues.push_back(Issue{"a dual triangle straddles a feature", {t[0], t[1], t[2]}});
      p = m.patch[v];
    }
  }
}

/// Frey-Borouchaki quality G = 2 sqrt(3) S / (p h) of the triangle (a, b, c) measured in
/// the metric M (Sec. 4.5); lengths and area come from the Gram matrix in M, so no square
/// root of M is needed.
inline double metric_quality(const Vector3& a, const Vector3& b, const Vector3& c, const Matrix3& M)
{
  const Vector3 e1 = b - a, e2 = c - a, e3 = c - b;
  const double l1 = e1.dot(M * e1), l2 = e2.dot(M * e2), l3 = e3.dot(M * e3), g = e1.dot(M * e2);
  const double s = 0.5 * std::sqrt(std::max(0.0, l1 * l2 - g * g));
  const double r1 = std::sqrt(std::max(0.0, l1)), r2 = std::sqrt(std::max(0.0, l2)), r3 = std::sqrt(std::max(0.0, l3));
  const double p = 0.5 * (r1 + r2 + r3), h = std::max({r1, r2, r3});
  return p > 0.0 && h > 0.0 ? 2.0 * std::sqrt(3.0) * s / (p * h) : 0.0;
}

/// the quality G of the triangle (a, b, c) of R^6 (the 6D mode measures its triangles there)
inline double embedded_quality(const Vector6& a, const Vector6& b, const Vector6& c)
{
  const double r1 = (b - a).norm(), r2 = (c - a).norm(), r3 = (c - b).norm();
  const double s = 0.5 * twice_area_6d(b - a, c - a);
  const double p = 0.5 * (r1 + r2 + r3), h = std::max({r1, r2, r3});
  return p > 0.0 && h > 0.0 ? 2.0 * std::sqrt(3.0) * s / (p * h) : 0.0;
}

/// quality of the triangle (a, b, c) of `m` in the mean metric of its vertices (in R^6
/// with an explicit embedding), whatever its orientation
inline double triangle_quality(const Dual_mesh& m, int a, int b, int c)
{
  if(!m.phi.empty())
    return embedded_quality(m.phi[a], m.phi[b], m.phi[c]);
  return metric_quality(m.points[a], m.points[b], m.points[c], (m.metrics[a] + m.metrics[b] + m.metrics[c]) / 3.0);
}

/// quality of a triangle of `m` in the mean metric of its vertices (in R^6 with an explicit
/// embedding); negative (-1) when its normal disagrees with the input normals at its vertices
inline double signed_quality(const Dual_mesh& m, int a, int b, int c)
{
  const Vector3 n = (m.points[b] - m.points[a]).cross(m.points[c] - m.points[a]);
  if(!(n.dot(m.normals[a] + m.normals[b] + m.normals[c]) > 0.0)) return -1.0;
  return triangle_quality(m, a, b, c);
}

/// whether the input normals at the vertices of (a, b, c) are more than 60 degrees apart
/// (`crease_cosine`): the triangle spans a sharp rim, where the normal of a particle is
/// that of whichever small face of the rim it sits on, and says little about the triangle
inline bool spans_rim(const Dual_mesh& m, int a, int b, int c)
{
  return !(m.normals[a].dot(m.normals[b]) > crease_cosine && m.normals[b].dot(m.normals[c]) > crease_cosine
           && m.normals[c].dot(m.normals[a]) > crease_cosine);
}

/// Whether a surface traits class knows its self-intersections and its faces
/// (`compute_self_intersections()`, `crosses_another_face()`, `face_points()`, as
/// `Triangle_mesh_surface_traits` does).
template <typename Traits, typename = void>
struct Has_sheets : std::false_type {};
template <typename Traits>
struct Has_sheets<Traits, std::void_t<decltype(std::declval<const Traits&>().compute_self_intersections())> >
  : std::true_type {};

/// the squared distance from `p` to the triangle (a, b, c) (Ericson, Real-Time Collision
/// Detection, 5.1.5: the closest point by its Voronoi region)
inline double squared_distance_to_triangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c)
{
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  auto at = [&](double u, double v) { return (a + u * ab + v * ac - p).squaredNorm(); };
  if(d1 <= 0.0 && d2 <= 0.0) return at(0.0, 0.0);
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if(d3 >= 0.0 && d4 <= d3) return at(1.0, 0.0);
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return at(d1 / (d1 - d3), 0.0);
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if(d6 >= 0.0 && d5 <= d6) return at(0.0, 1.0);
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return at(0.0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1.0 - w, w);
  }
  const double den = va + vb + vc;
  return den > 0.0 ? at(vb / den, vc / den) : at(0.0, 0.0);
}

/// Near a self-intersection of the input, the closest point of the whole input to the
/// centroid `g` of a triangle of `m` may be on the other sheet, the one that crosses the
/// sheet of the triangle's vertices: there no output could agree with the input at the
/// closest point.  Once the topology control has failed `Dual_mesh::own_sheet_after_rounds`
/// rounds on flipped triangles (`validate_dual()` then computes the self-intersections of
/// `surface`), where that point, on face `closest_face`, is on a face that crosses another
/// and the triangle intersects that face, the triangle is judged on its own sheet: the input
/// faces under the
/// cells of its three vertices (`Dual_mesh::cell_faces`, which the front propagation
/// grew over the input's connectivity): it agrees if one of them that agrees is the closest
/// to the centroid (a tie: an edge or corner) or within 5 % of its longest edge (`l2`: its
/// square), as the walks are trusted in `input_agreement()` (man's hand: its sheet folds
/// over itself there, faces facing both ways within 0.4 % of the edge).  Returns whether it
/// disagrees with that sheet; `flipped` unchanged elsewhere.
template <class SurfaceTraits>
bool flipped_on_own_sheet(const Dual_mesh& m, const SurfaceTraits& surface, const std::array<int, 3>& vertices,
                          const Vector3& g, const Vector3& n, double l2, std::size_t closest_face, bool flipped)
{
  if constexpr(Has_sheets<SurfaceTraits>::value)
  {
    if(!flipped || !m.judges_own_sheet() || m.cell_first.empty() || !surface.self_intersections_computed()
       || !surface.crosses_another_face(closest_face))
      return flipped;
    // the triangle must pass through that face of the other sheet: one beside it, whose
    // centroid is only closer to the other sheet, becomes right when it shrinks, and the
    // repair inserts there.  Not enough alone: camel's lips (20 pairs of faces crossing at
    // the corners of its mouth) kept 2 triangles facing away with the rule from the first
    // flipped round on (3 with the face's plane instead of the face), and requiring that
    // the face cross one under the triangle's own cells kept them too: the insertions of
    // the rounds before the rule fix them (`Dual_mesh::own_sheet_after_rounds`)
    typedef typename SurfaceTraits::Point_3 P;
    typedef typename CGAL::Kernel_traits<P>::Kernel::Triangle_3 Triangle;
    auto point = [](const Vector3& x) { return P(x.x(), x.y(), x.z()); };
    const auto fp = surface.face_points(closest_face);
    const Triangle other(fp[0], fp[1], fp[2]);
    const Triangle own(point(m.points[vertices[0]]), point(m.points[vertices[1]]), point(m.points[vertices[2]]));
    if(other.is_degenerate() || own.is_degenerate() || !CGAL::do_intersect(own, other)) return flipped;
    thread_local std::vector<std::pair<double, int> > near;
    near.clear();
    for(int v : vertices)
      for(int i = m.cell_first[v]; i < m.cell_first[v + 1]; ++i)
      {
        const int f = m.cell_faces[i];
        const auto c = surface.face_points(std::size_t(f));
        near.emplace_back(squared_distance_to_triangle(g, SurfaceTraits::to_eigen(c[0]), SurfaceTraits::to_eigen(c[1]),
                                                       SurfaceTraits::to_eigen(c[2])), f);
      }
    if(near.empty()) return flipped;
    double best = std::numeric_limits<double>::infinity();
    for(const auto& x : near) best = std::min(best, x.first);
    const double reach = std::max(best * (1.0 + 1e-9), 0.0025 * l2);
    flipped = true;
    for(const auto& x : near)
      if(x.first <= reach && n.dot(surface.face_normal(std::size_t(x.second))) > 0.0) flipped = false;
#ifdef CGAL_ANISOTROPIC_PARTICLE_REMESHING_VERBOSE
    if(flipped)
      for(const auto& x : near)
        if(x.first <= best * (1.0 + 1e-9))
          std::fprintf(stderr, "own sheet: face %d at %g, cos %g (of %zu faces)\n", x.second, std::sqrt(x.first),
                       n.normalized().dot(surface.face_normal(std::size_t(x.second))), near.size());
#endif
  }
  return flipped;
}

/// How the triangle (a, b, c) of `m` agrees with the input: 0 it does, 1 it is degenerate,
/// 2 its normal disagrees with the input normal at the closest point of its centroid.
/// That point is first sought by walking from the locations of the three vertices
/// (`locations`); unless the three walks agree with the triangle and land within 5 % of
/// its longest edge from the centroid, the AABB tree gives the global closest point,
/// which decides (a triangle straddling a sharp rim reaches both sides).  When they do
/// and `other_sheets` (another sheet of the surface may be near: `near_facing_away()`),
/// the global closest point decides too if it is strictly closer than theirs.  Near a
/// self-intersection the triangle's own sheet decides (`flipped_on_own_sheet()`).
/// A location to walk to `g` from, for vertex `v` of `m`: its own, or when `g` is farther
/// than 16 heights of the input face under `v` (the smallest height: twice the area over
/// the longest edge), the end of a chain of walks to points of the segment from `v` to `g`
/// at most that far apart, so that every walk crosses few faces.  A walk of
/// `SurfaceTraits::project(q, hint)` gives up after 64 faces and asks the AABB tree, with
/// a bound as large as the distance from the hint: for the long, thin output triangles of
/// a strong stretch over a fine input (the unit square as a 160 x 160 grid under
/// diag(1000^2, 1), triangles 0.7 long over faces 0.006 high), most of the dual's and the
/// post-pass's time.  Nearer points (the output triangles of a smooth input, a few input
/// faces across) keep their own location: the same walk as before
template <class SurfaceTraits>
typename SurfaceTraits::Location walk_hint(const Dual_mesh& m, const SurfaceTraits& surface,
                                           const std::vector<typename SurfaceTraits::Location>& locations,
                                           int v, const Vector3& g)
{
  typename SurfaceTraits::Location hint = locations[v];
  const Vector3& p = m.points[v];
  const auto c = surface.face_points(surface.face_index(hint.first));
  const Vector3 c0 = SurfaceTraits::to_eigen(c[0]), c1 = SurfaceTraits::to_eigen(c[1]), c2 = SurfaceTraits::to_eigen(c[2]);
  const double longest = std::sqrt(std::max({(c1 - c0).squaredNorm(), (c2 - c1).squaredNorm(), (c0 - c2).squaredNorm()}));
  const double height = longest > 0.0 ? (c1 - c0).cross(c2 - c0).norm() / longest : 0.0;
  const double d = (g - p).norm();
  if(!(height > 0.0) || !(d > 16.0 * height)) return hint;
  const int n = int(std::min(64.0, std::ceil(d / (16.0 * height))));
  typedef typename SurfaceTraits::Point_3 P;
  for(int i = 1; i < n; ++i)
  {
    const Vector3 x = p + (double(i) / double(n)) * (g - p);
    hint = surface.project(P(x.x(), x.y(), x.z()), hint).second;
  }
  return hint;
}

template <class SurfaceTraits>
int input_agreement(const Dual_mesh& m, const SurfaceTraits& surface,
                    const std::vector<typename SurfaceTraits::Location>& locations, int ia, int ib, int ic,
                    bool other_sheets = true)
{
  const Vector3 &a = m.points[ia], &b = m.points[ib], &c = m.points[ic];
  const Vector3 n = (b - a).cross(c - a);
  const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if(!(n.norm() > 1e-12 * l2)) return 1;
  typedef typename SurfaceTraits::Point_3 P;
  const Vector3 g = (a + b + c) / 3.0;
  const P q(g.x(), g.y(), g.z());
  bool sure = true;
  double walked = std::numeric_limits<double>::infinity();   // the closest of the walks' points
  for(int v : {ia, ib, ic})
  {
    const auto pl = surface.project(q, walk_hint(m, surface, locations, v, g));
    const double dl = (g - Vector3(pl.first.x(), pl.first.y(), pl.first.z())).squaredNorm();
    sure = n.dot(surface.normal(pl.second)) > 0.0 && dl <= 0.0025 * l2;
    if(!sure) break;
    walked = std::min(walked, dl);
  }
  bool flipped = false;
  std::size_t closest_face = 0;   // the face of the global closest point, when it decides
  if(!sure)
  {
    const auto pg = surface.project(q);
    flipped = !(n.dot(surface.normal(pg.second)) > 0.0);
    closest_face = surface.face_index(pg.second.first);
  }
  else if(other_sheets)
  {
    // The walks find a closest point of the sheet the vertices are on; another sheet can
    // be closer still (a thin part, the two lips of a hairpin fold: camel's mouth, 0.00064
    // apart), and an independent check takes the global closest point.  That one decides
    // when it is strictly closer (a tie is an edge or corner of the input, whose faces
    // include the walks' one, which agrees)
    const auto pg = surface.project(q);
    const double dg = (g - Vector3(pg.first.x(), pg.first.y(), pg.first.z())).squaredNorm();
    flipped = dg < (1.0 - 1e-9) * walked && !(n.dot(surface.normal(pg.second)) > 0.0);
    closest_face = surface.face_index(pg.second.first);
  }
  flipped = flipped_on_own_sheet(m, surface, {{ia, ib, ic}}, g, n, l2, closest_face, flipped);
  if(flipped)
  {
#ifdef CGAL_ANISOTROPIC_PARTICLE_REMESHING_VERBOSE
    const auto pl = surface.project(q);
    std::fprintf(stderr, "flipped: centroid %g %g %g  cos %g  dist/l %g  l %g\n", g.x(), g.y(), g.z(),
                 n.normalized().dot(surface.normal(pl.second)),
                 std::sqrt((g - Vector3(pl.first.x(), pl.first.y(), pl.first.z())).squaredNorm() / l2), std::sqrt(l2));
    for(int v : {ia, ib, ic})
      std::fprintf(stderr, "  vertex %d (patch %d) at %g %g %g\n", v, m.patch.empty() ? 0 : m.patch[v],
                   m.points[v].x(), m.points[v].y(), m.points[v].z());
#endif
    return 2;
  }
  return 0;
}

/// Per vertex of `m`: whether a particle whose normal is at 90 degrees or more to its own
/// lies within twice its longest edge or twice the median of the vertices' longest edges,
/// whichever is longer, measured in its guarded metric (a thin part, a fold, a crease of
/// 90 degrees or more, another component).  Only near such a particle can another sheet of
/// the input be closer to a triangle than the sheet of its vertices (the other sheet holds
/// particles at about the spacing of the metric, and it is closer than 5 % of the
/// triangle's longest edge; the median covers the small triangles of inserted particles:
/// camel's mouth, edges of 0.001 where the other lip's particles are 0.003 away), so only
/// there does the validation ask the global closest point of a triangle whose vertices'
/// walks agree: a smooth input (the ellipsoid) never builds the AABB tree for it.  A
/// Kd-tree of the particles, one ellipsoid per vertex (a sphere, in lengths, where the
/// metric is singular).
template <class ConcurrencyTag>
std::vector<char> near_facing_away(const Dual_mesh& m)
{
  typedef CGAL::Simple_cartesian<double> SC;
  typedef SC::Point_3 Tree_point;
  typedef CGAL::Pointer_property_map<Tree_point>::const_type Tree_point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Tree_point_map, CGAL::Search_traits_3<SC> > Tree_traits;
  typedef CGAL::Kd_tree<Tree_traits, CGAL::Sliding_midpoint<Tree_traits>, CGAL::Tag_true, CGAL::Tag_true> Tree;
  struct Access
  {
    const std::vector<Vector3>* pts;
    const Vector3& operator()(std::size_t i) const { return (*pts)[i]; }
  };
  const std::size_t n = m.points.size();
  // squared longest incident edge, in the vertex's metric if it has full rank
  std::vector<char> full(n, 0);
  for(std::size_t i = 0; i < n; ++i) full[i] = i < m.metrics.size() && m.metrics[i].determinant() > 0.0;
  std::vector<double> reach(n, 0.0);
  for(const auto& t : m.triangles)
    for(int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      const Vector3 e = m.points[a] - m.points[b];
      reach[a] = std::max(reach[a], full[a] ? e.dot(m.metrics[a] * e) : e.squaredNorm());
      reach[b] = std::max(reach[b], full[b] ? e.dot(m.metrics[b] * e) : e.squaredNorm());
    }
  std::vector<double> sorted(reach);
  const double median = sorted.empty() ? 0.0 : (std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end()), sorted[n / 2]);
  std::vector<Tree_point> tp(n);
  for(std::size_t i = 0; i < n; ++i) tp[i] = Tree_point(m.points[i].x(), m.points[i].y(), m.points[i].z());
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n),
            typename Tree::Splitter(), Tree_traits(Tree_point_map(tp.data())));
  tree.build();
  const Access access{&m.points};
  std::vector<char> near(n, 0);
  parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t v) {
    if(!(reach[v] > 0.0)) return;
    std::vector<std::size_t> out;
    Fuzzy_ellipsoid<Tree_traits, Access> q(m.points[v], full[v] ? m.metrics[v] : Matrix3::Identity(),
                                           2.0 * std::sqrt(std::max(reach[v], median)), access);
    tree.search(std::back_inserter(out), q);
    for(std::size_t j : out)
      if(j != v && !(m.normals[j].dot(m.normals[v]) > 0.0)) { near[v] = 1; break; }
  }, 64);
  return near;
}

/// a problem of the dual, with the particles (dual vertices) whose regions are to blame
struct Dual_issue
{
  std::string reason;
  std::vector<int> blame;
  int at_face = -1;   // a refined face where a particle is to be inserted, if known
  bool geometric = false;   // a degenerate or flipped triangle (the topology is right)
};

/// counts the vertices, boundary loops and Euler characteristic of each connected
/// component of `m` (components are numbered by their smallest vertex)
struct Dual_components
{
  std::vector<int> component;   // per vertex, -1 if isolated
  std::vector<long> euler;
  std::vector<int> loops;
};

inline Dual_components dual_components(const Dual_mesh& m, const std::vector<std::uint64_t>& directed)
{
  const int nv = int(m.points.size());
  std::vector<int> uf(nv);
  for(int i = 0; i < nv; ++i) uf[i] = i;
  auto find = [&](int x) { while(uf[x] != x) { uf[x] = uf[uf[x]]; x = uf[x]; } return x; };
  for(const auto& t : m.triangles)
    for(int k = 1; k < 3; ++k)
    {
      const int a = find(t[0]), b = find(t[k]);
      if(a != b) uf[std::max(a, b)] = std::min(a, b);
    }
  Dual_components dc;
  dc.component.assign(nv, -1);
  std::vector<int> id(nv, -1), used(nv, 0);
  for(const auto& t : m.triangles) for(int v : t) used[v] = 1;
  int nc = 0;
  for(int v = 0; v < nv; ++v)
  {
    if(!used[v]) continue;
    const int r = find(v);
    if(id[r] < 0) id[r] = nc++;
    dc.component[v] = id[r];
  }
  dc.euler.assign(nc, 0);
  dc.loops.assign(nc, 0);
  for(int v = 0; v < nv; ++v) if(used[v]) ++dc.euler[dc.component[v]];
  std::vector<long> half(nc, 0);
  std::vector<int> bnext(nv, -1);
  for(const auto& t : m.triangles)
  {
    const int c = dc.component[t[0]];
    ++dc.euler[c];
    for(int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      const bool border = !std::binary_search(directed.begin(), directed.end(), edge_key(b, a));
      half[c] += border ? 2 : 1;
      if(border) bnext[a] = b;
    }
  }
  for(int c = 0; c < nc; ++c) dc.euler[c] -= half[c] / 2;
  std::vector<char> seen(nv, 0);
  for(int v = 0; v < nv; ++v)
  {
    if(bnext[v] < 0 || seen[v]) continue;
    ++dc.loops[dc.component[v]];
    for(int w = v; w >= 0 && !seen[w]; w = bnext[w]) seen[w] = 1;
  }
  return dc;
}

/// Checks that `m` is a valid output: every particle used, no repeated vertex, no edge
/// used twice in the same direction (so edges are manifold and orientations consistent),
/// no duplicate triangle, one fan around every vertex, and the same components, Euler
/// characteristics and boundary loops as the input (`site_component`: input component of
/// each particle).  With `surface`, also no degenerate triangle and no triangle whose
/// normal disagrees with the input normal at the closest point of its centroid
/// (`input_agreement()`), that point taken on the whole input where another sheet may be
/// near (`near_facing_away()`), as an independent check takes it.
/// Returns at most `max_issues` problems (empty: valid).
template <class ConcurrencyTag, class SurfaceTraits>
std::vector<Dual_issue> validate_dual(const Dual_mesh& m, const Surface_topology& input,
                                      const std::vector<int>& site_component,
                                      const SurfaceTraits* surface,
                                      const std::vector<typename SurfaceTraits::Location>* locations,
                                      std::size_t max_issues = 16)
{
  std::vector<Dual_issue> issues;
  auto add = [&](std::string r, std::vector<int> b) {
    if(issues.size() < max_issues) issues.push_back(Dual_issue{std::move(r), std::move(b)}); };
  const int nv = int(m.points.size());
  m.bad_triangles = 0;
  if(m.triangles.empty()) { add("the dual has no triangle", {}); return issues; }
  // repeated vertices, directed edges, duplicates
  std::vector<std::uint64_t> directed;
  std::vector<std::array<int, 3> > sorted;
  directed.reserve(3 * m.triangles.size());
  for(const auto& t : m.triangles)
  {
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    { add("a dual triangle repeats a vertex", {t[0], t[1], t[2]}); continue; }
    for(int k = 0; k < 3; ++k) directed.push_back(edge_key(t[k], t[(k + 1) % 3]));
    std::array<int, 3> s = t;
    std::sort(s.begin(), s.end());
    sorted.push_back(s);
  }
  std::sort(directed.begin(), directed.end());
  for(std::size_t i = 1; i < directed.size(); ++i)
    if(directed[i] == directed[i - 1])
      add("non-manifold or inconsistently oriented dual edge (" + std::to_string(directed[i] >> 32) + ", "
          + std::to_string(directed[i] & 0xffffffffu) + ")", {int(directed[i] >> 32), int(directed[i] & 0xffffffffu)});
  std::sort(sorted.begin(), sorted.end());
  for(std::size_t i = 1; i < sorted.size(); ++i)
    if(sorted[i] == sorted[i - 1])
      add("duplicate dual triangle", {sorted[i][0], sorted[i][1], sorted[i][2]});
  if(!issues.empty()) return issues;
  // one fan around each vertex: the link edges (x -> y) of its triangles (v, x, y) are unique
  // by now, so the link is one path or one cycle iff walking it covers every edge
  std::vector<int> first(nv + 1, 0);
  for(const auto& t : m.triangles) for(int v : t) ++first[v + 1];
  for(int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<std::pair<int, int> > link(first[nv]);
  {
    std::vector<int> pos(first.begin(), first.end() - 1);
    for(const auto& t : m.triangles)
      for(int k = 0; k < 3; ++k) link[pos[t[k]]++] = std::make_pair(t[(k + 1) % 3], t[(k + 2) % 3]);
  }
  for(int v = 0; v < nv; ++v)
  {
    const int b = first[v], e = first[v + 1];
    if(b == e) { add("particle " + std::to_string(v) + " has no dual triangle", {v}); continue; }
    std::sort(link.begin() + b, link.begin() + e);
    // a link vertex without incoming edge starts the path (at most one may exist)
    int start = link[b].first, starts = 0;
    for(int i = b; i < e; ++i)
    {
      bool incoming = false;
      for(int j = b; j < e; ++j) if(link[j].second == link[i].first) { incoming = true; break; }
      if(!incoming) { start = link[i].first; ++starts; }
    }
    int count = 0;
    for(int x = start; count <= e - b; ++count)
    {
      auto it = std::lower_bound(link.begin() + b, link.begin() + e, std::make_pair(x, -1));
      if(it == link.begin() + e || it->first != x) break;
      x = it->second;
      if(x == start) { ++count; break; }
    }
    if(starts > 1 || count != e - b)
      add("the dual is not manifold at particle " + std::to_string(v), {v});
  }
  validate_features(m, directed, issues, max_issues);
  if(!issues.empty()) return issues;
  // geometry: degenerate and flipped triangles
  if(surface != nullptr)
  {
    std::vector<char> bad(m.triangles.size(), 0);
    const std::vector<char> near = near_facing_away<ConcurrencyTag>(m);
    auto check = [&](std::size_t i) {
      const auto& t = m.triangles[i];
      bad[i] = char(input_agreement(m, *surface, *locations, t[0], t[1], t[2], near[t[0]] || near[t[1]] || near[t[2]]));
    };
    parallel_for_each_index<ConcurrencyTag>(m.triangles.size(), check);
    if constexpr(Has_sheets<SurfaceTraits>::value)
      if(!m.junction_faces.empty() && !m.judges_own_sheet() && std::find(bad.begin(), bad.end(), char(2)) != bad.end())
      {
        // a round of the topology control with a flipped triangle: the repair inserts
        // there, which fixes a triangle that only reaches across a thin part or a fold
        // (camel's lips).  Once it has failed `own_sheet_after_rounds` rounds, the input may
        // self-intersect there: only then is it worth knowing (a clean input that passes
        // never pays for it), and the flipped ones are judged again
        if(++m.rounds_with_flips >= m.own_sheet_after_rounds)
        {
          surface->compute_self_intersections();
          for(std::size_t i = 0; i < bad.size(); ++i)
            if(bad[i] == 2) check(i);
        }
      }
    m.bad_triangles = std::size_t(bad.size() - std::size_t(std::count(bad.begin(), bad.end(), char(0))));
    for(std::size_t i = 0; i < bad.size(); ++i)
      if(bad[i])
      {
        const auto& t = m.triangles[i];
        const bool added = issues.size() < max_issues;
        add(bad[i] == 1 ? "degenerate dual triangle" : "dual triangle flipped against the input normal",
            {t[0], t[1], t[2]});
        if(added) issues.back().geometric = true;
        // insert at the junction itself: it splits the triangle where the surface folds.
        // Beyond max_issues the last issue takes the junction of the last bad triangle: the
        // repairs of the data set were measured so (mannequin-devil, without features, fails
        // when it keeps its own)
        if(i < m.junction_faces.size() && !issues.empty()) issues.back().at_face = m.junction_faces[i];
      }
    if(!issues.empty()) return issues;
  }
  // topology, component by component
  const Dual_components dc = dual_components(m, directed);
  const std::size_t nic = input.number_of_components();
  std::vector<int> out_of_in(nic, -1);
  std::vector<std::vector<int> > members(dc.euler.size());
  for(int v = 0; v < nv; ++v) members[dc.component[v]].push_back(v);
  for(std::size_t c = 0; c < dc.euler.size(); ++c)
  {
    const int ic = site_component[members[c].front()];
    for(int v : members[c])
      if(site_component[v] != ic) { add("a dual component joins two input components", members[c]); return issues; }
    if(out_of_in[ic] >= 0) { add("input component " + std::to_string(ic) + " gives several dual components", members[c]); continue; }
    out_of_in[ic] = int(c);
    if(dc.euler[c] != input.euler[ic] || dc.loops[c] != input.boundary_loops[ic])
      add("dual component of input component " + std::to_string(ic) + " has Euler characteristic "
          + std::to_string(dc.euler[c]) + " and " + std::to_string(dc.loops[c]) + " boundary loops, the input "
          + std::to_string(input.euler[ic]) + " and " + std::to_string(input.boundary_loops[ic]), members[c]);
  }
  for(std::size_t ic = 0; ic < nic; ++ic)
    if(out_of_in[ic] < 0) add("input component " + std::to_string(ic) + " has no dual triangle", {});
  return issues;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_MESH_H
