// tests/test_perspective.cpp — perspective and pseudo-perspective (Goldman §1.7).
//
// Independent references: the classical 4x4 matrices of Goldman §1.7.3/1.7.4 built here with GLM
// (glm::outerProduct, column vectors), the ray–plane intersection of direct coordinate
// geometry, glm::frustum / glm::perspective / glm::lookAt of a real engine, and the
// quaternion form of Goldman §1.7.1 against the dual quaternion form.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <dualq/clifford/plane_model.hpp>
#include <dualq/clifford/point_model.hpp>
#include <dualq/glm.hpp>
#include <dualq/perspective.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::random_cases;
using dualq::test::random_source;
using dualq::test::scaled;

namespace {

template <class T> using gvec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using gvec4 = glm::vec<4, T, glm::defaultp>;
template <class T> using gmat3 = glm::mat<3, 3, T, glm::defaultp>;
template <class T> using gmat4 = glm::mat<4, 4, T, glm::defaultp>;

/// The classical matrix [[h I − C Nᵀ, (N·Q) C], [−Nᵀ, N·E]] (column vectors), h = (E − Q)·N:
/// C = E gives M_persp (Goldman §1.7.3), C = F = E − hN gives M_pseudo (Goldman §1.7.4).
template <class T>
gmat4<T> classical_matrix(const gvec3<T>& eye, const gvec3<T>& through, const gvec3<T>& unit_normal,
                          const gvec3<T>& center) {
  const T h = glm::dot(eye - through, unit_normal);
  const gmat3<T> block = h * gmat3<T>(T(1)) - glm::outerProduct(center, unit_normal);
  gmat4<T> m(T(0));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = block[c][r];
  for (int r = 0; r < 3; ++r) m[3][r] = glm::dot(unit_normal, through) * center[r];
  for (int c = 0; c < 3; ++c) m[c][3] = -unit_normal[c];
  m[3][3] = glm::dot(unit_normal, eye);
  return m;
}

/// Orthogonal projection onto the plane through Q with unit normal N: [[I − N Nᵀ, (N·Q) N], [0, 1]].
template <class T>
gmat4<T> orthogonal_projection_matrix(const gvec3<T>& through, const gvec3<T>& unit_normal) {
  const gmat3<T> block = gmat3<T>(T(1)) - glm::outerProduct(unit_normal, unit_normal);
  gmat4<T> m(T(1));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = block[c][r];
  for (int r = 0; r < 3; ++r) m[3][r] = glm::dot(unit_normal, through) * unit_normal[r];
  return m;
}

/// Ray E→P meets the plane through Q with normal N at E + s (P − E), s = ((Q − E)·N)/((P − E)·N).
template <class T>
vec3<T> ray_plane_intersection(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal, const vec3<T>& p) {
  const T s = dot(through - eye, normal) / dot(p - eye, normal);
  return eye + s * (p - eye);
}

template <class T> T max_entry(const gmat4<T>& m) {
  T a = T(0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a = std::fmax(a, std::fabs(m[c][r]));
  return a;
}
template <class T> T magnitude(const point<T>& p) { return std::fmax(max_abs(p.weighted_position), std::fabs(p.mass)); }
template <class T> point<T> times(const gmat4<T>& m, const point<T>& x) {
  const gvec4<T> y = m * gvec4<T>(x.weighted_position.x, x.weighted_position.y, x.weighted_position.z, x.mass);
  return {{y.x, y.y, y.z}, y.w};
}

/// A random eye and screen with |h| ≥ 1/4 (so M/h has entries ≤ ~40); the screen normal is
/// given NON-unit (length in [0.5, 2)) to exercise the normalization.
template <class T>
struct scene {
  vec3<T> eye, through, unit_normal;
  plane<T> screen;
  T height;
  explicit scene(random_source<T>& rng) {
    do {
      eye = rng.vector(T(3));
      through = rng.vector(T(3));
      unit_normal = rng.unit_vector();
      height = dot(eye - through, unit_normal);
    } while (std::fabs(height) < T(0.25));
    screen = plane<T>::from_point_normal(through, rng.uniform(T(0.5), T(2)) * unit_normal);
  }
  vec3<T> foot() const { return eye - height * unit_normal; }
  gvec3<T> g(const vec3<T>& v) const { return to_glm(v); }
};

}  // namespace

// ---- 1.7.3 perspective ---------------------------------------------------------------------

TEMPLATE_TEST_CASE("perspective projection equals the classical matrix M_persp/h and the ray-plane intersection",
                   "[perspective][1.7.3]", float, double) {
  using T = TestType;
  random_source<T> rng(0x7e75);
  for (int i = 0; i < random_cases; ++i) {
    const scene<T> s(rng);
    const perspective<T> persp = perspective<T>::projection(s.eye, s.screen);
    REQUIRE(!persp.is_pseudo());
    const gmat4<T> classical = classical_matrix(s.g(s.eye), s.g(s.through), s.g(s.unit_normal), s.g(s.eye));
    const gmat4<T> expected = (T(1) / s.height) * classical;
    // entries are sums of 3 products of O(|E||Q|/h) values: ~16 roundings of the largest entry
    const T matrix_tol = 16 * epsilon<T> * std::fmax(T(1), max_entry(expected));
    CHECK(close(persp.to_mat4(), from_glm(expected), matrix_tol));
    CHECK(close(persp.height(), s.height, scaled(8 * epsilon<T>, T(6))));  // one dot of values ≤ 6

    // closed form (homogeneous, exact scaling) for a mass-point of any mass
    const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
    const point<T> image = persp.apply(x);
    const point<T> by_matrix = times(expected, x);
    const T point_tol = 32 * epsilon<T> * std::fmax(T(1), max_entry(expected)) * std::fmax(T(1), magnitude(x));  // 4 products + 3 sums per entry
    CHECK(close(image, by_matrix, point_tol));

    // affine image: the ray E→P meets S there (only where the image mass is not small)
    const vec3<T> p = rng.vector(T(5));
    const point<T> img = persp.apply(point<T>::at(p));
    if (std::fabs(img.mass) >= T(0.25)) {
      const vec3<T> affine = img.weighted_position / img.mass;
      const vec3<T> direct = ray_plane_intersection(s.eye, s.through, s.unit_normal, p);
      // |image| ≤ ~200, divided by a mass ≥ 1/4: relative error ~ 64 roundings on values ≤ 800
      CHECK(close(affine, direct, 64 * epsilon<T> * std::fmax(T(1), magnitude(img)) / std::fabs(img.mass) * T(4)));
      // on the screen: N·x + d = 0 for the unit plane
      CHECK(std::fabs(dot(s.unit_normal, affine - s.through)) <= 64 * epsilon<T> * std::fmax(T(1), magnitude(img)) / std::fabs(img.mass) * T(4));
    }
    // the matrix is singular (rank 3): its kernel is the eye (E; 1)
    CHECK(magnitude(times(expected, point<T>::at(s.eye))) <= 32 * epsilon<T> * std::fmax(T(1), max_entry(expected)) * T(6));
    CHECK(std::fabs(determinant(persp.to_mat4())) <= 64 * epsilon<T> * std::pow(std::fmax(T(1), max_entry(expected)), T(3)));  // det of a rank-3 matrix: rounding of 4-term products
  }
}

// ---- 1.7.4 pseudo-perspective --------------------------------------------------------------

TEMPLATE_TEST_CASE("pseudo-perspective equals M_pseudo/h and has the properties of Goldman §1.7.4",
                   "[perspective][1.7.4]", float, double) {
  using T = TestType;
  random_source<T> rng(0x95e0d0);
  for (int i = 0; i < random_cases; ++i) {
    const scene<T> s(rng);
    const perspective<T> pseudo = perspective<T>::pseudo(s.eye, s.screen);
    REQUIRE(pseudo.is_pseudo());
    const gmat4<T> expected = (T(1) / s.height) * classical_matrix(s.g(s.eye), s.g(s.through), s.g(s.unit_normal), s.g(s.foot()));
    const T size = std::fmax(T(1), max_entry(expected));
    CHECK(close(pseudo.to_mat4(), from_glm(expected), 16 * epsilon<T> * size));  // as for M_persp
    CHECK(close(pseudo.foot(), s.foot(), 16 * epsilon<T> * T(6)));               // E − hN, values ≤ 6

    // nonsingular, and exactly det 1 (translations and the shear D∘T∘D all have det 1)
    CHECK(close(determinant(pseudo.to_mat4()), T(1), 16 * epsilon<T> * size * size * size));  // cancelling triple products of entries ≤ size
    CHECK(close(static_cast<T>(glm::determinant(expected)), T(1), 16 * epsilon<T> * size * size * size));

    // fixes S pointwise: a point of S (Q + a vector in N⊥)
    const vec3<T> r = rng.vector(T(3));
    const vec3<T> on_screen = s.through + (r - dot(r, s.unit_normal) * s.unit_normal);
    const point<T> fixed = pseudo.apply(point<T>::at(on_screen));
    CHECK(close(fixed.mass, T(1), 32 * epsilon<T> * size));  // 1 − b/h with b ≈ 0
    CHECK(close(fixed.weighted_position, on_screen, 32 * epsilon<T> * size * T(6)));

    // sends E to infinity in the direction N (mass 0, image hN/h·h = E − F = hN)
    const point<T> at_eye = pseudo.apply(point<T>::at(s.eye));
    CHECK(std::fabs(at_eye.mass) <= 16 * epsilon<T> * size);
    CHECK(close(at_eye.weighted_position, s.height * s.unit_normal, 64 * epsilon<T> * size * T(6)));

    // depth along a ray from E: the new depth is h b/(h − b), monotone in b (same order)
    const vec3<T> w = rng.unit_vector();
    T previous_depth = T(0);
    T previous_b = T(0);
    bool first = true;
    for (int k = 1; k <= 7; ++k) {
      const vec3<T> p = s.eye + (T(k) / T(2)) * w;
      const T b = dot(p - s.through, s.unit_normal);
      if (std::fabs(s.height - b) < T(0.25)) {
        first = true;
        continue;
      }  // near the vanishing plane
      const point<T> y = pseudo.apply(point<T>::at(p));
      const T depth = dot(y.weighted_position / y.mass - s.through, s.unit_normal);
      const T expected_depth = s.height * b / (s.height - b);
      CHECK(close(depth, expected_depth, 256 * epsilon<T> * std::fmax(T(1), std::fabs(expected_depth)) * size));  // a quotient by mass ≥ 1/(4|h|)
      if (!first && (b - s.height) * (previous_b - s.height) > T(0))                                              // same side of the vanishing plane
        CHECK((depth - previous_depth) * (b - previous_b) > T(0));
      previous_depth = depth;
      previous_b = b;
      first = false;
    }
    // lines through E become lines parallel to N: images of E + t w differ by multiples of N
    const point<T> y1 = pseudo.apply(point<T>::at(s.eye + T(0.3) * w));
    const point<T> y2 = pseudo.apply(point<T>::at(s.eye + T(0.6) * w));
    const vec3<T> difference = y2.weighted_position / y2.mass - y1.weighted_position / y1.mass;
    CHECK(length(cross(difference, s.unit_normal)) <= 4096 * epsilon<T> * size * std::fmax(T(1), length(difference)));  // images near E have masses ≈ 1 − 0.6/h

    // orthogonal projection onto S of the pseudo-perspective is the perspective (matrices)
    const gmat4<T> persp_expected = (T(1) / s.height) * classical_matrix(s.g(s.eye), s.g(s.through), s.g(s.unit_normal), s.g(s.eye));
    CHECK(close(from_glm(orthogonal_projection_matrix(s.g(s.through), s.g(s.unit_normal))) * pseudo.to_mat4(),
                from_glm(persp_expected), 64 * epsilon<T> * size));  // one more 4x4 product
    CHECK(close(perspective<T>::projection(s.eye, s.screen).to_mat4(),
                from_glm(orthogonal_projection_matrix(s.g(s.through), s.g(s.unit_normal)) * expected), 64 * epsilon<T> * size));
  }
}

// ---- the book's construction against the closed forms ---------------------------------------

TEMPLATE_TEST_CASE("the dual quaternion construction T_F D T_{N/h} D T_-F and (Y - S Y* S)/2 equals the closed forms",
                   "[perspective][1.7.2][1.7.3][1.7.4]", float, double) {
  using T = TestType;
  random_source<T> rng(0xd0a1);
  for (int i = 0; i < random_cases; ++i) {
    const scene<T> s(rng);
    for (const perspective<T>& map : {perspective<T>::projection(s.eye, s.screen), perspective<T>::pseudo(s.eye, s.screen)}) {
      const gmat4<T> expected = (T(1) / s.height) * classical_matrix(s.g(s.eye), s.g(s.through), s.g(s.unit_normal),
                                                                     s.g(map.is_pseudo() ? s.foot() : s.eye));
      const T size = std::fmax(T(1), max_entry(expected));
      // the matrix of the construction (columns: images of ε e_x, ε e_y, ε e_z, O): exactly M/h
      mat4<T> constructed = mat4<T>::zero();
      const point<T> basis[4] = {point<T>::at_infinity(vec3<T>::unit_x()), point<T>::at_infinity(vec3<T>::unit_y()),
                                 point<T>::at_infinity(vec3<T>::unit_z()), point<T>::at(vec3<T>::zero())};
      for (std::size_t j = 0; j < 4; ++j) {
        const dual_quaternion<T> y = map.apply_by_construction(embed(basis[j]));
        // the result is again a mass-point m O + ε p: the other four components vanish
        CHECK(std::fabs(y.real.x) + std::fabs(y.real.y) + std::fabs(y.real.z) + std::fabs(y.dual.w) <= 8 * epsilon<T> * size);  // cancellations of O(size) terms
        const point<T> p = extract_point(y);
        constructed(0, j) = p.weighted_position.x;
        constructed(1, j) = p.weighted_position.y;
        constructed(2, j) = p.weighted_position.z;
        constructed(3, j) = p.mass;
      }
      // a dozen dual quaternion products: ~64 roundings relative to the largest entry
      CHECK(close(constructed, from_glm(expected), 64 * epsilon<T> * size));
      const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
      CHECK(close(map.apply_by_construction(x), map.apply(x), 64 * epsilon<T> * size * std::fmax(T(1), magnitude(x))));  // as above, times |x|
    }
    // the dual translation D∘T_t∘D: m O + ε p ↦ (m − t·p) O + ε p (Goldman §1.7.2)
    const vec3<T> t = rng.vector(T(2)), p = rng.vector(T(5));
    const T m = rng.uniform(T(-2), T(2));
    const dual_quaternion<T> y = detail::perspective_dual_translation(t, embed(point<T>{p, m}));
    CHECK(close(y, embed(point<T>{p, m - dot(t, p)}), 4 * epsilon<T> * T(30)));  // a dot product and a sum, values ≤ 30
  }
}

TEST_CASE("conjugating D T D about a point of S other than the foot F is not a pseudo-perspective (Goldman §1.7.4 caveat)",
          "[perspective][1.7.4]") {
  using T = double;
  random_source<T> rng(0xca7e);
  int differs = 0;
  for (int i = 0; i < random_cases; ++i) {
    const scene<T> s(rng);
    const perspective<T> persp = perspective<T>::projection(s.eye, s.screen);
    const vec3<T> r = rng.vector(T(3));
    const vec3<T> other = s.foot() + (r - dot(r, s.unit_normal) * s.unit_normal);  // on S, ≠ F
    if (length(other - s.foot()) < T(1e-2)) continue;
    const vec3<T> p = rng.vector(T(5));
    const dual_quaternion<T> wrong = detail::perspective_point_sandwich(
        dual_quaternion<T>::translation(other),
        detail::perspective_dual_translation((T(1) / s.height) * s.unit_normal,
                                             detail::perspective_point_sandwich(dual_quaternion<T>::translation(-other), embed(point<T>::at(p)))));
    const dual_quaternion<T> projected = detail::perspective_orthogonal_projection(embed(persp.screen()), wrong);
    const point<T> right = persp.apply(point<T>::at(p));
    const point<T> got = extract_point(projected);
    // compare as projective points: cross-ratio-free test via the 2x2 minors with the mass
    const vec3<T> minor = got.weighted_position * right.mass - right.weighted_position * got.mass;
    if (max_abs(minor) > 1e-6) ++differs;
  }
  CHECK(differs > random_cases * 9 / 10);  // generically different (a shear parallel to S)
}

// ---- 1.7.1 quaternion form -----------------------------------------------------------------

TEMPLATE_TEST_CASE("quaternion form: q x q rotates the O-N plane by theta, orthogonal 4x4 matrix",
                   "[perspective][1.7.1]", float, double) {
  using T = TestType;
  random_source<T> rng(0x4d);
  for (int i = 0; i < random_cases; ++i) {
    const T theta = rng.uniform(T(-3), T(3));
    const vec3<T> n = rng.unit_vector();
    const vec3<T> p = rng.vector(T(2));
    const T m = rng.uniform(T(-2), T(2));
    const quaternion<T> q = quaternion_perspective<T>::rotor(theta, n);
    const quaternion<T> y = quaternion_perspective<T>::sandwich(q, quaternion<T>::from_parts(m, p));
    const T z = dot(p, n);
    const T tol = 32 * epsilon<T> * T(4);  // two Hamilton products of values ≤ 4
    CHECK(close(y.w, m * std::cos(theta) - z * std::sin(theta), tol));
    CHECK(close(y.vector(), (p - z * n) + (m * std::sin(theta) + z * std::cos(theta)) * n, tol));
    // the matrix: independent GLM build of [[I + (c−1) N Nᵀ, s N], [−s Nᵀ, c]]
    const gvec3<T> gn = to_glm(n);
    const gmat3<T> block = gmat3<T>(T(1)) + (std::cos(theta) - T(1)) * glm::outerProduct(gn, gn);
    gmat4<T> g(T(0));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) g[c][r] = block[c][r];
    for (int r = 0; r < 3; ++r) {
      g[3][r] = std::sin(theta) * gn[r];
      g[r][3] = -std::sin(theta) * gn[r];
    }
    g[3][3] = std::cos(theta);
    const mat4<T> rotation = quaternion_perspective<T>::rotation_matrix(theta, n);
    CHECK(close(rotation, from_glm(g), 8 * epsilon<T>));  // a handful of roundings of O(1) values
    const gvec4<T> gy = g * gvec4<T>(p.x, p.y, p.z, m);
    CHECK(close(y, quaternion<T>{gy.w, gy.x, gy.y, gy.z}, tol));
    CHECK(close(transpose(rotation) * rotation, mat4<T>::identity(), 16 * epsilon<T>));  // orthogonal
    CHECK(close(determinant(rotation), T(1), 32 * epsilon<T>));
  }
}

