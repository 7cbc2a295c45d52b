// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_SURFACE_FEATURES_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_SURFACE_FEATURES_H

#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The features of the input surface (one module for every stage: initialization,
// optimization, mesh extraction): the feature edges (every border edge, the edges of the
// user's `edge_is_constrained_map`, and when asked the edges sharper than a dihedral angle,
// found by `CGAL::Polygon_mesh_processing::detect_sharp_edges()`), the corners (vertices
// of feature degree other than 2, constrained vertices, vertices where a curve turns by
// more than the angle), the feature curves between corners (polylines of input edges), and
// the patches (the connected components of faces between feature edges).
//
// Each curve runs from an anchor to an anchor: its corners, or for a closed loop without
// corner one of its vertices chosen as its seam (the same anchor at both ends).  Anchors
// are fixed particles; the curve particles between them are fixed during the surface
// optimization (a 1D particle system, see place_on_curve()).  Surface particles never
// leave their patch: they are projected by `project_in_patch()`, which walks over the faces
// and stops at feature edges.
struct Feature_curve
{
  std::vector<int> vertices;        // input vertex indices; first and last are anchors
  std::vector<int> segment_face;    // per segment (vertices[i], vertices[i+1]): an incident input face
  std::vector<std::array<int, 2> > segment_corners;   // the corners of the segment's ends in that face
  std::vector<double> u;            // metric arc length at each vertex, u[0] = 0
  std::vector<double> U;            // the same with the chord-error bound (adapt_curves())
  std::vector<char> bent;           // per segment: the chord-error bound decides its density
  std::vector<std::size_t> turns;   // the vertices a particle goes through (adapt_curves())
  double density = 1.0;             // particles per metric length, over the surface's (thin patches, Thin_patches.h)
  int first_anchor = -1, last_anchor = -1;
  bool on_border = true;            // every segment is a border edge
  double length() const { return u.empty() ? 0.0 : u.back(); }
};

/// What the caller asked for.
struct Feature_settings
{
  bool enabled = true;              // border edges and constrained edges are features
  double sharp_angle = 180.0;       // dihedral angle (degrees) above which an edge is sharp; 180: none
  // a chain of sharp edges shorter than this (in the length the caller measures edges
  // with) that ends nowhere (at a vertex of feature degree 1) or closes on itself is not a
  // feature: on organic meshes such chains are noise of the tessellation, and the particles
  // could not resolve them anyway (prune_short_sharp_chains()); 0: keep every sharp edge
  double min_sharp_length = 0.0;
  // a sharp chain (one that pruning kept) whose sharpest edge is above
  // `fading_peak_ratio` times `sharp_angle` goes on, by hysteresis, along the edges of its
  // crease above `fading_angle_ratio` times `sharp_angle` that turn by less than
  // `fading_max_turn` degrees and whose dihedral angle rises by at most `fading_max_rise`
  // degrees from one edge to the next (extend_fading_creases()); a ratio 0: no hysteresis
  double fading_angle_ratio = 0.5;
  double fading_peak_ratio = 4.0 / 3.0;
  double fading_max_turn = 30.0;
  double fading_max_rise = 5.0;
};

class Surface_features
{
public:
  // ------------------------------------------------------------------ access
  bool empty() const { return curves.empty() && anchors.empty(); }
  std::size_t number_of_curves() const { return curves.size(); }
  std::size_t number_of_anchors() const { return anchors.size(); }
  std::size_t number_of_corners() const
  {
    return std::size_t(std::count(anchor_is_corner.begin(), anchor_is_corner.end(), char(1)));
  }
  int patch_of_face(std::size_t f) const { return patch.empty() ? 0 : patch[f]; }
  std::size_t number_of_patches() const { return std::size_t(number_patches); }

  // ------------------------------------------------------------------ data
  std::vector<Feature_curve> curves;
  std::vector<int> anchors;                      // input vertex index of each anchor
  std::vector<char> anchor_is_corner;            // a corner of the input (else the seam of a loop)
  std::vector<int> anchor_face;                  // an input face incident to the anchor
  std::vector<int> anchor_corner;                // the anchor's corner in that face
  std::vector<std::array<int, 3> > edge_curve;   // per input face and edge: curve index or -1
  std::vector<int> patch;                        // per input face
  std::vector<std::array<std::uint32_t, 3> > adjacency;   // per face and edge: neighbour face or none
  std::vector<int> vertex_anchor;                // per input vertex: anchor index or -1
  std::vector<int> vertex_curve;                 // per input vertex inside a curve: its curve or -1
  std::vector<double> vertex_u;                  // and its arc length on it
  int number_patches = 1;
  // the largest density of the chord-error bound over the surface's (adapt_curves())
  double max_chord_density = 2.0;
  // the chord error that adapt_curves() bounds the curves' sampling with (Euclidean)
  double chord_tolerance = 0.0;
  static constexpr std::uint32_t no_face = std::uint32_t(-1);
};

/// The feature particles given to the mesh extraction: the first `size()` particles, each
/// an anchor or a particle of a curve at an arc length.
struct Feature_sites
{
  const Surface_features* features = nullptr;
  std::vector<int> curve;     // per feature particle: its curve, or -1 for an anchor
  std::vector<int> anchor;    // its anchor, or -1
  std::vector<double> s;      // its arc length on its curve
  std::size_t size() const { return curve.size(); }
};

