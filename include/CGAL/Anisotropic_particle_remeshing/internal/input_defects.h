// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INPUT_DEFECTS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INPUT_DEFECTS_H

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <cstdio>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Whether a surface traits class gives access to its triangle mesh (mesh() and
// vertex_point_map(), as Triangle_mesh_surface_traits does).
template <typename Traits, typename = void>
struct Has_mesh : std::false_type {};
template <typename Traits>
struct Has_mesh<Traits, std::void_t<decltype(std::declval<const Traits&>().mesh()),
                                    decltype(std::declval<const Traits&>().vertex_point_map())> >
  : std::true_type {};

// What may have made an extraction fail that is not the extraction's fault: a sentence on
// the self-intersections of the input (CGAL's Polygon_mesh_processing::self_intersections()),
// empty if there is none.  It states the fact, not a cause: camel's 20 pairs are far from
// where its 6D run at 4,000 vertices fails.  Near a self-intersection the closest point of the input is on
// either sheet, so no output can be both embedded like the input and oriented like it at
// the closest point (CGAL's `man`: 848 pairs of faces where hands and arms go through the
// body, exactly where the topology control inserts particles without end).  Run only
// after a failure: it costs a full self-intersection test (0.12 s for 75,000 faces).
template <typename ConcurrencyTag, typename SurfaceTraits>
std::string self_intersection_note(const SurfaceTraits& surface)
{
  if constexpr(!Has_mesh<SurfaceTraits>::value)
    return std::string();
  else
  {
    const auto& tm = surface.mesh();
    typedef std::remove_cv_t<std::remove_reference_t<decltype(tm)> > Mesh;
    typedef typename boost::graph_traits<Mesh>::face_descriptor face_descriptor;
    const auto vpm = surface.vertex_point_map();
    std::vector<std::pair<face_descriptor, face_descriptor> > pairs;
    CGAL::Polygon_mesh_processing::self_intersections<ConcurrencyTag>(
      tm, std::back_inserter(pairs), CGAL::parameters::vertex_point_map(vpm));
    if(pairs.empty())
      return std::string();
    // the centroid of the first face of the first pair (the order of CGAL's output)
    double c[3] = {0.0, 0.0, 0.0};
    for(auto v : vertices_around_face(halfedge(pairs.front().first, tm), tm))
    {
      const auto& p = get(vpm, v);
      c[0] += CGAL::to_double(p.x()) / 3.0; c[1] += CGAL::to_double(p.y()) / 3.0; c[2] += CGAL::to_double(p.z()) / 3.0;
    }
    char where[128];
    std::snprintf(where, sizeof(where), "(%.6g, %.6g, %.6g)", c[0], c[1], c[2]);
    return "note: the input self-intersects (" + std::to_string(pairs.size()) + " pairs of faces, one near "
           + where + "), and near a self-intersection no mesh can keep both the input's topology and "
             "its orientation";
  }
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INPUT_DEFECTS_H