TEMPLATE_TEST_CASE("quaternion form: canonical theorem and general position equal the dual quaternion perspective",
                   "[perspective][1.7.1]", float, double) {
  using T = TestType;
  random_source<T> rng(0x90a7);
  for (int i = 0; i < random_cases; ++i) {
    // canonical: E_θ = cot θ N, S_θ: N·x = −tan(θ/2); orth-proj(q (O+p) q) is the perspective
    const T theta = rng.uniform(T(0.3), T(2.8));
    const vec3<T> n = rng.unit_vector();
    const quaternion_perspective<T> canonical = quaternion_perspective<T>::canonical(theta, n);
    const vec3<T> e_theta = (std::cos(theta) / std::sin(theta)) * n;
    CHECK(close(canonical.eye(), e_theta, 8 * epsilon<T> * T(4)));  // cot θ ≤ 3.5
    CHECK(close(canonical.canonical_eye(), e_theta, 8 * epsilon<T> * T(4)));
    CHECK(close(canonical.height(), T(1) / std::sin(theta), 8 * epsilon<T> * T(4)));  // csc θ
    CHECK(close(canonical.screen().offset, std::tan(theta / T(2)), 16 * epsilon<T> * T(8)));
    const vec3<T> p = rng.vector(T(2));
    const point<T> img = canonical.apply(point<T>::at(p));
    const vec3<T> q_through = -std::tan(theta / T(2)) * n;
    if (std::fabs(img.mass) > T(0.25)) {
      const vec3<T> direct = ray_plane_intersection(e_theta, q_through, n, p);
      CHECK(close(img.weighted_position / img.mass, direct, 512 * epsilon<T> * std::fmax(T(1), max_abs(direct))));  // a quotient by mass ≥ 1/4 of values ≤ ~20
    }
    // matrix statement: OrthProj(S_θ)·Rot(θ) = M_persp(E_θ, S_θ)/h_θ exactly
    const gmat4<T> lhs = orthogonal_projection_matrix(to_glm(q_through), to_glm(n)) * to_glm(quaternion_perspective<T>::rotation_matrix(theta, n));
    const gmat4<T> rhs = std::sin(theta) * classical_matrix(to_glm(e_theta), to_glm(q_through), to_glm(n), to_glm(e_theta));
    CHECK(close(from_glm(lhs), from_glm(rhs), 64 * epsilon<T> * std::fmax(T(1), max_entry(rhs))));

    // general position, random θ and the default θ = π/2: the same homogeneous vector as the DQ form
    const scene<T> s(rng);
    const perspective<T> dq_form = perspective<T>::projection(s.eye, s.screen);
    const T size = std::fmax(T(1), max_entry(to_glm(dq_form.to_mat4())));
    for (const quaternion_perspective<T>& form :
         {quaternion_perspective<T>::general(s.eye, s.screen, theta), quaternion_perspective<T>::general(s.eye, s.screen)}) {
      CHECK(form.height() > T(0));
      const point<T> x = point<T>::with_mass(rng.vector(T(5)), rng.uniform(T(-2), T(2)));
      // σ scales by csc θ/h ≤ 4/sin 0.3 and back: ~128 roundings of values ≤ size·10
      CHECK(close(form.apply(x), dq_form.apply(x), 128 * epsilon<T> * size * T(10) / std::sin(theta)));
      CHECK(close(form.to_mat4(), dq_form.to_mat4(), 128 * epsilon<T> * size / std::sin(theta)));
    }
  }
  CHECK(quaternion_perspective<T>::general(vec3<T>{0, 0, 2}, plane<T>{{0, 0, 1}, 0}).angle() == Approx(T(1.5707963267948966)));
}

