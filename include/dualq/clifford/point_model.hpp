// dualq/clifford/point_model.hpp — the point model of Clifford algebra: e0² = 1/ε
// (Goldman Part II ch. 3).
//
// Points and vectors are the basic (grade-1) elements: the point p is e0 + p, the vector v
// is v1e1 + v2e2 + v3e3. Lines are joins of two points (grade 2), planes joins of three
// points or of a point and two vectors (grade 3). Rotors act on every grade by the sandwich
// X ↦ R X R̃, versors reflect. The price: e0 squares to the infinite 1/ε, ε an infinitesimal,
// so coefficients are Laurent polynomials in ε and results are read off as standard parts
// (ε → 0) — Goldman's "infinitesimals must be discarded at the end".
//
// ε-bookkeeping (Goldman Part II ch. 3 "ε-bookkeeping: the representation for the library"). Give the
// term c εᵏ on a blade B the number g = k − f, f = 1 iff e0 ∈ B; then g(AB) = g(A) + g(B) +
// f_A f_B. Geometric elements (plain coefficients) have g ∈ {−1, 0}; rotors and versors have
// g ≥ 0 (every e0-blade carries ε). Hence in a sandwich, a wedge or the duality D no
// infinitesimal term ever comes back into the standard part, terms of order ≥ 2 in a rotor
// never matter, and the library can use:
//   * multivector<T>  = clifford::multivector<laurent<T, −1, 1>, metric>: the generic
//     multivector with exponent window [−1, +1] (every builder below returns it);
//   * geometric elements with plain coefficients: the standard part of a multivector (only
//     ε⁰ coefficients, see standard_part), or the library's own point/line/plane/vec3;
//   * rotors and versors with coefficients c0 + c1 ε (they occupy exponents 0 and 1 of the
//     same window; products of rotors never leave [0, 1]); modulo ε² a rotor IS a dual
//     quaternion (to_dual_quaternion / from_dual_quaternion), the compact storage.
// Products are truncated above ε¹ (exact for standard parts); an ε⁻² term (the product of two
// infinite quantities, e.g. (P P)(P P)) is reported by laurent's error policy, and a
// standard part requested while an ε⁻¹ survives (e.g. P P = 1/ε + |p|²) is reported as an
// infinite quantity: asserted by standard_part, an empty optional from try_standard_part.
//
// Blades are bitmasks (clifford::blade4): e13 = e1e3, so the book's e31 is −e13.
// Composition reads as the book writes it: sandwich(b * a, x) applies a first, then b.
#pragma once

#include <cmath>
#include <initializer_list>
#include <optional>

#include "../dual_quaternion.hpp"
#include "../elements.hpp"
#include "../quaternion.hpp"
#include "../vec3.hpp"
#include "algebra.hpp"
#include "laurent.hpp"
#include "../motion.hpp"
#include "../perspective.hpp"
#include "plane_model.hpp"

namespace dualq::point_model {

/// The point-model metric (Goldman Part II §3 §1): e0² = 1/ε, e1² = e2² = e3² = 1; bit i ↔ e_i.
/// `square<S>` needs a Scalar that holds ε⁻¹: clifford::laurent<T, Lo, Hi> with Lo ≤ −1.
struct metric {
  static constexpr int dimension = 4;
  static constexpr int first_index = 0;
  [[nodiscard]] static constexpr bool squares_to_zero(int) noexcept { return false; }
  template <class S>
  [[nodiscard]] static constexpr S square(int bit) noexcept { return bit == 0 ? S::inverse_epsilon() : S(1); }
  /// a b Π_{i ∈ common} e_i²: a contraction over e0 divides by ε, done as an exponent shift
  /// of the whole product (clifford::multiply_shifted), so it is exact in every window —
  /// including the rotor window [0, 1] of the library's ε-bookkeeping (docs/infinitesimal.md), which cannot hold 1/ε.
  template <class S>
  [[nodiscard]] static constexpr S contracted_product(unsigned common, const S& a, const S& b) noexcept {
    return (common & 1u) != 0u ? multiply_shifted(a, b, -1) : a * b;
  }
};

/// The coefficient ring: Laurent polynomials c₋₁ε⁻¹ + c₀ + c₁ε, truncated above ε¹.
template <class T> using scalar = clifford::laurent<T, -1, 1>;
/// The generic point-model multivector (16 blades, window [−1, +1]).
template <class T> using multivector = clifford::multivector<scalar<T>, metric>;
/// Rotors and versors in the book's narrow window: coefficients c0 + c1 ε, products truncated
/// above ε¹ (Goldman Part II §3, ε-bookkeeping: exact for rotor products and single sandwiches; the
/// geometric elements of a sandwich may share it, their e0 terms meet the rotor's ε).
template <class T> using rotor_scalar = clifford::laurent<T, 0, 1>;
template <class T> using rotor_multivector = clifford::multivector<rotor_scalar<T>, metric>;

namespace blade = clifford::blade4;
using clifford::standard_part;
using clifford::try_standard_part;

/// The infinitesimal ε as a coefficient.
template <class T> [[nodiscard]] constexpr scalar<T> infinitesimal() noexcept { return scalar<T>::epsilon(); }

// ---- standard parts (Goldman Part II §3 "ε-bookkeeping") ---------------------------------------------
/// The standard part of every coefficient (ε → 0: infinitesimal terms dropped), or empty when
/// an infinite part survives: some ε⁻¹ coefficient with magnitude > tolerance (or a term
/// lost below the window). E.g. P P = 1/ε + |p|² for a point P is infinite; (P − Q)² is finite.
template <class T>
[[nodiscard]] constexpr std::optional<multivector<T>> try_standard_part(const multivector<T>& x, T tolerance = T(0)) noexcept {
  multivector<T> r;
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i) {
    const auto s = x.coefficients[i].try_standard_part(tolerance);
    if (!s) return std::nullopt;
    r.coefficients[i] = scalar<T>(*s);
  }
  return r;
}
/// The standard part of every coefficient (ε → 0). Precondition: no infinite part survives
/// (asserted; if the handler returns, the infinite parts are dropped as well).
template <class T>
[[nodiscard]] constexpr multivector<T> standard_part(const multivector<T>& x) noexcept {
  const auto r = try_standard_part(x);
  DUALQ_ASSERT(r.has_value(), "point_model::standard_part: an infinite part (a power of 1/epsilon) survives");
  if (r) return *r;
  multivector<T> fallback;
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i) fallback.coefficients[i] = scalar<T>(x.coefficients[i].coefficient(0));
  return fallback;
}
/// Whether no coefficient has an infinite part (see try_standard_part).
template <class T>
[[nodiscard]] constexpr bool is_finite(const multivector<T>& x, T tolerance = T(0)) noexcept {
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i)
    if (!x.coefficients[i].is_finite(tolerance)) return false;
  return true;
}

