// tests/test_point_model.cpp — the point model e0² = 1/ε (dualq/clifford/point_model.hpp,
// Goldman Part II ch. 3).
//
// Independent references: GLM 4x4 matrices (tests/support/glm_reference.hpp), the dual
// quaternion twins (products and sandwiches q X q†, q L q* of dual_quaternion.hpp with the
// embed / extract maps of geometry.hpp), direct coordinate geometry (Cramer's rule, ray–plane
// intersection), the same computation in a wider ε-window [−3, +3] without truncation, and a
// genuine Cl(4,0) with e0 = f0/√ε for finite ε (the engine with plain double coefficients),
// which converges to the standard parts at rate O(ε).
#include <catch2/catch.hpp>

#include <cmath>
#include <initializer_list>
#include <optional>
#include <type_traits>
#include <utility>

#include <dualq/clifford/io.hpp>
#include <dualq/clifford/plane_model.hpp>
#include <dualq/clifford/point_model.hpp>
#include <dualq/geometry.hpp>
#include <dualq/interpolation.hpp>
#include <dualq/motion.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/glm_reference.hpp"
#include "support/random.hpp"

using namespace dualq;
using namespace dualq::test;
namespace pm = dualq::point_model;
namespace b4 = dualq::clifford::blade4;
using dualq::clifford::laurent;

namespace {

template <class T> using mv = pm::multivector<T>;

// ---- comparisons -------------------------------------------------------------------------
/// Standard parts of all 16 coefficients within tol; both sides must be finite.
template <class T>
bool close_standard(const mv<T>& a, const mv<T>& b, T tol) {
  if (!pm::is_finite(a) || !pm::is_finite(b)) return false;
  for (unsigned i = 0; i < 16; ++i)
    if (std::fabs(a[i].coefficient(0) - b[i].coefficient(0)) > tol) return false;
  return true;
}
/// Whether every coefficient has only an ε⁰ part (a geometric element with plain coefficients).
template <class T>
bool is_plain(const mv<T>& a) {
  for (unsigned i = 0; i < 16; ++i)
    if (a[i].coefficient(-1) != T(0) || a[i].coefficient(1) != T(0) || a[i].lost_terms_below_window()) return false;
  return true;
}

// ---- dual-quaternion twins (Goldman §1.4.1) ------------------------------------------------------
template <class T> point<T> dq_apply(const dual_quaternion<T>& q, const point<T>& x) { return extract_point(q * embed(x) * combined_conjugate(q)); }
template <class T> vec3<T> dq_apply(const dual_quaternion<T>& q, const vec3<T>& v) { return extract_vector(q * embed(v) * combined_conjugate(q)); }
template <class T> plane<T> dq_apply(const dual_quaternion<T>& q, const plane<T>& p) { return extract_plane(q * embed(p) * combined_conjugate(q)); }
template <class T> line<T> dq_apply(const dual_quaternion<T>& q, const line<T>& l) { return extract_line(q * embed(l) * quaternion_conjugate(q)); }

/// The GLM matrix of the unit dual quaternion q = T_t R: translate(t) · mat4_cast(R).
template <class T>
glm_mat4<T> glm_of(const dual_quaternion<T>& q) {
  return glm_rigid(glm_quat<T>(q.real.w, q.real.x, q.real.y, q.real.z), translation_part(q));
}

template <class T> vec3<T> position(const point<T>& x) { return x.weighted_position / x.mass; }

/// An ε-window conversion of a whole multivector (for the wide-window checks).
template <int Lo, int Hi, class T>
clifford::multivector<laurent<T, Lo, Hi>, pm::metric> rewindow(const mv<T>& x) {
  clifford::multivector<laurent<T, Lo, Hi>, pm::metric> r;
  for (unsigned i = 0; i < 16; ++i) r.coefficients[i] = clifford::window_cast<Lo, Hi>(x.coefficients[i]);
  return r;
}
template <int Lo, int Hi, class T>
mv<T> narrow(const clifford::multivector<laurent<T, Lo, Hi>, pm::metric>& x) {
  mv<T> r;
  for (unsigned i = 0; i < 16; ++i) r.coefficients[i] = clifford::window_cast<-1, 1>(x.coefficients[i]);
  return r;
}

/// The genuine Cl(4,0) in the basis e0 = f0/√ε for a finite ε = 10^−K: e0² = 1/ε = 10^K,
/// with plain double coefficients.
template <int K>
struct finite_epsilon_metric {
  static constexpr int dimension = 4;
  static constexpr int first_index = 0;
  static constexpr bool squares_to_zero(int) noexcept { return false; }
  static constexpr double inverse_epsilon() noexcept {
    double x = 1;
    for (int i = 0; i < K; ++i) x *= 10;
    return x;
  }
  template <class S> static constexpr S square(int bit) noexcept { return bit == 0 ? S(inverse_epsilon()) : S(1); }
};
using metric_1e2 = finite_epsilon_metric<2>;
using metric_1e4 = finite_epsilon_metric<4>;
using metric_1e6 = finite_epsilon_metric<6>;

}  // namespace

// =============================================================================================
TEMPLATE_TEST_CASE("point model: algebra e0² = 1/ε, I4² = 1/ε, χ(ε)² = ε (N01)", "[point_model]", float, double) {
  using T = TestType;
  const mv<T> e0 = mv<T>::basis_vector(0);
  const mv<T> e0e0 = e0 * e0;
  CHECK(e0e0[b4::scalar].coefficient(-1) == T(1));
  CHECK(e0e0[b4::scalar].coefficient(0) == T(0));
  CHECK(!pm::try_standard_part(e0e0).has_value());  // 1/ε is infinite
  const mv<T> i4 = mv<T>::pseudoscalar();
  const mv<T> i4i4 = i4 * i4;
  CHECK(i4i4[b4::scalar] == pm::scalar<T>::inverse_epsilon());
  for (int k = 1; k < 4; ++k) {
    const mv<T> ek = mv<T>::basis_vector(k);
    CHECK((ek * ek) == mv<T>::scalar(pm::scalar<T>(T(1))));
    CHECK((ek * i4 + i4 * ek) == mv<T>());  // vectors anticommute with I4
  }
  CHECK((e0 * i4 + i4 * e0) == mv<T>());
  // I4⁻¹ = ε I4.
  CHECK((i4 * (pm::infinitesimal<T>() * i4)) == mv<T>::scalar(pm::scalar<T>(T(1))));
  // χ(ε) = −ε e0123 and χ(ε)² = ε: the dual unit squares to the infinitesimal, not to 0.
  const mv<T> chi_eps = pm::from_dual_quaternion(dual_quaternion<T>{quaternion<T>::zero(), quaternion<T>::identity()});
  CHECK(chi_eps[b4::e0123] == -pm::infinitesimal<T>());
  CHECK((chi_eps * chi_eps) == mv<T>::scalar(pm::infinitesimal<T>()));
}

