// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_PARALLEL_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_PARALLEL_H

#include <CGAL/tags.h>
#include <CGAL/use.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Index loops of the optimizer.  Every loop body writes only to its own index, and
// every reduction is done afterwards in index order, so results do not depend on the
// number of threads (bitwise).
template <typename ConcurrencyTag, typename Body>
void parallel_for_each_index(std::size_t n, const Body& body, std::size_t grain = 256)
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && n > grain)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r)
                      {
                        for(std::size_t i = r.begin(); i != r.end(); ++i)
                          body(i);
                      });
    return;
  }
#endif
  CGAL_USE(grain);
  for(std::size_t i = 0; i < n; ++i)
    body(i);
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_PARALLEL_H
