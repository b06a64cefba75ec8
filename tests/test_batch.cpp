// tests/test_batch.cpp — batch.hpp: every lane equals the scalar function of
// dual_quaternion.hpp / quaternion.hpp, and independent GLM 4x4 matrices.
#include <catch2/catch.hpp>

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <dualq/batch.hpp>
#include <dualq/glm.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::random_cases;
using dualq::test::random_source;

namespace {
template <class T>
glm::mat<4, 4, T, glm::defaultp> glm_matrix(const dual_quaternion<T>& q) {
  glm::mat<4, 4, T, glm::defaultp> m = glm::mat4_cast(to_glm(q.real));
  const vec3<T> t = translation_part(q);
  m[3] = glm::vec<4, T, glm::defaultp>(t.x, t.y, t.z, T(1));
  return m;
}
template <class T>
vec3<T> glm_apply(const dual_quaternion<T>& q, const vec3<T>& p) {
  const auto r = glm_matrix(q) * glm::vec<4, T, glm::defaultp>(p.x, p.y, p.z, T(1));
  return {r.x, r.y, r.z};
}
/// Fills a batch of N lanes with random rigid motions, keeping the scalars.
template <class T, std::size_t N>
batch<T, N> random_batch(random_source<T>& rng, std::vector<dual_quaternion<T>>& lanes) {
  lanes.resize(N);
  for (auto& q : lanes) q = rng.rigid_motion(T(5));
  return batch<T, N>::load(lanes.data());
}
}  // namespace

TEMPLATE_TEST_CASE("batch: load, store, lane, broadcast round trip exactly", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(101);
  std::vector<dual_quaternion<T>> lanes;
  const auto b = random_batch<T, batch_lanes<T>>(rng, lanes);
  std::vector<dual_quaternion<T>> out(batch_lanes<T>);
  b.store(out.data());
  for (std::size_t i = 0; i < batch_lanes<T>; ++i) {
    CHECK(out[i] == lanes[i]);
    CHECK(b.lane(i) == lanes[i]);
  }
  const auto same = batch<T>::broadcast(lanes[3]);
  for (std::size_t i = 0; i < batch_lanes<T>; ++i) CHECK(same.lane(i) == lanes[3]);
  CHECK(batch<T>::identity().lane(5) == dual_quaternion<T>::identity());
  CHECK(batch_lanes<T> * sizeof(T) == 64);  // one 512-bit register per component
}

TEMPLATE_TEST_CASE("batch: product equals the scalar product lane by lane, and GLM matrices", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(102);
  // Same formula, possibly contracted to FMAs differently: a few roundings of values ≤ ~10.
  const T tol = 32 * epsilon<T> * 10;
  // The composite motion against GLM 4x4 products: entries ≤ ~20, a dozen roundings each side.
  const T glm_tol = 64 * epsilon<T> * 20;
  for (int round = 0; round < random_cases / int(batch_lanes<T>) + 1; ++round) {
    std::vector<dual_quaternion<T>> a, b;
    const auto pa = random_batch<T, batch_lanes<T>>(rng, a);
    const auto pb = random_batch<T, batch_lanes<T>>(rng, b);
    const auto product = pa * pb;
    for (std::size_t i = 0; i < batch_lanes<T>; ++i) {
      CHECK(close(product.lane(i), a[i] * b[i], tol));
      const vec3<T> p = rng.vector(T(5));
      // (a b) applies b first, then a.
      CHECK(close(rotate(product.lane(i).real, p) + translation_part(product.lane(i)),
                  glm_apply(a[i], glm_apply(b[i], p)), glm_tol));
    }
  }
}

TEMPLATE_TEST_CASE("batch: multiply and *= may alias their inputs", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(103);
  std::vector<dual_quaternion<T>> a, b;
  auto pa = random_batch<T, batch_lanes<T>>(rng, a);
  auto pb = random_batch<T, batch_lanes<T>>(rng, b);
  const auto expected = pa * pb;
  auto left = pa;
  left *= pb;
  auto right = pb;
  multiply(pa, right, right);
  for (std::size_t i = 0; i < batch_lanes<T>; ++i) {
    CHECK(left.lane(i) == expected.lane(i));
    CHECK(right.lane(i) == expected.lane(i));
  }
}

TEMPLATE_TEST_CASE("batch: lane counts that are not a register multiple take the portable path", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(104);
  std::vector<dual_quaternion<T>> a, b;
  const auto pa = random_batch<T, 3>(rng, a);
  const auto pb = random_batch<T, 3>(rng, b);
  const auto product = pa * pb;
  const T tol = 32 * epsilon<T> * 10;  // as above
  for (std::size_t i = 0; i < 3; ++i) CHECK(close(product.lane(i), a[i] * b[i], tol));
  std::vector<dual_quaternion<T>> c, d;
  const auto pc = random_batch<T, 32>(rng, c);  // two or more chunks
  const auto pd = random_batch<T, 32>(rng, d);
  const auto product32 = pc * pd;
  for (std::size_t i = 0; i < 32; ++i) CHECK(close(product32.lane(i), c[i] * d[i], tol));
}

