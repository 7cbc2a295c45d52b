// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_PRINCIPAL_CURVATURES_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_PRINCIPAL_CURVATURES_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/*!
\ingroup PkgAnisotropicParticleRemeshingRef

Principal curvatures and directions at a point of a surface, the input of the curvature
metric of Eq.\ 30 and of the density metric of Eq.\ 3.  `k_min` and `k_max` are ordered
by absolute value (`|k_min| <= |k_max|`); `d_min`, `d_max` and `normal` form an
orthonormal frame.

The sign of a curvature depends on who computed it: `estimate_principal_curvatures()`
uses the sign convention of the Monge form (positive where the surface bends towards the
normal), the generators of analytic surfaces (`make_ellipsoid()`, ...) the opposite one
(positive where it bends away from the outward normal).  The metrics use absolute values
only.

\code
#include <CGAL/Anisotropic_particle_remeshing/Principal_curvatures.h>
\endcode
*/
struct Principal_curvatures
{
  /// the principal curvature of smaller absolute value
  double k_min = 0.0;
  /// the principal curvature of larger absolute value
  double k_max = 0.0;
  /// the unit principal direction of `k_min`
  Eigen::Vector3d d_min = Eigen::Vector3d::UnitX();
  /// the unit principal direction of `k_max`
  Eigen::Vector3d d_max = Eigen::Vector3d::UnitY();
  /// the unit normal
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_PRINCIPAL_CURVATURES_H
