// A tiny downstream program — the README's "move a point" example — built against an
// installed dualq (find_package) and a vendored one (add_subdirectory).
#include <dualq/dualq.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace dualq;
  const double quarter_turn = std::acos(-1.0) / 2;
  const auto motion = dual_quaternion<double>::translation({1, 2, 3})                            // then translate
                      * dual_quaternion<double>::rotation(quarter_turn, vec3<double>{0, 0, 1});  // rotate first
  const point<double> moved = transform(motion, point<double>{{1, 0, 0}});                       // (1, 3, 3)
  const vec3<double> p = moved.weighted_position;
  const bool ok = std::abs(p.x - 1) < 1e-12 && std::abs(p.y - 3) < 1e-12 && std::abs(p.z - 3) < 1e-12 &&
                  moved.mass == 1;
  std::printf("consumer: (%g, %g, %g) %s\n", p.x, p.y, p.z, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
