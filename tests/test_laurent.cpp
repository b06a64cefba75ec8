// tests/test_laurent.cpp — truncated Laurent polynomials in ε (dualq/clifford/laurent.hpp).
//
// Independent references: an untruncated polynomial product written here on std::map with
// long double coefficients (then truncated by hand), evaluation of polynomials at a finite
// ε, and hand-computed series (1/(1 + d²ε) = 1 − d²ε + d⁴ε² − …).
#include <catch2/catch.hpp>

#include <type_traits>

#include <cmath>
#include <map>

#include <dualq/clifford/laurent.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using dualq::epsilon;
using dualq::clifford::laurent;
using dualq::test::assertion_probe;
using dualq::test::random_cases;
using dualq::test::random_source;

namespace {

using reference_series = std::map<int, long double>;

template <class L>
L random_laurent(random_source<typename L::value_type>& rng) {
  L x;
  for (int k = L::lowest; k <= L::highest; ++k) x.set_coefficient(k, rng.uniform(-2, 2));
  return x;
}

template <class L>
reference_series to_reference(const L& x) {
  reference_series r;
  for (int k = L::lowest; k <= L::highest; ++k) r[k] = x.coefficient(k);
  return r;
}

// The untruncated product Σ_k Σ_{i+j=k} a_i b_j ε^k.
reference_series reference_product(const reference_series& a, const reference_series& b) {
  reference_series r;
  for (const auto& [i, ai] : a)
    for (const auto& [j, bj] : b) r[i + j] += ai * bj;
  return r;
}

template <class L>
bool close_to_reference(const L& x, const reference_series& r, typename L::value_type tol) {
  for (int k = L::lowest; k <= L::highest; ++k) {
    const auto it = r.find(k);
    const long double expected = it == r.end() ? 0.0L : it->second;
    if (std::fabs(static_cast<long double>(x.coefficient(k)) - expected) > tol) return false;
  }
  return true;
}

template <class L>
bool close(const L& a, const L& b, typename L::value_type tol) {
  for (int k = L::lowest; k <= L::highest; ++k)
    if (std::fabs(a.coefficient(k) - b.coefficient(k)) > tol) return false;
  return a.lost_terms_below_window() == b.lost_terms_below_window();
}

// Evaluates Σ c_k ε^k at a finite value of ε.
template <class L>
long double evaluate(const L& x, long double eps) {
  long double s = 0;
  for (int k = L::lowest; k <= L::highest; ++k) s += x.coefficient(k) * std::pow(eps, k);
  return s;
}

}  // namespace

// ---- compile-time: constexpr ring arithmetic -----------------------------------------------
namespace constexpr_checks {
using L = laurent<double, -1, 1>;
constexpr L e = L::epsilon();
constexpr L inv_e = L::inverse_epsilon();
static_assert((e * inv_e) == L(1.0), "ε · ε⁻¹ = 1");
static_assert((e * e).is_zero(), "ε² is truncated in the window [−1, 1]");
static_assert((L(2.0) + e).standard_part() == 2.0, "st(2 + ε) = 2");
static_assert(!(inv_e + L(3.0)).try_standard_part().has_value(), "1/ε + 3 is infinite");
static_assert(!try_multiply(inv_e, inv_e).has_value(), "1/ε² falls below the window");
static_assert(dualq::clifford::window_cast<-3, 3>(inv_e).coefficient(-1) == 1.0, "window conversion");
static_assert(try_inverse(L(2.0) + e)->coefficient(1) == -0.25, "1/(2 + ε) = 1/2 − ε/4");
static_assert(std::is_trivially_copyable<L>::value, "laurent is trivially copyable");
}  // namespace constexpr_checks

