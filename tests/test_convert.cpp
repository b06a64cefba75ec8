// Tests of dualq/convert.hpp (Goldman §1.9.2): dual quaternion ↔ 4x4 matrix against matrices
// built by GLM (glm::translate, glm::rotate, glm::mat4_cast), round trips up to sign with
// 180° rotations, rejection of non-rigid matrices, the plane (M^{−T}) and 6x6 Plücker line
// matrices, and agreement with GLM's own dual quaternion conversions.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <dualq/convert.hpp>
#include <dualq/glm.hpp>  // defines GLM_ENABLE_EXPERIMENTAL and includes gtx/dual_quaternion.hpp
#include <dualq/motion.hpp>

// GLM 0.9.9.8's mat3x4_cast calls length2() without including the header that declares it.
#include <glm/gtx/norm.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/glm_reference.hpp"
#include "support/random.hpp"

using namespace dualq;
using namespace dualq::test;

namespace {
template <class T>
using glm_mat3x4 = glm::mat<3, 4, T, glm::defaultp>;

/// A random rigid motion and its GLM matrix translate(t) · mat4_cast(angleAxis(θ, u)).
template <class T>
std::pair<dual_quaternion<T>, glm_mat4<T>> random_rigid(random_source<T>& rng, T angle) {
  const vec3<T> u = rng.unit_vector();
  const vec3<T> t = rng.vector(T(5));
  return {dual_quaternion<T>::from_rotation_translation(quaternion<T>::rotation(angle, u), t),
          glm_rigid(glm::angleAxis(angle, to_glm(u)), t)};
}
}  // namespace

TEMPLATE_TEST_CASE("to_mat4 is the GLM matrix of the motion", "[convert][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(101);
  const T tol = T(32) * epsilon<T> * T(8);  // entries ≤ 8.7 (translations ≤ 5√3), a dozen roundings
  for (int i = 0; i < random_cases; ++i) {
    const auto [q, m] = random_rigid(rng, rng.angle());
    const mat4<T> ours = to_mat4(q);
    CHECK(close(ours, from_glm(m), tol));
    CHECK(close(to_mat4(-q), ours, tol));  // ±q̂ is the same motion
    // Bottom row exactly (0, 0, 0, 1).
    CHECK(ours(3, 0) == T(0));
    CHECK(ours(3, 1) == T(0));
    CHECK(ours(3, 2) == T(0));
    CHECK(ours(3, 3) == T(1));
    // The matrix moves points and vectors like transform().
    const vec3<T> p_position = rng.vector(T(5));  // own statements: argument order is unspecified
    const T p_mass = rng.uniform(T(-2), T(2));
    const point<T> p = point<T>::with_mass(p_position, p_mass);
    CHECK(close(ours * p, transform(q, p), T(2) * T(32) * epsilon<T> * T(16)));  // values ≤ 32
  }
  SECTION("screws and rotations about lines built by GLM") {
    for (int i = 0; i < random_cases; ++i) {
      const T angle = rng.angle();
      const T d = rng.uniform(T(-5), T(5));
      const vec3<T> a = rng.vector(T(5));
      const vec3<T> u = rng.unit_vector();
      const auto q = dual_quaternion<T>::screw(angle, d, line<T>::from_point_direction(a, u));
      CHECK(close(to_mat4(q), from_glm(glm_screw(angle, d, a, u)), T(64) * epsilon<T> * T(32)));  // entries ≤ 32
    }
  }
  SECTION("a non-unit dual quaternion asserts") {
    assertion_probe probe;
    static_cast<void>(to_mat4(T(2) * dual_quaternion<T>::identity()));
    static_cast<void>(to_plane_mat4(T(2) * dual_quaternion<T>::identity()));
    static_cast<void>(to_line_mat6(T(2) * dual_quaternion<T>::identity()));
    CHECK(probe.failures() == assertion_probe::expected(3));
  }
}

