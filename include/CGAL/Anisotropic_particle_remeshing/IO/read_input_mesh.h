// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_INPUT_MESH_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_INPUT_MESH_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_medit_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_medit_sol.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>

#include <CGAL/IO/io.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/internal/helpers.h>
#include <CGAL/use.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// Largest number of output vertices (particles) accepted by `check_vertex_count()`.
/// A particle costs about 1 KB during a run (position, location, metric and its square
/// root, gradient, L-BFGS history, neighbour lists, the output mesh), so the limit
/// amounts to some 20 GB, the memory of a large workstation, and keeps all indices far
/// below 2^31; a larger request is almost surely a typing error.  It equals
/// `maximal_number_of_particles` of the remesher.
constexpr std::size_t maximal_number_of_vertices = 20000000;

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// Checks a requested number of output vertices.
/// \param n the requested number
/// \throws Bad_input_error if `n < 3` or `n > maximal_number_of_vertices`
inline void check_vertex_count(std::size_t n)
{
  if(n < 3 || n > maximal_number_of_vertices)
    throw Bad_input_error("the number of vertices must be between 3 and "
                          + std::to_string(maximal_number_of_vertices) + ", got "
                          + std::to_string(n));
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// Where the vertices of a mesh built by `read_input_mesh()` come from in the file.
/// Repairs merge duplicate points, drop unused ones and duplicate non-manifold vertices,
/// so the mesh's vertex `i` is the file's vertex `file_vertex[i]`: per-vertex data
/// given in file order (a metric file) is brought to mesh order by
/// `to_mesh_vertex_order()`.
struct Input_vertex_origin
{
  /// the number of vertices in the file
  std::size_t number_of_file_vertices = 0;
  /// for each mesh vertex, in the order of its vertex index, its index in the file
  /// (the first one, for points that appear several times in the file)
  std::vector<std::size_t> file_vertex;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// Reorders per-file-vertex values (`number_of_file_vertices` of them) into mesh
/// vertex order: `result[i] = per_file_vertex[origin.file_vertex[i]]`.
/// \tparam T the value type
/// \tparam Allocator the allocator of the vectors
/// \param per_file_vertex one value per vertex of the file, in file order
/// \param origin as filled by `read_input_mesh()`
/// \return one value per mesh vertex, in the order of the vertex indices
template <typename T, typename Allocator>
std::vector<T, Allocator> to_mesh_vertex_order(const std::vector<T, Allocator>& per_file_vertex,
                                               const Input_vertex_origin& origin)
{
  CGAL_precondition(per_file_vertex.size() == origin.number_of_file_vertices);
  std::vector<T, Allocator> result;
  result.reserve(origin.file_vertex.size());
  for(std::size_t i : origin.file_vertex)
    result.push_back(per_file_vertex[i]);
  return result;
}

namespace internal {
// brings values read from a file, one per file vertex with the file `lines` they were on, to
// the vertex order of the mesh that read_input_mesh() made of it (`origin`; null: the same order)
template <typename Values>
void file_values_to_mesh_order(Values& values, std::vector<std::size_t>& lines, const Input_vertex_origin* origin)
{
  if(origin == nullptr) return;
  bool identity = origin->file_vertex.size() == values.size();   // file order = mesh order
  for(std::size_t i = 0; identity && i < values.size(); ++i)
    identity = origin->file_vertex[i] == i;
  if(identity) return;
  values = to_mesh_vertex_order(values, *origin);
  lines = to_mesh_vertex_order(lines, *origin);
}
} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads a mesh file the way user input should be read: any format
/// `CGAL::IO::read_polygon_soup()` reads, chosen by the extension (`.off`, `.obj`,
/// `.ply`, `.stl`, `.ts`, any letter case), or a Medit `.mesh` file
/// (`read_medit_mesh()`), as a polygon soup that is then checked,
/// repaired and turned into a valid, manifold, oriented triangle mesh:
///
/// 1. coordinates must be finite numbers;
/// 2. `Polygon_mesh_processing::repair_polygon_soup()` (its steps one by one, to count
///    them): merge duplicate points, drop repeated consecutive vertices, split pinched
///    polygons, remove polygons with fewer than 3 vertices and duplicate polygons, drop
///    points used by no polygon;
/// 3. `Polygon_mesh_processing::orient_polygon_soup()`: consistent orientation;
///    non-manifold vertices and edges are split by duplicating vertices (the surface is
///    cut there); a non-orientable surface (a Moebius strip) is rejected, since making
///    it orientable would cut it along a seam the user did not ask for;
/// 4. `Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`, then
///    `triangulate_face()` on each non-triangular face;
/// 5. `remove_degenerate_faces()` (zero-area triangles) and `remove_isolated_vertices()`;
/// 6. final checks: valid, triangle, manifold, at least one face.
///
/// The geometry is kept: a removed face is a duplicate or has zero area, points are
/// never moved, and only the connectivity at non-manifold places changes.  Each repair
/// that changed something adds a sentence to `warnings` (with its count), and then a
/// last one with the counts of the file and of the mesh; a clean file adds none.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph` with an
///         internal vertex point map (e.g. `Surface_mesh`, `Polyhedron_3`)
/// \param path the mesh file
/// \param tm receives the mesh (cleared first); a `Surface_mesh` is left without garbage
/// \param warnings receives one sentence per repair, each starting with `path`
/// \param origin if not null, receives the file index of each mesh vertex
/// \throws Bad_input_error naming the file (and the line, for text OFF and OBJ files)
///         when it is missing, unreadable, of an unknown extension, malformed, has a
///         non-finite coordinate, has no face, cannot be oriented or triangulated, or
///         is still not a manifold triangle mesh after the repairs.  Nothing is written.
template <typename TriangleMesh>
void read_input_mesh(const std::string& path,
                     TriangleMesh& tm,
                     std::vector<std::string>& warnings,
                     Input_vertex_origin* origin = nullptr);

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads a metric file written for the vertices of the mesh file that `tm` was read
/// from by `read_input_mesh()` (one line per vertex of the file, in file order; a file
/// whose extension is `.sol`, any letter case, is a Medit solution read by
/// `read_medit_sol()`), brings
/// it to mesh vertex order with `origin` (null: the file order is the mesh order) and
/// validates it with `validate_metric_tensors()`.  A point that appears several times
/// in the mesh file takes the tensor of its first occurrence.
/// \tparam TriangleMesh as for `read_input_mesh()`
/// \param path the metric file
/// \param tm the mesh read by `read_input_mesh()`
/// \param origin as filled by `read_input_mesh()`, or null
/// \param planar whether `tm` is a planar domain (3 values per line allowed)
/// \return one tensor per mesh vertex, in the order of the vertex indices
/// \throws Bad_input_error naming the metric file and the line of the problem
template <typename TriangleMesh>
Metric_tensor_vector read_metric_file_for_mesh(const std::string& path,
                                               const TriangleMesh& tm,
                                               const Input_vertex_origin* origin,
                                               bool planar)
{
  const std::size_t n = origin != nullptr ? origin->number_of_file_vertices
                                          : static_cast<std::size_t>(num_vertices(tm));
  std::vector<std::size_t> lines;
  std::string ext = std::filesystem::path(path).extension().string();
  for(char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  Metric_tensor_vector tensors = ext == ".sol" ? read_medit_sol(path, n, planar, &lines)
                                               : read_metric_file(path, n, planar, &lines);
  internal::file_values_to_mesh_order(tensors, lines, origin);
  validate_metric_tensors(tm, tensors, path, lines);
  return tensors;
}

namespace internal {

inline std::string lower_case_extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  if(!ext.empty() && ext[0] == '.')
    ext.erase(0, 1);
  for(char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The name of the format CGAL::IO::read_polygon_soup() reads for `ext`, or "" if none.
inline std::string mesh_format_name(const std::string& ext)
{
  if(ext == "off") return "OFF";
  if(ext == "obj") return "OBJ";
  if(ext == "ply") return "PLY";
  if(ext == "stl") return "STL";
  if(ext == "ts") return "GOCAD";
  if(ext == "mesh") return "Medit";
  return "";
}

// "1 vertex", "2 vertices", "3 faces"
inline std::string count_of(std::size_t n, const std::string& what)
{
  if(n == 1)
    return "1 " + what;
  const std::string vertex = "vertex";
  if(what.size() >= vertex.size() && what.compare(what.size() - vertex.size(), vertex.size(), vertex) == 0)
    return std::to_string(n) + " " + what.substr(0, what.size() - 2) + "ices";
  return std::to_string(n) + " " + what + "s";
}

// Reads the next non-comment token of a text stream (OFF header).
inline bool next_header_token(std::istream& in, std::string& token)
{
  while(in >> token)
  {
    if(token[0] != '#')
      return true;
    std::string rest;
    std::getline(in, rest);
  }
  return false;
}

inline bool parse_count(const std::string& token, unsigned long long& n)
{
  const std::from_chars_result r = std::from_chars(token.data(), token.data() + token.size(), n);
  return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

// CGAL's OFF reader resizes its arrays to the counts of the header before reading, so a
// corrupt header ("OFF 4000000000 1 0") would allocate gigabytes.  Each vertex takes at
// least 5 bytes ("0 0 0", or 12 in binary) and each face at least 2, hence this check.
inline void check_off_header_against_file_size(const std::string& path)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  std::string header, nv_token, nf_token;
  if(!next_header_token(in, header) || header.size() < 3
     || header.compare(header.size() - 3, 3, "OFF") != 0 || header.find('n') != std::string::npos)
    return; // not an OFF header we understand: CGAL's reader decides
  unsigned long long nv = 0, nf = 0;
  if(!next_header_token(in, nv_token) || !parse_count(nv_token, nv)
     || !next_header_token(in, nf_token) || !parse_count(nf_token, nf))
    return;
  std::error_code ec;
  const double size = static_cast<double>(std::filesystem::file_size(path, ec));
  if(!ec && 5.0 * static_cast<double>(nv) + 2.0 * static_cast<double>(nf) > size)
    throw Bad_input_error(path + ": the OFF header announces " + count_of(nv, "vertex") + " and "
                          + count_of(nf, "face") + ", more than a file of "
                          + std::to_string(static_cast<unsigned long long>(size))
                          + " bytes can hold (truncated or corrupt file)");
}

// CGAL's binary OFF reader (IO::internal::read_OFF(), File_scanner_OFF, CGAL 5.5.1) makes
// room for a face's vertices with the int32 count of the file before reading them: a
// count of 0x20202020 (four spaces) asks for 4 GB (an out-of-memory found by
// fuzz/fuzz_mesh_reader), a negative one for more, and where the file ends inside the
// count it takes one it never read.  This walks the binary body as that reader does
// (a vertex: x y z [w], with N a normal [w], with ST a texture point [w], all float32, no
// color, which it does not read in binary files; a face: its count and its indices, no
// color either), from `in` just after the counts of the header, and refuses a count
// larger than the rest of the file can hold and a file that ends inside a face's count.
inline void check_binary_off_faces(const std::string& path, std::istream& in, const std::string& keyword,
                                   long long vertices, long long faces, std::uintmax_t size)
{
  std::size_t j = 0;
  const bool textures = keyword.compare(0, 2, "ST") == 0;
  if(textures) j += 2;
  if(j < keyword.size() && keyword[j] == 'C') ++j;
  const bool normals = j < keyword.size() && keyword[j] == 'N';
  if(normals) ++j;
  const int w = j < keyword.size() && keyword[j] == '4' ? 1 : 0;
  const long long vertex_bytes = 4 * ((3 + w) + (normals ? 3 + w : 0) + (textures ? 2 + w : 0));
  const std::streamoff start = in.tellg();
  if(start < 0)
    return;
  std::uintmax_t at = static_cast<std::uintmax_t>(start) + static_cast<std::uintmax_t>(vertices * vertex_bytes);
  if(at > size)
    return; // CGAL's reader finds the vertices truncated and stops
  for(long long f = 0; f < faces; ++f)
  {
    if(size - at < 4)
      throw Bad_input_error(path + ": the binary OFF file ends inside face " + std::to_string(f) + " of "
                            + std::to_string(faces) + " (truncated file)");
    unsigned char b[4];
    in.seekg(static_cast<std::streamoff>(at));
    if(!in.read(reinterpret_cast<char*>(b), 4))
      return;
    at += 4;
    const std::int32_t n = static_cast<std::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16)
                                                     | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
    if(n == -1)
      return; // CGAL's reader refuses it
    if(n < 0 || 4 * static_cast<std::uintmax_t>(n) > size - at)
      throw Bad_input_error(path + ": face " + std::to_string(f) + " of the binary OFF file announces "
                            + std::to_string(n) + " vertices, "
                            + (n < 0 ? std::string("a negative number") : std::string("more than the rest of the file can hold"))
                            + " (truncated or corrupt file)");
    at += 4 * static_cast<std::uintmax_t>(n);
  }
}

// CGAL's OFF header reader (operator>>(std::istream&, File_header_OFF&), CGAL 5.5.1)
// doubles the number of edges of the header in an int, a signed overflow (undefined)
// beyond 2^30 (found by fuzz/fuzz_mesh_reader on a binary header), and makes room for
// the vertices and faces of the header before reading them (6 GB for a 60-byte file).
// This reads the header as that reader does, text or binary, and refuses counts out of
// range and a file too short for its counts.
inline void check_off_counts(const std::string& path)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  const std::streamsize all = std::numeric_limits<std::streamsize>::max();
  char ch = 0;
  while((in >> ch) && ch == '#')
    in.ignore(all, '\n');
  if(!in)
    return;
  std::string keyword(1, ch);
  while(keyword.size() < 41 && in.get(ch) && std::isalnum(static_cast<unsigned char>(ch)))
    keyword += ch;
  if(keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0
     || keyword.find('n') != std::string::npos)
    return; // nOFF or not OFF: CGAL's reader decides
  while((in >> ch) && ch == '#')
    in.ignore(all, '\n');
  if(!in)
    return;
  long long counts[3] = {0, 0, 0};
  const bool binary = !std::isdigit(static_cast<unsigned char>(ch));
  if(!binary)
  {
    in.putback(ch);
    for(long long& count : counts)
      if(!(in >> count))
        return;
  }
  else
  {
    std::string second(1, ch);
    while(second.size() < 41 && in.get(ch) && std::isalnum(static_cast<unsigned char>(ch)))
      second += ch;
    if(second != "BINARY")
      return;
    if(ch != '\n')
      in.ignore(all, '\n');
    for(long long& count : counts)
    {
      unsigned char b[4];
      if(!in.read(reinterpret_cast<char*>(b), 4))
        return;
      count = static_cast<std::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16)
                                        | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
    }
  }
  const long long limit = 1LL << 30;
  std::error_code ec;
  const double size = static_cast<double>(std::filesystem::file_size(path, ec));
  const std::string announced = ": the OFF header announces " + std::to_string(counts[0]) + " vertices, "
                                + std::to_string(counts[1]) + " faces and " + std::to_string(counts[2]) + " edges";
  if(counts[0] < 0 || counts[1] < 0 || counts[0] >= limit || counts[1] >= limit
     || counts[2] <= -limit || counts[2] >= limit)
    throw Bad_input_error(path + announced + ", out of range (corrupt file)");
  // 5 bytes at least a text vertex ("0 0 0"), 2 a face (check_off_header_against_file_size(),
  // which reads the header a simpler way: "OFF\xf8" then the counts escaped it)
  if(!ec && (binary ? 12.0 : 5.0) * double(counts[0]) + (binary ? 4.0 : 2.0) * double(counts[1]) > size)
    throw Bad_input_error(path + announced + ", more than a" + (binary ? " binary" : "") + " file of "
                          + std::to_string(static_cast<unsigned long long>(size)) + " bytes can hold");
  if(binary && !ec)
    check_binary_off_faces(path, in, keyword, counts[0], counts[1], static_cast<std::uintmax_t>(size));
}

// CGAL's text OFF scanner (File_scanner_OFF::scan_facet() and scan_facet_vertex_index(),
// CGAL 5.5.1) reads each face line as doubles and converts the vertex count and the
// indices to std::size_t with a static_cast, which is undefined behaviour for a number
// of -1 or less, or of 2^64 or more (found by fuzz/fuzz_mesh_reader under UBSan: a face
// line "-1 1 1"), and reads face colors past the end of its array (see below).  This
// reads the face lines as that scanner does (after the header, one element per line,
// blank lines and '#' lines skipped, comments cut) and refuses such lines with their
// number.  Layouts it does not follow are left to CGAL's reader.  Not needed (and not
// run) for a file read_plain_off_triangles() has read: its numbers are small integers.
inline void check_off_face_numbers(const std::string& path)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  // the header as CGAL's operator>>(std::istream&, File_header_OFF&) reads it: '#' lines
  // skipped, the keyword is the letters and digits from the first other character on
  // (the character after them is consumed), then the counts as numbers
  char ch = 0;
  while((in >> ch) && ch == '#')
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  if(!in)
    return;
  std::string header(1, ch);
  while(header.size() < 41 && in.get(ch) && std::isalnum(static_cast<unsigned char>(ch)))
    header += ch;
  // the keyword is [ST][C][N][4]OFF.  With C, CGAL reads a color after the coordinates
  // (and normals) of a vertex line and after the indices of a face line, and then one
  // for every vertex (face) after the first colored one (File_scanner_OFF::
  // has_vcolors(), has_fcolors()), from the numbers of the line without bounds checks;
  // with ST, texture coordinates after the color.  Its members first_color_index and
  // color_entries are followed here as it computes them.
  std::size_t k = 0;
  const bool textures = header.compare(0, 2, "ST") == 0;
  k += textures ? 2 : 0;
  const bool colors = header.size() > k && header[k] == 'C';
  k += colors ? 1 : 0;
  const bool normals = header.size() > k && header[k] == 'N';
  k += normals ? 1 : 0;
  const std::size_t H = header.size() > k && header[k] == '4' ? 1 : 0;
  k += H;
  if(header.compare(k, std::string::npos, "OFF") != 0)
    return; // nOFF, SKEL, or not an OFF header: CGAL's reader decides
  while((in >> ch) && ch == '#') // skip_comment_OFF
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  if(!in || !std::isdigit(static_cast<unsigned char>(ch)))
    return; // "BINARY", or no counts
  in.putback(ch);
  long long counts[3] = {0, 0, 0}; // vertices, faces, edges (CGAL ignores a negative one)
  for(int i = 0; i < 3; ++i)
    if(!(in >> counts[i]) || (i < 2 && counts[i] < 0))
      return; // CGAL's reader refuses it
  std::size_t first_color_index = 0, color_entries = 0; // as CGAL's scanner has them
  bool vertex_colored = false, colored = false;
  // whether CGAL's scan_color() stays within the numbers of the line (and within its
  // color map, which a negative index reads before)
  auto color_is_readable = [&](const std::vector<double>& numbers) {
    const std::size_t n = numbers.size();
    if(color_entries == 1)
      return first_color_index < n;
    return first_color_index + 2 < n && first_color_index + 2 > first_color_index;
  };
  auto negative_color_index = [&](const std::vector<double>& numbers) {
    return color_entries == 1 && first_color_index < numbers.size()
           && !(numbers[first_color_index] > -1.0 && numbers[first_color_index] < 2147483648.0);
  };
  // the line number where the stream stands, for the messages
  std::size_t number = 1;
  {
    const std::streamoff at = in.tellg();
    std::ifstream again(path, std::ios::in | std::ios::binary);
    for(std::streamoff i = 0; i < at && again.get(ch); ++i)
      number += ch == '\n' ? 1 : 0;
  }
  // the next element as CGAL's scanner reads it: skip_comment_OFF (blanks, and '#' to
  // the end of the line), then the rest of the line; `element` is the line it starts on
  std::string line;
  std::size_t element = 0;
  auto next_element = [&]() {
    while(in.get(ch))
    {
      if(ch == '\n')
        ++number;
      else if(ch == '#')
      {
        in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
        ++number;
      }
      else if(!std::isspace(static_cast<unsigned char>(ch)))
      {
        in.putback(ch);
        element = number;
        std::getline(in, line);
        ++number;
        return true;
      }
    }
    return false;
  };
  if(textures && !colors && counts[0] > 0)
    throw Bad_input_error(path + ": texture coordinates without colors (an " + header + " header): CGAL's "
                          "reader would take them at a position it never set (convert the file to OFF)");
  std::vector<double> values;
  auto read_numbers = [&]() {
    values.clear();
    std::istringstream numbers(line.substr(0, line.find('#')));
    double x = 0.0;
    while(numbers >> x)
      values.push_back(x);
  };
  for(long long v = 0; v < counts[0]; ++v)
  {
    if(!next_element())
    { // CGAL's scanner then reads the color and texture of an empty line before it fails
      if(colors || textures)
        throw Bad_input_error(path, number - 1, "the file ends after " + std::to_string(v) + " of the "
                              + std::to_string(counts[0]) + " vertices of its header");
      return;
    }
    if(!colors && !textures)
      continue;
    read_numbers();
    if(colors)
    {
      first_color_index = 3 + H;
      color_entries = values.size() - (3 + H);   // std::size_t, as CGAL computes it
      if(normals)
      {
        first_color_index += 3 + H;
        color_entries -= 3 + H;
      }
      if(textures)
        color_entries -= 2 + H;
      if(color_entries != 0)
        vertex_colored = true;
    }
    if(vertex_colored && negative_color_index(values))
      throw Bad_input_error(path, element, "vertex " + std::to_string(v) + ": the color map index '"
                            + format_number(values[first_color_index]) + "' is not between 0 and 2^31");
    const std::size_t first_texture = first_color_index + color_entries;
    if((vertex_colored && !color_is_readable(values))
       || (textures && !(first_texture + 1 < values.size() && first_texture + 1 > first_texture)))
    {
      std::vector<std::string> parts(1, "coordinates");
      if(normals) parts.push_back("normal");
      if(vertex_colored) parts.push_back("color");
      if(textures) parts.push_back("texture coordinates");
      std::string what = parts[0];
      for(std::size_t i = 1; i < parts.size(); ++i)
        what += (i + 1 == parts.size() ? " and " : ", ") + parts[i];
      throw Bad_input_error(path, element, "vertex " + std::to_string(v) + ": " + count_of(values.size(), "number")
                            + ", too few for the " + what + " of a " + header + " file (a color is 1 number,"
                            " a color map index from 0, or 3 or 4, on every vertex after the first colored one)");
    }
  }
  for(long long f = 0; f < counts[1]; ++f)
  {
    if(!next_element())
      return;
    std::istringstream numbers(line.substr(0, line.find('#')));
    double x = 0.0, size = 0.0;
    bool first = true;
    std::size_t indices = 0;
    while(numbers >> x)
    {
      if(!(x > -1.0 && x < 18446744073709551616.0)) // 2^64
        throw Bad_input_error(path, element, "face " + std::to_string(f) + (first
                              ? ": expected the number of its vertices followed by their indices, got '"
                                + format_number(x) + "'"
                              : ": vertex index '" + format_number(x) + (counts[0] == 0
                                ? std::string("' refers to a vertex, but the header gives none")
                                : "' is not between 0 and " + std::to_string(counts[0] - 1))));
      if(first)
      {
        first = false;
        size = std::trunc(x);
        if(size <= 0.0)
          break; // the rest is a color
      }
      else if(static_cast<double>(++indices) >= size)
        break; // the rest is a color
    }
    // fewer indices than vertices: CGAL's reader would first make room for them all
    // (8 bytes each: "1e18 0 1 2" asks for 8 EB), then fail
    if(!first && static_cast<double>(indices) < size)
      throw Bad_input_error(path, element, "face " + std::to_string(f) + ": expected the number of its "
                            "vertices followed by their indices, got " + format_number(size) + " and "
                            + std::to_string(indices) + (indices == 1 ? " index" : " indices"));
    // a COFF face color is 1 number (a color map index) or 3 (4 with alpha): CGAL reads
    // 3 numbers after the indices of a face with 2, past the end of its array (a
    // heap-buffer-overflow found by fuzz/fuzz_mesh_reader under AddressSanitizer), and
    // it reads a color for every face after the first colored one, from 0 numbers too
    std::size_t color_values = 0;
    values.assign(indices + 1, 0.0);
    while(numbers >> x)
    {
      ++color_values;
      values.push_back(x);
    }
    if(colors)
    {
      first_color_index = indices + 1;
      color_entries = color_values;
      if(color_values > 0)
        colored = true;
    }
    if(colored && negative_color_index(values))
      throw Bad_input_error(path, element, "face " + std::to_string(f) + ": the color map index '"
                            + format_number(values[first_color_index]) + "' is not between 0 and 2^31");
    if(colored && !color_is_readable(values))
      throw Bad_input_error(path, element, "face " + std::to_string(f) + ": " + std::to_string(color_values)
                            + " color values after its indices (a face color of a " + header + " file is 1 "
                            "number, a color map index from 0, or 3 or 4, given for every face after the "
                            "first colored one)");
  }
}

// The number types of PLY properties that CGAL's reader knows (PLY_reader::init(),
// CGAL 5.5.1 and 6.1.1); a property of another type is skipped there (no value is read
// for it), so it is skipped here too.
enum class Ply_type { unknown, int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline Ply_type ply_type(const std::string& t)
{
  if(t == "char" || t == "int8") return Ply_type::int8;
  if(t == "uchar" || t == "uint8") return Ply_type::uint8;
  if(t == "short" || t == "int16") return Ply_type::int16;
  if(t == "ushort" || t == "uint16") return Ply_type::uint16;
  if(t == "int" || t == "int32") return Ply_type::int32;
  if(t == "uint" || t == "uint32") return Ply_type::uint32;
  if(t == "float" || t == "float32") return Ply_type::float32;
  if(t == "double" || t == "float64") return Ply_type::float64;
  return Ply_type::unknown;
}

inline int ply_type_bytes(Ply_type t)
{
  switch(t)
  {
    case Ply_type::int8: case Ply_type::uint8: return 1;
    case Ply_type::int16: case Ply_type::uint16: return 2;
    case Ply_type::int32: case Ply_type::uint32: case Ply_type::float32: return 4;
    case Ply_type::float64: return 8;
    default: return 0;
  }
}

inline bool ply_type_is_signed(Ply_type t)
{
  return t == Ply_type::int8 || t == Ply_type::int16 || t == Ply_type::int32;
}

// A property of a PLY element as CGAL's reader declares it: a scalar of one of its eight
// types, or a list whose length has one of its six integer types
// (TRY_TO_GENERATE_LIST_PROPERTY).
struct Ply_property
{
  std::string name;
  Ply_type value_type = Ply_type::unknown; // of the scalar, or of the list's values
  Ply_type length_type = Ply_type::unknown; // of the list's length; unknown: a scalar
  bool is_list() const { return length_type != Ply_type::unknown; }
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

// The PLY header as CGAL's reader reads it.  Returns false where that reader refuses
// the file itself (or the file is no PLY file); throws on what it gets wrong: a header
// without its end, a property
// before any element (it adds it past the end of an empty vector, a segmentation fault
// found by fuzz/fuzz_mesh_reader on "ply", "format ascii 1.0", "property float x",
// "end_header"), and an element announcing more items than the file has bytes.
inline bool read_ply_header(const std::string& path, std::istream& in, std::uintmax_t size,
                            int& format, std::vector<Ply_element>& elements, std::size_t& lines)
{
  std::string line, keyword;
  for(lines = 1; std::getline(in, line); ++lines)
  {
    std::istringstream words(line);
    if(!(words >> keyword))
      return false;
    if(lines == 1)
    {
      if(keyword != "ply")
        return false;
      continue;
    }
    if(lines == 2)
    {
      std::string kind;
      words >> kind;
      format = kind == "ascii" ? 0 : kind == "binary_little_endian" ? 1 : kind == "binary_big_endian" ? 2 : -1;
      if(format < 0)
        return false;
      continue;
    }
    if(keyword == "property")
    {
      if(elements.empty())
        throw Bad_input_error(path, lines, "a property before any element (the header must declare "
                                           "an element, as 'element vertex 8', before its properties)");
      std::string type, name;
      if(!(words >> type >> name))
        return false;
      Ply_property p;
      if(type == "list")
      {
        std::string value_type;
        if(!(words >> value_type >> p.name))
          return false;
        p.length_type = ply_type(name);
        if(p.length_type == Ply_type::unknown || p.length_type == Ply_type::float32
           || p.length_type == Ply_type::float64)
          continue; // no list of CGAL's (an unknown length type taken as a scalar: an
                    // out-of-memory found by fuzz/fuzz_mesh_reader)
        p.value_type = ply_type(value_type);
      }
      else
      {
        p.name = name;
        p.value_type = ply_type(type);
      }
      if(p.value_type != Ply_type::unknown)
        elements.back().properties.push_back(p);
    }
    else if(keyword == "element")
    {
      Ply_element e;
      if(!(words >> e.name >> e.count))
        return false;
      if(e.count > size)
        throw Bad_input_error(path, lines, "the element '" + e.name + "' announces " + std::to_string(e.count)
                              + " items, more than a file of " + std::to_string(size)
                              + " bytes can hold (truncated or corrupt file)");
      elements.push_back(e);
    }
    else if(keyword == "end_header")
      return true;
  }
  // CGAL's reader takes a header without end_header as complete and reads its elements
  // past the end of the file: lengths of lists it never initialized (an out-of-memory
  // found by fuzz/fuzz_mesh_reader, an "end_header" line with NUL bytes in it)
  throw Bad_input_error(path, lines - 1, "the PLY header does not end (no 'end_header' line)");
}

// "the list 'vertex_indices' of face 3 announces " + what
inline std::string ply_list_problem(const Ply_element& e, std::size_t item, const Ply_property& p,
                                    const std::string& what)
{
  return "the list '" + p.name + "' of " + e.name + " " + std::to_string(item) + " announces " + what;
}

// One value of a text PLY body read as CGAL's reader reads it
// (PLY_read_number::read_ascii(): a char through a short, a float through
// CGAL::IO::iformat(), the others with operator>>), returned as that reader turns a list
// length into a std::size_t; the stream fails where CGAL's fails.  Reading with the same
// operations keeps this walk where CGAL's reader is: a token is not always one value
// there ("0.5" read as an int is 0, then .5 for the next value; an out-of-memory found by
// fuzz/fuzz_mesh_reader when a walk by tokens had lost step with it).
template <typename T, typename Via = T>
std::size_t read_ply_text_value(std::istream& in)
{
  Via v = 0;
  if constexpr(std::is_floating_point<T>::value)
    in >> CGAL::IO::iformat(v);
  else
    in >> v;
  if(in.fail() && sizeof(T) == 1)
    return 0; // CGAL sets a char it could not read to 0
  if constexpr(std::is_floating_point<T>::value)
    return 0; // no list length
  else
    return static_cast<std::size_t>(static_cast<T>(v));
}

inline std::size_t read_ply_text_value(std::istream& in, Ply_type t)
{
  switch(t)
  {
    case Ply_type::int8: return read_ply_text_value<std::int8_t, short>(in);
    case Ply_type::uint8: return read_ply_text_value<std::uint8_t, unsigned short>(in);
    case Ply_type::int16: return read_ply_text_value<std::int16_t>(in);
    case Ply_type::uint16: return read_ply_text_value<std::uint16_t>(in);
    case Ply_type::int32: return read_ply_text_value<std::int32_t>(in);
    case Ply_type::uint32: return read_ply_text_value<std::uint32_t>(in);
    case Ply_type::float32: return read_ply_text_value<float>(in);
    default: return read_ply_text_value<double>(in);
  }
}

// The walk of a text PLY body (check_ply_body()).
class Ply_text_walk
{
  const std::string& path_;
  const std::string& body_;
  std::size_t header_lines_;
  std::istringstream in_;

  // not tellg(): it fails once the stream has reached the end of the body
  std::size_t position() { return static_cast<std::size_t>(in_.rdbuf()->pubseekoff(0, std::ios::cur, std::ios::in)); }
  std::size_t line_at(std::size_t position) const
  {
    return header_lines_ + 1 + static_cast<std::size_t>(std::count(body_.begin(), body_.begin() + position, '\n'));
  }
  // the characters CGAL's reader took for a value: [first, last) of the body
  std::string text(std::size_t first, std::size_t last) const { return body_.substr(first, (std::min)(last - first, std::size_t(40))); }
  std::string token_at(std::size_t first) const
  {
    std::size_t last = first;
    while(last < body_.size() && !std::isspace(static_cast<unsigned char>(body_[last])))
      ++last;
    return text(first, last);
  }

public:
  Ply_text_walk(const std::string& path, const std::string& body, std::size_t header_lines)
    : path_(path), body_(body), header_lines_(header_lines), in_(body) {}

  // Reads the value of p for item `item` of e, as CGAL's reader does; throws where that
  // reader would fail, or would make room for more values than the rest of the file holds.
  void read(const Ply_element& e, std::size_t item, const Ply_property& p)
  {
    in_ >> std::ws;
    const std::size_t first = in_.eof() ? body_.size() : position();
    if(first == body_.size()) // CGAL's reader fails there, or takes an uninitialized length
      throw Bad_input_error(path_ + ": the file ends inside " + e.name + " " + std::to_string(item) + " of "
                            + std::to_string(e.count) + " (truncated file)");
    const std::size_t n = read_ply_text_value(in_, p.is_list() ? p.length_type : p.value_type);
    const std::size_t last = in_.fail() ? first : position();
    if(in_.fail() && !p.is_list())
      throw Bad_input_error(path_, line_at(first), "the value '" + token_at(first) + "' of the property '"
                            + p.name + "' of " + e.name + " " + std::to_string(item) + " is not a number of its type");
    if(!p.is_list())
      return;
    const std::string length = in_.fail() ? token_at(first) : text(first, last);
    const bool negative = !length.empty() && length[0] == '-';
    const char* digits = length.data() + ((negative || (!length.empty() && length[0] == '+')) ? 1 : 0);
    unsigned long long value = 0;
    const std::from_chars_result r = std::from_chars(digits, length.data() + length.size(), value);
    const int bits = 8 * ply_type_bytes(p.length_type) - (ply_type_is_signed(p.length_type) ? 1 : 0);
    if(in_.fail() || (negative && value > 0) || r.ec != std::errc() || (value >> bits) != 0)
      throw Bad_input_error(path_, line_at(first), ply_list_problem(e, item, p, length + " values, out of the range of its type"));
    // a value takes a character and a separator at least
    if(n > (body_.size() - last + 1) / 2)
      throw Bad_input_error(path_, line_at(first), ply_list_problem(e, item, p, length + " values, more than the rest of the file can hold (truncated or corrupt file)"));
    Ply_property value_property = p;
    value_property.length_type = Ply_type::unknown;
    for(std::size_t v = 0; v < n; ++v)
      read(e, item, value_property);
  }
};

// CGAL's PLY reader makes room for a list's values before reading them
// (PLY_read_typed_list_with_typed_size::get()), with the length of the file: a corrupt
// length (a text "4000000000", a binary 0xffffffff) asks for up to 32 GB (an
// out-of-memory found by fuzz/fuzz_mesh_reader), and where its stream has failed or ends
// it takes a length it never read.  This walks the body as that reader does and refuses
// a list longer than the rest of the file can hold, a value that reader cannot read and
// a truncated file, naming the element, its item and (text files) the line.
inline void check_ply_body(const std::string& path, std::istream& in, int format,
                           const std::vector<Ply_element>& elements, std::size_t header_lines)
{
  const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(format == 0)
  {
    Ply_text_walk walk(path, body, header_lines);
    for(const Ply_element& e : elements)
      for(std::size_t item = 0; item < e.count; ++item)
        for(const Ply_property& p : e.properties)
          walk.read(e, item, p);
    return;
  }
  const char* const end = body.data() + body.size();
  const char* at = body.data();
  for(const Ply_element& e : elements)
    for(std::size_t item = 0; item < e.count; ++item)
      for(const Ply_property& p : e.properties)
      {
        const int bytes = ply_type_bytes(p.is_list() ? p.length_type : p.value_type);
        if(end - at < bytes)
          throw Bad_input_error(path + ": the file ends inside " + e.name + " " + std::to_string(item) + " of "
                                + std::to_string(e.count) + " (truncated file)");
        if(!p.is_list())
        {
          at += bytes;
          continue;
        }
        unsigned long long n = 0;
        for(int b = 0; b < bytes; ++b) // the length's bytes, most significant first
          n = (n << 8) | static_cast<unsigned char>(at[format == 2 ? b : bytes - 1 - b]);
        at += bytes;
        if(ply_type_is_signed(p.length_type) && (n >> (8 * bytes - 1)) != 0)
          throw Bad_input_error(path + ": " + ply_list_problem(e, item, p, "a negative number of values (corrupt file)"));
        const unsigned long long value_bytes = static_cast<unsigned long long>(ply_type_bytes(p.value_type));
        if(n * value_bytes > static_cast<unsigned long long>(end - at))
          throw Bad_input_error(path + ": " + ply_list_problem(e, item, p, std::to_string(n)
                                + " values, more than the rest of the file can hold (truncated or corrupt file)"));
        at += n * value_bytes;
      }
}

// The checks of CGAL's PLY reader's input it does not make (read_ply_header(),
// check_ply_body()).
inline void check_ply_file(const std::string& path)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  int format = 0;
  std::vector<Ply_element> elements;
  std::size_t header_lines = 0;
  if(!ec && read_ply_header(path, in, size, format, elements, header_lines))
    check_ply_body(path, in, format, elements, header_lines);
}

// CGAL's binary STL reader merges points through a lexicographic map, where a NaN
// coordinate silently compares equal to other points: check binary STL files first.
// A text file never looks like a NaN or infinite float (that needs a byte >= 0x80 next
// to the byte 0x7F or 0xFF), so an ASCII STL file of a matching size is never rejected.
inline void check_binary_stl_coordinates(const std::string& path)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  unsigned char header[84];
  if(ec || size < 84 || !in.read(reinterpret_cast<char*>(header), 84))
    return;
  const std::uint32_t n = std::uint32_t(header[80]) | (std::uint32_t(header[81]) << 8)
                          | (std::uint32_t(header[82]) << 16) | (std::uint32_t(header[83]) << 24);
  if(size != 84 + 50 * std::uintmax_t(n))
    return; // not a binary STL file
  unsigned char facet[50];
  for(std::uint32_t f = 0; f < n && in.read(reinterpret_cast<char*>(facet), 50); ++f)
    for(int c = 0; c < 9; ++c)
    {
      const unsigned char* b = facet + 12 + 4 * c; // after the normal, little endian
      const std::uint32_t bits = std::uint32_t(b[0]) | (std::uint32_t(b[1]) << 8)
                                 | (std::uint32_t(b[2]) << 16) | (std::uint32_t(b[3]) << 24);
      if((bits & 0x7f800000u) == 0x7f800000u) // exponent all ones: infinite or NaN
        throw Bad_input_error(path + ": facet " + std::to_string(f) + ", corner "
                              + std::to_string(c / 3) + ": a coordinate is not a finite number");
    }
}

// A text line of a mesh file, split into tokens, with comments removed.
struct Text_line
{
  std::size_t number;
  std::vector<std::string> tokens;
};

inline std::vector<Text_line> read_text_lines(const std::string& path)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  std::vector<Text_line> lines;
  std::string text;
  for(std::size_t number = 1; std::getline(in, text); ++number)
  {
    const std::size_t hash = text.find('#');
    if(hash != std::string::npos)
      text.erase(hash);
    std::vector<std::string> tokens = split_tokens(text);
    if(!tokens.empty())
      lines.push_back(Text_line{number, std::move(tokens)});
  }
  return lines;
}

