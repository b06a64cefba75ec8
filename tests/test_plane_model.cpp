// tests/test_plane_model.cpp — the plane model Cl(3,0,1) (Goldman Part II ch. 2).
//
// Independent references: dual-quaternion products written out here (q X q†, q L q*,
// −Π X* Π, Π L̄ Π̄, D), GLM 4x4 matrices (glm::translate, glm::rotate, inverse transpose
// for planes), direct coordinate geometry (Cramer's rule, projections), and the 4x4
// perspective matrices of Goldman §1.7 built from their printed formulas.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <dualq/clifford/io.hpp>
#include <dualq/clifford/plane_model.hpp>
#include <dualq/geometry.hpp>
#include <dualq/io.hpp>

#include "support/plane_model_support.hpp"

using namespace dualq;
using dualq::test::assertion_probe;
using dualq::test::close;
using dualq::test::close_mv;
using dualq::test::mv;
using dualq::test::random_cases;
using dualq::test::random_source;
using dualq::test::scaled;

namespace {


template <class T>
mv<T> random_mv(random_source<T>& rng, T range = T(1)) {
  mv<T> r;
  for (unsigned i = 0; i < 16; ++i) r[i] = rng.uniform(-range, range);
  return r;
}

// ---- dual-quaternion twins, written from Goldman Part I -------------------------------------
/// q X q† (points, vectors, planes; Goldman §1.4.1)
template <class T> dual_quaternion<T> dq_point_sandwich(const dual_quaternion<T>& q, const dual_quaternion<T>& x) { return q * x * combined_conjugate(q); }
/// q L q* (lines; Goldman §1.4.1)
template <class T> dual_quaternion<T> dq_line_sandwich(const dual_quaternion<T>& q, const dual_quaternion<T>& l) { return q * l * quaternion_conjugate(q); }
/// −Π X* Π (points, planes; Goldman §1.4.6)
template <class T> dual_quaternion<T> dq_reflect_point(const dual_quaternion<T>& pi, const dual_quaternion<T>& x) { return -(pi * quaternion_conjugate(x) * pi); }
/// Π L̄ Π̄ (lines; Goldman §1.4.6)
template <class T> dual_quaternion<T> dq_reflect_line(const dual_quaternion<T>& pi, const dual_quaternion<T>& l) { return pi * dual_conjugate(l) * dual_conjugate(pi); }
template <class T> dual_quaternion<T> dq_embed_point(const point<T>& p) { return {{p.mass, 0, 0, 0}, quaternion<T>::pure(p.weighted_position)}; }
template <class T> dual_quaternion<T> dq_embed_plane(const plane<T>& a) { return {quaternion<T>::pure(a.normal), {a.offset, 0, 0, 0}}; }
template <class T> dual_quaternion<T> dq_embed_line(const line<T>& l) { return {quaternion<T>::pure(l.direction), quaternion<T>::pure(l.moment)}; }

// ---- GLM --------------------------------------------------------------------------------
template <class T> using gmat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using gvec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using gvec4 = glm::vec<4, T, glm::defaultp>;
template <class T> gvec3<T> g(const vec3<T>& v) { return {v.x, v.y, v.z}; }
template <class T> vec3<T> apply_glm(const gmat4<T>& m, const vec3<T>& p) {
  const gvec4<T> r = m * gvec4<T>(p.x, p.y, p.z, T(1));
  return vec3<T>{r.x, r.y, r.z} / r.w;
}
/// The plane (N; d) under the point map m: (N'; d') = m^{−T} (N; d).
template <class T> plane<T> apply_glm(const gmat4<T>& m, const plane<T>& a) {
  const gvec4<T> r = glm::transpose(glm::inverse(m)) * gvec4<T>(a.normal.x, a.normal.y, a.normal.z, a.offset);
  return {{r.x, r.y, r.z}, r.w};
}
/// A random rotation-then-translation as (DQ, GLM matrix).
template <class T> std::pair<dual_quaternion<T>, gmat4<T>> random_motion(random_source<T>& rng) {
  const T angle = rng.angle();
  const vec3<T> axis = rng.unit_vector(), t = rng.vector(T(5));
  const dual_quaternion<T> q = dual_quaternion<T>::translation(t) * dual_quaternion<T>::rotation(angle, axis);
  const gmat4<T> m = glm::rotate(glm::translate(gmat4<T>(T(1)), g(t)), angle, g(axis));
  return {q, m};
}

/// Affine position of a mass-point (tests only use well-conditioned masses).
template <class T> vec3<T> position(const point<T>& p) { return p.weighted_position / p.mass; }

/// The solution x of the 3x3 system rows·x = rhs by Cramer's rule.
template <class T> vec3<T> cramer(const vec3<T>& r0, const vec3<T>& r1, const vec3<T>& r2, const vec3<T>& rhs) {
  const T det = dot(r0, cross(r1, r2));
  const vec3<T> c0{r0.x, r1.x, r2.x}, c1{r0.y, r1.y, r2.y}, c2{r0.z, r1.z, r2.z};
  return vec3<T>{dot(rhs, cross(c1, c2)), dot(c0, cross(rhs, c2)), dot(c0, cross(c1, rhs))} / det;
}

}  // namespace

