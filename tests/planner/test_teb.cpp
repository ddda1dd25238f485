// Tests of the compact TEB: derivatives, closed loop on an empty map, static and
// dynamic obstacles, warm start, alternatives.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "planner/distance.hpp"
#include "planner/teb_optimizer.hpp"
#include "planner/teb_planner.hpp"

using namespace sidestep::planner;

namespace {

struct LoopResult {
  bool reached = false;
  int cycles = 0;
  double max_v = 0.0, max_omega = 0.0, max_acc = 0.0, max_acc_omega = 0.0;
  double min_clearance = 1e9;  // footprint clearance to the obstacles (dynamic at sim time)
  Vec2 final_position = Vec2::Zero();
};

/// Closed loop at 10 Hz with exact unicycle integration of the command.
LoopResult drive(TebPlanner& planner, RobotState state, const Vec2& goal, ObstacleSet obstacles, int max_cycles,
                 double goal_tol = 0.25) {
  LoopResult r;
  const double dt = 0.1;
  const std::vector<Vec2> path{state.position, goal};
  for (int k = 0; k < max_cycles; ++k) {
    const LocalPlan plan = planner.plan(state, path, obstacles);
    const VelocityCommand c = plan.command;
    r.max_v = std::max(r.max_v, std::abs(c.v));
    r.max_omega = std::max(r.max_omega, std::abs(c.omega));
    r.max_acc = std::max(r.max_acc, std::abs(c.v - state.v) / dt);
    r.max_acc_omega = std::max(r.max_acc_omega, std::abs(c.omega - state.omega) / dt);
    // integrate in 10 sub-steps
    for (int s = 0; s < 10; ++s) {
      state.position += Vec2(std::cos(state.theta), std::sin(state.theta)) * (c.v * dt / 10);
      state.theta += c.omega * dt / 10;
    }
    state.v = c.v;
    state.omega = c.omega;
    for (CircleObstacle& o : obstacles.circles)
      if (o.dynamic) o.center += o.velocity * dt;
    r.min_clearance = std::min(r.min_clearance, min_clearance(state.position, 0.177, obstacles, 0.0, false));
    r.cycles = k + 1;
    r.final_position = state.position;
    if ((state.position - goal).norm() < goal_tol) {
      r.reached = true;
      break;
    }
  }
  return r;
}

}  // namespace

TEST_CASE("teb_optimizer analytic Jacobian matches finite differences") {
  // A bent band near a circle, a segment and a polygon, with the robot moving: every
  // term family is active somewhere. Central differences with h = 1e-6 agree to 1e-4.
  TebParams teb;
  // The predicted radius grows with t_i like the position moves with it: frozen per outer
  // loop by design (see the dynamic circle below), so switched off here.
  teb.dynamic_obstacle_uncertainty_growth = 0.0;
  RobotLimits robot;
  TebOptimizer opt(teb, robot);
  Band band;
  for (int i = 0; i < 7; ++i) band.poses.push_back({0.25 * i, 0.05 * i * i, 0.3 * i - 0.5});
  band.dts = {0.2, 0.1, 0.4, 0.3, 0.05, 0.3};
  ObstacleSet obs;
  // Dynamic circle with zero velocity: t_i is frozen per outer loop (as upstream
  // EdgeDynamicObstacle), so d/d(dT) of a moving obstacle term is 0 by design.
  obs.circles.push_back({{0.8, 0.5}, {0.0, 0.0}, 0.2, 0.2, true, 1});
  obs.segments.push_back({{0.0, -0.4}, {1.5, -0.3}});
  obs.polygons.push_back({{{1.0, 0.9}, {1.4, 0.9}, {1.2, 1.3}}});
  TebProblem problem;
  problem.obstacles = &obs;
  problem.via_points = {{0.6, 0.0}, {1.1, 0.5}};
  problem.start_v = 0.3;
  problem.start_omega = -0.2;
  std::vector<double> r0;
  std::vector<std::vector<double>> J;
  opt.residuals_and_jacobian(band, problem, r0, J);
  REQUIRE(r0.size() > 20);
  const int n_vars = 4 * 7 - 7;
  auto perturbed = [&](int var, double h) {
    Band b = band;
    if (var % 4 == 0) {
      b.dts[var / 4] += h;
    } else {
      const int pose = (var + 3) / 4;
      const int comp = (var + 3) % 4;
      if (comp == 0) b.poses[pose].x += h;
      if (comp == 1) b.poses[pose].y += h;
      if (comp == 2) b.poses[pose].theta += h;
    }
    std::vector<double> r;
    std::vector<std::vector<double>> j;
    opt.residuals_and_jacobian(b, problem, r, j);
    return r;
  };
  int checked = 0;
  for (int v = 0; v < n_vars; ++v) {
    const double h = 1e-6;
    const std::vector<double> rp = perturbed(v, h), rm = perturbed(v, -h);
    if (rp.size() != r0.size() || rm.size() != r0.size()) continue;  // a penalty switched on/off
    for (std::size_t k = 0; k < r0.size(); ++k) {
      const double numeric = (rp[k] - rm[k]) / (2 * h);
      INFO("var " << v << " residual " << k);
      CHECK(J[k][static_cast<std::size_t>(v)] == Approx(numeric).margin(1e-4).epsilon(1e-4));
      ++checked;
    }
  }
  CHECK(checked > 500);
}

