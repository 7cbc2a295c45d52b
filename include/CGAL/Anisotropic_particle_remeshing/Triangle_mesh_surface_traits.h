// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_TRIANGLE_MESH_SURFACE_TRAITS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_TRIANGLE_MESH_SURFACE_TRAITS_H

#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Default.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// face(h, g) found by argument-dependent lookup at instantiation (inside the traits
// class the member face(i) would hide it, and a qualified call would need the graph's
// overload declared before this header)
template <typename Graph>
typename boost::graph_traits<Graph>::face_descriptor
face_of(typename boost::graph_traits<Graph>::halfedge_descriptor h, const Graph& g)
{
  return face(h, g);
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A location on the input surface: a face and the barycentric coordinates of the
/// point in that face, in the order `source(halfedge(f))`, `target(halfedge(f))`,
/// `target(next(halfedge(f)))` (the convention of `CGAL::Polygon_mesh_processing::Face_location`),
/// that is `std::pair<boost::graph_traits<TriangleMesh>::%face_descriptor, std::array<double, 3> >`.
/// \tparam TriangleMesh a model of `FaceGraph`
template <typename TriangleMesh>
using Surface_location = CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>;

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The surface on which particles live: a triangle mesh with a CGAL AABB tree for
/// closest-point projection.  The tree is built in the constructor, so that all
/// queries are `const` and safe to run concurrently.  The normal of the surface at a
/// point is the normal of its face (the surface is the piecewise linear input).
///
/// Besides the requirements of the concept, the class offers `geom_traits()`,
/// `face_vertices()`, `area()`, `locate_in_face()`, `squared_distance()` and
/// `tangent_projection()`, which the remesher does not use.
///
/// \cgalModels `AnisotropicRemeshingSurfaceTraits`
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces
///         are triangles, without garbage
/// \tparam GeomTraits a model of `Kernel` (default: deduced from the point type)
/// \tparam VertexPointMap a readable property map from vertices to `GeomTraits::Point_3`
///         (default: the internal vertex point map of `TriangleMesh`)
template <typename TriangleMesh,
          typename GeomTraits = CGAL::Default,
          typename VertexPointMap = CGAL::Default>
class Triangle_mesh_surface_traits
{
public:
  /// \name Types
  /// @{

  /// the vertex point map: `VertexPointMap`, or the internal vertex point map by default
  typedef typename CGAL::Default::Get<VertexPointMap,
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type Vertex_point_map;
  /// the kernel: `GeomTraits`, or the kernel of the point type by default
  typedef typename CGAL::Default::Get<GeomTraits,
    typename CGAL::Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type
                                                                     Geom_traits;
  /// the mesh type, `TriangleMesh`
  typedef TriangleMesh                                               Triangle_mesh;
  /// the number type of the kernel
  typedef typename Geom_traits::FT                                   FT;
  /// the point type of the kernel
  typedef typename Geom_traits::Point_3                              Point_3;
  /// the vector type of the kernel
  typedef typename Geom_traits::Vector_3                             Vector_3;
  /// the face type of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor   face_descriptor;
  /// the vertex type of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// a face and barycentric coordinates, `Surface_location<TriangleMesh>`
  typedef Surface_location<TriangleMesh>                             Location;
  /// the vector type of normals and of the optimizer, `Eigen::Vector3d`
  typedef internal::Vector3                                          Vector3;
  /// @}

private:
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Vertex_point_map> Primitive;
  typedef internal::AABB_traits_t<Geom_traits, Primitive>                         AABB_traits;
  typedef CGAL::AABB_tree<AABB_traits>                                             AABB_tree;

public:
  /// \name Creation
  /// @{

  /// builds the projection structures for `tm`.
  /// \param tm the surface; it must outlive this object and must not be modified while
  ///        it is in use
  explicit Triangle_mesh_surface_traits(const TriangleMesh& tm)
    : m_tm(&tm), m_vpm(get(CGAL::vertex_point, tm)), m_gt()
  {
    init();
  }

  /// the same with an explicit vertex point map and kernel.
  /// \param tm the surface
  /// \param vpm the vertex point map
  /// \param gt the kernel object
  Triangle_mesh_surface_traits(const TriangleMesh& tm, Vertex_point_map vpm,
                               const Geom_traits& gt = Geom_traits())
    : m_tm(&tm), m_vpm(vpm), m_gt(gt)
  {
    init();
  }

  /// @}

  /// \name Access
  /// @{

  /// \return the mesh
  const TriangleMesh& mesh() const { return *m_tm; }
  /// \return the kernel object
  const Geom_traits& geom_traits() const { return m_gt; }
  /// \return the vertex point map
  Vertex_point_map vertex_point_map() const { return m_vpm; }
  /// \return the number of faces
  std::size_t number_of_faces() const { return m_faces.size(); }
  /// \param i a face number, `0 <= i < number_of_faces()`
  /// \return the `i`-th face (faces are numbered by `CGAL::get_initialized_face_index_map()`,
  ///         the order of `faces(tm)` for a mesh without garbage)
  face_descriptor face(std::size_t i) const { return m_faces[i]; }
  /// \param f a face of the mesh
  /// \return the number of `f` in that order, the inverse of `face()`
  std::size_t face_index(face_descriptor f) const { return get(m_fimap, f); }
  /// \param i a face number
  /// \return the area of the `i`-th face
  double face_area(std::size_t i) const { return m_areas[i]; }
  /// \param i a face number
  /// \return the unit normal of the `i`-th face (zero for a degenerate face)
  const Vector3& face_normal(std::size_t i) const { return m_normals[i]; }
  /// \param i a face number
  /// \return the three corners of the `i`-th face, in the order of the barycentric coordinates
  std::array<Point_3, 3> face_points(std::size_t i) const
  {
    const std::array<std::uint32_t, 3>& c = m_corner_index[i];
    return {{ m_points[c[0]], m_points[c[1]], m_points[c[2]] }};
  }
  /// \param i a face number
  /// \return the three vertices of the `i`-th face, in the order of the barycentric coordinates
  std::array<vertex_descriptor, 3> face_vertices(std::size_t i) const
  {
    const std::array<std::uint32_t, 3>& c = m_corner_index[i];
    return {{ m_vertices[c[0]], m_vertices[c[1]], m_vertices[c[2]] }};
  }
  /// \return the total area of the surface
  double area() const { return m_total_area; }
  /// \return the length of the diagonal of the bounding box of the vertices
  double bbox_diagonal() const { return m_bbox_diagonal; }
  /// @}

  /// \name Geometric Queries (All Thread-Safe)
  /// @{

  /// \param loc a location on the surface
  /// \return the unit normal of the surface at `loc` (the normal of its face)
  const Vector3& normal(const Location& loc) const { return m_normals[face_index(loc.first)]; }

  /// \param loc a location on the surface
  /// \return the point at `loc`
  Point_3 point(const Location& loc) const
  {
    const std::array<Point_3, 3> c = face_points(face_index(loc.first));
    const double* b = loc.second.data();
    return Point_3(b[0]*c[0].x() + b[1]*c[1].x() + b[2]*c[2].x(),
                   b[0]*c[0].y() + b[1]*c[1].y() + b[2]*c[2].y(),
                   b[0]*c[0].z() + b[1]*c[1].z() + b[2]*c[2].z());
  }

  /// \param p a point
  /// \param f a face of the mesh
  /// \return the location of `p` in face `f`: the barycentric coordinates of the
  ///         projection of `p` onto the plane of `f` (negative outside the face)
  Location locate_in_face(const Point_3& p, face_descriptor f) const
  {
    const std::array<Point_3, 3> c = face_points(face_index(f));
    return Location(f, CGAL::Polygon_mesh_processing::barycentric_coordinates(c[0], c[1], c[2], p, m_gt));
  }

  /// \param q a point
  /// \return the closest point of the surface to `q`, with its location (AABB tree query)
  std::pair<Point_3, Location> project(const Point_3& q) const
  {
    const auto pp = tree().closest_point_and_primitive(q);
    return std::make_pair(pp.first, clamp(locate_in_face(pp.first, pp.second)));
  }

  /// the same, with `hint` a location on the surface close to the answer (for
  /// example the previous location of a moving particle).  The answer is first
  /// sought by walking from the hint's face across the edges that the point's
  /// barycentric coordinates point to, and accepted when it is the closest point of
  /// the face (or edge) it lands on; otherwise the AABB tree answers, with the hint
  /// as its initial bound.  For the small moves of an optimizer this finds the local
  /// closest point in a few hundred nanoseconds and never jumps to another sheet of
  /// the surface that happens to be as close.
  /// \param q a point
  /// \param hint a location on the surface close to the answer
  /// \return the closest point of the surface to `q` near `hint`, with its location
  std::pair<Point_3, Location> project(const Point_3& q, const Location& hint) const
  {
    std::pair<Point_3, Location> result;
    if(walk(to_eigen(q), face_index(hint.first), result))
      return result;
    const typename AABB_tree::Point_and_primitive_id h(point(hint), hint.first);
    const auto pp = tree().closest_point_and_primitive(q, h);
    return std::make_pair(pp.first, clamp(locate_in_face(pp.first, pp.second)));
  }

  /// \param q a point
  /// \return the squared distance from `q` to the surface
  double squared_distance(const Point_3& q) const
  {
    return CGAL::to_double(tree().squared_distance(q));
  }

  /// \name Self-intersections (computed once, on demand)
  /// @{

  /// computes, the first time only, which faces cross another face
  /// (`CGAL::Polygon_mesh_processing::self_intersections()`, sequential); thread-safe, but
  /// better called outside parallel loops: it takes 0.1 s per 75,000 faces
  void compute_self_intersections() const
  {
    std::call_once(m_crossings->once, [this]() {
      typedef std::pair<face_descriptor, face_descriptor> Face_pair;
      std::vector<Face_pair> pairs;
      CGAL::Polygon_mesh_processing::self_intersections<CGAL::Sequential_tag>(
        *m_tm, std::back_inserter(pairs), CGAL::parameters::vertex_point_map(m_vpm).geom_traits(m_gt));
      m_crossings->pairs = pairs.size();
      std::vector<char>& crossing = m_crossings->crossing;
      crossing.assign(m_faces.size(), 0);
      for(const Face_pair& fp : pairs) { crossing[face_index(fp.first)] = 1; crossing[face_index(fp.second)] = 1; }
      m_crossings->ready.store(true, std::memory_order_release);
    });
  }
  /// \return whether `compute_self_intersections()` has run
  bool self_intersections_computed() const { return m_crossings->ready.load(std::memory_order_acquire); }
  /// \return the number of pairs of faces that intersect other than along a shared vertex
  ///         or edge (`compute_self_intersections()` must have run)
  std::size_t number_of_self_intersections() const { return m_crossings->pairs; }
  /// \param i a face number
  /// \return whether the `i`-th face crosses another face (`compute_self_intersections()`
  ///         must have run)
  bool crosses_another_face(std::size_t i) const { return m_crossings->crossing[i] != 0; }
  /// @}

  /// removes the component of `v` along the normal at `loc` (Eq.\ 27).
  /// \param v a vector
  /// \param loc a location on the surface
  /// \return \f$ \mathbf{v} - (\mathbf{v}\cdot\mathbf{n})\,\mathbf{n} \f$ with \f$ \mathbf{n} \f$ the normal at `loc`
  Vector3 tangent_projection(const Vector3& v, const Location& loc) const
  {
    const Vector3& n = normal(loc);
    return v - v.dot(n) * n;
  }
  /// @}

private:
  // coordinates (u, v) of the projection of q onto the plane of face i, in the frame
  // (c0; c1 - c0, c2 - c0); the barycentric coordinates are (1 - u - v, u, v)
  std::array<double, 3> plane_barycentric(const Vector3& q, std::size_t i) const
  {
    const std::array<std::uint32_t, 3>& c = m_corner_index[i];
    const Vector3 a = to_eigen(m_points[c[0]]);
    const Vector3 e1 = to_eigen(m_points[c[1]]) - a, e2 = to_eigen(m_points[c[2]]) - a;
    const Vector3 d = q - a;
    const double r1 = e1.dot(d), r2 = e2.dot(d);
    const std::array<double, 3>& G = m_inverse_gram[i];
    const double u = G[0] * r1 + G[1] * r2, v = G[1] * r1 + G[2] * r2;
    return {{1.0 - u - v, u, v}};
  }

  bool walk(const Vector3& q, std::size_t f, std::pair<Point_3, Location>& result) const
  {
    std::size_t prev = no_face;
    for(int step = 0; step < 64; ++step)   // long steps cross many faces under strong stretch
    {
      if(m_normals[f].squaredNorm() == 0.0) return false;   // degenerate face
      std::array<double, 3> b = plane_barycentric(q, f);
      const int k = int(std::min_element(b.begin(), b.end()) - b.begin());
      if(b[k] >= 0.0)
        return finish(f, b, result);
      const int e = (k + 1) % 3;                  // the edge opposite corner k
      const std::uint32_t g = m_neighbors[f][e];
      if(g == no_face) return false;              // border: let the tree clamp
      if(g == prev)
      {
        // q is beyond both faces of edge e: its closest point is on the edge
        const int a = e, c = (e + 1) % 3;
        const Vector3 pa = to_eigen(m_points[m_corner_index[f][a]]), pc = to_eigen(m_points[m_corner_index[f][c]]);
        const double t = (q - pa).dot(pc - pa) / (pc - pa).squaredNorm();
        if(!(t >= 0.0 && t <= 1.0)) return false;
        b = {{0.0, 0.0, 0.0}};
        b[a] = 1.0 - t; b[c] = t;
        return finish(f, b, result);
      }
      prev = f;
      f = g;
    }
    return false;
  }

  bool finish(std::size_t f, const std::array<double, 3>& b, std::pair<Point_3, Location>& result) const
  {
    result.second = Location(m_faces[f], b);
    result.first = point(result.second);
    return true;
  }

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
    const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
    const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
    m_vertices.resize(nv);
    m_points.resize(nv);
    CGAL::Bbox_3 bb;
    for(vertex_descriptor v : vertices(tm))
    {
      const std::size_t k = get(vimap, v);
      m_vertices[k] = v;
      m_points[k] = get(m_vpm, v);
      bb += m_points[k].bbox();
    }
    m_faces.resize(nf);
    m_corner_index.resize(nf);
    m_areas.resize(nf);
    m_normals.resize(nf);
    m_inverse_gram.resize(nf);
    m_neighbors.resize(nf);
    m_total_area = 0.0;
    for(face_descriptor f : faces(tm))
    {
      const std::size_t i = get(m_fimap, f);
      m_faces[i] = f;
      auto h = halfedge(f, tm);
      m_corner_index[i] = {{ std::uint32_t(get(vimap, source(h, tm))), std::uint32_t(get(vimap, target(h, tm))),
                             std::uint32_t(get(vimap, target(next(h, tm), tm))) }};
      const std::array<Point_3, 3> pts = face_points(i);
      const Vector3 a = to_eigen(pts[0]), e1 = to_eigen(pts[1]) - a, e2 = to_eigen(pts[2]) - a;
      const Vector3 cr = e1.cross(e2);
      const double len = cr.norm();
      m_areas[i] = 0.5 * len;
      m_total_area += m_areas[i];
      const double a11 = e1.dot(e1), a12 = e1.dot(e2), a22 = e2.dot(e2);
      const double det = a11 * a22 - a12 * a12;
      const bool degenerate = !(det > 1e-300) || !(len > 0.0);
      m_normals[i] = degenerate ? Vector3(Vector3::Zero()) : Vector3(cr / len);
      m_inverse_gram[i] = degenerate ? std::array<double, 3>{{0.0, 0.0, 0.0}}
                                     : std::array<double, 3>{{a22 / det, -a12 / det, a11 / det}};
      for(int k = 0; k < 3; ++k, h = next(h, tm))
      {
        const auto o = opposite(h, tm);
        m_neighbors[i][k] = is_border(o, tm) ? no_face : std::uint32_t(get(m_fimap, internal::face_of(o, tm)));
      }
    }
    m_bbox_diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin())
                                + CGAL::square(bb.zmax() - bb.zmin()));
    if(nf == 0)
      return;
    m_tree = std::make_shared<Lazy_tree>();
  }

  // The AABB tree is built on the first query that needs it (thread-safe, once): the
  // optimizer projects by walking from a hint face and falls back to the tree only when
  // the walk fails, which is rare, so on large inputs its memory (about 70 bytes per
  // face) is usually never spent.  Likewise the tree builds its distance accelerator (a
  // Kd-tree of the mesh points) only on the first query without a hint.
  const AABB_tree& tree() const
  {
    std::call_once(m_tree->once, [this]() {
      m_tree->tree = std::make_unique<AABB_tree>(faces(*m_tm).first, faces(*m_tm).second, *m_tm, m_vpm);
      m_tree->tree->build();
    });
    return *m_tree->tree;
  }

