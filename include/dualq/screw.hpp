// dualq/screw.hpp — Chasles' theorem: every rigid motion is a screw (Goldman §1.4.3).
//
// A unit dual quaternion q̂ is a rotation by θ about a unique axis line L̂ = u + ε m
// (|u| = 1, m = a × u for a point a of the axis) together with a translation by d along u:
//   q̂ = cos(θ̂/2) + sin(θ̂/2) L̂,   θ̂ = θ + ε d                                 (Goldman §1.4.3)
//   q0 = cos(θ/2) + sin(θ/2) u,   q1 = −(d/2) sin(θ/2) + sin(θ/2) m + (d/2) cos(θ/2) u
// The rotation and the translation along the axis commute: q̂ = T_{d u} (T_a R T_a*).
//
// to_screw() extracts (θ, d, L̂) with θ ∈ [0, 2π): q̂ and −q̂ are the same motion, and the
// two representatives have θ and 2π − θ (with the axis reversed), so the round trip
// from_screw(to_screw(q̂)) == q̂ keeps the sign. from_screw() rebuilds q̂ by
// dual_quaternion::screw(); from_screw(θ̂, L̂) evaluates the dual-angle form with dual-number
// trigonometry (Goldman §1.1).
#pragma once

#include <cmath>
#include <optional>

#include "config.hpp"
#include "dual_number.hpp"
#include "dual_quaternion.hpp"
#include "elements.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

namespace dualq {

/// The screw of a rigid motion (Goldman §1.4.3, Chasles): the rotation by `angle` (radians,
/// right-hand rule about axis.direction) about the line `axis`, together with the
/// translation by `distance` along axis.direction. to_screw() returns a unit direction u,
/// the moment m = a × u with a = u × m the point of the axis closest to the origin, and
/// angle ∈ [0, 2π). Aggregate, trivially copyable.
template <class T>
struct screw_parameters {
  T angle;       ///< θ, radians
  T distance;    ///< d, the translation along axis.direction
  line<T> axis;  ///< L̂ = u + ε m, Plücker coordinates (unit u from to_screw)

