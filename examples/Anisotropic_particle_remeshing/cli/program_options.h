// Command line of anisotropic_remesh (FORMATS.md, section 2), parsed with
// Boost.Program_options.

#ifndef APR_CLI_PROGRAM_OPTIONS_H
#define APR_CLI_PROGRAM_OPTIONS_H

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include <unistd.h>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace cli {

struct Metric_spec
{
  enum Kind { ISOTROPIC, UNIFORM, FILE, CURVATURE, DENSITY, SIX_D };
  Kind kind = CURVATURE;
  std::string text = "curvature";  // as given
  std::string argument;            // the part after "uniform:", "file:"
  double max_stretch = 10.0;       // curvature[:max_stretch=R]
  double six_d_scale = 0.0;        // 6d:S
};

struct Options
{
  std::string input;               // empty: the built-in default
  std::string output;
  std::size_t vertices = 8000;
  Metric_spec metric;
  unsigned int iterations = 100;
  unsigned int seed = 0;
  int threads = 0;
  std::string report, svg, histogram;
  bool quiet = false;
  bool show_progress = false;
  double kernel_width_factor = 0.3;
  std::string force = "eq21";
  bool post_pass = true;
  unsigned int smoothing = 0;
};

struct Usage_error : std::runtime_error
{
  explicit Usage_error(const std::string& w) : std::runtime_error(w) {}
};

inline double parse_positive(const std::string& s, const std::string& what)
{
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(s.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0.0))
    throw Usage_error(what + " must be a positive number, got '" + s + "'");
  return v;
}

inline Metric_spec parse_metric_spec(const std::string& s)
{
  Metric_spec m;
  m.text = s;
  auto starts = [&](const char* p) { return s.compare(0, std::string(p).size(), p) == 0; };
  if(s == "isotropic") m.kind = Metric_spec::ISOTROPIC;
  else if(s == "density") m.kind = Metric_spec::DENSITY;
  else if(s == "curvature") m.kind = Metric_spec::CURVATURE;
  else if(starts("curvature:"))
  {
    m.kind = Metric_spec::CURVATURE;
    const std::string rest = s.substr(10);
    if(rest.compare(0, 12, "max_stretch=") != 0)
      throw Usage_error("--metric curvature: expected 'curvature:max_stretch=R', got '" + s + "'");
    m.max_stretch = parse_positive(rest.substr(12), "--metric curvature:max_stretch");
    if(m.max_stretch < 1.0)
      throw Usage_error("--metric curvature:max_stretch must be at least 1, got '" + rest.substr(12) + "'");
  }
  else if(starts("uniform:")) { m.kind = Metric_spec::UNIFORM; m.argument = s.substr(8); }
  else if(starts("file:"))
  {
    m.kind = Metric_spec::FILE; m.argument = s.substr(5);
    if(m.argument.empty()) throw Usage_error("--metric file: needs a path, as in 'file:metric.txt'");
  }
  else if(starts("6d:")) { m.kind = Metric_spec::SIX_D; m.six_d_scale = parse_positive(s.substr(3), "--metric 6d:S"); }
  else
    throw Usage_error("unknown --metric '" + s + "' (expected isotropic, uniform:..., file:PATH, "
                      "curvature[:max_stretch=R], density or 6d:S)");
  return m;
}

inline const char* usage_examples()
{
  return "Examples:\n"
         "  anisotropic_remesh                      remesh the built-in ellipsoid (10,1,1), 8000 vertices\n"
         "  anisotropic_remesh bunny.off -n 5000 --metric curvature:max_stretch=6 -o out.ply --report r.json\n"
         "  anisotropic_remesh square.off --metric uniform:100,0,1 --svg square.svg\n"
         "  anisotropic_remesh head.obj --metric density -n 10000 --histogram angles.svg\n"
         "  anisotropic_remesh part.off --metric file:part_metric.txt --threads 1 --seed 3\n"
         "Exit codes: 0 success, 2 bad command line, 3 bad input, 4 no valid mesh produced.\n";
}