/// Continues the sharp chains where their crease fades, by hysteresis (as Canny's edge
/// detector does): a crease whose dihedral angle falls below the sharp angle along its
/// length (the fillets of fandisk, from 90 down to 26 degrees) would end where it crosses
/// the threshold, and the output would cut across it from there (fandisk, 5,000 vertices,
/// isotropic: Hausdorff distance 0.34 % of the diagonal, at creases of 33 to 51 degrees
/// that `sharp_angle` 60 left out).  From each end of a sharp chain (a vertex with one
/// feature edge, a sharp one) whose sharpest edge is above `peak_angle`, the chain goes on
/// along the straightest edge whose dihedral angle (between the normals of its faces, as
/// `detect_sharp_edges()` measures it) is above `low_angle`, that turns by less than
/// `max_turn` degrees from the chain and whose dihedral angle exceeds the previous edge's
/// by at most `max_rise` degrees, until it meets another feature edge or no edge
/// qualifies.  A fading crease gets flatter along its length; the sharp edges of an organic
/// mesh's tessellation go up and down, and those chains, continued, followed the
/// tessellation (knot2, 4,000 vertices, without the rise and peak tests: G_avg 0.882 ->
/// 0.830; lion's regions next to the curves then shared arcs and its features were dropped).
/// Run after the pruning of short chains (prune_short_sharp_chains()), so that only the
/// chains kept as features are continued.  Borders and constrained edges are not continued.
template <class Mesh, class EdgeIndexMap, class VertexIndexMap, class VertexPointMap>
void extend_fading_creases(const Mesh& tm, EdgeIndexMap eimap, VertexIndexMap vimap, VertexPointMap vpm,
                           const std::vector<char>& kept, double low_angle, double peak_angle, double max_turn,
                           double max_rise, std::vector<char>& sharp)
{
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  constexpr double degrees = 180.0 / 3.14159265358979323846;
  auto position = [&](typename GT::vertex_descriptor v) {
    const auto& q = get(vpm, v);
    return Vector3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  auto normal = [&](halfedge_descriptor h) {
    const Vector3 a = position(source(h, tm)), b = position(target(h, tm)), c = position(target(next(h, tm), tm));
    return Vector3((b - a).cross(c - a).normalized());
  };
  auto dihedral = [&](halfedge_descriptor h) {   // degrees; 0 on a border
    if(CGAL::is_border_edge(h, tm)) return 0.0;
    return std::acos(std::clamp(normal(h).dot(normal(opposite(h, tm))), -1.0, 1.0)) * degrees;
  };
  const double turn_cos = std::cos(max_turn / degrees);
  auto is_feature = [&](halfedge_descriptor h) {
    const std::size_t e = get(eimap, edge(h, tm));
    return sharp[e] || kept[e];
  };
  std::vector<std::size_t> degree(num_vertices(tm), 0);
  for(auto e : edges(tm))
    if(sharp[get(eimap, e)] || kept[get(eimap, e)])
    {
      ++degree[get(vimap, source(halfedge(e, tm), tm))];
      ++degree[get(vimap, target(halfedge(e, tm), tm))];
    }
  // the largest dihedral angle of the chain that ends with halfedge `in` (back to a vertex
  // of another feature degree than 2)
  auto chain_peak = [&](halfedge_descriptor in) {
    double peak = 0.0;
    halfedge_descriptor h = in;
    for(std::size_t steps = 0; steps < num_edges(tm); ++steps)
    {
      peak = std::max(peak, dihedral(h));
      const auto u = source(h, tm);
      if(degree[get(vimap, u)] != 2) break;
      halfedge_descriptor back = GT::null_halfedge();
      for(halfedge_descriptor g : CGAL::halfedges_around_target(u, tm))
        if(is_feature(g) && edge(g, tm) != edge(h, tm)) back = g;
      if(back == GT::null_halfedge() || back == in) break;
      h = back;
    }
    return peak;
  };
  for(auto v0 : vertices(tm))
  {
    if(degree[get(vimap, v0)] != 1) continue;
    halfedge_descriptor in = GT::null_halfedge();   // the chain's edge into v0
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v0, tm))
      if(is_feature(h)) in = h;
    if(in == GT::null_halfedge() || kept[get(eimap, edge(in, tm))] || chain_peak(in) < peak_angle) continue;
    double previous = dihedral(in);
    for(auto v = v0; degree[get(vimap, v)] == 1;)
    {
      const Vector3 d = (position(v) - position(source(in, tm))).normalized();
      halfedge_descriptor best = GT::null_halfedge();
      double best_cos = turn_cos, best_angle = 0.0;
      for(halfedge_descriptor h : CGAL::halfedges_around_source(v, tm))
      {
        if(is_feature(h) || CGAL::is_border_edge(h, tm)) continue;
        const double angle = dihedral(h);
        if(!(angle > low_angle) || angle > previous + max_rise) continue;
        const double c = d.dot((position(target(h, tm)) - position(v)).normalized());
        if(c > best_cos) { best = h; best_cos = c; best_angle = angle; }
      }
      if(best == GT::null_halfedge()) break;
      sharp[get(eimap, edge(best, tm))] = 1;
      ++degree[get(vimap, v)];
      ++degree[get(vimap, target(best, tm))];
      previous = best_angle;
      in = best;
      v = target(best, tm);
    }
  }
}

