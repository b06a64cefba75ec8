// dualq/clifford/io.hpp — blade names and operator<< for multivectors (Goldman Part II ch. 1).
//
// Format: the non-zero terms in canonical order (by grade, then lexicographic), each as
// "coefficient blade", e.g.  2 - 1.5 e023 + 0.5 e0123 ; the zero multivector prints "0".
// Arithmetic coefficients print their sign as the joining operator; class coefficients
// (the point model's laurent values) print as "(c) e01" joined by " + ".
#pragma once

#include <ostream>
#include <string>
#include <type_traits>

#include "algebra.hpp"

namespace dualq::clifford {

/// The name of the basis blade `mask`: "1" for the scalar, otherwise "e" followed by the
/// indices ascending (first_index + bit), e.g. "e013"; indices above 9 are not expected.
template <class Metric>
[[nodiscard]] std::string blade_name(unsigned mask) {
  if (mask == 0u) return "1";
  std::string s = "e";
  for (int i = 0; i < Metric::dimension; ++i)
    if ((mask >> static_cast<unsigned>(i)) & 1u) s += static_cast<char>('0' + Metric::first_index + i);
  return s;
}

template <class S, class M>
std::ostream& operator<<(std::ostream& os, const multivector<S, M>& a) {
  constexpr auto order = canonical_blade_order<M::dimension>();
  bool first = true;
  for (unsigned mask : order) {
    const S& c = a[mask];
    if (c == S(0)) continue;
    if constexpr (std::is_arithmetic<S>::value) {
      const bool negative = c < S(0);
      if (first) os << (negative ? "-" : "");
      else os << (negative ? " - " : " + ");
      os << (negative ? -c : c);
    } else {
      if (!first) os << " + ";
      os << '(' << c << ')';
    }
    if (mask != 0u) os << ' ' << blade_name<M>(mask);
    first = false;
  }
  if (first) os << '0';
  return os;
}

}  // namespace dualq::clifford
