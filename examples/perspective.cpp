// examples/perspective.cpp — perspective and pseudo-perspective from duality (Goldman §1.7).
//
// A wireframe scene (five cubes on a ground grid) seen from an eye E through a screen plane S.
//
// * The perspective projection is built the book's way (Goldman §1.7.2–1.7.3): duality
//   D(q0 + ε q1) = q1 + ε q0 does not commute with translations, and the "dual translation"
//   D∘T_t∘D : m O + ε p ↦ (m − t·p) O + ε p is a shear that turns depth into mass. Moved to
//   the foot F = E − hN of the eye,
//       Pseudo = T_F ∘ D ∘ T_{N/h} ∘ D ∘ T_{−F}                (Goldman §1.7.4)
//   is the pseudo-perspective, and its orthogonal projection onto S = N − ε(N·Q),
//       Persp(P) = (Y − S Y* S)/2,  Y = Pseudo(P)             (Goldman §1.7.3)
//   is the perspective. perspective<T>::apply_by_construction runs exactly these products.
// * The same map as a 4x4 matrix: to_mat4() = M_persp/h with
//       M_persp = [[h I − E Nᵀ, (N·Q) E], [−Nᵀ, N·E]]          (Goldman §1.7.3, column vectors)
//   which we also build independently from that formula with GLM.
//
// The left panel of perspective.svg overlays the two projections (they must coincide). The
// right panels show the scene from the side, before and after the pseudo-perspective: rays
// from the eye become parallel to N, depth hb/(h − b) keeps its order along every ray, and
// the whole half-space behind the screen is squeezed into a slab of thickness h.
// Exit 0 only when the projections agree within tolerance and depth order is kept.
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "svg.hpp"

namespace {

using vec = dualq::vec3<double>;
using point = dualq::point<double>;

struct segment {
  vec a, b;
  int colour;  // index into the palette; −1 for the ground grid
};

/// The 12 edges of the axis-aligned cube with its bottom face centred at (x, y, 0).
void add_cube(std::vector<segment>& scene, double x, double y, double size, int colour) {
  const double h = size / 2;
  std::array<vec, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = {x + ((i & 1) ? h : -h), y + ((i & 2) ? h : -h), (i & 4) ? size : 0.0};
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) scene.push_back({c[i], c[i | bit], colour});
}

const char* palette[] = {"#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e"};

}  // namespace

