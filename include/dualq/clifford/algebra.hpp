// dualq/clifford/algebra.hpp — the generic Clifford engine multivector<Scalar, Metric>
// (Goldman Part II ch. 1), instantiated as the plane model Cl(3,0,1), the point model
// (e0² = 1/ε, in point_model.hpp) and the Euclidean algebra Cl(3,0).
//
// ---- interface summary (stable) ----------------------------------------------------------
//   Metric (a type with only static members):
//     static constexpr int dimension;                  // n basis vectors, 1 ≤ n ≤ 6
//     static constexpr int first_index;                // name of bit 0: e0 (0) or e1 (1)
//     static constexpr bool squares_to_zero(int bit);  // compile-time: e_bit² = 0 (skipped)
//     template <class S> static constexpr S square(int bit);  // e_bit² as a Scalar
//     optional: template <class S> static constexpr S contracted_product(unsigned common,
//               const S& a, const S& b);  // a b Π_{i∈common} e_i², when the Scalar cannot
//               hold e_i² itself (the point model's narrow rotor window cannot hold 1/ε)
//   multivector<Scalar, Metric>  (alias clifford::multivector)
//     blade_count = 2ⁿ; coefficients[mask] is the coefficient of the basis blade `mask`
//     (bit i ↔ e_{first_index+i}, indices ascending: mask 0b1010 = e1e3 = e13 in Cl(3,0,1))
//     zero(), scalar(s), basis_vector(bit, s = 1), blade(mask, s = 1), pseudoscalar()
//     operator[](mask), scalar_part()
//     + − (binary and unary), Scalar * A, A * Scalar, ==, !=, +=, −=
//     a * b geometric      a ^ b outer       a | b inner (symmetric, = kingdon/ganja `|`)
//     a & b regressive (join)   left_contraction, right_contraction, hestenes_dot,
//     scalar_product, inner, outer, regressive, geometric_product (by name)
//     reverse, involute, clifford_conjugate, flip_basis_vector(A, bit) (e.g. e0 ↦ −e0)
//     grade<k>(A), grade(A, k), even_part, odd_part
//     right_complement, left_complement, dual, undual   (dual: Goldman Part II §2.4 table for n = 4)
//     sandwich(r, x) = r x r̃
//   Scalar requirements: copyable; +, − (binary and unary), *, ==; constructible from int 0
//   and 1. The engine never divides, never compares to order, and never converts a Scalar.
//   Product terms are formed as (g · a_i) · b_j with g the metric factor of the common
//   basis vectors (omitted when there are none), so a truncating Scalar sees the metric first.
//   Metrics provided here: plane_model_metric (Cl(3,0,1): e0² = 0, e1² = e2² = e3² = 1) and
//   euclidean3_metric (Cl(3,0) on e1, e2, e3). Aliases pga<T> and cl3<T>.
// -----------------------------------------------------------------------------------------
//
// Blades (Goldman Part II ch. 1): e_i² = g_i, e_i e_j = −e_j e_i (i ≠ j). A basis blade is the
// product of distinct basis vectors in ascending index order, encoded as a bitmask. The
// product of two basis blades a, b is  e_a e_b = σ(a, b) · Π_{i ∈ a∧b} g_i · e_{a xor b},
// where σ(a, b) = (−1)^{#{(i, j) : i ∈ a, j ∈ b, i > j}} is the sign of reordering. σ is a
// constexpr table; which pairs contract (a & b) and which contractions vanish
// (squares_to_zero) are decided at compile time from the bitmasks.
//
// Canonical display order (io.hpp, docs): by grade, then lexicographically, e.g. for
// Cl(3,0,1):  1, e0, e1, e2, e3, e01, e02, e03, e12, e13, e23, e012, e013, e023, e123, e0123
// (the order of kingdon). Storage order is the bitmask order.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "../quaternion.hpp"
#include "../vec3.hpp"

