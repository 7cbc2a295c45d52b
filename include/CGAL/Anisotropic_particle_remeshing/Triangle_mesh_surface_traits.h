// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_TRIANGLE_MESH_SURFACE_TRAITS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_TRIANGLE_MESH_SURFACE_TRAITS_H

#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Default.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A location on the input surface: a face and the barycentric coordinates of the
/// point in that face, in the order `source(halfedge(f))`, `target(halfedge(f))`,
/// `target(next(halfedge(f)))` (the convention of `CGAL::Polygon_mesh_processing::Face_location`).
template <typename TriangleMesh>
using Surface_location = CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>;

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// \cgalModels `AnisotropicRemeshingSurfaceTraits`
///
/// The surface on which particles live: a triangle mesh with a CGAL AABB tree for
/// closest-point projection.  The tree and its distance accelerator are built in the
/// constructor, so that all queries are `const` and safe to run concurrently.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam GeomTraits a model of `Kernel` (default: deduced from the point type)
/// \tparam VertexPointMap a readable property map from vertices to `GeomTraits::Point_3`
template <typename TriangleMesh,
          typename GeomTraits = CGAL::Default,
          typename VertexPointMap = CGAL::Default>
class Triangle_mesh_surface_traits
{
public:
  /// \name Types
  /// @{
  typedef typename CGAL::Default::Get<VertexPointMap,
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type Vertex_point_map;
  typedef typename CGAL::Default::Get<GeomTraits,
    typename CGAL::Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type
                                                                     Geom_traits;
  typedef TriangleMesh                                               Triangle_mesh;
  typedef typename Geom_traits::FT                                   FT;
  typedef typename Geom_traits::Point_3                              Point_3;
  typedef typename Geom_traits::Vector_3                             Vector_3;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor   face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef Surface_location<TriangleMesh>                             Location;
  typedef internal::Vector3                                          Vector3;
  /// @}

private:
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Vertex_point_map> Primitive;
  typedef CGAL::AABB_traits<Geom_traits, Primitive>                                AABB_traits;
  typedef CGAL::AABB_tree<AABB_traits>                                             AABB_tree;

public:
  /// builds the projection structures for `tm`; `tm` must outlive this object and
  /// must not be modified while it is in use.
  explicit Triangle_mesh_surface_traits(const TriangleMesh& tm)
    : m_tm(&tm), m_vpm(get(CGAL::vertex_point, tm)), m_gt()
  {
    init();
  }

  /// the same with an explicit vertex point map and kernel
  Triangle_mesh_surface_traits(const TriangleMesh& tm, Vertex_point_map vpm,
                               const Geom_traits& gt = Geom_traits())
    : m_tm(&tm), m_vpm(vpm), m_gt(gt)
  {
    init();
  }

  /// \name Access
  /// @{
  const TriangleMesh& mesh() const { return *m_tm; }
  const Geom_traits& geom_traits() const { return m_gt; }
  Vertex_point_map vertex_point_map() const { return m_vpm; }
  std::size_t number_of_faces() const { return m_faces.size(); }
  /// the `i`-th face (faces are numbered in the order of `faces(tm)`)
  face_descriptor face(std::size_t i) const { return m_faces[i]; }
  /// the number of `f` in that order
  std::size_t face_index(face_descriptor f) const { return get(m_fimap, f); }
  /// the area of the `i`-th face
  double face_area(std::size_t i) const { return m_areas[i]; }
  /// the unit normal of the `i`-th face (zero for a degenerate face)
  const Vector3& face_normal(std::size_t i) const { return m_normals[i]; }
  /// the three corners of the `i`-th face, in the order of the barycentric coordinates
  const std::array<Point_3, 3>& face_points(std::size_t i) const { return m_corners[i]; }
  /// the three vertices of the `i`-th face, in the order of the barycentric coordinates
  const std::array<vertex_descriptor, 3>& face_vertices(std::size_t i) const { return m_face_vertices[i]; }
  /// total area of the surface
  double area() const { return m_total_area; }
  /// length of the bounding box diagonal
  double bbox_diagonal() const { return m_bbox_diagonal; }
  /// @}

  /// \name Geometric queries (all thread-safe)
  /// @{
  /// the unit normal of the surface at `loc` (the face normal)
  const Vector3& normal(const Location& loc) const { return m_normals[face_index(loc.first)]; }

  /// the point at `loc`
  Point_3 point(const Location& loc) const
  {
    const std::array<Point_3, 3>& c = m_corners[face_index(loc.first)];
    const double* b = loc.second.data();
    return Point_3(b[0]*c[0].x() + b[1]*c[1].x() + b[2]*c[2].x(),
                   b[0]*c[0].y() + b[1]*c[1].y() + b[2]*c[2].y(),
                   b[0]*c[0].z() + b[1]*c[1].z() + b[2]*c[2].z());
  }

