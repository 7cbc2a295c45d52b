// libFuzzer target: read_metric_file_for_mesh() (the reader of `--metric file:PATH`:
// our tensor files and Medit .sol solutions, reordered to the mesh and validated) on
// arbitrary bytes.
//
// The first byte chooses, by its value modulo 6 (the digits '0' to '5' work), the mesh
// and the format: 0/1 the planar square of 9 vertices (3 values per line), tensor file /
// .sol; 2/3 an octahedron (a closed surface of 6 vertices, 6 values per line); 4/5 a
// planar bow tie of 5 file vertices whose non-manifold vertex the mesh reader splits
// (6 mesh vertices: the tensors are reordered through the vertex origins).  The rest is
// the metric file.  It is either refused with a Bad_input_error naming it, or gives
// one finite symmetric tensor per mesh vertex; anything else is a finding.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>

#include "fuzz_common.h"

#include <string>
#include <vector>

namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;

namespace {

struct Input
{
  Mesh mesh;
  APR::Input_vertex_origin origin;
  bool planar;
};

Input inputs[3];

void read(const char* off, Input& input, bool planar)
{
  const std::string path = apr_fuzz::scratch_path(".off");
  const std::string text(off);
  apr_fuzz::write_file(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  std::vector<std::string> warnings;
  APR::read_input_mesh(path, input.mesh, warnings, &input.origin);
  input.planar = planar;
  std::remove(path.c_str());
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  apr_fuzz::silence_streams();
  read("OFF\n9 8 0\n0 0 0\n0.5 0 0\n1 0 0\n0 0.5 0\n0.5 0.5 0\n1 0.5 0\n0 1 0\n0.5 1 0\n1 1 0\n"
       "3 0 1 4\n3 0 4 3\n3 1 2 5\n3 1 5 4\n3 3 4 7\n3 3 7 6\n3 4 5 8\n3 4 8 7\n", inputs[0], true);
  read("OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
       "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n", inputs[1], false);
  read("OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n", inputs[2], true);
  if(num_vertices(inputs[2].mesh) != 6 || inputs[2].origin.number_of_file_vertices != 5)
    apr_fuzz::fail("the bow tie was not split into 6 vertices");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0)
    return 0;
  const Input& input = inputs[(data[0] % 6) / 2];
  const std::string path = apr_fuzz::scratch_path(data[0] % 2 == 0 ? ".txt" : ".sol");
  apr_fuzz::write_file(path, data + 1, size - 1);
  APR::Metric_tensor_vector tensors;
  try
  {
    tensors = APR::read_metric_file_for_mesh(path, input.mesh, &input.origin, input.planar);
  }
  catch(const APR::Bad_input_error& e)
  {
    if(std::string(e.what()).find(path) == std::string::npos)
      apr_fuzz::fail("the message does not name the file: " + std::string(e.what()));
    return 0;
  }
  if(tensors.size() != num_vertices(input.mesh))
    apr_fuzz::fail("not one tensor per mesh vertex");
  for(const auto& M : tensors)
  {
    if(!M.allFinite())
      apr_fuzz::fail("a non-finite tensor was accepted");
    if(!(M - M.transpose()).isZero(0.0))
      apr_fuzz::fail("a non-symmetric tensor was returned");
  }
  return 0;
}
