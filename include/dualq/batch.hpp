// dualq/batch.hpp — structure-of-arrays batches of dual quaternions for the hot loops.
//
// A `batch<T, N>` holds N dual quaternions component by component: all N real-part scalars
// in one array, all N real-part x in the next, and so on (8 arrays of N). Every operation
// does to each lane exactly what the scalar function does to one dual quaternion, with no
// branches and no lane crossing, so each arithmetic operation becomes one vector instruction
// for a whole register of lanes. With GCC and Clang the lanes are processed in chunks of one
// native register (generic vector types, width chosen at compile time from the target
// macros: 64 bytes with AVX-512F, 32 with AVX, 16 with SSE2/NEON); everywhere else, or with
// -DDUALQ_BATCH_PORTABLE, the same kernels run as a plain loop over the lanes. The only
// intrinsics are the square roots of normalize(batch) on x86 (see detail::sqrt_vector).
//
//   batch<T, N>          N dual quaternions, SoA; N = batch_lanes<T> (16 floats / 8 doubles)
//   p * q                lane-wise product (Goldman §1.1), applies q first, then p
//   normalize(q)         lane-wise renormalization restoring |q0| = 1 and q0·q1 = 0 (1.5.2)
//   vec3_batch<T, N>     N 3-vectors / points, SoA
//   transform_points(q, p)   lane i of q moves point i of p: R p + t (Goldman §1.4.1)
//   affine_motion<T>     x ↦ R x + t as a 3x4 matrix, built once from q̂ (motion.hpp, included)
//   transform_points(q, in, out, count)   one motion applied to many points
//   sclerp(a, b, t), pow(q, t)   lane-wise ScLERP and powers (Goldman §1.6.2, 1.6.3) on dualq's
//                        own sin/cos and atan2 kernels (elementary.hpp), one t per lane or
//                        one for all
//
// Results equal the scalar functions of dual_quaternion.hpp up to rounding (the same
// formulas, possibly contracted to fused multiply-adds); tests/test_batch.cpp states the
// tolerances.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>

#include "dual_quaternion.hpp"
#include "elementary.hpp"
#include "interpolation.hpp"
#include "motion.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

// Width of the vector path, chosen at compile time (see detail::simd_chunk below).
#if (defined(__GNUC__) || defined(__clang__)) && !defined(DUALQ_BATCH_PORTABLE)
#if defined(__AVX512F__)
#define DUALQ_BATCH_VECTOR_BYTES 64
#elif defined(__AVX__)
#define DUALQ_BATCH_VECTOR_BYTES 32
#elif defined(__SSE2__) || defined(__ARM_NEON)
#define DUALQ_BATCH_VECTOR_BYTES 16
#endif
#if defined(DUALQ_BATCH_VECTOR_BYTES) && (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)
#include <immintrin.h>  // only for the vector square roots, see sqrt_vector
#endif
#endif

namespace dualq {

/// Lanes per batch: one 512-bit vector of T per component (16 floats, 8 doubles).
template <class T>
constexpr std::size_t batch_lanes = 64 / sizeof(T);

/// N quaternions as four arrays (w, x, y, z), 64-byte aligned.
template <class T, std::size_t N>
struct quaternion_lanes {
  alignas(64) T w[N];
  alignas(64) T x[N];
  alignas(64) T y[N];
  alignas(64) T z[N];
};

/// N 3-vectors (or unit-mass points) as three arrays (x, y, z), 64-byte aligned.
template <class T, std::size_t N = batch_lanes<T>>
struct vec3_batch {
  static_assert(std::is_floating_point<T>::value, "dualq::vec3_batch<T, N> needs a floating-point T");
  alignas(64) T x[N];
  alignas(64) T y[N];
  alignas(64) T z[N];

  static constexpr std::size_t lanes = N;

  /// Lanes 0..N−1 from `in[0..N)`.
  [[nodiscard]] static constexpr vec3_batch load(const vec3<T>* in) noexcept {
    vec3_batch b{};
    for (std::size_t i = 0; i < N; ++i) {
      b.x[i] = in[i].x;
      b.y[i] = in[i].y;
      b.z[i] = in[i].z;
    }
    return b;
  }
  /// Writes lanes 0..N−1 to `out[0..N)`.
  constexpr void store(vec3<T>* out) const noexcept {
    for (std::size_t i = 0; i < N; ++i) out[i] = {x[i], y[i], z[i]};
  }
  /// Lane i as a vec3. Precondition: i < N.
  [[nodiscard]] constexpr vec3<T> lane(std::size_t i) const noexcept { return {x[i], y[i], z[i]}; }
  /// Sets lane i. Precondition: i < N.
  constexpr void set_lane(std::size_t i, const vec3<T>& v) noexcept {
    x[i] = v.x;
    y[i] = v.y;
    z[i] = v.z;
  }
};

/// N dual quaternions q0 + ε q1 in structure-of-arrays form: `real` holds the N real parts
/// q0, `dual` the N dual parts q1, each as four component arrays. Aggregate, trivially
/// copyable, 64-byte aligned (8·N·sizeof(T) bytes: 512 for the default N).
template <class T, std::size_t N = batch_lanes<T>>
struct batch {
  static_assert(std::is_floating_point<T>::value, "dualq::batch<T, N> needs a floating-point T");
  static_assert(N > 0, "dualq::batch<T, N> needs at least one lane");
  quaternion_lanes<T, N> real;
  quaternion_lanes<T, N> dual;

