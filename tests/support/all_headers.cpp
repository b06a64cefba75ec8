// Includes every dualq header (the umbrella, io.hpp and glm.hpp) and uses a little of each,
// so that the flag-variant builds in tests/CMakeLists.txt (-std=c++20, -O0, -O2 -ffast-math,
// -fno-exceptions -fno-rtti) compile the whole library.
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>
#include <dualq/io.hpp>

#include <sstream>

int main() {
  using namespace dualq;
  const auto motion = dual_quaternion<double>::translation({1, 2, 3}) *
                      dual_quaternion<double>::rotation(0.5, vec3<double>{0, 0, 1});
  const point<double> moved = transform(motion, point<double>{{1, 0, 0}});
  std::ostringstream out;
  out << motion << moved << to_mat4(motion);
  const auto back = from_glm(to_glm(motion));
  return (back == motion && !out.str().empty()) ? 0 : 1;
}
