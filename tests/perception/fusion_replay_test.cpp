// The replay behind `csf fuse`: input lines (good and each kind of malformed), the config file,
// one output line per distinct t, rejected false balls (Fig. 7) and a round trip on a simulated
// minute against the ground truth.
#include "csf/perception/fusion_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "csf/error.hpp"
#include "perception/perception_test_util.hpp"

namespace csf::perception {
namespace {

using nlohmann::json;

FusionRecord parse_ok(const std::string& line) {
  auto r = parse_fusion_line(line, 1);
  if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
  return std::get_if<FusionRecord>(&r) ? std::get<FusionRecord>(r) : FusionRecord{};
}

std::string parse_error(const std::string& line, long n = 7) {
  auto r = parse_fusion_line(line, n);
  if (auto* e = std::get_if<std::string>(&r)) return *e;
  ADD_FAILURE() << "parsed: " << line;
  return {};
}

TEST(FusionReplayParse, GoodLine) {
  const auto r = parse_ok(R"({"t": 12.3, "robot": 2, "pose": [1, -2.5, 0.5], "ball": [3.0, 1.5],)"
                          R"( "players": [[1, 2], [3, 4, 0.1, 0.5, -0.2]]})");
  EXPECT_DOUBLE_EQ(r.t, 12.3);
  EXPECT_EQ(r.robot, 2);
  EXPECT_DOUBLE_EQ(r.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(r.pose.y, -2.5);
  EXPECT_DOUBLE_EQ(r.pose.theta, 0.5);
  ASSERT_TRUE(r.ball);
  EXPECT_DOUBLE_EQ(r.ball->x(), 3.0);
  ASSERT_EQ(r.players.size(), 2u);
  EXPECT_FALSE(r.players[0].motion);
  EXPECT_DOUBLE_EQ(r.players[0].position.y(), 2.0);
  ASSERT_TRUE(r.players[1].motion);
  EXPECT_DOUBLE_EQ((*r.players[1].motion)(1), 0.5);
  EXPECT_DOUBLE_EQ((*r.players[1].motion)(2), -0.2);
}

TEST(FusionReplayParse, NullBallAndNoPlayers) {
  const auto r = parse_ok(R"({"t": 0, "robot": 1, "pose": [0, 0, 0], "ball": null})");
  EXPECT_FALSE(r.ball);
  EXPECT_TRUE(r.players.empty());
  EXPECT_FALSE(parse_ok(R"({"t": 0, "robot": 1, "pose": [0, 0, 0]})").ball);
}

TEST(FusionReplayParse, MalformedLinesSayWhatIsWrong) {
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1, "pose": [0, 0]})"),
            "line 7: 'pose' must be an array of 3 numbers");
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1, "pose": [0, "a", 0]})"),
            "line 7: 'pose' must be an array of 3 numbers");
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1, "pose": [0, 1e999, 0]})")
                .rfind("line 7: a number is not finite (", 0),
            0u);
  EXPECT_EQ(parse_error(R"({"robot": 1, "pose": [0, 0, 0]})"), "line 7: missing 't'");
  EXPECT_EQ(parse_error(R"({"t": 1, "pose": [0, 0, 0]})"), "line 7: missing 'robot'");
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1})"), "line 7: missing 'pose'");
  EXPECT_EQ(parse_error(R"({"t": "1", "robot": 1, "pose": [0, 0, 0]})"),
            "line 7: 't' must be a number");
  EXPECT_EQ(parse_error(R"({"t": -1e999, "robot": 1, "pose": [0, 0, 0]})")
                .rfind("line 7: a number is not finite (", 0),
            0u);
  EXPECT_EQ(parse_error(R"({"t": NaN, "robot": 1, "pose": [0, 0, 0]})")
                .rfind("line 7: not valid JSON", 0),
            0u);
  const std::string robot = "line 7: 'robot' must be an integer from 1 to 255 (a shirt number)";
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": -1, "pose": [0, 0, 0]})"), robot);
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 0, "pose": [0, 0, 0]})"), robot);
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1.5, "pose": [0, 0, 0]})"), robot);
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": "2", "pose": [0, 0, 0]})"), robot);
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1, "pose": [0, 0, 0], "ball": [1]})"),
            "line 7: 'ball' must be an array of 2 numbers");
  EXPECT_EQ(parse_error(R"({"t": 1, "robot": 1, "pose": [0, 0, 0], "players": {}})"),
            "line 7: 'players' must be an array");
  EXPECT_EQ(
      parse_error(R"({"t": 1, "robot": 1, "pose": [0, 0, 0], "players": [[1, 2], [1, 2, 3]]})"),
      "line 7: 'players[1]' must be an array of 2 or 5 numbers");
  EXPECT_EQ(parse_error(R"([1, 2])", 3), "line 3: not a JSON object");
  EXPECT_EQ(parse_error(R"({"t": 1,)", 4).rfind("line 4: not valid JSON", 0), 0u);
}

