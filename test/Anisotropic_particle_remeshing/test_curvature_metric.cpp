// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

// Curvature estimation by jet fitting, tensor smoothing, and the curvature (Eq. 30) and
// density (Eq. 3) metrics, checked against analytic surfaces built here.

#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex_index;
typedef APR::Per_vertex_metric_field<Mesh>::Tensor_vector Tensor_vector;
typedef Eigen::Matrix3d Matrix3;
typedef Eigen::Vector3d Vector3;

const double pi = 3.14159265358979323846;

Vector3 to_eigen(const Point_3& p) { return Vector3(p.x(), p.y(), p.z()); }

// Loop-subdivided icosahedron projected to the sphere of radius r after each step
// (level 4: 2,562 vertices; level 5: 10,242).
Mesh icosphere(unsigned int level, double r)
{
  Mesh m;
  CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.0);
  for(unsigned int i = 0; i < level; ++i)
  {
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
    for(Vertex_index v : m.vertices())
    {
      const Vector3 p = to_eigen(m.point(v)).normalized();
      m.point(v) = Point_3(p[0], p[1], p[2]);
    }
  }
  for(Vertex_index v : m.vertices())
    m.point(v) = Point_3(r * m.point(v).x(), r * m.point(v).y(), r * m.point(v).z());
  return m;
}

// The spheroid x^2/a^2 + (y^2 + z^2)/b^2 = 1 from an icosphere (vertices exactly on it).
Mesh spheroid(unsigned int level, double a, double b)
{
  Mesh m = icosphere(level, 1.0);
  for(Vertex_index v : m.vertices())
    m.point(v) = Point_3(a * m.point(v).x(), b * m.point(v).y(), b * m.point(v).z());
  return m;
}

// Exact principal curvatures of that spheroid at p: with g = |(x/a^2, rho/b^2)|, the
// parallel curvature is 1/(b^2 g) and the meridian curvature K/k_par = 1/(a^2 b^2 g^3).
std::pair<double, double> spheroid_curvatures(const Point_3& p, double a, double b)
{
  const double rho2 = p.y() * p.y() + p.z() * p.z();
  const double g = std::sqrt(p.x() * p.x() / std::pow(a, 4) + rho2 / std::pow(b, 4));
  const double k_par = 1.0 / (b * b * g), k_mer = 1.0 / (a * a * b * b * g * g * g);
  return std::make_pair(std::min(k_par, k_mer), std::max(k_par, k_mer));
}

