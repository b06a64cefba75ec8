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
// sin and cos have no precision requirement in OpenGL GLSL; the checks that use them add the
// absolute error of llvmpipe's sin/cos, measured against double by the "accuracy" test case
// (which fails if it exceeds the budget used). ScLERP's angle uses dualq's own atan2
// (dualq_detail_angle), measured there too; llvmpipe's built-in atan (175 eps relative at small
// angles) is printed for comparison only.
// Denormals: GLSL allows flushing them to zero, so the edge cases stay at normal magnitudes
// (real parts down to 1e-30, whose squares are denormal, exercise the rescaling path).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <dualq/dualq.hpp>
#include <dualq/glsl.hpp>
#include <dualq/skinning.hpp>

#include "headless_gl.hpp"
#include "support/random.hpp"

// Under AddressSanitizer (the sanitize preset), leak checking is off for this binary: on some
// machines Mesa 22.3's llvmpipe leaks a small allocation while creating the context (seen on
// AMD Zen 3: "Direct leak of 128 byte(s)" from realloc, even for the context test alone), from
// inside the DRI driver that eglTerminate has unloaded before LeakSanitizer reports, so no
// suppression can name it. Address and undefined-behaviour checks stay on. This default serves
// runs without ASAN_OPTIONS (scripts/run-tests runs the binary whole); the CTest tests set
// ASAN_OPTIONS=detect_leaks=0 themselves (tests/glsl/CMakeLists.txt), since the sanitize preset's
// ASAN_OPTIONS would override it.
extern "C" __attribute__((used, visibility("default"))) const char* __asan_default_options() {
  return "detect_leaks=0";
}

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

/// The context, on llvmpipe also where a GPU driver exists (the trig budget is measured on
/// llvmpipe; Mesa's loader picks its software rasterizer when LIBGL_ALWAYS_SOFTWARE is set).
headless_gl::context& gl() {
  static headless_gl::context context = [] {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    return headless_gl::context{};
  }();
  return context;
}

/// Inputs for one kernel: vec4 slots, `stride` per case.
struct slots {
  std::vector<float> data;
  void add(float a, float b = 0, float c = 0, float d = 0) { data.insert(data.end(), {a, b, c, d}); }
  void add(const quat& q) { add(q.w, q.x, q.y, q.z); }
  void add(const dq& q) {
    add(q.real);
    add(q.dual);
  }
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
      "  uint ib = i * " +
      std::to_string(in_stride) + "u, ob = i * " + std::to_string(out_stride) + "u;\n" +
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
  quat q(std::size_t i, int k) const {
    const float* p = at(i, k);
    return {p[0], p[1], p[2], p[3]};
  }
  dq d(std::size_t i, int k) const { return {q(i, k), q(i, k + 1)}; }
  vec v(std::size_t i, int k) const {
    const float* p = at(i, k);
    return {p[0], p[1], p[2]};
  }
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
    (*this)(gpu.w, cpu.w, scale, i, part);
    (*this)(gpu.x, cpu.x, scale, i, part);
    (*this)(gpu.y, cpu.y, scale, i, part);
    (*this)(gpu.z, cpu.z, scale, i, part);
  }
  void operator()(const vec& gpu, const vec& cpu, float scale, std::size_t i, const char* part) {
    (*this)(gpu.x, cpu.x, scale, i, part);
    (*this)(gpu.y, cpu.y, scale, i, part);
    (*this)(gpu.z, cpu.z, scale, i, part);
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

/// |q| in double (the scales of tiny and huge inputs must not under- or overflow).
float norm4(const quat& q) {
  return float(std::sqrt(double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z));
}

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
  std::printf(
      "glsl llvmpipe worst error: sin %.2f eps, cos %.2f eps (absolute, budget %g); dualq_detail_angle %.2f eps "
      "(relative, budget %g); built-in atan %.1f eps\n",
      worst[0], worst[1], double(sin_cos_error / eps), worst[2], double(atan_error / eps), builtin_atan);
  CHECK(worst[0] <= double(sin_cos_error / eps));
  CHECK(worst[1] <= double(sin_cos_error / eps));
  CHECK(worst[2] <= double(atan_error / eps));
}

