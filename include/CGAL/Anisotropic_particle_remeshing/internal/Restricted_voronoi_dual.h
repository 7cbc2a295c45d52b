// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_RESTRICTED_VORONOI_DUAL_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_RESTRICTED_VORONOI_DUAL_H

#include <CGAL/Anisotropic_particle_remeshing/Extraction_statistics.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Dual_builder.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Dual_mesh.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Dual_post_pass.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/Labelled_refinement.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Mesh generation (paper Sec. 4.3): the dual of the restricted anisotropic Voronoi
// diagram of the particles (Du and Wang's cells, Eq. 4), computed on a labelled
// refinement of the input (RVD_DUAL_NOTES.md, section 2), with topology control by
// particle insertion (Yan et al. 2009) and a metric post-pass (section 4).

/// Options of `restricted_voronoi_dual()`.
struct Dual_options
{
  /// rounds of particle insertion for topology control (closed-ball conditions); past
  /// them, as many again at most while the repair of flipped and degenerate triangles
  /// still makes progress: while the fewest of them that a round found (all of them, not
  /// only the issues it returns) was found in one of the last `stall_rounds` rounds.  A
  /// run that ends within the budget is the same; one that would fail there gets the
  /// rounds its insertions still use (CGAL's cheese, 4,000 vertices: its flipped triangles
  /// at the rims of its holes, 92 -> 17 from round 18 to 60 at 16 insertions a round, none
  /// after round 68; b9_mesh, whose input folds over at edges of 140 degrees and more, fails
  /// after 120 instead of 60)
  int max_topology_repairs = 60;
  int stall_rounds = 10;
  /// an insertion is put off to the next round when it is closer than this fraction of
  /// its distance to its own site to one made before it in the same round (corpus, 18
  /// runs with insertions: theta_min 3.5 -> 12.7 on camel 1,000 isotropic, 3.8 -> 12.7 on
  /// dino 4,000 isotropic, 3.1 -> 4.8 on dino 4,000 6D, none lower; with 1.0 or 2.0
  /// some were lower)
  double insertion_spacing = 0.5;
  /// metric edge flips and guarded smoothing after the dual is built
  bool post_pass = true;
  /// target number of refined faces per cell: input faces are bisected until the metric
  /// area of each is at most |Omega bar| / (n samples_per_cell) (Eq. 26), so that a cell
  /// holds about this many of them (PROTOTYPE_LESSONS.md, lesson 5: sized by the metric
  /// density, not by the input); input faces already finer are kept
  double samples_per_cell = 20.0;
  /// and until no small face spans a cell: its longest metric edge is at most this
  /// fraction of sqrt(|Omega bar| / n) (0.62 is the radius of a regular hexagonal cell)
  double max_edge_per_cell_size = 0.6;
  /// where the surface is flat, input faces thinner than this fraction of the longest
  /// refined edge (`max_edge_per_cell_size` cell sizes) in the metric are merged before
  /// the refinement (`Refined_surface::merge_flat_faces()`), so that its size follows the
  /// number of cells, not the input's; 0 disables it
  double flat_merge_width = 0.25;
  /// regions with fewer refined faces than this have their faces bisected (at most
  /// `max_refinement_rounds` times), for particles denser than the metric asks for
  /// (with 6, coarse regions caused 40 insertions on a 180 x 180 cyclide; with 15, none)
  std::size_t min_faces_per_region = 15;
  int max_refinement_rounds = 4;
  /// passes of metric edge flips (the first visits every edge, the next ones the edges
  /// near a flip); 0 disables flips
  int flip_passes = 8;
  /// smoothing iterations and the fraction of the way to the metric centroid moved per step
  int smoothing_iterations = 3;
  double smoothing_step = 0.5;
  /// a smoothing move may spread the metric areas of its star by this much per triangle
  /// (see `smooth_vertices()`); measured, one step at 0.002 on the benchmark cases: cyclide
  /// G_avg 0.905 -> 0.911 with G_area std 0.084 -> 0.088, ellipsoid G_area std
  /// 0.048 -> 0.055 (without the guard: 0.065)
  double smoothing_area_tolerance = 0.002;
  /// with features, the vertices of a star next to a feature whose smallest angle (in the
  /// metric, degrees) is below this move where it rises (`improve_worst_stars()`); 0
  /// disables it
  double worst_star_angle = 30.0;
  /// with features, a surface vertex whose star has a smallest angle below this (degrees)
  /// is relocated when a collapse raises it by `relocation_gain` (`relocate_crowded_vertices()`);
  /// 0 disables it
  double relocation_angle = 20.0;
  double relocation_gain = 5.0;
  std::size_t max_relocations = 200;
  /// refinement is abandoned (failure) beyond this number of small faces
  std::size_t max_refined_faces = 40000000;
};

