// Branch-and-bound correlative scan matching (declared in scan_matcher.h). Hess et al. 2016, §V.C,
// Algorithm 3: candidates are (angle, x offset, y offset, level) blocks of 2^level x 2^level cell
// offsets whose score on the level-h max-pooled field bounds the score of every pose inside the
// block; blocks are explored best first and pruned against the best complete (level 0) score.

#include <algorithm>
#include <cmath>

#include "semnav/slam/scan_matcher.h"

namespace semnav::slam {
namespace {

struct Candidate {
  int angle = 0;
  int ox = 0;
  int oy = 0;
  int score = 0;
};

struct Search {
  const FieldPyramid& pyramid;
  const std::vector<std::vector<Eigen::Vector2i>>& cells;  // per angle: the points' cells at zero offset
  int window = 0;                                          // +- cells
  Candidate best;

  int Score(const Candidate& c, int level) const {
    int sum = 0;
    for (const Eigen::Vector2i& p : cells[static_cast<std::size_t>(c.angle)]) {
      sum += pyramid.At(level, p.x() + c.ox, p.y() + c.oy);
    }
    return sum;
  }

  void Branch(std::vector<Candidate>& candidates, int level) {
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    for (const Candidate& c : candidates) {
      if (c.score <= best.score) return;  // sorted: nothing below can beat the best
      if (level == 0) {
        best = c;
        continue;
      }
      const int half = 1 << (level - 1);
      std::vector<Candidate> children;
      children.reserve(4);
      for (int dx : {0, half}) {
        for (int dy : {0, half}) {
          Candidate child{c.angle, c.ox + dx, c.oy + dy, 0};
          if (child.ox > window || child.oy > window) continue;
          child.score = Score(child, level - 1);
          children.push_back(child);
        }
      }
      Branch(children, level - 1);
    }
  }
};

}  // namespace

std::optional<ScanMatchResult> CorrelativeScanMatch(const FieldPyramid& pyramid,
                                                    const std::vector<Eigen::Vector2d>& points, const Pose2& center,
                                                    const CorrelativeSearchOptions& options) {
  if (points.empty()) return std::nullopt;
  const LikelihoodField& field = pyramid.field();
  const double res = field.resolution();
  double max_range = res;
  for (const Eigen::Vector2d& p : points) max_range = std::max(max_range, p.norm());
  // Hess et al. eq. 7: the angle step that moves the farthest point by one cell.
  const double step =
      options.angular_step > 0.0
          ? options.angular_step
          : std::min(0.02, std::acos(std::clamp(1.0 - res * res / (2.0 * max_range * max_range), -1.0, 1.0)));
  const int n_angles = static_cast<int>(std::ceil(options.angular_window / step));
  const int window = static_cast<int>(std::ceil(options.linear_window / res));
  std::vector<std::vector<Eigen::Vector2i>> cells;
  std::vector<double> angles;
  for (int k = -n_angles; k <= n_angles; ++k) {
    const double theta = center.theta() + k * step;
    angles.push_back(theta);
    const Pose2 pose(center.x(), center.y(), theta);
    std::vector<Eigen::Vector2i> c;
    c.reserve(points.size());
    for (const Eigen::Vector2d& p : points) {
      const Eigen::Vector2d w = (pose * p - field.origin()) / res;
      c.emplace_back(static_cast<int>(std::floor(w.x())), static_cast<int>(std::floor(w.y())));
    }
    cells.push_back(std::move(c));
  }
  const int top = pyramid.levels() - 1;
  const int stride = 1 << top;
  Search search{pyramid, cells, window, {}};
  search.best.score = static_cast<int>(std::ceil(options.min_score * 255.0 * static_cast<double>(points.size()))) - 1;
  std::vector<Candidate> candidates;
  for (int a = 0; a < static_cast<int>(angles.size()); ++a) {
    for (int ox = -window; ox <= window; ox += stride) {
      for (int oy = -window; oy <= window; oy += stride) {
        Candidate c{a, ox, oy, 0};
        c.score = search.Score(c, top);
        candidates.push_back(c);
      }
    }
  }
  const int threshold = search.best.score;
  search.Branch(candidates, top);
  if (search.best.score <= threshold) return std::nullopt;
  ScanMatchResult result;
  result.pose = Pose2(center.x() + search.best.ox * res, center.y() + search.best.oy * res,
                      angles[static_cast<std::size_t>(search.best.angle)]);
  result.score = search.best.score / (255.0 * static_cast<double>(points.size()));
  return result;
}

}  // namespace semnav::slam
