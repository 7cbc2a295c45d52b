// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// Tests of the analytic test surfaces: topology, orientation, exact curvature against
// closed forms and against finite differences of independently written surface
// formulas, Gauss-Bonnet, planar areas.

// first, to check that the header is self-contained
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iterator>
#include <iostream>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Eigen::Vector3d Vec;
namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace PMP = CGAL::Polygon_mesh_processing;
using APR::Principal_curvatures;
using Curvatures = std::vector<Principal_curvatures>;

const double pi = 3.14159265358979323846;

Vec to_vec(const Point& p) { return Vec(p.x(), p.y(), p.z()); }
Vec position(const Mesh& m, std::size_t i) { return to_vec(m.point(Vertex(std::uint32_t(i)))); }

double elapsed_seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Topology
{
  long V = 0, E = 0, F = 0;
  int boundary_loops = 0;
  bool valid = false, triangles = false, manifold = true;
  long euler() const { return V - E + F; }
  // chi = 2 - 2 g - b for an orientable connected surface
  long genus() const { return (2 - euler() - boundary_loops) / 2; }
};

Topology topology(const Mesh& m)
{
  Topology t;
  t.V = long(num_vertices(m)); t.E = long(num_edges(m)); t.F = long(num_faces(m));
  t.valid = CGAL::is_valid_polygon_mesh(m);
  t.triangles = CGAL::is_triangle_mesh(m);
  std::vector<Mesh::Halfedge_index> non_manifold; // one pass (is_non_manifold_vertex is O(n) per call)
  PMP::non_manifold_vertices(m, std::back_inserter(non_manifold));
  t.manifold = non_manifold.empty();
  std::vector<bool> visited(num_halfedges(m), false);
  for(auto h : halfedges(m))
  {
    if(!is_border(h, m) || visited[std::size_t(h)]) continue;
    ++t.boundary_loops;
    for(auto g = h; !visited[std::size_t(g)]; g = next(g, m)) visited[std::size_t(g)] = true;
  }
  return t;
}

void expect_topology(const Mesh& m, long V, long F, long genus, int loops)
{
  const Topology t = topology(m);
  EXPECT_TRUE(t.valid);
  EXPECT_TRUE(t.triangles);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.V, V);
  EXPECT_EQ(t.F, F);
  EXPECT_EQ(t.boundary_loops, loops);
  EXPECT_EQ(t.genus(), genus);
  EXPECT_EQ(t.euler(), 2 - 2 * genus - loops);
}

Vec face_normal(const Mesh& m, Face f)
{
  auto h = halfedge(f, m);
  const Vec a = to_vec(m.point(source(h, m))), b = to_vec(m.point(target(h, m))),
            c = to_vec(m.point(target(next(h, m), m)));
  return (b - a).cross(c - a).normalized();
}

// Smallest cosine between a face normal and the returned normals of its vertices.
double min_normal_agreement(const Mesh& m, const Curvatures& cs)
{
  double worst = 1.0;
  for(Face f : faces(m))
  {
    const Vec nf = face_normal(m, f);
    for(Vertex v : vertices_around_face(halfedge(f, m), m))
      worst = std::min(worst, nf.dot(cs[std::size_t(v)].normal));
  }
  return worst;
}

// Largest deviation from an orthonormal, right-handed frame with |k_min| <= |k_max|.
double frame_error(const Curvatures& cs)
{
  double e = 0.0;
  for(const Principal_curvatures& c : cs)
  {
    e = std::max({e, std::abs(c.d_min.norm() - 1), std::abs(c.d_max.norm() - 1), std::abs(c.normal.norm() - 1),
                  std::abs(c.d_min.dot(c.d_max)), std::abs(c.d_min.dot(c.normal)), std::abs(c.d_max.dot(c.normal)),
                  (c.d_min.cross(c.d_max) - c.normal).norm()});
    if(std::abs(c.k_min) > std::abs(c.k_max)) e = std::max(e, 1.0);
  }
  return e;
}

// sum_i K_i A_i (A_i = a third of the incident face areas) and sum_i |K_i| A_i
std::pair<double, double> gauss_bonnet(const Mesh& m, const Curvatures& cs)
{
  std::vector<double> area(num_vertices(m), 0.0);
  for(Face f : faces(m))
  {
    const double a = PMP::face_area(f, m);
    for(Vertex v : vertices_around_face(halfedge(f, m), m)) area[std::size_t(v)] += a / 3.0;
  }
  double s = 0.0, s_abs = 0.0;
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    const double K = cs[i].k_min * cs[i].k_max;
    s += K * area[i];
    s_abs += std::abs(K) * area[i];
  }
  return {s, s_abs};
}

double max_edge_length(const Mesh& m)
{
  double h = 0.0;
  for(auto e : edges(m)) h = std::max(h, PMP::edge_length(halfedge(e, m), m));
  return h;
}

double border_length(const Mesh& m)
{
  double l = 0.0;
  for(auto h : halfedges(m))
    if(is_border(h, m)) l += PMP::edge_length(h, m);
  return l;
}