// =========================================================================================
TEMPLATE_TEST_CASE("φ is an algebra isomorphism, conjugates ↔ reverse / e0 flip", "[plane_model][phi]", float, double) {
  using T = TestType;
  random_source<T> rng(11);
  const T tol = 64 * epsilon<T>;  // DQ product: 3 Hamilton products of values ≤ 1
  // the basis map of Goldman Part II §2.1
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{1, 0, 0, 0}, {}}) == mv<T>::scalar(1));
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{0, 1, 0, 0}, {}}) == mv<T>::blade(bl::e23, T(-1)));
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{0, 0, 1, 0}, {}}) == mv<T>::blade(bl::e13, T(1)));  // −e31
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{0, 0, 0, 1}, {}}) == mv<T>::blade(bl::e12, T(-1)));
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{}, {1, 0, 0, 0}}) == mv<T>::blade(bl::e0123, T(-1)));
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{}, {0, 1, 0, 0}}) == mv<T>::blade(bl::e01, T(-1)));
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{}, {0, 0, 1, 0}}) == mv<T>::blade(bl::e02, T(-1)));
  CHECK(pm::from_dual_quaternion(dual_quaternion<T>{{}, {0, 0, 0, 1}}) == mv<T>::blade(bl::e03, T(-1)));
  const mv<T> eps = pm::from_dual_quaternion(dual_quaternion<T>{{}, {1, 0, 0, 0}});
  CHECK(eps * eps == mv<T>::zero());
  for (int n = 0; n < random_cases; ++n) {
    const dual_quaternion<T> p = rng.any_dual_quaternion(), q = rng.any_dual_quaternion();
    const mv<T> fp = pm::from_dual_quaternion(p), fq = pm::from_dual_quaternion(q);
    CHECK(close_mv(pm::from_dual_quaternion(p * q), fp * fq, tol));
    CHECK(close_mv(pm::from_dual_quaternion(p + q), fp + fq, T(0)));
    CHECK(pm::to_dual_quaternion(fp) == p);
    CHECK(pm::from_dual_quaternion(quaternion_conjugate(p)) == clifford::reverse(fp));
    CHECK(pm::from_dual_quaternion(dual_conjugate(p)) == pm::flip_e0(fp));
    CHECK(pm::from_dual_quaternion(combined_conjugate(p)) == clifford::reverse(pm::flip_e0(fp)));
    CHECK(clifford::odd_part(fp) == mv<T>::zero());
    // the typed motor layout agrees with the generic one
    CHECK(pm::motor_value<T>::from_dual_quaternion(p).to_multivector() == fp);
    CHECK(pm::motor_value<T>::from_multivector(fp).to_dual_quaternion() == p);
    CHECK(pm::line_to_dual_quaternion(pm::line_from_dual_quaternion(p)) == p);
    CHECK(close(pm::odd_to_dual_quaternion(pm::odd_from_dual_quaternion(p)), p, tol));
  }
}

TEMPLATE_TEST_CASE("ψ and λ give the standard elements and are equivariant", "[plane_model][elements]", float, double) {
  using T = TestType;
  random_source<T> rng(12);
  for (int n = 0; n < random_cases; ++n) {
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(0.5), T(2)));
    const plane<T> a = rng.any_plane();
    const line<T> l = rng.any_line();
    const vec3<T> v = rng.vector(T(5));
    const T tol = scaled(16 * epsilon<T>, T(10));  // one signed product per coefficient, values ≤ 10
    // the standard PGA forms of Goldman Part II §2.2–2.3
    CHECK(close_mv(pm::odd_from_dual_quaternion(dq_embed_point(x)), pm::embed(x), tol));
    CHECK(close_mv(pm::odd_from_dual_quaternion(dq_embed_plane(a)), pm::plane(a.normal, a.offset), tol));
    CHECK(close_mv(pm::odd_from_dual_quaternion(dq_embed_point(point<T>::at_infinity(v))), pm::vector(v), tol));
    CHECK(pm::line_from_dual_quaternion(dq_embed_line(l)) == pm::line(l.direction, l.moment));
    CHECK(pm::embed(point<T>::at(v)) == pm::point(v));
    CHECK(pm::extract_point(pm::embed(x)) == x);
    CHECK(pm::extract_plane(pm::embed(a)) == a);
    CHECK(pm::extract_line(pm::embed(l)) == l);
    CHECK(pm::extract_vector(pm::embed(v)) == v);
    CHECK(pm::embed(v)[bl::e123] == T(0));
    // the point as the meet of three planes (e1 − p1e0)∧(e2 − p2e0)∧(e3 − p3e0)
    const vec3<T> p = rng.vector(T(5));
    const mv<T> three = pm::plane(vec3<T>::unit_x(), -p.x) ^ pm::plane(vec3<T>::unit_y(), -p.y) ^ pm::plane(vec3<T>::unit_z(), -p.z);
    CHECK(close_mv(three, pm::point(p), tol));
    // equivariance for arbitrary (not unit) q on odd elements, and unit q on lines
    const dual_quaternion<T> q = rng.any_dual_quaternion(), u = rng.rigid_motion();
    const mv<T> fq = pm::from_dual_quaternion(q), fu = pm::from_dual_quaternion(u);
    const T tol3 = scaled(256 * epsilon<T>, T(10));  // triple products of 16 terms, values ≤ 10
    CHECK(close_mv(fq * pm::embed(x) * clifford::reverse(fq), pm::odd_from_dual_quaternion(dq_point_sandwich(q, dq_embed_point(x))), tol3));
    CHECK(close_mv(fq * pm::embed(a) * clifford::reverse(fq), pm::odd_from_dual_quaternion(dq_point_sandwich(q, dq_embed_plane(a))), tol3));
    CHECK(close_mv(fu * pm::embed(l) * clifford::reverse(fu), pm::line_from_dual_quaternion(dq_line_sandwich(u, dq_embed_line(l))), scaled(tol3, T(5))));
  }
}

