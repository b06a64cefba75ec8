// dualq/clifford/laurent.hpp — truncated Laurent polynomials in an infinitesimal ε
// (Goldman Part II ch. 3 §1 "Coefficient ring", and "ε-bookkeeping").
//
// The point model of Clifford algebra squares e0 to 1/ε, where ε is an infinitesimal: a
// number that is not zero but smaller than every positive real. Its coefficients are
// therefore Laurent polynomials
//
//     x = Σ_{k = Lo}^{Hi} c_k ε^k        (Lo ≤ 0 ≤ Hi, Lo may be negative)
//
// with real coefficients c_k. `laurent<T, Lo, Hi>` stores the Hi − Lo + 1 coefficients of
// such a polynomial. It is a commutative ring with unit under
//
//     (Σ a_i ε^i)(Σ b_j ε^j) = Σ_k (Σ_{i+j=k} a_i b_j) ε^k,
//
// truncated in two different ways:
//
//   * ABOVE Hi the product is truncated: terms ε^k, k > Hi, are dropped. This is the ring
//     R[ε, ε⁻¹] modulo ε^{Hi+1}, it is exact for everything of order ≤ Hi, and it is what
//     the ε-bookkeeping analysis of docs/infinitesimal.md shows to be harmless (infinitesimal terms never
//     re-enter the standard part of a sandwich, a wedge or a duality).
//   * BELOW Lo nothing may be dropped: a term ε^k, k < Lo, is an infinite quantity of higher
//     order than the window can hold, and dropping it would silently change a finite
//     result. Such a product is a precondition failure: operator* checks it with
//     DUALQ_ASSERT, and if the assertion handler returns (or NDEBUG is defined) the result
//     keeps the in-window terms and carries the sticky flag `lost_terms_below_window()`,
//     which every later sum, product and conversion propagates, and which makes
//     try_standard_part() return empty and standard_part() assert. `try_multiply` is the
//     checked twin that returns an empty optional instead.
//
// The standard part (ε → 0) of a finite x is c_0; x is infinite when a negative power
// survives, which standard_part() asserts
// and try_standard_part() reports as an empty optional.
//
// Namespace: dualq::clifford (the coefficient ring of the Clifford engine).
#pragma once

#include <iosfwd>
#include <optional>
#include <type_traits>

#include "../config.hpp"

namespace dualq::clifford {

/// The truncated Laurent polynomial Σ_{k=Lo}^{Hi} c_k ε^k in the infinitesimal ε (Goldman Part
/// II ch. 3 §1). A commutative ring: products are truncated above ε^Hi; a product term
/// below ε^Lo is reported (see the header comment). Trivially copyable, constexpr.
template <class T, int Lo, int Hi>
class laurent {
  static_assert(std::is_floating_point<T>::value, "dualq::clifford::laurent<T, Lo, Hi> needs a floating-point T");
  static_assert(Lo <= 0 && 0 <= Hi, "laurent<T, Lo, Hi>: the window must contain the exponent 0 (the unit 1 = ε⁰)");

 public:
  using value_type = T;
  /// The lowest and highest stored exponent, and the number of stored coefficients.
  static constexpr int lowest = Lo;
  static constexpr int highest = Hi;
  static constexpr int size = Hi - Lo + 1;

  /// Zero.
  constexpr laurent() noexcept = default;
  /// The real number x = x ε⁰ (implicit: the reals are a subring).
  constexpr laurent(T x) noexcept { c_[-Lo] = x; }  // NOLINT(google-explicit-constructor)