namespace detail {
// The standard part of one coefficient (asserted finite by the caller's contract).
template <class T> [[nodiscard]] constexpr T st(const scalar<T>& c) noexcept { return c.coefficient(0); }
template <class T> [[nodiscard]] constexpr T st(const multivector<T>& x, unsigned mask) noexcept { return x[mask].coefficient(0); }
template <class T> constexpr void set(multivector<T>& x, unsigned mask, T value) noexcept { x[mask] = scalar<T>(value); }
}  // namespace detail

// ---- geometric elements (Goldman Part II §3 §2) --------------------------------------------------------
/// The point p: e0 + p = e0 + p1e1 + p2e2 + p3e3 = χ_odd(O + ε p).
template <class T>
[[nodiscard]] constexpr multivector<T> point(const vec3<T>& p) noexcept {
  multivector<T> r;
  detail::set(r, blade::e0, T(1));
  detail::set(r, blade::e1, p.x);
  detail::set(r, blade::e2, p.y);
  detail::set(r, blade::e3, p.z);
  return r;
}
/// The mass-point (p; m): m e0 + p (p the weighted position), χ_odd(m O + ε p); m = 0 is the
/// vector p (a point at infinity).
template <class T>
[[nodiscard]] constexpr multivector<T> point(const dualq::point<T>& x) noexcept {
  multivector<T> r = point(x.weighted_position);
  detail::set(r, blade::e0, x.mass);
  return r;
}
/// The vector v = v1e1 + v2e2 + v3e3 (no e0 part) = χ_odd(ε v).
template <class T>
[[nodiscard]] constexpr multivector<T> vector(const vec3<T>& v) noexcept {
  return point(dualq::point<T>{v, T(0)});
}
/// The line with direction v and moment m (Plücker):
///   e0∧v + I3 m = v1e01 + v2e02 + v3e03 + m1e23 + m2e31 + m3e12     (Goldman Part II §3 §2)
/// It is P ∧ Q for the points p, q with v = q − p, m = p × q.
template <class T>
[[nodiscard]] constexpr multivector<T> line(const vec3<T>& direction, const vec3<T>& moment) noexcept {
  multivector<T> r;
  detail::set(r, blade::e01, direction.x);
  detail::set(r, blade::e02, direction.y);
  detail::set(r, blade::e03, direction.z);
  detail::set(r, blade::e23, moment.x);
  detail::set(r, blade::e13, -moment.y);  // m2 e31 = −m2 e13
  detail::set(r, blade::e12, moment.z);
  return r;
}
/// The line (v, m) of the library: line(v, m).
template <class T>
[[nodiscard]] constexpr multivector<T> line(const dualq::line<T>& l) noexcept { return line(l.direction, l.moment); }
/// The plane N·x + d = 0:
///   pm_plane(N, d) = d e123 − e0123 N = d e123 − N1e023 + N2e013 − N3e012 = χ_odd(N + εd)
/// (Goldman Part II §3 §2): the plane model's point pattern, roles of points and planes exchanged.
template <class T>
[[nodiscard]] constexpr multivector<T> plane(const vec3<T>& normal, T offset) noexcept {
  multivector<T> r;
  detail::set(r, blade::e123, offset);
  detail::set(r, blade::e023, -normal.x);
  detail::set(r, blade::e013, normal.y);
  detail::set(r, blade::e012, -normal.z);
  return r;
}
/// The plane (N; d) of the library: plane(N, d).
template <class T>
[[nodiscard]] constexpr multivector<T> plane(const dualq::plane<T>& p) noexcept { return plane(p.normal, p.offset); }

