// Tests of the stand-in's world: the hinged door and the drawer move physically, objects
// rest, fall and can be grasped, identical seeds give identical frames, the face screen
// shows what it is given, the world file is checked strictly.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "bala/standin/world.h"

using namespace bala::standin;

namespace {
const std::string kSource = BALA_SOURCE_DIR;
std::shared_ptr<RobotModel> robot() {
  static auto m = RobotModel::fromUrdfFile(kSource + "/urdf/baxter_standin.urdf");
  return m;
}
WorldSettings settings() {
  static const WorldSettings s = loadWorldSettings(kSource + "/config/standin_world.yaml");
  return s;
}
}  // namespace

TEST(World, TheDoorsHingeTurnsWhenPushed) {
  World w(settings(), robot());
  const std::uint16_t door = w.doorId();
  const DoorSettings& d = settings().room.door;
  EXPECT_NEAR(w.doorAngle(), 0.0, 0.01);
  const Eigen::Vector3d hinge(settings().room.x_max + settings().room.wall_thickness / 2 - d.thickness / 2,
                              d.center_y - (d.width - 0.01) / 2, 0.0);
  const Eigen::Vector3d centre0 = w.bodyPose(door).translation();
  const double radius = (centre0 - hinge).head<2>().norm();
  // Push the free edge into the room, at handle height.
  const Eigen::Vector3d edge(centre0.x(), d.center_y + d.width / 2 - 0.1, 1.0);
  w.applyImpulse(door, Eigen::Vector3d(-4.0, 0.0, 0.0), edge);  // not so hard that it slams into its stop
  w.advance(1.0);
  const double angle = w.doorAngle();
  EXPECT_GT(angle, 0.15);
  // It turned about the hinge: the centre kept its distance from the axis and its height.
  const Eigen::Vector3d centre1 = w.bodyPose(door).translation();
  EXPECT_NEAR((centre1 - hinge).head<2>().norm(), radius, 0.01);
  EXPECT_NEAR(centre1.z(), centre0.z(), 0.01);
  EXPECT_LT(centre1.x(), centre0.x() - 0.02);  // into the room
  // Hinge friction stops it within its range.
  w.advance(8.0);
  EXPECT_LE(w.doorAngle(), d.max_angle + 0.05);
  EXPECT_NEAR(w.body(door).rigid != nullptr ? w.bodyLinearVelocity(door).norm() : 0.0, 0.0, 0.01);
  // Pushing it from the room side (along the leaf's outward normal) closes it again, but
  // not through the frame.
  w.applyImpulse(door, w.bodyPose(door).linear() * Eigen::Vector3d(12.0, 0.0, 0.0),
                 w.bodyPose(door) * Eigen::Vector3d(0, d.width / 2 - 0.1, 0));
  w.advance(3.0);
  EXPECT_LT(w.doorAngle(), angle);
  EXPECT_GT(w.doorAngle(), -0.05);
}

TEST(World, TheDrawerSlidesOutOnItsRail) {
  World w(settings(), robot());
  EXPECT_NEAR(w.drawerOpening(), 0.0, 0.005);
  const Eigen::Isometry3d cabinet = w.bodyPose(w.cabinetId());
  const Eigen::Vector3d out = cabinet.linear().col(0);  // the cabinet's front direction
  w.applyImpulse(w.drawerId(), 3.0 * out, w.bodyPose(w.drawerId()).translation());
  w.advance(1.5);
  EXPECT_GT(w.drawerOpening(), 0.1);
  EXPECT_LE(w.drawerOpening(), settings().cabinet.drawer_travel + 0.005);
  const Eigen::Vector3d lateral = w.bodyPose(w.drawerId()).translation() - cabinet.translation();
  EXPECT_NEAR(lateral.dot(cabinet.linear().col(1)), 0.0, 0.005);  // stays on its rail
}

