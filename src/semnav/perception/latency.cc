#include "semnav/perception/latency.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace semnav::perception {
namespace {

double QuantileOf(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

StageTiming LatencySummary::Mean() const {
  StageTiming m;
  if (frames_.empty()) return m;
  for (const StageTiming& t : frames_) {
    m.preprocess_ms += t.preprocess_ms;
    m.inference_ms += t.inference_ms;
    m.postprocess_ms += t.postprocess_ms;
    m.total_ms += t.total_ms;
  }
  const auto n = static_cast<double>(frames_.size());
  return {m.preprocess_ms / n, m.inference_ms / n, m.postprocess_ms / n, m.total_ms / n};
}

StageTiming LatencySummary::Quantile(double q) const {
  auto stage = [&](double StageTiming::*field) {
    std::vector<double> v;
    v.reserve(frames_.size());
    for (const StageTiming& t : frames_) v.push_back(t.*field);
    return QuantileOf(std::move(v), q);
  };
  return {stage(&StageTiming::preprocess_ms), stage(&StageTiming::inference_ms),
          stage(&StageTiming::postprocess_ms), stage(&StageTiming::total_ms)};
}

double LatencySummary::Fps() const {
  const double total = Mean().total_ms;
  return total > 0.0 ? 1000.0 / total : 0.0;
}

std::string LatencySummary::OneLine() const {
  const StageTiming m = Mean();
  return fmt::format(
      "{} frame(s): preprocess {:.2f} ms, inference {:.2f} ms, postprocess {:.2f} ms, total {:.2f} ms (median {:.2f}, "
      "p90 {:.2f}) = {:.1f} FPS",
      frames(), m.preprocess_ms, m.inference_ms, m.postprocess_ms, m.total_ms, Quantile(0.5).total_ms,
      Quantile(0.9).total_ms, Fps());
}

}  // namespace semnav::perception