/// The library's elements in the point model (the names of the plane model): the mass-point,
/// vector, plane and line builders above.
template <class T> [[nodiscard]] constexpr multivector<T> embed(const dualq::point<T>& x) noexcept { return point(x); }
template <class T> [[nodiscard]] constexpr multivector<T> embed(const vec3<T>& v) noexcept { return vector(v); }
template <class T> [[nodiscard]] constexpr multivector<T> embed(const dualq::plane<T>& p) noexcept { return plane(p); }
template <class T> [[nodiscard]] constexpr multivector<T> embed(const dualq::line<T>& l) noexcept { return line(l); }

/// The mass-point (p; m) read from the grade-1 standard part: m = e0-coefficient, p = (e1, e2, e3).
/// Precondition: those coefficients are finite (asserted by standard_part semantics: ε⁻¹
/// parts are reported).
template <class T>
[[nodiscard]] constexpr dualq::point<T> extract_point(const multivector<T>& x) noexcept {
  DUALQ_ASSERT(x[blade::e0].is_finite() && x[blade::e1].is_finite() && x[blade::e2].is_finite() && x[blade::e3].is_finite(),
               "point_model::extract_point: an infinite part survives");
  return {{detail::st(x, blade::e1), detail::st(x, blade::e2), detail::st(x, blade::e3)}, detail::st(x, blade::e0)};
}
/// The vector (e1, e2, e3) of the grade-1 standard part (the e0 part is ignored).
template <class T>
[[nodiscard]] constexpr vec3<T> extract_vector(const multivector<T>& x) noexcept { return extract_point(x).weighted_position; }
/// The line (v, m): v = (e01, e02, e03), m = (e23, e31, e12) of the standard part.
/// Precondition: finite coefficients (asserted).
template <class T>
[[nodiscard]] constexpr dualq::line<T> extract_line(const multivector<T>& x) noexcept {
  DUALQ_ASSERT(x[blade::e01].is_finite() && x[blade::e02].is_finite() && x[blade::e03].is_finite() &&
                   x[blade::e23].is_finite() && x[blade::e13].is_finite() && x[blade::e12].is_finite(),
               "point_model::extract_line: an infinite part survives");
  return {{detail::st(x, blade::e01), detail::st(x, blade::e02), detail::st(x, blade::e03)},
          {detail::st(x, blade::e23), -detail::st(x, blade::e13), detail::st(x, blade::e12)}};
}
/// The plane (N; d): d = e123, N = (−e023, e013, −e012) of the standard part.
/// Precondition: finite coefficients (asserted).
template <class T>
[[nodiscard]] constexpr dualq::plane<T> extract_plane(const multivector<T>& x) noexcept {
  DUALQ_ASSERT(x[blade::e123].is_finite() && x[blade::e023].is_finite() && x[blade::e013].is_finite() && x[blade::e012].is_finite(),
               "point_model::extract_plane: an infinite part survives");
  return {{-detail::st(x, blade::e023), detail::st(x, blade::e013), -detail::st(x, blade::e012)}, detail::st(x, blade::e123)};
}

/// The combinatorial duality D of Goldman Part II ch. 3 §2: the same blade table as the plane model,
/// exact (no ε). D(e0 + p) = e123 − e0123 p, the plane p·x + 1 = 0; on lines v ↔ m.
/// The image of dualq::dual_of on the elements (Goldman §1.3.4).
template <class T>
[[nodiscard]] constexpr multivector<T> dual_of(const multivector<T>& x) noexcept { return clifford::dual(x); }

// ---- the map D to the plane model (Goldman Part II §3 §4–6) ---------------------------------------------
/// A geometric element of the point model as the same element of the plane model Cl(3,0,1):
/// the combinatorial D, blade by blade (Goldman Part II §3 §4–6: the multiplication tables are the same
/// with points and planes exchanged). e0 + p ↦ e123 − p1e023 + p2e013 − p3e012 (the PGA
/// point), d e123 − e0123 N ↦ N·e + d e0 (the PGA plane), and the line (v, m) ↦ the PGA line
/// v·(e23, e31, e12) + m·(e01, e02, e03). Precondition: X finite (asserted).
template <class T>
[[nodiscard]] constexpr clifford::pga<T> element_to_plane_model(const multivector<T>& x) noexcept {
  const multivector<T> d = standard_part(dual_of(x));
  clifford::pga<T> r;
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i) r.coefficients[i] = d.coefficients[i].coefficient(0);
  return r;
}
/// The inverse of element_to_plane_model (D is an involution).
template <class T>
[[nodiscard]] constexpr multivector<T> element_from_plane_model(const clifford::pga<T>& x) noexcept {
  multivector<T> r;
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i) r.coefficients[i] = scalar<T>(x.coefficients[i]);
  return dual_of(r);
}
namespace detail {
/// element_to_plane_model(X), or empty when X has an infinite (1/ε) part.
template <class T>
[[nodiscard]] std::optional<clifford::pga<T>> try_element_to_plane_model(const multivector<T>& x) noexcept {
  if (!try_standard_part(x)) return std::nullopt;
  return element_to_plane_model(x);
}
}  // namespace detail