TEST(World, ObjectsRestWhereTheWorldFilePutsThemAndAreInView) {
  World w(settings(), robot());
  w.advance(1.0);
  for (const ObjectPlacement& p : settings().objects) {
    const std::uint16_t id = w.findBody(p.name);
    ASSERT_NE(id, 0) << p.name;
    const Eigen::Vector3d at = w.bodyPose(id).translation();
    EXPECT_NEAR(at.x(), p.position.x(), 0.05) << p.name;
    EXPECT_NEAR(at.y(), p.position.y(), 0.05) << p.name;
    if (p.on == "table") {
      EXPECT_NEAR(at.z(), w.tableHeight(), 0.02) << p.name;
    }
    if (p.on == "floor" && p.kind != "broom") {
      EXPECT_NEAR(at.z(), 0.0, 0.02) << p.name;
    }
    EXPECT_LT(w.bodyLinearVelocity(id).norm(), 0.02) << p.name;
  }
  RenderTarget t;
  RenderOptions o = w.renderOptions("head_camera");
  o.object_ids = true;
  w.render("head_camera", 640, 400, o, &t);
  std::set<std::string> seen;
  for (const VisibleObject& v : w.visibleObjects(t, 20)) seen.insert(v.name);
  for (const char* name : {"phone", "cup", "bottle", "apple", "knife", "bread", "book", "keyboard", "cloth", "lamp",
                           "plant", "broom", "door", "table", "chair", "cabinet", "floor"})
    EXPECT_TRUE(seen.count(name)) << name << " not in the head camera's view";
}

TEST(World, ObjectsFallAndGraspsCarryThem) {
  World w(settings(), robot());
  const std::uint16_t ball = w.findBody("ball");
  Eigen::Isometry3d up = w.bodyPose(ball);
  const double rest_z = up.translation().z();  // on the table or the floor
  up.translation().z() = 1.2;
  w.setBodyPose(ball, up);
  w.advance(0.3);
  EXPECT_LT(w.bodyPose(ball).translation().z(), 1.2 - 0.3);
  w.advance(3.0);
  EXPECT_NEAR(w.bodyPose(ball).translation().z(), rest_z, 0.01);

  // Grasp the phone with the left gripper link (kinematic) and swing the arm: it follows.
  const std::uint16_t phone = w.findBody("phone");
  const std::uint16_t hand = w.linkBody("left_hand");
  ASSERT_NE(hand, 0);
  const Eigen::Isometry3d relative = w.bodyPose(hand).inverse() * w.bodyPose(phone);
  const int grasp = w.grasp(hand, phone);
  ASSERT_GT(grasp, 0);
  EXPECT_TRUE(w.isHeld(phone));
  EXPECT_EQ(w.grasp(hand, phone), 0);  // already held
  std::vector<double> q = w.jointPositions();
  const int s1 = robot()->variableIndex("left_s1");
  for (int i = 0; i < 100; ++i) {
    q[s1] -= 0.004;  // lift the arm slowly
    w.setJointPositions(q);
    w.step();
  }
  w.advance(0.2);
  const Eigen::Isometry3d now = w.bodyPose(hand).inverse() * w.bodyPose(phone);
  EXPECT_NEAR((now.translation() - relative.translation()).norm(), 0.0, 0.02);
  const double held_z = w.bodyPose(phone).translation().z();
  EXPECT_TRUE(w.release(grasp));
  EXPECT_FALSE(w.release(grasp));
  w.advance(0.3);
  EXPECT_LT(w.bodyPose(phone).translation().z(), held_z - 0.1);
}

