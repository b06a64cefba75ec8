// Tests for dualq/quaternion.hpp (Goldman §1.2.1, 1.6.1): the Hamilton product and rotations
// against GLM (quaternions and 4x4 matrices), exp/log/pow identities, slerp against
// glm::slerp, and Shepperd's matrix conversion including 180° rotations.
#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <dualq/glm.hpp>
#include <dualq/quaternion.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::close_up_to_sign;
using dualq::test::pi;

TEMPLATE_TEST_CASE("quaternion product is Hamilton's, as GLM computes it", "[quaternion]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(201);
  const T tol = 16 * epsilon<T>;  // four products and three sums of values ≤ 1 per component
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> p = rng.any_quaternion(), q = rng.any_quaternion(), r = rng.any_quaternion();
    CHECK(close(p * q, from_glm(to_glm(p) * to_glm(q)), tol));
    // (m O + u)(n O + v) = (mn − u·v) O + m v + n u + u × v
    const quaternion<T> by_parts = quaternion<T>::from_parts(
        p.w * q.w - dot(p.vector(), q.vector()), p.w * q.vector() + q.w * p.vector() + cross(p.vector(), q.vector()));
    CHECK(close(p * q, by_parts, tol));
    CHECK(close((p * q) * r, p * (q * r), 4 * tol));
    CHECK(close(conjugate(p * q), conjugate(q) * conjugate(p), tol));
    CHECK(close(dot(p, q), (p * conjugate(q) + q * conjugate(p)).w / 2, tol));
    CHECK(close(norm_squared(p * q), norm_squared(p) * norm_squared(q), 4 * tol));
    CHECK(close(p * conjugate(p), quaternion<T>{norm_squared(p), 0, 0, 0}, tol));
    if (norm(p) > T(0.1)) {
      // q⁻¹ = q*/|q|²: the quotient by |q|² ≥ 0.01 amplifies roundings ≤ 100×.
      CHECK(close(p * inverse(p), quaternion<T>::identity(), 400 * tol));
      CHECK(close(inverse(p), from_glm(glm::inverse(to_glm(p))), 400 * tol));
      CHECK(is_unit(normalize(p)));
      CHECK(close(normalize(p), from_glm(glm::normalize(to_glm(p))), 4 * tol));
    }
  }
  // i² = j² = k² = ijk = −1
  const quaternion<T> i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1}, minus_one{-1, 0, 0, 0};
  CHECK(i * i == minus_one);
  CHECK(j * j == minus_one);
  CHECK(k * k == minus_one);
  CHECK(i * j * k == minus_one);
  CHECK(i * j == k);
}

TEMPLATE_TEST_CASE("quaternion rotations agree with glm::angleAxis and glm::rotate", "[quaternion]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(202);
  const T tol = 64 * epsilon<T>;  // trig of angles ≤ π plus a dozen roundings, values ≤ 5
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const T angle = rng.angle();
    const vec3<T> axis = rng.unit_vector();
    const vec3<T> v = rng.vector(5);
    const quaternion<T> q = quaternion<T>::rotation(angle, axis);
    CHECK(close(q, from_glm(glm::angleAxis(angle, to_glm(axis))), tol));
    CHECK(is_unit(q));
    const auto matrix = glm::rotate(glm::mat<4, 4, T, glm::defaultp>(T(1)), angle, to_glm(axis));
    const auto expected = matrix * glm::vec<4, T, glm::defaultp>(v.x, v.y, v.z, T(0));
    CHECK(close(rotate(q, v), vec3<T>{expected.x, expected.y, expected.z}, 5 * tol));
    // rotate is the sandwich q v q*.
    CHECK(close(rotate(q, v), (q * quaternion<T>::pure(v) * conjugate(q)).vector(), 5 * tol));
    // A non-unit axis is normalized; the rotation does not depend on its length.
    CHECK(close(quaternion<T>::rotation(angle, T(3) * axis), q, tol));
    CHECK(close(to_mat3(q), from_glm(glm::mat3_cast(to_glm(q))), tol));
  }
}

