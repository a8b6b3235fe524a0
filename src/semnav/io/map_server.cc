#include "semnav/io/map_server.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/atomic_file.h"
#include "semnav/io/internal/pgm.h"

namespace semnav::io {
namespace {

constexpr std::array<const char*, 7> kKeys = {"image",           "resolution",  "origin", "negate",
                                              "occupied_thresh", "free_thresh", "mode"};

// Builds errors that point at a YAML node's line (yaml-cpp marks are 0-based).
class YamlErrors {
 public:
  explicit YamlErrors(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& field, const std::string& message) const {
    throw SemnavError(MakeError(ErrorCode::kParseError, message)
                          .WithFile(file_)
                          .WithLine(mark.line >= 0 ? mark.line + 1 : 1)
                          .WithField(field));
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

YAML::Node Required(const YAML::Node& root, const char* key, const YamlErrors& errors) {
  const YAML::Node node = root[key];
  if (!node || node.IsNull()) errors.Fail(root.Mark(), key, "missing (map_server requires it)");
  return node;
}

double AsDouble(const YAML::Node& node, const std::string& field, const YamlErrors& errors) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    errors.Fail(node.Mark(), field, fmt::format("'{}' is not a finite number", node.IsScalar() ? node.Scalar() : "?"));
  }
  return value;
}

bool AsNegate(const YAML::Node& node, const YamlErrors& errors) {
  int as_int = 0;
  bool as_bool = false;
  if (node.IsScalar() && YAML::convert<int>::decode(node, as_int)) return as_int != 0;  // map_server: int
  if (node.IsScalar() && YAML::convert<bool>::decode(node, as_bool)) return as_bool;    // nav2 also: bool
  errors.Fail(node.Mark(), "negate", fmt::format("'{}' is not 0 or 1", node.IsScalar() ? node.Scalar() : "?"));
}

MapMode AsMode(const YAML::Node& node, const YamlErrors& errors) {
  const std::string mode = node.IsScalar() ? node.Scalar() : "";
  if (mode == "trinary") return MapMode::kTrinary;
  if (mode == "scale") return MapMode::kScale;
  if (mode == "raw") return MapMode::kRaw;
  errors.Fail(node.Mark(), "mode", fmt::format("unknown mode '{}' (trinary, scale or raw)", mode));
}

void ParseOrigin(const YAML::Node& node, const YamlErrors& errors, MapServerMetadata* m) {
  if (!node.IsSequence() || node.size() != 3) errors.Fail(node.Mark(), "origin", "must be [x, y, yaw]");
  m->origin_x = AsDouble(node[0], "origin", errors);
  m->origin_y = AsDouble(node[1], "origin", errors);
  m->origin_yaw = AsDouble(node[2], "origin", errors);
}

void ValidateMetadata(const YAML::Node& root, const YamlErrors& errors, const MapServerMetadata& m) {
  if (!(m.resolution > 0.0)) {
    errors.Fail(root["resolution"].Mark(), "resolution", fmt::format("must be > 0 (got {})", m.resolution));
  }
  for (const auto& [key, value] : {std::pair{"occupied_thresh", m.occupied_thresh}, {"free_thresh", m.free_thresh}}) {
    if (value < 0.0 || value > 1.0) {
      errors.Fail(root[key].Mark(), key, fmt::format("must be in [0, 1] (got {})", value));
    }
  }
  if (m.free_thresh > m.occupied_thresh) {
    errors.Fail(root["free_thresh"].Mark(), "free_thresh",
                fmt::format("{} is above occupied_thresh {}", m.free_thresh, m.occupied_thresh));
  }
}

MapServerMetadata ParseMetadata(const YAML::Node& root, const std::filesystem::path& yaml_path,
                                const YamlErrors& errors) {
  if (!root.IsMap()) errors.Fail(root.Mark(), "", "expected a mapping of map_server fields");
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (std::none_of(kKeys.begin(), kKeys.end(), [&](const char* k) { return key == k; })) {
      errors.Fail(entry.first.Mark(), key, "unknown key");
    }
  }
  MapServerMetadata m;
  const YAML::Node image = Required(root, "image", errors);
  if (!image.IsScalar() || image.Scalar().empty()) errors.Fail(image.Mark(), "image", "must be a non-empty file name");
  m.image = image.Scalar();
  if (m.image.is_relative()) m.image = yaml_path.parent_path() / m.image;  // map_server: dirname(yaml)/image
  m.resolution = AsDouble(Required(root, "resolution", errors), "resolution", errors);
  ParseOrigin(Required(root, "origin", errors), errors, &m);
  m.negate = AsNegate(Required(root, "negate", errors), errors);
  m.occupied_thresh = AsDouble(Required(root, "occupied_thresh", errors), "occupied_thresh", errors);
  m.free_thresh = AsDouble(Required(root, "free_thresh", errors), "free_thresh", errors);
  if (root["mode"]) m.mode = AsMode(root["mode"], errors);
  ValidateMetadata(root, errors, m);
  return m;
}

MapServerMetadata ParseYamlFile(const std::filesystem::path& yaml_path) {
  const std::string text = ReadFile(yaml_path).ValueOrThrow();
  const YamlErrors errors(yaml_path.string());
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    errors.Fail(e.mark, "", "YAML syntax error: " + e.msg);
  }
  return ParseMetadata(root, yaml_path, errors);
}