// ---- a real engine's projection is a pseudo-perspective up to an affine map -----------------

namespace {
/// View-space affine map A with glm::frustumRH_NO(l, r, b, t, n, f) = A · M_pseudo(0, z = −n)
/// (M_pseudo with eye O, screen z = −n, N = e_z, h = n: [[n,0,0,0],[0,n,0,0],[0,0,2n,n²],[0,0,−1,0]]):
///   x' = 2x/(r−l) − (r+l)/(r−l),  y' = 2y/(t−b) − (t+b)/(t−b),
///   NO: z' = −2f z/(n(f−n)) + (n − 3f)/(f−n);   ZO: z' = −f z/(n(f−n)) − f/(f−n).
template <class T>
gmat4<T> engine_affine(T l, T r, T b, T t, T n, T f, bool zero_to_one) {
  gmat4<T> a(T(1));
  a[0][0] = T(2) / (r - l);
  a[3][0] = -(r + l) / (r - l);
  a[1][1] = T(2) / (t - b);
  a[3][1] = -(t + b) / (t - b);
  if (zero_to_one) {
    a[2][2] = -f / (n * (f - n));
    a[3][2] = -f / (f - n);
  } else {
    a[2][2] = T(-2) * f / (n * (f - n));
    a[3][2] = (n - T(3) * f) / (f - n);
  }
  return a;
}
}  // namespace

