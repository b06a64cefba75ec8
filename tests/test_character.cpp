// Tests of the real-character pipeline (examples/character/animation.hpp) against assimp
// itself, on every asset of Debian's assimp-testmodels that the example lists:
//   X/BCN_Epileptic.X, X/Testwuson.X (all 3 animations), FBX/animation_with_skeleton.fbx,
//   glTF2/simple_skin/simple_skin.gltf, BVH/01_01.bvh, BVH/Boxing_Toes.bvh.
// An asset that fails to load fails its test (assimp and the models are configure-time
// requirements of the test suite, see tests/CMakeLists.txt).
//
// The reference is assimp's own math, written against the aiScene directly (not against the
// loader's copies): per node, the keys bracketing t are found in the aiNodeAnim arrays,
// interpolated with Assimp::Interpolator (aiQuaternion::Interpolate = slerp, lerp for vectors),
// built into aiMatrix4x4t(scaling, rotation, position) = T R S and chained parent · local over
// the aiNode tree. It is evaluated in double (assimp's math templates are generic), from the
// file's float keys, so that its own rounding stays far below the tolerances; the float
// aiMatrix4x4 chain that assimp users compute is checked too.
//
// What is checked, for every joint of every frame:
//   * at every key time of a channel, the ScLERP-sampled local dual quaternion is assimp's
//     local matrix (ScLERP interpolates between keys: its end points are the keys exactly);
//   * at the times where every channel has a key (every frame of the BVH clips), the whole
//     ScLERP dual quaternion chain world = parent · local is assimp's matrix chain;
//   * at 30 frames per second over each clip, the dual quaternion chain sampled the assimp
//     way (slerp + lerp, sampling::slerp_lerp) is assimp's matrix chain;
//   * between keys, ScLERP's translation leaves the straight line of slerp + lerp by no more
//     than the sagitta bound below;
//   * scale: the joints whose scale is not uniform are flagged, none of them is skinned, the
//     uniform scale of the FBX armature (100) goes through the similarity chain, and every
//     palette entry rigid ∘ diag(prescale) equals assimp's world · offset matrix.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <assimp/anim.h>

#include "../examples/character/animation.hpp"

using character::asset;

namespace {

using amat = aiMatrix4x4t<double>;
using avec = aiVector3t<double>;
using aquat = aiQuaterniont<double>;

avec to_double(const aiVector3D& v) { return {v.x, v.y, v.z}; }
aquat to_double(const aiQuaternion& q) { return {q.w, q.x, q.y, q.z}; }

/// The bracketing keys of t in an assimp key array (clamped at both ends), by linear search.
template <class Key>
void bracket(const Key* keys, unsigned count, double t, unsigned& k, double& f) {
  k = 0;
  f = 0;
  if (count < 2 || t <= keys[0].mTime) return;
  if (t >= keys[count - 1].mTime) {
    k = count - 1;
    return;
  }
  while (!(t < keys[k + 1].mTime)) ++k;
  f = (t - keys[k].mTime) / (keys[k + 1].mTime - keys[k].mTime);
}

/// Assimp::Interpolator's formula for vectors, a + (b − a) d, in double (the template itself
/// takes its factor as ai_real = float).
avec lerp(const avec& a, const avec& b, double d) { return a + (b - a) * d; }

/// assimp's local matrix of a channel at t: aiQuaterniont::Interpolate (slerp) and lerp on the
/// tracks (what Assimp::Interpolator calls), then aiMatrix4x4t(scaling, rotation, position).
amat assimp_local(const aiNodeAnim* ch, double t) {
  unsigned k;
  double f;
  avec p, s;
  aquat r;
  bracket(ch->mPositionKeys, ch->mNumPositionKeys, t, k, f);
  p = lerp(to_double(ch->mPositionKeys[k].mValue), to_double(ch->mPositionKeys[f == 0 ? k : k + 1].mValue), f);
  bracket(ch->mScalingKeys, ch->mNumScalingKeys, t, k, f);
  s = lerp(to_double(ch->mScalingKeys[k].mValue), to_double(ch->mScalingKeys[f == 0 ? k : k + 1].mValue), f);
  bracket(ch->mRotationKeys, ch->mNumRotationKeys, t, k, f);
  // The file's quaternions are float, unit to ~1e-7: normalized like the loader does. assimp's
  // Interpolate lerps without normalizing when 1 − cos < 1e-4; normalized here too (that nlerp
  // differs from slerp by < 2e-7 rad, see the between-key tolerance).
  if (f == 0) r = to_double(ch->mRotationKeys[k].mValue).Normalize();
  else aquat::Interpolate(r, to_double(ch->mRotationKeys[k].mValue).Normalize(), to_double(ch->mRotationKeys[k + 1].mValue).Normalize(), f);
  r.Normalize();
  return amat(s, r, p);
}

amat to_double(const aiMatrix4x4& m) {
  amat d;
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) d[i][j] = m[i][j];
  return d;
}