  /// Conversion from another window: terms above Hi are truncated (dropped), a nonzero term
  /// below Lo cannot be held. Precondition: no nonzero term of `other` lies below Lo
  /// (asserted; if the handler returns, the result keeps the other terms and is flagged,
  /// see lost_terms_below_window()). Checked twin: try_window_cast.
  template <int Lo2, int Hi2>
  constexpr explicit laurent(const laurent<T, Lo2, Hi2>& other) noexcept {
    bool lost = other.lost_terms_below_window();
    for (int k = Lo2; k <= Hi2; ++k) {
      const T value = other.coefficient(k);
      if (k > Hi) continue;
      if (k < Lo) {
        lost = lost || value != T(0);
        continue;
      }
      c_[k - Lo] = value;
    }
    DUALQ_ASSERT(!lost || other.lost_terms_below_window(),
                 "laurent window conversion: a nonzero term lies below the new window");
    lost_ = lost;
  }

  /// c ε^k. A k above Hi gives 0 (truncation). Precondition: k ≥ Lo or c = 0 (asserted;
  /// if the handler returns, the result is 0 flagged as lost_terms_below_window()).
  [[nodiscard]] static constexpr laurent monomial(T c, int k) noexcept {
    laurent x;
    x.set_coefficient(k, c);
    return x;
  }
  /// The infinitesimal ε = ε¹ (0 when Hi < 1: ε is then below the precision kept).
  [[nodiscard]] static constexpr laurent epsilon() noexcept { return monomial(T(1), 1); }
  /// The infinite 1/ε = ε⁻¹. Needs Lo ≤ −1 (a compile-time check).
  [[nodiscard]] static constexpr laurent inverse_epsilon() noexcept {
    static_assert(Lo <= -1, "laurent<T, Lo, Hi>::inverse_epsilon() needs Lo <= -1");
    return monomial(T(1), -1);
  }

  /// The coefficient c_k of ε^k; 0 for k outside the window.
  [[nodiscard]] constexpr T coefficient(int k) const noexcept { return (k < Lo || k > Hi) ? T(0) : c_[k - Lo]; }
  /// Sets c_k. A k above Hi is ignored (truncation). Precondition: k ≥ Lo or c = 0
  /// (asserted; if the handler returns, the value is flagged lost_terms_below_window()).
  constexpr void set_coefficient(int k, T c) noexcept {
    if (k > Hi) return;
    if (k < Lo) {
      DUALQ_ASSERT(c == T(0), "laurent::set_coefficient: exponent below the window");
      lost_ = lost_ || c != T(0);
      return;
    }
    c_[k - Lo] = c;
  }

  /// True when a nonzero term below ε^Lo was produced (by a product, a conversion or
  /// set_coefficient) and could not be stored: the value is then not trustworthy, and
  /// try_standard_part() returns empty. Sticky: sums and products propagate it.
  [[nodiscard]] constexpr bool lost_terms_below_window() const noexcept { return lost_; }

  /// True when no negative power of ε has a coefficient of magnitude > tolerance and no
  /// term was lost below the window: then x = c_0 + (infinitesimal).
  [[nodiscard]] constexpr bool is_finite(T tolerance = T(0)) const noexcept {
    if (lost_) return false;
    for (int k = Lo; k < 0; ++k) {
      const T c = c_[k - Lo];
      if (!((c < T(0) ? -c : c) <= tolerance)) return false;  // NaN counts as infinite
    }
    return true;
  }
  /// True when all coefficients are exactly zero (and nothing was lost).
  [[nodiscard]] constexpr bool is_zero() const noexcept {
    if (lost_) return false;
    for (int i = 0; i < size; ++i)
      if (c_[i] != T(0)) return false;
    return true;
  }