inline void check_coordinates(const std::string& path, const Text_line& l, std::size_t first,
                              std::size_t count, std::size_t vertex)
{
  if(l.tokens.size() < first + count)
    throw Bad_input_error(path, l.number, "vertex " + std::to_string(vertex) + " has fewer than "
                          + std::to_string(count) + " coordinates");
  double x;
  for(std::size_t i = first; i < first + count; ++i)
    if(!parse_finite_number(l.tokens[i], x))
      throw Bad_input_error(path, l.number, "vertex " + std::to_string(vertex)
                            + ": value is not a finite number: '" + l.tokens[i] + "'");
}

// After CGAL's reader failed on a text OFF file: finds the first line that does not
// follow the format (one vertex or face per line, the usual layout) and throws with its
// number.  Returns if it finds none.
inline void diagnose_text_off(const std::string& path)
{
  std::vector<Text_line> lines = read_text_lines(path);
  if(lines.empty())
    throw Bad_input_error(path + ": the file is empty");
  std::vector<std::string>& h = lines[0].tokens;
  if(h[0].size() < 3 || h[0].compare(h[0].size() - 3, 3, "OFF") != 0)
    throw Bad_input_error(path, lines[0].number, "the file does not start with an OFF header");
  if(h[0].find('n') != std::string::npos || (h.size() > 1 && h[1] == "BINARY"))
    return;
  const std::size_t dimension = h[0].find('4') != std::string::npos ? 4 : 3;
  std::vector<std::string> counts(h.begin() + 1, h.end());
  std::size_t next = 1;
  if(counts.empty() && lines.size() > 1)
    counts = lines[next++].tokens;
  unsigned long long nv = 0, nf = 0;
  if(counts.size() < 3 || !parse_count(counts[0], nv) || !parse_count(counts[1], nf))
    throw Bad_input_error(path, lines[next - 1].number,
                          "the OFF header must give the numbers of vertices, faces and edges");
  for(std::size_t v = 0; v < nv; ++v, ++next)
  {
    if(next >= lines.size())
      throw Bad_input_error(path, lines.back().number, "the file ends after " + std::to_string(v)
                            + " of the " + std::to_string(nv) + " vertices of its header");
    check_coordinates(path, lines[next], 0, dimension, v);
  }
  for(std::size_t f = 0; f < nf; ++f, ++next)
  {
    if(next >= lines.size())
      throw Bad_input_error(path, lines.back().number, "the file ends after " + std::to_string(f)
                            + " of the " + std::to_string(nf) + " faces of its header");
    const std::vector<std::string>& t = lines[next].tokens;
    unsigned long long k = 0, index = 0;
    if(!parse_count(t[0], k) || t.size() < k + 1)
      throw Bad_input_error(path, lines[next].number, "face " + std::to_string(f)
                            + ": expected the number of its vertices followed by their indices");
    for(std::size_t i = 1; i <= k; ++i)
      if(!parse_count(t[i], index) || index >= nv)
        throw Bad_input_error(path, lines[next].number, "face " + std::to_string(f)
                              + ": vertex index '" + t[i] + "' is not between 0 and "
                              + std::to_string(nv - 1));
  }
}

