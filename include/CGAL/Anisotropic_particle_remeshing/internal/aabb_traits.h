// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_AABB_TRAITS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_AABB_TRAITS_H

// The AABB tree traits and segment primitive under their names of the CGAL release in
// use: CGAL 6.0 renamed them `AABB_traits_3` and `AABB_segment_primitive_3` (the old
// headers remain, with a deprecation warning); CGAL 5.5 has only the old names.

#include <CGAL/config.h>
#include <CGAL/version.h>

#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
#  include <CGAL/AABB_segment_primitive_3.h>
#  include <CGAL/AABB_traits_3.h>
#else
#  include <CGAL/AABB_segment_primitive.h>
#  include <CGAL/AABB_traits.h>
#endif

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
template <typename GeomTraits, typename Primitive>
using AABB_traits_t = CGAL::AABB_traits_3<GeomTraits, Primitive>;
template <typename GeomTraits, typename Iterator>
using AABB_segment_primitive_t = CGAL::AABB_segment_primitive_3<GeomTraits, Iterator>;
#else
template <typename GeomTraits, typename Primitive>
using AABB_traits_t = CGAL::AABB_traits<GeomTraits, Primitive>;
template <typename GeomTraits, typename Iterator>
using AABB_segment_primitive_t = CGAL::AABB_segment_primitive<GeomTraits, Iterator>;
#endif

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_AABB_TRAITS_H
