// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_PARTICLE_SYSTEM_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_PARTICLE_SYSTEM_H

#include <CGAL/Anisotropic_particle_remeshing/errors.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Neighbor_lists.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Surface_features.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/metric_field_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tangent_tensor.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/tensor_checks.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The particles on the surface with what the energy needs of each: position, face
// location, unit normal and tangent metric M_i.  The root Q_i = sqrt(M_i) (Sec. 2.1)
// and its inverse, which map steps to and from the embedding, have closed forms and
// are recomputed where needed rather than stored.
template <typename SurfaceTraits>
struct Particle_state
{
  typedef typename SurfaceTraits::Location Location;

  std::vector<Vector3> x;
  std::vector<Location> location;
  std::vector<Vector3> normal;
  std::vector<Matrix3> metric;
  // the root Q_i = S R given by a field designed from scaling and rotation (Sec. 2.1),
  // used only when the metric field has root(); otherwise Q_i = sqrt(M_i)
  bool with_given_root = false;
  std::vector<Matrix3> given_root;
  // the image phi(x_i) and Jacobian J_i of an explicit embedding into R^6 (Sec. 4.4),
  // used only when the metric field has embedding(); then metric = J^T J
  bool with_embedding = false;
  std::vector<Vector6> phi;
  std::vector<Matrix63> jacobian;
  // with features (Surface_features.h): the particles of the corners do not move
  // (`fixed` 1), those of the curves slide along them (`fixed` 2, at arc length
  // `curve_s` of `curve`, between their neighbours `curve_prev` and `curve_next` on it),
  // the others keep to the patch of their face (`patch`)
  bool with_features = false;
  std::vector<char> fixed;
  std::vector<int> patch;
  std::vector<int> curve, curve_prev, curve_next;
  std::vector<double> curve_s;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n)
  {
    x.resize(n); location.resize(n); normal.resize(n); metric.resize(n);
    if(with_given_root) given_root.resize(n);
    if(with_embedding) { phi.resize(n); jacobian.resize(n); }
    if(with_features)
    {
      fixed.resize(n, 0); patch.resize(n, 0);
      curve.resize(n, -1); curve_prev.resize(n, -1); curve_next.resize(n, -1); curve_s.resize(n, 0.0);
    }
  }
  /// a particle of the features (a corner or a curve), which keeps to them
  bool is_fixed(std::size_t i) const { return with_features && fixed[i] != 0; }
  bool is_corner(std::size_t i) const { return with_features && fixed[i] == 1; }
  bool slides(std::size_t i) const { return with_features && fixed[i] == 2; }
  Matrix3 root(std::size_t i) const
  {
    return with_given_root ? given_root[i] : tangent_sqrt(metric[i], normal[i]);
  }
  Matrix3 inverse_root(std::size_t i) const
  {
    if(!with_given_root)
      return tangent_inverse(root(i), normal[i]);
    // Q maps the tangent plane to itself and n to 0: invert it within the plane
    const Matrix3 nn = normal[i] * normal[i].transpose();
    return Matrix3(given_root[i] + nn).inverse() - nn;
  }
};

// All but the first (in lexicographic order) of every group of points that coincide,
// `close(i, j)`, with another point of the group, in lexicographic order of the points:
// the particles that must be moved apart (the Gaussian force vanishes at zero distance).
// `close` must imply that the two points differ by at most `window` in x.
template <typename Close>
std::vector<std::size_t> coincident_extras(const std::vector<Vector3>& x, double window, const Close& close)
{
  std::vector<std::size_t> order(x.size()), extras;
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b)
  {
    return std::lexicographical_compare(x[a].data(), x[a].data() + 3, x[b].data(), x[b].data() + 3);
  });
  for(std::size_t k = 1; k < order.size(); ++k)
  {
    const std::size_t i = order[k];
    for(std::size_t l = k; l-- > 0 && x[i][0] - x[order[l]][0] <= window; )
      if(close(i, order[l])) { extras.push_back(i); break; }
  }
  return extras;
}