/// What `restricted_voronoi_dual()` did (the public `Extraction_statistics`).
typedef Extraction_statistics Dual_statistics;

/// The loop of `restricted_voronoi_dual()` on a labelled refinement: checks the region
/// complex and the dual, and inserts particles (or refines) where a check fails.
template <class Refinement, class ConcurrencyTag>
class Restricted_voronoi_dual_builder
{
  typedef typename Refinement::Location Location;

public:
  Restricted_voronoi_dual_builder(Refinement& lr, const Dual_options& options, Dual_statistics& st)
    : m_lr(lr), m_options(options), m_st(st)
  {}

  /// labels, checks and repairs until the dual of the regions is valid; false on failure
  bool run(Dual_mesh& dm)
  {
    int repairs = 0, refinements = 0;
    for(;;)
    {
      std::vector<Dual_issue> issues;
      std::vector<int> insert_at, split, confine, relax;
      const int u = m_lr.first_unlabelled();
      const auto t0 = std::chrono::steady_clock::now();
      if(u >= 0)
      {
        issues.push_back(Dual_issue{m_lr.with_features() ? "a patch of the input holds no particle"
                                                         : "a connected component of the input holds no particle", {}});
        insert_at.push_back(u);
      }
      else
      {
        if(refinements < m_options.max_refinement_rounds && collect_small_regions(split))
        {
          m_st.time_dual += seconds_since(t0);
          if(!refine_locally(split)) return false;
          ++refinements;
          continue;
        }
        analyse_regions<ConcurrencyTag>(m_lr, m_rc);
        issues = m_rc.violations;
        if(issues.empty())
        {
          make_dual(dm);
          const std::vector<Location> locations = site_locations();
          issues = validate_dual<ConcurrencyTag>(dm, m_lr.input_topology(), site_components(), &m_lr.surface(), &locations);
          if(!issues.empty() && issues.front().geometric && dm.bad_triangles < m_fewest_bad)
          {
            m_fewest_bad = dm.bad_triangles;
            m_fewest_bad_round = repairs;
          }
        }
        m_st.time_dual += seconds_since(t0);
        if(issues.empty())
        {
          m_st.topology_repair_rounds = std::size_t(repairs);
          m_st.refinement_rounds = std::size_t(refinements);
          record_region_sizes();
          return true;
        }
#ifdef CGAL_ANISOTROPIC_PARTICLE_REMESHING_VERBOSE
        std::fprintf(stderr, "dual round %d: %zu issues, first: %s\n", repairs, issues.size(), issues.front().reason.c_str());
#endif
        for(const Dual_issue& issue : issues) choose_repair(issue, insert_at, split, confine, relax);
      }
      if(repairs >= m_options.max_topology_repairs && !still_repairing_flips(repairs))
      {
        m_st.failure = issues.front().reason + locate_failure(issues.front()) + " (after "
                       + std::to_string(repairs) + " rounds of topology repair)";
        return false;
      }
      ++repairs;
      if(!confine.empty())
      {
        std::sort(confine.begin(), confine.end());
        confine.erase(std::unique(confine.begin(), confine.end()), confine.end());
        m_st.confined_feature_particles = m_lr.confine_to_strips(confine);
      }
      if(!relax.empty())
      {
        std::sort(relax.begin(), relax.end());
        relax.erase(std::unique(relax.begin(), relax.end()), relax.end());
        m_st.relaxed_surface_particles += m_lr.move_sites_to_region_centroids(relax);
      }
      if(!repair(insert_at, split)) return false;
    }
  }

