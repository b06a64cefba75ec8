// Tests of dualq/motion.hpp (Goldman §1.4, 1.5.1) and of the motion builders of
// dual_quaternion.hpp: every motion against an independently built GLM 4x4 matrix, every
// closed form against its sandwich, reflections against the Householder matrix, and the
// 8x8 matrices against the dual quaternion products and the dual dot product.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include <dualq/motion.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/glm_reference.hpp"
#include "support/random.hpp"

using namespace dualq;
using namespace dualq::test;

namespace {

/// Compares transform(q, x) with the GLM matrix m on a random point, mass-point, point at
/// infinity, vector, plane and line. `tol` is absolute for values of the size produced by
/// the random generators (coordinates ≤ 5) after the motion.
template <class T>
void check_against_matrix(const dual_quaternion<T>& q, const glm_mat4<T>& m, random_source<T>& rng, T tol) {
  const point<T> p = rng.any_point();
  CHECK(close(transform(q, p), glm_apply(m, p), tol));
  const vec3<T> weighted_position = rng.vector(T(5));  // own statements: argument order is unspecified
  const T weighted_mass = rng.uniform(T(-2), T(2));
  const point<T> weighted = point<T>::with_mass(weighted_position, weighted_mass);
  CHECK(close(transform(q, weighted), glm_apply(m, weighted), T(2) * tol));  // mass ≤ 2 scales the values
  const point<T> direction = point<T>::at_infinity(rng.vector(T(5)));
  CHECK(close(transform(q, direction), glm_apply(m, direction), tol));
  const vec3<T> v = rng.vector(T(5));
  CHECK(close(transform(q, v), glm_apply(m, v), tol));
  const plane<T> pl = rng.any_plane();
  CHECK(close(transform(q, pl), glm_apply(m, pl), tol));
  const line<T> l = rng.any_line();
  CHECK(close(transform(q, l), glm_apply(m, l), tol));
}

/// The affine position p/m of a mass-point with m ≠ 0 (test helper).
template <class T>
vec3<T> position(const point<T>& x) { return x.weighted_position / x.mass; }

/// A random point on the plane: a random point projected orthogonally onto it.
template <class T>
vec3<T> point_on(const plane<T>& pl, random_source<T>& rng) {
  const vec3<T> x = rng.vector(T(5));
  const T n2 = length_squared(pl.normal);
  return x - ((dot(pl.normal, x) + pl.offset) / n2) * pl.normal;
}

/// A random point on the line: closest point to O plus a multiple of the direction.
template <class T>
vec3<T> point_on(const line<T>& l, random_source<T>& rng) {
  const T v2 = length_squared(l.direction);
  return cross(l.direction, l.moment) / v2 + rng.uniform(T(-3), T(3)) * l.direction;
}

/// A random motion from one of the builders (rigid_motion, rotation about a line through
/// a random point, screw, translation), with its independently built GLM matrix.
template <class T>
std::pair<dual_quaternion<T>, glm_mat4<T>> random_motion_with_matrix(random_source<T>& rng) {
  const T angle = rng.angle();
  const vec3<T> u = rng.unit_vector() * rng.uniform(T(0.5), T(2));
  const vec3<T> a = rng.vector(T(2));
  const T choice = rng.unit_interval();
  if (choice < T(0.25)) {
    const vec3<T> t = rng.vector(T(2));
    const quaternion<T> r = quaternion<T>::rotation(angle, u);
    return {dual_quaternion<T>::from_rotation_translation(r, t),
            glm_rigid(glm::angleAxis(angle, glm::normalize(to_glm(u))), t)};
  }
  if (choice < T(0.5)) {
    return {dual_quaternion<T>::rotation(angle, line<T>::from_point_direction(a, u)),
            glm_rotation_about_line(angle, a, u)};
  }
  if (choice < T(0.75)) {
    const T d = rng.uniform(T(-2), T(2));
    return {dual_quaternion<T>::screw(angle, d, line<T>::from_point_direction(a, u)),
            glm_screw(angle, d, a, u)};
  }
  const vec3<T> t = rng.vector(T(2));
  return {dual_quaternion<T>::translation(t), glm_translation(t)};
}

}  // namespace

// ---- the motion builders against GLM (Goldman §1.4.1 – 1.4.3) ---------------------------------

