// tests/glsl/exercise.glsl — calls every function of include/dualq/glsl/dualq.glsl, so that
// glslangValidator type-checks each one in every stage and version (tests/glsl/CMakeLists.txt).
vec4 dualq_test_exercise(vec4 a, vec4 b, vec4 c) {
  dualq_line axis = dualq_line(a.xyz, cross(b.xyz, a.xyz));
  dualq_dual_quaternion p = dualq_mul(dualq_rotation(c.x, a.xyz), dualq_translation(b.xyz));
  dualq_dual_quaternion q = dualq_mul(dualq_screw(c.y, c.z, axis), dualq_rotation(c.w, axis));
  q = dualq_mul(q, dualq_from_rotation_translation(dualq_quaternion_rotation(c.x, b.xyz), a.xyz));
  q = dualq_mul(dualq_quaternion_conjugate(q), dualq_mul(dualq_dual_conjugate(p), dualq_combined_conjugate(q)));
  dualq_dual_quaternion n;
  bool ok = dualq_try_normalize(q, n);
  n = dualq_mul(n, dualq_normalize(p));
  dualq_point x = dualq_transform(n, dualq_point(a.xyz, 1.0));
  vec3 v = dualq_transform(n, b.xyz);
  dualq_plane pl = dualq_transform(n, dualq_plane(c.xyz, c.w));
  dualq_line l = dualq_transform(n, axis);
  mat4 m = dualq_to_mat4(dualq_sclerp(p, n, c.x));
  dualq_dual_quaternion influences[DUALQ_MAX_INFLUENCES];
  float weights[DUALQ_MAX_INFLUENCES];
  for (int i = 0; i < DUALQ_MAX_INFLUENCES; ++i) {
    influences[i] = dualq_mul(p, dualq_translation(float(i) * a.xyz));
    weights[i] = float(i) * c.w;
  }
  dualq_dual_quaternion blended = dualq_blend(influences, weights, 4);
  dualq_dual_quaternion skin;
  ok = ok && dualq_try_skinning_blend(influences, weights, 3, skin);
  skin = dualq_mul(skin, dualq_skinning_blend(influences, weights, DUALQ_MAX_INFLUENCES));
  vec3 moved = dualq_skin_point(skin, a.xyz) + dualq_rotate(skin.real, b.xyz);
  vec4 tangent = vec4(dualq_rotate(skin.real, c.xyz), c.w);
  vec3 t = dualq_translation_part(blended) + dualq_mul(dualq_conjugate(a), b).yzw;
  return (ok ? m * vec4(x.weighted_position + v + pl.normal + l.moment + moved + t, x.mass)
             : vec4(pl.offset)) + tangent + vec4(dualq_to_mat3(a) * v, 0.0);
}