  // past the budget of rounds: whether the repair of flipped and degenerate triangles still
  // makes progress (`Dual_options::max_topology_repairs`), within twice the budget
  bool still_repairing_flips(int repairs) const
  {
    return m_fewest_bad_round >= 0 && repairs < 2 * m_options.max_topology_repairs
           && repairs - m_fewest_bad_round < m_options.stall_rounds;
  }

  // records where `issue` is (the mean of the particles it blames) and returns " near
  // (x, y, z)", or nothing if it blames nobody
  std::string locate_failure(const Dual_issue& issue)
  {
    if(issue.blame.empty()) return std::string();
    Vector3 c = Vector3::Zero();
    for(int s : issue.blame) c += m_lr.site(s);
    c /= double(issue.blame.size());
    m_st.failure_located = true;
    m_st.failure_point = {{c.x(), c.y(), c.z()}};
    char where[96];
    std::snprintf(where, sizeof(where), " near (%.6g, %.6g, %.6g)", c.x(), c.y(), c.z());
    return where;
  }

  std::vector<int> site_components() const
  {
    std::vector<int> c(m_lr.number_of_sites());
    for(std::size_t s = 0; s < c.size(); ++s) c[s] = m_lr.input_component(m_lr.parent(m_lr.site_face(int(s))));
    return c;
  }

  std::vector<Location> site_locations() const
  {
    std::vector<Location> l(m_lr.number_of_sites());
    for(std::size_t s = 0; s < l.size(); ++s) l[s] = m_lr.site_location(int(s));
    return l;
  }

  static double seconds_since(std::chrono::steady_clock::time_point t)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

private:
  // one round of topology control: new particles at `insert_at`, bisections of `split`
  bool repair(std::vector<int>& insert_at, const std::vector<int>& split)
  {
    const auto t0 = std::chrono::steady_clock::now();
    std::sort(insert_at.begin(), insert_at.end());
    insert_at.erase(std::unique(insert_at.begin(), insert_at.end()), insert_at.end());
    keep_insertions_apart(insert_at);
    // a particle inserted on a feature strip would be a surface particle on a curve:
    // refine there instead
    std::vector<int> split_more = split;
    insert_at.erase(std::remove_if(insert_at.begin(), insert_at.end(), [&](int t) {
      if(m_lr.fixed_label(t) < 0) return false;
      split_more.push_back(t);
      return true; }), insert_at.end());
    m_st.inserted_particles += m_lr.insert_sites_at(insert_at).size();
    m_st.time_labelling += seconds_since(t0);
    return split_more.empty() || refine_locally(split_more);
  }

  // drops the insertions of this round that are closer to one kept before them than
  // `insertion_spacing` times their distance to their own site (the next round sees
  // whether they are still needed): two particles inserted side by side in one round,
  // at the far ends of two neighbouring regions, make a needle
  void keep_insertions_apart(std::vector<int>& insert_at) const
  {
    const double f2 = m_options.insertion_spacing * m_options.insertion_spacing;   // distances are squared
    std::vector<int> kept;
    for(int t : insert_at)
    {
      bool near = false;
      for(std::size_t k = 0; k < kept.size() && !near; ++k)
        near = m_lr.face_distance(t, kept[k]) < f2 * m_lr.label_distance(t);
      if(!near) kept.push_back(t);
    }
    insert_at.swap(kept);
  }