TEMPLATE_TEST_CASE("motions match independently built GLM matrices", "[motion][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(20240301);
  // Outputs have size ≤ 40 (coordinates ≤ 5 moved by translations ≤ 20); both sides take
  // ~30 roundings (GLM's inverse for planes a few more): 64 ulps of 40.
  const T tol = T(64) * epsilon<T> * T(40);

  SECTION("translation(t) is glm::translate") {
    for (int i = 0; i < random_cases; ++i) {
      const vec3<T> t = rng.vector(T(5));
      check_against_matrix(dual_quaternion<T>::translation(t), glm_translation(t), rng, tol);
    }
  }
  SECTION("rotation(angle, axis) is glm::rotate about the axis through O") {
    for (int i = 0; i < random_cases; ++i) {
      const T angle = rng.angle();
      const vec3<T> axis = rng.unit_vector() * rng.uniform(T(0.1), T(3));  // not unit on purpose
      check_against_matrix(dual_quaternion<T>::rotation(angle, axis), glm_rotation(angle, axis), rng, tol);
    }
  }
  SECTION("rotation(angle, line) is translate(a) rotate(angle, u) translate(-a)") {
    for (int i = 0; i < random_cases; ++i) {
      const T angle = rng.angle();
      const vec3<T> a = rng.vector(T(5));
      const vec3<T> u = rng.unit_vector() * rng.uniform(T(0.1), T(3));
      const line<T> axis = line<T>::from_point_direction(a, u);
      check_against_matrix(dual_quaternion<T>::rotation(angle, axis), glm_rotation_about_line(angle, a, u), rng, tol);
    }
  }
  SECTION("screw(angle, d, line) is translate(d u) times the rotation about the line") {
    for (int i = 0; i < random_cases; ++i) {
      const T angle = rng.angle();
      const T d = rng.uniform(T(-5), T(5));
      const vec3<T> a = rng.vector(T(5));
      const vec3<T> u = rng.unit_vector() * rng.uniform(T(0.1), T(3));
      const line<T> axis = line<T>::from_point_direction(a, u);
      check_against_matrix(dual_quaternion<T>::screw(angle, d, axis), glm_screw(angle, d, a, u), rng, tol);
    }
  }
  SECTION("from_rotation_translation(r, t) is translate(t) mat4_cast(r): rotate first") {
    for (int i = 0; i < random_cases; ++i) {
      const T angle = rng.angle();
      const vec3<T> u = rng.unit_vector();
      const vec3<T> t = rng.vector(T(5));
      const auto q = dual_quaternion<T>::from_rotation_translation(quaternion<T>::rotation(angle, u), t);
      check_against_matrix(q, glm_rigid(glm::angleAxis(angle, to_glm(u)), t), rng, tol);
    }
  }
}

TEMPLATE_TEST_CASE("rotation_part and translation_part read x -> R x + t off the motion", "[motion][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(7);
  const T tol = T(64) * epsilon<T> * T(20);  // translations ≤ 20, a dozen roundings each side
  for (int i = 0; i < random_cases; ++i) {
    const T angle = rng.angle();
    const vec3<T> a = rng.vector(T(5));
    const vec3<T> u = rng.unit_vector();
    const T d = rng.uniform(T(-5), T(5));
    const auto q = dual_quaternion<T>::screw(angle, d, line<T>::from_point_direction(a, u));
    const glm_mat4<T> m = glm_screw(angle, d, a, u);
    // The translation is the image of the origin; the rotation is the image of vectors.
    CHECK(close(translation_part(q), vec3<T>{m[3][0], m[3][1], m[3][2]}, tol));
    const vec3<T> v = rng.unit_vector();
    CHECK(close(rotate(rotation_part(q), v), glm_apply(m, v), tol));
  }
}

TEMPLATE_TEST_CASE("screw motions satisfy Chasles: rotation and slide along the axis commute", "[motion]", float, double) {
  using T = TestType;
  random_source<T> rng(77);
  const T tol = T(64) * epsilon<T> * T(20);  // products of O(1) rotations and translations ≤ 20
  for (int i = 0; i < random_cases; ++i) {
    const T angle = rng.angle();
    const T d = rng.uniform(T(-5), T(5));
    const vec3<T> a = rng.vector(T(5));
    const vec3<T> u = rng.unit_vector();
    const line<T> axis = line<T>::from_point_direction(a, u);
    const auto rotation = dual_quaternion<T>::rotation(angle, axis);
    const auto slide = dual_quaternion<T>::translation(d * u);
    const auto screw = dual_quaternion<T>::screw(angle, d, axis);
    CHECK(close(screw, slide * rotation, tol));
    CHECK(close(screw, rotation * slide, tol));
    // Points of the axis slide by d u.
    const vec3<T> on_axis = a + rng.uniform(T(-2), T(2)) * u;
    CHECK(close(position(transform(screw, point<T>::at(on_axis))), on_axis + d * u, tol));
  }
}

// ---- closed forms against sandwiches (Goldman §1.4.1) -------------------------------------------

TEMPLATE_TEST_CASE("closed forms equal their sandwiches for every dual quaternion", "[motion][sandwich]", float, double) {
  using T = TestType;
  random_source<T> rng(11);
  // Arbitrary (non-unit) q with components ≤ 2 and elements ≤ 5: values ≤ 4·4·5·... ≈ 300;
  // the sandwich takes two dual-quaternion products (~50 roundings): 64 ulps of 512.
  const T tol = T(64) * epsilon<T> * T(512);
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.any_dual_quaternion(T(2));
    const vec3<T> p_position = rng.vector(T(5));  // own statements: argument order is unspecified
    const T p_mass = rng.uniform(T(-2), T(2));
    const point<T> p = point<T>::with_mass(p_position, p_mass);
    CHECK(close(transform(q, p), transform_by_sandwich(q, p), tol));
    const point<T> direction = point<T>::at_infinity(rng.vector(T(5)));
    CHECK(close(transform(q, direction), transform_by_sandwich(q, direction), tol));
    const vec3<T> v = rng.vector(T(5));
    CHECK(close(transform(q, v), transform_by_sandwich(q, v), tol));
    const plane<T> pl{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    CHECK(close(transform(q, pl), transform_by_sandwich(q, pl), tol));
    // Lines: the closed form is the sandwich too, but only a unit q moves lines.
    const dual_quaternion<T> unit_q = rng.rigid_motion();
    const line<T> l = rng.any_line();
    CHECK(close(transform(unit_q, l), transform_by_sandwich(unit_q, l), T(64) * epsilon<T> * T(32)));  // values ≤ 32
  }
}

