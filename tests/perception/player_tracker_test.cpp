// Paper III-C: global player tracking — optimal data association (checked against brute
// force), gate, initiation, deletion after the timeout, teammate/opponent identity, and
// scenes with noisy observations from several robots in simulated time.
#include "csf/perception/player_tracker.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

#include "csf/error.hpp"
#include "csf/perception/assignment.hpp"
#include "perception/perception_test_util.hpp"

namespace csf::perception {
namespace {

using testing::at_seconds;
using testing::Noise;
constexpr double kPi = std::numbers::pi;

TrackState state(double x, double y, double theta, double v, double omega) {
  TrackState s;
  s << x, y, theta, v, omega;
  return s;
}

// ---------------------------------------------------------------- assignment vs brute force

// Best over all injections of rows into columns (or columns into rows): (count, sum),
// lexicographically max count then min sum, using only pairs with cost ≤ max_cost.
struct Best {
  int count = -1;
  double sum = 0.0;
};
void brute(const Eigen::MatrixXd& c, double max_cost, int row, std::vector<char>& used, int count,
           double sum, Best& best) {
  if (row == c.rows()) {
    if (count > best.count || (count == best.count && sum < best.sum)) best = {count, sum};
    return;
  }
  brute(c, max_cost, row + 1, used, count, sum, best);  // row unassigned
  for (int j = 0; j < c.cols(); ++j) {
    if (used[static_cast<std::size_t>(j)] || !(c(row, j) <= max_cost)) continue;
    used[static_cast<std::size_t>(j)] = 1;
    brute(c, max_cost, row + 1, used, count + 1, sum + c(row, j), best);
    used[static_cast<std::size_t>(j)] = 0;
  }
}
Best brute_force(const Eigen::MatrixXd& c, double max_cost) {
  std::vector<char> used(static_cast<std::size_t>(c.cols()), 0);
  Best best;
  brute(c, max_cost, 0, used, 0, 0.0, best);
  return best;
}
// Checks that `a` is a valid partial injection and returns its (count, sum).
Best evaluate(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  EXPECT_EQ(a.size(), static_cast<std::size_t>(c.rows()));
  std::set<int> columns;
  Best b{0, 0.0};
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < 0) continue;
    EXPECT_LT(a[i], c.cols());
    EXPECT_TRUE(columns.insert(a[i]).second) << "column " << a[i] << " used twice";
    ++b.count;
    b.sum += c(static_cast<Eigen::Index>(i), a[i]);
  }
  return b;
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  Noise noise(20020901);
  int checked = 0;
  for (int rows = 1; rows <= 6; ++rows) {
    for (int cols = 1; cols <= 6; ++cols) {
      for (int rep = 0; rep < 40; ++rep) {
        Eigen::MatrixXd c(rows, cols);
        for (int i = 0; i < rows; ++i) {
          for (int j = 0; j < cols; ++j) {
            // Some repeated values too, so that ties are exercised.
            c(i, j) = rep % 4 == 0 ? std::floor(noise.uniform() * 4) : noise.uniform() * 10;
          }
        }
        const Best want = brute_force(c, std::numeric_limits<double>::infinity());
        const Best got = evaluate(c, min_cost_assignment(c));
        EXPECT_EQ(got.count, std::min(rows, cols));
        // Sums of ≤ 6 values ≤ 10: rounding ≤ 1e-13; 1e-9 separates from any other assignment
        // except exact ties, where either is optimal.
        EXPECT_NEAR(got.sum, want.sum, 1e-9) << c;
        // Gated: about a third of the pairs forbidden.
        const double gate = 6.0;
        const Best gwant = brute_force(c, gate);
        const Best ggot = evaluate(c, gated_assignment(c, gate));
        EXPECT_EQ(ggot.count, gwant.count) << c;
        EXPECT_NEAR(ggot.sum, gwant.sum, 1e-9) << c;
        ++checked;
      }
    }
  }
  std::printf("[ measured ] assignment: %d random matrices up to 6x6 equal to brute force\n",
              checked);
}