TEMPLATE_TEST_CASE("point model: χ is a homomorphism modulo ε, to/from dual quaternions (N02)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(0x9e3779b9);
  const T tol = 64 * epsilon<T>;  // one DQ product of O(1) values on each side, ~16 roundings
  for (int n = 0; n < random_cases; ++n) {
    const dual_quaternion<T> p = rng.any_dual_quaternion(), q = rng.any_dual_quaternion();
    const mv<T> product = pm::from_dual_quaternion(p) * pm::from_dual_quaternion(q);
    const mv<T> image = pm::from_dual_quaternion(p * q);
    const mv<T> diff = image - product;
    bool only_positive_powers = true;
    for (unsigned i = 0; i < 16; ++i)
      only_positive_powers = only_positive_powers && diff[i].coefficient(-1) == T(0) && std::fabs(diff[i].coefficient(0)) <= tol;
    CHECK(only_positive_powers);
    // exact modulo ε: the g = 0 part of χ(p)χ(q) is χ(pq)
    CHECK(close(pm::to_dual_quaternion(product), p * q, tol));
    CHECK(pm::to_dual_quaternion(pm::from_dual_quaternion(p)) == p);  // round trip is exact
    // quaternion conjugate ↔ reverse (standard part)
    CHECK(close_standard(pm::from_dual_quaternion(quaternion_conjugate(p)), clifford::reverse(pm::from_dual_quaternion(p)), T(0)));
  }
}

TEMPLATE_TEST_CASE("point model: points, vectors, planes, lines and joins (N03)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(1234);
  const mv<T> e0 = mv<T>::basis_vector(0);
  const T tol = 256 * epsilon<T>;  // products of coordinates ≤ 5 (values ≤ 100), a few roundings
  for (int n = 0; n < random_cases; ++n) {
    const vec3<T> p = rng.vector(T(5)), q = rng.vector(T(5)), r = rng.vector(T(5));
    const vec3<T> u = rng.vector(T(2)), w = rng.vector(T(2));
    const plane<T> pl = rng.any_plane();
    // χ_odd(X) = st(χ(X) e0), with χ applied to the DQ of X.
    CHECK(close_standard(pm::point(p), pm::standard_part(pm::from_dual_quaternion(embed(point<T>::at(p))) * e0), tol));
    CHECK(close_standard(pm::vector(u), pm::standard_part(pm::from_dual_quaternion(embed(u)) * e0), tol));
    CHECK(close_standard(pm::plane(pl), pm::standard_part(pm::from_dual_quaternion(embed(pl)) * e0), tol));
    const point<T> mass_point = point<T>::with_mass(p, rng.uniform(T(-2), T(2)));
    CHECK(close_standard(pm::point(mass_point), pm::standard_part(pm::from_dual_quaternion(embed(mass_point)) * e0), 4 * tol));
    // P ∧ Q is the Plücker line (q − p, p × q).
    const mv<T> lpq = pm::join(pm::point(p), pm::point(q));
    CHECK(is_plain(lpq));
    CHECK(close(pm::extract_line(lpq), line<T>::through(p, q), tol));
    CHECK(close(pm::extract_line(lpq), join(point<T>::at(p), point<T>::at(q)), tol));
    // P ∧ Q ∧ R = −pm_plane(N, −N·p), N = (q − p) × (r − p).
    const vec3<T> normal = cross(q - p, r - p);
    const mv<T> ppp = pm::join(pm::point(p), pm::point(q), pm::point(r));
    CHECK(close_standard(ppp, -pm::plane(normal, -dot(normal, p)), 8 * tol));
    CHECK(close(pm::extract_plane(-ppp), join(point<T>::at(p), point<T>::at(q), point<T>::at(r)), 8 * tol));
    // the plane contains the three points
    CHECK(std::fabs(dot(normal, r) - dot(normal, p)) <= 16 * tol);
    // P ∧ u ∧ w = −pm_plane(u × w, −(u × w)·p)
    const vec3<T> nw = cross(u, w);
    CHECK(close_standard(pm::join(pm::point(p), pm::vector(u), pm::vector(w)), -pm::plane(nw, -dot(nw, p)), 4 * tol));
    // P ∧ L = −pm_plane(plane through L and P)
    const line<T> l = rng.any_line();
    CHECK(close(pm::extract_plane(-(pm::point(p) ^ pm::line(l))), join(l, point<T>::at(p)), 4 * tol));
  }
}

TEMPLATE_TEST_CASE("point model: meets by the combinatorial duality (N07)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(777);
  for (int n = 0; n < random_cases; ++n) {
    const plane<T> a = rng.any_plane(), b = rng.any_plane(), c = rng.any_plane();
    // two planes: (N1 × N2, d1 N2 − d2 N1)
    const line<T> l = pm::extract_line(pm::intersect(pm::plane(a), pm::plane(b)));
    const T tol = 64 * epsilon<T>;  // two-term products of values ≤ 5
    CHECK(close(l.direction, cross(a.normal, b.normal), tol));
    CHECK(close(l.moment, a.offset * b.normal - b.offset * a.normal, 2 * tol));
    // three planes: the point solving the 3x3 system (Cramer's rule), as a mass-point
    const point<T> x = pm::extract_point(pm::intersect(pm::plane(a), pm::plane(b), pm::plane(c)));
    const T det = dot(a.normal, cross(b.normal, c.normal));
    if (std::fabs(det) > T(0.1)) {  // well-conditioned configurations only: the reference divides by det
      const vec3<T> cramer = (-a.offset * cross(b.normal, c.normal) - b.offset * cross(c.normal, a.normal) - c.offset * cross(a.normal, b.normal)) / det;
      const vec3<T> meet_point = position(x);
      const T ptol = 2048 * epsilon<T>;  // |offset| ≤ 5 over det ≥ 0.1: values ≤ 150
      CHECK(close(meet_point, cramer, ptol));
      CHECK(std::fabs(dot(a.normal, meet_point) + a.offset) <= ptol);
      CHECK(std::fabs(dot(c.normal, meet_point) + c.offset) <= ptol);
    }
    // line and plane: the point of the line on the plane
    const line<T> k = rng.any_line();
    const point<T> y = pm::extract_point(pm::intersect(pm::line(k), pm::plane(c)));
    if (std::fabs(dot(c.normal, k.direction)) > T(0.1)) {
      const vec3<T> on_line = cross(k.direction, k.moment) / length_squared(k.direction);  // closest to O
      const T s = -(dot(c.normal, on_line) + c.offset) / dot(c.normal, k.direction);
      const vec3<T> expected = on_line + s * k.direction;
      CHECK(close(position(y), expected, 2048 * epsilon<T>));  // values ≤ 100 after the division
    }
  }
  // D on lines swaps v and m; D on a point is the plane p·x + 1 = 0.
  const vec3<T> v{1, 2, 3}, m{-4, 5, 0.5};
  CHECK(pm::extract_line(dual(pm::line(v, m))) == line<T>{m, v});
  const vec3<T> p{0.5, -1, 2};
  CHECK(pm::extract_plane(dual(pm::point(p))) == plane<T>{p, T(1)});
}

