// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_BUILDER_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_BUILDER_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Dual_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Labelled_refinement.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The region complex of a labelled refinement and its dual (RVD_DUAL_NOTES.md, section 2):
// purely combinatorial, no geometric predicate decides the connectivity.
//  - a refined vertex where k >= 3 regions meet gives a dual polygon, its corners in the
//    counterclockwise order of the regions around the vertex (so the dual is oriented like
//    the input);
//  - the closed-ball conditions are checked on the regions: each region is a disk (one fan
//    at each of its vertices, Euler characteristic 1), two adjacent regions share exactly one
//    arc (two arc end points), each region meets the input boundary in at most one arc and
//    each boundary loop meets at least three regions.

struct Region_complex
{
  std::vector<std::vector<int> > polygons;   // dual polygons (k >= 3 corners, counterclockwise)
  std::vector<int> polygon_faces;            // a refined face at the junction of each polygon
  std::vector<Dual_issue> violations;        // closed-ball conditions that fail
  std::vector<std::uint64_t> pairs;          // adjacent regions (min, max), sorted
  std::vector<int> faces;                    // number of refined faces per region
  std::vector<int> farthest_face;            // face farthest from the site (-1: only the site's face)
  std::vector<double> farthest_distance;
  // the input faces under each region (`Dual_mesh::cell_faces`)
  std::vector<int> cell_first, cell_faces;
};

/// the input faces under each region of `lr`, without repetition and sorted, region `s`
/// at `faces[first[s]]` to `faces[first[s + 1]]`: the sheet its particle stands on, found
/// by the front propagation over the input's connectivity (a counting sort by label)
template <class Refinement>
void collect_cell_faces(const Refinement& lr, std::vector<int>& first, std::vector<int>& faces)
{
  const int nt = int(lr.number_of_triangles()), ns = int(lr.number_of_sites());
  first.assign(std::size_t(ns) + 1, 0);
  for(int t = 0; t < nt; ++t) ++first[std::size_t(lr.label(t)) + 1];
  for(int s = 0; s < ns; ++s) first[s + 1] += first[s];
  faces.resize(std::size_t(nt));
  std::vector<int> pos(first.begin(), first.end() - 1);
  for(int t = 0; t < nt; ++t) faces[std::size_t(pos[lr.label(t)]++)] = lr.parent(t);
  int out = 0;
  for(int s = 0; s < ns; ++s)
  {
    const auto b = faces.begin() + first[s], e = faces.begin() + first[s + 1];
    std::sort(b, e);
    const int n = int(std::unique(b, e) - b);
    std::copy(b, b + n, faces.begin() + out);
    first[s] = out;
    out += n;
  }
  first[ns] = out;
  faces.resize(std::size_t(out));
}

