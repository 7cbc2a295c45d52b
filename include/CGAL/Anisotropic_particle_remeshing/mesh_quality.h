// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_MESH_QUALITY_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_MESH_QUALITY_H

#include <CGAL/Anisotropic_particle_remeshing/internal/metric_field_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>

#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Random.h>
#include <CGAL/number_utils.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/tags.h>

#include <Eigen/Core>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Options of `compute_mesh_quality()` and `compute_mesh_quality_6d()`.
struct Quality_options
{
  /// width of the bins of the angle histogram, in degrees (the paper's figures use 1);
  /// the histogram has `ceil(180 / histogram_bin_width_deg)` bins
  double histogram_bin_width_deg = 1.0;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// The triangle quality measures of the paper's Sec.\ 4.5 (after Frey and Borouchaki 1997),
/// computed on the triangles mapped to the embedding space.  Per-face vectors are indexed
/// by the face index (`CGAL::get_initialized_face_index_map()`, i.e.\ the order of
/// `faces(tm)` for a mesh without garbage).  A degenerate mapped triangle has G = 0, a
/// minimal angle of 0 and a mapped area of 0.  Everything is 0 for a mesh without faces.
struct Mesh_quality
{
  /// number of triangles n_t
  std::size_t number_of_triangles = 0;

  /// per face: G = 2 sqrt(3) S / (p h) (S area, p half-perimeter, h longest edge)
  std::vector<double> G;
  /// per face: the minimal angle, in degrees
  std::vector<double> min_angle_deg;
  /// per face: the area of the mapped triangle
  std::vector<double> mapped_area;
  /// per face: G_area = mapped area / mean mapped area (Eq.\ 29)
  std::vector<double> G_area;

  double G_min = 0.;            ///< minimum of G
  double G_avg = 0.;            ///< mean of G
  double theta_min_deg = 0.;    ///< smallest minimal angle of all triangles, in degrees
  double theta_avg_deg = 0.;    ///< mean over the triangles of their minimal angle, in degrees
  double percent_min_angle_below_30 = 0.; ///< percentage of triangles whose minimal angle is < 30 degrees

  double G_area_min = 0.;       ///< minimum of G_area
  double G_area_avg = 0.;       ///< mean of G_area (1 unless all areas are 0)
  double G_area_max = 0.;       ///< maximum of G_area
  double G_area_std = 0.;       ///< population standard deviation of G_area

  /// width of the histogram bins, in degrees
  double histogram_bin_width_deg = 1.0;
  /// histogram of ALL angles (3 per triangle): bin `i` counts the angles in
  /// `[i w, (i+1) w)`, an angle of exactly 180 degrees goes to the last bin
  std::vector<std::size_t> angle_histogram;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Topological summary of a polygon mesh.  Only `valid` and `isolated_vertices` are
/// computed for a mesh that is not valid; note that `CGAL::is_valid_polygon_mesh()`
/// rejects isolated vertices (vertices without incident face).
struct Topology_summary
{
  /// `CGAL::is_valid_polygon_mesh()`
  bool valid = false;
  /// valid and without non-manifold vertex (a halfedge data structure cannot hold a
  /// non-manifold edge)
  bool manifold = false;

  std::size_t number_of_vertices = 0; ///< vertices
  std::size_t number_of_edges = 0;    ///< edges
  std::size_t number_of_faces = 0;    ///< faces
  std::size_t isolated_vertices = 0;  ///< vertices without incident face

