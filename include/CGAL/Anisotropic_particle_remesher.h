// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHER_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHER_H

#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/force_policies.h>
#include <CGAL/Anisotropic_particle_remeshing/parameters.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Initialization.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Lbfgs_optimizer.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Particle_system.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Restricted_voronoi_dual.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/input_defects.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cmath>
#include <random>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {

namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// A visitor that does nothing and never stops the optimization.  Derive from it
/// (or write any class with the same members) to observe or stop a run.
///
/// A visitor is given to `Anisotropic_particle_remesher::optimize()` with the named
/// parameter `visitor` (wrapped in `std::ref()`, so that the call reaches the
/// caller's object and not a copy).  Its member `on_iteration()` is called after every
/// accepted L-BFGS iteration, including the short relaxation runs that follow the
/// separation of coincident particles, on the thread that called `optimize()`.
struct Default_visitor
{
  /// called after each L-BFGS iteration with the figures of that iteration
  /// (`Iteration_info`); the positions it points to are valid during the call only.
  /// \return `false` to stop the optimization (`Optimization_result::stop_reason`
  ///         is then `"visitor"`), `true` to continue; this one always returns `true`
  bool on_iteration(const Iteration_info&) { return true; }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// Largest supported number of particles (output vertices): the neighbour lists use
/// 32-bit indices; the limit keeps far below that and within a few GB of memory.
/// `Anisotropic_particle_remesher::initialize_particles()` throws `Bad_input_error`
/// for a larger count.
constexpr std::size_t maximal_number_of_particles = 20000000;


} // namespace Anisotropic_particle_remeshing

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Particle-based anisotropic surface remeshing (Zhong et al.\ 2013).
///
/// Particles carry pairwise Gaussian energies measured in the metric's embedding
/// space (Eq.\ 12, summed by Eq.\ 13) and are moved by L-BFGS along the force of
/// Eq.\ 21 (projected on the tangent plane, Eq.\ 27) while staying on the input
/// surface; the output mesh is the dual of their anisotropic Voronoi diagram restricted
/// to the surface (Sec.\ 4.3).  The step-wise API is `initialize_particles()`, then
/// `optimize()`, then `extract_mesh()`; each stage can be repeated, and the particles
/// can be read or replaced between stages.
///
/// The remesher keeps pointers to the input mesh and to the metric field: both must
/// outlive it and must not change while it is in use.  Optional settings of each stage
/// are named parameters: CGAL's own (`CGAL::parameters::random_seed()`,
/// `CGAL::parameters::number_of_iterations()`, `CGAL::parameters::number_of_relaxation_steps()`)
/// and those of `CGAL::Anisotropic_particle_remeshing::parameters`, which come first in
/// a chain (`parameters::kernel_width_factor(0.3).number_of_iterations(50)`).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with
///         triangle faces and an internal vertex point map (e.g.\ `CGAL::Surface_mesh`,
///         `CGAL::Polyhedron_3`), without garbage
/// \tparam MetricField a model of `MetricField`
/// \tparam SurfaceTraits a model of `AnisotropicRemeshingSurfaceTraits`; default
///         `Anisotropic_particle_remeshing::Triangle_mesh_surface_traits<TriangleMesh>`
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default: parallel when the package is
///         linked with TBB).  The results do not depend on the number of threads: every
///         loop writes per-particle results and every reduction runs in a fixed order.
///
/// \sa `CGAL::Anisotropic_particle_remeshing::compute_mesh_quality()` to measure the output
///     as in Sec.\ 4.5
template <typename TriangleMesh,
          typename MetricField,
          typename SurfaceTraits = CGAL::Default,
          typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Anisotropic_particle_remesher
{
public:
  /// \name Types
  /// @{

  /// the surface traits: `SurfaceTraits`, or
  /// `Anisotropic_particle_remeshing::Triangle_mesh_surface_traits<TriangleMesh>` by default
  typedef typename CGAL::Default::Get<SurfaceTraits,
    Anisotropic_particle_remeshing::Triangle_mesh_surface_traits<TriangleMesh> >::type Surface_traits;
  /// the metric field type, `MetricField`
  typedef MetricField                                  Metric_field;
  /// the point type of the surface traits
  typedef typename Surface_traits::Point_3             Point_3;
  /// a location on the surface: a face and barycentric coordinates
  /// (`AnisotropicRemeshingSurfaceTraits::Location`)
  typedef typename Surface_traits::Location            Location;
  /// what `optimize()` returns, `Anisotropic_particle_remeshing::Optimization_result`
  typedef Anisotropic_particle_remeshing::Optimization_result Optimization_result;
  /// @}

private:
  typedef Anisotropic_particle_remeshing::internal::Particle_state<Surface_traits> State;

public:
  /// \name Creation
  /// @{

  /// builds the surface structures of `tm` (a `Surface_traits` object, for the default
  /// traits an AABB tree of its faces).
  /// \param tm the input surface; it must outlive the remesher
  /// \param metric the metric field; it must outlive the remesher
  Anisotropic_particle_remesher(const TriangleMesh& tm, const MetricField& metric)
    : m_own_surface(std::make_shared<Surface_traits>(tm)), m_surface(m_own_surface.get()), m_metric(&metric)
  {}

  /// the same on a surface traits object built by the caller (for example a
  /// `Anisotropic_particle_remeshing::Planar_domain_traits` object for a planar domain, or a surface
  /// shared by several remeshers).
  /// \param surface the surface; it must outlive the remesher
  /// \param metric the metric field; it must outlive the remesher
  Anisotropic_particle_remesher(const Surface_traits& surface, const MetricField& metric)
    : m_surface(&surface), m_metric(&metric)
  {}

  /// \cond SKIP_IN_MANUAL
  // The remesher keeps references: a temporary metric field, mesh or surface would be
  // destroyed at the end of the declaration (`remesher(tm, Uniform_metric_field())` read
  // freed memory), so these do not compile.
  Anisotropic_particle_remesher(const TriangleMesh&, const MetricField&&) = delete;
  Anisotropic_particle_remesher(const TriangleMesh&&, const MetricField&) = delete;
  Anisotropic_particle_remesher(const TriangleMesh&&, const MetricField&&) = delete;
  Anisotropic_particle_remesher(const Surface_traits&, const MetricField&&) = delete;
  Anisotropic_particle_remesher(const Surface_traits&&, const MetricField&) = delete;
  Anisotropic_particle_remesher(const Surface_traits&&, const MetricField&&) = delete;
  /// \endcond

  /// @}

  /// \name Stages
  /// @{

  /// places `number_of_vertices` particles with a density proportional to
  /// \f$ \sqrt{\det \mathbf{M}} \f$ (Sec.\ 4.2) and sets the kernel width
  /// \f$ \sigma = c_\sigma \sqrt{|\overline{\Omega}| / n} \f$ (Sec.\ 4.1), with the
  /// embedded area \f$ |\overline{\Omega}| \f$ summed over the faces by Eq.\ 26.
  /// Faces are chosen by stratified sampling of their embedded areas and points
  /// uniformly inside them, so that equal seeds give equal particles.  The metric is
  /// evaluated (and checked) at the three corners of every face.
  ///
  /// \param number_of_vertices the number \f$ n \f$ of particles, i.e.\ of vertices of the
  ///        output mesh (topology control may add a few, see `extract_mesh()`)
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{random_seed}
  ///     \cgalParamDescription{the seed of the random initialization (`CGAL::parameters::random_seed()`)}
  ///     \cgalParamType{unsigned int} \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{kernel_width_factor}
  ///     \cgalParamDescription{\f$ c_\sigma \f$ in \f$ \sigma = c_\sigma \sqrt{|\overline{\Omega}| / n} \f$;
  ///       the paper finds 0.3 best.  A smaller kernel lets particles stop spreading before
  ///       they fill the surface, a larger one blurs the repulsion of close neighbours.
  ///       The value is kept for `optimize()` and `extract_mesh()`.}
  ///     \cgalParamType{double, positive} \cgalParamDefault{0.3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{initial_points}
  ///     \cgalParamDescription{start from these points (each projected onto the closest point
  ///       of the surface) instead of the random sampling; there is then one particle per
  ///       point, and `number_of_vertices` only sets the kernel width, so pass the number of points}
  ///     \cgalParamType{a range of `Point_3`} \cgalParamDefault{none: random sampling}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{the number of worker threads of this call (with TBB only); 0 means all cores}
  ///     \cgalParamType{int} \cgalParamDefault{0}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Anisotropic_particle_remeshing::Bad_input_error if `number_of_vertices` is
  ///         below 3 or above `Anisotropic_particle_remeshing::maximal_number_of_particles`, if the surface has
  ///         no face, if the kernel width factor is not a positive number, if a tensor is
  ///         not finite, not symmetric or not positive definite in the tangent plane of a
  ///         face, or if the embedded area is not positive
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  void initialize_particles(std::size_t number_of_vertices,
                            const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::get_parameter_reference;
    namespace APR = Anisotropic_particle_remeshing;
    if(number_of_vertices < 3 || number_of_vertices > APR::maximal_number_of_particles)
      throw APR::Bad_input_error("the number of vertices must be between 3 and "
                                 + std::to_string(APR::maximal_number_of_particles)
                                 + ", got " + std::to_string(number_of_vertices));
    if(m_surface->number_of_faces() == 0)
      throw APR::Bad_input_error("the input surface has no faces");
    const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    m_kernel_width_factor = choose_parameter(get_parameter(np, APR::internal_np::kernel_width_factor), 0.3);
    if(!(m_kernel_width_factor > 0.0) || !std::isfinite(m_kernel_width_factor))
      throw APR::Bad_input_error("the kernel width factor must be a positive number");

    run_in_arena(np, [&]
    {
      m_face_weights = APR::internal::embedded_face_areas<ConcurrencyTag>(*m_surface, *m_metric);
      m_embedded_area = 0.0;
      for(double w : m_face_weights) m_embedded_area += w;
      if(!(m_embedded_area > 0.0) || !std::isfinite(m_embedded_area))
        throw APR::Bad_input_error("the embedded area of the surface (Eq. 26) is "
                                   + std::to_string(m_embedded_area) + ": the metric collapses the surface");
      m_kernel_width = m_kernel_width_factor * std::sqrt(m_embedded_area / double(number_of_vertices));

      State st;
      place_particles(st, number_of_vertices, seed, get_parameter_reference(np, APR::internal_np::initial_points));
      make_system<APR::Embedding_space_force>().update_all_metrics(st);
      m_state = std::move(st);
    });
    m_initialized = true;
  }

  /// runs the particle optimization (Algorithm 1 of the paper) and returns what happened.
  ///
  /// Each iteration evaluates the energy of Eq.\ 13 and the forces of Eq.\ 21 (or of the
  /// chosen policy) over pairs closer than \f$ 5\sigma \f$ in the metric, projects the forces
  /// on the tangent planes (Eq.\ 27), takes an L-BFGS step (in each particle's embedding
  /// coordinates for Eq.\ 21) with a non-monotone backtracking line search, and projects
  /// the particles back onto the surface.  The search direction is checked for descent
  /// and the L-BFGS memory reset when it is not, since the force of Eq.\ 21 is not the
  /// exact gradient of the energy when the metric varies.  At the end, particles that
  /// coincide (several of them projected onto the same convex corner of the surface) are
  /// moved apart and relaxed by up to three short runs of 10 iterations (and moved apart
  /// once more without relaxation if they still coincide).
  ///
  /// \param np an optional sequence of named parameters among the ones listed below
  /// \return the iteration count, the initial and final energy and force norms, the
  ///         reason of the stop and the work done (see `Optimization_result`)
  /// \pre `initialize_particles()` was called.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{number_of_iterations}
  ///     \cgalParamDescription{the maximal number of L-BFGS iterations (`CGAL::parameters::number_of_iterations()`)}
  ///     \cgalParamType{unsigned int} \cgalParamDefault{100}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{force_policy}
  ///     \cgalParamDescription{the force of Eq.\ 21 (`Anisotropic_particle_remeshing::Embedding_space_force`), of Eq.\ 24
  ///       (`Anisotropic_particle_remeshing::ASPH_force`) or of Eq.\ 25 (`Anisotropic_particle_remeshing::Unscaled_force`);
  ///       only the type of the value matters.  All three give the same result for a uniform
  ///       metric; for a varying one only Eq.\ 21 gives uniform embedded areas (Sec.\ 3.3).}
  ///     \cgalParamType{one of the three force policy classes} \cgalParamDefault{`Anisotropic_particle_remeshing::Embedding_space_force()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{visitor}
  ///     \cgalParamDescription{an object whose member `bool on_iteration(const Iteration_info&)` is called
  ///       after every iteration and stops the run by returning `false`; pass it as
  ///       `std::ref(visitor)`}
  ///     \cgalParamType{a class with the member of `Anisotropic_particle_remeshing::Default_visitor`}
  ///     \cgalParamDefault{`Anisotropic_particle_remeshing::Default_visitor`, which never stops}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{lbfgs_history_size}
  ///     \cgalParamDescription{the L-BFGS memory \f$ m \f$: the number of past steps that model the
  ///       curvature of the energy; 1 is close to a steepest descent, larger values cost
  ///       memory (two vectors of \f$ 3n \f$ doubles per step) for a small gain}
  ///     \cgalParamType{int, positive} \cgalParamDefault{7}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{gradient_tolerance}
  ///     \cgalParamDescription{stop when \f$ \sigma \max_i |\mathbf{F}_i| \f$ falls below this fraction of
  ///       its initial value (`stop_reason` `"gradient"`)}
  ///     \cgalParamType{double} \cgalParamDefault{1e-7}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{displacement_tolerance}
  ///     \cgalParamDescription{stop when no particle moved more than this many kernel widths
  ///       \f$ \sigma \f$ in an iteration (`stop_reason` `"displacement"`); a move is measured in
  ///       the particle's embedding coordinates for Eq.\ 21, in the Euclidean norm for the
  ///       other force policies}
  ///     \cgalParamType{double} \cgalParamDefault{1e-5}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{neighbor_skin}
  ///     \cgalParamDescription{the margin of the neighbour lists, in units of the \f$ 5\sigma \f$ cut-off:
  ///       the lists are searched with a larger radius and reused until two particles may
  ///       have come closer than the margin.  A larger skin means fewer rebuilds but longer
  ///       lists; the energy and forces do not depend on it (up to rounding)}
  ///     \cgalParamType{double, positive} \cgalParamDefault{0.5}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{the number of worker threads of this call (with TBB only); 0 means all cores}
  ///     \cgalParamType{int} \cgalParamDefault{0}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Anisotropic_particle_remeshing::Bad_input_error if the metric is not finite,
  ///         not symmetric or not positive definite at a position a particle moves to
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Optimization_result optimize(const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::get_parameter_reference;
    namespace APR = Anisotropic_particle_remeshing;
    CGAL_precondition(m_initialized);
    typedef typename CGAL::internal_np::Lookup_named_param_def<APR::internal_np::force_policy_t,
              NamedParameters, APR::Embedding_space_force>::type Force;
    APR::internal::Lbfgs_settings s;
    s.max_iterations = int(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 100u));
    s.history = choose_parameter(get_parameter(np, APR::internal_np::lbfgs_history_size), 7);
    s.gradient_tolerance = choose_parameter(get_parameter(np, APR::internal_np::gradient_tolerance), 1e-7);
    s.displacement_tolerance = choose_parameter(get_parameter(np, APR::internal_np::displacement_tolerance), 1e-5);
    const double skin = choose_parameter(get_parameter(np, APR::internal_np::neighbor_skin), 0.5);

    APR::Default_visitor default_visitor;
    auto& visitor = choose_parameter(get_parameter_reference(np, APR::internal_np::visitor), default_visitor);

    Optimization_result res;
    run_in_arena(np, [&]
    {
      auto sys = make_system<Force>(skin);
      res = APR::internal::lbfgs_optimize(sys, m_state, s, visitor);
      // Particles projected onto the same convex corner of the surface coincide, and
      // the Gaussian force vanishes at zero distance: they would stay together.  Move
      // the extra ones to random points of their faces (deterministic) and relax; the
      // relaxation can bring them back together, so the last round does not relax
      // (coincident particles have no restricted Voronoi dual).
      for(int round = 0; round < 4 && res.stop_reason != "visitor"; ++round)
      {
        const std::size_t moved = separate_coincident_particles(sys, round);
        if(moved == 0) break;
        res.separated_particles += moved;
        if(round == 3) break;
        APR::internal::Lbfgs_settings relax = s;
        relax.max_iterations = 10;
        const Optimization_result r2 = APR::internal::lbfgs_optimize(sys, m_state, relax, visitor);
        res.iterations += r2.iterations;
        res.evaluations += r2.evaluations;
        res.restarts += r2.restarts;
        res.energy_final = r2.energy_final;
        res.gradient_norm_final = r2.gradient_norm_final;
        res.neighbor_rebuilds = r2.neighbor_rebuilds;
        res.time += r2.time;
      }
    });
    m_last_result = res;
    return res;
  }

  /// computes the anisotropic Voronoi diagram of the particles restricted to the surface
  /// (Du and Wang's definition, Eq.\ 4: the metric is taken at the point being classified)
  /// and writes its dual into `out` (Sec.\ 4.3): one vertex per particle, in particle
  /// order, and one triangle per point where three cells meet, oriented as the input.
  ///
  /// The cells are computed on a refinement of the input by metric longest-edge
  /// bisection (the geometry is unchanged) whose small faces are labelled with their
  /// closest particle by a front propagation, so that every cell is connected.  Where a
  /// cell is not a disk, two cells share several arcs, or a boundary loop meets fewer
  /// than three cells, a particle is inserted in the offending cell and the labels are
  /// updated (topology control, Yan et al.\ 2009).  The optional post-pass then flips
  /// edges whose flipped pair is better in the metric and, if asked, smooths the vertices;
  /// it is undone if it breaks a check.  Topology control adds particles and smoothing
  /// moves them: the particles of the remesher are replaced by the vertices of `out`.
  ///
  /// On success, `out` is a 2-manifold triangle mesh without duplicate or degenerate
  /// triangle whose connected components, Euler characteristics and boundary loops are
  /// those of the input, so it has the input's topology.  This is checked, not assumed:
  /// when it cannot be achieved, `valid` is `false`, `failure` says why and `out` is empty.
  ///
  /// \tparam OutputMesh a model of `MutableFaceGraph` with an internal vertex point map
  ///         whose value type is constructible from three `double`s
  /// \param out receives the mesh; it is cleared first
  /// \param np an optional sequence of named parameters among the ones listed below
  /// \return what the extraction did (`Anisotropic_particle_remeshing::Extraction_statistics`);
  ///         check its member `valid` before using `out`
  /// \pre `initialize_particles()` was called.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{post_pass}
  ///     \cgalParamDescription{whether to run the post-pass (metric edge flips, then
  ///       `number_of_relaxation_steps` smoothing steps); `false` gives the raw dual}
  ///     \cgalParamType{bool} \cgalParamDefault{true}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{topology_repairs}
  ///     \cgalParamDescription{the maximal number of rounds of particle insertion of the
  ///       topology control; the extraction fails when the cells still violate a condition
  ///       after them (a flipped dual triangle gets a particle at its junction, a region
  ///       that is not a disk one at its face farthest from its particle)}
  ///     \cgalParamType{int} \cgalParamDefault{60}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_relaxation_steps}
  ///     \cgalParamDescription{guarded metric smoothing steps of the post-pass after the flips
  ///       (`CGAL::parameters::number_of_relaxation_steps()`): each vertex moves half-way to the
  ///       metric centroid of its neighbours, projected back onto the surface, unless that
  ///       lowers the minimal quality of its triangles or spreads their metric areas.  They
  ///       raise G and the angles, at some cost in the evenness of the areas (benchmark
  ///       cases, 8,000 vertices, 50 iterations: cyclide 0 steps G_avg 0.905, theta_min
  ///       29.9, G_area std 0.084; 1 step 0.911, 33.1, 0.088; ellipsoid (10,1,1) 0 steps
  ///       G_avg 0.933, theta_min 38.4, G_area std 0.048; 1 step 0.937, 39.4, 0.055)}
  ///     \cgalParamType{unsigned int} \cgalParamDefault{1}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{the number of worker threads of this call (with TBB only); 0 means all cores}
  ///     \cgalParamType{int} \cgalParamDefault{0}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <typename OutputMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Anisotropic_particle_remeshing::Extraction_statistics
  extract_mesh(OutputMesh& out, const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    namespace APR = Anisotropic_particle_remeshing;
    CGAL_precondition(m_initialized);
    APR::internal::Dual_options options;
    options.post_pass = choose_parameter(get_parameter(np, APR::internal_np::post_pass), true);
    options.max_topology_repairs = choose_parameter(get_parameter(np, APR::internal_np::topology_repairs),
                                                    options.max_topology_repairs);
    options.smoothing_iterations = int(choose_parameter(
      get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 1u));
    std::vector<Point_3> sites = particle_points();
    std::vector<Location> locations = m_state.location;
    APR::Extraction_statistics stats;
    run_in_arena(np, [&]
    {
      stats = APR::internal::restricted_voronoi_dual<Surface_traits, MetricField, OutputMesh, ConcurrencyTag>(
                *m_surface, *m_metric, sites, locations, out, options);
      if(!stats.valid)
      {
        const std::string note = APR::internal::self_intersection_note<ConcurrencyTag>(*m_surface);
        if(!note.empty()) stats.failure += "; " + note;
        if(stats.failure_located)
        {
          const std::string thin = APR::internal::thin_part_note(*m_surface, stats.failure_point);
          if(!thin.empty()) stats.failure += "; " + thin;
        }
      }
      State st;
      st.resize(sites.size());
      for(std::size_t i = 0; i < sites.size(); ++i)
      {
        st.location[i] = locations[i];
        st.x[i] = Surface_traits::to_eigen(sites[i]);
      }
      make_system<APR::Embedding_space_force>().update_all_metrics(st);
      m_state = std::move(st);
    });
    return stats;
  }
  /// @}

  /// \name Access
  /// @{

  /// \return the number of particles (0 before `initialize_particles()`)
  std::size_t number_of_particles() const { return m_state.size(); }
  /// \return the particle positions, in particle order (after `extract_mesh()`, the
  ///         positions of the vertices of its output)
  std::vector<Point_3> particle_points() const
  {
    std::vector<Point_3> out;
    out.reserve(m_state.size());
    for(const auto& x : m_state.x) out.emplace_back(x[0], x[1], x[2]);
    return out;
  }
  /// \return the locations of the particles on the surface (face and barycentric
  ///         coordinates), in particle order
  const std::vector<Location>& particle_locations() const { return m_state.location; }
  /// \return the metric at each particle, restricted to its tangent plane
  ///         (\f$ \mathbf{P}\mathbf{M}\mathbf{P} \f$ with \f$ \mathbf{P} = \mathbf{I} - \mathbf{n}\mathbf{n}^T \f$),
  ///         in particle order
  const std::vector<Eigen::Matrix3d>& particle_metrics() const { return m_state.metric; }
  /// \return the kernel width \f$ \sigma \f$ (Sec.\ 4.1) set by `initialize_particles()`
  double kernel_width() const { return m_kernel_width; }
  /// \return the kernel width factor \f$ c_\sigma \f$ used by the last `initialize_particles()`
  double kernel_width_factor() const { return m_kernel_width_factor; }
  /// \return the area \f$ |\overline{\Omega}| \f$ of the surface in the embedding space,
  ///         the sum of Eq.\ 26 over the faces
  double embedded_area() const { return m_embedded_area; }
  /// \return the surface the particles live on
  const Surface_traits& surface() const { return *m_surface; }
  /// \return the metric field
  const MetricField& metric() const { return *m_metric; }
  /// \return the energy of Eq.\ 13 of the current particles (each pair term shifted by
  ///         its value at the \f$ 5\sigma \f$ cut-off, as in the optimization)
  double energy() const
  {
    auto sys = make_system<Anisotropic_particle_remeshing::Embedding_space_force>();
    std::vector<Eigen::Vector3d> g;
    return sys.evaluate(m_state, g);
  }
  /// \return the result of the last call to `optimize()`
  const Optimization_result& last_optimization() const { return m_last_result; }
  /// @}

  /// \name Modification
  /// @{

  /// replaces the particles (for example after a restart from saved positions); each
  /// point is projected onto the closest point of the surface.  The kernel width is
  /// kept.
  /// \tparam PointRange a range of `Point_3`
  /// \param points the new particle positions
  /// \pre `initialize_particles()` was called.
  /// \throws Anisotropic_particle_remeshing::Bad_input_error if the metric is not valid
  ///         at one of the projected points
  template <typename PointRange>
  void set_particles(const PointRange& points)
  {
    CGAL_precondition(m_kernel_width > 0.0);
    State st;
    place_from_points(st, points);
    make_system<Anisotropic_particle_remeshing::Embedding_space_force>().update_all_metrics(st);
    m_state = std::move(st);
  }

  /// @}

