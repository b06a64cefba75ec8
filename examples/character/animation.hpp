// examples/character/animation.hpp — a loaded asset animated two ways: the dual quaternion
// pipeline and the matrix pipeline (GLM), sharing nothing but the keyframes.
//
// Dual quaternion pipeline (type T = float or double):
//   1. Keys. Per joint, the position, rotation and scaling tracks are merged onto one list of
//      times; at each time the rigid key is q̂_k = T_p R = R + ε (p/2) R
//      (dual_quaternion::from_rotation_translation, Goldman §1.4.1), the scale s_k kept aside.
//   2. Sampling at time t between keys k, k+1 (fraction f):
//        screw mode:       q̂(t) = ScLERP(q̂_k, q̂_k+1; f) = q̂_k (q̂_k* q̂_k+1)^f   (Goldman §1.6.3)
//        slerp_lerp mode:  q̂(t) = T_{lerp(p)} slerp(R_k, R_k+1; f)    (assimp's and GLM's convention)
//      The two agree at the keys; between keys ScLERP moves along the screw, slerp + lerp along
//      a straight line, so they differ by a little (the example and tests measure how much).
//   3. Hierarchy: world_j = world_parent · local_j, a product of unit dual quaternions
//      (b * a applies a first, Goldman §1.2). Real files also carry scale: a joint's pose is
//      kept as a similarity x ↦ q̂(s x) with a uniform factor s. Composing
//        (q̂_p, s_p) ∘ (q̂_l, s_l) = (q̂_p · (q_l0 + ε s_p q_l1), s_p s_l)
//      scales the child's translation by the parent's factor (the dual part of q̂_l is ½ t_l q_l0,
//      linear in t_l), so the rigid part stays a unit dual quaternion. A joint whose own scale
//      is not uniform (or whose matrix has a shear or a mirror) cannot be a similarity: it is
//      flagged (`pose::similarity == false`, also for all its descendants) and its dual
//      quaternion is not used. No skinned joint of the listed assets is flagged.
//   4. Palette: entry k = world_joint(k) · offset_k. The offset (inverse bind) matrix is
//      decomposed as rigid ∘ diag(S) — scale applied before the rigid part — so the entry is
//      the rigid motion q̂_k applied after the pre-scale s_world · S (Kavan's two-phase
//      skinning: blend the scales linearly, then the rigid parts by DLB). skinning.hpp's
//      skinning_job::palette_scale takes diag(s_world · S) per entry; its
//      build_scaled_palette reaches the same split from the 4x4 product by a polar
//      decomposition (tests/test_character.cpp checks that they agree).
// Matrix pipeline (GLM, float): local = translate(p) · mat4_cast(slerp(R)) · scale(s),
// world = parent · local, palette = world · offset, LBS p' = (Σ wᵢ Mᵢ) p (GLM, or skinning.hpp's
// LBS job on the same palette).
#pragma once

#include "asset.hpp"

#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>
#include <dualq/skinning.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace character {

enum class sampling { screw,
                      slerp_lerp };

/// x ↦ motion(scale · x): a rigid motion after a uniform scale. `similarity` is false when the
/// joint (or an ancestor) has a non-uniform scale, a shear or a mirror: then `motion` is unused.
template <class T>
struct pose {
  dualq::dual_quaternion<T> motion = dualq::dual_quaternion<T>::identity();
  T scale = T(1);
  bool similarity = true;
};

/// (q̂_p, s_p) ∘ (q̂_l, s_l) = (q̂_p · (q_l0 + ε s_p q_l1), s_p s_l): apply the child first.
template <class T>
pose<T> compose(const pose<T>& parent, const pose<T>& local) {
  const dualq::dual_quaternion<T> scaled{local.motion.real, parent.scale * local.motion.dual};
  return {parent.motion * scaled, parent.scale * local.scale, parent.similarity && local.similarity};
}