TEMPLATE_TEST_CASE("meets and joins agree with coordinate geometry", "[plane_model][meet][join]", float, double) {
  using T = TestType;
  random_source<T> rng(13);
  int checked = 0;
  for (int n = 0; n < random_cases; ++n) {
    const plane<T> a = rng.any_plane(), b = rng.any_plane(), c = rng.any_plane();
    const vec3<T> dir = cross(a.normal, b.normal);
    const T det = dot(a.normal, cross(b.normal, c.normal));
    if (length(dir) < T(0.3) || std::fabs(det) < T(0.3)) continue;  // well-conditioned intersections only
    ++checked;
    const T tol = scaled(64 * epsilon<T>, T(10));        // a few products of values ≤ 5
    const T geo_tol = scaled(4096 * epsilon<T>, T(10));  // Cramer's rule on det ≥ 0.3 amplifies ≤ ~30×
    // a ∧ b: the line (N1×N2, d1N2 − d2N1) through the common point x0 (Cramer)
    const line<T> ab = pm::extract_line(pm::embed(a) ^ pm::embed(b));
    const vec3<T> x0 = cramer(a.normal, b.normal, dir, vec3<T>{-a.offset, -b.offset, T(0)});
    CHECK(close(ab, line<T>::from_point_direction(x0, dir), geo_tol));
    CHECK(close(ab, intersect(a, b), tol));
    // a ∧ b ∧ c: the common point of three planes
    const point<T> abc = pm::extract_point(pm::embed(a) ^ pm::embed(b) ^ pm::embed(c));
    CHECK(close(abc.mass, det, tol));
    CHECK(close(position(abc), cramer(a.normal, b.normal, c.normal, vec3<T>{-a.offset, -b.offset, -c.offset}), geo_tol));
    CHECK(close(abc, intersect(a, b, c), tol));
    // line ∧ plane: the point x0 + s v of L on c
    const line<T> l = rng.any_line();
    const T nv = dot(c.normal, l.direction);
    if (std::fabs(nv) > T(0.3)) {
      const vec3<T> on_l = cross(l.direction, l.moment) / length_squared(l.direction);
      const vec3<T> hit = on_l - ((dot(c.normal, on_l) + c.offset) / nv) * l.direction;
      const point<T> lc = pm::extract_point(pm::embed(l) ^ pm::embed(c));
      CHECK(close(position(lc), hit, geo_tol));
      CHECK(close(pm::extract_point(pm::embed(c) ^ pm::embed(l)), lc, tol));  // L ∧ a = a ∧ L
      CHECK(close(lc, intersect(l, c), tol));
    }
    // P ∨ Q: the line p → q; equals P & Q; typed join
    const point<T> p = rng.any_point(), q = rng.any_point();
    const mv<T> pq = pm::join(pm::embed(p), pm::embed(q));
    CHECK(close(pm::extract_line(pq), line<T>::through(position(p), position(q)), tol));
    CHECK(close_mv(pq, pm::embed(p) & pm::embed(q), T(0)));
    CHECK(close(pm::extract_line(pq), join(p, q), tol));
    const point<T> heavy_p = point<T>::with_mass(position(p), T(2)), heavy_q = point<T>::with_mass(position(q), T(-0.5));
    CHECK(close(pm::extract_line(pm::join(pm::embed(heavy_p), pm::embed(heavy_q))), join(heavy_p, heavy_q), scaled(tol, T(4))));
    // P ∨ L: the plane through P and L contains P and two points of L
    const mv<T> plane_pl = pm::join(pm::embed(p), pm::embed(l));
    const vec3<T> l0 = cross(l.direction, l.moment) / length_squared(l.direction);
    CHECK(std::fabs(pm::incidence(plane_pl, pm::embed(p))) <= scaled(tol, T(100)));
    CHECK(std::fabs(pm::incidence(plane_pl, pm::point(l0))) <= scaled(tol, T(100)));
    CHECK(std::fabs(pm::incidence(plane_pl, pm::point(l0 + l.direction))) <= scaled(tol, T(100)));
    // ... and is oriented by the right-hand rule (direct geometry, Goldman §1.3.2): L runs
    // from a = l0 to b = l0 + v (v = b − a, m = a × b), and the plane is a → b → x with
    // N = (b − a) × (x − a), d = −N·a. So is L ∨ P, the regressive P & L and dualq::join; the
    // duality formula D(D(P) ∧ D(L)) has the opposite sign.
    const vec3<T> x1 = position(p);
    const vec3<T> n_abx = cross(l.direction, x1 - l0);
    const plane<T> abx{n_abx, -dot(n_abx, l0)};
    const T orient_tol = scaled(256 * epsilon<T>, T(10));  // cross products of values ≤ ~10
    CHECK(close(pm::extract_plane(pm::join(pm::point(x1), pm::embed(l))), abx, orient_tol));
    CHECK(close(pm::extract_plane(pm::join(pm::embed(l), pm::point(x1))), abx, orient_tol));
    CHECK(close(join(point<T>::at(x1), l), abx, orient_tol));
    CHECK(close(pm::extract_plane(-pm::dual_of(pm::dual_of(pm::point(x1)) ^ pm::dual_of(pm::embed(l)))), abx, orient_tol));
  }
  CHECK(checked > random_cases / 4);
}

