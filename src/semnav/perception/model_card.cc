#include "semnav/perception/model_card.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>

#include "semnav/perception/decoder_registry.h"

namespace semnav::perception {
namespace {

namespace fs = std::filesystem;

// Reads one card; every accessor throws SemnavError naming file, line and key, so the field table
// below stays one line per key. LoadModelCard turns the exception back into a Result.
class CardReader {
 public:
  explicit CardReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key, const std::string& what) const {
    Error e = MakeError(ErrorCode::kParseError, what).WithFile(file_.string()).WithField(key);
    if (node.IsDefined()) e.line = node.Mark().line + 1;
    throw SemnavError(std::move(e));
  }

  template <typename T>
  T As(const YAML::Node& node, const std::string& key, const char* what) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      Fail(node, key, std::string("expected ") + what);
    }
  }

  fs::path Path(const YAML::Node& node, const std::string& key) const {
    const fs::path p(As<std::string>(node, key, "a file path"));
    return p.is_absolute() ? p : (file_.parent_path() / p).lexically_normal();
  }

  std::array<double, 3> Triple(const YAML::Node& node, const std::string& key) const {
    const auto v = As<std::vector<double>>(node, key, "a list of 3 numbers");
    if (v.size() != 3) Fail(node, key, fmt::format("expected 3 numbers, got {}", v.size()));
    return {v[0], v[1], v[2]};
  }

  template <typename Enum>
  Enum Choice(const YAML::Node& node, const std::string& key, const std::map<std::string, Enum>& choices) const {
    const auto s = As<std::string>(node, key, "a word");
    const auto it = choices.find(s);
    if (it != choices.end()) return it->second;
    std::string all;
    for (const auto& [name, value] : choices) all += (all.empty() ? "" : ", ") + name;
    Fail(node, key, fmt::format("'{}' is not one of: {}", s, all));
  }

  const fs::path& file() const { return file_; }

 private:
  fs::path file_;
};

using FieldSetter = std::function<void(const CardReader&, const YAML::Node&, const std::string&, ModelCard&)>;

const std::map<std::string, FieldSetter>& FieldTable() {
  using R = const CardReader&;
  using N = const YAML::Node&;
  using K = const std::string&;
  static const std::map<std::string, FieldSetter> table = {
      {"name", [](R r, N n, K k, ModelCard& c) { c.name = r.As<std::string>(n, k, "text"); }},
      {"layout", [](R r, N n, K k, ModelCard& c) { c.layout = r.As<std::string>(n, k, "a layout name"); }},
      {"model", [](R r, N n, K k, ModelCard& c) { c.model = r.Path(n, k); }},
      {"config", [](R r, N n, K k, ModelCard& c) { c.config = r.Path(n, k); }},
      {"class_names", [](R r, N n, K k, ModelCard& c) { c.class_names = r.Path(n, k); }},
      {"input_width", [](R r, N n, K k, ModelCard& c) { c.input_width = r.As<int>(n, k, "an integer"); }},
      {"input_height", [](R r, N n, K k, ModelCard& c) { c.input_height = r.As<int>(n, k, "an integer"); }},
      {"colour_order",
       [](R r, N n, K k, ModelCard& c) {
         c.colour_order = r.Choice<ColourOrder>(n, k, {{"bgr", ColourOrder::kBgr}, {"rgb", ColourOrder::kRgb}});
       }},
      {"scale", [](R r, N n, K k, ModelCard& c) { c.scale = r.As<double>(n, k, "a number"); }},
      {"mean", [](R r, N n, K k, ModelCard& c) { c.mean = r.Triple(n, k); }},
      {"std", [](R r, N n, K k, ModelCard& c) { c.std = r.Triple(n, k); }},
      {"resize",
       [](R r, N n, K k, ModelCard& c) {
         c.resize = r.Choice<ResizeMode>(n, k,
                                         {{"stretch", ResizeMode::kStretch},
                                          {"letterbox_top_left", ResizeMode::kLetterboxTopLeft},
                                          {"letterbox_centre", ResizeMode::kLetterboxCentre}});
       }},
      {"interpolation",
       [](R r, N n, K k, ModelCard& c) {
         c.interpolation =
             r.Choice<Interpolation>(n, k, {{"linear", Interpolation::kLinear}, {"area", Interpolation::kArea}});
       }},
      {"pad_value", [](R r, N n, K k, ModelCard& c) { c.pad_value = r.As<double>(n, k, "a number"); }},
      {"score_threshold", [](R r, N n, K k, ModelCard& c) { c.score_threshold = r.As<float>(n, k, "a number"); }},
      {"nms_threshold", [](R r, N n, K k, ModelCard& c) { c.nms_threshold = r.As<float>(n, k, "a number"); }},
      {"class_agnostic_nms",
       [](R r, N n, K k, ModelCard& c) { c.class_agnostic_nms = r.As<bool>(n, k, "true or false"); }},
      {"rename",
       [](R r, N n, K k, ModelCard& c) {
         c.rename = r.As<std::map<std::string, std::string>>(n, k, "a map of name: new name");
       }},
      {"strides", [](R r, N n, K k, ModelCard& c) { c.strides = r.As<std::vector<int>>(n, k, "a list of integers"); }},
      {"anchors",
       [](R r, N n, K k, ModelCard& c) {
         const auto v = r.As<std::vector<std::vector<std::vector<float>>>>(n, k, "per stride, a list of [w, h]");
         c.anchors.clear();
         for (const auto& level : v) {
           auto& out = c.anchors.emplace_back();
           for (const auto& wh : level) {
             if (wh.size() != 2) r.Fail(n, k, "each anchor is [w, h]");
             out.push_back({wh[0], wh[1]});
           }
         }
       }},
      {"dfl_bins", [](R r, N n, K k, ModelCard& c) { c.dfl_bins = r.As<int>(n, k, "an integer"); }},
  };
  return table;
}

