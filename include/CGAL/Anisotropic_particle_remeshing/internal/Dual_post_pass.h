// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_POST_PASS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_POST_PASS_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Dual_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Refined_surface.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The post-pass of RVD_DUAL_NOTES.md, section 4: metric edge flips and guarded
// metric-weighted smoothing.  Neither changes the vertex count or the topology.

/// What the post-pass asks the input where the vertex normals cannot tell: at sharp rims
/// (see `flip_edges()`)
template <class SurfaceTraits>
struct Surface_flip_guard
{
  const Dual_mesh& m;
  const SurfaceTraits& surface;
  const std::vector<typename SurfaceTraits::Location>& locations;

  /// the triangle agrees with the input normal at the closest point of its centroid
  bool agrees(int a, int b, int c) const { return input_agreement(m, surface, locations, a, b, c) == 0; }

  /// the edge (c, d) leaves the surface: its midpoint is farther from the surface than
  /// 10 % of its length.  A chord of length L of a surface of curvature kappa stays within
  /// its sagitta L^2 kappa / 8 of it, under 10 % of L while L kappa < 0.8, and an edge
  /// around a sharp rim stays close to the rim; an edge through a thin part of thickness t,
  /// offset h along it, is t / (2 sqrt(t^2 + h^2)) of its length away (16 % for the
  /// flattened sphere of the test ThinPartIsNotCrossed).  With 5 %, blade (4,000 vertices)
  /// lost the flips around its rims (theta_min 2.6 isotropic, 0.1 anisotropic, against 8.9
  /// and 8.6 with 10 %).
  bool joins_sheets(int c, int d) const
  {
    typedef typename SurfaceTraits::Point_3 P;
    const Vector3 mid = 0.5 * (m.points[c] + m.points[d]);
    const double d2 = surface.squared_distance(P(mid.x(), mid.y(), mid.z()));
    return d2 > 0.01 * (m.points[d] - m.points[c]).squaredNorm();
  }

  /// the quality of (a, b, c) if it is oriented like the input, else -1: the vertex
  /// normals decide (`signed_quality()`), unless the triangle spans a sharp rim, where the
  /// input normal at its closest point does
  double quality(int a, int b, int c) const
  {
    if(spans_rim(m, a, b, c))
      return agrees(a, b, c) ? triangle_quality(m, a, b, c) : -1.0;
    return signed_quality(m, a, b, c);
  }
};

/// whether the angle of a triangle at its vertex `o` is the input's: `o` is an anchor of
/// the features and `p` and `q` are particles of two curves that end at it, so that the
/// angle is the one between the curves there, whatever the places of `p` and `q` on them
inline bool forced_corner_angle(const Dual_mesh& m, int o, int p, int q)
{
  if(m.feature_sites == nullptr || m.features == nullptr) return false;
  const Feature_sites& fs = *m.feature_sites;
  const std::size_t n = fs.size();
  if(std::size_t(o) >= n || std::size_t(p) >= n || std::size_t(q) >= n) return false;
  const int a = fs.anchor[std::size_t(o)];
  if(fs.curve[std::size_t(o)] >= 0 || a < 0) return false;
  auto ends_at_o = [&](int v) {
    const int c = fs.curve[std::size_t(v)];
    if(c < 0) return false;
    const Feature_curve& fc = m.features->curves[std::size_t(c)];
    return fc.first_anchor == a || fc.last_anchor == a; };
  return fs.curve[std::size_t(p)] != fs.curve[std::size_t(q)] && ends_at_o(p) && ends_at_o(q);
}

/// whether the feature vertices `x` and `y` of `m` lie on one feature curve (two of its
/// particles, one of them an anchor it ends at, or the two anchors it joins) without being
/// consecutive on it: an edge between them is a chord that skips a part of the curve, and
/// its triangle with a particle it skips has its three vertices on the curve (see
/// `flip_edges()`)
inline bool chord_of_one_curve(const Dual_mesh& m, int x, int y)
{
  if(m.feature_sites == nullptr || m.features == nullptr || x == y) return false;
  const Feature_sites& fs = *m.feature_sites;
  if(std::size_t(x) >= fs.size() || std::size_t(y) >= fs.size() || m.is_feature_edge(x, y)) return false;
  const std::vector<Feature_curve>& curves = m.features->curves;
  auto ends_at = [&](int c, int a) {
    return a >= 0 && (curves[std::size_t(c)].first_anchor == a || curves[std::size_t(c)].last_anchor == a); };
  const int cx = fs.curve[std::size_t(x)], cy = fs.curve[std::size_t(y)];
  if(cx >= 0 && cy >= 0) return cx == cy;
  if(cx >= 0) return ends_at(cx, fs.anchor[std::size_t(y)]);
  if(cy >= 0) return ends_at(cy, fs.anchor[std::size_t(x)]);
  const int ax = fs.anchor[std::size_t(x)], ay = fs.anchor[std::size_t(y)];
  if(ax < 0 || ay < 0) return false;
  for(std::size_t c = 0; c < curves.size(); ++c)
    if(ends_at(int(c), ax) && ends_at(int(c), ay)) return true;
  return false;
}

/// whether one of the angles of triangle `t` is the input's (forced_corner_angle())
inline bool has_forced_angle(const Dual_mesh& m, const std::array<int, 3>& t)
{
  for(int k = 0; k < 3; ++k)
    if(forced_corner_angle(m, t[k], t[(k + 1) % 3], t[(k + 2) % 3])) return true;
  return false;
}

