// Remeshes a surface with sharp creases and corners so that the output keeps them:
// edges sharper than 60 degrees are found by CGAL::Polygon_mesh_processing::detect_sharp_edges(),
// sampled first by 1D particle systems (their corners are fixed particles), and the mesh
// conforms to them.
//
//   remesh_with_features [INPUT [N]]
//
// Without INPUT: a unit cube whose faces are finely triangulated (12 creases, 8 corners),
// 2,000 vertices, isotropic (measured: G_avg 0.918, theta_min 30.0, no triangle below 30
// degrees; 21.8 at a crease and 0.40 % below 30 before the post-pass ran in rounds).  The program checks the conformity figures
// (compute_feature_conformity(): every corner an output vertex, the creases chains of
// output edges, exactly on the cube's straight edges) and the quality, and writes
// features_remeshed.off.  With INPUT (for example fandisk.off of CGAL's data set), it
// prints the same figures and checks that the corners are kept.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/feature_conformity.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace PMP = CGAL::Polygon_mesh_processing;

// a unit cube whose faces are triangulated with edges of about 0.05
Mesh make_cube()
{
  Mesh m;
  CGAL::make_hexahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0),
                        K::Point_3(0, 1, 1), K::Point_3(0, 0, 1), K::Point_3(1, 0, 1), K::Point_3(1, 1, 1), m);
  PMP::triangulate_faces(m);
  auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(m, 60.0, sharp);
  PMP::isotropic_remeshing(faces(m), 0.05, m, CGAL::parameters::edge_is_constrained_map(sharp));
  m.remove_property_map(sharp);
  m.collect_garbage();
  return m;
}

int main(int argc, char** argv)
{
  Mesh input;
  const bool builtin = argc < 2;
  if(builtin) input = make_cube();
  else if(!CGAL::IO::read_polygon_mesh(argv[1], input) || !CGAL::is_triangle_mesh(input))
  {
    std::cerr << "cannot read a triangle mesh from " << argv[1] << std::endl;
    return EXIT_FAILURE;
  }
  const std::size_t n = argc > 2 ? std::size_t(std::atol(argv[2])) : (builtin ? 2000 : 5000);

  // features: the borders (none here) and the edges sharper than 60 degrees
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> remesher(input, metric);
  remesher.initialize_particles(n, APR::parameters::sharp_angle(60.0, CGAL::parameters::random_seed(1)));
  std::cout << remesher.number_of_feature_curves() << " feature curves, " << remesher.number_of_corners()
            << " corners, " << remesher.number_of_feature_particles() << " particles on them\n";
  remesher.optimize(CGAL::parameters::number_of_iterations(100));
  Mesh output;
  const auto stats = remesher.extract_mesh(output);
  if(!stats.valid)
  {
    std::cerr << "no valid mesh: " << stats.failure << std::endl;
    return EXIT_FAILURE;
  }
  const APR::Feature_conformity c = APR::compute_feature_conformity(input, output, 60.0);
  const APR::Mesh_quality q = APR::compute_output_quality(output, remesher);
  std::cout << "conformity: feature edges within " << c.max_feature_distance << " % of the diagonal (mean "
            << c.mean_feature_distance << " %), " << c.corners << " corners within " << c.max_corner_distance
            << " %, area ratio " << c.area_ratio << "\n"
            << "quality: G_avg " << q.G_avg << ", theta_min " << q.theta_min_deg << " degrees, "
            << q.percent_min_angle_below_30 << " % below 30\n";
  CGAL::IO::write_polygon_mesh("features_remeshed.off", output, CGAL::parameters::stream_precision(17));

  bool ok = c.max_corner_distance < 1e-9;   // every corner is an output vertex
  if(builtin)
  {
    // the cube's edges are straight: the chains of output edges lie on them
    ok = ok && remesher.number_of_feature_curves() == 12 && remesher.number_of_corners() == 8
         && c.max_feature_distance < 1e-9 && std::abs(c.area_ratio - 1.0) < 1e-9
         && q.G_avg > 0.9 && q.theta_min_deg >= 20.0;   // measured: 0.918 and 30.0 (issue 11's floor at creases: 20)
  }
  if(!ok) std::cerr << "a check failed" << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
