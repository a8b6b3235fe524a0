#pragma once

// Scan-line rasterisation of box faces into an inverse-depth buffer (scene_raster.cc).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "semnav/core/pinhole_camera.h"
#include "semnav/core/pose3.h"
#include "semnav/sim/scene.h"

namespace semnav::sim::internal {

struct RasterTarget {
  PinholeIntrinsics intrinsics;
  float inverse_far = 0.0f;        // 1 / far: farther surfaces are not drawn
  float* inverse_depth = nullptr;  // width x height, 1 / z, larger = nearer
  int* ids = nullptr;
  std::uint8_t* faces = nullptr;   // axis of the face drawn (0, 1 = sides, 2 = top / bottom)
};

// Draws one planar convex face (4 corners in the camera frame, its normal in the camera frame);
// `covered` counts the pixels the face covers, occluded or not.
void RasterizeFace(const RasterTarget& target, const std::array<Eigen::Vector3d, 4>& face_camera,
                   const Eigen::Vector3d& normal_camera, int id, std::uint8_t face, int* covered);
// Draws the faces of `box` that look at the camera (at `camera_world`).
void RasterizeBox(const RasterTarget& target, const SceneBox& box, const Pose3& T_camera_world,
                  const Eigen::Vector3d& camera_world, int id, int* covered);

}  // namespace semnav::sim::internal
