// tests/test_skinning.cpp — skinning.hpp (docs/skinning.md): the DQS job against a per-vertex
// reference built from dualq's scalar blend and transform (Goldman §1.6.3, §1.4.1), the LBS job
// against GLM 4x4 matrices, DQS = LBS where they must agree, strided and interleaved buffers,
// 1..8 influences, uint8/uint16 indices, unorm weights, range splitting, palettes, the scale
// path, every bad input, and the SIMD kernel against the scalar one.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>
#include <dualq/interpolation.hpp>
#include <dualq/motion.hpp>
#include <dualq/skinning.hpp>

#include "support/approx.hpp"
#include "support/assertion_probe.hpp"
#include "support/glm_reference.hpp"
#include "support/random.hpp"

using namespace dualq;
using dualq::test::close;
using dualq::test::random_source;

namespace {

constexpr std::size_t joints = 64;

/// A packed random mesh: k influences per vertex, some zero (padding) slots, positions in
/// [−5, 5)³, unit normals, unit tangents with handedness ±1, and a palette of random rigid
/// motions with translations in [−5, 5)³.
template <class T>
struct mesh {
  std::size_t vertices = 0, influences = 0;
  std::vector<dual_quaternion<T>> palette;
  std::vector<std::uint16_t> indices;
  std::vector<T> weights, positions, normals, tangents;
  std::vector<T> out_positions, out_normals, out_tangents;

  mesh(std::size_t n, std::size_t k, std::uint64_t seed) : vertices(n), influences(k) {
    random_source<T> rng(seed);
    for (std::size_t j = 0; j < joints; ++j) {
      dual_quaternion<T> q = rng.rigid_motion(T(5));
      if (rng.unit_interval() < T(0.5)) q = -q;  // both signs of the same motions
      palette.push_back(q);
    }
    for (std::size_t v = 0; v < n; ++v) {
      bool any = false;
      for (std::size_t i = 0; i < k; ++i) {
        indices.push_back(static_cast<std::uint16_t>(rng.unit_interval() * T(joints)) % joints);
        const T w = rng.unit_interval() < T(0.2) ? T(0) : rng.uniform(T(0.01), T(1));
        any = any || w > T(0);
        weights.push_back(w);
      }
      if (!any) weights[v * k] = T(0.5);
      const vec3<T> p = rng.vector(T(5)), nn = rng.unit_vector(), tt = rng.unit_vector();
      positions.insert(positions.end(), {p.x, p.y, p.z});
      normals.insert(normals.end(), {nn.x, nn.y, nn.z});
      tangents.insert(tangents.end(), {tt.x, tt.y, tt.z, rng.unit_interval() < T(0.5) ? T(-1) : T(1)});
    }
    out_positions.assign(positions.size(), T(-7));
    out_normals.assign(normals.size(), T(-7));
    out_tangents.assign(tangents.size(), T(-7));
  }

  template <class Palette>
  skinning_job<Palette, std::uint16_t, T> job(const Palette* p) {
    skinning_job<Palette, std::uint16_t, T> j;
    j.vertex_count = vertices;
    j.influence_count = influences;
    j.palette = p;
    j.palette_size = joints;
    j.joint_indices = strided_span<const std::uint16_t>::packed(indices.data(), vertices, influences);
    j.joint_weights = strided_span<const T>::packed(weights.data(), vertices, influences);
    j.in_positions = strided_span<const T>::packed(positions.data(), vertices, 3);
    j.out_positions = strided_span<T>::packed(out_positions.data(), vertices, 3);
    j.in_normals = strided_span<const T>::packed(normals.data(), vertices, 3);
    j.out_normals = strided_span<T>::packed(out_normals.data(), vertices, 3);
    j.in_tangents = strided_span<const T>::packed(tangents.data(), vertices, 4);
    j.out_tangents = strided_span<T>::packed(out_tangents.data(), vertices, 4);
    return j;
  }
  dqs_job<T> dqs() { return job(palette.data()); }

  vec3<T> position(std::size_t v) const { return {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]}; }
  vec3<T> normal(std::size_t v) const { return {normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]}; }
  vec3<T> tangent(std::size_t v) const { return {tangents[4 * v], tangents[4 * v + 1], tangents[4 * v + 2]}; }
  vec3<T> skinned_position(std::size_t v) const { return {out_positions[3 * v], out_positions[3 * v + 1], out_positions[3 * v + 2]}; }
  vec3<T> skinned_normal(std::size_t v) const { return {out_normals[3 * v], out_normals[3 * v + 1], out_normals[3 * v + 2]}; }
  vec3<T> skinned_tangent(std::size_t v) const { return {out_tangents[4 * v], out_tangents[4 * v + 1], out_tangents[4 * v + 2]}; }

  /// The reference motion of vertex v: dualq::blend of its nonzero influences with the dominant
  /// one (largest weight, first on ties) placed first, so that blend's sign pivot is the
  /// contract's dominant influence.
  dual_quaternion<T> reference_motion(std::size_t v) const {
    std::vector<dual_quaternion<T>> q;
    std::vector<T> w;
    std::size_t dominant = 0;
    for (std::size_t i = 0; i < influences; ++i) {
      const T wi = weights[v * influences + i];
      if (wi == T(0)) continue;
      if (w.empty() || wi > w[dominant]) dominant = w.size();
      q.push_back(palette[indices[v * influences + i]]);
      w.push_back(wi);
    }
    std::swap(q[0], q[dominant]);
    std::swap(w[0], w[dominant]);
    return blend(q.data(), w.data(), q.size());
  }
};

