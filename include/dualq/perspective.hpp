// dualq/perspective.hpp — perspective and pseudo-perspective (Goldman §1.7).
//
// Setup (Goldman §1.7): eye E; perspective plane ("screen") S through Q with unit normal N;
//   h = (E − Q)·N   signed eye height (h = 0: eye on S, undefined),
//   F = E − h N     foot of the eye on S,
//   b = (P − Q)·N   signed height of a point P (for a mass-point (p; m): b = N·p + m d).
//
// Two constructions, both of the book:
//
// * Dual quaternions (Goldman §1.7.2–1.7.4). Duality D together with a translation gives the
//   "dual translation" D∘T_t∘D : m O + ε p ↦ (m − t·p) O + ε p, a shear turning depth into
//   mass. Conjugated by the translation to the foot F it is the pseudo-perspective
//     Pseudo = T_F ∘ D ∘ T_{N/h} ∘ D ∘ T_{−F}       (point sandwich X ↦ q X q† each time)
//   and the perspective is its orthogonal projection onto S = N − ε(N·Q):
//     Persp(P) = (Y − S Y* S)/2,  Y = Pseudo(P).
//   On mass-points both are linear, and the construction yields EXACTLY (not just up to a
//   factor) the classical matrices divided by h:
//     Pseudo ↔ M_pseudo/h,  M_pseudo = [[h I − F Nᵀ, (N·Q) F], [−Nᵀ, N·E]]   (Goldman §1.7.4)
//     Persp  ↔ M_persp/h,   M_persp  = [[h I − E Nᵀ, (N·Q) E], [−Nᵀ, N·E]]   (Goldman §1.7.3)
//   i.e. for a unit-mass point P
//     Pseudo(P) = ( P − (b/h) F ; (h − b)/h )  ~  (hP − bF)/(h − b)
//     Persp(P)  = ( P − (b/h) E ; (h − b)/h )  ~  (hP − bE)/(h − b).
//   perspective<T>::apply uses these closed forms; apply_by_construction runs the
//   dual quaternion products themselves; to_mat4 returns M/h.
//
// * Quaternions (Goldman §1.7.1, Goldman 2013). q = cos(θ/2) O + sin(θ/2) N and x ↦ q x q rotate
//   the O–N plane of R⁴ by θ (distance along N becomes mass at O). Orthogonal projection of
//   q (O + p) q onto S_θ : N·x = −tan(θ/2) is the perspective from E_θ = cot θ N. In general
//   position a similarity σ carries (E, S) to (E_θ, S_θ). quaternion_perspective<T>
//   implements it; its homogeneous results equal M_persp/h exactly as well
//   (OrthProj(S_θ)·Rot(θ) = M_persp(E_θ, S_θ)/h_θ with h_θ = csc θ, verified numerically).
//
// Nothing here ever divides by a mass: results are homogeneous mass-points (point<T>).
#pragma once

#include <cmath>
#include <optional>

#include "config.hpp"
#include "dual_quaternion.hpp"
#include "elements.hpp"
#include "geometry.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vec3.hpp"

