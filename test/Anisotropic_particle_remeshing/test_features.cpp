// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the features (internal/Surface_features.h): borders, sharp edges and the
// user's constrained edges are sampled by 1D particle systems, and the mesh conforms to
// them: corners are output vertices, feature particles lie on the input curves, each
// curve is a chain of output edges, no triangle straddles a feature.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Planar_domain_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/feature_conformity.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/generators.h>

#include <CGAL/Anisotropic_particle_remeshing/internal/Feature_grading.h>

#include <gtest/gtest.h>

#include "data_set_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

// the unit cube, its faces split into a fine triangulation (12 sharp edges, 8 corners)
Mesh make_cube(double edge_length)
{
  Mesh m;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), m);
  PMP::triangulate_faces(m);
  auto ecm = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(m, 60.0, ecm);   // the 12 edges of the cube, not the diagonals
  PMP::isotropic_remeshing(faces(m), edge_length, m, CGAL::parameters::number_of_iterations(3)
                                                       .edge_is_constrained_map(ecm));
  m.remove_property_map(ecm);
  m.collect_garbage();
  return m;
}

// the distance from p to the nearest edge of the unit cube
double distance_to_cube_edges(const Point& p)
{
  double best = 1e9;
  const double c[3] = {p.x(), p.y(), p.z()};
  for(int axis = 0; axis < 3; ++axis)
  {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const double da = std::min(std::abs(c[a]), std::abs(c[a] - 1.0)), db = std::min(std::abs(c[b]), std::abs(c[b] - 1.0));
    best = std::min(best, std::hypot(da, db));
  }
  return best;
}

TEST(Features, CubeEdgesAndCornersAreKept)
{
  const Mesh cube = make_cube(0.05);
  const APR::Uniform_metric_field field;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(cube, field);
  r.initialize_particles(1500, APR::parameters::sharp_angle(60.0, CGAL::parameters::random_seed(1)));
  EXPECT_EQ(r.number_of_feature_curves(), 12u);
  EXPECT_EQ(r.number_of_corners(), 8u);
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  EXPECT_EQ(num_vertices(out), 1500u + st.inserted_particles);
  // every feature particle lies on an edge of the cube (the feature particles come first)
  const auto pts = r.particle_points();
  for(std::size_t i = 0; i < r.number_of_feature_particles(); ++i)
    EXPECT_LT(distance_to_cube_edges(pts[i]), 1e-9 * std::sqrt(3.0)) << "feature particle " << i;
  // the output follows the edges exactly (they are straight) and has the 8 corners
  const APR::Feature_conformity c = APR::compute_feature_conformity(cube, out, 60.0);
  EXPECT_EQ(c.corners, 8u);
  EXPECT_LT(c.max_feature_distance, 1e-9);
  EXPECT_LT(c.max_corner_distance, 1e-9);
  EXPECT_NEAR(c.area_ratio, 1.0, 1e-9);   // flat faces: the triangles stay in them
  // no triangle leaves a face of the cube: its three vertices share a coordinate 0 or 1
  for(auto f : faces(out))
  {
    std::vector<Point> p;
    for(auto v : vertices_around_face(halfedge(f, out), out)) p.push_back(out.point(v));
    bool on_a_face = false;
    for(int axis = 0; axis < 3 && !on_a_face; ++axis)
      for(double x : {0.0, 1.0})
      {
        bool all = true;
        for(const Point& q : p) all = all && std::abs(q[axis] - x) < 1e-12;
        on_a_face = on_a_face || all;
      }
    EXPECT_TRUE(on_a_face) << "a triangle straddles an edge of the cube";
  }
  // and the triangles are good: isotropic, so measured in 3D
  const auto q = APR::compute_output_quality(out, r);
  EXPECT_GT(q.G_avg, 0.9);
  EXPECT_GT(q.theta_min_deg, 25.0);
}

// the unit square (an nx x ny grid) under the uniform tensor diag(m00, m11), remeshed to
// n vertices with its border as features
struct Planar_square_run
{
  Mesh square, out;
  std::size_t curves = 0, corners = 0, feature_particles = 0;
  APR::Feature_conformity conformity;
  double G_avg = 0.0, theta_min = 0.0;
};

Planar_square_run remesh_planar_square(std::size_t nx, std::size_t ny, double m00, double m11, std::size_t n,
                                       unsigned int seed, unsigned int iterations)
{
  Planar_square_run run;
  APR::make_planar_rectangle(run.square, 1.0, 1.0, nx, ny);
  typedef APR::Planar_domain_traits<Mesh> Domain;
  const Domain domain(run.square);
  const APR::Uniform_metric_field field(Domain::tensor(m00, 0.0, m11));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field, Domain> r(domain, field);
  r.initialize_particles(n, APR::parameters::features(true, CGAL::parameters::random_seed(seed)));
  run.curves = r.number_of_feature_curves();
  run.corners = r.number_of_corners();
  run.feature_particles = r.number_of_feature_particles();
  r.optimize(CGAL::parameters::number_of_iterations(iterations));
  const auto st = r.extract_mesh(run.out);
  EXPECT_TRUE(st.valid) << st.failure;
  if(!st.valid) return run;
  run.conformity = APR::compute_feature_conformity(run.square, run.out, 60.0);
  const auto q = APR::compute_output_quality(run.out, r);
  run.G_avg = q.G_avg;
  run.theta_min = q.theta_min_deg;
  return run;
}

