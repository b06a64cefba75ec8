// examples/gpu_skinning.cpp — the GLSL companion (include/dualq/glsl/dualq.glsl) skinning a mesh
// on the GPU: dual quaternion skinning (DQS) and linear blend skinning (LBS) side by side,
// rendered offscreen (headless EGL, a framebuffer object; Mesa llvmpipe without a GPU) into a
// PNG, with a numeric self-check: the vertices the vertex shader skins (written to a shader
// storage buffer by the same vertex shader that renders) equal dualq/skinning.hpp's CPU results.
//
// The mesh is the two-bone cylinder of examples/skinning.cpp (radius 0.25, x in [0, 2]), with
// bone 1 turned 180 degrees about the bone axis through the joint x = 1 (Goldman, sec. 1.4.2):
// LBS collapses the joint to a point (the candy wrapper), DQS keeps every cross-section rigid.
// The palettes (one unit dual quaternion per joint for DQS, [R | t] for LBS) go to shader
// storage buffers unchanged: dualq::dual_quaternion<float> has the layout of the GLSL struct.
//
// Usage: gpu_skinning [output.png]   (default gpu_skinning.png in the working directory;
// docs/images/gpu_skinning.png is made with  gpu_skinning docs/images/gpu_skinning.png).
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>
#include <dualq/glsl.hpp>
#include <dualq/skinning.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "headless_gl.hpp"

namespace {

using dq = dualq::dual_quaternion<float>;
using vec = dualq::vec3<float>;
constexpr float pi = 3.14159265358979f;
constexpr float length_x = 2.0f, radius = 0.25f, joint_x = 1.0f;
constexpr int rings = 81, segments = 64;

/// The cylinder: side vertices (rings x segments), then each cap (a centre and a ring with the
/// cap's normal). Per vertex: position, normal, 4 joints, 4 weights, and whether it is a cap.
struct mesh {
  std::vector<float> positions, normals, weights, cap;
  std::vector<std::uint16_t> joints;
  std::vector<std::uint32_t> triangles;
  std::size_t vertex_count() const { return positions.size() / 3; }

  void add(const vec& p, const vec& n, bool is_cap) {
    positions.insert(positions.end(), {p.x, p.y, p.z});
    normals.insert(normals.end(), {n.x, n.y, n.z});
    // bone 1's weight: a smooth step from 0 at x = 0.6 to 1 at x = 1.4 (examples/skinning.cpp)
    const float s = std::clamp((p.x - 0.6f) / 0.8f, 0.0f, 1.0f), w1 = s * s * (3 - 2 * s);
    joints.insert(joints.end(), {0, 1, 0, 0});
    weights.insert(weights.end(), {1 - w1, w1, 0, 0});
    cap.push_back(is_cap ? 1.0f : 0.0f);
  }
};

mesh cylinder() {
  mesh m;
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const float x = length_x * float(i) / (rings - 1), phi = 2 * pi * float(k) / segments;
      m.add({x, radius * std::cos(phi), radius * std::sin(phi)}, {0, std::cos(phi), std::sin(phi)}, false);
    }
  const auto side = [](int i, int k) { return std::uint32_t(i * segments + (k % segments)); };
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < segments; ++k)
      m.triangles.insert(m.triangles.end(), {side(i, k), side(i, k + 1), side(i + 1, k + 1),
                                             side(i, k), side(i + 1, k + 1), side(i + 1, k)});
  for (const int end : {0, 1}) {
    const float x = end * length_x;
    const vec n{end == 0 ? -1.0f : 1.0f, 0, 0};
    const std::uint32_t centre = std::uint32_t(m.vertex_count());
    m.add({x, 0, 0}, n, true);
    for (int k = 0; k < segments; ++k) {
      const float phi = 2 * pi * float(k) / segments;
      m.add({x, radius * std::cos(phi), radius * std::sin(phi)}, n, true);
    }
    for (int k = 0; k < segments; ++k) {
      const std::uint32_t a = centre + 1 + std::uint32_t(k), b = centre + 1 + std::uint32_t((k + 1) % segments);
      if (end == 0) m.triangles.insert(m.triangles.end(), {centre, b, a});
      else m.triangles.insert(m.triangles.end(), {centre, a, b});
    }
  }
  return m;
}

/// Signed volume of the closed triangle mesh, (1/6) sum a . (b x c) (divergence theorem).
double volume(const std::vector<float>& p, const std::vector<std::uint32_t>& triangles) {
  double six_v = 0;
  const auto at = [&](std::uint32_t i) { return dualq::vec3<double>{p[3 * i], p[3 * i + 1], p[3 * i + 2]}; };
  for (std::size_t t = 0; t < triangles.size(); t += 3)
    six_v += dot(at(triangles[t]), cross(at(triangles[t + 1]), at(triangles[t + 2])));
  return six_v / 6;
}

