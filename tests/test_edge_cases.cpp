// tests/test_edge_cases.cpp — the edge of every domain (Goldman, Appendix A).
//
// Inputs at, just inside and just outside each precondition: rotation angles θ = 0, 1e-8,
// π − 1e-8, π, 2π; antipodal quaternions; real parts of norm 1e-30 and 1e30; denormals; lines
// with a tiny direction; an eye 1e-12 from the screen — in float and in double. Checked twins
// must be empty exactly where the book says; fast paths must never return NaN or Inf for inputs
// inside their stated domain.
//
// Tests tagged [finding] record a robustness defect found by this file (F1–F4 in
// docs/reliability.md): under/overflowing sums of squares, a² in the dual-number inverse, tiny
// line directions, is_unit with large translations. They are fixed and now guard against
// regressions.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <dualq/dualq.hpp>
#include <dualq/convert.hpp>
#include <dualq/interpolation.hpp>
#include <dualq/motion.hpp>
#include <dualq/perspective.hpp>
#include <dualq/screw.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::assertion_probe;
using dualq::test::close;
using dualq::test::close_up_to_sign;
using dualq::test::random_source;

namespace {

bool all_finite(float v) { return std::isfinite(v); }
bool all_finite(double v) { return std::isfinite(v); }
template <class T> bool all_finite(const vec3<T>& v) { return all_finite(v.x) && all_finite(v.y) && all_finite(v.z); }
template <class T> bool all_finite(const quaternion<T>& q) { return all_finite(q.w) && all_finite(q.x) && all_finite(q.y) && all_finite(q.z); }
template <class T> bool all_finite(const dual_number<T>& d) { return all_finite(d.real) && all_finite(d.dual); }
template <class T> bool all_finite(const dual_quaternion<T>& q) { return all_finite(q.real) && all_finite(q.dual); }
template <class T> bool all_finite(const point<T>& p) { return all_finite(p.weighted_position) && all_finite(p.mass); }
template <class T> bool all_finite(const plane<T>& p) { return all_finite(p.normal) && all_finite(p.offset); }
template <class T> bool all_finite(const line<T>& l) { return all_finite(l.direction) && all_finite(l.moment); }
template <class T> bool all_finite(const screw_parameters<T>& s) { return all_finite(s.angle) && all_finite(s.distance) && all_finite(s.axis); }
template <class T, std::size_t N> bool all_finite(const square_matrix<T, N>& m) {
  for (T v : m.data)
    if (!all_finite(v)) return false;
  return true;
}

template <class T> constexpr T pi = dualq::test::pi<T>;

/// The five angles of the issue, as T.
template <class T>
std::array<T, 5> edge_angles() {
  return {T(0), T(1e-8), pi<T> - T(1e-8), pi<T>, T(2) * pi<T>};
}

/// A unit dual quaternion with real part q0 and translation t (scaled copies are built from it).
template <class T>
dual_quaternion<T> sample_motion() {
  return dual_quaternion<T>::from_rotation_translation(quaternion<T>::rotation(T(0.7), {T(1), T(2), T(-1)}),
                                                       {T(0.5), T(-1), T(2)});
}

}  // namespace

// ---- rotation angles at the edges ---------------------------------------------------------

