// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_FEATURE_GRADING_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_FEATURE_GRADING_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Surface_features.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <boost/graph/graph_traits.hpp>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Size gradation next to the bent curves.  The chord-error bound (adapt_curves()) samples
// a curve that bends tightly (a fillet between two creases, a rim) up to twice as densely
// as the surface.  Surface particles at the spacing h next to such a run of curve
// particles at h / 2 would fan thin triangles out of the nearest one.  So the surface is
// made denser there too: the metric becomes sigma^2 M, where the spacing h / sigma grows
// linearly from the spacing of the curve, with the slope of MMG's
// default gradation (1.3: consecutive edges differ by at most 30 %), up to h.  An isotropic
// scale leaves the shapes in the metric unchanged (Sec. 4.5's G and angles), only the
// particles are closer; the kernel width, the spacing h and the vertex count are those of
// the scaled metric (Eq. 26 with its area), so n stays exact.  Without bent curves, or
// with an embedding (6D mode: the scale of an explicit embedding cannot vary locally),
// sigma = 1 and nothing changes.

/// The density scale sigma >= 1 of the surface, at the corners of each face (interpolated
/// linearly inside); empty: 1 everywhere.
struct Density_scale
{
  std::vector<std::array<double, 3> > corner;   // per face
  bool empty() const { return corner.empty(); }
  template <typename Barycentric>
  double at(std::size_t f, const Barycentric& b) const
  {
    const std::array<double, 3>& s = corner[f];
    return b[0] * s[0] + b[1] * s[1] + b[2] * s[2];
  }
};

/// The slope of the spacing away from a bent curve (MMG's default gradation, hgrad 1.3).
constexpr double gradation_slope = 0.3;

/// The density of the chord-error bound on segment `i` of `fc`, over the surface's (1: none).
inline double chord_density(const Feature_curve& fc, std::size_t i)
{
  if(fc.bent.empty() || !fc.bent[i]) return 1.0;
  const double metric = fc.u[i + 1] - fc.u[i];
  return metric > 0.0 ? std::max(1.0, (fc.U[i + 1] - fc.U[i]) / (fc.density * metric)) : 1.0;
}

/// The scale sigma = h / s(v) at the input vertices, where the metric spacing
///   s(v) = min(h, min over bent segments c of (h / d_c + slope * d(v, c)))
/// with d_c the chord density of segment c and d(v, c) the shortest path along the input
/// edges to an end of c, each edge measured by `length(f, ka, kb)` (the metric length of
/// the edge from corner ka to kb of face f).  Dijkstra from the ends of the bent segments;
/// the result does not depend on the order of the visits (shortest paths), so neither on
/// the thread count.
template <class SurfaceTraits, class EdgeLength>
Density_scale graded_density_scale(const SurfaceTraits& surface, const Surface_features& features, double h,
                                   const EdgeLength& length)
{
  Density_scale scale;
  const auto& tm = surface.mesh();
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  const std::size_t nv = num_vertices(tm), nf = surface.number_of_faces();
  std::vector<double> s(nv, h);
  typedef std::pair<double, int> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  auto seed = [&](int v, double size) {
    if(size < s[std::size_t(v)]) { s[std::size_t(v)] = size; queue.emplace(size, v); } };
  for(const Feature_curve& fc : features.curves)
    for(std::size_t i = 0; i + 1 < fc.vertices.size(); ++i)
    {
      const double d = chord_density(fc, i);
      if(!(d > 1.0)) continue;
      for(int v : {fc.vertices[i], fc.vertices[i + 1]}) seed(v, h / d);
    }
  // (tried: the surface next to a curve shorter than h between two anchors, close corners
  // or a jagged border, as dense as that curve: fandisk at 1,000 vertices and elephant
  // with its creases got worse, theta_min 16.2 -> 15.5 and 29.1 -> 15.5)
  if(queue.empty()) return scale;
  // the input's edges, as (face, corner) pairs per vertex
  std::vector<std::array<int, 3> > fv(nf);
  std::vector<std::vector<std::pair<int, double> > > next(nv);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto vs = surface.face_vertices(f);
    for(int k = 0; k < 3; ++k) fv[f][k] = int(get(vimap, vs[k]));
    for(int k = 0; k < 3; ++k)
    {
      const double l = length(int(f), k, (k + 1) % 3);
      next[std::size_t(fv[f][k])].emplace_back(fv[f][(k + 1) % 3], l);
      next[std::size_t(fv[f][(k + 1) % 3])].emplace_back(fv[f][k], l);
    }
  }
  while(!queue.empty())
  {
    const Item top = queue.top();
    queue.pop();
    if(top.first > s[std::size_t(top.second)]) continue;   // visited with a smaller size
    for(const auto& e : next[std::size_t(top.second)])
    {
      const double t = top.first + gradation_slope * e.second;
      if(t < s[std::size_t(e.first)]) { s[std::size_t(e.first)] = t; queue.emplace(t, e.first); }
    }
  }
  scale.corner.resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) scale.corner[f][k] = h / s[std::size_t(fv[f][k])];
  return scale;
}

/// The metric the particles are optimized and the dual extracted in: the user's metric
/// field times sigma^2 (Density_scale), a model of `MetricField` with the same optional
/// members (root(): sigma Q; embedding(): unscaled, the scale is empty then).  With an
/// empty scale every tensor is the user's, bit for bit.
template <class MetricField, class SurfaceTraits>
class Graded_metric_field
{
public:
  Graded_metric_field(const MetricField& metric, const SurfaceTraits& surface)
    : m_metric(&metric), m_surface(&surface) {}

  void set_scale(std::shared_ptr<const Density_scale> scale) { m_scale = std::move(scale); }
  bool graded() const { return m_scale != nullptr && !m_scale->empty(); }
  const MetricField& base() const { return *m_metric; }

  template <typename Location, typename Point>
  Matrix3 operator()(const Location& loc, const Point& p) const
  {
    Matrix3 M((*m_metric)(loc, p));
    if(graded())
    {
      const double s = sigma(loc);
      M *= s * s;
    }
    return M;
  }

  // (the default argument F makes the return types depend on the call: the members exist
  // only when the user's field has them, so that Has_root and Has_embedding carry over)
  template <typename Location, typename Point, typename F = MetricField>
  auto root(const Location& loc, const Point& p) const -> decltype(Matrix3(std::declval<const F&>().root(loc, p)))
  {
    Matrix3 Q(m_metric->root(loc, p));
    if(graded()) Q *= sigma(loc);
    return Q;
  }

  template <typename Location, typename Point, typename F = MetricField>
  auto embedding(const Location& loc, const Point& p) const -> decltype(std::declval<const F&>().embedding(loc, p))
  {
    return m_metric->embedding(loc, p);
  }

  template <typename Location, typename Point, typename F = MetricField>
  auto embedding_jacobian(const Location& loc, const Point& p) const
    -> decltype(std::declval<const F&>().embedding_jacobian(loc, p))
  {
    return m_metric->embedding_jacobian(loc, p);
  }

private:
  template <typename Location>
  double sigma(const Location& loc) const { return m_scale->at(m_surface->face_index(loc.first), loc.second); }

  const MetricField* m_metric;
  const SurfaceTraits* m_surface;
  std::shared_ptr<const Density_scale> m_scale;
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_FEATURE_GRADING_H
