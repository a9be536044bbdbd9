#pragma once
/// @file
/// Orthographic pictures of a scene (person, wheelchair, later robot and trajectories) as one SVG
/// with front, side and top views, part labels and a scale bar — for people to follow, not for
/// speed.
///
/// Views (W as in docs/conventions.md: +x the way the person faces, +y their left, +z up):
/// - Front: seen from ahead of the person; screen right = +y (their left), up = +z.
/// - Side: seen from the person's right; screen right = +x (where they face), up = +z.
/// - Top: seen from above; screen right = +y, screen down = +x (they face down the page, so the
///   top view lines up with the front view's horizontal axis, as in third-angle drawings).
///
/// Outlines are exact projections where that is cheap: a ball projects to a disc of the same radius
/// and a tapered capsule (hull of two balls) to the hull of two discs, drawn as two tangent lines
/// and two arcs (for equal radii: the round-capped stroke outline). A box projects to the convex
/// hull of its 8 corners. A cylinder projects to the hull of its two end ellipses, drawn as the
/// convex hull of kCylinderRimSamples points per rim (outline within r·(1 − cos(π/n)) ≈ 0.2 % of
/// the radius of the true one). Parts are painted far to near along each view direction by their
/// centre (painter's order; exact for the convex, mostly disjoint parts of a body).

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/box.hpp"
#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/cylinder.hpp"

namespace toorad {

/// One of the three orthographic views.
enum class SvgView : int { Front, Side, Top };

/// "front" / "side" / "top".
constexpr const char* to_string(SvgView view) noexcept {
  switch (view) {
    case SvgView::Front:
      return "front";
    case SvgView::Side:
      return "side";
    case SvgView::Top:
      return "top";
  }
  return "unknown";
}

/// How a shape is painted. Colours are any SVG colour string ("#c0392b", "none", "steelblue").
struct SvgStyle {
  std::string fill = "#d5dbe3";
  std::string stroke = "#3d4a5c";
  double stroke_width_px = 1.0;  ///< > 0
  double fill_opacity = 0.85;    ///< [0, 1]
};

/// A shape of an SvgScene, already reduced to points (in W) that its outline is built from.
struct SvgShape {
  enum class Kind { Capsule, Polygon, Polyline };
  Kind kind = Kind::Capsule;
  /// Capsule: the two ball centres; Polygon: points whose projected convex hull is the outline
  /// (box corners, cylinder rims); Polyline: the vertices in order.
  std::vector<Vec<double, 3>> points;
  std::array<double, 2> radii{};  ///< capsule ball radii [m]
  std::string name;               ///< machine name, written as data-part (e.g. "left_forearm")
  std::string label;              ///< text for the front view's callouts; empty = no callout
  SvgStyle style;
};

/// A list of shapes in W to draw, with a title and caption lines.
/// Allocation: every add_* call allocates (this is the picture layer, not a hot path).
class SvgScene {
 public:
  /// Points sampled on each rim of a cylinder.
  static constexpr int kCylinderRimSamples = 48;

  explicit SvgScene(std::string title = "") : title_(std::move(title)) {}

  /// Adds a tapered capsule (a zero-length one is a ball).
  /// @throws InvalidArgument naming `name` when a centre or a radius is not finite, or a radius < 0.
  void add_capsule(const TaperedCapsule<double>& c, std::string name, std::string label = "", SvgStyle style = {}) {
    check_points(name, std::array<Vec<double, 3>, 2>{c.p0, c.p1});
    TOORAD_CHECK(std::isfinite(c.r0) && std::isfinite(c.r1) && c.r0 >= 0 && c.r1 >= 0, "SvgScene capsule '", name,
                 "': radii (", c.r0, ", ", c.r1, ") must be finite and >= 0");
    SvgShape s = make(SvgShape::Kind::Capsule, std::move(name), std::move(label), std::move(style));
    s.points = {c.p0, c.p1};
    s.radii = {c.r0, c.r1};
    shapes_.push_back(std::move(s));
  }

