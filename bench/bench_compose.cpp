// bench/bench_compose.cpp — composing rigid motions: dualq against GLM in one binary.
//
//   compose_1024/<T>/*   1024 independent products out[i] = a[i] * b[i] (throughput)
//   chain_16/<T>/*       one dependent chain acc = q[15] * (… * (q[0] * start)) per iteration
//                        (latency: each product waits for the previous one)
// GLM sides: glm::mat4 * glm::mat4 and glm::dualquat * glm::dualquat (GLM's defaults).
// dualq sides: dual_quaternion * dual_quaternion (array of structures) and batch * batch
// (structure of arrays, bench batch.hpp), on the same motions.
#include <dualq/batch.hpp>

#include "support.hpp"

namespace dualq::bench {
namespace {

constexpr std::size_t products = 1024;
constexpr std::size_t chain_length = 16;

template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using glm_dualquat = glm::tdualquat<T, glm::defaultp>;

/// The two input sequences and the reference products, the same for every case.
template <class T>
struct compose_inputs {
  std::vector<dual_quaternion<T>> a = random_motions<T>(products, 11);
  std::vector<dual_quaternion<T>> b = random_motions<T>(products, 12);
  std::vector<rigid12<T>> reference;  // rigid12 of a[i] * b[i], from the dualq scalar product
  compose_inputs() {
    for (std::size_t i = 0; i < products; ++i) reference.push_back(to_rigid12(a[i] * b[i]));
  }
};
template <class T>
const compose_inputs<T>& inputs() {
  static const compose_inputs<T> in;
  return in;
}
// Products of two motions with |t| ≤ 5√3: entries up to ~20, a dozen roundings each side.
template <class T> constexpr double compose_tolerance = tolerance<T>(64, 20);

template <class T>
std::vector<rigid12<T>> reference_from_glm() {
  const auto& in = inputs<T>();
  std::vector<rigid12<T>> r;
  for (std::size_t i = 0; i < products; ++i) r.push_back(to_rigid12(glm_matrix_of(in.a[i]) * glm_matrix_of(in.b[i])));
  return r;
}

template <class T>
void compose_glm_mat4(benchmark::State& state) {
  const auto& in = inputs<T>();
  std::vector<glm_mat4<T>> a, b, out(products);
  for (std::size_t i = 0; i < products; ++i) {
    a.push_back(glm_matrix_of(in.a[i]));
    b.push_back(glm_matrix_of(in.b[i]));
  }
  for (std::size_t i = 0; i < products; ++i) out[i] = a[i] * b[i];
  std::vector<rigid12<T>> got;
  for (const auto& m : out) got.push_back(to_rigid12(m));
  if (!agree(state, max_difference(got, in.reference), compose_tolerance<T>, "glm mat4 product vs dualq product")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < products; ++i) out[i] = a[i] * b[i];
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * products));
}

template <class T>
void compose_glm_dualquat(benchmark::State& state) {
  const auto& in = inputs<T>();
  std::vector<glm_dualquat<T>> a, b, out(products);
  for (std::size_t i = 0; i < products; ++i) {
    a.push_back(to_glm(in.a[i]));
    b.push_back(to_glm(in.b[i]));
  }
  for (std::size_t i = 0; i < products; ++i) out[i] = a[i] * b[i];
  std::vector<rigid12<T>> got;
  for (const auto& q : out) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, in.reference), compose_tolerance<T>, "glm dualquat product vs dualq product")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < products; ++i) out[i] = a[i] * b[i];
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * products));
}

template <class T>
void compose_dualq_scalar(benchmark::State& state) {
  const auto& in = inputs<T>();
  std::vector<dual_quaternion<T>> a = in.a, b = in.b, out(products);
  for (std::size_t i = 0; i < products; ++i) out[i] = a[i] * b[i];
  std::vector<rigid12<T>> got;
  for (const auto& q : out) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, reference_from_glm<T>()), compose_tolerance<T>, "dualq product vs glm mat4 product")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < products; ++i) out[i] = a[i] * b[i];
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * products));
}

