// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TENSOR_SMOOTHING_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TENSOR_SMOOTHING_H

#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/for_each.h>

#include <Eigen/Geometry>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/irange.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Laplacian (umbrella) smoothing of a per-vertex tangent tensor field, the smoothing
// of the metric that the paper applies after Alliez et al. 2003 (Sec. 5.2).

/// The 1-ring adjacency of a mesh in compressed rows: the neighbours of vertex `i`
/// are `neighbours[offsets[i], offsets[i+1])`, in the order of `halfedges_around_target`.
struct Vertex_ring_adjacency
{
  std::vector<std::size_t> offsets;
  std::vector<std::size_t> neighbours;
};

/// `vertices[i]` is the vertex of index `i` in `vimap`.
template <typename TriangleMesh, typename VertexIndexMap>
Vertex_ring_adjacency
vertex_ring_adjacency(const TriangleMesh& tm,
                 const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertices,
                 VertexIndexMap vimap)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  Vertex_ring_adjacency a;
  a.offsets.reserve(vertices.size() + 1);
  a.offsets.push_back(0);
  for(typename GT::vertex_descriptor v : vertices)
  {
    const typename GT::halfedge_descriptor h = halfedge(v, tm);
    if(h != GT::null_halfedge())
      for(typename GT::halfedge_descriptor g : CGAL::halfedges_around_target(h, tm))
        a.neighbours.push_back(get(vimap, source(g, tm)));
    a.offsets.push_back(a.neighbours.size());
  }
  return a;
}

/// The tensor `T` of a tangent plane with unit normal `from`, carried to the plane of
/// unit normal `to` by the rotation of smallest angle between the normals (Eigen's
/// `Quaternion::FromTwoVectors`).  A congruence by a rotation keeps the eigenvalues,
/// so a constant field on a curved surface is not shrunk by the averaging, and the
/// stretch bound of Eq. 30 survives.
inline Matrix3 transport_tensor(const Matrix3& T, const Vector3& from, const Vector3& to)
{
  const Matrix3 R = Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
  return R * T * R.transpose();
}

/// One smoothing step at vertex `i`: (1 - lambda) T_i + lambda * mean_j T_j over the
/// 1-ring neighbours j whose normal is on the same side (n_i . n_j > 0: the two sides
/// of a thin part are not mixed), each carried to the tangent plane of i, then
/// restricted to that plane (P T P).  A convex combination of symmetric PSD tensors
/// whose tangent stretch is at most R has the same properties (lambda_max is convex
/// and lambda_min concave), so the step keeps them.
inline Matrix3 smoothed_tensor(std::size_t i,
                               const std::vector<Matrix3, Eigen::aligned_allocator<Matrix3> >& T,
                               const std::vector<Vector3>& normals,
                               const Vertex_ring_adjacency& adj,
                               double lambda)
{
  const Vector3& ni = normals[i];
  Matrix3 sum = Matrix3::Zero();
  std::size_t count = 0;
  for(std::size_t k = adj.offsets[i]; k < adj.offsets[i + 1]; ++k)
  {
    const std::size_t j = adj.neighbours[k];
    if(!(normals[j].dot(ni) > 0.0))
      continue;
    sum += transport_tensor(T[j], normals[j], ni);
    ++count;
  }
  if(count == 0)
    return T[i];
  const Matrix3 avg = (1.0 - lambda) * T[i] + (lambda / double(count)) * sum;
  return restrict_to_tangent(avg, ni);
}

/// `iterations` smoothing steps of the whole field (Jacobi style: each step reads the
/// previous field only, so the result does not depend on `ConcurrencyTag`).
/// `normals[i]` is the unit normal of vertex `i`; `lambda` in (0, 1] is the weight of
/// the 1-ring mean.
template <typename ConcurrencyTag>
void smooth_tangent_tensors(std::vector<Matrix3, Eigen::aligned_allocator<Matrix3> >& tensors,
                            const std::vector<Vector3>& normals,
                            const Vertex_ring_adjacency& adj,
                            unsigned int iterations,
                            double lambda = 0.5)
{
  std::vector<Matrix3, Eigen::aligned_allocator<Matrix3> > next(tensors.size());
  for(unsigned int it = 0; it < iterations; ++it)
  {
    CGAL::for_each<ConcurrencyTag>(boost::irange<std::size_t>(0, tensors.size()),
                                   [&](std::size_t i) -> bool
    {
      next[i] = smoothed_tensor(i, tensors, normals, adj, lambda);
      return true;
    });
    tensors.swap(next);
  }
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_TENSOR_SMOOTHING_H
