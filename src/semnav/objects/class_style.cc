#include "semnav/objects/class_style.h"

#include <functional>
#include <map>

namespace semnav::objects {

cv::Scalar ClassColor(const std::string& class_name) {
  // Distinct, saturated colours that read on black, white and grey (none is grey itself).
  static const std::map<std::string, cv::Scalar> kPalette = {
      {"chair", {40, 40, 220}},       {"couch", {180, 60, 160}},     {"tv", {220, 120, 20}},
      {"dining table", {30, 140, 230}}, {"bed", {150, 90, 40}},        {"bottle", {60, 180, 60}},
      {"cup", {200, 200, 0}},         {"keyboard", {0, 200, 255}},   {"laptop", {255, 80, 180}},
      {"potted plant", {20, 120, 20}}, {"book", {120, 40, 200}},      {"person", {0, 90, 255}},
      {"refrigerator", {160, 160, 40}}, {"toilet", {200, 100, 100}},  {"sink", {100, 200, 200}},
      {"mouse", {80, 80, 160}},       {"door", {0, 70, 140}},        {"backpack", {140, 0, 90}},
  };
  const auto it = kPalette.find(class_name);
  if (it != kPalette.end()) return it->second;
  const std::size_t h = std::hash<std::string>{}(class_name);
  return {static_cast<double>(40 + h % 180), static_cast<double>(40 + (h / 180) % 180),
          static_cast<double>(40 + (h / 32400) % 180)};
}

}  // namespace semnav::objects