TEMPLATE_TEST_CASE("incidence and distances of Goldman Part II §2.3", "[plane_model][incidence]", float, double) {
  using T = TestType;
  random_source<T> rng(14);
  for (int n = 0; n < random_cases; ++n) {
    const plane<T> a = rng.any_plane();
    const vec3<T> p = rng.vector(T(5)), q = rng.vector(T(5));
    const T tol = scaled(64 * epsilon<T>, T(10));  // dot products of values ≤ 5
    // a ∧ P = (N·p + d) e0123; P ∧ a = −(a ∧ P)
    const mv<T> ap = pm::embed(a) ^ pm::point(p);
    CHECK(close_mv(ap, mv<T>::blade(bl::e0123, dot(a.normal, p) + a.offset), tol));
    CHECK(close_mv(pm::point(p) ^ pm::embed(a), -ap, tol));
    CHECK(close(pm::distance(pm::point(p), pm::embed(a)), dot(a.normal, p) + a.offset, tol));
    CHECK(close(pm::distance(pm::embed(point<T>::with_mass(p, T(3))), pm::embed(a)), dot(a.normal, p) + a.offset, tol));
    CHECK(close(pm::distance(T(2) * pm::embed(a), pm::point(p)), dot(a.normal, p) + a.offset, tol));
    // a point projected onto the plane lies on it; offsets do not
    const vec3<T> foot = p - (dot(a.normal, p) + a.offset) * a.normal;
    CHECK(pm::on(pm::point(foot), pm::embed(a), tol));
    CHECK(!pm::on(pm::point(foot + T(0.01) * a.normal), pm::embed(a), tol));
    // a line through two points of the plane lies in it
    const vec3<T> along = normalize(cross(a.normal, rng.unit_vector()));
    const mv<T> in_plane = pm::join(pm::point(foot), pm::point(foot + along));
    CHECK(pm::on(in_plane, pm::embed(a), scaled(tol, T(10))));
    CHECK(!pm::on(pm::join(pm::point(foot), pm::point(foot + a.normal)), pm::embed(a), scaled(tol, T(10))));
    // point on line
    const mv<T> lpq = pm::join(pm::point(p), pm::point(q));
    const T s = rng.uniform(T(-1), T(2));
    CHECK(pm::on(pm::point(p + s * (q - p)), lpq, scaled(tol, T(100))));
    if (length(q - p) > T(0.5))
      CHECK(!pm::on(pm::point(p + s * (q - p) + T(0.1) * normalize(cross(q - p, rng.unit_vector()))), lpq, scaled(tol, T(100))));
    // two lines: L1 ∧ L2 = (v1·m2 + v2·m1) e0123; intersecting lines are coplanar
    const line<T> l1 = rng.any_line(), l2 = rng.any_line();
    const mv<T> w = pm::embed(l1) ^ pm::embed(l2);
    CHECK(close_mv(w, mv<T>::blade(bl::e0123, dot(l1.direction, l2.moment) + dot(l2.direction, l1.moment)), tol));
    CHECK(close(pm::reciprocal_product(pm::embed(l1), pm::embed(l2)), dot(l1.direction, l2.moment) + dot(l2.direction, l1.moment), tol));
    const vec3<T> through_both = p;
    const mv<T> m1 = pm::embed(line<T>::from_point_direction(through_both, rng.unit_vector()));
    const mv<T> m2 = pm::embed(line<T>::from_point_direction(through_both, rng.unit_vector()));
    CHECK(pm::lines_coplanar(m1, m2, tol));
    CHECK(pm::is_line(m1, tol));
    CHECK(!pm::is_line(pm::line(vec3<T>::unit_x(), vec3<T>::unit_x()), tol));  // v·m = 1
    // distances
    CHECK(close(pm::distance(pm::point(p), pm::point(q)), length(q - p), tol));
    CHECK(close(pm::distance(pm::embed(point<T>::with_mass(p, T(-2))), pm::point(q)), length(q - p), tol));
    const line<T> l = rng.any_line();
    const vec3<T> l0 = cross(l.direction, l.moment);  // unit direction: closest point to O
    CHECK(close(pm::distance(pm::point(p), pm::embed(l)), length(cross(p - l0, l.direction)), tol));
    CHECK(close(pm::distance(pm::point(p), T(3) * pm::embed(l)), length(cross(p - l0, l.direction)), tol));
    const plane<T> b = rng.any_plane();
    CHECK(close(pm::plane_dot(pm::embed(a), pm::embed(b)), dot(a.normal, b.normal), tol));
  }
}

TEMPLATE_TEST_CASE("motions: translators, rotors, motors agree with dual quaternions and GLM", "[plane_model][motion]", float, double) {
  using T = TestType;
  random_source<T> rng(15);
  // rotations of values ≤ 10 and sandwiches of 16-term products: a few hundred roundings
  const T tol = scaled(512 * epsilon<T>, T(10));
  for (int n = 0; n < random_cases; ++n) {
    const auto [q, m] = random_motion(rng);
    const mv<T> r = pm::from_dual_quaternion(q);
    const point<T> x = rng.any_point();
    const plane<T> a = rng.any_plane();
    const line<T> l = rng.any_line();
    // points
    const point<T> moved = pm::extract_point(clifford::sandwich(r, pm::embed(x)));
    CHECK(close(moved, extract_point(dq_point_sandwich(q, dq_embed_point(x))), tol));
    CHECK(close(position(moved), apply_glm(m, position(x)), tol));
    // planes
    const plane<T> moved_plane = pm::extract_plane(clifford::sandwich(r, pm::embed(a)));
    CHECK(close(moved_plane, extract_plane(dq_point_sandwich(q, dq_embed_plane(a))), tol));
    CHECK(close(moved_plane, apply_glm(m, a), tol));
    // lines: the image of two points of L (unit direction, so the image has unit direction)
    const line<T> moved_line = pm::extract_line(clifford::sandwich(r, pm::embed(l)));
    CHECK(close(moved_line, extract_line(dq_line_sandwich(q, dq_embed_line(l))), tol));
    const vec3<T> l0 = cross(l.direction, l.moment);
    CHECK(close(moved_line, line<T>::through(apply_glm(m, l0), apply_glm(m, l0 + l.direction)), tol));
    // vectors: rotation only
    const vec3<T> v = rng.vector();
    const gvec4<T> gv = m * gvec4<T>(v.x, v.y, v.z, T(0));
    CHECK(close(pm::extract_vector(clifford::sandwich(r, pm::vector(v))), vec3<T>{gv.x, gv.y, gv.z}, tol));
    CHECK(clifford::sandwich(r, pm::vector(v))[bl::e123] == T(0));

    // translator, rotor about O, rotor about a line, motor — each against GLM
    const vec3<T> t = rng.vector(T(5)), axis = rng.unit_vector(), through = rng.vector(T(3));
    const T angle = rng.angle(), distance = rng.uniform(T(-3), T(3));
    const gmat4<T> id(T(1));
    CHECK(close(pm::extract_point(clifford::sandwich(pm::translator(t), pm::embed(x))), point<T>::at(position(x) + t), tol));
    CHECK(close_mv(pm::translator(t), mv<T>::scalar(1) - T(0.5) * (mv<T>::blade(bl::e01, t.x) + mv<T>::blade(bl::e02, t.y) + mv<T>::blade(bl::e03, t.z)), T(0)));
    CHECK(close(position(pm::extract_point(clifford::sandwich(pm::rotor(angle, axis), pm::embed(x)))), apply_glm(glm::rotate(id, angle, g(axis)), position(x)), tol));
    const gmat4<T> about_line = glm::translate(glm::rotate(glm::translate(id, g(through)), angle, g(axis)), -g(through));
    const line<T> axis_line = line<T>::from_point_direction(through, T(2) * axis);  // non-unit direction on purpose
    CHECK(close(position(pm::extract_point(clifford::sandwich(pm::rotor(angle, axis_line), pm::embed(x)))), apply_glm(about_line, position(x)), tol));
    const gmat4<T> screw = glm::translate(id, g(distance * axis)) * about_line;
    const mv<T> s = pm::motor(angle, distance, axis_line);
    CHECK(close(position(pm::extract_point(clifford::sandwich(s, pm::embed(x)))), apply_glm(screw, position(x)), tol));
    CHECK(close(pm::extract_plane(clifford::sandwich(s, pm::embed(a))), apply_glm(screw, a), tol));
    CHECK(close_mv(s, pm::from_dual_quaternion(dual_quaternion<T>::screw(angle, distance, axis_line)), T(0)));
    // the rotor about a line is φ of the DQ rotation about that line (Goldman §1.4.2)
    CHECK(close_mv(pm::rotor(angle, axis_line), pm::from_dual_quaternion(dual_quaternion<T>::rotation(angle, axis_line)), tol));
    // the rotor formula cos(θ/2) − sin(θ/2)(u1e23 + u2e31 + u3e12)
    CHECK(close_mv(pm::rotor(angle, axis), pm::from_dual_quaternion(dual_quaternion<T>::rotation(angle, axis)), 4 * epsilon<T>));
    // composition: b * a applies a first
    const auto [q2, m2] = random_motion(rng);
    const mv<T> r2 = pm::from_dual_quaternion(q2);
    CHECK(close(position(pm::extract_point(clifford::sandwich(r2 * r, pm::embed(x)))), apply_glm(m2 * m, position(x)), scaled(tol, T(3))));
    CHECK(close_mv(clifford::sandwich(r2 * r, pm::embed(l)), clifford::sandwich(r2, clifford::sandwich(r, pm::embed(l))), scaled(tol, T(3))));
  }
}