namespace dualq::clifford {

// ---- bit helpers (compile time) ----------------------------------------------------------
namespace detail {
[[nodiscard]] constexpr int popcount(unsigned x) noexcept {
  int n = 0;
  while (x != 0u) {
    n += static_cast<int>(x & 1u);
    x >>= 1u;
  }
  return n;
}
/// σ(a, b): the sign of reordering e_a e_b into ascending order, (−1)^{#{i ∈ a, j ∈ b, i > j}}.
[[nodiscard]] constexpr int reorder_sign(unsigned a, unsigned b) noexcept {
  int swaps = 0;
  a >>= 1u;
  while (a != 0u) {
    swaps += popcount(a & b);
    a >>= 1u;
  }
  return (swaps & 1) != 0 ? -1 : 1;
}
/// Whether Metric supplies contracted_product<S>(common, a, b) (see multivector::product).
template <class Metric, class S, class = void>
struct has_contracted_product : std::false_type {};
template <class Metric, class S>
struct has_contracted_product<
    Metric, S, std::void_t<decltype(Metric::template contracted_product<S>(0u, std::declval<const S&>(), std::declval<const S&>()))>>
    : std::true_type {};
/// (−1)^{k(k−1)/2}: the sign that reverse() puts on a grade-k blade.
[[nodiscard]] constexpr int reverse_sign(int k) noexcept { return ((k * (k - 1) / 2) & 1) != 0 ? -1 : 1; }

template <int N>
struct blade_tables {
  static constexpr unsigned count = 1u << N;
  static constexpr unsigned full = count - 1u;
  using table = std::array<std::array<signed char, count>, count>;
  [[nodiscard]] static constexpr table make_sign() noexcept {
    table t{};
    for (unsigned a = 0; a < count; ++a)
      for (unsigned b = 0; b < count; ++b) t[a][b] = static_cast<signed char>(reorder_sign(a, b));
    return t;
  }
  /// sign[a][b] = σ(a, b)
  static constexpr table sign = make_sign();
};
}  // namespace detail

namespace detail {
/// Whether blade a precedes blade b in the canonical order: lower grade first; for equal
/// grades the index lists are compared lexicographically (the lowest differing bit decides).
[[nodiscard]] constexpr bool canonical_less(unsigned a, unsigned b) noexcept {
  if (popcount(a) != popcount(b)) return popcount(a) < popcount(b);
  const unsigned diff = a ^ b;
  const unsigned lowest = diff & (~diff + 1u);
  return (a & lowest) != 0u;
}
}  // namespace detail

/// The canonical display order of the 2ⁿ blades: by grade, then lexicographically by
/// index list (1, e0, e1, e2, e3, e01, e02, e03, e12, e13, e23, e012, … for n = 4).
template <int N>
[[nodiscard]] constexpr std::array<unsigned, (1u << N)> canonical_blade_order() noexcept {
  std::array<unsigned, (1u << N)> order{};
  for (unsigned m = 0; m < (1u << N); ++m) {  // insertion sort
    unsigned k = m;
    while (k > 0 && detail::canonical_less(m, order[k - 1])) {
      order[k] = order[k - 1];
      --k;
    }
    order[k] = m;
  }
  return order;
}

// ---- metrics -----------------------------------------------------------------------------
/// The plane model Cl(3,0,1) (Goldman Part II §2.1): e0² = 0, e1² = e2² = e3² = 1; bit i ↔ e_i.
struct plane_model_metric {
  static constexpr int dimension = 4;
  static constexpr int first_index = 0;
  [[nodiscard]] static constexpr bool squares_to_zero(int bit) noexcept { return bit == 0; }
  template <class S> [[nodiscard]] static constexpr S square(int bit) noexcept { return bit == 0 ? S(0) : S(1); }
};

/// The Euclidean algebra Cl(3,0) (Goldman Part II ch. 1): e1² = e2² = e3² = 1; bit i ↔ e_{i+1}.
struct euclidean3_metric {
  static constexpr int dimension = 3;
  static constexpr int first_index = 1;
  [[nodiscard]] static constexpr bool squares_to_zero(int) noexcept { return false; }
  template <class S> [[nodiscard]] static constexpr S square(int) noexcept { return S(1); }
};

/// Blade bitmasks of the four-dimensional algebras (plane model, point model): bit i ↔ e_i.
/// Names list indices ascending, as stored: e13 = e1e3 (the book's e31 is −e13).
namespace blade4 {
constexpr unsigned scalar = 0u, e0 = 1u, e1 = 2u, e2 = 4u, e3 = 8u;
constexpr unsigned e01 = 3u, e02 = 5u, e03 = 9u, e12 = 6u, e13 = 10u, e23 = 12u;
constexpr unsigned e012 = 7u, e013 = 11u, e023 = 13u, e123 = 14u, e0123 = 15u;
}  // namespace blade4

/// Blade bitmasks of Cl(3,0): bit i ↔ e_{i+1}.
namespace blade3 {
constexpr unsigned scalar = 0u, e1 = 1u, e2 = 2u, e3 = 4u;
constexpr unsigned e12 = 3u, e13 = 5u, e23 = 6u, e123 = 7u;
}  // namespace blade3

// ---- the multivector ----------------------------------------------------------------------
/// A multivector of the Clifford algebra on `Metric::dimension` basis vectors with
/// coefficients in `Scalar`: Σ_mask coefficients[mask] e_mask (Goldman Part II ch. 1).
template <class Scalar, class Metric>
struct multivector {
  static constexpr int dimension = Metric::dimension;
  static_assert(dimension >= 1 && dimension <= 6, "multivector: 1 to 6 basis vectors");
  static constexpr unsigned blade_count = 1u << dimension;
  static constexpr unsigned pseudoscalar_mask = blade_count - 1u;
  using scalar_type = Scalar;
  using metric_type = Metric;

