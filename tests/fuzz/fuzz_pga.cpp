// tests/fuzz/fuzz_pga.cpp — the motion parameters (motion_parameters.hpp) and the typed
// plane-model elements (clifford/pga.hpp).
// Invariants: no UB; every try_ of pga.hpp is empty or finite, for any bits; canonical_sign is
// idempotent, sign-blind (exactly) and leaves scal q0 ≥ 0; same_motion(q̂, −q̂); for a unit q̂,
// to_twist is finite, sign-blind, and from_twist(to_twist(q̂)) is q̂ up to sign; rotation_angle
// is in [0, 2π]; a normalized line has |v| = 1 and v·m = 0 to rounding; M M⁻¹ = 1 for a
// unit motor; log/exp and sqrt² return the motor (up to sign), the half turn included.
#include <dualq/clifford/pga.hpp>
#include <dualq/motion_parameters.hpp>

#include "fuzz_support.hpp"

namespace {

namespace pga = dualq::plane_model::typed;

template <class X>
bool finite_element(const X& x) {
  for (const auto c : x.to_multivector().coefficients)
    if (!std::isfinite(c)) return false;
  return true;
}

template <class T>
void check_raw(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  const pga::motor<T> m(in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>());
  const pga::line<T> l(in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>());
  const pga::plane<T> a(in.raw<T>(), in.raw<T>(), in.raw<T>(), in.raw<T>());
  const pga::point<T> p(dualq::point<T>{{in.raw<T>(), in.raw<T>(), in.raw<T>()}, in.raw<T>()});
  const auto engaged_finite = [](const auto& r) { return !r || finite_element(*r); };
  FUZZ_CHECK(engaged_finite(pga::try_inverse(m)), "try_inverse(motor) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_inverse(l)), "try_inverse(line) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_inverse(a)), "try_inverse(plane) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_inverse(p)), "try_inverse(point) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_normalize(m)), "try_normalize(motor) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_normalize(l)), "try_normalize(line) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_normalize(a)), "try_normalize(plane) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_normalize(p)), "try_normalize(point) engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_log(m)), "try_log engaged with a non-finite value");
  FUZZ_CHECK(engaged_finite(pga::try_sqrt(m)), "try_sqrt engaged with a non-finite value");
  const dual_quaternion<T> q = m.to_dual_quaternion();
  const auto twist = try_to_twist(q);
  if (twist && fuzz::finite(q)) FUZZ_CHECK(fuzz::finite(twist->angular) && fuzz::finite(twist->linear), "non-finite twist");
  const dual_quaternion<T> c = canonical_sign(q);
  FUZZ_CHECK(!(c.real.w < T(0)), "canonical_sign left scal q0 < 0");
  static_cast<void>(same_motion(q, c));
  static_cast<void>(rotation_angle(q));
  static_cast<void>(rotation_axis(q));
}

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  if (in.choice(4) == 0) {
    check_raw<T>(in);
    return;
  }
  const T eps = epsilon<T>;
  const int top = sizeof(T) == 4 ? 4 : 8;  // translations ≤ 1e4 / 1e8
  quaternion<T> r = in.rotation<T>();
  if (in.choice(6) == 0) r = quaternion<T>::rotation(in.value<T>(-12, -4), {T(1), T(2), T(3)});
  dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(r, in.vector<T>(-6, top));
  if (in.flag()) q = -q;
  const T q1 = std::sqrt(dot(q.dual, q.dual));
  // Sign: canonical_sign is exact, idempotent and sign-blind; same_motion sees ±q̂ as one.
  const dual_quaternion<T> c = canonical_sign(q);
  FUZZ_CHECK(c == q || c == -q, "canonical_sign is not ±q");
  FUZZ_CHECK(canonical_sign(c) == c && canonical_sign(-q) == c, "canonical_sign not idempotent or not sign-blind");
  FUZZ_CHECK(c.real.w >= T(0), "canonical_sign left scal q0 < 0");
  FUZZ_CHECK(same_motion(q, -q, T(0)), "same_motion(q, -q) is false");
  const T angle = rotation_angle(q);
  FUZZ_CHECK(angle >= T(0) && angle <= T(2) * T(3.14159274), "rotation_angle out of [0, 2pi]: %g", static_cast<double>(angle));
  FUZZ_CHECK(std::fabs(length(rotation_axis(q)) - T(1)) <= T(4) * eps, "rotation_axis not unit");
  // Twists: finite, sign-blind, and back to the motion. log of canonical_sign(q̂) has θ ≤ π,
  // where it is well conditioned; the rounding scales with the dual part.
  const auto xi = try_to_twist(q);
  FUZZ_CHECK(xi.has_value(), "try_to_twist empty for a unit q");
  FUZZ_CHECK(finite(xi->angular) && finite(xi->linear), "non-finite twist");
  FUZZ_CHECK(*xi == to_twist(-q), "to_twist depends on the sign");
  const T tol = T(256) * eps * (T(1) + q1);
  const dual_quaternion<T> back = from_twist(*xi);
  FUZZ_CHECK(difference_up_to_sign(back, q) <= tol, "from_twist(to_twist(q)) off by %g (tol %g)",
             static_cast<double>(difference_up_to_sign(back, q)), static_cast<double>(tol));
  // The typed motor: inverse, log/exp, sqrt², and the normalized line of its log.
  const pga::motor<T> m = pga::motor<T>::from_dual_quaternion(q);
  const auto inverse = pga::try_inverse(m);
  FUZZ_CHECK(inverse.has_value(), "a unit motor has no inverse");
  FUZZ_CHECK(max_difference((m * *inverse).to_dual_quaternion(), dual_quaternion<T>::identity()) <= T(64) * eps * (T(1) + q1),
             "M M^-1 != 1");
  const auto log = pga::try_log(pga::motor<T>::from_dual_quaternion(c));  // scal ≥ 0: never the 2π turn
  FUZZ_CHECK(log.has_value() && finite_element(*log), "log of a canonical unit motor failed");
  FUZZ_CHECK(difference_up_to_sign(pga::exp(*log).to_dual_quaternion(), q) <= tol, "exp(log M) != ±M");
  const auto root = pga::try_sqrt(m);
  if (root) {
    const T root_tol = T(256) * eps * (T(1) + q1) * (q.real.w < T(0) ? T(4) / std::fmax(length(q.real.vector()), eps) : T(2));
    FUZZ_CHECK(difference_up_to_sign((*root * *root).to_dual_quaternion(), q) <= root_tol, "sqrt(M)^2 != M");
  } else {
    FUZZ_CHECK(!(length(q.real.vector()) > eps) && q.real.w < T(0), "try_sqrt empty away from the turn by 2pi");
  }
  const auto n = pga::try_normalize(*log);
  if (n) {
    // One Gram–Schmidt step (m − (v·m)/|v|² v)/|v| leaves v̂·m′ at the rounding of the input
    // moment, ε|m|/|v| — large against |m′| when m is nearly parallel to v (a slide along
    // the axis of a tiny rotation).
    const vec3<T> v = n->value.direction, mo = n->value.moment;
    const T input_scale = length(log->value.moment) / length(log->value.direction);
    FUZZ_CHECK(std::fabs(length(v) - T(1)) <= T(8) * eps, "normalized line: |v| != 1");
    FUZZ_CHECK(std::fabs(dot(v, mo)) <= T(16) * eps * (T(1) + input_scale), "normalized line: v.m = %g (|m'| %g, |m|/|v| %g)",
               static_cast<double>(dot(v, mo)), static_cast<double>(length(mo)), static_cast<double>(input_scale));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
