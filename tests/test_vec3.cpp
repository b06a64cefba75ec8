// Tests for dualq/vec3.hpp and dualq/matrix.hpp: the 3-vector identities of the book's
// cross-product appendix and the small matrices, against GLM.
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include <dualq/glm.hpp>
#include <dualq/matrix.hpp>
#include <dualq/vec3.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;

TEMPLATE_TEST_CASE("vec3 products and the cross-product identities (Goldman, appendix)", "[vec3]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(401);
  const T tol = 32 * epsilon<T>;  // triple products of values ≤ 1
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const vec3<T> a = rng.vector(), b = rng.vector(), c = rng.vector(), d = rng.vector();
    CHECK(close(cross(a, b), from_glm(glm::cross(to_glm(a), to_glm(b))), tol));
    CHECK(close(dot(a, b), glm::dot(to_glm(a), to_glm(b)), tol));
    CHECK(close(length(a), glm::length(to_glm(a)), tol));
    CHECK(close(cross(a, cross(b, c)), dot(a, c) * b - dot(a, b) * c, tol));
    CHECK(close(dot(cross(a, b), c), dot(a, cross(b, c)), tol));
    CHECK(close(length_squared(cross(a, b)), length_squared(a) * length_squared(b) - dot(a, b) * dot(a, b), tol));
    CHECK(close(dot(cross(a, b), cross(c, d)), dot(a, c) * dot(b, d) - dot(a, d) * dot(b, c), tol));
    CHECK(close(cross(a, cross(b, c)) + cross(b, cross(c, a)) + cross(c, cross(a, b)), vec3<T>::zero(), tol));
    if (length(a) > T(0.1)) {
      CHECK(close(length(normalize(a)), T(1), tol));
      CHECK(close(*try_normalize(a), normalize(a), T(0)));
    }
  }
  CHECK_FALSE(try_normalize(vec3<T>::zero()).has_value());
  dualq::test::assertion_probe probe;
  CHECK(normalize(vec3<T>::zero()) == vec3<T>::zero());
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("matrices: column-major products and determinants, as GLM", "[matrix]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(402);
  const T tol = 64 * epsilon<T>;  // 4-term dot products of values ≤ 1, determinants of 4x4
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    mat4<T> a{}, b{};
    for (auto& e : a.data) e = rng.uniform(-1, 1);
    for (auto& e : b.data) e = rng.uniform(-1, 1);
    CHECK(close(a * b, from_glm(to_glm(a) * to_glm(b)), tol));
    CHECK(close(transpose(a), from_glm(glm::transpose(to_glm(a))), T(0)));
    CHECK(close(determinant(a), glm::determinant(to_glm(a)), tol));
    CHECK(close(determinant(a * b), determinant(a) * determinant(b), tol));
    mat3<T> m{};
    for (auto& e : m.data) e = rng.uniform(-1, 1);
    const vec3<T> v = rng.vector();
    CHECK(close(m * v, from_glm(to_glm(m) * to_glm(v)), tol));
    const vec3<T> w = rng.vector();
    CHECK(close(cross_matrix(v) * w, cross(v, w), tol));
  }
  // (row, col) addressing matches GLM's m[col][row].
  mat4<T> m = mat4<T>::identity();
  m(0, 3) = 7;  // translation x
  CHECK(to_glm(m)[3][0] == T(7));
  CHECK(determinant(mat8<T>::identity()) == T(1));
  CHECK(determinant(mat3<T>::zero()) == T(0));
}

TEMPLATE_TEST_CASE("vec3 components by index", "[vec3]", float, double) {
  using T = TestType;
  vec3<T> v{T(1), T(2), T(3)};
  CHECK(v[0] == T(1));
  CHECK(v[1] == T(2));
  CHECK(v[2] == T(3));
  v[1] = T(7);
  CHECK(v.y == T(7));
  constexpr vec3<double> c{4, 5, 6};
  static_assert(c[2] == 6, "constexpr index");
  dualq::test::assertion_probe probe;
  CHECK(v[3] == T(3));  // out of range: asserted, yields z
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("matrices index columns like GLM: m[col][row] == m(row, col)", "[matrix]", float, double) {
  using T = TestType;
  mat4<T> m{};
  for (std::size_t i = 0; i < 16; ++i) m.data[i] = T(i);
  const auto g = to_glm(m);
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t r = 0; r < 4; ++r) {
      CHECK(m[c][r] == m(r, c));
      CHECK(m[c][r] == g[static_cast<int>(c)][static_cast<int>(r)]);
    }
  m[3][0] = T(-7);
  CHECK(m(0, 3) == T(-7));
}
