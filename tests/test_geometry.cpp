// tests/test_geometry.cpp — dualq/geometry.hpp (Goldman §1.3, 1.2.3, Appendix A).
//
// Every construction is held against plain coordinate geometry computed here in long double
// from the same (float or double) inputs: the 2x2 closest-points system of two lines, a
// golden-section minimization along a parametrized line, Gaussian elimination for three
// planes, and the vector forms of rigid motions (Goldman §1.4.1) with R from glm::rotate.
// Tolerances are k·epsilon<T> times the size of the quantities that were rounded.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <dualq/geometry.hpp>
#include <dualq/glm.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

namespace {

using namespace dualq;
using namespace dualq::test;

// ---- long double reference arithmetic (independent of the library) -------------------------
using ld = long double;
struct wide_vec {
  ld x, y, z;
};
wide_vec operator+(wide_vec a, wide_vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
wide_vec operator-(wide_vec a, wide_vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
wide_vec operator*(ld s, wide_vec a) { return {s * a.x, s * a.y, s * a.z}; }
ld wdot(wide_vec a, wide_vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
wide_vec wcross(wide_vec a, wide_vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
ld wnorm(wide_vec a) { return std::sqrt(wdot(a, a)); }
template <class T> wide_vec wide(const vec3<T>& v) { return {v.x, v.y, v.z}; }

/// Golden-section minimum over s ∈ [lo, hi] of |a + s u − x|: a brute-force point–line distance.
ld golden_distance(wide_vec a, wide_vec u, wide_vec x, ld lo, ld hi) {
  const auto f = [&](ld s) { return wnorm(a + s * u - x); };
  const ld g = (std::sqrt(ld(5)) - 1) / 2;
  ld c = hi - g * (hi - lo), d = lo + g * (hi - lo);
  for (int i = 0; i < 200; ++i) {
    if (f(c) < f(d)) hi = d;
    else lo = c;
    c = hi - g * (hi - lo);
    d = lo + g * (hi - lo);
  }
  return f((lo + hi) / 2);
}

/// Solves the 3x3 system rows·x = rhs by Gaussian elimination with partial pivoting.
wide_vec solve3(wide_vec r0, wide_vec r1, wide_vec r2, wide_vec rhs) {
  ld a[3][4] = {{r0.x, r0.y, r0.z, rhs.x}, {r1.x, r1.y, r1.z, rhs.y}, {r2.x, r2.y, r2.z, rhs.z}};
  for (int c = 0; c < 3; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    for (int j = 0; j < 4; ++j) std::swap(a[c][j], a[pivot][j]);
    for (int r = c + 1; r < 3; ++r) {
      const ld f = a[r][c] / a[c][c];
      for (int j = c; j < 4; ++j) a[r][j] -= f * a[c][j];
    }
  }
  ld x[3];
  for (int r = 2; r >= 0; --r) {
    ld s = a[r][3];
    for (int j = r + 1; j < 3; ++j) s -= a[r][j] * x[j];
    x[r] = s / a[r][r];
  }
  return {x[0], x[1], x[2]};
}

/// The closest points c1 ∈ L1 = p1 + s v1 and c2 ∈ L2 = p2 + t v2, by the 2x2 normal equations
///   [v1·v1  −v1·v2] [s]   [(p2 − p1)·v1]
///   [v1·v2  −v2·v2] [t] = [(p2 − p1)·v2]
struct closest_pair {
  wide_vec c1, c2;
};
closest_pair closest_points(wide_vec p1, wide_vec v1, wide_vec p2, wide_vec v2) {
  const ld a = wdot(v1, v1), b = wdot(v1, v2), c = wdot(v2, v2);
  const wide_vec w = p2 - p1;
  const ld r1 = wdot(w, v1), r2 = wdot(w, v2);
  const ld det = -a * c + b * b;
  const ld s = (-c * r1 + b * r2) / det;
  const ld t = (a * r2 - b * r1) / det;
  return {p1 + s * v1, p2 + t * v2};
}

// ---- an independent rigid motion x ↦ R x + t (Goldman §1.4.1 vector forms) --------------------
template <class T>
struct rigid {
  glm::mat<3, 3, T, glm::defaultp> rotation;
  vec3<T> t;

  static rigid random(random_source<T>& rng) {
    const T angle = rng.angle();
    const vec3<T> axis = rng.unit_vector();
    const auto m = glm::rotate(glm::mat<4, 4, T, glm::defaultp>(T(1)), angle, to_glm(axis));
    return {glm::mat<3, 3, T, glm::defaultp>(m), rng.vector(T(5))};
  }
  vec3<T> rotate(const vec3<T>& v) const { return from_glm(rotation * to_glm(v)); }
  /// (p; w) ↦ (R p + w t; w)
  point<T> operator()(const point<T>& x) const { return {rotate(x.weighted_position) + x.mass * t, x.mass}; }
  /// (N; d) ↦ (R N; d − (R N)·t)
  plane<T> operator()(const plane<T>& p) const {
    const vec3<T> n = rotate(p.normal);
    return {n, p.offset - dot(n, t)};
  }
  /// (v, m) ↦ (R v, R m + t × R v)
  line<T> operator()(const line<T>& l) const {
    const vec3<T> v = rotate(l.direction);
    return {v, rotate(l.moment) + cross(t, v)};
  }
};

template <class T> bool finite(const vec3<T>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
template <class T> bool finite(const point<T>& x) { return finite(x.weighted_position) && std::isfinite(x.mass); }
template <class T> bool finite(const plane<T>& p) { return finite(p.normal) && std::isfinite(p.offset); }
template <class T> bool finite(const line<T>& l) { return finite(l.direction) && finite(l.moment); }

template <class T> constexpr T eps = epsilon<T>;

}  // namespace

// =============================================================================================
// 1.3.1 points
// =============================================================================================

TEMPLATE_TEST_CASE("affine position of mass-points, points at infinity stay homogeneous", "[geometry][point]", float, double) {
  using T = TestType;
  random_source<T> rng(1301);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5));
    const T sign = rng.unit_interval() < T(0.5) ? T(-1) : T(1);  // draws sequenced: same inputs on every compiler
    const T m = sign * rng.uniform(T(0.25), T(4));
    const point<T> x = point<T>::with_mass(p, m);
    const T tol = 4 * eps<T> * max_abs(p);  // one rounding in m·p, one in the division
    CHECK(close(affine(x), p, tol));
    const auto checked = try_affine(x);
    REQUIRE(checked.has_value());
    CHECK(*checked == affine(x));
    CHECK(mass(x) == m);
  }
  // A point at infinity has no affine position.
  const point<T> direction = point<T>::at_infinity({T(1), T(2), T(3)});
  CHECK_FALSE(try_affine(direction).has_value());
  {
    assertion_probe probe;
    const vec3<T> fallback = affine(direction);
    CHECK(probe.failures() == assertion_probe::expected(1));
    CHECK(fallback == direction.weighted_position);  // documented fallback: the direction
  }
  // Tolerance on the mass, and overflow to infinity, also give empty.
  CHECK_FALSE(try_affine(point<T>{{T(1), T(1), T(1)}, T(1e-3)}, T(1e-2)).has_value());
  CHECK(try_affine(point<T>{{T(1), T(1), T(1)}, T(1e-3)}, T(1e-4)).has_value());
  CHECK_FALSE(try_affine(point<T>{{T(1), T(1), T(1)}, T(-0.5)}, T(0.5)).has_value());  // |m| ≤ tolerance is empty
  const T huge = std::numeric_limits<T>::max();
  CHECK_FALSE(try_affine(point<T>{{huge, T(0), T(0)}, T(0.5)}).has_value());  // 2·max = inf
}

TEMPLATE_TEST_CASE("point-point distance, P* Q = O + eps (q - p)", "[geometry][point]", float, double) {
  using T = TestType;
  random_source<T> rng(1302);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5)), q = rng.vector(T(5));
    const ld reference = wnorm(wide(q) - wide(p));
    const T tol = 8 * eps<T> * T(10);  // a few roundings of differences of size ≤ 10
    CHECK(close(distance(point<T>::at(p), point<T>::at(q)), T(reference), tol));
    // Independent: the ε part of P* Q (dual-quaternion product) is q − p, the real part O.
    const dual_quaternion<T> pq = quaternion_conjugate(embed(point<T>::at(p))) * embed(point<T>::at(q));
    CHECK(close(pq.real, quaternion<T>::identity(), T(0)));
    CHECK(close(pq.dual.w, T(0), T(0)));
    CHECK(close(pq.dual.vector(), q - p, 4 * eps<T> * T(5)));  // one rounding per component
    CHECK(close(length(pq.dual.vector()), T(reference), tol));
    // Mass-points at the same positions are at the same distance.
    const T m1 = rng.uniform(T(0.25), T(4)), m2 = -rng.uniform(T(0.25), T(4));
    CHECK(close(distance(point<T>::with_mass(p, m1), point<T>::with_mass(q, m2)), T(reference), 2 * tol));
    CHECK(close(*try_distance(point<T>::with_mass(p, m1), point<T>::with_mass(q, m1)), T(reference), 2 * tol));
  }
  const point<T> finite_point = point<T>::at({T(1), T(2), T(3)});
  const point<T> infinite = point<T>::at_infinity({T(0), T(0), T(1)});
  CHECK_FALSE(try_distance(finite_point, infinite).has_value());
  CHECK_FALSE(try_distance(infinite, finite_point).has_value());
  assertion_probe probe;
  CHECK(distance(finite_point, infinite) == T(0));  // documented fallback
  CHECK(probe.failures() == assertion_probe::expected(1));
}