TEMPLATE_TEST_CASE("the columns of to_mat4 are the images of the basis vectors and of O (Goldman §1.9.2)", "[convert]", float, double) {
  using T = TestType;
  random_source<T> rng(103);
  const T tol = T(32) * epsilon<T> * T(8);  // entries ≤ 8.7
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion();
    const mat4<T> m = to_mat4(q);
    const point<T> images[4] = {transform(q, point<T>::at_infinity(vec3<T>::unit_x())),
                                transform(q, point<T>::at_infinity(vec3<T>::unit_y())),
                                transform(q, point<T>::at_infinity(vec3<T>::unit_z())),
                                transform(q, point<T>::at(vec3<T>::zero()))};
    for (std::size_t c = 0; c < 4; ++c) {
      CHECK(close(m(0, c), images[c].weighted_position.x, tol));
      CHECK(close(m(1, c), images[c].weighted_position.y, tol));
      CHECK(close(m(2, c), images[c].weighted_position.z, tol));
      CHECK(close(m(3, c), images[c].mass, tol));
    }
  }
}

TEMPLATE_TEST_CASE("try_from_mat4 and to_mat4 round trip up to sign, 180 degree rotations included", "[convert]", float, double) {
  using T = TestType;
  random_source<T> rng(107);
  const T tol = T(64) * epsilon<T> * T(8);  // components ≤ 4.4 (½ t), Shepperd + products

  SECTION("random motions") {
    for (int i = 0; i < random_cases; ++i) {
      const auto [q, m] = random_rigid(rng, rng.angle());
      const auto back = try_from_mat4(from_glm(m));
      REQUIRE(back.has_value());
      CHECK(close_up_to_sign(*back, q, tol));
      CHECK(back->real.w >= T(0));  // Shepperd's representative
      CHECK(is_unit(*back, T(16) * epsilon<T>));
      CHECK(close(to_mat4(*back), from_glm(m), tol));
    }
  }
  SECTION("half turns about random axes and about the coordinate axes") {
    for (int i = 0; i < random_cases; ++i) {
      const auto [q, m] = random_rigid(rng, test::pi<T>);
      const auto back = try_from_mat4(from_glm(m));
      REQUIRE(back.has_value());
      CHECK(close_up_to_sign(*back, q, tol));
      CHECK(close(to_mat4(*back), from_glm(m), tol));
    }
    // Exact half turns: diag(1, −1, −1) etc. and a translation.
    const vec3<T> t{T(1), T(-2), T(3)};
    const vec3<T> axes[3] = {vec3<T>::unit_x(), vec3<T>::unit_y(), vec3<T>::unit_z()};
    for (const vec3<T>& axis : axes) {
      mat4<T> m = mat4<T>::identity();
      for (std::size_t k = 0; k < 3; ++k) {
        const T component = k == 0 ? axis.x : (k == 1 ? axis.y : axis.z);
        m(k, k) = component == T(1) ? T(1) : T(-1);
      }
      m(0, 3) = t.x;
      m(1, 3) = t.y;
      m(2, 3) = t.z;
      const auto back = try_from_mat4(m);
      REQUIRE(back.has_value());
      const auto expected = dual_quaternion<T>::from_rotation_translation(quaternion<T>::pure(axis), t);
      CHECK(close_up_to_sign(*back, expected, T(4) * epsilon<T>));  // exact up to a rounding
      CHECK(close(to_mat4(*back), m, T(8) * epsilon<T>));
    }
  }
  SECTION("near-half turns and tiny rotations stay accurate") {
    for (int i = 0; i < random_cases; ++i) {
      const T angle = (i % 2 == 0) ? test::pi<T> - rng.uniform(T(0), T(1e-3)) : rng.uniform(T(-1e-4), T(1e-4));
      const auto [q, m] = random_rigid(rng, angle);
      const auto back = try_from_mat4(from_glm(m));
      REQUIRE(back.has_value());
      CHECK(close_up_to_sign(*back, q, tol));
    }
  }
  SECTION("the identity") {
    const auto back = try_from_mat4(mat4<T>::identity());
    REQUIRE(back.has_value());
    CHECK(*back == dual_quaternion<T>::identity());
    CHECK(from_mat4(mat4<T>::identity()) == dual_quaternion<T>::identity());
  }
  SECTION("from_mat4 is try_from_mat4 on rigid matrices") {
    assertion_probe probe;
    for (int i = 0; i < 100; ++i) {
      const auto [q, m] = random_rigid(rng, rng.angle());
      const mat4<T> ours = from_glm(m);
      const auto checked = try_from_mat4(ours);
      REQUIRE(checked.has_value());
      CHECK(from_mat4(ours) == *checked);
      CHECK(from_mat4(ours, T(1e-3)) == *try_from_mat4(ours, T(1e-3)));
    }
    CHECK(probe.failures() == 0);
  }
}

