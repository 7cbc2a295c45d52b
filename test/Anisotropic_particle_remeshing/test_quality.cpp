// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// Tests of the quality measures of Sec. 4.5, the topology summary and the Hausdorff
// distance (mesh_quality.h).

#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

const double pi = 3.14159265358979323846;

// A mesh made of the given triangles (vertex indices into `pts`).
Mesh make_mesh(const std::vector<Point>& pts, const std::vector<std::array<int, 3> >& tris)
{
  Mesh m;
  std::vector<Vertex> v;
  for(const Point& p : pts) v.push_back(m.add_vertex(p));
  for(const auto& t : tris) EXPECT_NE(m.add_face(v[t[0]], v[t[1]], v[t[2]]), Mesh::null_face());
  return m;
}

// Unit sphere: icosahedron, `level` Loop subdivisions, vertices projected on the sphere.
Mesh icosphere(int level, double radius = 1.0)
{
  Mesh m;
  CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  for(int i = 0; i < level; ++i)
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  for(Vertex v : m.vertices())
  {
    const Point p = m.point(v);
    const double r = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()) / radius;
    m.point(v) = Point(p.x() / r, p.y() / r, p.z() / r);
  }
  return m;
}

// A (nu x nv) quad grid split in triangles, (u, v) -> f(u, v) with u, v in [0, 1];
// wrap_u / wrap_v glue the opposite sides.
template <typename F>
Mesh grid_surface(int nu, int nv, bool wrap_u, bool wrap_v, const F& f)
{
  const int cu = wrap_u ? nu : nu + 1, cv = wrap_v ? nv : nv + 1;
  std::vector<Point> pts;
  for(int j = 0; j < cv; ++j)
    for(int i = 0; i < cu; ++i)
      pts.push_back(f(double(i) / nu, double(j) / nv));
  std::vector<std::array<int, 3> > tris;
  auto id = [&](int i, int j) { return (j % cv) * cu + (i % cu); };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      tris.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      tris.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return make_mesh(pts, tris);
}

Mesh torus(int nu, int nv)
{
  return grid_surface(nu, nv, true, true, [](double u, double v) {
    const double R = 2.0, r = 0.7, a = 2 * pi * u, b = 2 * pi * v;
    return Point((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
  });
}

Mesh open_cylinder(int nu, int nv)
{
  return grid_surface(nu, nv, true, false, [](double u, double v) {
    return Point(std::cos(2 * pi * u), std::sin(2 * pi * u), v);
  });
}

Mesh uv_sphere(int nu, int nv)
{
  Mesh m;
  const Vertex top = m.add_vertex(Point(0, 0, 1)), bottom = m.add_vertex(Point(0, 0, -1));
  std::vector<std::vector<Vertex> > g(nv - 1, std::vector<Vertex>(nu));
  for(int j = 1; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      const double t = pi * j / nv, p = 2 * pi * i / nu;
      g[j - 1][i] = m.add_vertex(Point(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)));
    }
  for(int i = 0; i < nu; ++i)
  {
    const int i1 = (i + 1) % nu;
    m.add_face(top, g[0][i], g[0][i1]);
    m.add_face(bottom, g[nv - 2][i1], g[nv - 2][i]);
    for(int j = 0; j + 2 < nv; ++j)
    {
      m.add_face(g[j][i], g[j + 1][i], g[j + 1][i1]);
      m.add_face(g[j][i], g[j + 1][i1], g[j][i1]);
    }
  }
  return m;
}

// Smallest distance from the origin to the plane of a face.
double min_face_plane_distance(const Mesh& m)
{
  double d = 1e300;
  for(auto f : m.faces())
  {
    const auto h = m.halfedge(f);
    const Eigen::Vector3d a = APR::internal::to_eigen(m.point(m.source(h)));
    const Eigen::Vector3d b = APR::internal::to_eigen(m.point(m.target(h)));
    const Eigen::Vector3d c = APR::internal::to_eigen(m.point(m.target(m.next(h))));
    d = (std::min)(d, std::abs(a.dot((b - a).cross(c - a).normalized())));
  }
  return d;
}

// Right isoceles triangle with unit legs: G = 2 sqrt(3) (1/2) / (p h), p = (2 + sqrt 2)/2, h = sqrt 2.
const double G_right_isoceles = 2 * std::sqrt(3.) * 0.5 / ((2 + std::sqrt(2.)) / 2 * std::sqrt(2.));

APR::internal::Matrix3 identity() { return APR::internal::Matrix3::Identity(); }

} // namespace

