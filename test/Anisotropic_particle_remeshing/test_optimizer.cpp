// Tests of the particle optimizer (Algorithm 1): initialization density, the regular
// hexagonal pattern of Fig. 5 under strong uniform stretch, particles kept on the
// surface, energy decrease, determinism, and errors on bad input.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Planar_domain_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;
using APR::internal::Matrix3;

Mesh planar_rectangle(double w, double h, std::size_t nx, std::size_t ny)
{
  Mesh m;
  APR::make_planar_rectangle(m, w, h, nx, ny);
  return m;
}

// a closed surface: the unit sphere as a subdivided icosahedron (20 * 4^level triangles)
Mesh unit_sphere(int level)
{
  Mesh m;
  APR::make_icosphere(m, 1.0, std::size_t(level));
  return m;
}

Matrix3 planar_metric(double a, double b, double c) { return APR::internal::lift_planar_tensor(a, b, c); }

struct Recording_visitor
{
  std::vector<double> energies;
  std::function<void(const APR::Iteration_info&)> check;
  int stop_after = -1;
  bool on_iteration(const APR::Iteration_info& info)
  {
    energies.push_back(info.energy);
    if(check) check(info);
    return stop_after < 0 || info.iteration < stop_after;
  }
};

} // namespace

// Fig. 5 setting: the rectangle [0, 1/S] x [0, 1] with the uniform metric diag(S^2, 1)
// is the unit square in the embedding.  Away from the boundary the optimized particles
// form a regular hexagonal pattern: nearest-neighbour distances (in the metric) with a
// coefficient of variation below 0.05, and at least 85 % of the particles with exactly
// 6 neighbours within 1.3 times the median nearest-neighbour distance.
class Stretched_rectangle : public ::testing::TestWithParam<double> {};

TEST_P(Stretched_rectangle, HexagonalPattern)
{
  const double S = GetParam();
  const Mesh m = planar_rectangle(1.0 / S, 1.0, 40, 40);
  const APR::Uniform_metric_field metric(planar_metric(S * S, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, metric);
  r.initialize_particles(1000, CGAL::parameters::random_seed(7));
  const auto res = r.optimize(CGAL::parameters::number_of_iterations(120));
  EXPECT_LT(res.energy_final, res.energy_initial);

  std::vector<std::array<double, 2> > y;   // embedding coordinates
  for(const auto& p : r.particle_points()) y.push_back({{S * p.x(), p.y()}});
  const std::size_t n = y.size();
  auto dist = [&](std::size_t i, std::size_t j) { return std::hypot(y[i][0] - y[j][0], y[i][1] - y[j][1]); };
  std::vector<double> nn(n, std::numeric_limits<double>::max());
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
      if(i != j) nn[i] = std::min(nn[i], dist(i, j));
  std::vector<double> sorted = nn;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double median = sorted[n / 2];
  double sum = 0, sum2 = 0;
  std::size_t interior = 0, six = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(std::min({y[i][0], 1.0 - y[i][0], y[i][1], 1.0 - y[i][1]}) <= 0.15) continue;
    ++interior;
    sum += nn[i]; sum2 += nn[i] * nn[i];
    std::size_t k = 0;
    for(std::size_t j = 0; j < n; ++j)
      if(j != i && dist(i, j) < 1.3 * median) ++k;
    if(k == 6) ++six;
  }
  ASSERT_GT(interior, 400u);
  const double mean = sum / double(interior);
  const double cv = std::sqrt(std::max(0.0, sum2 / double(interior) - mean * mean)) / mean;
  std::cout << "S = " << S << ": iterations " << res.iterations << ", interior particles " << interior
            << ", nearest-neighbour CV " << cv << ", six neighbours " << double(six) / double(interior) << std::endl;
  EXPECT_LT(cv, 0.05) << "S = " << S;
  EXPECT_GE(double(six) / double(interior), 0.85) << "S = " << S;
  // the hexagonal spacing of n particles on the unit square is sqrt(2 / (sqrt(3) n))
  EXPECT_NEAR(median, std::sqrt(2.0 / (std::sqrt(3.0) * 1000.0)), 0.1 * median);
}

