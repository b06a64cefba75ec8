// dualq/config.hpp — the error policy shared by every header (README "Errors", docs/architecture.md).
//
// * Fast functions state their precondition in the doc comment and check it with
//   DUALQ_ASSERT(condition, message). It is active unless NDEBUG is defined. Define
//   DUALQ_ASSERT yourself before including dualq to route it to your engine's assert.
// * The default handler prints the failed condition and calls std::abort(). Tests (and
//   engines that prefer logging) may install their own handler with
//   dualq::set_assertion_handler(); when a handler returns, the fast function still
//   returns a defined value (documented next to each function), never undefined behaviour.
// * Failures that depend on data have a checked twin try_xxx() returning std::optional.
// * No function throws; every header compiles with -fno-exceptions -fno-rtti.
//
// It also holds the one `detail` toolbox the other headers share: non_deduced_t, the
// power-of-two rescaling of norms (power_of_two_scale, is_usable_scale, scaled_norm,
// rescaled_unit), the range checks before squaring, is_finite, and the constants pi and ln2.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <type_traits>

/// Marks the out-of-line slow path of a checked function (rescaling, rare inputs): kept out of
/// the caller's fast path so that it does not cost registers or code size there.
#if defined(__GNUC__) || defined(__clang__)
#define DUALQ_SLOW_PATH [[gnu::cold, gnu::noinline]]
#else
#define DUALQ_SLOW_PATH
#endif

/// Inlines a small hot function whose size estimate (a few branches, a square root with its
/// errno path) would keep GCC from inlining it into loops (measured in bench/bench_convert).
#if defined(__GNUC__) || defined(__clang__)
#define DUALQ_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define DUALQ_ALWAYS_INLINE inline
#endif
/// Inlines every call inside a hot function that is too big to be inlined itself (ScLERP: the
/// two dual quaternion products stayed calls, measured in bench/bench_interpolate).
#if defined(__GNUC__) || defined(__clang__)
#define DUALQ_FLATTEN [[gnu::flatten]] inline
#else
#define DUALQ_FLATTEN inline
#endif
/// Both: inlined into its caller, with every call inside inlined too (scalar ScLERP: inlined
/// into an interpolation loop, independent calls overlap; measured in bench/bench_interpolate).
#if defined(__GNUC__) || defined(__clang__)
#define DUALQ_ALWAYS_INLINE_FLATTEN [[gnu::always_inline, gnu::flatten]] inline
#else
#define DUALQ_ALWAYS_INLINE_FLATTEN inline
#endif
/// Unrolls the loop that follows up to 8 times (blend's loop over its other inputs: g++ -O2
/// kept it rolled, measured in bench/bench_interpolate). GCC ≥ 8 and Clang only: other
/// compilers warn about a pragma they do not know.
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)
#define DUALQ_UNROLL_SMALL_LOOP _Pragma("GCC unroll 8")
#else
#define DUALQ_UNROLL_SMALL_LOOP
#endif

