// dualq/clifford/plane_model.hpp — the plane model Cl(3,0,1) (Goldman Part II ch. 2):
// planes are vectors, lines are bivectors, points are trivectors, and every rigid motion,
// reflection and perspective is a product in one algebra.
//
//   metric      e0² = 0, e1² = e2² = e3² = 1                                 (Goldman Part II §2.1)
//   plane       (N; d)  ↦  N1e1 + N2e2 + N3e3 + d e0                         (Goldman Part II §2.2)
//   point       (p; m)  ↦  m e123 − p1e023 + p2e013 − p3e012                  (Goldman Part II §2.2)
//   line        (v, m)  ↦  v1e23 + v2e31 + v3e12 + m1e01 + m2e02 + m3e03       (Goldman Part II §2.3)
//   motion      X ↦ R X R̃ for every grade, R = φ(q̂)                           (Goldman Part II §3)
//   intersect ∧, join P ∨ Q = P & Q (the regressive product)                   (Goldman Part II §2.3–2.4)
//
// Storage is the engine's bitmask order; e31 = −e13 (so a line's e13 coefficient is −v2).
// The generic layer works on clifford::pga<T> (16 coefficients); the typed layer (the
// dualq::point / plane / line element types and plane_model::motor_value) has closed forms
// for the hot operations — those of motion.hpp and geometry.hpp, reached through the
// isomorphism φ (only sign flips and reorders) — each tested against the generic layer.
// The verbs are the dual-quaternion ones: transform, intersect, join, on, distance.
//
// Composition reads right to left as the book writes it: sandwich(b * a, X) applies a
// first, then b; the same holds for reflector(b) * reflector(a) and motor products.
#pragma once

#include <cmath>
#include <optional>

#include "../config.hpp"
#include "../dual_quaternion.hpp"
#include "../elements.hpp"
#include "../geometry.hpp"
#include "../motion.hpp"
#include "../perspective.hpp"
#include "../quaternion.hpp"
#include "../vec3.hpp"
#include "algebra.hpp"

