// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_UNIFORM_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_UNIFORM_METRIC_FIELD_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The same tensor everywhere.  The identity gives isotropic, uniform meshes; the
/// planar `diag(S^2, 1, 0)` is the stretched test case of the paper's Fig.\ 5.  On a
/// curved surface only the restriction of the tensor to each tangent plane is used, so a
/// constant 3x3 tensor is still a varying metric of the surface.
///
/// \cgalModels `MetricField`
class Uniform_metric_field
{
public:
  /// the tensor type
  typedef Eigen::Matrix3d Tensor;

  /// the isotropic unit metric, the identity
  Uniform_metric_field() : m_tensor(Tensor::Identity()) {}
  /// the metric `M` everywhere.
  /// \param M a symmetric positive semi-definite tensor, positive definite in the
  ///        tangent planes of the surface it is used on
  explicit Uniform_metric_field(const Tensor& M) : m_tensor(M) {}

  /// returns the metric tensor, whatever the location.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`
  /// \tparam Point `AnisotropicRemeshingSurfaceTraits::Point_3`
  /// \return the tensor given to the constructor
  template <typename Location, typename Point>
  const Tensor& operator()(const Location&, const Point&) const { return m_tensor; }

private:
  Tensor m_tensor;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_UNIFORM_METRIC_FIELD_H