TEMPLATE_TEST_CASE("matrices that are not rigid motions are rejected", "[convert][degenerate]", float, double) {
  using T = TestType;
  random_source<T> rng(109);
  const T tol = default_tolerance<T>;
  for (int i = 0; i < 100; ++i) {
    const auto [q, rigid] = random_rigid(rng, rng.angle());
    REQUIRE(try_from_mat4(from_glm(rigid)).has_value());
    const glm_vec3<T> t = to_glm(rng.vector(T(5)));
    // Uniform and non-uniform scalings (GLM builds them).
    CHECK_FALSE(try_from_mat4(from_glm(rigid * glm::scale(glm_mat4<T>(T(1)), glm_vec3<T>(T(1.01))))).has_value());
    CHECK_FALSE(try_from_mat4(from_glm(glm::scale(rigid, glm_vec3<T>(T(1), T(2), T(1))))).has_value());
    // A shear.
    glm_mat4<T> shear(T(1));
    shear[1][0] = T(0.2);
    CHECK_FALSE(try_from_mat4(from_glm(rigid * shear)).has_value());
    // Reflections: det < 0, although orthonormal.
    CHECK_FALSE(try_from_mat4(from_glm(rigid * glm::scale(glm_mat4<T>(T(1)), glm_vec3<T>(T(-1), T(1), T(1))))).has_value());
    const vec3<T> n = rng.unit_vector();
    CHECK_FALSE(try_from_mat4(from_glm(glm_reflection(n, T(1)))).has_value());
    // Projective bottom rows.
    mat4<T> projective = from_glm(rigid);
    projective(3, 2) = T(0.1);
    CHECK_FALSE(try_from_mat4(projective).has_value());
    mat4<T> weighted = from_glm(rigid);
    weighted(3, 3) = T(2);
    CHECK_FALSE(try_from_mat4(weighted).has_value());
    CHECK_FALSE(try_from_mat4(from_glm(glm::perspective(T(1), T(1.5), T(0.1), T(10)) * rigid)).has_value());
    // Just outside the tolerance fails, inside it passes.
    // Stretching the first column by 1 + s changes the Gram entry (0, 0) by ≈ 2s.
    const mat4<T> base = from_glm(glm::translate(rigid, t));
    mat4<T> outside = base, inside = base;
    for (std::size_t r = 0; r < 3; ++r) {
      outside(r, 0) *= T(1) + T(2) * tol;  // |RᵀR − I| ≈ 4 tol
      inside(r, 0) *= T(1) + tol / T(4);   // |RᵀR − I| ≈ tol/2
    }
    CHECK_FALSE(is_rigid(outside));
    CHECK_FALSE(try_from_mat4(outside).has_value());
    CHECK(is_rigid(inside));
    CHECK(try_from_mat4(outside, T(8) * tol).has_value());  // a looser stated tolerance accepts it
    const auto accepted = try_from_mat4(inside);
    REQUIRE(accepted.has_value());
    CHECK(is_unit(*accepted, T(16) * epsilon<T>));  // renormalized Shepperd result
  }
  SECTION("non-finite entries") {
    mat4<T> m = mat4<T>::identity();
    m(0, 3) = std::numeric_limits<T>::infinity();
    CHECK_FALSE(try_from_mat4(m).has_value());
    m(0, 3) = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(try_from_mat4(m).has_value());
    m = mat4<T>::identity();
    m(1, 1) = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(try_from_mat4(m).has_value());
    m = mat4<T>::identity();
    m(3, 0) = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(try_from_mat4(m).has_value());
  }
  SECTION("the zero matrix") {
    CHECK_FALSE(try_from_mat4(mat4<T>::zero()).has_value());
  }
}

