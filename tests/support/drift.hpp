// tests/support/drift.hpp — the drift experiment (Goldman §1.5.2), shared by
// tests/test_drift.cpp (10⁵ steps, asserts the bounds) and tests/support/drift_report.cpp
// (10⁶ steps, writes the table of docs/reliability.md and docs/images/drift.svg).
//
// One pass composes the same chain of random small rigid motions
//   q̂ ← ŝᵢ q̂   (ŝᵢ applied after everything before it)
// in five arithmetics at once:
//   * long double, renormalized every step: the reference;
//   * dual_quaternion<float> and dual_quaternion<double>, never renormalized and renormalized
//     (dualq::normalize, Goldman §1.5.2) every k = 1, 16, 256 steps;
//   * glm::mat4 and glm::dmat4 products, never orthonormalized and orthonormalized (GLM's
//     Gram–Schmidt, glm::orthonormalize) every k steps.
// Every chain starts from the correctly rounded copy of the exact step (the long double step
// rounded to T), so all of them see the same motions and differ only by their arithmetic.
//
// Measured, as running maxima over the chain (so the curves are monotone):
//   unit_error            | |q0| − 1 |                 (DQ)   — every step
//   dual_orthogonality    |q0·q1| / (1 + |q1|)         (DQ)   — every step; q1 = t q0/2 grows
//                                                                 with the translation, so the
//                                                                 rounding-level value scales
//                                                                 with 1 + |q1|
//   matrix_orthogonality  max |RᵀR − I|                (DQ: R = to_mat3(q0); GLM: 3x3 block)
//   point_error           |x′ − x′_ref| for a fixed point x, x′ = affine(transform(q̂, x)) or
//                         M x for GLM, at the sample steps
//   line_residual         |v·m|/|v|² of a fixed unit line moved by the line sandwich q̂ L q̂*
//                         (Goldman §1.5.2: non-unit q̂ do not even give a Plücker line)
#pragma once

#ifndef GLM_ENABLE_EXPERIMENTAL
#define GLM_ENABLE_EXPERIMENTAL
#endif
#include <glm/glm.hpp>
#include <glm/gtx/orthonormalize.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <dualq/convert.hpp>
#include <dualq/dual_quaternion.hpp>
#include <dualq/geometry.hpp>
#include <dualq/motion.hpp>

#include "random.hpp"

namespace dualq::test::drift {

using reference_t = long double;

/// Renormalization periods compared: 0 = never, then every 1, 16, 256 steps.
constexpr std::array<int, 4> periods = {0, 1, 16, 256};

/// Size of one random step: rotation angle uniform in [−max_angle, max_angle) about a uniform
/// axis, translation components uniform in [−max_translation, max_translation).
constexpr double max_angle = 0.05;
constexpr double max_translation = 0.01;

/// The fixed probe point and probe line (unit direction) moved by every chain.
inline vec3<reference_t> probe_point() { return {reference_t(1), reference_t(-2), reference_t(0.5)}; }
inline line<reference_t> probe_line() {
  const vec3<reference_t> u = normalize(vec3<reference_t>{reference_t(2), reference_t(1), reference_t(-2)});
  return line<reference_t>::from_point_direction({reference_t(0.5), reference_t(1), reference_t(0)}, u);
}

/// Running maxima of the measured errors for one chain.
struct errors {
  double unit_error = 0;
  double dual_orthogonality = 0;
  double matrix_orthogonality = 0;
  double point_error = 0;
  double line_residual = 0;
  double translation_size = 0;  ///< max |t| seen, for the scale of the point error
};

/// One sample of a chain: the step count and the running maxima up to it.
struct sample {
  long step;
  errors running;
};

/// The history of one chain.
struct series {
  int period = 0;  ///< 0 = never renormalized
  std::vector<sample> samples;
  errors final;
};

/// All chains of one run.
struct result {
  long steps = 0;
  std::array<series, 4> dq_float, dq_double, glm_float, glm_double;
};

/// Log-spaced sample steps 1, 2, 5, 10, 20, 50, … ≤ steps (with `fine`: 1, 1.5, 2, 3, 4, 5, 7
/// per decade, for the plot), always ending at `steps`.
inline std::vector<long> sample_steps(long steps, bool fine = false) {
  std::vector<long> out;
  const std::vector<long> tenths = fine ? std::vector<long>{10, 15, 20, 30, 40, 50, 70} : std::vector<long>{10, 20, 50};
  for (long decade = 1; decade <= steps; decade *= 10)
    for (long m : tenths) {
      const long s = m * decade / 10;
      if (s <= steps && (out.empty() || out.back() != s)) out.push_back(s);
    }
  if (out.empty() || out.back() != steps) out.push_back(steps);
  return out;
}

template <class T>
dual_quaternion<T> rounded(const dual_quaternion<reference_t>& q) {
  const auto r = [](const quaternion<reference_t>& p) {
    return quaternion<T>{static_cast<T>(p.w), static_cast<T>(p.x), static_cast<T>(p.y), static_cast<T>(p.z)};
  };
  return {r(q.real), r(q.dual)};
}
template <class T>
vec3<T> rounded(const vec3<reference_t>& v) { return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)}; }
template <class T>
glm::mat<4, 4, T, glm::defaultp> rounded_glm(const mat4<reference_t>& m) {
  glm::mat<4, 4, T, glm::defaultp> g(T(1));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) g[c][r] = static_cast<T>(m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
  return g;
}