  // faces of the regions smaller than the minimum size
  bool collect_small_regions(std::vector<int>& split) const
  {
    std::vector<std::size_t> faces(m_lr.number_of_sites(), 0);
    for(std::size_t t = 0; t < m_lr.number_of_triangles(); ++t) ++faces[m_lr.label(int(t))];
    for(std::size_t t = 0; t < m_lr.number_of_triangles(); ++t)
      if(faces[m_lr.label(int(t))] < m_options.min_faces_per_region)
        split.push_back(int(t));
    return !split.empty();
  }

  // bisects the faces of `split` and relabels the refined faces and their neighbours
  bool refine_locally(const std::vector<int>& split)
  {
    const auto t0 = std::chrono::steady_clock::now();
    m_lr.take_touched();
    if(!m_lr.split_each(split, m_options.max_refined_faces))
    {
      m_st.failure = m_lr.degenerate() ? "the refinement degenerated (vanishing metric or geometry)"
                                       : "the refinement needs more than max_refined_faces faces";
      return false;
    }
    std::vector<int> dirty = m_lr.take_touched();
    const std::size_t n = dirty.size();
    for(std::size_t i = 0; i < n; ++i)
      for(int k = 0; k < 3; ++k)
        if(m_lr.neighbor(dirty[i], k) >= 0) dirty.push_back(m_lr.neighbor(dirty[i], k) / 3);
    std::sort(dirty.begin(), dirty.end());
    dirty.erase(std::unique(dirty.begin(), dirty.end()), dirty.end());
    m_st.time_refinement += seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    m_lr.relabel(dirty);
    m_lr.make_labelled_strips_consistent();   // the splits gave new triangles their owners
    m_st.time_labelling += seconds_since(t1);
    return true;
  }

  // one particle in the blamed region farthest from its site, at its farthest face (a
  // region confined to its strips only if all are: insertions cannot reach its faces); the
  // curve of a feature particle blamed a second time is confined to its strips instead,
  // and the surface particles of a folded triangle at a feature move instead
  void choose_repair(const Dual_issue& issue, std::vector<int>& insert_at, std::vector<int>& split,
                     std::vector<int>& confine, std::vector<int>& relax)
  {
    if(m_lr.with_features() && relax_folded_particles(issue, relax)) return;
    if(m_lr.with_features() && confine_feature_particles(issue, confine)) return;
    if(issue.at_face >= 0 && !m_lr.holds_a_site(issue.at_face)) { insert_at.push_back(issue.at_face); return; }
    int r = -1;
    for(int pass = 0; pass < 2 && r < 0; ++pass)
      for(int s : issue.blame)
        if((pass == 1 || !m_lr.confined(s)) && (r < 0 || m_rc.farthest_distance[s] > m_rc.farthest_distance[r])) r = s;
    if(r < 0)   // nobody to blame: the region farthest from its site overall
      for(int s = 0; s < int(m_lr.number_of_sites()); ++s)
        if(r < 0 || m_rc.farthest_distance[s] > m_rc.farthest_distance[r]) r = s;
#ifdef CGAL_ANISOTROPIC_PARTICLE_REMESHING_VERBOSE
    std::fprintf(stderr, "  repair: blamed %d (patch %d, confined %d), farthest face %d (fixed %d, holds site %d)\n", r,
                 m_lr.site_patch(r), int(m_lr.confined(r)), m_rc.farthest_face[r],
                 m_rc.farthest_face[r] >= 0 ? m_lr.fixed_label(m_rc.farthest_face[r]) : -9,
                 m_rc.farthest_face[r] >= 0 ? int(m_lr.holds_a_site(m_rc.farthest_face[r])) : -9);
#endif
    if(m_rc.farthest_face[r] >= 0) insert_at.push_back(m_rc.farthest_face[r]);
    else split.push_back(m_lr.site_face(r));
  }

