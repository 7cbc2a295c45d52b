// Tests of the tensor helpers, the pair energy (Eq. 12), the forces (Eq. 21, 24, 25),
// the embedded area (Eq. 26) and the kernel width (Sec. 4.1).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>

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
    sys.update_metric(st, i);
  }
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