// After CGAL's reader failed on an OBJ file: checks the vertex lines ("v x y z") and the
// face indices ("f i j k", 1-based, or negative to count back) and throws at the first
// bad line.  Returns if it finds none.
inline void diagnose_text_obj(const std::string& path)
{
  const std::vector<Text_line> lines = read_text_lines(path);
  std::size_t nv = 0;
  for(const Text_line& l : lines)
    if(l.tokens[0] == "v")
      check_coordinates(path, l, 1, 3, nv++);
  long long seen = 0;
  for(const Text_line& l : lines)
  {
    if(l.tokens[0] == "v")
      ++seen;
    if(l.tokens[0] != "f")
      continue;
    for(std::size_t i = 1; i < l.tokens.size(); ++i)
    {
      const std::string index_text = l.tokens[i].substr(0, l.tokens[i].find('/'));
      long long index = 0;
      const std::from_chars_result r = std::from_chars(index_text.data(),
                                                       index_text.data() + index_text.size(), index);
      const bool ok = r.ec == std::errc() && r.ptr == index_text.data() + index_text.size()
                      && index != 0 && index <= static_cast<long long>(nv) && index >= -seen;
      if(!ok)
        throw Bad_input_error(path, l.number, "face vertex '" + l.tokens[i]
                              + "' does not refer to one of the " + std::to_string(nv)
                              + " vertices (indices start at 1)");
    }
  }
}

