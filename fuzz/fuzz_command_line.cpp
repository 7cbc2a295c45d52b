// libFuzzer target: the command-line parser of anisotropic_remesh (parse_command_line()
// of examples/Anisotropic_particle_remeshing/cli/program_options.h, Boost.Program_options)
// and the checks of `--metric uniform:...` that the program makes once the input is read
// (check_uniform_metric_count(), parse_uniform_metric_spec(), for a planar and for a
// surface input).
//
// The input is the command line, one argument per line ('\n'; argv[0] is added).  The
// parser must return 0 (--help), 2 (a bad command line) or -1 (go on) with options
// that the program can use as they are; the uniform tensor checks may only throw
// Usage_error or Bad_input_error.  Anything else is a finding.  No file is read or
// written: the parser only looks at the names.

#include "cli/program_options.h"

#include <CGAL/Anisotropic_particle_remeshing/errors.h>

#include "fuzz_common.h"

#include <cmath>
#include <string>
#include <vector>

namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace CLI = APR::cli;

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  apr_fuzz::silence_streams();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::string> args(1, "anisotropic_remesh");
  args.emplace_back();
  for(std::size_t i = 0; i < size; ++i)
  {
    if(data[i] == '\n') args.emplace_back();
    else args.back() += static_cast<char>(data[i]);
  }
  if(args.back().empty() && size > 0 && data[size - 1] == '\n')
    args.pop_back();                       // a final newline ends the last argument
  if(size == 0)
    args.pop_back();                       // no argument at all
  std::vector<char*> argv;
  for(std::string& a : args)
    argv.push_back(&a[0]);
  argv.push_back(nullptr);

  CLI::Options opt;
  const int code = CLI::parse_command_line(static_cast<int>(args.size()), argv.data(), opt);
  if(code != -1 && code != 0 && code != 2)
    apr_fuzz::fail("parse_command_line() returned " + std::to_string(code));
  if(code != -1)
    return 0;
  // accepted: what the program relies on
  if(opt.vertices < 3 || opt.threads < 0 || opt.threads > 1024 || opt.smoothing > 1000)
    apr_fuzz::fail("a count out of its documented range was accepted");
  if(!(opt.kernel_width_factor > 0.0) || !std::isfinite(opt.kernel_width_factor))
    apr_fuzz::fail("a kernel width factor that is not a positive number was accepted");
  if(!(opt.sharp_angle > 0.0 && opt.sharp_angle <= 180.0))
    apr_fuzz::fail("a sharp angle outside (0, 180] was accepted");
  if(opt.force != "eq21" && opt.force != "eq24" && opt.force != "eq25")
    apr_fuzz::fail("an unknown force was accepted");
  if(opt.output.empty() || !CLI::is_mesh_output_extension(std::filesystem::path(opt.output).extension().string()))
    apr_fuzz::fail("an output without a mesh extension was accepted: '" + opt.output + "'");
  if(opt.input.empty() && opt.report.empty())
    apr_fuzz::fail("the built-in input without a report");
  const CLI::Metric_spec& m = opt.metric;
  if(m.kind == CLI::Metric_spec::CURVATURE && !(m.max_stretch >= 1.0 && std::isfinite(m.max_stretch)))
    apr_fuzz::fail("a curvature stretch below 1 was accepted");
  if(m.kind == CLI::Metric_spec::SIX_D && !(m.six_d_scale > 0.0 && std::isfinite(m.six_d_scale)))
    apr_fuzz::fail("a 6D scale that is not a positive number was accepted");
  if(m.kind == CLI::Metric_spec::FILE && m.argument.empty())
    apr_fuzz::fail("file: without a path was accepted");
  if(m.kind == CLI::Metric_spec::UNIFORM)
  {
    if(m.uniform_values != 3 && m.uniform_values != 6)
      apr_fuzz::fail("uniform: with " + std::to_string(m.uniform_values) + " values was accepted");
    for(bool planar : {true, false})
    {
      try
      {
        CLI::check_uniform_metric_count(m, planar, "'input.off'");
        const Eigen::Matrix3d M = APR::parse_uniform_metric_spec(m.text, planar);
        if(!M.allFinite())
          apr_fuzz::fail("a non-finite uniform tensor was accepted");
      }
      catch(const CLI::Usage_error&) {}
      catch(const APR::Bad_input_error&) {}
    }
  }
  return 0;
}