TEMPLATE_TEST_CASE("is_rigid judges each condition and every entry, and its two paths agree", "[convert][degenerate]", float, double) {
  using T = TestType;
  random_source<T> rng(151);
  const T tol = default_tolerance<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  // is_rigid runs detail::is_rigid_vector where DUALQ_CONVERT_VECTOR is defined (GCC, Clang;
  // double with AVX only), else detail::is_rigid_portable: each case checks the expected
  // answer, known by construction, against both.
  const auto expect = [&](const mat4<T>& m, bool rigid, T tolerance) {
    CHECK(is_rigid(m, tolerance) == rigid);
    CHECK(detail::is_rigid_portable(m, tolerance) == rigid);
  };
  for (int i = 0; i < 200; ++i) {
    const auto [q, g] = random_rigid(rng, i % 5 == 0 ? test::pi<T> : rng.angle());
    const mat4<T> m = from_glm(g);
    expect(m, true, tol);
    // Each bottom-row entry just inside and just outside the tolerance (0.9 and 1.1 of it).
    for (std::size_t c = 0; c < 4; ++c) {
      const T ideal = c == 3 ? T(1) : T(0);
      const T sign = rng.uniform(T(-1), T(1)) < T(0) ? T(-1) : T(1);
      mat4<T> inside = m, outside = m;
      inside(3, c) = ideal + sign * T(0.9) * tol;
      outside(3, c) = ideal + sign * T(1.1) * tol;
      expect(inside, true, tol);
      expect(outside, false, tol);
    }
    // Each entry of R moved by 2 tol: |c0|², |c1|², c0·c1 or c0 × c1 − c2 moves by about
    // 2 tol times an entry of R, at least one of them ≥ 1/√3 — beyond tol when the moved
    // entry's partners are not small, so only the scalar and vector answers are compared.
    for (std::size_t k = 0; k < 12; ++k) {
      mat4<T> moved = m;
      moved.data[k] += T(2) * tol;
      CHECK(is_rigid(moved, tol) == detail::is_rigid_portable(moved, tol));
    }
    // NaN and ±∞ in each of the 16 entries; not even an infinite tolerance accepts a NaN.
    for (std::size_t k = 0; k < 16; ++k)
      for (const T bad : {nan, inf, -inf}) {
        mat4<T> broken = m;
        broken.data[k] = bad;
        expect(broken, false, tol);
        if (bad != bad) expect(broken, false, inf);
      }
    // A reflection (c2 → −c2), a uniform scaling, and a large but finite translation.
    mat4<T> reflected = m, scaled = m, far = m;
    for (std::size_t r = 0; r < 3; ++r) {
      reflected(r, 2) = -reflected(r, 2);
      for (std::size_t c = 0; c < 3; ++c) scaled(r, c) *= T(1) + T(4) * tol;
      far(r, 3) = std::numeric_limits<T>::max() / T(2 + static_cast<int>(r));
    }
    expect(reflected, false, tol);
    expect(scaled, false, tol);
    expect(far, true, tol);
    expect(m, false, T(-1));  // a negative tolerance accepts nothing
    expect(m, false, nan);
  }
  expect(mat4<T>::zero(), false, tol);
  expect(mat4<T>::identity(), true, T(0));  // exactly rigid: a zero tolerance accepts it
}

TEMPLATE_TEST_CASE("the conversions' motion from a scaled Shepperd row is from_rotation_translation", "[convert]", float, double) {
  using T = TestType;
  random_source<T> rng(157);
  // detail::motion_from_row evaluates q0 = scale · row and (t/2) q0 on 4-lane vectors where
  // DUALQ_CONVERT_VECTOR is defined, else through from_rotation_translation: against the
  // scalar formula on random rows, scales and translations (|t| ≤ 5√3, |q0| ≤ 2, so products
  // ≤ 18), a few roundings apart.
  const T tol = T(8) * epsilon<T> * T(18);
  for (int i = 0; i < random_cases; ++i) {
    const quaternion<T> row{rng.uniform(T(-4), T(4)), rng.uniform(T(-4), T(4)), rng.uniform(T(-4), T(4)), rng.uniform(T(-4), T(4))};
    const T scale = rng.uniform(T(0.05), T(0.25)) * (i % 2 == 0 ? T(1) : T(-1));
    const vec3<T> t = rng.vector(T(5));
    const mat4<T> m = from_glm(glm_rigid(to_glm(rng.unit_quaternion()), t));
    const dual_quaternion<T> expected = dual_quaternion<T>::from_rotation_translation(scale * row, t);
    CHECK(close(detail::motion_from_row(row, scale, m), expected, tol));
  }
}