// For text OFF and OBJ files: finds the first line that does not follow the format
// and throws with its number.  Returns if it finds none (or for other formats).
inline void diagnose_text_file(const std::string& path, const std::string& ext)
{
  if(ext == "off")
    diagnose_text_off(path);
  if(ext == "obj")
    diagnose_text_obj(path);
}

// Reads the soup; throws with the best message available when the reader fails.
// `plain_off`: the file was read as a plain text OFF file of triangles already (its face
// numbers are small integers: check_off_face_numbers() can be skipped).
template <typename Point>
void read_soup(const std::string& path, const std::string& ext, std::vector<Point>& points,
               std::vector<std::vector<std::size_t> >& polygons, bool plain_off = false)
{
  if(ext == "off")
  {
    check_off_header_against_file_size(path);
    check_off_counts(path);
    if(!plain_off)
      check_off_face_numbers(path);
  }
  if(ext == "ply")
    check_ply_file(path);
  if(ext == "stl")
    check_binary_stl_coordinates(path);
  bool ok = false;
  std::string reason;
  try
  {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(const std::exception& e)
  {
    reason = std::string(" (") + e.what() + ")";
  }
  if(ok)
    return;
  diagnose_text_file(path, ext);
  throw Bad_input_error(path + ": cannot read the file as " + mesh_format_name(ext)
                        + ": malformed, truncated or unsupported content" + reason);
}

// Checks what CGAL's reader accepted: finite coordinates, face indices in range.  A
// problem in a text OFF or OBJ file is reported with its line (diagnose_text_file()).
template <typename Point>
void check_soup(const std::string& path, const std::string& ext, const std::vector<Point>& points,
                const std::vector<std::vector<std::size_t> >& polygons)
{
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& p = points[i];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y()))
       || !std::isfinite(CGAL::to_double(p.z())))
    {
      diagnose_text_file(path, ext);
      throw Bad_input_error(path + ": vertex " + std::to_string(i)
                            + " has a coordinate that is not a finite number");
    }
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= points.size())
      {
        diagnose_text_file(path, ext);
        throw Bad_input_error(path + ": face " + std::to_string(f) + " refers to vertex "
                              + std::to_string(v) + " but the file has "
                              + count_of(points.size(), "vertex"));
      }
}