public:
  /// \param p a point
  /// \return the coordinates of `p` as an Eigen vector (converted with `CGAL::to_double()`)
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
  static constexpr std::uint32_t no_face = std::uint32_t(-1);
  // about 84 bytes per face and 28 per vertex (for a Surface_mesh)
  std::vector<face_descriptor> m_faces;
  std::vector<vertex_descriptor> m_vertices;
  std::vector<Point_3> m_points;                              // by vertex index
  std::vector<std::array<std::uint32_t, 3> > m_corner_index;  // vertex indices of each face
  std::vector<Vector3> m_normals;
  std::vector<double> m_areas;
  std::vector<std::array<double, 3> > m_inverse_gram;         // of the edges (c1 - c0, c2 - c0)
  std::vector<std::array<std::uint32_t, 3> > m_neighbors;     // across edges (c0c1, c1c2, c2c0)
  double m_total_area = 0.0;
  double m_bbox_diagonal = 0.0;
  struct Lazy_tree
  {
    std::once_flag once;
    std::unique_ptr<AABB_tree> tree;
  };
  std::shared_ptr<Lazy_tree> m_tree;   // shared by the copies of the traits
  struct Crossings
  {
    std::once_flag once;
    std::atomic<bool> ready{false};
    std::size_t pairs = 0;
    std::vector<char> crossing;   // per face: whether it crosses another
  };
  std::shared_ptr<Crossings> m_crossings = std::make_shared<Crossings>();
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_TRIANGLE_MESH_SURFACE_TRAITS_H
