// Representation identity and the blackboard.
#include <gtest/gtest.h>
#include <csf/blackboard.hpp>
#include <csf/model/all.hpp>

namespace {

struct Widget {
  double a = 1.5;
};
struct Mismatch {
  double a, b;
};

}  // namespace

CSF_REPRESENTATION(Widget, "test.Widget");
CSF_REPRESENTATION(Mismatch, "test.Widget");  // same name, other layout: a build mix-up

namespace {

TEST(Representation, IdsAreStableAndFoundByName) {
  const auto id = csf::representation_id<Widget>();
  EXPECT_EQ(csf::representation_id<Widget>(), id);
  EXPECT_EQ(csf::find_representation("test.Widget"), id);
  EXPECT_EQ(csf::representation_name(id), "test.Widget");
  EXPECT_EQ(csf::find_representation("test.NoSuchThing"), csf::kNoRepresentation);
  EXPECT_NE(csf::representation_id<csf::model::WorldModel>(),
            csf::representation_id<csf::model::MotionCommand>());
}

TEST(Representation, SameNameWithAnotherLayoutIsRefused) {
  (void)csf::representation_id<Widget>();
  try {
    (void)csf::representation_id<Mismatch>();
    FAIL() << "a second layout under one name must be refused";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::representation_mismatch);
    EXPECT_NE(std::string(e.what()).find("'test.Widget' registered twice with different layouts"),
              std::string::npos);
  }
}

TEST(Blackboard, HoldsOneDefaultConstructedInstancePerRepresentation) {
  csf::Blackboard bb;
  const auto ref = csf::RepresentationRef::of<Widget>();
  EXPECT_FALSE(bb.has(ref.id));
  EXPECT_THROW(bb.get<Widget>(), csf::Error);
  bb.ensure(ref);
  EXPECT_DOUBLE_EQ(bb.get<Widget>().a, 1.5);
  bb.get<Widget>().a = 3;
  bb.ensure(ref);  // idempotent: keeps the value
  EXPECT_DOUBLE_EQ(bb.get<Widget>().a, 3);
}

TEST(Blackboard, WriteStampsBelongToACycle) {
  csf::Blackboard bb;
  bb.begin_cycle(4);
  bb.put(Widget{2});
  const auto id = csf::representation_id<Widget>();
  EXPECT_TRUE(bb.written_this_cycle(id));
  bb.begin_cycle(5);
  EXPECT_FALSE(bb.written_this_cycle(id));
  EXPECT_DOUBLE_EQ(bb.get<Widget>().a, 2);  // values persist across cycles
}

TEST(Blackboard, MovesOwnership) {
  csf::Blackboard a;
  a.put(
      csf::model::MotionCommand{0.3, 0, 0, csf::model::Kick::strong, csf::model::Flippers::closed});
  csf::Blackboard b = std::move(a);
  EXPECT_DOUBLE_EQ(b.get<csf::model::MotionCommand>().v, 0.3);
  EXPECT_EQ(b.get<csf::model::MotionCommand>().kick, csf::model::Kick::strong);
}

TEST(Model, PoseCompositionAndAngles) {
  const csf::model::Pose2D robot{1.0, 2.0, std::numbers::pi / 2};
  const auto ahead = robot * csf::model::Pose2D{1.0, 0.0, 0.0};
  EXPECT_NEAR(ahead.x, 1.0, 1e-12);
  EXPECT_NEAR(ahead.y, 3.0, 1e-12);
  const auto local = robot.to_local({1.0, 3.0});
  EXPECT_NEAR(local.x(), 1.0, 1e-12);
  EXPECT_NEAR(local.y(), 0.0, 1e-12);
  EXPECT_NEAR(csf::model::normalize_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(csf::model::normalize_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
}

}  // namespace