// Finite-difference check of the shape operator from an independently written unit
// normal field n(q) (defined near the surface): (n(p + e d) - n(p - e d)) / 2e = k d
// + O(e^2) for a principal direction d of curvature k.  Returns the largest error
// relative to max(1, |k|).
double shape_operator_fd_error(const Mesh& m, const Curvatures& cs,
                               const std::function<Vec(const Vec&)>& normal, double eps,
                               std::size_t stride)
{
  double worst = 0.0;
  for(std::size_t i = 0; i < cs.size(); i += stride)
  {
    const Vec p = position(m, i);
    const Principal_curvatures& c = cs[i];
    worst = std::max(worst, (normal(p) - c.normal).norm());
    for(int k = 0; k < 2; ++k)
    {
      const Vec d = k == 0 ? c.d_min : c.d_max;
      const double kappa = k == 0 ? c.k_min : c.k_max;
      const Vec Sd = (normal(p + eps * d) - normal(p - eps * d)) / (2 * eps);
      worst = std::max(worst, (Sd - kappa * d).norm() / std::max(1.0, std::abs(kappa)));
    }
  }
  return worst;
}

// ------------------------------------------------------------------------- sphere

TEST(AnalyticSurfaces, IcosphereTopologyAndCurvature)
{
  const double r = 2.5;
  for(std::size_t level = 0; level <= 4; ++level)
  {
    Mesh m;
    const Curvatures cs = APR::make_icosphere(m, r, level);
    const long p4 = 1L << (2 * level);
    expect_topology(m, 10 * p4 + 2, 20 * p4, 0, 0);
    ASSERT_EQ(cs.size(), num_vertices(m));
    EXPECT_LT(frame_error(cs), 1e-12);
    double dist_err = 0.0, k_err = 0.0;
    for(std::size_t i = 0; i < cs.size(); ++i)
    {
      const Vec p = position(m, i);
      dist_err = std::max(dist_err, std::abs(p.norm() - r));
      k_err = std::max({k_err, std::abs(cs[i].k_min - 1 / r), std::abs(cs[i].k_max - 1 / r),
                        (cs[i].normal - p / r).norm()});
    }
    EXPECT_LT(dist_err, 1e-12);
    EXPECT_LT(k_err, 1e-12);
    const double volume = PMP::volume(m);
    EXPECT_GT(volume, 0.0);
    EXPECT_LT(volume, 4.0 / 3.0 * pi * r * r * r); // inscribed polyhedron
    // vertex normals vs face normals: the icosahedron's angle is 37.4 deg, halving per level
    EXPECT_GT(min_normal_agreement(m, cs), level == 0 ? 0.79 : 0.9);
  }
  // for level >= 1 the axis points are vertices
  Mesh m;
  APR::make_icosphere(m, 1.0, 1);
  int axis_points = 0;
  for(std::size_t i = 0; i < num_vertices(m); ++i)
    if(std::abs(position(m, i).cwiseAbs().maxCoeff() - 1.0) < 1e-14) ++axis_points;
  EXPECT_EQ(axis_points, 6);
}

// On the sphere sum K A_i = A_mesh / r^2.  A flat acute triangle of circumradius rho
// inscribed in the sphere projects centrally onto a spherical triangle larger by the
// factor 1 + 5 rho^2 / (8 r^2) + O(rho^4) (area element t r^2/d^3 averaged over the
// triangle), and rho <= h / sqrt(3) for the longest edge h.  Hence
// 0 < 4 pi - sum < 4 pi * 5 h^2 / (24 r^2) (we allow h^2 / (4 r^2)), and the deficit is
// second order: it shrinks by ~4 per level.
TEST(AnalyticSurfaces, IcosphereGaussBonnet)
{
  const double r = 2.0;
  double previous = 0.0;
  for(std::size_t level = 2; level <= 5; ++level)
  {
    Mesh m;
    const Curvatures cs = APR::make_icosphere(m, r, level);
    const double deficit = 4 * pi - gauss_bonnet(m, cs).first;
    const double h = max_edge_length(m);
    EXPECT_GT(deficit, 0.0);
    EXPECT_LT(deficit, 4 * pi * h * h / (4 * r * r));
    if(level > 2)
    {
      EXPECT_GT(previous / deficit, 3.5);
      EXPECT_LT(previous / deficit, 4.5);
    }
    std::cout << "[ sphere   ] level " << level << " 4pi - sum K A = " << deficit
              << " (bound " << 4 * pi * h * h / (4 * r * r) << ")\n";
    previous = deficit;
  }
}

// ---------------------------------------------------------------------- ellipsoid

Vec ellipsoid_normal(const Vec& q, const Vec& axes)
{
  return q.cwiseQuotient(axes.cwiseProduct(axes)).normalized();
}

std::size_t find_vertex(const Mesh& m, const Vec& p)
{
  for(std::size_t i = 0; i < num_vertices(m); ++i)
    if((position(m, i) - p).norm() < 1e-12) return i;
  return std::size_t(-1);
}

