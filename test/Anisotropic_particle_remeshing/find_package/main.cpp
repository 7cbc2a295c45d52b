// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// Consumer of the installed package (see cmake/install_test.cmake).  Compiling proves
// that the imported target carries the include paths of the package, CGAL, Eigen (and
// TBB when the package was built with it); running remeshes a small sphere with
// CGAL::Anisotropic_particle_remesher and checks the vertex count and the topology of
// the result, then a few numbers with known closed-form answers.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <utility>

// CGAL::Eigen3_support must reach the consumer through the exported target.
#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL_EIGEN3_ENABLED is not defined: CGAL::Eigen3_support did not propagate"
#endif
// So must CGAL::TBB_support, if the package was built with TBB (set by CMakeLists.txt).
#if APR_EXPECT_TBB && !defined(CGAL_LINKED_WITH_TBB)
#error "CGAL_LINKED_WITH_TBB is not defined: CGAL::TBB_support did not propagate"
#endif

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
typedef Eigen::Matrix3d Matrix3;
typedef Eigen::Vector3d Vector3;

namespace {

int failures = 0;

void check(bool ok, const char* what, double value)
{
  std::cout << (ok ? "ok   " : "FAIL ") << what << " = " << value << '\n';
  if(!ok) ++failures;
}

// Remeshes the unit sphere (level-3 icosphere, 642 vertices) to 300 vertices with the
// isotropic metric: the output must have exactly 300 vertices (one per particle, none
// inserted) and be a closed manifold sphere like the input.
void remesh_sphere()
{
  Mesh sphere;
  APR::make_icosphere(sphere, 1.0, 3);
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> remesher(sphere, metric);
  remesher.initialize_particles(300, CGAL::parameters::random_seed(1));
  const APR::Optimization_result res = remesher.optimize(CGAL::parameters::number_of_iterations(40));
  check(res.energy_final < res.energy_initial, "optimized energy (lower than the initial one)", res.energy_final);
  Mesh out;
  const APR::Extraction_statistics stats = remesher.extract_mesh(out);
  check(stats.valid, "extraction valid", stats.valid);
  check(num_vertices(out) == 300, "output vertices (expected 300)", double(num_vertices(out)));
  const APR::Topology_summary t_in = APR::topology_summary(sphere), t_out = APR::topology_summary(out);
  check(t_out.manifold && APR::same_topology(t_in, t_out), "same topology as the input", APR::same_topology(t_in, t_out));
  check(t_out.boundary_loops == 0 && t_out.genus == 0 && t_out.components == 1,
        "closed sphere: genus (expected 0)", double(t_out.genus));
  check(num_faces(out) == 2 * 300 - 4, "output faces (expected 2V - 4 = 596)", double(num_faces(out)));
}

} // namespace

int main()
{
  remesh_sphere();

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