/// fills `rc` from the labels of `lr` (every triangle must be labelled)
template <class ConcurrencyTag, class Refinement>
void analyse_regions(const Refinement& lr, Region_complex& rc)
{
  const int nt = int(lr.number_of_triangles()), nv = int(lr.number_of_vertices()), ns = int(lr.number_of_sites());
  rc = Region_complex();
  // one corner per vertex
  std::vector<int> corner(nv, -1);
  for(int t = 0; t < nt; ++t)
    for(int k = 0; k < 3; ++k)
      if(corner[lr.triangle(t)[k]] < 0) corner[lr.triangle(t)[k]] = 3 * t + k;
  // the runs of labels around every vertex, by fixed blocks (deterministic concatenation);
  // a record is [vertex, border, k, r_0 .. r_{k-1}]
  const int block = 4096, nb = (nv + block - 1) / block;
  std::vector<std::vector<int> > records(nb);
  std::vector<int> single(nv, -1);
  parallel_for_each_index<ConcurrencyTag>(std::size_t(nb), [&](std::size_t b) {
    std::vector<int> seq, runs;
    for(int v = int(b) * block; v < std::min(nv, int(b + 1) * block); ++v)
    {
      if(corner[v] < 0) continue;
      seq.clear(); runs.clear();
      const bool border = lr.visit_star(corner[v], [&](int c) { seq.push_back(lr.label(c / 3)); });
      for(int l : seq) if(runs.empty() || runs.back() != l) runs.push_back(l);
      if(!border && runs.size() > 1 && runs.front() == runs.back()) runs.pop_back();
      if(!border && runs.size() == 1) { single[v] = runs.front(); continue; }
      std::vector<int>& r = records[b];
      r.push_back(v); r.push_back(border ? 1 : 0); r.push_back(int(runs.size()));
      r.insert(r.end(), runs.begin(), runs.end());
    }
  });
  std::vector<long> V(ns, 0), F(ns, 0), B(ns, 0);
  for(int v = 0; v < nv; ++v) if(single[v] >= 0) ++V[single[v]];
  std::vector<char> pinched(ns, 0);
  std::vector<std::uint64_t> endpoints;
  for(const std::vector<int>& r : records)
    for(std::size_t i = 0; i < r.size(); i += 3 + r[i + 2])
    {
      const bool border = r[i + 1] != 0;
      const int k = r[i + 2];
      const int* runs = &r[i + 3];
      bool pinch = false;
      for(int a = 0; a < k; ++a)
      {
        bool repeated = false;
        for(int c = 0; c < a; ++c) if(runs[c] == runs[a]) repeated = true;
        if(repeated)
        {
          pinch = true; pinched[runs[a]] = 1;
#ifdef CGAL_ANISOTROPIC_PARTICLE_REMESHING_VERBOSE
          const Vector3& pv = lr.vertex(r[i]);
          std::fprintf(stderr, "pinch of %d (patch %d) at (%g, %g, %g), runs:", runs[a], lr.site_patch(runs[a]), pv.x(), pv.y(), pv.z());
          for(int c = 0; c < k; ++c) std::fprintf(stderr, " %d(p%d)", runs[c], lr.site_patch(runs[c]));
          std::fprintf(stderr, "%s; faces:", border ? " border" : "");
          lr.visit_star(corner[r[i]], [&](int cc) { std::fprintf(stderr, " %d/f%d/p%d", lr.label(cc / 3), lr.fixed_label(cc / 3), lr.patch(cc / 3)); });
          std::fprintf(stderr, "\n");
#endif
        }
        else ++V[runs[a]];
      }
      const int npairs = border ? k - 1 : (k >= 3 ? k : 0);
      for(int a = 0; a < npairs; ++a)
      {
        const int x = runs[a], y = runs[(a + 1) % k];
        endpoints.push_back(edge_key(std::min(x, y), std::max(x, y)));
      }
      if(k >= 3 && !pinch)
      {
        rc.polygons.push_back(std::vector<int>(runs, runs + k));
        rc.polygon_faces.push_back(corner[r[i]] / 3);
      }
    }
  // faces: counts, region-boundary edges, adjacent pairs, farthest face
  std::vector<char> nbound(nt, 0);
  const int nfb = (nt + block - 1) / block;
  std::vector<std::vector<std::uint64_t> > pair_blocks(nfb);
  parallel_for_each_index<ConcurrencyTag>(std::size_t(nfb), [&](std::size_t b) {
    for(int t = int(b) * block; t < std::min(nt, int(b + 1) * block); ++t)
      for(int k = 0; k < 3; ++k)
      {
        const int n = lr.neighbor(t, k);
        if(n < 0 || lr.label(n / 3) != lr.label(t)) ++nbound[t];
        if(n >= 0 && n / 3 > t && lr.label(n / 3) != lr.label(t))
        {
          const int x = lr.label(t), y = lr.label(n / 3);
          pair_blocks[b].push_back(edge_key(std::min(x, y), std::max(x, y)));
        }
      }
  });
  rc.farthest_face.assign(ns, -1);
  rc.farthest_distance.assign(ns, -1.0);
  for(int t = 0; t < nt; ++t)
  {
    const int l = lr.label(t);
    ++F[l]; B[l] += nbound[t];
    if(!lr.holds_a_site(t) && lr.label_distance(t) > rc.farthest_distance[l])
    { rc.farthest_distance[l] = lr.label_distance(t); rc.farthest_face[l] = t; }
  }
  for(auto& p : pair_blocks) rc.pairs.insert(rc.pairs.end(), p.begin(), p.end());
  std::sort(rc.pairs.begin(), rc.pairs.end());
  rc.pairs.erase(std::unique(rc.pairs.begin(), rc.pairs.end()), rc.pairs.end());
  rc.faces.assign(F.begin(), F.end());
  auto blame_pair = [&](int x, int y) { return rc.farthest_distance[y] > rc.farthest_distance[x] ? y : x; };
  // each region a disk
  for(int s = 0; s < ns; ++s)
  {
    const long chi = V[s] - (3 * F[s] + B[s]) / 2 + F[s];
    if(pinched[s])
      rc.violations.push_back(Dual_issue{"the region of particle " + std::to_string(s) + " touches itself at a vertex", {s}});
    else if(chi != 1)
      rc.violations.push_back(Dual_issue{"the region of particle " + std::to_string(s)
                                         + " is not a topological disk (Euler characteristic " + std::to_string(chi) + ")", {s}});
  }
  // two adjacent regions share one arc: exactly two arc end points
  std::sort(endpoints.begin(), endpoints.end());
  for(std::uint64_t p : rc.pairs)
  {
    const auto range = std::equal_range(endpoints.begin(), endpoints.end(), p);
    const long n = long(range.second - range.first);
    if(n != 2)
    {
      const int x = int(p >> 32), y = int(p & 0xffffffffu);
      rc.violations.push_back(Dual_issue{"the regions of particles " + std::to_string(x) + " and " + std::to_string(y)
                                         + (n == 0 ? " meet along a closed curve" : " share more than one arc"),
                                         {blame_pair(x, y)}});
    }
  }
  // input boundary: walk the border loops of the refinement
  std::vector<int> bedge(nv, -1);   // border corner starting at each border vertex
  for(int t = 0; t < nt; ++t)
    for(int k = 0; k < 3; ++k)
      if(lr.neighbor(t, k) < 0) bedge[lr.triangle(t)[k]] = 3 * t + k;
  std::vector<char> seen(nv, 0);
  std::vector<int> arcs(ns, 0), seq, runs;
  for(int v0 = 0; v0 < nv; ++v0)
  {
    if(bedge[v0] < 0 || seen[v0]) continue;
    seq.clear(); runs.clear();
    for(int v = v0; v >= 0 && !seen[v]; )
    {
      seen[v] = 1;
      const int c = bedge[v];
      seq.push_back(lr.label(c / 3));
      v = lr.triangle(c / 3)[(c % 3 + 1) % 3];
      if(bedge[v] < 0) break;
    }
    for(int l : seq) if(runs.empty() || runs.back() != l) runs.push_back(l);
    if(runs.size() > 1 && runs.front() == runs.back()) runs.pop_back();
    for(int l : runs) ++arcs[l];
    if(runs.size() < 3)
    {
      int worst = runs.front();
      for(int l : runs) worst = blame_pair(worst, l);
      rc.violations.push_back(Dual_issue{"a boundary loop meets only " + std::to_string(runs.size())
                                         + " region(s), at least 3 are needed", {worst}});
    }
  }
  for(int s = 0; s < ns; ++s)
    if(arcs[s] > 1)
      rc.violations.push_back(Dual_issue{"the region of particle " + std::to_string(s)
                                         + " meets the boundary in " + std::to_string(arcs[s]) + " arcs", {s}});
  if(rc.violations.empty()) collect_cell_faces(lr, rc.cell_first, rc.cell_faces);
}

