// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_MEDIT_MESH_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_MEDIT_MESH_H

#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/medit_tokens.h>

#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

namespace internal {

// The faces of the Triangles and Quadrilaterals sections, 1-based, with their lines.
struct Medit_faces
{
  std::vector<std::array<long long, 4> > corners; // as in the file; [3] = 0 for a triangle
  std::vector<std::size_t> lines;   // of the first value of each face
  std::vector<std::size_t> numbers; // 1-based, within its section
  std::vector<bool> is_quad;
};

// A face's vertex index (1-based in the file) or its reference (any integer).
inline long long medit_integer(const Medit_tokens& in, const std::string& what)
{
  long long v = 0;
  const std::string& t = in.token();
  const std::from_chars_result r = std::from_chars(t.data(), t.data() + t.size(), v);
  if(r.ec != std::errc() || r.ptr != t.data() + t.size())
    in.fail(what + "'" + t + "' is not an integer");
  return v;
}

template <typename Point>
void read_medit_vertices(Medit_tokens& in, int dimension, std::vector<Point>& points)
{
  if(!points.empty())
    in.fail("a second Vertices section");
  if(dimension == 0)
    in.fail("the Vertices section comes before the Dimension");
  const std::size_t n = in.read_count("Vertices", "the number of vertices");
  const std::size_t width = static_cast<std::size_t>(dimension) + 1; // coordinates, reference
  points.reserve((std::min)(n, in.file_size() / (2 * width))); // a vertex takes 2 bytes a value
  double c[3] = {0.0, 0.0, 0.0};
  read_medit_entities(in, "Vertices", n, width, "vertex", "vertices", [&](std::size_t k, std::size_t j) {
    const std::string what = "vertex " + std::to_string(k + 1) + ": ";
    if(j + 1 < width)
      c[j] = medit_number(in, what);
    else
    {
      medit_integer(in, what + "reference ");
      points.emplace_back(c[0], c[1], dimension == 3 ? c[2] : 0.0);
    }
  });
}

inline void read_medit_faces(Medit_tokens& in, const std::string& section, std::size_t size,
                             Medit_faces& faces)
{
  const std::size_t n = in.read_count(section, size == 3 ? "the number of triangles" : "the number of quadrilaterals");
  const std::string entity = size == 3 ? "triangle " : "quadrilateral ";
  std::array<long long, 4> c = {{0, 0, 0, 0}};
  read_medit_entities(in, section, n, size + 1, size == 3 ? "triangle" : "quadrilateral",
                      size == 3 ? "triangles" : "quadrilaterals", [&](std::size_t k, std::size_t j) {
    const std::string what = entity + std::to_string(k + 1) + ": ";
    if(j == 0)
    {
      faces.lines.push_back(in.line());
      faces.numbers.push_back(k + 1);
    }
    if(j < size)
    {
      c[j] = medit_integer(in, what + "vertex index "); // checked against the vertices later
    }
    else
    {
      medit_integer(in, what + "reference ");
      if(size == 3)
        c[3] = 0;
      faces.corners.push_back(c);
      faces.is_quad.push_back(size == 4);
    }
  });
}

// The two triangles of a quadrilateral a b c d, split along its shorter diagonal
// (a c when both are equal).
template <typename Point>
void split_quadrilateral(const std::array<std::size_t, 4>& q, const std::vector<Point>& points,
                         std::vector<std::vector<std::size_t> >& polygons)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel K;
  const typename K::Compute_squared_distance_3 d2 = K().compute_squared_distance_3_object();
  if(d2(points[q[0]], points[q[2]]) <= d2(points[q[1]], points[q[3]]))
  {
    polygons.push_back({q[0], q[1], q[2]});
    polygons.push_back({q[0], q[2], q[3]});
  }
  else
  {
    polygons.push_back({q[0], q[1], q[3]});
    polygons.push_back({q[1], q[2], q[3]});
  }
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads the surface of a Medit ASCII mesh file (`.mesh`, the text format of libMeshb
/// read and written by MMG) as a triangle soup:
///
/// - the header `MeshVersionFormatted V` (V from 1 to 4: their text forms are the same)
///   and `Dimension D` (3, or 2 for a planar domain: the points get z = 0);
/// - `Vertices`: `x y [z] ref` per vertex;
/// - `Triangles`: `i j k ref` (1-based vertex indices);
/// - `Quadrilaterals`: `i j k l ref`, each split into two triangles along its shorter
///   diagonal (with a warning);
/// - `End`, or the end of the file, ends the mesh.  Any other section (`Edges`,
///   `Corners`, `Ridges`, `Normals`, `Tetrahedra`, ...) is skipped, with a warning.
///
/// `#` starts a comment.  Vertex `i` of the file (1-based) is point `i - 1`.
///
/// \tparam Point a point type constructible from three doubles, of a CGAL kernel
/// \param path the file
/// \param points receives the points (cleared first)
/// \param polygons receives the triangles, as 0-based point indices (cleared first)
/// \param warnings receives one sentence per ignored section kind and for split
///        quadrilaterals, each starting with `path`
/// \throws Bad_input_error naming the file and the line: the file cannot be opened, is
///         empty, has no or a bad header (version, dimension), a section count that does
///         not match its data, a value that is not a finite number, a vertex index out of
///         range, or no `Vertices` section.
template <typename Point>
void read_medit_mesh(const std::string& path, std::vector<Point>& points,
                     std::vector<std::vector<std::size_t> >& polygons,
                     std::vector<std::string>& warnings)
{
  internal::Medit_tokens in(path, "mesh file");
  internal::read_medit_version(in, ".mesh");
  points.clear();
  polygons.clear();
  int dimension = 0;
  bool has_vertices = false;
  internal::Medit_faces faces;
  std::vector<std::string> ignored;
  while(in.read())
  {
    const std::string keyword = in.token();
    if(!internal::Medit_tokens::is_keyword(keyword))
      in.fail("expected a section keyword (Dimension, Vertices, Triangles, Quadrilaterals, End, ...), got '"
              + keyword + "'");
    if(keyword == "End")
      break;
    if(keyword == "Dimension")
    {
      if(dimension != 0)
        in.fail("a second Dimension");
      dimension = internal::read_medit_dimension(in);
    }
    else if(keyword == "Vertices")
    {
      internal::read_medit_vertices(in, dimension, points);
      has_vertices = true;
    }
    else if(keyword == "Triangles")
      internal::read_medit_faces(in, keyword, 3, faces);
    else if(keyword == "Quadrilaterals")
      internal::read_medit_faces(in, keyword, 4, faces);
    else
    {
      bool seen = false;
      for(const std::string& s : ignored)
        seen = seen || s == keyword;
      if(!seen)
        ignored.push_back(keyword);
      in.skip_section();
    }
  }
  if(!has_vertices)
    throw Bad_input_error(path + ": no Vertices section (not a Medit surface mesh)");
  std::size_t quads = 0;
  for(std::size_t f = 0; f < faces.corners.size(); ++f)
  {
    std::array<std::size_t, 4> c = {{0, 0, 0, 0}};
    const std::size_t size = faces.is_quad[f] ? 4 : 3;
    for(std::size_t j = 0; j < size; ++j)
    {
      const long long v = faces.corners[f][j];
      if(v < 1 || static_cast<unsigned long long>(v) > points.size())
        throw Bad_input_error(path, faces.lines[f], std::string(size == 3 ? "triangle " : "quadrilateral ")
                              + std::to_string(faces.numbers[f]) + ": vertex index '" + std::to_string(v)
                              + "' is not between 1 and " + std::to_string(points.size()));
      c[j] = static_cast<std::size_t>(v - 1);
    }
    if(size == 3)
      polygons.push_back({c[0], c[1], c[2]});
    else
    {
      internal::split_quadrilateral(c, points, polygons);
      ++quads;
    }
  }
  if(quads > 0)
    warnings.push_back(path + ": split " + internal::medit_count(quads, "quadrilateral", "quadrilaterals")
                       + " into two triangles, along the shorter diagonal");
  if(!ignored.empty())
  {
    std::string list;
    for(std::size_t i = 0; i < ignored.size(); ++i)
      list += (i == 0 ? "" : ", ") + ignored[i];
    warnings.push_back(path + ": ignored the section" + (ignored.size() == 1 ? " " : "s ") + list
                       + " (only Vertices, Triangles and Quadrilaterals describe the surface)");
  }
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_MEDIT_MESH_H
