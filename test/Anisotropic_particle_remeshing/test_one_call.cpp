// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// The one-call function CGAL::anisotropic_particle_remeshing(): the same mesh as the
// class run stage by stage with the same named parameters, its defaults, its output
// parameters, another output mesh type, and the quality of a known run.

#include <CGAL/anisotropic_particle_remeshing.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <vector>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// the ellipsoid x^2/36 + y^2/4 + z^2 = 1 (2,562 vertices) and its exact Eq. 30 metric
struct Ellipsoid
{
  Mesh mesh;
  APR::Curvature_metric_options options;
  Ellipsoid()
  {
    curvatures = APR::make_ellipsoid(mesh, 6.0, 2.0, 1.0, 4);
    options.smoothing_iterations = 0;
    options.floor_fraction = 0.0;
  }
  std::vector<APR::Principal_curvatures> curvatures;
};

TEST(One_call, SameMeshAsTheStagesOfTheClass)
{
  const Ellipsoid e;
  const auto metric = APR::make_curvature_metric_field(e.mesh, e.curvatures, e.options);
  Mesh by_call, by_stages;
  APR::Extraction_statistics stats;
  APR::Optimization_result result;
  const bool valid = CGAL::anisotropic_particle_remeshing(e.mesh, metric, by_call,
                       APR::parameters::number_of_vertices(600,
                         APR::parameters::extraction_statistics(stats,
                           APR::parameters::optimization_result(result,
                             CGAL::parameters::number_of_iterations(30).random_seed(3)))));
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> remesher(e.mesh, metric);
  const auto np = CGAL::parameters::number_of_iterations(30).random_seed(3);
  remesher.initialize_particles(600, np);
  const APR::Optimization_result r2 = remesher.optimize(np);
  const APR::Extraction_statistics s2 = remesher.extract_mesh(by_stages, np);
  ASSERT_TRUE(valid);
  ASSERT_TRUE(s2.valid);
  EXPECT_TRUE(stats.valid);
  EXPECT_EQ(stats.inserted_particles, 0u);
  EXPECT_EQ(num_vertices(by_call), 600u);
  EXPECT_EQ(stats.triangles, num_faces(by_call));
  EXPECT_EQ(stats.flips, s2.flips);
  EXPECT_EQ(result.iterations, r2.iterations);
  EXPECT_EQ(result.energy_final, r2.energy_final);
  EXPECT_GT(result.iterations, 0);
  ASSERT_EQ(num_faces(by_call), num_faces(by_stages));
  for(auto v : vertices(by_call))
    EXPECT_EQ(by_call.point(v), by_stages.point(v));
}

TEST(One_call, QualityOfAKnownRun)
{
  const Ellipsoid e;
  const auto metric = APR::make_curvature_metric_field(e.mesh, e.curvatures, e.options);
  Mesh out;
  APR::Extraction_statistics stats;
  ASSERT_TRUE(CGAL::anisotropic_particle_remeshing(e.mesh, metric, out,
                APR::parameters::number_of_vertices(1000,
                  APR::parameters::extraction_statistics(stats,
                    CGAL::parameters::number_of_iterations(50).random_seed(1)))));
  EXPECT_EQ(num_vertices(out), 1000u);
  const APR::Triangle_mesh_surface_traits<Mesh> surface(e.mesh);
  const APR::Mesh_quality q = APR::compute_mesh_quality(out, [&](Mesh::Vertex_index v) {
    const auto projected = surface.project(out.point(v));
    return metric(projected.second, projected.first); });
  // measured with this version: G_avg 0.9298, theta_min 40.39 degrees
  EXPECT_GE(q.G_avg, 0.925);
  EXPECT_GE(q.theta_min_deg, 38.0);
}

TEST(One_call, DefaultVertexCountAndAnotherOutputType)
{
  Mesh sphere;
  APR::make_ellipsoid(sphere, 1.0, 1.0, 1.0, 3); // 642 vertices
  ASSERT_EQ(num_vertices(sphere), 642u);
  const APR::Uniform_metric_field metric;
  CGAL::Polyhedron_3<K> out;
  ASSERT_TRUE(CGAL::anisotropic_particle_remeshing(sphere, metric, out,
                CGAL::parameters::number_of_iterations(20)));
  EXPECT_EQ(num_vertices(out), 642u); // default: the input's vertex count
  EXPECT_TRUE(out.is_valid() && out.is_closed() && out.is_pure_triangle());
  EXPECT_EQ(num_vertices(out) - num_edges(out) + num_faces(out), 2u); // a sphere
}

TEST(One_call, TooFewVerticesIsBadInput)
{
  Mesh sphere;
  APR::make_ellipsoid(sphere, 1.0, 1.0, 1.0, 1);
  Mesh out;
  EXPECT_THROW(CGAL::anisotropic_particle_remeshing(sphere, APR::Uniform_metric_field(), out,
                 APR::parameters::number_of_vertices(2)), APR::Bad_input_error);
}

} // namespace