TEMPLATE_TEST_CASE("screws at theta = 0, 1e-8, pi - 1e-8, pi, 2pi: unit, finite, round trips", "[edge][angle]", float, double) {
  using T = TestType;
  random_source<T> rng(901);
  for (int trial = 0; trial < 50; ++trial) {
    const line<T> axis = rng.any_line(T(3));
    const T d = rng.uniform(T(-2), T(2));
    for (const T angle : edge_angles<T>()) {
      INFO("angle " << angle << " distance " << d);
      const dual_quaternion<T> q = dual_quaternion<T>::screw(angle, d, axis);
      REQUIRE(all_finite(q));
      const T unit_tol = 8 * epsilon<T>;  // cos/sin and a few products of unit-size values
      CHECK(std::fabs(norm_squared(q.real) - T(1)) <= unit_tol);
      CHECK(std::fabs(dot(q.real, q.dual)) <= unit_tol * T(8));  // |q1| ≤ |d|/2 + |m| ≲ 8

      // to_screw is total on unit inputs and round-trips with the same sign.
      const screw_parameters<T> s = to_screw(q);
      CHECK(all_finite(s.angle));
      CHECK(all_finite(s.distance));
      CHECK(all_finite(s.axis));
      const T trip_tol = 64 * epsilon<T> * T(8);  // ~20 roundings on values of size ≤ 8
      CHECK(close(from_screw(s), q, trip_tol));

      // log is finite everywhere except the turn by 2π (q0 = −O), where try_log is empty.
      const auto l = try_log(q);
      const bool full_turn = angle == T(2) * pi<T>;
      CHECK(l.has_value() == !full_turn);
      if (l) {
        CHECK(all_finite(*l));
        CHECK(close(exp(*l), q, trip_tol));  // exp ∘ log = id on unit DQs
        const auto half = try_pow(q, T(0.5));
        REQUIRE(half.has_value());
        CHECK(all_finite(*half));
        CHECK(close(*half * *half, q, trip_tol));  // (q^½)² = q
      } else {
        CHECK(close(q.real, -quaternion<T>::identity(), 2 * epsilon<T>));
        CHECK(try_log(-q).has_value());  // Goldman Appendix A: negate first
      }
      // ScLERP from the identity: unit and finite for every t, exact ends.
      for (const T t : {T(0), T(0.25), T(0.5), T(1)}) {
        const dual_quaternion<T> m = sclerp(dual_quaternion<T>::identity(), q, t);
        CHECK(all_finite(m));
        CHECK(is_unit(m, T(64) * epsilon<T>));
      }
      CHECK(close_up_to_sign(sclerp(dual_quaternion<T>::identity(), q, T(1)), q, trip_tol));
      // The matrix round trip (to_mat4 / try_from_mat4) holds at every angle, θ = π included.
      const auto back = try_from_mat4(to_mat4(q));
      REQUIRE(back.has_value());
      CHECK(close_up_to_sign(*back, q, trip_tol));
    }
  }
}

TEMPLATE_TEST_CASE("to_screw recovers the angle at the edges (mod the sign of q)", "[edge][angle]", float, double) {
  using T = TestType;
  const line<T> axis = line<T>::from_point_direction({T(1), T(0), T(0)}, {T(0), T(0), T(1)});
  for (const T angle : edge_angles<T>()) {
    INFO("angle " << angle);
    const screw_parameters<T> s = to_screw(dual_quaternion<T>::screw(angle, T(0.5), axis));
    // Below |vec q0| ≤ ε the motion is a pure translation (screw.hpp threshold): 1e-8 rounds to
    // 0 in float (|w| = 5e-9 < ε) and stays 1e-8 in double. Elsewhere θ comes back to ~2 ε·π.
    const T expected = (angle < T(2) * epsilon<T>) ? T(0) : angle;
    CHECK(std::fabs(s.angle - expected) <= T(16) * epsilon<T> + (angle == T(1e-8) ? T(1e-8) : T(0)));
    CHECK(std::fabs(s.distance - T(0.5)) <= T(16) * epsilon<T>);
  }
}

TEMPLATE_TEST_CASE("quaternion log/pow/slerp at the edges", "[edge][angle]", float, double) {
  using T = TestType;
  const vec3<T> axis = normalize(vec3<T>{T(1), T(-2), T(2)});
  for (const T angle : edge_angles<T>()) {
    INFO("angle " << angle);
    const quaternion<T> q = quaternion<T>::rotation(angle, axis);
    CHECK(all_finite(q));
    const auto l = try_log(q);
    // Only the rotation by exactly 2π (q = −1, a negative real) has no log. In float and
    // double sin(π) ≠ 0, so the vector part is tiny but nonzero and log exists: the axis of
    // a rotation by 2π is determined numerically by the rounding. Accept both, demand finite.
    if (l) {
      CHECK(all_finite(*l));
      CHECK(close(exp(*l), q, T(16) * epsilon<T>));
    }
    const quaternion<T> p = pow(q, T(0.5));  // fast path: never NaN
    CHECK(all_finite(p));
    CHECK(all_finite(slerp(quaternion<T>::identity(), q, T(0.5))));
    CHECK(is_unit(slerp(quaternion<T>::identity(), q, T(0.5)), T(8) * epsilon<T>));
  }
  // Exactly −1: empty, and the fast path asserts and returns its documented fallback.
  const quaternion<T> minus_one{T(-1), T(0), T(0), T(0)};
  CHECK_FALSE(try_log(minus_one).has_value());
  CHECK_FALSE(try_pow(minus_one, T(0.5)).has_value());
  assertion_probe probe;
  CHECK(log(minus_one) == quaternion<T>::zero());
  CHECK(probe.failures() == assertion_probe::expected(1));
}