TEMPLATE_TEST_CASE("the plane matrix is M^-T and the line matrix is the 6x6 Pluecker matrix", "[convert][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(113);
  const T tol = T(64) * epsilon<T> * T(32);  // entries ≤ 8.7, GLM's inverse adds roundings; values ≤ 32
  for (int i = 0; i < random_cases; ++i) {
    const auto [q, m] = random_rigid(rng, rng.angle());
    const mat4<T> plane_matrix = to_plane_mat4(q);
    CHECK(close(plane_matrix, from_glm(glm_plane_matrix(m)), tol));
    const plane<T> pl = rng.any_plane();
    CHECK(close(plane_matrix * pl, transform(q, pl), tol));
    CHECK(close(plane_matrix * pl, glm_apply(m, pl), tol));

    const square_matrix<T, 6> line_matrix = to_line_mat6(q);
    const line<T> l = rng.any_line();
    CHECK(close(line_matrix * l, transform(q, l), tol));
    CHECK(close(line_matrix * l, glm_apply(m, l), tol));
    // Structure [[R, 0], [[t]× R, R]]: upper-right block zero, diagonal blocks equal.
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) {
        CHECK(line_matrix(r, c + 3) == T(0));
        CHECK(line_matrix(r, c) == line_matrix(r + 3, c + 3));
      }
    // M^{−T} M^{T} = I: the plane matrix is the inverse transpose of to_mat4.
    CHECK(close(plane_matrix * transpose(to_mat4(q)), mat4<T>::identity(), tol));
  }
}

// ---- GLM's own dual quaternion conversions (glm/gtx/dual_quaternion.hpp) --------------------
// GLM's mat3x4_cast returns glm::mat<3, 4>: 3 columns of 4 rows, whose column c is ROW c of
// the affine matrix [R | t] — the transpose of the 3x4 matrix one would write. So
// glm::mat3x4_cast(q)[c][r] == to_mat4(q)(c, r) for c < 3, r < 4, and dualquat_cast expects
// the same transposed layout.

TEMPLATE_TEST_CASE("agreement with GLM's dualquat conversions (mat3x4_cast is transposed)", "[convert][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(127);
  const T tol = T(64) * epsilon<T> * T(8);  // entries ≤ 8.7
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion();
    const mat4<T> ours = to_mat4(q);
    const glm_mat3x4<T> theirs = glm::mat3x4_cast(to_glm(q));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 4; ++r)
        CHECK(close(theirs[c][r], ours(static_cast<std::size_t>(c), static_cast<std::size_t>(r)), tol));
    // dualquat_cast of the transposed 3x4 layout is from_mat4, up to sign.
    glm_mat3x4<T> layout{};
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 4; ++r) layout[c][r] = ours(static_cast<std::size_t>(c), static_cast<std::size_t>(r));
    const auto from_glm_cast = from_glm(glm::dualquat_cast(layout));
    CHECK(close_up_to_sign(from_glm_cast, from_mat4(ours), tol));
    CHECK(close_up_to_sign(from_glm_cast, q, tol));
    // GLM's dualquat(rotation, translation) constructor is from_rotation_translation.
    const vec3<T> t = rng.vector(T(5));
    const quaternion<T> r = rng.unit_quaternion();
    CHECK(close(from_glm(glm::tdualquat<T, glm::defaultp>(to_glm(r), to_glm(t))),
                dual_quaternion<T>::from_rotation_translation(r, t), tol));
    // GLM's dualquat * vec3 moves points like transform().
    const vec3<T> p = rng.vector(T(5));
    CHECK(close(from_glm(to_glm(q) * to_glm(p)), transform(q, point<T>::at(p)).weighted_position, T(2) * tol));
    // mat2x4_cast stores (x, y, z, w) columns; dualquat_cast(mat2x4) inverts it exactly.
    CHECK(from_glm(glm::dualquat_cast(glm::mat2x4_cast(to_glm(q)))) == q);
    // GLM's inverse of a unit dual quaternion is the quaternion conjugate.
    CHECK(close(from_glm(glm::inverse(to_glm(q))), quaternion_conjugate(q), tol));
  }
}

