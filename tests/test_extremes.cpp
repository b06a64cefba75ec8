// tests/test_extremes.cpp — checked twins at the extremes of float and double.
//
// One regression test per robustness finding of docs/reliability.md ("Findings"): inputs with
// ±0, subnormal, tiny, huge components and values whose squares over- or underflow. The
// promise checked (README error policy): a try_ twin is empty or correct — never engaged with
// NaN or Inf, never asserting — and a documented-total function is finite on finite input.
// Expected values come from direct geometry or closed forms evaluated with <cmath> (noted at
// each check), never from the function under test.
#include <catch2/catch.hpp>

#include <cmath>
#include <array>
#include <limits>
#include <type_traits>

#include <dualq/batch.hpp>
#include <dualq/dualq.hpp>
#include <dualq/interpolation.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"

using namespace dualq;
using dualq::test::assertion_probe;
using dualq::test::close;

namespace {
template <class T> bool finite(T v) { return std::isfinite(v); }
template <class T> bool finite(const vec3<T>& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
template <class T> bool finite(const quaternion<T>& q) { return finite(q.w) && finite(q.x) && finite(q.y) && finite(q.z); }
template <class T> bool finite(const dual_number<T>& d) { return finite(d.real) && finite(d.dual); }
template <class T> bool finite(const dual_quaternion<T>& q) { return finite(q.real) && finite(q.dual); }

/// The rotation by `angle` about x through the origin, written out: (cos θ/2, sin θ/2, 0, 0).
template <class T> dual_quaternion<T> rotation_x(T angle) {
  return {{std::cos(angle / T(2)), std::sin(angle / T(2)), T(0), T(0)}, quaternion<T>::zero()};
}
template <class T> constexpr T denorm = std::numeric_limits<T>::denorm_min();
template <class T> constexpr T maximum = std::numeric_limits<T>::max();
template <class T> constexpr T quiet_nan = std::numeric_limits<T>::quiet_NaN();
}  // namespace

TEMPLATE_TEST_CASE("blend aligns signs to the dominant influence", "[extremes][blend]", float, double) {
  using T = TestType;
  const T tol = T(16) * epsilon<T>;  // a few roundings of unit-sized sums
  const auto a = rotation_x(T(3.14159265358979323846)), b = rotation_x(T(0.2)), c = rotation_x(T(-0.2));
  // A zero-weight slot never chooses the hemisphere: Rx(0.2) + Rx(−0.2) = 2 cos(0.1) O, the identity.
  const auto padded = try_blend({a, b, c}, {T(0), T(0.5), T(0.5)});
  REQUIRE(padded.has_value());
  CHECK(close(*padded, dual_quaternion<T>::identity(), tol));
  CHECK(*padded == *try_blend({b, c}, {T(0.5), T(0.5)}));
  // Zero-weight inputs are ignored entirely, even non-finite ones.
  const dual_quaternion<T> garbage{{quiet_nan<T>, T(1), T(0), T(0)}, {T(0), quiet_nan<T>, T(0), T(0)}};
  const auto ignored = try_blend({garbage, b, c}, {T(0), T(0.5), T(0.5)});
  REQUIRE(ignored.has_value());
  CHECK(*ignored == *padded);
  // The largest weight decides, the first of equal ones: Rx(π) with weight 0.1 is aligned to
  // Rx(0.2), so Rx(−0.2) is kept and the sum is (0.9 cos 0.1, 0.1, 0, 0) — a rotation about x by
  // 2 atan2(0.1, 0.9 cos 0.1) (aligning to Rx(π) instead flips Rx(−0.2) and gives Rx(π)).
  const auto dominated = try_blend({a, b, c}, {T(0.1), T(0.45), T(0.45)});
  REQUIRE(dominated.has_value());
  CHECK(close(*dominated, rotation_x(T(2) * std::atan2(T(0.1), T(0.9) * std::cos(T(0.1)))), tol));
  // Negative weights count by magnitude: −cos(0.1) O normalizes to −O, the identity motion.
  const auto negative = try_blend({a, b, c}, {T(0), T(-0.5), T(-0.5)});
  REQUIRE(negative.has_value());
  CHECK(close(*negative, -dual_quaternion<T>::identity(), tol));
}

namespace {
/// Real parts whose |q0|² is subnormal or overflows (and an ordinary one), with a dual part of
/// the same size orthogonal to q0: q̂ = s (O + ε (0, 1, 0, 0)), whose renormalization is exactly
/// O + ε (0, 1, 0, 0) (q0·q1 = 0, q̂/|q0|).
template <class T> std::array<T, 5> awkward_sizes() {
  if (std::is_same<T, float>::value) return {T(1e-20), T(1e-30), T(1e20), T(1), T(3e-39)};
  return {T(1e-200), T(1e-160), T(1e160), T(1), T(1e-310)};
}
}  // namespace

TEMPLATE_TEST_CASE("batch normalize has the scalar rescaling", "[extremes][batch][normalize]", float, double) {
  using T = TestType;
  const dual_quaternion<T> expected{quaternion<T>::identity(), {T(0), T(1), T(0), T(0)}};
  const T tol = T(4) * epsilon<T>;  // one division and one square root of exactly scaled values
  const auto check = [&](auto lanes) {
    constexpr std::size_t N = decltype(lanes)::value;
    batch<T, N> b = batch<T, N>::identity();
    const auto sizes = awkward_sizes<T>();
    for (std::size_t i = 0; i < N; ++i) {
      const T s = sizes[i % sizes.size()];
      b.set_lane(i, {{s, T(0), T(0), T(0)}, {T(0), s, T(0), T(0)}});
    }
    assertion_probe probe;
    const batch<T, N> r = normalize(b);
    CHECK(probe.failures() == 0);
    for (std::size_t i = 0; i < N; ++i) {
      CAPTURE(N, i, b.lane(i));
      CHECK(close(r.lane(i), expected, tol));
      CHECK(close(r.lane(i), normalize(b.lane(i)), tol));  // the scalar twin agrees
    }
  };
  check(std::integral_constant<std::size_t, batch_lanes<T>>{});  // the vector path
  check(std::integral_constant<std::size_t, 5>{});               // the portable path
}

TEMPLATE_TEST_CASE("normalize and try_norm do not overflow on a large dual part", "[extremes][normalize]", float, double) {
  using T = TestType;
  // s O + ε (S, S, 0, 0) with s S beyond the range of T although S/s is not: q0·q1 = s S
  // overflows in the direct formula. n̂ = O + ε (0, S/s, 0, 0), |q̂| = s + ε S.
  const bool single = std::is_same<T, float>::value;
  const T s = single ? T(1e15) : T(1e150), S = single ? T(1e24) : T(1e159);
  const dual_quaternion<T> q{{s, T(0), T(0), T(0)}, {S, S, T(0), T(0)}};
  const dual_quaternion<T> expected{quaternion<T>::identity(), {T(0), S / s, T(0), T(0)}};
  const T tol = T(8) * epsilon<T> * (S / s);  // a few roundings of values of size S/s
  const auto n = try_normalize(q);
  REQUIRE(n.has_value());
  CHECK(close(*n, expected, tol));
  assertion_probe probe;
  CHECK(close(normalize(q), expected, tol));
  CHECK(probe.failures() == 0);
  const auto norm = try_norm(q);
  REQUIRE(norm.has_value());
  CHECK(close(norm->real, s, T(2) * epsilon<T> * s));
  CHECK(close(norm->dual, S, T(4) * epsilon<T> * S));
}

TEMPLATE_TEST_CASE("is_unit does not square overflowing values", "[extremes][is_unit]", float, double) {
  using T = TestType;
  const T big = std::is_same<T, float>::value ? T(1e20) : T(1e200);
  // O + ε (big, 0, 0, 0): q0·q1 = big, far from 0 whatever the tolerance scaled by |q1| = big.
  const dual_quaternion<T> q{quaternion<T>::identity(), {big, T(0), T(0), T(0)}};
  CHECK_FALSE(is_unit(q));
  CHECK_FALSE(try_to_screw(q).has_value());
  // A pure translation by the same amount is unit: q0·q1 = 0.
  CHECK(is_unit(dual_quaternion<T>::translation({big, T(0), T(0)})));
}

TEMPLATE_TEST_CASE("checked twins treat a NaN dual part alike at every scale", "[extremes][consistency]", float, double) {
  using T = TestType;
  const quaternion<T> nan_dual{quiet_nan<T>, T(0), T(0), T(0)};
  for (const T s : {T(1), T(1e-30)}) {
    CAPTURE(s);
    const dual_quaternion<T> q{{s, T(0), T(0), T(0)}, nan_dual};
    CHECK_FALSE(try_normalize(q).has_value());
    CHECK_FALSE(try_norm(q).has_value());
    CHECK_FALSE(try_inverse(q).has_value());
  }
}

TEMPLATE_TEST_CASE("try_inverse is empty where the inverse overflows", "[extremes][consistency]", float, double) {
  using T = TestType;
  // (½ O + ε (max/2) O)⁻¹ = 2 O − ε 4 (max/2) O = 2 O − ε 2 max O: not representable.
  const dual_quaternion<T> q{{T(0.5), T(0), T(0), T(0)}, {maximum<T> / T(2), T(0), T(0), T(0)}};
  const auto inverse = try_inverse(q);
  if (inverse) CHECK(finite(*inverse));
  CHECK_FALSE(inverse.has_value());
  // Inside the range the inverse is exact: (½ O + ε (max/16) O)⁻¹ = 2 O − ε (max/4) O.
  const auto inside = try_inverse(dual_quaternion<T>{{T(0.5), T(0), T(0), T(0)}, {maximum<T> / T(16), T(0), T(0), T(0)}});
  REQUIRE(inside.has_value());
  CHECK(inside->real == quaternion<T>{T(2), T(0), T(0), T(0)});
  CHECK(inside->dual == quaternion<T>{-maximum<T> / T(4), T(0), T(0), T(0)});
}

TEMPLATE_TEST_CASE("exp is NaN-free for large finite arguments", "[extremes][exp]", float, double) {
  using T = TestType;
  const bool single = std::is_same<T, float>::value;
  // ξ = (0, x, 0, 0) + ε 0 with x² beyond the range: exp ξ = (cos x, sin x, 0, 0), computed
  // here with <cmath> on the same x.
  const T x = single ? T(2e19) : T(2e154);
  const dual_quaternion<T> xi{{T(0), x, T(0), T(0)}, quaternion<T>::zero()};
  const dual_quaternion<T> e = exp(xi);
  CHECK(finite(e));
  CHECK(close(e, dual_quaternion<T>{{std::cos(x), std::sin(x), T(0), T(0)}, quaternion<T>::zero()}, T(4) * epsilon<T>));
  // With a dual part b along the axis the motion slides by 2 b: exp(ξ + ε (0, b, 0, 0)) =
  // (cos x, sin x, 0, 0) + ε b (−sin x, cos x, 0, 0)  (Goldman, §1.6.2: θ̂/2 = x + ε b).
  const T b = T(3);
  const dual_quaternion<T> slid = exp(dual_quaternion<T>{{T(0), x, T(0), T(0)}, {T(0), b, T(0), T(0)}});
  CHECK(close(slid, dual_quaternion<T>{{std::cos(x), std::sin(x), T(0), T(0)}, {-b * std::sin(x), b * std::cos(x), T(0), T(0)}}, T(16) * epsilon<T>));
  // The quaternion exp of the same vector: (cos x, sin x, 0, 0).
  CHECK(close(exp(quaternion<T>{T(0), x, T(0), T(0)}), quaternion<T>{std::cos(x), std::sin(x), T(0), T(0)}, T(4) * epsilon<T>));
  // A scalar part whose eᵅ overflows: components that are zero stay zero (never ∞ · 0 = NaN);
  // those that are representable are computed (eᵅ cos x with cos x tiny); none is NaN.
  const T alpha = single ? T(100) : T(1000);
  const dual_quaternion<T> scaled = exp(dual_quaternion<T>{{alpha, T(0), T(0), T(0)}, {T(0), T(0), T(0), T(0)}});
  for (const T c : {scaled.real.x, scaled.real.y, scaled.real.z, scaled.dual.w, scaled.dual.x, scaled.dual.y, scaled.dual.z})
    CHECK(c == T(0));
  CHECK(scaled.real.w == std::numeric_limits<T>::infinity());
  const quaternion<T> q = exp(quaternion<T>{alpha, T(0), T(0), T(0)});
  CHECK(q == quaternion<T>{std::numeric_limits<T>::infinity(), T(0), T(0), T(0)});
  // eᵅ overflows but eᵅ cos x does not: α = 100 (float) / 720 (double), x = π/2 rounded to T
  // (cos x ≈ −4.4e-8 in float, 6.1e-17 in double). Expected: e^(α/2) (e^(α/2) cos x), whose
  // factors are both representable.
  const T big_alpha = single ? T(100) : T(720);
  const T angle = T(1.57079632679489661923);
  const quaternion<T> reduced = exp(quaternion<T>{big_alpha, angle, T(0), T(0)});
  const T expected_w = std::exp(big_alpha / T(2)) * (std::exp(big_alpha / T(2)) * std::cos(angle));
  CHECK(std::isfinite(reduced.w));
  CHECK(close(reduced.w, expected_w, T(64) * epsilon<T> * std::fabs(expected_w)));  // eᵅ to a few ε (argument reduction)
  CHECK(reduced.x == std::numeric_limits<T>::infinity());                           // eᵅ sin x: beyond the range
}

TEMPLATE_TEST_CASE("try_pow is empty where the power overflows", "[extremes][exp]", float, double) {
  using T = TestType;
  // 2^1100 is beyond double (and float): the power is not representable.
  const auto q = try_pow(quaternion<T>{T(2), T(0), T(0), T(0)}, T(1100));
  if (q) CHECK(finite(*q));
  CHECK_FALSE(q.has_value());
  const auto d = try_pow(dual_quaternion<T>{{T(2), T(0), T(0), T(0)}, quaternion<T>::zero()}, T(1100));
  if (d) CHECK(finite(*d));
  CHECK_FALSE(d.has_value());
  // Inside the range it is exact to rounding: 2^10 = 1024.
  CHECK(close(*try_pow(quaternion<T>{T(2), T(0), T(0), T(0)}, T(10)), quaternion<T>{T(1024), T(0), T(0), T(0)}, T(64) * epsilon<T> * T(1024)));
}

TEMPLATE_TEST_CASE("quaternion try_log of subnormal vector and scalar parts", "[extremes][log]", float, double) {
  using T = TestType;
  // −O + (dm, 0, 0): |q| = 1, angle atan2(dm, −1) = π about x: log = (0, π, 0, 0).
  const auto l = try_log(quaternion<T>{T(-1), denorm<T>, T(0), T(0)});
  REQUIRE(l.has_value());
  CHECK(close(*l, quaternion<T>{T(0), T(3.14159265358979323846), T(0), T(0)}, T(4) * epsilon<T>));
  // dm O: a positive real, log = (log dm, 0, 0, 0).
  const auto small = try_log(quaternion<T>{denorm<T>, T(0), T(0), T(0)});
  REQUIRE(small.has_value());
  CHECK(close(*small, quaternion<T>{std::log(denorm<T>), T(0), T(0), T(0)}, T(4) * epsilon<T> * T(1000)));
  // try_pow inherits both: (−O + (dm, 0, 0))^½ = (cos π/2, sin π/2, 0, 0) = (0, 1, 0, 0).
  const auto root = try_pow(quaternion<T>{T(-1), denorm<T>, T(0), T(0)}, T(0.5));
  REQUIRE(root.has_value());
  CHECK(close(*root, quaternion<T>{T(0), T(1), T(0), T(0)}, T(8) * epsilon<T>));
  const auto power = try_pow(quaternion<T>{denorm<T>, T(0), T(0), T(0)}, T(0));
  REQUIRE(power.has_value());
  CHECK(*power == quaternion<T>::identity());
}

TEMPLATE_TEST_CASE("rotation about a subnormal axis", "[extremes][rotation]", float, double) {
  using T = TestType;
  // The axis (dm, 0, 0) is x: R = (cos ½, sin ½, 0, 0).
  const vec3<T> axis{denorm<T>, T(0), T(0)};
  const quaternion<T> expected{std::cos(T(0.5)), std::sin(T(0.5)), T(0), T(0)};
  CHECK(close(quaternion<T>::rotation(T(1), axis), expected, T(2) * epsilon<T>));
  CHECK(close(dual_quaternion<T>::rotation(T(1), axis).real, expected, T(2) * epsilon<T>));
  const line<T> through_origin{axis, vec3<T>::zero()};
  CHECK(close(plane_model::to_dual_quaternion(plane_model::rotor(T(1), through_origin)),
              dual_quaternion<T>{expected, quaternion<T>::zero()}, T(2) * epsilon<T>));
  CHECK(close(plane_model::to_dual_quaternion(plane_model::rotor(T(1), axis)),
              dual_quaternion<T>{expected, quaternion<T>::zero()}, T(2) * epsilon<T>));
}

TEMPLATE_TEST_CASE("slerp of equal ends for huge and NaN parameters", "[extremes][slerp]", float, double) {
  using T = TestType;
  const quaternion<T> p = normalize(quaternion<T>{T(0.5), T(-0.2), T(0.7), T(0.1)});
  assertion_probe probe;
  // slerp(p, p; t) = p for every t: the arc has length 0.
  for (const T t : {T(2e7), T(1e6), T(1e15), T(1e16), T(-3e9), T(0.5)}) {
    CAPTURE(t);
    CHECK(close(slerp(p, p, t), p, T(2) * epsilon<T>));
  }
  CHECK(probe.failures() == 0);
  // t = NaN: no assertion (the result is not a number, as t).
  static_cast<void>(slerp(p, p, quiet_nan<T>));
  CHECK(probe.failures() == 0);
}

TEMPLATE_TEST_CASE("dual number and laurent try_inverse are empty where 1/a overflows", "[extremes][consistency]", float, double) {
  using T = TestType;
  // 1/dm overflows, as for the quaternion twin (which is empty).
  CHECK_FALSE(try_inverse(quaternion<T>{denorm<T>, T(0), T(0), T(0)}).has_value());
  CHECK_FALSE(try_inverse(dual_number<T>{denorm<T>, T(0)}).has_value());
  CHECK_FALSE(try_inverse(dual_number<T>{T(1e-30), maximum<T>}).has_value());  // −b/a² overflows
  CHECK_FALSE(try_inverse(clifford::laurent<T, -1, 1>(denorm<T>)).has_value());
  // Representable inverses stay: 1/(2 + 4ε) = ½ − ε.
  CHECK(*try_inverse(dual_number<T>{T(2), T(4)}) == dual_number<T>{T(0.5), T(-1)});
  const auto l = try_inverse(clifford::laurent<T, -1, 1>(T(4)));
  REQUIRE(l.has_value());
  CHECK(l->coefficient(0) == T(0.25));
}

TEMPLATE_TEST_CASE("dual atan2 with a large representable derivative", "[extremes][consistency]", float, double) {
  using T = TestType;
  // atan2(1 + y1 ε, 1 + x1 ε) = π/4 + (y1 − x1)/2 ε; y1 = −x1 = max/1.5 gives max/1.5.
  const T y1 = maximum<T> / T(1.5);
  const auto a = try_atan2(dual_number<T>{T(1), y1}, dual_number<T>{T(1), -y1});
  REQUIRE(a.has_value());
  CHECK(close(a->real, T(0.785398163397448309616), epsilon<T>));
  CHECK(close(a->dual, y1, T(4) * epsilon<T> * y1));
  // Beyond the range the derivative is not representable: empty.
  CHECK_FALSE(try_atan2(dual_number<T>{T(1e-20), maximum<T>}, dual_number<T>{T(1e-20), -maximum<T>}).has_value());
}

TEMPLATE_TEST_CASE("lines with tiny directions", "[extremes][geometry]", float, double) {
  using T = TestType;
  const T d = std::is_same<T, float>::value ? T(1e-23) : T(1e-170);  // |v|² underflows
  // L1: the x axis; L2: parallel to it through (0, 1, 0), moment (0, 1, 0) × (d, 0, 0) = (0, 0, −d);
  // L3: through (0, 0, 2) along y, moment (0, 0, 2) × (0, d, 0) = (−2d, 0, 0). Direct geometry:
  // dist(L1, L2) = 1, dist(L1, L3) = 2, L1 ⟂ L3 with dual angle π/2 + 2 ε (L3 lies at +2 along
  // n = v1 × v3 ∝ z); the point of L2 nearest O is (0, 1, 0).
  const line<T> l1{{d, T(0), T(0)}, vec3<T>::zero()};
  const line<T> l2{{d, T(0), T(0)}, {T(0), T(0), -d}};
  const line<T> l3{{T(0), d, T(0)}, {T(-2) * d, T(0), T(0)}};
  const T tol = T(8) * epsilon<T>;  // a few roundings of values of size ≤ 2
  const auto parallel = try_distance(l1, l2);
  REQUIRE(parallel.has_value());
  CHECK(close(*parallel, T(1), tol));
  const auto skew = try_distance(l1, l3);
  REQUIRE(skew.has_value());
  CHECK(close(*skew, T(2), tol));
  const auto nearest = try_closest_point_to_origin(l2);
  REQUIRE(nearest.has_value());
  CHECK(close(*nearest, point<T>::at({T(0), T(1), T(0)}), tol));
  const auto angle = try_dual_angle(l1, l3);
  REQUIRE(angle.has_value());
  CHECK(close(*angle, dual_number<T>{T(1.57079632679489661923), T(2)}, tol));
  CHECK_FALSE(try_dual_angle(l1, l2).has_value());  // parallel: not defined
}

TEMPLATE_TEST_CASE("distances with subnormal normals and directions", "[extremes][geometry]", float, double) {
  using T = TestType;
  const T dm = denorm<T>;
  // The plane x + y + z = 0 with normal (3dm, 3dm, 3dm): the point (1, 1, 1) is at 3/√3 = √3.
  const auto to_plane = try_distance(point<T>::at({T(1), T(1), T(1)}), plane<T>{{T(3) * dm, T(3) * dm, T(3) * dm}, T(0)});
  REQUIRE(to_plane.has_value());
  CHECK(close(*to_plane, std::sqrt(T(3)), T(4) * epsilon<T>));
  // The line through O along (dm, dm, 2dm) ∥ (1, 1, 2): the point (1, 0, 0) is at
  // |(1, 0, 0) × (1, 1, 2)|/|(1, 1, 2)| = |(0, −2, 1)|/√6 = √(5/6).
  const auto to_line = try_distance(point<T>::at({T(1), T(0), T(0)}), line<T>{{dm, dm, T(2) * dm}, vec3<T>::zero()});
  REQUIRE(to_line.has_value());
  CHECK(close(*to_line, std::sqrt(T(5) / T(6)), T(4) * epsilon<T>));
}

TEMPLATE_TEST_CASE("point-model checked twins never assert on infinite parts", "[extremes][point_model]", float, double) {
  using T = TestType;
  namespace pm = dualq::point_model;
  const pm::multivector<T> p = pm::point(vec3<T>{T(1), T(2), T(3)});
  pm::multivector<T> l = pm::line(vec3<T>{T(1), T(0), T(0)}, vec3<T>{T(0), T(0), T(0)});
  l[clifford::blade4::e01].set_coefficient(-1, T(1));  // a 1/ε part: not a finite line
  assertion_probe probe;
  CHECK_FALSE(pm::try_distance(p, l).has_value());
  // P·P = e0² + … carries a 1/ε part (the point metric): not a finite element.
  const vec3<T> eye{T(0), T(0), T(5)};
  const dualq::plane<T> screen{vec3<T>::unit_z(), T(0)};
  CHECK_FALSE(pm::try_pseudo_perspective(eye, screen, p * p).has_value());
  CHECK(probe.failures() == 0);
  // A finite point is still mapped: the point (1, 2, 3) of unit mass, eye height 5.
  CHECK(pm::try_pseudo_perspective(eye, screen, p).has_value());
  // The unit-direction line along x through O: the point (1, 2, 3) is at √(2² + 3²) = √13.
  const auto d = pm::try_distance(p, pm::line(vec3<T>{denorm<T>, T(0), T(0)}, vec3<T>::zero()));
  REQUIRE(d.has_value());
  CHECK(close(*d, std::sqrt(T(13)), T(4) * epsilon<T> * T(4)));
}

TEMPLATE_TEST_CASE("model pseudo-perspectives reject what perspective rejects", "[extremes][perspective]", float, double) {
  using T = TestType;
  namespace pm = dualq::point_model;
  namespace gm = dualq::plane_model;
  // The eye at a subnormal height above z = 0: 1/h overflows, perspective<T> rejects it.
  const vec3<T> eye{T(0), T(0), denorm<T>};
  const vec3<T> through = vec3<T>::zero(), normal = vec3<T>::unit_z();
  CHECK_FALSE(dualq::perspective<T>::try_pseudo(eye, through, normal).has_value());
  assertion_probe probe;
  CHECK_FALSE(pm::try_pseudo_perspective(eye, through, normal, pm::point(vec3<T>{T(1), T(2), T(3)})).has_value());
  CHECK_FALSE(gm::try_pseudo_perspective(eye, through, normal, gm::point(vec3<T>{T(1), T(2), T(3)})).has_value());
  // Coordinates whose squares overflow: the point model is empty, never NaN, never asserting.
  const T huge = std::is_same<T, float>::value ? T(1.8e19) : T(1.3e154);
  const vec3<T> far_eye{T(0), T(0), T(5)};
  const auto far = pm::try_pseudo_perspective(far_eye, through, normal, pm::point(vec3<T>{huge, huge, huge}));
  if (far) {
    for (const auto& c : far->coefficients)
      for (int k = c.lowest; k <= c.highest; ++k) CHECK(std::isfinite(c.coefficient(k)));
  }
  CHECK(probe.failures() == 0);
}

TEST_CASE("basis_vector and flip_basis_vector assert on an out-of-range index", "[extremes][clifford]") {
  using mv = clifford::pga<double>;
  const mv x = mv::basis_vector(1, 2.0) + mv::scalar(3.0);
  assertion_probe probe;
  // Indices 0..3 are e0..e3; 4 and 32 do not exist (32 would shift past the width of unsigned).
  CHECK(mv::basis_vector(4) == mv::zero());
  CHECK(mv::basis_vector(32) == mv::zero());
  CHECK(mv::basis_vector(-1) == mv::zero());
  CHECK(probe.failures() == assertion_probe::expected(3));
  CHECK(clifford::flip_basis_vector(x, 32) == x);
  CHECK(probe.failures() == assertion_probe::expected(4));
  // In range: e1 ↦ −e1.
  CHECK(clifford::flip_basis_vector(x, 1) == mv::scalar(3.0) - mv::basis_vector(1, 2.0));
  CHECK(mv::basis_vector(3)[8u] == 1.0);
  CHECK(probe.failures() == assertion_probe::expected(4));
}

TEMPLATE_TEST_CASE("perspective at the extremes of the range", "[extremes][perspective]", float, double) {
  using T = TestType;
  const bool single = std::is_same<T, float>::value;
  // The eye on the screen, everything of size 1e-160 (double) / 1e-20 (float): h = 0 exactly.
  const T tiny = single ? T(1e-20) : T(1e-160);
  const vec3<T> e{tiny, tiny, tiny};
  CHECK_FALSE(perspective<T>::try_projection(e, e, e).has_value());
  CHECK_FALSE(perspective<T>::try_pseudo(e, e, e).has_value());
  // An eye 1e-36 (float) / 1e-300 (double) above z = 0: accepted, but the image of a far point
  // (b/h = 1e3/h resp. 1e10/h) is beyond the range: try_apply is empty, never NaN.
  const T low = single ? T(1e-36) : T(1e-300);
  const auto map = perspective<T>::try_projection(vec3<T>{T(0), T(0), low}, plane<T>{vec3<T>::unit_z(), T(0)});
  REQUIRE(map.has_value());
  const auto image = map->try_apply(point<T>::at({T(1), T(2), single ? T(1e3) : T(1e10)}));
  if (image) CHECK(finite(image->weighted_position));
  CHECK_FALSE(image.has_value());
  // A point on the screen is fixed: (1, 2, 0) ↦ (1, 2, 0) with mass 1.
  const auto fixed = map->try_apply(point<T>::at({T(1), T(2), T(0)}));
  REQUIRE(fixed.has_value());
  CHECK(close(*fixed, point<T>::at({T(1), T(2), T(0)}), T(4) * epsilon<T>));
  // θ = denorm_min: cot θ and csc θ are infinite.
  CHECK_FALSE(quaternion_perspective<T>::try_canonical(denorm<T>, vec3<T>::unit_z()).has_value());
  CHECK(quaternion_perspective<T>::try_canonical(T(0.5), vec3<T>::unit_z()).has_value());
}

TEMPLATE_TEST_CASE("components near the largest finite value", "[extremes][fuzz]", float, double) {
  using T = TestType;
  const T big = maximum<T> / T(2);
  // log of (big, 0, 0, −2 big): |q| = √5 big overflows, log|q| = log big + ½ log 5 does not;
  // the angle is atan2(2, 1) about −z.
  const auto l = try_log(quaternion<T>{big, T(0), T(0), T(-2) * big});
  REQUIRE(l.has_value());
  CHECK(close(l->w, std::log(big) + T(0.5) * std::log(T(5)), T(4) * epsilon<T> * std::log(big)));
  CHECK(close(l->vector(), vec3<T>{T(0), T(0), -std::atan2(T(2), T(1))}, T(4) * epsilon<T>));
  // exp of a dual part near the largest value: never NaN. ξ = (0, x, 0, 0) + ε (0, 0, b, b):
  // exp ξ = (cos x, sin x, 0, 0) + ε (0, 0, sinc x · b, sinc x · b) (b ⟂ a: no slide).
  const T x = T(2);
  const dual_quaternion<T> e = exp(dual_quaternion<T>{{T(0), x, T(0), T(0)}, {T(0), T(0), big, big}});
  const T expected = (std::sin(x) / x) * big;
  CHECK(close(e.dual.y / big, expected / big, T(8) * epsilon<T>));
  CHECK(close(e.dual.z / big, expected / big, T(8) * epsilon<T>));
  CHECK(e.dual.w == T(0));
  CHECK(e.dual.x == T(0));
  // Rotations about an axis whose length overflows: about x.
  const quaternion<T> r = quaternion<T>::rotation(T(1), {big, big / T(1e6), T(0)});
  const T ux = T(1) / std::sqrt(T(1) + T(1e-12)), uy = T(1e-6) * ux;  // (1, 1e-6, 0)/|(1, 1e-6, 0)|
  CHECK(close(r, quaternion<T>{std::cos(T(0.5)), std::sin(T(0.5)) * ux, std::sin(T(0.5)) * uy, T(0)}, T(4) * epsilon<T>));
  const dual_quaternion<T> s = dual_quaternion<T>::rotation(T(1), line<T>{{big, T(0), T(0)}, vec3<T>::zero()});
  CHECK(close(s.real, quaternion<T>{std::cos(T(0.5)), std::sin(T(0.5)), T(0), T(0)}, T(4) * epsilon<T>));
  // The distance 1.5 max of two points at ±0.75 max overflows: empty, not ∞.
  const T far = maximum<T> * T(0.75);
  CHECK_FALSE(try_distance(point<T>::at({far, T(0), T(0)}), point<T>::at({-far, T(0), T(0)})).has_value());
}

TEMPLATE_TEST_CASE("is_unit and try_norm with dual parts at the ends of the range", "[extremes][is_unit][fuzz]", float, double) {
  using T = TestType;
  // q1 with components near max: |q1| = 1.13 max overflows, q0·q1 = 0.8 max is far from 0.
  const T big = maximum<T> * T(0.8);
  const dual_quaternion<T> q{quaternion<T>::identity(), {big, big, T(0), T(0)}};
  CHECK_FALSE(is_unit(q));
  // Orthogonal to q0 it is unit (q0·q1 = 0), even though |q1| overflows.
  CHECK(is_unit(dual_quaternion<T>{quaternion<T>::identity(), {T(0), big, big, T(0)}}));
  // |q1|² underflows to 0 although q1 ≠ 0: (q0·q1)/|q0| is still exact, s O + ε t O gives t.
  const bool single = std::is_same<T, float>::value;
  const T s = single ? T(1e-12) : T(1e-71), t = single ? T(1e-25) : T(5e-251);
  const auto n = try_norm(dual_quaternion<T>{{s, T(0), T(0), T(0)}, {t, T(0), T(0), T(0)}});
  REQUIRE(n.has_value());
  CHECK(close(n->real, s, T(2) * epsilon<T> * s));
  CHECK(close(n->dual, t, T(4) * epsilon<T> * t));
}

TEMPLATE_TEST_CASE("point-model perspective with a subnormal screen normal", "[extremes][point_model][perspective]", float, double) {
  using T = TestType;
  namespace pm = dualq::point_model;
  // The screen through Q = (0.3, 0.7, 1.1) with the normal (3dm, 3dm, 3dm) ∥ (1, 1, 1): the plane
  // x + y + z = 2.1 (N·Q with the subnormal N would round 0.9 dm to dm). Eye E = (0, 0, 5), point
  // P = (1, 2, 3): h = (5 − 2.1)/√3, b = (6 − 2.1)/√3, and the projection is the homogeneous M/h
  // image (P − (b/h) E ; 1 − b/h) with b/h = 3.9/2.9 (direct geometry).
  const vec3<T> eye{T(0), T(0), T(5)}, through{T(0.3), T(0.7), T(1.1)};
  const vec3<T> normal{T(3) * denorm<T>, T(3) * denorm<T>, T(3) * denorm<T>};
  const auto image = pm::try_perspective(eye, through, normal, pm::point(vec3<T>{T(1), T(2), T(3)}));
  REQUIRE(image.has_value());
  const T ratio = (T(6) - (T(0.3) + T(0.7) + T(1.1))) / (T(5) - (T(0.3) + T(0.7) + T(1.1)));
  const point<T> expected{{T(1), T(2), T(3) - ratio * T(5)}, T(1) - ratio};
  CHECK(close(pm::extract_point(*image), expected, T(64) * epsilon<T>));  // a dozen roundings of values ≤ 7
}
