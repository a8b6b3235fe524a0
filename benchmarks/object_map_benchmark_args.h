#pragma once

// Command line of object_map_benchmark (object_map_benchmark.cc): the arguments and the --set
// overrides of semnav's fusion and floor-ray options (ablations).

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "semnav/objects/map_builder.h"

namespace semnav::benchmark {

// --set key=value,...: semnav fusion options to vary (ablations); unknown keys are an error.
inline std::map<std::string, double> g_overrides;
// --set ray.key=value: floor-ray options of the semnav-rules monocular run (plotting-rule ablations).
inline std::map<std::string, double> g_ray_overrides;
// --list: every false positive and false negative of every run on stderr.
inline bool g_list = false;

inline void ApplyRayOverrides(projection::FloorRayOptions& o) {
  const std::map<std::string, double*> keys = {
      {"bottom_fraction", &o.bottom_fraction}, {"side_margin_px", &o.side_margin_px},
      {"bottom_margin_px", &o.bottom_margin_px}, {"pixel_sigma_u", &o.pixel_sigma_u},
      {"contact_error_fraction_v", &o.contact_error_fraction_v}, {"max_range", &o.max_range},
      {"pixel_sigma_v", &o.pixel_sigma_v},     {"relative_sigma_v", &o.relative_sigma_v},
      {"max_size_chi2", &o.size_check.max_chi2}};
  for (const auto& [key, value] : g_ray_overrides) {
    const auto it = keys.find(key);
    if (it == keys.end()) throw std::runtime_error("--set: unknown key ray." + key);
    *it->second = value;
  }
}

inline void ApplyOverrides(objects::SemnavFusionOptions& o) {
  const std::map<std::string, double*> keys = {{"blur_angular_speed", &o.blur_angular_speed},
                                               {"blur_evidence_weight", &o.blur_evidence_weight},
                                               {"blur_agree_chi2", &o.blur_agree_chi2},
                                               {"blur_confident_score", &o.blur_confident_score},
                                               {"exclusion_fraction", &o.exclusion_fraction},
                                               {"gate_chi2", &o.gate_chi2},
                                               {"log_odds_hit", &o.log_odds_hit},
                                               {"log_odds_miss", &o.log_odds_miss},
                                               {"remove_confirmed_below", &o.remove_confirmed_below},
                                               {"remove_tentative_below", &o.remove_tentative_below},
                                               {"cross_class_merge_fraction", &o.cross_class_merge_fraction},
                                               {"process_sigma", &o.process_sigma},
                                               {"cross_class_merge_chi2", &o.cross_class_merge_chi2}};
  for (const auto& [key, value] : g_overrides) {
    if (key == "confirm_observations") {
      o.confirm_observations = static_cast<int>(value);
      continue;
    }
    if (key == "blurred_agreements_to_grant") {
      o.blurred_agreements_to_grant = static_cast<int>(value);
      continue;
    }
    if (key == "absorb_gross_errors") {
      o.absorb_gross_errors = value != 0.0;
      continue;
    }
    if (key == "blur_agree_grants_creator") {
      o.blur_agree_grants_creator = value != 0.0;
      continue;
    }
    const auto it = keys.find(key);
    if (it == keys.end()) throw std::runtime_error("--set: unknown key " + key);
    *it->second = value;
  }
}

struct Args {
  int seeds = 10;
  int first_seed = 1;  // seeds first_seed .. first_seed + seeds - 1 (held-out checks: --first-seed 11)
  std::filesystem::path work = "/tmp/semnav_object_map_benchmark";
  std::vector<objects::ProjectionMode> modes = {objects::ProjectionMode::kMonoFloorRay,
                                                objects::ProjectionMode::kRgbdLookup};
  std::filesystem::path world;  // empty: the built-in office (sim::BuiltinWorldYaml)
  bool diagnose = false;
  bool timing_only = false;
  bool timing = true;
};

inline Args ParseArgs(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--seeds" && has_value) {
      args.seeds = std::stoi(argv[++i]);
    } else if (a == "--first-seed" && has_value) {
      args.first_seed = std::stoi(argv[++i]);
    } else if (a == "--work" && has_value) {
      args.work = argv[++i];
    } else if (a == "--modes" && has_value) {
      args.modes.clear();
      std::string list = argv[++i];
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        args.modes.push_back(objects::ParseProjectionMode(list.substr(start, end - start)).ValueOrThrow());
        start = end + 1;
      }
    } else if (a == "--set" && has_value) {
      const std::string list = argv[++i];
      for (std::size_t start = 0; start < list.size();) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, end - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos) throw std::runtime_error("--set: expected key=value, got " + item);
        const std::string key = item.substr(0, eq);
        (key.starts_with("ray.") ? g_ray_overrides[key.substr(4)] : g_overrides[key]) = std::stod(item.substr(eq + 1));
        start = end + 1;
      }
    } else if (a == "--world" && has_value) {
      args.world = argv[++i];
    } else if (a == "--list") {
      g_list = true;
    } else if (a == "--diagnose") {
      args.diagnose = true;
    } else if (a == "--no-timing") {
      args.timing = false;
    } else if (a == "--timing-only") {
      args.timing_only = true;
    } else {
      throw std::runtime_error("usage: object_map_benchmark [--seeds N] [--first-seed S] [--work DIR] [--world FILE] [--modes mono,rgbd,rgbd-cloud] "
                               "[--diagnose] [--timing-only] [--set key=value,...]");
    }
  }
  return args;
}

}  // namespace semnav::benchmark