  /// the location of `p` in face `f` (barycentric coordinates of the projection of
  /// `p` onto the plane of `f`)
  Location locate_in_face(const Point_3& p, face_descriptor f) const
  {
    const std::array<Point_3, 3>& c = m_corners[face_index(f)];
    return Location(f, CGAL::Polygon_mesh_processing::barycentric_coordinates(c[0], c[1], c[2], p, m_gt));
  }

  /// the closest point of the surface to `q`, with its location.
  std::pair<Point_3, Location> project(const Point_3& q) const
  {
    const auto pp = m_tree->closest_point_and_primitive(q);
    return std::make_pair(pp.first, clamp(locate_in_face(pp.first, pp.second)));
  }

  /// the same, with `hint` a location on the surface close to the answer (for
  /// example the previous location of a moving particle), which speeds the query up.
  std::pair<Point_3, Location> project(const Point_3& q, const Location& hint) const
  {
    const typename AABB_tree::Point_and_primitive_id h(point(hint), hint.first);
    const auto pp = m_tree->closest_point_and_primitive(q, h);
    return std::make_pair(pp.first, clamp(locate_in_face(pp.first, pp.second)));
  }

  /// squared distance from `q` to the surface
  double squared_distance(const Point_3& q) const
  {
    return CGAL::to_double(m_tree->squared_distance(q));
  }

  /// removes the component of `v` along the normal at `loc` (Eq. 27)
  Vector3 tangent_projection(const Vector3& v, const Location& loc) const
  {
    const Vector3& n = normal(loc);
    return v - v.dot(n) * n;
  }
  /// @}

private:
  // barycentric coordinates of a closest point may be slightly negative by round-off
  static Location clamp(Location loc)
  {
    double s = 0.0;
    for(double& w : loc.second) { if(w < 0.0) w = 0.0; s += w; }
    if(s > 0.0) for(double& w : loc.second) w /= s;
    return loc;
  }

  void init()
  {
    const TriangleMesh& tm = *m_tm;
    m_fimap = CGAL::get_initialized_face_index_map(tm);
    const std::size_t nf = num_faces(tm);
    m_faces.resize(nf);
    m_areas.resize(nf);
    m_normals.resize(nf);
    m_corners.resize(nf);
    m_face_vertices.resize(nf);
    m_total_area = 0.0;
    CGAL::Bbox_3 bb;
    for(face_descriptor f : faces(tm))
    {
      const std::size_t i = get(m_fimap, f);
      m_faces[i] = f;
      const auto h = halfedge(f, tm);
      m_face_vertices[i] = {{ source(h, tm), target(h, tm), target(next(h, tm), tm) }};
      for(int k = 0; k < 3; ++k)
      {
        m_corners[i][k] = get(m_vpm, m_face_vertices[i][k]);
        bb += m_corners[i][k].bbox();
      }
      const Vector3 a = to_eigen(m_corners[i][0]), b = to_eigen(m_corners[i][1]), c = to_eigen(m_corners[i][2]);
      const Vector3 cr = (b - a).cross(c - a);
      const double len = cr.norm();
      m_areas[i] = 0.5 * len;
      m_normals[i] = len > 0.0 ? Vector3(cr / len) : Vector3(Vector3::Zero());
      m_total_area += m_areas[i];
    }
    m_bbox_diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin())
                                + CGAL::square(bb.zmax() - bb.zmin()));
    if(nf == 0)
      return;
    m_tree = std::make_shared<AABB_tree>(faces(tm).first, faces(tm).second, tm, m_vpm);
    m_tree->build();
    m_tree->accelerate_distance_queries();
  }

public:
  /// conversion helper
  static Vector3 to_eigen(const Point_3& p)
  {
    return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

private:
  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;

  const TriangleMesh* m_tm;
  Vertex_point_map m_vpm;
  Geom_traits m_gt;
  Face_index_map m_fimap;
  std::vector<face_descriptor> m_faces;
  std::vector<std::array<vertex_descriptor, 3> > m_face_vertices;
  std::vector<std::array<Point_3, 3> > m_corners;
  std::vector<Vector3> m_normals;
  std::vector<double> m_areas;
  double m_total_area = 0.0;
  double m_bbox_diagonal = 0.0;
  std::shared_ptr<AABB_tree> m_tree;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_TRIANGLE_MESH_SURFACE_TRAITS_H
