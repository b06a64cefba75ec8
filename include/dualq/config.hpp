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
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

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
constexpr bool is_normal_square(T x) noexcept {
  return x >= std::numeric_limits<T>::min() && x <= std::numeric_limits<T>::max();
}
/// The power of two 2^k with 2^k ≤ max|c| < 2^(k+1) (k from frexp; it never overflows, even
/// for max|c| near the largest finite value), or 0 when every c is 0, or the non-finite value
/// when one is ∞/NaN. Dividing by it is exact, and leaves components of size < 2.
template <class T, std::size_t N>
T power_of_two_scale(const T (&components)[N]) noexcept {
  T largest = T(0);
  for (const T c : components) {
    const T a = c < T(0) ? -c : c;
    if (!(a <= largest)) largest = a;  // also propagates NaN
  }
  if (largest == T(0) || !(largest <= std::numeric_limits<T>::max())) return largest;
  int exponent = 0;
  static_cast<void>(std::frexp(largest, &exponent));
  return std::ldexp(T(1), exponent - 1);
}
/// √(Σ cᵢ²) without overflow or underflow of the squares (like std::hypot): rescales by
/// an exact power of two. Used by every norm when the fast Σ cᵢ² is not a normal number.
template <class T, std::size_t N>
T scaled_norm(const T (&components)[N]) noexcept {
  const T scale = power_of_two_scale(components);
  if (scale == T(0) || !(scale <= std::numeric_limits<T>::max())) return scale < T(0) ? -scale : scale;
  T sum = T(0);
  for (const T c : components) {
    const T scaled = c / scale;
    sum += scaled * scaled;
  }
  return scale * std::sqrt(sum);
}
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
#define DUALQ_ASSERT(condition, message)                                                \
  ((condition) ? static_cast<void>(0)                                                   \
               : ::dualq::detail::assertion_failed(#condition, message, __FILE__, __LINE__))
#endif
#endif
