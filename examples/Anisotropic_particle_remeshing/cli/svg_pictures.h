// SVG pictures of anisotropic_remesh, drawn with cairo's SVG surface (Debian's
// libcairo2-dev): the angle histogram of Sec. 4.5 (as in the paper's Figs. 14 and 17)
// and planar meshes colored by quality (as in the paper's 2D figures).

#ifndef APR_CLI_SVG_PICTURES_H
#define APR_CLI_SVG_PICTURES_H

#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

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

class Surface
{
public:
  Surface(const std::string& path, double w, double h)
    : m_surface(cairo_svg_surface_create(path.c_str(), w, h)), m_cr(cairo_create(m_surface))
  {
    if(cairo_surface_status(m_surface) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot create the SVG file '" + path + "'");
    cairo_select_font_face(m_cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
  ~Surface() { close(); }
  cairo_t* cr() const { return m_cr; }
  void close()
  {
    if(!m_cr) return;
    cairo_destroy(m_cr);
    cairo_surface_finish(m_surface);
    const bool ok = cairo_surface_status(m_surface) == CAIRO_STATUS_SUCCESS;
    cairo_surface_destroy(m_surface);
    m_cr = nullptr;
    if(!ok) throw std::runtime_error("cannot write the SVG file");
  }
  void text(double x, double y, double size, const std::string& s, bool centered = false)
  {
    cairo_set_font_size(m_cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(m_cr, s.c_str(), &e);
    cairo_move_to(m_cr, centered ? x - 0.5 * e.width : x, y);
    cairo_show_text(m_cr, s.c_str());
  }
  void color(const Rgb& c) { cairo_set_source_rgb(m_cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

private:
  cairo_surface_t* m_surface;
  cairo_t* m_cr;
};

inline std::string format(const char* fmt, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

// The histogram of all triangle angles (1 degree bins), with the quality figures.
inline void write_histogram(const std::string& path, const Mesh_quality& q)
{
  const double W = 720, H = 420, left = 60, right = 20, top = 90, bottom = 50;
  Surface s(path, W, H);
  cairo_t* cr = s.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  std::size_t peak = 1;
  for(std::size_t c : q.angle_histogram) peak = std::max(peak, c);
  const double pw = W - left - right, ph = H - top - bottom;
  const double bw = pw / 180.0;
  s.color(Rgb{40, 90, 170});
  for(std::size_t b = 0; b < q.angle_histogram.size(); ++b)
  {
    const double deg = double(b) * q.histogram_bin_width_deg;
    const double h = ph * double(q.angle_histogram[b]) / double(peak);
    cairo_rectangle(cr, left + deg * bw, top + ph - h, std::max(0.5, bw * q.histogram_bin_width_deg - 0.3), h);
  }
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, left, top); cairo_line_to(cr, left, top + ph); cairo_line_to(cr, left + pw, top + ph);
  cairo_stroke(cr);
  for(int deg = 0; deg <= 180; deg += 30)
  {
    cairo_move_to(cr, left + deg * bw, top + ph); cairo_line_to(cr, left + deg * bw, top + ph + 5);
    cairo_stroke(cr);
    s.text(left + deg * bw, top + ph + 18, 11, std::to_string(deg), true);
  }
  s.text(left + 0.5 * pw, H - 10, 12, "angle (degrees), all angles of all triangles, measured in the metric", true);
  s.text(8, top - 6, 11, "count (max " + std::to_string(peak) + ")");
  s.text(left, 24, 14, "Angle histogram (Sec. 4.5), " + std::to_string(q.number_of_triangles) + " triangles");
  s.text(left, 46, 12, "G_min " + format("%.4f", q.G_min) + "   G_avg " + format("%.4f", q.G_avg) +
                       "   theta_min " + format("%.2f", q.theta_min_deg) + "   theta_avg " +
                       format("%.2f", q.theta_avg_deg) + "   % < 30 deg: " + format("%.4f", q.percent_min_angle_below_30));
  s.text(left, 64, 12, "G_area min " + format("%.3f", q.G_area_min) + "   avg " + format("%.3f", q.G_area_avg) +
                       "   max " + format("%.3f", q.G_area_max) + "   std " + format("%.4f", q.G_area_std));
  s.close();
}

// A planar mesh (z = 0) with its triangles colored by G, and a legend.
template <typename Mesh>
void write_planar_mesh(const std::string& path, const Mesh& m, const Mesh_quality& q)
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
  const double W = dx * sx + 40, H = dy * sy + 110;
  Surface s(path, W, H);
  cairo_t* cr = s.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  auto X = [&](double x) { return 20 + (x - xmin) * sx; };
  auto Y = [&](double y) { return 20 + (ymax - y) * sy; };
  cairo_set_line_width(cr, 0.3);
  for(auto f : faces(m))
  {
    auto h = halfedge(f, m);
    const auto& a = m.point(source(h, m));
    const auto& b = m.point(target(h, m));
    const auto& c = m.point(target(next(h, m), m));
    cairo_move_to(cr, X(a.x()), Y(a.y())); cairo_line_to(cr, X(b.x()), Y(b.y())); cairo_line_to(cr, X(c.x()), Y(c.y()));
    cairo_close_path(cr);
    s.color(color_scale(q.G[std::size_t(f)]));
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_stroke(cr);
  }
  // legend
  const double ly = H - 70, lw = std::min(300.0, W - 60);
  for(int i = 0; i < 100; ++i)
  {
    s.color(color_scale(i / 99.0));
    cairo_rectangle(cr, 20 + lw * i / 100.0, ly, lw / 100.0 + 0.5, 14);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  s.text(20, ly + 28, 11, "0");
  s.text(20 + lw, ly + 28, 11, "1", true);
  s.text(20 + lw + 16, ly + 12, 11, "triangle quality G in the metric (Sec. 4.5)");
  s.text(20, H - 16, 11, "G_min " + format("%.3f", q.G_min) + "  G_avg " + format("%.3f", q.G_avg) +
                         "  theta_min " + format("%.1f", q.theta_min_deg) + "  " +
                         std::to_string(q.number_of_triangles) + " triangles");
  s.close();
}

} // namespace svg
} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_SVG_PICTURES_H