TEST(Quality, EquilateralTriangleIsPerfect)
{
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0.5, std::sqrt(3.) / 2, 0)}, {{{0, 1, 2}}});
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, [](Vertex) { return identity(); });
  ASSERT_EQ(q.number_of_triangles, 1u);
  EXPECT_NEAR(q.G_min, 1.0, 1e-14);
  EXPECT_NEAR(q.G_avg, 1.0, 1e-14);
  EXPECT_NEAR(q.theta_min_deg, 60.0, 1e-12);
  EXPECT_NEAR(q.theta_avg_deg, 60.0, 1e-12);
  EXPECT_EQ(q.percent_min_angle_below_30, 0.0);
  EXPECT_NEAR(q.mapped_area[0], std::sqrt(3.) / 4, 1e-15);
  EXPECT_NEAR(q.G_area[0], 1.0, 1e-15);
  ASSERT_EQ(q.angle_histogram.size(), 180u);
  // 60 degrees up to rounding: bin 59 or 60
  EXPECT_EQ(q.angle_histogram[59] + q.angle_histogram[60], 3u);
}

TEST(Quality, RightIsocelesTriangleClosedForm)
{
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}, {{{0, 1, 2}}});
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, [](Vertex) { return identity(); });
  EXPECT_NEAR(q.G[0], G_right_isoceles, 1e-14); // 0.71744...
  EXPECT_NEAR(q.theta_min_deg, 45.0, 1e-12);
  EXPECT_NEAR(q.G_area[0], 1.0, 1e-15);
  EXPECT_EQ(q.angle_histogram[90] + q.angle_histogram[89], 1u); // the right angle
  EXPECT_EQ(q.angle_histogram[44] + q.angle_histogram[45], 2u);
  EXPECT_EQ(q.percent_min_angle_below_30, 0.0);
}

TEST(Quality, AnisotropicEquilateralTriangle)
{
  // equilateral once mapped by sqrt(diag(S^2, 1)) (planar metric null along z)
  const double S = 10.0;
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1 / S, 0, 0), Point(1 / (2 * S), std::sqrt(3.) / 2, 0)},
                           {{{0, 1, 2}}});
  const APR::internal::Matrix3 M = APR::internal::lift_planar_tensor(S * S, 0., 1.);
  const APR::Mesh_quality qm = APR::compute_mesh_quality(m, [&](Vertex) { return M; });
  EXPECT_NEAR(qm.G[0], 1.0, 1e-13);
  EXPECT_NEAR(qm.theta_min_deg, 60.0, 1e-11);
  EXPECT_NEAR(qm.mapped_area[0], std::sqrt(3.) / 4, 1e-14);

  // the identity sees an isoceles needle: legs l, base 1/S, G = 3 / ((1 + 2 S l) l),
  // apex angle 2 asin(1 / (2 S l))
  const double l = std::sqrt(1 / (4 * S * S) + 0.75);
  const APR::Mesh_quality qi = APR::compute_mesh_quality(m, [](Vertex) { return identity(); });
  EXPECT_NEAR(qi.G[0], 3 / ((1 + 2 * S * l) * l), 1e-13); // 0.1885
  EXPECT_LT(qi.G[0], 0.2);
  EXPECT_NEAR(qi.theta_min_deg, 2 * std::asin(1 / (2 * S * l)) * 180 / pi, 1e-10); // 6.61
  EXPECT_EQ(qi.percent_min_angle_below_30, 100.0);
}

