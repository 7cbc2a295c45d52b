// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LABELLED_REFINEMENT_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LABELLED_REFINEMENT_H

#include <CGAL/Anisotropic_particle_remeshing/internal/Refined_surface.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/parallel.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// Discrete restricted anisotropic Voronoi diagram (RVD_DUAL_NOTES.md, section 2,
// "labelled refinement"): every small face of a `Refined_surface` is labelled with its
// nearest particle in the Du-Wang distance (Eq. 4) by a front propagation from the
// particles' own faces, which keeps every region connected and holding its particle (the
// connected component of the cell that holds the particle, as in Yan et al. 2009).
// Particles inserted by topology control update the labels locally.

template <class SurfaceTraits, class MetricField, class ConcurrencyTag>
class Labelled_refinement : public Refined_surface<SurfaceTraits, MetricField, ConcurrencyTag>
{
  typedef Refined_surface<SurfaceTraits, MetricField, ConcurrencyTag> Base;

public:
  typedef typename Base::Point_3 Point_3;
  typedef typename Base::Location Location;
  using Base::distance;
  using Base::number_of_sites;

  Labelled_refinement(const SurfaceTraits& surface, const MetricField& metric) : Base(surface, metric) {}

  /// labels every triangle by front propagation from the sites' own triangles: synchronous
  /// rounds in which every triangle of the front takes the best label among its own and
  /// its neighbours' (parallel, the same for any number of threads), then the pieces of
  /// regions cut off from their site are relabelled from their surroundings (so every
  /// region is connected and holds its site)
  void label_all()
  {
    const std::size_t nt = m_tv.size();
    m_label.assign(nt, -1);
    m_dist.assign(nt, std::numeric_limits<double>::infinity());
    std::vector<int> seeds;
    for(std::size_t t = 0; t < m_fixed.size(); ++t)   // the strips along the features
      if(m_fixed[t] >= 0)
      {
        m_label[t] = m_fixed[t];
        m_dist[t] = distance(int(t), m_fixed[t]);
        seeds.push_back(int(t));
      }
    for(std::size_t s = 0; s < m_site.size(); ++s)
    {
      const int t = m_site_face[s];
      if(is_fixed(t)) continue;
      m_label[t] = int(s);
      m_dist[t] = distance(t, int(s));
      seeds.push_back(t);
    }
    m_labels_ready = true;
    std::vector<int> active, stamp(nt, -1);
    for(int t : seeds)
      push_neighbors(t, 0, stamp, active);
    relax(active, stamp);
    std::vector<int> all(m_site.size());
    for(std::size_t s = 0; s < all.size(); ++s) all[s] = int(s);
    drop_orphans_and_fill(all);
  }

  /// the nearest site of `t` by exhaustive search (reference for tests; ties: smaller index)
  int nearest_site_brute_force(int t) const
  {
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for(std::size_t s = 0; s < m_site.size(); ++s)
    {
      const double d = distance(t, int(s));
      if(d < bd) { bd = d; best = int(s); }
    }
    return best;
  }

  /// relabels the triangles of `dirty` (site triangles keep their site) from their
  /// labelled surroundings, keeping every region connected
  void relabel(const std::vector<int>& dirty)
  {
    std::vector<int> lost;
    for(int t : dirty)
    {
      if(m_face_site[t] >= 0 || is_fixed(t)) continue;
      if(m_label[t] >= 0) lost.push_back(m_label[t]);
      m_label[t] = -1;
      m_dist[t] = std::numeric_limits<double>::infinity();
    }
    drop_orphans_and_fill(lost);
  }

  /// appends a site at the centroid of each triangle of `faces` (in this order; triangles
  /// already holding a site are skipped) and gives it the triangles closer to it than to
  /// their current site (front propagation from its triangle); returns the new indices
  std::vector<int> insert_sites_at(const std::vector<int>& faces)
  {
    std::vector<int> lost, added;
    for(int t : faces)
    {
      if(m_face_site[t] >= 0 || is_fixed(t)) continue;
      const Vector3 c = m_fdata[t].c;
      const int s = add_site(c, locate(c, m_parent[t]), t);
      steal(s, lost);
      added.push_back(s);
    }
    drop_orphans_and_fill(lost);
    return added;
  }

