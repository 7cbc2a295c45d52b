// Fig. 16 of Zhong et al. 2013 (issue 15): our particle optimization against the two
// earlier particle methods the paper compares with (Sec. 6.2), Bossen and Heckbert 1996
// ("A pliant method for anisotropic mesh generation") and Shimada et al. 1997
// ("Anisotropic triangulation of parametric surfaces via close packing of ellipsoidal
// bubbles"), each with its population control.  The two baselines live here, in the
// benchmark, not in the package's public API.
//
//   particle_baselines --stretch A B --vertices N [--seed S] [--max-iterations K]
//                      [--tau T] [--window W] [--grid G] [--methods ours,bossen,shimada]
//                      [--out PREFIX] [--no-curves]
//
// The setting (the paper gives the range of Stretch(x), the particle count, "the same
// random initialization" and nothing else): the unit square [0,1]^2 with
// M(x) = diag(Stretch(x)^2, 1), Stretch(x) = A (B/A)^x (the exponential profile of the
// Fig. 4 input of this benchmark, paper_inputs.py fig4: Stretch(0) = A, Stretch(1) = B).
// The paper's 340 particles for [1, 3.95] come from |Omega-bar| = int sqrt(det M) divided
// by the area of one particle; the same N particles of our sampling (density
// sqrt(det M), Sec. 4.2, seed S) start all three methods.  The target spacing of the
// baselines is the edge h of the equilateral triangle of area |Omega-bar| / (2 N) in the
// metric (the hexagonal packing of N particles): (sqrt(3) / 2) h^2 = |Omega-bar| / N.
// The border: Bossen and Heckbert and Shimada et al. mesh the border first (vertices, then
// edges, then the interior); here, as for ours without feature curves (the paper's
// method), the particles of the baselines are only kept in the square (clamped to it), the
// border is not sampled first.
//
// One convergence rule for the three (the paper states none): a method has converged at
// iteration K for the tolerance T when, in each of the W iterations ending at K (default
// 10), no particle moved more than T times h, the move measured in the metric at its new
// position, sqrt(dx^T M dx), and the population did not change.  --tau T1,T2,... gives
// several tolerances (default 0.01, 0.003, 0.001): the methods do not depend on it, so one
// run reports where each one is met, measures the quality there, and stops at the
// tightest (or at --max-iterations, default 20,000).  Times are the method's own
// single-threaded wall time to K (our optimizer with number_of_threads(1), its setup
// included; the common initialization is not counted); the quality measures are not timed.
//
// Quality, the same way for all three (the Sec. 4.5 measures of mesh_quality.h): the
// particles are given to a remesher (initial_points) and its extract_mesh() builds the
// dual of their anisotropic Voronoi diagram restricted to the square, without the
// post-pass (post_pass(false): the particles' own placement, no flips or smoothing);
// compute_output_quality() measures it in the metric.  The curves sample this at
// iterations 1-5 and then every factor ~1.2, and at the stop.
//
// Output: one line per method and tolerance on stdout, key=value (method, stretch_min,
// stretch_max, n_initial, tau, window, converged, iterations, time_s, particles (at the
// stop), valid, vertices (of the measured mesh), G_min, G_avg, theta_min, theta_avg,
// pct_below_30, G_area_std), and, unless --no-curves, PREFIX_METHOD.tsv: one row per
// iteration (iteration, time_s, max_move (in units of h), particles, and at the
// sampled iterations G_avg, theta_min, pct_below_30, G_area_std; '-' elsewhere) and
// PREFIX_METHOD.off, the measured mesh where the run stopped.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <CGAL/Anisotropic_particle_remesher.h>
#include <CGAL/Anisotropic_particle_remeshing/Analytic_surfaces.h>
#include <CGAL/Anisotropic_particle_remeshing/Function_metric_field.h>
#include <CGAL/Anisotropic_particle_remeshing/Planar_domain_traits.h>
#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
namespace APR = CGAL::Anisotropic_particle_remeshing;
typedef APR::Planar_domain_traits<Mesh>                     Domain;
typedef std::array<double, 2>                               Vec2;
typedef std::chrono::steady_clock                           Clock;

