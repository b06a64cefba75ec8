// Tests for dualq/motion_parameters.hpp: rotation angle and axis against the parameters a
// motion was built from, canonical_sign and same_motion on both representatives and the
// ties, pow(−q̂, t) against pow(q̂, t) times a turn about the screw axis, twists against
// (θ u, θ m + d u) written out from the screw, and values pasted from pytransform3d 3.18.0
// and DQ Robotics (Python, 26.4.0a7) with their provenance.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <dualq/motion.hpp>
#include <dualq/motion_parameters.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::assertion_probe;
using dualq::test::close;
using dualq::test::pi;
using dualq::test::random_cases;
using dualq::test::random_source;
using dualq::test::scaled;

namespace {
template <class T>
bool close_twist(const twist<T>& a, const twist<T>& b, T tol) {
  return close(a.angular, b.angular, tol) && close(a.linear, b.linear, tol);
}
template <class T>
dual_quaternion<T> dq_from(const double (&c)[8]) {
  return {{T(c[0]), T(c[1]), T(c[2]), T(c[3])}, {T(c[4]), T(c[5]), T(c[6]), T(c[7])}};
}
/// A screw with known parameters: angle θ, slide d, unit axis u through the point a.
template <class T>
struct known_screw {
  T angle, distance;
  vec3<T> u, a;
  dual_quaternion<T> q() const { return dual_quaternion<T>::screw(angle, distance, line<T>::from_point_direction(a, u)); }
  vec3<T> moment() const { return cross(a, u); }
};
template <class T>
known_screw<T> random_screw(random_source<T>& rng, T lo, T hi) {
  known_screw<T> s{};
  s.angle = rng.uniform(lo, hi);
  s.distance = rng.uniform(T(-3), T(3));
  s.u = rng.unit_vector();
  s.a = rng.vector(3);
  return s;
}
}  // namespace

TEMPLATE_TEST_CASE("rotation_angle and rotation_axis give the built screw", "[motion_parameters]", float, double) {
  using T = TestType;
  random_source<T> rng(1601);
  for (int i = 0; i < random_cases; ++i) {
    // θ ∈ (0.01, 2π − 0.01): the atan2 of half-angles is well conditioned there.
    const known_screw<T> s = random_screw(rng, T(0.01), T(2) * pi<T> - T(0.01));
    const dual_quaternion<T> q = s.q();
    // A handful of roundings in sin/cos of θ/2 and in |vec q0|.
    const T tol = T(64) * epsilon<T>;
    CHECK(close(rotation_angle(q), s.angle, tol));
    CHECK(close(rotation_axis(q), s.u, tol / std::sin(s.angle / T(2))));
    // −q̂: the angle 2π − θ about −u.
    CHECK(close(rotation_angle(-q), T(2) * pi<T> - s.angle, tol));
    CHECK(close(rotation_axis(-q), -s.u, tol / std::sin(s.angle / T(2))));
    // Scale invariance: 3q̂ and 1e-30 q̂ (denormal-range squares in float) give the same.
    CHECK(close(rotation_angle(T(3) * q), s.angle, tol));
    CHECK(close(rotation_angle(T(1e-30) * q), s.angle, tol));
    CHECK(close(rotation_axis(T(1e-30) * q), s.u, tol / std::sin(s.angle / T(2))));
    // The quaternion overloads: the rotation part alone.
    CHECK(rotation_angle(q.real) == rotation_angle(q));
    CHECK(rotation_axis(q.real) == rotation_axis(q));
    CHECK(close(rotation_angle(quaternion<T>::rotation(s.angle, s.u)), s.angle, tol));
    // The same numbers as to_screw, without it.
    const screw_parameters<T> sp = to_screw(q);
    CHECK(close(rotation_angle(q), sp.angle, tol));
    CHECK(close(rotation_axis(q), sp.axis.direction, tol / std::sin(s.angle / T(2))));
  }
}

