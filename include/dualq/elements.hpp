// dualq/elements.hpp — the geometric element types as plain data (Goldman §1.3).
//
// The types live here, apart from geometry.hpp, so that dual_quaternion.hpp can build
// rotations about lines without a circular include. Their embeddings into dual
// quaternions, incidence, measure and intersections are in geometry.hpp.
//
//   point  (p; m)   ↔  m O + ε p     (the point p/m; a direction when m = 0)   Goldman §1.3.1
//   vector v        ↔  ε v           (a vec3<T>)                               Goldman §1.3.1
//   plane  (N; d)   ↔  N + ε d O     ({x : N·x + d = 0})                       Goldman §1.3.2
//   line   (v, m)   ↔  v + ε m       (Plücker: m = p × v for p on the line)    Goldman §1.3.3
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "vec3.hpp"

namespace dualq {

/// A mass-point in homogeneous form (p; m): the point p/m when m ≠ 0, the direction p (a
/// point at infinity) when m = 0. `point<T>{{x, y, z}}` is the ordinary point (x, y, z).
/// The weighted position is kept as given, never divided by the mass.
template <class T>
struct point {
  vec3<T> weighted_position;  ///< m·p: the ε part of m O + ε p
  T mass = T(1);              ///< m: the O part of m O + ε p

  /// The ordinary point at `position` (mass 1).
  static constexpr point at(const vec3<T>& position) noexcept { return {position, T(1)}; }
  /// The point at infinity in `direction` (mass 0).
  static constexpr point at_infinity(const vec3<T>& direction) noexcept { return {direction, T(0)}; }
  /// The point `position` carrying mass m: homogeneous (m·position; m).
  static constexpr point with_mass(const vec3<T>& position, T m) noexcept { return {m * position, m}; }

  constexpr bool is_at_infinity() const noexcept { return mass == T(0); }
};

/// The plane {x : normal · x + offset = 0}. The normal points to the positive side; the
/// sign of (normal, offset) is the orientation (Goldman §1.3.2). `normal` need not be unit.
template <class T>
struct plane {
  vec3<T> normal;
  T offset;

  /// The plane through `through` with normal N: (N; −N·Q), the DQ N − ε(N·Q).
  static constexpr plane from_point_normal(const vec3<T>& through, const vec3<T>& normal) noexcept {
    return {normal, -dot(normal, through)};
  }
  /// εO: the plane at infinity (normal 0, offset 1).
  static constexpr plane at_infinity() noexcept { return {vec3<T>::zero(), T(1)}; }
};

/// A line in Plücker coordinates (direction v, moment m = p × v for any point p on it).
/// Valid iff v · m = 0 and (v, m) ≠ 0; v = 0 is a line at infinity (Goldman §1.3.3).
/// `direction` need not be unit; a unit line has |v| = 1.
template <class T>
struct line {
  vec3<T> direction;
  vec3<T> moment;

  /// The line through p with direction v: (v, p × v).
  static constexpr line from_point_direction(const vec3<T>& p, const vec3<T>& v) noexcept {
    return {v, cross(p, v)};
  }
  /// The line through p then q: (q − p, p × q).
  static constexpr line through(const vec3<T>& p, const vec3<T>& q) noexcept {
    return {q - p, cross(p, q)};
  }
};

template <class T> constexpr bool operator==(const point<T>& a, const point<T>& b) noexcept { return a.weighted_position == b.weighted_position && a.mass == b.mass; }
template <class T> constexpr bool operator!=(const point<T>& a, const point<T>& b) noexcept { return !(a == b); }
template <class T> constexpr bool operator==(const plane<T>& a, const plane<T>& b) noexcept { return a.normal == b.normal && a.offset == b.offset; }
template <class T> constexpr bool operator!=(const plane<T>& a, const plane<T>& b) noexcept { return !(a == b); }
template <class T> constexpr bool operator==(const line<T>& a, const line<T>& b) noexcept { return a.direction == b.direction && a.moment == b.moment; }
template <class T> constexpr bool operator!=(const line<T>& a, const line<T>& b) noexcept { return !(a == b); }

// ---- unit lines (Goldman, §1.3.3) --------------------------------------------------------
/// The unit line L/|v| = (v/|v|, m/|v|), with L̂² = −1, or empty when v = 0 (a line at
/// infinity cannot be normalized) or |v| is not finite.                          (Goldman §1.3.3)
template <class T>
std::optional<line<T>> try_unit_line(const line<T>& l) noexcept {
  // Divide by an exact power of two near |v| first, so that a subnormal or huge direction
  // still gives |v̂| = 1 to rounding; empty also when the moment m/|v| is not representable.
  const T components[3] = {l.direction.x, l.direction.y, l.direction.z};
  const T scale = detail::power_of_two_scale(components);
  if (!(scale > T(0)) || !(scale <= std::numeric_limits<T>::max())) return std::nullopt;
  const vec3<T> v = l.direction / scale, m = l.moment / scale;
  const T n = length(v);
  const line<T> result{v / n, m / n};
  if (!std::isfinite(result.moment.x) || !std::isfinite(result.moment.y) || !std::isfinite(result.moment.z))
    return std::nullopt;
  return result;
}
/// The unit line L/|v| = (v/|v|, m/|v|): same line, |v| = 1, L̂² = −1.         (Goldman §1.3.3)
/// Precondition: v ≠ 0 (asserted; yields the line unchanged if the handler returns).
template <class T>
line<T> unit_line(const line<T>& l) noexcept {
  const auto result = try_unit_line(l);
  DUALQ_ASSERT(result.has_value(), "unit_line: line at infinity (v = 0) cannot be normalized");
  return result ? *result : l;
}
}  // namespace dualq
