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
  Eigen::Vector3d class_size = Eigen::Vector3d::Zero();  // the class's typical size (class_priors.h)
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int observations = 0;   // detections fused into it
  double sightings = 0.0; // of those, weighted by their frame's evidence weight: towards K
  double log_odds = 0.0;
  bool confirmed = false;
  bool touched = false;  // created or updated in the current frame: a merge candidate
  // Evidence the creating observation did not count because its frame was blurred (1 - weight);
  // granted once a later observation agrees with it (SemnavFusionOptions::blur_agree_chi2).
  double withheld = 0.0;
  int blurred_agreements = 0;  // blurred observations that agreed with it (towards the grant)
  // The creating observation's gross-error mode beyond its covariance (gross_covariance - covariance,
  // projection::ObjectObservation; zero without one): how far off a gross error could have put it.
  Eigen::Matrix3d gross_extra = Eigen::Matrix3d::Zero();
  std::vector<ExtentSample> extents;       // the first kMaxExtents box-cloud extents
  // Weighted sightings per detected class (after cross-class merges): a blurred frame's label counts
  // its evidence weight, so a cluster of blurred boxes of a similar class does not outvote the sharp
  // views of the object.
  std::map<std::string, double> class_votes;
};

constexpr std::size_t kMaxExtents = 64;

double PlanarMahalanobis2(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Matrix3d& s) {
  const Eigen::Vector2d d = (a - b).head<2>();
  return d.dot(s.topLeftCorner<2, 2>().ldlt().solve(d));
}

// Smallest side of a class's typical footprint.
double FootprintWidth(const Eigen::Vector3d& size) { return std::min(size.x(), size.y()); }

class SemnavFusion final : public FusionBackend {
 public:
  explicit SemnavFusion(const SemnavFusionOptions& options) : options_(options) {}
  std::string name() const override { return "semnav"; }