// repair_polygon_soup() returns nothing; its steps (CGAL 5.5.1, repair_polygon_soup.h,
// Polygon_soup_fixer) are called one by one to tell the user what each changed.
template <typename Point>
void repair_soup(const std::string& path, std::vector<Point>& points,
                 std::vector<std::vector<std::size_t> >& polygons,
                 std::vector<std::string>& warnings)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Traits;
  const Traits traits;
  const std::size_t merged = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  const std::size_t simplified = PMP::internal::simplify_polygons_in_polygon_soup(points, polygons, traits);
  const std::size_t split = PMP::internal::split_pinched_polygons_in_polygon_soup(points, polygons, traits);
  const std::size_t invalid = PMP::internal::remove_invalid_polygons_in_polygon_soup(points, polygons);
  const std::size_t duplicates = PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  const std::size_t isolated = PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  if(merged > 0)
    warnings.push_back(path + ": merged " + count_of(merged, "duplicate vertex")
                       + " (same coordinates as an earlier vertex)");
  if(simplified > 0)
    warnings.push_back(path + ": removed repeated consecutive vertices from "
                       + count_of(simplified, "polygon"));
  if(split > 0)
    warnings.push_back(path + ": split " + count_of(split, "pinched polygon")
                       + " (visiting a vertex twice)");
  if(invalid > 0)
    warnings.push_back(path + ": removed " + count_of(invalid, "degenerate polygon")
                       + " with fewer than 3 distinct vertices");
  if(duplicates > 0)
    warnings.push_back(path + ": removed " + count_of(duplicates, "duplicate polygon"));
  if(isolated > 0)
    warnings.push_back(path + ": removed " + count_of(isolated, "vertex") + " used by no face");
}

// Index of each point of a sorted copy of the file's points, to find the file index
// of a mesh vertex from its coordinates (repairs never move points).
template <typename Point>
class File_vertex_lookup
{
public:
  explicit File_vertex_lookup(const std::vector<Point>& file_points)
    : m_points(file_points), m_order(file_points.size())
  {
    for(std::size_t i = 0; i < m_order.size(); ++i)
      m_order[i] = i;
    // stable: among equal points, the first occurrence in the file comes first
    std::stable_sort(m_order.begin(), m_order.end(),
                     [&](std::size_t a, std::size_t b) { return m_points[a] < m_points[b]; });
  }

  std::size_t operator()(const Point& p) const
  {
    const auto it = std::lower_bound(m_order.begin(), m_order.end(), p,
                                     [&](std::size_t a, const Point& q) { return m_points[a] < q; });
    if(it != m_order.end() && m_points[*it] == p)
      return *it;
    // not reached while repairs keep the points; the nearest point keeps this total
    std::size_t best = 0;
    for(std::size_t i = 1; i < m_points.size(); ++i)
      if(CGAL::squared_distance(m_points[i], p) < CGAL::squared_distance(m_points[best], p))
        best = i;
    return best;
  }

private:
  const std::vector<Point>& m_points;
  std::vector<std::size_t> m_order;
};

// Counts what orient_polygon_soup() reports (its visitor is copied: hold a pointer).
struct Orientation_counts
{
  std::set<std::pair<std::size_t, std::size_t> > non_manifold_edges;
  std::size_t non_manifold_vertices = 0;
  std::size_t reversed = 0;
  std::vector<std::size_t> original; // original[i]: the point that point i duplicates
};

struct Orientation_counter : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Orientation_counts* counts;
  explicit Orientation_counter(Orientation_counts* c = nullptr) : counts(c) {}
  void non_manifold_edge(std::size_t i, std::size_t j, std::size_t)
  {
    counts->non_manifold_edges.insert(std::make_pair((std::min)(i, j), (std::max)(i, j)));
  }
  void non_manifold_vertex(std::size_t, std::size_t) { ++counts->non_manifold_vertices; }
  void polygon_orientation_reversed(std::size_t) { ++counts->reversed; }
  void duplicated_vertex(std::size_t old_id, std::size_t new_id)
  {
    if(counts->original.size() <= new_id)
      counts->original.resize(new_id + 1);
    counts->original[new_id] = counts->original[old_id];
  }
};