TEST(AnalyticSurfaces, EllipsoidPaperCase)
{
  const double a = 10, b = 1, c = 1;
  Mesh m;
  const auto t0 = std::chrono::steady_clock::now();
  const Curvatures cs = APR::make_ellipsoid(m, a, b, c, 6);
  const double seconds = elapsed_seconds(t0);
  std::cout << "[ ellipsoid] (10,1,1) level 6: " << num_vertices(m) << " vertices, generated in "
            << seconds << " s\n";
  RecordProperty("ellipsoid_level6_seconds", std::to_string(seconds));
  expect_topology(m, 40962, 81920, 0, 0);
  ASSERT_EQ(cs.size(), 40962u);
  EXPECT_LT(frame_error(cs), 1e-12);
  EXPECT_GT(PMP::volume(m), 0.0);
  EXPECT_LT(PMP::volume(m), 4.0 / 3.0 * pi * a * b * c);
  EXPECT_GT(min_normal_agreement(m, cs), 0.99);

  // tip (a,0,0): umbilic, both curvatures a/b^2 = 10
  const std::size_t tip = find_vertex(m, Vec(a, 0, 0));
  ASSERT_NE(tip, std::size_t(-1));
  EXPECT_NEAR(cs[tip].k_min, a / (b * b), 1e-12);
  EXPECT_NEAR(cs[tip].k_max, a / (c * c), 1e-12);
  EXPECT_NEAR(cs[tip].normal.x(), 1.0, 1e-14);
  // (0,b,0): b/a^2 = 0.01 along x, b/c^2 = 1 along z
  const std::size_t side = find_vertex(m, Vec(0, b, 0));
  ASSERT_NE(side, std::size_t(-1));
  EXPECT_NEAR(cs[side].k_min, b / (a * a), 1e-14);
  EXPECT_NEAR(cs[side].k_max, b / (c * c), 1e-14);
  EXPECT_NEAR(std::abs(cs[side].d_min.x()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(cs[side].d_max.z()), 1.0, 1e-12);
  EXPECT_NEAR(cs[side].normal.y(), 1.0, 1e-14);
  // (0,0,c): c/a^2 along x, c/b^2 along y
  const std::size_t top = find_vertex(m, Vec(0, 0, c));
  ASSERT_NE(top, std::size_t(-1));
  EXPECT_NEAR(cs[top].k_min, c / (a * a), 1e-14);
  EXPECT_NEAR(std::abs(cs[top].d_min.x()), 1.0, 1e-12);
  EXPECT_NEAR(cs[top].k_max, c / (b * b), 1e-14);

  // stretch sqrt(k_max / k_min) over the vertices: [1, 10], both ends attained
  double s_min = 1e300, s_max = 0.0;
  for(const Principal_curvatures& pc : cs)
  {
    const double s = std::sqrt(pc.k_max / pc.k_min);
    s_min = std::min(s_min, s); s_max = std::max(s_max, s);
  }
  EXPECT_NEAR(s_min, 1.0, 1e-12);
  EXPECT_NEAR(s_max, 10.0, 1e-10);
}

// Closed forms for the ellipsoid, with h^2 = x^2/a^4 + y^2/b^4 + z^2/c^4:
//   K = 1 / (a^2 b^2 c^2 h^4),   H = (a^2 + b^2 + c^2 - |p|^2) / (2 a^2 b^2 c^2 h^3),
// (check at (a,0,0): h = 1/a, K = a^2/(b^2 c^2), H = a (1/b^2 + 1/c^2) / 2), plus the
// finite-difference shape operator of the implicit normal, on a triaxial ellipsoid.
TEST(AnalyticSurfaces, EllipsoidClosedFormsAndFiniteDifferences)
{
  const Vec axes(3.0, 2.0, 1.0);
  Mesh m;
  const Curvatures cs = APR::make_ellipsoid(m, axes.x(), axes.y(), axes.z(), 3);
  expect_topology(m, 642, 1280, 0, 0);
  EXPECT_LT(frame_error(cs), 1e-12);
  const double abc2 = axes.prod() * axes.prod();
  double implicit_err = 0.0, K_err = 0.0, H_err = 0.0;
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    const Vec p = position(m, i);
    implicit_err = std::max(implicit_err, std::abs(p.cwiseQuotient(axes).squaredNorm() - 1));
    const double h = p.cwiseQuotient(axes.cwiseProduct(axes)).norm();
    const double K = 1 / (abc2 * std::pow(h, 4));
    const double H = (axes.squaredNorm() - p.squaredNorm()) / (2 * abc2 * std::pow(h, 3));
    K_err = std::max(K_err, std::abs(cs[i].k_min * cs[i].k_max - K) / K);
    H_err = std::max(H_err, std::abs(0.5 * (cs[i].k_min + cs[i].k_max) - H) / H);
  }
  EXPECT_LT(implicit_err, 1e-14);
  EXPECT_LT(K_err, 1e-12);
  EXPECT_LT(H_err, 1e-12);
  // e = 1e-5: truncation e^2 |n'''| ~ 1e-9, rounding 1e-16 / e ~ 1e-11
  const double fd = shape_operator_fd_error(m, cs, [&](const Vec& q) { return ellipsoid_normal(q, axes); },
                                            1e-5, 1);
  EXPECT_LT(fd, 1e-7);
  EXPECT_GT(min_normal_agreement(m, cs), 0.9);
}