// the cube of make_cube(0.05) under the uniform metric diag(a, 1, 1), 1,500 vertices,
// 60 iterations, its edges and corners as features
APR::Mesh_quality remesh_stretched_cube(double a, unsigned int seed)
{
  const Mesh cube = make_cube(0.05);
  APR::Uniform_metric_field::Tensor M = APR::Uniform_metric_field::Tensor::Identity();
  M(0, 0) = a;
  const APR::Uniform_metric_field field(M);
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(cube, field);
  r.initialize_particles(1500, APR::parameters::sharp_angle(60.0, CGAL::parameters::random_seed(seed)));
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out);
  EXPECT_TRUE(st.valid) << st.failure;
  const APR::Feature_conformity c = APR::compute_feature_conformity(cube, out, 60.0);
  EXPECT_EQ(c.corners, 8u);
  EXPECT_LT(c.max_feature_distance, 1e-9);
  EXPECT_LT(c.max_corner_distance, 1e-9);
  return APR::compute_output_quality(out, r);
}

TEST(Features, PostPassRaisesTheAnglesTheQualityMeasureSees)
{
  // Under diag(4, 1, 1) a particle on an edge of the cube has the mean normal of its two
  // faces, so its guarded metric (the metric's tangent part plus lambda_max along that
  // normal) measures an edge into either face otherwise than the metric does.  The
  // post-pass measures the angles of its stars in the metric field, as the quality
  // measures of Sec. 4.5 do (triangle_min_angle(), Dual_mesh::field_metrics), its last
  // flips keep those angles, and it relocates the surface particles that crowd an edge
  // (relocate_crowded_vertices()).  Pinned runs: seed 1 theta_min 30.7, none below 30
  // (28.7 and 0.03 % measured in the guarded metrics, as before); seed 2 28.0 (20.2).
  const APR::Mesh_quality q1 = remesh_stretched_cube(4.0, 1);
  EXPECT_GE(q1.theta_min_deg, 30.0);
  EXPECT_EQ(q1.percent_min_angle_below_30, 0.0);
  EXPECT_GT(q1.G_avg, 0.90);
  const APR::Mesh_quality q2 = remesh_stretched_cube(4.0, 2);
  EXPECT_GE(q2.theta_min_deg, 25.0);
}

// The post-pass makes no chord of a feature curve that lowers the angles: CGAL's
// lion-head.off with the program's curvature metric and sharp angle 60, 4,000 vertices,
// 60 iterations, seed 0 (the data-set sweep's run).  The first flips joined particles
// 108 and 110 of a crease over 109 (G in the guarded metrics 0.182 -> 0.196, the smallest
// angle in the metric field 20.5 -> 5.9), then 108 to the corner at the curve's end, and
// the triangles of those four vertices kept 7.5 and 4.7 degrees to the end: theta_min 4.7
// (17.0 before the post-pass measured its angles in the metric field); 22.4 now.
TEST(Features, NoChordOfACurveLowersTheAngles)
{
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "4,000 particles on a real mesh: too slow under ThreadSanitizer, which the other tests cover";
#endif
  APR_EXTRACT_DATA_SET_MESH(path, "lion-head.off", testing::TempDir() + "apr_curve_chords");
  Mesh in;
  ASSERT_TRUE(CGAL::IO::read_OFF(path, in));
  const auto metric = APR::make_curvature_metric_field(in);
  typedef std::remove_const_t<decltype(metric)> Metric;
  CGAL::Anisotropic_particle_remesher<Mesh, Metric> r(in, metric);
  r.initialize_particles(4000, APR::parameters::sharp_angle(60.0, CGAL::parameters::random_seed(0)));
  ASSERT_GT(r.number_of_feature_curves(), 0u);
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out, CGAL::parameters::number_of_relaxation_steps(1));
  ASSERT_TRUE(st.valid) << st.failure;
  const APR::Mesh_quality q = APR::compute_output_quality(out, r);
  std::printf("lion-head, curvature, 4000 particles: theta_min %.2f G_avg %.4f %.3f %% below 30\n",
              q.theta_min_deg, q.G_avg, q.percent_min_angle_below_30);
  EXPECT_GE(q.theta_min_deg, 15.0);
}

// fandisk of CGAL's data set, isotropic, sharp angle 60, 4,000 vertices, 60 iterations (the
// corpus's run).  Its fillets fade: continued by hysteresis (extend_fading_creases()), the
// creases they leave below 60 degrees are features too, and the Hausdorff distance, at
// those creases before, went from 0.497 % of the diagonal to 0.195 %.  The curve particles
// of its fillets slid apart with the surface particles next to them (intervals 1.22 and
// 2.59 % of the diagonal after 1.56 % at rest) and their chords strayed 0.033 % from the
// crease; their chords now stay within the chord tolerance, 0.015 %, or within their
// error at rest (Particle_system::within_chord_tolerance()): 0.0236 %.
TEST(Features, FandiskKeepsItsFadingCreasesAndItsChords)
{
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "4,000 particles on a real mesh: too slow under ThreadSanitizer, which the other tests cover";
#endif
  APR_EXTRACT_DATA_SET_MESH(path, "fandisk.off", testing::TempDir() + "apr_fandisk_chords");
  Mesh in;
  ASSERT_TRUE(CGAL::IO::read_OFF(path, in));
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(in, metric);
  r.initialize_particles(4000, APR::parameters::sharp_angle(60.0, CGAL::parameters::random_seed(0)));
  EXPECT_EQ(r.number_of_feature_curves(), 35u);
  EXPECT_EQ(r.number_of_corners(), 25u);
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out, CGAL::parameters::number_of_relaxation_steps(1));
  ASSERT_TRUE(st.valid) << st.failure;
  const APR::Feature_conformity c = APR::compute_feature_conformity(in, out, 60.0);
  const double hausdorff = APR::hausdorff_percent_bbox_diagonal(out, in);
  const APR::Mesh_quality q = APR::compute_output_quality(out, r);
  std::printf("fandisk, isotropic, 4000 particles: feature max %.4f %% corners %.2g %% Hausdorff %.3f %% "
              "theta_min %.2f G_avg %.4f\n", c.max_feature_distance, c.max_corner_distance, hausdorff,
              q.theta_min_deg, q.G_avg);
  EXPECT_EQ(c.max_corner_distance, 0.0);
  EXPECT_LT(c.max_feature_distance, 0.025);
  EXPECT_LT(hausdorff, 0.25);
  EXPECT_GE(q.G_avg, 0.89);
}

