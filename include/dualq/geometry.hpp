// dualq/geometry.hpp — points, vectors, planes and lines in the space of dual quaternions
// (Goldman §1.3): embeddings, incidence, measure, intersections and duality.
//
//   point  (p; m)   ↔  m O + ε p          Goldman §1.3.1
//   vector v        ↔  ε v                Goldman §1.3.1
//   plane  (N; d)   ↔  N + ε d O          Goldman §1.3.2   ({x : N·x + d = 0})
//   line   (v, m)   ↔  v + ε m            Goldman §1.3.3   (m = p × v)
//
// Conventions used by every function below.
// * Homogeneous throughout. A point is the mass-point (p̃; w) with p̃ = weighted_position and
//   w = mass; it is never divided by its mass except by affine() and by the metric functions
//   (distance, dual_angle, closest_point_to_origin), which say so. Constructions (join,
//   intersect, dual_of) are polynomial in the coordinates: degenerate configurations come
//   out as a point at infinity (mass 0), a line at infinity (direction 0), the plane at
//   infinity (normal 0), or the all-zero element (no unique answer) — never as NaN
//   (Goldman Appendix A: "report it and do not divide").
// * Incidence predicates on(…, tolerance) compare a homogeneous residual with a tolerance
//   that is a Euclidean distance when the elements are finite, and a relative (angular)
//   tolerance when an element is at infinity. The default is default_tolerance<T>.
// * Checked twins try_xxx return std::optional: empty exactly on the degenerate inputs of
//   Appendix A. Where "degenerate" is a vanishing cross product (parallel, collinear,
//   coincident) it is judged relative to the size of the terms that cancel, with the
//   tolerance argument (default default_tolerance<T> = √ε of the type).
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "dual_quaternion.hpp"
#include "elements.hpp"

