// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_METRIC_FILE_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_METRIC_FILE_H

#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/StdVector>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// One metric tensor per vertex, in vertex order: the same type as
/// `Per_vertex_metric_field<TriangleMesh>::%Tensor_vector`.
typedef std::vector<Eigen::Matrix3d, Eigen::aligned_allocator<Eigen::Matrix3d> > Metric_tensor_vector;

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// A tensor is accepted as positive definite in a plane when its smaller eigenvalue
/// in that plane exceeds this fraction of the larger one (the format of the user manual, \ref aprSubsecMetricFile).
constexpr double metric_positivity_tolerance = 1e-12;

namespace internal {

// Splits `line` at spaces, tabs, carriage returns (CRLF files) and `extra` (if not 0).
inline std::vector<std::string> split_tokens(const std::string& line, char extra = 0)
{
  std::vector<std::string> tokens;
  std::string current;
  for(char c : line)
  {
    if(c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || (extra != 0 && c == extra))
    {
      if(!current.empty())
        tokens.push_back(current);
      current.clear();
    }
    else
      current += c;
  }
  if(!current.empty())
    tokens.push_back(current);
  return tokens;
}

// true for a line that is empty, blank, or whose first non-blank character is '#'
inline bool is_blank_or_comment(const std::string& line)
{
  const std::size_t first = line.find_first_not_of(" \t\r\v\f");
  return first == std::string::npos || line[first] == '#';
}

// Parses a whole token as a finite decimal or scientific number.  std::from_chars is
// locale-independent and rejects hexadecimal, but accepts "nan"/"inf" (rejected below)
// and not a leading '+' (skipped).  It reports overflow and underflow alike as out of
// range; strtod then tells them apart: overflow gives HUGE_VAL (rejected), underflow a
// finite value (kept: 1e-400 is a valid way to write 0).
inline bool parse_finite_number(const std::string& token, double& value)
{
  const char* begin = token.data();
  const char* end = begin + token.size();
  if(begin != end && *begin == '+' && end - begin > 1 && begin[1] != '-' && begin[1] != '+')
    ++begin;
  double v = 0.0;
  const std::from_chars_result r = std::from_chars(begin, end, v, std::chars_format::general);
  if(r.ptr != end)
    return false;
  if(r.ec == std::errc::result_out_of_range)
    v = std::strtod(std::string(begin, end).c_str(), nullptr);
  else if(r.ec != std::errc())
    return false;
  if(!std::isfinite(v))
    return false;
  value = v;
  return true;
}

// Eigenvalues (min, max) of the symmetric 2x2 matrix [a b; b c].  The direct formula
// has an absolute error of a few ulps of max(|a|,|b|,|c|), far below the 1e-12 relative
// tolerance applied to the result, so no stabler variant is needed.
inline std::pair<double, double> symmetric_2x2_eigenvalues(double a, double b, double c)
{
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  return std::make_pair(mean - radius, mean + radius);
}

// true if the eigenvalues (lmin, lmax) of the restriction of a tensor M to a plane
// describe a positive definite operator within `metric_positivity_tolerance`: lmin must
// exceed the tolerance times lmax, and lmax the tolerance times the size of M (its
// Frobenius norm `scale`, within sqrt(3) of its largest eigenvalue), so that a tangent
// part made of rounding errors only (M = n n^T computed in doubles) is rejected too.
inline bool is_positive_definite_2(const std::pair<double, double>& l, double scale)
{
  return l.second > metric_positivity_tolerance * scale
         && l.first > metric_positivity_tolerance * l.second;
}

// Eigenvalues of P M P restricted to the plane orthogonal to the unit vector n
// (P = I - n n^T): those of the 2x2 matrix B^T M B for an orthonormal basis B of the plane.
inline std::pair<double, double> tangent_plane_eigenvalues(const Eigen::Matrix3d& M,
                                                           const Eigen::Vector3d& n)
{
  const Eigen::Vector3d t1 = n.unitOrthogonal();
  const Eigen::Vector3d t2 = n.cross(t1);
  const Eigen::Matrix3d S = 0.5 * (M + M.transpose());
  return symmetric_2x2_eigenvalues(t1.dot(S * t1), t1.dot(S * t2), t2.dot(S * t2));
}

inline std::string format_number(double x)
{
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

inline std::string format_eigenvalues(const std::pair<double, double>& l)
{
  return format_number(l.first) + " and " + format_number(l.second);
}

inline std::string planar_not_definite_message(const std::pair<double, double>& l)
{
  return "tensor is not positive definite in the plane (eigenvalues of its 2x2 block: "
         + format_eigenvalues(l) + "; the smaller must exceed 1e-12 times the larger)";
}

// m00 m01 m02 m11 m12 m22 (surfaces) or m00 m01 m11 (planar, lifted null along z)
inline Eigen::Matrix3d tensor_from_values(const double* v, bool planar)
{
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  if(planar)
  {
    M(0,0) = v[0]; M(0,1) = M(1,0) = v[1]; M(1,1) = v[2];
  }
  else
  {
    M(0,0) = v[0]; M(0,1) = M(1,0) = v[1]; M(0,2) = M(2,0) = v[2];
    M(1,1) = v[3]; M(1,2) = M(2,1) = v[4]; M(2,2) = v[5];
  }
  return M;
}

inline std::string value_names(bool planar)
{
  return planar ? "m00 m01 m11" : "m00 m01 m02 m11 m12 m22";
}

inline Eigen::Matrix3d checked_tensor(const double* values, bool planar,
                                      const std::string& file, std::size_t line);

// Parses the values of one tensor line; throws with `file` and `line` on a bad line.
inline Eigen::Matrix3d parse_tensor_line(const std::vector<std::string>& tokens, bool planar,
                                         const std::string& file, std::size_t line)
{
  const std::size_t expected = planar ? 3 : 6;
  if(tokens.size() != expected)
    throw Bad_input_error(file, line, "the line has " + std::to_string(tokens.size())
                          + " values, expected " + std::to_string(expected) + " ("
                          + value_names(planar) + (planar ? ", planar domain)" : ", surface)"));
  double values[6] = {0, 0, 0, 0, 0, 0};
  for(std::size_t i = 0; i < expected; ++i)
    if(!parse_finite_number(tokens[i], values[i]))
      throw Bad_input_error(file, line, "value is not a finite number: '" + tokens[i]
                            + "' (value " + std::to_string(i + 1) + " of "
                            + std::to_string(expected) + ")");
  return checked_tensor(values, planar, file, line);
}

// The tensor of the values of a line; a planar one must be positive definite.
inline Eigen::Matrix3d checked_tensor(const double* values, bool planar,
                                      const std::string& file, std::size_t line)
{
  const Eigen::Matrix3d M = tensor_from_values(values, planar);
  if(planar)
  {
    const std::pair<double, double> l = symmetric_2x2_eigenvalues(M(0,0), M(0,1), M(1,1));
    if(!is_positive_definite_2(l, M.norm()))
      throw Bad_input_error(file, line, planar_not_definite_message(l));
  }
  return M;
}

// Opens `path` for reading or throws naming the file and why (missing, a directory,
// a device, no permission).
inline void open_input_file(const std::string& path, const std::string& kind, std::ifstream& in)
{
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if(!std::filesystem::exists(st))
    throw Bad_input_error(path + ": cannot open the " + kind + ": no such file");
  if(std::filesystem::is_directory(st))
    throw Bad_input_error(path + ": cannot open the " + kind + ": it is a directory");
  if(!std::filesystem::is_regular_file(st)) // a pipe or a device (/dev/zero) could block
    throw Bad_input_error(path + ": cannot open the " + kind + ": not a regular file");
  in.open(path, std::ios::in | std::ios::binary);
  if(!in)
    throw Bad_input_error(path + ": cannot open the " + kind + " (" + std::strerror(errno) + ")");
}

inline void throw_count_mismatch(const std::string& file, std::size_t line,
                                 std::size_t found, std::size_t expected, bool extra,
                                 const std::string& noun = "tensor")
{
  std::string what = "the file has " + std::to_string(found) + " " + noun + " line"
                     + (found == 1 ? "" : "s") + " but the mesh has "
                     + std::to_string(expected) + " vertices (one " + noun + " line per vertex is expected)";
  what += extra ? "; this is the first extra " + noun + " line" : std::string("; the file ends here");
  if(line == 0)
    throw Bad_input_error(file + ": " + what);
  throw Bad_input_error(file, line, what);
}

// The values of a tensor line [first, last) when it is plainly written: exactly
// `expected` numbers that std::from_chars reads whole, finite and in range (no '+' sign,
// no underflow).  Returns false otherwise, and parse_tensor_line() then decides, with
// its messages; both give the same values where both accept a line.
inline bool parse_plain_tensor_line(const char* first, const char* last, std::size_t expected,
                                    double* values)
{
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  std::size_t count = 0;
  for(;;)
  {
    while(first < last && blank(*first))
      ++first;
    if(first == last)
      return count == expected;
    if(count == expected)
      return false;
    const std::from_chars_result r = std::from_chars(first, last, values[count], std::chars_format::general);
    if(r.ec != std::errc() || !std::isfinite(values[count]) || (r.ptr != last && !blank(*r.ptr)))
      return false;
    first = r.ptr;
    ++count;
  }
}

// Cuts a stream into the lines of std::getline() (each ends at a '\n'; a last one
// without it counts if it is not empty) through one buffer that is reused, so that a
// large file costs no more memory than its longest line, and no copy of the lines.
class Line_reader
{
public:
  explicit Line_reader(std::istream& in, std::size_t buffer_size = std::size_t(1) << 20)
    : m_in(in), m_buffer(new char[buffer_size]), m_size(buffer_size)
  {}

  // the next line [first, last), without its '\n'; false at the end of the stream
  bool next(const char*& first, const char*& last)
  {
    for(;;)
    {
      char* const begin = m_buffer.get() + m_begin;
      const void* nl = std::memchr(begin, '\n', m_end - m_begin);
      if(nl != nullptr)
      {
        first = begin;
        last = static_cast<const char*>(nl);
        m_begin = static_cast<std::size_t>(last - m_buffer.get()) + 1;
        return true;
      }
      if(m_eof)
      {
        if(m_begin == m_end)
          return false;
        first = begin;
        last = m_buffer.get() + m_end;
        m_begin = m_end;
        return true;
      }
      // keep the partial line, at the front of a buffer large enough for it
      if(m_begin == 0 && m_end == m_size)
      {
        std::unique_ptr<char[]> larger(new char[2 * m_size]);
        std::memcpy(larger.get(), m_buffer.get(), m_end);
        m_buffer = std::move(larger);
        m_size *= 2;
      }
      else if(m_begin > 0)
      {
        std::memmove(m_buffer.get(), begin, m_end - m_begin);
        m_end -= m_begin;
        m_begin = 0;
      }
      m_in.read(m_buffer.get() + m_end, static_cast<std::streamsize>(m_size - m_end));
      m_end += static_cast<std::size_t>(m_in.gcount());
      if(!m_in)
        m_eof = true;
    }
  }

  // whether reading failed for another reason than the end of the stream
  bool bad() const { return m_in.bad(); }

private:
  std::istream& m_in;
  std::unique_ptr<char[]> m_buffer;
  std::size_t m_size, m_begin = 0, m_end = 0;
  bool m_eof = false;
};

// true for a line that is empty, blank, or whose first non-blank character is '#'
inline bool is_blank_or_comment(const char* first, const char* last)
{
  while(first < last && (*first == ' ' || *first == '\t' || *first == '\r' || *first == '\v' || *first == '\f'))
    ++first;
  return first == last || *first == '#';
}

// ---- per-vertex root files (read_metric_root_file()) ----

inline std::string root_value_names(bool planar)
{
  return planar ? "q00 q01 q10 q11" : "q00 q01 q02 q10 q11 q12 q20 q21 q22";
}

// q00 q01 q10 q11 (planar, lifted null along z) or the 9 values of Q row by row
inline Eigen::Matrix3d root_from_values(const double* v, bool planar)
{
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  if(planar)
  {
    Q(0,0) = v[0]; Q(0,1) = v[1]; Q(1,0) = v[2]; Q(1,1) = v[3];
  }
  else
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 3; ++c)
        Q(r, c) = v[3 * r + c];
  return Q;
}

// The root of the values of a line; a planar one must be invertible in the plane: its
// metric Q^T Q positive definite, as a tensor line of read_metric_file() must be.
inline Eigen::Matrix3d checked_root(const double* values, bool planar,
                                    const std::string& file, std::size_t line)
{
  const Eigen::Matrix3d Q = root_from_values(values, planar);
  if(planar)
  {
    const Eigen::Matrix3d M = Q.transpose() * Q;
    const std::pair<double, double> l = symmetric_2x2_eigenvalues(M(0,0), M(0,1), M(1,1));
    if(!is_positive_definite_2(l, M.norm()))
      throw Bad_input_error(file, line, "root is singular in the plane (eigenvalues of its metric "
                            "Q^T Q: " + format_eigenvalues(l) + "; the smaller must exceed 1e-12 times "
                            "the larger)");
  }
  return Q;
}

// Parses the values of one root line; throws with `file` and `line` on a bad line.
inline Eigen::Matrix3d parse_root_line(const std::vector<std::string>& tokens, bool planar,
                                       const std::string& file, std::size_t line)
{
  const std::size_t expected = planar ? 4 : 9;
  if(tokens.size() != expected)
    throw Bad_input_error(file, line, "the line has " + std::to_string(tokens.size())
                          + " values, expected " + std::to_string(expected) + " ("
                          + root_value_names(planar) + ", the root row by row"
                          + (planar ? ", planar domain)" : ", surface)"));
  double values[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for(std::size_t i = 0; i < expected; ++i)
    if(!parse_finite_number(tokens[i], values[i]))
      throw Bad_input_error(file, line, "value is not a finite number: '" + tokens[i]
                            + "' (value " + std::to_string(i + 1) + " of "
                            + std::to_string(expected) + ")");
  return checked_root(values, planar, file, line);
}

// The loop of read_metric_file() and read_metric_root_file(): one matrix a line of
// `expected` values (at most 9), `checked` for a plainly written line, `parse` (which
// has the messages) for any other; `kind` names the file and `noun` its lines in the
// messages.
template <typename Checked, typename Parse>
Metric_tensor_vector read_per_vertex_matrices(const std::string& path, std::size_t number_of_vertices,
                                              std::size_t expected, const std::string& kind,
                                              const std::string& noun, const Checked& checked,
                                              const Parse& parse, std::vector<std::size_t>* line_numbers)
{
  std::ifstream in;
  open_input_file(path, kind, in);

  // Lines are cut in place and parsed with std::from_chars; a line that is not plainly
  // written (parse_plain_tensor_line()) goes through `parse`, which has the messages,
  // so that values and messages are those of a line-by-line reading.
  Metric_tensor_vector tensors;
  std::vector<std::size_t> lines;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if(!ec) // one matrix takes at least 2 bytes a value
    tensors.reserve(static_cast<std::size_t>((std::min)(std::uintmax_t(number_of_vertices),
                                                         size / (2 * expected) + 1)));
  if(line_numbers != nullptr)
    lines.reserve(tensors.capacity());
  Line_reader reader(in);
  const char* first = nullptr;
  const char* last = nullptr;
  double values[9];
  std::size_t line = 0;
  while(reader.next(first, last))
  {
    ++line;
    if(line == 1 && last - first >= 3 && std::memcmp(first, "\xEF\xBB\xBF", 3) == 0) // UTF-8 byte order mark
      first += 3;
    if(is_blank_or_comment(first, last))
      continue;
    if(tensors.size() == number_of_vertices)
    {
      std::size_t remaining = 0;
      while(reader.next(first, last))
        if(!is_blank_or_comment(first, last))
          ++remaining;
      throw_count_mismatch(path, line, tensors.size() + 1 + remaining, number_of_vertices, true, noun);
    }
    if(parse_plain_tensor_line(first, last, expected, values))
      tensors.push_back(checked(values, line));
    else
      tensors.push_back(parse(split_tokens(std::string(first, last)), line));
    if(line_numbers != nullptr)
      lines.push_back(line);
  }
  if(reader.bad())
    throw Bad_input_error(path, line, "read error in the " + kind);
  if(tensors.size() != number_of_vertices)
    throw_count_mismatch(path, line, tensors.size(), number_of_vertices, false, noun);
  if(line_numbers != nullptr)
    *line_numbers = std::move(lines);
  return tensors;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads a per-vertex metric file (the format of the user manual, \ref aprSubsecMetricFile): one tensor line per vertex,
/// `m00 m01 m02 m11 m12 m22` for surfaces, `m00 m01 m11` for planar domains (lifted to a
/// 3x3 tensor null along z); values separated by spaces or tabs, in decimal or
/// scientific notation; empty lines and lines starting with `#` ignored.
///
/// Planar tensors are checked here (positive definite 2x2 block).  Surface tensors only
/// need to be positive definite in the tangent plane, which needs the vertex normals:
/// pass the result and `line_numbers` to `validate_metric_tensors()`.
///
/// \param path the metric file
/// \param number_of_vertices the number of vertices of the mesh (for a repaired input,
///        of the mesh file: see `read_metric_file_for_mesh()`)
/// \param planar `true` for a planar domain (3 values per line)
/// \param line_numbers if not null, receives the 1-based line of each tensor
/// \returns the tensors in vertex order
/// \throws Bad_input_error naming the file and line: the file cannot be opened, a line
///         has the wrong number of values, a value is not a finite number (`nan`, `inf`,
///         `1e999`, `1.0abc`), the number of tensor lines differs from
///         `number_of_vertices`, or (planar) a tensor is not positive definite.
inline Metric_tensor_vector read_metric_file(const std::string& path,
                                             std::size_t number_of_vertices,
                                             bool planar,
                                             std::vector<std::size_t>* line_numbers = nullptr)
{
  return internal::read_per_vertex_matrices(path, number_of_vertices, planar ? 3 : 6, "metric file", "tensor",
    [&](const double* values, std::size_t line) { return internal::checked_tensor(values, planar, path, line); },
    [&](const std::vector<std::string>& tokens, std::size_t line)
    { return internal::parse_tensor_line(tokens, planar, path, line); },
    line_numbers);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads a per-vertex root file: one root \f$ \mathbf{Q} \f$ of the metric per vertex,
/// \f$ \mathbf{M} = \mathbf{Q}^T\mathbf{Q} \f$, such as a root designed from a stretch
/// and a rotation, \f$ \mathbf{Q} = \mathbf{S}\mathbf{R} \f$ (Sec.\ 2.1 of the paper),
/// which need not be symmetric.  The file is that of `read_metric_file()` (one line per
/// vertex in vertex order, the same separators, numbers, comments and empty lines) with
/// other lines: the matrix row by row, `q00 q01 q10 q11` for planar domains (lifted to a
/// 3x3 matrix null along z), `q00 q01 q02 q10 q11 q12 q20 q21 q22` for surfaces, where
/// \f$ \mathbf{Q} \f$ should map the tangent plane to itself (only \f$ \mathbf{P}\mathbf{Q}\mathbf{P} \f$,
/// \f$ \mathbf{P} \f$ the projector onto the tangent plane, is used).  A row of
/// \f$ \mathbf{Q} \f$ is a direction of the embedding: \f$ \lVert \mathbf{Q}\mathbf{v} \rVert \f$ is the
/// length of `v` in the metric.
///
/// Planar roots are checked here (\f$ \mathbf{Q}^T\mathbf{Q} \f$ positive definite in the
/// plane, the test of a tensor line).  Surface roots need the vertex normals:
/// `read_metric_root_file_for_mesh()` (`IO/read_metric_root_file.h`) reads and checks them.
///
/// \param path the root file
/// \param number_of_vertices the number of vertices of the mesh
/// \param planar `true` for a planar domain (4 values per line)
/// \param line_numbers if not null, receives the 1-based line of each root
/// \returns the roots in vertex order
/// \throws Bad_input_error naming the file and line, for the reasons of `read_metric_file()`
///         (with "root line" for "tensor line") and, planar, a root that is singular in the
///         plane.
inline Metric_tensor_vector read_metric_root_file(const std::string& path,
                                                  std::size_t number_of_vertices,
                                                  bool planar,
                                                  std::vector<std::size_t>* line_numbers = nullptr)
{
  return internal::read_per_vertex_matrices(path, number_of_vertices, planar ? 4 : 9, "root file", "root",
    [&](const double* values, std::size_t line) { return internal::checked_root(values, planar, path, line); },
    [&](const std::vector<std::string>& tokens, std::size_t line)
    { return internal::parse_root_line(tokens, planar, path, line); },
    line_numbers);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// \returns the metrics \f$ \mathbf{Q}_i^T\mathbf{Q}_i \f$ of the roots `roots`, in their order
inline Metric_tensor_vector root_metric_tensors(const Metric_tensor_vector& roots)
{
  Metric_tensor_vector tensors(roots.size());
  for(std::size_t i = 0; i < roots.size(); ++i)
    tensors[i] = roots[i].transpose() * roots[i];
  return tensors;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Checks that each tensor is positive definite in the tangent plane of its vertex:
/// the restriction `P M P`, `P = I - n n^T` with `n` the vertex normal
/// (`Polygon_mesh_processing::compute_vertex_normal()`), must have two eigenvalues in
/// the plane whose smaller exceeds `metric_positivity_tolerance` times the larger.
/// For a planar domain (normals along z) this is the 2x2 block.  At a vertex without a
/// defined normal (all incident faces degenerate) the tensor must instead be positive
/// semi-definite of rank at least 2.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param tm the mesh
/// \param tensors one tensor per vertex, in the order of the vertex index map
/// \param file the name of the file the tensors come from, for the messages
/// \param line_numbers the line of each tensor in `file` (as filled by
///        `read_metric_file()`), or empty if there are no lines to name
/// \throws Bad_input_error naming the file and the line of the first bad tensor
template <typename TriangleMesh>
void validate_metric_tensors(const TriangleMesh& tm,
                             const Metric_tensor_vector& tensors,
                             const std::string& file,
                             const std::vector<std::size_t>& line_numbers);

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Parses the command line's `uniform:` metric specification, with or without the
/// `uniform:` prefix: comma-separated finite numbers (spaces around them allowed).
///
/// - `planar == false`: 6 values `m00,m01,m02,m11,m12,m22`.  The tensor must be positive
///   semi-definite of rank at least 2 (eigenvalues l1 <= l2 <= l3 with l3 > 0,
///   l1 >= -1e-12 l3, l2 > 1e-12 l3).  This is what can be checked without a surface: a
///   rank-2 tensor is degenerate wherever the tangent plane contains its null
///   direction (e.g. `1,0,0,1,0,0` on the equator of a sphere); to rule that out on a
///   given mesh, call `validate_metric_tensors()` with one copy of the tensor per vertex.
/// - `planar == true`: 3 values `m00,m01,m11` or 6 as above; the 2x2 block (the tensor in
///   the plane orthogonal to +z) must be positive definite; the result is that block
///   lifted to a tensor null along z (m02, m12, m22 are not used on a planar domain).
///
/// \param spec the specification, e.g. `uniform:4,0,0,1,0,1`
/// \param planar whether the input is a planar domain
/// \return the tensor, a symmetric 3x3 matrix
/// \throws Bad_input_error naming the specification and the problem
inline Eigen::Matrix3d parse_uniform_metric_spec(const std::string& spec, bool planar);

// ------------------------------------------------------------------------------------

namespace internal {

// The face normals around one vertex, for compute_vertex_normal(): what its default
// map (an std::unordered_map it fills for each call) holds, in a small flat array
// reused from vertex to vertex.
template <typename Face, typename Vector>
struct Local_face_normal_map
{
  typedef Face key_type;
  typedef Vector value_type;
  typedef const Vector& reference;
  typedef boost::read_write_property_map_tag category;
  std::vector<std::pair<Face, Vector> >* normals;
  friend reference get(const Local_face_normal_map& m, const Face& f)
  {
    for(const auto& p : *m.normals)
      if(p.first == f)
        return p.second;
    CGAL_assertion(false);
    return m.normals->front().second;
  }
  friend void put(const Local_face_normal_map& m, const Face& f, const Vector& n)
  {
    for(auto& p : *m.normals)
      if(p.first == f)
      {
        p.second = n;
        return;
      }
    m.normals->emplace_back(f, n);
  }
};

// The message for the tensor of vertex `i` at `v` if it is not acceptable (see
// validate_metric_tensors()), else an empty string.  `normals` is scratch space.
template <typename TriangleMesh, typename Vector>
std::string metric_tensor_defect(const TriangleMesh& tm,
                                 typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                 std::size_t i, const Eigen::Matrix3d& M,
                                 std::vector<std::pair<typename boost::graph_traits<TriangleMesh>::face_descriptor,
                                                       Vector> >& normals)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  // compute_vertex_normal(v, tm), with the face normals it would compute itself
  normals.clear();
  if(halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge())
    for(face_descriptor f : CGAL::faces_around_target(halfedge(v, tm), tm))
      if(f != boost::graph_traits<TriangleMesh>::null_face())
        normals.emplace_back(f, Polygon_mesh_processing::compute_face_normal(f, tm));
  const auto normal = Polygon_mesh_processing::compute_vertex_normal(v, tm,
                        CGAL::parameters::face_normal_map(Local_face_normal_map<face_descriptor, Vector>{&normals}));
  Eigen::Vector3d n(CGAL::to_double(normal.x()), CGAL::to_double(normal.y()),
                    CGAL::to_double(normal.z()));
  std::string what;
  if(n.allFinite() && n.norm() > 0.5)
  {
    n.normalize();
    const std::pair<double, double> l = tangent_plane_eigenvalues(M, n);
    if(!M.allFinite() || !is_positive_definite_2(l, M.norm()))
      what = "tensor of vertex " + std::to_string(i) + " is not positive definite in the "
             "tangent plane (eigenvalues " + format_eigenvalues(l)
             + " in the plane orthogonal to the vertex normal (" + format_number(n.x())
             + ", " + format_number(n.y()) + ", " + format_number(n.z())
             + "); the smaller must exceed 1e-12 times the larger)";
  }
  else
  {
    const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                                M, Eigen::EigenvaluesOnly).eigenvalues();
    const double tol = metric_positivity_tolerance * l(2);
    if(!M.allFinite() || !(l(2) > 0.0 && l(0) >= -tol && l(1) > tol))
      what = "tensor of vertex " + std::to_string(i) + " (a vertex without a normal) is not "
             "positive semi-definite of rank at least 2";
  }
  return what;
}

} // namespace internal

// The vertices are checked in parallel (when TBB is there), in blocks; the error names
// the first bad vertex in index order, whatever the number of threads.
template <typename TriangleMesh>
void validate_metric_tensors(const TriangleMesh& tm,
                             const Metric_tensor_vector& tensors,
                             const std::string& file,
                             const std::vector<std::size_t>& line_numbers)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename CGAL::GetGeomTraits<TriangleMesh>::type::Vector_3 Vector;
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  if(tensors.size() != nv)
    throw Bad_input_error(file + ": " + std::to_string(tensors.size()) + " tensors for a mesh of "
                          + std::to_string(nv) + " vertices");
  if(!line_numbers.empty() && line_numbers.size() != nv)
    throw Bad_input_error(file + ": " + std::to_string(line_numbers.size())
                          + " line numbers for " + std::to_string(nv) + " tensors");
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<vertex_descriptor> vertex_of(nv); // in the order of the indices
  for(vertex_descriptor v : vertices(tm))
    vertex_of[static_cast<std::size_t>(get(vimap, v))] = v;
  const std::size_t block = 4096, blocks = (nv + block - 1) / block;
  std::vector<std::size_t> first_bad(blocks, nv);
  internal::parallel_for_each_index<CGAL::Parallel_if_available_tag>(blocks, [&](std::size_t b)
  {
    std::vector<std::pair<face_descriptor, Vector> > normals;
    for(std::size_t i = b * block, end = (std::min)(nv, i + block); i < end; ++i)
      if(!internal::metric_tensor_defect(tm, vertex_of[i], i, tensors[i], normals).empty())
      {
        first_bad[b] = i;
        return;
      }
  }, 1);
  const std::size_t i = blocks > 0 ? *std::min_element(first_bad.begin(), first_bad.end()) : nv;
  if(i == nv)
    return;
  std::vector<std::pair<face_descriptor, Vector> > normals;
  const std::string what = internal::metric_tensor_defect(tm, vertex_of[i], i, tensors[i], normals);
  if(line_numbers.empty() || line_numbers[i] == 0)
    throw Bad_input_error(file + ": " + what);
  throw Bad_input_error(file, line_numbers[i], what);
}

inline Eigen::Matrix3d parse_uniform_metric_spec(const std::string& spec, bool planar)
{
  const std::string prefix = "uniform:";
  const std::string body = spec.compare(0, prefix.size(), prefix) == 0 ? spec.substr(prefix.size())
                                                                       : spec;
  const std::string where = "metric specification '" + spec + "': ";
  // split at commas; an empty field (",,") is a missing value
  std::vector<std::string> fields(1);
  for(char c : body)
  {
    if(c == ',')
      fields.emplace_back();
    else if(c != ' ' && c != '\t')
      fields.back() += c;
  }
  const bool count_ok = planar ? (fields.size() == 3 || fields.size() == 6) : fields.size() == 6;
  if(!count_ok)
    throw Bad_input_error(where + "expected " + (planar ? "3 comma-separated values m00,m01,m11 "
                                                         "(or 6: m00,m01,m02,m11,m12,m22)"
                                                       : "6 comma-separated values m00,m01,m02,m11,m12,m22")
                          + ", got " + std::to_string(fields.size()));
  double values[6] = {0, 0, 0, 0, 0, 0};
  for(std::size_t i = 0; i < fields.size(); ++i)
    if(!internal::parse_finite_number(fields[i], values[i]))
      throw Bad_input_error(where + "value is not a finite number: '" + fields[i] + "' (value "
                            + std::to_string(i + 1) + " of " + std::to_string(fields.size()) + ")");
  const Eigen::Matrix3d M = internal::tensor_from_values(values, fields.size() == 3);
  if(planar)
  {
    Eigen::Matrix3d block = M; // the part acting in the plane, null along z
    block.row(2).setZero();
    block.col(2).setZero();
    const std::pair<double, double> l = internal::symmetric_2x2_eigenvalues(M(0,0), M(0,1), M(1,1));
    if(!internal::is_positive_definite_2(l, block.norm()))
      throw Bad_input_error(where + internal::planar_not_definite_message(l));
    return block;
  }
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                              M, Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = metric_positivity_tolerance * l(2);
  if(!(l(2) > 0.0 && l(0) >= -tol && l(1) > tol))
    throw Bad_input_error(where + "the tensor must be positive semi-definite of rank at least 2 "
                          "(eigenvalues " + internal::format_number(l(0)) + ", "
                          + internal::format_number(l(1)) + ", " + internal::format_number(l(2)) + ")");
  return M;
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_METRIC_FILE_H
