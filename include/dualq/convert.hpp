// dualq/convert.hpp — dual quaternions ↔ 4x4 matrices, and the matrices of a rigid motion on
// planes (4x4) and on lines (6x6 Plücker) (Goldman §1.9.2).
//
//   to_mat4(q)             [[R, t], [0, 1]],  R = to_mat3(q0),  t = 2 vec(q1 q0*)
//   from_mat4(m, tol)      q0 = Shepperd(R) (scalar ≥ 0),  q1 = ½ t q0;  precondition: m rigid
//                          (asserted; the identity if the handler returns)
//   try_from_mat4(m, tol)  the same as std::optional, empty if m is not rigid (or not finite)
//   from_rigid_mat4(m)     the same row of Shepperd's method without the check, normalized by
//                          2 √Kₖₖ (GLM's way): for matrices known to be rigid
//   to_plane_mat4(q)       M^{−T} = [[R, 0], [−tᵀ R, 1]]          acts on (N; d)
//   to_line_mat6(q)        [[R, 0], [[t]× R, R]]                   acts on (v; m)
//
// Matrices are column-major and act on column vectors, like GLM (matrix.hpp): a point is
// (p; 1), a vector (v; 0), a mass-point (m p; m), a plane (N; d) with N·x + d = 0, a line
// (v; m) with m = p × v. Goldman's printed matrices (row vectors) are the transposes.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

#include "config.hpp"
#include "dual_quaternion.hpp"
#include "elements.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

// is_rigid's vector path (detail::is_rigid_vector): GCC ≥ 12 and Clang generic vectors with
// __builtin_shufflevector; -DDUALQ_CONVERT_PORTABLE forces the scalar detail::is_rigid_portable.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && !defined(DUALQ_CONVERT_PORTABLE)
#if __has_builtin(__builtin_shufflevector)
#define DUALQ_CONVERT_VECTOR 1
#endif
#endif

namespace dualq {

/// The 4x4 matrix of the rigid motion x ↦ R x + t of a unit dual quaternion (Goldman §1.9.2):
///   [[R, t], [0, 0, 0, 1]],  R = to_mat3(q0),  t = 2 vec(q1 q0*)
/// Column-major like GLM: to_glm(to_mat4(q)) is glm::translate(t) * glm::mat4_cast(q0).
/// q̂ and −q̂ give the same matrix.
/// Precondition: q̂ is unit (asserted in debug builds; if the handler returns, the same
/// formula is evaluated on the non-unit q̂, whose 3x3 block is then not orthogonal —
/// normalize first).
template <class T>
[[nodiscard]] mat4<T> to_mat4(const dual_quaternion<T>& q) noexcept {
  DUALQ_ASSERT(is_unit(q), "to_mat4: the dual quaternion is not unit; normalize it first");
  const mat3<T> r = to_mat3(q.real);
  const vec3<T> t = translation_part(q);
  mat4<T> m = mat4<T>::identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) m(i, j) = r(i, j);
  m(0, 3) = t.x;
  m(1, 3) = t.y;
  m(2, 3) = t.z;
  return m;
}

/// The upper-left 3x3 block of a 4x4 matrix.
template <class T>
[[nodiscard]] constexpr mat3<T> linear_block(const mat4<T>& m) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}
/// The translation column (m(0,3), m(1,3), m(2,3)) of a 4x4 matrix.
template <class T>
[[nodiscard]] constexpr vec3<T> translation_column(const mat4<T>& m) noexcept { return {m(0, 3), m(1, 3), m(2, 3)}; }

