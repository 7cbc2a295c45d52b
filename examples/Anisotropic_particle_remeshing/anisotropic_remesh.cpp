// anisotropic_remesh: the package's command-line program (FORMATS.md, sections 2 and 3).
//
//   anisotropic_remesh [INPUT] [options]
//
// Remeshes a triangulated surface (or planar domain) with the particle method of
// Zhong et al. 2013 under a Riemannian metric, with a target number of vertices.
// Without INPUT it remeshes a built-in ellipsoid with semi-axes (10, 1, 1) under its
// exact curvature metric (Eq. 30), and writes the report next to the output mesh
// unless --report is given.
//
// Exit codes: 0 success, 2 bad command line (also when only the input shows it, as
// `--metric uniform:` with the 3 values of a planar domain on a surface), 3 bad input
// (also: an output that cannot be written), 4 no valid mesh produced.  Every error is
// one line on stderr, and no output file appears (they are written under temporary
// names, renamed at the end).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Embedding_6d_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_root_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_root_file.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/feature_conformity.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include "cli/output_files.h"
#include "cli/program_options.h"
#include "cli/progress.h"

#include <chrono>
#include <type_traits>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace CLI = APR::cli;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;

namespace {

typedef std::chrono::steady_clock Clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The built-in default: the ellipsoid (10, 1, 1) as a level-6 subdivided icosahedron
// (40,962 vertices) with its exact curvature metric, the benchmark case of the paper's
// Table 3 / Fig. 10 family.
std::vector<APR::Principal_curvatures> make_default_input(Mesh& mesh)
{
  return APR::make_ellipsoid(mesh, 10.0, 1.0, 1.0, 6);
}

bool is_planar(const Mesh& mesh)
{
  for(auto v : vertices(mesh))
    if(mesh.point(v).z() != 0.0) return false;
  return num_vertices(mesh) > 0;
}

// The metric at the particles, the vertices of the output in their index order.
template <typename Remesher>
APR::Metric_tensor_vector output_metric(const Remesher& remesher)
{
  const auto points = remesher.particle_points();
  const auto& locations = remesher.particle_locations();
  APR::Metric_tensor_vector tensors(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    tensors[i] = remesher.metric()(locations[i], points[i]);
  return tensors;
}

// The corner sectors narrower than 40 degrees in the metric (6D: in R^3) and the smallest
// angle of the triangles outside them: the figure the targets state, since an acute corner
// of the input forces its small angle on the triangles in it.
template <typename Remesher>
void measure_acute_corners(const Mesh& input, const Mesh& output, const Remesher& remesher, const CLI::Options& opt,
                           CLI::Report& report)
{
  typedef typename Remesher::Metric_field Metric_field;
  APR::Metric_tensor_vector metrics;
  if constexpr(!APR::internal::Has_embedding<Metric_field, typename Remesher::Location,
                                             typename Remesher::Point_3>::value)
    metrics = output_metric(remesher);
  report.acute_corners = APR::compute_acute_corners(input, output, metrics, opt.sharp_angle);
  double theta = 180.0;
  for(std::size_t f = 0; f < report.quality.min_angle_deg.size(); ++f)
    if(!report.acute_corners.forced_faces[f]) theta = std::min(theta, report.quality.min_angle_deg[f]);
  report.theta_min_away_from_acute_corners = theta;
}

// Runs the remesher once with a concrete metric type and fills the report.
template <typename Metric>
int remesh_once(const Mesh& input, const Metric& metric, const CLI::Options& opt, CLI::Report& report,
                CLI::Progress_visitor& progress)
{
  typedef CGAL::Anisotropic_particle_remesher<Mesh, Metric> Remesher;
  progress.stage("initialize");
  Clock::time_point t = Clock::now();
  Remesher remesher(input, metric);
  remesher.initialize_particles(opt.vertices, APR::parameters::kernel_width_factor(opt.kernel_width_factor,
                                  APR::parameters::number_of_threads(opt.threads,
                                    APR::parameters::sharp_angle(opt.sharp_angle,
                                      APR::parameters::features(opt.features,
                                        CGAL::parameters::random_seed(opt.seed))))));
  report.feature_curves = remesher.number_of_feature_curves();
  report.feature_corners = remesher.number_of_corners();
  report.feature_particles = remesher.number_of_feature_particles();
  report.timing["initialization"] = seconds_since(t);
  report.kernel_width = remesher.kernel_width();
  report.embedded_area = remesher.embedded_area();

  progress.stage("optimize");
  t = Clock::now();
  const auto res = CLI::optimize(remesher, opt, progress);
  report.timing["optimization"] = seconds_since(t);
  report.set_optimization(res);

  progress.stage("extract");
  t = Clock::now();
  Mesh output;
  const auto stats = remesher.extract_mesh(output, APR::parameters::post_pass(opt.post_pass,
                        APR::parameters::number_of_threads(opt.threads,
                          CGAL::parameters::number_of_relaxation_steps(opt.smoothing))));
  report.timing["extraction"] = seconds_since(t);
  report.timing["extraction_refinement"] = stats.time_refinement;   // its parts
  report.timing["extraction_labelling"] = stats.time_labelling;
  report.timing["extraction_dual"] = stats.time_dual;
  report.timing["extraction_post_pass"] = stats.time_post;
  report.set_extraction(stats);
  // the pairs of input faces that cross each other, when the extraction had to know them
  // (the topology control failed rounds on flipped triangles); -1 (null): not computed
  report.input_self_intersections = remesher.surface().self_intersections_computed()
                                      ? std::int64_t(remesher.surface().number_of_self_intersections()) : -1;
  if(!stats.valid)
    throw APR::Meshing_failure("the restricted Voronoi dual is not a valid mesh of the input's topology: "
                               + stats.failure);

  // quality in the metric (Sec. 4.5), with the metric at the output vertices; the 6D
  // mode measures the triangles of R^6 spanned by the images of the vertices
  progress.stage("quality");
  t = Clock::now();
  report.quality = APR::compute_output_quality(output, remesher);
  report.topology_input = APR::topology_summary(input);
  report.topology_output = APR::topology_summary(output);
  APR::Hausdorff_options ho;
  ho.random_seed = opt.seed;
  report.hausdorff = APR::hausdorff_percent_bbox_diagonal(output, input, ho);
  // how the output follows the borders and sharp edges the remesher kept (without
  // --features, those of --sharp-angle, to compare)
  if(opt.features)
    report.conformity = remesher.feature_conformity(output);
  else
    report.conformity = APR::compute_feature_conformity(input, output, opt.sharp_angle);
  if(opt.features)
    measure_acute_corners(input, output, remesher, opt, report);
  report.timing["measures"] = seconds_since(t);   // quality, topology, Hausdorff distance
  if(!APR::same_topology(report.topology_input, report.topology_output))
    throw APR::Meshing_failure("the output's topology differs from the input's");

  progress.stage("write");
  APR::Metric_tensor_vector output_tensors; // the metric at the output vertices
  if(!opt.output_metric.empty())
    output_tensors = output_metric(remesher);
  CLI::write_outputs(output, report, opt, output_tensors, is_planar(input));
  report.output_vertices = num_vertices(output);
  report.output_faces = num_faces(output);
  return 0;
}

// Runs the remesher; with features, when the dual cannot keep them (topology repair near
// features does not succeed on every mesh yet: 16 of the 79 meshes of CGAL's data set with
// --sharp-angle 60, 11 of them valid without features), remeshes without them, the
// paper's method, with a warning and the reason in the report (features.dropped), unless
// --strict-features
template <typename Metric>
int remesh(const Mesh& input, const Metric& metric, const CLI::Options& opt, CLI::Report& report,
           CLI::Progress_visitor& progress)
{
  if(!opt.features || opt.strict_features) return remesh_once(input, metric, opt, report, progress);
  try
  {
    return remesh_once(input, metric, opt, report, progress);
  }
  catch(const APR::Meshing_failure& e)
  {
    report.features_dropped = e.what();
    if(!opt.quiet) progress.finish();
    CLI::warn(opt, std::string("the mesh could not keep the features, remeshing without them: ") + e.what());
    CLI::Options plain = opt;
    plain.features = false;
    report.feature_curves = report.feature_corners = report.feature_particles = 0;
    report.theta_min_away_from_acute_corners = -1.0;
    const std::map<std::string, double> first = report.timing;
    const int code = remesh_once(input, metric, plain, report, progress);
    for(const char* k : {"initialization", "optimization", "extraction", "extraction_refinement",
                         "extraction_labelling", "extraction_dual", "extraction_post_pass"})   // both runs count
      if(first.count(k)) report.timing[k] += first.at(k);
    return code;
  }
}

int run(const CLI::Options& opt)
{
  const Clock::time_point t_start = Clock::now();
#ifdef CGAL_LINKED_WITH_TBB
  // --threads T: at most T threads in every parallel loop of the run (reading, metric,
  // remeshing, measures), and T even above the number of cores, where TBB's default
  // limit would cut the remesher's arena down with a warning on stderr (under --quiet too)
  std::unique_ptr<tbb::global_control> parallelism;
  if(opt.threads > 0)
    parallelism = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                        static_cast<std::size_t>(opt.threads));
#endif
  CLI::Report report(opt);
  CLI::Progress_visitor progress(opt.show_progress, opt.iterations, t_start);

  // what can be checked before any work: the vertex count, the output paths
  APR::check_vertex_count(opt.vertices);
  CLI::check_output_paths(opt);

  // input
  progress.stage("load");
  Clock::time_point t = Clock::now();
  Mesh input;
  std::vector<APR::Principal_curvatures> exact_curvatures;
  APR::Input_vertex_origin origin;
  if(opt.input.empty())
    exact_curvatures = make_default_input(input);
  else
  {
    std::vector<std::string> warnings;
    APR::read_input_mesh(opt.input, input, warnings, &origin);
    if(!warnings.empty() && !opt.quiet) progress.finish();
    for(const std::string& w : warnings) CLI::warn(opt, w);
  }
  report.input_vertices = num_vertices(input);
  report.input_faces = num_faces(input);
  report.timing["load"] = seconds_since(t);
  const bool planar = is_planar(input);

  // metric
  progress.stage("metric");
  t = Clock::now();
  const CLI::Metric_spec& spec = opt.metric;
  int code = 0;
  auto timed = [&](const auto& metric)
  {
    report.timing["metric"] = seconds_since(t);
    code = remesh(input, metric, opt, report, progress);
  };
  switch(spec.kind)
  {
  case CLI::Metric_spec::ISOTROPIC:
    timed(APR::Uniform_metric_field());
    break;
  case CLI::Metric_spec::UNIFORM:
    CLI::check_uniform_metric_count(spec, planar, opt.input.empty() ? std::string("(the built-in ellipsoid)")
                                                                    : "'" + opt.input + "'");
    timed(APR::Uniform_metric_field(APR::parse_uniform_metric_spec(spec.text, planar)));
    break;
  case CLI::Metric_spec::FILE:
  {
    auto tensors = APR::read_metric_file_for_mesh(spec.argument, input,
                                                  opt.input.empty() ? nullptr : &origin, planar);
    timed(APR::Per_vertex_metric_field<Mesh>(input, std::move(tensors)));
    break;
  }
  case CLI::Metric_spec::ROOT:   // a designed root Q = S R in the force instead of sqrt(M)
  {
    const auto roots = APR::read_metric_root_file_for_mesh(spec.argument, input,
                                                           opt.input.empty() ? nullptr : &origin, planar);
    timed(APR::Per_vertex_root_metric_field<Mesh>(input, roots));
    break;
  }
  case CLI::Metric_spec::CURVATURE:
  case CLI::Metric_spec::DENSITY:
  {
    APR::Curvature_metric_options co;
    co.max_stretch = spec.max_stretch;
    const bool exact = !exact_curvatures.empty();
    if(exact) { co.smoothing_iterations = 0; co.floor_fraction = 0.0; }
    if(spec.kind == CLI::Metric_spec::CURVATURE)
      timed(exact ? APR::make_curvature_metric_field(input, exact_curvatures, co)
                  : APR::make_curvature_metric_field(input, co));
    else
      timed(exact ? APR::make_density_metric_field(input, exact_curvatures, co)
                  : APR::make_density_metric_field(input, co));
    break;
  }
  case CLI::Metric_spec::SIX_D:
    timed(APR::Embedding_6d_metric_field<Mesh>(input, spec.six_d_scale));
    break;
  }
  report.timing["total"] = seconds_since(t_start);
  progress.finish(); // the summary goes to stdout, maybe the same terminal
  CLI::finish(report, opt);
  return code;
}

// The message of an exception on one line (FORMATS.md: one clear line on stderr).
std::string one_line(std::string what)
{
  for(char& c : what)
    if(c == '\n' || c == '\r') c = ' ';
  return what;
}

int error(const std::exception& e, int code)
{
  std::cerr << "anisotropic_remesh: error: " << one_line(e.what()) << std::endl;
  return code;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::Options opt;
  const int parsed = CLI::parse_command_line(argc, argv, opt);
  if(parsed >= 0)
    return parsed;   // --help (0) or a bad command line (2)
  try
  {
    return run(opt);
  }
  catch(const CLI::Usage_error& e) { return CLI::usage_error(e.what()); } // found after loading: 2
  catch(const APR::Bad_input_error& e) { return error(e, 3); }
  catch(const CLI::Output_error& e) { return error(e, 3); }
  catch(const APR::Meshing_failure& e) { return error(e, 4); }
  catch(const std::bad_alloc&)
  {
    std::cerr << "anisotropic_remesh: error: out of memory (for " << opt.vertices
              << " vertices; ask for fewer with -n)" << std::endl;
    return 4;
  }
  catch(const std::exception& e) { return error(e, 4); }
}
