# Every file under include/dualq, installed with its path (include/dualq/x -> <includedir>/dualq/x).
# Meson has no glob, so this list is written out; the CTest test package_meson_install checks
# that `meson install` installs exactly the files under include/ (add new headers here).
dualq_headers = files(
  'dualq/batch.hpp',
  'dualq/clifford/algebra.hpp',
  'dualq/clifford/io.hpp',
  'dualq/clifford/laurent.hpp',
  'dualq/clifford/pga.hpp',
  'dualq/clifford/plane_model.hpp',
  'dualq/clifford/point_model.hpp',
  'dualq/config.hpp',
  'dualq/convert.hpp',
  'dualq/dual_number.hpp',
  'dualq/dual_quaternion.hpp',
  'dualq/dualq.hpp',
  'dualq/elements.hpp',
  'dualq/geometry.hpp',
  'dualq/glm.hpp',
  'dualq/glsl.hpp',
  'dualq/glsl/dualq.glsl',
  'dualq/interpolation.hpp',
  'dualq/io.hpp',
  'dualq/matrix.hpp',
  'dualq/motion.hpp',
  'dualq/motion_parameters.hpp',
  'dualq/perspective.hpp',
  'dualq/quaternion.hpp',
  'dualq/screw.hpp',
  'dualq/skinning.hpp',
  'dualq/vec3.hpp',
  'dualq/visualization.hpp',
)
install_headers(dualq_headers, preserve_path: true)
