// SVG picture of a tour: disks, chosen points, the tour polygon and the depot.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "tspcn/io.hpp"

namespace tspcn {
namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

// A circle as itself; any other shape as the outline of its projection on the xy-plane, traced
// by its support points in 96 horizontal directions.
void draw_shape(std::ostream& out, const Shape& shape) {
  Point c;
  double r;
  if (shape.as_circle(c, r) && shape.dimension() == 2) {
    out << fmt::format("<circle cx=\"{:.10g}\" cy=\"{:.10g}\" r=\"{:.10g}\"/>\n", c.x, c.y, r);
    return;
  }
  out << "<polygon points=\"";
  constexpr int kDirections = 96;
  for (int i = 0; i < kDirections; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kDirections;
    const Point p = shape.support_point({std::cos(a), std::sin(a), 0.0});
    out << fmt::format("{:.10g},{:.10g} ", p.x, p.y);
  }
  out << "\"/>\n";
}

}  // namespace

void write_svg(std::ostream& out, const Instance& instance, const Tour& tour,
               const std::string& title) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Target& t : instance.targets()) {
    const Box b = t.shape().bounds();
    x0 = std::min(x0, b.lo.x), x1 = std::max(x1, b.hi.x);
    y0 = std::min(y0, b.lo.y), y1 = std::max(y1, b.hi.y);
  }
  const double span = std::max({x1 - x0, y1 - y0, 1e-9});
  const double pad = 0.03 * span;
  x0 -= pad, y0 -= pad, x1 += pad, y1 += pad;
  const double w = x1 - x0, h = y1 - y0;
  const double px = 1000.0 / std::max(w, h);  // pixels per unit at the default size
  // Marker sizes in instance units, so that they read well at 1000 px for any n.
  const double n = static_cast<double>(instance.size());
  const double dot = std::clamp(4.0 / std::sqrt(std::max(n, 1.0)) * 10.0, 1.2, 4.0) / px;
  // y grows downwards in SVG: flip with a transform.
  out << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.17g} {:.17g}\">\n",
      w * px, h * px + 30, w, h + 30 / px);
  out << fmt::format("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
  out << fmt::format(
      "<text x=\"{:.17g}\" y=\"{:.17g}\" font-family=\"sans-serif\" font-size=\"{:.17g}\" "
      "fill=\"#222\">{}</text>\n",
      8 / px, 20 / px, 16 / px, xml_escape(title));
  out << fmt::format(
      "<g transform=\"translate({:.17g} {:.17g}) scale(1 -1) translate({:.17g} {:.17g})\">\n", 0.0,
      h + 30 / px, -x0, -y0);
  // Line widths in instance units: 1 px at the default size.
  const double line = 1.0 / px;
  out << fmt::format(
      "<g fill=\"#4a90d9\" fill-opacity=\"0.07\" stroke=\"#4a90d9\" stroke-opacity=\"0.6\" "
      "stroke-width=\"{:.6g}\">\n",
      line);
  for (const Target& t : instance.targets())
    if (!t.is_depot && t.reach() > 0) draw_shape(out, t.shape());
  out << "</g>\n";
  if (!tour.points.empty()) {
    out << fmt::format(
        "<polygon fill=\"none\" stroke=\"#d0021b\" stroke-width=\"{:.6g}\" "
        "stroke-linejoin=\"round\" points=\"",
        1.5 * line);
    for (const Point& p : tour.points) out << fmt::format("{:.10g},{:.10g} ", p.x, p.y);
    out << "\"/>\n";
    out << "<g fill=\"#222\">\n";
    for (std::size_t k = 0; k < tour.points.size(); ++k)
      if (!instance[tour.order[k]].is_depot)
        out << fmt::format("<circle cx=\"{:.10g}\" cy=\"{:.10g}\" r=\"{:.6g}\"/>\n",
                           tour.points[k].x, tour.points[k].y, dot);
    out << "</g>\n";
  }
  for (const Target& t : instance.targets())
    if (t.is_depot) {
      const double s = std::max(3.0 * dot, 5.0 / px);
      out << fmt::format(
          "<rect x=\"{:.10g}\" y=\"{:.10g}\" width=\"{:.6g}\" height=\"{:.6g}\" "
          "fill=\"#f5a623\" stroke=\"#222\" stroke-width=\"{:.6g}\"/>\n",
          t.anchor().x - s, t.anchor().y - s, 2 * s, 2 * s, line);
    }
  out << "</g>\n</svg>\n";
}

void write_svg(const std::string& path, const Instance& instance, const Tour& tour,
               const std::string& title) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  write_svg(out, instance, tour, title);
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace tspcn