// =============================================================================================
// 1.2.3 dot products of elements
// =============================================================================================

TEMPLATE_TEST_CASE("dot products: P.Pi = (N.p + d m) eps, Pi1.Pi2 = N1.N2", "[geometry][dot]", float, double) {
  using T = TestType;
  random_source<T> rng(1231);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5));
    const T m = rng.uniform(T(-3), T(3));
    const point<T> x{p, m};
    const plane<T> a{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    const plane<T> b{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    const dual_number<T> incidence = dot(embed(x), embed(a));
    const ld expected = wdot(wide(a.normal), wide(p)) + ld(a.offset) * m;
    CHECK(incidence.real == T(0));                                  // exactly: the real parts are orthogonal (O ⟂ pure N)
    CHECK(close(incidence.dual, T(expected), 8 * eps<T> * T(40)));  // terms of size ≤ |N||p| + |d||m| ≤ 40
    const dual_number<T> planes = dot(embed(a), embed(b));
    CHECK(close(planes.real, T(wdot(wide(a.normal), wide(b.normal))), 8 * eps<T> * T(12)));  // |N1||N2| ≤ 12
    CHECK(planes.dual == T(0));                                                              // the offsets pair with zero components
    // Unit normals: the real dot is the cosine of the dihedral angle.
    const vec3<T> u1 = rng.unit_vector(), u2 = rng.unit_vector();
    const T cosine = dot(embed(plane<T>{u1, a.offset}), embed(plane<T>{u2, b.offset})).real;
    CHECK(close(cosine, T(std::cos(std::atan2(wnorm(wcross(wide(u1), wide(u2))), wdot(wide(u1), wide(u2))))), 16 * eps<T>));  // cosine of unit vectors: a few roundings of O(1) values
  }
}

// =============================================================================================
// 1.3.2 planes
// =============================================================================================

TEMPLATE_TEST_CASE("incidence and signed distance of points and planes", "[geometry][plane]", float, double) {
  using T = TestType;
  random_source<T> rng(1321);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> n = rng.unit_vector();
    const T scale = rng.uniform(T(0.5), T(3));
    const vec3<T> foot = rng.vector(T(5));
    // The plane through `foot` with normal scale·n, built here: (scale n; −scale n·foot).
    const plane<T> p{scale * n, -scale * dot(n, foot)};
    const T s = rng.uniform(T(-4), T(4));
    const vec3<T> x = foot + s * n;     // at signed distance s (by construction)
    const T tol = 32 * eps<T> * T(12);  // roundings of coordinates ≤ |foot| + |s| ≤ 12
    CHECK(close(distance(point<T>::at(x), p), s, tol));
    CHECK(close(distance(p, point<T>::at(x)), s, tol));
    // Mass-points: divided by the mass as well; the sign of the plane flips the sign.
    const T m = rng.uniform(T(0.25), T(4)) * (i % 2 ? T(1) : T(-1));
    CHECK(close(distance(point<T>::with_mass(x, m), p), s, 2 * tol));
    CHECK(close(*try_distance(point<T>::at(x), plane<T>{-p.normal, -p.offset}), -s, tol));
    // on(): within the tolerance distance of the plane, and not beyond it.
    const T band = T(100) * tol;
    CHECK(on(point<T>::at(foot), p, band));
    CHECK(on(point<T>::with_mass(foot + T(0.5) * band * n, m), p, band));
    CHECK_FALSE(on(point<T>::at(foot + T(2) * band * n), p, band));
    CHECK_FALSE(on(point<T>::with_mass(foot - T(2) * band * n, m), p, band));
    // Points at infinity: on the plane iff the direction is parallel to it.
    const vec3<T> along = cross(n, rng.unit_vector());
    if (length(along) > T(0.1)) CHECK(on(point<T>::at_infinity(along), p));
    CHECK_FALSE(on(point<T>::at_infinity(n), p));
  }
  // Every point at infinity lies on the plane at infinity, no finite point does.
  CHECK(on(point<T>::at_infinity({T(1), T(2), T(3)}), plane<T>::at_infinity()));
  CHECK_FALSE(on(point<T>::at({T(1), T(2), T(3)}), plane<T>::at_infinity()));
  // Degenerate: plane with N = 0 or a point at infinity has no signed distance.
  const point<T> origin = point<T>::at(vec3<T>::zero());
  CHECK_FALSE(try_distance(origin, plane<T>::at_infinity()).has_value());
  CHECK_FALSE(try_distance(point<T>::at_infinity({T(1), T(0), T(0)}), plane<T>{{T(0), T(0), T(1)}, T(1)}).has_value());
  assertion_probe probe;
  CHECK(distance(origin, plane<T>::at_infinity()) == T(0));  // documented fallback
  CHECK(distance(point<T>::at_infinity({T(1), T(0), T(0)}), plane<T>{{T(0), T(0), T(1)}, T(1)}) == T(0));
  CHECK(probe.failures() == assertion_probe::expected(2));
}

TEMPLATE_TEST_CASE("plane through three points", "[geometry][plane][join]", float, double) {
  using T = TestType;
  random_source<T> rng(1322);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5)), q = rng.vector(T(5)), r = rng.vector(T(5));
    const plane<T> pl = join(point<T>::at(p), point<T>::at(q), point<T>::at(r));
    const wide_vec e1 = wide(q) - wide(p), e2 = wide(r) - wide(p);
    const wide_vec normal = wcross(e1, e2);
    const ld size = wnorm(e1) * wnorm(e2);
    // N = (q − p) × (r − p): compare with the long double cross product.
    CHECK(close(wide(pl.normal).x, normal.x, 16 * eps<T> * size));  // two roundings of the edges, two of the products
    CHECK(close(wide(pl.normal).y, normal.y, 16 * eps<T> * size));  // as for x
    CHECK(close(wide(pl.normal).z, normal.z, 16 * eps<T> * size));  // as for x
    // The three points lie on the plane: N·x + d = 0 evaluated in long double.
    for (const vec3<T>& x : {p, q, r})
      CHECK(std::fabs(wdot(wide(pl.normal), wide(x)) + pl.offset) <= 64 * eps<T> * size * T(9));  // |x| ≤ 9
    // Mass-points (general cofactor form): the same plane scaled by w1 w2 w3.
    const T w1 = rng.uniform(T(0.5), T(2)), w2 = -rng.uniform(T(0.5), T(2)), w3 = rng.uniform(T(0.5), T(2));
    const plane<T> weighted = join(point<T>::with_mass(p, w1), point<T>::with_mass(q, w2), point<T>::with_mass(r, w3));
    const T w = w1 * w2 * w3;
    const T tol = 64 * eps<T> * T(8) * T(100);  // cofactor terms |w|³|p||q| ≤ 8·75 cancel to N
    CHECK(close(weighted.normal, w * pl.normal, tol));
    CHECK(close(weighted.offset, w * pl.offset, tol * T(9)));
    // try_join succeeds for well-separated points.
    if (length(pl.normal) > T(0.1) * T(size)) CHECK(try_join(point<T>::at(p), point<T>::at(q), point<T>::at(r)).has_value());
    // Collinear points, rounded: r = p + s(q − p). The fast join gives N ≈ 0; try_join is empty.
    const T s = rng.uniform(T(-2), T(2));
    const vec3<T> on_line = p + s * (q - p);
    assertion_probe probe;  // rounding may make the result exactly zero: the asserted case
    const plane<T> flat = join(point<T>::at(p), point<T>::at(q), point<T>::at(on_line));
    CHECK(finite(flat));
    CHECK(length(flat.normal) <= 16 * eps<T> * T(100));  // rounding of on_line, ≤ 10·10
    CHECK_FALSE(try_join(point<T>::at(p), point<T>::at(q), point<T>::at(on_line)).has_value());
  }
  // Exactly collinear points (small integers): N = 0 and d = 0 exactly, never NaN.
  const point<T> a = point<T>::at({T(1), T(2), T(3)}), b = point<T>::at({T(2), T(3), T(4)}), c = point<T>::at({T(4), T(5), T(6)});
  {
    assertion_probe probe;  // exactly collinear: the fast join asserts (Goldman §1.3.2 "throw")
    CHECK(join(a, b, c) == plane<T>{vec3<T>::zero(), T(0)});
    CHECK(probe.failures() == assertion_probe::expected(1));
  }
  CHECK_FALSE(try_join(a, b, c).has_value());
  CHECK_FALSE(try_join(a, a, c).has_value());  // two coincident points
  // Three points at infinity in independent directions: the plane at infinity (N = 0, d = −det).
  const point<T> ex = point<T>::at_infinity(vec3<T>::unit_x()), ey = point<T>::at_infinity(vec3<T>::unit_y()),
                 ez = point<T>::at_infinity(vec3<T>::unit_z());
  CHECK(join(ex, ey, ez) == plane<T>{vec3<T>::zero(), T(-1)});
  CHECK(try_join(ex, ey, ez).has_value());
  // ... and in coplanar directions: no unique plane.
  CHECK_FALSE(try_join(ex, ey, point<T>::at_infinity({T(1), T(1), T(0)})).has_value());
  // Two directions and a finite point: the plane through the point spanned by the directions.
  const plane<T> spanned = join(ex, ey, point<T>::at({T(0), T(0), T(2)}));
  CHECK(spanned == plane<T>{{T(0), T(0), T(1)}, T(-2)});
  // The mass argument of try_join is not deduced from the tolerance (float and double both work).
  CHECK(try_join(a, b, point<T>::at({T(0), T(0), T(0)}), 1e-3).has_value());
}