/// assimp's world matrices of every node at t, by name (double).
void assimp_world(const aiScene* scene, const aiAnimation* anim, double t, std::map<std::string, amat>& out) {
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) channels[anim->mChannels[c]->mNodeName.C_Str()] = anim->mChannels[c];
  struct frame {
    const aiNode* node;
    amat parent;
  };
  std::vector<frame> stack{{scene->mRootNode, amat()}};
  while (!stack.empty()) {
    const frame f = stack.back();
    stack.pop_back();
    const auto found = channels.find(f.node->mName.C_Str());
    const amat local = found != channels.end() ? assimp_local(found->second, t) : to_double(f.node->mTransformation);
    const amat world = f.parent * local;
    out[f.node->mName.C_Str()] = world;
    for (unsigned c = 0; c < f.node->mNumChildren; ++c) stack.push_back({f.node->mChildren[c], world});
  }
}

/// The same chain in assimp's float aiMatrix4x4, as assimp users compute it (no renormalization).
void assimp_world_float(const aiScene* scene, const aiAnimation* anim, double t, std::map<std::string, aiMatrix4x4>& out) {
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) channels[anim->mChannels[c]->mNodeName.C_Str()] = anim->mChannels[c];
  struct frame {
    const aiNode* node;
    aiMatrix4x4 parent;
  };
  std::vector<frame> stack{{scene->mRootNode, aiMatrix4x4()}};
  while (!stack.empty()) {
    const frame f = stack.back();
    stack.pop_back();
    aiMatrix4x4 local = f.node->mTransformation;
    const auto found = channels.find(f.node->mName.C_Str());
    if (found != channels.end()) {
      const aiNodeAnim* ch = found->second;
      unsigned k;
      double fr;
      aiVector3D p, s;
      aiQuaternion r;
      bracket(ch->mPositionKeys, ch->mNumPositionKeys, t, k, fr);
      Assimp::Interpolator<aiVectorKey>()(p, ch->mPositionKeys[k], ch->mPositionKeys[fr == 0 ? k : k + 1], ai_real(fr));
      bracket(ch->mScalingKeys, ch->mNumScalingKeys, t, k, fr);
      Assimp::Interpolator<aiVectorKey>()(s, ch->mScalingKeys[k], ch->mScalingKeys[fr == 0 ? k : k + 1], ai_real(fr));
      bracket(ch->mRotationKeys, ch->mNumRotationKeys, t, k, fr);
      Assimp::Interpolator<aiQuatKey>()(r, ch->mRotationKeys[k], ch->mRotationKeys[fr == 0 ? k : k + 1], ai_real(fr));
      local = aiMatrix4x4(s, r, p);
    }
    const aiMatrix4x4 world = f.parent * local;
    out[f.node->mName.C_Str()] = world;
    for (unsigned c = 0; c < f.node->mNumChildren; ++c) stack.push_back({f.node->mChildren[c], world});
  }
}

/// Largest |entry| of the top 3 rows: the size against which a matrix's rounding is judged.
double magnitude(const amat& m) {
  double largest = 1;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 4; ++j) largest = std::fmax(largest, std::fabs(m[i][j]));
  return largest;
}
/// max |a − b| over the top 3 rows (the bottom row of both is (0, 0, 0, 1)).
template <class T>
double difference(const dualq::mat4<T>& a, const amat& b) {
  double worst = 0;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 4; ++j) {
      const double d = std::fabs(double(a(i, j)) - b[i][j]);
      if (!(d <= worst)) worst = d;
    }
  return worst;
}

