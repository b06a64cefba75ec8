// dualq/interpolation.hpp — screw linear interpolation and its tools (Goldman §1.6).
//
// A unit dual quaternion is a screw q̂ = cos(θ̂/2) + sin(θ̂/2) L̂ (θ̂ = θ + ε d, Goldman §1.4.3),
// so its logarithm is the pure dual quaternion (θ̂/2) L̂ and its powers turn the same axis
// by a fraction of the angle and slide by the same fraction of the distance:
//   log q̂ = (θ̂/2) L̂,   q̂ᵗ = exp(t log q̂) = cos(tθ̂/2) + sin(tθ̂/2) L̂          (Goldman §1.6.2)
//   ScLERP(q̂0, q̂1; t) = q̂0 (q̂0* q̂1)ᵗ                                          (Goldman §1.6.3)
// ScLERP moves at constant screw velocity along the screw that takes q̂0 to q̂1; every value
// is a unit dual quaternion. blend() is Kavan's dual quaternion linear blending (DLB).
//
// slerp(p, q, t) for unit quaternions (Goldman §1.6.1) is the one in quaternion.hpp, together
// with exp, log and pow of quaternions; this header makes them available as well.
// Composition reads as the book writes it: (b * a) applies a first, then b.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <type_traits>
#include <utility>
#include <optional>

#include "config.hpp"
#include "dual_number.hpp"
#include "dual_quaternion.hpp"
#include "elementary.hpp"
#include "quaternion.hpp"
#include "screw.hpp"
#include "vec3.hpp"

