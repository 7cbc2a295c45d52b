// benchmark_tools: the inputs and the measures of the side-by-side benchmark
// (run_peers.sh) and the input-loading benchmark.
//
//   benchmark_tools write-input ellipsoid|cyclide MESH.off TENSORS.txt [GRID]
//       the program's built-in ellipsoid (10,1,1), level 6, with the curvature metric the
//       program uses for it (exact curvatures, stretch clamped to 10), or the Dupin cyclide
//       GRID x GRID (default 360) with its exact Eq. 30 metric (no clamp, no floor, no
//       smoothing, as optimizer_benchmark); the tensors are written with 17 digits, so that
//       `anisotropic_remesh MESH.off --metric file:TENSORS.txt` sees the same metric
//   benchmark_tools write-metric MESH TENSORS.txt [STRETCH]
//       a designed metric for any mesh: stretch STRETCH (default 4) along a direction that
//       turns a full turn along the bounding box's longest axis, isotropic across it, in
//       units of the bounding-box diagonal (full rank, so valid in every tangent plane)
//   benchmark_tools measure OUTPUT INPUT TENSORS.txt
//       the paper's quality figures (Sec. 4.5) of any triangle mesh OUTPUT, measured by the
//       package's compute_mesh_quality() in the metric of INPUT + TENSORS.txt: the tensor at
//       an output vertex is the barycentric interpolation of the input's tensors at its
//       closest point on INPUT (FORMATS.md section 1).  Prints one line:
//       vertices V faces F G_min G_avg theta_min theta_avg pct_below_30 G_area_std
//   benchmark_tools time-input MESH [TENSORS.txt] [RUNS]
//       times read_input_mesh() and read_metric_file_for_mesh() (the program's load and
//       metric-file steps), RUNS times (default 5), and prints the median of each and of
//       their sum, and a checksum of what was read

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

int usage()
{
  std::cerr << "usage: benchmark_tools write-input ellipsoid|cyclide MESH.off TENSORS.txt [GRID]\n"
               "       benchmark_tools write-metric MESH TENSORS.txt [STRETCH]\n"
               "       benchmark_tools measure OUTPUT INPUT TENSORS.txt\n"
               "       benchmark_tools time-input MESH [TENSORS.txt] [RUNS]\n";
  return 2;
}

std::string shortest(double x)
{
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x); // round-trips exactly
  return std::string(buffer, r.ptr);
}

bool write_tensors(const std::string& path, const APR::Metric_tensor_vector& tensors)
{
  std::ofstream out(path);
  out << "# m00 m01 m02 m11 m12 m22, one line per vertex\n";
  for(const Eigen::Matrix3d& M : tensors)
    out << shortest(M(0, 0)) << ' ' << shortest(M(0, 1)) << ' ' << shortest(M(0, 2)) << ' '
        << shortest(M(1, 1)) << ' ' << shortest(M(1, 2)) << ' ' << shortest(M(2, 2)) << '\n';
  return bool(out);
}

bool write_mesh(const std::string& path, const Mesh& mesh)
{
  return CGAL::IO::write_polygon_mesh(path, mesh, CGAL::parameters::stream_precision(17));
}

int write_input(int argc, char** argv)
{
  if(argc < 5) return usage();
  const std::string surface = argv[2];
  Mesh mesh;
  std::vector<APR::Principal_curvatures> curvatures;
  APR::Curvature_metric_options co;
  co.smoothing_iterations = 0;
  co.floor_fraction = 0.0;
  if(surface == "ellipsoid")
    curvatures = APR::make_ellipsoid(mesh, 10.0, 1.0, 1.0, 6); // as anisotropic_remesh's default
  else if(surface == "cyclide")
  {
    const std::size_t grid = argc > 5 ? std::strtoul(argv[5], nullptr, 10) : 360;
    curvatures = APR::make_dupin_cyclide(mesh, APR::dupin_cyclide_default_parameters(), grid, grid);
    co.max_stretch = 0.0; // as optimizer_benchmark: the paper's setting
  }
  else
    return usage();
  const auto metric = APR::make_curvature_metric_field(mesh, curvatures, co);
  if(!write_mesh(argv[3], mesh) || !write_tensors(argv[4], metric.tensors()))
  {
    std::cerr << "benchmark_tools: cannot write " << argv[3] << " or " << argv[4] << std::endl;
    return 1;
  }
  std::cout << argv[3] << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";
  return 0;
}

