// Tests for dualq/screw.hpp (Goldman §1.4.3, Chasles): to_screw / from_screw against GLM screw
// matrices and screw parameters read off 4x4 matrices, the round trips both ways, the
// dual-angle form, every degenerate case (pure translations, identity, −O, θ = π, θ near 0
// and near 2π), the checked twin and the assertions.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <dualq/glm.hpp>
#include <dualq/screw.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"
#include "support/screw_reference.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::pi;
using dualq::test::scaled;

namespace {
template <class T>
bool all_finite(const screw_parameters<T>& s) {
  const auto f = [](const vec3<T>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  return std::isfinite(s.angle) && std::isfinite(s.distance) && f(s.axis.direction) && f(s.axis.moment);
}
// The canonical line of a screw: unit direction, moment ⊥ direction.
template <class T>
void check_canonical_axis(const screw_parameters<T>& s, T tol) {
  CHECK(close(length(s.axis.direction), T(1), tol));
  CHECK(std::fabs(dot(s.axis.direction, s.axis.moment)) <= scaled(tol, length(s.axis.moment)));
}
}  // namespace

TEMPLATE_TEST_CASE("to_screw reproduces the motion as a GLM screw matrix (Goldman §1.4.3)", "[screw]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1401);
  int reversed = 0;
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> r = rng.unit_quaternion();
    const vec3<T> v = rng.vector(5);
    dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(r, v);
    // Half of the cases use the other representative −q̂ (θ ∈ (π, 2π), reversed axis).
    if (i % 2 == 1) {
      q = -q;
      ++reversed;
    }
    const screw_parameters<T> s = to_screw(q);
    REQUIRE(all_finite(s));
    CHECK(s.angle >= T(0));
    CHECK(s.angle < T(2) * pi<T>);
    check_canonical_axis(s, T(16) * epsilon<T>);  // a normalization and one projection
    const glm::dvec3 u = dualq::test::to_dvec3(s.axis.direction);
    const glm::dvec3 a = dualq::test::to_dvec3(s.axis_point());
    const auto expected = dualq::test::rigid_matrix(r, v);
    const auto screw = dualq::test::screw_matrix(double(s.angle), double(s.distance), u, a);
    // The screw matrix multiplies a (|a| ≈ |t⊥|/θ for small θ) by I − R, so its rounding
    // scales with |a|; inputs rounded to T; ~30 roundings of values ≤ 10.
    const T tol = T(256) * epsilon<T> * (T(10) + length(s.axis_point()));
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 3; ++row) CHECK(std::fabs(screw[c][row] - expected[c][row]) <= tol);
    // d is the component of the translation along the axis (read off the matrix).
    CHECK(close(double(s.distance), glm::dot(u, glm::dvec3(expected[3])), double(tol)));
  }
  CHECK(reversed == dualq::test::random_cases / 2);
}

TEMPLATE_TEST_CASE("to_screw agrees with screw parameters read off the 4x4 matrix", "[screw]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1402);
  int compared = 0;
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const quaternion<T> r = rng.unit_quaternion();
    const vec3<T> v = rng.vector(5);
    const dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(r, v);
    const auto m = dualq::test::screw_of_matrix(dualq::test::rigid_matrix(r, v));
    // The matrix route divides by sin θ: compare where θ ∈ [0.05, π − 0.05] (conditioning ≤ 20).
    if (m.angle < 0.05 || m.angle > double(pi<T>) - 0.05) continue;
    ++compared;
    const screw_parameters<T> s = to_screw(q);
    // The matrix gives θ ∈ [0, π]; to_screw gives θ ∈ [0, 2π): θ > π means the reversed axis.
    const double sign = s.angle > pi<T> ? -1.0 : 1.0;
    const double angle = s.angle > pi<T> ? 2.0 * double(pi<T>) - double(s.angle) : double(s.angle);
    const double tol = 512.0 * double(epsilon<T>);  // the sin θ division amplifies by ≤ 20; values ≤ 10
    CHECK(std::fabs(angle - m.angle) <= tol);
    CHECK(glm::length(sign * dualq::test::to_dvec3(s.axis.direction) - m.direction) <= tol);
    CHECK(std::fabs(sign * double(s.distance) - m.distance) <= tol * 10);
    // Axis points may differ only along the axis; both are the foot of the perpendicular from O.
    CHECK(glm::length(dualq::test::to_dvec3(s.axis_point()) - m.point) <= tol * 400);  // |a| ≤ |t|/sin: ≤ 20·10
  }
  CHECK(compared > dualq::test::random_cases * 9 / 10);
}

