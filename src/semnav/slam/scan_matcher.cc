#include "semnav/slam/scan_matcher.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace semnav::slam {
namespace {

struct Normal {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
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
  if (prior) {
    const double wt = options.translation_weight;
    const double wr = options.rotation_weight;
    const Eigen::Vector3d r(wt * (x(0) - prior->x()), wt * (x(1) - prior->y()), wr * WrapAngle(x(2) - prior->theta()));
    const Eigen::Vector3d d(wt, wt, wr);
    n.H += (d.cwiseProduct(d)).asDiagonal();
    n.g += d.cwiseProduct(r);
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
  return result;
}

FieldPyramid::FieldPyramid(const LikelihoodField& field, int levels) : field_(&field) {
  SEMNAV_CHECK(levels >= 1, "a pyramid needs at least one level");
  levels_.resize(static_cast<std::size_t>(levels));
  Level& base = levels_[0];
  base.width = field.width();
  base.height = field.height();
  base.values = field.values();
  for (int h = 1; h < levels; ++h) {
    const Level& prev = levels_[static_cast<std::size_t>(h - 1)];
    Level& l = levels_[static_cast<std::size_t>(h)];
    const int half = 1 << (h - 1);
    l.pad = (1 << h) - 1;
    l.width = field.width() + l.pad;
    l.height = field.height() + l.pad;
    // M_h(x, y) = max over M_{h-1} at x, x + half and y, y + half (separable: x pass, then y pass).
    // Level h cell (u, v) is base cell (u - pad_h, v - pad_h); in level h-1 that is index
    // (u - pad_h + pad_{h-1}) = u - half, so the two taps are u - half and u.
    std::vector<std::uint8_t> tmp(static_cast<std::size_t>(l.width) * prev.height, 0);
    for (int v = 0; v < prev.height; ++v) {
      const std::uint8_t* src = prev.values.data() + static_cast<std::size_t>(v) * prev.width;
      std::uint8_t* dst = tmp.data() + static_cast<std::size_t>(v) * l.width;
      for (int u = 0; u < l.width; ++u) {
        const int a = u - half;
        const std::uint8_t va = (a >= 0 && a < prev.width) ? src[a] : 0;
        const std::uint8_t vb = u < prev.width ? src[u] : 0;
        dst[u] = std::max(va, vb);
      }
    }
    l.values.assign(static_cast<std::size_t>(l.width) * l.height, 0);
    for (int v = 0; v < l.height; ++v) {
      const int a = v - half;
      const std::uint8_t* ra = (a >= 0 && a < prev.height) ? tmp.data() + static_cast<std::size_t>(a) * l.width : nullptr;
      const std::uint8_t* rb = v < prev.height ? tmp.data() + static_cast<std::size_t>(v) * l.width : nullptr;
      std::uint8_t* dst = l.values.data() + static_cast<std::size_t>(v) * l.width;
      for (int u = 0; u < l.width; ++u) dst[u] = std::max(ra ? ra[u] : std::uint8_t{0}, rb ? rb[u] : std::uint8_t{0});
    }
  }
}

std::size_t FieldPyramid::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const Level& l : levels_) bytes += l.values.capacity();
  return bytes;
}

}  // namespace semnav::slam