/// the smallest angle (degrees) of the triangle (a, b, c) of `m` as the quality measures
/// of Sec. 4.5 take it: in the mean of the metric field at its vertices
/// (`Dual_mesh::field_metrics`; the guarded metrics when it is empty; in R^6 with an
/// explicit embedding); with `free_only`, of the angles that are not the input's
/// (forced_corner_angle(); infinity when none is left).  The normal part of the guarded
/// metrics, lambda_max along each vertex normal, counts the component of an edge along the
/// normals of its ends, large at a crease, where a curve particle's normal is not the
/// patch's (couplingdown, curvature metric, 4,000 vertices: a triangle next to a curve of
/// 13.2 degrees in the measure had more than 18.3 in the guarded metrics, and one of 37.4
/// had 18.3, so the post-pass raised the wrong triangles).
inline double triangle_min_angle(const Dual_mesh& m, int a, int b, int c, bool free_only = false)
{
  const int v[3] = {a, b, c};
  double cmax = -1.0;   // the cosine of the smallest angle
  bool any = false;
  const std::vector<Matrix3>& metrics = m.field_metrics.empty() ? m.metrics : m.field_metrics;
  const Matrix3 M = (metrics[a] + metrics[b] + metrics[c]) / 3.0;
  for(int k = 0; k < 3; ++k)
  {
    const int o = v[k], p = v[(k + 1) % 3], q = v[(k + 2) % 3];
    double dot, l1, l2;
    if(!m.phi.empty())
    {
      const Vector6 e1 = m.phi[p] - m.phi[o], e2 = m.phi[q] - m.phi[o];
      dot = e1.dot(e2); l1 = e1.squaredNorm(); l2 = e2.squaredNorm();
    }
    else
    {
      const Vector3 e1 = m.points[p] - m.points[o], e2 = m.points[q] - m.points[o];
      dot = e1.dot(M * e2); l1 = e1.dot(M * e1); l2 = e2.dot(M * e2);
    }
    if(!(l1 > 0.0 && l2 > 0.0)) return 0.0;
    if(free_only && forced_corner_angle(m, o, p, q)) continue;
    any = true;
    cmax = std::max(cmax, dot / std::sqrt(l1 * l2));
  }
  if(!any) return std::numeric_limits<double>::infinity();
  return std::acos(std::clamp(cmax, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

/// Flips an interior edge when the smaller metric quality G of its two triangles grows,
/// both new triangles keep their orientation against the input normals and the new edge
/// does not exist yet.  Each triangle is measured in the mean metric of its own vertices
/// (Sec. 4.5), so a flip strictly raises the sorted vector of qualities and the passes
/// terminate.  The first pass visits every edge, the next ones only the edges near a
/// flip.  Edges with an endpoint or an opposite vertex marked in `frozen` (if not empty)
/// are left alone, and no flip creates an edge through a thin part (see below).
///
/// The input decides where the vertex normals cannot (`guard`, on the same mesh `m`): the
/// orientation of a triangle that spans a sharp rim (`spans_rim()`) is that of
/// `guard.agrees(a, b, c)`, and an edge between vertices of opposite normals is created
/// unless `guard.joins_sheets(c, d)` (on a rim, the normals of two particles can be
/// opposite while the edge between them lies on the surface).  Returns the number of flips.
///
/// With `kept_angle` > 0, a flip must also keep the smallest angle of the two triangles
/// (in the metric, degrees, the input's angles left out: `triangle_min_angle()`) at or
/// above the smaller of its value before and `kept_angle`: after the moves of
/// `improve_worst_stars()`, a flip for G alone undid their angles (couplingdown, 4,000
/// vertices: a triangle of 13.2 degrees next to a curve, none below 16.5 before the flips).
///
/// A flip that makes a chord of a feature curve (`chord_of_one_curve()`) between two
/// triangles of positive quality must also raise their smallest angle as
/// `triangle_min_angle()` takes it, in every pass: the triangle of the chord and the
/// particle it skips lies along the curve, and where the curve bends along the normals (a
/// ridge) the normal part of the guarded metrics counts that bend as its height, so that G
/// calls it fair.  lion-head (curvature metric, 4,000 vertices): the first flips made the
/// chord 108-110 over particle 109 (G of the pair 0.182 -> 0.196, its smallest angle in the
/// metric field 20.5 -> 5.9 degrees), then 108-15 to the corner at the end of the curve;
/// the four vertices 108, 109, 110, 15 of the curve kept two triangles of 7.5 and 4.7
/// degrees to the end (theta_min 4.7; 22.4 without those flips).
template <class SurfaceTraits>
std::size_t flip_edges(Dual_mesh& m, int passes, const std::vector<char>& frozen,
                       const Surface_flip_guard<SurfaceTraits>& guard, double kept_angle = 0.0)
{
  auto is_frozen = [&](int v) { return !frozen.empty() && frozen[std::size_t(v)] != 0; };
  auto quality = [&](int a, int b, int c) { return guard.quality(a, b, c); };
  const int nt = int(m.triangles.size());
  std::unordered_map<std::uint64_t, int> tri_of;   // directed edge -> triangle
  tri_of.reserve(4 * m.triangles.size());
  std::vector<double> q(nt);
  for(int t = 0; t < nt; ++t)
  {
    const auto& v = m.triangles[t];
    q[t] = quality(v[0], v[1], v[2]);
    for(int k = 0; k < 3; ++k) tri_of[edge_key(v[k], v[(k + 1) % 3])] = t;
  }
  auto third = [&](int t, int a, int b) {
    for(int v : m.triangles[t]) if(v != a && v != b) return v;
    return -1; };
  std::vector<int> work(nt), next, stamp(nt, -1);
  for(int t = 0; t < nt; ++t) work[t] = t;
  std::size_t flips = 0;
  auto push = [&](int t, int pass) {
    if(stamp[t] == pass) return;
    stamp[t] = pass;
    next.push_back(t);
    for(int k = 0; k < 3; ++k)
    {
      const auto it = tri_of.find(edge_key(m.triangles[t][(k + 1) % 3], m.triangles[t][k]));
      if(it != tri_of.end() && stamp[it->second] != pass) { stamp[it->second] = pass; next.push_back(it->second); }
    } };
  for(int pass = 0; pass < passes && !work.empty(); ++pass)
  {
    next.clear();
    for(int t1 : work)
      for(int k = 0; k < 3; ++k)
      {
        const int a = m.triangles[t1][k], b = m.triangles[t1][(k + 1) % 3];
        if(pass == 0 && a > b) continue;   // the first pass sees every edge from both sides
        const auto it = tri_of.find(edge_key(b, a));
        if(it == tri_of.end()) continue;
        const int t2 = it->second, c = third(t1, a, b), d = third(t2, a, b);
        const double old_q = std::min(q[t1], q[t2]) + 1e-9;
        if(c == d) continue;
        if(is_frozen(a) || is_frozen(b) || is_frozen(c) || is_frozen(d)) continue;
        // a feature edge stays, and no edge joins two patches
        if(m.is_feature_edge(a, b)) continue;
        if(!m.patch.empty() && m.patch[c] >= 0 && m.patch[d] >= 0 && m.patch[c] != m.patch[d]) continue;
        // never join the two sides of a thin part (their cells do not meet either)
        if(!(m.normals[c].dot(m.normals[d]) > thin_part_cosine) && guard.joins_sheets(c, d)) continue;
        const double q1 = quality(c, a, d);
        if(!(q1 > 0.0 && q1 > old_q)) continue;
        const double q2 = quality(d, b, c);
        if(!(q2 > 0.0 && q2 > old_q)) continue;
        if(tri_of.count(edge_key(c, d)) || tri_of.count(edge_key(d, c))) continue;
        // a chord of a curve only where it raises the angles as the measures take them (or
        // repairs an orientation; see above)
        if(chord_of_one_curve(m, c, d) && q[t1] > 0.0 && q[t2] > 0.0)
        {
          const double before = std::min(triangle_min_angle(m, a, b, c, true), triangle_min_angle(m, b, a, d, true));
          const double after = std::min(triangle_min_angle(m, c, a, d, true), triangle_min_angle(m, d, b, c, true));
          if(!(after > before)) continue;
        }
        if(kept_angle > 0.0)
        {
          const double before = std::min(triangle_min_angle(m, a, b, c, true), triangle_min_angle(m, b, a, d, true));
          const double after = std::min(triangle_min_angle(m, c, a, d, true), triangle_min_angle(m, d, b, c, true));
          if(after < std::min(before, kept_angle)) continue;
        }
        for(int j = 0; j < 3; ++j)
        {
          tri_of.erase(edge_key(m.triangles[t1][j], m.triangles[t1][(j + 1) % 3]));
          tri_of.erase(edge_key(m.triangles[t2][j], m.triangles[t2][(j + 1) % 3]));
        }
        m.triangles[t1] = {{c, a, d}};
        m.triangles[t2] = {{d, b, c}};
        q[t1] = q1; q[t2] = q2;
        for(int j = 0; j < 3; ++j)
        {
          tri_of[edge_key(m.triangles[t1][j], m.triangles[t1][(j + 1) % 3])] = t1;
          tri_of[edge_key(m.triangles[t2][j], m.triangles[t2][(j + 1) % 3])] = t2;
        }
        push(t1, pass); push(t2, pass);
        ++flips;
        break;   // triangle t1 changed: move on
      }
    std::sort(next.begin(), next.end());
    work.swap(next);
  }
  return flips;
}

/// area of the triangle (a, b, c) mapped by sqrt(M), from its Gram matrix in M
inline double metric_area(const Vector3& a, const Vector3& b, const Vector3& c, const Matrix3& M)
{
  const Vector3 e1 = b - a, e2 = c - a;
  const double l1 = e1.dot(M * e1), l2 = e2.dot(M * e2), g = e1.dot(M * e2);
  return 0.5 * std::sqrt(std::max(0.0, l1 * l2 - g * g));
}

/// The triangles around each vertex of `m` (CSR: those of v are triangles[first[v] ..
/// first[v + 1] - 1]) and the vertices that the smoothing passes leave in place: those on
/// a border of the dual and the feature particles (they stay on their curves)
struct Vertex_stars
{
  std::vector<int> first, triangles;
  std::vector<char> fixed;

  explicit Vertex_stars(const Dual_mesh& m)
  {
    const int nv = int(m.points.size());
    first.assign(std::size_t(nv) + 1, 0);
    for(const auto& t : m.triangles) for(int v : t) ++first[std::size_t(v) + 1];
    for(int v = 0; v < nv; ++v) first[std::size_t(v) + 1] += first[std::size_t(v)];
    triangles.resize(std::size_t(first[std::size_t(nv)]));
    std::vector<int> pos(first.begin(), first.end() - 1);
    for(std::size_t t = 0; t < m.triangles.size(); ++t)
      for(int v : m.triangles[t]) triangles[std::size_t(pos[std::size_t(v)]++)] = int(t);
    std::vector<std::uint64_t> directed;
    for(const auto& t : m.triangles)
      for(int k = 0; k < 3; ++k) directed.push_back(edge_key(t[k], t[(k + 1) % 3]));
    std::sort(directed.begin(), directed.end());
    fixed.assign(std::size_t(nv), 0);
    for(const auto& t : m.triangles)
      for(int k = 0; k < 3; ++k)
        if(!std::binary_search(directed.begin(), directed.end(), edge_key(t[(k + 1) % 3], t[k])))
          fixed[std::size_t(t[k])] = fixed[std::size_t(t[(k + 1) % 3])] = 1;
    for(int v = 0; v < nv && !m.patch.empty(); ++v)
      if(m.patch[std::size_t(v)] < 0) fixed[std::size_t(v)] = 1;
  }
};

/// Moves every interior vertex a fraction `step` toward the metric-weighted centroid of
/// its neighbours, x* = (sum M_ij)^-1 sum M_ij x_j with M_ij the mean of the two vertex
/// metrics (the minimizer of the sum of squared metric edge lengths), projects it back
/// onto the surface, and undoes the move if an incident triangle flips, the minimum
/// quality of the incident triangles drops, or their metric areas spread further from
/// the mean metric area (the sum over the k triangles of the star of (A_t / A_mean - 1)^2
/// grows by more than k `area_tolerance`): smoothing must not trade the even density of
/// the particles (G_area, Eq. 29) for shape.
/// Vertices marked in `frozen` (if not empty) do not move.  Orientations are those of
/// `guard.quality()` (so that a triangle across a sharp rim, which the
/// vertex normals call flipped, neither blocks its star nor lets any move through).
/// Targets are computed in parallel from the old positions and applied in vertex order
/// (deterministic).  Updates `locations`.  Returns the number of accepted moves.
template <class ConcurrencyTag, class SurfaceTraits, class MetricField>
std::size_t smooth_vertices(Dual_mesh& m, const SurfaceTraits& surface, const MetricField& metric,
                            std::vector<typename SurfaceTraits::Location>& locations,
                            int iterations, double step, double area_tolerance,
                            const std::vector<char>& frozen, const Surface_flip_guard<SurfaceTraits>& guard)
{
  typedef typename SurfaceTraits::Point_3 Point_3;
  typedef typename SurfaceTraits::Location Location;
  const int nv = int(m.points.size());
  const Vertex_stars stars(m);
  const std::vector<int>& first = stars.first;
  const std::vector<int>& inc = stars.triangles;
  const std::vector<char>& fixed = stars.fixed;
  std::vector<double> q(m.triangles.size());
  parallel_for_each_index<ConcurrencyTag>(m.triangles.size(), [&](std::size_t t) {
    q[t] = guard.quality(m.triangles[t][0], m.triangles[t][1], m.triangles[t][2]); });
  auto area_of = [&](const std::array<int, 3>& t) {
    if(!m.phi.empty())
      return 0.5 * twice_area_6d(m.phi[t[1]] - m.phi[t[0]], m.phi[t[2]] - m.phi[t[0]]);
    return metric_area(m.points[t[0]], m.points[t[1]], m.points[t[2]],
                       (m.metrics[t[0]] + m.metrics[t[1]] + m.metrics[t[2]]) / 3.0); };
  double mean_area = 0.0;
  for(const auto& t : m.triangles) mean_area += area_of(t);
  mean_area /= double(std::max<std::size_t>(1, m.triangles.size()));
  std::vector<double> qn;
  double spread = 0.0;   // of the star last measured
  auto star_quality = [&](int v, bool recompute) {
    double r = std::numeric_limits<double>::infinity();
    qn.clear();
    spread = 0.0;
    for(int i = first[v]; i < first[v + 1]; ++i)
    {
      const auto& t = m.triangles[inc[i]];
      qn.push_back(recompute ? guard.quality(t[0], t[1], t[2]) : q[inc[i]]);
      r = std::min(r, qn.back());
      const double d = area_of(t) / mean_area - 1.0;
      spread += d * d;
    }
    return r; };
  std::size_t moves = 0;
  std::vector<Vector3> target(nv), target_normal(nv);
  std::vector<Matrix3> target_metric(nv);
  std::vector<Vector6> target_phi(m.phi.empty() ? 0 : nv);
  std::vector<Location> target_loc(nv);
  std::vector<char> has_target(nv);
  for(int it = 0; it < iterations; ++it)
  {
    parallel_for_each_index<ConcurrencyTag>(std::size_t(nv), [&](std::size_t vi) {
      const int v = int(vi);
      has_target[v] = 0;
      if(fixed[v] || first[v] == first[v + 1] || (!frozen.empty() && frozen[vi])) return;
      Matrix3 A = Matrix3::Zero();
      Vector3 b = Vector3::Zero();
      for(int i = first[v]; i < first[v + 1]; ++i)
        for(int w : m.triangles[inc[i]])   // each neighbour counted twice (two triangles)
        {
          if(w == v) continue;
          const Matrix3 M = 0.5 * (m.metrics[v] + m.metrics[w]);
          A += M; b += M * m.points[w];
        }
      const Vector3 c = A.ldlt().solve(b);
      if(!c.allFinite()) return;
      const Vector3 q = m.points[v] + step * (c - m.points[v]);
      const auto pl = surface.project(Point_3(q.x(), q.y(), q.z()), locations[v]);
      if(m.features != nullptr && m.features->patch_of_face(surface.face_index(pl.second.first)) != m.patch[v])
        return;   // the move would cross a feature
      target[v] = Vector3(CGAL::to_double(pl.first.x()), CGAL::to_double(pl.first.y()), CGAL::to_double(pl.first.z()));
      target_loc[v] = pl.second;
      target_normal[v] = surface.normal(pl.second);
      target_metric[v] = guarded_metric(Matrix3(metric(pl.second, pl.first)), target_normal[v]);
      if constexpr(Has_embedding<MetricField, Location, Point_3>::value)
        if(!m.phi.empty()) target_phi[v] = metric.embedding(pl.second, pl.first);
      has_target[v] = 1;
    });
    std::size_t moved = 0;
    for(int v = 0; v < nv; ++v)
    {
      if(!has_target[v]) continue;
      const double before = star_quality(v, false), spread_before = spread;
      const Vector3 p = m.points[v], n = m.normals[v];
      const Matrix3 M = m.metrics[v];
      const Vector6 phi = m.phi.empty() ? Vector6::Zero() : m.phi[v];
      m.points[v] = target[v];
      m.normals[v] = target_normal[v];
      m.metrics[v] = target_metric[v];
      if(!m.phi.empty()) m.phi[v] = target_phi[v];
      const double after = star_quality(v, true);
      if(after > 0.0 && after >= before && spread <= spread_before + area_tolerance * double(first[v + 1] - first[v]))
      {
        locations[v] = target_loc[v];
        for(int i = first[v]; i < first[v + 1]; ++i) q[inc[i]] = qn[std::size_t(i - first[v])];
        ++moved;
      }
      else
      {
        m.points[v] = p; m.normals[v] = n; m.metrics[v] = M;
        if(!m.phi.empty()) m.phi[v] = phi;
      }
    }
    moves += moved;
    if(moved == 0) break;
  }
  return moves;
}

/// Raises the worst stars of a mesh with features: every free vertex whose incident
/// triangles have a smallest angle (in the metric, degrees) below `threshold` moves to the
/// best of 8 points around it in its tangent plane (a compass search: the step starts at a
/// quarter of its shortest edge and halves when no point is better), projected onto the
/// surface in its own patch, while that raises the smallest angle of its star without
/// lowering its smallest quality G (the guard's, Sec. 4.5).  The metric centroid of
/// `smooth_vertices()` is not the best place for a vertex next to a feature curve or corner
/// (half cells, fixed neighbours at another spacing), nor one or two rows away from it,
/// where the rows of different spacing meet; no triangle of a star gets flipped, so
/// orientations and the topology are kept.  A particle of a feature curve (not an anchor)
/// moves the same way along its curve, at most half-way to its neighbours on it, so that it
/// stays on the curve and the curve stays a chain of output edges in the same order, and
/// only where the chord errors of its two chords stay within the curves' bound
/// (`Surface_features::chord_tolerance`) or the larger does not grow (`chord_deviation()`;
/// without it, fandisk's feature max rose from 0.033 % to 0.055 % of the diagonal with the
/// stars below 40 degrees; moved in every round without it, the curve particles crowded a
/// curve of couplingdown, 8.4 degrees).  An angle that is the input's
/// (`forced_corner_angle()`: at a corner, between particles of two of its curves) does not
/// count in the smallest angle of a star, nor the quality of its triangle in the star's
/// smallest G, since no move changes it: counted, the sector of an acute corner held every
/// star around it at its angle, and the triangles beside it could not rise (fandisk, 5,000
/// vertices, isotropic: 27.2 degrees next to its 19.5-degree corner).  Vertices in the
/// order of their index, one after the other (deterministic).  Updates `locations`;
/// returns the moves.
template <class SurfaceTraits, class MetricField>
std::size_t improve_worst_stars(Dual_mesh& m, const SurfaceTraits& surface, const MetricField& metric,
                                std::vector<typename SurfaceTraits::Location>& locations, double threshold,
                                const std::vector<char>& frozen, const Surface_flip_guard<SurfaceTraits>& guard)
{
  typedef typename SurfaceTraits::Point_3 Point_3;
  typedef typename SurfaceTraits::Location Location;
  const int nv = int(m.points.size());
  const Vertex_stars stars(m);
  const std::vector<int>& first = stars.first;
  const std::vector<int>& inc = stars.triangles;
  const std::vector<char>& fixed = stars.fixed;
  // the smallest angle (in the metric, degrees) and the smallest quality G of the star
  // of v; the angle -1 when a triangle is flipped
  struct Star { double angle, G; };
  auto star_quality = [&](int v) {
    Star r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for(int i = first[v]; i < first[v + 1]; ++i)
    {
      const auto& t = m.triangles[inc[i]];
      const double g = guard.quality(t[0], t[1], t[2]);
      if(g < 0.0) { r.angle = -1.0; r.G = std::min(r.G, g); continue; }
      const double a = triangle_min_angle(m, t[0], t[1], t[2], true);
      r.angle = std::min(r.angle, a);
      if(!has_forced_angle(m, t)) r.G = std::min(r.G, g);
    }
    return r; };
  // a move must raise the smallest angle and keep the smallest quality
  auto better = [](const Star& a, const Star& b) { return a.angle > b.angle && a.G >= b.G; };
  // places vertex v at `loc` (point, normal, metric, embedding)
  auto place = [&](int v, const Location& loc) {
    const Point_3 pt = surface.point(loc);
    m.points[v] = Vector3(CGAL::to_double(pt.x()), CGAL::to_double(pt.y()), CGAL::to_double(pt.z()));
    m.normals[v] = surface.normal(loc);
    const Matrix3 field(metric(loc, pt));
    m.metrics[v] = guarded_metric(field, m.normals[v]);
    if(!m.field_metrics.empty()) m.field_metrics[v] = field;
    if constexpr(Has_embedding<MetricField, Location, Point_3>::value)
      if(!m.phi.empty()) m.phi[v] = metric.embedding(loc, pt);
  };
  std::size_t moves = 0;
  // the particles of the curves, along them
  if(m.feature_sites != nullptr && m.features != nullptr)
  {
    const Feature_sites& fs = *m.feature_sites;
    const std::size_t nfs = std::min(fs.size(), std::size_t(nv));
    std::vector<double> s(fs.s.begin(), fs.s.begin() + std::ptrdiff_t(nfs));
    // per curve, its particles in the order of arc length
    std::vector<std::vector<int> > along(m.features->curves.size());
    for(std::size_t v = 0; v < nfs; ++v)
      if(fs.curve[v] >= 0) along[std::size_t(fs.curve[v])].push_back(int(v));
    for(std::size_t c = 0; c < along.size(); ++c)
    {
      std::vector<int>& a = along[c];
      std::sort(a.begin(), a.end(), [&](int x, int y) { return s[std::size_t(x)] < s[std::size_t(y)]; });
      const double L = m.features->curves[c].length();
      for(std::size_t j = 0; j < a.size(); ++j)
      {
        const int v = a[j];
        if(first[v] == first[v + 1] || (!frozen.empty() && frozen[std::size_t(v)])) continue;
        Star q = star_quality(v);
        if(!(q.angle < threshold)) continue;
        const double lo = j == 0 ? 0.0 : s[std::size_t(a[j - 1])], hi = j + 1 == a.size() ? L : s[std::size_t(a[j + 1])];
        const double smin = 0.5 * (lo + s[std::size_t(v)]), smax = 0.5 * (s[std::size_t(v)] + hi);
        double step = 0.25 * std::min(s[std::size_t(v)] - lo, hi - s[std::size_t(v)]);
        // a move keeps the chord errors of the particle's two chords within the bound of the
        // curves' sampling (adapt_curves()), or does not raise the larger: the angles do not
        // buy a curve that the output follows less closely
        auto deviation = [&](double x) {
          return std::max(chord_deviation(surface, *m.features, int(c), lo, x), chord_deviation(surface, *m.features, int(c), x, hi)); };
        const double deviation_bound = std::max(deviation(s[std::size_t(v)]), m.features->chord_tolerance);
        for(int round = 0; round < 8 && step > 0.0; ++round)
        {
          const Vector3 p = m.points[v], n0 = m.normals[v];
          const Matrix3 M = m.metrics[v], field = m.field_metrics.empty() ? M : m.field_metrics[v];
          const Vector6 phi = m.phi.empty() ? Vector6::Zero() : m.phi[v];
          Star best = q;
          double best_s = s[std::size_t(v)];
          for(double ds : {-step, step})
          {
            const double sc = std::clamp(s[std::size_t(v)] + ds, smin, smax);
            if(deviation(sc) > deviation_bound) continue;
            place(v, curve_location(surface, *m.features, int(c), sc));
            const Star qc = star_quality(v);
            if(better(qc, best)) { best = qc; best_s = sc; }
          }
          m.points[v] = p; m.normals[v] = n0; m.metrics[v] = M;
          if(!m.field_metrics.empty()) m.field_metrics[v] = field;
          if(!m.phi.empty()) m.phi[v] = phi;
          if(best_s != s[std::size_t(v)])
          {
            q = best;
            s[std::size_t(v)] = best_s;
            locations[v] = curve_location(surface, *m.features, int(c), best_s);
            place(v, locations[v]);
            ++moves;
          }
          else step *= 0.5;
        }
      }
    }
  }
  for(int v = 0; v < nv; ++v)
  {
    if(fixed[v] || first[v] == first[v + 1] || (!frozen.empty() && frozen[std::size_t(v)])) continue;
    Star q = star_quality(v);
    if(!(q.angle < threshold)) continue;
    double step = std::numeric_limits<double>::infinity();
    for(int i = first[v]; i < first[v + 1]; ++i)
      for(int w : m.triangles[inc[i]])
        if(w != v) step = std::min(step, (m.points[w] - m.points[v]).norm());
    step *= 0.25;
    const Vector3 n = m.normals[v].normalized();
    Vector3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    for(int round = 0; round < 8 && step > 0.0; ++round)
    {
      const Vector3 p = m.points[v], nv0 = m.normals[v];
      const Matrix3 M = m.metrics[v];
      const Vector6 phi = m.phi.empty() ? Vector6::Zero() : m.phi[v];
      Star best = q;
      bool moved = false;
      Vector3 best_p = p, best_n = nv0;
      Matrix3 best_M = M, best_field = m.field_metrics.empty() ? M : m.field_metrics[v];
      Vector6 best_phi = phi;
      Location best_loc = locations[v];
      for(int k = 0; k < 8; ++k)
      {
        const double a = 0.25 * 3.14159265358979323846 * k;
        const Vector3 c = p + step * (std::cos(a) * e1 + std::sin(a) * e2);
        const auto pl = surface.project(Point_3(c.x(), c.y(), c.z()), locations[v]);
        if(m.features != nullptr && m.features->patch_of_face(surface.face_index(pl.second.first)) != m.patch[v])
          continue;   // across a feature
        m.points[v] = Vector3(CGAL::to_double(pl.first.x()), CGAL::to_double(pl.first.y()), CGAL::to_double(pl.first.z()));
        m.normals[v] = surface.normal(pl.second);
        const Matrix3 field(metric(pl.second, pl.first));
        m.metrics[v] = guarded_metric(field, m.normals[v]);
        if(!m.field_metrics.empty()) m.field_metrics[v] = field;
        if constexpr(Has_embedding<MetricField, Location, Point_3>::value)
          if(!m.phi.empty()) m.phi[v] = metric.embedding(pl.second, pl.first);
        const Star qc = star_quality(v);
        if(better(qc, best))
        {
          moved = true;
          best = qc; best_p = m.points[v]; best_n = m.normals[v]; best_M = m.metrics[v]; best_field = field;
          if(!m.phi.empty()) best_phi = m.phi[v];
          best_loc = pl.second;
        }
      }
      m.points[v] = best_p; m.normals[v] = best_n; m.metrics[v] = best_M;
      if(!m.field_metrics.empty()) m.field_metrics[v] = best_field;
      if(!m.phi.empty()) m.phi[v] = best_phi;
      if(moved) { q = best; locations[v] = best_loc; ++moves; }
      else step *= 0.5;
    }
  }
  return moves;
}

/// A mask for the `frozen` argument of `flip_edges()`: every vertex but those within
/// `rings` edges of one of `vertices`, and the vertices of `frozen`.
inline std::vector<char> all_but_rings(const Dual_mesh& m, const std::vector<int>& vertices, int rings,
                                       const std::vector<char>& frozen)
{
  std::vector<char> near(m.points.size(), 0);
  for(int v : vertices) near[std::size_t(v)] = 1;
  for(int k = 0; k < rings; ++k)
  {
    std::vector<char> grown = near;
    for(const auto& t : m.triangles)
      if(near[std::size_t(t[0])] || near[std::size_t(t[1])] || near[std::size_t(t[2])])
        for(int x : t) grown[std::size_t(x)] = 1;
    near.swap(grown);
  }
  std::vector<char> mask(m.points.size());
  for(std::size_t x = 0; x < mask.size(); ++x)
    mask[x] = char(!near[x] || (!frozen.empty() && frozen[x]));
  return mask;
}

/// Moves the surface vertices that crowd a feature curve to where the mesh has room: a
/// free vertex `v` whose star has a smallest angle below `threshold` (in the metric,
/// degrees, the input's angles left out as in `improve_worst_stars()`) is removed by the
/// half-edge collapse onto the neighbour `w` that gives the new triangles around `w` the
/// largest smallest angle, when that angle is at least `gain` degrees above the star's,
/// and the vertex is inserted again at the centroid (projected onto the surface, in its
/// patch) of the triangle of largest metric area of the mesh that has free vertices only
/// (a 1-to-3 split): the vertex count stays.  Next to a curve, two surface particles can
/// share the room of one row, and no move of one of them alone raises its star (joint,
/// couplingdown, spool, 4,000 vertices: a surface particle at 0.15 to 0.23 of a curve
/// edge's length from it, 13 to 15 degrees).  A collapse keeps the link condition, the
/// orientations against the input (the guard's quality), the patches, the feature edges
/// and the thin parts (no new edge joins two sheets, as in `flip_edges()`).  Vertices in
/// the order of their index (deterministic); at most `max_relocations`.  Updates
/// `locations`; returns the relocations, and appends the relocated vertices to `inserted`.
template <class SurfaceTraits, class MetricField>
std::size_t relocate_crowded_vertices(Dual_mesh& m, const SurfaceTraits& surface, const MetricField& metric,
                                      std::vector<typename SurfaceTraits::Location>& locations, double threshold,
                                      double gain, std::size_t max_relocations, const std::vector<char>& frozen,
                                      const Surface_flip_guard<SurfaceTraits>& guard, std::vector<int>& inserted)
{
  typedef typename SurfaceTraits::Point_3 Point_3;
  const int nv = int(m.points.size());
  auto is_frozen = [&](int v) { return !frozen.empty() && frozen[std::size_t(v)] != 0; };
  std::vector<char> touched(std::size_t(nv), 0);   // in a changed star: not collapsed nor split again
  std::size_t relocations = 0;
  std::unique_ptr<Vertex_stars> stars_after;   // rebuilt after each relocation (a few per mesh)
  for(int v = 0; v < nv && relocations < max_relocations; ++v)
  {
    if(stars_after == nullptr) stars_after.reset(new Vertex_stars(m));
    const Vertex_stars& stars = *stars_after;
    if(stars.fixed[std::size_t(v)] || is_frozen(v) || touched[std::size_t(v)]) continue;
    const int b = stars.first[std::size_t(v)], e = stars.first[std::size_t(v) + 1];
    if(b == e) continue;
    double star_angle = std::numeric_limits<double>::infinity();
    std::vector<int> ring;
    for(int i = b; i < e; ++i)
    {
      const auto& t = m.triangles[std::size_t(stars.triangles[std::size_t(i)])];
      star_angle = std::min(star_angle, triangle_min_angle(m, t[0], t[1], t[2], true));
      for(int x : t) if(x != v) ring.push_back(x);
    }
    if(!(star_angle < threshold)) continue;
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    if(ring.size() != std::size_t(e - b)) continue;   // not a closed fan
    // the neighbours of a vertex, sorted
    auto neighbours = [&](int x) {
      std::vector<int> r;
      for(int i = stars.first[std::size_t(x)]; i < stars.first[std::size_t(x) + 1]; ++i)
        for(int y : m.triangles[std::size_t(stars.triangles[std::size_t(i)])]) if(y != x) r.push_back(y);
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
      return r; };
    int best_w = -1;
    double best_angle = star_angle + gain;
    for(int w : ring)
    {
      if(is_frozen(w)) continue;
      // link condition: the common neighbours of v and w are the two vertices opposite their edge
      const std::vector<int> nw = neighbours(w);
      std::vector<int> common;
      std::set_intersection(ring.begin(), ring.end(), nw.begin(), nw.end(), std::back_inserter(common));
      if(common.size() != 2) continue;
      double angle = std::numeric_limits<double>::infinity();
      for(int i = b; i < e && angle > best_angle; ++i)
      {
        std::array<int, 3> t = m.triangles[std::size_t(stars.triangles[std::size_t(i)])];
        if(t[0] == w || t[1] == w || t[2] == w) continue;
        for(int& x : t) if(x == v) x = w;
        if(!(guard.quality(t[0], t[1], t[2]) > 0.0)) { angle = -1.0; break; }
        for(int x : t)
          if(x != w && !std::binary_search(nw.begin(), nw.end(), x)
             && !(m.normals[w].dot(m.normals[x]) > thin_part_cosine) && guard.joins_sheets(w, x))
            angle = -1.0;
        if(!m.patch.empty() && m.patch[std::size_t(w)] >= 0)
          for(int x : t)
            if(m.patch[std::size_t(x)] >= 0 && m.patch[std::size_t(x)] != m.patch[std::size_t(w)]) angle = -1.0;
        angle = std::min(angle, triangle_min_angle(m, t[0], t[1], t[2], true));
      }
      if(angle > best_angle) { best_angle = angle; best_w = w; }
    }
    if(best_w < 0) continue;
    // the triangle with the most room, away from v's star
    int target = -1;
    double target_area = 0.0;
    for(std::size_t t = 0; t < m.triangles.size(); ++t)
    {
      const auto& tv = m.triangles[t];
      bool free = true;
      for(int x : tv) free = free && x != v && !stars.fixed[std::size_t(x)] && !is_frozen(x) && !touched[std::size_t(x)]
                             && !std::binary_search(ring.begin(), ring.end(), x);
      if(!free) continue;
      const Matrix3 M = (m.metrics[tv[0]] + m.metrics[tv[1]] + m.metrics[tv[2]]) / 3.0;
      const double area = metric_area(m.points[tv[0]], m.points[tv[1]], m.points[tv[2]], M);
      if(area > target_area) { target_area = area; target = int(t); }
    }
    if(target < 0) continue;
    const std::array<int, 3> split = m.triangles[std::size_t(target)];
    const Vector3 c = (m.points[split[0]] + m.points[split[1]] + m.points[split[2]]) / 3.0;
    const auto pl = surface.project(Point_3(c.x(), c.y(), c.z()), locations[std::size_t(split[0])]);
    const int patch = m.patch.empty() ? -1 : m.patch[std::size_t(split[0])];
    if(m.features != nullptr && m.features->patch_of_face(surface.face_index(pl.second.first)) != patch) continue;
    // the collapse: the two triangles of edge (v, w) go, the others of v's star turn to w
    const Dual_mesh before = m;
    const auto location_before = locations[std::size_t(v)];
    std::vector<int> freed;
    for(int i = b; i < e; ++i)
    {
      const int t = stars.triangles[std::size_t(i)];
      std::array<int, 3>& tv = m.triangles[std::size_t(t)];
      if(tv[0] == best_w || tv[1] == best_w || tv[2] == best_w) { freed.push_back(t); continue; }
      for(int& x : tv) if(x == v) x = best_w;
    }
    // the insertion of v at the centroid of `target`
    m.points[std::size_t(v)] = Vector3(CGAL::to_double(pl.first.x()), CGAL::to_double(pl.first.y()), CGAL::to_double(pl.first.z()));
    m.normals[std::size_t(v)] = surface.normal(pl.second);
    const Matrix3 field(metric(pl.second, pl.first));
    m.metrics[std::size_t(v)] = guarded_metric(field, m.normals[std::size_t(v)]);
    if(!m.field_metrics.empty()) m.field_metrics[std::size_t(v)] = field;
    if constexpr(Has_embedding<MetricField, typename SurfaceTraits::Location, Point_3>::value)
      if(!m.phi.empty()) m.phi[std::size_t(v)] = metric.embedding(pl.second, pl.first);
    if(!m.patch.empty()) m.patch[std::size_t(v)] = patch;
    locations[std::size_t(v)] = pl.second;
    const std::array<int, 3> parts[3] = {{{split[0], split[1], v}}, {{split[1], split[2], v}}, {{split[2], split[0], v}}};
    bool oriented = freed.size() == 2;
    for(const auto& t : parts) oriented = oriented && guard.quality(t[0], t[1], t[2]) > 0.0;
    if(!oriented)
    {
      m = before;
      locations[std::size_t(v)] = location_before;
      continue;
    }
    m.triangles[std::size_t(target)] = parts[0];
    m.triangles[std::size_t(freed[0])] = parts[1];
    m.triangles[std::size_t(freed[1])] = parts[2];
    touched[std::size_t(v)] = touched[std::size_t(best_w)] = 1;
    for(int x : ring) touched[std::size_t(x)] = 1;
    for(int x : split) touched[std::size_t(x)] = 1;
    stars_after.reset();
    inserted.push_back(v);
    ++relocations;
  }
  return relocations;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_POST_PASS_H
