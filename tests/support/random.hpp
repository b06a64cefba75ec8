// tests/support/random.hpp — fixed-seed random inputs shared by every test file.
//
// Reproducible across compilers and standard libraries: the generator is std::mt19937_64
// (fully specified by the standard) and the mapping to [0, 1) is done here, not by
// std::uniform_real_distribution (whose algorithm is implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <dualq/dual_quaternion.hpp>
#include <dualq/elements.hpp>

namespace dualq::test {

/// Number of random cases each algebraic law is checked on (issue: ≥ 1000).
constexpr int random_cases = 1000;

template <class T>
constexpr T pi = T(3.141592653589793238462643383279502884L);

template <class T>
class random_source {
 public:
  explicit random_source(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) from the top 53 bits of the engine.
  T unit_interval() { return static_cast<T>(static_cast<double>(engine_() >> 11) * 0x1.0p-53); }
  /// Uniform in [lo, hi).
  T uniform(T lo, T hi) { return lo + (hi - lo) * unit_interval(); }
  /// Each component uniform in [−range, range).
  vec3<T> vector(T range = T(1)) { return {uniform(-range, range), uniform(-range, range), uniform(-range, range)}; }
  /// Uniform on the unit sphere (rejection from the cube, so no bias toward the corners).
  vec3<T> unit_vector() {
    for (;;) {
      const vec3<T> v = vector(T(1));
      const T n2 = length_squared(v);
      if (n2 > T(1e-4) && n2 <= T(1)) return v / std::sqrt(n2);
    }
  }
  /// An angle uniform in [−π, π).
  T angle() { return uniform(-pi<T>, pi<T>); }
  /// A quaternion with components uniform in [−range, range) (not unit).
  quaternion<T> any_quaternion(T range = T(1)) { return {uniform(-range, range), uniform(-range, range), uniform(-range, range), uniform(-range, range)}; }
  /// A unit quaternion: a rotation by a uniform angle about a uniform axis.
  quaternion<T> unit_quaternion() {
    // Separate statements: the order of evaluation of function arguments is unspecified,
    // and g++ and clang++ would otherwise draw different inputs from the same seed.
    const T a = angle();
    const vec3<T> axis = unit_vector();
    return quaternion<T>::rotation(a, axis);
  }
  /// An arbitrary (not unit) dual quaternion.
  dual_quaternion<T> any_dual_quaternion(T range = T(1)) { return {any_quaternion(range), any_quaternion(range)}; }
  /// A random rigid motion: rotation about a random axis through the origin, then a
  /// translation with components in [−translation_range, translation_range).
  dual_quaternion<T> rigid_motion(T translation_range = T(5)) {
    const quaternion<T> r = unit_quaternion();
    return dual_quaternion<T>::from_rotation_translation(r, vector(translation_range));
  }
  /// A random unit-mass point with coordinates in [−range, range).
  point<T> any_point(T range = T(5)) { return point<T>::at(vector(range)); }
  /// A random oriented plane with unit normal and offset in [−range, range).
  plane<T> any_plane(T range = T(5)) { return {unit_vector(), uniform(-range, range)}; }
  /// A random line with unit direction through a point with coordinates in [−range, range).
  line<T> any_line(T range = T(5)) {
    const vec3<T> through = vector(range);
    const vec3<T> direction = unit_vector();
    return line<T>::from_point_direction(through, direction);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace dualq::test
