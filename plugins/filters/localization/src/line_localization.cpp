// LineLocalization: scan lines matched with the field's line model, fused with odometry in a
// Kalman filter (paper III-A; perception::LaserLocalizer). On the walled field the lines are
// fitted to the scan points (perception::LineExtractor); on the 2002 field they are the candidate
// lines merged from the virtual lines between poles (perception::PoleLineExtractor), matched with
// the outline through the pole centres. Starts from a known pose: the kick-off placement.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>

#include <csf/component.hpp>
#include <csf/error.hpp>
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/parameter_binding.hpp>
#include <csf/perception/laser_localizer.hpp>
#include <csf/perception/pole_lines.hpp>
#include <csf/plugin.hpp>

#include "csf/localization/field_maps.hpp"

namespace csf::localization {
namespace {

using perception::LaserLocalizerConfig;
using perception::PoleLineConfig;

// The filter's parameters, bound to the library's config (nested: the line extraction, matching
// and pose filter parts) and to the pole extractor's.
const ParameterBindings<LaserLocalizerConfig> kLocalizer =
    ParameterBindings<LaserLocalizerConfig>()
        .real("start_position_sigma", &LaserLocalizerConfig::start_position_sigma, "m",
              "1σ of the start pose's position", {1e-4, 10})
        .real("start_heading_sigma", &LaserLocalizerConfig::start_heading_sigma, "rad",
              "1σ of the start pose's heading", {1e-4, 3.2})
        .real("lost_sigma", &LaserLocalizerConfig::lost_sigma, "m",
              "beyond this position σ the pose is reported as not localized", {1e-3, 100})
        .integer("reinit_after", &LaserLocalizerConfig::reinit_after,
                 "consecutive rejected matches after which the filter is reset to the match",
                 {1, 1e6})
        // Line extraction.
        .real("line_max_gap", [](auto& c) -> auto& { return c.extraction.max_gap; }, "m",
              "neighbouring scan points farther apart start a new line", {0.01, 5})
        .real("line_split_distance", [](auto& c) -> auto& { return c.extraction.split_distance; },
              "m", "split a segment where a point is farther from its chord", {1e-3, 1})
        .real("line_merge_angle", [](auto& c) -> auto& { return c.extraction.merge_angle; }, "rad",
              "merge neighbouring segments closer in direction than this", {0, 1.6})
        .real("line_min_length", [](auto& c) -> auto& { return c.extraction.min_length; }, "m",
              "shorter lines are not walls (robots are about 0.45 m)", {0.01, 20})
        .integer("line_min_points", [](auto& c) -> auto& { return c.extraction.min_points; },
                 "lines of fewer scan points are dropped", {2, 1e5})
        // Line matching.
        .real("match_gate_angle", [](auto& c) -> auto& { return c.matching.gate_angle; }, "rad",
              "a scan line matches a model line this close in direction", {1e-3, 1.6})
        .real("match_gate_distance", [](auto& c) -> auto& { return c.matching.gate_distance; }, "m",
              "... and this close in distance", {1e-3, 10})
        .real("match_max_rms", [](auto& c) -> auto& { return c.matching.max_rms; }, "m",
              "a match with larger point residuals is refused", {1e-4, 1})
        .real("match_min_sigma", [](auto& c) -> auto& { return c.matching.min_sigma; }, "m",
              "floor of the match's position σ", {1e-5, 1})
        // Pose filter.
        .real("odometry_translation_sigma",
              [](auto& c) -> auto& { return c.filter.translation_sigma; }, "",
              "odometry error: share of the distance, 1σ", {0, 1})
        .real("odometry_lateral_sigma", [](auto& c) -> auto& { return c.filter.lateral_sigma; },
              "m/m", "odometry error sideways per metre travelled, 1σ", {0, 1})
        .real("odometry_rotation_sigma", [](auto& c) -> auto& { return c.filter.rotation_sigma; },
              "", "odometry error: share of the turned angle, 1σ", {0, 1})
        .real("odometry_rotation_per_metre",
              [](auto& c) -> auto& { return c.filter.rotation_per_metre; }, "rad/m",
              "heading error per metre travelled, 1σ", {0, 1})
        .real("odometry_heading_drift", [](auto& c) -> auto& { return c.filter.heading_drift; },
              "rad/sqrt(s)", "heading random walk", {0, 1})
        .real("innovation_gate", [](auto& c) -> auto& { return c.filter.gate; }, "",
              "Mahalanobis gate (χ², 3 degrees of freedom) for a scan match", {0.1, 1e6});
const ParameterBindings<PoleLineConfig> kPoles =
    ParameterBindings<PoleLineConfig>()
        .real("pole_spacing", &PoleLineConfig::pole_spacing, "m",
              "the known distance between neighbouring poles (2002)", {0.05, 5})
        .real("pole_spacing_tolerance", &PoleLineConfig::spacing_tolerance, "m",
              "a gap within this of the spacing is a virtual line", {1e-3, 1})
        .real("pole_min_length", &PoleLineConfig::min_length, "m",
              "shorter candidate lines are not matched", {0.05, 20})
        .integer("pole_min_virtual_lines", &PoleLineConfig::min_virtual_lines,
                 "candidate lines of fewer virtual lines are not matched", {1, 1000});

// The candidate lines of the pole field, in the form the matcher takes (no points: the pole
// centres are the lines' only evidence).
perception::LineSource pole_lines(const PoleLineConfig& config) {
  auto extractor = std::make_shared<perception::PoleLineExtractor>(config);
  return [extractor](const model::LaserScan& scan) {
    return perception::from_scan_lines(extractor->extract(scan).matched);
  };
}

class LineLocalization : public Component {
 public:
  static ComponentSpec describe() {
    ComponentSpec spec("LineLocalization", ComponentKind::filter);
    spec.summary(
            "Own pose from laser lines matched with the field's line model, fused with odometry "
            "in a Kalman filter (paper III-A); walls (2001) or virtual lines between poles (2002)")
        .parameter(ParameterSpec::enumeration("field", "2001", {"2001", "2002"},
                                              "2001: walls; 2002: poles"))
        .parameter(ParameterSpec::real("start_x", 0.0, "m", "start pose (kick-off placement)")
                       .range(-20, 20))
        .parameter(ParameterSpec::real("start_y", 0.0, "m", "start pose").range(-20, 20))
        .parameter(ParameterSpec::real("start_theta", 0.0, "rad", "start pose").range(-7, 7))
        // MCL takes a seed; this filter is deterministic but accepts one, so a setup can swap
        // the two components without editing parameters.
        .parameter(ParameterSpec::integer("seed", 0, "unused (deterministic filter)"));
    kLocalizer.declare(spec, LaserLocalizerConfig{});
    kPoles.declare(spec, PoleLineConfig{});
    return spec.requires_<model::Odometry>()
        .requires_<model::LaserScan>()
        .provides<model::SelfLocalization>();
  }