namespace detail {
/// is_rigid in plain scalar code (every compiler, and the reference of the vector path
/// below): the deviations go into one maximum, and into one sum that is NaN as soon as an
/// entry is not finite (t − t is 0 for a finite t). About 40 flops.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool is_rigid_portable(const mat4<T>& m, T tolerance) noexcept {
  const vec3<T> c0{m(0, 0), m(1, 0), m(2, 0)}, c1{m(0, 1), m(1, 1), m(2, 1)}, c2{m(0, 2), m(1, 2), m(2, 2)};
  const vec3<T> t = translation_column(m);
  const T g00 = dot(c0, c0) - T(1), g11 = dot(c1, c1) - T(1), g01 = dot(c0, c1);
  const vec3<T> e = cross(c0, c1) - c2;
  const T corner = m(3, 3) - T(1);
  const T largest = larger(larger(larger(std::fabs(g00), std::fabs(g11)), larger(std::fabs(g01), std::fabs(corner))),
                           larger(larger(larger(std::fabs(e.x), std::fabs(e.y)), std::fabs(e.z)),
                                  larger(larger(std::fabs(m(3, 0)), std::fabs(m(3, 1))), std::fabs(m(3, 2)))));
  const T sum = ((g00 + g11) + (g01 + corner)) + ((e.x + e.y) + e.z) + ((m(3, 0) + m(3, 1)) + m(3, 2)) +
                ((t.x - t.x) + (t.y - t.y) + (t.z - t.z));
  return largest <= tolerance && sum == sum;
}

