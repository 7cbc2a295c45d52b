// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_PER_VERTEX_ROOT_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_PER_VERTEX_ROOT_METRIC_FIELD_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_input_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_metric_field.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A metric given by one root \f$ \mathbf{Q}_i \f$ per vertex of the input mesh,
/// \f$ \mathbf{M}_i = \mathbf{Q}_i^T\mathbf{Q}_i \f$, for instance a root designed from a
/// stretch and a rotation, \f$ \mathbf{Q} = \mathbf{S}\mathbf{R} \f$ (Sec.\ 2.1 of the paper),
/// as `read_metric_root_file()` reads them.  The remesher then uses \f$ \mathbf{Q} \f$ in the
/// force (Eq.\ 21) instead of \f$ \mathbf{Q}' = \sqrt{\mathbf{M}} \f$.
///
/// Inside a face:
/// - the metric is the barycentric interpolation of the vertex metrics
///   \f$ \mathbf{M}_i \f$, the field of `Per_vertex_metric_field` built from them (the
///   same tensors written to a metric file give the same metric, with \f$ \mathbf{Q}' \f$);
/// - the root is \f$ \mathbf{Q} = \mathbf{U}\sqrt{\mathbf{M}} \f$, with \f$ \mathbf{U} \f$ the
///   orthogonal factor of the polar decomposition of the barycentric interpolation of the
///   roots \f$ \mathbf{Q}_i \f$: a root of \f$ \mathbf{M} \f$ (\f$ \mathbf{Q}^T\mathbf{Q} = \mathbf{M} \f$),
///   equal to \f$ \mathbf{Q}_i \f$ at vertex \f$ i \f$, whose rotation follows that of the
///   vertex roots.  (Interpolating the roots themselves would not do: around a singularity
///   of a rotation field, such as the centre of a circular field, the interpolated root
///   is singular somewhere in the faces around it, the metric null there.)
///
/// \cgalModels `MetricField` (with the optional `root()`)
///
/// \tparam TriangleMesh a model of `FaceListGraph`
template <typename TriangleMesh>
class Per_vertex_root_metric_field
{
public:
  /// the tensor type
  typedef Eigen::Matrix3d Tensor;
  /// one matrix per vertex (the same type as `Metric_tensor_vector`)
  typedef typename Per_vertex_metric_field<TriangleMesh>::Tensor_vector Tensor_vector;

  /// builds the field; the matrices are shared by the copies of the field.
  /// \param tm the mesh whose faces the locations refer to; it must outlive the field
  /// \param roots `roots[i]` is the root of the vertex of index `i` in
  ///        `CGAL::get_initialized_vertex_index_map(tm)`
  /// \pre `roots.size() == num_vertices(tm)`
  Per_vertex_root_metric_field(const TriangleMesh& tm, const Tensor_vector& roots)
    : m_metric(tm, root_metric_tensors(roots)), m_roots(tm, roots)
  {}

  /// returns the barycentric interpolation of the metrics \f$ \mathbf{Q}_i^T\mathbf{Q}_i \f$
  /// of the face's vertices (as `Per_vertex_metric_field::operator()()`).
  template <typename Location, typename Point>
  Tensor operator()(const Location& loc, const Point& p) const { return m_metric(loc, p); }

  /// returns the root \f$ \mathbf{U}\sqrt{\mathbf{M}} \f$ at `loc` (see above); at a vertex,
  /// its root.
  template <typename Location, typename Point>
  Tensor root(const Location& loc, const Point& p) const
  {
    return root_of(m_roots(loc, p), m_metric(loc, p));
  }

  /// \return the vertex roots, in vertex-index order
  const Tensor_vector& roots() const { return m_roots.tensors(); }
  /// \return the vertex metrics \f$ \mathbf{Q}_i^T\mathbf{Q}_i \f$, in vertex-index order
  const Tensor_vector& tensors() const { return m_metric.tensors(); }

  /// \return \f$ \mathbf{U}\sqrt{\mathbf{M}} \f$ for the orthogonal polar factor
  ///         \f$ \mathbf{U} \f$ of `Q` (on its range: a direction that `Q` maps to 0, the
  ///         normal of a planar or tangent root, is left out of \f$ \mathbf{U} \f$) and the
  ///         symmetric square root of the positive semi-definite `M`
  static Tensor root_of(const Tensor& Q, const Tensor& M)
  {
    const Eigen::JacobiSVD<Tensor> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d& s = svd.singularValues();
    Tensor U = Tensor::Zero();
    for(int k = 0; k < 3; ++k)
      if(k < 2 || s(2) > metric_positivity_tolerance * s(0))
        U += svd.matrixU().col(k) * svd.matrixV().col(k).transpose();
    const Eigen::SelfAdjointEigenSolver<Tensor> eig(0.5 * (M + M.transpose()));
    const Eigen::Vector3d l = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Tensor sqrt_M = eig.eigenvectors() * l.asDiagonal() * eig.eigenvectors().transpose();
    return U * sqrt_M;
  }

private:
  Per_vertex_metric_field<TriangleMesh> m_metric; // the M_i = Q_i^T Q_i
  Per_vertex_metric_field<TriangleMesh> m_roots;  // the Q_i, interpolated the same way
};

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
  bool identity = true; // file order = mesh order: nothing to reorder
  if(origin != nullptr)
  {
    identity = origin->file_vertex.size() == n;
    for(std::size_t i = 0; identity && i < n; ++i)
      identity = origin->file_vertex[i] == i;
  }
  if(!identity)
  {
    roots = to_mesh_vertex_order(roots, *origin);
    lines = to_mesh_vertex_order(lines, *origin);
  }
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

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_PER_VERTEX_ROOT_METRIC_FIELD_H