  // Near the features, insertions often cannot repair a region: a feature particle's region
  // reaches into the patches on both sides, so two of them, or one and a surface particle,
  // can meet on both sides of a curve or around its strip, and no particle can be inserted
  // on the strip itself (its triangles are fixed).  The curves of the feature particles
  // that an issue blames for the second time are confined to their strips: the surface
  // particles then take the patches up to the strips.  True if one was
  bool confine_feature_particles(const Dual_issue& issue, std::vector<int>& confine)
  {
    bool any = false;
    if(m_blamed.size() < m_lr.number_of_sites()) m_blamed.resize(m_lr.number_of_sites(), 0);
    for(int s : issue.blame)
    {
      if(m_lr.site_patch(s) >= 0 || m_lr.confined(s)) continue;
      if(++m_blamed[std::size_t(s)] < 2) continue;
      confine.push_back(s);
      any = true;
    }
    return any;
  }

  // A dual triangle with a feature particle folds when a surface particle lies too close to
  // the curve, for example between the chord of two curve particles and the curve: nothing
  // pushes a surface particle off a curve between two curve particles (their forces cancel
  // along the curve), and a particle inserted there folds again.  The surface particles of
  // the triangle move to the centroids of their cells (`move_sites_to_region_centroids()`),
  // away from the curve, each at most twice; true if one does
  bool relax_folded_particles(const Dual_issue& issue, std::vector<int>& relax)
  {
    if(!issue.geometric || issue.blame.size() != 3) return false;
    std::vector<int> movers;
    for(int s : issue.blame)
      if(m_lr.site_patch(s) >= 0) movers.push_back(s);
    if(movers.empty() || movers.size() == 3) return false;
    if(m_relaxed.size() < m_lr.number_of_sites()) m_relaxed.resize(m_lr.number_of_sites(), 0);
    bool any = false;
    for(int s : movers)
      if(m_relaxed[std::size_t(s)] < 2) { ++m_relaxed[std::size_t(s)]; relax.push_back(s); any = true; }
    return any;
  }

  void make_dual(Dual_mesh& dm)
  {
    const std::size_t ns = m_lr.number_of_sites();
    dm.points.resize(ns); dm.normals.resize(ns); dm.metrics.resize(ns);
    for(std::size_t s = 0; s < ns; ++s)
    {
      dm.points[s] = m_lr.site(int(s));
      dm.normals[s] = m_lr.site_normal(int(s));
      dm.metrics[s] = m_lr.site_metric(int(s));
    }
    if constexpr(Refinement::with_embedding)
    {
      dm.phi.resize(ns);
      for(std::size_t s = 0; s < ns; ++s) dm.phi[s] = m_lr.site_embedding(int(s));
    }
    if(m_lr.with_features())
    {
      dm.features = m_lr.feature_sites()->features;
      dm.feature_sites = m_lr.feature_sites();
      dm.patch.resize(ns);
      for(std::size_t s = 0; s < ns; ++s) dm.patch[s] = m_lr.site_patch(int(s));
      dm.feature_edges = m_lr.feature_edge_keys();
    }
    std::size_t j4 = 0;
    triangulate_polygons(m_rc, dm, j4);
    m_st.junctions_of_degree_4_or_more = j4;
  }

  void record_region_sizes()
  {
    m_st.refined_faces = m_lr.number_of_triangles();
    m_st.min_faces_per_region = m_rc.faces.empty() ? 0 : std::size_t(*std::min_element(m_rc.faces.begin(), m_rc.faces.end()));
    m_st.mean_faces_per_region = double(m_st.refined_faces) / double(std::max<std::size_t>(1, m_lr.number_of_sites()));
  }

  Refinement& m_lr;
  const Dual_options& m_options;
  Dual_statistics& m_st;
  Region_complex m_rc;
  std::vector<int> m_blamed;   // per site: how many issues blamed it (feature particles)
  std::vector<int> m_relaxed;  // per site: how many times it moved to its cell's centroid
  // the fewest flipped and degenerate triangles a round found, and that round (-1: none yet)
  std::size_t m_fewest_bad = std::numeric_limits<std::size_t>::max();
  int m_fewest_bad_round = -1;
};