// Evaluates the energy of Eq. 12/13 and the force of Eq. 21 (or a variant, see
// force_policies.h) over the neighbour lists, and moves particles on the surface.
template <typename SurfaceTraits, typename MetricField, typename ForcePolicy, typename ConcurrencyTag>
class Particle_system
{
public:
  typedef Particle_state<SurfaceTraits>       State;
  typedef typename SurfaceTraits::Point_3     Point_3;
  typedef typename SurfaceTraits::Location    Location;
  static constexpr bool with_embedding = Has_embedding<MetricField, Location, Point_3>::value;
  static constexpr bool with_root = !with_embedding && Has_root<MetricField, Location, Point_3>::value;
  // what a pair contributes to the gradient of its first particle: a vector of the
  // embedding space R^6 (Eq. 8) with an explicit embedding, else of the step space
  typedef std::conditional_t<with_embedding, Vector6, Vector3> Pair_force;

  struct Settings
  {
    double sigma = 1.0;              // kernel width
    double cutoff = 5.0;             // in units of sigma (Sec. 4.1)
    double metric_variation = 1.25;  // neighbour query radius factor (pair metric != particle metric)
    double skin = 0.5;               // extra query radius, in units of cutoff * sigma
  };

  Particle_system(const SurfaceTraits& surface, const MetricField& metric, const Settings& s)
    : m_surface(surface), m_metric(metric), m_s(s)
  {
    const double rc = m_s.cutoff * m_s.sigma;
    m_cutoff2 = rc * rc;
    m_inv4s2 = 1.0 / (4.0 * m_s.sigma * m_s.sigma);
    m_inv_s2 = 1.0 / (m_s.sigma * m_s.sigma);
    m_energy_shift = std::exp(-m_cutoff2 * m_inv4s2);
  }

  const Settings& settings() const { return m_s; }
  /// the features the particles respect (null: none); it must outlive the system
  void set_features(const Surface_features* features) { m_features = features; }
  const Neighbor_lists& neighbors() const { return m_lists; }
  // pairs within the cut-off at the last evaluation
  std::size_t number_of_interacting_pairs() const
  {
    std::size_t k = 0;
    for(std::size_t p = 0; p < m_pair_force.size(); ++p)
      if(m_pair_force[p].squaredNorm() > 0.0 || m_pair_energy[p] != 0.0) ++k;
    return k;
  }

  // fills the metric data of particle i from its location (throws on a bad tensor);
  // `st` must have been prepared by update_all_metrics() or move()
  void update_metric(State& st, std::size_t i) const
  {
    CGAL_precondition(st.with_embedding == with_embedding && st.with_given_root == with_root);
    const Point_3 p(st.x[i][0], st.x[i][1], st.x[i][2]);
    const Vector3& n = m_surface.normal(st.location[i]);
    st.normal[i] = n;
    if constexpr(with_embedding)
    {
      // the first fundamental form of the embedding, M = J^T J (Eq. 9)
      const Matrix63 J = m_metric.embedding_jacobian(st.location[i], p);
      const Matrix3 M = J.transpose() * J;
      check_tensor(M, n, p);
      st.metric[i] = restrict_to_tangent(M, n);
      st.jacobian[i] = J;
      st.phi[i] = m_metric.embedding(st.location[i], p);
    }
    else if constexpr(with_root)
    {
      // the designed root restricted to the tangent plane, and M = Q^T Q
      const Matrix3 P = tangent_projector(n);
      const Matrix3 Q = P * Matrix3(m_metric.root(st.location[i], p)) * P;
      const Matrix3 M = Q.transpose() * Q;
      check_tensor(M, n, p);
      st.metric[i] = M;
      st.given_root[i] = Q;
    }
    else
    {
      const Matrix3 raw = m_metric(st.location[i], p);
      check_tensor(raw, n, p);
      st.metric[i] = restrict_to_tangent(raw, n);
    }
  }