namespace dualq::plane_model {

/// A multivector of Cl(3,0,1) with coefficients T.
template <class T> using multivector = clifford::pga<T>;

namespace blade = clifford::blade4;

// =========================================================================================
// The isomorphisms with dual quaternions (Goldman Part II §2.1–2.3)
// =========================================================================================

/// φ: dual quaternions → the even subalgebra, an algebra isomorphism    (Goldman Part II §2.1)
///   O ↦ 1, i, j, k ↦ −e23, −e31, −e12, ε ↦ −e0123, εi, εj, εk ↦ −e01, −e02, −e03.
/// φ(p̂q̂) = φ(p̂)φ(q̂); q̂* ↦ reverse, q̂̄ ↦ (e0 ↦ −e0), q̂† ↦ both.
template <class T>
[[nodiscard]] constexpr multivector<T> from_dual_quaternion(const dual_quaternion<T>& q) noexcept {
  multivector<T> r;
  r[blade::scalar] = q.real.w;
  r[blade::e23] = -q.real.x;
  r[blade::e13] = q.real.y;  // −e31 = +e13
  r[blade::e12] = -q.real.z;
  r[blade::e0123] = -q.dual.w;
  r[blade::e01] = -q.dual.x;
  r[blade::e02] = -q.dual.y;
  r[blade::e03] = -q.dual.z;
  return r;
}

/// φ⁻¹ on the even part of X (odd coefficients are ignored)               (Goldman Part II §2.1)
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> to_dual_quaternion(const multivector<T>& x) noexcept {
  return {{x[blade::scalar], -x[blade::e23], x[blade::e13], -x[blade::e12]},
          {-x[blade::e0123], -x[blade::e01], -x[blade::e02], -x[blade::e03]}};
}

/// ψ(X) = φ(X) e123: dual-quaternion points, vectors and planes → odd elements. Equivariant:
/// φ(q̂) ψ(X) φ(q̂)~ = ψ(q̂ X q̂†)                                            (Goldman Part II §2.2)
template <class T>
[[nodiscard]] constexpr multivector<T> odd_from_dual_quaternion(const dual_quaternion<T>& x) noexcept {
  return from_dual_quaternion(x) * multivector<T>::blade(blade::e123);
}

/// ψ⁻¹(X) = φ⁻¹(X e123⁻¹), e123⁻¹ = −e123 (even coefficients of X are ignored) (Goldman Part II §2.2)
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> odd_to_dual_quaternion(const multivector<T>& x) noexcept {
  return to_dual_quaternion(clifford::odd_part(x) * multivector<T>::blade(blade::e123, T(-1)));
}

/// λ(L) = −φ(L): dual-quaternion lines v + εm → bivectors. Equivariant:
/// φ(q̂) λ(L) φ(q̂)~ = λ(q̂ L q̂*)                                             (Goldman Part II §2.3)
template <class T>
[[nodiscard]] constexpr multivector<T> line_from_dual_quaternion(const dual_quaternion<T>& l) noexcept {
  return -from_dual_quaternion(l);
}

/// λ⁻¹(B) = φ⁻¹(−B)                                                          (Goldman Part II §2.3)
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> line_to_dual_quaternion(const multivector<T>& b) noexcept {
  return to_dual_quaternion(-b);
}

/// The automorphism e0 ↦ −e0, the image of the dual conjugate q̂̄         (Goldman Part II §2.1)
template <class T>
[[nodiscard]] constexpr multivector<T> flip_e0(const multivector<T>& x) noexcept { return clifford::flip_basis_vector(x, 0); }

// =========================================================================================
// Elements (Goldman Part II §2.2–2.3)
// =========================================================================================

/// The plane N·x + d = 0 as the vector N1e1 + N2e2 + N3e3 + d e0          (Goldman Part II §2.2)
template <class T>
[[nodiscard]] constexpr multivector<T> plane(const vec3<T>& normal, T offset) noexcept {
  multivector<T> r;
  r[blade::e0] = offset;
  r[blade::e1] = normal.x;
  r[blade::e2] = normal.y;
  r[blade::e3] = normal.z;
  return r;
}

/// The point p (mass 1): e123 − p1e023 + p2e013 − p3e012                  (Goldman Part II §2.2)
template <class T>
[[nodiscard]] constexpr multivector<T> point(const vec3<T>& position) noexcept {
  multivector<T> r;
  r[blade::e123] = T(1);
  r[blade::e023] = -position.x;
  r[blade::e013] = position.y;
  r[blade::e012] = -position.z;
  return r;
}

/// The vector (direction, point at infinity) v: −v1e023 + v2e013 − v3e012, no e123 part
/// (Goldman Part II §2.2)
template <class T>
[[nodiscard]] constexpr multivector<T> vector(const vec3<T>& v) noexcept {
  multivector<T> r = point(v);
  r[blade::e123] = T(0);
  return r;
}

/// The line with direction v and moment m (Plücker, m = p × v):
/// v1e23 + v2e31 + v3e12 + m1e01 + m2e02 + m3e03                           (Goldman Part II §2.3)
template <class T>
[[nodiscard]] constexpr multivector<T> line(const vec3<T>& direction, const vec3<T>& moment) noexcept {
  multivector<T> r;
  r[blade::e23] = direction.x;
  r[blade::e13] = -direction.y;  // v2 e31 = −v2 e13
  r[blade::e12] = direction.z;
  r[blade::e01] = moment.x;
  r[blade::e02] = moment.y;
  r[blade::e03] = moment.z;
  return r;
}

/// The mass-point (p; m) as m e123 − p1e023 + p2e013 − p3e012 (p the weighted position).
template <class T>
[[nodiscard]] constexpr multivector<T> embed(const dualq::point<T>& x) noexcept {
  multivector<T> r = vector(x.weighted_position);
  r[blade::e123] = x.mass;
  return r;
}
/// The vector v (a point at infinity).
template <class T> [[nodiscard]] constexpr multivector<T> embed(const vec3<T>& v) noexcept { return vector(v); }
/// The plane (N; d).
template <class T> [[nodiscard]] constexpr multivector<T> embed(const dualq::plane<T>& a) noexcept { return plane(a.normal, a.offset); }
/// The line (v, m).
template <class T> [[nodiscard]] constexpr multivector<T> embed(const dualq::line<T>& l) noexcept { return line(l.direction, l.moment); }

/// The builders for dualq's element types (the same names as point_model): the mass-point
/// (p; m), the plane (N; d), the line (v, m) — equal to embed(x).
template <class T> [[nodiscard]] constexpr multivector<T> point(const dualq::point<T>& x) noexcept { return plane_model::embed(x); }
template <class T> [[nodiscard]] constexpr multivector<T> plane(const dualq::plane<T>& a) noexcept { return plane_model::embed(a); }
template <class T> [[nodiscard]] constexpr multivector<T> line(const dualq::line<T>& l) noexcept { return plane_model::embed(l); }

/// The grade-3 part read as a mass-point (p; m): m = X_e123, p = (−X_e023, X_e013, −X_e012).
template <class T>
[[nodiscard]] constexpr dualq::point<T> extract_point(const multivector<T>& x) noexcept {
  return {{-x[blade::e023], x[blade::e013], -x[blade::e012]}, x[blade::e123]};
}
/// The grade-3 weighted position (−X_e023, X_e013, −X_e012) (the vector of a direction).
template <class T>
[[nodiscard]] constexpr vec3<T> extract_vector(const multivector<T>& x) noexcept { return extract_point(x).weighted_position; }
/// The grade-1 part read as the plane (N; d) = ((X_e1, X_e2, X_e3); X_e0).
template <class T>
[[nodiscard]] constexpr dualq::plane<T> extract_plane(const multivector<T>& x) noexcept {
  return {{x[blade::e1], x[blade::e2], x[blade::e3]}, x[blade::e0]};
}
/// The grade-2 part read as the line (v, m) = ((X_e23, X_e31, X_e12), (X_e01, X_e02, X_e03)).
template <class T>
[[nodiscard]] constexpr dualq::line<T> extract_line(const multivector<T>& x) noexcept {
  return {{x[blade::e23], -x[blade::e13], x[blade::e12]}, {x[blade::e01], x[blade::e02], x[blade::e03]}};
}

// =========================================================================================
// Meet, join, incidence, distances (Goldman Part II §2.2–2.4)
// =========================================================================================

/// The Goldman duality D of Goldman Part II §2.4 (e0↔e123, e1↔e032, e2↔e013, e3↔e021, e01↔e23,
/// e02↔e31, e03↔e12, 1↔−e0123): points ↔ planes, (v, m) ↔ (m, v) on lines. An involution; the
/// image of dualq::dual_of (D(q0 + εq1) = q1 + εq0, Goldman §1.3.4) on the elements.
template <class T> [[nodiscard]] constexpr multivector<T> dual_of(const multivector<T>& x) noexcept { return clifford::dual(x); }

/// The intersection (meet) a ∧ b: two planes give their line, a line and a plane give their
/// point, three planes a ∧ b ∧ c their point                             (Goldman Part II §2.2–2.3)
template <class T> [[nodiscard]] constexpr multivector<T> intersect(const multivector<T>& a, const multivector<T>& b) noexcept { return a ^ b; }

/// The join P ∨ Q, the regressive product P & Q: two points give the line P → Q (v = q − p,
/// m = p × q for unit masses), a point and a line (either order) the plane through them
/// oriented by the right-hand rule — for L through a then b, the plane a → b → p, N = m + v × p,
/// d = −m·p, as dualq::join(P, L) and the plane of three points (Goldman §1.3.2). By the duality,
/// P ∨ Q = D(D(P) ∧ D(Q)) for two points, while D(D(P) ∧ D(L)) = −(P ∨ L): the duality
/// formula of Goldman Part II §2.4 gives a point and a line the opposite orientation.
template <class T>
[[nodiscard]] constexpr multivector<T> join(const multivector<T>& p, const multivector<T>& q) noexcept { return p & q; }

/// a ∧ P = (N·p + d m) e0123 for a plane a and a point P: the e0123 coefficient (Goldman Part II §2.2)
template <class T>
[[nodiscard]] constexpr T incidence(const multivector<T>& a, const multivector<T>& p) noexcept { return (a ^ p)[blade::e0123]; }

/// Whether X lies on Y, the relation chosen by the grades: the point X (grade 3) on the plane
/// Y (grade 1) or on the line Y (grade 2), or the line X in the plane Y. The test of
/// dualq::on on the elements read back (extract_point, extract_line, extract_plane), whose
/// book forms here are a ∧ P = 0, D(P) ∧ D(L) = 0 and L ∧ a = 0 (Goldman Part II §2.2–2.3,
/// Goldman §1.3.2–1.3.3). False for any other pair of grades (a zero or mixed X or Y).
template <class T>
[[nodiscard]] bool on(const multivector<T>& x, const multivector<T>& y, T tol = default_tolerance<T>) noexcept {
  const int gx = clifford::homogeneous_grade(x), gy = clifford::homogeneous_grade(y);
  if (gx == 3 && gy == 1) return dualq::on(extract_point(x), extract_plane(y), tol);
  if (gx == 3 && gy == 2) return dualq::on(extract_point(x), extract_line(y), tol);
  if (gx == 2 && gy == 1) return dualq::on(extract_line(x), extract_plane(y), tol);
  return false;
}

/// L1 ∧ L2 = (v1·m2 + v2·m1) e0123 (the reciprocal product): the e0123 coefficient (Goldman Part II §2.3)
template <class T>
[[nodiscard]] constexpr T reciprocal_product(const multivector<T>& l1, const multivector<T>& l2) noexcept { return (l1 ^ l2)[blade::e0123]; }

/// Whether two lines are coplanar: |L1 ∧ L2| ≤ tol                            (Goldman Part II §2.3)
template <class T>
[[nodiscard]] bool lines_coplanar(const multivector<T>& l1, const multivector<T>& l2, T tol = default_tolerance<T>) noexcept {
  return std::fabs(reciprocal_product(l1, l2)) <= tol;
}

/// Whether a bivector B is a line: B ∧ B = 2(v·m) e0123 = 0 (|coefficient| ≤ tol)  (Goldman Part II §2.3)
template <class T>
[[nodiscard]] bool is_line(const multivector<T>& b, T tol = default_tolerance<T>) noexcept {
  return std::fabs((b ^ b)[blade::e0123]) <= tol;
}

/// The distance of dualq::try_distance between the point X (grade 3) and Y, chosen by the
/// grade of Y: another point (|v| of X ∨ Y over the masses), a line (|N| of X ∨ Y over the
/// mass and |v|) or a plane (signed, (a ∧ X)/(|N| m)); X and Y may be exchanged
/// (Goldman Part II §2.3, Goldman §1.3.1–1.3.3). Empty when a mass is 0, the line has v = 0, the
/// plane N = 0, the distance is not representable, or the grades are no such pair.
template <class T>
[[nodiscard]] std::optional<T> try_distance(const multivector<T>& x, const multivector<T>& y) noexcept {
  const int gx = clifford::homogeneous_grade(x), gy = clifford::homogeneous_grade(y);
  if (gx != 3 && gy == 3) return try_distance(y, x);
  if (gx != 3) return std::nullopt;
  if (gy == 3) return dualq::try_distance(extract_point(x), extract_point(y));
  if (gy == 2) return dualq::try_distance(extract_point(x), extract_line(y));
  if (gy == 1) return dualq::try_distance(extract_point(x), extract_plane(y));
  return std::nullopt;
}
/// The distance between X and Y (see try_distance). Precondition: as there (asserted; yields
/// 0 if the handler returns).
template <class T>
[[nodiscard]] T distance(const multivector<T>& x, const multivector<T>& y) noexcept {
  const std::optional<T> r = try_distance(x, y);
  DUALQ_ASSERT(r.has_value(), "plane_model::distance: a mass, line direction or plane normal is 0, or no point among the two");
  return r ? *r : T(0);
}

/// a · b = N1 · N2 for planes: the cosine of the dihedral angle for unit normals (Goldman Part II §2.3)
template <class T>
[[nodiscard]] constexpr T plane_dot(const multivector<T>& a, const multivector<T>& b) noexcept { return (a | b)[blade::scalar]; }

// =========================================================================================
// Rotors, motors, reflectors (Goldman Part II §3)
// =========================================================================================

// The action of a rotor or motor R on every grade is the sandwich X ↦ R X R̃ of the engine,
// clifford::sandwich(R, X) (Goldman Part II §3); transform(R, X) below is its closed form.

/// The translator by t: φ(O + εt/2) = 1 − ½(t1e01 + t2e02 + t3e03) = 1 − e0 t/2. Moves
/// points by +t                                                               (Goldman Part II §3)
template <class T>
[[nodiscard]] constexpr multivector<T> translator(const vec3<T>& t) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::translation(t));
}

