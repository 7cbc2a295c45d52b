// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_PER_VERTEX_ROOT_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_PER_VERTEX_ROOT_METRIC_FIELD_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/Per_vertex_metric_field.h>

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
/// as `read_metric_root_file()` and `read_metric_root_file_for_mesh()` read them.  The remesher then uses \f$ \mathbf{Q} \f$ in the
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

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_PER_VERTEX_ROOT_METRIC_FIELD_H