  void AddFrame(const FusionFrame& frame) override {
    const bool blurred = options_.blur_angular_speed > 0.0 && frame.view.angular_speed > options_.blur_angular_speed;
    const double weight = blurred ? options_.blur_evidence_weight : 1.0;
    std::map<std::string, std::vector<int>> by_class;
    for (int i = 0; i < static_cast<int>(frame.observations.size()); ++i) {
      by_class[frame.observations[i].class_name].push_back(i);
    }
    for (Hypothesis& h : hypotheses_) h.touched = false;
    std::vector<char> hit(hypotheses_.size(), 0);
    const std::size_t existing = hypotheses_.size();
    for (const auto& [class_name, indices] : by_class) AssociateClass(frame, class_name, indices, blurred, hit);
    // A miss counts by the view's detection quality (visibility.h): a small, cut or half-hidden view
    // of an object says less about its absence than a clear one.
    for (std::size_t h = 0; h < existing && weight > 0.0; ++h) {
      if (hit[h]) continue;
      const double quality = ExpectedDetectionQuality(hypotheses_[h].mean, hypotheses_[h].class_size, frame.view,
                                                      frame.depth, frame.grid, options_.visibility);
      hypotheses_[h].log_odds += weight * quality * options_.log_odds_miss;
    }
    for (Hypothesis& h : hypotheses_) {
      if (h.sightings >= options_.confirm_observations - 1e-9 && h.log_odds > 0.0) h.confirmed = true;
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
  // A detection confident enough to count fully in a blurred frame (blur_confident_score).
  bool Confident(const projection::ObjectObservation& z) const {
    return options_.blur_confident_score > 0.0 && z.score >= options_.blur_confident_score;
  }

  // One global assignment of the frame's observations of one class to that class's hypotheses.
  // A blurred frame's unconfident observations count blur_evidence_weight (SemnavFusionOptions); of
  // weight 0 they create no hypothesis.
  void AssociateClass(const FusionFrame& frame, const std::string& class_name, const std::vector<int>& indices,
                      bool blurred, std::vector<char>& hit) {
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
      const bool weak = blurred && !Confident(z);  // a blurred view's evidence, unless the detector is sure
      const double weight = weak ? options_.blur_evidence_weight : 1.0;
      if (assignment[i] >= 0) {
        const int h = candidates[assignment[i]];
        // Motion blur misplaces boxes; a blurred observation that lands where the hypothesis already
        // is (within agree_chi2) is not misplaced and counts as a sharp one.
        const bool agrees = cost(i, assignment[i]) < options_.blur_agree_chi2;
        Update(hypotheses_[h], z, agrees ? 1.0 : weight, weight);
        if (agrees && options_.blur_agree_grants_creator) NoteAgreement(hypotheses_[h], weak);
        hit[h] = 1;
      } else if (const int owner = GrossErrorOwner(z, candidates); owner >= 0) {
        hit[owner] = 1;
      } else if (weight > 0.0) {
        Create(z, weight);
      }
    }
  }

  // The well-supported hypothesis (of `candidates`) whose gross-error view `z` can be, the nearest
  // under z's gross-error covariance; -1 when none (SemnavFusionOptions::absorb_gross_errors).
  int GrossErrorOwner(const projection::ObjectObservation& z, const std::vector<int>& candidates) const {
    if (!options_.absorb_gross_errors || z.gross_covariance.isZero()) return -1;
    int best = -1;
    double best_d2 = options_.gate_chi2;
    for (const int h : candidates) {
      const Hypothesis& x = hypotheses_[h];
      if (x.sightings < options_.confirm_observations - 1e-9) continue;
      const double d2 = PlanarMahalanobis2(z.position, x.mean, x.covariance + z.gross_covariance);
      if (d2 < best_d2) {
        best = h;
        best_d2 = d2;
      }
    }
    return best;
  }

  // `weight`: the observation's existence evidence (1 for a sharp frame or an agreeing blurred one);
  // `label_weight`: its frame's weight, for the class vote (agreement in place says nothing about the
  // label of a blurred box).
  void Update(Hypothesis& h, const projection::ObjectObservation& z, double weight, double label_weight) const {
    const Eigen::Matrix3d s = h.covariance + z.covariance;
    const Eigen::Matrix3d gain = h.covariance * s.inverse();
    h.mean += gain * (z.position - h.mean);
    h.covariance = (Eigen::Matrix3d::Identity() - gain) * h.covariance;
    h.covariance = 0.5 * (h.covariance + h.covariance.transpose()).eval();
    h.covariance += options_.process_sigma * options_.process_sigma * Eigen::Matrix3d::Identity();
    h.covariance.topLeftCorner<2, 2>() += options_.min_sigma * options_.min_sigma * Eigen::Matrix2d::Identity();
    ++h.observations;
    h.touched = true;
    AddExtent(h, z);
    if (weight <= 0.0) return;
    h.sightings += weight;
    h.class_votes[z.class_name] += label_weight;
    h.log_odds = std::min(h.log_odds + weight * options_.log_odds_hit, options_.log_odds_max);
  }

  void Create(const projection::ObjectObservation& z, double weight) {
    Hypothesis h;
    h.number = next_number_++;
    h.class_name = z.class_name;
    h.class_size = projection::DefaultClassSize(z.class_name);
    h.mean = z.position;
    h.covariance = z.covariance;
    h.observations = 1;
    h.sightings = weight;
    h.class_votes[z.class_name] = weight;
    h.log_odds = weight * options_.log_odds_hit;
    h.withheld = 1.0 - weight;
    if (!z.gross_covariance.isZero()) h.gross_extra = z.gross_covariance - z.covariance;
    h.touched = true;
    AddExtent(h, z);
    hypotheses_.push_back(std::move(h));
  }

  // Agreement is symmetric: an observation landing where a blurred frame's observation created the
  // hypothesis shows that one was not misplaced either, so it now counts as a sharp sighting. One
  // sharp observation shows it; blurred ones need blurred_agreements_to_grant of them (two blurred
  // boxes on one spot can be a blur cluster, SemnavFusionOptions).
  void NoteAgreement(Hypothesis& h, bool blurred) const {
    if (h.withheld <= 0.0) return;
    if (blurred) {
      ++h.blurred_agreements;
      const int needed = options_.blurred_agreements_to_grant;
      if (needed == 0 || h.blurred_agreements < needed) return;
    }
    h.sightings += h.withheld;
    h.log_odds = std::min(h.log_odds + h.withheld * options_.log_odds_hit, options_.log_odds_max);
    h.withheld = 0.0;
  }

  static void AddExtent(Hypothesis& h, const projection::ObjectObservation& z) {
    if (z.has_extent && h.extents.size() < kMaxExtents) h.extents.push_back({z.size, z.yaw});
  }

  // The measured extent with the median footprint area (robust to partial and over-grown views), or
  // the class's typical size when no projector measured one.
  static ExtentSample RepresentativeExtent(const Hypothesis& h) {
    if (h.extents.empty()) return {h.class_size, 0.0};
    std::vector<ExtentSample> sorted = h.extents;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.size.x() * a.size.y() < b.size.x() * b.size.y(); });
    return sorted[sorted.size() / 2];
  }

  // Only hypotheses that moved this frame can have converged onto another one.
  void MergeConverged() {
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t a = 0; a < hypotheses_.size() && !merged; ++a) {
        if (!hypotheses_[a].touched) continue;
        for (std::size_t b = 0; b < hypotheses_.size() && !merged; ++b) {
          if (a == b) continue;
          const bool b_is_gross_error_of_a = IsGrossErrorOf(hypotheses_[b], hypotheses_[a]);
          if (b_is_gross_error_of_a || IsGrossErrorOf(hypotheses_[a], hypotheses_[b])) {
            const std::size_t from = b_is_gross_error_of_a ? b : a;
            Absorb(hypotheses_[from == a ? b : a], hypotheses_[from]);
            hypotheses_.erase(hypotheses_.begin() + static_cast<std::ptrdiff_t>(from));
            merged = true;
            continue;
          }
          if (!ShouldMerge(hypotheses_[a], hypotheses_[b])) continue;
          const std::size_t into = hypotheses_[a].number < hypotheses_[b].number ? a : b;
          const std::size_t from = into == a ? b : a;
          Merge(hypotheses_[into], hypotheses_[from]);
          hypotheses_.erase(hypotheses_.begin() + static_cast<std::ptrdiff_t>(from));
          merged = true;
        }
      }
    }
  }

  // `weak` is a same-class hypothesis a gross error could have made next to the well-supported
  // `strong` (SemnavFusionOptions::absorb_gross_errors, applied to hypotheses as to observations: the
  // creating view landed before `strong` had K sightings, and later gross views of the same episode
  // chained onto it): less supported, and within the gate of `strong` under its creator's
  // gross-error covariance (and the association's Euclidean backstop: without it, same-class objects
  // a few metres apart along a view would be taken for one; seeds 1-10 recall 94.9 -> 92.3 %).
  bool IsGrossErrorOf(const Hypothesis& weak, const Hypothesis& strong) const {
    if (!options_.absorb_gross_errors || weak.gross_extra.isZero() || weak.class_name != strong.class_name) {
      return false;
    }
    if (strong.sightings < options_.confirm_observations - 1e-9 || weak.sightings >= strong.sightings) return false;
    if ((weak.mean - strong.mean).head<2>().norm() > options_.max_association_distance) return false;
    return PlanarMahalanobis2(weak.mean, strong.mean, weak.covariance + strong.covariance + weak.gross_extra) <
           options_.gate_chi2;
  }

  // `from` was gross-error views of `into`: they count as its hits (no evidence against it) but do
  // not move it.
  static void Absorb(Hypothesis& into, const Hypothesis& from) {
    into.observations += from.observations;
    into.log_odds = std::max(into.log_odds, from.log_odds);
    into.touched = true;
  }

  bool ShouldMerge(const Hypothesis& a, const Hypothesis& b) const {
    const double distance = (a.mean - b.mean).head<2>().norm();
    if (a.class_name != b.class_name) {
      const double limit =
          options_.cross_class_merge_fraction * std::min(a.class_size.head<2>().maxCoeff(), b.class_size.head<2>().maxCoeff());
      if (distance >= limit) return false;
      const Eigen::Vector3d d = a.mean - b.mean;
      return d.dot((a.covariance + b.covariance).ldlt().solve(d)) < options_.cross_class_merge_chi2;
    }
    // Two solid objects cannot be closer than the diameter of the circle inscribed in their
    // footprints, so same-class centres nearer than a fraction of the class's narrowest side are one.
    const double exclusion = std::max(options_.merge_distance, options_.exclusion_fraction * FootprintWidth(a.class_size));
    if (distance < exclusion) return true;
    return distance < options_.max_association_distance &&
           PlanarMahalanobis2(a.mean, b.mean, a.covariance + b.covariance) < options_.merge_chi2;
  }

  // Two estimates of one object become one; `into` is the older one (its id stays). The process
  // noise floors every covariance at about the same size after a few updates, so the covariances no
  // longer say how much support each estimate has: the means are weighted by their sightings
  // instead (a stray hypothesis of a few blurred boxes barely moves a well-seen object), and the
  // covariance is the better-supported one's.
  static void Merge(Hypothesis& into, const Hypothesis& from) {
    const double wa = std::max(into.sightings, 1e-3);
    const double wb = std::max(from.sightings, 1e-3);
    into.mean = (wa * into.mean + wb * from.mean) / (wa + wb);
    if (wb > wa) into.covariance = from.covariance;
    for (const auto& [name, votes] : from.class_votes) into.class_votes[name] += votes;
    if (!into.class_votes.empty()) {
      into.class_name = std::max_element(into.class_votes.begin(), into.class_votes.end(),
                                         [](const auto& x, const auto& y) { return x.second < y.second; })->first;
    }
    into.class_size = projection::DefaultClassSize(into.class_name);
    into.observations += from.observations;
    into.sightings += from.sightings;
    into.log_odds = std::max(into.log_odds, from.log_odds);
    into.confirmed = into.confirmed || from.confirmed;
    into.touched = true;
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