/// The rotor by `angle` about `axis` through O (axis ≠ 0, normalized here):
/// cos(θ/2) − sin(θ/2)(u1e23 + u2e31 + u3e12) = φ(cos(θ/2) + sin(θ/2)u)     (Goldman Part II §3)
/// = φ(dual_quaternion::rotation(angle, axis)). Precondition: axis ≠ 0 (asserted by
/// quaternion::rotation; the identity if the handler returns).
template <class T>
[[nodiscard]] multivector<T> rotor(T angle, const vec3<T>& axis) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::rotation(angle, axis));
}

/// The rotor by `angle` about the line `axis` (direction ≠ 0, any length):
/// exp(−(θ/2) λ(L̂)) = cos(θ/2) − sin(θ/2) λ(L̂), L̂ = (v, m)/|v|             (Goldman Part II §3)
/// Precondition: axis.direction ≠ 0 (asserted; the identity if the handler returns).
/// (It is the image of dual_quaternion::rotation(angle, axis), which divides the line by |v|
/// before scaling, so a subnormal direction cannot overflow sin(θ/2)/|v|.)
template <class T>
[[nodiscard]] multivector<T> rotor(T angle, const dualq::line<T>& axis) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::rotation(angle, axis));
}

/// The motor of the screw motion: rotation by `angle` about `axis` and translation by
/// `distance` along its unit direction: φ(cos(θ̂/2) + sin(θ̂/2) L̂), θ̂ = θ + εd  (Goldman Part II §3, 1.4.3)
/// Precondition: axis.direction ≠ 0 (asserted; the identity if the handler returns).
template <class T>
[[nodiscard]] multivector<T> motor(T angle, T distance, const dualq::line<T>& axis) noexcept {
  return from_dual_quaternion(dual_quaternion<T>::screw(angle, distance, axis));
}

