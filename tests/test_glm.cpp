// Tests of dualq/glm.hpp: to_glm / from_glm round trips for vec3, quaternion, mat3, mat4 and
// dual quaternions, the storage conventions (glm::quat(w, x, y, z), column-major matrices),
// and that the converted values mean the same thing in both libraries.
#include <catch2/catch.hpp>

#include <cstddef>

#include <dualq/glm.hpp>

#include "support/approx.hpp"
#include "support/random.hpp"

using namespace dualq;
using namespace dualq::test;

TEMPLATE_TEST_CASE("to_glm and from_glm round trip exactly", "[glm]", float, double) {
  using T = TestType;
  random_source<T> rng(211);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> v = rng.vector(T(5));
    CHECK(from_glm(to_glm(v)) == v);
    const vec3<T> drawn = rng.vector(T(5));  // braced draws: evaluation order is fixed
    const glm::vec<3, T, glm::defaultp> gv(drawn.x, drawn.y, drawn.z);
    CHECK(to_glm(from_glm(gv)) == gv);

    const quaternion<T> q = rng.any_quaternion(T(2));
    CHECK(from_glm(to_glm(q)) == q);
    const quaternion<T> drawn_q = rng.any_quaternion(T(1));
    const glm::qua<T, glm::defaultp> gq(drawn_q.w, drawn_q.x, drawn_q.y, drawn_q.z);
    CHECK(to_glm(from_glm(gq)) == gq);

    mat3<T> m3{};
    for (T& x : m3.data) x = rng.uniform(T(-5), T(5));
    CHECK(from_glm(to_glm(m3)) == m3);
    mat4<T> m4{};
    for (T& x : m4.data) x = rng.uniform(T(-5), T(5));
    CHECK(from_glm(to_glm(m4)) == m4);

    const dual_quaternion<T> dq = rng.any_dual_quaternion(T(2));
    CHECK(from_glm(to_glm(dq)) == dq);
  }
}

TEMPLATE_TEST_CASE("glm.hpp keeps the storage conventions", "[glm]", float, double) {
  using T = TestType;
  // glm::quat is constructed (w, x, y, z): the scalar first, like dualq.
  const quaternion<T> q{T(1), T(2), T(3), T(4)};
  const auto g = to_glm(q);
  CHECK(g.w == T(1));
  CHECK(g.x == T(2));
  CHECK(g.y == T(3));
  CHECK(g.z == T(4));
  // Matrices: dualq m(row, col) is GLM's g[col][row] (both column-major).
  mat4<T> m = mat4<T>::zero();
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) m(r, c) = T(10 * r + c);
  const auto gm = to_glm(m);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) CHECK(gm[c][r] == T(10 * r + c));
  mat3<T> m3 = mat3<T>::zero();
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m3(r, c) = T(10 * r + c);
  const auto gm3 = to_glm(m3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) CHECK(gm3[c][r] == T(10 * r + c));
  // Dual quaternion halves.
  const dual_quaternion<T> dq{{T(1), T(2), T(3), T(4)}, {T(5), T(6), T(7), T(8)}};
  const auto gdq = to_glm(dq);
  CHECK(gdq.real == glm::qua<T, glm::defaultp>(T(1), T(2), T(3), T(4)));
  CHECK(gdq.dual == glm::qua<T, glm::defaultp>(T(5), T(6), T(7), T(8)));
}

TEMPLATE_TEST_CASE("converted values act the same in GLM and in dualq", "[glm]", float, double) {
  using T = TestType;
  random_source<T> rng(223);
  const T tol = T(32) * epsilon<T> * T(16);  // values ≤ 16, a dozen roundings each side
  for (int i = 0; i < random_cases; ++i) {
    const quaternion<T> r = rng.unit_quaternion();
    const vec3<T> v = rng.vector(T(5));
    // Rotation of a vector: glm::quat * vec3 is q v q*.
    CHECK(close(from_glm(to_glm(r) * to_glm(v)), rotate(r, v), tol));
    // Rotation matrices: glm::mat3_cast(q) is to_mat3(q).
    CHECK(close(from_glm(glm::mat3_cast(to_glm(r))), to_mat3(r), tol));
    // Matrix products and matrix × vector agree through the conversion.
    mat3<T> a{}, b{};
    for (T& x : a.data) x = rng.uniform(T(-2), T(2));
    for (T& x : b.data) x = rng.uniform(T(-2), T(2));
    CHECK(close(from_glm(to_glm(a) * to_glm(b)), a * b, tol));
    CHECK(close(from_glm(to_glm(a) * to_glm(v)), a * v, tol));
    mat4<T> c{}, d{};
    for (T& x : c.data) x = rng.uniform(T(-2), T(2));
    for (T& x : d.data) x = rng.uniform(T(-2), T(2));
    CHECK(close(from_glm(to_glm(c) * to_glm(d)), c * d, tol));
    // Hamilton products and dual quaternion products.
    const quaternion<T> s = rng.any_quaternion(T(2));
    CHECK(close(from_glm(to_glm(r) * to_glm(s)), r * s, tol));
    const dual_quaternion<T> p = rng.any_dual_quaternion(T(2)), q = rng.any_dual_quaternion(T(2));
    CHECK(close(from_glm(to_glm(p) * to_glm(q)), p * q, tol));
    // A rigid motion's dual quaternion moves points the same way in both libraries.
    const dual_quaternion<T> motion = rng.rigid_motion();
    CHECK(close(from_glm(to_glm(motion) * to_glm(v)), rotate(rotation_part(motion), v) + translation_part(motion), tol));
  }
}