  /// moves each site of `sites` to the free triangle of its region closest (in the site's
  /// metric) to the region's centroid, weighted by metric area: one step of Lloyd's
  /// relaxation on the refined faces (Du and Wang's centroidal cells), then gives it the
  /// triangles closer to it than to their site and refills what it left; returns how many
  /// moved (a site already at its centroid's triangle stays)
  std::size_t move_sites_to_region_centroids(const std::vector<int>& sites)
  {
    std::vector<char> wanted(m_site.size(), 0);
    for(int s : sites) wanted[std::size_t(s)] = 1;
    std::vector<Vector3> sum(m_site.size(), Vector3::Zero());
    std::vector<double> weight(m_site.size(), 0.0);
    for(std::size_t t = 0; t < m_tv.size(); ++t)
    {
      const int l = m_label[t];
      if(l < 0 || !wanted[std::size_t(l)]) continue;
      const double a = this->metric_area(int(t));
      sum[std::size_t(l)] += a * m_fdata[t].c;
      weight[std::size_t(l)] += a;
    }
    std::vector<int> target(m_site.size(), -1);
    std::vector<double> best(m_site.size(), std::numeric_limits<double>::infinity());
    for(std::size_t t = 0; t < m_tv.size(); ++t)
    {
      const int l = m_label[t];
      if(l < 0 || !wanted[std::size_t(l)] || !(weight[std::size_t(l)] > 0.0) || is_fixed(int(t))) continue;
      if(m_face_site[t] >= 0 && m_face_site[t] != l) continue;
      const Vector3 d = m_fdata[t].c - sum[std::size_t(l)] / weight[std::size_t(l)];
      const double q = d.dot(this->site_metric(l) * d);
      if(q < best[std::size_t(l)]) { best[std::size_t(l)] = q; target[std::size_t(l)] = int(t); }
    }
    std::vector<int> lost;
    std::size_t moved = 0;
    for(int s : sites)
    {
      const int u = target[std::size_t(s)];
      if(u < 0 || u == m_site_face[s] || m_face_site[u] >= 0) continue;
      for(std::size_t t = 0; t < m_tv.size(); ++t)   // the old region, refilled below
        if(m_label[t] == s) { m_label[t] = -1; m_dist[t] = std::numeric_limits<double>::infinity(); }
      this->move_site(s, u);
      steal(s, lost);
      lost.push_back(s);
      ++moved;
    }
    if(moved > 0) drop_orphans_and_fill(lost);
    return moved;
  }

  /// confines the curves of the feature particles `sites` to their strips
  /// (`confine_curve_to_strip()`) and relabels the triangles they held outside them;
  /// returns how many particles are confined in all
  std::size_t confine_to_strips(const std::vector<int>& sites)
  {
    for(int s : sites) this->confine_curve_to_strip(s);
    std::size_t confined = 0;
    for(std::size_t s = 0; s < m_site.size(); ++s) if(this->confined(int(s))) ++confined;
    std::vector<int> dirty;
    for(std::size_t t = 0; t < m_tv.size(); ++t)
      if(m_label[t] >= 0 && this->confined(m_label[t]) && !is_fixed(int(t)) && m_face_site[t] < 0)
        dirty.push_back(int(t));
    relabel(dirty);
    return confined;
  }

  /// `make_strips_consistent()` once labelled: the triangles that change owner take its
  /// label, and the regions that lose them are checked for pieces cut off their site
  void make_labelled_strips_consistent()
  {
    std::vector<int> lost;
    for(int t : this->make_strips_consistent())
    {
      if(m_label[t] >= 0 && m_label[t] != m_fixed[t]) lost.push_back(m_label[t]);
      m_label[t] = m_fixed[t];
      m_dist[t] = distance(t, m_fixed[t]);
    }
    if(!lost.empty()) drop_orphans_and_fill(lost);
  }

  /// the first unlabelled triangle (in a component without site), or -1
  int first_unlabelled() const
  {
    for(std::size_t t = 0; t < m_label.size(); ++t)
      if(m_label[t] < 0) return int(t);
    return -1;
  }

private:
  using Base::m_tv;
  using Base::m_tn;
  using Base::m_parent;
  using Base::m_fdata;
  using Base::m_site;
  using Base::m_site_face;
  using Base::m_face_site;
  using Base::m_label;
  using Base::m_dist;
  using Base::m_labels_ready;
  using Base::m_fixed;
  bool is_fixed(int t) const { return !m_fixed.empty() && m_fixed[t] >= 0; }
  using Base::add_site;
  using Base::locate;

  // ------------------------------------------------------- front propagation
  // the triangles around t (not holding a site) not yet stamped with `round`
  void push_neighbors(int t, int round, std::vector<int>& stamp, std::vector<int>& out) const
  {
    for(int k = 0; k < 3; ++k)
    {
      const int nb = m_tn[t][k];
      if(nb < 0) continue;
      const int g = nb / 3;
      if(m_face_site[g] < 0 && !is_fixed(g) && stamp[g] != round) { stamp[g] = round; out.push_back(g); }
    }
  }

  // Jacobi rounds: each active triangle takes the best (distance, site) among its label and
  // its neighbours' labels; the triangles next to a change are the next round's front.
  // Every change lowers (distance, site) lexicographically, so this terminates.
  void relax(std::vector<int> active, std::vector<int>& stamp)
  {
    std::vector<int> best_s, next, changed;
    std::vector<double> best_d;
    for(int round = 1; !active.empty(); ++round)
    {
      best_s.resize(active.size());
      best_d.resize(active.size());
      parallel_for_each_index<ConcurrencyTag>(active.size(), [&](std::size_t i) {
        const int f = active[i];
        int bs = m_label[f];
        double bd = m_dist[f];
        for(int k = 0; k < 3; ++k)
        {
          const int nb = m_tn[f][k];
          if(nb < 0) continue;
          const int s = m_label[nb / 3];
          if(s < 0 || s == bs) continue;
          const double d = distance(f, s);
          if(bs < 0 || d < bd || (d == bd && s < bs)) { bs = s; bd = d; }
        }
        best_s[i] = bs; best_d[i] = bd;
      });
      changed.clear();
      for(std::size_t i = 0; i < active.size(); ++i)
        if(best_s[i] != m_label[active[i]])
        {
          m_label[active[i]] = best_s[i];
          m_dist[active[i]] = best_d[i];
          changed.push_back(active[i]);
        }
      next.clear();
      for(int f : changed) push_neighbors(f, round, stamp, next);
      active.swap(next);
    }
  }

