// examples/visualize.cpp — seeing a dual quaternion as a motion of 8-dimensional space (Goldman §1.8).
//
// A dual quaternion x̂ = x0 + ε x1 is an 8-vector (x0 | x1). Take a unit q̂ = T_t R with
// R = cos(θ/2) + sin(θ/2) u and complete u to an orthonormal frame (u, v, w = u × v). Then
// R⁸ splits into four mutually orthogonal planes (Goldman §1.8)
//     span{O, u},  span{v, w},  ε span{O, u},  ε span{v, w},
// and left multiplication x̂ ↦ R x̂ (the 8x8 matrix L8(R), Goldman §1.5.1) turns each of them
// rigidly by θ/2, like the hands of four clocks. The translation T_t = O + ε t/2 is no
// rotation at all: L8(T_t) = [[I, 0], [L(t/2), I]] is a SHEAR, (x0 | x1) ↦ (x0 | x1 + (t/2) x0)
// — L8(T_t) − I ≠ 0 but (L8(T_t) − I)² = 0 — and the point sandwich X ↦ T_t X T_t† is the
// shear m O + ε p ↦ m O + ε (p + m t): points (m = 1) slide by t, vectors (m = 0) stay.
//
// visualize.svg: the top row shows the four planes with a letter F and its image under
// L8(q̂) projected back onto the plane (turned by θ/2 in every plane: the translation does not
// show in these projections, it moves the real planes out into the ε half); the bottom row
// shows the plane span{O, ε t̂} where the translation acts, as the shear it is.
// Exit 0 only when every plane turns by θ/2, the leak into the ε half is |t|/2, and the
// translation matrices are shears.
#include <dualq/dualq.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "svg.hpp"

namespace {

using vec = dualq::vec3<double>;
using dq = dualq::dual_quaternion<double>;
constexpr double pi = 3.14159265358979323846;

/// An asymmetric letter F in plane coordinates (stem along the first basis vector).
const std::vector<svg::xy> letter_f = {{0, 0}, {0.9, 0}, {0.9, 0.5}, {0.75, 0.5}, {0.75, 0.15}, {0.55, 0.15}, {0.55, 0.35}, {0.4, 0.35}, {0.4, 0.15}, {0, 0.15}};

/// The 8-vector a·first + b·second of a plane.
dq in_plane(const dualq::plane8<double>& plane, svg::xy c) { return c.x * plane.first + c.y * plane.second; }

double angle_of(std::array<double, 2> c) { return std::atan2(c[1], c[0]); }

double largest_entry(const dualq::mat8<double>& m) {
  double e = 0;
  for (double x : m.data) e = std::fmax(e, std::fabs(x));
  return e;
}

}  // namespace