TEMPLATE_TEST_CASE("laurent: construction, coefficients and monomials", "[laurent]", float, double) {
  using T = TestType;
  using L = laurent<T, -2, 3>;
  STATIC_REQUIRE(L::size == 6);
  const L zero;
  for (int k = -4; k <= 5; ++k) CHECK(zero.coefficient(k) == T(0));
  CHECK(zero.is_zero());
  const L three(T(3));
  CHECK(three.coefficient(0) == T(3));
  CHECK(three.standard_part() == T(3));
  const L m = L::monomial(T(5), 2);
  CHECK(m.coefficient(2) == T(5));
  CHECK(m.order() == 2);
  CHECK(L::monomial(T(5), 4).is_zero());  // above Hi: truncated, exactly as a product would be
  CHECK(zero.order() == 4);               // Hi + 1 for zero
  CHECK(L::inverse_epsilon().order() == -1);
  CHECK(L::epsilon().coefficient(1) == T(1));
}

TEMPLATE_TEST_CASE("laurent: the product agrees with an untruncated reference, truncated above Hi",
                   "[laurent]", float, double) {
  using T = TestType;
  random_source<T> rng(20261213);
  // Window [0, 3]: no term can fall below the window, so every product is defined.
  using L = laurent<T, 0, 3>;
  const T tol = 32 * epsilon<T>;  // each coefficient: ≤ 4 products of values ≤ 2 summed
  for (int n = 0; n < random_cases; ++n) {
    const L a = random_laurent<L>(rng), b = random_laurent<L>(rng);
    const L p = a * b;
    INFO("case " << n);
    CHECK(close_to_reference(p, reference_product(to_reference(a), to_reference(b)), tol));
    CHECK(!p.lost_terms_below_window());
  }
  // Window [−1, 1] with finite operands (no ε⁻¹ in one factor): the product stays in the window.
  using M = laurent<T, -1, 1>;
  for (int n = 0; n < random_cases; ++n) {
    M a = random_laurent<M>(rng), b = random_laurent<M>(rng);
    b.set_coefficient(-1, T(0));
    const M p = a * b;
    CHECK(close_to_reference(p, reference_product(to_reference(a), to_reference(b)), tol));
  }
}

TEMPLATE_TEST_CASE("laurent: commutative ring laws on random cases", "[laurent]", float, double) {
  using T = TestType;
  random_source<T> rng(7001);
  using L = laurent<T, 0, 2>;
  const T tol = 128 * epsilon<T>;  // two rounds of ≤ 3-term sums of products of values ≤ 2
  for (int n = 0; n < random_cases; ++n) {
    const L a = random_laurent<L>(rng), b = random_laurent<L>(rng), c = random_laurent<L>(rng);
    CHECK(close(a * b, b * a, tol));
    CHECK(close((a * b) * c, a * (b * c), T(4) * tol));  // values up to ~24: scale the tolerance
    CHECK(close(a * (b + c), a * b + a * c, T(2) * tol));
    CHECK(close(a * L(T(1)), a, T(0)));
    CHECK(close(a - a, L(), T(0)));
    CHECK(close(T(2) * a, a + a, T(0)));
    CHECK(close(a / T(2) * T(2), a, tol));
  }
}

TEMPLATE_TEST_CASE("laurent: evaluation at a finite ε is a homomorphism modulo ε^(Hi+1)",
                   "[laurent]", float, double) {
  using T = TestType;
  random_source<T> rng(99);
  // In window [−1, 1] with one finite factor: p(ε) = a(ε) b(ε) − (terms ε², discarded)
  // so |eval(a·b) − eval(a)eval(b)| = O(ε²): check the ratio at two values of ε.
  using L = laurent<T, -1, 1>;
  for (int n = 0; n < random_cases; ++n) {
    L a = random_laurent<L>(rng), b = random_laurent<L>(rng);
    b.set_coefficient(-1, T(0));
    const L p = a * b;
    const long double e1 = 1e-2L, e2 = 1e-3L;
    const long double d1 = std::fabs(evaluate(p, e1) - evaluate(a, e1) * evaluate(b, e1));
    const long double d2 = std::fabs(evaluate(p, e2) - evaluate(a, e2) * evaluate(b, e2));
    // The dropped part is a1 b1 ε² (≤ 4ε²): 4e-4 and 4e-6, up to the float rounding of
    // the 1/ε term (≤ 2/ε · 2⁻²³ ≈ 2.4e-5 at ε = 1e-2 and 2.4e-4 at ε = 1e-3 in float).
    const long double rounding = std::is_same<T, float>::value ? 5e-4L : 1e-12L;
    CHECK(d1 <= 4e-4L + rounding);
    CHECK(d2 <= 4e-6L + rounding);
  }
}

