#pragma once

// Fusion backends turn per-frame world observations (projection/) into one object per real object.
// Swappable by name (a small static registry; navigation2 does the same with pluginlib):
//   "naive"  seed 002's spatial filter: a detection is plotted when it is more than 15 cm from every
//            earlier plot (the paper's baseline, 54.5 % precision);
//   "semnav" per-class hypotheses with covariance, gated Mahalanobis association with one global
//            assignment per frame, existence from hits vs expected misses, merging, confirmation.

#include <memory>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/messages/image.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/objects/mapped_object.h"
#include "semnav/objects/visibility.h"
#include "semnav/projection/observation.h"

namespace semnav::objects {

// Everything a backend gets about one camera frame.
struct FusionFrame {
  projection::CameraView view;
  std::vector<projection::ObjectObservation> observations;
  const msg::DepthImage* depth = nullptr;     // for occlusion tests; may be null
  const msg::OccupancyGrid* grid = nullptr;   // for occlusion tests; may be null
};

struct NaiveFusionOptions {
  double min_distance = 0.15;   // m, seed 002 section 3.3: "at least 15 cm away from any plotted"
  bool same_class_only = false; // seed 002 compares with all previous plots, whatever their class
  std::string Validate() const;
};

struct SemnavFusionOptions {
  // Association (xy): squared Mahalanobis distance gate, chi-square 2 dof. 9.21 = 99 %.
  double gate_chi2 = 9.21;
  double max_association_distance = 1.0;  // m, a Euclidean backstop to the gate
  // Process noise added to a hypothesis' covariance per update: observations of one object share
  // pose and box biases, so a plain static Kalman filter would become over-confident.
  double process_sigma = 0.03;  // m
  // Existence, log-odds (0 = undecided): + per hit, - per expected-but-missed view.
  double log_odds_hit = 0.85;
  double log_odds_miss = -0.4;
  double log_odds_max = 6.0;
  int confirm_observations = 3;        // K: (weighted) sightings before a hypothesis is confirmed
  double remove_tentative_below = -0.3;  // unconfirmed hypotheses die here (missed twice after one hit)
  double remove_confirmed_below = -2.0;  // confirmed ones need repeated misses
  // Merging converged hypotheses of one class: squared Mahalanobis (P_a + P_b, xy) below this, or
  // centres nearer than merge_distance.
  double merge_chi2 = 5.99;
  double merge_distance = 0.15;  // m
  // Physical exclusion: two solid objects' centres are at least the diameter of the circle inscribed
  // in their footprints apart (the narrowest side of the class's typical footprint,
  // projection/class_priors.h). Same-class hypotheses nearer than this fraction of it are merged
  // (below 1: real objects vary in size). 0 disables.
  double exclusion_fraction = 0.8;
  // Motion blur (seed 002 section 3.3, cluster 1: wrong boxes around the real objects while the
  // robot turns): in frames taken while the camera turns faster than blur_angular_speed
  // (CameraView::angular_speed; 0 disables), each hit, miss and sighting counts blur_evidence_weight
  // of a sharp frame's. A blurred detection is less likely to be a real object (the likelihood ratio
  // of a hit shrinks) and a blurred miss says less about absence (the detector misses more), so a
  // hypothesis needs several times the blurred support, or sharp views, to be confirmed. Weight 0:
  // blurred frames only refine hypotheses they gate with and create none.
  // 0.3, below the rate at which blur sets in (about 0.4 rad/s in the simulator): the odometry's
  // central difference over two frames smears a turn's start and end, so frames at the threshold are
  // taken as blurred (a confident detection in them still counts fully, blur_confident_score).
  double blur_angular_speed = 0.3;  // rad/s
  double blur_evidence_weight = 0.4;
  // ... except a blurred observation that gates with a hypothesis within this squared Mahalanobis
  // distance (chi-square 2 dof; 2.41 = 70 %): it landed where the object already is, so its box was
  // not misplaced, and it counts as a sharp one. 0: blurred observations always count less.
  double blur_agree_chi2 = 2.41;
  // Agreement is symmetric: when an observation agrees with a hypothesis a blurred observation
  // created, the creating one was not misplaced either and counts as sharp from then on.
  bool blur_agree_grants_creator = true;
  // ... granted by one agreeing sharp observation, or by this many agreeing blurred ones (0: blurred
  // ones never grant). One blurred box landing on another is what seed 002's blur cluster can look
  // like; blur boxes scatter by a fraction of the object's image size from frame to frame, so a
  // chain of three blurred views on one spot (the creator and 2 agreeing) is the object, seen while
  // the robot turns (a robot turning in place at a waypoint sees some objects only blurred).
  // Off by default since blur_confident_score: a confident blurred view is taken as sharp, and chains
  // of unconfident ones were as often blur clusters as objects (object_map_benchmark).
  int blurred_agreements_to_grant = 0;
  // A blurred frame's detection scoring at least this counts as a sharp one (0 disables). Motion blur
  // costs a real object's box some confidence, but the wrong boxes blur puts near objects (seed 002's
  // cluster 1) are the detector's least confident ones: the score is the detector's own evidence
  // that the box is an object, so a confident box is not weakened for being blurred. Benchmark: any
  // value from 0.6 to 0.75 gives the same recall (object_map_benchmark header).
  double blur_confident_score = 0.7;
  // Detectors confuse similar classes (tv / laptop, chair / couch). Two solid objects cannot have
  // centres closer than about half the smaller one's footprint, so hypotheses of different classes
  // closer than cross_class_merge_fraction x the smaller class's typical footprint length
  // (projection/class_priors.h) in 3D, and passing the 3D Mahalanobis test (chi-square 3 dof, 99 %),
  // are one object; the merged one takes the class with the most sightings.
  double cross_class_merge_fraction = 0.5;  // 0 disables
  double cross_class_merge_chi2 = 11.34;
  // Gross errors (projection::ObjectObservation::gross_covariance, the floor ray's box bottom off the
  // floor contact): an observation that gates with no hypothesis, but with one of its class that has
  // at least confirm_observations sightings under its gross-error covariance (gate_chi2), is such a
  // view of that object: it counts as a hit (no miss) and neither moves it nor starts a new one.
  // Likewise a same-class hypothesis with fewer sightings, created by such an observation before the
  // object had K sightings, that gates with it under its creator's gross-error covariance (within
  // max_association_distance): absorbed into it (mono seeds 1-10: precision 96.1 -> 98.1 %).
  bool absorb_gross_errors = true;
  // Minimum planar sigma of a hypothesis (numerical floor).
  double min_sigma = 0.01;  // m
  VisibilityOptions visibility;
  std::string Validate() const;
};

struct FusionOptions {
  NaiveFusionOptions naive;
  SemnavFusionOptions semnav;
};

class FusionBackend {
 public:
  virtual ~FusionBackend() = default;
  virtual std::string name() const = 0;
  virtual void AddFrame(const FusionFrame& frame) = 0;
  // The map so far: what a bundle's objects.json holds. Ids are stable across calls.
  virtual std::vector<MappedObject> Objects() const = 0;
};

std::vector<std::string> FusionBackendNames();
// kInvalidArgument naming the backend when unknown or when its options are invalid.
Result<std::unique_ptr<FusionBackend>> CreateFusionBackend(const std::string& name, const FusionOptions& options);

}  // namespace semnav::objects
