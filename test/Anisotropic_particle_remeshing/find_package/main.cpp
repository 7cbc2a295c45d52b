// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// Consumer of the installed package (see cmake/install_test.cmake).  Compiling proves
// that the imported target carries the include paths of the package, CGAL and Eigen;
// running checks a few numbers with known closed-form answers.
// TODO: switch to CGAL::Anisotropic_particle_remesher once
// include/CGAL/Anisotropic_particle_remesher.h exists (remesh a small sphere and check
// the vertex count), keeping the checks below.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <utility>

// CGAL::Eigen3_support must reach the consumer through the exported target.
#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL_EIGEN3_ENABLED is not defined: CGAL::Eigen3_support did not propagate"
#endif

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Simple_cartesian<double> K;
typedef Eigen::Matrix3d Matrix3;
typedef Eigen::Vector3d Vector3;

namespace {

int failures = 0;

void check(bool ok, const char* what, double value)
{
  std::cout << (ok ? "ok   " : "FAIL ") << what << " = " << value << '\n';
  if(!ok) ++failures;
}

} // namespace

int main()
{
  // M = R diag(9, 4, 0) R^T: stretch 3/2 in a tangent plane whose normal is R e_z.
  const Matrix3 R = Eigen::AngleAxisd(0.7, Vector3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Vector3 n = R.col(2);
  const Matrix3 M = R * Vector3(9.0, 4.0, 0.0).asDiagonal() * R.transpose();

  // The uniform field returns M wherever it is evaluated.
  const APR::Uniform_metric_field field(M);
  const std::pair<int, int> dummy_location(0, 0);
  const Matrix3& Mp = field(dummy_location, K::Point_3(1.0, -2.0, 0.5));
  check((Mp - M).norm() == 0.0, "|field(x) - M|", (Mp - M).norm());

  // Q' = sqrt(M) in the tangent plane (Sec. 2.1): Q'^2 = M, Q' = R diag(3, 2, 0) R^T,
  // null along the normal; tolerances are a few ulps of |M| = sqrt(97).
  const Matrix3 Q = APR::internal::tangent_sqrt(Mp, n);
  const double tol = 1e-13 * M.norm();
  const Matrix3 Q_expected = R * Vector3(3.0, 2.0, 0.0).asDiagonal() * R.transpose();
  check((Q * Q - M).norm() < tol, "|Q^2 - M|", (Q * Q - M).norm());
  check((Q - Q_expected).norm() < tol, "|Q - R diag(3,2,0) R^T|", (Q - Q_expected).norm());
  check((Q * n).norm() < tol, "|Q n|", (Q * n).norm());
  const double det_Q = APR::internal::tangent_determinant(Q);
  check(std::abs(det_Q - 6.0) < 1e-12, "tangent det(Q) (expected 6)", det_Q);

  std::cout << (failures == 0 ? "find_package consumer: all checks passed"
                              : "find_package consumer: FAILED") << std::endl;
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
