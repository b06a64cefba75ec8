// dualq/visualization.hpp — seeing quaternions and dual quaternions as motions of 4-D and
// 8-D space (Goldman §1.8).
//
// A unit quaternion q0 = cos(θ/2) O + sin(θ/2) u, with an orthonormal frame (u, v, w = u×v),
// splits R⁴ into two orthogonal planes span{O, u} and span{v, w} that every map built from
// q0 turns rigidly (Goldman §1.8):
//   x ↦ q0 x      rotates span{O,u} by +θ/2 and span{v,w} by +θ/2,
//   x ↦ x q0      rotates span{O,u} by +θ/2 and span{v,w} by −θ/2,
//   x ↦ q0 x q0*  fixes span{O,u} and rotates span{v,w} by θ (the rotation of R³).
// A dual quaternion is an 8-vector (x0 | x1) = x0 + ε x1, and R⁸ splits into the four mutually
// orthogonal planes span{O,u}, span{v,w}, ε span{O,u}, ε span{v,w}, invariant under
// L8(R) = [[L(q0), 0], [0, L(q0)]] (and R8(R), and the sandwiches of R). The 8x8 matrices
// themselves (left_matrix, right_matrix, isometry8, line_isometry8) live in motion.hpp.
// A translation T_t = O + ε t/2 is a shear of R⁸: L8(T_t) = [[I, 0], [L(t/2), I]], so
// L8(T_t) − I ≠ 0 (t ≠ 0) and (L8(T_t) − I)² = 0; on points m O + ε p ↦ m O + ε (p + m t).
// A unit q̂ = T_t R is a rotation of the four planes followed by this shear:
// L8(q̂) = L8(T_t) L8(R).
//
// The rotation angle of a plane with orthonormal basis (first, second) is α when
//   M first = cos α first + sin α second,  M second = −sin α first + cos α second.
#pragma once

#include <array>
#include <cmath>

#include "config.hpp"
#include "dual_quaternion.hpp"
#include "matrix.hpp"
#include "motion.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

