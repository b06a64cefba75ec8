// dualq/glsl.hpp — the text of dualq/glsl/dualq.glsl as a C++ string (docs/glsl.md).
//
// GENERATED from include/dualq/glsl/dualq.glsl by cmake/embed_glsl.cmake (target
// dualq_glsl_hpp); do not edit. CTest (glsl_hpp_matches) checks it byte for byte.
// An engine prepends it to its shaders after their #version line:
//   std::string source = std::string("#version 450\n") + dualq::glsl_source + my_shader;
#pragma once

namespace dualq {

/// The GLSL companion (GLSL 3.30+, ESSL 3.00+, Vulkan GLSL 4.50), NUL-terminated.
inline constexpr char glsl_source[] = R"dualq_glsl(// dualq/glsl/dualq.glsl - dualq's dual quaternions in GLSL (docs/glsl.md).
//
// The GPU companion of the C++ headers, with their conventions unchanged (docs/conventions.md):
//   * a quaternion is a vec4 stored scalar first, (w, x, y, z) = w O + (x, y, z): in GLSL
//     components `.x` is the scalar w and `.yzw` the vector part - the memory layout of
//     dualq::quaternion<float>, so C++ values upload to a buffer unchanged;
//   * a dual quaternion is q0 + e q1, struct dualq_dual_quaternion { vec4 real; vec4 dual; }
//     (the layout of dualq::dual_quaternion<float>, 32 bytes in std140 and std430);
//   * the translation by t is O + e t/2 (Goldman, sec. 1.4.1);
//   * composition reads as the book writes it: dualq_mul(b, a) applies a first, then b;
//   * points, vectors and planes move by the sandwich q X q^+, lines by q L q* (Goldman, sec. 1.4.1);
//     dualq_transform picks the sandwich from the type of its argument, as in C++.
// Every function carries the formula of its C++ twin; docs/glsl.md has the table of names.
// The file is ASCII (GLSL 3.30 and ESSL 3.00 allow nothing else), so the formulas are spelled:
// e = epsilon (e^2 = 0), q* = quaternion conjugate, q^+ = combined conjugate (the dagger),
// conj(q) = dual conjugate, a . b = dot product, a x b = cross product, theta^ = theta + e d.
//
// Versions: GLSL 3.30 and later, GLSL ES 3.00 and later, and Vulkan GLSL 4.50 (SPIR-V), in any
// stage. The file has no #version line: the engine's shader begins with #version, then this
// text (prepended, or #include with GL_GOOGLE_include_directive / GL_ARB_shading_language_include).
// Every name starts with dualq_ or DUALQ_. Including the text twice is harmless (DUALQ_GLSL).
//
// Floating point: GLSL float is IEEE single precision, but implementations may flush
// denormals to zero and fuse multiply-adds (GLSL 4.60 sec. 4.7.1); the results equal
// dualq::...<float> within a few ulp of the magnitudes involved (tests/glsl/test_glsl_llvmpipe.cpp).
#ifndef DUALQ_GLSL
#define DUALQ_GLSL 1

#ifdef GL_ES
// Dual quaternions need single precision (a mediump translation keeps 3 decimal digits).
precision highp float;
precision highp int;
#endif

// The largest number of influences dualq_blend and dualq_skinning_blend take per call.
#define DUALQ_MAX_INFLUENCES 8

struct dualq_dual_quaternion {
  vec4 real;  // q0 = (w, x, y, z)
  vec4 dual;  // q1 = (w, x, y, z)
};
// The mass-point (p; m) = m O + e p: the point p/m, or the direction p when m = 0 (Goldman, sec. 1.3.1).
struct dualq_point {
  vec3 weighted_position;
  float mass;
};
// The plane {x : normal . x + offset = 0} = N + e d O (Goldman, sec. 1.3.2).
struct dualq_plane {
  vec3 normal;
  float offset;
};
// The Pluecker line (v, m) = v + e m with m = p x v for p on the line (Goldman, sec. 1.3.3).
struct dualq_line {
  vec3 direction;
  vec3 moment;
};

// ---- quaternions (Goldman, sec. 1.2.1) ------------------------------------------------------------

// Hamilton product: (m O + u)(n O + v) = (m n - u.v) O + m v + n u + u x v.
vec4 dualq_mul(vec4 a, vec4 b) {
  return vec4(a.x * b.x - dot(a.yzw, b.yzw), a.x * b.yzw + b.x * a.yzw + cross(a.yzw, b.yzw));
}
// q* = m O - v.
vec4 dualq_conjugate(vec4 q) { return vec4(q.x, -q.yzw); }
// The rotation by `angle` (radians, right-hand rule) about `axis` through the origin:
//   cos(theta/2) O + sin(theta/2) u,  u = axis/|axis|.  A zero axis gives the identity O.
vec4 dualq_quaternion_rotation(float angle, vec3 axis) {
  float n = length(axis);
  if (!(n > 0.0)) return vec4(1.0, 0.0, 0.0, 0.0);
  return vec4(cos(0.5 * angle), (sin(0.5 * angle) / n) * axis);
}
// The 3x3 rotation matrix of a unit quaternion (column-major, acts on column vectors):
//   [[1 - 2(y^2 + z^2), 2(xy - wz), 2(xz + wy)], [2(xy + wz), 1 - 2(x^2 + z^2), 2(yz - wx)],
//    [2(xz - wy), 2(yz + wx), 1 - 2(x^2 + y^2)]]   (rows written out).
mat3 dualq_to_mat3(vec4 q) {
  float w = q.x, x = q.y, y = q.z, z = q.w;
  return mat3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),   // column 0
              2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),   // column 1
              2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));  // column 2
}