TEMPLATE_TEST_CASE("the closed forms are constexpr", "[motion]", float, double) {
  using T = TestType;
  constexpr auto q = dual_quaternion<T>::translation({T(1), T(2), T(3)});
  constexpr point<T> moved = transform(q, point<T>::at({T(0.5), T(0), T(-1)}));
  static_assert(moved == point<T>{{T(1.5), T(2), T(2)}, T(1)}, "translation moves points by t");
  constexpr vec3<T> v = transform(q, vec3<T>{T(1), T(0), T(0)});
  static_assert(v == vec3<T>{T(1), T(0), T(0)}, "translations do not move vectors");
  constexpr plane<T> pl = transform(q, plane<T>{{T(0), T(0), T(1)}, T(0)});
  static_assert(pl == plane<T>{{T(0), T(0), T(1)}, T(-3)}, "z = 0 moves to z = 3");
  CHECK(moved.mass == T(1));
}

TEMPLATE_TEST_CASE("non-unit dual quaternions move points and planes projectively (Goldman §1.5.2)", "[motion][degenerate]", float, double) {
  using T = TestType;
  random_source<T> rng(13);
  for (int i = 0; i < random_cases; ++i) {
    // q̂ = |q̂| n̂ for a unit n̂ and a dual scalar |q̂| = a + b ε (a ≠ 0), then an arbitrary q̂.
    const dual_quaternion<T> n = rng.rigid_motion();
    const dual_number<T> scale{rng.uniform(T(0.5), T(2)), rng.uniform(T(-2), T(2))};
    const dual_quaternion<T> scaled_q = scale * n;
    const dual_quaternion<T> arbitrary = rng.any_dual_quaternion(T(1)) + dual_quaternion<T>::identity() * T(2);
    for (const dual_quaternion<T>& q : {scaled_q, arbitrary}) {
      const dual_quaternion<T> unit = normalize(q);
      const T n2 = norm_squared(q.real);
      // Values ≤ 64 after dividing by |q0|² ≥ 1/4; ~40 roundings including normalize.
      const T tol = T(64) * epsilon<T> * T(64);
      const point<T> p = rng.any_point();
      const point<T> moved = transform(q, p);
      CHECK(close(moved.mass, n2 * p.mass, tol));
      CHECK(close(position(moved), position(transform(unit, p)), tol));
      const plane<T> pl = rng.any_plane();
      const plane<T> moved_plane = transform(q, pl);
      const plane<T> unit_plane = transform(unit, pl);
      CHECK(close(plane<T>{moved_plane.normal / n2, moved_plane.offset / n2}, unit_plane, tol));
      CHECK(close(transform(q, p.weighted_position) / n2, transform(unit, p.weighted_position), tol));
    }
  }
}

TEMPLATE_TEST_CASE("lines need a unit dual quaternion (Goldman §1.5.2)", "[motion][degenerate]", float, double) {
  using T = TestType;
  random_source<T> rng(17);
  int broken = 0;
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> n = rng.rigid_motion();
    const dual_number<T> scale{rng.uniform(T(0.5), T(2)), rng.uniform(T(0.5), T(2))};
    const dual_quaternion<T> q = scale * n;  // q0·q1 = a b ≠ 0: not unit
    const line<T> l = rng.any_line();
    // The sandwich of the non-unit q is (a² v', a² m' + 2ab v'): v·m = 2 a³ b |v|² ≠ 0.
    const line<T> sandwiched = transform_by_sandwich(q, l);
    const T expected = T(2) * scale.real * scale.real * scale.real * scale.dual;
    CHECK(close(dot(sandwiched.direction, sandwiched.moment), expected, T(64) * epsilon<T> * T(256)));  // values ≤ 256
    if (std::fabs(dot(sandwiched.direction, sandwiched.moment)) > T(0.1)) ++broken;
    // Renormalized, it moves the line rigidly: still a Plücker line.
    const line<T> moved = transform(normalize(q), l);
    CHECK(std::fabs(dot(moved.direction, moved.moment)) <= T(64) * epsilon<T> * T(32));  // |m| ≤ 32
    CHECK(close(moved, transform(n, l), T(64) * epsilon<T> * T(32)));
  }
  CHECK(broken == random_cases);

  SECTION("transform(non-unit, line) asserts and returns the sandwich") {
    assertion_probe probe;
    const dual_quaternion<T> q = T(2) * rng.rigid_motion();
    const line<T> l = rng.any_line();
    const line<T> result = transform(q, l);
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(close(result, transform_by_sandwich(q, l), T(64) * epsilon<T> * T(128)));  // values ≤ 128
  }
  SECTION("a unit dual quaternion does not assert") {
    assertion_probe probe;
    const dual_quaternion<T> motion_for_line = rng.rigid_motion();
    static_cast<void>(transform(motion_for_line, rng.any_line()));
    CHECK(probe.failures() == 0);
  }
}