TEST_CASE("glsl: product and conjugates", "[glsl]") {
  test::random_source<float> random(1301);
  std::vector<std::pair<dq, dq>> cases;
  for (int i = 0; i < random_count / 2; ++i) {
    const dq a = random.any_dual_quaternion(), b = random.any_dual_quaternion();
    cases.push_back({a, b});
  }
  for (int i = 0; i < random_count / 2; ++i) {
    const dq a = random.rigid_motion(100), b = random.rigid_motion(100);
    cases.push_back({a, b});
  }
  const dq a = random.rigid_motion();
  for (const float s : {0.0f, 1e-15f, 1e15f}) cases.push_back({s * a, a});  // zero, tiny, huge
  cases.push_back({dq::identity(), a});
  cases.push_back({a, dq::translation({1e3f, -2e3f, 5e2f})});
  slots in;
  for (const auto& c : cases) {
    in.add(c.first);
    in.add(c.second);
  }
  const results out{run("dualq_dual_quaternion a = IN_DQ(0), b = IN_DQ(2);\n"
                        "OUT_DQ(0, dualq_mul(a, b)); OUT_DQ(2, dualq_quaternion_conjugate(a));\n"
                        "OUT_DQ(4, dualq_dual_conjugate(a)); OUT_DQ(6, dualq_combined_conjugate(a));",
                        4, 8, in),
                    8};
  // Each component of p0 q0 is a signed dot product of p0 with a permutation of q0: at most 4
  // products and 3 sums, with sum of |terms| <= |p0||q0| (Cauchy-Schwarz); p0 q1 + p1 q0 has 8
  // terms with S = |p0||q1| + |p1||q0|. n = 8 roundings per side: k = 16.
  checker product("product", 16);
  checker conjugates("conjugates (exact)", 0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const dq& p = cases[i].first;
    const dq& q = cases[i].second;
    const dq cpu = p * q, gpu = out.d(i, 0);
    product(gpu.real, cpu.real, norm4(p.real) * norm4(q.real), i, "real");
    product(gpu.dual, cpu.dual, norm4(p.real) * norm4(q.dual) + norm4(p.dual) * norm4(q.real), i, "dual");
    conjugates.exact(out.d(i, 2), quaternion_conjugate(p), i, "quaternion_conjugate");
    conjugates.exact(out.d(i, 4), dual_conjugate(p), i, "dual_conjugate");
    conjugates.exact(out.d(i, 6), combined_conjugate(p), i, "combined_conjugate");
  }
}

TEST_CASE("glsl: constructors", "[glsl]") {
  test::random_source<float> random(1302);
  struct input {
    float angle, distance;
    vec axis;
    line<float> l;
    vec t;
    quat r;
  };
  std::vector<input> cases;
  for (int i = 0; i < random_count; ++i) {
    input c{};
    c.angle = random.uniform(-2 * pi, 2 * pi);
    c.distance = random.uniform(-10, 10);
    c.axis = random.unit_vector() * random.uniform(0.1f, 3);
    c.l = random.any_line(5);
    c.l.direction = c.l.direction * random.uniform(0.1f, 3);
    c.l.moment = c.l.moment * length(c.l.direction);
    c.t = random.vector(100);
    c.r = random.unit_quaternion();
    cases.push_back(c);
  }
  // docs/reliability.md: angles 0, 1e-8, pi - 1e-8, pi, 2 pi.
  for (const float angle : {0.0f, 1e-8f, pi - 1e-8f, pi, 2 * pi, -pi}) {
    input c = cases[cases.size() - 1];
    c.angle = angle;
    cases.push_back(c);
  }
  slots in;
  for (const input& c : cases) {
    in.add(c.angle, c.distance);
    in.add(c.axis);
    in.add(c.l.direction);
    in.add(c.l.moment);
    in.add(c.t);
    in.add(c.r);
  }
  const results out{run("float angle = IN(0).x, distance = IN(0).y;\n"
                        "dualq_line l = dualq_line(IN(2).xyz, IN(3).xyz);\n"
                        "OUT_DQ(0, dualq_translation(IN(4).xyz));\n"
                        "OUT_DQ(2, dualq_rotation(angle, IN(1).xyz));\n"
                        "OUT_DQ(4, dualq_rotation(angle, l));\n"
                        "OUT_DQ(6, dualq_screw(angle, distance, l));\n"
                        "OUT_DQ(8, dualq_from_rotation_translation(IN(5), IN(4).xyz));",
                        6, 10, in),
                    10};
  // Rotations and screws: cos(theta/2), sin(theta/2) (llvmpipe within sin_cos_error = 2 eps,
  // std::sin/cos in float within 1 eps), one division (2.5 ulp) and a product or two per
  // component: about 6 eps per side, k = 12; S = 1 for the real part and |m|/|v| + |d|/2 + 1
  // for the dual part. from_rotation_translation: a product (k = 16 as above), S = |t|/2.
  checker exact("translation (exact)", 0), rotation("rotation / screw", 12), rigid("from_rotation_translation", 16);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const input& c = cases[i];
    exact.exact(out.d(i, 0), dq::translation(c.t), i, "translation");
    rotation(out.d(i, 2).real, dq::rotation(c.angle, c.axis).real, 1, i, "rotation(axis)");
    CHECK(out.d(i, 2).dual == quat::zero());
    const float dual_scale = length(c.l.moment) / length(c.l.direction) + std::fabs(c.distance) / 2 + 1;
    const dq about_line = dq::rotation(c.angle, c.l), screw = dq::screw(c.angle, c.distance, c.l);
    rotation(out.d(i, 4).real, about_line.real, 1, i, "rotation(line) real");
    rotation(out.d(i, 4).dual, about_line.dual, dual_scale, i, "rotation(line) dual");
    rotation(out.d(i, 6).real, screw.real, 1, i, "screw real");
    rotation(out.d(i, 6).dual, screw.dual, dual_scale, i, "screw dual");
    const dq moved = dq::from_rotation_translation(c.r, c.t);
    CHECK(out.d(i, 8).real == moved.real);
    rigid(out.d(i, 8).dual, moved.dual, length(c.t) / 2, i, "dual");
  }
  // A zero axis gives the identity (C++ asserts first).
  const results zero{run("OUT_DQ(0, dualq_rotation(1.0, vec3(0.0))); OUT_DQ(2, dualq_screw(1.0, 2.0, dualq_line(vec3(0.0), vec3(1.0))));",
                         1, 4, [] { slots s; s.add(0); return s; }()),
                     4};
  CHECK(zero.d(0, 0) == dq::identity());
  CHECK(zero.d(0, 2) == dq::identity());
}

