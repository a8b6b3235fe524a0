#include "semnav/perception/image_inputs.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

namespace semnav::perception {
namespace {

namespace fs = std::filesystem;

Result<std::vector<ImageInput>> ReadTumList(const fs::path& folder) {
  const fs::path list = folder / "rgb.txt";
  std::ifstream in(list);
  if (!in) return MakeError(ErrorCode::kIoError, "cannot open").WithFile(list.string());
  std::vector<ImageInput> inputs;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double stamp = 0.0;
    std::string file;
    if (!(fields >> stamp >> file)) {
      return MakeError(ErrorCode::kParseError, "expected 'timestamp filename'")
          .WithFile(list.string())
          .WithLine(number);
    }
    inputs.push_back({folder / file, Time::FromSeconds(stamp)});
  }
  if (inputs.empty()) return MakeError(ErrorCode::kParseError, "no frames listed").WithFile(list.string());
  return inputs;
}

}  // namespace

Result<cv::Mat> ReadImage(const fs::path& path) {
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int null = ::open("/dev/null", O_WRONLY);
  if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (saved >= 0) {
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
  }
  if (null >= 0) ::close(null);
  if (image.empty()) {
    return MakeError(ErrorCode::kParseError, "cannot read image (missing, corrupt or not an image)")
        .WithFile(path.string());
  }
  return image;
}

bool IsImageFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".ppm", ".pgm"}) {
    if (ext == known) return true;
  }
  return false;
}

Result<std::vector<ImageInput>> ListImageInputs(const fs::path& input) {
  std::error_code ec;
  if (fs::is_regular_file(input, ec)) return std::vector<ImageInput>{{input, std::nullopt}};
  if (!fs::is_directory(input, ec)) {
    return MakeError(ErrorCode::kNotFound, "no such image or folder").WithFile(input.string());
  }
  if (fs::is_regular_file(input / "rgb.txt", ec)) return ReadTumList(input);
  std::vector<ImageInput> inputs;
  for (const auto& entry : fs::directory_iterator(input, ec)) {
    if (entry.is_regular_file() && IsImageFile(entry.path())) inputs.push_back({entry.path(), std::nullopt});
  }
  if (inputs.empty()) return MakeError(ErrorCode::kNotFound, "folder holds no images").WithFile(input.string());
  std::sort(inputs.begin(), inputs.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return inputs;
}

}  // namespace semnav::perception
