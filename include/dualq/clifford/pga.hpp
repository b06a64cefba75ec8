// dualq/clifford/pga.hpp — typed elements of the plane model Cl(3,0,1) (Goldman Part II ch. 2–3)
// with the basis names of PGA libraries (klein's e31(), e032(), …) and products whose result
// types follow the grades:
//
//   plane      a e1 + b e2 + c e3 + d e0            (the plane a x + b y + c z + d = 0)
//   line       a e01 + b e02 + c e03 + d e23 + e e31 + f e12   (direction (d,e,f), moment (a,b,c))
//   point      x e032 + y e013 + z e021 + w e123    (the mass-point (x, y, z; w))
//   direction  x e032 + y e013 + z e021             (a point with w = 0)
//   motor      s + b1 e23 + b2 e31 + b3 e12 + t1 e01 + t2 e02 + t3 e03 + p e0123  (φ of a dual quaternion)
//   rotor, translator   motors built from an angle and axis, or a translation vector
//
//   ^ meet     plane ^ plane → line,  line ^ plane → point,  plane ^ point → T (e0123)
//   & join     point & point → line,  point & line → plane
//   | inner    plane | plane → T,  plane | line → plane,  point | plane → line, …
//   * product  plane * plane, line * line, point * point, plane * point, motor * motor → motor
//   / division x / y = x * inverse(y) → motor;   ~ reverse;   ! the duality D (Goldman Part II §2.4)
//   m(x)       the sandwich m x m̃ on planes, lines, points, directions, and arrays of them
//
// One formula in one place: these are views over dualq's element types (plane<T>, line<T>,
// point<T>) and plane_model::motor_value<T>, whose fields are exactly the plane-model
// coefficients. Meets and joins are geometry.hpp's (dualq::intersect, dualq::join), sandwiches
// motion.hpp's (through plane_model::transform), the motor product plane_model.hpp's; the other products go through the multivector engine; inverse, normalize,
// exp, log and sqrt of lines and motors go through the isomorphism φ to the dual-quaternion
// functions (Goldman Part II §2.1), where they are exact: φ is an algebra isomorphism of the even
// subalgebra, and a line is the even element λ(v + ε m) = −φ(v + ε m).
//
// Composition reads right to left as the book writes it: (b * a)(x) applies a first, then b.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>

#include "../config.hpp"
#include "../dual_quaternion.hpp"
#include "../elements.hpp"
#include "../geometry.hpp"
#include "../interpolation.hpp"
#include "../matrix.hpp"
#include "../motion.hpp"
#include "../vec3.hpp"
#include "algebra.hpp"
#include "plane_model.hpp"

namespace dualq::plane_model::typed {

// =========================================================================================
// The element types
// =========================================================================================

/// The plane a x + b y + c z + d = 0 as the vector a e1 + b e2 + c e3 + d e0 (Goldman Part II §2.2).
template <class T>
struct plane {
  using scalar_type = T;
  dualq::plane<T> value{vec3<T>::zero(), T(0)};  ///< (N; d) = ((e1, e2, e3); e0)

  constexpr plane() noexcept = default;
  /// a e1 + b e2 + c e3 + d e0 (klein's argument order).
  constexpr plane(T a, T b, T c, T d) noexcept : value{{a, b, c}, d} {}
  explicit constexpr plane(const dualq::plane<T>& p) noexcept : value(p) {}

  [[nodiscard]] constexpr T e0() const noexcept { return value.offset; }
  [[nodiscard]] constexpr T e1() const noexcept { return value.normal.x; }
  [[nodiscard]] constexpr T e2() const noexcept { return value.normal.y; }
  [[nodiscard]] constexpr T e3() const noexcept { return value.normal.z; }
  [[nodiscard]] constexpr T x() const noexcept { return e1(); }
  [[nodiscard]] constexpr T y() const noexcept { return e2(); }
  [[nodiscard]] constexpr T z() const noexcept { return e3(); }
  [[nodiscard]] constexpr T d() const noexcept { return e0(); }

  [[nodiscard]] constexpr multivector<T> to_multivector() const noexcept { return plane_model::embed(value); }
  /// The grade-1 part of X.
  [[nodiscard]] static constexpr plane from_multivector(const multivector<T>& x) noexcept { return plane(extract_plane(x)); }
};

/// The line with direction (d, e, f) and moment (a, b, c) (Plücker, moment = p × direction):
/// a e01 + b e02 + c e03 + d e23 + e e31 + f e12 (Goldman Part II §2.3).
template <class T>
struct line {
  using scalar_type = T;
  dualq::line<T> value{vec3<T>::zero(), vec3<T>::zero()};  ///< (v, m) = ((e23, e31, e12), (e01, e02, e03))

  constexpr line() noexcept = default;
  /// a e01 + b e02 + c e03 + d e23 + e e31 + f e12 (klein's argument order).
  constexpr line(T a, T b, T c, T d, T e, T f) noexcept : value{{d, e, f}, {a, b, c}} {}
  explicit constexpr line(const dualq::line<T>& l) noexcept : value(l) {}

