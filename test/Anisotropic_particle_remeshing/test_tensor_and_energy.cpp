// Tests of the tensor helpers, the pair energy (Eq. 12), the forces (Eq. 21, 24, 25),
// the embedded area (Eq. 26), the kernel width (Sec. 4.1) and the 6D embedding (Sec. 4.4,
// energy Eq. 7 and force Eq. 8).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Embedding_6d_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef APR::Triangle_mesh_surface_traits<Mesh>             Surface;
using APR::internal::Matrix3;
using APR::internal::Vector3;

// the planar rectangle [0, w] x [0, h] as an nx x ny grid of triangles (z = 0)
Mesh planar_rectangle(double w, double h, std::size_t nx, std::size_t ny)
{
  Mesh m;
  APR::make_planar_rectangle(m, w, h, nx, ny);
  return m;
}

Matrix3 planar_metric(double a, double b, double c) { return APR::internal::lift_planar_tensor(a, b, c); }

// A particle state at given planar points, for evaluating pair terms directly.
template <typename System>
typename System::State make_state(const Surface& surface, const System& sys, const std::vector<Vector3>& pts)
{
  typename System::State st;
  st.resize(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const auto proj = surface.project(K::Point_3(pts[i][0], pts[i][1], pts[i][2]));
    st.location[i] = proj.second;
    st.x[i] = pts[i];
  }
  sys.update_all_metrics(st);
  return st;
}

template <typename Force, typename Metric>
using System = APR::internal::Particle_system<Surface, Metric, Force, CGAL::Sequential_tag>;

template <typename Force, typename Metric>
System<Force, Metric> make_system(const Surface& s, const Metric& m, double sigma)
{
  typename System<Force, Metric>::Settings set;
  set.sigma = sigma;
  return System<Force, Metric>(s, m, set);
}

} // namespace

TEST(Tensor, TangentSquareRootInverseAndDeterminant)
{
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N;
  for(int trial = 0; trial < 50; ++trial)
  {
    const Vector3 n = Vector3(N(rng), N(rng), N(rng)).normalized();
    Eigen::Matrix3d A;
    for(int i = 0; i < 3; ++i) for(int j = 0; j < 3; ++j) A(i, j) = N(rng);
    const Matrix3 M = A * A.transpose() + 0.1 * Matrix3::Identity();
    const Matrix3 T = APR::internal::restrict_to_tangent(M, n);
    const Matrix3 Q = APR::internal::tangent_sqrt(T, n);
    EXPECT_LT((Q * Q - T).norm(), 1e-12 * T.norm());
    EXPECT_LT((Q - Q.transpose()).norm(), 1e-14 * T.norm());
    EXPECT_LT((Q * n).norm(), 1e-13 * Q.norm());
    const Matrix3 Qi = APR::internal::tangent_inverse(Q, n);
    EXPECT_LT((Qi * Q - APR::internal::tangent_projector(n)).norm(), 1e-11);
    // determinant in the plane: product of the two non-zero eigenvalues
    Eigen::SelfAdjointEigenSolver<Matrix3> es(T);
    const Eigen::Vector3d ev = es.eigenvalues();
    EXPECT_NEAR(APR::internal::tangent_determinant(T), ev[1] * ev[2], 1e-10 * ev[2] * ev[2]);
    const auto lam = APR::internal::tangent_eigenvalues(T);
    EXPECT_NEAR(lam.first, ev[1], 1e-10 * ev[2]);
    EXPECT_NEAR(lam.second, ev[2], 1e-10 * ev[2]);
  }
}