/// Relative tolerance for "uniform": 8 float ulps, since the files store float scales that are
/// uniform up to their rounding (the FBX armature: 100, 99.9999924, 99.9999924). The pipeline
/// then uses the mean of the three factors.
constexpr double uniform_tolerance = 1e-6;
/// The factor used for a scale taken as uniform: the mean of the three.
inline double uniform_factor(const dualq::vec3d& s) { return (s.x + s.y + s.z) / 3; }
inline bool is_uniform(const dualq::vec3d& s) {
  const double hi = std::fmax(s.x, std::fmax(s.y, s.z)), lo = std::fmin(s.x, std::fmin(s.y, s.z));
  return lo > 0 && hi - lo <= uniform_tolerance * hi;
}

/// A 4x4 matrix [A t] split as T(t) R diag(s) (scale first), or nothing when A has a shear or
/// a mirror (A's columns not orthogonal to `tolerance` after dividing by their lengths).
struct trs {
  dualq::vec3d translation;
  dualq::quaterniond rotation;
  dualq::vec3d scale;
};
inline std::optional<trs> decompose(const dualq::mat4d& m, double tolerance = 1e-4) {
  const dualq::mat3d a = dualq::linear_block(m);
  dualq::vec3d s{};
  dualq::mat3d r{};
  for (std::size_t c = 0; c < 3; ++c) {
    s[c] = dualq::length(dualq::vec3d{a(0, c), a(1, c), a(2, c)});
    if (!(s[c] > 0)) return std::nullopt;
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = a(i, c) / s[c];
  }
  const auto q = dualq::try_from_mat3(r, tolerance);
  if (!q) return std::nullopt;
  return trs{dualq::translation_column(m), *q, s};
}

/// One joint's keys merged onto one time list (see step 1 above).
template <class T>
struct track {
  std::vector<double> times;
  std::vector<dualq::dual_quaternion<T>> motions;
  std::vector<dualq::quaternion<T>> rotations;
  std::vector<dualq::vec3<T>> translations;
  std::vector<T> scales;
  bool uniform = true;  // every scale key uniform
};

/// Key k and fraction f with times[k] ≤ t < times[k+1]; clamped to the first and last key
/// (assimp's default behaviour before and after a track: its first/last value).
inline std::pair<std::size_t, double> locate(const std::vector<double>& times, double t) {
  if (times.size() < 2 || t <= times.front()) return {0, 0.0};
  if (t >= times.back()) return {times.size() - 1, 0.0};
  const auto upper = std::upper_bound(times.begin(), times.end(), t);
  const auto k = static_cast<std::size_t>(upper - times.begin()) - 1;
  return {k, (t - times[k]) / (times[k + 1] - times[k])};
}
template <class Value>
std::pair<std::size_t, double> locate_key(const std::vector<key<Value>>& keys, double t) {
  if (keys.size() < 2 || t <= keys.front().time) return {0, 0.0};
  if (t >= keys.back().time) return {keys.size() - 1, 0.0};
  const auto upper = std::upper_bound(keys.begin(), keys.end(), t, [](double x, const key<Value>& k) { return x < k.time; });
  const auto k = static_cast<std::size_t>(upper - keys.begin()) - 1;
  return {k, (t - keys[k].time) / (keys[k + 1].time - keys[k].time)};
}
/// A track's value at t by assimp's convention: slerp for rotations, lerp otherwise.
inline dualq::quaterniond value_at(const std::vector<key<dualq::quaterniond>>& keys, double t) {
  const auto [k, f] = locate_key(keys, t);
  return f == 0.0 ? keys[k].value : dualq::slerp(keys[k].value, keys[k + 1].value, f);
}
inline dualq::vec3d value_at(const std::vector<key<dualq::vec3d>>& keys, double t) {
  const auto [k, f] = locate_key(keys, t);
  return f == 0.0 ? keys[k].value : (1 - f) * keys[k].value + f * keys[k + 1].value;
}