TEMPLATE_TEST_CASE("plane through a line and a point", "[geometry][plane][join]", float, double) {
  using T = TestType;
  random_source<T> rng(1323);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> a = rng.vector(T(5)), b = rng.vector(T(5)), x = rng.vector(T(5));
    const line<T> l = line<T>::through(a, b);
    const plane<T> pl = join(l, point<T>::at(x));
    CHECK(pl == join(point<T>::at(x), l));
    // Spec 1.3.2: N = m + v × p, d = −m·p; the plane holds a, b, x (long double residuals).
    const ld size = wnorm(wide(b) - wide(a)) * T(10);  // |N| ≲ |v|·(|x| + |a|)
    for (const vec3<T>& y : {a, b, x, a + T(0.37) * (b - a)})
      CHECK(std::fabs(wdot(wide(pl.normal), wide(y)) + pl.offset) <= 64 * eps<T> * size * T(10));  // |N||y| ≲ |v|·10·10: residual of a dozen rounded products
    // Its normal is parallel to (b − a) × (x − a), same orientation as the 3-point join a, b, x.
    const plane<T> three = join(point<T>::at(a), point<T>::at(b), point<T>::at(x));
    const wide_vec c = wcross(wide(pl.normal), wide(three.normal));
    CHECK(wnorm(c) <= 64 * eps<T> * wnorm(wide(pl.normal)) * wnorm(wide(three.normal)) * T(50));  // parallel normals: roundings relative to both sizes, conditioned by the 50 of |a|·|b − a|
    CHECK(dot(pl.normal, three.normal) >= T(0));
    // A mass-point gives the same plane scaled by its mass.
    const T w = rng.uniform(T(0.5), T(2));
    CHECK(close(join(l, point<T>::with_mass(x, w)), plane<T>{w * pl.normal, w * pl.offset}, 64 * eps<T> * T(200)));  // mass scaling: one more rounding on terms of size |w|·|m| ≲ 200
    // A point at infinity u: the plane through L parallel to u.
    const vec3<T> u = rng.unit_vector();
    const plane<T> parallel = join(l, point<T>::at_infinity(u));
    CHECK(std::fabs(dot(parallel.normal, u)) <= 16 * eps<T> * T(10));                                  // N = v × u: N·u vanishes to the roundings of |v| ≤ 10
    CHECK(std::fabs(wdot(wide(parallel.normal), wide(a)) + parallel.offset) <= 64 * eps<T> * T(100));  // plane holds a: terms |N||a| ≲ 10·9
    // Degenerate: the point on the line gives N ≈ 0, d ≈ 0; try_join is empty.
    const vec3<T> y = a + rng.uniform(T(-2), T(2)) * (b - a);
    assertion_probe probe;  // rounding may make the result exactly zero: the asserted case
    const plane<T> none = join(l, point<T>::at(y));
    CHECK(finite(none));
    CHECK(length(none.normal) <= 32 * eps<T> * T(200));  // point on line: cancellation of terms of size ≲ 200 (|m|, |v||y|)
    CHECK_FALSE(try_join(l, point<T>::at(y)).has_value());
    CHECK_FALSE(try_join(point<T>::at(y), l).has_value());
    CHECK_FALSE(try_join(l, point<T>::at_infinity(b - a)).has_value());  // its own direction
    if (std::fabs(distance(point<T>::at(x), l)) > T(0.1)) CHECK(try_join(l, point<T>::at(x)).has_value());
  }
  // Exact: the z-axis shifted to x = 1, y = 0, and the point (0, 0, 5): the plane y = 0.
  const line<T> axis = line<T>::from_point_direction({T(1), T(0), T(0)}, vec3<T>::unit_z());
  const plane<T> xz = join(axis, point<T>::at({T(0), T(0), T(5)}));
  CHECK(xz.offset == T(0));
  CHECK(xz.normal.x == T(0));
  CHECK(xz.normal.z == T(0));
  CHECK(xz.normal.y != T(0));
  assertion_probe probe;  // a point exactly on the line: the fast join asserts
  CHECK(join(axis, point<T>::at({T(1), T(0), T(7)})) == plane<T>{vec3<T>::zero(), T(0)});
  CHECK(probe.failures() == assertion_probe::expected(1));
}

// =============================================================================================
// 1.3.3 lines
// =============================================================================================

