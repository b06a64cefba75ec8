// tests/fuzz/fuzz_support.hpp — decoding libFuzzer bytes into dualq inputs, and the check macro.
//
// The fuzzers are structure-aware: raw bytes rarely make a rigid matrix or a unit dual
// quaternion, so most inputs are decoded as parameters (a rotation, a translation, a
// perturbation of a chosen size) and some as raw IEEE bit patterns (NaN, Inf, denormals),
// which the checked twins must survive without UB.
//
//   byte_reader in(data, size);
//   const bool use_double = in.flag();
//   T x = in.value<T>(lo_exponent, hi_exponent);  // ±m·10^e, m ∈ [0, 1), or a special value
//   T r = in.raw<T>();                            // the next sizeof(T) bytes as T, any bits
//   T z = in.extreme<T>();                        // anywhere in the range, often an extreme
//
// FUZZ_CHECK(condition, ...) prints the failed invariant with printf-style details and aborts,
// which libFuzzer reports as a crash and saves the input. FUZZ_CHECK_ENGAGED_FINITE(opt, what)
// is the promise of every checked twin: empty or finite.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <dualq/dual_number.hpp>
#include <dualq/dual_quaternion.hpp>
#include <dualq/elements.hpp>

#define FUZZ_CHECK(condition, ...)                                                         \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "fuzz invariant failed: %s at %s:%d\n  ", #condition, __FILE__, \
                   __LINE__);                                                              \
      std::fprintf(stderr, __VA_ARGS__);                                                   \
      std::fprintf(stderr, "\n");                                                          \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)

namespace dualq::fuzz {

class byte_reader {
 public:
  byte_reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }
  bool flag() { return (byte() & 1U) != 0; }
  /// An integer in [0, n).
  unsigned choice(unsigned n) { return n == 0 ? 0 : byte() % n; }