// ---- dual quaternions: constructors (Goldman, sec. 1.4.1-1.4.3) -----------------------------------

// The identity motion O.
dualq_dual_quaternion dualq_identity() {
  return dualq_dual_quaternion(vec4(1.0, 0.0, 0.0, 0.0), vec4(0.0));
}
// The translation by t:  O + e t/2.
dualq_dual_quaternion dualq_translation(vec3 t) {
  return dualq_dual_quaternion(vec4(1.0, 0.0, 0.0, 0.0), vec4(0.0, 0.5 * t));
}
// The rotation by `angle` about `axis` through the origin: cos(theta/2) + sin(theta/2) u.
// A zero axis gives the identity (C++ asserts, then returns the identity).
dualq_dual_quaternion dualq_rotation(float angle, vec3 axis) {
  return dualq_dual_quaternion(dualq_quaternion_rotation(angle, axis), vec4(0.0));
}
// The screw: rotation by `angle` about the line `axis` with a translation by `distance` along
// its unit direction (Chasles):  cos(theta^/2) + sin(theta^/2) L^,  theta^ = theta + e d,  L^ = u + e m^:
//   q0 = cos(theta/2) + sin(theta/2) u,   q1 = -(d/2) sin(theta/2) + sin(theta/2) m^ + (d/2) cos(theta/2) u
// with (u, m^) = (v, m)/|v|. A line with zero direction gives the identity.
dualq_dual_quaternion dualq_screw(float angle, float distance, dualq_line axis) {
  float n = length(axis.direction);
  if (!(n > 0.0)) return dualq_identity();
  vec3 u = axis.direction / n;
  vec3 m = axis.moment / n;
  float c = cos(0.5 * angle), s = sin(0.5 * angle);
  float half_d = 0.5 * distance;
  return dualq_dual_quaternion(vec4(c, s * u), vec4(-half_d * s, s * m + (half_d * c) * u));
}
// The rotation by `angle` about the line `axis` (any position; Goldman, sec. 1.4.2):
//   T_a R T_a* = cos(theta/2) + sin(theta/2) L^,  the screw with distance 0.
dualq_dual_quaternion dualq_rotation(float angle, dualq_line axis) { return dualq_screw(angle, 0.0, axis); }
// The motion x -> R x + t (rotate first, then translate):  T_t R = R + e (t/2) R.
// Precondition: `rotation` is a unit quaternion.
dualq_dual_quaternion dualq_from_rotation_translation(vec4 rotation, vec3 t) {
  return dualq_dual_quaternion(rotation, dualq_mul(vec4(0.0, 0.5 * t), rotation));
}

// ---- algebra (Goldman, sec. 1.2) -------------------------------------------------------------------