TEMPLATE_TEST_CASE("line through two points, point on line, point-line distance", "[geometry][line]", float, double) {
  using T = TestType;
  random_source<T> rng(1331);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5)), q = rng.vector(T(5)), x = rng.vector(T(5));
    const line<T> l = join(point<T>::at(p), point<T>::at(q));
    // Plücker: v = q − p, m = p × q, and m = y × v for both points (long double).
    CHECK(l == line<T>::through(p, q));
    const ld size = T(50);                                                                        // |p||q|, |p||v| ≤ 75 · 10 / 1.5
    CHECK(wnorm(wcross(wide(p), wide(l.direction)) - wide(l.moment)) <= 16 * eps<T> * size * 2);  // m = p × v: roundings of terms |p||v|, |p||q| ≤ 150
    CHECK(wnorm(wcross(wide(q), wide(l.direction)) - wide(l.moment)) <= 16 * eps<T> * size * 2);  // as for p
    CHECK(std::fabs(dot(l.direction, l.moment)) <= 16 * eps<T> * size * 10);                      // v·m = 0
    // on(): points of the line, and points off it by more than the tolerance.
    const T s = rng.uniform(T(-2), T(2));
    const vec3<T> y = p + s * (q - p);
    const T tol = T(1000) * eps<T> * size;  // band well above the roundoff of m and y
    CHECK(on(point<T>::at(y), l, tol));
    CHECK(on(point<T>::with_mass(y, T(-2.5)), l, tol));
    const vec3<T> off = cross(q - p, rng.unit_vector());
    if (length(off) > T(0.5)) {
      const vec3<T> side = off / length(off);
      CHECK(on(point<T>::at(y + T(0.25) * tol * side), l, tol));
      CHECK_FALSE(on(point<T>::at(y + T(4) * tol * side), l, tol));
    }
    // Point-line distance against golden-section minimization over the parametrized line.
    const wide_vec v = wide(q) - wide(p);
    const ld v_length = wnorm(v);
    const ld brute = golden_distance(wide(p), v, wide(x), ld(-1000), ld(1000));
    const T dtol = 32 * eps<T> * T(100) / T(std::fmax(v_length, ld(1e-3)));  // (|x||v| + |p||q|)/|v|
    CHECK(close(distance(point<T>::at(x), l), T(brute), dtol));
    CHECK(close(distance(l, point<T>::at(x)), T(brute), dtol));
    CHECK(close(*try_distance(point<T>::with_mass(x, T(0.5)), l), T(brute), 2 * dtol));
    // Closest point to the origin v × m/|v|²: on the line, ⟂ v, and at the minimum over s of
    // |p + s v| (closed form s* = −p·v/|v|², long double).
    const point<T> c = closest_point_to_origin(l);
    CHECK(c.mass == T(1));
    const wide_vec expected = wide(p) - (wdot(wide(p), v) / wdot(v, v)) * v;
    const ld ctol = 32 * eps<T> * T(50) / std::fmax(v_length, ld(1e-3));  // v × m of size ≲ |v|·50, over |v|²
    CHECK(wnorm(wide(c.weighted_position) - expected) <= ctol);
    CHECK(close(length(c.weighted_position), T(golden_distance(wide(p), v, {0, 0, 0}, ld(-1000), ld(1000))), T(ctol)));
    // Points at infinity: on the line iff parallel to it.
    CHECK(on(point<T>::at_infinity(T(3) * (q - p)), l));
    if (length(off) > T(0.5)) CHECK_FALSE(on(point<T>::at_infinity(off), l));
  }
  // Degenerate joins: coincident points give all-zero (v, m); two directions give their line
  // at infinity; try_join is empty only in the first case.
  const point<T> a = point<T>::at({T(1), T(2), T(3)});
  {
    assertion_probe degenerate;  // join asserts on coincident points, then returns the zero line
    CHECK(join(a, a) == line<T>{vec3<T>::zero(), vec3<T>::zero()});
    CHECK(degenerate.failures() == assertion_probe::expected(1));
  }
  CHECK_FALSE(try_join(a, a).has_value());
  CHECK_FALSE(try_join(a, point<T>::with_mass({T(1), T(2), T(3)}, T(2))).has_value());  // same point, other mass
  const line<T> at_infinity = join(point<T>::at_infinity(vec3<T>::unit_x()), point<T>::at_infinity(vec3<T>::unit_y()));
  CHECK(at_infinity == line<T>{vec3<T>::zero(), vec3<T>::unit_z()});
  CHECK(try_join(point<T>::at_infinity(vec3<T>::unit_x()), point<T>::at_infinity(vec3<T>::unit_y())).has_value());
  // A finite point and a direction: the line through the point with that direction.
  CHECK(join(a, point<T>::at_infinity(vec3<T>::unit_z())) == line<T>::from_point_direction(a.weighted_position, vec3<T>::unit_z()));
  // The line at infinity of the planes z = const holds exactly the directions ⟂ z.
  CHECK(on(point<T>::at_infinity({T(1), T(1), T(0)}), at_infinity));
  CHECK_FALSE(on(point<T>::at_infinity({T(1), T(1), T(1)}), at_infinity));
  CHECK_FALSE(on(a, at_infinity));
  // Line with v = 0: no distance, no closest point.
  CHECK_FALSE(try_distance(a, at_infinity).has_value());
  CHECK_FALSE(try_distance(point<T>::at_infinity(vec3<T>::unit_x()), line<T>::through({T(0), T(0), T(0)}, {T(0), T(1), T(0)})).has_value());
  CHECK_FALSE(try_closest_point_to_origin(at_infinity).has_value());
  assertion_probe probe;
  CHECK(distance(a, at_infinity) == T(0));
  const point<T> fallback = closest_point_to_origin(at_infinity);
  CHECK(fallback == point<T>{vec3<T>::zero(), T(0)});  // homogeneous (v × m; |v|²), all zero
  CHECK(probe.failures() == assertion_probe::expected(2));
}

TEMPLATE_TEST_CASE("unit lines: L/|v|, L^2 = -1, lines at infinity cannot be normalized", "[geometry][line]", float, double) {
  using T = TestType;
  random_source<T> rng(1332);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> a = rng.vector(T(5)), b = rng.vector(T(5));
    const line<T> l = line<T>::through(a, b);
    const line<T> u = normalize(l);
    CHECK(close(length(u.direction), T(1), 4 * eps<T>));  // one rounding in the division, one in the length
    const ld inverse_length = 1 / wnorm(wide(l.direction));
    CHECK(close(u.moment, vec3<T>{T(l.moment.x * inverse_length), T(l.moment.y * inverse_length), T(l.moment.z * inverse_length)},
                4 * eps<T> * T(50)));  // one rounding per component of m (|m| ≤ 50)
    // L̂² = −1 with the dual-quaternion product (Goldman §1.3.3).
    const dual_quaternion<T> square = embed(u) * embed(u);
    CHECK(close(square, -dual_quaternion<T>::identity(), 16 * eps<T> * T(50)));  // v̂·m̂ ≈ 0 up to |m̂| ≤ 50 roundings
    CHECK(*try_normalize(l) == u);
  }
  const line<T> at_infinity{vec3<T>::zero(), {T(0), T(0), T(2)}};
  CHECK_FALSE(try_normalize(at_infinity).has_value());
  // Non-finite lines have no unit line: a NaN or ∞ anywhere (a NaN in the direction among
  // finite components once slipped past the power-of-two scale), or m/|v| beyond the range.
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  CHECK_FALSE(try_normalize(line<T>{{nan, T(1), T(2)}, vec3<T>::zero()}).has_value());
  CHECK_FALSE(try_normalize(line<T>{{T(1), nan, T(0)}, vec3<T>::zero()}).has_value());
  CHECK_FALSE(try_normalize(line<T>{{T(1), T(0), T(0)}, {T(0), inf, T(0)}}).has_value());
  CHECK_FALSE(try_normalize(line<T>{{std::numeric_limits<T>::denorm_min(), T(0), T(0)}, {T(0), std::numeric_limits<T>::max(), T(0)}}).has_value());
  CHECK_FALSE(try_normalize(plane<T>{{nan, T(1), T(0)}, T(0)}).has_value());
  assertion_probe probe;
  CHECK(normalize(at_infinity) == at_infinity);  // documented fallback: unchanged
  CHECK(probe.failures() == assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("dual angle theta + eps d: sign convention against the 2x2 closest-points system", "[geometry][line][dual_angle]", float, double) {
  using T = TestType;
  random_source<T> rng(1333);
  int commutator_checks = 0;
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p1 = rng.vector(T(5)), p2 = rng.vector(T(5));
    const T k1 = rng.uniform(T(0.5), T(2));
    const vec3<T> v1 = k1 * rng.unit_vector();
    const T k2 = rng.uniform(T(0.5), T(2));
    const vec3<T> v2 = k2 * rng.unit_vector();
    const line<T> l1 = line<T>::from_point_direction(p1, v1), l2 = line<T>::from_point_direction(p2, v2);
    const closest_pair c = closest_points(wide(p1), wide(v1), wide(p2), wide(v2));
    const wide_vec n_raw = wcross(wide(v1), wide(v2));
    const ld sine = wnorm(n_raw) / (wnorm(wide(v1)) * wnorm(wide(v2)));
    const wide_vec n = (1 / wnorm(n_raw)) * n_raw;
    const ld d_true = wdot(c.c2 - c.c1, n);
    const ld theta_true = std::acos(std::fmax(ld(-1), std::fmin(ld(1), wdot(wide(v1), wide(v2)) / (wnorm(wide(v1)) * wnorm(wide(v2))))));
    REQUIRE(sine > ld(1e-3));  // the seed gives no near-parallel pair; tolerances below scale with 1/sin θ
    const auto angle = try_dual_angle(l1, l2);
    REQUIRE(angle.has_value());
    CHECK(*angle == dual_angle(l1, l2));
    // θ: atan2 of well-conditioned quantities; acos's own error near 0, π is ε/sin θ.
    CHECK(close(angle->real, T(theta_true), T(32 * eps<T> / sine)));
    // d: the moments are rounded (ε|p||v|) and divided by |v1 × v2|.
    const T dtol = T(64 * eps<T> * T(20) / sine);
    CHECK(close(angle->dual, T(d_true), dtol));
    CHECK(close(distance(l1, l2), T(std::fabs(d_true)), dtol));
    // Unit lines: L̂1·L̂2 = cos(θ + ε d) = cos θ − d sin θ ε (dual-quaternion dot product).
    const line<T> u1 = normalize(l1), u2 = normalize(l2);
    const dual_number<T> cosine = dot(embed(u1), embed(u2));
    CHECK(close(cosine, cos(dual_number<T>{T(theta_true), T(d_true)}), T(64 * eps<T> * T(20) / sine)));  // ε part: −d sin θ, with d's conditioning 1/sin θ
    CHECK(close(reciprocal_product(u1, u2), T(-d_true * std::sin(theta_true)), 64 * eps<T> * T(20)));    // recip of the unit lines: products of size ≤ 20
    // (L̂1 L̂2 − L̂2 L̂1)/2 = sin(θ̂) N̂, N̂ the unit common perpendicular through the foot on L1.
    // Only on well-conditioned pairs: the feet solve a system of condition 1/sin²θ.
    if (sine > ld(0.2)) {
      ++commutator_checks;
      const dual_quaternion<T> commutator = T(0.5) * (embed(u1) * embed(u2) - embed(u2) * embed(u1));
      const wide_vec foot_moment = wcross(c.c1, n);
      const line<T> perpendicular{{T(n.x), T(n.y), T(n.z)}, {T(foot_moment.x), T(foot_moment.y), T(foot_moment.z)}};
      const dual_quaternion<T> expected = sin(dual_number<T>{T(theta_true), T(d_true)}) * embed(perpendicular);
      CHECK(close(commutator, expected, 64 * eps<T> * T(100)));  // |c1| up to ~5/sin²θ ≤ 125
    }
    // Coplanar lines (through the foot c1): reciprocal product 0 (relative), θ̂ has d = 0.
    const line<T> meeting = line<T>::from_point_direction({T(c.c1.x), T(c.c1.y), T(c.c1.z)}, rng.unit_vector());
    CHECK(std::fabs(reciprocal_product(l1, meeting)) <= T(64 * eps<T> * T(50) / sine));  // coplanar: cancellation of terms ≤ 50, relative to the rounding of c1 (1/sin θ)
  }
  CHECK(commutator_checks > random_cases / 2);
}