TEST(World, IdenticalSeedsGiveIdenticalFrames) {
  WorldSettings s = settings();
  s.render.noise_stddev = 3.0f;
  auto run = [&](std::uint64_t seed) {
    s.seed = seed;
    World w(s, robot());
    w.applyImpulse(w.findBody("ball"), Eigen::Vector3d(-0.5, 0.2, 0.0), w.bodyPose(w.findBody("ball")).translation());
    w.applyImpulse(w.doorId(), Eigen::Vector3d(-5.0, 0.0, 0.0), w.bodyPose(w.doorId()).translation());
    RenderTarget t;
    std::vector<std::uint8_t> frames;
    for (int i = 0; i < 4; ++i) {
      w.advance(0.25);
      w.render("head_camera", 227, 227, w.renderOptions("head_camera"), &t);
      frames.insert(frames.end(), t.rgb.begin(), t.rgb.end());
    }
    return frames;
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // other noise
}

TEST(World, TheFaceScreenShowsTheGivenImage) {
  World w(settings(), robot());
  const Eigen::Isometry3d display = w.linkPose("display");
  const CameraIntrinsics k = CameraIntrinsics::fromHorizontalFov(320, 240, 0.6);
  const Eigen::Isometry3d view = lookAt(display.translation() + Eigen::Vector3d(1.5, 0.0, 0.1), display.translation());
  std::vector<std::uint8_t> green(1024 * 600 * 3, 0);
  for (std::size_t i = 0; i < green.size(); i += 3) green[i + 1] = 255;
  // The left half of the image red: it must appear on the viewer's left (the robot's right).
  for (int y = 0; y < 600; ++y)
    for (int x = 0; x < 512; ++x) {
      green[(y * 1024 + x) * 3] = 255;
      green[(y * 1024 + x) * 3 + 1] = 0;
    }
  w.setFaceImage(1024, 600, green.data(), 1024 * 3);
  RenderTarget t;
  w.renderView(k, view, RenderOptions(), &t);
  double u, v;
  const Eigen::Vector3d centre_in_camera = view.inverse() * display.translation();
  ASSERT_TRUE(k.project(centre_in_camera, &u, &v));
  auto pixel = [&](int du) { return &t.rgb[(static_cast<std::size_t>(std::lround(v)) * t.width + std::lround(u) + du) * 3]; };
  const std::uint8_t* right = pixel(+10);
  const std::uint8_t* left = pixel(-10);
  EXPECT_GT(right[1], 200);
  EXPECT_LT(right[0], 40);
  EXPECT_GT(left[0], 200);
  EXPECT_LT(left[1], 40);
}

TEST(WorldSettings, UnknownKeysAndBadValuesAreReportedWithTheirPath) {
  auto error = [](const std::string& yaml) {
    try {
      parseWorldSettings(yaml, "w.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("room: {colour: [1, 1, 1]}"), "w.yaml: room.colour: unknown key");
  EXPECT_NE(error("objects: [{kind: cupp, position: [0, 0, 0]}]").find("objects[0].kind: unknown kind 'cupp'"),
            std::string::npos);
  EXPECT_NE(error("table: {height: tall}").find("table.height: expected a number"), std::string::npos);
  EXPECT_NE(error("room: {floor: {pattern: marble}}").find("room.floor.pattern"), std::string::npos);
  EXPECT_NE(error("objects: [{kind: cup}, {kind: cup}]").find("duplicate object name"), std::string::npos);
  EXPECT_NE(error("physics: {step: 0}").find("physics.step"), std::string::npos);
  EXPECT_NE(error("[1, 2").find("not valid YAML"), std::string::npos);
  EXPECT_EQ(error(""), "no error");  // everything has a default
  EXPECT_THROW(loadWorldSettings("/nonexistent.yaml"), std::runtime_error);
}

TEST(World, PhysicsStepIsFixedAndTimeAdvances) {
  World w(settings(), robot());
  EXPECT_DOUBLE_EQ(w.time(), 0.0);
  w.advance(0.5);
  EXPECT_EQ(w.stepCount(), 120u);
  EXPECT_NEAR(w.time(), 0.5, 1e-9);
  EXPECT_EQ(w.cameraNames().size(), 4u);
  EXPECT_THROW(w.cameraSpec("tail_camera"), std::out_of_range);
  EXPECT_THROW(w.linkPose("tail"), std::out_of_range);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
