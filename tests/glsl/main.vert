layout(location = 0) in vec4 dualq_test_a;
layout(location = 1) in vec4 dualq_test_b;
layout(location = 2) in vec4 dualq_test_c;
void main() { gl_Position = dualq_test_exercise(dualq_test_a, dualq_test_b, dualq_test_c); }