// Gauss-Bonnet on the (10,1,1) ellipsoid: the vertex-lumped quadrature of K is second
// order in the edge length, so once asymptotic (level >= 4) the error must shrink by 4
// per level (+-0.5); with the constant measured at level 5 (0.079), level 6 must then be
// within 2e-3 of 4 pi relatively (measured 1.6e-3).
TEST(AnalyticSurfaces, EllipsoidGaussBonnet)
{
  double previous = 0.0;
  for(std::size_t level = 3; level <= 6; ++level)
  {
    Mesh m;
    const Curvatures cs = APR::make_ellipsoid(m, 10, 1, 1, level);
    const double error = std::abs(gauss_bonnet(m, cs).first - 4 * pi);
    std::cout << "[ ellipsoid] (10,1,1) level " << level << " |sum K A - 4pi| = " << error << "\n";
    if(level > 4)
    {
      EXPECT_GT(previous / error, 3.5);
      EXPECT_LT(previous / error, 4.5);
    }
    EXPECT_LT(error, 0.2 * 4 * pi);
    if(level == 6) { EXPECT_LT(error, 2e-3 * 4 * pi); }
    previous = error;
  }
}

// -------------------------------------------------------------------------- torus

Vec torus_normal(const Vec& q, double R)
{
  const double rho = std::hypot(q.x(), q.y());
  return Vec(q.x() / rho * (rho - R), q.y() / rho * (rho - R), q.z()).normalized();
}

TEST(AnalyticSurfaces, TorusTopologyAndCurvature)
{
  const double R = 3.0, r = 1.0;
  const std::size_t nu = 48, nv = 24;
  Mesh m;
  const Curvatures cs = APR::make_torus(m, R, r, nu, nv);
  expect_topology(m, long(nu * nv), long(2 * nu * nv), 1, 0);
  EXPECT_LT(frame_error(cs), 1e-12);
  const double volume = PMP::volume(m);
  EXPECT_GT(volume, 0.0);
  EXPECT_LT(volume, 2 * pi * pi * R * r * r);
  EXPECT_GT(volume, 0.95 * 2 * pi * pi * R * r * r);
  EXPECT_GT(min_normal_agreement(m, cs), 0.95);

  double implicit_err = 0.0;
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    const Vec p = position(m, i);
    implicit_err = std::max(implicit_err, std::abs(std::pow(std::hypot(p.x(), p.y()) - R, 2) + p.z() * p.z() - r * r));
    // K = cos v / (r (R + r cos v)) with cos v = (rho - R) / r
    const double cv = (std::hypot(p.x(), p.y()) - R) / r;
    EXPECT_NEAR(cs[i].k_min * cs[i].k_max, cv / (r * (R + r * cv)), 1e-12);
  }
  EXPECT_LT(implicit_err, 1e-12);
  for(std::size_t i = 0; i < nu; ++i)
  {
    const double u = 2 * pi * double(i) / double(nu);
    const Vec parallel(-std::sin(u), std::cos(u), 0);
    // outer equator (j = 0): 1/(R+r) along the parallel, 1/r along the tube
    const Principal_curvatures& outer = cs[i * nv];
    EXPECT_NEAR(outer.k_min, 1 / (R + r), 1e-14);
    EXPECT_NEAR(outer.k_max, 1 / r, 1e-14);
    EXPECT_NEAR(std::abs(outer.d_min.dot(parallel)), 1.0, 1e-14);
    // inner equator (j = nv/2): saddle, -1/(R-r) along the parallel
    const Principal_curvatures& inner = cs[i * nv + nv / 2];
    EXPECT_NEAR(inner.k_min, -1 / (R - r), 1e-14);
    EXPECT_NEAR(inner.k_max, 1 / r, 1e-14);
    EXPECT_NEAR(std::abs(inner.d_min.dot(parallel)), 1.0, 1e-14);
    EXPECT_NEAR(inner.normal.dot(Vec(std::cos(u), std::sin(u), 0)), -1.0, 1e-14);
  }
  EXPECT_LT(shape_operator_fd_error(m, cs, [&](const Vec& q) { return torus_normal(q, R); }, 1e-5, 1), 1e-7);

  // a fat torus (R < 2r): |k| along the parallel exceeds 1/r on the inner equator
  const Curvatures fat = APR::make_torus(m, 1.5, 1.0, 16, 8);
  EXPECT_NEAR(fat[4].k_max, -2.0, 1e-12);
  EXPECT_NEAR(fat[4].k_min, 1.0, 1e-12);
  EXPECT_LT(frame_error(fat), 1e-12);
}

// Gauss-Bonnet: sum K A_i -> 0 (genus 1).  The exact integral vanishes because
// int cos v dv = 0 and the discrete rows cancel the same way to leading order; the
// remainder is an O(h^2) quadrature error: it must shrink by 4 (+-0.5) per refinement,
// stay below 2 % of int |K| dA = 8 pi on the coarsest grid (measured 1.25 %) and so
// below 1e-3 of it on the finest (measured 2e-4).
TEST(AnalyticSurfaces, TorusGaussBonnet)
{
  const double R = 3.0, r = 1.0;
  double previous = 0.0;
  for(std::size_t n = 12; n <= 96; n *= 2)
  {
    Mesh m;
    const Curvatures cs = APR::make_torus(m, R, r, 2 * n, n);
    const auto gb = gauss_bonnet(m, cs);
    std::cout << "[ torus    ] " << 2 * n << " x " << n << " sum K A = " << gb.first
              << ", sum |K| A = " << gb.second << "\n";
    EXPECT_NEAR(gb.second, 8 * pi, 0.1 * 8 * pi);
    EXPECT_LT(std::abs(gb.first), 0.02 * 8 * pi);
    if(n > 12)
    {
      EXPECT_GT(previous / std::abs(gb.first), 3.5);
      EXPECT_LT(previous / std::abs(gb.first), 4.5);
    }
    if(n == 96) { EXPECT_LT(std::abs(gb.first), 1e-3 * 8 * pi); }
    previous = std::abs(gb.first);
  }
}