namespace dualq {

// ---- embeddings (Goldman §1.3) -----------------------------------------------------------------
/// The mass-point (p; m) as m O + ε p.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> embed(const point<T>& x) noexcept { return {{x.mass, T(0), T(0), T(0)}, quaternion<T>::pure(x.weighted_position)}; }
/// The vector v as ε v (a point at infinity: mass 0).
template <class T> [[nodiscard]] constexpr dual_quaternion<T> embed(const vec3<T>& v) noexcept { return {quaternion<T>::zero(), quaternion<T>::pure(v)}; }
/// The plane (N; d) as N + ε d O.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> embed(const plane<T>& p) noexcept { return {quaternion<T>::pure(p.normal), {p.offset, T(0), T(0), T(0)}}; }
/// The line (v, m) as v + ε m.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> embed(const line<T>& l) noexcept { return {quaternion<T>::pure(l.direction), quaternion<T>::pure(l.moment)}; }

/// m O + ε p ↦ the mass-point (p; m). Reads only the components a point has.
template <class T> [[nodiscard]] constexpr point<T> extract_point(const dual_quaternion<T>& q) noexcept { return {q.dual.vector(), q.real.w}; }
/// ε v ↦ v.
template <class T> [[nodiscard]] constexpr vec3<T> extract_vector(const dual_quaternion<T>& q) noexcept { return q.dual.vector(); }
/// N + ε d O ↦ the plane (N; d).
template <class T> [[nodiscard]] constexpr plane<T> extract_plane(const dual_quaternion<T>& q) noexcept { return {q.real.vector(), q.dual.w}; }
/// v + ε m ↦ the line (v, m).
template <class T> [[nodiscard]] constexpr line<T> extract_line(const dual_quaternion<T>& q) noexcept { return {q.real.vector(), q.dual.vector()}; }

// ---- duality (Goldman §1.3.4) ------------------------------------------------------------------
/// D(q0 + ε q1) = q1 + ε q0: a linear involution of R⁸ (not multiplicative). It swaps
/// points and planes and (v, m) ↔ (m, v) on lines, commutes with rotations about O, and
/// not with translations — the origin of perspective (Goldman §1.7.2).
template <class T> [[nodiscard]] constexpr dual_quaternion<T> dual_of(const dual_quaternion<T>& q) noexcept { return {q.dual, q.real}; }

/// D(m O + ε p) = p + ε m O: the mass-point (p; m) ↦ the plane p·x + m = 0, its polar plane
/// with respect to the imaginary sphere x·x = −1. The origin O ↦ the plane at infinity εO.
/// Equals extract_plane(dual_of(embed(x))).                                       (Goldman §1.3.4)
template <class T> [[nodiscard]] constexpr plane<T> dual_of(const point<T>& x) noexcept { return {x.weighted_position, x.mass}; }
/// D(N + ε d O) = d O + ε N: the plane (N; d) ↦ the mass-point (N; d), i.e. the point N/d
/// (the direction N at infinity when d = 0). Equals extract_point(dual_of(embed(p))).
/// D(Π)·D(P) = P·Π: incidence is preserved.                                       (Goldman §1.3.4)
template <class T> [[nodiscard]] constexpr point<T> dual_of(const plane<T>& p) noexcept { return {p.normal, p.offset}; }
/// D(v + ε m) = m + ε v: the line (v, m) ↦ the line (m, v). A line through O becomes a line
/// at infinity and back.                                                          (Goldman §1.3.4)
template <class T> [[nodiscard]] constexpr line<T> dual_of(const line<T>& l) noexcept { return {l.moment, l.direction}; }

// ---- points (Goldman §1.3.1) -------------------------------------------------------------------
/// The mass m of the mass-point m O + ε p: 0 for a point at infinity (a vector). (Goldman §1.3.1)
template <class T> [[nodiscard]] constexpr T mass(const point<T>& x) noexcept { return x.mass; }

/// The affine position p/m of the mass-point (p; m), or empty when |m| ≤ tolerance (default 0:
/// empty exactly for points at infinity) or when p/m is not finite (overflow).   (Goldman §1.3.1)
template <class T>
[[nodiscard]] std::optional<vec3<T>> try_affine(const point<T>& x, detail::non_deduced_t<T> tolerance = T(0)) noexcept {
  if (!(std::fabs(x.mass) > tolerance)) return std::nullopt;
  const vec3<T> position = x.weighted_position / x.mass;
  if (!detail::is_finite(position)) return std::nullopt;
  return position;
}
/// The affine position p/m of the mass-point (p; m). The only place a point is divided by its
/// mass; everything else stays homogeneous.                                       (Goldman §1.3.1)
/// Precondition: m ≠ 0 (asserted; if the handler returns, yields the direction p unchanged).
template <class T>
[[nodiscard]] vec3<T> affine(const point<T>& x) noexcept {
  DUALQ_ASSERT(x.mass != T(0), "affine(point): mass is zero (a point at infinity)");
  if (x.mass == T(0)) return x.weighted_position;
  return x.weighted_position / x.mass;
}

/// Euclidean distance |q/n − p/m| of two finite mass-points, or empty when a mass is 0.
/// For unit masses this is the length of the ε part of P* Q = O + ε(q − p). (Goldman §1.2.3, 1.3.1)
/// Empty also when the distance is not representable (or an input is not finite).
template <class T>
[[nodiscard]] std::optional<T> try_distance(const point<T>& a, const point<T>& b) noexcept {
  if (a.mass == T(0) || b.mass == T(0)) return std::nullopt;
  return detail::finite_or_empty<T>(a.mass == b.mass ? length(b.weighted_position - a.weighted_position) / std::fabs(a.mass)
                                                     : length(b.weighted_position / b.mass - a.weighted_position / a.mass));
}
/// Euclidean distance |q/n − p/m| of two mass-points; |q − p| for unit masses, the length of
/// the ε part of P* Q = O + ε(q − p).                                        (Goldman §1.2.3, 1.3.1)
/// Precondition: both masses ≠ 0 (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] T distance(const point<T>& a, const point<T>& b) noexcept {
  return detail::asserted_value(try_distance(a, b), T(0), "distance(point, point): a point is at infinity (mass 0)");
}

