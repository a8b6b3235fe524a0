#pragma once

// Factories of the fusion backends, wired into the registry in fusion.cc (a static library drops
// objects that only self-register, so the registry names its backends explicitly).

#include <memory>

#include "semnav/objects/fusion.h"

namespace semnav::objects::internal {

std::unique_ptr<FusionBackend> MakeNaiveFusion(const NaiveFusionOptions& options);
std::unique_ptr<FusionBackend> MakeSemnavFusion(const SemnavFusionOptions& options);

}  // namespace semnav::objects::internal