TEMPLATE_TEST_CASE("reflections: sign table of Goldman Part II §3 against −ΠX*Π, ΠL̄Π̄ and the 4x4 matrix", "[plane_model][reflection]", float, double) {
  using T = TestType;
  random_source<T> rng(16);
  const T tol = scaled(256 * epsilon<T>, T(10));  // triple products, values ≤ 10
  for (int n = 0; n < random_cases; ++n) {
    const plane<T> mirror = rng.any_plane(), other = rng.any_plane();
    const dual_quaternion<T> pi = dq_embed_plane(mirror), pi2 = dq_embed_plane(other);
    const mv<T> a = pm::reflector(mirror), b = pm::reflector(other);
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(0.5), T(2)));
    const plane<T> c = rng.any_plane();
    const line<T> l = rng.any_line();
    // vs the dual-quaternion formulas
    CHECK(close(pm::extract_point(pm::reflect(a, pm::embed(x))), extract_point(dq_reflect_point(pi, dq_embed_point(x))), tol));
    CHECK(close(pm::extract_plane(pm::reflect(a, pm::embed(c))), extract_plane(dq_reflect_point(pi, dq_embed_plane(c))), tol));
    CHECK(close(pm::extract_line(pm::reflect(a, pm::embed(l))), extract_line(dq_reflect_line(pi, dq_embed_line(l))), tol));
    // vs the 4x4 matrix [[I − 2NNᵀ, −2dN], [0, 1]] on (p; 1)
    const vec3<T> N = mirror.normal, p = position(x);
    const vec3<T> mirrored = p - (T(2) * (dot(N, p) + mirror.offset)) * N;
    CHECK(close(position(pm::extract_point(pm::reflect(a, pm::embed(x)))), mirrored, tol));
    CHECK(close(pm::extract_point(pm::reflect(a, pm::embed(x))).mass, x.mass, tol));  // mass kept
    // a non-unit plane is normalized first
    CHECK(close_mv(pm::reflect(T(3) * pm::embed(mirror), pm::embed(x)), pm::reflect(a, pm::embed(x)), tol));
    // reflections are involutions
    CHECK(close_mv(pm::reflect(a, pm::reflect(a, pm::embed(l))), pm::embed(l), scaled(tol, T(2))));
    // composition: reflect in a, then in b is the rotor b a, ±φ(Π_b Π_a*)
    const mv<T> ba = b * a;
    const mv<T> twin = pm::from_dual_quaternion(pi2 * quaternion_conjugate(pi));
    CHECK((close_mv(ba, twin, tol) || close_mv(ba, -twin, tol)));
    CHECK(close_mv(clifford::sandwich(ba, pm::embed(x)), pm::reflect(b, pm::reflect(a, pm::embed(x))), scaled(tol, T(2))));
    CHECK(close_mv(clifford::sandwich(ba, pm::embed(c)), pm::reflect(b, pm::reflect(a, pm::embed(c))), scaled(tol, T(2))));
    CHECK(close_mv(clifford::sandwich(ba, pm::embed(l)), pm::reflect(b, pm::reflect(a, pm::embed(l))), scaled(tol, T(2))));
    // orthogonal projection (P + aPa)/2 = the foot of the perpendicular, mass kept
    const point<T> proj = pm::extract_point(pm::orthogonal_projection(pm::embed(mirror), pm::embed(x)));
    CHECK(close(position(proj), p - (dot(N, p) + mirror.offset) * N, tol));
    CHECK(close(proj.mass, x.mass, tol));
  }
}

