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
/// \cgalModels `MetricField`
///
/// A metric given by one tensor per vertex of the input mesh, interpolated
/// barycentrically inside faces (FORMATS.md, section 1).  This is the model behind
/// metric files, the curvature metric of Eq. 30 and the density metric of Eq. 3.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
template <typename TriangleMesh>
class Per_vertex_metric_field
{
public:
  typedef Eigen::Matrix3d Tensor;
  typedef std::vector<Tensor, Eigen::aligned_allocator<Tensor> > Tensor_vector;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// `tensors[i]` is the tensor of the vertex of index `i` (the order of `vertices(tm)`
  /// for a mesh without garbage, e.g. the order of the input file)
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

  /// returns the barycentric interpolation of the tensors of the face's vertices
  template <typename Location, typename Point>
  Tensor operator()(const Location& loc, const Point&) const
  {
    const std::array<std::uint32_t, 3>& c = (*m_corners)[get(m_fimap, loc.first)];
    const Tensor_vector& t = *m_tensors;
    return loc.second[0] * t[c[0]] + loc.second[1] * t[c[1]] + loc.second[2] * t[c[2]];
  }

  /// the tensor of vertex `v`
  const Tensor& tensor(vertex_descriptor v) const { return (*m_tensors)[get(m_vimap, v)]; }
  /// all vertex tensors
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