TEST_CASE("teb_planner reaches the goal on an empty map within the limits") {
  // 4 m straight ahead from rest, done within 0.25 m. Accelerating 0 -> 0.7 m/s at 1 m/s^2
  // takes 0.7 s over 0.245 m, the remaining 3.505 m at 0.7 m/s take 5.0 s: at least
  // 5.7 s = 57 cycles (55 with the 10 Hz discretisation); allow 110. Limits are the Turtlebot-2's:
  // |v| <= 0.7, |omega| <= pi, |dv|/dt <= 1.0, |domega|/dt <= 2.0 (+1e-9).
  TebPlanner planner;
  RobotState s;
  const LoopResult r = drive(planner, s, {4.0, 0.0}, {}, 110);
  CHECK(r.reached);
  CHECK(r.cycles >= 55);
  CHECK(r.max_v <= 0.7 + 1e-9);
  CHECK(r.max_v >= 0.65);  // it actually drives at cruise speed
  CHECK(r.max_omega <= M_PI + 1e-9);
  CHECK(r.max_acc <= 1.0 + 1e-9);
  CHECK(r.max_acc_omega <= 2.0 + 1e-9);
}

TEST_CASE("teb_planner turns toward a goal behind it within the limits") {
  // Goal 2 m behind: the robot must rotate ~pi and drive; omega never exceeds pi rad/s.
  TebPlanner planner;
  RobotState s;
  const LoopResult r = drive(planner, s, {-2.0, 0.3}, {}, 150);
  CHECK(r.reached);
  CHECK(r.max_omega <= M_PI + 1e-9);
  CHECK(r.max_acc_omega <= 2.0 + 1e-9);
}

TEST_CASE("teb_planner passes a static obstacle on the straight line at min_obstacle_dist") {
  // Circle r = 0.3 at (2.5, 0.02) on the straight line (0,0) -> (5,0). The footprint
  // (r = 0.177) must stay >= min_obstacle_dist = 0.25 from it, i.e. the centre >= 0.727 m
  // from the obstacle centre; allow 0.01 m for the 10 Hz integration.
  TebPlanner planner;
  ObstacleSet obs;
  obs.circles.push_back({{2.5, 0.02}, {0, 0}, 0.3, 0.3, false, 1});
  RobotState s;
  const LoopResult r = drive(planner, s, {5.0, 0.0}, obs, 200);
  CHECK(r.reached);
  CHECK(r.min_clearance >= planner.params().teb.min_obstacle_dist - 0.01);
}