INSTANTIATE_TEST_SUITE_P(Optimizer, Stretched_rectangle, ::testing::Values(1.0, 10.0, 1000.0));

// Initialization with density proportional to sqrt(det M) (Sec. 4.2): on the unit
// square with the isotropic metric (1 + 3x) I, the expected fraction of particles in
// the strip [a, b] is the integral of (1 + 3x) over it divided by 2.5.  Stratified
// sampling keeps every count well within 3 binomial standard deviations.
TEST(Optimizer, InitializationFollowsMetricDensity)
{
  const Mesh m = planar_rectangle(1.0, 1.0, 50, 50);
  auto metric = APR::make_function_metric_field([](const K::Point_3& p)
  { const double r = 1.0 + 3.0 * p.x(); return planar_metric(r, 0.0, r); });
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> r(m, metric);
  const std::size_t n = 20000;
  r.initialize_particles(n, CGAL::parameters::random_seed(11));
  EXPECT_NEAR(r.embedded_area(), 2.5, 1e-12);
  const int strips = 5;
  std::vector<double> count(strips, 0.0);
  for(const auto& p : r.particle_points())
    count[std::min(strips - 1, int(p.x() * strips))] += 1.0;
  double chi2 = 0.0;
  for(int s = 0; s < strips; ++s)
  {
    const double a = double(s) / strips, b = double(s + 1) / strips;
    const double prob = ((b - a) + 1.5 * (b * b - a * a)) / 2.5;
    const double expected = prob * double(n);
    EXPECT_LT(std::abs(count[s] - expected), 3.0 * std::sqrt(expected * (1 - prob))) << "strip " << s;
    chi2 += (count[s] - expected) * (count[s] - expected) / expected;
  }
  EXPECT_LT(chi2, 13.28);   // chi-square with 4 degrees of freedom at p = 0.01
  // different seeds give different samples, the same seed the same one
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric)> r2(m, metric);
  r2.initialize_particles(n, CGAL::parameters::random_seed(11));
  EXPECT_EQ(r.particle_points(), r2.particle_points());
  r2.initialize_particles(n, CGAL::parameters::random_seed(12));
  EXPECT_NE(r.particle_points(), r2.particle_points());
}

// Every particle lies on the input surface after every iteration: the distance to the
// input triangles, by a brute-force closest-point query independent of the AABB tree,
// stays below 1e-9 of the bounding-box diagonal.  The non-monotone line search keeps
// every energy below the largest of the 5 before it (and of the initial energy).
TEST(Optimizer, ParticlesStayOnSurfaceAndEnergyDecreases)
{
  const Mesh m = unit_sphere(3);   // 1280 triangles
  std::vector<K::Triangle_3> tris;
  for(auto f : faces(m))
  {
    auto h = halfedge(f, m);
    tris.emplace_back(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
  }
  const double diag = 2.0 * std::sqrt(3.0);
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, metric);
  r.initialize_particles(300, CGAL::parameters::random_seed(5));
  Recording_visitor v;
  double worst = 0.0;
  int checked = 0;
  v.check = [&](const APR::Iteration_info& info)
  {
    for(const auto& x : *info.positions)
    {
      const K::Point_3 p(x[0], x[1], x[2]);
      double best = std::numeric_limits<double>::max();
      for(const auto& t : tris) best = std::min(best, CGAL::squared_distance(p, t));
      worst = std::max(worst, std::sqrt(best));
    }
    ++checked;
  };
  const auto res = r.optimize(APR::parameters::visitor(std::ref(v), CGAL::parameters::number_of_iterations(40)));
  EXPECT_EQ(checked, res.iterations);
  EXPECT_GE(res.iterations, 20);
  EXPECT_LT(worst, 1e-9 * diag);
  ASSERT_FALSE(v.energies.empty());
  std::vector<double> e = {res.energy_initial};
  e.insert(e.end(), v.energies.begin(), v.energies.end());
  for(std::size_t i = 1; i < e.size(); ++i)
  {
    const double bound = *std::max_element(e.begin() + (i >= 5 ? i - 5 : 0), e.begin() + i);
    EXPECT_LT(e[i], bound) << "iteration " << i;
  }
  EXPECT_LT(res.energy_final, 0.8 * res.energy_initial);
}

