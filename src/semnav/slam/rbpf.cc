#include "semnav/slam/rbpf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <unordered_set>

#include "semnav/slam/internal/tiled_map.h"
#include "semnav/slam/internal/update_blend.h"
#include "semnav/slam/scan_points.h"

namespace semnav::slam {
// Named (not anonymous) because Rbpf::Impl below holds these types: GCC's -Wsubobject-linkage
// objects to that once the file is compiled as part of a unity batch.
namespace rbpf_internal {

// One step of a particle's trajectory; steps are shared between particles after resampling.
struct TrajectoryStep {
  Pose2 pose;
  int scan = 0;
  std::shared_ptr<const TrajectoryStep> parent;
};

struct Particle {
  Pose2 pose;
  double log_weight = 0.0;
  internal::TiledMap map;
  std::shared_ptr<const TrajectoryStep> trajectory;
};

}  // namespace rbpf_internal
using rbpf_internal::Particle;
using rbpf_internal::TrajectoryStep;

Status RbpfOptions::Validate() const {
  if (particles < 1) return MakeError(ErrorCode::kInvalidArgument, "must be >= 1").WithField("particles");
  const std::pair<double, const char*> positive[] = {{resolution, "resolution"},   {max_range, "max_range"},
                                                     {sigma, "sigma"},             {likelihood_gain, "likelihood_gain"},
                                                     {search_linear_step, "search_linear_step"},
                                                     {search_angular_step, "search_angular_step"},
                                                     {proposal_linear_delta, "proposal_linear_delta"},
                                                     {proposal_angular_delta, "proposal_angular_delta"},
                                                     {likelihood_skip, "likelihood_skip"}};
  for (const auto& [v, name] : positive) {
    if (!(v > 0.0) || !std::isfinite(v)) return MakeError(ErrorCode::kInvalidArgument, "must be > 0").WithField(name);
  }
  if (!(resample_threshold >= 0.0 && resample_threshold <= 1.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be in [0, 1]").WithField("resample_threshold");
  }
  if (linear_update < 0.0 || angular_update < 0.0) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("linear_update");
  }
  if (Status s = motion.Validate(); !s.ok()) return s;
  return map.Validate();
}

struct Rbpf::Impl {
  explicit Impl(const RbpfOptions& o)
      : options(o), motion(o.motion), rng(o.seed), field{o.sigma, 3.0 * o.sigma} {
    grid = o.map;
    grid.resolution = o.resolution;
    insertion = o.insertion;
    insertion.max_hit_range = o.max_range;
    for (int v = 0; v < 256; ++v) log_field[static_cast<std::size_t>(v)] = std::log(std::max(v, 1) / 255.0);
  }

  RbpfOptions options;
  OdometryMotionModel motion;
  std::mt19937_64 rng;
  LikelihoodFieldOptions field;
  grid::OccupancyGridOptions grid;
  grid::ScanInsertionOptions insertion;
  std::array<double, 256> log_field{};  // log(max(v, 1) / 255) of each field byte v
  std::vector<Particle> particles;
  std::vector<Pose2> odometry;  // per scan
  Pose2 last_update_odometry;
  double moved = 0.0, turned = 0.0;
  int best = 0;

