// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_ANALYTIC_SURFACES_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_ANALYTIC_SURFACES_H

// Triangulated analytic surfaces with their exact principal curvatures: the test and
// benchmark inputs of the paper (ellipsoid of Figs. 2 and 10, Dupin cyclide of Fig. 1
// and Table 2) plus simple shapes with closed-form curvature and planar domains.
//
// Conventions shared by every generator:
// * the output mesh is cleared first; the vertices are created in the documented
//   order, so entry `i` of a returned curvature vector belongs to the `i`-th vertex of
//   `vertices(mesh)` (for `Surface_mesh`, the vertex of index `i`);
// * meshes are triangle meshes, valid and manifold, oriented outward (positive volume
//   for closed ones; +z for planar domains);
// * curvature sign: the shape operator is the differential of the outward unit normal,
//   dn(d) = k d along a principal direction d, so k > 0 where the surface bends away
//   from its normal (k = 1/r on a sphere of radius r);
// * `k_min`, `k_max` are ordered by absolute value and the frame is right-handed:
//   d_min x d_max = normal.

#include <CGAL/Anisotropic_particle_remeshing/internal/curvature_tensor.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_type_config.h>

#include <boost/graph/graph_traits.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

typedef std::array<std::size_t, 3> Triangle_indices;

/// An indexed triangle soup with coordinates as Eigen vectors.
struct Triangle_soup
{
  std::vector<Vector3> points;
  std::vector<Triangle_indices> triangles;
};

/// Clears `mesh` and fills it with `soup`, vertices in point order.  CGAL::Euler::add_face
/// is what `polygon_soup_to_polygon_mesh` calls; using it directly avoids the soup
/// orientation machinery (our soups are consistently oriented by construction).
template <typename TriangleMesh>
void soup_to_mesh(const Triangle_soup& soup, TriangleMesh& mesh)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;

  CGAL::clear(mesh);
  // exact sizes up front (e = v + f - chi, chi <= 2), so that the mesh's arrays do not
  // grow by doubling, which would leave up to half of their memory unused
  reserve(mesh, static_cast<typename Graph_traits::vertices_size_type>(soup.points.size()),
          static_cast<typename Graph_traits::edges_size_type>(soup.points.size() + soup.triangles.size() + 2),
          static_cast<typename Graph_traits::faces_size_type>(soup.triangles.size()));
  Vertex_point_map vpm = get(CGAL::vertex_point, mesh);
  std::vector<vertex_descriptor> vertex_of;
  vertex_of.reserve(soup.points.size());
  for(const Vector3& p : soup.points)
  {
    const vertex_descriptor v = add_vertex(mesh);
    put(vpm, v, Point(p.x(), p.y(), p.z()));
    vertex_of.push_back(v);
  }
  for(const Triangle_indices& t : soup.triangles)
  {
    const std::array<vertex_descriptor, 3> vs = {{vertex_of[t[0]], vertex_of[t[1]], vertex_of[t[2]]}};
    const face_descriptor f = CGAL::Euler::add_face(vs, mesh);
    CGAL_assertion(f != Graph_traits::null_face());
    CGAL_USE(f);
  }
}

/// Triangles of an `nu` x `nv` vertex grid, vertex (i, j) of index i*nv + j, optionally
/// wrapped in i and/or j.  Each cell is split along (i,j)-(i+1,j+1), or along the other
/// diagonal on every other cell when `alternate`; triangles are counter-clockwise in
/// the (i, j) parameter plane, i.e.\ their normal is along X_i x X_j.
inline std::vector<Triangle_indices> grid_triangles(std::size_t nu, std::size_t nv,
                                                    bool wrap_u, bool wrap_v, bool alternate)
{
  std::vector<Triangle_indices> triangles;
  const std::size_t cells_u = wrap_u ? nu : nu - 1;
  const std::size_t cells_v = wrap_v ? nv : nv - 1;
  triangles.reserve(2 * cells_u * cells_v);
  for(std::size_t i = 0; i < cells_u; ++i)
    for(std::size_t j = 0; j < cells_v; ++j)
    {
      const std::size_t i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      const std::size_t v00 = i * nv + j, v10 = i1 * nv + j, v01 = i * nv + j1, v11 = i1 * nv + j1;
      if(!alternate || (i + j) % 2 == 0)
      {
        triangles.push_back({{v00, v10, v11}});
        triangles.push_back({{v00, v11, v01}});
      }
      else
      {
        triangles.push_back({{v00, v10, v01}});
        triangles.push_back({{v10, v11, v01}});
      }
    }
  return triangles;
}

