// Tests for dualq/interpolation.hpp (Goldman §1.6): ScLERP against GLM matrices built from screw
// parameters read off M0⁻¹M1, the exact end points, constant screw velocity, unit values,
// the laws of exp, log and pow (power series, inverse pairs, q^a q^b = q^{a+b}), DLB, the
// Python reference values, every degenerate case of Goldman §1.6 / Appendix A, the checked twins
// and the assertions; quaternion slerp against glm::slerp.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <dualq/glm.hpp>
#include <dualq/interpolation.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"
#include "support/screw_reference.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::pi;
using dualq::test::scaled;

namespace {
template <class T>
bool all_finite(const dual_quaternion<T>& q) {
  for (const T x : {q.real.w, q.real.x, q.real.y, q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z})
    if (!std::isfinite(x)) return false;
  return true;
}
/// |q0|² − 1 and q0·q1 both within tol (a tighter is_unit with the caller's tolerance).
template <class T>
bool unit_within(const dual_quaternion<T>& q, T tol) {
  return std::fabs(dot(q.real, q.real) - T(1)) <= tol && std::fabs(dot(q.real, q.dual)) <= tol;
}
/// Σ_{k=0}^{terms} ξᵏ/k! with dual quaternion products, in double.
dual_quaternion<double> exp_series(const dual_quaternion<double>& xi, int terms) {
  dual_quaternion<double> sum = dual_quaternion<double>::identity();
  dual_quaternion<double> term = dual_quaternion<double>::identity();
  for (int k = 1; k <= terms; ++k) {
    term = (1.0 / k) * (term * xi);
    sum += term;
  }
  return sum;
}
template <class T>
dual_quaternion<double> to_double(const dual_quaternion<T>& q) {
  return {{double(q.real.w), double(q.real.x), double(q.real.y), double(q.real.z)},
          {double(q.dual.w), double(q.dual.x), double(q.dual.y), double(q.dual.z)}};
}
template <class T>
dual_quaternion<T> from_double(const dual_quaternion<double>& q) {
  return {{T(q.real.w), T(q.real.x), T(q.real.y), T(q.real.z)}, {T(q.dual.w), T(q.dual.x), T(q.dual.y), T(q.dual.z)}};
}
/// A pure dual quaternion a + ε b.
template <class T>
dual_quaternion<T> pure(const vec3<T>& a, const vec3<T>& b) {
  return {quaternion<T>::pure(a), quaternion<T>::pure(b)};
}
}  // namespace

TEMPLATE_TEST_CASE("sclerp moves points like M0 · screw(tθ, td) from the matrix of M0⁻¹M1 (Goldman §1.6.3)", "[interpolation][sclerp]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1601);
  int compared = 0;
  for (int i = 0; i < dualq::test::random_cases * 2; ++i) {
    const quaternion<T> r0 = rng.unit_quaternion(), r1 = rng.unit_quaternion();
    const vec3<T> v0 = rng.vector(5), v1 = rng.vector(5);
    dual_quaternion<T> a = dual_quaternion<T>::from_rotation_translation(r0, v0);
    dual_quaternion<T> b = dual_quaternion<T>::from_rotation_translation(r1, v1);
    // Either representative of each end: the sign rule must make this irrelevant.
    if (i % 3 == 1) b = -b;
    if (i % 5 == 2) a = -a;
    const T t = rng.uniform(T(-0.5), T(1.5));  // extrapolation included
    // Reference, in double from GLM matrices only: the relative motion M0⁻¹M1 as a screw
    // (θ ∈ [0, π], the principal logarithm), then M_t = M0 · screw(tθ, t d) about its axis.
    const auto m0 = dualq::test::rigid_matrix(r0, v0);
    const auto relative = glm::inverse(m0) * dualq::test::rigid_matrix(r1, v1);
    const auto ms = dualq::test::screw_of_matrix(relative);
    // The matrix route reads the axis from the skew part, of size sin θ: keep θ within 0.01 of
    // neither 0 nor π (θ near 0 and θ = π are tested on their own below).
    if (ms.angle < 0.01 || ms.angle > double(pi<T>) - 0.01) continue;
    ++compared;
    const auto expected = m0 * dualq::test::screw_matrix(double(t) * ms.angle, double(t) * ms.distance, ms.direction, ms.point);
    const dual_quaternion<T> q = sclerp(a, b, t);
    REQUIRE(all_finite(q));
    CHECK(unit_within(q, T(64) * epsilon<T> * T(10)));  // every value unit: a few products of values ≤ 10
    // Inputs rounded to T, one log/exp and three products on translations ≤ 20 (|t| ≤ 1.5);
    // the double reference divides by sin θ ≥ 0.01. Measured worst: 194 ε (float), 413 ε (double).
    const T tol = T(64) * epsilon<T> * T(20);
    for (int k = 0; k < 3; ++k) {
      const vec3<T> p = rng.vector(5);
      const vec3<T> want = dualq::test::from_dvec3<T>(dualq::test::apply(expected, dualq::test::to_dvec3(p)));
      CHECK(close(dualq::test::move_point(q, p), want, tol));
    }
  }
  CHECK(compared > dualq::test::random_cases);
}

