// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_FUZZY_ELLIPSOID_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_FUZZY_ELLIPSOID_H

#include <CGAL/Dimension.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// A query item for CGAL::Kd_tree (concept FuzzyQueryItem): the ellipsoid
// { x : (x - c)^T A (x - c) <= r^2 } with A symmetric positive definite.  Points are
// stored in the tree as indices into `points` (a contiguous array of Eigen::Vector3d
// seen through a property map).  CGAL's Fuzzy_sphere and the per-axis weights of
// Weighted_Minkowski_distance cannot express a full 3x3 metric, hence this class.
//
// Box tests: the ellipsoid's bounding box (half-extents r sqrt((A^-1)_ii)) prunes a
// node; a node whose 8 corners are all inside is reported whole (the ellipsoid is convex).
// (A separating-axis test on the ellipsoid's principal axes as well prunes more -- the
// default program run tests 16.2 million points instead of 29.3 million, 12.1 million
// boxes instead of 14.6 million -- but the eigen-decomposition per query and the extra
// tests cost more than the pruning saves: list rebuilds 0.58-0.60 s instead of
// 0.54-0.56 s on one thread for that run, 0.50-0.53 instead of 0.45-0.48 s on the
// cyclide of the benchmark; the leaves already test the ellipsoid exactly.)
template <typename Traits, typename PointAccess>
class Fuzzy_ellipsoid
{
public:
  typedef std::size_t              Point_d;
  typedef double                   FT;
  typedef CGAL::Dimension_tag<3>   Dimension;

  Fuzzy_ellipsoid(const Eigen::Vector3d& c, const Eigen::Matrix3d& A, double r, const PointAccess& access)
    : m_c(c), m_A(A), m_r2(r * r), m_access(access)
  {
    const Eigen::Matrix3d Ai = A.inverse();
    for(int i = 0; i < 3; ++i)
      m_half[i] = r * std::sqrt(std::max(0.0, Ai(i, i)));
  }

  bool contains(const Point_d& i) const { return inside(m_access(i)); }

  // used by a tree with a points cache: the coordinates of a point, contiguous
  template <typename Coord_iterator>
  bool contains_point_given_as_coordinates(Coord_iterator begin, Coord_iterator /* end */) const
  {
    const Eigen::Vector3d p(begin[0], begin[1], begin[2]);
    return inside(p);
  }

  template <typename Box>
  bool inner_range_intersects(const Box& b) const
  {
    for(int i = 0; i < 3; ++i)
      if(m_c[i] + m_half[i] < b.min_coord(i) || m_c[i] - m_half[i] > b.max_coord(i))
        return false;
    return true;
  }

  template <typename Box>
  bool outer_range_contains(const Box& b) const
  {
    for(int i = 0; i < 3; ++i)   // a box not inside the bounding box is not inside
      if(b.min_coord(i) < m_c[i] - m_half[i] || b.max_coord(i) > m_c[i] + m_half[i])
        return false;
    for(int k = 0; k < 8; ++k)
    {
      const Eigen::Vector3d q((k & 1) ? b.max_coord(0) : b.min_coord(0),
                              (k & 2) ? b.max_coord(1) : b.min_coord(1),
                              (k & 4) ? b.max_coord(2) : b.min_coord(2));
      if(!inside(q))
        return false;
    }
    return true;
  }

private:
  bool inside(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - m_c;
    return d.dot(m_A * d) <= m_r2;
  }

  Eigen::Vector3d m_c;
  Eigen::Matrix3d m_A;
  double m_r2;
  double m_half[3];
  PointAccess m_access;
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_FUZZY_ELLIPSOID_H
