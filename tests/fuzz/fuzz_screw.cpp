// tests/fuzz/fuzz_screw.cpp — to_screw / try_to_screw (Goldman §1.4.3, Chasles).
// Invariants: no UB; for a unit q̂ the parameters are finite, θ ∈ [0, 2π], |u| = 1, u·m ≈ 0 (a
// Plücker line), and from_screw(to_screw(q̂)) = q̂ with the same sign; try_to_screw is empty
// exactly when is_unit is false.
#include <dualq/screw.hpp>

#include "fuzz_support.hpp"

namespace {

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;
  const T two_pi = T(6.283185307179586476925286766559005768L);
  if (in.choice(8) == 0) {
    const dual_quaternion<T> raw{in.raw_quaternion<T>(), in.raw_quaternion<T>()};
    const auto s = try_to_screw(raw);
    FUZZ_CHECK(s.has_value() == is_unit(raw), "try_to_screw emptiness disagrees with is_unit");
    return;
  }
  const int top = sizeof(T) == 4 ? 6 : 12;  // translations ≤ 1e6 / 1e12 (is_unit is relative to |q1|: finding F4 fixed)
  quaternion<T> r = in.rotation<T>();
  if (in.choice(4) == 0) r = quaternion<T>::rotation(in.value<T>(-12, -2), {T(-1), T(2), T(0.5)});
  const dual_quaternion<T> q = dual_quaternion<T>::from_rotation_translation(r, in.vector<T>(-6, top));
  const auto s = try_to_screw(q);
  FUZZ_CHECK(s.has_value(), "unit q rejected");
  FUZZ_CHECK(std::isfinite(s->angle) && std::isfinite(s->distance) && fuzz::finite(s->axis.direction) &&
                 fuzz::finite(s->axis.moment),
             "non-finite screw");
  FUZZ_CHECK(s->angle >= T(0) && s->angle <= two_pi, "angle %g out of [0, 2pi]", static_cast<double>(s->angle));
  FUZZ_CHECK(std::fabs(length(s->axis.direction) - T(1)) <= T(4) * eps, "axis not unit");
  const T m = length(s->axis.moment);
  FUZZ_CHECK(std::fabs(dot(s->axis.direction, s->axis.moment)) <= T(8) * eps * (T(1) + m), "axis not a Plücker line");
  const T q1 = std::sqrt(dot(q.dual, q.dual));
  const dual_quaternion<T> back = from_screw(*s);
  // Past θ = π (scal q0 < 0) θ ∈ (π, 2π) is stored with absolute rounding 2π ε, so sin(θ/2) =
  // |vec q0| comes back with relative error ≈ 2π ε/|vec q0| and multiplies |m| ≈ |vec q1|/|vec q0|:
  // the round trip is conditioned by π/|vec q0| there (reliability note F7).
  const T w = length(q.real.vector());
  const T conditioning = q.real.w < T(0) ? T(4) / std::fmax(w, eps) : T(2);
  FUZZ_CHECK(max_difference(back, q) <= T(32) * eps * (T(1) + q1) * conditioning, "from_screw(to_screw(q)) off by %g",
             static_cast<double>(max_difference(back, q)));
  // A perturbed, non-unit input: try_to_screw follows is_unit.
  const dual_quaternion<T> off = q + dual_quaternion<T>{in.any_quaternion<T>(-9, -1), in.any_quaternion<T>(-9, -1)};
  FUZZ_CHECK(try_to_screw(off).has_value() == is_unit(off), "try_to_screw emptiness disagrees with is_unit");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