// After orientation, an edge of exactly two faces that both run along it in the same
// direction cannot be oriented: the surface is not orientable (a Moebius strip) and
// orient_polygon_soup() cut it there.  Returns such an edge, in original point ids.
inline std::vector<std::pair<std::size_t, std::size_t> >
orientation_conflicts(const std::vector<std::vector<std::size_t> >& polygons,
                      const std::vector<std::size_t>& original)
{
  typedef std::pair<std::pair<std::size_t, std::size_t>, bool> Directed_edge; // (min,max), forward
  std::vector<Directed_edge> edges;
  for(const std::vector<std::size_t>& p : polygons)
    for(std::size_t k = 0; k < p.size(); ++k)
    {
      const std::size_t a = original[p[k]], b = original[p[(k + 1) % p.size()]];
      edges.push_back(Directed_edge(std::make_pair((std::min)(a, b), (std::max)(a, b)), a < b));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<std::size_t, std::size_t> > conflicts;
  for(std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while(j < edges.size() && edges[j].first == edges[i].first)
      ++j;
    if(j - i == 2 && edges[i].second == edges[i + 1].second)
      conflicts.push_back(edges[i].first);
    i = j;
  }
  return conflicts;
}

template <typename Point, typename Lookup>
void orient_soup(const std::string& path, std::vector<Point>& points,
                 std::vector<std::vector<std::size_t> >& polygons, const Lookup& file_vertex,
                 std::vector<std::string>& warnings)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Orientation_counts counts;
  const std::size_t before = points.size();
  counts.original.resize(before);
  for(std::size_t i = 0; i < before; ++i)
    counts.original[i] = i;
  PMP::orient_polygon_soup(points, polygons,
                           CGAL::parameters::visitor(Orientation_counter(&counts)));
  counts.original.resize(points.size());
  const std::vector<std::pair<std::size_t, std::size_t> > conflicts
    = orientation_conflicts(polygons, counts.original);
  if(!conflicts.empty())
    throw Bad_input_error(path + ": the surface is not orientable (like a Moebius strip): "
                          + count_of(conflicts.size(), "edge") + " between faces whose orientations "
                          "cannot agree, e.g. the edge between file vertices "
                          + std::to_string(file_vertex(points[conflicts[0].first])) + " and "
                          + std::to_string(file_vertex(points[conflicts[0].second])));
  const std::size_t duplicated = points.size() - before;
  if(counts.reversed > 0)
    warnings.push_back(path + ": reversed " + count_of(counts.reversed, "polygon")
                       + " to orient the surface consistently");
  if(duplicated > 0)
  {
    const std::size_t edges = counts.non_manifold_edges.size();
    warnings.push_back(path + ": the surface is not manifold at "
                       + count_of(counts.non_manifold_vertices, "vertex")
                       + (edges > 0 ? " (around " + count_of(edges, "edge")
                                      + " shared by more than two faces)" : std::string())
                       + ": " + count_of(duplicated, "vertex")
                       + " duplicated, the surface is cut apart there");
  }
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Bad_input_error(path + ": the faces cannot be joined into an oriented manifold "
                          "surface, even after splitting non-manifold vertices");
}

// Whether a polygon, projected onto the plane of its Newell normal, touches or crosses
// itself: two edges that are not consecutive meet, or two consecutive ones overlap.
// CGAL's triangulate_face() can report success on such a polygon and leave a face loop
// that never closes (an endless loop found by fuzz/fuzz_mesh_reader, a pentagon with a
// vertex on its own edge).  Quadratic in the corners: polygons above 2,000 corners are
// left to the validity check after the triangulation.
template <typename Point>
bool polygon_folds_onto_itself(const std::vector<Point>& corners)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel K;
  const std::size_t k = corners.size();
  if(k < 4 || k > 2000)
    return false;
  double normal[3] = {0, 0, 0};
  for(std::size_t i = 0; i < k; ++i)
  {
    const Point& a = corners[i];
    const Point& b = corners[(i + 1) % k];
    normal[0] += (CGAL::to_double(a.y()) - CGAL::to_double(b.y())) * (CGAL::to_double(a.z()) + CGAL::to_double(b.z()));
    normal[1] += (CGAL::to_double(a.z()) - CGAL::to_double(b.z())) * (CGAL::to_double(a.x()) + CGAL::to_double(b.x()));
    normal[2] += (CGAL::to_double(a.x()) - CGAL::to_double(b.x())) * (CGAL::to_double(a.y()) + CGAL::to_double(b.y()));
  }
  const int drop = std::fabs(normal[0]) >= std::fabs(normal[1]) && std::fabs(normal[0]) >= std::fabs(normal[2]) ? 0
                 : std::fabs(normal[1]) >= std::fabs(normal[2]) ? 1 : 2;
  std::vector<typename K::Point_2> q;
  for(const Point& c : corners)
    q.emplace_back(drop == 0 ? c.y() : c.x(), drop == 2 ? c.y() : c.z());
  for(std::size_t i = 0; i < k; ++i)
  {
    const typename K::Segment_2 e(q[i], q[(i + 1) % k]);
    // consecutive edges overlap where the next corner goes back along this edge
    const typename K::Point_2& next = q[(i + 2) % k];
    if(CGAL::collinear(q[i], q[(i + 1) % k], next) && !CGAL::collinear_are_strictly_ordered_along_line(q[i], q[(i + 1) % k], next))
      return true;
    for(std::size_t j = i + 2; j < k; ++j)
      if((j + 1) % k != i && CGAL::do_intersect(e, typename K::Segment_2(q[j], q[(j + 1) % k])))
        return true;
  }
  return false;
}

template <typename TriangleMesh, typename Lookup>
void triangulate_polygons(const std::string& path, TriangleMesh& tm, const Lookup& file_vertex,
                          std::vector<std::string>& warnings)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  std::vector<face_descriptor> polygons;
  for(face_descriptor f : faces(tm))
    if(CGAL::halfedges_around_face(halfedge(f, tm), tm).size() != 3)
      polygons.push_back(f);
  const std::size_t faces_before = static_cast<std::size_t>(num_faces(tm));
  for(face_descriptor f : polygons)
  {
    std::string corners;
    std::vector<typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type> points;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
    {
      corners += (corners.empty() ? "" : " ") + std::to_string(file_vertex(get(CGAL::vertex_point, tm, v)));
      points.push_back(get(CGAL::vertex_point, tm, v));
    }
    if(polygon_folds_onto_itself(points))
      throw Bad_input_error(path + ": the polygon of file vertices " + corners + " cannot be "
                            "triangulated (it touches or crosses itself)");
    if(!CGAL::Polygon_mesh_processing::triangulate_face(f, tm))
      throw Bad_input_error(path + ": the polygon of file vertices " + corners + " cannot be "
                            "triangulated (its vertices are collinear or it folds onto itself)");
  }
  // the net under polygon_folds_onto_itself(): a face loop that does not close, or a
  // face left that is no triangle (is_valid_polygon_mesh() walks the loops with a bound)
  if(!polygons.empty() && (!CGAL::is_valid_polygon_mesh(tm) || !CGAL::is_triangle_mesh(tm)))
    throw Bad_input_error(path + ": the polygons cannot be triangulated into a valid mesh "
                          "(one touches or crosses itself)");
  if(!polygons.empty())
    warnings.push_back(path + ": " + count_of(polygons.size(), "polygon") + " triangulated ("
                       + count_of(static_cast<std::size_t>(num_faces(tm)) - faces_before, "triangle")
                       + " added)");
}

template <typename TriangleMesh>
std::size_t count_degenerate_faces(const TriangleMesh& tm)
{
  std::size_t n = 0;
  for(auto f : faces(tm))
    if(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, tm))
      ++n;
  return n;
}

template <typename TriangleMesh>
void remove_degenerate_triangles(const std::string& path, TriangleMesh& tm,
                                 std::vector<std::string>& warnings)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const std::size_t degenerate = count_degenerate_faces(tm);
  if(degenerate > 0)
  {
    if(degenerate == static_cast<std::size_t>(num_faces(tm)))
      throw Bad_input_error(path + ": every face is degenerate (zero area): "
                            + count_of(degenerate, "face"));
    // remove_degenerate_faces() asserts a valid mesh: a triangulation of polygons with
    // coordinates far apart can leave none (found by fuzz/fuzz_mesh_reader, a COFF file
    // with bytes 0xff in a coordinate), and a failed CGAL check is bad input here
    if(!CGAL::is_valid_polygon_mesh(tm))
      throw Bad_input_error(path + ": the faces do not make a valid mesh once triangulated ("
                            + count_of(degenerate, "degenerate (zero area) face") + ")");
    const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
    bool ok = false;
    try
    {
      ok = PMP::remove_degenerate_faces(tm);
    }
    catch(const CGAL::Failure_exception& e)
    {
      throw Bad_input_error(path + ": " + count_of(degenerate, "degenerate (zero area) face")
                            + " that cannot be removed (" + e.message() + ")");
    }
    const std::size_t left = count_degenerate_faces(tm);
    if(!ok || left > 0)
      throw Bad_input_error(path + ": " + count_of(degenerate, "degenerate (zero area) face")
                            + ", of which " + std::to_string(left) + " could not be removed");
    const std::size_t lost = nv - static_cast<std::size_t>(num_vertices(tm));
    warnings.push_back(path + ": removed " + count_of(degenerate, "degenerate (zero area) triangle")
                       + (lost > 0 ? " and " + count_of(lost, "vertex") + " on them" : std::string()));
  }
  const std::size_t isolated = PMP::remove_isolated_vertices(tm);
  if(isolated > 0)
    warnings.push_back(path + ": removed " + count_of(isolated, "vertex") + " used by no face");
}

// Surface_mesh marks removed elements; compact it so that vertex indices run from 0.
template <typename Mesh>
auto collect_garbage_if_any(Mesh& m, int) -> decltype(m.collect_garbage(), void())
{
  m.collect_garbage();
}
template <typename Mesh>
void collect_garbage_if_any(Mesh&, long) {}

template <typename TriangleMesh>
void check_final_mesh(const std::string& path, const TriangleMesh& tm)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  if(num_faces(tm) == 0)
    throw Bad_input_error(path + ": no faces left after the repairs");
  if(!CGAL::is_valid_polygon_mesh(tm) || !CGAL::is_triangle_mesh(tm))
    throw Bad_input_error(path + ": the repairs did not give a valid triangle mesh");
  std::vector<halfedge_descriptor> non_manifold; // one halfedge per umbrella of such vertices
  CGAL::Polygon_mesh_processing::non_manifold_vertices(tm, std::back_inserter(non_manifold));
  std::set<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> pinched;
  for(halfedge_descriptor h : non_manifold)
    pinched.insert(target(h, tm));
  if(!pinched.empty())
    throw Bad_input_error(path + ": " + count_of(pinched.size(), "non-manifold vertex")
                          + " left after the repairs");
}