TEST_CASE("glsl: normalize", "[glsl]") {
  test::random_source<float> random(1303);
  std::vector<dq> cases;
  for (int i = 0; i < random_count; ++i) {
    const float real_scale = std::pow(10.0f, random.uniform(-15, 15));
    const float dual_scale = real_scale * std::pow(10.0f, random.uniform(-3, 3));
    cases.push_back({real_scale * random.any_quaternion(), dual_scale * random.any_quaternion()});
  }
  for (int i = 0; i < 256; ++i) cases.push_back(random.rigid_motion(100));  // nearly unit already
  // docs/reliability.md: real parts of norm 1e-30 and 1e30 (|q0|^2 not a normal float: the
  // rescaling path), 1e-36; q0 = 0 (empty).
  for (const float s : {1e-30f, 1e30f, 1e-36f, 1e-19f, 1e19f}) cases.push_back({s * random.any_quaternion(), s * random.any_quaternion()});
  cases.push_back({quat::zero(), random.any_quaternion()});
  cases.push_back(dq::zero());
  cases.push_back({1e-20f * random.any_quaternion(), 1e30f * random.any_quaternion()});  // n1 overflows: empty
  slots in;
  for (const dq& q : cases) in.add(q);
  const results out{run("dualq_dual_quaternion n;\n"
                        "bool ok = dualq_try_normalize(IN_DQ(0), n);\n"
                        "OUT_DQ(0, n); OUT(2) = vec4(ok ? 1.0 : 0.0);\n"
                        "OUT_DQ(3, dualq_normalize(IN_DQ(0)));",
                        2, 5, in),
                    5};
  // n0 = q0/|q0|: |q0|^2 (4 products, 3 sums), sqrt (3 ulp), 1/x (2.5 ulp), a product: ~10 eps
  // per side, k = 24 with S = 1. n1 = (q1 - (q0.q1/|q0|^2) q0)/|q0|: sum of |terms| <= 2|q1|,
  // ~12 roundings per side: k = 24 with S = 2|q1|/|q0|.
  checker normalized("normalize", 24);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto cpu = try_normalize(cases[i]);
    INFO("case " << i << " " << cases[i]);
    REQUIRE((out.w(i, 2) == 1.0f) == cpu.has_value());
    if (!cpu) {
      CHECK(out.d(i, 0) == dq::identity());
      CHECK(out.d(i, 3) == dq::identity());
      continue;
    }
    const float dual_scale = 2 * norm4(cases[i].dual) / norm4(cases[i].real);
    normalized(out.d(i, 0).real, cpu->real, 1, i, "real");
    normalized(out.d(i, 0).dual, cpu->dual, dual_scale, i, "dual");
    CHECK(out.d(i, 3) == out.d(i, 0));
  }
}

