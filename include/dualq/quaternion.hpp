// dualq/quaternion.hpp — quaternions m O + v in Goldman's notation (Goldman §1.2.1).
//
// O is the identity ("the point at the origin"); a quaternion is stored scalar first,
// {w, x, y, z} = w O + (x, y, z). The product is Hamilton's:
//   (m O + u)(n O + v) = (m n − u·v) O + m v + n u + u × v.
#pragma once

#include <cmath>
#include <optional>

#include "matrix.hpp"
#include "vec3.hpp"

namespace dualq {

/// w O + (x, y, z): scalar first. Aggregate, trivially copyable.
template <class T>
struct quaternion {
  static_assert(std::is_floating_point<T>::value, "dualq::quaternion<T> needs a floating-point T");
  T w, x, y, z;

  /// The scalar ("mass") part m of m O + v.
  [[nodiscard]] constexpr T scalar() const noexcept { return w; }
  /// The vector part v of m O + v.
  [[nodiscard]] constexpr vec3<T> vector() const noexcept { return {x, y, z}; }

  /// m O + v from its two parts.
  [[nodiscard]] static constexpr quaternion from_parts(T scalar_part, const vec3<T>& vector_part) noexcept {
    return {scalar_part, vector_part.x, vector_part.y, vector_part.z};
  }
  /// The pure quaternion 0 O + v.
  [[nodiscard]] static constexpr quaternion pure(const vec3<T>& v) noexcept { return {T(0), v.x, v.y, v.z}; }
  /// O = 1.
  [[nodiscard]] static constexpr quaternion identity() noexcept { return {T(1), T(0), T(0), T(0)}; }
  [[nodiscard]] static constexpr quaternion zero() noexcept { return {T(0), T(0), T(0), T(0)}; }

  /// The rotation by `angle` (radians, right-hand rule) about `axis` through the origin:
  ///   R = cos(θ/2) O + sin(θ/2) u,  u = axis/|axis|                            (Goldman §1.2.1)
  /// Precondition: axis ≠ 0 and finite (asserted; yields the identity if the handler returns).
  [[nodiscard]] static quaternion rotation(T angle, const vec3<T>& axis) noexcept {
    // u = axis/|axis| rescaled (try_normalize): unit for subnormal axes, where sin/|axis|
    // would overflow, and for huge ones, where |axis| itself would.
    const auto u = try_normalize(axis);
    DUALQ_ASSERT(u.has_value(), "quaternion::rotation: zero axis");
    if (!u) return identity();
    const T s = std::sin(angle / T(2));
    return {std::cos(angle / T(2)), s * u->x, s * u->y, s * u->z};
  }