  /// Adds an oriented box.
  /// @throws InvalidArgument naming `name` for a non-finite pose or a half size that is not finite and >= 0.
  void add_box(const OrientedBox<double>& box, std::string name, std::string label = "", SvgStyle style = {}) {
    TOORAD_CHECK(box.X_WB.matrix().allFinite(), "SvgScene box '", name, "': pose must be finite");
    TOORAD_CHECK(box.half_size.allFinite() && (box.half_size.array() >= 0).all(), "SvgScene box '", name,
                 "': half_size must be finite and >= 0");
    SvgShape s = make(SvgShape::Kind::Polygon, std::move(name), std::move(label), std::move(style));
    for (int corner = 0; corner < 8; ++corner) {
      const Vec<double, 3> sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
      s.points.push_back(box.X_WB * Vec<double, 3>(sign.cwiseProduct(box.half_size)));
    }
    shapes_.push_back(std::move(s));
  }

  /// Adds a cylinder.
  /// @throws InvalidArgument naming `name` for non-finite values, a zero axis or a negative size.
  void add_cylinder(const Cylinder<double>& c, std::string name, std::string label = "", SvgStyle style = {}) {
    const Cylinder<double> v = make_cylinder(c.center, c.axis, c.radius, c.length, name.c_str());
    SvgShape s = make(SvgShape::Kind::Polygon, std::move(name), std::move(label), std::move(style));
    const Vec<double, 3> helper = std::abs(v.axis.x()) < 0.9 ? Vec<double, 3>::UnitX() : Vec<double, 3>::UnitY();
    const Vec<double, 3> u = v.axis.cross(helper).normalized();
    const Vec<double, 3> w = v.axis.cross(u);
    for (double end : {-0.5, 0.5}) {
      for (int k = 0; k < kCylinderRimSamples; ++k) {
        const double t = 2 * kPi * k / kCylinderRimSamples;
        s.points.push_back(v.center + end * v.length * v.axis + v.radius * (std::cos(t) * u + std::sin(t) * w));
      }
    }
    shapes_.push_back(std::move(s));
  }

  /// Adds a flat patch: drawn in each view as the convex hull of the points' projections (exact for
  /// a convex planar polygon; a patch of a cloth mesh).
  /// @throws InvalidArgument naming `name` for fewer than three points or a non-finite point.
  void add_polygon(const std::vector<Vec<double, 3>>& points, std::string name, std::string label = "",
                   SvgStyle style = {}) {
    TOORAD_CHECK(points.size() >= 3, "SvgScene polygon '", name, "': needs at least three points");
    check_points(name, points);
    SvgShape s = make(SvgShape::Kind::Polygon, std::move(name), std::move(label), std::move(style));
    s.points = points;
    shapes_.push_back(std::move(s));
  }

  /// Adds an open polyline (a trajectory): stroked (style.fill is ignored), with a dot at every vertex.
  /// @throws InvalidArgument naming `name` for fewer than one point or a non-finite point.
  void add_polyline(const std::vector<Vec<double, 3>>& points, std::string name, std::string label = "",
                    SvgStyle style = {"none", "#c0392b", 2.0, 1.0}) {
    TOORAD_CHECK(!points.empty(), "SvgScene polyline '", name, "': needs at least one point");
    check_points(name, points);
    SvgShape s = make(SvgShape::Kind::Polyline, std::move(name), std::move(label), std::move(style));
    s.points = points;
    shapes_.push_back(std::move(s));
  }

  /// Adds a caption line (written under the views).
  void add_note(std::string line) { notes_.push_back(std::move(line)); }

  const std::string& title() const noexcept { return title_; }
  const std::vector<std::string>& notes() const noexcept { return notes_; }
  const std::vector<SvgShape>& shapes() const noexcept { return shapes_; }

 private:
  static SvgShape make(SvgShape::Kind kind, std::string name, std::string label, SvgStyle style) {
    TOORAD_CHECK(std::isfinite(style.stroke_width_px) && style.stroke_width_px > 0, "SvgScene shape '", name,
                 "': style.stroke_width_px = ", style.stroke_width_px, ": must be finite and > 0");
    TOORAD_CHECK(style.fill_opacity >= 0 && style.fill_opacity <= 1, "SvgScene shape '", name,
                 "': style.fill_opacity = ", style.fill_opacity, ": must be in [0, 1]");
    SvgShape s;
    s.kind = kind;
    s.name = std::move(name);
    s.label = std::move(label);
    s.style = std::move(style);
    return s;
  }
  template <class Points>
  static void check_points(const std::string& name, const Points& points) {
    for (const Vec<double, 3>& p : points)
      TOORAD_CHECK(p.allFinite(), "SvgScene shape '", name, "': point (", p.x(), ", ", p.y(), ", ", p.z(),
                   ") must be finite");
  }

