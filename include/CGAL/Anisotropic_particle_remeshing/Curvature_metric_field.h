// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_CURVATURE_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_CURVATURE_METRIC_FIELD_H

#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/curvature_tensor.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/jet_fitting_curvatures.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tensor_smoothing.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// What happened while estimating curvatures (see `Curvature_metric_options::statistics`).
struct Curvature_estimation_statistics
{
  /// vertices whose first jet fit was degenerate and that were fitted on a wider ring
  std::size_t number_of_widened_fits = 0;
  /// vertices where no fit was possible (too few points, degenerate neighbourhood):
  /// their curvatures are set to zero, so the metric there is the floor
  std::size_t number_of_failed_fits = 0;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Options of the curvature estimation and of the curvature (Eq.\ 30) and density
/// (Eq.\ 3) metrics.  A plain struct rather than named parameters: CGAL 5.5's
/// named-parameter chaining cannot be extended outside CGAL,
/// so these package-specific knobs are grouped here with documented defaults, and the
/// named parameters keep CGAL's own meaning (`vertex_point_map`, `geom_traits`).
struct Curvature_metric_options
{
  /// the stretch s2/s1 of Eq.\ 30 is clamped to this value by raising s1 (the paper's
  /// ellipsoid goes up to 100; 10 keeps the optimizer well conditioned and is what the
  /// command line `curvature[:max_stretch=R]` uses when R is omitted).  0 disables it.
  double max_stretch = 10.0;
  /// Laplacian smoothing steps applied to the tensor field (see `smooth_metric_tensors()`)
  unsigned int smoothing_iterations = 2;
  /// the floor of the roots s1, s2 (curvature metric) or of rho (density metric), as a
  /// fraction of a robust maximum of that quantity over the mesh: flat regions get an
  /// isotropic metric at the floor instead of a zero metric
  double floor_fraction = 0.05;
  /// the robust maximum is this quantile of the per-vertex values (of s2 = sqrt(|k_max|)
  /// for Eq.\ 30, of rho for Eq.\ 3).  If it is zero the maximum is used; if the surface is
  /// flat everywhere, the curvature 2 / (bounding-box diagonal) of a sphere of that
  /// diameter stands in for it.
  double floor_percentile = 0.95;
  /// the jet-fitting neighbourhood of a vertex is the union of its rings, grown until it
  /// holds at least this many vertices (16: the 2-ring of a regular vertex)
  std::size_t min_neighbourhood_points = 16;
  /// a degenerate fit is retried with up to this many more rings before giving up
  std::size_t max_extra_rings = 2;
  /// if not null, receives counts of widened and failed fits
  Curvature_estimation_statistics* statistics = nullptr;
};

namespace internal {

template <typename TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_in_index_order(const TriangleMesh& tm)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<vertex_descriptor> result(num_vertices(tm));
  for(vertex_descriptor v : vertices(tm))
  {
    CGAL_precondition_msg(std::size_t(get(vimap, v)) < result.size(), "a mesh without garbage");
    result[get(vimap, v)] = v;
  }
  return result;
}

/// unit vertex normals (PMP), indexed like `vertices_in_index_order(tm)`; zero where undefined
template <typename TriangleMesh, typename NamedParameters>
std::vector<Vector3> unit_vertex_normals_in_index_order(const TriangleMesh& tm, const NamedParameters& np)
{
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GT::Vector_3 Vector_3;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type VIMap;
  const VIMap vimap = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<Vector_3> kernel_normals(num_vertices(tm), CGAL::NULL_VECTOR);
  CGAL::Polygon_mesh_processing::compute_vertex_normals(
    tm, boost::make_iterator_property_map(kernel_normals.begin(), vimap), np);
  std::vector<Vector3> result(kernel_normals.size());
  for(std::size_t i = 0; i < result.size(); ++i)
  {
    const Vector3 n = kernel_vector_to_eigen(kernel_normals[i]);
    result[i] = (is_finite_vector(n) && n.norm() > 0.5) ? Vector3(n.normalized()) : Vector3(Vector3::Zero());
  }
  return result;
}

/// the `percentile` quantile of `values` (which it reorders), falling back to the
/// maximum, then to `fallback`, when it is not positive; times `fraction`
inline double robust_floor(std::vector<double> values, double fraction, double percentile,
                           double fallback)
{
  double m = 0.0;
  if(!values.empty())
  {
    const double q = std::min(1.0, std::max(0.0, percentile));
    const auto nth = values.begin() + std::ptrdiff_t(q * double(values.size() - 1));
    std::nth_element(values.begin(), nth, values.end());
    m = *nth;
    if(!(m > 0.0))
      m = *std::max_element(values.begin(), values.end());
  }
  if(!(m > 0.0))
    m = fallback;
  return fraction * m;
}

template <typename TriangleMesh, typename NamedParameters>
double flat_curvature_fallback(const TriangleMesh& tm, const NamedParameters& np)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(tm, np);
  const double d = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                             CGAL::square(b.zmax() - b.zmin()));
  return d > 0.0 ? 2.0 / d : 1.0;
}

