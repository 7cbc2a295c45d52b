// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_NEIGHBOR_LISTS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_NEIGHBOR_LISTS_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Fuzzy_ellipsoid.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>

#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Verlet-style neighbour lists of the particles (Sec. 4.1, "neighbours within 5 sigma
// in the embedding space").  The lists are built with a CGAL Kd-tree queried by one
// ellipsoid per particle (the particle's own metric, so that the Euclidean search
// region follows the stretch instead of a sphere of radius 5 sigma / sqrt(lambda_min)),
// with a radius enlarged by a skin; they stay valid, and are reused across
// iterations, until some particle has moved by more than half the skin in its metric.
// A pair is kept when either side finds it (the pair metric is the mean of the two).
class Neighbor_lists
{
  typedef CGAL::Simple_cartesian<double>                              SC;
  typedef SC::Point_3                                                 Tree_point;
  typedef CGAL::Pointer_property_map<Tree_point>::const_type          Tree_point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Tree_point_map, CGAL::Search_traits_3<SC> > Tree_traits;
  // with the points cache, leaves test contiguous coordinates, not points behind indices
  typedef CGAL::Kd_tree<Tree_traits, CGAL::Sliding_midpoint<Tree_traits>, CGAL::Tag_true, CGAL::Tag_true> Tree;

  struct Access
  {
    const std::vector<Tree_point>* pts;
    Eigen::Vector3d operator()(std::size_t i) const
    { const Tree_point& p = (*pts)[i]; return Eigen::Vector3d(p.x(), p.y(), p.z()); }
  };

public:
  // `query_tensor[i]` is the full-rank tensor A_i of the ellipsoid of particle i,
  // `radius[i]` its radius (metric units).  Builds the symmetric lists in CSR form.
  template <typename ConcurrencyTag>
  void build(const std::vector<Eigen::Vector3d>& x,
             const std::vector<Eigen::Matrix3d>& query_tensor,
             const std::vector<double>& radius)
  {
    const std::size_t n = x.size();
    m_tree_points.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      m_tree_points[i] = Tree_point(x[i][0], x[i][1], x[i][2]);
    Tree_point_map pm(m_tree_points.data());
    Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n),
              typename Tree::Splitter(), Tree_traits(pm));
    tree.build();

    std::vector<std::vector<std::uint32_t> > found(n);
    const Access access{&m_tree_points};
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      std::vector<std::size_t> out;
      Fuzzy_ellipsoid<Tree_traits, Access> q(x[i], query_tensor[i], radius[i], access);
      tree.search(std::back_inserter(out), q);
      std::vector<std::uint32_t>& f = found[i];
      f.reserve(out.size());
      for(std::size_t j : out)
        if(j != i) f.push_back(static_cast<std::uint32_t>(j));
      std::sort(f.begin(), f.end());
    }, 64);

    m_candidates_found = 0;
    for(const auto& f : found) m_candidates_found += f.size();
    symmetrize<ConcurrencyTag>(found);
    index_pairs<ConcurrencyTag>();
    // the energy only walks the pairs: the CSR neighbour array and the tree points are
    // not needed any more
    std::vector<std::uint32_t>().swap(m_neighbors);
    std::vector<Tree_point>().swap(m_tree_points);
    m_reference = x;
    ++m_builds;
  }

  std::size_t size() const { return m_offsets.empty() ? 0 : m_offsets.size() - 1; }
  std::size_t number_of_entries() const { return m_entry_pair.size(); }
  // each unordered pair {i, j}, i < j, once
  std::size_t number_of_pairs() const { return m_pairs.size(); }
  const std::pair<std::uint32_t, std::uint32_t>& pair(std::size_t p) const { return m_pairs[p]; }
  // for the k-th entry of the CSR lists: its pair, and whether the entry's owner is the
  // pair's first particle
  std::uint32_t entry_pair(std::size_t k) const { return m_entry_pair[k]; }
  bool entry_is_first(std::size_t k) const { return m_entry_first[k] != 0; }
  std::size_t offset(std::size_t i) const { return m_offsets[i]; }
  std::size_t number_of_builds() const { return m_builds; }
  // positions at the last build, for the skin test
  const std::vector<Eigen::Vector3d>& reference_positions() const { return m_reference; }
  void invalidate() { m_reference.clear(); }
  bool valid() const { return !m_reference.empty(); }

