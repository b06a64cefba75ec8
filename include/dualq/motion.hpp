// dualq/motion.hpp — rigid motions acting on points, vectors, planes and lines; reflections;
// rigid motions as linear isometries of R⁸ (Goldman §1.4, 1.5.1).
//
// The motions themselves are built by dual_quaternion<T>: identity(), translation(t),
// rotation(angle, axis), rotation(angle, line), screw(angle, distance, line),
// from_rotation_translation(r, t). Their screw parameters (Chasles: to_screw, from_screw,
// screw_parameters) come from screw.hpp, included here. This header applies them.
//
//   element            dual quaternion   motion by q̂ (Goldman §1.4.1)   reflection in Π (Goldman §1.4.6)
//   point (p; m)       m O + ε p         q̂ X q̂†                     −Π X* Π
//   vector v           ε v               q̂ X q̂†                     −Π X* Π
//   plane (N; d)       N + ε d O         q̂ X q̂†                     −Π X* Π
//   line (v, m)        v + ε m           q̂ L q̂*                     Π L̄ Π̄
//
// transform(q, x) and reflect(plane, x) pick the sandwich from the type of x and evaluate it
// by a closed form; transform_by_sandwich / reflect_by_sandwich evaluate the literal dual
// quaternion products, so tests hold each closed form against its sandwich.
//
// Composition reads as the book writes it: transform(b * a, x) applies a first, then b.
#pragma once

#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "dual_quaternion.hpp"
#include "elements.hpp"
#include "geometry.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "screw.hpp"
#include "vec3.hpp"

