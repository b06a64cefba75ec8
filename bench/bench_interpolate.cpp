// bench/bench_interpolate.cpp — interpolating and blending rigid motions: dualq against GLM.
//
//   sclerp_256/<T>/*   256 interpolations out[i] = interpolate(a[i], b[i], t[i]); the inputs
//                      include the edge cases of Goldman §1.6 (identical ends, b = −a, pure
//                      translations, a relative half turn, a relative turn of 1e-6 rad,
//                      t = 0 and t = 1)
//     glm_matrix_route   the ends as glm::mat4: decompose (quat_cast of the 3x3 block, the
//                        translation column) → slerp + lerp → recompose (mat4_cast)
//     dualq_sclerp       sclerp(a, b, t) (interpolation.hpp, Goldman §1.6.3)
//     dualq_batch        sclerp(batch a, batch b, t[lanes]) (batch.hpp): the same interpolations
//                        lane-wise, 16 floats / 8 doubles per batch (inputs stored as batches)
//     Both take the shortest arc and give the same rotation; the translations differ by
//     design (linear against along the screw), so rotations and the ends are compared, and
//     every output must be finite.
//   blend2_256, blend4_256/<T>/*   256 blends of 2 or 4 motions with random weights
//     glm_dualquat       DLB with GLM: Σ wᵢ qᵢ (sign-aligned to the largest weight), glm::normalize
//     glm_mat4_lbs       linear blend skinning Σ wᵢ Mᵢ on glm::mat4 (not rigid; the usual
//                        matrix route, checked against the same sum of dualq's matrices)
//     dualq_blend        blend(std::array<dual_quaternion, N>, std::array<T, N>) (DLB, 1.6.3)
#include <array>

#include <dualq/batch.hpp>
#include <dualq/interpolation.hpp>

#include "support.hpp"

namespace dualq::bench {
namespace {

constexpr std::size_t count = 256;
template <class T> using glm_vec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using glm_vec4 = glm::vec<4, T, glm::defaultp>;
template <class T> using glm_mat3 = glm::mat<3, 3, T, glm::defaultp>;
template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using glm_quat = glm::qua<T, glm::defaultp>;
template <class T> using glm_dualquat = glm::tdualquat<T, glm::defaultp>;

// ---- ScLERP ------------------------------------------------------------------------------
template <class T>
struct sclerp_inputs {
  std::vector<dual_quaternion<T>> a, b;
  std::vector<T> t;
  std::vector<bool> half_turn;  // relative rotation by π: either direction is valid
  sclerp_inputs() {
    test::random_source<T> rng(51);
    a = random_motions<T>(count, 52);
    b = random_motions<T>(count, 53);
    for (std::size_t i = 0; i < count; ++i) t.push_back(rng.unit_interval());
    half_turn.assign(count, false);
    const vec3<T> axis = rng.unit_vector();
    b[0] = a[0];                                               // identical ends
    b[1] = -a[1];                                              // the same motion, other sign
    a[2] = dual_quaternion<T>::translation(rng.vector(T(5)));  // pure translations
    b[2] = dual_quaternion<T>::translation(rng.vector(T(5)));
    b[3] = dual_quaternion<T>::rotation(test::pi<T>, axis) * a[3];  // relative half turn
    half_turn[3] = true;
    b[4] = dual_quaternion<T>::rotation(T(1e-6), axis) * a[4];        // tiny relative turn
    b[5] = dual_quaternion<T>::translation(rng.vector(T(1))) * a[5];  // relative translation
    t[6] = T(0);
    t[7] = T(1);
    t[8] = T(0.5);
  }
};
template <class T>
const sclerp_inputs<T>& sclerp_in() {
  static const sclerp_inputs<T> in;
  return in;
}
// Rotations of unit quaternions after ~30 roundings (acos/sin or atan2/sin/cos on both sides).
template <class T> constexpr double rotation_tolerance = tolerance<T>(256, 1);

template <class T>
bool finite(const rigid12<T>& r) {
  for (T x : r.m)
    if (!std::isfinite(x)) return false;
  return true;
}

/// Compares rotation blocks (and, at t = 0 or 1, the whole motion); NaN anywhere fails.
template <class T>
bool check_interpolations(benchmark::State& state, const std::vector<rigid12<T>>& got,
                          const std::vector<rigid12<T>>& other, const char* what) {
  const auto& in = sclerp_in<T>();
  double worst = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!finite(got[i]) || !finite(other[i])) worst = std::numeric_limits<double>::infinity();
    const bool end = in.t[i] == T(0) || in.t[i] == T(1);
    for (int k = 0; k < 12; ++k) {
      const bool translation = k % 4 == 3;
      if (translation && !end) continue;
      if (in.half_turn[i] && !end) continue;
      worst = std::fmax(worst, std::fabs(double(got[i].m[k]) - double(other[i].m[k])) / (translation ? 10.0 : 1.0));
    }
  }
  return agree(state, worst, rotation_tolerance<T>, what);
}