// ---- antipodal quaternions ----------------------------------------------------------------

TEMPLATE_TEST_CASE("antipodal inputs: slerp, sclerp and blend take the shortest path", "[edge][antipodal]", float, double) {
  using T = TestType;
  random_source<T> rng(902);
  for (int trial = 0; trial < dualq::test::random_cases; ++trial) {
    const quaternion<T> p = rng.unit_quaternion();
    const dual_quaternion<T> a = rng.rigid_motion();
    const T t = rng.uniform(T(0), T(1));
    const T tol = 32 * epsilon<T> * T(8);  // a dozen roundings on values ≤ |t|/2 + 1
    // slerp(p, −p) is the constant p: −p is the same rotation.
    CHECK(close(slerp(p, -p, t), p, T(8) * epsilon<T>));
    // ScLERP(a, −a) is the constant a (the relative motion is the identity after the sign rule).
    CHECK(close(sclerp(a, -a, t), a, tol));
    // DLB of a and −a with equal weights is a, not empty.
    const auto b = try_blend({a, -a}, {T(0.5), T(0.5)});
    REQUIRE(b.has_value());
    CHECK(close(*b, a, tol));
    // Weights that cancel exactly: the real part of the sum is 0, so empty (Goldman §1.6.3 DLB).
    CHECK_FALSE(try_blend({a, a}, {T(1), T(-1)}).has_value());
    // A relative rotation by exactly π (p·q = 0): slerp is unit and finite either way.
    const quaternion<T> q = p * quaternion<T>{T(0), T(1), T(0), T(0)};
    const quaternion<T> m = slerp(p, q, t);
    CHECK(all_finite(m));
    CHECK(is_unit(m, T(16) * epsilon<T>));
  }
}

// ---- real parts of extreme norm -----------------------------------------------------------

TEMPLATE_TEST_CASE("scaled real parts inside the overflow-safe range normalize exactly", "[edge][scale]", float, double) {
  using T = TestType;
  // |q0|² must stay a normal number: |q0| ∈ (√min, √max) ≈ (1e-19, 1e19) in float and
  // (1e-154, 1e154) in double. Inside that range every checked twin is non-empty and exact.
  const dual_quaternion<T> unit = sample_motion<T>();
  for (const T scale : {T(1e-15), T(1e-6), T(1e6), T(1e15)}) {
    INFO("scale " << scale);
    const dual_quaternion<T> q = scale * unit;
    const auto n = try_normalize(q);
    REQUIRE(n.has_value());
    CHECK(close(*n, unit, T(16) * epsilon<T> * T(2)));  // a few roundings on |q1| ≤ 2
    REQUIRE(try_inverse(q).has_value());
    CHECK(close(*try_inverse(q) * q, dual_quaternion<T>::identity(), T(64) * epsilon<T>));
    const auto l = try_log(q);
    REQUIRE(l.has_value());
    CHECK(close(l->real.w, std::log(scale), T(8) * epsilon<T> * std::fmax(T(1), std::fabs(std::log(scale)))));
    CHECK(all_finite(*l));
    REQUIRE(try_pow(q, T(0.5)).has_value());
    CHECK(all_finite(*try_pow(q, T(0.5))));
  }
}

TEST_CASE("double: real parts of norm 1e-30 and 1e30 normalize, invert and have a log", "[edge][scale]") {
  using T = double;
  const dual_quaternion<T> unit = sample_motion<T>();
  for (const T scale : {1e-30, 1e30}) {
    INFO("scale " << scale);
    const dual_quaternion<T> q = scale * unit;
    const auto n = try_normalize(q);
    REQUIRE(n.has_value());
    CHECK(close(*n, unit, 32 * epsilon<T>));
    const auto inv = try_inverse(q);
    REQUIRE(inv.has_value());
    CHECK(close(*inv * q, dual_quaternion<T>::identity(), 64 * epsilon<T>));
    REQUIRE(try_log(q).has_value());
    CHECK(all_finite(*try_log(q)));
  }
}

