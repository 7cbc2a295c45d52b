// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_OPTIMIZATION_RESULT_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_OPTIMIZATION_RESULT_H

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/*!
\ingroup PkgAnisotropicParticleRemeshingRef

What the optimizer reports after each iteration to the `on_iteration()` member of the
visitor (see `Default_visitor` and the named parameter `visitor` of
`CGAL::Anisotropic_particle_remesher::optimize()`).

\code
#include <CGAL/Anisotropic_particle_remesher.h>
\endcode
*/
struct Iteration_info
{
  /// 1-based iteration number (the relaxation runs after the separation of coincident
  /// particles count from 1 again)
  int iteration = 0;
  /// energy of Eq.\ 13 after the iteration
  double energy = 0.0;
  /// Euclidean norm of the vector of all tangent forces (Eq.\ 22, projected by Eq.\ 27)
  double gradient_norm = 0.0;
  /// largest particle move of the iteration, in units of the kernel width \f$ \sigma \f$
  /// (measured in the particle's embedding coordinates for Eq.\ 21)
  double max_displacement = 0.0;
  /// the accepted step length along the search direction (1 for an unshortened L-BFGS
  /// step; backtracked, capped and steepest-descent steps differ)
  double step = 0.0;
  /// energy and force evaluations in this iteration
  int evaluations = 0;
  /// whether the L-BFGS memory was reset in this iteration (a direction that was not a
  /// descent direction, or a failed line search)
  bool restarted = false;
  /// seconds since the optimization run started
  double elapsed = 0.0;
  /// the particle positions after the iteration, in particle order; valid during the
  /// call of `on_iteration()` only
  const std::vector<Eigen::Vector3d>* positions = nullptr;
};

/*!
\ingroup PkgAnisotropicParticleRemeshingRef

The outcome of `CGAL::Anisotropic_particle_remesher::optimize()`, also returned by
`CGAL::Anisotropic_particle_remesher::last_optimization()`.

\code
#include <CGAL/Anisotropic_particle_remesher.h>
\endcode
*/
struct Optimization_result
{
  /// number of iterations of the main run plus those of the relaxation runs
  int iterations = 0;
  /// energy of Eq.\ 13 before the first iteration
  double energy_initial = 0.0;
  /// energy of Eq.\ 13 at the end
  double energy_final = 0.0;
  /// Euclidean norm of the vector of all tangent forces before the first iteration
  double gradient_norm_initial = 0.0;
  /// the same at the end
  double gradient_norm_final = 0.0;
  /// whether the main run ended on a tolerance, or on two line searches in a row that
  /// found no decrease (the particles are then at an equilibrium of the force up to
  /// rounding); `false` when the iteration cap or the visitor ended it
  bool converged = false;
  /// why the main run stopped: `"gradient"`, `"displacement"`, `"energy"` (the tolerances),
  /// `"iterations"` (the cap), `"line_search"` or `"visitor"`
  std::string stop_reason;
  /// energy and force evaluations in total
  int evaluations = 0;
  /// L-BFGS memory resets (non-descent directions, failed line searches)
  int restarts = 0;
  /// number of builds of the neighbour lists during the last run
  std::size_t neighbor_rebuilds = 0;
  /// coincident particles moved apart (and relaxed) at the end
  std::size_t separated_particles = 0;
  /// surface particles found on a feature curve and moved back into their patch (and
  /// relaxed) at the end (only with features)
  std::size_t released_particles = 0;
  /// neighbour-list entries per particle (last list)
  double candidates_per_particle = 0.0;
  /// of those, pairs within the \f$ 5\sigma \f$ cut-off (last evaluation)
  double neighbors_per_particle = 0.0;
  /// seconds
  double time = 0.0;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_OPTIMIZATION_RESULT_H
