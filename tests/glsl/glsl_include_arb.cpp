// tests/glsl/glsl_include_arb.cpp — the GL_ARB_shading_language_include route of docs/glsl.md
// on a driver (Mesa llvmpipe, headless EGL): dualq::glsl_source registered as the named string
// "/dualq/glsl/dualq.glsl", included twice (the guard) by a compute shader that the driver
// compiles and runs; the result read back must be the translation part (1, 2, 3) of the
// translation by (1, 2, 3). Exit 0 only then; a context that cannot be created fails.
// A program of its own (not a Catch2 case of test_glsl_llvmpipe) because Mesa 22.3 leaks the
// include paths it copies (12 strdup, 88 bytes, inside the unloaded driver, so no LeakSanitizer
// suppression can name them): its CTest test turns leak checking off (tests/glsl/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <dualq/glsl.hpp>

#include "headless_gl.hpp"

int main() {
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  headless_gl::context context;
  if (!context.ok()) {
    std::fprintf(stderr, "glsl_include_arb: %s\n", context.error().c_str());
    return 1;
  }
  if (!epoxy_has_gl_extension("GL_ARB_shading_language_include")) {
    std::fprintf(stderr, "glsl_include_arb: %s lacks GL_ARB_shading_language_include\n", context.renderer().c_str());
    return 1;
  }
  glNamedStringARB(GL_SHADER_INCLUDE_ARB, -1, "/dualq/glsl/dualq.glsl", -1, dualq::glsl_source);
  const std::string source =
      "#version 450\n"
      "#extension GL_ARB_shading_language_include : require\n"
      "#include \"/dualq/glsl/dualq.glsl\"\n"
      "#include \"/dualq/glsl/dualq.glsl\"\n"
      "layout(local_size_x = 1) in;\n"
      "layout(std430, binding = 0) writeonly buffer test_out { vec4 data_out[]; };\n"
      "void main() { data_out[0] = vec4(dualq_translation_part(dualq_translation(vec3(1.0, 2.0, 3.0))), 4.0); }\n";
  std::string log;
  const GLuint program = headless_gl::build_program({{GL_COMPUTE_SHADER, source}}, log);
  if (program == 0) {
    std::fprintf(stderr, "glsl_include_arb: %s\n", log.c_str());
    return 1;
  }
  GLuint buffer;
  glGenBuffers(1, &buffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, 16, nullptr, GL_STREAM_READ);
  glUseProgram(program);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  float out[4] = {};
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof out, out);
  glDeleteBuffers(1, &buffer);
  glDeleteProgram(program);
  glDeleteNamedStringARB(-1, "/dualq/glsl/dualq.glsl");
  // Halving and doubling by powers of two are exact: the values must be exact too.
  const bool ok = out[0] == 1.0f && out[1] == 2.0f && out[2] == 3.0f && out[3] == 4.0f;
  std::printf("#include \"/dualq/glsl/dualq.glsl\" on %s: (%g, %g, %g, %g) %s\n", context.renderer().c_str(),
              double(out[0]), double(out[1]), double(out[2]), double(out[3]), ok ? "as expected" : "WRONG");
  return ok ? 0 : 1;
}