// A grid of nu x nv vertices mapped by f(i, j), with triangles (i,j)(i+1,j)(i+1,j+1)
// and (i,j)(i+1,j+1)(i,j+1); `wrap_u`, `wrap_v` close the grid periodically.
template <typename F>
Mesh grid_mesh(int nu, int nv, bool wrap_u, bool wrap_v, const F& f)
{
  Mesh m;
  std::vector<Vertex_index> vs;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
      vs.push_back(m.add_vertex(f(i, j)));
  auto id = [&](int i, int j) { return vs[std::size_t((j % nv) * nu + (i % nu))]; };
  for(int j = 0; j < (wrap_v ? nv : nv - 1); ++j)
    for(int i = 0; i < (wrap_u ? nu : nu - 1); ++i)
    {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

// Open cylinder of radius r along z (outward oriented), n_theta x n_z vertices.
Mesh cylinder(int n_theta, int n_z, double r, double height)
{
  return grid_mesh(n_theta, n_z, true, false, [&](int i, int j) {
    const double t = 2 * pi * i / n_theta;
    return Point_3(r * std::cos(t), r * std::sin(t), height * j / (n_z - 1));
  });
}

// Torus with radii R (axis to tube centre) and r (tube), outward oriented.
Mesh torus(int nu, int nv, double R, double r)
{
  return grid_mesh(nu, nv, true, true, [&](int i, int j) {
    const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
    return Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  });
}

// Flat square [0, 1]^2 in z = 0.
Mesh plane_grid(int n)
{
  return grid_mesh(n, n, false, false, [&](int i, int j) {
    return Point_3(double(i) / (n - 1), double(j) / (n - 1), 0.0);
  });
}

bool is_orthonormal_frame(const APR::Principal_curvatures& c, double tol)
{
  return std::abs(c.d_min.norm() - 1) < tol && std::abs(c.d_max.norm() - 1) < tol &&
         std::abs(c.normal.norm() - 1) < tol && std::abs(c.d_min.dot(c.d_max)) < tol &&
         std::abs(c.d_min.dot(c.normal)) < tol && std::abs(c.d_max.dot(c.normal)) < tol;
}

// Tangent eigenvalues (ascending) of a rank-2 tensor: the two largest of the three.
std::pair<double, double> tangent_eigenvalues(const Matrix3& M)
{
  Eigen::SelfAdjointEigenSolver<Matrix3> es(M, Eigen::EigenvaluesOnly);
  return std::make_pair(es.eigenvalues()[1], es.eigenvalues()[2]);
}

double frobenius_variation(const Mesh& m, const Tensor_vector& T)
{
  double e = 0;
  for(auto ed : m.edges())
    e += (T[m.vertex(ed, 0).idx()] - T[m.vertex(ed, 1).idx()]).squaredNorm();
  return e;
}

// A random symmetric PSD tensor of the plane of unit normal n.
Matrix3 random_tangent_tensor(const Vector3& n, CGAL::Random& rng)
{
  Matrix3 A;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      A(i, j) = rng.get_double(-1, 1);
  return APR::internal::restrict_to_tangent(A * A.transpose(), n);
}

} // namespace

// A sphere of radius 2: |k| = 0.5.  Level 4 (edge h ~ 0.13, 2-ring radius ~ 2h): a
// quadric fitted to z = rho^2/(2R) + rho^4/(8R^3) + ... is biased by O((2h/R)^2 / 8)
// ~ 0.2 %; the Loop-subdivided triangles are uneven and some 2-rings lopsided (measured
// worst 0.7 %), so allow 1.5 %.
TEST(CurvatureMetric, SphereCurvatureAndFrame)
{
  const Mesh m = icosphere(4, 2.0);
  APR::Curvature_estimation_statistics stats;
  APR::Curvature_metric_options opt;
  opt.statistics = &stats;
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m, opt);
  ASSERT_EQ(c.size(), m.number_of_vertices());
  EXPECT_EQ(stats.number_of_failed_fits, 0u);
  EXPECT_EQ(stats.number_of_widened_fits, 0u);
  double worst = 0;
  for(Vertex_index v : m.vertices())
  {
    const APR::Principal_curvatures& ci = c[v.idx()];
    worst = std::max({worst, std::abs(std::abs(ci.k_min) - 0.5), std::abs(std::abs(ci.k_max) - 0.5)});
    EXPECT_LE(std::abs(ci.k_min), std::abs(ci.k_max));
    EXPECT_TRUE(is_orthonormal_frame(ci, 1e-12));
    EXPECT_GT(ci.normal.dot(to_eigen(m.point(v)).normalized()), 0.999); // outward
  }
  RecordProperty("worst_relative_error", std::to_string(worst / 0.5));
  EXPECT_LT(worst / 0.5, 0.015);
}

// Cylinder r = 0.5: k_min = 0 along the axis, k_max = 1/r = 2 along the circles.  The
// grid (64 x 41, h ~ 0.05) is exactly a quadric along z; around the circle the quartic
// term biases k by ~(2h/r)^2/8 ~ 0.5 % (measured 1.1 %: the diagonal split makes the
// 2-rings lopsided, which also tilts the directions by ~2.5e-4 rad).  Boundary vertices
// have one-sided rings.
TEST(CurvatureMetric, CylinderCurvatureAndDirections)
{
  const double r = 0.5;
  const Mesh m = cylinder(64, 41, r, 2.0);
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m);
  double worst_k = 0, worst_kmin = 0, worst_dir = 0, worst_boundary = 0;
  for(Vertex_index v : m.vertices())
  {
    const APR::Principal_curvatures& ci = c[v.idx()];
    ASSERT_TRUE(is_orthonormal_frame(ci, 1e-12));
    const double z = m.point(v).z();
    if(z < 0.11 || z > 1.89) // the two boundary rows and their neighbours
    {
      worst_boundary = std::max(worst_boundary, std::abs(std::abs(ci.k_max) - 1 / r) * r);
      continue;
    }
    worst_k = std::max(worst_k, std::abs(std::abs(ci.k_max) - 1 / r) * r);
    worst_kmin = std::max(worst_kmin, std::abs(ci.k_min));
    worst_dir = std::max(worst_dir, std::abs(ci.d_max.z()));
    EXPECT_GT(std::abs(ci.d_min.z()), 1 - 1e-6);
  }
  RecordProperty("worst_k", std::to_string(worst_k) + " kmin " + std::to_string(worst_kmin) +
                 " dir " + std::to_string(worst_dir) + " boundary " + std::to_string(worst_boundary));
  EXPECT_LT(worst_k, 0.02);
  EXPECT_LT(worst_kmin, 0.01 / r);
  EXPECT_LT(worst_dir, 1e-3);
  EXPECT_LT(worst_boundary, 0.05);
}