TEST(Quality, RankTwoSurfaceMetricOnTiltedPlane)
{
  // The same anisotropic equilateral triangle rotated into a tilted plane, with the
  // rank-2 surface metric R diag(S^2, 1, 0) R^T (Eq. 30) and with a full-rank metric
  // that agrees with it on the plane: both give G = 1.
  const double S = 10.0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Point> pts;
  for(const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1 / S, 0, 0),
                                  Eigen::Vector3d(1 / (2 * S), std::sqrt(3.) / 2, 0)})
  {
    const Eigen::Vector3d q = R * p + Eigen::Vector3d(0.3, -1, 2);
    pts.emplace_back(q.x(), q.y(), q.z());
  }
  const Mesh m = make_mesh(pts, {{{0, 1, 2}}});
  const Eigen::Matrix3d M2 = R * Eigen::Vector3d(S * S, 1, 0).asDiagonal() * R.transpose();
  const Eigen::Matrix3d M3 = R * Eigen::Vector3d(S * S, 1, 7).asDiagonal() * R.transpose();
  EXPECT_NEAR(APR::compute_mesh_quality(m, [&](Vertex) { return M2; }).G[0], 1.0, 1e-12);
  EXPECT_NEAR(APR::compute_mesh_quality(m, [&](Vertex) { return M3; }).G[0], 1.0, 1e-12);
  EXPECT_NEAR(APR::compute_mesh_quality(m, [&](Vertex) { return M2; }).theta_min_deg, 60.0, 1e-9);
}

TEST(Quality, MetricIsTheMeanOfTheVertexTensors)
{
  // vertex tensors diag(S0^2,1), diag(S1^2,1), diag(S2^2,1) average to diag(S^2, 1) with
  // S = 10: the anisotropic equilateral triangle again, with G = 1
  const double S = 10.0;
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1 / S, 0, 0), Point(1 / (2 * S), std::sqrt(3.) / 2, 0)},
                           {{{0, 1, 2}}});
  std::vector<APR::internal::Matrix3> tensors = {APR::internal::lift_planar_tensor(50, 0, 1),
                                                 APR::internal::lift_planar_tensor(100, 0, 1),
                                                 APR::internal::lift_planar_tensor(150, 0, 1)};
  EXPECT_NEAR(APR::compute_mesh_quality(m, [&](Vertex v) { return tensors[std::size_t(v)]; }).G[0],
              1.0, 1e-13);
}

TEST(Quality, MetricFromPropertyMap)
{
  Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}, {{{0, 1, 2}}});
  auto pm = m.add_property_map<Vertex, Eigen::Matrix3d>("v:metric", Eigen::Matrix3d::Identity()).first;
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, pm);
  EXPECT_NEAR(q.G[0], G_right_isoceles, 1e-14);
}

TEST(Quality, AreaQualityEqualMappedAreas)
{
  // Two triangles of Euclidean areas 1/2 and 2, the second in the metric I/4: both
  // mapped areas are 1/2, so G_area = 1 everywhere.
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0),
                            Point(3, 0, 0), Point(5, 0, 0), Point(3, 2, 0)},
                           {{{0, 1, 2}}, {{3, 4, 5}}});
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, [](Vertex v) {
    return std::size_t(v) < 3 ? APR::internal::lift_planar_tensor(1, 0, 1)
                              : APR::internal::lift_planar_tensor(0.25, 0, 0.25);
  });
  ASSERT_EQ(q.G_area.size(), 2u);
  EXPECT_NEAR(q.mapped_area[0], 0.5, 1e-15);
  EXPECT_NEAR(q.mapped_area[1], 0.5, 1e-15);
  EXPECT_NEAR(q.G_area_min, 1.0, 1e-14);
  EXPECT_NEAR(q.G_area_max, 1.0, 1e-14);
  EXPECT_NEAR(q.G_area_std, 0.0, 1e-14);

  // a whole grid under a uniform anisotropic metric: all mapped areas equal
  const Mesh g = grid_surface(7, 5, false, false, [](double u, double v) { return Point(u, 0.3 * v, 0); });
  const APR::internal::Matrix3 M = APR::internal::lift_planar_tensor(4, 1, 9);
  const APR::Mesh_quality qg = APR::compute_mesh_quality(g, [&](Vertex) { return M; });
  ASSERT_EQ(qg.number_of_triangles, 70u);
  EXPECT_NEAR(qg.G_area_min, 1.0, 1e-12);
  EXPECT_NEAR(qg.G_area_max, 1.0, 1e-12);
}