TEST_CASE("teb_planner with velocity information clears a head-on obstacle's predicted positions") {
  // Robot at rest at the origin, goal 3 m ahead; obstacle r = 0.3 at (3.5, 0) moving at
  // -0.8 m/s along x. At the time t_i of each band pose the obstacle is at
  // (3.5 - 0.8 t_i, 0). The band planned with velocities keeps every pose's footprint
  // >= 0 from those predicted positions (soft constraint, aims at 0.25 + eps); the band
  // planned with the obstacle static at (3.5, 0) drives straight to (3, 0) on the axis and
  // meets the predicted obstacle (clearance < 0 for some pose).
  ObstacleSet obs;
  obs.circles.push_back({{3.5, 0.0}, {-0.8, 0.0}, 0.3, 0.3, true, 7});
  const std::vector<Vec2> path{{0, 0}, {3, 0}};
  RobotState s;
  auto worst_predicted_clearance = [&](const LocalPlan& plan) {
    double worst = 1e9;
    for (const TimedPose& p : plan.trajectory) {
      const Vec2 c = obs.circles[0].center + obs.circles[0].velocity * p.t;
      worst = std::min(worst, (p.position - c).norm() - 0.3 - 0.177);
    }
    return worst;
  };
  PlannerParams with;
  TebPlanner aware(with);
  const LocalPlan a = aware.plan(s, path, obs);
  PlannerParams without;
  without.teb.include_dynamic_obstacles = false;
  TebPlanner blind(without);
  const LocalPlan b = blind.plan(s, path, obs);
  INFO("aware worst " << worst_predicted_clearance(a) << " blind worst " << worst_predicted_clearance(b));
  CHECK(a.status == PlanStatus::ok);
  CHECK(worst_predicted_clearance(a) >= 0.0);
  CHECK(worst_predicted_clearance(b) < 0.0);
}

TEST_CASE("teb_planner warm start needs fewer iterations than a cold start") {
  // Same state, path and obstacle twice: the second call starts from the converged band
  // and stops its inner loops early (relative cost decrease < 1e-3), a cold planner
  // spends (about) the full 4 x 5 per candidate.
  ObstacleSet obs;
  obs.circles.push_back({{1.5, 0.3}, {0, 0}, 0.3, 0.3, false, 1});
  const std::vector<Vec2> path{{0, 0}, {3, 0}};
  RobotState s;
  PlannerParams p;
  p.teb.enable_homotopy_class_planning = false;
  TebPlanner warm(p);
  const LocalPlan cold = warm.plan(s, path, obs);
  const LocalPlan hot = warm.plan(s, path, obs);
  INFO("cold " << cold.iterations << " warm " << hot.iterations);
  CHECK(hot.iterations < cold.iterations);
  TebPlanner fresh(p);
  CHECK(fresh.plan(s, path, obs).iterations == cold.iterations);  // deterministic
}

TEST_CASE("teb_planner reports no_global_path and stops at the goal") {
  TebPlanner planner;
  RobotState s;
  CHECK(planner.plan(s, {}, {}).status == PlanStatus::no_global_path);
  const LocalPlan at_goal = planner.plan(s, {{0.1, 0.0}}, {});
  CHECK(at_goal.status == PlanStatus::ok);
  CHECK(at_goal.command.v == 0.0);
  CHECK(at_goal.command.omega == 0.0);
}

TEST_CASE("teb_planner recovers by stopping when boxed in") {
  // Obstacles ring the robot at 0.3 m clearance... moving inward: every band's first poses
  // collide, so the planner must not drive: v = 0 and status recovering.
  ObstacleSet obs;
  for (int k = 0; k < 12; ++k) {
    const double a = k * M_PI / 6;
    const Vec2 c(0.6 * std::cos(a), 0.6 * std::sin(a));
    obs.circles.push_back({c, -c.normalized() * 1.0, 0.2, 0.2, true, k});
  }
  TebPlanner planner;
  RobotState s;
  const LocalPlan plan = planner.plan(s, {{0, 0}, {3, 0}}, obs);
  CHECK(plan.status == PlanStatus::recovering);
  CHECK(plan.command.v == 0.0);
}