private:
  template <typename Force>
  Anisotropic_particle_remeshing::internal::Particle_system<Surface_traits, MetricField, Force, ConcurrencyTag>
  make_system(double skin = 0.5) const
  {
    typedef Anisotropic_particle_remeshing::internal::Particle_system<Surface_traits, MetricField, Force, ConcurrencyTag> System;
    typename System::Settings settings;
    settings.sigma = m_kernel_width;
    settings.skin = skin;
    return System(*m_surface, *m_metric, settings);
  }

  // moves all but one of every group of coincident particles to a random point of its
  // face and returns how many moved.  Coincident: closer than 1e-9 of the bounding-box
  // diagonal, or facing the same way (normals less than 60 degrees apart: not the two
  // sides of a thin part) and closer than 1 % of the kernel width in the mean metric of
  // the two (a Gaussian force of at most 1 % of its peak; optimized neighbours are about
  // 3.6 kernel widths apart).  (Two particles 2.6e-8 apart on the boundary of CGAL's
  // horizons.off, curvature metric, 4,000 vertices, stayed there and made a triangle of
  // 7e-6 degrees.)
  template <typename System>
  std::size_t separate_coincident_particles(const System& sys, int round)
  {
    namespace APRi = Anisotropic_particle_remeshing::internal;
    const double tol = 0.01 * m_kernel_width, floor = 1e-9 * m_surface->bbox_diagonal();
    double window = floor;   // the Euclidean reach of tol, from the smallest tangent eigenvalues
    for(std::size_t i = 0; i < m_state.size(); ++i)
    {
      const double lmin = APRi::tangent_eigenvalues(m_state.metric[i]).first;
      window = std::max(window, lmin > 0.0 ? tol / std::sqrt(lmin) : 1e-2 * m_surface->bbox_diagonal());
    }
    window = std::min(window, 1e-2 * m_surface->bbox_diagonal());
    const auto& x = m_state.x;
    const auto close = [&](std::size_t i, std::size_t j)
    {
      const Eigen::Vector3d d = x[i] - x[j];
      const double e2 = d.squaredNorm();
      if(e2 <= floor * floor) return true;
      return e2 <= window * window && m_state.normal[i].dot(m_state.normal[j]) > APRi::crease_cosine
             && 0.5 * d.dot((m_state.metric[i] + m_state.metric[j]) * d) <= tol * tol;
    };
    const std::vector<std::size_t> extras = APRi::coincident_extras(m_state.x, window, close);
    std::mt19937_64 rng(0x9e3779b97f4a7c15ULL + std::uint64_t(round));
    for(std::size_t i : extras)
    {
      const double r1 = std::sqrt(APRi::uniform01(rng));
      const double r2 = APRi::uniform01(rng);
      m_state.location[i].second = {{1.0 - r1, r1 * (1.0 - r2), r1 * r2}};
      m_state.x[i] = Surface_traits::to_eigen(m_surface->point(m_state.location[i]));
      sys.update_metric(m_state, i);
    }
    return extras.size();
  }

  void place_particles(State& st, std::size_t n, unsigned int seed, CGAL::internal_np::Param_not_found)
  {
    const std::vector<Location> locs =
      Anisotropic_particle_remeshing::internal::sample_locations(*m_surface, m_face_weights, n, seed);
    st.resize(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      st.location[i] = locs[i];
      st.x[i] = Surface_traits::to_eigen(m_surface->point(locs[i]));
    }
  }

  template <typename PointRange>
  void place_particles(State& st, std::size_t, unsigned int, const PointRange& points)
  {
    place_from_points(st, points);
  }

  template <typename PointRange>
  void place_from_points(State& st, const PointRange& points)
  {
    std::vector<Point_3> pts(std::begin(points), std::end(points));
    st.resize(pts.size());
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      const auto proj = m_surface->project(pts[i]);
      st.location[i] = proj.second;
      st.x[i] = Surface_traits::to_eigen(m_surface->point(proj.second));
    }
  }

  template <typename NamedParameters, typename F>
  void run_in_arena(const NamedParameters& np, const F& f) const
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::get_parameter_reference;
    const int threads = choose_parameter(get_parameter(np, Anisotropic_particle_remeshing::internal_np::number_of_threads), 0);
#ifdef CGAL_LINKED_WITH_TBB
    if(threads > 0)
    {
      tbb::task_arena arena(threads);
      arena.execute(f);
      return;
    }
#endif
    CGAL_USE(threads);
    f();
  }

  std::shared_ptr<Surface_traits> m_own_surface;
  const Surface_traits* m_surface;
  const MetricField* m_metric;
  std::vector<double> m_face_weights;
  double m_embedded_area = 0.0;
  double m_kernel_width = 0.0;
  double m_kernel_width_factor = 0.3;
  bool m_initialized = false;
  State m_state;
  Optimization_result m_last_result;
};

} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHER_H