TEMPLATE_TEST_CASE("normalize gives the unit dual quaternion with the same action", "[motion][normalize]", float, double) {
  using T = TestType;
  random_source<T> rng(19);
  const T tol = T(64) * epsilon<T> * T(16);  // O(1) components, a dozen roundings
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.any_dual_quaternion(T(1)) + T(2) * dual_quaternion<T>::identity();
    const dual_quaternion<T> n = normalize(q);
    CHECK(is_unit(n, T(16) * epsilon<T>));  // unit to a few roundings
    CHECK(close(normalize(n), n, tol));     // idempotent
    // q = |q| n with the dual norm |q| (Goldman §1.5.2).
    CHECK(close(norm(q) * n, q, tol));
  }
  SECTION("q0 = 0 has no normalization") {
    CHECK_FALSE(try_normalize(dual_quaternion<T>{quaternion<T>::zero(), {T(1), T(2), T(3), T(4)}}).has_value());
  }
}

// ---- composition (Goldman §1.4.1) -----------------------------------------------------------------

TEMPLATE_TEST_CASE("chains of 2 to 16 motions agree with GLM matrix products, both ways", "[motion][glm][composition]", float, double) {
  using T = TestType;
  random_source<T> rng(23);
  // Up to 16 motions with translations ≤ 7 each: values ≤ 128; the error grows linearly
  // with the chain (16 × ~30 roundings): 512 ulps of 128.
  const T tol = T(512) * epsilon<T> * T(128);
  for (int i = 0; i < random_cases; ++i) {
    const int count = 2 + static_cast<int>(rng.unit_interval() * T(15));  // 2 … 16
    dual_quaternion<T> composed = dual_quaternion<T>::identity();
    glm_mat4<T> matrix(T(1));
    const point<T> p = rng.any_point();
    const line<T> l = rng.any_line();
    const plane<T> pl = rng.any_plane();
    point<T> stepwise = p;
    line<T> stepwise_line = l;
    plane<T> stepwise_plane = pl;
    for (int k = 0; k < count; ++k) {
      const auto [q, m] = random_motion_with_matrix(rng);
      composed = q * composed;  // q after everything so far
      matrix = m * matrix;
      stepwise = transform(q, stepwise);
      stepwise_line = transform(q, stepwise_line);
      stepwise_plane = transform(q, stepwise_plane);
    }
    CHECK(is_unit(composed, T(64) * epsilon<T> * T(count)));  // drift grows with the chain
    CHECK(close(transform(composed, p), glm_apply(matrix, p), tol));
    CHECK(close(stepwise, glm_apply(matrix, p), tol));
    CHECK(close(transform(composed, l), glm_apply(matrix, l), tol));
    CHECK(close(stepwise_line, transform(composed, l), tol));
    CHECK(close(transform(composed, pl), glm_apply(matrix, pl), tol));
    CHECK(close(stepwise_plane, transform(composed, pl), tol));
  }
}

TEMPLATE_TEST_CASE("inverse motions undo and q and -q are the same motion", "[motion][composition]", float, double) {
  using T = TestType;
  random_source<T> rng(29);
  const T tol = T(64) * epsilon<T> * T(32);  // values ≤ 32, two motions
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion();
    const point<T> p = rng.any_point();
    const line<T> l = rng.any_line();
    const plane<T> pl = rng.any_plane();
    CHECK(close(transform(quaternion_conjugate(q), transform(q, p)), p, tol));
    CHECK(close(transform(quaternion_conjugate(q), transform(q, l)), l, tol));
    CHECK(close(transform(quaternion_conjugate(q), transform(q, pl)), pl, tol));
    CHECK(close(transform(-q, p), transform(q, p), tol));
    CHECK(close(transform(-q, l), transform(q, l), tol));
    CHECK(close(transform(-q, pl), transform(q, pl), tol));
  }
}

// ---- incidence is preserved (Goldman §1.4.4, 1.4.5) -------------------------------------------------

TEMPLATE_TEST_CASE("moved planes contain moved points, moved lines contain moved points", "[motion][incidence]", float, double) {
  using T = TestType;
  random_source<T> rng(31);
  const T tol = T(64) * epsilon<T> * T(64);  // values ≤ 64 (points ≤ 20 times |v| ≤ 3)
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion();
    const plane<T> pl = rng.any_plane();
    const vec3<T> on_plane = point_on(pl, rng);
    const plane<T> moved_plane = transform(q, pl);
    const point<T> moved = transform(q, point<T>::at(on_plane));
    CHECK(close(dot(moved_plane.normal, position(moved)) + moved_plane.offset, T(0), tol));

    const line<T> l = line<T>::from_point_direction(rng.vector(T(5)), rng.unit_vector() * rng.uniform(T(0.5), T(3)));
    const vec3<T> on_line = point_on(l, rng);
    const line<T> moved_line = transform(q, l);
    const vec3<T> image = position(transform(q, point<T>::at(on_line)));
    CHECK(close(cross(image, moved_line.direction), moved_line.moment, tol));  // p × v = m
    CHECK(close(dot(moved_line.direction, moved_line.moment), T(0), tol));     // Plücker
    CHECK(close(length(moved_line.direction), length(l.direction), tol));      // rigid
    // The line through two moved points is the moved line (Plücker through(p, q)).
    const vec3<T> second = on_line + l.direction;
    const line<T> through = line<T>::through(image, position(transform(q, point<T>::at(second))));
    CHECK(close(through, moved_line, tol));
  }
}