// Two particles at distance 0.5 along x, metric diag(4, 1), sigma = 1:
// d^2 = v^T M v = 1, pair energy exp(-1/4) (shifted by exp(-25/4) so that it vanishes
// at the 5 sigma cut-off); the forces on particle 0, up to the factor w / sigma^2 of
// the doubly counted sum (Eq. 13): Eq. 21 Q v = (1, 0, 0), Eq. 24 M v = (2, 0, 0),
// Eq. 25 v = (0.5, 0, 0).
TEST(PairEnergy, HandComputedPair)
{
  const Mesh m = planar_rectangle(2.0, 2.0, 4, 4);
  const Surface surface(m);
  const APR::Uniform_metric_field metric(planar_metric(4.0, 0.0, 1.0));
  const std::vector<Vector3> pts = {Vector3(0.5, 1.0, 0.0), Vector3(1.0, 1.0, 0.0)};
  const double w = std::exp(-0.25), shift = std::exp(-25.0 / 4.0);

  auto check = [&](auto sys, const Vector3& expected_direction)
  {
    const auto st = make_state(surface, sys, pts);
    double e = 0.0;
    Vector3 g = Vector3::Zero();
    sys.accumulate_pair(st, 0, 1, e, g);
    EXPECT_NEAR(e, w - shift, 1e-15);
    EXPECT_LT((g - w * expected_direction).norm(), 1e-14);
  };
  check(make_system<APR::Embedding_space_force>(surface, metric, 1.0), Vector3(1.0, 0.0, 0.0));
  check(make_system<APR::ASPH_force>(surface, metric, 1.0), Vector3(2.0, 0.0, 0.0));
  check(make_system<APR::Unscaled_force>(surface, metric, 1.0), Vector3(0.5, 0.0, 0.0));

  // beyond the cut-off nothing: v = 2.6 along x gives d = 5.2 sigma
  auto sys = make_system<APR::Embedding_space_force>(surface, metric, 1.0);
  const auto st = make_state(surface, sys, {Vector3(0.1, 1.0, 0.0), Vector3(2.7 / 1.0, 1.0, 0.0)});
  double e = 0.0; Vector3 g = Vector3::Zero();
  sys.accumulate_pair(st, 0, 1, e, g);
  EXPECT_EQ(e, 0.0);
  EXPECT_EQ(g.norm(), 0.0);
}

// With a constant metric, Eq. 24 is the exact gradient of the energy (Eq. 13) and
// Eq. 21 is that gradient mapped by Q'^-1, the gradient in embedding coordinates
// (checked by central finite differences, whose error is O(h^2)).
TEST(PairEnergy, ConstantMetricForcesAreExactGradients)
{
  const Mesh m = planar_rectangle(1.0, 1.0, 4, 4);
  const Surface surface(m);
  const Matrix3 M = planar_metric(3.0, 0.8, 1.5);
  const APR::Uniform_metric_field metric(M);
  const double sigma = 0.1;
  const std::vector<Vector3> pts = {Vector3(0.50, 0.50, 0), Vector3(0.62, 0.55, 0), Vector3(0.45, 0.66, 0),
                                    Vector3(0.58, 0.38, 0), Vector3(0.40, 0.45, 0)};
  auto asph = make_system<APR::ASPH_force>(surface, metric, sigma);
  auto emb = make_system<APR::Embedding_space_force>(surface, metric, sigma);
  auto st = make_state(surface, asph, pts);
  std::vector<Vector3> g_asph, g_emb;
  asph.evaluate(st, g_asph);
  emb.evaluate(st, g_emb);
  const Matrix3 Q = APR::internal::tangent_sqrt(M, Vector3::UnitZ());
  const double h = 1e-6;
  for(std::size_t i = 0; i < pts.size(); ++i)
    for(int c = 0; c < 2; ++c)
    {
      auto sp = st, sm = st;
      sp.x[i][c] += h; sm.x[i][c] -= h;
      std::vector<Vector3> dummy;
      const double fd = (asph.evaluate(sp, dummy) - asph.evaluate(sm, dummy)) / (2 * h);
      EXPECT_NEAR(g_asph[i][c], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "particle " << i;
    }
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const Vector3 mapped = APR::internal::tangent_inverse(Q, Vector3::UnitZ()) * g_asph[i];
    EXPECT_LT((g_emb[i] - mapped).norm(), 1e-12 * std::max(1.0, mapped.norm()));
  }
}

// With a varying metric the three forces differ (Sec. 3.3, Fig. 4).
TEST(PairEnergy, VaryingMetricForcesDiffer)
{
  const Mesh m = planar_rectangle(1.0, 1.0, 8, 8);
  const Surface surface(m);
  auto metric = APR::make_function_metric_field([](const K::Point_3& p)
  {
    const double s = 1.0 + 8.0 * p.x();   // stretch from 1 to 9, as in Fig. 4
    return planar_metric(s * s, 0.0, 1.0);
  });
  typedef decltype(metric) Metric;
  const double sigma = 0.05;
  const std::vector<Vector3> pts = {Vector3(0.50, 0.50, 0), Vector3(0.53, 0.55, 0), Vector3(0.48, 0.58, 0)};
  auto e21 = make_system<APR::Embedding_space_force, Metric>(surface, metric, sigma);
  auto e24 = make_system<APR::ASPH_force, Metric>(surface, metric, sigma);
  auto e25 = make_system<APR::Unscaled_force, Metric>(surface, metric, sigma);
  auto st = make_state(surface, e21, pts);
  std::vector<Vector3> g21, g24, g25;
  e21.evaluate(st, g21); e24.evaluate(st, g24); e25.evaluate(st, g25);
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const Vector3 a = g21[i].normalized(), b = g24[i].normalized(), c = g25[i].normalized();
    EXPECT_GT((a - b).norm(), 0.05);
    EXPECT_GT((a - c).norm(), 0.05);
    EXPECT_GT((b - c).norm(), 0.05);
  }
}