TEMPLATE_TEST_CASE("sclerp: exact end points, constant screw velocity, extrapolation", "[interpolation][sclerp]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1602);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> a = rng.rigid_motion(5);
    dual_quaternion<T> b = rng.rigid_motion(5);
    if (i % 2 == 1) b = -b;
    const dual_quaternion<T> aligned = dot(a.real, b.real) < T(0) ? -b : b;
    // End points are exact (not merely close): x⁰ = O exactly and the far end is evaluated
    // from b (Goldman §1.6.3 written from the nearer end).
    CHECK(sclerp(a, b, T(0)) == a);
    CHECK(sclerp(a, b, T(1)) == aligned);
    // Constant screw velocity: q(t)* q(t + h) = (a* b)^h for every t (8 equal steps).
    const dual_quaternion<T> step = quaternion_conjugate(sclerp(a, b, T(0))) * sclerp(a, b, T(0.125));
    const dual_quaternion<T> relative = quaternion_conjugate(a) * aligned;
    const T tol = T(128) * epsilon<T> * T(10);  // a few products and one exp/log on values ≤ 10
    CHECK(close(step, pow(relative, T(0.125)), tol));
    for (int k = 1; k < 8; ++k) {
      const dual_quaternion<T> here = sclerp(a, b, T(k) / T(8)), next = sclerp(a, b, T(k + 1) / T(8));
      CHECK(close(quaternion_conjugate(here) * next, step, tol));
    }
    // Extrapolation along the same screw: t = 2 is a (a* b)², t = −1 is a (a* b)⁻¹.
    CHECK(close(sclerp(a, b, T(2)), a * relative * relative, T(2) * tol));
    CHECK(close(sclerp(a, b, T(-1)), a * quaternion_conjugate(relative), T(2) * tol));
    // The two closed forms of Goldman §1.6.3 agree: a (a* b)ᵗ = (b a*)ᵗ a.
    const T t = rng.uniform(T(0), T(1));
    CHECK(close(sclerp(a, b, t), pow(aligned * quaternion_conjugate(a), t) * a, tol));
  }
}

TEMPLATE_TEST_CASE("sclerp for t in [0, 1] (first-quadrant kernels) equals a exp(t log(a* b))", "[interpolation][sclerp]", float, double) {
  // For t in [0, 1] sclerp takes the first-quadrant atan2 and the unreduced sin/cos
  // (interpolation.hpp, detail::power_range::interpolation); here it is compared with the
  // power built from log and exp (Goldman §1.6.2), which shares neither kernel path, on random
  // motions and on relative turns near the limits of that range: about π (φ → π/2, tφ → π/4
  // at t = ½), 1e-6 rad, none (pure translations, identical ends). t = ½ and its neighbours
  // switch the nearer end; t just outside [0, 1] takes the general kernels and must continue
  // the same curve.
  using T = TestType;
  dualq::test::random_source<T> rng(1603);
  const T tol = T(128) * epsilon<T> * T(10);  // as above: a few products and one exp/log on values ≤ 10
  const T ts[] = {T(0), T(1e-30), T(0.125), std::nextafter(T(0.5), T(0)), T(0.5), std::nextafter(T(0.5), T(1)),
                  T(0.875), std::nextafter(T(1), T(0)), T(1)};
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> a = rng.rigid_motion(5);
    const vec3<T> axis = rng.unit_vector();
    dual_quaternion<T> b = rng.rigid_motion(5);
    switch (i % 6) {
      case 1: b = dual_quaternion<T>::rotation(pi<T> - T(1e-3), axis) * a; break;
      case 2: b = dual_quaternion<T>::rotation(T(1e-6), axis) * a; break;
      case 3: b = dual_quaternion<T>::translation(rng.vector(T(2))) * a; break;
      case 4: b = -a; break;
      default: break;
    }
    const dual_quaternion<T> aligned = dot(a.real, b.real) < T(0) ? -b : b;
    const dual_quaternion<T> relative = quaternion_conjugate(a) * aligned;
    for (const T t : ts) {
      INFO("case " << i << ", t = " << t);
      const dual_quaternion<T> got = sclerp(a, b, t);
      CHECK(all_finite(got));
      CHECK(close(got, a * pow(relative, t), tol));
    }
    // Across the ends of [0, 1] the general kernels continue the same screw.
    const T below = -T(1e-3), above = T(1) + T(1e-3);
    CHECK(close(sclerp(a, b, below), a * pow(relative, below), tol));
    CHECK(close(sclerp(a, b, above), a * pow(relative, above), tol));
  }
}