// Torus R = 3, r = 1: k = 1/r along the tube, cos(v)/(R + r cos(v)) along the circles
// (negative Gaussian curvature inside).  180 x 60 grid: h ~ 0.1 across the tube, so the
// quartic bias is ~(2h/r)^2/8 ~ 0.6 % (measured 2.9 % with a 120 x 40 grid, ~1.3 % here,
// as h^2); allow 3 % of 1/r.
TEST(CurvatureMetric, TorusCurvatures)
{
  const int nu = 180, nv = 60;
  const double R = 3, r = 1;
  const Mesh m = torus(nu, nv, R, r);
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m);
  double worst_max = 0, worst_min = 0;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      const APR::Principal_curvatures& ci = c[std::size_t(j * nu + i)];
      const double v = 2 * pi * j / nv;
      const double k_par = std::cos(v) / (R + r * std::cos(v));
      // Monge signs: negative where the surface bends away from the (outward) normal
      worst_max = std::max(worst_max, std::abs(ci.k_max + 1 / r));
      worst_min = std::max(worst_min, std::abs(ci.k_min + k_par));
    }
  RecordProperty("worst", std::to_string(worst_max) + " " + std::to_string(worst_min));
  EXPECT_LT(worst_max, 0.03 / r);
  EXPECT_LT(worst_min, 0.03 / r);
}

// Spheroid (10, 1, 1), level 5.  Equator: k = 1 (circles) and 0.01 (meridians), the
// triangles being stretched 10 times along x.  Tips: k = 10 on both, a cap of radius of
// curvature 0.1 sampled at h ~ 0.033, i.e. only ~3 edges per radius: the quartic bias
// there is ~(2h/R)^2/8 ~ 5 % (measured 2.7 %), allow 6 %.  Equator: h/R ~ 0.03 across,
// measured 0.18 % on k_max and 2e-5 on k_min; allow 1 % and 5e-4 (5 % of k_min).
TEST(CurvatureMetric, EllipsoidTipsAndEquator)
{
  const double a = 10, b = 1;
  const Mesh m = spheroid(5, a, b);
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m);
  std::size_t n_tip = 0, n_eq = 0;
  double worst_tip = 0, worst_eq_max = 0, worst_eq_min = 0, worst_eq_dir = 0;
  for(Vertex_index v : m.vertices())
  {
    const Point_3& p = m.point(v);
    const APR::Principal_curvatures& ci = c[v.idx()];
    const std::pair<double, double> exact = spheroid_curvatures(p, a, b);
    if(std::abs(p.x()) > 0.995 * a)
    {
      ++n_tip;
      worst_tip = std::max({worst_tip, std::abs(std::abs(ci.k_max) / exact.second - 1),
                            std::abs(std::abs(ci.k_min) / exact.first - 1)});
    }
    else if(std::abs(p.x()) < 0.05 * a)
    {
      ++n_eq;
      worst_eq_max = std::max(worst_eq_max, std::abs(std::abs(ci.k_max) / exact.second - 1));
      worst_eq_min = std::max(worst_eq_min, std::abs(std::abs(ci.k_min) - exact.first));
      worst_eq_dir = std::max(worst_eq_dir, std::abs(ci.d_max.x()));
    }
  }
  RecordProperty("worst", std::to_string(n_tip) + " tip " + std::to_string(worst_tip) + " eq " +
                 std::to_string(n_eq) + " " + std::to_string(worst_eq_max) + " " +
                 std::to_string(worst_eq_min) + " " + std::to_string(worst_eq_dir));
  EXPECT_GT(n_tip, 10u);
  EXPECT_GT(n_eq, 100u);
  EXPECT_LT(worst_tip, 0.06);
  EXPECT_LT(worst_eq_max, 0.01);
  EXPECT_LT(worst_eq_min, 5e-4);
  EXPECT_LT(worst_eq_dir, 1e-3); // d_max along the circles, d_min along the axis
}