// ---- joins and meets (Goldman Part II §3 §2) ------------------------------------------------------------
/// The line through P then Q: P ∧ Q = e0∧v + I3 m, v = q − p, m = p × q (unit masses).
template <class T>
[[nodiscard]] constexpr multivector<T> join(const multivector<T>& a, const multivector<T>& b) noexcept { return a ^ b; }
/// The plane through three points, or through a point and two vectors, or through a line and
/// a point: a ∧ b ∧ c. Sign (Goldman Part II §3 §2): P∧Q∧R = −pm_plane(N, −N·p), N = (q − p)×(r − p),
/// and P∧u∧w = −pm_plane(u×w, −(u×w)·p); likewise P∧L = −pm_plane(plane through L and P).
template <class T>
[[nodiscard]] constexpr multivector<T> join(const multivector<T>& a, const multivector<T>& b, const multivector<T>& c) noexcept { return a ^ b ^ c; }
/// The intersection (meet) by the combinatorial duality D (same table as the plane model,
/// exact, no ε):  intersect(A, B) = D(D(A) ∧ D(B)).
/// Two planes give their line (N1 × N2, d1N2 − d2N1); a line and a plane give their point.
template <class T>
[[nodiscard]] constexpr multivector<T> intersect(const multivector<T>& a, const multivector<T>& b) noexcept { return dual_of(dual_of(a) ^ dual_of(b)); }
/// Three planes meet in the point D(D(Π1) ∧ D(Π2) ∧ D(Π3)) (dualq::intersect of three planes).
template <class T>
[[nodiscard]] constexpr multivector<T> intersect(const multivector<T>& a, const multivector<T>& b, const multivector<T>& c) noexcept {
  return dual_of(dual_of(a) ^ dual_of(b) ^ dual_of(c));
}

// ---- incidence and distances (Goldman Part II §3 §2) ------------------------------------------------------
// Argument order as in the plane model (plane_model.hpp): incidence takes the plane first;
// on(X, Y) the element that lies in the other first; distance(X, Y) either order.

/// The incidence number of the plane Π = (N; d) and the mass-point P = (p; m):
///   P ∧ Π = (N·p + d) m e0123 → returns its e0123 coefficient (N·p + d) m.
/// Zero iff P lies on Π; for unit N and m = 1 the signed distance. (In the point model
/// Π ∧ P = −P ∧ Π; the value returned is that of P ∧ Π, the same number as the plane model's
/// incidence(a, P).) Precondition: finite (asserted).
template <class T>
[[nodiscard]] constexpr T incidence(const multivector<T>& plane_x, const multivector<T>& point_x) noexcept {
  return standard_part((point_x ^ plane_x)[blade::e0123]);
}
/// L1 ∧ L2 = (v1·m2 + v2·m1) e0123: the reciprocal product, zero iff the lines are coplanar.
template <class T>
[[nodiscard]] constexpr T reciprocal_product(const multivector<T>& l1, const multivector<T>& l2) noexcept {
  return standard_part((l1 ^ l2)[blade::e0123]);
}
/// Whether two lines are coplanar: |L1 ∧ L2| ≤ tol (Goldman Part II §3 §2).
template <class T>
[[nodiscard]] bool lines_coplanar(const multivector<T>& l1, const multivector<T>& l2, T tol = default_tolerance<T>) noexcept {
  return std::fabs(reciprocal_product(l1, l2)) <= tol;
}
/// Whether a bivector B is a line: B ∧ B = 2(v·m) e0123 = 0 (|coefficient| ≤ tol).
template <class T>
[[nodiscard]] bool is_line(const multivector<T>& b, T tol = default_tolerance<T>) noexcept {
  return std::fabs(standard_part((b ^ b)[blade::e0123])) <= tol;
}
/// The distance between the point X (grade 1) and Y: another point, a line, or a plane
/// (signed); X and Y may be exchanged. The plane model's try_distance (that is, dualq::try_distance)
/// on the elements read through D (element_to_plane_model, exact). In the point model the
/// point–point distance is also √st((P − Q)²)/|m| for equal masses m (Goldman Part II §3 §2): e0
/// cancels in P − Q. Empty when a mass is 0, the line has v = 0, the plane N = 0, X or Y has
/// an infinite (1/ε) part, the distance is not representable, or the grades are no such pair.
template <class T>
[[nodiscard]] std::optional<T> try_distance(const multivector<T>& x, const multivector<T>& y) noexcept {
  const auto px = detail::try_element_to_plane_model(x), py = detail::try_element_to_plane_model(y);
  if (!px || !py) return std::nullopt;
  return plane_model::try_distance(*px, *py);
}
/// The distance between X and Y (see try_distance). Precondition: as there (asserted; yields
/// 0 if the handler returns).
template <class T>
[[nodiscard]] T distance(const multivector<T>& x, const multivector<T>& y) noexcept {
  const std::optional<T> r = try_distance(x, y);
  DUALQ_ASSERT(r.has_value(), "point_model::distance: a mass, line direction or plane normal is 0, or no point among the two");
  return r ? *r : T(0);
}
/// Whether X lies on Y: the point X (grade 1) on the line or plane Y, or the line X (grade 2)
/// in the plane Y (grade 3); in the book's form P ∧ Π = 0, P ∧ L = 0, D(L) ∧ D(Π) = 0
/// (Goldman Part II §3 §2). The plane model's on (dualq::on's tolerance) on the elements read
/// through D. False for other grades, or when X or Y has an infinite (1/ε) part.
template <class T>
[[nodiscard]] bool on(const multivector<T>& x, const multivector<T>& y, T tol = default_tolerance<T>) noexcept {
  const auto px = detail::try_element_to_plane_model(x), py = detail::try_element_to_plane_model(y);
  return px && py && plane_model::on(*px, *py, tol);
}