/// The principal curvatures `k1` along the unit tangent `d1` and `k2` along n x d1,
/// ordered by absolute value, with the right-handed frame d_min x d_max = n.
inline Principal_curvatures principal_curvatures(double k1, const Vector3& d1, double k2,
                                                 const Vector3& n)
{
  Principal_curvatures c;
  c.normal = n;
  const Vector3 d2 = n.cross(d1);
  if(std::abs(k1) <= std::abs(k2))
  {
    c.k_min = k1; c.d_min = d1;
    c.k_max = k2; c.d_max = d2;
  }
  else
  {
    c.k_min = k2; c.d_min = d2;
    c.k_max = k1; c.d_max = -d1;
  }
  return c;
}

/// Principal curvatures from a symmetric tensor `W` whose restriction to the tangent
/// plane of the unit normal `n` is the shape operator.  The 2x2 eigen-problem is solved
/// in closed form (angle 0.5 atan2(2q, p - r)), which also behaves at umbilics and keeps
/// <Eigen/Eigenvalues> out of this light header.
inline Principal_curvatures principal_curvatures_from_shape_operator(const Matrix3& W,
                                                                     const Vector3& n)
{
  const Vector3 t1 = n.unitOrthogonal();
  const Vector3 t2 = n.cross(t1);
  const double p = t1.dot(W * t1), q = t1.dot(W * t2), r = t2.dot(W * t2);
  const double mean = 0.5 * (p + r), deviation = std::hypot(0.5 * (p - r), q);
  const double theta = 0.5 * std::atan2(2.0 * q, p - r);
  const Vector3 e1 = std::cos(theta) * t1 + std::sin(theta) * t2; // for mean + deviation
  return principal_curvatures(mean + deviation, e1, mean - deviation, n);
}

/// Unit icosphere: the icosahedron with vertices (0, +-1, +-phi), (+-1, +-phi, 0),
/// (+-phi, 0, +-1) (normalized), each triangle split `level` times into 4 at the edge
/// midpoints, new points projected to the sphere.  Written here rather than
/// `CGAL::make_icosahedron` + `Subdivision_method_3` to control the vertex order and
/// avoid the subdivision package; the midpoint split is a few lines.
inline Triangle_soup unit_icosphere_soup(std::size_t level)
{
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  Triangle_soup soup;
  const double coords[12][3] = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for(const auto& c : coords)
    soup.points.push_back(Vector3(c[0], c[1], c[2]).normalized());
  soup.triangles = {{{0, 11, 5}}, {{0, 5, 1}},  {{0, 1, 7}},  {{0, 7, 10}}, {{0, 10, 11}},
                    {{1, 5, 9}},  {{5, 11, 4}}, {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}},
                    {{3, 9, 4}},  {{3, 4, 2}},  {{3, 2, 6}},  {{3, 6, 8}},  {{3, 8, 9}},
                    {{4, 9, 5}},  {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}},  {{9, 8, 1}}};
  for(Triangle_indices& t : soup.triangles) // outward orientation, whatever the table says
  {
    const Vector3& a = soup.points[t[0]], & b = soup.points[t[1]], & c = soup.points[t[2]];
    if((b - a).cross(c - a).dot(a + b + c) < 0.0)
      std::swap(t[1], t[2]);
  }

  for(std::size_t l = 0; l < level; ++l)
  {
    std::unordered_map<std::uint64_t, std::size_t> midpoint_of; // key: (min << 32) | max
    midpoint_of.reserve(2 * soup.triangles.size());
    auto midpoint = [&](std::size_t i, std::size_t j) {
      const std::uint64_t key = (std::uint64_t(std::min(i, j)) << 32) | std::uint64_t(std::max(i, j));
      const auto inserted = midpoint_of.emplace(key, soup.points.size());
      if(inserted.second)
        soup.points.push_back((soup.points[i] + soup.points[j]).normalized());
      return inserted.first->second;
    };
    std::vector<Triangle_indices> refined;
    refined.reserve(4 * soup.triangles.size());
    for(const Triangle_indices& t : soup.triangles)
    {
      const std::size_t m01 = midpoint(t[0], t[1]), m12 = midpoint(t[1], t[2]), m20 = midpoint(t[2], t[0]);
      refined.push_back({{t[0], m01, m20}});
      refined.push_back({{m01, t[1], m12}});
      refined.push_back({{m20, m12, t[2]}});
      refined.push_back({{m01, m12, m20}});
    }
    soup.triangles.swap(refined);
  }
  return soup;
}

