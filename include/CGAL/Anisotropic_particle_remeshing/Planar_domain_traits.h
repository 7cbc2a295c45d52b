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
/// \cgalModels `AnisotropicRemeshingSurfaceTraits`
///
/// A planar domain: a triangulated region of the plane z = 0, possibly non-convex and
/// with holes.  Particles that leave the region are projected back onto its boundary
/// (the closest point of the triangles); metrics are 2x2 tensors, lifted to 3x3 tensors
/// null along z (use `tensor()`), as in the planar format of metric files.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose vertices all have z = 0
template <typename TriangleMesh, typename GeomTraits = CGAL::Default, typename VertexPointMap = CGAL::Default>
class Planar_domain_traits
  : public Triangle_mesh_surface_traits<TriangleMesh, GeomTraits, VertexPointMap>
{
  typedef Triangle_mesh_surface_traits<TriangleMesh, GeomTraits, VertexPointMap> Base;

public:
  /// \throws Bad_input_error if a vertex has z != 0
  explicit Planar_domain_traits(const TriangleMesh& tm) : Base(tm) { check_planar(); }

  /// the same with an explicit vertex point map and kernel
  Planar_domain_traits(const TriangleMesh& tm, typename Base::Vertex_point_map vpm,
                       const typename Base::Geom_traits& gt = typename Base::Geom_traits())
    : Base(tm, vpm, gt)
  { check_planar(); }

  /// the 3x3 tensor of the planar metric [m00 m01; m01 m11]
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