TEMPLATE_TEST_CASE("sclerp agrees with the Python reference", "[interpolation][sclerp][reference]", double) {
  using T = TestType;
  // dq_screw(0.7, 1.3, unit([0.3, 1, −0.2]), [1, −2, 0.5]) and dq_screw(2.9, −0.4,
  // unit([−0.5, 0.1, 1]), [−1, 0.2, 2]) of tests/reference/dualq_reference.py; values printed by it.
  const dual_quaternion<T> a = dual_quaternion<T>::screw(0.7, 1.3, line<T>::from_point_direction({1, -2, 0.5}, {0.3, 1, -0.2}));
  const dual_quaternion<T> b = dual_quaternion<T>::screw(2.9, -0.4, line<T>::from_point_direction({-1, 0.2, 2}, {-0.5, 0.1, 1}));
  const T tol = 64 * epsilon<T>;  // ~10 roundings of values ≤ 1
  CHECK(close(log(a), {{0, 0.098775691180277708, 0.32925230393425908, -0.065850460786851819}, {0, 0.15051533894137559, 0.72670687082632901, 0.40450997340494688}}, tol));
  CHECK(close(pow(a, 0.3), {{0.9944925627484974, 0.029578287262059785, 0.098594290873532622, -0.019718858174706529}, {-0.020437397921632086, 0.044869655485589792, 0.21693828371554658, 0.1212648090156902}}, tol));
  CHECK(close(sclerp(a, b, 0.37), {{0.8365757218524098, -0.15770112167142097, 0.31251728981054877, 0.42143132465464}, {-0.25231068667751599, 0.17075685170219024, 0.49627215389879858, 0.19673884803861158}}, tol));
  CHECK(close(sclerp(a, b, 0.8), {{0.39642776161238746, -0.3869402577901293, 0.18041103527805796, 0.81275711321045951}, {0.018848766775221404, 0.096607510673382913, 0.16478082158216359, 0.00022255363136097772}}, tol));
  CHECK(close(sclerp(a, b, 1.5), {{-0.56028028898680837, -0.39902196168582138, -0.15706441435634344, 0.70865946801560198}, {0.52794975126634547, -0.30589660677962499, -0.37580090316635018, 0.16187665798158227}}, tol));
  CHECK(close(blend({a, b}, {0.3, 0.7}), {{0.47366806451294163, -0.36285537979850546, 0.20526509897627523, 0.77578397582968039}, {0.0075523431853496831, 0.12975370188549079, 0.22762771374550228, -0.0041499957375258911}}, tol));
  CHECK(close(exp(pure<T>({0.4, -1.1, 0.3}, {2.0, 0.5, -0.7})), {{0.35460513894136636, 0.30952994772876585, -0.85120735625410615, 0.23214746079657436}, {-0.03095299477287659, 1.543055549817741, 0.39954645393269983, -0.54512305014490625}}, tol));
}

TEMPLATE_TEST_CASE("exp equals its power series Σ ξᵏ/k! (Goldman §1.6.2)", "[interpolation][exp]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1603);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    // |a| up to ~2, |b| up to ~3.5; every fourth case with scalar parts (the central factor).
    dual_quaternion<T> xi = pure(rng.vector(T(1.2)), rng.vector(2));
    if (i % 4 == 3) {
      xi.real.w = rng.uniform(T(-0.5), T(0.5));
      xi.dual.w = rng.uniform(-1, 1);
    }
    // 40 terms: the remainder |ξ|⁴⁰/40! · 40 is below 1e-30. Series in double.
    const dual_quaternion<T> series = from_double<T>(exp_series(to_double(xi), 40));
    const T tol = T(64) * epsilon<T> * T(8);  // a dozen roundings of values ≤ 8 (e^{|ξ|})
    CHECK(close(exp(xi), series, tol));
    if (xi.real.w == T(0) && xi.dual.w == T(0)) CHECK(unit_within(exp(xi), T(32) * epsilon<T> * T(4)));
  }
  // Across the switches between Taylor series and quotients (|a| = 1e-4 and 1e-2), and at 0.
  const vec3<T> b{T(0.3), T(-1.2), T(0.7)};
  for (const T x : {T(0), T(1e-9), T(0.99e-4), T(1.01e-4), T(0.99e-2), T(1.01e-2), T(0.5), T(3), T(3.14159)}) {
    CAPTURE(x);
    const vec3<T> a = x * normalize(vec3<T>{T(1), T(-2), T(0.5)});
    const dual_quaternion<T> xi = pure(a, b);
    CHECK(close(exp(xi), from_double<T>(exp_series(to_double(xi), 40)), T(32) * epsilon<T> * T(2)));  // values ≤ 2
  }
  // a = 0 is exact: exp(ε b) = O + ε b.
  CHECK(exp(pure(vec3<T>::zero(), b)) == dual_quaternion<T>{quaternion<T>::identity(), quaternion<T>::pure(b)});
}