// (p0 + e p1)(q0 + e q1) = p0 q0 + e (p0 q1 + p1 q0): applies q first, then p.
dualq_dual_quaternion dualq_mul(dualq_dual_quaternion p, dualq_dual_quaternion q) {
  return dualq_dual_quaternion(dualq_mul(p.real, q.real), dualq_mul(p.real, q.dual) + dualq_mul(p.dual, q.real));
}
// q* = q0* + e q1* (sandwiches lines; the inverse of a unit q).
dualq_dual_quaternion dualq_quaternion_conjugate(dualq_dual_quaternion q) {
  return dualq_dual_quaternion(dualq_conjugate(q.real), dualq_conjugate(q.dual));
}
// conj(q) = q0 - e q1.
dualq_dual_quaternion dualq_dual_conjugate(dualq_dual_quaternion q) {
  return dualq_dual_quaternion(q.real, -q.dual);
}
// q^+ = q0* - e q1* (sandwiches points and planes).
dualq_dual_quaternion dualq_combined_conjugate(dualq_dual_quaternion q) {
  return dualq_dual_quaternion(dualq_conjugate(q.real), -dualq_conjugate(q.dual));
}
// The translation t = 2 vec(q1 q0*) of the motion x -> R x + t. Precondition: q unit.
vec3 dualq_translation_part(dualq_dual_quaternion q) {
  return 2.0 * dualq_mul(q.dual, dualq_conjugate(q.real)).yzw;
}

// ---- renormalization (Goldman, sec. 1.5.2) ---------------------------------------------------------

// n^ = q/|q| = q0/|q0| + e (q1/|q0| - q0 (q0.q1)/|q0|^3): both unit conditions, |n0| = 1 and
// n0.n1 = 0; n^ moves points and planes exactly as q does. Where |q0|^2 is not a normal float
// (|q0| below ~1e-19 or above ~1e19) q is first divided by a power of two near max|q0_i|.
// Returns false (and the identity) when q0 = 0 (or is flushed to zero: GPUs may flush
// denormals), or q0 or the result is not finite.
bool dualq_try_normalize(dualq_dual_quaternion q, out dualq_dual_quaternion result) {
  result = dualq_identity();
  float n2 = dot(q.real, q.real);
  if (!(n2 >= 1.17549435e-38 && n2 <= 3.40282347e38)) {
    vec4 a = abs(q.real);
    float largest = max(max(a.x, a.y), max(a.z, a.w));
    if (!(largest > 0.0 && largest <= 3.40282347e38)) return false;
    float scale = exp2(floor(log2(largest)));
    q.real /= scale;
    q.dual /= scale;
    n2 = dot(q.real, q.real);
  }
  float inverse_n = 1.0 / sqrt(n2);
  // Orthogonalize the dual part against q0, then scale both parts by 1/|q0|.
  vec4 dual = q.dual - (dot(q.real, q.dual) / n2) * q.real;
  dualq_dual_quaternion n = dualq_dual_quaternion(inverse_n * q.real, inverse_n * dual);
  if (any(isinf(n.dual)) || any(isnan(n.dual))) return false;
  result = n;
  return true;
}
// The renormalized q/|q| (see dualq_try_normalize); the identity when that fails.
dualq_dual_quaternion dualq_normalize(dualq_dual_quaternion q) {
  dualq_dual_quaternion result;
  dualq_try_normalize(q, result);
  return result;
}

// ---- applying a motion (Goldman, sec. 1.4.1, 1.4.4, 1.4.5) -----------------------------------------