  /// The standard part st(x) = c_0 of a finite x: ε → 0, positive powers (infinitesimals)
  /// are dropped. Or empty when a negative power survives with |c_k| > tolerance (an
  /// infinite quantity, Goldman Part II ch. 3 "ε-bookkeeping") or a term was lost below the window.
  [[nodiscard]] constexpr std::optional<T> try_standard_part(T tolerance = T(0)) const noexcept {
    if (!is_finite(tolerance)) return std::nullopt;
    return c_[-Lo];
  }
  /// The standard part c_0 (see try_standard_part). Precondition: x is finite — no
  /// negative power survives (asserted; if the handler returns, yields c_0 anyway).
  [[nodiscard]] constexpr T standard_part() const noexcept {
    DUALQ_ASSERT(is_finite(), "laurent::standard_part: an infinite part (negative power of epsilon) survives");
    return c_[-Lo];
  }
  /// The infinite part Σ_{k<0} c_k ε^k.
  [[nodiscard]] constexpr laurent infinite_part() const noexcept {
    laurent x;
    for (int k = Lo; k < 0; ++k) x.c_[k - Lo] = c_[k - Lo];
    x.lost_ = lost_;
    return x;
  }
  /// The infinitesimal part Σ_{k>0} c_k ε^k.
  [[nodiscard]] constexpr laurent infinitesimal_part() const noexcept {
    laurent x;
    for (int k = 1; k <= Hi; ++k) x.c_[k - Lo] = c_[k - Lo];
    return x;
  }
  /// The lowest exponent k with c_k ≠ 0 (the order of x); Hi + 1 for x = 0.
  [[nodiscard]] constexpr int order() const noexcept {
    for (int k = Lo; k <= Hi; ++k)
      if (c_[k - Lo] != T(0)) return k;
    return Hi + 1;
  }

  // ---- ring operations --------------------------------------------------------------------
  constexpr laurent& operator+=(const laurent& b) noexcept {
    for (int i = 0; i < size; ++i) c_[i] += b.c_[i];
    lost_ = lost_ || b.lost_;
    return *this;
  }
  constexpr laurent& operator-=(const laurent& b) noexcept {
    for (int i = 0; i < size; ++i) c_[i] -= b.c_[i];
    lost_ = lost_ || b.lost_;
    return *this;
  }
  constexpr laurent& operator*=(T s) noexcept {
    for (int i = 0; i < size; ++i) c_[i] *= s;
    return *this;
  }
  /// Division by a real. Precondition: s ≠ 0 (IEEE division otherwise, as for vec3).
  constexpr laurent& operator/=(T s) noexcept {
    for (int i = 0; i < size; ++i) c_[i] /= s;
    return *this;
  }
  constexpr laurent& operator*=(const laurent& b) noexcept { return *this = *this * b; }

  [[nodiscard]] friend constexpr laurent operator+(laurent a, const laurent& b) noexcept { return a += b; }
  [[nodiscard]] friend constexpr laurent operator-(laurent a, const laurent& b) noexcept { return a -= b; }
  [[nodiscard]] friend constexpr laurent operator-(laurent a) noexcept {
    for (int i = 0; i < size; ++i) a.c_[i] = -a.c_[i];
    return a;
  }
  [[nodiscard]] friend constexpr laurent operator*(T s, laurent a) noexcept { return a *= s; }
  [[nodiscard]] friend constexpr laurent operator*(laurent a, T s) noexcept { return a *= s; }
  /// Division by a real. Precondition: s ≠ 0.
  [[nodiscard]] friend constexpr laurent operator/(laurent a, T s) noexcept { return a /= s; }

  /// The truncated product Σ_{k ≤ Hi} (Σ_{i+j=k} a_i b_j) ε^k.
  /// Precondition: every sum Σ_{i+j=k} a_i b_j with k < Lo is zero — no infinite term of
  /// higher order than the window (asserted; if the handler returns, those terms are
  /// dropped and the result is flagged lost_terms_below_window()). Checked twin: try_multiply.
  [[nodiscard]] friend constexpr laurent operator*(const laurent& a, const laurent& b) noexcept {
    bool lost = false;
    laurent r = multiply(a, b, lost);
    DUALQ_ASSERT(!lost || a.lost_ || b.lost_,
                 "laurent product: a nonzero term falls below the exponent window (an infinite part the window cannot hold)");
    return r;
  }

