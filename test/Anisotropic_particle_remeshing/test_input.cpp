// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors
//
// Reading and validating user input: metric files, root files (Q = S R), the uniform
// metric specification,
// mesh files (with their repairs) and the requested vertex count.  Every error path is
// checked for the file name, the line number (where there is one) and a key phrase.
// The input files are written by the tests into a temporary directory.

#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_root_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_root_file.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace APR = CGAL::Anisotropic_particle_remeshing;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

// The message of the Bad_input_error thrown by `f`, or a marker if none is thrown.
std::string error_of(const std::function<void()>& f)
{
  try { f(); }
  catch(const APR::Bad_input_error& e) { return e.what(); }
  catch(const std::exception& e) { return std::string("WRONG EXCEPTION: ") + e.what(); }
  return "NO EXCEPTION";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "' lacks '" << (part) << "'"

bool contains_any(const std::vector<std::string>& lines, const std::string& part)
{
  for(const std::string& l : lines)
    if(l.find(part) != std::string::npos)
      return true;
  return false;
}

std::string all_of(const std::vector<std::string>& lines)
{
  std::string s;
  for(const std::string& l : lines)
    s += l + "\n";
  return s;
}

const char* const cube_quads_off =
  "OFF\n8 6 0\n"
  "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
  "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

// outward-oriented tetrahedron, volume 1/6
const char* const tetrahedron_off =
  "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

class Input : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = std::filesystem::temp_directory_path()
            / ("apr_test_input_" + std::to_string(::getpid()) + "_" + info->name());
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

  std::size_t number_of_files() const
  {
    std::size_t n = 0;
    for(const auto& e : std::filesystem::directory_iterator(m_dir)) { (void)e; ++n; }
    return n;
  }

  std::filesystem::path m_dir;
};

// ---- metric files -------------------------------------------------------------------

TEST_F(Input, MetricFileWithCommentsTabsAndScientificNotation)
{
  const std::string path = write("good.txt",
    "# metric for 4 vertices\n"
    "\n"
    "1 0 0 1 0 1\n"
    "2.5e0\t0.5\t0   3 0 1e-3\r\n"
    "   # an indented comment\n"
    "+4 -1.5E-1 0.125 .25 -0 0\n"
    "\t\n"
    "1e-400 0 0 1 0 2\n");
  std::vector<std::size_t> lines;
  const APR::Metric_tensor_vector t = APR::read_metric_file(path, 4, false, &lines);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(lines, (std::vector<std::size_t>{3, 4, 6, 8}));
  EXPECT_EQ(t[0], Eigen::Matrix3d::Identity());
  Eigen::Matrix3d m1;
  m1 << 2.5, 0.5, 0, 0.5, 3, 0, 0, 0, 1e-3;
  EXPECT_EQ(t[1], m1);
  Eigen::Matrix3d m2;
  m2 << 4, -0.15, 0.125, -0.15, 0.25, 0, 0.125, 0, 0;
  EXPECT_EQ(t[2], m2);
  EXPECT_EQ(t[3](0,0), 0.0); // 1e-400 underflows to 0: a finite number
  EXPECT_EQ(t[3](2,2), 2.0);
}

TEST_F(Input, PlanarMetricFileIsLiftedNullAlongZ)
{
  const std::string path = write("planar.txt", "# m00 m01 m11\n4 1 2\n1\t0\t1e2\n");
  std::vector<std::size_t> lines;
  const APR::Metric_tensor_vector t = APR::read_metric_file(path, 2, true, &lines);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(lines, (std::vector<std::size_t>{2, 3}));
  Eigen::Matrix3d m0;
  m0 << 4, 1, 0, 1, 2, 0, 0, 0, 0;
  EXPECT_EQ(t[0], m0);
  EXPECT_EQ(t[1](1,1), 100.0);
  EXPECT_EQ(t[1].row(2).norm() + t[1].col(2).norm(), 0.0);
}

TEST_F(Input, MetricFileCannotBeOpened)
{
  const std::string path = (m_dir / "missing_metric.txt").string();
  const std::string e = error_of([&] { APR::read_metric_file(path, 3, false); });
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "cannot open");
  const std::string d = error_of([&] { APR::read_metric_file(m_dir.string(), 3, false); });
  EXPECT_CONTAINS(d, "directory");
  // a device would never end: refused before reading
  EXPECT_CONTAINS(error_of([&] { APR::read_metric_file("/dev/zero", 3, false); }), "/dev/zero: cannot open the metric file: not a regular file");
}

TEST_F(Input, MetricLineWithWrongNumberOfValues)
{
  const std::string path = write("five.txt", "1 0 0 1 0 1\n# c\n1 0 0 1 0\n1 0 0 1 0 1\n");
  const std::string e = error_of([&] { APR::read_metric_file(path, 3, false); });
  EXPECT_CONTAINS(e, path + ":3:");
  EXPECT_CONTAINS(e, "5 values, expected 6");
  // a surface file given for a planar domain
  const std::string p = error_of([&] { APR::read_metric_file(path, 3, true); });
  EXPECT_CONTAINS(p, path + ":1:");
  EXPECT_CONTAINS(p, "6 values, expected 3");
}

