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
  [[nodiscard]] static constexpr point at(const vec3<T>& position) noexcept { return {position, T(1)}; }
  /// The point at infinity in `direction` (mass 0).
  [[nodiscard]] static constexpr point at_infinity(const vec3<T>& direction) noexcept { return {direction, T(0)}; }
  /// The point `position` carrying mass m: homogeneous (m·position; m).
  [[nodiscard]] static constexpr point with_mass(const vec3<T>& position, T m) noexcept { return {m * position, m}; }

  [[nodiscard]] constexpr bool is_at_infinity() const noexcept { return mass == T(0); }
};

/// The plane {x : normal · x + offset = 0}. The normal points to the positive side; the
/// sign of (normal, offset) is the orientation (Goldman §1.3.2). `normal` need not be unit.
template <class T>
struct plane {
  vec3<T> normal;
  T offset;

  /// The plane through `through` with normal N: (N; −N·Q), the DQ N − ε(N·Q).
  [[nodiscard]] static constexpr plane from_point_normal(const vec3<T>& through, const vec3<T>& normal) noexcept {
    return {normal, -dot(normal, through)};
  }
  /// εO: the plane at infinity (normal 0, offset 1).
  [[nodiscard]] static constexpr plane at_infinity() noexcept { return {vec3<T>::zero(), T(1)}; }
};

/// A line in Plücker coordinates (direction v, moment m = p × v for any point p on it).
/// Valid iff v · m = 0 and (v, m) ≠ 0; v = 0 is a line at infinity (Goldman §1.3.3).
/// `direction` need not be unit; a unit line has |v| = 1.
template <class T>
struct line {
  vec3<T> direction;
  vec3<T> moment;

  /// The line through p with direction v: (v, p × v).
  [[nodiscard]] static constexpr line from_point_direction(const vec3<T>& p, const vec3<T>& v) noexcept {
    return {v, cross(p, v)};
  }
  /// The line through p then q: (q − p, p × q).
  [[nodiscard]] static constexpr line through(const vec3<T>& p, const vec3<T>& q) noexcept {
    return {q - p, cross(p, q)};
  }
};

template <class T> [[nodiscard]] constexpr bool operator==(const point<T>& a, const point<T>& b) noexcept { return a.weighted_position == b.weighted_position && a.mass == b.mass; }
template <class T> [[nodiscard]] constexpr bool operator!=(const point<T>& a, const point<T>& b) noexcept { return !(a == b); }
template <class T> [[nodiscard]] constexpr bool operator==(const plane<T>& a, const plane<T>& b) noexcept { return a.normal == b.normal && a.offset == b.offset; }
template <class T> [[nodiscard]] constexpr bool operator!=(const plane<T>& a, const plane<T>& b) noexcept { return !(a == b); }
template <class T> [[nodiscard]] constexpr bool operator==(const line<T>& a, const line<T>& b) noexcept { return a.direction == b.direction && a.moment == b.moment; }
template <class T> [[nodiscard]] constexpr bool operator!=(const line<T>& a, const line<T>& b) noexcept { return !(a == b); }

// ---- unit lines and planes (Goldman §1.3.2, 1.3.3) ------------------------------------------

namespace detail {
/// Element{v/|v|, c/|v|}, the division shared by unit lines (c = m) and unit planes (c = d), in two
/// exact steps: v and c divided by the power of two 2ᵏ ≤ max|vᵢ| < 2ᵏ⁺¹ first, so that a
/// subnormal or huge v still gives |v̂| = 1 to rounding, then by |v/2ᵏ|. Empty when v = 0, v
/// is not finite, or c/|v| is not finite (not representable, or c not finite).
template <class Element, class T, class C>
[[nodiscard]] std::optional<Element> divided_by_length(const vec3<T>& v, const C& c) noexcept {
  const T components[3] = {v.x, v.y, v.z};
  const T scale = power_of_two_scale(components);
  if (!is_usable_scale(scale)) return std::nullopt;
  const vec3<T> unit_sized = v / scale;
  const T n = length(unit_sized);
  const C companion = (c / scale) / n;
  if (!is_finite(companion)) return std::nullopt;
  return Element{unit_sized / n, companion};
}
}  // namespace detail

/// The unit line L/|v| = (v/|v|, m/|v|), the same line with |v| = 1 and L̂² = −1, or empty
/// when v = 0 (a line at infinity cannot be normalized), the line is not finite, or m/|v| is
/// not representable. Exact to rounding for subnormal and huge directions. (Goldman §1.3.3)
template <class T>
[[nodiscard]] std::optional<line<T>> try_normalize(const line<T>& l) noexcept {
  return detail::divided_by_length<line<T>>(l.direction, l.moment);
}
/// The unit line L/|v| (see try_normalize). Precondition: v ≠ 0 and a finite line
/// (asserted; yields the line unchanged if the handler returns).                (Goldman §1.3.3)
template <class T>
[[nodiscard]] line<T> normalize(const line<T>& l) noexcept {
  return detail::asserted_value(try_normalize(l), l, "normalize(line): line at infinity (v = 0) cannot be normalized");
}

/// The plane with a unit normal, (N; d)/|N| — the same plane, oriented the same way, so that
/// (N·p + d) is the signed distance (Goldman §1.3.2) and reflections may use it (Goldman §1.4.6:
/// "normalize Π first"). Rescaled by a power of two first, so a subnormal or huge normal
/// still gives |N̂| = 1 to rounding. Empty when N = 0 (e.g. the plane at infinity εO), when
/// an input is not finite, or when d/|N| is not representable.
template <class T>
[[nodiscard]] std::optional<plane<T>> try_normalize(const plane<T>& p) noexcept {
  return detail::divided_by_length<plane<T>>(p.normal, p.offset);
}
/// The plane with a unit normal (see try_normalize). Precondition: N ≠ 0 and finite input
/// (asserted; yields the plane unchanged if the handler returns).
template <class T>
[[nodiscard]] plane<T> normalize(const plane<T>& p) noexcept {
  return detail::asserted_value(try_normalize(p), p, "normalize(plane): zero or non-finite normal");
}
}  // namespace dualq