  std::array<Scalar, blade_count> coefficients;

  /// The zero multivector (every coefficient Scalar(0); Scalar need not be default-constructible).
  constexpr multivector() noexcept : coefficients(filled(Scalar(0), std::make_index_sequence<blade_count>{})) {}

  /// An array of blade_count copies of s.
  template <std::size_t... I>
  [[nodiscard]] static constexpr std::array<Scalar, blade_count> filled(const Scalar& s, std::index_sequence<I...>) noexcept {
    return {{(static_cast<void>(I), s)...}};
  }

  [[nodiscard]] static constexpr multivector zero() noexcept { return multivector(); }
  /// s · 1
  [[nodiscard]] static constexpr multivector scalar(const Scalar& s) noexcept { return blade(0u, s); }
  /// s · e_mask (mask a bitmask < blade_count; other bits are ignored)
  [[nodiscard]] static constexpr multivector blade(unsigned mask, const Scalar& s = Scalar(1)) noexcept {
    multivector r;
    r.coefficients[mask & pseudoscalar_mask] = s;
    return r;
  }
  /// s · e_{first_index + bit}. Precondition: 0 ≤ bit < dimension (asserted, as
  /// vec3::operator[]; yields zero otherwise, never a shift past the width of unsigned).
  [[nodiscard]] static constexpr multivector basis_vector(int bit, const Scalar& s = Scalar(1)) noexcept {
    DUALQ_ASSERT(bit >= 0 && bit < dimension, "multivector::basis_vector: index out of range");
    if (bit < 0 || bit >= dimension) return multivector();
    return blade(1u << static_cast<unsigned>(bit), s);
  }
  /// The unit pseudoscalar e_{all} (e0123 for the four-dimensional models, e123 for Cl(3,0)).
  [[nodiscard]] static constexpr multivector pseudoscalar() noexcept { return blade(pseudoscalar_mask); }

  constexpr Scalar& operator[](unsigned mask) noexcept { return coefficients[mask & pseudoscalar_mask]; }
  [[nodiscard]] constexpr const Scalar& operator[](unsigned mask) const noexcept { return coefficients[mask & pseudoscalar_mask]; }
  [[nodiscard]] constexpr const Scalar& scalar_part() const noexcept { return coefficients[0]; }

