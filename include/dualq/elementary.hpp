// dualq/elementary.hpp — dualq's own sin/cos and atan2 kernels (polynomial, branch-free),
// for one scalar or for every lane of a generic vector (the chunks of batch.hpp).
//
// The interpolation functions (sclerp, pow, exp, log of interpolation.hpp and batch.hpp) spend
// most of their time in one atan2 and one sin/cos pair; glibc's atan2f alone costs more than
// the two dual quaternion products around it, and no compiler vectorizes libm calls. These
// kernels are the textbook method (Cody & Waite, "Software Manual for the Elementary
// Functions", 1980; Muller, "Elementary Functions", ch. 11), written once for a value type V
// that is either the scalar T or a GCC/Clang vector of T:
//
//   sincos(x):  k = nearest integer to x·2/π, r = x − k·π/2 with π/2 split into parts whose
//               products with k are exact (Cody–Waite; |r| ≤ π/4), then
//               sin r = r + r³ S(r²),  cos r = 1 − r²/2 + r⁴ C(r²),
//               and the quadrant k mod 4 swaps and negates them. |x| above the reduction
//               limit (and ±∞, NaN) is handed to std::sin/std::cos, lane by lane.
//   atan2(y, x): a = min(|x|, |y|), b = max(|x|, |y|); when a ≥ b/2 the ratio is reduced
//               once more with atan(a/b) = π/4 + atan((a − b)/(a + b)) (a − b exact), so one
//               division gives z ∈ [−1/3, 1/2] and atan z = z + z³ A(z²); the octant
//               (which of |x|, |y| is larger, the sign of x, the reduction) adds k·π/4 with
//               k ∈ {0, …, 4} (π/4 split in two so that k·π/4 is exact), and the sign of y
//               is copied. Every IEEE special case of std::atan2 (±0, ±∞, NaN) is reproduced.
//
//   Two restrictions for callers that know their range (ScLERP with t ∈ [0, 1]: φ ∈ [0, π/2],
//   tφ ∈ [0, π/4]): kernel_atan2_first_quadrant (x, y ≥ 0, no special values; bit for bit
//   kernel_atan2 there) and sincos_reduced (|x| ≤ π/4, no reduction), switched by
//   atan2_first_quadrant and sincos_in_octant.
//
// S, C and A are Chebyshev (near-minimax) fits of (sin r − r)/r³, (cos r − 1 + r²/2)/r⁴ and
// (atan z − z)/z³ in u = r² (resp. z²) on [0, (π/4)²] (resp. [0, 1/4]), computed with
// mpmath at 50 digits (tests/support/fit_elementary.py) and rounded to T. Degrees: float
// S 3, C 3, A 6 coefficients; double S 6, C 6, A 12.
//
// Accuracy (tests/test_elementary.cpp measures it against long double; docs/elementary.md
// has the tables): float sin/cos ≤ 2.5 ulp and atan2 ≤ 2 ulp, double sin/cos ≤ 2 ulp and
// atan2 ≤ 2 ulp, over the whole domain (beyond the reduction limit the error is libm's).
//
// Define DUALQ_USE_LIBM before including dualq to route sincos/atan2 through <cmath>
// instead (for comparison); the kernels stay available as kernel_sincos/kernel_atan2.
// -ffast-math may reassociate the Cody–Waite reduction; the figures hold without it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

