// dualq/motion_parameters.hpp — what a rigid motion is made of, read off its unit dual
// quaternion directly (Goldman §1.4.1, 1.4.3, 1.6.2): rotation angle and axis, the sign of the
// representative, twists (exponential coordinates), screw axis and pitch.
//
//   rotation_angle(q̂)    θ = 2 atan2(|vec q0|, scal q0) ∈ [0, 2π]          = to_screw(q̂).angle (also of a quaternion)
//   rotation_axis(q̂)     u = vec q0/|vec q0| ((0,0,1) without rotation)   = to_screw(q̂).axis.direction (θ ≠ 0)
//   translation_part(q̂)  t = 2 vec(q1 q0*)   (dual_quaternion.hpp; x ↦ R x + t)
//   canonical_sign(q̂)    ±q̂ with scal q0 ≥ 0 (ties broken deterministically)
//   same_motion(a, b)    a = ±b within a tolerance (q̂ and −q̂ are one motion)
//   to_twist(q̂)          ξ = (θ u, θ m + d u) = 2 · vec log(canonical_sign(q̂))  (exponential coordinates)
//   from_twist(ξ)        exp(ξ/2)
//   screw_axis(s), try_pitch(s)   S = (u, m + h u), h = d/θ;  ξ = θ S
//
// The factor 2: log q̂ = (θ̂/2) L̂ (Goldman §1.6.2) carries half angles, because q̂ acts by a
// two-sided sandwich; the twist (pytransform3d's exponential coordinates, Lynch & Park's
// S θ) carries the whole angle θ and the whole slide d, so ξ = 2 log and q̂ = exp(ξ/2).
//
// Composition reads as the book writes it: (b * a) applies a first, then b.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "config.hpp"
#include "dual_quaternion.hpp"
#include "interpolation.hpp"
#include "quaternion.hpp"
#include "screw.hpp"
#include "vec3.hpp"

