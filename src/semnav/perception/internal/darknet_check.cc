#include "semnav/perception/internal/darknet_check.h"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "semnav/core/atomic_file.h"

namespace semnav::perception::internal {
namespace {

struct Section {
  std::string type;
  int line = 0;
  std::map<std::string, std::string> values;
};

std::string Trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<Section> ParseSections(std::string_view text) {
  std::vector<Section> sections;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    line = Trim(line.substr(0, line.find_first_of("#;")));
    if (line.empty()) continue;
    if (line.front() == '[') {
      sections.push_back({Trim(line.substr(1, line.find(']') - 1)), number, {}});
    } else if (const auto eq = line.find('='); eq != std::string::npos && !sections.empty()) {
      sections.back().values[Trim(line.substr(0, eq))] = Trim(line.substr(eq + 1));
    }
  }
  return sections;
}

int IntValue(const Section& s, const std::string& key, int fallback) {
  const auto it = s.values.find(key);
  return it == s.values.end() ? fallback : std::stoi(it->second);
}

}  // namespace

std::int64_t DarknetHeaderBytes(std::int32_t major, std::int32_t minor) {
  // darknet parser.c load_weights_upto: `seen` is a size_t from version 0.2 on, an int before.
  return 12 + (((major * 10 + minor) >= 2 && major < 1000 && minor < 1000) ? 8 : 4);
}

Result<std::optional<std::int64_t>> DarknetParameterCount(std::string_view cfg_text, std::string_view cfg_name) {
  const std::vector<Section> sections = ParseSections(cfg_text);
  if (sections.empty() || (sections[0].type != "net" && sections[0].type != "network")) {
    return MakeError(ErrorCode::kParseError, "not a darknet cfg: it must start with a [net] section")
        .WithFile(std::string(cfg_name));
  }
  std::vector<int> channels;  // output channels of each layer
  int input_channels = IntValue(sections[0], "channels", 3);
  std::int64_t params = 0;
  try {
    for (size_t i = 1; i < sections.size(); ++i) {
      const Section& s = sections[i];
      const int in = channels.empty() ? input_channels : channels.back();
      int out = in;
      if (s.type == "convolutional") {
        const int filters = IntValue(s, "filters", 1);
        const int size = IntValue(s, "size", 1);
        const int groups = IntValue(s, "groups", 1);
        params += filters * (IntValue(s, "batch_normalize", 0) != 0 ? 4 : 1);
        params += static_cast<std::int64_t>(filters) * (in / groups) * size * size;
        out = filters;
      } else if (s.type == "route") {
        out = 0;
        std::stringstream layers(s.values.count("layers") ? s.values.at("layers") : "");
        for (std::string item; std::getline(layers, item, ',');) {
          int index = std::stoi(item);
          if (index < 0) index += static_cast<int>(channels.size());
          if (index < 0 || index >= static_cast<int>(channels.size())) {
            return MakeError(ErrorCode::kParseError, "route refers to a layer that does not exist")
                .WithFile(std::string(cfg_name)).WithLine(s.line);
          }
          out += channels[static_cast<size_t>(index)];
        }
        out /= IntValue(s, "groups", 1);
      } else if (s.type == "reorg") {
        const int stride = IntValue(s, "stride", 2);
        out = in * stride * stride;
      } else if (s.type != "shortcut" && s.type != "maxpool" && s.type != "avgpool" && s.type != "dropout" &&
                 s.type != "upsample" && s.type != "yolo" && s.type != "region" && s.type != "scale_channels" &&
                 s.type != "softmax") {
        return std::optional<std::int64_t>();  // unknown layer type: cannot count
      }
      channels.push_back(out);
    }
  } catch (const std::exception&) {
    return MakeError(ErrorCode::kParseError, "a number in the cfg cannot be read").WithFile(std::string(cfg_name));
  }
  return std::optional<std::int64_t>(params);
}

Status CheckDarknetWeights(const std::filesystem::path& cfg, const std::filesystem::path& weights) {
  Result<std::string> text = ReadFile(cfg);
  if (!text.ok()) return text.error();
  auto count = DarknetParameterCount(*text, cfg.string());
  if (!count.ok()) return count.error();
  if (!count->has_value()) return Status::Ok();
  std::ifstream in(weights, std::ios::binary);
  std::int32_t version[3] = {0, 0, 0};
  in.read(reinterpret_cast<char*>(version), sizeof(version));
  if (!in) return MakeError(ErrorCode::kParseError, "darknet weights file is too short").WithFile(weights.string());
  std::error_code ec;
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(weights, ec));
  const std::int64_t expected = DarknetHeaderBytes(version[0], version[1]) + 4 * **count;
  if (bytes != expected) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("weights do not match the cfg {}: the cfg needs {} parameters ({} bytes), the "
                                 "file has {} bytes; use the .cfg and .weights of the same model",
                                 cfg.filename().string(), **count, expected, bytes))
        .WithFile(weights.string());
  }
  return Status::Ok();
}

}  // namespace semnav::perception::internal
