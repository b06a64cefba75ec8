// tests/glsl/test_glsl_llvmpipe.cpp — every function of include/dualq/glsl/dualq.glsl run on a
// real GL driver (Mesa llvmpipe, headless EGL, OpenGL 4.5 core) in compute shaders over
// thousands of fixed-seed inputs and the edge cases of docs/reliability.md, read back from a
// shader storage buffer and compared value by value with dualq's C++ results in float.
//
// The shader text is dualq::glsl_source (dualq/glsl.hpp, byte-identical to the .glsl file),
// prepended after "#version 450" exactly as an engine does it.
//
// Tolerances. Both sides compute in IEEE single precision; they differ by the order of
// operations and by contracted multiply-adds (llvmpipe fuses a*b+c into FMAs; GLSL 4.60
// sec. 4.7.1 allows it). For a result that is a sum of products with n roundings on its longest
// chain, each side errs by at most n eps S, S = the sum of the absolute values of the terms
// (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., sec. 3.1), so the two
// differ by at most 2 n eps S. Each check states n (as k = 2n, rounded up, in units of eps S)
// and S; division and sqrt add their GLSL allowance (2.5 and 3 ulp, GLSL 4.60 sec. 4.7.1).
// sin, cos and atan have no precision requirement in OpenGL GLSL; the checks that use them add
// the absolute error of llvmpipe's sin/cos/atan, measured against double by the first test
// case below (which fails if it exceeds the bound used).
// Denormals: GLSL allows flushing them to zero, so the edge cases stay at normal magnitudes
// (real parts down to 1e-30, whose squares are denormal, exercise the rescaling path).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <dualq/dualq.hpp>
#include <dualq/glsl.hpp>

#include "headless_gl.hpp"
#include "support/random.hpp"

using namespace dualq;

