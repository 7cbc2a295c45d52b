// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_FEATURE_CONFORMITY_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_FEATURE_CONFORMITY_H

#include <CGAL/Anisotropic_particle_remeshing/Triangle_mesh_surface_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Surface_features.h>

#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// How closely a mesh follows the features of another (`compute_feature_conformity()`);
/// distances are in percent of the bounding-box diagonal of the input.
struct Feature_conformity
{
  /// number of feature edges of the input (borders and sharp edges)
  std::size_t feature_edges = 0;
  /// number of corners of the input's features
  std::size_t corners = 0;
  /// largest distance from a point of an input feature edge to the nearest edge of the
  /// output (the edges are sampled at 16 points each, their ends included)
  double max_feature_distance = 0.0;
  /// the point of an input feature edge where it is reached
  std::array<double, 3> farthest_feature_point = {{0.0, 0.0, 0.0}};
  /// mean of the same over the samples
  double mean_feature_distance = 0.0;
  /// largest distance from an input corner to the nearest output vertex
  double max_corner_distance = 0.0;
  /// the area of the output over the area of the input (1 for a planar domain whose
  /// boundary is kept)
  double area_ratio = 0.0;
};

namespace internal {

/// the conformity of `output` to the features `F` of `input` (Surface_features.h)
template <typename TriangleMesh, typename OutputMesh>
Feature_conformity feature_conformity(const TriangleMesh& input, const Surface_features& F, const OutputMesh& output)
{
  typedef Triangle_mesh_surface_traits<TriangleMesh> Traits;
  typedef typename Traits::Geom_traits K;
  typedef typename K::Point_3 Point;
  typedef typename K::Segment_3 Segment;
  typedef typename std::vector<Segment>::const_iterator Iterator;
  typedef internal::AABB_segment_primitive_t<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<internal::AABB_traits_t<K, Primitive> > Tree;

  Feature_conformity r;
  const Traits in(input);
  const double diag = in.bbox_diagonal();
  const double to_percent = diag > 0.0 ? 100.0 / diag : 0.0;
  const auto& opm = get(CGAL::vertex_point, output);
  double out_area = 0.0;
  for(auto f : faces(output))
  {
    const auto h = halfedge(f, output);
    out_area += std::sqrt(CGAL::to_double(CGAL::squared_area(get(opm, source(h, output)), get(opm, target(h, output)),
                                                             get(opm, target(next(h, output), output)))));
  }
  r.area_ratio = in.area() > 0.0 ? out_area / in.area() : 0.0;
  std::vector<Segment> segments;
  for(auto e : edges(output))
    segments.emplace_back(get(opm, source(e, output)), get(opm, target(e, output)));
  if(segments.empty()) return r;
  Tree tree(segments.begin(), segments.end());
  tree.accelerate_distance_queries();
  const auto& vpm = get(CGAL::vertex_point, input);
  std::vector<Point> in_points;
  for(auto v : vertices(input)) in_points.push_back(get(vpm, v));
  double sum = 0.0;
  std::size_t samples = 0;
  for(const internal::Feature_curve& c : F.curves)
    for(std::size_t i = 0; i + 1 < c.vertices.size(); ++i)
    {
      ++r.feature_edges;
      const Point& a = in_points[std::size_t(c.vertices[i])];
      const Point& b = in_points[std::size_t(c.vertices[i + 1])];
      for(int k = 0; k <= 15; ++k)
      {
        const double t = k / 15.0;
        const Point p = CGAL::barycenter(a, 1.0 - t, b, t);
        const double d = std::sqrt(CGAL::to_double(tree.squared_distance(p))) * to_percent;
        if(d > r.max_feature_distance)
        {
          r.max_feature_distance = d;
          r.farthest_feature_point = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
        }
        sum += d;
        ++samples;
      }
    }
  r.mean_feature_distance = samples > 0 ? sum / double(samples) : 0.0;
  for(std::size_t a = 0; a < F.anchors.size(); ++a)
  {
    if(!F.anchor_is_corner[a]) continue;
    ++r.corners;
    const Point& p = in_points[std::size_t(F.anchors[a])];
    double best = std::numeric_limits<double>::infinity();
    for(auto v : vertices(output))
      best = std::min(best, CGAL::to_double(CGAL::squared_distance(p, get(opm, v))));
    r.max_corner_distance = std::max(r.max_corner_distance, std::sqrt(best) * to_percent);
  }
  return r;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// measures how `output` follows the features of `input`: its borders and its edges whose
/// dihedral angle exceeds `sharp_angle` degrees (as `CGAL::Polygon_mesh_processing::detect_sharp_edges()`
/// finds them), and their corners (vertices of feature degree other than 2 and vertices where a
/// feature curve turns by more than `sharp_angle`), the definitions the remesher uses.  Every
/// sharp edge counts here, also the short chains that the remesher leaves out as noise;
/// `Anisotropic_particle_remesher::feature_conformity()` measures against the features the
/// remesher kept.
/// \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
/// \param input the input surface
/// \param output the remeshed surface
/// \param sharp_angle the dihedral angle of a sharp edge, in degrees (180: borders only)
template <typename TriangleMesh>
Feature_conformity compute_feature_conformity(const TriangleMesh& input, const TriangleMesh& output,
                                              double sharp_angle = 60.0)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  internal::Feature_settings settings;
  settings.sharp_angle = sharp_angle;
  internal::Surface_features F;
  internal::detect_features(Triangle_mesh_surface_traits<TriangleMesh>(input), settings,
                            CGAL::Static_boolean_property_map<edge_descriptor, false>(),
                            CGAL::Static_boolean_property_map<vertex_descriptor, false>(), F);
  return internal::feature_conformity(input, F, output);
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_FEATURE_CONFORMITY_H