template <class T>
track<T> make_track(const channel& c) {
  std::vector<double> times;
  for (const auto& k : c.positions) times.push_back(k.time);
  for (const auto& k : c.rotations) times.push_back(k.time);
  for (const auto& k : c.scalings) times.push_back(k.time);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  track<T> out;
  for (const double t : times) {
    const dualq::quaterniond r = value_at(c.rotations, t);
    const dualq::vec3d p = value_at(c.positions, t);
    const dualq::vec3d s = value_at(c.scalings, t);
    const dualq::quaternion<T> rt{T(r.w), T(r.x), T(r.y), T(r.z)};
    const dualq::vec3<T> pt{T(p.x), T(p.y), T(p.z)};
    out.times.push_back(t);
    out.rotations.push_back(rt);
    out.translations.push_back(pt);
    out.motions.push_back(dualq::dual_quaternion<T>::from_rotation_translation(rt, pt));
    out.scales.push_back(T(uniform_factor(s)));
    out.uniform = out.uniform && is_uniform(s);
  }
  return out;
}

/// The dual quaternion side of an asset, in T: tracks, rest poses, decomposed offsets.
template <class T>
struct dq_rig {
  std::vector<int> parents;
  std::vector<int> tracks;  // per joint: index into `keys`, or -1
  std::vector<track<T>> keys;
  std::vector<pose<T>> rest;                              // per joint: local pose when it has no track
  std::vector<int> skin_joints;                           // per palette entry: its joint
  std::vector<dualq::dual_quaternion<T>> offset_motions;  // rigid part of offset_k
  std::vector<dualq::vec3<T>> offset_scales;              // diag(S) of offset_k (applied first)
  bool offsets_decomposed = true;                         // every offset is T R diag(S) (no shear, no mirror)
};

template <class T>
dq_rig<T> make_dq_rig(const asset& a) {
  dq_rig<T> rig;
  for (const joint& j : a.joints) {
    rig.parents.push_back(j.parent);
    pose<T> rest;
    if (const auto d = decompose(j.rest_local)) {
      const dualq::quaternion<T> r{T(d->rotation.w), T(d->rotation.x), T(d->rotation.y), T(d->rotation.z)};
      rest.motion = dualq::dual_quaternion<T>::from_rotation_translation(r, {T(d->translation.x), T(d->translation.y), T(d->translation.z)});
      rest.scale = T(uniform_factor(d->scale));
      rest.similarity = is_uniform(d->scale);
    } else {
      rest.similarity = false;
    }
    rig.rest.push_back(rest);
    if (j.channel >= 0) {
      rig.tracks.push_back(static_cast<int>(rig.keys.size()));
      rig.keys.push_back(make_track<T>(a.channels[static_cast<std::size_t>(j.channel)]));
    } else {
      rig.tracks.push_back(-1);
    }
  }
  for (const skin_joint& s : a.skin) {
    rig.skin_joints.push_back(s.joint);
    const auto d = decompose(s.offset);
    if (!d) rig.offsets_decomposed = false;
    const trs o = d ? *d : trs{{0, 0, 0}, dualq::quaterniond::identity(), {1, 1, 1}};
    const dualq::quaternion<T> r{T(o.rotation.w), T(o.rotation.x), T(o.rotation.y), T(o.rotation.z)};
    rig.offset_motions.push_back(dualq::dual_quaternion<T>::from_rotation_translation(r, {T(o.translation.x), T(o.translation.y), T(o.translation.z)}));
    rig.offset_scales.push_back({T(o.scale.x), T(o.scale.y), T(o.scale.z)});
  }
  return rig;
}

/// Step 2: the local pose of every joint at time t (ticks).
template <class T>
void sample(const dq_rig<T>& rig, double t, sampling mode, std::vector<pose<T>>& local) {
  local.resize(rig.parents.size());
  for (std::size_t j = 0; j < rig.parents.size(); ++j) {
    if (rig.tracks[j] < 0) {
      local[j] = rig.rest[j];
      continue;
    }
    const track<T>& tr = rig.keys[static_cast<std::size_t>(rig.tracks[j])];
    const auto [k, f] = locate(tr.times, t);
    pose<T>& out = local[j];
    out.similarity = tr.uniform;
    if (f == 0.0) {
      out.motion = tr.motions[k];
      out.scale = tr.scales[k];
      continue;
    }
    const T ft = T(f);
    out.scale = (T(1) - ft) * tr.scales[k] + ft * tr.scales[k + 1];
    if (mode == sampling::screw) {
      out.motion = dualq::sclerp(tr.motions[k], tr.motions[k + 1], ft);
    } else {
      out.motion = dualq::dual_quaternion<T>::from_rotation_translation(
          dualq::slerp(tr.rotations[k], tr.rotations[k + 1], ft),
          (T(1) - ft) * tr.translations[k] + ft * tr.translations[k + 1]);
    }
  }
}