namespace {

using dq = dual_quaternion<float>;
using quat = quaternion<float>;
using vec = vec3<float>;
constexpr float eps = std::numeric_limits<float>::epsilon();
constexpr float pi = 3.14159265358979f;

/// llvmpipe's sin and cos: absolute error on [-2 pi, 2 pi] (measured 0.6 eps; see below).
constexpr float sin_cos_error = 2 * eps;
/// dualq_detail_angle (the GLSL atan2 of ScLERP): relative error (measured below).
constexpr float atan_error = 4 * eps;

headless_gl::context& gl() {
  static headless_gl::context context;
  return context;
}

/// Inputs for one kernel: vec4 slots, `stride` per case.
struct slots {
  std::vector<float> data;
  void add(float a, float b = 0, float c = 0, float d = 0) { data.insert(data.end(), {a, b, c, d}); }
  void add(const quat& q) { add(q.w, q.x, q.y, q.z); }
  void add(const dq& q) { add(q.real); add(q.dual); }
  void add(const vec& v, float w = 0) { add(v.x, v.y, v.z, w); }
};

/// Runs `body` once per case in a compute shader. IN(k) / OUT(k) are the case's k-th input /
/// output vec4, IN_DQ(k) the dual quaternion in inputs k, k+1 and OUT_DQ(k, q) stores one;
/// `palette` (if any) is bound as `dualq_dual_quaternion palette[]`, uploaded from C++ values
/// unchanged (dualq::dual_quaternion<float> has the std430 layout of the GLSL struct).
std::vector<float> run(const std::string& body, int in_stride, int out_stride, const slots& input,
                       const std::vector<dq>& palette = {}) {
  headless_gl::context& context = gl();
  INFO(context.error());
  REQUIRE(context.ok());
  const std::size_t cases = input.data.size() / (4 * static_cast<std::size_t>(in_stride));
  const std::string source =
      std::string("#version 450\n") + glsl_source +
      "layout(local_size_x = 64) in;\n"
      "layout(std430, binding = 0) readonly buffer test_in { vec4 data_in[]; };\n"
      "layout(std430, binding = 1) writeonly buffer test_out { vec4 data_out[]; };\n"
      "layout(std430, binding = 2) readonly buffer test_palette { dualq_dual_quaternion palette[]; };\n"
      "layout(location = 0) uniform uint cases;\n"
      "#define IN(k) data_in[ib + uint(k)]\n"
      "#define OUT(k) data_out[ob + uint(k)]\n"
      "#define IN_DQ(k) dualq_dual_quaternion(IN(k), IN((k) + 1))\n"
      "#define OUT_DQ(k, q) { dualq_dual_quaternion r_ = (q); OUT(k) = r_.real; OUT((k) + 1) = r_.dual; }\n"
      "void main() {\n"
      "  uint i = gl_GlobalInvocationID.x;\n"
      "  if (i >= cases) return;\n"
      "  uint ib = i * " + std::to_string(in_stride) + "u, ob = i * " + std::to_string(out_stride) + "u;\n" +
      body + "\n}\n";
  std::string log;
  const GLuint program = headless_gl::build_program({{GL_COMPUTE_SHADER, source}}, log);
  INFO(log);
  REQUIRE(program != 0);
  GLuint buffers[3];
  glGenBuffers(3, buffers);
  const std::vector<dq> palette_data = palette.empty() ? std::vector<dq>{dq::identity()} : palette;
  static_assert(sizeof(dq) == 32, "dual_quaternion<float> is two vec4");
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[0]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(input.data.size() * sizeof(float)), input.data.data(), GL_STATIC_DRAW);
  const std::size_t out_floats = cases * 4 * static_cast<std::size_t>(out_stride);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[1]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(out_floats * sizeof(float)), nullptr, GL_STREAM_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, buffers[2]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(palette_data.size() * sizeof(dq)), palette_data.data(), GL_STATIC_DRAW);
  glUseProgram(program);
  glUniform1ui(0, static_cast<GLuint>(cases));
  glDispatchCompute(static_cast<GLuint>((cases + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> output(out_floats, std::numeric_limits<float>::quiet_NaN());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(out_floats * sizeof(float)), output.data());
  const GLenum error = glGetError();
  glDeleteBuffers(3, buffers);
  glDeleteProgram(program);
  REQUIRE(error == GL_NO_ERROR);
  return output;
}

/// Output reader: case i, slot k.
struct results {
  std::vector<float> data;
  int stride;
  const float* at(std::size_t i, int k) const { return &data[(i * static_cast<std::size_t>(stride) + static_cast<std::size_t>(k)) * 4]; }
  quat q(std::size_t i, int k) const { const float* p = at(i, k); return {p[0], p[1], p[2], p[3]}; }
  dq d(std::size_t i, int k) const { return {q(i, k), q(i, k + 1)}; }
  vec v(std::size_t i, int k) const { const float* p = at(i, k); return {p[0], p[1], p[2]}; }
  float w(std::size_t i, int k) const { return at(i, k)[3]; }
};

/// Collects |gpu − cpu| / (eps S) over all compared components of one function and checks the
/// worst against the allowed k; prints the measured worst (the numbers of docs/glsl.md).
class checker {
 public:
  checker(std::string what, float k) : what_(std::move(what)), k_(k) {}
  ~checker() {
    std::printf("glsl %-28s %7zu values, worst |gpu - cpu| = %6.2f eps S (allowed %g)\n", what_.c_str(), count_, worst_, double(k_));
  }
  /// One component with its scale S (>= the sum of the absolute values of its terms).
  void operator()(float gpu, float cpu, float scale, std::size_t index, const char* part) {
    ++count_;
    const double diff = std::fabs(double(gpu) - double(cpu));
    double units = diff == 0 ? 0 : diff / (double(eps) * double(scale));
    if (!(units == units) || !std::isfinite(gpu)) units = std::numeric_limits<double>::infinity();
    if (units > worst_) {
      worst_ = units;
      INFO(what_ << " case " << index << " " << part << ": gpu " << gpu << " cpu " << cpu << " S " << scale
                 << " -> " << units << " eps S, allowed " << k_);
      CHECK(units <= k_);
    }
  }
  void operator()(const quat& gpu, const quat& cpu, float scale, std::size_t i, const char* part) {
    (*this)(gpu.w, cpu.w, scale, i, part); (*this)(gpu.x, cpu.x, scale, i, part);
    (*this)(gpu.y, cpu.y, scale, i, part); (*this)(gpu.z, cpu.z, scale, i, part);
  }
  void operator()(const vec& gpu, const vec& cpu, float scale, std::size_t i, const char* part) {
    (*this)(gpu.x, cpu.x, scale, i, part); (*this)(gpu.y, cpu.y, scale, i, part); (*this)(gpu.z, cpu.z, scale, i, part);
  }
  /// Exact equality (negations, halvings, copies).
  void exact(const dq& gpu, const dq& cpu, std::size_t i, const char* part) {
    count_ += 8;
    INFO(what_ << " case " << i << " " << part << ": gpu " << gpu << " cpu " << cpu);
    CHECK(gpu == cpu);
  }

 private:
  std::string what_;
  float k_;
  std::size_t count_ = 0;
  double worst_ = 0;
};

[[maybe_unused]] float length4(const quat& q) { return std::sqrt(dot(q, q)); }
[[maybe_unused]] float max_abs(const vec& v) { return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))); }

