// examples/character/character.cpp — real characters end to end: Debian's assimp-testmodels
// loaded with assimp, animated with ScLERP, world motions as dual quaternion chains, skinned
// by dual quaternion skinning (DQS) and by linear blend skinning (LBS), and drawn.
//
// For each listed asset (asset.hpp) and its animation, sampled at 30 frames per second (--fps):
//   * the dual quaternion pipeline (float): ScLERP between keys (Goldman §1.6.3), the chain
//     world = parent · local (§1.2), the palette world · offset with the scale path of
//     animation.hpp (pre-scale, then the rigid part), DQS by dualq::skin (skinning.hpp: DLB of the
//     palette, §1.6.3, applied to each vertex, §1.4.1);
//   * the matrix pipeline (GLM, float): slerp + lerp keys, mat4 chain, mat4 palette, LBS (GLM's
//     mat4 sum, and skinning.hpp's LBS job on the same palette, which draws the pictures).
// It prints vertex, triangle, bone and frame counts; how far the DQ chain sampled the matrix
// way is from the GLM chain (their agreement is the program's self-check, with the
// one-influence vertices, where DQS and LBS must agree); how far ScLERP moves joints from
// slerp + lerp between keys; the largest per-vertex DQS − LBS distance; at the joint pairs that
// turn most against each other (bend and twist), the area change of the triangles they share
// (LBS loses area there, DQS tends to bulge); the candy wrapper itself on BCN_Epileptic's
// forearm twisted by hand (twist_study); and the time per frame of each phase of both pipelines.
// With --images DIR it writes character-<asset>.png there: a filmstrip of poses, DQS above
// LBS, triangles tinted red where they lost area and yellow where they gained it, and a
// close-up of the region turned most (and character-twist.png, the twisted forearm).
#include "animation.hpp"
#include "raster.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace character;
using clock_type = std::chrono::steady_clock;
using vec3f = dualq::vec3f;

