// Command line of anisotropic_remesh (FORMATS.md, section 2), parsed with
// Boost.Program_options.

#ifndef APR_CLI_PROGRAM_OPTIONS_H
#define APR_CLI_PROGRAM_OPTIONS_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>

#include <boost/program_options.hpp>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace cli {

struct Metric_spec
{
  enum Kind { ISOTROPIC, UNIFORM, FILE, ROOT, CURVATURE, DENSITY, SIX_D };
  Kind kind = CURVATURE;
  std::string text = "curvature";  // as given
  std::string argument;            // the part after "uniform:", "file:", "root:"
  std::size_t uniform_values = 0;  // uniform: how many values were given (3 or 6)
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
  double energy_tolerance = 0.0;   // stop on a stalled energy (0: off)
  unsigned int seed = 0;
  int threads = 0;
  std::string report, svg, histogram;
  std::string output_metric;       // the metric at the output vertices (.sol: for MMG)
  bool quiet = false;
  bool show_progress = false;
  double kernel_width_factor = 0.3;
  std::string force = "eq21";
  bool post_pass = true;
  unsigned int smoothing = 1;
  double sharp_angle = 60.0;       // dihedral angle of a sharp edge (180: none)
  bool features = true;            // borders and sharp edges as feature curves (--no-features: off)
  bool strict_features = false;    // fail rather than remesh without the features
  bool view_given = false;         // --view: the direction of the --svg picture
  std::array<double, 3> view{{0.0, 0.0, 0.0}};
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

// Parses a whole decimal integer (no sign, no blank) between `min` and `max`: a negative
// value is an error, not a huge unsigned one.
inline unsigned long long parse_integer(const std::string& s, const std::string& option,
                                        unsigned long long min, unsigned long long max,
                                        const std::string& expected)
{
  unsigned long long v = 0;
  const char* end = s.data() + s.size();
  const std::from_chars_result r = std::from_chars(s.data(), end, v);
  if(s.empty() || r.ptr != end || r.ec != std::errc() || v < min || v > max)
    throw Usage_error(option + " must be " + expected + ", got '" + s + "'");
  return v;
}

// The comma-separated fields of `values`, blanks removed ("" gives one empty field).
inline std::vector<std::string> comma_separated_fields(const std::string& values)
{
  std::vector<std::string> fields(1);
  for(char c : values)
  {
    if(c == ',') fields.emplace_back();
    else if(c != ' ' && c != '\t') fields.back() += c;
  }
  return fields;
}

// The syntax of `uniform:...`: 3 or 6 comma-separated finite numbers; returns how many.
// Whether that count suits the input (3 only for a planar domain) is checked once the
// input is read, by check_uniform_metric_count(), and whether the tensor is positive
// definite on it by parse_uniform_metric_spec().
inline std::size_t check_uniform_metric_syntax(const std::string& s, const std::string& values)
{
  const std::vector<std::string> fields = comma_separated_fields(values);
  if(fields.size() != 3 && fields.size() != 6)
    throw Usage_error("--metric '" + s + "': expected 6 comma-separated values m00,m01,m02,m11,m12,m22 "
                      "(or 3, m00,m01,m11, for a planar domain), got " + std::to_string(fields.size()));
  double v;
  for(std::size_t i = 0; i < fields.size(); ++i)
    if(!internal::parse_finite_number(fields[i], v))
      throw Usage_error("--metric '" + s + "': value " + std::to_string(i + 1) + " is not a finite number: '"
                        + fields[i] + "'");
  return fields.size();
}

// `uniform:` with 3 values (m00,m01,m11) is for a planar domain only: on a surface it
// is a bad command line (too few values), found once the input is read.  `input_name`
// names the input in the message.
inline void check_uniform_metric_count(const Metric_spec& m, bool planar, const std::string& input_name)
{
  if(m.kind == Metric_spec::UNIFORM && m.uniform_values == 3 && !planar)
    throw Usage_error("--metric '" + m.text + "': too few values, expected 6 comma-separated values "
                      "m00,m01,m02,m11,m12,m22 for the surface " + input_name
                      + " (3 values, m00,m01,m11, are for a planar domain, all z = 0)");
}

// `--view x,y,z`: three comma-separated finite numbers, not all zero.
inline std::array<double, 3> parse_view_direction(const std::string& s)
{
  const std::vector<std::string> fields = comma_separated_fields(s);
  std::array<double, 3> d{{0.0, 0.0, 0.0}};
  if(fields.size() != 3)
    throw Usage_error("--view must be three comma-separated numbers x,y,z, got '" + s + "'");
  for(std::size_t i = 0; i < 3; ++i)
    if(!internal::parse_finite_number(fields[i], d[i]))
      throw Usage_error("--view '" + s + "': value " + std::to_string(i + 1) + " is not a finite number: '"
                        + fields[i] + "'");
  if(d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0)
    throw Usage_error("--view '" + s + "': the direction must not be the zero vector");
  return d;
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
  else if(starts("uniform:"))
  {
    m.kind = Metric_spec::UNIFORM; m.argument = s.substr(8);
    m.uniform_values = check_uniform_metric_syntax(s, m.argument);
  }
  else if(starts("file:"))
  {
    m.kind = Metric_spec::FILE; m.argument = s.substr(5);
    if(m.argument.empty()) throw Usage_error("--metric file: needs a path, as in 'file:metric.txt'");
  }
  else if(starts("root:"))
  {
    m.kind = Metric_spec::ROOT; m.argument = s.substr(5);
    if(m.argument.empty()) throw Usage_error("--metric root: needs a path, as in 'root:metric_root.txt'");
  }
  else if(starts("6d:")) { m.kind = Metric_spec::SIX_D; m.six_d_scale = parse_positive(s.substr(3), "--metric 6d:S"); }
  else
    throw Usage_error("unknown --metric '" + s + "' (expected isotropic, uniform:..., file:PATH, "
                      "root:PATH, curvature[:max_stretch=R], density or 6d:S)");
  return m;
}

// The mesh formats CGAL::IO::write_polygon_mesh() writes, by extension (any letter case).
inline bool is_mesh_output_extension(std::string ext)
{
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".ts" || ext == ".mesh";
}

// `path` with its extension replaced by `ext`
inline std::string with_extension(const std::string& path, const std::string& ext)
{
  return std::filesystem::path(path).replace_extension(ext).string();
}

// The end of --help: the metrics, examples and exit codes.
inline const char* usage_examples()
{
  return "Metrics (--metric):\n"
         "  isotropic                  the Euclidean metric\n"
         "  uniform:m00,m01,m02,m11,m12,m22\n"
         "                             one tensor everywhere (planar: uniform:m00,m01,m11)\n"
         "  file:PATH                  one tensor per input vertex, a line each:\n"
         "                             m00 m01 m02 m11 m12 m22 (planar: m00 m01 m11);\n"
         "                             PATH.sol: a Medit solution (MMG's metric input),\n"
         "                             SolAtVertices of type 3 (tensor) or 1 (size h: I/h^2)\n"
         "  root:PATH                  one root Q of M = Q^T Q per input vertex, row by row:\n"
         "                             q00 q01 q02 q10 q11 q12 q20 q21 q22 (planar: q00 q01\n"
         "                             q10 q11), e.g. a designed Q = S R (Sec. 2.1); the force\n"
         "                             uses Q instead of Q' = sqrt(M) (Figs. 7, 8)\n"
         "  curvature[:max_stretch=R]  Eq. 30 from the principal curvatures, stretch\n"
         "                             clamped to R (default 10)\n"
         "  density                    isotropic, graded by the curvature (Eq. 3)\n"
         "  6d:S                       6D curvature-adaptive embedding [x, S n] (Sec. 4.4),\n"
         "                             S a length (e.g. 0.02 to 0.1 times the bounding-box\n"
         "                             diagonal); quality is measured in 6D\n"
         "\n"
         "Examples:\n"
         "  anisotropic_remesh                      remesh the built-in ellipsoid (10,1,1), 8000 vertices,\n"
         "                                          into ellipsoid_remeshed.off and ellipsoid_remeshed.json\n"
         "  anisotropic_remesh bunny.off -n 5000 --metric curvature:max_stretch=6 -o out.ply --report r.json\n"
         "  anisotropic_remesh square.off --metric uniform:100,0,1 --svg square.svg\n"
         "  anisotropic_remesh fandisk.off -n 3000 --svg fandisk.svg --view -1,1,1\n"
         "                                          its borders and creases above 60 degrees kept\n"
         "  anisotropic_remesh fandisk.off -n 3000 --no-features   the paper's method, creases rounded off\n"
         "  anisotropic_remesh head.obj --metric density -n 10000 --histogram angles.svg\n"
         "  anisotropic_remesh part.off --metric file:part_metric.txt --threads 1 --seed 3\n"
         "  anisotropic_remesh fandisk.off --metric 6d:0.03 -n 4000\n"
         "  anisotropic_remesh part.mesh --metric file:part.sol -o out.mesh --output-metric out.sol\n"
         "                                          Medit in and out: mmgs -in out.mesh -sol out.sol\n"
         "\n"
         "Exit codes: 0 success, 2 bad command line, 3 bad input (unreadable, invalid or unsupported\n"
         "mesh, bad metric file, impossible request, unwritable output), 4 no valid mesh produced.\n";
}

// Prints a command-line error on one line of stderr; returns the exit code 2.
inline int usage_error(const std::string& what)
{
  std::cerr << "anisotropic_remesh: error: " << what << " (see anisotropic_remesh --help)" << std::endl;
  return 2;
}

// Returns -1 to go on, or the exit code to return (0 after --help, 2 on an error).
inline int parse_command_line(int argc, char** argv, Options& opt)
{
  namespace po = boost::program_options;
  po::options_description desc("Usage: anisotropic_remesh [INPUT] [options]\n\n"
    "Particle-based anisotropic remeshing (Zhong et al. 2013) of a triangulated surface or\n"
    "planar domain (all z = 0) under a Riemannian metric, with a target vertex count.\n"
    "INPUT: .off .obj .ply .stl .ts .mesh (Medit); polygons are triangulated (with a warning).\n"
    "Without INPUT: the built-in ellipsoid (10,1,1) with its exact curvature metric, and the\n"
    "report is written next to the output mesh unless --report is given.\n\nOptions");
  std::string metric = "curvature", vertices = "8000", iterations = "100", seed = "0", threads = "0",
              smoothing = "1", view;
  desc.add_options()
    ("help,h", "print this help and exit")
    ("output,o", po::value<std::string>(&opt.output), "output mesh, format by extension (.off .obj .ply .stl .ts .mesh; "
                                                      ".ply carries per-face G, G_area and a color); "
                                                      "default: <input name>_remeshed.off")
    ("vertices,n", po::value<std::string>(&vertices)->default_value(vertices), "target number of output vertices")
    ("metric", po::value<std::string>(&metric)->default_value("curvature"), "the metric: see Metrics below")
    ("iterations", po::value<std::string>(&iterations)->default_value(iterations), "maximum number of optimizer iterations")
    ("energy-tolerance", po::value<double>(&opt.energy_tolerance)->default_value(0.0, "0"),
     "stop early when the lowest energy fell by at most this fraction over the last 10 iterations "
     "(stop_reason \"energy\"; 0: off, run to --iterations)")
    ("seed", po::value<std::string>(&seed)->default_value(seed), "random seed of the initialization")
    ("threads", po::value<std::string>(&threads)->default_value(threads), "worker threads (0: all cores)")
    ("report", po::value<std::string>(&opt.report), "write the JSON report to this file")
    ("svg", po::value<std::string>(&opt.svg), "SVG picture of the mesh colored by quality, with a legend: a planar "
     "domain seen from above, a surface in an orthographic view (back faces culled, flat shaded)")
    ("view", po::value<std::string>(&view), "with --svg: the direction X,Y,Z the mesh is seen from (also "
     "for a planar domain), as --view -1,1,1; default: of the 26 directions of the axes and diagonals, the one "
     "that shows the most front-facing area")
    ("histogram", po::value<std::string>(&opt.histogram), "SVG plot of the angle histogram")
    ("output-metric", po::value<std::string>(&opt.output_metric),
     "the metric at the output vertices, in the output's vertex order: a tensor file (as file:PATH "
     "reads), or with the extension .sol a Medit solution for MMG (full rank, scaled so that the "
     "output's edges have unit length in it)")
    ("quiet", po::bool_switch(&opt.quiet), "no progress display, no warnings and no summary")
    ("kernel-width-factor", po::value<double>(&opt.kernel_width_factor)->default_value(0.3, "0.3"),
     "c_sigma in sigma = c_sigma sqrt(embedded area / n) (Sec. 4.1)")
    ("force", po::value<std::string>(&opt.force)->default_value("eq21"),
     "eq21 (the paper's force), eq24 (ASPH) or eq25 (Sec. 3.3)")
    ("smoothing", po::value<std::string>(&smoothing)->default_value(smoothing),
     "guarded metric smoothing steps after the flips (higher G and angles, slightly less even areas)")
    ("no-post-pass", "skip the metric edge flips and smoothing after the dual")
    ("sharp-angle", po::value<double>(&opt.sharp_angle)->default_value(60.0, "60"),
     "edges whose dihedral angle exceeds this many degrees are feature curves besides the borders "
     "(180: borders only)")
    ("features", "borders and the edges of --sharp-angle are feature curves: sampled by 1D particle "
     "systems, kept by the mesh (the default)")
    ("no-features", "the paper's method: particles projected onto the surface, borders and creases not "
     "kept; the edges of --sharp-angle then only measure the report's conformity (to compare)")
    ("strict-features", "with features: fail (exit 4) when the mesh cannot keep them, instead of "
     "remeshing without them (with a warning, and the reason in the report's features.dropped)");
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>(&opt.input));
  po::options_description all;
  all.add(desc).add(hidden);
  po::positional_options_description pos;
  pos.add("input", 1);
  // Boost.Program_options (1.74) writes its error messages by replacing placeholders such
  // as %canonical_option% or %value% in a template by the option's name and value, in a
  // loop that never ends when the replacement contains the placeholder itself: the
  // program hung on `--%canonical_option%` or `--kernel-width-factor %value%` (found by
  // fuzz/fuzz_command_line).  So the parser sees each '%' as a byte that no argument
  // contains, which is turned back into '%' in the values and in the messages.
  std::vector<std::string> args(argv, argv + argc);
  char percent = 0;    // what '%' is while Boost parses; 0: no argument has a '%'
  for(const std::string& a : args)
    if(a.find('%') != std::string::npos)
      percent = 1;
  if(percent != 0)
  {
    for(percent = 1; percent < 32; ++percent)
    {
      bool used = false;
      for(const std::string& a : args)
        used = used || a.find(percent) != std::string::npos;
      if(!used) break;
    }
    if(percent == 32)
      return usage_error("the arguments hold '%' and every control character");
    for(std::string& a : args)
      for(char& c : a)
        if(c == '%') c = percent;
  }
  auto restore = [percent](std::string s) {
    if(percent != 0)
      for(char& c : s)
        if(c == percent) c = '%';
    return s;
  };
  std::vector<const char*> parsed_argv;
  for(const std::string& a : args)
    parsed_argv.push_back(a.c_str());
  try
  {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, parsed_argv.data()).options(all).positional(pos).run(), vm);
    if(vm.count("help"))
    {
      std::cout << desc << "\n" << usage_examples();
      return 0;
    }
    po::notify(vm);
    for(std::string* s : {&opt.input, &opt.output, &opt.report, &opt.svg, &opt.histogram, &opt.output_metric,
                          &opt.force, &metric, &vertices, &iterations, &seed, &threads, &smoothing, &view})
      *s = restore(*s);
    const unsigned long long uint_max = std::numeric_limits<unsigned int>::max();
    opt.vertices = std::size_t(parse_integer(vertices, "--vertices", 3, std::numeric_limits<std::size_t>::max(),
                                             "an integer of at least 3"));
    opt.iterations = static_cast<unsigned int>(parse_integer(iterations, "--iterations", 0, uint_max,
                                                             "a non-negative integer"));
    opt.seed = static_cast<unsigned int>(parse_integer(seed, "--seed", 0, uint_max,
                                                       "an integer between 0 and " + std::to_string(uint_max)));
    opt.threads = static_cast<int>(parse_integer(threads, "--threads", 0, 1024,
                                                 "0 (all cores) or a number of threads up to 1024"));
    opt.smoothing = static_cast<unsigned int>(parse_integer(smoothing, "--smoothing", 0, 1000,
                                                            "an integer between 0 and 1000"));
    opt.metric = parse_metric_spec(metric);
    if(vm.count("view"))
    {
      opt.view = parse_view_direction(view);
      opt.view_given = true;
      if(!vm.count("svg"))
        throw Usage_error("--view sets the direction of the --svg picture: give --svg FILE too");
    }
    opt.post_pass = vm.count("no-post-pass") == 0;
    opt.features = true;
    if(vm.count("no-features"))
    {
      if(vm.count("features")) throw Usage_error("--features and --no-features exclude each other");
      opt.features = false;
    }
    opt.strict_features = vm.count("strict-features") > 0;
    if(opt.strict_features && !opt.features)
      throw Usage_error("--strict-features needs features: drop --no-features");
    if(!(opt.sharp_angle > 0.0 && opt.sharp_angle <= 180.0))
      throw Usage_error("--sharp-angle must be a number of degrees in (0, 180]");
    if(!(opt.kernel_width_factor > 0.0) || !std::isfinite(opt.kernel_width_factor))
      throw Usage_error("--kernel-width-factor must be a positive number");
    if(!(opt.energy_tolerance >= 0.0) || !std::isfinite(opt.energy_tolerance))
      throw Usage_error("--energy-tolerance must be a non-negative number");
    if(opt.force != "eq21" && opt.force != "eq24" && opt.force != "eq25")
      throw Usage_error("--force must be eq21, eq24 or eq25, got '" + opt.force + "'");
    if(vm.count("input") && opt.input.empty())
      throw Usage_error("the input file name is empty");
    for(const char* o : {"output", "report", "svg", "histogram", "output-metric"})
      if(vm.count(o) && vm[o].as<std::string>().empty())
        throw Usage_error(std::string("--") + o + " needs a file name");
  }
  catch(const po::error& e)
  {
    return usage_error(restore(e.what()));
  }
  catch(const Usage_error& e)
  {
    return usage_error(e.what());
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
  const std::string ext = std::filesystem::path(opt.output).extension().string();
  if(!is_mesh_output_extension(ext))
    return usage_error("--output '" + opt.output + "': " + (ext.empty() ? std::string("no extension")
                       : "unknown mesh format '" + ext + "'") + " (use .off, .obj, .ply, .stl, .ts or .mesh)");
  if(opt.input.empty() && opt.report.empty()) // the main job says what it did
    opt.report = with_extension(opt.output, ".json");
  // two outputs under one name: the later rename would silently replace the former
  const std::vector<std::pair<const char*, std::string> > outputs = {
    {"--output", opt.output}, {"--report", opt.report}, {"--svg", opt.svg}, {"--histogram", opt.histogram},
    {"--output-metric", opt.output_metric}};
  for(std::size_t i = 0; i < outputs.size(); ++i)
    for(std::size_t j = i + 1; j < outputs.size(); ++j)
      if(!outputs[i].second.empty() && !outputs[j].second.empty()
         && std::filesystem::absolute(outputs[i].second).lexically_normal()
              == std::filesystem::absolute(outputs[j].second).lexically_normal())
        return usage_error(std::string(outputs[i].first) + " and " + outputs[j].first + " name the same file '"
                           + outputs[j].second + "'");
  opt.show_progress = !opt.quiet && isatty(STDERR_FILENO);
  return -1;
}

} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_PROGRAM_OPTIONS_H