namespace dualq {

namespace detail {

/// The point/plane sandwich X ↦ q X q† (Goldman §1.4.1), written out for the perspective
/// construction.
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> perspective_point_sandwich(const dual_quaternion<T>& q,
                                                                      const dual_quaternion<T>& x) noexcept {
  return q * x * combined_conjugate(q);
}

/// The dual translation D∘T_t∘D: X ↦ D(T_t D(X) T_t†); on mass-points
/// m O + ε p ↦ (m − t·p) O + ε p (Goldman §1.7.2).
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> perspective_dual_translation(const vec3<T>& t,
                                                                        const dual_quaternion<T>& x) noexcept {
  return dual_of(perspective_point_sandwich(dual_quaternion<T>::translation(t), dual_of(x)));
}

/// Orthogonal projection of a mass-point onto the plane S = N + ε d O with unit N:
///   proj_S(X) = (X − S X* S)/2  (Goldman §1.4.6, 1.7.3). Mass is kept.
template <class T>
[[nodiscard]] constexpr dual_quaternion<T> perspective_orthogonal_projection(const dual_quaternion<T>& s,
                                                                             const dual_quaternion<T>& x) noexcept {
  return T(0.5) * (x - s * quaternion_conjugate(x) * s);
}

/// The eye height h = N·E + d (unit N) is indistinguishable from 0: |h| is within the
/// rounding noise of coordinates of the scene's size, 64 ε (|E|∞ + |d|), or at most
/// `min_height`, or not finite, or so small that 1/h overflows (a scene of subnormal size).
/// (An eye computed to lie on S, e.g. the foot Q + (E − Q)
/// projected, carries rounding errors of up to ~40 ε (|E|∞ + |d|) in h, measured on 10⁵
/// random scenes; the factor 64 covers them.)
/// The screen through `through` with normal `normal`, its offset −N̂·Q formed with the unit
/// normal (a tiny or huge normal would make N·Q under- or overflow and h meaningless); the
/// normal as given when it has no direction (the builders then reject it).
template <class T>
[[nodiscard]] plane<T> perspective_screen_through(const vec3<T>& through, const vec3<T>& normal) noexcept {
  const std::optional<vec3<T>> unit = try_normalize(normal);
  return plane<T>::from_point_normal(through, unit ? *unit : normal);
}
template <class T>
[[nodiscard]] bool perspective_height_is_degenerate(T height, T eye_size, T offset, T min_height) noexcept {
  const T noise = T(64) * epsilon<T> * (eye_size + std::fabs(offset));
  return !(std::fabs(height) > noise) || !(std::fabs(height) > min_height) || !std::isfinite(height) ||
         !std::isfinite(T(1) / height);
}

}  // namespace detail

/// A perspective projection or a pseudo-perspective from an eye E onto a plane S
/// (Goldman §1.7.3, 1.7.4), built the book's way from duality and translations.
///
/// Build it with projection(eye, plane) / pseudo(eye, plane) (asserting h ≠ 0) or with the
/// checked twins try_projection / try_pseudo. The plane's normal need not be unit (it is
/// normalized; its orientation is kept). Apply it to mass-points with apply / try_apply; the
/// result is always the homogeneous mass-point of M/h (the scaling of the file comment).
/// Trivially copyable value type.
template <class T>
class perspective {
 public:
  /// Which map: the singular perspective projection onto S, or the nonsingular
  /// pseudo-perspective that keeps depth.
  enum class kind : unsigned char { projection,
                                    pseudo };

  // ---- construction -----------------------------------------------------------------------

  /// The perspective projection from `eye` onto `screen` (Goldman §1.7.3), or empty when the eye
  /// lies on the screen (h = 0 to working precision, see below), the screen normal is zero,
  /// or an input is not finite. "h = 0" means |h| ≤ max(min_height, 64 ε (|E|∞ + |d|)) with
  /// the normalized plane (N; d): the rounding noise of coordinates of the scene's size. So
  /// an eye 1e-12 from a plane near the unit cube is accepted in double (and the projection
  /// is accurate there), rejected in float.
  [[nodiscard]] static std::optional<perspective> try_projection(const vec3<T>& eye, const plane<T>& screen,
                                                                 T min_height = T(0)) noexcept {
    return make(kind::projection, eye, screen, min_height);
  }
  /// As try_projection, the screen given by a point `through` on it and a normal `normal`.
  [[nodiscard]] static std::optional<perspective> try_projection(const vec3<T>& eye, const vec3<T>& through,
                                                                 const vec3<T>& normal, T min_height = T(0)) noexcept {
    return make(kind::projection, eye, screen_through(through, normal), min_height);
  }
  /// The perspective projection from `eye` onto `screen` (Goldman §1.7.3).
  /// Precondition: h ≠ 0 and the screen normal ≠ 0 (asserted, see try_projection); if the
  /// handler returns, yields the map from the eye moved to height 1 above its foot on the
  /// normalized screen (a zero or non-finite normal is replaced by e_z, offset 0; a
  /// non-finite eye by O): finite and defined, never NaN.
  [[nodiscard]] static perspective projection(const vec3<T>& eye, const plane<T>& screen) noexcept {
    return make_or_fallback(kind::projection, eye, screen, "perspective::projection: eye on the screen plane (h = 0) or zero screen normal");
  }
  /// As projection(eye, screen), the screen given by a point on it and a normal.
  [[nodiscard]] static perspective projection(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal) noexcept {
    return projection(eye, screen_through(through, normal));
  }