// The visitor can stop the run early.
TEST(Optimizer, VisitorStopsEarly)
{
  const Mesh m = unit_sphere(2);
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, metric);
  r.initialize_particles(200);
  Recording_visitor v;
  v.stop_after = 5;
  const auto res = r.optimize(APR::parameters::visitor(std::ref(v), CGAL::parameters::number_of_iterations(50)));
  EXPECT_EQ(res.iterations, 5);
  EXPECT_EQ(res.stop_reason, "visitor");
  EXPECT_EQ(v.energies.size(), 5u);
}

// The energy test stops a run that has stalled: at the stop, the lowest energy reached
// fell by at most energy_tolerance times its value over the last 10 iterations, and at
// no earlier iteration did it (the test looks at the best energy, not at the bumps of
// the non-monotone line search); without the test the same run goes on.
TEST(Optimizer, EnergyToleranceStopsAStalledRun)
{
  const Mesh m = unit_sphere(3);
  const APR::Uniform_metric_field metric;
  const double tol = 1e-4;
  auto run = [&](double tolerance, Recording_visitor& v)
  {
    CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, metric);
    r.initialize_particles(300, CGAL::parameters::random_seed(5));
    return r.optimize(APR::parameters::energy_tolerance(tolerance,
                        APR::parameters::visitor(std::ref(v), CGAL::parameters::number_of_iterations(300))));
  };
  Recording_visitor v;
  const auto res = run(tol, v);
  EXPECT_EQ(res.stop_reason, "energy");
  EXPECT_TRUE(res.converged);
  EXPECT_EQ(res.separated_particles, 0u);   // no relaxation run after the main one
  ASSERT_EQ(v.energies.size(), std::size_t(res.iterations));
  ASSERT_GT(res.iterations, 10);
  EXPECT_LT(res.iterations, 300);
  std::vector<double> best = {res.energy_initial};
  for(double e : v.energies) best.push_back(std::min(best.back(), e));
  const auto stalled = [&](std::size_t k) { return best[k - 10] - best[k] <= tol * std::abs(best[k]); };
  EXPECT_TRUE(stalled(best.size() - 1));
  for(std::size_t k = 10; k + 1 < best.size(); ++k)
    EXPECT_FALSE(stalled(k)) << "the run should have stopped at iteration " << k;
  EXPECT_EQ(res.energy_final, v.energies.back());
  std::cout << "energy test: stopped at iteration " << res.iterations << " (" << res.evaluations
            << " evaluations), energy " << res.energy_initial << " -> " << res.energy_final << std::endl;

  Recording_visitor w;
  const auto off = run(0.0, w);
  EXPECT_NE(off.stop_reason, "energy");
  EXPECT_GT(off.iterations, res.iterations);
  // the same iterations up to the stop
  ASSERT_GE(w.energies.size(), v.energies.size());
  for(std::size_t k = 0; k < v.energies.size(); ++k) EXPECT_EQ(w.energies[k], v.energies[k]);
}

