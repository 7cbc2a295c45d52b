// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_PLANAR_DOMAIN_TRAITS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_PLANAR_DOMAIN_TRAITS_H

#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <sstream>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A planar domain: a triangulated region of the plane z = 0, possibly non-convex and
/// with holes.  Particles that leave the region are projected back onto its boundary
/// (the closest point of the triangles); metrics are 2x2 tensors, lifted to 3x3 tensors
/// null along z (use `tensor()`), as in the planar format of metric files.  All other
/// members are those of `Triangle_mesh_surface_traits`, from which it derives.
///
/// Pass an object of this class to the second constructor of
/// `CGAL::Anisotropic_particle_remesher`, with `Planar_domain_traits<TriangleMesh>` as its
/// `SurfaceTraits` parameter.
///
/// \cgalModels `AnisotropicRemeshingSurfaceTraits`
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose vertices all have z = 0
/// \tparam GeomTraits a model of `Kernel` (default: deduced from the point type)
/// \tparam VertexPointMap a readable property map from vertices to `GeomTraits::Point_3`
///         (default: the internal vertex point map)
template <typename TriangleMesh, typename GeomTraits = CGAL::Default, typename VertexPointMap = CGAL::Default>
class Planar_domain_traits
  : public Triangle_mesh_surface_traits<TriangleMesh, GeomTraits, VertexPointMap>
{
  typedef Triangle_mesh_surface_traits<TriangleMesh, GeomTraits, VertexPointMap> Base;

public:
  /// builds the projection structures for `tm` and checks that it is planar.
  /// \param tm the domain; it must outlive this object and must not be modified while
  ///        it is in use
  /// \throws Bad_input_error if a vertex of a face has z != 0
  explicit Planar_domain_traits(const TriangleMesh& tm) : Base(tm) { check_planar(); }

  /// the same with an explicit vertex point map and kernel.
  /// \param tm the domain
  /// \param vpm the vertex point map
  /// \param gt the kernel object
  /// \throws Bad_input_error if a vertex of a face has z != 0
  Planar_domain_traits(const TriangleMesh& tm, typename Base::Vertex_point_map vpm,
                       const typename Base::Geom_traits& gt = typename Base::Geom_traits())
    : Base(tm, vpm, gt)
  { check_planar(); }

  /// lifts a planar metric to the 3x3 tensor the remesher uses.
  /// \param m00 the entry (0,0) of the 2x2 tensor
  /// \param m01 the entries (0,1) and (1,0)
  /// \param m11 the entry (1,1)
  /// \return the tensor with the 2x2 block \f$ \begin{bmatrix} m_{00} & m_{01} \\ m_{01} & m_{11} \end{bmatrix} \f$
  ///         and zeros in the last row and column
  static Eigen::Matrix3d tensor(double m00, double m01, double m11)
  {
    return internal::lift_planar_tensor(m00, m01, m11);
  }

private:
  void check_planar() const
  {
    for(std::size_t i = 0; i < this->number_of_faces(); ++i)
      for(const auto& p : this->face_points(i))
        if(CGAL::to_double(p.z()) != 0.0)
        {
          std::ostringstream os;
          os << "a planar domain must lie in the plane z = 0; the vertex (" << p << ") does not";
          throw Bad_input_error(os.str());
        }
  }
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_PLANAR_DOMAIN_TRAITS_H