TEST_CASE("glsl: transform points vectors planes lines", "[glsl]") {
  test::random_source<float> random(1304);
  struct input {
    dq q;
    point<float> p;
    vec v;
    plane<float> pl;
    line<float> l;
    bool unit;
  };
  std::vector<input> cases;
  for (int i = 0; i < random_count; ++i) {
    input c{};
    c.unit = i % 2 == 0;
    c.q = random.rigid_motion(100);
    if (!c.unit) c.q = random.uniform(0.5f, 2) * c.q + random.any_dual_quaternion(0.1f);  // any q (Goldman §1.5.2)
    c.p = point<float>::with_mass(random.vector(100), i % 7 == 0 ? 0.0f : random.uniform(0.5f, 2));
    c.v = random.vector(10);
    c.pl = random.any_plane(100);
    c.pl.normal = c.pl.normal * random.uniform(0.1f, 3);
    c.l = random.any_line(100);
    cases.push_back(c);
  }
  // Edge cases: the identity, a large translation, half turns (q0.w = 0), the plane at infinity.
  input edge = cases[0];
  for (const dq& q : {dq::identity(), dq::translation({1e3f, -1e3f, 2e3f}), dq::rotation(pi, vec{1, 0, 0}),
                      dq::from_rotation_translation(quat{0, 0, 0.6f, 0.8f}, {1, 2, 3})}) {
    edge.q = q;
    edge.pl = plane<float>::at_infinity();
    cases.push_back(edge);
  }
  slots in;
  for (const input& c : cases) {
    in.add(c.q);
    in.add(c.p.weighted_position, c.p.mass);
    in.add(c.v);
    in.add(c.pl.normal, c.pl.offset);
    in.add(c.l.direction);
    in.add(c.l.moment);
  }
  const results out{run("dualq_dual_quaternion q = IN_DQ(0);\n"
                        "dualq_point p = dualq_transform(q, dualq_point(IN(2).xyz, IN(2).w));\n"
                        "dualq_plane pl = dualq_transform(q, dualq_plane(IN(4).xyz, IN(4).w));\n"
                        "dualq_line l = dualq_transform(q, dualq_line(IN(5).xyz, IN(6).xyz));\n"
                        "OUT(0) = vec4(p.weighted_position, p.mass); OUT(1) = vec4(dualq_transform(q, IN(3).xyz), 0.0);\n"
                        "OUT(2) = vec4(pl.normal, pl.offset); OUT(3) = vec4(l.direction, 0.0); OUT(4) = vec4(l.moment, 0.0);",
                        7, 5, in),
                    5};
  // q v q* = |q0|^2 v + 2 w x (w x v + s v): sum of |terms| <= 4 |q0|^2 |v| (|w|, |s| <= |q0|),
  // about 10 roundings; + m t with t = 2 vec(q1 q0*) (|t| <= 2 |q0||q1|): n <= 16 per side,
  // k = 32. The mass |q0|^2 m: 5 roundings, k = 10.
  checker points("transform point / vector", 32), mass("transform mass", 10), planes("transform plane", 32),
      lines("transform line", 32);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const input& c = cases[i];
    const float q0 = norm4(c.q.real), q1 = norm4(c.q.dual), q00 = q0 * q0;
    const point<float> p = transform(c.q, c.p);
    points(out.v(i, 0), p.weighted_position, 4 * q00 * length(c.p.weighted_position) + 2 * std::fabs(c.p.mass) * q0 * q1, i, "point");
    mass(out.w(i, 0), p.mass, q00 * std::fabs(c.p.mass), i, "mass");
    points(out.v(i, 1), transform(c.q, c.v), 4 * q00 * length(c.v), i, "vector");
    const plane<float> pl = transform(c.q, c.pl);
    planes(out.v(i, 2), pl.normal, 4 * q00 * length(c.pl.normal), i, "plane normal");
    planes(out.w(i, 2), pl.offset, q00 * std::fabs(c.pl.offset) + 2 * length(c.pl.normal) * q0 * q1, i, "plane offset");
    if (!is_unit(c.q)) continue;  // C++ asserts: lines move by unit dual quaternions only
    const line<float> l = transform(c.q, c.l);
    lines(out.v(i, 3), l.direction, 4 * q00 * length(c.l.direction), i, "line direction");
    lines(out.v(i, 4), l.moment, 4 * q00 * length(c.l.moment) + 2 * q1 * length(c.l.direction) * q0, i, "line moment");
  }
}

TEST_CASE("glsl: to_mat4 and translation_part", "[glsl]") {
  test::random_source<float> random(1305);
  std::vector<dq> cases;
  for (int i = 0; i < random_count; ++i) cases.push_back(random.rigid_motion(100));
  for (const vec axis : {vec{1, 0, 0}, vec{0, 1, 0}, vec{0, 0, 1}, vec{1, 1, 1}})  // half turns round-trip
    cases.push_back(dq::from_rotation_translation(quat::rotation(pi, axis), {1, -2, 3}));
  cases.push_back(dq::identity());
  slots in;
  for (const dq& q : cases) in.add(q);
  const results out{run("mat4 m = dualq_to_mat4(IN_DQ(0));\n"
                        "OUT(0) = m[0]; OUT(1) = m[1]; OUT(2) = m[2]; OUT(3) = m[3];\n"
                        "OUT(4) = vec4(dualq_translation_part(IN_DQ(0)), 0.0);",
                        2, 5, in),
                    5};
  // R entries 1 - 2(y^2 + z^2) or 2(xy - wz): S <= 1 + 2|q0|^2 = 3, 4 roundings per side (k = 8);
  // t = 2 vec(q1 q0*): 4 products and 3 sums, S = 2|q0||q1|, k = 16.
  checker rotation("to_mat4 rotation block", 8), translation("to_mat4 / translation_part t", 16);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const mat4<float> m = to_mat4(cases[i]);
    const float t_scale = 2 * norm4(cases[i].real) * norm4(cases[i].dual);
    for (std::size_t column = 0; column < 4; ++column)
      for (std::size_t row = 0; row < 4; ++row) {
        const float gpu = out.at(i, int(column))[row];
        if (column == 3 && row < 3) translation(gpu, m(row, column), t_scale, i, "t column");
        else if (row == 3 || column == 3) CHECK(gpu == m(row, column));
        else rotation(gpu, m(row, column), 3, i, "R");
      }
    translation(out.v(i, 4), translation_part(cases[i]), t_scale, i, "translation_part");
  }
}

