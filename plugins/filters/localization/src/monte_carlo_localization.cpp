// MonteCarloLocalization: the particle filter of perception::MonteCarloLocalizer (paper III-A:
// adopted so localization "will still be applicable, even if the number of poles will be cut in
// half"), weighing laser beams in a likelihood field of the wall faces and all the rules' poles.
//
// The camera's goal sightings (csf.model.GoalPercept: bearing and colour) weigh the particles
// too, so the filter never settles on the mirrored pose (docs/perception_mcl.md).
//
// Start: at the given pose (`start = pose`, the kick-off placement), or globally over the own
// half (`own_half`: the kick-off rule puts every robot there, which also breaks the field's point
// symmetry) or the whole field (`field`).
#include <fmt/format.h>

#include <memory>
#include <optional>

#include <csf/component.hpp>
#include <csf/error.hpp>
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/parameter_binding.hpp>
#include <csf/perception/mcl.hpp>
#include <csf/plugin.hpp>

#include "csf/localization/field_maps.hpp"

namespace csf::localization {
namespace {

using perception::LikelihoodFieldConfig;
using perception::MclConfig;

const ParameterBindings<MclConfig> kMcl =
    ParameterBindings<MclConfig>()
        .real("alpha_trans_per_trans", &MclConfig::alpha_trans_per_trans, "m/m",
              "odometry motion noise: translation per translation", {0, 10})
        .real("alpha_trans_per_rot", &MclConfig::alpha_trans_per_rot, "m/rad",
              "odometry motion noise: translation per rotation", {0, 10})
        .real("alpha_rot_per_rot", &MclConfig::alpha_rot_per_rot, "rad/rad",
              "odometry motion noise: rotation per rotation", {0, 10})
        .real("alpha_rot_per_trans", &MclConfig::alpha_rot_per_trans, "rad/m",
              "odometry motion noise: rotation per translation", {0, 10})
        .real("resample_threshold", &MclConfig::resample_threshold, "",
              "resample below this effective share of the particles", {0, 1})
        .real("alpha_slow", &MclConfig::alpha_slow, "",
              "Augmented MCL: long-term likelihood average rate", {0, 1})
        .real("alpha_fast", &MclConfig::alpha_fast, "",
              "Augmented MCL: short-term likelihood average rate", {0, 1})
        .real("injection_ratio", &MclConfig::injection_ratio, "",
              "random particles when w_fast < ratio · w_slow", {0, 10})
        .real("max_random_share", &MclConfig::max_random_share, "",
              "at most this share of random particles per update", {0, 1})
        .real("occlusion_range", &MclConfig::occlusion_range, "m",
              "only beams ending this far away judge whether the robot is lost", {0, 8})
        .real("beam_exponent", &MclConfig::beam_exponent, "",
              "tempering: the scan's log-likelihood is scaled by this", {0.01, 1})
        .real("min_range", &MclConfig::min_range, "m",
              "beams shorter than this are left out (a robot touching this one)", {0, 8})
        .integer("min_beams", &MclConfig::min_beams, "a scan with fewer usable beams is skipped",
                 {1, 10000})
        .real("goal_sigma", &MclConfig::goal_sigma, "rad",
              "added to a goal sighting's bearing σ (blob errors)", {0, 3.2})
        .real("goal_outlier", &MclConfig::goal_outlier, "",
              "uniform share of the goal bearing model (a wrong blob)", {0, 1})
        .real("goal_flip_evidence", &MclConfig::goal_flip_evidence, "",
              "log evidence for the mirrored cloud at which it is flipped", {0, 1e6})
        .integer("particles", &MclConfig::particles, "particles while tracking", {10, 1e6})
        .integer("global_particles", &MclConfig::global_particles, "particles for a global start",
                 {10, 1e7})
        .integer("beams", &MclConfig::beams, "laser beams per measurement update", {1, 10000});
const ParameterBindings<LikelihoodFieldConfig> kField =
    ParameterBindings<LikelihoodFieldConfig>()
        .real("map_resolution", &LikelihoodFieldConfig::resolution, "m",
              "cell size of the likelihood field", {1e-3, 1})
        .real("sigma_hit", &LikelihoodFieldConfig::sigma_hit, "m",
              "σ of a beam end point around the nearest obstacle", {1e-3, 5})
        .real("z_hit", &LikelihoodFieldConfig::z_hit, "",
              "weight of the Gaussian part of the beam model", {0, 1})
        .real("z_rand", &LikelihoodFieldConfig::z_rand, "",
              "weight of the uniform part (robots, misses)", {0, 1})
        .real("sigma_behind", &LikelihoodFieldConfig::sigma_behind, "m",
              "σ of an end point behind a wall face or inside a pole (only noise puts it there)",
              {1e-3, 5})
        .real("behind_tolerance", &LikelihoodFieldConfig::behind_tolerance, "m",
              "behind a surface, distances up to this are not scaled (laser noise)", {0, 1});

class MonteCarloLocalization : public Component {
 public:
  static ComponentSpec describe() {
    ComponentSpec spec("MonteCarloLocalization", ComponentKind::filter);
    spec.summary(
            "Own pose by Monte-Carlo localization in a likelihood field of the walls and poles; "
            "global start, recovery after being displaced (paper III-A)")
        .parameter(ParameterSpec::enumeration("field", "2001", {"2001", "2002"},
                                              "2001: walls; 2002: poles"))
        .parameter(ParameterSpec::enumeration(
            "start", "pose", {"pose", "own_half", "field"},
            "pose: around start_x/y/theta; own_half or field: global localization"))
        .parameter(ParameterSpec::real("start_x", 0.0, "m", "start pose").range(-20, 20))
        .parameter(ParameterSpec::real("start_y", 0.0, "m", "start pose").range(-20, 20))
        .parameter(ParameterSpec::real("start_theta", 0.0, "rad", "start pose").range(-7, 7))
        .parameter(ParameterSpec::real("start_sigma_xy", 0.05, "m", "spread around the start pose")
                       .range(1e-4, 10))
        .parameter(
            ParameterSpec::real("start_sigma_theta", 0.05, "rad", "spread around the start pose")
                .range(1e-4, 3.2))
        .parameter(ParameterSpec::integer("seed", 1, "random numbers; one seed, one run")
                       .range(0, 9.0e15));
    kMcl.declare(spec, MclConfig{});
    kField.declare(spec, LikelihoodFieldConfig{});
    return spec.requires_<model::Odometry>()
        .requires_<model::LaserScan>()
        .requires_<model::GoalPercept>()
        .provides<model::SelfLocalization>();
  }

