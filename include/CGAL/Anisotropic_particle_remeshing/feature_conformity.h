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
#include <set>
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

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The triangles that an acute corner of the features forces (see
/// `compute_acute_corners()`).  At an input corner every output triangle between two
/// consecutive output feature edges shares the corner's angle there: in a sector of the
/// corner narrower than the bound, a small angle is the price of keeping the features,
/// and quality figures can be read with and without those triangles.
struct Acute_corners
{
  /// number of output vertices at input corners
  std::size_t corner_vertices = 0;
  /// number of sectors of those vertices (between consecutive output feature edges)
  /// whose angle is below the bound
  std::size_t acute_sectors = 0;
  /// the smallest angle of a corner sector, in degrees (180 when there is no corner)
  double min_sector_angle_deg = 180.0;
  /// per output face (face index): 1 if it lies in an acute sector
  std::vector<char> forced_faces;
  /// number of faces with `forced_faces` set
  std::size_t number_of_forced_faces = 0;
};

namespace internal {

/// an AABB tree of the segments of a `std::vector<K::Segment_3>`, for distances to polylines
template <typename K>
using Segment_tree = CGAL::AABB_tree<AABB_traits_t<
  K, AABB_segment_primitive_t<K, typename std::vector<typename K::Segment_3>::const_iterator> > >;

/// the conformity of `output` to the features `F` of `input` (Surface_features.h)
template <typename TriangleMesh, typename OutputMesh>
Feature_conformity feature_conformity(const TriangleMesh& input, const Surface_features& F, const OutputMesh& output)
{
  typedef Triangle_mesh_surface_traits<TriangleMesh> Traits;
  typedef typename Traits::Geom_traits K;
  typedef typename K::Point_3 Point;
  typedef typename K::Segment_3 Segment;
  typedef Segment_tree<K> Tree;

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

/// the features of `input` as the remesher defines them (borders, edges of a dihedral angle
/// above `sharp_angle`, their corners), every sharp chain kept (no length to prune with)
template <typename TriangleMesh>
Surface_features every_sharp_feature(const TriangleMesh& input, double sharp_angle)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Feature_settings settings;
  settings.sharp_angle = sharp_angle;
  Surface_features F;
  detect_features(Triangle_mesh_surface_traits<TriangleMesh>(input), settings,
                  CGAL::Static_boolean_property_map<edge_descriptor, false>(),
                  CGAL::Static_boolean_property_map<vertex_descriptor, false>(), F);
  return F;
}

/// the angle at `c` between `a - c` and `b - c` in the metric `M` (the identity when it
/// is null), in degrees
inline double metric_angle_deg(const Vector3& c, const Vector3& a, const Vector3& b, const Matrix3& M)
{
  const Vector3 u = a - c, w = b - c;
  const bool euclidean = !(M.squaredNorm() > 0.0);
  const double uu = euclidean ? u.squaredNorm() : u.dot(M * u);
  const double ww = euclidean ? w.squaredNorm() : w.dot(M * w);
  const double uw = euclidean ? u.dot(w) : u.dot(M * w);
  if(!(uu > 0.0 && ww > 0.0)) return 0.0;
  const double cosine = std::max(-1.0, std::min(1.0, uw / std::sqrt(uu * ww)));
  return std::acos(cosine) * (180.0 / 3.14159265358979323846);
}

/// the acute corners of the features `F` of `input` in `output` (see `Acute_corners`);
/// `metrics[v]` is the metric at output vertex `v` (index order) or empty for angles in
/// the Euclidean space
template <typename TriangleMesh, typename OutputMesh, typename TensorVector>
Acute_corners acute_corners(const TriangleMesh& input, const Surface_features& F, const OutputMesh& output,
                            const TensorVector& metrics, double max_angle_deg)
{
  typedef Triangle_mesh_surface_traits<TriangleMesh> Traits;
  typedef typename Traits::Geom_traits K;
  typedef typename K::Point_3 Point;
  typedef typename K::Segment_3 Segment;
  typedef Segment_tree<K> Tree;
  typedef boost::graph_traits<OutputMesh> OGT;

  Acute_corners r;
  const auto ofimap = CGAL::get_initialized_face_index_map(output);
  const auto ovimap = CGAL::get_initialized_vertex_index_map(output);
  r.forced_faces.assign(num_faces(output), 0);
  const Traits in(input);
  const auto& vpm = get(CGAL::vertex_point, input);
  std::vector<Point> in_points;
  for(auto v : vertices(input)) in_points.push_back(get(vpm, v));
  // the input corners, where the remesher puts output vertices exactly
  std::set<std::array<double, 3> > corners;
  for(std::size_t a = 0; a < F.anchors.size(); ++a)
    if(F.anchor_is_corner[a])
    {
      const Point& p = in_points[std::size_t(F.anchors[a])];
      corners.insert({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    }
  if(corners.empty()) return r;
  std::vector<Segment> segments;
  for(const internal::Feature_curve& c : F.curves)
    for(std::size_t i = 0; i + 1 < c.vertices.size(); ++i)
      segments.emplace_back(in_points[std::size_t(c.vertices[i])], in_points[std::size_t(c.vertices[i + 1])]);
  Tree tree(segments.begin(), segments.end());
  tree.accelerate_distance_queries();
  // an output feature edge joins two points of the input's features (within 1e-9 of the
  // diagonal, the remesher's guarantee) and is a chord of them: its midpoint is within
  // 0.05 % of the diagonal of them (the remesher puts a particle at every kink a chord
  // would cut by more than 0.03 %)
  const double eps2 = CGAL::square(1e-9 * in.bbox_diagonal());
  const double chord2 = CGAL::square(5e-4 * in.bbox_diagonal());
  const auto& opm = get(CGAL::vertex_point, output);
  auto on_features = [&](typename OGT::halfedge_descriptor h) {
    const Point& a = get(opm, source(h, output));
    const Point& b = get(opm, target(h, output));
    return CGAL::to_double(tree.squared_distance(a)) <= eps2 && CGAL::to_double(tree.squared_distance(b)) <= eps2 &&
           CGAL::to_double(tree.squared_distance(CGAL::midpoint(a, b))) <= chord2;
  };
  auto eigen = [&](typename OGT::vertex_descriptor v) {
    const Point& p = get(opm, v);
    return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<typename OGT::halfedge_descriptor> ring;
  std::vector<std::size_t> sector_faces;
  for(auto c : vertices(output))
  {
    const Vector3 pc = eigen(c);
    if(corners.count({{pc[0], pc[1], pc[2]}}) == 0 || halfedge(c, output) == OGT::null_halfedge())
      continue;
    ++r.corner_vertices;
    const Matrix3 M = metrics.empty() ? Matrix3(Matrix3::Zero()) : Matrix3(metrics[std::size_t(get(ovimap, c))]);
    ring.clear();
    std::vector<char> feature;
    for(auto g : CGAL::halfedges_around_target(halfedge(c, output), output))
    {
      feature.push_back(char(CGAL::is_border_edge(g, output) || on_features(g)));
      ring.push_back(g);
    }
    const std::size_t start = std::size_t(std::find(feature.begin(), feature.end(), char(1)) - feature.begin());
    if(start == feature.size())
      continue; // no feature edge at c: its star is not split into sectors
    // face(g) lies between the edges of g and of the next halfedge around c
    double angle = 0.0;
    sector_faces.clear();
    auto close_sector = [&]() {
      if(sector_faces.empty()) return;
      r.min_sector_angle_deg = std::min(r.min_sector_angle_deg, angle);
      if(angle < max_angle_deg)
      {
        ++r.acute_sectors;
        for(std::size_t f : sector_faces)
          if(!r.forced_faces[f]) { r.forced_faces[f] = 1; ++r.number_of_forced_faces; }
      }
      angle = 0.0;
      sector_faces.clear();
    };
    for(std::size_t k = 0; k < ring.size(); ++k)
    {
      const std::size_t i = (start + k) % ring.size();
      if(k > 0 && feature[i]) close_sector();
      const auto g = ring[i];
      if(CGAL::is_border(g, output)) continue;
      angle += metric_angle_deg(pc, eigen(source(g, output)), eigen(target(next(g, output), output)), M);
      sector_faces.push_back(std::size_t(get(ofimap, face(g, output))));
    }
    close_sector();
  }
  return r;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
/// finds the sectors of the input's corners in `output` narrower than `max_angle_deg`
/// degrees, measured in the metric at the corner (`metrics`, one tensor per output vertex
/// in vertex-index order, or empty for Euclidean angles), and the output triangles in
/// them: those whose small angle the corner forces.  The features are those of
/// `compute_feature_conformity()` (borders, edges of a dihedral angle above `sharp_angle`,
/// their corners); an output feature edge is an output edge whose ends are on them (within
/// 1e-9 of the bounding-box diagonal) and whose midpoint is within 0.05 % of the diagonal of
/// them, an output corner an output vertex exactly at an input corner.
/// \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
/// \tparam TensorVector a random-access range of `Eigen::Matrix3d`
/// \param input the input surface
/// \param output the remeshed surface
/// \param metrics the metric at the output vertices, or an empty range
/// \param sharp_angle the dihedral angle of a sharp edge, in degrees (180: borders only)
/// \param max_angle_deg the bound below which a sector is acute (40 in the targets of the
///        user manual)
template <typename TriangleMesh, typename TensorVector>
Acute_corners compute_acute_corners(const TriangleMesh& input, const TriangleMesh& output, const TensorVector& metrics,
                                    double sharp_angle = 60.0, double max_angle_deg = 40.0)
{
  return internal::acute_corners(input, internal::every_sharp_feature(input, sharp_angle), output, metrics,
                                 max_angle_deg);
}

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
  return internal::feature_conformity(input, internal::every_sharp_feature(input, sharp_angle), output);
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_FEATURE_CONFORMITY_H
