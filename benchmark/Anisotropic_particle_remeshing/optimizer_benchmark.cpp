// Performance of the particle optimizer (issue: core optimizer, item 8).
//
//   optimizer_benchmark [--surface cyclide|ellipsoid|sphere] [--grid G] [--level L]
//                       [--vertices N] [--iterations K] [--threads T] [--extract]
//                       [--smoothing S] [--six-d SCALE] [--hausdorff] [--iteration-times]
//                       [--prebuild-tree]
//
// Builds the input (the Dupin cyclide as a G x G grid with its exact curvature metric,
// stretch up to about 18 for G = 360; the ellipsoid (10,1,1) as a level-L icosphere with
// its exact curvature metric; or the unit sphere as a level-L icosphere with the
// isotropic metric), places N particles and runs K iterations, then prints one
// machine-readable line.  With --six-d the metric is the 6D embedding [x, SCALE n] of
// Sec. 4.4 instead (exact energy Eq. 7, quality measured in 6D):
//   surface=... input_vertices=... input_faces=... particles=... iterations=...
//   evaluations=... neighbor_rebuilds=... init_s=... optimize_s=... ms_per_iteration=...
//   first_iteration_s=... steady_ms_per_iteration=... optimize_cpu_s=...
//   [extract_cpu_s=... extract_s=... total_s=... output_vertices=... output_faces=... valid=...
//    G_min=... G_avg=... theta_min=... theta_avg=... pct_below_30=... G_area_std=...
//    [hausdorff_pct=... hausdorff_s=...]] [iteration_ms=t1,t2,...]
//   peak_rss_mb=...
// total_s counts initialization, optimization and extraction (not the input and its
// metric, which the paper's timings do not count either; with --prebuild-tree the line
// starts with tree_s=..., see prebuild_tree(), which init_s includes).  ms_per_iteration divides the
// whole optimization by the iterations; first_iteration_s is the time to the end of the
// first iteration (the first energy evaluation, the first neighbour lists and, when a
// projection walk fails, the surface's lazily built AABB tree), and
// steady_ms_per_iteration the mean of the iterations after it (with their list
// rebuilds): the cost per iteration that grows with the number of particles only.
// Timings are wall-clock seconds of this process only; run one case per process so
// that peak_rss_mb belongs to that case (run_performance.sh does).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Embedding_6d_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <boost/program_options.hpp>

#include <sys/resource.h>

#include <chrono>
#include <functional>
#include <cstdio>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;

static double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// user + system CPU seconds of all threads of this process so far: under other load,
// a steadier figure for A/B comparisons than the wall time
static double cpu_seconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

static double peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;   // ru_maxrss is in KiB on Linux
}

struct Settings
{
  std::string surface;
  std::size_t n = 8000;
  int iterations = 50;
  int threads = 0;
  bool extract = false;
  bool hausdorff = false;       // also the two-sided Hausdorff distance (timed apart)
  bool iteration_times = false; // also the time of every iteration
  bool prebuild_tree = false;   // build the surface's AABB tree before the timed run
  unsigned int smoothing = 1;   // the library default
};

// records when each iteration ends (Default_visitor's member; never stops the run)
struct Timing_visitor
{
  std::vector<std::chrono::steady_clock::time_point> ends;
  bool on_iteration(const APR::Iteration_info&)
  {
    ends.push_back(std::chrono::steady_clock::now());
    return true;
  }
};

// The surface builds its AABB tree on the first projection whose walk from the hint
// fails (Triangle_mesh_surface_traits::tree()): with few particles on a fine input the
// moves cross more than 64 faces and one iteration pays for the tree (3.3 s for the
// 4,147,200 triangles of the cyclide 1440x1440).  This builds it before the timed run by
// projecting a point far from the surface from a hint (the walk fails; the tree answers
// from the hint, so its distance accelerator is not built), and returns the time.
template <typename Surface>
double prebuild_tree(const Mesh& mesh, const Surface& surface)
{
  const auto t0 = std::chrono::steady_clock::now();
  const typename Surface::Location hint(*faces(mesh).begin(), {{1.0 / 3, 1.0 / 3, 1.0 / 3}});
  surface.project(K::Point_3(1e6, 1e6, 1e6), hint);
  return seconds(t0, std::chrono::steady_clock::now());
}

