// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the mesh generation stage (paper Sec. 4.3): the dual of the restricted
// anisotropic Voronoi diagram, computed on a labelled refinement, with topology control.
// Sites are made here (coarse grids, farthest-point sampling in the metric) since the
// optimizer is tested elsewhere.

// Surface_mesh first: Triangle_mesh_surface_traits.h calls CGAL::face() by qualified name
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Embedding_6d_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Restricted_voronoi_dual.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/curvature_tensor.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/input_defects.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include <gtest/gtest.h>

#include "data_set_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef APR::Triangle_mesh_surface_traits<Mesh> Traits;
typedef Traits::Location Location;
typedef Eigen::Matrix3d Matrix3;
typedef Eigen::Vector3d Vector3;
const double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------ test surfaces

Mesh soup_to_mesh(const std::vector<Point>& pts, const std::vector<std::array<std::size_t, 3> >& tris)
{
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(pts, tris, m);
  return m;
}

// a (u, v) grid over [0,1]^2 mapped by f; periodic directions are closed up
Mesh make_param_grid(int nu, int nv, bool wrap_u, bool wrap_v, const std::function<Point(double, double)>& f)
{
  const int pu = wrap_u ? nu : nu + 1, pv = wrap_v ? nv : nv + 1;
  std::vector<Point> pts;
  for(int j = 0; j < pv; ++j)
    for(int i = 0; i < pu; ++i) pts.push_back(f(double(i) / nu, double(j) / nv));
  auto id = [&](int i, int j) { return std::size_t((j % pv) * pu + (i % pu)); };
  std::vector<std::array<std::size_t, 3> > tris;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      tris.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      tris.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return soup_to_mesh(pts, tris);
}

Point torus_point(double R, double r, double u, double v)
{
  const double a = 2 * kPi * u, b = 2 * kPi * v;
  return Point((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
}

Mesh make_torus(int nu, int nv, double R, double r)
{
  return make_param_grid(nu, nv, true, true, [&](double u, double v) { return torus_point(R, r, u, v); });
}

// icosphere of radius 1 (level k: 20 4^k faces), optionally scaled along x
Mesh make_icosphere(int level, double ax = 1.0)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vector3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3> > f = {
    {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6},
    {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10},
    {8, 6, 7}, {9, 8, 1}};
  for(auto& q : p) q.normalize();
  for(int l = 0; l < level; ++l)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      return mid[key] = p.size() - 1; };
    std::vector<std::array<std::size_t, 3> > g;
    for(const auto& tr : f)
    {
      const std::size_t a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      g.push_back({{tr[0], a, c}}); g.push_back({{tr[1], b, a}}); g.push_back({{tr[2], c, b}}); g.push_back({{a, b, c}});
    }
    f.swap(g);
  }
  std::vector<Point> pts;
  for(const auto& q : p) pts.push_back(Point(ax * q.x(), q.y(), q.z()));
  Mesh m = soup_to_mesh(pts, f);
  if(!PMP::is_outward_oriented(m)) PMP::reverse_face_orientations(m);
  return m;
}

// ------------------------------------------------------------------ sites

struct Sites
{
  std::vector<Point> points;
  std::vector<Location> locations;
};

Sites project_sites(const Traits& traits, const std::vector<Point>& pts)
{
  Sites s;
  for(const Point& p : pts)
  {
    const auto pl = traits.project(p);
    s.points.push_back(pl.first);
    s.locations.push_back(pl.second);
  }
  return s;
}

Vector3 eig(const Point& p) { return Vector3(p.x(), p.y(), p.z()); }

// farthest-point sampling of the mesh vertices in the guarded metric at the candidate
// vertex (particles facing away are never close): well-spaced sites in the metric
template <class Metric>
Sites farthest_point_sites(const Mesh& m, const Traits& traits, const Metric& metric, std::size_t n)
{
  std::vector<Vector3> pos, nrm;
  std::vector<Matrix3> G;
  for(auto v : vertices(m))
  {
    const auto pl = traits.project(m.point(v));
    pos.push_back(eig(m.point(v)));
    const Vector3 nv = eig(Point(CGAL::ORIGIN + PMP::compute_vertex_normal(v, m)));
    nrm.push_back(nv);
    G.push_back(APR::internal::guarded_metric(Matrix3(metric(pl.second, pl.first)), nv));
  }
  std::vector<double> d(pos.size(), std::numeric_limits<double>::infinity());
  std::vector<Point> chosen;
  std::size_t next = 0;
  for(std::size_t k = 0; k < n; ++k)
  {
    chosen.push_back(Point(pos[next].x(), pos[next].y(), pos[next].z()));
    const std::size_t c = next;
    double best = -1;
    for(std::size_t i = 0; i < pos.size(); ++i)
    {
      if(nrm[i].dot(nrm[c]) > 0)
      {
        const Vector3 e = pos[i] - pos[c];
        d[i] = std::min(d[i], e.dot(G[i] * e));
      }
      if(d[i] > best) { best = d[i]; next = i; }
    }
  }
  return project_sites(traits, chosen);
}

// ------------------------------------------------------------------ checks

struct Topology
{
  std::size_t components = 0;
  std::vector<std::pair<long, int> > per_component;   // (Euler characteristic, boundary loops), sorted
};

Topology topology(const Mesh& m)
{
  Topology t;
  auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  t.components = PMP::connected_components(m, fcc);
  std::vector<long> chi(t.components, 0);
  std::vector<int> loops(t.components, 0);
  for(auto f : faces(m)) chi[get(fcc, f)] += 1;
  for(auto e : edges(m))
  {
    auto h = halfedge(e, m);
    chi[get(fcc, face(is_border(h, m) ? opposite(h, m) : h, m))] -= 1;
  }
  for(auto v : vertices(m))
    if(halfedge(v, m) != Mesh::null_halfedge())
    {
      auto h = halfedge(v, m);
      if(is_border(h, m)) h = opposite(h, m);
      chi[get(fcc, face(h, m))] += 1;
    }
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(m, std::back_inserter(cycles));
  for(auto h : cycles) ++loops[get(fcc, face(opposite(h, m), m))];
  for(std::size_t c = 0; c < t.components; ++c) t.per_component.push_back(std::make_pair(chi[c], loops[c]));
  std::sort(t.per_component.begin(), t.per_component.end());
  return t;
}

// everything the output promises, checked independently of the library's own checks
void expect_valid_dual(const Mesh& in, const Traits& traits, const Mesh& out, std::size_t nsites)
{
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(out));
  ASSERT_TRUE(CGAL::is_triangle_mesh(out));
  EXPECT_EQ(num_vertices(out), nsites);
  std::vector<Mesh::Halfedge_index> nm;
  PMP::non_manifold_vertices(out, std::back_inserter(nm));
  EXPECT_TRUE(nm.empty());
  for(auto v : vertices(out)) EXPECT_FALSE(out.is_isolated(v));
  std::set<std::array<int, 3> > seen;
  std::size_t flipped = 0, degenerate = 0, duplicate = 0;
  for(auto f : faces(out))
  {
    std::array<int, 3> key;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, out), out)) key[k++] = int(v);
    std::sort(key.begin(), key.end());
    if(!seen.insert(key).second) ++duplicate;
    if(PMP::is_degenerate_triangle_face(f, out)) { ++degenerate; continue; }
    const auto n = PMP::compute_face_normal(f, out);
    auto h = halfedge(f, out);
    const Point a = out.point(source(h, out)), b = out.point(target(h, out)), c = out.point(target(next(h, out), out));
    const Point g = CGAL::centroid(a, b, c);
    const auto pl = traits.project(g);
    const Vector3& ni = traits.normal(pl.second);
    if(!(n.x() * ni.x() + n.y() * ni.y() + n.z() * ni.z() > 0)) ++flipped;
  }
  EXPECT_EQ(duplicate, 0u);
  EXPECT_EQ(degenerate, 0u);
  EXPECT_EQ(flipped, 0u);
  const Topology ti = topology(in), to = topology(out);
  EXPECT_EQ(to.components, ti.components);
  EXPECT_EQ(to.per_component, ti.per_component);
}