TEMPLATE_TEST_CASE("rotation_angle and rotation_axis edge cases", "[motion_parameters]", float, double) {
  using T = TestType;
  const auto id = dual_quaternion<T>::identity();
  CHECK(rotation_angle(id) == T(0));
  CHECK(rotation_axis(id) == vec3<T>::unit_z());
  CHECK(rotation_angle(-id) == T(2) * pi<T>);  // atan2(0, −1) = π exactly in T
  const auto shift = dual_quaternion<T>::translation({1, 2, 3});
  CHECK(rotation_angle(shift) == T(0));
  CHECK(rotation_axis(shift) == vec3<T>::unit_z());
  const auto half = dual_quaternion<T>::rotation(pi<T>, vec3<T>{0, 3, 4});
  CHECK(close(rotation_angle(half), pi<T>, T(4) * epsilon<T>));
  CHECK(close(rotation_axis(half), vec3<T>{0, T(0.6), T(0.8)}, T(4) * epsilon<T>));
  CHECK(rotation_angle(dual_quaternion<T>::zero()) == T(0));
  CHECK(rotation_axis(dual_quaternion<T>::zero()) == vec3<T>::unit_z());
}

TEMPLATE_TEST_CASE("canonical_sign picks scal q0 >= 0 and breaks ties", "[motion_parameters]", float, double) {
  using T = TestType;
  random_source<T> rng(1602);
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion();
    const dual_quaternion<T> c = canonical_sign(q);
    CHECK(c.real.w >= T(0));
    CHECK((c == q || c == -q));
    CHECK(canonical_sign(-q) == c);
    CHECK(canonical_sign(c) == c);
    CHECK(rotation_angle(c) <= pi<T>);
    const point<T> p = rng.any_point();
    CHECK(close(transform(c, p), transform(q, p), T(64) * epsilon<T> * T(20)));  // |t| ≲ 9, |p| ≲ 9
    const quaternion<T> r = rng.any_quaternion();
    CHECK(canonical_sign(r).w >= T(0));
    CHECK(canonical_sign(-r) == canonical_sign(r));
  }
  // Ties: scal q0 = 0 (half turns), then q0 = 0.
  const dual_quaternion<T> half{{T(0), T(-0.6), T(0.8), T(0)}, {T(0), T(1), T(2), T(3)}};
  CHECK(canonical_sign(half) == -half);
  CHECK(canonical_sign(-half) == -half);
  const dual_quaternion<T> half_y{{T(0), T(0), T(-1), T(0)}, {T(0), T(1), T(0), T(0)}};
  CHECK(canonical_sign(half_y).real.y == T(1));
  const dual_quaternion<T> no_rotation{{T(0), T(0), T(0), T(0)}, {T(0), T(0), T(-2), T(1)}};
  CHECK(canonical_sign(no_rotation).dual.y == T(2));
  CHECK(canonical_sign(quaternion<T>{T(0), T(0), T(0), T(-1)}) == quaternion<T>{T(0), T(0), T(0), T(1)});
  CHECK(canonical_sign(dual_quaternion<T>::zero()) == dual_quaternion<T>::zero());
}

TEMPLATE_TEST_CASE("same_motion compares up to sign", "[motion_parameters]", float, double) {
  using T = TestType;
  random_source<T> rng(1603);
  for (int i = 0; i < random_cases; ++i) {
    const dual_quaternion<T> a = rng.rigid_motion();
    CHECK(same_motion(a, a));
    CHECK(same_motion(a, -a));
    // The same motion built another way: by its matrix parts, rounded independently.
    const dual_quaternion<T> b = dual_quaternion<T>::from_rotation_translation(-a.real, translation_part(a));
    CHECK(same_motion(a, b, T(64) * epsilon<T>));
    // A different motion: 1e-3 more rotation about x is far beyond the tolerance.
    const dual_quaternion<T> c = dual_quaternion<T>::rotation(T(2e-3), vec3<T>::unit_x()) * a;
    CHECK_FALSE(same_motion(a, c));
    CHECK_FALSE(same_motion(-a, c));
  }
  // Large translations: the bound scales with the size of the components.
  const auto far = dual_quaternion<T>::translation({T(1e6), T(0), T(0)});
  const auto far_shifted = dual_quaternion<T>::translation({T(1e6) * (T(1) + epsilon<T>), T(0), T(0)});
  CHECK(same_motion(far, -far_shifted, T(4) * epsilon<T>));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const dual_quaternion<T> broken{{nan, T(0), T(0), T(0)}, {T(0), T(0), T(0), T(0)}};
  CHECK_FALSE(same_motion(broken, broken));
}

