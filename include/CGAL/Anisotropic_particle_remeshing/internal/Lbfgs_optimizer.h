// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LBFGS_OPTIMIZER_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LBFGS_OPTIMIZER_H

#include <CGAL/Anisotropic_particle_remeshing/Optimization_result.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

namespace internal {

struct Lbfgs_settings
{
  int max_iterations = 100;
  int history = 7;                      // L-BFGS memory m
  double gradient_tolerance = 1e-7;     // on sigma * max_i |g_i|, relative to its initial value
  double displacement_tolerance = 1e-5; // on the largest move, in units of sigma
  double first_step = 0.3;              // largest move of a steepest-descent step, units of sigma
  double max_step = 1.0;                // largest move of any step, units of sigma
  int max_line_search = 12;             // trials of a steepest-descent step
  // Trials of a quasi-Newton step before the memory is reset.  Eq. 21 is not the
  // gradient of Eq. 12: late in the run the curvature pairs of the force mislead the
  // L-BFGS model and a direction that fails twice is better replaced (by steepest
  // descent) than refined.  Measured on the cyclide of the benchmark, 50 iterations:
  // 65 instead of 106 evaluations, and a better mesh (G_avg 0.905 instead of 0.896).
  int max_line_search_quasi_newton = 2;
  double armijo = 1e-4;
  int nonmonotone_window = 5;           // energies the non-monotone test compares with
  // Stop when the lowest energy reached has fallen by at most `energy_tolerance` times
  // its value over the last `energy_window` iterations (0 disables the test).  The
  // non-monotone line search lets the energy bump up and down once the particles are
  // near the equilibrium of the force, so the test takes the best energy so far, not the
  // last one: it fires when the run has stalled, not at a bump.
  double energy_tolerance = 0.0;
  int energy_window = 10;
};

// ---- small vector helpers (sequential sums: results independent of threads) ----
inline double dot(const std::vector<Vector3>& a, const std::vector<Vector3>& b)
{
  double s = 0.0;
  for(std::size_t i = 0; i < a.size(); ++i) s += a[i].dot(b[i]);
  return s;
}
inline double norm(const std::vector<Vector3>& a) { return std::sqrt(dot(a, a)); }
inline double max_norm(const std::vector<Vector3>& a)
{
  double m = 0.0;
  for(const Vector3& v : a) m = std::max(m, v.squaredNorm());
  return std::sqrt(m);
}

// two-loop recursion: d = -H g
template <typename Memory>
void direction(const Memory& memory, const std::vector<Vector3>& g, std::vector<Vector3>& d)
{
  const std::size_t n = g.size();
  d.resize(n);
  for(std::size_t i = 0; i < n; ++i) d[i] = -g[i];
  if(memory.empty()) return;
  std::vector<double> a(memory.size());
  for(std::size_t k = memory.size(); k-- > 0; )
  {
    a[k] = memory[k].rho * dot(memory[k].s, d);
    for(std::size_t i = 0; i < n; ++i) d[i] -= a[k] * memory[k].y[i];
  }
  const auto& last = memory.back();
  const double gamma = 1.0 / (last.rho * dot(last.y, last.y));
  for(std::size_t i = 0; i < n; ++i) d[i] *= gamma;
  for(std::size_t k = 0; k < memory.size(); ++k)
  {
    const double b = memory[k].rho * dot(memory[k].y, d);
    for(std::size_t i = 0; i < n; ++i) d[i] += (a[k] - b) * memory[k].s[i];
  }
}

// L-BFGS (Liu and Nocedal 1989) over the particles, with every iterate projected onto
// the surface.  Written by hand because no installed library (Eigen has none; CGAL's
// and Boost's optimizers do not take a projection) lets each trial point be
// re-projected onto the surface and the step be taken in per-particle embedding
// coordinates.  Since the force of Eq. 21 is not the exact gradient of Eq. 12 when the
// metric varies, every direction is checked for descent and the memory is reset when
// it is not, or when the backtracking line search fails.  The line search is the
// non-monotone one of Grippo, Lampariello and Lucidi (1986): a step is accepted when
// the energy falls below the largest of the last few accepted energies by the Armijo
// term.  Near the equilibrium of the force the energy is then allowed small bumps
// instead of forcing ever shorter steps (the force and the energy's gradient disagree
// there), while every accepted energy stays below the one `window` iterations before:
// the run never diverges.  Measured on the ellipsoid (10,1,1), 8,000 particles, 100
// iterations: 163 instead of 250 evaluations, and a lower final energy.
template <typename System, typename State, typename Visitor>
Optimization_result lbfgs_optimize(System& sys, State& st, const Lbfgs_settings& s, Visitor& visitor)
{
  typedef std::chrono::steady_clock Clock;
  const Clock::time_point t0 = Clock::now();
  const double sigma = sys.settings().sigma;
  const std::size_t n = st.size();
  Optimization_result res;

  std::vector<Vector3> g, g_trial, d(n);
  double E = sys.evaluate(st, g);
  res.evaluations = 1;
  res.energy_initial = E;
  res.gradient_norm_initial = norm(g);
  const double g_scale = max_norm(g) * sigma;

  struct Pair { std::vector<Vector3> s, y; double rho; };
  std::deque<Pair> memory;
  State trial;
  int failures = 0;
  std::deque<double> recent;
  res.stop_reason = "iterations";
  std::vector<double> best(1, E);   // best[k]: the lowest energy after k iterations

  for(int k = 1; k <= s.max_iterations; ++k)
  {
    Iteration_info info;
    info.iteration = k;
    bool steepest = memory.empty();
    direction(memory, g, d);
    double slope = dot(g, d);
    if(!(slope < 0.0))
    {
      // not a descent direction for the force: restart from steepest descent
      memory.clear(); steepest = true; info.restarted = true; ++res.restarts;
      direction(memory, g, d);
      slope = dot(g, d);
    }

    double E_trial = E;
    double alpha = 0.0;
    double E_ref = E;
    for(double e : recent) E_ref = std::max(E_ref, e);
    bool accepted = false;
    for(int attempt = 0; attempt < 2 && !accepted; ++attempt)
    {
      const double dmax = sys.max_metric_norm(st, d);
      if(!(dmax > 0.0)) break;
      alpha = std::min(steepest ? s.first_step * sigma / dmax : 1.0, s.max_step * sigma / dmax);
      const int trials = steepest ? s.max_line_search : std::min(s.max_line_search, s.max_line_search_quasi_newton);
      for(int ls = 0; ls < trials; ++ls)
      {
        sys.move(st, d, alpha, trial);
        E_trial = sys.evaluate(trial, g_trial);
        ++res.evaluations; ++info.evaluations;
#ifdef CGAL_ANISOTROPIC_PARTICLE_REMESHING_VERBOSE
        std::fprintf(stderr, "k=%d ls=%d alpha=%g E=%.10g E_trial=%.10g slope=%g steepest=%d\n",
                     k, ls, alpha, E, E_trial, slope, int(steepest));
#endif
        // non-monotone sufficient decrease (GLL)
        if(E_trial <= E_ref + s.armijo * alpha * slope) { accepted = true; break; }
        // quadratic interpolation of the energy along the step, safeguarded
        const double denom = 2.0 * (E_trial - E - slope * alpha);
        double a = denom > 0.0 ? -slope * alpha * alpha / denom : 0.5 * alpha;
        alpha = std::min(0.5 * alpha, std::max(0.1 * alpha, a));
      }
      if(!accepted && !steepest)
      {
        memory.clear(); steepest = true; info.restarted = true; ++res.restarts;
        direction(memory, g, d);
        slope = dot(g, d);
      }
      else break;
    }
    if(!accepted)
    {
      ++failures;
      memory.clear();
      if(failures >= 2) { res.stop_reason = "line_search"; res.converged = true; break; }
      continue;
    }
    failures = 0;

    // curvature pair in step coordinates (embedding coordinates for Eq. 21)
    Pair p;
    if(int(memory.size()) >= s.history)
    {
      // reuse the storage of the oldest pair, which this one replaces
      p = std::move(memory.front());
      memory.pop_front();
    }
    p.s.resize(n); p.y.resize(n);
    double max_move2 = 0.0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vector3 dx = trial.x[i] - st.x[i];
      p.s[i] = System::step_coordinates(st, i, dx);
      p.y[i] = g_trial[i] - g[i];
      max_move2 = std::max(max_move2, p.s[i].squaredNorm());
    }
    const double sy = dot(p.s, p.y);
    if(sy > 1e-12 * std::sqrt(dot(p.s, p.s) * dot(p.y, p.y)))
    {
      p.rho = 1.0 / sy;
      memory.push_back(std::move(p));
    }

    std::swap(st, trial);
    g.swap(g_trial);
    E = E_trial;
    recent.push_back(E);
    if(int(recent.size()) > s.nonmonotone_window) recent.pop_front();

    info.energy = E;
    info.gradient_norm = norm(g);
    info.max_displacement = std::sqrt(max_move2) / sigma;
    info.step = alpha;
    info.elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    info.positions = &st.x;
    res.iterations = k;
    if(!visitor.on_iteration(info)) { res.stop_reason = "visitor"; break; }
    if(max_norm(g) * sigma <= s.gradient_tolerance * g_scale) { res.stop_reason = "gradient"; res.converged = true; break; }
    if(info.max_displacement <= s.displacement_tolerance) { res.stop_reason = "displacement"; res.converged = true; break; }
    // one entry per accepted iteration (a failed one does not reach here)
    best.push_back(std::min(best.back(), E));
    if(s.energy_tolerance > 0.0 && s.energy_window > 0 && best.size() > std::size_t(s.energy_window))
    {
      const double b = best.back(), b_before = best[best.size() - 1 - std::size_t(s.energy_window)];
      if(b_before - b <= s.energy_tolerance * std::abs(b)) { res.stop_reason = "energy"; res.converged = true; break; }
    }
  }
  res.energy_final = E;
  res.gradient_norm_final = norm(g);
  res.neighbor_rebuilds = sys.neighbors().number_of_builds();
  if(n > 0)
  {
    res.candidates_per_particle = 2.0 * double(sys.neighbors().number_of_pairs()) / double(n);
    res.neighbors_per_particle = 2.0 * double(sys.number_of_interacting_pairs()) / double(n);
  }
  res.time = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LBFGS_OPTIMIZER_H
