// semnav's fusion backend (objects/fusion.h). Per class, each hypothesis is a static 3D point with a
// covariance; a frame's observations of that class are associated to the hypotheses in one global
// assignment (Hungarian, objects/assignment.h) on the squared planar Mahalanobis distance
//   d^2 = (z - x)_xy^T (P + R)_xy^-1 (z - x)_xy, gated at chi^2(2 dof),
// then fused by the static Kalman update K = P (P + R)^-1, x += K (z - x), P = (I - K) P + Q. Existence
// is a log-odds sum of hits and expected-but-missed views (objects/visibility.h); a hypothesis is
// confirmed after K sightings with positive log-odds, and dropped when its log-odds falls too low.
// Hypotheses of one class that converge onto each other are merged (information-weighted).

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <map>

#include "semnav/objects/assignment.h"
#include "semnav/objects/internal/backends.h"
#include "semnav/projection/class_priors.h"

namespace semnav::objects::internal {
namespace {

struct ExtentSample {
  Eigen::Vector3d size;
  double yaw;
};

struct Hypothesis {
  int number = 0;  // creation order: stable ids
  std::string class_name;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int observations = 0;
  double log_odds = 0.0;
  bool confirmed = false;
  std::vector<ExtentSample> extents;  // the first kMaxExtents box-cloud extents
  std::map<std::string, int> class_votes;  // sightings per detected class (after cross-class merges)
};

constexpr std::size_t kMaxExtents = 64;

double PlanarMahalanobis2(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Matrix3d& s) {
  const Eigen::Vector2d d = (a - b).head<2>();
  return d.dot(s.topLeftCorner<2, 2>().ldlt().solve(d));
}

class SemnavFusion final : public FusionBackend {
 public:
  explicit SemnavFusion(const SemnavFusionOptions& options) : options_(options) {}
  std::string name() const override { return "semnav"; }

  void AddFrame(const FusionFrame& frame) override {
    std::map<std::string, std::vector<int>> by_class;
    for (int i = 0; i < static_cast<int>(frame.observations.size()); ++i) {
      by_class[frame.observations[i].class_name].push_back(i);
    }
    std::vector<char> hit(hypotheses_.size(), 0);
    const std::size_t existing = hypotheses_.size();
    for (const auto& [class_name, indices] : by_class) AssociateClass(frame, class_name, indices, hit);
    for (std::size_t h = 0; h < existing; ++h) {
      if (!hit[h] && ExpectedVisible(hypotheses_[h].mean, frame.view, frame.depth, frame.grid, options_.visibility)) {
        hypotheses_[h].log_odds += options_.log_odds_miss;
      }
    }
    for (Hypothesis& h : hypotheses_) {
      if (h.observations >= options_.confirm_observations && h.log_odds > 0.0) h.confirmed = true;
    }
    std::erase_if(hypotheses_, [this](const Hypothesis& h) {
      return h.log_odds < (h.confirmed ? options_.remove_confirmed_below : options_.remove_tentative_below);
    });
    MergeConverged();
  }

  std::vector<MappedObject> Objects() const override {
    std::vector<MappedObject> objects;
    for (const Hypothesis& h : hypotheses_) {
      if (!h.confirmed) continue;
      MappedObject o;
      o.id = fmt::format("{}_{}", h.class_name, h.number);
      std::replace(o.id.begin(), o.id.end(), ' ', '_');
      o.class_name = h.class_name;
      o.position = h.mean;
      const ExtentSample extent = RepresentativeExtent(h);
      o.size = extent.size;
      o.yaw = extent.yaw;
      o.confidence = 1.0 / (1.0 + std::exp(-h.log_odds));
      o.observations = h.observations;
      objects.push_back(std::move(o));
    }
    return objects;
  }

 private:
  void AssociateClass(const FusionFrame& frame, const std::string& class_name, const std::vector<int>& indices,
                      std::vector<char>& hit) {
    std::vector<int> candidates;
    for (int h = 0; h < static_cast<int>(hit.size()); ++h) {
      if (hypotheses_[h].class_name == class_name) candidates.push_back(h);
    }
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<int>(indices.size()),
                                                     static_cast<int>(candidates.size()), kForbiddenCost);
    for (int i = 0; i < cost.rows(); ++i) {
      const projection::ObjectObservation& z = frame.observations[indices[i]];
      for (int j = 0; j < cost.cols(); ++j) {
        const Hypothesis& h = hypotheses_[candidates[j]];
        if ((z.position - h.mean).head<2>().norm() > options_.max_association_distance) continue;
        cost(i, j) = PlanarMahalanobis2(z.position, h.mean, h.covariance + z.covariance);
      }
    }
    const std::vector<int> assignment = SolveGatedAssignment(cost, options_.gate_chi2);
    for (int i = 0; i < cost.rows(); ++i) {
      const projection::ObjectObservation& z = frame.observations[indices[i]];
      if (assignment[i] >= 0) {
        const int h = candidates[assignment[i]];
        Update(hypotheses_[h], z);
        hit[h] = 1;
      } else {
        Create(z);
      }
    }
  }