  void update_all_metrics(State& st) const
  {
    st.with_given_root = with_root;
    st.with_embedding = with_embedding;
    st.resize(st.size());
    if(st.with_features)
      for(std::size_t i = 0; i < st.size(); ++i)
        st.patch[i] = st.fixed[i] ? -1 : m_features->patch_of_face(m_surface.face_index(st.location[i].first));
    parallel_for_each_index<ConcurrencyTag>(st.size(), [&](std::size_t i) { update_metric(st, i); });
  }

  // moves every particle of `base` by the step `alpha * d` (embedding coordinates
  // when the policy says so, Eq. 23), projects it onto the surface (Algorithm 1,
  // last line) and refreshes its metric; writes the result in `out`.
  void move(const State& base, const std::vector<Vector3>& d, double alpha, State& out) const
  {
    out.with_given_root = base.with_given_root;
    out.with_embedding = base.with_embedding;
    out.with_features = base.with_features;
    out.resize(base.size());
    if(base.with_features)
    {
      out.fixed = base.fixed; out.patch = base.patch; out.curve = base.curve;
      out.curve_prev = base.curve_prev; out.curve_next = base.curve_next; out.curve_s = base.curve_s;
    }
    parallel_for_each_index<ConcurrencyTag>(base.size(), [&](std::size_t i)
    {
      if(base.is_corner(i))
      {
        copy_particle(base, i, out);
        return;
      }
      if(base.slides(i))
      {
        slide(base, i, alpha * d[i], out);
        return;
      }
      const Vector3 dz = alpha * d[i];
      const Vector3 dx = ForcePolicy::embedding_step ? Vector3(base.inverse_root(i) * dz)
                                                     : Vector3(dz - dz.dot(base.normal[i]) * base.normal[i]);
      const Vector3 q = base.x[i] + dx;
      // with features, the walk stops at the feature edges around the particle's patch
      out.location[i] = base.with_features ? project_in_patch(m_surface, *m_features, q, base.location[i])
                                           : m_surface.project(Point_3(q[0], q[1], q[2]), base.location[i]).second;
      const Point_3 p = m_surface.point(out.location[i]);
      out.x[i] = Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      update_metric(out, i);
    });
  }

  // A curve particle stays at least this fraction of the interval between its two curve
  // neighbours away from each (consecutive intervals then differ at most 3 times).  The
  // Gaussian repulsion vanishes at short range (its force peaks at sqrt(2) sigma), so a
  // curve particle pushed by the surface particles next to it towards a neighbour that
  // holds still (a corner, or a kink of the input's polyline) used to slide onto it: pinion
  // of CGAL's data set, 4,000 vertices, three curve particles within 0.0012 of one input
  // vertex (spacing 0.058) after 60 iterations, and thin triangles 0.75 degrees there.
  static constexpr double curve_gap_fraction = 0.25;

  // moves the curve particle i of `base` along its curve by the part along the curve of
  // the step dz (embedding coordinates for Eq. 21), within half-way to its neighbours on
  // the curve (so that no two cross) and within the middle of the interval between them
  // (curve_gap_fraction), and writes it in `out`
  void slide(const State& base, std::size_t i, const Vector3& dz, State& out) const
  {
    const Vector3 dx = ForcePolicy::embedding_step ? Vector3(base.inverse_root(i) * dz) : dz;
    Vector3 t;
    double ratio;
    const int c = base.curve[i];
    const Feature_curve& fc = m_features->curves[std::size_t(c)];
    curve_location(m_surface, *m_features, c, base.curve_s[i], &t, &ratio);
    const double s0 = base.curve_s[i];
    const double s_prev = neighbour_s(base, base.curve_prev[i], 0.0);
    const double s_next = neighbour_s(base, base.curve_next[i], fc.length());
    const double gap = curve_gap_fraction * (s_next - s_prev);
    const double lo = std::min(s0, std::max(0.5 * (s0 + s_prev), s_prev + gap));
    const double hi = std::max(s0, std::min(0.5 * (s0 + s_next), s_next - gap));
    double s = std::clamp(s0 + dx.dot(t) * ratio, lo, hi);
    s = within_chord_tolerance(c, s_prev, s0, s, s_next);
    out.curve_s[i] = s;
    out.location[i] = curve_location(m_surface, *m_features, c, s);
    out.x[i] = to_vector(m_surface.point(out.location[i]));
    update_metric(out, i);
  }

