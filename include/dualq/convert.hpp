// dualq/convert.hpp — dual quaternions ↔ 4x4 matrices, and the matrices of a rigid motion on
// planes (4x4) and on lines (6x6 Plücker) (Goldman §1.9.2).
//
//   to_mat4(q)             [[R, t], [0, 1]],  R = to_mat3(q0),  t = 2 vec(q1 q0*)
//   from_mat4(m, tol)      q0 = Shepperd(R) (scalar ≥ 0),  q1 = ½ t q0;  precondition: m rigid
//                          (asserted; the identity if the handler returns)
//   try_from_mat4(m, tol)  the same as std::optional, empty if m is not rigid (or not finite)
//   from_rigid_mat4(m)     the same formula without the check, for matrices known to be rigid
//   to_plane_mat4(q)       M^{−T} = [[R, 0], [−tᵀ R, 1]]          acts on (N; d)
//   to_line_mat6(q)        [[R, 0], [[t]× R, R]]                   acts on (v; m)
//
// Matrices are column-major and act on column vectors, like GLM (matrix.hpp): a point is
// (p; 1), a vector (v; 0), a mass-point (m p; m), a plane (N; d) with N·x + d = 0, a line
// (v; m) with m = p × v. Goldman's printed matrices (row vectors) are the transposes.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>

#include "config.hpp"
#include "dual_quaternion.hpp"
#include "elements.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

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

/// True when m is a rigid motion [[R, t], [0, 1]] within `tolerance` (absolute, entrywise),
/// R = [c0 c1 c2] by columns:
///   the bottom row is (0, 0, 0, 1),
///   c0, c1 are orthonormal: | |c0|² − 1 |, | |c1|² − 1 |, |c0·c1| ≤ tolerance,
///   c2 = c0 × c1 entrywise within tolerance (then c2 is unit and orthogonal to c0, c1 to first
///   order, and det R = c2·(c0 × c1) ≈ +1: R is a rotation),
///   every entry is finite.
/// Scalings, shears, reflections (c0 × c1 = −c2), projective rows and NaN or infinite entries
/// fail. About 40 flops and one predictable branch: the deviations go into one maximum, and
/// into one sum that is NaN as soon as an entry is not finite (t − t is 0 for a finite t).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE bool is_rigid(const mat4<T>& m, T tolerance = default_tolerance<T>) noexcept {
  using detail::larger;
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

namespace detail {
/// q0 = Shepperd(R), q1 = ½ t q0 for m = [[R, t], [0, 1]] (Goldman §1.9.2), no check. q0 is
/// unit to rounding for every finite R (from_mat3 normalizes the row of 4 q qᵀ it picks).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> shepperd_motion(const mat4<T>& m) noexcept {
  return dual_quaternion<T>::from_rotation_translation(from_mat3(linear_block(m)), translation_column(m));
}
}  // namespace detail

/// The unit dual quaternion of the rigid motion m = [[R, t], [0, 1]] (Goldman §1.9.2):
///   q0 = Shepperd(R) (the representative with scalar part ≥ 0, unit to rounding),  q1 = ½ t q0
/// or empty when m is not rigid within `tolerance` (is_rigid: scalings, shears, reflections,
/// projective rows, and every matrix with a NaN or infinite entry). Never engaged with a
/// non-finite value. Round trips with to_mat4 are exact up to rounding and the sign of q̂,
/// 180° rotations included. The check costs about 50 flops and one predictable branch.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE std::optional<dual_quaternion<T>> try_from_mat4(const mat4<T>& m, T tolerance = default_tolerance<T>) noexcept {
  if (!is_rigid(m, tolerance)) return std::nullopt;
  return detail::shepperd_motion(m);
}

/// The unit dual quaternion of the rigid motion m = [[R, t], [0, 1]] (Goldman §1.9.2), the same
/// as *try_from_mat4(m, tolerance).
/// Precondition: m is rigid within `tolerance` (see is_rigid). Checked in every build (the check
/// is the cheap is_rigid) and reported by DUALQ_ASSERT; if the handler returns (or assertions
/// are off), a non-rigid m gives the identity, never a meaningless or NaN result. For matrices
/// of unknown origin use try_from_mat4; for matrices known to be rigid, from_rigid_mat4 skips
/// the check.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE dual_quaternion<T> from_mat4(const mat4<T>& m, T tolerance = default_tolerance<T>) noexcept {
  const bool rigid = is_rigid(m, tolerance);
  DUALQ_ASSERT(rigid, "from_mat4: the matrix is not a rigid motion (use try_from_mat4)");
  return rigid ? detail::shepperd_motion(m) : dual_quaternion<T>::identity();
}

/// The unchecked fast path: the unit dual quaternion of a matrix the caller KNOWS is rigid,
/// without the rigidity check of from_mat4 (the same formula, q0 = Shepperd(R), q1 = ½ t q0,
/// Goldman §1.9.2): as cheap as GLM's unchecked dualquat_cast. For matrices of unknown origin
/// use try_from_mat4.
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
  return detail::shepperd_motion(m);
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