TEMPLATE_TEST_CASE("from_screw moves points like the GLM screw matrix", "[screw]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1403);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const vec3<T> through = rng.vector(5);
    const vec3<T> u = rng.unit_vector();
    const screw_parameters<T> s{rng.uniform(-2 * pi<T>, 2 * pi<T>), rng.uniform(-5, 5),
                                line<T>::from_point_direction(through, u)};
    const dual_quaternion<T> q = from_screw(s);
    CHECK(is_unit(q, T(16) * epsilon<T>));
    const auto m = dualq::test::screw_matrix(double(s.angle), double(s.distance),
                                             dualq::test::to_dvec3(u), dualq::test::to_dvec3(through));
    const vec3<T> p = rng.vector(5);
    const T tol = T(128) * epsilon<T> * T(20);  // ~20 roundings; |p − a| + |d| ≤ 20
    CHECK(close(dualq::test::move_point(q, p), dualq::test::from_dvec3<T>(dualq::test::apply(m, dualq::test::to_dvec3(p))), tol));
    // The axis is invariant: a point on it slides by d along u.
    const vec3<T> on_axis = through + rng.uniform(-3, 3) * u;
    CHECK(close(dualq::test::move_point(q, on_axis), on_axis + s.distance * u, tol));
  }
}

TEMPLATE_TEST_CASE("round trips: from_screw(to_screw(q)) == q and to_screw(from_screw(s)) == s", "[screw]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1404);
  int compared = 0;
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    dual_quaternion<T> q = rng.rigid_motion(5);
    if (i % 2 == 1) q = -q;
    // Near q0 = −O (θ near 2π) the angle kept in [0, 2π) holds sin(θ/2) only to absolute
    // precision ε·π, so sin(θ/2)·m loses relative precision π ε/|vec q0| there (measured: 850 ε
    // at |vec q0| = 6e-4 in float); such inputs are tested in "θ near 0 and near 2π".
    if (q.real.w < T(0) && length(q.real.vector()) < T(0.05)) continue;
    ++compared;
    // Same sign back: θ ∈ [0, 2π) tells q̂ from −q̂. sin(θ/2)·m reproduces vec q1's normal
    // part to rounding (÷ |vec q0| ≥ 0.05 at worst near 2π: ≤ 60 ε); translations ≤ 9.
    const T tol = T(64) * epsilon<T> * T(10);
    CHECK(close(from_screw(to_screw(q)), q, tol));
  }
  CHECK(compared > dualq::test::random_cases * 9 / 10);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    // θ ∈ [0.1, 2π − 0.1]: recovering m divides by sin(θ/2) ≥ 0.05 (θ near 0 tested below).
    const vec3<T> through = rng.vector(5);
    const screw_parameters<T> s{rng.uniform(T(0.1), 2 * pi<T> - T(0.1)), rng.uniform(-5, 5),
                                line<T>::from_point_direction(through, rng.unit_vector())};
    const screw_parameters<T> back = to_screw(from_screw(s));
    const T tol = T(64) * epsilon<T> * T(10);  // ~10 roundings of values ≤ 10
    CHECK(close(back.angle, s.angle, tol));
    CHECK(close(back.distance, s.distance, tol));
    CHECK(close(back.axis.direction, s.axis.direction, tol));
    CHECK(close(back.axis.moment, s.axis.moment, T(20) * tol));  // ÷ sin(θ/2) ≥ 0.05
  }
}

TEMPLATE_TEST_CASE("the dual-angle form cos(θ̂/2) + sin(θ̂/2) L̂ (Goldman §1.4.3)", "[screw]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1405);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const line<T> axis = rng.any_line(5);
    const dual_number<T> dual_angle{rng.uniform(-2 * pi<T>, 2 * pi<T>), rng.uniform(-5, 5)};
    const screw_parameters<T> s{dual_angle.real, dual_angle.dual, axis};
    const T tol = T(32) * epsilon<T> * T(10);  // a few roundings of values ≤ 10
    CHECK(close(from_screw(dual_angle, axis), from_screw(s), tol));
    CHECK(s.dual_angle() == dual_angle);
    // A non-unit direction is normalized together with the moment: L̂ = (v + ε m)/|v|.
    const line<T> scaled_axis{T(3) * axis.direction, T(3) * axis.moment};
    CHECK(close(from_screw(dual_angle, scaled_axis), from_screw(s), tol));
    // Also when |v|² would underflow or overflow (|v| = 1e-25 or 1e25, both types).
    const line<T> tiny_axis{T(1e-25) * axis.direction, T(1e-25) * axis.moment};
    const line<T> huge_axis{T(1e25) * axis.direction, T(1e25) * axis.moment};
    CHECK(close(from_screw(dual_angle, tiny_axis), from_screw(s), tol));
    CHECK(close(from_screw(dual_angle, huge_axis), from_screw(s), tol));
    // screw_dual_angle reads θ̂ back (θ in [0, 2π) for the representative given).
    const dual_quaternion<T> q = from_screw(s);
    const dual_number<T> back = screw_dual_angle(q);
    CHECK(close(from_screw(back, to_screw(q).axis), q, tol));
  }
}

