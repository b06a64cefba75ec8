// examples/skinning.cpp — linear blend skinning (matrices) versus dual quaternion blending.
//
// A cylinder of radius 0.25 along the x axis, x ∈ [0, 2], is skinned to two bones: bone 0
// (x < 1) stays put, bone 1 turns about the joint at x = 1. Near the joint each vertex
// follows both bones with weights w0 = 1 − w1, w1 a smooth step over x ∈ [0.6, 1.4].
//
// * Linear blend skinning (LBS), the classical matrix route: p' = (w0 M0 + w1 M1) p. The
//   blended matrix is not a rigid motion: halfway between the identity and a half turn it
//   is diag(1, 0, 0) — the cylinder's cross-section collapses to a point, the
//   "candy-wrapper" artefact.
// * Dual quaternion linear blending (DLB, Kavan et al.; Goldman §1.6.3): q̂ = normalize(w0 q̂0 +
//   w1 q̂1) with the renormalization q̂/|q̂| of Goldman §1.5.2. Every blend is a unit dual
//   quaternion, i.e. a rigid motion (Goldman §1.2.3, 1.4.1), so each cross-section keeps its
//   shape; the blend of two rotations about the same axis is a rotation about that axis.
//
// Bone 1 is the rotation about the line through the joint (Goldman §1.4.2):
//   T_a R T_a* = cos(θ/2) + sin(θ/2)(u + ε a × u)   = dual_quaternion::rotation(θ, line).
//
// The program prints the volume lost by each method (divergence theorem on the closed
// triangle mesh) and the area of the cross-section at the joint, writes skinning.svg, and
// exits 0 only when DQB loses much less volume than LBS for twists of 90° and more.
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "svg.hpp"

namespace {

using vec = dualq::vec3<double>;
using dq = dualq::dual_quaternion<double>;

constexpr double pi = 3.14159265358979323846;
constexpr double length_x = 2.0, radius = 0.25, joint_x = 1.0;
constexpr int rings = 41, segments = 32;  // rings along x, vertices around each ring

/// The cylinder's vertices: rings × segments on the side, then the two cap centres.
std::vector<vec> rest_mesh() {
  std::vector<vec> v;
  for (int i = 0; i < rings; ++i) {
    const double x = length_x * i / (rings - 1);
    for (int k = 0; k < segments; ++k) {
      const double phi = 2 * pi * k / segments;
      v.push_back({x, radius * std::cos(phi), radius * std::sin(phi)});
    }
  }
  v.push_back({0, 0, 0});
  v.push_back({length_x, 0, 0});
  return v;
}

/// The weight of bone 1: a smooth step from 0 at x = 0.6 to 1 at x = 1.4.
double bone1_weight(double x) {
  const double s = std::clamp((x - 0.6) / 0.8, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

/// Signed volume of the closed mesh, V = (1/6) Σ a · (b × c) over outward triangles.
double volume(const std::vector<vec>& v) {
  auto index = [](int i, int k) { return i * segments + (k % segments); };
  const int cap0 = rings * segments, cap1 = cap0 + 1;
  double six_v = 0;
  auto triangle = [&](int a, int b, int c) { six_v += dot(v[a], cross(v[b], v[c])); };
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      triangle(index(i, k), index(i, k + 1), index(i + 1, k + 1));
      triangle(index(i, k), index(i + 1, k + 1), index(i + 1, k));
    }
  for (int k = 0; k < segments; ++k) {
    triangle(cap0, index(0, k + 1), index(0, k));
    triangle(cap1, index(rings - 1, k), index(rings - 1, k + 1));
  }
  return six_v / 6;
}

/// Area of the (possibly non-planar) ring i: the length of its vector area ½ Σ p_k × p_k+1.
double ring_area(const std::vector<vec>& v, int i) {
  vec centre = vec::zero();
  for (int k = 0; k < segments; ++k) centre += v[i * segments + k];
  centre *= 1.0 / segments;
  vec area = vec::zero();
  for (int k = 0; k < segments; ++k)
    area += cross(v[i * segments + k] - centre, v[i * segments + (k + 1) % segments] - centre);
  return 0.5 * length(area);
}

struct bone_pose {
  glm::dmat4 matrix;  // M1, for LBS
  dq motion;          // q̂1, for DQB
};

/// Bone 1 turned by `angle` about the axis `axis` through the joint, in both forms.
bone_pose bone1(double angle, const vec& axis) {
  const vec joint{joint_x, 0, 0};
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), dualq::to_glm(joint)) *
                       glm::rotate(glm::dmat4(1.0), angle, dualq::to_glm(axis)) *
                       glm::translate(glm::dmat4(1.0), -dualq::to_glm(joint));
  const dq q = dq::rotation(angle, dualq::line<double>::from_point_direction(joint, axis));  // Goldman §1.4.2
  return {m, q};
}