template <class Metric>
APR::internal::Dual_statistics run_dual(const Traits& traits, const Metric& metric, Sites& s, Mesh& out,
                                        const APR::internal::Dual_options& opt = APR::internal::Dual_options())
{
  return APR::internal::restricted_voronoi_dual(traits, metric, s.points, s.locations, out, opt);
}

void report(const char* name, const APR::internal::Dual_statistics& st, std::size_t nsites)
{
  std::cout << "[dual] " << name << ": sites " << nsites << " triangles " << st.triangles << " refined faces "
            << st.refined_faces << " (min/mean per region " << st.min_faces_per_region << "/" << st.mean_faces_per_region
            << ") inserted " << st.inserted_particles << " k>=4 " << st.junctions_of_degree_4_or_more << " flips "
            << st.flips << " moves " << st.smoothing_moves << " t_ref " << st.time_refinement << " t_lab "
            << st.time_labelling << " t_dual " << st.time_dual << " t_post " << st.time_post
            << (st.post_pass_reverted ? " (smoothing undone)" : "") << (st.valid ? "" : " FAILED: ") << st.failure << std::endl;
}

// ------------------------------------------------------------------ tests

TEST(Dual, SphereIsotropic)
{
  const Mesh in = make_icosphere(4);            // 5120 faces
  const Traits traits(in);
  Mesh coarse = make_icosphere(2);              // 162 sites
  std::vector<Point> pts(coarse.points().begin(), coarse.points().end());
  Sites s = project_sites(traits, pts);
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  report("sphere", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  EXPECT_EQ(st.inserted_particles, 0u);
  EXPECT_EQ(s.points.size(), 162u);
  expect_valid_dual(in, traits, out, s.points.size());
  // the dual of a well-spaced sampling of a sphere: V - E + F = 2 with F = 2V - 4
  EXPECT_EQ(num_faces(out), 2 * num_vertices(out) - 4);
}

typedef APR::internal::Labelled_refinement<Traits, APR::Uniform_metric_field, CGAL::Sequential_tag> Uniform_refinement;

// refines `lr` for the sites `s` as restricted_voronoi_dual() does (about 20 small faces
// per cell, no features) and labels it
void refine_and_label(Uniform_refinement& lr, const Sites& s)
{
  std::string failure;
  ASSERT_TRUE(lr.build(failure)) << failure;
  lr.set_sites(s.points, s.locations);
  const double cell = lr.metric_area() / double(s.points.size());
  ASSERT_TRUE(lr.refine_to(cell / 20, 0.6 * std::sqrt(cell), 1000000));
  ASSERT_TRUE(lr.separate_sites(1000000, failure)) << failure;
  lr.compute_classification_data();
  lr.label_all();
}

TEST(Dual, BruteForceReferenceEqualsFrontPropagation)
{
  const Mesh in = make_icosphere(3);            // 1280 faces
  const Traits traits(in);
  const APR::Uniform_metric_field metric(Matrix3(Eigen::Vector3d(4.0, 1.0, 0.25).asDiagonal()));
  Sites s = farthest_point_sites(in, traits, metric, 60);
  Uniform_refinement lr(traits, metric);
  ASSERT_NO_FATAL_FAILURE(refine_and_label(lr, s));
  const int nt = int(lr.number_of_triangles());
  // the brute-force cells, and their part connected to their site (Yan et al. take that
  // component; the rest is a disconnected piece that the front propagation gives away)
  std::vector<int> brute(nt);
  for(int t = 0; t < nt; ++t) brute[t] = lr.nearest_site_brute_force(t);
  auto connected_to_site = [&](const std::vector<int>& label) {
    std::vector<char> reached(nt, 0);
    for(std::size_t si = 0; si < lr.number_of_sites(); ++si)
    {
      const int site = int(si);
      std::vector<int> stack(1, lr.site_face(site));
      if(label[stack[0]] != site) continue;
      reached[stack[0]] = 1;
      while(!stack.empty())
      {
        const int t = stack.back(); stack.pop_back();
        for(int k = 0; k < 3; ++k)
        {
          const int u = lr.neighbor(t, k) / 3;
          if(lr.neighbor(t, k) >= 0 && !reached[u] && label[u] == site) { reached[u] = 1; stack.push_back(u); }
        }
      }
    }
    return reached; };
  const std::vector<char> rooted = connected_to_site(brute);
  std::size_t differ = 0, pieces = 0;
  for(int t = 0; t < nt; ++t)
  {
    if(!rooted[t]) { ++pieces; continue; }
    if(lr.label(t) != brute[t]) ++differ;
  }
  const std::vector<char> fast_connected = connected_to_site(lr.labels());
  std::cout << "[dual] brute force: " << nt << " faces, " << differ << " differ where the brute-force cell is "
            << "connected to its site, " << pieces << " in disconnected pieces" << std::endl;
  EXPECT_GT(nt, 60 * 10);
  EXPECT_EQ(differ, 0u);
  EXPECT_LE(pieces, std::size_t(nt / 200));
  EXPECT_EQ(std::count(fast_connected.begin(), fast_connected.end(), 1), nt);   // every fast region connected
}

TEST(Dual, SiteMovedToItsCellCentroidKeepsTheLabelsExact)
{
  // the topology control's answer to a dual triangle folded next to a feature: one step of
  // Lloyd's relaxation of its surface particle (move_sites_to_region_centroids()).  Site 5
  // is pushed most of the way to its nearest neighbour, so its cell is lopsided and its
  // centroid far
  const Mesh in = make_icosphere(3);
  const Traits traits(in);
  const APR::Uniform_metric_field metric(Matrix3(Eigen::Vector3d(4.0, 1.0, 0.25).asDiagonal()));
  Sites s = farthest_point_sites(in, traits, metric, 60);
  std::vector<Point> pts = s.points;
  std::size_t nearest = 0;   // site 0 is not site 5
  for(std::size_t i = 1; i < pts.size(); ++i)
    if(i != 5 && CGAL::squared_distance(pts[i], pts[5]) < CGAL::squared_distance(pts[nearest], pts[5])) nearest = i;
  pts[5] = CGAL::barycenter(pts[5], 0.3, pts[nearest], 0.7);
  s = project_sites(traits, pts);
  Uniform_refinement lr(traits, metric);
  ASSERT_NO_FATAL_FAILURE(refine_and_label(lr, s));
  const int nt = int(lr.number_of_triangles());
  // the centroid of cell 5 (weighted by metric area) and its distance to the site
  Vector3 c = Vector3::Zero();
  double a = 0.0;
  std::vector<char> in_cell(nt, 0);
  for(int t = 0; t < nt; ++t)
    if(lr.label(t) == 5) { in_cell[t] = 1; c += lr.metric_area(t) * lr.centroid(t); a += lr.metric_area(t); }
  c /= a;
  const Matrix3 M = lr.site_metric(5);
  auto to_centroid = [&](const Vector3& p) { return std::sqrt((p - c).dot(M * (p - c))); };
  const double before = to_centroid(lr.site(5));
  EXPECT_EQ(lr.move_sites_to_region_centroids({5}), 1u);
  // the site sits at the centroid of a triangle of its old cell, the closest to c
  int at = -1;
  for(int t = 0; t < nt; ++t) if((lr.centroid(t) - lr.site(5)).norm() < 1e-12) at = t;
  ASSERT_GE(at, 0);
  EXPECT_TRUE(in_cell[at]);
  for(int t = 0; t < nt; ++t)
    if(in_cell[t]) EXPECT_LE(to_centroid(lr.centroid(at)), to_centroid(lr.centroid(t)) + 1e-12);
  EXPECT_LT(to_centroid(lr.site(5)), before);   // 0.056 against 0.098
  // every triangle labelled, every region connected and holding its site, and the labels
  // updated locally those of a labelling from scratch, up to the few triangles where the
  // front propagation gives away pieces cut off from their site
  const std::vector<int> updated = lr.labels();
  EXPECT_EQ(std::count(updated.begin(), updated.end(), -1), 0);
  std::vector<char> reached(nt, 0);
  for(std::size_t site = 0; site < lr.number_of_sites(); ++site)
  {
    std::vector<int> stack(1, lr.site_face(int(site)));
    ASSERT_EQ(updated[stack[0]], int(site));
    reached[stack[0]] = 1;
    while(!stack.empty())
    {
      const int t = stack.back(); stack.pop_back();
      for(int k = 0; k < 3; ++k)
      {
        const int u = lr.neighbor(t, k) / 3;
        if(lr.neighbor(t, k) >= 0 && !reached[u] && updated[u] == int(site)) { reached[u] = 1; stack.push_back(u); }
      }
    }
  }
  EXPECT_EQ(std::count(reached.begin(), reached.end(), 1), nt);
  lr.label_all();
  int differ = 0;
  for(int t = 0; t < nt; ++t) differ += updated[t] != lr.label(t);
  std::cout << "[dual] moved site: " << differ << " of " << nt << " labels differ from a labelling from scratch" << std::endl;
  EXPECT_LE(differ, nt / 500);
}

TEST(Dual, Torus)
{
  const Mesh in = make_torus(96, 32, 1.0, 0.35);
  const Traits traits(in);
  std::vector<Point> pts;
  for(int j = 0; j < 9; ++j)
    for(int i = 0; i < 24; ++i) pts.push_back(torus_point(1.0, 0.35, (i + 0.5 * (j % 2)) / 24.0, j / 9.0));
  Sites s = project_sites(traits, pts);
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  report("torus", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  EXPECT_EQ(num_faces(out), 2 * num_vertices(out));   // genus 1: F = 2V
}

TEST(Dual, OpenCylinderKeepsItsTwoBoundaryLoops)
{
  const double H = 2.0;
  const Mesh in = make_param_grid(64, 40, true, false, [&](double u, double v) {
    return Point(std::cos(2 * kPi * u), std::sin(2 * kPi * u), H * v); });
  const Traits traits(in);
  std::vector<Point> pts;
  for(int j = 0; j < 7; ++j)
    for(int i = 0; i < 20; ++i)
    {
      const double a = 2 * kPi * (i + 0.5 * (j % 2)) / 20.0;
      pts.push_back(Point(std::cos(a), std::sin(a), H * (0.04 + 0.92 * j / 6.0)));
    }
  Sites s = project_sites(traits, pts);
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  report("cylinder", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(out, std::back_inserter(cycles));
  EXPECT_EQ(cycles.size(), 2u);
}

// a hexagonal lattice, uniform in the metric diag(S^2, 1, 0): spacing d / S along x
std::vector<Point> stretched_lattice(double S, double d, const std::function<bool(double, double)>& inside)
{
  std::vector<Point> pts;
  const double dy = d * std::sqrt(3.0) / 2.0;
  for(int j = 0; j * dy <= 2.0; ++j)
    for(int i = 0; i * d / S <= 2.0; ++i)
    {
      const double x = -1.0 + (i + 0.5 * (j % 2)) * d / S, y = -1.0 + j * dy;
      if(inside(x, y)) pts.push_back(Point(x, y, 0));
    }
  return pts;
}

TEST(Dual, PlanarSquareStretched)
{
  const double S = 8.0;
  const Mesh in = make_param_grid(32, 32, false, false, [](double u, double v) { return Point(2 * u - 1, 2 * v - 1, 0); });
  const Traits traits(in);
  const APR::Uniform_metric_field metric(APR::internal::lift_planar_tensor(S * S, 0.0, 1.0));
  Sites s = project_sites(traits, stretched_lattice(S, 0.2, [](double x, double y) {
    return std::abs(x) < 0.98 && std::abs(y) < 0.98; }));
  const std::size_t n = s.points.size();
  Mesh out;
  const auto st = run_dual(traits, metric, s, out);
  report("square S=8", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  EXPECT_EQ(s.points.size(), n + st.inserted_particles);
  // the refinement follows the metric: faces are S times thinner along x than along y
  EXPECT_GT(st.refined_faces, 20 * n / 2);
  // in the metric, the dual triangles of a lattice uniform in that metric are nearly equilateral
  double gmin = 1, gsum = 0;
  for(auto f : faces(out))
  {
    auto h = halfedge(f, out);
    const Vector3 a = eig(out.point(source(h, out))), b = eig(out.point(target(h, out))),
                  c = eig(out.point(target(next(h, out), out)));
    const double g = APR::internal::metric_quality(a, b, c, APR::internal::lift_planar_tensor(S * S, 0, 1)
                                                   + Matrix3(Eigen::Vector3d(0, 0, S * S).asDiagonal()));
    gmin = std::min(gmin, g); gsum += g;
  }
  std::cout << "[dual] square S=8: G_min " << gmin << " G_avg " << gsum / num_faces(out) << std::endl;
  EXPECT_GT(gsum / num_faces(out), 0.85);
}

// Under a stretch of 50 the faces of a 16 x 64 grid of [-1, 1]^2 are needles in the metric,
// 21 times the longest edge h allowed and a tenth of h wide: they are cut into strips
// (Refined_surface::slice_needles()), about 2 L / h faces each where longest-edge
// bisection alone makes 3^5 = 243; the refined surface stays a consistent, positively
// oriented triangulation of the same square, with every site in its own triangle, and the
// dual is valid
TEST(Dual, NeedleFacesAreCutIntoStrips)
{
  const double S = 50.0;
  const Mesh in = make_param_grid(16, 64, false, false, [](double u, double v) { return Point(2 * u - 1, 2 * v - 1, 0); });
  const Traits traits(in);
  const APR::Uniform_metric_field metric(APR::internal::lift_planar_tensor(S * S, 0.0, 1.0));
  Sites s = project_sites(traits, stretched_lattice(S, 0.5, [](double x, double y) {
    return std::abs(x) < 0.99 && std::abs(y) < 0.99; }));
  APR::internal::Labelled_refinement<Traits, APR::Uniform_metric_field, CGAL::Sequential_tag> lr(traits, metric);
  std::string failure;
  ASSERT_TRUE(lr.build(failure)) << failure;
  lr.set_sites(s.points, s.locations);
  const double cell = lr.metric_area() / double(s.points.size()), h = 0.6 * std::sqrt(cell);
  ASSERT_TRUE(lr.refine_to(cell / 20, h, 10000000));
  const std::size_t nt = lr.number_of_triangles(), per_face = nt / num_faces(in);
  std::cout << "[dual] needles S=50: " << s.points.size() << " sites, " << nt << " refined faces, " << per_face
            << " per input face (edge of " << 2.0 / 16 * S / h << " h)" << std::endl;
  EXPECT_LE(nt, num_faces(in) * std::size_t(2 * std::ceil(2.0 / 16 * S / h) + 8));
  double area = 0.0;
  for(std::size_t t = 0; t < nt; ++t)
  {
    const auto& v = lr.triangle(int(t));
    const Vector3 n = (lr.vertex(v[1]) - lr.vertex(v[0])).cross(lr.vertex(v[2]) - lr.vertex(v[0]));
    EXPECT_GT(n.z(), 0.0) << "triangle " << t;
    area += 0.5 * n.z();
    for(int k = 0; k < 3; ++k)
    {
      const int nb = lr.neighbor(int(t), k);
      if(nb < 0) continue;
      ASSERT_EQ(lr.neighbor(nb / 3, nb % 3), int(3 * t + k));
      const auto& w = lr.triangle(nb / 3);   // the same edge, the other way
      EXPECT_EQ(w[nb % 3], v[(k + 1) % 3]);
      EXPECT_EQ(w[(nb % 3 + 1) % 3], v[k]);
    }
  }
  EXPECT_NEAR(area, 4.0, 1e-9);
  for(std::size_t i = 0; i < lr.number_of_sites(); ++i)
  {
    const auto& v = lr.triangle(lr.site_face(int(i)));
    const Vector3 p = lr.site(int(i));
    for(int k = 0; k < 3; ++k)
      EXPECT_GE((lr.vertex(v[(k + 1) % 3]) - lr.vertex(v[k])).cross(p - lr.vertex(v[k])).z(), -1e-12) << "site " << i;
  }
  Mesh out;
  const std::size_t n = s.points.size();
  const auto st = run_dual(traits, metric, s, out);
  report("needles S=50", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  EXPECT_EQ(s.points.size(), n + st.inserted_particles);
}

// The square [-1, 1]^2 as a 16 x 256 grid under diag(100^2, 1): its faces are 12.5 long and
// 0.0078 high in the metric, where a cell is about 0.65 across (h = 0.39): 50 times finer
// across the cells than needed.  Refined_surface::merge_flat_faces() merges them into a
// coarser level 0 of the same square (same area, every triangle positively oriented, a
// consistent adjacency), and after the refinement every refined triangle's parent is the
// input face under its centroid (where its metric is taken) and every site is in its own
// triangle.  The dual is valid with and without the merge, of the same quality in the
// metric, from far fewer refined faces, and the same for one thread and several
template <class Refinement>
void expect_consistent_refinement(const Refinement& lr, const Traits& traits, double area)
{
  const std::size_t nt = lr.number_of_triangles();
  double sum = 0.0;
  for(std::size_t t = 0; t < nt; ++t)
  {
    const auto& v = lr.triangle(int(t));
    const Vector3 n = (lr.vertex(v[1]) - lr.vertex(v[0])).cross(lr.vertex(v[2]) - lr.vertex(v[0]));
    ASSERT_GT(n.z(), 0.0) << "triangle " << t;
    sum += 0.5 * n.z();
    for(int k = 0; k < 3; ++k)
    {
      const int nb = lr.neighbor(int(t), k);
      if(nb < 0) continue;
      ASSERT_EQ(lr.neighbor(nb / 3, nb % 3), int(3 * t + k));
      const auto& w = lr.triangle(nb / 3);
      ASSERT_EQ(w[nb % 3], v[(k + 1) % 3]);
      ASSERT_EQ(w[(nb % 3 + 1) % 3], v[k]);
    }
    // the parent holds the centroid
    const auto c = traits.face_points(std::size_t(lr.parent(int(t))));
    const Vector3 g = (lr.vertex(v[0]) + lr.vertex(v[1]) + lr.vertex(v[2])) / 3.0;
    const Vector3 a = eig(c[0]), e0 = eig(c[1]) - a, e1 = eig(c[2]) - a, d = g - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    const double b1 = (d11 * d20 - d01 * d21) / den, b2 = (d00 * d21 - d01 * d20) / den;
    ASSERT_GE(std::min({b1, b2, 1.0 - b1 - b2}), -1e-9) << "triangle " << t << " parent " << lr.parent(int(t));
  }
  EXPECT_NEAR(sum, area, 1e-9);
  for(std::size_t i = 0; i < lr.number_of_sites(); ++i)
  {
    const auto& v = lr.triangle(lr.site_face(int(i)));
    const Vector3 p = lr.site(int(i));
    for(int k = 0; k < 3; ++k)
      ASSERT_GE((lr.vertex(v[(k + 1) % 3]) - lr.vertex(v[k])).cross(p - lr.vertex(v[k])).z(), -1e-12) << "site " << i;
  }
}

double mean_metric_quality(const Mesh& out, const Matrix3& M)
{
  double sum = 0;
  for(auto f : faces(out))
  {
    auto h = halfedge(f, out);
    sum += APR::internal::metric_quality(eig(out.point(source(h, out))), eig(out.point(target(h, out))),
                                         eig(out.point(target(next(h, out), out))), M);
  }
  return sum / double(num_faces(out));
}

TEST(Dual, FlatFineFacesAreMergedBeforeTheRefinement)
{
  const double S = 100.0;
  const Mesh in = make_param_grid(16, 256, false, false, [](double u, double v) { return Point(2 * u - 1, 2 * v - 1, 0); });
  const Traits traits(in);
  const APR::Uniform_metric_field metric(APR::internal::lift_planar_tensor(S * S, 0.0, 1.0));
  const Sites s0 = project_sites(traits, stretched_lattice(S, 0.7, [](double x, double y) {
    return std::abs(x) < 0.99 && std::abs(y) < 0.99; }));
  {
    APR::internal::Labelled_refinement<Traits, APR::Uniform_metric_field, CGAL::Sequential_tag> lr(traits, metric);
    std::string failure;
    ASSERT_TRUE(lr.build(failure)) << failure;
    const double cell = lr.metric_area() / double(s0.points.size()), h = 0.6 * std::sqrt(cell);
    const std::size_t removed = lr.merge_flat_faces(h, 0.25);
    std::cout << "[dual] merged square S=100: " << s0.points.size() << " sites, " << removed << " input vertices removed, "
              << num_faces(in) << " -> " << lr.number_of_triangles() << " faces (" << lr.merged_faces() << " merged)" << std::endl;
    EXPECT_GT(removed, num_vertices(in) / 2);
    EXPECT_LT(lr.number_of_triangles(), num_faces(in) / 4);
    EXPECT_EQ(lr.merged_faces(), num_faces(in) - lr.number_of_triangles());
    lr.set_sites(s0.points, s0.locations);
    expect_consistent_refinement(lr, traits, 4.0);
    ASSERT_TRUE(lr.refine_to(cell / 20, h, 10000000));
    ASSERT_TRUE(lr.separate_sites(10000000, failure)) << failure;
    expect_consistent_refinement(lr, traits, 4.0);
  }
  const Matrix3 Mq = APR::internal::lift_planar_tensor(S * S, 0, 1) + Matrix3(Eigen::Vector3d(0, 0, S * S).asDiagonal());
  APR::internal::Dual_options off;
  off.flat_merge_width = 0.0;
  Sites s1 = s0, s2 = s0;
  Mesh o1, o2;
  const auto st1 = run_dual(traits, metric, s1, o1, off);
  const auto st2 = run_dual(traits, metric, s2, o2);
  report("square S=100, not merged", st1, s1.points.size());
  report("square S=100, merged", st2, s2.points.size());
  ASSERT_TRUE(st1.valid) << st1.failure;
  ASSERT_TRUE(st2.valid) << st2.failure;
  expect_valid_dual(in, traits, o1, s1.points.size());
  expect_valid_dual(in, traits, o2, s2.points.size());
  EXPECT_EQ(st1.merged_input_faces, 0u);
  EXPECT_GT(st2.merged_input_faces, num_faces(in) / 2);
  EXPECT_LT(2 * st2.refined_faces, st1.refined_faces);
  const double g1 = mean_metric_quality(o1, Mq), g2 = mean_metric_quality(o2, Mq);
  std::cout << "[dual] merged square S=100: G_avg " << g1 << " -> " << g2 << ", refined faces " << st1.refined_faces
            << " -> " << st2.refined_faces << std::endl;
  EXPECT_GT(g2, 0.85);
  EXPECT_GT(g2, g1 - 0.01);
#ifdef CGAL_LINKED_WITH_TBB
  Sites s3 = s0;
  Mesh o3;
  const auto st3 = APR::internal::restricted_voronoi_dual<Traits, APR::Uniform_metric_field, Mesh, CGAL::Sequential_tag>(
    traits, metric, s3.points, s3.locations, o3);
  ASSERT_TRUE(st3.valid) << st3.failure;
  ASSERT_EQ(s3.points.size(), s2.points.size());
  for(std::size_t i = 0; i < s2.points.size(); ++i) EXPECT_EQ(s2.points[i], s3.points[i]);
  ASSERT_EQ(num_faces(o3), num_faces(o2));
  auto f3 = faces(o3).begin();
  for(auto f2 : faces(o2))
  {
    auto h2 = halfedge(f2, o2), h3 = halfedge(*f3++, o3);
    EXPECT_EQ(int(source(h2, o2)), int(source(h3, o3)));
    EXPECT_EQ(int(target(h2, o2)), int(target(h3, o3)));
  }
#endif
}

TEST(Dual, PlanarAnnulusStretched)
{
  const double S = 4.0;
  const Mesh in = make_param_grid(96, 16, true, false, [](double u, double v) {
    const double r = 0.5 + 0.5 * v, a = 2 * kPi * u;
    return Point(r * std::cos(a), r * std::sin(a), 0); });
  const Traits traits(in);
  const APR::Uniform_metric_field metric(APR::internal::lift_planar_tensor(S * S, 0.0, 1.0));
  Sites s = farthest_point_sites(in, traits, metric, 250);
  Mesh out;
  const auto st = run_dual(traits, metric, s, out);
  report("annulus S=4", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(out, std::back_inserter(cycles));
  EXPECT_EQ(cycles.size(), 2u);
}

// the curvature metric of Eq. 30 of the spheroid x^2/a^2 + (y^2 + z^2)/b^2 = 1, from the
// exact principal curvatures (meridian ab/w^3, parallel a/(b w), w = sqrt(a^2 sin^2 t + b^2 cos^2 t))
Matrix3 spheroid_metric(double a, double b, const Point& p)
{
  const double rho = std::sqrt(p.y() * p.y() + p.z() * p.z());
  const double t = std::atan2(rho / b, p.x() / a);
  const double w = std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t));
  APR::Principal_curvatures c;
  const double km = a * b / (w * w * w), kp = a / (b * w);
  Vector3 n(p.x() / (a * a), p.y() / (b * b), p.z() / (b * b));
  n.normalize();
  const Vector3 dp = rho > 1e-12 ? Vector3(0, -p.z() / rho, p.y() / rho) : n.unitOrthogonal();
  const Vector3 dm = dp.cross(n).normalized();
  c.normal = n;
  if(std::abs(km) <= std::abs(kp)) { c.k_min = km; c.k_max = kp; c.d_min = dm; c.d_max = dp; }
  else { c.k_min = kp; c.k_max = km; c.d_min = dp; c.d_max = dm; }
  return APR::internal::curvature_metric_tensor(c, 100.0, 0.0);
}

TEST(Dual, EllipsoidCurvatureMetric)
{
  const Mesh in = make_icosphere(5, 10.0);      // 20480 faces, semi-axes (10, 1, 1)
  const Traits traits(in);
  APR::Per_vertex_metric_field<Mesh>::Tensor_vector tensors;
  for(auto v : vertices(in)) tensors.push_back(spheroid_metric(10.0, 1.0, in.point(v)));
  const APR::Per_vertex_metric_field<Mesh> metric(in, tensors);
  Sites s = farthest_point_sites(in, traits, metric, 400);
  Mesh out;
  const auto st = run_dual(traits, metric, s, out);
  report("ellipsoid", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  EXPECT_EQ(num_faces(out), 2 * num_vertices(out) - 4);
  // lesson 5: the sampling follows the metric density, so no region is starved at the tips
  EXPECT_GE(st.min_faces_per_region, 15u);
}

TEST(Dual, FourSitesOnATorusAreRepairedOrRejected)
{
  const Mesh in = make_torus(48, 16, 1.0, 0.35);
  const Traits traits(in);
  Sites s = project_sites(traits, {torus_point(1, 0.35, 0, 0), torus_point(1, 0.35, 0.25, 0.5),
                                   torus_point(1, 0.35, 0.5, 0), torus_point(1, 0.35, 0.75, 0.5)});
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  report("torus n=4", st, s.points.size());
  if(st.valid)
  {
    EXPECT_GT(st.inserted_particles, 0u);
    expect_valid_dual(in, traits, out, s.points.size());
  }
  else
  {
    EXPECT_FALSE(st.failure.empty());
    EXPECT_EQ(num_faces(out), 0u);
  }
  // with no repair allowed, it must fail and say why
  APR::internal::Dual_options opt;
  opt.max_topology_repairs = 0;
  Sites s2 = project_sites(traits, {torus_point(1, 0.35, 0, 0), torus_point(1, 0.35, 0.25, 0.5),
                                    torus_point(1, 0.35, 0.5, 0), torus_point(1, 0.35, 0.75, 0.5)});
  Mesh out2;
  const auto st2 = run_dual(traits, APR::Uniform_metric_field(), s2, out2, opt);
  EXPECT_FALSE(st2.valid);
  EXPECT_NE(st2.failure.find("topology repair"), std::string::npos) << st2.failure;
  EXPECT_EQ(num_faces(out2), 0u);
  EXPECT_EQ(s2.points.size(), 4u);
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Dual, SameResultSequentialAndParallel)
{
  const Mesh in = make_torus(120, 40, 1.0, 0.35);
  const Traits traits(in);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Point> pts;
  for(int j = 0; j < 10; ++j)
    for(int i = 0; i < 30; ++i)
      pts.push_back(torus_point(1.0, 0.35, (i + 0.5 * (j % 2) + jitter(rng)) / 30.0, (j + jitter(rng)) / 10.0));
  Sites s1 = project_sites(traits, pts), s2 = s1;
  Mesh o1, o2;
  const auto st1 = APR::internal::restricted_voronoi_dual<Traits, APR::Uniform_metric_field, Mesh, CGAL::Sequential_tag>(
    traits, APR::Uniform_metric_field(), s1.points, s1.locations, o1);
  const auto st2 = APR::internal::restricted_voronoi_dual<Traits, APR::Uniform_metric_field, Mesh, CGAL::Parallel_tag>(
    traits, APR::Uniform_metric_field(), s2.points, s2.locations, o2);
  ASSERT_TRUE(st1.valid) << st1.failure;
  ASSERT_TRUE(st2.valid) << st2.failure;
  ASSERT_EQ(num_vertices(o1), num_vertices(o2));
  ASSERT_EQ(num_faces(o1), num_faces(o2));
  for(std::size_t i = 0; i < s1.points.size(); ++i) EXPECT_EQ(s1.points[i], s2.points[i]);
  auto f2 = faces(o2).begin();
  for(auto f1 : faces(o1))
  {
    auto h1 = halfedge(f1, o1), h2 = halfedge(*f2++, o2);
    EXPECT_EQ(int(source(h1, o1)), int(source(h2, o2)));
    EXPECT_EQ(int(target(h1, o1)), int(target(h2, o2)));
  }
  expect_valid_dual(in, traits, o1, s1.points.size());
}
#endif

// The dual read off a 20-samples-per-cell refinement against a 16 times finer one.  Raw
// duals differ only by the diagonals of near-cocircular quads (two 3-junctions closer than a
// small face); after the metric flips, which settle those by the same criterion, they agree.
TEST(Dual, RefinementLevelIsConverged)
{
  const Mesh in = make_icosphere(5, 10.0);
  const Traits traits(in);
  APR::Per_vertex_metric_field<Mesh>::Tensor_vector tensors;
  for(auto v : vertices(in)) tensors.push_back(spheroid_metric(10.0, 1.0, in.point(v)));
  const APR::Per_vertex_metric_field<Mesh> metric(in, tensors);
  const Sites s0 = farthest_point_sites(in, traits, metric, 300);
  auto triangles = [&](double samples, bool flips) {
    Sites s = s0;
    Mesh out;
    APR::internal::Dual_options opt;
    opt.post_pass = flips;
    opt.smoothing_iterations = 0;
    opt.samples_per_cell = samples;
    const auto st = run_dual(traits, metric, s, out, opt);
    EXPECT_TRUE(st.valid) << st.failure;
    EXPECT_EQ(st.inserted_particles, 0u);
    std::set<std::array<int, 3> > r;
    for(auto f : faces(out))
    {
      std::array<int, 3> k;
      int i = 0;
      for(auto v : vertices_around_face(halfedge(f, out), out)) k[i++] = int(v);
      std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end());
      r.insert(k);
    }
    return r; };
  auto differ = [](const std::set<std::array<int, 3> >& a, const std::set<std::array<int, 3> >& b) {
    std::size_t common = 0;
    for(const auto& t : a) common += b.count(t);
    return 1.0 - double(common) / double(std::max(a.size(), b.size())); };
  const double raw = differ(triangles(20.0, false), triangles(320.0, false));
  const double flipped = differ(triangles(20.0, true), triangles(320.0, true));
  std::cout << "[dual] 20 vs 320 samples per cell: raw duals differ by " << 100 * raw << " %, after flips by "
            << 100 * flipped << " %" << std::endl;
  EXPECT_LT(raw, 0.05);
  EXPECT_LE(flipped, 0.01);   // at most one pair of triangles here
}

// input a user cannot rule out: two particles at the same point, an empty set
TEST(Dual, CoincidentParticlesFailWithAReason)
{
  const Mesh in = make_icosphere(3);
  const Traits traits(in);
  Mesh coarse = make_icosphere(1);
  std::vector<Point> pts(coarse.points().begin(), coarse.points().end());
  pts.push_back(pts[5]);
  Sites s = project_sites(traits, pts);
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  EXPECT_FALSE(st.valid);
  EXPECT_NE(st.failure.find("coincide"), std::string::npos) << st.failure;
  EXPECT_EQ(num_faces(out), 0u);
  Sites none;
  const auto st2 = run_dual(traits, APR::Uniform_metric_field(), none, out);
  EXPECT_FALSE(st2.valid);
  EXPECT_FALSE(st2.failure.empty());
}

// a component without particle gets some from topology control until its dual is valid
TEST(Dual, ComponentWithoutParticleIsFilled)
{
  Mesh in = make_icosphere(3);
  {
    Mesh other = make_icosphere(3);
    for(auto v : vertices(other)) other.point(v) = other.point(v) + K::Vector_3(3, 0, 0);
    in.join(other);
  }
  const Traits traits(in);
  Mesh coarse = make_icosphere(1);   // 42 sites on the first sphere only
  std::vector<Point> pts(coarse.points().begin(), coarse.points().end());
  Sites s = project_sites(traits, pts);
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  report("two spheres", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  EXPECT_GE(st.inserted_particles, 4u);   // a sphere needs at least a tetrahedron
  EXPECT_EQ(s.points.size(), 42 + st.inserted_particles);
  expect_valid_dual(in, traits, out, s.points.size());
}

// a flat ellipsoid thinner than the particle spacing: without the normal guard of the
// classification metric, cells would reach through to the other side
TEST(Dual, ThinPartIsNotCrossed)
{
  const Mesh in = make_icosphere(5);
  Mesh flat = in;
  for(auto v : vertices(flat)) flat.point(v) = Point(in.point(v).x(), in.point(v).y(), 0.06 * in.point(v).z());
  const Traits traits(flat);
  const APR::Uniform_metric_field metric;
  Sites s = farthest_point_sites(flat, traits, metric, 200);   // spacing about 0.19 > thickness 0.12
  Mesh out;
  const auto st = run_dual(traits, metric, s, out);
  report("flat ellipsoid", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(flat, traits, out, s.points.size());
  // no dual edge joins the two sides (z of opposite signs away from the rim)
  std::size_t crossing = 0;
  for(auto e : edges(out))
  {
    const Point a = out.point(source(halfedge(e, out), out)), b = out.point(target(halfedge(e, out), out));
    if(a.z() * b.z() < 0 && std::abs(a.z()) > 0.03 && std::abs(b.z()) > 0.03) ++crossing;
  }
  EXPECT_EQ(crossing, 0u);
}

// A lens, the ellipsoid (10, 10, 0.1): its rim has a radius of 0.001 under a spacing of
// about 0.6, like the blade of CGAL's data set.  Particles sit on the rim, where the
// normal of a particle is that of whichever rim face it lies on: the vertex normals called
// good flips there flipped, and the dual kept caps of 0.3 degrees.  The post-pass now asks
// the input normal at the closest point of such triangles (before: theta_min 0.30,
// 2.69 % below 30 degrees; now 9.11 and 1.40 %).
TEST(Dual, LensRimIsFlippedWithTheInputNormals)
{
  Mesh in;
  APR::make_ellipsoid(in, 10.0, 10.0, 0.1, 6);
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(in, metric);
  r.initialize_particles(2000, CGAL::parameters::random_seed(1));
  r.optimize(CGAL::parameters::number_of_iterations(50));
  Mesh out;
  const APR::Extraction_statistics st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, r.surface(), out, 2000 + st.inserted_particles);
  const APR::Mesh_quality q = APR::compute_output_quality(out, r);
  EXPECT_GT(q.theta_min_deg, 4.0);
  EXPECT_LT(q.percent_min_angle_below_30, 2.0);
}


// The benchmark input: the 360 x 360 Dupin cyclide (259,200 triangles) with 8000
// sites, here an isotropic metric and a staggered parameter lattice (the optimizer is
// tested elsewhere).  Its time (target 0.5 s on 2 idle cores) is checked by
// benchmark/.../check_targets.sh, not here: a shared test machine makes timings noise.
TEST(Dual, LargeCyclide)
{
  Mesh in;
  APR::make_dupin_cyclide(in, APR::dupin_cyclide_default_parameters(), 360, 360);
  const Traits traits(in);
  const auto p = APR::dupin_cyclide_default_parameters();
  std::vector<Point> pts;
  const int nu = 160, nv = 50;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      Eigen::Vector3d x, xu, xv;
      APR::internal::dupin_cyclide_point(p.a, p.b, p.mu, 2 * kPi * (i + 0.5 * (j % 2)) / nu, 2 * kPi * (j + 0.25) / nv, x, xu, xv);
      pts.push_back(Point(x.x(), x.y(), x.z()));
    }
  Sites s = project_sites(traits, pts);
  Mesh out;
  const auto st = run_dual(traits, APR::Uniform_metric_field(), s, out);
  report("cyclide 360x360, 8000 sites", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, traits, out, s.points.size());
  EXPECT_EQ(num_faces(out), 2 * num_vertices(out));
}

// The 2014 follow-up paper reports non-manifold vertices and edges from the 2013 method
// on a Dupin cyclide whose two sheets come close to each other; here the whole pipeline
// (exact curvature metric, optimization, extraction) must give a valid torus whose
// triangles all agree with the input normals.
TEST(Dual, CyclideWithCloseSheets)
{
  Mesh in;
  const auto curvatures = APR::make_dupin_cyclide(in, APR::dupin_cyclide_close_sheets_parameters(), 240, 240);
  APR::Curvature_metric_options co;
  co.max_stretch = 0.0;
  co.floor_fraction = 0.0;
  co.smoothing_iterations = 0;
  const auto metric = APR::make_curvature_metric_field(in, curvatures, co);
  typedef std::remove_const_t<decltype(metric)> Metric;
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> r(in, metric);
  r.initialize_particles(3000, CGAL::parameters::random_seed(1));
  r.optimize(CGAL::parameters::number_of_iterations(40));
  Mesh out;
  const auto st = r.extract_mesh(out);
  report("close-sheets cyclide, 3000 particles", st, num_vertices(out));
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, Traits(in), out, num_vertices(out));
  EXPECT_EQ(st.inserted_particles, 0u);
  EXPECT_EQ(num_faces(out), 2 * num_vertices(out));   // genus 1: V - E + F = 0
}

// The output triangles whose normal makes more than 90 degrees with the input's normal at
// the closest point of their centroid, found independently of the package: CGAL's AABB
// tree on the input's faces.  A closest point on an edge or corner of the input is shared
// by the faces around it, and a triangle agreeing with one of them at the same distance
// is not counted.
std::size_t triangles_facing_away(const Mesh& in, const Mesh& out)
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<APR::internal::AABB_traits_t<K, Primitive> > Tree;   // CGAL 5.5 and 6
  Tree tree(faces(in).first, faces(in).second, in);
  tree.accelerate_distance_queries();
  std::size_t away = 0;
  for(auto f : faces(out))
  {
    const auto h = halfedge(f, out);
    const Point a = out.point(source(h, out)), b = out.point(target(h, out)), c = out.point(target(next(h, out), out));
    const K::Vector_3 n = CGAL::cross_product(b - a, c - a);
    const Point g = CGAL::centroid(a, b, c);
    const auto pp = tree.closest_point_and_primitive(g);
    const double d2 = CGAL::squared_distance(g, pp.first);
    bool agrees = false;
    for(auto v : vertices_around_face(halfedge(pp.second, in), in))
      for(auto fi : faces_around_target(halfedge(v, in), in))
        if(fi != Mesh::null_face() && !agrees)
        {
          const auto hi = halfedge(fi, in);
          const K::Triangle_3 t(in.point(source(hi, in)), in.point(target(hi, in)), in.point(target(next(hi, in), in)));
          agrees = (fi == pp.second || CGAL::squared_distance(g, t) <= d2 * (1.0 + 1e-9))
                   && n * t.supporting_plane().orthogonal_vector() > 0;
        }
    if(!agrees) ++away;
  }
  return away;
}

// Past its budget of rounds the topology control goes on, as many rounds again at most,
// while the repair of flipped triangles still makes progress (the fewest found in one of
// the last `Dual_options::stall_rounds` rounds): a run that would have given up goes the
// same way as with a larger budget and ends with the same mesh, and `stall_rounds = 0`
// makes the budget strict again (the rule before).  CGAL's cheese at 4,000 vertices (its
// flipped triangles at the rims of its holes: 92 -> 17 from round 18 to 60, none after
// 68) is valid so; here a flat ellipsoid thinner than the spacing with random sites, whose
// rim gets flipped triangles.
TEST(Dual, FlipRepairGoesOnPastTheBudgetWhileItProgresses)
{
  const APR::Uniform_metric_field metric;
  const Mesh in = make_icosphere(5);
  Mesh flat = in;
  for(auto v : vertices(flat)) flat.point(v) = Point(in.point(v).x(), in.point(v).y(), 0.06 * in.point(v).z());
  const Traits traits(flat);
  // 150 distinct vertices in a random order (Fisher-Yates on mt19937's specified output)
  std::mt19937 rng(3);
  const std::vector<Point> all(flat.points().begin(), flat.points().end());
  std::vector<std::size_t> order(all.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for(std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[std::size_t(rng() % (i + 1))]);
  std::vector<Point> pts;
  for(std::size_t k = 0; k < 150; ++k) pts.push_back(all[order[k]]);
  const Sites initial = project_sites(traits, pts);
  Sites s = initial;
  Mesh full;
  const auto st = run_dual(traits, metric, s, full);
  report("flat ellipsoid, 150 random sites", st, s.points.size());
  ASSERT_TRUE(st.valid) << st.failure;
  EXPECT_EQ(st.topology_repair_rounds, 13u);
  EXPECT_EQ(st.inserted_particles, 14u);
  expect_valid_dual(flat, traits, full, s.points.size());
  // a budget of 12 rounds: the flipped triangles still fall, so it goes on to the same mesh
  APR::internal::Dual_options opt;
  opt.max_topology_repairs = 12;
  Sites s2 = initial;
  Mesh out2;
  const auto st2 = run_dual(traits, metric, s2, out2, opt);
  ASSERT_TRUE(st2.valid) << st2.failure;
  EXPECT_EQ(st2.topology_repair_rounds, 13u);
  EXPECT_EQ(st2.inserted_particles, 14u);
  ASSERT_EQ(num_vertices(out2), num_vertices(full));
  ASSERT_EQ(num_faces(out2), num_faces(full));
  std::size_t moved = 0, other_faces = 0;
  for(auto v : vertices(full)) if(full.point(v) != out2.point(v)) ++moved;
  auto f2 = faces(out2).begin();
  for(auto f : faces(full))
  {
    std::vector<std::size_t> a, b;
    for(auto v : vertices_around_face(halfedge(f, full), full)) a.push_back(std::size_t(v));
    for(auto v : vertices_around_face(halfedge(*f2, out2), out2)) b.push_back(std::size_t(v));
    if(a != b) ++other_faces;
    ++f2;
  }
  EXPECT_EQ(moved, 0u);
  EXPECT_EQ(other_faces, 0u);
  // a strict budget (the rule before): it gives up there, on a flipped triangle
  opt.stall_rounds = 0;
  Sites s3 = initial;
  Mesh out3;
  const auto st3 = run_dual(traits, metric, s3, out3, opt);
  EXPECT_FALSE(st3.valid);
  EXPECT_NE(st3.failure.find("flipped"), std::string::npos) << st3.failure;
  EXPECT_NE(st3.failure.find("after 12 rounds"), std::string::npos) << st3.failure;
  EXPECT_EQ(num_faces(out3), 0u);
}

// An independent check finds no output triangle facing away from the input: the validation
// takes the global closest point of each triangle's centroid, not only the local one its
// vertices' sheet gives.  CGAL's camel.off (Debian's libcgal-demo; APR_CGAL_DATA names
// another copy of data.tar.gz), the program's curvature metric without features, 4,000
// vertices, 60 iterations, seed 0: 3 triangles in the mouth (whose lips are 0.00064 apart)
// were closer to the other lip and facing against it (the normals' dot product down to
// -0.99) before; the repair inserts particles there now.  Camel self-intersects a little
// (20 pairs of faces at the corners of its mouth): the repair fixes it in 36 rounds with
// flipped triangles, before the own-sheet rule of self-intersecting inputs would apply
// (`Dual_mesh::own_sheet_after_rounds`, 45; from 10 on it kept 2 triangles facing away),
// so the self-intersections are never computed.
TEST(Dual, NoTriangleFacesAwayFromTheInputAtItsClosestPoint)
{
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "4,000 particles on a real mesh: too slow under ThreadSanitizer, which the other tests cover";
#endif
  APR_EXTRACT_DATA_SET_MESH(path, "camel.off", testing::TempDir() + "apr_facing_away");
  Mesh in;
  ASSERT_TRUE(CGAL::IO::read_OFF(path, in));
  const auto metric = APR::make_curvature_metric_field(in);
  typedef std::remove_const_t<decltype(metric)> Metric;
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> r(in, metric);
  r.initialize_particles(4000, APR::parameters::features(false, CGAL::parameters::random_seed(0)));
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out, CGAL::parameters::number_of_relaxation_steps(1));
  report("camel, curvature, 4000 particles", st, num_vertices(out));
  ASSERT_TRUE(st.valid) << st.failure;
  EXPECT_EQ(triangles_facing_away(in, out), 0u);
  EXPECT_FALSE(r.surface().self_intersections_computed());
  expect_valid_dual(in, r.surface(), out, num_vertices(out));
}

// Cells follow the input's connectivity, not only 3D proximity: CGAL's bones.off, 26
// bones of a foot, closed, that pass through each other (366 pairs of faces), with the
// program's curvature metric without features, 4,000 vertices, 60 iterations, seed 0.
// Near a crossing the closest point of the whole input to a dual triangle is on the other
// bone; the validation took it and the topology control inserted particles there until it
// gave up ("dual triangle flipped against the input normal" after 60 rounds).  Now, once
// the repair has failed 45 rounds on flipped triangles, a triangle is judged on its own
// bone there, and the output has the input's topology: 26 closed components of genus 0
// (it crosses itself where the input does).  Two tori whose
// tubes cross at right angles and two spheres overlapping by 0.04 were valid before too.
TEST(Dual, CrossingSheetsStayApart)
{
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "4,000 particles on a real mesh: too slow under ThreadSanitizer, which the other tests cover";
#endif
  APR_EXTRACT_DATA_SET_MESH(path, "bones.off", testing::TempDir() + "apr_crossing_sheets");
  Mesh in;
  ASSERT_TRUE(CGAL::IO::read_OFF(path, in));
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index> > pairs;
  PMP::self_intersections(in, std::back_inserter(pairs));
  ASSERT_GT(pairs.size(), 0u);
  const auto metric = APR::make_curvature_metric_field(in);
  typedef std::remove_const_t<decltype(metric)> Metric;
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> r(in, metric);
  r.initialize_particles(4000, APR::parameters::features(false, CGAL::parameters::random_seed(0)));
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out, CGAL::parameters::number_of_relaxation_steps(1));
  report("bones, curvature, 4000 particles", st, num_vertices(out));
  ASSERT_TRUE(st.valid) << st.failure;
  ASSERT_TRUE(r.surface().self_intersections_computed());
  EXPECT_EQ(r.surface().number_of_self_intersections(), pairs.size());
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(out));
  std::vector<Mesh::Halfedge_index> nm;
  PMP::non_manifold_vertices(out, std::back_inserter(nm));
  EXPECT_TRUE(nm.empty());
  const Topology ti = topology(in), to = topology(out);
  EXPECT_EQ(ti.components, 26u);
  EXPECT_EQ(to.components, ti.components);
  EXPECT_EQ(to.per_component, ti.per_component);
}

} // namespace

