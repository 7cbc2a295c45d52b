// Observes and stops the particle optimization with a visitor.
//
// The visitor's on_iteration() is called after every L-BFGS iteration with the
// iteration number, the energy (Eq. 13), the norm of the force (Eq. 27) and the elapsed
// time; returning false stops the run.  This one prints a progress line and stops as
// soon as the energy decreased by less than 0.5 % over the last 5 iterations, well
// before the iteration cap.  The program checks that the run stopped exactly there and
// that the particles still give a valid mesh.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

// Any class with this member function is a visitor; deriving from
// APR::Default_visitor is optional.
struct Progress_and_stall_visitor
{
  int window = 5;                 // iterations over which the decrease is measured
  double min_decrease = 5e-3;     // relative decrease below which the run stops
  std::vector<double> energies;   // energy after each iteration
  int stopped_at = 0;             // the iteration at which we asked to stop (0: never)

  bool on_iteration(const APR::Iteration_info& info)
  {
    energies.push_back(info.energy);
    std::printf("iteration %3d  energy %10.4f  |force| %9.4f  time %6.3f s\n",
                info.iteration, info.energy, info.gradient_norm, info.elapsed);
    const std::size_t k = energies.size();
    if(k > std::size_t(window)
       && energies[k - 1 - window] - energies[k - 1] < min_decrease * energies[k - 1 - window])
    {
      stopped_at = info.iteration;
      std::printf("the energy decreased by less than %g %% in %d iterations: stop\n",
                  100 * min_decrease, window);
      return false;
    }
    return true;
  }
};

int main()
{
  // the ellipsoid (4, 2, 1) (level-4 icosphere, 2,562 vertices) with the curvature
  // metric of Eq. 30 from its exact principal curvatures
  Mesh input;
  const std::vector<APR::Principal_curvatures> curvatures = APR::make_ellipsoid(input, 4.0, 2.0, 1.0, 4);
  APR::Curvature_metric_options options;
  options.smoothing_iterations = 0;   // exact curvatures need no smoothing
  const auto metric = APR::make_curvature_metric_field(input, curvatures, options);

  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> remesher(input, metric);
  remesher.initialize_particles(1000, CGAL::parameters::random_seed(4));

  // the visitor is passed by reference (std::ref) so that we can read it afterwards
  const unsigned int max_iterations = 200;
  Progress_and_stall_visitor visitor;
  const auto res = remesher.optimize(APR::parameters::visitor(std::ref(visitor),
                                       CGAL::parameters::number_of_iterations(max_iterations)));
  std::cout << "optimize(): " << res.iterations << " iterations, stop reason '" << res.stop_reason
            << "', energy " << res.energy_initial << " -> " << res.energy_final << std::endl;

  Mesh output;
  const APR::Extraction_statistics extraction = remesher.extract_mesh(output);
  const APR::Mesh_quality q = APR::compute_output_quality(output, remesher);
  std::cout << "output: " << num_vertices(output) << " vertices, G_min " << q.G_min << ", G_avg " << q.G_avg
            << ", theta_min " << q.theta_min_deg << std::endl;

  // measured: the visitor stops at iteration 28 (of at most 200); G_min 0.69, G_avg 0.91,
  // theta_min 39.6
  bool ok = true;
  auto check = [&ok](bool condition, const std::string& what)
  {
    if(!condition) { std::cerr << "Check failed: " << what << std::endl; ok = false; }
  };
  check(visitor.stopped_at > visitor.window && visitor.stopped_at < int(max_iterations) / 2,
        "the visitor stopped the run early");
  check(res.stop_reason == "visitor" && res.iterations == visitor.stopped_at,
        "optimize() stopped at the iteration where the visitor asked");
  check(int(visitor.energies.size()) == res.iterations && res.energy_final == visitor.energies.back(),
        "one visitor call per iteration, the last energy is the final one");
  check(extraction.valid && num_vertices(output) == 1000
          && APR::same_topology(APR::topology_summary(input), APR::topology_summary(output)),
        "a valid mesh of 1,000 vertices with the topology of the input");
  check(q.G_min > 0.5, "G_min > 0.5");
  check(q.G_avg > 0.85, "G_avg > 0.85");
  check(q.theta_min_deg > 30.0, "theta_min > 30 degrees");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