/// Removes from `sharp` the chains of sharp edges that are shorter than `min_length` and
/// either end nowhere (a vertex of feature degree 1, not constrained: a crease that fades
/// out, or a spike of the tessellation) or close on themselves.  A chain runs between
/// vertices of feature degree other than 2 or constrained; it consists of sharp edges only
/// (borders and constrained edges, `kept`, always stay).  Repeated until nothing changes, so
/// that a tree of short spurs goes as a whole.  `length(h)` measures halfedge `h`.
template <class Mesh, class EdgeIndexMap, class VertexIndexMap, class HalfedgeLength>
void prune_short_sharp_chains(const Mesh& tm, EdgeIndexMap eimap, VertexIndexMap vimap,
                              const std::vector<char>& kept, const std::vector<char>& constrained_vertex,
                              double min_length, const HalfedgeLength& length, std::vector<char>& sharp)
{
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  if(!(min_length > 0.0)) return;
  const std::size_t nv = num_vertices(tm);
  auto is_feature = [&](halfedge_descriptor h) { const std::size_t e = get(eimap, edge(h, tm)); return sharp[e] || kept[e]; };
  std::vector<int> degree(nv, 0);
  for(auto e : edges(tm))
    if(is_feature(halfedge(e, tm)))
    {
      ++degree[get(vimap, source(halfedge(e, tm), tm))];
      ++degree[get(vimap, target(halfedge(e, tm), tm))];
    }
  auto is_node = [&](std::size_t v) { return constrained_vertex[v] || degree[v] != 2; };
  // the feature halfedge out of the target of `from` (a vertex of degree 2) other than `from`'s edge
  auto next_out = [&](halfedge_descriptor from) {
    for(halfedge_descriptor h : CGAL::halfedges_around_source(target(from, tm), tm))
      if(edge(h, tm) != edge(from, tm) && is_feature(h)) return h;
    return from;
  };
  // walks the chain from h into `chain`; true when it is all sharp and shorter than min_length
  std::vector<halfedge_descriptor> chain;
  auto short_sharp_chain = [&](halfedge_descriptor h) {
    chain.clear();
    double L = 0.0;
    const halfedge_descriptor first = h;
    for(;;)
    {
      if(kept[get(eimap, edge(h, tm))]) return false;
      chain.push_back(h);
      L += length(h);
      if(L >= min_length) return false;
      if(is_node(get(vimap, target(h, tm)))) return true;
      h = next_out(h);
      if(h == first) return true;   // a closed loop
    }
  };
  auto remove_chain = [&]() {
    for(halfedge_descriptor h : chain)
    {
      sharp[get(eimap, edge(h, tm))] = 0;
      --degree[get(vimap, source(h, tm))];
      --degree[get(vimap, target(h, tm))];
    }
  };
  for(bool changed = true; changed;)
  {
    changed = false;
    for(auto v : vertices(tm))
    {
      const std::size_t vi = get(vimap, v);
      if(constrained_vertex[vi] || degree[vi] == 0 || degree[vi] > 2) continue;
      for(halfedge_descriptor h : CGAL::halfedges_around_source(v, tm))
        if(is_feature(h))
        {
          // a spur from a free end, or a loop through a vertex of degree 2
          const bool spur = degree[vi] == 1;
          if(short_sharp_chain(h) && (spur || target(chain.back(), tm) == v)) { remove_chain(); changed = true; }
          break;
        }
    }
  }
}