  /// The grade of the basis blade `mask` (number of basis vectors).
  [[nodiscard]] static constexpr int grade_of(unsigned mask) noexcept { return detail::popcount(mask); }
  /// Π_{i ∈ mask} g_i, the factor contributed by contracting the basis vectors of `mask`.
  [[nodiscard]] static constexpr Scalar metric_factor(unsigned mask) noexcept {
    Scalar f = Scalar(1);
    for (int i = 0; i < dimension; ++i)
      if (((mask >> static_cast<unsigned>(i)) & 1u) != 0u) f = f * Metric::template square<Scalar>(i);
    return f;
  }
  /// Bitmask of the basis vectors with e_i² = 0 (known at compile time).
  [[nodiscard]] static constexpr unsigned null_mask() noexcept {
    unsigned m = 0;
    for (int i = 0; i < dimension; ++i)
      if (Metric::squares_to_zero(i)) m |= 1u << static_cast<unsigned>(i);
    return m;
  }

  /// The bilinear product Σ_{a,b : keep(a,b)} A_a B_b e_a e_b. `keep` selects blade pairs
  /// (a constexpr predicate on the two bitmasks); pairs whose common basis vectors include
  /// a null one are skipped, as are the zero sign entries of the table (there are none).
  /// A Metric may provide `template <class S> static constexpr S contracted_product(unsigned
  /// common, const S& a, const S& b)` = a b Π_{i ∈ common} g_i computed its own way (the point
  /// model shifts ε exponents instead of multiplying by 1/ε, so narrow windows work); without
  /// it the metric factor multiplies a first.
  template <class Keep>
  [[nodiscard]] static constexpr multivector product(const multivector& a, const multivector& b, Keep keep) noexcept {
    constexpr unsigned nulls = null_mask();
    multivector r;
    if constexpr (detail::has_contracted_product<Metric, Scalar>::value) {
      for (unsigned i = 0; i < blade_count; ++i) {
        for (unsigned j = 0; j < blade_count; ++j) {
          const unsigned common = i & j;
          if ((common & nulls) != 0u || !keep(i, j)) continue;
          const Scalar term = common == 0u ? a.coefficients[i] * b.coefficients[j]
                                           : Metric::template contracted_product<Scalar>(common, a.coefficients[i], b.coefficients[j]);
          Scalar& out = r.coefficients[i ^ j];
          if (detail::blade_tables<dimension>::sign[i][j] > 0) out = out + term;
          else out = out - term;
        }
      }
    } else {
      std::array<Scalar, blade_count> g = filled(Scalar(0), std::make_index_sequence<blade_count>{});
      for (unsigned m = 0; m < blade_count; ++m) g[m] = ((m & nulls) != 0u) ? Scalar(0) : metric_factor(m);
      for (unsigned i = 0; i < blade_count; ++i) {
        for (unsigned j = 0; j < blade_count; ++j) {
          const unsigned common = i & j;
          if ((common & nulls) != 0u || !keep(i, j)) continue;
          const Scalar term = common == 0u ? a.coefficients[i] * b.coefficients[j]
                                           : (g[common] * a.coefficients[i]) * b.coefficients[j];
          Scalar& out = r.coefficients[i ^ j];
          if (detail::blade_tables<dimension>::sign[i][j] > 0) out = out + term;
          else out = out - term;
        }
      }
    }
    return r;
  }

  constexpr multivector& operator+=(const multivector& b) noexcept {
    for (unsigned i = 0; i < blade_count; ++i) coefficients[i] = coefficients[i] + b.coefficients[i];
    return *this;
  }
  constexpr multivector& operator-=(const multivector& b) noexcept {
    for (unsigned i = 0; i < blade_count; ++i) coefficients[i] = coefficients[i] - b.coefficients[i];
    return *this;
  }

