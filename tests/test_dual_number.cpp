// Tests for dualq/dual_number.hpp (Goldman §1.1): arithmetic, the conjugate, the inverse, and
// f(a + bε) = f(a) + b f′(a) ε checked against central finite differences in long double and
// against identities, plus every domain boundary of docs/dual_number.md's table.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include <dualq/dual_number.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;

namespace {

// f′(a) by the five-point central difference in long double, step h proportional to |a|
// (floored at 0.05) so that functions steep near 0 (log, sqrt, pow) keep a small relative
// error (also 0.05 from acos's singularity at ±1): truncation h⁴ f⁽⁵⁾/30 ≲ 1e-14 relative,
// roundoff ≈ 1e-19/h ≲ 1e-13.
long double central_difference(const std::function<long double(long double)>& f, long double a) {
  const long double h = 1e-5L * std::fmax(0.05L, std::fabs(a));
  return (-f(a + 2 * h) + 8 * f(a + h) - 8 * f(a - h) + f(a - 2 * h)) / (12 * h);
}

// Tolerance for comparing a T computation of value/derivative of size `magnitude` with the
// long double reference: a few dozen roundings in T, plus a 1e-12 finite-difference floor.
template <class T>
T derivative_tolerance(long double magnitude) {
  return static_cast<T>((64.0L * epsilon<T> + 1e-12L) * std::fmax(1.0L, std::fabs(magnitude)));
}

template <class T>
void check_against_finite_difference(const dual_number<T>& result, const dual_number<T>& x,
                                     const std::function<long double(long double)>& f) {
  INFO("x = " << x << ", result = " << result);
  const long double value = f(x.real);
  const long double derivative = central_difference(f, x.real) * x.dual;
  CHECK(close<T>(result.real, static_cast<T>(value), derivative_tolerance<T>(value)));
  INFO("reference derivative = " << static_cast<double>(derivative));
  CHECK(close<T>(result.dual, static_cast<T>(derivative), derivative_tolerance<T>(derivative)));
}

}  // namespace