/// Removes from `sharp` the edges around the islands of the tessellation: patches (faces
/// connected across non-feature edges) bounded by sharp edges only (no border, no
/// constrained edge) whose area is below half that of one particle's cell, the hexagon of
/// spacing h = `min_length` / 2 (sqrt(3) / 2 h^2), and whose perimeter is below 4 h (the
/// curve through 4 particles).  Such a patch can hold no particle of its own, and its curves
/// only make slivers; on organic meshes they are single triangles or small fans whose edges
/// are all sharp: spikes and fins of the tessellation (bull of CGAL's data set at 60
/// degrees: 38 of its 39 patches).  A long thin facet (pinion's, under the curvature metric:
/// below one cell in area, but long) keeps its creases, and so does a cube's face at 6
/// particles (one cell each: too few vertices for the features, which must be said).  The island joins the patches around
/// it.  `length(h)` measures halfedge `h` and `area(f)` face `f`, in the same metric.
/// Returns whether an edge was removed.
template <class Mesh, class EdgeIndexMap, class HalfedgeLength, class FaceArea>
bool prune_small_sharp_islands(const Mesh& tm, EdgeIndexMap eimap, const std::vector<char>& kept, double min_length,
                               const HalfedgeLength& length, const FaceArea& area, std::vector<char>& sharp)
{
  if(!(min_length > 0.0)) return false;
  const double half_cell = 0.25 * std::sqrt(3.0) * CGAL::square(0.5 * min_length);
  const auto fimap = CGAL::get_initialized_face_index_map(tm);
  const std::size_t nf = num_faces(tm);
  // the patches: union-find over the faces across the edges that are not features
  std::vector<std::size_t> parent(nf);
  for(std::size_t f = 0; f < nf; ++f) parent[f] = f;
  auto find = [&](std::size_t f) {
    while(parent[f] != f) { parent[f] = parent[parent[f]]; f = parent[f]; }
    return f;
  };
  for(auto e : edges(tm))
  {
    const std::size_t ei = get(eimap, e);
    if(sharp[ei] || kept[ei] || CGAL::is_border(e, tm)) continue;
    const auto h = halfedge(e, tm);
    const std::size_t a = find(get(fimap, face(h, tm))), b = find(get(fimap, face(opposite(h, tm), tm)));
    if(a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  // the area and perimeter of each patch, the area infinite if a border or a constrained
  // edge bounds it
  std::vector<double> patch_area(nf, 0.0), perimeter(nf, 0.0);
  for(auto f : faces(tm))
    patch_area[find(get(fimap, f))] += area(f);
  for(auto e : edges(tm))
  {
    const std::size_t ei = get(eimap, e);
    const bool border_or_kept = kept[ei] || CGAL::is_border(e, tm);
    if(!(border_or_kept || sharp[ei])) continue;
    for(auto h : {halfedge(e, tm), opposite(halfedge(e, tm), tm)})
    {
      if(CGAL::is_border(h, tm)) continue;
      const std::size_t p = find(get(fimap, face(h, tm)));
      if(border_or_kept) patch_area[p] = std::numeric_limits<double>::infinity();
      else perimeter[p] += length(h);
    }
  }
  auto is_island = [&](std::size_t p) { return patch_area[p] < half_cell && perimeter[p] < 2.0 * min_length; };
  bool changed = false;
  for(auto e : edges(tm))
  {
    const std::size_t ei = get(eimap, e);
    if(!sharp[ei] || kept[ei]) continue;
    const auto h = halfedge(e, tm);
    for(auto g : {h, opposite(h, tm)})
      if(is_island(find(get(fimap, face(g, tm)))))
      {
        sharp[ei] = 0;
        changed = true;
        break;
      }
  }
  return changed;
}

/// The edges of `tm` that are features: borders, constrained edges, sharp edges; with
/// `ecm` and `vcm` the user's maps (`Static_boolean_property_map` false when absent).
/// Fills `features` (curves, anchors, patches, adjacency), metric lengths excepted.
///
/// `length(f, ka, kb)` measures the edge between corners `ka` and `kb` of face `f` for
/// `settings.min_sharp_length` (the remesher measures in the metric).
template <class SurfaceTraits, class EdgeConstrainedMap, class VertexConstrainedMap, class EdgeLength>
void detect_features(const SurfaceTraits& surface, const Feature_settings& settings,
                     EdgeConstrainedMap ecm, VertexConstrainedMap vcm, Surface_features& features,
                     const EdgeLength& length)
{
  typedef typename SurfaceTraits::Triangle_mesh Mesh;
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  const Mesh& tm = surface.mesh();
  features = Surface_features();
  if(!settings.enabled) return;
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  const auto eimap = CGAL::get_initialized_edge_index_map(tm);
  const std::size_t nf = surface.number_of_faces(), nv = num_vertices(tm), ne = num_edges(tm);
  // feature edges, by edge index
  std::vector<char> sharp(ne, 0);
  if(settings.sharp_angle < 180.0)
  {
    auto sharp_map = boost::make_iterator_property_map(sharp.begin(), eimap);
    CGAL::Polygon_mesh_processing::detect_sharp_edges(tm, settings.sharp_angle, sharp_map);
  }
  std::vector<char> kept(ne, 0);
  for(edge_descriptor e : edges(tm))
    kept[get(eimap, e)] = char(get(ecm, e) || CGAL::is_border(e, tm));
  std::vector<char> constrained_vertex(nv, 0);
  bool any = false;
  for(auto v : vertices(tm))
    if(get(vcm, v)) { constrained_vertex[get(vimap, v)] = 1; any = true; }
  const auto fimap = [&](typename GT::face_descriptor f) { return int(surface.face_index(f)); };
  const auto halfedge_length = [&](halfedge_descriptor h) {
    if(CGAL::is_border(h, tm)) h = opposite(h, tm);
    const int f = fimap(face(h, tm));
    const auto fv = surface.face_vertices(std::size_t(f));
    int ka = 0, kb = 0;
    for(int k = 0; k < 3; ++k)
    {
      if(fv[k] == source(h, tm)) ka = k;
      if(fv[k] == target(h, tm)) kb = k;
    }
    return length(f, ka, kb);
  };
  // the area of a face from the lengths of its edges (Heron), in the same metric
  const auto face_area = [&](typename GT::face_descriptor fd) {
    const int f = fimap(fd);
    const double a = length(f, 0, 1), b = length(f, 1, 2), c = length(f, 2, 0);
    const double q = (a + b + c) * (-a + b + c) * (a - b + c) * (a + b - c);
    return q > 0.0 ? 0.25 * std::sqrt(q) : 0.0;
  };
  // short spurs and loops, then the islands they leave, until nothing changes (an island
  // removed may leave spurs, and a spur removed may open an island)
  do
    prune_short_sharp_chains(tm, eimap, vimap, kept, constrained_vertex, settings.min_sharp_length, halfedge_length,
                             sharp);
  while(prune_small_sharp_islands(tm, eimap, kept, settings.min_sharp_length, halfedge_length, face_area, sharp));
  if(settings.sharp_angle < 180.0 && settings.fading_angle_ratio > 0.0)
  {
    extend_fading_creases(tm, eimap, vimap, surface.vertex_point_map(), kept,
                          settings.fading_angle_ratio * settings.sharp_angle,
                          settings.fading_peak_ratio * settings.sharp_angle, settings.fading_max_turn,
                          settings.fading_max_rise, sharp);
    // a continued chain that closed on itself or joined another can leave a short spur
    do
      prune_short_sharp_chains(tm, eimap, vimap, kept, constrained_vertex, settings.min_sharp_length, halfedge_length,
                               sharp);
    while(prune_small_sharp_islands(tm, eimap, kept, settings.min_sharp_length, halfedge_length, face_area, sharp));
  }
  std::vector<char> is_feature(ne, 0);
  for(edge_descriptor e : edges(tm))
  {
    const std::size_t i = get(eimap, e);
    is_feature[i] = char(sharp[i] || kept[i]);
    any = any || is_feature[i];
  }
  if(!any) return;
  // feature degree and the feature halfedges around each vertex
  std::vector<std::vector<halfedge_descriptor> > out(nv);
  for(edge_descriptor e : edges(tm))
    if(is_feature[get(eimap, e)])
    {
      const halfedge_descriptor h = halfedge(e, tm);
      out[get(vimap, source(h, tm))].push_back(h);
      out[get(vimap, target(h, tm))].push_back(opposite(h, tm));
    }
  std::vector<Vector3> pos(nv);
  for(auto v : vertices(tm))
  {
    const auto& p = get(surface.vertex_point_map(), v);
    pos[get(vimap, v)] = Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  // a curve turning by more than the sharp angle has a corner there; without sharp edges
  // (180), by more than 60 degrees (the corners of a square's border)
  const double turn_angle = settings.sharp_angle < 180.0 ? settings.sharp_angle : 60.0;
  const double turn_cos = std::cos(turn_angle * 3.14159265358979323846 / 180.0);
  features.vertex_anchor.assign(nv, -1);
  auto make_anchor = [&](std::size_t v, bool corner) {
    if(features.vertex_anchor[v] >= 0) return;
    features.vertex_anchor[v] = int(features.anchors.size());
    features.anchors.push_back(int(v));
    features.anchor_is_corner.push_back(char(corner));
  };
  for(std::size_t v = 0; v < nv; ++v)
  {
    const std::size_t d = out[v].size();
    if(constrained_vertex[v] || (d > 0 && d != 2)) { make_anchor(v, true); continue; }
    if(d == 2)
    {
      // the curve turns at v: directions in and out more than the angle apart
      const Vector3 a = pos[v] - pos[get(vimap, target(out[v][0], tm))];
      const Vector3 b = pos[get(vimap, target(out[v][1], tm))] - pos[v];
      const double la = a.norm(), lb = b.norm();
      if(la > 0.0 && lb > 0.0 && a.dot(b) < turn_cos * la * lb) make_anchor(v, true);
    }
  }
  // curves: walk from every anchor along each feature halfedge; then the loops left
  std::vector<char> used(ne, 0);
  auto walk = [&](halfedge_descriptor h) {
    Feature_curve c;
    c.vertices.push_back(int(get(vimap, source(h, tm))));
    for(;;)
    {
      used[get(eimap, edge(h, tm))] = 1;
      const bool border_here = CGAL::is_border(edge(h, tm), tm);
      c.on_border = c.on_border && border_here;
      // an incident face and the corners of the segment in it
      halfedge_descriptor hf = CGAL::is_border(h, tm) ? opposite(h, tm) : h;
      const int f = fimap(face(hf, tm));
      const auto fv = surface.face_vertices(std::size_t(f));
      std::array<int, 2> corners = {{-1, -1}};
      for(int k = 0; k < 3; ++k)
      {
        if(fv[k] == source(h, tm)) corners[0] = k;
        if(fv[k] == target(h, tm)) corners[1] = k;
      }
      c.segment_face.push_back(f);
      c.segment_corners.push_back(corners);
      const std::size_t w = get(vimap, target(h, tm));
      c.vertices.push_back(int(w));
      if(features.vertex_anchor[w] >= 0) break;
      // continue on the other feature halfedge out of w
      halfedge_descriptor next_h = out[w][0];
      if(edge(next_h, tm) == edge(h, tm)) next_h = out[w][1];
      if(used[get(eimap, edge(next_h, tm))]) break;   // closed loop back at its start
      h = next_h;
    }
    return c;
  };
  for(std::size_t a = 0; a < features.anchors.size(); ++a)
    for(halfedge_descriptor h : out[std::size_t(features.anchors[a])])
      if(!used[get(eimap, edge(h, tm))])
        features.curves.push_back(walk(h));
  for(std::size_t v = 0; v < nv; ++v)
    for(halfedge_descriptor h : out[v])
      if(!used[get(eimap, edge(h, tm))])
      {
        make_anchor(v, false);   // the seam of a closed loop without corner
        features.curves.push_back(walk(h));
      }
  features.vertex_curve.assign(nv, -1);
  features.vertex_u.assign(nv, 0.0);
  for(std::size_t c = 0; c < features.curves.size(); ++c)
  {
    Feature_curve& fc = features.curves[c];
    fc.first_anchor = features.vertex_anchor[fc.vertices.front()];
    fc.last_anchor = features.vertex_anchor[fc.vertices.back()];
    for(std::size_t i = 1; i + 1 < fc.vertices.size(); ++i) features.vertex_curve[fc.vertices[i]] = int(c);
  }
  // anchors' faces
  features.anchor_face.assign(features.anchors.size(), -1);
  features.anchor_corner.assign(features.anchors.size(), -1);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto fv = surface.face_vertices(f);
    for(int k = 0; k < 3; ++k)
    {
      const int a = features.vertex_anchor[get(vimap, fv[k])];
      if(a >= 0 && features.anchor_face[a] < 0) { features.anchor_face[a] = int(f); features.anchor_corner[a] = k; }
    }
  }
  // per face: adjacency across each edge, curve of each edge
  features.edge_curve.assign(nf, {{-1, -1, -1}});
  features.adjacency.assign(nf, {{Surface_features::no_face, Surface_features::no_face, Surface_features::no_face}});
  std::vector<int> edge_curve_of(ne, -1);
  for(std::size_t c = 0; c < features.curves.size(); ++c)
  {
    const Feature_curve& fc = features.curves[c];
    for(std::size_t i = 0; i + 1 < fc.vertices.size(); ++i)
    {
      const auto fv = surface.face_vertices(std::size_t(fc.segment_face[i]));
      const auto h = halfedge(fv[fc.segment_corners[i][0]], fv[fc.segment_corners[i][1]], tm);
      if(h.second) edge_curve_of[get(eimap, edge(h.first, tm))] = int(c);
    }
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    halfedge_descriptor h = halfedge(surface.face(f), tm);
    for(int k = 0; k < 3; ++k, h = next(h, tm))
    {
      const std::size_t ei = get(eimap, edge(h, tm));
      features.edge_curve[f][k] = is_feature[ei] ? std::max(edge_curve_of[ei], 0) : -1;
      const halfedge_descriptor o = opposite(h, tm);
      if(!CGAL::is_border(o, tm)) features.adjacency[f][k] = std::uint32_t(fimap(face(o, tm)));
    }
  }
  // patches: flood fill across non-feature edges
  features.patch.assign(nf, -1);
  int np = 0;
  std::vector<std::size_t> stack;
  for(std::size_t f0 = 0; f0 < nf; ++f0)
  {
    if(features.patch[f0] >= 0) continue;
    features.patch[f0] = np;
    stack.assign(1, f0);
    while(!stack.empty())
    {
      const std::size_t f = stack.back(); stack.pop_back();
      for(int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = features.adjacency[f][k];
        if(g == Surface_features::no_face || features.edge_curve[f][k] >= 0 || features.patch[g] >= 0) continue;
        features.patch[g] = np;
        stack.push_back(g);
      }
    }
    ++np;
  }
  features.number_patches = np;
}

/// the same, edges measured by their Euclidean length
template <class SurfaceTraits, class EdgeConstrainedMap, class VertexConstrainedMap>
void detect_features(const SurfaceTraits& surface, const Feature_settings& settings,
                     EdgeConstrainedMap ecm, VertexConstrainedMap vcm, Surface_features& features)
{
  detect_features(surface, settings, ecm, vcm, features, [&](int f, int ka, int kb) {
    const auto pts = surface.face_points(std::size_t(f));
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(pts[ka], pts[kb])));
  });
}

