// Remeshes a surface with the curvature metric of the paper's Eq. 30, estimated by
// jet fitting (make_curvature_metric_field()).
//
//   remesh_curvature_metric [INPUT [OUTPUT.off [VERTICES]]]
//
// Without INPUT, the built-in surface is the ellipsoid x^2/36 + y^2/4 + z^2 = 1 (a
// subdivided icosahedron, 10,242 vertices; curvature stretch sqrt(k_max/k_min) from 1 to
// 6), remeshed to 1,500 vertices; the program then checks the result against the quality
// the method reaches on it.  The remeshed surface is written to OUTPUT.off (default:
// remeshed_curvature.off).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

int main(int argc, char* argv[])
{
  const bool builtin = (argc < 2);
  const std::string output_file = (argc > 2) ? argv[2] : "remeshed_curvature.off";
  const std::size_t n = (argc > 3) ? std::strtoul(argv[3], nullptr, 10) : 1500;
  if(n < 3)
  {
    std::cerr << "Usage: " << argv[0] << " [INPUT [OUTPUT.off [VERTICES >= 3]]]" << std::endl;
    return EXIT_FAILURE;
  }

  // the input: a mesh file (checked and repaired), or the built-in ellipsoid
  Mesh input;
  try
  {
    if(builtin)
      APR::make_ellipsoid(input, 6.0, 2.0, 1.0, 5);
    else
    {
      std::vector<std::string> warnings;
      APR::read_input_mesh(argv[1], input, warnings);
      for(const std::string& w : warnings)
        std::cerr << "warning: " << w << std::endl;
    }
  }
  catch(const APR::Bad_input_error& e)
  {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "input: " << num_vertices(input) << " vertices, " << num_faces(input) << " faces\n";

  // Eq. 30: M = [d_min d_max n] diag(|k_min|, |k_max|, 0) [d_min d_max n]^T, the
  // principal curvatures estimated by CGAL's Monge jet fitting, the stretch
  // sqrt(|k_max| / |k_min|) clamped to 10 and the field smoothed twice (the defaults)
  APR::Curvature_estimation_statistics curvature_stats;
  APR::Curvature_metric_options options;
  options.statistics = &curvature_stats;
  const auto metric = APR::make_curvature_metric_field(input, options);
  std::cout << "curvature metric: " << curvature_stats.number_of_failed_fits << " failed jet fits\n";

  // the three stages: sampling, particle optimization, mesh extraction
  typedef CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> Remesher;
  Remesher remesher(input, metric);
  remesher.initialize_particles(n, CGAL::parameters::random_seed(1));
  const Remesher::Optimization_result res = remesher.optimize(CGAL::parameters::number_of_iterations(60));
  std::cout << "optimization: " << res.iterations << " iterations, energy " << res.energy_initial
            << " -> " << res.energy_final << " (" << res.stop_reason << ")\n";

  Mesh output;
  const APR::Extraction_statistics extraction = remesher.extract_mesh(output);
  if(!extraction.valid)
  {
    std::cerr << "Error: no valid mesh extracted: " << extraction.failure << std::endl;
    return EXIT_FAILURE;
  }

  // quality in the metric (Sec. 4.5): output vertex i is particle i
  const APR::Mesh_quality q = APR::compute_output_quality(output, remesher);
  const APR::Topology_summary t_in = APR::topology_summary(input);
  const APR::Topology_summary t_out = APR::topology_summary(output);
  const double hausdorff = APR::hausdorff_percent_bbox_diagonal(output, input);

  std::cout << "output: " << num_vertices(output) << " vertices (" << extraction.inserted_particles
            << " inserted by topology control), " << num_faces(output) << " faces, genus " << t_out.genus << "\n"
            << "quality: G_min " << q.G_min << ", G_avg " << q.G_avg << ", theta_min " << q.theta_min_deg
            << ", theta_avg " << q.theta_avg_deg << ", " << q.percent_min_angle_below_30
            << "% below 30 degrees, G_area std " << q.G_area_std << "\n"
            << "Hausdorff distance: " << hausdorff << "% of the bounding-box diagonal\n";

  if(!CGAL::IO::write_polygon_mesh(output_file, output, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write " << output_file << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output_file << std::endl;

  // what the run must have produced: one vertex per particle, the input's topology
  bool ok = true;
  auto check = [&ok](bool condition, const std::string& what)
  {
    if(!condition) { std::cerr << "Check failed: " << what << std::endl; ok = false; }
  };
  check(num_vertices(output) == remesher.number_of_particles()
          && num_vertices(output) == n + extraction.inserted_particles,
        "one output vertex per particle");
  check(t_out.manifold && APR::same_topology(t_in, t_out), "the output has the topology of the input");
  if(builtin)
  {
    // the built-in case, measured: G_min 0.67, G_avg 0.94, theta_min 39.0, theta_avg 55.1,
    // no triangle below 30 degrees, G_area std 0.053, Hausdorff distance 0.04 %
    check(num_vertices(output) == n, "exactly 1,500 vertices (no insertion needed)");
    check(t_out.boundary_loops == 0 && t_out.genus == 0 && t_out.components == 1,
          "a closed surface of genus 0");
    check(q.G_min > 0.5, "G_min > 0.5");
    check(q.G_avg > 0.9, "G_avg > 0.9");
    check(q.theta_min_deg > 30.0, "theta_min > 30 degrees");
    check(q.theta_avg_deg > 50.0, "theta_avg > 50 degrees");
    check(q.G_area_std < 0.1, "G_area std < 0.1 (even metric areas)");
    check(hausdorff < 0.2, "Hausdorff distance below 0.2 % of the diagonal");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
