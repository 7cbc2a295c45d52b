// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_FORCE_POLICIES_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_FORCE_POLICIES_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

// Force policies: how the pair force between particles i and j is computed from the
// pair metric M_ij, its root Q_ij and the difference v = x_j - x_i, and in which
// coordinates the optimizer steps.  All three share the energy of Eq. 12; they are
// the three variants compared in the paper's Fig. 4 (Sec. 3.3).
//
// `gradient(Q, M, v, w)` returns the gradient, with respect to particle i, of the pair
// energy w = exp(-v^T M v / (4 sigma^2)) up to the common factor w / (2 sigma^2),
// i.e. the paper's force on i.  `embedding_step` tells whether a step of the optimizer
// is taken in the embedding's local coordinates (dx = Q_i^-1 dz) or directly in the
// original space (dx = dz).

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// The paper's force (Eq. 21): Q_ij v, the gradient in the embedding space expressed
/// in the particle's tangent plane.  The optimizer steps in embedding coordinates,
/// which makes the method invariant to a constant linear stretch of the metric.
struct Embedding_space_force
{
  static constexpr bool embedding_step = true;
  static Eigen::Vector3d direction(const Eigen::Matrix3d& Q, const Eigen::Matrix3d&, const Eigen::Vector3d& v)
  { return Q * v; }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// The ASPH force (Eq. 24): M_ij v, the gradient of Eq. 12 with the metric frozen.
struct ASPH_force
{
  static constexpr bool embedding_step = false;
  static Eigen::Vector3d direction(const Eigen::Matrix3d&, const Eigen::Matrix3d& M, const Eigen::Vector3d& v)
  { return M * v; }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// The force of Eq. 25: v itself, the Jacobian's variation ignored.
struct Unscaled_force
{
  static constexpr bool embedding_step = false;
  static Eigen::Vector3d direction(const Eigen::Matrix3d&, const Eigen::Matrix3d&, const Eigen::Vector3d& v)
  { return v; }
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_FORCE_POLICIES_H