static double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// M(x) = diag(Stretch(x)^2, 1), Stretch(x) = A (B/A)^x
struct Field
{
  double a = 1.0, ln_q = 0.0;
  double stretch(double x) const { return a * std::exp(ln_q * x); }
  // int_0^x Stretch: (x, y) -> (U(x), y) is an isometry of this metric onto a rectangle
  double U(double x) const { return ln_q == 0.0 ? a * x : a * (std::exp(ln_q * x) - 1.0) / ln_q; }
  double area() const { return U(1.0); }   // |Omega-bar| = int sqrt(det M)
  double length(double x, double dx, double dy) const
  {
    const double s = stretch(x);
    return std::sqrt(s * s * dx * dx + dy * dy);
  }
};

struct Settings
{
  double A = 1.0, B = 3.95;
  std::size_t n = 340;
  unsigned int seed = 1;
  int max_iterations = 20000;
  std::vector<double> taus = {0.01, 0.003, 0.001};
  int window = 10;
  std::size_t grid = 32;
  std::string methods = "ours,bossen,shimada";
  std::string out = "fig16";
  bool curves = true;
  double bh_omega = 0.2, sh_dt = 0.3;   // --bh-omega, --sh-dt: the baselines' step sizes
};

struct Quality
{
  bool valid = false;
  std::size_t vertices = 0;
  double G_min = 0, G_avg = 0, theta_min = 0, theta_avg = 0, pct30 = 0, garea_std = 0;
};

struct Row
{
  int iteration = 0;
  double time_s = 0, max_move = 0;
  std::size_t particles = 0;
  bool has_q = false;
  Quality q;
};

// the rule of the header: W calm iterations in a row
struct Convergence
{
  double tau;
  int window;
  int calm = 0;
  bool step(double max_move, bool population_changed)
  {
    calm = (max_move < tau && !population_changed) ? calm + 1 : 0;
    return calm >= window;
  }
};

static bool sampled(int it)
{
  if(it <= 5) return true;
  int k = 5;
  while(k < it) k = std::max(k + 1, int(std::ceil(k * 1.2)));
  return k == it;
}

// the problem: the domain, its metric (a lambda for the library) and the measures
struct Problem
{
  Settings set;
  Field field;
  double h = 0;
  Mesh square;

  auto metric() const
  {
    const Field f = field;
    return APR::make_function_metric_field([f](const K::Point_3& p)
    {
      const double s = f.stretch(std::min(1.0, std::max(0.0, p.x())));
      return Domain::tensor(s * s, 0.0, 1.0);
    });
  }

  // largest move of the iteration in units of h, in the metric at the new position
  double max_move(const std::vector<Vec2>& before, const std::vector<Vec2>& after) const
  {
    double m = 0;
    for(std::size_t i = 0; i < before.size() && i < after.size(); ++i)
      m = std::max(m, field.length(after[i][0], after[i][0] - before[i][0], after[i][1] - before[i][1]));
    return m / h;
  }

  Quality measure(const std::vector<Vec2>& x, Mesh* keep = nullptr) const
  {
    Quality q;
    const auto m = metric();
    const Domain domain(square);
    std::vector<K::Point_3> pts;
    pts.reserve(x.size());
    for(const Vec2& p : x) pts.emplace_back(p[0], p[1], 0.0);
    try
    {
      CGAL::Anisotropic_particle_remesher<Mesh, decltype(m), Domain> r(domain, m);
      r.initialize_particles(pts.size(), APR::parameters::initial_points(pts, APR::parameters::number_of_threads(1)));
      Mesh out;
      const auto st = r.extract_mesh(out, APR::parameters::post_pass(false, APR::parameters::number_of_threads(1)));
      if(!st.valid) return q;
      const APR::Mesh_quality mq = APR::compute_output_quality(out, r);
      q.valid = true;
      q.vertices = num_vertices(out);
      q.G_min = mq.G_min; q.G_avg = mq.G_avg; q.theta_min = mq.theta_min_deg; q.theta_avg = mq.theta_avg_deg;
      q.pct30 = mq.percent_min_angle_below_30; q.garea_std = mq.G_area_std;
      if(keep) *keep = out;
    }
    catch(const std::exception& e) { std::fprintf(stderr, "particle_baselines: measure: %s\n", e.what()); }
    return q;
  }
};