inline double distance_to(const vec3<reference_t>& a, const vec3<reference_t>& b) {
  return static_cast<double>(length(a - b));
}
template <class T>
vec3<reference_t> widened(const vec3<T>& v) { return {v.x, v.y, v.z}; }

/// max |RᵀR − I| of a 3x3 matrix given by its columns c[0..2].
template <class V>
double orthogonality_error(const V& c0, const V& c1, const V& c2) {
  const V c[3] = {c0, c1, c2};
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const long double g = static_cast<long double>(c[i].x) * c[j].x + static_cast<long double>(c[i].y) * c[j].y +
                            static_cast<long double>(c[i].z) * c[j].z;
      worst = std::max(worst, static_cast<double>(std::fabs(g - (i == j ? 1.0L : 0.0L))));
    }
  return worst;
}

/// A dual-quaternion chain in T renormalized every `period` steps (0 = never).
template <class T>
struct dq_chain {
  dual_quaternion<T> q = dual_quaternion<T>::identity();
  int period = 0;
  series history;

  void step(const dual_quaternion<T>& s, long index) {
    q = s * q;
    if (period > 0 && index % period == 0) q = normalize(q);
    // Cheap measures at every step.
    const T n = norm(q.real);
    history.final.unit_error = std::max(history.final.unit_error, static_cast<double>(std::fabs(static_cast<reference_t>(n) - 1)));
    const reference_t d = static_cast<reference_t>(q.real.w) * q.dual.w + static_cast<reference_t>(q.real.x) * q.dual.x +
                          static_cast<reference_t>(q.real.y) * q.dual.y + static_cast<reference_t>(q.real.z) * q.dual.z;
    const reference_t q1 = std::sqrt(static_cast<reference_t>(norm_squared(q.dual)));
    history.final.dual_orthogonality = std::max(history.final.dual_orthogonality, static_cast<double>(std::fabs(d) / (1 + q1)));
  }

  void measure(const dual_quaternion<reference_t>& reference, long index) {
    errors& e = history.final;
    const mat3<T> r = to_mat3(q.real);
    const auto column = [&](std::size_t j) { return vec3<T>{r(0, j), r(1, j), r(2, j)}; };
    e.matrix_orthogonality = std::max(e.matrix_orthogonality, orthogonality_error(column(0), column(1), column(2)));
    const point<T> moved = transform(q, point<T>::at(rounded<T>(probe_point())));
    const vec3<reference_t> expected = affine(transform(reference, point<reference_t>::at(probe_point())));
    e.point_error = std::max(e.point_error, distance_to(widened(affine(moved)), expected));
    // The line sandwich q̂ L q̂* written out (motion.hpp's transform(line) asserts a unit q̂,
    // which is exactly what the un-normalized chains lose).
    const line<reference_t> l = probe_line();
    const line<T> lt{rounded<T>(l.direction), rounded<T>(l.moment)};
    const line<T> moved_line = extract_line(q * embed(lt) * quaternion_conjugate(q));
    const reference_t v2 = length_squared(widened(moved_line.direction));
    e.line_residual = std::max(e.line_residual, static_cast<double>(std::fabs(dot(widened(moved_line.direction), widened(moved_line.moment))) / v2));
    e.translation_size = std::max(e.translation_size, static_cast<double>(length(translation_part(reference))));
    history.samples.push_back({index, e});
  }
};

/// A glm matrix chain in T orthonormalized every `period` steps (0 = never).
template <class T>
struct glm_chain {
  glm::mat<4, 4, T, glm::defaultp> m{T(1)};
  int period = 0;
  series history;