namespace dualq {

namespace detail {
/// q v q* for any quaternion q = s O + w (not only unit ones):
///   q v q* = |q|² v + 2 w × (w × v + s v)   (= |q|² R v, R the rotation of q/|q|)
template <class T>
[[nodiscard]] constexpr vec3<T> conjugate_vector(const quaternion<T>& q, const vec3<T>& v) noexcept {
  const vec3<T> w = q.vector();
  return norm_squared(q) * v + T(2) * cross(w, cross(w, v) + q.w * v);
}
/// The 3x3 matrix of v ↦ q v q* for any quaternion q = (w, x, y, z): to_mat3(q) with
/// |q|² in place of 1 on the diagonal, so that it is exact for non-unit q as well.
template <class T>
[[nodiscard]] constexpr mat3<T> conjugation_matrix(const quaternion<T>& q) noexcept {
  const T w = q.w, x = q.x, y = q.y, z = q.z;
  const T ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  mat3<T> m{};
  // clang-format off
  m(0, 0) = ww + xx - yy - zz;   m(0, 1) = T(2) * (x * y - w * z); m(0, 2) = T(2) * (x * z + w * y);
  m(1, 0) = T(2) * (x * y + w * z); m(1, 1) = ww - xx + yy - zz;   m(1, 2) = T(2) * (y * z - w * x);
  m(2, 0) = T(2) * (x * z - w * y); m(2, 1) = T(2) * (y * z + w * x); m(2, 2) = ww - xx - yy + zz;
  // clang-format on
  return m;
}
}  // namespace detail

// ---- applying a motion: closed forms (Goldman §1.4.1, 1.4.4, 1.4.5) ----------------------------

/// The mass-point (p; m) moved by q̂, X ↦ q̂ X q̂† with X = m O + ε p (Goldman §1.4.1):
///   (p; m) ↦ (q0 p q0* + m t; |q0|² m),   t = 2 vec(q1 q0*)
/// For a unit q̂ this is the book's vector form (R p + m t; m): the point p/m goes to
/// R p/m + t, and a point at infinity (m = 0, a direction) is only rotated.
/// Any q̂ is allowed: the closed form equals the sandwich for every q̂, so a non-unit q̂
/// moves points projectively exactly as normalize(q̂) does, with the mass scaled by |q0|²
/// (Goldman §1.5.2, Appendix A). For a unit q̂ the mass is m|q0|² = m up to rounding.
template <class T>
[[nodiscard]] constexpr point<T> transform(const dual_quaternion<T>& q, const point<T>& x) noexcept {
  return {detail::conjugate_vector(q.real, x.weighted_position) + x.mass * translation_part(q),
          norm_squared(q.real) * x.mass};
}

/// The vector v moved by q̂, ε v ↦ q̂ (ε v) q̂† = ε q0 v q0* (Goldman §1.4.1): R v for a unit q̂
/// (translations do not move vectors). For any q̂ the result is |q0|² R v, exactly the
/// sandwich.
template <class T>
[[nodiscard]] constexpr vec3<T> transform(const dual_quaternion<T>& q, const vec3<T>& v) noexcept {
  return detail::conjugate_vector(q.real, v);
}

/// The plane (N; d) moved by q̂, Π ↦ q̂ Π q̂† with Π = N + ε d (Goldman §1.4.1, 1.4.4):
///   (N; d) ↦ (q0 N q0*; |q0|² d − 2 N · vec(q0* q1))
/// For a unit q̂ this is the book's vector form (R N; d − (R N)·t), i.e. M^{−T} (N; d)
/// for the 4x4 matrix M of the motion; the moved plane contains the moved points. For a
/// non-unit q̂ the result is |q0|² times the plane moved by normalize(q̂) — the same plane,
/// exactly the sandwich (Goldman §1.5.2).
template <class T>
[[nodiscard]] constexpr plane<T> transform(const dual_quaternion<T>& q, const plane<T>& x) noexcept {
  return {detail::conjugate_vector(q.real, x.normal),
          norm_squared(q.real) * x.offset -
              T(2) * dot(x.normal, (conjugate(q.real) * q.dual).vector())};
}

/// The line (v, m) moved by q̂, L ↦ q̂ L q̂* with L = v + ε m (Goldman §1.4.1, 1.4.5):
///   (v, m) ↦ (q0 v q0*, q0 m q0* + 2 vec(q1 v q0*))
/// which for a unit q̂ is the book's vector form (R v, R m + t × R v), i.e. the 6x6 Plücker
/// matrix [[R, 0], [[t]× R, R]]. The moved line contains the moved points.
/// Precondition: q̂ is unit (is_unit, asserted in debug builds: a non-unit q̂ does not even
/// give a Plücker line, v·m ≠ 0 — renormalize first, Goldman §1.5.2). If the handler returns,
/// the result is the sandwich q̂ L q̂* of the non-unit q̂ (finite, not a motion of the line).
template <class T>
[[nodiscard]] line<T> transform(const dual_quaternion<T>& q, const line<T>& x) noexcept {
  DUALQ_ASSERT(is_unit(q), "transform(line): the dual quaternion is not unit; normalize it first");
  return {detail::conjugate_vector(q.real, x.direction),
          detail::conjugate_vector(q.real, x.moment) +
              T(2) * (q.dual * quaternion<T>::pure(x.direction) * conjugate(q.real)).vector()};
}

// ---- applying a motion: the literal sandwiches (Goldman §1.4.1) --------------------------------

namespace detail {
/// Whether Element is one of the elements a motion moves: point, vec3, plane or line of T.
template <class T, class Element>
struct is_motion_element
    : std::integral_constant<bool, std::is_same<Element, point<T>>::value ||
                                       std::is_same<Element, vec3<T>>::value ||
                                       std::is_same<Element, plane<T>>::value ||
                                       std::is_same<Element, line<T>>::value> {};

/// The element of x's type read off a dual quaternion: extract_point, extract_vector,
/// extract_plane or extract_line (geometry.hpp).
template <class T> [[nodiscard]] constexpr point<T> extract_like(const point<T>&, const dual_quaternion<T>& q) noexcept { return extract_point(q); }
template <class T> [[nodiscard]] constexpr vec3<T> extract_like(const vec3<T>&, const dual_quaternion<T>& q) noexcept { return extract_vector(q); }
template <class T> [[nodiscard]] constexpr plane<T> extract_like(const plane<T>&, const dual_quaternion<T>& q) noexcept { return extract_plane(q); }
template <class T> [[nodiscard]] constexpr line<T> extract_like(const line<T>&, const dual_quaternion<T>& q) noexcept { return extract_line(q); }
/// The right factor of the sandwich that moves x (Goldman §1.4.1): q̂† for points, vectors and
/// planes, q̂* for lines.
template <class T, class Element>
[[nodiscard]] constexpr dual_quaternion<T> sandwich_conjugate(const dual_quaternion<T>& q, const Element&) noexcept { return combined_conjugate(q); }
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> sandwich_conjugate(const dual_quaternion<T>& q, const line<T>&) noexcept { return quaternion_conjugate(q); }
}  // namespace detail

/// The sandwich evaluated as dual quaternion products: extract(q̂ X q̂†) for a point
/// X = m O + ε p, a vector ε v and a plane N + ε d, extract(q̂ L q̂*) for a line L = v + ε m.
/// Equal to transform(q, x) for every q̂ (the reference the closed forms are tested against).
/// No precondition: this is the literal formula, for any q̂ (it yields a Plücker line only
/// for a unit q̂, Goldman §1.5.2).
template <class T, class Element,
          class = std::enable_if_t<detail::is_motion_element<T, Element>::value>>
[[nodiscard]] constexpr Element transform_by_sandwich(const dual_quaternion<T>& q, const Element& x) noexcept {
  return detail::extract_like(x, q * embed(x) * detail::sandwich_conjugate(q, x));
}

// ---- applying a motion to many elements ---------------------------------------------------

/// The motion of positions p ↦ S p + t as a 3x4 affine matrix [S | t] (S row-major here: row
/// r is rotation[r]), built once from q̂: S is the matrix of v ↦ q0 v q0* (rot(q0) for a unit q̂,
/// Goldman §1.2.1; |q0|² rot(q0/|q0|) otherwise, exactly the sandwich) and t = 2 vec(q1 q0*)
/// (Goldman §1.4.1). Applying it costs 9 mul + 9 add per point against 18 mul + 15 add for
/// the closed form (Goldman §1.9.1). The one kernel of every array form: the range transform
/// of points and vectors below and transform_points(q, in, out, count) (batch.hpp).
template <class T>
struct affine_motion {
  T rotation[3][3];
  vec3<T> translation;