// ---- the Delaunay neighbours of both baselines ---------------------------------------------
// Both baselines take their neighbours from a triangulation of the current points (Bossen
// and Heckbert: the edges of their anisotropic Delaunay mesh; Shimada et al.: the bubbles
// within reach of the force, here the Delaunay adjacency).  For this metric the map (x, y) -> (U(x), y) is an isometry,
// so the Euclidean Delaunay triangulation of the mapped points is the exact Delaunay
// triangulation in the metric.  Points that coincide after a clamp to the border are
// merged (the second one is dropped), which counts as a population change.
typedef CGAL::Triangulation_vertex_base_with_info_2<unsigned int, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb>                    Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds>                       DT;

struct Edge
{
  unsigned first, second;
  int k1, k2;   // the vertices opposite the edge in its two triangles (-1: the outside)
};

static bool delaunay_edges(const Field& f, std::vector<Vec2>& x, std::vector<Edge>& edges,
                           std::vector<Vec2>* v = nullptr)
{
  std::vector<std::pair<K::Point_2, unsigned int>> pts;
  pts.reserve(x.size());
  for(unsigned i = 0; i < x.size(); ++i) pts.emplace_back(K::Point_2(f.U(x[i][0]), x[i][1]), i);
  DT dt(pts.begin(), pts.end());
  bool merged = false;
  if(dt.number_of_vertices() < x.size())
  {
    std::vector<char> kept(x.size(), 0);
    for(auto vh = dt.finite_vertices_begin(); vh != dt.finite_vertices_end(); ++vh) kept[vh->info()] = 1;
    std::vector<unsigned> renumber(x.size(), 0);
    std::vector<Vec2> nx, nv;
    for(unsigned i = 0; i < x.size(); ++i)
      if(kept[i]) { renumber[i] = unsigned(nx.size()); nx.push_back(x[i]); if(v) nv.push_back((*v)[i]); }
    for(auto vh = dt.finite_vertices_begin(); vh != dt.finite_vertices_end(); ++vh) vh->info() = renumber[vh->info()];
    x.swap(nx);
    if(v) v->swap(nv);
    merged = true;
  }
  edges.clear();
  for(auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
  {
    const auto a = e->first->vertex(e->second), b = dt.mirror_vertex(e->first, e->second);
    edges.push_back({e->first->vertex(DT::cw(e->second))->info(), e->first->vertex(DT::ccw(e->second))->info(),
                     dt.is_infinite(a) ? -1 : int(a->info()), dt.is_infinite(b) ? -1 : int(b->info())});
    if(edges.back().first > edges.back().second) std::swap(edges.back().first, edges.back().second);
  }
  // in the order of the particles: the greedy passes of the population controls must not
  // depend on the insertion order, which CGAL's spatial sort draws at random
  std::sort(edges.begin(), edges.end(), [](const Edge& p, const Edge& q)
            { return p.first != q.first ? p.first < q.first : p.second < q.second; });
  return merged;
}

// a split of edge e puts a particle at its midpoint; both baselines refuse it when the
// midpoint is closer than min_h h (in the metric) to another particle: near the border
// the triangulation has flat triangles whose long edge has a particle next to its
// midpoint (not always a neighbour of its ends), and splitting it would only make a pair
// to collapse (a cycle of split and collapse, which we saw when checking the neighbours
// only).  A scan of all particles: splits are few.
static bool split_is_useful(const Field& f, double h, const std::vector<Vec2>& x, const Edge& e, double min_h)
{
  const Vec2 m{{0.5 * (x[e.first][0] + x[e.second][0]), 0.5 * (x[e.first][1] + x[e.second][1])}};
  for(std::size_t k = 0; k < x.size(); ++k)
    if(k != e.first && k != e.second && f.length(m[0], m[0] - x[k][0], m[1] - x[k][1]) < min_h * h) return false;
  return true;
}

static std::vector<std::vector<unsigned>> neighbours(std::size_t n, const std::vector<Edge>& edges)
{
  std::vector<std::vector<unsigned>> nb(n);
  for(const Edge& e : edges) { nb[e.first].push_back(e.second); nb[e.second].push_back(e.first); }
  return nb;
}

static void clamp(Vec2& p, Vec2* v = nullptr)
{
  for(int k = 0; k < 2; ++k)
  {
    if(p[k] < 0.0) { p[k] = 0.0; if(v) (*v)[k] = 0.0; }
    if(p[k] > 1.0) { p[k] = 1.0; if(v) (*v)[k] = 0.0; }
  }
}

// ---- Bossen and Heckbert 1996 ---------------------------------------------------------------
// Smoothing: each vertex moves by omega sum_j f(r_ij) (x_i - x_j) over its mesh edges, with
// the paper's f(r) = (1 - r^4) exp(-r^4) (repulsive below r = 1, weakly attractive above)
// and r the edge length in the metric (taken at the edge's midpoint) divided by h; the
// force is cut off at r = 1.5 (where f = -0.026).  Population control after every
// retriangulation, by edge: an edge longer than 1.5 h is split at its midpoint (unless
// the midpoint is within 0.6 h of another particle, split_is_useful()), an
// edge shorter than 0.5 h collapsed to its midpoint, a vertex taking part in one
// operation per pass (the cut-off, these thresholds and omega = 0.2 are our choice: the
// Zhong et al. paper gives only f).
struct Bossen_heckbert
{
  const Problem& P;
  double omega = 0.2, split = 1.5, collapse = 0.5, cutoff = 1.5, split_room = 0.6;
  std::vector<Vec2> x;
  std::vector<Edge> edges;

  double edge_r(unsigned i, unsigned j) const
  {
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
    return P.field.length(0.5 * (x[i][0] + x[j][0]), dx, dy) / P.h;
  }
  // one iteration; returns whether the population changed, *move the largest move / h
  bool iterate(double* move)
  {
    bool changed = delaunay_edges(P.field, x, edges);
    std::vector<char> touched(x.size(), 0), removed(x.size(), 0);
    std::vector<Vec2> added;
    for(const auto& e : edges)
    {
      const unsigned i = e.first, j = e.second;
      if(touched[i] || touched[j]) continue;
      const double r = edge_r(i, j);
      if((r > split && split_is_useful(P.field, P.h, x, e, split_room)) || r < collapse)
      {
        added.push_back({{0.5 * (x[i][0] + x[j][0]), 0.5 * (x[i][1] + x[j][1])}});
        touched[i] = touched[j] = 1;
        if(r < collapse) removed[i] = removed[j] = 1;
      }
    }
    if(!added.empty())
    {
      std::vector<Vec2> nx;
      for(std::size_t i = 0; i < x.size(); ++i) if(!removed[i]) nx.push_back(x[i]);
      nx.insert(nx.end(), added.begin(), added.end());
      x.swap(nx);
      delaunay_edges(P.field, x, edges);
      changed = true;
    }
    std::vector<Vec2> d(x.size(), Vec2{{0.0, 0.0}});
    for(const auto& e : edges)
    {
      const unsigned i = e.first, j = e.second;
      const double r = edge_r(i, j);
      if(r >= cutoff) continue;
      const double r4 = r * r * r * r, f = omega * (1.0 - r4) * std::exp(-r4);
      for(int k = 0; k < 2; ++k)
      {
        const double dk = f * (x[i][k] - x[j][k]);
        d[i][k] += dk;
        d[j][k] -= dk;
      }
    }
    const std::vector<Vec2> before = x;
    for(std::size_t i = 0; i < x.size(); ++i) { x[i][0] += d[i][0]; x[i][1] += d[i][1]; clamp(x[i]); }
    *move = P.max_move(before, x);
    return changed;
  }
};

// ---- Shimada et al. 1997 ----------------------------------------------------------------------
// Ellipsoidal bubbles: bubble i is the ellipse (y - x_i)^T M(x_i) (y - x_i) <= (h/2)^2, its
// radius along the unit direction u is r_i(u) = (h/2) / sqrt(u^T M(x_i) u).  Between
// Delaunay-adjacent bubbles at distance l, with l0 = r_i(u) + r_j(u) and w = l / l0, the
// bounded cubic inter-bubble force of Shimada and Gossard 1995 / Shimada et al. 1997:
//   f(w) = k0 l0 (5/4 w^3 - 19/8 w^2 + 9/8)  for 0 <= w <= 1.5, 0 beyond
// (f(1) = 0 the stable distance, df/dl = -k0 there, f'(0) = 0, f(1.5) = 0; repulsive
// below 1, attractive between 1 and 1.5).  The bubbles move by the second-order system
// m x'' + c x' = sum f u, m = 1, k0 = 1, c = 2 sqrt(3 m k0) (the critical damping of a
// bubble among six neighbours, whose stiffness along one direction is about 3 k0), here
// integrated by semi-implicit Euler with dt = 0.3 (Shimada used fourth-order Runge-Kutta:
// one force evaluation per iteration here instead of four; our choice of integrator and
// constants).  Population control every 10 iterations (the bubble "population check"):
// the overlapping ratio of bubble i is sum_j max(0, 1 - w_ij) over its neighbours; the
// bubbles above 1 are deleted, the most overlapping first, none next to a deleted one;
// a bubble is added at rest at the midpoint of every edge with w > 1.6 (a gap that
// would hold a bubble; not within 0.6 h of another particle, split_is_useful()), each
// bubble taking part in one such operation per check (thresholds our choice).
struct Shimada
{
  const Problem& P;
  double k0 = 1.0, mass = 1.0, damping = 2.0 * std::sqrt(3.0), dt = 0.3;
  int check_every = 10;
  double delete_overlap = 1.0, add_gap = 1.6, split_room = 0.6;
  std::vector<Vec2> x, v;
  std::vector<Edge> edges;
  int it = 0;

  double radius(const Vec2& p, double ux, double uy) const { return 0.5 * P.h / P.field.length(p[0], ux, uy); }
  // w_ij and the unit direction from j to i
  double w(unsigned i, unsigned j, double* l0, double* ux, double* uy) const
  {
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], l = std::sqrt(dx * dx + dy * dy);
    if(l == 0.0) { *ux = 1.0; *uy = 0.0; *l0 = radius(x[i], 1.0, 0.0) + radius(x[j], 1.0, 0.0); return 0.0; }
    *ux = dx / l; *uy = dy / l;
    *l0 = radius(x[i], *ux, *uy) + radius(x[j], *ux, *uy);
    return l / *l0;
  }
  bool population_check()
  {
    std::vector<double> overlap(x.size(), 0.0);
    for(const auto& e : edges)
    {
      double l0, ux, uy;
      const double o = std::max(0.0, 1.0 - w(e.first, e.second, &l0, &ux, &uy));
      overlap[e.first] += o;
      overlap[e.second] += o;
    }
    const auto nb = neighbours(x.size(), edges);
    std::vector<unsigned> order(x.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return overlap[a] > overlap[b]; });
    std::vector<char> touched(x.size(), 0), removed(x.size(), 0);
    bool changed = false;
    for(unsigned i : order)
    {
      if(overlap[i] <= delete_overlap) break;
      if(touched[i]) continue;
      removed[i] = touched[i] = 1;
      for(unsigned j : nb[i]) touched[j] = 1;
      changed = true;
    }
    std::vector<Vec2> added;
    for(const auto& e : edges)
    {
      if(touched[e.first] || touched[e.second]) continue;
      double l0, ux, uy;
      if(w(e.first, e.second, &l0, &ux, &uy) > add_gap && split_is_useful(P.field, P.h, x, e, split_room))
      {
        added.push_back({{0.5 * (x[e.first][0] + x[e.second][0]), 0.5 * (x[e.first][1] + x[e.second][1])}});
        touched[e.first] = touched[e.second] = 1;
        changed = true;
      }
    }
    if(!changed) return false;
    std::vector<Vec2> nx, nv;
    for(std::size_t i = 0; i < x.size(); ++i) if(!removed[i]) { nx.push_back(x[i]); nv.push_back(v[i]); }
    for(const Vec2& p : added) { nx.push_back(p); nv.push_back({{0.0, 0.0}}); }
    x.swap(nx);
    v.swap(nv);
    delaunay_edges(P.field, x, edges, &v);
    return true;
  }
  bool iterate(double* move)
  {
    if(v.size() != x.size()) v.assign(x.size(), Vec2{{0.0, 0.0}});
    ++it;
    bool changed = delaunay_edges(P.field, x, edges, &v);
    if(it % check_every == 0) changed = population_check() || changed;
    std::vector<Vec2> F(x.size(), Vec2{{0.0, 0.0}});
    for(const auto& e : edges)
    {
      double l0, ux, uy;
      const double ww = w(e.first, e.second, &l0, &ux, &uy);
      if(ww >= 1.5) continue;
      const double f = k0 * l0 * (1.25 * ww * ww * ww - 2.375 * ww * ww + 1.125);
      F[e.first][0] += f * ux;  F[e.first][1] += f * uy;
      F[e.second][0] -= f * ux; F[e.second][1] -= f * uy;
    }
    const std::vector<Vec2> before = x;
    for(std::size_t i = 0; i < x.size(); ++i)
    {
      for(int k = 0; k < 2; ++k)
      {
        v[i][k] += dt * (F[i][k] - damping * v[i][k]) / mass;
        x[i][k] += dt * v[i][k];
      }
      clamp(x[i], &v[i]);
    }
    *move = P.max_move(before, x);
    return changed;
  }
};

