// dualq/dual_number.hpp — dual numbers a + b ε with ε ≠ 0, ε² = 0 (Goldman §1.1).
//
// A function of a dual number is its value plus the derivative in the ε part:
//   f(a + b ε) = f(a) + b f′(a) ε                                     (Goldman §1.1, Kavan 2006)
// which makes dual numbers forward-mode automatic differentiation, and gives the dual
// angle θ + ε d of a screw motion its trigonometry (Goldman §1.6.2).
#pragma once

#include <cmath>
#include <optional>

#include "config.hpp"

namespace dualq {

/// a + b ε: `real` = a, `dual` = b. Aggregate, trivially copyable.
template <class T>
struct dual_number {
  static_assert(std::is_floating_point<T>::value, "dualq::dual_number<T> needs a floating-point T");
  T real, dual;

  constexpr dual_number& operator+=(const dual_number& b) noexcept {
    real += b.real;
    dual += b.dual;
    return *this;
  }
  constexpr dual_number& operator-=(const dual_number& b) noexcept {
    real -= b.real;
    dual -= b.dual;
    return *this;
  }
  /// (a + bε)(x + yε) = ax + (ay + bx)ε
  constexpr dual_number& operator*=(const dual_number& b) noexcept {
    dual = real * b.dual + dual * b.real;
    real *= b.real;
    return *this;
  }
};

using dual_numberf = dual_number<float>;
using dual_numberd = dual_number<double>;

// ---- arithmetic (Goldman §1.1) --------------------------------------------------------------
template <class T> [[nodiscard]] constexpr dual_number<T> operator+(const dual_number<T>& a, const dual_number<T>& b) noexcept { return {a.real + b.real, a.dual + b.dual}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator-(const dual_number<T>& a, const dual_number<T>& b) noexcept { return {a.real - b.real, a.dual - b.dual}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator-(const dual_number<T>& a) noexcept { return {-a.real, -a.dual}; }
/// (a + bε)(x + yε) = ax + (ay + bx)ε
template <class T> [[nodiscard]] constexpr dual_number<T> operator*(const dual_number<T>& a, const dual_number<T>& b) noexcept { return {a.real * b.real, a.real * b.dual + a.dual * b.real}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator+(const dual_number<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.real + s, a.dual}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator+(detail::non_deduced_t<T> s, const dual_number<T>& a) noexcept { return {s + a.real, a.dual}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator-(const dual_number<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.real - s, a.dual}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator-(detail::non_deduced_t<T> s, const dual_number<T>& a) noexcept { return {s - a.real, -a.dual}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator*(const dual_number<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.real * s, a.dual * s}; }
template <class T> [[nodiscard]] constexpr dual_number<T> operator*(detail::non_deduced_t<T> s, const dual_number<T>& a) noexcept { return {s * a.real, s * a.dual}; }
/// Division by a real. Precondition: s ≠ 0.
template <class T> [[nodiscard]] constexpr dual_number<T> operator/(const dual_number<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.real / s, a.dual / s}; }

/// Exact equality of both parts.
template <class T> [[nodiscard]] constexpr bool operator==(const dual_number<T>& a, const dual_number<T>& b) noexcept { return a.real == b.real && a.dual == b.dual; }
template <class T> [[nodiscard]] constexpr bool operator!=(const dual_number<T>& a, const dual_number<T>& b) noexcept { return !(a == b); }
/// Lexicographic order (real part first, then dual part). Dual numbers are not an ordered
/// field; this order is what "a is smaller to first order" means, e.g. for sorting.
template <class T> [[nodiscard]] constexpr bool operator<(const dual_number<T>& a, const dual_number<T>& b) noexcept { return a.real < b.real || (a.real == b.real && a.dual < b.dual); }
template <class T> [[nodiscard]] constexpr bool operator>(const dual_number<T>& a, const dual_number<T>& b) noexcept { return b < a; }
template <class T> [[nodiscard]] constexpr bool operator<=(const dual_number<T>& a, const dual_number<T>& b) noexcept { return !(b < a); }
template <class T> [[nodiscard]] constexpr bool operator>=(const dual_number<T>& a, const dual_number<T>& b) noexcept { return !(a < b); }

/// The dual conjugate a − b ε.
template <class T> [[nodiscard]] constexpr dual_number<T> conjugate(const dual_number<T>& a) noexcept { return {a.real, -a.dual}; }

/// 1/(a + bε) = 1/a − (b/a²) ε, or empty when a = 0 (bε is a zero divisor) or the inverse
/// is not representable (1/a or b/a² beyond the range of T, as for a = denorm_min).
template <class T>
[[nodiscard]] constexpr std::optional<dual_number<T>> try_inverse(const dual_number<T>& a) noexcept {
  if (a.real == T(0)) return std::nullopt;
  const dual_number<T> r{T(1) / a.real, -(a.dual / a.real) / a.real};  // never forms a², which may underflow
  if (!detail::is_finite(r.real) || !detail::is_finite(r.dual)) return std::nullopt;
  return r;
}
/// 1/(a + bε) = 1/a − (b/a²) ε. Precondition: a ≠ 0 (asserted; yields {0, 0} if the handler returns).
template <class T>
[[nodiscard]] constexpr dual_number<T> inverse(const dual_number<T>& a) noexcept {
  DUALQ_ASSERT(a.real != T(0), "inverse(dual_number): real part is zero");
  if (a.real == T(0)) return {T(0), T(0)};
  return {T(1) / a.real, -(a.dual / a.real) / a.real};
}
/// (a + bε)/(x + yε) = (a + bε)·(1/(x + yε)). Precondition: x ≠ 0.
template <class T> [[nodiscard]] constexpr dual_number<T> operator/(const dual_number<T>& a, const dual_number<T>& b) noexcept { return a * inverse(b); }
/// s/(x + yε). Precondition: x ≠ 0.
template <class T> [[nodiscard]] constexpr dual_number<T> operator/(detail::non_deduced_t<T> s, const dual_number<T>& b) noexcept { return s * inverse(b); }

// ---- functions: f(a + bε) = f(a) + b f′(a) ε (Goldman §1.1 table) ---------------------------

/// √(a + bε) = √a + b/(2√a) ε, empty unless a > 0.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_sqrt(const dual_number<T>& x) noexcept {
  if (!(x.real > T(0))) return std::nullopt;
  const T r = std::sqrt(x.real);
  return dual_number<T>{r, x.dual / (T(2) * r)};
}
/// √(a + bε) = √a + b/(2√a) ε. Precondition: a > 0 (asserted; yields {√max(a,0), 0} otherwise).
template <class T>
[[nodiscard]] dual_number<T> sqrt(const dual_number<T>& x) noexcept {
  DUALQ_ASSERT(x.real > T(0), "sqrt(dual_number): real part must be > 0");
  if (!(x.real > T(0))) return {std::sqrt(std::fmax(x.real, T(0))), T(0)};
  const T r = std::sqrt(x.real);
  return {r, x.dual / (T(2) * r)};
}
/// sin(a + bε) = sin a + b cos a ε
template <class T> [[nodiscard]] dual_number<T> sin(const dual_number<T>& x) noexcept { return {std::sin(x.real), x.dual * std::cos(x.real)}; }
/// cos(a + bε) = cos a − b sin a ε
template <class T> [[nodiscard]] dual_number<T> cos(const dual_number<T>& x) noexcept { return {std::cos(x.real), -x.dual * std::sin(x.real)}; }
/// tan(a + bε) = tan a + b/cos²a ε, empty when cos a = 0.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_tan(const dual_number<T>& x) noexcept {
  const T c = std::cos(x.real);
  if (c == T(0)) return std::nullopt;
  return dual_number<T>{std::tan(x.real), x.dual / (c * c)};
}
/// tan(a + bε) = tan a + b/cos²a ε. Precondition: cos a ≠ 0 (never exactly 0 for a
/// floating-point a, so in practice total; asserted).
template <class T>
[[nodiscard]] dual_number<T> tan(const dual_number<T>& x) noexcept {
  const T c = std::cos(x.real);
  DUALQ_ASSERT(c != T(0), "tan(dual_number): cos(real part) is zero");
  if (c == T(0)) return {std::tan(x.real), T(0)};
  return {std::tan(x.real), x.dual / (c * c)};
}
/// exp(a + bε) = eᵃ + b eᵃ ε
template <class T> [[nodiscard]] dual_number<T> exp(const dual_number<T>& x) noexcept {
  const T e = std::exp(x.real);
  return {e, x.dual * e};
}
/// log(a + bε) = log a + (b/a) ε, empty unless a > 0.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_log(const dual_number<T>& x) noexcept {
  if (!(x.real > T(0))) return std::nullopt;
  return dual_number<T>{std::log(x.real), x.dual / x.real};
}
/// log(a + bε) = log a + (b/a) ε. Precondition: a > 0 (asserted; yields {0, 0} otherwise).
template <class T>
[[nodiscard]] dual_number<T> log(const dual_number<T>& x) noexcept {
  DUALQ_ASSERT(x.real > T(0), "log(dual_number): real part must be > 0");
  if (!(x.real > T(0))) return {T(0), T(0)};
  return {std::log(x.real), x.dual / x.real};
}
/// acos(a + bε) = acos a − b/√(1 − a²) ε, empty unless |a| < 1.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_acos(const dual_number<T>& x) noexcept {
  if (!(std::fabs(x.real) < T(1))) return std::nullopt;
  return dual_number<T>{std::acos(x.real), -x.dual / std::sqrt(T(1) - x.real * x.real)};
}
/// acos(a + bε) = acos a − b/√(1 − a²) ε. Precondition: |a| < 1 (asserted; clamps and yields a zero dual part otherwise).
template <class T>
[[nodiscard]] dual_number<T> acos(const dual_number<T>& x) noexcept {
  DUALQ_ASSERT(std::fabs(x.real) < T(1), "acos(dual_number): |real part| must be < 1");
  if (!(std::fabs(x.real) < T(1))) return {std::acos(std::fmax(T(-1), std::fmin(T(1), x.real))), T(0)};
  return {std::acos(x.real), -x.dual / std::sqrt(T(1) - x.real * x.real)};
}
/// atan2(y0 + y1ε, x0 + x1ε) = atan2(y0, x0) + (x0 y1 − y0 x1)/(x0² + y0²) ε, empty when
/// (x0, y0) = 0 or the derivative is not representable; rescaled where the direct formula
/// would over- or underflow.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_atan2(const dual_number<T>& y, const dual_number<T>& x) noexcept {
  if (x.real == T(0) && y.real == T(0)) return std::nullopt;
  const T r2 = x.real * x.real + y.real * y.real;
  if (detail::is_normal_square(r2)) {
    const T derivative = (x.real * y.dual - y.real * x.dual) / r2;
    if (std::isfinite(derivative)) return dual_number<T>{std::atan2(y.real, x.real), derivative};
  }
  // x0² + y0² or the numerator under- or overflows: with r = hypot(x0, y0) = 2ᵐ r′ and
  // (x1, y1) = 2ᵏ (x1′, y1′) (exact powers of two), the derivative is
  // 2^(k−m) ((x0/r) y1′ − (y0/r) x1′)/r′, whose factors are all of size ≤ 2.
  const T r = std::hypot(x.real, y.real);
  const T duals[2] = {x.dual, y.dual};
  const T dual_scale = detail::power_of_two_scale(duals);
  if (!std::isfinite(r) || !(dual_scale <= std::numeric_limits<T>::max())) return std::nullopt;
  const int m = std::ilogb(r), k = dual_scale > T(0) ? std::ilogb(dual_scale) : 0;
  const T reduced = ((x.real / r) * std::scalbn(y.dual, -k) - (y.real / r) * std::scalbn(x.dual, -k)) / std::scalbn(r, -m);
  const T derivative = std::scalbn(reduced, k - m);
  if (!std::isfinite(derivative)) return std::nullopt;
  return dual_number<T>{std::atan2(y.real, x.real), derivative};
}
/// atan2(y0 + y1ε, x0 + x1ε) = atan2(y0, x0) + (x0 y1 − y0 x1)/(x0² + y0²) ε.
/// Precondition: (x0, y0) ≠ 0 (asserted; yields {0, 0} otherwise).
template <class T>
[[nodiscard]] dual_number<T> atan2(const dual_number<T>& y, const dual_number<T>& x) noexcept {
  return detail::asserted_value(try_atan2(y, x), dual_number<T>{T(0), T(0)}, "atan2(dual_number): both real parts are zero");
}

