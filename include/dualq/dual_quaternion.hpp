// dualq/dual_quaternion.hpp — dual quaternions q̂ = q0 + ε q1 (Goldman §1.2).
//
// A dual quaternion is a pair of quaternions, or a quaternion with dual-number
// coefficients. The product is Goldman's (1.1):
//   (p0 + ε p1)(q0 + ε q1) = p0 q0 + ε (p0 q1 + p1 q0),   ε² = 0.
// Unit dual quaternions (|q0| = 1, q0·q1 = 0) are the rigid motions; composition reads
// as the book writes it: (b * a) applies a first, then b.
#pragma once

#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>

#include "dual_number.hpp"
#include "elements.hpp"
#include "quaternion.hpp"

namespace dualq {

/// q0 + ε q1: `real` = q0, `dual` = q1. Aggregate, trivially copyable.
template <class T>
struct dual_quaternion {
  quaternion<T> real;
  quaternion<T> dual;

  /// The scalar part q0.w + ε q1.w, a dual number.
  [[nodiscard]] constexpr dual_number<T> scalar() const noexcept { return {real.w, dual.w}; }

  /// The identity motion O.
  [[nodiscard]] static constexpr dual_quaternion identity() noexcept { return {quaternion<T>::identity(), quaternion<T>::zero()}; }
  [[nodiscard]] static constexpr dual_quaternion zero() noexcept { return {quaternion<T>::zero(), quaternion<T>::zero()}; }

  /// The translation by t:  T_t = O + ε t/2                                    (Goldman §1.4.1)
  [[nodiscard]] static constexpr dual_quaternion translation(const vec3<T>& t) noexcept {
    return {quaternion<T>::identity(), quaternion<T>::pure(T(0.5) * t)};
  }
  /// The rotation by `angle` about `axis` through the origin: cos(θ/2) + sin(θ/2) u, with
  /// u = axis/|axis|                                                            (Goldman §1.4.1)
  /// Precondition: axis ≠ 0 (asserted).
  [[nodiscard]] static dual_quaternion rotation(T angle, const vec3<T>& axis) noexcept {
    return {quaternion<T>::rotation(angle, axis), quaternion<T>::zero()};
  }
  /// The rotation by `angle` about the line `axis` (any position; direction need not be unit):
  ///   T_a R T_a* = cos(θ/2) + sin(θ/2)(u + ε a × u) = cos(θ/2) + sin(θ/2) L̂     (Goldman §1.4.2)
  /// with L̂ = (v + ε m)/|v| the unit axis line. Precondition: axis.direction ≠ 0 (asserted).
  [[nodiscard]] static dual_quaternion rotation(T angle, const line<T>& axis) noexcept { return screw(angle, T(0), axis); }
  /// The screw motion: rotation by `angle` about `axis` together with a translation by
  /// `distance` along its unit direction (they commute; Goldman §1.4.3, Chasles):
  ///   S = cos(θ̂/2) + sin(θ̂/2) L̂,  θ̂ = θ + ε d,  L̂ = u + ε m̂ (unit axis line)
  ///   q0 = cos(θ/2) + sin(θ/2) u,  q1 = −(d/2) sin(θ/2) + sin(θ/2) m̂ + (d/2) cos(θ/2) u
  /// Precondition: axis.direction ≠ 0, the axis finite and its unit moment representable
  /// (asserted; yields the identity if the handler returns).
  [[nodiscard]] static dual_quaternion screw(T angle, T distance, const line<T>& axis) noexcept {
    // The unit axis line (try_normalize, rescaled: exact for subnormal and huge directions).
    const auto unit = try_normalize(axis);
    DUALQ_ASSERT(unit.has_value(), "dual_quaternion::screw/rotation: axis line has zero direction");
    if (!unit) return identity();
    const vec3<T> u = unit->direction;
    const vec3<T> m = unit->moment;
    const T c = std::cos(angle / T(2)), s = std::sin(angle / T(2));
    const T half_d = distance / T(2);
    return {quaternion<T>::from_parts(c, s * u),
            quaternion<T>::from_parts(-half_d * s, s * m + (half_d * c) * u)};
  }
  /// The rigid motion x ↦ R x + t (rotate first, then translate):
  ///   T_t R = R + ε (t/2) R                                                    (Goldman §1.4.1)
  /// The product (t/2) R of the pure quaternion t/2 = 0 O + h and R = w O + v is written out
  /// (Goldman §1.2.1 with a zero scalar part): (t/2) R = −h·v O + w h + h × v, 12 products.
  /// Precondition: `rotation_part` is unit.
  [[nodiscard]] static constexpr dual_quaternion from_rotation_translation(const quaternion<T>& rotation_part,
                                                                           const vec3<T>& t) noexcept {
    const vec3<T> h = T(0.5) * t;
    const vec3<T> v = rotation_part.vector();
    return {rotation_part, quaternion<T>::from_parts(-dot(h, v), rotation_part.w * h + cross(h, v))};
  }

