// Remeshes planar domains (Planar_domain_traits) under anisotropic 2x2 metrics:
//  - a unit square rotated by 30 degrees under the constant metric of stretch 4 along
//    its sides' direction u at 30 degrees, M = R(30) diag(16, 1) R(30)^T;
//  - a non-convex domain with a hole (an L-shaped region with a square hole) under a
//    varying metric diag(S(y)^2, 1), S growing from 1 at the bottom to 3 at the top.
// Particles leaving a domain are projected back onto its boundary, so the output has
// the boundary loops of the input.  The program checks them, the vertex count, the
// area and the quality in the metric, and writes square_remeshed.off and
// domain_with_hole_remeshed.off.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Planar_domain_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
typedef CGAL::Anisotropic_particle_remeshing::Planar_domain_traits<Mesh> Domain;
namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace PMP = CGAL::Polygon_mesh_processing;

// Remeshes `input` with `n` vertices under `metric`, writes the result to `file` and
// checks it; returns false (with messages) if a check fails.
template <typename Metric>
bool remesh_domain(const std::string& name, const Mesh& input, const Metric& metric, std::size_t n,
                   const std::string& file)
{
  const Domain domain(input);   // throws Bad_input_error if a vertex has z != 0
  CGAL::Anisotropic_particle_remesher<Mesh, Metric, Domain> remesher(domain, metric);
  remesher.initialize_particles(n, CGAL::parameters::random_seed(5));
  remesher.optimize(CGAL::parameters::number_of_iterations(80));
  Mesh output;
  const APR::Extraction_statistics extraction = remesher.extract_mesh(output);
  if(!extraction.valid)
  {
    std::cerr << name << ": no valid mesh extracted: " << extraction.failure << std::endl;
    return false;
  }
  CGAL::IO::write_polygon_mesh(file, output, CGAL::parameters::stream_precision(17));

  const APR::Mesh_quality q = APR::compute_output_quality(output, remesher);
  const APR::Topology_summary t_in = APR::topology_summary(input), t_out = APR::topology_summary(output);
  const double area_in = PMP::area(input), area_out = PMP::area(output);
  bool planar = true;
  for(Mesh::Vertex_index v : vertices(output))
    planar = planar && output.point(v).z() == 0.0;
  std::cout << name << ": " << num_vertices(output) << " vertices, " << num_faces(output) << " faces, "
            << t_out.boundary_loops << " boundary loop(s), area " << area_out << " (input " << area_in
            << ")\n  quality in the metric: G_min " << q.G_min << ", G_avg " << q.G_avg << ", theta_min "
            << q.theta_min_deg << ", theta_avg " << q.theta_avg_deg << ", "
            << q.percent_min_angle_below_30 << " % below 30 degrees" << std::endl;

  bool ok = true;
  auto check = [&](bool condition, const std::string& what)
  {
    if(!condition) { std::cerr << name << ": check failed: " << what << std::endl; ok = false; }
  };
  check(num_vertices(output) == n, "exactly " + std::to_string(n) + " vertices");
  check(t_out.boundary_loops == t_in.boundary_loops && APR::same_topology(t_in, t_out),
        "the boundary loops and topology of the input");
  check(planar, "all vertices in the plane z = 0");
  check(std::abs(area_out - area_in) < 0.005 * area_in, "the area of the input within 0.5 %");
  check(q.G_min > 0.5, "G_min > 0.5");
  check(q.G_avg > 0.9, "G_avg > 0.9");
  check(q.theta_min_deg > 30.0, "theta_min > 30 degrees");
  check(q.theta_avg_deg > 50.0, "theta_avg > 50 degrees");
  return ok;
}

int main()
{
  bool ok = true;

  // 1. the unit square, as a 20 x 20 grid rotated by 30 degrees, under the constant
  // metric of eigenvalues 16 along the direction u = (cos 30, sin 30) of its first side
  // and 1 across it: in the metric the square is a 4 x 1 rectangle, where the particles
  // form a regular hexagonal pattern (the paper's Fig. 5), i.e. the triangles are 4
  // times shorter along u than across it.  A full 2x2 tensor [m00 m01; m01 m11].
  Mesh square;
  APR::make_planar_rectangle(square, 1.0, 1.0, 20, 20);
  const double c = std::cos(CGAL_PI / 6), s = std::sin(CGAL_PI / 6);
  for(Mesh::Vertex_index v : vertices(square))
  {
    const K::Point_3 p = square.point(v);
    square.point(v) = K::Point_3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), 0.0);
  }
  const double l_u = 16.0, l_v = 1.0;   // the eigenvalues of M along u and across it
  const APR::Uniform_metric_field constant_metric(
    Domain::tensor(l_u * c * c + l_v * s * s, (l_u - l_v) * c * s, l_u * s * s + l_v * c * c));
  // measured: G_min 0.67, G_avg 0.95, theta_min 39.8, theta_avg 56.1, area 0.9991
  ok = remesh_domain("square", square, constant_metric, 1000, "square_remeshed.off") && ok;

  // 2. the L-shaped domain [0,2]^2 minus [1,2]^2, with the hole (1/4, 3/4)^2, under
  // M(x) = diag(S(y)^2, 1), S(y) = 1 + y: a metric given as a lambda (2x2 tensors
  // lifted to 3x3 ones null along z by Domain::tensor())
  Mesh domain_with_hole;
  APR::make_planar_domain_with_hole(domain_with_hole, 1.0, 4);
  auto graded_metric = APR::make_function_metric_field([](const K::Point_3& p)
  {
    const double S = 1.0 + p.y();
    return Domain::tensor(S * S, 0.0, 1.0);
  });
  // measured: G_min 0.66, G_avg 0.93, theta_min 38.2, theta_avg 54.8, area 2.7497 (2.75)
  ok = remesh_domain("domain with a hole", domain_with_hole, graded_metric, 1500,
                     "domain_with_hole_remeshed.off") && ok;

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