  /// The pseudo-perspective from `eye` onto `screen` (Goldman §1.7.4), or empty exactly when
  /// try_projection is.
  [[nodiscard]] static std::optional<perspective> try_pseudo(const vec3<T>& eye, const plane<T>& screen,
                                                             T min_height = T(0)) noexcept {
    return make(kind::pseudo, eye, screen, min_height);
  }
  /// As try_pseudo, the screen given by a point on it and a normal.
  [[nodiscard]] static std::optional<perspective> try_pseudo(const vec3<T>& eye, const vec3<T>& through,
                                                             const vec3<T>& normal, T min_height = T(0)) noexcept {
    return make(kind::pseudo, eye, screen_through(through, normal), min_height);
  }
  /// The pseudo-perspective Pseudo = T_F ∘ D ∘ T_{N/h} ∘ D ∘ T_{−F} (Goldman §1.7.4).
  /// Precondition: as projection (asserted; the same fallback, with kind pseudo).
  /// det(to_mat4()) = 1: all factors are translations and the shear D∘T∘D.
  [[nodiscard]] static perspective pseudo(const vec3<T>& eye, const plane<T>& screen) noexcept {
    return make_or_fallback(kind::pseudo, eye, screen, "perspective::pseudo: eye on the screen plane (h = 0) or zero screen normal");
  }
  /// As pseudo(eye, screen), the screen given by a point on it and a normal.
  [[nodiscard]] static perspective pseudo(const vec3<T>& eye, const vec3<T>& through, const vec3<T>& normal) noexcept {
    return pseudo(eye, screen_through(through, normal));
  }

  // ---- data -------------------------------------------------------------------------------

  [[nodiscard]] constexpr kind type() const noexcept { return kind_; }
  [[nodiscard]] constexpr bool is_pseudo() const noexcept { return kind_ == kind::pseudo; }
  /// The eye E.
  [[nodiscard]] constexpr vec3<T> eye() const noexcept { return eye_; }
  /// The screen S with unit normal N and offset d = −N·Q (orientation as given).
  [[nodiscard]] constexpr plane<T> screen() const noexcept { return {normal_, offset_}; }
  /// The signed eye height h = (E − Q)·N = N·E + d.
  [[nodiscard]] constexpr T height() const noexcept { return height_; }
  /// The foot of the eye on the screen, F = E − h N.
  [[nodiscard]] constexpr vec3<T> foot() const noexcept { return foot_; }
  /// The point the images are aimed from: E for the projection, F for the pseudo-perspective
  /// (the closed forms are X − (b/h)·center, see apply).
  [[nodiscard]] constexpr vec3<T> center() const noexcept { return kind_ == kind::projection ? eye_ : foot_; }

  // ---- application (closed forms, the fast path) ------------------------------------------

  /// The image of the mass-point X = (p; m), homogeneous, never divided (Goldman §1.7.3/1.7.4):
  ///   b = N·p + m d,  projection: (p − (b/h) E ; m − b/h),  pseudo: (p − (b/h) F ; m − b/h),
  /// which is M_persp/h resp. M_pseudo/h applied to (p; m); for m = 1 the affine image is
  /// (hP − bE)/(h − b) resp. (hP − bF)/(h − b). A point on the vanishing plane (b = h·m,
  /// the plane through E parallel to S) gets mass 0: its image is a direction.
  /// Precondition: the image is not the zero vector, i.e. for the projection X is not the
  /// eye (asserted; see try_apply). If the handler returns, yields that (zero) image.
  [[nodiscard]] constexpr point<T> apply(const point<T>& x) const noexcept {
    DUALQ_ASSERT(!image_is_zero(x), "perspective::apply: the eye (or the zero vector) has no image");
    return image(x);
  }
  /// The image of the direction v, i.e. of the point at infinity (v; 0): for the projection
  /// its vanishing point on S (mass −N·v/h; a direction again when v ∥ S).
  /// Precondition: v ≠ 0 (asserted; yields the zero image).
  [[nodiscard]] constexpr point<T> apply(const vec3<T>& direction) const noexcept { return apply(point<T>::at_infinity(direction)); }
  /// The image of X as apply, or empty when it is the zero homogeneous vector: for the
  /// projection, exactly when X represents the eye, |p − m E|∞ ≤ 8 ε (|p|∞ + |m| |E|∞)
  /// (this includes X = 0); for the pseudo-perspective (nonsingular) only when X = 0. Empty
  /// also when the image is not representable (b/h beyond the range of T: a point far from
  /// the screen seen from an eye very close to it).
  [[nodiscard]] constexpr std::optional<point<T>> try_apply(const point<T>& x) const noexcept {
    if (image_is_zero(x)) return std::nullopt;
    const point<T> result = image(x);
    if (!detail::is_finite(result.weighted_position) || !detail::is_finite(result.mass))
      return std::nullopt;
    return result;
  }

