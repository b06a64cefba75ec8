// tests/test_visualization.cpp — the four invariant planes of 8-D and translations as shears
// (Goldman §1.8).
//
// Independent references: the 4x4 matrices L(q), R(q) of Goldman §1.2.1 typed in here and
// assembled into L8, R8 (Goldman §1.5.1) in this file; GLM rotations (glm::angleAxis, glm::rotate)
// and translations (glm::translate) for the 3-D meaning of the 4-D/8-D motions.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <dualq/glm.hpp>
#include <dualq/visualization.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::random_cases;
using dualq::test::random_source;

namespace {

/// L(q) and R(q) of Goldman §1.2.1 (q = (m, a, b, c)), as plain row-major arrays.
template <class T> std::array<std::array<T, 4>, 4> left4(const quaternion<T>& q) {
  const T m = q.w, a = q.x, b = q.y, c = q.z;
  return {{{m, -a, -b, -c}, {a, m, -c, b}, {b, c, m, -a}, {c, -b, a, m}}};
}
template <class T> std::array<std::array<T, 4>, 4> right4(const quaternion<T>& q) {
  const T m = q.w, a = q.x, b = q.y, c = q.z;
  return {{{m, -a, -b, -c}, {a, m, c, -b}, {b, -c, m, a}, {c, b, -a, m}}};
}
/// [[A, 0], [C, A]] (Goldman §1.5.1: L8 = [[L(q0), 0], [L(q1), L(q0)]], R8 likewise).
template <class T> mat8<T> block8(const std::array<std::array<T, 4>, 4>& a, const std::array<std::array<T, 4>, 4>& c) {
  mat8<T> m = mat8<T>::zero();
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      m(i, j) = a[i][j];
      m(i + 4, j + 4) = a[i][j];
      m(i + 4, j) = c[i][j];
    }
  return m;
}
template <class T> mat8<T> left8(const dual_quaternion<T>& q) { return block8(left4(q.real), left4(q.dual)); }
template <class T> mat8<T> right8(const dual_quaternion<T>& q) { return block8(right4(q.real), right4(q.dual)); }

template <class T> dual_quaternion<T> times(const mat8<T>& m, const dual_quaternion<T>& x) {
  const T in[8] = {x.real.w, x.real.x, x.real.y, x.real.z, x.dual.w, x.dual.x, x.dual.y, x.dual.z};
  T out[8] = {};
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t j = 0; j < 8; ++j) out[i] += m(i, j) * in[j];
  return {{out[0], out[1], out[2], out[3]}, {out[4], out[5], out[6], out[7]}};
}
template <class T> T euclidean8(const dual_quaternion<T>& x, const dual_quaternion<T>& y) {
  return x.real.w * y.real.w + x.real.x * y.real.x + x.real.y * y.real.y + x.real.z * y.real.z +
         x.dual.w * y.dual.w + x.dual.x * y.dual.x + x.dual.y * y.dual.y + x.dual.z * y.dual.z;
}

/// M maps the plane into itself, turning it by `angle`: M e1 = c e1 + s e2, M e2 = −s e1 + c e2.
template <class T> bool rotates_plane(const mat8<T>& m, const plane8<T>& p, T angle, T tol) {
  const T c = std::cos(angle), s = std::sin(angle);
  return close(times(m, p.first), c * p.first + s * p.second, tol) &&
         close(times(m, p.second), -s * p.first + c * p.second, tol);
}

}  // namespace