TEMPLATE_TEST_CASE("pow of -q is pow of q times a turn about the screw axis", "[motion_parameters]", float, double) {
  using T = TestType;
  random_source<T> rng(1604);
  for (int i = 0; i < random_cases; ++i) {
    // θ ∈ (0.1, π − 0.1): q̂ has scal q0 > 0, −q̂ the angle 2π − θ about −u.
    const known_screw<T> s = random_screw(rng, T(0.1), pi<T> - T(0.1));
    const dual_quaternion<T> q = s.q();
    const T t = rng.uniform(T(-1.5), T(1.5));
    const line<T> axis = line<T>::from_point_direction(s.a, s.u);
    // log(−q̂) = log q̂ − π L̂, so (−q̂)ᵗ = q̂ᵗ · (rotation by −2πt about L̂); they commute.
    const dual_quaternion<T> expected = pow(q, t) * dual_quaternion<T>::rotation(-T(2) * pi<T> * t, axis);
    // log near the far side: the dual part of log(−q̂) is divided by sin of half of
    // 2π − θ ≥ sin 0.05; ~40 roundings of values ≲ 10 (|a| ≲ 5, 2π·1.5 of angle).
    const T tol = T(2048) * epsilon<T>;
    CHECK(close(pow(-q, t), expected, tol));
    // t = ½: the two square roots differ by the half turn −L̂ (the pure dual quaternion of the axis).
    const dual_quaternion<T> l{quaternion<T>::pure(s.u), quaternion<T>::pure(s.moment())};
    const dual_quaternion<T> root = pow(q, T(0.5));
    CHECK(close(pow(-q, T(0.5)), root * -l, tol));
    CHECK(close(pow(-q, T(0.5)) * pow(-q, T(0.5)), -q, tol));
    CHECK(same_motion(root * root, q, tol));
    // The short-way root from either representative: canonical_sign first.
    CHECK(close(pow(canonical_sign(-q), T(0.5)), root, tol));
    CHECK(rotation_angle(root) <= pi<T> / T(2) + tol);
  }
}

TEMPLATE_TEST_CASE("to_twist is (theta u, theta m + d u) of the canonical screw", "[motion_parameters]", float, double) {
  using T = TestType;
  random_source<T> rng(1605);
  for (int i = 0; i < random_cases; ++i) {
    const known_screw<T> s = random_screw(rng, T(0.01), pi<T> - T(0.01));
    const dual_quaternion<T> q = s.q();
    const twist<T> expected{s.angle * s.u, s.angle * s.moment() + s.distance * s.u};
    // log: ~20 roundings of values ≲ 3π·3.
    const T tol = T(256) * epsilon<T> * T(10);
    CHECK(close_twist(to_twist(q), expected, tol));
    CHECK(close_twist(to_twist(-q), expected, tol));  // a function of the motion
    CHECK(close(from_twist(expected), q, tol));
    CHECK(close(from_twist(to_twist(-q)), q, tol));  // = canonical_sign(−q̂) = q̂ here
    // The factor 2 with log.
    const dual_quaternion<T> l = log(q);
    CHECK(close_twist(to_twist(q), twist<T>{T(2) * l.real.vector(), T(2) * l.dual.vector()}, tol));
    // screw_axis and pitch from to_screw: ξ = θ S, h = d/θ.
    const screw_parameters<T> sp = to_screw(q);
    CHECK(close_twist(sp.angle * screw_axis(sp), expected, tol));
    REQUIRE(try_pitch(sp).has_value());
    CHECK(close(*try_pitch(sp), s.distance / s.angle, tol / s.angle));
    const std::optional<twist<T>> checked = try_to_twist(q);
    REQUIRE(checked.has_value());
    CHECK(*checked == to_twist(q));
  }
  // A pure translation by t: ξ = (0, t), S = (0, t/|t|), no pitch.
  const vec3<T> t{1, 2, -2};
  const auto shift = dual_quaternion<T>::translation(t);
  CHECK(close_twist(to_twist(shift), twist<T>{vec3<T>::zero(), t}, T(4) * epsilon<T>));
  CHECK(from_twist(twist<T>{vec3<T>::zero(), t}) == shift);
  const screw_parameters<T> st = to_screw(shift);
  CHECK(close_twist(screw_axis(st), twist<T>{vec3<T>::zero(), t / T(3)}, T(4) * epsilon<T>));
  CHECK_FALSE(try_pitch(st).has_value());
  CHECK(to_twist(dual_quaternion<T>::identity()) == twist<T>{vec3<T>::zero(), vec3<T>::zero()});
  // A half turn with scalar part exactly 0: canonical_sign picks +x over −x, the twist is π x.
  const dual_quaternion<T> half_turn{{T(0), T(-1), T(0), T(0)}, quaternion<T>::zero()};
  CHECK(close_twist(to_twist(half_turn), twist<T>{{pi<T>, 0, 0}, {0, 0, 0}}, T(4) * epsilon<T>));
  CHECK(to_twist(half_turn) == to_twist(-half_turn));
  // Not unit: try_ is empty, the plain one asserts and twists the renormalized motion.
  // A unit q̂ whose translation overflows T (found by fuzz_pga): no representable twist.
  const dual_quaternion<T> huge{{0, 1, 0, 0}, {T(0.9) * std::numeric_limits<T>::max(), 0, 0, 0}};  // |t| = 1.8 max
  REQUIRE(is_unit(huge));
  CHECK_FALSE(try_to_twist(huge).has_value());
  const auto doubled = T(2) * shift;
  CHECK_FALSE(try_to_twist(doubled).has_value());
  assertion_probe probe;
  CHECK(close_twist(to_twist(doubled), twist<T>{vec3<T>::zero(), t}, T(8) * epsilon<T>));
  CHECK(close_twist(to_twist(dual_quaternion<T>::zero()), twist<T>{vec3<T>::zero(), vec3<T>::zero()}, T(0)));
  CHECK(screw_axis(screw_parameters<T>{T(1), T(0), {vec3<T>::zero(), vec3<T>::zero()}}) == twist<T>{vec3<T>::zero(), vec3<T>::zero()});
  CHECK(probe.failures() == assertion_probe::expected(3));
}

