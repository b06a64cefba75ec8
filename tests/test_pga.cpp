// Tests for dualq/clifford/pga.hpp, the typed plane-model elements. Independent references:
// the multivector engine on the embedded values (clifford::pga<T> products and sandwiches),
// the dual-quaternion side through φ, direct coordinate geometry (feet of perpendiculars,
// parallel planes and lines), and values printed by klein (tests/acceptance/klein_reference.cpp,
// klein commit 21823fc, g++ 12.2 -msse4.1, float).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <type_traits>

#include <dualq/clifford/pga.hpp>
#include <dualq/convert.hpp>
#include <dualq/motion.hpp>
#include <dualq/motion_parameters.hpp>
#include <dualq/screw.hpp>

#include "support/plane_model_support.hpp"

using namespace dualq;
namespace tp = dualq::plane_model::typed;
using dualq::test::assertion_probe;
using dualq::test::close;
using dualq::test::close_mv;
using dualq::test::mv;
using dualq::test::pi;
using dualq::test::random_cases;
using dualq::test::random_source;

namespace {

template <class X, class Y, class T = typename X::scalar_type>
bool close_el(const X& a, const Y& b, T tol) { return close_mv(a.to_multivector(), b.to_multivector(), tol); }
template <class T>
bool close_motor(const tp::motor<T>& a, const double (&c)[8], T tol) {
  return close_el(a, tp::motor<T>(T(c[0]), T(c[1]), T(c[2]), T(c[3]), T(c[4]), T(c[5]), T(c[6]), T(c[7])), tol);
}

template <class T> tp::plane<T> random_plane(random_source<T>& rng) { return tp::plane<T>(dualq::plane<T>{rng.vector(2), rng.uniform(T(-3), T(3))}); }
template <class T> tp::point<T> random_point(random_source<T>& rng) {
  const vec3<T> p = rng.vector(3);
  const T w = rng.uniform(T(0.5), T(2)) * (rng.uniform(T(0), T(1)) < T(0.5) ? T(-1) : T(1));
  return tp::point<T>(dualq::point<T>{w * p, w});
}
/// A line with direction of length in [0.5, 2].
template <class T> tp::line<T> random_line(random_source<T>& rng) {
  const line<T> l = rng.any_line(3);
  return tp::line<T>(line<T>{rng.uniform(T(0.5), T(2)) * l.direction, l.moment});
}
/// A bivector that is not a line: v·m ≠ 0.
template <class T> tp::line<T> random_bivector(random_source<T>& rng) { return tp::line<T>(line<T>{rng.vector(2), rng.vector(2)}); }
template <class T> tp::motor<T> random_unit_motor(random_source<T>& rng) { return tp::motor<T>::from_dual_quaternion(rng.rigid_motion(3)); }
template <class T> tp::motor<T> random_even(random_source<T>& rng) { return tp::motor<T>::from_multivector(clifford::even_part(mv<T>::scalar(T(1.5)) + T(0.5) * pm::from_dual_quaternion(rng.any_dual_quaternion()))); }

// Tolerances: products of O(1) values (≲ 10) through one or two 16x16 engine products or the
// dual-quaternion functions: a few dozen roundings.
template <class T> constexpr T tol_products = T(512) * epsilon<T>;
// klein works in float with one Newton step on its reciprocal square roots (relative error
// ~1e-7 on top of float rounding) on values ≲ 12: 2e-5 absolute covers both, for either T.
template <class T> constexpr T tol_klein = T(2e-5);
}  // namespace

TEMPLATE_TEST_CASE("typed elements have the klein basis names", "[pga]", float, double) {
  using T = TestType;
  const tp::plane<T> a(1, 2, 3, 4);
  CHECK(a.to_multivector() == pm::plane(vec3<T>{1, 2, 3}, T(4)));
  CHECK((a.e1() == 1 && a.e2() == 2 && a.e3() == 3 && a.e0() == 4 && a.d() == 4));
  const tp::line<T> l(1, 2, 3, 4, 5, 6);  // 1 e01 + 2 e02 + 3 e03 + 4 e23 + 5 e31 + 6 e12
  const mv<T> lm = l.to_multivector();
  CHECK((lm[bl::e01] == 1 && lm[bl::e02] == 2 && lm[bl::e03] == 3 && lm[bl::e23] == 4 && lm[bl::e13] == -5 && lm[bl::e12] == 6));
  CHECK((l.e31() == 5 && l.e13() == -5 && l.e12() == 6 && l.e23() == 4 && l.e01() == 1));
  const tp::point<T> p(1, 2, 3);  // 1 e032 + 2 e013 + 3 e021 + e123
  const mv<T> pmv = p.to_multivector();
  CHECK((pmv[bl::e023] == -1 && pmv[bl::e013] == 2 && pmv[bl::e012] == -3 && pmv[bl::e123] == 1));
  CHECK((p.e032() == 1 && p.e023() == -1 && p.e021() == 3 && p.e012() == -3 && p.w() == 1));
  CHECK(p.to_multivector() == pm::point(vec3<T>{1, 2, 3}));
  const tp::direction<T> d(1, 2, 3);
  CHECK(d.to_multivector() == pm::vector(vec3<T>{1, 2, 3}));
  const tp::motor<T> m(1, 2, 3, 4, 5, 6, 7, 8);  // 1 + 2 e23 + 3 e31 + 4 e12 + 5 e01 + 6 e02 + 7 e03 + 8 e0123
  const mv<T> mm = m.to_multivector();
  CHECK((mm[bl::scalar] == 1 && mm[bl::e23] == 2 && mm[bl::e13] == -3 && mm[bl::e12] == 4 && mm[bl::e01] == 5 &&
         mm[bl::e02] == 6 && mm[bl::e03] == 7 && mm[bl::e0123] == 8));
  CHECK((m.scalar() == 1 && m.e31() == 3 && m.e0123() == 8));
  random_source<T> rng(1701);
  const dual_quaternion<T> q = rng.rigid_motion();
  CHECK(tp::motor<T>::from_dual_quaternion(q).to_multivector() == pm::from_dual_quaternion(q));
  CHECK(tp::motor<T>::from_dual_quaternion(q).to_dual_quaternion() == q);
  CHECK(tp::rotor<T>(T(0.7), vec3<T>{1, 2, 3}).to_multivector() == pm::rotor(T(0.7), vec3<T>{1, 2, 3}));
  CHECK(tp::translator<T>(vec3<T>{1, 2, 3}).to_multivector() == pm::translator(vec3<T>{1, 2, 3}));
  CHECK(close_el(tp::translator<T>(T(6), 0, 0, 3), tp::translator<T>(vec3<T>{0, 0, 6}), T(0)));
  static_assert(std::is_trivially_copyable<tp::motor<T>>::value, "motor is trivially copyable");
  static_assert(std::is_trivially_copyable<tp::plane<T>>::value && std::is_trivially_copyable<tp::line<T>>::value &&
                    std::is_trivially_copyable<tp::point<T>>::value,
                "elements are trivially copyable");
}

