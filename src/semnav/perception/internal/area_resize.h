#pragma once

// Area-averaging downscale of an 8-bit BGR image: the same result as cv::resize(..., INTER_AREA)
// (within 1 grey level), about 2-3x faster for the fractional ratios detectors need (e.g.
// 640x426 -> 352x352). OpenCV 4.6 only has a fast path for integer ratios; its general path walks
// a per-tap table channel by channel. This one does the separable sum in two passes: horizontal
// taps per source row into float rows, then a vectorisable vertical weighted sum per output row.
// FastestDet and NanoDet were trained with INTER_AREA inputs, so the result must stay that filter.

#include <opencv2/core.hpp>

namespace semnav::perception::internal {

// Upscaling (either side larger) and integer ratios fall back to cv::resize INTER_AREA (which is bilinear there).
void ResizeArea(const cv::Mat& bgr, cv::Mat& out, cv::Size size);

}  // namespace semnav::perception::internal
