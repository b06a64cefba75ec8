// bench/bench_skinning.cpp — skinning whole meshes (include/dualq/skinning.hpp, docs/skinning.md):
// dualq's DQS and LBS jobs against the usual GLM engine loops.
//
//   skin_10k/float/*   10 000 vertices, in cache (positions + normals + 4 joints + 4 weights ≈ 600 KB)
//   skin_1M/float/*    1 048 576 vertices, streamed (≈ 59 MB in, 25 MB out)
// Every case: 4 influences per vertex, positions and normals (packed float3 arrays), uint16
// joint indices and float weights (packed 4 per vertex, random in [0.01, 1), summing to 1),
// a 64-joint palette of random rigid motions of random sign, fixed seeds. An item is a vertex.
//   dualq_dqs_simd     skin(dqs_job<float>) — the SIMD kernel (AVX2 with -march=native)
//   dualq_dqs_scalar   the scalar kernel of the same job (detail::skin_scalar, the reference)
//   dualq_lbs_simd     skin(lbs_job<float>) — the SIMD LBS kernel on a 3x4 matrix palette
//   glm_mat4_lbs       per vertex M = Σ wᵢ Mᵢ (glm::mat4), p′ = M vec4(p, 1), n′ = M vec4(n, 0)
//   glm_dualquat_dlb   per vertex Σ wᵢ qᵢ (glm::dualquat, signs aligned to the dominant
//                      influence as in the contract), glm::normalize, p′ = q * p, n′ = q.real * n
// Each case first checks its output against its twin (DQS sides against the scalar DQS, LBS
// sides against GLM's LBS) and fails loudly on a mismatch.
#include <algorithm>
#include <cstdint>
#include <map>

#include <dualq/skinning.hpp>

#include "support.hpp"

