// SVG pictures of anisotropic_remesh: the angle histogram of Sec. 4.5 (as in the
// paper's Figs. 14 and 17) and planar meshes colored by quality (as in the paper's 2D
// figures).  Written by hand on purpose: the Debian-packaged SVG writer (cairo's SVG
// surface, used before) turns every label into glyph outlines, so the figures printed on
// a picture (G_min, G_avg, ...) could not be read, searched or tested as text; a few
// <rect>, <polygon> and <text> elements are all these pictures need.

#ifndef APR_CLI_SVG_PICTURES_H
#define APR_CLI_SVG_PICTURES_H

#include <CGAL/Anisotropic_particle_remeshing/mesh_quality.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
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
  // legend
  const double ly = H - 70, lw = 300.0;
  for(int i = 0; i < 100; ++i)
    s.rect(20 + lw * i / 100.0, ly, lw / 100.0 + 0.5, 14, color_scale(i / 99.0));
  s.text(20, ly + 28, 11, "0");
  s.text(20 + lw, ly + 28, 11, "1", true);
  s.text(20 + lw + 16, ly + 12, 11, "legend: triangle quality G in the metric (Sec. 4.5)");
  s.text(20, H - 16, 11, "G_min " + format("%.3f", q.G_min) + "  G_avg " + format("%.3f", q.G_avg) +
                         "  theta_min " + format("%.1f", q.theta_min_deg) + "  theta_avg " +
                         format("%.1f", q.theta_avg_deg) + "  %<30 " + format("%.2f", q.percent_min_angle_below_30) +
                         "  " + std::to_string(q.number_of_triangles) + " triangles");
  return s.close();
}

} // namespace svg
} // namespace cli
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // APR_CLI_SVG_PICTURES_H