namespace dualq {

namespace detail {

/// log of a q̂ taken as unit (not checked): (θ/2) u + ε ((d/2) u + (θ/2) m), Goldman §1.6.2.
/// Empty for the rotation by 2π, q0 = −O (|vec q0| ≤ ε with scal q0 < 0).
///
/// Written without dividing by sin(θ/2) alone: with w = vec q0, u = w/|w|, t/2 = vec(q1 q0*),
///   (θ/2) u = atan2(|w|, s) u,   (d/2) u = (u · t/2) u,
///   (θ/2) m = ((θ/2)/sin(θ/2)) (vec q1 − (u · vec q1) u),
/// where (θ/2)/sin(θ/2) → 1 as θ → 0, so the dual part tends to t/2 (the pure translation
/// log ε t/2) continuously, and the huge axis moment m of a small rotation never appears.
template <class T>
[[nodiscard]] std::optional<dual_quaternion<T>> log_of_unit(const dual_quaternion<T>& q) noexcept {
  const T s = q.real.w;
  const vec3<T> w = q.real.vector();
  const T w_length = length(w);
  const vec3<T> half_t = (q.dual * conjugate(q.real)).vector();  // t/2
  if (!(w_length > pure_translation_threshold<T>)) {
    if (s < T(0)) return std::nullopt;  // −O − ε t/2: a turn by 2π about an undetermined axis
    // θ/2 = atan2(|w|, s) = |w| to rounding here, so (θ/2) u = w; log(O + ε t/2) = ε t/2.
    return dual_quaternion<T>{quaternion<T>::pure(w), quaternion<T>::pure(half_t)};
  }
  const T half_angle = detail::atan2(w_length, s);
  const vec3<T> u = w / w_length;
  const T angle_over_sine = half_angle / w_length;  // (θ/2)/sin(θ/2), in [1, π/ε]
  const vec3<T> w1 = q.dual.vector();
  const vec3<T> dual_vector = dot(u, half_t) * u + angle_over_sine * (w1 - dot(u, w1) * u);
  return dual_quaternion<T>{quaternion<T>::pure(half_angle * u), quaternion<T>::pure(dual_vector)};
}

}  // namespace detail

// ---- exp (Goldman §1.6.2) ----------------------------------------------------------------------

/// The exponential Σ ξᵏ/k! of a dual quaternion ξ = a + ε b (a, b the vector parts), in
/// closed form (Goldman §1.6.2). With x = |a|:
///   a ≠ 0: θ/2 = |a|, u = a/|a|, d/2 = b·u, m = (b − (b·u)u)/|a|, exp ξ = cos(θ̂/2) + sin(θ̂/2) L̂,
///          i.e. exp ξ = (cos x, sinc(x) a) + ε (−sinc(x) (a·b), sinc(x) b + c(x) (a·b) a)
///          with sinc(x) = sin x / x and c(x) = (cos x − sinc x)/x²;
///   a = 0: exp(ε b) = O + ε b exactly (the same formula at x = 0: sinc = 1, c = −1/3).
/// Both coefficients use their Taylor series near 0, so exp is smooth; away from 0 it is
/// evaluated with u = a/|a| as (cos x, sin x · u) + ε (−sin x (u·b), (sin x/x) b + (cos x −
/// sinc x)(u·b) u), so neither |a|² nor a·b is formed and exp is NaN-free for every finite ξ
/// (|a| is the rescaled length). A pure ξ gives a unit dual quaternion. A scalar part α + ε β
/// (not needed for rigid motions) is central and factors out: exp(α + ε β + ξ) =
/// eᵅ (1 + ε β) exp ξ, with eᵅ applied per component without overflowing on its own
/// (detail::exp_factor): a component is ±∞ only where its exact value is beyond the range.
template <class T>
[[nodiscard]] dual_quaternion<T> exp(const dual_quaternion<T>& xi) noexcept {
  const vec3<T> a = xi.real.vector();
  // The dual part is linear in b: a huge b (|b|² or a·b beyond the range) is divided by an
  // exact power of two 2^kb first and the dual part multiplied back at the end (scalbn).
  const T b_components[3] = {xi.dual.x, xi.dual.y, xi.dual.z};
  const T b_scale = detail::power_of_two_scale(b_components);
  const int kb = b_scale > detail::comfortable_square_limit<T>() && b_scale <= std::numeric_limits<T>::max() ? std::ilogb(b_scale) : 0;
  const vec3<T> b = kb == 0 ? xi.dual.vector() : xi.dual.vector() / b_scale;
  // |a|, taken as the largest finite value where it overflows (components near the largest
  // finite value: the phase of such an angle is far below the resolution of T anyway).
  const T x = std::fmin(length(a), std::numeric_limits<T>::max());
  const detail::sin_cos_values<T> sc = detail::sincos(x);  // dualq's kernels (elementary.hpp)
  const T cos_x = sc.cos;
  dual_quaternion<T> pure_exp{};
  if (x < T(1e-2)) {
    const T x2 = x * x;
    // sin x / x: the series 1 − x²/6 + x⁴/120 − … has a remainder below ε for x < 1e-4.
    const T sinc = x < T(1e-4) ? T(1) - x2 / T(6) : sc.sin / x;
    // (cos x − sinc x)/x² = Σ_{k≥1} (−1)ᵏ 2k/(2k+1)! x^{2k−2} = −1/3 + x²/30 − x⁴/840 + …;
    // below 1e-2 three terms leave a remainder < 1e-17.
    const T c = T(-1) / T(3) + x2 * (T(1) / T(30) - x2 / T(840));
    const T ab = dot(a, b);
    pure_exp = {quaternion<T>::from_parts(cos_x, sinc * a),
                quaternion<T>::from_parts(-sinc * ab, sinc * b + (c * ab) * a)};
  } else {
    // The same formula with a = x u: sinc · a = sin x · u, sinc (a·b) = sin x (u·b),
    // c (a·b) a = (cos x − sinc x)(u·b) u. The rounding error of cos x − sinc x (≈ ε) is
    // multiplied by (u·b) u, of size ≤ |b|, so it stays at the rounding level.
    const T sin_x = sc.sin;
    const auto unit = try_normalize(a);  // rescaled: unit even where |a| overflows
    const vec3<T> u = unit ? *unit : a;  // (a NaN input stays NaN, no assertion)
    const T ub = dot(u, b);
    pure_exp = {quaternion<T>::from_parts(cos_x, sin_x * u),
                quaternion<T>::from_parts(-sin_x * ub, (sin_x / x) * b + ((cos_x - sin_x / x) * ub) * u)};
  }
  const T alpha = xi.real.w, beta = xi.dual.w;
  if (alpha == T(0) && beta == T(0)) {
    if (kb != 0) pure_exp.dual = detail::scaled_by_power_of_two(pure_exp.dual, kb);
    return pure_exp;
  }
  // eᵅ (1 + ε β) exp ξ: the dual part eᵅ (2^kb d′ + β p0) is formed as eᵅ 2ᵏ (2^(kb−k) d′ +
  // (β/2ᵏ) p0) with 2ᵏ above both terms, so the sum cannot overflow before eᵅ is applied.
  const int k = beta != T(0) && std::isfinite(beta) ? std::max(kb, std::ilogb(beta) + 1) : kb;
  const detail::exp_factor<T> e(alpha);
  const quaternion<T> p0 = pure_exp.real;
  const quaternion<T> p1 = detail::scaled_by_power_of_two(pure_exp.dual, kb - k) + std::scalbn(beta, -k) * p0;
  return {{e.times(p0.w), e.times(p0.x), e.times(p0.y), e.times(p0.z)},
          {e.times(p1.w, k), e.times(p1.x, k), e.times(p1.y, k), e.times(p1.z, k)}};
}

// ---- log (Goldman §1.6.2) ----------------------------------------------------------------------

/// The principal logarithm of q̂ with q0 ≠ 0 (Goldman §1.6.2). For a unit q̂ = cos(θ̂/2) + sin(θ̂/2) L̂
/// (screw parameters θ ∈ [0, 2π), d, L̂ = u + ε m of to_screw):
///   log q̂ = (θ̂/2) L̂ = (θ/2) u + ε ((d/2) u + (θ/2) m),   exp(log q̂) = q̂,
/// a pure dual quaternion; log(O + ε t/2) = ε t/2 (pure translation), log O = 0. It is
/// computed without forming m, stable as θ → 0 (see detail::log_of_unit). A non-unit q̂
/// factors as |q̂| n̂ with the central dual norm |q̂| = |q0| + ε (q0·q1)/|q0| (Goldman §1.5.2), and
/// log q̂ = log|q̂| + log n̂ = (log|q0| + ε (q0·q1)/|q0|²) + log n̂ (rounding-size scalar parts
/// for a unit q̂). A q̂ whose |q0|² would under- or overflow is first scaled by an exact power
/// of two (log 2ᵏ = k log 2 is added back), so every finite q0 ≠ 0, denormal ones included,
/// has its log. Empty when q0 = 0 or is not finite, for the turn by 2π, n̂ = −O − ε t/2
/// (|vec n0| ≤ ε, scal n0 < 0), whose axis is undetermined (Goldman Appendix A: negate it first),
/// and when the result is not representable (a dual part beyond the range of T).
template <class T>
[[nodiscard]] std::optional<dual_quaternion<T>> try_log(const dual_quaternion<T>& q) noexcept {
  const T largest = std::fmax(std::fmax(std::fabs(q.real.w), std::fabs(q.real.x)),
                              std::fmax(std::fabs(q.real.y), std::fabs(q.real.z)));
  if (!(largest > T(0)) || !std::isfinite(largest)) return std::nullopt;
  // Squares of components in [2⁻³⁰, 2³⁰] are normal numbers in float and double.
  const int exponent = std::ilogb(largest);
  const int shift = (exponent < -30 || exponent > 30) ? exponent : 0;
  const auto scale = [shift](const quaternion<T>& x) {
    return quaternion<T>{std::scalbn(x.w, -shift), std::scalbn(x.x, -shift),
                         std::scalbn(x.y, -shift), std::scalbn(x.z, -shift)};
  };
  const dual_quaternion<T> scaled = shift == 0 ? q : dual_quaternion<T>{scale(q.real), scale(q.dual)};
  const T n2 = dot(scaled.real, scaled.real);
  const auto normalized = try_normalize(scaled);
  if (!normalized) return std::nullopt;
  auto result = detail::log_of_unit(*normalized);
  if (!result) return std::nullopt;
  result->real.w += T(0.5) * std::log(n2) + T(shift) * detail::ln2<T>;  // log|q0|
  result->dual.w += dot(scaled.real, scaled.dual) / n2;                 // (q0·q1)/|q0|²
  for (const T x : {result->real.x, result->real.y, result->real.z, result->real.w,
                    result->dual.x, result->dual.y, result->dual.z, result->dual.w})
    if (!std::isfinite(x)) return std::nullopt;
  return result;
}

/// log q̂ (see try_log). Precondition: q0 ≠ 0 and q̂ is not a turn by 2π (−O − ε t/2)
/// (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] dual_quaternion<T> log(const dual_quaternion<T>& q) noexcept {
  const auto result = try_log(q);
  DUALQ_ASSERT(result.has_value(), "log(dual_quaternion): real part is zero, or a turn by 2 pi (negate first)");
  return result ? *result : dual_quaternion<T>::zero();
}

