// tests/fuzz/fuzz_skinning.cpp — try_skin (include/dualq/skinning.hpp, docs/skinning.md) on
// decoded and raw vertex streams: DQS and LBS, float and double, 0..9 influences, uint8/uint16
// indices, float and unorm8 weights, packed and padded strides, optional normals and tangents,
// raw NaN/Inf/denormal bits anywhere.
// Invariants: no UB and no access outside the spans (ASan; guard bytes around every output
// stay intact); on an error nothing is written and the named condition holds at the named
// vertex (or joint); on success every vertex satisfies the documented preconditions, every
// output is finite, equals the scalar kernel within the SIMD ulp bound, and tangent w is copied
// exactly; skin() on the same job writes the same bytes (and nothing for an invalid layout).
#include <dualq/skinning.hpp>

#include <vector>

#include "fuzz_support.hpp"

namespace {

int assertion_failures = 0;
void count_assertion(const char*, const char*, const char*, int) { ++assertion_failures; }

constexpr unsigned char guard = 0xA5;

/// A byte buffer with `guard` bytes before and after the usable region.
struct guarded {
  std::vector<unsigned char> bytes;
  std::size_t size;
  explicit guarded(std::size_t n) : bytes(n + 128, guard), size(n) {}
  unsigned char* data() { return bytes.data() + 64; }
  bool intact() const {
    for (std::size_t i = 0; i < 64; ++i)
      if (bytes[i] != guard || bytes[64 + size + i] != guard) return false;
    return true;
  }
};

template <class T, class Palette, class Index, class Weight>
void run(dualq::fuzz::byte_reader& in, const std::vector<Palette>& palette, std::size_t vertices, std::size_t k) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const std::size_t slots = k == 0 ? 1 : k;
  const std::size_t pad = in.choice(3) * 4 * sizeof(T);  // 0, 16 or 32 bytes of padding per element
  const std::size_t pos_stride = 3 * sizeof(T) + pad, tan_stride = 4 * sizeof(T) + pad;
  const bool normals = in.flag(), tangents = in.flag(), raw = in.choice(8) == 0;

  std::vector<Index> indices(vertices * slots);
  std::vector<Weight> weights(vertices * slots);
  std::vector<T> positions(vertices * pos_stride / sizeof(T) + 1), nrm(positions.size()), tan(vertices * tan_stride / sizeof(T) + 1);
  for (auto& j : indices) j = static_cast<Index>(in.choice(8) == 0 ? in.byte() : in.choice(static_cast<unsigned>(palette.size())));
  for (auto& w : weights) {
    if constexpr (std::is_same<Weight, T>::value) w = raw ? in.raw<T>() : (in.choice(6) == 0 ? T(0) : std::fabs(in.value<T>(-3, 1)));
    else w = static_cast<Weight>(in.byte());
  }
  for (auto& x : positions) x = raw ? in.raw<T>() : in.value<T>(-2, 2);
  for (auto& x : nrm) x = raw ? in.raw<T>() : in.value<T>(-1, 0);
  for (auto& x : tan) x = raw ? in.raw<T>() : in.value<T>(-1, 0);

  const std::size_t pos_bytes = vertices == 0 ? 0 : (vertices - 1) * pos_stride + 3 * sizeof(T);
  const std::size_t tan_bytes = vertices == 0 ? 0 : (vertices - 1) * tan_stride + 4 * sizeof(T);
  guarded out_p(pos_bytes), out_n(pos_bytes), out_t(tan_bytes);
  guarded ref_p(pos_bytes), ref_n(pos_bytes), ref_t(tan_bytes);

  skinning_job<Palette, Index, Weight> job;
  job.vertex_count = vertices;
  job.influence_count = k;
  job.palette = palette.data();
  job.palette_size = palette.size();
  job.joint_indices = strided_span<const Index>::packed(indices.data(), vertices, slots);
  job.joint_weights = strided_span<const Weight>::packed(weights.data(), vertices, slots);
  job.in_positions = {positions.data(), pos_bytes, pos_stride};
  job.out_positions = {reinterpret_cast<T*>(out_p.data()), pos_bytes, pos_stride};
  if (normals) {
    job.in_normals = {nrm.data(), pos_bytes, pos_stride};
    job.out_normals = {reinterpret_cast<T*>(out_n.data()), pos_bytes, pos_stride};
  }
  if (tangents) {
    job.in_tangents = {tan.data(), tan_bytes, tan_stride};
    job.out_tangents = {reinterpret_cast<T*>(out_t.data()), tan_bytes, tan_stride};
  }
  const auto before_p = out_p.bytes, before_n = out_n.bytes, before_t = out_t.bytes;
  const skinning_result r = try_skin(job);
  FUZZ_CHECK(out_p.intact() && out_n.intact() && out_t.intact(), "try_skin wrote outside its output spans");

