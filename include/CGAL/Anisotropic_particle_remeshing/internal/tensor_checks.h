// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TENSOR_CHECKS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TENSOR_CHECKS_H

#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Why a metric tensor cannot be used at a point of normal n, or an empty string:
// it must be finite, symmetric, and positive definite in the tangent plane within a
// relative tolerance of 1e-12 of its largest eigenvalue (FORMATS.md, section 1).
inline std::string tensor_problem(const Matrix3& M, const Vector3& n)
{
  if(!M.allFinite())
    return "is not finite";
  const double scale = M.cwiseAbs().maxCoeff();
  if((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    return "is not symmetric";
  const std::pair<double, double> ev = tangent_eigenvalues(restrict_to_tangent(M, n));
  if(!(ev.second > 0.0) || !(ev.first > 1e-12 * ev.second))
    return "is not positive definite in the tangent plane";
  return std::string();
}

template <typename Point>
void check_tensor(const Matrix3& M, const Vector3& n, const Point& p)
{
  const std::string problem = tensor_problem(M, n);
  if(problem.empty())
    return;
  std::ostringstream os;
  os.precision(6);
  os << "the metric tensor at (" << p << ") " << problem << ": [" << M(0,0) << ' ' << M(0,1) << ' ' << M(0,2)
     << "; " << M(1,0) << ' ' << M(1,1) << ' ' << M(1,2) << "; " << M(2,0) << ' ' << M(2,1) << ' ' << M(2,2) << ']';
  throw Bad_input_error(os.str());
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TENSOR_CHECKS_H