  struct Item
  {
    double d; int t; int s;
    bool operator>(const Item& o) const
    { return d > o.d || (d == o.d && (t > o.t || (t == o.t && s > o.s))); }
  };
  typedef std::priority_queue<Item, std::vector<Item>, std::greater<Item> > Heap;

  // Dijkstra-like growth into the unlabelled triangles from the labelled ones of
  // `frontier`: a triangle is finalized with the best offer of a finalized neighbour,
  // so each region stays connected to its site.
  void fill(const std::vector<int>& frontier)
  {
    m_tent_d.resize(m_tv.size(), 0.0);
    m_tent_s.resize(m_tv.size(), -1);
    std::vector<int> touched;
    Heap heap;
    auto offer = [&](int from) {
      const int s = m_label[from];
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[from][k];
        if(nb < 0) continue;
        const int g = nb / 3;
        if(m_label[g] >= 0) continue;
        const double d = distance(g, s);
        if(m_tent_s[g] < 0 || d < m_tent_d[g] || (d == m_tent_d[g] && s < m_tent_s[g]))
        {
          if(m_tent_s[g] < 0) touched.push_back(g);
          m_tent_d[g] = d; m_tent_s[g] = s;
          heap.push(Item{d, g, s});
        }
      }
    };
    for(int f : frontier) if(m_label[f] >= 0) offer(f);
    while(!heap.empty())
    {
      const Item it = heap.top(); heap.pop();
      if(m_label[it.t] >= 0 || m_tent_s[it.t] != it.s || m_tent_d[it.t] != it.d)   // stale offer
        continue;
      m_label[it.t] = it.s;
      m_dist[it.t] = it.d;
      offer(it.t);
    }
    for(int g : touched) m_tent_s[g] = -1;
  }

  // site s grows from its triangle into the triangles closer to it than to their site
  void steal(int s, std::vector<int>& lost)
  {
    const int t0 = m_site_face[s];
    Heap heap;
    auto take = [&](int t, double d) {
      if(m_label[t] >= 0) lost.push_back(m_label[t]);
      m_label[t] = s;
      m_dist[t] = d;
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[t][k];
        if(nb < 0 || m_face_site[nb / 3] >= 0 || m_label[nb / 3] == s) continue;
        const double dg = distance(nb / 3, s);
        if(dg < m_dist[nb / 3]) heap.push(Item{dg, nb / 3, s});
      }
    };
    take(t0, distance(t0, s));
    while(!heap.empty())
    {
      const Item it = heap.top(); heap.pop();
      if(m_label[it.t] == s || !(it.d < m_dist[it.t])) continue;
      take(it.t, it.d);
    }
  }

  // regions that lost triangles may have split: the pieces not connected to their site
  // are unlabelled and filled again from their surroundings
  void drop_orphans_and_fill(std::vector<int> lost)
  {
    std::sort(lost.begin(), lost.end());
    lost.erase(std::unique(lost.begin(), lost.end()), lost.end());
    lost.erase(std::remove(lost.begin(), lost.end(), -1), lost.end());
    std::vector<char> affected(m_site.size(), 0), reached(m_tv.size(), 0);
    std::vector<int> stack;
    for(int l : lost)
    {
      affected[l] = 1;
      const int t0 = m_site_face[l];
      reached[t0] = 1;
      stack.assign(1, t0);
      while(!stack.empty())
      {
        const int t = stack.back(); stack.pop_back();
        for(int k = 0; k < 3; ++k)
        {
          const int nb = m_tn[t][k];
          if(nb >= 0 && !reached[nb / 3] && m_label[nb / 3] == l) { reached[nb / 3] = 1; stack.push_back(nb / 3); }
        }
      }
    }
    std::vector<int> frontier;
    for(std::size_t t = 0; t < m_tv.size(); ++t)
    {
      const int l = m_label[t];
      if(l >= 0 && affected[l] && !reached[t] && !is_fixed(int(t))) { m_label[t] = -1; m_dist[t] = std::numeric_limits<double>::infinity(); }
    }
    for(std::size_t t = 0; t < m_tv.size(); ++t)
    {
      if(m_label[t] < 0) continue;
      for(int k = 0; k < 3; ++k)
      {
        const int nb = m_tn[t][k];
        if(nb >= 0 && m_label[nb / 3] < 0) { frontier.push_back(int(t)); break; }
      }
    }
    fill(frontier);
  }
  std::vector<double> m_tent_d;
  std::vector<int> m_tent_s;
};

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_LABELLED_REFINEMENT_H