/// The length of the segment (a, b) of input face `f` (corners `ka`, `kb`) in the metric:
/// with an explicit embedding the chord |phi(b) - phi(a)| in R^6, else
/// sqrt(e^T M e) with M the mean of the metric at both ends (the metric is affine along
/// the segment for a per-vertex field, and the 1D distance of Eq. 12 on the curve is
/// measured with the metric restricted to its tangent)
template <class SurfaceTraits, class MetricField, bool with_embedding>
double segment_metric_length(const SurfaceTraits& surface, const MetricField& metric, int f, int ka, int kb)
{
  typedef typename SurfaceTraits::Location Location;
  const auto pts = surface.face_points(std::size_t(f));
  Location la(surface.face(std::size_t(f)), {{0.0, 0.0, 0.0}}), lb = la;
  la.second[ka] = 1.0;
  lb.second[kb] = 1.0;
  if constexpr(with_embedding)
    return (metric.embedding(lb, pts[kb]) - metric.embedding(la, pts[ka])).norm();
  else
  {
    const auto& pa = pts[ka];
    const auto& pb = pts[kb];
    const Vector3 e(CGAL::to_double(pb.x() - pa.x()), CGAL::to_double(pb.y() - pa.y()), CGAL::to_double(pb.z() - pa.z()));
    const Matrix3 M = 0.5 * (Matrix3(metric(la, pa)) + Matrix3(metric(lb, pb)));
    return std::sqrt(std::max(0.0, e.dot(M * e)));
  }
}