// ---- planes (Goldman §1.3.2) -------------------------------------------------------------------
/// Whether the mass-point X = (p; m) lies on the plane Π = (N; d). The incidence number is the
/// ε part of P·Π = (N·p + d m) ε (Goldman §1.2.3, 1.3.2); the test is
///   |N·p + d m| ≤ tolerance·|N|·|m|   for m ≠ 0 (the distance to the plane is ≤ tolerance),
///   |N·p|       ≤ tolerance·|N|·|p|   for m = 0 (the direction p is parallel to the plane
///                                      within the angle tolerance; every point at infinity
///                                      lies on the plane at infinity N = 0).
template <class T>
[[nodiscard]] bool on(const point<T>& x, const plane<T>& p, detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const T residual = std::fabs(dot(p.normal, x.weighted_position) + p.offset * x.mass);
  const T scale = x.mass != T(0) ? std::fabs(x.mass) : length(x.weighted_position);
  return residual <= tolerance * length(p.normal) * scale;
}

/// Signed distance from the mass-point (p; m) to the plane (N; d), positive on the side N
/// points to:  (N·p + d m)/(|N| m), the ε part of P·Π over |N| m, or empty when |N| = 0 (the
/// plane at infinity or no plane) or m = 0 (a point at infinity).                 (Goldman §1.3.2)
/// Computed on the unit plane (N̂; d̂) = (N; d)/|N| (try_normalize, rescaled), so a subnormal
/// or huge normal loses nothing: (N̂·p + d̂ m)/m.
template <class T>
[[nodiscard]] std::optional<T> try_distance(const point<T>& x, const plane<T>& p) noexcept {
  const auto unit = try_normalize(p);
  if (!unit || x.mass == T(0)) return std::nullopt;
  return detail::finite_or_empty<T>((dot(unit->normal, x.weighted_position) + unit->offset * x.mass) / x.mass);
}
/// Signed distance (N·p + d m)/(|N| m) from the mass-point (p; m) to the plane (N; d); for a
/// unit mass (N·p + d)/|N|, positive on the side the normal points to.            (Goldman §1.3.2)
/// Precondition: |N| ≠ 0 and m ≠ 0 (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] T distance(const point<T>& x, const plane<T>& p) noexcept {
  return detail::asserted_value(try_distance(x, p), T(0), "distance(point, plane): plane normal is zero or point is at infinity");
}
/// The same signed distance as distance(x, p), arguments in the other order.
template <class T> [[nodiscard]] std::optional<T> try_distance(const plane<T>& p, const point<T>& x) noexcept { return try_distance(x, p); }
/// The same signed distance as distance(x, p), arguments in the other order.
template <class T> [[nodiscard]] T distance(const plane<T>& p, const point<T>& x) noexcept { return distance(x, p); }

// The unchecked joins shared by join (which asserts on an exactly degenerate result) and
// try_join (which reports a nearly degenerate one).
namespace detail {
template <class T>
[[nodiscard]] constexpr plane<T> plane_through_points(const point<T>& a, const point<T>& b, const point<T>& c) noexcept {
  const vec3<T>& p = a.weighted_position;
  const vec3<T>& q = b.weighted_position;
  const vec3<T>& r = c.weighted_position;
  if (a.mass == b.mass && b.mass == c.mass) {
    const vec3<T> n = cross(q - p, r - p);
    return {a.mass * n, -dot(n, p)};
  }
  return {a.mass * cross(q, r) + b.mass * cross(r, p) + c.mass * cross(p, q), -dot(p, cross(q, r))};
}
template <class T>
[[nodiscard]] constexpr plane<T> plane_through_line_point(const line<T>& l, const point<T>& x) noexcept {
  return {x.mass * l.moment + cross(l.direction, x.weighted_position), -dot(l.moment, x.weighted_position)};
}
template <class T>
[[nodiscard]] constexpr line<T> line_through_points(const point<T>& a, const point<T>& b) noexcept {
  return {a.mass * b.weighted_position - b.mass * a.weighted_position, cross(a.weighted_position, b.weighted_position)};
}
}  // namespace detail

