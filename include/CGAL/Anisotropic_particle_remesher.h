// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHER_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHER_H

#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/feature_conformity.h>
#include <CGAL/Anisotropic_particle_remeshing/force_policies.h>
#include <CGAL/Anisotropic_particle_remeshing/parameters.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Feature_grading.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Initialization.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Lbfgs_optimizer.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Particle_system.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Restricted_voronoi_dual.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Surface_features.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Thin_patches.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/input_defects.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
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
  // the metric of the optimization and of the dual: the user's, made denser next to bent
  // curves (Feature_grading.h)
  typedef Anisotropic_particle_remeshing::internal::Graded_metric_field<MetricField, Surface_traits> Working_metric;

public:
  /// \name Creation
  /// @{

  /// builds the surface structures of `tm` (a `Surface_traits` object, for the default
  /// traits an AABB tree of its faces).
  /// \param tm the input surface; it must outlive the remesher
  /// \param metric the metric field; it must outlive the remesher
  Anisotropic_particle_remesher(const TriangleMesh& tm, const MetricField& metric)
    : m_own_surface(std::make_shared<Surface_traits>(tm)), m_surface(m_own_surface.get()), m_metric(&metric),
      m_working(metric, *m_surface)
  {}

  /// the same on a surface traits object built by the caller (for example a
  /// `Anisotropic_particle_remeshing::Planar_domain_traits` object for a planar domain, or a surface
  /// shared by several remeshers).
  /// \param surface the surface; it must outlive the remesher
  /// \param metric the metric field; it must outlive the remesher
  Anisotropic_particle_remesher(const Surface_traits& surface, const MetricField& metric)
    : m_surface(&surface), m_metric(&metric), m_working(metric, surface)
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
  ///   \cgalParamNBegin{features}
  ///     \cgalParamDescription{whether the borders, the constrained edges and the sharp edges are
  ///       feature curves: sampled first by 1D particle systems (their particles are the first
  ///       ones, `number_of_feature_particles()`), kept by `optimize()` and by the output of
  ///       `extract_mesh()` (see the user manual, "Boundaries, Corners and Sharp Creases")}
  ///     \cgalParamType{bool} \cgalParamDefault{`true` if `sharp_angle`, `edge_is_constrained_map` or
  ///       `vertex_is_constrained_map` is given, else `false` (the paper's method)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{edge_is_constrained_map}
  ///     \cgalParamDescription{a property map telling which edges of the input are feature edges,
  ///       besides the borders (`CGAL::parameters::edge_is_constrained_map()`)}
  ///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%edge_descriptor`
  ///       as key type and `bool` as value type}
  ///     \cgalParamDefault{no constrained edge}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_is_constrained_map}
  ///     \cgalParamDescription{a property map telling which vertices are corners: output vertices
  ///       (`CGAL::parameters::vertex_is_constrained_map()`)}
  ///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
  ///       as key type and `bool` as value type}
  ///     \cgalParamDefault{no constrained vertex}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{sharp_angle}
  ///     \cgalParamDescription{edges whose dihedral angle exceeds this many degrees are feature
  ///       edges too (`CGAL::Polygon_mesh_processing::detect_sharp_edges()`), and a vertex where a
  ///       feature curve turns by more than it (60 degrees when it is 180) is a corner; a chain
  ///       of sharp edges shorter than two particle spacings that ends at a vertex of no other
  ///       feature edge, or closes on itself, is not a feature (noise of the tessellation on
  ///       organic meshes; borders and constrained edges always are)}
  ///     \cgalParamType{double, in (0, 180]} \cgalParamDefault{180 (no sharp edge)}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Anisotropic_particle_remeshing::Bad_input_error if the features take all of
  ///         `number_of_vertices` (their corners and curves need more than that)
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
      m_working.set_scale(nullptr);
      m_face_weights = APR::internal::embedded_face_areas<ConcurrencyTag>(*m_surface, *m_metric);
      m_embedded_area = 0.0;
      for(double w : m_face_weights) m_embedded_area += w;
      if(!(m_embedded_area > 0.0) || !std::isfinite(m_embedded_area))
        throw APR::Bad_input_error("the embedded area of the surface (Eq. 26) is "
                                   + std::to_string(m_embedded_area) + ": the metric collapses the surface");
      m_kernel_width = m_kernel_width_factor * std::sqrt(m_embedded_area / double(number_of_vertices));

      detect_features(np, number_of_vertices);
      State st;
      const std::size_t nf = place_feature_particles(st, number_of_vertices);
      if(m_working.graded())   // the kernel width of the denser metric (Feature_grading.h)
        m_kernel_width = m_kernel_width_factor * std::sqrt(m_graded_area / double(number_of_vertices));
      State free_st;
      place_particles(free_st, number_of_vertices - nf, seed, get_parameter_reference(np, APR::internal_np::initial_points));
      append_free(st, free_st);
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
  ///   \cgalParamNBegin{energy_tolerance}
  ///     \cgalParamDescription{stop when the lowest energy reached has fallen by at most this fraction
  ///       of its value over the last 10 iterations (`stop_reason` `"energy"`); 0 turns the test off.
  ///       The best energy, not the last one, is compared, since the non-monotone line search lets
  ///       the energy bump near the equilibrium.  It saves the evaluations of a stalled run (the
  ///       cyclide of the benchmark, 8,000 particles: 1e-5 stops at iteration 62 after 86
  ///       evaluations instead of 77 and 175), at a small cost in quality (G_avg 0.916 instead of
  ///       0.918): the mesh still improves while the energy stalls}
  ///     \cgalParamType{double, non-negative} \cgalParamDefault{0 (off)}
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
    // (features: the particles of the feature curves and corners stay where
    // initialize_particles() put them, the others keep to their patches)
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
    s.energy_tolerance = choose_parameter(get_parameter(np, APR::internal_np::energy_tolerance), 0.0);
    const double skin = choose_parameter(get_parameter(np, APR::internal_np::neighbor_skin), 0.5);

    APR::Default_visitor default_visitor;
    auto& visitor = choose_parameter(get_parameter_reference(np, APR::internal_np::visitor), default_visitor);

    Optimization_result res;
    run_in_arena(np, [&]
    {
      auto sys = make_system<Force>(skin);
      // with features, the extra runs stay within the iteration budget (until the sliding
      // starts, without the iterations reserved for it)
      const int slide_iterations = has_features() ? s.max_iterations / 5 : 0;
      int budget = s.max_iterations - slide_iterations;
      auto relax = [&](int iterations)
      {
        if(has_features()) iterations = std::min(iterations, budget - res.iterations);
        if(iterations <= 0) return;
        APR::internal::Lbfgs_settings rs = s;
        rs.max_iterations = iterations;
        const Optimization_result r2 = APR::internal::lbfgs_optimize(sys, m_state, rs, visitor);
        res.iterations += r2.iterations;
        res.evaluations += r2.evaluations;
        res.restarts += r2.restarts;
        res.energy_final = r2.energy_final;
        res.gradient_norm_final = r2.gradient_norm_final;
        res.neighbor_rebuilds = r2.neighbor_rebuilds;
        res.time += r2.time;
        if(r2.stop_reason == "visitor") res.stop_reason = "visitor";
      };
      // with features, the curve particles first stay where initialize_particles() put
      // them, equally spaced (the 1D systems at rest), while the surface particles spread
      set_sliding(false);
      APR::internal::Lbfgs_settings main_run = s;
      main_run.max_iterations = budget;
      res = APR::internal::lbfgs_optimize(sys, m_state, main_run, visitor);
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
        relax(10);
      }
      if(!has_features()) return;
      // Surface particles pressed onto a feature curve between two curve particles feel
      // no force across the curve (the forces of particles on a line have no component
      // across it at the line) and stay there; such a particle is moved back into its
      // patch, to where a first row of particles stands, and the system relaxes.  Two
      // released particles can land on the same point: coincident particles are
      // separated in the same rounds.
      auto release = [&](int first_round)
      {
        for(int round = 0; round < 4 && res.stop_reason != "visitor"; ++round)
        {
          const std::size_t released = release_particles_on_features(sys);
          const std::size_t separated = separate_coincident_particles(sys, first_round + round);
          if(released + separated == 0) break;
          res.released_particles += released;
          res.separated_particles += separated;
          if(round == 3) break;
          relax(10);
        }
      };
      release(4);
      // then the curve particles slide along their curves with the surface particles
      // around them (so that the rows on both sides of a narrow part interleave)
      if(res.stop_reason == "visitor") return;
      set_sliding(true);
      budget = s.max_iterations;
      relax(slide_iterations);
      release(8);
    });
    for(std::size_t i = 0; i < m_feature_sites.size(); ++i)   // where the curve particles slid to
      m_feature_sites.s[i] = m_state.curve_s[i];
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
  ///     \cgalParamDescription{the number of rounds of particle insertion of the topology
  ///       control (a flipped dual triangle gets a particle at its junction, a region that
  ///       is not a disk one at its face farthest from its particle); past them it goes on,
  ///       as many rounds again at most, only while the repair of flipped triangles still
  ///       makes progress (the fewest found in one of the last 10 rounds); the extraction
  ///       fails when the cells still violate a condition after that}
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
    APR::internal::Feature_sites fs = m_feature_sites;
    fs.features = m_features.get();
    run_in_arena(np, [&]
    {
      stats = APR::internal::restricted_voronoi_dual<Surface_traits, Working_metric, OutputMesh, ConcurrencyTag>(
                *m_surface, m_working, sites, locations, out, options, has_features() ? &fs : nullptr);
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
      if(has_features()) mark_feature_particles(st);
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
  /// \return the number of feature curves found by `initialize_particles()` (0 without features)
  std::size_t number_of_feature_curves() const { return m_features ? m_features->number_of_curves() : 0; }
  /// \return the number of corners of the features: the fixed particles at input vertices
  ///         where curves meet, end or turn, and constrained vertices (a closed curve
  ///         without corner has one fixed particle more, its seam, counted in
  ///         `number_of_feature_particles()`)
  std::size_t number_of_corners() const { return m_features ? m_features->number_of_corners() : 0; }
  /// \return the number of particles on the features (corners, seams and curve
  ///         particles): the first ones, which `optimize()` does not move
  std::size_t number_of_feature_particles() const { return m_feature_sites.size(); }
  /// measures how `output` (for example the result of `extract_mesh()`) follows the
  /// features this remesher samples: the borders, constrained edges and vertices and the
  /// sharp edges it kept (see `compute_feature_conformity()`, which takes every sharp edge)
  template <typename OutputMesh>
  Anisotropic_particle_remeshing::Feature_conformity feature_conformity(const OutputMesh& output) const
  {
    namespace APR = Anisotropic_particle_remeshing;
    return APR::internal::feature_conformity(m_surface->mesh(), m_features ? *m_features : APR::internal::Surface_features(),
                                             output);
  }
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
    State st, free_st;
    if(has_features())   // the feature particles stay; the points replace the others
    {
      st.resize(m_feature_sites.size());
      for(std::size_t i = 0; i < st.size(); ++i) { st.x[i] = m_state.x[i]; st.location[i] = m_state.location[i]; }
    }
    place_from_points(free_st, points);
    append_free(st, free_st);
    if(has_features()) mark_feature_particles(st);
    make_system<Anisotropic_particle_remeshing::Embedding_space_force>().update_all_metrics(st);
    m_state = std::move(st);
  }

  /// @}

private:
  template <typename Force>
  Anisotropic_particle_remeshing::internal::Particle_system<Surface_traits, Working_metric, Force, ConcurrencyTag>
  make_system(double skin = 0.5) const
  {
    typedef Anisotropic_particle_remeshing::internal::Particle_system<Surface_traits, Working_metric, Force, ConcurrencyTag> System;
    typename System::Settings settings;
    settings.sigma = m_kernel_width;
    settings.skin = skin;
    System sys(*m_surface, m_working, settings);
    if(has_features()) sys.set_features(m_features.get());
    return sys;
  }

  bool has_features() const { return m_features != nullptr && !m_features->empty(); }

  // the feature curves of the input (Surface_features.h) from the named parameters
  template <typename NamedParameters>
  void detect_features(const NamedParameters& np, std::size_t n)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    namespace APR = Anisotropic_particle_remeshing;
    typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
    APR::internal::Feature_settings fset;
    // on when asked, or when a sharp angle or a constrained edge or vertex map is given
    const bool asked = !(CGAL::parameters::is_default_parameter<NamedParameters, APR::internal_np::sharp_angle_t>::value
                         && CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value
                         && CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>::value);
    fset.enabled = choose_parameter(get_parameter(np, APR::internal_np::features), asked);
    fset.sharp_angle = choose_parameter(get_parameter(np, APR::internal_np::sharp_angle), 180.0);
    if(!(fset.sharp_angle > 0.0) || !(fset.sharp_angle <= 180.0))
      throw APR::Bad_input_error("the sharp angle must be in (0, 180] degrees");
    const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                      CGAL::Static_boolean_property_map<edge_descriptor, false>());
    const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                      CGAL::Static_boolean_property_map<vertex_descriptor, false>());
    // sharp chains shorter than two spacings of n hexagonal cells (Eq. 26's area) that end
    // nowhere or close on themselves are noise (internal::prune_short_sharp_chains())
    fset.min_sharp_length = 2.0 * std::sqrt(2.0 * m_embedded_area / (std::sqrt(3.0) * double(n)));
    m_features = std::make_shared<APR::internal::Surface_features>();
    constexpr bool with_embedding = APR::internal::Has_embedding<MetricField, Location, Point_3>::value;
    APR::internal::detect_features(*m_surface, fset, ecm, vcm, *m_features, [&](int f, int ka, int kb) {
      return APR::internal::segment_metric_length<Surface_traits, MetricField, with_embedding>(*m_surface, *m_metric, f, ka, kb);
    });
    m_feature_sites = APR::internal::Feature_sites();
    if(m_features->empty()) m_features.reset();
  }

  // places the anchors and the particles of the curves (the 1D particle systems, see
  // internal::curve_point()) at the spacing the surface particles will have next to them
  // (internal::feature_spacing(); with thin patches internal::thin_patch_spacing(), and
  // their rows staggered, Thin_patches.h); returns their number
  std::size_t place_feature_particles(State& st, std::size_t n)
  {
    namespace APR = Anisotropic_particle_remeshing;
    namespace APRi = Anisotropic_particle_remeshing::internal;
    constexpr bool with_embedding = APRi::Has_embedding<MetricField, Location, Point_3>::value;
    m_sampling_weights.clear();
    if(!has_features()) return 0;
    APRi::Surface_features& F = *m_features;
    APRi::measure_curves<with_embedding>(*m_surface, *m_metric, F);
    double h = APRi::feature_spacing(F, m_embedded_area, n);
    // chords within 0.015 % of the diagonal of the curves (issue target: 0.02 %)
    const double chord_tolerance = 1.5e-4 * m_surface->bbox_diagonal();
    APRi::adapt_curves(*m_surface, F, h, chord_tolerance);
    if constexpr(!with_embedding) h = grade_next_to_bent_curves(F, n, h, chord_tolerance);
    const std::vector<double>& weights = m_working.graded() ? m_graded_weights : m_face_weights;
    const APRi::Patch_boundaries pb = APRi::measure_patches(F, weights, [&](int f, int ka, int kb) {
      return APRi::segment_metric_length<Surface_traits, MetricField, with_embedding>(*m_surface, *m_metric, f, ka, kb);
    });
    const std::vector<char> thin = APRi::thin_patches(pb, h);
    const bool any_thin = std::find(thin.begin(), thin.end(), char(1)) != thin.end();
    double rest_area = 0.0;   // the area of the patches that are not thin
    for(std::size_t p = 0; p < thin.size(); ++p) if(!thin[p]) rest_area += pb.area[p];
    const std::vector<char> on_thin = any_thin ? APRi::curves_of_thin_patches(F, pb, thin)
                                               : std::vector<char>(F.curves.size(), 0);
    if(any_thin)
    {
      // without other patches, the rows take all but one particle (one at least is a
      // surface particle) and those that the staggered rows add, one per pair of rows
      std::size_t reserve = 0;
      for(int round = 0; round < 4; ++round)   // the densities depend on h, h on them
      {
        if(round < 3) APRi::set_thin_densities(F, pb, thin, h);
        h = APRi::thin_patch_spacing(*m_surface, F, pb, thin, rest_area > 0.0 ? n : n - 1 - reserve, h, chord_tolerance);
        std::size_t rows = 0;
        for(std::size_t c = 0; c < F.curves.size(); ++c)
          if(on_thin[c] && APRi::curve_particle_count(F.curves[c], h) > 0) ++rows;
        reserve = std::min((rows + 1) / 2, n / 4);
      }
    }
    // curves longer than the vertex count can sample at the spacing of the surface (a
    // strongly stretched metric across a border) take at most 90 % of the vertices: they
    // are sampled more coarsely than the surface next to them
    for(int round = 0; round < 20; ++round)
    {
      std::size_t total = F.number_of_anchors();
      for(const APRi::Feature_curve& fc : F.curves) total += APRi::curve_particle_count(fc, h);
      if(total + 1 <= n || F.number_of_anchors() + 1 > n) break;
      h *= 1.05 * double(total) / (0.9 * double(n));
      APRi::adapt_curves(*m_surface, F, h, chord_tolerance);
    }
    std::vector<Location> locs;
    APRi::Feature_sites& fs = m_feature_sites;
    m_feature_bent.assign(F.anchors.size(), 0);
    for(std::size_t a = 0; a < F.anchors.size(); ++a)
    {
      Location loc(m_surface->face(std::size_t(F.anchor_face[a])), {{0.0, 0.0, 0.0}});
      loc.second[F.anchor_corner[a]] = 1.0;
      locs.push_back(loc);
      fs.curve.push_back(-1); fs.anchor.push_back(int(a)); fs.s.push_back(0.0);
    }
    // the rows of thin patches: one of two rows facing each other gets half intervals at its
    // ends when that takes it further from the rows placed before it (in the metric), within
    // the particles left for the surface
    std::vector<std::vector<std::size_t> > thin_of_curve(F.curves.size());
    for(std::size_t p = 0; p < thin.size(); ++p)
      if(thin[p])
        for(const auto& cl : pb.sides[p]) thin_of_curve[std::size_t(cl.first)].push_back(p);
    std::vector<std::vector<Row_sample> > placed(thin.size());   // per thin patch
    auto sample = [&](const Location& loc) {
      const Point_3 pt = m_surface->point(loc);
      Row_sample r;
      r.x = Surface_traits::to_eigen(pt);
      r.M = m_working(loc, pt);
      if constexpr(with_embedding) r.phi = m_metric->embedding(loc, pt);
      return r; };
    auto distance = [&](const Row_sample& a, const Row_sample& b) {
      if constexpr(with_embedding) return (a.phi - b.phi).norm();
      else return std::sqrt(std::max(0.0, (b.x - a.x).dot(a.M * (b.x - a.x)))); };
    auto location_at = [&](const APRi::Feature_curve& fc, double s) {
      const auto pt = APRi::curve_point(fc, s);
      Location loc(m_surface->face(std::size_t(fc.segment_face[pt.first])), {{0.0, 0.0, 0.0}});
      loc.second[fc.segment_corners[pt.first][0]] = 1.0 - pt.second;
      loc.second[fc.segment_corners[pt.first][1]] = pt.second;
      return loc; };
    std::size_t extra = 0;   // particles the staggered rows may add
    if(any_thin)
    {
      std::size_t total = F.number_of_anchors();
      for(const APRi::Feature_curve& fc : F.curves) total += APRi::curve_particle_count(fc, h);
      extra = total + 1 < n ? n - 1 - total : 0;
      if(rest_area > 0.0) extra = std::min(extra, std::size_t(1) + (n - 1 - total) / 4);
      for(std::size_t c = 0; c < F.curves.size(); ++c)
        for(std::size_t p : thin_of_curve[c])
          for(int a : {F.curves[c].first_anchor, F.curves[c].last_anchor}) placed[p].push_back(sample(locs[std::size_t(a)]));
    }
    for(std::size_t c = 0; c < F.curves.size(); ++c)
    {
      const APRi::Feature_curve& fc = F.curves[c];
      const std::size_t k = APRi::curve_particle_count(fc, h);
      std::vector<double> s = APRi::curve_sample_arc_lengths(fc, k, false, h);
      if(on_thin[c] && k > 0)
      {
        std::vector<Row_sample> before, in_line, staggered;
        for(std::size_t p : thin_of_curve[c]) before.insert(before.end(), placed[p].begin(), placed[p].end());
        const std::vector<double> s_half = APRi::curve_sample_arc_lengths(fc, k, true);
        for(double x : s) in_line.push_back(sample(location_at(fc, x)));
        for(double x : s_half) staggered.push_back(sample(location_at(fc, x)));
        if(extra > 0 && APRi::stagger_score(staggered, before, distance) > 1.01 * APRi::stagger_score(in_line, before, distance))
        {
          s = s_half;
          in_line.swap(staggered);
          --extra;
        }
        for(std::size_t p : thin_of_curve[c]) placed[p].insert(placed[p].end(), in_line.begin(), in_line.end());
      }
      for(double x : s)
      {
        // the rows of thin patches do not slide (Thin_patches.h), nor those placed by the
        // chord-error bound or on a turn of the polyline
        const bool on_turn = std::any_of(fc.turns.begin(), fc.turns.end(), [&](std::size_t v) { return fc.u[v] == x; });
        m_feature_bent.push_back(char(on_thin[c] || on_turn || fc.bent[APRi::curve_point(fc, x).first]));
        locs.push_back(location_at(fc, x));
        fs.curve.push_back(int(c)); fs.anchor.push_back(-1); fs.s.push_back(x);
      }
    }
    // no surface particle in a thin patch, unless all patches are thin
    if(m_working.graded()) m_sampling_weights = m_graded_weights;
    if(any_thin && rest_area > 0.0)
    {
      m_sampling_weights = weights;
      for(std::size_t f = 0; f < m_sampling_weights.size(); ++f)
        if(thin[std::size_t(F.patch_of_face(f))]) m_sampling_weights[f] = 0.0;
    }
    // the feature particles next to each one along its curves
    m_feature_neighbors.assign(locs.size(), {});
    {
      std::vector<std::size_t> prev(F.curves.size(), std::size_t(-1));
      for(std::size_t c = 0; c < F.curves.size(); ++c) prev[c] = std::size_t(F.curves[c].first_anchor);
      for(std::size_t i = F.anchors.size(); i < locs.size(); ++i)
      {
        const std::size_t c = std::size_t(fs.curve[i]);
        m_feature_neighbors[i].push_back(prev[c]);
        m_feature_neighbors[prev[c]].push_back(i);
        prev[c] = i;
      }
      for(std::size_t c = 0; c < F.curves.size(); ++c)
      {
        const std::size_t last = std::size_t(F.curves[c].last_anchor);
        if(prev[c] == last) continue;   // a loop of one particle: never (three at least)
        m_feature_neighbors[prev[c]].push_back(last);
        m_feature_neighbors[last].push_back(prev[c]);
      }
    }
    if(locs.size() + 1 > n)
      throw APR::Bad_input_error(std::to_string(n) + " vertices are too few for the features of the input: its "
                                 + std::to_string(F.number_of_curves()) + " feature curves and "
                                 + std::to_string(F.number_of_anchors()) + " corners take "
                                 + std::to_string(locs.size()) + " (ask for more, or detect fewer sharp edges)");
    CGAL_USE(h);
    st.with_features = true;
    st.resize(locs.size());
    for(std::size_t i = 0; i < locs.size(); ++i)
    {
      st.location[i] = locs[i];
      st.x[i] = Surface_traits::to_eigen(m_surface->point(locs[i]));
    }
    mark_feature_particles(st);
    return locs.size();
  }

  // the size gradation next to the curves that the chord-error bound makes denser than the
  // surface (Feature_grading.h): sets the scale of m_working, m_graded_weights and
  // m_graded_area, and returns the spacing h of the graded metric.  The scale depends on h
  // and h on the graded area: three rounds.
  double grade_next_to_bent_curves(Anisotropic_particle_remeshing::internal::Surface_features& F, std::size_t n,
                                   double h, double chord_tolerance)
  {
    namespace APRi = Anisotropic_particle_remeshing::internal;
    auto length = [&](int f, int ka, int kb) {
      return APRi::segment_metric_length<Surface_traits, MetricField, false>(*m_surface, *m_metric, f, ka, kb); };
    for(int round = 0; round < 4; ++round)
    {
      auto scale = std::make_shared<const APRi::Density_scale>(APRi::graded_density_scale(*m_surface, F, h, length));
      if(scale->empty()) { m_working.set_scale(nullptr); return h; }
      m_working.set_scale(scale);
      m_graded_weights = APRi::embedded_face_areas<ConcurrencyTag>(*m_surface, m_working);
      m_graded_area = 0.0;
      for(double w : m_graded_weights) m_graded_area += w;
      if(round == 3) break;
      h = APRi::feature_spacing(F, m_graded_area, n);
      APRi::adapt_curves(*m_surface, F, h, chord_tolerance);
    }
    return h;
  }

  // whether the curve particles slide along their curves in optimize() (else they stay).
  // Those next to a corner stay: the Gaussian force between two particles vanishes at
  // zero distance, so a push along the curve by a particle of another curve leaving the
  // same corner at an acute angle (fandisk) slides them onto the corner; those placed by
  // the chord-error bound stay (the metric would spread them).
  void set_sliding(bool on)
  {
    for(std::size_t i = 0; i < m_feature_sites.size(); ++i)
    {
      if(m_feature_sites.anchor[i] >= 0) continue;
      const bool next_to_corner = m_feature_sites.anchor[m_feature_neighbors[i][0]] >= 0
                                  || m_feature_sites.anchor[m_feature_neighbors[i][1]] >= 0;
      m_state.fixed[i] = on && !m_feature_bent[i] && !next_to_corner ? 2 : 1;
    }
  }

  // the feature particles (the first ones of `st`): corners fixed, curve particles sliding
  // between their neighbours on their curve
  void mark_feature_particles(State& st) const
  {
    st.with_features = true;
    st.resize(st.size());
    for(std::size_t i = 0; i < m_feature_sites.size(); ++i)
    {
      const bool corner = m_feature_sites.anchor[i] >= 0;
      st.fixed[i] = corner ? 1 : 2;
      st.curve[i] = m_feature_sites.curve[i];
      st.curve_s[i] = m_feature_sites.s[i];
      if(!corner)
      {
        st.curve_prev[i] = int(m_feature_neighbors[i][0]);
        st.curve_next[i] = int(m_feature_neighbors[i][1]);
      }
    }
  }

  // appends the free particles of `free_st` (positions and locations) to `st`
  static void append_free(State& st, const State& free_st)
  {
    const std::size_t n0 = st.size();
    st.resize(n0 + free_st.size());
    for(std::size_t i = 0; i < free_st.size(); ++i)
    {
      st.x[n0 + i] = free_st.x[i];
      st.location[n0 + i] = free_st.location[i];
    }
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
    std::vector<std::size_t> extras = APRi::coincident_extras(m_state.x, window, close);
    extras.erase(std::remove_if(extras.begin(), extras.end(), [&](std::size_t i) { return m_state.is_fixed(i); }),
                 extras.end());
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

  // moves every surface particle closer to a feature segment (two consecutive feature
  // particles A, B) than 30 % of the segment's length, in its own metric, to the point at
  // sqrt(3) / 2 of that length from the segment, across it into its patch (the height of
  // an equilateral triangle on AB); returns how many moved
  template <typename System>
  std::size_t release_particles_on_features(System& sys)
  {
    namespace APRi = Anisotropic_particle_remeshing::internal;
    sys.ensure_neighbors(m_state);
    const auto& lists = sys.neighbors();
    const std::size_t n = m_state.size();
    std::vector<char> moved(n, 0);
    std::vector<APRi::Vector3> target(n);
    APRi::parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      if(m_state.is_fixed(i)) return;
      const APRi::Matrix3& M = m_state.metric[i];
      const APRi::Vector3& x = m_state.x[i];
      double best = 0.3;   // in units of the segment's length
      for(std::size_t k = lists.offset(i); k < lists.offset(i + 1); ++k)
      {
        const auto& ij = lists.pair(lists.entry_pair(k));
        const std::size_t j = ij.first == i ? ij.second : ij.first;
        if(!m_state.is_fixed(j)) continue;
        for(std::size_t o : m_feature_neighbors[j])
        {
          const APRi::Vector3 a = m_state.x[j], e = m_state.x[o] - a;
          const double L2 = e.dot(M * e);
          if(!(L2 > 0.0)) continue;
          const double t = std::clamp((x - a).dot(M * e) / L2, 0.0, 1.0);
          const APRi::Vector3 p = a + t * e, d = x - p;
          const double r = std::sqrt(std::max(0.0, d.dot(M * d) / L2));
          if(!(r < best)) continue;
          // across the segment, in the tangent plane, toward the patch (the face's centroid)
          const auto c = m_surface->face_points(m_surface->face_index(m_state.location[i].first));
          const APRi::Vector3 g = (Surface_traits::to_eigen(c[0]) + Surface_traits::to_eigen(c[1])
                                   + Surface_traits::to_eigen(c[2])) / 3.0;
          APRi::Vector3 w = m_state.normal[i].cross(e);
          if(w.dot(g - p) < 0.0) w = -w;
          const double wl = std::sqrt(std::max(0.0, w.dot(M * w)));
          if(!(wl > 0.0)) continue;
          best = r;
          target[i] = p + (0.5 * std::sqrt(3.0) * std::sqrt(L2) / wl) * w;
          moved[i] = 1;
        }
      }
    });
    std::size_t count = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      if(!moved[i]) continue;
      m_state.location[i] = APRi::project_in_patch(*m_surface, *m_features, target[i], m_state.location[i]);
      m_state.x[i] = Surface_traits::to_eigen(m_surface->point(m_state.location[i]));
      sys.update_metric(m_state, i);
      ++count;
    }
    return count;
  }

  void place_particles(State& st, std::size_t n, unsigned int seed, CGAL::internal_np::Param_not_found)
  {
    const std::vector<Location> locs =
      Anisotropic_particle_remeshing::internal::sample_locations(
        *m_surface, m_sampling_weights.empty() ? m_face_weights : m_sampling_weights, n, seed);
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
  Working_metric m_working;
  std::vector<double> m_face_weights;
  std::vector<double> m_sampling_weights;   // of the surface particles: without thin patches (empty: m_face_weights)
  std::vector<double> m_graded_weights;     // m_face_weights in the graded metric (Feature_grading.h)
  double m_graded_area = 0.0;
  // a point of a row of curve particles with its metric (Thin_patches.h)
  struct Row_sample
  {
    Eigen::Vector3d x;
    Anisotropic_particle_remeshing::internal::Matrix3 M;
    Anisotropic_particle_remeshing::internal::Vector6 phi = Anisotropic_particle_remeshing::internal::Vector6::Zero();
  };
  double m_embedded_area = 0.0;
  double m_kernel_width = 0.0;
  double m_kernel_width_factor = 0.3;
  bool m_initialized = false;
  State m_state;
  Optimization_result m_last_result;
  // features: the curves and patches of the input, and the feature particles, which are
  // the first particles of m_state
  std::shared_ptr<Anisotropic_particle_remeshing::internal::Surface_features> m_features;
  Anisotropic_particle_remeshing::internal::Feature_sites m_feature_sites;
  std::vector<std::vector<std::size_t> > m_feature_neighbors;   // consecutive feature particles
  std::vector<char> m_feature_bent;   // curve particles placed by the chord-error bound: they do not slide
};

} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHER_H
