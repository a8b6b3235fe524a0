#include "semnav/objects/fusion.h"

#include <fmt/format.h>

#include <functional>
#include <map>

#include "semnav/objects/internal/backends.h"

namespace semnav::objects {
namespace {

struct BackendEntry {
  std::function<std::string(const FusionOptions&)> validate;
  std::function<std::unique_ptr<FusionBackend>(const FusionOptions&)> make;
};

const std::map<std::string, BackendEntry>& Registry() {
  static const std::map<std::string, BackendEntry> registry = {
      {"naive", {[](const FusionOptions& o) { return o.naive.Validate(); },
                 [](const FusionOptions& o) { return internal::MakeNaiveFusion(o.naive); }}},
      {"semnav", {[](const FusionOptions& o) { return o.semnav.Validate(); },
                  [](const FusionOptions& o) { return internal::MakeSemnavFusion(o.semnav); }}},
  };
  return registry;
}

}  // namespace

std::string NaiveFusionOptions::Validate() const {
  if (!(min_distance >= 0.0)) return "min_distance: must be >= 0";
  return {};
}

std::string SemnavFusionOptions::Validate() const {
  if (!(gate_chi2 > 0.0 && merge_chi2 >= 0.0)) return "gate_chi2/merge_chi2: must be > 0";
  if (!(max_association_distance > 0.0 && merge_distance >= 0.0)) {
    return "max_association_distance/merge_distance: must be > 0";
  }
  if (!(process_sigma >= 0.0 && min_sigma > 0.0)) return "process_sigma/min_sigma: must be >= 0 / > 0";
  if (!(log_odds_hit > 0.0 && log_odds_miss <= 0.0 && log_odds_max > 0.0)) {
    return "log_odds_hit/log_odds_miss/log_odds_max: need hit > 0, miss <= 0, max > 0";
  }
  if (!(exclusion_fraction >= 0.0 && blur_angular_speed >= 0.0)) {
    return "exclusion_fraction/blur_angular_speed: must be >= 0";
  }
  if (!(blur_evidence_weight >= 0.0 && blur_evidence_weight <= 1.0)) return "blur_evidence_weight: must be in [0, 1]";
  if (!(blur_agree_chi2 >= 0.0)) return "blur_agree_chi2: must be >= 0";
  if (confirm_observations < 1) return "confirm_observations: must be >= 1";
  if (blurred_agreements_to_grant < 0) return "blurred_agreements_to_grant: must be >= 0";
  if (!(blur_confident_score >= 0.0 && blur_confident_score <= 1.0)) return "blur_confident_score: must be in [0, 1]";
  if (!(remove_confirmed_below < 0.0 && remove_tentative_below < log_odds_hit)) {
    return "remove_confirmed_below/remove_tentative_below: need confirmed < 0 and tentative < log_odds_hit";
  }
  const std::string visibility_problem = visibility.Validate();
  if (!visibility_problem.empty()) return "visibility." + visibility_problem;
  return {};
}

std::vector<std::string> FusionBackendNames() {
  std::vector<std::string> names;
  for (const auto& [name, entry] : Registry()) names.push_back(name);
  return names;
}

Result<std::unique_ptr<FusionBackend>> CreateFusionBackend(const std::string& name, const FusionOptions& options) {
  const auto it = Registry().find(name);
  if (it == Registry().end()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("unknown fusion backend '{}' (known: {})", name, fmt::join(FusionBackendNames(), ", ")))
        .WithField("fusion");
  }
  const std::string problem = it->second.validate(options);
  if (!problem.empty()) {
    return MakeError(ErrorCode::kInvalidArgument, problem).WithField("fusion." + name);
  }
  return it->second.make(options);
}

}  // namespace semnav::objects