// --------------------------------------------------------------------- Dupin cyclide

// The parametrization, written again from its definition (independent of the header).
Vec cyclide(double a, double b, double mu, double u, double v)
{
  const double c = std::sqrt(a * a - b * b), D = a - c * std::cos(u) * std::cos(v);
  return Vec((mu * (c - a * std::cos(u) * std::cos(v)) + b * b * std::cos(u)) / D,
             b * std::sin(u) * (a - mu * std::cos(v)) / D,
             b * std::sin(v) * (c * std::cos(u) - mu) / D);
}

// Finite-difference check on the parametrization: positions, tangency of the normal,
// orientation, F = M = 0 (lines of curvature) and the normal curvatures
// k(d) = -II(d, d) along the returned unit directions (II(d_min, d_max) = 0).
// Central differences, e = 1e-4: truncation e^2 |X''''| / 12 ~ 1e-9, rounding
// 1e-16 |X| / e^2 ~ 1e-8.
double cyclide_fd_error(const Mesh& m, const Curvatures& cs, double a, double b, double mu,
                        std::size_t nu, std::size_t nv, std::size_t stride)
{
  const double e = 1e-4;
  double worst = 0.0;
  for(std::size_t k = 0; k < cs.size(); k += stride)
  {
    const std::size_t i = k / nv, j = k % nv;
    const double delta = nv % 4 == 2 ? 0.0 : 0.5; // documented offset
    const double u = 2 * pi * double(i) / double(nu), v = 2 * pi * (double(j) + delta) / double(nv);
    auto X = [&](double du, double dv) { return cyclide(a, b, mu, u + du, v + dv); };
    const Vec p = X(0, 0);
    const Vec Xu = (X(e, 0) - X(-e, 0)) / (2 * e), Xv = (X(0, e) - X(0, -e)) / (2 * e);
    const Vec Xuu = (X(e, 0) - 2 * p + X(-e, 0)) / (e * e), Xvv = (X(0, e) - 2 * p + X(0, -e)) / (e * e);
    const Vec Xuv = (X(e, e) - X(e, -e) - X(-e, e) + X(-e, -e)) / (4 * e * e);
    const Principal_curvatures& c = cs[k];
    const Vec& n = c.normal;
    const double E = Xu.dot(Xu), F = Xu.dot(Xv), G = Xv.dot(Xv);
    const double L = Xuu.dot(n), M = Xuv.dot(n), N = Xvv.dot(n);
    auto coords = [&](const Vec& d) { // d = alpha X_u + beta X_v
      const double du = d.dot(Xu), dv = d.dot(Xv), det = E * G - F * F;
      return std::make_pair((G * du - F * dv) / det, (E * dv - F * du) / det);
    };
    auto II = [&](const Vec& d1, const Vec& d2) {
      const auto c1 = coords(d1), c2 = coords(d2);
      return L * c1.first * c2.first + M * (c1.first * c2.second + c1.second * c2.first) + N * c1.second * c2.second;
    };
    const double scale = std::max(1.0, std::abs(c.k_max));
    worst = std::max({worst, (position(m, k) - p).norm(),
                      std::abs(n.dot(Xu)) / std::sqrt(E), std::abs(n.dot(Xv)) / std::sqrt(G),
                      std::abs(F) / std::sqrt(E * G), std::abs(M) / std::sqrt(E * G) / scale,
                      std::abs(-II(c.d_min, c.d_min) - c.k_min) / scale,
                      std::abs(-II(c.d_max, c.d_max) - c.k_max) / scale,
                      std::abs(II(c.d_min, c.d_max)) / scale});
    if(n.dot(Xu.cross(Xv)) <= 0) worst = std::max(worst, 1.0);
  }
  return worst;
}

std::pair<double, double> stretch_range(const Curvatures& cs)
{
  double lo = 1e300, hi = 0.0;
  for(const Principal_curvatures& c : cs)
  {
    const double s = std::sqrt(std::abs(c.k_max) / std::abs(c.k_min));
    lo = std::min(lo, s); hi = std::max(hi, s);
  }
  return {lo, hi};
}

// No vertex lies on the parabolic circles v = +-pi/2: |cos v_j| >= sin(pi / (2 nv)) for
// the documented offsets, so stretch^2 <= max|k| (a + mu) / sin(pi / (2 nv)), with
// max|k| <= 1 / min(mu - c, a - mu).
double cyclide_stretch_bound(const APR::Dupin_cyclide_parameters& p, std::size_t nv)
{
  return std::sqrt((p.a + p.mu) / std::min(p.mu - p.c(), p.a - p.mu) / std::sin(pi / (2.0 * double(nv))));
}