// ---- rotors and the map χ from dual quaternions (Goldman Part II §3 §1, §3) -------------------------------
/// χ(q̂): as the plane model's φ but with ε_DQ ↦ −ε e0123 (Goldman Part II §3 §1):
///   O ↦ 1, i, j, k ↦ −e23, −e31 (= e13), −e12, ε ↦ −ε e0123, so ε v ↦ −ε e0∧v.
/// A homomorphism only modulo ε: χ(p̂q̂) − χ(p̂)χ(q̂) has only positive powers of ε; χ(ε)² = ε.
/// Coefficients are c0 + c1 ε: a rotor of the point model.
template <class T>
[[nodiscard]] constexpr multivector<T> from_dual_quaternion(const dual_quaternion<T>& q) noexcept {
  const scalar<T> e = infinitesimal<T>();
  multivector<T> r;
  detail::set(r, blade::scalar, q.real.w);
  detail::set(r, blade::e23, -q.real.x);
  detail::set(r, blade::e13, q.real.y);
  detail::set(r, blade::e12, -q.real.z);
  r[blade::e0123] = -q.dual.w * e;
  r[blade::e01] = -q.dual.x * e;
  r[blade::e02] = -q.dual.y * e;
  r[blade::e03] = -q.dual.z * e;
  return r;
}
/// χ⁻¹ modulo ε: the dual quaternion of the rotor R (exact modulo ε: it reads the ε⁰
/// coefficients of 1, e23, e31, e12 and the ε¹ coefficients of e01, e02, e03, e0123 — the part
/// of R with g = 0, which is all that reaches any standard part; the other ε¹ terms, e.g. the
/// ε|t|²/4 of T T̃, are dropped). Empty unless R is a rotor in that sense: even, every e0-blade
/// coefficient free of ε⁰ and ε⁻¹ terms, every other coefficient free of ε⁻¹ terms (within
/// `tolerance`).
template <class T>
[[nodiscard]] constexpr std::optional<dual_quaternion<T>> try_to_dual_quaternion(const multivector<T>& r, T tolerance = T(0)) noexcept {
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i) {
    const scalar<T>& c = r.coefficients[i];
    if (!c.is_finite(tolerance)) return std::nullopt;
    const bool odd = (clifford::detail::popcount(i) & 1) != 0;
    const bool has_e0 = (i & blade::e0) != 0u;
    const T c0 = c.coefficient(0), c1 = c.coefficient(1);
    if (odd && !((c0 < T(0) ? -c0 : c0) <= tolerance && (c1 < T(0) ? -c1 : c1) <= tolerance)) return std::nullopt;
    if (has_e0 && !((c0 < T(0) ? -c0 : c0) <= tolerance)) return std::nullopt;
  }
  return dual_quaternion<T>{
      {detail::st(r, blade::scalar), -detail::st(r, blade::e23), detail::st(r, blade::e13), -detail::st(r, blade::e12)},
      {-r[blade::e0123].coefficient(1), -r[blade::e01].coefficient(1), -r[blade::e02].coefficient(1), -r[blade::e03].coefficient(1)}};
}
/// χ⁻¹ modulo ε (see try_to_dual_quaternion). Precondition: R is a rotor (asserted; if the
/// handler returns, the same coefficients are read regardless).
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> to_dual_quaternion(const multivector<T>& r) noexcept {
  const auto q = try_to_dual_quaternion(r);
  DUALQ_ASSERT(q.has_value(), "point_model::to_dual_quaternion: not a rotor (odd part, eps^0 on an e0-blade, or an infinite part)");
  if (q) return *q;
  return {{r[blade::scalar].coefficient(0), -r[blade::e23].coefficient(0), r[blade::e13].coefficient(0), -r[blade::e12].coefficient(0)},
          {-r[blade::e0123].coefficient(1), -r[blade::e01].coefficient(1), -r[blade::e02].coefficient(1), -r[blade::e03].coefficient(1)}};
}

