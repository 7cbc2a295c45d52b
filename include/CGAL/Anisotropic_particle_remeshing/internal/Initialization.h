// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INITIALIZATION_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INITIALIZATION_H

#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tensor_checks.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Embedded area of every face, Eq. 26:
//   |T| sqrt(det((M_a + M_b + M_c) / 3)),
// with the determinant taken in the plane of the face and M_a, M_b, M_c the metric
// at the face's corners.
template <typename ConcurrencyTag, typename SurfaceTraits, typename MetricField>
std::vector<double> embedded_face_areas(const SurfaceTraits& surface, const MetricField& metric)
{
  typedef typename SurfaceTraits::Location Location;
  const std::size_t nf = surface.number_of_faces();
  std::vector<double> w(nf, 0.0);
  parallel_for_each_index<ConcurrencyTag>(nf, [&](std::size_t i)
  {
    const Vector3& n = surface.face_normal(i);
    if(n.squaredNorm() == 0.0) return;   // degenerate face: no area
    Matrix3 M = Matrix3::Zero();
    for(int k = 0; k < 3; ++k)
    {
      Location loc(surface.face(i), {{0.0, 0.0, 0.0}});
      loc.second[k] = 1.0;
      const Matrix3 Mk = metric(loc, surface.face_points(i)[k]);
      check_tensor(Mk, n, surface.face_points(i)[k]);
      M += Mk;
    }
    const double det = tangent_determinant(restrict_to_tangent(M / 3.0, n));
    w[i] = surface.face_area(i) * std::sqrt(std::max(0.0, det));
  });
  return w;
}

// A uniform double in [0, 1) from 53 random bits (portable, unlike std's distributions).
inline double uniform01(std::mt19937_64& rng) { return (rng() >> 11) * (1.0 / 9007199254740992.0); }

// n locations drawn with density proportional to the weights per unit area (the
// embedded face areas make it sqrt(det M), the adaptive initialization of Valette et
// al. 2008 used in Sec. 4.2).  Faces are chosen by stratified sampling of the
// cumulative weights (one uniform draw in each of n equal strata, which avoids the
// clumps of independent draws), points uniformly inside the face.  Deterministic for
// a given seed.  CGAL's random_location_on_face is not uniform in the triangle, hence
// the square-root construction below.
template <typename SurfaceTraits>
std::vector<typename SurfaceTraits::Location>
sample_locations(const SurfaceTraits& surface, const std::vector<double>& weights,
                 std::size_t n, std::uint64_t seed)
{
  typedef typename SurfaceTraits::Location Location;
  std::vector<double> cdf(weights.size());
  double acc = 0.0;
  for(std::size_t i = 0; i < weights.size(); ++i) { acc += weights[i]; cdf[i] = acc; }
  if(!(acc > 0.0) || !std::isfinite(acc))
    throw Bad_input_error("the embedded area of the surface (Eq. 26) is zero or not finite: "
                          "the metric vanishes everywhere");
  std::mt19937_64 rng(seed);
  std::vector<Location> out;
  out.reserve(n);
  for(std::size_t k = 0; k < n; ++k)
  {
    const double u = (double(k) + uniform01(rng)) / double(n) * acc;
    std::size_t f = std::size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    f = std::min(f, cdf.size() - 1);
    while(weights[f] <= 0.0 && f > 0) --f;   // never a zero-weight face
    const double r1 = std::sqrt(uniform01(rng)), r2 = uniform01(rng);
    out.emplace_back(surface.face(f), std::array<double, 3>{{1.0 - r1, r1 * (1.0 - r2), r1 * r2}});
  }
  return out;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_INITIALIZATION_H