/// the post-pass of RVD_DUAL_NOTES.md, section 4, on a valid dual `dm`; `dm` stays valid.
/// Flips and smoothing are checked together by the validation of the raw dual; when it
/// fails (typically a flip that the closest-point test of a thin part rejects), the
/// vertices of the offending triangles are frozen and the post-pass is redone from the
/// raw dual, a few times, so that one bad place does not cancel the post-pass everywhere
/// (camel, 4,000 vertices: the whole post-pass was undone before).  Without smoothing if
/// that is what breaks the checks; the raw dual as the last resort.
template <class ConcurrencyTag, class SurfaceTraits, class MetricField>
void post_pass(const SurfaceTraits& surface, const MetricField& metric, const Surface_topology& topology,
               const std::vector<int>& site_components, const Dual_options& options, Dual_mesh& dm,
               std::vector<typename SurfaceTraits::Location>& locations, Dual_statistics& st)
{
  const Dual_mesh raw = dm;
  const std::vector<typename SurfaceTraits::Location> raw_locations = locations;
  auto issues = [&]() {
    return validate_dual<ConcurrencyTag>(dm, topology, site_components, &surface, &locations); };
  std::vector<char> frozen(raw.points.size(), 0);
  const int attempts = 4;
  for(int attempt = 0; attempt < attempts; ++attempt)
  {
    dm = raw;
    dm.junction_faces.clear();   // flips and moves break the triangle-junction link
    locations = raw_locations;
    const Surface_flip_guard<SurfaceTraits> guard{dm, surface, locations};
    // with features, the angles in the metric field, as the measures take them
    // (triangle_min_angle()): from the first flips on (a chord of a curve, flip_edges()),
    // again after the smoothing, which moves the vertices in the guarded metrics only
    auto measure_field = [&]() {
      if(dm.features == nullptr) return;
      dm.field_metrics.resize(dm.points.size());
      for(std::size_t v = 0; v < dm.points.size(); ++v)
        dm.field_metrics[v] = Matrix3(metric(locations[v], surface.point(locations[v])));
    };
    measure_field();
    const std::size_t first_flips = flip_edges(dm, options.flip_passes, frozen, guard);
    const Dual_mesh flipped = dm;
    st.smoothing_moves = smooth_vertices<ConcurrencyTag>(dm, surface, metric, locations,
                                                         options.smoothing_iterations, options.smoothing_step,
                                                         options.smoothing_area_tolerance, frozen, guard);
    measure_field();
    // the worst stars, in rounds: a move lets a neighbour's star rise in the next one (the
    // Fig. 6 square: 26.9 -> 30.3 degrees); the flips once, after all the moves (after each
    // round, they turned the edges of test_cli.sh's coarse cylinder off the direction of its
    // metric, and with curve particles moved in the first round only pinion fell below its
    // corpus floor)
    if(dm.features != nullptr && options.worst_star_angle > 0.0)
      for(int round = 0; round < 3; ++round)
      {
        const std::size_t moves = improve_worst_stars(dm, surface, metric, locations, options.worst_star_angle, frozen, guard);
        st.smoothing_moves += moves;
        if(moves == 0) break;
      }
    // surface particles that crowd a curve go where the mesh has room; the edges around
    // them flip (only there: flips everywhere after the moves turned test_cli.sh's coarse
    // cylinder off its metric, above) and their new stars get one more round
    std::size_t relocation_flips = 0;
    if(dm.features != nullptr && options.relocation_angle > 0.0)
    {
      std::vector<int> inserted;
      const std::size_t relocated = relocate_crowded_vertices(dm, surface, metric, locations, options.relocation_angle,
                                                              options.relocation_gain, options.max_relocations, frozen,
                                                              guard, inserted);
      st.smoothing_moves += relocated;
      if(relocated > 0)
      {
        const std::vector<char> away = all_but_rings(dm, inserted, 2, frozen);
        relocation_flips = flip_edges(dm, options.flip_passes, away, guard);   // near them only
        if(options.worst_star_angle > 0.0)
          st.smoothing_moves += improve_worst_stars(dm, surface, metric, locations, options.worst_star_angle, frozen, guard);
      }
    }
    // with features, the last flips keep the angles the moves raised (flip_edges())
    const double kept_angle = dm.features != nullptr ? options.worst_star_angle : 0.0;
    st.flips = first_flips + relocation_flips
               + (st.smoothing_moves > 0 ? flip_edges(dm, options.flip_passes, frozen, guard, kept_angle) : 0);
    std::vector<Dual_issue> found = issues();
    if(found.empty()) return;
    if(st.smoothing_moves > 0)
    {
      // keep the first flips only, if they pass
      dm = flipped;
      locations = raw_locations;
      const std::vector<Dual_issue> without_smoothing = issues();
      if(without_smoothing.empty())
      {
        if(attempt + 1 == attempts) { st.post_pass_reverted = true; st.smoothing_moves = 0; st.flips = first_flips; return; }
      }
      else
        found = without_smoothing;
    }
    for(const Dual_issue& issue : found)
      for(int v : issue.blame) frozen[std::size_t(v)] = 1;
  }
  st.post_pass_reverted = true;   // the raw dual
  dm = raw;
  locations = raw_locations;
  st.flips = 0;
  st.smoothing_moves = 0;
}