  void configure(const Parameters& p) override {
    MclConfig config;
    kMcl.read(p, config);
    LikelihoodFieldConfig map_config;
    kField.read(p, map_config);
    const sim::Field field = sim::Field::of_rules(p.string("field"));
    const auto area = field.playing_area();
    config.region = {area.x_min, area.y_min, area.x_max, area.y_max};
    const std::string& start = p.string("start");
    if (start == "own_half") config.region.x_max = 0.0;  // own goal at −x
    // The goals' colours break the field's point symmetry (the laser alone cannot).
    perception::MclGoals goals;
    for (const auto end : {sim::End::own, sim::End::opponent}) {
      const auto goal = field.goal(end);
      (goal.colour == sim::GoalColour::yellow ? goals.yellow : goals.blue) = goal.centre;
    }
    config.goals = goals;
    try {
      mcl_.emplace(likelihood_map(field, map_config), config,
                   static_cast<std::uint64_t>(p.integer("seed")));
    } catch (const Error& e) {
      throw Error(ErrorCode::parameter_range, fmt::format("MonteCarloLocalization: {}", e.what()));
    }
    if (start == "pose") {
      mcl_->reset_at({p.real("start_x"), p.real("start_y"), p.real("start_theta")},
                     p.real("start_sigma_xy"), p.real("start_sigma_theta"));
    }
  }

  void tick(Context& ctx) override {
    if (!ctx.updated<model::LaserScan>() || !ctx.updated<model::Odometry>()) return;
    const auto& odometry = ctx.read<model::Odometry>();
    const auto& scan = ctx.read<model::LaserScan>();
    ctx.write<model::SelfLocalization>() =
        ctx.updated<model::GoalPercept>()
            ? mcl_->update(odometry, scan, ctx.read<model::GoalPercept>())
            : mcl_->update(odometry, scan);
  }

 private:
  std::optional<perception::MonteCarloLocalizer> mcl_;
};

}  // namespace
}  // namespace csf::localization

CSF_COMPONENT(csf::localization::MonteCarloLocalization);