  /// number of face-connected components (`PMP::connected_components()`)
  std::size_t components = 0;
  /// number of border cycles (`PMP::extract_boundary_cycles()`)
  std::size_t boundary_loops = 0;
  /// chi = V - E + F
  long euler_characteristic = 0;
  /// total genus, the sum over the components of g_c = (2 - chi_c - b_c) / 2, which
  /// equals (2 C - chi - B) / 2; meaningful only for a manifold mesh
  long genus = 0;
  /// one (genus, boundary loops) pair per component, sorted
  std::vector<std::pair<long, std::size_t> > component_signatures;
};

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Options of `hausdorff_percent_bbox_diagonal()`.
struct Hausdorff_options
{
  /// seed of the random sampling, so that results are reproducible
  unsigned int random_seed = 0;
  /// random points sampled on the faces, and again on the edges, of each mesh, in
  /// addition to its vertices; 0 means as many as the coarser mesh has vertices
  std::size_t number_of_samples = 0;
};

namespace internal {

// Reads a per-vertex value from a callable `f(v)` or from a readable property map `get(f, v)`.
template <typename ValueOfVertex, typename Key>
auto value_of_vertex(const ValueOfVertex& f, const Key& k)
{
  if constexpr(std::is_invocable<const ValueOfVertex&, const Key&>::value)
    return f(k);
  else
    return get(f, k);
}

template <typename Point>
Vector3 to_eigen(const Point& p)
{
  return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

inline double rad_to_deg(double a) { return a * (180.0 / 3.14159265358979323846); }

// Shape measures of one triangle.
struct Triangle_measures
{
  double G = 0.;
  double area = 0.;
  std::array<double, 3> angle_deg = {{0., 0., 0.}};
  double min_angle_deg() const { return *std::min_element(angle_deg.begin(), angle_deg.end()); }
};

// Measures of the triangle (a, a + u, a + v), given the Gram matrix of its edge vectors
// (g_uu = u.u, g_uv = u.v, g_vv = v.v) and twice its area |u ^ v| (passed separately as
// it can be computed without the cancellation of sqrt(g_uu g_vv - g_uv^2)).  Working from
// the Gram matrix serves the 3D mapped triangles and the 6D triangles alike.
inline Triangle_measures measure_triangle(double g_uu, double g_uv, double g_vv, double twice_area)
{
  Triangle_measures m;
  const double l_ab = std::sqrt(std::max(0., g_uu));
  const double l_ac = std::sqrt(std::max(0., g_vv));
  const double l_bc = std::sqrt(std::max(0., g_uu + g_vv - 2. * g_uv));
  m.area = 0.5 * twice_area;
  // angles at a, b, c from atan2(|cross|, dot): accurate for flat and for obtuse angles
  m.angle_deg[0] = rad_to_deg(std::atan2(twice_area, g_uv));
  m.angle_deg[1] = rad_to_deg(std::atan2(twice_area, g_uu - g_uv));
  m.angle_deg[2] = rad_to_deg(std::atan2(twice_area, g_vv - g_uv));
  const double p = 0.5 * (l_ab + l_ac + l_bc);
  const double h = (std::max)({l_ab, l_ac, l_bc});
  if(twice_area > 0. && p * h > 0.)
    m.G = 2. * std::sqrt(3.) * m.area / (p * h);
  return m;
}

// The triangle (a, b, c) of R^3 mapped by Q'_T = sqrt(M_T) restricted to its plane (Sec. 4.5):
// this handles full tensors, rank-2 surface metrics (Eq. 30) and planar metrics null along z.
inline Triangle_measures measure_mapped_triangle(const Vector3& a, const Vector3& b, const Vector3& c,
                                                 const Matrix3& M_T)
{
  const Vector3 u = b - a, v = c - a;
  const Vector3 n = u.cross(v);
  const double nn = n.norm();
  if(!(nn > 0.)) // degenerate in R^3, hence after any linear map: lengths from the quadratic form
    return measure_triangle(u.dot(M_T * u), u.dot(M_T * v), v.dot(M_T * v), 0.);
  const Vector3 n_T = n / nn;
  const Matrix3 Q = tangent_sqrt(restrict_to_tangent(M_T, n_T), n_T);
  const Vector3 qu = Q * u, qv = Q * v;
  return measure_triangle(qu.squaredNorm(), qu.dot(qv), qv.squaredNorm(), qu.cross(qv).norm());
}

inline Triangle_measures measure_triangle_6d(const Vector6& a, const Vector6& b, const Vector6& c)
{
  const Vector6 u = b - a, v = c - a;
  return measure_triangle(u.squaredNorm(), u.dot(v), v.squaredNorm(), twice_area_6d(u, v));
}

inline void init_quality(Mesh_quality& q, std::size_t nf, const Quality_options& options)
{
  CGAL_precondition(options.histogram_bin_width_deg > 0.);
  q = Mesh_quality();
  q.number_of_triangles = nf;
  q.G.assign(nf, 0.);
  q.min_angle_deg.assign(nf, 0.);
  q.mapped_area.assign(nf, 0.);
  q.histogram_bin_width_deg = options.histogram_bin_width_deg;
  q.angle_histogram.assign(static_cast<std::size_t>(
    std::ceil(180.0 / options.histogram_bin_width_deg - 1e-9)), 0);
}

inline void record_triangle(Mesh_quality& q, std::size_t i, const Triangle_measures& m)
{
  CGAL_precondition(i < q.number_of_triangles); // face indices are 0 .. n_t - 1 (no garbage)
  q.G[i] = m.G;
  q.min_angle_deg[i] = m.min_angle_deg();
  q.mapped_area[i] = m.area;
  const std::size_t nb = q.angle_histogram.size();
  for(double a : m.angle_deg)
  {
    const double b = std::floor(a / q.histogram_bin_width_deg);
    const std::size_t bin = b <= 0. ? 0 : (std::min)(static_cast<std::size_t>(b), nb - 1);
    ++q.angle_histogram[bin];
  }
}

inline void finish_quality(Mesh_quality& q)
{
  const std::size_t n = q.number_of_triangles;
  if(n == 0)
    return;
  const double dn = static_cast<double>(n);
  q.G_min = *std::min_element(q.G.begin(), q.G.end());
  q.theta_min_deg = *std::min_element(q.min_angle_deg.begin(), q.min_angle_deg.end());
  double sum_G = 0., sum_theta = 0., sum_area = 0.;
  std::size_t below_30 = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    sum_G += q.G[i];
    sum_theta += q.min_angle_deg[i];
    sum_area += q.mapped_area[i];
    if(q.min_angle_deg[i] < 30.)
      ++below_30;
  }
  q.G_avg = sum_G / dn;
  q.theta_avg_deg = sum_theta / dn;
  q.percent_min_angle_below_30 = 100. * static_cast<double>(below_30) / dn;

  // Eq. 29: G_area = |T_i| / (sum_j |T_j| / n_t)
  const double mean_area = sum_area / dn;
  q.G_area.assign(n, 0.);
  if(!(mean_area > 0.))
    return;
  double sum = 0., sum_sq = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    q.G_area[i] = q.mapped_area[i] / mean_area;
    sum += q.G_area[i];
  }
  q.G_area_avg = sum / dn;
  for(double g : q.G_area)
    sum_sq += (g - q.G_area_avg) * (g - q.G_area_avg);
  q.G_area_std = std::sqrt(sum_sq / dn);
  q.G_area_min = *std::min_element(q.G_area.begin(), q.G_area.end());
  q.G_area_max = *std::max_element(q.G_area.begin(), q.G_area.end());
}

// Runs `measure(v0, v1, v2)` on every face and gathers the statistics.
template <typename TriangleMesh, typename MeasureFace>
Mesh_quality mesh_quality_impl(const TriangleMesh& tm, const Quality_options& options,
                               const MeasureFace& measure)
{
  CGAL_precondition(CGAL::is_triangle_mesh(tm));
  const auto fimap = CGAL::get_initialized_face_index_map(tm);
  Mesh_quality q;
  init_quality(q, static_cast<std::size_t>(std::distance(faces(tm).begin(), faces(tm).end())), options);
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    record_triangle(q, static_cast<std::size_t>(get(fimap, f)),
                    measure(source(h, tm), target(h, tm), target(next(h, tm), tm)));
  }
  finish_quality(q);
  return q;
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// computes the quality measures of the paper's Sec.\ 4.5 on the output mesh `out`: each
/// triangle is mapped by Q'_T = sqrt(M_T), M_T the mean of its three vertex tensors,
/// restricted to the triangle's plane (the symmetric square root of P M_T P with
/// P = I - n_T n_T^T, n_T the triangle's unit normal), then measured as an isotropic
/// triangle.  The mapped
/// triangle's edge lengths are the metric lengths sqrt(e^T M_T e), so full tensors,
/// rank-2 surface metrics (Eq.\ 30) and planar metrics null along z are all handled.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles, with an
///         internal vertex point property map and face indices 0 .. n_t - 1 (for a
///         `Surface_mesh`: no garbage)
/// \tparam VertexMetricMap a callable `metric_of_vertex(v)`, or else a readable property
///         map `get(metric_of_vertex, v)`, taking a `vertex_descriptor` and returning
///         (something convertible to) the `Eigen::Matrix3d` metric tensor at `v`
/// \param out the mesh to measure, typically the output of
///        `Anisotropic_particle_remesher::extract_mesh()`
/// \param metric_of_vertex the metric at each vertex of `out`, for example the metric
///        field evaluated at the vertex, or `particle_metrics()[i]` for the vertex of
///        index `i` of an extracted mesh
/// \param options the histogram bin width
/// \return the per-face measures and their statistics
template <typename TriangleMesh, typename VertexMetricMap>
Mesh_quality compute_mesh_quality(const TriangleMesh& out, VertexMetricMap metric_of_vertex,
                                  const Quality_options& options = Quality_options())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const auto vpm = get(CGAL::vertex_point, out);
  return internal::mesh_quality_impl(out, options,
    [&](vertex_descriptor a, vertex_descriptor b, vertex_descriptor c)
    {
      const internal::Matrix3 Ma = internal::value_of_vertex(metric_of_vertex, a);
      const internal::Matrix3 Mb = internal::value_of_vertex(metric_of_vertex, b);
      const internal::Matrix3 Mc = internal::value_of_vertex(metric_of_vertex, c);
      return internal::measure_mapped_triangle(internal::to_eigen(get(vpm, a)),
                                               internal::to_eigen(get(vpm, b)),
                                               internal::to_eigen(get(vpm, c)),
                                               (Ma + Mb + Mc) / 3.);
    });
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// computes the quality measures of Sec.\ 4.5 for the 6D mode (Sec.\ 4.4): each triangle is
/// measured directly in R^6 with the images phi(v) = [x, s n] of its vertices (angles and
/// area from the Gram matrix of its edge vectors).  With s = 0 this equals
/// `compute_mesh_quality()` with the identity metric.
///
/// \tparam TriangleMesh as for `compute_mesh_quality()`
/// \tparam VertexPoint6Map a callable `phi_of_vertex(v)`, or else a readable property map
///         `get(phi_of_vertex, v)`, returning (something convertible to)
///         `Eigen::Matrix<double, 6, 1>`
/// \param out the mesh to measure
/// \param phi_of_vertex the image \f$ \phi(v) \f$ of each vertex in \f$ \mathbb{R}^6 \f$ (Eq.\ 28)
/// \param options the histogram bin width
/// \return the per-face measures and their statistics
template <typename TriangleMesh, typename VertexPoint6Map>
Mesh_quality compute_mesh_quality_6d(const TriangleMesh& out, VertexPoint6Map phi_of_vertex,
                                     const Quality_options& options = Quality_options())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  return internal::mesh_quality_impl(out, options,
    [&](vertex_descriptor a, vertex_descriptor b, vertex_descriptor c)
    {
      return internal::measure_triangle_6d(internal::value_of_vertex(phi_of_vertex, a),
                                           internal::value_of_vertex(phi_of_vertex, b),
                                           internal::value_of_vertex(phi_of_vertex, c));
    });
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// computes the quality measures of Sec.\ 4.5 of a mesh written by
/// `Anisotropic_particle_remesher::extract_mesh()`, in the remesher's own metric: each
/// triangle in the mean of the metric field at its three vertices (`compute_mesh_quality()`),
/// or, when the field provides an explicit embedding (the optional `embedding()` of the
/// `MetricField` concept, as `Embedding_6d_metric_field` does), the triangle of
/// \f$ \mathbb{R}^6 \f$ spanned by the images of its vertices (`compute_mesh_quality_6d()`).
/// This is what the program `anisotropic_remesh` reports.
///
/// \tparam TriangleMesh as for `compute_mesh_quality()`, with an initialized vertex index map
/// \tparam Remesher an `Anisotropic_particle_remesher`
/// \param out the mesh last written by `remesher.extract_mesh()`, unchanged since (its
///        vertex of index `i` is particle `i`)
/// \param remesher the remesher that wrote it
/// \param options the histogram bin width
/// \return the per-face measures and their statistics
template <typename TriangleMesh, typename Remesher>
Mesh_quality compute_output_quality(const TriangleMesh& out, const Remesher& remesher,
                                    const Quality_options& options = Quality_options())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename Remesher::Metric_field Metric_field;
  typedef typename Remesher::Location Location;
  typedef typename Remesher::Point_3 Point_3;
  const std::vector<Point_3> points = remesher.particle_points();
  const std::vector<Location>& locations = remesher.particle_locations();
  const Metric_field& metric = remesher.metric();
  const auto vim = CGAL::get_initialized_vertex_index_map(out);
  CGAL_precondition(num_vertices(out) == points.size());
  if constexpr(internal::Has_embedding<Metric_field, Location, Point_3>::value)
    return compute_mesh_quality_6d(out, [&](vertex_descriptor v) {
      const std::size_t i = get(vim, v);
      return metric.embedding(locations[i], points[i]); }, options);
  else
    return compute_mesh_quality(out, [&](vertex_descriptor v) -> internal::Matrix3 {
      const std::size_t i = get(vim, v);
      return metric(locations[i], points[i]); }, options);
}

namespace internal {

// Per-component element counts, for the per-component genus.
struct Component_counts
{
  long v = 0, e = 0, f = 0;
  std::size_t b = 0;
};

template <typename TriangleMesh, typename FaceIndexMap>
std::size_t face_side_of(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                         const TriangleMesh& tm, const FaceIndexMap& fimap,
                         const std::vector<std::size_t>& fcc)
{
  if(is_border(h, tm))
    h = opposite(h, tm);
  return fcc[get(fimap, face(h, tm))];
}

} // namespace internal

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// returns the topology of `tm`: validity, manifoldness (`PMP::non_manifold_vertices()`,
/// the linear-time version of `PMP::is_non_manifold_vertex()`), connected components,
/// boundary loops, Euler characteristic and genus.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with face
///         indices 0 .. F - 1 (for a `Surface_mesh`: no garbage)
/// \param tm the mesh
/// \return its topological summary; only `valid` and `isolated_vertices` are set when
///         `tm` is not a valid polygon mesh
template <typename TriangleMesh>
Topology_summary topology_summary(const TriangleMesh& tm)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor   vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor     face_descriptor;