// ---- one method's run, recorded the same way for the three -----------------------------------
// where the rule fired for one tolerance (or where the run ended, converged = false)
struct Stop
{
  double tau = 0;
  bool converged = false;
  int iteration = 0;
  double time_s = 0;
  std::size_t particles = 0;
  Quality q;
};

struct Run
{
  std::string method;
  std::vector<Row> rows;
  std::vector<Stop> stops;   // one per tolerance, the loosest first
  std::vector<Vec2> final_x; // the particles where the run stopped
};

// The rule for every tolerance of --tau on the same run (a method does not depend on the
// tolerance, only where it stops): each fires at its own iteration, where the quality is
// measured; the run stops when the tightest one fired.
struct Recorder
{
  const Problem* P;
  Run* run;
  std::vector<Convergence> conv;
  int iteration = 0;

  Recorder(const Problem& p, Run& r) : P(&p), run(&r)
  {
    for(double t : p.set.taus) { conv.push_back(Convergence{t, p.set.window}); Stop s; s.tau = t; r.stops.push_back(s); }
  }
  // one iteration done; returns true when the run must stop
  bool record(double time_s, double move, bool changed, const std::vector<Vec2>& x)
  {
    ++iteration;
    Row w;
    w.iteration = iteration; w.time_s = time_s; w.max_move = move; w.particles = x.size();
    bool all = true, measured = false;
    for(std::size_t k = 0; k < conv.size(); ++k)
    {
      Stop& s = run->stops[k];
      if(s.converged) continue;
      if(conv[k].step(move, changed))
      {
        s.converged = true; s.iteration = iteration; s.time_s = time_s; s.particles = x.size();
        if(!measured) { w.q = P->measure(x); measured = w.has_q = true; }
        s.q = w.q;
      }
      else all = false;
    }
    const bool last = all || iteration >= P->set.max_iterations;
    if(!measured && (last || (P->set.curves && sampled(iteration)))) { w.q = P->measure(x); w.has_q = true; }
    if(last) run->final_x = x;
    if(last)
      for(Stop& s : run->stops)
        if(!s.converged) { s.iteration = iteration; s.time_s = time_s; s.particles = x.size(); s.q = w.q; }
    run->rows.push_back(w);
    return last;
  }
};

