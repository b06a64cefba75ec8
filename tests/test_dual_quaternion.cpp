// Tests for dualq/dual_quaternion.hpp (Goldman §1.1, 1.2, 1.5.2): the algebraic laws on random
// inputs, the three conjugates, the dual-number dot product and norm, the inverse,
// renormalization, and the basic motions against GLM 4x4 matrices.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include <dualq/dual_quaternion.hpp>
#include <dualq/geometry.hpp>
#include <dualq/glm.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;

namespace {
// The point sandwich q X q† computed with the raw product (Goldman §1.4.1), so that these tests
// depend only on dual_quaternion.hpp and geometry.hpp's embedding.
template <class T>
point<T> sandwich_point(const dual_quaternion<T>& q, const point<T>& x) {
  return extract_point(q * embed(x) * combined_conjugate(q));
}
template <class T>
vec3<T> glm_transform_point(const glm::mat<4, 4, T, glm::defaultp>& m, const vec3<T>& p) {
  const auto r = m * glm::vec<4, T, glm::defaultp>(p.x, p.y, p.z, T(1));
  return {r.x / r.w, r.y / r.w, r.z / r.w};
}
}  // namespace

TEMPLATE_TEST_CASE("dual quaternion product: associative, not commutative, dual numbers central", "[dual_quaternion]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(301);
  const T tol = 64 * epsilon<T>;  // three Hamilton products chained, values ≤ 1
  int non_commuting = 0;
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> p = rng.any_dual_quaternion(), q = rng.any_dual_quaternion(), r = rng.any_dual_quaternion();
    const dual_number<T> d{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    // (1.1) written out: p0 q0 + ε (p0 q1 + p1 q0).
    const dual_quaternion<T> pq = p * q;
    CHECK(close(pq.real, p.real * q.real, tol));
    CHECK(close(pq.dual, p.real * q.dual + p.dual * q.real, tol));
    CHECK(close((p * q) * r, p * (q * r), tol));
    if (!close(p * q, q * p, T(1e-3))) ++non_commuting;
    CHECK(close(d * (p * q), (d * p) * q, tol));
    CHECK(close(d * (p * q), p * (d * q), tol));
    CHECK(close(p * d, d * p, tol));
    // ε² = 0: the pure dual ε q has zero square.
    const dual_quaternion<T> pure_dual{quaternion<T>::zero(), q.dual};
    CHECK(close(pure_dual * pure_dual, dual_quaternion<T>::zero(), tol));
    CHECK(close(p + q - q, p, tol));
    CHECK(close(T(2) * p, p + p, tol));
  }
  CHECK(non_commuting > dualq::test::random_cases * 9 / 10);
}