// ---- spans ------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("transform over spans equals the single-element transform", "[motion][span]", float, double) {
  using T = TestType;
  random_source<T> rng(37);
  // The batch form applies a 3x3 matrix instead of the cross-product form: different
  // rounding of values ≤ 32 (rigid motion) and ≤ 512 (arbitrary q).
  const T tol = T(64) * epsilon<T> * T(32);
  const dual_quaternion<T> q = rng.rigid_motion();

  SECTION("std::vector of points, range form") {
    std::vector<point<T>> in, out(random_cases);
    for (int i = 0; i < random_cases; ++i)
      in.push_back(point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2))));
    transform(q, in, out);
    for (std::size_t i = 0; i < in.size(); ++i) CHECK(close(out[i], transform(q, in[i]), T(2) * tol));
  }
  SECTION("a non-unit q moves a batch of points exactly as the sandwich") {
    const dual_quaternion<T> arbitrary = rng.any_dual_quaternion(T(2));
    std::vector<point<T>> in, out(random_cases);
    for (int i = 0; i < random_cases; ++i) in.push_back(rng.any_point());
    transform(arbitrary, in, out);
    for (std::size_t i = 0; i < in.size(); ++i)
      CHECK(close(out[i], transform_by_sandwich(arbitrary, in[i]), T(64) * epsilon<T> * T(512)));
  }
  SECTION("std::array of vectors, iterator form, returns the end of the output") {
    std::array<vec3<T>, 64> in{}, out{};
    for (auto& v : in) v = rng.vector(T(5));
    const auto end = transform(q, in.begin(), in.end(), out.begin());
    CHECK(end == out.end());
    for (std::size_t i = 0; i < in.size(); ++i) CHECK(close(out[i], transform(q, in[i]), tol));
  }
  SECTION("C arrays of planes and lines, in place") {
    plane<T> planes[32];
    plane<T> original_planes[32];
    line<T> lines[32];
    line<T> original_lines[32];
    for (int i = 0; i < 32; ++i) {
      original_planes[i] = planes[i] = rng.any_plane();
      original_lines[i] = lines[i] = rng.any_line();
    }
    transform(q, planes, planes);
    transform(q, lines, lines);
    for (int i = 0; i < 32; ++i) {
      CHECK(close(planes[i], transform(q, original_planes[i]), tol));
      CHECK(close(lines[i], transform(q, original_lines[i]), tol));
    }
  }
  SECTION("an output range that is too short asserts and is filled only as far as it goes") {
    assertion_probe probe;
    const std::vector<point<T>> in(8, point<T>::at({T(1), T(2), T(3)}));
    std::vector<point<T>> out(5, point<T>::at(vec3<T>::zero()));
    transform(q, in, out);
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(out.size() == 5);
    for (const point<T>& x : out) CHECK(close(x, transform(q, in[0]), tol));
  }
  SECTION("an empty range writes nothing") {
    assertion_probe probe;
    const std::vector<vec3<T>> in;
    std::vector<vec3<T>> out;
    transform(q, in, out);
    CHECK(probe.failures() == 0);
    CHECK(out.empty());
  }
}

// ---- reflections (Goldman §1.4.6) -------------------------------------------------------------

TEMPLATE_TEST_CASE("reflections match the Householder matrix and their sandwiches", "[motion][reflection][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(41);
  // Values ≤ 32 (elements ≤ 5 mirrored in planes at distance ≤ 5); GLM's inverse for
  // planes and the two-point line construction add a few roundings: 64 ulps of 32.
  const T tol = T(64) * epsilon<T> * T(32);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> n = rng.unit_vector() * rng.uniform(T(0.2), T(3));  // not unit: normalized inside
    const T d = rng.uniform(T(-5), T(5)) * length(n);
    const plane<T> mirror{n, d};
    const glm_mat4<T> h = glm_reflection(n, d);

    const vec3<T> p_position = rng.vector(T(5));  // own statements: argument order is unspecified
    const T p_mass = rng.uniform(T(-2), T(2));
    const point<T> p = point<T>::with_mass(p_position, p_mass);
    CHECK(close(reflect(mirror, p), glm_apply(h, p), T(2) * tol));  // mass ≤ 2
    CHECK(close(reflect_by_sandwich(mirror, p), reflect(mirror, p), T(2) * tol));
    CHECK(reflect(mirror, p).mass == p.mass);  // mass kept exactly

    const vec3<T> v = rng.vector(T(5));
    CHECK(close(reflect(mirror, v), glm_apply(h, v), tol));
    CHECK(close(reflect_by_sandwich(mirror, v), reflect(mirror, v), tol));

    const plane<T> pl{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    CHECK(close(reflect(mirror, pl), glm_apply(h, pl), tol));
    CHECK(close(reflect_by_sandwich(mirror, pl), reflect(mirror, pl), tol));

    const line<T> l = rng.any_line();
    CHECK(close(reflect(mirror, l), glm_apply(h, l), tol));
    CHECK(close(reflect_by_sandwich(mirror, l), reflect(mirror, l), tol));

    // Reflections are involutions.
    CHECK(close(reflect(mirror, reflect(mirror, p)), p, T(2) * tol));
    CHECK(close(reflect(mirror, reflect(mirror, l)), l, tol));
    CHECK(close(reflect(mirror, reflect(mirror, pl)), pl, tol));
  }
}