TEST(Quality, AreaQualityHandComputed)
{
  // Identity metric, triangles of areas 1/2 and 3/2: mean 1, G_area = (1/2, 3/2),
  // average 1, population standard deviation 1/2.
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0),
                            Point(3, 0, 0), Point(6, 0, 0), Point(3, 1, 0)},
                           {{{0, 1, 2}}, {{3, 4, 5}}});
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, [](Vertex) { return identity(); });
  EXPECT_NEAR(q.G_area[0], 0.5, 1e-14);
  EXPECT_NEAR(q.G_area[1], 1.5, 1e-14);
  EXPECT_NEAR(q.G_area_min, 0.5, 1e-14);
  EXPECT_NEAR(q.G_area_max, 1.5, 1e-14);
  EXPECT_NEAR(q.G_area_avg, 1.0, 1e-14);
  EXPECT_NEAR(q.G_area_std, 0.5, 1e-14);
  // the second triangle (legs 3 and 1) has a minimal angle atan(1/3) = 18.43 degrees
  EXPECT_NEAR(q.min_angle_deg[1], std::atan(1. / 3) * 180 / pi, 1e-12);
  EXPECT_NEAR(q.theta_min_deg, std::atan(1. / 3) * 180 / pi, 1e-12);
  EXPECT_NEAR(q.theta_avg_deg, (45 + std::atan(1. / 3) * 180 / pi) / 2, 1e-12);
  EXPECT_EQ(q.percent_min_angle_below_30, 50.0);
  EXPECT_EQ(q.angle_histogram[18], 1u);
}

TEST(Quality, HistogramCountsAllAngles)
{
  // a sphere with a curvature-like anisotropic metric: rank-2, stretch 3 along z x n
  const Mesh m = icosphere(2);
  const auto vpm = m.points();
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, [&](Vertex v) {
    const Eigen::Vector3d n = APR::internal::to_eigen(vpm[v]).normalized();
    Eigen::Vector3d t = Eigen::Vector3d::UnitZ().cross(n);
    if(t.norm() < 1e-9) t = Eigen::Vector3d::UnitX();
    t.normalize();
    const Eigen::Vector3d w = n.cross(t);
    return Eigen::Matrix3d(9 * t * t.transpose() + w * w.transpose());
  });
  ASSERT_EQ(q.number_of_triangles, 320u);
  EXPECT_EQ(std::accumulate(q.angle_histogram.begin(), q.angle_histogram.end(), std::size_t(0)),
            3 * q.number_of_triangles);
  EXPECT_NEAR(std::accumulate(q.G_area.begin(), q.G_area.end(), 0.0) / 320, 1.0, 1e-12);
  EXPECT_GT(q.G_min, 0.0);
  EXPECT_LT(q.G_avg, 0.9); // an isotropic mesh is poor in a stretch-3 metric
  EXPECT_LE(q.theta_min_deg, q.theta_avg_deg);
  EXPECT_LE(q.theta_avg_deg, 60.0);

  // a 5-degree histogram has 36 bins and the same total
  APR::Quality_options o;
  o.histogram_bin_width_deg = 5;
  const APR::Mesh_quality q5 = APR::compute_mesh_quality(m, [](Vertex) { return identity(); }, o);
  ASSERT_EQ(q5.angle_histogram.size(), 36u);
  EXPECT_EQ(std::accumulate(q5.angle_histogram.begin(), q5.angle_histogram.end(), std::size_t(0)), 960u);
}

