#include "semnav/objects/map_builder.h"

#include <algorithm>

namespace semnav::objects {

Result<ProjectionMode> ParseProjectionMode(const std::string& text) {
  if (text == "rgbd") return ProjectionMode::kRgbdLookup;
  if (text == "rgbd-cloud") return ProjectionMode::kRgbdCloud;
  if (text == "mono") return ProjectionMode::kMonoFloorRay;
  return MakeError(ErrorCode::kInvalidArgument, "unknown projection '" + text + "' (known: rgbd, rgbd-cloud, mono)")
      .WithField("projection");
}

Result<projection::PlottingRules> ParsePlottingRules(const std::string& text) {
  if (text == "seed002") return projection::PlottingRules::kSeed002;
  if (text == "semnav") return projection::PlottingRules::kSemnav;
  return MakeError(ErrorCode::kInvalidArgument, "unknown plotting rules '" + text + "' (known: seed002, semnav)")
      .WithField("plotting_rules");
}

const char* ProjectionModeName(ProjectionMode mode) {
  switch (mode) {
    case ProjectionMode::kRgbdLookup: return "rgbd";
    case ProjectionMode::kRgbdCloud: return "rgbd-cloud";
    case ProjectionMode::kMonoFloorRay: return "mono";
  }
  return "?";
}

void AlignVisibilityWithProjection(MapBuilderOptions& options) {
  VisibilityOptions& v = options.fusion_options.semnav.visibility;
  if (options.projection == ProjectionMode::kMonoFloorRay) {
    v.use_floor_point = true;
    v.bottom_fraction = options.floor_ray.bottom_fraction;
    v.side_margin_px = options.floor_ray.side_margin_px;
    v.reference_width_px = options.floor_ray.reference_width_px;
  } else {
    v.use_floor_point = false;
    v.bottom_fraction = 1.0;
    v.side_margin_px = 0.0;
    v.reference_width_px = 0.0;
  }
}

Result<std::unique_ptr<MapBuilder>> MapBuilder::Create(const MapBuilderOptions& options) {
  for (const std::string& problem :
       {options.depth_lookup.Validate(), options.box_cloud.Validate(), options.floor_ray.Validate()}) {
    if (!problem.empty()) return MakeError(ErrorCode::kInvalidArgument, problem).WithField("projection");
  }
  auto fusion = CreateFusionBackend(options.fusion, options.fusion_options);
  if (!fusion) return fusion.error();
  return std::unique_ptr<MapBuilder>(new MapBuilder(options, std::move(fusion).ValueOrThrow()));
}

MapBuilder::MapBuilder(const MapBuilderOptions& options, std::unique_ptr<FusionBackend> fusion)
    : options_(options),
      fusion_(std::move(fusion)),
      lookup_(options.depth_lookup),
      cloud_(options.box_cloud),
      ray_(options.floor_ray) {}

bool MapBuilder::Ignored(const msg::Detection2D& detection) const {
  return detection.score < options_.min_score ||
         std::find(options_.ignored_classes.begin(), options_.ignored_classes.end(), detection.class_name) !=
             options_.ignored_classes.end();
}

std::vector<projection::ObjectObservation> MapBuilder::Project(const std::vector<msg::Detection2D>& detections,
                                                               const projection::CameraView& view,
                                                               const msg::DepthImage* depth) const {
  std::vector<projection::ObjectObservation> observations;
  for (const msg::Detection2D& detection : detections) {
    if (Ignored(detection)) continue;
    std::optional<projection::ObjectObservation> observation;
    switch (options_.projection) {
      case ProjectionMode::kRgbdLookup:
        if (depth != nullptr) observation = lookup_.Project(detection, *depth, view);
        break;
      case ProjectionMode::kRgbdCloud:
        if (depth != nullptr) observation = cloud_.Project(detection, *depth, view);
        break;
      case ProjectionMode::kMonoFloorRay:
        observation = ray_.Project(detection, view);
        break;
    }
    if (observation) observations.push_back(std::move(*observation));
  }
  return observations;
}

void MapBuilder::AddFrame(const std::vector<msg::Detection2D>& detections, const projection::CameraView& view,
                          const msg::DepthImage* depth, const msg::OccupancyGrid* grid) {
  FusionFrame frame{view, Project(detections, view, depth), depth, grid};
  ++stats_.frames;
  stats_.detections += static_cast<int>(detections.size());
  stats_.observations += static_cast<int>(frame.observations.size());
  fusion_->AddFrame(frame);
}

}  // namespace semnav::objects
