// tests/fuzz/fuzz_interpolation.cpp — exp, log, pow, slerp, sclerp and blend at the extremes
// (Goldman, §1.6). Every component of every input is drawn over the whole range of T (extreme():
// 0, ±1, subnormals, ±max, values whose squares over- or underflow). Invariants: no UB, no
// assertion inside a checked twin (-UNDEBUG: it aborts); an engaged try_ result is finite
// (try_log, try_pow of quaternions and dual quaternions, try_blend); exp of a finite argument is
// never NaN (±∞ only where eᵅ makes the exact value overflow), and exp of a pure ξ is unit;
// try_log of a finite nonzero quaternion that is not a negative real is engaged, with
// |exp(log q)| = |q| and the same direction; slerp(p, p; t) = p for every finite t; blends ignore
// zero-weight inputs entirely (bit for bit) and are unit.
#include <dualq/interpolation.hpp>

#include "fuzz_support.hpp"

namespace {

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;

  // exp of an arbitrary finite dual quaternion: never NaN; a pure ξ gives a unit result.
  dual_quaternion<T> xi{in.extreme_quaternion<T>(), in.extreme_quaternion<T>()};
  const bool pure = in.flag();
  if (pure) xi.real.w = xi.dual.w = T(0);
  const dual_quaternion<T> e = exp(xi);
  for (const T c : {e.real.w, e.real.x, e.real.y, e.real.z, e.dual.w, e.dual.x, e.dual.y, e.dual.z})
    FUZZ_CHECK(!std::isnan(c), "exp of a finite argument has a NaN component");
  if (pure && length(xi.dual.vector()) <= T(1e3) * (T(1) + length(xi.real.vector()))) {
    // Unit: |q0| = 1 and q0·q1 = 0 to rounding of the dual part (≈ |b| in size).
    const T b = length(xi.dual.vector());
    FUZZ_CHECK(std::fabs(norm(e.real) - T(1)) <= T(8) * eps, "exp of a pure xi: |q0| = %g", static_cast<double>(norm(e.real)));
    FUZZ_CHECK(std::fabs(dot(e.real, e.dual)) <= T(32) * eps * (T(1) + b), "exp of a pure xi: q0.q1 = %g", static_cast<double>(dot(e.real, e.dual)));
  }
  const quaternion<T> eq = exp(xi.real);
  FUZZ_CHECK(!std::isnan(eq.w) && !std::isnan(eq.x) && !std::isnan(eq.y) && !std::isnan(eq.z), "quaternion exp has a NaN");

