#pragma once

// Detections -> object map in one place: one projector (chosen by mode) turns each frame's
// detections into world observations, one fusion backend (chosen by name) fuses them. What
// `semnav build-map` and the benchmarks run per camera frame.

#include <memory>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/objects/fusion.h"
#include "semnav/projection/box_cloud.h"
#include "semnav/projection/depth_lookup.h"
#include "semnav/projection/floor_ray.h"

namespace semnav::objects {

enum class ProjectionMode { kRgbdLookup, kRgbdCloud, kMonoFloorRay };
// "rgbd", "rgbd-cloud", "mono".
Result<ProjectionMode> ParseProjectionMode(const std::string& text);
const char* ProjectionModeName(ProjectionMode mode);
// "seed002", "semnav" (projection/floor_ray.h).
Result<projection::PlottingRules> ParsePlottingRules(const std::string& text);

struct MapBuilderOptions {
  ProjectionMode projection = ProjectionMode::kRgbdLookup;
  std::string fusion = "semnav";
  projection::DepthLookupOptions depth_lookup;
  projection::BoxCloudOptions box_cloud;
  projection::FloorRayOptions floor_ray;
  FusionOptions fusion_options;
  // Detections scoring below this are ignored (the detector's own threshold applies first).
  double min_score = 0.0;
  // Classes never mapped (people move; door plates are handled by navigation).
  std::vector<std::string> ignored_classes = {"person", "door plate"};
};

// Sets the fusion's visibility model to what the chosen projector can observe (seed 002's plotting
// rules for monocular, the camera's depth range for RGB-D).
void AlignVisibilityWithProjection(MapBuilderOptions& options);

struct MapBuilderStats {
  int frames = 0;
  int detections = 0;
  int observations = 0;  // detections that produced a world point
};

class MapBuilder {
 public:
  static Result<std::unique_ptr<MapBuilder>> Create(const MapBuilderOptions& options);

  // One camera frame. `depth` is required for the RGB-D modes (a frame without it projects nothing);
  // `grid` (may be null) is used for occlusion reasoning.
  void AddFrame(const std::vector<msg::Detection2D>& detections, const projection::CameraView& view,
                const msg::DepthImage* depth, const msg::OccupancyGrid* grid);
  std::vector<projection::ObjectObservation> Project(const std::vector<msg::Detection2D>& detections,
                                                     const projection::CameraView& view,
                                                     const msg::DepthImage* depth) const;
  std::vector<MappedObject> Objects() const { return fusion_->Objects(); }
  const MapBuilderStats& stats() const { return stats_; }

 private:
  MapBuilder(const MapBuilderOptions& options, std::unique_ptr<FusionBackend> fusion);
  bool Ignored(const msg::Detection2D& detection) const;

  MapBuilderOptions options_;
  std::unique_ptr<FusionBackend> fusion_;
  projection::DepthLookupProjector lookup_;
  projection::BoxCloudProjector cloud_;
  projection::FloorRayProjector ray_;
  MapBuilderStats stats_;
};

}  // namespace semnav::objects
