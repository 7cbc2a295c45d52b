// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TANGENT_TENSOR_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TANGENT_TENSOR_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Small closed-form tensor helpers for metrics that live in a tangent plane.
//
// A surface metric is a symmetric 3x3 tensor of which only the restriction to the
// tangent plane (normal n) is used (FORMATS.md, section 1).  Restricted to that
// plane it is a 2x2 SPD operator, so its square root, inverse and determinant have
// closed forms (Cayley-Hamilton in 2D); no eigen-decomposition is needed on the hot
// path of the optimizer.  Eigen has no closed-form 2D square root, hence these.

typedef Eigen::Matrix3d Matrix3;
typedef Eigen::Vector3d Vector3;
typedef Eigen::Matrix<double, 6, 1> Vector6;   // a point of the 6D embedding (Sec. 4.4)
typedef Eigen::Matrix<double, 6, 3> Matrix63;  // the Jacobian of an embedding into R^6

// Two points of the surface whose normals make more than 120 degrees (n_i . n_j below
// this cosine) are taken for the two sides of a thin part: they do not interact in the
// energy and do not claim each other's faces in the restricted Voronoi diagram
// (PROTOTYPE_LESSONS.md, lesson 1).  Across a sharp crease of 90 degrees (fandisk) they
// still interact: with a cosine of 0, particles on the two sides of such a crease ignored
// each other and piled up on it (corpus, fandisk, 4,000 vertices: theta_min 0.0003 deg
// with 0, 30.3 with -0.5; elephant 4.2 -> 23.8).
constexpr double thin_part_cosine = -0.5;

// Input normals more than 60 degrees apart at the vertices of an output triangle: the
// triangle spans a sharp rim (blade: rims of radius 0.03 under a spacing of 0.9), where
// a particle's normal is that of the small rim face it sits on and does not tell how the
// triangle is oriented; the input normal at the closest point of the triangle does.
constexpr double crease_cosine = 0.5;

/// P = I - n n^T, the projector onto the plane orthogonal to the unit vector `n`.
inline Matrix3 tangent_projector(const Vector3& n)
{
  return Matrix3::Identity() - n * n.transpose();
}

/// P M P: the part of the symmetric tensor `M` acting in the tangent plane (null along
/// `n`), as M - n (M n)^T - (M n) n^T + (n^T M n) n n^T (no 3x3 matrix products).
inline Matrix3 restrict_to_tangent(const Matrix3& M, const Vector3& n)
{
  const Vector3 Mn = M * n;
  const double nMn = n.dot(Mn);
  const Matrix3 T = M - n * Mn.transpose() - Mn * n.transpose() + nMn * (n * n.transpose());
  return 0.5 * (T + T.transpose());   // exactly symmetric despite rounding
}

/// Product of the two tangent eigenvalues of a tensor `T` that is null along the
/// normal: the second invariant (sum of the principal 2x2 minors).
inline double tangent_determinant(const Matrix3& T)
{
  return T(0,0)*T(1,1) - T(0,1)*T(1,0)
       + T(0,0)*T(2,2) - T(0,2)*T(2,0)
       + T(1,1)*T(2,2) - T(1,2)*T(2,1);
}

/// Square root Q' = sqrt(T) of a tangent tensor T (Sec. 2.1), null along `n`.
/// On the plane T^2 - tr(T) T + det(T) P = 0, hence sqrt(T) = (T + s P) / t with
/// s = sqrt(det T) and t = sqrt(tr T + 2 s).
inline Matrix3 tangent_sqrt(const Matrix3& T, const Vector3& n)
{
  const double s = std::sqrt(std::max(0.0, tangent_determinant(T)));
  const double t2 = T.trace() + 2.0 * s;
  if(!(t2 > 0.0))
    return Matrix3::Zero();
  return (T + s * tangent_projector(n)) / std::sqrt(t2);
}

/// Inverse of a tangent tensor T within its plane (the Moore-Penrose pseudo-inverse):
/// T^+ = (tr(T) P - T) / det(T).
inline Matrix3 tangent_inverse(const Matrix3& T, const Vector3& n)
{
  const double d = tangent_determinant(T);
  if(!(d > 0.0))
    return Matrix3::Zero();
  return (T.trace() * tangent_projector(n) - T) / d;
}

/// Eigenvalues (lambda_min, lambda_max) of a tangent tensor within its plane.
inline std::pair<double, double> tangent_eigenvalues(const Matrix3& T)
{
  const double tr = T.trace();
  const double d = tangent_determinant(T);
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - d));
  return std::make_pair(0.5 * tr - disc, 0.5 * tr + disc);
}

// |u ^ v| in R^6 by Lagrange's identity, sum_{i<j} (u_i v_j - u_j v_i)^2.
inline double twice_area_6d(const Vector6& u, const Vector6& v)
{
  double s = 0.;
  for(int i = 0; i < 6; ++i)
    for(int j = i + 1; j < 6; ++j)
    {
      const double c = u[i] * v[j] - u[j] * v[i];
      s += c * c;
    }
  return std::sqrt(s);
}

/// Lifts a 2x2 planar metric (m00, m01, m11) to a 3x3 tensor null along z.
inline Matrix3 lift_planar_tensor(double m00, double m01, double m11)
{
  Matrix3 M = Matrix3::Zero();
  M(0,0) = m00; M(0,1) = m01; M(1,0) = m01; M(1,1) = m11;
  return M;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TANGENT_TENSOR_H