TEMPLATE_TEST_CASE("typed products follow the grades and equal the engine", "[pga]", float, double) {
  using T = TestType;
  using P = tp::plane<T>;
  using L = tp::line<T>;
  using X = tp::point<T>;
  using M = tp::motor<T>;
  static_assert(std::is_same<decltype(P() ^ P()), L>::value, "plane ^ plane is a line");
  static_assert(std::is_same<decltype(L() ^ P()), X>::value && std::is_same<decltype(P() ^ L()), X>::value, "line ^ plane is a point");
  static_assert(std::is_same<decltype(P() ^ X()), T>::value && std::is_same<decltype(L() ^ L()), T>::value, "grade 4 is a number");
  static_assert(std::is_same<decltype(X() & X()), L>::value && std::is_same<decltype(X() & L()), P>::value, "joins");
  static_assert(std::is_same<decltype(P() | L()), P>::value && std::is_same<decltype(X() | P()), L>::value &&
                    std::is_same<decltype(L() | X()), P>::value && std::is_same<decltype(P() | P()), T>::value,
                "inner products");
  static_assert(std::is_same<decltype(P() * P()), M>::value && std::is_same<decltype(L() * L()), M>::value &&
                    std::is_same<decltype(X() * X()), M>::value && std::is_same<decltype(M() * M()), M>::value &&
                    std::is_same<decltype(P() * X()), M>::value && std::is_same<decltype(X() * P()), M>::value &&
                    std::is_same<decltype(tp::rotor<T>() * tp::translator<T>()), M>::value,
                "even products are motors");
  static_assert(std::is_same<decltype(!P()), X>::value && std::is_same<decltype(!X()), P>::value && std::is_same<decltype(~M()), M>::value, "involutions");
  random_source<T> rng(1702);
  const T tol = tol_products<T>;
  for (int i = 0; i < random_cases; ++i) {
    const P a = random_plane(rng), b = random_plane(rng);
    const X p = random_point(rng), q = random_point(rng);
    const L l = random_bivector(rng), k = random_bivector(rng);
    const M m = random_even(rng), n = random_even(rng);
    const mv<T> A = a.to_multivector(), B = b.to_multivector(), Pm = p.to_multivector(), Qm = q.to_multivector();
    const mv<T> Lm = l.to_multivector(), Km = k.to_multivector(), Mm = m.to_multivector(), Nm = n.to_multivector();
    CHECK(close_el(a ^ b, L::from_multivector(A ^ B), tol));
    CHECK(close_el(l ^ a, X::from_multivector(Lm ^ A), tol));
    CHECK(close_el(a ^ l, X::from_multivector(A ^ Lm), tol));
    CHECK(close(a ^ p, (A ^ Pm)[bl::e0123], tol));
    CHECK(close(p ^ a, (Pm ^ A)[bl::e0123], tol));
    CHECK(close(l ^ k, (Lm ^ Km)[bl::e0123], tol));
    CHECK(close_el(p & q, L::from_multivector(Pm & Qm), tol));
    // The plane of a point and a line contains both; klein's orientation D(D(P) ∧ D(L)) is the
    // opposite of plane_model::join = the engine's P & L = dualq::join (the right-hand rule,
    // Goldman §1.3.2, checked by direct geometry in tests/test_plane_model.cpp).
    const L line_k = random_line(rng);
    const P pl = p & line_k;
    CHECK(close(pl ^ p, T(0), T(4) * tol));
    CHECK(pm::on(line_k.to_multivector(), pl.to_multivector(), T(4) * tol));
    CHECK(close_el(line_k & p, pl, T(0)));
    CHECK(close_el(pl, P::from_multivector(pm::dual_of(pm::dual_of(Pm) ^ pm::dual_of(line_k.to_multivector()))), tol));
    CHECK(close_el(pl, -P::from_multivector(pm::join(Pm, line_k.to_multivector())), tol));
    CHECK(close_el(pl, -P(join(p.value, line_k.value)), T(0)));
    CHECK(close(a | b, (A | B)[bl::scalar], tol));
    CHECK(close_el(a * b, M::from_multivector(A * B), tol));
    CHECK(close_el(l * k, M::from_multivector(Lm * Km), tol));
    CHECK(close_el(p * q, M::from_multivector(Pm * Qm), tol));
    CHECK(close_el(a * p, M::from_multivector(A * Pm), tol));
    CHECK(close_el(p * a, M::from_multivector(Pm * A), tol));
    CHECK(close_el(m * n, M::from_multivector(Mm * Nm), T(4) * tol));
    CHECK(close_el(~m, M::from_multivector(clifford::reverse(Mm)), T(0)));
    CHECK(close_el(!a, X::from_multivector(clifford::dual(A)), T(0)));
    CHECK(close_el(!l, L::from_multivector(clifford::dual(Lm)), T(0)));
    CHECK(close_el(a + T(2) * b - b / T(4), P::from_multivector(A + T(2) * B - T(0.25) * B), tol));
    // The call operator is the sandwich m x m̃ on every element type, for every even m.
    CHECK(close_el(m(p), X::from_multivector(clifford::sandwich(Mm, Pm)), T(8) * tol));
    CHECK(close_el(m(a), P::from_multivector(clifford::sandwich(Mm, A)), T(8) * tol));
    CHECK(close_el(m(l), L::from_multivector(clifford::sandwich(Mm, Lm)), T(8) * tol));
    const tp::direction<T> d(rng.vector(2));
    CHECK(close_el(m(d), tp::direction<T>::from_multivector(clifford::sandwich(Mm, d.to_multivector())), T(8) * tol));
  }
}