TEST_CASE("teb_planner alternatives find cheaper collision-free bands than a single band") {
  // 40 random layouts (std::mt19937_64 seed 2024): 1-3 circles r in [0.2, 0.4] near the
  // straight line (0,0) -> (3,0), x in [1.0, 2.2], y in [-0.3, 0.3]. One cold cycle each,
  // single band vs alternatives. In a cold cycle every candidate gets the full budget and
  // the single band is one of them, so the chosen cost can only be lower or equal; the
  // statistic is how often it is clearly lower (> 5 %) and how often the chosen band is
  // collision-free over its whole horizon (footprint clearance >= 0).
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> ux(1.0, 2.2), uy(-0.3, 0.3), ur(0.2, 0.4);
  std::uniform_int_distribution<int> un(1, 3);
  PlannerParams single_p;
  single_p.teb.enable_homotopy_class_planning = false;
  int cheaper = 0, worse = 0, free_single = 0, free_alt = 0;
  const int layouts = 40;
  for (int k = 0; k < layouts; ++k) {
    ObstacleSet obs;
    const int n = un(rng);
    for (int i = 0; i < n; ++i) {
      const double x = ux(rng), y = uy(rng), r = ur(rng);
      obs.circles.push_back({{x, y}, {0, 0}, r, r, false, i});
    }
    const std::vector<Vec2> path{{0, 0}, {3, 0}};
    TebPlanner single(single_p), alt;
    const LocalPlan a = single.plan({}, path, obs);
    const LocalPlan b = alt.plan({}, path, obs);
    auto band_clearance = [&](const LocalPlan& p) {
      double c = 1e9;
      for (const TimedPose& q : p.trajectory) c = std::min(c, min_clearance(q.position, 0.177, obs, 0.0, false));
      return c;
    };
    free_single += (a.status == PlanStatus::ok && band_clearance(a) >= 0.0) ? 1 : 0;
    free_alt += (b.status == PlanStatus::ok && band_clearance(b) >= 0.0) ? 1 : 0;
    const double ca = single.last_stats().selected_cost, cb = alt.last_stats().selected_cost;
    if (a.status == PlanStatus::ok && b.status == PlanStatus::ok) {
      if (cb < 0.95 * ca) ++cheaper;
      if (cb > ca * (1.0 + 1e-9)) ++worse;
    }
  }
  WARN("alternatives vs single band over " << layouts << " layouts: cheaper by >5% in " << cheaper
                                           << ", collision-free " << free_alt << " vs " << free_single);
  CHECK(worse == 0);
  CHECK(cheaper >= 1);
  CHECK(free_alt >= free_single);
}

TEST_CASE("teb_planner alternatives pass a head-on obstacle that a single band runs into") {
  // Closed loop, robot from rest at the origin to (10, 0) at up to 0.7 m/s; a person
  // (r 0.3 + 0.1 m margin) starts at (9, 0) exactly on the line, walking at -v along x.
  // With alternatives a left and a right band exist from the first cycle and the robot
  // sidesteps: footprint clearance to the margin circle stays >= 0 (aims at 0.25 + eps).
  // A single band is symmetric about the line and cannot pick a side in time: the person
  // runs into it (clearance < 0) at every tested speed.
  for (double speed : {0.4, 0.8, 1.2}) {
    ObstacleSet obs;
    obs.circles.push_back({{9.0, 0.0}, {-speed, 0.0}, 0.4, 0.3, true, 1});
    TebPlanner alt;
    PlannerParams single_p;
    single_p.teb.enable_homotopy_class_planning = false;
    single_p.teb.mover_evasion = false;  // the band alone (evasion would step it aside: test_mover_evasion)
    TebPlanner single(single_p);
    const LoopResult a = drive(alt, {}, {10.0, 0.0}, obs, 300);
    const LoopResult b = drive(single, {}, {10.0, 0.0}, obs, 300);
    INFO("speed " << speed << ": alternatives clearance " << a.min_clearance << ", single " << b.min_clearance);
    CHECK(a.reached);
    CHECK(a.min_clearance >= 0.0);
    CHECK(b.min_clearance < 0.0);
  }
}

TEST_CASE("teb_planner ignores non-finite obstacles and stops on a broken state") {
  // A NaN circle is dropped (the plan equals the plan without it); a NaN state gives a
  // zero command with status recovering, never a crash.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ObstacleSet with_nan;
  with_nan.circles.push_back({{nan, 0.0}, {0, 0}, 0.3, 0.3, false, 1});
  with_nan.polygons.push_back({{{1.0, nan}, {2.0, 0.0}}});
  const std::vector<Vec2> path{{0, 0}, {3, 0}};
  TebPlanner a, b;
  const LocalPlan pa = a.plan({}, path, with_nan);
  const LocalPlan pb = b.plan({}, path, {});
  CHECK(pa.command.v == pb.command.v);
  CHECK(pa.command.omega == pb.command.omega);
  RobotState broken;
  broken.theta = nan;
  const LocalPlan pc = a.plan(broken, path, {});
  CHECK(pc.status == PlanStatus::recovering);
  CHECK(pc.command.v == 0.0);
}