  // Sum over the (skipped) beams of log f at pose, f from the map's field (floor at 1/255).
  double LogLikelihood(const internal::TiledMap& map, const std::vector<Eigen::Vector2d>& points,
                       const Pose2& pose) const {
    return map.SumOverField(points, pose, log_field) / options.likelihood_gain;
  }
  // log p(x | x_{t-1}, u) up to a constant shared by all particles: a Gaussian on x relative to the
  // noise-free prediction, in its frame, with the alpha spreads of the whole increment (translation
  // noise along and across, rotation noise on the heading). Table 5.5's rot-trans-rot density instead is
  // ill-posed for turns on the spot (rot1 = atan2 of a near-zero displacement), which made the
  // weights of rotation updates random and resampled the filter at almost every update.
  double MotionLogDensity(const Pose2& x, const Pose2& predicted, const Pose2& increment) const {
    const OdometryMotionModelOptions& a = options.motion;
    const double t2 = increment.translation().squaredNorm();
    const double r2 = WrapAngle(increment.theta()) * WrapAngle(increment.theta());
    const double st = std::max(a.min_translation_stddev, std::sqrt(a.alpha3 * t2 + a.alpha4 * r2));
    const double sr = std::max(a.min_rotation_stddev, std::sqrt(a.alpha1 * r2 + a.alpha2 * t2));
    const Pose2 d = predicted.between(x);
    return -0.5 * (d.translation().squaredNorm() / (st * st) + WrapAngle(d.theta()) * WrapAngle(d.theta()) / (sr * sr));
  }
  Pose2 HillClimb(const internal::TiledMap& map, const std::vector<Eigen::Vector2d>& points, const Pose2& start,
                  double* score) const;
  void UpdateParticle(Particle& p, const Pose2& odom_from, const Pose2& odom_to, const msg::LaserScan& scan,
                      const std::vector<Eigen::Vector2d>& points, int scan_index);
  void Resample(RbpfStats* stats);
};

// GMapping's ScanMatcher::optimize: hill climbing in x, y, theta with step halving.
Pose2 Rbpf::Impl::HillClimb(const internal::TiledMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& start, double* score) const {
  Pose2 current = start;
  double current_score = LogLikelihood(map, points, current);
  double lin = options.search_linear_step, ang = options.search_angular_step;
  // The move that undoes the last improving one leads back to a pose already scored lower, so it is
  // skipped: 14 % fewer evaluations on aces, identical trajectories.
  int back = -1;
  for (int refinement = 0; refinement < options.search_refinements;) {
    bool improved = false;
    const Pose2 moves[6] = {Pose2(lin, 0, 0), Pose2(-lin, 0, 0), Pose2(0, lin, 0),
                            Pose2(0, -lin, 0), Pose2(0, 0, ang), Pose2(0, 0, -ang)};
    for (int k = 0; k < 6; ++k) {
      if (k == back) continue;
      const Pose2 candidate(current.x() + moves[k].x(), current.y() + moves[k].y(),
                            current.theta() + moves[k].theta());
      const double s = LogLikelihood(map, points, candidate);
      if (s > current_score) {
        current_score = s;
        current = candidate;
        improved = true;
        back = k ^ 1;  // the moves come in (+, -) pairs
      }
    }
    if (!improved) {
      lin *= 0.5;
      ang *= 0.5;
      ++refinement;
      back = -1;  // the halved steps reach new poses
    }
  }
  *score = current_score;
  return current;
}

// Improved proposal (Grisetti 2007 §IV): around the scan-match mode x*, evaluate K poses x_j,
// weight each by p(z | m, x_j) p(x_j | x_{t-1}, u), fit mu and Sigma (eq. 15-16), draw the new pose from
// N(mu, Sigma) and multiply the particle weight by eta = sum_j of those weights (eq. 18).
void Rbpf::Impl::UpdateParticle(Particle& p, const Pose2& odom_from, const Pose2& odom_to, const msg::LaserScan& scan,
                                const std::vector<Eigen::Vector2d>& points, int scan_index) {
  // The scan matcher starts from a draw of the motion model (GMapping's drawFromMotion before
  // scanMatch): particles that share a pose after resampling then reach different modes where the
  // likelihood is ambiguous (corridors, the way into a loop), the diversity a loop closure needs.
  const Pose2 start = options.sample_motion_before_matching ? motion.Sample(p.pose, odom_from, odom_to, rng)
                                                            : p.pose * odom_from.between(odom_to);
  double mode_score = 0.0;
  const Pose2 mode = HillClimb(p.map, points, start, &mode_score);
  const Pose2 increment = odom_from.between(odom_to);
  const Pose2 predicted = p.pose * increment;
  std::vector<std::pair<Eigen::Vector3d, double>> samples;
  double max_log = -1e300;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const Pose2 x(mode.x() + i * options.proposal_linear_delta, mode.y() + j * options.proposal_linear_delta,
                      mode.theta() + k * options.proposal_angular_delta);
        const double log_w = LogLikelihood(p.map, points, x) + MotionLogDensity(x, predicted, increment);
        max_log = std::max(max_log, log_w);
        samples.push_back({Eigen::Vector3d(x.x(), x.y(), x.theta()), log_w});
      }
  double eta = 0.0;
  Eigen::Vector3d mu = Eigen::Vector3d::Zero();
  for (auto& [x, w] : samples) {
    w = std::exp(w - max_log);
    eta += w;
    mu += w * Eigen::Vector3d(x(0), x(1), mode.theta() + WrapAngle(x(2) - mode.theta()));
  }
  mu /= eta;
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  for (const auto& [x, w] : samples) {
    Eigen::Vector3d d = x - mu;
    d(2) = WrapAngle(d(2));
    sigma += w * d * d.transpose();
  }
  // The samples' weights use the tempered likelihood (likelihood_gain g), and a Gaussian likelihood
  // raised to 1/g is g times as wide: the proposal of eq. 15-16 is the untempered posterior, so its
  // covariance is the fitted one divided by g (motion term aside). Drawing from the tempered one put
  // sqrt(g) ~ 3x too much noise into every particle's pose and map (aces: a broken loop on 3 of 4
  // seeds); the tempering stays in the importance weights, where it belongs.
  sigma /= eta * options.likelihood_gain;
  sigma.diagonal() += Eigen::Vector3d(1e-8, 1e-8, 1e-10);
  const Eigen::Matrix3d L = sigma.llt().matrixL();
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d draw = mu + L * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  p.pose = Pose2(draw(0), draw(1), draw(2));
  p.log_weight += max_log + std::log(eta);
  p.map.InsertScan(scan, p.pose, insertion);
  p.trajectory = std::make_shared<const TrajectoryStep>(TrajectoryStep{p.pose, scan_index, p.trajectory});
}