  /// Exact equality of all coefficients and of the lost flag.
  [[nodiscard]] friend constexpr bool operator==(const laurent& a, const laurent& b) noexcept {
    if (a.lost_ != b.lost_) return false;
    for (int i = 0; i < size; ++i)
      if (a.c_[i] != b.c_[i]) return false;
    return true;
  }
  [[nodiscard]] friend constexpr bool operator!=(const laurent& a, const laurent& b) noexcept { return !(a == b); }

  /// a·b·ε^shift, with the whole product formed before it is shifted and truncated: so a term
  /// that a plain product would truncate above ε^Hi is kept when the shift brings it back into
  /// the window. The point model contracts e0² = 1/ε this way (shift −1), which makes rotors
  /// work in the narrow window [0, 1] (Goldman Part II §3, ε-bookkeeping). Precondition: as for `*`,
  /// no nonzero term below ε^Lo (asserted; if the handler returns, it is dropped and flagged).
  [[nodiscard]] friend constexpr laurent multiply_shifted(const laurent& a, const laurent& b, int shift) noexcept {
    bool lost = false;
    laurent r = multiply(a, b, lost, shift);
    DUALQ_ASSERT(!lost || a.lost_ || b.lost_,
                 "laurent shifted product: a nonzero term falls below the exponent window");
    return r;
  }

  /// The checked product: a·b, or empty when a nonzero term falls below ε^Lo (or an
  /// operand already lost terms).
  [[nodiscard]] friend constexpr std::optional<laurent> try_multiply(const laurent& a, const laurent& b) noexcept {
    bool lost = false;
    laurent r = multiply(a, b, lost);
    if (r.lost_) return std::nullopt;
    return r;
  }

 private:
  // All 2·size − 1 exponents 2Lo … 2Hi are accumulated before the below-window sums are
  // tested, so that terms which cancel exactly are not reported.
  [[nodiscard]] static constexpr laurent multiply(const laurent& a, const laurent& b, bool& lost, int shift = 0) noexcept {
    T sum[2 * size - 1] = {};
    for (int i = 0; i < size; ++i)
      for (int j = 0; j < size; ++j) sum[i + j] += a.c_[i] * b.c_[j];
    laurent r;
    for (int s = 0; s < 2 * size - 1; ++s) {
      const int k = s + 2 * Lo + shift;
      if (k < Lo) {
        lost = lost || sum[s] != T(0);
      } else if (k <= Hi) {
        r.c_[k - Lo] = sum[s];
      }
    }
    r.lost_ = lost || a.lost_ || b.lost_;
    return r;
  }

