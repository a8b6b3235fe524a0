// Real data: `semnav build-map` on ../shared/datasets/rgbd/tum_fr1_rpy (TUM freiburg1_rpy as shared:
// every 4th frame of the sequence, all 174 of them used, every 2nd under a sanitizer; ground-truth poses) with a shared
// YOLO model, against the hand-picked approximate object points of its derived_approx_object_points.csv (issue 6).
// Those points are single surface pixels back-projected by hand (two views agree within 6 cm), not box centres, so the
// tolerances below are the size of half the object plus that agreement, not the map's accuracy.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Core>

#include "semnav/core/testing/shared_data.h"
#include "semnav/objects/objects_json.h"

namespace semnav::objects {
namespace {

namespace fs = std::filesystem;

// coco_class -> approximate point, from the csv (first row of each class; the monitor row is the
// middle monitor, nearest the camera).
std::map<std::string, Eigen::Vector3d> ApproximatePoints(const fs::path& csv) {
  std::ifstream in(csv);
  std::map<std::string, Eigen::Vector3d> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("coco_class", 0) == 0) continue;
    // coco_class,"description",x,y,z,"picked_in"
    const std::size_t open = line.find('"');
    const std::size_t close = line.find('"', open + 1);
    std::stringstream numbers(line.substr(close + 2));
    std::string x, y, z;
    std::getline(numbers, x, ',');
    std::getline(numbers, y, ',');
    std::getline(numbers, z, ',');
    points.emplace(line.substr(0, line.find(',')), Eigen::Vector3d(std::stod(x), std::stod(y), std::stod(z)));
  }
  return points;
}

int CountNear(const ObjectMapFile& map, const std::string& cls, const Eigen::Vector3d& point, double radius,
              double* nearest) {
  int count = 0;
  *nearest = 1e9;
  for (const MappedObject& o : map.objects) {
    if (o.class_name != cls) continue;
    const double d = (o.position - point).norm();
    *nearest = std::min(*nearest, d);
    count += d <= radius;
  }
  return count;
}

// Under a sanitizer (10-20x slower) every 2nd of the 174 frames: 87 still see the keyboard, the
// monitors, the mug and the chair several times each, so the same assertions hold.
#ifdef SEMNAV_SANITIZED
constexpr const char* kEvery = "2";
#else
constexpr const char* kEvery = "1";
#endif

TEST(TumObjectMapTest, Fr1RpyMapsTheKeyboardTheMainMonitorAndTheCupOnceNearTheirPoints) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const fs::path sequence = shared / "datasets" / "rgbd" / "tum_fr1_rpy";
  ::semnav::testing::TemporaryDirectory dir;
  const auto run = ::semnav::testing::RunCommand(
      ::semnav::testing::CliPath().string() + " build-map '" + sequence.string() + "' --detections '" +
      (::semnav::testing::SourceDir() / "models" / "yolox-nano.yaml").string() + "' --threads 2 --every " + kEvery +
      " --out '" + (dir.path() / "bundle").string() + "' 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto map = ReadObjectsJson(dir.path() / "bundle" / "objects.json");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  const auto points = ApproximatePoints(sequence / "derived_approx_object_points.csv");
  ASSERT_EQ(points.count("keyboard") + points.count("tv") + points.count("cup") + points.count("chair"), 4U);
  struct Expectation {
    const char* cls;
    double found_within;   // m: one mapped object of the class this close to the point
    double alone_within;   // m: and no second one of the class this close (no duplicate)
  };
  // Keyboard 45 cm wide, monitor 55 cm, mug 9 cm; the chair's point is on its backrest, which is
  // about 30 cm from the centre of a 50 cm chair box.
  for (const Expectation& e : {Expectation{"keyboard", 0.25, 0.8}, Expectation{"tv", 0.3, 0.6},
                               Expectation{"cup", 0.15, 0.3}, Expectation{"chair", 0.5, 0.5}}) {
    double nearest = 0.0;
    EXPECT_GE(CountNear(*map, e.cls, points.at(e.cls), e.found_within, &nearest), 1)
        << e.cls << ": nearest mapped one is " << nearest << " m from the point";
    EXPECT_EQ(CountNear(*map, e.cls, points.at(e.cls), e.alone_within, &nearest), 1) << e.cls << " duplicated";
  }
}

}  // namespace
}  // namespace semnav::objects