namespace {
/// Inputs of a blend kernel: up to 8 dual quaternions, 8 weights and the count (19 vec4).
void add_blend_input(slots& in, const std::vector<dq>& dqs, const std::vector<float>& weights) {
  for (std::size_t j = 0; j < 8; ++j) in.add(j < dqs.size() ? dqs[j] : dq::zero());
  float w[8] = {};
  for (std::size_t j = 0; j < weights.size() && j < 8; ++j) w[j] = weights[j];
  in.add(w[0], w[1], w[2], w[3]);
  in.add(w[4], w[5], w[6], w[7]);
  in.add(float(dqs.size()));
}
const char* const load_blend_input =
    "dualq_dual_quaternion q[DUALQ_MAX_INFLUENCES]; float w[DUALQ_MAX_INFLUENCES];\n"
    "for (int j = 0; j < DUALQ_MAX_INFLUENCES; ++j) { q[j] = IN_DQ(2 * j); w[j] = IN(16 + j / 4)[j % 4]; }\n"
    "int count = int(IN(18).x);\n";

/// The scales of a blend: a = sum |w_i| / |b0| (>= 1, the amplification by cancellation) and
/// |b1| / |b0|, b = the sign-aligned sum (aligned to slot `pivot`), computed in double.
struct blend_scale {
  float amplification, dual_ratio, dual_sum;
};
blend_scale scales_of(const std::vector<dq>& dqs, const std::vector<float>& weights, std::size_t pivot) {
  double sum[8] = {}, weight_sum = 0, dual_sum = 0;
  for (std::size_t i = 0; i < dqs.size(); ++i) {
    const double w = dot(dqs[i].real, dqs[pivot].real) < 0 ? -weights[i] : weights[i];
    const float c[8] = {dqs[i].real.w, dqs[i].real.x, dqs[i].real.y, dqs[i].real.z,
                        dqs[i].dual.w, dqs[i].dual.x, dqs[i].dual.y, dqs[i].dual.z};
    for (int k = 0; k < 8; ++k) sum[k] += w * c[k];
    weight_sum += std::fabs(weights[i]) * norm4(dqs[i].real);
    dual_sum += std::fabs(weights[i]) * norm4(dqs[i].dual);
  }
  const double b0 = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2] + sum[3] * sum[3]);
  const double b1 = std::sqrt(sum[4] * sum[4] + sum[5] * sum[5] + sum[6] * sum[6] + sum[7] * sum[7]);
  return {float(weight_sum / b0), float(b1 / b0), float(dual_sum / b0)};
}
}  // namespace

TEST_CASE("glsl: blend", "[glsl]") {
  test::random_source<float> random(1306);
  std::vector<std::pair<std::vector<dq>, std::vector<float>>> cases;
  for (int i = 0; i < random_count; ++i) {
    const std::size_t count = 1 + std::size_t(i % 8);
    std::vector<dq> dqs;
    std::vector<float> weights;
    for (std::size_t j = 0; j < count; ++j) {
      const dq q = random.rigid_motion(10);
      dqs.push_back(random.unit_interval() < 0.5f ? -q : q);  // both signs: the sign rule
      weights.push_back(random.uniform(0.05f, 1));
    }
    cases.push_back({dqs, weights});
  }
  const dq a = random.rigid_motion(10);
  cases.push_back({{a, -a}, {0.5f, 0.5f}});  // antipodal inputs: aligned, the blend is a
  // A zero-weight slot never chooses the signs: the pivot is the dominant (largest |w|) input.
  const vec3<float> x_axis{1, 0, 0};
  cases.push_back({{dq::rotation(3.14159265f, x_axis), dq::rotation(0.2f, x_axis), dq::rotation(-0.2f, x_axis)},
                   {0.0f, 0.5f, 0.5f}});
  cases.push_back({{-a, a, random.rigid_motion(10)}, {0.25f, 0.5f, 0.25f}});  // dominant slot 1
  const std::size_t empty_begin = cases.size();
  cases.push_back({{a, a}, {1.0f, -1.0f}});  // cancelling weights: empty
  cases.push_back({{a, a}, {0.0f, 0.0f}});   // all weights 0: empty
  cases.push_back({{}, {}});                 // count 0: empty
  slots in;
  for (const auto& c : cases) add_blend_input(in, c.first, c.second);
  const results out{run(std::string(load_blend_input) + "OUT_DQ(0, dualq_blend(q, w, count));", 19, 2, in), 2};
  // The weighted sum: count <= 8 terms per component (8 roundings), then normalize (~12, see
  // above), all relative to sum |w_i q_i| / |b0|: n = 20 per side, k = 40, with S = a for the
  // real part and S = (sum |w_i||q_i1| + a |b1|)/|b0| for the dual part.
  checker blended("blend", 40);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto cpu = try_blend(cases[i].first, cases[i].second);
    INFO("case " << i);
    if (i >= empty_begin) {
      CHECK(!cpu.has_value());
      CHECK(out.d(i, 0) == dq::identity());
      continue;
    }
    REQUIRE(cpu.has_value());
    const auto& w = cases[i].second;
    const std::size_t pivot = std::size_t(std::max_element(w.begin(), w.end(),
                                                           [](float x, float y) { return std::fabs(x) < std::fabs(y); }) -
                                          w.begin());  // first largest |w|
    const blend_scale s = scales_of(cases[i].first, cases[i].second, pivot);
    blended(out.d(i, 0).real, cpu->real, s.amplification, i, "real");
    blended(out.d(i, 0).dual, cpu->dual, s.dual_sum + s.amplification * s.dual_ratio, i, "dual");
  }
}