  [[nodiscard]] friend constexpr multivector operator+(multivector a, const multivector& b) noexcept { return a += b; }
  [[nodiscard]] friend constexpr multivector operator-(multivector a, const multivector& b) noexcept { return a -= b; }
  [[nodiscard]] friend constexpr multivector operator-(const multivector& a) noexcept {
    multivector r;
    for (unsigned i = 0; i < blade_count; ++i) r.coefficients[i] = -a.coefficients[i];
    return r;
  }
  /// s A (every coefficient times s, s on the left).
  [[nodiscard]] friend constexpr multivector operator*(const Scalar& s, const multivector& a) noexcept {
    multivector r;
    for (unsigned i = 0; i < blade_count; ++i) r.coefficients[i] = s * a.coefficients[i];
    return r;
  }
  /// A s (every coefficient times s, s on the right).
  [[nodiscard]] friend constexpr multivector operator*(const multivector& a, const Scalar& s) noexcept {
    multivector r;
    for (unsigned i = 0; i < blade_count; ++i) r.coefficients[i] = a.coefficients[i] * s;
    return r;
  }
  /// Geometric product AB = Σ A_a B_b σ(a,b) Π_{a∧b} g_i e_{a xor b}        (Goldman Part II ch. 1)
  [[nodiscard]] friend constexpr multivector operator*(const multivector& a, const multivector& b) noexcept {
    return product(a, b, [](unsigned, unsigned) { return true; });
  }
  /// Outer product A∧B = Σ ⟨A_r B_s⟩_{r+s}: blade pairs with no common vector (Goldman Part II ch. 1)
  [[nodiscard]] friend constexpr multivector operator^(const multivector& a, const multivector& b) noexcept {
    return product(a, b, [](unsigned i, unsigned j) { return (i & j) == 0u; });
  }
  /// Inner product A|B = Σ_{r,s} ⟨A_r B_s⟩_{|r−s|} (symmetric; includes grade 0, so
  /// s|B = sB). This is the `|` of kingdon and ganja. See hestenes_dot (r, s > 0 only)
  /// and left_contraction for the others.                                    (Goldman Part II ch. 1)
  [[nodiscard]] friend constexpr multivector operator|(const multivector& a, const multivector& b) noexcept {
    return product(a, b, [](unsigned i, unsigned j) {
      const int d = grade_of(i) - grade_of(j);
      return grade_of(i ^ j) == (d < 0 ? -d : d);
    });
  }
  [[nodiscard]] friend constexpr bool operator==(const multivector& a, const multivector& b) noexcept {
    for (unsigned i = 0; i < blade_count; ++i)
      if (!(a.coefficients[i] == b.coefficients[i])) return false;
    return true;
  }
  [[nodiscard]] friend constexpr bool operator!=(const multivector& a, const multivector& b) noexcept { return !(a == b); }
};

/// Cl(3,0,1) with real coefficients: the plane model (Goldman Part II ch. 2).
template <class T> using pga = multivector<T, plane_model_metric>;
/// Cl(3,0) with real coefficients (Goldman Part II ch. 1).
template <class T> using cl3 = multivector<T, euclidean3_metric>;

// ---- products by name --------------------------------------------------------------------
/// AB (Goldman Part II ch. 1)
template <class S, class M> [[nodiscard]] constexpr multivector<S, M> geometric_product(const multivector<S, M>& a, const multivector<S, M>& b) noexcept { return a * b; }
/// A∧B = Σ ⟨A_r B_s⟩_{r+s} (Goldman Part II ch. 1)
template <class S, class M> [[nodiscard]] constexpr multivector<S, M> outer(const multivector<S, M>& a, const multivector<S, M>& b) noexcept { return a ^ b; }
/// A|B = Σ ⟨A_r B_s⟩_{|r−s|}, grade 0 included (Goldman Part II ch. 1)
template <class S, class M> [[nodiscard]] constexpr multivector<S, M> inner(const multivector<S, M>& a, const multivector<S, M>& b) noexcept { return a | b; }
/// Left contraction A⌋B = Σ ⟨A_r B_s⟩_{s−r} (zero when r > s): blade pairs a ⊆ b.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> left_contraction(const multivector<S, M>& a, const multivector<S, M>& b) noexcept {
  return multivector<S, M>::product(a, b, [](unsigned i, unsigned j) { return (i & j) == i; });
}
/// Right contraction A⌊B = Σ ⟨A_r B_s⟩_{r−s} (zero when s > r): blade pairs b ⊆ a.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> right_contraction(const multivector<S, M>& a, const multivector<S, M>& b) noexcept {
  return multivector<S, M>::product(a, b, [](unsigned i, unsigned j) { return (i & j) == j; });
}
/// Hestenes inner product A·B = Σ_{r,s>0} ⟨A_r B_s⟩_{|r−s|} (scalars give 0)  (Goldman Part II ch. 1)
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> hestenes_dot(const multivector<S, M>& a, const multivector<S, M>& b) noexcept {
  return multivector<S, M>::product(a, b, [](unsigned i, unsigned j) {
    const int d = detail::popcount(i) - detail::popcount(j);
    return i != 0u && j != 0u && detail::popcount(i ^ j) == (d < 0 ? -d : d);
  });
}
/// Scalar product ⟨AB⟩₀ as a multivector of grade 0.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> scalar_product(const multivector<S, M>& a, const multivector<S, M>& b) noexcept {
  return multivector<S, M>::product(a, b, [](unsigned i, unsigned j) { return i == j; });
}