namespace dualq {

/// Signature of an assertion handler: the stringified condition, a message, file and line.
using assertion_handler = void (*)(const char* condition, const char* message,
                                   const char* file, int line);

namespace detail {
inline void default_assertion_handler(const char* condition, const char* message,
                                      const char* file, int line) {
  std::fprintf(stderr, "dualq: precondition failed: %s (%s) at %s:%d\n", condition, message,
               file, line);
  std::abort();
}
inline assertion_handler& current_assertion_handler() noexcept {
  static assertion_handler handler = &default_assertion_handler;
  return handler;
}
inline void assertion_failed(const char* condition, const char* message, const char* file,
                             int line) {
  current_assertion_handler()(condition, message, file, line);
}
}  // namespace detail

/// Installs `handler` for failed DUALQ_ASSERTs and returns the previous one.
/// Passing nullptr restores the default (print and abort).
inline assertion_handler set_assertion_handler(assertion_handler handler) noexcept {
  assertion_handler previous = detail::current_assertion_handler();
  detail::current_assertion_handler() =
      handler != nullptr ? handler : &detail::default_assertion_handler;
  return previous;
}

namespace detail {
/// T, in a position that takes no part in template argument deduction: a scalar argument
/// then converts to the element type (2 * v, pow(q, 0.5) and slerp(p, q, 1) work for float).
template <class T> struct type_identity { using type = T; };
template <class T> using non_deduced_t = typename type_identity<T>::type;

/// True when x (a sum of squares) is a normal, finite number: then √x is accurate and the
/// fast path of a norm is exact to rounding. False for 0, subnormals, ∞ and NaN, where the
/// norm is recomputed on rescaled components (see scaled_norm).
template <class T>
[[nodiscard]] constexpr bool is_normal_square(T x) noexcept {
  return x >= std::numeric_limits<T>::min() && x <= std::numeric_limits<T>::max();
}
/// √x, correctly rounded like std::sqrt, for an x the caller knows is ≥ 0 (or NaN): with GCC
/// and Clang on x86 one SQRTSS/SQRTSD by their target builtin (which <immintrin.h> wraps; no
/// header needed), without std::sqrt's test of the argument for errno (a compare, a branch and
/// a library call on the side); std::sqrt elsewhere. A negative x gives NaN either way.
template <class T>
[[nodiscard]] inline T root(T x) noexcept {
#if (defined(__GNUC__) || defined(__clang__)) && defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__))
  if constexpr (std::is_same<T, float>::value) {
    typedef float four __attribute__((vector_size(16)));
    return __builtin_ia32_sqrtss(four{x, 0.0f, 0.0f, 0.0f})[0];
  } else if constexpr (std::is_same<T, double>::value) {
    typedef double two __attribute__((vector_size(16)));
    return __builtin_ia32_sqrtsd(two{x, 0.0})[0];
  } else {
    return std::sqrt(x);
  }
#else
  return std::sqrt(x);
#endif
}
/// 2^(e/2) for the largest binary exponent e of T (2^64 in float, 2^512 in double): sums of
/// squares up to it have square roots whose products and quotients stay far inside the range.
/// (A constant: clang 14 does not fold the doubling loop where the call is not itself a
/// constant expression, and ran its 512 doublings in every double is_unit, measured on ScLERP.)
template <class T>
[[nodiscard]] constexpr T comfortable_square_limit() noexcept {
  constexpr T limit = [] {
    T x = T(1);
    for (int k = 0; k < std::numeric_limits<T>::max_exponent / 2; ++k) x *= T(2);
    return x;
  }();
  return limit;
}
/// The cheap range check of the fast paths of norms, inverses and renormalizations: a sum of
/// squares in [2^(−e/2), 2^(e/2)]. For |q0|² and |q1|² both in it, |q0| and |q1| lie within
/// 2^(±e/4), so q0·q1, |q1|/|q0| and |q1|/|q0|² are finite normal numbers and the direct
/// formulas are exact to rounding. False for 0, NaN and ∞, so the rescaled path decides those.
template <class T>
[[nodiscard]] constexpr bool is_comfortable_square(T x) noexcept {
  constexpr T limit = comfortable_square_limit<T>();
  return x >= T(1) / limit && x <= limit;
}
/// The power of two 2^k with 2^k ≤ max|c| < 2^(k+1) (k from frexp; it never overflows, even
/// for max|c| near the largest finite value), or 0 when every c is 0, or the non-finite value
/// when one is ∞/NaN. Dividing by it is exact, and leaves components of size < 2.
template <class T, std::size_t N>
[[nodiscard]] T power_of_two_scale(const T (&components)[N]) noexcept {
  T largest = T(0);
  for (const T c : components) {
    const T a = c < T(0) ? -c : c;
    if (a != a) return a;  // NaN: no scale
    if (a > largest) largest = a;
  }
  if (largest == T(0) || !(largest <= std::numeric_limits<T>::max())) return largest;
  int exponent = 0;
  static_cast<void>(std::frexp(largest, &exponent));
  return std::ldexp(T(1), exponent - 1);
}
/// √(Σ cᵢ²) without overflow or underflow of the squares (like std::hypot): rescales by
/// an exact power of two. Used by every norm when the fast Σ cᵢ² is not a normal number.
template <class T, std::size_t N>
[[nodiscard]] DUALQ_SLOW_PATH T scaled_norm(const T (&components)[N]) noexcept {
  const T scale = power_of_two_scale(components);
  if (scale == T(0) || !(scale <= std::numeric_limits<T>::max())) return scale < T(0) ? -scale : scale;
  T sum = T(0);
  for (const T c : components) {
    const T scaled = c / scale;
    sum += scaled * scaled;
  }
  return scale * std::sqrt(sum);
}
/// Whether a scale from power_of_two_scale can be divided by: positive and finite (false for
/// 0, ∞ and NaN). The guard of every rescaled slow path (normalizations, inverses, logs).
template <class T> [[nodiscard]] constexpr bool is_usable_scale(T scale) noexcept { return scale > T(0) && scale <= std::numeric_limits<T>::max(); }
/// x / |x| on exactly rescaled components, the slow path of every normalize: x′ = x/2ᵏ with
/// 2ᵏ = power_of_two_scale(components) (exact), then x′/√(x′·x′) (now a normal number).
/// Empty for x = 0 or a non-finite x. V is vec3<T> or quaternion<T> (dot found by ADL).
template <class V, class T, std::size_t N>
[[nodiscard]] std::optional<V> rescaled_unit(const V& x, const T (&components)[N]) noexcept {
  const T scale = power_of_two_scale(components);
  if (!is_usable_scale(scale)) return std::nullopt;
  const V unit_sized = x / scale;
  return unit_sized / std::sqrt(dot(unit_sized, unit_sized));
}
/// True for a finite x (neither ±∞ nor NaN), usable in constant expressions. The overloads
/// for vec3, quaternion and dual_quaternion (beside those types) test every component.
template <class T, class = std::enable_if_t<std::is_floating_point<T>::value>>
[[nodiscard]] constexpr bool is_finite(T x) noexcept {
  return x >= -std::numeric_limits<T>::max() && x <= std::numeric_limits<T>::max();
}
/// The constants of the library, each written once in long double and rounded to T:
/// π (Goldman's angles: a full turn is 2π) and ln 2 (the power-of-two argument reductions).
template <class T> constexpr T pi = T(3.141592653589793238462643383279502884L);
template <class T> constexpr T ln2 = T(0.693147180559945309417232121458176568L);
/// eᵅ as a factor that never over- or underflows on its own: times(x, s) = eᵅ x 2ˢ is the
/// direct product when s = 0 and eᵅ is a normal number, and otherwise 2^(k+j+s) (e^(α − k ln 2) x′)
/// with k = round(α/ln 2) and x = 2ʲ x′ (frexp; scalbn is exact), so zero stays zero (never
/// ∞ · 0 = NaN) and the result is ±∞ or 0 only where eᵅ x 2ˢ itself is beyond the range.
/// The argument reduction runs in long double (k ln 2 to a few ε of T for every k used).
template <class T>
struct exp_factor {
  T alpha, value;
  explicit exp_factor(T exponent) noexcept : alpha(exponent), value(std::exp(exponent)) {}
  [[nodiscard]] T times(T x, int s = 0) const noexcept {
    if (s == 0 && value >= std::numeric_limits<T>::min() && value <= std::numeric_limits<T>::max()) return value * x;
    if (std::isnan(alpha) || x == T(0)) return std::isnan(alpha) ? alpha : x;
    constexpr long double log_two = ln2<long double>;
    // Beyond ±2 (e_max − e_min + digits) ln 2 every nonzero product is already ±∞ or 0.
    constexpr long double bound = 2.0L * (std::numeric_limits<T>::max_exponent - std::numeric_limits<T>::min_exponent + std::numeric_limits<T>::digits) * log_two;
    const long double a = std::fmax(-bound, std::fmin(bound, static_cast<long double>(alpha)));
    const long double k = std::nearbyint(a / log_two);
    int j = 0;
    const T mantissa = std::frexp(x, &j);
    return std::scalbn(static_cast<T>(std::exp(a - k * log_two)) * mantissa, static_cast<int>(k) + j + s);
  }
};
}  // namespace detail

/// Machine epsilon of T, spelled out once for tolerances.
template <class T>
constexpr T epsilon = std::numeric_limits<T>::epsilon();

/// Default tolerance of predicates such as is_unit(): sqrt(epsilon) of the type, i.e.
/// about 1e-8 for double and 3.5e-4 for float, loose enough for values that went
/// through a few dozen products, tight enough to catch a forgotten normalization.
template <class T>
constexpr T default_tolerance = std::is_same<T, float>::value ? T(3.5e-4) : T(1.5e-8);

}  // namespace dualq