  /// [S | 2 vec(q1 q0*)] with S = conjugation matrix of q0 (rot(q0) for a unit q̂).
  [[nodiscard]] static constexpr affine_motion from(const dual_quaternion<T>& q) noexcept {
    const mat3<T> s = detail::conjugation_matrix(q.real);
    affine_motion a{};
    for (std::size_t row = 0; row < 3; ++row)
      for (std::size_t col = 0; col < 3; ++col) a.rotation[row][col] = s(row, col);
    a.translation = translation_part(q);
    return a;
  }
  /// Row `row` of S v for v = (x, y, z), where V is T or a vector of T holding one coordinate
  /// per lane (transform_points' packed points, batch.hpp): the one expression behind rotate
  /// and apply, so every form gets the same bits.
  template <class V>
  [[nodiscard]] constexpr V rotated_row(std::size_t row, const V& x, const V& y, const V& z) const noexcept {
    return rotation[row][0] * x + rotation[row][1] * y + rotation[row][2] * z;
  }
  /// S v: the vector v moved (translations do not move vectors).
  [[nodiscard]] constexpr vec3<T> rotate(const vec3<T>& v) const noexcept {
    return {rotated_row(0, v.x, v.y, v.z), rotated_row(1, v.x, v.y, v.z), rotated_row(2, v.x, v.y, v.z)};
  }
  /// S p + t: the position p moved (R p + t for a unit q̂).
  [[nodiscard]] constexpr vec3<T> apply(const vec3<T>& p) const noexcept { return rotate(p) + translation; }
};

namespace detail {
/// A motion prepared for a batch of one element type: by default one transform per element.
template <class T, class Element>
struct batch_motion {
  dual_quaternion<T> q;
  explicit batch_motion(const dual_quaternion<T>& motion) noexcept : q(motion) {}
  [[nodiscard]] Element operator()(const Element& x) const noexcept { return transform(q, x); }
};
/// Points: q̂ converted once to its affine_motion [S | t] and |q0|²; then each point costs
/// 12 multiplications: (S p + m t; |q0|² m).
template <class T>
struct batch_motion<T, point<T>> {
  affine_motion<T> a;
  T mass_scale;
  explicit batch_motion(const dual_quaternion<T>& q) noexcept
      : a(affine_motion<T>::from(q)), mass_scale(norm_squared(q.real)) {}
  [[nodiscard]] point<T> operator()(const point<T>& x) const noexcept {
    return {a.rotate(x.weighted_position) + x.mass * a.translation, mass_scale * x.mass};
  }
};
/// Vectors: q̂ converted once to its affine_motion; each vector is S v.
template <class T>
struct batch_motion<T, vec3<T>> {
  affine_motion<T> a;
  explicit batch_motion(const dual_quaternion<T>& q) noexcept : a(affine_motion<T>::from(q)) {}
  [[nodiscard]] vec3<T> operator()(const vec3<T>& v) const noexcept { return a.rotate(v); }
};

template <class Iterator>
using iterator_element = std::remove_cv_t<typename std::iterator_traits<Iterator>::value_type>;
template <class Range>
using range_element = std::remove_cv_t<std::remove_reference_t<decltype(*std::begin(std::declval<Range&>()))>>;
}  // namespace detail

/// Moves every element of [first, last) by q̂ and writes the results to out, like
/// std::transform: *out++ = transform(q, *first++). Returns the end of the output.
/// The element type (point, vec3, plane or line of T) is the iterators' value type. Points
/// and vectors convert q̂ once to its affine_motion (and |q0|²), which gives the same values
/// as the single-element transform up to rounding. out may equal first (in place).
/// Preconditions: as the single-element transform (unit q̂ for lines, asserted per line);
/// out has room for last − first elements.
template <class T, class InputIterator, class OutputIterator,
          class Element = detail::iterator_element<InputIterator>,
          class = std::enable_if_t<detail::is_motion_element<T, Element>::value>>
OutputIterator transform(const dual_quaternion<T>& q, InputIterator first, InputIterator last,
                         OutputIterator out) {
  const detail::batch_motion<T, Element> motion(q);
  for (; first != last; ++first, ++out) *out = motion(*first);
  return out;
}

/// Moves every element of the range `points_in` (a std::vector, std::array, C array, ...
/// of point, vec3, plane or line of T) by q̂ into the range `points_out`, element by element:
/// points_out[i] = transform(q, points_in[i]). Uses the iterator form above.
/// Precondition: std::size(points_out) ≥ std::size(points_in) (asserted; if the handler
/// returns, only the first std::size(points_out) elements are moved).
template <class T, class InputRange, class OutputRange,
          class Element = detail::range_element<const InputRange>,
          class = std::enable_if_t<detail::is_motion_element<T, Element>::value>,
          class = decltype(std::size(std::declval<const OutputRange&>()))>
void transform(const dual_quaternion<T>& q, const InputRange& points_in, OutputRange&& points_out) {
  const std::size_t count_in = static_cast<std::size_t>(std::size(points_in));
  const std::size_t count_out = static_cast<std::size_t>(std::size(points_out));
  DUALQ_ASSERT(count_out >= count_in, "transform(q, in, out): output range is shorter than input range");
  const std::size_t count = count_in < count_out ? count_in : count_out;
  auto first = std::begin(points_in);
  transform(q, first, std::next(first, static_cast<std::ptrdiff_t>(count)), std::begin(points_out));
}

// ---- reflections (Goldman §1.4.6) -------------------------------------------------------------
// The mirror plane Π = N + ε d is scaled to |N| = 1 first; a plane with N = 0 (the plane at
// infinity, or no plane) has no reflection: reflect asserts, try_reflect returns empty.
// With H = I − 2 N Nᵀ the mirror is the 4x4 matrix [[H, −2 d N], [0, 1]] (Householder).

/// The mirror image of the mass-point (p; m) in the plane Π (Goldman §1.4.6):
///   X ↦ −Π X* Π,  i.e.  (p; m) ↦ (p − 2 (N·p + d m) N; m)   (|N| = 1; the mass is kept)
/// or empty when Π has a zero (or non-finite) normal.
template <class T>
[[nodiscard]] std::optional<point<T>> try_reflect(const plane<T>& mirror, const point<T>& x) noexcept {
  const auto u = try_normalize(mirror);
  if (!u) return std::nullopt;
  return point<T>{x.weighted_position - (T(2) * (dot(u->normal, x.weighted_position) + u->offset * x.mass)) * u->normal,
                  x.mass};
}
/// The mirror image of the vector v in the plane Π: −Π (ε v)* Π = ε (v − 2 (N·v) N), or
/// empty when Π has a zero normal. Only the orientation of Π matters, not its offset.
template <class T>
[[nodiscard]] std::optional<vec3<T>> try_reflect(const plane<T>& mirror, const vec3<T>& v) noexcept {
  const auto u = try_normalize(mirror);
  if (!u) return std::nullopt;
  return v - (T(2) * dot(u->normal, v)) * u->normal;
}
/// The mirror image of the plane (N′; d′) in the plane Π (Goldman §1.4.6):
///   X ↦ −Π X* Π,  i.e.  (N′; d′) ↦ (N′ − 2 (N·N′) N; d′ − 2 d (N·N′))
/// (the mirrored normal; the image contains the mirrored points), or empty when Π has a
/// zero normal.
template <class T>
[[nodiscard]] std::optional<plane<T>> try_reflect(const plane<T>& mirror, const plane<T>& x) noexcept {
  const auto u = try_normalize(mirror);
  if (!u) return std::nullopt;
  const T c = T(2) * dot(u->normal, x.normal);
  return plane<T>{x.normal - c * u->normal, x.offset - c * u->offset};
}
/// The mirror image of the line (v, m) in the plane Π (Goldman §1.4.6):
///   L ↦ Π L̄ Π̄,  i.e.  (v, m) ↦ (H v, −H m − 2 d N × v),  H = I − 2 N Nᵀ
/// (the mirrored direction, and the moment of the mirrored line), or empty when Π has a
/// zero normal.
template <class T>
[[nodiscard]] std::optional<line<T>> try_reflect(const plane<T>& mirror, const line<T>& x) noexcept {
  const auto u = try_normalize(mirror);
  if (!u) return std::nullopt;
  const vec3<T>& n = u->normal;
  const vec3<T> direction = x.direction - (T(2) * dot(n, x.direction)) * n;
  const vec3<T> mirrored_moment = x.moment - (T(2) * dot(n, x.moment)) * n;
  return line<T>{direction, -mirrored_moment - (T(2) * u->offset) * cross(n, x.direction)};
}

/// The mirror image of x (point, vec3, plane or line) in the plane `mirror` (Goldman §1.4.6),
/// by the closed forms of try_reflect. Reflections are involutions and reverse orientation.
/// Precondition: mirror.normal ≠ 0 (asserted; if the handler returns, x is returned unchanged).
template <class T, class Element,
          class = std::enable_if_t<detail::is_motion_element<T, Element>::value>>
[[nodiscard]] Element reflect(const plane<T>& mirror, const Element& x) noexcept {
  return detail::asserted_value(try_reflect(mirror, x), x, "reflect: the mirror plane has a zero normal");
}

namespace detail {
/// The reflection sandwiches in the unit plane p (Goldman §1.4.6): −p X* p for points, vectors
/// and planes, p L̄ p̄ for lines, as dual quaternion products.
template <class T, class Element>
[[nodiscard]] Element reflection_sandwich(const dual_quaternion<T>& p, const Element& x) noexcept { return extract_like(x, -(p * quaternion_conjugate(embed(x)) * p)); }
template <class T>
[[nodiscard]] line<T> reflection_sandwich(const dual_quaternion<T>& p, const line<T>& x) noexcept { return extract_line(p * dual_conjugate(embed(x)) * dual_conjugate(p)); }
}  // namespace detail

/// The reflection sandwiches evaluated as dual quaternion products with the unit plane
/// Π = N/|N| + ε d/|N| (Goldman §1.4.6): −Π X* Π for points, vectors and planes, Π L̄ Π̄ for
/// lines. Equal to reflect(mirror, x); the reference its closed forms are tested against.
/// Precondition: mirror.normal ≠ 0 (asserted; if the handler returns, x is returned unchanged).
template <class T, class Element,
          class = std::enable_if_t<detail::is_motion_element<T, Element>::value>>
[[nodiscard]] Element reflect_by_sandwich(const plane<T>& mirror, const Element& x) noexcept {
  const auto u = try_normalize(mirror);
  DUALQ_ASSERT(u.has_value(), "reflect_by_sandwich: the mirror plane has a zero normal");
  return u ? detail::reflection_sandwich(embed(*u), x) : x;
}

/// The rigid motion "reflect in `first`, then in `second`" (Goldman §1.4.6):
///   q̂ = Π2 Π1*   (Π1, Π2 scaled to unit normals; q̂ is unit and acts by q̂ X q̂†, q̂ L q̂*)
/// so that transform(q̂, x) = reflect(second, reflect(first, x)). Intersecting planes give
/// the rotation about their line of intersection by twice the dihedral angle from N1 to
/// N2; parallel planes with the same normal N give the translation by 2 (d1 − d2) N.
/// Empty when either plane has a zero (or non-finite) normal.
template <class T>
[[nodiscard]] std::optional<dual_quaternion<T>> try_reflection_composition(const plane<T>& first,
                                                                           const plane<T>& second) noexcept {
  const auto u1 = try_normalize(first);
  const auto u2 = try_normalize(second);
  if (!u1 || !u2) return std::nullopt;
  return embed(*u2) * quaternion_conjugate(embed(*u1));
}
/// q̂ = Π2 Π1*, the motion "reflect in `first`, then in `second`" (see
/// try_reflection_composition). Precondition: both normals ≠ 0 (asserted; yields the
/// identity if the handler returns).
template <class T>
[[nodiscard]] dual_quaternion<T> reflection_composition(const plane<T>& first, const plane<T>& second) noexcept {
  return detail::asserted_value(try_reflection_composition(first, second), dual_quaternion<T>::identity(), "reflection_composition: a mirror plane has a zero normal");
}

// ---- eight dimensions (Goldman §1.2.1, 1.5.1) -------------------------------------------------
// A dual quaternion x̂ = x0 + ε x1 is the 8-vector (x0.w, x0.x, x0.y, x0.z, x1.w, x1.x,
// x1.y, x1.z) — the basis (q0 | q1). The dual dot product is x·y = xᵀ G y + (xᵀ J y) ε with
// G = diag(I4, 0) and J = [[0, I4], [I4, 0]]. For a unit q̂ the matrices below satisfy
// MᵀGM = G, MᵀJM = J and det M = 1 (they are the "rotations in 8 dimensions": orthogonal
// over the dual numbers, in SO(4,4)); they are not Euclidean-orthogonal when q̂ translates,
// and a translation is a shear (M − I ≠ 0, (M − I)² = 0).

/// L(q), the 4x4 matrix of x ↦ q x on (w, x, y, z) (Goldman §1.2.1):
///   [[m, −a, −b, −c], [a, m, −c, b], [b, c, m, −a], [c, −b, a, m]],  q = (m, a, b, c)
template <class T>
[[nodiscard]] constexpr mat4<T> left_matrix(const quaternion<T>& q) noexcept {
  const T m = q.w, a = q.x, b = q.y, c = q.z;
  mat4<T> r{};
  // clang-format off
  r(0, 0) = m; r(0, 1) = -a; r(0, 2) = -b; r(0, 3) = -c;
  r(1, 0) = a; r(1, 1) = m;  r(1, 2) = -c; r(1, 3) = b;
  r(2, 0) = b; r(2, 1) = c;  r(2, 2) = m;  r(2, 3) = -a;
  r(3, 0) = c; r(3, 1) = -b; r(3, 2) = a;  r(3, 3) = m;
  // clang-format on
  return r;
}
/// R(q), the 4x4 matrix of x ↦ x q on (w, x, y, z) (Goldman §1.2.1):
///   [[m, −a, −b, −c], [a, m, c, −b], [b, −c, m, a], [c, b, −a, m]],  q = (m, a, b, c)
template <class T>
[[nodiscard]] constexpr mat4<T> right_matrix(const quaternion<T>& q) noexcept {
  const T m = q.w, a = q.x, b = q.y, c = q.z;
  mat4<T> r{};
  // clang-format off
  r(0, 0) = m; r(0, 1) = -a; r(0, 2) = -b; r(0, 3) = -c;
  r(1, 0) = a; r(1, 1) = m;  r(1, 2) = c;  r(1, 3) = -b;
  r(2, 0) = b; r(2, 1) = -c; r(2, 2) = m;  r(2, 3) = a;
  r(3, 0) = c; r(3, 1) = b;  r(3, 2) = -a; r(3, 3) = m;
  // clang-format on
  return r;
}

namespace detail {
/// L8(q̂) R8(p̂) from its 4x4 blocks: [[L0 P0, 0], [L1 P0 + L0 P1, L0 P0]].
template <class T>
[[nodiscard]] constexpr mat8<T> left_right_product(const dual_quaternion<T>& q, const dual_quaternion<T>& p) noexcept {
  const mat4<T> l0 = left_matrix(q.real), l1 = left_matrix(q.dual);
  const mat4<T> p0 = right_matrix(p.real), p1 = right_matrix(p.dual);
  const mat4<T> diagonal = l0 * p0;
  return lower_block_matrix(diagonal, l1 * p0 + l0 * p1, diagonal);
}
}  // namespace detail

/// L8(q̂), the 8x8 matrix of x̂ ↦ q̂ x̂ in the basis (x0 | x1) (Goldman §1.5.1):
///   [[L(q0), 0], [L(q1), L(q0)]]
template <class T>
[[nodiscard]] constexpr mat8<T> left_matrix(const dual_quaternion<T>& q) noexcept {
  const mat4<T> l0 = left_matrix(q.real);
  return detail::lower_block_matrix(l0, left_matrix(q.dual), l0);
}
/// R8(q̂), the 8x8 matrix of x̂ ↦ x̂ q̂ in the basis (x0 | x1) (Goldman §1.5.1):
///   [[R(q0), 0], [R(q1), R(q0)]]
template <class T>
[[nodiscard]] constexpr mat8<T> right_matrix(const dual_quaternion<T>& q) noexcept {
  const mat4<T> r0 = right_matrix(q.real);
  return detail::lower_block_matrix(r0, right_matrix(q.dual), r0);
}
/// The point/plane sandwich X ↦ q̂ X q̂† as an 8x8 matrix, L8(q̂) R8(q̂†) (Goldman §1.5.1).
/// For a unit q̂: MᵀGM = G, MᵀJM = J, det M = 1 (a linear isometry of the dual dot product).
template <class T>
[[nodiscard]] constexpr mat8<T> isometry8(const dual_quaternion<T>& q) noexcept {
  return detail::left_right_product(q, combined_conjugate(q));
}
/// The line sandwich L ↦ q̂ L q̂* as an 8x8 matrix, L8(q̂) R8(q̂*) (Goldman §1.5.1); the same
/// isometry properties as isometry8 for a unit q̂.
template <class T>
[[nodiscard]] constexpr mat8<T> line_isometry8(const dual_quaternion<T>& q) noexcept {
  return detail::left_right_product(q, quaternion_conjugate(q));
}

/// M x̂: the 8x8 matrix applied to the dual quaternion as the 8-vector (x0 | x1).
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> operator*(const mat8<T>& m, const dual_quaternion<T>& x) noexcept {
  const T in[8] = {x.real.w, x.real.x, x.real.y, x.real.z, x.dual.w, x.dual.x, x.dual.y, x.dual.z};
  T out[8] = {};
  for (std::size_t j = 0; j < 8; ++j)
    for (std::size_t i = 0; i < 8; ++i) out[i] += m(i, j) * in[j];
  return {{out[0], out[1], out[2], out[3]}, {out[4], out[5], out[6], out[7]}};
}
/// M q: the 4x4 matrix applied to the quaternion as the 4-vector (w, x, y, z).
template <class T>
[[nodiscard]] constexpr quaternion<T> operator*(const mat4<T>& m, const quaternion<T>& q) noexcept {
  const T in[4] = {q.w, q.x, q.y, q.z};
  T out[4] = {};
  for (std::size_t j = 0; j < 4; ++j)
    for (std::size_t i = 0; i < 4; ++i) out[i] += m(i, j) * in[j];
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace dualq