/// Loads (once per file and animation: the test cases share the assets) or fails the test.
std::shared_ptr<asset> load(const char* file, unsigned animation) {
  static std::map<std::pair<std::string, unsigned>, character::load_result> cache;
  auto found = cache.find({file, animation});
  if (found == cache.end())
    found = cache.emplace(std::make_pair(std::string(file), animation),
                          character::load_asset(std::string(character::models_directory) + file, animation))
                .first;
  INFO(found->second.error);
  REQUIRE(found->second.value != nullptr);
  return found->second.value;
}

/// Every (asset, animation) pair of the listed assets.
std::vector<std::pair<const char*, unsigned>> clips() {
  std::vector<std::pair<const char*, unsigned>> out;
  for (const auto& f : character::listed_assets()) {
    const auto a = character::load_asset(std::string(character::models_directory) + f.path, 0);
    const unsigned count = a.value ? a.value->animation_count : 1;  // a failed load fails in load()
    for (unsigned i = 0; i < count; ++i) out.push_back({f.path, i});
  }
  return out;
}

/// The times where every channel of the animation has a key (or has a single, constant key).
std::vector<double> common_key_times(const asset& a) {
  std::vector<double> times;
  for (const auto& c : a.channels)
    if (c.rotations.size() > 1) {
      for (const auto& k : c.rotations) times.push_back(k.time);
      break;
    }
  if (times.empty()) times.push_back(0);
  std::vector<double> out;
  for (const double t : times) {
    bool everywhere = true;
    for (const auto& c : a.channels) {
      const auto has = [t](const auto& keys) {
        if (keys.size() == 1) return true;
        for (const auto& k : keys)
          if (k.time == t) return true;
        return false;
      };
      everywhere = everywhere && has(c.positions) && has(c.rotations) && has(c.scalings);
    }
    if (everywhere) out.push_back(t);
  }
  return out;
}

// Tolerances, relative to the size of the matrices compared (magnitude(): the largest of 1,
// |translation| and |scaled rotation entry|):
//   at keys, double: the keys are the file's floats converted exactly; both sides then round in
//   double through a chain of up to 13 products (BCN_Epileptic), ~10 roundings each → 1e-12.
//   float DQ pipeline against the double reference: ~13 × 10 float roundings of 6e-8 → 1e-5.
//   between keys: assimp nlerps quaternions closer than 1 − cos = 1e-4 (angle < 0.028 rad),
//   off slerp by < (0.028/2)³/12 ≈ 2.3e-7 rad per joint, summed over ≤ 13 joints → 4e-6.
constexpr double key_tolerance = 1e-12;
constexpr double float_tolerance = 1e-5;
constexpr double between_tolerance = 4e-6;

/// The largest relative spread (max − min)/max of the scales that the pipeline takes as
/// uniform (channel keys, rest and offset matrices, from the aiScene): the DQ side uses their
/// mean, so a chain of d joints may differ from assimp's by d times this (0 when every scale is
/// exact).
double scale_spread(const asset& a, const aiAnimation* anim) {
  double spread = 0;
  const auto add = [&spread](const aiVector3D& v) {
    const double hi = std::fmax(v.x, std::fmax(v.y, v.z)), lo = std::fmin(v.x, std::fmin(v.y, v.z));
    const double s = (hi - lo) / hi;
    if (s <= character::uniform_tolerance) spread = std::fmax(spread, s);  // others: flagged, checked elsewhere
  };
  for (unsigned c = 0; c < anim->mNumChannels; ++c)
    for (unsigned k = 0; k < anim->mChannels[c]->mNumScalingKeys; ++k) add(anim->mChannels[c]->mScalingKeys[k].mValue);
  for (const auto& j : a.joints) {
    aiVector3D s, p;
    aiQuaternion r;
    j.node->mTransformation.Decompose(s, r, p);
    add(s);
  }
  for (unsigned m = 0; m < a.scene->mNumMeshes; ++m)
    for (unsigned b = 0; b < a.scene->mMeshes[m]->mNumBones; ++b) {
      aiVector3D s, p;
      aiQuaternion r;
      a.scene->mMeshes[m]->mBones[b]->mOffsetMatrix.Decompose(s, r, p);
      add(s);
    }
  return spread;
}