/// The motor R = φ(q̂) applied to every grade in closed form, through the isomorphism: the
/// point, line and plane parts of X are read back as dualq's elements, moved by
/// dualq::transform(q̂, ·) (motion.hpp, Goldman §1.4.1) and embedded again; the scalar and e0123
/// parts are kept. Equals clifford::sandwich(R, X) for a unit motor R (tested), since
/// φ(q̂) ψ(X) φ(q̂)~ = ψ(q̂ X q̂†) and φ(q̂) λ(L) φ(q̂)~ = λ(q̂ L q̂*) (Goldman Part II §2.2–2.3).
/// Precondition: R unit when X has a line part (asserted by transform of lines).
template <class T>
[[nodiscard]] multivector<T> transform(const multivector<T>& motor_r, const multivector<T>& x) noexcept {
  const dual_quaternion<T> q = to_dual_quaternion(motor_r);
  multivector<T> r = plane_model::embed(dualq::transform(q, extract_plane(x))) + plane_model::embed(dualq::transform(q, extract_point(x)));
  if (!(clifford::grade(x, 2) == multivector<T>::zero())) r = r + plane_model::embed(dualq::transform(q, extract_line(x)));
  r[blade::scalar] = x[blade::scalar];
  r[blade::e0123] = x[blade::e0123];
  return r;
}