namespace detail {
template <class T> [[nodiscard]] bool is_integer(T r) noexcept { return std::isfinite(r) && std::floor(r) == r; }
}  // namespace detail

/// (a + bε)^r = aʳ + r a^{r−1} b ε for a real exponent r. Empty when a ≤ 0 and r is not an
/// integer, or a = 0 and r < 1 (the derivative r a^{r−1} is infinite or undefined there).
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_pow(const dual_number<T>& x, detail::non_deduced_t<T> r) noexcept {
  if (x.real > T(0) || (detail::is_integer(r) && (x.real != T(0) || r >= T(1)))) {
    const T derivative = (r == T(0)) ? T(0) : r * std::pow(x.real, r - T(1));
    return dual_number<T>{std::pow(x.real, r), x.dual * derivative};
  }
  if (r == T(0)) return dual_number<T>{T(1), T(0)};  // x⁰ = 1 for every x, including 0
  return std::nullopt;
}
/// (a + bε)^r = aʳ + r a^{r−1} b ε. Precondition: a > 0, or r an integer (r ≥ 1 when a = 0).
template <class T>
[[nodiscard]] dual_number<T> pow(const dual_number<T>& x, detail::non_deduced_t<T> r) noexcept {
  return detail::asserted_value(try_pow(x, r), dual_number<T>{T(0), T(0)}, "pow(dual_number, r): base outside the domain of the exponent");
}
/// x^y = exp(y · log x) with a dual exponent, empty unless x.real > 0.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_pow(const dual_number<T>& x, const dual_number<T>& y) noexcept {
  const auto l = try_log(x);
  if (!l) return std::nullopt;
  return exp(y * *l);
}
/// x^y = exp(y · log x). Precondition: x.real > 0 (asserted; yields {0, 0} otherwise).
template <class T>
[[nodiscard]] dual_number<T> pow(const dual_number<T>& x, const dual_number<T>& y) noexcept {
  return detail::asserted_value(try_pow(x, y), dual_number<T>{T(0), T(0)}, "pow(dual_number, dual_number): base real part must be > 0");
}

}  // namespace dualq