TEMPLATE_TEST_CASE("quaternion exp, log and pow", "[quaternion]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(203);
  const T tol = 256 * epsilon<T>;  // transcendental functions of angles ≤ π and exps of values ≤ 1
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> q = rng.unit_quaternion();
    const quaternion<T> any = rng.any_quaternion();
    const quaternion<T> pure_small = quaternion<T>::pure(rng.vector(T(1.5)));
    CHECK(close(exp(log(q)), q, tol));
    if (norm(any) > T(0.1)) CHECK(close(exp(log(any)), any, tol));
    CHECK(close(log(exp(pure_small)), pure_small, tol));  // |v| < π: principal branch
    // Tiny angles, where sin|v|/|v| is evaluated by its series: compare with the Taylor
    // polynomials cos a ≈ 1 − a²/2, sin a / a ≈ 1 − a²/6 (remainders below 1e-24).
    const vec3<T> tiny = rng.vector(T(1e-6));
    const T a2 = length_squared(tiny);
    CHECK(close(exp(quaternion<T>::pure(tiny)), quaternion<T>::from_parts(1 - a2 / 2, (1 - a2 / 6) * tiny), epsilon<T>));
    // exp equals its power series Σ ξᵏ/k! (summed to 30 terms: remainder < 2^30/30! ≈ 4e-24).
    quaternion<T> term = quaternion<T>::identity(), series = quaternion<T>::identity();
    const quaternion<T> xi = T(0.5) * any;
    for (int k = 1; k < 30; ++k) {
      term = (term * xi) / static_cast<T>(k);
      series += term;
    }
    CHECK(close(exp(xi), series, tol));
    // Powers: qᵃ qᵇ = q^(a+b) and the half-angle form cos(tθ/2) + sin(tθ/2) u.
    const T a = rng.uniform(-2, 2), b = rng.uniform(-2, 2);
    CHECK(close(pow(q, a) * pow(q, b), pow(q, a + b), tol));
    const T angle = rng.uniform(T(0.01), pi<T> - T(0.01));
    const vec3<T> axis = rng.unit_vector();
    CHECK(close(pow(quaternion<T>::rotation(angle, axis), a), quaternion<T>::rotation(a * angle, axis), tol));
    CHECK(close(pow(q, T(2)), q * q, tol));
  }
  // Degenerate cases (Goldman Appendix A): log and pow of 0 and of −O are not determined.
  CHECK_FALSE(try_log(quaternion<T>::zero()).has_value());
  CHECK_FALSE(try_log(quaternion<T>{-2, 0, 0, 0}).has_value());
  CHECK_FALSE(try_pow(quaternion<T>{-1, 0, 0, 0}, T(0.5)).has_value());
  CHECK(try_log(quaternion<T>{2, 0, 0, 0}).has_value());
  CHECK(close(*try_log(quaternion<T>{2, 0, 0, 0}), quaternion<T>{std::log(T(2)), 0, 0, 0}, tol));
  CHECK(close(log(quaternion<T>::rotation(pi<T>, vec3<T>::unit_x())), quaternion<T>{0, pi<T> / 2, 0, 0}, tol));
  dualq::test::assertion_probe probe;
  CHECK(log(quaternion<T>::zero()) == quaternion<T>::zero());
  CHECK(pow(quaternion<T>{-1, 0, 0, 0}, T(0.5)) == quaternion<T>::identity());
  CHECK(inverse(quaternion<T>::zero()) == quaternion<T>::zero());
  CHECK(normalize(quaternion<T>::zero()) == quaternion<T>::zero());
  CHECK(quaternion<T>::rotation(1, vec3<T>::zero()) == quaternion<T>::identity());
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(5));
  CHECK_FALSE(try_inverse(quaternion<T>::zero()).has_value());
  CHECK_FALSE(try_normalize(quaternion<T>::zero()).has_value());
  CHECK_FALSE(try_normalize(quaternion<T>{std::numeric_limits<T>::infinity(), 0, 0, 0}).has_value());
}