/// The translator by t: T = χ(O + εt/2) = 1 + (ε/2) t e0 = 1 − (ε/2)(t1e01 + t2e02 + t3e03)
/// (Goldman Part II §3 §3). It moves points by +t and fixes vectors (standard part).
template <class T>
[[nodiscard]] constexpr multivector<T> translator(const vec3<T>& t) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::translation(t));
}
/// The rotor by `angle` about `axis` through O: cos(θ/2) − sin(θ/2) I3 u
///   = cos(θ/2) − sin(θ/2)(u1e23 + u2e31 + u3e12),  u = axis/|axis|     (Goldman Part II §3 §3)
/// Precondition: axis ≠ 0 (asserted by quaternion::rotation).
template <class T>
[[nodiscard]] multivector<T> rotor(T angle, const vec3<T>& axis) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::rotation(angle, axis));
}
/// The rotor by `angle` about the line `axis`: χ(cos(θ/2) + sin(θ/2) L̂) (Goldman §1.4.2, II 3 §3).
/// Precondition: axis.direction ≠ 0 (asserted).
template <class T>
[[nodiscard]] multivector<T> rotor(T angle, const dualq::line<T>& axis) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::rotation(angle, axis));
}
/// The screw motion χ(cos(θ̂/2) + sin(θ̂/2) L̂), θ̂ = angle + ε distance (Goldman §1.4.3).
/// Precondition: axis.direction ≠ 0 (asserted).
template <class T>
[[nodiscard]] multivector<T> motor(T angle, T distance, const dualq::line<T>& axis) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::screw(angle, distance, axis));
}

// ---- reflections (Goldman Part II §3 §3) -------------------------------------------------------------------
/// The reflection versor of the plane N·x + d = 0, normalized: V = N̂ + ε d̂ e0 with
/// N̂ = N/|N|, d̂ = d/|N| (Goldman Part II §3 §3, metric dual of the plane: pm_plane · I4⁻¹).
/// V² = 1 + ε d̂², so V⁻¹ = V in the standard part. Empty when N = 0 or not finite.
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_reflector(const dualq::plane<T>& p) noexcept {
  const std::optional<dualq::plane<T>> unit = dualq::try_normalize(p);
  if (!unit) return std::nullopt;
  multivector<T> r;
  detail::set(r, blade::e1, unit->normal.x);
  detail::set(r, blade::e2, unit->normal.y);
  detail::set(r, blade::e3, unit->normal.z);
  r[blade::e0] = unit->offset * infinitesimal<T>();
  return r;
}
/// The reflection versor N̂ + ε d̂ e0 of the plane (see try_reflector). Precondition: N ≠ 0
/// (asserted; if the handler returns, yields the scalar 1).
template <class T>
[[nodiscard]] multivector<T> reflector(const dualq::plane<T>& p) noexcept {
  const auto r = try_reflector(p);
  DUALQ_ASSERT(r.has_value(), "point_model::reflector: plane normal is zero");
  return r ? *r : multivector<T>::scalar(scalar<T>(T(1)));
}
/// The reflection versor of N·x + d = 0 (see reflector(plane)).
template <class T>
[[nodiscard]] multivector<T> reflector(const vec3<T>& normal, T offset) noexcept { return reflector(dualq::plane<T>{normal, offset}); }
/// The reflection versor of the point-model plane Π = d e123 − e0123 N (its metric dual
/// Π I4⁻¹, normalized). Precondition: N ≠ 0 (asserted; yields 1).
template <class T>
[[nodiscard]] multivector<T> reflector(const multivector<T>& plane_x) noexcept { return reflector(extract_plane(plane_x)); }

/// The mirror image of X in the plane of the versor V (Goldman Part II §3 §3 sign table):
///   grade 1 (points, vectors): −V X V;  grade 2 (lines): +V X V;  grade 3 (planes): +V X V;
///   grades 0 and 4: +V X V.
/// Returns the standard part (exact by the ε-bookkeeping). Keeps the DQ orientations: mass
/// kept, line direction and plane normal mirrored. Precondition: X finite (asserted).
template <class T>
[[nodiscard]] constexpr multivector<T> reflect(const multivector<T>& v, const multivector<T>& x) noexcept {
  const multivector<T> odd_points = clifford::grade(x, 1);
  const multivector<T> rest = x - odd_points;
  return standard_part(v * rest * v - v * odd_points * v);
}
/// Orthogonal projection of the point P onto the plane of V: (P − V P V)/2 (standard part).
template <class T>
[[nodiscard]] constexpr multivector<T> orthogonal_projection(const multivector<T>& v, const multivector<T>& p) noexcept {
  return standard_part((p - v * p * v) * scalar<T>(T(0.5)));
}

// ---- fast paths: motors on elements in closed form (Goldman Part II §3 §3, Goldman §1.4.1) ---------------------
namespace detail {
/// The dual quaternion of the unit motor R (asserted unit).
template <class T>
[[nodiscard]] dual_quaternion<T> unit_motion(const multivector<T>& motor_r) noexcept {
  const dual_quaternion<T> q = to_dual_quaternion(motor_r);
  DUALQ_ASSERT(is_unit(q), "point_model::transform: the motor is not unit");
  return q;
}
}  // namespace detail

