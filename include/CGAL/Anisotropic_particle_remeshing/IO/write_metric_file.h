// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_METRIC_FILE_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_METRIC_FILE_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>

#include <Eigen/Core>

#include <cstdio>
#include <ostream>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

namespace internal {

// `x` with 17 significant digits, so that reading it back gives the same double
inline void write_exact(std::ostream& os, double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  os << buffer;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Writes tensors in the per-vertex metric file format that `read_metric_file()` reads
/// (the format of the user manual, \ref aprSubsecMetricFile): one line per tensor,
/// `m00 m01 m02 m11 m12 m22` for surfaces, `m00 m01 m11` for planar domains, each value
/// with 17 significant digits so that reading the file back gives the same tensors.
///
/// \param os the output stream
/// \param tensors the tensors, in vertex order
/// \param planar `true` for a planar domain (3 values a line)
/// \returns `os.good()` after writing
inline bool write_metric_file(std::ostream& os, const Metric_tensor_vector& tensors, bool planar)
{
  for(const Eigen::Matrix3d& M : tensors)
  {
    const double v[6] = {M(0,0), M(0,1), M(0,2), M(1,1), M(1,2), M(2,2)};
    const int planar_values[3] = {0, 1, 3};
    for(int i = 0; i < (planar ? 3 : 6); ++i)
    {
      if(i > 0)
        os << ' ';
      internal::write_exact(os, v[planar ? planar_values[i] : i]);
    }
    os << '\n';
  }
  return os.good();
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_METRIC_FILE_H