/// Tolerance of a skinned position: a few dozen roundings of values of size up to |p| + |t|
/// (≤ 5√3 + 10 here), through a sum of up to 8 influences and the division by |b.real|.
template <class T> constexpr T position_tolerance = T(64) * T(20) * epsilon<T>;
/// Tolerance of a rotated unit vector: the same roundings on values of size 1.
template <class T> constexpr T vector_tolerance = T(64) * epsilon<T>;

template <class T>
void check_against_reference(mesh<T>& m) {
  for (std::size_t v = 0; v < m.vertices; ++v) {
    const dual_quaternion<T> motion = m.reference_motion(v);
    const point<T> moved = transform(motion, point<T>::at(m.position(v)));
    const vec3<T> expected = moved.weighted_position / moved.mass;
    INFO("vertex " << v);
    CHECK(close(m.skinned_position(v), expected, position_tolerance<T>));
    CHECK(close(m.skinned_normal(v), transform(motion, m.normal(v)), vector_tolerance<T>));
    CHECK(close(m.skinned_tangent(v), transform(motion, m.tangent(v)), vector_tolerance<T>));
    CHECK(m.out_tangents[4 * v + 3] == m.tangents[4 * v + 3]);  // handedness copied exactly
  }
}

template <class T>
std::vector<skinning_matrix<T>> matrix_palette(const std::vector<dual_quaternion<T>>& palette) {
  std::vector<skinning_matrix<T>> m;
  for (const auto& q : palette) m.push_back(skinning_matrix<T>::from(q));
  return m;
}

}  // namespace

TEST_CASE("skinning: the compiled kernel", "[skinning]") {
#if defined(DUALQ_SKINNING_SIMD) && defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
  CHECK(detail::simd::lanes == 16);
#elif defined(DUALQ_SKINNING_SIMD) && defined(__AVX2__)
  CHECK(detail::simd::lanes == 8);
#elif defined(DUALQ_SKINNING_SIMD)
  CHECK(detail::simd::lanes == 4);
#else
  SUCCEED("the scalar kernel (DUALQ_SKINNING_SCALAR or not x86)");
#endif
}

TEMPLATE_TEST_CASE("skinning: DQS equals blend then transform, 1 to 8 influences", "[skinning]", float, double) {
  using T = TestType;
  for (std::size_t k = 1; k <= 8; ++k) {
    INFO("influences " << k);
    mesh<T> m(203, k, 100 + k);  // 203: not a multiple of any SIMD group
    REQUIRE(try_skin(m.dqs()));
    check_against_reference(m);
  }
}

TEMPLATE_TEST_CASE("skinning: the unchecked skin writes what try_skin writes", "[skinning]", float, double) {
  using T = TestType;
  mesh<T> a(97, 4, 7), b(97, 4, 7);
  REQUIRE(try_skin(a.dqs()));
  skin(b.dqs());
  CHECK(a.out_positions == b.out_positions);
  CHECK(a.out_normals == b.out_normals);
  CHECK(a.out_tangents == b.out_tangents);
}

TEMPLATE_TEST_CASE("skinning: LBS equals GLM mat4 blending", "[skinning]", float, double) {
  using T = TestType;
  using namespace dualq::test;
  for (std::size_t k = 1; k <= 8; k += 3) {
    mesh<T> m(150, k, 200 + k);
    const auto matrices = matrix_palette(m.palette);
    REQUIRE(try_skin(m.job(matrices.data())));
    for (std::size_t v = 0; v < m.vertices; ++v) {
      glm_mat4<T> blended(T(0));
      T sum = T(0);
      for (std::size_t i = 0; i < k; ++i) sum += m.weights[v * k + i];
      for (std::size_t i = 0; i < k; ++i) {
        const dual_quaternion<T>& q = m.palette[m.indices[v * k + i]];
        blended += (m.weights[v * k + i] / sum) * glm_rigid(to_glm(q.real), translation_part(q));
      }
      INFO("vertex " << v);
      CHECK(close(m.skinned_position(v), glm_apply(blended, point<T>::at(m.position(v))).weighted_position,
                  position_tolerance<T>));
      CHECK(close(m.skinned_normal(v), glm_apply(blended, m.normal(v)), vector_tolerance<T>));
      CHECK(close(m.skinned_tangent(v), glm_apply(blended, m.tangent(v)), vector_tolerance<T>));
      CHECK(m.out_tangents[4 * v + 3] == m.tangents[4 * v + 3]);
    }
  }
}

