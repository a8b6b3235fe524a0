#include "semnav/objects/semantic_map_bundle.h"

#include <random>

#include "semnav/io/map_server.h"
#include "semnav/io/png.h"
#include "semnav/objects/objects_json.h"

namespace semnav::objects {
namespace {

namespace fs = std::filesystem;

bool IsReplaceable(const fs::path& folder) {
  if (!fs::exists(folder)) return true;
  if (!fs::is_directory(folder)) return false;
  return fs::is_empty(folder) || fs::exists(folder / "objects.json") || fs::exists(folder / "map.yaml");
}

Status WriteContents(const fs::path& folder, const SemanticMapBundle& bundle, const SemanticMapRenderOptions& render) {
  if (Status s = io::WriteMapServerMap(folder / "map.yaml", bundle.grid); !s) return s;
  if (Status s = WriteObjectsJson(folder / "objects.json", bundle.objects); !s) return s;
  const cv::Mat picture = RenderSemanticMap(bundle.grid, bundle.objects.objects, render);
  return io::WritePng(folder / "semantic_map.png", picture);
}

}  // namespace

Status WriteSemanticMapBundle(const fs::path& folder, const SemanticMapBundle& bundle,
                              const SemanticMapRenderOptions& render) {
  if (const std::string problem = render.Validate(); !problem.empty()) {
    return MakeError(ErrorCode::kInvalidArgument, problem).WithField("render");
  }
  if (!IsReplaceable(folder)) {
    return MakeError(ErrorCode::kFailedPrecondition, "exists and is not a semantic map bundle: not replacing it")
        .WithFile(folder.string());
  }
  const fs::path target = fs::absolute(folder);
  const fs::path staging =
      target.parent_path() / (target.filename().string() + ".partial-" + std::to_string(std::random_device{}()));
  std::error_code ec;
  fs::create_directories(staging, ec);
  if (ec) return MakeError(ErrorCode::kIoError, ec.message()).WithFile(staging.string());
  if (Status s = WriteContents(staging, bundle, render); !s) {
    fs::remove_all(staging, ec);
    return s;
  }
  if (fs::exists(target)) fs::remove_all(target, ec);
  fs::rename(staging, target, ec);
  if (ec) {
    fs::remove_all(staging, ec);
    return MakeError(ErrorCode::kIoError, "cannot move the bundle into place").WithFile(target.string());
  }
  return Status::Ok();
}

Result<SemanticMapBundle> ReadSemanticMapBundle(const fs::path& folder) {
  if (!fs::is_directory(folder)) {
    return MakeError(ErrorCode::kNotFound, "not a folder (a bundle is a folder with map.yaml and objects.json)")
        .WithFile(folder.string());
  }
  SemanticMapBundle bundle;
  auto map = io::ReadMapServerMap(folder / "map.yaml");
  if (!map) return map.error();
  bundle.grid = std::move(map->grid);
  auto objects = ReadObjectsJson(folder / "objects.json");
  if (!objects) return objects.error();
  bundle.objects = std::move(objects).ValueOrThrow();
  return bundle;
}

}  // namespace semnav::objects
