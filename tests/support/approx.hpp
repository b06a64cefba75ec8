// tests/support/approx.hpp — comparisons with an explicit absolute tolerance.
//
// Every check states its tolerance where it is used, with its reason, e.g.
//   CHECK(close(a, b, 64 * epsilon<T>));  // a dozen roundings of O(1) values
// close(a, b, tol) is true when every component differs by at most tol (∞-norm); for
// values of magnitude s > 1 the caller scales tol by s (see scaled()).
#pragma once

#include <cmath>

#include <dualq/dual_number.hpp>
#include <dualq/dual_quaternion.hpp>
#include <dualq/elements.hpp>
#include <dualq/io.hpp>
#include <dualq/matrix.hpp>
#include <dualq/quaternion.hpp>
#include <dualq/vec3.hpp>

namespace dualq::test {

template <class T> bool close(T a, T b, T tol) { return std::fabs(a - b) <= tol; }
template <class T> bool close(const vec3<T>& a, const vec3<T>& b, T tol) { return close(a.x, b.x, tol) && close(a.y, b.y, tol) && close(a.z, b.z, tol); }
template <class T> bool close(const dual_number<T>& a, const dual_number<T>& b, T tol) { return close(a.real, b.real, tol) && close(a.dual, b.dual, tol); }
template <class T> bool close(const quaternion<T>& a, const quaternion<T>& b, T tol) { return close(a.w, b.w, tol) && close(a.x, b.x, tol) && close(a.y, b.y, tol) && close(a.z, b.z, tol); }
template <class T> bool close(const dual_quaternion<T>& a, const dual_quaternion<T>& b, T tol) { return close(a.real, b.real, tol) && close(a.dual, b.dual, tol); }
template <class T> bool close(const point<T>& a, const point<T>& b, T tol) { return close(a.weighted_position, b.weighted_position, tol) && close(a.mass, b.mass, tol); }
template <class T> bool close(const plane<T>& a, const plane<T>& b, T tol) { return close(a.normal, b.normal, tol) && close(a.offset, b.offset, tol); }
template <class T> bool close(const line<T>& a, const line<T>& b, T tol) { return close(a.direction, b.direction, tol) && close(a.moment, b.moment, tol); }
template <class T, std::size_t N>
bool close(const square_matrix<T, N>& a, const square_matrix<T, N>& b, T tol) {
  for (std::size_t i = 0; i < N * N; ++i)
    if (!close(a.data[i], b.data[i], tol)) return false;
  return true;
}
/// Equal up to sign: q and −q are the same rotation / rigid motion.
template <class Q, class T> bool close_up_to_sign(const Q& a, const Q& b, T tol) { return close(a, b, tol) || close(a, -b, tol); }

/// tol scaled by the magnitude of the values compared (never below 1).
template <class T> T scaled(T tol, T magnitude) { return tol * std::fmax(T(1), std::fabs(magnitude)); }

}  // namespace dualq::test