int main() {
  // ---- the scene ------------------------------------------------------------------------------
  std::vector<segment> scene;
  for (int x = -4; x <= 4; ++x) scene.push_back({{double(x), 2, 0}, {double(x), 14, 0}, -1});
  for (int y = 2; y <= 14; ++y) scene.push_back({{-4, double(y), 0}, {4, double(y), 0}, -1});
  add_cube(scene, -2.0, 4.5, 1.5, 0);
  add_cube(scene, 1.6, 6.5, 2.0, 1);
  add_cube(scene, -0.2, 9.5, 1.2, 2);
  add_cube(scene, -3.2, 11.0, 1.6, 3);
  add_cube(scene, 3.0, 12.5, 2.4, 4);

  // ---- eye and screen -------------------------------------------------------------------------
  const vec eye{0, -2, 3};
  const vec view_direction = dualq::normalize(vec{0, 8, 0.6} - eye);  // towards (0, 8, 0.6)
  const double screen_distance = 1.5;
  const vec through = eye + screen_distance * view_direction;  // Q, a point of S
  const vec normal = -view_direction;                          // N points to the eye: h > 0
  const dualq::plane<double> screen = dualq::plane<double>::from_point_normal(through, normal);
  const auto persp = dualq::perspective<double>::projection(eye, screen);
  const auto pseudo = dualq::perspective<double>::pseudo(eye, screen);
  const double h = persp.height();
  // Screen coordinates: right and up on S.
  const vec right = dualq::normalize(cross(view_direction, vec::unit_z()));
  const vec up = cross(right, view_direction);
  auto on_screen = [&](const vec& x) { return svg::xy{dot(x - through, right), dot(x - through, up)}; };

  std::printf("eye E = (%.1f, %.1f, %.1f), screen through Q = (%.3f, %.3f, %.3f) with normal N = (%.3f, %.3f, %.3f)\n",
              eye.x, eye.y, eye.z, through.x, through.y, through.z, normal.x, normal.y, normal.z);
  std::printf("h = (E - Q)·N = %.3f, foot F = (%.3f, %.3f, %.3f)\n", h, persp.foot().x, persp.foot().y,
              persp.foot().z);

  // ---- the 4x4 matrices -----------------------------------------------------------------------
  // Independently from Goldman §1.7.3: M_persp = [[h I − E Nᵀ, (N·Q) E], [−Nᵀ, N·E]], then / h.
  const glm::dvec3 e = dualq::to_glm(eye), n = dualq::to_glm(normal);
  const double n_dot_q = dot(normal, through), n_dot_e = dot(normal, eye);
  glm::dmat4 classical(0.0);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) classical[c][r] = (r == c ? h : 0.0) - e[r] * n[c];
    classical[c][3] = -n[c];
    classical[3][c] = n_dot_q * e[c];
  }
  classical[3][3] = n_dot_e;
  classical = classical / h;
  const glm::dmat4 matrix = dualq::to_glm(persp.to_mat4());  // the library's M_persp/h
  double matrix_difference = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) matrix_difference = std::max(matrix_difference, std::fabs(matrix[c][r] - classical[c][r]));
  std::printf("|to_mat4() - M_persp/h (built from the book formula with GLM)| = %.1e\n", matrix_difference);

  // ---- project every vertex both ways -----------------------------------------------------------
  auto by_construction = [&](const vec& p) {  // the dual quaternion products of the book
    return dualq::affine(persp.apply_by_construction(point::at(p)));
  };
  auto by_matrix = [&](const vec& p) {
    const glm::dvec4 x = matrix * glm::dvec4(p.x, p.y, p.z, 1.0);
    return vec{x.x / x.w, x.y / x.w, x.z / x.w};
  };
  const auto quaternion_form = dualq::quaternion_perspective<double>::general(eye, screen);  // Goldman §1.7.1
  double projection_difference = 0, quaternion_difference = 0, ray_difference = 0, size = 0;
  for (const segment& s : scene)
    for (const vec& p : {s.a, s.b}) {
      const vec a = by_construction(p), b = by_matrix(p);
      const vec q = dualq::affine(quaternion_form.apply(point::at(p)));
      // The ray E → P meets S at E + s (P − E), s = −h/(N·(P − E)).
      const vec ray = eye + (-h / dot(normal, p - eye)) * (p - eye);
      projection_difference = std::max(projection_difference, dualq::max_abs(a - b));
      quaternion_difference = std::max(quaternion_difference, dualq::max_abs(q - b));
      ray_difference = std::max(ray_difference, dualq::max_abs(ray - b));
      size = std::max(size, dualq::max_abs(p));
    }
  std::printf("max |DQ construction - 4x4 matrix| over %d vertices: %.1e\n", static_cast<int>(2 * scene.size()),
              projection_difference);
  std::printf("max |quaternion (4-D rotation) form - 4x4 matrix|:        %.1e\n", quaternion_difference);
  std::printf("max |ray-plane intersection - 4x4 matrix|:                %.1e\n", ray_difference);

  // ---- pseudo-perspective: depth order along rays, and projection = perspective ----------------
  bool order_kept = true;
  double pseudo_projection_difference = 0;
  for (const segment& s : scene) {
    if (s.colour < 0) continue;
    for (const vec& p : {s.a, s.b}) {
      double previous_depth = -1e300;
      for (double along = 1.05; along <= 4.0; along += 0.05) {  // points on the ray E → P, beyond S
        const vec x = eye + along * (p - eye);
        const vec y = dualq::affine(pseudo.apply(point::at(x)));
        const double depth = dot(eye - y, normal);  // distance from the eye's plane along −N
        if (!(depth > previous_depth)) order_kept = false;
        previous_depth = depth;
      }
      const vec y = dualq::affine(pseudo.apply(point::at(p)));
      const vec projected = y - (dot(normal, y) + screen.offset) * normal;  // orthogonal projection on S
      pseudo_projection_difference = std::max(pseudo_projection_difference, dualq::max_abs(projected - by_matrix(p)));
    }
  }
  std::printf("pseudo-perspective keeps depth order along every sampled ray: %s\n", order_kept ? "yes" : "no");
  std::printf("max |orthogonal projection of the pseudo-perspective - perspective|: %.1e\n",
              pseudo_projection_difference);
  std::printf("det(pseudo.to_mat4()) = %.15f (translations and the shear D∘T∘D)\n",
              dualq::determinant(pseudo.to_mat4()));

  // ---- the picture ----------------------------------------------------------------------------
  svg::document doc(1240, 600);
  doc.text(620, 24, "Perspective from duality and translations (Goldman §1.7): dual quaternion construction vs 4x4 matrix",
           17, "middle");
  double sx0 = 1e9, sx1 = -1e9, sy0 = 1e9, sy1 = -1e9;
  for (const segment& s : scene)
    for (const vec& p : {s.a, s.b}) {
      const svg::xy q = on_screen(by_matrix(p));
      sx0 = std::min(sx0, q.x), sx1 = std::max(sx1, q.x), sy0 = std::min(sy0, q.y), sy1 = std::max(sy1, q.y);
    }
  {
    const svg::panel p = doc.add_panel(10, 40, 560, 550, sx0 - 0.03, sx1 + 0.03, sy0 - 0.03, sy1 + 0.12,
                                       "the view on the screen S");
    for (const segment& s : scene) {  // wide and pale: the dual quaternion construction
      const std::string colour = s.colour < 0 ? "#9a9a9a" : palette[s.colour];
      p.line(on_screen(by_construction(s.a)), on_screen(by_construction(s.b)), {colour, s.colour < 0 ? 3.0 : 6.0, "", 0.35});
    }
    for (const segment& s : scene)  // thin and dark on top: the 4x4 matrix
      p.line(on_screen(by_matrix(s.a)), on_screen(by_matrix(s.b)), {s.colour < 0 ? "#555555" : "#111111", 0.9, "4,3"});
    p.label(4, 12, "wide pale lines: apply_by_construction (T_F D T_{N/h} D T_{-F}, then (Y - S Y* S)/2)", 11);
    p.label(4, 26, "thin dashed lines: the 4x4 matrix to_mat4() = M_persp/h", 11);
  }
  // Side views: horizontal = distance from the eye along the view direction, vertical = up.
  auto side = [&](const vec& x) { return svg::xy{dot(x - eye, view_direction), dot(x - eye, up)}; };
  const std::vector<int> ray_cubes = {0, 1, 2, 3, 4};
  {
    const svg::panel p = doc.add_panel(580, 40, 650, 270, -0.6, 16.5, -4.5, 2.2, "side view of the scene (up vs distance from the eye), rays from E");
    p.line(side(through + 1.6 * up), side(through - 4.2 * up), {"#000000", 1.5});
    p.text(side(through - 4.3 * up), "S", 12, "middle");
    p.dot(side(eye), 4, "#000000");
    p.text(side(eye), "  E", 12, "start");
    for (const segment& s : scene) {
      if (s.colour < 0) continue;
      p.line(side(s.a), side(s.b), {palette[s.colour], 1.6});
    }
    p.line(side({0, 2, 0}), side({0, 14, 0}), {"#9a9a9a", 1.5});
    for (int c : ray_cubes)  // the ray through the top front edge of each cube, to far away
      for (const segment& s : scene)
        if (s.colour == c && s.a.z > 0 && s.b.z > 0) {
          const vec target = s.a;
          p.line(side(eye), side(eye + (16.0 / dot(target - eye, view_direction)) * (target - eye)), {palette[c], 0.7, "3,3"});
          break;
        }
  }
  {
    // In pseudo-perspective space the eye is at infinity: rays become lines parallel to N.
    auto pseudo_side = [&](const vec& x) { return side(dualq::affine(pseudo.apply(point::at(x)))); };
    auto ray_points = [&](const vec& target) {  // E + λ (P − E) from the screen out to λ = 60
      std::vector<svg::xy> ray;
      for (double lambda = screen_distance / dot(target - eye, view_direction); lambda < 60; lambda *= 1.1)
        ray.push_back(pseudo_side(eye + lambda * (target - eye)));
      return ray;
    };
    double y0 = 1e9, y1 = -1e9;
    for (const segment& s : scene)
      if (s.colour >= 0)
        for (const vec& x : {s.a, s.b}) y0 = std::min(y0, pseudo_side(x).y), y1 = std::max(y1, pseudo_side(x).y);
    const svg::panel p = doc.add_panel(580, 320, 650, 270, screen_distance - 0.05, 2 * screen_distance + 0.05,
                                       y0 - 0.12, y1 + 0.1, "after the pseudo-perspective (same side view, zoomed)");
    p.line({screen_distance, y1 + 0.05}, {screen_distance, y0 - 0.05}, {"#000000", 1.5});
    p.text({screen_distance, y0 - 0.1}, "S (fixed pointwise)", 11, "start");
    p.line({2 * screen_distance, y1 + 0.05}, {2 * screen_distance, y0 - 0.05}, {"#777777", 1.2, "6,4"});
    p.text({2 * screen_distance, y0 - 0.1}, "image of the plane at infinity (depth 2h)", 11, "end", "#555555");
    for (const segment& s : scene) {
      if (s.colour < 0) continue;
      // A segment maps to a segment (the map is projective linear and the scene is in front).
      p.line(pseudo_side(s.a), pseudo_side(s.b), {palette[s.colour], 1.6});
    }
    for (int c : ray_cubes)
      for (const segment& s : scene)
        if (s.colour == c && s.a.z > 0 && s.b.z > 0) {
          p.polyline(ray_points(s.a), {palette[c], 0.7, "3,3"});
          break;
        }
    p.label(4, 12, "rays from E are now parallel to N; depth hb/(h - b) keeps the order along each ray", 11);
  }
  const bool saved = doc.save("perspective.svg");
  std::printf("wrote perspective.svg%s\n", saved ? "" : " FAILED");

  // ---- self-check -----------------------------------------------------------------------------
  const double tol = 256 * dualq::epsilon<double> * size;  // ~12 DQ products on coordinates of size ≤ 14
  const bool ok = saved && matrix_difference < 1e-14 && projection_difference < tol && quaternion_difference < tol &&
                  ray_difference < tol && pseudo_projection_difference < tol && order_kept;
  std::printf("self-check (projections agree within %.1e, depth order kept): %s\n", tol, ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
