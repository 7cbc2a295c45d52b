// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// Medit interop: .mesh surfaces and .sol metrics read (read_input_mesh(),
// read_metric_file_for_mesh()), written (write_medit_mesh(), write_medit_sol(),
// write_metric_file()) and read back.  Every error is checked for the file, the line
// and a key phrase; values are checked exactly.

#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_medit_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_medit_sol.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_medit_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_medit_sol.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_metric_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

std::string medit_error_of(const std::function<void()>& f)
{
  try { f(); }
  catch(const APR::Bad_input_error& e) { return e.what(); }
  catch(const std::exception& e) { return std::string("WRONG EXCEPTION: ") + e.what(); }
  return "NO EXCEPTION";
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }
bool ends_with(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "' lacks '" << (part) << "'"

// A 2 x 1 strip in z = 0: one quadrilateral (its diagonals 1-5 of length sqrt(2) and
// 2-4 of length sqrt(2), split along 1-5) and two triangles, with sections to ignore.
const char* const strip_mesh =
  "MeshVersionFormatted 2\n"
  "# a comment\n"
  "Dimension 3\n"
  "Vertices\n6\n"
  "0 0 0 1\n1 0 0 1\n2 0 0 1\n0 1 0 1\n1 1 0 1\n2 1.5 0 1\n"
  "Quadrilaterals\n1\n1 2 5 4 0\n"
  "Triangles\n2\n2 3 6 0\n2 6 5 0\n"
  "Edges\n2\n1 2 0\n2 3 0\n"
  "Corners 2 1 3\n"
  "End\n";

class Medit_io : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = std::filesystem::temp_directory_path()
            / ("apr_test_medit_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(m_dir);
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }

  std::string write(const std::string& name, const std::string& content) const
  {
    const std::string path = (m_dir / name).string();
    std::ofstream out(path, std::ios::binary);
    out << content;
    return path;
  }

  // the error of reading `content` as a .mesh input
  std::string mesh_error(const std::string& content) const
  {
    const std::string path = write("m.mesh", content);
    Mesh tm;
    std::vector<std::string> w;
    return medit_error_of([&] { APR::read_input_mesh(path, tm, w); });
  }

  // the error of reading `content` as a .sol metric for `n` vertices
  std::string sol_error(const std::string& content, std::size_t n, bool planar) const
  {
    const std::string path = write("m.sol", content);
    return medit_error_of([&] { APR::read_medit_sol(path, n, planar); });
  }

  std::filesystem::path m_dir;
};

const std::string sol_head_3 = "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n";
const std::string sol_head_2 = "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n";

// ---- .mesh ------------------------------------------------------------------------------

TEST_F(Medit_io, MeshWithQuadrilateralsAndIgnoredSections)
{
  const std::string path = write("strip.mesh", strip_mesh);
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(path, tm, w, &origin);
  EXPECT_EQ(num_vertices(tm), 6u);
  EXPECT_EQ(num_faces(tm), 4u);
  EXPECT_TRUE(CGAL::is_triangle_mesh(tm));
  ASSERT_EQ(origin.file_vertex.size(), 6u);
  for(std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(origin.file_vertex[i], i);
  EXPECT_EQ(tm.point(Mesh::Vertex_index(5)), Point(2, 1.5, 0));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], path + ": split 1 quadrilateral into two triangles, along the shorter diagonal");
  EXPECT_EQ(w[1], path + ": ignored the sections Edges, Corners (only Vertices, Triangles and "
                         "Quadrilaterals describe the surface)");
  // the soup: the quadrilateral 1 2 5 4 split along 1-5 (0-based 0 4), first
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  w.clear();
  APR::read_medit_mesh(path, points, polygons, w);
  ASSERT_EQ(polygons.size(), 4u);
  EXPECT_EQ(polygons[0], (std::vector<std::size_t>{0, 1, 4}));
  EXPECT_EQ(polygons[1], (std::vector<std::size_t>{0, 4, 3}));
  EXPECT_EQ(polygons[2], (std::vector<std::size_t>{1, 2, 5}));
}

