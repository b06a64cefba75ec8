layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer dualq_test_data { vec4 dualq_test_values[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  dualq_test_values[3u * i] = dualq_test_exercise(dualq_test_values[3u * i], dualq_test_values[3u * i + 1u],
                                                  dualq_test_values[3u * i + 2u]);
}