  Topology_summary t;
  for(vertex_descriptor v : vertices(tm))
    if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge())
      ++t.isolated_vertices;
  // CGAL 5.5 rejects isolated vertices in is_valid_polygon_mesh(), CGAL 6 accepts them;
  // the traversals below need a halfedge at every vertex, so they make the mesh invalid here
  t.valid = t.isolated_vertices == 0 && CGAL::is_valid_polygon_mesh(tm);
  if(!t.valid) // the traversals below may not terminate on an invalid structure
    return t;
  std::vector<halfedge_descriptor> nm; // one halfedge per umbrella of a non-manifold vertex
  PMP::non_manifold_vertices(tm, std::back_inserter(nm));
  t.manifold = nm.empty();

  const auto fimap = CGAL::get_initialized_face_index_map(tm);
  std::vector<std::size_t> fcc(static_cast<std::size_t>(std::distance(faces(tm).begin(), faces(tm).end())));
  t.components = PMP::connected_components(tm, boost::make_iterator_property_map(fcc.begin(), fimap),
                                           CGAL::parameters::face_index_map(fimap));
  std::vector<internal::Component_counts> cc(t.components);

  for(face_descriptor f : faces(tm)) { ++cc[fcc[get(fimap, f)]].f; ++t.number_of_faces; }
  for(auto e : edges(tm)) { ++cc[internal::face_side_of(halfedge(e, tm), tm, fimap, fcc)].e; ++t.number_of_edges; }
  for(vertex_descriptor v : vertices(tm)) // a valid mesh has no isolated vertex
  {
    ++cc[internal::face_side_of(halfedge(v, tm), tm, fimap, fcc)].v;
    ++t.number_of_vertices;
  }
  std::vector<halfedge_descriptor> cycles;
  PMP::extract_boundary_cycles(tm, std::back_inserter(cycles));
  for(halfedge_descriptor h : cycles)
    ++cc[internal::face_side_of(h, tm, fimap, fcc)].b;
  t.boundary_loops = cycles.size();

  t.euler_characteristic = static_cast<long>(t.number_of_vertices) - static_cast<long>(t.number_of_edges)
                         + static_cast<long>(t.number_of_faces);
  for(const internal::Component_counts& c : cc)
  {
    const long g = (2 - (c.v - c.e + c.f) - static_cast<long>(c.b)) / 2;
    t.genus += g;
    t.component_signatures.emplace_back(g, c.b);
  }
  std::sort(t.component_signatures.begin(), t.component_signatures.end());
  return t;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// returns whether two summaries describe the same surface topology: same manifoldness,
