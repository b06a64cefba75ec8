// Tests for dualq/config.hpp and dualq/io.hpp: the assertion hook of the error policy and
// the stream formats.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <dualq/config.hpp>
#include <dualq/dual_quaternion.hpp>
#include <dualq/io.hpp>
#include <dualq/quaternion.hpp>
#include <dualq/vec3.hpp>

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

TEMPLATE_TEST_CASE("detail toolbox: scales, finiteness and constants", "[config]", float, double) {
  using T = TestType;
  using dualq::detail::power_of_two_scale;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  // The power of two 2^k <= max|c| < 2^(k+1), checked against frexp of the largest component.
  const T a[3] = {T(-5), T(3), T(0.25)};
  CHECK(power_of_two_scale(a) == T(4));
  const T tiny[2] = {std::numeric_limits<T>::denorm_min(), T(0)};
  CHECK(power_of_two_scale(tiny) == std::numeric_limits<T>::denorm_min());
  const T zero[2] = {T(0), T(-0.0)};
  CHECK(power_of_two_scale(zero) == T(0));
  // A NaN anywhere gives NaN, also before finite components (it used to be dropped there).
  const T nan_first[3] = {nan, T(1), T(2)}, nan_middle[3] = {T(1), nan, T(2)}, nan_last[3] = {T(1), T(2), nan};
  CHECK(std::isnan(power_of_two_scale(nan_first)));
  CHECK(std::isnan(power_of_two_scale(nan_middle)));
  CHECK(std::isnan(power_of_two_scale(nan_last)));
  const T with_inf[2] = {T(1), -inf};
  CHECK(power_of_two_scale(with_inf) == inf);
  CHECK(dualq::detail::is_usable_scale(T(4)));
  CHECK_FALSE(dualq::detail::is_usable_scale(T(0)));
  CHECK_FALSE(dualq::detail::is_usable_scale(inf));
  CHECK_FALSE(dualq::detail::is_usable_scale(nan));
  static_assert(dualq::detail::is_finite(T(1)) && !dualq::detail::is_finite(std::numeric_limits<T>::infinity()), "constexpr is_finite");
  CHECK_FALSE(dualq::detail::is_finite(nan));
  CHECK_FALSE(dualq::detail::is_finite(dualq::vec3<T>{T(0), inf, T(0)}));
  CHECK_FALSE(dualq::detail::is_finite(dualq::quaternion<T>{nan, T(0), T(0), T(0)}));
  CHECK(dualq::detail::is_finite(dualq::quaternion<T>{T(1), T(2), T(3), T(4)}));
  // The constants against the C library in long double, rounded once to T (exact match).
  CHECK(dualq::detail::pi<T> == static_cast<T>(std::acos(-1.0L)));
  CHECK(dualq::detail::ln2<T> == static_cast<T>(std::log(2.0L)));
  // max_abs: the ∞-norm, NaN when a component is NaN.
  CHECK(dualq::max_abs(dualq::vec3<T>{T(-7), T(3), T(5)}) == T(7));
  CHECK(dualq::max_abs(dualq::vec3<T>{T(1), T(-2), T(0)}) == T(2));
  CHECK(std::isnan(dualq::max_abs(dualq::vec3<T>{nan, T(3), T(5)})));
  CHECK(std::isnan(dualq::max_abs(dualq::vec3<T>{T(3), T(5), nan})));
  static_assert(dualq::max_abs(dualq::vec3<T>{T(1), T(-4), T(2)}) == T(4), "constexpr max_abs");
  // Normalizations with a NaN component among finite ones are empty (the rescaled path).
  CHECK_FALSE(dualq::try_normalize(dualq::vec3<T>{nan, T(1), T(2)}).has_value());
  CHECK_FALSE(dualq::try_normalize(dualq::quaternion<T>{nan, T(1), T(2), T(3)}).has_value());
  // The rescaled path of a subnormal vector: (3, 4, 0)·tiny normalizes to (0.6, 0.8, 0)
  // within 2 ε (one rounding in the division by the length, one in the length).
  const T d = std::numeric_limits<T>::denorm_min() * T(1024);
  const auto u = dualq::try_normalize(dualq::vec3<T>{T(3) * d, T(4) * d, T(0)});
  REQUIRE(u.has_value());
  CHECK(std::fabs(u->x - T(0.6)) <= T(2) * dualq::epsilon<T>);
  CHECK(std::fabs(u->y - T(0.8)) <= T(2) * dualq::epsilon<T>);
}