TEMPLATE_TEST_CASE("rotation_frame_of: orthonormal right-handed frame that rebuilds the quaternion",
                   "[visualization][1.8]", float, double) {
  using T = TestType;
  random_source<T> rng(0xf4a);
  for (int i = 0; i < random_cases; ++i) {
    const T angle = rng.uniform(T(0), T(2) * dualq::test::pi<T>);
    const vec3<T> axis = rng.unit_vector();
    const quaternion<T> q0 = quaternion<T>::rotation(angle, axis);
    const rotation_frame<T> f = rotation_frame_of(q0);
    const T tol = 16 * epsilon<T>;  // normalizations and cross products of unit vectors
    CHECK(close(length(f.axis), T(1), tol));
    CHECK(close(length(f.v), T(1), tol));
    CHECK(close(f.w, cross(f.axis, f.v), tol));
    CHECK(std::fabs(dot(f.axis, f.v)) <= tol);
    CHECK(std::fabs(dot(f.axis, f.w)) <= tol);
    CHECK(std::fabs(dot(f.v, f.w)) <= tol);
    // q0 = cos(θ/2) O + sin(θ/2) u, compared with GLM's angleAxis
    const glm::qua<T, glm::defaultp> g = glm::angleAxis(angle, to_glm(axis));
    CHECK(close(quaternion<T>::from_parts(std::cos(f.angle / T(2)), std::sin(f.angle / T(2)) * f.axis), from_glm(g), tol));
    CHECK(f.angle >= T(0));
    CHECK(f.angle <= T(2) * dualq::test::pi<T>);
  }
  const rotation_frame<T> identity = rotation_frame_of(quaternion<T>::identity());
  CHECK(identity.angle == T(0));
  CHECK(identity.axis == vec3<T>::unit_z());
  CHECK(close(identity.w, cross(identity.axis, identity.v), T(0)));
  const rotation_frame<T> full_turn = rotation_frame_of(-quaternion<T>::identity());
  CHECK(full_turn.angle == Approx(T(2) * dualq::test::pi<T>));
  const rotation_frame<T> half_turn = rotation_frame_of(quaternion<T>{0, 0, 1, 0});  // θ = π about e_y
  CHECK(half_turn.angle == Approx(dualq::test::pi<T>));
  CHECK(half_turn.axis == vec3<T>::unit_y());
}

TEMPLATE_TEST_CASE("the four planes of 8-D are mutually orthogonal and turned by L8, R8 and the sandwich",
                   "[visualization][1.8]", float, double) {
  using T = TestType;
  random_source<T> rng(0x8d);
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> rotation = {rng.unit_quaternion(), quaternion<T>::zero()};
    const rotation_frame<T> f = rotation_frame_of(rotation);
    const std::array<plane8<T>, 4> planes = invariant_planes(f);
    // the eight basis vectors are orthonormal in R⁸
    dual_quaternion<T> basis[8];
    for (std::size_t k = 0; k < 4; ++k) {
      basis[2 * k] = planes[k].first;
      basis[2 * k + 1] = planes[k].second;
    }
    const T tol = 16 * epsilon<T>;  // products of unit-frame components
    for (std::size_t a = 0; a < 8; ++a)
      for (std::size_t b = 0; b < 8; ++b) CHECK(close(euclidean8(basis[a], basis[b]), a == b ? T(1) : T(0), tol));
    CHECK(close(dot8(planes[0].second, planes[0].second), T(1), tol));

    // independent 8x8 matrices: left, right, and the two sandwiches
    const mat8<T> left = left8(rotation);
    const mat8<T> right = right8(rotation);
    const mat8<T> point_sandwich = left8(rotation) * right8(combined_conjugate(rotation));
    const mat8<T> line_sandwich = left8(rotation) * right8(quaternion_conjugate(rotation));
    const std::array<T, 4> la = left_multiplication_angles(f), ra = right_multiplication_angles(f), sa = sandwich_angles(f);
    const T map_tol = 32 * epsilon<T>;  // a 8x8 product and a frame of unit vectors
    for (std::size_t k = 0; k < 4; ++k) {
      CHECK(rotates_plane(left, planes[k], la[k], map_tol));
      CHECK(rotates_plane(right, planes[k], ra[k], map_tol));
      CHECK(rotates_plane(point_sandwich, planes[k], sa[k], map_tol));
      CHECK(rotates_plane(line_sandwich, planes[k], sa[k], map_tol));
    }
    CHECK(la[0] == f.angle / T(2));
    CHECK(ra[1] == -f.angle / T(2));
    CHECK(sa[0] == T(0));
    CHECK(sa[1] == f.angle);
    // the 3-D meaning of the sandwich on span{v, w}: GLM's rotation by θ about u
    const glm::qua<T, glm::defaultp> g = glm::angleAxis(f.angle, to_glm(f.axis));
    const vec3<T> rotated_v = from_glm(g * to_glm(f.v));
    CHECK(close(rotated_v, std::cos(sa[1]) * f.v + std::sin(sa[1]) * f.w, map_tol));
  }
}