TEST_F(Input, MetricValueThatIsNotAFiniteNumber)
{
  for(const std::string token : {"1.0abc", "nan", "NaN", "inf", "-inf", "1e999", "-1e999",
                                 "0x1p3", "abc", "1,5", "--1", "1e", "+"})
  {
    const std::string path = write("bad.txt", "1 0 0 1 0 1\n1 0 " + token + " 1 0 1\n");
    const std::string e = error_of([&] { APR::read_metric_file(path, 2, false); });
    EXPECT_CONTAINS(e, path + ":2:");
    EXPECT_CONTAINS(e, "value is not a finite number");
    EXPECT_CONTAINS(e, "'" + token + "'");
  }
}

TEST_F(Input, MetricFileWithFewerLinesThanVertices)
{
  const std::string path = write("few.txt", "1 0 0 1 0 1\n1 0 0 1 0 1\n# note\n1 0 0 1 0 1\n# end\n");
  const std::string e = error_of([&] { APR::read_metric_file(path, 4, false); });
  EXPECT_CONTAINS(e, path + ":5:"); // the last line
  EXPECT_CONTAINS(e, "3 tensor lines");
  EXPECT_CONTAINS(e, "4 vertices");
  const std::string empty = write("empty.txt", "");
  const std::string z = error_of([&] { APR::read_metric_file(empty, 4, false); });
  EXPECT_CONTAINS(z, empty);
  EXPECT_CONTAINS(z, "0 tensor lines");
}

TEST_F(Input, MetricFileWithMoreLinesThanVertices)
{
  std::string content = "# six tensors\n";
  for(int i = 0; i < 6; ++i)
    content += "1 0 1\n";
  const std::string path = write("many.txt", content);
  const std::string e = error_of([&] { APR::read_metric_file(path, 4, true); });
  EXPECT_CONTAINS(e, path + ":6:"); // the 5th tensor line, the first extra one
  EXPECT_CONTAINS(e, "6 tensor lines");
  EXPECT_CONTAINS(e, "4 vertices");
  EXPECT_CONTAINS(e, "first extra");
}

TEST_F(Input, PlanarTensorNotPositiveDefinite)
{
  // eigenvalues of [1 2; 2 1] are -1 and 3
  const std::string path = write("indef.txt", "1 0 1\n1 2 1\n");
  const std::string e = error_of([&] { APR::read_metric_file(path, 2, true); });
  EXPECT_CONTAINS(e, path + ":2:");
  EXPECT_CONTAINS(e, "not positive definite");
  EXPECT_CONTAINS(e, "-1 and 3");
  // the tolerance: smallest / largest eigenvalue must exceed 1e-12
  const std::string tiny = write("tiny.txt", "1 0 1e-13\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_metric_file(tiny, 1, true); }), tiny + ":1:");
  const std::string small = write("small.txt", "1 0 1e-11\n");
  EXPECT_NO_THROW(APR::read_metric_file(small, 1, true));
  const std::string zero = write("zero.txt", "0 0 0\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_metric_file(zero, 1, true); }), "not positive definite");
}

TEST_F(Input, SurfaceTensorsValidatedInTheTangentPlane)
{
  Mesh tm;
  CGAL::make_tetrahedron(Point(0,0,0), Point(1,0,0), Point(0,1,0), Point(0,0,1), tm);
  std::vector<Eigen::Vector3d> normals;
  for(auto v : vertices(tm))
  {
    const auto n = PMP::compute_vertex_normal(v, tm);
    normals.emplace_back(n.x(), n.y(), n.z());
  }
  const std::vector<std::size_t> lines = {10, 11, 12, 13};
  // Eq. 30: rank 2, null along the normal: accepted
  APR::Metric_tensor_vector rank2;
  for(const Eigen::Vector3d& n : normals)
    rank2.push_back(Eigen::Matrix3d::Identity() - n * n.transpose());
  EXPECT_NO_THROW(APR::validate_metric_tensors(tm, rank2, "m.txt", lines));
  // only the normal component at vertex 2: null in the tangent plane
  APR::Metric_tensor_vector bad = rank2;
  bad[2] = normals[2] * normals[2].transpose();
  const std::string e = error_of([&] { APR::validate_metric_tensors(tm, bad, "m.txt", lines); });
  EXPECT_CONTAINS(e, "m.txt:12:");
  EXPECT_CONTAINS(e, "vertex 2");
  EXPECT_CONTAINS(e, "not positive definite in the tangent plane");
  // tangent eigenvalues 1 and r: rejected below r = 1e-12, accepted above
  const Eigen::Vector3d t1 = normals[1].unitOrthogonal(), t2 = normals[1].cross(t1);
  for(double r : {1e-13, 1e-11})
  {
    APR::Metric_tensor_vector t = rank2;
    t[1] = t1 * t1.transpose() + r * t2 * t2.transpose() + 5.0 * normals[1] * normals[1].transpose();
    if(r < 1e-12)
      EXPECT_CONTAINS(error_of([&] { APR::validate_metric_tensors(tm, t, "m.txt", lines); }), "m.txt:11:");
    else
      EXPECT_NO_THROW(APR::validate_metric_tensors(tm, t, "m.txt", lines));
  }
  // no line numbers: the message still names the file
  EXPECT_CONTAINS(error_of([&] { APR::validate_metric_tensors(tm, bad, "m.txt", {}); }), "m.txt: tensor of vertex 2");
  // one tensor too few
  APR::Metric_tensor_vector three(rank2.begin(), rank2.begin() + 3);
  EXPECT_CONTAINS(error_of([&] { APR::validate_metric_tensors(tm, three, "m.txt", {}); }), "3 tensors for a mesh of 4 vertices");
}

// ---- the uniform metric specification ---------------------------------------------

TEST_F(Input, UniformMetricSpecification)
{
  EXPECT_EQ(APR::parse_uniform_metric_spec("uniform:1,0,0,1,0,1", false), Eigen::Matrix3d::Identity());
  Eigen::Matrix3d m;
  m << 2, 0.5, 0, 0.5, 3, 0, 0, 0, 1;
  EXPECT_EQ(APR::parse_uniform_metric_spec("2, 0.5, 0, 3, 0, 1e0", false), m);
  // rank 2 is allowed on surfaces (Eq. 30), rank 1 and indefinite tensors are not
  EXPECT_NO_THROW(APR::parse_uniform_metric_spec("uniform:1,0,0,1,0,0", false));
  const std::string r1 = error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,0,0,0,0", false); });
  EXPECT_CONTAINS(r1, "'uniform:1,0,0,0,0,0'");
  EXPECT_CONTAINS(r1, "rank at least 2");
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,0,1,0,-1", false); }),
                  "positive semi-definite");
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,0,1,0", false); }),
                  "expected 6 comma-separated values");
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,0,1,0,1,0", false); }),
                  "got 7");
  const std::string nf = error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,0,1,0,nan", false); });
  EXPECT_CONTAINS(nf, "value is not a finite number");
  EXPECT_CONTAINS(nf, "'nan'");
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,,0,1,0,1", false); }),
                  "value is not a finite number");
  // planar: 3 values, or 6 of which the 2x2 block is kept
  Eigen::Matrix3d p;
  p << 4, 1, 0, 1, 2, 0, 0, 0, 0;
  EXPECT_EQ(APR::parse_uniform_metric_spec("uniform:4,1,2", true), p);
  EXPECT_EQ(APR::parse_uniform_metric_spec("uniform:4,1,7,2,7,9", true), p);
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,2,1", true); }),
                  "not positive definite");
  // planar, the +z direction null: positive definite in the plane, accepted
  EXPECT_NO_THROW(APR::parse_uniform_metric_spec("uniform:1,0,0,1,0,0", true));
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,0,0,0,1", true); }),
                  "not positive definite");
  EXPECT_CONTAINS(error_of([] { APR::parse_uniform_metric_spec("uniform:1,0,1,0", true); }),
                  "expected 3 comma-separated values");
}

