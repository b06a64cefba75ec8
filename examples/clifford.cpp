// examples/clifford.cpp — one motion, three algebras (Goldman Part I, Part II ch. 2 and 3).
//
// The same screw motion and the same reflection applied to a point, a vector, a plane and a
// line in
//   * dual quaternions (Part I): points, vectors and planes move by q̂ X q̂†, lines by
//     q̂ L q̂* (Goldman §1.4.1); reflections are −Π X* Π and Π L̄ Π̄ (Goldman §1.4.6);
//   * the plane model Cl(3,0,1), e0² = 0 (Part II ch. 2): planes are vectors, lines
//     bivectors, points trivectors, and EVERY element moves by the one sandwich R X R̃ with the
//     motor R = φ(q̂) (φ: i, j, k ↦ −e23, −e31, −e12, ε ↦ −e0123, Goldman Part II §2.1);
//   * the point model, e0² = 1/ε (Part II ch. 3): points are vectors, lines joins of two
//     points, planes joins of three; R = χ(q̂) acts by R X R̃ and the infinitesimals are
//     discarded at the end (the standard part, Goldman Part II §3 "ε-bookkeeping").
// It also builds the line through two points (DQ join by duality; plane-model P ∨ Q; point-model
// P ∧ Q) and the line where two planes meet (DQ formula; plane-model a ∧ b; point-model meet by
// the duality D).
// Prints the results side by side and exits 0 only when the three models agree.
#include <dualq/dualq.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using vec = dualq::vec3<double>;
using dq = dualq::dual_quaternion<double>;
namespace plane_model = dualq::plane_model;
namespace point_model = dualq::point_model;

double worst = 0;  // the largest disagreement seen

std::string text(const vec& v) {
  char b[64];
  std::snprintf(b, sizeof b, "(%7.4f, %7.4f, %7.4f)", v.x, v.y, v.z);
  return b;
}
std::string text(const dualq::point<double>& p) {
  char b[80];
  std::snprintf(b, sizeof b, "%s; %.4f", text(p.weighted_position).c_str(), p.mass);
  return b;
}
std::string text(const dualq::plane<double>& p) {
  char b[80];
  std::snprintf(b, sizeof b, "%s; %7.4f", text(p.normal).c_str(), p.offset);
  return b;
}
std::string text(const dualq::line<double>& l) { return text(l.direction) + " | " + text(l.moment); }

double difference(const vec& a, const vec& b) { return dualq::max_abs(a - b); }
double difference(const dualq::point<double>& a, const dualq::point<double>& b) {
  return std::max(difference(a.weighted_position, b.weighted_position), std::fabs(a.mass - b.mass));
}
double difference(const dualq::plane<double>& a, const dualq::plane<double>& b) {
  return std::max(difference(a.normal, b.normal), std::fabs(a.offset - b.offset));
}
double difference(const dualq::line<double>& a, const dualq::line<double>& b) {
  return std::max(difference(a.direction, b.direction), difference(a.moment, b.moment));
}

template <class Element>
void row(const char* what, const Element& dq_result, const Element& plane_result, const Element& point_result) {
  const double d = std::max(difference(dq_result, plane_result), difference(dq_result, point_result));
  worst = std::max(worst, d);
  std::printf("%-22s DQ           %s\n", what, text(dq_result).c_str());
  std::printf("%-22s plane model  %s\n", "", text(plane_result).c_str());
  std::printf("%-22s point model  %s    (max difference %.1e)\n", "", text(point_result).c_str(), d);
}

}  // namespace

