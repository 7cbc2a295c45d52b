// SVG pictures of anisotropic_remesh: the angle histogram of Sec. 4.5 (as in the
// paper's Figs. 14 and 17), planar meshes colored by quality (as in the paper's 2D
// figures) and surfaces in an orthographic view (back faces culled, triangles painted
// back to front, flat shading times the quality color).  Written by hand on purpose: the
// Debian-packaged SVG writer (cairo's SVG surface, used before) turns every label into
// glyph outlines, so the figures printed on a picture (G_min, G_avg, ...) could not be
// read, searched or tested as text; a few <rect>, <polygon> and <text> elements are all
// these pictures need.

#ifndef APR_CLI_SVG_PICTURES_H
#define APR_CLI_SVG_PICTURES_H

#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace cli {
namespace svg {

struct Rgb { unsigned char r, g, b; };

// The documented color scale of quality values in [0, 1]: blue (0) -> cyan -> green ->
// yellow -> red (1); values outside are clamped.
inline Rgb color_scale(double t)
{
  t = std::min(1.0, std::max(0.0, std::isfinite(t) ? t : 0.0));
  const double r = 4.0 * t - 2.0;
  const double g = t < 0.25 ? 4.0 * t : (t < 0.75 ? 1.0 : 4.0 - 4.0 * t);
  const double b = 2.0 - 4.0 * t;
  auto c = [](double x) { return static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, x)))); };
  return Rgb{c(r), c(g), c(b)};
}