// ---- shaders ---------------------------------------------------------------------------------

// The vertex shader: dualq.glsl is prepended after #version (the engine route). use_lbs selects
// the matrix blend of skinning.hpp, M = sum (w_i / sum w) M_i, written here for comparison.
const char* const vertex_shader = R"(
layout(location = 0) in vec3 rest_position;
layout(location = 1) in vec3 rest_normal;
layout(location = 2) in ivec4 joints;
layout(location = 3) in vec4 weights;
layout(location = 4) in float cap;
layout(std430, binding = 0) readonly buffer dq_palette { dualq_dual_quaternion palette[]; };
layout(std430, binding = 1) readonly buffer lbs_palette { vec4 lbs_rows[]; };  // [A | t], 3 rows per joint
layout(std430, binding = 2) writeonly buffer captured { vec4 captured_vertices[]; };  // position, normal
layout(location = 0) uniform mat4 view_projection;
layout(location = 1) uniform int use_lbs;
layout(location = 3) uniform int capture;
out vec3 skinned_position;
out vec3 skinned_normal;
out vec3 rest;
out float is_cap;
void main() {
  if (use_lbs == 0) {
    dualq_dual_quaternion q[DUALQ_MAX_INFLUENCES];
    float w[DUALQ_MAX_INFLUENCES];
    for (int i = 0; i < 4; ++i) {
      q[i] = palette[joints[i]];
      w[i] = weights[i];
    }
    dualq_dual_quaternion c = dualq_skinning_blend(q, w, 4);
    skinned_position = dualq_skin_point(c, rest_position);
    skinned_normal = dualq_rotate(c.real, rest_normal);
  } else {
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) sum += weights[i] != 0.0 ? weights[i] : 0.0;
    float inverse_sum = 1.0 / sum;
    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
      if (!(weights[i] != 0.0)) continue;
      float w = weights[i] * inverse_sum;
      r0 += w * lbs_rows[3 * joints[i]];
      r1 += w * lbs_rows[3 * joints[i] + 1];
      r2 += w * lbs_rows[3 * joints[i] + 2];
    }
    vec4 p = vec4(rest_position, 1.0);
    skinned_position = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
    skinned_normal = vec3(dot(r0.xyz, rest_normal), dot(r1.xyz, rest_normal), dot(r2.xyz, rest_normal));
  }
  if (capture != 0) {
    captured_vertices[2 * gl_VertexID] = vec4(skinned_position, 0.0);
    captured_vertices[2 * gl_VertexID + 1] = vec4(skinned_normal, 0.0);
  }
  rest = rest_position;
  is_cap = cap;
  gl_Position = view_projection * vec4(skinned_position, 1.0);
}
)";

// Two-tone stripes around the cylinder (a twist shows as a spiral), two lights and a highlight.
const char* const fragment_shader = R"(
in vec3 skinned_position;
in vec3 skinned_normal;
in vec3 rest;
in float is_cap;
layout(location = 2) uniform vec3 eye;
layout(location = 0) out vec4 colour;
void main() {
  vec3 n = normalize(skinned_normal);
  vec3 v = normalize(eye - skinned_position);
  if (dot(n, v) < 0.0) n = -n;  // the inside seen through a collapsed joint
  float around = atan(rest.z, rest.y) / 6.2831853 + 0.5;
  float band = floor(fract(around * 8.0) * 2.0);
  vec3 base = is_cap > 0.5 ? vec3(0.62) : mix(vec3(0.20, 0.45, 0.72), vec3(0.93, 0.58, 0.22), band);
  vec3 key = normalize(vec3(-0.35, 0.85, 0.55)), fill = normalize(vec3(0.7, -0.3, 0.6));
  float diffuse = max(dot(n, key), 0.0), back = max(dot(n, fill), 0.0);
  float highlight = pow(max(dot(n, normalize(key + v)), 0.0), 40.0);
  colour = vec4(base * (0.25 + 0.70 * diffuse + 0.25 * back) + vec3(0.30 * highlight), 1.0);
}
)";

// Labels: stb_easy_font's quads in pixel coordinates (y down).
const char* const text_vertex_shader = R"(
layout(location = 0) in vec2 pixel;
layout(location = 0) uniform vec2 size;
void main() { gl_Position = vec4(2.0 * pixel.x / size.x - 1.0, 1.0 - 2.0 * pixel.y / size.y, 0.0, 1.0); }
)";
const char* const text_fragment_shader = R"(
layout(location = 0) out vec4 colour;
layout(location = 1) uniform vec3 ink;
void main() { colour = vec4(ink, 1.0); }
)";