// Values from pytransform3d 3.18.0 (numpy 2.4.6), printed by tests/acceptance/motion_parameters_reference.py:
//   q = [1, -1, 0.5]; s = [1, 2, 2]/3; h = 0.3; theta = 2.0
//   dq = pt.dual_quaternion_from_screw_parameters(q, s, h, theta)
//   Stheta = pt.exponential_coordinates_from_transform(pt.transform_from_dual_quaternion(dq))
//   S, th = pt.screw_axis_from_exponential_coordinates(Stheta); pt.screw_parameters_from_screw_axis(S)
//   dq2 = pt.dual_quaternion_from_screw_parameters([0, 1, 0], [0, 0, 1], 0.5, 3.5), and its Stheta
//   dq3 = pt.dual_quaternion_from_transform(pt.transform_from_exponential_coordinates([0.4, -1.1, 2.3, 0.7, -0.2, 1.5]))
// pytransform3d stores (pw, px, py, pz, qw, qx, qy, qz) with the dual part ½ t p: dualq's layout.
TEMPLATE_TEST_CASE("motion parameters match pytransform3d", "[motion_parameters]", float, double) {
  using T = TestType;
  // The printed values carry 17 digits; the float runs round them once, and the results
  // go through a few dozen roundings of values ≲ 3.
  const T tol = T(128) * epsilon<T>;
  const auto dq = dq_from<T>({0.5403023058681398, 0.28049032826929887, 0.5609806565385977, 0.5609806565385977,
                              -0.25244129544236893, -0.7874407542210825, -0.3126750312303203, 0.9495314459815245});
  const auto built = dual_quaternion<T>::screw(T(2), T(0.3) * T(2),
                                               line<T>::from_point_direction({1, -1, T(0.5)}, vec3<T>{1, 2, 2} / T(3)));
  CHECK(close(built, dq, tol));
  const twist<T> stheta{{T(0.6666666666666667), T(1.3333333333333335), T(1.3333333333333335)},
                        {T(-1.7999999999999998), T(-0.5999999999999994), T(2.3999999999999995)}};
  CHECK(close_twist(to_twist(dq), stheta, tol));
  CHECK(close(from_twist(stheta), dq, tol));
  const screw_parameters<T> sp = to_screw(dq);
  CHECK(close(sp.angle, T(2), tol));  // pytransform3d's theta
  CHECK(close_twist(screw_axis(sp), twist<T>{{T(0.33333333333333337), T(0.6666666666666667), T(0.6666666666666667)}, {T(-0.8999999999999999), T(-0.2999999999999997), T(1.1999999999999997)}}, tol));
  CHECK(close(*try_pitch(sp), T(0.3000000000000001), tol));
  CHECK(close(sp.axis_point(), vec3<T>{T(0.9999999999999998), T(-1), T(0.5000000000000001)}, tol));  // pytransform3d's q
  // Beyond π: pytransform3d reports θ = 3.5 − 2π about +z, i.e. ours 2π − 3.5 about −z.
  const auto dq2 = dq_from<T>({-0.17824605564949209, 0, 0, 0.9839859468739369,
                               -0.8609877035146948, 0.9839859468739369, 0, -0.15596529869330558});
  CHECK(close_twist(to_twist(dq2), twist<T>{{0, 0, T(-2.7831853071795867)}, {T(-2.7831853071795871), T(-1.9086210619059811e-16), T(1.75)}}, tol));
  CHECK(close(rotation_angle(dq2), T(3.5), tol));  // the representative's own angle (DQ Robotics agrees)
  const auto dq3 = dq_from<T>({0.27678572849062194, 0.1489413823874395, -0.4095888015654586, 0.8564129487277768,
                               -0.7353980755379823, 0.20514325477519707, 0.07816576091404083, 0.2393812386366715});
  CHECK(close(from_twist(twist<T>{{T(0.4), T(-1.1), T(2.3)}, {T(0.7), T(-0.2), T(1.5)}}), dq3, tol));
  // pure translation: pytransform3d's Stheta (0, 0, 0, 1, 2, −2), S (0, 0, 0, 1/3, 2/3, −2/3), theta 3, h = inf.
  const auto shift = dual_quaternion<T>::translation({1, 2, -2});
  CHECK(close_twist(to_twist(shift), twist<T>{{0, 0, 0}, {1, 2, -2}}, tol));
  const screw_parameters<T> st = to_screw(shift);
  CHECK(close(st.distance, T(3), tol));
  CHECK(close_twist(screw_axis(st), twist<T>{{0, 0, 0}, {T(1) / T(3), T(2) / T(3), T(-2) / T(3)}}, tol));
  // pr.axis_angle_from_quaternion([-0.4, 0.5, -0.3, sqrt(0.5)]): the axis and angle of canonical_sign(q).
  const quaternion<T> qn{T(-0.4), T(0.5), T(-0.3), std::sqrt(T(0.5))};
  CHECK(close(rotation_axis(canonical_sign(qn)), vec3<T>{T(-0.545544725589981), T(0.3273268353539886), T(-0.7715167498104596)}, tol));
  CHECK(close(rotation_angle(canonical_sign(qn)), T(2.318558961454817), tol));
  // dq_conj is combined_conjugate, dq_q_conj is quaternion_conjugate.
  CHECK(close(combined_conjugate(dq), dq_from<T>({0.5403023058681397, -0.2804903282692988, -0.5609806565385976, -0.5609806565385976, 0.2524412954423689, -0.7874407542210823, -0.31267503123032026, 0.9495314459815243}), tol));
  CHECK(close(quaternion_conjugate(dq), dq_from<T>({0.5403023058681397, -0.2804903282692988, -0.5609806565385976, -0.5609806565385976, -0.2524412954423689, 0.7874407542210823, 0.31267503123032026, -0.9495314459815243}), tol));
}