int write_metric(int argc, char** argv)
{
  if(argc < 4) return usage();
  const double stretch = argc > 4 ? std::atof(argv[4]) : 4.0;
  Mesh mesh;
  std::vector<std::string> warnings;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(argv[2], mesh, warnings, &origin);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double ext[3] = {box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()};
  const int axis = int(std::max_element(ext, ext + 3) - ext);
  const double diagonal = std::sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]);
  // one tensor per vertex of the file, in file order (a repaired mesh has its own order)
  std::vector<Eigen::Matrix3d> per_mesh_vertex(num_vertices(mesh));
  APR::Metric_tensor_vector per_file_vertex(origin.number_of_file_vertices, Eigen::Matrix3d::Identity());
  const double base = 1.0 / (diagonal * diagonal);
  for(auto v : vertices(mesh))
  {
    const K::Point_3& p = mesh.point(v);
    const double t = (p[axis] - box.min(axis)) / (ext[axis] > 0 ? ext[axis] : 1.0);
    const double angle = 2.0 * 3.14159265358979323846 * t;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[(axis + 1) % 3] = std::cos(angle);
    d[(axis + 2) % 3] = std::sin(angle);
    const Eigen::Matrix3d M = base * (Eigen::Matrix3d::Identity() + (stretch * stretch - 1.0) * d * d.transpose());
    per_file_vertex[origin.file_vertex[std::size_t(v)]] = M;
  }
  if(!write_tensors(argv[3], per_file_vertex))
  {
    std::cerr << "benchmark_tools: cannot write " << argv[3] << std::endl;
    return 1;
  }
  return 0;
}

int measure(int argc, char** argv)
{
  if(argc < 5) return usage();
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh output, input;
  std::vector<std::string> warnings;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(argv[3], input, warnings, &origin);
  const APR::Metric_tensor_vector tensors = APR::read_metric_file_for_mesh(argv[4], input, &origin, false);
  warnings.clear();
  APR::read_input_mesh(argv[2], output, warnings); // the peers' outputs may need a repair
  for(const std::string& w : warnings)
    std::cerr << "benchmark_tools: warning: " << w << std::endl;

  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::Anisotropic_particle_remeshing::internal::AABB_traits_t<K, Primitive> > Tree;
  Tree tree;
  PMP::build_AABB_tree(input, tree);
  std::vector<Eigen::Matrix3d> metric_at(num_vertices(output));
  for(auto v : vertices(output))
  {
    const auto loc = PMP::locate_with_AABB_tree(output.point(v), tree, input);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    int k = 0;
    for(auto u : CGAL::vertices_around_face(halfedge(loc.first, input), input))
      M += loc.second[k++] * tensors[std::size_t(u)];
    metric_at[std::size_t(v)] = M;
  }
  const APR::Mesh_quality q = APR::compute_mesh_quality(output, [&](Mesh::Vertex_index v) {
    return metric_at[std::size_t(v)]; });
  std::printf("vertices %zu faces %zu G_min %.4f G_avg %.4f theta_min %.2f theta_avg %.2f "
              "pct_below_30 %.4f G_area_std %.4f\n",
              std::size_t(num_vertices(output)), std::size_t(num_faces(output)), q.G_min, q.G_avg,
              q.theta_min_deg, q.theta_avg_deg, q.percent_min_angle_below_30, q.G_area_std);
  return 0;
}

int time_input(int argc, char** argv)
{
  if(argc < 3) return usage();
  const std::string mesh_path = argv[2];
  const std::string tensor_path = argc > 3 ? argv[3] : "";
  const int runs = argc > 4 ? std::max(1, std::atoi(argv[4])) : 5;
  typedef std::chrono::steady_clock Clock;
  std::vector<double> load, metric, total;
  double checksum = 0.0;
  for(int r = 0; r < runs; ++r)
  {
    const Clock::time_point t0 = Clock::now();
    Mesh mesh;
    std::vector<std::string> warnings;
    APR::Input_vertex_origin origin;
    APR::read_input_mesh(mesh_path, mesh, warnings, &origin);
    const Clock::time_point t1 = Clock::now();
    APR::Metric_tensor_vector tensors;
    if(!tensor_path.empty())
    {
      bool planar = true;
      for(auto v : vertices(mesh))
        if(mesh.point(v).z() != 0.0) { planar = false; break; }
      tensors = APR::read_metric_file_for_mesh(tensor_path, mesh, &origin, planar);
    }
    const Clock::time_point t2 = Clock::now();
    load.push_back(std::chrono::duration<double>(t1 - t0).count());
    metric.push_back(std::chrono::duration<double>(t2 - t1).count());
    total.push_back(std::chrono::duration<double>(t2 - t0).count());
    checksum = double(num_vertices(mesh)) + double(num_faces(mesh)) + double(warnings.size());
    for(const Eigen::Matrix3d& M : tensors)
      checksum += M.sum();
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  std::printf("load %.4f s  metric_file %.4f s  total %.4f s  (median of %d)  checksum %.17g\n",
              median(load), median(metric), median(total), runs, checksum);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) return usage();
  const std::string command = argv[1];
  try
  {
    if(command == "write-input") return write_input(argc, argv);
    if(command == "write-metric") return write_metric(argc, argv);
    if(command == "measure") return measure(argc, argv);
    if(command == "time-input") return time_input(argc, argv);
  }
  catch(const std::exception& e)
  {
    std::cerr << "benchmark_tools: error: " << e.what() << std::endl;
    return 3;
  }
  return usage();
}