/// splits the dual polygons into triangles: k = 4 by the larger minimum metric quality of
/// the two diagonals (a metric Delaunay choice), k > 4 by clipping the best ear first; a
/// diagonal joining two regions that share an arc elsewhere is avoided (it would make that
/// dual edge non-manifold)
inline void triangulate_polygons(const Region_complex& rc, Dual_mesh& dm, std::size_t& junctions_4)
{
  dm.triangles.clear();
  dm.junction_faces.clear();
  dm.cell_first = rc.cell_first;
  dm.cell_faces = rc.cell_faces;
  auto penalty = [&](int x, int y) {
    return std::binary_search(rc.pairs.begin(), rc.pairs.end(), edge_key(std::min(x, y), std::max(x, y))) ? 10.0 : 0.0; };
  for(std::size_t pi = 0; pi < rc.polygons.size(); ++pi)
  {
    const std::vector<int>& poly = rc.polygons[pi];
    if(poly.size() > 3) ++junctions_4;
    std::vector<int> p = poly;
    while(p.size() > 3)
    {
      const int k = int(p.size());
      int best = 0;
      double bs = -std::numeric_limits<double>::infinity();
      for(int i = 0; i < k; ++i)
      {
        const int a = p[(i + k - 1) % k], b = p[i], c = p[(i + 1) % k];
        double s = signed_quality(dm, a, b, c) - penalty(a, c);
        if(k == 4)   // both triangles of this diagonal
          s = std::min(s, signed_quality(dm, a, c, p[(i + 2) % k]) - penalty(a, c));
        if(s > bs) { bs = s; best = i; }
      }
      dm.triangles.push_back({{p[(best + k - 1) % k], p[best], p[(best + 1) % k]}});
      p.erase(p.begin() + best);
    }
    dm.triangles.push_back({{p[0], p[1], p[2]}});
    // every triangle of the polygon is dual to its junction
    dm.junction_faces.resize(dm.triangles.size(), rc.polygon_faces[pi]);
  }
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_DUAL_BUILDER_H
