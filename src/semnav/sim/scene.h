#pragma once

// The world as upright boxes (wall pieces, objects, door plates) for ray casting: 2D laser beams at a
// height, and per-pixel camera rays (depth, surface ids, flat-shaded colour). Hand-rolled instead of
// a rendering library because all geometry is a few hundred yaw-rotated boxes plus two planes, and
// exact ray/box slab tests give analytic depths the tests can check.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "semnav/core/pinhole_camera.h"
#include "semnav/core/pose3.h"
#include "semnav/sim/world.h"

namespace semnav::sim {

enum class SurfaceKind : std::uint8_t { kNone, kFloor, kCeiling, kWall, kObject, kDoorPlate };

struct SceneBox {
  SurfaceKind kind = SurfaceKind::kWall;
  int ref = -1;                  // index into World::objects / World::doors (walls: wall index)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // half sizes along the box axes
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
  double radius_2d = 0.0;        // circumscribed circle of the footprint
};

// What a camera sees. Pixel ids: -1 floor, -2 ceiling, -3 nothing, else an index into Scene::boxes().
struct RenderOutput {
  cv::Mat depth;                 // CV_32FC1, z along the optical axis, metres (ideal, no noise)
  cv::Mat ids;                   // CV_32SC1
  cv::Mat bgr;                   // CV_8UC3 when colour was asked for, else empty
  std::vector<int> visible_pixels;      // per box: pixels where it is the nearest surface
  std::vector<int> unoccluded_pixels;   // per box: pixels its box covers, ignoring occluders
};

inline constexpr int kIdFloor = -1;
inline constexpr int kIdCeiling = -2;
inline constexpr int kIdNothing = -3;

class Scene {
 public:
  explicit Scene(const World& world);

  const std::vector<SceneBox>& boxes() const { return boxes_; }
  const World& world() const { return *world_; }

  // Ideal ranges of a planar scan from `T_world_laser` (x, y, yaw) at height `z`: beam k points at
  // angle_min + k * increment. Boxes that do not reach height z are invisible to the beam. Beams
  // that hit nothing within max_range get +infinity.
  void CastScan(const Pose2& T_world_laser, double z, double angle_min, double increment, int beams,
                double max_range, std::vector<double>& ranges) const;
  // One ray (tests): distance to the first box at height z, +infinity when none within max_range.
  double CastRay2D(const Eigen::Vector2d& origin, double angle, double z, double max_range) const;

  // One sample per pixel centre (integer pixel coordinates) of `camera` at `T_world_camera`
  // (optical frame). Surfaces farther than `far` are ignored (id kIdNothing, depth 0).
  // Cameras without distortion are rasterised (fast); with distortion this is RenderRayCast. `far`
  // is along the optical axis.
  void Render(const PinholeCamera& camera, const Pose3& T_world_camera, bool colour, double far,
              RenderOutput& out) const;
  // The exact per-pixel ray cast (any camera; slower).
  void RenderRayCast(const PinholeCamera& camera, const Pose3& T_world_camera, bool colour, double far,
                     RenderOutput& out) const;

 private:
  const World* world_;
  std::vector<SceneBox> boxes_;
};

// Ray/box slab test in the box frame: entry distance along the (unit or not) direction, or a
// negative number when the ray misses or starts inside. `axis` gets the entry face's axis (0, 1, 2).
double RayBoxEntry(const SceneBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, int* axis);

}  // namespace semnav::sim