TEST_CASE("teb_planner is deterministic: same inputs, same bits") {
  // Two planners driven through the same head-on encounter give bit-identical results.
  ObstacleSet obs;
  obs.circles.push_back({{6.0, 0.1}, {-0.8, 0.0}, 0.4, 0.3, true, 1});
  obs.circles.push_back({{3.0, -0.6}, {0.0, 0.0}, 0.3, 0.3, false, 2});
  TebPlanner a, b;
  const LoopResult ra = drive(a, {}, {8.0, 0.0}, obs, 120);
  const LoopResult rb = drive(b, {}, {8.0, 0.0}, obs, 120);
  CHECK(ra.cycles == rb.cycles);
  CHECK(ra.min_clearance == rb.min_clearance);
  CHECK(ra.max_acc == rb.max_acc);
}

TEST_CASE("teb_planner drives through a doorway narrower than 2 (radius + min_obstacle_dist)") {
  // A wall x = 2.5 with a doorway y in (-0.33, 0.33): 0.66 m < 2 (0.177 + 0.25) = 0.854 m.
  // At the doorway's centre the footprint clearance is h = 0.33 - 0.177 = 0.153 m, below
  // min_obstacle_dist + penalty_epsilon = 0.30. With narrow_passage_min_dist each pose in the
  // doorway asks only for h - 0.05 = 0.103 m, so the band stays centred: the robot reaches
  // (5, 0) and its clearance stays near h (>= 0.14, 1.3 cm for the 10 Hz integration;
  // measured 0.152).
  ObstacleSet obs;
  obs.segments.push_back({{2.5, 0.33}, {2.5, 3.0}});
  obs.segments.push_back({{2.5, -0.33}, {2.5, -3.0}});
  RobotState s;
  s.position = {0.0, 0.03};
  PlannerParams params;
  params.teb.control_period = 0.1;
  REQUIRE(params.teb.narrow_passage_min_dist);
  TebPlanner planner(params);
  const LoopResult r = drive(planner, s, {5.0, 0.0}, obs, 300);
  CHECK(r.reached);
  CHECK(r.min_clearance >= 0.14);
}

TEST_CASE("teb_optimizer narrow_passage_min_dist keeps poses in a doorway instead of hopping it") {
  // The doorway above; one optimize() (4 outer loops) of the band initialised on the line
  // (1.5, 0) -> (3.5, 0), poses every max_v dt_ref = 0.21 m. Upstream (false) asks 0.30 m from
  // both jambs: a pose in the doorway is pushed out along the band (a saddle), so no inner pose
  // stays within 0.25 m of x = 2.5 and the band crosses with one long edge (measured 0.65 m,
  // nearest pose 0.30 m away). With the rule the spacing stays ~dt_ref apart (every edge
  // <= 0.3 m; measured 0.25) and a pose sits in the doorway (within 0.15 m; measured 0.045).
  ObstacleSet obs;
  obs.segments.push_back({{2.5, 0.33}, {2.5, 3.0}});
  obs.segments.push_back({{2.5, -0.33}, {2.5, -3.0}});
  TebProblem problem;
  problem.obstacles = &obs;
  problem.start_v = 0.7;
  auto optimized = [&](bool rule, double& max_edge, double& nearest_to_door) {
    TebParams teb;
    teb.narrow_passage_min_dist = rule;
    const RobotLimits robot;
    TebOptimizer optimizer(teb, robot);
    Band band = init_band_along_path({{1.5, 0.0}, {3.5, 0.0}}, {1.5, 0.0, 0.0}, {3.5, 0.0, 0.0}, teb, robot);
    optimizer.optimize(band, problem);
    max_edge = 0.0;
    nearest_to_door = 1e9;
    for (std::size_t i = 0; i + 1 < band.size(); ++i)
      max_edge = std::max(max_edge, (band.poses[i + 1].position() - band.poses[i].position()).norm());
    for (std::size_t i = 1; i + 1 < band.size(); ++i)
      nearest_to_door = std::min(nearest_to_door, std::abs(band.poses[i].x - 2.5));
  };
  double edge_upstream, door_upstream, edge_rule, door_rule;
  optimized(false, edge_upstream, door_upstream);
  optimized(true, edge_rule, door_rule);
  CHECK(edge_upstream > 0.5);
  CHECK(door_upstream > 0.25);
  CHECK(edge_rule <= 0.3);
  CHECK(door_rule < 0.15);
}

