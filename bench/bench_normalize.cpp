// bench/bench_normalize.cpp — renormalizing drifted dual quaternions: dualq against GLM.
//
//   normalize_1024/<T>/*   1024 independent out[i] = normalize(in[i]) on dual quaternions
//                          whose 8 components drifted by up to ±1e-3 (both unit conditions
//                          broken: |q0| ≠ 1 and q0·q1 ≠ 0)
// GLM side: glm::normalize(dualquat) = q / |q0|, which restores |q0| = 1 only.
// dualq sides: normalize(dual_quaternion) (Goldman §1.5.2: restores |q0| = 1 and q0·q1 = 0) on an
// array of structures, and normalize(batch) (the same formula, lane-wise) on SoA batches.
// Both sides describe the same motion afterwards (the orthogonalization changes only the
// scalar part of q1 q0*, not the translation 2 vec(q1 q0*)), which is what is compared.
#include <dualq/batch.hpp>

#include "support.hpp"

namespace dualq::bench {
namespace {

constexpr std::size_t count = 1024;
template <class T> using glm_dualquat = glm::tdualquat<T, glm::defaultp>;

template <class T>
struct normalize_inputs {
  std::vector<dual_quaternion<T>> drifted;
  std::vector<rigid12<T>> reference;  // from GLM's normalize
  normalize_inputs() {
    test::random_source<T> rng(41);
    for (const auto& q : random_motions<T>(count, 42)) drifted.push_back(q + T(1e-3) * rng.any_dual_quaternion(T(1)));
    for (const auto& q : drifted) reference.push_back(to_rigid12(glm::normalize(to_glm(q))));
  }
};
template <class T>
const normalize_inputs<T>& inputs() {
  static const normalize_inputs<T> in;
  return in;
}
// Unit results with translations ≤ ~10: a dozen roundings of values ≤ 10.
template <class T> constexpr double normalize_tolerance = tolerance<T>(32, 10);

/// Fails unless every result satisfies both unit conditions.
template <class T>
bool both_unit(benchmark::State& state, const std::vector<dual_quaternion<T>>& v) {
  double worst = 0;
  for (const auto& q : v)
    worst = std::fmax(worst, std::fmax(std::fabs(double(dot(q.real, q.real)) - 1), std::fabs(double(dot(q.real, q.dual)))));
  return agree(state, worst, tolerance<T>(16, 10), "unit conditions |q0|^2 = 1 and q0.q1 = 0 after dualq normalize");
}

template <class T>
void normalize_glm(benchmark::State& state) {
  const auto& in = inputs<T>();
  std::vector<glm_dualquat<T>> src, dst(count);
  for (const auto& q : in.drifted) src.push_back(to_glm(q));
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = glm::normalize(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void normalize_dualq_scalar(benchmark::State& state) {
  const auto& in = inputs<T>();
  std::vector<dual_quaternion<T>> src = in.drifted, dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = normalize(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& q : dst) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, in.reference), normalize_tolerance<T>, "dualq normalize vs glm normalize")) return;
  if (!both_unit(state, dst)) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = normalize(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void normalize_dualq_batch(benchmark::State& state) {
  using batch_t = batch<T>;
  constexpr std::size_t lanes = batch_t::lanes;
  const auto& in = inputs<T>();
  std::vector<batch_t> src(count / lanes), dst(count / lanes);
  for (std::size_t k = 0; k < src.size(); ++k) src[k] = batch_t::load(&in.drifted[k * lanes]);
  for (std::size_t k = 0; k < src.size(); ++k) dst[k] = normalize(src[k]);
  std::vector<dual_quaternion<T>> flat(count);
  for (std::size_t k = 0; k < dst.size(); ++k) dst[k].store(&flat[k * lanes]);
  std::vector<rigid12<T>> got;
  for (const auto& q : flat) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, in.reference), normalize_tolerance<T>, "dualq batch normalize vs glm normalize")) return;
  if (!both_unit(state, flat)) return;
  for (auto _ : state) {
    for (std::size_t k = 0; k < src.size(); ++k) dst[k] = normalize(src[k]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void register_all() {
  add<T>("normalize_1024", "glm_normalize", normalize_glm<T>);
  add<T>("normalize_1024", "dualq_scalar", normalize_dualq_scalar<T>);
  add<T>("normalize_1024", "dualq_batch", normalize_dualq_batch<T>);
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_all<float>, dualq::bench::register_all<double>);
}
