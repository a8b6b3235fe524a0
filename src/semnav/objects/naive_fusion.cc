// Seed 002 section 2.3 stage 5 / section 3.3: a new marker is plotted only when its planar distance to
// every previously plotted marker exceeds min_distance (15 cm). Every plot is an object of the map;
// nothing is ever merged or removed, which is why clusters of false positives survive (table 4).

#include <fmt/format.h>

#include "semnav/objects/internal/backends.h"

namespace semnav::objects::internal {
namespace {

class NaiveFusion final : public FusionBackend {
 public:
  explicit NaiveFusion(const NaiveFusionOptions& options) : options_(options) {}
  std::string name() const override { return "naive"; }

  void AddFrame(const FusionFrame& frame) override {
    for (const projection::ObjectObservation& observation : frame.observations) {
      if (FarFromEveryPlot(observation)) {
        MappedObject object;
        object.id = fmt::format("{}_{}", observation.class_name, plots_.size());
        object.class_name = observation.class_name;
        object.position = observation.position;
        object.size = observation.size;
        object.yaw = observation.yaw;
        object.confidence = observation.score;
        object.observations = 1;
        plots_.push_back(std::move(object));
      }
    }
  }

  std::vector<MappedObject> Objects() const override { return plots_; }

 private:
  bool FarFromEveryPlot(const projection::ObjectObservation& observation) const {
    for (const MappedObject& plot : plots_) {
      if (options_.same_class_only && plot.class_name != observation.class_name) continue;
      if ((plot.position.head<2>() - observation.position.head<2>()).norm() <= options_.min_distance) return false;
    }
    return true;
  }

  NaiveFusionOptions options_;
  std::vector<MappedObject> plots_;
};

}  // namespace

std::unique_ptr<FusionBackend> MakeNaiveFusion(const NaiveFusionOptions& options) {
  return std::make_unique<NaiveFusion>(options);
}

}  // namespace semnav::objects::internal