// ---- pow (Goldman §1.6.2) ----------------------------------------------------------------------

/// q̂ᵗ = exp(t log q̂) for any real t (Goldman §1.6.2). For a unit q̂ with screw (θ, d, L̂):
///   q̂ᵗ = cos(tθ̂/2) + sin(tθ̂/2) L̂ — the same axis, t θ and t d;  q̂ᵃ q̂ᵇ = q̂^{a+b};
///   (O + ε t/2)^s = O + ε s t/2 (pure translations scale);  q̂⁰ = O exactly.
/// t outside [0, 1] extrapolates along the same screw. Empty where try_log is: q0 = 0, and the
/// turn by 2π −O − ε t/2, whose powers are ambiguous (Goldman Appendix A); empty also where q̂ᵗ
/// is not representable (|q0|ᵗ beyond the range of T, or t not finite).
template <class T>
[[nodiscard]] std::optional<dual_quaternion<T>> try_pow(const dual_quaternion<T>& q,
                                                        detail::non_deduced_t<T> t) noexcept {
  return detail::power_by_log(q, t);  // exp(t log q̂), checked as in quaternion.hpp
}

/// q̂ᵗ = exp(t log q̂) (see try_pow). Precondition: as log (asserted; yields the identity if
/// the handler returns).
template <class T>
[[nodiscard]] dual_quaternion<T> pow(const dual_quaternion<T>& q, detail::non_deduced_t<T> t) noexcept {
  const auto result = try_pow(q, t);
  DUALQ_ASSERT(result.has_value(), "pow(dual_quaternion): real part is zero, or a turn by 2 pi (negate first)");
  return result ? *result : dual_quaternion<T>::identity();
}