/// The geometric action of the rotor or motor R on X: the standard part of the sandwich,
///   sandwich(R, X) = st(R X R̃),
/// computed generically in the ε-window [−1, 1] (the book's formula; transform() is the
/// closed form). Precondition: the result is finite (asserted), true for geometric X and
/// rotors R (Goldman Part II §3 "ε-bookkeeping"). clifford::sandwich(R, X) keeps the ε terms.
template <class T>
[[nodiscard]] constexpr multivector<T> sandwich(const multivector<T>& r, const multivector<T>& x) noexcept {
  return standard_part(clifford::sandwich(r, x));
}

/// st(R X R̃) for a unit motor R = χ(q̂) in closed form, with the infinitesimals eliminated:
/// with q̂ = T_t R_q (rotation R_q, translation t = 2 vec(q1 q0*)), grade by grade
///   grade 1, m e0 + p:       m e0 + (R_q p + m t)
///   grade 2, (v, m):         (R_q v, R_q m + t × R_q v)
///   grade 3, (N; d):         (R_q N; d − (R_q N)·t)
///   grades 0, 4:             unchanged
/// — motion.hpp's dualq::transform(q̂, ·) (Goldman §1.4.1), reached through D and the plane
/// model's transform (Goldman Part II §3 §4–6). It equals sandwich(R, X) (tested). Reads only the
/// standard part of X and the dual quaternion of R. Preconditions: R is a unit rotor
/// (asserted), X is finite.
template <class T>
[[nodiscard]] multivector<T> transform(const multivector<T>& motor_r, const multivector<T>& x) noexcept {
  const dual_quaternion<T> q = detail::unit_motion(motor_r);
  return element_from_plane_model(plane_model::transform(plane_model::from_dual_quaternion(q), element_to_plane_model(x)));
}
/// The mass-point, vector, line or plane X moved by the unit motor R: st(R X R̃) =
/// dualq::transform(χ⁻¹(R), X) (motion.hpp's closed forms, Goldman §1.4.1). Precondition: R unit
/// (asserted).
template <class T>
[[nodiscard]] dualq::point<T> transform(const multivector<T>& motor_r, const dualq::point<T>& x) noexcept {
  return dualq::transform(detail::unit_motion(motor_r), x);
}
template <class T>
[[nodiscard]] vec3<T> transform(const multivector<T>& motor_r, const vec3<T>& v) noexcept {
  return dualq::transform(detail::unit_motion(motor_r), v);
}
template <class T>
[[nodiscard]] dualq::line<T> transform(const multivector<T>& motor_r, const dualq::line<T>& l) noexcept {
  return dualq::transform(detail::unit_motion(motor_r), l);
}
template <class T>
[[nodiscard]] dualq::plane<T> transform(const multivector<T>& motor_r, const dualq::plane<T>& p) noexcept {
  return dualq::transform(detail::unit_motion(motor_r), p);
}

// ---- perspective and pseudo-perspective (Goldman Part II §3 §3, Goldman §1.7) ----------------------------------
namespace detail {
/// The largest |coefficient| stored in x (NaN if one is NaN).
template <class T>
[[nodiscard]] T largest_coefficient(const multivector<T>& x) noexcept {
  T largest = T(0);
  for (const auto& c : x.coefficients)
    for (int k = c.lowest; k <= c.highest; ++k) {
      const T a = std::fabs(c.coefficient(k));
      if (!(a <= largest)) largest = a;
    }
  return largest;
}
/// Whether every stored coefficient of x is a finite number (no NaN, no ±∞).
template <class T>
[[nodiscard]] bool all_coefficients_finite(const multivector<T>& x) noexcept {
  for (const auto& c : x.coefficients)
    for (int k = c.lowest; k <= c.highest; ++k)
      if (!std::isfinite(c.coefficient(k))) return false;
  return true;
}
/// Pseudo(X) for the checked map of dualq::perspective<T> (unit N, height h, foot F), or empty
/// when X or a step has an infinite (1/ε) part or the image is not representable.
template <class T>
[[nodiscard]] std::optional<multivector<T>> pseudo_image(const dualq::perspective<T>& map, const multivector<T>& x) noexcept {
  // X with an infinite (1/ε) part is no finite element; its products would leave the window.
  if (!try_standard_part(x)) return std::nullopt;
  // The sandwiches multiply coordinates pairwise: beyond √max/16 a product overflows and the
  // ∞ − ∞ = NaN terms would not cancel. Such inputs have no representable image here.
  const T limit = std::sqrt(std::numeric_limits<T>::max()) / T(16);
  const vec3<T> shear = map.screen().normal / map.height();
  if (!(largest_coefficient(x) <= limit) || !(max_abs(map.foot()) <= limit) || !(max_abs(shear) <= limit))
    return std::nullopt;
  const auto moved = try_standard_part(clifford::sandwich(translator(-map.foot()), x));
  if (!moved) return std::nullopt;
  const auto sheared = try_standard_part(clifford::sandwich(translator(shear), dual_of(*moved)));
  if (!sheared) return std::nullopt;
  const auto result = try_standard_part(clifford::sandwich(translator(map.foot()), dual_of(*sheared)));
  if (!result || !all_coefficients_finite(*result)) return std::nullopt;
  return result;
}
}  // namespace detail

