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
#include <csf/perception/laser_localizer.hpp>
#include <csf/perception/pole_lines.hpp>
#include <csf/plugin.hpp>

#include "field_maps.hpp"
#include "parameter_table.hpp"

namespace csf::localization {
namespace {

using perception::LaserLocalizerConfig;
using perception::LineExtractionConfig;
using perception::LineMatchingConfig;
using perception::PoleLineConfig;
using perception::PoseFilterConfig;

const std::vector<RealParameter<LaserLocalizerConfig>> kLocalizer = {
    {"start_position_sigma", "m", "1σ of the start pose's position", 1e-4, 10,
     &LaserLocalizerConfig::start_position_sigma},
    {"start_heading_sigma", "rad", "1σ of the start pose's heading", 1e-4, 3.2,
     &LaserLocalizerConfig::start_heading_sigma},
    {"lost_sigma", "m", "beyond this position σ the pose is reported as not localized", 1e-3, 100,
     &LaserLocalizerConfig::lost_sigma},
};
const std::vector<IntegerParameter<LaserLocalizerConfig>> kLocalizerInts = {
    {"reinit_after", "consecutive rejected matches after which the filter is reset to the match", 1,
     1e6, &LaserLocalizerConfig::reinit_after},
};
const std::vector<RealParameter<LineExtractionConfig>> kExtraction = {
    {"line_max_gap", "m", "neighbouring scan points farther apart start a new line", 0.01, 5,
     &LineExtractionConfig::max_gap},
    {"line_split_distance", "m", "split a segment where a point is farther from its chord", 1e-3, 1,
     &LineExtractionConfig::split_distance},
    {"line_merge_angle", "rad", "merge neighbouring segments closer in direction than this", 0, 1.6,
     &LineExtractionConfig::merge_angle},
    {"line_min_length", "m", "shorter lines are not walls (robots are about 0.45 m)", 0.01, 20,
     &LineExtractionConfig::min_length},
};
const std::vector<IntegerParameter<LineExtractionConfig>> kExtractionInts = {
    {"line_min_points", "lines of fewer scan points are dropped", 2, 1e5,
     &LineExtractionConfig::min_points},
};
const std::vector<RealParameter<LineMatchingConfig>> kMatching = {
    {"match_gate_angle", "rad", "a scan line matches a model line this close in direction", 1e-3,
     1.6, &LineMatchingConfig::gate_angle},
    {"match_gate_distance", "m", "... and this close in distance", 1e-3, 10,
     &LineMatchingConfig::gate_distance},
    {"match_max_rms", "m", "a match with larger point residuals is refused", 1e-4, 1,
     &LineMatchingConfig::max_rms},
    {"match_min_sigma", "m", "floor of the match's position σ", 1e-5, 1,
     &LineMatchingConfig::min_sigma},
};
const std::vector<RealParameter<PoseFilterConfig>> kFilter = {
    {"odometry_translation_sigma", "", "odometry error: share of the distance, 1σ", 0, 1,
     &PoseFilterConfig::translation_sigma},
    {"odometry_lateral_sigma", "m/m", "odometry error sideways per metre travelled, 1σ", 0, 1,
     &PoseFilterConfig::lateral_sigma},
    {"odometry_rotation_sigma", "", "odometry error: share of the turned angle, 1σ", 0, 1,
     &PoseFilterConfig::rotation_sigma},
    {"odometry_rotation_per_metre", "rad/m", "heading error per metre travelled, 1σ", 0, 1,
     &PoseFilterConfig::rotation_per_metre},
    {"odometry_heading_drift", "rad/sqrt(s)", "heading random walk", 0, 1,
     &PoseFilterConfig::heading_drift},
    {"innovation_gate", "", "Mahalanobis gate (χ², 3 degrees of freedom) for a scan match", 0.1,
     1e6, &PoseFilterConfig::gate},
};
const std::vector<RealParameter<PoleLineConfig>> kPoles = {
    {"pole_spacing", "m", "the known distance between neighbouring poles (2002)", 0.05, 5,
     &PoleLineConfig::pole_spacing},
    {"pole_spacing_tolerance", "m", "a gap within this of the spacing is a virtual line", 1e-3, 1,
     &PoleLineConfig::spacing_tolerance},
    {"pole_min_length", "m", "shorter candidate lines are not matched", 0.05, 20,
     &PoleLineConfig::min_length},
};
const std::vector<IntegerParameter<PoleLineConfig>> kPoleInts = {
    {"pole_min_virtual_lines", "candidate lines of fewer virtual lines are not matched", 1, 1000,
     &PoleLineConfig::min_virtual_lines},
};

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
    const LaserLocalizerConfig d;
    declare(spec, d, kLocalizer, kLocalizerInts);
    declare(spec, d.extraction, kExtraction, kExtractionInts);
    declare(spec, d.matching, kMatching);
    declare(spec, d.filter, kFilter);
    declare(spec, PoleLineConfig{}, kPoles, kPoleInts);
    return spec.requires_<model::Odometry>()
        .requires_<model::LaserScan>()
        .provides<model::SelfLocalization>();
  }

  void configure(const Parameters& p) override {
    LaserLocalizerConfig config;
    read(p, config, kLocalizer, kLocalizerInts);
    read(p, config.extraction, kExtraction, kExtractionInts);
    read(p, config.matching, kMatching);
    read(p, config.filter, kFilter);
    PoleLineConfig poles;
    read(p, poles, kPoles, kPoleInts);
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