TEMPLATE_TEST_CASE("skinning: DQS equals LBS for one influence and for equal influences", "[skinning]", float, double) {
  using T = TestType;
  for (const bool equal_joints : {false, true}) {
    mesh<T> d(120, 4, 300), l(120, 4, 300);
    for (std::size_t v = 0; v < d.vertices; ++v)
      for (std::size_t i = 1; i < 4; ++i) {
        if (equal_joints) {
          // Every slot on the same joint (either sign of the palette entry): one motion.
          d.indices[v * 4 + i] = l.indices[v * 4 + i] = d.indices[v * 4];
        } else {
          d.weights[v * 4 + i] = l.weights[v * 4 + i] = T(0);  // one influence
        }
      }
    for (std::size_t v = 0; v < d.vertices; ++v)
      if (d.weights[v * 4] == T(0)) d.weights[v * 4] = l.weights[v * 4] = T(1);
    const auto matrices = matrix_palette(l.palette);
    REQUIRE(try_skin(d.dqs()));
    REQUIRE(try_skin(l.job(matrices.data())));
    for (std::size_t v = 0; v < d.vertices; ++v) {
      CHECK(close(d.skinned_position(v), l.skinned_position(v), position_tolerance<T>));
      CHECK(close(d.skinned_normal(v), l.skinned_normal(v), vector_tolerance<T>));
      CHECK(close(d.skinned_tangent(v), l.skinned_tangent(v), vector_tolerance<T>));
    }
  }
}

TEMPLATE_TEST_CASE("skinning: weights need not sum to 1", "[skinning]", float, double) {
  using T = TestType;
  // Scaled by s, and by huge and tiny s whose weighted sums would overflow or underflow if the
  // weights were not divided by their sum first.
  for (const T scale : {T(37.5), T(1e30), T(1e-30)}) {
    mesh<T> a(100, 4, 400), b(100, 4, 400);
    for (T& w : b.weights) w *= scale;
    REQUIRE(try_skin(a.dqs()));
    REQUIRE(try_skin(b.dqs()));
    const auto matrices = matrix_palette(a.palette);
    mesh<T> la(100, 4, 400), lb(100, 4, 400);
    for (T& w : lb.weights) w *= scale;
    REQUIRE(try_skin(la.job(matrices.data())));
    REQUIRE(try_skin(lb.job(matrices.data())));
    for (std::size_t v = 0; v < a.vertices; ++v) {
      CHECK(close(a.skinned_position(v), b.skinned_position(v), position_tolerance<T>));
      CHECK(close(a.skinned_normal(v), b.skinned_normal(v), vector_tolerance<T>));
      CHECK(close(la.skinned_position(v), lb.skinned_position(v), position_tolerance<T>));
    }
  }
}