/// fills the metric arc lengths `u` of every curve and `vertex_u`
template <bool with_embedding, class SurfaceTraits, class MetricField>
void measure_curves(const SurfaceTraits& surface, const MetricField& metric, Surface_features& features)
{
  for(std::size_t c = 0; c < features.curves.size(); ++c)
  {
    Feature_curve& fc = features.curves[c];
    fc.u.assign(fc.vertices.size(), 0.0);
    for(std::size_t i = 0; i + 1 < fc.vertices.size(); ++i)
      fc.u[i + 1] = fc.u[i] + segment_metric_length<SurfaceTraits, MetricField, with_embedding>(
                                surface, metric, fc.segment_face[i], fc.segment_corners[i][0], fc.segment_corners[i][1]);
    for(std::size_t i = 1; i + 1 < fc.vertices.size(); ++i) features.vertex_u[fc.vertices[i]] = fc.u[i];
  }
}

/// The turns of the polyline `p` of curve `fc` (turning angles `turn`) that get a particle
/// (Feature_curve::turns, curve_sample_arc_lengths()): the vertices that a chord between the
/// particles on either side, a spacing delta apart (the surface's, h l / (density metric)
/// on the segments next to it), would cut by more than 2 eps ((delta / 4) sin(turn)), and
/// that are kinks at the scale of the particles: no other vertex turning by a quarter of
/// their angle or more, and no end of the curve (an anchor), within 0.6 delta.  The output then follows a coarse input polyline
/// exactly there (between its vertices it is straight), without the chord-error bound's
/// denser sampling (a fine polyline of a smooth curve has no turn: the bound samples it).
/// Not at every vertex turning by more than eps: the pieces between turns would be sampled
/// less evenly.
inline void find_turns(Feature_curve& fc, const std::vector<Vector3>& p, const std::vector<double>& turn, double h,
                       double eps)
{
  const std::size_t m = p.size();
  fc.turns.clear();
  auto spacing = [&](std::size_t seg) {   // Euclidean length per particle on a segment
    const double metric = fc.u[seg + 1] - fc.u[seg];
    return metric > 0.0 ? (p[seg + 1] - p[seg]).norm() * h / (fc.density * metric) : 0.0; };
  for(std::size_t i = 1; i + 1 < m; ++i)
  {
    const double delta = std::min(spacing(i - 1), spacing(i));
    if(!(0.25 * delta * std::sin(std::min(turn[i], 0.5 * 3.14159265358979323846)) > 2.0 * eps)) continue;
    bool kink = true;
    double l = 0.0;
    for(std::size_t j = i; kink && j > 0 && l < 0.6 * delta; --j)
    {
      l += (p[j] - p[j - 1]).norm();
      kink = !(l < 0.6 * delta && (j - 1 == 0 || turn[j - 1] >= 0.25 * turn[i]));
    }
    l = 0.0;
    for(std::size_t j = i; kink && j + 1 < m && l < 0.6 * delta; ++j)
    {
      l += (p[j + 1] - p[j]).norm();
      kink = !(l < 0.6 * delta && (j + 2 == m || turn[j + 1] >= 0.25 * turn[i]));
    }
    if(kink) fc.turns.push_back(i);
  }
}

