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
/// The paper's force (Eq.\ 21): \f$ \mathbf{Q}_{ij}(\mathbf{x}_i - \mathbf{x}_j) \f$ times the
/// Gaussian weight, the gradient of the energy in the embedding space expressed in the
/// particle's tangent plane (Eq.\ 23), with \f$ \mathbf{Q}_{ij} \f$ the root of the pair
/// metric (the symmetric square root \f$ \sqrt{\mathbf{M}_{ij}} \f$, or the designed root
/// of the metric field, see `MetricField`).  The optimizer steps in embedding
/// coordinates, which makes the method invariant to a constant linear stretch of the
/// metric.  The default of the named parameter `force_policy`.
///
/// The three force policies share the energy of Eq.\ 12 and differ in the force only:
/// they are the three variants compared in the paper's Sec.\ 3.3 and Fig.\ 4, and give
/// the same particles for a uniform metric.
struct Embedding_space_force
{
  /// `true`: a step \f$ \mathbf{d} \f$ of the optimizer is taken in the particle's
  /// embedding coordinates and moves it by \f$ \mathbf{Q}_i^{-1}\mathbf{d} \f$
  static constexpr bool embedding_step = true;
  /// \param Q the root \f$ \mathbf{Q}_{ij} \f$ of the pair metric
  /// \param v the difference \f$ \mathbf{x}_j - \mathbf{x}_i \f$ of the two particles
  /// \return \f$ \mathbf{Q}_{ij}\mathbf{v} \f$, the direction of the pair term of the
  ///         gradient of the energy with respect to particle \f$ i \f$ (the pair force on
  ///         \f$ i \f$ with its sign changed), up to the positive factor
  ///         \f$ e^{-\mathbf{v}^T\mathbf{M}_{ij}\mathbf{v}/(4\sigma^2)}/\sigma^2 \f$
  static Eigen::Vector3d direction(const Eigen::Matrix3d& Q, const Eigen::Matrix3d&, const Eigen::Vector3d& v)
  { return Q * v; }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// The ASPH force (Eq.\ 24): \f$ \mathbf{M}_{ij}(\mathbf{x}_i - \mathbf{x}_j) \f$ times the
/// Gaussian weight, the gradient of Eq.\ 12 with the metric frozen (Shapiro et al.\ 1996).
/// It leads to other minima than Eq.\ 21 when the metric varies; provided for comparison.
struct ASPH_force
{
  /// `false`: a step of the optimizer is a displacement in the tangent plane
  static constexpr bool embedding_step = false;
  /// \param M the pair metric \f$ \mathbf{M}_{ij} \f$, restricted to the tangent plane
  /// \param v the difference \f$ \mathbf{x}_j - \mathbf{x}_i \f$ of the two particles
  /// \return \f$ \mathbf{M}_{ij}\mathbf{v} \f$ (see `Embedding_space_force::direction()`)
  static Eigen::Vector3d direction(const Eigen::Matrix3d&, const Eigen::Matrix3d& M, const Eigen::Vector3d& v)
  { return M * v; }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// The force of Eq.\ 25: \f$ \mathbf{x}_i - \mathbf{x}_j \f$ itself times the Gaussian
/// weight, the variation of the Jacobian of the embedding ignored.  Provided for comparison.
struct Unscaled_force
{
  /// `false`: a step of the optimizer is a displacement in the tangent plane
  static constexpr bool embedding_step = false;
  /// \param v the difference \f$ \mathbf{x}_j - \mathbf{x}_i \f$ of the two particles
  /// \return `v` (see `Embedding_space_force::direction()`)
  static Eigen::Vector3d direction(const Eigen::Matrix3d&, const Eigen::Matrix3d&, const Eigen::Vector3d& v)
  { return v; }
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_FORCE_POLICIES_H