inline std::string format(const char* fmt, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

inline std::string css(const Rgb& c)
{
  return "rgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

// An SVG document of w x h units, written to `path` as it is drawn.
class Document
{
public:
  Document(const std::string& path, double w, double h) : m_out(path)
  {
    m_out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << format("%.0f", w)
          << "\" height=\"" << format("%.0f", h) << "\" viewBox=\"0 0 " << format("%.2f", w) << " "
          << format("%.2f", h) << "\" font-family=\"DejaVu Sans, sans-serif\">\n"
          << "<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  }
  std::ostream& out() { return m_out; }
  void rect(double x, double y, double w, double h, const Rgb& fill)
  {
    m_out << "<rect x=\"" << format("%.2f", x) << "\" y=\"" << format("%.2f", y) << "\" width=\""
          << format("%.2f", w) << "\" height=\"" << format("%.2f", h) << "\" fill=\"" << css(fill) << "\"/>\n";
  }
  void line(double x0, double y0, double x1, double y1)
  {
    m_out << "<line x1=\"" << format("%.2f", x0) << "\" y1=\"" << format("%.2f", y0) << "\" x2=\""
          << format("%.2f", x1) << "\" y2=\"" << format("%.2f", y1) << "\" stroke=\"black\"/>\n";
  }
  void text(double x, double y, double size, const std::string& s, bool centered = false)
  {
    m_out << "<text x=\"" << format("%.2f", x) << "\" y=\"" << format("%.2f", y) << "\" font-size=\""
          << format("%.0f", size) << "\" xml:space=\"preserve\"" << (centered ? " text-anchor=\"middle\"" : "") << ">";
    for(char c : s)
    {
      if(c == '<') m_out << "&lt;";
      else if(c == '>') m_out << "&gt;";
      else if(c == '&') m_out << "&amp;";
      else m_out << c;
    }
    m_out << "</text>\n";
  }
  // ends the document; false if the file could not be written
  bool close()
  {
    m_out << "</svg>\n";
    m_out.close();
    return !m_out.fail();
  }

private:
  std::ofstream m_out;
};

// The histogram of all triangle angles (1 degree bins), with the quality figures.
// Returns false if the file could not be written.
inline bool write_histogram(const std::string& path, const Mesh_quality& q)
{
  const double W = 720, H = 420, left = 60, right = 20, top = 90, bottom = 50;
  Document s(path, W, H);
  std::size_t peak = 1;
  for(std::size_t c : q.angle_histogram) peak = std::max(peak, c);
  const double pw = W - left - right, ph = H - top - bottom;
  const double bw = pw / 180.0;
  for(std::size_t b = 0; b < q.angle_histogram.size(); ++b)
  {
    if(q.angle_histogram[b] == 0) continue;
    const double deg = double(b) * q.histogram_bin_width_deg;
    const double h = ph * double(q.angle_histogram[b]) / double(peak);
    s.rect(left + deg * bw, top + ph - h, std::max(0.5, bw * q.histogram_bin_width_deg - 0.3), h, Rgb{40, 90, 170});
  }
  s.line(left, top, left, top + ph);
  s.line(left, top + ph, left + pw, top + ph);
  for(int deg = 0; deg <= 180; deg += 30)
  {
    s.line(left + deg * bw, top + ph, left + deg * bw, top + ph + 5);
    s.text(left + deg * bw, top + ph + 18, 11, std::to_string(deg), true);
  }
  s.text(left + 0.5 * pw, H - 10, 12, "angle (degrees), all angles of all triangles, measured in the metric", true);
  s.text(8, top - 6, 11, "count (max " + std::to_string(peak) + ")");
  s.text(left, 24, 14, "Angle histogram (Sec. 4.5), " + std::to_string(q.number_of_triangles) + " triangles");
  s.text(left, 46, 12, "G_min " + format("%.4f", q.G_min) + "   G_avg " + format("%.4f", q.G_avg) +
                       "   theta_min " + format("%.2f", q.theta_min_deg) + "   theta_avg " +
                       format("%.2f", q.theta_avg_deg) + "   %<30 " + format("%.4f", q.percent_min_angle_below_30));
  s.text(left, 64, 12, "G_area min " + format("%.3f", q.G_area_min) + "   avg " + format("%.3f", q.G_area_avg) +
                       "   max " + format("%.3f", q.G_area_max) + "   std " + format("%.4f", q.G_area_std));
  return s.close();
}

// The one legend of the pictures colored by G (planar and surface): the color scale
// from 0 to 1, its title and the quality figures, in a band of 60 units from `top`, and
// `note` on a line below it if not empty.
inline void draw_quality_legend(Document& s, double top, const Mesh_quality& q, const std::string& note = "")
{
  const double lw = 300.0;
  for(int i = 0; i < 100; ++i)
    s.rect(20 + lw * i / 100.0, top, lw / 100.0 + 0.5, 14, color_scale(i / 99.0));
  s.text(20, top + 28, 11, "0");
  s.text(20 + lw, top + 28, 11, "1", true);
  s.text(20 + lw + 16, top + 12, 11, "legend: triangle quality G in the metric (Sec. 4.5)");
  s.text(20, top + 54, 11, "G_min " + format("%.3f", q.G_min) + "  G_avg " + format("%.3f", q.G_avg) +
                           "  theta_min " + format("%.1f", q.theta_min_deg) + "  theta_avg " +
                           format("%.1f", q.theta_avg_deg) + "  %<30 " + format("%.2f", q.percent_min_angle_below_30) +
                           "  " + std::to_string(q.number_of_triangles) + " triangles");
  if(!note.empty())
    s.text(20, top + 72, 11, note);
}

// A planar mesh (z = 0) with its triangles colored by G, and a legend.
// Returns false if the file could not be written.
template <typename Mesh>
bool write_planar_mesh(const std::string& path, const Mesh& m, const Mesh_quality& q)
{
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for(auto v : vertices(m))
  {
    const auto& p = m.point(v);
    xmin = std::min(xmin, p.x()); xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y()); ymax = std::max(ymax, p.y());
  }
  const double dx = std::max(xmax - xmin, 1e-300), dy = std::max(ymax - ymin, 1e-300);
  // a picture of at most 800 x 800 units, stretched if the domain is very thin
  const double scale = 800.0 / std::max(dx, dy);
  const double sx = std::max(scale, 200.0 / dx), sy = std::max(scale, 200.0 / dy);
  const double W = std::max(dx * sx + 40, 620.0), H = dy * sy + 110;
  Document s(path, W, H);
  auto X = [&](double x) { return 20 + (x - xmin) * sx; };
  auto Y = [&](double y) { return 20 + (ymax - y) * sy; };
  s.out() << "<g stroke=\"rgb(26,26,26)\" stroke-width=\"0.3\" stroke-linejoin=\"round\">\n";
  for(auto f : faces(m))
  {
    s.out() << "<polygon points=\"";
    for(auto v : vertices_around_face(halfedge(f, m), m))
      s.out() << format("%.2f", X(m.point(v).x())) << "," << format("%.2f", Y(m.point(v).y())) << " ";
    s.out() << "\" fill=\"" << css(color_scale(q.G[std::size_t(f)])) << "\"/>\n";
  }
  s.out() << "</g>\n";
  draw_quality_legend(s, H - 70, q);
  return s.close();
}

// ------------------------------------------------------------------------------------
// Surfaces: an orthographic view from a direction d (the viewer is far away along +d,
// looking along -d).  A triangle is seen (front-facing) when its outward normal n has
// n . d > 0; the others are culled.  The seen triangles are painted back to front (by the
// depth of their centroid along d), each with the color of its G times a Lambert shade.

typedef std::array<double, 3> Vec3;

inline Vec3 operator-(const Vec3& a, const Vec3& b) { return Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return Vec3{a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator*(double k, const Vec3& a) { return Vec3{k * a[0], k * a[1], k * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec3 normalized(const Vec3& a)
{
  const double l = std::sqrt(dot(a, a));
  return l > 0.0 ? (1.0 / l) * a : a;
}

// The default view directions: the 26 directions of the axes, the face diagonals and
// the cube diagonals, (i, j, k) in {-1, 0, 1}^3 but 0, in this order (unnormalized).
inline std::vector<Vec3> candidate_view_directions()
{
  std::vector<Vec3> d;
  for(int i = -1; i <= 1; ++i)
    for(int j = -1; j <= 1; ++j)
      for(int k = -1; k <= 1; ++k)
        if(i != 0 || j != 0 || k != 0)
          d.push_back(Vec3{double(i), double(j), double(k)});
  return d;
}

// The triangles of a triangle mesh as points, with their normals n = (b - a) x (c - a)
// (twice the area), flipped if the mesh is closed and its signed volume is negative
// (normals pointing inwards), so that n points outwards on every closed surface.
struct Triangles_3
{
  std::vector<std::array<Vec3, 3> > points;
  std::vector<Vec3> normals;
  std::vector<std::size_t> faces;   // the face index of each triangle
};

template <typename Mesh>
Triangles_3 triangles_of(const Mesh& m)
{
  Triangles_3 t;
  double volume = 0.0;  // six times the signed volume
  for(auto f : faces(m))
  {
    std::array<Vec3, 3> p;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      if(k < 3)
      {
        const auto& q = m.point(v);
        p[std::size_t(k++)] = Vec3{q.x(), q.y(), q.z()};
      }
    if(k != 3) continue;
    t.points.push_back(p);
    t.normals.push_back(cross(p[1] - p[0], p[2] - p[0]));
    t.faces.push_back(std::size_t(f));
    volume += dot(p[0], cross(p[1], p[2]));
  }
  bool closed = true;
  for(auto h : halfedges(m))
    closed = closed && !is_border(h, m);
  if(closed && volume < 0.0)
    for(Vec3& n : t.normals) n = -1.0 * n;
  return t;
}

// The area of the front-facing triangles projected along d (times 2 |d|).
inline double visible_area(const Triangles_3& t, const Vec3& d)
{
  double a = 0.0;
  for(const Vec3& n : t.normals)
    a += std::max(0.0, dot(n, d));
  return a;
}

// The candidate direction that shows the most front-facing area; the first one in
// candidate_view_directions() order among those within a relative 1e-9 of the best.
inline Vec3 default_view_direction(const Triangles_3& t)
{
  const std::vector<Vec3> candidates = candidate_view_directions();
  Vec3 best = candidates.front();
  double best_area = -1.0;
  for(const Vec3& c : candidates)
  {
    const double a = visible_area(t, normalized(c));
    if(a > best_area * (1.0 + 1e-9)) { best = c; best_area = a; }
  }
  return best;
}

// The orthonormal frame of a view: d towards the viewer, right and up on the screen
// (up is the projection of +z, or of +y when d is almost vertical).
struct View_frame
{
  Vec3 d, right, up;
  explicit View_frame(const Vec3& direction) : d(normalized(direction))
  {
    const Vec3 z{0.0, 0.0, 1.0}, y{0.0, 1.0, 0.0};
    const Vec3 world_up = std::abs(d[2]) > 0.99 ? y : z;
    right = normalized(cross(world_up, d));
    up = cross(d, right);
  }
};

// 0.3 ambient + 0.7 Lambert of a light near the viewer (a little above and to the
// left of the view direction), for a triangle of normal n.
inline double shade(const View_frame& v, const Vec3& n)
{
  const Vec3 light = normalized(v.d + 0.35 * v.up - 0.25 * v.right);
  return 0.3 + 0.7 * std::max(0.0, dot(normalized(n), light));
}

inline Rgb shaded(const Rgb& c, double k)
{
  auto s = [k](unsigned char x) { return static_cast<unsigned char>(std::lround(k * double(x))); };
  return Rgb{s(c.r), s(c.g), s(c.b)};
}

inline std::string vector_text(const Vec3& v)
{
  return "(" + format("%g", v[0]) + ", " + format("%g", v[1]) + ", " + format("%g", v[2]) + ")";
}

// The seen triangles, painted back to front (depth of the centroid along d; ties in
// face order, so the picture is deterministic).
inline std::vector<std::size_t> front_to_paint(const Triangles_3& t, const View_frame& v)
{
  std::vector<std::size_t> seen;
  std::vector<double> depth(t.points.size());
  for(std::size_t i = 0; i < t.points.size(); ++i)
  {
    if(!(dot(t.normals[i], v.d) > 0.0)) continue;
    seen.push_back(i);
    depth[i] = dot(t.points[i][0] + t.points[i][1] + t.points[i][2], v.d);
  }
  std::stable_sort(seen.begin(), seen.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  return seen;
}

// The mapping of a view to the picture: the screen box of all the triangles (so that
// any view shows the whole mesh) scaled to 800 units at most, with a margin of 20.
struct Screen
{
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, scale = 1.0;
  Screen(const Triangles_3& t, const View_frame& v) : m_view(v)
  {
    for(const auto& tri : t.points)
      for(const Vec3& p : tri)
      {
        xmin = std::min(xmin, dot(p, v.right)); xmax = std::max(xmax, dot(p, v.right));
        ymin = std::min(ymin, dot(p, v.up));    ymax = std::max(ymax, dot(p, v.up));
      }
    scale = 800.0 / std::max(std::max(xmax - xmin, ymax - ymin), 1e-300);
  }
  double width() const { return std::max(xmax - xmin, 0.0) * scale; }
  double height() const { return std::max(ymax - ymin, 0.0) * scale; }
  double x(const Vec3& p) const { return 20 + (dot(p, m_view.right) - xmin) * scale; }
  double y(const Vec3& p) const { return 20 + (ymax - dot(p, m_view.up)) * scale; }

private:
  View_frame m_view;
};

// Edges a tenth of a typical seen triangle's size wide, between 0.02 and 0.3 units (0.04 %
// of the picture's 800 units): thin lines that never hide small triangles.
inline double edge_width(const Triangles_3& t, const std::vector<std::size_t>& seen, const View_frame& v,
                         double scale)
{
  double area = 0.0;  // twice the projected area of the seen triangles
  for(std::size_t i : seen) area += dot(t.normals[i], v.d);
  const double typical_edge = seen.empty() ? 1.0 : std::sqrt(area / double(seen.size())) * scale;
  return std::max(0.02, std::min(0.3, 0.1 * typical_edge));
}

// A surface in an orthographic view from `direction` (nullptr: default_view_direction()),
// its seen triangles colored by G and shaded, with thin edges and the legend of the
// planar pictures; coordinates rounded to 0.1 unit.  Returns false if the file could not
// be written.
template <typename Mesh>
bool write_surface_mesh(const std::string& path, const Mesh& m, const Mesh_quality& q, const Vec3* direction)
{
  const Triangles_3 t = triangles_of(m);
  const Vec3 d = direction != nullptr ? *direction : default_view_direction(t);
  const View_frame view(d);
  const std::vector<std::size_t> seen = front_to_paint(t, view);
  const Screen screen(t, view);
  const double W = std::max(screen.width() + 40, 620.0), H = screen.height() + 128;
  Document s(path, W, H);
  s.out() << "<g stroke=\"rgb(26,26,26)\" stroke-width=\"" << format("%.2f", edge_width(t, seen, view, screen.scale))
          << "\" stroke-linejoin=\"round\">\n";
  for(std::size_t i : seen)
  {
    s.out() << "<polygon points=\"";
    for(std::size_t k = 0; k < 3; ++k)
      s.out() << (k ? " " : "") << format("%.1f", screen.x(t.points[i][k])) << ","
              << format("%.1f", screen.y(t.points[i][k]));
    s.out() << "\" fill=\"" << css(shaded(color_scale(q.G[t.faces[i]]), shade(view, t.normals[i]))) << "\"/>\n";
  }
  s.out() << "</g>\n";
  draw_quality_legend(s, H - 88, q, "orthographic view from " + vector_text(d) + ": " + std::to_string(seen.size())
                                    + " front-facing triangles of " + std::to_string(t.points.size())
                                    + ", flat shaded (color of G times a Lambert shade)");
  return s.close();
}

} // namespace svg
} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_SVG_PICTURES_H
