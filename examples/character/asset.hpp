// examples/character/asset.hpp — a real animated asset, loaded with assimp, as plain data.
//
// Shared by examples/character, tests/test_character.cpp and bench/bench_character.cpp; the
// library itself never includes assimp. load_asset() reads a file with assimp and returns:
//
//   joints      the node hierarchy flattened in depth-first order (a parent comes before its
//               children), each with its parent index and rest-pose local matrix L_j;
//   channels    per joint, the keyframes of the chosen animation (positions, rotations,
//               scalings with their times in ticks), or none (then L_j holds all frames);
//   skin        one entry per bone of every mesh: the joint it follows and its offset matrix
//               (assimp's aiBone::mOffsetMatrix, the inverse bind pose mesh → bone space);
//   mesh        all skinned meshes merged: positions, normals, triangles, and per vertex up to
//               8 influences (an index into `skin` and a weight), as in the file.
//
// assimp's convention for the pose of joint j at time t (the one every engine follows):
//   local_j(t)  = T(p(t)) R(q(t)) S(s(t)) from the channel keys (slerp for q, lerp for p, s),
//   world_j(t)  = world_parent(j)(t) · local_j(t),
//   palette_k   = world_joint(k)(t) · offset_k     (mesh-space bind vertex → world).
// Matrices here are dualq::mat4<double> (column-major, column vectors, like aiMatrix4x4 read
// by rows: a(row, col)). The scene is kept (`scene`) so that tests can evaluate assimp's own
// aiMatrix4x4 chain from it.
#pragma once

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <dualq/dualq.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace character {

/// The directory of Debian's assimp-testmodels package.
inline const char* const models_directory = "/usr/share/assimp/models/";

template <class Value>
struct key {
  double time;  // ticks
  Value value;
};

/// The keyframes of one joint (assimp's aiNodeAnim). Each track has at least one key.
struct channel {
  std::vector<key<dualq::vec3d>> positions;
  std::vector<key<dualq::quaterniond>> rotations;  // unit, as stored in the file (renormalized)
  std::vector<key<dualq::vec3d>> scalings;
};

struct joint {
  std::string name;
  int parent;               // -1 for the root
  dualq::mat4d rest_local;  // aiNode::mTransformation
  int channel;              // index into asset::channels, or -1
  const aiNode* node;       // the assimp node (for tests)
};

struct skin_joint {
  int joint;            // index into asset::joints
  dualq::mat4d offset;  // aiBone::mOffsetMatrix: inverse bind pose
  std::string name;
};

/// Up to 8 influences per vertex; unused slots have weight 0 and index 0.
constexpr int max_influences = 8;

struct skinned_mesh {
  std::vector<dualq::vec3d> positions;
  std::vector<dualq::vec3d> normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<std::uint16_t, max_influences>> joints;  // indices into asset::skin
  std::vector<std::array<float, max_influences>> weights;
  int influences = 0;  // the largest number of nonzero weights of any vertex
};

struct asset {
  std::string file;
  std::string animation_name;
  double duration = 0;          // ticks
  double ticks_per_second = 0;  // assimp's 0 ("unknown") is replaced by 25, assimp's default
  std::vector<joint> joints;
  std::vector<channel> channels;
  std::vector<skin_joint> skin;
  skinned_mesh mesh;
  unsigned animation_count = 0;
  unsigned mesh_count = 0;
  std::shared_ptr<Assimp::Importer> importer;  // owns `scene`
  const aiScene* scene = nullptr;

  double seconds() const { return ticks_per_second > 0 ? duration / ticks_per_second : 0; }
};

struct load_result {
  std::shared_ptr<asset> value;  // null on failure
  std::string error;
};

inline dualq::mat4d to_mat4(const aiMatrix4x4& m) {
  dualq::mat4d r{};
  const ai_real* rows[4] = {m[0], m[1], m[2], m[3]};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) r(i, j) = static_cast<double>(rows[i][j]);
  return r;
}
inline dualq::vec3d to_vec3(const aiVector3D& v) { return {v.x, v.y, v.z}; }
inline dualq::quaterniond to_quaternion(const aiQuaternion& q) { return dualq::normalize(dualq::quaterniond{q.w, q.x, q.y, q.z}); }