  // A curve particle slides with the surface particles around it, but its chords to its
  // neighbours on the curve stay within the chord tolerance of the curves' sampling
  // (Surface_features::chord_tolerance, adapt_curves()), or within their error before the
  // step where the sampling's density bound left them above it: the step from s0 to s is
  // shortened (bisection) until they do.  Unbounded, the surface particles pushed the
  // curve particles of fandisk's fillets (5,000 vertices) from even intervals of 1.56 %
  // of the diagonal to 1.22 and 2.59 %: chords 0.033 % away from the crease, where the
  // particles at rest were 0.020 % away; bounded, 0.0203 %.
  double within_chord_tolerance(int c, double s_prev, double s0, double s, double s_next) const
  {
    const double eps = m_features->chord_tolerance;
    if(!(eps > 0.0) || s == s0) return s;
    auto error = [&](double x) {
      return std::max(chord_deviation(m_surface, *m_features, c, s_prev, x), chord_deviation(m_surface, *m_features, c, x, s_next)); };
    if(error(s) <= eps) return s;
    const double bound = std::max(eps, error(s0));
    double ok = 0.0, bad = 1.0;
    for(int k = 0; k < 6; ++k)
    {
      const double t = 0.5 * (ok + bad);
      (error(s0 + t * (s - s0)) <= bound ? ok : bad) = t;
    }
    return s0 + ok * (s - s0);
  }

  // the arc length of the neighbour j of a curve particle, `end` if j is a corner (curve -1)
  static double neighbour_s(const State& st, int j, double end)
  {
    return st.curve[std::size_t(j)] >= 0 ? st.curve_s[std::size_t(j)] : end;
  }

