// tests/fuzz/fuzz_geometry.cpp — distances, dual angles and closest points of lines, planes and
// points at every scale (Goldman, §1.3). Lines, planes and mass-points are homogeneous: (v, m),
// (N; d) and (p; w) scaled by any λ ≠ 0 are the same elements, so every distance must be the
// same for the scaled copies. The copies are scaled by exact powers of two 2ᵏ with k over the
// whole exponent range (tiny directions with |v|² subnormal, normals of subnormal length, huge
// coordinates). Invariants: no UB, no assertion; an engaged try_ result is finite; a finite
// nonzero scaled copy gives an engaged result equal to the unscaled one to rounding; on
// arbitrary extreme inputs the twins are empty or finite. Dual numbers: try_inverse and
// try_atan2 empty or finite.
#include <dualq/geometry.hpp>

#include "fuzz_support.hpp"

namespace {

/// 2ᵏ x with k chosen from the fuzzer so that the largest |component| ends up anywhere between
/// 2^(e_min + digits) (the smaller components keep their digits relative to it) and 2^(e_max − 4).
template <class T>
int power_for(dualq::fuzz::byte_reader& in, T largest) {
  using limits = std::numeric_limits<T>;
  const int e = std::ilogb(largest);
  const int lo = limits::min_exponent + limits::digits - e, hi = limits::max_exponent - 4 - e;
  return lo + static_cast<int>(in.choice(255) * static_cast<unsigned>(hi - lo) / 254U);
}
template <class T> dualq::vec3<T> scaled(const dualq::vec3<T>& v, int k) { return {std::scalbn(v.x, k), std::scalbn(v.y, k), std::scalbn(v.z, k)}; }

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  const T eps = epsilon<T>;
  // Ordinary elements of size ≤ 10: two lines, a point, a plane.
  const vec3<T> pa = in.vector<T>(-2, 1), pb = in.vector<T>(-2, 1), x = in.vector<T>(-2, 1);
  const vec3<T> da = in.vector<T>(-1, 0), db = in.choice(4) == 0 ? da : in.vector<T>(-1, 0);  // sometimes parallel
  const line<T> la = line<T>::from_point_direction(pa, da), lb = line<T>::from_point_direction(pb, db);
  const plane<T> s = plane<T>::from_point_normal(pb, in.vector<T>(-1, 0));
  if (!(length(da) > T(0.1)) || !(length(db) > T(0.1)) || !(length(s.normal) > T(0.1))) return;
  const int ka = power_for(in, std::fmax(max_abs(la.direction), max_abs(la.moment)));
  const int kb = power_for(in, std::fmax(max_abs(lb.direction), max_abs(lb.moment)));
  const int ks = power_for(in, std::fmax(max_abs(s.normal), std::fabs(s.offset)));
  const line<T> sa{scaled(la.direction, ka), scaled(la.moment, ka)}, sb{scaled(lb.direction, kb), scaled(lb.moment, kb)};
  const plane<T> ss{scaled(s.normal, ks), std::scalbn(s.offset, ks)};
  const T size = T(1) + max_abs(pa) + max_abs(pb) + max_abs(x);
  const T tol = T(256) * eps * size * size;  // a few products of coordinates of size ≤ size

