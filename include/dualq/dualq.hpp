// dualq/dualq.hpp — the umbrella header: everything except the optional glm.hpp and io.hpp.
#pragma once

#include "config.hpp"
#include "vec3.hpp"
#include "matrix.hpp"
#include "dual_number.hpp"
#include "quaternion.hpp"
#include "elements.hpp"
#include "dual_quaternion.hpp"
#include "geometry.hpp"