TEMPLATE_TEST_CASE("a unit dual quaternion: rotation of the four planes followed by the translation shear",
                   "[visualization][1.8]", float, double) {
  using T = TestType;
  random_source<T> rng(0x5ea);
  for (int i = 0; i < random_cases; ++i) {
    const quaternion<T> r = rng.unit_quaternion();
    const vec3<T> t = rng.vector(T(5));
    const dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(r, t);
    const rotation_frame<T> f = rotation_frame_of(q);
    const std::array<plane8<T>, 4> planes = invariant_planes(q);
    const mat8<T> left = left8(q);
    const T tol = 8 * epsilon<T> * T(5);  // 8x8 products with entries ≤ |t|/2 + 1 ≤ 5: a few roundings
    // the ε planes stay invariant under L8(q̂), turned by θ/2
    CHECK(rotates_plane(left, planes[2], f.angle / T(2), tol));
    CHECK(rotates_plane(left, planes[3], f.angle / T(2), tol));
    // L8(q̂) = L8(T_t) L8(R): the shear of the translation after the rotation of the planes
    CHECK(close(left, translation_left_shear(t) * left8(dual_quaternion<T>{r, quaternion<T>::zero()}), tol));
    // the real planes are turned and then sheared into the dual half: (x0 | 0) ↦ (R x0 | (t/2) R x0)
    const dual_quaternion<T> image = times(left, planes[0].first);
    const quaternion<T> turned = std::cos(f.angle / T(2)) * planes[0].first.real + std::sin(f.angle / T(2)) * planes[0].second.real;
    CHECK(close(image.real, turned, tol));
    CHECK(close(image.dual, quaternion<T>::pure(T(0.5) * t) * turned, tol));

    // the picture
    const dual_quaternion_picture<T> picture = visualize(q);
    CHECK(close(picture.translation, t, 16 * epsilon<T> * T(5)));  // t = 2 vec(q1 q0*), |t| ≤ 9
    CHECK(close(picture.coordinates[0][0], std::cos(f.angle / T(2)), 8 * epsilon<T>));
    CHECK(close(picture.coordinates[0][1], std::sin(f.angle / T(2)), 8 * epsilon<T>));
    CHECK(std::fabs(picture.coordinates[1][0]) + std::fabs(picture.coordinates[1][1]) <= 8 * epsilon<T>);
    // q1 = (t/2) q0 seen in ε span{O,u}, ε span{v,w}: components of q1 in the frame
    const quaternion<T> q1 = quaternion<T>::pure(T(0.5) * t) * r;
    CHECK(close(picture.coordinates[2][0], q1.w, 16 * epsilon<T> * T(5)));
    CHECK(close(picture.coordinates[2][1], dot(q1.vector(), f.axis), 16 * epsilon<T> * T(5)));
    CHECK(close(picture.coordinates[3][0], dot(q1.vector(), f.v), 16 * epsilon<T> * T(5)));
    CHECK(close(picture.coordinates[3][1], dot(q1.vector(), f.w), 16 * epsilon<T> * T(5)));
    // the four 2-D pictures hold all of q̂: |q̂|²_R⁸ = Σ |coordinates|²
    T total = T(0);
    for (const auto& c : picture.coordinates) total += c[0] * c[0] + c[1] * c[1];
    CHECK(close(total, euclidean8(q, q), 8 * epsilon<T> * T(25)));  // sums of 8 squares of values ≤ 5
    CHECK(picture.left_angles == left_multiplication_angles(f));
    CHECK(picture.right_angles == right_multiplication_angles(f));
    CHECK(picture.sandwich_angles == sandwich_angles(f));
  }
}