template <class T>
void check_chain_at(const asset& a, const aiAnimation* anim, const character::dq_rig<T>& rig, double t,
                    character::sampling mode, double tolerance, double& worst) {
  std::vector<character::pose<T>> local, world;
  character::sample(rig, t, mode, local);
  character::world_poses(rig, local, world);
  std::map<std::string, amat> reference;
  assimp_world(a.scene, anim, t, reference);
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    if (!world[j].similarity) continue;  // checked in "non-uniform scale is flagged"
    const amat& m = reference.at(a.joints[j].name);
    const double d = difference(character::to_mat4(world[j]), m) / magnitude(m);
    worst = std::fmax(worst, d);
    if (!(d <= tolerance)) {
      INFO(a.file << " joint " << a.joints[j].name << " t " << t << " relative difference " << d);
      CHECK(d <= tolerance);
    }
  }
}

}  // namespace

TEST_CASE("character: every listed asset loads with skin and animation", "[character]") {
  for (const auto& f : character::listed_assets()) {
    const auto a = load(f.path, f.animation);
    INFO(f.path);
    CHECK(a->joints.size() >= 3);
    CHECK(a->skin.size() >= 2);
    CHECK(a->mesh.positions.size() >= 10);
    CHECK(a->mesh.triangles.size() >= 8);
    CHECK(a->mesh.influences >= 1);
    CHECK(a->mesh.influences <= character::max_influences);
    CHECK(a->duration > 0);
    CHECK(!a->channels.empty());
    // The loader's copies against the aiScene's own counts.
    std::size_t vertices = 0, bones = 0, nodes = 0;
    for (unsigned m = 0; m < a->scene->mNumMeshes; ++m)
      if (a->scene->mMeshes[m]->mNumBones > 0) {
        vertices += a->scene->mMeshes[m]->mNumVertices;
        bones += a->scene->mMeshes[m]->mNumBones;
      }
    std::vector<const aiNode*> stack{a->scene->mRootNode};
    while (!stack.empty()) {
      const aiNode* n = stack.back();
      stack.pop_back();
      ++nodes;
      for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
    }
    CHECK(a->mesh.positions.size() == vertices);
    CHECK(a->skin.size() == bones);
    CHECK(a->joints.size() == nodes);
    CHECK(a->channels.size() == a->scene->mAnimations[f.animation]->mNumChannels);
    for (std::size_t j = 0; j < a->joints.size(); ++j)
      if (a->joints[j].parent >= 0) CHECK(a->joints[j].parent < static_cast<int>(j));  // parents first
    for (const auto& w : a->mesh.weights) {
      float sum = 0;
      for (const float x : w) sum += x;
      REQUIRE(sum > 0.5f);  // assimp's files carry normalized weights (sums ≈ 1)
    }
  }
}

TEST_CASE("character: ScLERP keys are assimp's local matrices", "[character]") {
  for (const auto& [file, animation] : clips()) {
    const auto a = load(file, animation);
    const aiAnimation* anim = a->scene->mAnimations[animation];
    const auto rig = character::make_dq_rig<double>(*a);
    const double tolerance = key_tolerance + scale_spread(*a, anim);  // one joint: one spread
    double worst = 0;
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      std::size_t j = 0;
      while (a->joints[j].name != ch->mNodeName.C_Str()) ++j;
      const auto& tr = rig.keys[static_cast<std::size_t>(rig.tracks[j])];
      if (!tr.uniform) continue;
      for (const double t : tr.times) {
        std::vector<character::pose<double>> local;
        character::sample(rig, t, character::sampling::screw, local);
        const amat m = assimp_local(ch, t);
        const double d = difference(character::to_mat4(local[j]), m) / magnitude(m);
        worst = std::fmax(worst, d);
        INFO(file << " #" << animation << " " << ch->mNodeName.C_Str() << " t " << t);
        REQUIRE(d <= tolerance);
      }
    }
    INFO(file << " #" << animation << " worst relative difference at keys " << worst);
    CHECK(worst <= tolerance);
  }
}