  [[nodiscard]] constexpr T e01() const noexcept { return value.moment.x; }
  [[nodiscard]] constexpr T e02() const noexcept { return value.moment.y; }
  [[nodiscard]] constexpr T e03() const noexcept { return value.moment.z; }
  [[nodiscard]] constexpr T e23() const noexcept { return value.direction.x; }
  [[nodiscard]] constexpr T e31() const noexcept { return value.direction.y; }
  [[nodiscard]] constexpr T e12() const noexcept { return value.direction.z; }
  [[nodiscard]] constexpr T e13() const noexcept { return -value.direction.y; }  ///< storage-order name: e13 = −e31

  [[nodiscard]] constexpr multivector<T> to_multivector() const noexcept { return plane_model::embed(value); }
  /// The grade-2 part of X.
  [[nodiscard]] static constexpr line from_multivector(const multivector<T>& x) noexcept { return line(extract_line(x)); }
};

/// The mass-point (x, y, z; w) as x e032 + y e013 + z e021 + w e123 (Goldman Part II §2.2): the point
/// (x, y, z)/w, a direction when w = 0. Never divided by w (normalize does that).
template <class T>
struct point {
  using scalar_type = T;
  dualq::point<T> value{vec3<T>::zero(), T(1)};  ///< ((e032, e013, e021); e123)

  constexpr point() noexcept = default;
  /// The point (x, y, z) with e123 = 1 (klein's constructor).
  constexpr point(T x, T y, T z) noexcept : value{{x, y, z}, T(1)} {}
  explicit constexpr point(const dualq::point<T>& p) noexcept : value(p) {}
  /// The point p with e123 = 1.
  explicit constexpr point(const vec3<T>& p) noexcept : value{p, T(1)} {}

  [[nodiscard]] constexpr T e032() const noexcept { return value.weighted_position.x; }
  [[nodiscard]] constexpr T e013() const noexcept { return value.weighted_position.y; }
  [[nodiscard]] constexpr T e021() const noexcept { return value.weighted_position.z; }
  [[nodiscard]] constexpr T e123() const noexcept { return value.mass; }
  [[nodiscard]] constexpr T e023() const noexcept { return -e032(); }  ///< storage-order names: e023 = −e032,
  [[nodiscard]] constexpr T e012() const noexcept { return -e021(); }  ///< e012 = −e021
  [[nodiscard]] constexpr T x() const noexcept { return e032(); }
  [[nodiscard]] constexpr T y() const noexcept { return e013(); }
  [[nodiscard]] constexpr T z() const noexcept { return e021(); }
  [[nodiscard]] constexpr T w() const noexcept { return e123(); }

  [[nodiscard]] constexpr multivector<T> to_multivector() const noexcept { return plane_model::embed(value); }
  /// The grade-3 part of X.
  [[nodiscard]] static constexpr point from_multivector(const multivector<T>& x) noexcept { return point(extract_point(x)); }
};

/// The direction (point at infinity) x e032 + y e013 + z e021 (Goldman Part II §2.2): a point with w = 0.
template <class T>
struct direction : point<T> {
  constexpr direction() noexcept : point<T>(dualq::point<T>{vec3<T>::zero(), T(0)}) {}
  constexpr direction(T x, T y, T z) noexcept : point<T>(dualq::point<T>{{x, y, z}, T(0)}) {}
  explicit constexpr direction(const vec3<T>& v) noexcept : point<T>(dualq::point<T>{v, T(0)}) {}
  /// The grade-3 part of X without its e123 coefficient.
  [[nodiscard]] static constexpr direction from_multivector(const multivector<T>& x) noexcept { return direction(extract_vector(x)); }
};

/// An even element s + b1 e23 + b2 e31 + b3 e12 + t1 e01 + t2 e02 + t3 e03 + p e0123: the
/// motor φ(q̂) of a rigid motion when q̂ is unit (Goldman Part II §2.1, 3). Default: the identity.
template <class T>
struct motor {
  using scalar_type = T;
  motor_value<T> value{};

  constexpr motor() noexcept = default;
  /// a + b e23 + c e31 + d e12 + e e01 + f e02 + g e03 + h e0123 (klein's argument order).
  constexpr motor(T a, T b, T c, T d, T e, T f, T g, T h) noexcept : value{a, {b, c, d}, {e, f, g}, h} {}
  explicit constexpr motor(const motor_value<T>& m) noexcept : value(m) {}
  /// The screw motor: rotation by `angle` about `axis` (right-hand rule about its direction)
  /// and translation by `distance` along its unit direction, plane_model::motor(angle,
  /// distance, axis) = φ(cos(θ̂/2) + sin(θ̂/2) L̂) (Goldman Part II §3, 1.4.3). klein's motor(θ, d, l)
  /// gives the same motor. Precondition: axis direction ≠ 0 (asserted; the identity).
  motor(T angle, T distance, const line<T>& axis) noexcept
      : value(motor_value<T>::from_multivector(plane_model::motor(angle, distance, axis.value))) {}