TEMPLATE_TEST_CASE("point model: incidence and distances (N06)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(4711);
  for (int n = 0; n < random_cases; ++n) {
    const plane<T> pl = rng.any_plane();
    const vec3<T> p = rng.vector(T(5)), x = rng.vector(T(5));
    const T tol = 256 * epsilon<T>;  // sums of products of values ≤ 5
    // P ∧ Π = (N·p + d) e0123
    CHECK(close(pm::incidence(pm::plane(pl), pm::point(p)), dot(pl.normal, p) + pl.offset, tol));
    CHECK(close(pm::distance(pm::point(p), pm::plane(pl)), distance(point<T>::at(p), pl), tol));
    const T m = rng.uniform(T(0.5), T(2));
    CHECK(close(pm::distance(pm::point(point<T>::with_mass(p, m)), pm::plane(pl)), distance(point<T>::at(p), pl), 4 * tol));
    // point on the line / off the line
    const vec3<T> dir = rng.unit_vector();
    const line<T> l = line<T>::from_point_direction(p, dir);
    CHECK(pm::on(pm::point(p + T(0.8) * dir), pm::line(l)));
    const T off = distance(point<T>::at(x), l);
    if (off > T(0.01)) CHECK(!pm::on(pm::point(x), pm::line(l)));
    // distance point–line from the e0-part of X ∧ L
    CHECK(close(pm::distance(pm::point(x), pm::line(l)), off, 4 * tol));
    // point–point from (P − Q)² = |p − q|²
    CHECK(close(pm::distance(pm::point(p), pm::point(x)), length(p - x), 4 * tol));
    // line in plane: D(L) ∧ D(Π) = 0
    const vec3<T> foot = -pl.offset * pl.normal;
    const vec3<T> along = cross(pl.normal, rng.unit_vector());
    if (length(along) > T(0.1)) {
      const line<T> in = line<T>::from_point_direction(foot, along);
      CHECK(pm::on(pm::line(in), pm::plane(pl)));
    }
    if (std::fabs(dot(pl.normal, dir)) > T(0.01)) CHECK(!pm::on(pm::line(l), pm::plane(pl)));
    // on_plane
    CHECK(pm::on(pm::point(foot), pm::plane(pl)));
    if (std::fabs(dot(pl.normal, x) + pl.offset) > T(0.01)) CHECK(!pm::on(pm::point(x), pm::plane(pl)));
    // L1 ∧ L2 = (v1·m2 + v2·m1) e0123
    const line<T> la = rng.any_line(), lb = rng.any_line();
    CHECK(close(pm::reciprocal_product(pm::line(la), pm::line(lb)), reciprocal_product(la, lb), 4 * tol));
    if (std::fabs(reciprocal_product(la, lb)) > T(0.01)) CHECK(!pm::lines_coplanar(pm::line(la), pm::line(lb)));
    CHECK(pm::lines_coplanar(pm::line(line<T>::through(p, x)), pm::line(line<T>::through(p, foot)), 16 * tol));  // meet at p
    // B ∧ B = 2 (v·m) e0123: a line, and a bivector that is not one
    CHECK(pm::is_line(pm::line(la), 4 * tol));
    CHECK(!pm::is_line(pm::line(la.direction, la.direction), 4 * tol));  // v·m = |v|² = 1
    // the plane-model name embed() and the distances of mass-points
    CHECK(pm::embed(point<T>::with_mass(p, m)) == pm::point(point<T>::with_mass(p, m)));
    CHECK(close(pm::distance(pm::point(point<T>::with_mass(p, m)), pm::point(point<T>::with_mass(x, m))), length(p - x), 16 * tol));
    CHECK(close(pm::distance(pm::point(point<T>::with_mass(x, m)), pm::line(l)), off, 16 * tol));
  }
}

TEMPLATE_TEST_CASE("point model: P P = 1/ε + |p|² is infinite, (P − Q)² is finite (N10e)", "[point_model]", float, double) {
  using T = TestType;
  const vec3<T> p{1, 2, 3}, q{-1, 0.5, 2};
  const mv<T> pp = pm::point(p) * pm::point(p);
  CHECK(pp[b4::scalar].coefficient(-1) == T(1));  // 1/ε
  CHECK(pp[b4::scalar].coefficient(0) == T(14));  // |p|², not truncated away
  CHECK(!pm::try_standard_part(pp).has_value());
  CHECK(!pm::is_finite(pp));
  {
    assertion_probe probe;
    const mv<T> s = pm::standard_part(pp);
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(s[b4::scalar].coefficient(0) == T(14));  // fallback: the finite part
  }
  const mv<T> d = pm::point(p) - pm::point(q);
  const auto dd = pm::try_standard_part(d * d);
  REQUIRE(dd.has_value());
  CHECK((*dd)[b4::scalar].coefficient(0) == length_squared(p - q));
  // (P P)(P P) = 1/ε² + … does not fit the window [−1, 1]: reported, not dropped.
  {
    assertion_probe probe;
    const mv<T> pppp = pp * pp;
    CHECK(probe.failures() >= assertion_probe::expected(1));
    CHECK(pppp[b4::scalar].lost_terms_below_window());
    CHECK(!pm::try_standard_part(pppp).has_value());
  }
  // Unequal masses: e0 survives in P − Q and (P − Q)² is infinite, but distance reads the
  // points through D (dualq::distance): |p − q| all the same.
  CHECK(close(pm::distance(pm::point(point<T>::with_mass(p, T(2))), pm::point(q)), length(p - q), 64 * epsilon<T> * T(10)));
}