TEST_CASE("float: real parts of norm 1e-30 and 1e30 (|q0|² under/overflows)", "[edge][scale][finding]") {
  // Finding F1 (docs/reliability.md): try_normalize / try_inverse / try_log / try_norm form
  // |q0|² directly, so in float a q0 of norm 1e-30 (|q0|² = 1e-60 → 0) is reported empty and a
  // q0 of norm 1e30 (|q0|² → inf) is empty for try_normalize/try_log and gives the ZERO
  // quaternion from try_inverse. Both are valid inputs (q0 ≠ 0, finite, results representable).
  using T = float;
  const dual_quaternion<T> unit = sample_motion<T>();
  for (const T scale : {1e-30f, 1e30f}) {
    INFO("scale " << scale);
    const dual_quaternion<T> q = scale * unit;
    const auto n = try_normalize(q);
    CHECK(n.has_value());
    if (n) CHECK(close(*n, unit, 32 * epsilon<T>));
    const auto inv = try_inverse(q);
    CHECK(inv.has_value());
    if (inv) CHECK(close(*inv * q, dual_quaternion<T>::identity(), 64 * epsilon<T>));
    CHECK(try_log(q).has_value());
    CHECK(try_norm(q).has_value());
  }
}

TEMPLATE_TEST_CASE("denormal and zero real parts", "[edge][denormal]", float, double) {
  using T = TestType;
  const T denormal = std::numeric_limits<T>::denorm_min() * T(16);
  REQUIRE(std::fpclassify(denormal) == FP_SUBNORMAL);
  // q0 = 0 exactly: every checked twin is empty (Goldman Appendix A), the fast paths assert and
  // return their documented fallbacks, all finite.
  const dual_quaternion<T> pure_dual{quaternion<T>::zero(), {T(1), T(2), T(3), T(4)}};
  CHECK_FALSE(try_normalize(pure_dual).has_value());
  CHECK_FALSE(try_inverse(pure_dual).has_value());
  CHECK_FALSE(try_log(pure_dual).has_value());
  CHECK_FALSE(try_pow(pure_dual, T(0.5)).has_value());
  CHECK_FALSE(try_norm(pure_dual).has_value());
  CHECK_FALSE(try_to_screw(pure_dual).has_value());
  {
    assertion_probe probe;
    CHECK(normalize(pure_dual) == dual_quaternion<T>::identity());
    CHECK(inverse(pure_dual) == dual_quaternion<T>::zero());
    CHECK(log(pure_dual) == dual_quaternion<T>::zero());
    CHECK(pow(pure_dual, T(0.5)) == dual_quaternion<T>::identity());
    CHECK(probe.failures() == assertion_probe::expected(4));
  }
  // A denormal real part: whatever the checked twin says, it never returns a non-finite value
  // or a non-unit "normalized" result.
  const dual_quaternion<T> tiny{{denormal, T(0), T(0), T(0)}, {T(0), denormal, T(0), T(0)}};
  if (const auto n = try_normalize(tiny)) {
    CHECK(all_finite(*n));
    CHECK(is_unit(*n, T(8) * epsilon<T>));
  }
  if (const auto l = try_log(tiny)) CHECK(all_finite(*l));
  // Denormal points, vectors and angles pass through the motions as ordinary tiny numbers.
  const dual_quaternion<T> q = sample_motion<T>();
  CHECK(all_finite(transform(q, point<T>::at({denormal, -denormal, denormal}))));
  CHECK(all_finite(transform(q, vec3<T>{denormal, denormal, T(0)})));
  const dual_quaternion<T> r = dual_quaternion<T>::rotation(denormal, vec3<T>{T(0), T(0), T(1)});
  CHECK(all_finite(r));
  CHECK(close(r, dual_quaternion<T>::identity(), epsilon<T>));
  CHECK(all_finite(to_screw(r)));
  CHECK(all_finite(*try_log(r)));
}

TEST_CASE("denormal real part in float and double: normalize is not empty", "[edge][denormal][finding]") {
  // Finding F1 again: q0 = (denormal, 0, 0, 0) is a nonzero real part whose normalization is
  // exactly O, but |q0|² underflows to 0 and every checked twin reports empty.
  const dual_quaternion<float> f{{1e-40f, 0, 0, 0}, {0, 0, 0, 0}};
  const dual_quaternion<double> d{{1e-310, 0, 0, 0}, {0, 0, 0, 0}};
  CHECK(try_normalize(f).has_value());
  CHECK(try_normalize(d).has_value());
  CHECK(try_log(f).has_value());
  CHECK(try_log(d).has_value());
}