TEMPLATE_TEST_CASE("glm::frustum and glm::perspective are pseudo-perspectives up to an affine map",
                   "[perspective][1.7.4][glm]", float, double) {
  using T = TestType;
  random_source<T> rng(0x61a);
  for (int i = 0; i < random_cases; ++i) {
    // eye E, camera looking along −N at the screen S at distance h (the near plane)
    const vec3<T> eye = rng.vector(T(3));
    const vec3<T> n = rng.unit_vector();
    const T h = rng.uniform(T(0.5), T(2));
    vec3<T> up = rng.unit_vector();
    while (length(cross(up, n)) < T(0.3)) up = rng.unit_vector();
    const perspective<T> pseudo = perspective<T>::pseudo(eye, eye - h * n, n);
    const gmat4<T> view = glm::lookAt(to_glm(eye), to_glm(eye - n), to_glm(up));
    const T l = -rng.uniform(T(0.2), T(2)), r = rng.uniform(T(0.2), T(2));
    const T bottom = -rng.uniform(T(0.2), T(2)), top = rng.uniform(T(0.2), T(2));
    const T far = h + rng.uniform(T(1), T(20));
    const gmat4<T> frustums[2] = {glm::frustumRH_NO(l, r, bottom, top, h, far), glm::frustumRH_ZO(l, r, bottom, top, h, far)};
    for (int zo = 0; zo < 2; ++zo) {
      // P_glm · V = h · (A · V) · to_mat4(pseudo): the engine's clip transform is the
      // pseudo-perspective followed by the affine map A·V (world → view, then A)
      const gmat4<T> engine = frustums[zo] * view;
      const gmat4<T> affine_world = engine_affine(l, r, bottom, top, h, far, zo == 1) * view;
      const gmat4<T> via_pseudo = h * affine_world * to_glm(pseudo.to_mat4());
      const T size = std::fmax(T(1), max_entry(engine));
      CHECK(close(from_glm(via_pseudo), from_glm(engine), 128 * epsilon<T> * size));  // three 4x4 products: ~64 roundings of the largest entry
      // and (P V)·(h M_pseudo/h)⁻¹ is affine: bottom row (0, 0, 0, 1)
      const gmat4<T> b = engine * glm::inverse(h * to_glm(pseudo.to_mat4()));
      const T affine_tol = 128 * epsilon<T> * size;  // a 4x4 inverse of a det-h⁴ matrix (h ≥ 1/2) and a product
      CHECK(std::fabs(b[0][3]) <= affine_tol);
      CHECK(std::fabs(b[1][3]) <= affine_tol);
      CHECK(std::fabs(b[2][3]) <= affine_tol);
      CHECK(std::fabs(b[3][3] - T(1)) <= affine_tol);
    }
    // glm::perspective(fovy, aspect, n, f) is frustum(−r, r, −t, t, n, f) with t = n tan(fovy/2), r = aspect·t
    const T fovy = rng.uniform(T(0.3), T(2.5)), aspect = rng.uniform(T(0.5), T(2));
    const T t = h * std::tan(fovy / T(2));
    const gmat4<T> engine = glm::perspectiveRH_NO(fovy, aspect, h, far) * view;
    const gmat4<T> via_pseudo = h * engine_affine(-aspect * t, aspect * t, -t, t, h, far, false) * view * to_glm(pseudo.to_mat4());
    CHECK(close(from_glm(via_pseudo), from_glm(engine), 128 * epsilon<T> * std::fmax(T(1), max_entry(engine))));  // as for frustum
    // the orthogonal projection onto S of the pseudo image is where the engine's ray hits the near plane
    const vec3<T> p = eye - rng.uniform(T(1), T(5)) * n + rng.vector(T(1));
    const point<T> projected = perspective<T>::projection(eye, eye - h * n, n).apply(point<T>::at(p));
    const gvec4<T> clip = glm::perspectiveRH_NO(fovy, aspect, h, far) * view * gvec4<T>(to_glm(p), T(1));
    const gvec4<T> near_view(clip.x / clip.w * aspect * t, clip.y / clip.w * t, -h, T(1));  // NDC x,y → near-plane view coords
    const gvec4<T> near_world = glm::inverse(view) * near_view;
    CHECK(close(projected.weighted_position / projected.mass, vec3<T>{near_world.x, near_world.y, near_world.z},
                1024 * epsilon<T> * T(8)));  // a few divisions, values ≤ 8, mass ≥ 1/5
  }
}