cv::Mat LoadImage(const MapServerMetadata& m, const std::filesystem::path& yaml_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(m.image, ec)) {
    const YAML::Node root = YAML::Load(ReadFile(yaml_path).ValueOrThrow());
    YamlErrors(yaml_path.string()).Fail(root["image"].Mark(), "image",
                                        fmt::format("map image '{}' not found", m.image.string()));
  }
  std::string extension = m.image.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".pgm") return internal::DecodePgm(ReadFile(m.image).ValueOrThrow(), m.image.string());
  cv::Mat image = cv::imread(m.image.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    throw SemnavError(MakeError(ErrorCode::kParseError, "cannot decode the image").WithFile(m.image.string()));
  }
  if (image.depth() != CV_8U || image.channels() == 2) {
    throw SemnavError(MakeError(ErrorCode::kUnsupported, "only 8-bit grey, BGR or BGRA map images are supported")
                          .WithFile(m.image.string()));
  }
  return image;
}

// map_server's cell value of one pixel (file comment in map_server.h).
std::int8_t CellFromPixel(const std::uint8_t* p, int channels, const MapServerMetadata& m) {
  const bool has_alpha = channels == 4;
  const int averaged = (m.mode == MapMode::kTrinary || !has_alpha) ? channels : channels - 1;
  int sum = 0;
  for (int k = 0; k < averaged; ++k) sum += p[k];
  double color_avg = sum / static_cast<double>(averaged);
  // map_server reads "alpha" from the last channel; for RGB images without alpha that is a colour
  // channel (a bug we do not copy): such pixels count as opaque here.
  const int alpha = has_alpha ? p[channels - 1] : 255;
  if (m.negate) color_avg = 255.0 - color_avg;
  if (m.mode == MapMode::kRaw) return static_cast<std::int8_t>(static_cast<std::uint8_t>(color_avg));
  const double occ = (255.0 - color_avg) / 255.0;
  if (occ > m.occupied_thresh) return msg::OccupancyGrid::kOccupied;
  if (occ < m.free_thresh) return msg::OccupancyGrid::kFree;
  if (m.mode == MapMode::kTrinary || alpha < 1) return msg::OccupancyGrid::kUnknown;
  const double ratio = (occ - m.free_thresh) / (m.occupied_thresh - m.free_thresh);
  return static_cast<std::int8_t>(static_cast<std::uint8_t>(99.0 * ratio));
}

// printf("%f") of a value, without "-0.000000".
std::string Fixed6(double v) { return fmt::format("{:f}", std::abs(v) < 5e-7 ? 0.0 : v); }

}  // namespace

const char* MapModeName(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary: return "trinary";
    case MapMode::kScale: return "scale";
    case MapMode::kRaw: return "raw";
  }
  return "?";
}

Result<MapServerMetadata> ReadMapServerYaml(const std::filesystem::path& yaml_path) {
  try {
    return ParseYamlFile(yaml_path);
  } catch (const SemnavError& e) {
    return e.error();
  }
}

