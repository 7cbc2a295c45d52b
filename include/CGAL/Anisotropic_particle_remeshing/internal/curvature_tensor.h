// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_particle_remeshing/Principal_curvatures.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

namespace internal {

/// The curvature metric of Eq. 30,
///   M = [d_min d_max n] diag(s1^2, s2^2, 0) [d_min d_max n]^T,
/// with s1 = sqrt(|k_min|), s2 = sqrt(|k_max|), the stretch s2/s1 clamped to
/// `max_stretch` (by raising s1) and both roots floored at `min_root` (so that flat
/// regions keep a positive metric; the caller chooses it relative to the whole surface).
inline Matrix3 curvature_metric_tensor(const Principal_curvatures& c,
                                       double max_stretch,
                                       double min_root)
{
  double s2 = std::max(std::sqrt(std::abs(c.k_max)), min_root);
  double s1 = std::max(std::sqrt(std::abs(c.k_min)), min_root);
  if(s1 > s2) std::swap(s1, s2);
  if(max_stretch > 0.0 && s2 > max_stretch * s1)
    s1 = s2 / max_stretch;
  return s1 * s1 * c.d_min * c.d_min.transpose() + s2 * s2 * c.d_max * c.d_max.transpose();
}

/// The isotropic density metric of Eq. 3 with the intrinsic dimension 2 of a surface,
/// M = rho (I - n n^T), so that sqrt(det M) = rho in the tangent plane, with the
/// density rho = (|k_min| + |k_max|) / 2 of the paper's Fig. 9, floored at `min_rho`.
inline Matrix3 density_metric_tensor(const Principal_curvatures& c, double min_rho)
{
  const double rho = std::max(0.5 * (std::abs(c.k_min) + std::abs(c.k_max)), min_rho);
  return rho * tangent_projector(c.normal);
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_CURVATURE_TENSOR_H