// Values from DQ Robotics (Python, 26.4.0a7), printed by tests/acceptance/motion_parameters_reference.py, on the dq of the
// pytransform3d case above, x = DQ(dq):
//   x.rotation_angle(), x.rotation_axis().vec3(), x.translation().vec3(), x.log().vec8(),
//   Ad(x, DQ([0, 0, .6, .8, 0, 1, -.8, .6])).vec8()  (a line: direction (0,.6,.8), moment (1,-.8,.6)),
//   Adsharp(x, DQ([0, 0, 0, 1, 2, 0, 0, 0])).vec8()  (the plane n = (0,0,1), n·p = d = 2),
//   sharp(x).vec8(); and DQ(dq2).rotation_angle() = 3.5, rotation_axis() = k.
TEMPLATE_TEST_CASE("motion parameters match DQ Robotics", "[motion_parameters]", float, double) {
  using T = TestType;
  const T tol = T(128) * epsilon<T>;  // as for pytransform3d
  const auto x = dq_from<T>({0.5403023058681398, 0.28049032826929887, 0.5609806565385977, 0.5609806565385977,
                             -0.25244129544236893, -0.7874407542210825, -0.3126750312303203, 0.9495314459815245});
  CHECK(close(rotation_angle(x), T(1.9999999999999998), tol));
  CHECK(close(rotation_axis(x), vec3<T>{T(0.3333333333333334), T(0.6666666666666669), T(0.6666666666666669)}, tol));
  const vec3<T> t{T(0.7068494097214608), T(-1.4707955499599834), T(2.0173708450992534)};
  CHECK(close(translation_part(x), t, tol));
  // DQ Robotics' log is ½(θ u + ε t), rotation and translation apart — not the screw log.
  const vec3<T> dqr_log_real{T(0.33333333333333337), T(0.6666666666666667), T(0.6666666666666667)};
  const vec3<T> dqr_log_dual{T(0.3534247048607304), T(-0.7353977749799917), T(1.0086854225496267)};
  CHECK(close(T(0.5) * rotation_angle(x) * rotation_axis(x), dqr_log_real, tol));
  CHECK(close(T(0.5) * translation_part(x), dqr_log_dual, tol));
  CHECK_FALSE(close(log(x).dual.vector(), dqr_log_dual, T(0.1)));
  // They agree when the screw axis passes through O (DQ Robotics: log of the screw by 1.2 rad
  // and 0.6 along z through O is 0.6 k + ε 0.3 k).
  const auto through_origin = dual_quaternion<T>::screw(T(1.2), T(0.6), line<T>{{0, 0, 1}, {0, 0, 0}});
  CHECK(close(log(through_origin), dual_quaternion<T>{{0, 0, 0, T(0.6)}, {0, 0, 0, T(0.3)}}, tol));
  CHECK(close(T(0.5) * translation_part(through_origin), vec3<T>{0, 0, T(0.3)}, tol));
  // Ad(x, l) = x l x* = transform on lines.
  const line<T> l{{0, T(0.6), T(0.8)}, {1, T(-0.8), T(0.6)}};
  CHECK(close(transform(x, l), line<T>{{T(5.6181867272475761e-01), T(3.8899061588086592e-01), T(7.3010004775675563e-01)}, {T(-1.3316256778348317e+00), T(1.5634016694221300e+00), T(1.9173206885793892e-01)}}, tol));
  // Adsharp(x, π) = x♯ π x* with DQ Robotics' plane n + ε d (n·p = d): transform on
  // dualq's plane (n; −d), and the offset negated back.
  const plane<T> moved = transform(x, plane<T>{{0, 0, 1}, T(-2)});
  CHECK(close(moved, plane<T>{{T(9.2089758156093071e-01), T(3.2629945174572506e-01), T(2.1325175747380984e-01)}, T(-2.6012240085521112)}, tol));
  // The raw adjoint actions on dual quaternions: Ad(x, y) = x y x*, Adsharp(x, y) = x♯ y x*.
  const dual_quaternion<T> l_dq{{0, 0, T(0.6), T(0.8)}, {0, 1, T(-0.8), T(0.6)}};
  CHECK(close(x * l_dq * quaternion_conjugate(x),
              dual_quaternion<T>{{0, T(5.6181867272475761e-01), T(3.8899061588086592e-01), T(7.3010004775675563e-01)},
                                 {0, T(-1.3316256778348317e+00), T(1.5634016694221300e+00), T(1.9173206885793892e-01)}},
              tol));
  const dual_quaternion<T> plane_dq{{0, 0, 0, 1}, {2, 0, 0, 0}};
  const dual_quaternion<T> adsharp{{0, T(9.2089758156093071e-01), T(3.2629945174572506e-01), T(2.1325175747380984e-01)},
                                   {T(2.6012240085521112), 0, 0, 0}};
  CHECK(close(dual_conjugate(x) * plane_dq * quaternion_conjugate(x), adsharp, tol));
  CHECK(close(dual_conjugate(x * dual_conjugate(plane_dq) * combined_conjugate(x)), adsharp, tol));
  // sharp = dual_conjugate.
  CHECK(close(dual_conjugate(x), dq_from<T>({0.5403023058681398, 0.28049032826929887, 0.5609806565385977, 0.5609806565385977, 0.25244129544236893, 0.7874407542210825, 0.3126750312303203, -0.9495314459815245}), tol));
  const auto x2 = dq_from<T>({-0.17824605564949209, 0, 0, 0.9839859468739369,
                              -0.8609877035146948, 0.9839859468739369, 0, -0.15596529869330558});
  CHECK(close(rotation_angle(x2), T(3.5), tol));
  CHECK(close(rotation_axis(x2), vec3<T>::unit_z(), tol));
}
