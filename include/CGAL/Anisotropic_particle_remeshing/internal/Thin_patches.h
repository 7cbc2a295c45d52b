// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_THIN_PATCHES_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_THIN_PATCHES_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Surface_features.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Thin patches: a patch (the faces between feature curves) that is a strip narrower than
// the rows of particles its curves put along it.  The particles of the curves around it
// tile it alone (two rows, one on each side, and the triangles between them); a surface
// particle in it would have no room (Fig. 5 of the paper: the unit square under the metric
// diag(1000^2, 1) is, in the metric, a strip 1000 long and 1 wide, the spacing of 2,000
// particles; the CAD strips between two close creases).  The sampling of the features
// follows from it:
//   - no surface particle is sampled in a thin patch (its share goes to its curves);
//   - the curves of a strip narrower than the spacing h are sampled at about its width
//     (the triangles between the rows then have their angles near 60 degrees, not a base
//     of h on a height of the width), at most twice as densely as the surface;
//   - the two rows of a strip are staggered: one of them, chosen by the distances in the
//     metric to the rows placed before it, has half intervals at its ends (k + 1 particles
//     at (j - 1/2) L / (k + 1), j = 1..k+1, instead of k at j L / (k + 1)), so that the
//     triangles between them are near equilateral, not right isosceles;
//   - their particles do not slide: the Gaussian force between the rows is negligible at
//     a distance of one spacing (5 sigma cut-off), so sliding only equalizes the end
//     intervals and would shift a staggered row back into line.

/// What the patches hold: their metric area (Eq. 26), the metric length of the curves
/// around them (each side of a curve counts for the patch on that side), and per patch the
/// curves that bound it with their length on that side.
struct Patch_boundaries
{
  std::vector<double> area, perimeter;
  std::vector<std::vector<std::pair<int, double> > > sides;
  /// the width of patch p as a strip: 2 A / P (A = w L, P = 2 (L + w) for a w x L strip)
  double width(std::size_t p) const
  {
    return perimeter[p] > 0.0 ? 2.0 * area[p] / perimeter[p] : std::numeric_limits<double>::infinity();
  }
};

/// measures the patches of `features`: `face_area[f]` is the metric area of input face f,
/// `length(f, ka, kb)` the metric length of its edge between corners ka and kb
template <class EdgeLength>
Patch_boundaries measure_patches(const Surface_features& features, const std::vector<double>& face_area,
                                 const EdgeLength& length)
{
  const std::size_t np = features.number_of_patches();
  Patch_boundaries b;
  b.area.assign(np, 0.0);
  b.perimeter.assign(np, 0.0);
  b.sides.assign(np, {});
  std::vector<std::map<int, double> > side(np);
  for(std::size_t f = 0; f < features.edge_curve.size() && f < face_area.size(); ++f)
  {
    const std::size_t p = std::size_t(features.patch_of_face(f));
    b.area[p] += face_area[f];
    for(int k = 0; k < 3; ++k)
    {
      const int c = features.edge_curve[f][k];
      if(c < 0) continue;
      const double l = length(int(f), k, (k + 1) % 3);
      b.perimeter[p] += l;
      side[p][c] += l;
    }
  }
  for(std::size_t p = 0; p < np; ++p) b.sides[p].assign(side[p].begin(), side[p].end());
  return b;
}

/// Whether each patch is thin for the spacing h: its width 2A/P leaves no room for a row
/// of surface particles between the rows of its curves (rows are (sqrt 3 / 2) h apart:
/// below one and a half of them), and it is elongated (P^2 / A above 40, a strip at least
/// about 8 times longer than wide): a small compact patch keeps its surface particles (a
/// hexagon of curve particles needs its centre).
inline std::vector<char> thin_patches(const Patch_boundaries& b, double h)
{
  const double row = 0.5 * std::sqrt(3.0) * h;
  std::vector<char> thin(b.area.size(), 0);
  for(std::size_t p = 0; p < thin.size(); ++p)
    thin[p] = char(b.area[p] > 0.0 && b.width(p) < 1.5 * row && b.perimeter[p] * b.perimeter[p] > 40.0 * b.area[p]);
  return thin;
}

/// The sampling density of every curve for the spacing h (`Feature_curve::density`, used by
/// adapt_curves()): where a curve bounds a thin patch of width w below 1.1 h, h / (1.1 w)
/// (a row spacing of 1.1 w across w makes triangles with angles of 49 to 62 degrees), at
/// most 2; 1 elsewhere.
inline void set_thin_densities(Surface_features& features, const Patch_boundaries& b,
                               const std::vector<char>& thin, double h)
{
  for(Feature_curve& fc : features.curves) fc.density = 1.0;
  for(std::size_t p = 0; p < thin.size(); ++p)
  {
    if(!thin[p]) continue;
    const double d = std::clamp(h / (1.1 * b.width(p)), 1.0, 2.0);
    for(const auto& cl : b.sides[p])
      features.curves[std::size_t(cl.first)].density = std::max(features.curves[std::size_t(cl.first)].density, d);
  }
}

