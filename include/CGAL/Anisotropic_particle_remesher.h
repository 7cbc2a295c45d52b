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
struct Default_visitor
{
  /// called after each L-BFGS iteration; return `false` to stop
  bool on_iteration(const Iteration_info&) { return true; }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// Largest supported number of particles (output vertices): the neighbour lists use
/// 32-bit indices; the limit keeps far below that and within a few GB of memory.
constexpr std::size_t maximal_number_of_particles = 20000000;

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// What the mesh extraction did (see `Anisotropic_particle_remesher::extract_mesh()`).
typedef internal::Dual_statistics Extraction_statistics;

} // namespace Anisotropic_particle_remeshing

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Particle-based anisotropic surface remeshing (Zhong et al. 2013).
///
/// Particles carry pairwise Gaussian energies measured in the metric's embedding
/// space (Eq. 12) and are moved by L-BFGS along the force of Eq. 21 (projected on the
/// tangent plane, Eq. 27) while staying on the input surface.  The step-wise API:
/// `initialize_particles()`, `optimize()`, then the mesh extraction.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
/// \tparam MetricField a model of `MetricField`
/// \tparam SurfaceTraits a model of `AnisotropicRemeshingSurfaceTraits`; default
///         `Anisotropic_particle_remeshing::Triangle_mesh_surface_traits<TriangleMesh>`
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`; default
///         `CGAL::Parallel_if_available_tag` (results do not depend on the number of
///         threads: every reduction runs in a fixed order)
template <typename TriangleMesh,
          typename MetricField,
          typename SurfaceTraits = CGAL::Default,
          typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Anisotropic_particle_remesher
{
public:
  /// \name Types
  /// @{
  typedef typename CGAL::Default::Get<SurfaceTraits,
    Anisotropic_particle_remeshing::Triangle_mesh_surface_traits<TriangleMesh> >::type Surface_traits;
  typedef MetricField                                  Metric_field;
  typedef typename Surface_traits::Point_3             Point_3;
  typedef typename Surface_traits::Location            Location;
  typedef Anisotropic_particle_remeshing::Optimization_result Optimization_result;
  /// @}

private:
  typedef Anisotropic_particle_remeshing::internal::Particle_state<Surface_traits> State;

public:
  /// builds the surface structures (AABB tree) of `tm`; `tm` and `metric` must
  /// outlive the remesher.
  Anisotropic_particle_remesher(const TriangleMesh& tm, const MetricField& metric)
    : m_own_surface(std::make_shared<Surface_traits>(tm)), m_surface(m_own_surface.get()), m_metric(&metric)
  {}

  /// the same on a surface traits object built by the caller (for example a planar
  /// domain, or a surface shared by several remeshers); `surface` must outlive the remesher.
  Anisotropic_particle_remesher(const Surface_traits& surface, const MetricField& metric)
    : m_surface(&surface), m_metric(&metric)
  {}

  /// \name Stages
  /// @{

  /// places `number_of_vertices` particles with density proportional to
  /// sqrt(det M) (Sec. 4.2) and sets the kernel width sigma (Sec. 4.1).
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{random_seed}
  ///     \cgalParamType{unsigned int} \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{kernel_width_factor}
  ///     \cgalParamDescription{c_sigma in sigma = c_sigma sqrt(|embedded area| / n)}
  ///     \cgalParamType{double} \cgalParamDefault{0.3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{initial_points}
  ///     \cgalParamDescription{start from these points (projected onto the surface) instead of a random sampling}
  ///     \cgalParamType{a range of `Point_3`} \cgalParamDefault{none}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Anisotropic_particle_remeshing::Bad_input_error for an impossible count
  /// or a metric that is not positive definite somewhere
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

  /// runs the particle optimization (Algorithm 1) and returns what happened.
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{number_of_iterations}
  ///     \cgalParamType{unsigned int} \cgalParamDefault{100}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{force_policy}
  ///     \cgalParamDescription{the force of Eq. 21 (`Embedding_space_force`), Eq. 24 (`ASPH_force`) or Eq. 25 (`Unscaled_force`)}
  ///     \cgalParamDefault{`Embedding_space_force`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{visitor}
  ///     \cgalParamDescription{called after every iteration, can stop the run; passed by reference with `std::ref`}
  ///     \cgalParamDefault{`Default_visitor`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{lbfgs_history_size} \cgalParamType{int} \cgalParamDefault{7} \cgalParamNEnd
  ///   \cgalParamNBegin{gradient_tolerance} \cgalParamType{double} \cgalParamDefault{1e-7} \cgalParamNEnd
  ///   \cgalParamNBegin{displacement_tolerance} \cgalParamType{double} \cgalParamDefault{1e-5 sigma} \cgalParamNEnd
  ///   \cgalParamNBegin{neighbor_skin} \cgalParamType{double} \cgalParamDefault{0.5} \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads} \cgalParamType{int} \cgalParamDefault{all cores} \cgalParamNEnd
  /// \cgalNamedParamsEnd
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
      // the extra ones to random points of their faces (deterministic) and relax.
      for(int round = 0; round < 3 && res.stop_reason != "visitor"; ++round)
      {
        const std::size_t moved = separate_coincident_particles(sys, round);
        if(moved == 0) break;
        res.separated_particles += moved;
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

  /// computes the restricted anisotropic Voronoi diagram of the particles (Du and
  /// Wang's definition, Eq. 4) and writes its dual into `out` (Sec. 4.3), one vertex
  /// per particle in particle order, oriented as the input.  Topology control may
  /// insert particles and the post-pass may move them: the particles are updated.
  /// Returns the statistics; `valid` is false (with the reason in `failure`) if no
  /// mesh with the input's topology could be built, in which case `out` must not be used.
  /// \tparam OutputMesh a model of `MutableFaceGraph`
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{post_pass} \cgalParamType{bool} \cgalParamDefault{true} \cgalParamNEnd
  ///   \cgalParamNBegin{topology_repairs} \cgalParamType{int} \cgalParamDefault{20} \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_relaxation_steps}
  ///     \cgalParamDescription{guarded metric smoothing steps of the post-pass after the flips; they
  ///       raise the minimal angles but make the metric areas less even (ellipsoid (10,1,1), 8,000
  ///       vertices, 50 iterations: 0 steps G_min 0.637, theta_min 38.4, G_area std 0.048;
  ///       3 steps G_min 0.769, theta_min 40.9, G_area std 0.083)}
  ///     \cgalParamType{unsigned int} \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads} \cgalParamType{int} \cgalParamDefault{all cores} \cgalParamNEnd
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
      get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 0u));
    std::vector<Point_3> sites = particle_points();
    std::vector<Location> locations = m_state.location;
    APR::Extraction_statistics stats;
    run_in_arena(np, [&]
    {
      stats = APR::internal::restricted_voronoi_dual<Surface_traits, MetricField, OutputMesh, ConcurrencyTag>(
                *m_surface, *m_metric, sites, locations, out, options);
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
  std::size_t number_of_particles() const { return m_state.size(); }
  /// the particle positions
  std::vector<Point_3> particle_points() const
  {
    std::vector<Point_3> out;
    out.reserve(m_state.size());
    for(const auto& x : m_state.x) out.emplace_back(x[0], x[1], x[2]);
    return out;
  }
  /// the particle face locations
  const std::vector<Location>& particle_locations() const { return m_state.location; }
  /// the tangent metric at each particle
  const std::vector<Eigen::Matrix3d>& particle_metrics() const { return m_state.metric; }
  /// the kernel width sigma (Sec. 4.1)
  double kernel_width() const { return m_kernel_width; }
  /// the kernel width factor c_sigma
  double kernel_width_factor() const { return m_kernel_width_factor; }
  /// the area of the surface in the embedding space, Eq. 26
  double embedded_area() const { return m_embedded_area; }
  /// the surface the particles live on
  const Surface_traits& surface() const { return *m_surface; }
  /// the metric field
  const MetricField& metric() const { return *m_metric; }
  /// the energy (Eq. 13) of the current particles
  double energy() const
  {
    auto sys = make_system<Anisotropic_particle_remeshing::Embedding_space_force>();
    std::vector<Eigen::Vector3d> g;
    return sys.evaluate(m_state, g);
  }
  /// the result of the last call to `optimize()`
  const Optimization_result& last_optimization() const { return m_last_result; }
  /// @}

  /// replaces the particles (for example after a restart from saved positions); the
  /// points are projected onto the surface.
  template <typename PointRange>
  void set_particles(const PointRange& points)
  {
    CGAL_precondition(m_kernel_width > 0.0);
    State st;
    place_from_points(st, points);
    make_system<Anisotropic_particle_remeshing::Embedding_space_force>().update_all_metrics(st);
    m_state = std::move(st);
  }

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

  // moves all but one of every group of particles closer than 1e-9 of the bounding-box
  // diagonal to a random point of its face; returns how many moved
  template <typename System>
  std::size_t separate_coincident_particles(const System& sys, int round)
  {
    const std::size_t n = m_state.size();
    std::vector<std::size_t> order(n);
    for(std::size_t i = 0; i < n; ++i) order[i] = i;
    const auto& x = m_state.x;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b)
    {
      return std::lexicographical_compare(x[a].data(), x[a].data() + 3, x[b].data(), x[b].data() + 3);
    });
    const double tol2 = CGAL::square(1e-9 * m_surface->bbox_diagonal());
    std::mt19937_64 rng(0x9e3779b97f4a7c15ULL + std::uint64_t(round));
    std::size_t moved = 0;
    for(std::size_t k = 1; k < n; ++k)
    {
      const std::size_t i = order[k];
      bool coincident = false;
      for(std::size_t l = k; l-- > 0 && x[i][0] - x[order[l]][0] <= 1e-9 * m_surface->bbox_diagonal(); )
        if((x[i] - x[order[l]]).squaredNorm() <= tol2) { coincident = true; break; }
      if(!coincident) continue;
      const double r1 = std::sqrt(Anisotropic_particle_remeshing::internal::uniform01(rng));
      const double r2 = Anisotropic_particle_remeshing::internal::uniform01(rng);
      m_state.location[i].second = {{1.0 - r1, r1 * (1.0 - r2), r1 * r2}};
      m_state.x[i] = Surface_traits::to_eigen(m_surface->point(m_state.location[i]));
      sys.update_metric(m_state, i);
      ++moved;
    }
    return moved;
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
