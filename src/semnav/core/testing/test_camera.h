#pragma once

// The camera most tests reason about by hand: 640 x 480 pixels, fx = fy = 525 px, principal point at
// the image centre (319.5, 239.5), no distortion: the Kinect / TUM RGB-D default intrinsics.

#include "semnav/core/pinhole_camera.h"

namespace semnav::testing {

PinholeCamera Vga525Camera();

}  // namespace semnav::testing
