// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The 6D curvature-adaptive mode (Sec. 4.4 of Zhong et al. 2013, after Levy and Bonneel
// 2012): the surface is embedded as phi(x) = [x, s n(x)] in R^6 and meshed uniformly
// there, which makes triangles small and stretched where the surface bends, without
// estimating curvatures.  The example remeshes a Dupin cyclide (or a mesh file) in 6D
// and isotropically with the same vertex count, measures the 6D quality (Sec. 4.5) and
// compares the Hausdorff distances to the input.
//
// Usage: remesh_6d_embedding [INPUT [OUTPUT.off [VERTICES [S]]]]
//   INPUT "-" is the built-in cyclide; S is a length (default: 5 % of the bounding-box
//   diagonal).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Embedding_6d_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

// remeshes `input` with `metric` into `output`; false (with a message) if no valid mesh
template <typename Metric>
bool remesh(const Mesh& input, const Metric& metric, std::size_t n, Mesh& output,
            std::vector<K::Point_3>& points, std::vector<APR::Surface_location<Mesh> >& locations)
{
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> remesher(input, metric);
  remesher.initialize_particles(n, CGAL::parameters::random_seed(1));
  remesher.optimize(CGAL::parameters::number_of_iterations(60));
  const APR::Extraction_statistics extraction = remesher.extract_mesh(output);
  if(!extraction.valid)
  {
    std::cerr << "Error: no valid mesh extracted: " << extraction.failure << std::endl;
    return false;
  }
  points = remesher.particle_points();
  locations = remesher.particle_locations();
  return true;
}

int main(int argc, char* argv[])
{
  const bool builtin = (argc < 2) || std::string(argv[1]) == "-";
  const std::string output_file = (argc > 2) ? argv[2] : "remeshed_6d.off";
  const std::size_t n = (argc > 3) ? std::strtoul(argv[3], nullptr, 10) : 2000;
  if(n < 3)
  {
    std::cerr << "Usage: " << argv[0] << " [INPUT or - [OUTPUT.off [VERTICES >= 3 [S > 0]]]]" << std::endl;
    return EXIT_FAILURE;
  }

  Mesh input;
  try
  {
    if(builtin)
      APR::make_dupin_cyclide(input, APR::dupin_cyclide_default_parameters(), 160, 160);
    else
    {
      std::vector<std::string> warnings;
      APR::read_input_mesh(argv[1], input, warnings);
      for(const std::string& w : warnings) std::cerr << "warning: " << w << std::endl;
    }
  }
  catch(const APR::Bad_input_error& e)
  {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(input);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                                    + CGAL::square(box.zmax() - box.zmin()));
  const double s = (argc > 4) ? std::strtod(argv[4], nullptr) : 0.05 * diagonal;
  std::cout << "input: " << num_vertices(input) << " vertices, " << num_faces(input) << " faces; s = " << s << "\n";

  // phi(x) = [x, s n(x)]: the vertex normals smoothed and interpolated in each face.  The
  // field provides embedding(), so the optimizer uses the exact energy of Eq. 7 in R^6.
  Mesh output, isotropic;
  std::vector<K::Point_3> points, iso_points;
  std::vector<APR::Surface_location<Mesh> > locations, iso_locations;
  try
  {
    const APR::Embedding_6d_metric_field<Mesh> phi(input, s);
    if(!remesh(input, phi, n, output, points, locations)
       || !remesh(input, APR::Uniform_metric_field(), n, isotropic, iso_points, iso_locations))
      return EXIT_FAILURE;

    // the 6D quality: each triangle measured in R^6 with the images of its vertices
    const APR::Mesh_quality q = APR::compute_mesh_quality_6d(output, [&](Mesh::Vertex_index v)
    { return phi.embedding(locations[std::size_t(v)], points[std::size_t(v)]); });
    const double h6 = APR::hausdorff_percent_bbox_diagonal(output, input);
    const double h_iso = APR::hausdorff_percent_bbox_diagonal(isotropic, input);
    std::cout << "6D mesh: " << num_vertices(output) << " vertices; quality in 6D: G_min " << q.G_min
              << ", G_avg " << q.G_avg << ", theta_min " << q.theta_min_deg << ", "
              << q.percent_min_angle_below_30 << "% below 30 degrees\n"
              << "Hausdorff distance: " << h6 << "% of the diagonal (isotropic, same count: " << h_iso << "%)\n";
    if(!CGAL::IO::write_polygon_mesh(output_file, output, CGAL::parameters::stream_precision(17)))
    {
      std::cerr << "Error: cannot write " << output_file << std::endl;
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << output_file << std::endl;

    bool ok = APR::same_topology(APR::topology_summary(input), APR::topology_summary(output));
    if(!ok) std::cerr << "Check failed: the output has the topology of the input" << std::endl;
    if(builtin)
    {
      // the built-in cyclide, measured: G_avg 0.945, theta_min 40.3 (in 6D), Hausdorff
      // distance 0.109 % of the diagonal against 0.148 % for the isotropic mesh
      auto check = [&ok](bool condition, const char* what)
      { if(!condition) { std::cerr << "Check failed: " << what << std::endl; ok = false; } };
      check(num_vertices(output) == n, "exactly the requested vertex count");
      check(q.G_avg > 0.9 && q.theta_min_deg > 30.0, "6D quality: G_avg > 0.9, theta_min > 30 degrees");
      check(h6 < 0.8 * h_iso, "the 6D mesh approximates the surface better than the isotropic one");
    }
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const APR::Bad_input_error& e)
  {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