/// LBS: p' = (w0 M0 + w1 M1) p with M0 = I.
std::vector<vec> skin_lbs(const std::vector<vec>& rest, const bone_pose& b) {
  std::vector<vec> out;
  for (const vec& p : rest) {
    const double w1 = bone1_weight(p.x);
    const glm::dmat4 blended = (1 - w1) * glm::dmat4(1.0) + w1 * b.matrix;
    const glm::dvec4 moved = blended * glm::dvec4(p.x, p.y, p.z, 1.0);
    out.push_back({moved.x, moved.y, moved.z});
  }
  return out;
}

/// DQB: q̂ = normalize(w0 q̂0 + w1 q̂1) (Goldman §1.6.3 DLB), then p' = q̂ P q̂† (Goldman §1.4.1).
std::vector<vec> skin_dqb(const std::vector<vec>& rest, const bone_pose& b) {
  std::vector<vec> out;
  for (const vec& p : rest) {
    const double w1 = bone1_weight(p.x);
    const dq q = dualq::blend({dq::identity(), b.motion}, {1 - w1, w1});
    out.push_back(dualq::affine(dualq::transform(q, dualq::point<double>::at(p))));
  }
  return out;
}

// ---- drawing ---------------------------------------------------------------------------------

struct rgb {
  double r, g, b;
};

/// Shaded, depth-sorted quads of the mesh (every other ring and segment), two-tone stripes
/// along the cylinder so that a twist shows as a spiral.
void draw_mesh(const svg::panel& panel, const svg::view3& view, const std::vector<vec>& v) {
  const vec right{view.right[0], view.right[1], view.right[2]}, up{view.up[0], view.up[1], view.up[2]};
  const vec toward_viewer = cross(right, up);
  const vec light = dualq::normalize(vec{-0.3, 0.2, 0.0} + toward_viewer);
  struct quad {
    double depth;
    std::vector<svg::xy> corners;
    std::string colour;
  };
  std::vector<quad> quads;
  const int ring_step = 2, segment_step = 2;
  for (int i = 0; i + ring_step < rings; i += ring_step)
    for (int k = 0; k < segments; k += segment_step) {
      const vec a = v[i * segments + k], b = v[i * segments + (k + segment_step) % segments];
      const vec c = v[(i + ring_step) * segments + (k + segment_step) % segments], d = v[(i + ring_step) * segments + k];
      vec n = cross(c - a, d - b);
      const double n_length = length(n);
      if (n_length > 1e-14) n = n / n_length;
      const double lit = std::fabs(dot(n, light));
      const double shade = 0.35 + 0.65 * lit;
      const rgb base = (k / segment_step) % 2 == 0 ? rgb{70, 130, 180} : rgb{235, 150, 70};
      char colour[16];
      std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(base.r * shade),
                    static_cast<int>(base.g * shade), static_cast<int>(base.b * shade));
      quad q;
      q.depth = dot(a + b + c + d, toward_viewer);
      for (const vec& p : {a, b, c, d}) q.corners.push_back(view.project(p.x, p.y, p.z));
      q.colour = colour;
      quads.push_back(q);
    }
  // The two end caps, so that the open ends do not show the inside.
  for (int i : {0, rings - 1}) {
    quad q;
    vec centre = vec::zero();
    for (int k = 0; k < segments; ++k) {
      const vec& p = v[i * segments + k];
      centre += p;
      q.corners.push_back(view.project(p.x, p.y, p.z));
    }
    q.depth = dot(centre, toward_viewer) * (4.0 / segments);
    q.colour = "#9a9a9a";
    quads.push_back(q);
  }
  std::sort(quads.begin(), quads.end(), [](const quad& x, const quad& y) { return x.depth < y.depth; });
  for (const quad& q : quads) panel.polygon(q.corners, {q.colour, 0.4}, q.colour);
}

std::vector<svg::xy> ring_yz(const std::vector<vec>& v, int i) {
  std::vector<svg::xy> out;
  for (int k = 0; k < segments; ++k) out.push_back({v[i * segments + k].y, v[i * segments + k].z});
  return out;
}

}  // namespace