TEMPLATE_TEST_CASE("reflected planes contain reflected points, reflected lines contain reflected points", "[motion][reflection][incidence]", float, double) {
  using T = TestType;
  random_source<T> rng(43);
  const T tol = T(64) * epsilon<T> * T(64);  // values ≤ 64
  for (int i = 0; i < random_cases; ++i) {
    const plane<T> mirror = rng.any_plane();
    const plane<T> pl = rng.any_plane();
    const vec3<T> on_plane = point_on(pl, rng);
    const plane<T> image_plane = reflect(mirror, pl);
    const vec3<T> image = position(reflect(mirror, point<T>::at(on_plane)));
    CHECK(close(dot(image_plane.normal, image) + image_plane.offset, T(0), tol));

    const line<T> l = rng.any_line();
    const vec3<T> on_line = point_on(l, rng);
    const line<T> image_line = reflect(mirror, l);
    const vec3<T> image_point = position(reflect(mirror, point<T>::at(on_line)));
    CHECK(close(cross(image_point, image_line.direction), image_line.moment, tol));
    CHECK(close(dot(image_line.direction, image_line.moment), T(0), tol));
    // Points of the mirror are fixed.
    const vec3<T> fixed = point_on(mirror, rng);
    CHECK(close(position(reflect(mirror, point<T>::at(fixed))), fixed, tol));
  }
}

TEMPLATE_TEST_CASE("a mirror plane with a zero normal has no reflection", "[motion][reflection][degenerate]", float, double) {
  using T = TestType;
  const plane<T> no_normal{vec3<T>::zero(), T(1)};  // the plane at infinity
  const plane<T> not_finite{{std::numeric_limits<T>::infinity(), T(0), T(0)}, T(0)};
  const plane<T> good{{T(0), T(0), T(2)}, T(-2)};  // z = 1, normal not unit
  const point<T> p = point<T>::at({T(1), T(2), T(3)});
  const vec3<T> v{T(1), T(2), T(3)};
  const plane<T> pl{{T(1), T(0), T(0)}, T(4)};
  const line<T> l = line<T>::from_point_direction({T(1), T(0), T(0)}, {T(0), T(1), T(0)});

  for (const plane<T>& bad : {no_normal, not_finite, plane<T>::at_infinity()}) {
    CHECK_FALSE(try_reflect(bad, p).has_value());
    CHECK_FALSE(try_reflect(bad, v).has_value());
    CHECK_FALSE(try_reflect(bad, pl).has_value());
    CHECK_FALSE(try_reflect(bad, l).has_value());
    CHECK_FALSE(try_reflection_composition(bad, good).has_value());
    CHECK_FALSE(try_reflection_composition(good, bad).has_value());
  }
  CHECK(try_reflect(good, p).has_value());
  CHECK(try_reflect(good, v).has_value());
  CHECK(try_reflect(good, pl).has_value());
  CHECK(try_reflect(good, l).has_value());
  CHECK(try_reflection_composition(good, good).has_value());
  // z = 1 mirrors (1, 2, 3) to (1, 2, −1) (exact arithmetic).
  CHECK(*try_reflect(good, p) == point<T>::at({T(1), T(2), T(-1)}));

  SECTION("the fast forms assert and return their documented fallbacks") {
    assertion_probe probe;
    CHECK(reflect(no_normal, p) == p);
    CHECK(reflect(no_normal, v) == v);
    CHECK(reflect(no_normal, pl) == pl);
    CHECK(reflect(no_normal, l) == l);
    CHECK(probe.failures() == assertion_probe::expected(4));
    CHECK(reflect_by_sandwich(no_normal, p) == p);
    CHECK(reflect_by_sandwich(no_normal, v) == v);
    CHECK(reflect_by_sandwich(no_normal, pl) == pl);
    CHECK(reflect_by_sandwich(no_normal, l) == l);
    CHECK(probe.failures() == assertion_probe::expected(8));
    CHECK(reflection_composition(no_normal, good) == dual_quaternion<T>::identity());
    CHECK(probe.failures() == assertion_probe::expected(9));
  }
  SECTION("good planes do not assert") {
    assertion_probe probe;
    static_cast<void>(reflect(good, p));
    static_cast<void>(reflect_by_sandwich(good, l));
    static_cast<void>(reflection_composition(good, good));
    CHECK(probe.failures() == 0);
  }
}

TEMPLATE_TEST_CASE("two reflections compose to the rigid motion q = P2 P1*", "[motion][reflection][composition]", float, double) {
  using T = TestType;
  random_source<T> rng(47);
  const T tol = T(64) * epsilon<T> * T(64);  // values ≤ 64 after two reflections
  for (int i = 0; i < random_cases; ++i) {
    const plane<T> first{rng.unit_vector() * rng.uniform(T(0.5), T(2)), rng.uniform(T(-5), T(5))};
    const plane<T> second{rng.unit_vector() * rng.uniform(T(0.5), T(2)), rng.uniform(T(-5), T(5))};
    const dual_quaternion<T> q = reflection_composition(first, second);
    CHECK(is_unit(q, T(16) * epsilon<T>));
    const point<T> p = rng.any_point();
    CHECK(close(transform(q, p), reflect(second, reflect(first, p)), tol));
    const vec3<T> v = rng.vector(T(5));
    CHECK(close(transform(q, v), reflect(second, reflect(first, v)), tol));
    const plane<T> pl = rng.any_plane();
    CHECK(close(transform(q, pl), reflect(second, reflect(first, pl)), tol));
    const line<T> l = rng.any_line();
    CHECK(close(transform(q, l), reflect(second, reflect(first, l)), tol));
    // And the product of the two Householder matrices (second after first).
    const glm_mat4<T> m = glm_reflection(second.normal, second.offset) * glm_reflection(first.normal, first.offset);
    CHECK(close(transform(q, p), glm_apply(m, p), tol));
    CHECK(close(transform(q, l), glm_apply(m, l), tol));
  }
}

