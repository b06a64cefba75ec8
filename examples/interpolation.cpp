// examples/interpolation.cpp — ScLERP versus the two usual matrix-side interpolations.
//
// Two poses of a coordinate frame: A = the identity, B = a screw motion (Goldman §1.4.3): a turn
// of 160° about the vertical line through (1.2, 0, 0) together with a slide of 2 along it.
// Three ways to move from A to B:
//
// 1. ScLERP (Goldman §1.6.3): ScLERP(A, B; t) = A (A* B)^t, with (A* B)^t = cos(tθ̂/2) + sin(tθ̂/2) L̂
//    (Goldman §1.6.2): the same screw axis L̂, the dual angle θ̂ = θ + ε d scaled by t. Every point
//    of the frame moves on a helix about that axis at constant speed, and every value is a
//    unit dual quaternion — a rigid motion.
// 2. Naive matrix lerp: M(t) = (1 − t) M_A + t M_B. Not a rigid motion: halfway, the 3x3
//    block is far from orthogonal and the frame's axes shrink.
// 3. slerp of the rotation + lerp of the translation (what most engines do): rigid, but the
//    origin moves on a straight line while the frame turns about its own origin — not the
//    screw, unless the screw axis passes through the origin.
//
// The program prints numbers that show each property, writes interpolation.svg (the
// trajectories of the frame's origin and of the tips of its three axes), and exits 0 only
// when every ScLERP value is unit and rigid and moves on the helix, and the naive lerp is not
// rigid.
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "svg.hpp"

namespace {

using vec = dualq::vec3<double>;
using dq = dualq::dual_quaternion<double>;
constexpr double pi = 3.14159265358979323846;

/// A frame: its origin and its three (possibly scaled, non-orthogonal) axes, the columns of M.
struct frame {
  vec origin;
  std::array<vec, 3> axes;
};

frame frame_of(const glm::dmat4& m) {
  return {{m[3][0], m[3][1], m[3][2]},
          {vec{m[0][0], m[0][1], m[0][2]}, vec{m[1][0], m[1][1], m[1][2]}, vec{m[2][0], m[2][1], m[2][2]}}};
}

/// The largest entry of |RᵀR − I| for the 3x3 block of m: 0 for a rotation.
double orthogonality_error(const glm::dmat4& m) {
  const glm::dmat3 r(m);
  const glm::dmat3 gram = glm::transpose(r) * r;
  double e = 0;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) e = std::max(e, std::fabs(gram[c][row] - (c == row ? 1.0 : 0.0)));
  return e;
}

}  // namespace