// operator* and the renormalization run in vector registers for float (SSE2/NEON) and double
// (AVX) and as scalar code otherwise (and under -DDUALQ_PRODUCT_SCALAR); this file is built in
// all three configurations (tests/CMakeLists.txt). Each is checked against (1.1) evaluated in long double.
TEMPLATE_TEST_CASE("dual quaternion product against (1.1) in long double, and its edge cases", "[dual_quaternion][product]", float, double) {
  using T = TestType;
  using L = long double;
  const auto reference = [](const dual_quaternion<T>& p, const dual_quaternion<T>& q) {
    const auto widen = [](const quaternion<T>& a) { return quaternion<L>{a.w, a.x, a.y, a.z}; };
    const dual_quaternion<L> r{widen(p.real) * widen(q.real), widen(p.real) * widen(q.dual) + widen(p.dual) * widen(q.real)};
    return r;
  };
  const auto components = [](const auto& q) {
    return std::array<decltype(q.real.w), 8>{q.real.w, q.real.x, q.real.y, q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z};
  };
  dualq::test::random_source<T> rng(309);
  // Each component is a sum of at most 8 products of entries ≤ 4 in magnitude: rounding the
  // products and the sums in any order is off by at most 8 ulp of the largest partial sum
  // (≤ 8·16), so 8·8·16·ε bounds every ordering; the long double reference is exact to far less.
  const T tol = 8 * 8 * 16 * epsilon<T>;
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> p = rng.any_dual_quaternion(4), q = rng.any_dual_quaternion(4);
    const auto got = components(p * q);
    const auto want = components(reference(p, q));
    for (std::size_t k = 0; k < 8; ++k) CHECK(std::fabs(static_cast<L>(got[k]) - want[k]) <= tol);
  }
  // Exact cases: the identity on either side, and T_a T_b = T_(a+b) for small integers.
  const dual_quaternion<T> q = rng.any_dual_quaternion(4);
  CHECK(dual_quaternion<T>::identity() * q == q);
  CHECK(q * dual_quaternion<T>::identity() == q);
  CHECK(dual_quaternion<T>::translation({2, 4, 6}) * dual_quaternion<T>::translation({-1, 2, 8}) == dual_quaternion<T>::translation({1, 6, 14}));
  // NaN and ±∞ reach exactly the components that (1.1) says they reach: every product term is
  // formed in every configuration, only the order of the sums differs.
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (int slot = 0; slot < 8; ++slot) {
    for (const T bad : {nan, inf, -inf}) {
      dual_quaternion<T> p = rng.any_dual_quaternion(4);
      std::array<T*, 8> entries{&p.real.w, &p.real.x, &p.real.y, &p.real.z, &p.dual.w, &p.dual.x, &p.dual.y, &p.dual.z};
      *entries[static_cast<std::size_t>(slot)] = bad;
      const dual_quaternion<T> other = rng.any_dual_quaternion(4);
      for (const auto& [left, right] : {std::pair{p, other}, std::pair{other, p}}) {
        const auto got = components(left * right);
        const auto want = components(reference(left, right));
        for (std::size_t k = 0; k < 8; ++k) {
          CHECK(std::isnan(got[k]) == std::isnan(want[k]));
          CHECK(std::isinf(got[k]) == std::isinf(want[k]));
          if (std::isinf(want[k])) CHECK(std::signbit(got[k]) == std::signbit(want[k]));
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("the three conjugates (Goldman §1.2.2)", "[dual_quaternion][conjugate]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(302);
  const T tol = 64 * epsilon<T>;  // two Hamilton products, values ≤ 1
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> p = rng.any_dual_quaternion(), q = rng.any_dual_quaternion();
    // Definitions component by component.
    CHECK(quaternion_conjugate(q) == dual_quaternion<T>{conjugate(q.real), conjugate(q.dual)});
    CHECK(dual_conjugate(q) == dual_quaternion<T>{q.real, -q.dual});
    CHECK(combined_conjugate(q) == dual_quaternion<T>{conjugate(q.real), -conjugate(q.dual)});
    CHECK(combined_conjugate(q) == dual_conjugate(quaternion_conjugate(q)));
    // Involutions.
    CHECK(quaternion_conjugate(quaternion_conjugate(q)) == q);
    CHECK(dual_conjugate(dual_conjugate(q)) == q);
    CHECK(combined_conjugate(combined_conjugate(q)) == q);
    // Anti-automorphisms and the automorphism.
    CHECK(close(quaternion_conjugate(p * q), quaternion_conjugate(q) * quaternion_conjugate(p), tol));
    CHECK(close(combined_conjugate(p * q), combined_conjugate(q) * combined_conjugate(p), tol));
    CHECK(close(dual_conjugate(p * q), dual_conjugate(p) * dual_conjugate(q), tol));
  }
}

TEMPLATE_TEST_CASE("dot product and norm are dual numbers (Goldman §1.2.3)", "[dual_quaternion][norm]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(303);
  const T tol = 64 * epsilon<T>;  // products of up to four factors ≤ 1 summed over 8 terms
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> p = rng.any_dual_quaternion(), q = rng.any_dual_quaternion();
    const dual_number<T> pq = dot(p, q);
    CHECK(pq == dot(q, p));
    // (p q* + q p*)/2 is a dual number times O: every vector part vanishes.
    const dual_quaternion<T> symmetric = T(0.5) * (p * quaternion_conjugate(q) + q * quaternion_conjugate(p));
    CHECK(close(symmetric.real.vector(), vec3<T>::zero(), tol));
    CHECK(close(symmetric.dual.vector(), vec3<T>::zero(), tol));
    CHECK(close(symmetric.scalar(), pq, tol));
    // |q̂|² = q̂ q̂* = |q0|² + 2 (q0·q1) ε, multiplicative as a dual number.
    const dual_quaternion<T> qq = q * quaternion_conjugate(q);
    CHECK(close(qq.scalar(), norm_squared(q), tol));
    CHECK(close(norm_squared(p * q), norm_squared(p) * norm_squared(q), tol));
    if (norm(q.real) > T(0.1)) {
      const dual_number<T> n = norm(q);
      CHECK(close(n * n, norm_squared(q), 16 * tol));
      CHECK(close(*try_norm(q), n, tol));
      // q̂ q̂⁻¹ = q̂⁻¹ q̂ = 1; the quotient by |q0|² ≥ 0.01 amplifies roundings ≤ 100×.
      const T inverse_tol = 400 * tol;
      CHECK(close(q * inverse(q), dual_quaternion<T>::identity(), inverse_tol));
      CHECK(close(inverse(q) * q, dual_quaternion<T>::identity(), inverse_tol));
      CHECK(close(inverse(q), quaternion_conjugate(q) * inverse(norm_squared(q)), inverse_tol));
    }
  }
}

TEMPLATE_TEST_CASE("unit dual quaternions: rigid motions, inverse = quaternion conjugate", "[dual_quaternion][unit]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(304);
  const T tol = 64 * epsilon<T>;  // a few products of unit values with translations ≤ 5
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion(), r = rng.rigid_motion();
    CHECK(is_unit(q));
    CHECK(is_unit(q * r));  // unit dual quaternions form a group
    CHECK(close(q * quaternion_conjugate(q), dual_quaternion<T>::identity(), 8 * tol));
    CHECK(close(inverse(q), quaternion_conjugate(q), 8 * tol));
    CHECK(close(norm_squared(q), dual_number<T>{1, 0}, 8 * tol));
  }
}

TEMPLATE_TEST_CASE("translation, rotation and their composition against GLM matrices", "[dual_quaternion][glm]", float, double) {
  using T = TestType;
  using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
  dualq::test::random_source<T> rng(305);
  const T tol = 256 * epsilon<T>;  // two sandwiches, coordinates and translations ≤ 5 (×10 scale)
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const vec3<T> t = rng.vector(5), axis = rng.unit_vector();
    const T angle = rng.angle();
    const point<T> x = rng.any_point(5);
    const vec3<T> p = x.weighted_position;
    const glm_mat4 translate = glm::translate(glm_mat4(T(1)), to_glm(t));
    const glm_mat4 rotate_matrix = glm::rotate(glm_mat4(T(1)), angle, to_glm(axis));
    const auto translation = dual_quaternion<T>::translation(t);
    const auto rotation = dual_quaternion<T>::rotation(angle, axis);
    CHECK(close(sandwich_point(translation, x), point<T>::at(glm_transform_point(translate, p)), tol));
    CHECK(close(sandwich_point(rotation, x), point<T>::at(glm_transform_point(rotate_matrix, p)), tol));
    // Composition reads as the book writes it: (T R) applies R first, as the matrix product.
    CHECK(close(sandwich_point(translation * rotation, x), point<T>::at(glm_transform_point(translate * rotate_matrix, p)), tol));
    CHECK(close(sandwich_point(rotation * translation, x), point<T>::at(glm_transform_point(rotate_matrix * translate, p)), tol));
    const auto motion = dual_quaternion<T>::from_rotation_translation(rotation.real, t);
    CHECK(close(motion, translation * rotation, tol));
    CHECK(close(translation_part(motion), t, tol));
    CHECK(rotation_part(motion) == rotation.real);
    // Mass-points keep their mass and move projectively; vectors (mass 0) only rotate.
    const T mass = rng.uniform(T(0.5), 2);
    const point<T> heavy = point<T>::with_mass(p, mass);
    const point<T> moved = sandwich_point(translation * rotation, heavy);
    CHECK(close(moved.mass, mass, tol));
    CHECK(close(moved.weighted_position / moved.mass, glm_transform_point(translate * rotate_matrix, p), 4 * tol));
    const point<T> direction = sandwich_point(translation * rotation, point<T>::at_infinity(t));
    CHECK(close(direction.mass, T(0), tol));
    const auto rotated_vector = rotate_matrix * glm::vec<4, T, glm::defaultp>(t.x, t.y, t.z, T(0));
    CHECK(close(direction.weighted_position, vec3<T>{rotated_vector.x, rotated_vector.y, rotated_vector.z}, tol));
  }
}