/// Point and first partial derivatives of the Dupin cyclide parametrization
///   x = (mu (c - a cos u cos v) + b^2 cos u) / D,  y = b sin u (a - mu cos v) / D,
///   z = b sin v (c cos u - mu) / D,  D = a - c cos u cos v,  c^2 = a^2 - b^2,
/// differentiated by the quotient rule: X_u = (N_u - X D_u) / D for numerator N.
inline void dupin_cyclide_point(double a, double b, double mu, double u, double v,
                                Vector3& p, Vector3& p_u, Vector3& p_v)
{
  const double c = std::sqrt(a * a - b * b);
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  const double D = a - c * cu * cv, D_u = c * su * cv, D_v = c * cu * sv;
  const Vector3 N(mu * (c - a * cu * cv) + b * b * cu, b * su * (a - mu * cv), b * sv * (c * cu - mu));
  const Vector3 N_u(mu * a * su * cv - b * b * su, b * cu * (a - mu * cv), -b * c * su * sv);
  const Vector3 N_v(mu * a * cu * sv, b * mu * su * sv, b * cv * (c * cu - mu));
  p = N / D;
  p_u = (N_u - p * D_u) / D;
  p_v = (N_v - p * D_v) / D;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the sphere of radius `radius` centred at the origin, triangulated as
/// an icosahedron whose faces are split `level` times into 4 (new vertices projected to
/// the sphere): `10 * 4^level + 2` vertices, `20 * 4^level` triangles.  The 12
/// icosahedron vertices come first, then the midpoints in creation order; for
/// `level >= 1` the six points `(+-r,0,0)`, `(0,+-r,0)`, `(0,0,+-r)` are vertices.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point
///         map whose value type is constructible from three doubles
/// \param mesh receives the sphere (cleared first)
/// \param radius the radius
/// \param level the number of subdivisions of the icosahedron
/// \return the exact principal curvatures per vertex: `k_min = k_max = 1/radius`
///         (umbilic: the directions are an arbitrary tangent frame)
/// \pre `radius > 0`
template <typename TriangleMesh>
std::vector<Principal_curvatures> make_icosphere(TriangleMesh& mesh, double radius, std::size_t level)
{
  CGAL_precondition(radius > 0.0);
  internal::Triangle_soup soup = internal::unit_icosphere_soup(level);
  std::vector<Principal_curvatures> curvatures;
  curvatures.reserve(soup.points.size());
  for(internal::Vector3& p : soup.points)
  {
    curvatures.push_back(internal::principal_curvatures(1.0 / radius, p.unitOrthogonal(), 1.0 / radius, p));
    p *= radius;
  }
  internal::soup_to_mesh(soup, mesh);
  return curvatures;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 as the image of the
/// unit icosphere of `make_icosphere(mesh, 1, level)` by (x, y, z) -> (a x, b y, c z),
/// same vertex order.  The paper's test ellipsoid is `(10, 1, 1)` at level 6 (40,962
/// vertices); its curvature stretch sqrt(k_max/k_min) then ranges over [1, 10].
///
/// The curvatures come from the implicit function F = x^2/a^2 + y^2/b^2 + z^2/c^2 - 1:
/// n = grad F / |grad F| and the shape operator is the tangent part of Hess F / |grad F|.
/// E.g.\ at (a, 0, 0) both curvatures are a/b^2 and a/c^2; at (0, b, 0) they are b/a^2
/// (along x) and b/c^2 (along z).
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the ellipsoid (cleared first)
/// \param a the semi-axis along x
/// \param b the semi-axis along y
/// \param c the semi-axis along z
/// \param level the number of subdivisions of the icosahedron
/// \return the exact principal curvatures per vertex
/// \pre `a > 0`, `b > 0`, `c > 0`
template <typename TriangleMesh>
std::vector<Principal_curvatures> make_ellipsoid(TriangleMesh& mesh, double a, double b, double c,
                                                 std::size_t level)
{
  CGAL_precondition(a > 0.0 && b > 0.0 && c > 0.0);
  internal::Triangle_soup soup = internal::unit_icosphere_soup(level);
  const internal::Vector3 axes(a, b, c), inverse_squares(1.0 / (a * a), 1.0 / (b * b), 1.0 / (c * c));
  std::vector<Principal_curvatures> curvatures;
  curvatures.reserve(soup.points.size());
  for(internal::Vector3& p : soup.points)
  {
    p = p.cwiseProduct(axes);
    const internal::Vector3 half_gradient = p.cwiseProduct(inverse_squares);
    const double norm = half_gradient.norm();
    const internal::Matrix3 W = inverse_squares.asDiagonal() * (1.0 / norm);
    curvatures.push_back(internal::principal_curvatures_from_shape_operator(W, half_gradient / norm));
  }
  internal::soup_to_mesh(soup, mesh);
  return curvatures;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the torus of axis z
///   X(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)
/// sampled at u_i = 2 pi i / nu, v_j = 2 pi j / nv, vertex (i, j) of index i*nv + j,
/// wrapped in both directions (nu nv vertices, 2 nu nv triangles, genus 1).  Vertices
/// with j = 0 lie on the outer equator, with j = nv/2 (nv even) on the inner one; for nv
/// a multiple of 4, those with j = nv/4 and 3nv/4 lie on the parabolic circles (k_min ~ 0,
/// rounding of cos(pi/2)).
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the torus (cleared first)
/// \param R the radius of the centre circle of the tube
/// \param r the radius of the tube
/// \param nu the number of samples of u (around the axis)
/// \param nv the number of samples of v (around the tube)
/// \return the exact principal curvatures per vertex: 1/r along the tube circle and
///         cos v / (R + r cos v) along the parallel (negative on the inner half)
/// \pre `R > r > 0`, `nu >= 3`, `nv >= 3`
template <typename TriangleMesh>
std::vector<Principal_curvatures> make_torus(TriangleMesh& mesh, double R, double r,
                                             std::size_t nu, std::size_t nv)
{
  CGAL_precondition(R > r && r > 0.0 && nu >= 3 && nv >= 3);
  internal::Triangle_soup soup;
  std::vector<Principal_curvatures> curvatures;
  soup.points.reserve(nu * nv);
  curvatures.reserve(nu * nv);
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double u = 2.0 * CGAL_PI * double(i) / double(nu), v = 2.0 * CGAL_PI * double(j) / double(nv);
      const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
      soup.points.push_back(internal::Vector3((R + r * cv) * cu, (R + r * cv) * su, r * sv));
      const internal::Vector3 n(cv * cu, cv * su, sv), d_u(-su, cu, 0.0);
      curvatures.push_back(internal::principal_curvatures(cv / (R + r * cv), d_u, 1.0 / r, n));
    }
  soup.triangles = internal::grid_triangles(nu, nv, true, true, false); // X_u x X_v is outward
  internal::soup_to_mesh(soup, mesh);
  return curvatures;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Parameters (a, b, mu) of a ring Dupin cyclide, `c = sqrt(a^2 - b^2)`, see
/// `make_dupin_cyclide()`.  The plane y = 0 cuts the surface along two circles, the thin
/// side (radius mu - c, centre x = a, u = 0) and the thick side (radius mu + c, centre
/// x = -a, u = pi); the hole is bounded by the inner equator v = 0, the circle of centre
/// (c, 0, 0) and radius a - mu in the plane z = 0.
struct Dupin_cyclide_parameters
{
  /// the parameter a (half the distance between the centres of the two cut circles)
  double a;
  /// the parameter b, with 0 < b < a
  double b;
  /// the parameter mu, with c < mu < a for a ring cyclide
  double mu;

  /// \return c = sqrt(a^2 - b^2)
  double c() const { return std::sqrt(a * a - b * b); }
  /// \return the diameter 2 (a - mu) of the hole: the smallest distance between two facing parts
  ///         of the surface (points whose normals point at each other along the joining segment)
  double hole_diameter() const { return 2.0 * (a - mu); }
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The default benchmark cyclide (a, b, mu) = (1, 0.95, 0.66): c = 0.3122, tubes of
/// radii 0.348 and 0.972, hole diameter 0.68, bounding box 3.32 x 3.32 x 1.94,
/// |k| <= 2.94.
/// On the 360 x 360 grid of the paper (Table 2) the vertex curvature stretch
/// sqrt(|k_max| / |k_min|) ranges over [1.00001, 18.2], as the paper's [1, 18].
/// Note that k_min vanishes on the two parabolic circles v = +-pi/2 of any ring cyclide,
/// so the stretch of the continuous surface is unbounded there; the maximum over the
/// vertices is set by their distance to these circles (half a grid step for even nv)
/// and grows like
/// sqrt(nv): 12.9 on 180 x 180, 18.2 on 360 x 360, 25.7 on 720 x 720.  Clamp the
/// stretch of the metric (e.g.\ to 18) rather than rely on it.
/// \return the parameters (1, 0.95, 0.66)
inline Dupin_cyclide_parameters dupin_cyclide_default_parameters()
{
  return Dupin_cyclide_parameters{1.0, 0.95, 0.66};
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// A nearly horn cyclide (a, b, mu) = (1, 0.95, 0.98) whose hole has diameter 0.04, about
/// 1 % of its extent (bounding box 3.96 x 3.96 x 2.58): two facing parts of the surface
/// 0.04 apart, for robustness tests.  Near the hole |k| reaches 1/(a - mu) = 50; the
/// vertex stretch on 360 x 360 is [1.0002, 13.2].
/// \return the parameters (1, 0.95, 0.98)
inline Dupin_cyclide_parameters dupin_cyclide_close_sheets_parameters()
{
  return Dupin_cyclide_parameters{1.0, 0.95, 0.98};
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The offset delta (in grid steps) of the v samples of `make_dupin_cyclide()`:
/// v_j = 2 pi (j + delta) / nv.  With delta = 1/2 (nv != 2 mod 4) or 0 (nv = 2 mod 4),
/// no v_j equals pi/2 or 3 pi/2, and the set of v_j is symmetric under v -> -v.
/// \param nv the number of samples of v
/// \return delta: 0 if nv = 2 (mod 4), 1/2 otherwise
inline double dupin_cyclide_v_offset(std::size_t nv)
{
  return nv % 4 == 2 ? 0.0 : 0.5;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the ring Dupin cyclide of parameters (a, b, mu), c^2 = a^2 - b^2,
///   x = (mu (c - a cos u cos v) + b^2 cos u) / D,   y = b sin u (a - mu cos v) / D,
///   z = b sin v (c cos u - mu) / D,                  D = a - c cos u cos v,
/// sampled at u_i = 2 pi i / nu and v_j = 2 pi (j + delta) / nv, with the offset
/// delta = 1/2, or 0 when nv = 2 (mod 4), so that no vertex lies on one of the parabolic
/// circles v = +-pi/2 (where k_min = 0) and the grid keeps the symmetry z -> -z; see
/// `dupin_cyclide_v_offset()`.  Vertex (i, j) has index i*nv + j; the grid is
/// wrapped in both directions (nu nv vertices, 2 nu nv triangles, genus 1).  The
/// benchmark input of the paper is 360 x 360 (129,600 vertices, 259,200 triangles).
///
/// The parameter lines are lines of curvature (F = M = 0), each family being the
/// characteristic circles of a family of spheres, so the principal curvatures have
/// closed forms (verified with sympy, signs by the finite differences of the tests):
///   along X_u:  k_u = -cos v / (a - mu cos v),   along X_v:  k_v = 1 / (mu - c cos u),
/// and the outward normal is X_u x X_v / |X_u x X_v|.  For c = 0 this is the torus
/// R = a, r = mu of `make_torus()`, with v replaced by pi - v.
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the cyclide (cleared first)
/// \param a the parameter a
/// \param b the parameter b
/// \param mu the parameter mu
/// \param nu the number of samples of u
/// \param nv the number of samples of v
/// \return the exact principal curvatures per vertex
/// \pre `0 < b < a`, `c < mu < a` (ring cyclide: smooth and embedded), `nu >= 3`, `nv >= 3`
template <typename TriangleMesh>
std::vector<Principal_curvatures> make_dupin_cyclide(TriangleMesh& mesh, double a, double b, double mu,
                                                     std::size_t nu, std::size_t nv)
{
  const double c = std::sqrt(a * a - b * b);
  CGAL_precondition(b > 0.0 && b < a && c < mu && mu < a && nu >= 3 && nv >= 3);
  internal::Triangle_soup soup;
  std::vector<Principal_curvatures> curvatures;
  soup.points.reserve(nu * nv);
  curvatures.reserve(nu * nv);
  const double delta = dupin_cyclide_v_offset(nv);
  internal::Vector3 p, p_u, p_v;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double u = 2.0 * CGAL_PI * double(i) / double(nu);
      const double v = 2.0 * CGAL_PI * (double(j) + delta) / double(nv);
      internal::dupin_cyclide_point(a, b, mu, u, v, p, p_u, p_v);
      soup.points.push_back(p);
      const double k_u = -std::cos(v) / (a - mu * std::cos(v)), k_v = 1.0 / (mu - c * std::cos(u));
      curvatures.push_back(internal::principal_curvatures(k_u, p_u.normalized(), k_v,
                                                          p_u.cross(p_v).normalized()));
    }
  soup.triangles = internal::grid_triangles(nu, nv, true, true, false); // X_u x X_v is outward
  internal::soup_to_mesh(soup, mesh);
  return curvatures;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Same as `make_dupin_cyclide(mesh, p.a, p.b, p.mu, nu, nv)`.
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the cyclide (cleared first)
/// \param p the parameters (a, b, mu)
/// \param nu the number of samples of u
/// \param nv the number of samples of v
/// \return the exact principal curvatures per vertex
template <typename TriangleMesh>
std::vector<Principal_curvatures> make_dupin_cyclide(TriangleMesh& mesh, const Dupin_cyclide_parameters& p,
                                                     std::size_t nu, std::size_t nv)
{
  return make_dupin_cyclide(mesh, p.a, p.b, p.mu, nu, nv);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the open cylinder of axis z, radius `radius`, z in
/// [-height/2, height/2]: vertex (i, j) = (radius cos t_i, radius sin t_i, z_j) with
/// t_i = 2 pi i / n_theta, z_j = -height/2 + height j / n_z, of index i*(n_z+1) + j;
/// n_theta (n_z + 1) vertices, 2 n_theta n_z triangles, two boundary loops, normals
/// pointing away from the axis.
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the cylinder (cleared first)
/// \param radius the radius
/// \param height the height
/// \param n_theta the number of samples around the axis
/// \param n_z the number of cells along the axis
/// \return the exact principal curvatures per vertex: k_min = 0 along the axis,
///         k_max = 1/radius along the circle
/// \pre `radius > 0`, `height > 0`, `n_theta >= 3`, `n_z >= 1`
template <typename TriangleMesh>
std::vector<Principal_curvatures> make_open_cylinder(TriangleMesh& mesh, double radius, double height,
                                                     std::size_t n_theta, std::size_t n_z)
{
  CGAL_precondition(radius > 0.0 && height > 0.0 && n_theta >= 3 && n_z >= 1);
  internal::Triangle_soup soup;
  std::vector<Principal_curvatures> curvatures;
  for(std::size_t i = 0; i < n_theta; ++i)
  {
    const double t = 2.0 * CGAL_PI * double(i) / double(n_theta);
    const internal::Vector3 n(std::cos(t), std::sin(t), 0.0);
    for(std::size_t j = 0; j <= n_z; ++j)
    {
      soup.points.push_back(internal::Vector3(radius * n.x(), radius * n.y(),
                                              -0.5 * height + height * double(j) / double(n_z)));
      curvatures.push_back(internal::principal_curvatures(0.0, internal::Vector3::UnitZ(), 1.0 / radius, n));
    }
  }
  soup.triangles = internal::grid_triangles(n_theta, n_z + 1, true, false, false); // X_t x X_z outward
  internal::soup_to_mesh(soup, mesh);
  return curvatures;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the rectangle [0, width] x [0, height] of the plane z = 0 as an
/// `nx` x `ny` grid of cells, each split into two triangles with alternating diagonals
/// (angles 45 and 90 degrees for square cells); vertex (i, j) = (width i/nx,
/// height j/ny, 0) of index i*(ny+1) + j.  Normals +z, area width * height.
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the rectangle (cleared first)
/// \param width the extent along x
/// \param height the extent along y
/// \param nx the number of cells along x
/// \param ny the number of cells along y
/// \pre `width > 0`, `height > 0`, `nx >= 1`, `ny >= 1`
template <typename TriangleMesh>
void make_planar_rectangle(TriangleMesh& mesh, double width, double height, std::size_t nx, std::size_t ny)
{
  CGAL_precondition(width > 0.0 && height > 0.0 && nx >= 1 && ny >= 1);
  internal::Triangle_soup soup;
  for(std::size_t i = 0; i <= nx; ++i)
    for(std::size_t j = 0; j <= ny; ++j)
      soup.points.push_back(internal::Vector3(width * double(i) / double(nx), height * double(j) / double(ny), 0.0));
  soup.triangles = internal::grid_triangles(nx + 1, ny + 1, false, false, true);
  internal::soup_to_mesh(soup, mesh);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` the annulus r_in <= |x| <= r_out of the plane z = 0, centred at
/// the origin: vertex (i, j) = r_i (cos t_j, sin t_j, 0), r_i = r_in + (r_out - r_in) i / n_r,
/// t_j = 2 pi j / n_theta, of index i*n_theta + j; cells split with alternating
/// diagonals.  Normals +z, two boundary loops; the mesh is the region between two regular
/// n_theta-gons, of area (n_theta / 2) sin(2 pi / n_theta) (r_out^2 - r_in^2).
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the annulus (cleared first)
/// \param r_in the inner radius
/// \param r_out the outer radius
/// \param n_r the number of cells along the radius
/// \param n_theta the number of samples around the centre
/// \pre `0 < r_in < r_out`, `n_r >= 1`, `n_theta >= 3`
template <typename TriangleMesh>
void make_planar_annulus(TriangleMesh& mesh, double r_in, double r_out, std::size_t n_r, std::size_t n_theta)
{
  CGAL_precondition(0.0 < r_in && r_in < r_out && n_r >= 1 && n_theta >= 3);
  internal::Triangle_soup soup;
  for(std::size_t i = 0; i <= n_r; ++i)
  {
    const double r = r_in + (r_out - r_in) * double(i) / double(n_r);
    for(std::size_t j = 0; j < n_theta; ++j)
    {
      const double t = 2.0 * CGAL_PI * double(j) / double(n_theta);
      soup.points.push_back(internal::Vector3(r * std::cos(t), r * std::sin(t), 0.0));
    }
  }
  soup.triangles = internal::grid_triangles(n_r + 1, n_theta, false, true, true); // X_r x X_t = +z
  internal::soup_to_mesh(soup, mesh);
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Builds in `mesh` a non-convex planar domain with a hole, in the plane z = 0, with
/// s = `size`: the L-shaped region [0, 2s]^2 minus the quadrant (s, 2s] x (s, 2s],
/// minus the square hole (s/4, 3s/4)^2 in its lower-left square.  Exact area
/// (3 - 1/4) s^2 = 2.75 s^2; outer boundary length 8 s, hole perimeter 2 s; two boundary
/// loops, Euler characteristic 0.  The region is meshed by the cells of side s / (4 n)
/// of a grid over [0, 2s]^2 (8n x 8n cells, of which 44 n^2 are kept), each split into
/// two triangles with alternating diagonals; the vertices used by kept cells are
/// numbered in the order of grid index i*(8n+1) + j, vertex (i, j) = (s i/(4n), s j/(4n), 0).
///
/// \tparam TriangleMesh as for `make_icosphere()`
/// \param mesh receives the domain (cleared first)
/// \param size the side s of the three squares of the L shape
/// \param n the resolution: cells of side s / (4 n)
/// \pre `size > 0`, `n >= 1`
template <typename TriangleMesh>
void make_planar_domain_with_hole(TriangleMesh& mesh, double size, std::size_t n)
{
  CGAL_precondition(size > 0.0 && n >= 1);
  const std::size_t cells = 8 * n, side = cells + 1;
  auto kept = [n](std::size_t i, std::size_t j) {
    const bool in_quadrant = i >= 4 * n && j >= 4 * n;
    const bool in_hole = i >= n && i < 3 * n && j >= n && j < 3 * n;
    return !in_quadrant && !in_hole;
  };
  // the full grid's triangles, restricted to the kept cells, then compacted vertices
  const std::vector<internal::Triangle_indices> all = internal::grid_triangles(side, side, false, false, true);
  std::vector<internal::Triangle_indices> triangles;
  std::vector<bool> used(side * side, false);
  for(std::size_t t = 0; t < all.size(); ++t)
  {
    const std::size_t cell = t / 2, i = cell / cells, j = cell % cells;
    if(!kept(i, j))
      continue;
    triangles.push_back(all[t]);
    for(std::size_t k : all[t])
      used[k] = true;
  }
  internal::Triangle_soup soup;
  std::vector<std::size_t> new_index(side * side, 0);
  for(std::size_t k = 0; k < side * side; ++k)
    if(used[k])
    {
      new_index[k] = soup.points.size();
      soup.points.push_back(internal::Vector3(size * double(k / side) / double(4 * n),
                                              size * double(k % side) / double(4 * n), 0.0));
    }
  for(internal::Triangle_indices& t : triangles)
    for(std::size_t& k : t)
      k = new_index[k];
  soup.triangles.swap(triangles);
  internal::soup_to_mesh(soup, mesh);
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_ANALYTIC_SURFACES_H
