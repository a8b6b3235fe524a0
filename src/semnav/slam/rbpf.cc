#include "semnav/slam/rbpf.h"
namespace semnav::slam {
struct Rbpf::Impl {};
Status RbpfOptions::Validate() const { return Status::Ok(); }
Rbpf::Rbpf(const RbpfOptions&) { throw SemnavError(MakeError(ErrorCode::kUnsupported, "rbpf: TODO")); }
Rbpf::~Rbpf() = default;
void Rbpf::AddScan(const msg::LaserScan&, const Pose2&) {}
void Rbpf::Finish() {}
std::vector<Pose2> Rbpf::Trajectory() const { return {}; }
grid::OccupancyGrid Rbpf::BuildMap() const { return grid::OccupancyGrid(grid::OccupancyGridOptions{}); }
}  // namespace semnav::slam