msg::OccupancyGrid OccupancyGridFromImage(const cv::Mat& image, const MapServerMetadata& m) {
  SEMNAV_CHECK(image.depth() == CV_8U && !image.empty(), "map image must be 8-bit and non-empty");
  msg::OccupancyGrid grid;
  grid.header.frame_id = msg::kMapFrame;
  grid.info.resolution = static_cast<float>(m.resolution);
  grid.info.width = static_cast<std::uint32_t>(image.cols);
  grid.info.height = static_cast<std::uint32_t>(image.rows);
  grid.info.origin = Pose3(Eigen::Quaterniond(Eigen::AngleAxisd(m.origin_yaw, Eigen::Vector3d::UnitZ())),
                           Eigen::Vector3d(m.origin_x, m.origin_y, 0.0));
  grid.data.assign(static_cast<std::size_t>(image.cols) * static_cast<std::size_t>(image.rows),
                   msg::OccupancyGrid::kUnknown);
  const int channels = image.channels();
  for (int row = 0; row < image.rows; ++row) {
    const std::uint8_t* pixels = image.ptr<std::uint8_t>(row);
    const auto y = static_cast<std::uint32_t>(image.rows - 1 - row);  // image row 0 = top = max y
    for (int col = 0; col < image.cols; ++col) {
      grid.at(static_cast<std::uint32_t>(col), y) = CellFromPixel(pixels + col * channels, channels, m);
    }
  }
  return grid;
}

Result<MapServerMap> ReadMapServerMap(const std::filesystem::path& yaml_path) {
  try {
    MapServerMap map;
    map.metadata = ParseYamlFile(yaml_path);
    map.grid = OccupancyGridFromImage(LoadImage(map.metadata, yaml_path), map.metadata);
    return map;
  } catch (const SemnavError& e) {
    return e.error();
  }
}

Status MapSaverOptions::Validate() const {
  if (free_threshold < 0 || occupied_threshold > 100 || free_threshold >= occupied_threshold) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("MapSaverOptions: need 0 <= free_threshold ({}) < occupied_threshold ({}) <= 100",
                                 free_threshold, occupied_threshold));
  }
  return Status::Ok();
}

cv::Mat MapSaverImage(const msg::OccupancyGrid& grid, const MapSaverOptions& options) {
  const int width = static_cast<int>(grid.info.width);
  const int height = static_cast<int>(grid.info.height);
  cv::Mat image(height, width, CV_8UC1);
  for (int row = 0; row < height; ++row) {
    std::uint8_t* pixels = image.ptr<std::uint8_t>(row);
    const auto y = static_cast<std::uint32_t>(height - 1 - row);
    for (int col = 0; col < width; ++col) {
      const int v = grid.at(static_cast<std::uint32_t>(col), y);
      if (v >= 0 && v <= options.free_threshold) {
        pixels[col] = 254;
      } else if (v >= options.occupied_threshold && v <= 100) {
        pixels[col] = 0;
      } else {
        pixels[col] = 205;
      }
    }
  }
  return image;
}

Status WriteMapServerMap(const std::filesystem::path& yaml_path, const msg::OccupancyGrid& grid,
                         const MapSaverOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const std::size_t cells = static_cast<std::size_t>(grid.info.width) * grid.info.height;
  if (cells == 0 || grid.data.size() != cells || !(grid.info.resolution > 0.0f)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("cannot save a {} x {} grid with {} cells at resolution {}", grid.info.width,
                                 grid.info.height, grid.data.size(), grid.info.resolution))
        .WithFile(yaml_path.string());
  }
  const std::string pgm_name = yaml_path.stem().string() + ".pgm";
  const std::string creator = fmt::format("semnav (map_saver format) {:.3f} m/pix", grid.info.resolution);
  if (Status s = WriteFileAtomically(yaml_path.parent_path() / pgm_name,
                                     internal::EncodePgm(MapSaverImage(grid, options), creator));
      !s.ok()) {
    return s;
  }
  const Eigen::Vector3d& t = grid.info.origin.translation();
  const std::string yaml = fmt::format(
      "image: {}\nresolution: {}\norigin: [{}, {}, {}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n",
      pgm_name, Fixed6(grid.info.resolution), Fixed6(t.x()), Fixed6(t.y()), Fixed6(grid.info.origin.yaw()));
  return WriteFileAtomically(yaml_path, yaml);
}

}  // namespace semnav::io
