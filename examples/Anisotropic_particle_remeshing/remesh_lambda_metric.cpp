// Remeshes a torus with a metric written by the user as a C++ lambda x -> M(x)
// (Function_metric_field).
//
// The metric asks for edges S(x) times shorter along the parallels (the circles around
// the z axis) than across them, with S growing from 1 on the side x = -(R + r) to 4 on
// the side x = R + r: triangles are isotropic on one side of the torus and stretched
// 4:1 across the parallels on the other.  The program checks the output (vertex count,
// genus, quality in the metric) and that its triangles do follow the metric.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

int main()
{
  // the torus of axis z, radii R = 2 and r = 0.7, as a 96 x 32 grid (3,072 vertices)
  const double R = 2.0, r = 0.7;
  Mesh input;
  APR::make_torus(input, R, r, 96, 32);

  // the metric: M(x) = I + (S(x)^2 - 1) t t^T, t the unit tangent of the parallel
  // through x.  Only its restriction to the tangent plane is used, so a full 3x3 tensor
  // is fine; the lambda may be called from several threads at once.
  auto stretch = [R, r](const K::Point_3& p) { return 1.0 + 1.5 * (1.0 + p.x() / (R + r)); };
  auto metric = APR::make_function_metric_field([stretch](const K::Point_3& p) -> Eigen::Matrix3d
  {
    const Eigen::Vector3d t = Eigen::Vector3d(-p.y(), p.x(), 0.0).normalized();
    const double S = stretch(p);
    return Eigen::Matrix3d::Identity() + (S * S - 1.0) * t * t.transpose();
  });

  // sampling (density sqrt(det M)), particle optimization, mesh extraction
  const std::size_t n = 2000;
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> remesher(input, metric);
  remesher.initialize_particles(n, CGAL::parameters::random_seed(3));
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

  // quality in the metric, evaluated at the output vertices: vertex i is particle i
  const auto& locations = remesher.particle_locations();
  auto metric_at_vertex = [&](Mesh::Vertex_index v)
  { return metric(locations[std::size_t(v)], output.point(v)); };
  const APR::Mesh_quality q = APR::compute_mesh_quality(output, metric_at_vertex);
  // the same triangles measured in the Euclidean metric, which they are not meant to fit
  const APR::Mesh_quality q_euclidean =
    APR::compute_mesh_quality(output, [](Mesh::Vertex_index) { return Eigen::Matrix3d::Identity(); });
  const APR::Topology_summary t_in = APR::topology_summary(input), t_out = APR::topology_summary(output);

  // do the edges follow the metric?  Over the edges d of a region, the ratio of the sums
  // of |d . t| and of |d - (d . t) t| (the parts along and across the parallels) should
  // be about 1 / S: about 0.29 where S > 3, close to 1 where S < 1.25.
  auto along_over_across = [&](double s_min, double s_max)
  {
    double along = 0.0, across = 0.0;
    for(Mesh::Edge_index e : edges(output))
    {
      const K::Point_3& a = output.point(source(halfedge(e, output), output));
      const K::Point_3& b = output.point(target(halfedge(e, output), output));
      const K::Point_3 m = CGAL::midpoint(a, b);
      if(stretch(m) < s_min || stretch(m) > s_max) continue;
      const Eigen::Vector3d d(b.x() - a.x(), b.y() - a.y(), b.z() - a.z());
      const double dt = d.dot(Eigen::Vector3d(-m.y(), m.x(), 0.0).normalized());
      along += std::abs(dt);
      across += std::sqrt(std::max(0.0, d.squaredNorm() - dt * dt));
    }
    return along / across;
  };
  const double ratio_stretched = along_over_across(3.0, 4.0);
  const double ratio_isotropic = along_over_across(1.0, 1.25);

  std::cout << "output: " << num_vertices(output) << " vertices, " << num_faces(output) << " faces, genus "
            << t_out.genus << "\n"
            << "quality in the metric: G_min " << q.G_min << ", G_avg " << q.G_avg << ", theta_min "
            << q.theta_min_deg << ", theta_avg " << q.theta_avg_deg << "\n"
            << "quality in the Euclidean metric: G_avg " << q_euclidean.G_avg << ", theta_avg "
            << q_euclidean.theta_avg_deg << "\n"
            << "edges along / across the parallels: " << ratio_stretched << " where S > 3, "
            << ratio_isotropic << " where S < 1.25" << std::endl;

  // measured: G_min 0.64, G_avg 0.93, theta_min 37.9, theta_avg 54.4; Euclidean G_avg 0.55;
  // along / across ratios 0.30 (S > 3) and 0.99 (S < 1.25)
  bool ok = true;
  auto check = [&ok](bool condition, const std::string& what)
  {
    if(!condition) { std::cerr << "Check failed: " << what << std::endl; ok = false; }
  };
  check(num_vertices(output) == n, "exactly 2,000 vertices");
  check(APR::same_topology(t_in, t_out) && t_out.genus == 1 && t_out.boundary_loops == 0,
        "a closed torus (genus 1), like the input");
  check(q.G_min > 0.5, "G_min > 0.5");
  check(q.G_avg > 0.88, "G_avg > 0.88");
  check(q.theta_min_deg > 30.0, "theta_min > 30 degrees");
  check(q.theta_avg_deg > 50.0, "theta_avg > 50 degrees");
  check(q_euclidean.G_avg < q.G_avg - 0.2, "the triangles are anisotropic in the Euclidean metric");
  check(ratio_stretched > 0.2 && ratio_stretched < 0.4,
        "edges 2.5 to 5 times shorter along the parallels where S > 3");
  check(ratio_isotropic > 0.75 && ratio_isotropic < 1.33, "nearly isotropic edges where S < 1.25");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