namespace dualq::bench {
namespace {

using glm_vec3f = glm::vec3;
using glm_vec4f = glm::vec4;
constexpr std::size_t influences = 4;
constexpr std::size_t joints = 64;

struct skin_inputs {
  std::size_t count;
  std::vector<dual_quaternion<float>> palette;
  std::vector<skinning_matrix<float>> matrices;
  std::vector<std::uint16_t> indices;
  std::vector<float> weights;
  std::vector<vec3<float>> positions, normals;
  explicit skin_inputs(std::size_t n) : count(n) {
    test::random_source<float> rng(41);
    for (std::size_t j = 0; j < joints; ++j) {
      dual_quaternion<float> q = rng.rigid_motion(5.0f);
      if (rng.unit_interval() < 0.5f) q = -q;
      palette.push_back(q);
      matrices.push_back(skinning_matrix<float>::from(q));
    }
    for (std::size_t v = 0; v < n; ++v) {
      float w[influences], sum = 0.0f;
      for (std::size_t i = 0; i < influences; ++i) {
        indices.push_back(static_cast<std::uint16_t>(static_cast<std::size_t>(rng.unit_interval() * joints) % joints));
        w[i] = rng.uniform(0.01f, 1.0f);
        sum += w[i];
      }
      for (const float x : w) weights.push_back(x / sum);
      positions.push_back(rng.vector(5.0f));
      normals.push_back(rng.unit_vector());
    }
  }
};
const skin_inputs& skin_in(std::size_t count) {
  static const skin_inputs small(10000);
  static const skin_inputs large(std::size_t(1) << 20);
  return count == 10000 ? small : large;
}
// Positions ≤ 5√3 moved by translations ≤ 5√3 (values ≤ ~20): a few dozen roundings per side;
// LBS sides compare matrices blended in different orders.
constexpr double skin_tolerance = tolerance<float>(64, 20);

struct outputs {
  std::vector<vec3<float>> positions, normals;
  explicit outputs(std::size_t n) : positions(n), normals(n) {}
};

template <class Palette>
skinning_job<Palette, std::uint16_t, float> make_job(const skin_inputs& in, const Palette* palette, outputs& out) {
  skinning_job<Palette, std::uint16_t, float> job;
  job.vertex_count = in.count;
  job.influence_count = influences;
  job.palette = palette;
  job.palette_size = joints;
  job.joint_indices = strided_span<const std::uint16_t>::packed(in.indices.data(), in.count, influences);
  job.joint_weights = strided_span<const float>::packed(in.weights.data(), in.count, influences);
  job.in_positions = strided_span<const float>::packed(&in.positions[0].x, in.count, 3);
  job.out_positions = strided_span<float>::packed(&out.positions[0].x, in.count, 3);
  job.in_normals = strided_span<const float>::packed(&in.normals[0].x, in.count, 3);
  job.out_normals = strided_span<float>::packed(&out.normals[0].x, in.count, 3);
  return job;
}

/// The reference outputs: the scalar DQS kernel (DQS sides) and GLM's LBS (LBS sides).
const outputs& dqs_reference(std::size_t count) {
  static std::map<std::size_t, outputs> cache;
  auto it = cache.find(count);
  if (it != cache.end()) return it->second;
  const auto& in = skin_in(count);
  outputs out(count);
  detail::skin_scalar(make_job(in, in.palette.data(), out), 0, count);
  return cache.emplace(count, std::move(out)).first->second;
}

void glm_lbs_loop(const skin_inputs& in, const std::vector<glm::mat4>& m, std::vector<glm_vec3f>& p,
                  std::vector<glm_vec3f>& n) {
  const std::uint16_t* j = in.indices.data();
  const float* w = in.weights.data();
  for (std::size_t v = 0; v < in.count; ++v, j += influences, w += influences) {
    const glm::mat4 b = w[0] * m[j[0]] + w[1] * m[j[1]] + w[2] * m[j[2]] + w[3] * m[j[3]];
    const vec3<float>& x = in.positions[v];
    const vec3<float>& y = in.normals[v];
    p[v] = glm_vec3f(b * glm_vec4f(x.x, x.y, x.z, 1.0f));
    n[v] = glm_vec3f(b * glm_vec4f(y.x, y.y, y.z, 0.0f));
  }
}
const outputs& lbs_reference(std::size_t count) {
  static std::map<std::size_t, outputs> cache;
  auto it = cache.find(count);
  if (it != cache.end()) return it->second;
  const auto& in = skin_in(count);
  std::vector<glm::mat4> m;
  for (const auto& q : in.palette) m.push_back(glm_matrix_of(q));
  std::vector<glm_vec3f> p(count), n(count);
  glm_lbs_loop(in, m, p, n);
  outputs out(count);
  for (std::size_t v = 0; v < count; ++v) {
    out.positions[v] = from_glm(p[v]);
    out.normals[v] = from_glm(n[v]);
  }
  return cache.emplace(count, std::move(out)).first->second;
}

bool check(benchmark::State& state, const outputs& got, const outputs& expected, const char* what) {
  const double d = std::max(max_difference(got.positions, expected.positions), max_difference(got.normals, expected.normals));
  return agree(state, d, skin_tolerance, what);
}

void skin_dqs_simd(benchmark::State& state, std::size_t count) {
  const auto& in = skin_in(count);
  outputs out(count);
  const auto job = make_job(in, in.palette.data(), out);
  skin(job);
  if (!check(state, out, dqs_reference(count), "DQS SIMD vs DQS scalar")) return;
  for (auto _ : state) {
    skin(job);
    escape(out.positions);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

void skin_dqs_scalar(benchmark::State& state, std::size_t count) {
  const auto& in = skin_in(count);
  outputs out(count);
  const auto job = make_job(in, in.palette.data(), out);
  for (auto _ : state) {
    detail::skin_scalar(job, 0, count);
    escape(out.positions);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

void skin_lbs_simd(benchmark::State& state, std::size_t count) {
  const auto& in = skin_in(count);
  outputs out(count);
  const auto job = make_job(in, in.matrices.data(), out);
  skin(job);
  if (!check(state, out, lbs_reference(count), "dualq LBS vs GLM LBS")) return;
  for (auto _ : state) {
    skin(job);
    escape(out.positions);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

void skin_glm_mat4_lbs(benchmark::State& state, std::size_t count) {
  const auto& in = skin_in(count);
  std::vector<glm::mat4> m;
  for (const auto& q : in.palette) m.push_back(glm_matrix_of(q));
  std::vector<glm_vec3f> p(count), n(count);
  for (auto _ : state) {
    glm_lbs_loop(in, m, p, n);
    escape(p);
    escape(n);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

void glm_dlb_loop(const skin_inputs& in, const std::vector<glm::dualquat>& q, std::vector<glm_vec3f>& p,
                  std::vector<glm_vec3f>& n) {
  const std::uint16_t* j = in.indices.data();
  const float* w = in.weights.data();
  for (std::size_t v = 0; v < in.count; ++v, j += influences, w += influences) {
    std::size_t d = 0;
    for (std::size_t i = 1; i < influences; ++i)
      if (w[i] > w[d]) d = i;
    const glm::quat& pivot = q[j[d]].real;
    glm::dualquat b(glm::quat(0, 0, 0, 0), glm::quat(0, 0, 0, 0));
    for (std::size_t i = 0; i < influences; ++i) {
      const glm::dualquat& x = q[j[i]];
      const float s = glm::dot(x.real, pivot) < 0.0f ? -w[i] : w[i];
      b.real = b.real + s * x.real;
      b.dual = b.dual + s * x.dual;
    }
    b = glm::normalize(b);
    const vec3<float>& x = in.positions[v];
    const vec3<float>& y = in.normals[v];
    p[v] = b * glm_vec3f(x.x, x.y, x.z);
    n[v] = b.real * glm_vec3f(y.x, y.y, y.z);
  }
}

void skin_glm_dualquat_dlb(benchmark::State& state, std::size_t count) {
  const auto& in = skin_in(count);
  std::vector<glm::dualquat> q;
  for (const auto& x : in.palette) q.push_back(to_glm(x));
  std::vector<glm_vec3f> p(count), n(count);
  glm_dlb_loop(in, q, p, n);
  outputs got(count);
  for (std::size_t v = 0; v < count; ++v) {
    got.positions[v] = from_glm(p[v]);
    got.normals[v] = from_glm(n[v]);
  }
  if (!check(state, got, dqs_reference(count), "GLM DLB vs dualq DQS")) return;
  for (auto _ : state) {
    glm_dlb_loop(in, q, p, n);
    escape(p);
    escape(n);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

void register_float() {
  for (const std::size_t count : {std::size_t(10000), std::size_t(1) << 20}) {
    const std::string family = count == 10000 ? "skin_10k" : "skin_1M";
    add<float>(family, "dualq_dqs_simd", [count](benchmark::State& s) { skin_dqs_simd(s, count); });
    add<float>(family, "dualq_dqs_scalar", [count](benchmark::State& s) { skin_dqs_scalar(s, count); });
    add<float>(family, "dualq_lbs_simd", [count](benchmark::State& s) { skin_lbs_simd(s, count); });
    add<float>(family, "glm_mat4_lbs", [count](benchmark::State& s) { skin_glm_mat4_lbs(s, count); });
    add<float>(family, "glm_dualquat_dlb", [count](benchmark::State& s) { skin_glm_dualquat_dlb(s, count); });
  }
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_float, [] {});
}
