// dualq/vec3.hpp — the 3-vector: the vector part of a quaternion, a direction, a position.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>

#include "config.hpp"

namespace dualq {

/// A vector of R³, `{x, y, z}`. Aggregate, trivially copyable, constexpr arithmetic.
template <class T>
struct vec3 {
  static_assert(std::is_floating_point<T>::value, "dualq::vec3<T> needs a floating-point T");
  T x, y, z;

  [[nodiscard]] static constexpr vec3 zero() noexcept { return {T(0), T(0), T(0)}; }
  [[nodiscard]] static constexpr vec3 unit_x() noexcept { return {T(1), T(0), T(0)}; }
  [[nodiscard]] static constexpr vec3 unit_y() noexcept { return {T(0), T(1), T(0)}; }
  [[nodiscard]] static constexpr vec3 unit_z() noexcept { return {T(0), T(0), T(1)}; }

  /// Component i (0 → x, 1 → y, 2 → z). Precondition: i < 3 (asserted; yields z otherwise).
  constexpr T& operator[](std::size_t i) noexcept {
    DUALQ_ASSERT(i < 3, "vec3::operator[]: index out of range");
    return i == 0 ? x : (i == 1 ? y : z);
  }
  [[nodiscard]] constexpr const T& operator[](std::size_t i) const noexcept {
    DUALQ_ASSERT(i < 3, "vec3::operator[]: index out of range");
    return i == 0 ? x : (i == 1 ? y : z);
  }

  constexpr vec3& operator+=(const vec3& b) noexcept {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  constexpr vec3& operator-=(const vec3& b) noexcept {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
  constexpr vec3& operator*=(T s) noexcept {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

using vec3f = vec3<float>;
using vec3d = vec3<double>;

template <class T> [[nodiscard]] constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> [[nodiscard]] constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> [[nodiscard]] constexpr vec3<T> operator-(const vec3<T>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class T> [[nodiscard]] constexpr vec3<T> operator*(detail::non_deduced_t<T> s, const vec3<T>& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
template <class T> [[nodiscard]] constexpr vec3<T> operator*(const vec3<T>& a, detail::non_deduced_t<T> s) noexcept { return {s * a.x, s * a.y, s * a.z}; }
/// Division by a scalar. Precondition: s ≠ 0 (IEEE division otherwise; no check in this hot path).
template <class T> [[nodiscard]] constexpr vec3<T> operator/(const vec3<T>& a, detail::non_deduced_t<T> s) noexcept { return {a.x / s, a.y / s, a.z / s}; }
template <class T> [[nodiscard]] constexpr bool operator==(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z; }
template <class T> [[nodiscard]] constexpr bool operator!=(const vec3<T>& a, const vec3<T>& b) noexcept { return !(a == b); }

/// a · b = a.x b.x + a.y b.y + a.z b.z
template <class T> [[nodiscard]] constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// a × b (right-handed): (a.y b.z − a.z b.y, a.z b.x − a.x b.z, a.x b.y − a.y b.x)
template <class T>
[[nodiscard]] constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// |a|² = a · a
template <class T> [[nodiscard]] constexpr T length_squared(const vec3<T>& a) noexcept { return dot(a, a); }
/// |a| = √(a · a), without overflow or underflow of the squares: when a·a is not a normal
/// number the components are rescaled by a power of two first (like std::hypot).
template <class T>
[[nodiscard]] DUALQ_ALWAYS_INLINE T length(const vec3<T>& a) noexcept {
  const T n2 = dot(a, a);
  if (detail::is_normal_square(n2)) return detail::root(n2);
  const T components[3] = {a.x, a.y, a.z};
  return detail::scaled_norm(components);
}

/// a / |a|, or empty when a = 0 or a is not finite. Exact to rounding for every finite
/// a ≠ 0, including subnormal and huge components (rescaled by a power of two first).
template <class T>
[[nodiscard]] std::optional<vec3<T>> try_normalize(const vec3<T>& a) noexcept {
  const T n2 = dot(a, a);
  if (detail::is_normal_square(n2)) return a / detail::root(n2);
  const T components[3] = {a.x, a.y, a.z};
  return detail::rescaled_unit(a, components);
}

/// a / |a|. Precondition: a ≠ 0 and finite (asserted; if the handler returns, yields a).
template <class T>
[[nodiscard]] vec3<T> normalize(const vec3<T>& a) noexcept {
  return detail::asserted_value(try_normalize(a), a, "normalize(vec3): zero vector");
}

/// Largest absolute component, the ∞-norm max(|a.x|, |a.y|, |a.z|): used by tolerances that
/// scale with the input. NaN when a component is NaN (so range checks on it fail).
template <class T>
[[nodiscard]] constexpr T max_abs(const vec3<T>& a) noexcept {
  const T x = a.x < T(0) ? -a.x : a.x, y = a.y < T(0) ? -a.y : a.y, z = a.z < T(0) ? -a.z : a.z;
  if (x != x || y != y || z != z) return x + y + z;
  return x > y ? (x > z ? x : z) : (y > z ? y : z);
}

namespace detail {
/// Whether every component of v is finite.
template <class T> [[nodiscard]] constexpr bool is_finite(const vec3<T>& v) noexcept { return is_finite(v.x) && is_finite(v.y) && is_finite(v.z); }
}  // namespace detail

}  // namespace dualq
