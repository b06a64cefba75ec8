// dualq/skinning.hpp — skinning whole meshes on the CPU: dual quaternion skinning (DQS, Kavan's
// dual quaternion linear blending per vertex, Goldman §1.6.3) and linear blend skinning (LBS)
// beside it, over strided vertex streams (docs/skinning.md).
//
// Opt-in like batch.hpp: not included by dualq.hpp, because its float kernel may include
// <immintrin.h> (SSE2 baseline on x86-64, AVX2+FMA or AVX-512 F+VL+DQ when compiled for; every
// other target, or -DDUALQ_SKINNING_SCALAR, runs the scalar kernel, which gives the same results
// within the bound stated at simd_ulp_bound below).
//
// ---- the contract (one vertex, k = influence_count ∈ 1..8 influences) -------------------------
// Inputs: joint indices jᵢ (< palette_size), weights wᵢ (finite, ≥ 0; unorm8/unorm16 weights are
// used as their integer values: the blend is invariant under scaling all weights of a vertex).
//   • Palette entry: the unit dual quaternion palette[j] = world[j] * inverse_bind[j]
//     (Goldman §1.4: b * a applies a first), see build_palette.
//   • Zero-weight slots (padding) are ignored entirely, also by the sign rule. Σ wᵢ = 0 is bad.
//   • Sign rule: the pivot d is the slot with the largest weight (the first on ties); each
//     qᵢ = palette[jᵢ] is replaced by −qᵢ when qᵢ.real · q_d.real < 0 (4-D dot).
//   • b = Σ (wᵢ/Σw) q̂ᵢ;  n = |b.real|;  c0 = b.real / n = (w, v);  c1 = b.dual / n = (s, t).
//     (Dividing by Σw first changes nothing after the division by n, and keeps b from
//     overflowing for huge weights.) n = 0 is bad; with the sign rule and a unit palette
//     n ≥ w_d/Σw ≥ 1/8, so antipodal influences (q, −q) are aligned, never cancelled.
//   • Position:  p′ = p + 2 v×(v×p + w p) + 2 (w t − s v + v×t)
//     = rotate(c0, p) + translation_part(c) — equal to transform(normalize(b), point p): the
//     scalar part of c1 c0* is dropped, which is the same as first making c0·c1 = 0 (§1.5.2).
//   • Normal and tangent xyz: rotated by c0 only, n′ = n + 2 v×(v×n + w n); tangent w (the
//     handedness sign) copied unchanged. Normals are not renormalized (rotations keep lengths).
// LBS (a skinning_matrix palette): M = Σ (wᵢ/Σw) Mᵢ, p′ = M (p; 1), normal and tangent xyz by
// the 3x3 block of M (not renormalized, as engines do), tangent w copied.
//
// ---- the API ----------------------------------------------------------------------------------
//   strided_span<E>                 {data, size_bytes, stride_bytes}: element i at data + i·stride
//   skinning_matrix<T>              [A | t], 3 rows of 4: the LBS palette entry
//   skinning_job<Palette, JointIndex = std::uint16_t, Weight = scalar>
//                                   ozz-animation's SkinningJob shape: vertex_count,
//                                   influence_count, palette, palette_size, optional
//                                   palette_scale, joint_indices, joint_weights, in/out positions,
//                                   normals, tangents; validate(), range(first, count)
//   dqs_job<T, JointIndex, Weight>, lbs_job<T, JointIndex, Weight>   the two palette kinds
//   skinning_result {error, vertex, joint}, skinning_error; palette_result {error, joint},
//   palette_error                   the answers of the checked entry points (true on success)
//   try_skin(job) -> skinning_result   checks everything first; on error writes nothing and names
//                                      the first offending vertex (or joint)
//   skin(job)                          asserts (DUALQ_ASSERT); never reads or writes outside the spans
//   build_palette / try_build_palette  from dual quaternions, from 4x4 matrices (rigid), to an
//                                      LBS palette; try_ names the offending joint (palette_result)
//   build_scaled_palette / try_build_scaled_palette
//                                      Kavan's two-phase path for scaled or sheared joints:
//                                      world·inverse_bind = [R S | t] split into the rigid unit
//                                      dual quaternion (R, t) and the scale/shear S (polar
//                                      decomposition), applied before the rigid part
// A range of vertices is skinned independently of every other vertex (job.range(first, count)),
// so engines can split a mesh over their job system; the output is bit-identical.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "convert.hpp"
#include "dual_quaternion.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

// The float SIMD kernels: SSE2 on x86 (4 vertices per group), AVX2 (+FMA when available) when
// compiled for (8 per group), AVX-512 F+VL+DQ when compiled for (16 per group).
// -DDUALQ_SKINNING_SCALAR, double, the scale path and every other target use the scalar kernel.
#if !defined(DUALQ_SKINNING_SCALAR) && defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__))
#define DUALQ_SKINNING_SIMD 1
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
// g++ 12 warns about its own _mm512_undefined_ps() (self-initialized) inside the AVX-512
// unpack intrinsics once they are inlined: a false positive in the compiler's header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#else
#include <immintrin.h>
#endif
#endif

namespace dualq {

// ---- strided vertex streams -------------------------------------------------------------------

/// A strided view of a vertex attribute in an engine buffer (interleaved or not): the
/// components of element i start at `data` + i·`stride_bytes` bytes, and `size_bytes` bytes are
/// accessible from `data`. An attribute is absent when `data` is null.
/// Requirements (checked by skinning_job::validate): `data` and `stride_bytes` aligned to
/// alignof(E), stride_bytes ≥ the element size, and enough bytes for vertex_count elements.
template <class E>
struct strided_span {
  E* data = nullptr;
  std::size_t size_bytes = 0;
  std::size_t stride_bytes = 0;

  /// `count` packed elements of `components` values each (stride = components · sizeof(E)).
  [[nodiscard]] static constexpr strided_span packed(E* first, std::size_t count, std::size_t components) noexcept {
    return {first, count * components * sizeof(E), components * sizeof(E)};
  }
  /// Element i: a pointer to its first component. Precondition: inside the span (not checked).
  [[nodiscard]] E* at(std::size_t i) const noexcept {
    using byte = std::conditional_t<std::is_const<E>::value, const unsigned char, unsigned char>;
    return reinterpret_cast<E*>(reinterpret_cast<byte*>(data) + i * stride_bytes);
  }
};

// ---- the LBS palette entry ----------------------------------------------------------------------

/// The affine map x ↦ A x + t as a 3x4 matrix [A | t], stored row by row (the GPU skinning
/// layout): rows[r] = (A(r,0), A(r,1), A(r,2), t_r). Aggregate, trivially copyable.
template <class T>
struct skinning_matrix {
  T rows[3][4];

  /// The top three rows of a 4x4 matrix (its bottom row is dropped: see try_build_palette).
  [[nodiscard]] static constexpr skinning_matrix from(const mat4<T>& m) noexcept {
    skinning_matrix s{};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 4; ++c) s.rows[r][c] = m(r, c);
    return s;
  }
  /// [R | t] of the unit dual quaternion q (to_mat4, Goldman §1.9.2). Precondition: q unit.
  [[nodiscard]] static skinning_matrix from(const dual_quaternion<T>& q) noexcept { return from(to_mat4(q)); }
};

// ---- results of the checked entry points ------------------------------------------------------

/// Why a palette could not be built.
enum class palette_error : unsigned char {
  none,
  not_finite,  ///< an input has a NaN or infinite entry
  not_unit,    ///< a dual quaternion input is not unit (is_unit)
  not_rigid,   ///< world · inverse_bind is not a rigid motion within the tolerance (is_rigid)
  not_affine,  ///< the bottom row of world · inverse_bind is not (0, 0, 0, 1)
  singular,    ///< scaled palette: the 3x3 block is singular, a reflection (det ≤ 0) or too ill-conditioned
};
/// The answer of try_build_palette / try_build_scaled_palette: true when every joint was
/// written; otherwise nothing was written and `joint` is the first offending joint.
struct [[nodiscard]] palette_result {
  palette_error error = palette_error::none;
  std::size_t joint = 0;
  constexpr explicit operator bool() const noexcept { return error == palette_error::none; }
};

/// Why a skinning job was refused.
enum class skinning_error : unsigned char {
  none,
  invalid_job,         ///< validate() fails: counts, null or misaligned spans, spans too short
  invalid_palette,     ///< palette[joint] is not finite or not unit (palette_scale[joint] not finite)
  joint_out_of_range,  ///< a joint index ≥ palette_size (`joint` holds the index)
  invalid_weight,      ///< a weight is NaN, infinite or negative, or the weight sum overflows
  zero_weights,        ///< the weights sum to 0, or to so little that 1/Σwᵢ overflows (Σwᵢ < 1/max)
  /// |b.real|² ≤ ε² for the weights divided by their sum: the aligned influences cancel (DQS
  /// only). The dominant-weight sign rule makes b.real · q_d.real ≥ w_d, so with a unit palette
  /// (which try_skin checks first) |b.real| ≥ max wᵢ/Σwᵢ ≥ 1/8 and this cannot happen:
  /// antipodal pairs q, −q are aligned, not cancelled. It answers palettes that fail is_unit.
  antipodal,
  not_finite,  ///< an input position, normal or tangent is NaN or infinite
};
/// The answer of try_skin: true when every vertex was written; otherwise nothing was written,
/// `vertex` is the first offending vertex (0 for invalid_job) and `joint` the offending joint
/// (invalid_palette, joint_out_of_range; 0 otherwise).
struct [[nodiscard]] skinning_result {
  skinning_error error = skinning_error::none;
  std::size_t vertex = 0;
  std::size_t joint = 0;
  constexpr explicit operator bool() const noexcept { return error == skinning_error::none; }
};

namespace detail {
template <class P> struct palette_scalar {};
template <class T> struct palette_scalar<dual_quaternion<T>> { using type = T; };
template <class T> struct palette_scalar<skinning_matrix<T>> { using type = T; };
template <class P> using palette_scalar_t = typename palette_scalar<P>::type;
}  // namespace detail

