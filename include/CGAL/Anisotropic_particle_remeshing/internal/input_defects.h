// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INPUT_DEFECTS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INPUT_DEFECTS_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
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
    // the centroid of the face of smallest index among the pairs (CGAL's order depends on
    // the threads: the message must not)
    const auto fim = CGAL::get_initialized_face_index_map(tm);
    face_descriptor first = pairs.front().first;
    for(const auto& pr : pairs)
      for(const face_descriptor f : {pr.first, pr.second})
        if(get(fim, f) < get(fim, first)) first = f;
    double c[3] = {0.0, 0.0, 0.0};
    for(auto v : vertices_around_face(halfedge(first, tm), tm))
    {
      const auto& p = get(vpm, v);
      c[0] += CGAL::to_double(p.x()) / 3.0; c[1] += CGAL::to_double(p.y()) / 3.0; c[2] += CGAL::to_double(p.z()) / 3.0;
    }
    char where[128];
    std::snprintf(where, sizeof(where), "(%.6g, %.6g, %.6g)", c[0], c[1], c[2]);
    const std::string count = pairs.size() == 1 ? std::string("1 pair of faces, near ")
                                                : std::to_string(pairs.size()) + " pairs of faces, one near ";
    return "note: the input self-intersects (" + count + where + "), and near a self-intersection no mesh "
           "can keep both the input's topology and its orientation";
  }
}

// Another fact worth stating after a failure at `p` (Extraction_statistics::failure_point):
// how close the surface comes back there facing the other way.  From the closest point c
// of the surface to `p`, with normal n, the distance to the nearest face whose normal m has
// m . n < 0 (faces found by a box query of CGAL's AABB tree, built here: this runs after a
// failure only): the other side of a thin part, of a slit, or of a rim sharper than 90
// degrees.  A sentence when that is closer than 1 % of the bounding-box diagonal, else
// empty.  (camel, 6D, 4,000 vertices, fails in the corners of its mouth, where the lips
// come within 0.00064 of each other; its self-intersections are elsewhere.)
template <typename SurfaceTraits>
std::string thin_part_note(const SurfaceTraits& surface, const std::array<double, 3>& p)
{
  if constexpr(!Has_mesh<SurfaceTraits>::value)
    return std::string();
  else
  {
    const auto& tm = surface.mesh();
    typedef std::remove_cv_t<std::remove_reference_t<decltype(tm)> > Mesh;
    typedef std::remove_cv_t<std::remove_reference_t<decltype(surface.vertex_point_map())> > Vpm;
    typedef typename boost::property_traits<Vpm>::value_type Point;
    typedef typename CGAL::Kernel_traits<Point>::Kernel K;
    typedef CGAL::AABB_face_graph_triangle_primitive<Mesh, Vpm> Primitive;
    typedef CGAL::AABB_tree<AABB_traits_t<K, Primitive> > Tree;
    const Vpm vpm = surface.vertex_point_map();
    const double diagonal = surface.bbox_diagonal(), radius = 0.01 * diagonal;
    const auto closest = surface.project(typename SurfaceTraits::Point_3(p[0], p[1], p[2]));
    const auto n = surface.normal(closest.second);
    const Point c(closest.first.x(), closest.first.y(), closest.first.z());
    const typename K::Vector_3 nc(n.x(), n.y(), n.z());
    Tree tree(faces(tm).first, faces(tm).second, tm, vpm);
    const double x = CGAL::to_double(c.x()), y = CGAL::to_double(c.y()), z = CGAL::to_double(c.z());
    std::vector<typename Tree::Primitive_id> near;
    tree.all_intersected_primitives(CGAL::Bbox_3(x - radius, y - radius, z - radius, x + radius, y + radius, z + radius),
                                    std::back_inserter(near));
    double gap = std::numeric_limits<double>::infinity();
    for(const auto f : near)
    {
      const auto m = CGAL::Polygon_mesh_processing::compute_face_normal(f, tm, CGAL::parameters::vertex_point_map(vpm));
      if(!(CGAL::to_double(m * nc) < 0.0)) continue;
      const auto h = halfedge(f, tm);
      const typename K::Triangle_3 t(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
      if(t.is_degenerate()) continue;
      gap = std::min(gap, std::sqrt(CGAL::to_double(CGAL::squared_distance(c, t))));
    }
    if(!(gap < radius)) return std::string();
    char text[200];
    std::snprintf(text, sizeof(text), "note: there the surface comes back facing the other way %.3g away "
                  "(%.3g %% of its bounding-box diagonal: a thin part, a slit or a sharp rim)", gap, 100.0 * gap / diagonal);
    return text;
  }
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INPUT_DEFECTS_H