  std::string title_;
  std::vector<std::string> notes_;
  std::vector<SvgShape> shapes_;
};

/// Layout of the rendered picture.
struct SvgOptions {
  double pixels_per_meter = 320;                   ///< one scale for every view, > 0
  double margin_px = 36;                           ///< space around each view, >= 0
  double label_column_px = 130;                    ///< callout columns left and right of the front view, >= 0
  std::array<bool, 3> views = {true, true, true};  ///< front, side, top; at least one
  bool labels = true;                              ///< callouts in the front view (every view has a tooltip)
  bool floor = true;                               ///< the floor line (z = 0) in the front and side views
};

namespace detail {

/// Screen-independent projection: (u, v) with v up, and the depth toward the viewer.
inline Vec<double, 2> svg_project(SvgView view, const Vec<double, 3>& p) noexcept {
  switch (view) {
    case SvgView::Front:
      return {p.y(), p.z()};
    case SvgView::Side:
      return {p.x(), p.z()};
    case SvgView::Top:
      return {p.y(), -p.x()};
  }
  return {0, 0};
}
inline double svg_depth(SvgView view, const Vec<double, 3>& p) noexcept {
  switch (view) {
    case SvgView::Front:
      return p.x();
    case SvgView::Side:
      return -p.y();
    case SvgView::Top:
      return p.z();
  }
  return 0;
}

/// Outer tangent points of the hull of discs (c0, r0) and (c1, r1): {a0, a1, b1, b0}, where a0–a1
/// and b1–b0 are the two tangent segments. Empty (false) when one disc contains the other.
inline bool circle_hull_tangents(const Vec<double, 2>& c0, double r0, const Vec<double, 2>& c1, double r1,
                                 std::array<Vec<double, 2>, 4>& out) noexcept {
  const Vec<double, 2> d = c1 - c0;
  const double len = d.norm();
  if (len + std::min(r0, r1) <= std::max(r0, r1) || len <= 0) return false;
  const Vec<double, 2> e = d / len;
  const Vec<double, 2> perp(-e.y(), e.x());
  const double c = (r0 - r1) / len;
  const double s = std::sqrt(std::max(0.0, 1 - c * c));
  const Vec<double, 2> n_plus = c * e + s * perp, n_minus = c * e - s * perp;
  out = {c0 + r0 * n_plus, c1 + r1 * n_plus, c1 + r1 * n_minus, c0 + r0 * n_minus};
  return true;
}

/// Convex hull (counter-clockwise in (u, v), no collinear points) of a point set; Andrew's monotone chain.
inline std::vector<Vec<double, 2>> convex_hull_2d(std::vector<Vec<double, 2>> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  auto cross = [](const Vec<double, 2>& o, const Vec<double, 2>& a, const Vec<double, 2>& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vec<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// The double-precision copies of shapes that SvgScene stores (the picture layer works in double).
template <class Scalar>
TaperedCapsule<double> svg_double(const TaperedCapsule<Scalar>& c) {
  return {c.p0.template cast<double>(), c.p1.template cast<double>(), static_cast<double>(c.r0),
          static_cast<double>(c.r1)};
}
template <class Scalar>
OrientedBox<double> svg_double(const OrientedBox<Scalar>& b) {
  OrientedBox<double> out;
  out.X_WB = b.X_WB.template cast<double>();
  out.half_size = b.half_size.template cast<double>();
  return out;
}
template <class Scalar>
Cylinder<double> svg_double(const Cylinder<Scalar>& c) {
  return {c.center.template cast<double>(), c.axis.template cast<double>(), static_cast<double>(c.radius),
          static_cast<double>(c.length)};
}

/// Appends a number with two decimals, independent of the C/C++ locale.
inline void svg_number(std::string& out, double value) {
  char buffer[48];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, 2);
  out.append(buffer, r.ptr);
}

/// Appends text with the five XML special characters escaped, and control characters and broken
/// UTF-8 (which XML does not allow) spelt out as "\\xNN" (core/check.hpp, printable).
inline void svg_text(std::string& out, std::string_view text) {
  for (char ch : printable(std::string(text))) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
}

/// Builds SVG text with attribute helpers.
class SvgWriter {
 public:
  std::string& str() noexcept { return s_; }
  SvgWriter& raw(std::string_view text) {
    s_ += text;
    return *this;
  }
  SvgWriter& num(double v) {
    svg_number(s_, v);
    return *this;
  }
  SvgWriter& text(std::string_view t) {
    svg_text(s_, t);
    return *this;
  }
  SvgWriter& attr(std::string_view name, double v) {
    s_ += ' ';
    s_ += name;
    s_ += "=\"";
    num(v);
    s_ += '"';
    return *this;
  }
  SvgWriter& attr(std::string_view name, std::string_view v) {
    s_ += ' ';
    s_ += name;
    s_ += "=\"";
    text(v);
    s_ += '"';
    return *this;
  }
  SvgWriter& point(const Vec<double, 2>& p) {
    num(p.x());
    s_ += ',';
    num(p.y());
    return *this;
  }

 private:
  std::string s_;
};

/// Chooses a round scale-bar length not longer than `max_m`.
inline double svg_scale_bar_length(double max_m) noexcept {
  constexpr double kNice[] = {5, 2, 1, 0.5, 0.25, 0.2, 0.1, 0.05, 0.02, 0.01};
  for (double v : kNice)
    if (v <= max_m) return v;
  return kNice[std::size(kNice) - 1];
}

/// Extent of the projections of every shape in a view, with ball radii.
struct SvgExtent {
  Vec<double, 2> lo = Vec<double, 2>::Constant(1e300), hi = Vec<double, 2>::Constant(-1e300);
  void add(const Vec<double, 2>& p, double r = 0) {
    lo = lo.cwiseMin(p - Vec<double, 2>::Constant(r));
    hi = hi.cwiseMax(p + Vec<double, 2>::Constant(r));
  }
  bool empty() const noexcept { return lo.x() > hi.x(); }
};

inline SvgExtent svg_extent(const SvgScene& scene, SvgView view, bool floor) {
  SvgExtent e;
  for (const SvgShape& s : scene.shapes())
    for (std::size_t i = 0; i < s.points.size(); ++i)
      e.add(svg_project(view, s.points[i]), s.kind == SvgShape::Kind::Capsule ? s.radii[i] : 0.0);
  if (e.empty()) {  // nothing to draw: a 1 m square around the origin
    e.add(Vec<double, 2>(-0.5, -0.5));
    e.add(Vec<double, 2>(0.5, 0.5));
  }
  if (floor && view != SvgView::Top) {
    e.lo.y() = std::min(e.lo.y(), 0.0);
    e.hi.y() = std::max(e.hi.y(), 0.0);
  }
  return e;
}

inline Vec<double, 3> svg_centre(const SvgShape& s) {
  Vec<double, 3> c = Vec<double, 3>::Zero();
  for (const Vec<double, 3>& p : s.points) c += p;
  return c / static_cast<double>(s.points.size());
}

/// Appends the `style` attributes of a shape.
inline void svg_style(SvgWriter& w, const SvgStyle& st, bool filled) {
  if (filled) {
    w.attr("fill", st.fill).attr("fill-opacity", st.fill_opacity);
  } else {
    w.attr("fill", "none");
  }
  w.attr("stroke", st.stroke).attr("stroke-width", st.stroke_width_px);
}

}  // namespace detail

/// Renders the scene as a standalone SVG 1.1 document: a title line, the selected views side by
/// side (each with a caption saying where it is seen from and a scale bar; the same scale in
/// every view), callouts naming the labelled shapes in the front view, and the notes under the
/// views. Every shape is an element with `data-part` (its name) and a `<title>` tooltip, inside a
/// `<g data-view="front|side|top">` group. Output is deterministic and locale-independent.
/// @throws InvalidArgument naming the bad SvgOptions field.
/// Allocation: yes (returns the document). Complexity: O(views × (shapes·log shapes + points·log points)).
inline std::string render_svg(const SvgScene& scene, const SvgOptions& options = {}) {
  TOORAD_CHECK(
      std::isfinite(options.pixels_per_meter) && options.pixels_per_meter > 0 && options.pixels_per_meter <= 1e5,
      "SvgOptions.pixels_per_meter = ", options.pixels_per_meter, ": must be finite, > 0 and <= 100000");
  TOORAD_CHECK(std::isfinite(options.margin_px) && options.margin_px >= 0 && options.margin_px <= 1e4,
               "SvgOptions.margin_px = ", options.margin_px, ": must be finite, >= 0 and <= 10000");
  TOORAD_CHECK(std::isfinite(options.label_column_px) && options.label_column_px >= 0 && options.label_column_px <= 1e4,
               "SvgOptions.label_column_px = ", options.label_column_px, ": must be finite, >= 0 and <= 10000");
  TOORAD_CHECK(options.views[0] || options.views[1] || options.views[2],
               "SvgOptions.views: at least one of front, side, top must be drawn");
  using detail::SvgWriter;
  using V2 = Vec<double, 2>;
  const double s = options.pixels_per_meter, margin = options.margin_px;
  constexpr double kTitleHeight = 34, kCaptionHeight = 22, kScaleBarHeight = 34, kNoteHeight = 16, kLabelSpacing = 14;
  constexpr double kCharWidth = 6.8;  // a generous average advance of 12 px sans-serif text
  const char* kViewCaption[] = {"front: seen from ahead (their left on the right)",
                                "side: seen from their right (they face right)",
                                "top: seen from above (they face down the page)"};

  struct Panel {
    SvgView view;
    detail::SvgExtent extent;
    double x0 = 0, width = 0, inner_x0 = 0;
  };
  std::vector<Panel> panels;
  double x = 0, content_height = 0;
  for (int v = 0; v < 3; ++v) {
    if (!options.views[static_cast<std::size_t>(v)]) continue;
    Panel p{static_cast<SvgView>(v), detail::svg_extent(scene, static_cast<SvgView>(v), options.floor)};
    const bool callouts = options.labels && p.view == SvgView::Front;
    const double columns = callouts ? options.label_column_px : 0;
    const double drawing = 2 * (margin + columns) + (p.extent.hi.x() - p.extent.lo.x()) * s;
    const double caption = kCharWidth * static_cast<double>(std::string_view(kViewCaption[v]).size()) + 2 * margin;
    p.x0 = x;
    p.width = std::max(drawing, caption);
    p.inner_x0 = x + margin + columns + (p.width - drawing) / 2;
    x += p.width;
    content_height = std::max(content_height, (p.extent.hi.y() - p.extent.lo.y()) * s);
    panels.push_back(p);
  }
  // One scale-bar length for every view (they share the scale): the longest that fits them all.
  double bar_limit = 1e300;
  for (const Panel& p : panels) bar_limit = std::min(bar_limit, 0.4 * (p.extent.hi.x() - p.extent.lo.x()));
  const double bar_m = detail::svg_scale_bar_length(bar_limit);
  double width = std::max(x, 320.0);
  for (const std::string& note : scene.notes())
    width = std::max(width, kCharWidth * static_cast<double>(note.size()) + 24);
  const double views_top = kTitleHeight + kCaptionHeight;
  const double views_bottom = views_top + margin + content_height + margin;
  const double height = views_bottom + kScaleBarHeight + kNoteHeight * static_cast<double>(scene.notes().size()) + 8;

  SvgWriter w;
  w.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"")
      .attr("width", width)
      .attr("height", height)
      .raw(" viewBox=\"0 0 ")
      .num(width)
      .raw(" ")
      .num(height)
      .raw("\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n");
  w.raw("<title>").text(scene.title().empty() ? "toorad scene" : scene.title()).raw("</title>\n");
  w.raw("<rect x=\"0\" y=\"0\"").attr("width", width).attr("height", height).raw(" fill=\"white\"/>\n");
  w.raw("<text x=\"12\" y=\"23\" font-size=\"16\" font-weight=\"bold\">").text(scene.title()).raw("</text>\n");