// ------------------------------------------------------------------ 6D mode (Sec. 4.4)

// On a sphere of radius R, phi = [x, s n] is the sphere scaled by sqrt(1 + s^2 / R^2): the
// 6D mode must reach the quality of the isotropic case, measured in 6D, and a valid mesh.
TEST(Embedding6d, SphereIsMeshedAsWellAsIsotropically)
{
  Mesh in;
  APR::make_icosphere(in, 1.0, 5);
  const APR::Embedding_6d_metric_field<Mesh> field(in, 1.0);
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Embedding_6d_metric_field<Mesh> > r(in, field);
  r.initialize_particles(2000, CGAL::parameters::random_seed(1));
  EXPECT_NEAR(r.embedded_area(), 4.0 * CGAL_PI * 2.0, 0.002 * 8.0 * CGAL_PI);   // |phi(S^2)| = 4 pi (1 + s^2)
  r.optimize(CGAL::parameters::number_of_iterations(50));
  Mesh out;
  const APR::Extraction_statistics st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, r.surface(), out, 2000);
  const auto& loc = r.particle_locations();
  const auto pts = r.particle_points();
  const APR::Mesh_quality q = APR::compute_mesh_quality_6d(out, [&](Mesh::Vertex_index v)
  { return field.embedding(loc[std::size_t(v)], pts[std::size_t(v)]); });
  EXPECT_GT(q.G_avg, 0.92);   // 0.939 measured (isotropic sphere: 0.95)
  EXPECT_GT(q.theta_min_deg, 30.0);
  EXPECT_EQ(q.percent_min_angle_below_30, 0.0);
  // the public helper measures in 6D for this field
  const APR::Mesh_quality q_helper = APR::compute_output_quality(out, r);
  EXPECT_EQ(q_helper.G, q.G);
  EXPECT_EQ(q_helper.G_area, q.G_area);
}

