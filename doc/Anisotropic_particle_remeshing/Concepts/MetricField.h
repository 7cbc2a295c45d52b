/*!
\ingroup PkgAnisotropicParticleRemeshingConcepts

The concept `MetricField` describes the anisotropy requested by the user: a field of
symmetric positive semi-definite tensors \f$ \mathbf{M}(\mathbf{x}) \f$ on the input
surface (Sec.\ 2.1 of Zhong et al.\ 2013, Eq.\ 2: \f$ \mathbf{M} = \mathbf{R}^T \mathbf{S}^2 \mathbf{R} \f$).
A mesh conforms to the metric when its triangles, mapped by \f$ \mathbf{M}^{1/2} \f$,
are equilateral with the same area.

\cgalConcept

A tensor is a 3x3 matrix (`Eigen::Matrix3d`) even for a surface: only its restriction to
the tangent plane of the surface at the point is used, \f$ \mathbf{P}\mathbf{M}\mathbf{P} \f$
with \f$ \mathbf{P} = \mathbf{I} - \mathbf{n}\mathbf{n}^T \f$, so the component along the
normal \f$ \mathbf{n} \f$ is arbitrary; the curvature metric of Eq.\ 30 is rank 2 with the
normal as null direction, and a planar domain (a mesh in the plane \f$ z = 0 \f$) uses
tensors that are null along \f$ z \f$.  This restriction must be positive definite: the
remesher throws `CGAL::Anisotropic_particle_remeshing::Bad_input_error`, naming the point
and the tensor, when a tensor evaluated at a particle or at a corner of an input face is
not finite, not symmetric (within \f$ 10^{-9} \f$ of its largest entry), or has a tangent
eigenvalue below \f$ 10^{-12} \f$ times the other one.

The field is evaluated at points given both as a surface location (a face of the input
mesh and barycentric coordinates, see `AnisotropicRemeshingSurfaceTraits::Location`) and
as a point; a model may use either.  It is evaluated at the corners of every input face
(for the embedded area of Eq.\ 26 and the initial density), at every particle after each
move, and at the vertices of the refinement and of the output during the mesh
extraction.  Evaluations are `const` and run concurrently when the remesher is parallel,
so they must be thread-safe.  The remesher keeps a pointer to the field, which is never
copied.

No nested type is required; the models of the package define `Tensor` as
`Eigen::Matrix3d`.

\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Uniform_metric_field`
\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Function_metric_field`
\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Per_vertex_metric_field`
\cgalHasModel `CGAL::Anisotropic_particle_remeshing::Embedding_6d_metric_field`

\sa `AnisotropicRemeshingSurfaceTraits`
*/
class MetricField
{
public:
  /// \name Operations
  /// @{

  /*!
  returns the metric tensor at the point `p` of the surface, whose location is `loc`.

  \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`
  \tparam Point_3 `AnisotropicRemeshingSurfaceTraits::Point_3`
  \param loc the location of `p`: a face of the input mesh and barycentric coordinates
  \param p the point
  \return a tensor implicitly convertible to `Eigen::Matrix3d` (an `Eigen::Matrix3d`, a
          constant reference to one, or an Eigen expression), symmetric, and positive
          definite in the tangent plane at `p`
  */
  template <typename Location, typename Point_3>
  unspecified_type operator()(const Location& loc, const Point_3& p) const;