/// The plane through three mass-points, oriented by the right-hand rule p → q → r (Goldman §1.3.2).
/// For unit masses:  N = (q − p) × (r − p),  d = −N·p.
/// In general (masses w1, w2, w3), the homogeneous cofactor form of the same plane:
///   N = w1 (q × r) + w2 (r × p) + w3 (p × q),  d = −det[p q r]
/// (equal masses w use N = w (q − p) × (r − p), d = −((q − p) × (r − p))·p, the same value
/// computed without cancellation far from the origin). Never divides: collinear points give
/// N = 0 and d = 0 (no unique plane); three points at infinity give the plane at infinity.
/// Precondition: the points are not collinear (Goldman §1.3.2 "throw"): an exactly zero result is
/// asserted and returned as the homogeneous answer; try_join detects near-collinear points.
template <class T>
[[nodiscard]] constexpr plane<T> join(const point<T>& a, const point<T>& b, const point<T>& c) noexcept {
  const plane<T> result = detail::plane_through_points(a, b, c);
  DUALQ_ASSERT(!(result.normal == vec3<T>::zero() && result.offset == T(0)),
               "join(point, point, point): collinear points span no plane (use try_join)");
  return result;
}
/// The plane through three points (see join(a, b, c)), or empty when the points are collinear
/// (or two coincide): N and d vanish within `tolerance` times the size of the products that
/// cancel in them (the sine of the angle at the points, for equal masses).        (Goldman §1.3.2)
template <class T>
[[nodiscard]] std::optional<plane<T>> try_join(const point<T>& a, const point<T>& b, const point<T>& c,
                                               detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const plane<T> result = detail::plane_through_points(a, b, c);
  const vec3<T>& p = a.weighted_position;
  const vec3<T>& q = b.weighted_position;
  const vec3<T>& r = c.weighted_position;
  T normal_scale, offset_scale;
  if (a.mass == b.mass && b.mass == c.mass) {
    const T edges = length(q - p) * length(r - p);
    normal_scale = std::fabs(a.mass) * edges;
    offset_scale = edges * length(p);
  } else {
    normal_scale = std::fabs(a.mass) * length(q) * length(r) + std::fabs(b.mass) * length(r) * length(p) +
                   std::fabs(c.mass) * length(p) * length(q);
    offset_scale = length(p) * length(q) * length(r);
  }
  if (length(result.normal) <= tolerance * normal_scale && std::fabs(result.offset) <= tolerance * offset_scale)
    return std::nullopt;
  return result;
}

/// The plane through the line L = (v, m) and the mass-point (p; w):
///   N = w m + v × p,  d = −m·p                     (for w = 1: N = m + v × p, Goldman §1.3.2 / 1.3.3)
/// A point at infinity (w = 0) gives the plane through L parallel to the direction p. Never
/// divides: p on L gives N = 0, d = 0 (no unique plane). Precondition: p is not on L (an
/// exactly zero result is asserted and returned; try_join detects points near L).
template <class T>
[[nodiscard]] constexpr plane<T> join(const line<T>& l, const point<T>& x) noexcept {
  const plane<T> result = detail::plane_through_line_point(l, x);
  DUALQ_ASSERT(!(result.normal == vec3<T>::zero() && result.offset == T(0)),
               "join(line, point): the point lies on the line (use try_join)");
  return result;
}
/// The same plane as join(l, x), arguments in the other order.
template <class T> [[nodiscard]] constexpr plane<T> join(const point<T>& x, const line<T>& l) noexcept { return join(l, x); }
/// The plane through a line and a point (see join(l, x)), or empty when the point lies on the
/// line: N and d vanish within `tolerance` times the size of their terms.         (Goldman §1.3.2)
template <class T>
[[nodiscard]] std::optional<plane<T>> try_join(const line<T>& l, const point<T>& x,
                                               detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const plane<T> result = detail::plane_through_line_point(l, x);
  const T p = length(x.weighted_position);
  const T m = length(l.moment);
  if (length(result.normal) <= tolerance * (std::fabs(x.mass) * m + length(l.direction) * p) &&
      std::fabs(result.offset) <= tolerance * m * p)
    return std::nullopt;
  return result;
}
/// The same as try_join(l, x), arguments in the other order.
template <class T>
[[nodiscard]] std::optional<plane<T>> try_join(const point<T>& x, const line<T>& l,
                                               detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  return try_join(l, x, tolerance);
}

