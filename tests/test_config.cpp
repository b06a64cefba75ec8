// Tests for dualq/config.hpp and dualq/io.hpp: the assertion hook of the error policy and
// the stream formats.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include <dualq/config.hpp>
#include <dualq/dual_quaternion.hpp>
#include <dualq/io.hpp>

namespace {
int calls = 0;
std::string last_message;
void recording_handler(const char*, const char* message, const char*, int) {
  ++calls;
  last_message = message;
}
}  // namespace

TEST_CASE("set_assertion_handler routes failed preconditions and restores the previous handler", "[config]") {
  calls = 0;
  const dualq::assertion_handler previous = dualq::set_assertion_handler(&recording_handler);
  const auto result = dualq::inverse(dualq::dual_quaternion<double>::zero());
#ifdef NDEBUG
  CHECK(calls == 0);  // DUALQ_ASSERT compiles to nothing under NDEBUG
#else
  CHECK(calls == 1);
  CHECK(last_message.find("real part is zero") != std::string::npos);
#endif
  CHECK(result == dualq::dual_quaternion<double>::zero());  // the documented fallback
  CHECK(dualq::set_assertion_handler(previous) == &recording_handler);
  CHECK(dualq::set_assertion_handler(nullptr) == previous);  // nullptr restores the default
}

TEST_CASE("io: every core type prints the way the math reads", "[io]") {
  std::ostringstream out;
  out << dualq::vec3<double>{1, 2, 3} << ' ' << dualq::dual_number<double>{1, -2} << ' '
      << dualq::quaternion<double>{1, 2, 3, 4} << ' '
      << dualq::dual_quaternion<double>::translation({2, 0, 0}) << ' '
      << dualq::point<double>{{1, 2, 3}} << ' ' << dualq::plane<double>{{0, 0, 1}, -2} << ' '
      << dualq::line<double>{{1, 0, 0}, {0, 0, 1}};
  CHECK(out.str() ==
        "(1, 2, 3) 1 - 2ε [1; 2, 3, 4] [1; 0, 0, 0] + ε[0; 1, 0, 0] point((1, 2, 3); 1) "
        "plane((0, 0, 1); -2) line((1, 0, 0) | (0, 0, 1))");
  std::ostringstream matrix;
  matrix << dualq::mat3<double>::identity();
  CHECK(matrix.str() == "[[1, 0, 0]\n [0, 1, 0]\n [0, 0, 1]]");
}