TEST_CASE("character: ScLERP chain is assimp's matrix chain at common keys", "[character]") {
  for (const auto& [file, animation] : clips()) {
    const auto a = load(file, animation);
    const aiAnimation* anim = a->scene->mAnimations[animation];
    const auto rig_d = character::make_dq_rig<double>(*a);
    const auto rig_f = character::make_dq_rig<float>(*a);
    const auto times = common_key_times(*a);
    // Scales uniform up to float rounding (the FBX armature's 100, 99.9999924, 99.9999924): a
    // chain of ≤ 16 joints may differ by 16 times their spread.
    const double spread = scale_spread(*a, anim);
    const double tolerance = key_tolerance + 16 * spread;
    INFO(file << " #" << animation << ": " << times.size() << " common key times, scale spread " << spread);
    REQUIRE(!times.empty());
    double worst_d = 0, worst_f = 0;
    for (const double t : times) {
      check_chain_at(*a, anim, rig_d, t, character::sampling::screw, tolerance, worst_d);
      check_chain_at(*a, anim, rig_f, t, character::sampling::screw, tolerance + float_tolerance, worst_f);
    }
    CHECK(worst_d <= tolerance);
    CHECK(worst_f <= tolerance + float_tolerance);
  }
}

TEST_CASE("character: slerp-lerp DQ chain is assimp's chain at 30 fps", "[character]") {
  for (const auto& [file, animation] : clips()) {
    const auto a = load(file, animation);
    const aiAnimation* anim = a->scene->mAnimations[animation];
    const auto rig_d = character::make_dq_rig<double>(*a);
    const auto rig_f = character::make_dq_rig<float>(*a);
    const int frames = 1 + static_cast<int>(std::floor(a->seconds() * 30));
    const double tolerance = between_tolerance + 16 * scale_spread(*a, anim);
    double worst_d = 0, worst_f = 0;
    for (int i = 0; i < frames; ++i) {
      const double t = i * a->ticks_per_second / 30;
      check_chain_at(*a, anim, rig_d, t, character::sampling::slerp_lerp, tolerance, worst_d);
      check_chain_at(*a, anim, rig_f, t, character::sampling::slerp_lerp, tolerance + float_tolerance, worst_f);
    }
    INFO(file << " #" << animation << ": " << frames << " frames, worst relative difference double "
              << worst_d << " float " << worst_f);
    CHECK(worst_d <= tolerance);
    CHECK(worst_f <= tolerance + float_tolerance);
  }
}

TEST_CASE("character: assimp's float matrix chain agrees too", "[character]") {
  // What an assimp user computes in float: assimp normalizes neither the file's quaternions
  // (unit only to the digits the exporter printed) nor Interpolate's nlerp below 1 − cos = 1e-4,
  // so each local rotation block is off by up to 2 (1 − |q|²) ≈ 1e-4; over a chain of ≤ 13
  // joints (lever arms included in the relative measure) that is ≤ 2e-3. Measured: 1.0e-3 on
  // Boxing_Toes.bvh, 3.3e-4 on simple_skin.gltf, ≤ 7e-6 on the others.
  for (const auto& [file, animation] : clips()) {
    const auto a = load(file, animation);
    const aiAnimation* anim = a->scene->mAnimations[animation];
    const auto rig = character::make_dq_rig<double>(*a);
    const int frames = 1 + static_cast<int>(std::floor(a->seconds() * 30));
    double worst = 0;
    for (int i = 0; i < frames; ++i) {
      const double t = i * a->ticks_per_second / 30;
      std::vector<character::pose<double>> local, world;
      character::sample(rig, t, character::sampling::slerp_lerp, local);
      character::world_poses(rig, local, world);
      std::map<std::string, aiMatrix4x4> reference;
      assimp_world_float(a->scene, anim, t, reference);
      for (std::size_t j = 0; j < a->joints.size(); ++j) {
        if (!world[j].similarity) continue;
        const amat m = to_double(reference.at(a->joints[j].name));
        worst = std::fmax(worst, difference(character::to_mat4(world[j]), m) / magnitude(m));
      }
    }
    INFO(file << " #" << animation << " worst relative difference to assimp's float chain " << worst);
    CHECK(worst <= 2e-3);
  }
}