// Unit square with diag(S^2, 1): embedded area S (Eq. 26), sigma = 0.3 sqrt(S / n).
TEST(KernelWidth, EmbeddedAreaOfStretchedSquare)
{
  const Mesh m = planar_rectangle(1.0, 1.0, 10, 10);
  for(double S : {1.0, 10.0, 1000.0})
  {
    const APR::Uniform_metric_field metric(planar_metric(S * S, 0.0, 1.0));
    CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, metric);
    r.initialize_particles(500, CGAL::parameters::random_seed(1));
    EXPECT_NEAR(r.embedded_area(), S, 1e-12 * S);
    EXPECT_NEAR(r.kernel_width(), 0.3 * std::sqrt(S / 500.0), 1e-12 * std::sqrt(S));
    r.initialize_particles(500, APR::parameters::kernel_width_factor(0.4));
    EXPECT_NEAR(r.kernel_width(), 0.4 * std::sqrt(S / 500.0), 1e-12 * std::sqrt(S));
  }
  // a linearly varying isotropic density rho = 1 + x has the area integral 1.5; Eq. 26
  // averages the three corner tensors, exact for a linear field
  auto metric = APR::make_function_metric_field([](const K::Point_3& p)
  { return planar_metric(1.0 + p.x(), 0.0, 1.0 + p.x()); });
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> r(m, metric);
  r.initialize_particles(100);
  EXPECT_NEAR(r.embedded_area(), 1.5, 1e-12);
}

// ------------------------------------------------------------------ 6D embedding (Sec. 4.4)

namespace {

// random interior locations of a mesh (face, barycentric coordinates away from the edges)
std::vector<Surface::Location> random_locations(const Surface& surface, std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 0.8);
  std::vector<Surface::Location> result;
  for(std::size_t k = 0; k < n; ++k)
  {
    const double a = u(rng), b = u(rng) * (1.0 - a);
    result.emplace_back(surface.face(rng() % surface.number_of_faces()), std::array<double, 3>{{a, b, 1.0 - a - b}});
  }
  return result;
}

Vector3 point_at(const Surface& surface, const Surface::Location& loc)
{
  const K::Point_3 p = surface.point(loc);
  return Vector3(p.x(), p.y(), p.z());
}

} // namespace

// phi(x) = [x, s n(x)] with n the barycentric interpolation of the vertex normals: the
// Jacobian must match central differences of phi along the face (exact up to rounding:
// phi is affine on a face), be [P; s dn/dx] with both blocks null along the face normal,
// and the metric must be J^T J.
TEST(Embedding6d, JacobianIsTheDerivativeOfTheEmbedding)
{
  Mesh m;
  APR::make_ellipsoid(m, 3.0, 2.0, 1.0, 3);
  const Surface surface(m);
  const double s = 0.7;
  const APR::Embedding_6d_metric_field<Mesh> field(m, s);
  const double h = 1e-5;
  for(const auto& loc : random_locations(surface, 200, 3))
  {
    const std::size_t f = surface.face_index(loc.first);
    const K::Point_3 p = surface.point(loc);
    const auto J = field.embedding_jacobian(loc, p);
    const Vector3 nf = surface.face_normal(f);
    EXPECT_LT((J * nf).norm(), 1e-12);
    EXPECT_LT((J.topRows<3>() - APR::internal::tangent_projector(nf)).norm(), 1e-12);
    EXPECT_LT((Matrix3(field(loc, p)) - Matrix3(J.transpose() * J)).norm(), 1e-12);
    const Vector3 n = field.interpolated_normal(loc);
    EXPECT_GT(n.norm(), 0.9);   // vertex normals of a fine convex mesh are close
    EXPECT_LE(n.norm(), 1.0 + 1e-12);
    EXPECT_LT((field.embedding(loc, p).tail<3>() - s * n).norm(), 1e-12);
    for(const std::array<double, 3>& db : {std::array<double, 3>{{1.0, -1.0, 0.0}}, std::array<double, 3>{{0.3, 0.4, -0.7}}})
    {
      Surface::Location lp = loc, lm = loc;
      for(int k = 0; k < 3; ++k) { lp.second[k] += h * db[k]; lm.second[k] -= h * db[k]; }
      const Vector3 dx = (point_at(surface, lp) - point_at(surface, lm)) / (2.0 * h);
      const APR::internal::Vector6 fd = (field.embedding(lp, surface.point(lp)) - field.embedding(lm, surface.point(lm))) / (2.0 * h);
      EXPECT_LT((fd - J * dx).norm(), 1e-8 * std::max(1.0, fd.norm()));
    }
  }
}

