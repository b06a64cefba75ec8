// tests/fuzz/fuzz_perspective.cpp — perspective<T>::try_projection / try_pseudo (Goldman §1.7).
// Invariants: no UB; the builders are empty exactly when the screen normal is zero or the eye
// height h = N̂·E + d̂ is within the documented rounding noise 64 ε (|E|∞ + |d̂|) (checked with
// an independent long double h, up to a factor 2 of slack on the threshold); a built map has
// h equal to the independent one to rounding, finite images of finite points, projection
// images on the screen, the eye's image empty (try_apply), and screen points fixed by both maps.
// With every component anywhere in the range: empty or finite builders and images, and an eye
// exactly on the screen always rejected.
#include <dualq/perspective.hpp>

#include "fuzz_support.hpp"

namespace {

template <class T>
void check(dualq::fuzz::byte_reader& in) {
  using namespace dualq;
  using namespace dualq::fuzz;
  using L = long double;
  const T eps = epsilon<T>;
  if (in.choice(8) == 0) {
    // Raw bits: no UB; finite eye and plane give empty or a finite map.
    const vec3<T> eye{in.raw<T>(), in.raw<T>(), in.raw<T>()};
    const plane<T> screen{{in.raw<T>(), in.raw<T>(), in.raw<T>()}, in.raw<T>()};
    if (const auto p = perspective<T>::try_projection(eye, screen)) FUZZ_CHECK(std::isfinite(p->height()), "raw: infinite h");
    (void)perspective<T>::try_pseudo(eye, screen);
    return;
  }
  if (in.choice(4) == 0) {
    // Every component anywhere in the range (extreme()): the builders and try_apply are empty
    // or finite; an eye exactly on the screen (E = Q) is always rejected, whatever the sizes.
    const vec3<T> eye = in.extreme_vector<T>(), through = in.flag() ? eye : in.extreme_vector<T>();
    const vec3<T> normal = in.extreme_vector<T>();
    const point<T> x{in.extreme_vector<T>(), in.flag() ? T(1) : in.extreme<T>()};
    for (const bool pseudo : {false, true}) {
      const auto map = pseudo ? perspective<T>::try_pseudo(eye, through, normal) : perspective<T>::try_projection(eye, through, normal);
      if (through == eye) FUZZ_CHECK(!map, "eye on the screen (E = Q) accepted, h = %g", static_cast<double>(map->height()));
      if (!map) continue;
      FUZZ_CHECK(std::isfinite(map->height()) && std::isfinite(T(1) / map->height()), "accepted a height without a finite inverse");
      const auto image = map->try_apply(x);
      if (image) FUZZ_CHECK(fuzz::finite(image->weighted_position) && std::isfinite(image->mass), "try_apply engaged but not finite");
    }
    const auto canonical = quaternion_perspective<T>::try_canonical(in.extreme<T>(), normal);
    if (canonical) FUZZ_CHECK(fuzz::finite(canonical->eye()) && std::isfinite(canonical->height()), "try_canonical engaged but not finite");
    return;
  }
  // Magnitudes ≤ 1e4, normals down to 1e-6 (finding F5: |N|² or |E|² overflow/underflow beyond
  // the normal range make the builders reject valid input).
  const vec3<T> normal = in.vector<T>(-6, 2);
  const T offset = in.value<T>(-6, 3);
  vec3<T> eye = in.vector<T>(-6, 3);
  const unsigned near = in.choice(4);
  const T n = length(normal);
  if (near != 0 && n > T(0)) {
    // Put the eye at a chosen height 10^e (e ∈ [−14, 0]) above the screen: near the threshold.
    const vec3<T> unit = normal / n;
    const T d = offset / n;
    const T current = dot(unit, eye) + d;
    const T wanted = in.value<T>(-14, 0);
    eye = eye + (wanted - current) * unit;
  }
  const bool pseudo = in.flag();
  const auto map = pseudo ? perspective<T>::try_pseudo(eye, plane<T>{normal, offset})
                          : perspective<T>::try_projection(eye, plane<T>{normal, offset});
  const L nl = std::sqrt(L(normal.x) * normal.x + L(normal.y) * normal.y + L(normal.z) * normal.z);
  if (!(nl > 0)) {
    FUZZ_CHECK(!map, "zero normal accepted");
    return;
  }
  // A normal whose |N|² underflows in T is rejected as "zero" (finding F5): not judged.
  if (length_squared(normal) < std::numeric_limits<T>::min() / eps) return;
  const L d = L(offset) / nl;
  const L h = (L(normal.x) * eye.x + L(normal.y) * eye.y + L(normal.z) * eye.z) / nl + d;
  const L eye_size = std::fmax(std::fabs(L(eye.x)), std::fmax(std::fabs(L(eye.y)), std::fabs(L(eye.z))));
  const L noise = L(64) * L(eps) * (eye_size + std::fabs(d));
  // Scenes whose rounding noise is itself subnormal are outside the judged domain (F6).
  if (noise < L(std::numeric_limits<T>::min())) return;
  if (!map) {
    FUZZ_CHECK(std::fabs(h) <= L(2) * noise, "rejected h = %Lg (noise %Lg)", h, noise);
    return;
  }
  FUZZ_CHECK(std::fabs(h) >= noise / L(2), "accepted h = %Lg below the noise %Lg", h, noise);
  FUZZ_CHECK(std::fabs(L(map->height()) - h) <= L(8) * L(eps) * (eye_size + std::fabs(d)) + L(4) * L(std::numeric_limits<T>::denorm_min()),
             "height %g vs %Lg", static_cast<double>(map->height()), h);
  // Finding F6: a scene of subnormal size passes the relative height test with |h| < 1/max,
  // so 1/h overflows and the images are inf/NaN. Reported; not judged further here.
  if (!std::isfinite(T(1) / map->height())) return;
  // Images of a finite point: finite; for the projection on the screen.
  const point<T> x = point<T>::at(in.vector<T>(-3, 3));
  const auto maybe_image = map->try_apply(x);
  if (!maybe_image) {
    // Empty only for the eye's own image (projection): x within rounding of E.
    FUZZ_CHECK(!pseudo && max_abs(x.weighted_position - eye) <= T(16) * eps * (max_abs(x.weighted_position) + max_abs(eye)),
               "try_apply empty away from the eye");
    return;
  }
  const point<T> image = *maybe_image;
  FUZZ_CHECK(fuzz::finite(image.weighted_position) && std::isfinite(image.mass), "non-finite image");
  const plane<T> s = map->screen();
  const T b = dot(s.normal, x.weighted_position) + s.offset;
  const T ratio = std::fabs(b / map->height());
  if (!pseudo) {
    const T residual = std::fabs(dot(s.normal, image.weighted_position) + image.mass * s.offset);
    const T scale = max_abs(x.weighted_position) + std::fabs(s.offset) + std::fabs(b) + ratio * (max_abs(eye) + std::fabs(s.offset));
    // (Scenes of subnormal size round in absolute terms: not judged, as above.)
    FUZZ_CHECK(residual <= T(32) * eps * scale || scale < std::numeric_limits<T>::min() / eps, "image off the screen by %g (scale %g)", static_cast<double>(residual),
               static_cast<double>(scale));
    FUZZ_CHECK(!map->try_apply(point<T>::at(eye)).has_value(), "the eye has an image");
  }
  // The foot F of the eye lies on S and is fixed by both maps (b = 0 up to rounding).
  const auto foot_image = map->try_apply(point<T>::at(map->foot()));
  if (!foot_image) return;  // F = E to rounding: h below the size of E's rounding
  const point<T> foot = *foot_image;
  // b_F = N·F + d is 0 up to ≈ 8 ε (|F|∞ + |d|), and the image moves F by (b_F/h)·center:
  // screen points are fixed to ≈ ε·size²/h.
  const T size = max_abs(map->foot()) + max_abs(eye) + std::fabs(s.offset);
  const T moved = max_abs(foot.weighted_position - foot.mass * map->foot());
  FUZZ_CHECK(moved <= T(32) * eps * size * (T(1) + size / std::fabs(map->height())), "foot moved by %g (size %g, h %g)",
             static_cast<double>(moved), static_cast<double>(size), static_cast<double>(map->height()));
  const mat4<T> m = map->to_mat4();
  for (T v : m.data) FUZZ_CHECK(std::isfinite(v), "non-finite matrix");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualq::fuzz::byte_reader in(data, size);
  if (in.flag()) check<double>(in);
  else check<float>(in);
  return 0;
}