template <typename ConcurrencyTag, typename TriangleMesh>
void smooth_with_normals(const TriangleMesh& tm,
                         typename Per_vertex_metric_field<TriangleMesh>::Tensor_vector& tensors,
                         const std::vector<Vector3>& normals,
                         unsigned int iterations)
{
  if(iterations == 0)
    return;
  const Vertex_ring_adjacency adj =
    vertex_ring_adjacency(tm, vertices_in_index_order(tm), CGAL::get_initialized_vertex_index_map(tm));
  smooth_tangent_tensors<ConcurrencyTag>(tensors, normals, adj, iterations);
}

/// Eq.\ 30 at every vertex, floored and clamped as documented in
/// `Curvature_metric_options`, then smoothed; `flat_k` stands in for the robust maximum
/// of |k_max| on a flat surface.
template <typename ConcurrencyTag, typename TriangleMesh>
Per_vertex_metric_field<TriangleMesh>
curvature_metric_field(const TriangleMesh& tm, const std::vector<Principal_curvatures>& curvatures,
                       const Curvature_metric_options& options, double flat_k)
{
  CGAL_precondition(curvatures.size() == num_vertices(tm));
  std::vector<double> roots(curvatures.size());
  std::vector<Vector3> normals(curvatures.size());
  for(std::size_t i = 0; i < curvatures.size(); ++i)
  {
    roots[i] = std::sqrt(std::abs(curvatures[i].k_max));
    normals[i] = curvatures[i].normal;
  }
  const double min_root = robust_floor(roots, options.floor_fraction, options.floor_percentile,
                                       std::sqrt(flat_k));
  typename Per_vertex_metric_field<TriangleMesh>::Tensor_vector tensors(curvatures.size());
  for(std::size_t i = 0; i < curvatures.size(); ++i)
    tensors[i] = curvature_metric_tensor(curvatures[i], options.max_stretch, min_root);
  smooth_with_normals<ConcurrencyTag>(tm, tensors, normals, options.smoothing_iterations);
  return Per_vertex_metric_field<TriangleMesh>(tm, std::move(tensors));
}

/// Eq.\ 3 at every vertex with rho = (|k_min| + |k_max|) / 2, floored, then smoothed.
template <typename ConcurrencyTag, typename TriangleMesh>
Per_vertex_metric_field<TriangleMesh>
density_metric_field(const TriangleMesh& tm, const std::vector<Principal_curvatures>& curvatures,
                     const Curvature_metric_options& options, double flat_k)
{
  CGAL_precondition(curvatures.size() == num_vertices(tm));
  std::vector<double> rho(curvatures.size());
  std::vector<Vector3> normals(curvatures.size());
  for(std::size_t i = 0; i < curvatures.size(); ++i)
  {
    rho[i] = 0.5 * (std::abs(curvatures[i].k_min) + std::abs(curvatures[i].k_max));
    normals[i] = curvatures[i].normal;
  }
  const double min_rho = robust_floor(rho, options.floor_fraction, options.floor_percentile, flat_k);
  typename Per_vertex_metric_field<TriangleMesh>::Tensor_vector tensors(curvatures.size());
  for(std::size_t i = 0; i < curvatures.size(); ++i)
    tensors[i] = density_metric_tensor(curvatures[i], min_rho);
  smooth_with_normals<ConcurrencyTag>(tm, tensors, normals, options.smoothing_iterations);
  return Per_vertex_metric_field<TriangleMesh>(tm, std::move(tensors));
}