int main() {
  const std::vector<vec> rest = rest_mesh();
  const double rest_volume = volume(rest);
  const int joint_ring = (rings - 1) / 2;  // x = 1
  const double rest_area = ring_area(rest, joint_ring);
  const vec twist_axis = vec::unit_x(), bend_axis = vec::unit_z();

  std::printf("Two-bone cylinder, radius %.2f, length %.1f, %d vertices; rest volume %.5f (pi r^2 L = %.5f)\n",
              radius, length_x, static_cast<int>(rest.size()), rest_volume, pi * radius * radius * length_x);

  // The two constructions of bone 1 are the same rigid motion (Goldman §1.9.2: to_mat4).
  double bone_check = 0;
  for (double angle : {0.7, 2.0, pi}) {
    for (const vec& axis : {twist_axis, bend_axis}) {
      const bone_pose b = bone1(angle, axis);
      const dualq::mat4<double> from_dq = dualq::to_mat4(b.motion);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) bone_check = std::max(bone_check, std::fabs(from_dq(r, c) - b.matrix[c][r]));
    }
  }
  std::printf("bone 1: |to_mat4(rotation about the joint line) - GLM translate*rotate*translate| = %.1e\n\n", bone_check);

  struct row {
    double angle_degrees, lbs_volume_loss, dqb_volume_loss, lbs_area_loss, dqb_area_loss;
  };
  auto measure = [&](double degrees, const vec& axis) {
    const bone_pose b = bone1(degrees * pi / 180, axis);
    const std::vector<vec> lbs = skin_lbs(rest, b), dqb = skin_dqb(rest, b);
    return row{degrees, 1 - volume(lbs) / rest_volume, 1 - volume(dqb) / rest_volume,
               1 - ring_area(lbs, joint_ring) / rest_area, 1 - ring_area(dqb, joint_ring) / rest_area};
  };

  std::vector<row> twist_rows, bend_rows;
  for (int degrees = 0; degrees <= 180; degrees += 10) twist_rows.push_back(measure(degrees, twist_axis));
  for (int degrees = 0; degrees <= 150; degrees += 10) bend_rows.push_back(measure(degrees, bend_axis));

  std::printf("%-7s %6s | %16s %16s | %18s %18s\n", "motion", "angle", "LBS volume loss", "DQB volume loss",
              "LBS joint-area loss", "DQB joint-area loss");
  for (const auto* table : {&twist_rows, &bend_rows})
    for (const row& r : *table)
      if (static_cast<int>(r.angle_degrees) % 30 == 0)
        std::printf("%-7s %5.0f° | %15.2f%% %15.2f%% | %17.2f%% %17.2f%%\n", table == &twist_rows ? "twist" : "bend",
                    r.angle_degrees, 100 * r.lbs_volume_loss, 100 * r.dqb_volume_loss, 100 * r.lbs_area_loss,
                    100 * r.dqb_area_loss);

  // ---- the picture ----------------------------------------------------------------------------
  svg::document doc(1200, 620);
  doc.text(600, 24, "Skinning a two-bone cylinder: linear blend skinning (matrices) vs dual quaternion blending", 17,
           "middle");
  const svg::view3 oblique = svg::view3::from_angles(25, 28);
  const svg::view3 top{{1, 0, 0}, {0, 1, 0}};
  const double twist_degrees = 180, bend_degrees = 90;
  const bone_pose twist = bone1(twist_degrees * pi / 180, twist_axis), bend = bone1(bend_degrees * pi / 180, bend_axis);
  const std::vector<vec> twist_lbs = skin_lbs(rest, twist), twist_dqb = skin_dqb(rest, twist);
  const std::vector<vec> bend_lbs = skin_lbs(rest, bend), bend_dqb = skin_dqb(rest, bend);
  const row twist_row = measure(twist_degrees, twist_axis), bend_row = measure(bend_degrees, bend_axis);
  char title[160];

  std::snprintf(title, sizeof title, "LBS, twist 180°: volume loss %.0f%%", 100 * twist_row.lbs_volume_loss);
  draw_mesh(doc.add_panel(10, 40, 390, 280, -0.15, 2.15, -0.6, 0.6, title), oblique, twist_lbs);
  std::snprintf(title, sizeof title, "DQB, twist 180°: volume loss %.1f%%", 100 * twist_row.dqb_volume_loss);
  draw_mesh(doc.add_panel(405, 40, 390, 280, -0.15, 2.15, -0.6, 0.6, title), oblique, twist_dqb);
  std::snprintf(title, sizeof title, "LBS, bend 90°: volume loss %.0f%%", 100 * bend_row.lbs_volume_loss);
  draw_mesh(doc.add_panel(10, 330, 390, 280, -0.4, 1.4, -0.4, 1.4, title), top, bend_lbs);
  std::snprintf(title, sizeof title, "DQB, bend 90°: volume loss %.1f%%", 100 * bend_row.dqb_volume_loss);
  draw_mesh(doc.add_panel(405, 330, 390, 280, -0.4, 1.4, -0.4, 1.4, title), top, bend_dqb);

  // Cross-sections at the joint (x = 1), seen along the bone.
  {
    const svg::panel p = doc.add_panel(800, 40, 390, 280, -0.33, 0.33, -0.3, 0.36, "cross-section at the joint, twist 180°");
    p.polygon(ring_yz(rest, joint_ring), {"#888888", 1.2, "5,4"});
    for (double degrees : {90.0, 135.0}) {
      const std::vector<vec> lbs = skin_lbs(rest, bone1(degrees * pi / 180, twist_axis));
      p.polygon(ring_yz(lbs, joint_ring), {"#d62728", 0.8, "2,3"});
    }
    p.polygon(ring_yz(twist_lbs, joint_ring), {"#d62728", 2.5});
    p.polygon(ring_yz(twist_dqb, joint_ring), {"#1f77b4", 2.5}, "#1f77b4", 0.15);
    p.label(4, 12, "grey dashed: rest, blue: DQB (area kept)", 11);
    p.label(4, 26, "red: LBS at 90°, 135° (dotted) and 180° (a point)", 11);
  }
  // Volume loss against the angle, in plot coordinates (angle/120, loss/25%).
  {
    const svg::panel p = doc.add_panel(800, 330, 390, 280, -0.2, 1.6, -0.16, 1.08, "volume loss (%) vs angle (°)");
    auto at = [](double degrees, double percent) { return svg::xy{degrees / 120, percent / 25}; };
    p.line(at(0, 0), at(180, 0), {"#444444", 1});
    p.line(at(0, 0), at(0, 25), {"#444444", 1});
    for (int y = 5; y <= 25; y += 5) {
      p.line(at(0, y), at(180, y), {"#e5e5e5", 0.6});
      p.text(at(-3, y - 0.6), std::to_string(y), 10, "end");
    }
    for (int x = 0; x <= 180; x += 30) p.text(at(x, -2.4), std::to_string(x), 10, "middle");
    auto curve = [&](const std::vector<row>& rows, bool lbs, const svg::stroke& s) {
      std::vector<svg::xy> pts;
      for (const row& r : rows) pts.push_back(at(r.angle_degrees, 100 * (lbs ? r.lbs_volume_loss : r.dqb_volume_loss)));
      p.polyline(pts, s);
    };
    curve(twist_rows, true, {"#d62728", 2.2});
    curve(twist_rows, false, {"#1f77b4", 2.2});
    curve(bend_rows, true, {"#d62728", 2.2, "6,4"});
    curve(bend_rows, false, {"#1f77b4", 2.2, "6,4"});
    p.label(60, 40, "red: LBS, blue: DQB (near 0)", 11);
    p.label(60, 54, "solid: twist, dashed: bend", 11);
  }
  const bool saved = doc.save("skinning.svg");
  std::printf("\nwrote skinning.svg%s\n", saved ? "" : " FAILED");

  // ---- self-check -----------------------------------------------------------------------------
  bool ok = saved && bone_check < 1e-12;  // ~10 roundings on entries of size ≤ 2
  for (const row& r : twist_rows) {
    if (r.angle_degrees < 90) continue;
    // DQB keeps each cross-section rigid: its loss must be at least 10x smaller than LBS's.
    if (!(std::fabs(r.dqb_volume_loss) < 0.1 * r.lbs_volume_loss)) ok = false;
    if (!(std::fabs(r.dqb_area_loss) < 1e-9)) ok = false;  // a rigid ring: area kept to rounding
  }
  if (!(twist_row.lbs_area_loss > 0.999)) ok = false;  // the candy wrapper: the joint ring collapses
  std::printf("self-check (DQB loss < LBS loss / 10 for twists >= 90°, joint ring rigid under DQB): %s\n",
              ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
