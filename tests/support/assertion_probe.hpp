// tests/support/assertion_probe.hpp — observe DUALQ_ASSERT without dying.
//
// Catch2 v2 has no death tests, so tests install a handler that counts failures instead of
// aborting (config.hpp: "a documented assert hook"). While a probe is alive, a failed
// precondition increments failures() and the function returns its documented fallback.
//   assertion_probe probe;
//   inverse(zero_dq);
//   CHECK(probe.failures() == 1);   // only in builds where DUALQ_ASSERT is active
#pragma once

#include <dualq/config.hpp>

namespace dualq::test {

class assertion_probe {
 public:
  assertion_probe() : previous_(set_assertion_handler(&count)) { counter() = 0; }
  ~assertion_probe() { set_assertion_handler(previous_); }
  assertion_probe(const assertion_probe&) = delete;
  assertion_probe& operator=(const assertion_probe&) = delete;

  int failures() const { return counter(); }
  /// Whether DUALQ_ASSERT is compiled in (NDEBUG not defined): expected failures are 1, else 0.
  static constexpr int expected(int n) {
#ifdef NDEBUG
    return n * 0;
#else
    return n;
#endif
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  static void count(const char*, const char*, const char*, int) { ++counter(); }
  assertion_handler previous_;
};

}  // namespace dualq::test