TEMPLATE_TEST_CASE("exp(log q) == q and log(exp ξ) == ξ for |a| < π (Goldman §1.6.2)", "[interpolation][log]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1604);
  int compared = 0;
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    dual_quaternion<T> q = rng.rigid_motion(5);
    if (i % 2 == 1) q = -q;  // θ ∈ (π, 2π): log has |a| = θ/2 ∈ (π/2, π)
    // log is singular at q0 = −O (θ = 2π, Goldman Appendix A): its dual part grows like
    // π |t⊥| / |vec q0|, and exp(log q) loses π ε/|vec q0|. Keep |vec q0| ≥ 0.05 there.
    if (q.real.w < T(0) && length(q.real.vector()) < T(0.05)) continue;
    ++compared;
    const T tol = T(64) * epsilon<T> * T(10) * T(20);  // ≤ 20× amplification, translations ≤ 9
    CHECK(close(exp(log(q)), q, tol));
    // The log of a unit q̂ is pure, the book's (θ̂/2) L̂ in screw parameters.
    const dual_quaternion<T> l = log(q);
    const screw_parameters<T> s = to_screw(q);
    CHECK(std::fabs(l.real.w) <= T(4) * epsilon<T>);  // log|q0| of a unit q0
    CHECK(std::fabs(l.dual.w) <= T(4) * epsilon<T> * T(10));
    const vec3<T> u = s.axis.direction, m = s.axis.moment;
    CHECK(close(l.real.vector(), (s.angle / 2) * u, T(16) * epsilon<T> * T(4)));
    CHECK(close(l.dual.vector(), (s.distance / 2) * u + (s.angle / 2) * m, tol));
  }
  CHECK(compared > dualq::test::random_cases * 9 / 10);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    // |a| ∈ [0, π − 0.05]: near |a| = π, exp lands near −O where log is singular (above).
    const T x = rng.uniform(T(0), pi<T> - T(0.05));
    const vec3<T> a = x * rng.unit_vector();
    const dual_quaternion<T> xi = pure(a, rng.vector(3));
    const T tol = T(64) * epsilon<T> * T(6) * T(20);  // |b| ≤ 5.2, ≤ 20× near |a| = π
    CHECK(close(log(exp(xi)), xi, tol));
  }
  // Pure translations: log(O + ε t/2) = ε t/2 exactly; log O = 0.
  const vec3<T> t{T(1), T(-2), T(0.5)};
  CHECK(log(dual_quaternion<T>::translation(t)) == pure(vec3<T>::zero(), T(0.5) * t));
  CHECK(log(dual_quaternion<T>::identity()) == dual_quaternion<T>::zero());
  // A non-unit q̂ = |q̂| n̂: log q̂ = log|q̂| + log n̂, and exp undoes it.
  const dual_quaternion<T> n = rng.rigid_motion(3);
  const dual_number<T> scale{T(2.5), T(0.75)};
  const dual_quaternion<T> scaled = scale * n;
  const dual_quaternion<T> expected_log = log(n) + dual_quaternion<T>{{std::log(T(2.5)), 0, 0, 0}, {T(0.75) / T(2.5), 0, 0, 0}};
  CHECK(close(log(scaled), expected_log, T(64) * epsilon<T> * T(10)));
  CHECK(close(exp(log(scaled)), scaled, T(64) * epsilon<T> * T(20)));
}

TEMPLATE_TEST_CASE("log of real parts whose |q0|² under- or overflows: scaled by a power of two", "[interpolation][log][edge]", float, double) {
  using T = TestType;
  const dual_quaternion<T> unit = dual_quaternion<T>::from_rotation_translation(
      quaternion<T>::rotation(T(0.7), {T(1), T(2), T(-1)}), {T(0.5), T(-1), T(2)});
  const dual_quaternion<T> unit_log = log(unit);
  // |q0| from the subnormal range to beyond √max, where dot(q0, q0) would be 0 or ∞.
  const T denormal = std::numeric_limits<T>::denorm_min() * T(1024);
  for (const T scale : {denormal, T(1e-30), T(1e-20), T(1e-3), T(1e20), T(1e30)}) {
    CAPTURE(scale);
    const dual_quaternion<T> q = scale * unit;
    const auto l = try_log(q);
    REQUIRE(l.has_value());
    REQUIRE(all_finite(*l));
    // log(s q̂) = log s + log q̂ for a real s > 0. The denormal keeps ~43 (float: 13) bits,
    // so its direction and ratio q1/q0 carry that precision.
    const T bits_tol = std::fpclassify(scale) == FP_SUBNORMAL ? T(1e-3) : T(64) * epsilon<T>;
    CHECK(close(l->real.w, std::log(scale), std::fmax(bits_tol, scaled(T(8) * epsilon<T>, std::log(scale)))));  // |s q0| to bits_tol
    CHECK(close(l->real.vector(), unit_log.real.vector(), bits_tol));
    CHECK(close(l->dual.vector(), unit_log.dual.vector(), T(8) * bits_tol));
    CHECK(std::fabs(l->dual.w) <= T(8) * bits_tol);
  }
  // Not representable: a translation of 1e30 / 1e-30 (dual part beyond the range) is empty.
  const dual_quaternion<T> runaway{{std::numeric_limits<T>::min(), T(0), T(0), T(0)}, {T(0), std::numeric_limits<T>::max(), T(0), T(0)}};
  CHECK_FALSE(try_log(runaway).has_value());
  const dual_quaternion<T> infinite{{std::numeric_limits<T>::infinity(), T(0), T(0), T(0)}, {}};
  CHECK_FALSE(try_log(infinite).has_value());
}