TEST_F(Medit_io, QuadrilateralSplitAlongTheShorterDiagonal)
{
  // 1-3 is longer than 2-4: split along 2-4
  const std::string path = write("q.mesh", "MeshVersionFormatted 1\nDimension 2\nVertices 4\n"
                                           "0 0 0\n3 0 0\n4 1 0\n0 1 0\nQuadrilaterals 1\n1 2 3 4 0\n");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<std::string> w;
  APR::read_medit_mesh(path, points, polygons, w);
  ASSERT_EQ(polygons.size(), 2u);
  EXPECT_EQ(polygons[0], (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(polygons[1], (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(points[2], Point(4, 1, 0)); // Dimension 2: z = 0
}

TEST_F(Medit_io, MeshHeaderErrors)
{
  EXPECT_HAS(mesh_error(""), "m.mesh: the file is empty");
  EXPECT_HAS(mesh_error("Dimension 3\n"),
             "m.mesh:1: the file does not start with 'MeshVersionFormatted' (a Medit .mesh file)");
  EXPECT_HAS(mesh_error("MeshVersionFormatted 5\n"), "m.mesh:1: unsupported MeshVersionFormatted 5");
  EXPECT_HAS(mesh_error("MeshVersionFormatted\nx\n"), "m.mesh:2: expected the version");
  EXPECT_HAS(mesh_error("MeshVersionFormatted 2\n\nDimension 4\n"), "m.mesh:3: unsupported Dimension 4");
  EXPECT_HAS(mesh_error("MeshVersionFormatted 2\nVertices\n3\n"), "m.mesh:2: the Vertices section comes before the Dimension");
  EXPECT_HAS(mesh_error("MeshVersionFormatted 2\nDimension 3\n1 2 3\n"), "m.mesh:3: expected a section keyword");
  EXPECT_HAS(mesh_error("MeshVersionFormatted 2\nDimension 3\nEnd\n"), "m.mesh: no Vertices section");
}

TEST_F(Medit_io, MeshCountAndValueErrors)
{
  const std::string head = "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n";
  const std::string v3 = "0 0 0 0\n1 0 0 0\n0 1 0 0\n";
  EXPECT_HAS(mesh_error(head + "0 0 0 0\n1 0 0 0\nTriangles\n1\n1 2 3 0\n"),
             "m.mesh:7: the Vertices section announces 3 vertices but has only 2 ('Triangles' follows)");
  EXPECT_HAS(mesh_error(head + v3 + "0 0 1 0\nTriangles\n1\n1 2 3 0\n"),
             "m.mesh:8: the Vertices section announces 3 vertices but has more values: '0'");
  EXPECT_HAS(mesh_error(head + "0 0 0 0\n1 nan 0 0\n0 1 0 0\n"),
             "m.mesh:6: vertex 2: value is not a finite number: 'nan'");
  EXPECT_HAS(mesh_error(head + "0 0 0 0\n1 0 0 0\n0 1 1e999 0\n"),
             "m.mesh:7: vertex 3: value is not a finite number: '1e999'");
  EXPECT_HAS(mesh_error(head + v3 + "Triangles\n2\n1 2 3 0\n"),
             "m.mesh:10: the Triangles section announces 2 triangles but has only 1 (the file ends)");
  EXPECT_HAS(mesh_error(head + v3 + "Triangles\n1\n1 2 3\nEnd\n"),
             "m.mesh:11: the Triangles section announces 1 triangle, and triangle 1 has 3 of its 4 values ('End' follows)");
  EXPECT_HAS(mesh_error(head + v3 + "Triangles\n1\n1 2 4 0\n"),
             "m.mesh:10: triangle 1: vertex index '4' is not between 1 and 3");
  EXPECT_HAS(mesh_error(head + v3 + "Quadrilaterals\n1\n1 2 3 0 0\n"),
             "m.mesh:10: quadrilateral 1: vertex index '0' is not between 1 and 3");
  EXPECT_HAS(mesh_error(head + v3 + "Triangles\n1\n1 2 3 1.5\n"),
             "m.mesh:10: triangle 1: reference '1.5' is not an integer");
  EXPECT_HAS(mesh_error(head + v3 + "Triangles\n1\n1 2 3 x\n"), // a word: the next section
             "m.mesh:10: the Triangles section announces 1 triangle, and triangle 1 has 3 of its 4 values ('x' follows)");
  EXPECT_HAS(mesh_error(head + v3 + "End\n"), "m.mesh: no faces");
}

TEST_F(Medit_io, MeshWrittenAndReadBack)
{
  const std::string path = write("strip.mesh", strip_mesh);
  Mesh tm;
  std::vector<std::string> w;
  APR::read_input_mesh(path, tm, w);
  std::ostringstream os;
  ASSERT_TRUE(APR::write_medit_mesh(os, tm));
  EXPECT_EQ(os.str(), "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n6\n"
                      "0 0 0 0\n1 0 0 0\n2 0 0 0\n0 1 0 0\n1 1 0 0\n2 1.5 0 0\n\n"
                      "Triangles\n4\n1 2 5 0\n1 5 4 0\n2 3 6 0\n2 6 5 0\n\nEnd\n");
  const std::string again = write("again.mesh", os.str());
  Mesh tm2;
  w.clear();
  APR::read_input_mesh(again, tm2, w);
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(num_faces(tm2), 4u);
  std::ostringstream planar;
  APR::write_medit_mesh(planar, tm2, true);
  EXPECT_TRUE(starts_with(planar.str(), "MeshVersionFormatted 2\n\nDimension 2\n\nVertices\n6\n0 0 0\n1 0 0\n2 0 0\n"));
}

// ---- .sol -------------------------------------------------------------------------------

TEST_F(Medit_io, SolTensorsInMeditOrder)
{
  // 3D: m11 m21 m22 m31 m32 m33, the lower triangle row by row
  const std::string path = write("t.sol", sol_head_3 + "2\n1 3\n4 1 5 2 3 6\n1 0 1 0 0 1\nEnd\n");
  std::vector<std::size_t> lines;
  const APR::Metric_tensor_vector t = APR::read_medit_sol(path, 2, false, &lines);
  ASSERT_EQ(t.size(), 2u);
  Eigen::Matrix3d expected;
  expected << 4, 1, 2,
              1, 5, 3,
              2, 3, 6;
  EXPECT_EQ(t[0], expected);
  EXPECT_EQ(t[1], Eigen::Matrix3d::Identity());
  EXPECT_EQ(lines, (std::vector<std::size_t>{6, 7}));
  // 2D: m11 m21 m22, lifted null along z
  const std::string p2 = write("t2.sol", sol_head_2 + "1\n1 3\n100 -2 1\n");
  const APR::Metric_tensor_vector t2 = APR::read_medit_sol(p2, 1, true);
  Eigen::Matrix3d e2 = Eigen::Matrix3d::Zero();
  e2(0,0) = 100; e2(0,1) = e2(1,0) = -2; e2(1,1) = 1;
  EXPECT_EQ(t2[0], e2);
  // 3D on a planar domain: restricted to the plane
  const std::string p3 = write("t3.sol", sol_head_3 + "1\n1 3\n4 1 5 2 3 6\n");
  Eigen::Matrix3d e3 = Eigen::Matrix3d::Zero();
  e3(0,0) = 4; e3(0,1) = e3(1,0) = 1; e3(1,1) = 5;
  EXPECT_EQ(APR::read_medit_sol(p3, 1, true)[0], e3);
}

TEST_F(Medit_io, SolSizesAreIsotropicTensors)
{
  const std::string path = write("h.sol", sol_head_3 + "2\n1 1\n0.5\n0.25\nEnd\n");
  const APR::Metric_tensor_vector t = APR::read_medit_sol(path, 2, false);
  EXPECT_EQ(t[0], 4.0 * Eigen::Matrix3d::Identity());
  EXPECT_EQ(t[1], 16.0 * Eigen::Matrix3d::Identity());
  const std::string p2 = write("h2.sol", sol_head_2 + "1\n1 1\n0.5\n");
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  e(0,0) = e(1,1) = 4.0;
  EXPECT_EQ(APR::read_medit_sol(p2, 1, true)[0], e);
}

TEST_F(Medit_io, SolHeaderErrors)
{
  EXPECT_HAS(sol_error("", 1, false), "m.sol: the file is empty");
  EXPECT_HAS(sol_error("MeshVersion 2\n", 1, false), "m.sol:1: the file does not start with 'MeshVersionFormatted' (a Medit .sol file)");
  EXPECT_HAS(sol_error("MeshVersionFormatted 0\n", 1, false), "m.sol:1: unsupported MeshVersionFormatted 0 (1 to 4 are read)");
  EXPECT_HAS(sol_error("MeshVersionFormatted 2\nDimension 1\n", 1, false), "m.sol:2: unsupported Dimension 1 (2 or 3 are read)");
  EXPECT_HAS(sol_error(sol_head_2 + "1\n1 1\n1\n", 1, false),
             "m.sol:2: a Dimension 2 solution is for a planar domain, and the mesh is a surface");
  EXPECT_HAS(sol_error("MeshVersionFormatted 2\nSolAtVertices\n1\n", 1, false),
             "m.sol:2: the SolAtVertices section comes before the Dimension");
  EXPECT_HAS(sol_error("MeshVersionFormatted 2\nDimension 3\nEnd\n", 1, false), "m.sol: no SolAtVertices section");
  EXPECT_HAS(sol_error(sol_head_3 + "1\n1 2\n1 0 0\n", 1, false),
             "m.sol:5: the field is of type 2 (a vector): a metric is of type 1 (a size h, M = I / h^2) or 3");
  EXPECT_HAS(sol_error(sol_head_3 + "1\n2 1 3\n1\n", 1, false), "m.sol:5: the SolAtVertices section has 2 fields");
  EXPECT_HAS(sol_error(sol_head_3 + "1\n1 x\n", 1, false), "m.sol:5: expected the type of the field");
}

TEST_F(Medit_io, SolCountErrors)
{
  EXPECT_HAS(sol_error(sol_head_3 + "2\n1 1\n1\n1\n", 3, false),
             "m.sol:4: the SolAtVertices section announces 2 solutions but the mesh has 3 vertices (one per vertex is expected)");
  EXPECT_HAS(sol_error(sol_head_3 + "3\n1 1\n1\n1\nEnd\n", 3, false),
             "m.sol:8: the SolAtVertices section announces 3 solutions but has only 2 ('End' follows)");
  EXPECT_HAS(sol_error(sol_head_3 + "2\n1 1\n1\n1\n1\nEnd\n", 2, false),
             "m.sol:8: the SolAtVertices section announces 2 solutions but has more values: '1'");
  EXPECT_HAS(sol_error(sol_head_3 + "2\n1 3\n1 0 1 0 0 1\n1 0 1 0 0\nEnd\n", 2, false),
             "m.sol:8: the SolAtVertices section announces 2 solutions, and solution 2 has 5 of its 6 values ('End' follows)");
}

TEST_F(Medit_io, SolValueErrorsWithTheirLine)
{
  EXPECT_HAS(sol_error(sol_head_3 + "2\n1 3\n1 0 1 0 0 1\n1 0 nan 0 0 1\n", 2, false),
             "m.sol:7: value is not a finite number: 'nan' (value 3 of 6)");
  EXPECT_HAS(sol_error(sol_head_2 + "2\n1 3\n1 0 1\n1 0 inf\n", 2, true),
             "m.sol:7: value is not a finite number: 'inf' (value 3 of 3)");
  EXPECT_HAS(sol_error(sol_head_3 + "2\n1 1\n1\n-0.5\n", 2, false),
             "m.sol:7: the size h must be positive, got -0.5 (M = I / h^2)");
  EXPECT_HAS(sol_error(sol_head_2 + "2\n1 3\n1 0 1\n1 0 -1\n", 2, true),
             "m.sol:7: tensor is not positive definite in the plane (eigenvalues of its 2x2 block: -1 and 1");
}

TEST_F(Medit_io, SurfaceSolValidatedInTheTangentPlaneWithItsLine)
{
  // the strip lies in z = 0: a tensor null in that plane (line 8) is rejected there
  const std::string mesh = write("strip.mesh", strip_mesh);
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(mesh, tm, w, &origin);
  std::string body = sol_head_3 + "6\n1 3\n";
  for(int i = 0; i < 6; ++i)
    body += i == 2 ? "0 0 0 0 0 1\n" : "1 0 1 0 0 1\n";
  const std::string sol = write("strip.sol", body);
  const std::string e = medit_error_of([&] { APR::read_metric_file_for_mesh(sol, tm, &origin, false); });
  EXPECT_HAS(e, sol + ":8: tensor of vertex 2 is not positive definite in the tangent plane");
  // the extension decides, in any letter case
  const std::string upper = write("STRIP.SOL", sol_head_3 + "6\n1 1\n1\n2\n1\n1\n1\n1\n");
  const APR::Metric_tensor_vector t = APR::read_metric_file_for_mesh(upper, tm, &origin, false);
  EXPECT_EQ(t[1], 0.25 * Eigen::Matrix3d::Identity());
}

TEST_F(Medit_io, SolAndTensorFileRoundTrips)
{
  APR::Metric_tensor_vector t(2);
  t[0] << 4, 0.1, 0.2,
          0.1, 5, 1.0 / 3.0,
          0.2, 1.0 / 3.0, 6;
  t[1] = Eigen::Matrix3d::Identity() * 1e-7;
  std::ostringstream sol, txt;
  ASSERT_TRUE(APR::write_medit_sol(sol, t, false));
  ASSERT_TRUE(APR::write_metric_file(txt, t, false));
  EXPECT_TRUE(starts_with(sol.str(), "MeshVersionFormatted 2\n\nDimension 3\n\nSolAtVertices\n2\n1 3\n"
                                     "4 0.10000000000000001 5 0.20000000000000001 0.33333333333333331 6\n"));
  EXPECT_TRUE(ends_with(sol.str(), "\nEnd\n"));
  EXPECT_EQ(txt.str(), "4 0.10000000000000001 0.20000000000000001 5 0.33333333333333331 6\n"
                       "9.9999999999999995e-08 0 0 9.9999999999999995e-08 0 9.9999999999999995e-08\n");
  EXPECT_EQ(APR::read_medit_sol(write("r.sol", sol.str()), 2, false), t);
  EXPECT_EQ(APR::read_metric_file(write("r.txt", txt.str()), 2, false), t);
}

TEST_F(Medit_io, UnitEdgeMetricForMmg)
{
  // the strip (lengths 1, 1, sqrt(2), ...) under diag(4, 1, 0): full rank, scaled so
  // that the mean squared edge length is 1
  const std::string mesh = write("strip.mesh", strip_mesh);
  Mesh tm;
  std::vector<std::string> w;
  APR::read_input_mesh(mesh, tm, w);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0,0) = 4; M(1,1) = 1;
  const APR::Metric_tensor_vector u = APR::make_unit_edge_metric(tm, APR::Metric_tensor_vector(6, M), false);
  double sum = 0;
  for(auto e : edges(tm))
  {
    const Point& p = tm.point(source(e, tm));
    const Point& q = tm.point(target(e, tm));
    const Eigen::Vector3d d(q.x() - p.x(), q.y() - p.y(), q.z() - p.z());
    sum += d.dot(u[std::size_t(source(e, tm))] * d);
  }
  EXPECT_NEAR(sum / double(num_edges(tm)), 1.0, 1e-14);
  // the normal (z) gets the larger tangent eigenvalue: ratio 4 : 1 : 4
  EXPECT_NEAR(u[0](0,0) / u[0](1,1), 4.0, 1e-14);
  EXPECT_NEAR(u[0](2,2) / u[0](0,0), 1.0, 1e-14);
  EXPECT_EQ(u[0](0,1), 0.0);
  // planar: null along z
  const APR::Metric_tensor_vector p = APR::make_unit_edge_metric(tm, APR::Metric_tensor_vector(6, M), true);
  EXPECT_EQ(p[3](2,2), 0.0);
  EXPECT_NEAR(p[3](0,0), u[3](0,0), 1e-15);
}

} // namespace