TEMPLATE_TEST_CASE("batch: normalize restores both unit conditions and equals the scalar normalize", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(105);
  // Scalar and batch differ only in how 1/|q0|² is rounded: a few roundings of values ≤ ~10.
  const T tol = 32 * epsilon<T> * 10;
  for (int round = 0; round < random_cases / int(batch_lanes<T>) + 1; ++round) {
    std::vector<dual_quaternion<T>> drifted(batch_lanes<T>);
    for (auto& q : drifted) q = T(rng.uniform(T(0.5), T(2))) * rng.rigid_motion(T(5)) + T(1e-2) * rng.any_dual_quaternion();
    const auto n = normalize(batch<T>::load(drifted.data()));
    for (std::size_t i = 0; i < batch_lanes<T>; ++i) {
      const auto q = n.lane(i);
      CHECK(close(q, normalize(drifted[i]), tol));
      // |q0|² = 1 and q0·q1 = 0 to a few roundings (values ≤ ~10).
      CHECK(std::fabs(dot(q.real, q.real) - T(1)) <= 8 * epsilon<T>);
      CHECK(std::fabs(dot(q.real, q.dual)) <= 16 * epsilon<T> * 10);
    }
  }
}

TEMPLATE_TEST_CASE("batch: normalize of a lane with zero real part asserts and yields the identity there", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(106);
  std::vector<dual_quaternion<T>> lanes(batch_lanes<T>);
  for (auto& q : lanes) q = rng.rigid_motion(T(5));
  lanes[2] = {quaternion<T>::zero(), {T(1), T(2), T(3), T(4)}};  // q0 = 0: no normalization
  lanes[7].real.x = std::numeric_limits<T>::quiet_NaN();         // non-finite
  test::assertion_probe probe;
  const auto n = normalize(batch<T>::load(lanes.data()));
  CHECK(probe.failures() == test::assertion_probe::expected(1));
  CHECK(n.lane(2) == dual_quaternion<T>::identity());
  CHECK(n.lane(7) == dual_quaternion<T>::identity());
  const T tol = 32 * epsilon<T> * 10;  // as above
  for (std::size_t i : {std::size_t(0), std::size_t(1), std::size_t(3), std::size_t(5)})
    CHECK(close(n.lane(i), normalize(lanes[i]), tol));
}

TEMPLATE_TEST_CASE("batch: transform_points equals the point sandwich and GLM", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(107);
  // Points ≤ 5√3 moved by |t| ≤ 5√3: values ≤ ~20, a dozen roundings each side.
  const T tol = 64 * epsilon<T> * 20;
  for (int round = 0; round < random_cases / int(batch_lanes<T>) + 1; ++round) {
    std::vector<dual_quaternion<T>> q;
    const auto motions = random_batch<T, batch_lanes<T>>(rng, q);
    vec3_batch<T> points{};
    for (std::size_t i = 0; i < batch_lanes<T>; ++i) points.set_lane(i, rng.vector(T(5)));
    const auto moved = transform_points(motions, points);
    for (std::size_t i = 0; i < batch_lanes<T>; ++i) {
      const vec3<T> p = points.lane(i);
      CHECK(close(moved.lane(i), glm_apply(q[i], p), tol));
      // The sandwich q (O + ε p) q† (Goldman §1.4.1), written out with the library's products.
      const dual_quaternion<T> x{quaternion<T>::identity(), quaternion<T>::pure(p)};
      const auto y = q[i] * x * combined_conjugate(q[i]);
      CHECK(close(moved.lane(i), y.dual.vector() / y.real.w, tol));
    }
  }
}

TEMPLATE_TEST_CASE("transform_points(q, in, out, n): one motion, many points, in place too", "[batch]", float, double) {
  using T = TestType;
  random_source<T> rng(108);
  const T tol = 64 * epsilon<T> * 20;  // as above
  for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(1000)}) {
    const auto q = rng.rigid_motion(T(5));
    std::vector<vec3<T>> in(count), out(count);
    for (auto& p : in) p = rng.vector(T(5));
    transform_points(q, in.data(), out.data(), count);
    for (std::size_t i = 0; i < count; ++i) CHECK(close(out[i], glm_apply(q, in[i]), tol));
    std::vector<vec3<T>> same = in;
    transform_points(q, same.data(), same.data(), count);
    CHECK(same == out);
  }
  const auto q = rng.rigid_motion(T(5));
  const auto a = affine_motion<T>::from(q);
  const vec3<T> p = rng.vector(T(5));
  CHECK(close(a.apply(p), glm_apply(q, p), tol));
  CHECK(close(a.translation, translation_part(q), tol));
}