  /// The dual angle θ̂ = θ + ε d of the screw (Goldman §1.4.3).
  [[nodiscard]] constexpr dual_number<T> dual_angle() const noexcept { return {angle, distance}; }
  /// The point of the axis closest to the origin, a = u × m (Goldman §1.3.3, for a unit u).
  [[nodiscard]] constexpr vec3<T> axis_point() const noexcept { return cross(axis.direction, axis.moment); }
};

using screw_parametersf = screw_parameters<float>;
using screw_parametersd = screw_parameters<double>;

namespace detail {

/// Below this |vec q0| the motion is taken as a pure translation (q0 = ±O). At |vec q0| ≤ ε
/// the rotation is below the resolution of T: cos(θ/2) rounds to ±1, and dropping it changes
/// q̂ by at most ε (1 + |t|), i.e. by rounding. Above it the general formulas divide by
/// |vec q0| > ε, so m = a × u stays finite (|m| ≲ |t|/ε).
template <class T>
constexpr T pure_translation_threshold = epsilon<T>;

/// The extraction of Goldman §1.4.3 for a q̂ that is unit (not checked here).
template <class T>
[[nodiscard]] screw_parameters<T> screw_of_unit(const dual_quaternion<T>& q) noexcept {
  const T full_turn = T(2) * detail::pi<T>;
  const T s = q.real.w;
  const vec3<T> w = q.real.vector();
  const T w_length = length(w);
  const vec3<T> t = translation_part(q);  // t = 2 vec(q1 q0*)
  if (!(w_length > pure_translation_threshold<T>)) {
    // Pure translation q̂ = ±(O + ε t/2): θ = 0 (or 2π for −O), the axis through O along t.
    const T angle = s >= T(0) ? T(0) : full_turn;
    // try_normalize rescales first, so a subnormal t still gives an exactly unit direction.
    const std::optional<vec3<T>> direction = try_normalize(t);
    if (!direction) return {angle, T(0), {vec3<T>::unit_z(), vec3<T>::zero()}};
    return {angle, length(t), {*direction, vec3<T>::zero()}};
  }
  const T angle = T(2) * std::atan2(w_length, s);  // ∈ (0, 2π)
  const vec3<T> u = w / w_length;
  const T distance = dot(u, t);  // stable for every θ (unlike −2 scal(q1)/sin(θ/2))
  // m = (vec q1 − (d/2) cos(θ/2) u)/sin(θ/2). For a unit q̂ the component of vec q1 along u
  // is exactly (d/2) cos(θ/2) u, so we remove that component itself, as u × (vec q1 × u):
  // then u·m vanishes to the rounding of m itself (a valid Plücker line) however large the
  // part of vec q1 along u is, and whatever the rounding in d. sin(θ/2) = |vec q0|.
  const vec3<T> moment = cross(u, cross(q.dual.vector(), u)) / w_length;
  return {angle, distance, {u, moment}};
}

/// f(q̂) for a function f defined on unit dual quaternions (the fast path of to_screw,
/// to_twist): when q̂ is not unit, DUALQ_ASSERT(message) and, if the handler returns,
/// f(normalize(q̂)), or `fallback` when q0 = 0 (no motion is represented).
template <class T, class F, class R>
[[nodiscard]] R of_unit(const dual_quaternion<T>& q, F f, const R& fallback, const char* message) noexcept {
  const bool unit = is_unit(q);
  DUALQ_ASSERT(unit, message);
  static_cast<void>(message);  // unused when DUALQ_ASSERT is compiled out (NDEBUG)
  if (unit) return f(q);
  const auto normalized = try_normalize(q);
  return normalized ? f(*normalized) : fallback;
}

}  // namespace detail

/// The screw parameters of the unit dual quaternion q̂ = q0 + ε q1, q0 = (s, w),
/// t = 2 vec(q1 q0*) (Goldman §1.4.3, stable form):
///   θ = 2 atan2(|w|, s) ∈ [0, 2π),  u = w/|w|,  d = u·t,
///   m = (vec q1 − (d/2) cos(θ/2) u)/sin(θ/2),   axis point a = u × m = (t⊥ + cot(θ/2) u×t)/2.
/// Degenerate cases: |w| ≤ ε (pure translation q0 = ±O): θ = 0 (2π for −O), u = t/|t|,
/// d = |t|, m = 0 — the axis is any line parallel to t, and the one through O is returned;
/// the identity (t = 0 too): u = (0, 0, 1), d = 0. θ = π (s = 0) is regular.
/// Precondition: q̂ unit (asserted; if the handler returns, the screw of normalize(q̂) is
/// returned, and the identity screw {0, 0, ((0,0,1), 0)} when q0 = 0).
template <class T>
[[nodiscard]] screw_parameters<T> to_screw(const dual_quaternion<T>& q) noexcept {
  return detail::of_unit(q, detail::screw_of_unit<T>, screw_parameters<T>{T(0), T(0), {vec3<T>::unit_z(), vec3<T>::zero()}},
                         "to_screw: dual quaternion is not unit");
}

/// to_screw(q̂), or empty when q̂ is not unit within `tolerance` (see is_unit; this includes
/// q0 = 0, where no motion is represented).
template <class T>
[[nodiscard]] std::optional<screw_parameters<T>> try_to_screw(const dual_quaternion<T>& q,
                                                              T tolerance = default_tolerance<T>) noexcept {
  if (!is_unit(q, tolerance)) return std::nullopt;
  return detail::screw_of_unit(q);
}

/// The screw motion of the parameters s (Goldman §1.4.3):
///   S = cos(θ̂/2) + sin(θ̂/2) L̂ = T_{d u} (T_a R T_a*),  θ̂ = θ + ε d,  L̂ = axis/|axis.direction|
/// i.e. dual_quaternion<T>::screw(s.angle, s.distance, s.axis). from_screw(to_screw(q̂)) == q̂
/// (same sign). Precondition: s.axis.direction ≠ 0 (asserted; yields the identity).
template <class T>
[[nodiscard]] dual_quaternion<T> from_screw(const screw_parameters<T>& s) noexcept {
  return dual_quaternion<T>::screw(s.angle, s.distance, s.axis);
}

/// The dual angle θ̂ = θ + ε d of the unit q̂ (Goldman §1.4.3): to_screw(q̂).dual_angle().
/// Precondition: as to_screw.
template <class T>
[[nodiscard]] dual_number<T> screw_dual_angle(const dual_quaternion<T>& q) noexcept {
  return to_screw(q).dual_angle();
}

/// The screw motion in its dual-angle form, evaluated with dual-number trigonometry
/// (Goldman §1.1, 1.4.3):
///   S = cos(θ̂/2) + sin(θ̂/2) L̂,  L̂ = (v + ε m)/|v|,
/// with cos(θ + εd)/2 = cos(θ/2) − ε (d/2) sin(θ/2), sin(θ̂/2) = sin(θ/2) + ε (d/2) cos(θ/2).
/// Equal to from_screw({θ, d, axis}). Precondition: axis.direction ≠ 0 (asserted; yields the
/// identity).
template <class T>
[[nodiscard]] dual_quaternion<T> from_screw(const dual_number<T>& dual_angle, const line<T>& axis) noexcept {
  // The unit axis (try_normalize rescales first: exact for tiny or huge directions).
  const std::optional<line<T>> unit = try_normalize(axis);
  DUALQ_ASSERT(unit.has_value(), "from_screw: axis line has zero direction");
  if (!unit) return dual_quaternion<T>::identity();
  const dual_quaternion<T> unit_axis{quaternion<T>::pure(unit->direction), quaternion<T>::pure(unit->moment)};
  const dual_number<T> half = dual_angle * T(0.5);
  const dual_number<T> c = cos(half);
  const dual_quaternion<T> scalar_part{{c.real, T(0), T(0), T(0)}, {c.dual, T(0), T(0), T(0)}};
  return scalar_part + sin(half) * unit_axis;
}

}  // namespace dualq