  /// The 4x4 matrix of the map on homogeneous columns (p; m), column-major like GLM: its
  /// columns are the images of ε e_x, ε e_y, ε e_z and O (Goldman §1.9.2). It is exactly
  ///   M_persp/h = [[I − E Nᵀ/h, (N·Q) E/h], [−Nᵀ/h, N·E/h]]  (projection, rank 3) or
  ///   M_pseudo/h = [[I − F Nᵀ/h, (N·Q) F/h], [−Nᵀ/h, N·E/h]] (pseudo, nonsingular),
  /// with N·Q = −d. Multiply by h() for the classical matrices of Goldman §1.7.3/1.7.4.
  [[nodiscard]] constexpr mat4<T> to_mat4() const noexcept {
    mat4<T> m = mat4<T>::zero();
    const vec3<T> columns[3] = {vec3<T>::unit_x(), vec3<T>::unit_y(), vec3<T>::unit_z()};
    for (std::size_t j = 0; j < 3; ++j) store_column(m, j, image(point<T>::at_infinity(columns[j])));
    store_column(m, 3, image(point<T>::at(vec3<T>::zero())));
    return m;
  }

  // ---- the book's construction (dual quaternion products) ---------------------------------

  /// The image of the mass-point X = m O + ε p by the construction itself (Goldman §1.7.4/1.7.3):
  ///   Y = T_F D( T_{N/h} D( T_{−F} X T_{−F}† ) T_{N/h}† ) T_F†      (pseudo-perspective)
  ///   (Y − S Y* S)/2 with S = N + ε d O = N − ε(N·Q)              (projection)
  /// where T_t = O + ε t/2 and D(q0 + ε q1) = q1 + ε q0. Equals embed(apply(extract_point(X)))
  /// up to rounding; slower (about a dozen dual quaternion products). Never asserts.
  [[nodiscard]] constexpr dual_quaternion<T> apply_by_construction(const dual_quaternion<T>& x) const noexcept {
    const dual_quaternion<T> to_foot = dual_quaternion<T>::translation(foot_);
    const dual_quaternion<T> from_foot = dual_quaternion<T>::translation(-foot_);
    const dual_quaternion<T> moved = detail::perspective_point_sandwich(from_foot, x);
    const dual_quaternion<T> sheared = detail::perspective_dual_translation(inverse_height_ * normal_, moved);
    const dual_quaternion<T> pseudo_image = detail::perspective_point_sandwich(to_foot, sheared);
    if (kind_ == kind::pseudo) return pseudo_image;
    return detail::perspective_orthogonal_projection(embed(screen()), pseudo_image);
  }
  /// apply_by_construction on a mass-point: extract_point(apply_by_construction(embed(x))).
  [[nodiscard]] constexpr point<T> apply_by_construction(const point<T>& x) const noexcept {
    return extract_point(apply_by_construction(embed(x)));
  }

 private:
  [[nodiscard]] static plane<T> screen_through(const vec3<T>& through, const vec3<T>& normal) noexcept {
    return detail::perspective_screen_through(through, normal);
  }
  constexpr perspective(kind k, const vec3<T>& eye, const vec3<T>& normal, T offset, T height) noexcept
      : kind_(k), eye_(eye), normal_(normal), offset_(offset), height_(height),
        inverse_height_(T(1) / height), foot_(eye - height * normal) {}