  void Update(Hypothesis& h, const projection::ObjectObservation& z) const {
    const Eigen::Matrix3d s = h.covariance + z.covariance;
    const Eigen::Matrix3d gain = h.covariance * s.inverse();
    h.mean += gain * (z.position - h.mean);
    h.covariance = (Eigen::Matrix3d::Identity() - gain) * h.covariance;
    h.covariance = 0.5 * (h.covariance + h.covariance.transpose()).eval();
    h.covariance += options_.process_sigma * options_.process_sigma * Eigen::Matrix3d::Identity();
    h.covariance.topLeftCorner<2, 2>() += options_.min_sigma * options_.min_sigma * Eigen::Matrix2d::Identity();
    ++h.observations;
    ++h.class_votes[z.class_name];
    h.log_odds = std::min(h.log_odds + options_.log_odds_hit, options_.log_odds_max);
    AddExtent(h, z);
  }

  void Create(const projection::ObjectObservation& z) {
    Hypothesis h;
    h.number = next_number_++;
    h.class_name = z.class_name;
    h.mean = z.position;
    h.covariance = z.covariance;
    h.observations = 1;
    h.class_votes[z.class_name] = 1;
    h.log_odds = options_.log_odds_hit;
    AddExtent(h, z);
    hypotheses_.push_back(std::move(h));
  }

  static void AddExtent(Hypothesis& h, const projection::ObjectObservation& z) {
    if (z.has_extent && h.extents.size() < kMaxExtents) h.extents.push_back({z.size, z.yaw});
  }

  // The measured extent with the median footprint area (robust to partial and over-grown views), or
  // the class's typical size when no projector measured one.
  static ExtentSample RepresentativeExtent(const Hypothesis& h) {
    if (h.extents.empty()) return {projection::DefaultClassSize(h.class_name), 0.0};
    std::vector<ExtentSample> sorted = h.extents;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.size.x() * a.size.y() < b.size.x() * b.size.y(); });
    return sorted[sorted.size() / 2];
  }

  void MergeConverged() {
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t a = 0; a < hypotheses_.size() && !merged; ++a) {
        for (std::size_t b = a + 1; b < hypotheses_.size() && !merged; ++b) {
          if (ShouldMerge(hypotheses_[a], hypotheses_[b])) {
            Merge(hypotheses_[a], hypotheses_[b]);
            hypotheses_.erase(hypotheses_.begin() + static_cast<std::ptrdiff_t>(b));
            merged = true;
          }
        }
      }
    }
  }

  bool ShouldMerge(const Hypothesis& a, const Hypothesis& b) const {
    if (a.class_name != b.class_name) {
      const Eigen::Vector3d d = a.mean - b.mean;
      const double length_a = projection::DefaultClassSize(a.class_name).head<2>().maxCoeff();
      const double length_b = projection::DefaultClassSize(b.class_name).head<2>().maxCoeff();
      return d.norm() < options_.cross_class_merge_fraction * std::min(length_a, length_b) &&
             d.dot((a.covariance + b.covariance).ldlt().solve(d)) < options_.cross_class_merge_chi2;
    }
    const double distance = (a.mean - b.mean).head<2>().norm();
    if (distance < options_.merge_distance) return true;
    return distance < options_.max_association_distance &&
           PlanarMahalanobis2(a.mean, b.mean, a.covariance + b.covariance) < options_.merge_chi2;
  }

  // Information-weighted fusion of two estimates of one object; `into` keeps the older id.
  static void Merge(Hypothesis& into, const Hypothesis& from) {
    const Eigen::Matrix3d info_a = into.covariance.inverse();
    const Eigen::Matrix3d info_b = from.covariance.inverse();
    const Eigen::Matrix3d covariance = (info_a + info_b).inverse();
    into.mean = covariance * (info_a * into.mean + info_b * from.mean);
    into.covariance = covariance;
    into.number = std::min(into.number, from.number);
    for (const auto& [name, votes] : from.class_votes) into.class_votes[name] += votes;
    into.class_name = std::max_element(into.class_votes.begin(), into.class_votes.end(), [](const auto& x, const auto& y) {
                        return x.second < y.second;
                      })->first;
    into.observations += from.observations;
    into.log_odds = std::max(into.log_odds, from.log_odds);
    into.confirmed = into.confirmed || from.confirmed;
    for (const ExtentSample& e : from.extents) {
      if (into.extents.size() < kMaxExtents) into.extents.push_back(e);
    }
  }

  SemnavFusionOptions options_;
  std::vector<Hypothesis> hypotheses_;
  int next_number_ = 0;
};

}  // namespace

std::unique_ptr<FusionBackend> MakeSemnavFusion(const SemnavFusionOptions& options) {
  return std::make_unique<SemnavFusion>(options);
}

}  // namespace semnav::objects::internal
