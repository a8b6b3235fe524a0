#include "semnav/perception/internal/area_resize.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace semnav::perception::internal {
namespace {

struct Taps {
  std::vector<int> begin;  // taps of output i: [begin[i], begin[i + 1])
  std::vector<int> source;
  std::vector<float> weight;
};

// Output pixel d covers source [d s, (d + 1) s), s = source / output size; each source pixel weighs
// its overlap with that interval, divided by the cell width (as OpenCV's computeResizeAreaTab).
Taps AreaTaps(int source_size, int output_size) {
  Taps t;
  const double scale = static_cast<double>(source_size) / output_size;
  for (int d = 0; d < output_size; ++d) {
    t.begin.push_back(static_cast<int>(t.source.size()));
    const double f1 = d * scale;
    const double f2 = f1 + scale;
    const double cell = std::min(scale, source_size - f1);
    int s2 = std::min(static_cast<int>(std::floor(f2)), source_size - 1);
    const int s1 = std::min(static_cast<int>(std::ceil(f1)), s2);
    auto add = [&t, cell](int s, double overlap) {
      t.source.push_back(s);
      t.weight.push_back(static_cast<float>(overlap / cell));
    };
    if (s1 - f1 > 1e-3) add(s1 - 1, s1 - f1);
    for (int s = s1; s < s2; ++s) add(s, 1.0);
    if (f2 - s2 > 1e-3) add(s2, std::min(std::min(f2 - s2, 1.0), cell));
  }
  t.begin.push_back(static_cast<int>(t.source.size()));
  return t;
}

}  // namespace

void ResizeArea(const cv::Mat& bgr, cv::Mat& out, cv::Size size) {
  // Integer ratios: OpenCV's own fast path (integer sums, its rounding) is the reference there.
  const bool integer_ratio = bgr.cols % std::max(size.width, 1) == 0 && bgr.rows % std::max(size.height, 1) == 0;
  if (bgr.type() != CV_8UC3 || size.width > bgr.cols || size.height > bgr.rows || integer_ratio) {
    cv::resize(bgr, out, size, 0.0, 0.0, cv::INTER_AREA);
    return;
  }
  const Taps xt = AreaTaps(bgr.cols, size.width);
  const Taps yt = AreaTaps(bgr.rows, size.height);
  const int row_len = size.width * 3;
  // Horizontal pass over every source row (a downscale uses them all).
  std::vector<float> horizontal(static_cast<size_t>(bgr.rows) * row_len);
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* src = bgr.ptr<uchar>(y);
    float* h = horizontal.data() + static_cast<size_t>(y) * row_len;
    for (int x = 0; x < size.width; ++x) {
      float b = 0.0F, g = 0.0F, r = 0.0F;
      for (int k = xt.begin[x]; k < xt.begin[x + 1]; ++k) {
        const uchar* p = src + 3 * xt.source[k];
        const float w = xt.weight[k];
        b += p[0] * w;
        g += p[1] * w;
        r += p[2] * w;
      }
      h[3 * x] = b;
      h[3 * x + 1] = g;
      h[3 * x + 2] = r;
    }
  }
  out.create(size, CV_8UC3);
  std::vector<float> sum(static_cast<size_t>(row_len));
  for (int y = 0; y < size.height; ++y) {
    std::fill(sum.begin(), sum.end(), 0.0F);
    for (int k = yt.begin[y]; k < yt.begin[y + 1]; ++k) {
      const float* h = horizontal.data() + static_cast<size_t>(yt.source[k]) * row_len;
      const float w = yt.weight[k];
      for (int i = 0; i < row_len; ++i) sum[static_cast<size_t>(i)] += h[i] * w;
    }
    uchar* dst = out.ptr<uchar>(y);
    for (int i = 0; i < row_len; ++i) dst[i] = cv::saturate_cast<uchar>(sum[static_cast<size_t>(i)]);
  }
}

}  // namespace semnav::perception::internal
