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
