// examples/headless_gl.hpp — a headless OpenGL 4.5 core context through EGL, and shader
// program building; shared by examples/gpu_skinning.cpp and tests/glsl/test_glsl_llvmpipe.cpp.
//
// No window and no X server: the display is Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless), the context has no config (EGL_KHR_no_config_context) and
// no surface (EGL_KHR_surfaceless_context); rendering goes to framebuffer objects. On a machine
// without a GPU Mesa picks its software rasterizer llvmpipe. GL entry points come from libepoxy.
//
// libepoxy 1.5 resolves the EGL 1.5 entry point eglGetPlatformDisplay only after a display
// exists (it asks that display for its EGL version), so the display is opened with the
// EGL_EXT_platform_base twin eglGetPlatformDisplayEXT, which takes the same arguments.
#pragma once

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace headless_gl {

/// True when the space-separated extension list `list` names `name`.
inline bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

/// An OpenGL 4.5 core context, current on the calling thread for its lifetime. Never throws:
/// ok() is false and error() says which step failed when the context cannot be created.
class context {
 public:
  context() { create(); }
  ~context() {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
    eglReleaseThread();
  }
  context(const context&) = delete;
  context& operator=(const context&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const {
    const auto* r = ok() ? reinterpret_cast<const char*>(glGetString(GL_RENDERER)) : nullptr;
    return r ? r : "";
  }

 private:
  void fail(const std::string& step) { error_ = step + " failed (EGL error 0x" + hex(eglGetError()) + ")"; }
  static std::string hex(EGLint v) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%04x", static_cast<unsigned>(v));
    return buffer;
  }
  void create() {
    const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_extensions, "EGL_EXT_platform_base") ||
        !has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
      error_ = "EGL lacks EGL_EXT_platform_base / EGL_MESA_platform_surfaceless (is Mesa's libEGL installed?)";
      return;
    }
    display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) return fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      display_ = EGL_NO_DISPLAY;
      return fail("eglInitialize");
    }
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_surfaceless_context") ||
        !has_extension(extensions, "EGL_KHR_no_config_context")) {
      error_ = "the EGL display lacks EGL_KHR_surfaceless_context / EGL_KHR_no_config_context";
      return;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) return fail("eglCreateContext(OpenGL 4.5 core)");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return fail("eglMakeCurrent");
    if (epoxy_gl_version() < 45) error_ = "the context is not OpenGL 4.5";
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string error_;
};

/// Compiles and links the given (stage, source) pairs. Returns the program, or 0 with the
/// compiler's or linker's log appended to `log`.
inline GLuint build_program(const std::vector<std::pair<GLenum, std::string>>& stages, std::string& log) {
  const GLuint program = glCreateProgram();
  std::vector<GLuint> shaders;
  bool compiled = true;
  for (const auto& stage : stages) {
    const GLuint shader = glCreateShader(stage.first);
    const char* text = stage.second.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint status = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
    if (status != GL_TRUE) {
      GLint length = 0;
      glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
      std::string message(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
      glGetShaderInfoLog(shader, length, nullptr, &message[0]);
      log += "compile: " + message;
      compiled = false;
    }
    glAttachShader(program, shader);
    shaders.push_back(shader);
  }
  GLint linked = GL_FALSE;
  if (compiled) {
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
      GLint length = 0;
      glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
      std::string message(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
      glGetProgramInfoLog(program, length, nullptr, &message[0]);
      log += "link: " + message;
    }
  }
  for (const GLuint shader : shaders) glDeleteShader(shader);
  if (linked != GL_TRUE) {
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

}  // namespace headless_gl