// ---- sign maps ---------------------------------------------------------------------------
namespace detail {
template <class S, class M, class SignOf>
[[nodiscard]] constexpr multivector<S, M> signed_copy(const multivector<S, M>& a, SignOf sign_of) noexcept {
  multivector<S, M> r;
  for (unsigned i = 0; i < multivector<S, M>::blade_count; ++i)
    r.coefficients[i] = sign_of(i) > 0 ? a.coefficients[i] : -a.coefficients[i];
  return r;
}
}  // namespace detail

/// Reverse Ã: grade k gets (−1)^{k(k−1)/2}. Anti-automorphism: (AB)~ = B̃Ã  (Goldman Part II ch. 1)
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> reverse(const multivector<S, M>& a) noexcept {
  return detail::signed_copy(a, [](unsigned i) { return detail::reverse_sign(detail::popcount(i)); });
}
/// Grade involution Â: grade k gets (−1)^k. Automorphism                       (Goldman Part II ch. 1)
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> involute(const multivector<S, M>& a) noexcept {
  return detail::signed_copy(a, [](unsigned i) { return (detail::popcount(i) & 1) ? -1 : 1; });
}
/// Clifford conjugate Ā = (Â)~: grade k gets (−1)^{k(k+1)/2}. Anti-automorphism.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> clifford_conjugate(const multivector<S, M>& a) noexcept {
  return detail::signed_copy(a, [](unsigned i) {
    const int k = detail::popcount(i);
    return ((k * (k + 1) / 2) & 1) ? -1 : 1;
  });
}
/// The automorphism e_bit ↦ −e_bit (other basis vectors fixed): blades containing e_bit
/// change sign. In the plane model bit 0 gives e0 ↦ −e0, the image of the DQ dual
/// conjugate (Goldman Part II §2.1).
/// Precondition: 0 ≤ bit < dimension (asserted; yields `a` unchanged otherwise).
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> flip_basis_vector(const multivector<S, M>& a, int bit) noexcept {
  constexpr int dimension = multivector<S, M>::dimension;
  DUALQ_ASSERT(bit >= 0 && bit < dimension, "flip_basis_vector: index out of range");
  if (bit < 0 || bit >= dimension) return a;
  const unsigned b = 1u << static_cast<unsigned>(bit);
  return detail::signed_copy(a, [b](unsigned i) { return (i & b) != 0u ? -1 : 1; });
}

