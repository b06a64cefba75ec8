// tests/support/all_headers.cpp — one translation unit with every dualq header and the
// compile-time static_asserts, built with flag variants:
//   -std=c++17 / -std=c++20, -O0 / -O2 -ffast-math, -fno-exceptions -fno-rtti.
// It also runs a few checked twins and prints what -ffast-math changed (see docs/reliability.md:
// under -ffinite-math-only the compiler may assume no NaN/Inf, so guards written with
// std::isfinite may be folded away). It returns 0 unless an invariant that must hold in every
// mode fails.
#include "all_headers.hpp"

#include <cstdio>
#include <limits>

int main() {
  using namespace dualq;
  int failures = 0;
  const auto expect = [&failures](bool condition, const char* what) {
    if (!condition) {
      std::printf("all_headers: FAILED %s\n", what);
      ++failures;
    }
  };
  // Valid input: identical results in every mode.
  const dual_quaterniond q = dual_quaterniond::from_rotation_translation(quaterniond::rotation(0.7, {1, 2, 3}), {1, -2, 0.5});
  expect(is_unit(q), "rotation x translation is unit");
  expect(try_normalize(2.0 * q).has_value(), "try_normalize of 2q");
  expect(try_from_mat4(to_mat4(q)).has_value(), "try_from_mat4 round trip");
  expect(try_log(q).has_value(), "try_log");
  // Degenerate input that does not rely on NaN/Inf: empty in every mode.
  expect(!try_normalize(dual_quaterniond{quaterniond::zero(), quaterniond::identity()}).has_value(), "q0 = 0 empty");
  expect(!try_inverse(dual_quaterniond::zero()).has_value(), "inverse of 0 empty");
  // Non-finite input: with -ffinite-math-only the behaviour is outside the compiler's model.
  // Report it instead of asserting.
  volatile double infinity = std::numeric_limits<double>::infinity();
  const dual_quaterniond huge{{infinity, 0, 0, 0}, {0, 0, 0, 0}};
  const bool rejected = !try_normalize(huge).has_value();
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
  std::printf("all_headers: -ffinite-math-only: try_normalize(inf) %s (not guaranteed in this mode)\n",
              rejected ? "empty" : "NOT empty");
#else
  expect(rejected, "try_normalize(inf) empty");
#endif
  std::printf("all_headers: C++%ld, %s, exceptions %s, rtti %s: %s\n", static_cast<long>(__cplusplus),
#ifdef __FAST_MATH__
              "fast-math",
#else
              "IEEE",
#endif
#if defined(__cpp_exceptions)
              "on",
#else
              "off",
#endif
#if defined(__cpp_rtti) || defined(__GXX_RTTI)
              "on",
#else
              "off",
#endif
              failures == 0 ? "ok" : "FAILED");
  return failures == 0 ? 0 : 1;
}