TEMPLATE_TEST_CASE("typed products match klein", "[pga]", float, double) {
  using T = TestType;
  const T tol = tol_klein<T>;
  const tp::plane<T> a(1, 2, -1, T(0.5)), b(T(-0.5), 1, 2, T(-1.5)), c(T(0.3), -1, T(0.7), 2);
  const tp::point<T> p(1, -2, T(0.5)), q(T(-1.5), T(0.5), 2);
  const tp::line<T> l = p & q;
  const tp::line<T> bv(T(0.3), T(-0.2), T(0.5), 1, 2, -1);
  CHECK(close_el(a ^ b, tp::line<T>(T(1.25), T(3.5), T(-0.5), 5, T(-1.5), 2), tol));
  CHECK(close_el((a ^ b) ^ c, tp::point<T>(dualq::point<T>{{T(-11.9499998), T(4.0250001), T(-1.69999981)}, T(4.4000001)}), tol));
  CHECK(close(a ^ p, T(-3), tol));
  CHECK(close_el(l, tp::line<T>(T(-4.25), T(-2.75), T(-2.5), T(-2.5), T(2.5), T(1.5)), tol));
  CHECK(close_el(p & bv, tp::plane<T>(T(0.699999988), T(1.70000005), T(3.5), T(0.949999988)), tol));
  CHECK(close(a | b, T(-0.5), tol));
  CHECK(close(l | bv, T(-1), tol));
  CHECK(close(p | q, T(-1), tol));
  CHECK(close_el(a | l, tp::plane<T>(T(-5.5), -1, T(-7.5), T(7.25)), tol));
  CHECK(close_el(l | a, tp::plane<T>(T(5.5), 1, T(7.5), T(-7.25)), tol));
  CHECK(close_el(p | a, tp::line<T>(1, T(1.5), 4, 1, 2, -1), tol));
  CHECK(close_el(a | p, tp::line<T>(1, T(1.5), 4, 1, 2, -1), tol));
  CHECK(close_el(l | p, tp::plane<T>(T(2.5), T(-2.5), T(-1.5), T(-6.75)), tol));
  CHECK(close_el(p | l, tp::plane<T>(T(2.5), T(-2.5), T(-1.5), T(-6.75)), tol));
  CHECK(close_motor(a * b, {-0.5, 5, -1.5, 2, 1.25, 3.5, -0.5, 0}, tol));
  CHECK(close_motor(a * p, {0, 1, 2, -1, 1, 1.5, 4, -3}, tol));
  CHECK(close_motor(p * a, {0, 1, 2, -1, 1, 1.5, 4, 3}, tol));
  // klein's line * line exchanges the e23 and e12 coefficients (its e23 * e31 is −e23; the
  // algebra gives e2 e3 e3 e1 = −e12): klein printed (−1, 7.5, 1, 5.5, …).
  CHECK(close_motor(l * bv, {-1, 5.5, 1, 7.5, -9.30000019, 5.05000019, 6, -7.75}, tol));
  CHECK(close_motor(tp::line<T>(0, 0, 0, 1, 0, 0) * tp::line<T>(0, 0, 0, 0, 1, 0), {0, 0, 0, -1, 0, 0, 0, 0}, T(0)));
  // klein's point * point is a translator with its scalar taken as 1; P Q has scalar P|Q = −1
  // here, so the product is the negative of klein's (−2.49999976, 2.49999976, 1.49999988).
  CHECK(close_motor(p * q, {-1, 0, 0, 0, 2.49999976, -2.49999976, -1.49999988, 0}, tol));
  // klein: motor m = rotor{1.1, 1, -2, 0.5} * translator{1.5, 0.3, -0.2, 1}; its rotor turns the
  // other way (klein's rotor(θ) is rotor(−θ) here), its translator is ours.
  const tp::motor<T> m = tp::rotor<T>(T(-1.1), 1, -2, T(0.5)) * tp::translator<T>(T(1.5), T(0.3), T(-0.2), 1);
  CHECK(close_motor(m, {0.852524519, 0.228119403, -0.456238806, 0.114059702, -0.48624751, -0.0165072419, -0.5371117, -0.19313702}, tol));
  CHECK(close_el(m(p), tp::point<T>(dualq::point<T>{{T(2.41106057), T(-2.01395869), T(1.00863886)}, T(0.99999994)}), tol));
  CHECK(close_el(m(a), tp::plane<T>(T(-0.299627841), T(1.05229867), T(-2.19154978), T(2.05218935)), tol));
  CHECK(close_el(m(l), tp::line<T>(T(-6.26103973), T(-3.32308388), T(8.33121967), T(-0.183451772), T(3.60865402), T(1.30152154)), tol));
  // klein's direction{0.2, -1, 0.4} is normalized on construction.
  CHECK(close_el(m(tp::normalize(tp::direction<T>(T(0.2), -1, T(0.4)))), tp::direction<T>(T(0.417355716), T(-0.76359731), T(0.492679775)), tol));
  // klein's screw motor{1.1, 0.7, (p & q).normalized()} is the same motor here (so it turns
  // the other way from klein's own rotor{1.1, …}); and the DQ screw through φ.
  const tp::line<T> axis = tp::normalize(l);
  CHECK(close_motor(tp::motor<T>(T(1.1), T(0.7), axis),
                    {0.852524519, 0.340240419, -0.340240419, -0.204144239, 0.772639811, 0.180033252, 0.223701715, 0.182940558}, tol));
  CHECK(close(tp::motor<T>(T(1.1), T(0.7), axis).to_dual_quaternion(), dual_quaternion<T>::screw(T(1.1), T(0.7), axis.value), tol_products<T>));
  // klein's rotor{π/2, 0, 0, 1} moves (1, 0, 0) to (0, −1, 0): rotor(−π/2, z) here.
  const tp::rotor<T> klein_quarter(-pi<T> / T(2), 0, 0, 1);
  CHECK(close_motor(klein_quarter, {0.707106769, 0, 0, 0.707106769, 0, 0, 0, 0}, tol));
  CHECK(close_el(klein_quarter(tp::point<T>(1, 0, 0)), tp::point<T>(0, -1, 0), tol));
}