TEMPLATE_TEST_CASE("parallel lines: no dual angle, distance from a point of L2 to L1", "[geometry][line][dual_angle]", float, double) {
  using T = TestType;
  random_source<T> rng(1334);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5)), v = rng.unit_vector();
    const vec3<T> w = cross(v, rng.unit_vector());
    if (length(w) < T(0.1)) continue;
    const T gap = rng.uniform(T(0.1), T(4));
    const vec3<T> offset = gap * (w / length(w));  // ⟂ v, length gap
    const line<T> l1 = line<T>::from_point_direction(p, v);
    // The same direction exactly, scaled by 2, and reversed: all parallel.
    for (const T k : {T(1), T(2), T(-1)}) {
      const line<T> l2 = line<T>::from_point_direction(p + offset + rng.uniform(T(-3), T(3)) * v, k * v);
      CHECK_FALSE(try_dual_angle(l1, l2).has_value());
      CHECK(close(distance(l1, l2), gap, 64 * eps<T> * T(20)));             // coordinates ≤ 20 rounded a few times
      CHECK(close(distance(l2, l1), gap, 64 * eps<T> * T(20)));             // as for distance(l1, l2)
      CHECK(std::fabs(reciprocal_product(l1, l2)) <= 64 * eps<T> * T(40));  // coplanar
    }
    // Rounded parallel direction (3v): within the default tolerance, still parallel.
    CHECK_FALSE(try_dual_angle(l1, line<T>::from_point_direction(p + offset, T(3) * v)).has_value());
  }
  // Documented fallbacks of the fast dual_angle: {θ, distance} for parallel lines.
  const line<T> x_axis = line<T>::from_point_direction(vec3<T>::zero(), vec3<T>::unit_x());
  const line<T> shifted = line<T>::from_point_direction({T(0), T(2), T(0)}, vec3<T>::unit_x());
  const line<T> reversed = line<T>::from_point_direction({T(0), T(0), T(3)}, -vec3<T>::unit_x());
  const line<T> at_infinity{vec3<T>::zero(), vec3<T>::unit_z()};
  {
    assertion_probe probe;
    CHECK(dual_angle(x_axis, shifted) == dual_number<T>{T(0), T(2)});
    CHECK(close(dual_angle(x_axis, reversed), dual_number<T>{pi<T>, T(3)}, 4 * eps<T> * T(4)));  // π rounded, distance from exact integers
    CHECK(dual_angle(x_axis, at_infinity) == dual_number<T>{T(0), T(0)});
    CHECK(probe.failures() == assertion_probe::expected(3));
  }
  CHECK_FALSE(try_dual_angle(x_axis, at_infinity).has_value());
  CHECK_FALSE(try_dual_angle(at_infinity, x_axis).has_value());
  CHECK_FALSE(try_distance(x_axis, at_infinity).has_value());
  {
    assertion_probe probe;
    CHECK(distance(at_infinity, x_axis) == T(0));
    CHECK(probe.failures() == assertion_probe::expected(1));
  }
  // The dual-angle sign on an exact pair: x-axis, and the y-direction line at height h = 2:
  // n = x × y = z, so d = +2; swapping the lines flips n and keeps d = +2.
  const line<T> above = line<T>::from_point_direction({T(0), T(0), T(2)}, vec3<T>::unit_y());
  const dual_number<T> exact = dual_angle(x_axis, above);
  CHECK(close(exact.real, pi<T> / 2, 2 * eps<T>));  // atan2(1, 0): π/2 correctly rounded
  CHECK(exact.dual == T(2));
  CHECK(dual_angle(above, x_axis).dual == T(2));
  const line<T> below = line<T>::from_point_direction({T(0), T(0), T(-2)}, vec3<T>::unit_y());
  CHECK(dual_angle(x_axis, below).dual == T(-2));
}

TEMPLATE_TEST_CASE("distances and dual angles are invariant under rigid motions", "[geometry][invariance]", float, double) {
  using T = TestType;
  random_source<T> rng(1335);
  for (int i = 0; i < random_cases; ++i) {
    const rigid<T> motion = rigid<T>::random(rng);
    const point<T> x = rng.any_point(), y = rng.any_point();
    const plane<T> p = rng.any_plane();
    const line<T> l1 = rng.any_line(), l2 = rng.any_line();
    // Sizes: coordinates ≤ 5√3 + |t| ≤ 18 after the motion; a few dozen roundings.
    const T tol = 64 * eps<T> * T(18);
    CHECK(close(distance(motion(x), motion(y)), distance(x, y), tol));
    CHECK(close(distance(motion(x), motion(p)), distance(x, p), tol));
    CHECK(close(distance(motion(x), motion(l1)), distance(x, l1), tol * T(2)));
    const T sine = length(cross(l1.direction, l2.direction));
    if (sine > T(1e-2)) {
      const dual_number<T> before = dual_angle(l1, l2), after = dual_angle(motion(l1), motion(l2));
      CHECK(close(after.real, before.real, T(16) * eps<T> / sine));     // θ: atan2 of rotated vectors, conditioned by 1/sin θ
      CHECK(close(after.dual, before.dual, T(2) * tol * T(2) / sine));  // moments of size 18 over |v1 × v2|
      CHECK(close(distance(motion(l1), motion(l2)), distance(l1, l2), T(2) * tol * T(2) / sine));
    }
    // Incidence is preserved too: the moved point on the moved line and plane.
    const vec3<T> on_line = affine(closest_point_to_origin(l1)) + rng.uniform(T(-3), T(3)) * l1.direction;
    CHECK(on(motion(point<T>::at(on_line)), motion(l1), tol * T(4)));
    const line<T> in_plane = intersect(p, rng.any_plane());
    if (length(in_plane.direction) > T(0.1)) CHECK(on(motion(in_plane), motion(p), tol * T(40)));  // moment up to 5/sin
  }
}