TEMPLATE_TEST_CASE("skinning: in place, interleaved, uint8 indices, unorm weights", "[skinning]", float, double) {
  using T = TestType;
  mesh<T> m(77, 4, 500);
  REQUIRE(try_skin(m.dqs()));
  // One interleaved engine vertex: position, a pad, normal, tangent, then uint8 joints and
  // unorm8 weights; skinned in place.
  struct vertex {
    T position[3];
    T pad;
    T normal[3];
    T tangent[4];
    std::uint8_t joint[4];
    std::uint8_t weight[4];
  };
  std::vector<vertex> buffer(m.vertices);
  std::vector<T> unorm_weights(m.weights.size());
  for (std::size_t v = 0; v < m.vertices; ++v) {
    vertex& x = buffer[v];
    for (int c = 0; c < 3; ++c) {
      x.position[c] = m.positions[3 * v + c];
      x.normal[c] = m.normals[3 * v + c];
    }
    for (int c = 0; c < 4; ++c) x.tangent[c] = m.tangents[4 * v + c];
    x.pad = T(99);
    for (std::size_t i = 0; i < 4; ++i) {
      x.joint[i] = static_cast<std::uint8_t>(m.indices[v * 4 + i]);
      x.weight[i] = static_cast<std::uint8_t>(std::lround(m.weights[v * 4 + i] * T(255)));
      unorm_weights[v * 4 + i] = T(x.weight[i]) / T(255);
    }
  }
  // The reference: the same quantized weights as floats in a packed job.
  mesh<T> reference = m;
  reference.weights = unorm_weights;
  REQUIRE(try_skin(reference.dqs()));

  const std::size_t stride = sizeof(vertex), bytes = buffer.size() * sizeof(vertex);
  unsigned char* base = reinterpret_cast<unsigned char*>(buffer.data());
  const auto at = [&](std::size_t offset) { return reinterpret_cast<T*>(base + offset); };
  dqs_job<T, std::uint8_t, std::uint8_t> job;
  job.vertex_count = m.vertices;
  job.influence_count = 4;
  job.palette = m.palette.data();
  job.palette_size = joints;
  job.joint_indices = {base + offsetof(vertex, joint), bytes - offsetof(vertex, joint), stride};
  job.joint_weights = {base + offsetof(vertex, weight), bytes - offsetof(vertex, weight), stride};
  job.in_positions = {at(offsetof(vertex, position)), bytes - offsetof(vertex, position), stride};
  job.out_positions = {at(offsetof(vertex, position)), bytes - offsetof(vertex, position), stride};
  job.in_normals = {at(offsetof(vertex, normal)), bytes - offsetof(vertex, normal), stride};
  job.out_normals = {at(offsetof(vertex, normal)), bytes - offsetof(vertex, normal), stride};
  job.in_tangents = {at(offsetof(vertex, tangent)), bytes - offsetof(vertex, tangent), stride};
  job.out_tangents = {at(offsetof(vertex, tangent)), bytes - offsetof(vertex, tangent), stride};
  REQUIRE(try_skin(job));
  for (std::size_t v = 0; v < m.vertices; ++v) {
    const vertex& x = buffer[v];
    INFO("vertex " << v);
    CHECK(close(vec3<T>{x.position[0], x.position[1], x.position[2]}, reference.skinned_position(v), position_tolerance<T>));
    CHECK(close(vec3<T>{x.normal[0], x.normal[1], x.normal[2]}, reference.skinned_normal(v), vector_tolerance<T>));
    CHECK(close(vec3<T>{x.tangent[0], x.tangent[1], x.tangent[2]}, reference.skinned_tangent(v), vector_tolerance<T>));
    CHECK(x.tangent[3] == m.tangents[4 * v + 3]);
    CHECK(x.pad == T(99));  // the bytes between attributes are untouched
  }

  // uint16 indices with unorm16 weights against the same float weights.
  std::vector<std::uint16_t> unorm16(m.weights.size());
  for (std::size_t i = 0; i < unorm16.size(); ++i) {
    unorm16[i] = static_cast<std::uint16_t>(std::lround(m.weights[i] * T(65535)));
    unorm_weights[i] = T(unorm16[i]) / T(65535);
  }
  mesh<T> wide = m, wide_reference = m;
  wide.out_normals.assign(wide.normals.size(), T(-7));
  wide_reference.weights = unorm_weights;
  REQUIRE(try_skin(wide_reference.dqs()));
  auto wide_job = wide.job(wide.palette.data());
  dqs_job<T, std::uint16_t, std::uint16_t> j16;
  j16.vertex_count = wide_job.vertex_count;
  j16.influence_count = 4;
  j16.palette = wide_job.palette;
  j16.palette_size = joints;
  j16.joint_indices = wide_job.joint_indices;
  j16.joint_weights = strided_span<const std::uint16_t>::packed(unorm16.data(), m.vertices, 4);
  j16.in_positions = wide_job.in_positions;
  j16.out_positions = wide_job.out_positions;
  REQUIRE(try_skin(j16));
  for (std::size_t v = 0; v < m.vertices; ++v)
    CHECK(close(wide.skinned_position(v), wide_reference.skinned_position(v), position_tolerance<T>));
  CHECK(wide.out_normals == std::vector<T>(wide.normals.size(), T(-7)));  // absent: not written

  // uint8 and uint16 indices give bit-identical output.
  mesh<T> narrow = m;
  std::vector<std::uint8_t> idx8(m.indices.begin(), m.indices.end());
  auto narrow_u16 = narrow.dqs();
  dqs_job<T, std::uint8_t, T> j8;
  j8.vertex_count = narrow_u16.vertex_count;
  j8.influence_count = 4;
  j8.palette = narrow_u16.palette;
  j8.palette_size = joints;
  j8.joint_indices = strided_span<const std::uint8_t>::packed(idx8.data(), m.vertices, 4);
  j8.joint_weights = narrow_u16.joint_weights;
  j8.in_positions = narrow_u16.in_positions;
  j8.out_positions = narrow_u16.out_positions;
  j8.in_normals = narrow_u16.in_normals;
  j8.out_normals = narrow_u16.out_normals;
  j8.in_tangents = narrow_u16.in_tangents;
  j8.out_tangents = narrow_u16.out_tangents;
  REQUIRE(try_skin(j8));
  CHECK(narrow.out_positions == m.out_positions);
  CHECK(narrow.out_normals == m.out_normals);
  CHECK(narrow.out_tangents == m.out_tangents);
}

