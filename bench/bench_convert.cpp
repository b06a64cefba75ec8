// bench/bench_convert.cpp — dual quaternion ↔ 4x4 matrix: dualq against GLM.
//
//   to_mat4_1024/<T>/*     1024 unit dual quaternions to 4x4 matrices
//     glm_mat3x4_cast        GLM's own dualquat → matrix (glm::mat3x4_cast), widened to a mat4
//     dualq_to_mat4          to_mat4(q) (convert.hpp, Goldman §1.9.2)
//   from_mat4_1024/<T>/*   1024 rigid 4x4 matrices to unit dual quaternions
//     glm_dualquat_cast      GLM's own matrix → dualquat (glm::dualquat_cast of the 3x4 rows),
//                            no rigidity check
//     dualq_from_mat4        from_mat4(m), the asserting form (checks rigidity first in every
//                            build: |c0|² − 1, |c1|² − 1, c0·c1, c0 × c1 − c2, bottom row,
//                            finiteness), then Shepperd's method, the row normalized by 1/|Kₖ|
//     dualq_try_from_mat4    try_from_mat4(m) → std::optional: the same check and formula
//     dualq_from_rigid_mat4  from_rigid_mat4(m): no check (matrices known to be rigid), the
//                            row normalized by 1/(2 √Kₖₖ), like glm_dualquat_cast
#include <dualq/convert.hpp>

#include "support.hpp"

// glm::mat3x4_cast calls length2(quat), declared in gtx/quaternion.hpp (GLM 0.9.9.8 does not
// include it itself).
#include <glm/gtx/quaternion.hpp>

namespace dualq::bench {
namespace {

constexpr std::size_t count = 1024;
template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using glm_mat3x4 = glm::mat<3, 4, T, glm::defaultp>;
template <class T> using glm_mat4x3 = glm::mat<4, 3, T, glm::defaultp>;
template <class T> using glm_dualquat = glm::tdualquat<T, glm::defaultp>;

template <class T>
const std::vector<dual_quaternion<T>>& motions() {
  static const std::vector<dual_quaternion<T>> m = random_motions<T>(count, 81);
  return m;
}
template <class T>
std::vector<rigid12<T>> reference() {
  std::vector<rigid12<T>> r;
  for (const auto& q : motions<T>()) r.push_back(to_rigid12(glm_matrix_of(q)));
  return r;
}
// Matrices of unit motions, translations ≤ ~10: a dozen roundings.
template <class T> constexpr double convert_tolerance = tolerance<T>(32, 10);

template <class T>
glm_mat4<T> glm_to_mat4(const glm_dualquat<T>& q) {
  return glm_mat4<T>(glm_mat4x3<T>(glm::transpose(glm::mat3x4_cast(q))));
}
template <class T>
glm_dualquat<T> glm_from_mat4(const glm_mat4<T>& m) {
  return glm::dualquat_cast(glm_mat3x4<T>(glm::transpose(glm_mat4x3<T>(m))));
}

template <class T>
void to_mat4_glm(benchmark::State& state) {
  std::vector<glm_dualquat<T>> src;
  for (const auto& q : motions<T>()) src.push_back(to_glm(q));
  std::vector<glm_mat4<T>> dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = glm_to_mat4(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& m : dst) got.push_back(to_rigid12(m));
  if (!agree(state, max_difference(got, reference<T>()), convert_tolerance<T>, "glm mat3x4_cast")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = glm_to_mat4(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void to_mat4_dualq(benchmark::State& state) {
  std::vector<dual_quaternion<T>> src = motions<T>();
  std::vector<mat4<T>> dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = to_mat4(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& m : dst) got.push_back(to_rigid12(to_glm(m)));
  if (!agree(state, max_difference(got, reference<T>()), convert_tolerance<T>, "dualq to_mat4 vs glm")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = to_mat4(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void from_mat4_glm(benchmark::State& state) {
  std::vector<glm_mat4<T>> src;
  for (const auto& q : motions<T>()) src.push_back(glm_matrix_of(q));
  std::vector<glm_dualquat<T>> dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = glm_from_mat4(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& q : dst) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, reference<T>()), convert_tolerance<T>, "glm dualquat_cast")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = glm_from_mat4(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void from_mat4_dualq(benchmark::State& state) {
  std::vector<mat4<T>> src;
  for (const auto& q : motions<T>()) src.push_back(from_glm(glm_matrix_of(q)));
  std::vector<dual_quaternion<T>> dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = from_mat4(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& q : dst) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, reference<T>()), convert_tolerance<T>, "dualq from_mat4 vs glm")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = from_mat4(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void try_from_mat4_dualq(benchmark::State& state) {
  std::vector<mat4<T>> src;
  for (const auto& q : motions<T>()) src.push_back(from_glm(glm_matrix_of(q)));
  std::vector<std::optional<dual_quaternion<T>>> dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = try_from_mat4(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& q : dst) got.push_back(q ? to_rigid12(*q) : rigid12<T>{{NAN}});
  if (!agree(state, max_difference(got, reference<T>()), convert_tolerance<T>, "dualq try_from_mat4 vs glm")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = try_from_mat4(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void from_rigid_mat4_dualq(benchmark::State& state) {
  std::vector<mat4<T>> src;
  for (const auto& q : motions<T>()) src.push_back(from_glm(glm_matrix_of(q)));
  std::vector<dual_quaternion<T>> dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = from_rigid_mat4(src[i]);
  std::vector<rigid12<T>> got;
  for (const auto& q : dst) got.push_back(to_rigid12(q));
  if (!agree(state, max_difference(got, reference<T>()), convert_tolerance<T>, "dualq from_rigid_mat4 vs glm")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = from_rigid_mat4(src[i]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void register_all() {
  add<T>("to_mat4_1024", "glm_mat3x4_cast", to_mat4_glm<T>);
  add<T>("to_mat4_1024", "dualq_to_mat4", to_mat4_dualq<T>);
  add<T>("from_mat4_1024", "glm_dualquat_cast", from_mat4_glm<T>);
  add<T>("from_mat4_1024", "dualq_from_mat4", from_mat4_dualq<T>);
  add<T>("from_mat4_1024", "dualq_try_from_mat4", try_from_mat4_dualq<T>);
  add<T>("from_mat4_1024", "dualq_from_rigid_mat4", from_rigid_mat4_dualq<T>);
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_all<float>, dualq::bench::register_all<double>);
}
