// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_METRIC_FIELD_TRAITS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_METRIC_FIELD_TRAITS_H

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Detection of the optional members of the MetricField concept.

// Whether a metric field provides root(location, point) (Q = S R, Sec. 2.1).
template <typename Field, typename Location, typename Point, typename = void>
struct Has_root : std::false_type {};
template <typename Field, typename Location, typename Point>
struct Has_root<Field, Location, Point,
                std::void_t<decltype(std::declval<const Field&>().root(std::declval<const Location&>(),
                                                                       std::declval<const Point&>()))> >
  : std::true_type {};

// Whether a metric field provides embedding(location, point) and
// embedding_jacobian(location, point), an explicit embedding into R^6 (Sec. 4.4).
template <typename Field, typename Location, typename Point, typename = void>
struct Has_embedding : std::false_type {};
template <typename Field, typename Location, typename Point>
struct Has_embedding<Field, Location, Point,
                     std::void_t<decltype(std::declval<const Field&>().embedding(std::declval<const Location&>(),
                                                                                  std::declval<const Point&>())),
                                 decltype(std::declval<const Field&>().embedding_jacobian(
                                   std::declval<const Location&>(), std::declval<const Point&>()))> >
  : std::true_type {};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_METRIC_FIELD_TRAITS_H