// ---- grades ------------------------------------------------------------------------------
/// ⟨A⟩_k, the grade-k part (k outside 0..n gives 0)                           (Goldman Part II ch. 1)
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> grade(const multivector<S, M>& a, int k) noexcept {
  multivector<S, M> r;
  for (unsigned i = 0; i < multivector<S, M>::blade_count; ++i)
    if (detail::popcount(i) == k) r.coefficients[i] = a.coefficients[i];
  return r;
}
/// ⟨A⟩_K, the grade-K part                                                     (Goldman Part II ch. 1)
template <int K, class S, class M>
[[nodiscard]] constexpr multivector<S, M> grade(const multivector<S, M>& a) noexcept {
  static_assert(K >= 0 && K <= M::dimension, "grade<K>: K must lie in 0..dimension");
  return grade(a, K);
}
/// Σ_{k even} ⟨A⟩_k
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> even_part(const multivector<S, M>& a) noexcept {
  multivector<S, M> r;
  for (unsigned i = 0; i < multivector<S, M>::blade_count; ++i)
    if ((detail::popcount(i) & 1) == 0) r.coefficients[i] = a.coefficients[i];
  return r;
}
/// Σ_{k odd} ⟨A⟩_k
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> odd_part(const multivector<S, M>& a) noexcept { return a - even_part(a); }
/// The grade k of A when every nonzero coefficient lies in grade k (A is a k-vector), −1
/// when A is zero or mixes grades. The models use it to tell points, lines and planes apart.
template <class S, class M>
[[nodiscard]] constexpr int homogeneous_grade(const multivector<S, M>& a) noexcept {
  int k = -1;
  for (unsigned i = 0; i < multivector<S, M>::blade_count; ++i) {
    if (a.coefficients[i] == S(0)) continue;
    const int g = multivector<S, M>::grade_of(i);
    if (k >= 0 && g != k) return -1;
    k = g;
  }
  return k;
}

// ---- complements and duality -------------------------------------------------------------
namespace detail {
/// The complement of every blade b into b̄ = all xor b, with the sign σ(b, b̄) (right) or
/// σ(b̄, b) (left) that makes e_b ∧ rc(e_b) = e_{all}, resp. lc(e_b) ∧ e_b = e_{all}.
template <bool Right, class S, class M>
[[nodiscard]] constexpr multivector<S, M> complement(const multivector<S, M>& a) noexcept {
  using mv = multivector<S, M>;
  mv r;
  for (unsigned i = 0; i < mv::blade_count; ++i) {
    const unsigned c = mv::pseudoscalar_mask ^ i;
    r.coefficients[c] = (Right ? reorder_sign(i, c) : reorder_sign(c, i)) > 0 ? a.coefficients[i] : -a.coefficients[i];
  }
  return r;
}
}  // namespace detail
/// Right complement: the linear map with e_b ∧ rc(e_b) = e_{all} on basis blades,
/// rc(e_b) = σ(b, b̄) e_{b̄} with b̄ = all xor b. Metric-free, exact for every Scalar.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> right_complement(const multivector<S, M>& a) noexcept { return detail::complement<true>(a); }
/// Left complement: lc(e_b) ∧ e_b = e_{all}, lc(e_b) = σ(b̄, b) e_{b̄}. Inverse of right_complement.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> left_complement(const multivector<S, M>& a) noexcept { return detail::complement<false>(a); }

/// Regressive product A ∨ B = lc(rc(A) ∧ rc(B)) (the join; see operator&).
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> regressive(const multivector<S, M>& a, const multivector<S, M>& b) noexcept {
  return left_complement(right_complement(a) ^ right_complement(b));
}
/// Regressive product (join) A∨B = lc(rc(A) ∧ rc(B)) with the combinatorial complements
/// (metric-free, exact for every Scalar). For two points of the plane model it equals
/// D(D(P) ∧ D(Q)), the line P→Q, with kingdon's sign                           (Goldman Part II §2.4)
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> operator&(const multivector<S, M>& a, const multivector<S, M>& b) noexcept {
  return regressive(a, b);
}