// compute_output_quality() measures each triangle in the remesher's metric at its vertices
// (here strongly anisotropic: the quality in the identity metric differs)
TEST(Quality, OutputQualityUsesTheRemeshersMetric)
{
  const Mesh in = make_icosphere(4, 10.0);      // semi-axes (10, 1, 1)
  APR::Per_vertex_metric_field<Mesh>::Tensor_vector tensors;
  for(auto v : vertices(in)) tensors.push_back(spheroid_metric(10.0, 1.0, in.point(v)));
  const APR::Per_vertex_metric_field<Mesh> metric(in, tensors);
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Per_vertex_metric_field<Mesh> > r(in, metric);
  r.initialize_particles(500, CGAL::parameters::random_seed(1));
  r.optimize(CGAL::parameters::number_of_iterations(20));
  Mesh out;
  const APR::Extraction_statistics st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  const auto& loc = r.particle_locations();
  const auto pts = r.particle_points();
  const APR::Mesh_quality q = APR::compute_mesh_quality(out, [&](Mesh::Vertex_index v)
  { return metric(loc[std::size_t(v)], pts[std::size_t(v)]); });
  const APR::Mesh_quality q_helper = APR::compute_output_quality(out, r);
  EXPECT_EQ(q_helper.G, q.G);
  EXPECT_EQ(q_helper.G_area, q.G_area);
  EXPECT_EQ(q_helper.theta_min_deg, q.theta_min_deg);
  const APR::Mesh_quality q_euclidean = APR::compute_mesh_quality(out, [](Mesh::Vertex_index)
  { return Eigen::Matrix3d::Identity(); });
  EXPECT_GT(std::abs(q_euclidean.G_avg - q.G_avg), 0.1);
}