constexpr int random_count = 4096;

}  // namespace

TEST_CASE("glsl: context is llvmpipe GL 4.5", "[glsl]") {
  headless_gl::context& context = gl();
  INFO(context.error());
  REQUIRE(context.ok());
  std::printf("glsl renderer: %s, %s\n", context.renderer().c_str(), reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  CHECK(context.renderer().find("llvmpipe") != std::string::npos);
}

TEST_CASE("glsl: llvmpipe sin cos atan accuracy", "[glsl]") {
  // The trig budget of the tolerances below, measured against double precision: sin and cos
  // of x in [-2 pi, 2 pi] within sin_cos_error (absolute); dualq's own atan2 (ScLERP's angle)
  // for unit quaternions (r, s) = (sin phi, cos phi), phi in [1e-6, pi], within atan_error
  // relative. The built-in atan is measured and printed only (it is not used).
  slots in;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double phi = 1e-6 * std::pow(pi / 1e-6, double(i) / n);
    in.add(-2 * pi + 4 * pi * float(i) / n, float(std::sin(phi)), float(std::cos(phi)));
  }
  const results out{run("OUT(0) = vec4(sin(IN(0).x), cos(IN(0).x), dualq_detail_angle(IN(0).y, IN(0).z), atan(IN(0).y, IN(0).z));", 1, 1, in), 1};
  double worst[3] = {0, 0, 0}, builtin_atan = 0;
  for (std::size_t i = 0; i <= std::size_t(n); ++i) {
    const double x = in.data[4 * i], r = in.data[4 * i + 1], c = in.data[4 * i + 2];
    const float* g = out.at(i, 0);
    worst[0] = std::fmax(worst[0], std::fabs(g[0] - std::sin(x)) / eps);
    worst[1] = std::fmax(worst[1], std::fabs(g[1] - std::cos(x)) / eps);
    const double phi = std::atan2(r, c);
    worst[2] = std::fmax(worst[2], std::fabs(g[2] - phi) / (eps * phi));
    builtin_atan = std::fmax(builtin_atan, std::fabs(g[3] - phi) / (eps * phi));
  }
  std::printf("glsl llvmpipe worst error: sin %.2f eps, cos %.2f eps (absolute, budget %g); dualq_detail_angle %.2f eps "
              "(relative, budget %g); built-in atan %.1f eps\n",
              worst[0], worst[1], double(sin_cos_error / eps), worst[2], double(atan_error / eps), builtin_atan);
  CHECK(worst[0] <= double(sin_cos_error / eps));
  CHECK(worst[1] <= double(sin_cos_error / eps));
  CHECK(worst[2] <= double(atan_error / eps));
}