/// The duality D.
///  * Four basis vectors (plane and point models), the table of Goldman Part II §2.4, transported
///    from the DQ duality D(q0 + ε q1) = q1 + ε q0:
///      e0↔e123, e1↔e032, e2↔e013, e3↔e021, e01↔e23, e02↔e31, e03↔e12, 1↔−e0123.
///    It is the right complement on grades 1 and 2, the left complement on grade 3, and
///    −(complement) on grades 0 and 4; an involution, exact for every Scalar.
///  * Three basis vectors (Cl(3,0)): the Hodge star ⋆A = Ã I, I = e123, which for the
///    Euclidean metric is the right complement (Goldman Part II ch. 1).
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> dual(const multivector<S, M>& a) noexcept {
  static_assert(M::dimension == 4 || M::dimension == 3, "dual: defined for 3 or 4 basis vectors");
  if constexpr (M::dimension == 3) {
    return right_complement(a);
  } else {
    using mv = multivector<S, M>;
    const mv r = right_complement(a), l = left_complement(a);
    mv out;
    for (unsigned i = 0; i < mv::blade_count; ++i) {
      const int k = detail::popcount(i);  // grade of the image
      // image grade 3 or 2 comes from grades 1, 2 (right complement); image grade 1 from
      // grade 3 (left complement); images of grades 0 and 4 are negated
      if (k == 4) out.coefficients[i] = -r.coefficients[i];
      else if (k == 0) out.coefficients[i] = -l.coefficients[i];
      else if (k == 1) out.coefficients[i] = l.coefficients[i];
      else out.coefficients[i] = r.coefficients[i];
    }
    return out;
  }
}
/// The inverse of dual: D itself for four basis vectors (an involution); the inverse Hodge
/// star (left complement) for Cl(3,0).
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> undual(const multivector<S, M>& a) noexcept {
  if constexpr (M::dimension == 3) return left_complement(a);
  else return dual(a);
}

// ---- sandwich ----------------------------------------------------------------------------
/// r x r̃: the action of a rotor (or versor, up to the sign tables of Goldman Part II §3) on x.
/// Composition reads right to left: sandwich(b * a, x) applies a first, then b.
template <class S, class M>
[[nodiscard]] constexpr multivector<S, M> sandwich(const multivector<S, M>& r, const multivector<S, M>& x) noexcept {
  return r * x * reverse(r);
}

// ---- Cl(3,0): vectors, quaternions, cross product (Goldman Part II ch. 1) -------------------------
namespace euclidean3 {
/// v ↦ v1e1 + v2e2 + v3e3
template <class T> [[nodiscard]] constexpr cl3<T> vector(const vec3<T>& v) noexcept {
  cl3<T> r;
  r[blade3::e1] = v.x;
  r[blade3::e2] = v.y;
  r[blade3::e3] = v.z;
  return r;
}
/// The grade-1 coefficients (e1, e2, e3).
template <class T> [[nodiscard]] constexpr vec3<T> to_vec3(const cl3<T>& a) noexcept { return {a[blade3::e1], a[blade3::e2], a[blade3::e3]}; }
/// Hodge star ⋆A = Ã I, I = e123; satisfies A ∧ ⋆B = ⟨A, B⟩ I               (Goldman Part II ch. 1)
template <class T> [[nodiscard]] constexpr cl3<T> hodge_star(const cl3<T>& a) noexcept { return reverse(a) * cl3<T>::pseudoscalar(); }
/// u × v = ⋆(u ∧ v) = −I (u ∧ v)                                             (Goldman Part II ch. 1)
template <class T> [[nodiscard]] constexpr vec3<T> cross(const vec3<T>& u, const vec3<T>& v) noexcept { return to_vec3(hodge_star(vector(u) ^ vector(v))); }
/// The quaternion subalgebra: m O + v ↦ m − I v, i.e. i, j, k ↦ −e23, −e31 (= e13), −e12.
/// An algebra isomorphism onto the even subalgebra; q* ↦ reverse.           (Goldman Part II ch. 1)
template <class T> [[nodiscard]] constexpr cl3<T> from_quaternion(const quaternion<T>& q) noexcept {
  cl3<T> r;
  r[blade3::scalar] = q.w;
  r[blade3::e23] = -q.x;
  r[blade3::e13] = q.y;  // −e31 = +e13
  r[blade3::e12] = -q.z;
  return r;
}
/// The inverse of from_quaternion on the even subalgebra (odd parts are ignored).
template <class T> [[nodiscard]] constexpr quaternion<T> to_quaternion(const cl3<T>& a) noexcept {
  return {a[blade3::scalar], -a[blade3::e23], a[blade3::e13], -a[blade3::e12]};
}
}  // namespace euclidean3

}  // namespace dualq::clifford