int main() {
  const double theta = 100 * pi / 180;
  const vec u = dualq::normalize(vec{1, 1, 1});
  const dq rotation = dq::rotation(theta, u);
  const dualq::rotation_frame<double> frame = dualq::rotation_frame_of(rotation);
  const vec t = 0.9 * u + 0.7 * frame.v;       // a translation with parts along and across the axis
  const dq q = dq::translation(t) * rotation;  // q̂ = T_t R: rotate, then translate (Goldman §1.4.1)

  const dualq::dual_quaternion_picture<double> picture = dualq::visualize(q);
  const std::array<dualq::plane8<double>, 4>& planes = picture.planes;
  const char* plane_names[4] = {"span{O, u}", "span{v, w}", "ε span{O, u}", "ε span{v, w}"};
  const char* basis_names[4][2] = {{"O", "u"}, {"v", "w"}, {"εO", "εu"}, {"εv", "εw"}};

  std::printf("q̂ = T_t R: θ = %.1f°, u = (%.4f, %.4f, %.4f), v = (%.4f, %.4f, %.4f), w = (%.4f, %.4f, %.4f)\n",
              picture.frame.angle * 180 / pi, picture.frame.axis.x, picture.frame.axis.y, picture.frame.axis.z,
              picture.frame.v.x, picture.frame.v.y, picture.frame.v.z, picture.frame.w.x, picture.frame.w.y,
              picture.frame.w.z);
  std::printf("t = (%.4f, %.4f, %.4f), |t| = %.4f\n\n", picture.translation.x, picture.translation.y,
              picture.translation.z, length(picture.translation));

  // ---- the four planes under L8(q̂): x̂ ↦ q̂ x̂ -------------------------------------------------
  const dualq::mat8<double> l8 = dualq::left_matrix(q);
  bool ok = true;
  std::printf("%-14s %16s %16s %20s %22s\n", "plane", "turned by (°)", "expected θ/2", "leak out of plane",
              "q̂ seen in the plane");
  std::array<double, 4> turned{}, leak{};
  for (int i = 0; i < 4; ++i) {
    const dq image = l8 * planes[i].first;  // the same as q * planes[i].first
    const std::array<double, 2> c = dualq::plane_coordinates(planes[i], image);
    turned[i] = angle_of(c);
    // What leaves the plane: the part of the image orthogonal to it.
    const dq in = c[0] * planes[i].first + c[1] * planes[i].second;
    leak[i] = std::sqrt(dualq::dot8(image - in, image - in));
    std::printf("%-14s %15.4f° %15.4f° %20.4f   (%7.4f, %7.4f)\n", plane_names[i], turned[i] * 180 / pi,
                picture.left_angles[i] * 180 / pi, leak[i], picture.coordinates[i][0], picture.coordinates[i][1]);
    const double tol = 64 * dualq::epsilon<double>;  // a few roundings on unit vectors
    if (!(std::fabs(turned[i] - theta / 2) < tol)) ok = false;
    // Real planes leak (t/2) q0 x0 into the ε half, of length |t|/2; the ε planes do not leak.
    const double expected_leak = i < 2 ? 0.5 * length(t) : 0.0;
    if (!(std::fabs(leak[i] - expected_leak) < tol)) ok = false;
    // L8(q̂) and the product q̂ x̂ agree.
    if (!(dualq::dot8(image - q * planes[i].first, image - q * planes[i].first) < tol * tol)) ok = false;
  }
  double picture_norm = 0;
  for (const auto& c : picture.coordinates) picture_norm += c[0] * c[0] + c[1] * c[1];
  std::printf("Σ |coordinates|² = %.12f = |q̂|² in R⁸ = %.12f\n", picture_norm, dualq::dot8(q, q));
  if (!(std::fabs(picture_norm - dualq::dot8(q, q)) < 1e-12)) ok = false;

  // ---- translations are shears ------------------------------------------------------------------
  const dualq::mat8<double> left_shear = dualq::translation_left_shear(t);
  const dualq::mat8<double> sandwich_shear = dualq::translation_sandwich_shear(t);
  const dualq::mat8<double> identity = dualq::mat8<double>::identity();
  const dualq::mat8<double> nl = left_shear - identity, ns = sandwich_shear - identity;
  std::printf("\nL8(T_t) - I: largest entry %.4f, (L8(T_t) - I)^2: largest entry %.1e\n", largest_entry(nl),
              largest_entry(nl * nl));
  std::printf("sandwich(T_t) - I: largest entry %.4f, (sandwich(T_t) - I)^2: largest entry %.1e\n",
              largest_entry(ns), largest_entry(ns * ns));
  if (!(largest_entry(nl) > 0.1 && largest_entry(nl * nl) == 0 && largest_entry(ns) > 0.1 &&
        largest_entry(ns * ns) == 0))
    ok = false;
  // On mass-points: m O + ε p ↦ m O + ε (p + m t).
  const dualq::point<double> mass_point = dualq::point<double>::with_mass({0.3, -0.2, 0.5}, 2.0);
  const dualq::point<double> sheared = dualq::extract_point(sandwich_shear * dualq::embed(mass_point));
  const vec expected = mass_point.weighted_position + mass_point.mass * t;
  std::printf("the sandwich shear on the mass-point (p; 2): p + 2t expected, error %.1e\n",
              dualq::max_abs(sheared.weighted_position - expected));
  if (!(dualq::max_abs(sheared.weighted_position - expected) < 1e-15 && sheared.mass == mass_point.mass)) ok = false;

  // ---- the picture ----------------------------------------------------------------------------
  svg::document doc(1220, 660);
  doc.text(610, 24, "A unit dual quaternion q = T_t R in 8 dimensions (Goldman §1.8): four planes turned by θ/2, and a translation is a shear",
           16, "middle");
  for (int i = 0; i < 4; ++i) {
    char title[96];
    std::snprintf(title, sizeof title, "%s: turned by %.0f° = θ/2", plane_names[i], turned[i] * 180 / pi);
    const svg::panel p = doc.add_panel(10 + 302.5 * i, 40, 297, 310, -1.25, 1.25, -1.25, 1.25, title);
    p.circle({0, 0}, 1, {"#cccccc", 1});
    p.arrow({0, 0}, {1, 0}, {"#999999", 1.2, "4,3"});
    p.arrow({0, 0}, {0, 1}, {"#999999", 1.2, "4,3"});
    p.text({1.04, -0.1}, basis_names[i][0], 12, "start", "#777777");
    p.text({0.05, 1.05}, basis_names[i][1], 12, "start", "#777777");
    p.polygon(letter_f, {"#888888", 1.0}, "#cccccc", 0.5);
    std::vector<svg::xy> image;
    for (const svg::xy& c : letter_f) {
      const std::array<double, 2> d = dualq::plane_coordinates(planes[i], l8 * in_plane(planes[i], c));
      image.push_back({d[0], d[1]});
    }
    p.polygon(image, {"#1f77b4", 1.5}, "#1f77b4", 0.35);
    const std::array<double, 2> e0 = dualq::plane_coordinates(planes[i], l8 * planes[i].first);
    const std::array<double, 2> e1 = dualq::plane_coordinates(planes[i], l8 * planes[i].second);
    p.arrow({0, 0}, {e0[0], e0[1]}, {"#d62728", 2});
    p.arrow({0, 0}, {e1[0], e1[1]}, {"#d62728", 2});
    const std::array<double, 2>& c = picture.coordinates[i];
    p.dot({c[0], c[1]}, 4, "#2ca02c");
    p.text({c[0], c[1]}, "  q", 12, "start", "#2ca02c");
    char leak_text[80];
    std::snprintf(leak_text, sizeof leak_text, i < 2 ? "leaks |t|/2 = %.2f into the ε half" : "no leak (%.0f)", leak[i]);
    p.label(4, 282, leak_text, 11, "start", "#555555");
  }
  // The translation in the plane span{O, ε t̂}: coordinates (m, s) of m O + ε s t̂.
  const vec t_hat = dualq::normalize(t);
  const dualq::plane8<double> shear_plane{dq::identity(), dualq::embed(t_hat)};  // O and ε t̂
  struct shear_view {
    const dualq::mat8<double>* matrix;
    const char* title;
    const char* note;
  };
  const shear_view views[2] = {
      {&left_shear, "x ↦ T_t x, in the plane span{O, ε t̂}: the shear (m, s) ↦ (m, s + m|t|/2)",
       "L8(T_t) = [[I, 0], [L(t/2), I]]"},
      {&sandwich_shear, "points: X ↦ T_t X T_t†, the shear (m, s) ↦ (m, s + m|t|)",
       "m = 1: points slide by t; m = 0: vectors stay"}};
  for (int k = 0; k < 2; ++k) {
    const svg::panel p = doc.add_panel(10 + 605.0 * k, 360, 600, 290, -1.4, 1.4, -2.2, 2.2, views[k].title);
    auto map = [&](svg::xy c) {
      const std::array<double, 2> d = dualq::plane_coordinates(shear_plane, *views[k].matrix * in_plane(shear_plane, c));
      return svg::xy{d[0], d[1]};
    };
    p.line({-1.3, 0}, {1.3, 0}, {"#bbbbbb", 1});
    p.line({0, -2.1}, {0, 2.1}, {"#bbbbbb", 1});
    p.text({1.3, 0.08}, "m (O)", 11, "end", "#777777");
    p.text({0.04, 2.0}, "s (ε t̂)", 11, "start", "#777777");
    for (int j = -4; j <= 4; ++j) {  // a grid of the square [−1, 1]², before (grey) and after (blue)
      const double a = j / 4.0;
      p.line({a, -1}, {a, 1}, {"#cccccc", 0.8});
      p.line({-1, a}, {1, a}, {"#cccccc", 0.8});
      p.line(map({a, -1}), map({a, 1}), {"#1f77b4", 1.0});
      p.line(map({-1, a}), map({1, a}), {"#1f77b4", 1.0});
    }
    p.polygon(letter_f, {"#888888", 1.0}, "#cccccc", 0.6);
    std::vector<svg::xy> image;
    for (const svg::xy& c : letter_f) image.push_back(map(c));
    p.polygon(image, {"#1f77b4", 1.5}, "#1f77b4", 0.35);
    p.line({0, -1}, {0, 1}, {"#d62728", 2.5});  // the fixed line m = 0
    p.label(4, 12, views[k].note, 11, "start", "#555555");
    p.label(4, 26, "grey: before, blue: after; red: the fixed line m = 0", 11, "start", "#555555");
  }
  const bool saved = doc.save("visualize.svg");
  std::printf("wrote visualize.svg%s\n", saved ? "" : " FAILED");
  ok = ok && saved;
  std::printf("self-check (four planes turned by θ/2, leak |t|/2, translations are shears): %s\n",
              ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
