#include "semnav/sim/internal/sensors_io.h"

#include "semnav/core/angle.h"
#include "semnav/core/frames.h"
#include "semnav/sim/internal/yaml_fields.h"

namespace semnav::sim::internal {
namespace {

void RequirePositive(YamlFields& f, const YAML::Node& node, const std::string& key, double value) {
  if (!(value > 0.0)) f.Fail(node[key], key, "must be > 0");
}

// {xyz: [x, y, z], rpy_deg: [r, p, y]} (REP-103 body of the sensor) or, for cameras,
// {xyz, tilt_deg, yaw_deg} (seed 000 eq. 8 through CameraMountFromTilt). Cameras get the optical
// frame appended to the rpy form.
Pose3 ParseMount(const YAML::Node& node, const std::string& path, const std::string& file, bool camera,
                 const Pose3& fallback) {
  if (!node) return fallback;
  YamlFields f(node, path, file);
  const Eigen::Vector3d xyz = f.Vector("xyz", 3);
  if (camera && f.Has("tilt_deg")) {
    if (f.Has("rpy_deg")) f.Fail(node["rpy_deg"], "rpy_deg", "give either tilt_deg/yaw_deg or rpy_deg, not both");
    const double tilt = DegToRad(f.Double("tilt_deg"));
    const double yaw = DegToRad(f.Double("yaw_deg", 0.0));
    f.Finish();
    return CameraMountFromTilt(xyz, tilt, yaw);
  }
  const Eigen::Vector3d rpy = f.Vector("rpy_deg", 3, Eigen::VectorXd(Eigen::Vector3d::Zero()));
  f.Finish();
  const Pose3 body = Pose3::FromXyzRpy(xyz.x(), xyz.y(), xyz.z(), DegToRad(rpy.x()), DegToRad(rpy.y()), DegToRad(rpy.z()));
  return camera ? body * Pose3(R_body_optical(), Eigen::Vector3d::Zero()) : body;
}

void ParseLaser(const YAML::Node& node, const std::string& file, LaserSpec& laser) {
  if (!node) return;
  YamlFields f(node, "sensors.laser", file);
  laser.T_base_laser = ParseMount(f.Optional("mount"), f.FieldPath("mount"), file, false, laser.T_base_laser);
  laser.beams = f.Int("beams", laser.beams);
  laser.fov = DegToRad(f.Double("fov_deg", RadToDeg(laser.fov)));
  laser.max_range = f.Double("max_range", laser.max_range);
  laser.min_range = f.Double("min_range", laser.min_range);
  laser.rate = f.Double("rate", laser.rate);
  f.Finish();
  if (laser.beams < 2) f.Fail(node["beams"], "beams", "must be >= 2");
  if (!(laser.fov > 0.0) || laser.fov > 2.0 * kPi + 1e-9) f.Fail(node["fov_deg"], "fov_deg", "must be in (0, 360]");
  RequirePositive(f, node, "max_range", laser.max_range);
  if (!(laser.min_range >= 0.0 && laser.min_range < laser.max_range)) {
    f.Fail(node["min_range"], "min_range", "must be in [0, max_range)");
  }
  RequirePositive(f, node, "rate", laser.rate);
}

void ParseCamera(const YAML::Node& node, const std::string& path, const std::string& file, bool depth,
                 CameraSpec& camera) {
  if (!node) return;
  YamlFields f(node, path, file);
  camera.enabled = f.Bool("enabled", camera.enabled);
  camera.T_base_camera = ParseMount(f.Optional("mount"), f.FieldPath("mount"), file, true, camera.T_base_camera);
  PinholeIntrinsics& k = camera.intrinsics;
  k.width = f.Int("width", k.width);
  k.height = f.Int("height", k.height);
  k.fx = f.Double("fx", k.fx);
  k.fy = f.Double("fy", k.fy);
  k.cx = f.Double("cx", 0.5 * (k.width - 1));
  k.cy = f.Double("cy", 0.5 * (k.height - 1));
  camera.rate = f.Double("rate", camera.rate);
  if (depth) {
    camera.min_depth = f.Double("min_depth", camera.min_depth);
    camera.max_depth = f.Double("max_depth", camera.max_depth);
  }
  f.Finish();
  if (k.width < 8 || k.width > 4096) f.Fail(node["width"], "width", "must be in [8, 4096] pixels");
  if (k.height < 8 || k.height > 4096) f.Fail(node["height"], "height", "must be in [8, 4096] pixels");
  RequirePositive(f, node, "fx", k.fx);
  RequirePositive(f, node, "fy", k.fy);
  RequirePositive(f, node, "rate", camera.rate);
  if (depth && !(camera.min_depth > 0.0 && camera.min_depth < camera.max_depth)) {
    f.Fail(node["min_depth"], "min_depth", "must satisfy 0 < min_depth < max_depth");
  }
}

}  // namespace

CameraSpec DefaultRgbdCamera() {
  CameraSpec camera;
  camera.T_base_camera = CameraMountFromTilt(Eigen::Vector3d(0.1, 0.0, 0.9), DegToRad(10.0));
  // Half of the TUM fr1 Kinect's 640 x 480, f = 525 px: same field of view, a quarter of the pixels.
  camera.intrinsics = {320, 240, 262.5, 262.5, 159.5, 119.5, {0, 0, 0, 0, 0}};
  camera.rate = 2.0;
  return camera;
}

CameraSpec DefaultMonoCamera() {
  CameraSpec camera;
  camera.T_base_camera = CameraMountFromTilt(Eigen::Vector3d(0.12, 0.0, 0.5), DegToRad(15.0));
  camera.intrinsics = {640, 480, 500.0, 500.0, 319.5, 239.5, {0, 0, 0, 0, 0}};
  camera.rate = 2.0;
  return camera;
}

void ParseRobot(const YAML::Node& node, const std::string& file, RobotSpec& robot) {
  if (!node) return;
  YamlFields f(node, "robot", file);
  robot.radius = f.Double("radius", robot.radius);
  robot.wheel_diameter = f.Double("wheel_diameter", robot.wheel_diameter);
  robot.axle_length = f.Double("axle_length", robot.axle_length);
  robot.encoder_resolution = f.Int("encoder_resolution", robot.encoder_resolution);
  robot.gear_ratio = f.Double("gear_ratio", robot.gear_ratio);
  robot.max_linear_speed = f.Double("max_linear_speed", robot.max_linear_speed);
  robot.max_angular_speed = f.Double("max_angular_speed", robot.max_angular_speed);
  robot.max_linear_accel = f.Double("max_linear_accel", robot.max_linear_accel);
  robot.max_angular_accel = f.Double("max_angular_accel", robot.max_angular_accel);
  f.Finish();
  for (const char* key : {"radius", "wheel_diameter", "axle_length", "gear_ratio", "max_linear_speed",
                          "max_angular_speed", "max_linear_accel", "max_angular_accel"}) {
    if (node[key]) RequirePositive(f, node, key, node[key].as<double>());
  }
  if (robot.encoder_resolution < 1) f.Fail(node["encoder_resolution"], "encoder_resolution", "must be >= 1");
}

void ParseSensors(const YAML::Node& node, const std::string& file, World& world) {
  world.rgbd = DefaultRgbdCamera();
  world.mono = DefaultMonoCamera();
  if (!node) return;
  YamlFields f(node, "sensors", file);
  ParseLaser(f.Optional("laser"), file, world.laser);
  ParseCamera(f.Optional("rgbd"), "sensors.rgbd", file, true, world.rgbd);
  ParseCamera(f.Optional("mono"), "sensors.mono", file, false, world.mono);
  f.Finish();
}

}  // namespace semnav::sim::internal