/// Bounds the chord error of the curves: where a curve bends (curvature kappa, from the
/// turning angles of the polyline at its vertices), consecutive particles are at most
/// sqrt(8 eps / kappa) apart (Euclidean), so that the chord between them stays within eps
/// of the curve.  The particles of a curve are spread evenly in U, the arc length in which
/// a segment of Euclidean length l counts max(its metric length, h l / sqrt(8 eps / kappa)),
/// which is the metric arc length u where the curve is straight enough, and at most
/// `features.max_chord_density` (2) times that where it bends; a curve along a thin patch
/// (Thin_patches.h) counts its metric length `density` times.  The surface next to a bent
/// curve is graded to its density (Feature_grading.h): a curve much denser than the surface
/// particles next to it makes fans of thin triangles.  Denser curves (4) with a steeper
/// scale made thin triangles of another kind (blade with its borders: theta_min 7.8, the
/// neighbour queries of the particles assume a metric that varies slowly); the chord error
/// of a tight fillet is then h^2 kappa / 32 in the metric's units.  A turn of the polyline
/// (find_turns()) gets a particle and no bound.
template <class SurfaceTraits>
void adapt_curves(const SurfaceTraits& surface, Surface_features& features, double h, double eps)
{
  const double max_density = features.max_chord_density;
  features.chord_tolerance = eps;
  for(Feature_curve& fc : features.curves)
  {
    const std::size_t m = fc.vertices.size();
    std::vector<Vector3> p(m);
    for(std::size_t i = 0; i < m; ++i)
    {
      const std::size_t seg = std::min(i, m - 2);
      const auto q = surface.face_points(std::size_t(fc.segment_face[seg]))[fc.segment_corners[seg][i == m - 1 ? 1 : 0]];
      p[i] = Vector3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    }
    std::vector<double> kappa(m, 0.0), turn(m, 0.0);
    for(std::size_t i = 0; i < m; ++i)
    {
      if(i == 0 || i + 1 == m) continue;   // an anchor: a particle, no chord cuts it
      const Vector3 a = p[i - 1], b = p[i], c = p[i + 1];
      const double la = (b - a).norm(), lc = (c - b).norm();
      if(!(la > 0.0 && lc > 0.0)) continue;
      turn[i] = std::acos(std::clamp((b - a).dot(c - b) / (la * lc), -1.0, 1.0));
      kappa[i] = turn[i] / (0.5 * (la + lc));
    }
    // a particle goes through each turn, so no chord cuts it there
    find_turns(fc, p, turn, h, eps);
    for(std::size_t v : fc.turns) kappa[v] = 0.0;
    fc.U.assign(m, 0.0);
    fc.bent.assign(m > 0 ? m - 1 : 0, 0);
    for(std::size_t i = 0; i + 1 < m; ++i)
    {
      const double l = (p[i + 1] - p[i]).norm(), k = std::max(kappa[i], kappa[i + 1]);
      const double metric = fc.u[i + 1] - fc.u[i];
      const double chord = k > 0.0 ? std::min(h * l / std::sqrt(8.0 * eps / k), max_density * metric) : 0.0;
      fc.bent[i] = char(chord > fc.density * metric);
      fc.U[i + 1] = fc.U[i] + std::max(fc.density * metric, chord);
    }
  }
}

/// The metric spacing h of the particles, from the embedded area `A`, the particle count
/// `n` and the curves: `n` hexagonal cells of area (sqrt 3 / 2) h^2 tile the surface, where
/// a curve particle on a border has half a cell (the other half is outside) and one on an
/// inner crease a whole one (half on each side), so with N = n - anchors and the k_c = L_c / h
/// particles of the curves,
///   A = (sqrt 3 / 2) h^2 (N - sum_border k_c / 2)  =>  N h^2 - (sum_border L_c / 2) h - 2 A / sqrt 3 = 0.
inline double feature_spacing(const Surface_features& features, double A, std::size_t n)
{
  const double N = std::max(1.0, double(n) - double(features.number_of_anchors()));
  double B = 0.0;
  for(const Feature_curve& c : features.curves)
    if(c.on_border) B += 0.5 * c.length();
  return (B + std::sqrt(B * B + 8.0 * A * N / std::sqrt(3.0))) / (2.0 * N);
}

/// The intervals of curve `c` between consecutive turns (Feature_curve::turns) for the
/// spacing h: the U length of each piece over h, rounded, at least 1 (the turns are 0.6
/// spacings apart at least, find_turns()); empty without turns.
inline std::vector<std::size_t> turn_piece_intervals(const Feature_curve& c, double h)
{
  std::vector<std::size_t> r;
  if(c.turns.empty() || c.U.empty()) return r;
  double from = 0.0;
  for(std::size_t i = 0; i <= c.turns.size(); ++i)
  {
    const double to = i < c.turns.size() ? c.U[c.turns[i]] : c.U.back();
    r.push_back(std::size_t(std::max(1.0, std::floor((to - from) / h + 0.5))));
    from = to;
  }
  return r;
}

/// The number of particles inside curve `c` (anchors excluded) for the spacing h: L / h
/// intervals, rounded (per piece between turns, turn_piece_intervals()), at least 3 on a
/// closed loop (a loop needs three vertices)
inline std::size_t curve_particle_count(const Feature_curve& c, double h)
{
  const bool loop = c.first_anchor == c.last_anchor;
  const std::vector<std::size_t> pieces = turn_piece_intervals(c, h);
  if(!pieces.empty())
  {
    std::size_t intervals = 0;
    for(std::size_t k : pieces) intervals += k;
    return std::max<std::size_t>(intervals, loop ? 3 : 1) - 1;
  }
  double intervals = std::floor((c.U.empty() ? c.length() : c.U.back()) / h + 0.5);
  intervals = std::max(intervals, loop ? 3.0 : 1.0);
  return std::size_t(intervals) - 1;
}

/// The point at arc length `s` of curve `c`: the segment that holds it and the parameter
/// in it.  The 1D particle system on a curve minimizes the sum of the Gaussian pair
/// energies of Eq. 12 with the 1D distance |s_i - s_j| (the metric restricted to the
/// curve's tangent, integrated; in R^6 with an explicit embedding).  With the ends fixed
/// at the anchors and the kernel width of the surface (the spacing is 3.6 sigma, so that
/// only consecutive particles are within the 5 sigma cut-off), the energy is a sum of
/// f(s_{i+1} - s_i) with f convex beyond sqrt(2) sigma under the constraint sum = L: its
/// minimizer is the equal spacing s_j = j L / (k + 1) where k particles are inside.
inline std::pair<std::size_t, double> curve_point(const Feature_curve& c, double s)
{
  const auto it = std::upper_bound(c.u.begin(), c.u.end(), s);
  std::size_t i = std::size_t(std::max<std::ptrdiff_t>(0, (it - c.u.begin()) - 1));
  i = std::min(i, c.u.size() - 2);
  const double len = c.u[i + 1] - c.u[i];
  const double t = len > 0.0 ? std::clamp((s - c.u[i]) / len, 0.0, 1.0) : 0.5;
  return std::make_pair(i, t);
}