/// Loads `path` with assimp (triangulated, identical vertices joined, normals generated where
/// the file has none) and animation `animation` of it. Fails — with a message, never a
/// half-filled asset — when assimp cannot read the file, the animation does not exist, node
/// names repeat, a bone names no node, or a vertex has more than 8 influences.
inline load_result load_asset(const std::string& path, unsigned animation = 0) {
  auto importer = std::make_shared<Assimp::Importer>();
  const aiScene* scene = importer->ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals);
  if (scene == nullptr || scene->mRootNode == nullptr)
    return {nullptr, path + ": assimp: " + importer->GetErrorString()};
  if (animation >= scene->mNumAnimations)
    return {nullptr, path + ": has " + std::to_string(scene->mNumAnimations) + " animations, asked for #" + std::to_string(animation)};

  auto result = std::make_shared<asset>();
  asset& a = *result;
  a.file = path;
  a.animation_count = scene->mNumAnimations;
  a.mesh_count = scene->mNumMeshes;

  // Joints in depth-first order: parents first.
  std::map<std::string, int> by_name;
  std::vector<std::pair<const aiNode*, int>> stack{{scene->mRootNode, -1}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(a.joints.size());
    if (!by_name.emplace(node->mName.C_Str(), index).second)
      return {nullptr, path + ": node name '" + node->mName.C_Str() + "' is not unique"};
    a.joints.push_back({node->mName.C_Str(), parent, to_mat4(node->mTransformation), -1, node});
    for (unsigned c = node->mNumChildren; c-- > 0;) stack.push_back({node->mChildren[c], index});
  }

  const aiAnimation* anim = scene->mAnimations[animation];
  a.animation_name = anim->mName.C_Str();
  a.duration = anim->mDuration;
  a.ticks_per_second = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 25.0;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    const auto found = by_name.find(ch->mNodeName.C_Str());
    if (found == by_name.end()) return {nullptr, path + ": channel for unknown node '" + ch->mNodeName.C_Str() + "'"};
    if (ch->mNumPositionKeys == 0 || ch->mNumRotationKeys == 0 || ch->mNumScalingKeys == 0)
      return {nullptr, path + ": channel '" + ch->mNodeName.C_Str() + "' has an empty track"};
    channel out;
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) out.positions.push_back({ch->mPositionKeys[k].mTime, to_vec3(ch->mPositionKeys[k].mValue)});
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) out.rotations.push_back({ch->mRotationKeys[k].mTime, to_quaternion(ch->mRotationKeys[k].mValue)});
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) out.scalings.push_back({ch->mScalingKeys[k].mTime, to_vec3(ch->mScalingKeys[k].mValue)});
    a.joints[static_cast<std::size_t>(found->second)].channel = static_cast<int>(a.channels.size());
    a.channels.push_back(std::move(out));
  }

  // Skinned meshes, merged; the palette has one entry per (mesh, bone).
  skinned_mesh& mesh = a.mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    if (source->mNumBones == 0) continue;
    const auto first_vertex = static_cast<std::uint32_t>(mesh.positions.size());
    const std::size_t first_skin = a.skin.size();
    for (unsigned v = 0; v < source->mNumVertices; ++v) {
      mesh.positions.push_back(to_vec3(source->mVertices[v]));
      mesh.normals.push_back(source->HasNormals() ? to_vec3(source->mNormals[v]) : dualq::vec3d{0, 0, 1});
    }
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed mesh
      mesh.triangles.push_back({first_vertex + face.mIndices[0], first_vertex + face.mIndices[1], first_vertex + face.mIndices[2]});
    }
    mesh.joints.resize(mesh.positions.size(), {});
    mesh.weights.resize(mesh.positions.size(), {});
    for (unsigned b = 0; b < source->mNumBones; ++b) {
      const aiBone* bone = source->mBones[b];
      const auto found = by_name.find(bone->mName.C_Str());
      if (found == by_name.end()) return {nullptr, path + ": bone '" + bone->mName.C_Str() + "' names no node"};
      const auto skin_index = static_cast<std::uint16_t>(first_skin + b);
      a.skin.push_back({found->second, to_mat4(bone->mOffsetMatrix), bone->mName.C_Str()});
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mWeight <= 0) continue;
        const std::size_t vertex = first_vertex + vw.mVertexId;
        auto& weights = mesh.weights[vertex];
        int slot = 0;
        while (slot < max_influences && weights[static_cast<std::size_t>(slot)] > 0) ++slot;
        if (slot == max_influences) return {nullptr, path + ": a vertex has more than 8 influences"};
        weights[static_cast<std::size_t>(slot)] = vw.mWeight;
        mesh.joints[vertex][static_cast<std::size_t>(slot)] = skin_index;
        if (slot + 1 > mesh.influences) mesh.influences = slot + 1;
      }
    }
  }
  for (const auto& weights : mesh.weights)
    if (!(weights[0] > 0)) return {nullptr, path + ": a skinned vertex has no influence"};

  a.importer = std::move(importer);
  a.scene = scene;
  return {result, ""};
}

/// The assets of the real-character example and its tests: Debian's assimp-testmodels.
struct asset_file {
  const char* path;    // under models_directory
  unsigned animation;  // the animation shown by the example
};
inline const std::array<asset_file, 6>& listed_assets() {
  static const std::array<asset_file, 6> list = {{
      {"X/BCN_Epileptic.X", 0},
      {"X/Testwuson.X", 1},  // 0 run, 1 walk, 2 bind pose
      {"FBX/animation_with_skeleton.fbx", 0},
      {"glTF2/simple_skin/simple_skin.gltf", 0},
      {"BVH/01_01.bvh", 0},
      {"BVH/Boxing_Toes.bvh", 0},
  }};
  return list;
}

}  // namespace character