TEST(Quality, SixDimensionalEqualsThreeDimensionalWhenSIsZero)
{
  // a bumpy sphere, so that no angle sits at a histogram bin boundary by symmetry
  Mesh m = icosphere(2);
  for(Vertex v : m.vertices())
  {
    const Point p = m.point(v);
    const double f = 1 + 0.05 * std::sin(7 * p.x() + 3 * p.y() + 5 * p.z());
    m.point(v) = Point(f * p.x(), f * p.y(), f * p.z());
  }
  const auto vpm = m.points();
  const APR::Mesh_quality q3 = APR::compute_mesh_quality(m, [](Vertex) { return identity(); });
  const APR::Mesh_quality q6 = APR::compute_mesh_quality_6d(m, [&](Vertex v) {
    APR::internal::Vector6 phi = APR::internal::Vector6::Zero();
    phi.head<3>() = APR::internal::to_eigen(vpm[v]); // [x, s n] with s = 0
    return phi;
  });
  ASSERT_EQ(q6.number_of_triangles, q3.number_of_triangles);
  for(std::size_t i = 0; i < q3.number_of_triangles; ++i)
  {
    EXPECT_NEAR(q6.G[i], q3.G[i], 1e-12);
    EXPECT_NEAR(q6.min_angle_deg[i], q3.min_angle_deg[i], 1e-10);
    EXPECT_NEAR(q6.mapped_area[i], q3.mapped_area[i], 1e-14);
  }
  EXPECT_EQ(q6.angle_histogram, q3.angle_histogram);
  EXPECT_NEAR(q6.G_area_std, q3.G_area_std, 1e-12);
}

TEST(Quality, SixDimensionalUsesAllCoordinates)
{
  // the images e1, e2, e6 form an equilateral triangle of side sqrt 2 in R^6
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}, {{{0, 1, 2}}});
  const APR::Mesh_quality q = APR::compute_mesh_quality_6d(m, [](Vertex v) {
    APR::internal::Vector6 phi = APR::internal::Vector6::Zero();
    phi[std::size_t(v) == 2 ? 5 : std::size_t(v)] = 1;
    return phi;
  });
  EXPECT_NEAR(q.G[0], 1.0, 1e-14);
  EXPECT_NEAR(q.theta_min_deg, 60.0, 1e-12);
  EXPECT_NEAR(q.mapped_area[0], std::sqrt(3.) / 2, 1e-14); // (sqrt 3 / 4) * 2
}

TEST(Quality, DegenerateTriangle)
{
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)}, {{{0, 1, 2}}});
  const APR::Mesh_quality q = APR::compute_mesh_quality(m, [](Vertex) { return identity(); });
  EXPECT_EQ(q.G[0], 0.0);
  EXPECT_EQ(q.theta_min_deg, 0.0);
  EXPECT_EQ(q.angle_histogram[0], 2u);
  EXPECT_EQ(q.angle_histogram[179], 1u);
}

