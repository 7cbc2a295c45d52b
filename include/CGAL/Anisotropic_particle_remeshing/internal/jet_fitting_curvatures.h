// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_JET_FITTING_CURVATURES_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_JET_FITTING_CURVATURES_H

#include <CGAL/Anisotropic_particle_remeshing/internal/curvature_tensor.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/for_each.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Per-vertex principal curvatures by CGAL's jet fitting (Jet_fitting_3, d = d' = 2) on
// a k-ring neighbourhood of the vertex.

/// Outcome of the fit at one vertex.
enum Jet_fit_status : unsigned char
{
  JET_FIT_REGULAR = 0, // fitted on the smallest ring neighbourhood with enough points
  JET_FIT_WIDENED = 1, // that fit was degenerate; a wider neighbourhood succeeded
  JET_FIT_FAILED  = 2  // no acceptable fit: zero curvatures
};

// A quadric jet has (d+1)(d+2)/2 = 6 coefficients: fewer points cannot be fitted.
constexpr std::size_t jet_fitting_minimum_points = 6;

// Fits whose least-squares system is worse conditioned than this are rejected as
// degenerate (points on a line or on two parallel lines make the system rank-deficient
// and the reported condition number ~1e16 or infinite; regular 2-rings give < 1e3).
constexpr double jet_fitting_maximum_condition_number = 1e10;

// A fitted normal making more than 60 degrees with the vertex normal means the PCA
// plane of the neighbourhood is not its tangent plane (the jet is not a graph there).
constexpr double jet_fitting_minimum_normal_agreement = 0.5;