  [[nodiscard]] constexpr T scalar() const noexcept { return value.scalar; }
  [[nodiscard]] constexpr T e23() const noexcept { return value.bivector.x; }
  [[nodiscard]] constexpr T e31() const noexcept { return value.bivector.y; }
  [[nodiscard]] constexpr T e12() const noexcept { return value.bivector.z; }
  [[nodiscard]] constexpr T e01() const noexcept { return value.ideal.x; }
  [[nodiscard]] constexpr T e02() const noexcept { return value.ideal.y; }
  [[nodiscard]] constexpr T e03() const noexcept { return value.ideal.z; }
  [[nodiscard]] constexpr T e0123() const noexcept { return value.pseudoscalar; }

  /// φ(q̂) (Goldman Part II §2.1).
  [[nodiscard]] static constexpr motor from_dual_quaternion(const dual_quaternion<T>& q) noexcept { return motor(motor_value<T>::from_dual_quaternion(q)); }
  /// φ⁻¹ (Goldman Part II §2.1).
  [[nodiscard]] constexpr dual_quaternion<T> to_dual_quaternion() const noexcept { return value.to_dual_quaternion(); }
  [[nodiscard]] constexpr multivector<T> to_multivector() const noexcept { return value.to_multivector(); }
  /// The even part of X.
  [[nodiscard]] static constexpr motor from_multivector(const multivector<T>& x) noexcept { return motor(motor_value<T>::from_multivector(x)); }