TEST(Features, PlanarSquareBorderAndCornersAreKept)
{
  // stretch 5 across x: short edges along x
  const Planar_square_run run = remesh_planar_square(40, 40, 25.0, 1.0, 800, 2, 80);
  EXPECT_EQ(run.curves, 4u);   // the border, split at its four corners
  EXPECT_EQ(run.corners, 4u);
  EXPECT_NEAR(run.conformity.area_ratio, 1.0, 1e-9);
  EXPECT_LT(run.conformity.max_corner_distance, 1e-12);
  EXPECT_LT(run.conformity.max_feature_distance, 1e-9);
  // every output border vertex is on the border of the square
  for(auto h : halfedges(run.out))
    if(is_border(h, run.out))
    {
      const Point& p = run.out.point(target(h, run.out));
      EXPECT_LT(std::min({p.x(), 1.0 - p.x(), p.y(), 1.0 - p.y()}), 1e-9);
    }
  EXPECT_GT(run.G_avg, 0.9);
  EXPECT_GT(run.theta_min, 30.0);
}

TEST(Features, ThinStripIsTiledByTwoStaggeredRows)
{
  // Fig. 5 in small: the unit square under diag(60^2, 1) is, in the metric, a strip 60
  // long and 1 wide; 120 vertices give a spacing about the width, so no row of surface
  // particles fits between the two rows of the border (Thin_patches.h)
  const std::size_t n = 120;
  const Planar_square_run run = remesh_planar_square(60, 4, 3600.0, 1.0, n, 1, 40);
  // all but the one surface particle the remesher keeps are on the border
  EXPECT_GE(run.feature_particles, n - 1);
  EXPECT_NEAR(run.conformity.area_ratio, 1.0, 1e-9);
  EXPECT_LT(run.conformity.max_corner_distance, 1e-12);
  // staggered rows 1 apart with spacing s ~ 1: near equilateral triangles (G = 0.957 for
  // s = 1, 1 for s = 2 / sqrt 3); rows in line would make right isosceles ones (G = 0.717,
  // 45 degrees)
  EXPECT_GT(run.G_avg, 0.9);
  EXPECT_GT(run.theta_min, 30.0);
}