/// Step 3: world_j = world_parent · local_j (parents come first in the joint order).
template <class T>
void world_poses(const dq_rig<T>& rig, const std::vector<pose<T>>& local, std::vector<pose<T>>& world) {
  world.resize(local.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    const int p = rig.parents[j];
    world[j] = p < 0 ? local[j] : compose(world[static_cast<std::size_t>(p)], local[j]);
  }
}

/// Step 4: palette entry k = world_joint(k) · offset_k = (rigid q̂_k) ∘ diag(prescale_k).
template <class T>
struct palette_entry {
  dualq::dual_quaternion<T> motion;
  dualq::vec3<T> prescale;
};
template <class T>
void palette(const dq_rig<T>& rig, const std::vector<pose<T>>& world, std::vector<palette_entry<T>>& out) {
  out.resize(rig.skin_joints.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const pose<T>& w = world[static_cast<std::size_t>(rig.skin_joints[k])];
    const pose<T> entry = compose(w, pose<T>{rig.offset_motions[k], T(1), true});
    out[k] = {entry.motion, w.scale * rig.offset_scales[k]};
  }
}

/// The 4x4 matrix of a palette entry: to_mat4(q̂) · diag(prescale).
template <class T>
dualq::mat4<T> to_mat4(const palette_entry<T>& e) {
  dualq::mat4<T> m = dualq::to_mat4(e.motion);
  for (std::size_t i = 0; i < 3; ++i) {
    m(i, 0) *= e.prescale.x;
    m(i, 1) *= e.prescale.y;
    m(i, 2) *= e.prescale.z;
  }
  return m;
}
template <class T>
dualq::mat4<T> to_mat4(const pose<T>& p) {
  return to_mat4(palette_entry<T>{p.motion, {p.scale, p.scale, p.scale}});
}

// ---- the matrix pipeline (GLM, float) -------------------------------------------------------

struct matrix_rig {
  std::vector<int> parents;
  std::vector<int> tracks;
  std::vector<track<float>> keys;  // the same merged keys; only rotations/translations/scales used
  std::vector<glm::mat4> rest;
  std::vector<int> skin_joints;
  std::vector<glm::mat4> offsets;
};

