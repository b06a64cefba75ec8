layout(location = 0) out vec4 dualq_test_colour;
void main() {
  vec4 f = gl_FragCoord;
  dualq_test_colour = dualq_test_exercise(f, f.yzwx, f.zwxy);
}