/// number of components, boundary loops, Euler characteristic, genus and multiset of
/// per-component (genus, boundary loops).
/// \param a the first summary
/// \param b the second summary
/// \return `true` if they agree in all these respects (and in validity and isolated vertices)
inline bool same_topology(const Topology_summary& a, const Topology_summary& b)
{
  return a.valid == b.valid && a.manifold == b.manifold && a.components == b.components
      && a.boundary_loops == b.boundary_loops && a.euler_characteristic == b.euler_characteristic
      && a.genus == b.genus && a.component_signatures == b.component_signatures
      && a.isolated_vertices == b.isolated_vertices;
}

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// returns the two-sided Hausdorff distance between `a` (the output) and `b` (the input)
/// in percent of the length of the diagonal of the bounding box of `b`.
///
/// Samples each mesh as `PMP::approximate_symmetric_Hausdorff_distance()` does (its
/// vertices, and random uniform points on its faces and on its edges, from
/// `PMP::sample_triangle_mesh()`) with a fixed seed, then takes the largest exact distance
/// from a sample of one mesh to the other (closest points in an AABB tree): the result is
/// reproducible and a lower bound of the true distance.  \cgal 5.5 uses the seed only to
/// choose the sampled faces and draws the points inside the faces and edges from
/// `CGAL::get_default_random()`: this function reseeds that (thread-local) generator with
/// the same seed first, without which the distance depended on what had used the
/// generator before (cyclide, 2,000 vertices: 0.1027 to 0.1088 % from run to run, and
/// different on every call in one process).
///
/// How many points: `options.number_of_samples` on the faces and again on the edges of
/// each mesh; 0 (the default) means as many as the coarser of the two meshes has
/// vertices, on each mesh.  The distance between two triangulations of a surface varies
/// at the scale of the larger triangles, and every vertex of the finer one is a sample
/// anyway, so sampling the finer mesh more densely only repeats the same distances:
/// against CGAL's default (as many points as each mesh has vertices), the 129,600-vertex
/// cyclide remeshed to 8,000 vertices takes 170,000 queries instead of 414,000, for the
/// same distance here.  Samples are given as counts, never as a density per area unit,
/// whose Monte-Carlo default 2 / (shortest edge)^2 explodes on one tiny edge.
///
/// The queries run in fixed blocks of spatially sorted samples, each block starting from
/// the closest point of its first sample (found in a chain from block to block) and
/// following its samples with the previous answer as the hint, in parallel over the
/// blocks with `Parallel_tag`; the blocks do not depend on the number of threads, nor
/// does the result.
/// `PMP::bounded_error_symmetric_Hausdorff_distance()` was measured too slow to be the
/// default: on a 40,962-vertex icosphere against an 8,066-vertex UV sphere it took 5 s
/// with an error bound of 1e-3 of the diagonal (and returned the bound, 0.1 %, not the
/// 0.017 % distance) and 48 s with 1e-4, against 0.7 s for the sampling of CGAL's
/// default.  The paper's distances are about 1e-3 % (Table 3), far below any affordable
/// bound.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the distance queries run in parallel)
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param a the first mesh (the output)
/// \param b the second mesh (the input), whose bounding box sets the unit
/// \param options the seed and the number of samples
/// \pre `a` and `b` are non-empty triangle meshes
/// \return the distance in percent of the diagonal of the bounding box of `b` (0 if
///         that diagonal is 0)
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename TriangleMesh>
double hausdorff_percent_bbox_diagonal(const TriangleMesh& a, const TriangleMesh& b,
                                       const Hausdorff_options& options = Hausdorff_options());