// q v q* = |q|^2 v + 2 w x (w x v + s v) for any quaternion q = s O + w.
vec3 dualq_detail_conjugate_vector(vec4 q, vec3 v) {
  return dot(q, q) * v + 2.0 * cross(q.yzw, cross(q.yzw, v) + q.x * v);
}
// The mass-point (p; m) moved by q X q^+:  (q0 p q0* + m t; |q0|^2 m),  t = 2 vec(q1 q0*).
// For a unit q the point p/m goes to R p/m + t; a direction (m = 0) is only rotated.
dualq_point dualq_transform(dualq_dual_quaternion q, dualq_point x) {
  return dualq_point(dualq_detail_conjugate_vector(q.real, x.weighted_position) + x.mass * dualq_translation_part(q),
                     dot(q.real, q.real) * x.mass);
}
// The vector v moved by q (e v) q^+ = e q0 v q0*: R v for a unit q. Translations do not move
// vectors. Normals and tangents are vectors here: a rotation is its own inverse transpose.
vec3 dualq_transform(dualq_dual_quaternion q, vec3 v) {
  return dualq_detail_conjugate_vector(q.real, v);
}
// The plane (N; d) moved by q P q^+:  (q0 N q0*; |q0|^2 d - 2 N . vec(q0* q1)), i.e. for a unit
// q (R N; d - (R N).t): the moved plane contains the moved points.
dualq_plane dualq_transform(dualq_dual_quaternion q, dualq_plane x) {
  return dualq_plane(dualq_detail_conjugate_vector(q.real, x.normal),
                     dot(q.real, q.real) * x.offset - 2.0 * dot(x.normal, dualq_mul(dualq_conjugate(q.real), q.dual).yzw));
}
// The line (v, m) moved by q L q*:  (q0 v q0*, q0 m q0* + 2 vec(q1 v q0*)), i.e. for a unit q
// (R v, R m + t x R v). Precondition: q unit (normalize first); otherwise the literal sandwich
// of the non-unit q is returned (finite, but not a Pluecker line).
dualq_line dualq_transform(dualq_dual_quaternion q, dualq_line x) {
  return dualq_line(dualq_detail_conjugate_vector(q.real, x.direction),
                    dualq_detail_conjugate_vector(q.real, x.moment) +
                        2.0 * dualq_mul(dualq_mul(q.dual, vec4(0.0, x.direction)), dualq_conjugate(q.real)).yzw);
}

// ---- matrices (Goldman, sec. 1.9.2) ----------------------------------------------------------------

// The 4x4 matrix of the motion x -> R x + t of a unit q: [[R, t], [0, 0, 0, 1]],
// R = dualq_to_mat3(q0), t = 2 vec(q1 q0*); column-major like GLSL and GLM. q and -q give
// the same matrix. Precondition: q unit (normalize first).
mat4 dualq_to_mat4(dualq_dual_quaternion q) {
  mat3 r = dualq_to_mat3(q.real);
  return mat4(vec4(r[0], 0.0), vec4(r[1], 0.0), vec4(r[2], 0.0), vec4(dualq_translation_part(q), 1.0));
}

// ---- interpolation (Goldman, sec. 1.6.2, 1.6.3) ----------------------------------------------------