TEMPLATE_TEST_CASE("dual numbers at the edges of their domains", "[edge][dual_number]", float, double) {
  using T = TestType;
  // Checked twins empty exactly at the book's boundary (Goldman §1.1 table).
  CHECK_FALSE(try_inverse(dual_number<T>{T(0), T(1)}).has_value());
  CHECK(try_inverse(dual_number<T>{std::numeric_limits<T>::min(), T(0)}).has_value());
  CHECK_FALSE(try_sqrt(dual_number<T>{T(0), T(1)}).has_value());
  CHECK(try_sqrt(dual_number<T>{std::numeric_limits<T>::denorm_min(), T(1)}).has_value());
  CHECK_FALSE(try_log(dual_number<T>{T(0), T(1)}).has_value());
  CHECK_FALSE(try_log(dual_number<T>{T(-1), T(1)}).has_value());
  CHECK_FALSE(try_acos(dual_number<T>{T(1), T(1)}).has_value());
  CHECK_FALSE(try_acos(dual_number<T>{T(-1), T(1)}).has_value());
  const T below_one = T(1) - epsilon<T>;
  REQUIRE(try_acos(dual_number<T>{below_one, T(1)}).has_value());
  CHECK(all_finite(*try_acos(dual_number<T>{below_one, T(1)})));
  CHECK_FALSE(try_atan2(dual_number<T>{T(0), T(1)}, dual_number<T>{T(0), T(1)}).has_value());
  CHECK_FALSE(try_pow(dual_number<T>{T(-1), T(1)}, T(0.5)).has_value());
  CHECK(try_pow(dual_number<T>{T(-1), T(1)}, T(2)).has_value());
  // Fast paths inside their domains: finite, including the smallest normal real part.
  const T tiny = std::numeric_limits<T>::min();
  CHECK(all_finite(sqrt(dual_number<T>{tiny, T(1e-3)})));
  CHECK(all_finite(log(dual_number<T>{tiny, T(0)})));
  CHECK(all_finite(atan2(dual_number<T>{T(1e-8), T(0)}, dual_number<T>{T(-1), T(0)})));
  CHECK(all_finite(tan(dual_number<T>{pi<T> / 2, T(0)})));  // cos(fl(π/2)) ≠ 0: total in practice
  // Inverse of a real part 1e-15 (|a|² = 1e-30 is still normal in float): exact.
  const dual_number<T> small{T(1e-15), T(1e-20)};
  CHECK(close(inverse(small) * small, dual_number<T>{T(1), T(0)}, T(4) * epsilon<T>));
}

TEMPLATE_TEST_CASE("dual number inverse/atan2 of tiny real parts (a² underflows)", "[edge][dual_number][finding]", float, double) {
  // Finding F2: try_inverse(a + bε) computes −b/(a·a). For |a| below √min (1e-19 in float,
  // 1e-154 in double) a·a underflows to 0 and the dual part is ±inf (or NaN = 0/0 when b = 0)
  // although −b/a² is representable; −(b/a)/a is exact. try_atan2 forms x0² + y0² and is
  // empty for (x0, y0) = (1e-30, 0) ≠ 0 in float.
  using T = TestType;
  const T a = std::is_same<T, float>::value ? T(1e-23) : T(1e-160);
  const T b = std::is_same<T, float>::value ? T(1e-30) : T(1e-300);
  const auto inv = try_inverse(dual_number<T>{a, b});
  REQUIRE(inv.has_value());
  CHECK(all_finite(inv->dual));
  CHECK(close(((inv->dual * a) * a) / b, T(-1), T(8) * epsilon<T>));
  const auto zero_dual = try_inverse(dual_number<T>{a, T(0)});
  REQUIRE(zero_dual.has_value());
  CHECK(zero_dual->dual == T(0));  // −0/(a·a) = 0/0 = NaN today
  CHECK(try_atan2(dual_number<T>{T(0), T(0)}, dual_number<T>{a, T(0)}).has_value());
}

// ---- lines with tiny directions -----------------------------------------------------------

