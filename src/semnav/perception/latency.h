#pragma once

// Per-stage latency over a run (seed 002, table 2: pre-processing, inference, post-processing).

#include <string>
#include <vector>

#include "semnav/perception/detector.h"

namespace semnav::perception {

class LatencySummary {
 public:
  void Add(const StageTiming& timing) { frames_.push_back(timing); }
  int frames() const { return static_cast<int>(frames_.size()); }
  StageTiming Mean() const;
  // Per-stage quantile q in [0, 1] (nearest rank); each stage on its own.
  StageTiming Quantile(double q) const;
  // Frames per second from the mean total (0 without frames).
  double Fps() const;
  // "12 frames: preprocess 0.41 ms, inference 10.30 ms, postprocess 0.12 ms, total 10.83 ms (median 10.7, p90
  // 12.1) = 92.3 FPS"
  std::string OneLine() const;

 private:
  std::vector<StageTiming> frames_;
};

}  // namespace semnav::perception