  const auto d = try_distance(la, lb), d2 = try_distance(sa, sb);
  FUZZ_CHECK_ENGAGED_FINITE(d2, "try_distance(line, line)");
  FUZZ_CHECK(d && d2, "line distance empty for finite nonzero lines");
  // Near the parallel cut the two branches agree only to O(√ε size): compare away from it.
  const T sine = length(cross(normalize(da), normalize(db)));
  if (sine > T(4) * default_tolerance<T> || sine == T(0))
    FUZZ_CHECK(std::fabs(*d - *d2) <= tol / std::fmax(sine, T(1e-2)), "line distance changed by scaling: %g vs %g", static_cast<double>(*d), static_cast<double>(*d2));
  const auto angle = try_dual_angle(la, lb), angle2 = try_dual_angle(sa, sb);
  FUZZ_CHECK_ENGAGED_FINITE(angle2, "try_dual_angle");
  if (sine > T(4) * default_tolerance<T>) {
    FUZZ_CHECK(angle && angle2, "dual angle empty for non-parallel lines");
    FUZZ_CHECK(std::fabs(angle->real - angle2->real) <= T(16) * eps && std::fabs(angle->dual - angle2->dual) <= tol / sine,
               "dual angle changed by scaling");
  }
  const auto c = try_closest_point_to_origin(la), c2 = try_closest_point_to_origin(sa);
  FUZZ_CHECK_ENGAGED_FINITE(c2, "try_closest_point_to_origin");
  FUZZ_CHECK(c && c2 && max_abs(affine(*c) - affine(*c2)) <= tol, "closest point changed by scaling");
  const auto pl = try_distance(point<T>::at(x), la), pl2 = try_distance(point<T>::at(x), sa);
  FUZZ_CHECK_ENGAGED_FINITE(pl2, "try_distance(point, line)");
  FUZZ_CHECK(pl && pl2 && std::fabs(*pl - *pl2) <= tol, "point-line distance changed by scaling: %g vs %g", static_cast<double>(*pl), static_cast<double>(*pl2));
  const auto ps = try_distance(point<T>::at(x), s), ps2 = try_distance(point<T>::at(x), ss);
  FUZZ_CHECK_ENGAGED_FINITE(ps2, "try_distance(point, plane)");
  FUZZ_CHECK(ps && ps2 && std::fabs(*ps - *ps2) <= tol, "point-plane distance changed by scaling: %g vs %g", static_cast<double>(*ps), static_cast<double>(*ps2));
  const auto u = try_normalize(sa);
  FUZZ_CHECK(u && std::fabs(length(u->direction) - T(1)) <= T(4) * eps, "unit line of a scaled line");

  // Arbitrary extreme inputs: empty or finite, never asserting.
  const line<T> wild_a{in.extreme_vector<T>(), in.extreme_vector<T>()}, wild_b{in.extreme_vector<T>(), in.extreme_vector<T>()};
  const point<T> wild_x{in.extreme_vector<T>(), in.extreme<T>()};
  const plane<T> wild_s{in.extreme_vector<T>(), in.extreme<T>()};
  const auto w1 = try_distance(wild_a, wild_b);
  FUZZ_CHECK_ENGAGED_FINITE(w1, "try_distance(line, line) of extreme lines");
  const auto w2 = try_dual_angle(wild_a, wild_b);
  FUZZ_CHECK_ENGAGED_FINITE(w2, "try_dual_angle of extreme lines");
  const auto w3 = try_closest_point_to_origin(wild_a);
  FUZZ_CHECK_ENGAGED_FINITE(w3, "try_closest_point_to_origin of an extreme line");
  const auto w4 = try_distance(wild_x, wild_a);
  FUZZ_CHECK_ENGAGED_FINITE(w4, "try_distance(point, line) of extreme inputs");
  const auto w5 = try_distance(wild_x, wild_s);
  FUZZ_CHECK_ENGAGED_FINITE(w5, "try_distance(point, plane) of extreme inputs");
  const auto w6 = try_normalize(wild_a);
  FUZZ_CHECK_ENGAGED_FINITE(w6, "try_normalize of an extreme line");
  const auto w7 = try_normalize(wild_s);
  FUZZ_CHECK_ENGAGED_FINITE(w7, "try_normalize(plane) of an extreme plane");
  const auto w8 = try_distance(wild_x, point<T>{in.extreme_vector<T>(), in.extreme<T>()});
  if (finite(wild_x)) FUZZ_CHECK_ENGAGED_FINITE(w8, "try_distance(point, point) of extreme points");

  // Dual numbers.
  const dual_number<T> a{in.extreme<T>(), in.extreme<T>()}, b{in.extreme<T>(), in.extreme<T>()};
  const auto inv = try_inverse(a);
  FUZZ_CHECK_ENGAGED_FINITE(inv, "dual number try_inverse");
  const auto at = try_atan2(a, b);
  FUZZ_CHECK_ENGAGED_FINITE(at, "dual number try_atan2");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