TEST_CASE("glsl: sclerp", "[glsl]") {
  test::random_source<float> random(1307);
  struct input {
    dq a, b;
    float t;
  };
  std::vector<input> cases;
  for (int i = 0; i < random_count; ++i) {
    const dq a = random.rigid_motion(10), b = random.rigid_motion(10);
    const float t = random.uniform(-0.5f, 1.5f);
    cases.push_back({a, b, t});
  }
  const dq a = random.rigid_motion(10);
  const dq half_turn = dq::rotation(pi, vec{0, 0, 1});
  for (const float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
    cases.push_back({a, a, t});                                                      // identical ends
    cases.push_back({a, -a, t});                                                     // antipodal ends
    cases.push_back({dq::translation({1, 2, 3}), dq::translation({-4, 5, 60}), t});  // pure translations
    cases.push_back({a, a * half_turn, t});                                          // relative rotation by pi
    for (const float angle : {1e-3f, 1e-5f, 1e-7f})                                  // small relative rotations
      cases.push_back({a, a * dq::rotation(angle, line<float>{{1, 2, 2}, {2, -1, 0}}), t});
  }
  slots in;
  for (const input& c : cases) {
    in.add(c.a);
    in.add(c.b);
    in.add(c.t);
  }
  const results out{run("OUT_DQ(0, dualq_sclerp(IN_DQ(0), IN_DQ(2), IN(4).x));", 5, 2, in), 2};
  // a* b and a (.)^t: two products (8 roundings each); the power: the angle (4 eps relative),
  // sin and cos of t phi (2 eps absolute on llvmpipe, 1 in C++), phi/r, sinc and two
  // products (~16 roundings): n ~ 40 per side, k = 80. The values have size 1 (real) and
  // |t| (|a1| + |b1|) + 1 (dual): S = 1 + |t| for the real part and (1 + |t|)(1 + |a1| + |b1|)
  // for the dual part.
  checker interpolated("sclerp", 80);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const input& c = cases[i];
    const dq cpu = sclerp(c.a, c.b, c.t), gpu = out.d(i, 0);
    const float s = 1 + std::fabs(c.t);
    interpolated(gpu.real, cpu.real, s, i, "real");
    interpolated(gpu.dual, cpu.dual, s * (1 + norm4(c.a.dual) + norm4(c.b.dual)), i, "dual");
  }
}

