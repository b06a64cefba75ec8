// bench/bench_character.cpp — real characters (Debian's assimp-testmodels, loaded by
// examples/character/asset.hpp): skinning whole meshes and animating a motion-capture hierarchy.
//
//   skin_<mesh>/float/*      one frame's skinning of a real mesh (mid-clip palette), per vertex:
//                            glm_lbs (Σ wᵢ Mᵢ with glm::mat4, then M (p; 1)), dualq_lbs and
//                            dualq_dqs (dualq::skin, skinning.hpp), dualq_dqs_blend (DLB composed
//                            by hand from blend and transform, as before skinning.hpp); for the
//                            FBX mesh, whose pre-scale is one matrix for every joint, also
//                            dualq_dqs_prescaled (the mesh pre-scaled per frame, then the rigid
//                            SIMD job: equal, since Σ wᵢ S / Σ wᵢ = S)
//                            meshes: bcn_epileptic (3014 vertices, ≤ 3 influences),
//                            testwuson (3205, ≤ 4), fbx_skeleton (2464, ≤ 6, two-phase scale)
//   hierarchy_01_01/<T>/*    all 2752 frames of BVH/01_01.bvh (38 nodes), world = parent · local
//                            from precomputed local poses, per joint and frame: glm_mat4 chain
//                            against dualq_chain (dual quaternion products)
//   animate_01_01/<T>/*      the same frames sampled half a tick after each key (so that every
//                            key pair is interpolated), then the chain: glm_mat4 (glm::slerp +
//                            glm::mix → mat4, mat4 chain) against dualq_sclerp (ScLERP of the
//                            dual quaternion keys, DQ chain) and dualq_slerp_lerp (slerp + lerp
//                            into a dual quaternion, DQ chain)
// Every case first checks its result against its twin (bench/support.hpp: a mismatch is an
// error row). A missing asset is an error row too.
#include <dualq/skinning.hpp>

#include "../examples/character/animation.hpp"
#include "support.hpp"

#include <memory>