TEMPLATE_TEST_CASE("skinning: ranges of a partition give bit-identical output", "[skinning]", float, double) {
  using T = TestType;
  for (const std::size_t k : {std::size_t(1), std::size_t(4), std::size_t(7)}) {
    mesh<T> whole(1001, k, 600 + k), split(1001, k, 600 + k);
    skin(whole.dqs());
    const auto job = split.dqs();
    const std::size_t cuts[] = {0, 1, 8, 13, 14, 500, 997, 1001};
    for (std::size_t c = 0; c + 1 < std::size(cuts); ++c) REQUIRE(try_skin(job.range(cuts[c], cuts[c + 1] - cuts[c])));
    CHECK(whole.out_positions == split.out_positions);
    CHECK(whole.out_normals == split.out_normals);
    CHECK(whole.out_tangents == split.out_tangents);
    // LBS as well.
    const auto matrices = matrix_palette(whole.palette);
    skin(whole.job(matrices.data()));
    const auto lbs = split.job(matrices.data());
    for (std::size_t c = 0; c + 1 < std::size(cuts); ++c) skin(lbs.range(cuts[c], cuts[c + 1] - cuts[c]));
    CHECK(whole.out_positions == split.out_positions);
    CHECK(whole.out_normals == split.out_normals);
  }
}

TEMPLATE_TEST_CASE("skinning: the SIMD kernel equals the scalar kernel within its ulp bound", "[skinning]", float, double) {
  using T = TestType;
  for (std::size_t k = 1; k <= 8; ++k) {
    mesh<T> fast(301, k, 700 + k), slow(301, k, 700 + k);
    skin(fast.dqs());
    const auto job = slow.dqs();
    CHECK(detail::skin_scalar(job, 0, job.vertex_count) == 0);
    // simd_ulp_bound<T> ulps of the magnitude |p| + |t| (positions) or 1 (unit vectors).
    const T p_tol = T(detail::simd_ulp_bound) * epsilon<T> * T(20), v_tol = T(detail::simd_ulp_bound) * epsilon<T>;
    for (std::size_t v = 0; v < fast.vertices; ++v) {
      INFO("influences " << k << " vertex " << v);
      CHECK(close(fast.skinned_position(v), slow.skinned_position(v), p_tol));
      CHECK(close(fast.skinned_normal(v), slow.skinned_normal(v), v_tol));
      CHECK(close(fast.skinned_tangent(v), slow.skinned_tangent(v), v_tol));
      CHECK(fast.out_tangents[4 * v + 3] == slow.out_tangents[4 * v + 3]);
    }
    const auto matrices = matrix_palette(fast.palette);
    skin(fast.job(matrices.data()));
    const auto lbs = slow.job(matrices.data());
    CHECK(detail::skin_scalar(lbs, 0, lbs.vertex_count) == 0);
    for (std::size_t v = 0; v < fast.vertices; ++v) {
      CHECK(close(fast.skinned_position(v), slow.skinned_position(v), p_tol));
      CHECK(close(fast.skinned_normal(v), slow.skinned_normal(v), v_tol));
    }
  }
}

// ---- palettes ---------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("skinning: palettes equal world times inverse bind, as GLM matrices", "[skinning]", float, double) {
  using T = TestType;
  using namespace dualq::test;
  random_source<T> rng(800);
  std::vector<dual_quaternion<T>> world, bind, from_dq(joints), from_matrices(joints);
  std::vector<mat4<T>> world_m, inverse_bind_m;
  for (std::size_t j = 0; j < joints; ++j) {
    world.push_back(rng.rigid_motion(T(3)));
    bind.push_back(rng.rigid_motion(T(3)));
    world_m.push_back(from_glm(glm_rigid(to_glm(world[j].real), translation_part(world[j]))));
    const glm_mat4<T> b = glm_rigid(to_glm(bind[j].real), translation_part(bind[j]));
    inverse_bind_m.push_back(from_glm(glm::inverse(b)));
  }
  std::vector<dual_quaternion<T>> inverse_bind;
  for (const auto& b : bind) inverse_bind.push_back(quaternion_conjugate(b));
  REQUIRE(try_build_palette(world.data(), inverse_bind.data(), joints, from_dq.data()));
  REQUIRE(try_build_palette(world_m.data(), inverse_bind_m.data(), joints, from_matrices.data()));
  std::vector<skinning_matrix<T>> lbs(joints);
  REQUIRE(try_build_palette(world_m.data(), inverse_bind_m.data(), joints, lbs.data()));
  // A product of two rigid motions with translations ≤ 3√3: a few dozen roundings of size ≤ 12.
  const T tol = T(64) * T(12) * epsilon<T>;
  for (std::size_t j = 0; j < joints; ++j) {
    const glm_mat4<T> expected = to_glm(world_m[j]) * to_glm(inverse_bind_m[j]);
    CHECK(close(to_mat4(from_dq[j]), from_glm(expected), tol));
    CHECK(close(to_mat4(from_matrices[j]), from_glm(expected), tol));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) CHECK(close(lbs[j].rows[r][c], expected[c][r], tol));
  }
}

