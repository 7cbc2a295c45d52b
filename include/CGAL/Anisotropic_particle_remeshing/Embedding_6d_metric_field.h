// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_EMBEDDING_6D_METRIC_FIELD_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_EMBEDDING_6D_METRIC_FIELD_H

#include <CGAL/Anisotropic_particle_remeshing/Curvature_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The 6D curvature-adaptive embedding of Sec.\ 4.4 (after L&eacute;vy and Bonneel 2012):
/// \f$ \phi(\mathbf{x}) = [\mathbf{x}, s\,\mathbf{n}(\mathbf{x})] \in \mathbb{R}^6 \f$ (Eq.\ 28),
/// with \f$ \mathbf{n} \f$ the unit vertex normals of
/// `CGAL::Polygon_mesh_processing::compute_vertex_normals()`, smoothed (a few Laplacian
/// steps over the 1-rings), interpolated barycentrically in each
/// face.  They are not renormalized, so \f$ \phi \f$ is affine on each face and
/// \f$ \phi(\Omega) \f$ is the triangle mesh of \f$ \mathbb{R}^6 \f$ with the vertices
/// \f$ [\mathbf{v}, s\,\mathbf{n}_v] \f$, as in L&eacute;vy and Bonneel: renormalizing
/// makes the Jacobian blow up as \f$ 1/|\sum_k b_k \mathbf{n}_k| \f$ on faces whose
/// vertex normals diverge (folds of scanned meshes; camel: tangent eigenvalues of
/// 25,000 and no valid dual).  A uniform sampling of \f$ \phi(\Omega) \f$ is dense where
/// the surface bends, and stretched along the direction of least curvature, by an amount
/// set by \f$ s \f$ (a length: on a sphere of radius \f$ R \f$ distances grow by
/// \f$ \sqrt{1 + s^2/R^2} \f$).
///
/// As a `MetricField` it returns the first fundamental form of \f$ \phi \f$,
/// \f$ \mathbf{M} = \mathbf{J}^T\mathbf{J} = \mathbf{P} + s^2\,\mathbf{D}^T\mathbf{D} \f$ with
/// \f$ \mathbf{J} = [\mathbf{P}; s\mathbf{D}] \f$ the Jacobian of \f$ \phi \f$ on the face plane,
/// \f$ \mathbf{P} \f$ the tangent projector of the face and
/// \f$ \mathbf{D} = d\mathbf{n}/d\mathbf{x} = \sum_k \mathbf{n}_k \nabla b_k^T \f$, constant on the face;
/// this serves the initial density, the kernel width (the embedded area is the area of
/// \f$ \phi(\Omega) \f$) and the post-pass of the extraction.  Because it also provides
/// `embedding()` and `embedding_jacobian()` (see `MetricField`), the optimizer uses the
/// exact energy of Eq.\ 7 and force of Eq.\ 8 in \f$ \mathbb{R}^6 \f$ instead of their
/// approximations of Eqs.\ 12 and 21, and the restricted Voronoi diagram uses the distance
/// \f$ |\phi(\mathbf{y}) - \phi(\mathbf{x}_i)| \f$.  Measure its results with
/// `compute_mesh_quality_6d()`.
///
/// \cgalModels `MetricField`
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
template <typename TriangleMesh>
class Embedding_6d_metric_field
{
public:
  /// the tensor type
  typedef Eigen::Matrix3d Tensor;
  /// a point of \f$ \mathbb{R}^6 \f$
  typedef Eigen::Matrix<double, 6, 1> Vector_6;
  /// the Jacobian of the embedding, a 6x3 matrix acting on displacements in the face plane
  typedef Eigen::Matrix<double, 6, 3> Jacobian;