namespace dualq {

namespace detail {
/// q0 divided by the exact power of two of its largest component (q0 itself when that is
/// 0 or not finite): the angle and the axis are scale-invariant, and the rescaled |vec q0|
/// neither under- nor overflows.
template <class T>
[[nodiscard]] quaternion<T> unit_sized_rotation(const quaternion<T>& q0) noexcept {
  const T components[4] = {q0.w, q0.x, q0.y, q0.z};
  const T scale = power_of_two_scale(components);
  return is_usable_scale(scale) ? q0 / scale : q0;
}
/// Whether x is negative, or zero with the first nonzero of `rest` negative: the tie-break
/// of canonical_sign. NaN counts as neither (comparisons are false).
template <class T, std::size_t N>
[[nodiscard]] constexpr bool is_negative_first(T x, const T (&rest)[N]) noexcept {
  if (x < T(0)) return true;
  if (x > T(0)) return false;
  for (const T c : rest) {
    if (c < T(0)) return true;
    if (c > T(0)) return false;
  }
  return false;
}
}  // namespace detail

// ---- rotation angle and axis (Goldman §1.4.1, 1.4.3) --------------------------------------------

/// The rotation angle of the quaternion q = cos(θ/2) + sin(θ/2) u (any nonzero multiple):
///   θ = 2 atan2(|vec q|, scal q) ∈ [0, 2π]
/// −q has the angle 2π − θ about −u (the same rotation). Scale-invariant (q is rescaled by a
/// power of two first, so subnormal and huge q work); q = 0 gives 0.
template <class T>
[[nodiscard]] T rotation_angle(const quaternion<T>& q) noexcept {
  const quaternion<T> r = detail::unit_sized_rotation(q);
  return T(2) * std::atan2(length(r.vector()), r.w);
}
/// The unit rotation axis u = vec q/|vec q| of the quaternion q (right-hand rule with
/// rotation_angle(q)), or (0, 0, 1) when |vec q| ≤ ε |q| (no rotation to resolve). −q gives −u.
template <class T>
[[nodiscard]] vec3<T> rotation_axis(const quaternion<T>& q) noexcept {
  const quaternion<T> r = detail::unit_sized_rotation(q);
  const vec3<T> w = r.vector();
  const T w_length = length(w);
  if (!(w_length > detail::pure_translation_threshold<T> * norm(r))) return vec3<T>::unit_z();
  return w / w_length;
}

/// The rotation angle of the motion q̂ = q0 + ε q1, without the rest of the screw:
/// rotation_angle(q0) = 2 atan2(|vec q0|, scal q0) ∈ [0, 2π], the same angle as
/// to_screw(q̂).angle (which is θ ∈ [0, 2π) with θ = 0 below its pure translation threshold
/// |vec q0| ≤ ε). −q̂ has the angle 2π − θ about the reversed axis (the same motion);
/// rotation_angle(canonical_sign(q̂)) ∈ [0, π] is the angle of the motion itself.
/// Scale-invariant: any q0 ≠ 0 gives the angle of normalize(q̂); q0 = 0 gives 0.
template <class T>
[[nodiscard]] T rotation_angle(const dual_quaternion<T>& q) noexcept { return rotation_angle(q.real); }

/// The unit direction of the rotation axis of q̂, rotation_axis(q0) = vec q0/|vec q0|, or
/// (0, 0, 1) when |vec q0| ≤ ε |q0| (no rotation to resolve, as in to_screw, and as DQ
/// Robotics' rotation_axis()). For θ ≠ 0 it equals to_screw(q̂).axis.direction; the axis line
/// through its points is to_screw(q̂).axis. −q̂ gives −u. Scale-invariant like rotation_angle.
template <class T>
[[nodiscard]] vec3<T> rotation_axis(const dual_quaternion<T>& q) noexcept { return rotation_axis(q.real); }

// ---- the sign of the representative ---------------------------------------------------------

/// The representative of ±q with scalar part ≥ 0: q when q.w > 0, −q when q.w < 0; when
/// q.w = 0 (a half turn) the first nonzero of (x, y, z) is made positive. Idempotent;
/// canonical_sign(−q) = canonical_sign(q) for every q with a nonzero component.
template <class T>
[[nodiscard]] constexpr quaternion<T> canonical_sign(const quaternion<T>& q) noexcept {
  const T rest[3] = {q.x, q.y, q.z};
  return detail::is_negative_first(q.w, rest) ? -q : q;
}
/// The representative of ±q̂ whose real part has scalar part ≥ 0 (the rotation angle in
/// [0, π]): ties (scal q0 = 0, a half turn) are broken by the first nonzero of
/// (q0.x, q0.y, q0.z), then — for q0 = 0, no motion — of (q1.w, q1.x, q1.y, q1.z), which is
/// made positive. Idempotent, canonical_sign(−q̂) = canonical_sign(q̂) for every q̂ ≠ 0, and
/// it is the same motion (transform and to_mat4 do not change). Shepperd's from_mat3 (and so
/// from_mat4, try_from_mat4) returns scal q0 ≥ 0 as well. Near a half turn the choice of sign jumps; compare
/// motions with same_motion, not through canonical_sign.
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> canonical_sign(const dual_quaternion<T>& q) noexcept {
  const T rest[7] = {q.real.x, q.real.y, q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z};
  return detail::is_negative_first(q.real.w, rest) ? -q : q;
}

/// Whether a and b are the same rigid motion, q̂ and −q̂ being one motion: every component
/// of a − b, or every component of a + b, is at most tolerance · max(1, the largest
/// |component| of a and b) in magnitude (the bound grows with the translation, like is_unit,
/// because |q1| = |t|/2); false when a component is not finite. For unit inputs; two non-unit multiples of one motion (2q̂ and q̂)
/// compare unequal — normalize first.
template <class T>
[[nodiscard]] bool same_motion(const dual_quaternion<T>& a, const dual_quaternion<T>& b,
                               T tolerance = default_tolerance<T>) noexcept {
  const T ca[8] = {a.real.w, a.real.x, a.real.y, a.real.z, a.dual.w, a.dual.x, a.dual.y, a.dual.z};
  const T cb[8] = {b.real.w, b.real.x, b.real.y, b.real.z, b.dual.w, b.dual.x, b.dual.y, b.dual.z};
  T size = T(1), difference = T(0), sum = T(0);
  for (std::size_t i = 0; i < 8; ++i) {
    if (!std::isfinite(ca[i]) || !std::isfinite(cb[i])) return false;
    size = std::fmax(size, std::fmax(std::fabs(ca[i]), std::fabs(cb[i])));
    difference = std::fmax(difference, std::fabs(ca[i] - cb[i]));
    sum = std::fmax(sum, std::fabs(ca[i] + cb[i]));
  }
  const T bound = tolerance * size;
  return difference <= bound || sum <= bound;
}

// ---- twists: exponential coordinates (Goldman §1.4.3, 1.6.2) ------------------------------------

/// A twist ξ = (angular, linear) = (ω, v) of R⁶, in the order of pytransform3d and Lynch &
/// Park: the motion exp(ξ/2) (as the pure dual quaternion ω + ε v halved) rotates by |ω|
/// about the axis of direction ω/|ω| through the point ω × v/|ω|² and slides by
/// (ω·v)/|ω| along it; ω = 0 is the translation by v. Aggregate, trivially copyable.
template <class T>
struct twist {
  vec3<T> angular;  ///< ω = θ u
  vec3<T> linear;   ///< v = θ m + d u (m = a × u, the moment of the axis)
};

using twistf = twist<float>;
using twistd = twist<double>;

template <class T> [[nodiscard]] constexpr bool operator==(const twist<T>& a, const twist<T>& b) noexcept { return a.angular == b.angular && a.linear == b.linear; }
template <class T> [[nodiscard]] constexpr bool operator!=(const twist<T>& a, const twist<T>& b) noexcept { return !(a == b); }
template <class T> [[nodiscard]] constexpr twist<T> operator*(detail::non_deduced_t<T> s, const twist<T>& a) noexcept { return {s * a.angular, s * a.linear}; }

namespace detail {
/// 2 · the vector parts of log of a unit q̂ with scal q0 ≥ 0 (never the turn by 2π).
template <class T>
[[nodiscard]] twist<T> twist_of_unit(const dual_quaternion<T>& q) noexcept {
  const std::optional<dual_quaternion<T>> l = log_of_unit(canonical_sign(q));
  if (!l) return {vec3<T>::zero(), vec3<T>::zero()};  // unreachable: scal q0 ≥ 0 after canonical_sign
  return {T(2) * l->real.vector(), T(2) * l->dual.vector()};
}
}  // namespace detail

/// The exponential coordinates ξ = (θ u, θ m + d u) of the motion of the unit q̂ (Goldman
/// §1.4.3, 1.6.2): twice the vector parts of log canonical_sign(q̂), so θ ∈ [0, π] and
/// to_twist(−q̂) = to_twist(q̂) (a function of the motion, like pytransform3d's
/// exponential_coordinates_from_transform). (θ, d, u + ε m) are the screw parameters of
/// canonical_sign(q̂); a pure translation by t gives (0, t). At a half turn (θ = π) the sign
/// rule of canonical_sign picks one of the two axes ±u.
/// Precondition: q̂ unit (asserted; if the handler returns, the twist of normalize(q̂), and
/// 0 for q0 = 0).
template <class T>
[[nodiscard]] twist<T> to_twist(const dual_quaternion<T>& q) noexcept {
  return detail::of_unit(q, detail::twist_of_unit<T>, twist<T>{vec3<T>::zero(), vec3<T>::zero()},
                         "to_twist: dual quaternion is not unit");
}
/// to_twist(q̂), or empty when q̂ is not unit within `tolerance` (see is_unit) or the twist is
/// not representable (|v| ≈ |t| beyond the range of T: a dual part near the largest T).
template <class T>
[[nodiscard]] std::optional<twist<T>> try_to_twist(const dual_quaternion<T>& q, T tolerance = default_tolerance<T>) noexcept {
  if (!is_unit(q, tolerance)) return std::nullopt;
  const twist<T> xi = detail::twist_of_unit(q);
  for (const T c : {xi.angular.x, xi.angular.y, xi.angular.z, xi.linear.x, xi.linear.y, xi.linear.z})
    if (!std::isfinite(c)) return std::nullopt;
  return xi;
}

/// The unit dual quaternion of the twist ξ = (ω, v): exp(ξ/2) = exp(ω/2 + ε v/2) (Goldman
/// §1.6.2), for every finite ξ (|ω| > π too: the long way round, a representative with
/// scal q0 < 0 beyond |ω| = π). from_twist(to_twist(q̂)) = canonical_sign(q̂);
/// from_twist({0, t}) = the translation by t.
template <class T>
[[nodiscard]] dual_quaternion<T> from_twist(const twist<T>& xi) noexcept {
  return exp(dual_quaternion<T>{quaternion<T>::pure(T(0.5) * xi.angular), quaternion<T>::pure(T(0.5) * xi.linear)});
}

/// The unit screw axis S of the screw s (Lynch & Park, pytransform3d's screw_axis): with u
/// the unit direction and m the moment of s.axis,
///   θ ≠ 0:  S = (u, m + h u),  h = d/θ the pitch;   θ = 0 (a pure translation):  S = (0, u),
/// so that the twist is θ S for θ ≠ 0 and d S for θ = 0. The axis is normalized here.
/// Precondition: s.axis.direction ≠ 0 (asserted; S = (0, 0) if the handler returns).
template <class T>
[[nodiscard]] twist<T> screw_axis(const screw_parameters<T>& s) noexcept {
  const std::optional<line<T>> axis = try_normalize(s.axis);
  DUALQ_ASSERT(axis.has_value(), "screw_axis: axis line has zero direction");
  if (!axis) return {vec3<T>::zero(), vec3<T>::zero()};
  const vec3<T>& u = axis->direction;
  if (s.angle == T(0)) return {vec3<T>::zero(), u};
  return {u, axis->moment + (s.distance / s.angle) * u};
}

/// The pitch h = d/θ of the screw s (slide per radian), or empty for θ = 0 (a pure
/// translation: infinite pitch; pytransform3d returns h = ∞ there).
template <class T>
[[nodiscard]] std::optional<T> try_pitch(const screw_parameters<T>& s) noexcept {
  if (s.angle == T(0)) return std::nullopt;
  return s.distance / s.angle;
}

}  // namespace dualq
