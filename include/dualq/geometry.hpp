// dualq/geometry.hpp — points, vectors, planes and lines in the space of dual quaternions
// (spec 1.3): embeddings, incidence, measure, intersections and duality.
//
//   point  (p; m)   ↔  m O + ε p          spec 1.3.1
//   vector v        ↔  ε v                spec 1.3.1
//   plane  (N; d)   ↔  N + ε d O          spec 1.3.2   ({x : N·x + d = 0})
//   line   (v, m)   ↔  v + ε m            spec 1.3.3   (m = p × v)
#pragma once

#include <optional>

#include "dual_quaternion.hpp"
#include "elements.hpp"

namespace dualq {

// ---- embeddings (spec 1.3) -----------------------------------------------------------------
/// The mass-point (p; m) as m O + ε p.
template <class T> constexpr dual_quaternion<T> embed(const point<T>& x) noexcept { return {{x.mass, T(0), T(0), T(0)}, quaternion<T>::pure(x.weighted_position)}; }
/// The vector v as ε v (a point at infinity: mass 0).
template <class T> constexpr dual_quaternion<T> embed(const vec3<T>& v) noexcept { return {quaternion<T>::zero(), quaternion<T>::pure(v)}; }
/// The plane (N; d) as N + ε d O.
template <class T> constexpr dual_quaternion<T> embed(const plane<T>& p) noexcept { return {quaternion<T>::pure(p.normal), {p.offset, T(0), T(0), T(0)}}; }
/// The line (v, m) as v + ε m.
template <class T> constexpr dual_quaternion<T> embed(const line<T>& l) noexcept { return {quaternion<T>::pure(l.direction), quaternion<T>::pure(l.moment)}; }

/// m O + ε p ↦ the mass-point (p; m). Reads only the components a point has.
template <class T> constexpr point<T> extract_point(const dual_quaternion<T>& q) noexcept { return {q.dual.vector(), q.real.w}; }
/// ε v ↦ v.
template <class T> constexpr vec3<T> extract_vector(const dual_quaternion<T>& q) noexcept { return q.dual.vector(); }
/// N + ε d O ↦ the plane (N; d).
template <class T> constexpr plane<T> extract_plane(const dual_quaternion<T>& q) noexcept { return {q.real.vector(), q.dual.w}; }
/// v + ε m ↦ the line (v, m).
template <class T> constexpr line<T> extract_line(const dual_quaternion<T>& q) noexcept { return {q.real.vector(), q.dual.vector()}; }

// ---- duality (spec 1.3.4) ------------------------------------------------------------------
/// D(q0 + ε q1) = q1 + ε q0: a linear involution of R⁸ (not multiplicative). It swaps
/// points and planes and (v, m) ↔ (m, v) on lines, commutes with rotations about O, and
/// not with translations — the origin of perspective (spec 1.7.2).
template <class T> constexpr dual_quaternion<T> dual_of(const dual_quaternion<T>& q) noexcept { return {q.dual, q.real}; }

}  // namespace dualq