TEST(AnalyticSurfaces, DupinCyclideBenchmarkInput)
{
  const APR::Dupin_cyclide_parameters p = APR::dupin_cyclide_default_parameters();
  const std::size_t n = 360;
  Mesh m;
  const auto t0 = std::chrono::steady_clock::now();
  const Curvatures cs = APR::make_dupin_cyclide(m, p, n, n);
  const double seconds = elapsed_seconds(t0);
  std::cout << "[ cyclide  ] 360 x 360: " << num_vertices(m) << " vertices, " << num_faces(m)
            << " faces, generated in " << seconds << " s\n";
  RecordProperty("cyclide_360_seconds", std::to_string(seconds));
  expect_topology(m, 129600, 259200, 1, 0);
  EXPECT_LT(frame_error(cs), 1e-12);
  EXPECT_GT(PMP::volume(m), 0.0);
  EXPECT_GT(min_normal_agreement(m, cs), 0.99);

  // the paper's stretch range [1, 18] (Fig. 1, Table 2), on the vertices
  const auto s = stretch_range(cs);
  std::cout << "[ cyclide  ] default (a,b,mu) = (" << p.a << "," << p.b << "," << p.mu
            << "): vertex stretch sqrt(|k_max|/|k_min|) in [" << s.first << ", " << s.second << "]\n";
  EXPECT_GE(s.first, 1.0);
  EXPECT_LT(s.first, 1.001);
  EXPECT_GT(s.second, 17.0);
  EXPECT_LT(s.second, 19.0);

  EXPECT_LT(cyclide_fd_error(m, cs, p.a, p.b, p.mu, n, n, 101), 1e-5);
  const auto gb = gauss_bonnet(m, cs);
  std::cout << "[ cyclide  ] 360 x 360 sum K A = " << gb.first << ", sum |K| A = " << gb.second << "\n";
  EXPECT_NEAR(gb.second, 8 * pi, 1e-3 * 8 * pi); // int |K| = 8 pi on any ring cyclide
  EXPECT_LT(std::abs(gb.first), 1e-3 * 8 * pi);
}

// Gauss-Bonnet convergence (second order) and the torus limit c -> 0 (b = a).
TEST(AnalyticSurfaces, DupinCyclideGaussBonnetAndFiniteDifferences)
{
  const APR::Dupin_cyclide_parameters p = APR::dupin_cyclide_default_parameters();
  double previous = 0.0;
  for(std::size_t n = 30; n <= 240; n *= 2)
  {
    Mesh m;
    const Curvatures cs = APR::make_dupin_cyclide(m, p, n, n);
    const auto gb = gauss_bonnet(m, cs);
    std::cout << "[ cyclide  ] " << n << " x " << n << " sum K A = " << gb.first
              << ", sum |K| A = " << gb.second << "\n";
    EXPECT_LT(std::abs(gb.first), 0.05 * 8 * pi);
    // no vertex on the parabolic circles: |cos v_j| >= sin(pi / (2 nv)), so
    // stretch^2 <= max|k| (a + mu) / sin(pi / (2 nv)) with max|k| <= 1/min(mu - c, a - mu)
    EXPECT_LT(stretch_range(cs).second, cyclide_stretch_bound(p, n));
    if(n > 30)
    {
      EXPECT_GT(previous / std::abs(gb.first), 3.0);
      EXPECT_LT(previous / std::abs(gb.first), 5.0);
    }
    previous = std::abs(gb.first);
    if(n == 60)
    {
      EXPECT_LT(cyclide_fd_error(m, cs, p.a, p.b, p.mu, n, n, 1), 1e-5);
      EXPECT_GT(PMP::volume(m), 0.0);
      EXPECT_GT(min_normal_agreement(m, cs), 0.9);
    }
  }
  for(std::size_t nv : {44, 45, 46, 47}) // the four residues of nv mod 4
  {
    Mesh m;
    EXPECT_LT(stretch_range(APR::make_dupin_cyclide(m, p, 8, nv)).second, cyclide_stretch_bound(p, nv));
  }
  // a cyclide with b = a (c = 0) is excluded by the precondition; nearly so it is the torus
  // R = a, r = mu: compare curvature products with the torus at the same parameters.
  Mesh m;
  const Curvatures cs = APR::make_dupin_cyclide(m, 1.0, 1.0 - 1e-12, 0.5, 8, 8);
  for(std::size_t k = 0; k < cs.size(); ++k)
  {
    const double v = 2 * pi * (double(k % 8) + 0.5) / 8.0, cv = -std::cos(v); // torus angle pi - v
    EXPECT_NEAR(cs[k].k_min * cs[k].k_max, cv / (0.5 * (1.0 + 0.5 * cv)), 1e-5);
  }
}

