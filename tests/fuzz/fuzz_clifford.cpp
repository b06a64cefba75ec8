// tests/fuzz/fuzz_clifford.cpp — the plane model Cl(3,0,1) and the point model with Laurent
// coefficients (Goldman, Part II) at the extremes. Invariants: no UB, no assertion inside a
// checked twin (-UNDEBUG: it aborts); rotors about axes of any size, subnormal included, are
// the rotation of the unit axis (finite, equal to the dual quaternion rotation); the models'
// try_pseudo_perspective are empty whenever perspective<T>::try_pseudo is, and engaged results
// are finite; point-model twins stay empty or finite for multivectors with arbitrary 1/ε parts;
// laurent try_inverse is empty or finite; basis_vector(i) is e_i for i in range.
#include <dualq/clifford/laurent.hpp>
#include <dualq/clifford/plane_model.hpp>
#include <dualq/clifford/point_model.hpp>
#include <dualq/perspective.hpp>

#include "fuzz_support.hpp"

namespace {

template <class C> bool finite_coefficients(const C& x) {
  for (const auto c : x.coefficients)
    if (!std::isfinite(c)) return false;
  return true;
}
template <class T> bool finite_laurent(const dualq::point_model::multivector<T>& x) {
  for (const auto& c : x.coefficients)
    for (int k = c.lowest; k <= c.highest; ++k)
      if (!std::isfinite(c.coefficient(k))) return false;
  return true;
}

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  namespace gm = dualq::plane_model;
  namespace pm = dualq::point_model;
  const T eps = epsilon<T>;

  // Rotors about an axis of any size: the rotation about the unit axis.
  const T angle = in.value<T>(-3, 1);
  const vec3<T> axis = in.extreme_vector<T>();
  const line<T> axis_line{axis, vec3<T>::zero()};
  if (finite(axis) && max_abs(axis) > T(0)) {
    const dual_quaternion<T> expected = dual_quaternion<T>::rotation(angle, axis);
    FUZZ_CHECK(finite(expected) && std::fabs(norm(expected.real) - T(1)) <= T(4) * eps, "rotation about a finite axis not unit");
    const dual_quaternion<T> from_line = gm::to_dual_quaternion(gm::rotor(angle, axis_line));
    const dual_quaternion<T> from_vector = gm::to_dual_quaternion(gm::rotor(angle, axis));
    FUZZ_CHECK(max_difference(from_line, expected) <= T(4) * eps, "plane-model rotor about a line differs");
    FUZZ_CHECK(max_difference(from_vector, expected) <= T(4) * eps, "plane-model rotor about a vector differs");
  }

  // Pseudo-perspectives: the models reject what perspective<T> rejects; results finite.
  const vec3<T> eye = in.flag() ? in.extreme_vector<T>() : in.vector<T>(-2, 1);
  const vec3<T> through = in.flag() ? in.extreme_vector<T>() : in.vector<T>(-2, 1);
  const vec3<T> normal = in.flag() ? in.extreme_vector<T>() : in.vector<T>(-1, 0);
  const vec3<T> x = in.flag() ? in.extreme_vector<T>() : in.vector<T>(-2, 1);
  const bool accepted = perspective<T>::try_pseudo(eye, through, normal).has_value();
  const auto g = gm::try_pseudo_perspective(eye, through, normal, gm::point(x));
  FUZZ_CHECK(!g || accepted, "plane model accepted what perspective<T> rejects");
  FUZZ_CHECK(!g || finite_coefficients(*g), "plane-model pseudo-perspective engaged but not finite");
  const auto p = pm::try_pseudo_perspective(eye, through, normal, pm::point(x));
  FUZZ_CHECK(!p || accepted, "point model accepted what perspective<T> rejects");
  FUZZ_CHECK(!p || finite_laurent(*p), "point-model pseudo-perspective engaged but not finite");

  // Point-model multivectors with arbitrary coefficients, 1/ε parts included.
  pm::multivector<T> a = pm::point(in.vector<T>(-2, 1)), l = pm::line(in.extreme_vector<T>(), in.extreme_vector<T>());
  for (int k = 0; k < 2; ++k) {
    const unsigned blade = in.choice(16);
    const int power = static_cast<int>(in.choice(3)) - 1;
    l[blade].set_coefficient(power, in.extreme<T>());
  }
  const auto d = pm::try_distance(a, l);
  FUZZ_CHECK_ENGAGED_FINITE(d, "point-model try_distance");
  const auto pp = pm::try_pseudo_perspective(eye, through, normal, a * a);
  FUZZ_CHECK(!pp || finite_laurent(*pp), "point-model pseudo-perspective of P*P engaged but not finite");
  const auto st = pm::try_standard_part(l);
  if (st) FUZZ_CHECK(pm::is_finite(*st), "try_standard_part engaged with an infinite part");

  // Laurent inverse: empty or finite.
  clifford::laurent<T, -1, 1> z(in.extreme<T>());
  z.set_coefficient(1, in.extreme<T>());
  const auto zi = try_inverse(z);
  if (zi)
    for (int k = -1; k <= 1; ++k) FUZZ_CHECK(std::isfinite(zi->coefficient(k)), "laurent try_inverse engaged but not finite");

  // Basis vectors in range.
  const int i = static_cast<int>(in.choice(4));
  FUZZ_CHECK(clifford::pga<T>::basis_vector(i)[1u << static_cast<unsigned>(i)] == T(1), "basis_vector(%d) is not e_%d", i, i);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
