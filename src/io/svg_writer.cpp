// SVG picture of routes: the targets, the chosen points, each route in its own colour, the depot
// and the ends of open paths.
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

// A view of the scene: the xy-plane seen from above, or the xz-plane seen from the side.
struct View {
  bool side;
  double u(Point p) const { return p.x; }
  double v(Point p) const { return side ? p.z : p.y; }
  Point direction(double a) const {
    return side ? Point{std::cos(a), 0.0, std::sin(a)} : Point{std::cos(a), std::sin(a), 0.0};
  }
};

// A disk as a circle; any other shape as the outline of its projection on the view's plane,
// traced by its support points in 96 directions of that plane.
void draw_shape(std::ostream& out, const Shape& shape, const View& view) {
  Point c;
  double r;
  if (shape.as_circle(c, r)) {  // a disk, or a ball seen from any side
    out << fmt::format("<circle cx=\"{:.10g}\" cy=\"{:.10g}\" r=\"{:.10g}\"/>\n", view.u(c),
                       view.v(c), r);
    return;
  }
  out << "<polygon points=\"";
  constexpr int kDirections = 96;
  for (int i = 0; i < kDirections; ++i) {
    const Point p = shape.support_point(view.direction(2.0 * std::numbers::pi * i / kDirections));
    out << fmt::format("{:.10g},{:.10g} ", view.u(p), view.v(p));
  }
  out << "\"/>\n";
}

struct Frame {
  double u0, v0, u1, v1;
};

// The routes' colours, in turn (the first: a single tour's red).
constexpr const char* kRouteColours[] = {"#d0021b", "#2a7d2e", "#7b3fb5", "#e07b00",
                                         "#0a7ea4", "#8b572a", "#c2188b", "#4a4a4a"};
const char* route_colour(std::size_t r) {
  return kRouteColours[r % (sizeof kRouteColours / sizeof kRouteColours[0])];
}

Frame frame_of(const Instance& instance, std::span<const Tour> tours, const View& view) {
  Frame f{1e300, 1e300, -1e300, -1e300};
  auto add = [&](double u, double v) {
    f.u0 = std::min(f.u0, u), f.u1 = std::max(f.u1, u);
    f.v0 = std::min(f.v0, v), f.v1 = std::max(f.v1, v);
  };
  for (const Target& t : instance.targets()) {
    const Box b = t.shape().bounds();
    add(b.lo.x, view.side ? b.lo.z : b.lo.y);
    add(b.hi.x, view.side ? b.hi.z : b.hi.y);
  }
  for (const Tour& tour : tours)
    for (Point p : tour.points) add(view.u(p), view.v(p));
  const double span = std::max({f.u1 - f.u0, f.v1 - f.v0, 1e-9});
  const double pad = 0.03 * span;
  return {f.u0 - pad, f.v0 - pad, f.u1 + pad, f.v1 + pad};
}

