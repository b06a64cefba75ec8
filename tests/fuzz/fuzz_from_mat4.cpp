// tests/fuzz/fuzz_from_mat4.cpp — try_from_mat4 (Goldman §1.9.2) on near-rigid and raw matrices.
// Invariants: no UB; a non-empty result is finite and unit, the input passes is_rigid, and
// to_mat4 of the result reproduces the input's rotation within the rigidity tolerance and its
// translation to rounding; an exactly rigid input (to_mat4 of a unit q̂) is never rejected and
// round-trips to ±q̂.
#include <dualq/convert.hpp>

#include "fuzz_support.hpp"

namespace {

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;
  const T tol = default_tolerance<T>;
  mat4<T> m{};
  bool exact = false;
  dual_quaternion<T> source = dual_quaternion<T>::identity();
  if (in.choice(4) == 0) {
    for (T& v : m.data) v = in.raw<T>();  // any bits, NaN and Inf included
  } else {
    // Translations up to 1e6 (float) / 1e12 (double): is_unit is relative to |q1| (finding F4
    // fixed), so large translations are valid motions.
    const int top = sizeof(T) == 4 ? 6 : 12;
    source = dual_quaternion<T>::from_rotation_translation(in.rotation<T>(), in.vector<T>(-6, top));
    m = to_mat4(source);
    const unsigned kind = in.choice(4);
    if (kind == 0) {
      exact = true;
    } else {
      // Perturb by entries of size 10^e around the tolerance: e ∈ [−12, 0].
      const int e = -12 + static_cast<int>(in.choice(13));
      for (std::size_t i = 0; i < 16; ++i)
        if (kind == 3 || i % 4 != 3 || i >= 12) m.data[i] += in.value<T>(e, e);
    }
  }
  const auto q = try_from_mat4(m);
  if (exact) {
    FUZZ_CHECK(q.has_value(), "exactly rigid matrix rejected");
    const T scale = T(1) + length(translation_part(source));
    FUZZ_CHECK(difference_up_to_sign(*q, source) <= T(64) * eps * scale, "round trip off by %g",
               static_cast<double>(difference_up_to_sign(*q, source)));
  }
  if (!q) {
    FUZZ_CHECK(!is_rigid(m), "empty for a rigid matrix");
    return;
  }
  FUZZ_CHECK(is_rigid(m), "accepted a non-rigid matrix");
  FUZZ_CHECK(fuzz::finite(*q), "non-finite result");
  FUZZ_CHECK(unit_defect(*q) <= T(16) * eps, "result not unit: %g", static_cast<double>(unit_defect(*q)));
  const mat4<T> back = to_mat4(*q);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c)
      FUZZ_CHECK(std::fabs(back(r, c) - m(r, c)) <= T(4) * tol + T(16) * eps, "rotation entry (%zu,%zu) off by %g", r, c,
                 static_cast<double>(std::fabs(back(r, c) - m(r, c))));
  for (std::size_t r = 0; r < 3; ++r) {
    const T t = m(r, 3);
    FUZZ_CHECK(std::fabs(back(r, 3) - t) <= T(64) * eps * (T(1) + std::fabs(m(0, 3)) + std::fabs(m(1, 3)) + std::fabs(m(2, 3))),
               "translation %zu off by %g", r, static_cast<double>(std::fabs(back(r, 3) - t)));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