// ---- lines (Goldman §1.3.3) --------------------------------------------------------------------
/// The line through the mass-points (p; w1) then (q; w2), in Plücker coordinates:
///   v = w1 q − w2 p,  m = p × q                                  (unit masses: v = q − p)
/// It is D(intersect(D P, D Q)), the join by duality (Goldman §1.3.4). Two points at infinity give
/// their line at infinity (v = 0); coincident points give the all-zero (v, m), which is not a
/// line (Goldman Appendix A). Precondition: the points differ (an exactly zero result is asserted
/// and returned; try_join detects nearly coincident points).
template <class T>
[[nodiscard]] constexpr line<T> join(const point<T>& a, const point<T>& b) noexcept {
  const line<T> result = detail::line_through_points(a, b);
  DUALQ_ASSERT(!(result.direction == vec3<T>::zero() && result.moment == vec3<T>::zero()),
               "join(point, point): coincident points span no line (use try_join)");
  return result;
}
/// The line through two points (see join(a, b)), or empty when they coincide: v and m vanish
/// within `tolerance` times the size of their terms.                             (Goldman §1.3.3)
template <class T>
[[nodiscard]] std::optional<line<T>> try_join(const point<T>& a, const point<T>& b,
                                              detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const line<T> result = detail::line_through_points(a, b);
  const T p = length(a.weighted_position);
  const T q = length(b.weighted_position);
  if (length(result.direction) <= tolerance * (std::fabs(a.mass) * q + std::fabs(b.mass) * p) &&
      length(result.moment) <= tolerance * p * q)
    return std::nullopt;
  return result;
}

/// Whether the mass-point (p; w) lies on the line (v, m). Incidence is p × v − w m = 0 together
/// with p·m = 0 (implied by the first when w ≠ 0; Goldman §1.3.3: "p × v − m = 0"). The test is
///   |p × v − w m| ≤ tolerance·|w|·|v|    when w ≠ 0 and v ≠ 0 (distance to the line ≤ tolerance),
/// and otherwise, relative (angular) for elements at infinity,
///   |p × v − w m| ≤ tolerance·(|p||v| + |w||m|)  and  |p·m| ≤ tolerance·|p||m|.
template <class T>
[[nodiscard]] bool on(const point<T>& x, const line<T>& l, detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const vec3<T> residual = cross(x.weighted_position, l.direction) - x.mass * l.moment;
  const T v = length(l.direction);
  if (x.mass != T(0) && v > T(0)) return length(residual) <= tolerance * std::fabs(x.mass) * v;
  const T p = length(x.weighted_position);
  const T m = length(l.moment);
  return length(residual) <= tolerance * (p * v + std::fabs(x.mass) * m) &&
         std::fabs(dot(x.weighted_position, l.moment)) <= tolerance * p * m;
}