std::string with_header(const char* body) { return std::string("#version 450 core\n") + dualq::glsl_source + body; }

struct gpu_mesh {
  GLuint vao = 0, buffers[6] = {};
};

gpu_mesh upload(const mesh& m) {
  gpu_mesh g;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(6, g.buffers);
  const auto attribute = [&](int index, const std::vector<float>& data, int components) {
    glBindBuffer(GL_ARRAY_BUFFER, g.buffers[index]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(GLuint(index), components, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(GLuint(index));
  };
  attribute(0, m.positions, 3);
  attribute(1, m.normals, 3);
  glBindBuffer(GL_ARRAY_BUFFER, g.buffers[2]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.joints.size() * sizeof(std::uint16_t)), m.joints.data(), GL_STATIC_DRAW);
  glVertexAttribIPointer(2, 4, GL_UNSIGNED_SHORT, 0, nullptr);
  glEnableVertexAttribArray(2);
  attribute(3, m.weights, 4);
  attribute(4, m.cap, 1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.buffers[5]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.triangles.size() * sizeof(std::uint32_t)), m.triangles.data(), GL_STATIC_DRAW);
  return g;
}

/// The GPU-skinned positions and normals of every vertex: the rendering vertex shader run
/// over the vertices as points with rasterization off, writing them to a storage buffer.
void capture(GLuint program, bool lbs, std::size_t vertices, std::vector<float>& positions, std::vector<float>& normals) {
  GLuint buffer;
  glGenBuffers(1, &buffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, buffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(vertices * 8 * sizeof(float)), nullptr, GL_STREAM_READ);
  glUseProgram(program);
  glUniform1i(1, lbs ? 1 : 0);
  glUniform1i(3, 1);
  glEnable(GL_RASTERIZER_DISCARD);
  glDrawArrays(GL_POINTS, 0, GLsizei(vertices));
  glDisable(GL_RASTERIZER_DISCARD);
  glUniform1i(3, 0);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> data(vertices * 8);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(data.size() * sizeof(float)), data.data());
  glDeleteBuffers(1, &buffer);
  positions.assign(vertices * 3, 0);
  normals.assign(vertices * 3, 0);
  for (std::size_t v = 0; v < vertices; ++v)
    for (std::size_t k = 0; k < 3; ++k) {
      positions[3 * v + k] = data[8 * v + k];
      normals[3 * v + k] = data[8 * v + 4 + k];
    }
}

/// skinning.hpp on the CPU (the reference the GPU vertices are checked against).
template <class Palette>
bool skin_on_cpu(const mesh& m, const std::vector<Palette>& palette, std::vector<float>& positions,
                 std::vector<float>& normals) {
  const std::size_t n = m.vertex_count();
  positions.assign(3 * n, 0);
  normals.assign(3 * n, 0);
  dualq::skinning_job<Palette> job;
  job.vertex_count = n;
  job.influence_count = 4;
  job.palette = palette.data();
  job.palette_size = palette.size();
  job.joint_indices = dualq::strided_span<const std::uint16_t>::packed(m.joints.data(), n, 4);
  job.joint_weights = dualq::strided_span<const float>::packed(m.weights.data(), n, 4);
  job.in_positions = dualq::strided_span<const float>::packed(m.positions.data(), n, 3);
  job.in_normals = dualq::strided_span<const float>::packed(m.normals.data(), n, 3);
  job.out_positions = dualq::strided_span<float>::packed(positions.data(), n, 3);
  job.out_normals = dualq::strided_span<float>::packed(normals.data(), n, 3);
  return static_cast<bool>(dualq::try_skin(job));
}

/// max |a_i - b_i|.
float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  float worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

void draw_text(GLuint program, float x, float y, float scale, const std::string& text, glm::vec2 size, glm::vec3 ink) {
  static char quads[60000];
  std::string copy = text;
  const int count = stb_easy_font_print(0, 0, &copy[0], nullptr, quads, sizeof quads);
  std::vector<float> triangles;
  for (int q = 0; q < count; ++q) {
    const float* v = reinterpret_cast<const float*>(quads + q * 64);  // 4 vertices of 16 bytes
    for (const int corner : {0, 1, 2, 0, 2, 3})
      triangles.insert(triangles.end(), {x + scale * v[corner * 4], y + scale * v[corner * 4 + 1]});
  }
  GLuint vao, buffer;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(float)), triangles.data(), GL_STREAM_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glUseProgram(program);
  glUniform2f(0, size.x, size.y);
  glUniform3f(1, ink.x, ink.y, ink.z);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(triangles.size() / 2));
  glDeleteBuffers(1, &buffer);
  glDeleteVertexArrays(1, &vao);
}
float text_width(const std::string& text, float scale) {
  std::string copy = text;
  return scale * float(stb_easy_font_width(&copy[0]));
}

}  // namespace