TEMPLATE_TEST_CASE("renormalization (Goldman §1.5.2)", "[dual_quaternion][normalize]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(306);
  const T tol = 256 * epsilon<T>;  // quotients by |q0| ∈ [0.1, 2]
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> q = rng.any_dual_quaternion();
    if (norm(q.real) < T(0.1)) continue;
    const dual_quaternion<T> n = normalize(q);
    CHECK(is_unit(n, 16 * epsilon<T>));
    CHECK(close(normalize(n), n, 8 * epsilon<T>));  // idempotent
    // The formula of the book, written independently: q0/|q0| + ε (q1/|q0| − q0 (q0·q1)/|q0|³).
    const T length0 = norm(q.real);
    const dual_quaternion<T> formula{q.real / length0,
                                     q.dual / length0 - (dot(q.real, q.dual) / (length0 * length0 * length0)) * q.real};
    CHECK(close(n, formula, tol));
    // q̂ = |q̂| n̂ with |q̂| a dual scalar.
    CHECK(close(norm(q) * n, q, tol));
    // Same action on points: q X q† = |q0|² n X n†.
    const point<T> x = rng.any_point(2);
    const point<T> by_q = sandwich_point(q, x), by_n = sandwich_point(n, x);
    CHECK(close(by_q.weighted_position / by_q.mass, by_n.weighted_position / by_n.mass, 64 * tol));
    CHECK(close(by_q.mass, length0 * length0 * by_n.mass, tol));
    CHECK(close(*try_normalize(q), n, T(0)));
  }
  // A unit dual quaternion drifted by rounding noise comes back to unit.
  dual_quaternion<T> drifted = rng.rigid_motion();
  drifted.real *= T(1.001);                // |q0|² = 1.002001
  drifted.dual += T(1e-3) * drifted.real;  // q0·q1 ≈ 1e-3
  CHECK_FALSE(is_unit(drifted, T(1e-4)));
  CHECK(is_unit(normalize(drifted), 16 * epsilon<T>));
}