// ---- the skinning job -------------------------------------------------------------------------

/// One skinning job over a vertex stream, in the shape of ozz-animation's SkinningJob.
/// `Palette` is dual_quaternion<T> (DQS) or skinning_matrix<T> (LBS); `JointIndex` is
/// std::uint8_t or std::uint16_t; `Weight` is T, std::uint8_t (unorm8) or std::uint16_t (unorm16).
/// Per vertex: `influence_count` joint indices and as many weights (all of them: they need not
/// sum to 1), 3 position components, optionally 3 normal components and 4 tangent components
/// (xyz and the handedness w). An output span may be the same memory as its input span
/// (in-place skinning, same data and stride); other overlaps are not allowed.
template <class Palette, class JointIndex = std::uint16_t, class Weight = detail::palette_scalar_t<Palette>>
struct skinning_job {
  using scalar = detail::palette_scalar_t<Palette>;
  static_assert(std::is_same<JointIndex, std::uint8_t>::value || std::is_same<JointIndex, std::uint16_t>::value,
                "skinning_job: joint indices are std::uint8_t or std::uint16_t");
  static_assert(std::is_same<Weight, scalar>::value || std::is_same<Weight, std::uint8_t>::value ||
                    std::is_same<Weight, std::uint16_t>::value,
                "skinning_job: weights are the palette's scalar, std::uint8_t (unorm8) or std::uint16_t (unorm16)");

  std::size_t vertex_count = 0;
  std::size_t influence_count = 0;  ///< 1..8
  const Palette* palette = nullptr;
  std::size_t palette_size = 0;
  /// Optional (DQS only; null for LBS): Kavan's two-phase scale/shear, one 3x3 matrix per joint
  /// (build_scaled_palette). Then p is first mapped by S = Σ wᵢ Sᵢ / Σ wᵢ, normals by S⁻ᵀ and
  /// tangents by S (both rescaled to their input length), then skinned by the rigid palette.
  const mat3<scalar>* palette_scale = nullptr;

  strided_span<const JointIndex> joint_indices;
  strided_span<const Weight> joint_weights;
  strided_span<const scalar> in_positions;
  strided_span<scalar> out_positions;
  strided_span<const scalar> in_normals;  ///< optional: with out_normals, or both absent
  strided_span<scalar> out_normals;
  strided_span<const scalar> in_tangents;  ///< optional (4 components): with out_tangents
  strided_span<scalar> out_tangents;

  /// The layout checks of try_skin (no vertex data read): 1 ≤ influence_count ≤ 8, a
  /// non-null palette with palette_size ≥ 1 (and ≤ 65536), palette_scale null for LBS, every
  /// present span aligned, with stride ≥ its element size and size_bytes for vertex_count
  /// elements, normals and tangents in and out both present or both absent.
  [[nodiscard]] bool validate() const noexcept;

  /// The job restricted to vertices [first, first + count): every span advanced by first
  /// elements. Skinning the ranges of a partition gives bit-identical output to one job.
  /// Precondition: first + count ≤ vertex_count (asserted; the range is clamped otherwise).
  [[nodiscard]] skinning_job range(std::size_t first, std::size_t count) const noexcept;
};

template <class T, class JointIndex = std::uint16_t, class Weight = T>
using dqs_job = skinning_job<dual_quaternion<T>, JointIndex, Weight>;
template <class T, class JointIndex = std::uint16_t, class Weight = T>
using lbs_job = skinning_job<skinning_matrix<T>, JointIndex, Weight>;