/// Whether the line L = (v, m) lies in the plane Π = (N; d): their meet intersect(L, Π) is the
/// all-zero point (Goldman §1.3.3). For a finite line and plane the test is
///   |N·v| ≤ tolerance·|N||v|                (parallel within the angle tolerance) and
///   |N·(v × m) + d |v|²| ≤ tolerance·|N||v|² (the point of L nearest O is within tolerance),
/// and otherwise (a line or plane at infinity), relative:
///   |N·v| ≤ tolerance·|N||v|  and  |N × m − d v| ≤ tolerance·(|N||m| + |d||v|).
template <class T>
[[nodiscard]] bool on(const line<T>& l, const plane<T>& p, detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const T n = length(p.normal);
  const T v = length(l.direction);
  if (!(std::fabs(dot(p.normal, l.direction)) <= tolerance * n * v)) return false;
  if (n > T(0) && v > T(0))
    return std::fabs(dot(p.normal, cross(l.direction, l.moment)) + p.offset * v * v) <= tolerance * n * v * v;
  const vec3<T> meet = cross(p.normal, l.moment) - p.offset * l.direction;
  return length(meet) <= tolerance * (n * length(l.moment) + std::fabs(p.offset) * v);
}

/// Distance from the mass-point (p; w) to the line (v, m):  |p × v − w m|/(|w||v|), i.e.
/// |p × v − m|/|v| for a unit mass, or empty when v = 0 (a line at infinity) or w = 0 (a point
/// at infinity).                                                                 (Goldman §1.3.3)
/// Computed on the unit line (v̂, m̂) = (v, m)/|v| (try_normalize, rescaled), so a subnormal
/// or huge direction loses nothing: |p × v̂ − w m̂|/|w|.
template <class T>
[[nodiscard]] std::optional<T> try_distance(const point<T>& x, const line<T>& l) noexcept {
  const auto unit = try_normalize(l);
  if (!unit || x.mass == T(0)) return std::nullopt;
  return detail::finite_or_empty<T>(length(cross(x.weighted_position, unit->direction) - x.mass * unit->moment) / std::fabs(x.mass));
}
/// Distance |p × v − w m|/(|w||v|) from the mass-point (p; w) to the line (v, m). (Goldman §1.3.3)
/// Precondition: v ≠ 0 and w ≠ 0 (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] T distance(const point<T>& x, const line<T>& l) noexcept {
  return detail::asserted_value(try_distance(x, l), T(0), "distance(point, line): line at infinity (v = 0) or point at infinity");
}
/// The same distance as distance(x, l), arguments in the other order.
template <class T> [[nodiscard]] std::optional<T> try_distance(const line<T>& l, const point<T>& x) noexcept { return try_distance(x, l); }
/// The same distance as distance(x, l), arguments in the other order.
template <class T> [[nodiscard]] T distance(const line<T>& l, const point<T>& x) noexcept { return distance(x, l); }

/// The point of the line (v, m) nearest the origin, v × m/|v|² (unit mass), or empty when
/// v = 0 (a line at infinity) or the point is not representable. Computed on the unit line
/// (try_normalize, rescaled) as v̂ × m̂, so |v|² never under- or overflows.         (Goldman §1.3.3)
template <class T>
[[nodiscard]] std::optional<point<T>> try_closest_point_to_origin(const line<T>& l) noexcept {
  const auto unit = try_normalize(l);
  if (!unit) return std::nullopt;
  const vec3<T> position = cross(unit->direction, unit->moment);
  if (!detail::is_finite(position)) return std::nullopt;
  return point<T>::at(position);
}
/// The point of the line (v, m) nearest the origin, v × m/|v|², with mass 1.   (Goldman §1.3.3)
/// Precondition: v ≠ 0 (asserted; if the handler returns, yields the homogeneous
/// (v × m; |v|²), the all-zero point for a line at infinity).
template <class T>
[[nodiscard]] point<T> closest_point_to_origin(const line<T>& l) noexcept {
  return detail::asserted_value(try_closest_point_to_origin(l), point<T>{cross(l.direction, l.moment), length_squared(l.direction)}, "closest_point_to_origin(line): line at infinity (v = 0)");
}


/// The reciprocal product v1·m2 + v2·m1 of two lines: the ε part of L1·L2 (Goldman §1.2.3). It
/// vanishes exactly when the lines are coplanar (meet or are parallel).          (Goldman §1.3.3)
template <class T>
[[nodiscard]] constexpr T reciprocal_product(const line<T>& a, const line<T>& b) noexcept {
  return dot(a.direction, b.moment) + dot(b.direction, a.moment);
}

