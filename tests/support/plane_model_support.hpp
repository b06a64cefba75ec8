// tests/support/plane_model_support.hpp — what the plane-model tests share (tests/test_plane_model.cpp,
// tests/test_pga.cpp): the multivector type, its comparison, and the names they use.
#pragma once

#include <cmath>

#include <dualq/clifford/plane_model.hpp>

#include "approx.hpp"
#include "assertion_probe.hpp"
#include "random.hpp"

namespace pm = dualq::plane_model;
namespace bl = dualq::clifford::blade4;

namespace dualq::test {

/// A multivector of the plane model Cl(3,0,1).
template <class T> using mv = clifford::pga<T>;

/// Every one of the 16 coefficients of a and b within tol (∞-norm).
template <class T>
bool close_mv(const mv<T>& a, const mv<T>& b, T tol) {
  for (unsigned i = 0; i < 16; ++i)
    if (!(std::fabs(a[i] - b[i]) <= tol)) return false;
  return true;
}

}  // namespace dualq::test