static void report(const Problem& P, const Run& r)
{
  for(const Stop& st : r.stops)
    std::printf("method=%s stretch_min=%g stretch_max=%g n_initial=%zu tau=%g window=%d converged=%d iterations=%d "
                "time_s=%.4f particles=%zu valid=%d vertices=%zu G_min=%.4f G_avg=%.4f theta_min=%.3f theta_avg=%.3f "
                "pct_below_30=%.4f G_area_std=%.4f\n",
                r.method.c_str(), P.set.A, P.set.B, P.set.n, st.tau, P.set.window, int(st.converged), st.iteration,
                st.time_s, st.particles, int(st.q.valid), st.q.vertices, st.q.G_min, st.q.G_avg, st.q.theta_min,
                st.q.theta_avg, st.q.pct30, st.q.garea_std);
  std::fflush(stdout);
  if(!P.set.curves) return;
  const std::string file = P.set.out + "_" + r.method + ".tsv";
  FILE* f = std::fopen(file.c_str(), "w");
  if(!f) { std::fprintf(stderr, "particle_baselines: cannot write %s\n", file.c_str()); return; }
  std::fprintf(f, "iteration\ttime_s\tmax_move\tparticles\tG_avg\ttheta_min\tpct_below_30\tG_area_std\n");
  for(const Row& w : r.rows)
  {
    if(w.has_q && w.q.valid)
      std::fprintf(f, "%d\t%.5f\t%.6g\t%zu\t%.5f\t%.4f\t%.4f\t%.5f\n", w.iteration, w.time_s, w.max_move,
                   w.particles, w.q.G_avg, w.q.theta_min, w.q.pct30, w.q.garea_std);
    else
      std::fprintf(f, "%d\t%.5f\t%.6g\t%zu\t-\t-\t-\t-\n", w.iteration, w.time_s, w.max_move, w.particles);
  }
  std::fclose(f);
  // the measured mesh where the run stopped, for the pictures of the report
  Mesh mesh;
  if(P.measure(r.final_x, &mesh).valid)
  {
    const std::string off = P.set.out + "_" + r.method + ".off";
    if(FILE* g = std::fopen(off.c_str(), "w"))
    {
      std::fprintf(g, "OFF\n%zu %zu 0\n", std::size_t(num_vertices(mesh)), std::size_t(num_faces(mesh)));
      for(Mesh::Vertex_index v : vertices(mesh))
        std::fprintf(g, "%.9g %.9g 0\n", CGAL::to_double(mesh.point(v).x()), CGAL::to_double(mesh.point(v).y()));
      for(Mesh::Face_index fc : faces(mesh))
      {
        std::fprintf(g, "3");
        for(Mesh::Vertex_index v : vertices_around_face(halfedge(fc, mesh), mesh)) std::fprintf(g, " %u", unsigned(v));
        std::fprintf(g, "\n");
      }
      std::fclose(g);
    }
  }
}

