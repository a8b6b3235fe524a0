#include "semnav/perception/testing/shared_models.h"

#include <fstream>
#include <sstream>

#include "semnav/core/testing/shared_data.h"

namespace semnav::perception::testing {

const std::vector<std::string>& SharedModelNames() {
  static const std::vector<std::string> names = {
      "yolo-fastest-1.1", "yolo-fastest-1.1-xl", "yolo-fastest-1.1-body", "mobilenetv2-yolov3-nano-coco",
      "mobilenetv2-yolo-fastest-voc", "fastestdet", "yolo-fastestv2", "nanodet-m-320", "nanodet-m-416",
      "nanodet-m-416-int8", "yolox-nano"};
  return names;
}

namespace {

std::filesystem::path Reroot(const std::filesystem::path& p, const std::filesystem::path& shared) {
  if (p.empty() || std::filesystem::exists(p)) return p;
  const std::string s = p.generic_string();
  const auto at = s.find("shared/models/");
  return at == std::string::npos ? p : shared / "models" / s.substr(at + 14);
}

}  // namespace

ModelCard LoadSharedModelCard(const std::filesystem::path& shared, const std::string& name) {
  auto card = LoadModelCard(semnav::testing::SourceDir() / "models" / (name + ".yaml"));
  if (!card.ok()) throw SemnavError(card.error());
  card->model = Reroot(card->model, shared);
  card->config = Reroot(card->config, shared);
  card->class_names = Reroot(card->class_names, shared);
  return *card;
}

std::vector<LabelBox> ReadYoloLabels(const std::filesystem::path& file, int w, int h) {
  std::vector<LabelBox> boxes;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream f(line);
    LabelBox b;
    float cx = 0, cy = 0, bw = 0, bh = 0;
    if (!(f >> b.class_id >> cx >> cy >> bw >> bh)) continue;
    b.width = bw * static_cast<float>(w);
    b.height = bh * static_cast<float>(h);
    b.x = cx * static_cast<float>(w) - 0.5F * b.width;
    b.y = cy * static_cast<float>(h) - 0.5F * b.height;
    boxes.push_back(b);
  }
  return boxes;
}

}  // namespace semnav::perception::testing