// Same seed, same result; one thread and two threads agree bitwise, and so do the
// sequential and parallel instantiations.
TEST(Optimizer, DeterministicAndThreadIndependent)
{
  const Mesh m = unit_sphere(3);
  auto metric = APR::make_function_metric_field([](const K::Point_3& p)
  { Matrix3 M = Matrix3::Identity(); M(0, 0) = 1.0 + 4.0 * p.x() * p.x(); return M; });
  typedef decltype(metric) Metric;
  auto run = [&](int threads)
  {
    CGAL::Anisotropic_particle_remesher<Mesh, Metric, CGAL::Default, CGAL::Parallel_if_available_tag> r(m, metric);
    r.initialize_particles(2000, CGAL::parameters::random_seed(3));
    const auto res = r.optimize(APR::parameters::number_of_threads(threads, CGAL::parameters::number_of_iterations(15)));
    return std::make_pair(r.particle_points(), res.energy_final);
  };
  const auto a = run(1), b = run(2), c = run(1);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(a.first, c.first);
  CGAL::Anisotropic_particle_remesher<Mesh, Metric, CGAL::Default, CGAL::Sequential_tag> s(m, metric);
  s.initialize_particles(2000, CGAL::parameters::random_seed(3));
  const auto res = s.optimize(CGAL::parameters::number_of_iterations(15));
  EXPECT_EQ(s.particle_points(), a.first);
  EXPECT_EQ(res.energy_final, a.second);
}

// Bad input gives a clear error.
// The remesher keeps references to its mesh and metric field: temporaries, which would
// be destroyed at the end of the declaration, are refused at compile time.
typedef CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> Uniform_remesher;
static_assert(std::is_constructible<Uniform_remesher, const Mesh&, const APR::Uniform_metric_field&>::value, "");
static_assert(!std::is_constructible<Uniform_remesher, const Mesh&, APR::Uniform_metric_field&&>::value,
              "a temporary metric field must not bind");
static_assert(!std::is_constructible<Uniform_remesher, Mesh&&, const APR::Uniform_metric_field&>::value,
              "a temporary mesh must not bind");
static_assert(!std::is_constructible<Uniform_remesher, const Uniform_remesher::Surface_traits&,
                                     APR::Uniform_metric_field&&>::value, "a temporary metric field must not bind");