TEMPLATE_TEST_CASE("point model: translators, rotors and motions vs GLM and dual quaternions (N04)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(20241);
  for (int n = 0; n < random_cases; ++n) {
    const vec3<T> t = rng.vector(T(5)), p = rng.vector(T(5)), v = rng.vector(T(5));
    // translator: 1 + (ε/2) t e0
    const mv<T> tr = pm::translator(t);
    const mv<T> t_e0 = pm::vector(t) * mv<T>::basis_vector(0);
    CHECK(tr == mv<T>::scalar(pm::scalar<T>(T(1))) + (T(0.5) * pm::infinitesimal<T>()) * t_e0);
    const T tol = 512 * epsilon<T>;  // a 16x16-blade sandwich of values ≤ 5: results ≤ 15
    const mv<T> moved = sandwich(tr, pm::point(p));
    CHECK(close(position(pm::extract_point(pm::standard_part(moved))), position(glm_apply(glm_translation(t), point<T>::at(p))), tol));
    CHECK(close_standard(sandwich(tr, pm::vector(v)), pm::vector(v), tol));  // vectors are fixed
    // rotor about O vs glm::rotate
    const T angle = rng.angle();
    const vec3<T> axis = rng.unit_vector();
    const mv<T> ro = pm::rotor(angle, axis);
    CHECK(close(pm::extract_point(pm::standard_part(sandwich(ro, pm::point(p)))), glm_apply(glm_rotation(angle, axis), point<T>::at(p)), tol));
    // rotor about a line vs GLM
    const vec3<T> a = rng.vector(T(3));
    const glm_mat4<T> about = glm_rotation_about_line(angle, a, axis);
    CHECK(close(pm::extract_point(pm::standard_part(sandwich(pm::rotor(angle, line<T>::from_point_direction(a, axis)), pm::point(p)))),
                glm_apply(about, point<T>::at(p)), 2 * tol));
    // general motion χ(q̂): every element against GLM and against the DQ sandwiches
    const dual_quaternion<T> q = rng.rigid_motion();
    const mv<T> mo = pm::from_dual_quaternion(q);
    const glm_mat4<T> g = glm_of(q);
    const point<T> mp = point<T>::with_mass(p, rng.uniform(T(-2), T(2)));
    const line<T> l = rng.any_line();
    const plane<T> pl = rng.any_plane();
    const T wtol = 4 * tol;  // masses ≤ 2 and moments ≤ 10 scale the values
    CHECK(close(pm::extract_point(pm::standard_part(sandwich(mo, pm::point(mp)))), glm_apply(g, mp), wtol));
    CHECK(close(pm::extract_point(pm::standard_part(sandwich(mo, pm::point(mp)))), dq_apply(q, mp), wtol));
    CHECK(close(pm::extract_vector(pm::standard_part(sandwich(mo, pm::vector(v)))), glm_apply(g, v), tol));
    CHECK(close(pm::extract_line(pm::standard_part(sandwich(mo, pm::line(l)))), glm_apply(g, l), wtol));
    CHECK(close(pm::extract_line(pm::standard_part(sandwich(mo, pm::line(l)))), dq_apply(q, l), wtol));
    CHECK(close(pm::extract_plane(pm::standard_part(sandwich(mo, pm::plane(pl)))), glm_apply(g, pl), wtol));
    CHECK(close(pm::extract_plane(pm::standard_part(sandwich(mo, pm::plane(pl)))), dq_apply(q, pl), wtol));
    // joins are equivariant: the moved line through the moved points
    const vec3<T> p2 = rng.vector(T(5));
    const mv<T> joined = pm::standard_part(sandwich(mo, pm::join(pm::point(p), pm::point(p2))));
    CHECK(close(pm::extract_line(joined), line<T>::through(position(glm_apply(g, point<T>::at(p))), position(glm_apply(g, point<T>::at(p2)))), 4 * wtol));
    // screw motor vs GLM
    const T distance_along = rng.uniform(T(-3), T(3));
    const mv<T> sc = pm::motor(angle, distance_along, line<T>::from_point_direction(a, axis));
    CHECK(close(pm::extract_point(pm::standard_part(sandwich(sc, pm::point(p)))), glm_apply(glm_screw(angle, distance_along, a, axis), point<T>::at(p)), 2 * tol));
    // composition: sandwich(b * a, x) applies a first, then b
    const dual_quaternion<T> q2 = rng.rigid_motion();
    const mv<T> both = pm::from_dual_quaternion(q2) * mo;
    CHECK(close(pm::extract_point(pm::standard_part(sandwich(both, pm::point(p)))), glm_apply(glm_of(q2) * g, point<T>::at(p)), 4 * wtol));
  }
}

TEMPLATE_TEST_CASE("point model: fast paths equal the generic ε computation", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(8080);
  for (int n = 0; n < random_cases; ++n) {
    const dual_quaternion<T> q = rng.rigid_motion();
    const mv<T> mo = pm::from_dual_quaternion(q);
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
    const vec3<T> v = rng.vector(T(5));
    const line<T> l = rng.any_line();
    const plane<T> pl = rng.any_plane();
    const T tol = 2048 * epsilon<T>;  // generic sandwich vs closed form, values ≤ 30
    CHECK(close(pm::transform(mo, x), pm::extract_point(pm::standard_part(sandwich(mo, pm::point(x)))), tol));
    CHECK(close(pm::transform(mo, v), pm::extract_vector(pm::standard_part(sandwich(mo, pm::vector(v)))), tol));
    CHECK(close(pm::transform(mo, l), pm::extract_line(pm::standard_part(sandwich(mo, pm::line(l)))), tol));
    CHECK(close(pm::transform(mo, pl), pm::extract_plane(pm::standard_part(sandwich(mo, pm::plane(pl)))), tol));
    // on a general multivector of all grades (plain coefficients)
    mv<T> any;
    for (unsigned i = 0; i < 16; ++i) any[i] = pm::scalar<T>(rng.uniform(T(-3), T(3)));
    const mv<T> fast = pm::transform(mo, any);
    CHECK(is_plain(fast));
    CHECK(close_standard(fast, pm::standard_part(sandwich(mo, any)), tol));
    CHECK(pm::sandwich(mo, any) == pm::standard_part(sandwich(mo, any)));
    // and against GLM (independent)
    CHECK(close(pm::transform(mo, x), glm_apply(glm_of(q), x), tol));
  }
  {
    assertion_probe probe;
    static_cast<void>(pm::transform(pm::from_dual_quaternion(T(2) * dual_quaternion<T>::identity()), point<T>::at({1, 2, 3})));  // dropped: only the assertion is watched
    CHECK(probe.failures() == assertion_probe::expected(1));                                                                     // non-unit motor
  }
}

TEMPLATE_TEST_CASE("point model: reflections with the versor N + ε d e0 (N08)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(5150);
  for (int n = 0; n < random_cases; ++n) {
    const plane<T> mirror = {rng.vector(T(2)), rng.uniform(T(-3), T(3))};  // not unit: reflector normalizes
    if (length(mirror.normal) < T(0.1)) continue;
    const mv<T> v = pm::reflector(mirror);
    CHECK(v == pm::reflector(pm::plane(mirror)));
    const T d = mirror.offset / length(mirror.normal);
    // V² = 1 + ε d²
    const mv<T> vv = v * v;
    const T tol = 256 * epsilon<T>;  // values ≤ 30 with few roundings
    CHECK(close(vv[b4::scalar].coefficient(0), T(1), tol));
    CHECK(close(vv[b4::scalar].coefficient(1), d * d, 4 * tol));
    const glm_mat4<T> g = glm_reflection(mirror.normal, mirror.offset);
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(0.5), T(2)));
    const vec3<T> w = rng.vector(T(5));
    const line<T> l = rng.any_line();
    const plane<T> pl = rng.any_plane();
    const T rtol = 8 * tol;  // offsets up to 30 after the reflection
    CHECK(close(pm::extract_point(pm::reflect(v, pm::point(x))), glm_apply(g, x), rtol));
    CHECK(close(pm::extract_vector(pm::reflect(v, pm::vector(w))), glm_apply(g, w), rtol));
    CHECK(close(pm::extract_line(pm::reflect(v, pm::line(l))), glm_apply(g, l), rtol));
    CHECK(close(pm::extract_plane(pm::reflect(v, pm::plane(pl))), glm_apply(g, pl), rtol));
    // the DQ twin: −Π X* Π for points and planes, Π L̄ Π̄ for lines (unit Π)
    const dual_quaternion<T> unit_pi = embed(plane<T>{mirror.normal / length(mirror.normal), d});
    const point<T> dq_x = extract_point(-(unit_pi * quaternion_conjugate(embed(x)) * unit_pi));
    CHECK(close(pm::extract_point(pm::reflect(v, pm::point(x))), dq_x, rtol));
    const line<T> dq_l = extract_line(unit_pi * dual_conjugate(embed(l)) * dual_conjugate(unit_pi));
    CHECK(close(pm::extract_line(pm::reflect(v, pm::line(l))), dq_l, rtol));
    // reflection is an involution; projection lands on the mirror
    CHECK(close(pm::extract_point(pm::reflect(v, pm::reflect(v, pm::point(x)))), x, 4 * rtol));
    const point<T> proj = pm::extract_point(pm::orthogonal_projection(v, pm::point(x)));
    CHECK(std::fabs(dot(mirror.normal, position(proj)) + mirror.offset) <= 4 * rtol);
  }
  CHECK(!pm::try_reflector(plane<T>{vec3<T>::zero(), T(1)}).has_value());
  {
    assertion_probe probe;
    const mv<T> id = pm::reflector(plane<T>{vec3<T>::zero(), T(1)});
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(id == mv<T>::scalar(pm::scalar<T>(T(1))));
  }
}