  [[nodiscard]] static std::optional<perspective> make(kind k, const vec3<T>& eye, const plane<T>& screen, T min_height) noexcept {
    const std::optional<plane<T>> unit_screen = try_normalize(screen);
    if (!unit_screen || !std::isfinite(length(eye))) return std::nullopt;
    const vec3<T> normal = unit_screen->normal;
    const T offset = unit_screen->offset;
    const T height = dot(normal, eye) + offset;
    if (detail::perspective_height_is_degenerate(height, max_abs(eye), offset, min_height)) return std::nullopt;
    return perspective(k, eye, normal, offset, height);
  }

  [[nodiscard]] static perspective make_or_fallback(kind k, const vec3<T>& eye, const plane<T>& screen, const char* message) noexcept {
    const std::optional<perspective> made = make(k, eye, screen, T(0));
    static_cast<void>(message);  // unused when DUALQ_ASSERT is compiled out (NDEBUG)
    DUALQ_ASSERT(made.has_value(), message);
    if (made) return *made;
    // Fallback: an eye at height 1 above the foot of the given eye (or above O) on the
    // normalized plane — a defined, finite map. A zero normal falls back to the plane z = 0.
    const std::optional<plane<T>> unit_screen = try_normalize(screen);
    const vec3<T> normal = unit_screen ? unit_screen->normal : vec3<T>::unit_z();
    const T offset = unit_screen ? unit_screen->offset : T(0);
    const vec3<T> finite_eye = std::isfinite(length(eye)) ? eye : vec3<T>::zero();
    const vec3<T> foot = finite_eye - (dot(normal, finite_eye) + offset) * normal;
    return perspective(k, foot + normal, normal, offset, T(1));
  }

  [[nodiscard]] constexpr point<T> image(const point<T>& x) const noexcept {
    const T ratio = (dot(normal_, x.weighted_position) + x.mass * offset_) * inverse_height_;  // b/h
    return {x.weighted_position - ratio * center(), x.mass - ratio};
  }

  [[nodiscard]] constexpr bool image_is_zero(const point<T>& x) const noexcept {
    if (kind_ == kind::pseudo)
      return x.mass == T(0) && x.weighted_position == vec3<T>::zero();
    const vec3<T> r = x.weighted_position - x.mass * eye_;
    const T scale = max_abs(x.weighted_position) + abs_of(x.mass) * max_abs(eye_);
    return max_abs(r) <= T(8) * epsilon<T> * scale;
  }

  [[nodiscard]] static constexpr T abs_of(T v) noexcept { return v < T(0) ? -v : v; }
  static constexpr void store_column(mat4<T>& m, std::size_t j, const point<T>& p) noexcept {
    m(0, j) = p.weighted_position.x;
    m(1, j) = p.weighted_position.y;
    m(2, j) = p.weighted_position.z;
    m(3, j) = p.mass;
  }