namespace internal {

// The largest distance from `samples` to `tm` (see hausdorff_percent_bbox_diagonal()).
template <typename ConcurrencyTag, typename TriangleMesh, typename Point>
double max_distance_in_blocks(std::vector<Point>& samples, const TriangleMesh& tm)
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type Vpm;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Vpm> Primitive;
  typedef CGAL::AABB_tree<internal::AABB_traits_t<Kernel, Primitive> > Tree;
  if(samples.empty())
    return 0.;
  CGAL::spatial_sort(samples.begin(), samples.end());
  Tree tree(faces(tm).first, faces(tm).second, tm, get(CGAL::vertex_point, tm));
  tree.do_not_accelerate_distance_queries();
  tree.build();
  // the closest points of the first samples of the blocks, in a chain along the sort
  const std::size_t block = 2048, blocks = (samples.size() + block - 1) / block;
  std::vector<Point> first_hint(blocks);
  Point hint = get(CGAL::vertex_point, tm, *vertices(tm).first);
  for(std::size_t k = 0; k < blocks; ++k)
    first_hint[k] = hint = tree.closest_point(samples[k * block], hint);
  std::vector<double> largest(blocks, 0.);
  parallel_for_each_index<ConcurrencyTag>(blocks, [&](std::size_t k)
  {
    const std::size_t begin = k * block, end = (std::min)(samples.size(), begin + block);
    Point hint = first_hint[k];
    double d = 0.;
    for(std::size_t i = begin; i < end; ++i)
    {
      hint = tree.closest_point(samples[i], hint);
      d = (std::max)(d, CGAL::to_double(CGAL::squared_distance(hint, samples[i])));
    }
    largest[k] = d;
  }, 1);
  return std::sqrt(*std::max_element(largest.begin(), largest.end()));
}

} // namespace internal