namespace dualq {

/// The orthonormal right-handed frame (axis u, v, w = u × v) of a unit quaternion
/// q0 = cos(θ/2) O + sin(θ/2) u, with its angle θ = 2 atan2(|vec q0|, scal q0) ∈ [0, 2π].
/// For q0 = ±O (no axis) u = e_z. v is the normalized component of the coordinate axis least
/// aligned with u orthogonal to u (deterministic; any unit v ⟂ u gives the same planes up to
/// a rotation inside span{v, w}).
template <class T>
struct rotation_frame {
  vec3<T> axis;  ///< u
  vec3<T> v;
  vec3<T> w;  ///< u × v
  T angle;    ///< θ ∈ [0, 2π]
};

/// A 2-plane through 0 of R⁸ (the dual quaternions) with orthonormal basis (first, second).
template <class T>
struct plane8 {
  dual_quaternion<T> first;
  dual_quaternion<T> second;
};

namespace detail {
template <class T>
[[nodiscard]] rotation_frame<T> visualization_frame(const quaternion<T>& q0) noexcept {
  const vec3<T> vector_part = q0.vector();
  const T sine_length = length(vector_part);
  const vec3<T> u = sine_length > T(0) ? vector_part / sine_length : vec3<T>::unit_z();
  const T angle = sine_length > T(0) || q0.w != T(0) ? T(2) * std::atan2(sine_length, q0.w) : T(0);
  const T ax = std::fabs(u.x), ay = std::fabs(u.y), az = std::fabs(u.z);
  const vec3<T> least_aligned = ax <= ay && ax <= az ? vec3<T>::unit_x() : (ay <= az ? vec3<T>::unit_y() : vec3<T>::unit_z());
  const vec3<T> v = normalize(least_aligned - dot(least_aligned, u) * u);
  return {u, v, cross(u, v), angle};
}
}  // namespace detail

/// The frame (u, v, w) and angle θ of the unit quaternion q0 (see rotation_frame; Goldman §1.8).
/// Precondition: q0 is unit (asserted; the frame of q0/|q0| is returned, e_z/θ = 0 for q0 = 0).
template <class T>
[[nodiscard]] rotation_frame<T> rotation_frame_of(const quaternion<T>& q0) noexcept {
  DUALQ_ASSERT(is_unit(q0), "rotation_frame_of: the quaternion is not unit");
  const T n = norm(q0);
  return detail::visualization_frame(n > T(0) ? q0 / n : q0);
}
/// rotation_frame_of(q̂.real). Precondition: q̂.real unit (asserted).
template <class T>
[[nodiscard]] rotation_frame<T> rotation_frame_of(const dual_quaternion<T>& q) noexcept { return rotation_frame_of(q.real); }

/// The four mutually orthogonal planes of R⁸ (Goldman §1.8), in this order:
///   span{O, u}, span{v, w}, ε span{O, u}, ε span{v, w}.
/// Their eight basis vectors are an orthonormal basis of R⁸.
template <class T>
[[nodiscard]] constexpr std::array<plane8<T>, 4> invariant_planes(const rotation_frame<T>& frame) noexcept {
  const quaternion<T> o = quaternion<T>::identity(), u = quaternion<T>::pure(frame.axis),
                      v = quaternion<T>::pure(frame.v), w = quaternion<T>::pure(frame.w), zero = quaternion<T>::zero();
  return {{{{o, zero}, {u, zero}}, {{v, zero}, {w, zero}}, {{zero, o}, {zero, u}}, {{zero, v}, {zero, w}}}};
}
/// invariant_planes(rotation_frame_of(q̂)). Precondition: q̂.real unit (asserted).
template <class T>
[[nodiscard]] std::array<plane8<T>, 4> invariant_planes(const dual_quaternion<T>& q) noexcept { return invariant_planes(rotation_frame_of(q)); }

/// The Euclidean dot product of R⁸, x0·y0 + x1·y1 (not the dual dot product of Goldman §1.2.3).
template <class T>
[[nodiscard]] constexpr T dot8(const dual_quaternion<T>& x, const dual_quaternion<T>& y) noexcept { return dot(x.real, y.real) + dot(x.dual, y.dual); }

/// The coordinates (x·first, x·second) of the orthogonal projection of x onto the plane:
/// how x is drawn in that plane.
template <class T>
[[nodiscard]] constexpr std::array<T, 2> plane_coordinates(const plane8<T>& plane, const dual_quaternion<T>& x) noexcept {
  return {dot8(plane.first, x), dot8(plane.second, x)};
}

/// The rotation angles of x̂ ↦ R x̂ (L8(R)) on the four planes: {θ/2, θ/2, θ/2, θ/2} (Goldman §1.8).
template <class T>
[[nodiscard]] constexpr std::array<T, 4> left_multiplication_angles(const rotation_frame<T>& frame) noexcept {
  const T half = frame.angle / T(2);
  return {half, half, half, half};
}
/// The rotation angles of x̂ ↦ x̂ R (R8(R)) on the four planes: {θ/2, −θ/2, θ/2, −θ/2}.
template <class T>
[[nodiscard]] constexpr std::array<T, 4> right_multiplication_angles(const rotation_frame<T>& frame) noexcept {
  const T half = frame.angle / T(2);
  return {half, -half, half, -half};
}
/// The rotation angles of the sandwiches X ↦ R X R† and L ↦ R L R* (equal for a rotation
/// R, whose dual part is 0) on the four planes: {0, θ, 0, θ}.
template <class T>
[[nodiscard]] constexpr std::array<T, 4> sandwich_angles(const rotation_frame<T>& frame) noexcept {
  return {T(0), frame.angle, T(0), frame.angle};
}

/// L8(T_t) = left_matrix(T_t) (motion.hpp), the 8x8 matrix of x̂ ↦ T_t x̂ with T_t = O + ε t/2
/// (Goldman §1.8): the shear
///   [[I, 0], [L(t/2), I]],  (x0 | x1) ↦ (x0 | x1 + (t/2) x0).
/// M − I ≠ 0 for t ≠ 0 and (M − I)² = 0.
template <class T>
[[nodiscard]] constexpr mat8<T> translation_left_shear(const vec3<T>& t) noexcept {
  return left_matrix(dual_quaternion<T>::translation(t));
}
/// isometry8(T_t) (motion.hpp), the 8x8 matrix of the point/plane sandwich X ↦ T_t X T_t†
/// (Goldman §1.8): the shear
///   [[I, 0], [L(t/2) + R(t/2), I]],  (x0 | x1) ↦ (x0 | x1 + (t x0 + x0 t)/2),
/// with (t x0 + x0 t)/2 = (−t·vec x0, (scal x0) t); so m O + ε p ↦ m O + ε (p + m t).
template <class T>
[[nodiscard]] constexpr mat8<T> translation_sandwich_shear(const vec3<T>& t) noexcept {
  return isometry8(dual_quaternion<T>::translation(t));
}

/// Everything Goldman §1.8 draws for a unit dual quaternion q̂ = T_t R:
/// the frame of R, the translation t = 2 vec(q1 q0*), the four planes, the rotation angles
/// of L8(R), R8(R) and the sandwiches on them, and q̂ itself projected onto each plane
/// (coordinates[0] = (cos θ/2, sin θ/2), coordinates[1] = (0, 0), coordinates[2], [3] = the
/// dual part q1 = (t/2) q0 seen in ε span{O,u} and ε span{v,w}).
template <class T>
struct dual_quaternion_picture {
  rotation_frame<T> frame;
  vec3<T> translation;
  std::array<plane8<T>, 4> planes;
  std::array<T, 4> left_angles;
  std::array<T, 4> right_angles;
  std::array<T, 4> sandwich_angles;
  std::array<std::array<T, 2>, 4> coordinates;
};

/// The picture of the unit dual quaternion q̂ (Goldman §1.8; see dual_quaternion_picture).
/// Precondition: q̂ is unit (asserted; a non-unit q̂ is pictured as given, with the frame of
/// q0/|q0|).
template <class T>
[[nodiscard]] dual_quaternion_picture<T> visualize(const dual_quaternion<T>& q) noexcept {
  DUALQ_ASSERT(is_unit(q), "visualize: the dual quaternion is not unit");
  dual_quaternion_picture<T> picture{};
  const T n = norm(q.real);
  picture.frame = detail::visualization_frame(n > T(0) ? q.real / n : q.real);
  picture.translation = translation_part(q);
  picture.planes = invariant_planes(picture.frame);
  picture.left_angles = left_multiplication_angles(picture.frame);
  picture.right_angles = right_multiplication_angles(picture.frame);
  picture.sandwich_angles = sandwich_angles(picture.frame);
  for (std::size_t i = 0; i < 4; ++i) picture.coordinates[i] = plane_coordinates(picture.planes[i], q);
  return picture;
}

}  // namespace dualq