TEMPLATE_TEST_CASE("translations are shears of 8-D: M - I nonzero with square zero, points move by m t",
                   "[visualization][1.8]", float, double) {
  using T = TestType;
  random_source<T> rng(0x5ea7);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> t = rng.vector(T(5));
    const dual_quaternion<T> translation = dual_quaternion<T>::translation(t);
    const mat8<T> left = translation_left_shear(t);
    const mat8<T> sandwich = translation_sandwich_shear(t);
    // the same numbers ±t/2 (and t/2 + t/2 = t, exact in binary) in both: no rounding at all
    CHECK(close(left, left8(translation), T(0)));
    CHECK(close(sandwich, left8(translation) * right8(combined_conjugate(translation)), T(0)));
    for (const mat8<T>& m : {left, sandwich}) {
      const mat8<T> nilpotent = m - mat8<T>::identity();
      CHECK_FALSE(close(nilpotent, mat8<T>::zero(), T(0.25) * max_abs(t)));  // entries of size |t|/2
      CHECK(close(nilpotent * nilpotent, mat8<T>::zero(), T(0)));            // exactly: the blocks never meet
    }
    // on mass-points m O + ε p ↦ m O + ε (p + m t), as glm::translate on (p; m)
    const vec3<T> p = rng.vector(T(5));
    const T m = rng.uniform(T(-2), T(2));
    const dual_quaternion<T> x = {{m, T(0), T(0), T(0)}, quaternion<T>::pure(p)};
    const glm::vec<4, T, glm::defaultp> g = glm::translate(glm::mat<4, 4, T, glm::defaultp>(T(1)), to_glm(t)) *
                                            glm::vec<4, T, glm::defaultp>(p.x, p.y, p.z, m);
    CHECK(close(times(sandwich, x), dual_quaternion<T>{{g.w, T(0), T(0), T(0)}, {T(0), g.x, g.y, g.z}}, 2 * epsilon<T> * T(20)));  // one product and a sum, values ≤ 20
    // and the sandwich matrix is the DQ sandwich itself on every 8-vector
    const dual_quaternion<T> any = rng.any_dual_quaternion(T(2));
    CHECK(close(times(sandwich, any), translation * any * combined_conjugate(translation), 4 * epsilon<T> * T(20)));  // two products, values ≤ 20
  }
  CHECK(translation_left_shear(vec3<T>::zero()) == mat8<T>::identity());  // no translation, no shear
}

TEMPLATE_TEST_CASE("visualization: non-unit inputs assert and are pictured as normalized",
                   "[visualization][degenerate]", float, double) {
  using T = TestType;
  dualq::test::assertion_probe probe;
  const rotation_frame<T> f = rotation_frame_of(quaternion<T>{2, 0, 0, 2});
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
  CHECK(f.angle == Approx(dualq::test::pi<T> / 2));  // frame of (1, 0, 0, 1)/√2
  CHECK(close(f.axis, vec3<T>::unit_z(), 4 * epsilon<T>));
  const rotation_frame<T> zero = rotation_frame_of(quaternion<T>::zero());
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
  CHECK(zero.angle == T(0));
  CHECK(zero.axis == vec3<T>::unit_z());
  const dual_quaternion_picture<T> p = visualize(dual_quaternion<T>{{0, 0, 3, 0}, {1, 0, 0, 0}});  // not unit
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(3));
  CHECK(p.frame.angle == Approx(dualq::test::pi<T>));
  CHECK(close(p.frame.axis, vec3<T>::unit_y(), T(0)));
  // a pure translation: θ = 0, all rotation angles 0, the picture still shows t
  const dual_quaternion_picture<T> shift = visualize(dual_quaternion<T>::translation(vec3<T>{1, 2, 3}));
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(3));
  CHECK(shift.frame.angle == T(0));
  CHECK(close(shift.translation, vec3<T>{1, 2, 3}, T(0)));
  CHECK(shift.coordinates[2][0] == T(0));
  CHECK(shift.coordinates[2][1] == T(1.5));  // (t/2)·u with u = e_z
}
