/*!
\ingroup PkgAnisotropicParticleRemeshingConcepts

The concept `AnisotropicRemeshingSurfaceTraits` describes the surface on which the
particles live: a triangulated surface (or planar domain) whose faces are numbered
`0 ... number_of_faces()-1`, with the per-face data the energy needs and a
closest-point projection that keeps particles on the surface (last step of
Algorithm 1 in Zhong et al.\ 2013).

\cgalConcept

A point of the surface is given by its `Location`: a face and the barycentric
coordinates of the point in that face, in the order `source(halfedge(f))`,
`target(halfedge(f))`, `target(next(halfedge(f)))` (the convention of
`CGAL::Polygon_mesh_processing::Face_location`).

All queries are `const` and must be thread-safe: the remesher calls them concurrently
when it runs in parallel. A model is built once before the optimization; the underlying
mesh must not change while the model is in use.

Vectors used by the optimizer are Eigen vectors (`Vector3`, that is `Eigen::Vector3d`);
points are the kernel's `Point_3`.

\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Triangle_mesh_surface_traits`

\sa `MetricField`
*/
class AnisotropicRemeshingSurfaceTraits
{
public:
  /// \name Types
  /// @{

  /// the triangle mesh type, a model of `FaceListGraph`
  typedef unspecified_type Triangle_mesh;
  /// a model of `Kernel`
  typedef unspecified_type Geom_traits;
  /// a readable property map from `vertex_descriptor` to `Point_3`
  typedef unspecified_type Vertex_point_map;
  /// the number type of `Geom_traits`
  typedef unspecified_type FT;
  /// `Geom_traits::Point_3`
  typedef unspecified_type Point_3;
  /// `Geom_traits::Vector_3`
  typedef unspecified_type Vector_3;
  /// `boost::graph_traits<Triangle_mesh>::%face_descriptor`
  typedef unspecified_type face_descriptor;
  /// `boost::graph_traits<Triangle_mesh>::%vertex_descriptor`
  typedef unspecified_type vertex_descriptor;
  /// a face and barycentric coordinates: `std::pair<face_descriptor, std::array<double, 3> >`
  /// (`CGAL::Anisotropic_particle_remeshing::Surface_location<Triangle_mesh>`)
  typedef unspecified_type Location;
  /// `Eigen::Vector3d`
  typedef unspecified_type Vector3;

  /// @}

  /// \name Access
  /// @{

  /// the input mesh
  const Triangle_mesh& mesh() const;
  /// the kernel object
  const Geom_traits& geom_traits() const;
  /// the vertex point map
  Vertex_point_map vertex_point_map() const;
  /// the number of faces
  std::size_t number_of_faces() const;
  /// the `i`-th face
  face_descriptor face(std::size_t i) const;
  /// the index of face `f`, the inverse of `face()`
  std::size_t face_index(face_descriptor f) const;
  /// the area of the `i`-th face
  double face_area(std::size_t i) const;
  /// the unit normal of the `i`-th face (the zero vector for a degenerate face)
  const Vector3& face_normal(std::size_t i) const;
  /// the three corners of the `i`-th face, in the order of the barycentric coordinates
  const std::array<Point_3, 3>& face_points(std::size_t i) const;
  /// the three vertices of the `i`-th face, in the order of the barycentric coordinates
  const std::array<vertex_descriptor, 3>& face_vertices(std::size_t i) const;
  /// the total area of the surface
  double area() const;
  /// the length of the diagonal of the bounding box of the surface
  double bbox_diagonal() const;
  /// converts a point to an Eigen vector
  static Vector3 to_eigen(const Point_3& p);

  /// @}

  /// \name Geometric Queries
  /// @{

  /// the unit normal of the surface at `loc`
  const Vector3& normal(const Location& loc) const;
  /// the point at `loc`
  Point_3 point(const Location& loc) const;
  /// the location in face `f` of the projection of `p` onto the plane of `f`
  Location locate_in_face(const Point_3& p, face_descriptor f) const;
  /// the closest point of the surface to `q`, with its location
  std::pair<Point_3, Location> project(const Point_3& q) const;
  /// the same as `project(q)`, where `hint` is a point of the surface close to the
  /// answer (for example the previous position of the particle)
  std::pair<Point_3, Location> project(const Point_3& q, const Point_3& hint) const;
  /// the squared distance from `q` to the surface
  double squared_distance(const Point_3& q) const;
  /// `v` minus its component along the normal at `loc` (Eq.\ 27)
  Vector3 tangent_projection(const Vector3& v, const Location& loc) const;

  /// @}
};
