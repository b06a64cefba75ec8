// tests/support/all_headers.hpp — every dualq header (the umbrella, plus io.hpp and the
// Clifford io), and the library's compile-time guarantees as static_asserts:
// core operations evaluated in constexpr context, every value type trivially copyable and
// standard layout. Included by tests/test_compile_time.cpp (Catch2) and by
// tests/support/all_headers.cpp (a plain main() built with flag variants: -std=c++17/20,
// -O0 / -O2 -ffast-math, -fno-exceptions -fno-rtti) and analysed by scripts/run-static-analysis.
#pragma once

#include <type_traits>

#include <dualq/batch.hpp>
#include <dualq/skinning.hpp>
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>
#include <dualq/glsl.hpp>
#include <dualq/io.hpp>
#include <dualq/clifford/io.hpp>

namespace dualq::compile_time {

template <class T>
constexpr bool is_value_type = std::is_trivially_copyable<T>::value&& std::is_standard_layout<T>::value;

template <class T>
constexpr bool all_value_types() {
  return is_value_type<vec3<T>> && is_value_type<quaternion<T>> && is_value_type<dual_number<T>> &&
         is_value_type<dual_quaternion<T>> && is_value_type<point<T>> && is_value_type<plane<T>> &&
         is_value_type<line<T>> && is_value_type<mat3<T>> && is_value_type<mat4<T>> && is_value_type<mat8<T>> &&
         is_value_type<screw_parameters<T>> && is_value_type<perspective<T>> &&
         is_value_type<quaternion_perspective<T>> && is_value_type<clifford::pga<T>> &&
         is_value_type<clifford::cl3<T>> && is_value_type<clifford::laurent<T, -1, 1>> &&
         is_value_type<point_model::multivector<T>>;
}
static_assert(all_value_types<float>(), "every float value type is trivially copyable and standard layout");
static_assert(all_value_types<double>(), "every double value type is trivially copyable and standard layout");

// ---- constexpr evaluation of the core operations (Goldman §1.2, 1.4.1) ---------------------------
template <class T>
constexpr bool core_operations_are_constexpr() {
  // Hamilton product: i j = k, j i = −k.
  constexpr quaternion<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  static_assert(i * j == k, "ij = k");
  static_assert(j * i == -k, "ji = -k");
  static_assert(i * i == quaternion<T>{T(-1), T(0), T(0), T(0)}, "i² = -1");
  // Dual numbers: ε² = 0, (a + bε)(x + yε) = ax + (ay + bx)ε, exact inverse of 2 + 3ε.
  constexpr dual_number<T> epsilon_unit{T(0), T(1)};
  static_assert(epsilon_unit * epsilon_unit == dual_number<T>{T(0), T(0)}, "ε² = 0");
  static_assert(dual_number<T>{T(2), T(3)} * dual_number<T>{T(5), T(7)} == dual_number<T>{T(10), T(29)}, "dual product");
  static_assert(inverse(dual_number<T>{T(2), T(4)}) == dual_number<T>{T(0.5), T(-1)}, "dual inverse");
  // Translations: T_t = O + ε t/2, compose by adding, the three conjugates.
  constexpr dual_quaternion<T> a = dual_quaternion<T>::translation({T(2), T(4), T(-6)});
  constexpr dual_quaternion<T> b = dual_quaternion<T>::translation({T(1), T(0), T(2)});
  static_assert(a.real == quaternion<T>::identity(), "translation real part");
  static_assert(a.dual == quaternion<T>{T(0), T(1), T(2), T(-3)}, "translation dual part = t/2");
  static_assert(a * b == dual_quaternion<T>::translation({T(3), T(4), T(-4)}), "translations add");
  static_assert(quaternion_conjugate(a) == dual_quaternion<T>{quaternion<T>::identity(), {T(0), T(-1), T(-2), T(3)}}, "q*");
  static_assert(dual_conjugate(a) == dual_quaternion<T>{quaternion<T>::identity(), {T(0), T(-1), T(-2), T(3)}}, "q-bar");
  static_assert(combined_conjugate(a) == dual_quaternion<T>{quaternion<T>::identity(), {T(0), T(1), T(2), T(-3)}}, "q-dagger");
  static_assert(a * quaternion_conjugate(a) == dual_quaternion<T>::identity(), "unit: q q* = 1");
  static_assert(translation_part(a) == vec3<T>{T(2), T(4), T(-6)}, "t = 2 vec(q1 q0*)");
  // A half-turn about z written out (cos(π/2) = 0 exactly): from_rotation_translation, the
  // point sandwich in closed form, and the dual dot product.
  constexpr dual_quaternion<T> turn = dual_quaternion<T>::from_rotation_translation(k, {T(1), T(0), T(0)});
  static_assert(transform(turn, point<T>::at({T(1), T(2), T(3)})) == point<T>::at({T(0), T(-2), T(3)}), "x ↦ R x + t");
  static_assert(transform(turn, vec3<T>{T(1), T(2), T(3)}) == vec3<T>{T(-1), T(-2), T(3)}, "vectors only rotate");
  static_assert(norm_squared(turn) == dual_number<T>{T(1), T(0)}, "|q|² = 1");
  static_assert(dot(turn, turn) == dual_number<T>{T(1), T(0)}, "q·q = 1");
  static_assert(try_inverse(turn).has_value() && *try_inverse(turn) == quaternion_conjugate(turn), "q⁻¹ = q* for unit q");
  // Geometry is polynomial and constexpr: embeddings, duality, joins, intersections.
  static_assert(extract_point(embed(point<T>::at({T(1), T(2), T(3)}))) == point<T>::at({T(1), T(2), T(3)}), "embed/extract");
  static_assert(dual_of(dual_of(a)) == a, "D is an involution");
  static_assert(join(point<T>::at({T(0), T(0), T(0)}), point<T>::at({T(1), T(0), T(0)})) ==
                    line<T>{{T(1), T(0), T(0)}, {T(0), T(0), T(0)}},
                "join of two points");
  // Matrices.
  static_assert(determinant(mat4<T>::identity()) == T(1), "det I = 1");
  static_assert(mat4<T>::identity() * mat4<T>::identity() == mat4<T>::identity(), "I I = I");
  return true;
}
static_assert(core_operations_are_constexpr<float>(), "constexpr core operations (float)");
static_assert(core_operations_are_constexpr<double>(), "constexpr core operations (double)");

}  // namespace dualq::compile_time
