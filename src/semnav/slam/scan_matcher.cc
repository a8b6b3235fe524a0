#include "semnav/slam/scan_matcher.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace semnav::slam {
namespace {

struct Normal {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d point_H = Eigen::Matrix3d::Zero();  // H without the prior terms
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double point_cost = 0.0;
  double prior_cost = 0.0;
  double score = 0.0;
  double cost() const { return point_cost + prior_cost; }
};

// Accumulates the Gauss-Newton normal equations at pose x (residuals r_i = 1 - f(T p_i)).
Normal Linearize(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& x,
                 const std::optional<Pose2>& prior, const RefineOptions& options) {
  Normal n;
  const double c = std::cos(x(2));
  const double s = std::sin(x(2));
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d w(c * p.x() - s * p.y() + x(0), s * p.x() + c * p.y() + x(1));
    Eigen::Vector2d grad;
    const double f = field.Evaluate(w, &grad);
    const double r = 1.0 - f;
    // d(1 - f)/dx = -grad^T d(w)/dx, d(w)/dtheta = (-s px - c py, c px - s py).
    const Eigen::Vector3d J(-grad.x(), -grad.y(), -(grad.x() * (-s * p.x() - c * p.y()) + grad.y() * (c * p.x() - s * p.y())));
    n.H += J * J.transpose();
    n.g += J * r;
    n.point_cost += r * r;
    n.score += f;
  }
  n.point_H = n.H;
  if (prior) {
    // Translation residual in the prior's frame, e = R_p^T (t - t_p), weighted along / across.
    const double wa = options.translation_weight;
    const double wl = options.lateral_weight > 0.0 ? options.lateral_weight : wa;
    const double wr = options.rotation_weight;
    const double cp = std::cos(prior->theta());
    const double sp = std::sin(prior->theta());
    const double dx = x(0) - prior->x();
    const double dy = x(1) - prior->y();
    const Eigen::Vector3d r(wa * (cp * dx + sp * dy), wl * (-sp * dx + cp * dy), wr * WrapAngle(x(2) - prior->theta()));
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    J << wa * cp, wa * sp, 0.0, -wl * sp, wl * cp, 0.0, 0.0, 0.0, wr;
    n.H += J.transpose() * J;
    n.g += J.transpose() * r;
    n.prior_cost = r.squaredNorm();
  }
  if (!points.empty()) n.score /= static_cast<double>(points.size());
  return n;
}

}  // namespace

double ScoreScan(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points, const Pose2& pose) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) sum += field.Evaluate(pose * p);
  return sum / static_cast<double>(points.size());
}

ScanMatchResult RefineScanMatch(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                const Pose2& initial, const std::optional<Pose2>& prior, const RefineOptions& options) {
  Eigen::Vector3d x(initial.x(), initial.y(), initial.theta());
  Normal current = Linearize(field, points, x, prior, options);
  double lambda = 1e-3;
  ScanMatchResult result;
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it + 1;
    Eigen::Matrix3d A = current.H;
    A.diagonal() += lambda * current.H.diagonal() + Eigen::Vector3d::Constant(1e-9);
    const Eigen::Vector3d step = A.ldlt().solve(-current.g);
    const Eigen::Vector3d candidate = x + step;
    Normal next = Linearize(field, points, candidate, prior, options);
    if (next.cost() < current.cost()) {
      x = candidate;
      current = next;
      lambda = std::max(1e-6, lambda * 0.1);
      if (step.head<2>().norm() + std::abs(step(2)) < options.convergence_step) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e4) break;
    }
  }
  result.pose = Pose2(x(0), x(1), x(2));
  result.score = current.score;
  const double dof = std::max(1.0, static_cast<double>(points.size()) - 3.0);
  const double sigma2 = std::max(1e-6, current.point_cost / dof);
  Eigen::Matrix3d H = current.H;
  H.diagonal() += Eigen::Vector3d::Constant(1e-9);
  result.covariance = sigma2 * H.inverse();
  result.scan_information = current.point_H / sigma2;
  return result;
}

FieldPyramid::FieldPyramid(const LikelihoodField& field, int levels) : field_(&field) {
  SEMNAV_CHECK(levels >= 1, "a pyramid needs at least one level");
  levels_.resize(static_cast<std::size_t>(levels));
  Level& base = levels_[0];
  base.width = field.width();
  base.height = field.height();
  base.data = field.values().data();
  if (field.empty()) {
    for (Level& l : levels_) l = Level{};
    return;
  }
  for (int h = 1; h < levels; ++h) {
    const Level& prev = levels_[static_cast<std::size_t>(h - 1)];
    Level& l = levels_[static_cast<std::size_t>(h)];
    const int half = 1 << (h - 1);
    l.pad = (1 << h) - 1;
    l.width = prev.width + half;
    l.height = prev.height + half;
    // M_h(u) = max(M_{h-1}(u - half), M_{h-1}(u)) in level indices (level h cell u is base cell
    // u - pad_h, in level h-1 that is index u - half), zero outside: separable, an x pass then a y
    // pass, each the element-wise maximum of two shifted views plus the two border strips that only
    // one view covers. cv::max runs it in SIMD (the scalar loop with bounds checks per cell was half of
    // graph SLAM's CPU time on aces). prev.width >= half always (width >= 1 plus pad_{h-1} = half - 1).
    const cv::Mat src(prev.height, prev.width, CV_8UC1, const_cast<std::uint8_t*>(prev.data));
    cv::Mat tmp(prev.height, l.width, CV_8UC1);
    const int pw = prev.width;
    // (Named destination views: cv:: also imports std::max, which would take a temporary.)
    cv::Mat tmp_both = tmp.colRange(half, pw);
    cv::max(src.colRange(0, pw - half), src.colRange(half, pw), tmp_both);
    src.colRange(0, half).copyTo(tmp.colRange(0, half));
    src.colRange(pw - half, pw).copyTo(tmp.colRange(pw, pw + half));
    l.storage.create(l.height, l.width, CV_8UC1);
    const int ph = prev.height;
    cv::Mat level_both = l.storage.rowRange(half, ph);
    cv::max(tmp.rowRange(0, ph - half), tmp.rowRange(half, ph), level_both);
    tmp.rowRange(0, half).copyTo(l.storage.rowRange(0, half));
    tmp.rowRange(ph - half, ph).copyTo(l.storage.rowRange(ph, ph + half));
    l.data = l.storage.ptr<std::uint8_t>(0);
  }
}

std::size_t FieldPyramid::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const Level& l : levels_) bytes += l.storage.total();
  return bytes;
}

}  // namespace semnav::slam