namespace detail {
/// Whether two nonzero directions are parallel within `tolerance` on the sine of their angle.
template <class T>
[[nodiscard]] bool geometry_directions_parallel(const vec3<T>& a, const vec3<T>& b, T tolerance) noexcept {
  return length(cross(a, b)) <= tolerance * length(a) * length(b);
}
/// Distance between parallel lines: from the point of b nearest O to the line a. v ≠ 0 for both.
template <class T>
[[nodiscard]] T geometry_parallel_line_distance(const line<T>& a, const line<T>& b) noexcept {
  const vec3<T> c = cross(b.direction, b.moment) / length_squared(b.direction);
  return length(cross(c, a.direction) - a.moment) / length(a.direction);
}
}  // namespace detail

/// The dual angle θ̂ = θ + ε d of two lines (any |v| ≠ 0), or empty when a direction is zero
/// or the lines are parallel: |v1 × v2| ≤ tolerance·|v1||v2| (then θ̂ is not defined; use
/// distance(l1, l2)). For the unit lines,  L̂1·L̂2 = cos θ − d sin θ ε = cos(θ + ε d), with
///   θ = ∠(v1, v2) = atan2(|v1 × v2|, v1·v2) ∈ [0, π],
///   d = −(v1·m2 + v2·m1)/|v1 × v2|: the signed distance from L1 to L2 measured along
///       n = v1 × v2/|v1 × v2| (the foot on L2 minus the foot on L1, dotted with n).
/// (Goldman §1.3.3; near-parallel lines are cut off at the tolerance because d is ill-conditioned
/// there: its relative error is ε/sin θ.)
/// Computed on the unit lines (try_normalize, rescaled), so tiny or huge directions lose
/// nothing: θ = atan2(|v̂1 × v̂2|, v̂1·v̂2), d = −(v̂1·m̂2 + v̂2·m̂1)/|v̂1 × v̂2|.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_dual_angle(const line<T>& a, const line<T>& b,
                                                           detail::non_deduced_t<T> tolerance = default_tolerance<T>) noexcept {
  const auto ua = try_normalize(a), ub = try_normalize(b);
  if (!ua || !ub) return std::nullopt;
  const T sine = length(cross(ua->direction, ub->direction));
  if (!(sine > tolerance)) return std::nullopt;
  const dual_number<T> result{std::atan2(sine, dot(ua->direction, ub->direction)), -reciprocal_product(*ua, *ub) / sine};
  if (!std::isfinite(result.dual)) return std::nullopt;
  return result;
}
/// The dual angle θ̂ = θ + ε d of two lines: L̂1·L̂2 = cos(θ + ε d) = cos θ − d sin θ ε, with
/// θ = ∠(v1, v2) ∈ [0, π] and d = −(v1·m2 + v2·m1)/|v1 × v2| the signed distance from L1 to
/// L2 along v1 × v2 (see try_dual_angle).                                         (Goldman §1.3.3)
/// Precondition: v1, v2 ≠ 0 and the lines are not parallel, |v1 × v2| > default_tolerance·|v1||v2|
/// (asserted; if the handler returns, yields {θ, distance(l1, l2)} for parallel lines — θ = 0
/// or π, any d satisfies the dot relation there — and {0, 0} for a zero direction).
template <class T>
[[nodiscard]] dual_number<T> dual_angle(const line<T>& a, const line<T>& b) noexcept {
  const auto result = try_dual_angle(a, b);
  DUALQ_ASSERT(result.has_value(), "dual_angle: parallel lines or a line at infinity (v = 0)");
  if (result) return *result;
  if (!(length(a.direction) > T(0)) || !(length(b.direction) > T(0))) return {T(0), T(0)};
  return {std::atan2(length(cross(a.direction, b.direction)), dot(a.direction, b.direction)),
          detail::geometry_parallel_line_distance(a, b)};
}

