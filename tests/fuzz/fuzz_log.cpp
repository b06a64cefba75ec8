// tests/fuzz/fuzz_log.cpp — try_log / try_pow / sclerp of dual quaternions (Goldman §1.6).
// Invariants: no UB; try_log of a unit q̂ is empty exactly for the turn by 2π (|vec q0| ≤ ε,
// scal q0 < 0) and otherwise finite and pure with exp(log q̂) = q̂ (the tolerance grows as π/|vec q0|
// past θ = π, where log's moment term is ill-conditioned near the 2π cut); q̂⁰ = O exactly; q̂¹ ≈ q̂;
// q̂ᵗ and ScLERP values are unit; non-unit q̂ have the same log plus log|q̂|.
#include <dualq/interpolation.hpp>

#include "fuzz_support.hpp"

namespace {

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;
  const int top = sizeof(T) == 4 ? 6 : 12;  // translations ≤ 1e6 / 1e12 (is_unit is relative to |q1|: finding F4 fixed)
  if (in.choice(8) == 0) {
    // Raw bits: only "no UB, empty or finite for finite input".
    const dual_quaternion<T> raw{in.raw_quaternion<T>(), in.raw_quaternion<T>()};
    const auto l = try_log(raw);
    if (l && fuzz::finite(raw) && unit_defect(raw) <= T(0.5)) FUZZ_CHECK(fuzz::finite(*l), "non-finite log");
    return;
  }
  // A unit q̂ (rotation × translation), sometimes a tiny rotation, the 2π turn, a pure translation.
  quaternion<T> r = in.rotation<T>();
  switch (in.choice(6)) {
    case 0: r = quaternion<T>::rotation(in.value<T>(-12, -4), {T(1), T(2), T(3)}); break;
    case 1: r = -quaternion<T>::rotation(in.value<T>(-12, -4), {T(3), T(-1), T(2)}); break;
    default: break;
  }
  const dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(r, in.vector<T>(-6, top));
  const T q1 = std::sqrt(dot(q.dual, q.dual));
  const T w = length(q.real.vector());
  const auto l = try_log(q);
  const bool full_turn = !(w > eps) && q.real.w < T(0);
  FUZZ_CHECK(l.has_value() == !full_turn, "try_log emptiness wrong: |w| = %g, s = %g", static_cast<double>(w),
             static_cast<double>(q.real.w));
  if (!l) {
    FUZZ_CHECK(try_log(-q).has_value(), "negated 2pi turn has no log");
    return;
  }
  FUZZ_CHECK(fuzz::finite(*l), "non-finite log");
  FUZZ_CHECK(std::fabs(l->real.w) <= T(4) * eps && std::fabs(l->dual.w) <= T(8) * eps * (T(1) + q1), "log not pure");
  const T conditioning = q.real.w < T(0) ? T(4) / std::fmax(w, eps) : T(2);
  const T tol = T(64) * eps * (T(1) + q1) * conditioning;
  FUZZ_CHECK(max_difference(exp(*l), q) <= tol, "exp(log q) off by %g (tol %g)", static_cast<double>(max_difference(exp(*l), q)),
             static_cast<double>(tol));
  FUZZ_CHECK(*try_pow(q, T(0)) == dual_quaternion<T>::identity(), "q^0 is not exactly O");
  FUZZ_CHECK(max_difference(*try_pow(q, T(1)), q) <= tol, "q^1 off");
  const T t = in.value<T>(-1, 0) * T(4);  // t ∈ (−4, 4)
  const auto p = try_pow(q, t);
  FUZZ_CHECK(p.has_value() && fuzz::finite(*p), "pow failed");
  // exp's dual part sums terms of size |t log q0|·|t log q1|: the rounding of the unit
  // conditions is ∝ (1 + |t| θ/2), and the orthogonality is judged against |t log q1| (near
  // t θ/2 = kπ, |q^t dual| can be much smaller than the terms that cancel in it).
  const T exp_size = T(1) + std::fabs(t) * length(l->real.vector());
  const T dual_size = T(1) + std::fabs(t) * std::sqrt(dot(l->dual, l->dual));
  const T norm_defect = std::fabs(std::sqrt(dot(p->real, p->real)) - T(1));
  const T orthogonality = std::fabs(dot(p->real, p->dual)) / dual_size;
  FUZZ_CHECK(norm_defect <= T(16) * eps * exp_size && orthogonality <= T(16) * eps * conditioning * exp_size,
             "q^t not unit: %g, %g (t %g, theta/2 %g, |q1| %g, s %g, |w| %g)", static_cast<double>(norm_defect),
             static_cast<double>(orthogonality), static_cast<double>(t), static_cast<double>(length(l->real.vector())),
             static_cast<double>(q1), static_cast<double>(q.real.w), static_cast<double>(w));
  // A non-unit multiple: the same log, plus log|q0| in the scalar part.
  const T scale = std::pow(T(10), in.value<T>(0, 0) * T(8) - T(4));
  const auto ls = try_log(scale * q);
  FUZZ_CHECK(ls.has_value(), "log of a scaled unit q empty");
  FUZZ_CHECK(std::fabs(ls->real.w - std::log(scale)) <= T(8) * eps * (T(1) + std::fabs(std::log(scale))), "log|q| wrong");
  // ScLERP to a second motion: unit, finite, exact start.
  const dual_quaternion<T> b = dual_quaternion<T>::from_rotation_translation(in.rotation<T>(), in.vector<T>(-6, top));
  const T u = in.value<T>(-1, 0);
  const dual_quaternion<T> s = sclerp(q, b, u < T(0) ? -u : u);
  FUZZ_CHECK(fuzz::finite(s), "sclerp not finite");
  // The bound scales with the inputs' translations, as in fuzz_interpolation: the dual part of
  // the result is a sum of terms of size |a1| and |b1| that can cancel to a much smaller |s1|,
  // so its rounding error is absolute, ∝ ε (|a1| + |b1|) (e.g. |a1| ≈ 7500, |s1| ≈ 9 in float).
  FUZZ_CHECK(unit_defect(s) <= T(64) * eps * (T(1) + max_abs(q.dual) + max_abs(b.dual)), "sclerp not unit: %g",
             static_cast<double>(unit_defect(s)));
  FUZZ_CHECK(sclerp(q, b, T(0)) == q, "sclerp(a, b, 0) != a");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