// A vertex of valence 3 (a face split at its centre, then projected to the sphere): the
// ring grows to the 3-ring (13 < 16 vertices in the 2-ring) and the fit stays accurate.
// Level 4 (h ~ 0.065), 3-ring radius ~ 0.2: bias ~0.2^2/8 ~ 0.5 %; allow 2 %.
TEST(CurvatureMetric, LowValenceVertex)
{
  Mesh m = icosphere(4, 1.0);
  const Mesh::Halfedge_index h = m.halfedge(*m.faces().begin());
  const Vector3 centroid = (to_eigen(m.point(m.source(h))) + to_eigen(m.point(m.target(h))) +
                            to_eigen(m.point(m.target(m.next(h))))) / 3.0;
  const Mesh::Halfedge_index hc = CGAL::Euler::add_center_vertex(h, m);
  const Vertex_index vc = m.target(hc);
  const Vector3 p = centroid.normalized(); // add_center_vertex leaves the point unset
  m.point(vc) = Point_3(p[0], p[1], p[2]);
  ASSERT_EQ(m.degree(vc), 3u);
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m);
  RecordProperty("k", std::to_string(c[vc.idx()].k_min) + " " + std::to_string(c[vc.idx()].k_max));
  EXPECT_NEAR(std::abs(c[vc.idx()].k_min), 1.0, 0.02);
  EXPECT_NEAR(std::abs(c[vc.idx()].k_max), 1.0, 0.02);
}

// Neighbourhoods that cannot be fitted: a strip of triangles (all points on two parallel
// lines: the quadric system is rank-deficient), a tetrahedron (4 < 6 points), an
// isolated vertex.  No crash, zero curvatures, an orthonormal frame, every one counted.
TEST(CurvatureMetric, DegenerateNeighbourhoodsGiveZeroAndAreCounted)
{
  const Mesh strip = grid_mesh(30, 2, false, false, [](int i, int j) {
    return Point_3(0.1 * i, 0.1 * j, 0.0);
  });
  Mesh tet;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), tet);
  tet.add_vertex(Point_3(5, 5, 5)); // isolated
  for(const Mesh* m : std::vector<const Mesh*>{&strip, &tet})
  {
    APR::Curvature_estimation_statistics stats;
    APR::Curvature_metric_options opt;
    opt.statistics = &stats;
    const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(*m, opt);
    EXPECT_EQ(stats.number_of_failed_fits, m->number_of_vertices());
    for(const APR::Principal_curvatures& ci : c)
    {
      EXPECT_EQ(ci.k_min, 0.0);
      EXPECT_EQ(ci.k_max, 0.0);
      EXPECT_TRUE(is_orthonormal_frame(ci, 1e-12));
    }
    // the metric is then the isotropic floor, positive everywhere
    const APR::Per_vertex_metric_field<Mesh> f = APR::make_curvature_metric_field(*m, opt);
    for(const Matrix3& T : f.tensors())
      EXPECT_GT(tangent_eigenvalues(T).first, 0.0);
  }
}

