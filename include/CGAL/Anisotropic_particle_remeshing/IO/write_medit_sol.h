// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_MEDIT_SOL_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_MEDIT_SOL_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/write_metric_file.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <ostream>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Writes tensors as a Medit ASCII solution file (`.sol`), the metric input of MMG and
/// what `read_medit_sol()` reads: `MeshVersionFormatted 2`, `Dimension 3` (2 for a
/// planar domain), one `SolAtVertices` field of type 3 (a symmetric tensor) in Medit's
/// order, the lower triangle row by row (`m11 m21 m22 m31 m32 m33`, planar
/// `m11 m21 m22`), 17 significant digits, and `End`.
///
/// MMG expects a full-rank tensor under which the edges of the wanted mesh have unit
/// length: see `make_unit_edge_metric()`.
///
/// \param os the output stream
/// \param tensors the tensors, in vertex order
/// \param planar `true` for a planar domain
/// \returns `os.good()` after writing
inline bool write_medit_sol(std::ostream& os, const Metric_tensor_vector& tensors, bool planar)
{
  os << "MeshVersionFormatted 2\n\nDimension " << (planar ? 2 : 3) << "\n\nSolAtVertices\n"
     << tensors.size() << "\n1 3\n";
  for(const Eigen::Matrix3d& M : tensors)
  {
    const double v[6] = {M(0,0), M(1,0), M(1,1), M(2,0), M(2,1), M(2,2)};
    for(int i = 0; i < (planar ? 3 : 6); ++i)
    {
      if(i > 0)
        os << ' ';
      internal::write_exact(os, v[i]);
    }
    os << '\n';
  }
  os << "\nEnd\n";
  return os.good();
}

namespace internal {

// P M P + l n n^T with P = I - n n^T and l the larger eigenvalue of M in the plane
// orthogonal to the unit vector n: the part of M in that plane, made full rank.
inline Eigen::Matrix3d full_rank_in_plane(const Eigen::Matrix3d& M, const Eigen::Vector3d& n)
{
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const std::pair<double, double> l = tangent_plane_eigenvalues(M, n);
  return P * M * P + l.second * (n * n.transpose());
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The metric of `tensors` (one per vertex of `tm`) as MMG takes it: full rank, and
/// scaled so that the edges of `tm` have unit length in it, in the root mean square
/// (MMG's "unit mesh"; the scale of a metric does not matter to this package, whose
/// vertex count is given).  On a surface each tensor is first restricted to the tangent
/// plane of its vertex (normal of `Polygon_mesh_processing::compute_vertex_normal()`)
/// and given the larger of its two tangent eigenvalues along the normal; on a planar
/// domain it is restricted to the plane (null along z).  An edge `pq` has the squared
/// length `(q - p)^T M (q - p)` with `M` the mean of its two vertex tensors.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \param tm the mesh, e.g. the output of the remesher
/// \param tensors the metric at the vertices of `tm`, in vertex-index order
/// \param planar `true` for a planar domain
/// \returns the tensors for MMG, in the same order
template <typename TriangleMesh>
Metric_tensor_vector make_unit_edge_metric(const TriangleMesh& tm, const Metric_tensor_vector& tensors,
                                           bool planar)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  CGAL_precondition(tensors.size() == static_cast<std::size_t>(num_vertices(tm)));
  Metric_tensor_vector result(tensors.size());
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vimap, v));
    Eigen::Vector3d n(0.0, 0.0, 1.0);
    if(!planar)
    {
      const auto nv = Polygon_mesh_processing::compute_vertex_normal(v, tm);
      n = Eigen::Vector3d(CGAL::to_double(nv.x()), CGAL::to_double(nv.y()), CGAL::to_double(nv.z()));
    }
    result[i] = internal::full_rank_in_plane(tensors[i], n);
    if(planar)
      result[i](2,2) = 0.0;
  }
  double sum = 0.0;
  std::size_t count = 0;
  for(edge_descriptor e : edges(tm))
  {
    const vertex_descriptor a = source(e, tm), b = target(e, tm);
    const auto& p = get(vpm, a);
    const auto& q = get(vpm, b);
    const Eigen::Vector3d d(CGAL::to_double(q.x() - p.x()), CGAL::to_double(q.y() - p.y()),
                            CGAL::to_double(q.z() - p.z()));
    const Eigen::Matrix3d M = 0.5 * (result[get(vimap, a)] + result[get(vimap, b)]);
    sum += d.dot(M * d);
    ++count;
  }
  if(count > 0 && sum > 0.0)
  {
    const double scale = static_cast<double>(count) / sum;
    for(Eigen::Matrix3d& M : result)
      M *= scale;
  }
  return result;
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_MEDIT_SOL_H