int main() {
  // The motion: a screw of 1.1 rad and slide 0.7 about the line through (0.5, −1, 0) along (1, 2, 2).
  const dualq::line<double> axis = dualq::line<double>::from_point_direction({0.5, -1, 0}, {1, 2, 2});
  const double angle = 1.1, slide = 0.7;
  const dq q = dq::screw(angle, slide, axis);                                             // Goldman §1.4.3
  const plane_model::multivector<double> motor = plane_model::motor(angle, slide, axis);  // φ(q̂)
  const point_model::multivector<double> rotor = point_model::motor(angle, slide, axis);  // χ(q̂)

  // The elements.
  const dualq::point<double> p = dualq::point<double>::at({1, 2, 3});
  const vec v{0, 1, -1};
  const dualq::plane<double> floor{{0, 0, 1}, -1};  // z = 1
  const dualq::line<double> l = dualq::line<double>::from_point_direction({1, 0, 0}, {0, 1, 1});

  std::printf("motion: screw θ = %.2f rad, d = %.2f about the line through (0.5, -1, 0) along (1, 2, 2)\n", angle, slide);
  std::printf("DQ  q̂ = [%.4f; %.4f, %.4f, %.4f] + ε[%.4f; %.4f, %.4f, %.4f]\n\n", q.real.w, q.real.x, q.real.y,
              q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z);

  std::printf("-- moved by the screw (DQ: transform; plane model: R X R~ on the multivector; point model: st(R X R~))\n");
  row("point (1, 2, 3)", dualq::transform(q, p), plane_model::extract_point(dualq::clifford::sandwich(motor, plane_model::embed(p))),
      point_model::extract_point(point_model::sandwich(rotor, point_model::embed(p))));
  row("vector (0, 1, -1)", dualq::transform(q, v), plane_model::extract_vector(dualq::clifford::sandwich(motor, plane_model::embed(v))),
      point_model::extract_vector(point_model::sandwich(rotor, point_model::embed(v))));
  row("plane z = 1", dualq::transform(q, floor), plane_model::extract_plane(dualq::clifford::sandwich(motor, plane_model::embed(floor))),
      point_model::extract_plane(point_model::sandwich(rotor, point_model::embed(floor))));
  row("line", dualq::transform(q, l), plane_model::extract_line(dualq::clifford::sandwich(motor, plane_model::embed(l))),
      point_model::extract_line(point_model::sandwich(rotor, point_model::embed(l))));

  // The reflection in the plane x + y = 1 (normalized by each model).
  const dualq::plane<double> mirror{{1, 1, 0}, -1};
  const plane_model::multivector<double> plane_mirror = plane_model::embed(mirror);
  const point_model::multivector<double> versor = point_model::reflector(mirror);  // N̂ + ε d̂ e0
  std::printf("\n-- reflected in the plane x + y = 1 (DQ: -Π X* Π, Π L̄ Π̄; plane model: ±a X a; point model: ±V X V)\n");
  row("point (1, 2, 3)", dualq::reflect(mirror, p), plane_model::extract_point(plane_model::reflect(plane_mirror, plane_model::embed(p))),
      point_model::extract_point(point_model::reflect(versor, point_model::embed(p))));
  row("vector (0, 1, -1)", dualq::reflect(mirror, v), plane_model::extract_vector(plane_model::reflect(plane_mirror, plane_model::embed(v))),
      point_model::extract_vector(point_model::reflect(versor, point_model::embed(v))));
  row("plane z = 1", dualq::reflect(mirror, floor), plane_model::extract_plane(plane_model::reflect(plane_mirror, plane_model::embed(floor))),
      point_model::extract_plane(point_model::reflect(versor, point_model::embed(floor))));
  row("line", dualq::reflect(mirror, l), plane_model::extract_line(plane_model::reflect(plane_mirror, plane_model::embed(l))),
      point_model::extract_line(point_model::reflect(versor, point_model::embed(l))));

  // Joins and meets: which operation is "basic" swaps between the two Clifford models.
  const dualq::point<double> r = dualq::point<double>::at({4, 0, -1});
  const dualq::plane<double> wall{{1, 0, 0}, -2};  // x = 2
  std::printf("\n-- the line through (1, 2, 3) and (4, 0, -1); the line where z = 1 meets x = 2\n");
  row("join of two points", dualq::join(p, r),
      plane_model::extract_line(plane_model::join(plane_model::embed(p), plane_model::embed(r))),   // P ∨ Q
      point_model::extract_line(point_model::join(point_model::embed(p), point_model::embed(r))));  // P ∧ Q
  row("meet of two planes", dualq::intersect(floor, wall),
      plane_model::extract_line(plane_model::intersect(plane_model::embed(floor), plane_model::embed(wall))),   // a ∧ b
      point_model::extract_line(point_model::intersect(point_model::embed(floor), point_model::embed(wall))));  // D(D∧D)

  const double tol = 64 * dualq::epsilon<double> * 8;  // a few dozen roundings on values of size ≤ 8
  const bool ok = worst < tol;
  std::printf("\nself-check (the three models agree within %.1e; worst %.1e): %s\n", tol, worst, ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
