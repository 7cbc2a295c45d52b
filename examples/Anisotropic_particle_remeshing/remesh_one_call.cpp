// The package in one call: CGAL::anisotropic_particle_remeshing(), the way
// CGAL::Polygon_mesh_processing::isotropic_remeshing() is called.
//
//   remesh_one_call [OUTPUT.off]
//
// Remeshes the ellipsoid x^2/36 + y^2/4 + z^2 = 1 (a subdivided icosahedron, 10,242
// vertices) under its exact curvature metric (Eq. 30, stretch up to 6) to 1,500
// vertices, writes the result (default: remeshed_one_call.off) and checks it against
// the quality the method reaches on it.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/anisotropic_particle_remeshing.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

int main(int argc, char* argv[])
{
  const std::string output_file = argc > 1 ? argv[1] : "remeshed_one_call.off";

  Mesh input;
  const auto curvatures = APR::make_ellipsoid(input, 6.0, 2.0, 1.0, 5);
  APR::Curvature_metric_options options;
  options.smoothing_iterations = 0; // exact curvatures: nothing to smooth
  options.floor_fraction = 0.0;
  const auto metric = APR::make_curvature_metric_field(input, curvatures, options);

  // the call: 1,500 vertices, 50 iterations; the statistics of the extraction come back
  // through a named parameter
  Mesh output;
  APR::Extraction_statistics stats;
  const bool valid = CGAL::anisotropic_particle_remeshing(input, metric, output,
                       APR::parameters::number_of_vertices(1500,
                         APR::parameters::extraction_statistics(stats,
                           CGAL::parameters::number_of_iterations(50).random_seed(1))));
  if(!valid)
  {
    std::cerr << "Error: no valid mesh: " << stats.failure << std::endl;
    return EXIT_FAILURE;
  }
  // quality in the metric (Sec. 4.5), the metric taken at the closest point of the input
  const APR::Triangle_mesh_surface_traits<Mesh> surface(input);
  const APR::Mesh_quality q = APR::compute_mesh_quality(output, [&](Mesh::Vertex_index v) {
    const auto projected = surface.project(output.point(v));
    return metric(projected.second, projected.first); });
  std::cout << "output: " << num_vertices(output) << " vertices (" << stats.inserted_particles
            << " inserted), " << num_faces(output) << " faces, " << stats.flips << " flips\n"
            << "quality: G_avg " << q.G_avg << ", theta_min " << q.theta_min_deg << " degrees\n";
  if(!CGAL::IO::write_polygon_mesh(output_file, output, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write " << output_file << std::endl;
    return EXIT_FAILURE;
  }
  // what the method reaches here: exactly 1,500 vertices, G_avg 0.932 and theta_min 36.7
  // degrees with this version (Release, GCC 12, CGAL 5.5.1; the same with any thread count)
  if(num_vertices(output) != 1500 || stats.inserted_particles != 0 || q.G_avg < 0.925 || q.theta_min_deg < 35.0)
  {
    std::cerr << "Error: below the expected quality" << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