std::vector<json> run_replay(const std::string& input, std::vector<std::string>* errors = nullptr,
                             ReplaySummary* summary = nullptr, const FusionConfig& config = {}) {
  std::istringstream in(input);
  std::ostringstream out;
  const auto s = replay_fusion(in, out, config, [&](const std::string& m) {
    if (errors) errors->push_back(m);
  });
  if (summary) *summary = s;
  std::vector<json> lines;
  std::istringstream result(out.str());
  for (std::string line; std::getline(result, line);) lines.push_back(json::parse(line));
  return lines;
}

TEST(FusionReplay, OneOutputLinePerDistinctT) {
  const std::string input =
      R"({"t": 0.0, "robot": 1, "pose": [0, 0, 0], "ball": [1.0, 0.5], "players": [[2, 2]]})"
      "\n"
      R"({"t": 0.0, "robot": 2, "pose": [-1, 1, 0], "ball": [1.02, 0.48]})"
      "\n\n"
      R"({"t": 0.1, "robot": 1, "pose": [0, 0, 0], "ball": null})"
      "\n"
      R"({"t": 0.2, "robot": 2, "pose": [-1, 1, 0], "ball": [1.0, 0.5]})"
      "\n";
  std::vector<std::string> errors;
  ReplaySummary s;
  const auto lines = run_replay(input, &errors, &s);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_DOUBLE_EQ(lines[0]["t"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(lines[1]["t"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(lines[2]["t"].get<double>(), 0.2);
  for (const auto& l : lines) {
    ASSERT_TRUE(l["ball"].is_object()) << l;
    EXPECT_NEAR(l["ball"]["x"].get<double>(), 1.0, 0.1);
    EXPECT_NEAR(l["ball"]["y"].get<double>(), 0.5, 0.1);
    EXPECT_TRUE(l["rejected"].empty());
    ASSERT_EQ(l["players"].size(), 3u);  // robots 1 and 2, and the player robot 1 saw
    EXPECT_EQ(l["players"][0]["team"], "own");
    EXPECT_EQ(l["players"][1]["team"], "opp");
    EXPECT_EQ(l["players"][2]["team"], "own");
  }
  EXPECT_EQ(s.records, 4);
  EXPECT_EQ(s.output_lines, 3);
  EXPECT_EQ(s.ball_sightings, 3);
  EXPECT_EQ(s.lines_skipped, 0);
}

TEST(FusionReplay, NoBallYetIsNullAndOutputIsDeterministic) {
  const std::string input =
      R"({"t": 1.5, "robot": 3, "pose": [0.5, 0.25, 0], "players": [[2, 2, 0, 0, 0]]})"
      "\n";
  std::istringstream in(input);
  std::ostringstream out;
  replay_fusion(in, out, {}, [](const std::string&) {});
  EXPECT_EQ(out.str(),
            R"({"t":1.500000,"ball":null,"players":[{"id":1,"x":0.500000,"y":0.250000,)"
            R"("team":"own"},{"id":2,"x":2.000000,"y":2.000000,"team":"opp"}],"rejected":[]})"
            "\n");
}

TEST(FusionReplay, MalformedAndBackwardLinesAreSkipped) {
  const std::string input = R"({"t": 1.0, "robot": 1, "pose": [0, 0, 0], "ball": [1, 1]})"
                            "\n"
                            R"({"t": 1.1, "robot": 1, "pose": [0, 0]})"
                            "\n"
                            R"({"t": 0.9, "robot": 2, "pose": [0, 0, 0]})"
                            "\n"
                            R"({"t": 1.2, "robot": 1, "pose": [0, 0, 0], "ball": [1, 1]})"
                            "\n";
  std::vector<std::string> errors;
  ReplaySummary s;
  const auto lines = run_replay(input, &errors, &s);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "line 2: 'pose' must be an array of 3 numbers");
  EXPECT_EQ(errors[1], "line 3: 't' = 0.9 is earlier than the previous record's t");
  EXPECT_EQ(s.lines_skipped, 2);
  EXPECT_EQ(s.records, 2);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_DOUBLE_EQ(lines[1]["t"].get<double>(), 1.2);
  EXPECT_THROW(
      {
        FusionReplay r;
        FusionRecord a;
        a.t = 2.0;
        r.feed(a);
        a.t = 1.0;
        r.feed(a);
      },
      std::invalid_argument);
}

// Fig. 7: robots 1 and 2 see the ball at (1, 0), robot 3 reports a reflection at (−3, −2) in
// every cycle. From the first round on its sightings are rejected and the ball stays put.
TEST(FusionReplay, FalseBallIsRejectedEveryCycle) {
  testing::Noise noise(7);
  std::string input;
  const model::Pose2D poses[3] = {{-1.0, 1.0, 0.0}, {2.0, 1.5, -2.0}, {0.0, -1.5, 1.5}};
  for (int k = 0; k < 30; ++k) {
    for (int r = 0; r < 3; ++r) {
      const Eigen::Vector2d ball =
          r < 2 ? Eigen::Vector2d(1.0 + 0.03 * noise.gaussian(), 0.03 * noise.gaussian())
                : Eigen::Vector2d(-3.0 + 0.03 * noise.gaussian(), -2.0 + 0.03 * noise.gaussian());
      input += json{{"t", 0.1 * k},
                    {"robot", r + 1},
                    {"pose", {poses[r].x, poses[r].y, poses[r].theta}},
                    {"ball", {ball.x(), ball.y()}},
                    {"players", json::array()}}
                   .dump() +
               "\n";
    }
  }
  ReplaySummary s;
  const auto lines = run_replay(input, nullptr, &s);
  ASSERT_EQ(lines.size(), 30u);
  for (const auto& l : lines) {
    ASSERT_EQ(l["rejected"].size(), 1u) << l;
    EXPECT_EQ(l["rejected"][0], (json{{"robot", 3}, {"kind", "ball"}}));
    ASSERT_TRUE(l["ball"].is_object());
    EXPECT_NEAR(l["ball"]["x"].get<double>(), 1.0, 0.1) << l;
    EXPECT_NEAR(l["ball"]["y"].get<double>(), 0.0, 0.1) << l;
    EXPECT_EQ(l["players"].size(), 3u);
  }
  EXPECT_EQ(s.ball_sightings, 90);
  EXPECT_EQ(s.ball_rejected, 30);
}

// A simulated minute: a ball under constant deceleration with five kicks, four teammates on
// slow circles that see it with eq.-7 noise (10% missed), two opponents. The replayed output
// follows the truth and has the right teams.
TEST(FusionReplay, RoundTripOnASimulatedMinute) {
  testing::Noise noise(2002);
  const double dt = 0.1, decel = 0.4;
  Eigen::Vector2d ball(-1.0, 0.5);
  double speed = 0.0, heading = 0.0;
  const Eigen::Vector2d opponents[2] = {{1.5, -0.5}, {-2.0, -1.0}};
  std::vector<Eigen::Vector2d> truth;
  std::string input;
  for (int k = 0; k <= 600; ++k) {
    const double t = dt * k;
    if (k % 120 == 10) {  // a kick towards the centre, a bit to the side
      heading = std::atan2(-ball.y(), -ball.x()) + 0.6 * noise.gaussian();
      speed = 1.2;
    }
    truth.push_back(ball);
    model::Pose2D robots[4];
    for (int r = 0; r < 4; ++r) {
      const double phi = r * std::numbers::pi / 2 + 0.05 * t;
      robots[r].x = 3.0 * std::cos(phi);
      robots[r].y = 1.8 * std::sin(phi);
      robots[r].theta = std::atan2(ball.y() - robots[r].y, ball.x() - robots[r].x);
    }
    for (int r = 0; r < 4; ++r) {
      const model::Pose2D reported{robots[r].x + 0.02 * noise.gaussian(),
                                   robots[r].y + 0.02 * noise.gaussian(), robots[r].theta};
      json line{{"t", t},
                {"robot", r + 1},
                {"pose", {reported.x, reported.y, reported.theta}},
                {"ball", nullptr},
                {"players", json::array()}};
      if (noise.uniform() > 0.1) {
        const auto o = testing::sight(robots[r], ball, noise);
        const Eigen::Vector2d global = o.position() + (reported.position() - robots[r].position());
        line["ball"] = {global.x(), global.y()};
      }
      for (int q = 0; q < 4; ++q) {
        if (q == r) continue;
        line["players"].push_back(
            {robots[q].x + 0.05 * noise.gaussian(), robots[q].y + 0.05 * noise.gaussian()});
      }
      for (const auto& o : opponents) {
        line["players"].push_back(
            {o.x() + 0.05 * noise.gaussian(), o.y() + 0.05 * noise.gaussian(), 0.0, 0.0, 0.0});
      }
      input += line.dump() + "\n";
    }
    // The ball rolls on under constant deceleration.
    const double travelled =
        speed > decel * dt ? speed * dt - 0.5 * decel * dt * dt : speed * speed / (2 * decel);
    ball += travelled * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    speed = std::max(0.0, speed - decel * dt);
  }

  ReplaySummary s;
  std::vector<std::string> errors;
  const auto lines = run_replay(input, &errors, &s);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(lines.size(), truth.size());
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 10; k < lines.size(); ++k) {
    ASSERT_TRUE(lines[k]["ball"].is_object()) << k;
    const Eigen::Vector2d fused(lines[k]["ball"]["x"].get<double>(),
                                lines[k]["ball"]["y"].get<double>());
    sum += (fused - truth[k]).squaredNorm();
    ++n;
  }
  const double rms = std::sqrt(sum / n);
  std::cout << "[ measured ] fused ball RMS error " << rms << " m, " << s.ball_rejected << " of "
            << s.ball_sightings << " sightings rejected\n";
  EXPECT_LT(rms, 0.15);
  const auto& last = lines.back()["players"];
  int own = 0;
  for (const auto& p : last) own += p["team"] == "own" ? 1 : 0;
  EXPECT_EQ(own, 4);
  for (const auto& o : opponents) {
    int near = 0;
    for (const auto& p : last) {
      const Eigen::Vector2d pos(p["x"].get<double>(), p["y"].get<double>());
      if ((pos - o).norm() < 0.3) {
        ++near;
        EXPECT_EQ(p["team"], "opp");
      }
    }
    EXPECT_EQ(near, 1) << o.transpose();
  }
}

TEST(FusionReplayConfig, KeysSetTheConfigs) {
  const auto c = parse_fusion_config_string(R"(
[ball_filter]
gate_distance = 0.4
track_timeout = 3
[ball_filter.grid]
cell_size = 0.05
[ball_filter.kalman]
deceleration = 0.5
[player_tracker]
gate_distance = 0.8
)",
                                            "fuse.toml");
  EXPECT_DOUBLE_EQ(c.ball_filter.gate_distance, 0.4);
  EXPECT_DOUBLE_EQ(c.ball_filter.track_timeout, 3.0);
  EXPECT_DOUBLE_EQ(c.ball_filter.grid.cell_size, 0.05);
  EXPECT_DOUBLE_EQ(c.ball_filter.kalman.deceleration, 0.5);
  EXPECT_DOUBLE_EQ(c.player_tracker.gate_distance, 0.8);
  EXPECT_DOUBLE_EQ(c.player_tracker.track_timeout, 5.0);
}

std::string config_error(const std::string& text) {
  try {
    parse_fusion_config_string(text, "fuse.toml");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

TEST(FusionReplayConfig, ProblemsNameKeyAndPlace) {
  EXPECT_EQ(config_error("[ball_filter]\ngate_distance = 0.4\ngate = 1\n"),
            "fuse.toml:3:1: unknown key 'ball_filter.gate' (known: gate_distance, "
            "reinit_distance, reinit_radius, track_timeout, field_length, field_width, margin)");
  EXPECT_EQ(config_error("[ball_filter.kalman]\nsigma_x = 1\n")
                .rfind("fuse.toml:2:1: unknown key 'ball_filter.kalman.sigma_x'", 0),
            0u);
  EXPECT_EQ(config_error("[tracker]\n").rfind("fuse.toml:1:2: unknown key 'tracker'", 0), 0u);
  EXPECT_EQ(config_error("[player_tracker]\ngate_distance = \"far\"\n"),
            "fuse.toml:2:17: 'player_tracker.gate_distance' must be a number");
  EXPECT_EQ(config_error("[player_tracker]\ngate_distance = -1\n"),
            "player_tracker.gate_distance = -1 must be a positive finite number");
  EXPECT_EQ(config_error("[ball_filter\n").rfind("fuse.toml:1:", 0), 0u);
}

}  // namespace
}  // namespace csf::perception