TEMPLATE_TEST_CASE("dual_number arithmetic follows ε² = 0", "[dual_number]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(101);
  const T tol = 8 * epsilon<T>;  // one or two roundings of products of values ≤ 1
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_number<T> a{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const dual_number<T> b{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const T s = rng.uniform(-1, 1);
    // (a + bε)(x + yε) = ax + (ay + bx)ε, written out by hand.
    const dual_number<T> product = a * b;
    CHECK(close(product.real, a.real * b.real, tol));
    CHECK(close(product.dual, a.real * b.dual + a.dual * b.real, tol));
    CHECK(close(a * b, b * a, tol));
    CHECK(close(a + b, dual_number<T>{a.real + b.real, a.dual + b.dual}, tol));
    CHECK(close(a - b, dual_number<T>{a.real - b.real, a.dual - b.dual}, tol));
    CHECK(close(s * a, dual_number<T>{s * a.real, s * a.dual}, tol));
    CHECK(close(a * s, s * a, tol));
    CHECK(close(a + s, dual_number<T>{a.real + s, a.dual}, tol));
    CHECK(close(s - a, dual_number<T>{s - a.real, -a.dual}, tol));
    // The pure dual unit squares to zero; the conjugate gives a real norm a².
    const dual_number<T> epsilon_unit{T(0), a.dual};
    CHECK((epsilon_unit * epsilon_unit).real == T(0));
    CHECK((epsilon_unit * epsilon_unit).dual == T(0));
    CHECK(close(a * conjugate(a), dual_number<T>{a.real * a.real, T(0)}, tol));
    CHECK(conjugate(conjugate(a)) == a);
    if (std::fabs(b.real) > T(0.1)) {
      // a / b · b = a; 1/b = 1/b0 − (b1/b0²)ε. Quotients by |b0| ≥ 0.1 amplify roundings ≤ 100×.
      const T division_tol = 1000 * epsilon<T>;
      CHECK(close((a / b) * b, a, division_tol));
      CHECK(close(inverse(b), dual_number<T>{1 / b.real, -b.dual / (b.real * b.real)}, division_tol));
      CHECK(close(*try_inverse(b) * b, dual_number<T>{1, 0}, division_tol));
    }
  }
}

TEMPLATE_TEST_CASE("dual_number comparison", "[dual_number]", float, double) {
  using T = TestType;
  const dual_number<T> a{1, 2}, b{1, 3}, c{2, -5};
  CHECK(a == a);
  CHECK(a != b);
  CHECK(a < b);
  CHECK(b < c);
  CHECK(a <= a);
  CHECK(c > a);
  CHECK(c >= b);
  CHECK_FALSE(b < a);
}

TEMPLATE_TEST_CASE("dual_number functions equal value + derivative ε", "[dual_number]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(102);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const T b = rng.uniform(-2, 2);
    const dual_number<T> any{rng.uniform(-3, 3), b};
    const dual_number<T> positive{rng.uniform(T(0.05), 4), b};
    const dual_number<T> inside_unit{rng.uniform(T(-0.95), T(0.95)), b};
    check_against_finite_difference(dualq::sin(any), any, [](long double a) { return std::sin(a); });
    check_against_finite_difference(dualq::cos(any), any, [](long double a) { return std::cos(a); });
    check_against_finite_difference(dualq::exp(any), any, [](long double a) { return std::exp(a); });
    check_against_finite_difference(dualq::tan(inside_unit), inside_unit, [](long double a) { return std::tan(a); });
    check_against_finite_difference(dualq::sqrt(positive), positive, [](long double a) { return std::sqrt(a); });
    check_against_finite_difference(dualq::log(positive), positive, [](long double a) { return std::log(a); });
    check_against_finite_difference(dualq::acos(inside_unit), inside_unit, [](long double a) { return std::acos(a); });
    const T r = rng.uniform(-2, 2);
    check_against_finite_difference(dualq::pow(positive, r), positive, [r](long double a) { return std::pow(a, static_cast<long double>(r)); });
    // atan2 in two variables: d/dε atan2(y0 + y1ε, x0 + x1ε) by finite differences along (x1, y1).
    const dual_number<T> y{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const dual_number<T> x{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    if (x.real * x.real + y.real * y.real > T(0.01)) {
      const auto along = [&](long double s) { return std::atan2(y.real + s * y.dual, x.real + s * x.dual); };
      const dual_number<T> result = dualq::atan2(y, x);
      CHECK(close<T>(result.real, static_cast<T>(along(0)), derivative_tolerance<T>(4)));
      CHECK(close<T>(result.dual, static_cast<T>(central_difference(along, 0)), derivative_tolerance<T>(400)));
    }
  }
}

TEMPLATE_TEST_CASE("dual_number identities hold as dual numbers", "[dual_number]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(103);
  const T tol = 64 * epsilon<T>;  // a handful of roundings on values of size ≤ 50
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_number<T> x{rng.uniform(-3, 3), rng.uniform(-2, 2)};
    const dual_number<T> positive{rng.uniform(T(0.1), 4), rng.uniform(-2, 2)};
    const dual_number<T> one{1, 0};
    const dual_number<T> s = dualq::sin(x), c = dualq::cos(x);
    CHECK(close(s * s + c * c, one, tol));
    CHECK(close(dualq::exp(dualq::log(positive)), positive, 4 * tol));
    CHECK(close(dualq::log(dualq::exp(x)), x, 4 * tol));
    const dual_number<T> root = dualq::sqrt(positive);
    CHECK(close(root * root, positive, 4 * tol));
    CHECK(close(dualq::pow(positive, T(2)), positive * positive, 4 * tol));
    CHECK(close(dualq::pow(x, T(3)), x * x * x, 16 * tol));  // integer power of a negative base is defined
    CHECK(close(dualq::pow(positive, dual_number<T>{T(0.5), T(0)}), root, 4 * tol));
    // atan2(sin θ̂, cos θ̂) = θ̂ on (−π, π).
    CHECK(close(dualq::atan2(s, c), x, 4 * tol));
    // acos(cos θ̂) = θ̂ on (0, π), kept 0.1 away from the ends where acos′ blows up (×10 error).
    const dual_number<T> angle{rng.uniform(T(0.1), T(3)), x.dual};
    CHECK(close(dualq::acos(dualq::cos(angle)), angle, 16 * tol));
  }
}

TEMPLATE_TEST_CASE("dual_number domains: try_ twins empty outside, fast paths assert", "[dual_number][degenerate]", float, double) {
  using T = TestType;
  const dual_number<T> zero{0, 1}, negative{-1, 1}, one{1, 1}, minus_one{-1, 0};
  CHECK_FALSE(try_inverse(zero).has_value());
  CHECK_FALSE(try_sqrt(zero).has_value());  // √ is not differentiable at 0
  CHECK_FALSE(try_sqrt(negative).has_value());
  CHECK(try_sqrt(dual_number<T>{std::numeric_limits<T>::denorm_min(), 0}).has_value());
  CHECK_FALSE(try_log(zero).has_value());
  CHECK_FALSE(try_log(negative).has_value());
  CHECK_FALSE(try_acos(one).has_value());  // |a| = 1: derivative infinite
  CHECK_FALSE(try_acos(minus_one).has_value());
  CHECK(try_acos(dual_number<T>{T(1) - epsilon<T>, 1}).has_value());
  CHECK_FALSE(try_atan2(dual_number<T>{0, 1}, dual_number<T>{0, 2}).has_value());
  CHECK_FALSE(try_pow(negative, T(0.5)).has_value());
  CHECK(try_pow(negative, T(2)).has_value());
  CHECK_FALSE(try_pow(zero, T(0.5)).has_value());
  CHECK(try_pow(zero, T(0)).has_value());
  CHECK_FALSE(try_pow(negative, dual_number<T>{2, 0}).has_value());  // x^y = exp(y log x) needs x > 0
  CHECK(try_tan(dual_number<T>{T(1.5), 1}).has_value());

  dualq::test::assertion_probe probe;
  const dual_number<T> fallback_inverse = inverse(zero);
  const dual_number<T> fallback_sqrt = dualq::sqrt(negative);
  const dual_number<T> fallback_log = dualq::log(zero);
  const dual_number<T> fallback_acos = dualq::acos(dual_number<T>{2, 1});
  const dual_number<T> fallback_atan2 = dualq::atan2(dual_number<T>{0, 1}, dual_number<T>{0, 1});
  const dual_number<T> fallback_pow = dualq::pow(negative, T(0.5));
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(6));
  // The documented fallbacks are finite: no silent NaN.
  for (const auto& v : {fallback_inverse, fallback_sqrt, fallback_log, fallback_acos, fallback_atan2, fallback_pow}) {
    CHECK(std::isfinite(v.real));
    CHECK(std::isfinite(v.dual));
  }
}