// ---- degenerate cases (Goldman Appendix A) ---------------------------------------------------

TEMPLATE_TEST_CASE("perspective: eye on the screen (h = 0) is rejected, the fast builders assert",
                   "[perspective][degenerate]", float, double) {
  using T = TestType;
  random_source<T> rng(0xde6);
  for (int i = 0; i < random_cases; ++i) {
    const scene<T> s(rng);
    const vec3<T> on_screen = s.foot();  // h = 0 up to rounding
    CHECK_FALSE(perspective<T>::try_projection(on_screen, s.screen).has_value());
    CHECK_FALSE(perspective<T>::try_pseudo(on_screen, s.screen).has_value());
    CHECK_FALSE(quaternion_perspective<T>::try_general(on_screen, s.screen).has_value());
    CHECK(perspective<T>::try_projection(s.eye, s.screen).has_value());  // |h| ≥ 1/4
    CHECK(perspective<T>::try_pseudo(s.eye, s.through, s.unit_normal).has_value());
    // an explicit minimum height
    CHECK_FALSE(perspective<T>::try_projection(s.eye, s.screen, std::fabs(s.height) * T(1.01)).has_value());
    CHECK(perspective<T>::try_projection(s.eye, s.screen, std::fabs(s.height) * T(0.99)).has_value());
  }
  // exact zeros and invalid planes
  CHECK_FALSE(perspective<T>::try_projection(vec3<T>::zero(), plane<T>{{0, 0, 1}, 0}).has_value());
  CHECK_FALSE(perspective<T>::try_projection(vec3<T>{1, 2, 3}, vec3<T>{5, 6, 3}, vec3<T>{0, 0, 7}).has_value());
  CHECK_FALSE(perspective<T>::try_projection(vec3<T>{1, 2, 3}, plane<T>{{0, 0, 0}, 1}).has_value());  // plane at infinity
  CHECK_FALSE(perspective<T>::try_pseudo(vec3<T>{1, 2, 3}, plane<T>{{0, 0, 0}, 0}).has_value());
  CHECK_FALSE(perspective<T>::try_projection(vec3<T>{std::numeric_limits<T>::infinity(), 0, 0}, plane<T>{{0, 0, 1}, 0}).has_value());
  CHECK_FALSE(perspective<T>::try_projection(vec3<T>{0, 0, 1}, plane<T>{{0, 0, std::numeric_limits<T>::quiet_NaN()}, 0}).has_value());

  dualq::test::assertion_probe probe;
  const perspective<T> a = perspective<T>::projection(vec3<T>{1, 2, 0}, plane<T>{{0, 0, 2}, 0});
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
  const perspective<T> b = perspective<T>::pseudo(vec3<T>{1, 2, 3}, plane<T>{{0, 0, 0}, 0});
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
  const quaternion_perspective<T> c = quaternion_perspective<T>::general(vec3<T>{1, 2, 0}, plane<T>{{0, 0, 1}, 0});
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(3));
  // the fallbacks are defined finite maps: eye at height 1 above the foot
  CHECK(a.height() == T(1));
  CHECK(close(a.eye(), vec3<T>{1, 2, 1}, T(0)));
  CHECK(b.is_pseudo());
  CHECK(b.height() == T(1));
  const point<T> image = c.apply(point<T>::at(vec3<T>{3, 1, -2}));
  CHECK(std::isfinite(image.mass));
}