namespace {
/// A DQS mesh for skinning.hpp and the GLSL skinning: `influences` slots per vertex.
struct skinned_mesh {
  std::size_t influences = 0;
  std::vector<dq> palette;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights, positions, normals, tangents;
  std::size_t vertex_count() const { return positions.size() / 3; }
};

/// skinning.hpp's result for the mesh: positions, normals, tangents (try_skin must accept it).
std::vector<float> skin_on_cpu(const skinned_mesh& m) {
  const std::size_t n = m.vertex_count();
  std::vector<float> out(n * 10);
  dqs_job<float> job;
  job.vertex_count = n;
  job.influence_count = m.influences;
  job.palette = m.palette.data();
  job.palette_size = m.palette.size();
  job.joint_indices = strided_span<const std::uint16_t>::packed(m.joints.data(), n, m.influences);
  job.joint_weights = strided_span<const float>::packed(m.weights.data(), n, m.influences);
  job.in_positions = strided_span<const float>::packed(m.positions.data(), n, 3);
  job.in_normals = strided_span<const float>::packed(m.normals.data(), n, 3);
  job.in_tangents = strided_span<const float>::packed(m.tangents.data(), n, 4);
  job.out_positions = strided_span<float>::packed(out.data(), n, 3);
  job.out_normals = strided_span<float>::packed(out.data() + 3 * n, n, 3);
  job.out_tangents = strided_span<float>::packed(out.data() + 6 * n, n, 4);
  const skinning_result r = try_skin(job);
  INFO("try_skin error " << int(r.error) << " at vertex " << r.vertex);
  REQUIRE(static_cast<bool>(r));
  return out;
}

/// The GLSL skinning of the mesh on the GPU, in the layout of skin_on_cpu.
std::vector<float> skin_on_gpu(const skinned_mesh& m) {
  const std::size_t n = m.vertex_count();
  slots in;
  for (std::size_t v = 0; v < n; ++v) {
    float j[8] = {}, w[8] = {};
    for (std::size_t i = 0; i < m.influences; ++i) {
      j[i] = m.joints[v * m.influences + i];
      w[i] = m.weights[v * m.influences + i];
    }
    in.add(j[0], j[1], j[2], j[3]);
    in.add(j[4], j[5], j[6], j[7]);
    in.add(w[0], w[1], w[2], w[3]);
    in.add(w[4], w[5], w[6], w[7]);
    in.add(float(m.influences));
    in.add(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    in.add(m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]);
    in.add(m.tangents[4 * v], m.tangents[4 * v + 1], m.tangents[4 * v + 2], m.tangents[4 * v + 3]);
  }
  const results out{run("dualq_dual_quaternion q[DUALQ_MAX_INFLUENCES]; float w[DUALQ_MAX_INFLUENCES];\n"
                        "for (int j = 0; j < DUALQ_MAX_INFLUENCES; ++j) {\n"
                        "  q[j] = palette[int(IN(j / 4)[j % 4])]; w[j] = IN(2 + j / 4)[j % 4];\n"
                        "}\n"
                        "dualq_dual_quaternion c = dualq_skinning_blend(q, w, int(IN(4).x));\n"
                        "OUT(0) = vec4(dualq_skin_point(c, IN(5).xyz), 0.0);\n"
                        "OUT(1) = vec4(dualq_rotate(c.real, IN(6).xyz), 0.0);\n"
                        "OUT(2) = vec4(dualq_rotate(c.real, IN(7).xyz), IN(7).w);",
                        8, 3, in, m.palette),
                    3};
  std::vector<float> result(n * 10);
  for (std::size_t v = 0; v < n; ++v)
    for (int k = 0; k < 4; ++k) {
      if (k < 3) result[3 * v + std::size_t(k)] = out.at(v, 0)[k];
      if (k < 3) result[3 * n + 3 * v + std::size_t(k)] = out.at(v, 1)[k];
      result[6 * n + 4 * v + std::size_t(k)] = out.at(v, 2)[k];
    }
  return result;
}

/// Compares the GPU and CPU skinning of a mesh vertex by vertex. The blend as in "blend"
/// (a = sum w_i / |b0| >= 1 amplifies the rounding of cancelling influences); the position
/// rotate(c0, p) + 2 vec(c1 c0*) sums terms up to 4 |p| + 2 |c1|, the directions 4 |n|:
/// n = 20 per side, k = 40 in units of eps S with S = a (4 |p|) + 2 sum w_i |q_i1| / |b0|.
/// Tangent w is copied: exact.
void compare_skinning(const skinned_mesh& m, const char* what) {
  const std::vector<float> cpu = skin_on_cpu(m), gpu = skin_on_gpu(m);
  const std::size_t n = m.vertex_count();
  checker skinned(what, 40);
  for (std::size_t v = 0; v < n; ++v) {
    std::vector<dq> dqs;
    std::vector<float> weights;
    std::size_t pivot = 0;
    for (std::size_t i = 0; i < m.influences; ++i) {
      const float w = m.weights[v * m.influences + i];
      if (w == 0) continue;
      if (w > (dqs.empty() ? 0.0f : weights[pivot])) pivot = dqs.size();
      dqs.push_back(m.palette[m.joints[v * m.influences + i]]);
      weights.push_back(w);
    }
    const blend_scale s = scales_of(dqs, weights, pivot);
    const vec p{m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
    const vec nrm{m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]};
    const vec t{m.tangents[4 * v], m.tangents[4 * v + 1], m.tangents[4 * v + 2]};
    const auto at = [](const std::vector<float>& x, std::size_t i) { return vec{x[i], x[i + 1], x[i + 2]}; };
    skinned(at(gpu, 3 * v), at(cpu, 3 * v), s.amplification * 4 * length(p) + 2 * s.dual_sum, v, "position");
    skinned(at(gpu, 3 * n + 3 * v), at(cpu, 3 * n + 3 * v), s.amplification * 4 * length(nrm), v, "normal");
    skinned(at(gpu, 6 * n + 4 * v), at(cpu, 6 * n + 4 * v), s.amplification * 4 * length(t), v, "tangent");
    CHECK(gpu[6 * n + 4 * v + 3] == cpu[6 * n + 4 * v + 3]);
  }
}

/// A random mesh: `joints` palette entries (world * inverse bind, both random rigid motions,
/// about half of them negated: q and -q are the same motion), each vertex with up to
/// `influences` nonzero weights (padding zeros, ties and unnormalized sums included).
skinned_mesh random_mesh(std::uint64_t seed, std::size_t influences, std::size_t vertices) {
  test::random_source<float> random(seed);
  skinned_mesh m;
  m.influences = influences;
  const std::size_t joints = 40;
  std::vector<dq> world, inverse_bind;
  for (std::size_t j = 0; j < joints; ++j) {
    world.push_back(random.rigid_motion(5));
    inverse_bind.push_back(random.rigid_motion(5));
  }
  m.palette.resize(joints);
  build_palette(world.data(), inverse_bind.data(), joints, m.palette.data());
  for (dq& q : m.palette)
    if (random.unit_interval() < 0.5f) q = -q;
  for (std::size_t v = 0; v < vertices; ++v) {
    const float scale = std::pow(10.0f, random.uniform(-30, 30));  // weights need not sum to 1
    bool any = false;
    for (std::size_t i = 0; i < influences; ++i) {
      m.joints.push_back(std::uint16_t(std::size_t(random.unit_interval() * joints) % joints));
      const float r = random.unit_interval();
      float w = r < 0.2f ? 0.0f : (r < 0.3f ? 0.5f : random.uniform(0.01f, 1));  // padding, ties
      if (i + 1 == influences && !any && w == 0) w = 1;
      any = any || w != 0;
      m.weights.push_back(scale * w);
    }
    const vec p = random.vector(3), n = random.unit_vector(), t = random.unit_vector();
    m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
    m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
    m.tangents.insert(m.tangents.end(), {t.x, t.y, t.z, random.unit_interval() < 0.5f ? -1.0f : 1.0f});
  }
  return m;
}
}  // namespace

