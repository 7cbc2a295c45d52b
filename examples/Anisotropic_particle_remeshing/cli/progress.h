// Progress display of anisotropic_remesh: one line on stderr, redrawn, on a terminal only.

#ifndef APR_CLI_PROGRESS_H
#define APR_CLI_PROGRESS_H

#include <CGAL/Anisotropic_particle_remesher.h>

#include "program_options.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace cli {

// The progress line: the current stage and the elapsed time, and during the
// optimization the iteration, energy, gradient norm and an estimate of the remaining
// time (at the current pace, if every iteration allowed is run).  Disabled (no output
// at all) unless stderr is a terminal and --quiet is not given.
class Progress_visitor
{
public:
  Progress_visitor(bool enabled, unsigned int max_iterations, std::chrono::steady_clock::time_point start)
    : m_enabled(enabled), m_max(max_iterations), m_start(start) {}
  Progress_visitor(const Progress_visitor&) = delete;
  Progress_visitor& operator=(const Progress_visitor&) = delete;
  // ends the line, so that an error message after an exception starts on its own line
  ~Progress_visitor() { finish(); }

  bool on_iteration(const Iteration_info& info)
  {
    if(!m_enabled) return true;
    const double per_iteration = info.iteration > 0 ? info.elapsed / double(info.iteration) : 0.0;
    const double remaining = per_iteration * double(m_max - std::min<unsigned int>(m_max, info.iteration));
    char line[256];
    std::snprintf(line, sizeof(line), "[optimize] iteration %4d/%u  energy %.6e  |gradient| %.3e  "
                  "elapsed %.1f s  remaining <= %.1f s", info.iteration, m_max, info.energy,
                  info.gradient_norm, elapsed(), remaining);
    show(line);
    return true;
  }

  // starts a stage ("load", "metric", "initialize", "optimize", "extract", "quality", "write")
  void stage(const char* name)
  {
    if(!m_enabled) return;
    char line[128];
    std::snprintf(line, sizeof(line), "[%s] elapsed %.1f s", name, elapsed());
    show(line);
  }

  // ends the line (after the last stage, or before a warning)
  void finish()
  {
    if(m_enabled && m_width > 0) std::fputc('\n', stderr);
    std::fflush(stderr);
    m_width = 0;
  }

private:
  double elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }

  // redraws the line, blanking what is left of a longer previous one
  void show(const char* line)
  {
    const int width = int(std::strlen(line));
    std::fprintf(stderr, "\r%s%*s", line, std::max(0, m_width - width), "");
    std::fflush(stderr);
    m_width = width;
  }

  bool m_enabled;
  unsigned int m_max;
  std::chrono::steady_clock::time_point m_start;
  int m_width = 0;
};

// optimize() with the force selected on the command line
template <typename Remesher>
Optimization_result optimize(Remesher& r, const Options& opt, Progress_visitor& progress)
{
  auto np = parameters::visitor(std::ref(progress),
              parameters::energy_tolerance(opt.energy_tolerance,
                parameters::number_of_threads(opt.threads, CGAL::parameters::number_of_iterations(opt.iterations))));
  if(opt.force == "eq24") return r.optimize(parameters::force_policy(ASPH_force(), np));
  if(opt.force == "eq25") return r.optimize(parameters::force_policy(Unscaled_force(), np));
  return r.optimize(np);
}

} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_PROGRESS_H
