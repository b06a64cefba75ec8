// dualq/matrix.hpp — small column-major matrices in GLM's memory layout.
//
// mat3<T> and mat4<T> act on column vectors, like GLM: element (row, col) is stored at
// data[col * N + row], so a mat4's 16 numbers can be memcpy'd to and from glm::mat4.
// mat8<T> is the 8x8 real matrix of Goldman §1.5 (left/right multiplication by a dual
// quaternion in the basis (q0 | q1)).
#pragma once

#include <cstddef>

#include "vec3.hpp"

namespace dualq {

/// An N x N matrix of T, column-major (GLM layout). Aggregate, trivially copyable.
template <class T, std::size_t N>
struct square_matrix {
  static_assert(std::is_floating_point<T>::value, "dualq matrices need a floating-point T");
  T data[N * N];

  static constexpr std::size_t size = N;

  /// Element in row `row`, column `col`.
  constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return data[col * N + row]; }
  [[nodiscard]] constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept { return data[col * N + row]; }

  /// Column `col` as N contiguous numbers, so that m[col][row] reads like GLM's m[col][row].
  constexpr T* operator[](std::size_t col) noexcept { return data + col * N; }
  [[nodiscard]] constexpr const T* operator[](std::size_t col) const noexcept { return data + col * N; }

  [[nodiscard]] static constexpr square_matrix zero() noexcept {
    square_matrix m{};
    for (std::size_t i = 0; i < N * N; ++i) m.data[i] = T(0);
    return m;
  }
  [[nodiscard]] static constexpr square_matrix identity() noexcept {
    square_matrix m = zero();
    for (std::size_t i = 0; i < N; ++i) m(i, i) = T(1);
    return m;
  }
};

template <class T> using mat3 = square_matrix<T, 3>;
template <class T> using mat4 = square_matrix<T, 4>;
template <class T> using mat8 = square_matrix<T, 8>;
using mat3f = mat3<float>;
using mat3d = mat3<double>;
using mat4f = mat4<float>;
using mat4d = mat4<double>;

namespace detail {
/// Whether every entry of m is finite.
template <class T, std::size_t N>
[[nodiscard]] constexpr bool is_finite(const square_matrix<T, N>& m) noexcept {
  for (const T v : m.data)
    if (!is_finite(v)) return false;
  return true;
}
}  // namespace detail

/// Matrix product (A B)(i, j) = Σ_k A(i, k) B(k, j): apply B first, then A.
template <class T, std::size_t N>
[[nodiscard]] constexpr square_matrix<T, N> operator*(const square_matrix<T, N>& a, const square_matrix<T, N>& b) noexcept {
  square_matrix<T, N> c = square_matrix<T, N>::zero();
  for (std::size_t j = 0; j < N; ++j)
    for (std::size_t k = 0; k < N; ++k)
      for (std::size_t i = 0; i < N; ++i) c(i, j) += a(i, k) * b(k, j);
  return c;
}
template <class T, std::size_t N>
[[nodiscard]] constexpr square_matrix<T, N> operator+(const square_matrix<T, N>& a, const square_matrix<T, N>& b) noexcept {
  square_matrix<T, N> c{};
  for (std::size_t i = 0; i < N * N; ++i) c.data[i] = a.data[i] + b.data[i];
  return c;
}
template <class T, std::size_t N>
[[nodiscard]] constexpr square_matrix<T, N> operator-(const square_matrix<T, N>& a, const square_matrix<T, N>& b) noexcept {
  square_matrix<T, N> c{};
  for (std::size_t i = 0; i < N * N; ++i) c.data[i] = a.data[i] - b.data[i];
  return c;
}
template <class T, std::size_t N>
[[nodiscard]] constexpr square_matrix<T, N> operator*(detail::non_deduced_t<T> s, const square_matrix<T, N>& a) noexcept {
  square_matrix<T, N> c{};
  for (std::size_t i = 0; i < N * N; ++i) c.data[i] = s * a.data[i];
  return c;
}
template <class T, std::size_t N>
[[nodiscard]] constexpr bool operator==(const square_matrix<T, N>& a, const square_matrix<T, N>& b) noexcept {
  for (std::size_t i = 0; i < N * N; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}
template <class T, std::size_t N>
[[nodiscard]] constexpr bool operator!=(const square_matrix<T, N>& a, const square_matrix<T, N>& b) noexcept { return !(a == b); }

/// Aᵀ
template <class T, std::size_t N>
[[nodiscard]] constexpr square_matrix<T, N> transpose(const square_matrix<T, N>& a) noexcept {
  square_matrix<T, N> t{};
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) t(i, j) = a(j, i);
  return t;
}

/// M v for a 3x3 matrix.
template <class T>
[[nodiscard]] constexpr vec3<T> operator*(const mat3<T>& m, const vec3<T>& v) noexcept {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z,
          m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

/// det A by Gaussian elimination with partial pivoting (any N).
template <class T, std::size_t N>
[[nodiscard]] constexpr T determinant(square_matrix<T, N> a) noexcept {
  T det = T(1);
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < N; ++r) {
      const T candidate = a(r, c) < T(0) ? -a(r, c) : a(r, c);
      const T best = a(pivot, c) < T(0) ? -a(pivot, c) : a(pivot, c);
      if (candidate > best) pivot = r;
    }
    if (a(pivot, c) == T(0)) return T(0);
    if (pivot != c) {
      for (std::size_t j = 0; j < N; ++j) {
        const T tmp = a(c, j);
        a(c, j) = a(pivot, j);
        a(pivot, j) = tmp;
      }
      det = -det;
    }
    det *= a(c, c);
    for (std::size_t r = c + 1; r < N; ++r) {
      const T f = a(r, c) / a(c, c);
      for (std::size_t j = c; j < N; ++j) a(r, j) -= f * a(c, j);
    }
  }
  return det;
}

/// det A of a 3x3 matrix in closed form: the triple product col0 · (col1 × col2).
template <class T>
[[nodiscard]] constexpr T determinant(const mat3<T>& a) noexcept {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(2, 1) * a(1, 2)) -
         a(1, 0) * (a(0, 1) * a(2, 2) - a(2, 1) * a(0, 2)) +
         a(2, 0) * (a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2));
}

/// The cross-product matrix [v]×, with [v]× w = v × w.
template <class T>
[[nodiscard]] constexpr mat3<T> cross_matrix(const vec3<T>& v) noexcept {
  mat3<T> m = mat3<T>::zero();
  // clang-format off
  m(0, 1) = -v.z; m(0, 2) = v.y;
  m(1, 0) = v.z;  m(1, 2) = -v.x;
  m(2, 0) = -v.y; m(2, 1) = v.x;
  // clang-format on
  return m;
}

namespace detail {
/// The 2N x 2N block matrix [[a, 0], [c, d]] of N x N blocks: the shape of every matrix of a
/// dual map (L8, R8 and their products in motion.hpp; the 6x6 line matrix in convert.hpp).
template <class T, std::size_t N>
[[nodiscard]] constexpr square_matrix<T, 2 * N> lower_block_matrix(const square_matrix<T, N>& a,
                                                                   const square_matrix<T, N>& c,
                                                                   const square_matrix<T, N>& d) noexcept {
  square_matrix<T, 2 * N> r = square_matrix<T, 2 * N>::zero();
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      r(i, j) = a(i, j);
      r(i + N, j) = c(i, j);
      r(i + N, j + N) = d(i, j);
    }
  return r;
}
}  // namespace detail

}  // namespace dualq
