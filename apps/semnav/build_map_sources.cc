#include "build_map_sources.h"

#include <filesystem>

#include "semnav/io/tum_rgbd_folder.h"

namespace semnav::cli {

SourceResult RunTumSource(const BuildMapArgs& args, objects::MapBuilder& builder);
SourceResult RunSimSource(const BuildMapArgs& args, objects::MapBuilder& builder);

SourceResult RunSource(const BuildMapArgs& args, objects::MapBuilder& builder) {
  const std::filesystem::path root(args.dataset);
  if (!std::filesystem::is_directory(root)) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, "not a folder").WithFile(args.dataset));
  }
  if (std::filesystem::exists(root / "dataset.json")) return RunSimSource(args, builder);
  if (io::IsTumRgbdFolder(root)) return RunTumSource(args, builder);
  throw SemnavError(MakeError(ErrorCode::kParseError,
                              "neither a simulator output (dataset.json) nor a TUM RGB-D folder (associations.txt)")
                        .WithFile(args.dataset));
}

}  // namespace semnav::cli
