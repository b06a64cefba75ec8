// dualq/vec3.hpp — the 3-vector: the vector part of a quaternion, a direction, a position.
#pragma once

#include <cmath>
#include <optional>

#include "config.hpp"

namespace dualq {

/// A vector of R³, `{x, y, z}`. Aggregate, trivially copyable, constexpr arithmetic.
template <class T>
struct vec3 {
  static_assert(std::is_floating_point<T>::value, "dualq::vec3<T> needs a floating-point T");
  T x, y, z;

  static constexpr vec3 zero() noexcept { return {T(0), T(0), T(0)}; }
  static constexpr vec3 unit_x() noexcept { return {T(1), T(0), T(0)}; }
  static constexpr vec3 unit_y() noexcept { return {T(0), T(1), T(0)}; }
  static constexpr vec3 unit_z() noexcept { return {T(0), T(0), T(1)}; }

  constexpr vec3& operator+=(const vec3& b) noexcept { x += b.x; y += b.y; z += b.z; return *this; }
  constexpr vec3& operator-=(const vec3& b) noexcept { x -= b.x; y -= b.y; z -= b.z; return *this; }
  constexpr vec3& operator*=(T s) noexcept { x *= s; y *= s; z *= s; return *this; }
};

using vec3f = vec3<float>;
using vec3d = vec3<double>;

template <class T> constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> constexpr vec3<T> operator-(const vec3<T>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class T> constexpr vec3<T> operator*(T s, const vec3<T>& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
template <class T> constexpr vec3<T> operator*(const vec3<T>& a, T s) noexcept { return {s * a.x, s * a.y, s * a.z}; }
/// Division by a scalar. Precondition: s ≠ 0 (IEEE division otherwise; no check in this hot path).
template <class T> constexpr vec3<T> operator/(const vec3<T>& a, T s) noexcept { return {a.x / s, a.y / s, a.z / s}; }
template <class T> constexpr bool operator==(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z; }
template <class T> constexpr bool operator!=(const vec3<T>& a, const vec3<T>& b) noexcept { return !(a == b); }

/// a · b = a.x b.x + a.y b.y + a.z b.z
template <class T> constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// a × b (right-handed): (a.y b.z − a.z b.y, a.z b.x − a.x b.z, a.x b.y − a.y b.x)
template <class T>
constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// |a|² = a · a
template <class T> constexpr T length_squared(const vec3<T>& a) noexcept { return dot(a, a); }
/// |a| = √(a · a)
template <class T> T length(const vec3<T>& a) noexcept { return std::sqrt(dot(a, a)); }

/// a / |a|, or empty when |a| = 0 (or is not finite).
template <class T>
std::optional<vec3<T>> try_normalize(const vec3<T>& a) noexcept {
  const T n = length(a);
  if (!(n > T(0)) || !std::isfinite(n)) return std::nullopt;
  return a / n;
}

/// a / |a|. Precondition: a ≠ 0 (asserted); if the assertion handler returns, yields a.
template <class T>
vec3<T> normalize(const vec3<T>& a) noexcept {
  const T n = length(a);
  DUALQ_ASSERT(n > T(0), "normalize(vec3): zero vector");
  return n > T(0) ? a / n : a;
}

/// Largest absolute component, the ∞-norm: used by tolerances that scale with the input.
template <class T> T max_abs(const vec3<T>& a) noexcept { return std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z))); }

}  // namespace dualq