inline glm::mat4 to_glm_mat4(const dualq::mat4d& m) {
  glm::mat4 g(1.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) g[c][r] = static_cast<float>(m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
  return g;
}

inline matrix_rig make_matrix_rig(const asset& a) {
  matrix_rig rig;
  const dq_rig<float> keys = make_dq_rig<float>(a);
  rig.parents = keys.parents;
  rig.tracks = keys.tracks;
  rig.keys = keys.keys;
  for (const joint& j : a.joints) rig.rest.push_back(to_glm_mat4(j.rest_local));
  for (const skin_joint& s : a.skin) {
    rig.skin_joints.push_back(s.joint);
    rig.offsets.push_back(to_glm_mat4(s.offset));
  }
  return rig;
}

/// local_j = translate(p) · mat4_cast(slerp(R)) · scale(s), assimp's convention, in GLM.
inline void sample(const matrix_rig& rig, double t, std::vector<glm::mat4>& local) {
  local.resize(rig.parents.size());
  for (std::size_t j = 0; j < rig.parents.size(); ++j) {
    if (rig.tracks[j] < 0) {
      local[j] = rig.rest[j];
      continue;
    }
    const track<float>& tr = rig.keys[static_cast<std::size_t>(rig.tracks[j])];
    const auto [k, f] = locate(tr.times, t);
    const std::size_t k1 = f == 0.0 ? k : k + 1;
    const float ft = static_cast<float>(f);
    const glm::quat r = glm::slerp(dualq::to_glm(tr.rotations[k]), dualq::to_glm(tr.rotations[k1]), ft);
    const glm::vec3 p = glm::mix(dualq::to_glm(tr.translations[k]), dualq::to_glm(tr.translations[k1]), ft);
    const float s = (1 - ft) * tr.scales[k] + ft * tr.scales[k1];
    local[j] = glm::scale(glm::translate(glm::mat4(1.0f), p) * glm::mat4_cast(r), glm::vec3(s));
  }
}
inline void world_poses(const matrix_rig& rig, const std::vector<glm::mat4>& local, std::vector<glm::mat4>& world) {
  world.resize(local.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    const int p = rig.parents[j];
    world[j] = p < 0 ? local[j] : world[static_cast<std::size_t>(p)] * local[j];
  }
}
inline void palette(const matrix_rig& rig, const std::vector<glm::mat4>& world, std::vector<glm::mat4>& out) {
  out.resize(rig.skin_joints.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = world[static_cast<std::size_t>(rig.skin_joints[k])] * rig.offsets[k];
}

// ---- skinning (dualq/skinning.hpp) ------------------------------------------------------------

/// The mesh's positions and influences in float, as a skinning job takes them: positions
/// packed (3 floats), joint indices and weights in slots of 8 per vertex, of which the first
/// `influences` are read.
struct skin_input {
  std::vector<dualq::vec3f> positions;
  std::vector<std::array<std::uint16_t, max_influences>> joints;
  std::vector<std::array<float, max_influences>> weights;
  int influences = 0;
  std::vector<std::uint16_t> packed_joints;  // `influences` per vertex, for the skinning jobs
  std::vector<float> packed_weights;
};
inline skin_input make_skin_input(const asset& a) {
  skin_input in;
  for (const auto& p : a.mesh.positions) in.positions.push_back({float(p.x), float(p.y), float(p.z)});
  in.joints = a.mesh.joints;
  in.weights = a.mesh.weights;
  in.influences = a.mesh.influences;
  for (std::size_t v = 0; v < in.positions.size(); ++v)
    for (std::size_t i = 0; i < static_cast<std::size_t>(in.influences); ++i) {
      in.packed_joints.push_back(in.joints[v][i]);
      in.packed_weights.push_back(in.weights[v][i]);
    }
  return in;
}

/// The DQS palette in skinning.hpp's form: the rigid parts, and Kavan's two-phase scales
/// diag(prescale) when any entry carries scale (skinning_job::palette_scale), else none. A
/// prescale within uniform_tolerance of 1 in every component (the float noise of unscaled
/// offset matrices: BCN_Epileptic's 0.999999) counts as none, so that such meshes take
/// skinning.hpp's SIMD kernel (which has no pre-scale); that moves vertices by at most
/// 1e-6 of their distance from the joint.
template <class T>
struct dq_palette {
  std::vector<dualq::dual_quaternion<T>> motions;
  std::vector<dualq::mat3<T>> scales;  // empty when every prescale is 1
};
template <class T>
void to_skinning_palette(const std::vector<palette_entry<T>>& entries, dq_palette<T>& out) {
  out.motions.resize(entries.size());
  bool scaled = false;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    out.motions[k] = entries[k].motion;
    const dualq::vec3<T>& s = entries[k].prescale;
    const T tolerance = T(uniform_tolerance);
    scaled = scaled || !(std::fabs(s.x - T(1)) <= tolerance && std::fabs(s.y - T(1)) <= tolerance &&
                         std::fabs(s.z - T(1)) <= tolerance);
  }
  out.scales.clear();
  if (!scaled) return;
  for (const auto& e : entries) {
    dualq::mat3<T> m = dualq::mat3<T>::zero();
    m(0, 0) = e.prescale.x;
    m(1, 1) = e.prescale.y;
    m(2, 2) = e.prescale.z;
    out.scales.push_back(m);
  }
}

template <class Job>
void fill_streams(Job& job, const skin_input& in, std::vector<dualq::vec3f>& out) {
  out.resize(in.positions.size());
  const std::size_t n = in.positions.size();
  job.vertex_count = n;
  job.influence_count = static_cast<std::size_t>(in.influences);
  job.joint_indices = dualq::strided_span<const std::uint16_t>::packed(in.packed_joints.data(), n, job.influence_count);
  job.joint_weights = dualq::strided_span<const float>::packed(in.packed_weights.data(), n, job.influence_count);
  job.in_positions = dualq::strided_span<const float>::packed(&in.positions[0].x, n, 3);
  job.out_positions = dualq::strided_span<float>::packed(&out[0].x, n, 3);
}

/// DQS with dualq::skin (skinning.hpp): DLB with the dominant-weight sign rule, Goldman §1.6.3,
/// after the two-phase pre-scale when the palette has one.
inline void skin_dqs(const skin_input& in, const dq_palette<float>& pal, std::vector<dualq::vec3f>& out) {
  dualq::dqs_job<float> job;
  job.palette = pal.motions.data();
  job.palette_size = pal.motions.size();
  job.palette_scale = pal.scales.empty() ? nullptr : pal.scales.data();
  fill_streams(job, in, out);
  dualq::skin(job);
}

/// LBS with dualq::skin: M = Σ wᵢ Mᵢ / Σ wᵢ, p' = M p, the matrices built from the GLM palette.
inline void to_skinning_palette(const std::vector<glm::mat4>& pal, std::vector<dualq::skinning_matrix<float>>& out) {
  out.resize(pal.size());
  for (std::size_t k = 0; k < pal.size(); ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) out[k].rows[r][c] = pal[k][c][r];
}
inline void skin_lbs(const skin_input& in, const std::vector<dualq::skinning_matrix<float>>& pal, std::vector<dualq::vec3f>& out) {
  dualq::lbs_job<float> job;
  job.palette = pal.data();
  job.palette_size = pal.size();
  fill_streams(job, in, out);
  dualq::skin(job);
}

/// LBS the usual GLM way: M = Σ wᵢ Mᵢ (mat4), p' = M (p; 1) / Σ wᵢ.
inline void skin_lbs_glm(const skin_input& in, const std::vector<glm::mat4>& pal, std::vector<dualq::vec3f>& out) {
  out.resize(in.positions.size());
  const auto n = static_cast<std::size_t>(in.influences);
  for (std::size_t v = 0; v < in.positions.size(); ++v) {
    glm::mat4 m(0.0f);
    float sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const float w = in.weights[v][i];
      if (w > 0) {
        m += w * pal[in.joints[v][i]];
        sum += w;
      }
    }
    const dualq::vec3f& p = in.positions[v];
    const glm::vec4 moved = m * glm::vec4(p.x, p.y, p.z, 1.0f);
    out[v] = {moved.x / sum, moved.y / sum, moved.z / sum};
  }
}

