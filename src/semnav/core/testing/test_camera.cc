#include "semnav/core/testing/test_camera.h"

namespace semnav::testing {

PinholeCamera Vga525Camera() {
  PinholeIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 525.0;
  k.cx = 319.5;
  k.cy = 239.5;
  return PinholeCamera::Create(k).value();
}

}  // namespace semnav::testing
