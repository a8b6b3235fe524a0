#include "semnav/sim/dataset.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/io/carmen_log.h"
#include "semnav/sim/scene.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace semnav::sim {
namespace {

class DatasetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new testing::TemporaryDirectory();
    world_ = new World(LoadBuiltinWorld().ValueOrThrow());
    SimulatorOptions options;
    options.route = Route{{{1.0, 6.0}, {3.0, 6.0}, {3.0, 3.0}}, 0.0};
    options.duration = 10.0;
    summary_ = Simulate(*world_, std::string(BuiltinWorldYaml()), options, tmp_->path() / "run").ValueOrThrow();
  }
  static void TearDownTestSuite() {
    delete world_;
    delete tmp_;
  }
  static testing::TemporaryDirectory* tmp_;
  static World* world_;
  static SimulationSummary summary_;
};
testing::TemporaryDirectory* DatasetTest::tmp_ = nullptr;
World* DatasetTest::world_ = nullptr;
SimulationSummary DatasetTest::summary_;

TEST_F(DatasetTest, IndexMatchesWhatWasSimulated) {
  Result<Dataset> dataset = LoadDataset(tmp_->path() / "run");
  ASSERT_TRUE(dataset.ok()) << dataset.error().ToString();
  ASSERT_NE(dataset->camera("rgbd"), nullptr);
  ASSERT_NE(dataset->camera("mono"), nullptr);
  EXPECT_EQ(dataset->camera("nope"), nullptr);
  const DatasetCamera& rgbd = *dataset->camera("rgbd");
  EXPECT_EQ(static_cast<int>(rgbd.frames.size()), summary_.rgbd_frames);
  EXPECT_TRUE(rgbd.has_depth);
  EXPECT_FALSE(dataset->camera("mono")->has_depth);
  EXPECT_EQ(rgbd.intrinsics.width, world_->rgbd.intrinsics.width);
  EXPECT_TRUE(rgbd.T_base_camera.isApprox(world_->rgbd.T_base_camera, 1e-9));
  for (const DatasetFrame& f : rgbd.frames) {
    EXPECT_TRUE(std::filesystem::exists(f.rgb)) << f.rgb;
    EXPECT_TRUE(std::filesystem::exists(f.depth)) << f.depth;
    // The camera pose is the base pose times the mount.
    EXPECT_TRUE(f.T_world_camera.isApprox(Pose3::FromPose2(f.T_world_base) * rgbd.T_base_camera, 1e-6));
    ASSERT_TRUE(LoadDetections(f.detections).ok());
  }
  Result<std::vector<GroundTruthObject>> objects = LoadGroundTruthObjects(dataset->objects);
  ASSERT_TRUE(objects.ok()) << objects.error().ToString();
  EXPECT_EQ(objects->size(), world_->objects.size());
  EXPECT_TRUE(std::filesystem::exists(dataset->map));
  // The CARMEN log reads back with the io module's reader: scans, odometry and ticks.
  io::CarmenReader reader(dataset->carmen_log);
  io::CarmenRecord record;
  int lasers = 0, odometry = 0, ticks = 0;
  while (reader.Next(&record)) {
    lasers += record.type == io::CarmenRecordType::kLaser;
    odometry += record.type == io::CarmenRecordType::kOdometry;
    ticks += record.type == io::CarmenRecordType::kWheelTicks;
  }
  EXPECT_EQ(lasers, summary_.scans);
  EXPECT_EQ(odometry, summary_.odometry_messages);
  EXPECT_EQ(ticks, summary_.odometry_messages);
}

TEST_F(DatasetTest, DepthImagesMatchTheWorldThroughTheStoredCalibration) {
  const Dataset dataset = LoadDataset(tmp_->path() / "run").ValueOrThrow();
  const DatasetCamera& rgbd = *dataset.camera("rgbd");
  const PinholeCamera camera = PinholeCamera::Create(rgbd.intrinsics).ValueOrThrow();
  const Scene scene(*world_);
  const DatasetFrame& frame = rgbd.frames[rgbd.frames.size() / 2];
  const cv::Mat depth = LoadDepthMetres(frame.depth, rgbd.depth_scale).ValueOrThrow();
  RenderOutput ideal;
  scene.Render(camera, frame.T_world_camera, false, 40.0, ideal);
  std::vector<double> errors;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const float d = depth.at<float>(v, u);
      if (d > 0.0f) errors.push_back(std::abs(d - ideal.depth.at<float>(v, u)));
    }
  }
  ASSERT_GT(errors.size(), depth.total() / 2);  // most pixels have depth
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.01);  // Kinect-like noise: millimetres at a few metres
}

TEST(DatasetLoadTest, BrokenIndexNamesTheFile) {
  testing::TemporaryDirectory tmp;
  ASSERT_TRUE(WriteFileAtomically(tmp.path() / "dataset.json", "{\"schema_version\": 1}").ok());
  Result<Dataset> dataset = LoadDataset(tmp.path());
  ASSERT_FALSE(dataset.ok());
  EXPECT_NE(dataset.error().file.find("dataset.json"), std::string::npos);
  EXPECT_FALSE(LoadDataset(tmp.path() / "missing").ok());
}

}  // namespace
}  // namespace semnav::sim