TEMPLATE_TEST_CASE("lines with small directions normalize to unit lines", "[edge][line]", float, double) {
  using T = TestType;
  // |v|² must stay normal (|v| > √min): then normalize(line), screw and rotation about the line are
  // exact. v = 0 exactly is the line at infinity: empty / assert.
  for (const T size : {T(1e-6), T(1e-12), T(1e-18)}) {
    INFO("|v| = " << size);
    const line<T> l{{size, T(0), T(0)}, {T(0), size * T(2), T(0)}};
    const auto u = try_normalize(l);
    REQUIRE(u.has_value());
    CHECK(std::fabs(length(u->direction) - T(1)) <= T(4) * epsilon<T>);
    CHECK(close(u->moment, vec3<T>{T(0), T(2), T(0)}, T(4) * epsilon<T>));
    const dual_quaternion<T> q = dual_quaternion<T>::screw(T(1), T(0.5), l);
    CHECK(is_unit(q, T(8) * epsilon<T>));
    CHECK(close(q, dual_quaternion<T>::screw(T(1), T(0.5), *u), T(8) * epsilon<T>));
  }
  const line<T> at_infinity{vec3<T>::zero(), {T(1), T(0), T(0)}};
  CHECK_FALSE(try_normalize(at_infinity).has_value());
  assertion_probe probe;
  CHECK(dual_quaternion<T>::screw(T(1), T(1), at_infinity) == dual_quaternion<T>::identity());
  CHECK(normalize(at_infinity) == at_infinity);
  CHECK(probe.failures() == assertion_probe::expected(2));
}

TEMPLATE_TEST_CASE("lines with a direction of size 1e-20 and 1e-30", "[edge][line][finding]", float, double) {
  // Finding F3: length() squares the direction. In float |v| = 1e-20 gives a subnormal |v|² and
  // try_normalize returns a direction with | |u| − 1 | ≈ 2.6e-6 (22 ε); |v| = 1e-30 gives |v|² = 0:
  // try_normalize is empty and dual_quaternion::screw / rotation(angle, line) ASSERT "zero
  // direction" for a nonzero direction (and return the identity). Same for
  // quaternion::rotation(angle, axis) with a tiny axis. Double is fine at these sizes (its
  // limit is |v| ≈ 1e-154).
  using T = TestType;
  for (const T size : {T(1e-20), T(1e-30)}) {
    INFO("|v| = " << size);
    const line<T> l{{size, T(0), T(0)}, {T(0), size, T(0)}};
    const auto u = try_normalize(l);
    CHECK(u.has_value());
    if (u) CHECK(std::fabs(length(u->direction) - T(1)) <= T(4) * epsilon<T>);
    assertion_probe probe;
    const dual_quaternion<T> q = dual_quaternion<T>::screw(T(1), T(0), l);
    CHECK(probe.failures() == 0);
    CHECK(is_unit(q, T(8) * epsilon<T>));
    CHECK(std::fabs(norm(quaternion<T>::rotation(T(1), vec3<T>{size, T(0), T(0)})) - T(1)) <= T(4) * epsilon<T>);
  }
}

// ---- eye near the screen ------------------------------------------------------------------

TEMPLATE_TEST_CASE("perspective with the eye 1e-12 from the screen", "[edge][perspective]", float, double) {
  using T = TestType;
  const plane<T> screen{{T(0), T(0), T(1)}, T(-0.5)};  // z = 0.5
  const vec3<T> eye{T(0.25), T(-0.5), T(0.5) + T(1e-12)};
  const auto projection = perspective<T>::try_projection(eye, screen);
  const auto pseudo = perspective<T>::try_pseudo(eye, screen);
  // perspective.hpp: "h = 0" means |h| ≤ 64 ε (|E|∞ + |d|), the rounding noise of the scene.
  // In double the height 1e-12 is far above that (~1.4e-14): accepted. In float 0.5 + 1e-12
  // rounds to 0.5 itself, h = 0 exactly: rejected.
  if (std::is_same<T, double>::value) {
    REQUIRE(projection.has_value());
    REQUIRE(pseudo.has_value());
    CHECK(std::fabs(projection->height() - T(1e-12)) <= T(1e-12) * T(1e-3));
    // Images of ordinary points are finite; a point on the screen is fixed (b = 0).
    const point<T> on_screen = point<T>::at({T(1), T(2), T(0.5)});
    const point<T> image = projection->apply(on_screen);
    REQUIRE(all_finite(image));
    CHECK(close(affine(image), on_screen.weighted_position, T(1e-3)));  // b/h rounding: |b| ≲ ε/1e-12
    CHECK(all_finite(projection->apply(point<T>::at({T(3), T(-1), T(-2)}))));
    CHECK(all_finite(pseudo->apply(point<T>::at({T(3), T(-1), T(-2)}))));
    CHECK(all_finite(projection->to_mat4()));
    CHECK(all_finite(pseudo->to_mat4()));
  } else {
    CHECK_FALSE(projection.has_value());
    CHECK_FALSE(pseudo.has_value());
  }
  // Just inside the domain for both types: 1e-3 above the screen.
  const auto near = perspective<T>::try_projection({T(0.25), T(-0.5), T(0.501)}, screen);
  REQUIRE(near.has_value());
  CHECK(all_finite(near->apply(point<T>::at({T(3), T(-1), T(-2)}))));
  // The eye exactly on the screen: empty (Goldman §1.7, h = 0), and the fast builder asserts and
  // falls back to a finite map.
  const vec3<T> on{T(0.25), T(-0.5), T(0.5)};
  CHECK_FALSE(perspective<T>::try_projection(on, screen).has_value());
  CHECK_FALSE(perspective<T>::try_pseudo(on, screen).has_value());
  assertion_probe probe;
  const perspective<T> fallback = perspective<T>::projection(on, screen);
  CHECK(probe.failures() == assertion_probe::expected(1));
  CHECK(all_finite(fallback.to_mat4()));
  // A zero screen normal is not a plane: empty.
  CHECK_FALSE(perspective<T>::try_projection(eye, plane<T>{vec3<T>::zero(), T(1)}).has_value());
  // The image of the eye itself is the zero vector: try_apply empty (Goldman §1.7.3).
  CHECK_FALSE(near->try_apply(point<T>::at(near->eye())).has_value());
  // A point on the vanishing plane (b = h): mass 0, a direction, finite — never divided.
  const point<T> vanishing = near->apply(point<T>::at({T(5), T(5), T(0.501)}));
  CHECK(all_finite(vanishing));
  CHECK(std::fabs(vanishing.mass) <= T(64) * epsilon<T> / T(1e-3));  // b/h rounding
}

