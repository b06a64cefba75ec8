// bench/support.hpp — shared plumbing of the benchmark binaries (bench/bench_*.cpp).
//
// Naming: every case is registered as "<family>/<type>/<side>_<variant>", e.g.
// "compose_1024/float/glm_mat4" and "compose_1024/float/dualq_batch". bench/report pairs
// each dualq_* row with the glm_* rows of the same family and type (ratios are only taken
// inside one binary and one run). Every case reports items_per_second, where an item is
// one product, one point, one normalization, ...; the report prints ns per item.
//
// Correctness first: each case computes its result once before timing and compares it with
// its twin on the other side (GLM against dualq, dualq against GLM). On a mismatch it calls
// state.SkipWithError, which Google Benchmark prints as an error row and the report turns
// into a failure.
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>

#include "../tests/support/random.hpp"

namespace dualq::bench {

template <class T> constexpr const char* type_name = "float";
template <> constexpr const char* type_name<double> = "double";

/// Registers `fn` as "<family>/<type>/<side_variant>".
template <class T, class F>
void add(const std::string& family, const std::string& side_variant, F fn) {
  benchmark::RegisterBenchmark((family + "/" + type_name<T> + "/" + side_variant).c_str(),
                               std::function<void(benchmark::State&)>(fn));
}

/// A rigid motion as the 12 numbers of its 3x4 matrix [R | t], row-major: the common form in
/// which both sides' results are compared.
template <class T>
struct rigid12 {
  T m[12];
};

template <class T>
rigid12<T> to_rigid12(const dual_quaternion<T>& q) {
  const mat3<T> r = to_mat3(q.real);
  const vec3<T> t = translation_part(q);
  return {{r(0, 0), r(0, 1), r(0, 2), t.x, r(1, 0), r(1, 1), r(1, 2), t.y, r(2, 0), r(2, 1), r(2, 2), t.z}};
}
template <class T>
rigid12<T> to_rigid12(const glm::mat<4, 4, T, glm::defaultp>& g) {
  return {{g[0][0], g[1][0], g[2][0], g[3][0], g[0][1], g[1][1], g[2][1], g[3][1], g[0][2], g[1][2], g[2][2], g[3][2]}};
}
template <class T>
rigid12<T> to_rigid12(const glm::tdualquat<T, glm::defaultp>& q) { return to_rigid12(from_glm(q)); }

/// The GLM 4x4 matrix of a unit dual quaternion, built from GLM's own quaternion cast.
template <class T>
glm::mat<4, 4, T, glm::defaultp> glm_matrix_of(const dual_quaternion<T>& q) {
  glm::mat<4, 4, T, glm::defaultp> m = glm::mat4_cast(to_glm(q.real));
  const vec3<T> t = translation_part(q);
  m[3] = glm::vec<4, T, glm::defaultp>(t.x, t.y, t.z, T(1));
  return m;
}

/// Largest absolute difference of two sequences of rigid12 (∞-norm over everything).
template <class T>
T max_difference(const std::vector<rigid12<T>>& a, const std::vector<rigid12<T>>& b) {
  if (a.size() != b.size()) return std::numeric_limits<T>::infinity();
  T worst = T(0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 12; ++k) {
      const T d = std::fabs(a[i].m[k] - b[i].m[k]);
      if (!(d <= worst)) worst = d;  // NaN propagates as "worst"
    }
  return worst;
}
template <class T>
T max_difference(const std::vector<vec3<T>>& a, const std::vector<vec3<T>>& b) {
  if (a.size() != b.size()) return std::numeric_limits<T>::infinity();
  T worst = T(0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const T d = max_abs(a[i] - b[i]);
    if (!(d <= worst)) worst = d;
  }
  return worst;
}

/// Fails the case loudly unless `difference` ≤ `tolerance` (false for NaN). Returns true
/// when the case may run.
inline bool agree(benchmark::State& state, double difference, double tolerance, const char* what) {
  if (difference <= tolerance) return true;
  static thread_local char message[256];
  std::snprintf(message, sizeof message, "results differ: %s, max |difference| = %g > tolerance %g", what,
                difference, tolerance);
  state.SkipWithError(message);
  return false;
}

/// Tolerance for comparing the two sides: `roundings` roundings of values of size `scale`.
template <class T>
constexpr double tolerance(double roundings, double scale) { return roundings * double(epsilon<T>) * scale; }

/// `count` random rigid motions with translations in [−5, 5).
template <class T>
std::vector<dual_quaternion<T>> random_motions(std::size_t count, std::uint64_t seed) {
  test::random_source<T> rng(seed);
  std::vector<dual_quaternion<T>> v(count);
  for (auto& q : v) q = rng.rigid_motion(T(5));
  return v;
}
/// `count` random points with coordinates in [−5, 5).
template <class T>
std::vector<vec3<T>> random_points(std::size_t count, std::uint64_t seed) {
  test::random_source<T> rng(seed);
  std::vector<vec3<T>> v(count);
  for (auto& p : v) p = rng.vector(T(5));
  return v;
}

/// Keeps every byte of `v` observable: the optimizer must compute it, and may not assume it
/// unchanged across iterations.
template <class V>
void escape(V& v) {
  benchmark::DoNotOptimize(v.data());
  benchmark::ClobberMemory();
}

/// The main() of every benchmark binary: registers the float and the double cases (float
/// first, so the report lists them in that order), then runs Google Benchmark.
template <class RegisterFloat, class RegisterDouble>
int run_benchmarks(int argc, char** argv, RegisterFloat register_float, RegisterDouble register_double) {
  register_float();
  register_double();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace dualq::bench
