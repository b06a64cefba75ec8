// tests/compile_fail/nodiscard_normalize.cpp — compiled twice by check_nodiscard.cmake (CTest
// nodiscard_normalize): with DUALQ_USE_RESULT the results are used and it must compile; without
// it the results of normalize(q) and try_normalize(q) are dropped, which [[nodiscard]] makes a
// diagnostic, so under -Werror=unused-result it must not compile.
#include <dualq/dualq.hpp>

int main() {
  const dualq::dual_quaterniond q = dualq::dual_quaterniond::rotation(0.5, dualq::vec3d{0.0, 0.0, 2.0});
#ifdef DUALQ_USE_RESULT
  const dualq::dual_quaterniond n = dualq::normalize(q);
  const bool engaged = dualq::try_normalize(q).has_value();
  return n.real.w > 0.0 && engaged ? 0 : 1;
#else
  dualq::normalize(q);      // dropped: the diagnostic this test expects
  dualq::try_normalize(q);  // dropped as well
  return 0;
#endif
}