/// The pseudo-perspective for the eye E and the perspective plane S (Goldman Part II §3 §3, 1.7.4):
///   Pseudo(X) = T_F D(T_{N/h} D(T̃_F X T_F) T̃_{N/h}) T̃_F
/// with point-model translators, the combinatorial D, unit N, h = (E − Q)·N and the foot
/// F = E − hN. Each step keeps the standard part (exact). On points it is the
/// 4x4 matrix M_pseudo/h: fixes S pointwise, sends E to infinity. Empty exactly when
/// dualq::perspective<T>::try_pseudo is (h = 0 to working precision: eye on S; S has a zero
/// normal), when X or a step has an infinite (1/ε) part (X is not a finite element, e.g. P·P),
/// and when the image is not representable (a coordinate of X, of the foot F or of N/h
/// beyond √max/16, whose products in the sandwiches would overflow).
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_pseudo_perspective(const vec3<T>& eye, const dualq::plane<T>& s, const multivector<T>& x) noexcept {
  const auto map = dualq::perspective<T>::try_pseudo(eye, s);
  if (!map) return std::nullopt;
  return detail::pseudo_image(*map, x);
}
/// The pseudo-perspective (see try_pseudo_perspective). Precondition: the eye is not on S and
/// S has a normal (asserted; if the handler returns, yields X's standard part).
template <class T>
[[nodiscard]] multivector<T> pseudo_perspective(const vec3<T>& eye, const dualq::plane<T>& s, const multivector<T>& x) noexcept {
  const auto r = try_pseudo_perspective(eye, s, x);
  DUALQ_ASSERT(r.has_value(), "point_model::pseudo_perspective: the eye lies on the perspective plane");
  return r ? *r : standard_part(x);
}
/// The perspective projection from E onto S (Goldman Part II §3 §3, 1.7.3): the orthogonal projection
/// onto S of the pseudo-perspective, (Y − V Y V)/2 with Y = Pseudo(P) and V = reflector(S).
/// On points: (hP − bE)/(h − b); a point on the vanishing plane gives mass 0 (a direction),
/// P = E gives zero. Empty when h = 0 or S has a zero normal.
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_perspective(const vec3<T>& eye, const dualq::plane<T>& s, const multivector<T>& x) noexcept {
  const auto map = dualq::perspective<T>::try_projection(eye, s);
  if (!map) return std::nullopt;
  const auto y = detail::pseudo_image(*map, x);
  if (!y) return std::nullopt;
  return orthogonal_projection(reflector(map->screen()), *y);  // perspective<T>'s unit screen
}
/// The perspective projection (see try_perspective). Precondition: the eye is not on S
/// (asserted; if the handler returns, yields X's standard part).
template <class T>
[[nodiscard]] multivector<T> perspective(const vec3<T>& eye, const dualq::plane<T>& s, const multivector<T>& x) noexcept {
  const auto r = try_perspective(eye, s, x);
  DUALQ_ASSERT(r.has_value(), "point_model::perspective: the eye lies on the perspective plane");
  return r ? *r : standard_part(x);
}

/// The same with the plane S given by a point `through` on it and its normal (the signature of
/// plane_model::try_pseudo_perspective): S = (N; −N·Q).
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_pseudo_perspective(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal, const multivector<T>& x) noexcept {
  return try_pseudo_perspective(eye, dualq::detail::perspective_screen_through(through, normal), x);
}
template <class T>
[[nodiscard]] multivector<T> pseudo_perspective(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal, const multivector<T>& x) noexcept {
  return pseudo_perspective(eye, dualq::detail::perspective_screen_through(through, normal), x);
}
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_perspective(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal, const multivector<T>& x) noexcept {
  return try_perspective(eye, dualq::detail::perspective_screen_through(through, normal), x);
}
template <class T>
[[nodiscard]] multivector<T> perspective(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal, const multivector<T>& x) noexcept {
  return perspective(eye, dualq::detail::perspective_screen_through(through, normal), x);
}

// ---- maps to and from the plane model (Goldman Part II §3 §4–6) ---------------------------------------------
/// A point-model rotor as the plane-model rotor of the same motion, through the dual
/// quaternion: φ(χ⁻¹(R)) = plane_model::from_dual_quaternion(to_dual_quaternion(R)), with
/// φ: O ↦ 1, i, j, k ↦ −e23, −e31, −e12, ε ↦ −e0123 (Goldman Part II §2.1). It is R with the ε of its
/// e0-blades removed. Precondition: R is a rotor (asserted).
template <class T>
[[nodiscard]] constexpr clifford::pga<T> motor_to_plane_model(const multivector<T>& r) noexcept {
  return plane_model::from_dual_quaternion(to_dual_quaternion(r));
}
/// A plane-model rotor (even multivector) as the point-model rotor χ(φ⁻¹(M)); odd parts of M
/// are ignored.
template <class T>
[[nodiscard]] constexpr multivector<T> motor_from_plane_model(const clifford::pga<T>& m) noexcept {
  return from_dual_quaternion(plane_model::to_dual_quaternion(m));
}

}  // namespace dualq::point_model
