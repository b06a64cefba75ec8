// A tiny downstream program: moves a vector with a dual quaternion and checks the result.
#include <dualq/dualq.hpp>
#include <cmath>
#include <cstdio>

int main() {
  using namespace dualq;
  const auto motion = dual_quaternion<double>::translation({1.0, 2.0, 3.0}) *
                      dual_quaternion<double>::rotation(std::acos(-1.0) / 2, vec3<double>{0, 0, 1});
  // x ↦ R x + t, read off the unit dual quaternion (spec 1.4.1).
  const vec3<double> moved = rotate(rotation_part(motion), vec3<double>{1.0, 0.0, 0.0}) + translation_part(motion);
  const bool ok = std::abs(moved.x - 1.0) < 1e-12 && std::abs(moved.y - 3.0) < 1e-12 &&
                  std::abs(moved.z - 3.0) < 1e-12;
  std::printf("consumer: (%g, %g, %g) %s\n", moved.x, moved.y, moved.z, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