// With an explicit embedding the energy is Eq. 7 itself and the force Eq. 8: the gradient
// the optimizer gets is exact.  Mapped back to positions (by Q_i for embedding steps) it
// must equal central differences of the total energy along the face plane.
TEST(Embedding6d, ForcesAreExactGradientsOfEq7)
{
  Mesh m;
  APR::make_icosphere(m, 1.0, 3);
  const Surface surface(m);
  const APR::Embedding_6d_metric_field<Mesh> field(m, 0.8);
  typedef APR::Embedding_6d_metric_field<Mesh> Field;
  // particles within a few sigma of each other near the north pole (a vertex of the
  // icosphere: the centre is moved off it, so that every particle is inside a face)
  std::vector<Vector3> pts;
  for(int k = 0; k < 7; ++k)
  {
    const double a = 0.9 * k, r = k == 0 ? 0.0 : 0.12;
    pts.push_back(Vector3(0.013 + r * std::cos(a), 0.021 + r * std::sin(a), 1.0).normalized());
  }
  auto emb = make_system<APR::Embedding_space_force, Field>(surface, field, 0.05);
  auto asph = make_system<APR::ASPH_force, Field>(surface, field, 0.05);
  const auto st = make_state(surface, emb, pts);
  std::vector<Vector3> g_emb, g_asph;
  emb.evaluate(st, g_emb);
  asph.evaluate(st, g_asph);
  const double h = 1e-6;
  std::size_t checked = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const Vector3 nf = st.normal[i];
    const Vector3 t1 = nf.unitOrthogonal(), t2 = nf.cross(t1);
    for(const Vector3& t : {t1, t2})
    {
      auto sp = st, sm = st;
      for(auto* q : {&sp, &sm})
      {
        const double sign = (q == &sp) ? 1.0 : -1.0;
        const Vector3 x = st.x[i] + sign * h * t;
        const auto proj = surface.project(K::Point_3(x[0], x[1], x[2]), st.location[i]);
        ASSERT_EQ(proj.second.first, st.location[i].first);   // still in the face plane
        q->x[i] = x;
        q->location[i] = proj.second;
        emb.update_metric(*q, i);
      }
      std::vector<Vector3> dummy;
      const double fd = (emb.evaluate(sp, dummy) - emb.evaluate(sm, dummy)) / (2.0 * h);
      const double from_emb = (st.root(i) * g_emb[i]).dot(t);
      EXPECT_NEAR(from_emb, fd, 1e-5 * std::max(1.0, std::abs(fd))) << "particle " << i;
      EXPECT_NEAR(g_asph[i].dot(t), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "particle " << i;
      if(std::abs(fd) > 1.0) ++checked;
    }
  }
  EXPECT_GE(checked, 7u);   // the particles do interact
}

// On a sphere of radius R with radial vertex normals, phi maps each face, affinely, to
// the face scaled by sqrt(1 + s^2 / R^2): the embedded area is the mesh's area times
// 1 + s^2 / R^2, and sigma = 0.3 sqrt(area / n) (Sec. 4.1).
TEST(Embedding6d, EmbeddedAreaOfSphere)
{
  Mesh m;
  APR::make_icosphere(m, 2.0, 4);
  double area = 0.0;
  for(auto f : faces(m)) area += CGAL::Polygon_mesh_processing::face_area(f, m);
  for(double s : {0.5, 2.0, 8.0})
  {
    const APR::Embedding_6d_metric_field<Mesh> field(m, s);
    CGAL::Anisotropic_particle_remesher<Mesh, APR::Embedding_6d_metric_field<Mesh> > r(m, field);
    r.initialize_particles(1000, CGAL::parameters::random_seed(1));
    // within the deviation of the vertex normals of PMP from the radial directions
    EXPECT_NEAR(r.embedded_area() / (area * (1.0 + s * s / 4.0)), 1.0, 0.002) << "s = " << s;
    EXPECT_NEAR(r.kernel_width(), 0.3 * std::sqrt(r.embedded_area() / 1000.0), 1e-12);
  }
  EXPECT_THROW(APR::Embedding_6d_metric_field<Mesh>(m, 0.0), APR::Bad_input_error);
  EXPECT_THROW(APR::Embedding_6d_metric_field<Mesh>(m, std::nan("")), APR::Bad_input_error);
}