ModelCard ParseCard(const CardReader& reader, const YAML::Node& root) {
  if (!root.IsMap()) reader.Fail(root, "", "a model card must be a YAML map of key: value");
  ModelCard card;
  card.card_path = reader.file();
  const auto& table = FieldTable();
  for (const auto& item : root) {
    const auto key = item.first.as<std::string>();
    const auto it = table.find(key);
    if (it == table.end()) reader.Fail(item.first, key, "unknown key in model card");
    it->second(reader, item.second, key, card);
  }
  for (const char* required : {"layout", "model", "class_names", "input_width", "input_height"}) {
    if (!root[required]) {
      throw SemnavError(MakeError(ErrorCode::kParseError, "missing required key")
                            .WithFile(reader.file().string())
                            .WithField(required));
    }
  }
  if (FindLayout(card.layout) == nullptr) {
    reader.Fail(root["layout"], "layout",
                fmt::format("unknown layout '{}' (known: {})", card.layout, fmt::join(LayoutNames(), ", ")));
  }
  return card;
}

}  // namespace

const char* ResizeModeName(ResizeMode mode) {
  switch (mode) {
    case ResizeMode::kStretch: return "stretch";
    case ResizeMode::kLetterboxTopLeft: return "letterbox_top_left";
    case ResizeMode::kLetterboxCentre: return "letterbox_centre";
  }
  return "?";
}

Status ModelCard::Validate() const {
  auto fail = [this](const char* field, const std::string& what) -> Status {
    return MakeError(ErrorCode::kInvalidArgument, what).WithFile(card_path.string()).WithField(field);
  };
  if (input_width <= 0 || input_height <= 0) return fail("input_width", "input size must be > 0");
  if (!(scale > 0.0)) return fail("scale", "must be > 0");
  for (double s : std) {
    if (!(s > 0.0)) return fail("std", "every std must be > 0");
  }
  if (!(score_threshold >= 0.0F && score_threshold <= 1.0F)) return fail("score_threshold", "must be in [0, 1]");
  if (!(nms_threshold > 0.0F && nms_threshold <= 1.0F)) return fail("nms_threshold", "must be in (0, 1]");
  if (dfl_bins < 0) return fail("dfl_bins", "must be >= 0");
  for (int s : strides) {
    if (s <= 0) return fail("strides", "every stride must be > 0");
  }
  if (model.empty()) return fail("model", "no model file");
  if (class_names.empty()) return fail("class_names", "no class-name file");
  return Status::Ok();
}

Result<ModelCard> LoadModelCard(const std::filesystem::path& card_path) {
  if (!fs::is_regular_file(card_path)) {
    return MakeError(ErrorCode::kNotFound, "model card not found").WithFile(card_path.string());
  }
  const CardReader reader(card_path);
  try {
    const YAML::Node root = YAML::LoadFile(card_path.string());
    ModelCard card = ParseCard(reader, root);
    if (Status s = card.Validate(); !s.ok()) return s.error();
    return card;
  } catch (const YAML::Exception& e) {
    return MakeError(ErrorCode::kParseError, e.msg).WithFile(card_path.string()).WithLine(e.mark.line + 1);
  } catch (const SemnavError& e) {
    return e.error();
  }
}

}  // namespace semnav::perception