template <typename ConcurrencyTag, typename TriangleMesh>
double hausdorff_percent_bbox_diagonal(const TriangleMesh& a, const TriangleMesh& b,
                                       const Hausdorff_options& options)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::property_traits<typename boost::property_map<
            TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type Point;
  const CGAL::Bbox_3 box = PMP::bbox(b);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin())
                                  + CGAL::square(box.ymax() - box.ymin())
                                  + CGAL::square(box.zmax() - box.zmin()));
  if(!(diagonal > 0.))
    return 0.;
  const std::size_t n = options.number_of_samples != 0
                          ? options.number_of_samples
                          : static_cast<std::size_t>((std::min)(num_vertices(a), num_vertices(b)));
  const auto np = CGAL::parameters::random_seed(options.random_seed)
                    .number_of_points_on_faces(n)
                    .number_of_points_on_edges(n);
  // the calls to the generator in the order of PMP::approximate_symmetric_Hausdorff_distance()
  CGAL::get_default_random() = CGAL::Random(options.random_seed);
  std::vector<Point> samples;
  PMP::sample_triangle_mesh(a, std::back_inserter(samples), np);
  const double d_ab = internal::max_distance_in_blocks<ConcurrencyTag>(samples, b);
  samples.clear();
  PMP::sample_triangle_mesh(b, std::back_inserter(samples), np);
  const double d_ba = internal::max_distance_in_blocks<ConcurrencyTag>(samples, a);
  return 100. * (std::max)(d_ab, d_ba) / diagonal;
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_MESH_QUALITY_H