TEMPLATE_TEST_CASE("perspective: a point on the vanishing plane maps to a direction, the eye has no image",
                   "[perspective][degenerate]", float, double) {
  using T = TestType;
  random_source<T> rng(0x7a);
  for (int i = 0; i < random_cases; ++i) {
    const scene<T> s(rng);
    const perspective<T> persp = perspective<T>::projection(s.eye, s.screen);
    const perspective<T> pseudo = perspective<T>::pseudo(s.eye, s.screen);
    const T size = std::fmax(T(1), max_entry(to_glm(persp.to_mat4())));
    // P on the plane through E parallel to S: mass 0, image the direction of P − E (parallel to S)
    const vec3<T> r = rng.vector(T(3));
    const vec3<T> along = r - dot(r, s.unit_normal) * s.unit_normal;
    if (length(along) < T(0.1)) continue;
    const vec3<T> p = s.eye + along;
    const std::optional<point<T>> vanishing = persp.try_apply(point<T>::at(p));
    REQUIRE(vanishing.has_value());
    CHECK(std::fabs(vanishing->mass) <= 32 * epsilon<T> * size * T(6));                // 1 − b/h with b = h up to rounding
    CHECK(close(vanishing->weighted_position, along, 32 * epsilon<T> * size * T(6)));  // P − E
    CHECK(std::fabs(pseudo.apply(point<T>::at(p)).mass) <= 32 * epsilon<T> * size * T(6));

    // P = E: the zero homogeneous vector; try_apply is empty (also for a multiple (mE; m))
    CHECK_FALSE(persp.try_apply(point<T>::at(s.eye)).has_value());
    CHECK_FALSE(persp.try_apply(point<T>::with_mass(s.eye, T(3))).has_value());
    CHECK_FALSE(persp.try_apply(point<T>{vec3<T>::zero(), T(0)}).has_value());
    CHECK(persp.try_apply(point<T>::at(s.eye + T(1e-3) * rng.unit_vector())).has_value());
    // the pseudo-perspective is nonsingular: only the zero vector has no image
    CHECK(pseudo.try_apply(point<T>::at(s.eye)).has_value());
    CHECK_FALSE(pseudo.try_apply(point<T>{vec3<T>::zero(), T(0)}).has_value());
  }
  const perspective<T> persp = perspective<T>::projection(vec3<T>{0, 0, 2}, plane<T>{{0, 0, 1}, 0});
  // a direction parallel to S stays a direction; the direction −N vanishes at the foot F
  const point<T> parallel = persp.apply(vec3<T>{1, 0, 0});
  CHECK(parallel.mass == T(0));
  CHECK(close(parallel.weighted_position, vec3<T>{1, 0, 0}, T(0)));
  const point<T> down = persp.apply(vec3<T>{0, 0, -1});
  CHECK(close(down.weighted_position / down.mass, vec3<T>::zero(), 4 * epsilon<T>));

  dualq::test::assertion_probe probe;
  const point<T> eye_image = persp.apply(point<T>::at(vec3<T>{0, 0, 2}));
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
  CHECK(eye_image.mass == T(0));  // the defined fallback: the zero image itself
  CHECK(eye_image.weighted_position == vec3<T>::zero());
  const point<T> zero_image = persp.apply(vec3<T>::zero());
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(2));
  CHECK(zero_image.mass == T(0));
}