// ---- matrices at the edge of rigidity ----------------------------------------------------

TEMPLATE_TEST_CASE("try_from_mat4 is empty exactly for non-rigid matrices", "[edge][convert]", float, double) {
  using T = TestType;
  const mat4<T> rigid = to_mat4(sample_motion<T>());
  REQUIRE(try_from_mat4(rigid).has_value());
  const T tol = default_tolerance<T>;
  // A scaling just inside the tolerance passes, just outside fails.
  mat4<T> inside = rigid, outside = rigid;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      inside(i, j) *= T(1) + tol / T(4);   // RᵀR − I ≈ tol/2 on the diagonal
      outside(i, j) *= T(1) + tol * T(2);  // ≈ 4 tol
    }
  const auto in = try_from_mat4(inside);
  REQUIRE(in.has_value());
  CHECK(is_unit(*in, T(8) * epsilon<T>));  // the result is renormalized whatever the input
  CHECK_FALSE(try_from_mat4(outside).has_value());
  // A reflection (det −1), a projective bottom row, NaN and Inf entries: empty.
  mat4<T> mirror = rigid;
  for (std::size_t i = 0; i < 3; ++i) mirror(i, 0) = -mirror(i, 0);
  CHECK_FALSE(try_from_mat4(mirror).has_value());
  mat4<T> projective = rigid;
  projective(3, 2) = T(0.5);
  CHECK_FALSE(try_from_mat4(projective).has_value());
  mat4<T> with_nan = rigid;
  with_nan(1, 1) = std::numeric_limits<T>::quiet_NaN();
  CHECK_FALSE(try_from_mat4(with_nan).has_value());
  mat4<T> with_inf = rigid;
  with_inf(0, 3) = std::numeric_limits<T>::infinity();
  CHECK_FALSE(try_from_mat4(with_inf).has_value());
  CHECK_FALSE(try_from_mat4(mat4<T>::zero()).has_value());
  // Rotations by exactly π about each axis and about a diagonal (Shepperd's hard cases).
  for (const vec3<T>& axis : {vec3<T>::unit_x(), vec3<T>::unit_y(), vec3<T>::unit_z(), normalize(vec3<T>{T(1), T(1), T(1)})}) {
    const dual_quaternion<T> half_turn = dual_quaternion<T>::from_rotation_translation(quaternion<T>::rotation(pi<T>, axis), {T(1), T(2), T(3)});
    const auto back = try_from_mat4(to_mat4(half_turn));
    REQUIRE(back.has_value());
    CHECK(close_up_to_sign(*back, half_turn, T(32) * epsilon<T> * T(4)));
  }
}

// ---- fast paths inside their domains never produce NaN or Inf -----------------------------