/// The reflector of the plane a: a/|N| (a unit plane). Empty when N = 0 (the plane at
/// infinity is no mirror)                                                      (Goldman Part II §3)
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_reflector(const multivector<T>& a) noexcept {
  const std::optional<dualq::plane<T>> unit = dualq::try_normalize(extract_plane(a));
  if (!unit) return std::nullopt;
  return plane_model::embed(*unit);
}
/// The reflector a/|N| of the plane a. Precondition: N ≠ 0 (asserted; returns a unchanged).
template <class T>
[[nodiscard]] multivector<T> reflector(const multivector<T>& a) noexcept {
  const std::optional<multivector<T>> r = try_reflector(a);
  DUALQ_ASSERT(r.has_value(), "plane_model::reflector: plane with zero normal");
  return r ? *r : a;
}
/// The reflector of the plane (N; d).
template <class T>
[[nodiscard]] multivector<T> reflector(const dualq::plane<T>& a) noexcept { return reflector(plane_model::embed(a)); }

/// The mirror image of X in the plane a (normalized here), with the sign table of Goldman Part II §3
/// that keeps the DQ orientations:
///   grade 1 (plane) −aXa,  grade 2 (line) −aXa,  grade 3 (point) +aXa;
/// grade 0 is kept (+aXa) and grade 4 −aXa keeps e0123 (a choice; no geometry lives there).
/// Composition: reflect in a, then in b is the rotor b a (acting by sandwich).
/// Precondition: N ≠ 0 (asserted; X unchanged if the handler returns).
template <class T>
[[nodiscard]] multivector<T> reflect(const multivector<T>& a, const multivector<T>& x) noexcept {
  const std::optional<multivector<T>> r = try_reflector(a);
  DUALQ_ASSERT(r.has_value(), "plane_model::reflect: plane with zero normal");
  if (!r) return x;
  const multivector<T> image = *r * x * *r;
  multivector<T> out;
  for (unsigned i = 0; i < multivector<T>::blade_count; ++i) {
    const int k = multivector<T>::grade_of(i);
    out[i] = (k == 0 || k == 3) ? image[i] : -image[i];
  }
  return out;
}