namespace detail {

/// q̂ᵗ for a q̂ taken as unit (not checked) that is not the turn by 2π (−O − ε t/2) — e.g. the
/// relative motion of ScLERP after the sign rule, scal q0 ≥ 0 — in closed form, equal to
/// exp(t log q̂) (Goldman §1.6.2) but with one atan2 and one sin/cos pair and no logarithm or
/// exponential built. With q0 = (s, w), q1 = (s1, w1), r = |w|, φ = θ/2 = atan2(r, s),
/// u = w/r, d/2 = u·(t/2) = s (u·w1) − s1 r:
///   q̂ᵗ = (cos tφ, sin tφ · u) + ε (−sin tφ · t d/2,  (sin tφ / r)(w1 − (u·w1) u) + cos tφ · t (d/2) u)
/// i.e. cos(tθ̂/2) + sin(tθ̂/2) L̂ with the moment written as (w1 − (u·w1)u)/r, never divided by
/// sin(θ/2) alone. sin(tφ)/r is accurate for every r > 2^(−e/2) (e the largest exponent of T:
/// φ, sin tφ and 1/r keep their relative precision); below it the limit t/s = t·s (|s| = 1)
/// is exact to ε² and u may be any unit vector (its terms cancel), (0, 0, 1): pure
/// translations give O + ε t·(t/2) exactly. V is T or a vector of T (batch.hpp): every case
/// is a lane-wise selection, no branch; two divisions (atan2, 1/r). The caller passes
/// r = |w| (rescaled for a scalar, a vector square root for a batch).
///
/// Range::any takes every t and either sign of s. Range::interpolation is the ScLERP case
/// after the sign rule and the choice of the nearer end: s ≥ 0 and t ∈ [0, 1/2], so
/// φ ∈ [0, π/2] and tφ ∈ [0, π/4]; there the first-quadrant atan2 and the sin/cos polynomials
/// without the reduction give the same values (elementary.hpp) without the special-value,
/// rescaling and quadrant work, which was half of the time of a scalar ScLERP.
enum class power_range { any,
                         interpolation };
/// The first half of power_of_unit: sin tφ and cos tφ, φ = atan2(r, s), by dualq's kernels
/// (elementary.hpp) in the given range. Apart from the second half (power_from_sin_cos) so that
/// a batch can run this, the longest stretch of the dependency chain, for several chunks side
/// by side.
template <power_range Range = power_range::any, class V>
[[nodiscard]] DUALQ_ALWAYS_INLINE sin_cos_values<V> power_sin_cos(const V& s, const V& r, const V& t) noexcept {
  if constexpr (Range == power_range::interpolation) return detail::sincos_in_octant(t * detail::atan2_first_quadrant(r, s));
  else return detail::sincos(t * detail::atan2(r, s));
}
/// The second half of power_of_unit: q̂ᵗ from sc = power_sin_cos(s, r, t).
template <class V>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion_values<V> power_from_sin_cos(const dual_quaternion_values<V>& q, const V& r, const V& t,
                                                                               const sin_cos_values<V>& sc) noexcept {
  using T = scalar_of<V>;
  const V s = q.real_w, s1 = q.dual_w;
  constexpr T smallest_axis = T(1) / comfortable_square_limit<T>();  // 2^(−e/2)
  const auto has_axis = r > smallest_axis;
  const V inverse_r = select(has_axis, T(1) / r, V{});  // beside the kernels, off their chain
  const V sin_x_over_r = select(has_axis, sc.sin * inverse_r, t * s);
  const V ux = q.real_x * inverse_r, uy = q.real_y * inverse_r;
  const V uz = select(has_axis, q.real_z * inverse_r, V{} + T(1));
  const V u_w1 = ux * q.dual_x + uy * q.dual_y + uz * q.dual_z;
  const V t_half_d = t * (s * u_w1 - s1 * r);
  const V moment_scale = sc.cos * t_half_d;
  return {sc.cos, sc.sin * ux, sc.sin * uy, sc.sin * uz,
          -sc.sin * t_half_d,
          sin_x_over_r * (q.dual_x - u_w1 * ux) + moment_scale * ux,
          sin_x_over_r * (q.dual_y - u_w1 * uy) + moment_scale * uy,
          sin_x_over_r * (q.dual_z - u_w1 * uz) + moment_scale * uz};
}
template <power_range Range = power_range::any, class V>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion_values<V> power_of_unit(const dual_quaternion_values<V>& q, const V& r, const V& t) noexcept {
  return power_from_sin_cos(q, r, t, power_sin_cos<Range>(q.real_w, r, t));
}
/// power_of_unit of one dual_quaternion (r = |vec q0|, rescaled: see length).
template <power_range Range = power_range::any, class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> pow_of_unit_near(const dual_quaternion<T>& q, T t) noexcept {
  return from_values(power_of_unit<Range>(values_of(q), length(q.real.vector()), t));
}

/// ScLERP of two inputs taken as unit, with the shortest-path sign rule (Goldman §1.6.3).
/// The sign is a factor ±1 and the nearer end is chosen by reference; g++ 12 compiles these
/// two choices as branches, which random data would mispredict, but a copysign factor and a
/// load by index measured 15 % slower on bench/bench_interpolate (whose 256 inputs repeat, so
/// the predictor learns them), so the plain selections stay. The branch on t outside [0, 1]
/// (extrapolation) is constant in an interpolation loop. Flattened (the products and kernels
/// are inlined into it: they stayed calls, a quarter of the time) and inlined into sclerp, which
/// is inlined into its caller: its failed-precondition path is out of line.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE_FLATTEN dual_quaternion<T> sclerp_of_unit(const dual_quaternion<T>& a, const dual_quaternion<T>& b_in, T t) noexcept {
  // Shortest path: scal(real(a* b)) = a0 · b0; b becomes −b when it is negative (exactly).
  const dual_quaternion<T> b = (dot(a.real, b_in.real) < T(0) ? T(-1) : T(1)) * b_in;
  // a (a* b)ᵗ = b (b* a)^{1−t}: evaluate from the nearer end, so that t = 0 gives a and t = 1
  // gives b exactly (x⁰ = O exactly) and the rounding grows with the distance to that end.
  // After the sign rule scal(a0* b0) = scal(b0* a0) ≥ 0, so the relative motion is never the
  // turn by 2π: the closed-form power of a motion with scal q0 ≥ 0 applies, and for t in
  // [0, 1] (the nearer-end parameter in [0, 1/2]) its interpolation range.
  const bool from_a = t <= T(0.5);
  const dual_quaternion<T>& base = from_a ? a : b;
  const dual_quaternion<T>& other = from_a ? b : a;
  const T t_near = from_a ? t : T(1) - t;  // exact (Sterbenz) for t in [1/2, 1]
  const dual_quaternion<T> relative = quaternion_conjugate(base) * other;
  if (t_near >= T(0)) return base * pow_of_unit_near<power_range::interpolation>(relative, t_near);  // t in [0, 1]
  return base * pow_of_unit_near(relative, t_near);                                                  // extrapolation, or t NaN
}