// A two-row strip (unfittable: its points lie on two lines) ending in a square block:
// strip vertices whose 4-ring (the first with >= 16 points) misses the block but whose
// 5- or 6-ring reaches it are fitted on the wider ring; farther ones fail.  Without
// extra rings the widened ones fail too.  The surface is flat: every fit gives k = 0.
TEST(CurvatureMetric, DegenerateFitFallsBackToWiderRing)
{
  Mesh m;
  std::vector<Vertex_index> id(40 * 10);
  auto exists = [](int i, int j) { return j < 2 || i >= 30; };
  for(int j = 0; j < 10; ++j)
    for(int i = 0; i < 40; ++i)
      if(exists(i, j))
        id[std::size_t(j * 40 + i)] = m.add_vertex(Point_3(0.1 * i, 0.1 * j, 0));
  for(int j = 0; j + 1 < 10; ++j)
    for(int i = 0; i + 1 < 40; ++i)
      if(exists(i, j) && exists(i + 1, j + 1) && exists(i, j + 1) && exists(i + 1, j))
      {
        auto v = [&](int a, int b) { return id[std::size_t(b * 40 + a)]; };
        m.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
        m.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
      }
  APR::Curvature_estimation_statistics wide, narrow;
  APR::Curvature_metric_options opt;
  opt.statistics = &wide;
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m, opt);
  opt.statistics = &narrow;
  opt.max_extra_rings = 0;
  APR::estimate_principal_curvatures(m, opt);
  RecordProperty("widened_failed", std::to_string(wide.number_of_widened_fits) + " " +
                 std::to_string(wide.number_of_failed_fits));
  EXPECT_GT(wide.number_of_widened_fits, 0u);
  EXPECT_GT(wide.number_of_failed_fits, 0u);
  EXPECT_EQ(narrow.number_of_widened_fits, 0u);
  EXPECT_EQ(narrow.number_of_failed_fits, wide.number_of_failed_fits + wide.number_of_widened_fits);
  for(const APR::Principal_curvatures& ci : c)
  {
    EXPECT_LT(std::abs(ci.k_max), 1e-9);
    EXPECT_TRUE(is_orthonormal_frame(ci, 1e-12));
    EXPECT_GT(ci.normal.z(), 1 - 1e-12);
  }
}

// Eq. 30 with the stretch clamp: s2/s1 <= R everywhere, before and after smoothing, and
// the clamp is active at the equator of the (10, 1, 1) spheroid whose exact stretch is 10.
TEST(CurvatureMetric, StretchClampRespected)
{
  const Mesh m = spheroid(4, 10, 1);
  for(double R : {3.0, 10.0})
    for(unsigned int it : {0u, 3u})
    {
      APR::Curvature_metric_options opt;
      opt.max_stretch = R;
      opt.smoothing_iterations = it;
      const APR::Per_vertex_metric_field<Mesh> f = APR::make_curvature_metric_field(m, opt);
      double max_ratio = 0;
      for(const Matrix3& T : f.tensors())
      {
        const std::pair<double, double> l = tangent_eigenvalues(T);
        ASSERT_GT(l.first, 0.0);
        max_ratio = std::max(max_ratio, std::sqrt(l.second / l.first));
      }
      RecordProperty("ratio_" + std::to_string(int(R)) + "_" + std::to_string(it), std::to_string(max_ratio));
      EXPECT_LE(max_ratio, R * (1 + 1e-12)) << "R = " << R << ", iterations = " << it;
      EXPECT_GT(max_ratio, 0.9 * R) << "R = " << R << ", iterations = " << it;
    }
}

