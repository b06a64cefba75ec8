// tests/fuzz/fuzz_batch.cpp — normalize(batch) and the batch product against their scalar twins,
// lanes drawn at every scale (Goldman, §1.5.2). Each lane is s·(q0′ + ε t q1′) with ordinary
// q0′, q1′ and independent scales s, t over the whole exponent range (|q0|² subnormal or
// overflowing, dual parts whose products with q0 overflow), sometimes raw bits. Invariants: no
// UB; every lane of normalize(batch) equals the scalar try_normalize where that is engaged
// (to rounding of the unit result), and is the identity where it is empty; the batch asserts
// exactly when some lane has no renormalization; the batch product equals the scalar product
// lane by lane (up to fused multiply-adds).
#include <dualq/batch.hpp>

#include "fuzz_support.hpp"

namespace {

int& assertions() {
  static int count = 0;
  return count;
}
void count_assertion(const char*, const char*, const char*, int) { ++assertions(); }

template <class T, std::size_t N>
void check_batch(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;
  batch<T, N> b{}, c{};
  for (std::size_t i = 0; i < N; ++i) {
    dual_quaternion<T> lane;
    if (in.choice(8) == 0) {
      lane = {in.raw_quaternion<T>(), in.raw_quaternion<T>()};
    } else {
      const quaternion<T> q0 = in.any_quaternion<T>(-1, 0), q1 = in.any_quaternion<T>(-1, 0);
      const T s = in.flag() ? T(1) : in.extreme<T>(), t = in.flag() ? T(1) : in.extreme<T>();
      lane = {s * q0, (s * t) * q1};
    }
    b.set_lane(i, lane);
    c.set_lane(i, dual_quaternion<T>::from_rotation_translation(in.rotation<T>(), in.vector<T>(-2, 1)));
  }
  assertions() = 0;
  const batch<T, N> n = normalize(b);
  bool any_empty = false;
  for (std::size_t i = 0; i < N; ++i) {
    const auto scalar = try_normalize(b.lane(i));
    any_empty = any_empty || !scalar;
    if (!scalar) {
      FUZZ_CHECK(n.lane(i) == dual_quaternion<T>::identity(), "lane %zu: no renormalization, but not the identity", i);
      continue;
    }
    FUZZ_CHECK(finite(*scalar), "scalar try_normalize engaged but not finite");
    // One projection pass rounds at ε relative to the INPUT ratio |q1|/|q0| (a dual part nearly
    // parallel to q0 cancels), so the lanes agree to a few ε (1 + |q1|/|q0|).
    const long double ratio = static_cast<long double>(max_abs(b.lane(i).dual)) / static_cast<long double>(max_abs(b.lane(i).real));
    const T size = static_cast<T>(std::fmin(1.0L + 4.0L * ratio, static_cast<long double>(std::numeric_limits<T>::max())));
    const dual_quaternion<T> in_lane = b.lane(i), out_lane = n.lane(i);
    FUZZ_CHECK(max_difference(out_lane, *scalar) <= T(16) * eps * size,
               "lane %zu (of %zu) differs from the scalar normalize by %g: input (%g, %g, %g, %g) + eps (%g, %g, %g, %g), lane dual w %g, scalar dual w %g",
               i, N, static_cast<double>(max_difference(out_lane, *scalar)), static_cast<double>(in_lane.real.w), static_cast<double>(in_lane.real.x),
               static_cast<double>(in_lane.real.y), static_cast<double>(in_lane.real.z), static_cast<double>(in_lane.dual.w),
               static_cast<double>(in_lane.dual.x), static_cast<double>(in_lane.dual.y), static_cast<double>(in_lane.dual.z),
               static_cast<double>(out_lane.dual.w), static_cast<double>(scalar->dual.w));
  }
  FUZZ_CHECK((assertions() > 0) == any_empty, "normalize(batch) asserted %d times, lanes without a result: %d", assertions(),
             any_empty ? 1 : 0);
  // The product of unit lanes (c) with the normalized lanes, against the scalar product. Both
  // sum the same eight products t_k per dual component, in different orders (the scalar
  // product in vector registers pairs them, docs/dual_quaternion.md): each order is within
  // γ₈ Σ|t_k| ≤ 4 ε Σ|t_k| of the exact sum, and Σ|t_k| ≤ |c0||n1| + |c1||n0| ≤ 2 size (|c0| =
  // |n0| = 1, |x|₂ ≤ 2 max|xᵢ|), so they agree to 16 ε size. That holds while Σ|t_k| is finite;
  // beyond, a partial sum may overflow in one order and not in the other (inf against a finite
  // value), so those lanes are not compared.
  const batch<T, N> p = c * n;
  for (std::size_t i = 0; i < N; ++i) {
    const dual_quaternion<T> expected = c.lane(i) * n.lane(i);
    const T size = T(1) + max_abs(c.lane(i).dual) + max_abs(n.lane(i).dual);
    const bool sums_representable = size <= std::numeric_limits<T>::max() / T(2);
    if (finite(expected) && sums_representable)
      FUZZ_CHECK(max_difference(p.lane(i), expected) <= T(16) * eps * size, "product lane %zu differs", i);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // normalize(batch) asserts once for a batch with an invalid lane, by design: count instead of
  // aborting, and check that it asserts exactly then.
  static const bool installed = (dualq::set_assertion_handler(&count_assertion), true);
  static_cast<void>(installed);
  dualq::fuzz::byte_reader in(data, size);
  switch (in.choice(4)) {
    case 0: check_batch<double, dualq::batch_lanes<double>>(in); break;
    case 1: check_batch<float, dualq::batch_lanes<float>>(in); break;
    case 2: check_batch<double, 3>(in); break;  // the portable path
    default: check_batch<float, 5>(in); break;
  }
  return 0;
}