TEST(Quality, TopologySphereTorusCylinderTetrahedra)
{
  const APR::Topology_summary sphere = APR::topology_summary(icosphere(2));
  EXPECT_TRUE(sphere.manifold);
  EXPECT_EQ(sphere.components, 1u);
  EXPECT_EQ(sphere.boundary_loops, 0u);
  EXPECT_EQ(sphere.euler_characteristic, 2);
  EXPECT_EQ(sphere.genus, 0);
  EXPECT_EQ(sphere.number_of_faces, 320u);

  const APR::Topology_summary tor = APR::topology_summary(torus(12, 8));
  EXPECT_TRUE(tor.manifold);
  EXPECT_EQ(tor.components, 1u);
  EXPECT_EQ(tor.boundary_loops, 0u);
  EXPECT_EQ(tor.euler_characteristic, 0);
  EXPECT_EQ(tor.genus, 1);

  const APR::Topology_summary cyl = APR::topology_summary(open_cylinder(12, 4));
  EXPECT_TRUE(cyl.manifold);
  EXPECT_EQ(cyl.components, 1u);
  EXPECT_EQ(cyl.boundary_loops, 2u);
  EXPECT_EQ(cyl.euler_characteristic, 0);
  EXPECT_EQ(cyl.genus, 0);

  Mesh tets;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), tets);
  CGAL::make_tetrahedron(Point(5, 0, 0), Point(6, 0, 0), Point(5, 1, 0), Point(5, 0, 1), tets);
  const APR::Topology_summary tt = APR::topology_summary(tets);
  EXPECT_TRUE(tt.manifold);
  EXPECT_EQ(tt.components, 2u);
  EXPECT_EQ(tt.boundary_loops, 0u);
  EXPECT_EQ(tt.euler_characteristic, 4);
  EXPECT_EQ(tt.genus, 0);
  ASSERT_EQ(tt.component_signatures.size(), 2u);

  // same topology at another resolution; different topologies differ
  EXPECT_TRUE(APR::same_topology(sphere, APR::topology_summary(icosphere(1))));
  EXPECT_TRUE(APR::same_topology(tor, APR::topology_summary(torus(20, 9))));
  EXPECT_FALSE(APR::same_topology(sphere, tor));
  EXPECT_FALSE(APR::same_topology(sphere, tt));
  EXPECT_FALSE(APR::same_topology(sphere, cyl));
  EXPECT_FALSE(APR::same_topology(cyl, tor));
}

TEST(Quality, TopologyPerComponentGenus)
{
  // a torus and a tetrahedron: two components of genus 1 and 0
  Mesh m = torus(12, 8);
  CGAL::make_tetrahedron(Point(9, 0, 0), Point(10, 0, 0), Point(9, 1, 0), Point(9, 0, 1), m);
  APR::Topology_summary t = APR::topology_summary(m);
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.genus, 1);
  const std::vector<std::pair<long, std::size_t> > sig = {{0, 0}, {1, 0}};
  EXPECT_EQ(t.component_signatures, sig);
  m.add_vertex(Point(20, 20, 20));
  // an isolated vertex is counted, and makes the mesh invalid for CGAL
  const APR::Topology_summary ti = APR::topology_summary(m);
  EXPECT_EQ(ti.isolated_vertices, 1u);
  EXPECT_FALSE(ti.valid);
  EXPECT_FALSE(ti.manifold);
  EXPECT_FALSE(APR::same_topology(t, ti));
}

TEST(Quality, TopologyNonManifoldVertex)
{
  // two triangles sharing only a vertex (a bow tie): valid halfedge structure, but the
  // shared vertex has two umbrellas (the halfedge structure links the two borders
  // into one cycle through it, so boundary_loops is not checked)
  const Mesh m = make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 0)},
                           {{{0, 1, 2}}, {{0, 3, 4}}});
  const APR::Topology_summary t = APR::topology_summary(m);
  EXPECT_TRUE(t.valid);
  EXPECT_FALSE(t.manifold);
  EXPECT_EQ(t.components, 2u);
}

TEST(Quality, HausdorffSelfIsZero)
{
  const Mesh m = icosphere(2);
  EXPECT_NEAR(APR::hausdorff_percent_bbox_diagonal(m, m), 0.0, 1e-12);
}