TEST_CASE("perspective: an eye 1e-12 from the screen is accepted in double and exact, float rejects it",
          "[perspective][degenerate]") {
  random_source<double> rng(0x1e12);
  for (int i = 0; i < random_cases; ++i) {
    const vec3<double> n = rng.unit_vector();
    const vec3<double> through = rng.vector(2.0);
    const vec3<double> r = rng.vector(2.0);
    const vec3<double> foot = through + (r - dot(r, n) * n);  // on S up to rounding
    const vec3<double> near_eye = foot + 1e-12 * n;
    const auto persp = perspective<double>::try_projection(near_eye, through, n);
    REQUIRE(persp.has_value());
    // h was computed to ~1e-15 absolute: its relative accuracy is ~1e-3 (cancellation), so
    // M/h is scaled by an uncertain factor — but homogeneous images are exact up to that factor
    CHECK(std::fabs(persp->height() - 1e-12) <= 16 * epsilon<double> * 8);  // cancellation in N·E + d, values ≤ 8
    const vec3<double> t = rng.vector(3.0);
    const vec3<double> p = through + (t - dot(t, n) * n) + rng.uniform(1.0, 2.0) * n;  // b ∈ [1, 2]
    const point<double> img = persp->apply(point<double>::at(p));
    REQUIRE(std::fabs(img.mass) > 0.1);  // (h − b)/h ≈ −b/h: huge, fine
    const vec3<double> affine = img.weighted_position / img.mass;
    // the image is on S and on the ray E→P (E almost on S: the image is E, up to O(h))
    CHECK(std::fabs(dot(affine - through, n)) <= 8 * epsilon<double> * 8);  // a dot product of values ≤ 8
    // against direct geometry: the image moves by ~1e-12 from E; h is off by δ ~ 1e-15 absolute,
    // which moves the image by |P − E| δ/|b| ≲ 1e-14
    CHECK(close(affine, ray_plane_intersection(near_eye, through, n, p), 8 * epsilon<double> * 8));
    CHECK(length(affine - near_eye) <= 1e-11);
  }
  // in float the rounding noise of h is ~1e-6: the same eye counts as on the plane
  CHECK_FALSE(perspective<float>::try_projection(vec3<float>{0.3f, 0.7f, 1.0f + 1e-12f}, plane<float>{{0, 0, 1}, -1}).has_value());
  CHECK(perspective<double>::try_projection(vec3<double>{0.3, 0.7, 1.0 + 1e-12}, plane<double>{{0, 0, 1}, -1}).has_value());
}

TEMPLATE_TEST_CASE("quaternion_perspective: angles outside (0, pi) and zero normals are rejected",
                   "[perspective][degenerate][1.7.1]", float, double) {
  using T = TestType;
  const T pi = dualq::test::pi<T>;
  CHECK_FALSE(quaternion_perspective<T>::try_canonical(T(0), vec3<T>{0, 0, 1}).has_value());
  CHECK_FALSE(quaternion_perspective<T>::try_canonical(pi, vec3<T>{0, 0, 1}).has_value());
  CHECK_FALSE(quaternion_perspective<T>::try_canonical(T(-1), vec3<T>{0, 0, 1}).has_value());
  CHECK_FALSE(quaternion_perspective<T>::try_canonical(T(1), vec3<T>::zero()).has_value());
  CHECK(quaternion_perspective<T>::try_canonical(T(1), vec3<T>{0, 0, 3}).has_value());
  CHECK_FALSE(quaternion_perspective<T>::try_general(vec3<T>{0, 0, 1}, plane<T>{{0, 0, 1}, 0}, T(4)).has_value());
  CHECK(quaternion_perspective<T>::try_general(vec3<T>{0, 0, -1}, plane<T>{{0, 0, 1}, 0}, T(1)).has_value());
  // the eye below the plane: N is flipped internally so that h > 0
  const auto below = quaternion_perspective<T>::try_general(vec3<T>{0, 0, -1}, plane<T>{{0, 0, 1}, 0});
  REQUIRE(below.has_value());
  CHECK(below->height() == T(1));
  CHECK(below->normal().z == T(-1));
  dualq::test::assertion_probe probe;
  const quaternion_perspective<T> fallback = quaternion_perspective<T>::canonical(T(0), vec3<T>{0, 0, 1});
  CHECK(probe.failures() == dualq::test::assertion_probe::expected(1));
  CHECK(fallback.angle() == Approx(pi / 2));
}

TEMPLATE_TEST_CASE("perspective: an eye 32 eps above the screen is rounding noise and is rejected",
                   "[perspective][degenerate]", float, double) {
  // The rule: |h| ≤ 64 ε (|E|∞ + |d|) is "on the screen". An eye 32 ε·|E|∞ above z = 0 lies
  // inside that band and must be rejected; one 256 ε·|E|∞ above lies outside and is accepted.
  // Direct geometry: the screen is z = 0 (normal (0,0,1), offset 0), so h is the eye's z.
  using T = TestType;
  const T e = std::numeric_limits<T>::epsilon();
  const plane<T> screen{{0, 0, 1}, 0};
  for (const T size : {T(1), T(1000), T(1) / T(64)}) {
    const vec3<T> low{size, -size / 2, 32 * e * size};
    CHECK_FALSE(perspective<T>::try_projection(low, screen).has_value());
    CHECK_FALSE(perspective<T>::try_pseudo(low, screen).has_value());
    CHECK_FALSE(quaternion_perspective<T>::try_general(low, screen).has_value());
    const vec3<T> high{size, -size / 2, 256 * e * size};
    CHECK(perspective<T>::try_projection(high, screen).has_value());
    CHECK(perspective<T>::try_pseudo(high, screen).has_value());
  }
}

// ---- one rule for "the eye lies on the screen": the DQ map and both Clifford models ----------