/// sclerp's answer when the handler of its failed precondition returns: the renormalizations
/// of a and b interpolated, or a when a real part is zero. Out of line: sclerp stays small.
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH dual_quaternion<T> sclerp_of_renormalized(const dual_quaternion<T>& a, const dual_quaternion<T>& b, T t) noexcept {
  const auto na = try_normalize(a);
  const auto nb = try_normalize(b);
  if (!na || !nb) return a;
  return sclerp_of_unit(*na, *nb, t);
}

}  // namespace detail

// ---- ScLERP (Goldman §1.6.3) -------------------------------------------------------------------

/// Screw linear interpolation of the unit dual quaternions a and b (Goldman §1.6.3):
///   ScLERP(a, b; t) = a (a* b)ᵗ = (b a*)ᵗ a,
/// with b replaced by −b when scal(real(a* b)) = a0·b0 < 0 (shortest path; at exactly 0, a
/// relative rotation by π, b is kept). The motion turns about the fixed screw axis of a* b at
/// constant angular and sliding speed: equal steps in t give equal relative motions. Every value
/// is unit; t = 0 gives a and t = 1 gives ±b exactly; t outside [0, 1] extrapolates along the
/// same screw. Identical ends give a constant; pure relative translations interpolate the
/// translation linearly. Equivalent matrix form: M0 · expm(t · logm(M0⁻¹ M1)).
/// Precondition: a, b unit (asserted; if the handler returns, their renormalizations are
/// interpolated, and a is returned when a real part is zero).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> sclerp(const dual_quaternion<T>& a, const dual_quaternion<T>& b,
                                                            detail::non_deduced_t<T> t) noexcept {
  const bool unit = is_unit(a) && is_unit(b);
  DUALQ_ASSERT(unit, "sclerp: the end points are not unit dual quaternions");
  if (unit) return detail::sclerp_of_unit(a, b, t);
  return detail::sclerp_of_renormalized(a, b, t);
}

