// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_H

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Extraction_statistics.h>
#include <CGAL/Anisotropic_particle_remeshing/Optimization_result.h>
#include <CGAL/Anisotropic_particle_remeshing/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>

namespace CGAL {

namespace Anisotropic_particle_remeshing {
namespace internal {

// Fills an output named parameter if it was given.
template <typename T>
void set_output_parameter(CGAL::internal_np::Param_not_found, const T&) {}

template <typename T>
void set_output_parameter(T& target, const T& value) { target = value; }

} // namespace internal
} // namespace Anisotropic_particle_remeshing

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// remeshes `tm` into `out` so that the triangles of `out` follow the metric `metric`,
/// with the number of vertices asked for: the particle method of Zhong et al. 2013 in one
/// call.  This is `Anisotropic_particle_remesher<TriangleMesh, MetricField>`'s
/// `initialize_particles()`, `optimize()` and `extract_mesh()` with the same named
/// parameters `np`; use the class to run the stages one by one, to repeat one, or to keep
/// the particles.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (a triangle mesh), e.g. `Surface_mesh`
///         or `Polyhedron_3`
/// \tparam MetricField a model of `MetricField`
/// \tparam OutputMesh a model of `MutableFaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the input surface: a valid, manifold, oriented triangle mesh (read user
///        files with `Anisotropic_particle_remeshing::read_input_mesh()`)
/// \param metric the metric field on `tm`
/// \param out receives the output mesh (cleared first); not to be used if the function
///        returns `false`
/// \param np an optional sequence of named parameters among those below; each is also
///        documented with the stage of `Anisotropic_particle_remesher` that reads it
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_vertices}
///     \cgalParamDescription{the number of output vertices (particles); topology control
///       may add a few (`Extraction_statistics::inserted_particles`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{`num_vertices(tm)`}
///     \cgalParamExtra{`Anisotropic_particle_remeshing::parameters::number_of_vertices()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the maximal number of L-BFGS iterations of `optimize()`}
///     \cgalParamType{unsigned int} \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{random_seed}
///     \cgalParamDescription{the seed of the random initialization; equal seeds give equal outputs}
///     \cgalParamType{unsigned int} \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{extraction_statistics}
///     \cgalParamDescription{receives what the mesh extraction did, including why it
///       failed when the function returns `false`}
///     \cgalParamType{`Anisotropic_particle_remeshing::Extraction_statistics&`}
///     \cgalParamDefault{not filled}
///     \cgalParamExtra{`Anisotropic_particle_remeshing::parameters::extraction_statistics(stats)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{optimization_result}
///     \cgalParamDescription{receives what the optimizer did (iterations, energies)}
///     \cgalParamType{`Anisotropic_particle_remeshing::Optimization_result&`}
///     \cgalParamDefault{not filled}
///   \cgalParamNEnd
///   \cgalParamNBegin{kernel_width_factor, force_policy, visitor, number_of_threads, features, sharp_angle, post_pass, number_of_relaxation_steps, ...}
///     \cgalParamDescription{as for `Anisotropic_particle_remesher::initialize_particles()`,
///       `optimize()` and `extract_mesh()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns `true` if `out` is a valid mesh with the input's topology
///          (`Extraction_statistics::valid`)
/// \throws Anisotropic_particle_remeshing::Bad_input_error if the number of vertices is
///         below 3 or the metric is not positive definite where a particle goes
template <typename TriangleMesh,
          typename MetricField,
          typename OutputMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
bool anisotropic_particle_remeshing(const TriangleMesh& tm,
                                    const MetricField& metric,
                                    OutputMesh& out,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace APR = Anisotropic_particle_remeshing;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;
  const std::size_t n = choose_parameter(get_parameter(np, APR::internal_np::number_of_vertices),
                                         static_cast<std::size_t>(num_vertices(tm)));
  Anisotropic_particle_remesher<TriangleMesh, MetricField> remesher(tm, metric);
  remesher.initialize_particles(n, np);
  const APR::Optimization_result result = remesher.optimize(np);
  const APR::Extraction_statistics stats = remesher.extract_mesh(out, np);
  APR::internal::set_output_parameter(get_parameter_reference(np, APR::internal_np::optimization_result), result);
  APR::internal::set_output_parameter(get_parameter_reference(np, APR::internal_np::extraction_statistics), stats);
  return stats.valid;
}

} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_H
