#pragma once

// Test helpers for the detectors on ../shared/models.

#include <filesystem>
#include <string>
#include <vector>

#include "semnav/perception/model_card.h"

namespace semnav::perception::testing {

// The eleven shared model folders, each with a card models/<folder>.yaml.
const std::vector<std::string>& SharedModelNames();

// Loads models/<name>.yaml. Its paths point at ../shared/models; where `shared` is elsewhere
// ($SEMNAV_SHARED_DIR), they are re-rooted onto `shared`/models.
ModelCard LoadSharedModelCard(const std::filesystem::path& shared, const std::string& name);

// A YOLO label file (class cx cy w h, normalised) as pixel boxes of an image of size w x h.
struct LabelBox {
  int class_id = 0;
  float x = 0, y = 0, width = 0, height = 0;
};
std::vector<LabelBox> ReadYoloLabels(const std::filesystem::path& file, int image_width, int image_height);

}  // namespace semnav::perception::testing