private:
  // union of "i found j" and "j found i", each list sorted (deterministic order).  Each
  // found list is sorted (by its query); the lists of who found i are made sorted by a
  // counting sort in index order; the two are merged per particle in parallel.  (Sorting
  // the unsorted union of both in place instead took 1.8 s of the 6.2 s of a rebuild for
  // 1,000,000 particles on the 4M-triangle cyclide, twice the time per particle of
  // 128,000; the merge takes 0.93 s.)
  template <typename ConcurrencyTag>
  void symmetrize(std::vector<std::vector<std::uint32_t> >& found)
  {
    const std::size_t n = found.size();
    std::vector<std::size_t> found_by_offsets;
    std::vector<std::uint32_t> found_by;
    transpose(found, found_by_offsets, found_by);
    std::vector<std::size_t> count(n);
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      count[i] = union_size(found[i].data(), found[i].data() + found[i].size(),
                            found_by.data() + found_by_offsets[i], found_by.data() + found_by_offsets[i + 1]);
    }, 256);
    m_offsets.assign(n + 1, 0);
    for(std::size_t i = 0; i < n; ++i) m_offsets[i + 1] = m_offsets[i] + count[i];
    std::vector<std::size_t>().swap(count);
    m_neighbors.resize(m_offsets[n]);
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      std::set_union(found[i].begin(), found[i].end(),
                     found_by.begin() + found_by_offsets[i], found_by.begin() + found_by_offsets[i + 1],
                     m_neighbors.begin() + m_offsets[i]);
      std::vector<std::uint32_t>().swap(found[i]);
    }, 256);
  }

  // the lists of the particles that found each particle, in CSR form: filled in index
  // order, so each list is sorted
  static void transpose(const std::vector<std::vector<std::uint32_t> >& found,
                        std::vector<std::size_t>& offsets, std::vector<std::uint32_t>& by)
  {
    const std::size_t n = found.size();
    offsets.assign(n + 1, 0);
    for(const auto& f : found)
      for(std::uint32_t j : f) ++offsets[j + 1];
    for(std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
    by.resize(offsets[n]);
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for(std::size_t i = 0; i < n; ++i)
      for(std::uint32_t j : found[i]) by[fill[j]++] = static_cast<std::uint32_t>(i);
  }

  // the size of the union of two sorted ranges without repeated elements
  static std::size_t union_size(const std::uint32_t* a, const std::uint32_t* ae,
                                const std::uint32_t* b, const std::uint32_t* be)
  {
    std::size_t common = 0;
    const std::size_t total = std::size_t(ae - a) + std::size_t(be - b);
    while(a != ae && b != be)
    {
      if(*a < *b) ++a;
      else if(*b < *a) ++b;
      else { ++common; ++a; ++b; }
    }
    return total - common;
  }

  // numbers the pairs i < j in list order and links every CSR entry to its pair (the
  // pairs of particle i are numbered from the count of those of the particles before it,
  // so the numbering does not depend on the threads)
  template <typename ConcurrencyTag>
  void index_pairs()
  {
    const std::size_t n = size();
    m_entry_pair.assign(m_neighbors.size(), 0);
    m_entry_first.assign(m_neighbors.size(), 0);
    // the entries j > i of a sorted list are its last ones
    std::vector<std::size_t> first_upper(n), pair_offset(n + 1, 0);
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      const auto b = m_neighbors.begin() + m_offsets[i], e = m_neighbors.begin() + m_offsets[i + 1];
      first_upper[i] = std::size_t(std::upper_bound(b, e, std::uint32_t(i)) - m_neighbors.begin());
    }, 256);
    for(std::size_t i = 0; i < n; ++i) pair_offset[i + 1] = pair_offset[i] + (m_offsets[i + 1] - first_upper[i]);
    m_pairs.resize(pair_offset[n]);
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      std::size_t p = pair_offset[i];
      for(std::size_t k = first_upper[i]; k < m_offsets[i + 1]; ++k, ++p)
      {
        m_entry_pair[k] = static_cast<std::uint32_t>(p);
        m_entry_first[k] = 1;
        m_pairs[p] = std::make_pair(static_cast<std::uint32_t>(i), m_neighbors[k]);
      }
    }, 256);
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      for(std::size_t k = m_offsets[i]; k < m_offsets[i + 1]; ++k)
        if(m_neighbors[k] < i)
        {
          const std::size_t j = m_neighbors[k];
          const auto b = m_neighbors.begin() + m_offsets[j], e = m_neighbors.begin() + m_offsets[j + 1];
          const std::size_t kj = std::size_t(std::lower_bound(b, e, std::uint32_t(i)) - m_neighbors.begin());
          m_entry_pair[k] = m_entry_pair[kj];
        }
    }, 256);
  }

  std::vector<std::pair<std::uint32_t, std::uint32_t> > m_pairs;
  std::vector<std::uint32_t> m_entry_pair;
  std::vector<std::uint8_t> m_entry_first;
  std::vector<Tree_point> m_tree_points;
  std::vector<std::size_t> m_offsets;
  std::vector<std::uint32_t> m_neighbors;
  std::vector<Eigen::Vector3d> m_reference;
  std::size_t m_candidates_found = 0;
  std::size_t m_builds = 0;
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_NEIGHBOR_LISTS_H