TEST_CASE("teb_optimizer dynamic_obstacle_uncertainty_growth widens a predicted obstacle with its lead time") {
  // Band (0,0) -> (1,0) -> (2,0), dT = 1 s each; one dynamic circle r 0.1 at (1, 0.9), still
  // (v = 0), so the middle pose meets it at t = 1 s. Footprint clearance without growth:
  // 0.9 - 0.1 - 0.177 = 0.623 m, beyond dynamic_obstacle_inflation_dist 0.6 and min_obstacle_dist
  // + eps 0.30: obstacle cost 0. With growth 0.3 m/s the radius at t = 1 s is 0.4, clearance
  // 0.323 m: no min-distance term, inflation term 0.1 * (0.6 - 0.323)^2 = 0.0076729.
  Band band;
  band.poses = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  band.dts = {1.0, 1.0};
  ObstacleSet obs;
  CircleObstacle c;
  c.center = Vec2(1.0, 0.9);
  c.radius = 0.1;
  c.dynamic = true;
  obs.circles.push_back(c);
  TebProblem problem;
  problem.obstacles = &obs;
  const RobotLimits robot;
  TebParams fixed;
  fixed.dynamic_obstacle_uncertainty_growth = 0.0;
  TebParams growing;
  growing.dynamic_obstacle_uncertainty_growth = 0.3;
  TebOptimizer a(fixed, robot), b(growing, robot);
  CHECK(a.evaluate_cost(band, problem).obstacle == Approx(0.0).margin(1e-12));
  CHECK(b.evaluate_cost(band, problem).obstacle == Approx(0.1 * 0.277 * 0.277).epsilon(1e-9));
  // At t = 2 s (dT = 2 s) the growth 0.6 m is capped at dynamic_obstacle_uncertainty_max 0.3 m:
  // the same cost as at 1 s. With the cap at 1 m the radius is 0.7: clearance 0.023 m, min-distance
  // term 50 * (0.30 - 0.023)^2 = 3.83645 plus inflation 0.1 * (0.6 - 0.023)^2 = 0.0332929.
  REQUIRE(growing.dynamic_obstacle_uncertainty_max == 0.3);
  band.dts = {2.0, 2.0};
  CHECK(b.evaluate_cost(band, problem).obstacle == Approx(0.1 * 0.277 * 0.277).epsilon(1e-9));
  TebParams wide = growing;
  wide.dynamic_obstacle_uncertainty_max = 1.0;
  TebOptimizer w(wide, robot);
  CHECK(w.evaluate_cost(band, problem).obstacle == Approx(50.0 * 0.277 * 0.277 + 0.1 * 0.577 * 0.577).epsilon(1e-9));
  // A static circle is not widened.
  obs.circles[0].dynamic = false;
  CHECK(b.evaluate_cost(band, problem).obstacle == Approx(0.0).margin(1e-12));
}

TEST_CASE("teb_planner seeds classes only around obstacles within homotopy_obstacle_max_path_dist, movers by their predictions") {
  // One cold cycle on the straight path (0,0) -> (3,0); a circle r = 0.2 beside its middle.
  // homotopy_obstacle_max_path_dist = 1.5: at y = 0.2 + 1.5 - 0.01 the circle is 1.49 m from
  // the path and seeds bands passing it (more than one candidate), at y = 0.2 + 1.5 + 0.01 it
  // is 1.51 m away and seeds none (one candidate). A mover that starts 5 m to the side and
  // walks across the path at 1 m/s comes within the cut-off during the robot's drive (about
  // 3 / 0.7 + 1 = 5.3 s), so it seeds classes too, although its centre is far now.
  const std::vector<Vec2> path{{0, 0}, {3, 0}};
  auto candidates_with = [&](const CircleObstacle& c) {
    ObstacleSet obs;
    obs.circles.push_back(c);
    TebPlanner planner;
    planner.plan({}, path, obs);
    return planner.last_stats().candidates;
  };
  const double r = 0.2, cutoff = PlannerParams{}.teb.homotopy_obstacle_max_path_dist;
  REQUIRE(cutoff == 1.5);
  CHECK(candidates_with({{1.5, r + cutoff - 0.01}, {0, 0}, r, r, false, 0}) > 1);
  CHECK(candidates_with({{1.5, r + cutoff + 0.01}, {0, 0}, r, r, false, 0}) == 1);
  CHECK(candidates_with({{1.5, 5.0}, {0.0, -1.0}, r, r, true, 0}) > 1);
  CHECK(candidates_with({{1.5, 5.0}, {0.0, 1.0}, r, r, true, 0}) == 1);  // walking away
}