/// Orthogonal projection of the point P onto the plane a (normalized here): (P + aPa)/2.
/// Keeps the mass. Precondition: N ≠ 0 (asserted; P unchanged)               (Goldman Part II §3)
template <class T>
[[nodiscard]] multivector<T> orthogonal_projection(const multivector<T>& a, const multivector<T>& p) noexcept {
  const std::optional<multivector<T>> r = try_reflector(a);
  DUALQ_ASSERT(r.has_value(), "plane_model::orthogonal_projection: plane with zero normal");
  if (!r) return p;
  return T(0.5) * (p + *r * p * *r);
}

// =========================================================================================
// Perspective and pseudo-perspective (Goldman Part II §3, Goldman §1.7)
// =========================================================================================

namespace detail {
/// Pseudo(X) for the checked map of dualq::perspective<T> (its unit normal N, height h and foot
/// F), or empty when the image is not representable.
template <class T>
[[nodiscard]] std::optional<multivector<T>> pseudo_image(const dualq::perspective<T>& map, const multivector<T>& x) noexcept {
  const multivector<T> to_foot = translator(map.foot()), shear = translator((T(1) / map.height()) * map.screen().normal);
  const multivector<T> y = clifford::reverse(to_foot) * x * to_foot;  // translate by −F
  const multivector<T> z = clifford::dual(clifford::sandwich(shear, clifford::dual(y)));
  const multivector<T> result = clifford::sandwich(to_foot, z);
  for (const T c : result.coefficients)
    if (!std::isfinite(c)) return std::nullopt;  // an image beyond the range of T
  return result;
}
}  // namespace detail

/// Pseudo-perspective from the eye E onto the plane S through Q with normal N (normalized
/// here), on any element X (points in practice):
///   Pseudo(X) = T_F D(T_{N/h} D(T̃_F X T_F) T̃_{N/h}) T̃_F,
///   h = (E − Q)·N (eye height, ≠ 0), F = E − hN (the foot of the eye on S).
/// On mass-points it is the matrix M_pseudo/h of Goldman §1.7.4: fixes S, sends E to infinity.
/// The map (unit N, h, F, and the rule "the eye lies on S") is dualq::perspective<T>'s: empty
/// exactly when perspective<T>::try_pseudo is (h = 0 to working precision: eye on S; N = 0;
/// a non-finite input; 1/h overflows), and when the image is not representable.
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_pseudo_perspective(const vec3<T>& eye, const vec3<T>& through,
                                                                   const vec3<T>& normal, const multivector<T>& x) noexcept {
  const auto map = dualq::perspective<T>::try_pseudo(eye, through, normal);
  if (!map) return std::nullopt;
  return detail::pseudo_image(*map, x);
}
/// Pseudo-perspective (see try_pseudo_perspective). Precondition: h ≠ 0, N ≠ 0 (asserted;
/// X unchanged if the handler returns).
template <class T>
[[nodiscard]] multivector<T> pseudo_perspective(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal,
                                                const multivector<T>& x) noexcept {
  const std::optional<multivector<T>> r = try_pseudo_perspective(eye, through, normal, x);
  DUALQ_ASSERT(r.has_value(), "plane_model::pseudo_perspective: eye on the plane or zero normal");
  return r ? *r : x;
}