// On a torus (R = 3, r = 1) the 6D metric is I + s^2 S^2, S the shape operator with the
// curvatures 1/r around the tube and cos v / (R + r cos v) along the parallels: the inner
// half bends more and must get more vertices than the isotropic density gives it.  The
// share of vertices on the outer half (cos v > 0) is the integral of sqrt(det M) there.
TEST(Embedding6d, TorusDensityFollowsTheEmbeddedArea)
{
  const double R = 3.0, rr = 1.0, s = 3.0;
  auto outer_share = [&](double scale)
  {
    double outer = 0.0, all = 0.0;
    for(int k = 0; k < 20000; ++k)
    {
      const double v = 2.0 * CGAL_PI * (k + 0.5) / 20000.0;
      const double k2 = std::cos(v) / (R + rr * std::cos(v));
      const double w = std::sqrt((1.0 + scale * scale / (rr * rr)) * (1.0 + scale * scale * k2 * k2))
                     * (R + rr * std::cos(v));
      all += w;
      if(std::cos(v) > 0.0) outer += w;
    }
    return outer / all;
  };
  const double expected = outer_share(s), isotropic = outer_share(0.0);
  ASSERT_GT(isotropic - expected, 0.03);   // 0.606 against 0.560: the test can tell them apart
  Mesh in;
  APR::make_torus(in, R, rr, 240, 80);
  const APR::Embedding_6d_metric_field<Mesh> field(in, s);
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Embedding_6d_metric_field<Mesh> > r(in, field);
  r.initialize_particles(3000, CGAL::parameters::random_seed(2));
  r.optimize(CGAL::parameters::number_of_iterations(50));
  Mesh out;
  const APR::Extraction_statistics st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  expect_valid_dual(in, r.surface(), out, num_vertices(out));
  std::size_t outer = 0;
  for(auto v : vertices(out))
  {
    const Point& p = out.point(v);
    if(std::sqrt(p.x() * p.x() + p.y() * p.y()) > R) ++outer;
  }
  EXPECT_NEAR(double(outer) / double(num_vertices(out)), expected, 0.01);
}

