// tests/fuzz/fuzz_normalize.cpp — try_normalize of dual quaternions, quaternions, vectors and
// lines (Goldman §1.5.2, 1.3.3). Invariants: no UB; a non-empty result is finite, unit and
// idempotent, and moves points exactly as the input does (q̂ X q̂† = |q0|² n̂ X n̂†); empty only
// for a zero or non-finite real part, or when the normalized dual part overflows. With q0 and q1
// scaled independently over the whole range: try_normalize, try_norm, try_inverse empty or
// finite, engaged and accurate (long double reference) whenever the result is representable,
// and is_unit accepts only what satisfies the exact unit conditions.
#include <dualq/geometry.hpp>
#include <dualq/motion.hpp>

#include "fuzz_support.hpp"

namespace {

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;
  const bool raw = in.choice(4) == 0;
  // Exponents keep dot(q0, q1) ≤ 4·10^(2e+2) representable: ≤ 16 (float), ≤ 150 (double).
  const int range = sizeof(T) == 4 ? 16 : 150;
  dual_quaternion<T> q;
  if (raw) {
    q = {in.raw_quaternion<T>(), in.raw_quaternion<T>()};
  } else {
    const int e = -range + static_cast<int>(in.choice(static_cast<unsigned>(2 * range + 1)));
    q = {in.any_quaternion<T>(e, e), in.any_quaternion<T>(e - 2, e + 2)};
  }
  const auto n = try_normalize(q);
  const bool input_finite = fuzz::finite(q);
  // The dual part of the result is about |q1|/|q0|: it may overflow for a tiny q0 (then empty).
  T dual_over_real = norm(q.dual) / norm(q.real);
  if (std::isnan(dual_over_real)) dual_over_real = norm(T(0.25) * q.dual) / norm(T(0.25) * q.real);  // both norms overflowed
  const bool result_representable = dual_over_real < std::numeric_limits<T>::max() / T(16);
  if (!n) {
    FUZZ_CHECK(!input_finite || !squared_norm_in_range(q.real) || !result_representable, "empty for a usable real part");
  } else {
    // Raw finite inputs may have a true result that overflows (q1/|q0| > max); bounded inputs not.
    FUZZ_CHECK(fuzz::finite(*n) || raw, "non-finite result for bounded input");
    if (input_finite && fuzz::finite(*n) && squared_norm_in_range(q.real)) {
      // dual' = q1 − (q0·q1/|q0|²) q0 and the dot with q0: ≈ 4γ₄ relative to the INPUT
      // |q1|/|q0| (one projection pass: when q1 is nearly parallel to q0 the output's dual part
      // is much smaller than that — reliability note F8), so ≤ 32 ε (1 + |q1|/|q0|).
      const T n0 = std::abs(std::sqrt(dot(n->real, n->real)) - T(1));
      const T orthogonality = std::fabs(dot(n->real, n->dual));
      const T input_ratio = dual_over_real;
      FUZZ_CHECK(n0 <= T(8) * eps && orthogonality <= T(32) * eps * (T(1) + input_ratio), "not unit: %g, %g",
                 static_cast<double>(n0), static_cast<double>(orthogonality));
      // Idempotent to the level of n̂'s own unit defect (above). Where the result has headroom:
      // n̂'s dual part is about |q1|/|q0|, and with |n0| = 1 − O(ε) renormalizing it again may
      // overflow when it is within a few ulps of the largest value (a raw input found that).
      if (result_representable) {
        const auto again = try_normalize(*n);
        const T scale = T(1) + norm(n->dual);
        FUZZ_CHECK(again.has_value() && max_difference(*again, *n) <= T(64) * eps * (scale + input_ratio), "not idempotent");
      }
      // Same action on a point, projectively: compare affine images relative to their size.
      const point<T> x = point<T>::at({T(0.5), T(-1), T(2)});
      const point<T> a = transform(q, x);
      const point<T> b = transform(*n, x);
      // transform(q, x) itself scales by |q0|²: judge the action only where that is a normal
      // number (a tiny q0 gives subnormal images that carry few digits, whatever n̂ is).
      const T real_norm_squared = dot(q.real, q.real);
      const bool action_accurate = std::isfinite(real_norm_squared) &&
                                   real_norm_squared >= std::numeric_limits<T>::min() / eps;
      if (action_accurate && a.mass != T(0) && std::isfinite(a.mass) && fuzz::finite(a.weighted_position)) {
        const vec3<T> pa = a.weighted_position / a.mass, pb = b.weighted_position / b.mass;
        // vec(q1 q0*) rounds at ε |q1||q0|, i.e. ε |q1|/|q0| in the affine point (F8 again).
        const T size = T(1) + max_abs(pb) + T(2) * input_ratio;
        if (fuzz::finite(pa))
          FUZZ_CHECK(max_abs(pa - pb) <= T(256) * eps * size, "action changed by %g", static_cast<double>(max_abs(pa - pb)));
      }
    }
  }
  // Quaternions, vectors and lines: unit or empty, never NaN from finite input.
  // Unit results are judged for every finite nonzero input (findings F1/F3 fixed).
  if (const auto u = try_normalize(q.real)) {
    if (input_finite && squared_norm_in_range(q.real)) FUZZ_CHECK(std::fabs(norm(*u) - T(1)) <= T(4) * eps, "quaternion not unit");
  } else {
    FUZZ_CHECK(!input_finite || !squared_norm_in_range(q.real), "quaternion empty for a usable input");
  }
  const vec3<T> v = q.dual.vector();
  if (const auto u = try_normalize(v)) {
    if (input_finite) FUZZ_CHECK(std::fabs(length(*u) - T(1)) <= T(4) * eps, "vector not unit");
  }
  const line<T> l{q.real.vector(), q.dual.vector()};
  if (const auto u = try_normalize(l)) {
    if (input_finite) {
      FUZZ_CHECK(fuzz::finite(u->direction), "line direction not finite");
      FUZZ_CHECK(std::fabs(length(u->direction) - T(1)) <= T(4) * eps, "line not unit");
    }
  }

