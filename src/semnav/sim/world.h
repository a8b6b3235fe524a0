#pragma once

// The simulated building: walls, rooms, doors with door plates, objects (COCO classes), the robot
// (seed 000 eq. 1-4 parameters) and its sensor mounts, and a default route. Loaded from the YAML
// world file described in docs/DATASET.md (world_io.h); everything is in the `map` frame, metres and
// radians, z up (REP-103).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "semnav/core/pinhole_camera.h"
#include "semnav/core/polygon.h"
#include "semnav/core/pose3.h"

namespace semnav::sim {

// A straight piece of wall, `thickness` thick, from the floor to World::wall_height.
struct WallSegment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double thickness = 0.1;
};

struct Room {
  std::string name;
  std::string number;                  // "801": what the door plate says
  std::vector<Eigen::Vector2d> polygon;  // counter-clockwise or clockwise, not self-intersecting
};

// A door opening cut out of the walls it lies on, with a door plate on the wall beside it.
struct Door {
  std::string room_number;               // the plate's text
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double width = 0.9;
  double plate_facing_yaw = 0.0;         // direction the plate faces (towards the corridor)
  double plate_height = 1.5;             // centre of the plate above the floor
  // Computed by the loader: the plate's centre and size (a thin box on the wall face).
  Eigen::Vector3d plate_center = Eigen::Vector3d::Zero();
  Eigen::Vector3d plate_size{0.02, 0.2, 0.15};
};

// An object: an upright box of `size` (x along the object's yaw, y across, z up) whose bottom face is
// at height z (z > 0: on a table or shelf).
struct WorldObject {
  int id = 0;
  std::string class_name;                // official COCO name
  int class_id = -1;                     // COCO-80 index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // x, y of the centre; z of the bottom face
  double yaw = 0.0;
  Eigen::Vector3d size{0.5, 0.5, 0.5};
  // Box centre (the ground-truth position in objects.json is the box centre).
  Eigen::Vector3d Center() const { return position + Eigen::Vector3d(0, 0, 0.5 * size.z()); }
};

// Differential-drive robot (seed 000 eq. 1-4: D, W, P, eta).
struct RobotSpec {
  double radius = 0.2;              // footprint radius, m
  double wheel_diameter = 0.15;     // D, m (nominal: what the odometry believes)
  double axle_length = 0.35;        // W, m
  int encoder_resolution = 1024;    // P, pulses per motor revolution
  double gear_ratio = 30.0;         // eta, motor revolutions per wheel revolution
  double max_linear_speed = 0.5;    // m/s
  double max_angular_speed = 1.2;   // rad/s
  double max_linear_accel = 0.8;    // m/s^2
  double max_angular_accel = 3.0;   // rad/s^2
};

struct LaserSpec {
  Pose3 T_base_laser = Pose3::FromXyzRpy(0.0, 0.0, 0.25, 0.0, 0.0, 0.0);
  int beams = 361;                  // evenly spaced over the field of view, ends included
  double fov = 3.14159265358979323846;  // rad, centred on the laser's +x
  double max_range = 20.0;          // m; "no return" readings are written as max_range
  double min_range = 0.05;
  double rate = 5.0;                // Hz
};

struct CameraSpec {
  bool enabled = true;
  Pose3 T_base_camera;              // T_base_link_camera_optical
  PinholeIntrinsics intrinsics;
  double rate = 2.0;                // Hz
  double min_depth = 0.3;           // RGB-D only: valid depth range, m
  double max_depth = 6.0;
};

struct World {
  std::string name;
  std::string source_file;          // for messages
  double wall_height = 2.5;
  std::vector<WallSegment> walls;   // after door openings have been cut out
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<WorldObject> objects;
  RobotSpec robot;
  LaserSpec laser;
  CameraSpec rgbd;
  CameraSpec mono;
  std::vector<Eigen::Vector2d> route;  // default waypoints; the robot starts at route[0]
  double start_yaw = 0.0;

  // The room whose polygon contains (x, y), or nullptr.
  const Room* RoomAt(const Eigen::Vector2d& p) const;
};

}  // namespace semnav::sim