// ---- The fast path: inputs that need no repair ---------------------------------------
//
// Most inputs are clean: no duplicate point, no degenerate or duplicate face, a manifold
// and consistently oriented triangle mesh.  For them every repair step above changes
// nothing, so the mesh they give is polygon_soup_to_polygon_mesh() of the file's soup
// and the file order is the mesh order.  is_clean_triangle_soup() recognizes them in
// linear time (a hash table for the points, counting sort of the corners by vertex),
// and read_input_mesh() then skips the repairs, whose sorting, maps and sets dominated
// the load.  Anything else takes the repair path, unchanged.

// the white space of std::isspace() in the C locale
inline bool is_blank_char(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Reads a text OFF file of triangles in the plain layout CGAL writes: the line "OFF", a
// line with the three counts, then one vertex (three finite numbers) or triangle ("3 i j
// k") per line, with blank lines and '#' comments where CGAL's reader skips them.  Values
// are parsed with std::from_chars, correctly rounded like the sscanf() of CGAL's reader,
// so the points are the same.  Returns false, leaving the decision to CGAL's reader (and
// its messages to diagnose_text_off()), on anything else: other headers, other counts of
// values, signs '+', numbers out of range, polygons, colors, a truncated file.  The file
// goes through a Line_reader: no copy of it in memory.
template <typename Point, typename Index>
bool read_plain_off_triangles(const std::string& path, std::vector<Point>& points,
                              std::vector<std::array<Index, 3> >& triangles)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if(!in)
    return false;
  Line_reader reader(in);
  const char* first = nullptr;
  const char* last = nullptr;
  auto skip_blanks = [](const char* s, const char* e) {
    while(s < e && is_blank_char(*s)) ++s;
    return s;
  };
  auto trim = [&]() {
    first = skip_blanks(first, last);
    while(last > first && is_blank_char(last[-1])) --last;
  };
  // the header: "OFF" alone on the first line, the counts alone on the second
  if(!reader.next(first, last))
    return false;
  trim();
  if(last - first != 3 || std::memcmp(first, "OFF", 3) != 0 || !reader.next(first, last))
    return false;
  unsigned long long counts[3] = {0, 0, 0};
  for(unsigned long long& c : counts)
  {
    first = skip_blanks(first, last);
    const std::from_chars_result r = std::from_chars(first, last, c);
    if(r.ec != std::errc() || (r.ptr != last && !is_blank_char(*r.ptr)))
      return false;
    first = r.ptr;
  }
  if(skip_blanks(first, last) != last || counts[0] > 0x7fffffffull || counts[1] > 0x7fffffffull
     || counts[0] > std::numeric_limits<Index>::max())
    return false; // CGAL reads the counts as int
  const std::size_t nv = static_cast<std::size_t>(counts[0]), nf = static_cast<std::size_t>(counts[1]);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if(ec || 5.0 * double(nv) + 2.0 * double(nf) > double(size))
    return false;
  // the line of the next element: blank lines and '#' lines skipped (CGAL's
  // skip_comment_OFF()), its comment cut
  auto next_element = [&]() {
    do
    {
      if(!reader.next(first, last))
        return false;
      first = skip_blanks(first, last);
    }
    while(first == last || *first == '#');
    const void* hash = std::memchr(first, '#', static_cast<std::size_t>(last - first));
    if(hash != nullptr)
      last = static_cast<const char*>(hash);
    return true;
  };
  points.clear();
  points.reserve(nv);
  triangles.clear();
  triangles.reserve(nf);
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(!next_element())
      return false;
    double x[3];
    for(double& c : x)
    {
      first = skip_blanks(first, last);
      const std::from_chars_result r = std::from_chars(first, last, c, std::chars_format::general);
      if(r.ec != std::errc() || !std::isfinite(c) || (r.ptr != last && !is_blank_char(*r.ptr)))
        return false;
      first = r.ptr;
    }
    if(skip_blanks(first, last) != last)
      return false;
    points.emplace_back(x[0], x[1], x[2]);
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    if(!next_element())
      return false;
    unsigned long long k[4];
    for(unsigned long long& c : k)
    {
      first = skip_blanks(first, last);
      const std::from_chars_result r = std::from_chars(first, last, c);
      if(r.ec != std::errc() || (r.ptr != last && !is_blank_char(*r.ptr)))
        return false;
      first = r.ptr;
    }
    if(skip_blanks(first, last) != last || k[0] != 3 || k[1] >= nv || k[2] >= nv || k[3] >= nv)
      return false;
    triangles.push_back({{static_cast<Index>(k[1]), static_cast<Index>(k[2]), static_cast<Index>(k[3])}});
  }
  return !reader.bad();
}

// true if the points are pairwise distinct (as Less_xyz_3 compares them: 0 equals -0)
template <typename Point>
bool has_distinct_points(const std::vector<Point>& points)
{
  auto bits = [](double x) {
    if(x == 0.0)
      x = 0.0; // -0 hashes as 0
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  std::size_t size = 16;
  while(size < 2 * points.size())
    size *= 2;
  std::vector<std::uint32_t> table(size, 0); // point index + 1, 0: empty
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& q = points[i];
    std::uint64_t hash = bits(q.x()) * 0x9E3779B97F4A7C15ull;
    hash = (hash ^ (hash >> 29) ^ bits(q.y())) * 0xBF58476D1CE4E5B9ull;
    hash = (hash ^ (hash >> 32) ^ bits(q.z())) * 0x94D049BB133111EBull;
    hash ^= hash >> 31;
    for(std::size_t slot = static_cast<std::size_t>(hash) & (size - 1);; slot = (slot + 1) & (size - 1))
    {
      if(table[slot] == 0)
      {
        table[slot] = static_cast<std::uint32_t>(i + 1);
        break;
      }
      const Point& o = points[table[slot] - 1];
      if(o.x() == q.x() && o.y() == q.y() && o.z() == q.z())
        return false;
    }
  }
  return true;
}

// true if the soup is a non-empty set of triangles that every repair step of
// read_input_mesh() leaves as it is: distinct points, each used by a triangle; three
// distinct corners per triangle, none of zero area (collinear, exactly); no two
// triangles on the same three points; each directed edge in at most one triangle (so
// the orientations agree and no edge has more than two triangles); and the triangles
// around each vertex form a single fan or umbrella (manifold).  Linear time but for the
// sort of the few corners of each vertex.
template <typename Point, typename PolygonRange>
bool is_clean_triangle_soup(const std::vector<Point>& points, const PolygonRange& polygons)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  const std::size_t nv = points.size(), nf = polygons.size();
  if(nf == 0 || nv == 0 || nf > 0x3fffffffull)
    return false;
  std::vector<std::uint32_t> offset(nv + 1, 0); // corners of vertex v: [offset[v], offset[v+1])
  const typename Kernel::Collinear_3 collinear = Kernel().collinear_3_object();
  for(const auto& t : polygons)
  {
    if(t.size() != 3)
      return false;
    const std::size_t a = t[0], b = t[1], c = t[2];
    if(a >= nv || b >= nv || c >= nv || a == b || b == c || c == a
       || collinear(points[a], points[b], points[c]))
      return false;
    ++offset[a + 1];
    ++offset[b + 1];
    ++offset[c + 1];
  }
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(offset[v + 1] == 0)
      return false; // a point used by no face
    offset[v + 1] += offset[v];
  }
  if(!has_distinct_points(points))
    return false;
  // the corners of each vertex, as 3 f + k for corner k of triangle f
  std::vector<std::uint32_t> corners(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t k = 0; k < 3; ++k)
      corners[offset[polygons[f][k]]++] = static_cast<std::uint32_t>(3 * f + k);
  for(std::size_t v = nv; v > 0; --v) // offset[v] moved to the end of v's corners: back
    offset[v] = offset[v - 1];
  offset[0] = 0;
  // around each vertex v: the previous and the next vertex of each of its triangles
  struct Corner { std::uint32_t prev, next; };
  std::vector<Corner> by_next, by_prev;
  for(std::size_t v = 0; v < nv; ++v)
  {
    by_next.clear();
    for(std::uint32_t i = offset[v]; i < offset[v + 1]; ++i)
    {
      const auto& t = polygons[corners[i] / 3];
      const std::uint32_t k = corners[i] % 3;
      by_next.push_back(Corner{static_cast<std::uint32_t>(t[(k + 2) % 3]), static_cast<std::uint32_t>(t[(k + 1) % 3])});
    }
    const std::size_t d = by_next.size();
    const Corner* const c = by_next.data();
    const Corner* const c_end = c + d;
    std::sort(by_next.begin(), by_next.end(), [](const Corner& x, const Corner& y) { return x.next < y.next; });
    for(std::size_t i = 1; i < d; ++i)
      if(c[i].next == c[i - 1].next)
        return false; // the edge v -> next in two triangles
    by_prev.assign(c, c_end);
    std::sort(by_prev.begin(), by_prev.end(), [](const Corner& x, const Corner& y) { return x.prev < y.prev; });
    // the corner after x around v: the triangle on the other side of the edge (v, x.next)
    auto successor = [&](const Corner& x) -> const Corner* {
      const auto it = std::lower_bound(by_prev.begin(), by_prev.end(), x.next,
                                       [](const Corner& y, std::uint32_t n) { return y.prev < n; });
      return it != by_prev.end() && it->prev == x.next ? &*it : nullptr;
    };
    auto has_predecessor = [&](const Corner& x) {
      const Corner* it = std::lower_bound(c, c_end, x.prev,
                                          [](const Corner& y, std::uint32_t p) { return y.next < p; });
      return it != c_end && it->next == x.prev;
    };
    const Corner* start = by_prev.data();
    for(const Corner& x : by_prev)
    {
      const Corner* s = successor(x);
      if(s != nullptr && s->next == x.prev)
        return false; // the same triangle twice, in opposite orientations
      if(!has_predecessor(x))
        start = &x; // the first triangle of a fan
    }
    std::size_t visited = 1;
    for(const Corner* x = successor(*start); x != nullptr && x != start && visited <= d; x = successor(*x))
      ++visited;
    if(visited != d)
      return false; // several fans or umbrellas: a non-manifold vertex
  }
  return true;
}