TEMPLATE_TEST_CASE("from_rigid_mat4 is from_mat4 to rounding without the check", "[convert]", float, double) {
  using T = TestType;
  random_source<T> rng(131);
  // Shepperd + the translation product (components ≤ 4.4), as the round-trip test above.
  const T tol = T(64) * epsilon<T> * T(8);
  // The two paths pick the same row Kₖ of 4 q qᵀ and differ only in its normalization,
  // 1/|Kₖ| (from_mat4) or 1/(2 √Kₖₖ) (from_rigid_mat4): for a GLM-built matrix, orthonormal
  // to a few roundings, by a few ε relative, times the dual part's size (≤ 4.4).
  const T same_row = T(16) * epsilon<T> * T(5);
  for (int i = 0; i < random_cases; ++i) {
    const T angle = i % 3 == 0 ? test::pi<T> : rng.angle();  // half turns included
    const auto [q, m] = random_rigid(rng, angle);
    const mat4<T> ours = from_glm(m);
    const dual_quaternion<T> fast = from_rigid_mat4(ours);
    const auto checked = try_from_mat4(ours);
    REQUIRE(checked.has_value());
    CHECK(close(fast, *checked, same_row));
    CHECK(close(fast, from_mat4(ours), same_row));
    CHECK(close_up_to_sign(fast, q, tol));
    CHECK(fast.real.w >= T(0));
    CHECK(is_unit(fast, T(16) * epsilon<T>));
    // Against GLM's own (unchecked) matrix → dual quaternion conversion, which normalizes the
    // same way (one square root of the diagonal entry).
    const glm_mat3x4<T> rows(glm::transpose(glm::mat<4, 3, T, glm::defaultp>(m)));
    CHECK(close_up_to_sign(fast, from_glm(glm::dualquat_cast(rows)), tol));
  }
  SECTION("each of Shepperd's four rows, and exact half turns") {
    // Rotations whose largest component is w, x, y or z (so that tr > 0, or the largest
    // diagonal entry is m00, m11 or m22), and the exact half turns about the axes, whose
    // rows of 4 q qᵀ are exact: both normalizations give q exactly or to a rounding.
    const T half = T(0.5);
    const quaternion<T> dominant[4] = {{T(0.9), T(0.3), T(-0.2), T(0.1)}, {T(0.1), T(-0.9), T(0.3), T(0.2)}, {T(-0.2), T(0.1), T(0.9), T(-0.3)}, {T(0.3), T(0.2), T(-0.1), T(-0.9)}};
    for (const quaternion<T>& d : dominant) {
      const quaternion<T> r = normalize(d);
      const vec3<T> t = rng.vector(T(5));
      const auto expected = dual_quaternion<T>::from_rotation_translation(r, t);
      const mat4<T> matrix = from_glm(glm_rigid(to_glm(r), t));
      CHECK(close_up_to_sign(from_rigid_mat4(matrix), expected, tol));
      CHECK(close(from_rigid_mat4(matrix), from_mat4(matrix), same_row));
      CHECK(from_rigid_mat4(matrix).real.w >= T(0));
    }
    const quaternion<T> half_turns[4] = {quaternion<T>::pure(vec3<T>::unit_x()), quaternion<T>::pure(vec3<T>::unit_y()), quaternion<T>::pure(vec3<T>::unit_z()), {T(0), half, half, T(0.7071067811865476)}};
    for (const quaternion<T>& h : half_turns) {
      const quaternion<T> r = normalize(h);
      const mat4<T> matrix = to_mat4(dual_quaternion<T>::from_rotation_translation(r, {T(1), T(-2), T(3)}));
      const dual_quaternion<T> fast = from_rigid_mat4(matrix);
      CHECK(close_up_to_sign(fast.real, r, T(4) * epsilon<T>));
      CHECK(fast.real.w == T(0));
      CHECK(close(to_mat4(fast), matrix, T(8) * epsilon<T> * T(4)));
    }
  }
  SECTION("unit to the orthonormality of R: at the tolerance edge from_mat4 stays unit to rounding") {
    // Stretch the first column by 1 + s (|c0|² − 1 ≈ 2s): from_rigid_mat4's |q0| is off by
    // O(s) (its normalization assumes |Kₖ| = 2 √Kₖₖ), from_mat4's stays 1 to rounding.
    const T tolerance = default_tolerance<T>;
    const T s = tolerance / T(4);
    for (int i = 0; i < 100; ++i) {
      const auto [q, m] = random_rigid(rng, rng.angle());
      mat4<T> stretched = from_glm(m);
      for (std::size_t r = 0; r < 3; ++r) stretched(r, 0) *= T(1) + s;
      REQUIRE(is_rigid(stretched));
      const dual_quaternion<T> fast = from_rigid_mat4(stretched);
      const dual_quaternion<T> checked = from_mat4(stretched);
      CHECK(is_unit(checked, T(16) * epsilon<T>));
      CHECK(std::fabs(norm(fast.real) - T(1)) <= T(2) * s);  // O(s): |Kₖ|/(2 √Kₖₖ) − 1 ≤ s
      CHECK(close_up_to_sign(fast.real, q.real, T(4) * s));
    }
  }
  SECTION("a non-rigid matrix is a precondition failure in debug builds") {
    assertion_probe probe;
    mat4<T> scaled = mat4<T>::identity();
    scaled(0, 0) = T(2);
    const dual_quaternion<T> result = from_rigid_mat4(scaled);
    CHECK(probe.failures() == assertion_probe::expected(1));
#ifndef NDEBUG
    CHECK(result == dual_quaternion<T>::identity());  // the documented fallback
#else
    static_cast<void>(result);  // unchecked in release builds: any value
#endif
  }
}