// Smallest distance between two facing parts of the surface: vertex pairs whose
// segment leaves both along their normals (within 8.1 degrees), brute force.
double facing_gap(const Mesh& m, const Curvatures& cs)
{
  double gap = 1e300;
  const std::size_t nvert = cs.size();
  std::vector<Vec> pts(nvert);
  for(std::size_t i = 0; i < nvert; ++i) pts[i] = position(m, i);
  for(std::size_t i = 0; i < nvert; ++i)
    for(std::size_t j = i + 1; j < nvert; ++j)
    {
      if(cs[i].normal.dot(cs[j].normal) > -0.99) continue;
      const Vec d = pts[j] - pts[i];
      const double l = d.norm();
      if(d.dot(cs[i].normal) < 0.99 * l || -d.dot(cs[j].normal) < 0.99 * l) continue;
      gap = std::min(gap, l);
    }
  return gap;
}

TEST(AnalyticSurfaces, DupinCyclideCloseSheets)
{
  const APR::Dupin_cyclide_parameters p = APR::dupin_cyclide_close_sheets_parameters();
  // the inner equator v = 0 is the circle of centre (c,0,0) and radius a - mu
  EXPECT_NEAR((cyclide(p.a, p.b, p.mu, 0, 0) - cyclide(p.a, p.b, p.mu, pi, 0)).norm(), p.hole_diameter(), 1e-14);
  // (u and u + pi are not opposite on it, except for u = 0; by the symmetry v -> -v the
  // normal there lies in z = 0, orthogonal to the circle: opposite points face each other)
  for(double u = 0; u < 2 * pi; u += 0.1)
    EXPECT_NEAR((cyclide(p.a, p.b, p.mu, u, 0) - Vec(p.c(), 0, 0)).norm(), p.a - p.mu, 1e-14);
  const std::size_t n = 80;
  Mesh m;
  const Curvatures cs = APR::make_dupin_cyclide(m, p, n, n);
  expect_topology(m, long(n * n), long(2 * n * n), 1, 0);
  EXPECT_GT(PMP::volume(m), 0.0);
  EXPECT_LT(cyclide_fd_error(m, cs, p.a, p.b, p.mu, n, n, 1), 1e-5);
  double x_min = 1e300, x_max = -1e300;
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    x_min = std::min(x_min, position(m, i).x()); x_max = std::max(x_max, position(m, i).x());
  }
  const double gap = facing_gap(m, cs);
  std::cout << "[ cyclide  ] close sheets (a,b,mu) = (" << p.a << "," << p.b << "," << p.mu
            << "): hole diameter " << p.hole_diameter() << ", measured facing gap " << gap
            << " on 80 x 80, x-extent " << x_max - x_min << "\n";
  RecordProperty("close_sheets_measured_gap", std::to_string(gap));
  EXPECT_NEAR(p.hole_diameter(), 0.04, 1e-12);
  // vertices sit half a step off the inner equator, where the sheets open up slightly;
  // a chord off a diameter by up to 8.1 degrees is shorter by at most cos(8.1) = 0.99
  EXPECT_GT(gap, p.hole_diameter() * 0.99);
  EXPECT_LT(gap, p.hole_diameter() * 1.1);
  EXPECT_LT(gap, 0.02 * (x_max - x_min));
  const auto s = stretch_range(cs);
  std::cout << "[ cyclide  ] close sheets vertex stretch (80 x 80) in [" << s.first << ", " << s.second << "]\n";

  // the default cyclide's facing gap is its hole diameter too
  const APR::Dupin_cyclide_parameters q = APR::dupin_cyclide_default_parameters();
  const Curvatures cq = APR::make_dupin_cyclide(m, q, n, n);
  const double gap_q = facing_gap(m, cq);
  EXPECT_GT(gap_q, q.hole_diameter() * 0.99);
  EXPECT_LT(gap_q, q.hole_diameter() * 1.01);
}

// ------------------------------------------------------------------------ cylinder

TEST(AnalyticSurfaces, OpenCylinder)
{
  const double r = 2.0, h = 3.0;
  const std::size_t nt = 24, nz = 6;
  Mesh m;
  const Curvatures cs = APR::make_open_cylinder(m, r, h, nt, nz);
  expect_topology(m, long(nt * (nz + 1)), long(2 * nt * nz), 0, 2);
  EXPECT_LT(frame_error(cs), 1e-12);
  const double chord = 2 * r * std::sin(pi / double(nt));
  EXPECT_NEAR(PMP::area(m), double(nt) * chord * h, 1e-12);
  EXPECT_NEAR(border_length(m), 2 * double(nt) * chord, 1e-12);
  EXPECT_GT(min_normal_agreement(m, cs), 0.99);
  double z_min = 1e300, z_max = -1e300;
  for(std::size_t i = 0; i < cs.size(); ++i)
  {
    const Vec p = position(m, i);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), r, 1e-14);
    z_min = std::min(z_min, p.z()); z_max = std::max(z_max, p.z());
    EXPECT_EQ(cs[i].k_min, 0.0);
    EXPECT_NEAR(cs[i].k_max, 1 / r, 1e-15);
    EXPECT_NEAR(std::abs(cs[i].d_min.z()), 1.0, 1e-15);
  }
  EXPECT_NEAR(z_min, -h / 2, 1e-15);
  EXPECT_NEAR(z_max, h / 2, 1e-15);
  auto normal = [](const Vec& q) { return Vec(q.x(), q.y(), 0).normalized(); };
  EXPECT_LT(shape_operator_fd_error(m, cs, normal, 1e-5, 1), 1e-7);
}