TEST(Quality, HausdorffScaledSphere)
{
  // b: the input, a: b scaled by (1 + eps) about the centre.  Both polyhedra are convex
  // with their vertices on spheres of radii 1 and 1 + eps, so the distance is attained
  // at the vertices (which are sampled) and is exactly eps: from a's vertex (1+eps)p the
  // closest point of b is p (b lies in the unit ball), and every other point of either
  // mesh is closer than eps to the other one.
  const double eps = 0.01;
  const Mesh b = icosphere(3);
  const Mesh a = icosphere(3, 1 + eps);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(b);
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                              + CGAL::square(box.zmax() - box.zmin()));
  const double expected = 100 * eps / diag; // about 0.2887 %
  EXPECT_NEAR(APR::hausdorff_percent_bbox_diagonal(a, b), expected, 1e-9 * expected);
  EXPECT_NEAR(APR::hausdorff_percent_bbox_diagonal(b, a), expected / (1 + eps), 1e-9 * expected);
}

TEST(Quality, HausdorffIsReproducible)
{
  // different tessellations of the unit sphere: the result depends on the sampling only
  // through the seed, and the parallel path matches the sequential one
  const Mesh a = icosphere(3), b = uv_sphere(32, 16);
  APR::Hausdorff_options o;
  o.random_seed = 7;
  o.number_of_samples = 5000;
  const double d1 = APR::hausdorff_percent_bbox_diagonal<CGAL::Sequential_tag>(a, b, o);
  const double d2 = APR::hausdorff_percent_bbox_diagonal<CGAL::Sequential_tag>(a, b, o);
  const double d3 = APR::hausdorff_percent_bbox_diagonal<CGAL::Parallel_if_available_tag>(a, b, o);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(d1, d3);
  // both are convex and lie between the unit sphere and the sphere of radius r_in (the
  // smallest distance from the centre to a face plane of either mesh): the distance is
  // at most 1 - r_in, in percent of the diagonal of b's bounding box
  const double r_in = (std::min)(min_face_plane_distance(a), min_face_plane_distance(b));
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(b);
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                              + CGAL::square(box.zmax() - box.zmin()));
  EXPECT_GT(d1, 0.0);
  EXPECT_LE(d1, 100 * (1 - r_in) / diag);
}

TEST(Quality, HausdorffDoesNotDependOnEarlierCalls)
{
  // a: the unit square (two triangles); b: the frame [0,1]^2 minus [0.1,0.9]^2 in the same
  // plane.  b lies on a, and the point of a farthest from b is the centre, inside a's faces
  // and on its diagonal: the distance is decided by the random points drawn inside faces
  // and edges, which CGAL 5.5 draws from its default generator whatever the seed (the
  // function reseeds it).  Without the reseed the two calls below differ.
  typedef Mesh::Point P;
  auto mesh = [](const std::vector<P>& pts, const std::vector<std::vector<std::size_t> >& faces)
  {
    Mesh m;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, faces, m);
    return m;
  };
  const Mesh a = mesh({P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0)}, {{0, 1, 2}, {0, 2, 3}});
  const Mesh b = mesh({P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0),
                       P(0.1, 0.1, 0), P(0.9, 0.1, 0), P(0.9, 0.9, 0), P(0.1, 0.9, 0)},
                      {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}});
  APR::Hausdorff_options o;
  o.random_seed = 3;
  o.number_of_samples = 50;
  const double d1 = APR::hausdorff_percent_bbox_diagonal<CGAL::Sequential_tag>(a, b, o);
  CGAL::get_default_random().get_double();   // someone else draws from the generator
  const double d2 = APR::hausdorff_percent_bbox_diagonal<CGAL::Sequential_tag>(a, b, o);
  const double d3 = APR::hausdorff_percent_bbox_diagonal<CGAL::Parallel_if_available_tag>(a, b, o);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(d1, d3);
  // at most the distance 0.4 of the centre to the frame, in percent of the diagonal sqrt 2
  EXPECT_GT(d1, 0.0);
  EXPECT_LE(d1, 100.0 * 0.4 / std::sqrt(2.0) + 1e-9);
}