template <class T>
void compose_dualq_batch(benchmark::State& state) {
  using batch_t = batch<T>;
  constexpr std::size_t lanes = batch_t::lanes;
  const auto& in = inputs<T>();
  std::vector<batch_t> a(products / lanes), b(products / lanes), out(products / lanes);
  for (std::size_t k = 0; k < a.size(); ++k) {
    a[k] = batch_t::load(&in.a[k * lanes]);
    b[k] = batch_t::load(&in.b[k * lanes]);
  }
  for (std::size_t k = 0; k < a.size(); ++k) out[k] = a[k] * b[k];
  std::vector<rigid12<T>> got;
  for (const auto& o : out)
    for (std::size_t i = 0; i < lanes; ++i) got.push_back(to_rigid12(o.lane(i)));
  if (!agree(state, max_difference(got, reference_from_glm<T>()), compose_tolerance<T>, "dualq batch product vs glm mat4 product")) return;
  for (auto _ : state) {
    for (std::size_t k = 0; k < a.size(); ++k) out[k] = a[k] * b[k];
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * products));
}

// ---- dependent chains ---------------------------------------------------------------------
template <class T>
struct chain_inputs {
  std::vector<dual_quaternion<T>> factors = random_motions<T>(chain_length, 21);
  dual_quaternion<T> start = random_motions<T>(1, 22)[0];
  rigid12<T> reference{};  // from GLM mat4
  chain_inputs() {
    glm_mat4<T> acc = glm_matrix_of(start);
    for (const auto& q : factors) acc = glm_matrix_of(q) * acc;
    reference = to_rigid12(acc);
  }
};
template <class T>
const chain_inputs<T>& chain() {
  static const chain_inputs<T> in;
  return in;
}
// 16 products of motions: entries up to ~80 (16 translations of ≤ 5√3), ~16×12 roundings.
template <class T> constexpr double chain_tolerance = tolerance<T>(256, 80);

template <class Q, class T>
Q run_chain(const std::vector<Q>& factors, Q acc) {
  for (std::size_t k = 0; k < chain_length; ++k) acc = factors[k] * acc;
  return acc;
}

template <class T>
void chain_glm_mat4(benchmark::State& state) {
  const auto& in = chain<T>();
  std::vector<glm_mat4<T>> factors;
  for (const auto& q : in.factors) factors.push_back(glm_matrix_of(q));
  const glm_mat4<T> start = glm_matrix_of(in.start);
  glm_mat4<T> result = run_chain<glm_mat4<T>, T>(factors, start);
  if (!agree(state, max_difference(std::vector<rigid12<T>>{to_rigid12(result)}, {in.reference}), chain_tolerance<T>, "glm mat4 chain")) return;
  for (auto _ : state) {
    result = run_chain<glm_mat4<T>, T>(factors, start);
    benchmark::DoNotOptimize(result);
    escape(factors);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * chain_length));
}

template <class T>
void chain_glm_dualquat(benchmark::State& state) {
  const auto& in = chain<T>();
  std::vector<glm_dualquat<T>> factors;
  for (const auto& q : in.factors) factors.push_back(to_glm(q));
  const glm_dualquat<T> start = to_glm(in.start);
  glm_dualquat<T> result = run_chain<glm_dualquat<T>, T>(factors, start);
  if (!agree(state, max_difference(std::vector<rigid12<T>>{to_rigid12(result)}, {in.reference}), chain_tolerance<T>, "glm dualquat chain vs glm mat4 chain")) return;
  for (auto _ : state) {
    result = run_chain<glm_dualquat<T>, T>(factors, start);
    benchmark::DoNotOptimize(result);
    escape(factors);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * chain_length));
}

template <class T>
void chain_dualq_scalar(benchmark::State& state) {
  const auto& in = chain<T>();
  std::vector<dual_quaternion<T>> factors = in.factors;
  const dual_quaternion<T> start = in.start;
  dual_quaternion<T> result = run_chain<dual_quaternion<T>, T>(factors, start);
  if (!agree(state, max_difference(std::vector<rigid12<T>>{to_rigid12(result)}, {in.reference}), chain_tolerance<T>, "dualq chain vs glm mat4 chain")) return;
  for (auto _ : state) {
    result = run_chain<dual_quaternion<T>, T>(factors, start);
    benchmark::DoNotOptimize(result);
    escape(factors);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * chain_length));
}

template <class T>
void register_all() {
  add<T>("compose_1024", "glm_mat4", compose_glm_mat4<T>);
  add<T>("compose_1024", "glm_dualquat", compose_glm_dualquat<T>);
  add<T>("compose_1024", "dualq_scalar", compose_dualq_scalar<T>);
  add<T>("compose_1024", "dualq_batch", compose_dualq_batch<T>);
  add<T>("chain_16", "glm_mat4", chain_glm_mat4<T>);
  add<T>("chain_16", "glm_dualquat", chain_glm_dualquat<T>);
  add<T>("chain_16", "dualq_scalar", chain_dualq_scalar<T>);
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_all<float>, dualq::bench::register_all<double>);
}