// ---- vertex count -------------------------------------------------------------------

TEST_F(Input, VertexCountLimits)
{
  EXPECT_EQ(APR::maximal_number_of_vertices, 20000000u);
  for(std::size_t n : {std::size_t(0), std::size_t(2), APR::maximal_number_of_vertices + 1,
                       std::numeric_limits<std::size_t>::max()})
  {
    const std::string e = error_of([&] { APR::check_vertex_count(n); });
    EXPECT_CONTAINS(e, "between 3 and 20000000");
    EXPECT_CONTAINS(e, "got " + std::to_string(n));
  }
  EXPECT_NO_THROW(APR::check_vertex_count(3));
  EXPECT_NO_THROW(APR::check_vertex_count(APR::maximal_number_of_vertices));
}

// ---- mesh files: errors -------------------------------------------------------------

TEST_F(Input, MeshFileMissingDirectoryOrUnknownExtension)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string missing = (m_dir / "nothing.off").string();
  const std::string e1 = error_of([&] { APR::read_input_mesh(missing, tm, w); });
  EXPECT_CONTAINS(e1, missing);
  EXPECT_CONTAINS(e1, "no such file");
  const std::string e2 = error_of([&] { APR::read_input_mesh(m_dir.string(), tm, w); });
  EXPECT_CONTAINS(e2, "is a directory");
  const std::string link = (m_dir / "zero.off").string();
  std::filesystem::create_symlink("/dev/zero", link);
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(link, tm, w); }), link + ": cannot open the mesh file: not a regular file");
  const std::string xyz = write("points.xyz", "0 0 0\n");
  const std::string e3 = error_of([&] { APR::read_input_mesh(xyz, tm, w); });
  EXPECT_CONTAINS(e3, xyz);
  EXPECT_CONTAINS(e3, "unknown mesh file extension 'xyz'");
  const std::string none = write("mesh", tetrahedron_off);
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(none, tm, w); }), "unknown mesh file extension ''");
}