TEMPLATE_TEST_CASE("intersecting mirrors rotate by twice the dihedral angle, parallel mirrors translate", "[motion][reflection]", float, double) {
  using T = TestType;
  random_source<T> rng(53);
  const T tol = T(256) * epsilon<T> * T(16);  // values ≤ 16; atan2 and the axis line add roundings
  SECTION("intersecting planes") {
    for (int i = 0; i < random_cases; ++i) {
      const vec3<T> n1 = rng.unit_vector();
      const vec3<T> n2 = rng.unit_vector();
      const vec3<T> axis_direction = cross(n1, n2);
      if (length(axis_direction) < T(0.05)) continue;  // nearly parallel: covered below
      const vec3<T> a = rng.vector(T(5));              // a point on both planes
      const plane<T> first = plane<T>::from_point_normal(a, n1);
      const plane<T> second = plane<T>::from_point_normal(a, n2);
      const T dihedral = std::atan2(length(axis_direction), dot(n1, n2));  // from N1 to N2 about N1×N2
      const auto rotation = dual_quaternion<T>::rotation(T(2) * dihedral,
                                                         line<T>::from_point_direction(a, axis_direction));
      CHECK(close_up_to_sign(reflection_composition(first, second), rotation, tol));
      const glm_mat4<T> m = glm_rotation_about_line(T(2) * dihedral, a, axis_direction);
      const point<T> p = rng.any_point();
      CHECK(close(transform(reflection_composition(first, second), p), glm_apply(m, p), T(4) * tol));
    }
  }
  SECTION("parallel planes with the same normal") {
    for (int i = 0; i < random_cases; ++i) {
      const vec3<T> n = rng.unit_vector();
      const T d1 = rng.uniform(T(-5), T(5));
      const T d2 = rng.uniform(T(-5), T(5));
      const dual_quaternion<T> q = reflection_composition(plane<T>{n, d1}, plane<T>{n, d2});
      const auto translation = dual_quaternion<T>::translation(T(2) * (d1 - d2) * n);
      CHECK(close_up_to_sign(q, translation, tol));
      const point<T> p = rng.any_point();
      CHECK(close(position(transform(q, p)), p.weighted_position + T(2) * (d1 - d2) * n, tol));
    }
  }
  SECTION("the same plane twice is the identity") {
    const plane<T> pl = rng.any_plane();
    CHECK(close_up_to_sign(reflection_composition(pl, pl), dual_quaternion<T>::identity(), T(16) * epsilon<T>));
  }
}

// ---- eight dimensions (Goldman §1.5.1, 1.8) ----------------------------------------------------

namespace {
/// G = diag(I4, 0): the real part of the dual dot product of 8-vectors.
template <class T>
mat8<T> metric_real() {
  mat8<T> g = mat8<T>::zero();
  for (std::size_t i = 0; i < 4; ++i) g(i, i) = T(1);
  return g;
}
/// J = [[0, I4], [I4, 0]]: the dual part of the dual dot product.
template <class T>
mat8<T> metric_dual() {
  mat8<T> j = mat8<T>::zero();
  for (std::size_t i = 0; i < 4; ++i) {
    j(i, i + 4) = T(1);
    j(i + 4, i) = T(1);
  }
  return j;
}
template <class T>
T max_entry(const mat8<T>& m) {
  T worst = T(0);
  for (T x : m.data) worst = std::fmax(worst, std::fabs(x));
  return worst;
}
}  // namespace

TEMPLATE_TEST_CASE("the 8x8 matrices reproduce the dual quaternion products", "[motion][8d]", float, double) {
  using T = TestType;
  random_source<T> rng(59);
  const T tol = T(64) * epsilon<T> * T(64);  // products of components ≤ 2 and ≤ 5: values ≤ 64
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.any_dual_quaternion(T(2));
    const dual_quaternion<T> x = rng.any_dual_quaternion(T(5));
    CHECK(close(left_matrix(q) * x, q * x, tol));
    CHECK(close(right_matrix(q) * x, x * q, tol));
    CHECK(close(left_matrix(q.real) * x.real, q.real * x.real, tol));
    CHECK(close(right_matrix(q.real) * x.real, x.real * q.real, tol));
    CHECK(close(isometry8(q) * x, q * x * combined_conjugate(q), T(8) * tol));  // two products
    CHECK(close(line_isometry8(q) * x, q * x * quaternion_conjugate(q), T(8) * tol));
    // On embedded elements the matrices are transform().
    const dual_quaternion<T> motion = rng.rigid_motion();
    const point<T> p = rng.any_point();
    CHECK(close(extract_point(isometry8(motion) * embed(p)), transform(motion, p), tol));
    const plane<T> pl = rng.any_plane();
    CHECK(close(extract_plane(isometry8(motion) * embed(pl)), transform(motion, pl), tol));
    const line<T> l = rng.any_line();
    CHECK(close(extract_line(line_isometry8(motion) * embed(l)), transform(motion, l), tol));
  }
}