TEMPLATE_TEST_CASE("line in plane: on(line, plane)", "[geometry][line][plane]", float, double) {
  using T = TestType;
  random_source<T> rng(1336);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> n = rng.unit_vector(), foot = rng.vector(T(5));
    const plane<T> p = plane<T>::from_point_normal(foot, n);
    const vec3<T> along = cross(n, rng.unit_vector());
    if (length(along) < T(0.1)) continue;
    const line<T> inside = line<T>::from_point_direction(foot, along);
    const T tol = T(1000) * eps<T> * T(10);  // a band far above the roundoff of coordinates ≤ 10
    CHECK(on(inside, p, tol));
    CHECK_FALSE(on(line<T>::from_point_direction(foot + T(4) * tol * n, along), p, tol));  // parallel, off by 4 tol
    CHECK(on(line<T>::from_point_direction(foot + T(0.25) * tol * n, along), p, tol));
    CHECK_FALSE(on(line<T>::from_point_direction(foot, along + T(0.5) * n), p, tol));  // crosses the plane at foot
  }
  // Lines at infinity: (0, m) lies in every plane with normal ∥ m, and in the plane at infinity.
  const line<T> horizon{vec3<T>::zero(), vec3<T>::unit_z()};
  CHECK(on(horizon, plane<T>{{T(0), T(0), T(3)}, T(7)}));
  CHECK_FALSE(on(horizon, plane<T>{{T(0), T(1), T(0)}, T(7)}));
  CHECK(on(horizon, plane<T>::at_infinity()));
  CHECK_FALSE(on(line<T>::from_point_direction(vec3<T>::zero(), vec3<T>::unit_x()), plane<T>::at_infinity()));
}

// =============================================================================================
// 1.3.3 dual Plücker coordinates: intersections
// =============================================================================================

TEMPLATE_TEST_CASE("line of two planes = vector part of Pi1 conj(Pi2), it lies on both planes", "[geometry][intersect]", float, double) {
  using T = TestType;
  random_source<T> rng(1337);
  for (int i = 0; i < random_cases; ++i) {
    const plane<T> a{rng.vector(T(2)), rng.uniform(T(-5), T(5))}, b{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    const line<T> l = intersect(a, b);
    // Spec 1.3.3: the vector part of Π1 Π̄2 (dual-quaternion product), and (Π1Π̄2 − Π2Π̄1)/2.
    const dual_quaternion<T> product = embed(a) * dual_conjugate(embed(b));
    const T tol = 8 * eps<T> * T(40);  // products of |N| ≤ 3.5 and |d| ≤ 5
    CHECK(close(product.real.vector(), l.direction, tol));
    CHECK(close(product.dual.vector(), l.moment, tol));
    const dual_quaternion<T> commutator = T(0.5) * (product - embed(b) * dual_conjugate(embed(a)));
    CHECK(close(commutator, embed(l), tol));
    // Plain vec3 geometry: the point x0 on both planes nearest O solves
    // [N1; N2; N1 × N2] x = [−d1; −d2; 0]; the line holds x0 and x0 + v (Plücker: m = x × v).
    const wide_vec v = wcross(wide(a.normal), wide(b.normal));
    if (wnorm(v) < ld(1e-2)) continue;  // nearly parallel: see the degenerate test below
    const wide_vec x0 = solve3(wide(a.normal), wide(b.normal), v, {-ld(a.offset), -ld(b.offset), 0});
    CHECK(std::fabs(wdot(wide(a.normal), x0) + a.offset) <= ld(1e-12));  // the reference itself
    for (const ld s : {ld(0), ld(1.5)}) {
      const wide_vec x = x0 + s * v;
      const ld size = (wnorm(x) + 1) * wnorm(v) * 4;
      CHECK(wnorm(wcross(x, wide(l.direction)) - wide(l.moment)) <= 64 * eps<T> * size);  // Plücker residual: |x||v| products rounded in the library's outputs
    }
    const point<T> foot = closest_point_to_origin(l);
    CHECK(close(wide(foot.weighted_position).x, x0.x, 64 * eps<T> * T(40) / wnorm(v)));  // x0 = v × m/|v|²: moments of size ≤ 40, divided by |v|
    CHECK(close(wide(foot.weighted_position).y, x0.y, 64 * eps<T> * T(40) / wnorm(v)));  // as for x
    CHECK(close(wide(foot.weighted_position).z, x0.z, 64 * eps<T> * T(40) / wnorm(v)));  // as for x
    CHECK(on(l, a, T(64 * eps<T> * T(40) / wnorm(v))));                                  // the same bound as a distance
    CHECK(on(l, b, T(64 * eps<T> * T(40) / wnorm(v))));                                  // the same bound as a distance
  }
  // Parallel planes: a line at infinity (v = 0, m ∥ N); coincident planes: all zero.
  const plane<T> p{{T(1), T(2), T(2)}, T(3)};
  const line<T> parallel = intersect(p, plane<T>{T(2) * p.normal, T(-5)});
  CHECK(parallel.direction == vec3<T>::zero());
  CHECK(parallel.moment == T(11) * p.normal);  // d1 N2 − d2 N1 = 6N + 5N
  CHECK(intersect(p, plane<T>{T(2) * p.normal, T(2) * p.offset}) == line<T>{vec3<T>::zero(), vec3<T>::zero()});
  CHECK_FALSE(try_normalize(parallel).has_value());
}

TEMPLATE_TEST_CASE("line-plane meet (N.v) O + eps (N x m - d v)", "[geometry][intersect]", float, double) {
  using T = TestType;
  random_source<T> rng(1338);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<T> p = rng.vector(T(5)), v = rng.vector(T(2));
    const plane<T> pl{rng.unit_vector(), rng.uniform(T(-5), T(5))};
    const line<T> l = line<T>::from_point_direction(p, v);
    const point<T> x = intersect(l, pl);
    CHECK(x == intersect(pl, l));
    CHECK(finite(x));
    // Reference: p + s v with s = −(N·p + d)/(N·v), long double. Compared homogeneously,
    // x̃ = w x_ref, so that the tolerance does not blow up when N·v is small.
    const ld nv = wdot(wide(pl.normal), wide(v));
    CHECK(close(x.mass, T(nv), 8 * eps<T> * T(4)));  // N·v: three products of size ≤ 4
    if (std::fabs(nv) < ld(1e-3)) continue;
    const ld s = -(wdot(wide(pl.normal), wide(p)) + pl.offset) / nv;
    const wide_vec reference = wide(p) + s * wide(v);
    const ld size = wnorm(wide(v)) * (wnorm(wide(p)) + std::fabs(ld(pl.offset)) + wnorm(reference));
    CHECK(wnorm(wide(x.weighted_position) - ld(x.mass) * reference) <= 32 * eps<T> * size);  // homogeneous: roundings of N × m, d v and (N·v) x_ref
    // It lies on the plane and on the line (plain vec3 arithmetic, homogeneous).
    CHECK(std::fabs(wdot(wide(pl.normal), wide(x.weighted_position)) + pl.offset * ld(x.mass)) <= 32 * eps<T> * size);              // as above
    CHECK(wnorm(wcross(wide(x.weighted_position), wide(l.direction)) - ld(x.mass) * wide(l.moment)) <= 64 * eps<T> * size * T(4));  // as above, times |v| ≤ 4
  }
  // Line ∥ plane (exact): mass 0, the direction of the line; line in the plane: all zero.
  const plane<T> z3{{T(0), T(0), T(1)}, T(-3)};
  const line<T> level = line<T>::from_point_direction({T(1), T(2), T(3)}, {T(1), T(-1), T(0)});  // in z = 3
  CHECK(intersect(level, z3) == point<T>{vec3<T>::zero(), T(0)});
  CHECK(on(level, z3));
  const line<T> above = line<T>::from_point_direction({T(1), T(2), T(5)}, {T(1), T(-1), T(0)});  // in z = 5
  const point<T> at_infinity = intersect(above, z3);
  CHECK(at_infinity.mass == T(0));
  CHECK(length(cross(at_infinity.weighted_position, above.direction)) == T(0));
  CHECK(length(at_infinity.weighted_position) > T(0));
  CHECK_FALSE(try_affine(at_infinity).has_value());
  CHECK_FALSE(on(above, z3));
  // Rounded parallel direction: mass within roundoff of 0, no NaN.
  random_source<T> r2(13381);
  for (int i = 0; i < 100; ++i) {
    const plane<T> pl{r2.unit_vector(), r2.uniform(T(-5), T(5))};
    const vec3<T> along = cross(pl.normal, r2.unit_vector());
    const point<T> x = intersect(line<T>::from_point_direction(r2.vector(T(5)), along), pl);
    CHECK(finite(x));
    CHECK(std::fabs(x.mass) <= 8 * eps<T>);  // N·(N × u): cancels to a few roundings of unit values
  }
}

