/*!
\ingroup PkgAnisotropicParticleRemeshingConcepts

The concept `AnisotropicRemeshingSurfaceTraits` describes the surface on which the
particles live: a triangulated surface (or planar domain) whose faces are numbered
`0 ... number_of_faces()-1`, with the per-face data the energy needs and a
closest-point projection that keeps particles on the surface (last step of
Algorithm 1 in Zhong et al.\ 2013).  It is the `SurfaceTraits` parameter of
`CGAL::Anisotropic_particle_remesher`.

\cgalConcept

A point of the surface is given by its `Location`: a face and the barycentric
coordinates of the point in that face, in the order `source(halfedge(f))`,
`target(halfedge(f))`, `target(next(halfedge(f)))` (the convention of
`CGAL::Polygon_mesh_processing::Face_location`).  The metric field is evaluated at such
locations, so a metric field that reads the face (for example
`CGAL::Anisotropic_particle_remeshing::Per_vertex_metric_field`) must be built on the
same mesh.

The mesh extraction walks the mesh returned by `mesh()` (halfedges, opposite halfedges,
borders, faces and vertices through `boost::graph_traits`), numbers its vertices with
`CGAL::get_initialized_vertex_index_map()` and reads their points with
`vertex_point_map()`: the faces of `number_of_faces()` must be those of that mesh.

All queries are `const` and must be thread-safe: the remesher calls them concurrently
when it runs in parallel.  A model is built once before the optimization; the underlying
mesh must not change while the model is in use.

Vectors used by the optimizer are Eigen vectors (`Eigen::Vector3d`); points are the
kernel's `Point_3`.

The list below is what the remesher uses; the model
`CGAL::Anisotropic_particle_remeshing::Triangle_mesh_surface_traits` offers more.

\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Triangle_mesh_surface_traits`
\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Planar_domain_traits`

\sa `MetricField`
*/
class AnisotropicRemeshingSurfaceTraits
{
public:
  /// \name Types
  /// @{

  /// a point type with `x()`, `y()`, `z()` convertible to `double` with
  /// `CGAL::to_double()`, constructible from three `double`s and writable to a
  /// `std::ostream` (for error messages); `Kernel::Point_3` for a \cgal kernel
  typedef unspecified_type Point_3;
  /// `boost::graph_traits<Triangle_mesh>::%face_descriptor` of the mesh returned by `mesh()`
  typedef unspecified_type face_descriptor;
  /// a face and barycentric coordinates: `std::pair<face_descriptor, std::array<double, 3> >`,
  /// that is `CGAL::Anisotropic_particle_remeshing::Surface_location<Triangle_mesh>`
  typedef unspecified_type Location;

  /// @}

  /// \name Creation
  /// @{

  /// builds the surface of the triangle mesh `tm`.  Required only by the constructor of
  /// `CGAL::Anisotropic_particle_remesher` that takes a mesh; the other one takes a
  /// model built by the caller.
  /// \param tm the triangle mesh, which must outlive the object
  template <typename TriangleMesh>
  AnisotropicRemeshingSurfaceTraits(const TriangleMesh& tm);

  /// @}

  /// \name Access
  /// @{

  /// \return the input mesh, a model of `FaceListGraph` and `HalfedgeListGraph` with
  ///         triangle faces
  const unspecified_type& mesh() const;
  /// \return a readable property map from the vertices of `mesh()` to `Point_3`
  unspecified_type vertex_point_map() const;
  /// \return the number of faces
  std::size_t number_of_faces() const;
  /// \param i a face number, `0 <= i < number_of_faces()`
  /// \return the `i`-th face
  face_descriptor face(std::size_t i) const;
  /// \param f a face of `mesh()`
  /// \return the number of face `f`, the inverse of `face()`
  std::size_t face_index(face_descriptor f) const;
  /// \param i a face number
  /// \return the area of the `i`-th face
  double face_area(std::size_t i) const;
  /// \param i a face number
  /// \return the unit normal of the `i`-th face, the zero vector for a degenerate face
  ///         (such a face gets no particle and no embedded area); the reference must stay
  ///         valid as long as the traits object
  const Eigen::Vector3d& face_normal(std::size_t i) const;
  /// \param i a face number
  /// \return the three corners of the `i`-th face, in the order of the barycentric
  ///         coordinates (a `std::array<Point_3, 3>`, or a constant reference to one)
  std::array<Point_3, 3> face_points(std::size_t i) const;
  /// \return the length of the diagonal of the bounding box of the surface (the scale
  ///         of the tolerance under which two particles count as coincident)
  double bbox_diagonal() const;
  /// \param p a point
  /// \return the coordinates of `p` as an Eigen vector
  static Eigen::Vector3d to_eigen(const Point_3& p);

  /// @}

  /// \name Geometric Queries
  /// @{

  /// \param loc a location on the surface
  /// \return the unit normal of the surface at `loc` (an `Eigen::Vector3d`, or a constant
  ///         reference to one); its tangent plane is the one of Eq.\ 27 and of the metric
  ///         restriction
  const Eigen::Vector3d& normal(const Location& loc) const;
  /// \param loc a location on the surface
  /// \return the point at `loc`
  Point_3 point(const Location& loc) const;
  /// \param q a point
  /// \return the closest point of the surface to `q`, with its location
  std::pair<Point_3, Location> project(const Point_3& q) const;
  /// the same as `project(q)`, where `hint` is a location on the surface close to the
  /// answer (the previous location of a moving particle).  A model may return a local
  /// closest point near `hint` rather than the global one, which keeps a particle on its
  /// sheet where two parts of the surface come close.
  /// \param q a point
  /// \param hint a location close to the answer
  /// \return the closest point of the surface to `q` near `hint`, with its location
  std::pair<Point_3, Location> project(const Point_3& q, const Location& hint) const;

  /// @}
};