TEMPLATE_TEST_CASE("one 3x4 kernel: transform_points, the range transform and transform agree", "[batch][motion]", float, double) {
  using T = TestType;
  random_source<T> rng(109);
  // transform_points(q, in, out, n) and the range transform of unit-mass points run the same
  // kernel (affine_motion::apply, S p + 1·t): identical bits. The single-element transform
  // uses the closed form q0 p q0* + t instead; both are R p + t to a dozen roundings of values
  // ≤ 20 (|p| ≤ 5√3, |t| ≤ 5√3), hence 64 ε · 20 as in the tests above.
  const T tol = 64 * epsilon<T> * 20;
  for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(3), std::size_t(17), std::size_t(1001)}) {
    const auto q = rng.rigid_motion(T(5));
    std::vector<vec3<T>> in(count), out(count), vectors_out(count);
    std::vector<point<T>> points(count), points_out(count);
    for (std::size_t i = 0; i < count; ++i) {
      in[i] = rng.vector(T(5));
      points[i] = point<T>::at(in[i]);
    }
    transform_points(q, in.data(), out.data(), count);
    transform(q, points, points_out);
    transform(q, in, vectors_out);  // vec3 elements are vectors: rotated only
    const affine_motion<T> a = affine_motion<T>::from(q);
    for (std::size_t i = 0; i < count; ++i) {
      CHECK(points_out[i].weighted_position == out[i]);
      CHECK(out[i] == a.apply(in[i]));
      CHECK(vectors_out[i] == a.rotate(in[i]));
      CHECK(close(out[i], affine(transform(q, points[i])), tol));
      CHECK(close(out[i], glm_apply(q, in[i]), tol));
      // R v: the point motion minus the translation, against the single-vector transform.
      CHECK(close(vectors_out[i], transform(q, in[i]), tol));
    }
  }
  // A non-unit q̂ (scaled by 3): S = 9 R, exactly the sandwich's |q0|² R (values ≤ 9·20).
  const auto q = rng.rigid_motion(T(5));
  const dual_quaternion<T> scaled = T(3) * q;
  const vec3<T> v = rng.vector(T(5));
  CHECK(close(affine_motion<T>::from(scaled).rotate(v), transform(scaled, v), T(9) * tol));
}

namespace {
/// Inputs of the batch interpolation tests: random motions with every edge case of
/// docs/reliability.md in some lane (identical ends, b = −a, pure translations, a relative
/// half turn, a relative turn of 1e-6 rad, a relative translation, t = 0, 1, ½, and t
/// outside [0, 1]).
template <class T, std::size_t N>
void interpolation_inputs(random_source<T>& rng, std::vector<dual_quaternion<T>>& a, std::vector<dual_quaternion<T>>& b,
                          T (&t)[N]) {
  a.resize(N);
  b.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    a[i] = rng.rigid_motion(T(5));
    b[i] = rng.rigid_motion(T(5));
    t[i] = rng.uniform(T(-0.25), T(1.25));
  }
  static_assert(N >= 8, "interpolation_inputs: every edge case needs a lane");
  const vec3<T> axis = rng.unit_vector();
  b[0] = a[0];
  b[1] = -a[1];
  a[2] = dual_quaternion<T>::translation(rng.vector(T(5)));
  b[2] = dual_quaternion<T>::translation(rng.vector(T(5)));
  b[3] = dual_quaternion<T>::rotation(dualq::test::pi<T>, axis) * a[3];
  b[4] = dual_quaternion<T>::rotation(T(1e-6), axis) * a[4];
  b[5] = dual_quaternion<T>::translation(rng.vector(T(1))) * a[5];
  t[6] = T(0);
  t[7] = T(1);
  t[2] = T(0.5);
}
}  // namespace