TEMPLATE_TEST_CASE("unit dual quaternions are isometries of the dual dot product in 8-D", "[motion][8d]", float, double) {
  using T = TestType;
  random_source<T> rng(61);
  const mat8<T> g = metric_real<T>(), j = metric_dual<T>(), identity = mat8<T>::identity();
  const T tol = T(256) * epsilon<T> * T(64);  // 8x8 triple products of entries ≤ 8
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion();
    for (const mat8<T>& m : {left_matrix(q), right_matrix(q), isometry8(q), line_isometry8(q)}) {
      CHECK(close(transpose(m) * g * m, g, tol));
      CHECK(close(transpose(m) * j * m, j, tol));
      CHECK(close(determinant(m), T(1), tol));
      // Not Euclidean-orthogonal: the translation (components ≥ 0.1 here) shows in MᵀM.
      if (length(translation_part(q)) > T(0.5)) CHECK(max_entry(transpose(m) * m - identity) > T(0.1));
    }
    // The sandwiches preserve the dual dot product: (q X q†)·(q Y q†) = X·Y.
    const dual_quaternion<T> x = embed(rng.any_point()), y = embed(rng.any_plane());
    CHECK(close(dot(isometry8(q) * x, isometry8(q) * y), dot(x, y), tol));
  }
  SECTION("pure rotations are Euclidean-orthogonal too") {
    const auto r = dual_quaternion<T>::rotation(rng.angle(), rng.unit_vector());
    CHECK(close(transpose(isometry8(r)) * isometry8(r), identity, T(64) * epsilon<T>));  // O(1) entries
  }
  SECTION("the properties fail for non-unit dual quaternions") {
    for (int i = 0; i < 100; ++i) {
      const dual_quaternion<T> unit = rng.rigid_motion();
      const dual_quaternion<T> scaled = T(1.5) * unit;                        // |q0| ≠ 1
      const dual_quaternion<T> skewed = dual_number<T>{T(1), T(0.5)} * unit;  // q0·q1 ≠ 0
      CHECK(max_entry(transpose(isometry8(scaled)) * g * isometry8(scaled) - g) > T(1));
      CHECK_FALSE(close(determinant(isometry8(scaled)), T(1), T(0.5)));
      CHECK(max_entry(transpose(line_isometry8(skewed)) * j * line_isometry8(skewed) - j) > T(0.5));
      CHECK(max_entry(transpose(line_isometry8(scaled)) * g * line_isometry8(scaled) - g) > T(1));
      // Precisely: q̂ = (a + bε) n̂ gives q̂ X q̂† = a² n̂ X n̂† — the dual part b of the norm
      // cancels in the point/plane sandwich (Goldman §1.5.2), so isometry8 fails only through
      // |q0| ≠ 1, while the line sandwich (a + bε)² n̂ L n̂* fails through q0·q1 ≠ 0 too.
      CHECK(close(isometry8(skewed), isometry8(unit), T(64) * epsilon<T> * T(16)));  // entries ≤ 16
    }
  }
}

TEMPLATE_TEST_CASE("translations are shears in 8-D", "[motion][8d]", float, double) {
  using T = TestType;
  random_source<T> rng(67);
  const mat8<T> identity = mat8<T>::identity();
  const T tol = T(64) * epsilon<T> * T(32);  // entries ≤ |t| ≤ 9, squared ≤ 81 never appear
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> t = rng.vector(T(5));
    const auto translation = dual_quaternion<T>::translation(t);
    for (const mat8<T>& m : {left_matrix(translation), isometry8(translation)}) {
      const mat8<T> shear = m - identity;
      CHECK(max_entry(shear) >= max_abs(t) / T(2) - tol);  // nonzero: at least |t_i|/2
      CHECK(close(shear * shear, mat8<T>::zero(), tol));
    }
    // On mass-points: m O + ε p ↦ m O + ε (p + m t).
    const vec3<T> p_position = rng.vector(T(5));  // own statements: argument order is unspecified
    const T p_mass = rng.uniform(T(-2), T(2));
    const point<T> p = point<T>::with_mass(p_position, p_mass);
    const point<T> moved = extract_point(isometry8(translation) * embed(p));
    CHECK(close(moved, point<T>{p.weighted_position + p.mass * t, p.mass}, T(2) * tol));
  }
}

// ---- screw parameters through motion.hpp (motion.hpp exposes screw.hpp) ---------

TEMPLATE_TEST_CASE("the screw axis of a motion is fixed by it, and motion.hpp exposes to_screw", "[motion][screw]", float, double) {
  using T = TestType;
  random_source<T> rng(71);
  const T tol = T(256) * epsilon<T> * T(32);  // axis moments ≤ 32 recovered through a division by sin(θ/2)
  for (int i = 0; i < random_cases; ++i) {
    const T angle = rng.uniform(T(0.3), T(3));  // away from θ = 0, where the axis is ill-conditioned
    const T d = rng.uniform(T(-5), T(5));
    const line<T> axis = line<T>::from_point_direction(rng.vector(T(5)), rng.unit_vector());
    const auto q = dual_quaternion<T>::screw(angle, d, axis);
    // The axis line is carried onto itself (direction and moment), points of it slide by d.
    CHECK(close(transform(q, axis), axis, tol));
    const screw_parameters<T> s = to_screw(q);
    CHECK(close(s.angle, angle, tol));
    CHECK(close(s.distance, d, tol));
    CHECK(close(s.axis, axis, tol));
    CHECK(close(from_screw(s), q, tol));
  }
}
