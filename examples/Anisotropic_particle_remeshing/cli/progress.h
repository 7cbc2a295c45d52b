// Progress display of anisotropic_remesh: one line on stderr, redrawn, on a terminal only.

#ifndef APR_CLI_PROGRESS_H
#define APR_CLI_PROGRESS_H

#include <CGAL/Anisotropic_particle_remesher.h>

#include "program_options.h"

#include <chrono>
#include <cstdio>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace cli {

class Progress_visitor
{
public:
  Progress_visitor(bool enabled, unsigned int max_iterations, std::chrono::steady_clock::time_point start)
    : m_enabled(enabled), m_max(max_iterations), m_start(start) {}

  bool on_iteration(const Iteration_info& info)
  {
    if(!m_enabled) return true;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const double per_iteration = info.elapsed / double(info.iteration);
    const double remaining = per_iteration * double(m_max - std::min<unsigned int>(m_max, info.iteration));
    std::fprintf(stderr, "\r[optimize] iteration %4d/%u  energy %.6e  |gradient| %.3e  elapsed %.1f s  remaining <= %.1f s   ",
                 info.iteration, m_max, info.energy, info.gradient_norm, elapsed, remaining);
    std::fflush(stderr);
    m_dirty = true;
    return true;
  }

  void stage(const char* name)
  {
    if(!m_enabled) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    std::fprintf(stderr, "\r[%s] elapsed %.1f s%60s\n", name, elapsed, "");
    m_dirty = false;
  }

  void finish()
  {
    if(m_enabled && m_dirty) std::fputc('\n', stderr);
    m_dirty = false;
  }

private:
  bool m_enabled;
  unsigned int m_max;
  std::chrono::steady_clock::time_point m_start;
  bool m_dirty = false;
};

// optimize() with the force selected on the command line
template <typename Remesher>
Optimization_result optimize(Remesher& r, const Options& opt, Progress_visitor& progress)
{
  auto np = parameters::visitor(std::ref(progress),
              parameters::number_of_threads(opt.threads, CGAL::parameters::number_of_iterations(opt.iterations)));
  if(opt.force == "eq24") return r.optimize(parameters::force_policy(ASPH_force(), np));
  if(opt.force == "eq25") return r.optimize(parameters::force_policy(Unscaled_force(), np));
  return r.optimize(np);
}

} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_PROGRESS_H