TEST(Features, ConstrainedEdgesAreFollowed)
{
  // a constrained polyline across the square (the diagonal y = x) and a constrained
  // vertex at its middle: both kept, and the diagonal splits the square in two patches
  Mesh square;
  APR::make_planar_rectangle(square, 1.0, 1.0, 30, 30);
  auto ecm = square.add_property_map<Mesh::Edge_index, bool>("e:c", false).first;
  auto vcm = square.add_property_map<Mesh::Vertex_index, bool>("v:c", false).first;
  std::size_t on_diagonal = 0;
  for(auto e : edges(square))
  {
    const Point a = square.point(source(e, square)), b = square.point(target(e, square));
    if(std::abs(a.x() - a.y()) < 1e-12 && std::abs(b.x() - b.y()) < 1e-12) { ecm[e] = true; ++on_diagonal; }
  }
  if(on_diagonal == 0) GTEST_SKIP() << "the grid's diagonals do not run along y = x";
  for(auto v : vertices(square))
    if(std::abs(square.point(v).x() - 0.5) < 1e-12 && std::abs(square.point(v).y() - 0.5) < 1e-12) vcm[v] = true;
  typedef APR::Planar_domain_traits<Mesh> Domain;
  const Domain domain(square);
  const APR::Uniform_metric_field field(Domain::tensor(1.0, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field, Domain> r(domain, field);
  r.initialize_particles(600, CGAL::parameters::edge_is_constrained_map(ecm).vertex_is_constrained_map(vcm).random_seed(3));
  EXPECT_EQ(r.number_of_corners(), 5u);          // 4 corners and the constrained vertex
  EXPECT_EQ(r.number_of_feature_curves(), 6u);   // 4 sides, 2 halves of the diagonal
  r.optimize(CGAL::parameters::number_of_iterations(60));
  Mesh out;
  const auto st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  bool centre = false;
  for(auto v : vertices(out)) centre = centre || CGAL::squared_distance(out.point(v), Point(0.5, 0.5, 0)) < 1e-24;
  EXPECT_TRUE(centre);
  // no output edge crosses the diagonal: its two ends are not strictly on both sides
  for(auto e : edges(out))
  {
    const Point a = out.point(source(e, out)), b = out.point(target(e, out));
    const double sa = a.y() - a.x(), sb = b.y() - b.x();
    EXPECT_FALSE((sa > 1e-9 && sb < -1e-9) || (sa < -1e-9 && sb > 1e-9));
  }
}

TEST(Features, ClosedSmoothSurfaceIsUnchanged)
{
  // no border, no sharp edge: the same particles and mesh with or without features
  Mesh sphere;
  APR::make_icosphere(sphere, 1.0, 3);
  const APR::Uniform_metric_field field;
  auto run = [&](bool features) {
    CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(sphere, field);
    r.initialize_particles(300, APR::parameters::features(features, APR::parameters::sharp_angle(60.0)));
    EXPECT_EQ(r.number_of_feature_particles(), 0u);
    r.optimize(CGAL::parameters::number_of_iterations(30));
    Mesh out;
    EXPECT_TRUE(r.extract_mesh(out).valid);
    return r.particle_points(); };
  EXPECT_EQ(run(true), run(false));
}

TEST(Features, SameResultForAnyNumberOfThreads)
{
  const Mesh cube = make_cube(0.1);
  const APR::Uniform_metric_field field;
  auto run = [&](int threads) {
    CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(cube, field);
    r.initialize_particles(400, APR::parameters::sharp_angle(60.0, APR::parameters::number_of_threads(threads)));
    r.optimize(APR::parameters::number_of_threads(threads, CGAL::parameters::number_of_iterations(30)));
    Mesh out;
    EXPECT_TRUE(r.extract_mesh(out, APR::parameters::number_of_threads(threads)).valid);
    return r.particle_points(); };
  EXPECT_EQ(run(1), run(2));
}

TEST(Features, ShortSharpChainsThatEndNowhereArePruned)
{
  // the cube's 12 edges, plus chains marked sharp by hand: an isolated path of two edges
  // and a spur of one edge from a cube edge into a face, and a triangle's loop
  const Mesh cube = make_cube(0.1);
  std::vector<char> sharp(num_edges(cube), 0), kept(num_edges(cube), 0), constrained(num_vertices(cube), 0);
  auto sharp_map = boost::make_iterator_property_map(sharp.begin(), get(boost::edge_index, cube));
  PMP::detect_sharp_edges(cube, 60.0, sharp_map);
  const std::vector<char> cube_edges = sharp;
  auto nearest = [&](const Point& p) {
    Mesh::Vertex_index best;
    for(auto v : vertices(cube))
      if(best == Mesh::null_vertex() || CGAL::squared_distance(cube.point(v), p) < CGAL::squared_distance(cube.point(best), p)) best = v;
    return best; };
  auto is_interior = [&](Mesh::Vertex_index v) { const Point& p = cube.point(v); return p.x() > 0.01 && p.x() < 0.99 && p.y() > 0.01 && p.y() < 0.99; };
  std::size_t marked = 0;
  // a path of two edges on the face z = 0
  Mesh::Halfedge_index h = halfedge(nearest(Point(0.5, 0.5, 0.0)), cube);
  sharp[edge(h, cube)] = 1;
  sharp[edge(next(h, cube), cube)] = 1;
  marked += 2;
  // a spur from the edge y = z = 0 into the face z = 0
  for(auto g : CGAL::halfedges_around_source(nearest(Point(0.5, 0.0, 0.0)), cube))
    if(is_interior(target(g, cube)) && cube.point(target(g, cube)).z() == 0.0) { sharp[edge(g, cube)] = 1; ++marked; break; }
  // a triangle of the face z = 1
  h = halfedge(face(halfedge(nearest(Point(0.5, 0.5, 1.0)), cube), cube), cube);
  for(int k = 0; k < 3; ++k, h = next(h, cube)) sharp[edge(h, cube)] = 1;
  marked += 3;
  ASSERT_EQ(marked, 6u);
  auto length = [&](Mesh::Halfedge_index g) { return std::sqrt(CGAL::squared_distance(cube.point(source(g, cube)), cube.point(target(g, cube)))); };
  const auto eimap = get(boost::edge_index, cube);
  const auto vimap = get(boost::vertex_index, cube);
  // shorter than 0.05: every chain is longer, nothing goes
  std::vector<char> s = sharp;
  APR::internal::prune_short_sharp_chains(cube, eimap, vimap, kept, constrained, 0.05, length, s);
  EXPECT_EQ(s, sharp);
  // shorter than 0.5: the hand-made chains go, the cube's edges (1 long, between corners) stay
  s = sharp;
  APR::internal::prune_short_sharp_chains(cube, eimap, vimap, kept, constrained, 0.5, length, s);
  EXPECT_EQ(s, cube_edges);
  // through the remesher: the cube keeps its 12 curves and 8 corners
  const APR::Uniform_metric_field field;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(cube, field);
  r.initialize_particles(400, APR::parameters::sharp_angle(60.0));
  EXPECT_EQ(r.number_of_feature_curves(), 12u);
  EXPECT_EQ(r.number_of_corners(), 8u);
}

TEST(Features, TooFewVerticesForTheFeaturesIsBadInput)
{
  const Mesh cube = make_cube(0.1);
  const APR::Uniform_metric_field field;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(cube, field);
  // 8 corners take more than 6 vertices
  EXPECT_THROW(r.initialize_particles(6, APR::parameters::sharp_angle(60.0)), APR::Bad_input_error);
}

TEST(Features, OffUnlessAsked)
{
  // without features(true), sharp_angle or a constrained map: the paper's method
  Mesh square;
  APR::make_planar_rectangle(square, 1.0, 1.0, 10, 10);
  const APR::Uniform_metric_field field;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(square, field);
  r.initialize_particles(50);
  EXPECT_EQ(r.number_of_feature_particles(), 0u);
  r.initialize_particles(50, APR::parameters::features(true));
  EXPECT_EQ(r.number_of_corners(), 4u);
  EXPECT_GT(r.number_of_feature_particles(), 4u);
}

// a regular polygon of `corners` vertices (radius 1, z = 0), each side split into `split`
// straight pieces, the inside meshed by CGAL's isotropic remeshing (the border kept)
Mesh make_polygon_domain(int corners, int split, double edge_length)
{
  Mesh m;
  const double pi = 3.14159265358979323846;
  std::vector<Mesh::Vertex_index> ring;
  for(int c = 0; c < corners; ++c)
  {
    const Point a(std::cos(2 * pi * c / corners), std::sin(2 * pi * c / corners), 0);
    const Point b(std::cos(2 * pi * (c + 1) / corners), std::sin(2 * pi * (c + 1) / corners), 0);
    for(int k = 0; k < split; ++k)
    {
      const double t = double(k) / split;
      ring.push_back(m.add_vertex(Point(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), 0)));
    }
  }
  const auto center = m.add_vertex(Point(0, 0, 0));
  for(std::size_t i = 0; i < ring.size(); ++i) m.add_face(center, ring[i], ring[(i + 1) % ring.size()]);
  PMP::isotropic_remeshing(faces(m), edge_length, m, CGAL::parameters::number_of_iterations(5).protect_constraints(true));
  m.collect_garbage();
  return m;
}

TEST(Features, CoarsePolygonBorderIsFollowedThroughItsTurns)
{
  // a 24-gon: its border turns by 15 degrees at each vertex, less than the corner angle
  // (60), so these vertices are not corners; a side is about 3.4 spacings of 600 particles.
  // A particle goes through each turn (Feature_curve::turns), so the output's border is
  // the polygon itself; its chords would otherwise cut 1.5 % of a spacing off each vertex
  const Mesh poly = make_polygon_domain(24, 6, 0.04);
  typedef APR::Planar_domain_traits<Mesh> Domain;
  const Domain domain(poly);
  const APR::Uniform_metric_field field(Domain::tensor(1.0, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field, Domain> r(domain, field);
  r.initialize_particles(600, APR::parameters::features(true, CGAL::parameters::random_seed(1)));
  EXPECT_EQ(r.number_of_corners(), 0u);   // one loop, its seam an anchor but no corner
  r.optimize(CGAL::parameters::number_of_iterations(40));
  Mesh out;
  const auto st = r.extract_mesh(out);
  ASSERT_TRUE(st.valid) << st.failure;
  EXPECT_EQ(num_vertices(out), 600u);
  const APR::Feature_conformity c = APR::compute_feature_conformity(poly, out, 60.0);
  EXPECT_LT(c.max_feature_distance, 1e-9);
  EXPECT_NEAR(c.area_ratio, 1.0, 1e-9);
  // every vertex of the polygon is an output vertex
  const double pi = 3.14159265358979323846;
  for(int k = 0; k < 24; ++k)
  {
    const Point p(std::cos(2 * pi * k / 24), std::sin(2 * pi * k / 24), 0);
    double best = 1e9;
    for(auto v : vertices(out)) best = std::min(best, std::sqrt(CGAL::squared_distance(p, out.point(v))));
    EXPECT_LT(best, 1e-9) << "polygon vertex " << k;
  }
  const auto q = APR::compute_output_quality(out, r);
  EXPECT_GT(q.G_avg, 0.9);
  EXPECT_GT(q.theta_min_deg, 25.0);
}

TEST(Features, SurfaceIsGradedNextToBentCurves)
{
  // the border of a 600-gon (a fine polyline of a circle: no kink at the scale of the
  // particles) sampled by the chord-error bound more densely than the surface: the spacing
  // h / sigma of the surface grows from the curve's at most by the gradation slope per unit
  // of length along the input's edges, up to h (Feature_grading.h)
  const Mesh poly = make_polygon_domain(600, 1, 0.05);
  typedef APR::Planar_domain_traits<Mesh> Domain;
  const Domain domain(poly);
  namespace APRi = APR::internal;
  APRi::Surface_features F;
  APRi::Feature_settings settings;
  auto no = CGAL::Static_boolean_property_map<Mesh::Edge_index, false>();
  auto no_v = CGAL::Static_boolean_property_map<Mesh::Vertex_index, false>();
  APRi::detect_features(domain, settings, no, no_v, F);
  const APR::Uniform_metric_field field(Domain::tensor(1.0, 0.0, 1.0));
  APRi::measure_curves<false>(domain, field, F);
  F.max_chord_density = 4.0;
  const double h = 0.1, eps = 2e-4;
  APRi::adapt_curves(domain, F, h, eps);
  ASSERT_EQ(F.curves.size(), 1u);
  EXPECT_TRUE(F.curves[0].turns.empty());   // it bends evenly: no kink
  auto length = [&](int f, int ka, int kb) {
    return APRi::segment_metric_length<Domain, APR::Uniform_metric_field, false>(domain, field, f, ka, kb); };
  const APRi::Density_scale scale = APRi::graded_density_scale(domain, F, h, length);
  ASSERT_FALSE(scale.empty());
  // on the border: sigma is the chord density, sqrt(8 eps / kappa) apart for the
  // curvature kappa = turn / side of the polygon, over h; 1 within half the radius
  const double pi = 3.14159265358979323846, side = 2.0 * std::sin(pi / 600.0), kappa = (2.0 * pi / 600.0) / side;
  const double expected = std::min(4.0, h / std::sqrt(8.0 * eps / kappa));
  double border_max = 0.0, center = 0.0, slope_excess = 0.0;
  for(std::size_t f = 0; f < domain.number_of_faces(); ++f)
  {
    const auto fp = domain.face_points(f);
    for(int k = 0; k < 3; ++k)
    {
      const double r2 = CGAL::squared_distance(fp[k], Point(0, 0, 0));
      if(r2 > 0.999) border_max = std::max(border_max, scale.corner[f][k]);
      if(r2 < 0.25) center = std::max(center, scale.corner[f][k]);
      const int l = (k + 1) % 3;
      const double e = std::sqrt(CGAL::squared_distance(fp[k], fp[l]));
      slope_excess = std::max(slope_excess, std::abs(h / scale.corner[f][k] - h / scale.corner[f][l]) - APRi::gradation_slope * e);
    }
  }
  EXPECT_NEAR(border_max, expected, 1e-9 * expected);
  EXPECT_GT(border_max, 1.5);
  EXPECT_EQ(center, 1.0);
  EXPECT_LT(slope_excess, 1e-12);
}

} // namespace

// an isosceles triangle of the plane z = 0 with a 20-degree apex at the origin (its other
// angles 80), sides of length 1, triangulated at an edge length of 0.02
Mesh make_acute_triangle()
{
  const double half = 10.0 * 3.14159265358979323846 / 180.0;
  Mesh tri;
  {
    const Point p[3] = {Point(0, 0, 0), Point(std::cos(half), -std::sin(half), 0), Point(std::cos(half), std::sin(half), 0)};
    std::vector<Mesh::Vertex_index> ring;
    for(int c = 0; c < 3; ++c)
      for(int k = 0; k < 8; ++k)
      {
        const double t = k / 8.0;
        const Point& a = p[c];
        const Point& b = p[(c + 1) % 3];
        ring.push_back(tri.add_vertex(Point(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), 0)));
      }
    const auto center = tri.add_vertex(Point(2.0 * std::cos(half) / 3.0, 0, 0));
    for(std::size_t i = 0; i < ring.size(); ++i) tri.add_face(center, ring[i], ring[(i + 1) % ring.size()]);
    PMP::isotropic_remeshing(faces(tri), 0.02, tri, CGAL::parameters::number_of_iterations(3).protect_constraints(true));
    tri.collect_garbage();
  }
  return tri;
}

// `tri` remeshed with its features, isotropic, 300 vertices, seed 1; its corner count in
// `corners` (the output is empty if the extraction failed)
Mesh remesh_acute_triangle(const Mesh& tri, unsigned iterations, std::size_t& corners)
{
  typedef APR::Planar_domain_traits<Mesh> Domain;
  const Domain domain(tri);
  const APR::Uniform_metric_field field(Domain::tensor(1.0, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field, Domain> r(domain, field);
  r.initialize_particles(300, APR::parameters::features(true, CGAL::parameters::random_seed(1)));
  r.optimize(CGAL::parameters::number_of_iterations(iterations));
  Mesh out;
  const auto st = r.extract_mesh(out);
  EXPECT_TRUE(st.valid) << st.failure;
  if(!st.valid) out.clear();
  corners = r.number_of_corners();
  return out;
}

TEST(Features, AcuteCornerSectorsAreFound)
{
  // the output's feature edges at a corner lie on the input's sides, so the sector there
  // is the input's angle exactly, in any metric (measured in the metric at the corner)
  const double pi = 3.14159265358979323846, half = 10.0 * pi / 180.0;
  const Mesh tri = make_acute_triangle();
  std::size_t corners = 0;
  const Mesh out = remesh_acute_triangle(tri, 40, corners);
  ASSERT_EQ(corners, 3u);

  const std::vector<Eigen::Matrix3d> euclidean;
  const APR::Acute_corners a = APR::compute_acute_corners(tri, out, euclidean, 60.0, 40.0);
  EXPECT_EQ(a.corner_vertices, 3u);
  EXPECT_EQ(a.acute_sectors, 1u);
  EXPECT_NEAR(a.min_sector_angle_deg, 20.0, 1e-6);
  ASSERT_EQ(a.forced_faces.size(), num_faces(out));
  ASSERT_GE(a.number_of_forced_faces, 1u);
  const auto fimap = CGAL::get_initialized_face_index_map(out);
  for(auto f : faces(out))
  {
    if(!a.forced_faces[get(fimap, f)]) continue;
    bool at_apex = false;   // a forced triangle has the apex as a vertex
    for(auto v : vertices_around_face(halfedge(f, out), out))
      at_apex = at_apex || CGAL::squared_distance(out.point(v), Point(0, 0, 0)) == 0.0;
    EXPECT_TRUE(at_apex);
  }
  // the 80-degree corners are not acute below 40, they are below 90
  EXPECT_EQ(APR::compute_acute_corners(tri, out, euclidean, 60.0, 90.0).acute_sectors, 3u);

  // in the metric diag(4, 1) the apex's half angle is atan(tan(10) / 2)
  std::vector<Eigen::Matrix3d> stretched(num_vertices(out), Eigen::Vector3d(4.0, 1.0, 0.0).asDiagonal().toDenseMatrix());
  const APR::Acute_corners s = APR::compute_acute_corners(tri, out, stretched, 60.0, 40.0);
  EXPECT_NEAR(s.min_sector_angle_deg, 2.0 * std::atan(std::tan(half) / 2.0) * 180.0 / pi, 1e-6);
}

// the angles (degrees) of triangle f of a planar mesh, the one at vertex `at` first
std::array<double, 3> triangle_angles(const Mesh& m, Mesh::Face_index f, Mesh::Vertex_index at)
{
  std::vector<Point> p;
  auto h = halfedge(f, m);
  while(target(h, m) != at) h = next(h, m);
  for(int k = 0; k < 3; ++k, h = next(h, m)) p.push_back(m.point(target(h, m)));
  std::array<double, 3> a;
  for(int k = 0; k < 3; ++k)
  {
    const K::Vector_3 u = p[std::size_t((k + 1) % 3)] - p[std::size_t(k)], v = p[std::size_t((k + 2) % 3)] - p[std::size_t(k)];
    a[std::size_t(k)] = std::acos(u * v / std::sqrt(u.squared_length() * v.squared_length())) * 180.0 / 3.14159265358979323846;
  }
  return a;
}

TEST(Features, TrianglesBesideAnAcuteCornerAreNotHeldByIt)
{
  // The corner triangle of a 20-degree apex keeps the input's angle there wherever its two
  // other vertices slide on the sides, so the post-pass does not count that angle in the
  // stars it raises (forced_corner_angle()).  A pinned run (deterministic: 300 vertices,
  // seed 1, 100 iterations): the triangles at the corner triangle's vertices reach 37.2
  // degrees and its own other angles 31.4; with the angle counted, the stars of the apex's
  // two neighbours could not rise above it, 24.5 degrees there.  (Over seeds 1 to 6 the
  // smallest angle beside the corner is 23.6 to 37.2 with and 24.5 to 31.8 without: the
  // rule frees the stars, it does not guarantee 30 on every run.)
  std::size_t corners = 0;
  const Mesh out = remesh_acute_triangle(make_acute_triangle(), 100, corners);
  Mesh::Vertex_index apex;
  for(auto v : vertices(out))
    if(CGAL::squared_distance(out.point(v), Point(0, 0, 0)) == 0.0) apex = v;
  ASSERT_NE(apex, Mesh::null_vertex());
  // one triangle fills the sector; "beside" are the others at its three vertices
  ASSERT_EQ(degree(apex, out), 2u);
  const Mesh::Face_index corner = face(halfedge(apex, out), out) != Mesh::null_face()
                                    ? face(halfedge(apex, out), out) : face(opposite(halfedge(apex, out), out), out);
  const std::array<double, 3> a = triangle_angles(out, corner, apex);
  EXPECT_NEAR(a[0], 20.0, 1e-6);
  EXPECT_GE(std::min(a[1], a[2]), 20.0);
  double beside = 180.0;
  std::size_t triangles_beside = 0;
  for(auto v : vertices_around_face(halfedge(corner, out), out))
    for(auto f : faces_around_target(halfedge(v, out), out))
      if(f != Mesh::null_face() && f != corner)
      {
        const std::array<double, 3> b = triangle_angles(out, f, v);
        beside = std::min(beside, *std::min_element(b.begin(), b.end()));
        ++triangles_beside;
      }
  EXPECT_GE(triangles_beside, 2u);
  EXPECT_GE(beside, 30.0);
}

TEST(Features, SmallIslandsOfSharpEdgesArePruned)
{
  // a unit sphere (level-3 icosphere, 642 vertices) with one of its 5-valent vertices
  // pushed out by 30 %: a spike whose 5 faces are bounded by sharp edges only (5 spokes of
  // 0.339 and 5 base edges of 0.162, dihedral angles 62 to 67 degrees)
  Mesh sphere;
  APR::make_ellipsoid(sphere, 1.0, 1.0, 1.0, 3);
  ASSERT_EQ(num_vertices(sphere), 642u);
  Mesh::Vertex_index apex;
  for(auto v : vertices(sphere))
    if(degree(v, sphere) == 5) { apex = v; break; }
  ASSERT_NE(apex, Mesh::null_vertex());
  sphere.point(apex) = CGAL::ORIGIN + 1.3 * (sphere.point(apex) - CGAL::ORIGIN);
  std::vector<char> sharp(num_edges(sphere), 0), kept(num_edges(sphere), 0), constrained(num_vertices(sphere), 0);
  PMP::detect_sharp_edges(sphere, 60.0, boost::make_iterator_property_map(sharp.begin(), get(boost::edge_index, sphere)));
  ASSERT_EQ(std::count(sharp.begin(), sharp.end(), 1), 10);
  auto length = [&](Mesh::Halfedge_index g) {
    return std::sqrt(CGAL::squared_distance(sphere.point(source(g, sphere)), sphere.point(target(g, sphere)))); };
  auto area = [&](Mesh::Face_index f) {
    const Mesh::Halfedge_index h = halfedge(f, sphere);
    return std::sqrt(CGAL::squared_area(sphere.point(source(h, sphere)), sphere.point(target(h, sphere)),
                                        sphere.point(target(next(h, sphere), sphere)))); };
  double face = 0.0;   // the area of a face of the spike
  for(auto f : faces_around_target(halfedge(apex, sphere), sphere)) face = std::max(face, area(f));
  const auto eimap = get(boost::edge_index, sphere);
  // every chain is one edge between vertices of feature degree 3 or 5: no spur, no loop
  std::vector<char> s = sharp;
  APR::internal::prune_short_sharp_chains(sphere, eimap, get(boost::vertex_index, sphere), kept, constrained, 1.0,
                                          length, s);
  EXPECT_EQ(s, sharp);
  // islands of one face (area 0.027, perimeter 0.84): with L = 0.55 (h = 0.275, half a cell
  // of sqrt(3) / 2 h^2 is 0.033, 2 L = 1.1) each face of the spike is one; with L = 0.4 (half
  // a cell 0.017, 2 L = 0.8) none is.  The big patch (the rest of the sphere, bounded by the
  // 5 base edges, perimeter 0.81 < 1.1) is no island: its area is not small
  const double L_above = 0.55, L_below = 0.4;
  EXPECT_FALSE(APR::internal::prune_small_sharp_islands(sphere, eimap, kept, L_below, length, area, s));
  EXPECT_EQ(s, sharp);
  EXPECT_TRUE(APR::internal::prune_small_sharp_islands(sphere, eimap, kept, L_above, length, area, s));
  EXPECT_EQ(std::count(s.begin(), s.end(), 1), 0);
  // a constrained (kept) spoke: its two faces are no islands, the three others join the
  // patches around them; the base edges of the two faces stay (between two large patches)
  s = sharp;
  std::vector<char> k2 = kept;
  for(auto e : edges(sphere))
    if(sharp[get(eimap, e)] && (source(halfedge(e, sphere), sphere) == apex || target(halfedge(e, sphere), sphere) == apex))
    { k2[get(eimap, e)] = 1; s[get(eimap, e)] = 0; break; }
  EXPECT_TRUE(APR::internal::prune_small_sharp_islands(sphere, eimap, k2, L_above, length, area, s));
  EXPECT_EQ(std::count(s.begin(), s.end(), 1), 2);
  // through the remesher, whose chains must be 2 spacings long (sqrt(2 A / (sqrt(3) n)),
  // A about 4 pi): at 100 particles (spacing 0.38, half a cell 0.063) the spike's faces
  // (0.027) go, at 2,000 (spacing 0.085, half a cell 0.0031) they stay, 10 curves between 6
  // corners
  const APR::Uniform_metric_field field;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> coarse(sphere, field), fine(sphere, field);
  coarse.initialize_particles(100, APR::parameters::sharp_angle(60.0));
  EXPECT_EQ(coarse.number_of_feature_curves(), 0u);
  fine.initialize_particles(2000, APR::parameters::sharp_angle(60.0));
  EXPECT_EQ(fine.number_of_feature_curves(), 10u);
  EXPECT_EQ(fine.number_of_corners(), 6u);
  EXPECT_GT(face, 0.02);
  EXPECT_LT(face, 0.035);
  // faces of no area but a perimeter above 2 L are no islands (long thin facets)
  s = sharp;
  EXPECT_FALSE(APR::internal::prune_small_sharp_islands(sphere, eimap, kept, 0.4, length,
                                                        [&](Mesh::Face_index) { return 0.0; }, s));
  // and with the perimeter small but the area above one cell, neither
  EXPECT_FALSE(APR::internal::prune_small_sharp_islands(sphere, eimap, kept, L_above, length,
                                                        [&](Mesh::Face_index) { return 1.0; }, s));
  EXPECT_EQ(s, sharp);
}

// a sheet z = tan(delta(u) / 2) |v| over [0, 1] x [-0.5, 0.5] (40 x 20 quads, each split
// into two triangles): a crease along v = 0 whose dihedral angle delta falls linearly from
// `delta0` at u = 0 to `delta1` at u = 1 (degrees), a fading fillet's crease
Mesh make_fading_crease(double delta0, double delta1)
{
  Mesh m;
  const int nu = 40, nv = 20;
  std::vector<Mesh::Vertex_index> v((nu + 1) * (nv + 1));
  for(int i = 0; i <= nu; ++i)
    for(int j = 0; j <= nv; ++j)
    {
      const double u = double(i) / nu, w = double(j) / nv - 0.5;
      const double delta = (delta0 + (delta1 - delta0) * u) * 3.14159265358979323846 / 180.0;
      v[i * (nv + 1) + j] = m.add_vertex(Point(u, w, std::tan(0.5 * delta) * std::abs(w)));
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const auto a = v[i * (nv + 1) + j], b = v[(i + 1) * (nv + 1) + j], c = v[(i + 1) * (nv + 1) + j + 1],
                 d = v[i * (nv + 1) + j + 1];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  return m;
}

TEST(Features, FadingCreasesAreContinuedByHysteresis)
{
  // fandisk's fillets fade: their creases fall below the sharp angle along their length, and
  // the output cut across them from there (5,000 vertices: Hausdorff distance 0.34 % of the
  // diagonal at creases of 33 to 51 degrees).  A crease from 90 down to 35 degrees: at 60
  // its edges with u < 6/11 are sharp; continued down to half the sharp angle (30), all 40
  // edges of v = 0 are, and no other edge
  namespace APRi = APR::internal;
  auto run = [](double delta0, double delta1, std::size_t& sharp_before) {
    const Mesh m = make_fading_crease(delta0, delta1);
    const auto eimap = get(boost::edge_index, m);
    std::vector<char> sharp(num_edges(m), 0), kept(num_edges(m), 0);
    PMP::detect_sharp_edges(m, 60.0, boost::make_iterator_property_map(sharp.begin(), eimap));
    for(auto e : edges(m)) kept[get(eimap, e)] = char(is_border(e, m));
    for(auto e : edges(m)) if(is_border(e, m)) sharp[get(eimap, e)] = 0;   // detect_sharp_edges() marks them too
    sharp_before = std::size_t(std::count(sharp.begin(), sharp.end(), 1));
    const APRi::Feature_settings s;   // the defaults: 1/2, 4/3 of the sharp angle, 30 and 5 degrees
    APRi::extend_fading_creases(m, eimap, get(boost::vertex_index, m), get(CGAL::vertex_point, m), kept,
                                s.fading_angle_ratio * 60.0, s.fading_peak_ratio * 60.0, s.fading_max_turn,
                                s.fading_max_rise, sharp);
    std::size_t on_crease = 0, elsewhere = 0;
    for(auto e : edges(m))
      if(sharp[get(eimap, e)])
        (m.point(source(halfedge(e, m), m)).y() == 0.0 && m.point(target(halfedge(e, m), m)).y() == 0.0 ? on_crease
                                                                                                        : elsewhere)++;
    return std::make_pair(on_crease, elsewhere);
  };
  std::size_t before = 0;
  const auto fading = run(90.0, 35.0, before);
  EXPECT_EQ(before, 22u);   // delta > 60 at the middle of the edge for u < 30 / 55: 21.8 of the 40 edges
  EXPECT_EQ(fading.first, 40u);
  EXPECT_EQ(fading.second, 0u);
  // ending at 25 degrees (below 30 for u > 60 / 65: the last 3.1 edges): continued to there
  const auto below = run(90.0, 25.0, before);
  EXPECT_EQ(below.first, 37u);
  EXPECT_EQ(below.second, 0u);
  // a crease never sharper than 75 degrees (below 4/3 of 60) is not continued: the sharp
  // edges of organic meshes barely above the threshold, continued, followed the
  // tessellation (knot2, lion)
  const auto weak = run(75.0, 35.0, before);
  EXPECT_EQ(weak.first, before);
  EXPECT_EQ(weak.second, 0u);
}