  for (const Panel& panel : panels) {
    const V2 lo = panel.extent.lo;
    const double top = views_top + margin, hi_v = panel.extent.hi.y();
    auto screen = [&](const V2& uv) { return V2(panel.inner_x0 + (uv.x() - lo.x()) * s, top + (hi_v - uv.y()) * s); };
    const SvgView view = panel.view;
    w.raw("<g").attr("data-view", to_string(view)).raw(">\n");
    w.raw("<text")
        .attr("x", panel.x0 + margin)
        .attr("y", kTitleHeight + 14)
        .raw(" font-size=\"12\" fill=\"#555\">")
        .text(kViewCaption[static_cast<int>(view)])
        .raw("</text>\n");
    if (options.floor && view != SvgView::Top) {
      const double y = screen(V2(0, 0)).y();
      w.raw("<line")
          .attr("x1", panel.x0 + margin / 2)
          .attr("y1", y)
          .attr("x2", panel.x0 + panel.width - margin / 2)
          .attr("y2", y)
          .raw(" stroke=\"#8c7b6b\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\" data-part=\"floor\"/>\n");
    }
    // Painter's order: far to near by centre depth, polylines (trajectories) on top; stable for ties.
    std::vector<std::size_t> order(scene.shapes().size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const SvgShape &sa = scene.shapes()[a], &sb = scene.shapes()[b];
      const bool la = sa.kind == SvgShape::Kind::Polyline, lb = sb.kind == SvgShape::Kind::Polyline;
      if (la != lb) return lb;
      return detail::svg_depth(view, detail::svg_centre(sa)) < detail::svg_depth(view, detail::svg_centre(sb));
    });
    for (std::size_t index : order) {
      const SvgShape& shape = scene.shapes()[index];
      auto open = [&](const char* element) {
        w.raw("<").raw(element).attr("data-part", shape.name);
        detail::svg_style(w, shape.style, shape.kind != SvgShape::Kind::Polyline);
      };
      auto close = [&](const char* element) {
        w.raw("><title>")
            .text(shape.label.empty() ? shape.name : shape.label)
            .raw("</title></")
            .raw(element)
            .raw(">\n");
      };
      switch (shape.kind) {
        case SvgShape::Kind::Capsule: {
          const V2 c0 = screen(detail::svg_project(view, shape.points[0]));
          const V2 c1 = screen(detail::svg_project(view, shape.points[1]));
          const double r0 = shape.radii[0] * s, r1 = shape.radii[1] * s;
          std::array<V2, 4> t;
          if (!detail::circle_hull_tangents(c0, r0, c1, r1, t)) {
            const bool first = r0 >= r1;
            const V2 c = first ? c0 : c1;
            open("circle");
            w.attr("cx", c.x()).attr("cy", c.y()).attr("r", first ? r0 : r1);
            close("circle");
            break;
          }
          // Arc on disc 1 runs from +φ to −φ through the axis direction, on disc 0 through its
          // opposite: both in the negative-angle sense (sweep 0); large when that disc is bigger.
          open("path");
          w.raw(" d=\"M")
              .point(t[0])
              .raw(" L")
              .point(t[1])
              .raw(" A")
              .num(r1)
              .raw(",")
              .num(r1)
              .raw(r1 > r0 ? " 0 1 0 " : " 0 0 0 ")
              .point(t[2])
              .raw(" L")
              .point(t[3])
              .raw(" A")
              .num(r0)
              .raw(",")
              .num(r0)
              .raw(r0 > r1 ? " 0 1 0 " : " 0 0 0 ")
              .point(t[0])
              .raw(" Z\"");
          close("path");
          break;
        }
        case SvgShape::Kind::Polygon: {
          std::vector<V2> projected;
          projected.reserve(shape.points.size());
          for (const auto& p : shape.points) projected.push_back(screen(detail::svg_project(view, p)));
          const std::vector<V2> hull = detail::convex_hull_2d(std::move(projected));
          open("polygon");
          w.raw(" points=\"");
          for (std::size_t i = 0; i < hull.size(); ++i) w.raw(i ? " " : "").point(hull[i]);
          w.raw("\" stroke-linejoin=\"round\"");
          close("polygon");
          break;
        }
        case SvgShape::Kind::Polyline: {
          w.raw("<g").attr("data-part", shape.name).raw(">");
          open("polyline");
          w.raw(" points=\"");
          for (std::size_t i = 0; i < shape.points.size(); ++i)
            w.raw(i ? " " : "").point(screen(detail::svg_project(view, shape.points[i])));
          w.raw("\" stroke-linejoin=\"round\" stroke-linecap=\"round\"");
          close("polyline");
          for (const auto& p : shape.points) {
            const V2 q = screen(detail::svg_project(view, p));
            w.raw("<circle")
                .attr("cx", q.x())
                .attr("cy", q.y())
                .attr("r", 1.5 * shape.style.stroke_width_px)
                .attr("fill", shape.style.stroke)
                .raw("/>");
          }
          w.raw("</g>\n");
          break;
        }
      }
    }
    if (options.labels && view == SvgView::Front) {
      // Callouts: labels in two columns beside the view (by which half their part projects into),
      // in the vertical order of their parts, spread to at least kLabelSpacing apart.
      struct Callout {
        V2 anchor;
        double y;
        const std::string* label;
      };
      std::array<std::vector<Callout>, 2> columns;
      const double mid = panel.inner_x0 + (panel.extent.hi.x() - lo.x()) * s / 2;
      for (const SvgShape& shape : scene.shapes()) {
        if (shape.label.empty()) continue;
        const V2 anchor = screen(detail::svg_project(view, detail::svg_centre(shape)));
        columns[anchor.x() < mid ? 0 : 1].push_back({anchor, anchor.y(), &shape.label});
      }
      for (int side = 0; side < 2; ++side) {
        std::vector<Callout>& col = columns[static_cast<std::size_t>(side)];
        std::stable_sort(col.begin(), col.end(),
                         [](const Callout& a, const Callout& b) { return a.anchor.y() < b.anchor.y(); });
        for (std::size_t i = 1; i < col.size(); ++i) col[i].y = std::max(col[i].y, col[i - 1].y + kLabelSpacing);
        const double bottom = views_bottom - 4;
        if (!col.empty() && col.back().y > bottom) {
          col.back().y = bottom;
          for (std::size_t i = col.size() - 1; i-- > 0;) col[i].y = std::min(col[i].y, col[i + 1].y - kLabelSpacing);
        }
        const double text_x =
            side == 0 ? panel.inner_x0 - margin / 2 : panel.x0 + panel.width - options.label_column_px - margin / 2;
        const double elbow_x = side == 0 ? text_x + 4 : text_x - 4;
        for (const Callout& c : col) {
          w.raw("<polyline points=\"")
              .point(c.anchor)
              .raw(" ")
              .point(V2(elbow_x, c.y))
              .raw("\" fill=\"none\" stroke=\"#7f8c8d\" stroke-width=\"0.7\"/>");
          w.raw("<circle").attr("cx", c.anchor.x()).attr("cy", c.anchor.y()).raw(" r=\"1.8\" fill=\"#7f8c8d\"/>");
          w.raw("<text")
              .attr("x", side == 0 ? text_x : text_x + 2)
              .attr("y", c.y + 4)
              .attr("text-anchor", side == 0 ? "end" : "start")
              .raw(" font-size=\"11\">")
              .text(*c.label)
              .raw("</text>\n");
        }
      }
    }
    // Scale bar, bottom left of the view.
    const double bx = panel.x0 + margin, by = views_bottom + 12;
    w.raw("<g data-part=\"scale_bar\" stroke=\"black\" stroke-width=\"1.5\"><line")
        .attr("x1", bx)
        .attr("y1", by)
        .attr("x2", bx + bar_m * s)
        .attr("y2", by)
        .raw("/><line")
        .attr("x1", bx)
        .attr("y1", by - 4)
        .attr("x2", bx)
        .attr("y2", by + 4)
        .raw("/><line")
        .attr("x1", bx + bar_m * s)
        .attr("y1", by - 4)
        .attr("x2", bx + bar_m * s)
        .attr("y2", by + 4)
        .raw("/><text stroke=\"none\"")
        .attr("x", bx + bar_m * s + 6)
        .attr("y", by + 4)
        .raw(" font-size=\"11\">");
    char bar_text[32];
    const auto bar_end = std::to_chars(bar_text, bar_text + sizeof(bar_text), bar_m);
    w.raw(std::string_view(bar_text, static_cast<std::size_t>(bar_end.ptr - bar_text))).raw(" m</text></g>\n");
    w.raw("</g>\n");
  }
  double note_y = views_bottom + kScaleBarHeight + 8;
  for (const std::string& note : scene.notes()) {
    w.raw("<text x=\"12\"").attr("y", note_y).raw(" font-size=\"12\">").text(note).raw("</text>\n");
    note_y += kNoteHeight;
  }
  w.raw("</svg>\n");
  return std::move(w.str());
}

}  // namespace toorad
