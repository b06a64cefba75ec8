// tests/test_compile_time.cpp — compile-time guarantees. The static_asserts
// live in tests/support/all_headers.hpp (this file failing to COMPILE is the failure); the
// run-time checks below confirm that the constexpr results equal the run-time ones and that
// the value types copy bytewise.
#include <catch2/catch.hpp>

#include <cstring>

#include "support/all_headers.hpp"
#include "support/random.hpp"

using namespace dualq;

TEMPLATE_TEST_CASE("constexpr products equal the run-time products", "[compile_time]", float, double) {
  using T = TestType;
  constexpr dual_quaternion<T> a = dual_quaternion<T>::translation({T(2), T(4), T(-6)});
  constexpr dual_quaternion<T> product = a * quaternion_conjugate(a);
  static_assert(product == dual_quaternion<T>::identity(), "q q* = 1 in constexpr context");
  dualq::test::random_source<T> rng(904);
  for (int trial = 0; trial < dualq::test::random_cases; ++trial) {
    const vec3<T> t = rng.vector(T(4));
    volatile T scale = T(1);  // keeps the run-time path at run time
    const dual_quaternion<T> runtime = dual_quaternion<T>::translation(scale * t);
    // Translations compose exactly by adding t/2 when the halves are exact: t/2 of an exact
    // binary fraction is exact; compare with the exact sum.
    const dual_quaternion<T> composed = runtime * a;
    CHECK(composed.real == quaternion<T>::identity());
    CHECK(composed.dual == quaternion<T>{T(0), T(0.5) * t.x + T(1), T(0.5) * t.y + T(2), T(0.5) * t.z - T(3)});
  }
}

TEMPLATE_TEST_CASE("value types copy bytewise", "[compile_time]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(905);
  const dual_quaternion<T> q = rng.rigid_motion();
  dual_quaternion<T> copy;
  std::memcpy(&copy, &q, sizeof q);  // legal because the type is trivially copyable
  CHECK(copy == q);
  CHECK(sizeof(dual_quaternion<T>) == 8 * sizeof(T));  // no padding, no vtable
  CHECK(sizeof(mat4<T>) == 16 * sizeof(T));
  CHECK(sizeof(point<T>) == 4 * sizeof(T));
}