  constexpr quaternion& operator+=(const quaternion& b) noexcept {
    w += b.w;
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  constexpr quaternion& operator-=(const quaternion& b) noexcept {
    w -= b.w;
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
  constexpr quaternion& operator*=(T s) noexcept {
    w *= s;
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

using quaternionf = quaternion<float>;
using quaterniond = quaternion<double>;

// ---- algebra -------------------------------------------------------------------------------
template <class T> [[nodiscard]] constexpr quaternion<T> operator+(const quaternion<T>& a, const quaternion<T>& b) noexcept { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> [[nodiscard]] constexpr quaternion<T> operator-(const quaternion<T>& a, const quaternion<T>& b) noexcept { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> [[nodiscard]] constexpr quaternion<T> operator-(const quaternion<T>& a) noexcept { return {-a.w, -a.x, -a.y, -a.z}; }
template <class T> [[nodiscard]] constexpr quaternion<T> operator*(detail::non_deduced_t<T> s, const quaternion<T>& a) noexcept { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
template <class T> [[nodiscard]] constexpr quaternion<T> operator*(const quaternion<T>& a, detail::non_deduced_t<T> s) noexcept { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
/// Division by a real. Precondition: s ≠ 0.
template <class T> [[nodiscard]] constexpr quaternion<T> operator/(const quaternion<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.w / s, a.x / s, a.y / s, a.z / s}; }

/// Hamilton product (Goldman §1.2.1): (m O + u)(n O + v) = (m n − u·v) O + m v + n u + u × v
template <class T>
[[nodiscard]] constexpr quaternion<T> operator*(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <class T> constexpr quaternion<T>& operator*=(quaternion<T>& a, const quaternion<T>& b) noexcept { return a = a * b; }

template <class T> [[nodiscard]] constexpr bool operator==(const quaternion<T>& a, const quaternion<T>& b) noexcept { return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z; }
template <class T> [[nodiscard]] constexpr bool operator!=(const quaternion<T>& a, const quaternion<T>& b) noexcept { return !(a == b); }

/// q* = m O − v
template <class T> [[nodiscard]] constexpr quaternion<T> conjugate(const quaternion<T>& q) noexcept { return {q.w, -q.x, -q.y, -q.z}; }
/// p · q = (p q* + q p*)/2 = m n + u · v
template <class T> [[nodiscard]] constexpr T dot(const quaternion<T>& p, const quaternion<T>& q) noexcept { return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z; }
/// |q|² = q q* = m² + |v|²
template <class T> [[nodiscard]] constexpr T norm_squared(const quaternion<T>& q) noexcept { return dot(q, q); }
/// |q| = √(q q*), without overflow or underflow of the squares (rescaled by a power of two
/// when q·q is not a normal number, so |q| = 1e-30 or 1e30 in float is exact to rounding).
template <class T>
[[nodiscard]] T norm(const quaternion<T>& q) noexcept {
  const T n2 = dot(q, q);
  if (detail::is_normal_square(n2)) return std::sqrt(n2);
  const T components[4] = {q.w, q.x, q.y, q.z};
  return detail::scaled_norm(components);
}

namespace detail {
/// Whether every component of q is finite.
template <class T> [[nodiscard]] constexpr bool is_finite(const quaternion<T>& q) noexcept { return is_finite(q.w) && is_finite(q.vector()); }
/// q*/|q|² through q = s q′ with s an exact power of two: q⁻¹ = q′*/(s |q′|²). Empty for
/// q = 0, a non-finite q, or an inverse that is not representable.
template <class T>
[[nodiscard]] std::optional<quaternion<T>> rescaled_inverse(const quaternion<T>& q) noexcept {
  const T components[4] = {q.w, q.x, q.y, q.z};
  const T scale = power_of_two_scale(components);
  if (!is_usable_scale(scale)) return std::nullopt;
  const quaternion<T> unit_sized = q / scale;
  const quaternion<T> result = conjugate(unit_sized) / (scale * dot(unit_sized, unit_sized));
  if (!is_finite(result)) return std::nullopt;
  return result;
}
}  // namespace detail

/// q⁻¹ = q*/|q|², or empty when q = 0 (or the inverse is not representable). Where |q|²
/// under- or overflows, it is computed on rescaled components.
template <class T>
[[nodiscard]] constexpr std::optional<quaternion<T>> try_inverse(const quaternion<T>& q) noexcept {
  const T n2 = norm_squared(q);
  if (detail::is_normal_square(n2)) return conjugate(q) / n2;
  return detail::rescaled_inverse(q);
}
/// q⁻¹ = q*/|q|². Precondition: q ≠ 0 (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] constexpr quaternion<T> inverse(const quaternion<T>& q) noexcept {
  const T n2 = norm_squared(q);
  if (detail::is_normal_square(n2)) return conjugate(q) / n2;
  return detail::asserted_value(detail::rescaled_inverse(q), quaternion<T>::zero(), "inverse(quaternion): zero quaternion");
}

/// q/|q|, or empty when |q| = 0 or q is not finite. Exact to rounding for every finite
/// q ≠ 0, including subnormal and huge components (rescaled by a power of two first).
template <class T>
[[nodiscard]] std::optional<quaternion<T>> try_normalize(const quaternion<T>& q) noexcept {
  const T n2 = dot(q, q);
  if (detail::is_normal_square(n2)) return q / std::sqrt(n2);
  const T components[4] = {q.w, q.x, q.y, q.z};
  return detail::rescaled_unit(q, components);
}
/// q/|q|. Precondition: q ≠ 0 and finite (asserted; yields q if the handler returns).
template <class T>
[[nodiscard]] quaternion<T> normalize(const quaternion<T>& q) noexcept {
  return detail::asserted_value(try_normalize(q), q, "normalize(quaternion): zero quaternion");
}
/// | |q| − 1 | ≤ tolerance
template <class T>
[[nodiscard]] bool is_unit(const quaternion<T>& q, T tolerance = default_tolerance<T>) noexcept {
  return std::fabs(norm_squared(q) - T(1)) <= T(2) * tolerance;
}

/// The rotation of v by the unit quaternion q, v ↦ q v q*, in the closed form
///   v′ = v + 2 w × (w × v + s v),  q = s O + w                             (Goldman §1.4.1)
/// Precondition: q is unit (not checked here: this is the hot path).
template <class T>
[[nodiscard]] constexpr vec3<T> rotate(const quaternion<T>& q, const vec3<T>& v) noexcept {
  const vec3<T> w = q.vector();
  return v + T(2) * cross(w, cross(w, v) + q.w * v);
}

// ---- exp, log, pow, slerp (Goldman §1.6.1) ----------------------------------------------------

/// exp(m O + v) = eᵐ (cos|v| O + sin|v| v/|v|); exact power series, stable as |v| → 0.
/// NaN-free for every finite q: |v| is the rescaled length (no overflow of |v|²), and eᵐ
/// multiplies each component without overflowing on its own (detail::exp_factor), so a
/// component is ±∞ only where its exact value is beyond the range of T.
template <class T>
[[nodiscard]] quaternion<T> exp(const quaternion<T>& q) noexcept {
  // |v|, taken as the largest finite value where it overflows (components near the largest
  // finite value: the phase of such an angle is far below the resolution of T anyway).
  const T angle = std::fmin(length(q.vector()), std::numeric_limits<T>::max());
  const detail::exp_factor<T> e(q.w);
  if (angle < T(1e-4)) {  // sin(a)/a by its Taylor series, where the quotient loses accuracy
    const T sinc = T(1) - angle * angle / T(6);
    return {e.times(std::cos(angle)), e.times(sinc * q.x), e.times(sinc * q.y), e.times(sinc * q.z)};
  }
  const auto unit = try_normalize(q.vector());  // rescaled: unit even where |v| overflows
  const vec3<T> u = unit ? *unit : q.vector();  // (a NaN input stays NaN, no assertion)
  const T s = std::sin(angle);
  return {e.times(std::cos(angle)), e.times(s * u.x), e.times(s * u.y), e.times(s * u.z)};
}

/// log q = log|q| O + atan2(|v|, m) v/|v|, empty when q = 0 or q is a negative real
/// (q = −|q| O: the axis of the half-turn "by 2π" is not determined, Goldman Appendix A).
template <class T>
[[nodiscard]] std::optional<quaternion<T>> try_log(const quaternion<T>& q) noexcept {
  const T n = norm(q);
  if (!(n > T(0)) || !detail::is_finite(q)) return std::nullopt;
  // log|q|; where |q| itself overflows (components near the largest finite value), as
  // log|q/2ᵏ| + k log 2 with the exact power of two 2ᵏ ≤ max|qᵢ|.
  T log_norm = std::log(n);
  if (!std::isfinite(n)) {
    const T components[4] = {q.w, q.x, q.y, q.z};
    const T scale = detail::power_of_two_scale(components);
    log_norm = std::log(norm(q / scale)) + std::log(scale);
  }
  const T vector_length = length(q.vector());
  if (vector_length == T(0) && q.w < T(0)) return std::nullopt;
  const T angle = std::atan2(vector_length, q.w);
  // angle · v/|v| (|vᵢ/|v|| ≤ 1, so a subnormal |v| cannot overflow it), and 0 for v = 0,
  // continuous as |v| → 0 with m > 0.
  const vec3<T> vector_part = vector_length > T(0) ? angle * (q.vector() / vector_length) : vec3<T>::zero();
  return quaternion<T>::from_parts(log_norm, vector_part);
}
/// log q = log|q| O + atan2(|v|, m) v/|v|. Precondition: q is neither 0 nor a negative
/// real (asserted; yields 0 if the handler returns).
template <class T>
[[nodiscard]] quaternion<T> log(const quaternion<T>& q) noexcept {
  return detail::asserted_value(try_log(q), quaternion<T>::zero(), "log(quaternion): zero or negative real quaternion");
}

template <class T> struct dual_quaternion;  // dual_quaternion.hpp
namespace detail {
template <class T> [[nodiscard]] bool is_finite(const dual_quaternion<T>& q) noexcept;  // dual_quaternion.hpp
/// xᵗ = exp(t log x) for a quaternion or a dual quaternion x (its try_log and exp, found by
/// argument-dependent lookup, and detail::is_finite): empty where try_log is, and where xᵗ is not
/// representable (|x|ᵗ beyond the range of T, or t not finite). The one body of both try_pow.
template <class Q, class T>
[[nodiscard]] std::optional<Q> power_by_log(const Q& x, T t) noexcept {
  const auto l = try_log(x);
  if (!l) return std::nullopt;
  const Q result = exp(t * *l);
  if (!is_finite(result)) return std::nullopt;
  return result;
}
}  // namespace detail

/// qᵗ = exp(t log q), empty where log is and where qᵗ is not representable (|q|ᵗ beyond the
/// range of T, or t not finite).
template <class T>
[[nodiscard]] std::optional<quaternion<T>> try_pow(const quaternion<T>& q, detail::non_deduced_t<T> t) noexcept {
  return detail::power_by_log(q, t);
}
/// qᵗ = exp(t log q); for a unit q = cos(θ/2) + sin(θ/2)u it is cos(tθ/2) + sin(tθ/2)u.
/// Precondition: as log (asserted; yields the identity if the handler returns).
template <class T>
[[nodiscard]] quaternion<T> pow(const quaternion<T>& q, detail::non_deduced_t<T> t) noexcept {
  return detail::asserted_value(try_pow(q, t), quaternion<T>::identity(), "pow(quaternion): zero or negative real quaternion");
}

/// Spherical linear interpolation of unit quaternions on the shortest arc (Goldman §1.6.1):
///   slerp(p, q; t) = sin((1−t)φ)/sin φ · p + sin(tφ)/sin φ · q,  cos φ = p·q,
/// with q replaced by −q when p·q < 0, and the normalized lerp p + t (q − p) when φ < 1e-9
/// (sin φ/φ = 1 to double precision there; written so that slerp(p, p; t) = p exactly for
/// every t, where (1 − t) p + t p would cancel catastrophically for large t). t outside
/// [0, 1] extrapolates along the same great circle; a NaN t gives NaN components (no
/// assertion). Precondition: p, q unit.
template <class T>
[[nodiscard]] quaternion<T> slerp(const quaternion<T>& p, quaternion<T> q, detail::non_deduced_t<T> t) noexcept {
  if (dot(p, q) < T(0)) q = -q;
  // φ = 2 atan2(|p − q|, |p + q|) is accurate for every φ, unlike acos(p·q) near 0.
  const T phi = T(2) * std::atan2(norm(p - q), norm(p + q));
  if (phi < T(1e-9)) {
    // |p + t (q − p)| ≥ 1 for unit p, q and every real t: only a non-finite t makes it fail.
    const quaternion<T> lerp = p + t * (q - p);
    const auto unit = try_normalize(lerp);
    return unit ? *unit : lerp;
  }
  const T s = std::sin(phi);
  return (std::sin((T(1) - t) * phi) / s) * p + (std::sin(t * phi) / s) * q;
}

// ---- 3x3 rotation matrices (Goldman §1.2.1) ---------------------------------------------------

/// The rotation matrix of a unit quaternion q = (w, x, y, z):
///   [[1−2(y²+z²), 2(xy−wz), 2(xz+wy)], [2(xy+wz), 1−2(x²+z²), 2(yz−wx)], [2(xz−wy), 2(yz+wx), 1−2(x²+y²)]]
/// Precondition: q unit (a non-unit q gives a non-orthogonal matrix).
template <class T>
[[nodiscard]] constexpr mat3<T> to_mat3(const quaternion<T>& q) noexcept {
  const T w = q.w, x = q.x, y = q.y, z = q.z;
  mat3<T> m{};
  // clang-format off
  m(0, 0) = T(1) - T(2) * (y * y + z * z); m(0, 1) = T(2) * (x * y - w * z);         m(0, 2) = T(2) * (x * z + w * y);
  m(1, 0) = T(2) * (x * y + w * z);         m(1, 1) = T(1) - T(2) * (x * x + z * z); m(1, 2) = T(2) * (y * z - w * x);
  m(2, 0) = T(2) * (x * z - w * y);         m(2, 1) = T(2) * (y * z + w * x);         m(2, 2) = T(1) - T(2) * (x * x + y * y);
  // clang-format on
  return m;
}

namespace detail {
/// Shepperd's choice (Goldman §1.2.1): a row Kₖ of the symmetric matrix K = 4 q qᵀ, whose
/// rows are linear in the entries of m:
///   K₀ = (1 + tr, m21 − m12, m02 − m20, m10 − m01) = 4w q,
///   K₁ = (m21 − m12, 1 + m00 − m11 − m22, m01 + m10, m02 + m20) = 4x q,  K₂ = 4y q,  K₃ = 4z q,
/// and its diagonal entry Kₖₖ = 4qₖ². The row is K₀ when tr > 0 (then Kₖₖ = 4w² > 1), else the
/// row of the largest diagonal entry of m (then Kₖₖ ≥ 1), so neither normalization below
/// divides by a small number.
template <class T>
struct shepperd_row {
  quaternion<T> row;
  T diagonal;
};
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE shepperd_row<T> shepperd_select(const mat3<T>& m) noexcept {
  const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
  const T trace = m00 + m11 + m22;
  const T wx = m(2, 1) - m(1, 2), wy = m(0, 2) - m(2, 0), wz = m(1, 0) - m(0, 1);  // 4w·(x, y, z)
  const T xy = m(0, 1) + m(1, 0), xz = m(0, 2) + m(2, 0), yz = m(1, 2) + m(2, 1);  // 4xy, 4xz, 4yz
  // Branches, as in GLM: for the repeated data of a skeleton they are predicted, and the
  // selects of a branch-free variant cost more than the mispredictions (bench_convert).
  if (trace > T(0)) return {{T(1) + trace, wx, wy, wz}, T(1) + trace};
  if (m00 >= m11 && m00 >= m22) {
    const T d = T(1) + m00 - m11 - m22;
    return {{wx, d, xy, xz}, d};
  }
  if (m11 >= m22) {
    const T d = T(1) - m00 + m11 - m22;
    return {{wy, xy, d, yz}, d};
  }
  const T d = T(1) - m00 - m11 + m22;
  return {{wz, xz, yz, d}, d};
}
/// The scale of row Kₖ for a matrix known to be a rotation, ±1/(2 √Kₖₖ) (|Kₖ| = 4|qₖ| =
/// 2 √Kₖₖ for a rotation; GLM's quat_cast): one square root of the diagonal entry, no dot
/// product, the sign making the scalar part ≥ 0. The quaternion ± Kₖ/(2 √Kₖₖ) is unit to the
/// orthonormality of m, not to rounding as from_mat3's: from_rigid_mat4's fast path.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE T rotation_scale(const shepperd_row<T>& k) noexcept {
  // The sign of the scalar part goes into the numerator, off the square root's chain.
  return std::copysign(T(0.5), k.row.w) / root(k.diagonal);
}
/// ±1/|Kₖ| with the sign of the scalar part (w = −0 becomes +0 too): from_mat3's scale, unit
/// to rounding for every finite m.
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE T unit_scale(const shepperd_row<T>& k) noexcept {
  return std::copysign(T(1), k.row.w) / root(dot(k.row, k.row));
}
}  // namespace detail

/// The unit quaternion of a rotation matrix by Shepperd's method (Goldman §1.2.1): the row Kₖ
/// of K = 4 q qᵀ chosen by detail::shepperd_select, normalized, q = ± Kₖ/|Kₖ|: one square
/// root, one division, and the representative with scalar part ≥ 0. Unit to rounding for every
/// finite m; exact for 180° rotations.
/// Precondition: m is a rotation matrix (use try_from_mat3 to check).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE quaternion<T> from_mat3(const mat3<T>& m) noexcept {
  const detail::shepperd_row<T> k = detail::shepperd_select(m);
  return detail::unit_scale(k) * k.row;
}

namespace detail {
/// max(a, b) as one MAXSS/MAXSD (b when either is NaN; NaNs are caught by the sums below).
template <class T> [[nodiscard]] constexpr T larger(T a, T b) noexcept { return a > b ? a : b; }
/// The entries of MᵀM − I on and above the diagonal (MᵀM is symmetric: the six dot products
/// cᵢ·cⱼ, i ≤ j, of the columns cᵢ of M, 18 mul + 12 add), reduced to their largest
/// magnitude and their sum (NaN when an entry of M is NaN or ±∞), in pairs: short
/// dependency chains, no branch.
template <class T>
struct orthogonality_defect {
  T largest, sum;
  explicit orthogonality_defect(const mat3<T>& m) noexcept {
    const vec3<T> c0{m(0, 0), m(1, 0), m(2, 0)}, c1{m(0, 1), m(1, 1), m(2, 1)}, c2{m(0, 2), m(1, 2), m(2, 2)};
    const T g00 = dot(c0, c0) - T(1), g11 = dot(c1, c1) - T(1), g22 = dot(c2, c2) - T(1);
    const T g01 = dot(c0, c1), g02 = dot(c0, c2), g12 = dot(c1, c2);
    largest = larger(larger(larger(std::fabs(g00), std::fabs(g11)), larger(std::fabs(g22), std::fabs(g01))),
                     larger(std::fabs(g02), std::fabs(g12)));
    sum = ((g00 + g11) + (g22 + g01)) + (g02 + g12);
  }
};
}  // namespace detail

/// True when m is a rotation within `tolerance`: |MᵀM − I|∞ ≤ tolerance and det M > 0.
/// About 40 flops and one branch (detail::orthogonality_defect).
template <class T>
[[nodiscard]] bool is_rotation(const mat3<T>& m, T tolerance = default_tolerance<T>) noexcept {
  const detail::orthogonality_defect<T> defect(m);
  return defect.largest <= tolerance && defect.sum == defect.sum && determinant(m) > T(0);
}

/// from_mat3(m), or empty when m is not a rotation within `tolerance` (see is_rotation).
template <class T>
[[nodiscard]] std::optional<quaternion<T>> try_from_mat3(const mat3<T>& m, T tolerance = default_tolerance<T>) noexcept {
  if (!is_rotation(m, tolerance)) return std::nullopt;
  return from_mat3(m);  // unit to rounding for every finite m (see from_mat3)
}

}  // namespace dualq
