// examples/svg.hpp — a tiny, dependency-free SVG writer shared by the dualq examples.
//
// Not part of the library. It knows just enough to draw the examples' pictures: lines,
// polylines, polygons, circles, arrows and text inside rectangular panels, each panel with
// its own world → pixel mapping (y up, like the math). Numbers are written with two decimals,
// so the files are deterministic and diff well.
//
//   svg::document doc(900, 400);
//   svg::panel p = doc.add_panel(10, 10, 280, 280, -2, 2, -2, 2, "title");
//   p.polyline(points, "#1f77b4", 1.5);
//   doc.save("picture.svg");
#pragma once

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace svg {

/// A point in world coordinates of a panel (or in pixels of the document).
struct xy {
  double x, y;
};

/// Stroke style: colour, width (px), dash pattern ("" for solid), opacity.
struct stroke {
  std::string colour = "#000000";
  double width = 1.0;
  std::string dash = "";
  double opacity = 1.0;
};

namespace detail {
inline std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  if (s == "-0.00") s = "0.00";
  return s;
}
inline std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}
inline std::string stroke_attributes(const stroke& s) {
  std::string a = " stroke=\"" + s.colour + "\" stroke-width=\"" + number(s.width) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + s.dash + "\"";
  if (s.opacity < 1.0) a += " stroke-opacity=\"" + number(s.opacity) + "\"";
  return a + " stroke-linecap=\"round\" stroke-linejoin=\"round\"";
}
}  // namespace detail

class document;

/// A rectangular region of the document with a world window [x_min, x_max] × [y_min, y_max]
/// mapped onto it (y pointing up). The aspect ratio is kept: the window is centred and
/// padded in the longer direction.
class panel {
 public:
  panel(std::ostringstream* out, double left, double top, double width, double height,
        double x_min, double x_max, double y_min, double y_max)
      : out_(out), left_(left), top_(top), width_(width), height_(height) {
    const double sx = width / (x_max - x_min), sy = height / (y_max - y_min);
    scale_ = sx < sy ? sx : sy;
    centre_x_ = 0.5 * (x_min + x_max);
    centre_y_ = 0.5 * (y_min + y_max);
  }

  /// World → document pixels.
  xy pixel(xy p) const {
    return {left_ + 0.5 * width_ + (p.x - centre_x_) * scale_, top_ + 0.5 * height_ - (p.y - centre_y_) * scale_};
  }
  double scale() const { return scale_; }

  void line(xy a, xy b, const stroke& s) const {
    const xy pa = pixel(a), pb = pixel(b);
    *out_ << "<line x1=\"" << detail::number(pa.x) << "\" y1=\"" << detail::number(pa.y) << "\" x2=\""
          << detail::number(pb.x) << "\" y2=\"" << detail::number(pb.y) << "\"" << detail::stroke_attributes(s)
          << "/>\n";
  }
  void polyline(const std::vector<xy>& points, const stroke& s) const { path(points, s, false, "none", 1.0); }
  /// A closed polygon, filled with `fill` ("none" for an outline) at `fill_opacity`.
  void polygon(const std::vector<xy>& points, const stroke& s, const std::string& fill = "none",
               double fill_opacity = 1.0) const {
    path(points, s, true, fill, fill_opacity);
  }
  /// A disc of `radius_px` pixels (the radius does not scale with the world).
  void dot(xy centre, double radius_px, const std::string& fill) const {
    const xy c = pixel(centre);
    *out_ << "<circle cx=\"" << detail::number(c.x) << "\" cy=\"" << detail::number(c.y) << "\" r=\""
          << detail::number(radius_px) << "\" fill=\"" << fill << "\"/>\n";
  }
  /// A circle of world radius r.
  void circle(xy centre, double r, const stroke& s) const {
    const xy c = pixel(centre);
    *out_ << "<circle cx=\"" << detail::number(c.x) << "\" cy=\"" << detail::number(c.y) << "\" r=\""
          << detail::number(r * scale_) << "\" fill=\"none\"" << detail::stroke_attributes(s) << "/>\n";
  }
  /// A line with an arrow head at b (head size in pixels).
  void arrow(xy a, xy b, const stroke& s, double head_px = 7.0) const {
    line(a, b, s);
    const xy pa = pixel(a), pb = pixel(b);
    const double dx = pb.x - pa.x, dy = pb.y - pa.y;
    const double length = std::sqrt(dx * dx + dy * dy);
    if (length < 1e-9) return;
    const double ux = dx / length, uy = dy / length;
    const xy left{pb.x - head_px * ux + 0.45 * head_px * uy, pb.y - head_px * uy - 0.45 * head_px * ux};
    const xy right{pb.x - head_px * ux - 0.45 * head_px * uy, pb.y - head_px * uy + 0.45 * head_px * ux};
    *out_ << "<path d=\"M" << detail::number(pb.x) << ' ' << detail::number(pb.y) << " L" << detail::number(left.x)
          << ' ' << detail::number(left.y) << " L" << detail::number(right.x) << ' ' << detail::number(right.y)
          << " Z\" fill=\"" << s.colour << "\"/>\n";
  }
  /// Text at a world position; anchor is "start", "middle" or "end".
  void text(xy at, const std::string& words, double size_px = 12.0, const std::string& anchor = "start",
            const std::string& colour = "#222222") const {
    const xy p = pixel(at);
    text_pixels(p, words, size_px, anchor, colour);
  }
  /// Text at an offset in pixels from the panel's top-left corner.
  void label(double dx_px, double dy_px, const std::string& words, double size_px = 13.0,
             const std::string& anchor = "start", const std::string& colour = "#222222") const {
    text_pixels({left_ + dx_px, top_ + dy_px}, words, size_px, anchor, colour);
  }
  double width() const { return width_; }
  double height() const { return height_; }