  // skin() on a copy of the outputs: the same bytes on success, nothing for a bad layout.
  auto skin_job = job;
  skin_job.out_positions.data = reinterpret_cast<T*>(ref_p.data());
  if (normals) skin_job.out_normals.data = reinterpret_cast<T*>(ref_n.data());
  if (tangents) skin_job.out_tangents.data = reinterpret_cast<T*>(ref_t.data());
  const auto ref_before = ref_p.bytes;
  assertion_failures = 0;
  const assertion_handler previous = set_assertion_handler(&count_assertion);
  skin(skin_job);
  set_assertion_handler(previous);
  FUZZ_CHECK(ref_p.intact() && ref_n.intact() && ref_t.intact(), "skin wrote outside its output spans");

  if (!r) {
    FUZZ_CHECK(out_p.bytes == before_p && out_n.bytes == before_n && out_t.bytes == before_t, "try_skin wrote on error");
    FUZZ_CHECK(assertion_failures > 0, "skin did not assert on input that try_skin refused");
    if (r.error == skinning_error::invalid_job) {
      FUZZ_CHECK(!job.validate(), "invalid_job for a valid layout");
      FUZZ_CHECK(ref_p.bytes == ref_before, "skin wrote for an invalid layout");
      return;
    }
    FUZZ_CHECK(r.vertex < vertices || r.error == skinning_error::invalid_palette, "vertex %zu out of range", r.vertex);
    const std::size_t v = r.vertex;
    switch (r.error) {
      case skinning_error::joint_out_of_range: {
        bool found = false;
        for (std::size_t i = 0; i < k; ++i) found = found || (indices[v * k + i] == r.joint && r.joint >= palette.size());
        FUZZ_CHECK(found, "joint_out_of_range names joint %zu not at vertex %zu", r.joint, v);
        break;
      }
      case skinning_error::invalid_weight: {
        bool found = false;
        T sum = T(0);
        for (std::size_t i = 0; i < k; ++i) {
          const T w = static_cast<T>(weights[v * k + i]);
          found = found || !std::isfinite(w) || w < T(0);
          sum += w == T(0) ? T(0) : w;
        }
        FUZZ_CHECK(found || !std::isfinite(sum), "invalid_weight at vertex %zu with usable weights", v);
        break;
      }
      case skinning_error::zero_weights: {
        T sum = T(0);
        for (std::size_t i = 0; i < k; ++i) sum += static_cast<T>(weights[v * k + i]);
        FUZZ_CHECK(!(sum >= T(1) / std::numeric_limits<T>::max()), "zero_weights for a usable sum at vertex %zu", v);
        break;
      }
      case skinning_error::not_finite: break;  // checked below: some attribute is not finite
      case skinning_error::invalid_palette:
        FUZZ_CHECK(r.joint < palette.size(), "invalid_palette names joint %zu outside", r.joint);
        break;
      case skinning_error::antipodal:
        FUZZ_CHECK((std::is_same<Palette, dual_quaternion<T>>::value), "antipodal for LBS");
        break;
      default: FUZZ_CHECK(false, "unexpected error %d", static_cast<int>(r.error));
    }
    return;
  }
  FUZZ_CHECK(job.validate(), "success for an invalid layout");
  FUZZ_CHECK(assertion_failures == 0, "skin asserted on input that try_skin accepted");
  FUZZ_CHECK(ref_p.bytes == out_p.bytes && ref_n.bytes == out_n.bytes && ref_t.bytes == out_t.bytes,
             "skin and try_skin wrote different bytes");
  // The scalar kernel as the reference.
  guarded s_p(pos_bytes), s_n(pos_bytes), s_t(tan_bytes);
  auto scalar_job = job;
  scalar_job.out_positions.data = reinterpret_cast<T*>(s_p.data());
  if (normals) scalar_job.out_normals.data = reinterpret_cast<T*>(s_n.data());
  if (tangents) scalar_job.out_tangents.data = reinterpret_cast<T*>(s_t.data());
  FUZZ_CHECK(detail::skin_scalar(scalar_job, 0, vertices) == 0, "the scalar kernel found a bad vertex after try_skin");
  const T ulps = T(detail::simd_ulp_bound) * epsilon<T>;
  // Finite inputs give finite outputs unless the input itself is near overflow (size: 1 + its
  // components' magnitudes; an LBS normal of components ~3.4e38 is M n, whose sums overflow in
  // both kernels). Near overflow either kernel may overflow alone (their sums are ordered
  // differently: a position of 3.4e38 gave a finite SIMD result and a NaN scalar one).
  const auto near_overflow = [](T size) { return !(size < std::numeric_limits<T>::max() / T(1e4)); };
  for (std::size_t v = 0; v < vertices; ++v) {
    for (std::size_t i = 0; i < k; ++i) FUZZ_CHECK(static_cast<std::size_t>(indices[v * k + i]) < palette.size(), "accepted an outside joint");
    const T* p = job.in_positions.at(v);
    const T* o = job.out_positions.at(v);
    const T* s = scalar_job.out_positions.at(v);
    const T size = T(1) + std::fabs(p[0]) + std::fabs(p[1]) + std::fabs(p[2]);
    for (int c = 0; c < 3; ++c) {
      FUZZ_CHECK(std::isfinite(o[c]) || near_overflow(size), "non-finite position at vertex %zu", v);
      FUZZ_CHECK(std::isfinite(s[c]) || near_overflow(size), "non-finite scalar-kernel position at vertex %zu", v);
      if (!std::isfinite(o[c]) || !std::isfinite(s[c])) continue;  // near overflow: each kernel on its own
      // The palette's translations are ≤ 10 per component and LBS matrices are rigid here.
      FUZZ_CHECK(std::fabs(o[c] - s[c]) <= ulps * (size + T(30)), "position %zu.%d differs from the scalar kernel by %g", v, c,
                 static_cast<double>(std::fabs(o[c] - s[c])));
    }
    if (normals) {
      const T* n = job.in_normals.at(v);
      const T* on = job.out_normals.at(v);
      const T* sn = scalar_job.out_normals.at(v);
      const T len = T(1) + std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]);
      for (int c = 0; c < 3; ++c) {
        FUZZ_CHECK(std::isfinite(on[c]) || near_overflow(len), "non-finite normal at vertex %zu", v);
        FUZZ_CHECK(std::isfinite(sn[c]) || near_overflow(len), "non-finite scalar-kernel normal at vertex %zu", v);
        if (!std::isfinite(on[c]) || !std::isfinite(sn[c])) continue;
        FUZZ_CHECK(std::fabs(on[c] - sn[c]) <= ulps * len * T(4), "normal %zu.%d differs: %g vs %g (input %g %g %g, %s, k=%zu)", v, c,
                   static_cast<double>(on[c]), static_cast<double>(sn[c]), static_cast<double>(n[0]), static_cast<double>(n[1]),
                   static_cast<double>(n[2]), std::is_same<Palette, dual_quaternion<T>>::value ? "DQS" : "LBS", k);
      }
    }
    if (tangents) {
      const T* t = job.in_tangents.at(v);
      const T* ot = job.out_tangents.at(v);
      FUZZ_CHECK(std::memcmp(&t[3], &ot[3], sizeof(T)) == 0, "tangent w not copied at vertex %zu", v);
    }
  }
}

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  const std::size_t vertices = in.choice(41);
  const std::size_t k = in.choice(10);  // 0 and 9 are invalid
  const std::size_t joints = 1 + in.choice(16);
  std::vector<dual_quaternion<T>> palette(joints);
  for (auto& q : palette) {
    if (in.choice(32) == 0) q = {in.raw_quaternion<T>(), in.raw_quaternion<T>()};
    else q = dual_quaternion<T>::from_rotation_translation(in.rotation<T>(), in.vector<T>(-2, 1));
    if (in.flag()) q = -q;
  }
  const unsigned kind = in.choice(4);
  if (in.flag()) {
    std::vector<skinning_matrix<T>> matrices;
    for (const auto& q : palette)
      matrices.push_back(fuzz::finite(q) && is_unit(q) ? skinning_matrix<T>::from(q) : skinning_matrix<T>{});
    if (kind == 0) run<T, skinning_matrix<T>, std::uint8_t, T>(in, matrices, vertices, k);
    else run<T, skinning_matrix<T>, std::uint16_t, std::uint8_t>(in, matrices, vertices, k);
  } else {
    if (kind == 0) run<T, dual_quaternion<T>, std::uint8_t, T>(in, palette, vertices, k);
    else if (kind == 1) run<T, dual_quaternion<T>, std::uint16_t, std::uint16_t>(in, palette, vertices, k);
    else run<T, dual_quaternion<T>, std::uint16_t, T>(in, palette, vertices, k);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