#ifdef DUALQ_CONVERT_VECTOR
/// True when every lane of the comparison mask `ok` (4 lanes of −1 or 0) is −1: the mask's
/// bytes as 64-bit words (no intrinsic: convert.hpp keeps <immintrin.h> out of dualq.hpp).
template <class Mask>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool all_lanes(const Mask& ok) noexcept {
  unsigned long long word[sizeof ok / 8];
  std::memcpy(word, &ok, sizeof word);
  unsigned long long all = ~0ull;
  for (unsigned long long w : word) all &= w;
  return all == ~0ull;
}
/// The same check on the four columns as vectors of 4 lanes (GCC ≥ 12 and Clang generic
/// vectors: one SSE register per float column, one AVX register per double column; about
/// 45 instructions instead of 75). Lane i of a column is row i, so lane-wise products of
/// columns are the terms of their dot products and a 4x4 transpose turns the terms of
///   c0·c0, c1·c1, c0·c1, Σ(tᵢ − tᵢ)
/// into one vector of sums g. The cross product is lane-wise on rotated columns,
///   e = c0.yzx c1.zxy − c0.zxy c1.yzx − c2,
/// whose lane 3 (m30 m31 − m30 m31 − m32) is finite unless m30, m31 or m32 is not. Each
/// vector is compared with a vector of bounds (±∞ where a lane only has to be no NaN: a
/// NaN fails every comparison), so the answers are those of is_rigid_portable (up to the
/// rounding of the deviations, whose sums are associated alike):
///   |g| ≤ (tol, tol, tol, tol)         g00, g11, g01; lane 3 NaN iff t is not finite
///   |e| ≤ (tol, tol, tol, ∞)           c0 × c1 − c2; lane 3 NaN iff m30, m31, m32 not finite
///   lane 3 of max(|c0|, |c1|, |c2|, |c3 − (0,0,0,1)|) ≤ tol   the bottom row (lanes 0-2 ≤ ∞)
/// A NaN or ±∞ in R makes g or e NaN or infinite. In the last maximum larger() returns its
/// second operand when either is NaN, and |m33 − 1| is the second operand at both levels, so
/// a NaN m33 reaches the comparison.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool is_rigid_vector(const mat4<T>& m, T tolerance) noexcept {
  typedef T V __attribute__((vector_size(4 * sizeof(T))));
  V c0, c1, c2, c3;
  std::memcpy(&c0, m.data + 0, sizeof c0);
  std::memcpy(&c1, m.data + 4, sizeof c1);
  std::memcpy(&c2, m.data + 8, sizeof c2);
  std::memcpy(&c3, m.data + 12, sizeof c3);
  // Dot-product terms, transposed: lane j of r_i is term i of dot product j.
  const V xx = c0 * c0, yy = c1 * c1, xy = c0 * c1, tt = c3 - c3;
  V sums;  // (t0 + t1) + t2 of each: lane j of sums is dot product j
  if constexpr (sizeof(T) == 8) {
    // double (AVX): shuffles within 128-bit halves and two half swaps. Lane 3 (the bottom
    // row) is replaced by +0 first, so that (t0 + t1) + (t2 + 0) is exactly (t0 + t1) + t2:
    // by a bitwise and (one instruction; a shuffle with a zero vector became three in g++ 12).
    typedef long long L __attribute__((vector_size(32)));
    const auto first_three = [](const V& v) {
      L bits;
      std::memcpy(&bits, &v, sizeof bits);
      bits &= L{-1, -1, -1, 0};
      V r;
      std::memcpy(&r, &bits, sizeof r);
      return r;
    };
    const V xx3 = first_three(xx), yy3 = first_three(yy), xy3 = first_three(xy), tt3 = first_three(tt);
    const V u0 = __builtin_shufflevector(xx3, yy3, 0, 4, 2, 6) + __builtin_shufflevector(xx3, yy3, 1, 5, 3, 7);
    const V u1 = __builtin_shufflevector(xy3, tt3, 0, 4, 2, 6) + __builtin_shufflevector(xy3, tt3, 1, 5, 3, 7);
    sums = __builtin_shufflevector(u0, u1, 0, 1, 4, 5) + __builtin_shufflevector(u0, u1, 2, 3, 6, 7);
  } else {
    const V lo0 = __builtin_shufflevector(xx, yy, 0, 4, 1, 5), lo1 = __builtin_shufflevector(xy, tt, 0, 4, 1, 5);
    const V hi0 = __builtin_shufflevector(xx, yy, 2, 6, 3, 7), hi1 = __builtin_shufflevector(xy, tt, 2, 6, 3, 7);
    const V r0 = __builtin_shufflevector(lo0, lo1, 0, 1, 4, 5), r1 = __builtin_shufflevector(lo0, lo1, 2, 3, 6, 7);
    const V r2 = __builtin_shufflevector(hi0, hi1, 0, 1, 4, 5);
    sums = (r0 + r1) + r2;
  }
  const V g = sums - V{T(1), T(1), T(0), T(0)};
  const V e = __builtin_shufflevector(c0, c0, 1, 2, 0, 3) * __builtin_shufflevector(c1, c1, 2, 0, 1, 3) -
              __builtin_shufflevector(c0, c0, 2, 0, 1, 3) * __builtin_shufflevector(c1, c1, 1, 2, 0, 3) - c2;
  const V corner = c3 - V{T(0), T(0), T(0), T(1)};
  V ag, ae, a0, a1, a2, a3;
  for (int i = 0; i < 4; ++i) {
    ag[i] = std::fabs(g[i]);
    ae[i] = std::fabs(e[i]);
    a0[i] = std::fabs(c0[i]);
    a1[i] = std::fabs(c1[i]);
    a2[i] = std::fabs(c2[i]);
    a3[i] = std::fabs(corner[i]);
  }
  // larger() lane by lane (b when either is NaN), |m33 − 1| the second operand at both levels.
  const V a01 = a0 > a1 ? a0 : a1, a23 = a2 > a3 ? a2 : a3;
  const V bottom = a01 > a23 ? a01 : a23;
  constexpr T inf = std::numeric_limits<T>::infinity();
  const auto ok = (ag <= tolerance) & (ae <= V{tolerance, tolerance, tolerance, inf}) & (bottom <= V{inf, inf, inf, tolerance});
  return all_lanes(ok);
}
#endif
}  // namespace detail

/// True when m is a rigid motion [[R, t], [0, 1]] within `tolerance` (absolute, entrywise),
/// R = [c0 c1 c2] by columns:
///   the bottom row is (0, 0, 0, 1),
///   c0, c1 are orthonormal: | |c0|² − 1 |, | |c1|² − 1 |, |c0·c1| ≤ tolerance,
///   c2 = c0 × c1 entrywise within tolerance (then c2 is unit and orthogonal to c0, c1 to first
///   order, and det R = c2·(c0 × c1) ≈ +1: R is a rotation),
///   every entry is finite (a NaN fails at every tolerance, ±∞ at every finite one).
/// Scalings, shears, reflections (c0 × c1 = −c2), projective rows and NaN or infinite entries
/// fail. About 40 flops and no branch. With GCC ≥ 12 and Clang, for float (and for double
/// with AVX) they run on the columns as 4-lane vectors (detail::is_rigid_vector, about 45
/// instructions); elsewhere, or with -DDUALQ_CONVERT_PORTABLE, as scalar code
/// (detail::is_rigid_portable, about 75 instructions). Both give the same answers up to the
/// rounding of the deviations (tests/test_convert.cpp compares them).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool is_rigid(const mat4<T>& m, T tolerance = default_tolerance<T>) noexcept {
#ifdef DUALQ_CONVERT_VECTOR
  if constexpr (std::is_same<T, float>::value) return detail::is_rigid_vector(m, tolerance);