TEMPLATE_TEST_CASE("skinning: palette errors name the joint and write nothing", "[skinning]", float, double) {
  using T = TestType;
  random_source<T> rng(801);
  std::vector<dual_quaternion<T>> world(8), bind(8);
  for (auto& q : world) q = rng.rigid_motion();
  for (auto& q : bind) q = rng.rigid_motion();
  const dual_quaternion<T> sentinel{{T(9), T(9), T(9), T(9)}, {T(9), T(9), T(9), T(9)}};
  std::vector<dual_quaternion<T>> palette(8, sentinel);
  const auto untouched = [&] {
    for (const auto& q : palette)
      if (q != sentinel) return false;
    return true;
  };
  world[5] = T(2) * world[5];
  palette_result r = try_build_palette(world.data(), bind.data(), 8, palette.data());
  CHECK(r.error == palette_error::not_unit);
  CHECK(r.joint == 5);
  CHECK(untouched());
  world[3].dual.x = std::numeric_limits<T>::quiet_NaN();
  r = try_build_palette(world.data(), bind.data(), 8, palette.data());
  CHECK(r.error == palette_error::not_finite);
  CHECK(r.joint == 3);
  CHECK(untouched());
  {
    test::assertion_probe probe;
    build_palette(world.data(), bind.data(), 8, palette.data());
    CHECK(probe.failures() == test::assertion_probe::expected(1));
    CHECK(untouched());
  }

  // 4x4 matrices: scale in the bind pose that the joint undoes is rigid; scale that survives
  // the product is not.
  std::vector<mat4<T>> wm(4, mat4<T>::identity()), ibm(4, mat4<T>::identity());
  wm[1](0, 0) = wm[1](1, 1) = wm[1](2, 2) = T(2);
  ibm[1](0, 0) = ibm[1](1, 1) = ibm[1](2, 2) = T(0.5);
  wm[2](1, 1) = T(1.5);
  std::vector<dual_quaternion<T>> p4(4, sentinel);
  r = try_build_palette(wm.data(), ibm.data(), 4, p4.data());
  CHECK(r.error == palette_error::not_rigid);
  CHECK(r.joint == 2);
  CHECK(p4[0] == sentinel);
  r = try_build_palette(wm.data(), ibm.data(), 2, p4.data());
  CHECK(r);
  CHECK(close(p4[1], dual_quaternion<T>::identity(), T(4) * epsilon<T>));
  wm[3](3, 0) = T(0.25);  // a projective bottom row
  std::vector<skinning_matrix<T>> lbs(4);
  r = try_build_palette(wm.data(), ibm.data(), 4, lbs.data());
  CHECK(r.error == palette_error::not_affine);
  CHECK(r.joint == 3);
  wm[3](3, 0) = std::numeric_limits<T>::infinity();
  r = try_build_palette(wm.data(), ibm.data(), 4, lbs.data());
  CHECK(r.error == palette_error::not_finite);
  CHECK(r.joint == 3);
}