  static constexpr std::size_t lanes = N;

  /// Every lane equal to q.
  [[nodiscard]] static constexpr batch broadcast(const dual_quaternion<T>& q) noexcept {
    batch b{};
    for (std::size_t i = 0; i < N; ++i) b.set_lane(i, q);
    return b;
  }
  /// Every lane the identity motion O.
  [[nodiscard]] static constexpr batch identity() noexcept { return broadcast(dual_quaternion<T>::identity()); }
  /// Lanes 0..N−1 from `in[0..N)` (array of structures → structure of arrays).
  [[nodiscard]] static constexpr batch load(const dual_quaternion<T>* in) noexcept {
    batch b{};
    for (std::size_t i = 0; i < N; ++i) b.set_lane(i, in[i]);
    return b;
  }
  /// Writes lanes 0..N−1 to `out[0..N)`.
  constexpr void store(dual_quaternion<T>* out) const noexcept {
    for (std::size_t i = 0; i < N; ++i) out[i] = lane(i);
  }
  /// Lane i as a dual_quaternion. Precondition: i < N.
  [[nodiscard]] constexpr dual_quaternion<T> lane(std::size_t i) const noexcept {
    return {{real.w[i], real.x[i], real.y[i], real.z[i]}, {dual.w[i], dual.x[i], dual.y[i], dual.z[i]}};
  }
  /// Sets lane i to q. Precondition: i < N.
  constexpr void set_lane(std::size_t i, const dual_quaternion<T>& q) noexcept {
    real.w[i] = q.real.w;
    real.x[i] = q.real.x;
    real.y[i] = q.real.y;
    real.z[i] = q.real.z;
    dual.w[i] = q.dual.w;
    dual.x[i] = q.dual.x;
    dual.y[i] = q.dual.y;
    dual.z[i] = q.dual.z;
  }
};

using batchf = batch<float>;
using batchd = batch<double>;

namespace detail {

// dual_quaternion_values<V> (dual_quaternion.hpp): the eight components of a dual
// quaternion, each of type V = T for one lane or a vector of lanes; the kernels below are
// written once for both.

/// The Hamilton product (Goldman §1.2.1), same expression order as operator*(quaternion, quaternion).
template <class V>
constexpr void hamilton(const V& aw, const V& ax, const V& ay, const V& az, const V& bw, const V& bx,
                        const V& by, const V& bz, V& w, V& x, V& y, V& z) noexcept {
  w = aw * bw - ax * bx - ay * by - az * bz;
  x = aw * bx + ax * bw + ay * bz - az * by;
  y = aw * by - ax * bz + ay * bw + az * bx;
  z = aw * bz + ax * by - ay * bx + az * bw;
}

/// p q = p0 q0 + ε (p0 q1 + p1 q0)  (Goldman §1.1)
template <class V>
[[nodiscard]] constexpr dual_quaternion_values<V> product(const dual_quaternion_values<V>& p,
                                                          const dual_quaternion_values<V>& q) noexcept {
  dual_quaternion_values<V> r{};
  hamilton(p.real_w, p.real_x, p.real_y, p.real_z, q.real_w, q.real_x, q.real_y, q.real_z,
           r.real_w, r.real_x, r.real_y, r.real_z);
  V aw{}, ax{}, ay{}, az{}, bw{}, bx{}, by{}, bz{};
  hamilton(p.real_w, p.real_x, p.real_y, p.real_z, q.dual_w, q.dual_x, q.dual_y, q.dual_z, aw, ax, ay, az);
  hamilton(p.dual_w, p.dual_x, p.dual_y, p.dual_z, q.real_w, q.real_x, q.real_y, q.real_z, bw, bx, by, bz);
  r.dual_w = aw + bw;
  r.dual_x = ax + bx;
  r.dual_y = ay + by;
  r.dual_z = az + bz;
  return r;
}

template <class T, std::size_t N>
[[nodiscard]] constexpr dual_quaternion_values<T> lane_values(const batch<T, N>& b, std::size_t i) noexcept {
  return {b.real.w[i], b.real.x[i], b.real.y[i], b.real.z[i], b.dual.w[i], b.dual.x[i], b.dual.y[i], b.dual.z[i]};
}
template <class T, std::size_t N>
constexpr void set_lane_values(batch<T, N>& b, std::size_t i, const dual_quaternion_values<T>& v) noexcept {
  b.real.w[i] = v.real_w;
  b.real.x[i] = v.real_x;
  b.real.y[i] = v.real_y;
  b.real.z[i] = v.real_z;
  b.dual.w[i] = v.dual_w;
  b.dual.x[i] = v.dual_x;
  b.dual.y[i] = v.dual_y;
  b.dual.z[i] = v.dual_z;
}

// ---- compile-time selection of the vector path -----------------------------------------
// With GCC and Clang a batch is processed in chunks of one native SIMD register: the eight
// components of a chunk are values of a generic vector type (__attribute__((vector_size))),
// one register wide: 64 bytes with AVX-512F, 32 with AVX, 16 with SSE2 or NEON. Every other
// compiler or target, and any N that is not a multiple of the register's lanes, takes the
// portable path: the same kernel in a plain loop over the lanes (which optimizers also
// vectorize). Define DUALQ_BATCH_PORTABLE to force the portable path everywhere.

template <class T, std::size_t N, bool = false>
struct simd_chunk {
  static constexpr bool available = false;
  static constexpr std::size_t lanes = 1;
  using type = T;
};
#ifdef DUALQ_BATCH_VECTOR_BYTES
template <class T, std::size_t N>
struct simd_chunk<T, N, true> {
  static constexpr bool available = true;
  static constexpr std::size_t lanes = DUALQ_BATCH_VECTOR_BYTES / sizeof(T);
  typedef T type __attribute__((vector_size(DUALQ_BATCH_VECTOR_BYTES)));
};
/// The vector chunk used for batch<T, N>, when N is a multiple of the register's lanes.
template <class T, std::size_t N>
using chunk = simd_chunk<T, N, (DUALQ_BATCH_VECTOR_BYTES / sizeof(T) >= 2 && N % (DUALQ_BATCH_VECTOR_BYTES / sizeof(T)) == 0)>;
#else
template <class T, std::size_t N>
using chunk = simd_chunk<T, N, false>;
#endif

template <class V, class T>
[[nodiscard]] inline V load_vector(const T* from) noexcept {
  V v;
  std::memcpy(&v, from, sizeof v);
  return v;
}
template <class V, class T>
inline void store_vector(T* to, const V& v) noexcept {
  std::memcpy(to, &v, sizeof v);
}
/// The chunk of lanes [first, first + lanes of V) of b.
template <class V, class T, std::size_t N>
[[nodiscard]] inline dual_quaternion_values<V> load_values(const batch<T, N>& b, std::size_t first) noexcept {
  return {load_vector<V>(b.real.w + first), load_vector<V>(b.real.x + first),
          load_vector<V>(b.real.y + first), load_vector<V>(b.real.z + first),
          load_vector<V>(b.dual.w + first), load_vector<V>(b.dual.x + first),
          load_vector<V>(b.dual.y + first), load_vector<V>(b.dual.z + first)};
}
template <class V, class T, std::size_t N>
inline void store_values(batch<T, N>& b, std::size_t first, const dual_quaternion_values<V>& v) noexcept {
  store_vector(b.real.w + first, v.real_w);
  store_vector(b.real.x + first, v.real_x);
  store_vector(b.real.y + first, v.real_y);
  store_vector(b.real.z + first, v.real_z);
  store_vector(b.dual.w + first, v.dual_w);
  store_vector(b.dual.x + first, v.dual_x);
  store_vector(b.dual.y + first, v.dual_y);
  store_vector(b.dual.z + first, v.dual_z);
}

/// Runs one intrinsic `f` on a chunk through the register type `Register` of the same size
/// (memcpy in and out: no aliasing assumptions; compilers emit no copies).
template <class Register, class V, class F>
[[nodiscard]] DUALQ_ALWAYS_INLINE V through_register(const V& v, F f) noexcept {
  static_assert(sizeof(Register) == sizeof(V), "through_register: the register must be as wide as the chunk");
  Register x;
  std::memcpy(&x, &v, sizeof x);
  x = f(x);
  V r;
  std::memcpy(&r, &x, sizeof r);
  return r;
}

/// Lane-wise square root of a chunk, correctly rounded like std::sqrt. On x86 it is one
/// SQRTPS/SQRTPD instruction (std::sqrt itself is not vectorized by GCC or Clang unless
/// -fno-math-errno: it must be able to set errno); elsewhere it is std::sqrt lane by lane.
/// Precondition: every lane ≥ 0 or NaN (callers check the lanes; no errno is ever needed).
template <class V, class T>
[[nodiscard]] inline V sqrt_vector(const V& v) noexcept {
#if defined(DUALQ_BATCH_VECTOR_BYTES) && (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)
  constexpr bool single = std::is_same<T, float>::value;
#if defined(__AVX512F__)
  // _mm512_mask_sqrt_* with a full mask = _mm512_sqrt_*; avoids GCC 12 bug 105593
  if constexpr (sizeof(V) == 64 && single) return through_register<__m512>(v, [](__m512 x) { return _mm512_mask_sqrt_ps(x, 0xFFFF, x); });
  if constexpr (sizeof(V) == 64 && !single) return through_register<__m512d>(v, [](__m512d x) { return _mm512_mask_sqrt_pd(x, 0xFF, x); });
#endif
#if defined(__AVX__)
  if constexpr (sizeof(V) == 32 && single) return through_register<__m256>(v, [](__m256 x) { return _mm256_sqrt_ps(x); });
  if constexpr (sizeof(V) == 32 && !single) return through_register<__m256d>(v, [](__m256d x) { return _mm256_sqrt_pd(x); });
#endif
  if constexpr (sizeof(V) == 16 && single) return through_register<__m128>(v, [](__m128 x) { return _mm_sqrt_ps(x); });
  if constexpr (sizeof(V) == 16 && !single) return through_register<__m128d>(v, [](__m128d x) { return _mm_sqrt_pd(x); });
#endif
  constexpr std::size_t lanes = sizeof(V) / sizeof(T);
  T values[lanes];
  std::memcpy(values, &v, sizeof v);
  for (std::size_t i = 0; i < lanes; ++i) values[i] = std::sqrt(values[i]);
  V r;
  std::memcpy(&r, values, sizeof r);
  return r;
}

/// The renormalization kernel (Goldman §1.5.2) given n2 = |q0|² and d = q0·q1, for V = T or a chunk:
///   n̂ = q0/|q0| + ε (q1 − (d/|q0|²) q0)/|q0|.
template <class V>
[[nodiscard]] inline dual_quaternion_values<V> renormalized(const dual_quaternion_values<V>& q, const V& inverse_n,
                                                            const V& d) noexcept {
  const V projection = d * (inverse_n * inverse_n);  // (q0·q1)/|q0|²
  return {inverse_n * q.real_w, inverse_n * q.real_x, inverse_n * q.real_y, inverse_n * q.real_z,
          inverse_n * (q.dual_w - projection * q.real_w), inverse_n * (q.dual_x - projection * q.real_x),
          inverse_n * (q.dual_y - projection * q.real_y), inverse_n * (q.dual_z - projection * q.real_z)};
}
template <class V>
[[nodiscard]] inline V real_norm_squared(const dual_quaternion_values<V>& q) noexcept {
  return q.real_w * q.real_w + q.real_x * q.real_x + q.real_y * q.real_y + q.real_z * q.real_z;
}
template <class V>
[[nodiscard]] inline V dual_norm_squared(const dual_quaternion_values<V>& q) noexcept {
  return q.dual_w * q.dual_w + q.dual_x * q.dual_x + q.dual_y * q.dual_y + q.dual_z * q.dual_z;
}
template <class V>
[[nodiscard]] inline V real_dot_dual(const dual_quaternion_values<V>& q) noexcept {
  return q.real_w * q.dual_w + q.real_x * q.dual_x + q.real_y * q.dual_y + q.real_z * q.dual_z;
}

}  // namespace detail

/// Lane-wise product (Goldman §1.1), written into `out`: lane i of `out` becomes p_i q_i =
///   p0 q0 + ε (p0 q1 + p1 q0),
/// the motion that applies q_i first, then p_i. 88 flops per lane (48 mul + 40 add), no
/// branches, no lane crossing. `out` may be `p` or `q` (all lanes are read before any is
/// written).
template <class T, std::size_t N>
inline void multiply(const batch<T, N>& p, const batch<T, N>& q, batch<T, N>& out) noexcept {
  using chunk = detail::chunk<T, N>;
  if constexpr (chunk::available) {
    using V = typename chunk::type;
    // Load every chunk's inputs before storing its outputs: `out` may alias p or q.
    for (std::size_t first = 0; first < N; first += chunk::lanes)
      detail::store_values(out, first, detail::product(detail::load_values<V>(p, first), detail::load_values<V>(q, first)));
  } else {
    batch<T, N> r;
    for (std::size_t i = 0; i < N; ++i)
      detail::set_lane_values(r, i, detail::product(detail::lane_values(p, i), detail::lane_values(q, i)));
    out = r;
  }
}
/// Lane-wise product p * q (see multiply): applies q first, then p, lane by lane.
template <class T, std::size_t N>
[[nodiscard]] inline batch<T, N> operator*(const batch<T, N>& p, const batch<T, N>& q) noexcept {
  batch<T, N> r;
  multiply(p, q, r);
  return r;
}
template <class T, std::size_t N>
inline batch<T, N>& operator*=(batch<T, N>& p, const batch<T, N>& q) noexcept {
  multiply(p, q, p);
  return p;
}

/// Lane-wise renormalization (Goldman, §1.5.2), the batch twin of normalize(dual_quaternion):
///   n̂ = q0/|q0| + ε (q1 − (q0·q1)/|q0|² q0)/|q0|,
/// which restores both unit conditions |q0| = 1 and q0·q1 = 0 in one pass (one square root
/// and one division per lane; the second division is folded into 1/|q0|²). Lanes that fail
/// the scalar fast path's range check (detail::has_comfortable_parts: tiny, huge or non-finite
/// parts) are renormalized one by one on exactly rescaled parts, as the scalar
/// try_normalize does, so every lane equals the scalar normalize up to rounding.
/// Precondition: every lane has q0 ≠ 0 and is finite (asserted once for the batch; a failing
/// lane becomes the identity if the handler returns, the other lanes are unaffected).
template <class T, std::size_t N>
[[nodiscard]] batch<T, N> normalize(const batch<T, N>& q) noexcept {
  batch<T, N> r;
  using chunk = detail::chunk<T, N>;
  if constexpr (chunk::available) {
    // Vector path for batches whose lanes all pass the range check (the normal case).
    using V = typename chunk::type;
    constexpr T limit = detail::comfortable_square_limit<T>();
    // detail::has_comfortable_parts lane-wise, as a vector mask (all bits set where it holds).
    using mask = decltype(V{} < V{});
    mask comfortable = V{} == V{};
    for (std::size_t first = 0; first < N; first += chunk::lanes) {
      const auto v = detail::load_values<V>(q, first);
      const V n2 = detail::real_norm_squared(v);
      const V d2 = detail::dual_norm_squared(v);
      const auto dual_zero = (v.dual_w == T(0)) & (v.dual_x == T(0)) & (v.dual_y == T(0)) & (v.dual_z == T(0));
      comfortable &= (n2 >= T(1) / limit) & (n2 <= limit) & (dual_zero | ((d2 >= T(1) / limit) & (d2 <= limit)));
      const V inverse_n = T(1) / detail::sqrt_vector<V, T>(n2);
      detail::store_values(r, first, detail::renormalized(v, inverse_n, detail::real_dot_dual(v)));
    }
    bool all_comfortable = true;
    for (std::size_t i = 0; i < chunk::lanes; ++i) all_comfortable = all_comfortable && comfortable[i] != 0;
    if (all_comfortable) return r;
  }
  // Portable path, and batches with a lane outside the range: lane by lane; the lanes outside
  // take the scalar rescaled path, lanes without a renormalization become the identity.
  bool all_valid = true;
  for (std::size_t i = 0; i < N; ++i) {
    const auto v = detail::lane_values(q, i);
    const T n2 = detail::real_norm_squared(v);
    if (detail::has_comfortable_parts(q.lane(i), n2, detail::dual_norm_squared(v))) {
      detail::set_lane_values(r, i, detail::renormalized(v, T(1) / std::sqrt(n2), detail::real_dot_dual(v)));
      continue;
    }
    const auto rescaled = detail::rescaled_normalize(q.lane(i));
    all_valid = all_valid && rescaled.has_value();
    r.set_lane(i, rescaled ? *rescaled : dual_quaternion<T>::identity());
  }
  DUALQ_ASSERT(all_valid, "normalize(batch): a lane has a zero or non-finite real part");
  return r;
}

/// Lane-wise rigid motion of points (Goldman §1.4.1): lane i of the result is R_i p_i + t_i,
/// the point part of q_i (O + ε p_i) q_i†, in the closed form rotate(q0, p) + t with
/// t = translation_part(q̂) = 2 vec(q1 q0*):
///   p′ = p + 2 w × (w × p + s p) + t,   q0 = (s, w).
/// Precondition: every lane of q is unit (not checked: this is the hot path).
template <class T, std::size_t N>
[[nodiscard]] constexpr vec3_batch<T, N> transform_points(const batch<T, N>& q, const vec3_batch<T, N>& p) noexcept {
  vec3_batch<T, N> r{};
  for (std::size_t i = 0; i < N; ++i) {
    const dual_quaternion<T> motion = q.lane(i);
    r.set_lane(i, rotate(motion.real, p.lane(i)) + translation_part(motion));
  }
  return r;
}

namespace detail {
#ifdef DUALQ_BATCH_VECTOR_BYTES
/// SHUFPS on every 128-bit block of a and b: (a[I], a[J], b[K], b[L]) in each block.
template <int I, int J, int K, int L, class V>
[[nodiscard]] DUALQ_ALWAYS_INLINE V block_shuffle(const V& a, const V& b) noexcept {
  if constexpr (sizeof(V) == 16) return __builtin_shufflevector(a, b, I, J, 4 + K, 4 + L);
  else return __builtin_shufflevector(a, b, I, J, 8 + K, 8 + L, 4 + I, 4 + J, 12 + K, 12 + L);
}
/// affine_motion::apply on the `lanes of V` packed xyz points at in (4 per 128-bit block:
/// the blocks a = [x0 y0 z0 x1], b = [y1 z1 x2 y2], c = [z2 x3 y3 z3] become x, y, z of the
/// points by two SHUFPS each, and back), stored at out (which may equal in). apply's own
/// expression (affine_motion::rotated_row) lane-wise: the same roundings, hence the same bits.
template <class V>
DUALQ_ALWAYS_INLINE void apply_to_packed_points(const affine_motion<float>& m, const vec3<float>* in, vec3<float>* out) noexcept {
  static_assert(sizeof(vec3<float>) == 3 * sizeof(float), "vec3<float> is three packed floats");
  typedef float block __attribute__((vector_size(16)));
  constexpr std::size_t blocks = sizeof(V) / sizeof(block);
  block parts[3 * blocks];
  std::memcpy(parts, in, sizeof parts);
  V a, b, c;
  if constexpr (blocks == 1) {
    a = parts[0], b = parts[1], c = parts[2];
  } else {
    a = __builtin_shufflevector(parts[0], parts[3], 0, 1, 2, 3, 4, 5, 6, 7);
    b = __builtin_shufflevector(parts[1], parts[4], 0, 1, 2, 3, 4, 5, 6, 7);
    c = __builtin_shufflevector(parts[2], parts[5], 0, 1, 2, 3, 4, 5, 6, 7);
  }
  const V x = block_shuffle<0, 2, 0, 2>(block_shuffle<0, 0, 3, 3>(a, a), block_shuffle<2, 2, 1, 1>(b, c));
  const V y = block_shuffle<0, 2, 0, 2>(block_shuffle<1, 1, 0, 0>(a, b), block_shuffle<3, 3, 2, 2>(b, c));
  const V z = block_shuffle<0, 2, 0, 2>(block_shuffle<2, 2, 1, 1>(a, b), block_shuffle<0, 0, 3, 3>(c, c));
  const V mx = m.rotated_row(0, x, y, z) + m.translation.x;
  const V my = m.rotated_row(1, x, y, z) + m.translation.y;
  const V mz = m.rotated_row(2, x, y, z) + m.translation.z;
  a = block_shuffle<0, 2, 0, 2>(block_shuffle<0, 0, 0, 0>(mx, my), block_shuffle<0, 0, 1, 1>(mz, mx));
  b = block_shuffle<0, 2, 0, 2>(block_shuffle<1, 1, 1, 1>(my, mz), block_shuffle<2, 2, 2, 2>(mx, my));
  c = block_shuffle<0, 2, 0, 2>(block_shuffle<2, 2, 3, 3>(mz, mx), block_shuffle<3, 3, 3, 3>(my, mz));
  if constexpr (blocks == 1) {
    parts[0] = a, parts[1] = b, parts[2] = c;
  } else {
    parts[0] = __builtin_shufflevector(a, a, 0, 1, 2, 3), parts[3] = __builtin_shufflevector(a, a, 4, 5, 6, 7);
    parts[1] = __builtin_shufflevector(b, b, 0, 1, 2, 3), parts[4] = __builtin_shufflevector(b, b, 4, 5, 6, 7);
    parts[2] = __builtin_shufflevector(c, c, 0, 1, 2, 3), parts[5] = __builtin_shufflevector(c, c, 4, 5, 6, 7);
  }
  std::memcpy(out, parts, sizeof parts);
}
#endif
}  // namespace detail

/// Moves `count` points by one unit dual quaternion: out[i] = R in[i] + t (Goldman §1.4.1),
/// converting q once to its affine_motion (motion.hpp, the kernel of the range transform of
/// points too) and applying it to every point: for float with GCC and Clang 4 or 8 packed
/// points at a time in vector registers (detail::apply_to_packed_points: the stride-3 layout
/// regrouped by shuffles within 128-bit blocks, which the compilers' own vectorization of the
/// loop does not find), the rest, and double, by a plain loop the compiler vectorizes. Every
/// point gets the bits of affine_motion::apply. `out` may equal `in` (in-place); other
/// overlaps are not allowed. Precondition: q unit.
template <class T>
void transform_points(const dual_quaternion<T>& q, const vec3<T>* in, vec3<T>* out,
                      std::size_t count) noexcept {
  const affine_motion<T> a = affine_motion<T>::from(q);
  std::size_t i = 0;
#ifdef DUALQ_BATCH_VECTOR_BYTES
  if constexpr (std::is_same<T, float>::value) {
    typedef float V __attribute__((vector_size(DUALQ_BATCH_VECTOR_BYTES < 32 ? 16 : 32)));
    constexpr std::size_t lanes = sizeof(V) / sizeof(float);
    for (; i + lanes <= count; i += lanes) detail::apply_to_packed_points<V>(a, in + i, out + i);
  }
#endif
  for (; i < count; ++i) out[i] = a.apply(in[i]);
}

// ---- ScLERP and powers (Goldman §1.6.2, 1.6.3) -------------------------------------------------

namespace detail {
template <class V, class M>
[[nodiscard]] inline dual_quaternion_values<V> select_values(const M& m, const dual_quaternion_values<V>& a,
                                                             const dual_quaternion_values<V>& b) noexcept {
  return {select(m, a.real_w, b.real_w), select(m, a.real_x, b.real_x), select(m, a.real_y, b.real_y),
          select(m, a.real_z, b.real_z), select(m, a.dual_w, b.dual_w), select(m, a.dual_x, b.dual_x),
          select(m, a.dual_y, b.dual_y), select(m, a.dual_z, b.dual_z)};
}
template <class V>
[[nodiscard]] inline dual_quaternion_values<V> conjugate_values(const dual_quaternion_values<V>& q) noexcept {
  return {q.real_w, -q.real_x, -q.real_y, -q.real_z, q.dual_w, -q.dual_x, -q.dual_y, -q.dual_z};
}
/// q̂ᵗ of a chunk of unit lanes (detail::power_of_unit in the given range), with r = |vec q0|
/// by the vector root.
template <class V, class T, power_range Range = power_range::any>
[[nodiscard]] inline dual_quaternion_values<V> chunk_power(const dual_quaternion_values<V>& q, const V& t) noexcept {
  const V r2 = q.real_x * q.real_x + q.real_y * q.real_y + q.real_z * q.real_z;
  return power_of_unit<Range>(q, sqrt_vector<V, T>(r2), t);
}
/// v with the sign bits in `sign_bits` flipped (exact negation where set), lane by lane; for a
/// dual quaternion, separate bits for the scalar parts and for the vector parts.
template <class V, class M>
[[nodiscard]] inline V flip_signs(const V& v, const M& sign_bits) noexcept {
  return bit_cast_value<V>(bit_cast_value<M>(v) ^ sign_bits);
}
template <class V, class M>
[[nodiscard]] inline dual_quaternion_values<V> flip_signs(const dual_quaternion_values<V>& q, const M& scalar_bits, const M& vector_bits) noexcept {
  return {flip_signs(q.real_w, scalar_bits), flip_signs(q.real_x, vector_bits), flip_signs(q.real_y, vector_bits),
          flip_signs(q.real_z, vector_bits), flip_signs(q.dual_w, scalar_bits), flip_signs(q.dual_x, vector_bits),
          flip_signs(q.dual_y, vector_bits), flip_signs(q.dual_z, vector_bits)};
}
/// The first stage of the ScLERP of a chunk of unit lanes, the scalar sclerp_of_unit lane-wise
/// up to the relative motion: the base (the nearer end, a or ±b), the relative motion from it
/// after the sign rule, t from the base, and r = |vec q0| of the relative motion (a vector root).
template <class V>
struct sclerp_chunk_stage {
  dual_quaternion_values<V> base, relative;
  V t_near, r;
};
/// The first stage itself. The relative motion starts at once from a* b (its scalar part is
/// a0·b0, the sign rule's test): the sign rule negates it and the nearer end b conjugates it,
/// (b* a) = (a* b)*, both exact sign flips, so neither waits on a choice; |vec q0| does not
/// depend on them at all.
template <class V, class T>
[[nodiscard]] DUALQ_FLATTEN sclerp_chunk_stage<V> chunk_sclerp_setup(const dual_quaternion_values<V>& a, const dual_quaternion_values<V>& b,
                                                                     const V& t) noexcept {
  using M = typename lanes_of<V>::mask;
  const dual_quaternion_values<V> a_b = product(conjugate_values(a), b);
  const M sign_bits = bit_cast_value<M>(-V{});       // −0: the sign bit alone
  const M negate = (a_b.real_w < T(0)) & sign_bits;  // shortest path: −b when a0·b0 < 0
  const auto from_a = t <= T(0.5);
  const M conjugate = ~from_a & sign_bits;  // from b: (±b)* a = (a* (±b))*
  const V r2 = a_b.real_x * a_b.real_x + a_b.real_y * a_b.real_y + a_b.real_z * a_b.real_z;
  return {select_values(from_a, a, flip_signs(b, negate, negate)), flip_signs(a_b, negate, negate ^ conjugate),
          select(from_a, t, T(1) - t), sqrt_vector<V, T>(r2)};
}
/// The ScLERP of the Chunks chunks of a batch (the kernels of the scalar sclerp_of_unit), in
/// three stages, each run for every chunk before the next: the setup (chunk_sclerp_setup),
/// the angle and its sin/cos (power_sin_cos), then the power and the product with the base.
/// Each stage of one chunk is a dependency chain; running it for the next chunk beside it
/// lets the processor overlap the two chains, which one chunk after another did not (its
/// instructions outnumber the reorder window).
template <class V, class T, std::size_t N>
DUALQ_FLATTEN void staged_sclerp(batch<T, N>& r, const batch<T, N>& a, const batch<T, N>& b, const T (&t)[N]) noexcept {
  constexpr std::size_t lanes = sizeof(V) / sizeof(T), chunks = N / lanes;
  sclerp_chunk_stage<V> stage[chunks];
  bool interpolation = true;
  for (std::size_t c = 0; c < chunks; ++c) {
    stage[c] = chunk_sclerp_setup<V, T>(load_values<V>(a, c * lanes), load_values<V>(b, c * lanes), load_vector<V>(t + c * lanes));
    interpolation = interpolation && !any_lane(~(stage[c].t_near >= T(0)));
  }
  sin_cos_values<V> sc[chunks];
  // Every t in [0, 1] (the usual case, one branch per batch): the interpolation range of the
  // power, as in the scalar sclerp_of_unit.
  if (interpolation) {
    for (std::size_t c = 0; c < chunks; ++c) sc[c] = power_sin_cos<power_range::interpolation>(stage[c].relative.real_w, stage[c].r, stage[c].t_near);
  } else {
    for (std::size_t c = 0; c < chunks; ++c) sc[c] = power_sin_cos(stage[c].relative.real_w, stage[c].r, stage[c].t_near);
  }
  for (std::size_t c = 0; c < chunks; ++c)
    store_values(r, c * lanes, product(stage[c].base, power_from_sin_cos(stage[c].relative, stage[c].r, stage[c].t_near, sc[c])));
}
/// Whether every lane of q is unit (is_unit); checked in debug builds only.
template <class T, std::size_t N>
[[nodiscard]] bool all_lanes_unit(const batch<T, N>& q) noexcept {
  bool all = true;
  for (std::size_t i = 0; i < N; ++i) all = all && is_unit(q.lane(i));
  return all;
}
template <class T, std::size_t N>
void fill(T (&lanes)[N], T value) noexcept {
  for (T& x : lanes) x = value;
}
}  // namespace detail

/// Lane-wise screw linear interpolation (Goldman §1.6.3), the batch twin of sclerp: lane i of the
/// result is ScLERP(a_i, b_i; t_i) = a_i (a_i* b_i)^{t_i}, with the same shortest-path sign rule,
/// the same evaluation from the nearer end (t = 0 gives a, t = 1 gives ±b exactly) and the
/// same closed-form power (detail::power_of_unit) on dualq's sin/cos and atan2 kernels, so
/// every edge case of docs/reliability.md behaves as in sclerp (identical ends, b = −a, pure
/// translations, a relative half turn, tiny turns); lanes equal the scalar sclerp up to
/// rounding. No branches on the data: one vector instruction per operation for a register of
/// lanes. Precondition: every lane of a and b unit (checked in debug builds only: there a
/// batch with a non-unit lane is interpolated lane by lane by the scalar sclerp, which
/// asserts and interpolates the renormalizations).
template <class T, std::size_t N>
[[nodiscard]] batch<T, N> sclerp(const batch<T, N>& a, const batch<T, N>& b, const T (&t)[N]) noexcept {
  batch<T, N> r;
  using chunk = detail::chunk<T, N>;
#ifndef NDEBUG
  const bool checked = detail::all_lanes_unit(a) && detail::all_lanes_unit(b);
#else
  constexpr bool checked = true;
#endif
  if constexpr (chunk::available) {
    if (checked) {
      detail::staged_sclerp<typename chunk::type>(r, a, b, t);
      return r;
    }
  }
  for (std::size_t i = 0; i < N; ++i)
    r.set_lane(i, checked ? detail::sclerp_of_unit(a.lane(i), b.lane(i), t[i]) : sclerp(a.lane(i), b.lane(i), t[i]));
  return r;
}
/// Lane-wise ScLERP(a_i, b_i; t) with one t for every lane (see sclerp(a, b, t[N])).
template <class T, std::size_t N>
[[nodiscard]] batch<T, N> sclerp(const batch<T, N>& a, const batch<T, N>& b, detail::non_deduced_t<T> t) noexcept {
  T lanes[N];
  detail::fill(lanes, t);
  return sclerp(a, b, lanes);
}

/// Lane-wise power q_i^{t_i} = exp(t_i log q_i) (Goldman §1.6.2), the batch twin of pow for unit
/// lanes: cos(tθ̂/2) + sin(tθ̂/2) L̂ in closed form (detail::power_of_unit, dualq's kernels),
/// q⁰ = O exactly, pure translations scale, t outside [0, 1] extrapolates; lanes equal
/// pow(q_i, t_i) up to rounding. Precondition: every lane unit and not the turn by 2π,
/// −O − ε t/2 (whose powers are ambiguous, Goldman Appendix A); checked in debug builds only,
/// where such a batch is computed lane by lane by the scalar pow (which asserts, renormalizes
/// and yields the identity for the turn by 2π).
template <class T, std::size_t N>
[[nodiscard]] batch<T, N> pow(const batch<T, N>& q, const T (&t)[N]) noexcept {
  batch<T, N> r;
  using chunk = detail::chunk<T, N>;
#ifndef NDEBUG
  bool checked = detail::all_lanes_unit(q);
  for (std::size_t i = 0; i < N && checked; ++i)
    checked = detail::log_of_unit(q.lane(i)).has_value();  // not the turn by 2π
#else
  constexpr bool checked = true;
#endif
  if constexpr (chunk::available) {
    if (checked) {
      using V = typename chunk::type;
      for (std::size_t first = 0; first < N; first += chunk::lanes)
        detail::store_values(r, first, detail::chunk_power<V, T>(detail::load_values<V>(q, first), detail::load_vector<V>(t + first)));
      return r;
    }
  }
  for (std::size_t i = 0; i < N; ++i)
    r.set_lane(i, checked ? detail::pow_of_unit_near(q.lane(i), t[i]) : pow(q.lane(i), t[i]));
  return r;
}
/// Lane-wise power q_i^t with one t for every lane (see pow(q, t[N])).
template <class T, std::size_t N>
[[nodiscard]] batch<T, N> pow(const batch<T, N>& q, detail::non_deduced_t<T> t) noexcept {
  T lanes[N];
  detail::fill(lanes, t);
  return pow(q, lanes);
}

}  // namespace dualq