TEMPLATE_TEST_CASE("from_mat4 asserts and try_from_mat4 is empty on non-rigid matrices", "[convert][errors]", float, double) {
  using T = TestType;
  random_source<T> rng(137);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  // Fixed-seed rigid matrices built by GLM, translate(t) · mat4_cast(q): both forms give the
  // motion q up to sign, and agree with GLM's dualquat_cast of the same matrix. Shepperd's
  // method and the translation product on entries ≤ 8.7 (|t| ≤ 5√3): 64 roundings of size 8.
  const T tol = T(64) * epsilon<T> * T(8);
  for (int i = 0; i < random_cases; ++i) {
    const auto [q, m] = random_rigid(rng, i % 4 == 0 ? test::pi<T> : rng.angle());
    const mat4<T> ours = from_glm(m);
    assertion_probe probe;
    const auto checked = try_from_mat4(ours);
    REQUIRE(checked.has_value());
    const dual_quaternion<T> asserted = from_mat4(ours);
    CHECK(probe.failures() == 0);
    CHECK(asserted == *checked);
    CHECK(close_up_to_sign(asserted, q, tol));
    CHECK(close(to_mat4(asserted), ours, tol));
    const glm_mat3x4<T> rows(glm::transpose(glm::mat<4, 3, T, glm::defaultp>(m)));
    CHECK(close_up_to_sign(asserted, from_glm(glm::dualquat_cast(rows)), tol));
  }
  // Non-rigid matrices: a scaling, a reflection (det −1), a shear, a projective row, NaN and ∞
  // entries in R, t and the bottom row, the zero matrix. try_from_mat4 is empty; from_mat4 reports
  // a precondition failure (where DUALQ_ASSERT is active) and returns the identity in every
  // build, because the check itself always runs.
  const auto [q, m] = random_rigid(rng, rng.angle());
  const mat4<T> rigid = from_glm(m);
  std::vector<mat4<T>> bad;
  bad.push_back(from_glm(m * glm::scale(glm_mat4<T>(T(1)), glm_vec3<T>(T(1.01)))));
  bad.push_back(from_glm(m * glm::scale(glm_mat4<T>(T(1)), glm_vec3<T>(T(1), T(1), T(-1)))));
  mat4<T> sheared = rigid;
  sheared(0, 1) += T(0.01);
  bad.push_back(sheared);
  mat4<T> projective = rigid;
  projective(3, 1) = T(0.25);
  bad.push_back(projective);
  for (std::size_t k = 0; k < 16; ++k) {
    mat4<T> with_nan = rigid, with_inf = rigid;
    with_nan.data[k] = nan;
    with_inf.data[k] = -std::numeric_limits<T>::infinity();
    bad.push_back(with_nan);
    bad.push_back(with_inf);
  }
  bad.push_back(mat4<T>::zero());
  for (const mat4<T>& b : bad) {
    CHECK_FALSE(is_rigid(b));
    CHECK_FALSE(try_from_mat4(b).has_value());
    assertion_probe probe;
    const dual_quaternion<T> fallback = from_mat4(b);
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(fallback == dual_quaternion<T>::identity());
  }
}