namespace detail {

template <class E>
[[nodiscard]] bool span_fits(const strided_span<E>& s, std::size_t count, std::size_t components) noexcept {
  if (s.data == nullptr) return false;
  if (reinterpret_cast<std::uintptr_t>(s.data) % alignof(E) != 0 || s.stride_bytes % alignof(E) != 0) return false;
  const std::size_t element = components * sizeof(E);
  if (count == 0) return true;
  if (s.stride_bytes < element) return false;
  if (count - 1 > (std::numeric_limits<std::size_t>::max() - element) / s.stride_bytes) return false;
  return (count - 1) * s.stride_bytes + element <= s.size_bytes;
}
template <class E>
[[nodiscard]] strided_span<E> advanced(const strided_span<E>& s, std::size_t first) noexcept {
  if (s.data == nullptr) return s;
  const std::size_t offset = first * s.stride_bytes;
  strided_span<E> r = s;
  r.data = s.at(first);
  r.size_bytes = offset <= s.size_bytes ? s.size_bytes - offset : 0;
  return r;
}

/// A weight as the palette's scalar: floats as they are, unorm8/16 as their integer value.
template <class T, class Weight>
[[nodiscard]] constexpr T weight_value(Weight w) noexcept { return static_cast<T>(w); }

template <class T> [[nodiscard]] bool finite3(const T* v) noexcept { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
template <class T> [[nodiscard]] constexpr vec3<T> load3(const T* v) noexcept { return {v[0], v[1], v[2]}; }
template <class T> constexpr void store3(T* out, const vec3<T>& v) noexcept {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

/// The cofactor matrix cof(A) = det(A) A⁻ᵀ, columns (a1×a2, a2×a0, a0×a1) of the columns aᵢ.
template <class T>
[[nodiscard]] constexpr mat3<T> cofactor(const mat3<T>& a) noexcept {
  const vec3<T> a0{a(0, 0), a(1, 0), a(2, 0)}, a1{a(0, 1), a(1, 1), a(2, 1)}, a2{a(0, 2), a(1, 2), a(2, 2)};
  const vec3<T> c[3] = {cross(a1, a2), cross(a2, a0), cross(a0, a1)};
  mat3<T> m{};
  for (std::size_t j = 0; j < 3; ++j) {
    m(0, j) = c[j].x;
    m(1, j) = c[j].y;
    m(2, j) = c[j].z;
  }
  return m;
}

/// The influences of one vertex as scalars, zero-weight slots dropped, and the dominant slot.
template <class T>
struct vertex_influences {
  std::size_t joint[8];
  T weight[8];
  std::size_t count;
  std::size_t dominant;
  T weight_sum;
};

template <class Job>
[[nodiscard]] vertex_influences<typename Job::scalar> gather_influences(const Job& job, std::size_t v) noexcept {
  using T = typename Job::scalar;
  vertex_influences<T> in{};
  const auto* indices = job.joint_indices.at(v);
  const auto* weights = job.joint_weights.at(v);
  T best = T(0);
  for (std::size_t i = 0; i < job.influence_count; ++i) {
    const T w = weight_value<T>(weights[i]);
    if (!(w != T(0))) continue;  // padding (NaN is not padding: w != 0 holds for NaN)
    in.joint[in.count] = indices[i];
    in.weight[in.count] = w;
    const bool larger = w > best;  // selects, not a branch: random weights would mispredict it
    best = larger ? w : best;
    in.dominant = larger ? in.count : in.dominant;
    in.weight_sum += w;
    ++in.count;
  }
  return in;
}

/// b = Σ (wᵢ/Σw) q̂ᵢ with the dominant-weight sign rule (contract above; dividing the weights
/// by their sum first changes nothing after normalization and keeps b of size ≤ 1 + |t|/2, so
/// huge weights cannot overflow it). Joints are in range, the sum usable (weight_sum_error).
template <class T>
[[nodiscard]] dual_quaternion<T> aligned_sum(const dual_quaternion<T>* palette, const vertex_influences<T>& in) noexcept {
  const quaternion<T> pivot = palette[in.joint[in.dominant]].real;
  const T inverse_sum = T(1) / in.weight_sum;
  dual_quaternion<T> b = dual_quaternion<T>::zero();
  for (std::size_t i = 0; i < in.count; ++i) {
    const dual_quaternion<T>& q = palette[in.joint[i]];
    const T w = (dot(q.real, pivot) < T(0) ? -in.weight[i] : in.weight[i]) * inverse_sum;
    b.real += w * q.real;
    b.dual += w * q.dual;
  }
  return b;
}

/// Whether the weight sum of a vertex is usable (each weight finite and ≥ 0 is checked by the
/// caller): finite (else invalid_weight), and ≥ 1/max so that 1/Σw is finite (else zero_weights).
template <class T>
[[nodiscard]] skinning_error weight_sum_error(T sum) noexcept {
  if (!(sum <= std::numeric_limits<T>::max())) return skinning_error::invalid_weight;
  if (!(sum >= T(1) / std::numeric_limits<T>::max())) return skinning_error::zero_weights;
  return skinning_error::none;
}
/// |b.real|² of the sum with normalized weights is usable: above ε² and finite
/// (skinning_error::antipodal).
template <class T>
[[nodiscard]] bool usable_real_norm(T n2) noexcept {
  return n2 > epsilon<T> * epsilon<T> && n2 <= std::numeric_limits<T>::max();
}

/// The normalized blend (c0, c1) = b / |b.real| applied to the vertex attributes (contract).
template <class T>
struct rigid_blend {
  dual_quaternion<T> c;
  [[nodiscard]] vec3<T> move_point(const vec3<T>& p) const noexcept { return rotate(c.real, p) + translation_part(c); }
  [[nodiscard]] vec3<T> move_vector(const vec3<T>& n) const noexcept { return rotate(c.real, n); }
};

/// The LBS blend M = Σ wᵢ Mᵢ / Σ wᵢ.
template <class T>
struct matrix_blend {
  skinning_matrix<T> m;
  [[nodiscard]] vec3<T> move_vector(const vec3<T>& n) const noexcept {
    return {m.rows[0][0] * n.x + m.rows[0][1] * n.y + m.rows[0][2] * n.z,
            m.rows[1][0] * n.x + m.rows[1][1] * n.y + m.rows[1][2] * n.z,
            m.rows[2][0] * n.x + m.rows[2][1] * n.y + m.rows[2][2] * n.z};
  }
  [[nodiscard]] vec3<T> move_point(const vec3<T>& p) const noexcept {
    return move_vector(p) + vec3<T>{m.rows[0][3], m.rows[1][3], m.rows[2][3]};
  }
};

/// v rescaled to length |reference| (identity when v = 0 or either length is not usable).
template <class T>
[[nodiscard]] vec3<T> with_length_of(const vec3<T>& v, const vec3<T>& reference) noexcept {
  const T lv = length(v);
  if (!(lv > T(0)) || !std::isfinite(lv)) return v;
  return (length(reference) / lv) * v;
}

/// Per-vertex checks of try_skin, in order: joints, weights, attributes, cancellation.
template <class Job>
[[nodiscard]] skinning_result check_vertex(const Job& job, std::size_t v) noexcept {
  using T = typename Job::scalar;
  const auto* indices = job.joint_indices.at(v);
  const auto* weights = job.joint_weights.at(v);
  for (std::size_t i = 0; i < job.influence_count; ++i)
    if (static_cast<std::size_t>(indices[i]) >= job.palette_size)
      return {skinning_error::joint_out_of_range, v, static_cast<std::size_t>(indices[i])};
  for (std::size_t i = 0; i < job.influence_count; ++i) {
    const T w = weight_value<T>(weights[i]);
    if (!std::isfinite(w) || w < T(0)) return {skinning_error::invalid_weight, v, 0};
  }
  const vertex_influences<T> in = gather_influences(job, v);
  const skinning_error sum_error = weight_sum_error(in.weight_sum);
  if (sum_error != skinning_error::none) return {sum_error, v, 0};
  if (!finite3(job.in_positions.at(v))) return {skinning_error::not_finite, v, 0};
  if (job.in_normals.data != nullptr && !finite3(job.in_normals.at(v))) return {skinning_error::not_finite, v, 0};
  if (job.in_tangents.data != nullptr &&
      (!finite3(job.in_tangents.at(v)) || !std::isfinite(job.in_tangents.at(v)[3])))
    return {skinning_error::not_finite, v, 0};
  if constexpr (std::is_same<std::remove_cv_t<std::remove_pointer_t<decltype(job.palette)>>, dual_quaternion<T>>::value) {
    const dual_quaternion<T> b = aligned_sum(job.palette, in);
    if (!usable_real_norm(dot(b.real, b.real))) return {skinning_error::antipodal, v, 0};
  }
  return {};
}

/// The blend of one valid vertex (DQS), or empty-equivalent `ok = false` when it is unusable.
template <class T>
bool blend_vertex(const dual_quaternion<T>* palette, const vertex_influences<T>& in, rigid_blend<T>& out) noexcept {
  if (weight_sum_error(in.weight_sum) != skinning_error::none) return false;
  const dual_quaternion<T> b = aligned_sum(palette, in);
  const T n2 = dot(b.real, b.real);
  if (!usable_real_norm(n2)) return false;
  const T inverse_n = T(1) / std::sqrt(n2);
  out.c = inverse_n * b;
  return true;
}
/// The blend of one valid vertex (LBS).
template <class T>
bool blend_vertex(const skinning_matrix<T>* palette, const vertex_influences<T>& in, matrix_blend<T>& out) noexcept {
  if (weight_sum_error(in.weight_sum) != skinning_error::none) return false;
  // Σ (wᵢ/Σw) Mᵢ: the weights divided by their sum first (as aligned_sum), so huge weights
  // cannot overflow the blended matrix.
  const T inverse_sum = T(1) / in.weight_sum;
  skinning_matrix<T> m{};
  for (std::size_t i = 0; i < in.count; ++i) {
    const skinning_matrix<T>& p = palette[in.joint[i]];
    const T w = in.weight[i] * inverse_sum;
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 4; ++c) m.rows[r][c] += w * p.rows[r][c];
  }
  out.m = m;
  return true;
}

template <class T> struct blend_of {};
template <class T> struct blend_of<dual_quaternion<T>> { using type = rigid_blend<T>; };
template <class T> struct blend_of<skinning_matrix<T>> { using type = matrix_blend<T>; };

/// Copies a vertex's inputs to its outputs (the fallback of skin() for a bad vertex).
template <class Job>
void copy_vertex(const Job& job, std::size_t v) noexcept {
  using T = typename Job::scalar;
  const T* p = job.in_positions.at(v);
  store3(job.out_positions.at(v), load3(p));
  if (job.in_normals.data != nullptr) store3(job.out_normals.at(v), load3(job.in_normals.at(v)));
  if (job.in_tangents.data != nullptr) {
    const T* t = job.in_tangents.at(v);
    T* o = job.out_tangents.at(v);
    const T w = t[3];
    store3(o, load3(t));
    o[3] = w;
  }
}

/// The scalar kernel: vertices [first, last) of a valid layout. Returns the number of bad
/// vertices met (each asserted by the caller's policy and copied unchanged).
template <class Job>
std::size_t skin_scalar(const Job& job, std::size_t first, std::size_t last) noexcept {
  using T = typename Job::scalar;
  using P = std::remove_cv_t<std::remove_pointer_t<decltype(job.palette)>>;
  std::size_t bad = 0;
  for (std::size_t v = first; v < last; ++v) {
    vertex_influences<T> in = gather_influences(job, v);
    bool ok = true;
    for (std::size_t i = 0; i < in.count; ++i)
      if (in.joint[i] >= job.palette_size) {
        ok = false;
        break;
      }
    typename blend_of<P>::type blend{};
    if (ok) ok = blend_vertex(job.palette, in, blend);
    if (!ok) {
      ++bad;
      copy_vertex(job, v);
      continue;
    }
    vec3<T> p = load3(job.in_positions.at(v));
    vec3<T> n{}, t{};
    T tw = T(0);
    const bool normals = job.in_normals.data != nullptr, tangents = job.in_tangents.data != nullptr;
    if (normals) n = load3(job.in_normals.at(v));
    if (tangents) {
      t = load3(job.in_tangents.at(v));
      tw = job.in_tangents.at(v)[3];
    }
    if (job.palette_scale != nullptr) {
      // Kavan's two-phase skinning: the blended scale/shear first, then the rigid blend.
      mat3<T> s = mat3<T>::zero();
      for (std::size_t i = 0; i < in.count; ++i) s = s + (in.weight[i] / in.weight_sum) * job.palette_scale[in.joint[i]];
      p = s * p;
      if (normals) n = with_length_of(cofactor(s) * n, n);
      if (tangents) t = with_length_of(s * t, t);
    }
    store3(job.out_positions.at(v), blend.move_point(p));
    if (normals) store3(job.out_normals.at(v), blend.move_vector(n));
    if (tangents) {
      T* o = job.out_tangents.at(v);
      store3(o, blend.move_vector(t));
      o[3] = tw;
    }
  }
  return bad;
}

}  // namespace detail

template <class Palette, class JointIndex, class Weight>
[[nodiscard]] bool skinning_job<Palette, JointIndex, Weight>::validate() const noexcept {
  if (influence_count < 1 || influence_count > 8) return false;
  if (palette == nullptr || palette_size < 1 || palette_size > 65536) return false;
  if (!std::is_same<Palette, dual_quaternion<scalar>>::value && palette_scale != nullptr) return false;
  if (vertex_count == 0) return true;
  if (!detail::span_fits(joint_indices, vertex_count, influence_count)) return false;
  if (!detail::span_fits(joint_weights, vertex_count, influence_count)) return false;
  if (!detail::span_fits(in_positions, vertex_count, 3) || !detail::span_fits(out_positions, vertex_count, 3)) return false;
  if ((in_normals.data == nullptr) != (out_normals.data == nullptr)) return false;
  if (in_normals.data != nullptr &&
      (!detail::span_fits(in_normals, vertex_count, 3) || !detail::span_fits(out_normals, vertex_count, 3)))
    return false;
  if ((in_tangents.data == nullptr) != (out_tangents.data == nullptr)) return false;
  if (in_tangents.data != nullptr &&
      (!detail::span_fits(in_tangents, vertex_count, 4) || !detail::span_fits(out_tangents, vertex_count, 4)))
    return false;
  return true;
}

template <class Palette, class JointIndex, class Weight>
[[nodiscard]] skinning_job<Palette, JointIndex, Weight> skinning_job<Palette, JointIndex, Weight>::range(
    std::size_t first, std::size_t count) const noexcept {
  DUALQ_ASSERT(first <= vertex_count && count <= vertex_count - first, "skinning_job::range: outside the job");
  if (first > vertex_count) first = vertex_count;
  if (count > vertex_count - first) count = vertex_count - first;
  skinning_job r = *this;
  r.vertex_count = count;
  r.joint_indices = detail::advanced(joint_indices, first);
  r.joint_weights = detail::advanced(joint_weights, first);
  r.in_positions = detail::advanced(in_positions, first);
  r.out_positions = detail::advanced(out_positions, first);
  r.in_normals = detail::advanced(in_normals, first);
  r.out_normals = detail::advanced(out_normals, first);
  r.in_tangents = detail::advanced(in_tangents, first);
  r.out_tangents = detail::advanced(out_tangents, first);
  return r;
}

namespace detail {
template <class T>
[[nodiscard]] bool palette_entry_usable(const dual_quaternion<T>& q) noexcept { return is_finite(q) && is_unit(q); }
template <class T>
[[nodiscard]] bool palette_entry_usable(const skinning_matrix<T>& m) noexcept {
  for (const auto& row : m.rows)
    for (const T v : row)
      if (!is_finite(v)) return false;
  return true;
}
template <class Job>
std::size_t skin_dispatch(const Job& job) noexcept;
}  // namespace detail

/// Skins every vertex of `job` after checking all of it: the layout (validate), the palette
/// (finite and unit dual quaternions, finite matrices and scales) and every vertex (joint
/// indices < palette_size, weights finite and ≥ 0 with a usable sum, finite positions, normals
/// and tangents, DQS influences that do not cancel). On the first error nothing is written and
/// the result names it; otherwise the outputs equal skin(job) bit for bit.
namespace detail {
/// Every check of try_skin, in order: layout, palette, vertices.
template <class Job>
[[nodiscard]] skinning_result check_job(const Job& job) noexcept {
  if (!job.validate()) return {skinning_error::invalid_job, 0, 0};
  for (std::size_t j = 0; j < job.palette_size; ++j) {
    bool usable = palette_entry_usable(job.palette[j]);
    if (job.palette_scale != nullptr)
      usable = usable && is_finite(job.palette_scale[j]);
    if (!usable) return {skinning_error::invalid_palette, 0, j};
  }
  for (std::size_t v = 0; v < job.vertex_count; ++v) {
    const skinning_result r = check_vertex(job, v);
    if (!r) return r;
  }
  return {};
}
}  // namespace detail

template <class Palette, class JointIndex, class Weight>
[[nodiscard]] skinning_result try_skin(const skinning_job<Palette, JointIndex, Weight>& job) noexcept {
  const skinning_result r = detail::check_job(job);
  if (r) detail::skin_dispatch(job);
  return r;
}

/// Skins every vertex of `job` (the contract at the top of this header). Preconditions (the
/// checks of try_skin): a valid layout — asserted; if the handler returns, nothing is written;
/// palette and vertices valid — asserted in builds with assertions (checked as by try_skin);
/// whatever the build, a vertex with a joint index out of range, a zero or unusable weight sum
/// or cancelling influences is written as its inputs copied unchanged, and no access leaves
/// the spans or the palette. NaN or infinite inputs otherwise give non-finite outputs.
template <class Palette, class JointIndex, class Weight>
void skin(const skinning_job<Palette, JointIndex, Weight>& job) noexcept {
  const bool valid = job.validate();
  DUALQ_ASSERT(valid, "skin: invalid job layout (see skinning_job::validate)");
  if (!valid) return;
#ifndef NDEBUG
  DUALQ_ASSERT(static_cast<bool>(detail::check_job(job)), "skin: bad palette or vertex (see try_skin)");
#endif
  const std::size_t bad = detail::skin_dispatch(job);
  DUALQ_ASSERT(bad == 0, "skin: vertices with bad joints or weights were copied unchanged");
  static_cast<void>(bad);
}

// ---- palettes ---------------------------------------------------------------------------------

namespace detail {
/// The two phases of every palette builder, so that nothing is half-written on failure:
/// joint(j, false) checks joint j and returns its error (writing nothing), and only when every
/// joint passes, joint(j, true) writes each entry.
template <class Joint>
[[nodiscard]] palette_result build_every_joint(std::size_t joint_count, const Joint& joint) noexcept {
  for (std::size_t j = 0; j < joint_count; ++j) {
    const palette_error e = joint(j, false);
    if (e != palette_error::none) return {e, j};
  }
  for (std::size_t j = 0; j < joint_count; ++j) static_cast<void>(joint(j, true));
  return {};
}
/// not_finite, not_affine (bottom row not (0, 0, 0, 1) within tolerance) or none for the
/// product m = world · inverse_bind of a joint.
template <class T>
[[nodiscard]] palette_error affine_product_error(const mat4<T>& m, T tolerance) noexcept {
  if (!is_finite(m)) return palette_error::not_finite;
  if (!(std::fabs(m(3, 0)) <= tolerance && std::fabs(m(3, 1)) <= tolerance && std::fabs(m(3, 2)) <= tolerance &&
        std::fabs(m(3, 3) - T(1)) <= tolerance))
    return palette_error::not_affine;
  return palette_error::none;
}
/// The asserting twin of a palette builder: DUALQ_ASSERT(message) on failure (nothing written).
inline void assert_palette(const palette_result& r, const char* message) noexcept {
  DUALQ_ASSERT(static_cast<bool>(r), message);
  static_cast<void>(r);
  static_cast<void>(message);
}
}  // namespace detail

/// palette[j] = normalize(world[j] * inverse_bind[j]) for j < joint_count (Goldman §1.4:
/// the inverse bind pose applies first; §1.5.2 renormalization removes the rounding of the
/// product), or nothing written and the first joint whose world or inverse bind motion is not
/// finite (palette_error::not_finite) or not unit (not_unit).
template <class T>
palette_result try_build_palette(const dual_quaternion<T>* world, const dual_quaternion<T>* inverse_bind,
                                 std::size_t joint_count, dual_quaternion<T>* palette) noexcept {
  return detail::build_every_joint(joint_count, [&](std::size_t j, bool write) {
    if (!detail::is_finite(world[j]) || !detail::is_finite(inverse_bind[j])) return palette_error::not_finite;
    if (!is_unit(world[j]) || !is_unit(inverse_bind[j])) return palette_error::not_unit;
    if (write) palette[j] = normalize(world[j] * inverse_bind[j]);
    return palette_error::none;
  });
}
/// palette[j] = normalize(world[j] * inverse_bind[j]) (see try_build_palette). Precondition:
/// the inputs are finite unit dual quaternions (asserted; if the handler returns, nothing is written).
template <class T>
void build_palette(const dual_quaternion<T>* world, const dual_quaternion<T>* inverse_bind,
                   std::size_t joint_count, dual_quaternion<T>* palette) noexcept {
  detail::assert_palette(try_build_palette(world, inverse_bind, joint_count, palette),
                         "build_palette: a joint's motion is not a finite unit dual quaternion");
}

/// palette[j] = the unit dual quaternion of the 4x4 matrix world[j] · inverse_bind[j]
/// (from_mat4, Goldman §1.9.2), or nothing written and the first joint whose product is not
/// finite (not_finite) or not rigid within `tolerance` (not_rigid: scale, shear, reflection).
/// Bind and joint matrices may each carry scale as long as their product is rigid (the usual
/// asset case at rest); for scale that survives the product use try_build_scaled_palette.
template <class T>
palette_result try_build_palette(const mat4<T>* world, const mat4<T>* inverse_bind, std::size_t joint_count,
                                 dual_quaternion<T>* palette, T tolerance = default_tolerance<T>) noexcept {
  return detail::build_every_joint(joint_count, [&](std::size_t j, bool write) {
    const mat4<T> m = world[j] * inverse_bind[j];
    if (!detail::is_finite(m)) return palette_error::not_finite;
    if (!is_rigid(m, tolerance)) return palette_error::not_rigid;
    if (write) palette[j] = from_mat4(m, tolerance);  // is_rigid passed: the precondition holds
    return palette_error::none;
  });
}
/// The rigid palette of 4x4 matrices (see try_build_palette). Precondition: every product is
/// rigid (asserted; if the handler returns, nothing is written).
template <class T>
void build_palette(const mat4<T>* world, const mat4<T>* inverse_bind, std::size_t joint_count,
                   dual_quaternion<T>* palette, T tolerance = default_tolerance<T>) noexcept {
  detail::assert_palette(try_build_palette(world, inverse_bind, joint_count, palette, tolerance),
                         "build_palette: world * inverse_bind is not rigid (see try_build_scaled_palette)");
}

/// The LBS palette: palette[j] = the top three rows of world[j] · inverse_bind[j], or nothing
/// written and the first joint whose product is not finite (not_finite) or whose bottom row is
/// not (0, 0, 0, 1) within `tolerance` (not_affine). Scale and shear are kept (LBS blends them).
template <class T>
palette_result try_build_palette(const mat4<T>* world, const mat4<T>* inverse_bind, std::size_t joint_count,
                                 skinning_matrix<T>* palette, T tolerance = default_tolerance<T>) noexcept {
  return detail::build_every_joint(joint_count, [&](std::size_t j, bool write) {
    const mat4<T> m = world[j] * inverse_bind[j];
    const palette_error e = detail::affine_product_error(m, tolerance);
    if (e == palette_error::none && write) palette[j] = skinning_matrix<T>::from(m);
    return e;
  });
}
/// The LBS palette (see try_build_palette). Precondition: every product is affine (asserted;
/// if the handler returns, nothing is written).
template <class T>
void build_palette(const mat4<T>* world, const mat4<T>* inverse_bind, std::size_t joint_count,
                   skinning_matrix<T>* palette, T tolerance = default_tolerance<T>) noexcept {
  detail::assert_palette(try_build_palette(world, inverse_bind, joint_count, palette, tolerance),
                         "build_palette: world * inverse_bind is not affine");
}

namespace detail {
/// The polar decomposition A = R S (R a rotation, S symmetric positive definite) of a 3x3
/// matrix with det A > 0, by Newton's iteration X ← (X + X⁻ᵀ)/2 with X⁻ᵀ = cof(X)/det X,
/// which converges quadratically to R. False when det A ≤ 0, A is not finite, or the iteration
/// does not settle within 64 steps (condition number beyond about 1e7 float / 1e15 double).
template <class T>
[[nodiscard]] bool polar_decomposition(const mat3<T>& a, mat3<T>& rotation, mat3<T>& stretch) noexcept {
  if (!is_finite(a)) return false;
  mat3<T> x = a;
  for (int step = 0; step < 64; ++step) {
    const T det = determinant(x);
    if (!(det > T(0)) || !std::isfinite(det)) return false;
    const mat3<T> next = T(0.5) * (x + (T(1) / det) * cofactor(x));
    T change = T(0);
    for (std::size_t i = 0; i < 9; ++i) change = std::fmax(change, std::fabs(next.data[i] - x.data[i]));
    x = next;
    if (change <= T(8) * epsilon<T>) {
      if (!is_rotation(x)) return false;
      rotation = x;
      const mat3<T> s = transpose(x) * a;
      stretch = T(0.5) * (s + transpose(s));  // symmetric up to rounding: symmetrize
      return true;
    }
  }
  return false;
}
}  // namespace detail

/// Kavan's two-phase palette for joints that carry scale or shear: world[j] · inverse_bind[j]
/// = [A | t] with A = R S (polar decomposition: R a rotation, S symmetric positive definite)
/// is split into the rigid palette[j] = (R, t) as a unit dual quaternion and scale[j] = S, so
/// that palette[j] applied after scale[j] is exactly the joint's affine map. Pass `scale` as
/// skinning_job::palette_scale. Nothing written and the first offending joint when a product is
/// not finite (not_finite), not affine (not_affine) or has a singular, reflecting or too
/// ill-conditioned 3x3 block (singular).
template <class T>
palette_result try_build_scaled_palette(const mat4<T>* world, const mat4<T>* inverse_bind, std::size_t joint_count,
                                        dual_quaternion<T>* palette, mat3<T>* scale,
                                        T tolerance = default_tolerance<T>) noexcept {
  return detail::build_every_joint(joint_count, [&](std::size_t j, bool write) {
    const mat4<T> m = world[j] * inverse_bind[j];
    const palette_error e = detail::affine_product_error(m, tolerance);
    if (e != palette_error::none) return e;
    mat3<T> r{}, s{};
    if (!detail::polar_decomposition(linear_block(m), r, s)) return palette_error::singular;
    if (write) {
      palette[j] = dual_quaternion<T>::from_rotation_translation(from_mat3(r), translation_column(m));
      scale[j] = s;
    }
    return palette_error::none;
  });
}
/// Kavan's two-phase palette (see try_build_scaled_palette). Precondition: every product is
/// affine with a non-singular, non-reflecting 3x3 block (asserted; if the handler returns,
/// nothing is written).
template <class T>
void build_scaled_palette(const mat4<T>* world, const mat4<T>* inverse_bind, std::size_t joint_count,
                          dual_quaternion<T>* palette, mat3<T>* scale, T tolerance = default_tolerance<T>) noexcept {
  detail::assert_palette(try_build_scaled_palette(world, inverse_bind, joint_count, palette, scale, tolerance),
                         "build_scaled_palette: world * inverse_bind is singular, a reflection or not affine");
}

// ---- the kernels ------------------------------------------------------------------------------

namespace detail {
/// The SIMD kernel's results differ from the scalar kernel's by at most this many units of
/// epsilon<float>, relative to 1 + |p| + |t| for positions and to 1 for unit normals and
/// tangents (tests/test_skinning.cpp holds it); the scalar kernel is the reference of the
/// contract. The difference is the order of the sums and fused multiply-adds.
constexpr int simd_ulp_bound = 16;

#if defined(DUALQ_SKINNING_SIMD)
namespace simd {

#if defined(__GNUC__) || defined(__clang__)
#define DUALQ_SKINNING_INLINE inline __attribute__((always_inline))
#else
#define DUALQ_SKINNING_INLINE inline
#endif

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
constexpr std::size_t lanes = 16;
struct vf {
  __m512 v;
};
struct vmask {
  __mmask16 m;
};
[[nodiscard]] inline vf splat(float x) noexcept { return {_mm512_set1_ps(x)}; }
[[nodiscard]] inline vf load(const float* p) noexcept { return {_mm512_loadu_ps(p)}; }
inline void store(float* p, vf a) noexcept { _mm512_storeu_ps(p, a.v); }
inline void store_integers(std::int32_t* p, vf a) noexcept { _mm512_storeu_si512(p, _mm512_cvttps_epi32(a.v)); }
[[nodiscard]] inline vf operator+(vf a, vf b) noexcept { return {_mm512_add_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator-(vf a, vf b) noexcept { return {_mm512_sub_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator*(vf a, vf b) noexcept { return {_mm512_mul_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator/(vf a, vf b) noexcept { return {_mm512_div_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator^(vf a, vf b) noexcept { return {_mm512_xor_ps(a.v, b.v)}; }
[[nodiscard]] inline vf maximum(vf a, vf b) noexcept { return {_mm512_max_ps(a.v, b.v)}; }
[[nodiscard]] inline vf fma(vf a, vf b, vf c) noexcept { return {_mm512_fmadd_ps(a.v, b.v, c.v)}; }
[[nodiscard]] inline vmask less(vf a, vf b) noexcept { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)}; }
[[nodiscard]] inline vmask less_equal(vf a, vf b) noexcept { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OQ)}; }
[[nodiscard]] inline unsigned mask_bits(vmask m) noexcept { return static_cast<unsigned>(m.m); }
[[nodiscard]] inline vf select(vmask m, vf a, vf b) noexcept { return {_mm512_mask_blend_ps(m.m, b.v, a.v)}; }
[[nodiscard]] inline vf negate_where(vmask m, vf a) noexcept { return {_mm512_mask_xor_ps(a.v, m.m, a.v, _mm512_set1_ps(-0.0f))}; }
/// Four consecutive floats at each of the 16 lane pointers (+ offset) as 4 vectors of lanes:
/// 128-bit block b of register j holds lane j + 4b, then a 4x4 transpose inside each block.
[[nodiscard]] inline __m512 four_blocks(const float* a, const float* b, const float* c, const float* d) noexcept {
  return _mm512_insertf32x4(_mm512_insertf32x4(_mm512_insertf32x4(_mm512_castps128_ps512(_mm_loadu_ps(a)), _mm_loadu_ps(b), 1),
                                               _mm_loadu_ps(c), 2),
                            _mm_loadu_ps(d), 3);
}
inline void load_soa4(const float* const* p, std::size_t offset, vf* out) noexcept {
  const __m512 r0 = four_blocks(p[0] + offset, p[4] + offset, p[8] + offset, p[12] + offset);
  const __m512 r1 = four_blocks(p[1] + offset, p[5] + offset, p[9] + offset, p[13] + offset);
  const __m512 r2 = four_blocks(p[2] + offset, p[6] + offset, p[10] + offset, p[14] + offset);
  const __m512 r3 = four_blocks(p[3] + offset, p[7] + offset, p[11] + offset, p[15] + offset);
  const __m512 t0 = _mm512_unpacklo_ps(r0, r1), t1 = _mm512_unpackhi_ps(r0, r1);
  const __m512 t2 = _mm512_unpacklo_ps(r2, r3), t3 = _mm512_unpackhi_ps(r2, r3);
  out[0].v = _mm512_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  out[1].v = _mm512_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  out[2].v = _mm512_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  out[3].v = _mm512_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
inline void to_rows(vf a, vf b, vf c, vf d, __m128* rows) noexcept {
  const __m512 t0 = _mm512_unpacklo_ps(a.v, b.v), t1 = _mm512_unpackhi_ps(a.v, b.v);
  const __m512 t2 = _mm512_unpacklo_ps(c.v, d.v), t3 = _mm512_unpackhi_ps(c.v, d.v);
  const __m512 r[4] = {_mm512_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), _mm512_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
                       _mm512_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), _mm512_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))};
  for (int j = 0; j < 4; ++j) {
    rows[j] = _mm512_castps512_ps128(r[j]);
    rows[j + 4] = _mm512_extractf32x4_ps(r[j], 1);
    rows[j + 8] = _mm512_extractf32x4_ps(r[j], 2);
    rows[j + 12] = _mm512_extractf32x4_ps(r[j], 3);
  }
}
/// 16 packed xyz triples (192 bytes from p) as x, y, z vectors of lanes, and back: block b of
/// a, b, c holds the 48 bytes of vertices 4b..4b+3, shuffled as in the 4-lane version.
[[nodiscard]] inline __m512 load_blocks(const float* p) noexcept { return four_blocks(p, p + 12, p + 24, p + 36); }
inline void store_blocks(float* p, __m512 x) noexcept {
  _mm_storeu_ps(p, _mm512_castps512_ps128(x));
  _mm_storeu_ps(p + 12, _mm512_extractf32x4_ps(x, 1));
  _mm_storeu_ps(p + 24, _mm512_extractf32x4_ps(x, 2));
  _mm_storeu_ps(p + 36, _mm512_extractf32x4_ps(x, 3));
}
inline void load_packed3(const float* p, vf& x, vf& y, vf& z) noexcept {
  const __m512 a = load_blocks(p), b = load_blocks(p + 4), c = load_blocks(p + 8);
  x.v = _mm512_shuffle_ps(_mm512_shuffle_ps(a, a, _MM_SHUFFLE(3, 3, 0, 0)), _mm512_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0));
  y.v = _mm512_shuffle_ps(_mm512_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)), _mm512_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0));
  z.v = _mm512_shuffle_ps(_mm512_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), _mm512_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0));
}
inline void store_packed3(float* p, vf x, vf y, vf z) noexcept {
  store_blocks(p, _mm512_shuffle_ps(_mm512_shuffle_ps(x.v, y.v, _MM_SHUFFLE(0, 0, 0, 0)), _mm512_shuffle_ps(z.v, x.v, _MM_SHUFFLE(1, 1, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0)));
  store_blocks(p + 4, _mm512_shuffle_ps(_mm512_shuffle_ps(y.v, z.v, _MM_SHUFFLE(1, 1, 1, 1)), _mm512_shuffle_ps(x.v, y.v, _MM_SHUFFLE(2, 2, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0)));
  store_blocks(p + 8, _mm512_shuffle_ps(_mm512_shuffle_ps(z.v, x.v, _MM_SHUFFLE(3, 3, 2, 2)), _mm512_shuffle_ps(y.v, z.v, _MM_SHUFFLE(3, 3, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0)));
}
#elif defined(__AVX2__)
constexpr std::size_t lanes = 8;
struct vf {
  __m256 v;
};
[[nodiscard]] inline vf splat(float x) noexcept { return {_mm256_set1_ps(x)}; }
[[nodiscard]] inline vf load(const float* p) noexcept { return {_mm256_load_ps(p)}; }
[[nodiscard]] inline vf operator+(vf a, vf b) noexcept { return {_mm256_add_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator-(vf a, vf b) noexcept { return {_mm256_sub_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator*(vf a, vf b) noexcept { return {_mm256_mul_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator/(vf a, vf b) noexcept { return {_mm256_div_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator&(vf a, vf b) noexcept { return {_mm256_and_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator^(vf a, vf b) noexcept { return {_mm256_xor_ps(a.v, b.v)}; }
[[nodiscard]] inline vf sqrt(vf a) noexcept { return {_mm256_sqrt_ps(a.v)}; }
[[nodiscard]] inline vf less(vf a, vf b) noexcept { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
[[nodiscard]] inline vf less_equal(vf a, vf b) noexcept { return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)}; }
[[nodiscard]] inline unsigned mask_bits(vf m) noexcept { return static_cast<unsigned>(_mm256_movemask_ps(m.v)); }
inline void store(float* p, vf a) noexcept { _mm256_store_ps(p, a.v); }
inline void store_integers(std::int32_t* p, vf a) noexcept { _mm256_store_si256(reinterpret_cast<__m256i*>(p), _mm256_cvttps_epi32(a.v)); }
[[nodiscard]] inline vf maximum(vf a, vf b) noexcept { return {_mm256_max_ps(a.v, b.v)}; }
/// mask ? a : b, lane by lane
[[nodiscard]] inline vf select(vf mask, vf a, vf b) noexcept { return {_mm256_blendv_ps(b.v, a.v, mask.v)}; }
/// a·b + c
[[nodiscard]] inline vf fma(vf a, vf b, vf c) noexcept {
#if defined(__FMA__)
  return {_mm256_fmadd_ps(a.v, b.v, c.v)};
#else
  return a * b + c;
#endif
}
/// Four consecutive floats at each of the 8 lane pointers (+ offset) as 4 vectors of lanes.
inline void load_soa4(const float* const* p, std::size_t offset, vf* out) noexcept {
  const __m256 r0 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p[0] + offset)), _mm_loadu_ps(p[4] + offset), 1);
  const __m256 r1 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p[1] + offset)), _mm_loadu_ps(p[5] + offset), 1);
  const __m256 r2 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p[2] + offset)), _mm_loadu_ps(p[6] + offset), 1);
  const __m256 r3 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p[3] + offset)), _mm_loadu_ps(p[7] + offset), 1);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  out[0].v = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  out[1].v = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  out[2].v = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  out[3].v = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
/// The inverse of load_soa4: lane l's four values (a[l], b[l], c[l], d[l]) as one __m128.
inline void to_rows(vf a, vf b, vf c, vf d, __m128* rows) noexcept {
  const __m256 t0 = _mm256_unpacklo_ps(a.v, b.v), t1 = _mm256_unpackhi_ps(a.v, b.v);
  const __m256 t2 = _mm256_unpacklo_ps(c.v, d.v), t3 = _mm256_unpackhi_ps(c.v, d.v);
  const __m256 r0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 r1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 r2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 r3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  rows[0] = _mm256_castps256_ps128(r0);
  rows[4] = _mm256_extractf128_ps(r0, 1);
  rows[1] = _mm256_castps256_ps128(r1);
  rows[5] = _mm256_extractf128_ps(r1, 1);
  rows[2] = _mm256_castps256_ps128(r2);
  rows[6] = _mm256_extractf128_ps(r2, 1);
  rows[3] = _mm256_castps256_ps128(r3);
  rows[7] = _mm256_extractf128_ps(r3, 1);
}
/// 8 packed xyz triples (96 bytes from p) as x, y, z vectors of lanes, and back.
inline void load_packed3(const float* p, vf& x, vf& y, vf& z) noexcept {
  const __m256 a = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p)), _mm_loadu_ps(p + 12), 1);
  const __m256 b = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 4)), _mm_loadu_ps(p + 16), 1);
  const __m256 c = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 8)), _mm_loadu_ps(p + 20), 1);
  // per 128-bit half: a = [x0 y0 z0 x1], b = [y1 z1 x2 y2], c = [z2 x3 y3 z3]
  x.v = _mm256_shuffle_ps(_mm256_shuffle_ps(a, a, _MM_SHUFFLE(3, 3, 0, 0)), _mm256_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0));
  y.v = _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)), _mm256_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0));
  z.v = _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), _mm256_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0));
}
inline void store_packed3(float* p, vf x, vf y, vf z) noexcept {
  const __m256 a = _mm256_shuffle_ps(_mm256_shuffle_ps(x.v, y.v, _MM_SHUFFLE(0, 0, 0, 0)), _mm256_shuffle_ps(z.v, x.v, _MM_SHUFFLE(1, 1, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0));
  const __m256 b = _mm256_shuffle_ps(_mm256_shuffle_ps(y.v, z.v, _MM_SHUFFLE(1, 1, 1, 1)), _mm256_shuffle_ps(x.v, y.v, _MM_SHUFFLE(2, 2, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0));
  const __m256 c = _mm256_shuffle_ps(_mm256_shuffle_ps(z.v, x.v, _MM_SHUFFLE(3, 3, 2, 2)), _mm256_shuffle_ps(y.v, z.v, _MM_SHUFFLE(3, 3, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0));
  _mm_storeu_ps(p, _mm256_castps256_ps128(a));
  _mm_storeu_ps(p + 4, _mm256_castps256_ps128(b));
  _mm_storeu_ps(p + 8, _mm256_castps256_ps128(c));
  _mm_storeu_ps(p + 12, _mm256_extractf128_ps(a, 1));
  _mm_storeu_ps(p + 16, _mm256_extractf128_ps(b, 1));
  _mm_storeu_ps(p + 20, _mm256_extractf128_ps(c, 1));
}
#else
constexpr std::size_t lanes = 4;
struct vf {
  __m128 v;
};
[[nodiscard]] inline vf splat(float x) noexcept { return {_mm_set1_ps(x)}; }
[[nodiscard]] inline vf load(const float* p) noexcept { return {_mm_load_ps(p)}; }
[[nodiscard]] inline vf operator+(vf a, vf b) noexcept { return {_mm_add_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator-(vf a, vf b) noexcept { return {_mm_sub_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator*(vf a, vf b) noexcept { return {_mm_mul_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator/(vf a, vf b) noexcept { return {_mm_div_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator&(vf a, vf b) noexcept { return {_mm_and_ps(a.v, b.v)}; }
[[nodiscard]] inline vf operator^(vf a, vf b) noexcept { return {_mm_xor_ps(a.v, b.v)}; }
[[nodiscard]] inline vf sqrt(vf a) noexcept { return {_mm_sqrt_ps(a.v)}; }
[[nodiscard]] inline vf less(vf a, vf b) noexcept { return {_mm_cmplt_ps(a.v, b.v)}; }
[[nodiscard]] inline vf less_equal(vf a, vf b) noexcept { return {_mm_cmple_ps(a.v, b.v)}; }
[[nodiscard]] inline unsigned mask_bits(vf m) noexcept { return static_cast<unsigned>(_mm_movemask_ps(m.v)); }
inline void store(float* p, vf a) noexcept { _mm_store_ps(p, a.v); }
inline void store_integers(std::int32_t* p, vf a) noexcept { _mm_store_si128(reinterpret_cast<__m128i*>(p), _mm_cvttps_epi32(a.v)); }
[[nodiscard]] inline vf maximum(vf a, vf b) noexcept { return {_mm_max_ps(a.v, b.v)}; }
[[nodiscard]] inline vf select(vf mask, vf a, vf b) noexcept { return {_mm_or_ps(_mm_and_ps(mask.v, a.v), _mm_andnot_ps(mask.v, b.v))}; }
[[nodiscard]] inline vf fma(vf a, vf b, vf c) noexcept {
#if defined(__FMA__)
  return {_mm_fmadd_ps(a.v, b.v, c.v)};
#else
  return a * b + c;
#endif
}
inline void load_soa4(const float* const* p, std::size_t offset, vf* out) noexcept {
  __m128 r0 = _mm_loadu_ps(p[0] + offset), r1 = _mm_loadu_ps(p[1] + offset);
  __m128 r2 = _mm_loadu_ps(p[2] + offset), r3 = _mm_loadu_ps(p[3] + offset);
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  out[0].v = r0;
  out[1].v = r1;
  out[2].v = r2;
  out[3].v = r3;
}
inline void to_rows(vf a, vf b, vf c, vf d, __m128* rows) noexcept {
  __m128 r0 = a.v, r1 = b.v, r2 = c.v, r3 = d.v;
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  rows[0] = r0;
  rows[1] = r1;
  rows[2] = r2;
  rows[3] = r3;
}
/// 4 packed xyz triples (48 bytes from p) as x, y, z vectors of lanes, and back.
inline void load_packed3(const float* p, vf& x, vf& y, vf& z) noexcept {
  const __m128 a = _mm_loadu_ps(p), b = _mm_loadu_ps(p + 4), c = _mm_loadu_ps(p + 8);
  x.v = _mm_shuffle_ps(_mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 3, 0, 0)), _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0));
  y.v = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)), _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0));
  z.v = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0));
}
inline void store_packed3(float* p, vf x, vf y, vf z) noexcept {
  _mm_storeu_ps(p, _mm_shuffle_ps(_mm_shuffle_ps(x.v, y.v, _MM_SHUFFLE(0, 0, 0, 0)), _mm_shuffle_ps(z.v, x.v, _MM_SHUFFLE(1, 1, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0)));
  _mm_storeu_ps(p + 4, _mm_shuffle_ps(_mm_shuffle_ps(y.v, z.v, _MM_SHUFFLE(1, 1, 1, 1)), _mm_shuffle_ps(x.v, y.v, _MM_SHUFFLE(2, 2, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0)));
  _mm_storeu_ps(p + 8, _mm_shuffle_ps(_mm_shuffle_ps(z.v, x.v, _MM_SHUFFLE(3, 3, 2, 2)), _mm_shuffle_ps(y.v, z.v, _MM_SHUFFLE(3, 3, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0)));
}
#endif

[[nodiscard]] inline vf operator-(vf a) noexcept { return splat(-0.0f) ^ a; }
#if !(defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__))
using vmask = vf;  // a lane mask: all bits set where true
[[nodiscard]] inline vf negate_where(vmask m, vf a) noexcept { return a ^ (m & splat(-0.0f)); }
#endif
/// Exactly the 12 bytes of x, y, z (never the fourth float: interleaved neighbours survive).
inline void store3(float* p, __m128 v) noexcept {
#if defined(__AVX512VL__)
  _mm_mask_storeu_ps(p, 0x7, v);
#elif defined(__AVX__)
  _mm_maskstore_ps(p, _mm_setr_epi32(-1, -1, -1, 0), v);
#else
  _mm_storel_pi(reinterpret_cast<__m64*>(p), v);
  _mm_store_ss(p + 2, _mm_movehl_ps(v, v));
#endif
}

struct vec3v {
  vf x, y, z;
};
[[nodiscard]] inline vec3v cross(const vec3v& a, const vec3v& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// rotate(c0, v) = v + 2 u′×(u′×v + w′ v) for c0 = (w′, u′) = (w, u)/n, written with the
/// unnormalized (w, u) and k2 = 2/n² (quaternion.hpp, Goldman §1.4.1).
[[nodiscard]] inline vec3v rotate(vf w, const vec3v& u, vf k2, const vec3v& v) noexcept {
  const vec3v c = cross(u, v);
  const vec3v a{fma(w, v.x, c.x), fma(w, v.y, c.y), fma(w, v.z, c.z)};
  const vec3v r = cross(u, a);
  return {fma(k2, r.x, v.x), fma(k2, r.y, v.y), fma(k2, r.z, v.z)};
}

/// Lane l of a group of n consecutive vertices from `first` is vertex first + min(l, n − 1):
/// the pointers to one attribute of the lanes.
template <class E>
DUALQ_SKINNING_INLINE void lane_pointers(const strided_span<E>& s, std::size_t first, std::size_t n, const float** p) noexcept {
  const unsigned char* base = reinterpret_cast<const unsigned char*>(s.at(first));
  for (std::size_t l = 0; l < lanes; ++l) p[l] = reinterpret_cast<const float*>(base + (l < n ? l : n - 1) * s.stride_bytes);
}
/// The lane pointers of a 3-float attribute for 16-byte loads: directly when the group does not
/// hold the job's last vertex (the 4 bytes read past a vertex's attribute then belong to the
/// job's next vertex, never to another job's, so concurrent ranges do not race), else through
/// copies in `scratch`.
template <class E>
DUALQ_SKINNING_INLINE void readable_pointers(const strided_span<E>& s, std::size_t first, std::size_t n, std::size_t count,
                                             float (*scratch)[4], const float** p) noexcept {
  lane_pointers(s, first, n, p);
  const std::size_t last = first + n - 1;
  if (last + 1 < count && last * s.stride_bytes + 16 <= s.size_bytes) return;
  for (std::size_t l = 0; l < lanes; ++l) {
    std::memcpy(scratch[l], p[l], 3 * sizeof(float));
    scratch[l][3] = 0.0f;
    p[l] = scratch[l];
  }
}

/// One group of up to `lanes` consecutive vertices of a float job (DQS or LBS): weights as
/// vectors of lanes, the dominant slot, and the byte offsets of the palette entries. Lanes past
/// `n` repeat the last vertex (never written).
template <class Job, class P>
struct group {
  using index_type = std::remove_cv_t<std::remove_pointer_t<decltype(Job{}.joint_indices.data)>>;
  using weight_type = std::remove_cv_t<std::remove_pointer_t<decltype(Job{}.joint_weights.data)>>;
  std::size_t first, n;
  alignas(64) float weight[8][lanes];
  alignas(64) float weight_sum[lanes];
  alignas(64) std::int32_t dominant[lanes];    // the dominant slot (largest weight, first on ties)
  alignas(16) std::uint32_t offset[lanes][8];  // bytes from the palette start, slot by slot
  unsigned bad = 0;                            // lanes with a nonzero weight on an outside joint

  /// Byte offsets j · sizeof(P) of 4 joint indices (32-bit lanes).
  [[nodiscard]] static __m128i scaled(__m128i j) noexcept {
    static_assert(sizeof(P) == 32 || sizeof(P) == 48, "float palette entries are 8 or 12 floats");
    if (sizeof(P) == 32) return _mm_slli_epi32(j, 5);
    return _mm_add_epi32(_mm_slli_epi32(j, 5), _mm_slli_epi32(j, 4));
  }

  group(const Job& job, std::size_t first_vertex, std::size_t count) noexcept : first(first_vertex), n(count) {
    const std::size_t k = job.influence_count;
    const unsigned char* joints = reinterpret_cast<const unsigned char*>(job.joint_indices.at(first));
    const auto joint = [&](std::size_t l) {
      return reinterpret_cast<const index_type*>(joints + (l < n ? l : n - 1) * job.joint_indices.stride_bytes);
    };
    // Weights as vectors of lanes.
    if (std::is_same<weight_type, float>::value && (k == 4 || k == 8)) {
      const float* w[lanes];
      lane_pointers(job.joint_weights, first, n, w);
      vf x[4];
      for (std::size_t base = 0; base < k; base += 4) {
        load_soa4(w, base, x);
        for (std::size_t i = 0; i < 4; ++i) store(weight[base + i], x[i]);
      }
    } else {
      const unsigned char* weights = reinterpret_cast<const unsigned char*>(job.joint_weights.at(first));
      for (std::size_t l = 0; l < lanes; ++l) {
        const weight_type* w = reinterpret_cast<const weight_type*>(weights + (l < n ? l : n - 1) * job.joint_weights.stride_bytes);
        for (std::size_t i = 0; i < k; ++i) weight[i][l] = weight_value<float>(w[i]);
      }
    }
    vf sum = splat(0.0f), best = splat(0.0f), d = splat(0.0f);
    for (std::size_t i = 0; i < k; ++i) {
      const vf w = load(weight[i]);
      sum = sum + w;
      d = select(less(best, w), splat(static_cast<float>(i)), d);
      best = maximum(best, w);
    }
    store(weight_sum, sum);
    store_integers(dominant, d);
    // Palette offsets: 4 indices of two lanes per 128-bit register when k = 4.
    bool outside = false;
    if (k == 4) {
      const __m128i zero = _mm_setzero_si128(), top = _mm_set1_epi16(static_cast<short>(job.palette_size - 1));
      __m128i over = zero;
      for (std::size_t l = 0; l < lanes; l += 2) {
        __m128i x;
        if (sizeof(index_type) == 2) {
          x = _mm_unpacklo_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(joint(l))),
                                 _mm_loadl_epi64(reinterpret_cast<const __m128i*>(joint(l + 1))));
        } else {
          std::int32_t a, b;
          std::memcpy(&a, joint(l), 4);
          std::memcpy(&b, joint(l + 1), 4);
          x = _mm_unpacklo_epi8(_mm_unpacklo_epi32(_mm_cvtsi32_si128(a), _mm_cvtsi32_si128(b)), zero);
        }
        over = _mm_or_si128(over, _mm_subs_epu16(x, top));  // nonzero where an index > palette_size − 1
        _mm_store_si128(reinterpret_cast<__m128i*>(offset[l]), scaled(_mm_unpacklo_epi16(x, zero)));
        _mm_store_si128(reinterpret_cast<__m128i*>(offset[l + 1]), scaled(_mm_unpackhi_epi16(x, zero)));
      }
      outside = _mm_movemask_epi8(_mm_cmpeq_epi16(over, zero)) != 0xFFFF;
    }
    if (k != 4 || outside) {
      for (std::size_t l = 0; l < lanes; ++l) {
        const index_type* j = joint(l);
        for (std::size_t i = 0; i < k; ++i) {
          const std::size_t x = j[i];
          const bool in_range = x < job.palette_size;
          offset[l][i] = static_cast<std::uint32_t>((in_range ? x : 0) * sizeof(P));
          if (!in_range && weight[i][l] != 0.0f) bad |= 1U << l;
        }
      }
    }
  }
  /// The palette entry of slot i in lane l (joint 0 for an outside joint).
  [[nodiscard]] const float* entry(const P* palette, std::size_t l, std::size_t i) const noexcept {
    return reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(palette) + offset[l][i]);
  }
  /// Usable weight sums: 1/max ≤ Σw ≤ max (weight_sum_error).
  [[nodiscard]] unsigned usable_sums(vf sum) const noexcept {
    constexpr float largest = std::numeric_limits<float>::max();
    return mask_bits(less_equal(splat(1.0f / largest), sum)) & mask_bits(less_equal(sum, splat(largest)));
  }
};

/// A 3-float attribute of a group as x, y, z vectors of lanes: one block of packed triples
/// (stride 12, full group), else 16-byte loads per lane (readable_pointers).
template <class E>
[[nodiscard]] DUALQ_SKINNING_INLINE vec3v load_attribute(const strided_span<E>& s, std::size_t first, std::size_t n, std::size_t count) noexcept {
  vf in[4];
  if (s.stride_bytes == 3 * sizeof(float) && n == lanes) {
    load_packed3(s.at(first), in[0], in[1], in[2]);
  } else {
    alignas(16) float scratch[lanes][4];
    const float* p[lanes];
    readable_pointers(s, first, n, count, scratch, p);
    load_soa4(p, 0, in);
  }
  return {in[0], in[1], in[2]};
}
/// Stores x, y, z of the lanes in `write` (exactly 12 bytes per vertex).
DUALQ_SKINNING_INLINE void store_attribute(const strided_span<float>& s, std::size_t first, unsigned write, const vec3v& v) noexcept {
  constexpr unsigned all = (1U << lanes) - 1U;
  if (s.stride_bytes == 3 * sizeof(float) && write == all) {
    store_packed3(s.at(first), v.x, v.y, v.z);
    return;
  }
  __m128 rows[lanes];
  to_rows(v.x, v.y, v.z, v.z, rows);
  unsigned char* base = reinterpret_cast<unsigned char*>(s.at(first));
  for (std::size_t l = 0; l < lanes; ++l)
    if ((write & (1U << l)) != 0U) store3(reinterpret_cast<float*>(base + l * s.stride_bytes), rows[l]);
}

/// Moves the attributes of a group by per-lane maps and stores the lanes in `write`.
template <class Job, class G, class MovePoint, class MoveVector>
DUALQ_SKINNING_INLINE void store_group(const Job& job, const G& g, unsigned write, MovePoint move_point,
                                       MoveVector move_vector) noexcept {
  const bool normals = job.in_normals.data != nullptr, tangents = job.in_tangents.data != nullptr;
  const vec3v position = load_attribute(job.in_positions, g.first, g.n, job.vertex_count);
  vec3v normal = position, tangent = position;
  vf handedness = position.x;
  if (normals) normal = load_attribute(job.in_normals, g.first, g.n, job.vertex_count);
  if (tangents) {
    const float* p[lanes];
    vf in[4];
    lane_pointers(job.in_tangents, g.first, g.n, p);
    load_soa4(p, 0, in);
    tangent = {in[0], in[1], in[2]};
    handedness = in[3];
  }
  // Every input is loaded before the first store: in-place skinning is safe.
  store_attribute(job.out_positions, g.first, write, move_point(position));
  if (normals) store_attribute(job.out_normals, g.first, write, move_vector(normal));
  if (tangents) {
    const vec3v t = move_vector(tangent);
    __m128 rows[lanes];
    to_rows(t.x, t.y, t.z, handedness, rows);
    unsigned char* base = reinterpret_cast<unsigned char*>(job.out_tangents.at(g.first));
    for (std::size_t l = 0; l < lanes; ++l)
      if ((write & (1U << l)) != 0U) _mm_storeu_ps(reinterpret_cast<float*>(base + l * job.out_tangents.stride_bytes), rows[l]);
  }
}

/// DQS of vertices [first, last) of a float job with a rigid palette, `lanes` at a time: per
/// group the palette entries of each influence slot are transposed to structure of arrays
/// (8 vectors of lanes), sign-aligned to the dominant influence's real part, accumulated, then
/// normalized and applied lane-wise (the contract's formulas, lane by lane).
template <class Job>
std::size_t skin_dqs(const Job& job, std::size_t first, std::size_t last) noexcept {
  static_assert(sizeof(dual_quaternion<float>) == 8 * sizeof(float), "dual_quaternion<float> is 8 packed floats");
  const std::size_t k = job.influence_count;
  std::size_t bad_count = 0;
  for (std::size_t v = first; v < last; v += lanes) {
    const std::size_t n = last - v < lanes ? last - v : lanes;
    const group<Job, dual_quaternion<float>> g(job, v, n);
    // The real part of each lane's dominant influence.
    const float* pivot[lanes];
    for (std::size_t l = 0; l < lanes; ++l) pivot[l] = g.entry(job.palette, l, static_cast<std::size_t>(g.dominant[l]));
    vf pr[4];
    load_soa4(pivot, 0, pr);
    vf b[8];
    for (vf& x : b) x = splat(0.0f);
    const vf zero = splat(0.0f);
    const vf sum = load(g.weight_sum), inverse_sum = splat(1.0f) / sum;
    for (std::size_t i = 0; i < k; ++i) {
      const float* q[lanes];
      for (std::size_t l = 0; l < lanes; ++l) q[l] = g.entry(job.palette, l, i);
      vf c[8];
      load_soa4(q, 0, c);
      load_soa4(q, 4, c + 4);
      const vf dot = fma(c[3], pr[3], fma(c[2], pr[2], fma(c[1], pr[1], c[0] * pr[0])));
      const vf w = negate_where(less(dot, zero), load(g.weight[i]) * inverse_sum);
      for (int m = 0; m < 8; ++m) b[m] = fma(w, c[m], b[m]);
    }
    const vf n2 = fma(b[3], b[3], fma(b[2], b[2], fma(b[1], b[1], b[0] * b[0])));
    const unsigned usable = g.usable_sums(sum) & mask_bits(less(splat(epsilon<float> * epsilon<float>), n2)) &
                            mask_bits(less_equal(n2, splat(std::numeric_limits<float>::max())));
    const unsigned valid = (1U << n) - 1U;
    const unsigned bad = (g.bad | ~usable) & valid;
    // With c = b/n: rotate(c0, x) = x + (2/n²) u×(u×x + w x) and translation_part(c) =
    // (2/n²)(w t − s u + u×t) for b = (w, u; s, t): one division, no square root.
    const vf k2 = splat(2.0f) / n2;
    const vf w = b[0], s = b[4];
    const vec3v u{b[1], b[2], b[3]}, t{b[5], b[6], b[7]};
    const vec3v ut = cross(u, t);
    const vec3v translation{k2 * (fma(w, t.x, ut.x) - s * u.x), k2 * (fma(w, t.y, ut.y) - s * u.y),
                            k2 * (fma(w, t.z, ut.z) - s * u.z)};
    store_group(
        job, g, valid & ~bad,
        [&](const vec3v& p) {
          const vec3v r = rotate(w, u, k2, p);
          return vec3v{r.x + translation.x, r.y + translation.y, r.z + translation.z};
        },
        [&](const vec3v& x) { return rotate(w, u, k2, x); });
    for (std::size_t l = 0; l < n; ++l)
      if ((bad & (1U << l)) != 0U) {
        copy_vertex(job, v + l);
        ++bad_count;
      }
  }
  return bad_count;
}

/// LBS of vertices [first, last) of a float job: per vertex Σ (wᵢ/Σw) Mᵢ in the 12-float row
/// layout (array of structures: rows 0-1 in one 256-bit register with AVX), then the blended
/// matrices of a group transposed to structure of arrays for M p, M n and M t.
template <class Job>
std::size_t skin_lbs(const Job& job, std::size_t first, std::size_t last) noexcept {
  static_assert(sizeof(skinning_matrix<float>) == 12 * sizeof(float), "skinning_matrix<float> is 12 packed floats");
  const std::size_t k = job.influence_count;
  std::size_t bad_count = 0;
  alignas(32) float blended[lanes][12];
  for (std::size_t v = first; v < last; v += lanes) {
    const std::size_t n = last - v < lanes ? last - v : lanes;
    group<Job, skinning_matrix<float>> g(job, v, n);
    const vf sum = load(g.weight_sum), inverse_sum = splat(1.0f) / sum;
    for (std::size_t i = 0; i < k; ++i) store(g.weight[i], load(g.weight[i]) * inverse_sum);
    for (std::size_t l = 0; l < lanes; ++l) {
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
      // All 12 floats in one 512-bit register (masked loads and store).
      __m512 r = _mm512_setzero_ps();
      for (std::size_t i = 0; i < k; ++i)
        r = _mm512_fmadd_ps(_mm512_set1_ps(g.weight[i][l]), _mm512_maskz_loadu_ps(0x0FFF, g.entry(job.palette, l, i)), r);
      _mm512_mask_storeu_ps(blended[l], 0x0FFF, r);
#elif defined(__AVX__)
      // Rows 0 and 1 in one 256-bit register, row 2 in a 128-bit one.
      __m256 r01 = _mm256_setzero_ps();
      __m128 r2 = _mm_setzero_ps();
      for (std::size_t i = 0; i < k; ++i) {
        const float* m = g.entry(job.palette, l, i);
        const float w = g.weight[i][l];
#if defined(__FMA__)
        r01 = _mm256_fmadd_ps(_mm256_set1_ps(w), _mm256_loadu_ps(m), r01);
        r2 = _mm_fmadd_ps(_mm_set1_ps(w), _mm_loadu_ps(m + 8), r2);
#else
        r01 = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(w), _mm256_loadu_ps(m)), r01);
        r2 = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(w), _mm_loadu_ps(m + 8)), r2);
#endif
      }
      _mm256_storeu_ps(blended[l], r01);
      _mm_store_ps(blended[l] + 8, r2);
#else
      __m128 r0 = _mm_setzero_ps(), r1 = _mm_setzero_ps(), r2 = _mm_setzero_ps();
      for (std::size_t i = 0; i < k; ++i) {
        const float* m = g.entry(job.palette, l, i);
        const __m128 w = _mm_set1_ps(g.weight[i][l]);
        r0 = _mm_add_ps(_mm_mul_ps(w, _mm_loadu_ps(m)), r0);
        r1 = _mm_add_ps(_mm_mul_ps(w, _mm_loadu_ps(m + 4)), r1);
        r2 = _mm_add_ps(_mm_mul_ps(w, _mm_loadu_ps(m + 8)), r2);
      }
      _mm_store_ps(blended[l], r0);
      _mm_store_ps(blended[l] + 4, r1);
      _mm_store_ps(blended[l] + 8, r2);
#endif
    }
    const float* rows[lanes];
    for (std::size_t l = 0; l < lanes; ++l) rows[l] = blended[l];
    vf m[12];
    load_soa4(rows, 0, m);
    load_soa4(rows, 4, m + 4);
    load_soa4(rows, 8, m + 8);
    const unsigned valid = (1U << n) - 1U;
    const unsigned bad = (g.bad | ~g.usable_sums(sum)) & valid;
    const auto linear = [&](const vec3v& x) {
      return vec3v{fma(m[2], x.z, fma(m[1], x.y, m[0] * x.x)), fma(m[6], x.z, fma(m[5], x.y, m[4] * x.x)),
                   fma(m[10], x.z, fma(m[9], x.y, m[8] * x.x))};
    };
    store_group(
        job, g, valid & ~bad,
        [&](const vec3v& p) {
          return vec3v{fma(m[2], p.z, fma(m[1], p.y, fma(m[0], p.x, m[3]))), fma(m[6], p.z, fma(m[5], p.y, fma(m[4], p.x, m[7]))),
                       fma(m[10], p.z, fma(m[9], p.y, fma(m[8], p.x, m[11])))};
        },
        linear);
    for (std::size_t l = 0; l < n; ++l)
      if ((bad & (1U << l)) != 0U) {
        copy_vertex(job, v + l);
        ++bad_count;
      }
  }
  return bad_count;
}

}  // namespace simd
#endif  // DUALQ_SKINNING_SIMD

template <class Job>
std::size_t skin_dispatch(const Job& job) noexcept {
#if defined(DUALQ_SKINNING_SIMD)
  using P = std::remove_cv_t<std::remove_pointer_t<decltype(job.palette)>>;
  if constexpr (std::is_same<typename Job::scalar, float>::value) {
    if constexpr (std::is_same<P, dual_quaternion<float>>::value) {
      if (job.palette_scale == nullptr) return simd::skin_dqs(job, 0, job.vertex_count);
    } else {
      return simd::skin_lbs(job, 0, job.vertex_count);
    }
  }
#endif
  return skin_scalar(job, 0, job.vertex_count);
}
}  // namespace detail

}  // namespace dualq

#undef DUALQ_SKINNING_INLINE