template <typename ConcurrencyTag>
void check_concurrency_tag()
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// estimates the principal curvatures at every vertex of `tm` by fitting a quadric jet
/// (`CGAL::Monge_via_jet_fitting`, d = d' = 2) to the vertex and its rings (grown to
/// `options.min_neighbourhood_points` vertices; a degenerate fit is retried with up to
/// `options.max_extra_rings` more rings, and a vertex where none works gets zero
/// curvatures).  The frame of each result is (d_min, d_max, n) with n the unit vertex
/// normal of `CGAL::Polygon_mesh_processing::compute_vertex_normals()` (outward if `tm`
/// is outward oriented) and the fitted directions projected to its tangent plane;
/// `|k_min| <= |k_max|`, with the sign convention of the Monge form: positive where
/// the surface bends towards n (a sphere with outward normals has negative curvatures).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default); the result is the same
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the triangle mesh
/// \param options the neighbourhood sizes (`min_neighbourhood_points`, `max_extra_rings`)
///        and the optional `statistics` output; the other members are not used
/// \param np an optional sequence of named parameters among the ones listed below
/// \pre `tm` has no garbage (its vertex indices are 0 to `num_vertices(tm) - 1`)
/// \return one entry per vertex, in the order of the vertex indices
///         (`CGAL::get_initialized_vertex_index_map(tm)`, as `Per_vertex_metric_field`)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///       as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{a \cgal kernel deduced from the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Principal_curvatures>
estimate_principal_curvatures(const TriangleMesh& tm,
                              const Curvature_metric_options& options = Curvature_metric_options(),
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  internal::check_concurrency_tag<ConcurrencyTag>();

  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  std::vector<unsigned char> status;
  std::vector<Principal_curvatures> result =
    internal::jet_fitting_principal_curvatures<ConcurrencyTag, GT>(
      tm, internal::vertices_in_index_order(tm), internal::unit_vertex_normals_in_index_order(tm, np), vpm,
      options.min_neighbourhood_points, options.max_extra_rings, status);

  if(options.statistics != nullptr)
  {
    options.statistics->number_of_widened_fits =
      std::size_t(std::count(status.begin(), status.end(), internal::JET_FIT_WIDENED));
    options.statistics->number_of_failed_fits =
      std::size_t(std::count(status.begin(), status.end(), internal::JET_FIT_FAILED));
  }
  return result;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// the same with default options.
/// \tparam ConcurrencyTag as above
/// \tparam TriangleMesh as above
/// \param tm the triangle mesh
/// \param np a sequence of named parameters (`vertex_point_map`, `geom_traits`)
/// \return one entry per vertex, in the order of the vertex indices
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename TriangleMesh, typename T, typename Tag, typename Base>
std::vector<Principal_curvatures>
estimate_principal_curvatures(const TriangleMesh& tm,
                              const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return estimate_principal_curvatures<ConcurrencyTag>(tm, Curvature_metric_options(), np);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Laplacian smoothing of a per-vertex tensor field (the paper, Sec.\ 5.2, after Alliez
/// et al.\ 2003).  Each of the `iterations` steps replaces the tensor T_i of each vertex by
/// P_i ((T_i + mean_j T_j) / 2) P_i, the mean over the 1-ring neighbours j whose normal
/// is on the same side as n_i, each T_j first rotated from the tangent plane of j to that
/// of i, and P_i = I - n_i n_i^T.  Symmetric PSD tensors stay symmetric PSD, a stretch
/// bound holding at all vertices keeps holding, and a constant field on a plane is left
/// unchanged.  Deterministic: the parallel result equals the sequential one.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default); the result is the same
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the triangle mesh
/// \param tensors one tensor per vertex, in vertex-index order (modified in place)
/// \param iterations the number of smoothing steps (0 leaves `tensors` unchanged)
/// \param np optional `vertex_point_map` and `geom_traits` for the vertex normals
///        (`CGAL::Polygon_mesh_processing::compute_vertex_normals()`)
/// \pre `tensors.size() == num_vertices(tm)`
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
void smooth_metric_tensors(const TriangleMesh& tm,
                           typename Per_vertex_metric_field<TriangleMesh>::Tensor_vector& tensors,
                           unsigned int iterations,
                           const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::check_concurrency_tag<ConcurrencyTag>();
  CGAL_precondition(tensors.size() == num_vertices(tm));
  if(iterations == 0)
    return;
  internal::smooth_with_normals<ConcurrencyTag>(tm, tensors, internal::unit_vertex_normals_in_index_order(tm, np),
                                                iterations);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// the same with given unit vertex normals (for example those of exact curvatures).
/// \tparam ConcurrencyTag as above
/// \tparam TriangleMesh as above
/// \param tm the triangle mesh
/// \param tensors one tensor per vertex, in vertex-index order (modified in place)
/// \param normals one unit normal per vertex, in vertex-index order
/// \param iterations the number of smoothing steps
/// \pre `tensors.size() == num_vertices(tm)` and `normals.size() == tensors.size()`
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename TriangleMesh>
void smooth_metric_tensors(const TriangleMesh& tm,
                           typename Per_vertex_metric_field<TriangleMesh>::Tensor_vector& tensors,
                           const std::vector<Eigen::Vector3d>& normals,
                           unsigned int iterations)
{
  internal::check_concurrency_tag<ConcurrencyTag>();
  CGAL_precondition(tensors.size() == num_vertices(tm) && normals.size() == tensors.size());
  internal::smooth_with_normals<ConcurrencyTag>(tm, tensors, normals, iterations);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// the curvature metric of Eq.\ 30 from given per-vertex curvatures (in vertex-index
/// order; for example exact ones of an analytic surface):
/// M = [d_min d_max n] diag(s1^2, s2^2, 0) [d_min d_max n]^T with s1 = sqrt(|k_min|),
/// s2 = sqrt(|k_max|), both roots floored at `options.floor_fraction` times the
/// `options.floor_percentile` quantile of s2, the stretch s2/s1 clamped to
/// `options.max_stretch`, then `options.smoothing_iterations` smoothing steps in the
/// tangent planes of the given normals.  For a flat surface (all curvatures 0) the
/// floor is taken relative to the curvature \f$ 2/d \f$ of a sphere whose diameter
/// \f$ d \f$ is the bounding-box diagonal: the metric is then isotropic and uniform.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default); the result is the same
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \param tm the triangle mesh; it must outlive the returned field
/// \param curvatures one entry per vertex, in vertex-index order (as returned by
///        `estimate_principal_curvatures()` or by the generators of analytic surfaces)
/// \param options the stretch bound, floor and smoothing settings
/// \pre `curvatures.size() == num_vertices(tm)`
/// \return the metric field, a `Per_vertex_metric_field` on `tm`
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename TriangleMesh>
Per_vertex_metric_field<TriangleMesh>
make_curvature_metric_field(const TriangleMesh& tm,
                            const std::vector<Principal_curvatures>& curvatures,
                            const Curvature_metric_options& options = Curvature_metric_options())
{
  internal::check_concurrency_tag<ConcurrencyTag>();
  return internal::curvature_metric_field<ConcurrencyTag>(
    tm, curvatures, options, internal::flat_curvature_fallback(tm, CGAL::parameters::default_values()));
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// the curvature metric of Eq.\ 30 from curvatures estimated by
/// `estimate_principal_curvatures()` (command line: `curvature[:max_stretch=R]`).
/// This is the metric of the paper's curvature-adapted results (Sec.\ 5.2): long
/// triangles along the direction of least curvature, sized by the larger one.
///
/// \tparam ConcurrencyTag as above
/// \tparam TriangleMesh as above
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the triangle mesh; it must outlive the returned field
/// \param options the estimation, stretch bound, floor and smoothing settings
/// \param np optional `vertex_point_map` and `geom_traits`, as for `estimate_principal_curvatures()`
/// \return the metric field, a `Per_vertex_metric_field` on `tm`
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Per_vertex_metric_field<TriangleMesh>
make_curvature_metric_field(const TriangleMesh& tm,
                            const Curvature_metric_options& options = Curvature_metric_options(),
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::curvature_metric_field<ConcurrencyTag>(
    tm, estimate_principal_curvatures<ConcurrencyTag>(tm, options, np), options,
    internal::flat_curvature_fallback(tm, np));
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// the isotropic density metric of Eq.\ 3 from given per-vertex curvatures:
/// M = rho (I - n n^T), so that sqrt(det M) = rho in the tangent plane, with
/// rho = (|k_min| + |k_max|) / 2 (the paper's Fig.\ 9) floored at `options.floor_fraction`
/// times the `options.floor_percentile` quantile of rho, then
/// `options.smoothing_iterations` smoothing steps (which keep it isotropic).
/// `options.max_stretch` is not used.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default); the result is the same
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \param tm the triangle mesh; it must outlive the returned field
/// \param curvatures one entry per vertex, in vertex-index order
/// \param options the floor and smoothing settings
/// \pre `curvatures.size() == num_vertices(tm)`
/// \return the metric field, a `Per_vertex_metric_field` on `tm`
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename TriangleMesh>
Per_vertex_metric_field<TriangleMesh>
make_density_metric_field(const TriangleMesh& tm,
                          const std::vector<Principal_curvatures>& curvatures,
                          const Curvature_metric_options& options = Curvature_metric_options())
{
  internal::check_concurrency_tag<ConcurrencyTag>();
  return internal::density_metric_field<ConcurrencyTag>(
    tm, curvatures, options, internal::flat_curvature_fallback(tm, CGAL::parameters::default_values()));
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// the density metric of Eq.\ 3 from curvatures estimated by
/// `estimate_principal_curvatures()` (command line: `density`): isotropic triangles,
/// smaller where the surface is more curved.
///
/// \tparam ConcurrencyTag as above
/// \tparam TriangleMesh as above
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the triangle mesh; it must outlive the returned field
/// \param options the estimation, floor and smoothing settings
/// \param np optional `vertex_point_map` and `geom_traits`, as for `estimate_principal_curvatures()`
/// \return the metric field, a `Per_vertex_metric_field` on `tm`
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Per_vertex_metric_field<TriangleMesh>
make_density_metric_field(const TriangleMesh& tm,
                          const Curvature_metric_options& options = Curvature_metric_options(),
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::density_metric_field<ConcurrencyTag>(
    tm, estimate_principal_curvatures<ConcurrencyTag>(tm, options, np), options,
    internal::flat_curvature_fallback(tm, np));
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_CURVATURE_METRIC_FIELD_H