TEMPLATE_TEST_CASE("laurent: products below the window are reported, not dropped", "[laurent]",
                   float, double) {
  using T = TestType;
  using L = laurent<T, -1, 1>;
  const L inv_e = L::inverse_epsilon();
  const L finite = L(T(2)) + L::epsilon();
  // The checked twin.
  CHECK(!try_multiply(inv_e, inv_e).has_value());           // ε⁻²
  CHECK(!try_multiply(inv_e, inv_e + finite).has_value());  // ε⁻² + …
  REQUIRE(try_multiply(inv_e, finite).has_value());
  CHECK(try_multiply(inv_e, finite)->coefficient(-1) == T(2));
  CHECK(try_multiply(inv_e, finite)->coefficient(0) == T(1));
  // Whether a product leaves the window depends on the values, not the types: ord(a·b) =
  // ord(a) + ord(b) (the lowest terms multiply), so 0 · (1/ε) is fine.
  CHECK(try_multiply(inv_e - inv_e, inv_e).has_value());
  // The fast product asserts and flags.
  {
    assertion_probe probe;
    const L p = inv_e * inv_e;
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(p.lost_terms_below_window());
    CHECK(!p.try_standard_part().has_value());
    CHECK(!p.is_finite());
    // Sticky: propagates through sums and products without a second assertion.
    const L q = (p + finite) * finite;
    CHECK(q.lost_terms_below_window());
    CHECK(!try_multiply(p, finite).has_value());
    CHECK(probe.failures() == assertion_probe::expected(1));
  }
  {
    assertion_probe probe;
    L x;
    x.set_coefficient(-2, T(1));
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(x.lost_terms_below_window());
    const L y = L::monomial(T(0), -5);  // a zero coefficient below the window is not a loss
    CHECK(!y.lost_terms_below_window());
    CHECK(probe.failures() == assertion_probe::expected(1));
  }
}

TEMPLATE_TEST_CASE("laurent: standard part drops infinitesimals and reports infinite parts",
                   "[laurent]", float, double) {
  using T = TestType;
  using L = laurent<T, -1, 1>;
  const L x = L(T(3)) + T(5) * L::epsilon();
  CHECK(x.standard_part() == T(3));
  CHECK(standard_part(x) == T(3));
  CHECK(*try_standard_part(x) == T(3));
  CHECK(x.is_finite());
  const L inf = L(T(3)) + T(1e-3) * L::inverse_epsilon();
  CHECK(!try_standard_part(inf).has_value());
  CHECK(*try_standard_part(inf, T(1e-2)) == T(3));  // below the tolerance: treated as zero
  CHECK(inf.infinite_part().coefficient(-1) == T(1e-3));
  CHECK(inf.infinite_part().coefficient(0) == T(0));
  CHECK(x.infinitesimal_part().coefficient(1) == T(5));
  CHECK(x.infinitesimal_part().coefficient(0) == T(0));
  {
    assertion_probe probe;
    const T s = inf.standard_part();  // fallback: c_0 anyway
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(s == T(3));
  }
  // A NaN infinite coefficient is infinite, not silently finite.
  L nan_inf;
  nan_inf.set_coefficient(-1, std::numeric_limits<T>::quiet_NaN());
  CHECK(!try_standard_part(nan_inf).has_value());
}