template <typename Method>
Run run_baseline(const Problem& P, const std::string& name, Method& m)
{
  Run r;
  r.method = name;
  Recorder rec(P, r);
  double t = 0;
  bool stop = false;
  while(!stop)
  {
    double move = 0;
    const auto t0 = Clock::now();
    const bool changed = m.iterate(&move);
    t += seconds(t0, Clock::now());
    stop = rec.record(t, move, changed, m.x);
  }
  return r;
}

// ours: the library's L-BFGS optimization, stopped by the same rule from a visitor
struct Ours_visitor
{
  const Problem* P;
  Recorder* rec;
  std::vector<Vec2> prev;
  double excluded = 0;   // the visitor's own time (moves, measures), not the method's
  bool done = false;

  bool on_iteration(const APR::Iteration_info& info)
  {
    const auto t0 = Clock::now();
    std::vector<Vec2> x;
    x.reserve(info.positions->size());
    for(const Eigen::Vector3d& p : *info.positions) x.push_back({{p[0], p[1]}});
    done = rec->record(info.elapsed - excluded, P->max_move(prev, x), x.size() != prev.size(), x);
    prev.swap(x);
    excluded += seconds(t0, Clock::now());
    return !done;
  }
};

template <typename Remesher>
Run run_ours(const Problem& P, Remesher& remesher, const std::vector<Vec2>& x0)
{
  Run r;
  r.method = "ours";
  Recorder rec(P, r);
  Ours_visitor vis{&P, &rec, x0};
  // the library's own stopping tests off (our rule stops it), the paper's settings otherwise
  const auto res = remesher.optimize(APR::parameters::visitor(std::ref(vis),
                        APR::parameters::number_of_threads(1,
                        APR::parameters::displacement_tolerance(0.0,
                        APR::parameters::gradient_tolerance(0.0,
                        CGAL::parameters::number_of_iterations(unsigned(P.set.max_iterations)))))));
  if(!vis.done)   // stopped by the library before the rule or the cap: the stops left are where it stopped
  {
    std::fprintf(stderr, "particle_baselines: ours stopped by the library (%s) at iteration %d\n",
                 res.stop_reason.c_str(), rec.iteration);
    const Quality q = P.measure(vis.prev);
    r.final_x = vis.prev;
    for(Stop& s : r.stops)
      if(!s.converged)
      {
        s.iteration = rec.iteration; s.particles = vis.prev.size(); s.q = q;
        s.time_s = r.rows.empty() ? 0.0 : r.rows.back().time_s;
      }
  }
  return r;
}