TEMPLATE_TEST_CASE("point model: pseudo-perspective and perspective (N09)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(31415);
  for (int n = 0; n < random_cases; ++n) {
    const vec3<T> eye = rng.vector(T(3));
    const plane<T> s = rng.any_plane(T(2));
    const vec3<T> nrm = s.normal;  // unit
    const T h = dot(eye, nrm) + s.offset;
    if (std::fabs(h) < T(0.2)) continue;  // well-conditioned eyes only (the references divide by h)
    const vec3<T> p = rng.vector(T(3));
    const T b = dot(p, nrm) + s.offset;       // (P − Q)·N
    if (std::fabs(h - b) < T(0.2)) continue;  // away from the vanishing plane
    const vec3<T> foot = eye - h * nrm;
    // closed forms of Goldman §1.7.4 / 1.7.3, written directly
    const vec3<T> pseudo_expected = (h * p - b * foot) / (h - b);
    const vec3<T> ray_hit = eye + ((-s.offset - dot(eye, nrm)) / dot(p - eye, nrm)) * (p - eye);
    const point<T> y = pm::extract_point(pm::pseudo_perspective(eye, s, pm::point(p)));
    const point<T> z = pm::extract_point(pm::perspective(eye, s, pm::point(p)));
    const T tol = 8192 * epsilon<T>;  // three sandwiches and two dualities, division by h − b ≥ 0.2
    CHECK(close(position(y), pseudo_expected, tol));
    CHECK(close(position(z), ray_hit, tol));
    // DQ construction gives exactly M_pseudo/h: the mass is (h − b)/h
    CHECK(close(y.mass, (h - b) / h, tol));
    // the plane-model signature (eye, point Q on S, normal N)
    const vec3<T> through = -s.offset * nrm;
    CHECK(close(pm::extract_point(pm::perspective(eye, through, nrm, pm::point(p))), z, tol));
  }
  // h = 0: the eye on the plane
  const plane<T> s{{0, 0, 1}, T(0)};
  const vec3<T> on_s{1, 2, 0};
  CHECK(!pm::try_pseudo_perspective(on_s, s, pm::point(vec3<T>{1, 1, 1})).has_value());
  CHECK(!pm::try_perspective(on_s, s, pm::point(vec3<T>{1, 1, 1})).has_value());
  {
    assertion_probe probe;
    static_cast<void>(pm::perspective(on_s, s, pm::point(vec3<T>{1, 1, 1})));  // dropped: only the assertion is watched
    CHECK(probe.failures() == assertion_probe::expected(1));
  }
  // P on the plane through E parallel to S: a direction (mass 0), never a division
  const vec3<T> eye{0, 0, 2};
  const point<T> vanishing = pm::extract_point(pm::perspective(eye, s, pm::point(vec3<T>{1, 0, 2})));
  CHECK(vanishing.mass == T(0));
  // P = E: the zero element
  const point<T> at_eye = pm::extract_point(pm::perspective(eye, s, pm::point(eye)));
  CHECK(at_eye.mass == T(0));
  CHECK(at_eye.weighted_position == vec3<T>::zero());
}

TEMPLATE_TEST_CASE("point model: ε-bookkeeping is exact (N10)", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(271828);
  using wide = clifford::multivector<laurent<T, -3, 3>, pm::metric>;
  for (int n = 0; n < random_cases / 4; ++n) {
    // (a) a single rotor sandwich, D and wedges stay in exponents [0, 1] (wide window)
    const mv<T> mo = pm::from_dual_quaternion(rng.rigid_motion());
    const mv<T> pa = pm::point(rng.vector(T(3))), pb = pm::point(rng.vector(T(3))), pc = pm::point(rng.vector(T(3)));
    for (const mv<T>& x : {pa, pa ^ pb, pa ^ pb ^ pc, pm::vector(rng.vector(T(3)))}) {
      const wide y = sandwich(rewindow<-3, 3>(mo), rewindow<-3, 3>(x));
      const wide dx = dual(rewindow<-3, 3>(x));
      bool in_range = true;
      for (unsigned i = 0; i < 16; ++i)
        for (int k : {-3, -2, -1, 2, 3}) in_range = in_range && y[i].coefficient(k) == T(0) && dx[i].coefficient(k) == T(0);
      CHECK(in_range);
    }
    // (b) a five-rotor chain and a pseudo-perspective: the narrow windows (rotor products
    // truncated above ε¹, elements truncated to ε⁰ after each step) give the standard part
    // of the untruncated wide-window computation
    mv<T> chain = pm::from_dual_quaternion(rng.rigid_motion());
    wide chain_wide = rewindow<-3, 3>(chain);
    for (int k = 0; k < 4; ++k) {
      const mv<T> next = pm::from_dual_quaternion(rng.rigid_motion(T(2)));
      chain = chain * next;
      chain_wide = chain_wide * rewindow<-3, 3>(next);
    }
    const vec3<T> p = rng.vector(T(2));
    const mv<T> seg = pm::point(p) ^ pm::point(p + vec3<T>{1, 1, 1});
    const mv<T> narrow_result = pm::standard_part(sandwich(chain, seg));
    const wide wide_result = sandwich(chain_wide, rewindow<-3, 3>(seg));
    mv<T> wide_standard;
    bool wide_finite = true;
    for (unsigned i = 0; i < 16; ++i) {
      wide_finite = wide_finite && wide_result[i].is_finite();
      wide_standard[i] = pm::scalar<T>(wide_result[i].coefficient(0));
    }
    CHECK(wide_finite);
    const T tol = 4096 * epsilon<T>;  // five motions with translations ≤ 5 composed: values ≤ 50
    CHECK(close_standard(narrow_result, wide_standard, tol));
    // the chain as a dual quaternion is the product of the DQs (rotors mod ε² are DQs)
    // pseudo-perspective untruncated in the wide window vs the library (truncating)
    const vec3<T> eye = rng.vector(T(3));
    const plane<T> s = rng.any_plane(T(2));
    const T h = dot(eye, s.normal) + s.offset;
    if (std::fabs(h) < T(0.2)) continue;
    const vec3<T> foot = eye - h * s.normal;
    const wide x0 = rewindow<-3, 3>(pm::point(p));
    const wide y1 = sandwich(rewindow<-3, 3>(pm::translator(-foot)), x0);
    const wide y2 = dual(sandwich(rewindow<-3, 3>(pm::translator(s.normal / h)), dual(y1)));
    const wide y3 = sandwich(rewindow<-3, 3>(pm::translator(foot)), y2);
    mv<T> y3_standard;
    for (unsigned i = 0; i < 16; ++i) y3_standard[i] = pm::scalar<T>(y3[i].coefficient(0));
    CHECK(close_standard(pm::pseudo_perspective(eye, s, pm::point(p)), y3_standard, tol));
  }
  // (c) too narrow: truncating the rotor at ε⁰ (window [−1, 0]) loses the translation
  using too_narrow = clifford::multivector<laurent<T, -1, 0>, pm::metric>;
  const vec3<T> t{1, 2, 3};
  const mv<T> tr = pm::translator(t);
  too_narrow tr0, p0;
  const mv<T> origin = pm::point(vec3<T>::zero());
  for (unsigned i = 0; i < 16; ++i) {
    tr0[i] = clifford::window_cast<-1, 0>(tr[i]);
    p0[i] = clifford::window_cast<-1, 0>(origin[i]);
  }
  const too_narrow moved0 = sandwich(tr0, p0);
  CHECK(moved0[b4::e1].coefficient(0) == T(0));                                              // the origin did not move: translation lost
  CHECK(pm::extract_point(pm::standard_part(sandwich(tr, origin))).weighted_position == t);  // the [−1, 1] window keeps it
}