namespace {
// The three perspectives of the scene (eye, screen through `through` with normal `normal`) on
// the unit point p: whether each accepts the scene, and, when all do, that the images agree
// with the ray–screen intersection of direct geometry, (hP − bE)/(h − b) with h = N̂·(E − Q),
// b = N̂·(P − Q) (Goldman §1.7.3). `tol` bounds the affine images relative to the scene size.
template <class T>
bool check_three_perspectives_agree(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal,
                                    const vec3<T>& p, T tol) {
  namespace plm = dualq::plane_model;
  namespace ptm = dualq::point_model;
  const auto dq = perspective<T>::try_projection(eye, through, normal);
  const auto dq_pseudo = perspective<T>::try_pseudo(eye, through, normal);
  const auto in_plane_model = plm::try_perspective(eye, through, normal, plm::point(p));
  const auto in_point_model = ptm::try_perspective(eye, through, normal, ptm::point(p));
  const auto pseudo_plane_model = plm::try_pseudo_perspective(eye, through, normal, plm::point(p));
  const auto pseudo_point_model = ptm::try_pseudo_perspective(eye, through, normal, ptm::point(p));
  CHECK(dq.has_value() == dq_pseudo.has_value());
  CHECK(in_plane_model.has_value() == dq.has_value());
  CHECK(in_point_model.has_value() == dq.has_value());
  CHECK(pseudo_plane_model.has_value() == dq.has_value());
  CHECK(pseudo_point_model.has_value() == dq.has_value());
  if (!dq || !in_plane_model || !in_point_model) return false;
  const vec3<T> n = normalize(normal);
  const T h = dot(n, eye - through), b = dot(n, p - through);
  if (!(std::fabs(h - b) > T(0.1) * std::fabs(h))) return false;  // near the vanishing plane: a direction
  const vec3<T> expected = (h * p - b * eye) / (h - b);
  const T size = std::fmax(T(1), std::fmax(max_abs(eye), std::fmax(max_abs(through), max_abs(p))));
  CHECK(close(affine(dq->apply(point<T>::at(p))), expected, tol * size));
  CHECK(close(affine(plm::extract_point(*in_plane_model)), expected, tol * size));
  CHECK(close(affine(ptm::extract_point(*in_point_model)), expected, tol * size));
  return true;
}
}  // namespace

TEMPLATE_TEST_CASE("perspective: DQ map, plane model and point model accept the same eyes and agree",
                   "[perspective][plane_model][point_model]", float, double) {
  using T = TestType;
  random_source<T> rng(1713);
  // Random scenes of size 10 with eyes at least 0.5 from the screen and points at least 10 % of
  // h away from the vanishing plane: the images carry a few hundred roundings of values ≤ 10
  // amplified by h/(h − b) ≤ 10.
  const T tol = 4096 * epsilon<T>;
  int compared = 0;
  for (int n = 0; n < random_cases; ++n) {
    const vec3<T> through = rng.vector(T(10)), normal = T(3) * rng.unit_vector();
    const T height = (n % 2 ? T(1) : T(-1)) * rng.uniform(T(0.5), T(5));  // both sides of the screen
    const vec3<T> eye = through + cross(normalize(normal), rng.vector(T(8))) + height * normalize(normal);
    compared += check_three_perspectives_agree(eye, through, normal, rng.vector(T(10)), tol) ? 1 : 0;
  }
  CHECK(compared > random_cases / 2);
  // Edge cases, scene size 1e3, screen z = 0 (d = 0): the rule is |h| ≤ 64 ε (|E|∞ + |d|).
  const vec3<T> screen_point{T(-1000), T(500), T(0)}, up{T(0), T(0), T(2)};
  const vec3<T> on_screen{T(300), T(-700), T(0)}, off_screen{T(250), T(-600), T(40)};
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const vec3<T> eyes[] = {
      {T(1000), T(1000), T(1e-10)},   // 1e-13 · scale above the screen: accepted in double, noise in float
      {T(1000), T(1000), T(0)},       // exactly on the screen
      {T(1000), T(1000), -T(1e-10)},  // 1e-13 · scale below it
      {T(1000), T(1000), T(0.1)},     // 1e-4 · scale: accepted in double and float
      {T(1000), T(1000), T(50)},      // a regular eye
      {inf, T(0), T(5)},              // non-finite eyes
      {nan, T(0), T(5)},
  };
  // Images of points exactly on the screen are the points; off it, with the eye 1e-13·scale
  // above, b/h ≈ 4e11 magnifies the roundings of the sandwiches — compare the on-screen point
  // tightly and the off-screen one only for the regular eyes.
  for (const vec3<T>& eye : eyes) static_cast<void>(check_three_perspectives_agree(eye, screen_point, up, on_screen, tol));
  for (const vec3<T>& eye : {eyes[3], eyes[4]}) CHECK(check_three_perspectives_agree(eye, screen_point, up, off_screen, tol));
  // the expected verdicts of the rule itself
  CHECK(perspective<T>::try_projection(eyes[0], screen_point, up).has_value() == std::is_same<T, double>::value);
  CHECK(!perspective<T>::try_projection(eyes[1], screen_point, up).has_value());
  CHECK(perspective<T>::try_projection(eyes[3], screen_point, up).has_value());
  CHECK(!perspective<T>::try_projection(eyes[5], screen_point, up).has_value());
  CHECK(!perspective<T>::try_projection(eyes[6], screen_point, up).has_value());
  // degenerate and non-finite screens
  const vec3<T> eye{T(1), T(2), T(3)};
  for (const vec3<T>& normal : {vec3<T>::zero(), vec3<T>{nan, T(0), T(1)}, vec3<T>{inf, T(0), T(0)}}) {
    CHECK(!check_three_perspectives_agree(eye, screen_point, normal, on_screen, T(1e-3)));
    CHECK(!perspective<T>::try_projection(eye, screen_point, normal).has_value());
  }
  CHECK(!check_three_perspectives_agree(eye, vec3<T>{inf, T(0), T(0)}, up, on_screen, T(1e-3)));
}