namespace dualq {
namespace detail {

// ---- lanes: scalar T or a GCC/Clang vector of T ------------------------------------------

template <class V, bool = std::is_floating_point<V>::value>
struct lanes_of {
  using scalar = V;
  using mask = bool;
  static constexpr bool is_vector = false;
  static constexpr std::size_t count = 1;
};
template <class V>
struct lanes_of<V, false> {
  using scalar = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<V&>()[0])>>;
  /// The integer vector of a lane-wise comparison (-1 = true, 0 = false), one lane per lane.
  using mask = decltype(std::declval<V>() < std::declval<V>());
  static constexpr bool is_vector = true;
  static constexpr std::size_t count = sizeof(V) / sizeof(scalar);
};
template <class V> using scalar_of = typename lanes_of<V>::scalar;

template <class To, class From>
[[nodiscard]] inline To bit_cast_value(const From& from) noexcept {
  static_assert(sizeof(To) == sizeof(From), "bit_cast_value: sizes differ");
  To to;
  std::memcpy(&to, &from, sizeof to);
  return to;
}

/// m ? a : b, lane by lane (m a bool for scalars, a comparison mask for vectors).
template <class V, class M>
[[nodiscard]] constexpr V select(const M& m, const V& a, const V& b) noexcept {
  if constexpr (lanes_of<V>::is_vector) {
    using I = typename lanes_of<V>::mask;
    return bit_cast_value<V>((bit_cast_value<I>(a) & m) | (bit_cast_value<I>(b) & ~m));
  } else {
    return m ? a : b;
  }
}
/// Lane-wise sign bit (true for −0 and negative NaNs too).
template <class V>
[[nodiscard]] inline typename lanes_of<V>::mask sign_bit(const V& v) noexcept {
  if constexpr (lanes_of<V>::is_vector) {
    using I = typename lanes_of<V>::mask;
    return bit_cast_value<I>(v) < 0;
  } else {
    return std::signbit(v);
  }
}
/// Lane-wise |v| (clears the sign bit).
template <class V>
[[nodiscard]] inline V abs_value(const V& v) noexcept {
  if constexpr (lanes_of<V>::is_vector) {
    using I = typename lanes_of<V>::mask;
    return bit_cast_value<V>(bit_cast_value<I>(v) & ~bit_cast_value<I>(-V{}));
  } else {
    return std::fabs(v);
  }
}
/// True when any lane of m is set.
template <class M>
[[nodiscard]] constexpr bool any_lane(const M& m) noexcept {
  if constexpr (std::is_same<M, bool>::value) {
    return m;
  } else {
    bool any = false;
    for (std::size_t i = 0; i < sizeof(M) / sizeof(m[0]); ++i) any = any | (m[i] != 0);
    return any;
  }
}

/// The smallest l with 2^l ≥ n.
[[nodiscard]] constexpr std::size_t ceil_log2(std::size_t n) noexcept {
  std::size_t l = 0;
  while ((std::size_t{1} << l) < n) ++l;
  return l;
}
/// The powers u, u², u⁴, … of Estrin's scheme.
template <class V, std::size_t Count>
struct estrin_powers {
  V of[Count];
};
/// c[First] + … + c[First+Count−1] u^(Count−1) by Estrin's scheme: the range splits at the
/// largest power of two P < Count into low + u^P high, recursively, so that every level is
/// written out for a constant N (a loop over the levels was left rolled by g++ 12 for the
/// 12 double coefficients, with a branch per level).
template <std::size_t First, std::size_t Count, class V, class T, std::size_t N, std::size_t Levels>
[[nodiscard]] constexpr V estrin_part(const estrin_powers<V, Levels>& powers, const T (&c)[N]) noexcept {
  if constexpr (Count == 1) {
    return V{} + c[First];
  } else {
    constexpr std::size_t level = ceil_log2(Count) - 1;  // P = 2^level < Count ≤ 2P
    constexpr std::size_t split = std::size_t{1} << level;
    return estrin_part<First, split>(powers, c) + estrin_part<First + split, Count - split>(powers, c) * powers.of[level];
  }
}
/// c[0] + c[1] u + … + c[N−1] u^(N−1) by Estrin's scheme: pairs c[2i] + c[2i+1] u, then pairs
/// of those with u², u⁴, …: about log2(N) multiply-adds deep instead of N − 1, which is what
/// bounds a single interpolation (a dependency chain).
template <class V, class T, std::size_t N>
[[nodiscard]] constexpr V estrin(const V& u, const T (&c)[N]) noexcept {
  constexpr std::size_t levels = N > 2 ? ceil_log2(N) : 1;  // u^(2^(levels−1)) is the highest power used
  estrin_powers<V, levels> powers{};
  powers.of[0] = u;
  for (std::size_t l = 1; l < levels; ++l) powers.of[l] = powers.of[l - 1] * powers.of[l - 1];
  return estrin_part<0, N>(powers, c);
}
/// c[0] + u (c[1] + u (… + u c[N−1])), Horner's scheme.
template <class V, class T, std::size_t N>
[[nodiscard]] constexpr V horner(const V& u, const T (&c)[N]) noexcept {
  V p = V{} + c[N - 1];
  for (std::size_t i = N - 1; i-- > 0;) p = p * u + c[i];
  return p;
}

// ---- constants (tests/support/fit_elementary.py) -------------------------------------------

template <class T> struct elementary_constants;
template <>
struct elementary_constants<float> {
  static constexpr float two_over_pi = 0.636619747f;
  /// π/2 = Σ parts to 60 bits; the first three have 12 significant bits, so k·part is exact
  /// for |k| < 2¹² (and the differences x − k·part telescope without rounding).
  static constexpr float half_pi[4] = {1.57080078125f, -4.45358455e-06f, -8.70613803e-10f, 6.22337197e-14f};
  /// Larger |x| go to std::sin/std::cos: beyond it 60 bits of π/2 no longer give ≤ 1 ulp at
  /// the zeros of sin and cos.
  static constexpr float reduction_limit = 512.0f;
  static constexpr float sin_poly[3] = {-0.166666642f, 0.00833274797f, -0.000195878907f};
  static constexpr float cos_poly[3] = {0.0416666642f, -0.00138883025f, 2.45479423e-05f};
  static constexpr float atan_poly[6] = {-0.333333343f, 0.199998751f, -0.142798007f, 0.110068806f, -0.0823550597f, 0.0422568582f};
  /// π/4 = quarter_pi_hi + quarter_pi_lo, the first with 21 bits so that k·quarter_pi_hi is
  /// exact for k ≤ 4.
  static constexpr float quarter_pi_hi = 0.785398006f;
  static constexpr float quarter_pi_lo = 1.56958237e-07f;
};
template <>
struct elementary_constants<double> {
  static constexpr double two_over_pi = 0.63661977236758138;
  /// π/2 = Σ parts to 119 bits (the first two with 33 bits: k·part exact for |k| < 2²⁰).
  static constexpr double half_pi[3] = {1.5707963267341256, 6.077100506303966e-11, 2.0222662487959506e-21};
  static constexpr double reduction_limit = 1024.0;
  static constexpr double sin_poly[6] = {-0.16666666666666666, 0.008333333333330948, -0.00019841269836758574,
                                         2.7557316102552439e-06, -2.5051131845003624e-08, 1.5918129294866608e-10};
  static constexpr double cos_poly[6] = {0.041666666666666664, -0.0013888888888887398, 2.4801587298765689e-05,
                                         -2.7557317271729793e-07, 2.0876146268403199e-09, -1.1382632425521717e-11};
  static constexpr double atan_poly[12] = {-0.33333333333333326, 0.19999999999991599, -0.14285714284106285,
                                           0.11111110990139533, -0.090909043703113479, 0.076921984512579408,
                                           -0.066650528567940126, 0.058664967492257074, -0.051575162255529723,
                                           0.042835787055734223, -0.028953521232526251, 0.011152908092096216};
  static constexpr double quarter_pi_hi = 0.78539816339744828;  // 3 trailing zero bits
  static constexpr double quarter_pi_lo = 3.061616997868383e-17;
};

// ---- sin and cos ---------------------------------------------------------------------------

template <class V>
struct sin_cos_values {
  V sin, cos;
};

/// sin x and cos x by dualq's kernel (see the header comment; ≤ 2.5 ulp float, ≤ 2 double, measured by
/// tests/test_elementary.cpp). V is T or a vector of T; |x| beyond the reduction limit, ±∞
/// and NaN lanes are computed by std::sin/std::cos. sin(±0) = ±0, cos(±0) = 1. Usable in
/// constant expressions for a scalar |x| ≤ the reduction limit.
/// sin r and cos r for |r| ≤ π/4 (a little more is harmless): the two polynomials.
template <class V>
[[nodiscard]] constexpr sin_cos_values<V> sincos_reduced(const V& r) noexcept {
  using T = scalar_of<V>;
  using C = elementary_constants<T>;
  const V r2 = r * r;
  return {r + (r * r2) * horner(r2, C::sin_poly), (T(1) - T(0.5) * r2) + (r2 * r2) * horner(r2, C::cos_poly)};
}
/// r = x − k·π/2 (Cody–Waite: exact products k·part, telescoping differences).
template <class V>
[[nodiscard]] constexpr V reduce_half_pi(const V& x, const V& k) noexcept {
  using C = elementary_constants<scalar_of<V>>;
  V r = x;
  for (const auto part : C::half_pi) r = r - k * part;
  return r;
}
/// round(x·2/π), half away from zero (no rounding-mode or fast-math tricks).
template <class V>
[[nodiscard]] constexpr V quadrant_rounding(const V& x) noexcept {
  using T = scalar_of<V>;
  const V scaled = x * elementary_constants<T>::two_over_pi;
  return scaled + select(scaled < T(0), V{} - T(0.5), V{} + T(0.5));
}

/// sin x and cos x by dualq's kernel (see the header comment; the error bounds are measured
/// by tests/test_elementary.cpp). V is T or a vector of T; |x| beyond the reduction limit,
/// ±∞ and NaN lanes are computed by std::sin/std::cos. sin(±0) = ±0, cos(±0) = 1. Usable in
/// constant expressions for a scalar |x| ≤ the reduction limit.
template <class V>
[[nodiscard]] constexpr sin_cos_values<V> kernel_sincos(const V& x) noexcept {
  using T = scalar_of<V>;
  using C = elementary_constants<T>;
#if defined(__GNUC__) || defined(__clang__)
  if constexpr (lanes_of<V>::is_vector) {
    using I = typename lanes_of<V>::mask;
    const I big = ~(abs_value(x) <= C::reduction_limit);  // also NaN lanes
    const V safe_x = select(big, V{}, x);
    const I quadrant = __builtin_convertvector(quadrant_rounding(safe_x), I);  // truncates
    const sin_cos_values<V> sc = sincos_reduced(reduce_half_pi(safe_x, __builtin_convertvector(quadrant, V)));
    const I odd = (quadrant & 1) != 0;
    const I sin_negative = (quadrant & 2) != 0;
    const I cos_negative = ((quadrant + 1) & 2) != 0;
    const V sin_r = select(odd, sc.cos, sc.sin), cos_r = select(odd, sc.sin, sc.cos);
    // x = ±0 returns x itself: the reduction may turn −0 into +0.
    sin_cos_values<V> out{select(x == T(0), x, select(sin_negative, -sin_r, sin_r)),
                          select(cos_negative, -cos_r, cos_r)};
    if (any_lane(big)) {
      for (std::size_t i = 0; i < lanes_of<V>::count; ++i)
        if (big[i] != 0) {
          out.sin[i] = std::sin(x[i]);
          out.cos[i] = std::cos(x[i]);
        }
    }
    return out;
  } else
#endif
  {
    if (!((x < T(0) ? -x : x) <= C::reduction_limit)) return {std::sin(x), std::cos(x)};
    const long long k = static_cast<long long>(quadrant_rounding(x));  // truncates; |k| ≤ 652
    const sin_cos_values<T> sc = sincos_reduced(reduce_half_pi(x, static_cast<T>(k)));
    const unsigned quadrant = static_cast<unsigned>(k & 3);
    const T sin_r = (quadrant & 1u) != 0 ? sc.cos : sc.sin, cos_r = (quadrant & 1u) != 0 ? sc.sin : sc.cos;
    // x = ±0 returns x itself: the reduction may turn −0 into +0.
    return {x == T(0) ? x : (quadrant & 2u) != 0 ? -sin_r
                                                 : sin_r,
            ((quadrant + 1u) & 2u) != 0 ? -cos_r : cos_r};
  }
}

// ---- atan2 -----------------------------------------------------------------------------------

/// atan(a/b) for 0 ≤ a ≤ b with b a positive normal number (b/2 exact), by the reduction and
/// the polynomial of the header comment: when a ≥ b/2 (and a > 0) the angle is π/4 + atan z with
/// z = (a − b)/(a + b) (a − b exact, Sterbenz), otherwise atan z with z = a/b; z ∈ [−1/3, 1/2].
/// first_quadrant_parts builds on it.
template <class V, class M>
struct reduced_atan {
  V atan_z;   ///< atan z
  M reduced;  ///< whether π/4 is to be added (a bool-like scalar or a lane mask)
};
template <class V>
[[nodiscard]] inline auto atan_of_ratio(const V& a, const V& b) noexcept {
  using T = scalar_of<V>;
  const auto reduce = (a >= T(0.5) * b) & (a > T(0));
  const V numerator = select(reduce, a - b, a);
  const V denominator = select(reduce, a + b, b);
  // 0/b gives z = 0 (and 0/0, which kernel_atan2 passes for x = y = 0); a NaN numerator stays NaN.
  const V z = select(numerator == T(0), V{}, numerator / denominator);
  const V z2 = z * z;
  return reduced_atan<V, decltype(reduce)>{z + (z * z2) * estrin(z2, elementary_constants<T>::atan_poly), reduce};
}

/// The angle of (ax, ay) in the first quadrant (ax, ay ≥ 0, max(ax, ay) a normal number whose
/// half is exact and below a quarter of the largest value) as k π/4 + σ atan z, in parts:
/// reduce → k = 1; ay > ax (swap, the ratio inverted) → π/2 − angle, i.e. k = 2 − k, σ = −1.
/// Both atan2 kernels finish from it.
template <class V>
struct octant_parts {
  V k;            ///< 0, 1 or 2
  V signed_atan;  ///< σ atan z
};
template <class V>
[[nodiscard]] inline octant_parts<V> first_quadrant_parts(const V& ax, const V& ay) noexcept {
  using T = scalar_of<V>;
  const auto swap = ay > ax;
  const auto ratio = atan_of_ratio(select(swap, ax, ay), select(swap, ay, ax));
  V k = select(ratio.reduced, V{} + T(1), V{});
  k = select(swap, T(2) - k, k);
  return {k, select(swap, -ratio.atan_z, ratio.atan_z)};
}

/// atan2(y, x) ∈ [−π, π] by dualq's kernel (see the header comment; ≤ 2 ulp, measured by
/// tests/test_elementary.cpp), with the special values of std::atan2: atan2(±0, +0) = ±0,
/// atan2(±0, −0) = ±π, atan2(±y, ±0) = ±π/2, atan2(±∞, +∞) = ±π/4, atan2(±∞, −∞) = ±3π/4,
/// NaN in, NaN out. V is T or a vector of T; branch-free.
template <class V>
[[nodiscard]] inline V kernel_atan2(const V& y, const V& x) noexcept {
  using T = scalar_of<V>;
  using C = elementary_constants<T>;
  V ax = abs_value(x), ay = abs_value(y);
  const auto both_infinite = select(ay > ax, ax, ay) == std::numeric_limits<T>::infinity();  // min(|x|, |y|) = ∞
  ax = select(both_infinite, V{} + T(1), ax);
  ay = select(both_infinite, V{} + T(1), ay);
  // Rescale both by an exact power of two (the ratio is kept): a + b must not overflow, and
  // b/2 must not lose a bit as a subnormal (the reduction test would fail).
  const V b = select(ay > ax, ay, ax);  // max(|x|, |y|)
  const auto huge = b > std::numeric_limits<T>::max() / T(4);
  ax = select(huge, T(0.25) * ax, ax);
  ay = select(huge, T(0.25) * ay, ay);
  constexpr T up = T(1ull << std::numeric_limits<T>::digits);
  const auto tiny = b < std::numeric_limits<T>::min() * up;
  ax = select(tiny, up * ax, ax);
  ay = select(tiny, up * ay, ay);
  // The first-quadrant angle k π/4 + σ atan z; x < 0 → π − angle.
  const octant_parts<V> parts = first_quadrant_parts(ax, ay);
  const auto negative_x = sign_bit(x);
  const V k = select(negative_x, T(4) - parts.k, parts.k);
  const V signed_atan = select(negative_x, -parts.signed_atan, parts.signed_atan);
  const V angle = k * C::quarter_pi_hi + (signed_atan + k * C::quarter_pi_lo);
  const V result = select(sign_bit(y), -angle, angle);
  const auto nan = (x != x) | (y != y);
  return select(nan, x + y, result);
}

/// atan2(y, x) ∈ [0, π/2] for x, y ≥ 0 (their sign bits are ignored) with max(x, y) at least
/// 2^digits times the smallest normal number and at most a quarter of the largest finite value,
/// e.g. the parts of a unit quaternion: the first quadrant of kernel_atan2 without its special
/// values, rescalings and sign fix-ups, and for these arguments bit for bit equal to it
/// (tests/test_elementary.cpp checks both). Used where the caller knows the quadrant (ScLERP
/// after the sign rule, detail::power_of_unit). V is T or a vector of T; branch-free.
template <class V>
[[nodiscard]] inline V kernel_atan2_first_quadrant(const V& y, const V& x) noexcept {
  using C = elementary_constants<scalar_of<V>>;
  const octant_parts<V> parts = first_quadrant_parts(abs_value(x), abs_value(y));
  return parts.k * C::quarter_pi_hi + (parts.signed_atan + parts.k * C::quarter_pi_lo);
}

// ---- the switch: kernels or libm -----------------------------------------------------------

/// sin x and cos x as the library uses them: kernel_sincos, or std::sin/std::cos lane by lane
/// when DUALQ_USE_LIBM is defined.
template <class V>
[[nodiscard]] inline sin_cos_values<V> sincos(const V& x) noexcept {
#ifdef DUALQ_USE_LIBM
  if constexpr (lanes_of<V>::is_vector) {
    sin_cos_values<V> out{};
    for (std::size_t i = 0; i < lanes_of<V>::count; ++i) {
      out.sin[i] = std::sin(x[i]);
      out.cos[i] = std::cos(x[i]);
    }
    return out;
  } else {
    return {std::sin(x), std::cos(x)};
  }
#else
  return kernel_sincos(x);
#endif
}

/// atan2(y, x) as the library uses it: kernel_atan2, or std::atan2 lane by lane when
/// DUALQ_USE_LIBM is defined.
template <class V>
[[nodiscard]] inline V atan2(const V& y, const V& x) noexcept {
#ifdef DUALQ_USE_LIBM
  if constexpr (lanes_of<V>::is_vector) {
    V out{};
    for (std::size_t i = 0; i < lanes_of<V>::count; ++i) out[i] = std::atan2(y[i], x[i]);
    return out;
  } else {
    return std::atan2(y, x);
  }
#else
  return kernel_atan2(y, x);
#endif
}

/// atan2(y, x) in the first quadrant as the library uses it: kernel_atan2_first_quadrant (same
/// preconditions), or std::atan2 of |y|, |x| when DUALQ_USE_LIBM is defined.
template <class V>
[[nodiscard]] inline V atan2_first_quadrant(const V& y, const V& x) noexcept {
#ifdef DUALQ_USE_LIBM
  return atan2(abs_value(y), abs_value(x));
#else
  return kernel_atan2_first_quadrant(y, x);
#endif
}

/// sin x and cos x for |x| ≤ π/4 (a little more is harmless) as the library uses them: the
/// polynomials of kernel_sincos without the reduction (sincos_reduced; for these x bit for bit
/// kernel_sincos, as k = 0 there), or std::sin/std::cos when DUALQ_USE_LIBM is defined.
template <class V>
[[nodiscard]] inline sin_cos_values<V> sincos_in_octant(const V& x) noexcept {
#ifdef DUALQ_USE_LIBM
  return sincos(x);
#else
  return sincos_reduced(x);
#endif
}

}  // namespace detail
}  // namespace dualq