  /*!
  <b>Optional</b>: returns a root \f$ \mathbf{Q} = \mathbf{S}\mathbf{R} \f$ of the tensor
  at `p` (so that \f$ \mathbf{Q}^T\mathbf{Q} = \mathbf{M} \f$), for a field designed from
  a scaling field \f$ \mathbf{S} \f$ and a rotation field \f$ \mathbf{R} \f$ (Sec.\ 2.1).
  A root is unique only up to a rotation; a smooth \f$ \mathbf{Q} \f$ may differ from
  the symmetric root \f$ \mathbf{Q}' = \sqrt{\mathbf{M}} \f$ that is used when this
  member is absent (Sec.\ 5.1 compares both and finds them equally good; in isotropic
  regions only \f$ \mathbf{Q}' \f$ is well defined).

  The member is detected at compile time.  When it exists the optimizer uses it instead
  of the square root: the root of each particle is restricted to its tangent plane,
  \f$ \mathbf{Q}_i \leftarrow \mathbf{P}_i\mathbf{Q}_i\mathbf{P}_i \f$, the pair root is
  \f$ \mathbf{Q}_{ij} = (\mathbf{Q}_i + \mathbf{Q}_j)/2 \f$ restricted to the mean tangent
  plane, the pair metric is \f$ \mathbf{M}_{ij} = \mathbf{Q}_{ij}^T\mathbf{Q}_{ij} \f$, the
  force of Eq.\ 21 is \f$ \mathbf{Q}_{ij}(\mathbf{x}_i - \mathbf{x}_j) \f$ times the
  Gaussian weight, and steps are mapped back by \f$ \mathbf{Q}_i^{-1} \f$.  `operator()`
  must then return \f$ \mathbf{Q}^T\mathbf{Q} \f$: it is still used by the initialization
  and the mesh extraction.

  \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`
  \tparam Point_3 `AnisotropicRemeshingSurfaceTraits::Point_3`
  \param loc the location of `p`
  \param p the point
  \return a matrix explicitly convertible to `Eigen::Matrix3d`
  */
  template <typename Location, typename Point_3>
  unspecified_type root(const Location& loc, const Point_3& p) const;

  /*!
  <b>Optional</b>, together with `embedding_jacobian()`: returns the image
  \f$ \phi(\mathbf{x}) \f$ of `p` by an explicit embedding of the surface into
  \f$ \mathbb{R}^6 \f$ (Sec.\ 4.4, Eq.\ 28), whose first fundamental form
  \f$ \mathbf{J}^T\mathbf{J} \f$ is what `operator()` must return.

  Both members are detected at compile time (and take precedence over `root()`).  When
  they exist the optimizer uses the exact energy of Eq.\ 7,
  \f$ e^{-|\phi(\mathbf{x}_i) - \phi(\mathbf{x}_j)|^2/(4\sigma^2)} \f$, and its exact
  gradient: the force of Eq.\ 8 mapped back by \f$ \mathbf{J}_i^T \f$ (and by
  \f$ \mathbf{Q}_i^{-1} \f$ with \f$ \mathbf{Q}_i = (\mathbf{J}_i^T\mathbf{J}_i)^{1/2} \f$ to
  the embedding steps); neighbours are searched in a Euclidean ball of the cut-off radius,
  which holds them all since \f$ |\phi(\mathbf{x}) - \phi(\mathbf{y})| \ge |\mathbf{x} - \mathbf{y}| \f$
  is required.  The mesh extraction classifies points by
  \f$ |\phi(\mathbf{y}) - \phi(\mathbf{x}_i)| \f$, refines by the lengths of the chords of
  \f$ \phi \f$ and measures the triangles of its post-pass in \f$ \mathbb{R}^6 \f$.

  \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`
  \tparam Point_3 `AnisotropicRemeshingSurfaceTraits::Point_3`
  \param loc the location of `p`
  \param p the point
  \return an `Eigen::Matrix<double, 6, 1>`, of which the first three coordinates are those of `p`
  */
  template <typename Location, typename Point_3>
  unspecified_type embedding(const Location& loc, const Point_3& p) const;

  /*!
  <b>Optional</b>, together with `embedding()`: returns the Jacobian \f$ \mathbf{J} \f$ of
  the embedding at `p`, acting on displacements in the tangent plane (the plane of the
  face of `loc`).

  \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`
  \tparam Point_3 `AnisotropicRemeshingSurfaceTraits::Point_3`
  \param loc the location of `p`
  \param p the point
  \return an `Eigen::Matrix<double, 6, 3>`
  */
  template <typename Location, typename Point_3>
  unspecified_type embedding_jacobian(const Location& loc, const Point_3& p) const;

  /// @}
};