TEST_CASE("character: ScLERP between keys stays within the sagitta bound", "[character]") {
  // Between keys k, k+1 both samplings have the same rotation (the real part of ScLERP is the
  // slerp of the real parts); the translation of ScLERP follows a helix through p_k and p_k+1
  // about the screw axis, slerp + lerp the chord. A helix arc turning by θ deviates from its
  // chord by at most the sagitta |p_k+1 − p_k| tan(θ/4)/2 (a circle arc of angle θ and chord c
  // has sagitta (c/2) tan(θ/4); the sliding part is linear in both).
  for (const auto& [file, animation] : clips()) {
    const auto a = load(file, animation);
    const auto rig = character::make_dq_rig<double>(*a);
    double worst_rotation = 0, worst_excess = 0, largest_deviation = 0;
    for (const auto& tr : rig.keys)
      for (std::size_t k = 0; k + 1 < tr.times.size(); ++k)
        for (const double f : {0.25, 0.5, 0.75}) {
          const auto s = dualq::sclerp(tr.motions[k], tr.motions[k + 1], f);
          const auto r = dualq::slerp(tr.rotations[k], tr.rotations[k + 1], f);
          const auto p = (1 - f) * tr.translations[k] + f * tr.translations[k + 1];
          const double sign = dualq::dot(s.real, r) < 0 ? -1 : 1;
          worst_rotation = std::fmax(worst_rotation, dualq::length((sign * s.real - r).vector()) + std::fabs(sign * s.real.w - r.w));
          const double theta = 2 * std::acos(std::fmin(1.0, std::fabs(dualq::dot(tr.rotations[k], tr.rotations[k + 1]))));
          const double chord = dualq::length(tr.translations[k + 1] - tr.translations[k]);
          const double deviation = dualq::length(dualq::translation_part(s) - p);
          largest_deviation = std::fmax(largest_deviation, deviation);
          // 1e-12 relative: the rounding of both paths in double.
          worst_excess = std::fmax(worst_excess, deviation - chord * std::tan(theta / 4) / 2 - 1e-12 * (1 + chord + dualq::length(p)));
        }
    INFO(file << " #" << animation << ": largest ScLERP − lerp translation " << largest_deviation);
    CHECK(worst_rotation <= 1e-12);  // unit quaternions in double: a few roundings
    CHECK(worst_excess <= 0);
  }
}