TEMPLATE_TEST_CASE("fast paths are finite on random inputs inside their domains, large and small", "[edge][finite]", float, double) {
  using T = TestType;
  random_source<T> rng(903);
  // Motions with translations from 1e-6 to 1e3 (float) / 1e7 (double), points as far. Beyond
  // that is_unit() rejects valid motions (finding F4, next test case), so the fast paths that
  // assert is_unit would fire on rounding alone.
  const T largest = std::is_same<T, float>::value ? T(3) : T(7);
  for (int trial = 0; trial < dualq::test::random_cases; ++trial) {
    const T range = std::pow(T(10), rng.uniform(T(-6), largest));
    const dual_quaternion<T> q = rng.rigid_motion(range);
    const point<T> x = rng.any_point(range);
    const plane<T> p = rng.any_plane(range);
    const line<T> l = rng.any_line(range);
    CHECK(all_finite(transform(q, x)));
    CHECK(all_finite(transform(q, p)));
    CHECK(all_finite(transform(q, l)));
    CHECK(all_finite(to_screw(q)));
    CHECK(all_finite(log(q)));
    CHECK(all_finite(pow(q, rng.uniform(T(-2), T(2)))));
    CHECK(all_finite(sclerp(q, rng.rigid_motion(range), rng.uniform(T(0), T(1)))));
    CHECK(all_finite(normalize(q * rng.uniform(T(0.5), T(2)))));
    CHECK(all_finite(to_mat4(q)));
    CHECK(all_finite(reflect(p, x)));
    CHECK(all_finite(reflect(p, l)));
    CHECK(all_finite(inverse(q)));
  }
}

TEMPLATE_TEST_CASE("unit dual quaternions with large translations pass is_unit", "[edge][finite][finding]", float, double) {
  // Finding F4: is_unit(q) tests |q0·q1| ≤ tolerance with an ABSOLUTE tolerance, but q1 = t q0/2
  // grows with the translation, and so does the rounding of q0·q1 (≈ ε |t|). A correctly
  // rounded rigid motion with |t| ≈ 1e5 (float) or 1e9 (double) fails is_unit (measured: 53% of
  // random motions with translation components up to 1e5 in float, 24% up to 1e9 in double;
  // the first rejections appear at 1e4 in float), and every fast
  // path that asserts is_unit (to_screw, sclerp, to_mat4, transform(line), ...) fires on it.
  // A relative test |q0·q1| ≤ tolerance·max(1, |q1|) would accept them.
  using T = TestType;
  random_source<T> rng(904);
  const T range = std::is_same<T, float>::value ? T(1e5) : T(1e9);
  int rejected = 0;
  for (int trial = 0; trial < 1000; ++trial)
    if (!is_unit(rng.rigid_motion(range))) ++rejected;
  CHECK(rejected == 0);
}

TEMPLATE_TEST_CASE("components near the largest finite value and subnormal line directions normalize exactly", "[edge][scale][finding]", float, double) {
  using T = TestType;
  // Found by fuzz_normalize: the rescaling power of two was rounded up to 2^128 (float) and
  // overflowed for components ≥ 2^127; it is now the power of two just below max|c|.
  const T huge = std::numeric_limits<T>::max() / T(2);
  const auto q = try_normalize(quaternion<T>{-huge, T(0), T(0), T(0)});
  REQUIRE(q.has_value());
  CHECK(*q == quaternion<T>{T(-1), T(0), T(0), T(0)});
  const auto dq = try_normalize(dual_quaternion<T>{{-huge, T(0), T(0), T(0)}, quaternion<T>::zero()});
  REQUIRE(dq.has_value());
  CHECK(dq->real == quaternion<T>{T(-1), T(0), T(0), T(0)});
  CHECK(close(length(*try_normalize(vec3<T>{huge, huge, T(0)})), T(1), 2 * epsilon<T>));
  // A line whose direction is subnormal: the unit line is exactly unit (rescaled first).
  const T tiny = std::numeric_limits<T>::denorm_min();
  const auto l = try_normalize(line<T>{{T(3) * tiny, T(4) * tiny, T(0)}, vec3<T>::zero()});
  REQUIRE(l.has_value());
  CHECK(close(l->direction, vec3<T>{T(0.6), T(0.8), T(0)}, 2 * epsilon<T>));
  // The moment of a unit line must be representable: m/|v| overflowing gives empty.
  CHECK_FALSE(try_normalize(line<T>{{tiny, T(0), T(0)}, {T(0), huge, T(0)}}).has_value());
}
