#pragma once

// PNG output for every image semnav writes (previews, semantic maps, simulated camera frames),
// written atomically (temporary file + rename).
//
// Why not cv::imwrite: OpenCV 4.6 cannot choose libpng's row filter, and libpng's default, adaptive
// selection over all five filters, tries each filter on every row. For the simulator's 640 x 480
// colour frames and noisy 16-bit depth frames that made PNG encoding over half of a whole run's CPU
// time (perf, benchmarks/sim_benchmark.cc). This writer calls libpng directly with no row filter
// and a fast zlib level; files stay standard PNGs that any reader (cv::imread included) opens.

#include <filesystem>

#include <opencv2/core/mat.hpp>

#include "semnav/core/error.h"

namespace semnav::io {

struct PngOptions {
  // zlib level 0-9. 1 = fastest real compression; flat-shaded images still compress ~100x.
  int compression_level = 1;
  // false: no row filter, so zlib sees the raw rows: fast and good for synthetic and quantised depth
  // images. true: libpng's adaptive per-row filter choice (smaller files of photographs, several
  // times slower).
  bool adaptive_row_filters = false;
  Status Validate() const;
};

// Writes an 8-bit 1-, 3- (BGR, OpenCV's order) or 4-channel (BGRA) image, or a 16-bit
// single-channel image (e.g. TUM depth), to `path`. Anything else is an error naming the file.
Status WritePng(const std::filesystem::path& path, const cv::Mat& image, const PngOptions& options = {});

}  // namespace semnav::io