/// The spacing h of the surface particles with thin patches: the smallest h at which the
/// anchors, the curve particles (curve_particle_count(), after adapt_curves(h)) and the
/// surface particles of the other patches, A_rest / ((sqrt 3 / 2) h^2) hexagonal cells
/// less the half cells of the curve particles on their sides (as in feature_spacing()),
/// are at most n.  Bisection (the count decreases with h), from the spacing of
/// feature_spacing() `h0`.
template <class SurfaceTraits>
double thin_patch_spacing(const SurfaceTraits& surface, Surface_features& features, const Patch_boundaries& b,
                          const std::vector<char>& thin, std::size_t n, double h0, double eps)
{
  double rest_area = 0.0;
  std::vector<double> rest_sides(features.curves.size(), 0.0);   // sides on patches that are not thin
  for(std::size_t p = 0; p < thin.size(); ++p)
  {
    if(thin[p]) continue;
    rest_area += b.area[p];
    for(const auto& cl : b.sides[p]) rest_sides[std::size_t(cl.first)] += cl.second;
  }
  auto count = [&](double h) {
    adapt_curves(surface, features, h, eps);
    double total = double(features.number_of_anchors()), half_cells = 0.0;
    for(std::size_t c = 0; c < features.curves.size(); ++c)
    {
      const Feature_curve& fc = features.curves[c];
      const double k = double(curve_particle_count(fc, h));
      total += k;
      if(fc.length() > 0.0) half_cells += 0.5 * k * rest_sides[c] / fc.length();
    }
    return total + std::max(0.0, rest_area / (0.5 * std::sqrt(3.0) * h * h) - half_cells);
  };
  double lo = 0.25 * h0, hi = 4.0 * h0;
  for(int i = 0; i < 60 && count(hi) > double(n); ++i) hi *= 2.0;
  for(int i = 0; i < 60; ++i)
  {
    const double mid = std::sqrt(lo * hi);
    (count(mid) > double(n) ? lo : hi) = mid;
  }
  adapt_curves(surface, features, hi, eps);
  return hi;
}

/// The arc lengths of the particles inside curve `c` for `k` of them (curve_particle_count()):
/// evenly in U (adapt_curves()), at j U / (k + 1), j = 1..k, or with `half` (a staggered
/// row) at (j - 1/2) U / (k + 1), j = 1..k+1; with turns (and k from the spacing h that
/// curve_particle_count() was given, `h` here; not for a staggered row), evenly in each
/// piece between turns and on each turn; each mapped back to the metric arc length s
inline std::vector<double> curve_sample_arc_lengths(const Feature_curve& fc, std::size_t k, bool half, double h = 0.0)
{
  std::vector<double> Us;
  const std::vector<std::size_t> pieces = half || !(h > 0.0) ? std::vector<std::size_t>() : turn_piece_intervals(fc, h);
  std::size_t total = 0;
  for(std::size_t q : pieces) total += q;
  if(!pieces.empty() && total == k + 1)
  {
    double from = 0.0;
    for(std::size_t i = 0; i < pieces.size(); ++i)
    {
      const double to = i < fc.turns.size() ? fc.U[fc.turns[i]] : fc.U.back();
      for(std::size_t j = 1; j < pieces[i]; ++j) Us.push_back(from + (to - from) * double(j) / double(pieces[i]));
      if(i < fc.turns.size()) Us.push_back(to);
      from = to;
    }
  }
  else
  {
    const std::size_t m = half ? k + 1 : k;
    for(std::size_t j = 1; j <= m; ++j) Us.push_back(fc.U.back() * (double(j) - (half ? 0.5 : 0.0)) / double(k + 1));
  }
  std::vector<double> r;
  for(double x : Us)
  {
    const auto it = std::upper_bound(fc.U.begin(), fc.U.end(), x);
    const std::size_t seg = std::min(std::size_t(std::max<std::ptrdiff_t>(1, it - fc.U.begin())) - 1, fc.U.size() - 2);
    const double dU = fc.U[seg + 1] - fc.U[seg];
    const double tt = dU > 0.0 ? std::clamp((x - fc.U[seg]) / dU, 0.0, 1.0) : 0.5;
    r.push_back(fc.u[seg] + tt * (fc.u[seg + 1] - fc.u[seg]));
  }
  return r;
}

/// Per curve, whether it bounds a thin patch
inline std::vector<char> curves_of_thin_patches(const Surface_features& features, const Patch_boundaries& b,
                                                const std::vector<char>& thin)
{
  std::vector<char> r(features.curves.size(), 0);
  for(std::size_t p = 0; p < thin.size(); ++p)
    if(thin[p])
      for(const auto& cl : b.sides[p]) r[std::size_t(cl.first)] = 1;
  return r;
}

/// How well the candidate row `candidate` (points of one curve) stands off the rows placed
/// before it: the sum, over at most 64 of its points evenly chosen, of the distance to the
/// nearest point of `placed` (`distance(a, b)` in the metric).  The staggered one of two
/// rows scores higher than the one in line with its neighbour.
template <class Point, class Distance>
double stagger_score(const std::vector<Point>& candidate, const std::vector<Point>& placed, const Distance& distance)
{
  if(candidate.empty() || placed.empty()) return 0.0;
  const std::size_t samples = std::min<std::size_t>(64, candidate.size());
  double sum = 0.0;
  for(std::size_t j = 0; j < samples; ++j)
  {
    const Point& a = candidate[(j * candidate.size() + candidate.size() / 2) / samples];
    double best = std::numeric_limits<double>::infinity();
    for(const Point& q : placed) best = std::min(best, distance(a, q));
    sum += best;
  }
  return sum;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_THIN_PATCHES_H