/// The location at arc length `s` of curve `c`, with the unit direction of the curve
/// there (Euclidean) and the metric length per unit of Euclidean length of its segment.
template <class SurfaceTraits>
typename SurfaceTraits::Location
curve_location(const SurfaceTraits& surface, const Surface_features& features, int c, double s,
               Vector3* direction = nullptr, double* ratio = nullptr)
{
  typedef typename SurfaceTraits::Location Location;
  const Feature_curve& fc = features.curves[std::size_t(c)];
  const std::pair<std::size_t, double> pt = curve_point(fc, s);
  const std::size_t f = std::size_t(fc.segment_face[pt.first]);
  const std::array<int, 2>& k = fc.segment_corners[pt.first];
  Location loc(surface.face(f), {{0.0, 0.0, 0.0}});
  loc.second[k[0]] = 1.0 - pt.second;
  loc.second[k[1]] = pt.second;
  if(direction != nullptr || ratio != nullptr)
  {
    const auto p = surface.face_points(f);
    const Vector3 e(CGAL::to_double(p[k[1]].x() - p[k[0]].x()), CGAL::to_double(p[k[1]].y() - p[k[0]].y()),
                    CGAL::to_double(p[k[1]].z() - p[k[0]].z()));
    const double l = e.norm();
    if(direction != nullptr) *direction = l > 0.0 ? Vector3(e / l) : Vector3(Vector3::Zero());
    if(ratio != nullptr) *ratio = l > 0.0 ? (fc.u[pt.first + 1] - fc.u[pt.first]) / l : 0.0;
  }
  return loc;
}

/// The chord error of curve `c` of `features` between arc lengths s0 < s1: the largest
/// distance of the vertices of its input polyline strictly between them from the chord
/// joining its points at s0 and s1 (Euclidean).
template <class SurfaceTraits>
double chord_deviation(const SurfaceTraits& surface, const Surface_features& features, int c, double s0, double s1)
{
  const Feature_curve& fc = features.curves[std::size_t(c)];
  auto point = [&](const typename SurfaceTraits::Location& loc) {
    const auto q = surface.point(loc);
    return Vector3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())); };
  const Vector3 a = point(curve_location(surface, features, c, s0)), b = point(curve_location(surface, features, c, s1));
  const Vector3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const std::size_t m = fc.vertices.size();
  double d = 0.0;
  for(std::size_t i = std::size_t(std::upper_bound(fc.u.begin(), fc.u.end(), s0) - fc.u.begin()); i < m && fc.u[i] < s1; ++i)
  {
    const std::size_t seg = std::min(i, m - 2);
    const auto q = surface.face_points(std::size_t(fc.segment_face[seg]))[fc.segment_corners[seg][i == m - 1 ? 1 : 0]];
    const Vector3 x(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    const double t = l2 > 0.0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    d = std::max(d, (x - a - t * ab).norm());
  }
  return d;
}

/// Closest point of q in the triangle (a, b, c) as barycentric coordinates (Ericson,
/// Real-Time Collision Detection, 5.1.5).
inline std::array<double, 3> closest_barycentric(const Vector3& q, const Vector3& a, const Vector3& b, const Vector3& c)
{
  const Vector3 ab = b - a, ac = c - a, ap = q - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if(d1 <= 0.0 && d2 <= 0.0) return {{1.0, 0.0, 0.0}};
  const Vector3 bp = q - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if(d3 >= 0.0 && d4 <= d3) return {{0.0, 1.0, 0.0}};
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) { const double v = d1 / (d1 - d3); return {{1.0 - v, v, 0.0}}; }
  const Vector3 cp = q - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if(d6 >= 0.0 && d5 <= d6) return {{0.0, 0.0, 1.0}};
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) { const double w = d2 / (d2 - d6); return {{1.0 - w, 0.0, w}}; }
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  { const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6)); return {{0.0, 1.0 - w, w}}; }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  return {{1.0 - v - w, v, w}};
}

/// The closest point of the surface to `q` near `hint` without leaving the hint's patch:
/// a walk over the faces across the edges that the barycentric coordinates of `q` point
/// to, which stops at a feature edge (or a border) and takes the closest point of the
/// face it stopped in.  The walk is local (at most 64 faces), as the optimizer's moves are.
template <class SurfaceTraits>
typename SurfaceTraits::Location
project_in_patch(const SurfaceTraits& surface, const Surface_features& features, const Vector3& q,
                 const typename SurfaceTraits::Location& hint)
{
  typedef typename SurfaceTraits::Location Location;
  auto corners = [&](std::size_t f) {
    const auto p = surface.face_points(f);
    std::array<Vector3, 3> r;
    for(int k = 0; k < 3; ++k) r[k] = Vector3(CGAL::to_double(p[k].x()), CGAL::to_double(p[k].y()), CGAL::to_double(p[k].z()));
    return r;
  };
  std::size_t f = surface.face_index(hint.first), prev = std::size_t(-1);
  for(int step = 0; step < 64; ++step)
  {
    const std::array<Vector3, 3> c = corners(f);
    const Vector3 e1 = c[1] - c[0], e2 = c[2] - c[0], d = q - c[0];
    const double a11 = e1.dot(e1), a12 = e1.dot(e2), a22 = e2.dot(e2), det = a11 * a22 - a12 * a12;
    if(!(det > 1e-300)) break;
    const double r1 = e1.dot(d), r2 = e2.dot(d);
    const double u = (a22 * r1 - a12 * r2) / det, v = (a11 * r2 - a12 * r1) / det;
    const std::array<double, 3> b = {{1.0 - u - v, u, v}};
    const int k = int(std::min_element(b.begin(), b.end()) - b.begin());
    if(b[k] >= 0.0) return Location(surface.face(f), b);
    const int e = (k + 1) % 3;   // the edge opposite corner k
    const std::uint32_t g = features.adjacency[f][e];
    if(g == Surface_features::no_face || features.edge_curve[f][e] >= 0 || std::size_t(g) == prev)
      return Location(surface.face(f), closest_barycentric(q, c[0], c[1], c[2]));
    prev = f;
    f = g;
  }
  const std::array<Vector3, 3> c = corners(f);
  return Location(surface.face(f), closest_barycentric(q, c[0], c[1], c[2]));
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_SURFACE_FEATURES_H