TEMPLATE_TEST_CASE("meet of three planes: mass det[N1 N2 N3]", "[geometry][intersect]", float, double) {
  using T = TestType;
  random_source<T> rng(1339);
  int well_conditioned = 0;
  for (int i = 0; i < random_cases; ++i) {
    const plane<T> a = rng.any_plane(), b = rng.any_plane(), c = rng.any_plane();
    const point<T> x = intersect(a, b, c);
    CHECK(finite(x));
    const ld det = wdot(wide(a.normal), wcross(wide(b.normal), wide(c.normal)));
    CHECK(close(x.mass, T(det), 8 * eps<T>));  // unit normals: a triple product of unit vectors
    // Lies on all three planes (homogeneous residual N·x̃ + d w, plain arithmetic).
    const ld size = wnorm(wide(x.weighted_position)) + 5;
    for (const plane<T>& p : {a, b, c})
      CHECK(std::fabs(wdot(wide(p.normal), wide(x.weighted_position)) + p.offset * ld(x.mass)) <= 32 * eps<T> * size);  // terms d_i N_j × N_k and N_i·x̃ rounded
    // Against Gaussian elimination on [N1; N2; N3] x = −d.
    if (std::fabs(det) < ld(0.05)) continue;
    ++well_conditioned;
    const wide_vec reference = solve3(wide(a.normal), wide(b.normal), wide(c.normal), {-ld(a.offset), -ld(b.offset), -ld(c.offset)});
    CHECK(wnorm(wide(x.weighted_position) - ld(x.mass) * reference) <= 32 * eps<T> * (5 + wnorm(reference)));  // the same terms, with the reference solution of size |reference|
    const vec3<T> y = affine(x);
    CHECK(on(point<T>::at(y), a, T(64 * eps<T> * T(5) / std::fabs(det))));  // |x| ≤ 15/|det|
  }
  CHECK(well_conditioned > random_cases / 2);
  // Not in general position. Two parallel planes (exact integers): mass 0, the direction of
  // the other intersection lines; a pencil through one line: all zero; prism: the common direction.
  const plane<T> p1{{T(1), T(2), T(2)}, T(1)}, p2{{T(2), T(4), T(4)}, T(-3)}, p3{{T(0), T(1), T(-3)}, T(2)};
  const point<T> parallel = intersect(p1, p2, p3);
  CHECK(parallel.mass == T(0));
  CHECK(length(cross(parallel.weighted_position, cross(p1.normal, p3.normal))) == T(0));
  CHECK(length(parallel.weighted_position) > T(0));
  const plane<T> x0{vec3<T>::unit_x(), T(0)}, y0{vec3<T>::unit_y(), T(0)};
  CHECK(intersect(x0, y0, plane<T>{{T(1), T(1), T(0)}, T(0)}) == point<T>{vec3<T>::zero(), T(0)});
  CHECK(intersect(x0, y0, plane<T>{{T(1), T(1), T(0)}, T(-1)}) == point<T>{vec3<T>::unit_z(), T(0)});
  // General position, exact: x = 1, y = 2, z = 3.
  const point<T> corner = intersect(plane<T>{vec3<T>::unit_x(), T(-1)}, plane<T>{vec3<T>::unit_y(), T(-2)}, plane<T>{vec3<T>::unit_z(), T(-3)});
  CHECK(corner == point<T>{{T(1), T(2), T(3)}, T(1)});
}

// =============================================================================================
// 1.3.4 duality
// =============================================================================================

TEMPLATE_TEST_CASE("duality swaps points and planes, (v, m) <-> (m, v), preserves incidence", "[geometry][duality]", float, double) {
  using T = TestType;
  random_source<T> rng(1341);
  for (int i = 0; i < random_cases; ++i) {
    const point<T> x{rng.vector(T(5)), rng.uniform(T(-3), T(3))};
    const plane<T> p{rng.vector(T(2)), rng.uniform(T(-5), T(5))};
    const line<T> l = rng.any_line();
    // Typed D agrees with D(q0 + ε q1) = q1 + ε q0 on the embeddings, and is an involution.
    CHECK(dual_of(x) == extract_plane(dual_of(embed(x))));
    CHECK(dual_of(p) == extract_point(dual_of(embed(p))));
    CHECK(dual_of(l) == extract_line(dual_of(embed(l))));
    CHECK(embed(dual_of(x)) == dual_of(embed(x)));
    CHECK(embed(dual_of(p)) == dual_of(embed(p)));
    CHECK(embed(dual_of(l)) == dual_of(embed(l)));
    CHECK(dual_of(dual_of(x)) == x);
    CHECK(dual_of(dual_of(p)) == p);
    CHECK(dual_of(dual_of(l)) == l);
    // D(Π)·D(P) = P·Π (dual-quaternion dot products).
    CHECK(close(dot(embed(dual_of(p)), embed(dual_of(x))), dot(embed(x), embed(p)), 4 * eps<T> * T(40)));  // same products summed in another order, size ≤ 40
    // The polar plane of O + ε q is q·x + 1 = 0.
    const vec3<T> q = rng.vector(T(5));
    CHECK(dual_of(point<T>::at(q)) == plane<T>{q, T(1)});
    // Incidence predicates: y on Π ⟺ D(Π) on D(y); y on L ⟺ D(L) in D(y).
    const vec3<T> n = rng.unit_vector();
    const plane<T> through = plane<T>::from_point_normal(q, n);
    CHECK(on(point<T>::at(q), through, 64 * eps<T> * T(10)));                    // plane built through q: roundings of |n||q| ≤ 10
    CHECK(on(dual_of(through), dual_of(point<T>::at(q)), 64 * eps<T> * T(10)));  // the same residual, dualized
    CHECK_FALSE(on(dual_of(plane<T>{n, through.offset + T(1)}), dual_of(point<T>::at(q)), T(0.01)));
    const vec3<T> y = affine(closest_point_to_origin(l)) + rng.uniform(T(-3), T(3)) * l.direction;
    CHECK(on(point<T>::at(y), l, 64 * eps<T> * T(10)));                    // y on l: roundings of |y||v| ≤ 10
    CHECK(on(dual_of(l), dual_of(point<T>::at(y)), 64 * eps<T> * T(10)));  // the same residual, dualized
    const vec3<T> away = y + T(0.5) * cross(l.direction, rng.unit_vector());
    // The meet of D(L) and D(y) is exactly the point-line residual (y × v − m; y·m): zero iff
    // y is on L. (The predicates' tolerances do not carry over: the polarity maps a point at
    // distance r to a plane at distance 1/r, so "clearly off" is not preserved by D.)
    const point<T> residual = intersect(dual_of(l), dual_of(point<T>::at(away)));
    CHECK(residual == point<T>{cross(away, l.direction) - l.moment, dot(away, l.moment)});
    if (distance(point<T>::at(away), l) > T(0.1)) {
      CHECK_FALSE(on(point<T>::at(away), l, T(0.01)));
      CHECK(length(residual.weighted_position) > T(0.1) * length(l.direction));  // |y × v − m| = |v|·distance
    }
    // D commutes with a rotation about O (vector forms, Goldman §1.3.4) ...
    rigid<T> rotation = rigid<T>::random(rng);
    rotation.t = vec3<T>::zero();
    CHECK(close(dual_of(rotation(x)), rotation(dual_of(x)), 8 * eps<T> * T(10)));  // rotation of a vector ≤ 10, one matrix product
    CHECK(close(dual_of(rotation(l)), rotation(dual_of(l)), 8 * eps<T> * T(10)));  // as for points
    // ... and not with a translation (the origin of perspective).
    rigid<T> shift{glm::mat<3, 3, T, glm::defaultp>(T(1)), rng.unit_vector()};
    CHECK_FALSE(close(dual_of(shift(point<T>::at(q))), shift(dual_of(point<T>::at(q))), T(0.1)));
  }
  // Special elements: the origin ↔ the plane at infinity; a plane through O ↦ a direction.
  CHECK(dual_of(point<T>::at(vec3<T>::zero())) == plane<T>::at_infinity());
  CHECK(dual_of(plane<T>::at_infinity()) == point<T>::at(vec3<T>::zero()));
  CHECK(dual_of(plane<T>{{T(1), T(2), T(3)}, T(0)}).is_at_infinity());
  CHECK(dual_of(plane<T>{{T(2), T(4), T(6)}, T(2)}) == point<T>{{T(2), T(4), T(6)}, T(2)});  // the point (1, 2, 3)
  // A line through O becomes a line at infinity.
  CHECK(dual_of(line<T>::from_point_direction(vec3<T>::zero(), vec3<T>::unit_x())).direction == vec3<T>::zero());
}