TEST_CASE("character: non-uniform scale is flagged and the scale path is the matrix palette", "[character]") {
  for (const auto& [file, animation] : clips()) {
    const auto a = load(file, animation);
    const aiAnimation* anim = a->scene->mAnimations[animation];
    const auto rig = character::make_dq_rig<double>(*a);
    // Flags: exactly the joints whose matrix chain is not a similarity.
    std::map<std::string, amat> rest;
    assimp_world(a->scene, anim, 0, rest);
    std::vector<character::pose<double>> local, world;
    character::sample(rig, 0, character::sampling::screw, local);
    character::world_poses(rig, local, world);
    int flagged = 0, scaled = 0;
    for (std::size_t j = 0; j < a->joints.size(); ++j) {
      const amat& m = rest.at(a->joints[j].name);
      dualq::mat4d mm{};
      for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c) mm(r, c) = m[r][c];
      const auto d = character::decompose(mm);
      const bool similar = d && character::is_uniform(d->scale);
      INFO(file << " joint " << a->joints[j].name);
      CHECK(world[j].similarity == similar);
      flagged += !world[j].similarity;
      scaled += similar && std::fabs(world[j].scale - 1) > 1e-3;
    }
    for (const auto& s : a->skin) CHECK(world[static_cast<std::size_t>(s.joint)].similarity);
    CHECK(rig.offsets_decomposed);
    const std::string name = file;
    if (name == "FBX/animation_with_skeleton.fbx") {
      CHECK(flagged == 3);  // the Cube (mesh), Light and Camera nodes: non-uniform scale
      CHECK(scaled == 17);  // Armature, its 14 bones and 2 end nodes: uniform scale 100
      CHECK(std::fabs(rig.offset_scales[0].x / rig.offset_scales[0].y - 1.21366) < 1e-4);
    } else {
      CHECK(flagged == 0);
      CHECK(scaled == 0);
    }
    // Palette: rigid ∘ diag(prescale) is assimp's world · offset at 30 fps.
    const int frames = 1 + static_cast<int>(std::floor(a->seconds() * 30));
    double worst = 0;
    std::vector<character::palette_entry<double>> pal;
    for (int i = 0; i < frames; ++i) {
      const double t = i * a->ticks_per_second / 30;
      character::sample(rig, t, character::sampling::slerp_lerp, local);
      character::world_poses(rig, local, world);
      character::palette(rig, world, pal);
      std::map<std::string, amat> reference;
      assimp_world(a->scene, anim, t, reference);
      for (std::size_t k = 0; k < a->skin.size(); ++k) {
        amat offset;
        for (unsigned r = 0; r < 4; ++r)
          for (unsigned c = 0; c < 4; ++c) offset[r][c] = a->skin[k].offset(r, c);
        const amat expected = reference.at(a->joints[static_cast<std::size_t>(a->skin[k].joint)].name) * offset;
        worst = std::fmax(worst, difference(character::to_mat4(pal[k]), expected) / magnitude(expected));
      }
    }
    INFO(file << " #" << animation << " palette worst relative difference " << worst);
    CHECK(worst <= between_tolerance + 16 * scale_spread(*a, anim));
  }
}

TEST_CASE("character: skinning.hpp on real meshes", "[character]") {
  // On every listed mesh, at mid-clip (float, both pipelines sampled slerp + lerp):
  //   * dualq::skin (DQS, dominant-weight sign rule, two-phase scale) equals DLB composed by hand
  //     from blend and transform (sign of the first influence; the same on these meshes, whose
  //     influences never turn more than 180° apart): 1e-5 of the mesh's size, float rounding of
  //     a few products of size-1 rotations and size-s positions (and the pre-scales within 1e-6
  //     of 1 that skin_dqs takes as 1);
  //   * with a single influence, DQS equals LBS (skinning.hpp's and GLM's): the same motion;
  //   * skinning.hpp's LBS equals GLM's mat4 LBS.
  for (const auto& f : character::listed_assets()) {
    const auto a = load(f.path, f.animation);
    const auto rig = character::make_dq_rig<float>(*a);
    const auto mrig = character::make_matrix_rig(*a);
    const auto in = character::make_skin_input(*a);
    std::vector<character::pose<float>> local, world;
    std::vector<character::palette_entry<float>> pal;
    character::dq_palette<float> spal;
    std::vector<glm::mat4> mlocal, mworld, mpal;
    std::vector<dualq::skinning_matrix<float>> lpal;
    std::vector<dualq::vec3f> dqs, by_blend, lbs, lbs_glm;
    const double t = a->duration / 2;
    character::sample(rig, t, character::sampling::slerp_lerp, local);
    character::world_poses(rig, local, world);
    character::palette(rig, world, pal);
    character::to_skinning_palette(pal, spal);
    character::sample(mrig, t, mlocal);
    character::world_poses(mrig, mlocal, mworld);
    character::palette(mrig, mworld, mpal);
    character::to_skinning_palette(mpal, lpal);
    character::skin_dqs(in, spal, dqs);
    character::skin_dqs_by_blend(in, pal, by_blend);
    character::skin_lbs(in, lpal, lbs);
    character::skin_lbs_glm(in, mpal, lbs_glm);
    float size = 1, worst_single = 0, worst_blend = 0, worst_lbs = 0;
    int single = 0;
    for (std::size_t v = 0; v < dqs.size(); ++v) size = std::fmax(size, dualq::max_abs(lbs_glm[v]));
    for (std::size_t v = 0; v < dqs.size(); ++v) {
      worst_blend = std::fmax(worst_blend, dualq::max_abs(dqs[v] - by_blend[v]));
      worst_lbs = std::fmax(worst_lbs, dualq::max_abs(lbs[v] - lbs_glm[v]));
      if (in.weights[v][1] > 0) continue;
      ++single;
      worst_single = std::fmax(worst_single, dualq::max_abs(dqs[v] - lbs[v]));
    }
    INFO(f.path << ": size " << size << ", DQS - blend " << worst_blend << ", LBS - GLM " << worst_lbs << ", "
                << single << " one-influence vertices: DQS - LBS " << worst_single);
    CHECK(worst_blend <= 1e-5f * size);
    CHECK(worst_lbs <= 1e-5f * size);
    CHECK(worst_single <= 1e-5f * size);
  }
}