TEST_CASE("point model: a genuine Cl(4,0) with e0 = f0/√ε converges to the standard part at rate O(ε) (N05)", "[point_model]") {
  // double only: at ε = 1e-6 the float rounding of 1/ε-scaled products (≈ 1e6 · 6e-8) would
  // swamp the O(ε) truncation error that is measured here.
  using T = double;
  random_source<T> rng(161803);
  // X ↦ M X M̃ in the finite algebra, with the rotor coefficients evaluated at ε:
  // every ε¹ coefficient c becomes c·ε; the result is compared with the standard part.
  auto finite_error = [](auto tag, T eps, const mv<T>& motor_r, const mv<T>& x) {
    using M = decltype(tag);
    using fmv = clifford::multivector<T, M>;
    fmv fm, fx;
    for (unsigned i = 0; i < 16; ++i) {
      fm[i] = motor_r[i].coefficient(0) + motor_r[i].coefficient(1) * eps;
      fx[i] = x[i].coefficient(0);
    }
    const fmv y = sandwich(fm, fx);
    const mv<T> exact = pm::standard_part(sandwich(motor_r, x));
    T worst = 0;
    for (unsigned i = 0; i < 16; ++i) worst = std::fmax(worst, std::fabs(y[i] - exact[i].coefficient(0)));
    return worst;
  };
  int converging = 0;
  const int cases = 200;
  for (int n = 0; n < cases; ++n) {
    const dual_quaternion<T> q = rng.rigid_motion(T(2));
    const mv<T> mo = pm::from_dual_quaternion(q);
    const vec3<T> p = rng.vector(T(2)), p2 = rng.vector(T(2)), p3 = rng.vector(T(2));
    for (const mv<T>& x : {pm::point(p), pm::point(p) ^ pm::point(p2), pm::point(p) ^ pm::point(p2) ^ pm::point(p3)}) {
      const T e2 = finite_error(metric_1e2{}, 1e-2, mo, x);
      const T e4 = finite_error(metric_1e4{}, 1e-4, mo, x);
      const T e6 = finite_error(metric_1e6{}, 1e-6, mo, x);
      // O(ε): the dropped terms are c₁ ε with |c₁| ≲ |t|²·|x| ≤ 12·8: bound 200 ε, and the
      // error shrinks by ~100 per factor 100 in ε (≥ 50 allows for the next-order term).
      CHECK(e2 <= 200 * 1e-2);
      CHECK(e4 <= 200 * 1e-4);
      CHECK(e6 <= 200 * 1e-6);
      if (e2 > 50 * e4 && e4 > 50 * e6) ++converging;
      else CHECK(e2 < 1e-12);  // only a motion without translation has no ε-term at all
    }
  }
  CHECK(converging >= 3 * cases * 9 / 10);
  // the reference values of docs/infinitesimal.md: errors of the point p/m, ~4e-4, 4e-6, 4e-8
  const mv<T> mo = pm::from_dual_quaternion(dual_quaternion<T>::translation({0.7, -0.3, 0.5}) * dual_quaternion<T>::rotation(1.1, vec3<T>{0, 0, 1}));
  const T e2 = finite_error(metric_1e2{}, 1e-2, mo, pm::point(vec3<T>{0.3, 0.2, -0.4}));
  const T e6 = finite_error(metric_1e6{}, 1e-6, mo, pm::point(vec3<T>{0.3, 0.2, -0.4}));
  CHECK(e2 > 1e4 * e6 * 0.5);
  CHECK(e6 < 1e-6);
}

TEMPLATE_TEST_CASE("point model: maps to and from the plane model", "[point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(60221);
  using pga = clifford::pga<T>;
  for (int n = 0; n < random_cases; ++n) {
    const vec3<T> p = rng.vector(T(5));
    const plane<T> pl = rng.any_plane();
    const line<T> l = rng.any_line();
    // the standard PGA point, plane and line (Goldman Part II §2.2, 2.3), written out
    pga point_pga;
    point_pga[b4::e123] = T(1);
    point_pga[b4::e023] = -p.x;
    point_pga[b4::e013] = p.y;
    point_pga[b4::e012] = -p.z;
    CHECK(pm::element_to_plane_model(pm::point(p)) == point_pga);
    pga plane_pga;
    plane_pga[b4::e0] = pl.offset;
    plane_pga[b4::e1] = pl.normal.x;
    plane_pga[b4::e2] = pl.normal.y;
    plane_pga[b4::e3] = pl.normal.z;
    CHECK(pm::element_to_plane_model(pm::plane(pl)) == plane_pga);
    pga line_pga;
    line_pga[b4::e23] = l.direction.x;
    line_pga[b4::e13] = -l.direction.y;
    line_pga[b4::e12] = l.direction.z;
    line_pga[b4::e01] = l.moment.x;
    line_pga[b4::e02] = l.moment.y;
    line_pga[b4::e03] = l.moment.z;
    CHECK(pm::element_to_plane_model(pm::line(l)) == line_pga);
    CHECK(pm::element_from_plane_model(point_pga) == pm::point(p));
    // and the plane model's own builders (plane_model.hpp)
    CHECK(pm::element_to_plane_model(pm::point(p)) == plane_model::point(p));
    CHECK(pm::element_to_plane_model(pm::plane(pl)) == plane_model::embed(pl));
    CHECK(pm::element_to_plane_model(pm::line(l)) == plane_model::embed(l));
    CHECK(pm::element_to_plane_model(pm::vector(p)) == plane_model::vector(p));
    // motors: φ(q) explicit (Goldman Part II §2.1), and the two models move elements the same way
    const dual_quaternion<T> q = rng.rigid_motion();
    const pga phi_q = pm::motor_to_plane_model(pm::from_dual_quaternion(q));
    CHECK(phi_q[b4::scalar] == q.real.w);
    CHECK(phi_q[b4::e23] == -q.real.x);
    CHECK(phi_q[b4::e13] == q.real.y);
    CHECK(phi_q[b4::e01] == -q.dual.x);
    CHECK(phi_q[b4::e0123] == -q.dual.w);
    CHECK(pm::to_dual_quaternion(pm::motor_from_plane_model(phi_q)) == q);
    const T tol = 1024 * epsilon<T>;  // two sandwiches of values ≤ 10
    for (const mv<T>& x : {pm::point(p), pm::plane(pl), pm::line(l)}) {
      const pga moved_in_plane_model = sandwich(phi_q, pm::element_to_plane_model(x));
      const pga moved_in_point_model = pm::element_to_plane_model(pm::standard_part(sandwich(pm::from_dual_quaternion(q), x)));
      bool same = true;
      for (unsigned i = 0; i < 16; ++i) same = same && std::fabs(moved_in_plane_model[i] - moved_in_point_model[i]) <= tol;
      CHECK(same);
    }
  }
}