TEST_CASE("dual_number arithmetic is constexpr", "[dual_number][constexpr]") {
  constexpr dual_number<double> a{2, 3}, b{5, 7};
  constexpr dual_number<double> product = a * b;
  static_assert(product.real == 10 && product.dual == 29, "(2 + 3ε)(5 + 7ε) = 10 + 29ε");
  static_assert(conjugate(a).dual == -3, "conjugate");
  static_assert(inverse(dual_number<double>{2, 4}).dual == -1, "1/(2 + 4ε) = 1/2 − ε");
  static_assert((a / b).real == 0.4, "division");
  static_assert(std::is_trivially_copyable<dual_number<float>>::value, "trivially copyable");
  CHECK(product.real == 10);
}

TEMPLATE_TEST_CASE("acos fallback below -1 clamps to the finite value pi + 0 eps",
                   "[dual_number][error]", float, double) {
  // acos's precondition is |a| < 1; outside it acos clamps a to [−1, 1] and returns a zero dual
  // part: acos({−2, 1}) = {π, 0} and acos({2, 1}) = {0, 0}, finite, never NaN.
  using T = TestType;
  dualq::test::assertion_probe probe;
  const dual_number<T> below = acos(dual_number<T>{T(-2), T(1)});
  const dual_number<T> above = acos(dual_number<T>{T(2), T(1)});
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
  CHECK(below.real == std::acos(T(-1)));
  CHECK(below.dual == T(0));
  CHECK(above.real == T(0));
  CHECK(above.dual == T(0));
  CHECK_FALSE(try_acos(dual_number<T>{T(-2), T(1)}).has_value());
}
