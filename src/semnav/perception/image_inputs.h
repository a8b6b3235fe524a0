#pragma once

// The images a detection command runs on: one image file, a folder of images (sorted by name), or a
// TUM RGB-D folder (its rgb.txt lists "timestamp filename" lines; frames get those stamps).

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/time.h"

namespace semnav::perception {

struct ImageInput {
  std::filesystem::path path;
  std::optional<Time> stamp;  // TUM rgb.txt timestamp
};

// Errors: a path that does not exist, a folder without images, a malformed rgb.txt line (file:line).
Result<std::vector<ImageInput>> ListImageInputs(const std::filesystem::path& input);

// Reads an image as 8-bit BGR. A missing, corrupt or non-image file is one error naming it. libjpeg's
// own warnings ("Premature end of JPEG file") are kept off stderr while decoding, so the command's
// one-line error is the only message.
Result<cv::Mat> ReadImage(const std::filesystem::path& path);

// True for .jpg, .jpeg, .png, .bmp, .tif, .tiff, .webp, .ppm, .pgm (any case).
bool IsImageFile(const std::filesystem::path& path);

}  // namespace semnav::perception