// Eq. 30 from exact curvatures, no smoothing: the tensor is exactly
// s1^2 d_min d_min^T + s2^2 d_max d_max^T, with the floor 5 % of the 95th percentile of
// s2 on the cylinder (k_min = 0, s2 = sqrt(2) everywhere).
TEST(CurvatureMetric, ExactCurvaturesAndFloor)
{
  const double r = 0.5;
  const Mesh m = cylinder(32, 10, r, 1.0);
  std::vector<APR::Principal_curvatures> exact(m.number_of_vertices());
  for(Vertex_index v : m.vertices())
  {
    const Point_3& p = m.point(v);
    APR::Principal_curvatures& c = exact[v.idx()];
    c.normal = Vector3(p.x(), p.y(), 0).normalized();
    c.d_min = Vector3::UnitZ();
    c.d_max = c.normal.cross(c.d_min);
    c.k_min = 0;
    c.k_max = -1 / r;
  }
  APR::Curvature_metric_options opt;
  opt.max_stretch = 0; // disabled: the floor alone sets s1
  opt.smoothing_iterations = 0;
  const APR::Per_vertex_metric_field<Mesh> f = APR::make_curvature_metric_field(m, exact, opt);
  const double s2 = std::sqrt(1 / r), s1 = 0.05 * s2;
  for(Vertex_index v : m.vertices())
  {
    const APR::Principal_curvatures& c = exact[v.idx()];
    const Matrix3 expected = s1 * s1 * c.d_min * c.d_min.transpose() + s2 * s2 * c.d_max * c.d_max.transpose();
    EXPECT_LT((f.tensor(v) - expected).norm(), 1e-14);
  }
  // with smoothing and exact normals, the (rotation invariant) constant field survives
  opt.smoothing_iterations = 4;
  const APR::Per_vertex_metric_field<Mesh> g = APR::make_curvature_metric_field(m, exact, opt);
  for(Vertex_index v : m.vertices())
  {
    const std::pair<double, double> l = tangent_eigenvalues(g.tensor(v));
    EXPECT_NEAR(l.first, s1 * s1, 1e-13);
    EXPECT_NEAR(l.second, s2 * s2, 1e-13);
  }
}

// A flat surface: no curvature anywhere, so the floor falls back to the curvature of a
// sphere whose diameter is the bounding-box diagonal: M = (0.05^2 * 2 / d) (I - n n^T).
TEST(CurvatureMetric, FlatSurfaceGetsIsotropicFloor)
{
  const Mesh m = plane_grid(12);
  const APR::Per_vertex_metric_field<Mesh> f = APR::make_curvature_metric_field(m);
  const double lambda = 0.05 * 0.05 * 2 / std::sqrt(2.0);
  for(const Matrix3& T : f.tensors())
  {
    Matrix3 expected = lambda * Matrix3::Identity();
    expected(2, 2) = 0;
    EXPECT_LT((T - expected).norm(), 1e-12 * lambda);
  }
}

// Smoothing keeps symmetric PSD tensors symmetric PSD and reduces the variation of a
// noisy field (sum over edges of |T_u - T_v|_F^2); a constant field on a plane is unchanged.
TEST(CurvatureMetric, SmoothingPsdReducesNoiseKeepsConstant)
{
  const Mesh plane = plane_grid(20);
  CGAL::Random rng(7);
  Tensor_vector noisy(plane.number_of_vertices());
  for(Matrix3& T : noisy)
    T = random_tangent_tensor(Vector3::UnitZ(), rng);
  Tensor_vector smoothed = noisy;
  APR::smooth_metric_tensors(plane, smoothed, 1);
  const double e0 = frobenius_variation(plane, noisy), e1 = frobenius_variation(plane, smoothed);
  RecordProperty("e1_over_e0", std::to_string(e1 / e0));
  EXPECT_LT(e1, 0.25 * e0); // measured 0.18
  APR::smooth_metric_tensors(plane, smoothed, 4);
  EXPECT_LT(frobenius_variation(plane, smoothed), 0.05 * e0);

  Tensor_vector constant(plane.number_of_vertices(), APR::internal::lift_planar_tensor(3, 1, 2));
  const Tensor_vector before = constant;
  APR::smooth_metric_tensors(plane, constant, 5);
  for(std::size_t i = 0; i < constant.size(); ++i)
    EXPECT_LT((constant[i] - before[i]).norm(), 1e-14);

  // a curved surface with random rank-1 and rank-2 tangent tensors
  const Mesh sphere = icosphere(3, 1.0);
  Tensor_vector T(sphere.number_of_vertices());
  for(Vertex_index v : sphere.vertices())
  {
    const Vector3 n = to_eigen(sphere.point(v)).normalized();
    T[v.idx()] = random_tangent_tensor(n, rng);
    if(v.idx() % 3 == 0)
    {
      const Vector3 t = n.cross(Vector3::UnitX()).normalized();
      T[v.idx()] = rng.get_double(0, 2) * t * t.transpose();
    }
  }
  APR::smooth_metric_tensors(sphere, T, 3);
  for(const Matrix3& Ti : T)
  {
    EXPECT_EQ((Ti - Ti.transpose()).norm(), 0.0);
    Eigen::SelfAdjointEigenSolver<Matrix3> es(Ti, Eigen::EigenvaluesOnly);
    EXPECT_GE(es.eigenvalues()[0], -1e-14 * es.eigenvalues()[2]);
  }
}