TEMPLATE_TEST_CASE("pow: q^a q^b = q^(a+b), the screw form cos(tθ̂/2) + sin(tθ̂/2) L̂ (Goldman §1.6.2)", "[interpolation][pow]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1605);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    dual_quaternion<T> q = rng.rigid_motion(5);
    if (i % 2 == 1) q = -q;
    if (q.real.w < T(0) && length(q.real.vector()) < T(0.05)) continue;  // log singular near −O (see above)
    const T x = rng.uniform(-2, 2), y = rng.uniform(-2, 2);
    const T tol = T(64) * epsilon<T> * T(40) * T(20);  // translations ≤ 4·9; ≤ 20× near −O
    CHECK(close(pow(q, x) * pow(q, y), pow(q, x + y), tol));
    CHECK(unit_within(pow(q, x), T(64) * epsilon<T> * T(40)));
    // The book's form: the same axis, t θ and t d.
    const screw_parameters<T> s = to_screw(q);
    if (length(q.real.vector()) > T(0.05)) {  // from_screw multiplies m (|m| ≤ |t|/|vec q0|)
      CHECK(close(pow(q, x), from_screw(screw_parameters<T>{x * s.angle, x * s.distance, s.axis}), tol));
    }
  }
  // Integer powers are products; q¹ = q, q⁰ = O exactly, q⁻¹ = q*.
  for (int i = 0; i < 100; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion(3);
    const T tol = T(64) * epsilon<T> * T(20);  // a few products of values ≤ 10
    CHECK(close(pow(q, 3), q * q * q, tol));
    CHECK(close(pow(q, 1), q, tol));
    CHECK(pow(q, 0) == dual_quaternion<T>::identity());
    CHECK(close(pow(q, -1), quaternion_conjugate(q), tol));
  }
  // Pure translations scale: (O + ε t/2)^s = O + ε s t/2.
  const vec3<T> t{T(2), T(-1), T(4)};
  CHECK(close(pow(dual_quaternion<T>::translation(t), T(0.3)), dual_quaternion<T>::translation(T(0.3) * t), T(8) * epsilon<T>));
  CHECK(close(pow(dual_quaternion<T>::translation(t), T(-2)), dual_quaternion<T>::translation(T(-2) * t), T(16) * epsilon<T>));
}