// ------------------------------------------------------------------ planar domains

// all vertices at z = 0 and every face counter-clockwise seen from +z
void expect_planar_ccw(const Mesh& m)
{
  for(Vertex v : vertices(m)) EXPECT_EQ(m.point(v).z(), 0.0);
  for(Face f : faces(m)) EXPECT_NEAR(face_normal(m, f).z(), 1.0, 1e-14);
}

double min_angle_degrees(const Mesh& m)
{
  double worst = 180.0;
  for(auto h : halfedges(m))
  {
    if(is_border(h, m)) continue;
    const Vec p = to_vec(m.point(target(h, m)));
    const Vec a = to_vec(m.point(source(h, m))) - p, b = to_vec(m.point(target(next(h, m), m))) - p;
    worst = std::min(worst, std::acos(a.normalized().dot(b.normalized())) * 180 / pi);
  }
  return worst;
}

TEST(AnalyticSurfaces, PlanarRectangle)
{
  Mesh m;
  APR::make_planar_rectangle(m, 3.0, 2.0, 6, 4);
  expect_topology(m, 35, 48, 0, 1);
  expect_planar_ccw(m);
  EXPECT_NEAR(PMP::area(m), 6.0, 1e-14);
  EXPECT_NEAR(border_length(m), 10.0, 1e-13);
  EXPECT_NEAR(min_angle_degrees(m), 45.0, 1e-9); // square cells, alternating diagonals
  EXPECT_EQ(position(m, 34), Vec(3.0, 2.0, 0.0)); // vertex (i, j) has index i*(ny+1) + j
  EXPECT_EQ(position(m, 5), Vec(0.5, 0.0, 0.0));
}

TEST(AnalyticSurfaces, PlanarAnnulus)
{
  const double r_in = 1.0, r_out = 2.0;
  const std::size_t n_r = 4, n_t = 32;
  Mesh m;
  APR::make_planar_annulus(m, r_in, r_out, n_r, n_t);
  expect_topology(m, long((n_r + 1) * n_t), long(2 * n_r * n_t), 0, 2);
  expect_planar_ccw(m);
  const double polygon_area = 0.5 * double(n_t) * std::sin(2 * pi / double(n_t)) * (r_out * r_out - r_in * r_in);
  EXPECT_NEAR(PMP::area(m), polygon_area, 1e-13);
  EXPECT_NEAR(border_length(m), 2 * double(n_t) * std::sin(pi / double(n_t)) * (r_in + r_out), 1e-13);
  EXPECT_GT(min_angle_degrees(m), 30.0);
}

TEST(AnalyticSurfaces, PlanarDomainWithHole)
{
  const double s = 2.0;
  for(std::size_t n = 1; n <= 3; ++n)
  {
    Mesh m;
    APR::make_planar_domain_with_hole(m, s, n);
    const long side = long(8 * n + 1);
    // full grid minus the vertices used only by the removed quadrant / the hole
    const long V = side * side - long(16 * n * n) - long((2 * n - 1) * (2 * n - 1));
    expect_topology(m, V, long(88 * n * n), 0, 2);
    expect_planar_ccw(m);
    EXPECT_NEAR(PMP::area(m), 2.75 * s * s, 1e-12);
    EXPECT_NEAR(border_length(m), 10.0 * s, 1e-12);
    EXPECT_NEAR(min_angle_degrees(m), 45.0, 1e-9);
    for(Face f : faces(m)) // no face in the hole or in the removed quadrant
    {
      Vec g = Vec::Zero();
      for(Vertex v : vertices_around_face(halfedge(f, m), m)) g += to_vec(m.point(v)) / 3.0;
      EXPECT_FALSE(g.x() > s && g.y() > s);
      EXPECT_FALSE(g.x() > s / 4 && g.x() < 3 * s / 4 && g.y() > s / 4 && g.y() < 3 * s / 4);
    }
  }
}

// -------------------------------------------------------------- other FaceGraph

TEST(AnalyticSurfaces, PolyhedronOutputMatchesSurfaceMesh)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  Polyhedron P;
  Mesh m;
  APR::make_torus(P, 3.0, 1.0, 12, 8);
  const Curvatures cs = APR::make_torus(m, 3.0, 1.0, 12, 8);
  ASSERT_TRUE(P.is_valid() && CGAL::is_valid_polygon_mesh(P));
  EXPECT_TRUE(P.is_closed());
  EXPECT_EQ(P.size_of_vertices(), num_vertices(m));
  EXPECT_EQ(P.size_of_facets(), num_faces(m));
  std::size_t i = 0;
  for(auto v : vertices(P)) EXPECT_EQ(to_vec(v->point()), position(m, i++));
  // refilling a non-empty mesh clears it first
  APR::make_icosphere(P, 1.0, 1);
  EXPECT_EQ(P.size_of_vertices(), 42u);
  EXPECT_GT(PMP::volume(P), 0.0);
  APR::make_planar_domain_with_hole(P, 1.0, 1);
  EXPECT_NEAR(PMP::area(P), 2.75, 1e-14);
}

} // namespace
