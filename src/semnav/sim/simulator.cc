#include "semnav/sim/simulator.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <random>

#include "semnav/sim/dataset_writer.h"
#include "semnav/sim/scene.h"

namespace semnav::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// A periodic sensor on the integer-nanosecond clock.
struct Schedule {
  std::int64_t period_ns;
  std::int64_t next_ns = 0;
  bool Due(std::int64_t now_ns) {
    if (now_ns < next_ns) return false;
    next_ns += period_ns;
    return true;
  }
};

std::int64_t PeriodNs(double rate) { return std::llround(1e9 / rate); }

// Independent random streams per subsystem, so that e.g. --no-images (no depth noise drawn) leaves
// the laser, motion and detections unchanged.
std::mt19937_64 Stream(std::uint64_t seed, std::uint64_t salt) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(salt)};
  return std::mt19937_64(seq);
}

Status PrepareOutput(const std::filesystem::path& out_dir) {
  std::error_code ec;
  if (std::filesystem::exists(out_dir, ec)) {
    if (!std::filesystem::is_directory(out_dir, ec)) {
      return MakeError(ErrorCode::kInvalidArgument, "exists and is not a folder").WithFile(out_dir.string());
    }
    const bool empty = std::filesystem::is_empty(out_dir, ec);
    if (!empty && !std::filesystem::exists(out_dir / "dataset.json", ec)) {
      return MakeError(ErrorCode::kInvalidArgument, "exists, is not empty and is not a semnav dataset; not replacing it")
          .WithFile(out_dir.string());
    }
  }
  return Status::Ok();
}

struct CameraRig {
  std::string name;
  const CameraSpec* spec;
  PinholeCamera camera;
  Schedule schedule;
  bool depth;
  RenderOutput render;  // one per camera: buffers keep their size between frames
  // The detector's random stream, one per camera: a change to one camera (mount, rate) leaves the
  // other camera's detections as they were.
  std::mt19937_64 detect_rng;
};

nlohmann::json SummaryJson(const SimulationSummary& s, const SimulatorOptions& o) {
  return {{"seed", o.seed}, {"simulated_seconds", s.simulated_seconds}, {"distance_m", s.distance_m},
          {"route_completed", s.route_completed}, {"scans", s.scans}, {"odometry_messages", s.odometry_messages},
          {"rgbd_frames", s.rgbd_frames}, {"mono_frames", s.mono_frames}, {"detections", s.detections},
          {"final_odometry_error_m", s.final_odometry_error_m}, {"images", o.write_images}, {"rgb", o.write_images && o.write_rgb},
          {"depth_only_with_detections", o.depth_only_with_detections}};
}

}  // namespace

