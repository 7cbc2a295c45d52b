// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_MEDIT_SOL_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_MEDIT_SOL_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/medit_tokens.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

namespace internal {

// What the SolAtVertices header says: the solution count and the type of its one field.
struct Medit_sol_header
{
  std::size_t count = 0, count_line = 0;
  int type = 0;
};

// "SolAtVertices N" then "1 T": one field, of type 1 (a size) or 3 (a symmetric tensor).
inline Medit_sol_header read_sol_at_vertices_header(Medit_tokens& in, std::size_t number_of_vertices)
{
  Medit_sol_header h;
  h.count = in.read_count("SolAtVertices", "the number of solutions");
  h.count_line = in.line();
  if(h.count != number_of_vertices)
    in.fail("the SolAtVertices section announces " + medit_count(h.count, "solution", "solutions")
            + " but the mesh has " + std::to_string(number_of_vertices)
            + " vertices (one per vertex is expected)");
  const std::size_t fields = in.read_count("SolAtVertices " + std::to_string(h.count), "the number of fields");
  if(fields != 1)
    in.fail("the SolAtVertices section has " + std::to_string(fields) + " fields; one field of type 1 "
            "(a size) or 3 (a symmetric tensor) is expected");
  const std::size_t type = in.read_count(std::to_string(fields), "the type of the field");
  if(type != 1 && type != 3)
    in.fail("the field is of type " + std::to_string(type) + (type == 2 ? " (a vector)" : "")
            + ": a metric is of type 1 (a size h, M = I / h^2) or 3 (a symmetric tensor)");
  h.type = static_cast<int>(type);
  return h;
}

// The tensor of one solution.  Medit's order of a symmetric tensor is its lower triangle
// row by row: m11 m21 m22 (2D), m11 m21 m22 m31 m32 m33 (3D).  On a planar domain the
// tensor is restricted to the plane (null along z), as a 3-value line of the tensor file.
inline Eigen::Matrix3d medit_tensor(const double* v, int type, int dimension, bool planar,
                                    const Medit_tokens& in)
{
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  if(type == 1)
  {
    if(!(v[0] > 0.0))
      in.fail("the size h must be positive, got " + format_number(v[0]) + " (M = I / h^2)");
    const double m = 1.0 / (v[0] * v[0]);
    if(!std::isfinite(m))
      in.fail("the size h is too small: 1 / h^2 is not a finite number (h = " + format_number(v[0]) + ")");
    M = m * Eigen::Matrix3d::Identity();
  }
  else if(dimension == 2)
  {
    M(0,0) = v[0]; M(1,0) = M(0,1) = v[1]; M(1,1) = v[2];
  }
  else
  {
    M(0,0) = v[0]; M(1,0) = M(0,1) = v[1]; M(1,1) = v[2];
    M(2,0) = M(0,2) = v[3]; M(2,1) = M(1,2) = v[4]; M(2,2) = v[5];
  }
  if(planar)
  {
    M.row(2).setZero();
    M.col(2).setZero();
    const std::pair<double, double> l = symmetric_2x2_eigenvalues(M(0,0), M(0,1), M(1,1));
    if(!is_positive_definite_2(l, M.norm()))
      in.fail(planar_not_definite_message(l));
  }
  return M;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads a metric given as a Medit ASCII solution file (`.sol`, as MMG reads and
/// writes it): `MeshVersionFormatted V` (1 to 4), `Dimension D` (2 or 3), then a
/// `SolAtVertices` section: the number of solutions (one per mesh vertex, in the order
/// of the mesh file), `1 T` (one field of type T), and the values:
///
/// - T = 1: a size `h` per vertex, the metric `M = I / h^2`;
/// - T = 3: a symmetric tensor per vertex, in Medit's order, its lower triangle row by
///   row: `m11 m21 m22 m31 m32 m33` (D = 3), `m11 m21 m22` (D = 2, planar domains).
///
/// Other sections (`SolAtTriangles`, ...) are skipped; `#` starts a comment.  On a
/// planar domain a tensor is restricted to the plane and checked there, as a 3-value
/// line of a tensor file (`read_metric_file()`); surface tensors are checked in the
/// tangent planes by `validate_metric_tensors()`, to which `line_numbers` is passed
/// (as `read_metric_file_for_mesh()` does).
///
/// \param path the solution file
/// \param number_of_vertices the number of vertices of the mesh file
/// \param planar `true` for a planar domain
/// \param line_numbers if not null, receives the line of the first value of each solution
/// \returns the tensors in vertex order
/// \throws Bad_input_error naming the file and the line: the file cannot be opened, is
///         empty, has no or a bad header (version, dimension, a `Dimension 2` file for a
///         surface), no `SolAtVertices` section, a solution count other than
///         `number_of_vertices` or a section that holds fewer or more values than it
///         announces, a field that is not of type 1 or 3 or more than one field, a value
///         that is not a finite number, a size that is not positive, or (planar) a tensor
///         that is not positive definite.
inline Metric_tensor_vector read_medit_sol(const std::string& path,
                                           std::size_t number_of_vertices,
                                           bool planar,
                                           std::vector<std::size_t>* line_numbers = nullptr)
{
  internal::Medit_tokens in(path, "metric file");
  internal::read_medit_version(in, ".sol");
  int dimension = 0;
  bool found = false;
  Metric_tensor_vector tensors;
  std::vector<std::size_t> lines;
  while(in.read())
  {
    const std::string keyword = in.token();
    if(!internal::Medit_tokens::is_keyword(keyword))
      in.fail("expected a section keyword (Dimension, SolAtVertices, End, ...), got '" + keyword + "'");
    if(keyword == "End")
      break;
    if(keyword == "Dimension")
    {
      if(dimension != 0)
        in.fail("a second Dimension");
      dimension = internal::read_medit_dimension(in);
      if(dimension == 2 && !planar)
        in.fail("a Dimension 2 solution is for a planar domain, and the mesh is a surface (not all z = 0)");
    }
    else if(keyword == "SolAtVertices")
    {
      if(found)
        in.fail("a second SolAtVertices section");
      if(dimension == 0)
        in.fail("the SolAtVertices section comes before the Dimension");
      found = true;
      const internal::Medit_sol_header h = internal::read_sol_at_vertices_header(in, number_of_vertices);
      const std::size_t width = h.type == 1 ? 1 : (dimension == 2 ? 3 : 6);
      tensors.reserve(h.count); // h.count is the number of vertices of the mesh
      lines.reserve(h.count);
      double v[6] = {0, 0, 0, 0, 0, 0};
      internal::read_medit_entities(in, "SolAtVertices", h.count, width, "solution", "solutions",
                                    [&](std::size_t, std::size_t j) {
        if(j == 0)
          lines.push_back(in.line());
        if(!internal::parse_finite_number(in.token(), v[j]))
          in.fail("value is not a finite number: '" + in.token() + "' (value " + std::to_string(j + 1)
                  + " of " + std::to_string(width) + ")");
        if(j + 1 == width)
          tensors.push_back(internal::medit_tensor(v, h.type, dimension, planar, in));
      });
    }
    else
      in.skip_section();
  }
  if(!found)
    throw Bad_input_error(path + ": no SolAtVertices section (a metric at the vertices is expected)");
  if(line_numbers != nullptr)
    *line_numbers = std::move(lines);
  return tensors;
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_MEDIT_SOL_H