TEMPLATE_TEST_CASE("typed inverse and division", "[pga]", float, double) {
  using T = TestType;
  random_source<T> rng(1703);
  const mv<T> one = mv<T>::scalar(T(1));
  const T tol = T(4) * tol_products<T>;  // an inverse (|x|⁻² ≤ 16) and one product
  for (int i = 0; i < random_cases; ++i) {
    const tp::plane<T> a = random_plane(rng);
    const tp::point<T> p = random_point(rng);
    const tp::line<T> l = random_bivector(rng);
    const tp::motor<T> m = random_even(rng);
    if (length(a.value.normal) < T(0.25) || length(l.value.direction) < T(0.25)) continue;  // keep |x|⁻² ≤ 16
    // x x⁻¹ = x⁻¹ x = 1 in the engine.
    CHECK(close_mv(a.to_multivector() * tp::inverse(a).to_multivector(), one, tol));
    CHECK(close_mv(p.to_multivector() * tp::inverse(p).to_multivector(), one, tol));
    CHECK(close_mv(tp::inverse(p).to_multivector() * p.to_multivector(), one, tol));
    CHECK(close_mv(l.to_multivector() * tp::inverse(l).to_multivector(), one, tol));
    CHECK(close_mv(tp::inverse(l).to_multivector() * l.to_multivector(), one, tol));
    CHECK(close_mv(m.to_multivector() * tp::inverse(m).to_multivector(), one, tol));
    // The closed forms: a/|N|², −P/w².
    CHECK(close_el(tp::inverse(a), tp::plane<T>(dualq::plane<T>{a.value.normal / length_squared(a.value.normal), a.value.offset / length_squared(a.value.normal)}), tol));
    CHECK(close_el(tp::inverse(p), T(-1) / (p.w() * p.w()) * p, tol));
    // The DQ side: φ(q̂⁻¹).
    CHECK(close(tp::inverse(m).to_dual_quaternion(), inverse(m.to_dual_quaternion()), tol));
    // Division: (a / b) b = a.
    const tp::plane<T> b = random_plane(rng);
    if (length(b.value.normal) < T(0.25)) continue;
    CHECK(close_mv((a / b).to_multivector() * b.to_multivector(), a.to_multivector(), T(4) * tol));
    const tp::motor<T> n = random_even(rng);
    CHECK(close_el((m / n) * n, m, T(4) * tol));
  }
  // klein: a.inverse() = a/|N|²; klein's point::inverse() is P/w², the negative of P⁻¹ here.
  CHECK(close_el(tp::inverse(tp::plane<T>(1, 2, -1, T(0.5))), tp::plane<T>(T(0.166666657), T(0.333333313), T(-0.166666657), T(0.0833333284)), tol_klein<T>));
  const tp::point<T> p2 = T(2) * tp::point<T>(1, -2, T(0.5));
  CHECK(close_el(tp::inverse(p2), T(-1) * tp::point<T>(dualq::point<T>{{T(0.49999994), T(-0.999999881), T(0.24999997)}, T(0.49999994)}), tol_klein<T>));
  // klein's motor inverse, for a unit and a non-unit motor.
  const tp::motor<T> m2(T(0.9), T(0.2), T(-0.4), T(0.3), T(0.5), T(-0.7), T(0.1), T(0.25));
  CHECK(close_motor(tp::inverse(m2), {0.818181932, -0.181818217, 0.363636434, -0.27272734, -0.39338851, 0.514049709, 0.000826440752, 0.502479374}, tol_klein<T>));
  // No inverse: N = 0, w = 0, v = 0, real part 0.
  CHECK_FALSE(tp::try_inverse(tp::plane<T>(0, 0, 0, 1)).has_value());
  CHECK_FALSE(tp::try_inverse(tp::point<T>(tp::direction<T>(1, 2, 3))).has_value());
  CHECK_FALSE(tp::try_inverse(tp::line<T>(1, 2, 3, 0, 0, 0)).has_value());
  CHECK_FALSE(tp::try_inverse(tp::motor<T>(0, 0, 0, 0, 1, 2, 3, 4)).has_value());
  assertion_probe probe;
  const tp::plane<T> ideal(0, 0, 0, 1);
  CHECK(tp::inverse(ideal) == ideal);
  CHECK(probe.failures() == assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("typed normalize", "[pga]", float, double) {
  using T = TestType;
  random_source<T> rng(1704);
  const T tol = tol_products<T>;
  for (int i = 0; i < random_cases; ++i) {
    const tp::point<T> p = random_point(rng);
    const tp::point<T> np = tp::normalize(p);
    CHECK(np.w() == T(1));
    CHECK(close(np.value.weighted_position, p.value.weighted_position / p.w(), tol));
    const tp::plane<T> a = random_plane(rng);
    if (length(a.value.normal) < T(0.25)) continue;
    const tp::plane<T> na = tp::normalize(a);
    CHECK(close(length(na.value.normal), T(1), tol));
    CHECK(close(na.d(), a.d() / length(a.value.normal), tol));
    // Lines: klein's normalization, written out: (v/|v|, (m − (v·m)/|v|² v)/|v|); then v·m = 0.
    const tp::line<T> l = random_bivector(rng);
    const vec3<T> v = l.value.direction, mo = l.value.moment;
    if (length(v) < T(0.25)) continue;
    const tp::line<T> nl = tp::normalize(l);
    CHECK(close(nl.value.direction, v / length(v), tol));
    CHECK(close(nl.value.moment, (mo - (dot(v, mo) / dot(v, v)) * v) / length(v), T(4) * tol));
    CHECK(std::fabs(dot(nl.value.direction, nl.value.moment)) <= T(4) * tol);
    CHECK(close_mv(nl.to_multivector() * clifford::reverse(nl.to_multivector()), mv<T>::scalar(T(1)), T(8) * tol));
    // Motors: unit, and the same action on points as the original (up to the mass).
    const tp::motor<T> m = random_even(rng);
    const tp::motor<T> nm = tp::normalize(m);
    CHECK(is_unit(nm.to_dual_quaternion(), T(8) * tol));
    const tp::point<T> x(rng.vector(3));
    CHECK(close(tp::normalize(nm(x)).value.weighted_position, tp::normalize(m(x)).value.weighted_position, T(64) * tol));
    const tp::direction<T> d(rng.vector(2));
    if (length(d.value.weighted_position) < T(0.25)) continue;
    CHECK(close(length(tp::normalize(d).value.weighted_position), T(1), tol));
  }
  // klein's values.
  CHECK(close_el(tp::normalize(tp::line<T>(T(0.3), T(-0.2), T(0.5), 1, 2, -1)),
                 tp::line<T>(T(0.163299307), T(-7.4505806e-09), T(0.163299322), T(0.408248276), T(0.816496551), T(-0.408248276)), tol_klein<T>));
  CHECK(close_motor(tp::normalize(tp::motor<T>(T(0.9), T(0.2), T(-0.4), T(0.3), T(0.5), T(-0.7), T(0.1), T(0.25))),
                    {0.858116269, 0.190692514, -0.381385028, 0.286038786, 0.444660246, -0.603281736, 0.0472397283, 0.382685214}, tol_klein<T>));
  CHECK_FALSE(tp::try_normalize(tp::point<T>(tp::direction<T>(1, 0, 0))).has_value());
  CHECK_FALSE(tp::try_normalize(tp::plane<T>(0, 0, 0, 1)).has_value());
  CHECK_FALSE(tp::try_normalize(tp::line<T>(1, 0, 0, 0, 0, 0)).has_value());
  CHECK_FALSE(tp::try_normalize(tp::motor<T>(0, 0, 0, 0, 1, 0, 0, 0)).has_value());
  CHECK_FALSE(tp::try_normalize(tp::direction<T>()).has_value());
  assertion_probe probe;
  const tp::line<T> ideal(1, 0, 0, 0, 0, 0);
  CHECK(tp::normalize(ideal) == ideal);
  CHECK(probe.failures() == assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("typed exp, log and sqrt of lines and motors", "[pga]", float, double) {
  using T = TestType;
  random_source<T> rng(1705);
  // exp/log/sqrt through sin, cos, atan2 of values ≲ 3π and a few products.
  const T tol = T(4) * tol_products<T>;
  for (int i = 0; i < random_cases; ++i) {
    dual_quaternion<T> q = rng.rigid_motion(3);
    if (i % 2 == 1) q = -q;  // both representatives: scalar parts of either sign
    const tp::motor<T> m = tp::motor<T>::from_dual_quaternion(q);
    const tp::line<T> l = tp::log(m);
    CHECK(close_el(tp::exp(l), m, tol));
    // −(θ̂/2) λ(L̂) from the screw of q̂ (Goldman §1.6.2): θ u and the moment written out.
    const screw_parameters<T> s = to_screw(q);
    const dualq::line<T> expected_line{(s.angle / T(2)) * s.axis.direction,
                                       (s.distance / T(2)) * s.axis.direction + (s.angle / T(2)) * s.axis.moment};
    // The moment carries θ/2 · m with |m| ≲ |t|/sin(θ/2): loosened where sin(θ/2) is small.
    const T axis_tol = tol / std::fmax(T(0.05), std::sin(s.angle / T(2)));
    CHECK(close_el(l, T(-1) * tp::line<T>(expected_line), axis_tol));
    // sqrt: √M √M = M, half the angle, and klein's normalize(1 + M) for scal ≥ 0.
    const tp::motor<T> r = tp::sqrt(m);
    CHECK(close_el(r * r, m, tol));
    CHECK(close(rotation_angle(r.to_dual_quaternion()), s.angle / T(2), axis_tol));
    if (m.scalar() >= T(0)) CHECK(close_el(r, tp::normalize(tp::motor<T>(T(1), 0, 0, 0, 0, 0, 0, 0) + m), tol));
    // exp of a multiple of a unit line is the rotor / screw motor built by cos and sin.
    const line<T> axis = rng.any_line(3);
    const T angle = rng.uniform(T(-3), T(3));
    CHECK(close_el(tp::exp(T(-0.5) * angle * tp::line<T>(axis)), tp::motor<T>::from_multivector(pm::rotor(angle, axis)), tol));
    const vec3<T> t = rng.vector(3);
    CHECK(close_el(tp::exp(tp::line<T>(line<T>{vec3<T>::zero(), T(-0.5) * t})), tp::translator<T>(t), tol));
  }
  // √L of lines: R R = L as even elements, and (1 + L̂)/√2 for a unit line.
  for (int i = 0; i < 100; ++i) {
    const tp::line<T> l = random_bivector(rng);
    if (length(l.value.direction) < T(0.25)) continue;
    const tp::motor<T> r = tp::sqrt(l);
    CHECK(close_mv((r * r).to_multivector(), l.to_multivector(), tol));
    const tp::line<T> unit = tp::normalize(l);
    CHECK(close_el(tp::sqrt(unit), T(1) / std::sqrt(T(2)) * (tp::motor<T>() + tp::motor<T>::from_multivector(unit.to_multivector())), tol));
  }
  CHECK_FALSE(tp::try_sqrt(tp::line<T>(1, 2, 3, 0, 0, 0)).has_value());
  // klein's values on its motor m (exp(log m) = m, sqrt m) and on a bivector that is no line.
  const tp::motor<T> m = tp::rotor<T>(T(-1.1), 1, -2, T(0.5)) * tp::translator<T>(T(1.5), T(0.3), T(-0.2), 1);
  CHECK(close_el(tp::log(m), tp::line<T>(T(-0.528254867), T(0.015827626), T(-0.573477507), T(0.240039647), T(-0.480079293), T(0.120019823)), tol_klein<T>));
  CHECK(close_motor(tp::sqrt(m), {0.962425172, 0.118512794, -0.237025589, 0.0592563972, -0.258793563, 0.00377982762, -0.282129675, -0.0501693524}, tol_klein<T>));
  CHECK(close_motor(tp::exp(tp::line<T>(T(0.3), T(-0.2), T(0.5), 1, 2, -1)),
                    {-0.769905627, 0.260526776, 0.521053553, -0.260526776, 0.181201264, 0.153981104, 0.0272201747, -0.156316072}, tol_klein<T>));
  // A half turn exactly (scalar part 0): log is the quarter angle π/2 about the axis, not a
  // full turn. klein's log gives −π e12 on its rotor{π, 0, 0, 1} (scalar −4.4e-8), and
  // exp(−π e12) = −1 is the turn by 2π — the identity, not the half turn.
  const tp::motor<T> half(0, 0, 0, 1, 0, 0, 0, 0);  // e12: the half turn about z (either way)
  const tp::line<T> half_log = tp::log(half);
  CHECK(close_el(half_log, tp::line<T>(0, 0, 0, 0, 0, pi<T> / T(2)), T(4) * epsilon<T>));
  CHECK(close_el(tp::exp(half_log), half, T(4) * epsilon<T>));
  CHECK(close_el(tp::sqrt(half) * tp::sqrt(half), half, T(8) * epsilon<T>));
  CHECK(close_motor(tp::sqrt(half), {0.707106769, 0, 0, 0.707106829, 0, 0, 0, 0}, tol_klein<T>));  // klein agrees here
  // A half-turn screw: klein's log (e03 −0.5, e12 1.5707963) is right there; so is ours.
  const tp::motor<T> half_screw = tp::translator<T>(T(1), 0, 0, 1) * tp::rotor<T>(-pi<T>, 0, 0, 1);
  CHECK(close_el(tp::log(half_screw), tp::line<T>(0, 0, T(-0.5), 0, 0, T(1.57079625)), tol_klein<T>));
  // The turn by 2π (−1, or −1 times a translator) has no logarithm and no square root.
  const tp::motor<T> full(-1, 0, 0, 0, 0, 0, 0, 0);
  CHECK_FALSE(tp::try_log(full).has_value());
  CHECK_FALSE(tp::try_sqrt(full).has_value());
  CHECK(tp::try_sqrt(-full).has_value());
  assertion_probe probe;
  CHECK(tp::log(full) == tp::line<T>{});
  CHECK(tp::sqrt(full) == tp::motor<T>{});
  CHECK(tp::sqrt(tp::line<T>(1, 2, 3, 0, 0, 0)) == tp::motor<T>{});
  CHECK(probe.failures() == assertion_probe::expected(3));
}

TEMPLATE_TEST_CASE("typed projections against direct geometry", "[pga]", float, double) {
  using T = TestType;
  random_source<T> rng(1706);
  const T tol = T(8) * tol_products<T>;  // two engine products and an inverse of values ≲ 10
  for (int i = 0; i < random_cases; ++i) {
    const tp::plane<T> a = random_plane(rng);
    const tp::point<T> p = random_point(rng);
    const tp::line<T> l = random_line(rng);
    const vec3<T> n = a.value.normal;
    if (length(n) < T(0.25)) continue;
    const T w = p.w();
    const vec3<T> x = p.value.weighted_position / w;  // the point
    const vec3<T> v = l.value.direction, u = v / length(v);
    const vec3<T> on_l = cross(v, l.value.moment) / dot(v, v);  // the point of L nearest O
    // Point onto plane: the foot x − (N·x + d) N/|N|², with P's weight.
    const vec3<T> foot_plane = x - ((dot(n, x) + a.d()) / dot(n, n)) * n;
    CHECK(close_el(tp::project(p, a), tp::point<T>(dualq::point<T>{w * foot_plane, w}), tol));
    // Point onto line: the foot on_l + ((x − on_l)·u) u, with P's weight.
    const vec3<T> foot_line = on_l + dot(x - on_l, u) * u;
    CHECK(close_el(tp::project(p, l), tp::point<T>(dualq::point<T>{w * foot_line, w}), tol));
    // Line onto plane: direction v − (v·N) N/|N|², through the point where L meets a.
    const tp::line<T> la = tp::project(l, a);
    CHECK(close(la.value.direction, v - (dot(v, n) / dot(n, n)) * n, tol));
    const tp::point<T> meet_point = l ^ a;
    if (std::fabs(meet_point.w()) > T(0.1)) CHECK(close(distance(tp::normalize(meet_point).value, la.value), T(0), T(16) * tol));
    // Line onto point: the line through x with L's direction.
    CHECK(close_el(tp::project(l, p), tp::line<T>(line<T>::from_point_direction(x, v)), tol));
    // Plane onto point: the plane through x with a's normal.
    CHECK(close_el(tp::project(a, p), tp::plane<T>(dualq::plane<T>::from_point_normal(x, n)), tol));
    // Plane onto line: the plane through L whose normal is N's part ⊥ u (as parallel to a as possible).
    const vec3<T> n_perp = n - dot(n, u) * u;
    if (length(n_perp) > T(0.1)) {
      const tp::plane<T> al = tp::project(a, l);
      const dualq::plane<T> expected = dualq::plane<T>::from_point_normal(on_l, n_perp);
      CHECK(close(normalize(al.value).normal, normalize(expected).normal, T(16) * tol));
      CHECK(close(normalize(al.value).offset, normalize(expected).offset, T(64) * tol));
    }
  }
  // klein (normalized b, as klein requires): equal where b is a plane; where b is a line or a
  // point, klein's (a|b)∘b uses b where we use b⁻¹ = −b, so its result is the negative.
  const tp::plane<T> a(1, 2, -1, T(0.5));
  const tp::point<T> p(1, -2, T(0.5)), q(T(-1.5), T(0.5), 2), r(T(0.5), 1, -1);
  const tp::line<T> l = p & q;
  // klein's a.normalized() divides e1, e2, e3 by |N| = √6 and keeps e0 (another plane):
  // its projections onto "an" are onto that plane.
  const tp::plane<T> an(T(0.408248290463863), T(0.816496580927726), T(-0.408248290463863), T(0.5));
  const tp::line<T> ln = tp::normalize(l);
  const T tol_k = tol_klein<T>;
  CHECK(close_el(tp::project(r, an), tp::point<T>(dualq::point<T>{{T(-0.287457466), T(-0.574914932), T(-0.212542489)}, T(0.999999881)}), tol_k));
  CHECK(close_el(tp::project(r, ln), T(-1) * tp::point<T>(dualq::point<T>{{T(0.101694949), T(0.898305118), T(-1.16101694)}, T(-1.00000012)}), tol_k));
  CHECK(close_el(tp::project(l, an), tp::line<T>(T(-2.33101606), T(-2.62079096), T(-0.322597623), T(-2.66666651), T(2.16666651), T(1.66666663)), tol_k));
  CHECK(close_el(tp::project(a, r), T(-1) * tp::plane<T>(-1, -2, 1, T(3.5)), tol_k));
  CHECK(close_el(tp::project(l, r), T(-1) * tp::line<T>(-4, T(-1.75), T(-3.75), T(2.5), T(-2.5), T(-1.5)), tol_k));
  CHECK(close_el(tp::project(a, ln), T(-1) * tp::plane<T>(T(-1.16949165), T(-1.83050871), T(1.10169506), T(-3.04237318)), tol_k));
  // b without an inverse: asserts, b taken as its own inverse (a defined value, no NaN).
  assertion_probe probe;
  const tp::point<T> projected = tp::project(r, tp::plane<T>(0, 0, 0, 1));
  CHECK(std::isfinite(projected.w()));
  CHECK(probe.failures() == assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("one motor applied to arrays", "[pga]", float, double) {
  using T = TestType;
  random_source<T> rng(1707);
  constexpr std::size_t count = 64;
  tp::point<T> points[count], moved_points[count];
  tp::direction<T> directions[count], moved_directions[count];
  tp::plane<T> planes[count], moved_planes[count];
  tp::line<T> lines[count], moved_lines[count];
  for (std::size_t i = 0; i < count; ++i) {
    points[i] = random_point(rng);
    directions[i] = tp::direction<T>(rng.vector(2));
    planes[i] = random_plane(rng);
    lines[i] = random_line(rng);
  }
  // Any even element (non-unit): the batch kernel is the closed form p ↦ S p + m t.
  const tp::motor<T> m = random_even(rng);
  m(points, moved_points, count);
  m(directions, moved_directions, count);
  m(planes, moved_planes, count);
  m(lines, moved_lines, count);
  const T tol = T(64) * tol_products<T>;  // the 3x3 matrix form against the closed form, values ≲ 100
  for (std::size_t i = 0; i < count; ++i) {
    CHECK(close_el(moved_points[i], m(points[i]), tol));
    CHECK(close_el(moved_directions[i], m(directions[i]), tol));
    CHECK(close_el(moved_planes[i], m(planes[i]), T(0)));
    CHECK(close_el(moved_lines[i], m(lines[i]), T(0)));
  }
  // In place.
  m(points, points, count);
  for (std::size_t i = 0; i < count; ++i) CHECK(points[i] == moved_points[i]);
}

TEMPLATE_TEST_CASE("the 4x4 matrix of any motor", "[pga]", float, double) {
  using T = TestType;
  random_source<T> rng(1708);
  const T tol = T(16) * tol_products<T>;
  for (int i = 0; i < random_cases; ++i) {
    // Non-unit even elements: the matrix applied to (x, y, z, w) equals the engine sandwich.
    const tp::motor<T> m = random_even(rng);
    const mat4<T> matrix = tp::to_mat4(m);
    const tp::point<T> p = random_point(rng);
    const tp::point<T> expected = tp::point<T>::from_multivector(clifford::sandwich(m.to_multivector(), p.to_multivector()));
    CHECK(close(matrix * p.value, expected.value, tol));
    CHECK(matrix(3, 0) == T(0));
    CHECK(matrix(3, 1) == T(0));
    CHECK(matrix(3, 2) == T(0));
    // A unit motor: the rigid matrix of convert.hpp.
    const dual_quaternion<T> q = rng.rigid_motion();
    CHECK(close(tp::to_mat4(tp::motor<T>::from_dual_quaternion(q)), dualq::to_mat4(q), tol));
    // 2M: four times the matrix, the same projective map.
    CHECK(close(tp::to_mat4(T(2) * m), T(4) * matrix, T(4) * tol));
  }
  // klein's as_mat4x4 of its motor m (columns).
  const tp::motor<T> m = tp::rotor<T>(T(-1.1), 1, -2, T(0.5)) * tp::translator<T>(T(1.5), T(0.3), T(-0.2), 1);
  const double columns[16] = {0.557673037, -0.402631223, -0.725871086, 0, -0.0136764646, 0.869903803, -0.493031681, 0,
                              0.829947948, 0.284877837, 0.47961536, 0, 1.41106057, -0.0139588192, 0.508638859, 0.99999994};
  const mat4<T> matrix = tp::to_mat4(m);
  for (std::size_t col = 0; col < 4; ++col)
    for (std::size_t row = 0; row < 4; ++row) CHECK(close(matrix(row, col), T(columns[4 * col + row]), tol_klein<T>));
  // klein's as_mat4x4 and sandwich of the non-unit motor m2 agree with ours.
  const tp::motor<T> m2(T(0.9), T(0.2), T(-0.4), T(0.3), T(0.5), T(-0.7), T(0.1), T(0.25));
  const double columns2[16] = {0.599999964, -0.700000048, -0.599999964, 0, 0.379999995, 0.839999974, -0.600000024, 0,
                               0.839999974, 0.119999975, 0.699999928, 0, -0.659999967, 1.72000003, -0.209999993, 1.10000002};
  const mat4<T> matrix2 = tp::to_mat4(m2);
  for (std::size_t col = 0; col < 4; ++col)
    for (std::size_t row = 0; row < 4; ++row) CHECK(close(matrix2(row, col), T(columns2[4 * col + row]), tol_klein<T>));
  CHECK(close_el(m2(tp::point<T>(1, 2, 3)), tp::point<T>(dualq::point<T>{{T(3.21999979), T(3.05999994), T(0.0899999738)}, T(1.0999999)}), tol_klein<T>));
}

TEMPLATE_TEST_CASE("typed try_ functions are empty on non-finite input", "[pga]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const T bad : {nan, inf}) {
    CHECK_FALSE(tp::try_inverse(tp::plane<T>(1, 0, 0, bad)).has_value());
    CHECK_FALSE(tp::try_inverse(tp::point<T>(bad, 0, 0)).has_value());
    CHECK_FALSE(tp::try_inverse(tp::line<T>(bad, 0, 0, 1, 0, 0)).has_value());
    CHECK_FALSE(tp::try_inverse(tp::motor<T>(1, 0, 0, 0, bad, 0, 0, 0)).has_value());
    CHECK_FALSE(tp::try_normalize(tp::plane<T>(1, 0, 0, bad)).has_value());
    CHECK_FALSE(tp::try_normalize(tp::point<T>(0, bad, 0)).has_value());
    CHECK_FALSE(tp::try_normalize(tp::direction<T>(bad, 1, 0)).has_value());
    CHECK_FALSE(tp::try_normalize(tp::line<T>(0, bad, 0, 1, 0, 0)).has_value());
    CHECK_FALSE(tp::try_normalize(tp::motor<T>(1, 0, 0, 0, 0, bad, 0, 0)).has_value());
    CHECK_FALSE(tp::try_log(tp::motor<T>(1, 0, 0, 0, 0, 0, bad, 0)).has_value());
    CHECK_FALSE(tp::try_sqrt(tp::motor<T>(1, 0, 0, 0, 0, 0, 0, bad)).has_value());
  }
  // A point of tiny weight: P/w overflows, so normalize is empty rather than ∞.
  CHECK_FALSE(tp::try_normalize(tp::point<T>(dualq::point<T>{{T(1e30), 0, 0}, std::numeric_limits<T>::denorm_min()})).has_value());
}