// One view, drawn in a group placed at (left, top) in pixels, `px` pixels per unit.
void draw_view(std::ostream& out, const Instance& instance, std::span<const Tour> tours,
               const View& view, const Frame& f, double left, double top, double px,
               const std::string& label) {
  const double h = f.v1 - f.v0;
  const double n = static_cast<double>(instance.size());
  // Marker sizes and line widths in instance units: a few pixels at the default size.
  const double dot = std::clamp(4.0 / std::sqrt(std::max(n, 1.0)) * 10.0, 1.2, 4.0) / px;
  const double line = 1.0 / px;
  out << fmt::format(
      "<text x=\"{:.6g}\" y=\"{:.6g}\" font-family=\"sans-serif\" font-size=\"13\" "
      "fill=\"#555\">{}</text>\n",
      left + 4, top - 4, label);
  // v grows downwards in SVG: flip with a transform.
  out << fmt::format(
      "<g transform=\"translate({:.17g} {:.17g}) scale({:.17g} {:.17g}) translate({:.17g} "
      "{:.17g})\">\n",
      left, top + h * px, px, -px, -f.u0, -f.v0);
  out << fmt::format(
      "<g fill=\"#4a90d9\" fill-opacity=\"0.07\" stroke=\"#4a90d9\" stroke-opacity=\"0.6\" "
      "stroke-width=\"{:.6g}\">\n",
      line);
  for (const Target& t : instance.targets())
    if (t.is_stop() && t.reach() > 0) draw_shape(out, t.shape(), view);
  out << "</g>\n";
  // The points the shapes mark (a cone's apex: the weld it reaches).
  out << "<g fill=\"#4a90d9\">\n";
  for (const Target& t : instance.targets())
    for (Point k : t.is_stop() ? t.shape().key_points() : std::vector<Point>{})
      out << fmt::format("<circle cx=\"{:.10g}\" cy=\"{:.10g}\" r=\"{:.6g}\"/>\n", view.u(k),
                         view.v(k), 0.6 * dot);
  out << "</g>\n";
  for (std::size_t r = 0; r < tours.size(); ++r) {
    const Tour& tour = tours[r];
    if (tour.points.empty()) continue;
    out << fmt::format(
        "<{} fill=\"none\" stroke=\"{}\" stroke-width=\"{:.6g}\" "
        "stroke-linejoin=\"round\" points=\"",
        tour.open ? "polyline" : "polygon", route_colour(r), 1.5 * line);
    for (const Point& p : tour.points) out << fmt::format("{:.10g},{:.10g} ", view.u(p), view.v(p));
    out << "\"/>\n";
    out << "<g fill=\"#222\">\n";
    for (std::size_t k = 0; k < tour.points.size(); ++k)
      if (instance[tour.order[k]].is_stop())
        out << fmt::format("<circle cx=\"{:.10g}\" cy=\"{:.10g}\" r=\"{:.6g}\"/>\n",
                           view.u(tour.points[k]), view.v(tour.points[k]), dot);
    out << "</g>\n";
  }
  // The depot and a path's start: orange squares; a path's end: a green square. An end that is
  // free is marked at the path's first or last point, as a ring.
  const double s = std::max(3.0 * dot, 5.0 / px);
  auto mark = [&](Point a, const char* colour, bool fixed) {
    if (fixed)
      out << fmt::format(
          "<rect x=\"{:.10g}\" y=\"{:.10g}\" width=\"{:.6g}\" height=\"{:.6g}\" "
          "fill=\"{}\" stroke=\"#222\" stroke-width=\"{:.6g}\"/>\n",
          view.u(a) - s, view.v(a) - s, 2 * s, 2 * s, colour, line);
    else
      out << fmt::format(
          "<circle cx=\"{:.10g}\" cy=\"{:.10g}\" r=\"{:.6g}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"{:.6g}\"/>\n",
          view.u(a), view.v(a), 1.3 * s, colour, 2 * line);
  };
  for (const Target& t : instance.targets())
    if (t.role == Target::Role::kDepot || t.role == Target::Role::kStart)
      mark(t.anchor(), "#f5a623", true);
    else if (t.role == Target::Role::kEnd)
      mark(t.anchor(), "#7ed321", true);
  const Route& route = instance.route();
  for (const Tour& tour : tours)
    if (tour.open && !tour.points.empty()) {
      if (route.start() < 0) mark(tour.points.front(), "#f5a623", false);
      if (route.end() < 0) mark(tour.points.back(), "#7ed321", false);
    }
  out << "</g>\n";
}

}  // namespace

// 2D: the plane. 3D: the view from above and, below it, the view from the side (x, z). Several
// routes: a line under the title gives each one's length in its colour.
void write_svg(std::ostream& out, const Instance& instance, std::span<const Tour> tours,
               const std::string& title) {
  const View top{false}, side{true};
  const Frame ft = frame_of(instance, tours, top);
  const bool three_d = instance.dimension() == 3;
  const Frame fs = three_d ? frame_of(instance, tours, side) : ft;
  const double width = std::max(ft.u1 - ft.u0, 1e-300);
  const double px = 1000.0 / std::max(width, ft.v1 - ft.v0);  // pixels per unit
  const double header = tours.size() > 1 ? 66 : 46, gap = 30;
  const double top_h = (ft.v1 - ft.v0) * px;
  const double side_h = three_d ? (fs.v1 - fs.v0) * px : 0.0;
  const double total_w = std::max(width, three_d ? fs.u1 - fs.u0 : 0.0) * px;
  const double total_h = header + top_h + (three_d ? gap + side_h : 0.0);
  out << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.17g} {:.17g}\">\n",
      total_w, total_h, total_w, total_h);
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << fmt::format(
      "<text x=\"8\" y=\"20\" font-family=\"sans-serif\" font-size=\"16\" "
      "fill=\"#222\">{}</text>\n",
      xml_escape(title));
  if (tours.size() > 1) {
    out << "<text x=\"8\" y=\"40\" font-family=\"sans-serif\" font-size=\"13\" "
           "xml:space=\"preserve\">";
    for (std::size_t r = 0; r < tours.size(); ++r)
      out << fmt::format("<tspan fill=\"{}\">route {}: {:.6f}   </tspan>", route_colour(r), r + 1,
                         tours[r].length);
    out << "</text>\n";
  }
  draw_view(out, instance, tours, top, ft, 0.0, header, px, three_d ? "top view (x, y)" : "");
  if (three_d)
    draw_view(out, instance, tours, side, fs, 0.0, header + top_h + gap, px, "side view (x, z)");
  out << "</svg>\n";
}

void write_svg(std::ostream& out, const Instance& instance, const Tour& tour,
               const std::string& title) {
  write_svg(out, instance, std::span<const Tour>(&tour, 1), title);
}

void write_svg(const std::string& path, const Instance& instance, std::span<const Tour> tours,
               const std::string& title) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  write_svg(out, instance, tours, title);
  if (!out) throw InputError(path + ": write failed");
}

void write_svg(const std::string& path, const Instance& instance, const Tour& tour,
               const std::string& title) {
  write_svg(path, instance, std::span<const Tour>(&tour, 1), title);
}

}  // namespace tspcn