/// Perspective projection of the point P from E onto S: the orthogonal projection onto S
/// of Pseudo(P), (Y + sYs)/2 with s = N·e − (N·Q)e0 unit. On mass-points it is M_persp/h of
/// Goldman §1.7.3; a point on the plane through E parallel to S gets mass 0 (a vanishing
/// direction, not divided), and P = E gives 0. Empty exactly when
/// dualq::perspective<T>::try_projection is (the same rule as try_pseudo_perspective).
template <class T>
[[nodiscard]] std::optional<multivector<T>> try_perspective(const vec3<T>& eye, const vec3<T>& through,
                                                            const vec3<T>& normal, const multivector<T>& p) noexcept {
  const auto map = dualq::perspective<T>::try_projection(eye, through, normal);
  if (!map) return std::nullopt;
  const std::optional<multivector<T>> y = detail::pseudo_image(*map, p);
  if (!y) return std::nullopt;
  const multivector<T> s = plane_model::embed(map->screen());  // unit: perspective<T>'s screen
  return T(0.5) * (*y + s * *y * s);
}
/// Perspective (see try_perspective). Precondition: h ≠ 0, N ≠ 0 (asserted; P unchanged).
template <class T>
[[nodiscard]] multivector<T> perspective(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal,
                                         const multivector<T>& p) noexcept {
  const std::optional<multivector<T>> r = try_perspective(eye, through, normal, p);
  DUALQ_ASSERT(r.has_value(), "plane_model::perspective: eye on the plane or zero normal");
  return r ? *r : p;
}

// =========================================================================================
// Typed fast paths: grade-specific values and closed forms (Goldman Part II §5–6 trade-off)
// =========================================================================================
// Planes, points and lines use dualq's element types (plane<T>, point<T>, line<T>), whose
// fields are exactly the plane-model coefficients listed at the top of this file. A motor
// (even element) has its own type. Each closed form below is motion.hpp's, equal to the
// generic sandwich on the embedded values (tests/test_plane_model.cpp) at a fraction of its cost.

/// An even element s + b1e23 + b2e31 + b3e12 + t1e01 + t2e02 + t3e03 + p e0123 of Cl(3,0,1):
/// a motor when it is φ of a unit dual quaternion (s, b, t, p need not be normalized).
template <class T>
struct motor_value {
  T scalar = T(1);                     ///< coefficient of 1
  vec3<T> bivector = vec3<T>::zero();  ///< coefficients of e23, e31, e12
  vec3<T> ideal = vec3<T>::zero();     ///< coefficients of e01, e02, e03
  T pseudoscalar = T(0);               ///< coefficient of e0123

  [[nodiscard]] static constexpr motor_value identity() noexcept { return {}; }
  /// The even part of X.
  [[nodiscard]] static constexpr motor_value from_multivector(const multivector<T>& x) noexcept {
    return {x[blade::scalar], {x[blade::e23], -x[blade::e13], x[blade::e12]}, {x[blade::e01], x[blade::e02], x[blade::e03]}, x[blade::e0123]};
  }
  /// φ(q̂) (Goldman Part II §2.1): s = q0.w, b = −vec q0, t = −vec q1, p = −q1.w.
  [[nodiscard]] static constexpr motor_value from_dual_quaternion(const dual_quaternion<T>& q) noexcept {
    return {q.real.w, -q.real.vector(), -q.dual.vector(), -q.dual.w};
  }
  [[nodiscard]] constexpr multivector<T> to_multivector() const noexcept {
    multivector<T> r;
    r[blade::scalar] = scalar;
    r[blade::e23] = bivector.x;
    r[blade::e13] = -bivector.y;
    r[blade::e12] = bivector.z;
    r[blade::e01] = ideal.x;
    r[blade::e02] = ideal.y;
    r[blade::e03] = ideal.z;
    r[blade::e0123] = pseudoscalar;
    return r;
  }
  /// φ⁻¹ (Goldman Part II §2.1).
  [[nodiscard]] constexpr dual_quaternion<T> to_dual_quaternion() const noexcept {
    return {quaternion<T>::from_parts(scalar, -bivector), quaternion<T>::from_parts(-pseudoscalar, -ideal)};
  }
};

