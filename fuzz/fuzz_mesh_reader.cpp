// libFuzzer target: read_input_mesh() (the program's mesh reader: CGAL's readers and
// the package's own checks and repairs) on arbitrary bytes.
//
// The first byte chooses the format, by its value modulo 6 (so the digits '0' to '5'
// work): OFF, OBJ, PLY, STL, TS (GOCAD), Medit .mesh; the rest is the file.  A file is
// either refused with a Bad_input_error (the program's exit code 3) or read into a
// valid, non-empty, triangle mesh with finite coordinates whose vertex origins point
// into the file: anything else (another exception, a crash, a leak, a hang) is a finding.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>

#include "fuzz_common.h"

#include <cmath>
#include <string>
#include <vector>

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  apr_fuzz::silence_streams();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0)
    return 0;
  static const char* const extensions[6] = {".off", ".obj", ".ply", ".stl", ".ts", ".mesh"};
  const std::string path = apr_fuzz::scratch_path(extensions[data[0] % 6]);
  apr_fuzz::write_file(path, data + 1, size - 1);
  Mesh tm;
  std::vector<std::string> warnings;
  APR::Input_vertex_origin origin;
  try
  {
    APR::read_input_mesh(path, tm, warnings, &origin);
  }
  catch(const APR::Bad_input_error& e)
  {
    if(std::string(e.what()).find(path) == std::string::npos)
      apr_fuzz::fail("the message does not name the file: " + std::string(e.what()));
    return 0;
  }
  if(num_faces(tm) == 0 || !CGAL::is_valid_polygon_mesh(tm) || !CGAL::is_triangle_mesh(tm))
    apr_fuzz::fail("read_input_mesh() accepted a file and returned an invalid or empty mesh");
  if(tm.has_garbage())
    apr_fuzz::fail("the mesh has garbage");
  for(auto v : vertices(tm))
  {
    const K::Point_3& p = tm.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      apr_fuzz::fail("a vertex has a non-finite coordinate");
  }
  if(origin.file_vertex.size() != num_vertices(tm))
    apr_fuzz::fail("the vertex origins do not cover the mesh");
  for(std::size_t i : origin.file_vertex)
    if(i >= origin.number_of_file_vertices)
      apr_fuzz::fail("a vertex origin points past the file's vertices");
  for(const std::string& w : warnings)
    if(w.compare(0, path.size(), path) != 0)
      apr_fuzz::fail("a warning does not start with the file name: " + w);
  return 0;
}