template <class T>
glm_mat4<T> matrix_route(const glm_mat4<T>& a, const glm_mat4<T>& b, T t) {
  const glm_quat<T> qa = glm::quat_cast(glm_mat3<T>(a));
  const glm_quat<T> qb = glm::quat_cast(glm_mat3<T>(b));
  const glm_vec3<T> ta(a[3]), tb(b[3]);
  glm_mat4<T> m = glm::mat4_cast(glm::slerp(qa, qb, t));
  m[3] = glm_vec4<T>(glm::mix(ta, tb, t), T(1));
  return m;
}

template <class T>
std::vector<rigid12<T>> sclerp_reference() {
  const auto& in = sclerp_in<T>();
  std::vector<rigid12<T>> r;
  for (std::size_t i = 0; i < count; ++i) r.push_back(to_rigid12(sclerp(in.a[i], in.b[i], in.t[i])));
  return r;
}
template <class T>
std::vector<rigid12<T>> matrix_route_reference() {
  const auto& in = sclerp_in<T>();
  std::vector<rigid12<T>> r;
  for (std::size_t i = 0; i < count; ++i) r.push_back(to_rigid12(matrix_route(glm_matrix_of(in.a[i]), glm_matrix_of(in.b[i]), in.t[i])));
  return r;
}

