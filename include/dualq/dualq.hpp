// dualq/dualq.hpp — the umbrella header: everything except the optional glm.hpp (which
// includes GLM) and the opt-in batch.hpp (SIMD batches) and skinning.hpp (SIMD skinning).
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
#include "perspective.hpp"
#include "visualization.hpp"
#include "convert.hpp"
#include "clifford/algebra.hpp"
#include "clifford/laurent.hpp"
#include "clifford/plane_model.hpp"
#include "clifford/point_model.hpp"
#include "io.hpp"