TEST(Assignment, EmptyAndInvalidInput) {
  EXPECT_TRUE(min_cost_assignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(min_cost_assignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  EXPECT_EQ(gated_assignment(Eigen::MatrixXd(2, 0), 1.0), (std::vector<int>{-1, -1}));
  Eigen::MatrixXd bad(1, 1);
  bad(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(min_cost_assignment(bad), std::invalid_argument);
  EXPECT_EQ(gated_assignment(bad, 1.0), std::vector<int>{-1});  // infinite = forbidden
  EXPECT_THROW(gated_assignment(bad, -1.0), std::invalid_argument);
}

// Greedy nearest-pair-first, for contrast.
std::vector<int> greedy(const Eigen::MatrixXd& c) {
  std::vector<int> a(static_cast<std::size_t>(c.rows()), -1);
  std::vector<char> row_used(static_cast<std::size_t>(c.rows())),
      col_used(static_cast<std::size_t>(c.cols()));
  for (Eigen::Index k = 0; k < std::min(c.rows(), c.cols()); ++k) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index bi = 0, bj = 0;
    for (Eigen::Index i = 0; i < c.rows(); ++i) {
      for (Eigen::Index j = 0; j < c.cols(); ++j) {
        if (!row_used[static_cast<std::size_t>(i)] && !col_used[static_cast<std::size_t>(j)] &&
            c(i, j) < best) {
          best = c(i, j);
          bi = i;
          bj = j;
        }
      }
    }
    row_used[static_cast<std::size_t>(bi)] = col_used[static_cast<std::size_t>(bj)] = 1;
    a[static_cast<std::size_t>(bi)] = static_cast<int>(bj);
  }
  return a;
}

TEST(Assignment, OptimalWhereGreedyIsWrong3x3) {
  // Greedy takes the 1 first, then the 7, and is left with the 8: 16. The optimum (checked by
  // hand over all 6 permutations, unique) is 2 + 2 + 9 = 13.
  Eigen::MatrixXd c(3, 3);
  c << 1, 2, 6,  //
      2, 9, 8,   //
      6, 7, 9;
  EXPECT_EQ(greedy(c), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(min_cost_assignment(c), (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(evaluate(c, min_cost_assignment(c)).sum, 13.0);
}

// ---------------------------------------------------------------- tracker basics

const PlayerObservationConfig kObs;

RobotReport report(int robot, std::optional<TrackState> own, std::vector<PlayerObservation> seen) {
  RobotReport r;
  r.robot = robot;
  if (own) r.own_pose = PlayerObservation::own_pose(*own, kObs);
  r.seen = std::move(seen);
  return r;
}
PlayerObservation at(double x, double y) {
  return PlayerObservation::seen_position({x, y}, kObs);
}

const PlayerEstimate* find(const std::vector<PlayerEstimate>& es, std::uint32_t id) {
  for (const auto& e : es) {
    if (e.id == id) return &e;
  }
  return nullptr;
}
// By value: tracker.estimates() is a temporary.
std::optional<PlayerEstimate> track_of(const PlayerTracker& tracker, std::uint32_t id) {
  const auto es = tracker.estimates();
  const PlayerEstimate* e = find(es, id);
  return e != nullptr ? std::optional<PlayerEstimate>(*e) : std::nullopt;
}

TEST(PlayerTracker, OptimalAssignmentWhereGreedyWouldSwap) {
  // Tracks A at (0, 0) and B at (0.6, 0). Observations o1 (0.1, 0) and o2 (−0.3, 0):
  // greedy takes o1–A (0.01 m²) first and is left with o2–B (0.81): 0.82. The optimal
  // assignment is o1–B (0.25) and o2–A (0.09): 0.34.
  PlayerTracker tracker;
  const auto first =
      tracker.integrate(report(1, state(3, 2, 0, 0, 0), {at(0, 0), at(0.6, 0)}), at_seconds(0));
  ASSERT_EQ(first.seen_tracks.size(), 2u);
  const std::uint32_t a = first.seen_tracks[0], b = first.seen_tracks[1];
  Eigen::MatrixXd c(2, 2);
  c << 0.01, 0.25, 0.09, 0.81;
  EXPECT_EQ(greedy(c), (std::vector<int>{0, 1}));
  const auto second =
      tracker.integrate(report(2, state(-3, 2, 0, 0, 0), {at(0.1, 0), at(-0.3, 0)}), at_seconds(0));
  EXPECT_EQ(second.seen_tracks, (std::vector<std::uint32_t>{b, a}));
  EXPECT_EQ(second.initiated, 1);  // robot 2's own track only
  EXPECT_EQ(tracker.size(), 4u);
}

TEST(PlayerTracker, GateSeparatesAssociationFromInitiation) {
  PlayerTrackerConfig config;
  PlayerTracker tracker(config);
  const auto r0 = tracker.integrate(report(1, state(-3, 0, 0, 0, 0), {at(0, 0)}), at_seconds(0));
  const std::uint32_t track = r0.seen_tracks[0];
  // 0.99 m away: associated; 1.01 m away from the (now fused) track: a new opponent track.
  const auto r1 = tracker.integrate(report(1, std::nullopt, {at(0.99, 0)}), at_seconds(0));
  EXPECT_EQ(r1.seen_tracks[0], track);
  const double fused_x = track_of(tracker, track)->state(0);
  const auto r2 =
      tracker.integrate(report(1, std::nullopt, {at(fused_x + 1.01, 0)}), at_seconds(0));
  EXPECT_NE(r2.seen_tracks[0], track);
  EXPECT_EQ(r2.initiated, 1);
  EXPECT_EQ(tracker.size(), 3u);
  for (const auto& e : tracker.estimates()) {
    EXPECT_EQ(e.team, e.id == r0.own_track ? Team::own : Team::opponent);
  }
}

TEST(PlayerTracker, TrackIsDeletedAfterTheTimeoutAndNotBefore) {
  PlayerTracker tracker;  // track_timeout 5 s
  const auto r = tracker.integrate(report(1, state(-3, 0, 0, 0, 0), {at(1, 1)}), at_seconds(0));
  const std::uint32_t opponent = r.seen_tracks[0];
  // Robot 1 keeps reporting its own pose, sees nobody: its track lives, the opponent ages.
  for (double t = 0.1; t < 4.95; t += 0.1) {
    tracker.integrate(report(1, state(-3, 0, 0, 0, 0), {}), at_seconds(t));
  }
  tracker.integrate(report(1, state(-3, 0, 0, 0, 0), {}), at_seconds(5.0));
  EXPECT_TRUE(track_of(tracker, opponent).has_value()) << "exactly 5 s: not yet deleted";
  tracker.predict_to(at_seconds(5.001));
  EXPECT_FALSE(track_of(tracker, opponent).has_value()) << "5.001 s: deleted";
  EXPECT_EQ(tracker.size(), 1u);
  // A seen player there now starts a new track with a new id.
  const auto again = tracker.integrate(report(1, std::nullopt, {at(1, 1)}), at_seconds(5.1));
  EXPECT_GT(again.seen_tracks[0], opponent);
  // The own track dies too once the robot stops reporting.
  tracker.predict_to(at_seconds(10.05));
  EXPECT_EQ(tracker.size(), 1u);  // the new opponent (5.1 s) is still there
  tracker.predict_to(at_seconds(10.2));
  EXPECT_EQ(tracker.size(), 0u);
}

TEST(PlayerTracker, OwnPoseAdoptsTheTrackOthersSawAndKeepsIt) {
  PlayerTracker tracker;
  // Robot 1 sees a player at (2, 0): an opponent for now.
  const auto r1 =
      tracker.integrate(report(1, state(-2, 0, 0, 0, 0), {at(2, 0), at(2.6, 0)}), at_seconds(0));
  const std::uint32_t seen_k = r1.seen_tracks[0], other = r1.seen_tracks[1];
  // Robot 2 reports its pose there: the track becomes robot 2's teammate track, same id.
  const auto r2 = tracker.integrate(report(2, state(2.05, 0, 0, 0, 0), {}), at_seconds(0));
  EXPECT_EQ(r2.own_track, seen_k);
  EXPECT_EQ(r2.initiated, 0);
  const std::optional<PlayerEstimate> k = track_of(tracker, seen_k);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(k->team, Team::own);
  EXPECT_EQ(k->robot, 2);
  EXPECT_EQ(k->to_tracked_object().identity, csf::model::ObjectIdentity::teammate);
  EXPECT_EQ(k->to_tracked_object().player, 2);
  // Robot 2 now reports a pose 0.45 m away, closer to the opponent track at 2.6 than to its
  // own: it still goes to its own track — own poses are never part of the assignment.
  const auto r3 = tracker.integrate(report(2, state(2.45, 0, 0, 0, 0), {}), at_seconds(0.1));
  EXPECT_EQ(r3.own_track, seen_k);
  EXPECT_EQ(track_of(tracker, other)->team, Team::opponent);
  // Robot 3 appears at robot 2's position: it cannot take robot 2's track; it adopts the
  // nearest *opponent* track within the gate or starts its own.
  const auto r4 = tracker.integrate(report(3, state(2.4, 0, 0, 0, 0), {}), at_seconds(0.1));
  EXPECT_NE(r4.own_track, seen_k);
  EXPECT_EQ(track_of(tracker, seen_k)->robot, 2);
  // Robot 2 does not see itself: its seen players are never assigned to its own track.
  const auto r5 =
      tracker.integrate(report(2, state(2.4, 0, 0, 0, 0), {at(2.4, 0)}), at_seconds(0.2));
  EXPECT_NE(r5.seen_tracks[0], seen_k);
  // A relocalization jump beyond the gate re-initiates the track, same id and identity.
  const auto r6 = tracker.integrate(report(2, state(-1, 2, 1, 0, 0), {}), at_seconds(0.3));
  EXPECT_EQ(r6.own_track, seen_k);
  EXPECT_TRUE(r6.own_reinitiated);
  EXPECT_NEAR(track_of(tracker, seen_k)->state(0), -1.0, 1e-12);
}

TEST(PlayerTracker, StaleReportsAreIgnoredAndQueriesPredict) {
  PlayerTracker tracker;
  tracker.integrate(report(1, state(0, 0, 0, 1.0, 0), {}), at_seconds(1.0));
  const auto stale = tracker.integrate(report(1, state(5, 5, 0, 0, 0), {}), at_seconds(0.9));
  EXPECT_TRUE(stale.stale);
  EXPECT_EQ(tracker.stale_reports(), 1);
  // A query 0.5 s ahead predicts a copy (straight line at 1 m/s); the tracker is unchanged.
  const auto ahead = tracker.estimates_at(at_seconds(1.5));
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_NEAR(ahead[0].state(0), 0.5, 1e-12);
  EXPECT_EQ(ahead[0].stamp, at_seconds(1.5));
  EXPECT_EQ(ahead[0].last_update, at_seconds(1.0));
  EXPECT_GT(ahead[0].covariance(0, 0), tracker.estimates()[0].covariance(0, 0));
  EXPECT_EQ(tracker.estimates()[0].state(0), 0.0);
  EXPECT_THROW(tracker.integrate(report(0, std::nullopt, {}), at_seconds(2)),
               std::invalid_argument);
}

// ---------------------------------------------------------------- scenes

// A robot driving round a circle of radius R about a centre with a varying speed: angular
// rate w(t) = w0 + dw·sin(0.7 t + phase) (> 0), direction s = ±1. Closed-form truth, so the
// tracks are compared with exact positions; with centres 2 m apart and R = 0.7 m two robots are
// never closer than 0.6 m.
struct Mover {
  Eigen::Vector2d centre;
  double radius, psi0, w0, dw, phase, dir;
  TrackState x = TrackState::Zero();
  void at(double t) {
    const double psi =
        psi0 + dir * (w0 * t - dw / 0.7 * (std::cos(0.7 * t + phase) - std::cos(phase)));
    const double w = w0 + dw * std::sin(0.7 * t + phase);
    x(0) = centre.x() + radius * std::cos(psi);
    x(1) = centre.y() + radius * std::sin(psi);
    x(2) = csf::model::normalize_angle(psi + dir * kPi / 2);
    x(3) = radius * w;
    x(4) = dir * w;
  }
};

// A seen player: position noise σ_xy per axis, heading and speeds "from differentiation".
PlayerObservation sighting(const TrackState& truth, Noise& noise, double sigma_xy) {
  TrackState m = truth;
  m(0) += sigma_xy * noise.gaussian();
  m(1) += sigma_xy * noise.gaussian();
  m(2) += 0.2 * noise.gaussian();
  m(3) += 0.2 * noise.gaussian();
  m(4) += 0.5 * noise.gaussian();
  return PlayerObservation::seen(m, kObs);
}
PlayerObservation own_report(const TrackState& truth, Noise& noise) {
  TrackState m = truth;
  m(0) += 0.02 * noise.gaussian();
  m(1) += 0.02 * noise.gaussian();
  m(2) += 0.0175 * noise.gaussian();
  m(3) += 0.05 * noise.gaussian();
  m(4) += 0.1 * noise.gaussian();
  return PlayerObservation::own_pose(m, kObs);
}

// The track nearest to each robot must be a bijection; returns robot index → track id.
std::vector<std::uint32_t> nearest_tracks(const std::vector<PlayerEstimate>& es,
                                          const std::vector<Mover>& robots, double* error_sum,
                                          std::vector<double>* errors) {
  std::vector<std::uint32_t> ids;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t id = 0;
    for (const auto& e : es) {
      const double d = (e.state.head<2>() - robots[r].x.head<2>()).norm();
      if (d < best) {
        best = d;
        id = e.id;
      }
    }
    ids.push_back(id);
    if (error_sum != nullptr) *error_sum += best;
    if (errors != nullptr) errors->push_back(best);
  }
  return ids;
}

TEST(PlayerTracker, IdentityOfEveryTrackWithFourReportingTeammates) {
  // 4 teammates (robots 1–4) report their pose and see the 7 others (3 teammates, 4 opponents)
  // at 10 Hz, staggered by 25 ms; 10 s of motion on varying arcs, ~1 m/s.
  std::vector<Mover> robots;
  for (int i = 0; i < 8; ++i) {
    // Speeds 0.5–1.3 m/s (w 0.7–1.9 rad/s on R = 0.7 m); teammates below, opponents above.
    robots.push_back({{-3.0 + 2.0 * (i % 4), i < 4 ? -1.2 : 1.2},
                      0.7,
                      0.8 * i,
                      1.3,
                      0.6,
                      0.3 * i,
                      i % 2 ? 1.0 : -1.0});
  }
  PlayerTracker tracker;
  Noise noise(4242);
  std::map<std::uint32_t, std::size_t> owner;  // track id → robot index, fixed after 1st cycle
  double track_error = 0, own_error = 0, opp_error = 0, raw_error = 0, heading_error = 0;
  long samples = 0, raw_samples = 0, own_samples = 0, opp_samples = 0;
  double t = 0.0;
  const double dt_truth = 0.001;
  for (int step = 0; step <= 10000; ++step, t = step * dt_truth) {
    for (auto& r : robots) r.at(t);
    if (step % 25 != 0) continue;
    const int k = (step / 25) % 4;  // robot k + 1 reports now
    RobotReport rep;
    rep.robot = k + 1;
    rep.own_pose = own_report(robots[static_cast<std::size_t>(k)].x, noise);
    for (std::size_t j = 0; j < robots.size(); ++j) {
      if (j == static_cast<std::size_t>(k)) continue;
      rep.seen.push_back(sighting(robots[j].x, noise, 0.075));
      raw_error += (rep.seen.back().position() - robots[j].x.head<2>()).norm();
      ++raw_samples;
    }
    // Shuffle: the order of the seen players carries no identity.
    for (std::size_t i = rep.seen.size(); i > 1; --i) {
      std::swap(rep.seen[i - 1],
                rep.seen[static_cast<std::size_t>(noise.uniform() * static_cast<double>(i)) % i]);
    }
    ASSERT_FALSE(tracker.integrate(rep, at_seconds(t)).stale);
    if (step < 100) continue;  // until all four have reported once
    const auto es = tracker.estimates();
    ASSERT_EQ(es.size(), 8u) << "at t = " << t;
    std::vector<double> errors;
    const auto ids = nearest_tracks(es, robots, &track_error, &errors);
    ASSERT_EQ(std::set<std::uint32_t>(ids.begin(), ids.end()).size(), 8u) << "at t = " << t;
    for (std::size_t r = 0; r < 8; ++r) {
      const PlayerEstimate* e = find(es, ids[r]);
      ASSERT_NE(e, nullptr);
      EXPECT_EQ(e->team, r < 4 ? Team::own : Team::opponent) << "robot " << r << " t " << t;
      EXPECT_EQ(e->robot, r < 4 ? static_cast<int>(r) + 1 : 0) << "robot " << r << " t " << t;
      auto [it, fresh] = owner.emplace(ids[r], r);
      EXPECT_EQ(it->second, r) << "track " << ids[r] << " swapped robots at t = " << t;
      if (!fresh && it->second != r) return;
      heading_error += std::abs(csf::model::normalize_angle(e->state(2) - robots[r].x(2)));
      (r < 4 ? own_error : opp_error) += errors[r];
      ++(r < 4 ? own_samples : opp_samples);
      ++samples;
    }
  }
  EXPECT_EQ(owner.size(), 8u) << "a robot changed track";
  const double mean_track = track_error / static_cast<double>(samples);
  const double mean_raw = raw_error / static_cast<double>(raw_samples);
  std::printf(
      "[ measured ] 8 robots, 10 s: mean position error teammate tracks %.1f mm, "
      "opponent tracks %.1f mm, all %.1f mm; raw sightings %.1f mm; heading %.3f rad\n",
      1e3 * own_error / static_cast<double>(own_samples),
      1e3 * opp_error / static_cast<double>(opp_samples), 1e3 * mean_track, 1e3 * mean_raw,
      heading_error / static_cast<double>(samples));
  // Opponents are fused from four sightings per 100 ms: the track beats a single sighting (mean
  // error of a 2-D N(0, 7.5 cm) is 94 mm). Teammates are pinned by the 2 cm own pose.
  EXPECT_LT(opp_error / static_cast<double>(opp_samples), mean_raw);
  EXPECT_LT(own_error / static_cast<double>(own_samples), 0.04);
}

// Two opponents pass each other with 0.5 m closest distance: α = 0 on parallel opposite paths,
// α = 30° on crossing paths (A heading α, B heading π − α, both at their closest at t = 3 s
// when 0.5 m apart across their relative motion). Two teammates observe with σ_xy = 7.5 cm.
// position_only: sightings without heading and speeds (uninformative σ's), the tracks must
// learn the motion from the positions alone.
void pass_each_other(double alpha, bool position_only, std::uint64_t seed, int* swaps,
                     double* error_sum, long* samples) {
  const double speed = 1.0, t_close = 3.0;
  auto truth = [&](int which, double t) {
    const double heading = which == 0 ? alpha : kPi - alpha;
    const double s = (t - t_close) * speed;
    return state(std::cos(heading) * s, (which == 0 ? 0.25 : -0.25) + std::sin(heading) * s,
                 heading, speed, 0.0);
  };
  const TrackState observer[2] = {state(-1, 2.2, -1.2, 0, 0), state(1, -2.2, 1.9, 0, 0)};
  PlayerTracker tracker;
  Noise noise(seed);
  std::uint32_t id[2] = {0, 0};
  for (int c = 0; c <= 120; ++c) {  // 6 s at 20 reports per second (two robots at 10 Hz)
    const double t = 0.05 * c;
    const int k = c % 2;
    RobotReport rep;
    rep.robot = k + 1;
    rep.own_pose = own_report(observer[k], noise);
    const int first = static_cast<int>(noise.uniform() * 2) % 2;  // random order
    for (const int which : {first, 1 - first}) {
      PlayerObservation o = sighting(truth(which, t), noise, 0.075);
      if (position_only) o = PlayerObservation::seen_position(o.position(), kObs);
      rep.seen.push_back(o);
    }
    tracker.integrate(rep, at_seconds(t));
    if (c < 1) continue;
    const auto es = tracker.estimates();
    ASSERT_EQ(es.size(), 4u) << "t = " << t;
    for (int which = 0; which < 2; ++which) {
      const TrackState x = truth(which, t);
      double best = std::numeric_limits<double>::infinity();
      std::uint32_t nearest = 0;
      for (const auto& e : es) {
        if (e.team != Team::opponent) continue;
        const double d = (e.state.head<2>() - x.head<2>()).norm();
        if (d < best) {
          best = d;
          nearest = e.id;
        }
      }
      if (id[which] == 0) id[which] = nearest;
      if (nearest != id[which]) {
        ++*swaps;
        id[which] = nearest;
      }
      *error_sum += best;
      ++*samples;
    }
  }
  EXPECT_NE(id[0], id[1]);
}

TEST(PlayerTracker, NoTrackSwapWhenTwoRobotsPassAtHalfAMetre) {
  for (const bool position_only : {false, true}) {
    for (const double alpha_deg : {0.0, 30.0}) {
      int swaps = 0;
      double error = 0;
      long samples = 0;
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        SCOPED_TRACE(::testing::Message() << "alpha " << alpha_deg << " seed " << seed
                                          << " position only " << position_only);
        pass_each_other(alpha_deg * kPi / 180.0, position_only, seed, &swaps, &error, &samples);
      }
      EXPECT_EQ(swaps, 0) << "alpha " << alpha_deg << " position only " << position_only;
      std::printf(
          "[ measured ] pass at 0.5 m, alpha %.0f deg, %s, 10 seeds x 6 s: %d swaps, "
          "mean position error %.1f mm\n",
          alpha_deg, position_only ? "position-only sightings" : "sightings with motion", swaps,
          1e3 * error / static_cast<double>(samples));
    }
  }
}

// ---------------------------------------------------------------- configuration

void expect_invalid(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_THAT(e.what(), ::testing::HasSubstr(message));
  }
}

TEST(PlayerTrackerConfig, DefaultsAreValidAndMessagesNameKeyValueAndRule) {
  EXPECT_NO_THROW(PlayerTrackerConfig{}.validate());
  PlayerTrackerConfig c;
  c.gate_distance = 0;
  expect_invalid([&] { c.validate(); },
                 "player_tracker.gate_distance = 0 must be a positive finite number");
  c = {};
  c.track_timeout = -5;
  expect_invalid([&] { PlayerTracker t(c); },
                 "player_tracker.track_timeout = -5 must be a positive finite number");
  c = {};
  c.motion.sigma_speed = -1;
  expect_invalid([&] { c.validate(); },
                 "player_tracker.motion.sigma_speed = -1 must be a non-negative finite number");
  c = {};
  c.observation.seen_sigma_xy = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { c.validate(); },
                 "player_tracker.observation.seen_sigma_xy = nan must be a positive finite number");
  c = {};
  c.observation.unknown_sigma_speed = 0;
  expect_invalid([&] { c.validate(); }, "player_tracker.observation.unknown_sigma_speed = 0");
  PlayerMotionConfig m;
  m.sigma_turn_rate = std::numeric_limits<double>::infinity();
  expect_invalid(
      [&] { PlayerTrack track(m); },
      "player_tracker.motion.sigma_turn_rate = inf must be a non-negative finite number");
}

}  // namespace
}  // namespace csf::perception
