// dualq/io.hpp — operator<< for every dualq type, for logs and test failure messages.
//
// Formats, chosen to read like the math:
//   vec3        (x, y, z)
//   dual_number a + bε
//   quaternion  [w; x, y, z]           scalar first
//   dual_quat   [w; x, y, z] + ε[w; x, y, z]
//   point       point(p; m)    plane plane(N; d)    line line(v | m)
//   matrices    one row per line
//   screw       screw(θ = a, d = b, axis line(v | m))
//   multivector the non-zero terms, e.g. 2 - 1.5 e023 + 0.5 e0123   (clifford/io.hpp)
#pragma once

#include <ostream>

#include "dual_number.hpp"
#include "dual_quaternion.hpp"
#include "elements.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "screw.hpp"
#include "vec3.hpp"
#include "clifford/io.hpp"

namespace dualq {

template <class T> std::ostream& operator<<(std::ostream& os, const vec3<T>& v) { return os << '(' << v.x << ", " << v.y << ", " << v.z << ')'; }
template <class T> std::ostream& operator<<(std::ostream& os, const dual_number<T>& d) { return os << d.real << (d.dual < T(0) ? " - " : " + ") << (d.dual < T(0) ? -d.dual : d.dual) << "ε"; }
template <class T> std::ostream& operator<<(std::ostream& os, const quaternion<T>& q) { return os << '[' << q.w << "; " << q.x << ", " << q.y << ", " << q.z << ']'; }
template <class T> std::ostream& operator<<(std::ostream& os, const dual_quaternion<T>& q) { return os << q.real << " + ε" << q.dual; }
template <class T> std::ostream& operator<<(std::ostream& os, const point<T>& p) { return os << "point(" << p.weighted_position << "; " << p.mass << ')'; }
template <class T> std::ostream& operator<<(std::ostream& os, const plane<T>& p) { return os << "plane(" << p.normal << "; " << p.offset << ')'; }
template <class T> std::ostream& operator<<(std::ostream& os, const line<T>& l) { return os << "line(" << l.direction << " | " << l.moment << ')'; }
template <class T> std::ostream& operator<<(std::ostream& os, const screw_parameters<T>& s) { return os << "screw(θ = " << s.angle << ", d = " << s.distance << ", axis " << s.axis << ')'; }
template <class T, std::size_t N>
std::ostream& operator<<(std::ostream& os, const square_matrix<T, N>& m) {
  for (std::size_t r = 0; r < N; ++r) {
    os << (r == 0 ? "[[" : " [");
    for (std::size_t c = 0; c < N; ++c) os << m(r, c) << (c + 1 < N ? ", " : "");
    os << (r + 1 < N ? "]\n" : "]]");
  }
  return os;
}

}  // namespace dualq
