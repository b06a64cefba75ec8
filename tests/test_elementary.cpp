// tests/test_elementary.cpp — the sin/cos and atan2 kernels of elementary.hpp against long
// double (glibc's sinl/cosl/atan2l, 64-bit significands: their own error is 2¹¹ (double) or
// 2⁴⁰ (float) times smaller than one ulp of T, so it does not blur the figures).
//
// The error of a result is |kernel − reference| in ulp of T at the reference (the spacing of
// T there; denorm_min below the normal range). Inputs: millions of fixed-seed values (uniform
// in the reduction range and beyond it, log-uniform magnitudes from subnormal to huge, values
// next to the multiples of π/2, random bit patterns for atan2, ratios around tan(π/8) and 1)
// and the edges (±0, subnormals, the reduction limit, ±∞, NaN). The bounds asserted are the
// ones documented in docs/elementary.md and elementary.hpp; they are the measured maxima
// rounded up (float sin/cos: an exhaustive scan of every float in [0, 600] gave 2.45 ulp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>

#include <dualq/elementary.hpp>

#include "support/random.hpp"

#if !defined(__GNUC__) && !defined(__clang__)
#error "test_elementary needs the GCC/Clang vector extension for the vector path"
#endif

namespace {

using dualq::detail::kernel_atan2;
using dualq::detail::kernel_atan2_first_quadrant;
using dualq::detail::kernel_sincos;

#ifdef NDEBUG
constexpr int samples = 2000000;  // per function and type (sinl/cosl/atan2l dominate the time)
#else
constexpr int samples = 1000000;  // Debug and sanitizer builds: the same mix, fewer draws
#endif
template <class T> constexpr const char* type_name = "float";
template <> constexpr const char* type_name<double> = "double";

template <class T>
long double ulp_at(long double reference) {
  const long double a = std::fabs(reference);
  if (a < static_cast<long double>(std::numeric_limits<T>::min())) return std::numeric_limits<T>::denorm_min();
  return std::ldexp(1.0L, std::ilogb(a) - std::numeric_limits<T>::digits + 1);
}
/// The error of `got` in ulp of T; NaN and ∞ must match exactly (else an infinite error).
template <class T>
double ulp_error(T got, long double reference) {
  if (std::isnan(reference)) return std::isnan(got) ? 0.0 : HUGE_VAL;
  if (std::isinf(reference)) return static_cast<long double>(got) == reference ? 0.0 : HUGE_VAL;
  if (!std::isfinite(got)) return HUGE_VAL;
  return static_cast<double>(std::fabs(static_cast<long double>(got) - reference) / ulp_at<T>(reference));
}

template <class T> struct bounds;
// Measured maxima rounded up; see docs/elementary.md.
template <> struct bounds<float> { static constexpr double sincos = 2.5, atan2 = 2.0; };
template <> struct bounds<double> { static constexpr double sincos = 2.0, atan2 = 2.0; };

template <class T>
T from_bits(std::uint64_t bits) {
  if constexpr (sizeof(T) == 4) {
    const auto b = static_cast<std::uint32_t>(bits);
    T x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  } else {
    T x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
}

/// The i-th sincos input: a fixed-seed mix of the input families (see the file comment).
template <class T>
T sincos_input(dualq::test::random_source<T>& rng, int i) {
  const T limit = dualq::detail::elementary_constants<T>::reduction_limit;
  const T half_pi = dualq::test::pi<T> / T(2);
  switch (i % 5) {
    case 0: return rng.uniform(-limit, limit);
    case 1: return rng.uniform(T(-8), T(8));
    case 2: {  // log-uniform magnitude 2^-140 .. 2^12, either sign (float: subnormals included)
      const T magnitude = std::ldexp(T(1) + rng.unit_interval(), static_cast<int>(rng.uniform(T(-140), T(12))));
      return rng.unit_interval() < T(0.5) ? -magnitude : magnitude;
    }
    case 3: {  // next to a multiple of π/2, a few ulp away
      T x = std::round(rng.uniform(-limit, limit) / half_pi) * half_pi;
      const int steps = static_cast<int>(rng.uniform(T(-8), T(8)));
      for (int s = 0; s < (steps < 0 ? -steps : steps); ++s) x = std::nextafter(x, steps < 0 ? -limit : limit);
      return x;
    }
    default: return rng.uniform(T(-4) * limit, T(4) * limit);  // beyond the limit: std::sin/cos
  }
}

template <class T>
T atan2_component(dualq::test::random_source<T>& rng) {
  const T magnitude = std::ldexp(T(1) + rng.unit_interval(), static_cast<int>(rng.uniform(T(-150), T(128))));
  return rng.unit_interval() < T(0.5) ? -magnitude : magnitude;
}

/// The i-th atan2 input pair.
template <class T>
void atan2_input(dualq::test::random_source<T>& rng, std::mt19937_64& bits, int i, T& y, T& x) {
  switch (i % 4) {
    case 0:
      y = rng.uniform(T(-1), T(1));
      x = rng.uniform(T(-1), T(1));
      return;
    case 1:
      y = atan2_component(rng);
      x = atan2_component(rng);
      return;
    case 2: {  // |y/x| around tan(π/8) (the reduction switch) and 1 (the octant swap)
      x = atan2_component(rng);
      const T ratio = rng.unit_interval() < T(0.5) ? T(0.41421356237309504880L) : T(1);
      y = x * ratio * (T(1) + rng.uniform(T(-1e-3), T(1e-3)));
      if (rng.unit_interval() < T(0.5)) y = -y;
      return;
    }
    default:
      y = from_bits<T>(bits());
      x = from_bits<T>(bits());
      return;  // any bit pattern
  }
}

template <class T>
void check_sincos_edges() {
  const T limit = dualq::detail::elementary_constants<T>::reduction_limit;
  const T inf = std::numeric_limits<T>::infinity();
  const T edges[] = {T(0), -T(0), std::numeric_limits<T>::denorm_min(), -std::numeric_limits<T>::denorm_min(),
                     std::numeric_limits<T>::min(), T(1e-20), dualq::test::pi<T> / T(4), dualq::test::pi<T> / T(2),
                     dualq::test::pi<T>, limit, -limit, std::nextafter(limit, inf), std::numeric_limits<T>::max(),
                     -std::numeric_limits<T>::max(), inf, -inf, std::numeric_limits<T>::quiet_NaN()};
  for (const T x : edges) {
    const auto sc = kernel_sincos(x);
    INFO("x = " << x);
    CHECK(ulp_error(sc.sin, std::sin(static_cast<long double>(x))) <= bounds<T>::sincos);
    CHECK(ulp_error(sc.cos, std::cos(static_cast<long double>(x))) <= bounds<T>::sincos);
  }
  // Signed zeros and the first subnormal are exact.
  CHECK(std::signbit(kernel_sincos(-T(0)).sin));
  CHECK_FALSE(std::signbit(kernel_sincos(T(0)).sin));
  CHECK(kernel_sincos(T(0)).cos == T(1));
  CHECK(kernel_sincos(std::numeric_limits<T>::denorm_min()).sin == std::numeric_limits<T>::denorm_min());
}

template <class T>
void check_atan2_edges() {
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T values[] = {T(0), -T(0), std::numeric_limits<T>::denorm_min(), -std::numeric_limits<T>::denorm_min(),
                      T(1), T(-1), std::numeric_limits<T>::max(), -std::numeric_limits<T>::max(), inf, -inf, nan};
  // Every pair of special values: the same result as std::atan2, sign of zero included.
  for (const T y : values)
    for (const T x : values) {
      const T got = kernel_atan2(y, x), expected = std::atan2(y, x);
      INFO("atan2(" << y << ", " << x << ") = " << got << ", std::atan2 gives " << expected);
      CHECK(ulp_error(got, std::atan2(static_cast<long double>(y), static_cast<long double>(x))) <= bounds<T>::atan2);
      if (expected == T(0)) CHECK(std::signbit(got) == std::signbit(expected));
    }
}

template <class T>
double max_sincos_error(int count) {
  dualq::test::random_source<T> rng(1701);
  double worst = 0;
  for (int i = 0; i < count; ++i) {
    const T x = sincos_input(rng, i);
    const auto sc = kernel_sincos(x);
    const double e = std::fmax(ulp_error(sc.sin, std::sin(static_cast<long double>(x))),
                               ulp_error(sc.cos, std::cos(static_cast<long double>(x))));
    if (e > worst) {
      worst = e;
      UNSCOPED_INFO("sincos error " << e << " ulp at x = " << x << " (input " << i << ")");
    }
  }
  return worst;
}

template <class T>
double max_atan2_error(int count) {
  dualq::test::random_source<T> rng(1702);
  std::mt19937_64 bits(1703);
  double worst = 0;
  for (int i = 0; i < count; ++i) {
    T y, x;
    atan2_input(rng, bits, i, y, x);
    const double e = ulp_error(kernel_atan2(y, x), std::atan2(static_cast<long double>(y), static_cast<long double>(x)));
    if (e > worst) {
      worst = e;
      UNSCOPED_INFO("atan2 error " << e << " ulp at y = " << y << ", x = " << x << " (input " << i << ")");
    }
  }
  return worst;
}

/// The i-th input pair of the first-quadrant atan2 (y, x ≥ 0, max(x, y) in its domain): the
/// parts of a unit quaternion (cos φ, sin φ) as ScLERP passes them, uniform pairs in [0, 1]²,
/// log-uniform magnitudes (one part down to 2⁻¹⁵⁰, the other in the domain), ratios around
/// tan(π/8) and 1 (the reduction switch and the octant swap).
template <class T>
void first_quadrant_input(dualq::test::random_source<T>& rng, int i, T& y, T& x) {
  constexpr int low = std::numeric_limits<T>::min_exponent + std::numeric_limits<T>::digits;  // 2^digits · min
  constexpr int high = std::numeric_limits<T>::max_exponent - 3;                              // ≤ max/4
  switch (i % 4) {
    case 0: {
      const T phi = rng.uniform(T(0), dualq::test::pi<T> / T(2));
      x = std::cos(phi);
      y = std::sin(phi);
      return;
    }
    case 1:
      y = rng.unit_interval();
      x = T(0.5) + T(0.5) * rng.unit_interval();
      break;
    case 2: {
      x = std::ldexp(T(1) + rng.unit_interval(), static_cast<int>(rng.uniform(T(low), T(high))));
      y = std::ldexp(T(1) + rng.unit_interval(), static_cast<int>(rng.uniform(T(-150), T(0)))) * x;
      break;
    }
    default: {
      x = std::ldexp(T(1) + rng.unit_interval(), static_cast<int>(rng.uniform(T(low), T(high))));
      const T ratio = rng.unit_interval() < T(0.5) ? T(0.41421356237309504880L) : T(1);
      y = x * ratio * (T(1) + rng.uniform(T(-1e-3), T(1e-3)));
      break;
    }
  }
  if (rng.unit_interval() < T(0.5)) std::swap(x, y);
}

/// The first-quadrant atan2 against long double, and bit for bit against kernel_atan2.
template <class T>
double max_first_quadrant_error(int count, int& differing) {
  dualq::test::random_source<T> rng(1707);
  double worst = 0;
  differing = 0;
  for (int i = 0; i < count; ++i) {
    T y, x;
    first_quadrant_input(rng, i, y, x);
    const T got = kernel_atan2_first_quadrant(y, x);
    if (got != kernel_atan2(y, x)) ++differing;
    const double e = ulp_error(got, std::atan2(static_cast<long double>(y), static_cast<long double>(x)));
    if (e > worst) {
      worst = e;
      UNSCOPED_INFO("first-quadrant atan2 error " << e << " ulp at y = " << y << ", x = " << x << " (input " << i << ")");
    }
  }
  // The edges of the domain: zeros (either sign bit), equal parts, the smallest and the
  // largest admissible max(x, y), a subnormal beside 1.
  const T small = std::ldexp(T(1), std::numeric_limits<T>::min_exponent + std::numeric_limits<T>::digits);
  const T large = std::numeric_limits<T>::max() / T(4);
  const T edges[][2] = {{T(0), T(1)}, {T(1), T(0)}, {-T(0), T(1)}, {T(1), -T(0)}, {T(1), T(1)}, {T(0), small}, {small, T(0)}, {small, small}, {large, large}, {large, T(1)}, {T(1), large}, {std::numeric_limits<T>::denorm_min(), T(1)}, {T(1), std::numeric_limits<T>::denorm_min()}};
  for (const auto& e : edges) {
    const T got = kernel_atan2_first_quadrant(e[0], e[1]);
    INFO("atan2_first_quadrant(" << e[0] << ", " << e[1] << ") = " << got);
    const long double reference = std::atan2(std::fabs(static_cast<long double>(e[0])), std::fabs(static_cast<long double>(e[1])));
    CHECK(ulp_error(got, reference) <= bounds<T>::atan2);
    worst = std::fmax(worst, ulp_error(got, reference));
  }
  return worst;
}

/// sincos_in_octant (the polynomials without the reduction) on [−π/4, π/4] against long double.
template <class T>
double max_octant_sincos_error(int count) {
  dualq::test::random_source<T> rng(1708);
  const T quarter = dualq::test::pi<T> / T(4);
  double worst = 0;
  for (int i = 0; i < count + 7; ++i) {
    T x;
    if (i >= count) {  // edges: ±0, the smallest subnormal, ±π/4 (rounded), just below π/4
      const T edges[7] = {T(0), -T(0), std::numeric_limits<T>::denorm_min(), quarter, -quarter,
                          std::nextafter(quarter, T(0)), std::numeric_limits<T>::min()};
      x = edges[i - count];
    } else if (i % 2 == 0) {
      x = rng.uniform(-quarter, quarter);
    } else {  // log-uniform magnitudes 2⁻⁴⁰ .. 1/2
      x = std::ldexp(T(1) + rng.unit_interval(), static_cast<int>(rng.uniform(T(-40), T(-2))));
      if (rng.unit_interval() < T(0.5)) x = -x;
    }
    const auto sc = dualq::detail::sincos_reduced(x);
    const double e = std::fmax(ulp_error(sc.sin, std::sin(static_cast<long double>(x))),
                               ulp_error(sc.cos, std::cos(static_cast<long double>(x))));
    if (e > worst) {
      worst = e;
      UNSCOPED_INFO("octant sincos error " << e << " ulp at x = " << x << " (input " << i << ")");
    }
  }
  return worst;
}

// The vector path as batch.hpp uses it: one native register (passing a wider vector by value
// would change the ABI).
#if defined(__AVX512F__)
constexpr int vector_bytes = 64;
#elif defined(__AVX__)
constexpr int vector_bytes = 32;
#else
constexpr int vector_bytes = 16;
#endif

/// The vector path (one GCC/Clang vector of one register): the same inputs, lane by lane.
template <class T>
void check_vector_path(int count) {
  typedef T vector_type __attribute__((vector_size(vector_bytes)));
  constexpr int lanes = vector_bytes / sizeof(T);
  dualq::test::random_source<T> rng(1704);
  std::mt19937_64 bits(1705);
  double worst_sincos = 0, worst_atan2 = 0;
  for (int i = 0; i < count; i += lanes) {
    vector_type x{}, y{}, w{};
    for (int l = 0; l < lanes; ++l) {
      x[l] = sincos_input(rng, i + l);
      T yy, xx;
      atan2_input(rng, bits, i + l, yy, xx);
      y[l] = yy;
      w[l] = xx;
    }
    const auto sc = kernel_sincos(x);
    const vector_type angle = kernel_atan2(y, w);
    for (int l = 0; l < lanes; ++l) {
      worst_sincos = std::fmax(worst_sincos, ulp_error<T>(sc.sin[l], std::sin(static_cast<long double>(x[l]))));
      worst_sincos = std::fmax(worst_sincos, ulp_error<T>(sc.cos[l], std::cos(static_cast<long double>(x[l]))));
      worst_atan2 = std::fmax(worst_atan2, ulp_error<T>(angle[l], std::atan2(static_cast<long double>(y[l]), static_cast<long double>(w[l]))));
    }
  }
  INFO("vector path " << type_name<T> << ": sincos " << worst_sincos << " ulp, atan2 " << worst_atan2 << " ulp");
  CHECK(worst_sincos <= bounds<T>::sincos);
  CHECK(worst_atan2 <= bounds<T>::atan2);
  // Special values lane by lane, beside ordinary lanes (the fallback must not disturb them).
  vector_type special{};
  const T inputs[4] = {std::numeric_limits<T>::infinity(), std::numeric_limits<T>::quiet_NaN(), T(1), -T(0)};
  for (int l = 0; l < lanes; ++l) special[l] = inputs[l % 4];
  const auto sc = kernel_sincos(special);
  for (int l = 0; l < lanes; ++l) {
    CHECK(std::isnan(sc.sin[l]) == (l % 4 < 2));
    if (l % 4 == 2) CHECK(ulp_error<T>(sc.sin[l], std::sin(1.0L)) <= bounds<T>::sincos);
    if (l % 4 == 3) CHECK(std::signbit(sc.sin[l]));
  }
}

}  // namespace

// Usable in constant expressions (scalar, inside the reduction range).
static_assert(kernel_sincos(0.5).sin > 0.479425538 && kernel_sincos(0.5).sin < 0.479425539, "constexpr sin");
static_assert(kernel_sincos(2.0f).cos < -0.416146 && kernel_sincos(2.0f).cos > -0.416147f, "constexpr cos");

TEMPLATE_TEST_CASE("sincos kernel ulp", "[elementary]", float, double) {
  const double worst = max_sincos_error<TestType>(samples);
  INFO("sincos " << type_name<TestType> << ": max error " << worst << " ulp over " << samples << " inputs");
  CHECK(worst <= bounds<TestType>::sincos);
  check_sincos_edges<TestType>();
}

TEMPLATE_TEST_CASE("atan2 kernel ulp", "[elementary]", float, double) {
  const double worst = max_atan2_error<TestType>(samples);
  INFO("atan2 " << type_name<TestType> << ": max error " << worst << " ulp over " << samples << " inputs");
  CHECK(worst <= bounds<TestType>::atan2);
  check_atan2_edges<TestType>();
}

TEMPLATE_TEST_CASE("first-quadrant atan2 ulp", "[elementary]", float, double) {
  int differing = 0;
  const double worst = max_first_quadrant_error<TestType>(samples, differing);
  INFO("first-quadrant atan2 " << type_name<TestType> << ": max error " << worst << " ulp over " << samples
                               << " inputs, " << differing << " differ from kernel_atan2");
  CHECK(worst <= bounds<TestType>::atan2);
  CHECK(differing == 0);
}

TEMPLATE_TEST_CASE("octant sincos ulp", "[elementary]", float, double) {
  const double worst = max_octant_sincos_error<TestType>(samples);
  INFO("octant sincos " << type_name<TestType> << ": max error " << worst << " ulp over " << samples << " inputs");
  CHECK(worst <= bounds<TestType>::sincos);
}

TEMPLATE_TEST_CASE("elementary vector path", "[elementary]", float, double) {
  check_vector_path<TestType>(samples / 4);
}

TEST_CASE("elementary switch", "[elementary]") {
  // Without DUALQ_USE_LIBM the library's sincos/atan2 are the kernels, bit for bit.
  dualq::test::random_source<double> rng(1706);
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.uniform(-10, 10), y = rng.uniform(-10, 10);
#ifdef DUALQ_USE_LIBM
    CHECK(dualq::detail::sincos(x).sin == std::sin(x));
    CHECK(dualq::detail::atan2(y, x) == std::atan2(y, x));
#else
    CHECK(dualq::detail::sincos(x).sin == kernel_sincos(x).sin);
    CHECK(dualq::detail::atan2(y, x) == kernel_atan2(y, x));
#endif
  }
}