// ------------------------------------------------------------------ input defects

// A failed extraction names the self-intersections of the input (CGAL's man fails there):
// two triangles piercing each other make one pair, a clean sphere none.
TEST(InputDefects, SelfIntersectionsAreNamed)
{
  const Mesh crossing = soup_to_mesh({Point(0, 0, 0), Point(2, 0, 0), Point(0, 2, 0),
                                      Point(0.5, 0.5, -1), Point(0.5, 0.5, 1), Point(1.5, -0.5, 0)},
                                     {{{0, 1, 2}}, {{3, 5, 4}}});
  const std::string note = APR::internal::self_intersection_note<CGAL::Sequential_tag>(Traits(crossing));
  EXPECT_NE(note.find("the input self-intersects (1 pair of faces, near ("), std::string::npos) << note;
  EXPECT_EQ(APR::internal::self_intersection_note<CGAL::Parallel_if_available_tag>(Traits(make_icosphere(3))), "");
}

// After a failure at a point, the note on how close the surface comes back facing the
// other way: the thickness of a thin plate (the ellipsoid (10, 10, 0.05) is 0.1 thick at
// its poles, 0.35 % of its bounding-box diagonal), nothing on a sphere of radius 1.
TEST(InputDefects, ThinPartsAreMeasured)
{
  Mesh plate;
  APR::make_ellipsoid(plate, 10.0, 10.0, 0.05, 5);
  const std::string note = APR::internal::thin_part_note(Traits(plate), {{0.0, 0.0, 0.06}});
  const std::size_t at = note.find("facing the other way ");
  ASSERT_NE(at, std::string::npos) << note;
  const double gap = std::stod(note.substr(at + std::string("facing the other way ").size()));
  EXPECT_NEAR(gap, 0.1, 0.002) << note;
  EXPECT_EQ(APR::internal::thin_part_note(Traits(make_icosphere(4)), {{0.0, 0.0, 1.1}}), "");
}