TEMPLATE_TEST_CASE("degenerate dual quaternions (Goldman Appendix A)", "[dual_quaternion][degenerate]", float, double) {
  using T = TestType;
  const dual_quaternion<T> pure_dual{quaternion<T>::zero(), {1, 2, 3, 4}};
  // q0 = 0: no inverse, no norm, no renormalization.
  CHECK_FALSE(try_inverse(pure_dual).has_value());
  CHECK_FALSE(try_normalize(pure_dual).has_value());
  CHECK_FALSE(try_norm(pure_dual).has_value());
  CHECK_FALSE(try_normalize(dual_quaternion<T>{{std::numeric_limits<T>::infinity(), 0, 0, 0}, quaternion<T>::zero()}).has_value());
  CHECK(try_inverse(dual_quaternion<T>{{std::numeric_limits<T>::denorm_min() * 0 + T(1e-3), 0, 0, 0}, quaternion<T>::zero()}).has_value());
  // Every product with a pure dual has zero real part, so no right or left inverse exists.
  dualq::test::random_source<T> rng(307);
  const dual_quaternion<T> any = rng.any_dual_quaternion();
  CHECK((pure_dual * any).real == quaternion<T>::zero());
  CHECK((any * pure_dual).real == quaternion<T>::zero());
  // The fast paths assert and return their documented fallbacks.
  dualq::test::assertion_probe probe;
  CHECK(inverse(pure_dual) == dual_quaternion<T>::zero());
  CHECK(normalize(pure_dual) == dual_quaternion<T>::identity());
  CHECK(norm(pure_dual) == dual_number<T>{0, 0});
  CHECK(dual_quaternion<T>::rotation(T(1), vec3<T>::zero()) == dual_quaternion<T>::identity());
  CHECK(dual_quaternion<T>::screw(T(1), T(2), line<T>{vec3<T>::zero(), vec3<T>::unit_x()}) == dual_quaternion<T>::identity());
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(5));
}

TEST_CASE("dual quaternion algebra is constexpr and the type trivially copyable", "[dual_quaternion][constexpr]") {
  constexpr auto t = dual_quaternion<double>::translation({2, 4, 6});
  static_assert(t.dual == quaternion<double>{0, 1, 2, 3}, "T_t = O + ε t/2");
  constexpr auto tt = t * t;
  static_assert(tt.dual == quaternion<double>{0, 2, 4, 6}, "T_t T_t = T_2t");
  static_assert(translation_part(t) == vec3<double>{2, 4, 6}, "t = 2 vec(q1 q0*)");
  static_assert(quaternion_conjugate(t) * t == dual_quaternion<double>::identity(), "unit inverse");
  static_assert(dot(t, t).real == 1 && dot(t, t).dual == 0, "unit");
  static_assert(std::is_trivially_copyable<dual_quaternion<float>>::value, "trivially copyable");
  static_assert(std::is_standard_layout<dual_quaternion<double>>::value, "standard layout");
  static_assert(sizeof(dual_quaternion<float>) == 8 * sizeof(float), "8 floats, no padding");
  CHECK(true);
}

TEST_CASE("scalar arguments convert to the element type (float with double or int literals)", "[dual_quaternion][scalars]") {
  // The scalar of an operator or a parameter t is not deduced: 0.5 and 2 convert to float.
  const vec3<float> v = 2 * vec3<float>{1, 2, 3};
  CHECK(v == vec3<float>{2, 4, 6});
  const dual_quaternion<float> half = 0.5 * dual_quaternion<float>::identity();
  CHECK(half.real.w == 0.5f);
  CHECK((dual_number<float>{1, 1} + 1) == dual_number<float>{2, 1});
  CHECK(pow(dual_number<double>{2, 1}, 3) == dual_number<double>{8, 12});  // 3·2²·1 = 12
  const quaternion<float> q = quaternion<float>::rotation(1.0f, vec3<float>::unit_z());
  CHECK(slerp(quaternion<float>::identity(), q, 0.5) == slerp(quaternion<float>::identity(), q, 0.5f));
  CHECK(pow(q, 2) == pow(q, 2.0f));
}