TEST(Optimizer, BadInputErrors)
{
  const Mesh m = planar_rectangle(1.0, 1.0, 4, 4);
  auto expect_error = [](auto&& f, const std::string& phrase)
  {
    try { f(); ADD_FAILURE() << "no error, expected: " << phrase; }
    catch(const APR::Bad_input_error& e)
    { EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what(); }
  };
  const APR::Uniform_metric_field good(planar_metric(1.0, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, good);
  expect_error([&] { r.initialize_particles(2); }, "number of vertices");
  expect_error([&] { r.initialize_particles(APR::maximal_number_of_particles + 1); }, "number of vertices");
  expect_error([&] { r.initialize_particles(10, APR::parameters::kernel_width_factor(-1.0)); }, "kernel width");

  const APR::Uniform_metric_field zero(Matrix3::Zero());
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> rz(m, zero);
  expect_error([&] { rz.initialize_particles(10); }, "not positive definite");

  const APR::Uniform_metric_field negative(planar_metric(1.0, 0.0, -1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> rn(m, negative);
  expect_error([&] { rn.initialize_particles(10); }, "not positive definite");

  auto nan_metric = APR::make_function_metric_field([](const K::Point_3& p)
  { return planar_metric(p.x() > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0, 0.0, 1.0); });
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(nan_metric)> rnan(m, nan_metric);
  expect_error([&] { rnan.initialize_particles(10); }, "not finite");

  auto skew = APR::make_function_metric_field([](const K::Point_3&)
  { Matrix3 M = planar_metric(1.0, 0.0, 1.0); M(0, 1) = 0.5; return M; });
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(skew)> rs(m, skew);
  expect_error([&] { rs.initialize_particles(10); }, "symmetric");

  const Mesh empty;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> re(empty, good);
  expect_error([&] { re.initialize_particles(10); }, "no faces");
}

// A planar domain, non-convex with a hole (the L-shape [0,2]^2 minus (1,2]^2, minus the
// square hole (1/4,3/4)^2, area 2.75): the particles stay in the domain, none enters the
// hole or the removed quadrant, and the planar model rejects a mesh with z != 0.
TEST(Optimizer, PlanarDomainWithHole)
{
  Mesh m;
  APR::make_planar_domain_with_hole(m, 1.0, 16);
  typedef APR::Planar_domain_traits<Mesh> Planar;
  const Planar domain(m);
  EXPECT_NEAR(domain.area(), 2.75, 1e-12);
  const APR::Uniform_metric_field metric(Planar::tensor(9.0, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field, Planar> r(domain, metric);
  r.initialize_particles(400, CGAL::parameters::random_seed(2));
  EXPECT_NEAR(r.embedded_area(), 3.0 * 2.75, 1e-10);
  r.optimize(CGAL::parameters::number_of_iterations(40));
  const double eps = 1e-9 * domain.bbox_diagonal();
  for(const auto& p : r.particle_points())
  {
    EXPECT_EQ(p.z(), 0.0);
    EXPECT_LT(std::sqrt(domain.squared_distance(p)), eps);
    const bool in_hole = p.x() > 0.25 + eps && p.x() < 0.75 - eps && p.y() > 0.25 + eps && p.y() < 0.75 - eps;
    const bool in_quadrant = p.x() > 1.0 + eps && p.y() > 1.0 + eps;
    EXPECT_FALSE(in_hole) << p;
    EXPECT_FALSE(in_quadrant) << p;
    EXPECT_GE(p.x(), -eps); EXPECT_LE(p.x(), 2.0 + eps);
    EXPECT_GE(p.y(), -eps); EXPECT_LE(p.y(), 2.0 + eps);
  }
  Mesh bent = m;
  bent.point(*vertices(bent).begin()) = K::Point_3(0, 0, 0.1);
  EXPECT_THROW(Planar{bent}, APR::Bad_input_error);
}

// Particles that coincide (projected onto the same convex corner) feel no Gaussian
// force and would stay together; the optimizer moves the extra ones apart and relaxes.
TEST(Optimizer, CoincidentParticlesAreSeparated)
{
  const Mesh m = unit_sphere(3);
  const APR::Uniform_metric_field metric;
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> r(m, metric);
  r.initialize_particles(200, CGAL::parameters::random_seed(4));
  std::vector<K::Point_3> pts = r.particle_points();
  pts[1] = pts[0]; pts[2] = pts[0]; pts[7] = pts[5];   // three groups' worth of duplicates
  r.set_particles(pts);
  const auto res = r.optimize(CGAL::parameters::number_of_iterations(20));
  EXPECT_EQ(res.separated_particles, 3u);
  const auto q = r.particle_points();
  double closest = std::numeric_limits<double>::max();
  for(std::size_t i = 0; i < q.size(); ++i)
    for(std::size_t j = i + 1; j < q.size(); ++j)
      closest = std::min(closest, std::sqrt(CGAL::squared_distance(q[i], q[j])));
  // 200 particles on the unit sphere: spacing about sqrt(8 pi / (sqrt 3 * 200)) = 0.27
  EXPECT_GT(closest, 0.05);
}

// The groups of coincident particles: all but one of each group, whatever their order,
// and nothing for points farther apart than the tolerance (a point with the same x but
// another y must not end the search of its group).
TEST(Optimizer, CoincidentGroupsAreFoundWhole)
{
  typedef Eigen::Vector3d V;
  const double tol = 1e-6;
  const V p(0.5, 0.1, 0.2), q(0.5 + 0.1 * tol, 0.3, 0.2);
  const std::vector<V> x = {p, V(0.4, 0, 0), p, q, p, q + V(0.5 * tol, 0, 0), V(0.5, 1.1, 0.2),
                            q + V(2 * tol, 0, 0), p + V(0, 0, 0.9 * tol)};
  const auto close = [&](std::size_t i, std::size_t j) { return (x[i] - x[j]).norm() <= tol; };
  const std::vector<std::size_t> extras = APR::internal::coincident_extras(x, tol, close);
  ASSERT_EQ(extras.size(), 4u);   // 3 of {0, 2, 4, 8}, 1 of {3, 5}
  std::vector<char> moved(x.size(), 0);
  for(std::size_t i : extras) moved[i] = 1;
  EXPECT_EQ(moved[0] + moved[2] + moved[4] + moved[8], 3);
  EXPECT_EQ(moved[3] + moved[5], 1);
  EXPECT_EQ(moved[1] + moved[6] + moved[7], 0);
}

namespace {
// A metric field designed from a scaling and a rotation (Sec. 2.1): Q = R S, M = Q^T Q.
struct Rotated_root_field
{
  typedef Eigen::Matrix3d Tensor;
  Tensor Q;
  template <typename L, typename P> Tensor operator()(const L&, const P&) const { return Q.transpose() * Q; }
  template <typename L, typename P> Tensor root(const L&, const P&) const { return Q; }
};
} // namespace

// With a given root Q = R S the optimizer uses Q in Eq. 21; a constant rotation R of the
// embedding changes nothing (L-BFGS only sees dot products), so the particles equal
// those of the metric S^2 with Q' = sqrt(M), up to rounding.
TEST(Optimizer, GivenRootEqualsSquareRootUpToRotation)
{
  const Mesh m = planar_rectangle(1.0, 1.0, 20, 20);
  const double c = std::cos(0.7), s = std::sin(0.7);
  Rotated_root_field rotated;
  rotated.Q << 3.0 * c, -s, 0.0,  3.0 * s, c, 0.0,  0.0, 0.0, 0.0;
  const APR::Uniform_metric_field plain(planar_metric(9.0, 0.0, 1.0));
  CGAL::Anisotropic_particle_remesher<Mesh, Rotated_root_field> a(m, rotated);
  CGAL::Anisotropic_particle_remesher<Mesh, APR::Uniform_metric_field> b(m, plain);
  a.initialize_particles(300, CGAL::parameters::random_seed(9));
  b.initialize_particles(300, CGAL::parameters::random_seed(9));
  EXPECT_NEAR(a.embedded_area(), 3.0, 1e-12);
  const auto ra = a.optimize(CGAL::parameters::number_of_iterations(15));
  const auto rb = b.optimize(CGAL::parameters::number_of_iterations(15));
  EXPECT_NEAR(ra.energy_final, rb.energy_final, 1e-8 * rb.energy_final);
  const auto pa = a.particle_points(), pb = b.particle_points();
  double worst = 0.0;
  for(std::size_t i = 0; i < pa.size(); ++i)
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(pa[i], pb[i])));
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(ra.energy_final, 0.9 * ra.energy_initial);

  // the pair force is the given root applied to v (Eq. 21 with Q = R S), not sqrt(M) v
  typedef APR::Triangle_mesh_surface_traits<Mesh> Surface;
  static_assert(APR::internal::Has_root<Rotated_root_field, Surface::Location, K::Point_3>::value, "");
  static_assert(!APR::internal::Has_root<APR::Uniform_metric_field, Surface::Location, K::Point_3>::value, "");
  const Surface surface(m);
  typedef APR::internal::Particle_system<Surface, Rotated_root_field, APR::Embedding_space_force,
                                         CGAL::Sequential_tag> System;
  System::Settings set;
  set.sigma = 1.0;
  const System sys(surface, rotated, set);
  System::State st;
  st.resize(2);
  st.x[0] = APR::internal::Vector3(0.5, 0.5, 0.0);
  st.x[1] = APR::internal::Vector3(0.6, 0.5, 0.0);
  for(std::size_t i = 0; i < 2; ++i)
    st.location[i] = surface.project(K::Point_3(st.x[i][0], st.x[i][1], 0.0)).second;
  sys.update_all_metrics(st);
  double e = 0.0;
  APR::internal::Vector3 g = APR::internal::Vector3::Zero();
  sys.accumulate_pair(st, 0, 1, e, g);
  const APR::internal::Vector3 v(0.1, 0.0, 0.0);
  const double w = std::exp(-(rotated.Q * v).squaredNorm() / 4.0);
  EXPECT_LT((g - w * (rotated.Q * v)).norm(), 1e-14);
  EXPECT_NEAR(e, w - std::exp(-25.0 / 4.0), 1e-15);
}

namespace {
// A circular field on the annulus 0.3 <= r <= 1 (the anisotropic part of the paper's
// Fig. 7-8): stretch 3 along the circles, Q = S R(x) with R(x) the rotation of the polar
// frame at x (rows: the tangent of the circle, the radial direction) and S = diag(4, 12),
// so the rotation of the embedding varies over the domain.  `use_root` says whether the
// field offers root() (the designed Q = S R) or only M = Q^T Q (then Q' = sqrt(M)).
template <bool use_root>
struct Circular_field
{
  typedef Eigen::Matrix3d Tensor;
  static Tensor Q_at(double x, double y)
  {
    const double r = std::sqrt(x * x + y * y);
    const double c = x / r, s = y / r;
    Tensor Q = Tensor::Zero();
    Q(0, 0) = 4.0 * -s; Q(0, 1) = 4.0 * c;    // tangent row, scaled by s1 = 4
    Q(1, 0) = 12.0 * c; Q(1, 1) = 12.0 * s;   // radial row, scaled by s2 = 12
    return Q;
  }
  template <typename L, typename P> Tensor operator()(const L&, const P& p) const
  { const Tensor Q = Q_at(p.x(), p.y()); return Q.transpose() * Q; }
};
template <>
struct Circular_field<true> : Circular_field<false>
{
  template <typename L, typename P> Tensor root(const L&, const P& p) const { return Q_at(p.x(), p.y()); }
};

template <bool use_root>
APR::Mesh_quality remesh_annulus(const Mesh& m, std::size_t& vertices)
{
  typedef Circular_field<use_root> Field;
  typedef APR::Triangle_mesh_surface_traits<Mesh> Surface;
  static_assert(APR::internal::Has_root<Field, Surface::Location, K::Point_3>::value == use_root, "");
  const Field field;
  CGAL::Anisotropic_particle_remesher<Mesh, Field> r(m, field);
  r.initialize_particles(1500, CGAL::parameters::random_seed(3));
  r.optimize(CGAL::parameters::number_of_iterations(80));
  Mesh out;
  const auto st = r.extract_mesh(out);
  EXPECT_TRUE(st.valid) << st.failure;
  vertices = num_vertices(out);
  return APR::compute_mesh_quality(out, [&](Mesh::Vertex_index v) {
    const K::Point_3& p = out.point(v);
    return field(0, p); });
}
} // namespace

// Paper Fig. 8: with a rotation field that varies over the domain, the designed root
// Q = S R and Q' = sqrt(M) give meshes of very close quality (both conform to M).
TEST(Optimizer, DesignedRootAndSquareRootGiveCloseQuality)
{
  Mesh m;
  APR::make_planar_annulus(m, 0.3, 1.0, 24, 160);
  std::size_t na = 0, nb = 0;
  const APR::Mesh_quality qa = remesh_annulus<true>(m, na);
  const APR::Mesh_quality qb = remesh_annulus<false>(m, nb);
  std::cout << "designed root Q = S R: G_avg " << qa.G_avg << ", theta_avg " << qa.theta_avg_deg
            << ", G_area std " << qa.G_area_std << "; Q' = sqrt(M): G_avg " << qb.G_avg << ", theta_avg "
            << qb.theta_avg_deg << ", G_area std " << qb.G_area_std << std::endl;
  EXPECT_EQ(na, 1500u);
  EXPECT_EQ(nb, 1500u);
  // both conform to the metric ...
  EXPECT_GT(qa.G_avg, 0.85);
  EXPECT_GT(qb.G_avg, 0.85);
  // ... and are close to each other (paper: "very close")
  EXPECT_LT(std::abs(qa.G_avg - qb.G_avg), 0.02);
  EXPECT_LT(std::abs(qa.theta_avg_deg - qb.theta_avg_deg), 1.5);
  EXPECT_LT(std::abs(qa.G_area_std - qb.G_area_std), 0.05);
}