  void configure(const Parameters& p) override {
    LaserLocalizerConfig config;
    kLocalizer.read(p, config);
    PoleLineConfig poles;
    kPoles.read(p, poles);
    const sim::Field field = sim::Field::of_rules(p.string("field"));
    const model::Pose2D start{p.real("start_x"), p.real("start_y"), p.real("start_theta")};
    try {
      localizer_.emplace(
          line_model(field), start, config,
          field.boundary == sim::Boundary::poles ? pole_lines(poles) : perception::LineSource{});
    } catch (const Error& e) {
      // The library names its own key ("laser_localizer.…"); say which component it was.
      throw Error(ErrorCode::parameter_range, fmt::format("LineLocalization: {}", e.what()));
    }
  }

  void tick(Context& ctx) override {
    // One update per scan; the odometry of the same cycle is the motion since the last one.
    if (!ctx.updated<model::LaserScan>() || !ctx.updated<model::Odometry>()) return;
    ctx.write<model::SelfLocalization>() =
        localizer_->update(ctx.read<model::Odometry>(), ctx.read<model::LaserScan>());
  }

 private:
  std::optional<perception::LaserLocalizer> localizer_;
};

}  // namespace
}  // namespace csf::localization

CSF_COMPONENT(csf::localization::LineLocalization);