TEST_CASE("character: the scale path is skinning.hpp's scaled palette", "[character]") {
  // The FBX asset's palette entries carry scale (armature 100, mesh 1.21366 x 1 x 1): the
  // pipeline's (rigid, diag(prescale)) must be what try_build_scaled_palette (polar decomposition
  // of assimp's world · offset, in double) makes of the matrices. Tolerance: assimp's chain
  // sampled slerp + lerp, relative 4e-6 (between_tolerance), times the entry size.
  const auto a = load("FBX/animation_with_skeleton.fbx", 0);
  const aiAnimation* anim = a->scene->mAnimations[0];
  const auto rig = character::make_dq_rig<double>(*a);
  std::vector<character::pose<double>> local, world;
  std::vector<character::palette_entry<double>> pal;
  double worst_motion = 0, worst_scale = 0;
  for (int i = 0; i <= 20; ++i) {
    const double t = a->duration * i / 20;
    character::sample(rig, t, character::sampling::slerp_lerp, local);
    character::world_poses(rig, local, world);
    character::palette(rig, world, pal);
    std::map<std::string, amat> reference;
    assimp_world(a->scene, anim, t, reference);
    std::vector<dualq::mat4d> worlds, offsets;
    for (const auto& s : a->skin) {
      const amat& m = reference.at(a->joints[static_cast<std::size_t>(s.joint)].name);
      dualq::mat4d w{};
      for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c) w(r, c) = m[r][c];
      worlds.push_back(w);
      offsets.push_back(s.offset);
    }
    std::vector<dualq::dual_quaternion<double>> rigid(a->skin.size());
    std::vector<dualq::mat3d> scale(a->skin.size());
    const auto built = dualq::try_build_scaled_palette(worlds.data(), offsets.data(), a->skin.size(), rigid.data(), scale.data(), 1e-6);
    REQUIRE(static_cast<bool>(built));
    for (std::size_t k = 0; k < a->skin.size(); ++k) {
      const double size = std::fmax(1, dualq::max_abs(dualq::translation_part(rigid[k])));
      const double sign = dualq::dot(rigid[k].real, pal[k].motion.real) < 0 ? -1 : 1;
      const auto d = sign * pal[k].motion - rigid[k];
      worst_motion = std::fmax(worst_motion, std::fmax(dualq::length(d.real.vector()) + std::fabs(d.real.w),
                                                       (dualq::length(d.dual.vector()) + std::fabs(d.dual.w)) / size));
      const double s_size = std::fmax(std::fabs(pal[k].prescale.x), std::fmax(pal[k].prescale.y, pal[k].prescale.z));
      for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) {
          const double expected = r != c ? 0.0 : (r == 0 ? pal[k].prescale.x : r == 1 ? pal[k].prescale.y
                                                                                      : pal[k].prescale.z);
          worst_scale = std::fmax(worst_scale, std::fabs(scale[k](r, c) - expected) / s_size);
        }
    }
  }
  const double spread = scale_spread(*a, anim);
  INFO("rigid part worst " << worst_motion << ", scale worst " << worst_scale << ", scale spread " << spread);
  CHECK(worst_motion <= between_tolerance + 16 * spread);
  CHECK(worst_scale <= between_tolerance + spread);
  CHECK(std::fabs(pal[0].prescale.x / pal[0].prescale.y - 1.21366) < 1e-4);
  CHECK(std::fabs(pal[0].prescale.y - 100) < 1e-3);
}
