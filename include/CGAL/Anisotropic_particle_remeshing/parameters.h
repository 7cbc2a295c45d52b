// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_PARAMETERS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <functional>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

// The package's own named parameters.  CGAL's central parameter list cannot be
// extended from outside CGAL, so these are free functions in
// `CGAL::Anisotropic_particle_remeshing::parameters`; CGAL's own tags
// (`number_of_iterations`, `random_seed`, `vertex_point_map`, `geom_traits`, ...)
// chain after them:  `parameters::kernel_width_factor(0.3).number_of_iterations(50)`.
namespace internal_np {
enum kernel_width_factor_t      { kernel_width_factor };
enum force_policy_t             { force_policy };
enum visitor_t                  { visitor };
enum lbfgs_history_size_t       { lbfgs_history_size };
enum gradient_tolerance_t       { gradient_tolerance };
enum displacement_tolerance_t   { displacement_tolerance };
enum energy_tolerance_t         { energy_tolerance };
enum number_of_threads_t        { number_of_threads };
enum neighbor_skin_t            { neighbor_skin };
enum initial_points_t           { initial_points };
enum post_pass_t                { post_pass };
enum topology_repairs_t         { topology_repairs };
enum sharp_angle_t              { sharp_angle };
enum features_t                 { features };
enum number_of_vertices_t       { number_of_vertices };
enum extraction_statistics_t    { extraction_statistics };
enum optimization_result_t      { optimization_result };
} // namespace internal_np

namespace parameters {

#define CGAL_APR_ADD_NAMED_PARAMETER(TAG, NAME)                                          \
  template <typename K>                                                                  \
  CGAL::Named_function_parameters<K, internal_np::TAG>                                   \
  NAME(const K& k)                                                                       \
  { return CGAL::Named_function_parameters<K, internal_np::TAG>(k); }                    \
  template <typename K, typename T, typename Tag, typename Base>                         \
  CGAL::Named_function_parameters<K, internal_np::TAG,                                   \
                                  CGAL::Named_function_parameters<T, Tag, Base> >        \
  NAME(const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& np)              \
  { return CGAL::Named_function_parameters<K, internal_np::TAG,                          \
                                  CGAL::Named_function_parameters<T, Tag, Base> >(k, np); }

// The functions generated below are documented, one page per named parameter, in
// doc/Anisotropic_particle_remeshing/Reference/named_parameters.h (Doxygen cannot attach
// a comment to each of the two overloads that one macro call declares).
/// \cond SKIP_IN_MANUAL

/// c_sigma in sigma = c_sigma sqrt(|embedded area| / n) (Sec.\ 4.1); default 0.3
CGAL_APR_ADD_NAMED_PARAMETER(kernel_width_factor_t, kernel_width_factor)
/// `Embedding_space_force` (Eq.\ 21, default), `ASPH_force` (Eq.\ 24) or `Unscaled_force` (Eq.\ 25)
CGAL_APR_ADD_NAMED_PARAMETER(force_policy_t, force_policy)
/// an object with `on_iteration(const Iteration_info&)` returning `false` to stop (see `Default_visitor`)
CGAL_APR_ADD_NAMED_PARAMETER(visitor_t, visitor)
/// the L-BFGS memory m; default 7
CGAL_APR_ADD_NAMED_PARAMETER(lbfgs_history_size_t, lbfgs_history_size)
/// stop when sigma max_i |F_i| falls below this fraction of its initial value; default 1e-7
CGAL_APR_ADD_NAMED_PARAMETER(gradient_tolerance_t, gradient_tolerance)
/// stop when no particle moves more than this many sigma in an iteration; default 1e-5
CGAL_APR_ADD_NAMED_PARAMETER(displacement_tolerance_t, displacement_tolerance)
/// stop when the lowest energy reached fell by at most this fraction over the last 10 iterations; default 0 (off)
CGAL_APR_ADD_NAMED_PARAMETER(energy_tolerance_t, energy_tolerance)
/// number of worker threads (parallel builds only); default: all cores
CGAL_APR_ADD_NAMED_PARAMETER(number_of_threads_t, number_of_threads)
/// neighbour-list skin, in units of the 5 sigma cut-off; default 0.5
CGAL_APR_ADD_NAMED_PARAMETER(neighbor_skin_t, neighbor_skin)
/// a range of points to start from instead of the random initialization
CGAL_APR_ADD_NAMED_PARAMETER(initial_points_t, initial_points)

/// whether the mesh extraction runs the metric flips and smoothing post-pass; default true
CGAL_APR_ADD_NAMED_PARAMETER(post_pass_t, post_pass)
/// rounds of particle insertion that topology control may use; default 60
CGAL_APR_ADD_NAMED_PARAMETER(topology_repairs_t, topology_repairs)
/// edges whose dihedral angle exceeds this many degrees are feature edges; default 180 (none)
CGAL_APR_ADD_NAMED_PARAMETER(sharp_angle_t, sharp_angle)
/// whether borders and constrained edges are followed as feature curves; default true
CGAL_APR_ADD_NAMED_PARAMETER(features_t, features)
/// the number of output vertices of `CGAL::anisotropic_particle_remeshing()`; default: the input's
CGAL_APR_ADD_NAMED_PARAMETER(number_of_vertices_t, number_of_vertices)

/// \endcond

#undef CGAL_APR_ADD_NAMED_PARAMETER

// Output parameters: the object is filled by the call, so it is held by reference
// (CGAL's `get_parameter_reference()` returns `T&` for a `std::reference_wrapper<T>`).
#define CGAL_APR_ADD_OUTPUT_PARAMETER(TAG, NAME)                                         \
  template <typename K>                                                                  \
  CGAL::Named_function_parameters<std::reference_wrapper<K>, internal_np::TAG>           \
  NAME(K& k)                                                                             \
  { return CGAL::Named_function_parameters<std::reference_wrapper<K>, internal_np::TAG>(std::ref(k)); } \
  template <typename K, typename T, typename Tag, typename Base>                         \
  CGAL::Named_function_parameters<std::reference_wrapper<K>, internal_np::TAG,           \
                                  CGAL::Named_function_parameters<T, Tag, Base> >        \
  NAME(K& k, const CGAL::Named_function_parameters<T, Tag, Base>& np)                    \
  { return CGAL::Named_function_parameters<std::reference_wrapper<K>, internal_np::TAG,  \
                                  CGAL::Named_function_parameters<T, Tag, Base> >(std::ref(k), np); }

/// \cond SKIP_IN_MANUAL
/// an `Extraction_statistics` that `CGAL::anisotropic_particle_remeshing()` fills
CGAL_APR_ADD_OUTPUT_PARAMETER(extraction_statistics_t, extraction_statistics)
/// an `Optimization_result` that `CGAL::anisotropic_particle_remeshing()` fills
CGAL_APR_ADD_OUTPUT_PARAMETER(optimization_result_t, optimization_result)
/// \endcond

#undef CGAL_APR_ADD_OUTPUT_PARAMETER

} // namespace parameters
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_PARAMETERS_H