template <class T>
void sclerp_glm_matrix_route(benchmark::State& state) {
  const auto& in = sclerp_in<T>();
  std::vector<glm_mat4<T>> a, b, out(count);
  std::vector<T> t = in.t;
  for (std::size_t i = 0; i < count; ++i) {
    a.push_back(glm_matrix_of(in.a[i]));
    b.push_back(glm_matrix_of(in.b[i]));
  }
  for (std::size_t i = 0; i < count; ++i) out[i] = matrix_route(a[i], b[i], t[i]);
  std::vector<rigid12<T>> got;
  for (const auto& m : out) got.push_back(to_rigid12(m));
  if (!check_interpolations(state, got, sclerp_reference<T>(), "glm matrix route vs dualq sclerp")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = matrix_route(a[i], b[i], t[i]);
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void sclerp_dualq(benchmark::State& state) {
  const auto& in = sclerp_in<T>();
  std::vector<dual_quaternion<T>> a = in.a, b = in.b, out(count);
  std::vector<T> t = in.t;
  for (std::size_t i = 0; i < count; ++i) out[i] = sclerp(a[i], b[i], t[i]);
  std::vector<rigid12<T>> got;
  for (const auto& q : out) got.push_back(to_rigid12(q));
  if (!check_interpolations(state, got, matrix_route_reference<T>(), "dualq sclerp vs glm matrix route")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = sclerp(a[i], b[i], t[i]);
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void sclerp_dualq_batch(benchmark::State& state) {
  using batch_t = batch<T>;
  constexpr std::size_t lanes = batch_t::lanes;
  const auto& in = sclerp_in<T>();
  std::vector<batch_t> a(count / lanes), b(count / lanes), out(count / lanes);
  struct lane_parameters {
    T t[lanes];
  };
  std::vector<lane_parameters> t(count / lanes);
  for (std::size_t k = 0; k < a.size(); ++k) {
    a[k] = batch_t::load(&in.a[k * lanes]);
    b[k] = batch_t::load(&in.b[k * lanes]);
    for (std::size_t i = 0; i < lanes; ++i) t[k].t[i] = in.t[k * lanes + i];
  }
  const auto run = [&] {
    for (std::size_t k = 0; k < a.size(); ++k) out[k] = sclerp(a[k], b[k], t[k].t);
  };
  run();
  std::vector<rigid12<T>> got;
  for (const auto& o : out)
    for (std::size_t i = 0; i < lanes; ++i) got.push_back(to_rigid12(o.lane(i)));
  if (!check_interpolations(state, got, matrix_route_reference<T>(), "dualq batch sclerp vs glm matrix route")) return;
  for (auto _ : state) {
    run();
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

// ---- blending -----------------------------------------------------------------------------
template <class T, std::size_t N>
struct blend_inputs {
  std::vector<std::array<dual_quaternion<T>, N>> motions;
  std::vector<std::array<T, N>> weights;
  blend_inputs() {
    test::random_source<T> rng(60 + N);
    const auto pool = random_motions<T>(count * N, 70 + N);
    for (std::size_t i = 0; i < count; ++i) {
      std::array<dual_quaternion<T>, N> m{};
      std::array<T, N> w{};
      T sum = 0;
      for (std::size_t k = 0; k < N; ++k) {
        m[k] = pool[i * N + k];
        w[k] = T(0.1) + rng.unit_interval();
        sum += w[k];
      }
      for (auto& x : w) x /= sum;
      motions.push_back(m);
      weights.push_back(w);
    }
  }
};
template <class T, std::size_t N>
const blend_inputs<T, N>& blend_in() {
  static const blend_inputs<T, N> in;
  return in;
}
// Unit results of ≤ 4 weighted sums and a renormalization, translations ≤ ~10.
template <class T> constexpr double blend_tolerance = tolerance<T>(64, 10);

template <class T, std::size_t N>
glm_dualquat<T> glm_dlb(const std::array<glm_dualquat<T>, N>& q, const std::array<T, N>& w) {
  // Sign-aligned to the dominant influence (largest weight, the first of equal ones), as dualq.
  std::size_t d = 0;
  for (std::size_t k = 1; k < N; ++k)
    if (std::fabs(w[k]) > std::fabs(w[d])) d = k;
  glm_dualquat<T> sum = q[d] * w[d];
  for (std::size_t k = 0; k < N; ++k)
    if (k != d) sum = sum + q[k] * (glm::dot(q[k].real, q[d].real) < T(0) ? -w[k] : w[k]);
  return glm::normalize(sum);
}
template <class T, std::size_t N>
glm_mat4<T> glm_lbs(const std::array<glm_mat4<T>, N>& m, const std::array<T, N>& w) {
  glm_mat4<T> sum = m[0] * w[0];
  for (std::size_t k = 1; k < N; ++k) sum += m[k] * w[k];
  return sum;
}

template <class T, std::size_t N>
std::vector<rigid12<T>> blend_reference() {
  const auto& in = blend_in<T, N>();
  std::vector<rigid12<T>> r;
  for (std::size_t i = 0; i < count; ++i) r.push_back(to_rigid12(blend(in.motions[i], in.weights[i])));
  return r;
}

template <class T, std::size_t N>
void blend_glm_dualquat(benchmark::State& state) {
  const auto& in = blend_in<T, N>();
  std::vector<std::array<glm_dualquat<T>, N>> q(count);
  std::vector<std::array<T, N>> w = in.weights;
  std::vector<glm_dualquat<T>> out(count);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < N; ++k) q[i][k] = to_glm(in.motions[i][k]);
  for (std::size_t i = 0; i < count; ++i) out[i] = glm_dlb(q[i], w[i]);
  std::vector<rigid12<T>> got;
  for (const auto& x : out) got.push_back(to_rigid12(x));
  if (!agree(state, max_difference(got, blend_reference<T, N>()), blend_tolerance<T>, "glm DLB vs dualq blend")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = glm_dlb(q[i], w[i]);
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T, std::size_t N>
void blend_glm_mat4_lbs(benchmark::State& state) {
  const auto& in = blend_in<T, N>();
  std::vector<std::array<glm_mat4<T>, N>> m(count);
  std::vector<std::array<T, N>> w = in.weights;
  std::vector<glm_mat4<T>> out(count);
  std::vector<rigid12<T>> expected(count);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < N; ++k) {
      m[i][k] = glm_matrix_of(in.motions[i][k]);
      const rigid12<T> r = to_rigid12(in.motions[i][k]);
      for (int e = 0; e < 12; ++e) expected[i].m[e] += w[i][k] * r.m[e];
    }
  for (std::size_t i = 0; i < count; ++i) out[i] = glm_lbs(m[i], w[i]);
  std::vector<rigid12<T>> got;
  for (const auto& x : out) got.push_back(to_rigid12(x));
  if (!agree(state, max_difference(got, expected), blend_tolerance<T>, "glm LBS vs the weighted sum of dualq matrices")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = glm_lbs(m[i], w[i]);
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T, std::size_t N>
void blend_dualq(benchmark::State& state) {
  const auto& in = blend_in<T, N>();
  std::vector<std::array<dual_quaternion<T>, N>> q = in.motions;
  std::vector<std::array<T, N>> w = in.weights;
  std::vector<dual_quaternion<T>> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = blend(q[i], w[i]);
  std::vector<rigid12<T>> glm_side;
  for (std::size_t i = 0; i < count; ++i) {
    std::array<glm_dualquat<T>, N> g{};
    for (std::size_t k = 0; k < N; ++k) g[k] = to_glm(q[i][k]);
    glm_side.push_back(to_rigid12(glm_dlb(g, w[i])));
  }
  std::vector<rigid12<T>> got;
  for (const auto& x : out) got.push_back(to_rigid12(x));
  if (!agree(state, max_difference(got, glm_side), blend_tolerance<T>, "dualq blend vs glm DLB")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = blend(q[i], w[i]);
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void register_all() {
  add<T>("sclerp_256", "glm_matrix_route", sclerp_glm_matrix_route<T>);
  add<T>("sclerp_256", "dualq_sclerp", sclerp_dualq<T>);
  add<T>("sclerp_256", "dualq_batch", sclerp_dualq_batch<T>);
  add<T>("blend2_256", "glm_dualquat", blend_glm_dualquat<T, 2>);
  add<T>("blend2_256", "glm_mat4_lbs", blend_glm_mat4_lbs<T, 2>);
  add<T>("blend2_256", "dualq_blend", blend_dualq<T, 2>);
  add<T>("blend4_256", "glm_dualquat", blend_glm_dualquat<T, 4>);
  add<T>("blend4_256", "glm_mat4_lbs", blend_glm_mat4_lbs<T, 4>);
  add<T>("blend4_256", "dualq_blend", blend_dualq<T, 4>);
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_all<float>, dualq::bench::register_all<double>);
}