Status SimulatorOptions::Validate() const {
  if (!(step > 0.0 && step <= 0.1)) return MakeError(ErrorCode::kInvalidArgument, "step must be in (0, 0.1] s");
  if (!(odometry_rate > 0.0 && duration >= 0.0 && max_duration > 0.0 && render_far > 1.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "rates and durations must be positive (duration >= 0)");
  }
  if (route && route->waypoints.size() < 2) return MakeError(ErrorCode::kInvalidArgument, "a route needs >= 2 waypoints");
  for (const Status& s : {encoders.Validate(), follower.Validate(), laser.Validate(), depth.Validate(), detector.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<SimulationSummary> Simulate(const World& world, const std::string& world_yaml, const SimulatorOptions& options,
                                   const std::filesystem::path& out_dir, const ProgressCallback& progress) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  if (Status s = PrepareOutput(out_dir); !s.ok()) return s.error();
  const Clock::time_point start = Clock::now();
  const Route route = options.route ? *options.route : Route{world.route, world.start_yaw};
  if (route.waypoints.size() < 2) return MakeError(ErrorCode::kInvalidArgument, "the route needs >= 2 waypoints");
  const SimulatedDetector detector = SimulatedDetector::Create(options.detector).ValueOrThrow();
  const Scene scene(world);
  std::vector<CameraRig> rigs;
  for (auto [name, spec, wanted, depth, salt] : {std::tuple{"rgbd", &world.rgbd, options.rgbd, true, 4},
                                                 std::tuple{"mono", &world.mono, options.mono, false, 5}}) {
    if (!wanted || !spec->enabled) continue;
    Result<PinholeCamera> camera = PinholeCamera::Create(spec->intrinsics);
    if (!camera.ok()) {
      Error error = camera.error();
      error.field = std::string("sensors.") + name;
      return error;
    }
    rigs.push_back({name, spec, *camera, {PeriodNs(spec->rate)}, depth, {}, Stream(options.seed, salt)});
  }
  const std::filesystem::path staging =
      out_dir.parent_path() / fmt::format(".{}.partial-{}", out_dir.filename().string(), ::getpid());
  std::error_code ec;
  std::filesystem::remove_all(staging, ec);
  DatasetWriter writer(staging, world, world_yaml);
  const RobotSpec& robot = world.robot;
  writer.AddParams({{"robot_frontlaser_offset", fmt::format("{:.6f}", world.laser.T_base_laser.translation().x())},
                    {"laser_front_laser_fov", fmt::format("{:.6f}", world.laser.fov * 180.0 / kPi)},
                    {"laser_front_laser_resolution", fmt::format("{:.6f}", world.laser.fov * 180.0 / kPi / (world.laser.beams - 1))},
                    {"laser_front_laser_maxrange", fmt::format("{:.3f}", world.laser.max_range)},
                    {"robot_wheel_diameter", fmt::format("{}", robot.wheel_diameter)},
                    {"robot_axle_length", fmt::format("{}", robot.axle_length)},
                    {"robot_encoder_resolution", fmt::format("{}", robot.encoder_resolution)},
                    {"robot_gear_ratio", fmt::format("{}", robot.gear_ratio)}});
  std::mt19937_64 motion_rng = Stream(options.seed, 1), laser_rng = Stream(options.seed, 2),
                  depth_rng = Stream(options.seed, 3);
  RouteFollower follower(robot, options.follower, route.waypoints);
  WheelEncoders encoders(robot, options.encoders);
  Pose2 truth(route.waypoints.front(), route.start_yaw);
  slam::WheelOdometry odometry(NominalOdometry(robot), truth);  // T_map_odom = identity at the start
  const auto update_odometry = [&](Time stamp) {
    msg::WheelTicks ticks;
    ticks.header.stamp = stamp;
    ticks.left = encoders.left();
    ticks.right = encoders.right();
    odometry.Update(ticks);
  };
  update_odometry(Time::FromSeconds(options.start_time));
  Twist twist;
  Schedule odom_schedule{PeriodNs(options.odometry_rate)}, laser_schedule{PeriodNs(world.laser.rate)};
  const std::int64_t step_ns = std::llround(options.step * 1e9);
  const double end = options.duration > 0.0 ? options.duration : options.max_duration;
  SimulationSummary summary;
  std::size_t reported_waypoint = 0;
  for (std::int64_t now_ns = 0;; now_ns += step_ns) {
    const double now_s = static_cast<double>(now_ns) * 1e-9;
    const Time stamp = Time::FromNanoseconds(std::llround(options.start_time * 1e9) + now_ns);
    const bool finished = follower.done() && std::abs(twist.v) < 1e-6 && std::abs(twist.w) < 1e-6;
    if (finished || now_s > end) {
      summary.route_completed = follower.done();
      summary.simulated_seconds = now_s;
      break;
    }
    if (odom_schedule.Due(now_ns)) {
      writer.AddOdometry(stamp, odometry.pose(), twist.v, twist.w, encoders.left(), encoders.right(), truth);
      ++summary.odometry_messages;
    }
    if (laser_schedule.Due(now_ns)) {
      const Clock::time_point t0 = Clock::now();
      writer.AddScan(SimulateLaserScan(scene, world.laser, options.laser, truth, stamp, laser_rng), odometry.pose());
      ++summary.scans;
      summary.laser_seconds += Seconds(t0);
    }
    for (CameraRig& rig : rigs) {
      if (!rig.schedule.Due(now_ns)) continue;
      Clock::time_point t0 = Clock::now();
      CameraFrame frame;
      frame.stamp = stamp;
      frame.T_world_base = truth;
      frame.odometry = odometry.pose();
      frame.T_world_camera = Pose3::FromPose2(truth) * rig.spec->T_base_camera;
      frame.angular_speed = twist.w;
      RenderOutput& render = rig.render;
      const bool colour = options.write_images && options.write_rgb;
      scene.Render(rig.camera, frame.T_world_camera, colour, options.render_far, render);
      summary.render_seconds += Seconds(t0);
      t0 = Clock::now();
      // The detector reads the ideal render (ids), never the depth noise, so drawing the noise after
      // it changes nothing and lets frames whose depth is not written skip it.
      frame.detections = detector.Detect(scene, rig.camera, frame.T_world_camera, render, twist.w, stamp, rig.detect_rng);
      summary.detections += static_cast<int>(frame.detections.size());
      summary.detect_seconds += Seconds(t0);
      t0 = Clock::now();
      const bool write_depth = rig.depth && options.write_images &&
                               (!options.depth_only_with_detections || !frame.detections.empty());
      if (write_depth) {
        ApplyDepthNoise(options.depth, rig.spec->min_depth, rig.spec->max_depth, render.depth, depth_rng);
        frame.depth_m = &render.depth;
      }
      if (colour) frame.bgr = &render.bgr;
      if (Status s = writer.AddFrame(rig.name, *rig.spec, frame); !s.ok()) {
        std::filesystem::remove_all(staging, ec);
        return s.error();
      }
      summary.write_seconds += Seconds(t0);
      ++(rig.depth ? summary.rgbd_frames : summary.mono_frames);
    }
    const Clock::time_point t0 = Clock::now();
    twist = follower.Step(truth, twist, options.step);
    const Pose2 next = IntegrateTwist(truth, twist, options.step);
    summary.distance_m += (next.translation() - truth.translation()).norm();
    truth = next;
    encoders.Advance(twist, options.step, motion_rng);
    update_odometry(stamp);
    summary.motion_seconds += Seconds(t0);
    if (progress && follower.next_waypoint() != reported_waypoint) {
      reported_waypoint = follower.next_waypoint();
      progress(static_cast<double>(reported_waypoint) / route.waypoints.size(), summary);
    }
  }
  summary.final_odometry_error_m = (odometry.pose().translation() - truth.translation()).norm();
  const Clock::time_point t0 = Clock::now();
  Status finished = writer.Finish(SummaryJson(summary, options));
  if (finished.ok()) {
    std::filesystem::remove_all(out_dir, ec);
    std::filesystem::rename(staging, out_dir, ec);
    if (ec) finished = MakeError(ErrorCode::kIoError, "cannot move the dataset into place: " + ec.message()).WithFile(out_dir.string());
  }
  if (!finished.ok()) {
    std::filesystem::remove_all(staging, ec);
    return finished.error();
  }
  summary.write_seconds += Seconds(t0);
  summary.total_seconds = Seconds(start);
  return summary;
}

}  // namespace semnav::sim