TEMPLATE_TEST_CASE("skinning: the two-phase scale path (Kavan)", "[skinning]", float, double) {
  using T = TestType;
  using namespace dualq::test;
  random_source<T> rng(900);
  // Joint matrices with non-uniform scale and shear: world = rigid · K, K = [[sx, h, 0], [0, sy, 0], [0, 0, sz]].
  std::vector<mat4<T>> world(joints), inverse_bind(joints, mat4<T>::identity());
  for (std::size_t j = 0; j < joints; ++j) {
    const dual_quaternion<T> q = rng.rigid_motion(T(3));
    mat4<T> k = mat4<T>::identity();
    k(0, 0) = rng.uniform(T(0.5), T(2));
    k(1, 1) = rng.uniform(T(0.5), T(2));
    k(2, 2) = rng.uniform(T(0.5), T(2));
    k(0, 1) = rng.uniform(T(-0.3), T(0.3));
    world[j] = from_glm(glm_rigid(to_glm(q.real), translation_part(q))) * k;
  }
  std::vector<dual_quaternion<T>> rigid(joints);
  std::vector<mat3<T>> scale(joints);
  std::vector<dual_quaternion<T>> rejected(joints);
  CHECK(try_build_palette(world.data(), inverse_bind.data(), joints, rejected.data()).error == palette_error::not_rigid);
  REQUIRE(try_build_scaled_palette(world.data(), inverse_bind.data(), joints, rigid.data(), scale.data()));
  // Polar factors: S symmetric, R S = A (a dozen Newton steps of O(1) values: 256 ε).
  const T tol = T(256) * epsilon<T>;
  for (std::size_t j = 0; j < joints; ++j) {
    CHECK(close(scale[j], transpose(scale[j]), T(0)));
    CHECK(close(to_mat3(rigid[j].real) * scale[j], linear_block(world[j]), tol * T(4)));
    CHECK(close(translation_part(rigid[j]), translation_column(world[j]), tol * T(8)));
  }
  // One influence per vertex: the skinned position is exactly the joint's affine map, the
  // normal is along A⁻ᵀ n with its length kept, the tangent along A t.
  mesh<T> m(64, 2, 901);
  for (std::size_t v = 0; v < m.vertices; ++v) m.weights[v * 2 + 1] = T(0), m.weights[v * 2] = T(1);
  auto job = m.dqs();
  job.palette = rigid.data();
  job.palette_scale = scale.data();
  REQUIRE(try_skin(job));
  for (std::size_t v = 0; v < m.vertices; ++v) {
    const mat4<T>& a = world[m.indices[v * 2]];
    const vec3<T> p = m.position(v);
    const vec3<T> expected = linear_block(a) * p + translation_column(a);
    const vec3<T> n_dir = normalize(detail::cofactor(linear_block(a)) * m.normal(v));  // A⁻ᵀ n up to det A > 0
    const vec3<T> t_dir = normalize(linear_block(a) * m.tangent(v));
    INFO("vertex " << v);
    CHECK(close(m.skinned_position(v), expected, tol * T(20)));
    CHECK(close(m.skinned_normal(v), n_dir, tol * T(4)));
    CHECK(close(m.skinned_tangent(v), t_dir, tol * T(4)));
    // The normal stays perpendicular to the moved surface directions A e for e ⟂ n.
    const vec3<T> e = cross(m.normal(v), vec3<T>::unit_x());
    CHECK(std::fabs(dot(m.skinned_normal(v), linear_block(a) * e)) <= tol * T(8));
  }
  // The same S on every joint: two-phase skinning is DQS of S p.
  std::vector<mat3<T>> same(joints, scale[0]);
  mesh<T> s(64, 4, 902), ref(64, 4, 902);
  auto sj = s.dqs();
  sj.palette = rigid.data();
  sj.palette_scale = same.data();
  for (std::size_t v = 0; v < ref.vertices; ++v) {
    const vec3<T> sp = scale[0] * ref.position(v);
    for (int c = 0; c < 3; ++c) ref.positions[3 * v + c] = (&sp.x)[c];
  }
  ref.palette = rigid;
  REQUIRE(try_skin(sj));
  REQUIRE(try_skin(ref.dqs()));
  for (std::size_t v = 0; v < s.vertices; ++v) CHECK(close(s.skinned_position(v), ref.skinned_position(v), tol * T(20)));

  // A reflection or a singular block is refused, naming the joint.
  world[7](0, 0) = -world[7](0, 0), world[7](1, 0) = -world[7](1, 0), world[7](2, 0) = -world[7](2, 0);
  const palette_result r = try_build_scaled_palette(world.data(), inverse_bind.data(), joints, rigid.data(), scale.data());
  CHECK(r.error == palette_error::singular);
  CHECK(r.joint == 7);
}