  // Independent scales of q0 and q1 over the whole range (the direct formulas' products
  // q0·q1, |q1|² and |q1|/|q0|² over- or underflow there): every checked twin is empty or
  // finite; try_normalize is engaged whenever n̂ is representable and then unit; try_norm
  // matches a long double evaluation; is_unit agrees with the exact conditions.
  const T s0 = in.extreme<T>(), s1 = in.extreme<T>();
  const dual_quaternion<T> w{s0 * in.any_quaternion<T>(-1, 0), s1 * in.any_quaternion<T>(-1, 0)};
  const auto wn = try_normalize(w);
  FUZZ_CHECK_ENGAGED_FINITE(wn, "try_normalize of independently scaled parts");
  const auto wnorm = try_norm(w);
  FUZZ_CHECK_ENGAGED_FINITE(wnorm, "try_norm of independently scaled parts");
  const auto winv = try_inverse(w);
  FUZZ_CHECK_ENGAGED_FINITE(winv, "try_inverse of independently scaled parts");
  using wide = long double;
  const auto wide_dot = [](const quaternion<T>& a, const quaternion<T>& b) {
    return wide(a.w) * wide(b.w) + wide(a.x) * wide(b.x) + wide(a.y) * wide(b.y) + wide(a.z) * wide(b.z);
  };
  const wide n0 = std::sqrt(wide_dot(w.real, w.real)), n1 = std::sqrt(wide_dot(w.dual, w.dual));
  const wide biggest = wide(std::numeric_limits<T>::max()) / 16, smallest = wide(std::numeric_limits<T>::min()) * 16;
  // Representable and accurate: |q0|, |q1|/|q0| inside the range with margin (x86 long double
  // has the range to evaluate them), and q0 normal-sized enough to carry its digits.
  const bool inside = fuzz::finite(w) && n0 >= smallest && n0 <= biggest && n1 / n0 <= biggest && (n1 == 0 || n1 >= smallest);
  if (inside && sizeof(long double) > sizeof(double)) {
    FUZZ_CHECK(wn.has_value(), "try_normalize empty although the result is representable");
    FUZZ_CHECK(std::fabs(norm(wn->real) - T(1)) <= T(8) * eps, "not unit");
    const wide expected_dual = wide_dot(w.real, w.dual) / n0;
    if (std::fabs(expected_dual) <= biggest) {  // (q0·q1)/|q0| ≤ |q1| may exceed the range
      FUZZ_CHECK(wnorm.has_value(), "try_norm empty although representable: n0 %Lg n1 %Lg", n0, n1);
      FUZZ_CHECK(std::fabs(wide(wnorm->real) - n0) <= wide(4 * eps) * n0, "|q0| off");
      FUZZ_CHECK(std::fabs(wide(wnorm->dual) - expected_dual) <= wide(16 * eps) * n1, "(q0.q1)/|q0| off: %Lg vs %Lg, n0 %Lg n1 %Lg",
                 wide(wnorm->dual), expected_dual, n0, n1);
    }
  }
  // is_unit: accepted only if the exact conditions hold with the tolerance (and a rounding margin).
  const dual_quaternion<T> u{w.real / T(std::fmax(T(n0), std::numeric_limits<T>::min())), w.dual};
  if (fuzz::finite(u) && is_unit(u)) {
    const wide un0 = std::sqrt(wide_dot(u.real, u.real)), un1 = std::sqrt(wide_dot(u.dual, u.dual));
    const wide tol = wide(default_tolerance<T>);
    FUZZ_CHECK(std::fabs(un0 * un0 - 1) <= 2 * tol + 8 * wide(eps), "is_unit accepted |q0| = %Lg", un0);
    FUZZ_CHECK(std::fabs(wide_dot(u.real, u.dual)) <= (tol + 8 * wide(eps)) * std::fmax(wide(1), un1), "is_unit accepted q0.q1 = %Lg",
               wide_dot(u.real, u.dual));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