  T c_[size] = {};
  bool lost_ = false;
};

/// The standard part st(x) = c_0 (ε → 0). Precondition: x is finite (asserted).
template <class T, int Lo, int Hi>
[[nodiscard]] constexpr T standard_part(const laurent<T, Lo, Hi>& x) noexcept { return x.standard_part(); }
/// The standard part, or empty when an infinite part survives (|c_k| > tolerance, k < 0).
template <class T, int Lo, int Hi>
[[nodiscard]] constexpr std::optional<T> try_standard_part(const laurent<T, Lo, Hi>& x, T tolerance = T(0)) noexcept {
  return x.try_standard_part(tolerance);
}

/// x in the window [Lo2, Hi2]: terms above Hi2 truncated. Precondition: no nonzero term
/// below Lo2 (asserted; see the converting constructor).
template <int Lo2, int Hi2, class T, int Lo, int Hi>
[[nodiscard]] constexpr laurent<T, Lo2, Hi2> window_cast(const laurent<T, Lo, Hi>& x) noexcept {
  return laurent<T, Lo2, Hi2>(x);
}
/// x in the window [Lo2, Hi2] (terms above Hi2 truncated), or empty when a nonzero term
/// lies below Lo2 or x already lost terms.
template <int Lo2, int Hi2, class T, int Lo, int Hi>
[[nodiscard]] constexpr std::optional<laurent<T, Lo2, Hi2>> try_window_cast(const laurent<T, Lo, Hi>& x) noexcept {
  if (x.lost_terms_below_window()) return std::nullopt;
  for (int k = Lo; k < Lo2 && k <= Hi; ++k)
    if (x.coefficient(k) != T(0)) return std::nullopt;
  return laurent<T, Lo2, Hi2>(x);
}

/// The truncated inverse 1/x, or empty when it is not determined by the stored terms.
/// With x = ε^v (a_0 + a_1 ε + …), a_0 ≠ 0, the inverse is ε^{−v} (b_0 + b_1 ε + …) with
///   b_0 = 1/a_0,  b_j = −(Σ_{i=1}^{j} a_i b_{j−i}) / a_0,
/// and its coefficients up to ε^Hi need those of x up to ε^{Hi+2v}. So it exists exactly
/// when x ≠ 0, v ≤ 0 (x is finite-nonzero in standard part, or infinite) and nothing was
/// lost; an infinitesimal x (v > 0) has an infinite inverse whose terms are unknown. Empty
/// also when a coefficient of the inverse is not representable (1/a_0 for a_0 = denorm_min).
/// Example: 1/(1 + d²ε) = 1 − d²ε + d⁴ε² − … (the reflection versor, Goldman Part II ch. 3 §3).
template <class T, int Lo, int Hi>
[[nodiscard]] constexpr std::optional<laurent<T, Lo, Hi>> try_inverse(const laurent<T, Lo, Hi>& x) noexcept {
  if (x.lost_terms_below_window()) return std::nullopt;
  const int v = x.order();
  if (v > 0) return std::nullopt;  // zero (order Hi + 1 > 0) or infinitesimal
  const T a0 = x.coefficient(v);
  laurent<T, Lo, Hi> r;
  // b_j is the coefficient of ε^{j − v}; j runs while j − v ≤ Hi.
  T b[Hi - Lo + 1] = {};
  for (int j = 0; j - v <= Hi; ++j) {
    T s = (j == 0) ? T(1) : T(0);
    for (int i = 1; i <= j; ++i) s -= x.coefficient(v + i) * b[j - i];
    b[j] = s / a0;
    if (!dualq::detail::is_finite(b[j])) return std::nullopt;  // e.g. 1/denorm_min
    r.set_coefficient(j - v, b[j]);
  }
  return r;
}
/// The truncated inverse 1/x (see try_inverse). Precondition: x ≠ 0 and x is not
/// infinitesimal (asserted; if the handler returns, yields 0).
template <class T, int Lo, int Hi>
[[nodiscard]] constexpr laurent<T, Lo, Hi> inverse(const laurent<T, Lo, Hi>& x) noexcept {
  const auto r = try_inverse(x);
  DUALQ_ASSERT(r.has_value(), "inverse(laurent): zero or infinitesimal value has no determined inverse");
  return r ? *r : laurent<T, Lo, Hi>{};
}

/// Writes the nonzero terms in ascending exponent, e.g. "1 eps^-1 + 2 + 0.5 eps"; "0" for
/// zero; a value that lost terms below the window ends with " [terms lost below eps^Lo]".
/// Declared with <iosfwd> only: the caller includes <ostream>.
template <class CharT, class Traits, class T, int Lo, int Hi>
std::basic_ostream<CharT, Traits>& operator<<(std::basic_ostream<CharT, Traits>& os, const laurent<T, Lo, Hi>& x) {
  bool first = true;
  for (int k = Lo; k <= Hi; ++k) {
    const T c = x.coefficient(k);
    if (c == T(0)) continue;
    if (!first) os << " + ";
    os << c;
    if (k == 1) os << " eps";
    else if (k != 0) os << " eps^" << k;
    first = false;
  }
  if (first) os << '0';
  if (x.lost_terms_below_window()) os << " [terms lost below eps^" << Lo << ']';
  return os;
}

}  // namespace dualq::clifford

namespace dualq {
/// laurent<T, Lo, Hi> is one of the library's value types: also reachable as dualq::laurent.
using clifford::laurent;
}  // namespace dualq