// ---- bad input --------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("skinning: every bad input is named and nothing is written", "[skinning]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const auto expect = [](mesh<T>& m, skinning_error error, std::size_t vertex, std::size_t joint) {
    const auto before = m.out_positions;
    const skinning_result r = try_skin(m.dqs());
    CHECK(r.error == error);
    CHECK(r.vertex == vertex);
    CHECK(r.joint == joint);
    CHECK(m.out_positions == before);
    CHECK(m.out_normals == std::vector<T>(m.normals.size(), T(-7)));
  };
  {
    mesh<T> m(50, 4, 1);
    m.indices[4 * 20 + 2] = 64;
    expect(m, skinning_error::joint_out_of_range, 20, 64);
  }
  {
    mesh<T> m(50, 4, 1);
    m.weights[4 * 31 + 1] = nan;
    expect(m, skinning_error::invalid_weight, 31, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    m.weights[4 * 32 + 3] = inf;
    expect(m, skinning_error::invalid_weight, 32, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    m.weights[4 * 33] = T(-0.5);
    expect(m, skinning_error::invalid_weight, 33, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    for (int i = 0; i < 4; ++i) m.weights[4 * 9 + i] = T(0);
    expect(m, skinning_error::zero_weights, 9, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    for (int i = 0; i < 4; ++i) m.weights[4 * 9 + i] = std::numeric_limits<T>::denorm_min();  // 1/Σw overflows
    expect(m, skinning_error::zero_weights, 9, 0);
  }
  {
    mesh<T> m(50, 2, 1);
    m.weights[2 * 10] = m.weights[2 * 10 + 1] = std::numeric_limits<T>::max();  // the sum overflows
    expect(m, skinning_error::invalid_weight, 10, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    m.positions[3 * 40 + 1] = nan;
    expect(m, skinning_error::not_finite, 40, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    m.normals[3 * 41] = inf;
    expect(m, skinning_error::not_finite, 41, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    m.tangents[4 * 42 + 3] = nan;
    expect(m, skinning_error::not_finite, 42, 0);
  }
  {
    mesh<T> m(50, 4, 1);
    m.palette[17] = T(3) * m.palette[17];
    expect(m, skinning_error::invalid_palette, 0, 17);
  }
  {
    mesh<T> m(50, 4, 1);
    m.palette[18].dual.z = inf;
    expect(m, skinning_error::invalid_palette, 0, 18);
  }
  {
    // Antipodal influences q and −q are the same motion: the sign rule aligns them.
    mesh<T> m(50, 2, 1);
    m.indices[2 * 5] = 3, m.indices[2 * 5 + 1] = 4;
    m.palette[4] = -m.palette[3];
    m.weights[2 * 5] = m.weights[2 * 5 + 1] = T(0.5);
    REQUIRE(try_skin(m.dqs()));
    const point<T> moved = transform(m.palette[3], point<T>::at(m.position(5)));
    CHECK(close(m.skinned_position(5), moved.weighted_position, position_tolerance<T>));
  }
  // The first offending vertex wins.
  {
    mesh<T> m(50, 4, 1);
    m.positions[3 * 12] = nan;
    m.indices[4 * 11] = 999;
    expect(m, skinning_error::joint_out_of_range, 11, 999);
  }
}

TEMPLATE_TEST_CASE("skinning: invalid layouts are refused", "[skinning]", float, double) {
  using T = TestType;
  mesh<T> m(10, 4, 2);
  const auto refused = [&](const dqs_job<T>& job) {
    const auto before = m.out_positions;
    const skinning_result r = try_skin(job);
    CHECK(r.error == skinning_error::invalid_job);
    CHECK(m.out_positions == before);
    test::assertion_probe probe;
    skin(job);
    CHECK(probe.failures() == test::assertion_probe::expected(1));
    CHECK(m.out_positions == before);
  };
  const dqs_job<T> good = m.dqs();
  REQUIRE(good.validate());
  dqs_job<T> j = good;
  j.influence_count = 0;
  refused(j);
  j = good;
  j.influence_count = 9;
  refused(j);
  j = good;
  j.palette = nullptr;
  refused(j);
  j = good;
  j.palette_size = 0;
  refused(j);
  j = good;
  j.in_positions.size_bytes -= 1;
  refused(j);
  j = good;
  j.out_positions.stride_bytes = 2 * sizeof(T);
  refused(j);  // shorter than an element
  j = good;
  j.out_positions.stride_bytes += 1;
  refused(j);  // misaligned
  j = good;
  j.out_normals = {};
  refused(j);  // normals in without out
  j = good;
  j.in_tangents = {};
  refused(j);
  j = good;
  j.joint_weights.size_bytes = 0;
  refused(j);
  j = good;
  j.vertex_count = 11;
  refused(j);
  // No normals and no tangents, and zero vertices, are valid.
  j = good;
  j.in_normals = {};
  j.out_normals = {};
  j.in_tangents = {};
  j.out_tangents = {};
  CHECK(try_skin(j));
  j = good;
  j.vertex_count = 0;
  CHECK(try_skin(j));
  // LBS takes no palette_scale.
  const auto matrices = matrix_palette(m.palette);
  auto lbs = m.job(matrices.data());
  const mat3<T> s = mat3<T>::identity();
  lbs.palette_scale = &s;
  CHECK(try_skin(lbs).error == skinning_error::invalid_job);
}

TEMPLATE_TEST_CASE("skinning: skin asserts on a bad vertex, copies it and stays in bounds", "[skinning]", float, double) {
  using T = TestType;
  mesh<T> m(40, 4, 3);
  m.indices[4 * 7 + 1] = 60000;  // far outside the palette
  m.weights[4 * 7 + 1] = T(1);
  for (int i = 0; i < 4; ++i) m.weights[4 * 23 + i] = T(0);
  // Guard elements after the output spans.
  m.out_positions.resize(m.out_positions.size() + 8, T(-3));
  test::assertion_probe probe;
  skin(m.dqs());
  CHECK(probe.failures() >= test::assertion_probe::expected(1));
  for (const std::size_t v : {std::size_t(7), std::size_t(23)}) {
    CHECK(m.skinned_position(v) == m.position(v));
    CHECK(m.skinned_normal(v) == m.normal(v));
    CHECK(m.skinned_tangent(v) == m.tangent(v));
  }
  for (std::size_t i = 3 * m.vertices; i < m.out_positions.size(); ++i) CHECK(m.out_positions[i] == T(-3));
  // The other vertices are skinned normally.
  mesh<T> good(40, 4, 3);
  skin(good.dqs());
  for (std::size_t v = 0; v < m.vertices; ++v)
    if (v != 7 && v != 23) CHECK(m.skinned_position(v) == good.skinned_position(v));
}
