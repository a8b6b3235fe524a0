#pragma once

// The stages of `semnav demo` on the built-in world: simulate -> SLAM -> detections (simulated
// detector) -> projection + fusion -> semantic map bundle -> commands -> drive -> report. Each stage
// is a function of the previous stages' results so the report can say what each cost.

#include <filesystem>
#include <string>
#include <vector>

#include "semnav/core/pose2.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/nav/navigator.h"
#include "semnav/nav/rooms.h"
#include "semnav/nav/rooms_json.h"
#include "semnav/objects/evaluation.h"
#include "semnav/objects/mapped_object.h"
#include "semnav/sim/dataset.h"
#include "semnav/sim/scene.h"
#include "semnav/slam/likelihood_field.h"
#include "semnav/sim/world.h"

namespace semnav::cli::demo {

struct TrajectoryErrors {
  double mean_m = 0.0;
  double rms_m = 0.0;
  double max_m = 0.0;
  double final_m = 0.0;
  double mean_yaw_deg = 0.0;
};

struct SlamStage {
  std::vector<Time> stamps;          // one per scan
  std::vector<Pose2> T_map_base;     // SLAM, one per scan
  std::vector<Pose2> T_odom_base;    // raw odometry, one per scan
  grid::OccupancyGrid map{grid::OccupancyGridOptions{}};
  TrajectoryErrors slam_errors;      // against the simulator's ground truth
  TrajectoryErrors odometry_errors;  // raw wheel odometry against ground truth
  Pose2 T_world_map;                 // anchors the SLAM map frame on the first ground-truth pose
  Pose2 final_truth;                 // ground truth at the last scan (world frame)
  int integrated_scans = 0;
};

// Runs the default SLAM mode on the dataset's CARMEN log and scores it against ground truth.
SlamStage RunSlamStage(const sim::Dataset& dataset);

struct MappingStage {
  std::vector<objects::MappedObject> objects;
  nav::RoomsFile rooms;
  std::vector<nav::PlateRejection> rejected_plates;
  int frames = 0;
  int detections = 0;
  int observations = 0;
};

// Projects the RGB-D camera's simulated detections with SLAM poses and fuses them (semnav fusion);
// door-plate readings are fused against the building's room-number table.
MappingStage RunMappingStage(const sim::Dataset& dataset, const sim::World& world, const SlamStage& slam);

// Ground-truth objects of the dataset as map-frame MappedObjects (map frame = SLAM map frame).
std::vector<objects::MappedObject> GroundTruthInMapFrame(const sim::Dataset& dataset, const Pose2& T_world_map);

struct DriveOutcome {
  bool arrived = false;
  double final_distance_m = 0.0;      // the robot's localised estimate to the goal at the end (map frame)
  double localisation_error_m = 0.0;  // |T_world_map * estimate - truth| at the end
  Pose2 final_truth;                  // where the robot really ended (world frame)
  double min_clearance_m = 0.0;       // nearest obstacle seen along the drive (true world, from the centre)
  double seconds = 0.0;               // simulated driving time
};

// What driving needs, built once for all commands.
struct DriveContext {
  const sim::World* world = nullptr;
  const sim::Scene* scene = nullptr;          // the true world, for laser scans and clearance
  const slam::LikelihoodField* field = nullptr;  // of the SLAM map, for localisation
  Pose2 T_world_map;
};

// Drives the simulated robot along `path` (map frame) as a real one would: the follower steers by
// the robot's pose estimate in the SLAM map (dead reckoning corrected by matching a simulated laser
// scan of the true world against the map at the laser's rate), while the true pose moves in the
// world. So local map distortions (SLAM error) move the robot with the map, as they would a robot
// localising in that map, and what it passes close to in reality is measured.
DriveOutcome DrivePath(const DriveContext& context, const Pose2& true_start, const Pose2& estimated_start,
                       const nav::Path& path, std::uint64_t seed);

}  // namespace semnav::cli::demo
