// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_UNIFORM_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_UNIFORM_METRIC_FIELD_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// \cgalModels `MetricField`
///
/// The same tensor everywhere.  The identity gives isotropic, uniform meshes; the
/// planar `diag(S^2, 1, 0)` is the stretched test case of the paper's Fig. 5.
class Uniform_metric_field
{
public:
  typedef Eigen::Matrix3d Tensor;

  /// the isotropic unit metric
  Uniform_metric_field() : m_tensor(Tensor::Identity()) {}
  /// the metric `M` everywhere (`M` symmetric positive semi-definite)
  explicit Uniform_metric_field(const Tensor& M) : m_tensor(M) {}

  /// returns the metric tensor, whatever the location
  template <typename Location, typename Point>
  const Tensor& operator()(const Location&, const Point&) const { return m_tensor; }

private:
  Tensor m_tensor;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_UNIFORM_METRIC_FIELD_H