#ifdef __AVX__
  if constexpr (std::is_same<T, double>::value) return detail::is_rigid_vector(m, tolerance);
#endif
#endif
  return detail::is_rigid_portable(m, tolerance);
}

namespace detail {
/// q0 = scale · row, q1 = ½ t q0 for m = [[R, t], [0, 1]]: from_rotation_translation(q0, t)
/// (Goldman §1.4.1, 1.9.2). With DUALQ_CONVERT_VECTOR (float; double with AVX) the
/// product (t/2) q0 of the pure quaternion t/2 = (0, h) is evaluated on 4-lane vectors,
///   (t/2) q0 = σ ⊙ (h.xxyz ⊙ q0.xwww + h.yyzx ⊙ q0.yzxy) − h.zzxy ⊙ q0.zyzx,  σ = (−1, 1, 1, 1)
/// (lane 0 is −h·v, lanes 1-3 are w h + h × v), equal to the scalar formula up to rounding.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> motion_from_row(const quaternion<T>& row, T scale, const mat4<T>& m) noexcept {
#ifdef DUALQ_CONVERT_VECTOR
#ifdef __AVX__
  constexpr bool vector = std::is_same<T, float>::value || std::is_same<T, double>::value;
#else
  constexpr bool vector = std::is_same<T, float>::value;
#endif
  if constexpr (vector) {
    typedef T V __attribute__((vector_size(4 * sizeof(T))));
    const V q = V{row.w, row.x, row.y, row.z} * scale;
    V c3;
    std::memcpy(&c3, m.data + 12, sizeof c3);
    const V h = c3 * T(0.5);  // (h, m33 / 2): lane 3 is never used
    const V sum = __builtin_shufflevector(h, h, 0, 0, 1, 2) * __builtin_shufflevector(q, q, 1, 0, 0, 0) +
                  __builtin_shufflevector(h, h, 1, 1, 2, 0) * __builtin_shufflevector(q, q, 2, 3, 1, 2);
    const V dual = sum * V{T(-1), T(1), T(1), T(1)} -
                   __builtin_shufflevector(h, h, 2, 2, 0, 1) * __builtin_shufflevector(q, q, 3, 2, 3, 1);
    dual_quaternion<T> r;
    if constexpr (sizeof(T) == 8) {
      // double: one 8-lane value (real, dual); as two halves GCC merged from_mat4's two
      // results through four 16-byte copies (measured slower).
      typedef T W __attribute__((vector_size(8 * sizeof(T))));
      const W both = __builtin_shufflevector(q, dual, 0, 1, 2, 3, 4, 5, 6, 7);
      static_assert(sizeof r == sizeof both, "motion_from_row: dual_quaternion is 8 packed scalars");
      std::memcpy(&r, &both, sizeof r);
    } else {
      // float: the two halves (one 8-lane value is stored and reloaded through integer
      // registers at from_mat4's merge: measured slower).
      std::memcpy(&r.real, &q, sizeof q);
      std::memcpy(&r.dual, &dual, sizeof dual);
    }
    return r;
  }
#endif
  return dual_quaternion<T>::from_rotation_translation(scale * row, translation_column(m));
}

/// q0 = Shepperd(R), q1 = ½ t q0 for m = [[R, t], [0, 1]] (Goldman §1.9.2), no check: q0 =
/// from_mat3(R), unit to rounding for every finite R (Shepperd's row is normalized).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> shepperd_motion(const mat4<T>& m) noexcept {
  const shepperd_row<T> k = shepperd_select(linear_block(m));
  return motion_from_row(k.row, unit_scale(k), m);
}
}  // namespace detail

