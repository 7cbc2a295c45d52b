// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_PER_VERTEX_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_PER_VERTEX_METRIC_FIELD_H

#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A metric given by one tensor per vertex of the input mesh, interpolated
/// barycentrically inside faces.  This is the model behind metric files (see
/// \ref aprSubsecMetricFile), the curvature metric of Eq.\ 30 and the density metric
/// of Eq.\ 3.
///
/// \cgalModels `MetricField`
///
/// \tparam TriangleMesh a model of `FaceListGraph`
template <typename TriangleMesh>
class Per_vertex_metric_field
{
public:
  /// the tensor type
  typedef Eigen::Matrix3d Tensor;
  /// one tensor per vertex (the same type as `Metric_tensor_vector`)
  typedef std::vector<Tensor, Eigen::aligned_allocator<Tensor> > Tensor_vector;
  /// the vertex type of `TriangleMesh`
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// builds the field; the tensors are shared by the copies of the field.
  /// \param tm the mesh whose faces the locations refer to, normally the input of the
  ///        remesher; it must outlive the field
  /// \param tensors `tensors[i]` is the tensor of the vertex of index `i` in
  ///        `CGAL::get_initialized_vertex_index_map(tm)` (the order of `vertices(tm)` for
  ///        a mesh without garbage, e.g.\ the order of the input file)
  /// \pre `tensors.size() == num_vertices(tm)`
  Per_vertex_metric_field(const TriangleMesh& tm, Tensor_vector tensors)
    : m_tm(&tm), m_vimap(CGAL::get_initialized_vertex_index_map(tm)),
      m_fimap(CGAL::get_initialized_face_index_map(tm)),
      m_tensors(std::make_shared<const Tensor_vector>(std::move(tensors)))
  {
    // the corners of each face, in the order of the barycentric coordinates, so that
    // evaluation does not walk the halfedge structure
    auto corners = std::make_shared<std::vector<std::array<std::uint32_t, 3> > >(num_faces(tm));
    for(auto f : faces(tm))
    {
      const auto h = halfedge(f, tm);
      (*corners)[get(m_fimap, f)] = {{ std::uint32_t(get(m_vimap, source(h, tm))),
                                       std::uint32_t(get(m_vimap, target(h, tm))),
                                       std::uint32_t(get(m_vimap, target(next(h, tm), tm))) }};
    }
    m_corners = corners;
  }

  /// returns the barycentric interpolation of the tensors of the face's vertices.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`, whose face is a
  ///         face of `tm`
  /// \tparam Point `AnisotropicRemeshingSurfaceTraits::Point_3`
  /// \param loc the location: a face of `tm` and barycentric coordinates
  /// \return \f$ b_0\mathbf{M}_0 + b_1\mathbf{M}_1 + b_2\mathbf{M}_2 \f$ for the corners of the face
  template <typename Location, typename Point>
  Tensor operator()(const Location& loc, const Point&) const
  {
    const std::array<std::uint32_t, 3>& c = (*m_corners)[get(m_fimap, loc.first)];
    const Tensor_vector& t = *m_tensors;
    return loc.second[0] * t[c[0]] + loc.second[1] * t[c[1]] + loc.second[2] * t[c[2]];
  }

  /// \param v a vertex of `tm`
  /// \return the tensor of vertex `v`
  const Tensor& tensor(vertex_descriptor v) const { return (*m_tensors)[get(m_vimap, v)]; }
  /// \return all vertex tensors, in vertex-index order
  const Tensor_vector& tensors() const { return *m_tensors; }

private:
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;
  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;
  const TriangleMesh* m_tm;
  Vertex_index_map m_vimap;
  Face_index_map m_fimap;
  std::shared_ptr<const std::vector<std::array<std::uint32_t, 3> > > m_corners;
  std::shared_ptr<const Tensor_vector> m_tensors;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_PER_VERTEX_METRIC_FIELD_H