// atan2(r, s) for r >= 0, in [0, pi], accurate to a few ulp relative (Cephes' atanf: reduction
// to |x| <= tan(pi/8), then x + x^3 P(x^2)). The built-in atan has no precision requirement
// in OpenGL and 4096 ulp in Vulkan; llvmpipe's errs by 2e-5 relative at small angles, which
// ScLERP would carry into the axis moment (docs/glsl.md).
float dualq_detail_angle(float r, float s) {
  float a = abs(s);
  if (!(r > 0.0)) return s < 0.0 ? 3.14159265358979 : 0.0;
  float base = 0.0, x;
  if (r > 2.414213562373095 * a) {
    base = 1.5707963267948966;
    x = -a / r;
  } else if (r > 0.4142135623730950 * a) {
    base = 0.7853981633974483;
    x = (r - a) / (r + a);
  } else {
    x = r / a;
  }
  float z = x * x;
  float y = base + ((((0.0805374449538 * z - 0.138776856032) * z + 0.199777106478) * z - 0.333329491539) * z * x + x);
  return s < 0.0 ? 3.14159265358979 - y : y;
}
// q^t for a unit q with scal q0 >= 0, in closed form (cos(ttheta^/2) + sin(ttheta^/2) L^). With
// q0 = (s, w), q1 = (s1, w1), r = |w|, phi = atan2(r, s) (dualq_detail_angle), u = w/r, d/2 = s (u.w1) - s1 r:
//   q^t = (cos tphi, sin tphi u) + e (-sin tphi t d/2, (sin tphi / r)(w1 - (u.w1) u) + cos tphi t (d/2) u)
// with sin(tphi)/r = sinc(tphi) t phi/r, never divided by sin(theta/2) alone (the C++ pow_of_unit_near).
dualq_dual_quaternion dualq_detail_pow_of_unit_near(dualq_dual_quaternion q, float t) {
  float s = q.real.x, s1 = q.dual.x;
  vec3 w = q.real.yzw, w1 = q.dual.yzw;
  float r = length(w);
  float phi = dualq_detail_angle(r, s);
  float x = t * phi;
  float cos_x = cos(x), sin_x = sin(x);
  // phi/r = (1/s)(1 - (r/s)^2/3 + ...) and sin x/x = 1 - x^2/6 + ...: series below 1e-4.
  float phi_over_r = r < 1e-4 ? (1.0 - (r * r) / (3.0 * s * s)) / s : phi / r;
  float sinc_x = abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : sin_x / x;
  float sin_x_over_r = sinc_x * t * phi_over_r;
  vec3 u = r > 0.0 ? w / r : vec3(0.0, 0.0, 1.0);  // any unit u when r = 0: it cancels
  float u_w1 = dot(u, w1);
  float t_half_d = t * (s * u_w1 - s1 * r);
  return dualq_dual_quaternion(vec4(cos_x, sin_x * u),
                               vec4(-sin_x * t_half_d, sin_x_over_r * (w1 - u_w1 * u) + (cos_x * t_half_d) * u));
}
// Screw linear interpolation of the unit a and b:  ScLERP(a, b; t) = a (a* b)^t,
// with b replaced by -b when a0.b0 < 0 (shortest path). Evaluated from the nearer end, so t = 0
// gives a and t = 1 gives +-b exactly. Precondition: a and b unit (normalize first; C++
// renormalizes non-unit ends, this function does not).
dualq_dual_quaternion dualq_sclerp(dualq_dual_quaternion a, dualq_dual_quaternion b, float t) {
  if (dot(a.real, b.real) < 0.0) b = dualq_dual_quaternion(-b.real, -b.dual);
  if (t <= 0.5) return dualq_mul(a, dualq_detail_pow_of_unit_near(dualq_mul(dualq_quaternion_conjugate(a), b), t));
  return dualq_mul(b, dualq_detail_pow_of_unit_near(dualq_mul(dualq_quaternion_conjugate(b), a), 1.0 - t));
}

// Dual quaternion linear blending (Kavan et al.; Goldman, sec. 1.6.3, 1.5.2) of the first `count`
// (<= DUALQ_MAX_INFLUENCES) unit dual quaternions with real weights, as dualq::blend:
//   normalize(sum  w_i q_i),  each q_i replaced by -q_i when q_i.q0 . q_k.q0 < 0, aligned to the
// dominant influence q_k (the largest |w_i|, the first of equal ones); inputs of weight 0 are
// ignored entirely. Then renormalized (dualq_normalize). The weights need not sum to 1. The
// identity when count <= 0 or the real part of the sum is zero (cancelling inputs, all weights 0).
dualq_dual_quaternion dualq_blend(dualq_dual_quaternion dqs[DUALQ_MAX_INFLUENCES],
                                  float weights[DUALQ_MAX_INFLUENCES], int count) {
  int n = min(count, DUALQ_MAX_INFLUENCES);
  // The dominant influence (largest |weight|, the first of equal ones) chooses the signs.
  int dominant = -1;
  float largest = 0.0;
  for (int i = 0; i < n; ++i) {
    if (abs(weights[i]) > largest) {
      largest = abs(weights[i]);
      dominant = i;
    }
  }
  if (dominant < 0) return dualq_identity();
  vec4 reference = dqs[dominant].real;
  dualq_dual_quaternion sum = dualq_dual_quaternion(vec4(0.0), vec4(0.0));
  for (int i = 0; i < n; ++i) {
    if (weights[i] == 0.0) continue;  // zero-weight slots neither choose signs nor enter the sum
    float w = dot(dqs[i].real, reference) < 0.0 ? -weights[i] : weights[i];
    sum.real += w * dqs[i].real;
    sum.dual += w * dqs[i].dual;
  }
  return dualq_normalize(sum);
}

// ---- skinning (docs/glsl.md; the C++ twin is dualq/skinning.hpp) -----------------------------

