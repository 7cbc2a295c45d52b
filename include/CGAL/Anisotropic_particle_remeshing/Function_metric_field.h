// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_FUNCTION_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_FUNCTION_METRIC_FIELD_H

#include <Eigen/Core>

#include <utility>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A metric given by a user callable `x -> M(x)`, evaluated at the point itself.
///
/// \cgalModels `MetricField`
///
/// \tparam Function a callable taking a point (`Point_3` of the surface traits) and
///         returning something convertible to `Eigen::Matrix3d`; it is called
///         concurrently when the optimizer runs in parallel.
template <typename Function>
class Function_metric_field
{
public:
  /// the tensor type
  typedef Eigen::Matrix3d Tensor;

  /// \param f the callable, stored by copy
  explicit Function_metric_field(Function f) : m_f(std::move(f)) {}

  /// evaluates the callable at the point.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`
  /// \tparam Point `AnisotropicRemeshingSurfaceTraits::Point_3`
  /// \param p the point
  /// \return `f(p)` converted to `Eigen::Matrix3d`
  template <typename Location, typename Point>
  Tensor operator()(const Location&, const Point& p) const { return Tensor(m_f(p)); }

private:
  Function m_f;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// makes a `Function_metric_field` from a callable (for example a lambda), without
/// spelling its type.
/// \tparam Function a callable as for `Function_metric_field`
/// \param f the callable
/// \return `Function_metric_field<Function>(f)`
template <typename Function>
Function_metric_field<Function> make_function_metric_field(Function f)
{
  return Function_metric_field<Function>(std::move(f));
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_FUNCTION_METRIC_FIELD_H