  // Quaternion log: engaged for every finite nonzero q except negative reals, finite, and
  // exp(log q) has the norm and direction of q (judged where |q| is a normal number).
  const quaternion<T> q = in.extreme_quaternion<T>();
  const auto l = try_log(q);
  FUZZ_CHECK_ENGAGED_FINITE(l, "quaternion try_log");
  const bool negative_real = q.x == T(0) && q.y == T(0) && q.z == T(0) && q.w < T(0);
  if (finite(q) && squared_norm_in_range(q) && !negative_real) {
    FUZZ_CHECK(l.has_value(), "quaternion try_log empty for a finite nonzero q = (%g, %g, %g, %g)", static_cast<double>(q.w),
               static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z));
    const T n = norm(q);
    if (n >= std::numeric_limits<T>::min() && n <= std::numeric_limits<T>::max() / T(4)) {
      const quaternion<T> back = exp(*l);
      const auto u = try_normalize(q), v = try_normalize(back);
      FUZZ_CHECK(u && v, "exp(log q) lost q");
      FUZZ_CHECK(std::fabs(norm(back) / n - T(1)) <= T(64) * eps * (T(1) + std::fabs(std::log(n))), "|exp(log q)| != |q|");
      // The angle atan2(|v|, w) ∈ [0, π] is exact to rounding; the direction to ≈ ε/|v| near π.
      FUZZ_CHECK(max_abs(*u - *v) <= T(64) * eps * (T(1) + T(4) / std::fmax(length(u->vector()), eps)), "exp(log q) changed direction");
    }
  }
  // try_pow: empty or finite, for any t (NaN and ∞ included).
  const T t = in.choice(8) == 0 ? in.raw<T>() : in.extreme<T>();
  const auto qp = try_pow(q, t);
  FUZZ_CHECK_ENGAGED_FINITE(qp, "quaternion try_pow");

  // A unit dual quaternion with a translation anywhere in [1e-6, 1e6] (float) / [1e-6, 1e12] (double).
  const int top = sizeof(T) == 4 ? 6 : 12;
  const dual_quaternion<T> a = dual_quaternion<T>::from_rotation_translation(in.rotation<T>(), in.vector<T>(-6, top));
  const dual_quaternion<T> b = dual_quaternion<T>::from_rotation_translation(in.rotation<T>(), in.vector<T>(-6, top));
  const auto ap = try_pow(a, t);
  FUZZ_CHECK_ENGAGED_FINITE(ap, "dual quaternion try_pow");
  const auto lp = try_log(dual_quaternion<T>{q, in.extreme_quaternion<T>()});
  FUZZ_CHECK_ENGAGED_FINITE(lp, "dual quaternion try_log");
  const auto pp = try_pow(dual_quaternion<T>{q, in.extreme_quaternion<T>()}, t);
  FUZZ_CHECK_ENGAGED_FINITE(pp, "dual quaternion try_pow of an extreme input");

  // slerp of equal ends is the end itself for every finite t; no assertion for any t.
  const quaternion<T> p = a.real;
  const quaternion<T> s = slerp(p, p, t);
  if (std::isfinite(t)) FUZZ_CHECK(max_abs(s - p) <= T(4) * eps, "slerp(p, p, %g) moved", static_cast<double>(t));
  const T tu = in.value<T>(-3, 0);  // t ∈ [0, 1)
  const dual_quaternion<T> sc = sclerp(a, b, tu);
  FUZZ_CHECK(finite(sc) && unit_defect(sc) <= T(64) * eps * (T(1) + max_abs(b.dual) + max_abs(a.dual)), "sclerp not unit");

  // Blends: zero-weight inputs are ignored entirely (also garbage), the result is unit.
  const dual_quaternion<T> garbage{in.raw_quaternion<T>(), in.raw_quaternion<T>()};
  // Nonnegative weights (skinning): the aligned sum then has |real part| ≥ max(wa, wb).
  const T wa = std::fabs(in.value<T>(-2, 0)), wb = std::fabs(in.value<T>(-2, 0));
  const dual_quaternion<T> with_padding[3] = {a, garbage, b};
  const T padded_weights[3] = {wa, T(0), wb};
  const dual_quaternion<T> without[2] = {a, b};
  const T weights[2] = {wa, wb};
  const auto padded = try_blend(with_padding, padded_weights, 3);
  const auto plain = try_blend(without, weights, 2);
  FUZZ_CHECK_ENGAGED_FINITE(padded, "try_blend");
  FUZZ_CHECK(padded.has_value() == plain.has_value() && (!padded || *padded == *plain), "a zero-weight input changed the blend");
  // One renormalization pass rounds q0·q1 at ε relative to the sum's |q1|/|q0| ≤
  // (wa |a1| + wb |b1|)/max(wa, wb) (the aligned real part is at least max(wa, wb)).
  if (plain) {
    const T ratio = (wa * max_abs(a.dual) + wb * max_abs(b.dual)) / std::fmax(wa, wb);
    FUZZ_CHECK(unit_defect(*plain) <= T(64) * eps * (T(1) + T(4) * ratio), "blend not unit: %g, weights %g %g",
               static_cast<double>(unit_defect(*plain)), static_cast<double>(wa), static_cast<double>(wb));
  }
  const dual_quaternion<T> extremes[2] = {{in.extreme_quaternion<T>(), in.extreme_quaternion<T>()}, a};
  const T extreme_weights[2] = {in.extreme<T>(), in.extreme<T>()};
  const auto wild = try_blend(extremes, extreme_weights, 2);
  FUZZ_CHECK_ENGAGED_FINITE(wild, "try_blend of extreme inputs");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