TEMPLATE_TEST_CASE("degenerate screws: pure translations, identity, −O, θ = π (Goldman §1.4.3)", "[screw][edge]", float, double) {
  using T = TestType;
  const T tol = T(16) * epsilon<T> * T(4);  // a few roundings of values ≤ 4
  SECTION("identity: u = (0, 0, 1), d = 0, m = 0, θ = 0") {
    const screw_parameters<T> s = to_screw(dual_quaternion<T>::identity());
    CHECK(s.angle == T(0));
    CHECK(s.distance == T(0));
    CHECK(s.axis.direction == vec3<T>::unit_z());
    CHECK(s.axis.moment == vec3<T>::zero());
    CHECK(from_screw(s) == dual_quaternion<T>::identity());
  }
  SECTION("−O (the identity as a turn by 2π): θ = 2π, d = 0") {
    const screw_parameters<T> s = to_screw(-dual_quaternion<T>::identity());
    CHECK(close(s.angle, T(2) * pi<T>, tol));
    CHECK(s.distance == T(0));
    CHECK(s.axis.direction == vec3<T>::unit_z());
    CHECK(close(from_screw(s), -dual_quaternion<T>::identity(), tol));
  }
  SECTION("pure translation: θ = 0, u = t/|t|, d = |t|, axis through O") {
    const vec3<T> t{T(1), T(-2), T(2)};
    const dual_quaternion<T> q = dual_quaternion<T>::translation(t);
    const screw_parameters<T> s = to_screw(q);
    CHECK(s.angle == T(0));
    CHECK(close(s.distance, T(3), tol));
    CHECK(close(s.axis.direction, t / T(3), tol));
    CHECK(s.axis.moment == vec3<T>::zero());
    CHECK(close(from_screw(s), q, tol));
  }
  SECTION("negated pure translation −O − ε t/2: θ = 2π, same sign back") {
    const vec3<T> t{T(0), T(0.6), T(-0.8)};
    const dual_quaternion<T> q = -dual_quaternion<T>::translation(t);
    const screw_parameters<T> s = to_screw(q);
    CHECK(close(s.angle, T(2) * pi<T>, tol));
    CHECK(close(s.distance, T(1), tol));
    CHECK(close(s.axis.direction, t, tol));
    CHECK(close(from_screw(s), q, tol));
  }
  SECTION("θ = π exactly (scal q0 = 0) is regular") {
    // q0 = (0, u) exactly; the screw through p with direction u and d = 1.5, from the
    // expanded formula q1 = −(d/2) sin(θ/2) + sin(θ/2) m + (d/2) cos(θ/2) u at θ = π.
    const vec3<T> u{T(0), T(0.6), T(0.8)};
    const vec3<T> p{T(1), T(2), T(-1)};
    const vec3<T> m = cross(p, u);
    const dual_quaternion<T> q{quaternion<T>::pure(u), quaternion<T>::from_parts(T(-0.75), m)};
    REQUIRE(is_unit(q, tol));
    const screw_parameters<T> s = to_screw(q);
    CHECK(close(s.angle, pi<T>, tol));
    CHECK(close(s.distance, T(1.5), tol));
    CHECK(close(s.axis.direction, u, tol));
    CHECK(close(s.axis.moment, m, tol));
    CHECK(close(from_screw(s), q, tol));
    // Against GLM: a half turn about the line, then 1.5 along it.
    const auto matrix = dualq::test::screw_matrix(double(pi<T>), 1.5, dualq::test::to_dvec3(u), dualq::test::to_dvec3(p));
    const vec3<T> x{T(3), T(-1), T(2)};
    CHECK(close(dualq::test::move_point(q, x), dualq::test::from_dvec3<T>(dualq::test::apply(matrix, dualq::test::to_dvec3(x))), T(8) * tol));
  }
}