/// The unit dual quaternion of the rigid motion m = [[R, t], [0, 1]] (Goldman §1.9.2):
///   q0 = Shepperd(R) (the representative with scalar part ≥ 0, unit to rounding),  q1 = ½ t q0
/// or empty when m is not rigid within `tolerance` (is_rigid: scalings, shears, reflections,
/// projective rows, and every matrix with a NaN or infinite entry). Never engaged with a
/// non-finite value. Round trips with to_mat4 are exact up to rounding and the sign of q̂,
/// 180° rotations included. The check (is_rigid) costs about 45 vector instructions and one
/// predictable branch.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE std::optional<dual_quaternion<T>> try_from_mat4(const mat4<T>& m, T tolerance = default_tolerance<T>) noexcept {
  if (!is_rigid(m, tolerance)) return std::nullopt;
  return detail::shepperd_motion(m);
}

namespace detail {
/// from_mat4 of a matrix that failed is_rigid: asserted, then the identity matrix, which the
/// conversion turns into the identity exactly (out of line, and a choice of input rather than
/// of result: choosing between two converted results went through memory, measured slower).
template <class T>
[[nodiscard]] DUALQ_SLOW_PATH const mat4<T>& identity_for_non_rigid() noexcept {
  DUALQ_ASSERT(false, "from_mat4: the matrix is not a rigid motion (use try_from_mat4)");
  static const mat4<T> identity = mat4<T>::identity();
  return identity;
}
}  // namespace detail
/// The unit dual quaternion of the rigid motion m = [[R, t], [0, 1]] (Goldman §1.9.2), the same
/// as *try_from_mat4(m, tolerance).
/// Precondition: m is rigid within `tolerance` (see is_rigid). Checked in every build (the check
/// is the cheap is_rigid) and reported by DUALQ_ASSERT; if the handler returns (or assertions
/// are off), a non-rigid m gives the identity, never a meaningless or NaN result. For matrices
/// of unknown origin use try_from_mat4; for matrices known to be rigid, from_rigid_mat4 skips
/// the check.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> from_mat4(const mat4<T>& m, T tolerance = default_tolerance<T>) noexcept {
  return detail::shepperd_motion(is_rigid(m, tolerance) ? m : detail::identity_for_non_rigid<T>());
}

/// The unchecked fast path: the unit dual quaternion of a matrix the caller KNOWS is rigid,
/// without the rigidity check of from_mat4 (Goldman §1.9.2): the same row Kₖ of 4 q qᵀ as
/// from_mat4 (detail::shepperd_select), normalized as GLM's dualquat_cast does, by the square
/// root of its diagonal entry alone (|Kₖ| = 4|qₖ| = 2 √Kₖₖ for a rotation):
///   q0 = ± Kₖ / (2 √Kₖₖ) (scalar part ≥ 0),  q1 = ½ t q0.
/// So q0 is unit to the orthonormality of R (|q0| − 1 = O(|RᵀR − I|)), not to rounding as
/// from_mat4's; on a rigid m the two agree to that order (to rounding for a matrix orthonormal
/// to rounding, such as to_mat4's). Cheaper than GLM's dualquat_cast (docs/benchmarks.md).
/// For matrices of unknown origin use try_from_mat4.
/// Precondition: m is rigid within the default tolerance (checked only in debug builds, by
/// DUALQ_ASSERT; the identity is returned if the handler returns). In release builds a
/// non-rigid m gives a meaningless, possibly NaN, result.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> from_rigid_mat4(const mat4<T>& m) noexcept {
#ifndef NDEBUG
  const bool rigid = is_rigid(m);
  DUALQ_ASSERT(rigid, "from_rigid_mat4: the matrix is not a rigid motion (use try_from_mat4)");
  if (!rigid) return dual_quaternion<T>::identity();
#endif
  const detail::shepperd_row<T> k = detail::shepperd_select(linear_block(m));
  return detail::motion_from_row(k.row, detail::rotation_scale(k), m);
}