int main() {
  // ---- the two poses --------------------------------------------------------------------------
  const double screw_angle = 160 * pi / 180, screw_slide = 2.0;
  const vec axis_point{1.2, 0, 0}, axis_direction{0, 0, 1};
  const dualq::line<double> axis = dualq::line<double>::from_point_direction(axis_point, axis_direction);
  const dq a = dq::identity();
  const dq b = dq::screw(screw_angle, screw_slide, axis);  // cos(θ̂/2) + sin(θ̂/2) L̂, Goldman §1.4.3
  const glm::dmat4 ma = dualq::to_glm(dualq::to_mat4(a)), mb = dualq::to_glm(dualq::to_mat4(b));

  // The matrix-side ingredients of method 3: the rotation quaternions and translations.
  const glm::dquat ra = glm::quat_cast(glm::dmat3(ma)), rb = glm::quat_cast(glm::dmat3(mb));
  const glm::dvec3 ta(ma[3]), tb(mb[3]);

  auto sclerp_matrix = [&](double t) { return dualq::to_glm(dualq::to_mat4(dualq::sclerp(a, b, t))); };
  auto lerp_matrix = [&](double t) { return (1 - t) * ma + t * mb; };
  auto slerp_lerp_matrix = [&](double t) {
    return glm::translate(glm::dmat4(1.0), glm::mix(ta, tb, t)) * glm::mat4_cast(glm::slerp(ra, rb, t));
  };

  const dualq::screw_parameters<double> s = dualq::to_screw(dualq::quaternion_conjugate(a) * b);
  std::printf("B = screw(θ = %.4f rad, d = %.4f, axis through (%.2f, %.2f, %.2f) along (%.0f, %.0f, %.0f))\n",
              s.angle, s.distance, s.axis_point().x, s.axis_point().y, s.axis_point().z, s.axis.direction.x,
              s.axis.direction.y, s.axis.direction.z);
  std::printf("\n%5s | %-44s | %-30s | %-26s\n", "t", "ScLERP: |q0|^2-1, q0.q1, origin", "matrix lerp: det R, |R^T R-I|",
              "slerp+lerp: origin");

  // ---- sample the three interpolations --------------------------------------------------------
  const int steps = 100;
  bool sclerp_ok = true;
  double helix_error = 0, lerp_worst_orthogonality = 0, straight_vs_helix = 0;
  const vec origin_offset = vec::zero() - axis_point;  // the origin relative to the axis
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const dq q = dualq::sclerp(a, b, t);
    const double unit_real = dualq::dot(q.real, q.real) - 1, unit_dual = dualq::dot(q.real, q.dual);
    // Every value is unit (Goldman §1.6.3) and its matrix is rigid.
    const double tol = 64 * dualq::epsilon<double>;  // a few dozen roundings on values of size ~1
    if (!(std::fabs(unit_real) <= tol && std::fabs(unit_dual) <= tol && dualq::is_rigid(dualq::to_mat4(q), 1e-12)))
      sclerp_ok = false;
    // The helix: the origin turns by tθ about the axis and slides t d along it.
    const vec expected = axis_point + dualq::rotate(dualq::quaternion<double>::rotation(t * screw_angle, axis_direction), origin_offset) +
                         (t * screw_slide) * axis_direction;
    const vec origin = dualq::affine(dualq::transform(q, dualq::point<double>::at(vec::zero())));
    helix_error = std::max(helix_error, dualq::max_abs(origin - expected));
    const glm::dmat4 l = lerp_matrix(t);
    lerp_worst_orthogonality = std::max(lerp_worst_orthogonality, orthogonality_error(l));
    const frame sl = frame_of(slerp_lerp_matrix(t));
    straight_vs_helix = std::max(straight_vs_helix, length(sl.origin - origin));
    if (i % 25 == 0) {
      char first[64], second[64], third[64];
      std::snprintf(first, sizeof first, "%8.1e %8.1e (%5.2f, %5.2f, %5.2f)", unit_real, unit_dual, origin.x, origin.y,
                    origin.z);
      std::snprintf(second, sizeof second, "det %6.3f, |R^T R-I| %5.3f", glm::determinant(glm::dmat3(l)),
                    orthogonality_error(l));
      std::snprintf(third, sizeof third, "(%5.2f, %5.2f, %5.2f)", sl.origin.x, sl.origin.y, sl.origin.z);
      std::printf("%5.2f | %-44s | %-30s | %-26s\n", t, first, second, third);
    }
  }
  const bool lerp_rigid_halfway = dualq::is_rigid(dualq::from_glm(lerp_matrix(0.5)), 1e-6);
  std::printf("\nScLERP origin vs the helix about the screw axis: max deviation %.1e\n", helix_error);
  std::printf("matrix lerp: worst |RᵀR - I| = %.3f; rigid at t = 0.5: %s\n", lerp_worst_orthogonality,
              lerp_rigid_halfway ? "yes" : "no");
  std::printf("slerp + lerp: rigid, but its origin leaves the screw path by up to %.3f\n", straight_vs_helix);

  // ---- the picture ----------------------------------------------------------------------------
  const svg::view3 view = svg::view3::from_angles(-15, 30);
  const double axis_length = 0.6;
  struct method {
    const char* title;
    std::vector<frame> frames;
  };
  std::array<method, 3> methods{{{"ScLERP: screw motion (helices)", {}},
                                 {"naive matrix lerp: not rigid", {}},
                                 {"slerp + lerp: straight origin path", {}}}};
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    methods[0].frames.push_back(frame_of(sclerp_matrix(t)));
    methods[1].frames.push_back(frame_of(lerp_matrix(t)));
    methods[2].frames.push_back(frame_of(slerp_lerp_matrix(t)));
  }
  // A common window for the three panels.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  auto extend = [&](const vec& p) {
    const svg::xy q = view.project(p.x, p.y, p.z);
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  };
  for (const method& m : methods)
    for (const frame& f : m.frames) {
      extend(f.origin);
      for (const vec& e : f.axes) extend(f.origin + axis_length * e);
    }
  extend(axis_point - 0.3 * axis_direction);
  extend(axis_point + (screw_slide + 0.5) * axis_direction);

  svg::document doc(1230, 520);
  doc.text(615, 24, "From pose A (identity) to pose B (a 160° screw): trajectories of a frame's origin and axis tips",
           17, "middle");
  const char* colours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  for (int k = 0; k < 3; ++k) {
    const svg::panel p = doc.add_panel(10 + 407.0 * k, 40, 400, 450, x0 - 0.2, x1 + 0.2, y0 - 0.2, y1 + 0.2,
                                       methods[k].title);
    auto at = [&](const vec& v) { return view.project(v.x, v.y, v.z); };
    // The screw axis (a line of the picture in every panel, for reference).
    p.line(at(axis_point - 0.3 * axis_direction), at(axis_point + (screw_slide + 0.5) * axis_direction),
           {"#999999", 1.2, "7,5"});
    if (k == 0) p.text(at(axis_point + (screw_slide + 0.5) * axis_direction), " screw axis", 11, "start", "#777777");
    const std::vector<frame>& frames = methods[k].frames;
    // Trajectories.
    std::vector<svg::xy> origin_path;
    for (const frame& f : frames) origin_path.push_back(at(f.origin));
    p.polyline(origin_path, {"#222222", 1.6});
    for (int e = 0; e < 3; ++e) {
      std::vector<svg::xy> tip_path;
      for (const frame& f : frames) tip_path.push_back(at(f.origin + axis_length * f.axes[e]));
      p.polyline(tip_path, {colours[e], 1.2, "", 0.8});
    }
    // Frames at t = 0, 0.125, ..., 1.
    for (int i = 0; i <= steps; i += steps / 8) {
      const frame& f = frames[i];
      const bool end = i == 0 || i == steps;
      for (int e = 0; e < 3; ++e)
        p.arrow(at(f.origin), at(f.origin + axis_length * f.axes[e]), {colours[e], end ? 2.6 : 1.6}, end ? 8 : 6);
      p.dot(at(f.origin), end ? 3.5 : 2.2, "#222222");
    }
    p.text(at(frames.front().origin), "  A", 13, "start");
    p.text(at(frames.back().origin), "  B", 13, "start");
  }
  doc.text(20, 510, "black: origin; red, green, blue: tips of the x, y, z axes; frames drawn at t = 0, 1/8, ..., 1",
           12);
  const bool saved = doc.save("interpolation.svg");
  std::printf("wrote interpolation.svg%s\n", saved ? "" : " FAILED");

  // ---- self-check -------------------------------------------------------------------------------
  const bool ok = saved && sclerp_ok &&
                  helix_error < 1e-12 &&  // ~20 roundings on coordinates of size ≤ 3
                  !lerp_rigid_halfway &&  // the naive lerp is not a rigid motion
                  lerp_worst_orthogonality > 0.1;
  std::printf("self-check (ScLERP unit, rigid and on the helix; naive lerp not rigid): %s\n", ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