  kind kind_;
  vec3<T> eye_;
  vec3<T> normal_;  // unit
  T offset_;        // d = −N·Q
  T height_;        // h = N·E + d
  T inverse_height_;
  vec3<T> foot_;  // F = E − h N
};

using perspectivef = perspective<float>;
using perspectived = perspective<double>;

// ---- the quaternion form (Goldman §1.7.1) ------------------------------------------------------

/// Perspective by rotations in 4 dimensions (Goldman §1.7.1, Goldman 2013). The unit quaternion
///   q = cos(θ/2) O + sin(θ/2) N
/// acts by x ↦ q x q (the same q on both sides): it rotates the O–N plane by θ,
///   (m, z) ↦ (m cos θ − z sin θ, m sin θ + z cos θ)   (mass m, height z = x·N),
/// and fixes N⊥; on columns (p; m) its matrix is orthogonal with det 1:
///   [[I + (cos θ − 1) N Nᵀ, sin θ N], [−sin θ Nᵀ, cos θ]].
/// Theorem (Goldman §1.7.1): for θ ∈ (0, π), orthogonal projection onto S_θ : N·x = −tan(θ/2) of
/// q (O + p) q is the perspective projection of p from E_θ = cot θ N onto S_θ (h_θ = csc θ).
/// General position: the similarity σ(x) = cot θ N + (csc θ/h)(x − E), with N flipped so that
/// h > 0, carries E to E_θ and S to S_θ; then Persp(P) = σ⁻¹(proj_{S_θ}(q σ(P) q)).
/// The homogeneous result equals perspective<T>::projection(E, S).apply(P) exactly
/// (both are M_persp/h), for every θ. Trivially copyable value type.
template <class T>
class quaternion_perspective {
 public:
  /// The rotor q = cos(θ/2) O + sin(θ/2) N for a unit N (not normalized here).
  [[nodiscard]] static quaternion<T> rotor(T angle, const vec3<T>& unit_normal) noexcept {
    return quaternion<T>::from_parts(std::cos(angle / T(2)), std::sin(angle / T(2)) * unit_normal);
  }
  /// x ↦ q x q (Goldman §1.7.1).
  [[nodiscard]] static constexpr quaternion<T> sandwich(const quaternion<T>& q, const quaternion<T>& x) noexcept { return q * x * q; }
  /// The orthogonal 4x4 matrix of x ↦ q x q on columns (p; m), q = rotor(θ, N), unit N:
  ///   [[I + (cos θ − 1) N Nᵀ, sin θ N], [−sin θ Nᵀ, cos θ]]      (Goldman §1.7.1)
  [[nodiscard]] static mat4<T> rotation_matrix(T angle, const vec3<T>& unit_normal) noexcept {
    const T c = std::cos(angle), s = std::sin(angle);
    const T n[3] = {unit_normal.x, unit_normal.y, unit_normal.z};
    mat4<T> m = mat4<T>::identity();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) m(i, j) += (c - T(1)) * n[i] * n[j];
      m(i, 3) = s * n[i];
      m(3, i) = -s * n[i];
    }
    m(3, 3) = c;
    return m;
  }

  /// The canonical placement (Goldman §1.7.1): eye E_θ = cot θ N, screen S_θ : N·x = −tan(θ/2),
  /// or empty unless θ ∈ (0, π), N ≠ 0 (N is normalized) and cot θ, csc θ are representable
  /// (θ = denorm_min has csc θ = ∞).
  [[nodiscard]] static std::optional<quaternion_perspective> try_canonical(T angle, const vec3<T>& normal) noexcept {
    const std::optional<vec3<T>> n = try_normalize(normal);
    if (!n || !(angle > T(0)) || !(angle < detail::pi<T>) || std::sin(angle) <= T(0))
      return std::nullopt;
    const T cot = std::cos(angle) / std::sin(angle), csc = T(1) / std::sin(angle);
    if (!std::isfinite(cot) || !std::isfinite(csc)) return std::nullopt;
    return quaternion_perspective(angle, *n, cot * *n, csc);
  }
  /// try_canonical; precondition θ ∈ (0, π), N ≠ 0 (asserted; falls back to θ = π/2, N = e_z).
  [[nodiscard]] static quaternion_perspective canonical(T angle, const vec3<T>& normal) noexcept {
    auto made = try_canonical(angle, normal);
    DUALQ_ASSERT(made.has_value(), "quaternion_perspective::canonical: need angle in (0, pi) and a nonzero normal");
    return made ? *made : *try_canonical(detail::pi<T> / T(2), vec3<T>::unit_z());
  }

  /// The perspective from `eye` onto `screen` in general position through the similarity σ
  /// (Goldman §1.7.1), with the rotation angle θ ∈ (0, π) (default π/2: E ↦ O, S ↦ N·x = −1).
  /// Empty when perspective<T>::try_projection(eye, screen) is, or θ ∉ (0, π).
  [[nodiscard]] static std::optional<quaternion_perspective> try_general(const vec3<T>& eye, const plane<T>& screen,
                                                                         T angle = detail::pi<T> / T(2)) noexcept {
    const auto dq_form = perspective<T>::try_projection(eye, screen);
    if (!dq_form || !(angle > T(0)) || !(angle < detail::pi<T>) || std::sin(angle) <= T(0))
      return std::nullopt;
    const T h = dq_form->height();
    const vec3<T> n = h > T(0) ? dq_form->screen().normal : -dq_form->screen().normal;  // h > 0
    return quaternion_perspective(angle, n, eye, std::fabs(h));
  }
  /// try_general; precondition as try_general (asserted; falls back to the canonical θ = π/2,
  /// N = e_z placement).
  [[nodiscard]] static quaternion_perspective general(const vec3<T>& eye, const plane<T>& screen,
                                                      T angle = detail::pi<T> / T(2)) noexcept {
    auto made = try_general(eye, screen, angle);
    DUALQ_ASSERT(made.has_value(), "quaternion_perspective::general: eye on the screen, zero normal, or angle not in (0, pi)");
    return made ? *made : *try_canonical(detail::pi<T> / T(2), vec3<T>::unit_z());
  }

  [[nodiscard]] constexpr T angle() const noexcept { return angle_; }
  /// The unit normal N, oriented so that the eye is on its positive side (h > 0).
  [[nodiscard]] constexpr vec3<T> normal() const noexcept { return normal_; }
  [[nodiscard]] constexpr vec3<T> eye() const noexcept { return eye_; }
  /// h = (E − Q)·N > 0.
  [[nodiscard]] constexpr T height() const noexcept { return height_; }
  /// The screen N·x + d = 0 (unit N as normal()).
  [[nodiscard]] constexpr plane<T> screen() const noexcept { return {normal_, height_ - dot(normal_, eye_)}; }
  /// q = cos(θ/2) O + sin(θ/2) N.
  [[nodiscard]] quaternion<T> rotor() const noexcept { return rotor(angle_, normal_); }
  /// The canonical eye E_θ = cot θ N.
  [[nodiscard]] vec3<T> canonical_eye() const noexcept { return (std::cos(angle_) / std::sin(angle_)) * normal_; }

  /// σ⁻¹(proj_{S_θ}(q σ(X) q)) for the mass-point X = (p; m), homogeneous (Goldman §1.7.1):
  ///   σ(p; m) = (λ p + m (E_θ − λ E); m),  λ = csc θ / h,
  ///   y = q (m O + σp) q,   proj_{S_θ}(y; μ) = (y − (N·y + μ tan(θ/2)) N; μ),
  ///   σ⁻¹(z; μ) = ((z − μ E_θ)/λ + μ E; μ).
  /// Equals perspective<T>::projection(eye, screen).apply(X) (M_persp/h) up to rounding; the
  /// eye itself maps to the zero vector here (no assertion: this is the construction).
  [[nodiscard]] point<T> apply(const point<T>& x) const noexcept {
    const T s = std::sin(angle_);
    const T lambda = T(1) / (s * height_);
    const vec3<T> e_theta = canonical_eye();
    const vec3<T> sigma_p = lambda * x.weighted_position + x.mass * (e_theta - lambda * eye_);
    const quaternion<T> q = rotor();
    const quaternion<T> y = sandwich(q, quaternion<T>::from_parts(x.mass, sigma_p));
    const T mu = y.w;
    const vec3<T> yv = y.vector();
    const vec3<T> z = yv - (dot(normal_, yv) + mu * std::tan(angle_ / T(2))) * normal_;
    return {(s * height_) * (z - mu * e_theta) + mu * eye_, mu};
  }

  /// The 4x4 matrix of apply (columns: images of ε e_x, ε e_y, ε e_z, O): equal to
  /// perspective<T>::projection(eye, screen).to_mat4() = M_persp/h.
  [[nodiscard]] mat4<T> to_mat4() const noexcept {
    mat4<T> m = mat4<T>::zero();
    const point<T> columns[4] = {point<T>::at_infinity(vec3<T>::unit_x()), point<T>::at_infinity(vec3<T>::unit_y()),
                                 point<T>::at_infinity(vec3<T>::unit_z()), point<T>::at(vec3<T>::zero())};
    for (std::size_t j = 0; j < 4; ++j) {
      const point<T> p = apply(columns[j]);
      m(0, j) = p.weighted_position.x;
      m(1, j) = p.weighted_position.y;
      m(2, j) = p.weighted_position.z;
      m(3, j) = p.mass;
    }
    return m;
  }

 private:
  quaternion_perspective(T angle, const vec3<T>& unit_normal, const vec3<T>& eye, T height) noexcept
      : angle_(angle), normal_(unit_normal), eye_(eye), height_(height) {}

  T angle_;
  vec3<T> normal_;  // unit, eye on the positive side
  vec3<T> eye_;
  T height_;  // > 0
};

}  // namespace dualq