inline bool is_finite_vector(const Vector3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

template <typename Vector_3>
Vector3 kernel_vector_to_eigen(const Vector_3& v)
{
  return Vector3(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
}

/// Appends to `ring` the vertices adjacent to `ring[ring_begin, ring.size())` that are
/// not in `ring` yet, and moves `ring_begin` to the start of the appended ring.
/// Returns the number of vertices appended.  Linear membership tests: neighbourhoods
/// hold a few dozen vertices, for which this beats any hashing.
template <typename TriangleMesh>
std::size_t add_next_ring(const TriangleMesh& tm,
                          std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& ring,
                          std::size_t& ring_begin)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  const std::size_t ring_end = ring.size();
  for(std::size_t i = ring_begin; i < ring_end; ++i)
  {
    const typename GT::halfedge_descriptor h = halfedge(ring[i], tm);
    if(h == GT::null_halfedge())
      continue; // isolated vertex
    for(typename GT::halfedge_descriptor g : CGAL::halfedges_around_target(h, tm))
    {
      const typename GT::vertex_descriptor u = source(g, tm);
      if(std::find(ring.begin(), ring.end(), u) == ring.end())
        ring.push_back(u);
    }
  }
  ring_begin = ring_end;
  return ring.size() - ring_end;
}

/// An orthonormal tangent frame (d_min, d_max, n) built around the unit normal `n`,
/// with d_max the tangent part of `d_max_hint` when it has one.
inline void complete_frame(const Vector3& n, const Vector3& d_max_hint, Principal_curvatures& c)
{
  c.normal = n;
  Vector3 t = d_max_hint - d_max_hint.dot(n) * n;
  if(!(t.norm() > 1e-6))
  {
    // any tangent vector: the axis least aligned with n, made tangent
    Vector3 a = Vector3::Zero();
    int k = 0;
    n.cwiseAbs().minCoeff(&k);
    a[k] = 1.0;
    t = a - a.dot(n) * n;
  }
  c.d_max = t.normalized();
  c.d_min = n.cross(c.d_max); // (d_min, d_max, n) is then a direct frame
}

/// Jet fitting of `points` (the first one is the vertex) oriented by the unit vertex
/// normal `vn` (zero if unknown).  On success, fills `c` with curvatures ordered by
/// absolute value and the frame (d_min, d_max, n) with n = `vn` (the fitted normal if
/// `vn` is zero), the fitted directions projected onto that tangent plane.
template <typename GeomTraits>
bool fit_principal_curvatures(const std::vector<typename GeomTraits::Point_3>& points,
                              const Vector3& vn, Principal_curvatures& c)
{
  typedef CGAL::Monge_via_jet_fitting<GeomTraits> Fitting;
  typedef typename GeomTraits::Vector_3 Vector_3;

  if(points.size() < jet_fitting_minimum_points)
    return false;
  Fitting fitting;
  typename Fitting::Monge_form mf = fitting(points.begin(), points.end(), 2, 2);
  if(!(fitting.condition_number() <= jet_fitting_maximum_condition_number))
    return false; // also rejects NaN

  const bool has_normal = vn.squaredNorm() > 0.5;
  if(has_normal)
    mf.comply_wrt_given_normal(Vector_3(vn[0], vn[1], vn[2]));

  const Vector3 n_fit = kernel_vector_to_eigen(mf.normal_direction());
  const Vector3 d_alg_max = kernel_vector_to_eigen(mf.maximal_principal_direction());
  const Vector3 d_alg_min = kernel_vector_to_eigen(mf.minimal_principal_direction());
  double k1 = CGAL::to_double(mf.principal_curvatures(0)); // algebraic max
  double k2 = CGAL::to_double(mf.principal_curvatures(1)); // algebraic min
  if(!std::isfinite(k1) || !std::isfinite(k2) || !is_finite_vector(n_fit) ||
     !is_finite_vector(d_alg_max) || !is_finite_vector(d_alg_min))
    return false;
  if(has_normal && !(n_fit.dot(vn) >= jet_fitting_minimum_normal_agreement))
    return false;

  // order by absolute value; the direction of larger |k| is d_max
  const bool swap = std::abs(k2) > std::abs(k1);
  const Vector3& d_abs_max = swap ? d_alg_min : d_alg_max;
  if(swap) std::swap(k1, k2);
  c.k_max = k1;
  c.k_min = k2;
  complete_frame(has_normal ? vn : n_fit.normalized(), d_abs_max, c);
  return true;
}

/// Principal curvatures at every vertex, in the order of `vertices` (which must list
/// each vertex at its index).  The neighbourhood of a vertex is the union of its rings,
/// grown until it holds `min_points` vertices (or stops growing); a degenerate fit is
/// retried with up to `max_extra_rings` more rings; if none works the curvatures are
/// zero and the frame is built around the vertex normal.  `status[i]` says which case
/// occurred.  The vertices are independent, so the loop runs in parallel with
/// `ConcurrencyTag` and the result does not depend on it.
template <typename ConcurrencyTag, typename GeomTraits, typename TriangleMesh, typename VertexPointMap>
std::vector<Principal_curvatures>
jet_fitting_principal_curvatures(const TriangleMesh& tm,
                                 const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertices,
                                 const std::vector<Vector3>& vertex_normals,
                                 VertexPointMap vpm,
                                 std::size_t min_points,
                                 std::size_t max_extra_rings,
                                 std::vector<unsigned char>& status)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename GeomTraits::Point_3 Point_3;

  const std::size_t n = vertices.size();
  std::vector<Principal_curvatures> result(n);
  status.assign(n, JET_FIT_FAILED);
  min_points = (std::max)(min_points, jet_fitting_minimum_points);

  // CGAL::for_each runs a tbb::parallel_for with Parallel_tag; each vertex writes only
  // its own entries, so the result is the same for both tags.
  CGAL::for_each<ConcurrencyTag>(boost::irange<std::size_t>(0, n), [&](std::size_t i) -> bool
  {
    std::vector<vertex_descriptor> ring(1, vertices[i]);
    std::vector<Point_3> points;
    std::size_t ring_begin = 0;
    while(ring.size() < min_points && add_next_ring(tm, ring, ring_begin) > 0) {}

    const Vector3& vn = vertex_normals[i];
    for(std::size_t extra = 0; extra <= max_extra_rings; ++extra)
    {
      if(extra > 0 && add_next_ring(tm, ring, ring_begin) == 0)
        break; // the neighbourhood cannot grow: its component is exhausted
      points.clear();
      for(vertex_descriptor u : ring)
        points.push_back(get(vpm, u));
      if(fit_principal_curvatures<GeomTraits>(points, vn, result[i]))
      {
        status[i] = (extra == 0) ? JET_FIT_REGULAR : JET_FIT_WIDENED;
        return true;
      }
    }
    Principal_curvatures& c = result[i]; // failure: zero curvature, frame around vn
    c.k_min = c.k_max = 0.0;
    complete_frame(vn.squaredNorm() > 0.5 ? vn : Vector3(Vector3::UnitZ()),
                   Vector3::UnitX(), c);
    return true;
  });
  return result;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_JET_FITTING_CURVATURES_H