TEMPLATE_TEST_CASE("screws with θ near 0 and near 2π: no NaN, exact round trips (Goldman §1.4.3)", "[screw][edge]", float, double) {
  using T = TestType;
  const vec3<T> u = normalize(vec3<T>{T(1), T(2), T(-2)});
  const line<T> axis = line<T>::from_point_direction({T(1), T(-3), T(2)}, u);
  for (const T angle : {T(1e-8), T(1e-6), T(-1e-7), T(1e-4), T(2) * pi<T> - T(1e-6)}) {
    CAPTURE(angle);
    const dual_quaternion<T> q = dual_quaternion<T>::screw(angle, T(0.5), axis);
    const screw_parameters<T> s = to_screw(q);
    REQUIRE(all_finite(s));
    const T tol = T(32) * epsilon<T> * T(4);  // a few roundings of values ≤ 4
    CHECK(close(from_screw(s), q, tol));
    check_canonical_axis(s, T(16) * epsilon<T>);
    // Where the rotation is resolved (|sin(θ/2)| > ε) the axis comes back. vec q1 holds
    // sin(θ/2) m next to (d/2) cos(θ/2) u, each to absolute rounding ε |q1|, so m = its
    // normal part / sin(θ/2) is determined only to ε |q1| / |sin(θ/2)|: the conditioning of the
    // axis position of a small rotation, whatever the algorithm.
    const T sin_half = std::sin(angle / 2);
    if (std::fabs(sin_half) > T(4) * epsilon<T>) {
      const T sign = sin_half > T(0) ? T(1) : T(-1);
      const T moment_tol = T(16) * epsilon<T> * (length(axis.moment) + T(1) / std::fabs(sin_half));  // |q1| ≤ 1
      CHECK(close(sign * s.axis.direction, u, tol));
      CHECK(close(sign * s.axis.moment, axis.moment, moment_tol));
      CHECK(close(sign * s.distance, T(0.5), tol));
    }
  }
  // Below the resolution of T, q0 = O to rounding: a pure translation along the axis (plus the
  // tiny rotation's displacement), θ = 0 exactly.
  const dual_quaternion<T> tiny = dual_quaternion<T>::screw(T(1e-30), T(0.5), axis);
  const screw_parameters<T> s = to_screw(tiny);
  CHECK(s.angle == T(0));
  CHECK(s.axis.moment == vec3<T>::zero());
  CHECK(close(from_screw(s), tiny, T(16) * epsilon<T>));
}

TEMPLATE_TEST_CASE("a small relative rotation computed as a product: d stays stable", "[screw][edge]", float, double) {
  using T = TestType;
  // q = A* (A S) = S up to absolute rounding ε |t_A| in every component. d = u·t is stable;
  // the equal −2 scal(q1)/sin(θ/2) would carry ε |t_A| / sin(θ/2) (Goldman §1.4.3).
  dualq::test::random_source<T> rng(1407);
  const line<T> axis = line<T>::from_point_direction({T(0.5), T(-1), T(0.25)}, normalize(vec3<T>{T(2), T(1), T(-1)}));
  const T angle = std::is_same<T, float>::value ? T(1e-3) : T(1e-6);
  const dual_quaternion<T> small = dual_quaternion<T>::screw(angle, T(0.5), axis);
  for (int i = 0; i < 100; ++i) {
    const dual_quaternion<T> big = rng.rigid_motion(50);
    const dual_quaternion<T> q = quaternion_conjugate(big) * (big * small);
    const screw_parameters<T> s = to_screw(q);
    // ε |t_A| ≤ 90 ε absolute in q1, times the lever |a| ≤ 1.2 of the small axis for u·t.
    CHECK(close(s.distance, T(0.5), T(64) * epsilon<T> * T(90)));
  }
}

TEMPLATE_TEST_CASE("a tiny rotation about a far axis keeps its huge but exact moment", "[screw][edge]", float, double) {
  using T = TestType;
  // θ = 1e-3 about a line at distance 1e3 from O: the translation t ≈ θ·1e3 ≈ 1 is mostly
  // perpendicular to the axis, and a = u × m must come back as the far point.
  const vec3<T> far_point{T(1000), T(0), T(0)};
  const line<T> axis = line<T>::from_point_direction(far_point, vec3<T>::unit_z());
  const dual_quaternion<T> q = dual_quaternion<T>::screw(T(1e-3), T(0.25), axis);
  const screw_parameters<T> s = to_screw(q);
  CHECK(close(s.angle, T(1e-3), T(1e-3) * T(16) * epsilon<T>));           // relative rounding
  CHECK(close(s.axis_point(), far_point, T(1000) * T(64) * epsilon<T>));  // relative rounding of |a| = 1e3
  CHECK(close(s.distance, T(0.25), T(64) * epsilon<T>));
}

