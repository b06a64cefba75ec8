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
#include <limits>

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