// ---- dual quaternion linear blending (Goldman §1.6.3, DLB) -------------------------------------

namespace detail {
/// The index of the dominant influence of a blend: the largest |weight|, the first of equal
/// ones; `count` when every weight is zero (or NaN). Blends align signs to this input, so a
/// zero-weight slot (skinning data pads with them) never decides the hemisphere.
template <class T>
[[nodiscard]] std::size_t dominant_influence(const T* weights, std::size_t count) noexcept {
  std::size_t dominant = count;
  T largest = T(0);
  for (std::size_t i = 0; i < count; ++i) {
    const T magnitude = std::fabs(weights[i]);
    // Selects; g++ 12 still branches on the comparison (the predictor learns repeating
    // weights). An index chosen by an integer mask, which cannot branch, measured slower in
    // blend: the load of the reference then waits for the comparison.
    const bool larger = magnitude > largest;
    largest = larger ? magnitude : largest;
    dominant = larger ? i : dominant;
  }
  return dominant;
}
/// The index of the slot-th input other than the dominant one (slot < count − 1): the others
/// in their order, by arithmetic rather than a test of i against the dominant index (a branch
/// the predictor cannot learn on varied weights).
[[nodiscard]] constexpr std::size_t other_influence(std::size_t slot, std::size_t dominant) noexcept {
  return slot + static_cast<std::size_t>(slot >= dominant);
}
}  // namespace detail

