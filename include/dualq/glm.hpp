// dualq/glm.hpp — optional interop with GLM 0.9.9.x: the only dualq header that includes GLM.
//
//   to_glm(x)      dualq → GLM for vec3, quaternion, mat3, mat4, dual_quaternion
//   from_glm(x)    GLM → dualq for the same types
//
// Storage: glm::qua keeps (x, y, z, w) in memory but is constructed as glm::quat(w, x, y, z);
// both libraries are column-major, so matrices copy element for element. glm::tdualquat has
// the same real/dual split as dual_quaternion (GLM's dual part is also ½ t q0).
#pragma once

#include <cstddef>
#include <type_traits>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/norm.hpp>  // glm::mat3x4_cast uses length2 without including it (GLM 0.9.9.8)
#include <glm/gtx/dual_quaternion.hpp>

#include "dual_quaternion.hpp"
#include "matrix.hpp"

namespace dualq {

template <class T, glm::qualifier Q>
[[nodiscard]] constexpr vec3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept { return {v.x, v.y, v.z}; }
template <class T>
[[nodiscard]] constexpr glm::vec<3, T, glm::defaultp> to_glm(const vec3<T>& v) noexcept { return {v.x, v.y, v.z}; }

template <class T, glm::qualifier Q>
[[nodiscard]] constexpr quaternion<T> from_glm(const glm::qua<T, Q>& q) noexcept { return {q.w, q.x, q.y, q.z}; }
template <class T>
[[nodiscard]] constexpr glm::qua<T, glm::defaultp> to_glm(const quaternion<T>& q) noexcept { return glm::qua<T, glm::defaultp>(q.w, q.x, q.y, q.z); }

/// 3x3 and 4x4 matrices: both sides column-major, g[c][r] = m(r, c).
template <glm::length_t N, class T, glm::qualifier Q, class = std::enable_if_t<N == 3 || N == 4>>
[[nodiscard]] constexpr square_matrix<T, std::size_t(N)> from_glm(const glm::mat<N, N, T, Q>& g) noexcept {
  square_matrix<T, std::size_t(N)> m{};
  for (glm::length_t c = 0; c < N; ++c)
    for (glm::length_t r = 0; r < N; ++r) m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) = g[c][r];
  return m;
}
template <class T, std::size_t N, class = std::enable_if_t<N == 3 || N == 4>>
[[nodiscard]] constexpr glm::mat<glm::length_t(N), glm::length_t(N), T, glm::defaultp> to_glm(const square_matrix<T, N>& m) noexcept {
  glm::mat<glm::length_t(N), glm::length_t(N), T, glm::defaultp> g(T(1));
  for (std::size_t c = 0; c < N; ++c)
    for (std::size_t r = 0; r < N; ++r) g[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(r)] = m(r, c);
  return g;
}

template <class T, glm::qualifier Q>
[[nodiscard]] constexpr dual_quaternion<T> from_glm(const glm::tdualquat<T, Q>& q) noexcept { return {from_glm(q.real), from_glm(q.dual)}; }
template <class T>
[[nodiscard]] constexpr glm::tdualquat<T, glm::defaultp> to_glm(const dual_quaternion<T>& q) noexcept {
  return glm::tdualquat<T, glm::defaultp>(to_glm(q.real), to_glm(q.dual));
}

}  // namespace dualq
