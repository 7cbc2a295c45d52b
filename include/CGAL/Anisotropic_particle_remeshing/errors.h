// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_ERRORS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_ERRORS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Thrown for input a user cannot rule out in advance: an unreadable or invalid mesh,
/// a bad metric file (the message then names the file and line), a non-finite or
/// non-positive tensor, an impossible vertex count.  The command-line program maps it
/// to exit code 3.
class Bad_input_error : public std::runtime_error
{
public:
  /// \param what the message, returned by `what()`
  explicit Bad_input_error(const std::string& what) : std::runtime_error(what) {}
  /// an error at a line of a file; the message is `file:line: what`.
  /// \param file the file the problem is in
  /// \param line the line of the problem, 1-based
  /// \param what the description of the problem
  Bad_input_error(const std::string& file, std::size_t line, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + what),
      m_file(file), m_line(line)
  {}
  /// \return the file the problem is in (empty if none)
  const std::string& file() const { return m_file; }
  /// \return the line of the problem, 1-based (0 if none)
  std::size_t line() const { return m_line; }

private:
  std::string m_file;
  std::size_t m_line = 0;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Thrown when a run cannot produce a valid mesh (the command-line program's exit code 4).
/// The remesher itself does not throw it: `Anisotropic_particle_remesher::extract_mesh()`
/// reports a failure in `Extraction_statistics::valid`; the exception is for code that
/// prefers to turn that report into an error.
class Meshing_failure : public std::runtime_error
{
public:
  /// \param what the message, returned by `what()`
  explicit Meshing_failure(const std::string& what) : std::runtime_error(what) {}
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_ERRORS_H