// CGAL::Euler::add_face() for a triangle, the same operations in the same order (so the
// same mesh, down to the halfedge indices and the halfedge of each vertex), without the
// three vectors it allocates on each call.  Returns false where add_face() returns the
// null face.
template <typename Graph>
bool add_triangle(const std::array<typename boost::graph_traits<Graph>::vertex_descriptor, 3>& vertices,
                  Graph& g)
{
  typedef typename boost::graph_traits<Graph>::vertex_descriptor   vertex_descriptor;
  typedef typename boost::graph_traits<Graph>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<Graph>::face_descriptor     face_descriptor;
  typedef typename boost::graph_traits<Graph>::edge_descriptor     edge_descriptor;
  const unsigned int n = 3;
  if(vertices[0] == vertices[1] || vertices[1] == vertices[2] || vertices[2] == vertices[0])
    return false;
  std::array<halfedge_descriptor, 3> halfedges;
  std::array<bool, 3> is_new;
  for(unsigned int i = 0, ii = 1; i < n; ++i, ++ii, ii %= n)
  {
    if(!CGAL::internal::is_isolated(vertices[i], g) && !is_border(vertices[i], g))
      return false;
    std::pair<halfedge_descriptor, bool> he = halfedge(vertices[i], vertices[ii], g);
    halfedges[i] = he.first;
    is_new[i] = !(he.second);
    if(!is_new[i] && !is_border(halfedges[i], g))
      return false;
  }
  halfedge_descriptor inner_next, inner_prev, outer_next, outer_prev, border_next, border_prev,
                      patch_start, patch_end;
  typedef std::pair<halfedge_descriptor, halfedge_descriptor> NextCacheEntry;
  std::array<NextCacheEntry, 18> next_cache; // at most 3 n (relinks) + 3 n (links) entries
  std::size_t cached = 0;
  // re-link patches if necessary
  for(unsigned int i = 0, ii = 1; i < n; ++i, ++ii, ii %= n)
  {
    if(!is_new[i] && !is_new[ii])
    {
      inner_prev = halfedges[i];
      inner_next = halfedges[ii];
      if(next(inner_prev, g) != inner_next)
      {
        outer_prev = opposite(inner_next, g);
        outer_next = opposite(inner_prev, g);
        border_prev = outer_prev;
        do
          border_prev = opposite(next(border_prev, g), g);
        while(!is_border(border_prev, g) || border_prev == inner_prev);
        border_next = next(border_prev, g);
        if(border_next == inner_next)
          return false;
        patch_start = next(inner_prev, g);
        patch_end = prev(inner_next, g);
        next_cache[cached++] = NextCacheEntry(border_prev, patch_start);
        next_cache[cached++] = NextCacheEntry(patch_end, border_next);
        next_cache[cached++] = NextCacheEntry(inner_prev, inner_next);
      }
    }
  }
  // create missing edges
  for(unsigned int i = 0, ii = 1; i < n; ++i, ++ii, ii %= n)
    if(is_new[i])
    {
      edge_descriptor ne = CGAL::Euler::add_edge(vertices[i], vertices[ii], g);
      halfedges[i] = halfedge(ne, g);
      set_face(opposite(halfedges[i], g), boost::graph_traits<Graph>::null_face(), g);
    }
  // create the face
  face_descriptor f = add_face(g);
  set_halfedge(f, halfedges[n - 1], g);
  // setup halfedges
  for(unsigned int i = 0, ii = 1; i < n; ++i, ++ii, ii %= n)
  {
    vertex_descriptor v = vertices[ii];
    inner_prev = halfedges[i];
    inner_next = halfedges[ii];
    unsigned int id = 0;
    if(is_new[i]) id |= 1;
    if(is_new[ii]) id |= 2;
    if(id)
    {
      outer_prev = opposite(inner_next, g);
      outer_next = opposite(inner_prev, g);
      switch(id)
      {
      case 1: // prev is new, next is old
        border_prev = prev(inner_next, g);
        next_cache[cached++] = NextCacheEntry(border_prev, outer_next);
        set_halfedge(v, border_prev, g);
        break;
      case 2: // next is new, prev is old
        border_next = next(inner_prev, g);
        next_cache[cached++] = NextCacheEntry(outer_prev, border_next);
        set_halfedge(v, outer_prev, g);
        break;
      case 3: // both are new
        {
          halfedge_descriptor hv = halfedge(v, g);
          if(hv != boost::graph_traits<Graph>::null_halfedge() && !is_border(hv, g))
          {
            for(halfedge_descriptor h_around_v : halfedges_around_target(hv, g))
              if(is_border(h_around_v, g))
              {
                hv = h_around_v;
                break;
              }
            if(!is_border(hv, g))
              hv = boost::graph_traits<Graph>::null_halfedge();
          }
          if(hv == boost::graph_traits<Graph>::null_halfedge())
          {
            set_halfedge(v, outer_prev, g);
            next_cache[cached++] = NextCacheEntry(outer_prev, outer_next);
          }
          else
          {
            border_prev = hv;
            border_next = next(border_prev, g);
            next_cache[cached++] = NextCacheEntry(border_prev, outer_next);
            next_cache[cached++] = NextCacheEntry(outer_prev, border_next);
          }
          break;
        }
      }
      // set inner link
      next_cache[cached++] = NextCacheEntry(inner_prev, inner_next);
    }
    set_face(halfedges[i], f, g);
  }
  for(std::size_t k = 0; k < cached; ++k)
    set_next(next_cache[k].first, next_cache[k].second, g);
  for(unsigned int i = 0; i < n; ++i)
    CGAL::internal::adjust_incoming_halfedge(vertices[i], g);
  return true;
}

// Builds `tm` from a clean soup (is_clean_triangle_soup()) as the repair path would (the
// repairs leave such a soup unchanged): polygon_soup_to_polygon_mesh(), whose loop of
// add_vertex() and Euler::add_face() this is, with add_triangle().  The file order is the
// mesh order.
template <typename TriangleMesh, typename Point, typename PolygonRange>
void build_clean_mesh(const std::vector<Point>& points, const PolygonRange& polygons,
                      TriangleMesh& tm, Input_vertex_origin* origin)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertices_size_type vertices_size_type;
  typedef typename boost::graph_traits<TriangleMesh>::edges_size_type edges_size_type;
  typedef typename boost::graph_traits<TriangleMesh>::faces_size_type faces_size_type;
  CGAL::clear(tm);
  reserve(tm, static_cast<vertices_size_type>(points.size()), static_cast<edges_size_type>(2 * polygons.size()),
          static_cast<faces_size_type>(polygons.size()));
  const auto vpm = get(CGAL::vertex_point, tm);
  std::vector<vertex_descriptor> vertex_of(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    vertex_of[i] = add_vertex(tm);
    put(vpm, vertex_of[i], points[i]);
  }
  for(const auto& t : polygons)
  {
    const bool added = add_triangle<TriangleMesh>({{vertex_of[t[0]], vertex_of[t[1]], vertex_of[t[2]]}}, tm);
    CGAL_assertion(added); // the soup is clean
    CGAL_USE(added);
  }
  if(origin != nullptr)
  {
    origin->number_of_file_vertices = points.size();
    origin->file_vertex.resize(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      origin->file_vertex[i] = i;
  }
}

// the fast path handles points of double coordinates (hashing their bits)
template <typename Point>
struct Has_double_coordinates
  : std::is_same<typename CGAL::Kernel_traits<Point>::Kernel::FT, double> {};

} // namespace internal

template <typename TriangleMesh>
void read_input_mesh(const std::string& path,
                     TriangleMesh& tm,
                     std::vector<std::string>& warnings,
                     Input_vertex_origin* origin)
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;

  { // missing, a directory, not readable
    std::ifstream probe;
    internal::open_input_file(path, "mesh file", probe);
  }
  const std::string ext = internal::lower_case_extension(path);
  if(internal::mesh_format_name(ext).empty())
    throw Bad_input_error(path + ": unknown mesh file extension '" + ext
                          + "' (supported: .off .obj .ply .stl .ts .mesh)");

  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  bool plain_off = false;
  if constexpr(internal::Has_double_coordinates<Point>::value)
  {
    if(ext == "off")
    { // a plain text OFF file of a clean mesh: read, checked and built in linear time
      internal::check_off_header_against_file_size(path);
      std::vector<std::array<std::uint32_t, 3> > triangles;
      plain_off = internal::read_plain_off_triangles(path, points, triangles);
      if(plain_off && internal::is_clean_triangle_soup(points, triangles))
      {
        internal::build_clean_mesh(points, triangles, tm, origin);
        return;
      }
      points.clear();
    }
  }
  if(ext == "mesh") // checked with the lines of its problems
    read_medit_mesh(path, points, polygons, warnings);
  else
    internal::read_soup(path, ext, points, polygons, plain_off);
  internal::check_soup(path, ext, points, polygons);
  if constexpr(internal::Has_double_coordinates<Point>::value)
  {
    if(internal::is_clean_triangle_soup(points, polygons))
    { // any format: a clean soup needs no repair
      internal::build_clean_mesh(points, polygons, tm, origin);
      return;
    }
  }
  const std::size_t file_vertices = points.size(), file_polygons = polygons.size();
  const std::vector<Point> file_points = points;
  const internal::File_vertex_lookup<Point> file_vertex(file_points);

  const std::size_t first_warning = warnings.size();
  internal::repair_soup(path, points, polygons, warnings);
  if(polygons.empty())
    throw Bad_input_error(path + ": no faces (the file has " + internal::count_of(file_vertices, "vertex")
                          + " and " + internal::count_of(file_polygons, "polygon")
                          + (file_polygons > 0 ? ", none with 3 distinct vertices)" : ")"));
  internal::orient_soup(path, points, polygons, file_vertex, warnings);

  CGAL::clear(tm);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tm);
  internal::triangulate_polygons(path, tm, file_vertex, warnings);
  internal::remove_degenerate_triangles(path, tm, warnings);
  internal::collect_garbage_if_any(tm, 0);
  internal::check_final_mesh(path, tm);

  if(warnings.size() > first_warning)
    warnings.push_back(path + ": the file has " + internal::count_of(file_vertices, "vertex") + " and "
                       + internal::count_of(file_polygons, "polygon") + "; the repaired mesh has "
                       + internal::count_of(static_cast<std::size_t>(num_vertices(tm)), "vertex")
                       + " and " + internal::count_of(static_cast<std::size_t>(num_faces(tm)), "triangle"));
  if(origin != nullptr)
  {
    const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
    origin->number_of_file_vertices = file_vertices;
    origin->file_vertex.assign(static_cast<std::size_t>(num_vertices(tm)), 0);
    for(auto v : vertices(tm))
      origin->file_vertex[static_cast<std::size_t>(get(vimap, v))] = file_vertex(get(CGAL::vertex_point, tm, v));
  }
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_INPUT_MESH_H
