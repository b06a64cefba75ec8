// dualq/dualq.hpp — the umbrella header: every header of include/dualq (elementary.hpp and
// clifford/io.hpp through the others) except four: glm.hpp (optional, includes GLM),
// batch.hpp and skinning.hpp (opt-in, may include <immintrin.h>) and glsl.hpp (the GLSL
// source text). docs/architecture.md says the same.
#pragma once

#include "config.hpp"
#include "vec3.hpp"
#include "matrix.hpp"
#include "dual_number.hpp"
#include "quaternion.hpp"
#include "elements.hpp"
#include "dual_quaternion.hpp"
#include "geometry.hpp"
#include "screw.hpp"
#include "motion.hpp"
#include "interpolation.hpp"
#include "motion_parameters.hpp"
#include "perspective.hpp"
#include "visualization.hpp"
#include "convert.hpp"
#include "clifford/algebra.hpp"
#include "clifford/laurent.hpp"
#include "clifford/plane_model.hpp"
#include "clifford/point_model.hpp"
#include "clifford/pga.hpp"
#include "io.hpp"