TEMPLATE_TEST_CASE("point model: degenerate inputs and checked twins", "[point_model]", float, double) {
  using T = TestType;
  // to_dual_quaternion needs a rotor: not a reflector (odd), not a product of points (ε⁰ on
  // e0-blades, an infinite scalar part)
  const mv<T> v = pm::reflector(plane<T>{{0, 0, 1}, T(1)});
  CHECK(!pm::try_to_dual_quaternion(v).has_value());
  const mv<T> pq = pm::point(vec3<T>{1, 0, 0}) * pm::point(vec3<T>{0, 1, 0});
  CHECK(!pm::try_to_dual_quaternion(pq).has_value());
  const mv<T> p_times_vector = pm::point(vec3<T>{1, 0, 0}) * pm::vector(vec3<T>{0, 0, 1});
  CHECK(!pm::try_to_dual_quaternion(p_times_vector).has_value());  // finite, but ε⁰ on the e03 blade
  CHECK(pm::try_to_dual_quaternion(pm::translator(vec3<T>{1, 2, 3})).has_value());
  {
    assertion_probe probe;
    static_cast<void>(pm::to_dual_quaternion(v));  // dropped: only the assertion is watched
    CHECK(probe.failures() == assertion_probe::expected(1));
  }
  // a product of translators carries an extra ε|t|²/4 on the scalar, dropped by χ⁻¹
  const vec3<T> t{1, 2, 3};
  const mv<T> tt = pm::translator(t) * clifford::reverse(pm::translator(t));
  CHECK(tt[b4::scalar].coefficient(1) == length_squared(t) / T(4));
  CHECK(pm::to_dual_quaternion(tt) == dual_quaternion<T>::identity());
  // distances at infinity, unequal masses: the checked twins are empty exactly there
  CHECK(!pm::try_distance(pm::vector(vec3<T>{1, 0, 0}), pm::plane(plane<T>{{0, 0, 1}, T(0)})).has_value());
  CHECK(!pm::try_distance(pm::point(vec3<T>{1, 0, 0}), pm::plane(vec3<T>::zero(), T(1))).has_value());
  CHECK(pm::try_distance(pm::point(vec3<T>{1, 0, 3}), pm::plane(plane<T>{{0, 0, 1}, T(0)})) == T(3));
  CHECK(pm::try_distance(pm::point(vec3<T>{1, 0, 0}), pm::point(point<T>::with_mass({0, 0, 0}, T(2)))) == T(1));  // unequal masses: |p − q|
  CHECK(!pm::try_distance(pm::vector(vec3<T>{1, 0, 0}), pm::vector(vec3<T>{0, 0, 0})).has_value());
  CHECK(pm::try_distance(pm::point(vec3<T>{3, 0, 0}), pm::point(vec3<T>{0, 4, 0})) == T(5));
  CHECK(!pm::try_distance(pm::vector(vec3<T>{1, 0, 0}), pm::line(vec3<T>{0, 0, 1}, vec3<T>::zero())).has_value());
  CHECK(!pm::try_distance(pm::point(vec3<T>{1, 0, 0}), pm::line(vec3<T>::zero(), vec3<T>{0, 0, 1})).has_value());
  CHECK(pm::try_distance(pm::point(vec3<T>{1, 0, 0}), pm::line(vec3<T>{0, 0, 1}, vec3<T>::zero())) == T(1));
  // the grades choose the relation (point 1, line 2, plane 3); other pairs are empty / false
  CHECK(pm::try_distance(pm::line(vec3<T>{0, 0, 1}, vec3<T>::zero()), pm::point(vec3<T>{1, 0, 0})) == T(1));
  CHECK(!pm::try_distance(pm::line(vec3<T>{0, 0, 1}, vec3<T>::zero()), pm::plane(plane<T>{{0, 0, 1}, T(0)})).has_value());
  CHECK(pm::on(pm::line(vec3<T>{1, 0, 0}, vec3<T>::zero()), pm::plane(plane<T>{{0, 0, 1}, T(0)})));
  CHECK(!pm::on(pm::plane(plane<T>{{0, 0, 1}, T(0)}), pm::point(vec3<T>{1, 0, 0})));
  {
    assertion_probe probe;
    CHECK(pm::distance(pm::vector(vec3<T>{1, 0, 0}), pm::plane(plane<T>{{0, 0, 1}, T(0)})) == T(0));
    CHECK(pm::distance(pm::point(vec3<T>{1, 0, 0}), pm::line(vec3<T>::zero(), vec3<T>{0, 0, 1})) == T(0));
    CHECK(probe.failures() == assertion_probe::expected(2));
  }
}

TEMPLATE_TEST_CASE("point model: fixed values from the Python reference", "[point_model]", float, double) {
  using T = TestType;
  // Produced by the project's Python reference of the point model (chi, pm_apply, pm_reflect,
  // pm_pseudo_perspective, pm_meet_planes; tests/reference/dualq_reference.py keeps the first
  // three) on the inputs below; coefficients by bitmask blade (e13 = e1e3).
  const T tol = std::is_same<T, float>::value ? T(2e-5) : T(1e-13);  // 15-digit reference; float: values ≤ 19 at ~1e-6 relative
  auto check_blades = [tol](const mv<T>& x, std::initializer_list<std::pair<unsigned, double>> expected) {
    mv<T> e;
    for (const auto& [mask, value] : expected) e[mask] = pm::scalar<T>(static_cast<T>(value));
    CHECK(close_standard(x, e, tol));
  };
  const dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(
      quaternion<T>::rotation(T(0.9), vec3<T>{1, -2, 0.5}), vec3<T>{0.4, -1.2, 2.0});
  CHECK(close(q, dual_quaternion<T>{{T(0.9004471), T(0.18983452), T(-0.37966904), T(0.09491726)}, {T(-0.36068559), T(0.50280811), T(-0.36941719), T(0.93841401)}}, T(1e-7)));  // printed to 8 digits
  const mv<T> r = pm::from_dual_quaternion(q);
  const mv<T> p = pm::point(vec3<T>{1, 2, -0.5}), qq = pm::point(vec3<T>{-0.3, 0.7, 1.1}), rr = pm::point(vec3<T>{2, -1, 0.25});
  const mv<T> l = p ^ qq, pl = p ^ qq ^ rr;
  check_blades(pm::sandwich(r, p), {{b4::e0, 1.0}, {b4::e1, 0.787368520057266}, {b4::e2, 0.853574724136104}, {b4::e3, 2.939561856429883}});
  check_blades(pm::sandwich(r, l), {{b4::e01, -1.528510268538475}, {b4::e02, -1.880016739263284}, {b4::e12, -0.175568266869689}, {b4::e03, -0.263046419976186}, {b4::e13, 4.286036012154086}, {b4::e23, 5.301895720821872}});
  check_blades(pm::sandwich(r, pl), {{b4::e012, 6.773959283195741}, {b4::e013, -0.292952382099411}, {b4::e023, -1.526074877399049}, {b4::e123, 18.96094575691257}});
  check_blades(pl, {{b4::e012, 5.2}, {b4::e013, -2.575}, {b4::e023, 3.825}, {b4::e123, 6.375}});
  const mv<T> v = pm::reflector(vec3<T>{0.3, 0.4, -1.0}, T(0.6) * length(vec3<T>{0.3, 0.4, -1.0}));  // reference: unit N, d = 0.6
  check_blades(pm::reflect(v, p), {{b4::e0, 1.0}, {b4::e1, -0.08999378875997}, {b4::e2, 0.54667494832004}, {b4::e3, 3.133312629199899}});
  check_blades(pm::reflect(v, l), {{b4::e01, -0.0952}, {b4::e02, 0.3064}, {b4::e12, 0.024469358204013}, {b4::e03, -2.416}, {b4::e13, 0.515716355943917}, {b4::e23, -2.280813664728067}});
  check_blades(pm::reflect(v, pl), {{b4::e012, 0.364}, {b4::e013, -4.5094}, {b4::e023, 5.2758}, {b4::e123, 3.130912578243304}});
  check_blades(pm::pseudo_perspective(vec3<T>{0.5, 0.2, 3.0}, vec3<T>{0, 0, -1}, vec3<T>{0.1, 0.2, 1.0}, p),
               {{b4::e0, 0.755501222493888}, {b4::e1, 0.972988706485039}, {b4::e2, 2.141576434974969}, {b4::e3, -0.281115380137385}});
  check_blades(pm::intersect(pm::plane(vec3<T>{1, 2, -1}, T(0.5)), pm::plane(vec3<T>{0, -1, 3}, T(-2))),
               {{b4::e01, 5.0}, {b4::e02, -3.0}, {b4::e12, -0.5}, {b4::e03, -1.0}, {b4::e13, -3.5}, {b4::e23, 2.0}});
}

