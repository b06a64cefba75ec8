// Compiled with -fno-exceptions -fno-rtti: every dualq header must build and run without
// exceptions (README "Errors": nothing throws). Exercises one checked and one fast path per header.
#include <dualq/dualq.hpp>

int main() {
  using namespace dualq;
  const auto q = dual_quaternion<double>::rotation(0.5, vec3<double>{0, 0, 1}) *
                 dual_quaternion<double>::translation({1, 2, 3});
  const bool has_inverse = try_inverse(q).has_value();
  const bool zero_has_no_inverse = !try_inverse(dual_quaternion<double>::zero()).has_value();
  const bool unit = is_unit(normalize(2.0 * q));
  return (has_inverse && zero_has_no_inverse && unit) ? 0 : 1;
}
