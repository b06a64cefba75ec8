// bench/bench_apply.cpp — moving many points by one rigid motion: dualq against GLM.
//
//   apply_4096/<T>/*     4096 points, in cache (48 KiB float / 96 KiB double per array)
//   apply_1M/<T>/*       1 048 576 points streamed (12 / 24 MiB per array)
// GLM sides: the affine 3x4 matrix (glm::mat4x3 * vec4(p, 1)), the full glm::mat4, and
// glm::dualquat * vec3. dualq sides: the closed form R p + t per point (rotate + cached
// translation_part, Goldman §1.4.1), transform_points (one conversion to an affine 3x4, then a
// vectorized loop, batch.hpp), and transform_points on SoA vec3_batch blocks. The streaming
// bound is a plain copy loop out[i] = in[i] over the same arrays (same bytes read and written).
#include <dualq/batch.hpp>

#include "support.hpp"

namespace dualq::bench {
namespace {

template <class T> using glm_vec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using glm_vec4 = glm::vec<4, T, glm::defaultp>;
template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using glm_mat4x3 = glm::mat<4, 3, T, glm::defaultp>;
template <class T> using glm_dualquat = glm::tdualquat<T, glm::defaultp>;

template <class T>
struct apply_inputs {
  dual_quaternion<T> motion = random_motions<T>(1, 31)[0];
  std::vector<vec3<T>> points;
  std::vector<vec3<T>> reference;  // from the GLM 4x4 matrix
  explicit apply_inputs(std::size_t count) : points(random_points<T>(count, 32)) {
    const glm_mat4<T> m = glm_matrix_of(motion);
    for (const auto& p : points) {
      const glm_vec4<T> r = m * glm_vec4<T>(p.x, p.y, p.z, T(1));
      reference.push_back({r.x, r.y, r.z});
    }
  }
};
template <class T>
const apply_inputs<T>& inputs(std::size_t count) {
  static const apply_inputs<T> small(4096);
  static const apply_inputs<T> large(std::size_t(1) << 20);
  return count == 4096 ? small : large;
}
// Points with |p| ≤ 5√3 moved by |t| ≤ 5√3: values ≤ ~20, a dozen roundings per side.
template <class T> constexpr double apply_tolerance = tolerance<T>(32, 20);

template <class T>
std::vector<vec3<T>> from_glm_points(const std::vector<glm_vec3<T>>& v) {
  std::vector<vec3<T>> r;
  for (const auto& p : v) r.push_back({p.x, p.y, p.z});
  return r;
}
template <class T>
std::vector<glm_vec3<T>> to_glm_points(const std::vector<vec3<T>>& v) {
  std::vector<glm_vec3<T>> r;
  for (const auto& p : v) r.push_back({p.x, p.y, p.z});
  return r;
}

template <class T>
void apply_copy_bound(benchmark::State& state, std::size_t count) {
  const auto& in = inputs<T>(count);
  std::vector<glm_vec3<T>> src = to_glm_points(in.points), dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = src[i];
  if (!agree(state, max_difference(from_glm_points(dst), in.points), 0.0, "copy")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = src[i];
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void apply_glm_affine3x4(benchmark::State& state, std::size_t count) {
  const auto& in = inputs<T>(count);
  const glm_mat4<T> full = glm_matrix_of(in.motion);
  const glm_mat4x3<T> m(full);  // 4 columns of 3 rows: [R | t]
  std::vector<glm_vec3<T>> src = to_glm_points(in.points), dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = m * glm_vec4<T>(src[i], T(1));
  if (!agree(state, max_difference(from_glm_points(dst), in.reference), apply_tolerance<T>, "glm affine 3x4")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = m * glm_vec4<T>(src[i], T(1));
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void apply_glm_mat4(benchmark::State& state, std::size_t count) {
  const auto& in = inputs<T>(count);
  const glm_mat4<T> m = glm_matrix_of(in.motion);
  std::vector<glm_vec3<T>> src = to_glm_points(in.points), dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = glm_vec3<T>(m * glm_vec4<T>(src[i], T(1)));
  if (!agree(state, max_difference(from_glm_points(dst), in.reference), apply_tolerance<T>, "glm mat4")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = glm_vec3<T>(m * glm_vec4<T>(src[i], T(1)));
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void apply_glm_dualquat(benchmark::State& state, std::size_t count) {
  const auto& in = inputs<T>(count);
  const glm_dualquat<T> q = to_glm(in.motion);
  std::vector<glm_vec3<T>> src = to_glm_points(in.points), dst(count);
  for (std::size_t i = 0; i < count; ++i) dst[i] = q * src[i];
  if (!agree(state, max_difference(from_glm_points(dst), in.reference), apply_tolerance<T>, "glm dualquat * vec3")) return;
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) dst[i] = q * src[i];
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void apply_dualq_closed_form(benchmark::State& state, std::size_t count) {
  const auto& in = inputs<T>(count);
  const dual_quaternion<T> q = in.motion;
  std::vector<vec3<T>> src = in.points, dst(count);
  auto run = [&] {
    const vec3<T> t = translation_part(q);
    for (std::size_t i = 0; i < count; ++i) dst[i] = rotate(q.real, src[i]) + t;
  };
  run();
  if (!agree(state, max_difference(dst, in.reference), apply_tolerance<T>, "dualq closed form")) return;
  for (auto _ : state) {
    run();
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void apply_dualq_batch(benchmark::State& state, std::size_t count) {
  const auto& in = inputs<T>(count);
  const dual_quaternion<T> q = in.motion;
  std::vector<vec3<T>> src = in.points, dst(count);
  transform_points(q, src.data(), dst.data(), count);
  if (!agree(state, max_difference(dst, in.reference), apply_tolerance<T>, "dualq transform_points")) return;
  for (auto _ : state) {
    transform_points(q, src.data(), dst.data(), count);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void apply_dualq_soa(benchmark::State& state, std::size_t count) {
  using points_t = vec3_batch<T>;
  constexpr std::size_t lanes = points_t::lanes;
  const auto& in = inputs<T>(count);
  const batch<T> q = batch<T>::broadcast(in.motion);
  std::vector<points_t> src(count / lanes), dst(count / lanes);
  for (std::size_t k = 0; k < src.size(); ++k) src[k] = points_t::load(&in.points[k * lanes]);
  for (std::size_t k = 0; k < src.size(); ++k) dst[k] = transform_points(q, src[k]);
  std::vector<vec3<T>> got(count);
  for (std::size_t k = 0; k < dst.size(); ++k) dst[k].store(&got[k * lanes]);
  if (!agree(state, max_difference(got, in.reference), apply_tolerance<T>, "dualq transform_points on vec3_batch")) return;
  for (auto _ : state) {
    for (std::size_t k = 0; k < src.size(); ++k) dst[k] = transform_points(q, src[k]);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

// The typed plane model (clifford/pga.hpp): one motor applied to an array of mass-points,
// klein's m(in, out, count); it shares the kernel of dualq::transform on ranges.
template <class T>
void apply_dualq_pga_motor(benchmark::State& state, std::size_t count) {
  namespace pga = plane_model::typed;
  const auto& in = inputs<T>(count);
  const pga::motor<T> m = pga::motor<T>::from_dual_quaternion(in.motion);
  std::vector<pga::point<T>> src, dst(count);
  for (const auto& p : in.points) src.emplace_back(p);
  m(src.data(), dst.data(), count);
  std::vector<vec3<T>> got;
  for (const auto& p : dst) got.push_back(p.value.weighted_position);  // mass |q0|² = 1 to rounding
  if (!agree(state, max_difference(got, in.reference), apply_tolerance<T>, "dualq pga motor on points")) return;
  for (auto _ : state) {
    m(src.data(), dst.data(), count);
    escape(dst);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class T>
void register_all() {
  for (std::size_t count : {std::size_t(4096), std::size_t(1) << 20}) {
    const std::string family = count == 4096 ? "apply_4096" : "apply_1M";
    if (count != 4096) add<T>(family, "copy_bound", [count](benchmark::State& s) { apply_copy_bound<T>(s, count); });
    add<T>(family, "glm_affine3x4", [count](benchmark::State& s) { apply_glm_affine3x4<T>(s, count); });
    add<T>(family, "glm_mat4", [count](benchmark::State& s) { apply_glm_mat4<T>(s, count); });
    add<T>(family, "glm_dualquat", [count](benchmark::State& s) { apply_glm_dualquat<T>(s, count); });
    add<T>(family, "dualq_closed_form", [count](benchmark::State& s) { apply_dualq_closed_form<T>(s, count); });
    add<T>(family, "dualq_batch", [count](benchmark::State& s) { apply_dualq_batch<T>(s, count); });
    add<T>(family, "dualq_soa", [count](benchmark::State& s) { apply_dualq_soa<T>(s, count); });
    add<T>(family, "dualq_pga_motor", [count](benchmark::State& s) { apply_dualq_pga_motor<T>(s, count); });
  }
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_all<float>, dualq::bench::register_all<double>);
}