  /// builds the embedding of `tm` with the scale `s` of the normals.
  /// \tparam NamedParameters a sequence of named parameters
  /// \param tm the mesh whose faces the locations refer to, normally the input of the
  ///        remesher; it must outlive the field
  /// \param s the factor of the normals in Eq.\ 28, in units of length
  /// \param normal_smoothing_iterations Laplacian steps applied to the vertex normals,
  ///        each replacing a normal by the normalized sum of itself and its 1-ring
  ///        neighbours: the noise of scanned meshes otherwise makes cliffs in
  ///        \f$ \phi(\Omega) \f$ on small faces (\cgal's camel, 4,000 vertices,
  ///        \f$ s \f$ = 0.03 times the bounding-box diagonal: no valid dual with 0 or 3
  ///        steps, 2 inserted particles with 10; dino: 104 inserted with 10, none valid
  ///        with 5).  Fewer steps follow sharp creases more closely (fandisk: Hausdorff
  ///        distance 0.63 % of the diagonal with 5 steps, 0.74 % with 10)
  /// \param np optional `vertex_point_map` and `geom_traits` (as for
  ///        `CGAL::Polygon_mesh_processing::compute_vertex_normals()`)
  /// \throws Bad_input_error if `s` is not positive and finite, or a vertex normal is undefined
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Embedding_6d_metric_field(const TriangleMesh& tm, double s, unsigned int normal_smoothing_iterations = 10,
                            const NamedParameters& np = CGAL::parameters::default_values())
    : m_s(s), m_fimap(CGAL::get_initialized_face_index_map(tm))
  {
    if(!(s > 0.0) || !std::isfinite(s))
      throw Bad_input_error("the scale s of the 6D embedding must be positive and finite, not "
                            + std::to_string(s));
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
    const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                     get_const_property_map(CGAL::vertex_point, tm));
    const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
    auto data = std::make_shared<Data>();
    data->vertex_normal = internal::unit_vertex_normals_in_index_order(tm, np);
    data->face.resize(num_faces(tm));
    std::vector<std::array<internal::Vector3, 3> > gradient(num_faces(tm));   // until dn is known
    for(auto f : faces(tm))
    {
      Face& F = data->face[get(m_fimap, f)];
      const auto h = halfedge(f, tm);
      const std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3> v =
        {{ source(h, tm), target(h, tm), target(next(h, tm), tm) }};
      std::array<internal::Vector3, 3> p;
      for(int k = 0; k < 3; ++k)
      {
        F.corner[k] = std::uint32_t(get(vimap, v[k]));
        p[k] = internal::kernel_vector_to_eigen(get(vpm, v[k]) - CGAL::ORIGIN);
        if(data->vertex_normal[F.corner[k]].squaredNorm() == 0.0)
          throw Bad_input_error("the 6D embedding needs a normal at every vertex; vertex "
                                + std::to_string(F.corner[k]) + " has none (degenerate faces around it)");
      }
      init_face(F, gradient[get(m_fimap, f)], p);
    }
    smooth_normals(tm, vimap, normal_smoothing_iterations, data->vertex_normal);
    for(std::size_t i = 0; i < data->face.size(); ++i)
      init_normal_derivative(data->face[i], gradient[i], data->vertex_normal);
    m_data = data;
  }

  /// \return the scale \f$ s \f$ of the normals
  double scale() const { return m_s; }

  /// returns the first fundamental form of the embedding at `loc`.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`, whose face is a face of `tm`
  /// \tparam Point `AnisotropicRemeshingSurfaceTraits::Point_3`
  /// \param loc the location: a face of `tm` and barycentric coordinates
  /// \param p the point at `loc`
  /// \return \f$ \mathbf{J}^T\mathbf{J} \f$, constant on the face and null along its normal
  template <typename Location, typename Point>
  Tensor operator()(const Location& loc, const Point& p) const
  {
    const Jacobian J = embedding_jacobian(loc, p);
    return J.transpose() * J;
  }

  /// the image of a point by the embedding.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`, whose face is a face of `tm`
  /// \tparam Point `AnisotropicRemeshingSurfaceTraits::Point_3`
  /// \param loc the location of `p`
  /// \param p the point
  /// \return \f$ \phi(\mathbf{x}) = [\mathbf{x}, s\,\mathbf{n}(\mathbf{x})] \f$ (Eq.\ 28)
  template <typename Location, typename Point>
  Vector_6 embedding(const Location& loc, const Point& p) const
  {
    Vector_6 phi;
    phi << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()),
           m_s * interpolated_normal(loc);
    return phi;
  }

  /// the derivative of the embedding.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`, whose face is a face of `tm`
  /// \tparam Point `AnisotropicRemeshingSurfaceTraits::Point_3`
  /// \param loc the location
  /// \return the Jacobian \f$ [\mathbf{P}; s\,d\mathbf{n}/d\mathbf{x}] \f$ of \f$ \phi \f$ at
  ///         `loc` on displacements in the plane of its face (null along the face normal)
  template <typename Location, typename Point>
  Jacobian embedding_jacobian(const Location& loc, const Point&) const
  {
    const Face& F = m_data->face[get(m_fimap, loc.first)];
    Jacobian J;
    J.template topRows<3>() = internal::tangent_projector(F.normal);
    J.template bottomRows<3>() = m_s * F.dn;
    return J;
  }

  /// the normal part of the embedding, divided by \f$ s \f$.
  /// \tparam Location `AnisotropicRemeshingSurfaceTraits::Location`, whose face is a face of `tm`
  /// \param loc the location
  /// \return the interpolated normal \f$ \mathbf{n} = \sum_k b_k \mathbf{n}_k \f$ at `loc`
  ///         (of length at most 1), with the smoothed unit vertex normals \f$ \mathbf{n}_k \f$
  template <typename Location>
  internal::Vector3 interpolated_normal(const Location& loc) const
  {
    const Face& F = m_data->face[get(m_fimap, loc.first)];
    const std::vector<internal::Vector3>& vn = m_data->vertex_normal;
    const auto& b = loc.second;
    return b[0] * vn[F.corner[0]] + b[1] * vn[F.corner[1]] + b[2] * vn[F.corner[2]];
  }

