// tests/test_drift.cpp — drift of long chains of rigid motions and renormalization
// (Goldman §1.5.2). The experiment is tests/support/drift.hpp; the full 10⁶-step
// report with the table and the plot is tests/support/drift_report.cpp → docs/reliability.md.
//
// Here: 10⁵ random small motions composed in float and double, never renormalized and
// renormalized every k = 1, 16, 256 steps, against a long double reference, and the same chain
// of glm::mat4 / glm::dmat4 products with and without Gram–Schmidt.
//
// The bound (derived in docs/reliability.md, "The bound"): with u = ε/2 the unit roundoff,
// one step q̂ ← fl(ŝ q̂) multiplies |q0| by (1 ± (u + 2γ₄)) — u from rounding the exact unit
// step to T, 2γ₄ ≈ 8u from the Hamilton product (each component a 4-term sum, and
// ‖ |a|∘|b| ‖ ≤ 2|a||b| by Cauchy–Schwarz) — and normalize() leaves | |q0| − 1 | ≤ ~5u. So
// a chain renormalized every k steps satisfies, at every step,
//   | |q0| − 1 | ≤ (4.5 k + 2.5) ε  ≤ (5k + 3) ε,
//   |q0·q1|    ≤ (15 k + 4) ε (1 + |q1|) ≤ (16k + 4) ε (1 + |q1|),
// independent of the chain length, while the un-normalized error is a random walk that
// grows like √n (and linearly for a repeated identical step).
#include <catch2/catch.hpp>

#include "support/drift.hpp"

#include <type_traits>

using namespace dualq;
namespace drift = dualq::test::drift;

namespace {

constexpr long test_steps = 100000;

const drift::result& shared_run() {
  static const drift::result r = drift::run(test_steps);
  return r;
}

template <class T>
const std::array<drift::series, 4>& dq_series() {
  if constexpr (std::is_same<T, float>::value) return shared_run().dq_float;
  else return shared_run().dq_double;
}
template <class T>
const std::array<drift::series, 4>& glm_series() {
  if constexpr (std::is_same<T, float>::value) return shared_run().glm_float;
  else return shared_run().glm_double;
}

/// The running maximum at the sample taken at `step`.
const drift::errors& at_step(const drift::series& s, long step) {
  for (const auto& sample : s.samples)
    if (sample.step == step) return sample.running;
  FAIL("no sample at step " << step);
  return s.final;
}

}  // namespace

TEMPLATE_TEST_CASE("renormalized chains keep the unit error below the derived bound", "[drift]", float, double) {
  const double eps = static_cast<double>(epsilon<TestType>);
  const auto& chains = dq_series<TestType>();
  for (std::size_t i = 1; i < chains.size(); ++i) {
    const drift::series& s = chains[i];
    INFO("renormalized every k = " << s.period << " steps");
    // (5k + 3) ε: k steps of at most 4.5 ε each after a normalize() that leaves ≤ 2.5 ε.
    CHECK(s.final.unit_error <= drift::unit_bound_in_epsilons(s.period) * eps);
    // (16k + 4) ε (1 + |q1|): the dual part's rounding grows with |q1| = |t|/2.
    CHECK(s.final.dual_orthogonality <= drift::orthogonality_bound_in_epsilons(s.period) * eps);
    // Every renormalized chain passes the library's own unit test, so lines may be moved.
    CHECK(s.final.unit_error <= static_cast<double>(default_tolerance<TestType>));
  }
}