  void step(const glm::mat<4, 4, T, glm::defaultp>& s, long index) {
    m = s * m;
    if (period > 0 && index % period == 0) {
      const glm::mat<3, 3, T, glm::defaultp> r = glm::orthonormalize(glm::mat<3, 3, T, glm::defaultp>(m));
      for (int c = 0; c < 3; ++c) m[c] = glm::vec<4, T, glm::defaultp>(r[c], T(0));
    }
  }

  void measure(const dual_quaternion<reference_t>& reference, long index) {
    errors& e = history.final;
    e.matrix_orthogonality = std::max(e.matrix_orthogonality, orthogonality_error(m[0], m[1], m[2]));
    const vec3<T> x = rounded<T>(probe_point());
    const glm::vec<4, T, glm::defaultp> moved = m * glm::vec<4, T, glm::defaultp>(x.x, x.y, x.z, T(1));
    const vec3<reference_t> expected = affine(transform(reference, point<reference_t>::at(probe_point())));
    e.point_error = std::max(e.point_error, distance_to(vec3<reference_t>{moved.x, moved.y, moved.z}, expected));
    e.translation_size = std::max(e.translation_size, static_cast<double>(length(translation_part(reference))));
    history.samples.push_back({index, e});
  }
};

/// Runs the experiment for `steps` random steps from `seed`.
/// With `fine`, samples 7 times per decade instead of 3 (for the plot).
inline result run(long steps, bool fine = false, std::uint64_t seed = 20240601) {
  random_source<double> rng(seed);
  dual_quaternion<reference_t> reference = dual_quaternion<reference_t>::identity();
  std::array<dq_chain<float>, 4> dqf;
  std::array<dq_chain<double>, 4> dqd;
  std::array<glm_chain<float>, 4> gf;
  std::array<glm_chain<double>, 4> gd;
  for (std::size_t i = 0; i < periods.size(); ++i) {
    dqf[i].period = dqd[i].period = gf[i].period = gd[i].period = periods[i];
    dqf[i].history.period = dqd[i].history.period = gf[i].history.period = gd[i].history.period = periods[i];
  }
  const std::vector<long> when = sample_steps(steps, fine);
  std::size_t next_sample = 0;
  for (long index = 1; index <= steps; ++index) {
    // The exact step, in long double: a rotation by a small angle about a random axis, then
    // a small translation (x ↦ R x + t).
    const double angle = rng.uniform(-max_angle, max_angle);
    const vec3<double> axis = rng.unit_vector();
    const vec3<double> t = rng.vector(max_translation);
    const quaternion<reference_t> r = quaternion<reference_t>::rotation(
        reference_t(angle), vec3<reference_t>{axis.x, axis.y, axis.z});
    const dual_quaternion<reference_t> exact =
        normalize(dual_quaternion<reference_t>::from_rotation_translation(r, {t.x, t.y, t.z}));
    reference = normalize(exact * reference);
    const dual_quaternion<float> sf = rounded<float>(exact);
    const dual_quaternion<double> sd = rounded<double>(exact);
    const mat4<reference_t> exact_matrix = to_mat4(exact);
    const auto mf = rounded_glm<float>(exact_matrix);
    const auto md = rounded_glm<double>(exact_matrix);
    for (std::size_t i = 0; i < periods.size(); ++i) {
      dqf[i].step(sf, index);
      dqd[i].step(sd, index);
      gf[i].step(mf, index);
      gd[i].step(md, index);
    }
    if (next_sample < when.size() && when[next_sample] == index) {
      for (std::size_t i = 0; i < periods.size(); ++i) {
        dqf[i].measure(reference, index);
        dqd[i].measure(reference, index);
        gf[i].measure(reference, index);
        gd[i].measure(reference, index);
      }
      ++next_sample;
    }
  }
  result out;
  out.steps = steps;
  for (std::size_t i = 0; i < periods.size(); ++i) {
    out.dq_float[i] = dqf[i].history;
    out.dq_double[i] = dqd[i].history;
    out.glm_float[i] = gf[i].history;
    out.glm_double[i] = gd[i].history;
  }
  return out;
}

/// The derived worst-case bounds (docs/reliability.md, "The bound"), in units of epsilon<T>:
///   | |q0| − 1 | ≤ (4.5 k + 2.5) ε          for a chain renormalized every k steps,
///   |q0·q1|    ≤ (15 k + 4) ε (1 + |q1|)     (the measure above divides by 1 + |q1|).
/// Rounded up to (5k + 3) and (16k + 4) for second-order terms.
constexpr double unit_bound_in_epsilons(int k) { return 5.0 * k + 3.0; }
constexpr double orthogonality_bound_in_epsilons(int k) { return 16.0 * k + 4.0; }

}  // namespace dualq::test::drift