/// The product a b of two even elements, the motor that applies b first, then a: the
/// closed form of the geometric product on the 8 even coefficients, equal to
/// φ(φ⁻¹(a) φ⁻¹(b)) (the DQ product, about 48 multiplications; Goldman Part II §2.1).
template <class T>
[[nodiscard]] constexpr motor_value<T> operator*(const motor_value<T>& a, const motor_value<T>& b) noexcept {
  // With q0 = (s, −B), q1 = (−p, −t):  (a0 + εa1)(b0 + εb1) = a0b0 + ε(a0b1 + a1b0).
  // Real: (sa sb − Ba·Bb) − (sa Bb + sb Ba) + Ba×Bb  (as −B)  ⇒  B' = sa Bb + sb Ba − Ba×Bb.
  const T s = a.scalar * b.scalar - dot(a.bivector, b.bivector);
  const vec3<T> bv = a.scalar * b.bivector + b.scalar * a.bivector - cross(a.bivector, b.bivector);
  // Dual: a0 b1 + a1 b0 with a0 = (sa, −Ba), b1 = (−pb, −tb), a1 = (−pa, −ta), b0 = (sb, −Bb).
  //   scalar: −sa pb − Ba·tb − pa sb − ta·Bb            ⇒  p' = sa pb + pa sb + Ba·tb + ta·Bb
  //   vector: −sa tb + pb Ba + Ba×tb + pa Bb − sb ta + ta×Bb  ⇒  t' = −(that)
  const T p = a.scalar * b.pseudoscalar + a.pseudoscalar * b.scalar + dot(a.bivector, b.ideal) + dot(a.ideal, b.bivector);
  const vec3<T> t = a.scalar * b.ideal + b.scalar * a.ideal - b.pseudoscalar * a.bivector - a.pseudoscalar * b.bivector -
                    cross(a.bivector, b.ideal) - cross(a.ideal, b.bivector);
  return {s, bv, t, p};
}

template <class T>
[[nodiscard]] constexpr bool operator==(const motor_value<T>& a, const motor_value<T>& b) noexcept {
  return a.scalar == b.scalar && a.bivector == b.bivector && a.ideal == b.ideal && a.pseudoscalar == b.pseudoscalar;
}
template <class T>
[[nodiscard]] constexpr bool operator!=(const motor_value<T>& a, const motor_value<T>& b) noexcept { return !(a == b); }

/// Reverse M̃ of an even element: the bivector parts change sign (φ of q̂*).
template <class T>
[[nodiscard]] constexpr motor_value<T> reverse(const motor_value<T>& m) noexcept { return {m.scalar, -m.bivector, -m.ideal, m.pseudoscalar}; }

/// M X M̃ for a mass-point, a vector, a plane or a line X, in the closed forms of motion.hpp:
/// dualq::transform(φ⁻¹(M), X) (Goldman §1.4.1, 1.4.4, 1.4.5), since φ is an isomorphism and the
/// element types hold exactly the plane-model coefficients (Goldman Part II §2.2–2.3). Any even M
/// for points, vectors and planes (the sandwich is quadratic in M: a non-unit M scales the
/// mass by |q0|²); M unit for lines (asserted by dualq::transform).
template <class T>
[[nodiscard]] constexpr dualq::point<T> transform(const motor_value<T>& motor, const dualq::point<T>& x) noexcept {
  return dualq::transform(motor.to_dual_quaternion(), x);
}
template <class T>
[[nodiscard]] constexpr vec3<T> transform(const motor_value<T>& motor, const vec3<T>& v) noexcept {
  return dualq::transform(motor.to_dual_quaternion(), v);
}
template <class T>
[[nodiscard]] constexpr dualq::plane<T> transform(const motor_value<T>& motor, const dualq::plane<T>& x) noexcept {
  return dualq::transform(motor.to_dual_quaternion(), x);
}
template <class T>
[[nodiscard]] dualq::line<T> transform(const motor_value<T>& motor, const dualq::line<T>& x) noexcept {
  return dualq::transform(motor.to_dual_quaternion(), x);
}

// The intersections and joins of dualq::plane / point / line are those of geometry.hpp
// (dualq::intersect, dualq::join): the element types hold the plane-model coefficients, and
// a ∧ b, L ∧ a, a ∧ b ∧ c, P ∨ Q of the embedded values equal them (tests/test_plane_model.cpp).

}  // namespace dualq::plane_model
