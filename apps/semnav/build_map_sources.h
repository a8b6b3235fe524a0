#pragma once

// Frame sources of `semnav build-map`: each walks a dataset's camera frames, gets their detections
// and poses, feeds the MapBuilder, and builds the occupancy grid of the bundle.

#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/objects/map_builder.h"
#include "semnav/sim/dataset.h"

namespace semnav::cli {

struct BuildMapArgs {
  std::string dataset;
  std::string out;
  std::string projection = "rgbd";
  std::string detections = "sim";
  std::string poses = "ground-truth";
  std::string fusion = "semnav";
  std::string plotting_rules;  // seed002 | semnav; empty: semnav for --fusion semnav, seed002 for naive
  std::string camera;
  double min_score = 0.0;
  int threads = 0;
  int every = 1;  // use every Nth camera frame (1: all): a shorter run, e.g. for tests under ASan
};

struct SourceResult {
  msg::OccupancyGrid grid;
  int frames_without_depth = 0;  // RGB-D frames skipped: no depth image and no detections
};

// Dispatches on the dataset type. Throws SemnavError on bad input.
SourceResult RunSource(const BuildMapArgs& args, objects::MapBuilder& builder);

// The robot's rotation rate at camera frame `i` from the wheel odometry (central difference over the
// neighbouring frames): what the robot itself knows about its motion blur (CameraView::angular_speed).
double OdometryAngularSpeed(const std::vector<sim::DatasetFrame>& frames, std::size_t i);

template <typename T>
T OrThrowValue(Result<T> r) {
  if (!r.ok()) throw SemnavError(r.error());
  return std::move(r).value();
}

}  // namespace semnav::cli