/// Distance between two lines, or empty when a direction is zero (a line at infinity):
///   |v1·m2 + v2·m1|/|v1 × v2|                            for skew or meeting lines,
///   |c2 × v1 − m1|/|v1|, c2 = v2 × m2/|v2|²               for parallel lines,
/// the parallel branch taken when |v1 × v2| ≤ default_tolerance·|v1||v2| (the same cut as
/// dual_angle; there both formulas agree to O(√ε·size)). Computed on the unit lines
/// (try_normalize, rescaled), so tiny or huge directions lose nothing; empty also when a
/// unit line or the distance is not representable.                               (Goldman §1.3.3)
template <class T>
[[nodiscard]] std::optional<T> try_distance(const line<T>& a, const line<T>& b) noexcept {
  const auto ua = try_normalize(a), ub = try_normalize(b);
  if (!ua || !ub) return std::nullopt;
  return detail::finite_or_empty<T>(detail::geometry_directions_parallel(ua->direction, ub->direction, default_tolerance<T>)
                                        ? detail::geometry_parallel_line_distance(*ua, *ub)
                                        : std::fabs(reciprocal_product(*ua, *ub)) / length(cross(ua->direction, ub->direction)));
}
/// Distance between two lines: |v1·m2 + v2·m1|/|v1 × v2|, or for parallel lines the distance
/// from a point of L2 to L1 (see try_distance(line, line)).                      (Goldman §1.3.3)
/// Precondition: v1, v2 ≠ 0 (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] T distance(const line<T>& a, const line<T>& b) noexcept {
  return detail::asserted_value(try_distance(a, b), T(0), "distance(line, line): a line at infinity (v = 0)");
}

// ---- intersections: dual Plücker coordinates (Goldman §1.3.3) -----------------------------------
/// The line of intersection of two planes:
///   L = (Π1 Π̄2 − Π2 Π̄1)/2 = (N1 × N2) + ε (d1 N2 − d2 N1),
/// the vector part of Π1 Π̄2. Parallel planes give a line at infinity (v = 0, m ∥ N);
/// coincident planes give the all-zero (v, m).                                    (Goldman §1.3.3)
template <class T>
[[nodiscard]] constexpr line<T> intersect(const plane<T>& a, const plane<T>& b) noexcept {
  return {cross(a.normal, b.normal), a.offset * b.normal - b.offset * a.normal};
}

/// The meet of the line (v, m) and the plane (N; d), a mass-point:
///   (N·v) O + ε (N × m − d v).
/// Never divides: a line parallel to the plane gives mass 0 (the point at infinity in the
/// direction of the line, or the all-zero point when the line lies in the plane). (Goldman §1.3.3)
template <class T>
[[nodiscard]] constexpr point<T> intersect(const line<T>& l, const plane<T>& p) noexcept {
  return {cross(p.normal, l.moment) - p.offset * l.direction, dot(p.normal, l.direction)};
}
/// The same meet as intersect(l, p), arguments in the other order.
template <class T> [[nodiscard]] constexpr point<T> intersect(const plane<T>& p, const line<T>& l) noexcept { return intersect(l, p); }

/// The meet of three planes, a mass-point:
///   mass det[N1 N2 N3] = N1·(N2 × N3),  position −(d1 N2 × N3 + d2 N3 × N1 + d3 N1 × N2).
/// Never divides: planes not in general position give mass 0 (parallel normals: a point at
/// infinity along the common direction) or the all-zero point (a pencil through one line).
/// (Goldman §1.3.3)
template <class T>
[[nodiscard]] constexpr point<T> intersect(const plane<T>& a, const plane<T>& b, const plane<T>& c) noexcept {
  const vec3<T> bc = cross(b.normal, c.normal);
  const vec3<T> ca = cross(c.normal, a.normal);
  const vec3<T> ab = cross(a.normal, b.normal);
  return {-(a.offset * bc + b.offset * ca + c.offset * ab), dot(a.normal, bc)};
}

}  // namespace dualq