/// Builds the dual of the restricted anisotropic Voronoi diagram of the particles
/// `sites` (at `locations` on `surface`) in `out`, which is cleared first.
///
/// Cells follow Du and Wang's definition (Eq. 4: metric at the point being classified),
/// with the guarded metric `P M P + lambda_max n n^T` and particles facing away
/// (`n_i . n <= thin_part_cosine`) ignored, computed on a refinement of the input by metric longest-edge
/// bisection (new points are edge midpoints: the geometry is unchanged) and a front
/// propagation from the particles' own faces, so every cell is connected.  The dual is
/// read off the region complex: one triangle per refined vertex where three regions meet,
/// a triangulated polygon where more meet, in the counterclockwise order of the input.
/// Where the closed-ball conditions fail (a region that is not a disk, two regions sharing
/// several arcs, a boundary loop met by fewer than three regions, a region meeting the
/// boundary twice) or the dual fails a check, a particle is appended at the face of the
/// offending region farthest from its site and the labels are updated locally, for at most
/// `options.max_topology_repairs` rounds.  The optional post-pass (metric flips, guarded
/// smoothing that moves `sites`/`locations`) is undone if it breaks a check.
///
/// On success (`valid`), `out` has one vertex per particle, in order (vertex `i` is
/// `sites[i]`, including the appended particles), its triangles are oriented like the input
/// (normal agreeing with the input normal at the closest point), and it is a 2-manifold
/// with no duplicate or degenerate triangle whose components, Euler characteristics and
/// boundary loops equal the input's.  Otherwise `out` is left empty and `failure` says why.
/// The result does not depend on the number of threads.
template <class SurfaceTraits, class MetricField, class OutputMesh,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
Dual_statistics restricted_voronoi_dual(const SurfaceTraits& surface, const MetricField& metric,
                                        std::vector<typename SurfaceTraits::Point_3>& sites,
                                        std::vector<typename SurfaceTraits::Location>& locations,
                                        OutputMesh& out, const Dual_options& options = Dual_options(),
                                        const Feature_sites* features = nullptr)
{
  typedef Labelled_refinement<SurfaceTraits, MetricField, ConcurrencyTag> Refinement;
  typedef Restricted_voronoi_dual_builder<Refinement, ConcurrencyTag> Builder;
  Dual_statistics st;
  CGAL::clear(out);
  if(sites.empty() || sites.size() != locations.size())
  { st.failure = sites.empty() ? "no particle" : "sites and locations differ in size"; return st; }
  // refinement
  auto t0 = std::chrono::steady_clock::now();
  Refinement lr(surface, metric);
  if(!lr.build(st.failure)) return st;
  lr.set_features(features);
  const double cell = lr.metric_area() / double(sites.size());
  if(!(cell > 0.0) || !std::isfinite(cell)) { st.failure = "the metric area of the surface is not positive"; return st; }
  if(options.flat_merge_width > 0.0)
  {
    lr.merge_flat_faces(options.max_edge_per_cell_size * std::sqrt(cell), options.flat_merge_width);
    st.merged_input_faces = lr.merged_faces();
  }
  lr.set_sites(sites, locations);
  if(!lr.refine_to(cell / std::max(1.0, options.samples_per_cell), options.max_edge_per_cell_size * std::sqrt(cell),
                   options.max_refined_faces))
  {
    st.failure = lr.degenerate() ? "the refinement degenerated (vanishing metric or geometry)"
                                 : "the refinement needs more than max_refined_faces faces";
    return st;
  }
  if(!lr.refine_near_features(options.max_refined_faces))
  {
    st.failure = "refining along the features needs more than max_refined_faces faces";
    return st;
  }
  if(!lr.separate_sites(options.max_refined_faces, st.failure)) return st;
  lr.claim_site_faces();
  lr.make_strips_consistent();
  lr.take_touched();
  lr.compute_classification_data();
  st.time_refinement = Builder::seconds_since(t0);
  // labelling, checks and topology repair
  t0 = std::chrono::steady_clock::now();
  lr.label_all();
  st.time_labelling = Builder::seconds_since(t0);
  Dual_mesh dm;
  // the own-sheet rule after 45 of the default 60 rounds, and with fewer rounds (the
  // named parameter topology_repairs) a quarter of them before the end, 15 at most
  dm.own_sheet_after_rounds = (std::max)(options.max_topology_repairs - 15, options.max_topology_repairs * 3 / 4);
  Builder builder(lr, options, st);
  const bool ok = builder.run(dm);
  const std::size_t ns = lr.number_of_sites();
  sites.resize(ns);
  locations.resize(ns);
  for(std::size_t s = 0; s < ns; ++s)   // inserted particles, and those moved off a strip
  {
    sites[s] = Refinement::to_point(lr.site(int(s)));
    locations[s] = lr.site_location(int(s));
  }
  if(!ok) return st;
  // post-pass, undone if it breaks a check: flips and smoothing, else flips only, else none
  t0 = std::chrono::steady_clock::now();
  if(options.post_pass)
    post_pass<ConcurrencyTag>(surface, metric, lr.input_topology(), builder.site_components(), options, dm, locations, st);
  for(std::size_t s = 0; s < ns; ++s) sites[s] = Refinement::to_point(dm.points[s]);
  st.time_post = Builder::seconds_since(t0);
  // output
  typedef typename boost::graph_traits<OutputMesh>::vertex_descriptor Out_vertex;
  typedef typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type Out_vpm;
  typedef typename boost::property_traits<Out_vpm>::value_type Out_point;
  Out_vpm vpm = get(CGAL::vertex_point, out);
  std::vector<Out_vertex> vs(ns);
  for(std::size_t s = 0; s < ns; ++s)
  {
    vs[s] = add_vertex(out);
    put(vpm, vs[s], Out_point(dm.points[s].x(), dm.points[s].y(), dm.points[s].z()));
  }
  for(const auto& t : dm.triangles)
  {
    const std::array<Out_vertex, 3> f = {{vs[t[0]], vs[t[1]], vs[t[2]]}};
    if(CGAL::Euler::add_face(f, out) == boost::graph_traits<OutputMesh>::null_face())
    { CGAL::clear(out); st.failure = "the output mesh rejected a dual triangle"; return st; }
  }
  st.triangles = dm.triangles.size();
  st.valid = true;
  return st;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_RESTRICTED_VORONOI_DUAL_H