TEST_CASE("glsl: skinning equals skinning.hpp on random meshes", "[glsl]") {
  compare_skinning(random_mesh(1308, 1, 1024), "skinning (1 influence)");
  compare_skinning(random_mesh(1309, 4, 4096), "skinning (4 influences)");
  compare_skinning(random_mesh(1310, 8, 4096), "skinning (8 influences)");
}

TEST_CASE("glsl: skinning equals skinning.hpp on the twisted cylinder", "[glsl]") {
  // examples/skinning.cpp's mesh: radius 0.25, x in [0, 2], 41 rings of 32; bone 1 turns by
  // 180 degrees about the x axis through the joint x = 1; w1 a smooth step over [0.6, 1.4].
  skinned_mesh m;
  m.influences = 2;
  const vec joint{1, 0, 0};
  const dq world[2] = {dq::identity(), dq::rotation(pi, line<float>::from_point_direction(joint, {1, 0, 0}))};
  const dq inverse_bind[2] = {dq::identity(), dq::identity()};
  m.palette.resize(2);
  build_palette(world, inverse_bind, 2, m.palette.data());
  for (int i = 0; i < 41; ++i)
    for (int k = 0; k < 32; ++k) {
      const float x = 2.0f * float(i) / 40, phi = 2 * pi * float(k) / 32;
      const float s = std::clamp((x - 0.6f) / 0.8f, 0.0f, 1.0f), w1 = s * s * (3 - 2 * s);
      m.joints.insert(m.joints.end(), {0, 1});
      m.weights.insert(m.weights.end(), {1 - w1, w1});
      m.positions.insert(m.positions.end(), {x, 0.25f * std::cos(phi), 0.25f * std::sin(phi)});
      m.normals.insert(m.normals.end(), {0, std::cos(phi), std::sin(phi)});
      m.tangents.insert(m.tangents.end(), {1, 0, 0, 1});
    }
  compare_skinning(m, "skinning (twisted cylinder)");
}

TEST_CASE("glsl: skinning bad vertices keep their rest pose", "[glsl]") {
  // skinning.hpp's skin() copies a bad vertex unchanged; try_skin refuses the job. The GLSL
  // function returns false and the identity: all weights 0, a weight sum that overflows,
  // count 0.
  const dq q = dq::translation({1, 2, 3});
  slots in;
  for (const float w : {0.0f, 3e38f}) add_blend_input(in, {q, q}, {w, w});
  add_blend_input(in, {}, {});
  add_blend_input(in, {q, q}, {0.25f, 0.0f});  // a good vertex: the translation
  const results out{run(std::string(load_blend_input) +
                            "dualq_dual_quaternion c;\n"
                            "bool ok = dualq_try_skinning_blend(q, w, count, c);\n"
                            "OUT_DQ(0, c); OUT(2) = vec4(ok ? 1.0 : 0.0);\n"
                            "OUT(3) = vec4(dualq_skin_point(dualq_skinning_blend(q, w, count), vec3(1.0, -1.0, 0.5)), 0.0);",
                        19, 4, in),
                    4};
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("bad vertex " << i);
    CHECK(out.w(i, 2) == 0.0f);
    CHECK(out.d(i, 0) == dq::identity());
    CHECK(out.v(i, 3) == vec{1, -1, 0.5f});
  }
  CHECK(out.w(3, 2) == 1.0f);
  CHECK(out.d(3, 0) == q);
  CHECK(out.v(3, 3) == vec{2, 1, 3.5f});
}