TEMPLATE_TEST_CASE("try_to_screw is empty exactly on non-unit input, to_screw asserts", "[screw][error]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1406);
  const dual_quaternion<T> q = rng.rigid_motion(3);
  CHECK(try_to_screw(q).has_value());
  CHECK(try_to_screw(dual_quaternion<T>::identity()).has_value());
  CHECK(try_to_screw(-dual_quaternion<T>::translation({T(1), T(2), T(3)})).has_value());
  CHECK_FALSE(try_to_screw(dual_quaternion<T>::zero()).has_value());
  CHECK_FALSE(try_to_screw(dual_quaternion<T>{quaternion<T>::zero(), q.dual}).has_value());  // q0 = 0
  CHECK_FALSE(try_to_screw(T(2) * q).has_value());
  CHECK_FALSE(try_to_screw(dual_quaternion<T>{q.real, q.dual + T(0.1) * q.real}).has_value());  // q0·q1 ≠ 0
  {
    dualq::test::assertion_probe probe;
    const screw_parameters<T> s = to_screw(T(2) * q);
    CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
    // Fallback: the screw of the renormalized input.
    const screw_parameters<T> expected = to_screw(q);
    CHECK(close(s.angle, expected.angle, T(16) * epsilon<T>));
    CHECK(close(s.axis.direction, expected.axis.direction, T(16) * epsilon<T>));
    CHECK(close(s.distance, expected.distance, T(16) * epsilon<T> * T(6)));  // |d| ≤ 5.2
    CHECK(close(s.axis.moment, expected.axis.moment, T(64) * epsilon<T> * T(6)));
  }
  {
    dualq::test::assertion_probe probe;
    const screw_parameters<T> s = to_screw(dual_quaternion<T>::zero());
    CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
    CHECK(s.angle == T(0));
    CHECK(s.distance == T(0));
    CHECK(s.axis.direction == vec3<T>::unit_z());
  }
  {
    dualq::test::assertion_probe probe;
    const line<T> no_direction{vec3<T>::zero(), vec3<T>::unit_x()};
    CHECK(from_screw(screw_parameters<T>{T(1), T(1), no_direction}) == dual_quaternion<T>::identity());
    CHECK(from_screw(dual_number<T>{T(1), T(1)}, no_direction) == dual_quaternion<T>::identity());
    CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
  }
}

TEST_CASE("to_screw matches the Python reference screw_params", "[screw][reference]") {
  // screw_params(dq_screw(2.2, -0.7, unit([1, 2, -1]), [0.5, -1, 3])) and of its
  // negation, printed with 17 digits by tests/reference/dualq_reference.py.
  const vec3<double> u = normalize(vec3<double>{1, 2, -1});
  const line<double> axis = line<double>::from_point_direction({0.5, -1, 3}, u);
  const dual_quaternion<double> q = dual_quaternion<double>::screw(2.2, -0.7, axis);
  const screw_parameters<double> s = to_screw(q);
  const double tol = 64 * epsilon<double>;  // a few roundings of values ≤ 4
  CHECK(close(s.angle, 2.2, tol));
  CHECK(close(s.distance, -0.7, tol));
  CHECK(close(s.axis.direction, vec3<double>{0.40824829046386302, 0.81649658092772603, -0.40824829046386302}, tol));
  CHECK(close(s.axis.moment, vec3<double>{-2.0412414523193152, 1.4288690166235207, 0.81649658092772615}, tol));
  const screw_parameters<double> r = to_screw(-q);
  CHECK(close(r.angle, 4.0831853071795861, tol));
  CHECK(close(r.distance, 0.7, tol));
  CHECK(close(r.axis.direction, -s.axis.direction, tol));
  CHECK(close(r.axis.moment, -s.axis.moment, tol));
}

TEMPLATE_TEST_CASE("to_screw of a pure translation by a subnormal vector: the axis is exactly unit", "[screw][degenerate]", float, double) {
  using T = TestType;
  // Found by fuzz_screw: q̂ = −O + ε t/2 with t = (2, 2, 0) · denorm_min. u = t/|t| computed
  // from an inexact subnormal |t| was 6 % off unit; try_normalize rescales by 2^k first.
  const T tiny = std::numeric_limits<T>::denorm_min();
  const dual_quaternion<T> q{{T(-1), T(0), T(0), T(0)}, {T(0), -tiny, -tiny, T(0)}};
  const screw_parameters<T> s = to_screw(q);
  CHECK(std::fabs(length(s.axis.direction) - T(1)) <= 2 * epsilon<T>);  // one normalization
  CHECK(close(s.axis.direction, vec3<T>{T(1), T(1), T(0)} / std::sqrt(T(2)), 2 * epsilon<T>));
  CHECK(s.axis.moment == vec3<T>::zero());
}