template <typename Metric>
void run_case(const Mesh& mesh, const Metric& metric, const Settings& set)
{
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> remesher(mesh, metric);
  remesher.initialize_particles(set.n, APR::parameters::number_of_threads(set.threads));
  if(set.prebuild_tree)
    std::printf("tree_s=%.4f ", prebuild_tree(mesh, remesher.surface()));
  Timing_visitor timing;
  const double c1 = cpu_seconds();
  const auto t1 = std::chrono::steady_clock::now();
  const auto res = remesher.optimize(APR::parameters::number_of_threads(set.threads,
                                       APR::parameters::visitor(std::ref(timing),
                                       CGAL::parameters::number_of_iterations(set.iterations))));
  const auto t2 = std::chrono::steady_clock::now();
  const double optimize_cpu_s = cpu_seconds() - c1;
  const std::size_t ne = timing.ends.size();
  const double first_s = ne > 0 ? seconds(t1, timing.ends.front()) : 0.0;
  const double steady_ms = ne > 1 ? 1000.0 * seconds(timing.ends.front(), timing.ends.back()) / double(ne - 1) : 0.0;

  std::printf("surface=%s input_vertices=%zu input_faces=%zu particles=%zu iterations=%d evaluations=%d "
              "neighbor_rebuilds=%zu candidates_per_particle=%.1f neighbors_per_particle=%.1f "
              "init_s=%.4f optimize_s=%.4f ms_per_iteration=%.3f first_iteration_s=%.4f steady_ms_per_iteration=%.3f optimize_cpu_s=%.4f",
              set.surface.c_str(), std::size_t(num_vertices(mesh)), std::size_t(num_faces(mesh)), set.n,
              res.iterations, res.evaluations, res.neighbor_rebuilds, res.candidates_per_particle,
              res.neighbors_per_particle, seconds(t0, t1), seconds(t1, t2),
              1000.0 * seconds(t1, t2) / std::max(1, res.iterations), first_s, steady_ms, optimize_cpu_s);
  if(set.iteration_times)
  {
    std::printf(" iteration_ms=");
    for(std::size_t k = 0; k < ne; ++k)
      std::printf("%s%.1f", k ? "," : "", 1000.0 * seconds(k ? timing.ends[k - 1] : t1, timing.ends[k]));
  }
  if(set.extract)
  {
    Mesh out;
    const double c3 = cpu_seconds();
    const auto t3 = std::chrono::steady_clock::now();
    const auto stats = remesher.extract_mesh(out, APR::parameters::number_of_threads(set.threads,
                                               CGAL::parameters::number_of_relaxation_steps(set.smoothing)));
    const auto t4 = std::chrono::steady_clock::now();
    std::printf(" extract_cpu_s=%.4f", cpu_seconds() - c3);
    std::printf(" extract_s=%.4f total_s=%.4f output_vertices=%zu output_faces=%zu valid=%d",
                seconds(t3, t4), seconds(t0, t4), std::size_t(num_vertices(out)),
                std::size_t(num_faces(out)), int(stats.valid));
    const APR::Mesh_quality q = APR::compute_output_quality(out, remesher);
    std::printf(" G_min=%.4f G_avg=%.4f theta_min=%.2f theta_avg=%.2f pct_below_30=%.4f G_area_std=%.4f",
                q.G_min, q.G_avg, q.theta_min_deg, q.theta_avg_deg, q.percent_min_angle_below_30,
                q.G_area_std);
    if(set.hausdorff)
    {
      const auto t5 = std::chrono::steady_clock::now();
      const double h = APR::hausdorff_percent_bbox_diagonal(out, mesh);
      std::printf(" hausdorff_pct=%.5f hausdorff_s=%.4f", h, seconds(t5, std::chrono::steady_clock::now()));
    }
  }
  std::printf(" peak_rss_mb=%.1f\n", peak_rss_mb());
}

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Settings set;
  set.surface = "cyclide";
  std::size_t grid = 360, level = 6;
  double six_d = 0.0;
  po::options_description desc("optimizer_benchmark options");
  desc.add_options()
    ("help,h", "help")
    ("surface", po::value(&set.surface), "cyclide, ellipsoid or sphere")
    ("grid", po::value(&grid), "cyclide grid size G (G x G vertices)")
    ("level", po::value(&level), "ellipsoid subdivision level")
    ("vertices", po::value(&set.n), "number of particles")
    ("iterations", po::value(&set.iterations), "optimizer iterations")
    ("threads", po::value(&set.threads), "threads (0: all)")
    ("extract", po::bool_switch(&set.extract), "also extract the mesh and measure its quality (Sec. 4.5)")
    ("smoothing", po::value(&set.smoothing), "smoothing steps of the extraction's post-pass (default 1)")
    ("hausdorff", po::bool_switch(&set.hausdorff), "with --extract: also the Hausdorff distance to the input")
    ("iteration-times", po::bool_switch(&set.iteration_times), "also print the time of every iteration (iteration_ms=...)")
    ("prebuild-tree", po::bool_switch(&set.prebuild_tree), "build the surface's AABB tree before the optimization (timed apart: tree_s=...)")
    ("six-d", po::value(&six_d), "the 6D embedding [x, S n] of Sec. 4.4 with this S instead of the curvature metric");
  po::variables_map vm;
  try { po::store(po::parse_command_line(argc, argv, desc), vm); po::notify(vm); }
  catch(const po::error& e) { std::cerr << e.what() << "\n" << desc; return 2; }
  if(vm.count("help")) { std::cout << desc; return 0; }

  Mesh mesh;
  std::vector<APR::Principal_curvatures> curvatures;
  if(set.surface == "cyclide")
    curvatures = APR::make_dupin_cyclide(mesh, APR::dupin_cyclide_default_parameters(), grid, grid);
  else if(set.surface == "ellipsoid")
    curvatures = APR::make_ellipsoid(mesh, 10.0, 1.0, 1.0, level);
  else if(set.surface == "sphere")
  {
    APR::make_icosphere(mesh, 1.0, level);
    run_case(mesh, APR::Uniform_metric_field(), set);
    return 0;
  }
  else { std::cerr << "unknown surface " << set.surface << "\n"; return 2; }

  if(six_d > 0.0)
  {
    std::vector<APR::Principal_curvatures>().swap(curvatures);
    run_case(mesh, APR::Embedding_6d_metric_field<Mesh>(mesh, six_d), set);
    return 0;
  }
  // the exact curvature metric of Eq. 30 (s1 = sqrt|k_min|, s2 = sqrt|k_max|), no clamp,
  // no floor, no smoothing: the paper's setting
  APR::Curvature_metric_options co;
  co.max_stretch = 0.0;
  co.floor_fraction = 0.0;
  co.smoothing_iterations = 0;
  const auto metric = APR::make_curvature_metric_field(mesh, curvatures, co);
  std::vector<APR::Principal_curvatures>().swap(curvatures);   // not needed any more
  run_case(mesh, metric, set);
  return 0;
}