int main(int argc, char** argv)
{
  Problem P;
  Settings& s = P.set;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if(i + 1 >= argc) { std::fprintf(stderr, "particle_baselines: %s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if(a == "--stretch") { s.A = std::stod(next()); s.B = std::stod(next()); }
    else if(a == "--vertices") s.n = std::stoul(next());
    else if(a == "--seed") s.seed = unsigned(std::stoul(next()));
    else if(a == "--max-iterations") s.max_iterations = std::stoi(next());
    else if(a == "--tau")
    {
      s.taus.clear();
      const std::string v = next();
      for(std::size_t b = 0; b < v.size();)
      {
        const std::size_t e = std::min(v.find(',', b), v.size());
        s.taus.push_back(std::stod(v.substr(b, e - b)));
        b = e + 1;
      }
      std::sort(s.taus.begin(), s.taus.end(), std::greater<double>());
    }
    else if(a == "--window") s.window = std::stoi(next());
    else if(a == "--grid") s.grid = std::stoul(next());
    else if(a == "--methods") s.methods = next();
    else if(a == "--out") s.out = next();
    else if(a == "--no-curves") s.curves = false;
    else if(a == "--bh-omega") s.bh_omega = std::stod(next());
    else if(a == "--sh-dt") s.sh_dt = std::stod(next());
    else
    {
      std::fprintf(stderr, "usage: particle_baselines --stretch A B --vertices N [--seed S] [--max-iterations K]\n"
                           "       [--tau T] [--window W] [--grid G] [--methods ours,bossen,shimada] [--out PREFIX] [--no-curves]\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  if(!(s.A > 0 && s.B > 0) || s.taus.empty() || s.taus.back() <= 0 || s.n < 3 || s.window < 1 || s.max_iterations < 1) { std::fprintf(stderr, "particle_baselines: bad arguments\n"); return 2; }
  P.field.a = s.A;
  P.field.ln_q = std::log(s.B / s.A);
  P.h = std::sqrt(2.0 * P.field.area() / (std::sqrt(3.0) * double(s.n)));
  APR::make_planar_rectangle(P.square, 1.0, 1.0, s.grid, s.grid);

  // the common random initialization: our sampling, density sqrt(det M)
  const auto metric = P.metric();
  const Domain domain(P.square);
  CGAL::Anisotropic_particle_remesher<Mesh, decltype(metric), Domain> remesher(domain, metric);
  remesher.initialize_particles(s.n, APR::parameters::number_of_threads(1, CGAL::parameters::random_seed(s.seed)));
  std::vector<Vec2> x0;
  for(const auto& p : remesher.particle_points()) x0.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y())}});
  std::fprintf(stderr, "particle_baselines: Stretch in [%g, %g], |Omega-bar| = %.4f, %zu particles, h = %.5f\n",
               s.A, s.B, P.field.area(), s.n, P.h);

  const auto wants = [&](const char* m) { return ("," + s.methods + ",").find(std::string(",") + m + ",") != std::string::npos; };
  if(wants("ours")) report(P, run_ours(P, remesher, x0));
  if(wants("bossen")) { Bossen_heckbert b{P}; b.omega = s.bh_omega; b.x = x0; report(P, run_baseline(P, "bossen", b)); }
  if(wants("shimada")) { Shimada m{P}; m.dt = s.sh_dt; m.x = x0; report(P, run_baseline(P, "shimada", m)); }
  return 0;
}