// v' = v + 2 w x (w x v + s v): v rotated by the unit quaternion q = s O + w (q v q*, the C++
// rotate). Precondition: q unit (not checked: the hot path).
vec3 dualq_rotate(vec4 q, vec3 v) {
  return v + 2.0 * cross(q.yzw, cross(q.yzw, v) + q.x * v);
}

// The blended motion c = (c0, c1) of one vertex, as dualq/skinning.hpp computes it, from its
// `count` (1..DUALQ_MAX_INFLUENCES) palette entries q_i (unit: world * inverse bind) and
// weights w_i (finite, >= 0, need not sum to 1: scaling them all changes nothing):
//   * zero-weight slots are ignored entirely (padding), also by the sign rule;
//   * sign rule: the pivot d is the slot with the largest weight (the first on ties); q_i is
//     replaced by -q_i when q_i.q0 . q_d.q0 < 0 (4-D dot);
//   * b = sum (w_i / sum w) q_i (the weights divided by their sum first, so that huge weights
//     cannot overflow b), n = |b0|, c = b / n (the dual part is not made orthogonal to c0:
//     dualq_skin_point drops the scalar part of c1 c0*, which is the same).
// Returns false (and the identity: the vertex keeps its rest pose, as C++ skin() copies it)
// when the weight sum is not finite or below 2^-128 (1/sum would overflow), or when |b0|^2 is
// not finite or not above eps^2 (influences that cancel; with unit entries and the sign rule
// |b0| >= max w_i / sum w >= 1/8, so this needs a palette that is not unit).
bool dualq_try_skinning_blend(dualq_dual_quaternion palette_entries[DUALQ_MAX_INFLUENCES],
                              float weights[DUALQ_MAX_INFLUENCES], int count,
                              out dualq_dual_quaternion result) {
  result = dualq_identity();
  int slots = min(count, DUALQ_MAX_INFLUENCES);
  int pivot = -1;
  float best = 0.0, sum = 0.0;
  for (int i = 0; i < slots; ++i) {
    float w = weights[i];
    if (!(w != 0.0)) continue;  // padding
    if (pivot < 0) pivot = i;
    if (w > best) {
      best = w;
      pivot = i;
    }
    sum += w;
  }
  // sum >= 2^-128 written as sum * 2^127 >= 1/2 (exact), without a denormal constant.
  if (pivot < 0 || !(sum <= 3.40282347e38) || !(sum * 1.70141183e38 >= 0.5)) return false;
  float inverse_sum = 1.0 / sum;
  vec4 reference = palette_entries[pivot].real;
  vec4 real = vec4(0.0), dual = vec4(0.0);
  for (int i = 0; i < slots; ++i) {
    if (!(weights[i] != 0.0)) continue;
    float w = (dot(palette_entries[i].real, reference) < 0.0 ? -weights[i] : weights[i]) * inverse_sum;
    real += w * palette_entries[i].real;
    dual += w * palette_entries[i].dual;
  }
  float n2 = dot(real, real);
  if (!(n2 > 1.42108547e-14 && n2 <= 3.40282347e38)) return false;  // eps^2 = 2^-46
  float inverse_n = 1.0 / sqrt(n2);
  result = dualq_dual_quaternion(inverse_n * real, inverse_n * dual);
  return true;
}
// dualq_try_skinning_blend, or the identity (the vertex keeps its rest pose) on bad input.
dualq_dual_quaternion dualq_skinning_blend(dualq_dual_quaternion palette_entries[DUALQ_MAX_INFLUENCES],
                                           float weights[DUALQ_MAX_INFLUENCES], int count) {
  dualq_dual_quaternion result;
  dualq_try_skinning_blend(palette_entries, weights, count, result);
  return result;
}
// The skinned position (Kavan's formula), c0 = (w, v), c1 = (s, t):
//   p' = p + 2 v x (v x p + w p) + 2 (w t - s v + v x t) = rotate(c0, p) + 2 vec(c1 c0*)
// Normals and tangent directions: dualq_rotate(c.real, n) (rotated by c0 only; the tangent's
// handedness w is copied). Neither is renormalized (rotations keep lengths).
vec3 dualq_skin_point(dualq_dual_quaternion c, vec3 p) {
  return dualq_rotate(c.real, p) + dualq_translation_part(c);
}

#endif  // DUALQ_GLSL
)dualq_glsl";

}  // namespace dualq
