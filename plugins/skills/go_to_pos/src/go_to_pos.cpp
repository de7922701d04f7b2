// GoToPos (paper V-B): follows a collision-free path to the preferred pose of the player's role
// (the strategic and supporting players' main skill, section IV-A), coordinated with the
// teammates' paths, and turns to the pose's heading once there. Its path goes to the teammates
// through csf.model.SkillOutbox (docs/skills.md).
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/field_scene.hpp>
#include <csf/skills/navigator.hpp>
#include <csf/skills/skill_parameters.hpp>
#include <optional>

namespace {

class GoToPos final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("GoToPos", csf::ComponentKind::skill);
    spec.summary("Drives on a collision-free, coordinated path to the role's preferred pose");
    csf::skills::declare_navigating_skill(spec, 0.8);
    spec.parameter(csf::ParameterSpec::boolean("face_heading", true,
                                               "turn to the preferred pose's heading there"));
    return spec;
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    navigator_.emplace(csf::skills::navigator_config(p));
    face_heading_ = p.boolean("face_heading");
  }

  void start(csf::Context&) override { navigator_->reset(); }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    const auto& role = context.read<csf::model::RoleState>();
    // No role yet (negotiation has not run): the player holds its place until it has one.
    const csf::model::Pose2D target =
        role.role == csf::model::Role::none
            ? world.self.pose()
            : role.preferred_pose[static_cast<std::size_t>(role.role)];
    csf::skills::NavigationRequest request =
        csf::skills::navigation_request(context, field_, world, target.position());
    if (face_heading_) request.heading = target.theta;
    request.keep_out.push_back(csf::skills::block_of(csf::skills::own_keep_out_area(field_)));
    const auto step = navigator_->step(request);
    context.write<csf::model::MotionCommand>() = step.command;
    auto& outbox = context.write<csf::model::SkillOutbox>();
    outbox.messages.clear();
    if (auto message = csf::skills::announcement_message(step)) {
      outbox.messages.push_back(std::move(*message));
    }
  }

 private:
  csf::sim::Field field_;
  std::optional<csf::skills::Navigator> navigator_;
  bool face_heading_ = true;
};

}  // namespace

CSF_PLUGIN("csf_skill_go_to_pos", "0.1.0");
CSF_COMPONENT(GoToPos);