  /// The next sizeof(T) bytes reinterpreted as T (zero bytes past the end): any bit pattern.
  template <class T>
  T raw() {
    unsigned char bytes[sizeof(T)] = {};
    for (unsigned char& b : bytes) b = byte();
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  /// ±m·10^e with m ∈ [0, 1) from 16 bits and e ∈ [lo, hi], or (1 time in 16) one of the
  /// special values 0, ±1, the smallest normal, a denormal.
  template <class T>
  T value(int lo, int hi) {
    const std::uint8_t control = byte();
    const unsigned mantissa = static_cast<unsigned>(byte()) << 8U | byte();
    const bool negative = (control & 0x80U) != 0;
    if ((control & 0x0FU) == 0x0FU) {
      switch ((control >> 4U) & 0x3U) {
        case 0: return T(0);
        case 1: return negative ? T(-1) : T(1);
        case 2: return negative ? -std::numeric_limits<T>::min() : std::numeric_limits<T>::min();
        default: return std::numeric_limits<T>::denorm_min() * T(3);
      }
    }
    const int span = hi - lo + 1;
    const int exponent = lo + static_cast<int>((control >> 1U) % static_cast<unsigned>(span > 0 ? span : 1));
    const T magnitude = static_cast<T>(mantissa) / T(65536) * std::pow(T(10), static_cast<T>(exponent));
    return negative ? -magnitude : magnitude;
  }

  /// A value anywhere in the range of T, 1 time in 2 one of its extremes: 0, ±1, ±denorm_min,
  /// ±min, ±max, ±max/2, values whose square overflows (2^(e_max/2+1)) or is subnormal
  /// (2^(e_min/2−1)); otherwise ±m·2^e with m ∈ [1, 2) and e uniform over the whole exponent
  /// range, subnormals included. The adversarial sweep: every component of every input.
  template <class T>
  T extreme() {
    using limits = std::numeric_limits<T>;
    const std::uint8_t control = byte();
    const bool negative = (control & 0x80U) != 0;
    T v = T(0);
    switch (control & 0x0FU) {
      case 0: v = T(0); break;
      case 1: v = T(1); break;
      case 2: v = limits::denorm_min(); break;
      case 3: v = limits::min(); break;
      case 4: v = limits::max(); break;
      case 5: v = limits::max() / T(2); break;
      case 6: v = std::ldexp(T(1), limits::max_exponent / 2 + 1); break;
      case 7: v = std::ldexp(T(1), limits::min_exponent / 2 - 1); break;
      default: {
        const unsigned mantissa = static_cast<unsigned>(byte()) << 8U | byte();
        const int lowest = limits::min_exponent - limits::digits;
        const int span = limits::max_exponent - lowest;
        const unsigned pick = static_cast<unsigned>(byte()) << 8U | byte();
        v = std::ldexp(T(1) + static_cast<T>(mantissa) / T(65536), lowest + static_cast<int>(pick % static_cast<unsigned>(span)) - 1);
        if (!std::isfinite(v)) v = limits::max();
      }
    }
    return negative ? -v : v;
  }
  template <class T>
  quaternion<T> extreme_quaternion() { return {extreme<T>(), extreme<T>(), extreme<T>(), extreme<T>()}; }
  template <class T>
  vec3<T> extreme_vector() { return {extreme<T>(), extreme<T>(), extreme<T>()}; }

  template <class T>
  vec3<T> vector(int lo, int hi) { return {value<T>(lo, hi), value<T>(lo, hi), value<T>(lo, hi)}; }
  template <class T>
  quaternion<T> any_quaternion(int lo, int hi) { return {value<T>(lo, hi), value<T>(lo, hi), value<T>(lo, hi), value<T>(lo, hi)}; }
  template <class T>
  quaternion<T> raw_quaternion() { return {raw<T>(), raw<T>(), raw<T>(), raw<T>()}; }

  /// A unit quaternion from four decoded components (the identity when they are all zero),
  /// or one of the exact hard cases: ±O, half-turns about the axes.
  template <class T>
  quaternion<T> rotation() {
    switch (choice(8)) {
      case 0: return quaternion<T>::identity();
      case 1: return -quaternion<T>::identity();
      case 2: return {T(0), T(1), T(0), T(0)};
      case 3: return {T(0), T(0), T(0), T(1)};
      default: break;
    }
    const quaternion<T> q = any_quaternion<T>(-3, 0);
    const T n = std::sqrt(dot(q, q));
    if (!(n > T(1e-3)) || !std::isfinite(n)) return quaternion<T>::identity();
    return q / n;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

template <class T> bool finite(T v) { return std::isfinite(v); }
template <class T> bool finite(const dual_number<T>& d) { return std::isfinite(d.real) && std::isfinite(d.dual); }
template <class T> bool finite(const vec3<T>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
template <class T> bool finite(const quaternion<T>& q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }
template <class T> bool finite(const dual_quaternion<T>& q) { return finite(q.real) && finite(q.dual); }

/// The promise of every checked twin: an engaged result is finite (never NaN or ±∞). With
/// -UNDEBUG a DUALQ_ASSERT inside the twin aborts before this, so "never asserts" is checked
/// by every call.
#define FUZZ_CHECK_ENGAGED_FINITE(result, what)                                                   \
  do {                                                                                            \
    if (result) FUZZ_CHECK(::dualq::fuzz::finite(*(result)), "%s: engaged but not finite", what); \
  } while (false)

template <class T> bool finite(const point<T>& p) { return finite(p.weighted_position) && std::isfinite(p.mass); }
template <class T> bool finite(const plane<T>& p) { return finite(p.normal) && std::isfinite(p.offset); }
template <class T> bool finite(const line<T>& l) { return finite(l.direction) && finite(l.moment); }

/// The largest |component| (∞-norm) of a quaternion or a dual quaternion.
template <class T> T max_abs(const quaternion<T>& q) { return std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)), std::fmax(std::fabs(q.y), std::fabs(q.z))); }
template <class T> T max_abs(const dual_quaternion<T>& q) { return std::fmax(max_abs(q.real), max_abs(q.dual)); }

/// max |a_i − b_i| over the 8 components.
template <class T>
T max_difference(const dual_quaternion<T>& a, const dual_quaternion<T>& b) {
  const T d[8] = {a.real.w - b.real.w, a.real.x - b.real.x, a.real.y - b.real.y, a.real.z - b.real.z,
                  a.dual.w - b.dual.w, a.dual.x - b.dual.x, a.dual.y - b.dual.y, a.dual.z - b.dual.z};
  T worst = T(0);
  for (T v : d) worst = std::fmax(worst, std::fabs(v));
  return worst;
}
/// Distance up to the sign of q (q and −q are the same motion).
template <class T>
T difference_up_to_sign(const dual_quaternion<T>& a, const dual_quaternion<T>& b) {
  return std::fmin(max_difference(a, b), max_difference(a, -b));
}

/// Whether q is finite and nonzero: the whole domain in which the checked twins must be
/// non-empty and exact to rounding, subnormal and huge components included (finding F1 is
/// fixed: norms rescale by a power of two when |q|² is not a normal number).
template <class T>
bool squared_norm_in_range(const quaternion<T>& q) {
  const bool finite = std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
  return finite && !(q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0));
}

/// | |q0| − 1 | and |q0·q1|/(1 + |q1|): the two unit conditions, scale-free in the dual part.
template <class T>
T unit_defect(const dual_quaternion<T>& q) {
  const T n0 = std::sqrt(dot(q.real, q.real));
  const T q1 = std::sqrt(dot(q.dual, q.dual));
  return std::fmax(std::fabs(n0 - T(1)), std::fabs(dot(q.real, q.dual)) / (T(1) + q1));
}

}  // namespace dualq::fuzz