// Parallel and sequential paths give bitwise identical results.
TEST(CurvatureMetric, SequentialEqualsParallel)
{
  const Mesh m = spheroid(4, 10, 1);
  const std::vector<APR::Principal_curvatures> cs =
    APR::estimate_principal_curvatures<CGAL::Sequential_tag>(m);
  const std::vector<APR::Principal_curvatures> cp =
    APR::estimate_principal_curvatures<CGAL::Parallel_if_available_tag>(m);
  ASSERT_EQ(cs.size(), cp.size());
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    EXPECT_EQ(cs[i].k_min, cp[i].k_min);
    EXPECT_EQ(cs[i].k_max, cp[i].k_max);
    EXPECT_TRUE(cs[i].d_min == cp[i].d_min && cs[i].d_max == cp[i].d_max && cs[i].normal == cp[i].normal);
  }
  APR::Curvature_metric_options opt;
  opt.smoothing_iterations = 3;
  const APR::Per_vertex_metric_field<Mesh> fs = APR::make_curvature_metric_field<CGAL::Sequential_tag>(m, opt);
  const APR::Per_vertex_metric_field<Mesh> fp =
    APR::make_curvature_metric_field<CGAL::Parallel_if_available_tag>(m, opt);
  const APR::Per_vertex_metric_field<Mesh> ds = APR::make_density_metric_field<CGAL::Sequential_tag>(m, opt);
  const APR::Per_vertex_metric_field<Mesh> dp =
    APR::make_density_metric_field<CGAL::Parallel_if_available_tag>(m, opt);
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    EXPECT_TRUE(fs.tensors()[i] == fp.tensors()[i]) << i;
    EXPECT_TRUE(ds.tensors()[i] == dp.tensors()[i]) << i;
  }
}

// Eq. 3: M = rho (I - n n^T) with rho = (|k_min| + |k_max|)/2 floored at 5 % of its 95th
// percentile, so sqrt(det_tangent M) = rho; smoothing keeps it isotropic.
TEST(CurvatureMetric, DensityMetricDeterminantIsRho)
{
  const Mesh m = spheroid(4, 10, 1);
  const std::vector<APR::Principal_curvatures> c = APR::estimate_principal_curvatures(m);
  std::vector<double> rho(c.size());
  for(std::size_t i = 0; i < c.size(); ++i)
    rho[i] = 0.5 * (std::abs(c[i].k_min) + std::abs(c[i].k_max));
  std::vector<double> sorted = rho;
  std::sort(sorted.begin(), sorted.end());
  const double floor = 0.05 * sorted[std::size_t(0.95 * double(sorted.size() - 1))];

  APR::Curvature_metric_options opt;
  opt.smoothing_iterations = 0;
  const APR::Per_vertex_metric_field<Mesh> f = APR::make_density_metric_field(m, opt);
  double worst = 0;
  for(std::size_t i = 0; i < c.size(); ++i)
  {
    const double expected = std::max(rho[i], floor);
    worst = std::max(worst, std::abs(std::sqrt(APR::internal::tangent_determinant(f.tensors()[i])) / expected - 1));
    EXPECT_LT((f.tensors()[i] * c[i].normal).norm(), 1e-15 * expected); // null along n
  }
  RecordProperty("worst", std::to_string(worst * 1e16) + "e-16");
  EXPECT_LT(worst, 1e-13);

  opt.smoothing_iterations = 2;
  const APR::Per_vertex_metric_field<Mesh> g = APR::make_density_metric_field(m, opt);
  for(const Matrix3& T : g.tensors())
  {
    const std::pair<double, double> l = tangent_eigenvalues(T);
    EXPECT_NEAR(l.first / l.second, 1.0, 1e-12);
  }
}