TEMPLATE_TEST_CASE("batch: sclerp equals the scalar sclerp lane by lane, edge cases included", "[batch][interpolation]", float, double) {
  using T = TestType;
  constexpr std::size_t N = batch_lanes<T>;
  random_source<T> rng(141);
  // Both sides evaluate the same closed form with the same kernels; the vector path may
  // contract differently into FMAs, so lanes agree to a few dozen roundings of values ≤ ~10.
  const T tol = T(64) * epsilon<T> * T(10);
  for (int round = 0; round < 200; ++round) {
    std::vector<dual_quaternion<T>> a, b;
    T t[N];
    interpolation_inputs(rng, a, b, t);
    const batch<T, N> r = sclerp(batch<T, N>::load(a.data()), batch<T, N>::load(b.data()), t);
    for (std::size_t i = 0; i < N; ++i) {
      INFO("lane " << i << ", t = " << t[i]);
      const dual_quaternion<T> expected = sclerp(a[i], b[i], t[i]);
      CHECK(close(r.lane(i), expected, tol));
      CHECK(is_unit(r.lane(i), T(64) * epsilon<T>));
      if (t[i] == T(0)) CHECK(r.lane(i) == a[i]);
      if (t[i] == T(1)) CHECK((r.lane(i) == b[i] || r.lane(i) == -b[i]));
    }
    // One t for every lane.
    const batch<T, N> half = sclerp(batch<T, N>::load(a.data()), batch<T, N>::load(b.data()), T(0.5));
    for (std::size_t i = 0; i < N; ++i) CHECK(close(half.lane(i), sclerp(a[i], b[i], T(0.5)), tol));
    // Every t in [0, 1] (most random rounds above have a lane outside): the chunks take the
    // interpolation-range kernels, as the scalar sclerp does for each lane.
    T inside[N];
    for (std::size_t i = 0; i < N; ++i) inside[i] = std::fmin(std::fmax(t[i], T(0)), T(1));
    const batch<T, N> in_range = sclerp(batch<T, N>::load(a.data()), batch<T, N>::load(b.data()), inside);
    for (std::size_t i = 0; i < N; ++i) {
      INFO("lane " << i << ", t = " << inside[i]);
      CHECK(close(in_range.lane(i), sclerp(a[i], b[i], inside[i]), tol));
    }
  }
  SECTION("lane counts that are not a register multiple take the portable path") {
    std::vector<dual_quaternion<T>> a, b;
    T t[N];
    interpolation_inputs(rng, a, b, t);  // lanes 0..2: identical ends, b = −a, translations
    const T t3[3] = {t[0], t[1], t[2]};
    const batch<T, 3> r = sclerp(batch<T, 3>::load(a.data()), batch<T, 3>::load(b.data()), t3);
    for (std::size_t i = 0; i < 3; ++i) CHECK(close(r.lane(i), sclerp(a[i], b[i], t[i]), tol));
  }
  SECTION("a non-unit lane is a precondition failure in debug builds, interpolated as sclerp does") {
    std::vector<dual_quaternion<T>> a, b;
    T t[N];
    interpolation_inputs(rng, a, b, t);
    a[5] = T(2) * a[5];
    dualq::test::assertion_probe probe;
    const batch<T, N> r = sclerp(batch<T, N>::load(a.data()), batch<T, N>::load(b.data()), t);
#ifndef NDEBUG
    CHECK(probe.failures() >= 1);
    CHECK(close(r.lane(5), sclerp(normalize(a[5]), b[5], t[5]), tol));
#else
    CHECK(probe.failures() == 0);  // unchecked in release builds
    static_cast<void>(r);
#endif
  }
}

TEMPLATE_TEST_CASE("batch: pow equals the scalar pow lane by lane", "[batch][interpolation]", float, double) {
  using T = TestType;
  constexpr std::size_t N = batch_lanes<T>;
  random_source<T> rng(142);
  // pow(dual_quaternion) goes through log and exp; the batch through the closed form: the same
  // screw to a few dozen roundings of values ≤ ~10 (|t| ≤ 2 doubles the angle at most).
  const T tol = T(128) * epsilon<T> * T(10);
  for (int round = 0; round < 200; ++round) {
    std::vector<dual_quaternion<T>> q(N);
    T t[N];
    for (std::size_t i = 0; i < N; ++i) {
      q[i] = rng.rigid_motion(T(5));
      t[i] = rng.uniform(T(-2), T(2));
    }
    q[0] = dual_quaternion<T>::translation(rng.vector(T(5)));                // pure translation
    q[1] = dual_quaternion<T>::rotation(T(1e-6), rng.unit_vector()) * q[0];  // tiny turn
    q[2] = -q[2];                                                            // scal q0 < 0
    t[3] = T(0);
    const batch<T, N> r = pow(batch<T, N>::load(q.data()), t);
    for (std::size_t i = 0; i < N; ++i) {
      INFO("lane " << i << ", t = " << t[i]);
      CHECK(close(r.lane(i), pow(q[i], t[i]), tol));
      if (t[i] == T(0)) CHECK(r.lane(i) == dual_quaternion<T>::identity());
    }
    const batch<T, N> cube = pow(batch<T, N>::load(q.data()), T(3));
    for (std::size_t i = 0; i < N; ++i) CHECK(close(cube.lane(i), q[i] * q[i] * q[i], tol));
  }
}