namespace detail {
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
/// aligned_sum (below) on whole registers (dual_quaternion.hpp's vector layout): each input is
/// two vector loads, its sign test one vector product and two pairwise folds, its terms two
/// multiply-adds, instead of eight scalar loads repacked into registers. With
/// SkipZeroWeights false (blend's fast path) a weight of 0 is not tested for: it adds 0·q̂ᵢ,
/// exactly zero for a finite q̂ᵢ, and a non-finite q̂ᵢ makes the sum fail the renormalization's
/// range check, after which blend recomputes it by try_blend, which skips the input.
template <class T, bool SkipZeroWeights = true>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool aligned_sum_lanes(const dual_quaternion<T>* dqs, const T* weights, std::size_t count,
                                                         quaternion_lanes<T>& real, quaternion_lanes<T>& dual) noexcept {
  using lanes = quaternion_lanes<T>;
  const std::size_t dominant = dominant_influence(weights, count);
  if (dominant == count) return false;
  const lanes reference = to_lanes(dqs[dominant].real);
  real = weights[dominant] * reference;
  dual = weights[dominant] * to_lanes(dqs[dominant].dual);
  // Unrolled for the usual 2 to 8 inputs of a fixed-size array (g++ -O2 otherwise keeps the
  // loop over the other inputs, measured 10 % slower for 4 motions).
  DUALQ_UNROLL_SMALL_LOOP
  for (std::size_t slot = 0; slot + 1 < count; ++slot) {
    const std::size_t i = other_influence(slot, dominant);
    if (SkipZeroWeights && weights[i] == T(0)) continue;
    const lanes r = to_lanes(dqs[i].real), d = to_lanes(dqs[i].dual);
    const lanes products = r * reference;
    const lanes halves = products + __builtin_shufflevector(products, products, 2, 3, 0, 1);
#if (defined(__x86_64__) || defined(__i386__)) && !defined(__SSE4_1__)
    // SSE2 has no blend instruction (a vector select is three logic operations): the sign
    // test on the extracted sum and a scalar select, measured faster there.
    const T alignment = halves[0] + halves[1];  // q0 · reference
    const T w = alignment < T(0) ? -weights[i] : weights[i];
#else
    // The weight, negated where the alignment q0 · reference is negative, in every lane: a
    // vector compare and blend on the register (no scalar extraction and select).
    const lanes alignment = halves + __builtin_shufflevector(halves, halves, 1, 0, 3, 2);
    const lanes weight = {weights[i], weights[i], weights[i], weights[i]};
    const lanes w = alignment < T(0) ? -weight : weight;
#endif
    real += w * r;
    dual += w * d;
  }
  return true;
}
#endif
/// DLB's sum Σ wᵢ q̂ᵢ with each q̂ᵢ replaced by −q̂ᵢ when q̂ᵢ.q0 · q̂ₖ.q0 < 0 (q̂ₖ the dominant
/// influence), skipping weights of 0; false (and `sum` untouched) when every weight is 0.
/// The sum starts from the dominant term, whose own alignment |q̂ₖ.q0|² is never negative and
/// is not computed, and adds the others in their order.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool aligned_sum(const dual_quaternion<T>* dqs, const T* weights, std::size_t count,
                                                   dual_quaternion<T>& sum) noexcept {
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
  if constexpr (vector_product<T>) {
    quaternion_lanes<T> real, dual;
    if (!aligned_sum_lanes(dqs, weights, count, real, dual)) return false;
    sum = {from_lanes<T>(real), from_lanes<T>(dual)};
    return true;
  }
#endif
  const std::size_t dominant = dominant_influence(weights, count);
  if (dominant == count) return false;
  const quaternion<T> reference = dqs[dominant].real;
  sum = weights[dominant] * dqs[dominant];
  DUALQ_UNROLL_SMALL_LOOP
  for (std::size_t slot = 0; slot + 1 < count; ++slot) {
    const std::size_t i = other_influence(slot, dominant);
    if (weights[i] == T(0)) continue;
    const dual_quaternion<T>& q = dqs[i];
    const T w = dot(q.real, reference) < T(0) ? -weights[i] : weights[i];
    sum.real += w * q.real;
    sum.dual += w * q.dual;
  }
  return true;
}
}  // namespace detail

/// Dual quaternion linear blending (Kavan et al.; Goldman, §1.6.3, §1.5.2) of `count` unit
/// dual quaternions with real weights:
///   blend = normalize(Σ wᵢ q̂ᵢ),  each q̂ᵢ replaced by −q̂ᵢ when q̂ᵢ.q0 · q̂ₖ.q0 < 0,
/// i.e. sign-aligned to the dominant influence q̂ₖ (the largest |wᵢ|, the first of equal ones),
/// then renormalized (q̂/|q̂|, §1.5.2), so the result is a rigid motion. Inputs of weight 0 are
/// ignored entirely: they neither choose the signs nor enter the sum. The weights need not sum
/// to 1. Pure translations blend linearly; two screws about one axis with weights (1−t, t)
/// give ScLERP at t = 0, ½, 1. Empty when the real part of the sum is zero (e.g. count = 0,
/// all weights 0, or opposite rotations that cancel).
template <class T>
[[nodiscard]] std::optional<dual_quaternion<T>> try_blend(const dual_quaternion<T>* dqs, const T* weights,
                                                          std::size_t count) noexcept {
  dual_quaternion<T> sum;
  if (!detail::aligned_sum(dqs, weights, count, sum)) return std::nullopt;
  return try_normalize(sum);
}