  constexpr dual_quaternion& operator+=(const dual_quaternion& b) noexcept {
    real += b.real;
    dual += b.dual;
    return *this;
  }
  constexpr dual_quaternion& operator-=(const dual_quaternion& b) noexcept {
    real -= b.real;
    dual -= b.dual;
    return *this;
  }
  constexpr dual_quaternion& operator*=(T s) noexcept {
    real *= s;
    dual *= s;
    return *this;
  }
};

using dual_quaternionf = dual_quaternion<float>;
using dual_quaterniond = dual_quaternion<double>;

// ---- algebra (Goldman §1.1, 1.2) ---------------------------------------------------------------
template <class T> [[nodiscard]] constexpr dual_quaternion<T> operator+(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept { return {a.real + b.real, a.dual + b.dual}; }
template <class T> [[nodiscard]] constexpr dual_quaternion<T> operator-(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept { return {a.real - b.real, a.dual - b.dual}; }
template <class T> [[nodiscard]] constexpr dual_quaternion<T> operator-(const dual_quaternion<T>& a) noexcept { return {-a.real, -a.dual}; }
template <class T> [[nodiscard]] constexpr dual_quaternion<T> operator*(detail::non_deduced_t<T> s, const dual_quaternion<T>& a) noexcept { return {s * a.real, s * a.dual}; }
template <class T> [[nodiscard]] constexpr dual_quaternion<T> operator*(const dual_quaternion<T>& a, detail::non_deduced_t<T> s) noexcept { return {s * a.real, s * a.dual}; }
/// Division by a real. Precondition: s ≠ 0.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> operator/(const dual_quaternion<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.real / s, a.dual / s}; }
/// (a + bε)(q0 + ε q1) = a q0 + ε (a q1 + b q0); dual numbers are central.
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> operator*(const dual_number<T>& d, const dual_quaternion<T>& q) noexcept {
  return {d.real * q.real, d.real * q.dual + d.dual * q.real};
}
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> operator*(const dual_quaternion<T>& q, const dual_number<T>& d) noexcept { return d * q; }

namespace detail {
// The product in vector registers: a dual quaternion is two 4-lane vectors (w, x, y, z), one
// SSE register per quaternion for float, one AVX register for double. With GCC ≥ 12 or Clang
// (vector extensions and __builtin_shufflevector); float needs SSE2 or NEON, double AVX (its
// 32-byte vectors are not in the SSE2 ABI). The same registers serve renormalize_if_comfortable (below) and
// blend (interpolation.hpp). -DDUALQ_PRODUCT_SCALAR forces the scalar code for all three.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && !defined(DUALQ_PRODUCT_SCALAR)
#if __has_builtin(__builtin_shufflevector) && __has_builtin(__builtin_is_constant_evaluated)
#if defined(__SSE2__) || defined(__ARM_NEON)
#define DUALQ_PRODUCT_VECTOR_FLOAT 1
#endif
#if defined(__AVX__)
#define DUALQ_PRODUCT_VECTOR_DOUBLE 1
#endif
#endif
#endif

#ifdef DUALQ_PRODUCT_VECTOR_FLOAT
constexpr bool vector_product_float = true;
#else
constexpr bool vector_product_float = false;
#endif
#ifdef DUALQ_PRODUCT_VECTOR_DOUBLE
constexpr bool vector_product_double = true;
#else
constexpr bool vector_product_double = false;
#endif
/// Whether T's product (and renormalization, blend) runs on vector registers.
template <class T>
constexpr bool vector_product = (vector_product_float && std::is_same<T, float>::value) ||
                                (vector_product_double && std::is_same<T, double>::value);

#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
template <class T>
struct quaternion_vector {
  typedef T type __attribute__((vector_size(4 * sizeof(T))));
};
template <class T>
using quaternion_lanes = typename quaternion_vector<T>::type;

// Whole-register copies (memcpy, not lane by lane: a dual quaternion carried through a loop
// then stays in two registers instead of eight scalars).
template <class T>
DUALQ_ALWAYS_INLINE quaternion_lanes<T> to_lanes(const quaternion<T>& q) noexcept {
  static_assert(sizeof(quaternion<T>) == sizeof(quaternion_lanes<T>), "quaternion<T> is four packed T");
  quaternion_lanes<T> v;
  std::memcpy(&v, &q, sizeof v);
  return v;
}
template <class T>
DUALQ_ALWAYS_INLINE quaternion<T> from_lanes(const quaternion_lanes<T>& v) noexcept {
  quaternion<T> q;
  std::memcpy(&q, &v, sizeof q);
  return q;
}

/// The Hamilton product a b of Goldman §1.2.1 sorted by the components of a:
///   a b = a.w (bw, bx, by, bz) + a.x (−bx, bw, −bz, by) + a.y (−by, bz, bw, −bx) + a.z (−bz, −by, bx, bw).
/// left_factor holds the four broadcast components of a with those signs, right_factor the
/// three lane permutations of b (in-lane swaps and a half swap: cheap shuffles).
template <class T>
struct left_factor {
  quaternion_lanes<T> w, x, y, z;
  DUALQ_ALWAYS_INLINE explicit left_factor(const quaternion_lanes<T>& a) noexcept
      : w(__builtin_shufflevector(a, a, 0, 0, 0, 0)),
        x(__builtin_shufflevector(a, a, 1, 1, 1, 1) * quaternion_lanes<T>{-1, 1, -1, 1}),
        y(__builtin_shufflevector(a, a, 2, 2, 2, 2) * quaternion_lanes<T>{-1, 1, 1, -1}),
        z(__builtin_shufflevector(a, a, 3, 3, 3, 3) * quaternion_lanes<T>{-1, -1, 1, 1}) {}
};
template <class T>
struct right_factor {
  quaternion_lanes<T> w, x, y, z;
  DUALQ_ALWAYS_INLINE explicit right_factor(const quaternion_lanes<T>& b) noexcept
      : w(b), x(__builtin_shufflevector(b, b, 1, 0, 3, 2)), y(__builtin_shufflevector(b, b, 2, 3, 0, 1)),
        z(__builtin_shufflevector(b, b, 3, 2, 1, 0)) {}
};

/// p q by (1.1) on the vector registers. The real part is summed left to right; the dual part
/// p0 q1 + p1 q0 in pairs (p0.k q1 + p1.k q0 for each component k of a, then a pairwise sum), so
/// that neither q1 (a chain q ← f q) nor p1 (a chain p ← p f) waits for more than 4 dependent
/// multiply-adds: measured in bench/bench_compose (chain_16) for both compilers.
template <class T>
DUALQ_ALWAYS_INLINE dual_quaternion<T> vector_product_of(const dual_quaternion<T>& p, const dual_quaternion<T>& q) noexcept {
  const left_factor<T> a0(to_lanes(p.real)), a1(to_lanes(p.dual));
  const right_factor<T> b0(to_lanes(q.real)), b1(to_lanes(q.dual));
  const quaternion_lanes<T> real = a0.w * b0.w + a0.x * b0.x + a0.y * b0.y + a0.z * b0.z;
  const quaternion_lanes<T> dual =
      ((a0.w * b1.w + a1.w * b0.w) + (a0.x * b1.x + a1.x * b0.x)) + ((a0.y * b1.y + a1.y * b0.y) + (a0.z * b1.z + a1.z * b0.z));
  return {from_lanes<T>(real), from_lanes<T>(dual)};
}
#endif
}  // namespace detail

/// (1.1): (p0 + ε p1)(q0 + ε q1) = p0 q0 + ε (p0 q1 + p1 q0). Applies q first, then p.
/// For float (SSE2/NEON) and double (AVX) outside constant evaluation, the same sums run in
/// vector registers (detail::vector_product_of; equal to the scalar form up to rounding, the
/// order of the additions differs).
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> operator*(const dual_quaternion<T>& p, const dual_quaternion<T>& q) noexcept {
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
  if constexpr (detail::vector_product<T>) {
    if (!__builtin_is_constant_evaluated()) return detail::vector_product_of(p, q);
  }
#endif
  return {p.real * q.real, p.real * q.dual + p.dual * q.real};
}
template <class T> constexpr dual_quaternion<T>& operator*=(dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept { return a = a * b; }

template <class T> [[nodiscard]] constexpr bool operator==(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept { return a.real == b.real && a.dual == b.dual; }
template <class T> [[nodiscard]] constexpr bool operator!=(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept { return !(a == b); }

// ---- the three conjugates (Goldman §1.2.2) -----------------------------------------------------
/// q̂* = q0* + ε q1*: anti-automorphism, (p̂q̂)* = q̂* p̂*. Sandwiches lines; inverse of a unit q̂.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> quaternion_conjugate(const dual_quaternion<T>& q) noexcept { return {conjugate(q.real), conjugate(q.dual)}; }
/// q̂̄ = q0 − ε q1: automorphism, conj(p̂q̂) = p̂̄ q̂̄.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> dual_conjugate(const dual_quaternion<T>& q) noexcept { return {q.real, -q.dual}; }
/// q̂† = q0* − ε q1*: both at once, an anti-automorphism. Sandwiches points and planes.
template <class T> [[nodiscard]] constexpr dual_quaternion<T> combined_conjugate(const dual_quaternion<T>& q) noexcept { return {conjugate(q.real), -conjugate(q.dual)}; }

// ---- dot product, norm, inverse (Goldman §1.2.3) -----------------------------------------------
/// p̂ · q̂ = (p̂ q̂* + q̂ p̂*)/2 = p0·q0 + (p0·q1 + p1·q0) ε, a dual number.
template <class T>
[[nodiscard]] constexpr dual_number<T> dot(const dual_quaternion<T>& p, const dual_quaternion<T>& q) noexcept {
  return {dot(p.real, q.real), dot(p.real, q.dual) + dot(p.dual, q.real)};
}
/// |q̂|² = q̂ q̂* = |q0|² + 2 (q0·q1) ε
template <class T>
[[nodiscard]] constexpr dual_number<T> norm_squared(const dual_quaternion<T>& q) noexcept {
  return {dot(q.real, q.real), T(2) * dot(q.real, q.dual)};
}
namespace detail {
/// The eight components of a dual quaternion, each of type V: V = T for one lane, or a
/// vector of lanes (batch.hpp). Kernels shared by the scalar and batch functions take these.
template <class V>
struct dual_quaternion_values {
  V real_w, real_x, real_y, real_z, dual_w, dual_x, dual_y, dual_z;
};
template <class T>
[[nodiscard]] constexpr dual_quaternion_values<T> values_of(const dual_quaternion<T>& q) noexcept {
  return {q.real.w, q.real.x, q.real.y, q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z};
}
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> from_values(const dual_quaternion_values<T>& v) noexcept {
  return {{v.real_w, v.real_x, v.real_y, v.real_z}, {v.dual_w, v.dual_x, v.dual_y, v.dual_z}};
}
template <class T> [[nodiscard]] bool is_finite(const dual_quaternion<T>& q) noexcept { return is_finite(q.real) && is_finite(q.dual); }
/// The exact power of two nearest above max|q0ᵢ| (0 for q0 = 0, non-finite for a non-finite q0).
template <class T>
[[nodiscard]] T real_part_scale(const dual_quaternion<T>& q) noexcept {
  const T components[4] = {q.real.w, q.real.x, q.real.y, q.real.z};
  return power_of_two_scale(components);
}
/// Whether the direct formulas of the norm, inverse and renormalization are exact to rounding
/// for q with n2 = |q0|², d2 = |q1|²: both in the comfortable range (is_comfortable_square),
/// or q1 = 0 exactly (pure rotations; an underflowed d2 = 0 of a tiny q1 ≠ 0 does not count).
template <class T>
[[nodiscard]] constexpr bool has_comfortable_parts(const dual_quaternion<T>& q, T n2, T d2) noexcept {
  return is_comfortable_square(n2) &&
         (is_comfortable_square(d2) || (d2 == T(0) && q.dual.w == T(0) && q.dual.x == T(0) && q.dual.y == T(0) && q.dual.z == T(0)));
}
/// 2ᵏ q, exact (std::scalbn per component; over- and underflows only if the result does).
template <class T>
[[nodiscard]] quaternion<T> scaled_by_power_of_two(const quaternion<T>& q, int k) noexcept {
  return {std::scalbn(q.w, k), std::scalbn(q.x, k), std::scalbn(q.y, k), std::scalbn(q.z, k)};
}
/// q̂ = 2ʲ q0′ + ε 2ᵏ q1′ with max|q0′ᵢ| and max|q1′ᵢ| in [1, 2) (q1′ = 0 and k = 0 when
/// q1 = 0): the exactly rescaled parts from which the slow paths of the norm, the inverse and
/// the renormalization compute, and then scale back by 2^(k−j), 2^(k−2j), … in one step, so
/// an intermediate never over- or underflows unless the result itself does. `valid` is false
/// when q0 = 0 or q̂ is not finite.
template <class T>
struct rescaled_parts {
  quaternion<T> real, dual;
  int real_exponent, dual_exponent;
  bool valid;
};
template <class T>
[[nodiscard]] rescaled_parts<T> rescale(const dual_quaternion<T>& q) noexcept {
  const T dual_components[4] = {q.dual.w, q.dual.x, q.dual.y, q.dual.z};
  const T real_scale = real_part_scale(q), dual_scale = power_of_two_scale(dual_components);
  if (!is_usable_scale(real_scale) || !(dual_scale <= std::numeric_limits<T>::max()))
    return {quaternion<T>::zero(), quaternion<T>::zero(), 0, 0, false};
  const int j = std::ilogb(real_scale), k = dual_scale > T(0) ? std::ilogb(dual_scale) : 0;
  return {scaled_by_power_of_two(q.real, -j), scaled_by_power_of_two(q.dual, -k), j, k, true};
}
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
/// v₀ + v₁ + v₂ + v₃ in every lane of a 4-lane vector, and of each half of an 8-lane one (two
/// swaps within 128-bit halves, or a half swap, and two adds; no scalar extraction).
template <class V>
[[nodiscard]] DUALQ_ALWAYS_INLINE V lane_sums(V v) noexcept {
  if constexpr (sizeof(V) / sizeof(v[0]) == 8) {
    v += __builtin_shufflevector(v, v, 1, 0, 3, 2, 5, 4, 7, 6);
    return v + __builtin_shufflevector(v, v, 2, 3, 0, 1, 6, 7, 4, 5);
  } else {
    v += __builtin_shufflevector(v, v, 1, 0, 3, 2);
    return v + __builtin_shufflevector(v, v, 2, 3, 0, 1);
  }
}
#endif
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
/// √x in every lane of x = (n, n, n, n) with n positive and normal (the comfortable |q0|²),
/// correctly rounded like std::sqrt: for float on x86 one SQRTPS by the target builtin of GCC
/// and Clang that <immintrin.h> wraps (dualq.hpp does not include it), without std::sqrt's
/// check of the argument for errno and already in every lane; otherwise root (config.hpp) of lane 0.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE quaternion_lanes<T> lane_roots(const quaternion_lanes<T>& x) noexcept {
#if defined(__SSE__) && (defined(__x86_64__) || defined(__i386__))
  if constexpr (std::is_same<T, float>::value) return __builtin_ia32_sqrtps(x);
#endif
  const T r = root(x[0]);
  return quaternion_lanes<T>{r, r, r, r};
}
#endif
/// The fast path of the renormalization (Goldman §1.5.2). When |q0|² and |q1|² pass the range
/// check of has_comfortable_parts, writes
///   n̂ = r q0 + ε r (q1 − k q0),  r = 1/|q0| = 1/√(|q0|²),  k = (q0·q1)/|q0|²,
/// (the dual part orthogonalized against q0, both parts scaled by 1/|q0|) and returns true;
/// otherwise returns false and leaves `unit` as it was. r and k are each one correctly rounded
/// quotient. Both parts are multiplied by the same rounded r, so the translation 2 q1 q0* keeps
/// its length to rounding: dividing the two parts by different rounded values (q0/|q0| and
/// (|q0|² q1 − (q0·q1) q0)/(|q0|² |q0|)) was measured to drift a chain renormalized at every
/// step ten times faster (tests/test_drift.cpp). In the comfortable range no intermediate
/// over- or underflows.
template <class T>
[[nodiscard]] bool renormalize_if_comfortable(const dual_quaternion<T>& q, dual_quaternion<T>& unit) noexcept;
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
/// has_comfortable_parts for a dual part in a register, out of line: the kernel below calls
/// it only when its vector check fails, and its dual part stays in a register rather than
/// being stored for a call that almost never happens.
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH bool has_comfortable_lanes(T n2, T d2, quaternion_lanes<T> dual) noexcept {
  return has_comfortable_parts(dual_quaternion<T>{quaternion<T>::zero(), from_lanes<T>(dual)}, n2, d2);
}
/// renormalize_if_comfortable of q0 + ε q1 given as whole registers (its vector path; blend
/// passes its sums without storing them as a dual_quaternion first, which compilers copy
/// through memory): |q0|², |q1|² and q0·q1 by in-register lane sums, the range check on them
/// by one pair of vector compares, one square root, and r and k by one division of two lanes
/// (by two of four lanes for float with AVX), then n̂ on whole registers.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool renormalize_lanes_if_comfortable(const quaternion_lanes<T>& real, const quaternion_lanes<T>& dual,
                                                                        dual_quaternion<T>& unit) noexcept {
  using lanes = quaternion_lanes<T>;
  lanes n2, d2;      // |q0|², |q1|² in every lane
  bool comfortable;  // both is_comfortable_square, by one pair of vector compares
  constexpr T limit = comfortable_square_limit<T>();
#if defined(__AVX__)
  typedef T eight_lanes __attribute__((vector_size(8 * sizeof(T))));
  if constexpr (std::is_same<T, float>::value) {
    // q0 and q1 squared in one 8-lane register, summed per half. Joined from the two
    // registers, not copied from memory: a q̂ just computed (blend's sum) sits in two 16-byte
    // halves, and one 32-byte load of two 16-byte stores stalls store forwarding.
    const eight_lanes both = __builtin_shufflevector(real, dual, 0, 1, 2, 3, 4, 5, 6, 7);
    const eight_lanes squares = lane_sums(both * both);
    n2 = __builtin_shufflevector(squares, squares, 0, 1, 2, 3);
    d2 = __builtin_shufflevector(squares, squares, 4, 5, 6, 7);
    const auto in_range = (squares >= T(1) / limit) & (squares <= limit);
    // Lanes 0 and 4 by one VMOVMSKPS (the target builtin <immintrin.h> wraps), not two
    // extractions.
    eight_lanes mask;
    std::memcpy(&mask, &in_range, sizeof mask);
    comfortable = (__builtin_ia32_movmskps256(mask) & 0x11) == 0x11;
  } else
#endif
  {
    // |q0|² and |q1|² summed side by side: pairs = (r0+r1, d0+d1, r2+r3, d2+d3) of the
    // squares (in-lane interleaves), then both = (|q0|², |q1|², |q0|², |q1|²).
    const lanes real_squares = real * real, dual_squares = dual * dual;
    const lanes pairs = __builtin_shufflevector(real_squares, dual_squares, 0, 4, 2, 6) +
                        __builtin_shufflevector(real_squares, dual_squares, 1, 5, 3, 7);
    const lanes both = pairs + __builtin_shufflevector(pairs, pairs, 2, 3, 0, 1);
    n2 = __builtin_shufflevector(both, both, 0, 0, 0, 0);
    d2 = __builtin_shufflevector(both, both, 1, 1, 1, 1);
    const auto in_range = (both >= T(1) / limit) & (both <= limit);
#if defined(__SSE__) && (defined(__x86_64__) || defined(__i386__))
    // Lanes 0 and 1 by one MOVMSKPS / VMOVMSKPD (the target builtins <immintrin.h> wraps).
    lanes mask;
    std::memcpy(&mask, &in_range, sizeof mask);
    if constexpr (std::is_same<T, float>::value) comfortable = (__builtin_ia32_movmskps(mask) & 0x3) == 0x3;
    else comfortable = (__builtin_ia32_movmskpd256(mask) & 0x3) == 0x3;
#else
    comfortable = in_range[0] & in_range[1];
#endif
  }
  // Otherwise the exact q1 = 0 of has_comfortable_parts (pure rotations), or the slow path.
  if (!comfortable && !has_comfortable_lanes(n2[0], d2[0], dual)) return false;
  // r = 1/|q0| and k = (q0·q1)/|q0|², each correctly rounded, then n̂ on whole registers.
  // n2 comfortable: positive and normal, so no root needs errno (see lane_roots).
  const lanes dots = lane_sums(real * dual);
  lanes inverse, k;  // r and k in every lane
#if defined(__AVX__)
  if constexpr (std::is_same<T, float>::value) {
    // Two 4-lane divisions: k waits only for |q0|², and r's chain (sum, root, division) has
    // no join or split of an 8-lane quotient (one 8-lane division of the joined numerators and
    // divisors, measured slower: the chain is the limit, not the divider).
    const lanes ones = {T(1), T(1), T(1), T(1)};
    inverse = ones / lane_roots<T>(n2);
    k = dots / n2;
    // One 8-lane value, copied out whole (the caller's 32-byte copy of two 16-byte stores
    // would not be forwarded).
    const eight_lanes result = __builtin_shufflevector(inverse * real, inverse * (dual - k * real), 0, 1, 2, 3, 4, 5, 6, 7);
    std::memcpy(&unit, &result, sizeof unit);
    return true;
  } else
#endif
  {
    // One division of two lanes (the values of two scalar divisions, for half the divider
    // time; two scalar divisions measured slower for double, whose loop the divider limits).
    typedef T pair __attribute__((vector_size(2 * sizeof(T))));
    pair divisors;  // (|q0|, |q0|²)
#if defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__))
    // For double one SQRTSD of (n2, n2): (√n2, n2), the upper lane passed through.
    if constexpr (std::is_same<T, double>::value) divisors = __builtin_ia32_sqrtsd(__builtin_shufflevector(n2, n2, 0, 1));
    else
#endif
      divisors = pair{lane_roots<T>(n2)[0], n2[0]};
    const pair quotients = pair{T(1), dots[0]} / divisors;
    inverse = __builtin_shufflevector(quotients, quotients, 0, 0, 0, 0);
    k = __builtin_shufflevector(quotients, quotients, 1, 1, 1, 1);
  }
  unit = {from_lanes<T>(inverse * real), from_lanes<T>(inverse * (dual - k * real))};
  return true;
}
#endif
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool renormalize_if_comfortable(const dual_quaternion<T>& q, dual_quaternion<T>& unit) noexcept {
#if defined(DUALQ_PRODUCT_VECTOR_FLOAT) || defined(DUALQ_PRODUCT_VECTOR_DOUBLE)
  if constexpr (vector_product<T>) return renormalize_lanes_if_comfortable(to_lanes(q.real), to_lanes(q.dual), unit);
#endif
  const T n2 = dot(q.real, q.real);
  if (!has_comfortable_parts(q, n2, dot(q.dual, q.dual))) return false;
  const T inverse = T(1) / root(n2), k = dot(q.real, q.dual) / n2;
  unit = {inverse * q.real, inverse * (q.dual - k * q.real)};
  return true;
}
/// q̂/|q̂| from the rescaled parts: n̂ = n0′ + ε 2^(k−j) n1′ with n0′ + ε n1′ the
/// renormalization of q0′ + ε q1′. Empty when q0 = 0, q̂ is not finite, or the dual part is
/// beyond the range of T. The slow path of try_normalize and of normalize(batch).
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH std::optional<dual_quaternion<T>> rescaled_normalize(const dual_quaternion<T>& q) noexcept {
  const rescaled_parts<T> r = rescale(q);
  dual_quaternion<T> unit_sized;  // max|q0′ᵢ|, max|q1′ᵢ| in [1, 2) (or q1′ = 0): comfortable
  if (!r.valid || !renormalize_if_comfortable(dual_quaternion<T>{r.real, r.dual}, unit_sized)) return std::nullopt;
  const dual_quaternion<T> result{unit_sized.real, scaled_by_power_of_two(unit_sized.dual, r.dual_exponent - r.real_exponent)};
  if (!is_finite(result)) return std::nullopt;
  return result;
}
}  // namespace detail

/// |q̂| = |q0| + (q0·q1)/|q0| ε, or empty when q0 = 0 (or q̂ is not finite, or the result
/// is not representable). Outside the comfortable range (see detail::has_comfortable_parts) it is
/// computed on exactly rescaled parts: |q̂| = 2ʲ |q0′| + ε 2ᵏ (q0′·q1′)/|q0′|.
template <class T>
[[nodiscard]] std::optional<dual_number<T>> try_norm(const dual_quaternion<T>& q) noexcept {
  const T n2 = dot(q.real, q.real);
  if (detail::has_comfortable_parts(q, n2, dot(q.dual, q.dual))) {
    const T n = std::sqrt(n2);
    return dual_number<T>{n, dot(q.real, q.dual) / n};
  }
  const detail::rescaled_parts<T> r = detail::rescale(q);
  if (!r.valid) return std::nullopt;
  const T n = std::sqrt(dot(r.real, r.real));  // |q0′|
  const dual_number<T> result{std::scalbn(n, r.real_exponent), std::scalbn(dot(r.real, r.dual) / n, r.dual_exponent)};
  if (!std::isfinite(result.real) || !std::isfinite(result.dual)) return std::nullopt;
  return result;
}
/// |q̂| = |q0| + (q0·q1)/|q0| ε. Precondition: q0 ≠ 0 (asserted; yields {0, 0} otherwise).
template <class T>
[[nodiscard]] dual_number<T> norm(const dual_quaternion<T>& q) noexcept {
  const auto result = try_norm(q);
  DUALQ_ASSERT(result.has_value(), "norm(dual_quaternion): real part is zero");
  return result ? *result : dual_number<T>{T(0), T(0)};
}

/// q̂⁻¹ = q0⁻¹ − ε q0⁻¹ q1 q0⁻¹ = q̂*/|q̂|², or empty when q0 = 0 (then every product has
/// zero real part and no inverse exists), q̂ is not finite, or the inverse is not
/// representable. Outside the comfortable range (see detail::has_comfortable_parts) it is computed
/// on exactly rescaled parts: q̂⁻¹ = 2⁻ʲ q0′⁻¹ − ε 2^(k−2j) q0′⁻¹ q1′ q0′⁻¹.
template <class T>
[[nodiscard]] constexpr std::optional<dual_quaternion<T>> try_inverse(const dual_quaternion<T>& q) noexcept {
  const T n2 = norm_squared(q.real);
  if (detail::has_comfortable_parts(q, n2, norm_squared(q.dual))) {
    const quaternion<T> inverse_real = conjugate(q.real) / n2;
    return dual_quaternion<T>{inverse_real, -(inverse_real * q.dual * inverse_real)};
  }
  const detail::rescaled_parts<T> r = detail::rescale(q);
  if (!r.valid) return std::nullopt;
  const quaternion<T> inverse_real = conjugate(r.real) / norm_squared(r.real);  // q0′⁻¹
  const dual_quaternion<T> result{
      detail::scaled_by_power_of_two(inverse_real, -r.real_exponent),
      detail::scaled_by_power_of_two(-(inverse_real * r.dual * inverse_real), r.dual_exponent - 2 * r.real_exponent)};
  if (!detail::is_finite(result)) return std::nullopt;
  return result;
}
/// q̂⁻¹ = q0⁻¹ − ε q0⁻¹ q1 q0⁻¹. For a unit q̂ prefer quaternion_conjugate (equal, cheaper).
/// Precondition: q0 ≠ 0 (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> inverse(const dual_quaternion<T>& q) noexcept {
  const auto result = try_inverse(q);
  DUALQ_ASSERT(result.has_value(), "inverse(dual_quaternion): real part is zero");
  return result ? *result : dual_quaternion<T>::zero();
}

namespace detail {
/// is_unit's second condition for a huge (or non-finite) q1: compare q0·(q1/s) with tol·|q1/s|
/// for the exact power of two s ≤ max|q1ᵢ|, so that neither the dot product nor |q1| overflows.
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH bool is_orthogonal_to_huge_dual(const dual_quaternion<T>& q, T tolerance) noexcept {
  const T components[4] = {q.dual.w, q.dual.x, q.dual.y, q.dual.z};
  const T scale = detail::power_of_two_scale(components);
  if (!detail::is_usable_scale(scale)) return false;
  const quaternion<T> unit_sized = q.dual / scale;
  return std::fabs(dot(q.real, unit_sized)) <= tolerance * norm(unit_sized);
}
}  // namespace detail
/// q̂ q̂* = 1 within `tolerance`: | |q0|² − 1 | ≤ 2 tol and |q0·q1| ≤ tol · max(1, |q1|).
/// The second condition scales with the dual part: a motion with translation t has
/// |q1| = |t|/2, and rounding leaves q0·q1 ≈ ε |q1|, so an absolute bound would reject
/// correctly rounded motions with large translations. It compares squares only where they
/// cannot overflow (|q1|² ≤ 2^(e/2)); beyond, q1 is divided by an exact power of two first.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool is_unit(const dual_quaternion<T>& q, T tolerance = default_tolerance<T>) noexcept {
  if (!(std::fabs(dot(q.real, q.real) - T(1)) <= T(2) * tolerance)) return false;
  const T orthogonality = dot(q.real, q.dual);
  const T dual_size_squared = dot(q.dual, q.dual);
  // Here |q1|² is finite (a NaN fails the comparison): max(1, |q1|²) by one MAXSS/MAXSD.
  if (dual_size_squared <= detail::comfortable_square_limit<T>())
    return orthogonality * orthogonality <= tolerance * tolerance * detail::larger(dual_size_squared, T(1));
  return detail::is_orthogonal_to_huge_dual(q, tolerance);
}

// ---- renormalization (Goldman §1.5.2) ----------------------------------------------------------
/// n̂ = q̂/|q̂| = q0/|q0| + ε (q1/|q0| − q0 (q0·q1)/|q0|³), or empty when q0 = 0, q̂ is not
/// finite, or n̂ is not representable (a dual part |q1|/|q0| beyond the range of T). n̂ is
/// unit, renormalization is idempotent, and n̂ moves points and planes exactly as q̂ does
/// (q̂ X q̂† = |q0|² n̂ X n̂†). It is not the Euclidean-nearest unit dual quaternion of R⁸
/// (Goldman, §1.5.2); it is the one with the same action. Fast path: the direct formula,
/// taken when |q0|² and |q1|² pass one cheap range check (detail::has_comfortable_parts); every
/// other finite q̂ with q0 ≠ 0 is renormalized on exactly rescaled parts
/// (detail::rescaled_normalize), so the result is exact to rounding wherever it exists.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE std::optional<dual_quaternion<T>> try_normalize(const dual_quaternion<T>& q) noexcept {
  dual_quaternion<T> unit;
  if (detail::renormalize_if_comfortable(q, unit)) return unit;
  return detail::rescaled_normalize(q);
}
namespace detail {
/// normalize() outside the comfortable range: rescaled, asserted, the identity when empty.
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH dual_quaternion<T> rescaled_normalize_or_identity(const dual_quaternion<T>& q) noexcept {
  const auto result = rescaled_normalize(q);
  DUALQ_ASSERT(result.has_value(), "normalize(dual_quaternion): real part is zero");
  return result ? *result : dual_quaternion<T>::identity();
}
}  // namespace detail
/// The renormalized q̂/|q̂| (see try_normalize). Precondition: q0 ≠ 0, q̂ finite (asserted;
/// yields the identity if the handler returns). Its fast path returns the value directly
/// rather than through try_normalize's std::optional, which compilers copy through memory.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> normalize(const dual_quaternion<T>& q) noexcept {
  dual_quaternion<T> unit;
  if (detail::renormalize_if_comfortable(q, unit)) return unit;
  return detail::rescaled_normalize_or_identity(q);
}

// ---- the parts of a rigid motion (Goldman §1.4.1) ----------------------------------------------
/// The rotation q0 of the motion x ↦ R x + t represented by the unit q̂ = T_t R.
template <class T> [[nodiscard]] constexpr quaternion<T> rotation_part(const dual_quaternion<T>& q) noexcept { return q.real; }
/// The translation t = 2 vec(q1 q0*) of the motion x ↦ R x + t. Precondition: q̂ unit.
template <class T>
[[nodiscard]] constexpr vec3<T> translation_part(const dual_quaternion<T>& q) noexcept {
  return T(2) * (q.dual * conjugate(q.real)).vector();
}

}  // namespace dualq