TEMPLATE_TEST_CASE("the un-normalized chain drifts and keeps drifting", "[drift]", float, double) {
  const double eps = static_cast<double>(epsilon<TestType>);
  const drift::series& never = dq_series<TestType>()[0];
  const drift::series& every_step = dq_series<TestType>()[1];
  REQUIRE(never.period == 0);
  // Past the k = 1 bound, and at least 10× what the k = 1 chain shows.
  CHECK(never.final.unit_error > drift::unit_bound_in_epsilons(1) * eps);
  CHECK(never.final.unit_error >= 10 * every_step.final.unit_error);
  // Still growing: a random walk, so 100× the steps give ~10× the error; ask for 5×.
  CHECK(at_step(never, test_steps).unit_error >= 5 * at_step(never, 1000).unit_error);
  CHECK(at_step(never, test_steps).dual_orthogonality >= 5 * at_step(never, 1000).dual_orthogonality);
  // Lines feel it: q̂ L q̂* of a non-unit q̂ is not a Plücker line, v·m/|v|² = 2 q0·q1/|q0|².
  CHECK(never.final.line_residual >= 10 * every_step.final.line_residual);
}

TEMPLATE_TEST_CASE("points move correctly with or without renormalization", "[drift]", float, double) {
  // transform(q̂, point) is the projective sandwich: a non-unit q̂ scales the mass by |q0|² and
  // the weighted position alike, so affine() recovers the same point. What remains is the
  // orientation error every chain accumulates (renormalization does not remove it): worst
  // case n steps × (≈ 10 ε relative per step) × the lever arm |x| + max|t|.
  const double eps = static_cast<double>(epsilon<TestType>);
  const auto& dq = dq_series<TestType>();
  const auto& matrices = glm_series<TestType>();
  for (std::size_t i = 0; i < dq.size(); ++i) {
    INFO("period " << dq[i].period);
    const double lever = length(drift::probe_point()) + dq[i].final.translation_size;
    CHECK(dq[i].final.point_error <= test_steps * 10 * eps * static_cast<double>(lever));
    // Dual quaternions compose no less accurately than 4x4 matrices of the same type: the
    // same chain through glm::mat4 products, within a factor 4 (both are random walks).
    CHECK(dq[i].final.point_error <= 4 * matrices[i].final.point_error);
  }
}

TEMPLATE_TEST_CASE("matrix chains: Gram-Schmidt bounds the orthogonality error, without it it grows", "[drift]", float, double) {
  const double eps = static_cast<double>(epsilon<TestType>);
  const auto& matrices = glm_series<TestType>();
  const drift::series& never = matrices[0];
  for (std::size_t i = 1; i < matrices.size(); ++i) {
    INFO("orthonormalized every k = " << matrices[i].period << " steps");
    // Each step adds ≤ ~11 ε to |RᵀR − I|: rounding the exact step to T (≈ 2√3 u) and the
    // product (3-term sums, relative ≤ 3γ₃, doubled in RᵀR); Gram–Schmidt leaves ≤ ~10 ε:
    // (12k + 10) ε.
    CHECK(matrices[i].final.matrix_orthogonality <= (12.0 * matrices[i].period + 10.0) * eps);
  }
  CHECK(never.final.matrix_orthogonality >= 10 * matrices[1].final.matrix_orthogonality);
  CHECK(at_step(never, test_steps).matrix_orthogonality >= 5 * at_step(never, 1000).matrix_orthogonality);
  // The dual quaternion's rotation matrix drifts like the GLM matrix when neither is fixed
  // (to_mat3 of a q0 with | |q0| − 1 | = δ is off orthogonality by ≈ 4δ): same order.
  const drift::series& dq_never = dq_series<TestType>()[0];
  CHECK(dq_never.final.matrix_orthogonality <= 16 * never.final.matrix_orthogonality);
  CHECK(never.final.matrix_orthogonality <= 16 * dq_never.final.matrix_orthogonality);
}

TEST_CASE("sample steps are log-spaced and end at the chain length", "[drift]") {
  const std::vector<long> s = drift::sample_steps(100000);
  REQUIRE(s.size() == 16);
  CHECK(s.front() == 1);
  CHECK(s[1] == 2);
  CHECK(s[2] == 5);
  CHECK(s.back() == 100000);
  CHECK(drift::sample_steps(7).back() == 7);
}