int main(int argc, char** argv) {
  const char* output = argc > 1 ? argv[1] : "gpu_skinning.png";
  headless_gl::context context;
  if (!context.ok()) {
    std::fprintf(stderr, "gpu_skinning: no OpenGL 4.5 context: %s\n", context.error().c_str());
    return 1;
  }
  std::printf("OpenGL: %s, %s\n", context.renderer().c_str(), reinterpret_cast<const char*>(glGetString(GL_VERSION)));

  // ---- the pose: bone 0 at rest, bone 1 turned 180 degrees about the bone axis at the joint --
  const mesh m = cylinder();
  const dq world[2] = {dq::identity(), dq::rotation(pi, dualq::line<float>::from_point_direction({joint_x, 0, 0}, {1, 0, 0}))};
  const dq inverse_bind[2] = {dq::identity(), dq::identity()};
  std::vector<dq> palette(2);
  dualq::build_palette(world, inverse_bind, 2, palette.data());
  std::vector<dualq::skinning_matrix<float>> lbs_palette;
  for (const dq& q : palette) lbs_palette.push_back(dualq::skinning_matrix<float>::from(q));

  // ---- programs and buffers ------------------------------------------------------------------
  std::string log;
  const GLuint shade = headless_gl::build_program(
      {{GL_VERTEX_SHADER, with_header(vertex_shader)}, {GL_FRAGMENT_SHADER, with_header(fragment_shader)}}, log);
  const GLuint text = headless_gl::build_program(
      {{GL_VERTEX_SHADER, std::string("#version 450 core\n") + text_vertex_shader},
       {GL_FRAGMENT_SHADER, std::string("#version 450 core\n") + text_fragment_shader}},
      log);
  if (shade == 0 || text == 0) {
    std::fprintf(stderr, "gpu_skinning: shader build failed:\n%s\n", log.c_str());
    return 1;
  }
  const gpu_mesh g = upload(m);
  GLuint palettes[2];
  glGenBuffers(2, palettes);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, palettes[0]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(palette.size() * sizeof(dq)), palette.data(), GL_STATIC_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, palettes[1]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(lbs_palette.size() * sizeof(lbs_palette[0])), lbs_palette.data(), GL_STATIC_DRAW);

  // ---- the render target (a surfaceless context has no default framebuffer: every draw,
  // even with rasterization off, needs one): 4x multisampled, resolved into fbo[1] ----------
  const int width = 1280, height = 500;
  GLuint fbo[2], colour[2], depth;
  glGenFramebuffers(2, fbo);
  glGenRenderbuffers(2, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, colour[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  // ---- numeric self-check: GPU vertices against skinning.hpp ---------------------------------
  std::vector<float> gpu_dqs_p, gpu_dqs_n, gpu_lbs_p, gpu_lbs_n, cpu_dqs_p, cpu_dqs_n, cpu_lbs_p, cpu_lbs_n;
  glBindVertexArray(g.vao);
  capture(shade, false, m.vertex_count(), gpu_dqs_p, gpu_dqs_n);
  capture(shade, true, m.vertex_count(), gpu_lbs_p, gpu_lbs_n);
  const bool cpu_ok = skin_on_cpu(m, palette, cpu_dqs_p, cpu_dqs_n) && skin_on_cpu(m, lbs_palette, cpu_lbs_p, cpu_lbs_n);
  // Positions have size <= 2.1 and normals 1; both sides round a blend of two entries and a
  // rotation in float (~20 roundings each on terms of size <= 4 |p| + 2): 1e-5 is 40 eps times
  // that scale. tests/glsl/test_glsl_llvmpipe.cpp states the per-vertex bound.
  const float dqs_p = max_difference(gpu_dqs_p, cpu_dqs_p), dqs_n = max_difference(gpu_dqs_n, cpu_dqs_n);
  const float lbs_p = max_difference(gpu_lbs_p, cpu_lbs_p), lbs_n = max_difference(gpu_lbs_n, cpu_lbs_n);
  std::printf("%zu vertices skinned by the vertex shader (read back from a storage buffer) vs dualq/skinning.hpp:\n", m.vertex_count());
  std::printf("  DQS: max |gpu - cpu| position %.2e, normal %.2e\n", double(dqs_p), double(dqs_n));
  std::printf("  LBS: max |gpu - cpu| position %.2e, normal %.2e\n", double(lbs_p), double(lbs_n));
  const double rest_volume = volume(m.positions, m.triangles);
  const double dqs_loss = 1 - volume(gpu_dqs_p, m.triangles) / rest_volume;
  const double lbs_loss = 1 - volume(gpu_lbs_p, m.triangles) / rest_volume;
  std::printf("volume lost by the GPU-skinned mesh, twist 180 degrees: LBS %.2f%%, DQS %.2f%%\n", 100 * lbs_loss, 100 * dqs_loss);

  // ---- render: DQS left, LBS right -----------------------------------------------------------
  glClearColor(0.97f, 0.97f, 0.96f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_MULTISAMPLE);

  const glm::vec3 eye(1.0f + 0.7f, 1.05f, 2.1f), centre(1.0f, 0.0f, 0.0f);
  const float panel_width = width / 2.0f, top_margin = 70, bottom_margin = 50;
  const glm::mat4 projection = glm::perspective(glm::radians(40.0f), panel_width / (height - top_margin - bottom_margin), 0.1f, 20.0f);
  const glm::mat4 view_projection = projection * glm::lookAt(eye, centre, glm::vec3(0, 1, 0));
  glUseProgram(shade);
  glUniformMatrix4fv(0, 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3f(2, eye.x, eye.y, eye.z);
  glBindVertexArray(g.vao);
  for (const int panel : {0, 1}) {
    glViewport(GLint(panel * panel_width), GLint(bottom_margin), GLsizei(panel_width), GLsizei(height - top_margin - bottom_margin));
    glUniform1i(1, panel);
    glDrawElements(GL_TRIANGLES, GLsizei(m.triangles.size()), GL_UNSIGNED_INT, nullptr);
  }
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  const glm::vec2 size(width, height);
  const glm::vec3 ink(0.12f, 0.12f, 0.14f), grey(0.38f, 0.38f, 0.40f);
  char line[200];
  const std::string titles[2] = {"DQS: dual quaternion skinning (dualq.glsl)", "LBS: linear blend skinning (matrices)"};
  const double losses[2] = {dqs_loss, lbs_loss};
  for (const int panel : {0, 1}) {
    const float middle = panel_width * (float(panel) + 0.5f);
    draw_text(text, middle - text_width(titles[panel], 2.6f) / 2, 18, 2.6f, titles[panel], size, ink);
    std::snprintf(line, sizeof line, "bone 1 twisted 180 degrees: volume lost %.2f%%", 100 * losses[panel]);
    draw_text(text, middle - text_width(line, 2.0f) / 2, 48, 2.0f, line, size, grey);
  }
  const float worst = std::max(std::max(dqs_p, dqs_n), std::max(lbs_p, lbs_n));
  char agreement[64];
  if (worst == 0) std::snprintf(agreement, sizeof agreement, "bit for bit");
  else std::snprintf(agreement, sizeof agreement, "to %.1e", double(worst));
  std::snprintf(line, sizeof line, "two-bone cylinder, %zu vertices, skinned in the vertex shader on %s: equal to skinning.hpp %s",
                m.vertex_count(), context.renderer().substr(0, context.renderer().find(' ')).c_str(), agreement);
  draw_text(text, width / 2.0f - text_width(line, 1.8f) / 2, float(height) - 34, 1.8f, line, size, grey);

  glBindRenderbuffer(GL_RENDERBUFFER, colour[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour[1]);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
  std::vector<unsigned char> pixels(std::size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  const bool gl_ok = complete && glGetError() == GL_NO_ERROR;
  stbi_flip_vertically_on_write(1);  // GL rows run bottom-up, PNG rows top-down
  const bool saved = stbi_write_png(output, width, height, 4, pixels.data(), width * 4) != 0;
  std::printf("wrote %s%s\n", output, saved ? "" : " FAILED");

  // ---- self-check ----------------------------------------------------------------------------
  const bool ok = gl_ok && saved && cpu_ok && dqs_p <= 1e-5f && dqs_n <= 1e-5f && lbs_p <= 1e-5f && lbs_n <= 1e-5f &&
                  lbs_loss > 0.15 && std::fabs(dqs_loss) < 0.02;
  std::printf("self-check (GPU vertices = skinning.hpp within 1e-5; LBS loses > 15%% of the volume, DQS < 2%%): %s\n",
              ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