namespace dualq::bench {
namespace {

using character::asset;

std::shared_ptr<asset> load(const char* path) {
  static std::map<std::string, std::shared_ptr<asset>> cache;
  auto found = cache.find(path);
  if (found == cache.end()) {
    const auto loaded = character::load_asset(std::string(character::models_directory) + path,
                                              std::string(path) == "X/Testwuson.X" ? 1 : 0);
    if (!loaded.value) std::fprintf(stderr, "bench_character: %s\n", loaded.error.c_str());
    found = cache.emplace(path, loaded.value).first;
  }
  return found->second;
}

// ---- skinning one frame of a real mesh ----------------------------------------------------------

struct skin_case {
  std::shared_ptr<asset> a;
  character::skin_input in;
  std::vector<character::palette_entry<float>> entries;
  character::dq_palette<float> dq;
  std::vector<glm::mat4> mat;
  std::vector<skinning_matrix<float>> lbs;
  std::vector<vec3f> reference_dqs, reference_lbs;  // by blend + transform, by GLM
  float size = 1;
};

const skin_case* skin_inputs(const char* path) {
  static std::map<std::string, std::unique_ptr<skin_case>> cache;
  auto found = cache.find(path);
  if (found != cache.end()) return found->second.get();
  auto c = std::make_unique<skin_case>();
  c->a = load(path);
  if (c->a) {
    const asset& a = *c->a;
    const auto rig = character::make_dq_rig<float>(a);
    const auto mrig = character::make_matrix_rig(a);
    c->in = character::make_skin_input(a);
    std::vector<character::pose<float>> local, world;
    std::vector<glm::mat4> mlocal, mworld;
    const double t = a.duration / 2;
    character::sample(rig, t, character::sampling::slerp_lerp, local);
    character::world_poses(rig, local, world);
    character::palette(rig, world, c->entries);
    character::to_skinning_palette(c->entries, c->dq);
    character::sample(mrig, t, mlocal);
    character::world_poses(mrig, mlocal, mworld);
    character::palette(mrig, mworld, c->mat);
    character::to_skinning_palette(c->mat, c->lbs);
    character::skin_dqs_by_blend(c->in, c->entries, c->reference_dqs);
    character::skin_lbs_glm(c->in, c->mat, c->reference_lbs);
    for (const auto& p : c->reference_lbs) c->size = std::fmax(c->size, max_abs(p));
  }
  return cache.emplace(path, std::move(c)).first->second.get();
}

/// Runs `skin(out)` as the timed body after checking out against `reference`.
template <class Skin>
void run_skin(benchmark::State& state, const char* path, Skin skin, bool dqs) {
  const skin_case* c = skin_inputs(path);
  if (!c->a) {
    state.SkipWithError("asset failed to load (assimp-testmodels installed?)");
    return;
  }
  std::vector<vec3f> out;
  skin(*c, out);
  // float skinning of positions of size `size`: a few dozen roundings.
  if (!agree(state, max_difference(out, dqs ? c->reference_dqs : c->reference_lbs), tolerance<float>(64, c->size),
             dqs ? "DQS vs blend + transform" : "LBS vs GLM LBS"))
    return;
  for (auto _ : state) {
    skin(*c, out);
    escape(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(c->in.positions.size()));
}

/// DQS with one common pre-scale S: p_s = S p for every vertex (a pass per frame), then the rigid
/// job. Equal to the two-phase job when every palette_scale entry is S (here they agree to 1e-6).
void skin_prescaled(const skin_case& c, std::vector<vec3f>& scaled, character::skin_input& work, std::vector<vec3f>& out) {
  const mat3<float>& s = c.dq.scales.front();
  for (std::size_t v = 0; v < c.in.positions.size(); ++v) scaled[v] = s * c.in.positions[v];
  work.positions.swap(scaled);
  const character::dq_palette<float> rigid{c.dq.motions, {}};
  character::skin_dqs(work, rigid, out);
  work.positions.swap(scaled);
}

void register_skinning(const std::string& family, const char* path) {
  add<float>(family, "glm_lbs", [path](benchmark::State& state) {
    run_skin(
        state, path, [](const skin_case& c, std::vector<vec3f>& out) { character::skin_lbs_glm(c.in, c.mat, out); }, false);
  });
  add<float>(family, "dualq_lbs", [path](benchmark::State& state) {
    run_skin(
        state, path, [](const skin_case& c, std::vector<vec3f>& out) { character::skin_lbs(c.in, c.lbs, out); }, false);
  });
  add<float>(family, "dualq_dqs", [path](benchmark::State& state) {
    run_skin(
        state, path, [](const skin_case& c, std::vector<vec3f>& out) { character::skin_dqs(c.in, c.dq, out); }, true);
  });
  add<float>(family, "dualq_dqs_blend", [path](benchmark::State& state) {
    run_skin(
        state, path, [](const skin_case& c, std::vector<vec3f>& out) { character::skin_dqs_by_blend(c.in, c.entries, out); }, true);
  });
  if (std::string(path) != "FBX/animation_with_skeleton.fbx") return;
  add<float>(family, "dualq_dqs_prescaled", [path](benchmark::State& state) {
    const skin_case* c = skin_inputs(path);
    bool common = c->a && !c->dq.scales.empty();
    // Equal up to the float noise of the file's scales (1e-6 relative, character::uniform_tolerance).
    for (std::size_t k = 0; common && k < c->dq.scales.size(); ++k)
      for (std::size_t i = 0; i < 9; ++i)
        common = common && std::fabs(c->dq.scales[k].data[i] - c->dq.scales[0].data[i]) <=
                               float(character::uniform_tolerance) * std::fabs(c->dq.scales[0](0, 0));
    if (!common) {
      state.SkipWithError("the palette has no common pre-scale");
      return;
    }
    character::skin_input work = c->in;
    std::vector<vec3f> scaled(c->in.positions.size());
    run_skin(
        state, path, [&](const skin_case& cc, std::vector<vec3f>& out) { skin_prescaled(cc, scaled, work, out); }, true);
  });
}

// ---- the motion-capture hierarchy ---------------------------------------------------------------

template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T> using glm_quat = glm::qua<T, glm::defaultp>;
template <class T> using glm_vec3 = glm::vec<3, T, glm::defaultp>;

template <class T>
struct bvh_case {
  std::shared_ptr<asset> a;
  character::dq_rig<T> rig;
  std::vector<double> times;                  // every key time (every frame of the clip)
  std::vector<dual_quaternion<T>> dq_locals;  // [frame][joint]
  std::vector<glm_mat4<T>> mat_locals;
  std::size_t joints = 0;
  bool rigid = true;  // no scale anywhere (checked)
};

template <class T>
const bvh_case<T>& bvh() {
  static const bvh_case<T> c = [] {
    bvh_case<T> b;
    b.a = load("BVH/01_01.bvh");
    if (!b.a) return b;
    b.rig = character::make_dq_rig<T>(*b.a);
    b.joints = b.a->joints.size();
    for (const auto& k : b.a->channels[0].rotations) b.times.push_back(k.time);
    std::vector<character::pose<T>> local;
    for (const double t : b.times) {
      character::sample(b.rig, t, character::sampling::screw, local);
      for (const auto& p : local) {
        b.rigid = b.rigid && p.scale == T(1) && p.similarity;
        b.dq_locals.push_back(p.motion);
        b.mat_locals.push_back(glm_matrix_of(p.motion));
      }
    }
    return b;
  }();
  return c;
}

template <class T>
void hierarchy_glm(benchmark::State& state) {
  const auto& b = bvh<T>();
  if (!b.a || !b.rigid) {
    state.SkipWithError("BVH/01_01.bvh failed to load or carries scale");
    return;
  }
  std::vector<glm_mat4<T>> world(b.mat_locals.size());
  const auto run = [&] {
    for (std::size_t f = 0; f < b.times.size(); ++f) {
      const std::size_t o = f * b.joints;
      for (std::size_t j = 0; j < b.joints; ++j) {
        const int p = b.rig.parents[j];
        world[o + j] = p < 0 ? b.mat_locals[o + j] : world[o + std::size_t(p)] * b.mat_locals[o + j];
      }
    }
  };
  run();
  std::vector<dual_quaternion<T>> dq(b.dq_locals.size());
  for (std::size_t f = 0; f < b.times.size(); ++f)
    for (std::size_t j = 0; j < b.joints; ++j) {
      const int p = b.rig.parents[j];
      const std::size_t i = f * b.joints + j;
      dq[i] = p < 0 ? b.dq_locals[i] : dq[f * b.joints + std::size_t(p)] * b.dq_locals[i];
    }
  double worst = 0;
  for (std::size_t i = 0; i < dq.size(); ++i)
    worst = std::fmax(worst, double(max_difference(std::vector<rigid12<T>>{to_rigid12(world[i])}, {to_rigid12(dq[i])})));
  // 10-deep chains with translations up to ~50: a few hundred roundings of size 50.
  if (!agree(state, worst, tolerance<T>(512, 64), "glm mat4 chain vs dualq chain")) return;
  for (auto _ : state) {
    run();
    escape(world);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(world.size()));
}

template <class T>
void hierarchy_dualq(benchmark::State& state) {
  const auto& b = bvh<T>();
  if (!b.a || !b.rigid) {
    state.SkipWithError("BVH/01_01.bvh failed to load or carries scale");
    return;
  }
  std::vector<dual_quaternion<T>> world(b.dq_locals.size());
  const auto run = [&] {
    for (std::size_t f = 0; f < b.times.size(); ++f) {
      const std::size_t o = f * b.joints;
      for (std::size_t j = 0; j < b.joints; ++j) {
        const int p = b.rig.parents[j];
        world[o + j] = p < 0 ? b.dq_locals[o + j] : world[o + std::size_t(p)] * b.dq_locals[o + j];
      }
    }
  };
  run();
  std::vector<glm_mat4<T>> m(b.mat_locals.size());
  for (std::size_t f = 0; f < b.times.size(); ++f)
    for (std::size_t j = 0; j < b.joints; ++j) {
      const int p = b.rig.parents[j];
      const std::size_t i = f * b.joints + j;
      m[i] = p < 0 ? b.mat_locals[i] : m[f * b.joints + std::size_t(p)] * b.mat_locals[i];
    }
  double worst = 0;
  for (std::size_t i = 0; i < m.size(); ++i)
    worst = std::fmax(worst, double(max_difference(std::vector<rigid12<T>>{to_rigid12(world[i])}, {to_rigid12(m[i])})));
  if (!agree(state, worst, tolerance<T>(512, 64), "dualq chain vs glm mat4 chain")) return;
  for (auto _ : state) {
    run();
    escape(world);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(world.size()));
}

/// Sampling half a tick after every key, then the chain, in GLM (slerp + mix → mat4).
template <class T>
void animate_glm(benchmark::State& state) {
  const auto& b = bvh<T>();
  if (!b.a || !b.rigid) {
    state.SkipWithError("BVH/01_01.bvh failed to load or carries scale");
    return;
  }
  std::vector<glm_mat4<T>> local(b.joints), world(b.joints * b.times.size());
  const auto run = [&] {
    for (std::size_t f = 0; f < b.times.size(); ++f) {
      const double t = b.times[f] + 0.5;
      for (std::size_t j = 0; j < b.joints; ++j) {
        const int k = b.rig.tracks[j];
        if (k < 0) {
          local[j] = glm_matrix_of(b.rig.rest[j].motion);
          continue;
        }
        const auto& tr = b.rig.keys[std::size_t(k)];
        const auto [i, fr] = character::locate(tr.times, t);
        const std::size_t i1 = fr == 0.0 ? i : i + 1;
        const T x = T(fr);
        const glm_quat<T> r = glm::slerp(to_glm(tr.rotations[i]), to_glm(tr.rotations[i1]), x);
        const glm_vec3<T> p = glm::mix(to_glm(tr.translations[i]), to_glm(tr.translations[i1]), x);
        local[j] = glm::mat4_cast(r);
        local[j][3] = glm::vec<4, T, glm::defaultp>(p, T(1));
      }
      const std::size_t o = f * b.joints;
      for (std::size_t j = 0; j < b.joints; ++j) {
        const int p = b.rig.parents[j];
        world[o + j] = p < 0 ? local[j] : world[o + std::size_t(p)] * local[j];
      }
    }
  };
  run();
  // Against the dual quaternion chain sampled the same way (slerp + lerp).
  std::vector<character::pose<T>> l, w;
  double worst = 0;
  for (std::size_t f = 0; f < b.times.size(); ++f) {
    character::sample(b.rig, b.times[f] + 0.5, character::sampling::slerp_lerp, l);
    character::world_poses(b.rig, l, w);
    for (std::size_t j = 0; j < b.joints; ++j)
      worst = std::fmax(worst, double(max_difference(std::vector<rigid12<T>>{to_rigid12(world[f * b.joints + j])}, {to_rigid12(w[j].motion)})));
  }
  if (!agree(state, worst, tolerance<T>(2048, 64), "glm animation vs dualq slerp+lerp animation")) return;
  for (auto _ : state) {
    run();
    escape(world);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(world.size()));
}

template <class T>
void animate_dualq(benchmark::State& state, character::sampling mode) {
  const auto& b = bvh<T>();
  if (!b.a || !b.rigid) {
    state.SkipWithError("BVH/01_01.bvh failed to load or carries scale");
    return;
  }
  std::vector<dual_quaternion<T>> local(b.joints), world(b.joints * b.times.size());
  const auto run = [&] {
    for (std::size_t f = 0; f < b.times.size(); ++f) {
      const double t = b.times[f] + 0.5;
      for (std::size_t j = 0; j < b.joints; ++j) {
        const int k = b.rig.tracks[j];
        if (k < 0) {
          local[j] = b.rig.rest[j].motion;
          continue;
        }
        const auto& tr = b.rig.keys[std::size_t(k)];
        const auto [i, fr] = character::locate(tr.times, t);
        const T x = T(fr);
        if (fr == 0.0) local[j] = tr.motions[i];
        else if (mode == character::sampling::screw) local[j] = sclerp(tr.motions[i], tr.motions[i + 1], x);
        else local[j] = dual_quaternion<T>::from_rotation_translation(slerp(tr.rotations[i], tr.rotations[i + 1], x),
                                                                      (T(1) - x) * tr.translations[i] + x * tr.translations[i + 1]);
      }
      const std::size_t o = f * b.joints;
      for (std::size_t j = 0; j < b.joints; ++j) {
        const int p = b.rig.parents[j];
        world[o + j] = p < 0 ? local[j] : world[o + std::size_t(p)] * local[j];
      }
    }
  };
  run();
  // Against the pipeline's own sampling + chain (animation.hpp), the same mode.
  std::vector<character::pose<T>> l, w;
  double worst = 0;
  for (std::size_t f = 0; f < b.times.size(); ++f) {
    character::sample(b.rig, b.times[f] + 0.5, mode, l);
    character::world_poses(b.rig, l, w);
    for (std::size_t j = 0; j < b.joints; ++j)
      worst = std::fmax(worst, double(max_difference(std::vector<rigid12<T>>{to_rigid12(world[f * b.joints + j])}, {to_rigid12(w[j].motion)})));
  }
  if (!agree(state, worst, tolerance<T>(512, 64), "dualq animation vs animation.hpp")) return;
  for (auto _ : state) {
    run();
    escape(world);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(world.size()));
}

template <class T>
void register_hierarchy() {
  add<T>("hierarchy_01_01", "glm_mat4", hierarchy_glm<T>);
  add<T>("hierarchy_01_01", "dualq_chain", hierarchy_dualq<T>);
  add<T>("animate_01_01", "glm_mat4", animate_glm<T>);
  add<T>("animate_01_01", "dualq_sclerp", [](benchmark::State& s) { animate_dualq<T>(s, character::sampling::screw); });
  add<T>("animate_01_01", "dualq_slerp_lerp", [](benchmark::State& s) { animate_dualq<T>(s, character::sampling::slerp_lerp); });
}

void register_float() {
  register_skinning("skin_bcn_epileptic", "X/BCN_Epileptic.X");
  register_skinning("skin_testwuson", "X/Testwuson.X");
  register_skinning("skin_fbx_skeleton", "FBX/animation_with_skeleton.fbx");
  register_hierarchy<float>();
}

}  // namespace
}  // namespace dualq::bench

int main(int argc, char** argv) {
  return dualq::bench::run_benchmarks(argc, argv, dualq::bench::register_float, dualq::bench::register_hierarchy<double>);
}
