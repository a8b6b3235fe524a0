#pragma once

// Scan-to-map matching on a likelihood field (likelihood_field.h), in two stages:
//  * a global-ish correlative search over a window of poses, exact and fast through branch and
//    bound over a pyramid of max-pooled fields (Olson 2009, "Real-time correlative scan matching";
//    Hess et al. 2016, "Real-time loop closure in 2D LIDAR SLAM", §V.C): coarse levels give upper
//    bounds of the score of every pose in a block, so whole blocks are pruned;
//  * Gauss-Newton refinement of the continuous pose on the bilinearly interpolated field, with an
//    optional prior towards a predicted pose (odometry), which also gives the pose covariance.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/slam/likelihood_field.h"

namespace semnav::slam {

struct ScanMatchResult {
  Pose2 pose;                                              // T_map_laser
  double score = 0.0;                                      // mean field value of the points, [0, 1]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // (x, y, theta)
  // The scan's own information about the pose, without the prior: (J^T J) / sigma_r^2 of the point
  // residuals only. Its shape says what the scan constrains (in a corridor: little along it).
  Eigen::Matrix3d scan_information = Eigen::Matrix3d::Identity();
  int iterations = 0;
};

struct RefineOptions {
  int max_iterations = 20;
  // Stops when a step moves less than this (m, and rad scaled by 1 m).
  double convergence_step = 1e-5;
  // Weights of the prior residuals (predicted - pose) relative to a point residual (1 - f). With no
  // prior pose both are unused.
  double translation_weight = 2.0;   // per m
  double rotation_weight = 2.0;      // per rad
  // Weight of the prior across the predicted heading (the prior pose's y axis), per m; <= 0: the
  // translation weight (isotropic). A differential drive cannot move sideways, so its odometry is far
  // better across the motion than along it.
  double lateral_weight = 0.0;
};

// Gauss-Newton (with Levenberg damping) on sum_i (1 - f(T p_i))^2 + prior terms, starting at
// `initial`. `points` are beam endpoints in the laser frame. Covariance: sigma_r^2 (J^T J)^-1, J of the
// point and prior residuals.
ScanMatchResult RefineScanMatch(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                const Pose2& initial, const std::optional<Pose2>& prior, const RefineOptions& options);

// Mean field value of the points at `pose`.
double ScoreScan(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points, const Pose2& pose);

// Max-pooled levels of a field: level h holds, for each cell (x, y), the maximum of the field over
// [x, x + 2^h) x [y, y + 2^h). Level 0 is the field itself (not copied: the field must outlive the
// pyramid and stay unchanged).
class FieldPyramid {
 public:
  FieldPyramid(const LikelihoodField& field, int levels);
  int levels() const { return static_cast<int>(levels_.size()); }
  // Level value at cell (x, y) of the base field (0 outside).
  std::uint8_t At(int level, int x, int y) const {
    const Level& l = levels_[static_cast<std::size_t>(level)];
    const int u = x + l.pad;
    const int v = y + l.pad;
    if (u < 0 || v < 0 || u >= l.width || v >= l.height) return 0;
    return l.data[static_cast<std::size_t>(v) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(u)];
  }
  const LikelihoodField& field() const { return *field_; }
  std::size_t MemoryBytes() const;

 private:
  struct Level {
    int pad = 0;  // 2^h - 1 cells below x = 0 / y = 0
    int width = 0;
    int height = 0;
    const std::uint8_t* data = nullptr;  // row-major, width x height
    cv::Mat storage;                     // owns data (levels >= 1)
  };
  const LikelihoodField* field_;
  std::vector<Level> levels_;
};

struct CorrelativeSearchOptions {
  double linear_window = 1.0;        // +- m around the centre pose
  double angular_window = 0.35;      // +- rad
  // Angular step (rad); 0: the angle that moves the farthest point by about one cell (Hess et al.
  // eq. 7), capped at 0.02 rad.
  double angular_step = 0.0;
  double min_score = 0.55;           // minimum mean field value of an accepted match
};

// Branch-and-bound search for the pose of the highest discrete score (nearest-cell field values)
// within the window; nullopt when no pose reaches min_score. The result is not refined.
std::optional<ScanMatchResult> CorrelativeScanMatch(const FieldPyramid& pyramid,
                                                    const std::vector<Eigen::Vector2d>& points, const Pose2& center,
                                                    const CorrelativeSearchOptions& options);

}  // namespace semnav::slam