namespace detail {
/// blend() when the sum is empty or outside the comfortable range: try_blend, asserted, the
/// identity when empty.
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH dual_quaternion<T> blend_out_of_range(const dual_quaternion<T>* dqs, const T* weights,
                                                                    std::size_t count) noexcept {
  const auto result = try_blend(dqs, weights, count);
  DUALQ_ASSERT(result.has_value(), "blend: the weighted sum has a zero real part");
  return result ? *result : dual_quaternion<T>::identity();
}
}  // namespace detail

/// DLB (see try_blend). Precondition: the real part of the aligned weighted sum is not zero
/// (asserted; yields the identity if the handler returns). Its fast path renormalizes the sum
/// directly, not through try_blend's std::optional.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> blend(const dual_quaternion<T>* dqs, const T* weights,
                                                           std::size_t count) noexcept {
  dual_quaternion<T> unit;
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
  if constexpr (detail::vector_product<T>) {
    detail::quaternion_lanes<T> real, dual;
    if (detail::aligned_sum_lanes<T, false>(dqs, weights, count, real, dual) && detail::renormalize_lanes_if_comfortable(real, dual, unit))
      return unit;
    return detail::blend_out_of_range(dqs, weights, count);
  }
#endif
  dual_quaternion<T> sum;
  if (detail::aligned_sum(dqs, weights, count, sum) && detail::renormalize_if_comfortable(sum, unit)) return unit;
  return detail::blend_out_of_range(dqs, weights, count);
}

namespace detail {
template <class Q> struct dual_quaternion_scalar {};
template <class T> struct dual_quaternion_scalar<dual_quaternion<T>> { using type = T; };
/// The element type of a contiguous range (std::vector, std::array, a C array, a span).
template <class Range>
using contiguous_element_t = std::remove_cv_t<std::remove_pointer_t<decltype(std::data(std::declval<const Range&>()))>>;
}  // namespace detail

/// DLB of a contiguous range of motions (std::vector, std::array, C array, span) with a range
/// of as many weights (see try_blend). Empty also when the two sizes differ.
template <class DualQuaternions, class Weights,
          class T = typename detail::dual_quaternion_scalar<detail::contiguous_element_t<DualQuaternions>>::type>
[[nodiscard]] std::optional<dual_quaternion<T>> try_blend(const DualQuaternions& dqs, const Weights& weights) noexcept {
  static_assert(std::is_same<detail::contiguous_element_t<Weights>, T>::value,
                "blend: the weights must have the scalar type of the dual quaternions");
  if (std::size(dqs) != std::size(weights)) return std::nullopt;
  return try_blend(std::data(dqs), std::data(weights), std::size(dqs));
}
/// DLB of a contiguous range of motions with a range of weights (see blend). Precondition:
/// equal sizes (asserted; if the handler returns, the shorter size is used).
template <class DualQuaternions, class Weights,
          class T = typename detail::dual_quaternion_scalar<detail::contiguous_element_t<DualQuaternions>>::type>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> blend(const DualQuaternions& dqs, const Weights& weights) noexcept {
  static_assert(std::is_same<detail::contiguous_element_t<Weights>, T>::value,
                "blend: the weights must have the scalar type of the dual quaternions");
  DUALQ_ASSERT(std::size(dqs) == std::size(weights), "blend: as many weights as dual quaternions are needed");
  const std::size_t count = std::size(dqs) < std::size(weights) ? std::size(dqs) : std::size(weights);
  return blend(std::data(dqs), std::data(weights), count);
}

/// DLB of listed motions and weights, e.g. blend({a, b}, {0.25, 0.75}) (see try_blend).
/// Empty also when the two lists differ in length.
template <class T>
[[nodiscard]] std::optional<dual_quaternion<T>> try_blend(
    std::initializer_list<dual_quaternion<T>> dqs,
    std::initializer_list<detail::non_deduced_t<T>> weights) noexcept {
  if (dqs.size() != weights.size()) return std::nullopt;
  return try_blend(dqs.begin(), weights.begin(), dqs.size());
}
/// DLB of listed motions and weights (see blend). Precondition: the lists have equal length
/// (asserted; if the handler returns, the shorter length is used).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> blend(std::initializer_list<dual_quaternion<T>> dqs,
                                                           std::initializer_list<detail::non_deduced_t<T>> weights) noexcept {
  DUALQ_ASSERT(dqs.size() == weights.size(), "blend: as many weights as dual quaternions are needed");
  const std::size_t count = dqs.size() < weights.size() ? dqs.size() : weights.size();
  return blend(dqs.begin(), weights.begin(), count);
}

}  // namespace dualq