  /// m x m̃ (Goldman Part II §3), any even m, unit or not (as klein): planes, points and
  /// directions by the closed forms of motion.hpp (plane_model::transform); lines by motion.hpp's
  /// dualq::transform_by_sandwich(φ⁻¹(m), L) = q̂ L q̂*, since dualq::transform of lines asks
  /// for a unit q̂ (a non-unit m does not give a Plücker line).
  [[nodiscard]] constexpr plane<T> operator()(const plane<T>& x) const noexcept { return plane<T>(plane_model::transform(value, x.value)); }
  [[nodiscard]] constexpr line<T> operator()(const line<T>& x) const noexcept {
    return line<T>(dualq::transform_by_sandwich(to_dual_quaternion(), x.value));
  }
  [[nodiscard]] constexpr point<T> operator()(const point<T>& x) const noexcept { return point<T>(plane_model::transform(value, x.value)); }
  [[nodiscard]] constexpr direction<T> operator()(const direction<T>& x) const noexcept {
    return direction<T>(plane_model::transform(value, x.value.weighted_position));
  }
  /// out[i] = m(in[i]) for i < count (klein's variadic call). Points and directions share
  /// the kernel of dualq::transform on ranges (motion.hpp): φ⁻¹(m) converted once to the 3x3
  /// matrix of p ↦ q0 p q0* with t = 2 vec(q1 q0*) and |q0|² — equal to the single call up
  /// to rounding, for any even m. `out` may equal `in`; other overlaps are not allowed.
  void operator()(const point<T>* in, point<T>* out, std::size_t count) const noexcept {
    const dualq::detail::batch_motion<T, dualq::point<T>> kernel(to_dual_quaternion());
    for (std::size_t i = 0; i < count; ++i) out[i] = point<T>(kernel(in[i].value));
  }
  void operator()(const direction<T>* in, direction<T>* out, std::size_t count) const noexcept {
    const dualq::detail::batch_motion<T, vec3<T>> kernel(to_dual_quaternion());
    for (std::size_t i = 0; i < count; ++i) out[i] = direction<T>(kernel(in[i].value.weighted_position));
  }
  void operator()(const plane<T>* in, plane<T>* out, std::size_t count) const noexcept {
    for (std::size_t i = 0; i < count; ++i) out[i] = (*this)(in[i]);
  }
  void operator()(const line<T>* in, line<T>* out, std::size_t count) const noexcept {
    for (std::size_t i = 0; i < count; ++i) out[i] = (*this)(in[i]);
  }
};

/// The rotor by `angle` about an axis through the origin, plane_model::rotor(angle, axis) =
/// φ(cos(θ/2) + sin(θ/2) u): counter-clockwise (right-hand rule) for a positive angle.
/// klein's rotor(θ, x, y, z) is cos(θ/2) + sin(θ/2)(x e23 + y e31 + z e12)/|(x,y,z)|, which is
/// rotor(−θ, {x, y, z}) here. Precondition: axis ≠ 0 (asserted; the identity).
template <class T>
struct rotor : motor<T> {
  constexpr rotor() noexcept = default;
  rotor(T angle, const vec3<T>& axis) noexcept : motor<T>(motor<T>::from_multivector(plane_model::rotor(angle, axis))) {}
  rotor(T angle, T x, T y, T z) noexcept : rotor(angle, vec3<T>{x, y, z}) {}
};

/// The translator by t, plane_model::translator(t) = φ(O + ε t/2) = 1 − ½(t1 e01 + t2 e02 + t3 e03).
/// translator(δ, x, y, z) translates by δ along (x, y, z)/|(x, y, z)|, as klein's does
/// (precondition: (x, y, z) ≠ 0, asserted; the identity).
template <class T>
struct translator : motor<T> {
  constexpr translator() noexcept = default;
  explicit constexpr translator(const vec3<T>& t) noexcept : motor<T>(motor<T>::from_dual_quaternion(dual_quaternion<T>::translation(t))) {}
  translator(T delta, T x, T y, T z) noexcept : translator(delta * dualq::normalize(vec3<T>{x, y, z})) {}
};

// =========================================================================================
// Linear operations and the involutions
// =========================================================================================
namespace detail {
template <class X> struct is_element : std::false_type {};
template <class T> struct is_element<plane<T>> : std::true_type {};
template <class T> struct is_element<line<T>> : std::true_type {};
template <class T> struct is_element<point<T>> : std::true_type {};
template <class T> struct is_element<direction<T>> : std::true_type {};
template <class T> struct is_element<motor<T>> : std::true_type {};
template <class X> using enable_element = std::enable_if_t<is_element<X>::value>;
template <class X> using scalar_of = typename X::scalar_type;
/// x when every coefficient is finite, else empty: a try_ result is never engaged with NaN.
template <class X>
[[nodiscard]] std::optional<X> if_finite(const X& x) noexcept {
  for (const auto c : x.to_multivector().coefficients)
    if (!std::isfinite(c)) return std::nullopt;
  return x;
}
/// The dual quaternion of a motor (φ⁻¹) or of a line (λ⁻¹), and back (Goldman Part II §2.1, 2.3).
template <class T> [[nodiscard]] dual_quaternion<T> to_dq(const motor<T>& m) noexcept { return m.to_dual_quaternion(); }
template <class T> [[nodiscard]] dual_quaternion<T> to_dq(const line<T>& l) noexcept { return line_to_dual_quaternion(l.to_multivector()); }
template <class T> void from_dq(const dual_quaternion<T>& q, motor<T>& out) noexcept { out = motor<T>::from_dual_quaternion(q); }
template <class T> void from_dq(const dual_quaternion<T>& q, line<T>& out) noexcept { out = line<T>::from_multivector(line_from_dual_quaternion(q)); }
/// f applied through the isomorphism: the element of f(φ⁻¹ x) (resp. λ⁻¹ for lines), empty when
/// f is or the result is not finite. Result is the element type of x unless given.
template <class R, class X, class F>
[[nodiscard]] std::optional<R> through_dual_quaternion(const X& x, F f) noexcept {
  const auto q = f(to_dq(x));
  if (!q) return std::nullopt;
  R r;
  from_dq(*q, r);
  return if_finite(r);
}
}  // namespace detail

template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator+(const X& a, const X& b) noexcept { return X::from_multivector(a.to_multivector() + b.to_multivector()); }
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator-(const X& a, const X& b) noexcept { return X::from_multivector(a.to_multivector() - b.to_multivector()); }
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator-(const X& a) noexcept { return X::from_multivector(-a.to_multivector()); }
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator*(dualq::detail::non_deduced_t<detail::scalar_of<X>> s, const X& a) noexcept { return X::from_multivector(s * a.to_multivector()); }
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator*(const X& a, dualq::detail::non_deduced_t<detail::scalar_of<X>> s) noexcept { return s * a; }
/// Division by a real. Precondition: s ≠ 0.
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator/(const X& a, dualq::detail::non_deduced_t<detail::scalar_of<X>> s) noexcept {
  return (detail::scalar_of<X>(1) / s) * a;
}
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr bool operator==(const X& a, const X& b) noexcept { return a.to_multivector() == b.to_multivector(); }
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr bool operator!=(const X& a, const X& b) noexcept { return !(a == b); }

// Motors again, so that rotors and translators (derived from motor) combine too: these are
// more specialized than the generic forms above and take part in derived-to-base deduction.
template <class T> [[nodiscard]] constexpr motor<T> operator+(const motor<T>& a, const motor<T>& b) noexcept { return motor<T>::from_multivector(a.to_multivector() + b.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator-(const motor<T>& a, const motor<T>& b) noexcept { return motor<T>::from_multivector(a.to_multivector() - b.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator-(const motor<T>& a) noexcept { return motor<T>::from_multivector(-a.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator*(dualq::detail::non_deduced_t<T> s, const motor<T>& a) noexcept { return motor<T>::from_multivector(s * a.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator*(const motor<T>& a, dualq::detail::non_deduced_t<T> s) noexcept { return s * a; }
template <class T> [[nodiscard]] constexpr bool operator==(const motor<T>& a, const motor<T>& b) noexcept { return a.value == b.value; }
template <class T> [[nodiscard]] constexpr bool operator!=(const motor<T>& a, const motor<T>& b) noexcept { return !(a == b); }
template <class T> [[nodiscard]] constexpr motor<T> operator~(const motor<T>& a) noexcept { return motor<T>(reverse(a.value)); }

/// The reverse X̃ (grade k times (−1)^{k(k−1)/2}): planes unchanged, lines and points
/// negated, motors φ(q̂*) (Goldman Part II §2.1).
template <class X, class = detail::enable_element<X>>
[[nodiscard]] constexpr X operator~(const X& a) noexcept { return X::from_multivector(clifford::reverse(a.to_multivector())); }

/// The duality D of Goldman Part II §2.4 (e0 ↔ e123, e1 ↔ e032, e2 ↔ e013, e3 ↔ e021, e01 ↔ e23,
/// e02 ↔ e31, e03 ↔ e12): the plane (N; d) ↔ the mass-point (N; d), the line (v, m) ↔ (m, v).
template <class T> [[nodiscard]] constexpr point<T> operator!(const plane<T>& a) noexcept { return point<T>::from_multivector(clifford::dual(a.to_multivector())); }
template <class T> [[nodiscard]] constexpr plane<T> operator!(const point<T>& a) noexcept { return plane<T>::from_multivector(clifford::dual(a.to_multivector())); }
template <class T> [[nodiscard]] constexpr line<T> operator!(const line<T>& a) noexcept { return line<T>::from_multivector(clifford::dual(a.to_multivector())); }

// =========================================================================================
// Products with grade-following result types (Goldman Part II §2.2–2.4)
// =========================================================================================

/// Meet a ∧ b of two planes: the line (N1 × N2, d1 N2 − d2 N1) (Goldman Part II §2.3).
template <class T> [[nodiscard]] constexpr line<T> operator^(const plane<T>& a, const plane<T>& b) noexcept { return line<T>(dualq::intersect(a.value, b.value)); }
/// Meet of a line and a plane: their point (N·v mass, N × m − d v) (Goldman Part II §2.3); L ∧ a = a ∧ L.
template <class T> [[nodiscard]] constexpr point<T> operator^(const line<T>& l, const plane<T>& a) noexcept { return point<T>(dualq::intersect(l.value, a.value)); }
template <class T> [[nodiscard]] constexpr point<T> operator^(const plane<T>& a, const line<T>& l) noexcept { return l ^ a; }
/// a ∧ P = (N·p + d m) e0123: the e0123 coefficient (Goldman Part II §2.2); P ∧ a = −a ∧ P.
template <class T> [[nodiscard]] constexpr T operator^(const plane<T>& a, const point<T>& p) noexcept { return plane_model::incidence(a.to_multivector(), p.to_multivector()); }
template <class T> [[nodiscard]] constexpr T operator^(const point<T>& p, const plane<T>& a) noexcept { return -(a ^ p); }
/// L1 ∧ L2 = (v1·m2 + v2·m1) e0123: the e0123 coefficient (Goldman Part II §2.3).
template <class T> [[nodiscard]] constexpr T operator^(const line<T>& a, const line<T>& b) noexcept { return plane_model::reciprocal_product(a.to_multivector(), b.to_multivector()); }

/// Join P ∨ Q of two mass-points: the line (m1 q − m2 p, p × q), p → q for unit masses (Goldman Part II §2.4).
template <class T> [[nodiscard]] constexpr line<T> operator&(const point<T>& p, const point<T>& q) noexcept { return line<T>(dualq::detail::line_through_points(p.value, q.value)); }
/// Join of a point and a line: their plane with klein's orientation, klein's !(!P ^ !L) =
/// D(D(P) ∧ D(L)) (Goldman Part II §2.4) = −dualq::join(P, L): klein orients the plane opposite
/// to the right-hand rule of dualq::join and plane_model::join (N = m + v × p, Goldman §1.3.2;
/// docs/pga.md). P ∨ L = L ∨ P.
template <class T> [[nodiscard]] constexpr plane<T> operator&(const point<T>& p, const line<T>& l) noexcept {
  return -plane<T>(dualq::detail::plane_through_line_point(l.value, p.value));
}
template <class T> [[nodiscard]] constexpr plane<T> operator&(const line<T>& l, const point<T>& p) noexcept { return p & l; }

/// The symmetric inner product (the engine's |, Goldman Part II ch. 1), by grades.
template <class T> [[nodiscard]] constexpr T operator|(const plane<T>& a, const plane<T>& b) noexcept { return (a.to_multivector() | b.to_multivector())[blade::scalar]; }
template <class T> [[nodiscard]] constexpr T operator|(const line<T>& a, const line<T>& b) noexcept { return (a.to_multivector() | b.to_multivector())[blade::scalar]; }
template <class T> [[nodiscard]] constexpr T operator|(const point<T>& a, const point<T>& b) noexcept { return (a.to_multivector() | b.to_multivector())[blade::scalar]; }
template <class T> [[nodiscard]] constexpr plane<T> operator|(const plane<T>& a, const line<T>& l) noexcept { return plane<T>::from_multivector(a.to_multivector() | l.to_multivector()); }
template <class T> [[nodiscard]] constexpr plane<T> operator|(const line<T>& l, const plane<T>& a) noexcept { return plane<T>::from_multivector(l.to_multivector() | a.to_multivector()); }
template <class T> [[nodiscard]] constexpr line<T> operator|(const plane<T>& a, const point<T>& p) noexcept { return line<T>::from_multivector(a.to_multivector() | p.to_multivector()); }
template <class T> [[nodiscard]] constexpr line<T> operator|(const point<T>& p, const plane<T>& a) noexcept { return line<T>::from_multivector(p.to_multivector() | a.to_multivector()); }
template <class T> [[nodiscard]] constexpr plane<T> operator|(const line<T>& l, const point<T>& p) noexcept { return plane<T>::from_multivector(l.to_multivector() | p.to_multivector()); }
template <class T> [[nodiscard]] constexpr plane<T> operator|(const point<T>& p, const line<T>& l) noexcept { return plane<T>::from_multivector(p.to_multivector() | l.to_multivector()); }

/// The geometric product of two planes, lines or points: an even element (Goldman Part II §3; two
/// unit planes give the motor "reflect in b, then in a" up to sign: b a acts by sandwich).
template <class T> [[nodiscard]] constexpr motor<T> operator*(const plane<T>& a, const plane<T>& b) noexcept { return motor<T>::from_multivector(a.to_multivector() * b.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator*(const line<T>& a, const line<T>& b) noexcept { return motor<T>::from_multivector(a.to_multivector() * b.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator*(const point<T>& a, const point<T>& b) noexcept { return motor<T>::from_multivector(a.to_multivector() * b.to_multivector()); }
/// The geometric product of a plane and a point (grades 2 and 4): an even element, the line
/// through P perpendicular to a plus (a ∧ P) e0123 (klein's plane * point).
template <class T> [[nodiscard]] constexpr motor<T> operator*(const plane<T>& a, const point<T>& p) noexcept { return motor<T>::from_multivector(a.to_multivector() * p.to_multivector()); }
template <class T> [[nodiscard]] constexpr motor<T> operator*(const point<T>& p, const plane<T>& a) noexcept { return motor<T>::from_multivector(p.to_multivector() * a.to_multivector()); }
/// The product of two motors: applies b first, then a; = φ(φ⁻¹(a) φ⁻¹(b)) (Goldman Part II §2.1).
template <class T> [[nodiscard]] constexpr motor<T> operator*(const motor<T>& a, const motor<T>& b) noexcept { return motor<T>(a.value * b.value); }

// =========================================================================================
// Inverse and division
// =========================================================================================
// Every try_ function below is empty, never engaged with NaN or ∞, when its input has a
// non-finite coefficient or its result would not be finite.

/// a⁻¹ = a/(a|a) = a/|N|², or empty when N = 0 (or |N|² is not a normal number).
template <class T>
[[nodiscard]] std::optional<plane<T>> try_inverse(const plane<T>& a) noexcept {
  const T n2 = a | a;
  if (!dualq::detail::is_normal_square(n2)) return std::nullopt;
  return detail::if_finite(a / n2);
}
/// P⁻¹ = P/(P|P) = −P/w² (P P⁻¹ = 1; klein's point::inverse() is P/w², the negative of it),
/// or empty when w = 0 (a direction has no inverse) or w² is not a normal number.
template <class T>
[[nodiscard]] std::optional<point<T>> try_inverse(const point<T>& p) noexcept {
  const T n2 = p | p;  // −w²
  if (!dualq::detail::is_normal_square(-n2)) return std::nullopt;
  return detail::if_finite(p / n2);
}
/// L⁻¹ = λ(inverse(λ⁻¹ L)) = −(v + ε m)/(|v|² + 2 ε v·m) through φ: the bivector with
/// L L⁻¹ = 1, or empty when the direction v = 0 (a line at infinity) — see try_inverse of
/// dual quaternions.
template <class T>
[[nodiscard]] std::optional<line<T>> try_inverse(const line<T>& l) noexcept {
  return detail::through_dual_quaternion<line<T>>(l, [](const dual_quaternion<T>& q) { return dualq::try_inverse(q); });
}
/// M⁻¹ = φ(q̂⁻¹), q̂ = φ⁻¹(M) (Goldman Part II §2.1; M̃ for a unit M), or empty when the real part
/// (scalar and e23, e31, e12) is 0.
template <class T>
[[nodiscard]] std::optional<motor<T>> try_inverse(const motor<T>& m) noexcept {
  return detail::through_dual_quaternion<motor<T>>(m, [](const dual_quaternion<T>& q) { return dualq::try_inverse(q); });
}
/// x⁻¹ (see try_inverse). Precondition: x is invertible (asserted; x unchanged if the handler returns).
template <class X, class = detail::enable_element<X>>
[[nodiscard]] X inverse(const X& x) noexcept {
  const std::optional<X> r = try_inverse(x);
  DUALQ_ASSERT(r.has_value(), "plane_model::typed::inverse: element has no inverse");
  return r ? *r : x;
}

/// a / b = a b⁻¹, an even element: for planes the motor "reflect in b, then in a" scaled to
/// act as a unit one; b / b = 1. Precondition: b invertible (asserted; b⁻¹ taken as b).
template <class T> [[nodiscard]] motor<T> operator/(const plane<T>& a, const plane<T>& b) noexcept { return a * inverse(b); }
template <class T> [[nodiscard]] motor<T> operator/(const line<T>& a, const line<T>& b) noexcept { return a * inverse(b); }
template <class T> [[nodiscard]] motor<T> operator/(const point<T>& a, const point<T>& b) noexcept { return a * inverse(b); }
template <class T> [[nodiscard]] motor<T> operator/(const motor<T>& a, const motor<T>& b) noexcept { return a * inverse(b); }

// =========================================================================================
// Normalization
// =========================================================================================

/// a/|N| (dualq::try_normalize(plane)), or empty when N = 0.
template <class T>
[[nodiscard]] std::optional<plane<T>> try_normalize(const plane<T>& a) noexcept {
  const std::optional<dualq::plane<T>> n = dualq::try_normalize(a.value);
  if (!n) return std::nullopt;
  return detail::if_finite(plane<T>(*n));
}
/// P/w (e123 = 1): dualq::try_affine, or empty when w = 0 or the quotient is not finite.
template <class T>
[[nodiscard]] std::optional<point<T>> try_normalize(const point<T>& p) noexcept {
  const std::optional<vec3<T>> x = dualq::try_affine(p.value);
  if (!x) return std::nullopt;
  return detail::if_finite(point<T>(*x));
}
/// The unit direction v/|v|, or empty when v = 0.
template <class T>
[[nodiscard]] std::optional<direction<T>> try_normalize(const direction<T>& d) noexcept {
  const std::optional<vec3<T>> v = dualq::try_normalize(d.value.weighted_position);
  if (!v) return std::nullopt;
  return detail::if_finite(direction<T>(*v));
}
/// L/√(L L̃) = λ(normalize(λ⁻¹ L)): (v, m) ↦ (v/|v|, (m − (v·m)/|v|² v)/|v|), so |v| = 1 and
/// v·m = 0 (klein's line normalization: a bivector becomes a line), or empty when v = 0.
template <class T>
[[nodiscard]] std::optional<line<T>> try_normalize(const line<T>& l) noexcept {
  return detail::through_dual_quaternion<line<T>>(l, [](const dual_quaternion<T>& q) { return dualq::try_normalize(q); });
}
/// M/√(M M̃) = φ(normalize(φ⁻¹ M)) (Goldman §1.5.2): a unit motor with the same action on
/// points and planes, or empty when the real part is 0.
template <class T>
[[nodiscard]] std::optional<motor<T>> try_normalize(const motor<T>& m) noexcept {
  return detail::through_dual_quaternion<motor<T>>(m, [](const dual_quaternion<T>& q) { return dualq::try_normalize(q); });
}
/// The normalized x (see try_normalize). Precondition: as there (asserted; x unchanged).
template <class X, class = detail::enable_element<X>>
[[nodiscard]] X normalize(const X& x) noexcept {
  const std::optional<X> r = try_normalize(x);
  DUALQ_ASSERT(r.has_value(), "plane_model::typed::normalize: element cannot be normalized");
  return r ? *r : x;
}

// =========================================================================================
// exp, log, sqrt (Goldman Part II §2.1, 1.6.2)
// =========================================================================================

/// exp(B) = φ(exp(φ⁻¹ B)) for any bivector B (not only a line, v·m ≠ 0 allowed): the motor
/// with axis B. exp(−(θ/2) L̂) = rotor(θ, L̂) for a unit line L̂, and exp(−e0 t/2) is the
/// translator by t, since λ(v + ε m) = −φ(v + ε m) (Goldman Part II §2.3).
template <class T>
[[nodiscard]] motor<T> exp(const line<T>& b) noexcept {
  return motor<T>::from_dual_quaternion(dualq::exp(dualq::plane_model::to_dual_quaternion(b.to_multivector())));
}
/// The principal logarithm of a motor, a line: φ(log φ⁻¹(M)) without its scalar and e0123
/// parts, so exp(log M) = normalize(M) (= M for a unit M). For a unit M = φ(q̂) with the
/// screw (θ ∈ [0, 2π), d, L̂) of q̂ it is −(θ̂/2) λ(L̂), θ̂ = θ + ε d (Goldman §1.6.2); a half turn
/// (scalar part 0) is regular and gives |θ| = π exactly, not 0. Empty when the real part is
/// 0, and for the turn by 2π (φ of −O − ε t/2), whose axis is undetermined (negate first).
template <class T>
[[nodiscard]] std::optional<line<T>> try_log(const motor<T>& m) noexcept {
  const std::optional<dual_quaternion<T>> l = dualq::try_log(m.to_dual_quaternion());
  if (!l) return std::nullopt;
  return detail::if_finite(line<T>::from_multivector(from_dual_quaternion(*l)));
}
/// log M (see try_log). Precondition: as there (asserted; the zero line if the handler returns).
template <class T>
[[nodiscard]] line<T> log(const motor<T>& m) noexcept {
  const std::optional<line<T>> r = try_log(m);
  DUALQ_ASSERT(r.has_value(), "plane_model::typed::log: real part is zero, or a turn by 2 pi (negate first)");
  return r ? *r : line<T>{};
}
/// √M = φ(pow(φ⁻¹ M, ½)) (Goldman §1.6.2): half the angle and half the slide about the same
/// axis, √M √M = M. The sign of M chooses the root, as for pow: a scalar part ≥ 0 gives the
/// short one; −M gives the other, √M times a half turn about the axis (see
/// docs/motion_parameters.md). A half turn (scalar part 0) gives the quarter turn. Equal to
/// klein's normalize(1 + M) for a unit M. Empty where try_log is.
template <class T>
[[nodiscard]] std::optional<motor<T>> try_sqrt(const motor<T>& m) noexcept {
  return detail::through_dual_quaternion<motor<T>>(m, [](const dual_quaternion<T>& q) { return dualq::try_pow(q, T(0.5)); });
}
/// √M (see try_sqrt). Precondition: as there (asserted; the identity if the handler returns).
template <class T>
[[nodiscard]] motor<T> sqrt(const motor<T>& m) noexcept {
  const std::optional<motor<T>> r = try_sqrt(m);
  DUALQ_ASSERT(r.has_value(), "plane_model::typed::sqrt: real part is zero, or a turn by 2 pi (negate first)");
  return r ? *r : motor<T>{};
}

/// √L of a line, the motor R with R R = L (as even elements): for a unit line L̂ (which is
/// itself the half turn about L̂) the quarter turn (1 + L̂)/√2, klein's sqrt(branch). Through
/// φ: φ(pow(φ⁻¹ L, ½)). Empty when the direction is 0 (an ideal line has no square root).
template <class T>
[[nodiscard]] std::optional<motor<T>> try_sqrt(const line<T>& l) noexcept {
  return try_sqrt(motor<T>::from_multivector(l.to_multivector()));
}
/// √L (see try_sqrt). Precondition: direction ≠ 0 (asserted; the identity if the handler returns).
template <class T>
[[nodiscard]] motor<T> sqrt(const line<T>& l) noexcept {
  const std::optional<motor<T>> r = try_sqrt(l);
  DUALQ_ASSERT(r.has_value(), "plane_model::typed::sqrt: line at infinity has no square root");
  return r ? *r : motor<T>{};
}

// =========================================================================================
// Projections (Goldman Part II §2.3–2.4)
// =========================================================================================
// proj_b a = (a | b) ∧ b⁻¹ when grade a > grade b, (a | b) | b⁻¹ when grade a < grade b
// (klein's formulas with b⁻¹ in place of a normalized b, so b need not be normalized and the
// result has a's orientation and weight). Preconditions: b invertible (asserted through
// inverse; b⁻¹ taken as b if the handler returns).

/// The foot of the point P on the plane a, with P's weight: (P | a) ∧ a⁻¹ = (p − (N·p + d w) N/|N|²; w).
template <class T> [[nodiscard]] point<T> project(const point<T>& p, const plane<T>& a) noexcept {
  return point<T>::from_multivector((p | a).to_multivector() ^ inverse(a).to_multivector());
}
/// The foot of the point P on the line L, with P's weight: (P | L) ∧ L⁻¹.
template <class T> [[nodiscard]] point<T> project(const point<T>& p, const line<T>& l) noexcept {
  return point<T>::from_multivector((p | l).to_multivector() ^ inverse(l).to_multivector());
}
/// The orthogonal projection of the line L into the plane a: (L | a) ∧ a⁻¹ (direction
/// v − (v·N) N/|N|², through the point L ∧ a).
template <class T> [[nodiscard]] line<T> project(const line<T>& l, const plane<T>& a) noexcept {
  return line<T>::from_multivector((l | a).to_multivector() ^ inverse(a).to_multivector());
}
/// The line through the point P parallel to L: (L | P) | P⁻¹.
template <class T> [[nodiscard]] line<T> project(const line<T>& l, const point<T>& p) noexcept {
  return line<T>::from_multivector((l | p).to_multivector() | inverse(p).to_multivector());
}
/// The plane through the point P parallel to a: (a | P) | P⁻¹.
template <class T> [[nodiscard]] plane<T> project(const plane<T>& a, const point<T>& p) noexcept {
  return plane<T>::from_multivector((a | p).to_multivector() | inverse(p).to_multivector());
}
/// The plane through the line L most nearly parallel to a (parallel to a when L ∥ a):
/// (a | L) | L⁻¹.
template <class T> [[nodiscard]] plane<T> project(const plane<T>& a, const line<T>& l) noexcept {
  return plane<T>::from_multivector((a | l).to_multivector() | inverse(l).to_multivector());
}

// =========================================================================================
// The 4x4 matrix of a motor
// =========================================================================================

/// The 4x4 matrix of P ↦ M P M̃ on mass-points (x, y, z; w), for every even M = φ(q̂), unit
/// or not (the sandwich is linear in P):
///   [[S, t], [0, |q0|²]],  S = the matrix of p ↦ q0 p q0*,  t = 2 vec(q1 q0*)
/// (motion.hpp's transform of points, Goldman §1.4.1, 1.5.2). For a unit M it is to_mat4(φ⁻¹ M)
/// (convert.hpp); for M = s n̂ (s real) it is s² times the matrix of n̂ — the same projective
/// map. Column-major, GLM layout.
template <class T>
[[nodiscard]] constexpr mat4<T> to_mat4(const motor<T>& m) noexcept {
  const dual_quaternion<T> q = m.to_dual_quaternion();
  const mat3<T> s = dualq::detail::conjugation_matrix(q.real);
  const vec3<T> t = translation_part(q);
  mat4<T> r = mat4<T>::zero();
  for (std::size_t row = 0; row < 3; ++row) {
    for (std::size_t col = 0; col < 3; ++col) r(row, col) = s(row, col);
  }
  r(0, 3) = t.x;
  r(1, 3) = t.y;
  r(2, 3) = t.z;
  r(3, 3) = norm_squared(q.real);
  return r;
}

}  // namespace dualq::plane_model::typed
