# cmake/embed_glsl.cmake — writes include/dualq/glsl.hpp from include/dualq/glsl/dualq.glsl:
# the same bytes as a C++ raw string literal, so engines can prepend the GLSL text without
# file I/O. Run by the target `dualq_glsl_hpp` (cmake --build <dir> --target dualq_glsl_hpp);
# CTest's glsl_hpp_matches checks that the committed header holds the .glsl text byte for byte.
#   cmake -DSOURCE=include/dualq/glsl/dualq.glsl -DOUTPUT=include/dualq/glsl.hpp -P cmake/embed_glsl.cmake
file(READ ${SOURCE} text)
string(FIND "${text}" ")dualq_glsl\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${SOURCE} contains the raw-string delimiter )dualq_glsl\"")
endif()
file(WRITE ${OUTPUT}
"// dualq/glsl.hpp — the text of dualq/glsl/dualq.glsl as a C++ string (docs/glsl.md).
//
// GENERATED from include/dualq/glsl/dualq.glsl by cmake/embed_glsl.cmake (target
// dualq_glsl_hpp); do not edit. CTest (glsl_hpp_matches) checks it byte for byte.
// An engine prepends it to its shaders after their #version line:
//   std::string source = std::string(\"#version 450\\n\") + dualq::glsl_source + my_shader;
#pragma once

namespace dualq {

/// The GLSL companion (GLSL 3.30+, ESSL 3.00+, Vulkan GLSL 4.50), NUL-terminated.
inline constexpr char glsl_source[] = R\"dualq_glsl(${text})dualq_glsl\";

}  // namespace dualq
")
