// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_METRIC_ROOT_FILE_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_METRIC_ROOT_FILE_H

#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <boost/graph/graph_traits.hpp>

#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Reads a root file (`read_metric_root_file()`) written for the vertices of the mesh
/// file that `tm` was read from by `read_input_mesh()`, brings it to mesh vertex order
/// with `origin` (null: the file order is the mesh order), as `read_metric_file_for_mesh()`
/// does for a metric file, and validates the metrics the remesher uses with
/// `validate_metric_tensors()`: \f$ (\mathbf{P}\mathbf{Q}_i)^T\mathbf{P}\mathbf{Q}_i \f$, with
/// \f$ \mathbf{P} \f$ the projector onto the tangent plane of vertex \f$ i \f$ (its normal from
/// `Polygon_mesh_processing::compute_vertex_normal()`), must be positive definite in that
/// plane: a root that maps the tangent plane onto the normal is refused with its line.
/// \param path the root file
/// \param tm the mesh read by `read_input_mesh()`
/// \param origin as filled by `read_input_mesh()`, or null
/// \param planar whether `tm` is a planar domain (4 values per line)
/// \return one root per mesh vertex, in the order of the vertex indices
/// \throws Bad_input_error naming the root file and the line of the problem
template <typename TriangleMesh>
Metric_tensor_vector read_metric_root_file_for_mesh(const std::string& path,
                                                    const TriangleMesh& tm,
                                                    const Input_vertex_origin* origin,
                                                    bool planar)
{
  const std::size_t n = origin != nullptr ? origin->number_of_file_vertices
                                          : static_cast<std::size_t>(num_vertices(tm));
  std::vector<std::size_t> lines;
  Metric_tensor_vector roots = read_metric_root_file(path, n, planar, &lines);
  internal::file_values_to_mesh_order(roots, lines, origin);
  // the metric the remesher uses at each vertex, (P Q)^T (P Q) = Q^T P Q with P = I - n n^T
  // the projector onto the tangent plane (a vertex without a normal: Q^T Q)
  Metric_tensor_vector used(roots.size());
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  for(auto v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vimap, v));
    const auto normal = Polygon_mesh_processing::compute_vertex_normal(v, tm);
    Eigen::Vector3d n(CGAL::to_double(normal.x()), CGAL::to_double(normal.y()), CGAL::to_double(normal.z()));
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    if(n.allFinite() && n.norm() > 0.5)
    {
      n.normalize();
      P -= n * n.transpose();
    }
    used[i] = roots[i].transpose() * P * roots[i];
  }
  try
  {
    validate_metric_tensors(tm, used, path, lines);
  }
  catch(const Bad_input_error& e)
  {
    const std::string what = e.what(), suffix = " (the metric (P Q)^T (P Q) of the root, P the projector "
                                                "onto the tangent plane: Q must map the tangent plane to itself)";
    const std::string prefix = e.file() + ":" + std::to_string(e.line()) + ": ";
    if(e.line() > 0 && what.compare(0, prefix.size(), prefix) == 0)
      throw Bad_input_error(e.file(), e.line(), what.substr(prefix.size()) + suffix);
    throw Bad_input_error(what + suffix);
  }
  return roots;
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_READ_METRIC_ROOT_FILE_H