double seconds_since(clock_type::time_point start) {
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

/// The rotation angle between two unit quaternions (as rotations): 2 acos |p · q|.
float angle_between(const dualq::quaternionf& p, const dualq::quaternionf& q) {
  return 2 * std::acos(std::min(1.0f, std::fabs(dualq::dot(p, q))));
}

float triangle_area(const std::vector<vec3f>& p, const std::array<std::uint32_t, 3>& t) {
  return 0.5f * dualq::length(dualq::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
}

/// The pose of one frame in both pipelines.
struct frame_state {
  std::vector<pose<float>> local, world, world_lerp;
  std::vector<palette_entry<float>> palette, palette_lerp;
  dq_palette<float> skinning_palette, skinning_palette_lerp;
  std::vector<glm::mat4> mlocal, mworld, mpalette;
  std::vector<dualq::skinning_matrix<float>> lbs_palette;
  std::vector<vec3f> dqs, lbs, rest;  // rest: the mesh pre-scaled (area reference)
  std::vector<vec3f> dqs_lerp;        // DQS of the slerp + lerp palette (compared with LBS)
};

struct pipelines {
  const asset& a;
  dq_rig<float> rig = make_dq_rig<float>(a);
  matrix_rig mrig = make_matrix_rig(a);
  skin_input input = make_skin_input(a);

  /// Both pipelines at time t; with twist_joint ≥ 0 that joint is also turned by `angle` about
  /// its bone axis (the direction to its first child, in its own frame), applied first.
  void evaluate(double t, frame_state& s, int twist_joint = -1, float angle = 0) const {
    sample(rig, t, sampling::screw, s.local);
    sample(mrig, t, s.mlocal);
    if (twist_joint >= 0) {
      const auto j = std::size_t(twist_joint);
      std::size_t child = j + 1;
      while (child < rig.parents.size() && rig.parents[child] != twist_joint) ++child;
      const vec3f axis = child < rig.parents.size() ? dualq::translation_part(s.local[child].motion) : vec3f{1, 0, 0};
      s.local[j].motion = s.local[j].motion * dualq::dual_quaternion<float>::rotation(angle, axis);
      s.mlocal[j] = s.mlocal[j] * glm::rotate(glm::mat4(1.0f), angle, dualq::to_glm(axis));
    }
    world_poses(rig, s.local, s.world);
    palette(rig, s.world, s.palette);
    to_skinning_palette(s.palette, s.skinning_palette);
    skin_dqs(input, s.skinning_palette, s.dqs);
    world_poses(mrig, s.mlocal, s.mworld);
    palette(mrig, s.mworld, s.mpalette);
    to_skinning_palette(s.mpalette, s.lbs_palette);
    skin_lbs(input, s.lbs_palette, s.lbs);
    s.rest.resize(input.positions.size());
    for (std::size_t v = 0; v < input.positions.size(); ++v) {
      vec3f scale{0, 0, 0};
      float sum = 0;
      for (std::size_t i = 0; i < max_influences; ++i) {
        const float w = input.weights[v][i];
        if (w > 0) {
          scale += w * s.palette[input.joints[v][i]].prescale;
          sum += w;
        }
      }
      const vec3f& p = input.positions[v];
      s.rest[v] = {p.x * scale.x / sum, p.y * scale.y / sum, p.z * scale.z / sum};
    }
  }
};

/// A blend region: the vertices whose two largest influences are joints i and k, both ≥ 0.2.
struct region {
  int i, k;
  std::vector<std::size_t> triangles;
  float angle = 0;  // largest angle between the two palette rotations over the clip
  double time = 0;  // when
};

std::vector<region> blend_regions(const asset& a) {
  std::map<std::pair<int, int>, region> by_pair;
  std::vector<std::pair<int, int>> vertex_pair(a.mesh.positions.size(), {-1, -1});
  for (std::size_t v = 0; v < a.mesh.positions.size(); ++v) {
    std::array<std::pair<float, int>, max_influences> w{};
    for (std::size_t s = 0; s < max_influences; ++s) w[s] = {a.mesh.weights[v][s], a.mesh.joints[v][s]};
    std::sort(w.begin(), w.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    if (w[1].first >= 0.2f) vertex_pair[v] = {std::min(w[0].second, w[1].second), std::max(w[0].second, w[1].second)};
  }
  for (std::size_t t = 0; t < a.mesh.triangles.size(); ++t) {
    const auto& tri = a.mesh.triangles[t];
    const auto p = vertex_pair[tri[0]];
    if (p.first < 0 || vertex_pair[tri[1]] != p || vertex_pair[tri[2]] != p) continue;
    auto& r = by_pair[p];
    r.i = p.first;
    r.k = p.second;
    r.triangles.push_back(t);
  }
  std::vector<region> out;
  for (auto& [pair, r] : by_pair)
    if (r.triangles.size() >= 6) out.push_back(r);
  return out;
}

float region_area(const std::vector<vec3f>& p, const asset& a, const region& r) {
  float sum = 0;
  for (const std::size_t t : r.triangles) sum += triangle_area(p, a.mesh.triangles[t]);
  return sum;
}

/// The vertices moved by joint i or k (weight ≥ 0.1): the limb around a blend region.
std::vector<std::size_t> limb_vertices(const asset& a, const region& r) {
  std::vector<std::size_t> out;
  for (std::size_t v = 0; v < a.mesh.positions.size(); ++v)
    for (std::size_t s = 0; s < max_influences; ++s)
      if (a.mesh.weights[v][s] >= 0.1f && (a.mesh.joints[v][s] == r.i || a.mesh.joints[v][s] == r.k)) {
        out.push_back(v);
        break;
      }
  return out;
}

/// Red where a triangle lost area against the rest mesh, yellow where it gained.
std::vector<rgb> area_colors(const asset& a, const std::vector<vec3f>& skinned, const std::vector<vec3f>& rest) {
  const rgb base{0.62f, 0.70f, 0.82f}, shrunk{0.95f, 0.12f, 0.08f}, grown{0.98f, 0.85f, 0.15f};
  std::vector<rgb> out;
  for (const auto& t : a.mesh.triangles) {
    const float r0 = triangle_area(rest, t);
    const float ratio = r0 > 0 ? triangle_area(skinned, t) / r0 : 1.0f;
    // Tinted from 15% change on, fully at 50%: the rig's own stretching stays mostly untinted.
    const float s = std::clamp((0.85f - ratio) / 0.35f, 0.0f, 1.0f), g = std::clamp((ratio - 1.15f) / 0.35f, 0.0f, 1.0f);
    const rgb& target = ratio < 1 ? shrunk : grown;
    const float m = ratio < 1 ? s : g;
    out.push_back({base[0] + m * (target[0] - base[0]), base[1] + m * (target[1] - base[1]), base[2] + m * (target[2] - base[2])});
  }
  return out;
}

/// A 3/4 view: the listed assets are all y-up; the camera faces the longer horizontal side of
/// the clip's box (x or z), turned by 30° about up.
camera make_camera(const vec3f& lo, const vec3f& hi) {
  const vec3f e = hi - lo;
  const vec3f up{0, 1, 0};
  const vec3f right = e.x >= e.z ? vec3f{1, 0, 0} : vec3f{0, 0, 1};
  const dualq::quaternionf turn = dualq::quaternionf::rotation(0.52f, up);
  camera c;
  c.up = up;
  c.right = dualq::rotate(turn, right);
  c.forward = dualq::cross(c.right, c.up);
  return c;
}

/// Fits the camera (scale and centre) to points in a viewport.
void fit(camera& c, const std::vector<vec3f>& points, float x, float y, float w, float h, float fill) {
  float r0 = 1e30f, r1 = -1e30f, u0 = 1e30f, u1 = -1e30f;
  for (const vec3f& p : points) {
    r0 = std::min(r0, dualq::dot(c.right, p));
    r1 = std::max(r1, dualq::dot(c.right, p));
    u0 = std::min(u0, dualq::dot(c.up, p));
    u1 = std::max(u1, dualq::dot(c.up, p));
  }
  c.pixels_per_unit = fill * std::min(w / std::max(r1 - r0, 1e-6f), h / std::max(u1 - u0, 1e-6f));
  c.centre = 0.5f * (r0 + r1) * c.right + 0.5f * (u0 + u1) * c.up;
  c.viewport_x = x;
  c.viewport_y = y;
  c.viewport_w = w;
  c.viewport_h = h;
}

std::string file_stem(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  stem = stem.substr(0, stem.find('.'));
  std::transform(stem.begin(), stem.end(), stem.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return stem;
}

struct outcome {
  bool ok = true;
};

/// Draws the filmstrip: `times` in columns, then a close-up of `focus` at its worst time.
bool draw_filmstrip(const pipelines& p, const std::vector<double>& times, const region& focus,
                    const vec3f& lo, const vec3f& hi, const std::string& path) {
  const asset& a = p.a;
  const int cell_w = 190, cell_h = 250, header = 22, label = 44;
  const int columns = int(times.size()) + 1;
  canvas img(label + columns * cell_w, header + 2 * cell_h, {1, 1, 1});
  const rgb ink{0.1f, 0.1f, 0.1f};
  img.text(label + 4, 4, file_stem(a.file) + "  " + a.animation_name, ink, 2);
  img.text(4, header + cell_h / 2 - 7, "DQS", ink, 2);
  img.text(4, header + cell_h + cell_h / 2 - 7, "LBS", ink, 2);
  frame_state s;
  camera cam = make_camera(lo, hi);
  for (int c = 0; c < columns; ++c) {
    const bool close_up = c == columns - 1;
    const double t = close_up ? focus.time : times[std::size_t(c)];
    p.evaluate(t, s);
    const float x = float(label + c * cell_w);
    std::vector<vec3f> frame_points = s.dqs;
    frame_points.insert(frame_points.end(), s.lbs.begin(), s.lbs.end());
    if (close_up) {
      std::vector<vec3f> region_points;
      for (const std::size_t v : limb_vertices(a, focus)) region_points.push_back(s.dqs[v]);
      fit(cam, region_points, x, float(header), float(cell_w), float(cell_h), 0.9f);
      img.rectangle(label + c * cell_w, header, 2, 2 * cell_h, {0.3f, 0.3f, 0.3f});
    } else {
      fit(cam, frame_points, x, float(header), float(cell_w), float(cell_h), 0.92f);
    }
    img.clip(label + c * cell_w, header, cell_w, cell_h);
    draw_mesh(img, cam, s.dqs, a.mesh.triangles, area_colors(a, s.dqs, s.rest));
    camera lower = cam;
    lower.viewport_y += float(cell_h);
    img.clip(label + c * cell_w, header + cell_h, cell_w, cell_h);
    draw_mesh(img, lower, s.lbs, a.mesh.triangles, area_colors(a, s.lbs, s.rest));
    img.clip(0, 0, img.width(), img.height());
    char caption[64];
    std::snprintf(caption, sizeof caption, close_up ? "ZOOM %.2fS" : "T %.2fS", t / a.ticks_per_second);
    img.text(label + c * cell_w + 6, header + cell_h - 14, caption, ink, 1);
  }
  img.rectangle(label, header + cell_h - 1, columns * cell_w, 1, {0.6f, 0.6f, 0.6f});
  return img.write_png(path);
}

/// The candy wrapper on a real rig: BCN_Epileptic at its first frame with the left forearm
/// turned about its own axis by growing angles. The elbow's blend region (upper arm and
/// forearm weights) twists about that axis: LBS pulls its vertices towards the axis (the
/// collapse), DQS turns each of them about the axis, which keeps its distance. Prints the mean
/// distance of the region's vertices from the axis per angle (against the untwisted pose),
/// draws character-twist.png, and checks that DQS keeps the distance within 2% and LBS loses
/// more than 10% at 150° and beyond.
bool twist_study(const std::string& image_directory) {
  const auto loaded = load_asset(std::string(models_directory) + "X/BCN_Epileptic.X", 0);
  if (!loaded.value) {
    std::printf("FAILED to load: %s\n", loaded.error.c_str());
    return false;
  }
  const asset& a = *loaded.value;
  const pipelines p{a};
  int forearm = -1, upper = -1, forearm_joint = -1;
  for (std::size_t k = 0; k < a.skin.size(); ++k) {
    if (a.skin[k].name == "B_ForeArm_Left") {
      forearm = int(k);
      forearm_joint = a.skin[k].joint;
    }
    if (a.skin[k].name == "B_UpperArm_Left") upper = int(k);
  }
  if (forearm < 0 || upper < 0) {
    std::printf("FAILED: no left arm in BCN_Epileptic\n");
    return false;
  }
  region elbow{std::min(upper, forearm), std::max(upper, forearm), {}, 0, 0};
  for (const region& r : blend_regions(a))
    if (r.i == elbow.i && r.k == elbow.k) elbow.triangles = r.triangles;
  std::printf("==== the candy wrapper on a real rig: X/BCN_Epileptic.X, left forearm twisted about its axis\n");
  const float angles[] = {0, 60, 120, 150, 170};
  frame_state s;
  bool ok = !elbow.triangles.empty();
  std::vector<std::uint32_t> elbow_vertices;
  for (const std::size_t t : elbow.triangles)
    for (const auto v : a.mesh.triangles[t]) elbow_vertices.push_back(v);
  std::sort(elbow_vertices.begin(), elbow_vertices.end());
  elbow_vertices.erase(std::unique(elbow_vertices.begin(), elbow_vertices.end()), elbow_vertices.end());
  std::size_t child = std::size_t(forearm_joint) + 1;
  while (child < a.joints.size() && a.joints[child].parent != forearm_joint) ++child;
  // Mean distance of the elbow vertices from the forearm's axis (world), which the twist keeps.
  const auto mean_radius = [&](const std::vector<vec3f>& positions) {
    const pose<float>& w = s.world[std::size_t(forearm_joint)];
    const vec3f origin = dualq::translation_part(w.motion);
    const vec3f axis = dualq::normalize(dualq::translation_part(s.world[child].motion) - origin);
    float sum = 0;
    for (const auto v : elbow_vertices) sum += dualq::length(dualq::cross(positions[v] - origin, axis));
    return sum / float(elbow_vertices.size());
  };
  p.evaluate(0, s);
  const float rest_radius = mean_radius(s.dqs);
  const int cell_w = 190, cell_h = 230, header = 22, label = 44;
  canvas img(label + 5 * cell_w, header + 2 * cell_h, {1, 1, 1});
  const rgb ink{0.1f, 0.1f, 0.1f};
  img.text(label + 4, 4, "BCN_EPILEPTIC  LEFT FOREARM TWISTED ABOUT ITS AXIS", ink, 2);
  img.text(4, header + cell_h / 2 - 7, "DQS", ink, 2);
  img.text(4, header + cell_h + cell_h / 2 - 7, "LBS", ink, 2);
  for (int c = 0; c < 5; ++c) {
    const float degrees = angles[c];
    p.evaluate(0, s, forearm_joint, degrees * 3.14159265f / 180);
    const float dqs = mean_radius(s.dqs) / rest_radius - 1, lbs = mean_radius(s.lbs) / rest_radius - 1;
    std::printf("  twist %5.1f deg: elbow region (%zu vertices) distance from the forearm axis DQS %+6.1f%%, LBS %+6.1f%%\n",
                double(degrees), elbow_vertices.size(), 100.0 * dqs, 100.0 * lbs);
    if (degrees >= 150 && !(std::fabs(dqs) < 0.02f && lbs < -0.10f)) ok = false;
    std::vector<vec3f> arm;
    for (const std::size_t v : limb_vertices(a, elbow)) arm.push_back(s.dqs[v]);
    vec3f lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (const vec3f& q : s.dqs)
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], q[k]);
        hi[k] = std::max(hi[k], q[k]);
      }
    camera cam = make_camera(lo, hi);
    fit(cam, arm, float(label + c * cell_w), float(header), float(cell_w), float(cell_h), 0.95f);
    img.clip(label + c * cell_w, header, cell_w, cell_h);
    draw_mesh(img, cam, s.dqs, a.mesh.triangles, area_colors(a, s.dqs, s.rest));
    camera lower = cam;
    lower.viewport_y += float(cell_h);
    img.clip(label + c * cell_w, header + cell_h, cell_w, cell_h);
    draw_mesh(img, lower, s.lbs, a.mesh.triangles, area_colors(a, s.lbs, s.rest));
    img.clip(0, 0, img.width(), img.height());
    char caption[64];
    std::snprintf(caption, sizeof caption, "%.0f DEG", double(degrees));
    img.text(label + c * cell_w + 6, header + 4, caption, ink, 2);
    char numbers[64];
    std::snprintf(numbers, sizeof numbers, "ELBOW RADIUS %+.0f%%", 100.0 * dqs);
    img.text(label + c * cell_w + 6, header + cell_h - 14, numbers, ink, 1);
    std::snprintf(numbers, sizeof numbers, "ELBOW RADIUS %+.0f%%", 100.0 * lbs);
    img.text(label + c * cell_w + 6, header + 2 * cell_h - 14, numbers, ink, 1);
  }
  img.rectangle(label, header + cell_h - 1, 5 * cell_w, 1, {0.6f, 0.6f, 0.6f});
  if (!ok) std::printf("  CHECK FAILED: at 150 deg and beyond DQS should keep the elbow's radius (2%%) and LBS lose > 10%%\n");
  if (!image_directory.empty()) {
    const std::string path = image_directory + "/character-twist.png";
    if (img.write_png(path)) std::printf("  wrote %s\n", path.c_str());
    else {
      std::printf("  FAILED to write %s\n", path.c_str());
      ok = false;
    }
  }
  return ok;
}

outcome run(const asset_file& f, const std::string& image_directory, double fps) {
  outcome result;
  const auto loaded = load_asset(std::string(models_directory) + f.path, f.animation);
  if (!loaded.value) {
    std::printf("FAILED to load: %s\n", loaded.error.c_str());
    result.ok = false;
    return result;
  }
  const asset& a = *loaded.value;
  const pipelines p{a};
  const int frames = 1 + int(std::floor(a.seconds() * fps));
  std::printf("==== %s, animation '%s' (%u of %u)\n", f.path, a.animation_name.c_str(), f.animation + 1, a.animation_count);
  std::printf("  %zu vertices, %zu triangles (%u meshes), %zu bones in %zu nodes, up to %d influences/vertex\n",
              a.mesh.positions.size(), a.mesh.triangles.size(), a.mesh_count, a.skin.size(), a.joints.size(), a.mesh.influences);
  std::printf("  %.2f s at %.0f ticks/s, sampled at %g fps: %d frames\n", a.seconds(), a.ticks_per_second, fps, frames);
  int flagged = 0;
  float largest_scale = 1;
  {
    std::vector<pose<float>> local, world;
    sample(p.rig, 0, sampling::screw, local);
    world_poses(p.rig, local, world);
    for (const auto& w : world) {
      flagged += !w.similarity;
      if (w.similarity) largest_scale = std::max(largest_scale, w.scale);
    }
  }
  if (flagged > 0 || largest_scale != 1)
    std::printf("  scale: %d nodes with non-uniform scale (none skinned: %s), joint scale up to %g, offsets %s\n", flagged,
                "checked in tests", largest_scale, p.rig.offsets_decomposed ? "rigid after a diagonal pre-scale" : "NOT decomposable");

  // Agreement and differences over every frame.
  frame_state s;
  auto regions = blend_regions(a);
  double chain_gap = 0, sclerp_gap = 0, dqs_lbs = 0, single_gap = 0, extent = 0;
  vec3f lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (int i = 0; i < frames; ++i) {
    const double t = i * a.ticks_per_second / fps;
    p.evaluate(t, s);
    sample(p.rig, t, sampling::slerp_lerp, s.local);
    world_poses(p.rig, s.local, s.world_lerp);
    palette(p.rig, s.world_lerp, s.palette_lerp);
    to_skinning_palette(s.palette_lerp, s.skinning_palette_lerp);
    skin_dqs(p.input, s.skinning_palette_lerp, s.dqs_lerp);
    for (std::size_t j = 0; j < s.world.size(); ++j) {
      if (!s.world[j].similarity) continue;
      const glm::mat4& m = s.mworld[j];
      const vec3f t_matrix{m[3][0], m[3][1], m[3][2]};
      const vec3f t_lerp = dualq::translation_part(s.world_lerp[j].motion);
      extent = std::max(extent, double(dualq::max_abs(t_matrix)));
      chain_gap = std::max(chain_gap, double(dualq::max_abs(t_lerp - t_matrix)));
      sclerp_gap = std::max(sclerp_gap, double(dualq::max_abs(dualq::translation_part(s.world[j].motion) - t_lerp)));
    }
    for (std::size_t v = 0; v < s.dqs.size(); ++v) {
      const double d = dualq::length(s.dqs[v] - s.lbs[v]);
      dqs_lbs = std::max(dqs_lbs, d);
      if (!(p.input.weights[v][1] > 0)) single_gap = std::max(single_gap, double(dualq::length(s.dqs_lerp[v] - s.lbs[v])));
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], s.dqs[v][k]);
        hi[k] = std::max(hi[k], s.dqs[v][k]);
      }
    }
    for (auto& r : regions) {
      const float angle = angle_between(s.palette[std::size_t(r.i)].motion.real, s.palette[std::size_t(r.k)].motion.real);
      if (angle > r.angle) {
        r.angle = angle;
        r.time = t;
      }
    }
  }
  const double size = dualq::length(hi - lo);
  const double scale_of_chain = std::max(1.0, extent);
  std::printf("  DQ chain (slerp+lerp keys) vs GLM mat4 chain: max joint distance %.2e (%.1e of the largest joint offset %.3g)\n",
              chain_gap, chain_gap / scale_of_chain, extent);
  std::printf("  ScLERP vs slerp+lerp between keys: joints up to %.3g apart (%.2f%% of the mesh size %.3g)\n",
              sclerp_gap, 100 * sclerp_gap / size, size);
  std::printf("  DQS vs LBS: largest per-vertex distance %.4g (%.2f%% of the mesh size); one-influence vertices %.1e\n",
              dqs_lbs, 100 * dqs_lbs / size, single_gap);
  // Self-check: the chains are one computation (float rounding of a 13-deep chain: 2e-5 of its size),
  // and a vertex with one influence moves the same under DQS and LBS.
  if (!(chain_gap <= 2e-5 * scale_of_chain) || !(single_gap <= 2e-5 * size)) {
    std::printf("  CHECK FAILED: the DQ and matrix pipelines disagree\n");
    result.ok = false;
  }

  // The most turned blend regions (largest rotation between the two joints' palette entries:
  // bend and twist together), at their worst frame.
  std::printf("  blend regions turned most (rotation between their two joints) and the area of their triangles:\n");
  std::sort(regions.begin(), regions.end(), [](const region& x, const region& y) { return x.angle > y.angle; });
  if (regions.size() > 3) regions.resize(3);
  for (const region& r : regions) {
    p.evaluate(r.time, s);
    const float rest = region_area(s.rest, a, r);
    const float dqs = region_area(s.dqs, a, r) / rest - 1, lbs = region_area(s.lbs, a, r) / rest - 1;
    std::printf("  %5.1f deg between %s and %s (t = %.2f s, %zu triangles): area change DQS %+6.1f%%, LBS %+6.1f%%\n",
                double(r.angle) * 180 / 3.14159265358979, a.skin[std::size_t(r.i)].name.c_str(), a.skin[std::size_t(r.k)].name.c_str(),
                r.time / a.ticks_per_second, r.triangles.size(), 100.0 * dqs, 100.0 * lbs);
  }

  // Time per frame: five passes over the clip, the fastest kept (the machine is shared).
  double best[7] = {1e30, 1e30, 1e30, 1e30, 1e30, 1e30, 1e30};
  std::vector<vec3f> out;
  for (int pass = 0; pass < 5; ++pass) {
    double spent[7] = {};
    for (int i = 0; i < frames; ++i) {
      const double t = i * a.ticks_per_second / fps;
      auto start = clock_type::now();
      sample(p.rig, t, sampling::screw, s.local);
      spent[0] += seconds_since(start);
      start = clock_type::now();
      world_poses(p.rig, s.local, s.world);
      palette(p.rig, s.world, s.palette);
      to_skinning_palette(s.palette, s.skinning_palette);
      spent[1] += seconds_since(start);
      start = clock_type::now();
      skin_dqs(p.input, s.skinning_palette, out);
      spent[2] += seconds_since(start);
      start = clock_type::now();
      sample(p.mrig, t, s.mlocal);
      spent[3] += seconds_since(start);
      start = clock_type::now();
      world_poses(p.mrig, s.mlocal, s.mworld);
      palette(p.mrig, s.mworld, s.mpalette);
      spent[4] += seconds_since(start);
      start = clock_type::now();
      skin_lbs_glm(p.input, s.mpalette, out);
      spent[5] += seconds_since(start);
      start = clock_type::now();
      to_skinning_palette(s.mpalette, s.lbs_palette);
      skin_lbs(p.input, s.lbs_palette, out);
      spent[6] += seconds_since(start);
    }
    for (int k = 0; k < 7; ++k) best[k] = std::min(best[k], spent[k] / frames);
  }
  const double us = 1e6;
  std::printf("  time per frame (us): dual quaternions  sampling (ScLERP) %6.1f  hierarchy+palette %5.1f  DQS (skinning.hpp) %7.1f  total %7.1f\n",
              best[0] * us, best[1] * us, best[2] * us, (best[0] + best[1] + best[2]) * us);
  std::printf("                       GLM matrices      sampling (slerp)  %6.1f  hierarchy+palette %5.1f  LBS (GLM mat4)     %7.1f  total %7.1f\n",
              best[3] * us, best[4] * us, best[5] * us, (best[3] + best[4] + best[5]) * us);
  std::printf("                       (LBS by skinning.hpp on the same matrix palette: %.1f)\n", best[6] * us);

  if (!image_directory.empty() && !regions.empty() && a.mesh.positions.size() > 100) {
    std::vector<double> times;
    for (int c = 0; c < 4; ++c) times.push_back(a.duration * (c + 0.5) / 4);
    times[std::size_t(std::min<std::size_t>(3, std::size_t(regions[0].time / a.duration * 4)))] = regions[0].time;
    const std::string path = image_directory + "/character-" + file_stem(a.file) + ".png";
    if (draw_filmstrip(p, times, regions[0], lo, hi, path)) {
      std::printf("  wrote %s\n", path.c_str());
    } else {
      std::printf("  FAILED to write %s\n", path.c_str());
      result.ok = false;
    }
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  std::string images = ".";
  double fps = 30;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--images" && i + 1 < argc) images = argv[++i];
    else if (arg == "--no-images") images.clear();
    else if (arg == "--fps" && i + 1 < argc && std::atof(argv[i + 1]) > 0) fps = std::atof(argv[++i]);
    else {
      std::printf("usage: character [--images DIR | --no-images] [--fps FRAMES_PER_SECOND]\n");
      return 2;
    }
  }
  bool ok = true;
  for (const auto& f : listed_assets()) ok = run(f, images, fps).ok && ok;
  ok = twist_study(images) && ok;
  std::printf(ok ? "character: all checks passed\n" : "character: CHECKS FAILED\n");
  return ok ? 0 : 1;
}
