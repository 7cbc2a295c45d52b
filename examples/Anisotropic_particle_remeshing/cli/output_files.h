// Outputs of anisotropic_remesh: the mesh, the JSON report (FORMATS.md, section 3) and
// the pictures.  Every file is first written under a temporary name in its target
// folder and renamed at the very end, so that each appears complete or not at all,
// and none appears when the run fails.

#ifndef APR_CLI_OUTPUT_FILES_H
#define APR_CLI_OUTPUT_FILES_H

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>
#include <CGAL/IO/Color.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "program_options.h"
#include "svg_pictures.h"

#include <nlohmann/json.hpp>

#include <cstdio>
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

inline void warn(const Options& opt, const std::string& w)
{
  if(!opt.quiet) std::cerr << "anisotropic_remesh: warning: " << w << std::endl;
}

// Files written under temporary names, renamed by commit(), removed otherwise.
class Staged_files
{
public:
  ~Staged_files() { for(const auto& f : m_files) std::remove(f.first.c_str()); }

  // a temporary path next to `target` with the same extension (writers choose the
  // format by extension)
  std::string stage(const std::string& target)
  {
    namespace fs = std::filesystem;
    const fs::path t(target);
    const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
    std::error_code ec;
    if(!fs::is_directory(dir, ec))
      throw Output_error("cannot write '" + target + "': folder '" + dir.string() + "' does not exist");
    if(fs::is_directory(t, ec))
      throw Output_error("cannot write '" + target + "': it is a folder");
    const fs::path tmp = dir / ("." + t.stem().string() + ".tmp" + std::to_string(::getpid()) + t.extension().string());
    m_files.emplace_back(tmp.string(), target);
    return tmp.string();
  }

  void commit()
  {
    for(const auto& f : m_files)
      if(std::rename(f.first.c_str(), f.second.c_str()) != 0)
        throw Output_error("cannot rename '" + f.first + "' to '" + f.second + "'");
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
  double kernel_width = 0, embedded_area = 0, hausdorff = 0;
  std::map<std::string, double> timing;
  nlohmann::json optimization = nlohmann::json::object(), extraction = nlohmann::json::object();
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
                  {"junctions_of_degree_4_or_more", s.junctions_of_degree_4_or_more},
                  {"flips", s.flips}, {"smoothing_moves", s.smoothing_moves},
                  {"refined_faces", s.refined_faces}};
    if(!s.valid) extraction["failure"] = s.failure;
  }

  nlohmann::json to_json() const
  {
    nlohmann::json j;
    j["input"] = {{"path", opt.input.empty() ? std::string("built-in: ellipsoid (10,1,1), level-6 icosphere") : opt.input},
                  {"vertices", input_vertices}, {"faces", input_faces}};
    const int threads = opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    j["parameters"] = {{"target_vertices", opt.vertices}, {"metric", opt.metric.text},
                       {"max_iterations", opt.iterations}, {"seed", opt.seed}, {"threads", threads},
                       {"kernel_width_factor", opt.kernel_width_factor}, {"force", opt.force},
                       {"post_pass", opt.post_pass}, {"smoothing", opt.smoothing},
                       {"kernel_width", kernel_width},
                       {"embedded_area", embedded_area}};
    j["output"] = {{"path", opt.output}, {"vertices", output_vertices}, {"faces", output_faces}};
    j["optimization"] = optimization;
    j["extraction"] = extraction;
    j["timing"] = nlohmann::json::object();
    for(const char* k : {"load", "metric", "initialization", "optimization", "extraction", "total"})
      j["timing"][k] = timing.count(k) ? timing.at(k) : 0.0;
    j["quality"] = {{"G_min", quality.G_min}, {"G_avg", quality.G_avg},
                    {"theta_min_deg", quality.theta_min_deg}, {"theta_avg_deg", quality.theta_avg_deg},
                    {"percent_min_angle_below_30", quality.percent_min_angle_below_30},
                    {"G_area_min", quality.G_area_min}, {"G_area_avg", quality.G_area_avg},
                    {"G_area_max", quality.G_area_max}, {"G_area_std", quality.G_area_std},
                    {"angle_histogram", {{"bin_width_deg", quality.histogram_bin_width_deg},
                                         {"counts", quality.angle_histogram}}}};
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

// Stages the mesh (with per-face G and G_area for PLY) and the pictures.
template <typename Mesh>
void write_outputs(Mesh& output, Report& report, const Options& opt)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!opt.input.empty() && fs::exists(opt.output, ec) && fs::equivalent(opt.input, opt.output, ec))
    throw Output_error("the output '" + opt.output + "' is the input file: refusing to overwrite it");

  const std::string ext = fs::path(opt.output).extension().string();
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
  if(!CGAL::IO::write_polygon_mesh(tmp, output, CGAL::parameters::stream_precision(17)))
    throw Output_error("cannot write the output mesh '" + opt.output + "' (unknown extension '" + ext +
                       "' or unwritable folder; use .off, .obj, .ply or .stl)");
  if(!opt.histogram.empty())
    svg::write_histogram(report.staged.stage(opt.histogram), report.quality);
  if(!opt.svg.empty())
    svg::write_planar_mesh(report.staged.stage(opt.svg), output, report.quality);
}

// Writes the report, renames every staged file, prints the summary.
inline void finish(Report& report, const Options& opt)
{
  if(!opt.report.empty())
  {
    const std::string tmp = report.staged.stage(opt.report);
    std::ofstream os(tmp);
    os << report.to_json().dump(2) << '\n';
    if(!os.good())
      throw Output_error("cannot write the report '" + opt.report + "'");
  }
  report.staged.commit();
  if(opt.quiet) return;
  const Mesh_quality& q = report.quality;
  std::cout << "input:   " << (opt.input.empty() ? std::string("built-in ellipsoid (10,1,1)") : opt.input)
            << " (" << report.input_vertices << " vertices, " << report.input_faces << " faces)\n"
            << "target:  " << opt.vertices << " vertices, metric " << opt.metric.text << ", "
            << report.optimization.value("iterations", 0) << " iterations\n"
            << "output:  " << opt.output << " (" << report.output_vertices << " vertices, "
            << report.output_faces << " faces)\n";
  if(!opt.report.empty()) std::cout << "report:  " << opt.report << "\n";
  std::printf("quality: G_min %.4f  G_avg %.4f  theta_min %.2f  theta_avg %.2f  <30deg %.4f%%  "
              "G_area std %.4f  Hausdorff %.5f%% of bbox diagonal\n",
              q.G_min, q.G_avg, q.theta_min_deg, q.theta_avg_deg, q.percent_min_angle_below_30,
              q.G_area_std, report.hausdorff);
  std::printf("time:    %.3f s (optimization %.3f s, extraction %.3f s)\n", report.timing["total"],
              report.timing["optimization"], report.timing["extraction"]);
  std::fflush(stdout);
}

} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_OUTPUT_FILES_H
