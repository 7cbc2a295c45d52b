// Outputs of anisotropic_remesh: the mesh, the JSON report (FORMATS.md, section 3) and
// the pictures.  Every file is first written under a temporary name in its target
// folder and renamed at the very end, so that each appears complete or not at all,
// and none appears when the run fails.

#ifndef APR_CLI_OUTPUT_FILES_H
#define APR_CLI_OUTPUT_FILES_H

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/feature_conformity.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_medit_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_medit_sol.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>
#include <CGAL/IO/Color.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "program_options.h"
#include "svg_pictures.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdint>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace cli {

struct Output_error : std::runtime_error
{
  explicit Output_error(const std::string& w) : std::runtime_error(w) {}
};

// "cannot write WHAT 'PATH'", with the reason errno gives, if any (set errno to 0 first)
inline Output_error write_failure(const std::string& what, const std::string& path)
{
  return Output_error("cannot write " + what + " '" + path + "'"
                      + (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
}

inline void warn(const Options& opt, const std::string& w)
{
  if(!opt.quiet) std::cerr << "anisotropic_remesh: warning: " << w << std::endl;
}

// Checks, before the run, that `target` can be written: its folder exists and is
// writable, and it is not a folder or a special file (renaming onto /dev/null would
// replace the device).  A typo in a path then costs no run.
inline void check_writable(const std::string& option, const std::string& target)
{
  namespace fs = std::filesystem;
  const fs::path t(target);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  const std::string what = "cannot write " + option + " '" + target + "': ";
  std::error_code ec;
  if(!fs::exists(dir, ec))
    throw Output_error(what + "folder '" + dir.string() + "' does not exist");
  if(!fs::is_directory(dir, ec))
    throw Output_error(what + "'" + dir.string() + "' is not a folder");
  if(fs::is_directory(t, ec))
    throw Output_error(what + "it is a folder");
  if(fs::exists(t, ec) && !fs::is_regular_file(t, ec))
    throw Output_error(what + "it is not a regular file");
  if(::access(dir.c_str(), W_OK) != 0)
    throw Output_error(what + "folder '" + dir.string() + "' is not writable");
}

// Checks every output path of `opt` (check_writable()) and that none is the input mesh
// or the metric (or root) file, so that no input is ever overwritten.
inline void check_output_paths(const Options& opt)
{
  namespace fs = std::filesystem;
  std::vector<std::string> inputs;
  if(!opt.input.empty()) inputs.push_back(opt.input);
  if(opt.metric.kind == Metric_spec::FILE || opt.metric.kind == Metric_spec::ROOT) inputs.push_back(opt.metric.argument);
  const std::pair<const char*, std::string> outputs[] = {
    {"the output mesh", opt.output}, {"the report", opt.report}, {"the SVG picture", opt.svg},
    {"the histogram", opt.histogram}, {"the output metric", opt.output_metric}};
  for(const auto& o : outputs)
  {
    if(o.second.empty()) continue;
    std::error_code ec;
    for(const std::string& in : inputs)
      if(fs::exists(o.second, ec) && fs::equivalent(in, o.second, ec))
        throw Output_error(std::string(o.first) + " '" + o.second + "' is the input file '" + in
                           + "': refusing to overwrite it");
    check_writable(o.first, o.second);
  }
}

// Files written under temporary names, renamed by commit(), removed otherwise.
class Staged_files
{
public:
  ~Staged_files() { for(const auto& f : m_files) std::remove(f.first.c_str()); }

  // a temporary path next to `target` (next to the file it links to, for a symbolic
  // link) with the same extension (writers choose the format by extension)
  std::string stage(const std::string& target)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path t(target);
    for(int links = 0; links < 40 && fs::is_symlink(t, ec); ++links)
    {
      const fs::path to = fs::read_symlink(t, ec);
      t = to.is_absolute() ? to : t.parent_path() / to;
    }
    const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
    if(!fs::is_directory(dir, ec))
      throw Output_error("cannot write '" + target + "': folder '" + dir.string() + "' does not exist");
    if(fs::is_directory(t, ec))
      throw Output_error("cannot write '" + target + "': it is a folder");
    if(fs::exists(t, ec) && !fs::is_regular_file(t, ec))
      throw Output_error("cannot write '" + target + "': it is not a regular file");
    const fs::path tmp = dir / ("." + t.stem().string() + ".tmp" + std::to_string(::getpid()) + t.extension().string());
    m_files.emplace_back(tmp.string(), t.string());
    return tmp.string();
  }

  // Renames every staged file to its target.  If one rename fails, the targets renamed
  // so far are removed too, so that the outputs appear all together or not at all.
  void commit()
  {
    for(std::size_t i = 0; i < m_files.size(); ++i)
      if(std::rename(m_files[i].first.c_str(), m_files[i].second.c_str()) != 0)
      {
        const std::string error = std::strerror(errno);
        for(std::size_t j = 0; j < i; ++j)
          std::remove(m_files[j].second.c_str());
        m_files.erase(m_files.begin(), m_files.begin() + std::ptrdiff_t(i));
        throw Output_error("cannot rename '" + m_files[0].first + "' to '" + m_files[0].second + "' ("
                           + error + ")");
      }
    m_files.clear();
  }

private:
  std::vector<std::pair<std::string, std::string> > m_files;
};

struct Report
{
  explicit Report(const Options& o) : opt(o) {}
  const Options& opt;
  std::size_t input_vertices = 0, input_faces = 0, output_vertices = 0, output_faces = 0;
  // the pairs of input faces that cross each other (other than along a shared edge or
  // vertex), when the extraction computed them; -1: not computed (JSON null)
  std::int64_t input_self_intersections = -1;
  double kernel_width = 0, embedded_area = 0, hausdorff = 0;
  std::map<std::string, double> timing;
  double remeshing_seconds() const
  {
    double s = 0.0;
    for(const char* k : {"initialization", "optimization", "extraction"})
      if(timing.count(k)) s += timing.at(k);
    return s;
  }
  nlohmann::json optimization = nlohmann::json::object(), extraction = nlohmann::json::object();
  std::size_t feature_curves = 0, feature_corners = 0, feature_particles = 0;
  std::string features_dropped;   // why the run with features failed (then remeshed without)
  Feature_conformity conformity;
  Acute_corners acute_corners;                      // with features: sectors of corners below 40 degrees
  double theta_min_away_from_acute_corners = -1.0;  // theta_min outside them (-1: not measured)
  Mesh_quality quality;
  Topology_summary topology_input, topology_output;
  Staged_files staged;

  void set_optimization(const Optimization_result& r)
  {
    optimization = {{"iterations", r.iterations}, {"energy_initial", r.energy_initial},
                    {"energy_final", r.energy_final}, {"gradient_norm_initial", r.gradient_norm_initial},
                    {"gradient_norm_final", r.gradient_norm_final}, {"converged", r.converged},
                    {"stop_reason", r.stop_reason}, {"evaluations", r.evaluations},
                    {"restarts", r.restarts}, {"neighbor_rebuilds", r.neighbor_rebuilds},
                    {"separated_particles", r.separated_particles}};
  }

  template <typename Stats>
  void set_extraction(const Stats& s)
  {
    extraction = {{"valid", s.valid}, {"inserted_particles", s.inserted_particles},
                  {"confined_feature_particles", s.confined_feature_particles},
                  {"relaxed_surface_particles", s.relaxed_surface_particles},
                  {"junctions_of_degree_4_or_more", s.junctions_of_degree_4_or_more},
                  {"flips", s.flips}, {"smoothing_moves", s.smoothing_moves},
                  {"merged_input_faces", s.merged_input_faces}, {"refined_faces", s.refined_faces}};
    if(!s.valid) extraction["failure"] = s.failure;
  }

  nlohmann::json to_json() const
  {
    nlohmann::json j;
    j["input"] = {{"path", opt.input.empty() ? std::string("built-in: ellipsoid (10,1,1), level-6 icosphere") : opt.input},
                  {"vertices", input_vertices}, {"faces", input_faces}};
    if(input_self_intersections >= 0) j["input"]["self_intersections"] = input_self_intersections;
    else j["input"]["self_intersections"] = nullptr;
    const int threads = opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    j["parameters"] = {{"target_vertices", opt.vertices}, {"metric", opt.metric.text},
                       {"max_iterations", opt.iterations}, {"seed", opt.seed}, {"threads", threads},
                       {"kernel_width_factor", opt.kernel_width_factor}, {"force", opt.force},
                       {"post_pass", opt.post_pass}, {"smoothing", opt.smoothing},
                       {"sharp_angle_deg", opt.sharp_angle}, {"features", opt.features},
                       {"kernel_width", kernel_width},
                       {"embedded_area", embedded_area}};
    j["output"] = {{"path", opt.output}, {"vertices", output_vertices}, {"faces", output_faces}};
    j["optimization"] = optimization;
    j["extraction"] = extraction;
    j["features"] = {{"enabled", opt.features && features_dropped.empty()}, {"sharp_angle_deg", opt.sharp_angle},
                     {"curves", feature_curves}, {"corners", feature_corners},
                     {"curve_particles", feature_particles},
                     {"conformity", {{"feature_edges", conformity.feature_edges}, {"corners", conformity.corners},
                                     {"max_feature_distance_percent", conformity.max_feature_distance},
                                     {"mean_feature_distance_percent", conformity.mean_feature_distance},
                                     {"max_corner_distance_percent", conformity.max_corner_distance},
                                     {"area_ratio", conformity.area_ratio}}}};
    if(!features_dropped.empty()) j["features"]["dropped"] = features_dropped;
    if(theta_min_away_from_acute_corners >= 0.0)
      j["features"]["acute_corners"] = {{"corner_vertices", acute_corners.corner_vertices},
                                        {"sectors_below_40_deg", acute_corners.acute_sectors},
                                        {"min_sector_angle_deg", acute_corners.min_sector_angle_deg},
                                        {"triangles", acute_corners.number_of_forced_faces}};
    j["timing"] = nlohmann::json::object();
    for(const char* k : {"load", "metric", "initialization", "optimization", "extraction", "measures", "total"})
      j["timing"][k] = timing.count(k) ? timing.at(k) : 0.0;
    // the parts of the extraction (Extraction_statistics::time_*), when it ran
    for(const char* k : {"extraction_refinement", "extraction_labelling", "extraction_dual", "extraction_post_pass"})
      if(timing.count(k)) j["timing"][k] = timing.at(k);
    // what the paper's timings count: initialization, optimization and extraction
    j["timing"]["remeshing"] = remeshing_seconds();
    j["quality"] = {{"G_min", quality.G_min}, {"G_avg", quality.G_avg},
                    {"theta_min_deg", quality.theta_min_deg}, {"theta_avg_deg", quality.theta_avg_deg},
                    {"percent_min_angle_below_30", quality.percent_min_angle_below_30},
                    {"G_area_min", quality.G_area_min}, {"G_area_avg", quality.G_area_avg},
                    {"G_area_max", quality.G_area_max}, {"G_area_std", quality.G_area_std},
                    {"angle_histogram", {{"bin_width_deg", quality.histogram_bin_width_deg},
                                         {"counts", quality.angle_histogram}}}};
    if(theta_min_away_from_acute_corners >= 0.0)
      j["quality"]["theta_min_away_from_acute_corners_deg"] = theta_min_away_from_acute_corners;
    j["hausdorff_percent_bbox_diagonal"] = hausdorff;
    const Topology_summary& t = topology_output;
    j["topology"] = {{"manifold", t.manifold}, {"components", t.components},
                     {"boundary_loops", t.boundary_loops}, {"genus", t.genus},
                     {"matches_input", same_topology(topology_input, t)},
                     {"input", {{"components", topology_input.components},
                                {"boundary_loops", topology_input.boundary_loops},
                                {"genus", topology_input.genus}}}};
    return j;
  }
};

// blue (0) -> green -> red (1): the color scale of the PLY output and the SVG pictures
inline CGAL::IO::Color quality_color(double t)
{
  const svg::Rgb c = svg::color_scale(t);
  return CGAL::IO::Color(c.r, c.g, c.b);
}

inline std::string lower_case_extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Stages the metric at the output vertices (--output-metric): a tensor file, or a
// Medit .sol for MMG (full rank, unit edge lengths: make_unit_edge_metric()).
template <typename Mesh>
void write_output_metric(const Mesh& output, const Metric_tensor_vector& tensors, bool planar,
                         Report& report, const Options& opt)
{
  const std::string tmp = report.staged.stage(opt.output_metric);
  errno = 0;
  std::ofstream os(tmp);
  if(lower_case_extension(opt.output_metric) == ".sol")
    write_medit_sol(os, make_unit_edge_metric(output, tensors, planar), planar);
  else
    write_metric_file(os, tensors, planar);
  os.close();
  if(os.fail())
    throw write_failure("the output metric", opt.output_metric);
}

// Writes a mesh by the extension of `path`: Medit .mesh here, the others by CGAL.
template <typename Mesh>
bool write_mesh_file(const std::string& path, const std::string& ext, const Mesh& output, bool planar)
{
  if(ext != ".mesh")
    return CGAL::IO::write_polygon_mesh(path, output, CGAL::parameters::stream_precision(17));
  std::ofstream os(path);
  write_medit_mesh(os, output, planar);
  os.close();
  return !os.fail();
}

// Writes the --svg picture: a planar domain from above, unless --view is given, a
// surface in an orthographic view (--view, or the default direction).
template <typename Mesh>
bool write_picture(const std::string& path, const Mesh& output, const Mesh_quality& q, const Options& opt,
                   bool planar)
{
  if(planar && !opt.view_given)
    return svg::write_planar_mesh(path, output, q);
  return svg::write_surface_mesh(path, output, q, opt.view_given ? &opt.view : nullptr);
}

// Stages the mesh (with per-face G and G_area for PLY), the pictures and the metric.
template <typename Mesh>
void write_outputs(Mesh& output, Report& report, const Options& opt,
                   const Metric_tensor_vector& output_tensors, bool planar)
{
  const std::string ext = lower_case_extension(opt.output);
  if(ext == ".ply")
  {
    auto G = output.template add_property_map<typename Mesh::Face_index, double>("f:G", 0.0).first;
    auto Ga = output.template add_property_map<typename Mesh::Face_index, double>("f:G_area", 0.0).first;
    auto col = output.template add_property_map<typename Mesh::Face_index, CGAL::IO::Color>("f:color").first;
    for(auto f : faces(output))
    {
      G[f] = report.quality.G[std::size_t(f)];
      Ga[f] = report.quality.G_area[std::size_t(f)];
      col[f] = quality_color(G[f]);
    }
  }
  const std::string tmp = report.staged.stage(opt.output);
  errno = 0;
  if(!write_mesh_file(tmp, ext, output, planar))
    throw write_failure("the output mesh", opt.output);
  errno = 0;
  if(!opt.histogram.empty() && !svg::write_histogram(report.staged.stage(opt.histogram), report.quality))
    throw write_failure("the histogram", opt.histogram);
  errno = 0;
  if(!opt.svg.empty() && !write_picture(report.staged.stage(opt.svg), output, report.quality, opt, planar))
    throw write_failure("the SVG picture", opt.svg);
  if(!opt.output_metric.empty())
    write_output_metric(output, output_tensors, planar, report, opt);
}

// Writes the report, renames every staged file, prints the summary.
inline void finish(Report& report, const Options& opt)
{
  if(!opt.report.empty())
  {
    const std::string tmp = report.staged.stage(opt.report);
    errno = 0;
    std::ofstream os(tmp);
    os << report.to_json().dump(2) << '\n';
    os.close();
    if(os.fail())
      throw write_failure("the report", opt.report);
  }
  report.staged.commit();
  if(opt.quiet) return;
  const Mesh_quality& q = report.quality;
  std::cout << "input:   " << (opt.input.empty() ? std::string("built-in ellipsoid (10,1,1)") : opt.input)
            << " (" << report.input_vertices << " vertices, " << report.input_faces << " faces)\n"
            << "target:  " << opt.vertices << " vertices, metric " << opt.metric.text << ", "
            << report.optimization.value("iterations", 0) << " iterations (at most " << opt.iterations << ")\n"
            << "output:  " << opt.output << " (" << report.output_vertices << " vertices, "
            << report.output_faces << " faces)\n";
  if(!opt.report.empty()) std::cout << "report:  " << opt.report << "\n";
  if(!opt.svg.empty()) std::cout << "picture: " << opt.svg << "\n";
  if(!opt.histogram.empty()) std::cout << "angles:  " << opt.histogram << "\n";
  if(!opt.output_metric.empty()) std::cout << "metric:  " << opt.output_metric << "\n";
  std::printf("quality: G_min %.4f  G_avg %.4f  theta_min %.2f  theta_avg %.2f  <30deg %.4f%%  "
              "G_area std %.4f  Hausdorff %.5f%% of bbox diagonal\n",
              q.G_min, q.G_avg, q.theta_min_deg, q.theta_avg_deg, q.percent_min_angle_below_30,
              q.G_area_std, report.hausdorff);
  std::printf("time:    %.3f s (remeshing %.3f s: optimization %.3f s, extraction %.3f s; measures %.3f s)\n",
              report.timing["total"], report.remeshing_seconds(), report.timing["optimization"],
              report.timing["extraction"], report.timing["measures"]);
  std::fflush(stdout);
}

} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_OUTPUT_FILES_H
