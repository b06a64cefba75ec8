#version 450
// The #include route (glslang's GL_GOOGLE_include_directive), included twice: the DUALQ_GLSL
// guard makes the second inclusion empty.
#extension GL_GOOGLE_include_directive : require
#include "dualq/glsl/dualq.glsl"
#include "dualq/glsl/dualq.glsl"
layout(location = 0) out vec4 colour;
void main() { colour = dualq_to_mat4(dualq_translation(gl_FragCoord.xyz))[3]; }
