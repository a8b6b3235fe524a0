#include "semnav/nav/target_resolver.h"

#include <gtest/gtest.h>

#include "semnav/nav/testing/grid_builders.h"

namespace semnav::nav {
namespace {

SemanticObject Object(int id, const std::string& cls, Eigen::Vector3d center, Eigen::Vector3d size, double yaw = 0) {
  SemanticObject o;
  o.id = id;
  o.class_name = cls;
  o.position = center;
  o.size = size;
  o.yaw = yaw;
  return o;
}

// An 8 m x 4 m room at 10 cm, split by a wall at x = 2.0 .. 2.1 with a gap only at y = 3.3 .. 3.8.
class ResolverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    map_.grid = testing::EmptyRoom(80, 40, 0.1);
    testing::FillBox(map_.grid, {2.0, 0.0}, {2.09, 3.29});
    Add(Object(1, "chair", {2.6, 0.5, 0.45}, {0.4, 0.4, 0.9}));  // 1.6 m away, but behind the wall
    Add(Object(2, "chair", {1.0, 2.8, 0.45}, {0.4, 0.4, 0.9}));  // 2.3 m away, same side
    Add(Object(3, "dining table", {5.0, 2.0, 0.375}, {1.6, 0.8, 0.75}));
    Add(Object(4, "cup", {5.3, 2.1, 0.805}, {0.09, 0.09, 0.11}));   // on the table
    Add(Object(5, "cup", {1.6, 0.6, 0.055}, {0.09, 0.09, 0.11}));   // on the floor, near the robot
    map_.rooms = RoomTable({{"801", "west", {{0, 0}, {2.05, 0}, {2.05, 4}, {0, 4}}},
                            {"802", "east", {{2.05, 0}, {8, 0}, {8, 4}, {2.05, 4}}}});
  }
  void Add(const SemanticObject& o) {
    map_.objects.push_back(o);
    if (o.BottomZ() < 0.3) {  // what the laser sees: the object's footprint is an obstacle
      testing::FillBox(map_.grid, (o.position - 0.5 * o.size).head<2>(), (o.position + 0.5 * o.size).head<2>());
    }
  }
  Result<ResolvedTarget> Resolve(const std::string& text, const Pose2& start = Pose2(1.0, 0.5, 0.0)) {
    costmap_ = std::make_unique<Costmap>(map_.grid, CostmapOptions{});
    auto field = CostField::Compute(*costmap_, start, PlannerOptions{});
    EXPECT_TRUE(field.ok());
    return ResolveTarget(ParseCommand(text).ValueOrThrow(), map_, *costmap_, *field, TargetResolverOptions{});
  }
  SemanticMap map_;
  std::unique_ptr<Costmap> costmap_;
};

TEST_F(ResolverTest, AmbiguityGoesToTheShorterPathNotTheCloserObject) {
  const auto target = Resolve("go to the chair");
  ASSERT_TRUE(target.ok()) << target.error().ToString();
  EXPECT_EQ(target->id, 2);  // chair 1 is nearer in a straight line (1.6 m vs 2.3 m)
  EXPECT_LT(target->path_cost, 3.0);
  EXPECT_NE(target->reason.find("nearest by path of 2 chairs"), std::string::npos) << target->reason;
  EXPECT_NE(target->reason.find("#1 "), std::string::npos) << target->reason;
  // The same command from the far side of the wall picks chair 1.
  const auto other = Resolve("the nearest chair", Pose2(3.5, 0.5, 0.0));
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other->id, 1);
}

TEST_F(ResolverTest, GoalIsSafeReachableAndFacesTheObject) {
  const auto target = Resolve("find a chair");
  ASSERT_TRUE(target.ok());
  const CellIndex goal = target->goal.cell;
  EXPECT_GE(costmap_->DistanceToObstacle(goal), 0.2 - 1e-9);
  EXPECT_LT(target->goal.distance_to_object, 1.0);
  const Eigen::Vector2d to_object = map_.objects[1].position.head<2>() - target->goal.pose.translation();
  EXPECT_NEAR(target->goal.pose.theta(), std::atan2(to_object.y(), to_object.x()), 1e-9);
}

TEST_F(ResolverTest, OnTheTableNarrowsTheCandidates) {
  const auto nearest = Resolve("bring me a cup");
  ASSERT_TRUE(nearest.ok());
  EXPECT_EQ(nearest->id, 5);  // the floor cup is much nearer
  const auto on_table = Resolve("the cup on the table");
  ASSERT_TRUE(on_table.ok()) << on_table.error().ToString();
  EXPECT_EQ(on_table->id, 4);
  EXPECT_NE(on_table->reason.find("the only one of 2 cups on a dining table"), std::string::npos) << on_table->reason;
  const auto none = Resolve("the chair on the table");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("none of the 2 chair(s) stands on a dining table"), std::string::npos);
}

TEST_F(ResolverTest, InRoomUsesRoomPolygons) {
  const auto east = Resolve("the chair in room 802");
  ASSERT_TRUE(east.ok()) << east.error().ToString();
  EXPECT_EQ(east->id, 1);
  const auto missing = Resolve("the table in room 801");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no dining table in room 801"), std::string::npos) << missing.error().message;
  const auto unknown_room = Resolve("the chair in room 899");
  EXPECT_NE(unknown_room.error().message.find("room 899 is neither in the room table"), std::string::npos);
}

TEST_F(ResolverTest, RoomByDoorPlateOrOutline) {
  DoorPlate plate;
  plate.number = "802";
  plate.position = {2.1, 3.9, 1.5};  // on the wall beside the gap, facing south-west-ish into 801
  plate.facing_yaw = -kPi / 2.0;
  plate.votes = plate.reads = 3;
  map_.door_plates.push_back(plate);
  const auto by_plate = Resolve("go to room 802");
  ASSERT_TRUE(by_plate.ok()) << by_plate.error().ToString();
  EXPECT_EQ(by_plate->class_name, "door plate");
  EXPECT_LT((by_plate->goal.pose.translation() - plate.position.head<2>()).norm(), 1.0);
  const auto by_outline = Resolve("go to room 801");
  ASSERT_TRUE(by_outline.ok()) << by_outline.error().ToString();
  EXPECT_EQ(by_outline->class_name, "room");
  EXPECT_TRUE(PolygonContains(map_.rooms.Find("801")->polygon, by_outline->goal.pose.translation()));
  const auto nowhere = Resolve("go to room 805");
  ASSERT_FALSE(nowhere.ok());
  EXPECT_NE(nowhere.error().message.find("rooms in the table: 801, 802"), std::string::npos);
}

TEST_F(ResolverTest, AMissingClassListsWhatTheMapHolds) {
  const auto target = Resolve("find a bottle");
  ASSERT_FALSE(target.ok());
  EXPECT_EQ(target.error().code, ErrorCode::kNotFound);
  EXPECT_EQ(target.error().message, "the map holds no bottle; it holds: chair x2, cup x2, dining table");
}

TEST_F(ResolverTest, UnreachableObjectsAreReported) {
  // Wall the gap: chair 1 and the table side become unreachable from the west.
  testing::FillBox(map_.grid, {2.0, 3.0}, {2.09, 4.0});
  const auto target = Resolve("the chair in room 802");
  ASSERT_FALSE(target.ok());
  EXPECT_EQ(target.error().code, ErrorCode::kGoalUnreachable);
  EXPECT_NE(target.error().message.find("no chair in room 802 can be reached: chair #1"), std::string::npos)
      << target.error().message;
}

}  // namespace
}  // namespace semnav::nav