TEST_F(Input, OffWithNonFiniteOrMalformedCoordinates)
{
  Mesh tm;
  std::vector<std::string> w;
  for(const std::string token : {"nan", "inf", "1e999", "1.0abc"})
  {
    const std::string path = write("bad.off", "OFF\n3 1 0\n0 0 0\n1 " + token + " 0\n0 1 0\n3 0 1 2\n");
    const std::string e = error_of([&] { APR::read_input_mesh(path, tm, w); });
    EXPECT_CONTAINS(e, path + ":4:");
    EXPECT_CONTAINS(e, "vertex 1");
    EXPECT_CONTAINS(e, "not a finite number");
  }
  const std::string few = write("few.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  const std::string e = error_of([&] { APR::read_input_mesh(few, tm, w); });
  EXPECT_CONTAINS(e, few + ":4:");
  EXPECT_CONTAINS(e, "ends after 2 of the 3 vertices");
  const std::string header = write("header.off", "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(header, tm, w); }), header + ":2:");
  const std::string junk = write("junk.off", "this is not a mesh\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(junk, tm, w); }), "does not start with an OFF header");
}

TEST_F(Input, OffWithBadFaceIndex)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string path = write("index.off", "OFF\n# comment\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 9\n");
  const std::string e = error_of([&] { APR::read_input_mesh(path, tm, w); });
  EXPECT_CONTAINS(e, path + ":8:");
  EXPECT_CONTAINS(e, "face 1");
  EXPECT_CONTAINS(e, "'9'");
  const std::string neg = write("neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(neg, tm, w); }), neg + ":6:");
  const std::string shortf = write("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(shortf, tm, w); }), shortf + ":6:");
}

TEST_F(Input, OffHeaderAnnouncingMoreThanTheFileHolds)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string path = write("huge.off", "OFF\n4000000000 1 0\n0 0 0\n");
  const std::string e = error_of([&] { APR::read_input_mesh(path, tm, w); });
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "announces 4000000000 vertices");
}

TEST_F(Input, MeshWithoutFaces)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string empty = write("empty.off", "OFF\n0 0 0\n");
  const std::string e = error_of([&] { APR::read_input_mesh(empty, tm, w); });
  EXPECT_CONTAINS(e, empty);
  EXPECT_CONTAINS(e, "no faces");
  const std::string points = write("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(points, tm, w); }), "no faces (the file has 3 vertices and 0 polygons)");
  const std::string segments = write("segments.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n3 0 0 1\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(segments, tm, w); }), "none with 3 distinct vertices");
}

TEST_F(Input, ObjWithBadIndexOrCoordinate)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string idx = write("idx.obj", "# obj\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 7\n");
  const std::string e = error_of([&] { APR::read_input_mesh(idx, tm, w); });
  EXPECT_CONTAINS(e, idx + ":6:");
  EXPECT_CONTAINS(e, "'7'");
  // one past the last vertex: CGAL's reader accepts the file, the line is found after
  const std::string next = write("next.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  const std::string x = error_of([&] { APR::read_input_mesh(next, tm, w); });
  EXPECT_CONTAINS(x, next + ":4:");
  EXPECT_CONTAINS(x, "'4'");
  const std::string nan = write("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  const std::string n = error_of([&] { APR::read_input_mesh(nan, tm, w); });
  EXPECT_CONTAINS(n, nan + ":2:");
  EXPECT_CONTAINS(n, "vertex 1");
  EXPECT_CONTAINS(n, "not a finite number");
}

std::string binary_stl(const std::vector<std::array<float, 9> >& facets)
{
  std::string s(80, '\0');
  const std::uint32_t n = static_cast<std::uint32_t>(facets.size());
  s.append(reinterpret_cast<const char*>(&n), 4); // little endian host
  for(const std::array<float, 9>& f : facets)
  {
    const float normal[3] = {0, 0, 1};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(f.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

TEST_F(Input, BinaryFilesWithNonFiniteCoordinates)
{
  Mesh tm;
  std::vector<std::string> w;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // CGAL's STL reader would silently merge the NaN point with another one
  const std::string stl = write("nan.stl", binary_stl({{0,0,0, 1,0,0, 0,1,0}, {0,0,0, 0,1,0, nan,0,1}}));
  const std::string e = error_of([&] { APR::read_input_mesh(stl, tm, w); });
  EXPECT_CONTAINS(e, stl);
  EXPECT_CONTAINS(e, "facet 1, corner 2");
  EXPECT_CONTAINS(e, "not a finite number");
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, inf, 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(xyz), 36);
  const unsigned char k = 3;
  const std::int32_t face[3] = {0, 1, 2};
  ply.append(reinterpret_cast<const char*>(&k), 1);
  ply.append(reinterpret_cast<const char*>(face), 12);
  const std::string plyp = write("inf.ply", ply);
  const std::string p = error_of([&] { APR::read_input_mesh(plyp, tm, w); });
  EXPECT_CONTAINS(p, plyp);
  EXPECT_CONTAINS(p, "vertex 1 has a coordinate that is not a finite number");
  const std::string text_ply = write("nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                                     "property double y\nproperty double z\nelement face 1\n"
                                     "property list uchar int vertex_indices\nend_header\n"
                                     "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  const std::string t = error_of([&] { APR::read_input_mesh(text_ply, tm, w); });
  EXPECT_CONTAINS(t, text_ply);
  // CGAL's reader fails there: the walk of the body that makes its reads says where
  EXPECT_CONTAINS(t, "nan.ply:11: the value 'nan' of the property 'x' of vertex 1 is not a number of its type");
}

TEST_F(Input, PolygonThatCannotBeTriangulated)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string path = write("collinear.off",
    "OFF\n6 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 0\n0 1 0\n5 0 1 2 3 4\n3 0 4 5\n");
  const std::string e = error_of([&] { APR::read_input_mesh(path, tm, w); });
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "file vertices 0 1 2 3 4 cannot be triangulated");
}

TEST_F(Input, AllFacesDegenerate)
{
  Mesh tm;
  std::vector<std::string> w;
  const std::string path = write("line.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 0 1 2\n3 1 3 2\n");
  const std::string e = error_of([&] { APR::read_input_mesh(path, tm, w); });
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "every face is degenerate (zero area): 2 faces");
}

TEST_F(Input, NonOrientableSurfaceIsRejected)
{
  // a Moebius strip of 12 quads, split into triangles
  std::string off = "OFF\n24 24 0\n";
  for(int i = 0; i < 12; ++i)
  {
    const double t = 2 * CGAL_PI * i / 12;
    for(double s : {-0.3, 0.3})
    {
      const double r = 1 + s * std::cos(t / 2);
      off += std::to_string(r * std::cos(t)) + " " + std::to_string(r * std::sin(t)) + " "
             + std::to_string(s * std::sin(t / 2)) + "\n";
    }
  }
  for(int i = 0; i < 12; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1, c = i < 11 ? 2 * i + 2 : 1, d = i < 11 ? 2 * i + 3 : 0;
    off += "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
    off += "3 " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
  }
  const std::string path = write("moebius.off", off);
  Mesh tm;
  std::vector<std::string> w;
  const std::string e = error_of([&] { APR::read_input_mesh(path, tm, w); });
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "not orientable");
}

TEST_F(Input, NoStderrOutputAndNoFileWritten)
{
  const std::size_t files_before = number_of_files();
  const std::vector<std::string> bad = {
    write("a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"),
    write("b.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n"),
    write("c.ply", "ply\nformat ascii 1.0\nelement vertex 1\nend_header\nx\n"),
    write("d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n"),
    write("e.off", "garbage")};
  const std::size_t files_written = number_of_files();
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  for(const std::string& path : bad)
  {
    Mesh tm;
    std::vector<std::string> w;
    EXPECT_CONTAINS(error_of([&] { APR::read_input_mesh(path, tm, w); }), path);
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "");
  EXPECT_EQ(out, "");
  EXPECT_EQ(number_of_files(), files_written);
  EXPECT_EQ(files_written, files_before + bad.size());
}

// ---- mesh files: repairs and successful reads ---------------------------------------

TEST_F(Input, QuadCubeIsTriangulatedWithAWarning)
{
  const std::string path = write("cube.OFF", cube_quads_off); // the extension's case does not matter
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(path, tm, w, &origin);
  EXPECT_EQ(num_vertices(tm), 8u);
  EXPECT_EQ(num_faces(tm), 12u);
  EXPECT_TRUE(CGAL::is_triangle_mesh(tm));
  EXPECT_TRUE(CGAL::is_closed(tm));
  EXPECT_TRUE(contains_any(w, "6 polygons triangulated (6 triangles added)")) << all_of(w);
  EXPECT_TRUE(contains_any(w, "the file has 8 vertices and 6 polygons; the repaired mesh has 8 vertices and 12 triangles")) << all_of(w);
  // nothing lost: area and (outward) volume of the unit cube, up to rounding
  EXPECT_NEAR(PMP::area(tm), 6.0, 1e-12);
  EXPECT_NEAR(PMP::volume(tm), 1.0, 1e-12);
  EXPECT_EQ(origin.number_of_file_vertices, 8u);
  EXPECT_EQ(origin.file_vertex, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST_F(Input, SoupWithDuplicateAndDegenerateFacesIsRepaired)
{
  // unit square (0..3) with a point 4 on its bottom edge, an unused point 5, point 6 a
  // copy of point 2; faces: 3 good ones, a zero-area cap (0 1 4), a duplicate of face 2,
  // a face with a repeated vertex, and face 6 equal to face 1 through the copied point
  const std::string path = write("soup.off",
    "OFF\n7 7 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0 0\n7 7 7\n1 1 0\n"
    "3 0 4 2\n3 4 1 2\n3 0 2 3\n3 0 1 4\n3 0 2 3\n3 3 0 0\n3 4 1 6\n");
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(path, tm, w, &origin);
  EXPECT_EQ(num_vertices(tm), 5u);
  EXPECT_EQ(num_faces(tm), 3u);
  EXPECT_NEAR(PMP::area(tm), 1.0, 1e-15);
  for(const char* expected : {"merged 1 duplicate vertex", "removed 1 degenerate polygon with fewer than 3 distinct vertices",
                              "removed 2 duplicate polygons", "removed 1 vertex used by no face",
                              "removed 1 degenerate (zero area) triangle",
                              "the file has 7 vertices and 7 polygons; the repaired mesh has 5 vertices and 3 triangles"})
    EXPECT_TRUE(contains_any(w, std::string(path) + ": " + expected)) << expected << "\n" << all_of(w);
  EXPECT_EQ(origin.number_of_file_vertices, 7u);
  ASSERT_EQ(origin.file_vertex.size(), 5u);
  const std::vector<Point> file_points = {Point(0,0,0), Point(1,0,0), Point(1,1,0), Point(0,1,0),
                                          Point(0.5,0,0), Point(7,7,7), Point(1,1,0)};
  for(auto v : vertices(tm))
    EXPECT_EQ(tm.point(v), file_points[origin.file_vertex[v.idx()]]);
}

TEST_F(Input, NonManifoldVertexIsSplitWithAWarning)
{
  // two tetrahedra sharing vertex 0
  const std::string path = write("bowtie.off",
    "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n");
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(path, tm, w, &origin);
  EXPECT_EQ(num_vertices(tm), 8u);
  EXPECT_EQ(num_faces(tm), 8u);
  EXPECT_TRUE(contains_any(w, "not manifold at 1 vertex: 1 vertex duplicated")) << all_of(w);
  ASSERT_EQ(origin.file_vertex.size(), 8u);
  EXPECT_EQ(std::count(origin.file_vertex.begin(), origin.file_vertex.end(), 0u), 2);
  EXPECT_NEAR(std::abs(PMP::volume(tm)), 2.0 / 6.0, 1e-15);
}

TEST_F(Input, NonManifoldEdgeIsSplitWithAWarning)
{
  const std::string path = write("fin.off",
    "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  Mesh tm;
  std::vector<std::string> w;
  APR::read_input_mesh(path, tm, w);
  EXPECT_EQ(num_faces(tm), 3u);
  EXPECT_TRUE(contains_any(w, "around 1 edge shared by more than two faces")) << all_of(w);
  EXPECT_NEAR(PMP::area(tm), 1.5, 1e-15);
}

TEST_F(Input, InconsistentOrientationIsFixedWithAWarning)
{
  // the tetrahedron with its last face reversed
  const std::string path = write("flip.off",
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 3 2\n");
  Mesh tm;
  std::vector<std::string> w;
  APR::read_input_mesh(path, tm, w);
  EXPECT_TRUE(contains_any(w, "reversed 1 polygon to orient the surface consistently")) << all_of(w);
  EXPECT_TRUE(CGAL::is_closed(tm));
  EXPECT_NEAR(PMP::volume(tm), 1.0 / 6.0, 1e-15);
}

TEST_F(Input, CleanObjPlyAndStlFilesAreReadWithoutWarnings)
{
  const std::string obj = write("tet.obj",
    "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1//1 3//1 2//1\nf 1 2 4\nf -4 -1 -2\nf 2 3 4\n");
  const std::string ply = write("square.ply",
    "ply\nformat ascii 1.0\ncomment two triangles\nelement vertex 4\nproperty double x\n"
    "property double y\nproperty double z\nelement face 2\nproperty list uchar int vertex_indices\n"
    "end_header\n0 0 0\n2 0 0\n2 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  const std::string stl = write("tet.stl",
    "solid tet\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "endsolid tet\n");
  const struct { std::string path; std::size_t v, f; double area; } cases[] = {
    {obj, 4, 4, 1.5 + std::sqrt(3.0) / 2}, {ply, 4, 2, 2.0}, {stl, 4, 4, 1.5 + std::sqrt(3.0) / 2}};
  for(const auto& c : cases)
  {
    Mesh tm;
    std::vector<std::string> w;
    APR::Input_vertex_origin origin;
    APR::read_input_mesh(c.path, tm, w, &origin);
    EXPECT_EQ(num_vertices(tm), c.v) << c.path;
    EXPECT_EQ(num_faces(tm), c.f) << c.path;
    EXPECT_TRUE(w.empty()) << all_of(w);
    EXPECT_NEAR(PMP::area(tm), c.area, 1e-14) << c.path;
    EXPECT_EQ(origin.number_of_file_vertices, c.v);
    for(std::size_t i = 0; i < origin.file_vertex.size(); ++i)
      EXPECT_EQ(origin.file_vertex[i], i) << c.path;
  }
}

TEST_F(Input, ReadsIntoPolyhedron)
{
  const std::string path = write("cube.off", cube_quads_off);
  CGAL::Polyhedron_3<K> poly;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(path, poly, w, &origin);
  EXPECT_EQ(num_vertices(poly), 8u);
  EXPECT_EQ(num_faces(poly), 12u);
  EXPECT_NEAR(PMP::volume(poly), 1.0, 1e-12);
  EXPECT_TRUE(contains_any(w, "6 polygons triangulated"));
  ASSERT_EQ(origin.file_vertex.size(), 8u);
}

TEST_F(Input, MetricFileFollowsTheRepairedMesh)
{
  // planar unit square of 2 triangles; file vertex 4 is a copy of vertex 2
  const std::string mesh = write("square.off",
    "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1 1 0\n3 0 1 2\n3 0 4 3\n");
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(mesh, tm, w, &origin);
  ASSERT_EQ(num_vertices(tm), 4u);
  ASSERT_EQ(origin.number_of_file_vertices, 5u);
  // planar tensors diag(k, k, 0) with k = file index + 1
  const std::string metric = write("square.txt", "# 5 lines\n1 0 1\n2 0 2\n3 0 3\n4 0 4\n5 0 5\n");
  const APR::Metric_tensor_vector t = APR::read_metric_file_for_mesh(metric, tm, &origin, true);
  ASSERT_EQ(t.size(), 4u);
  for(std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(t[i](0,0), double(origin.file_vertex[i] + 1));
  // without the origin, the metric file has one line too many
  EXPECT_CONTAINS(error_of([&] { APR::read_metric_file_for_mesh(metric, tm, nullptr, true); }), metric + ":6:");
  // a surface file whose tensor of file vertex 3 is null in the plane: its line is named
  const std::string bad = write("bad.txt", "1 0 0 1 0 1\n1 0 0 1 0 1\n1 0 0 1 0 1\n0 0 0 0 0 1\n1 0 0 1 0 1\n");
  const std::string e = error_of([&] { APR::read_metric_file_for_mesh(bad, tm, &origin, false); });
  EXPECT_CONTAINS(e, bad + ":4:");
  EXPECT_CONTAINS(e, "tangent plane");
}


// ---- root files (--metric root:PATH): a designed root Q = S R per vertex -------------

TEST_F(Input, RootFileReadsTheDesignedRootRowByRow)
{
  // planar: q00 q01 q10 q11; Q1 = S R with S = diag(3, 1) and R the rotation
  // [0.6 0.8; -0.8 0.6], not symmetric
  const std::string path = write("plate.root", "# q00 q01 q10 q11\n2 0 0 1\n\n1.8\t2.4 -0.8 6e-1\r\n+1 0 0 1\n");
  std::vector<std::size_t> lines;
  const APR::Metric_tensor_vector q = APR::read_metric_root_file(path, 3, true, &lines);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(lines, (std::vector<std::size_t>{2, 4, 5}));
  Eigen::Matrix3d q1 = Eigen::Matrix3d::Zero();
  q1(0,0) = 1.8; q1(0,1) = 2.4; q1(1,0) = -0.8; q1(1,1) = 0.6;
  EXPECT_EQ(q[1], q1);                       // the file's values, row by row, lifted null along z
  EXPECT_EQ(q[0](0,0), 2.0);
  EXPECT_EQ(q[2], Eigen::Matrix3d(Eigen::Vector3d(1, 1, 0).asDiagonal()));
  // its metric M = Q^T Q = R^T diag(9, 1) R
  const APR::Metric_tensor_vector m = APR::root_metric_tensors(q);
  EXPECT_NEAR(m[1](0,0), 3.88, 1e-14);
  EXPECT_NEAR(m[1](0,1), 3.84, 1e-14);
  EXPECT_NEAR(m[1](1,1), 6.12, 1e-14);
  EXPECT_EQ(m[0](0,0), 4.0);
  // surfaces: 9 values, row by row
  const std::string s = write("s.root", "1 2 3 4 5 6 7 8 10\n");
  const APR::Metric_tensor_vector q3 = APR::read_metric_root_file(s, 1, false);
  EXPECT_EQ(q3[0](0,2), 3.0);
  EXPECT_EQ(q3[0](2,0), 7.0);
  EXPECT_EQ(q3[0](2,2), 10.0);
}

TEST_F(Input, BadRootFileNamesTheLine)
{
  // a tensor line (3 values) in a planar root file
  const std::string three = write("three.root", "1 0 0 1\n# c\n1 0 1\n");
  std::string e = error_of([&] { APR::read_metric_root_file(three, 2, true); });
  EXPECT_CONTAINS(e, three + ":3:");
  EXPECT_CONTAINS(e, "3 values, expected 4 (q00 q01 q10 q11, the root row by row, planar domain)");
  // a surface tensor file given as a root file
  const std::string six = write("six.root", "1 0 0 1 0 1\n");
  EXPECT_CONTAINS(error_of([&] { APR::read_metric_root_file(six, 1, false); }),
                  six + ":1: the line has 6 values, expected 9");
  // not a number
  const std::string nan = write("nan.root", "1 0 0 1\n1 0 nan 1\n");
  e = error_of([&] { APR::read_metric_root_file(nan, 2, true); });
  EXPECT_CONTAINS(e, nan + ":2:");
  EXPECT_CONTAINS(e, "value is not a finite number: 'nan' (value 3 of 4)");
  // singular: rows (1, 2) and (2, 4), Q^T Q has eigenvalues 0 and 25
  const std::string singular = write("singular.root", "1 0 0 1\n1 0 0 1\n1 2 2 4\n");
  e = error_of([&] { APR::read_metric_root_file(singular, 3, true); });
  EXPECT_CONTAINS(e, singular + ":3:");
  EXPECT_CONTAINS(e, "root is singular in the plane");
  EXPECT_CONTAINS(e, " and 25;");
  // counts: the noun is "root line"
  const std::string few = write("few.root", "1 0 0 1\n");
  e = error_of([&] { APR::read_metric_root_file(few, 2, true); });
  EXPECT_CONTAINS(e, few + ":1:");
  EXPECT_CONTAINS(e, "the file has 1 root line but the mesh has 2 vertices (one root line per vertex is expected)");
  e = error_of([&] { APR::read_metric_root_file(singular, 2, true); });
  EXPECT_CONTAINS(e, singular + ":3:");
  EXPECT_CONTAINS(e, "first extra root line");
  EXPECT_CONTAINS(error_of([&] { APR::read_metric_root_file((m_dir / "none.root").string(), 2, true); }),
                  "cannot open the root file: no such file");
  // for a mesh: a surface root whose metric is null in the tangent plane of its vertex
  const std::string mesh = write("tet.off", tetrahedron_off);
  Mesh tm;
  std::vector<std::string> w;
  APR::Input_vertex_origin origin;
  APR::read_input_mesh(mesh, tm, w, &origin);
  const std::string id = "1 0 0 0 1 0 0 0 1\n";
  const std::string bad = write("tet.root", id + id + "# vertex 2 is the point (0, 1, 0)\n0 0 0 0 0 0 0 0 0.5\n" + id);
  e = error_of([&] { APR::read_metric_root_file_for_mesh(bad, tm, &origin, false); });
  EXPECT_CONTAINS(e, bad + ":4:");
  EXPECT_CONTAINS(e, "tangent plane");
  const std::string good = write("tet_good.root", id + id + id + id);
  EXPECT_EQ(APR::read_metric_root_file_for_mesh(good, tm, &origin, false).size(), 4u);
  // the unit square as a surface (normal z): a root that maps y onto the normal has a
  // metric Q^T Q = diag(1, 1, 0) fine in the plane, but the remesher uses P Q, singular
  const std::string square = write("square.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  Mesh sq;
  APR::read_input_mesh(square, sq, w, &origin);
  const std::string out = write("out.root", id + id + "1 0 0 0 0 0 0 1 0\n" + id);
  e = error_of([&] { APR::read_metric_root_file_for_mesh(out, sq, &origin, false); });
  EXPECT_CONTAINS(e, out + ":3: tensor of vertex 2 is not positive definite in the tangent plane");
  EXPECT_CONTAINS(e, "Q must map the tangent plane to itself)");
  // the same root turned within the plane (y to x, x to -y) is accepted
  const std::string in = write("in.root", id + id + "0 1 0 -1 0 0 0 0 1\n" + id);
  EXPECT_EQ(APR::read_metric_root_file_for_mesh(in, sq, &origin, false)[2](1,0), -1.0);
}

TEST_F(Input, RootFieldIsARootOfTheInterpolatedMetric)
{
  // one planar triangle; at its corners the roots S R of three rotations 120 degrees apart
  // (S = I, then diag(2, 1) twice): the interpolated roots vanish at the centroid for
  // S = I, yet the field's root there is a root of the interpolated metric
  Mesh tm;
  const auto v0 = tm.add_vertex(Point(0, 0, 0)), v1 = tm.add_vertex(Point(1, 0, 0)), v2 = tm.add_vertex(Point(0, 1, 0));
  const auto f = tm.add_face(v0, v1, v2);
  auto rotation = [](double degrees)
  {
    const double a = degrees * CGAL_PI / 180.0;
    Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
    r(0,0) = std::cos(a); r(0,1) = std::sin(a); r(1,0) = -std::sin(a); r(1,1) = std::cos(a);
    return r;
  };
  const Eigen::Matrix3d S = Eigen::Vector3d(2, 1, 0).asDiagonal();
  for(const bool stretched : {false, true})
  {
    APR::Metric_tensor_vector roots = {rotation(0), rotation(120), rotation(240)};
    if(stretched) { roots[1] = S * roots[1]; roots[2] = S * roots[2]; }
    const APR::Per_vertex_root_metric_field<Mesh> field(tm, roots);
    typedef std::pair<Mesh::Face_index, std::array<double, 3> > Location;
    // the corners in the order of the barycentric coordinates
    const auto h = halfedge(f, tm);
    const std::size_t c[3] = {std::size_t(source(h, tm)), std::size_t(target(h, tm)),
                              std::size_t(target(next(h, tm), tm))};
    for(int k = 0; k < 3; ++k)
    {
      std::array<double, 3> b{{0.0, 0.0, 0.0}};
      b[k] = 1.0;
      EXPECT_LT((field.root(Location(f, b), Point(0, 0, 0)) - roots[c[k]]).norm(), 1e-12) << k; // the vertex's own root
    }
    for(const std::array<double, 3>& b : {std::array<double, 3>{{1.0 / 3, 1.0 / 3, 1.0 / 3}},
                                          std::array<double, 3>{{0.5, 0.25, 0.25}},
                                          std::array<double, 3>{{0.1, 0.2, 0.7}}})
    {
      const Eigen::Matrix3d Q = field.root(Location(f, b), Point(0, 0, 0));
      const Eigen::Matrix3d M = field(Location(f, b), Point(0, 0, 0));
      const Eigen::Matrix3d interpolated = b[0] * roots[c[0]] + b[1] * roots[c[1]] + b[2] * roots[c[2]];
      EXPECT_LT((Q.transpose() * Q - M).norm(), 1e-12 * M.norm()) << stretched;
      EXPECT_LT(Q.row(2).norm() + Q.col(2).norm(), 1e-12);
      EXPECT_GT(std::abs(Q.topLeftCorner<2, 2>().determinant()), 0.99); // not singular: det M >= 1
      if(!stretched && b[0] == 1.0 / 3)
        EXPECT_LT(interpolated.norm(), 1e-12); // where interpolating Q itself would give 0
    }
  }
}

} // namespace