/// DQS composed by hand from the primitives, the reference for skin_dqs on real meshes:
/// p_s = (Σ wᵢ Sᵢ / Σ wᵢ) p, then p' = transform(blend(q̂ᵢ; wᵢ), p_s) (Goldman §1.6.3, §1.4.1).
template <class T>
void skin_dqs_by_blend(const skin_input& in, const std::vector<palette_entry<T>>& pal, std::vector<dualq::vec3<T>>& out) {
  out.resize(in.positions.size());
  const auto n = static_cast<std::size_t>(in.influences);
  dualq::dual_quaternion<T> motions[max_influences];
  T weights[max_influences];
  for (std::size_t v = 0; v < in.positions.size(); ++v) {
    std::size_t count = 0;
    dualq::vec3<T> prescale{0, 0, 0};
    T sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const T w = T(in.weights[v][i]);
      if (!(w > 0)) continue;
      const palette_entry<T>& e = pal[in.joints[v][i]];
      motions[count] = e.motion;
      weights[count++] = w;
      prescale += w * e.prescale;
      sum += w;
    }
    const dualq::vec3f& p = in.positions[v];
    const dualq::vec3<T> s = prescale / sum;
    const dualq::vec3<T> scaled{s.x * T(p.x), s.y * T(p.y), s.z * T(p.z)};
    const dualq::point<T> moved = dualq::transform(dualq::blend(motions, weights, count), dualq::point<T>::at(scaled));
    out[v] = moved.weighted_position / moved.mass;
  }
}

}  // namespace character