TEMPLATE_TEST_CASE("point_model::dual is the combinatorial duality D of the plane model", "[point_model][names]", float, double) {
  using T = TestType;
  random_source<T> rng(2612);
  for (int i = 0; i < 100; ++i) {
    const vec3<T> p = rng.vector(T(5));
    // D(e0 + p) = e123 − e0123 p: the plane p·x + 1 = 0 (Goldman Part II ch. 3 §2).
    const mv<T> d = pm::dual_of(pm::point(p));
    CHECK(pm::extract_plane(d).normal == p);
    CHECK(pm::extract_plane(d).offset == T(1));
    CHECK(pm::dual_of(pm::dual_of(pm::point(p))) == pm::point(p));  // an involution
    CHECK(pm::dual_of(pm::point(p)) == clifford::dual(pm::point(p)));
  }
}

namespace {
template <class T>
pm::rotor_multivector<T> to_rotor_window(const mv<T>& x) {
  pm::rotor_multivector<T> r;
  for (unsigned i = 0; i < 16; ++i) r[i] = pm::rotor_scalar<T>(x[i]);  // asserts if an ε⁻¹ term exists
  return r;
}
}  // namespace

TEMPLATE_TEST_CASE("rotors in the narrow window c0 + c1 ε: products and sandwiches are exact", "[point_model][epsilon]", float, double) {
  using T = TestType;
  random_source<T> rng(2613);
  // Rounding only: the narrow and the wide computation add the same products in the same order.
  const T tol = 64 * epsilon<T> * T(50);  // values ≲ 50 (translations ≤ 5, products of three)
  for (int i = 0; i < 200; ++i) {
    const dual_quaternion<T> q1 = rng.rigid_motion(), q2 = rng.rigid_motion();
    const mv<T> r1 = pm::from_dual_quaternion(q1), r2 = pm::from_dual_quaternion(q2);
    // Rotor · rotor in [0, 1] equals the wide product [−1, +1] term by term (ε⁰ and ε¹).
    const pm::rotor_multivector<T> narrow_product = to_rotor_window(r1) * to_rotor_window(r2);
    const mv<T> wide_product = r1 * r2;
    for (unsigned b = 0; b < 16; ++b) {
      CHECK_FALSE(narrow_product[b].lost_terms_below_window());
      CHECK(wide_product[b].coefficient(-1) == T(0));
      CHECK(close(narrow_product[b].coefficient(0), wide_product[b].coefficient(0), tol));
      CHECK(close(narrow_product[b].coefficient(1), wide_product[b].coefficient(1), tol));
    }
    // A point moved by a sandwich in the narrow window has the standard part of the DQ motion.
    const vec3<T> p = rng.vector(T(5));
    const pm::rotor_multivector<T> rotor = to_rotor_window(r1);
    const pm::rotor_multivector<T> moved = rotor * to_rotor_window(pm::point(p)) * clifford::reverse(rotor);
    const mv<T> wide_moved = r1 * pm::point(p) * clifford::reverse(r1);
    for (unsigned b = 0; b < 16; ++b) {
      CHECK_FALSE(moved[b].lost_terms_below_window());
      CHECK(close(moved[b].coefficient(0), wide_moved[b].coefficient(0), tol));
    }
    const point<T> expected = transform(q1, point<T>::at(p));  // R p + t (Goldman §1.4.1)
    CHECK(close(moved[b4::e0].coefficient(0), expected.mass, tol));
    CHECK(close(moved[b4::e1].coefficient(0), expected.weighted_position.x, tol));
    CHECK(close(moved[b4::e2].coefficient(0), expected.weighted_position.y, tol));
    CHECK(close(moved[b4::e3].coefficient(0), expected.weighted_position.z, tol));
  }
}

// ---- inverse, exp, log, sqrt of point-model rotors through χ (docs/point-model.md) ----------------
TEMPLATE_TEST_CASE("point model rotors: inverse, log, exp, sqrt through chi", "[point_model]", float, double) {
  using T = TestType;
  dualq::test::random_source<T> rng(1709);
  // A few sandwiches and products of values ≲ 10: a few hundred roundings.
  const T tol = T(1024) * epsilon<T> * T(10);
  for (int i = 0; i < dualq::test::random_cases; ++i) {
    const dual_quaternion<T> q = rng.rigid_motion(3);
    const mv<T> r = pm::from_dual_quaternion(q);
    const point<T> x = rng.any_point(3);
    const point<T> moved = pm::transform(r, x);
    // R⁻¹ = χ(q̂⁻¹): R⁻¹ R has standard part 1, and R⁻¹ undoes R on points.
    const mv<T> r_inverse = pm::from_dual_quaternion(inverse(pm::to_dual_quaternion(r)));
    CHECK(close(pm::to_dual_quaternion(r_inverse * r), dual_quaternion<T>::identity(), tol));
    CHECK(close(pm::transform(r_inverse, moved), x, tol));
    // exp(log R) = R and √R √R = R, on points (against the plane-model DQ side: transform).
    const mv<T> r_again = pm::from_dual_quaternion(exp(log(pm::to_dual_quaternion(r))));
    CHECK(close(pm::transform(r_again, x), transform(q, x), tol));
    const mv<T> root = pm::from_dual_quaternion(pow(pm::to_dual_quaternion(r), T(0.5)));
    CHECK(close(pm::transform(root, pm::transform(root, x)), transform(q, x), tol));
  }
}
