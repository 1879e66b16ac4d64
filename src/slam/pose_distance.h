#pragma once
// How far apart two poses are, in the units the system's thresholds use.
#include <cmath>

#include "core/se3.h"

namespace df {

/// Rotation angle of a relative pose [deg].
inline double rotation_deg(const SE3d& T) { return T.so3().log().norm() * 180.0 / M_PI; }

}  // namespace df
