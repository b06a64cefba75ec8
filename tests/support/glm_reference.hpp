// tests/support/glm_reference.hpp — independent 4x4 reference matrices built with GLM.
//
// Every builder uses GLM's own functions (glm::translate, glm::rotate, glm::inverse, ...) or
// the textbook matrix written out entry by entry, never a dualq conversion: tests compare
// dualq's dual quaternion results against these. Column vectors, like GLM and dualq.
//
//   glm_translation(t)                      glm::translate(I, t)
//   glm_rotation(angle, axis)               glm::rotate(I, angle, axis)   (axis through O)
//   glm_rotation_about_line(angle, a, u)    translate(a) · rotate(angle, u) · translate(−a)
//   glm_screw(angle, d, a, u)               translate(d û) · glm_rotation_about_line(angle, a, u)
//   glm_rigid(r, t)                         translate(t) · mat4_cast(r)   (rotate, then translate)
//   glm_reflection(N, d)                    Householder [[I − 2N̂N̂ᵀ, −2d̂N̂], [0, 1]] (N̂ = N/|N|)
//   glm_plane_matrix(M)                     transpose(inverse(M)): the map of plane coordinates
//   glm_apply(M, point | vec3 | plane | line)
//
// Only the vec3 / mat4 GLM conversions of dualq/glm.hpp (plain layout copies, tested in
// test_glm.cpp) are used to move values in and out.
#pragma once

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <dualq/elements.hpp>
#include <dualq/glm.hpp>
#include <dualq/vec3.hpp>

namespace dualq::test {

template <class T> using glm_vec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using glm_vec4 = glm::vec<4, T, glm::defaultp>;
template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using glm_quat = glm::qua<T, glm::defaultp>;

/// glm::translate(I, t): x ↦ x + t.
template <class T>
glm_mat4<T> glm_translation(const vec3<T>& t) {
  return glm::translate(glm_mat4<T>(T(1)), to_glm(t));
}
/// glm::rotate(I, angle, axis): the rotation by `angle` (right-handed) about `axis` through O.
/// GLM normalizes the axis itself.
template <class T>
glm_mat4<T> glm_rotation(T angle, const vec3<T>& axis) {
  return glm::rotate(glm_mat4<T>(T(1)), angle, to_glm(axis));
}
/// The rotation by `angle` about the line through `a` with direction `u`:
/// translate(a) · rotate(angle, u) · translate(−a).
template <class T>
glm_mat4<T> glm_rotation_about_line(T angle, const vec3<T>& a, const vec3<T>& u) {
  return glm_translation(a) * glm_rotation(angle, u) * glm_translation(-a);
}
/// The screw: rotation by `angle` about the line (a, u), then translation by `distance`
/// along û = u/|u|: translate(distance û) · translate(a) · rotate(angle, u) · translate(−a).
template <class T>
glm_mat4<T> glm_screw(T angle, T distance, const vec3<T>& a, const vec3<T>& u) {
  const glm_vec3<T> unit_u = glm::normalize(to_glm(u));
  return glm::translate(glm_mat4<T>(T(1)), distance * unit_u) * glm_rotation_about_line(angle, a, u);
}
/// translate(t) · mat4_cast(r): rotate by the unit quaternion r (given as GLM's), then translate.
template <class T>
glm_mat4<T> glm_rigid(const glm_quat<T>& r, const vec3<T>& t) {
  return glm_translation(t) * glm::mat4_cast(r);
}
/// The reflection in the plane N·x + d = 0, written out (Goldman §1.4.6) with N̂ = N/|N|,
/// d̂ = d/|N|: [[I − 2 N̂N̂ᵀ, −2 d̂ N̂], [0, 1]]. GLM has no reflection builder.
template <class T>
glm_mat4<T> glm_reflection(const vec3<T>& normal, T offset) {
  const glm_vec3<T> n = to_glm(normal);
  const T length = glm::length(n);
  const glm_vec3<T> u = n / length;
  const T d = offset / length;
  glm_mat4<T> m(T(1));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = (r == c ? T(1) : T(0)) - T(2) * u[r] * u[c];
  for (int r = 0; r < 3; ++r) m[3][r] = -T(2) * d * u[r];
  return m;
}
/// The matrix of plane coordinates (N; d) for the point map M: transpose(inverse(M)).
template <class T>
glm_mat4<T> glm_plane_matrix(const glm_mat4<T>& m) {
  return glm::transpose(glm::inverse(m));
}

/// M (p; m) for a mass-point, homogeneous (not divided).
template <class T>
point<T> glm_apply(const glm_mat4<T>& m, const point<T>& x) {
  const glm_vec4<T> r = m * glm_vec4<T>(to_glm(x.weighted_position), x.mass);
  return {{r.x, r.y, r.z}, r.w};
}
/// M (v; 0) for a vector: its first three coordinates.
template <class T>
vec3<T> glm_apply(const glm_mat4<T>& m, const vec3<T>& v) {
  const glm_vec4<T> r = m * glm_vec4<T>(to_glm(v), T(0));
  return {r.x, r.y, r.z};
}
/// The plane (N; d) mapped by the point map M: transpose(inverse(M)) (N; d).
template <class T>
plane<T> glm_apply(const glm_mat4<T>& m, const plane<T>& x) {
  const glm_vec4<T> r = glm_plane_matrix(m) * glm_vec4<T>(to_glm(x.normal), x.offset);
  return {{r.x, r.y, r.z}, r.w};
}
/// The line (v, m) mapped by the affine map M, through two of its points: p0 = v × m/|v|²
/// (the point closest to O) and p1 = p0 + v, mapped to q0, q1; the result is
/// (q1 − q0, q0 × q1). For rigid motions and reflections |q1 − q0| = |v|, so it equals the
/// Plücker image of (v, m), orientation included.
template <class T>
line<T> glm_apply(const glm_mat4<T>& m, const line<T>& x) {
  const glm_vec3<T> v = to_glm(x.direction);
  const glm_vec3<T> p0 = glm::cross(v, to_glm(x.moment)) / glm::dot(v, v);
  const glm_vec3<T> p1 = p0 + v;
  const glm_vec4<T> q0 = m * glm_vec4<T>(p0, T(1));
  const glm_vec4<T> q1 = m * glm_vec4<T>(p1, T(1));
  const glm_vec3<T> a(q0.x / q0.w, q0.y / q0.w, q0.z / q0.w);
  const glm_vec3<T> b(q1.x / q1.w, q1.y / q1.w, q1.z / q1.w);
  return {from_glm(b - a), from_glm(glm::cross(a, b))};
}

/// The largest absolute difference between two GLM matrices' entries.
template <class T>
T glm_max_difference(const glm_mat4<T>& a, const glm_mat4<T>& b) {
  T worst = T(0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) worst = std::fmax(worst, std::fabs(a[c][r] - b[c][r]));
  return worst;
}

}  // namespace dualq::test
