// tests/support/screw_reference.hpp — screw motions built and taken apart with GLM 4x4
// matrices only, in double precision, as the independent reference of test_screw.cpp and
// test_interpolation.cpp. Nothing here calls dualq's screw or interpolation code.
#pragma once

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <dualq/dual_quaternion.hpp>
#include <dualq/quaternion.hpp>
#include <dualq/vec3.hpp>

namespace dualq::test {

using glm_mat4 = glm::dmat4;
using glm_mat3 = glm::dmat3;
using glm_vec3 = glm::dvec3;

template <class T> glm_vec3 to_dvec3(const vec3<T>& v) { return {double(v.x), double(v.y), double(v.z)}; }
template <class T> vec3<T> from_dvec3(const glm_vec3& v) { return {T(v.x), T(v.y), T(v.z)}; }

/// x ↦ R x + t as a GLM matrix: translate(t) · mat4_cast(r), r = (w, x, y, z) unit.
template <class T>
glm_mat4 rigid_matrix(const quaternion<T>& r, const vec3<T>& t) {
  const glm::dquat g(double(r.w), double(r.x), double(r.y), double(r.z));
  return glm::translate(glm_mat4(1.0), to_dvec3(t)) * glm::mat4_cast(g);
}

/// The screw: rotation by `angle` about the line through `a` with unit direction `u`, then
/// translation by `distance` along u — translate(a + d u) · rotate(θ, u) · translate(−a).
inline glm_mat4 screw_matrix(double angle, double distance, const glm_vec3& u, const glm_vec3& a) {
  return glm::translate(glm_mat4(1.0), a + distance * u) * glm::rotate(glm_mat4(1.0), angle, u) *
         glm::translate(glm_mat4(1.0), -a);
}

/// The point m·p of a rigid 4x4 matrix (column vectors).
inline glm_vec3 apply(const glm_mat4& m, const glm_vec3& p) { return glm_vec3(m * glm::dvec4(p, 1.0)); }

/// A point moved by the unit dual quaternion q, computed from its parts (Goldman §1.4.1):
/// p ↦ R p + t with R = rotation_part(q), t = translation_part(q).
template <class T>
vec3<T> move_point(const dual_quaternion<T>& q, const vec3<T>& p) {
  return rotate(rotation_part(q), p) + translation_part(q);
}

/// Screw parameters read off a rigid matrix by plain linear algebra (not by dualq):
/// θ ∈ [0, π] and u from the rotation block (cos θ = (tr R − 1)/2, sin θ u = skew part),
/// d = u·t, and the axis point a ⊥ u solving (I − R + u uᵀ) a = t − d u.
/// Accurate for θ away from 0 and π (the skew part then has size sin θ).
struct matrix_screw {
  double angle;
  double distance;
  glm_vec3 direction;
  glm_vec3 point;
};
inline matrix_screw screw_of_matrix(const glm_mat4& m) {
  const glm_mat3 r(m);
  const glm_vec3 t(m[3]);
  // GLM is column-major: r[col][row].
  const glm_vec3 skew(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);  // 2 sin θ u
  const double cos_angle = (r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0;
  const double sin_angle = glm::length(skew) / 2.0;
  matrix_screw s{};
  s.angle = std::atan2(sin_angle, cos_angle);
  s.direction = skew / glm::length(skew);
  s.distance = glm::dot(s.direction, t);
  const glm_mat3 system = glm_mat3(1.0) - r + glm::outerProduct(s.direction, s.direction);
  s.point = glm::inverse(system) * (t - s.distance * s.direction);
  return s;
}

}  // namespace dualq::test