TEMPLATE_TEST_CASE("laurent: conversion between windows", "[laurent]", float, double) {
  using T = TestType;
  using dualq::clifford::try_window_cast;
  using dualq::clifford::window_cast;
  random_source<T> rng(31337);
  using Narrow = laurent<T, -1, 1>;
  using Wide = laurent<T, -3, 3>;
  for (int n = 0; n < random_cases; ++n) {
    const Narrow a = random_laurent<Narrow>(rng);
    const Wide w = window_cast<-3, 3>(a);  // widening is exact
    for (int k = -3; k <= 3; ++k) CHECK(w.coefficient(k) == a.coefficient(k));
    CHECK(window_cast<-1, 1>(w) == a);  // and back
  }
  Wide w = Wide::monomial(T(7), 3) + Wide(T(1));
  CHECK(window_cast<-1, 1>(w) == Narrow(T(1)));  // ε³ truncated (above the new Hi)
  w.set_coefficient(-2, T(4));
  CHECK(!try_window_cast<-1, 1>(w).has_value());  // ε⁻² cannot be held
  CHECK(try_window_cast<-2, 0>(w).has_value());
  {
    assertion_probe probe;
    const Narrow n = window_cast<-1, 1>(w);
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(n.lost_terms_below_window());
    CHECK(n.coefficient(0) == T(1));
  }
}

TEMPLATE_TEST_CASE("laurent: truncated inverse", "[laurent]", float, double) {
  using T = TestType;
  random_source<T> rng(4242);
  using L = laurent<T, -2, 2>;
  // 1/(1 + d²ε) = 1 − d²ε + d⁴ε² (the reflection versor's V⁻¹ = V/(1 + εd²)).
  const T d = T(1.5);
  const auto inv = try_inverse(L(T(1)) + d * d * L::epsilon());
  REQUIRE(inv.has_value());
  CHECK(inv->coefficient(0) == T(1));
  CHECK(dualq::test::close(inv->coefficient(1), -d * d, 4 * epsilon<T>));          // one rounding
  CHECK(dualq::test::close(inv->coefficient(2), d * d * d * d, 16 * epsilon<T>));  // ~3 roundings of 5
  // x · x⁻¹ = 1 exactly in the window, for x of order 0 and of order −1 (infinite).
  const T tol = 1024 * epsilon<T>;  // recurrences of ≤ 5 terms with a0 ∈ [0.5, 2]
  for (int n = 0; n < random_cases; ++n) {
    L x = random_laurent<L>(rng);
    const T a0 = rng.uniform(T(0.5), T(2));
    x.set_coefficient(-2, T(0));
    const bool infinite = (n % 2) == 1;
    if (infinite) {
      x.set_coefficient(-1, a0);
    } else {
      x.set_coefficient(-1, T(0));
      x.set_coefficient(0, a0);
    }
    const auto y = try_inverse(x);
    REQUIRE(y.has_value());
    const auto one = try_multiply(x, *y);
    REQUIRE(one.has_value());
    // x⁻¹ is exact up to ε^Hi, but the true inverse has terms beyond the window too; for an
    // infinite x (order v = −1) the missing ε^(Hi+1) term of x⁻¹ times x's ε⁻¹ term lands
    // on ε^Hi, so x·x⁻¹ = 1 holds up to ε^(Hi + v) = ε¹, and up to ε^Hi for order 0.
    const int exact_up_to = infinite ? 2 - 1 : 2;
    for (int k = -2; k <= exact_up_to; ++k)
      CHECK(std::fabs(one->coefficient(k) - (k == 0 ? T(1) : T(0))) <= tol);
  }
  // No determined inverse: zero, infinitesimal, lost terms.
  CHECK(!try_inverse(L()).has_value());
  CHECK(!try_inverse(L::epsilon()).has_value());
  {
    assertion_probe probe;
    const L z = inverse(L::epsilon());
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(z.is_zero());
  }
}

TEST_CASE("laurent is also reachable as dualq::laurent", "[laurent][names]") {
  static_assert(std::is_same<dualq::laurent<double, -1, 1>, dualq::clifford::laurent<double, -1, 1>>::value,
                "one type, two spellings");
  const dualq::laurent<double, -1, 1> x = dualq::laurent<double, -1, 1>::epsilon();
  CHECK(x.coefficient(1) == 1.0);
  CHECK(x.coefficient(0) == 0.0);
}