TEMPLATE_TEST_CASE("duality D agrees with the DQ duality D(q0 + εq1) = q1 + εq0", "[plane_model][dual]", float, double) {
  using T = TestType;
  random_source<T> rng(17);
  const T tol = scaled(16 * epsilon<T>, T(10));  // ψ is one signed product per coefficient
  for (int n = 0; n < random_cases; ++n) {
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
    const plane<T> a = rng.any_plane();
    const line<T> l = rng.any_line();
    const dual_quaternion<T> q = rng.any_dual_quaternion();
    // ψ∘D∘ψ⁻¹ on odd elements: points ↔ planes
    CHECK(close_mv(pm::dual_of(pm::embed(x)), pm::odd_from_dual_quaternion(dual_of(dq_embed_point(x))), tol));
    CHECK(close_mv(pm::dual_of(pm::embed(a)), pm::odd_from_dual_quaternion(dual_of(dq_embed_plane(a))), tol));
    CHECK(pm::extract_plane(pm::dual_of(pm::embed(x))) == plane<T>{x.weighted_position, x.mass});  // p·x + m = 0
    // λ∘D∘λ⁻¹ on lines: (v, m) ↔ (m, v)
    CHECK(pm::dual_of(pm::embed(l)) == pm::line_from_dual_quaternion(dual_of(dq_embed_line(l))));
    CHECK(pm::extract_line(pm::dual_of(pm::embed(l))) == line<T>{l.moment, l.direction});
    // φ∘D∘φ⁻¹ on even elements
    CHECK(pm::dual_of(pm::from_dual_quaternion(q)) == pm::from_dual_quaternion(dual_of(q)));
  }
}

TEMPLATE_TEST_CASE("perspective and pseudo-perspective equal the matrices of Goldman §1.7 and the DQ construction", "[plane_model][perspective]", float, double) {
  using T = TestType;
  random_source<T> rng(18);
  int checked = 0;
  for (int n = 0; n < random_cases; ++n) {
    const vec3<T> eye = rng.vector(T(4)), through = rng.vector(T(4)), normal = rng.unit_vector();
    const T h = dot(eye - through, normal);
    if (std::fabs(h) < T(0.5)) continue;  // keep 1/h moderate
    const vec3<T> p = rng.vector(T(4));
    const T b = dot(p - through, normal);
    if (std::fabs(h - b) < T(0.5)) continue;  // away from the vanishing plane
    ++checked;
    const vec3<T> foot = eye - h * normal;
    // M_persp = [[h I − E Nᵀ, (N·Q) E], [−Nᵀ, N·E]],  M_pseudo: E → F in the upper blocks
    auto matrix_apply = [&](const vec3<T>& upper, const vec3<T>& x) {
      const vec3<T> top = h * x - dot(normal, x) * upper + dot(normal, through) * upper;
      const T w = -dot(normal, x) + dot(normal, eye);
      return point<T>{top / h, w / h};  // the DQ / plane-model construction yields M/h
    };
    // values ≤ ~10 through five sandwiches and two dualities, divided by |h| ≥ 0.5
    const T tol = scaled(8192 * epsilon<T>, T(10));
    const point<T> pseudo = pm::extract_point(pm::pseudo_perspective(eye, through, normal, pm::point(p)));
    CHECK(close(pseudo, matrix_apply(foot, p), tol));
    const point<T> persp = pm::extract_point(pm::perspective(eye, through, normal, pm::point(p)));
    CHECK(close(persp, matrix_apply(eye, p), tol));
    // closed forms: Persp = (hP − bE)/(h − b) on the plane S and on the ray E P
    CHECK(close(position(persp), (h * p - b * eye) / (h - b), tol));
    CHECK(close(dot(position(persp) - through, normal), T(0), tol));
    // a non-unit normal gives the same map
    CHECK(close_mv(pm::perspective(eye, through, T(3) * normal, pm::point(p)), pm::perspective(eye, through, normal, pm::point(p)), tol));
    // the DQ twin: T_F ∘ (D ∘ T_{N/h} ∘ D) ∘ T_{−F} with q X q†, then (Y − S Y* S)/2
    const dual_quaternion<T> tf = dual_quaternion<T>::translation(foot), tmf = dual_quaternion<T>::translation(-foot),
                             th = dual_quaternion<T>::translation(normal / h);
    const dual_quaternion<T> y = dq_point_sandwich(tf, dual_of(dq_point_sandwich(th, dual_of(dq_point_sandwich(tmf, dq_embed_point(point<T>::at(p)))))));
    CHECK(close(pseudo, extract_point(y), tol));
    const dual_quaternion<T> sq = dq_embed_plane(plane<T>::from_point_normal(through, normal));
    CHECK(close(persp, extract_point(T(0.5) * (y - sq * quaternion_conjugate(y) * sq)), tol));
  }
  CHECK(checked > random_cases / 4);
}

TEMPLATE_TEST_CASE("perspective degenerate cases (Goldman Appendix A)", "[plane_model][perspective][degenerate]", float, double) {
  using T = TestType;
  const vec3<T> eye{0, 0, 2}, through{0, 0, 0}, normal{0, 0, 1};
  // eye on the plane: h = 0
  CHECK(!pm::try_perspective(vec3<T>{1, 2, 0}, through, normal, pm::point(vec3<T>{1, 1, 1})).has_value());
  CHECK(!pm::try_pseudo_perspective(vec3<T>{1, 2, 0}, through, normal, pm::point(vec3<T>{1, 1, 1})).has_value());
  CHECK(!pm::try_perspective(eye, through, vec3<T>::zero(), pm::point(vec3<T>{1, 1, 1})).has_value());
  CHECK(pm::try_perspective(eye, through, normal, pm::point(vec3<T>{1, 1, 1})).has_value());
  {
    assertion_probe probe;
    const mv<T> x = pm::point(vec3<T>{1, 1, 1});
    CHECK(pm::perspective(vec3<T>{1, 2, 0}, through, normal, x) == x);  // fallback: unchanged
    CHECK(pm::pseudo_perspective(vec3<T>{1, 2, 0}, through, normal, x) == x);
    CHECK(probe.failures() == assertion_probe::expected(2));
  }
  // a point on the plane through E parallel to S: mass 0, a vanishing direction
  const point<T> vanishing = pm::extract_point(pm::perspective(eye, through, normal, pm::point(vec3<T>{1, -1, 2})));
  CHECK(vanishing.mass == T(0));
  CHECK(length(vanishing.weighted_position) > T(0.1));
  // P = E: the zero element
  const mv<T> at_eye = pm::perspective(eye, through, normal, pm::point(eye));
  CHECK(close_mv(at_eye, mv<T>::zero(), 16 * epsilon<T>));  // exact up to a few roundings of 2
}