TEMPLATE_TEST_CASE("slerp agrees with glm::slerp and takes the shortest arc", "[quaternion][slerp]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(204);
  const T tol = 64 * epsilon<T>;  // a few trig evaluations of angles ≤ π
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> p = rng.unit_quaternion(), q = rng.unit_quaternion();
    const T t = rng.unit_interval();
    const quaternion<T> result = slerp(p, q, t);
    CHECK(is_unit(result));
    // glm::slerp also flips q for a negative dot (shortest path) in 0.9.9.8.
    CHECK(close(result, from_glm(glm::slerp(to_glm(p), to_glm(q), t)), tol));
    CHECK(close(slerp(p, q, T(0)), p, tol));
    CHECK(close_up_to_sign(slerp(p, q, T(1)), q, tol));
    // p (p* q)^t with q on p's hemisphere.
    const quaternion<T> q_near = dot(p, q) < 0 ? -q : q;
    CHECK(close(result, p * pow(conjugate(p) * q_near, t), 4 * tol));
    // The rotation angle to the result is t times the whole angle (constant angular speed).
    const T whole = T(2) * std::acos(std::fmin(T(1), std::fabs(dot(p, q))));
    const T part = T(2) * std::acos(std::fmin(T(1), std::fabs(dot(p, result))));
    if (whole > T(0.1)) CHECK(close(part, t * whole, T(1e-2) * (std::is_same<T, float>::value ? T(1) : T(1e-6))));
  }
  // Identical and antipodal ends, and extrapolation outside [0, 1].
  const quaternion<T> p = quaternion<T>::rotation(T(0.3), vec3<T>::unit_y());
  CHECK(close(slerp(p, p, T(0.7)), p, tol));
  CHECK(close(slerp(p, -p, T(0.7)), p, tol));
  const quaternion<T> q = quaternion<T>::rotation(T(0.9), vec3<T>::unit_y());
  CHECK(close(slerp(p, q, T(2)), quaternion<T>::rotation(T(1.5), vec3<T>::unit_y()), tol));
  CHECK(close(slerp(p, q, T(-1)), quaternion<T>::rotation(T(-0.3), vec3<T>::unit_y()), tol));
}

TEMPLATE_TEST_CASE("rotation matrices round trip through Shepperd's method", "[quaternion][matrix]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(205);
  const T tol = 32 * epsilon<T>;  // products of unit values; Shepperd never divides by < 1/2
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> q = rng.unit_quaternion();
    const mat3<T> m = to_mat3(q);
    CHECK(is_rotation(m));
    CHECK(close(determinant(m), T(1), tol));
    const quaternion<T> back = from_mat3(m);
    CHECK(back.w >= T(0));
    CHECK(close_up_to_sign(back, q, tol));
    CHECK(close(to_mat3(back), m, tol));
    // The matrix acts as the quaternion does.
    const vec3<T> v = rng.vector(2);
    CHECK(close(m * v, rotate(q, v), 4 * tol));
    CHECK(close(*try_from_mat3(m), back, tol));
  }
  // 180° rotations (trace = −1) about random and axis-aligned axes: the scalar part is 0.
  for (int i = 0; i < 200; ++i) {
    const vec3<T> axis = i < 3 ? vec3<T>{T(i == 0), T(i == 1), T(i == 2)} : rng.unit_vector();
    const quaternion<T> half_turn = quaternion<T>::rotation(pi<T>, axis);
    const quaternion<T> back = from_mat3(to_mat3(half_turn));
    CHECK(close_up_to_sign(back, half_turn, tol));
    CHECK(is_unit(back));
  }
  // Not rotations: a scale, a reflection, a shear.
  mat3<T> scaled = mat3<T>::identity();
  scaled(0, 0) = T(1.01);
  mat3<T> reflection = mat3<T>::identity();
  reflection(2, 2) = T(-1);
  mat3<T> shear = mat3<T>::identity();
  shear(0, 1) = T(0.01);
  CHECK_FALSE(try_from_mat3(scaled).has_value());
  CHECK_FALSE(try_from_mat3(reflection).has_value());
  CHECK_FALSE(try_from_mat3(shear).has_value());
  CHECK(try_from_mat3(mat3<T>::identity()).has_value());
}

TEST_CASE("quaternion algebra is constexpr and the type trivially copyable", "[quaternion][constexpr]") {
  constexpr quaternion<double> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  static_assert(i * j == quaternion<double>{0, 0, 0, 1}, "ij = k");
  static_assert(conjugate(i) == quaternion<double>{0, -1, 0, 0}, "conjugate");
  static_assert(dot(i, i) == 1, "dot");
  static_assert(inverse(quaternion<double>{2, 0, 0, 0}).w == 0.5, "inverse");
  static_assert(rotate(quaternion<double>::identity(), vec3<double>{1, 2, 3}) == vec3<double>{1, 2, 3}, "rotate");
  static_assert(std::is_trivially_copyable<quaternion<float>>::value, "trivially copyable");
  static_assert(std::is_standard_layout<quaternion<double>>::value, "standard layout");
  CHECK(true);
}