// Returns -1 to go on, or the exit code to return (0 after --help, 2 on an error).
inline int parse_command_line(int argc, char** argv, Options& opt)
{
  namespace po = boost::program_options;
  po::options_description desc("Usage: anisotropic_remesh [INPUT] [options]\n\n"
    "Particle-based anisotropic remeshing (Zhong et al. 2013) of a triangulated surface or\n"
    "planar domain (all z = 0) under a Riemannian metric, with a target vertex count.\n"
    "Without INPUT: the built-in ellipsoid (10,1,1) with its exact curvature metric.\n\nOptions");
  std::string metric = "curvature";
  desc.add_options()
    ("help,h", "print this help and exit")
    ("output,o", po::value<std::string>(&opt.output), "output mesh (.off .obj .ply .stl; .ply carries per-face G, G_area); "
                                                      "default: <input name>_remeshed.off")
    ("vertices,n", po::value<std::size_t>(&opt.vertices)->default_value(8000), "target number of output vertices")
    ("metric", po::value<std::string>(&metric)->default_value("curvature"),
     "isotropic | uniform:m00,m01,m02,m11,m12,m22 (planar: m00,m01,m11) | file:PATH | "
     "curvature[:max_stretch=R] (default R = 10) | density | 6d:S")
    ("iterations", po::value<unsigned int>(&opt.iterations)->default_value(100), "maximum number of optimizer iterations")
    ("seed", po::value<unsigned int>(&opt.seed)->default_value(0), "random seed of the initialization")
    ("threads", po::value<int>(&opt.threads)->default_value(0), "worker threads (0: all cores)")
    ("report", po::value<std::string>(&opt.report), "write the JSON report to this file")
    ("svg", po::value<std::string>(&opt.svg), "planar domains: SVG picture of the mesh colored by quality")
    ("histogram", po::value<std::string>(&opt.histogram), "SVG plot of the angle histogram")
    ("quiet", po::bool_switch(&opt.quiet), "no progress display and no summary")
    ("kernel-width-factor", po::value<double>(&opt.kernel_width_factor)->default_value(0.3),
     "c_sigma in sigma = c_sigma sqrt(embedded area / n) (Sec. 4.1)")
    ("force", po::value<std::string>(&opt.force)->default_value("eq21"),
     "eq21 (the paper's force), eq24 (ASPH) or eq25 (Sec. 3.3)")
    ("smoothing", po::value<unsigned int>(&opt.smoothing)->default_value(0),
     "guarded metric smoothing steps after the flips (higher minimal angles, less even areas)")
    ("no-post-pass", "skip the metric edge flips and smoothing after the dual");
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>(&opt.input));
  po::options_description all;
  all.add(desc).add(hidden);
  po::positional_options_description pos;
  pos.add("input", 1);
  try
  {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    if(vm.count("help"))
    {
      std::cout << desc << "\n" << usage_examples();
      return 0;
    }
    po::notify(vm);
    opt.metric = parse_metric_spec(metric);
    opt.post_pass = vm.count("no-post-pass") == 0;
    if(opt.vertices < 3)
      throw Usage_error("--vertices must be at least 3, got " + std::to_string(opt.vertices));
    if(opt.threads < 0)
      throw Usage_error("--threads must be 0 (all cores) or positive");
    if(!(opt.kernel_width_factor > 0.0) || !std::isfinite(opt.kernel_width_factor))
      throw Usage_error("--kernel-width-factor must be a positive number");
    if(opt.force != "eq21" && opt.force != "eq24" && opt.force != "eq25")
      throw Usage_error("--force must be eq21, eq24 or eq25, got '" + opt.force + "'");
  }
  catch(const po::error& e)
  {
    std::cerr << "anisotropic_remesh: error: " << e.what() << "\n(see anisotropic_remesh --help)" << std::endl;
    return 2;
  }
  catch(const Usage_error& e)
  {
    std::cerr << "anisotropic_remesh: error: " << e.what() << "\n(see anisotropic_remesh --help)" << std::endl;
    return 2;
  }
  if(opt.output.empty())
  {
    std::string stem = "ellipsoid";
    if(!opt.input.empty())
    {
      stem = opt.input.substr(opt.input.find_last_of("/\\") + 1);
      stem = stem.substr(0, stem.find_last_of('.'));
    }
    opt.output = stem + "_remeshed.off";
  }
  opt.show_progress = !opt.quiet && isatty(STDERR_FILENO);
  return -1;
}

} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_PROGRAM_OPTIONS_H