TEMPLATE_TEST_CASE("typed fast paths equal the generic engine", "[plane_model][fast]", float, double) {
  using T = TestType;
  random_source<T> rng(19);
  for (int n = 0; n < random_cases; ++n) {
    // unit motors and arbitrary even elements (the closed forms hold for both)
    const dual_quaternion<T> qa = n % 2 ? rng.rigid_motion() : rng.any_dual_quaternion(T(2));
    const dual_quaternion<T> qb = rng.rigid_motion();
    const pm::motor_value<T> ma = pm::motor_value<T>::from_dual_quaternion(qa), mb = pm::motor_value<T>::from_dual_quaternion(qb);
    const mv<T> ga = ma.to_multivector(), gb = mb.to_multivector();
    // values ≤ ~10 (motors ≤ 5, points ≤ 5): sandwiches accumulate a few hundred roundings
    const T tol = scaled(1024 * epsilon<T>, T(50));
    CHECK(close_mv((ma * mb).to_multivector(), ga * gb, tol));
    CHECK(close((ma * mb).to_dual_quaternion(), qa * qb, tol));
    CHECK(pm::reverse(ma).to_multivector() == clifford::reverse(ga));
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
    const plane<T> a{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    const line<T> l = rng.any_line();
    const vec3<T> v = rng.vector(T(5));
    CHECK(close(pm::transform(ma, x), pm::extract_point(clifford::sandwich(ga, pm::embed(x))), tol));
    CHECK(close(pm::transform(ma, a), pm::extract_plane(clifford::sandwich(ga, pm::embed(a))), tol));
    // lines need a unit motor (as dualq::transform of lines): mb
    CHECK(close(pm::transform(mb, l), pm::extract_line(clifford::sandwich(gb, pm::embed(l))), tol));
    CHECK(close(pm::transform(ma, v), pm::extract_vector(clifford::sandwich(ga, pm::vector(v))), tol));
    // the sandwich of an odd element stays pure grade 3 / grade 1, of a line pure grade 2
    CHECK(close_mv(clifford::sandwich(ga, pm::embed(x)), pm::embed(pm::transform(ma, x)), tol));
    CHECK(close_mv(clifford::sandwich(ga, pm::embed(a)), pm::embed(pm::transform(ma, a)), tol));
    CHECK(close_mv(clifford::sandwich(gb, pm::embed(l)), pm::embed(pm::transform(mb, l)), tol));
    // the multivector closed form: every grade at once, equal to the sandwich for a unit motor
    const mv<T> mixed = pm::embed(x) + pm::embed(a) + pm::embed(l) + mv<T>::scalar(T(2)) + mv<T>::blade(bl::e0123, T(-3));
    CHECK(close_mv(pm::transform(gb, mixed), clifford::sandwich(gb, mixed), tol));
    CHECK(close_mv(pm::transform(ga, pm::embed(x) + pm::embed(a)), clifford::sandwich(ga, pm::embed(x) + pm::embed(a)), tol));
    // typed meets and joins
    const plane<T> b{rng.vector(T(2)), rng.uniform(T(-5), T(5))}, c{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    const point<T> y = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
    const T mtol = scaled(64 * epsilon<T>, T(50));  // a few products of values ≤ 5
    CHECK(close(intersect(a, b), pm::extract_line(pm::embed(a) ^ pm::embed(b)), mtol));
    CHECK(close(intersect(a, b, c), pm::extract_point(pm::embed(a) ^ pm::embed(b) ^ pm::embed(c)), mtol));
    CHECK(close(intersect(l, a), pm::extract_point(pm::embed(l) ^ pm::embed(a)), mtol));
    CHECK(close(join(x, y), pm::extract_line(pm::embed(x) & pm::embed(y)), mtol));
    // typed motors built from the generic builders
    CHECK(pm::motor_value<T>::from_multivector(pm::translator(v)).to_multivector() == pm::translator(v));
  }
  // the fast path is constexpr
  constexpr pm::motor_value<double> id = pm::motor_value<double>::identity();
  constexpr point<double> o = pm::transform(id, point<double>::at({1, 2, 3}));
  static_assert(o.weighted_position.y == 2.0 && o.mass == 1.0, "identity motor fixes points");
}

TEMPLATE_TEST_CASE("degenerate elements and checked twins (Goldman Appendix A)", "[plane_model][degenerate]", float, double) {
  using T = TestType;
  const mv<T> at_infinity = pm::embed(plane<T>::at_infinity());  // e0
  const mv<T> origin = pm::point(vec3<T>::zero()), somewhere = pm::point(vec3<T>{1, 2, 3});
  const mv<T> direction = pm::vector(vec3<T>{1, 0, 0});
  const mv<T> z_axis = pm::line(vec3<T>::unit_z(), vec3<T>::zero());
  const mv<T> line_at_infinity = pm::line(vec3<T>::zero(), vec3<T>::unit_x());
  // try_ twins are empty exactly on the degenerate inputs
  CHECK(!pm::try_reflector(at_infinity).has_value());
  CHECK(pm::try_reflector(pm::embed(plane<T>{{0, 0, 2}, 1})).has_value());
  CHECK(!pm::try_distance(at_infinity, somewhere).has_value());
  CHECK(!pm::try_distance(pm::embed(plane<T>{{0, 0, 1}, 1}), direction).has_value());
  CHECK(pm::try_distance(pm::embed(plane<T>{{0, 0, 1}, 1}), somewhere).has_value());
  CHECK(!pm::try_distance(origin, direction).has_value());
  CHECK(!pm::try_distance(direction, origin).has_value());
  CHECK(pm::try_distance(origin, somewhere).has_value());
  CHECK(!pm::try_distance(direction, z_axis).has_value());
  CHECK(!pm::try_distance(somewhere, line_at_infinity).has_value());
  CHECK(*pm::try_distance(somewhere, z_axis) == Approx(std::sqrt(T(5))));
  {
    assertion_probe probe;
    CHECK(pm::reflector(at_infinity) == at_infinity);                       // fallback: unchanged
    CHECK(pm::reflect(at_infinity, somewhere) == somewhere);                // fallback: unchanged
    CHECK(pm::orthogonal_projection(at_infinity, somewhere) == somewhere);  // fallback: unchanged
    CHECK(pm::distance(at_infinity, somewhere) == T(0));
    CHECK(pm::distance(origin, direction) == T(0));
    CHECK(pm::distance(somewhere, line_at_infinity) == T(0));
    CHECK(pm::rotor(T(1), vec3<T>::zero()) == mv<T>::scalar(1));
    CHECK(pm::rotor(T(1), line<T>{vec3<T>::zero(), vec3<T>::unit_x()}) == mv<T>::scalar(1));
    CHECK(probe.failures() == assertion_probe::expected(8));
  }
  // parallel planes meet in a line at infinity (v = 0); coincident planes in 0
  const line<T> parallel = pm::extract_line(pm::embed(plane<T>{{0, 0, 1}, 1}) ^ pm::embed(plane<T>{{0, 0, 1}, -2}));
  CHECK(parallel.direction == vec3<T>::zero());
  CHECK(length(parallel.moment) > T(0));
  CHECK((pm::embed(plane<T>{{0, 0, 1}, 1}) ^ pm::embed(plane<T>{{0, 0, 1}, 1})) == mv<T>::zero());
  // a line parallel to a plane meets it at infinity (mass 0); a line in the plane gives 0
  const mv<T> x_axis = pm::line(vec3<T>::unit_x(), vec3<T>::zero());
  const point<T> far = pm::extract_point(x_axis ^ pm::embed(plane<T>{{0, 0, 1}, 1}));
  CHECK(far.mass == T(0));
  CHECK(length(far.weighted_position) > T(0));
  CHECK((x_axis ^ pm::embed(plane<T>{{0, 0, 1}, 0})) == mv<T>::zero());
  // three planes through one line: mass 0
  const mv<T> three = pm::embed(plane<T>{{1, 0, 0}, 0}) ^ pm::embed(plane<T>{{0, 1, 0}, 0}) ^ pm::embed(plane<T>{{1, 1, 0}, 0});
  CHECK(pm::extract_point(three).mass == T(0));
  // join of a point with itself is 0 (no line)
  CHECK(pm::join(somewhere, somewhere) == mv<T>::zero());
  // on and distance pick the relation from the grades: other pairs are false / empty, and
  // the arguments of distance may come in either order (direct geometry: (1, 2, 3) is √5 from
  // the z axis and 2 above the plane z = 1)
  const mv<T> z_is_1 = pm::embed(plane<T>{{0, 0, 1}, -1});
  CHECK(!pm::on(z_is_1, somewhere));
  CHECK(!pm::on(mv<T>::zero(), z_is_1));
  CHECK(!pm::on(somewhere + z_axis, z_is_1));  // mixed grades
  CHECK(pm::on(pm::point(vec3<T>{4, -1, 1}), z_is_1));
  CHECK(!pm::try_distance(z_is_1, z_axis).has_value());
  CHECK(!pm::try_distance(somewhere + z_axis, somewhere).has_value());
  CHECK(*pm::try_distance(z_axis, somewhere) == Approx(std::sqrt(T(5))));
  CHECK(*pm::try_distance(z_is_1, somewhere) == Approx(T(2)));
  CHECK(*pm::try_distance(somewhere, z_is_1) == Approx(T(2)));
}

TEST_CASE("plane model printing", "[plane_model][io]") {
  std::ostringstream os;
  os << pm::point(vec3<double>{1, 2, 3});
  CHECK(os.str() == "-3 e012 + 2 e013 - 1 e023 + 1 e123");
}

TEMPLATE_TEST_CASE("plane model builders take dualq's element types", "[plane_model][names]", float, double) {
  using T = TestType;
  random_source<T> rng(2611);
  for (int i = 0; i < 100; ++i) {
    const dualq::plane<T> a = rng.any_plane();
    const dualq::line<T> l = rng.any_line();
    const vec3<T> p = rng.vector(T(5));
    const T mass = rng.uniform(T(0.5), T(2));
    // The coefficient patterns of Goldman Part II §5–6, written out independently of embed().
    const mv<T> plane_x = pm::plane(a);
    CHECK(plane_x[bl::e0] == a.offset);
    CHECK(plane_x[bl::e1] == a.normal.x);
    CHECK(plane_x[bl::e2] == a.normal.y);
    CHECK(plane_x[bl::e3] == a.normal.z);
    const mv<T> point_x = pm::point(dualq::point<T>::with_mass(p, mass));
    CHECK(point_x[bl::e123] == mass);
    CHECK(point_x[bl::e023] == -mass * p.x);
    CHECK(point_x[bl::e013] == mass * p.y);
    CHECK(point_x[bl::e012] == -mass * p.z);
    CHECK(pm::point(dualq::point<T>::at(p)) == pm::point(p));
    CHECK(pm::line(l) == pm::line(l.direction, l.moment));
  }
}