#ifndef DUALQ_ASSERT
#ifdef NDEBUG
#define DUALQ_ASSERT(condition, message) static_cast<void>(0)
#else
#define DUALQ_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0)    \
               : ::dualq::detail::assertion_failed(#condition, message, __FILE__, __LINE__))
#endif
#endif

namespace dualq {
namespace detail {
/// The fast twin of a try_ function (the error policy above): *result when it is engaged;
/// otherwise the precondition failed: DUALQ_ASSERT(message), and if the handler returns, the
/// documented `fallback`. The message names the function (the file and line reported are
/// these). Usage: `return detail::asserted_value(try_normalize(a), a, "normalize(vec3): ...");`
template <class X>
[[nodiscard]] constexpr X asserted_value(const std::optional<X>& result, const non_deduced_t<X>& fallback, const char* message) noexcept {
  DUALQ_ASSERT(result.has_value(), message);
  static_cast<void>(message);  // unused when DUALQ_ASSERT is compiled out (NDEBUG)
  return result ? *result : fallback;
}
/// x, or empty when x is not finite: the last step of a try_ function that computes a scalar.
template <class T>
[[nodiscard]] constexpr std::optional<T> finite_or_empty(T x) noexcept {
  if (!is_finite(x)) return std::nullopt;
  return x;
}
}  // namespace detail
}  // namespace dualq