/// The 4x4 matrix of the unit q̂ acting on planes (N; d) (Goldman §1.4.1, 1.9.2):
///   M^{−T} = [[R, 0], [−tᵀ R, 1]]   (M = to_mat4(q)),  so  (N; d) ↦ (R N; d − (R N)·t)
/// — the same map as transform(q, plane). Precondition: q̂ unit (asserted in debug builds,
/// as to_mat4).
template <class T>
[[nodiscard]] mat4<T> to_plane_mat4(const dual_quaternion<T>& q) noexcept {
  DUALQ_ASSERT(is_unit(q), "to_plane_mat4: the dual quaternion is not unit; normalize it first");
  const mat3<T> r = to_mat3(q.real);
  const vec3<T> t = translation_part(q);
  mat4<T> m = mat4<T>::identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) m(i, j) = r(i, j);
  // Bottom row −tᵀ R: entry j is −t · (column j of R).
  for (std::size_t j = 0; j < 3; ++j) m(3, j) = -(t.x * r(0, j) + t.y * r(1, j) + t.z * r(2, j));
  return m;
}

/// The 6x6 Plücker matrix of the unit q̂ acting on lines (v; m) (Goldman §1.4.1, 1.9.2):
///   [[R, 0], [[t]× R, R]],  so  (v, m) ↦ (R v, R m + t × R v)
/// — the same map as transform(q, line). Precondition: q̂ unit (asserted in debug builds).
template <class T>
[[nodiscard]] square_matrix<T, 6> to_line_mat6(const dual_quaternion<T>& q) noexcept {
  DUALQ_ASSERT(is_unit(q), "to_line_mat6: the dual quaternion is not unit; normalize it first");
  const mat3<T> r = to_mat3(q.real);
  return detail::lower_block_matrix(r, cross_matrix(translation_part(q)) * r, r);
}

// ---- matrices applied to element coordinates --------------------------------------------
// Plain matrix × coordinate-column products. Which matrix to use is the caller's choice:
// to_mat4 (or any 4x4 map of mass-points, e.g. a perspective) for points, to_plane_mat4
// for planes, to_line_mat6 for lines.

/// M (p; m): a 4x4 matrix applied to the homogeneous column of a mass-point. The result is
/// homogeneous too (never divided by its mass).
template <class T>
[[nodiscard]] constexpr point<T> operator*(const mat4<T>& m, const point<T>& x) noexcept {
  const vec3<T>& p = x.weighted_position;
  return {{m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2) * p.z + m(0, 3) * x.mass,
           m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2) * p.z + m(1, 3) * x.mass,
           m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2) * p.z + m(2, 3) * x.mass},
          m(3, 0) * p.x + m(3, 1) * p.y + m(3, 2) * p.z + m(3, 3) * x.mass};
}
/// M (N; d): a 4x4 matrix applied to the coordinate column of a plane (use to_plane_mat4).
template <class T>
[[nodiscard]] constexpr plane<T> operator*(const mat4<T>& m, const plane<T>& x) noexcept {
  const vec3<T>& n = x.normal;
  return {{m(0, 0) * n.x + m(0, 1) * n.y + m(0, 2) * n.z + m(0, 3) * x.offset,
           m(1, 0) * n.x + m(1, 1) * n.y + m(1, 2) * n.z + m(1, 3) * x.offset,
           m(2, 0) * n.x + m(2, 1) * n.y + m(2, 2) * n.z + m(2, 3) * x.offset},
          m(3, 0) * n.x + m(3, 1) * n.y + m(3, 2) * n.z + m(3, 3) * x.offset};
}
/// M (v; m): a 6x6 matrix applied to the Plücker column of a line (use to_line_mat6).
template <class T>
[[nodiscard]] constexpr line<T> operator*(const square_matrix<T, 6>& m, const line<T>& x) noexcept {
  const T in[6] = {x.direction.x, x.direction.y, x.direction.z, x.moment.x, x.moment.y, x.moment.z};
  T out[6] = {};
  for (std::size_t j = 0; j < 6; ++j)
    for (std::size_t i = 0; i < 6; ++i) out[i] += m(i, j) * in[j];
  return {{out[0], out[1], out[2]}, {out[3], out[4], out[5]}};
}

}  // namespace dualq