TEMPLATE_TEST_CASE("sclerp edge cases of Goldman §1.6: no NaN anywhere", "[interpolation][sclerp][edge]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1606);
  const dual_quaternion<T> a = rng.rigid_motion(4);
  const std::array<T, 7> ts{T(0), T(0.25), T(0.5), T(0.75), T(1), T(-0.5), T(1.5)};
  const T tol = T(64) * epsilon<T> * T(10);  // a few products of values ≤ 10
  SECTION("identical ends: constant") {
    for (const T t : ts) CHECK(close(sclerp(a, a, t), a, tol));
  }
  SECTION("antipodal ends a, −a: the same motion, constant") {
    for (const T t : ts) CHECK(close(sclerp(a, -a, t), a, tol));
  }
  SECTION("pure translations interpolate the translation linearly") {
    const vec3<T> v0{T(1), T(2), T(-3)}, v1{T(-2), T(0.5), T(4)};
    for (const T t : ts) {
      CAPTURE(t);
      const vec3<T> lerp = v0 + t * (v1 - v0);
      CHECK(close(sclerp(dual_quaternion<T>::translation(v0), dual_quaternion<T>::translation(v1), t),
                  dual_quaternion<T>::translation(lerp), T(16) * epsilon<T> * T(10)));
      // With a common rotation the relative motion is still a pure translation.
      const quaternion<T> r = rng.unit_quaternion();
      const dual_quaternion<T> q = sclerp(dual_quaternion<T>::from_rotation_translation(r, v0),
                                          dual_quaternion<T>::from_rotation_translation(r, v1), t);
      CHECK(close(q, dual_quaternion<T>::from_rotation_translation(r, lerp), tol));
    }
  }
  SECTION("relative rotation by exactly π (scal q0 = 0): regular, b kept as given") {
    // b = a · S with S the half turn about a line, q0 = (0, u) exactly, d = 0.8.
    const vec3<T> u{T(0.6), T(0), T(-0.8)};
    const vec3<T> p{T(1), T(-1), T(2)};
    const dual_quaternion<T> half_turn{quaternion<T>::pure(u), quaternion<T>::from_parts(T(-0.4), cross(p, u))};
    REQUIRE(unit_within(half_turn, T(8) * epsilon<T>));
    const dual_quaternion<T> identity = dual_quaternion<T>::identity();
    CHECK(sclerp(identity, half_turn, T(1)) == half_turn);  // dot = 0: not negated
    for (const T t : ts) {
      CAPTURE(t);
      const auto want = dualq::test::screw_matrix(double(t) * double(pi<T>), double(t) * 0.8,
                                                  dualq::test::to_dvec3(u), dualq::test::to_dvec3(p));
      const dual_quaternion<T> q = sclerp(identity, half_turn, t);
      REQUIRE(all_finite(q));
      const vec3<T> x{T(2), T(1), T(-1)};
      CHECK(close(dualq::test::move_point(q, x), dualq::test::from_dvec3<T>(dualq::test::apply(want, dualq::test::to_dvec3(x))), tol));
    }
  }
  SECTION("relative rotation just past π: b is negated, the short way round") {
    const line<T> axis = line<T>::from_point_direction({T(0), T(1), T(0)}, {T(0), T(0), T(1)});
    const dual_quaternion<T> b = dual_quaternion<T>::screw(pi<T> + T(0.1), T(0.5), axis);
    REQUIRE(dot(dual_quaternion<T>::identity().real, b.real) < T(0));
    const dual_quaternion<T> q = sclerp(dual_quaternion<T>::identity(), b, T(0.5));
    // The short way: −(π − 0.1)/2 about the axis, and half of the slide.
    CHECK(close(q, dual_quaternion<T>::screw(-(pi<T> - T(0.1)) / 2, T(0.25), axis), tol));
  }
  SECTION("θ near 0: tiny rotations, near and far axes") {
    for (const T angle : {T(1e-8), T(1e-6), T(1e-4)}) {
      for (const T distance_to_axis : {T(1), T(1e4)}) {
        CAPTURE(angle, distance_to_axis);
        const vec3<T> through{distance_to_axis, T(0), T(0)};
        const vec3<T> u = normalize(vec3<T>{T(0), T(1), T(1)});
        const dual_quaternion<T> b = dual_quaternion<T>::screw(angle, T(0.5), line<T>::from_point_direction(through, u));
        for (const T t : ts) {
          const dual_quaternion<T> q = sclerp(dual_quaternion<T>::identity(), b, t);
          REQUIRE(all_finite(q));
          const auto want = dualq::test::screw_matrix(double(t) * double(angle), double(t) * 0.5,
                                                      dualq::test::to_dvec3(u), dualq::test::to_dvec3(through));
          const vec3<T> x{T(1), T(2), T(3)};
          // b stores its rotation to absolute rounding ε, which moves x (at distance ≈ |a| from
          // the axis) by ε |a|: measured 2700 ε at |a| = 1e4 for b itself in double.
          CHECK(close(dualq::test::move_point(q, x), dualq::test::from_dvec3<T>(dualq::test::apply(want, dualq::test::to_dvec3(x))),
                      T(64) * epsilon<T> * (T(4) + distance_to_axis)));
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("try_log / try_pow are empty exactly for q0 = 0 and the turn by 2π, log, pow, sclerp assert", "[interpolation][error]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1607);
  const dual_quaternion<T> q = rng.rigid_motion(3);
  const vec3<T> t{T(1), T(2), T(3)};
  const dual_quaternion<T> minus_translation = -dual_quaternion<T>::translation(t);
  CHECK_FALSE(try_log(dual_quaternion<T>::zero()).has_value());
  CHECK_FALSE(try_log(dual_quaternion<T>{quaternion<T>::zero(), q.dual}).has_value());
  CHECK_FALSE(try_log(-dual_quaternion<T>::identity()).has_value());
  CHECK_FALSE(try_log(minus_translation).has_value());
  CHECK_FALSE(try_log(T(3) * minus_translation).has_value());  // non-unit: −O after renormalizing
  CHECK_FALSE(try_pow(minus_translation, T(0.5)).has_value());
  CHECK_FALSE(try_pow(dual_quaternion<T>::zero(), T(0.5)).has_value());
  // Defined: every other unit q̂, −q̂ of a proper rotation (θ ∈ (π, 2π)), non-unit q̂.
  CHECK(try_log(q).has_value());
  CHECK(try_log(-q).has_value());
  CHECK(try_log(dual_quaternion<T>::translation(t)).has_value());
  CHECK(try_log(-dual_quaternion<T>::rotation(T(0.5), vec3<T>::unit_x())).has_value());
  CHECK(try_log(T(2) * q).has_value());
  CHECK(try_pow(-q, T(0.5)).has_value());
  CHECK(try_pow(q, T(0.5)).has_value());
  {
    dualq::test::assertion_probe probe;
    CHECK(log(minus_translation) == dual_quaternion<T>::zero());
    CHECK(log(dual_quaternion<T>::zero()) == dual_quaternion<T>::zero());
    CHECK(pow(minus_translation, T(0.5)) == dual_quaternion<T>::identity());
    CHECK(probe.failures() == dualq::test::assertion_probe::expected(3));
  }
  {
    dualq::test::assertion_probe probe;
    const dual_quaternion<T> b = rng.rigid_motion(3);
    // Non-unit ends: asserted, then their renormalizations are interpolated.
    const dual_quaternion<T> r = sclerp(T(2) * q, b, T(0.3));
    CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
    CHECK(close(r, sclerp(q, b, T(0.3)), T(64) * epsilon<T> * T(10)));
    // A zero real part: asserted, a is returned.
    CHECK(sclerp(dual_quaternion<T>::zero(), b, T(0.3)) == dual_quaternion<T>::zero());
    CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
  }
}

TEMPLATE_TEST_CASE("blend (DLB): rigid, sign-aligned, equal to sclerp about one axis at t = 0, ½, 1 (Goldman §1.6.3)", "[interpolation][blend]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1608);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> a = rng.rigid_motion(5);
    dual_quaternion<T> b = rng.rigid_motion(5);
    if (i % 2 == 1) b = -b;
    const T t = rng.unit_interval();
    const dual_quaternion<T> q = blend({a, b}, {T(1) - t, t});
    // Rigid: unit, and it keeps distances between moved points.
    CHECK(unit_within(q, T(64) * epsilon<T> * T(10)));
    const vec3<T> p = rng.vector(5), r = rng.vector(5);
    const T distance = length(p - r);
    CHECK(close(length(dualq::test::move_point(q, p) - dualq::test::move_point(q, r)), distance, T(64) * epsilon<T> * T(20)));
    // Sign alignment: the representative of b does not matter (the result is the same motion;
    // its sign follows the dominant influence, so it may flip with b's when t > ½).
    CHECK(dualq::test::close_up_to_sign(q, blend({a, -b}, {T(1) - t, t}), T(16) * epsilon<T> * T(10)));
    // The array and pointer overloads agree.
    const std::array<dual_quaternion<T>, 2> dqs{a, b};
    const std::array<T, 2> weights{T(1) - t, t};
    CHECK(blend(dqs, weights) == q);
    CHECK(blend(dqs.data(), weights.data(), 2) == q);
    // Two screws about one axis: DLB is ScLERP at t = 0, ½, 1 (sum of two screws about L̂ is
    // 2 cos((θ̂b − θ̂a)/4) times the screw at the mean dual angle).
    const line<T> axis = rng.any_line(5);
    const dual_quaternion<T> sa = dual_quaternion<T>::screw(rng.uniform(-2 * pi<T>, 2 * pi<T>), rng.uniform(-3, 3), axis);
    const dual_quaternion<T> sb = dual_quaternion<T>::screw(rng.uniform(-2 * pi<T>, 2 * pi<T>), rng.uniform(-3, 3), axis);
    // Opposite rotations nearly cancel as |θb − θa| → 2π: keep the sum's real part ≥ 0.05.
    if (std::fabs(dot(sa.real, sb.real)) < T(0.05)) continue;
    const T tol = T(64) * epsilon<T> * T(10) * T(20);  // values ≤ 10; ÷ |sum| ≥ 0.05
    for (const T s : {T(0), T(0.5), T(1)}) {
      CAPTURE(s);
      // Up to sign: sclerp ends at b aligned to a, blend at s = 1 at b itself (the dominant input).
      CHECK(dualq::test::close_up_to_sign(blend({sa, sb}, {T(1) - s, s}), sclerp(sa, sb, s), tol));
    }
  }
  // Pure translations blend linearly, with weights that need not sum to 1.
  const vec3<T> v0{T(1), T(0), T(2)}, v1{T(-1), T(3), T(0)}, v2{T(0), T(-2), T(5)};
  const std::array<dual_quaternion<T>, 3> translations{dual_quaternion<T>::translation(v0), dual_quaternion<T>::translation(v1), dual_quaternion<T>::translation(v2)};
  const std::array<T, 3> weights{T(0.5), T(1), T(2.5)};
  CHECK(close(blend(translations, weights), dual_quaternion<T>::translation((T(0.5) * v0 + T(1) * v1 + T(2.5) * v2) / T(4)), T(16) * epsilon<T> * T(4)));
  // Rotations about O: the normalized weighted quaternion sum (Kavan's QLB), sign-aligned to the
  // dominant input −r1 (weight 0.75).
  const quaternion<T> r0 = rng.unit_quaternion(), r1 = rng.unit_quaternion();
  const quaternion<T> r0_aligned = dot(r0, -r1) < T(0) ? -r0 : r0;
  const quaternion<T> expected = normalize(T(0.25) * r0_aligned + T(0.75) * -r1);
  const dual_quaternion<T> rotations = blend({dual_quaternion<T>{r0, quaternion<T>::zero()}, dual_quaternion<T>{-r1, quaternion<T>::zero()}}, {T(0.25), T(0.75)});
  CHECK(close(rotations.real, expected, T(8) * epsilon<T>));
}

TEMPLATE_TEST_CASE("try_blend is empty exactly when the weighted sum has zero real part, blend asserts", "[interpolation][blend][error]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1609);
  const dual_quaternion<T> a = rng.rigid_motion(3), b = rng.rigid_motion(3);
  CHECK(try_blend({a, b}, {T(0.5), T(0.5)}).has_value());
  CHECK(try_blend({a}, {T(1)}).has_value());
  CHECK(close(*try_blend({a}, {T(3)}), a, T(4) * epsilon<T>));
  CHECK_FALSE(try_blend<T>(nullptr, nullptr, 0).has_value());  // nothing to blend
  CHECK_FALSE(try_blend({a, b}, {T(0), T(0)}).has_value());    // all weights zero
  CHECK_FALSE(try_blend({a, -a}, {T(1), T(-1)}).has_value());  // aligned, cancelling weights
  CHECK_FALSE(try_blend({a, b}, {T(1)}).has_value());          // list lengths differ
  CHECK_FALSE(try_blend(std::array<dual_quaternion<T>, 2>{a, b}, std::array<T, 2>{T(0), T(0)}).has_value());
  dualq::test::assertion_probe probe;
  CHECK(blend({a, b}, {T(0), T(0)}) == dual_quaternion<T>::identity());
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
  // Mismatched lists: asserted, then the shorter length is used.
  CHECK(close(blend({a, b}, {T(1)}), a, T(4) * epsilon<T>));
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
}

TEMPLATE_TEST_CASE("blend ignores zero-weight inputs wherever they sit, finite or not", "[interpolation][blend][error]", float, double) {
  using T = TestType;
  // blend's fast path adds the zero-weight terms without testing their weights (each is an
  // exact ±0 for a finite input); a non-finite one fails the renormalization's range check and
  // sends blend to try_blend's path, which skips it. Either way the result is, bit for bit, the
  // blend of the other inputs alone (same dominant input, same order of the nonzero terms).
  dualq::test::random_source<T> rng(1611);
  constexpr T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const dual_quaternion<T> extras[] = {
      rng.rigid_motion(5),
      {{nan, T(1), T(0), T(0)}, {T(0), nan, T(0), T(0)}},
      {{T(1), T(0), T(0), T(0)}, {inf, T(0), T(0), T(0)}},
      {{-inf, T(0), T(0), T(0)}, quaternion<T>::zero()},
  };
  for (int i = 0; i < 200; ++i) {
    const dual_quaternion<T> a = rng.rigid_motion(5), b = rng.rigid_motion(5);
    const T wa = T(0.1) + rng.unit_interval(), wb = T(0.1) + rng.unit_interval();
    const dual_quaternion<T> expected = blend({a, b}, {wa, wb});
    const dual_quaternion<T>& x = extras[i % 4];
    const dual_quaternion<T>& y = extras[(i / 4) % 4];
    CAPTURE(i);
    CHECK(blend({x, a, b}, {T(0), wa, wb}) == expected);
    CHECK(blend({a, x, b}, {wa, T(0), wb}) == expected);
    CHECK(blend({a, b, x}, {wa, wb, T(0)}) == expected);
    CHECK(blend(std::array<dual_quaternion<T>, 4>{x, a, y, b}, std::array<T, 4>{T(0), wa, T(0), wb}) == expected);
    CHECK(blend(std::array<dual_quaternion<T>, 4>{a, y, b, x}, std::array<T, 4>{wa, T(0), wb, T(0)}) == expected);
    CHECK(*try_blend({a, y, x, b}, {wa, T(0), T(0), wb}) == expected);
  }
}

TEMPLATE_TEST_CASE("quaternion slerp (from quaternion.hpp, via interpolation.hpp) agrees with glm::slerp", "[interpolation][slerp]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1610);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> p = rng.unit_quaternion();
    quaternion<T> q = rng.unit_quaternion();
    if (i % 2 == 1) q = -q;  // both libraries take the shortest arc
    const T t = rng.unit_interval();
    const T tol = T(32) * epsilon<T>;  // a few roundings of unit values
    CHECK(close(slerp(p, q, t), from_glm(glm::slerp(to_glm(p), to_glm(q), t)), tol));
    // The rotation part of sclerp is slerp of the rotation parts.
    const dual_quaternion<T> a{p, quaternion<T>::zero()}, b{q, quaternion<T>::zero()};
    CHECK(close(sclerp(a, b, t).real, slerp(p, q, t), tol));
  }
}

TEMPLATE_TEST_CASE("blend takes any contiguous range: std::vector, std::array, C arrays", "[interpolation][blend]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1607);
  for (int i = 0; i < 100; ++i) {
    const std::vector<dual_quaternion<T>> motions{rng.rigid_motion(), rng.rigid_motion(), rng.rigid_motion()};
    const std::vector<T> weights{T(0.2), T(0.3), T(0.5)};
    const dual_quaternion<T> by_pointer = blend(motions.data(), weights.data(), motions.size());
    CHECK(blend(motions, weights) == by_pointer);  // the same computation, bit for bit
    const std::array<dual_quaternion<T>, 3> motion_array{motions[0], motions[1], motions[2]};
    const T weight_array[3] = {T(0.2), T(0.3), T(0.5)};
    CHECK(blend(motion_array, weight_array) == by_pointer);
    CHECK(*try_blend(motions, weights) == by_pointer);
  }
  const std::vector<dual_quaternion<T>> two{dual_quaternion<T>::identity(), dual_quaternion<T>::identity()};
  const std::vector<T> three{T(1), T(1), T(1)};
  CHECK_FALSE(try_blend(two, three).has_value());
  dualq::test::assertion_probe probe;
  CHECK(blend(two, three) == dual_quaternion<T>::identity());  // uses the shorter size
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
}
