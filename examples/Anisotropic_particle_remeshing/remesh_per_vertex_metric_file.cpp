// Remeshes a surface with a metric given by one tensor per input vertex, read from a
// metric file (FORMATS.md, section 1: one line `m00 m01 m02 m11 m12 m22` per vertex, in
// the vertex order of the mesh file; `#` starts a comment).
//
//   remesh_per_vertex_metric_file [MESH METRIC [OUTPUT.off]]
//
// Without arguments, the program first writes such a pair of files itself: an open
// cylinder (cylinder.off) and a metric (cylinder_metric.txt) that asks for edges rho(z)
// times longer along the axis than around it, rho growing from 1 at the bottom to 3 at the
// top.  It then reads them back as any user file, remeshes, and checks that the
// vertices are distributed as the metric says.  The result goes to OUTPUT.off (default:
// remeshed_per_vertex.off).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

// the height of the cylinder and the stretch of the built-in metric at height z
const double height = 4.0;
double rho(double z) { return 2.0 + z / 2.0; }   // 1 at z = -2, 3 at z = 2

// writes the built-in example: the cylinder of radius 1, z in [-2, 2], 64 x 40 cells,
// and at each vertex M = t t^T + a a^T / rho(z)^2 (t around the axis, a = e_z along it;
// rank 2, null along the normal as Eq. 30 is: only the tangent part matters)
bool write_builtin_files(const std::string& mesh_file, const std::string& metric_file)
{
  Mesh cylinder;
  APR::make_open_cylinder(cylinder, 1.0, height, 64, 40);
  if(!CGAL::IO::write_polygon_mesh(mesh_file, cylinder, CGAL::parameters::stream_precision(17)))
    return false;
  std::ofstream out(metric_file);
  out.precision(17);
  out << "# metric of " << mesh_file << ": m00 m01 m02 m11 m12 m22, one line per vertex\n";
  for(Mesh::Vertex_index v : vertices(cylinder))
  {
    const K::Point_3& p = cylinder.point(v);
    const Eigen::Vector3d t = Eigen::Vector3d(-p.y(), p.x(), 0.0).normalized(), a = Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d M = t * t.transpose() + a * a.transpose() / (rho(p.z()) * rho(p.z()));
    out << M(0, 0) << ' ' << M(0, 1) << ' ' << M(0, 2) << ' ' << M(1, 1) << ' ' << M(1, 2) << ' ' << M(2, 2) << '\n';
  }
  return bool(out);
}

int main(int argc, char* argv[])
{
  const bool builtin = (argc < 3);
  const std::string mesh_file = builtin ? "cylinder.off" : argv[1];
  const std::string metric_file = builtin ? "cylinder_metric.txt" : argv[2];
  const std::string output_file = (argc > 3) ? argv[3] : "remeshed_per_vertex.off";
  if(builtin && !write_builtin_files(mesh_file, metric_file))
  {
    std::cerr << "Error: cannot write " << mesh_file << " and " << metric_file << std::endl;
    return EXIT_FAILURE;
  }

  // read the mesh (checked, repaired if needed) and its metric file: `origin` tells
  // which line of the metric file belongs to which vertex if the reader merged or
  // split vertices; the tensors are checked to be positive definite in the tangent
  // planes, and errors name the file and the line
  Mesh input;
  APR::Metric_tensor_vector tensors;
  try
  {
    std::vector<std::string> warnings;
    APR::Input_vertex_origin origin;
    APR::read_input_mesh(mesh_file, input, warnings, &origin);
    for(const std::string& w : warnings)
      std::cerr << "warning: " << w << std::endl;
    tensors = APR::read_metric_file_for_mesh(metric_file, input, &origin, /*planar*/ false);
  }
  catch(const APR::Bad_input_error& e)
  {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "read " << mesh_file << " (" << num_vertices(input) << " vertices) and "
            << tensors.size() << " tensors from " << metric_file << std::endl;

  // the metric: the vertex tensors, interpolated barycentrically inside the faces
  typedef APR::Per_vertex_metric_field<Mesh> Metric;
  const Metric metric(input, tensors);

  const std::size_t n = 1500;
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> remesher(input, metric);
  remesher.initialize_particles(n, CGAL::parameters::random_seed(2));
  const auto res = remesher.optimize(CGAL::parameters::number_of_iterations(60));
  std::cout << "optimization: " << res.iterations << " iterations, energy " << res.energy_initial
            << " -> " << res.energy_final << std::endl;
  Mesh output;
  const APR::Extraction_statistics extraction = remesher.extract_mesh(output);
  if(!extraction.valid)
  {
    std::cerr << "Error: no valid mesh extracted: " << extraction.failure << std::endl;
    return EXIT_FAILURE;
  }
  if(!CGAL::IO::write_polygon_mesh(output_file, output, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write " << output_file << std::endl;
    return EXIT_FAILURE;
  }

  const APR::Mesh_quality q = APR::compute_output_quality(output, remesher);
  const APR::Topology_summary t_in = APR::topology_summary(input), t_out = APR::topology_summary(output);
  std::cout << "output: " << num_vertices(output) << " vertices, " << num_faces(output) << " faces, "
            << t_out.boundary_loops << " boundary loops, written to " << output_file << "\n"
            << "quality in the metric: G_min " << q.G_min << ", G_avg " << q.G_avg << ", theta_min "
            << q.theta_min_deg << ", theta_avg " << q.theta_avg_deg << ", G_area std " << q.G_area_std
            << std::endl;

  bool ok = true;
  auto check = [&ok](bool condition, const std::string& what)
  {
    if(!condition) { std::cerr << "Check failed: " << what << std::endl; ok = false; }
  };
  check(num_vertices(output) == n + extraction.inserted_particles, "one output vertex per particle");
  check(t_out.manifold && APR::same_topology(t_in, t_out), "the output has the topology of the input");
  if(builtin)
  {
    // the vertex density is sqrt(det M) = 1 / rho(z) per unit area: the lower half
    // z < 0 should hold ln 2 / ln 3 = 63.1 % of the vertices
    std::size_t lower = 0;
    for(Mesh::Vertex_index v : vertices(output))
      if(output.point(v).z() < 0.0) ++lower;
    const double fraction = double(lower) / double(num_vertices(output));
    std::cout << "vertices in the lower half: " << 100.0 * fraction << " % (expected "
              << 100.0 * std::log(2.0) / std::log(3.0) << " %)" << std::endl;

    // measured: G_min 0.67, G_avg 0.95, theta_min 38.8, theta_avg 55.6, G_area std 0.045,
    // 62.7 % of the vertices in the lower half
    check(num_vertices(output) == n, "exactly 1,500 vertices");
    check(t_out.boundary_loops == 2 && t_out.genus == 0 && t_out.components == 1,
          "an open cylinder (genus 0, two boundary loops)");
    check(std::abs(fraction - std::log(2.0) / std::log(3.0)) < 0.02,
          "the vertex density follows the metric (63.1 +- 2 % in the lower half)");
    check(q.G_min > 0.5, "G_min > 0.5");
    check(q.G_avg > 0.9, "G_avg > 0.9");
    check(q.theta_min_deg > 30.0, "theta_min > 30 degrees");
    check(q.theta_avg_deg > 50.0, "theta_avg > 50 degrees");
    check(q.G_area_std < 0.1, "G_area std < 0.1 (even metric areas)");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
