// check_facing_away: an independent check of an output mesh against its input file (not
// built by CMake, not run by the tests): the output triangles whose normal makes more than
// 90 degrees with the input's normal at the closest point of their centroid, by CGAL's
// AABB tree on the input's triangles read as a polygon soup (a closest point on an input
// edge or corner counts as agreeing when a face there at the same distance agrees; an
// output component whose triangles mostly disagree is taken as reoriented as a whole).
//
//   c++ -O2 -DNDEBUG -frounding-math -std=c++17 -I include check_facing_away.cpp -o check_facing_away -lgmp -lmpfr
//   check_facing_away INPUT.off OUTPUT.off   ->  beyond90 N ties T min_dot D triangles F reoriented_components R
//
// On the data-set sweep (issue 13, item 2), as PROG of run_data_set_sweep.sh, a wrapper
// that runs the program and then this on out.off:
//   #!/usr/bin/env bash
//   rc=0; "$WRAP_PROG" "$@" || rc=$?
//   [ "$rc" -eq 0 ] && echo "$(basename "$1" .off) $(check_facing_away "$1" out.off)" >> "$WRAP_DIR/flips.txt"
//   exit $rc
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <cstdio>
#include <vector>
#include <map>
#include <cmath>
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 P; typedef K::Triangle_3 T; typedef K::Vector_3 V;
typedef std::vector<T>::const_iterator It;
typedef CGAL::AABB_triangle_primitive<K, It> Prim;
typedef CGAL::AABB_tree<CGAL::Anisotropic_particle_remeshing::internal::AABB_traits_t<K, Prim> > Tree;
static std::vector<int> uf;
static int find(int x) { while(uf[x] != x) x = uf[x] = uf[uf[x]]; return x; }
// triangles of a file, with the connected component (shared vertex indices) of each
static bool soup(const char* f, std::vector<T>& ts, std::vector<int>* comp = nullptr)
{
  std::vector<P> pts; std::vector<std::vector<std::size_t> > polys;
  if(!CGAL::IO::read_polygon_soup(f, pts, polys)) return false;
  uf.resize(pts.size()); for(std::size_t i = 0; i < uf.size(); ++i) uf[i] = int(i);
  for(const auto& p : polys) for(std::size_t k = 1; k < p.size(); ++k) { int a = find(int(p[0])), b = find(int(p[k])); if(a != b) uf[std::max(a, b)] = std::min(a, b); }
  for(const auto& p : polys) for(std::size_t k = 1; k + 1 < p.size(); ++k) { ts.push_back(T(pts[p[0]], pts[p[k]], pts[p[k + 1]])); if(comp) comp->push_back(find(int(p[0]))); }
  return true;
}
int main(int argc, char** argv)
{
  if(argc < 3) return 2;
  std::vector<T> in, out; std::vector<int> comp;
  if(!soup(argv[1], in) || !soup(argv[2], out, &comp)) { std::printf("read error\n"); return 1; }
  std::vector<T> inn; for(const T& t : in) if(!t.is_degenerate()) inn.push_back(t);
  Tree tree(inn.begin(), inn.end()); tree.accelerate_distance_queries();
  int bad = 0, ties = 0; double mind = 2;
  std::vector<char> flag(out.size(), 0), tie(out.size(), 0);
  for(std::size_t i = 0; i < out.size(); ++i)
  {
    const T& t = out[i];
    V n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    const double nn = std::sqrt(n.squared_length()); if(!(nn > 0)) { flag[i] = 1; continue; }
    const P g = CGAL::centroid(t[0], t[1], t[2]);
    const auto pp = tree.closest_point_and_primitive(g);
    V m = CGAL::cross_product((*pp.second)[1] - (*pp.second)[0], (*pp.second)[2] - (*pp.second)[0]);
    const double d = n * m / (nn * std::sqrt(m.squared_length()));
    if(d < 0) {
      flag[i] = 1;
      // does another face at the same distance (an edge or vertex of the input) agree?
      const double d2 = CGAL::squared_distance(g, pp.first);
      std::vector<It> near; tree.all_intersected_primitives(K::Sphere_3(g, d2 * (1 + 1e-9) + 1e-300), std::back_inserter(near));
      bool agree = false;
      for(It f : near) if(CGAL::squared_distance(g, *f) <= d2 * (1 + 1e-9)) { V w = f->supporting_plane().orthogonal_vector(); if(n * w > 0) agree = true; }
      if(agree) tie[i] = 1;
      std::fprintf(stderr, "beyond90: centroid %.9g %.9g %.9g dot %.4f dist %.3g%s\n", g.x(), g.y(), g.z(), d, std::sqrt(d2), agree ? " (tie)" : "");
    }
    mind = std::min(mind, d);
  }
  // a component whose triangles mostly disagree was oriented the other way as a whole
  // (the program orients closed components outwards): its agreeing ones are the bad ones
  std::map<int, std::pair<int, int> > per; int reoriented = 0;
  for(std::size_t i = 0; i < out.size(); ++i) { per[comp[i]].first += flag[i]; per[comp[i]].second += 1; }
  for(std::size_t i = 0; i < out.size(); ++i)
  {
    const bool rev = 2 * per[comp[i]].first > per[comp[i]].second;
    if(bool(flag[i]) != rev) { ++bad; ties += tie[i]; }
  }
  for(const auto& c : per) if(2 * c.second.first > c.second.second) ++reoriented;
  std::printf("beyond90 %d ties %d min_dot %.4f triangles %zu reoriented_components %d\n", bad, ties, mind, out.size(), reoriented);
  return 0;
}