private:
  struct Face
  {
    std::array<std::uint32_t, 3> corner;
    // dn/dx, constant on the face: n = sum_k b_k n_k, so dn = sum_k n_k (grad b_k . dx).
    // Stored rather than rebuilt from the gradients at every call of
    // embedding_jacobian(), which reads the three vertex normals (6D mode, 50,000
    // particles on the 1,036,800-triangle cyclide: 17 % of the run in that function)
    internal::Matrix3 dn;
    internal::Vector3 normal;                    // unit (zero for a degenerate face)
  };
  struct Data
  {
    std::vector<internal::Vector3> vertex_normal;
    std::vector<Face> face;
  };

  // Jacobi steps n_v <- normalize(n_v + sum of the 1-ring normals): deterministic
  template <typename VertexIndexMap>
  static void smooth_normals(const TriangleMesh& tm, VertexIndexMap vimap, unsigned int iterations,
                             std::vector<internal::Vector3>& normals)
  {
    if(iterations == 0) return;
    const internal::Vertex_ring_adjacency adj =
      internal::vertex_ring_adjacency(tm, internal::vertices_in_index_order(tm), vimap);
    std::vector<internal::Vector3> next(normals.size());
    for(unsigned int it = 0; it < iterations; ++it)
    {
      for(std::size_t i = 0; i < normals.size(); ++i)
      {
        internal::Vector3 sum = normals[i];
        for(std::size_t k = adj.offsets[i]; k < adj.offsets[i + 1]; ++k) sum += normals[adj.neighbours[k]];
        const double l = sum.norm();
        next[i] = l > 0.0 ? internal::Vector3(sum / l) : normals[i];
      }
      normals.swap(next);
    }
  }

  // grad b_k = n_f x (p_{k+2} - p_{k+1}) / (2 A): it points from the opposite edge to
  // corner k and has length 1 / (height of k)
  static void init_face(Face& F, std::array<internal::Vector3, 3>& gradient, const std::array<internal::Vector3, 3>& p)
  {
    const internal::Vector3 c = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twice_area = c.norm();
    F.normal = twice_area > 0.0 ? internal::Vector3(c / twice_area) : internal::Vector3::Zero();
    for(int k = 0; k < 3; ++k)
      gradient[k] = twice_area > 0.0
                  ? internal::Vector3(F.normal.cross(p[(k + 2) % 3] - p[(k + 1) % 3]) / twice_area)
                  : internal::Vector3::Zero();
  }

  // dn = sum_k n_k grad b_k^T with the smoothed vertex normals (the derivative of the
  // normal part of Eq. 28 on the face)
  static void init_normal_derivative(Face& F, const std::array<internal::Vector3, 3>& gradient,
                                     const std::vector<internal::Vector3>& vertex_normal)
  {
    F.dn = internal::Matrix3::Zero();
    for(int k = 0; k < 3; ++k)
      F.dn += vertex_normal[F.corner[k]] * gradient[k].transpose();
  }

  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;
  double m_s;
  Face_index_map m_fimap;
  std::shared_ptr<const Data> m_data;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_EMBEDDING_6D_METRIC_FIELD_H