 private:
  void path(const std::vector<xy>& points, const stroke& s, bool closed, const std::string& fill,
            double fill_opacity) const {
    if (points.empty()) return;
    *out_ << "<path d=\"";
    for (std::size_t i = 0; i < points.size(); ++i) {
      const xy p = pixel(points[i]);
      *out_ << (i == 0 ? "M" : " L") << detail::number(p.x) << ' ' << detail::number(p.y);
    }
    if (closed) *out_ << " Z";
    *out_ << "\" fill=\"" << fill << "\"";
    if (fill != "none" && fill_opacity < 1.0) *out_ << " fill-opacity=\"" << detail::number(fill_opacity) << "\"";
    *out_ << detail::stroke_attributes(s) << "/>\n";
  }
  void text_pixels(xy p, const std::string& words, double size_px, const std::string& anchor,
                   const std::string& colour) const {
    *out_ << "<text x=\"" << detail::number(p.x) << "\" y=\"" << detail::number(p.y) << "\" font-size=\""
          << detail::number(size_px) << "\" text-anchor=\"" << anchor << "\" fill=\"" << colour
          << "\">" << detail::escape(words) << "</text>\n";
  }

  std::ostringstream* out_;
  double left_, top_, width_, height_;
  double scale_, centre_x_, centre_y_;
};

/// An SVG document of a fixed pixel size with a white background.
class document {
 public:
  document(double width, double height) : width_(width), height_(height) {}

  /// A panel at (left, top) of size width × height pixels showing the world window
  /// [x_min, x_max] × [y_min, y_max], framed by a light border, with an optional title.
  panel add_panel(double left, double top, double width, double height, double x_min, double x_max,
                  double y_min, double y_max, const std::string& title = "") {
    body_ << "<rect x=\"" << detail::number(left) << "\" y=\"" << detail::number(top) << "\" width=\""
          << detail::number(width) << "\" height=\"" << detail::number(height)
          << "\" fill=\"none\" stroke=\"#cccccc\" stroke-width=\"1\"/>\n";
    const double inset = title.empty() ? 8.0 : 26.0;
    panel p(&body_, left + 8.0, top + inset, width - 16.0, height - inset - 8.0, x_min, x_max, y_min, y_max);
    if (!title.empty()) p.label(0.0, -9.0, title, 14.0);
    return p;
  }
  /// Text in document pixels.
  void text(double x, double y, const std::string& words, double size_px = 14.0,
            const std::string& anchor = "start", const std::string& colour = "#222222") {
    body_ << "<text x=\"" << detail::number(x) << "\" y=\"" << detail::number(y) << "\" font-size=\""
          << detail::number(size_px) << "\" text-anchor=\"" << anchor << "\" fill=\"" << colour << "\">"
          << detail::escape(words) << "</text>\n";
  }
  /// Writes the file; false when it cannot be written.
  bool save(const std::string& path) const {
    std::ofstream file(path);
    if (!file) return false;
    file << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << detail::number(width_) << "\" height=\""
         << detail::number(height_) << "\" viewBox=\"0 0 " << detail::number(width_) << ' '
         << detail::number(height_) << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
         << body_.str() << "</svg>\n";
    return static_cast<bool>(file);
  }

 private:
  double width_, height_;
  std::ostringstream body_;
};

/// An orthographic view of 3-space for wireframe pictures: a point p is drawn at
/// (p·right, p·up), where right and up are orthonormal and `toward_viewer` = right × up.
struct view3 {
  double right[3];
  double up[3];

  /// The view looking at the origin from the direction (azimuth, elevation) in degrees,
  /// z up: azimuth 0 looks from −y towards +y.
  static view3 from_angles(double azimuth_degrees, double elevation_degrees) {
    const double pi = 3.14159265358979323846;
    const double a = azimuth_degrees * pi / 180.0, e = elevation_degrees * pi / 180.0;
    // Direction towards the viewer.
    const double d[3] = {std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e)};
    // right = z × d normalized (horizontal), up = d × right.
    double r[3] = {-d[1], d[0], 0.0};
    const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1]);
    r[0] /= rn;
    r[1] /= rn;
    view3 v{};
    for (int i = 0; i < 3; ++i) v.right[i] = r[i];
    v.up[0] = d[1] * r[2] - d[2] * r[1];
    v.up[1] = d[2] * r[0] - d[0] * r[2];
    v.up[2] = d[0] * r[1] - d[1] * r[0];
    return v;
  }
  xy project(double x, double y, double z) const {
    return {x * right[0] + y * right[1] + z * right[2], x * up[0] + y * up[1] + z * up[2]};
  }
};

}  // namespace svg