  static Vector3 to_vector(const Point_3& p)
  {
    return Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  // the direction of the curve at curve particle i in step coordinates, unit
  Vector3 slide_direction(const State& st, std::size_t i) const
  {
    Vector3 t;
    curve_location(m_surface, *m_features, st.curve[i], st.curve_s[i], &t);
    const Vector3 q = ForcePolicy::embedding_step ? Vector3(st.root(i) * t) : t;
    const double l = q.norm();
    return l > 0.0 ? Vector3(q / l) : Vector3(Vector3::Zero());
  }

  static void copy_particle(const State& base, std::size_t i, State& out)
  {
    out.x[i] = base.x[i]; out.location[i] = base.location[i];
    out.normal[i] = base.normal[i]; out.metric[i] = base.metric[i];
    if(base.with_given_root) out.given_root[i] = base.given_root[i];
    if(base.with_embedding) { out.phi[i] = base.phi[i]; out.jacobian[i] = base.jacobian[i]; }
  }

  // makes sure the neighbour lists hold every pair within the cut-off for `st`
  void ensure_neighbors(const State& st)
  {
    if(m_lists.valid() && m_lists.size() == st.size() && max_skin_displacement(st) < m_s.skin)
      return;
    // the pair terms are recomputed after a rebuild: release them first, which keeps
    // them from adding to the memory peak of the rebuild
    std::vector<double>().swap(m_pair_energy);
    std::vector<Pair_force>().swap(m_pair_force);
    const std::size_t n = st.size();
    m_query_tensors.resize(n);
    // an embedding into R^6 only lengthens distances, |phi_j - phi_i| >= |x_j - x_i|:
    // a Euclidean ball of the cut-off radius holds every interacting pair
    const double variation = with_embedding ? 1.0 : m_s.metric_variation;
    std::vector<double> r(n, m_s.cutoff * m_s.sigma * (variation + m_s.skin));
    for(std::size_t i = 0; i < n; ++i)
      m_query_tensors[i] = query_tensor(st, i);
    m_lists.template build<ConcurrencyTag>(st.x, m_query_tensors, r);
  }

  // energy (Eq. 13) and its gradient with respect to the step variables (Eq. 22,
  // projected on the tangent plane by Eq. 27).  Each pair is evaluated once (its
  // forces on the two particles are opposite), then every particle sums its pairs in
  // list order: the result is bitwise independent of the thread count.
  double evaluate(const State& st, std::vector<Vector3>& gradient)
  {
    ensure_neighbors(st);
    const std::size_t n = st.size(), np = m_lists.number_of_pairs();
    m_pair_energy.resize(np);
    m_pair_force.resize(np);
    parallel_for_each_index<ConcurrencyTag>(np, [&](std::size_t p)
    {
      const auto& ij = m_lists.pair(p);
      m_pair_energy[p] = pair_terms(st, ij.first, ij.second, m_pair_force[p]);
    }, 1024);
    gradient.resize(n);
    m_particle_energy.resize(n);
    parallel_for_each_index<ConcurrencyTag>(n, [&](std::size_t i)
    {
      Pair_force g = Pair_force::Zero();
      double e = 0.0;
      for(std::size_t k = m_lists.offset(i); k < m_lists.offset(i + 1); ++k)
      {
        const std::uint32_t p = m_lists.entry_pair(k);
        e += m_pair_energy[p];
        if(m_lists.entry_is_first(k)) g += m_pair_force[p]; else g -= m_pair_force[p];
      }
      const Vector3 gi = step_gradient(st, i, g);
      const Vector3& ni = st.normal[i];
      gradient[i] = gi - gi.dot(ni) * ni;   // Eq. 27
      if(st.is_corner(i)) gradient[i] = Vector3::Zero();
      else if(st.slides(i))   // the 1D system: only the part along the curve
      {
        const Vector3 q = slide_direction(st, i);
        gradient[i] = gradient[i].dot(q) * q;
      }
      m_particle_energy[i] = e;
    });
    double E = 0.0;
    for(std::size_t i = 0; i < n; ++i)
      E += m_particle_energy[i];
    return E;
  }

  // the pair terms of particle i with neighbour j (adds to e and g; for tests)
  void accumulate_pair(const State& st, std::size_t i, std::size_t j, double& e, Vector3& g) const
  {
    Pair_force f;
    e += pair_terms(st, i, j, f);
    g += step_gradient(st, i, f);
  }

  // the gradient with respect to the step variables of particle i from the sum g of its
  // pair terms: g itself, or with an explicit embedding the chain rule J_i^T g in
  // position coordinates, which Q_i^-1 = (J_i^T J_i)^-1/2 maps to the embedding steps
  // (the component of the 6D force of Eq. 8 in the tangent plane of phi(Omega))
  static Vector3 step_gradient(const State& st, std::size_t i, const Pair_force& g)
  {
    if constexpr(with_embedding)
    {
      const Vector3 gx = st.jacobian[i].transpose() * g;
      return ForcePolicy::embedding_step ? Vector3(st.inverse_root(i) * gx) : gx;
    }
    else
      return g;
  }

  // The pair energy of Eq. 12, shifted to vanish at the cut-off so that the energy is
  // continuous, and in `f` the policy's force on particle i (Eq. 21 by default), times
  // w / sigma^2 (the doubly counted sum of Eq. 13 makes the factor 1 / sigma^2, not
  // 1 / (2 sigma^2)).  The pair metric is the mean of the two particles' tensors (the
  // metric at the midpoint of a linearly interpolated field) restricted to the mean
  // tangent plane; its root applied to v is (T v + s P v) / t (see tangent_sqrt()).
  double pair_terms(const State& st, std::size_t i, std::size_t j, Pair_force& f) const
  {
    f = Pair_force::Zero();
    const Vector3& ni = st.normal[i];
    const Vector3& nj = st.normal[j];
    if(st.with_features)
    {
      // fixed pairs do not matter; surface particles of two patches do not see each other
      // (a feature lies between them); a feature particle is seen from both sides, in the
      // metric and tangent plane of the surface particle (see metric_pair_terms())
      const bool fi = st.fixed[i] != 0, fj = st.fixed[j] != 0;
      if(st.fixed[i] == 1 && st.fixed[j] == 1) return 0.0;
      if(!fi && !fj && st.patch[i] != st.patch[j]) return 0.0;
      if(!fi && !fj && ni.dot(nj) <= thin_part_cosine) return 0.0;
    }
    else if(ni.dot(nj) <= thin_part_cosine)
      return 0.0;  // opposite sides of a thin part (PROTOTYPE_LESSONS, lesson 1)
    if constexpr(with_embedding)
      return embedding_pair_terms(st, i, j, f);
    else
      return metric_pair_terms(st, i, j, f);
  }

  // Eq. 7 with the embedding itself: w = exp(-|phi_j - phi_i|^2 / (4 sigma^2)) and, as
  // the gradient with respect to phi_i, (w / sigma^2)(phi_j - phi_i) (Eq. 8, doubly counted)
  double embedding_pair_terms(const State& st, std::size_t i, std::size_t j, Vector6& f) const
  {
    const Vector6 v = st.phi[j] - st.phi[i];
    const double d2 = v.squaredNorm();
    if(d2 >= m_cutoff2)
      return 0.0;
    const double w = std::exp(-d2 * m_inv4s2);
    f = (w * m_inv_s2) * v;
    return w - m_energy_shift;
  }

  double metric_pair_terms(const State& st, std::size_t i, std::size_t j, Vector3& f) const
  {
    const Vector3& ni = st.normal[i];
    const Vector3& nj = st.normal[j];
    const Vector3 v = st.x[j] - st.x[i];
    // a pair with a feature particle is measured in the other's metric and tangent plane
    // (the feature particle has the normal of one of the faces at its curve), two curve
    // particles in the mean metric and the first one's tangent plane (the curve is in it)
    bool fi = st.is_fixed(i), fj = st.is_fixed(j);
    if(fi && fj) { fi = st.is_corner(i); fj = !fi && st.is_corner(j); }
    const Matrix3 M = fi ? st.metric[j] : fj ? st.metric[i] : Matrix3(0.5 * (st.metric[i] + st.metric[j]));
    // cheap rejection of pairs far beyond the cut-off: M differs from its restriction T
    // below only along the normals, where a chord between neighbours has almost nothing
    const Vector3 Mv = M * v;
    if(v.dot(Mv) >= 1.5 * m_cutoff2)
      return 0.0;
    const Vector3 n = fi ? nj : fj ? ni : st.is_fixed(i) ? ni : Vector3((ni + nj).normalized());
    if constexpr(with_root)
      return given_root_pair_terms(st, i, j, v, n, f);
    const Matrix3 T = restrict_to_tangent(M, n);
    const Vector3 Tv = T * v;
    const double d2 = v.dot(Tv);
    if(d2 >= m_cutoff2)
      return 0.0;
    const double w = std::exp(-d2 * m_inv4s2);
    if(ForcePolicy::embedding_step)
    {
      const double s = std::sqrt(std::max(0.0, tangent_determinant(T)));
      const double t = std::sqrt(T.trace() + 2.0 * s);
      const Vector3 Qv = (Tv + s * (v - v.dot(n) * n)) / t;
      f = (w * m_inv_s2) * Qv;
    }
    else
      f = (w * m_inv_s2) * ForcePolicy::direction(Matrix3(), T, v);
    return w - m_energy_shift;
  }

  // pair terms with the designed roots: Q_ij = (Q_i + Q_j) / 2 in the mean tangent
  // plane, M_ij = Q_ij^T Q_ij, force Q_ij v (Eq. 21 with Q = S R)
  double given_root_pair_terms(const State& st, std::size_t i, std::size_t j, const Vector3& v,
                               const Vector3& n, Vector3& f) const
  {
    const Matrix3 P = tangent_projector(n);
    bool fi = st.is_fixed(i), fj = st.is_fixed(j);
    if(fi && fj) { fi = st.is_corner(i); fj = !fi && st.is_corner(j); }
    const Matrix3 Qm = fi ? st.given_root[j] : fj ? st.given_root[i] : Matrix3(0.5 * (st.given_root[i] + st.given_root[j]));
    const Matrix3 Q = P * Qm * P;
    const Vector3 Qv = Q * v;
    const double d2 = Qv.squaredNorm();
    if(d2 >= m_cutoff2)
      return 0.0;
    const double w = std::exp(-d2 * m_inv4s2);
    if(ForcePolicy::embedding_step)
      f = (w * m_inv_s2) * Qv;
    else
      f = (w * m_inv_s2) * ForcePolicy::direction(Q, Matrix3(Q.transpose() * Q), v);
    return w - m_energy_shift;
  }

  // a bound of how much closer two particles can have come since the last list
  // build, in units of cutoff * sigma: the sum of the two largest displacements,
  // each measured with the particle's query tensor
  double max_skin_displacement(const State& st) const
  {
    const std::vector<Vector3>& ref = m_lists.reference_positions();
    double m1 = 0.0, m2 = 0.0;
    for(std::size_t i = 0; i < st.size(); ++i)
    {
      const Vector3 d = st.x[i] - ref[i];
      const double l = d.dot(m_query_tensors[i] * d);
      if(l > m1) { m2 = m1; m1 = l; } else if(l > m2) m2 = l;
    }
    return (std::sqrt(m1) + std::sqrt(m2)) / (m_s.cutoff * m_s.sigma);
  }

  // the full-rank tensor of the neighbour query of particle i: its metric plus its
  // smallest tangent eigenvalue along the normal (a ball of the largest tangent
  // semi-axis in that direction, so that a curved neighbourhood is not cut off)
  static Matrix3 query_tensor(const State& st, std::size_t i)
  {
    if constexpr(with_embedding)
      return Matrix3::Identity();   // a Euclidean ball (see ensure_neighbors())
    const double lmin = tangent_eigenvalues(st.metric[i]).first;
    return st.metric[i] + lmin * st.normal[i] * st.normal[i].transpose();
  }

  // a displacement dx of particle i in the optimizer's step coordinates (the inverse
  // of the map used by move(): embedding coordinates Q_i dx for Eq. 21)
  static Vector3 step_coordinates(const State& st, std::size_t i, const Vector3& dx)
  {
    const Vector3 t = dx - dx.dot(st.normal[i]) * st.normal[i];
    return ForcePolicy::embedding_step ? Vector3(st.root(i) * t) : t;
  }

  // largest norm of a step direction in metric units (embedding coordinates)
  double max_metric_norm(const State& st, const std::vector<Vector3>& d) const
  {
    double m = 0.0;
    for(std::size_t i = 0; i < st.size(); ++i)
    {
      const double l2 = ForcePolicy::embedding_step ? d[i].squaredNorm() : d[i].dot(st.metric[i] * d[i]);
      m = std::max(m, l2);
    }
    return std::sqrt(m);
  }

private:
  const SurfaceTraits& m_surface;
  const MetricField& m_metric;
  const Surface_features* m_features = nullptr;
  Settings m_s;
  double m_cutoff2, m_inv4s2, m_inv_s2, m_energy_shift;
  Neighbor_lists m_lists;
  std::vector<Matrix3> m_query_tensors;
  std::vector<double> m_particle_energy;
  std::vector<double> m_pair_energy;
  std::vector<Pair_force> m_pair_force;
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_PARTICLE_SYSTEM_H