// Low-variance (systematic) resampling when N_eff = 1 / sum w_i^2 < threshold * N (Grisetti 2007 eq. 19).
void Rbpf::Impl::Resample(RbpfStats* stats) {
  double max_log = -1e300;
  for (const Particle& p : particles) max_log = std::max(max_log, p.log_weight);
  std::vector<double> w(particles.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) sum += w[i] = std::exp(particles[i].log_weight - max_log);
  double sum_sq = 0.0;
  for (double& x : w) {
    x /= sum;
    sum_sq += x * x;
  }
  best = static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());
  const double n_eff = 1.0 / sum_sq;
  if (n_eff >= options.resample_threshold * static_cast<double>(particles.size())) {
    for (std::size_t i = 0; i < particles.size(); ++i) particles[i].log_weight = std::log(w[i]);
    return;
  }
  ++stats->resamplings;
  const double n = static_cast<double>(particles.size());
  std::uniform_real_distribution<double> u(0.0, 1.0 / n);
  double target = u(rng), cumulative = w[0];
  std::vector<Particle> next;
  next.reserve(particles.size());
  std::size_t i = 0;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    while (target > cumulative && i + 1 < particles.size()) cumulative += w[++i];
    next.push_back(particles[i]);
    next.back().log_weight = 0.0;
    if (static_cast<int>(i) == best) best = static_cast<int>(k);
    target += 1.0 / n;
  }
  particles = std::move(next);
}

Rbpf::Rbpf(const RbpfOptions& options) {
  options.Validate().ThrowIfError();
  impl_ = std::make_unique<Impl>(options);
  stats_.particles = options.particles;
}

Rbpf::~Rbpf() = default;

void Rbpf::AddScan(const msg::LaserScan& scan, const Pose2& odometry) {
  Impl& m = *impl_;
  const int index = static_cast<int>(m.odometry.size());
  m.odometry.push_back(odometry);
  ++stats_.scans;
  if (m.particles.empty()) {
    Particle first{odometry, 0.0, internal::TiledMap(m.grid, m.field), nullptr};
    first.map.InsertScan(scan, odometry, m.insertion);
    first.trajectory = std::make_shared<const TrajectoryStep>(TrajectoryStep{odometry, index, nullptr});
    m.particles.assign(static_cast<std::size_t>(m.options.particles), first);  // maps shared, not copied
    m.last_update_odometry = odometry;
    return;
  }
  const Pose2 since = m.last_update_odometry.between(odometry);
  if (since.translation().norm() < m.options.linear_update && std::abs(since.theta()) < m.options.angular_update) {
    return;
  }
  std::vector<Eigen::Vector2d> points = ScanPoints(scan, m.options.max_range);
  std::vector<Eigen::Vector2d> sparse;
  for (std::size_t i = 0; i < points.size(); i += static_cast<std::size_t>(m.options.likelihood_skip)) {
    sparse.push_back(points[i]);
  }
  if (sparse.size() < 10) return;  // nothing to match: keep accumulating odometry
  for (Particle& p : m.particles) m.UpdateParticle(p, m.last_update_odometry, odometry, scan, sparse, index);
  m.Resample(&stats_);
  m.last_update_odometry = odometry;
  ++stats_.updates;
  if (stats_.updates % 25 == 0) {
    Finish();  // refreshes the tile statistics
  }
}

void Rbpf::Finish() {
  std::vector<const internal::TiledMap::Tile*> tiles;
  for (const Particle& p : impl_->particles) p.map.CollectTiles(&tiles);
  std::sort(tiles.begin(), tiles.end());
  stats_.live_tiles = static_cast<std::size_t>(std::unique(tiles.begin(), tiles.end()) - tiles.begin());
  stats_.tile_bytes = stats_.live_tiles * sizeof(internal::TiledMap::Tile);
  stats_.peak_tile_bytes = std::max(stats_.peak_tile_bytes, stats_.tile_bytes);
}

std::vector<Pose2> Rbpf::Trajectory() const {
  const Impl& m = *impl_;
  std::vector<const TrajectoryStep*> steps;
  if (!m.particles.empty()) {
    for (const TrajectoryStep* s = m.particles[static_cast<std::size_t>(m.best)].trajectory.get(); s != nullptr;
         s = s->parent.get()) {
      steps.push_back(s);
    }
  }
  if (steps.empty()) return {};  // no scan yet
  std::reverse(steps.begin(), steps.end());
  std::vector<internal::UpdatePose> updates;
  updates.reserve(steps.size());
  for (const TrajectoryStep* s : steps) updates.push_back({s->scan, s->pose});
  return internal::BlendBetweenUpdates(m.odometry, updates);
}

grid::OccupancyGrid Rbpf::BuildMap() const {
  const Impl& m = *impl_;
  if (m.particles.empty()) return grid::OccupancyGrid(m.grid);
  return m.particles[static_cast<std::size_t>(m.best)].map.ToGrid();
}

}  // namespace semnav::slam