TEMPLATE_TEST_CASE("join of two points = D(line of the planes D P1, D P2)", "[geometry][duality][join]", float, double) {
  using T = TestType;
  random_source<T> rng(1342);
  for (int i = 0; i < random_cases; ++i) {
    const point<T> a{rng.vector(T(5)), rng.uniform(T(-3), T(3))}, b{rng.vector(T(5)), rng.uniform(T(-3), T(3))};
    const line<T> l = join(a, b);
    // The typed route, exactly: the same products in the same order.
    CHECK(l == dual_of(intersect(dual_of(a), dual_of(b))));
    // The dual-quaternion route: D of the vector part of D(P1) conj(D(P2)).
    const dual_quaternion<T> pa = dual_of(embed(a)), pb = dual_of(embed(b));
    const dual_quaternion<T> meet = T(0.5) * (pa * dual_conjugate(pb) - pb * dual_conjugate(pa));
    CHECK(close(extract_line(dual_of(meet)), l, 8 * eps<T> * T(80)));  // products of size ≤ 25·3
    CHECK(close(meet.real.w, T(0), 8 * eps<T> * T(80)));               // scalar parts cancel: products ≤ 80
    CHECK(close(meet.dual.w, T(0), 8 * eps<T> * T(80)));               // as for the real part
    // Unit masses: Plücker line p → q.
    const vec3<T> p = rng.vector(T(5)), q = rng.vector(T(5));
    CHECK(join(point<T>::at(p), point<T>::at(q)) == line<T>{q - p, cross(p, q)});
    // Mass-points: the line of the affine points, scaled by w1 w2.
    if (std::fabs(a.mass) > T(0.25) && std::fabs(b.mass) > T(0.25)) {
      const line<T> affine_line = join(point<T>::at(affine(a)), point<T>::at(affine(b)));
      const T w = a.mass * b.mass;
      CHECK(close(l, line<T>{w * affine_line.direction, w * affine_line.moment}, 64 * eps<T> * T(400)));  // |p/m| ≤ 35
    }
  }
}

// The example of docs/geometry.md, with its stated values.
TEST_CASE("docs/geometry.md example", "[geometry][docs]") {
  const plane<double> floor{{0, 0, 1}, 0}, wall{{1, 0, 0}, -2};
  const line<double> corner = intersect(floor, wall);  // the line x = 2, z = 0
  CHECK(corner == line<double>::from_point_direction({2, 0, 0}, {0, 1, 0}));
  const point<double> p = point<double>::at({0, 3, 1});
  const plane<double> through = join(corner, p);
  CHECK(on(p, through));
  CHECK(on(corner, through));
  CHECK(distance(p, floor) == 1.0);
  CHECK(close(distance(p, corner), std::sqrt(5.0), 4 * eps<double>));
  const line<double> ray = join(p, point<double>::at({4, 3, -1}));
  const point<double> hit = intersect(ray, floor);
  const auto x = try_affine(hit);
  REQUIRE(x.has_value());
  CHECK(*x == vec3<double>{2, 3, 0});
  const dual_number<double> angle = dual_angle(corner, ray);  // the ray meets the corner: d = 0
  CHECK(close(angle, dual_number<double>{pi<double> / 2, 0}, 4 * eps<double>));
}

// Fixed values printed by the project's Python reference (tests/reference/dualq_reference.py:
// line_dual_angle, dist_lines, meet_line_plane, plane_line_point, meet_three_planes,
// dist_point_line, plane_point_signed_dist) for the inputs below.
TEMPLATE_TEST_CASE("values from the Python reference", "[geometry][reference]", float, double) {
  using T = TestType;
  const T tol = 64 * eps<T> * T(10);  // inputs like 0.3 are rounded to T; values of size ≤ 10
  const line<T> l1 = line<T>::from_point_direction({T(1), T(2), T(3)}, {T(0.3), T(-0.5), T(0.8)});
  const line<T> l2 = line<T>::from_point_direction({T(-2), T(0.5), T(1)}, {T(0.9), T(0.1), T(-0.4)});
  const dual_number<T> angle = dual_angle(l1, l2);
  CHECK(close(angle.real, T(1.6730150584308112), tol));
  CHECK(close(angle.dual, T(-2.6464670560556534), tol));
  CHECK(close(distance(l1, l2), T(2.6464670560556534), tol));
  const plane<T> pl{{T(0.2), T(-0.7), T(0.4)}, T(1.3)};
  CHECK(close(intersect(l1, pl), point<T>{{T(0.34), T(2.11), T(1.15)}, T(0.73)}, tol));
  const point<T> x = point<T>::at({T(0.5), T(-1), T(2)});
  CHECK(close(join(l1, x), plane<T>{{T(2.9), T(-0.1), T(-1.15)}, T(0.75)}, tol));
  CHECK(close(intersect(pl, plane<T>{{T(1), T(0.5), T(-0.25)}, T(-2)}, plane<T>{{T(-0.3), T(0.6), T(0.9)}, T(0.75)}),
              point<T>{{T(0.97875), T(1.335), T(-1.395)}, T(0.9975)}, tol));
  CHECK(close(distance(x, l1), T(3.1529869220490347), tol));
  CHECK(close(distance(x, pl), T(3.4911897394873073), tol));
  // Three planes, two of them parallel (Python reference: mass 0, position (40, −15, −5)).
  CHECK(intersect(plane<T>{{T(1), T(2), T(2)}, T(1)}, plane<T>{{T(2), T(4), T(4)}, T(-3)}, plane<T>{{T(0), T(1), T(-3)}, T(2)}) ==
        point<T>{{T(40), T(-15), T(-5)}, T(0)});
}

TEMPLATE_TEST_CASE("normalize(plane): unit normal, same plane, also for subnormal and huge normals", "[geometry][plane]", float, double) {
  using T = TestType;
  random_source<T> rng(1399);
  for (int i = 0; i < random_cases; ++i) {
    const plane<T> p{rng.vector(T(5)), rng.uniform(T(-5), T(5))};
    if (length(p.normal) < T(0.1)) continue;
    const plane<T> u = normalize(p);
    CHECK(std::fabs(length(u.normal) - T(1)) <= 4 * eps<T>);  // one normalization
    // The same points: a point on p (the foot of O) is on u, and u's orientation is p's.
    const vec3<T> on_p = (-p.offset / length_squared(p.normal)) * p.normal;
    CHECK(std::fabs(dot(u.normal, on_p) + u.offset) <= 64 * eps<T> * T(10));  // |N̂||x| ≲ 50
    CHECK(dot(u.normal, p.normal) > T(0));
  }
  const T tiny = std::numeric_limits<T>::denorm_min(), huge = std::numeric_limits<T>::max() / T(2);
  CHECK(close(normalize(plane<T>{{T(3) * tiny, T(4) * tiny, T(0)}, T(0)}).normal, vec3<T>{T(0.6), T(0.8), T(0)}, 2 * eps<T>));
  CHECK(close(normalize(plane<T>{{huge, T(0), T(0)}, -huge}), plane<T>{{T(1), T(0), T(0)}, T(-1)}, 2 * eps<T>));
  CHECK_FALSE(try_normalize(plane<T>::at_infinity()).has_value());
  CHECK_FALSE(try_normalize(plane<T>{{tiny, T(0), T(0)}, huge}).has_value());  // d/|N| overflows
  assertion_probe probe;
  CHECK(normalize(plane<T>::at_infinity()) == plane<T>::at_infinity());
  CHECK(probe.failures() == assertion_probe::expected(1));
}

TEMPLATE_TEST_CASE("point-line distance of a negative-mass point equals the unit-mass distance",
                   "[geometry][line]", float, double) {
  // Direct geometry: the x axis and the point (0, 4, 0) are 4 apart. A mass-point (m p; m) is
  // the same affine point for every m ≠ 0, so with m = −1 and m = −2.5 the distance is still 4
  // and non-negative (|p × v − m w|/(|m||v|), the absolute value of the mass).
  using T = TestType;
  const line<T> x_axis = line<T>::through({T(0), T(0), T(0)}, {T(1), T(0), T(0)});
  for (const T mass : {T(1), T(-1), T(-2.5), T(0.125), T(-1024)}) {
    const point<T> p = point<T>::with_mass({T(0), T(4), T(0)}, mass);
    const auto d = try_distance(p, x_axis);
    REQUIRE(d.has_value());
    CHECK(*d == T(4));
    CHECK(distance(p, x_axis) == T(4));
    CHECK(distance(x_axis, p) == T(4));
  }
}
