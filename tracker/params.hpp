#pragma once
/// The tracker's one params struct (paper Section III). Every field: default, unit, source.
/// The defaults are the paper as printed: its values, and its form wherever it gives one
/// (eq. (2) centred median, eq. (4) as printed, Algorithm 1's 0.2 |S| test, circles for
/// blocks under T_N points at the chord midpoint, no circle merging, the 5 / 3 / T_max gates).
/// "ours" marks a value the paper leaves open, with the reason. The sensible variants the
/// experiments use are the `experiments` preset (bench/params/presets.cpp).
///
/// Each struct's serialize(a) visits its fields, Drake-Serialize style, so reading, listing
/// and the schema come from one list: a.field(name, field, unit, range, source) per field,
/// a.group(name, sub) per nested struct. `range` is an interval ("[0, inf)", "(0, 1]"; ""
/// for bools and enums); an enum is visited by the names its enum_names() overload gives.
#include <array>
#include <utility>

namespace sidestep::tracker {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

/// Which scans the 3x3 median of eq. (2) reads.
enum class MedianMode {
  centered,  ///< eq. (2) as printed: scans t-1, t, t+1; output for t appears one scan later
  causal,    ///< scans t-2, t-1, t: no latency, but the output lags the world by one scan
  spatial,   ///< ours: beams i-1..i+1 of scan t only (moving legs survive; see README)
  off,       ///< no median (range filter only)
};
constexpr EnumNames<MedianMode, 4> enum_names(MedianMode) {
  return {{{MedianMode::centered, "centered"}, {MedianMode::causal, "causal"},
           {MedianMode::spatial, "spatial"}, {MedianMode::off, "off"}}};
}

/// Eq. (4), the dynamic amplification factor k beyond T_d.
enum class SegmentationVariant {
  printed,  ///< k = W R_i R_{i+1} / (100 (R_i + R_{i+1})): shrinks beyond T_d (as printed)
  growing,  ///< k = k_near * mean_range / T_d: grows with range, continuous at T_d (as the text says)
};
constexpr EnumNames<SegmentationVariant, 2> enum_names(SegmentationVariant) {
  return {{{SegmentationVariant::printed, "printed"}, {SegmentationVariant::growing, "growing"}}};
}

/// How a small block becomes a circle (Section III-A-3).
enum class CircleVariant {
  chord_midpoint,  ///< the paper: centre = chord midpoint, radius = farthest point from it
  least_squares,   ///< algebraic (Kasa) circle fit, falls back to chord_midpoint when ill-posed
};
constexpr EnumNames<CircleVariant, 2> enum_names(CircleVariant) {
  return {{{CircleVariant::chord_midpoint, "chord_midpoint"}, {CircleVariant::least_squares, "least_squares"}}};
}

/// Which blocks Algorithm 1 turns into circles.
enum class CircleRule {
  point_count,           ///< the paper: fewer than T_N points
  point_count_or_chord,  ///< ours: also blocks whose chord |S| < max_circle_chord (a person at 2 m has > T_N points)
};
constexpr EnumNames<CircleRule, 2> enum_names(CircleRule) {
  return {{{CircleRule::point_count, "point_count"},
           {CircleRule::point_count_or_chord, "point_count_or_chord"}}};
}

/// How a detection that no dynamic track explains reaches the planner (TrackerOutput users).
enum class StaticShape {
  circle,        ///< the paper: every obstacle is its circle (radius with the safety margin)
  surface_hull,  ///< ours: the convex hull of its surface sample (Circle::surface), the returns the
                 ///< lidar saw, where the circle misfits the sample by more than circle_fit_tolerance
                 ///< (0: always); a box's fitted circle no longer closes the gap beside it
};
constexpr EnumNames<StaticShape, 2> enum_names(StaticShape) {
  return {{{StaticShape::circle, "circle"}, {StaticShape::surface_hull, "surface_hull"}}};
}

/// When Algorithm 1 stops splitting a block and keeps it as one line.
enum class SplitCriterion {
  relative_chord,  ///< the paper: a line when D_max < split_ratio |S|. With a long chord this
                   ///< tolerates a lot: an L-shaped corner with arms 0.5 m and 6.5 m has
                   ///< D_max = 0.50 m < 0.2 * 6.52 m, so it becomes one line cutting the corner
  absolute,        ///< obstacle_detector: a line when D_max < max_split_distance +
                   ///< distance_proportion * range of the farthest point (0.2 m + r * 0.00628)
};
constexpr EnumNames<SplitCriterion, 2> enum_names(SplitCriterion) {
  return {{{SplitCriterion::relative_chord, "relative_chord"}, {SplitCriterion::absolute, "absolute"}}};
}

/// Coarse association gates (Section III-B-1a).
enum class GateVariant {
  paper,        ///< thresholds 5 and 3 and T_max = 5 only (read as metres)
  motion_gate,  ///< the paper's thresholds AND a new circle must be reachable at max_speed
                ///< since the track's last hit (the gate grows linearly while it coasts)
  mahalanobis,  ///< the paper's thresholds AND the innovation's squared Mahalanobis distance
                ///< under the Kalman prediction, e^T (P_xy + R_xy)^-1 e, is <= innovation_gate
};
constexpr EnumNames<GateVariant, 3> enum_names(GateVariant) {
  return {{{GateVariant::paper, "paper"}, {GateVariant::motion_gate, "motion_gate"},
           {GateVariant::mahalanobis, "mahalanobis"}}};
}

/// What turns a confirmed track dynamic (III-B leaves it open).
enum class MotionEvidenceVariant {
  speed_gate,  ///< ours, the paper's reading: the Kalman speed alone (Management gates, with hysteresis)
  free_space,  ///< the speed gate AND free-space violation (DATMO, IJRR 2007): tracker/motion_evidence.hpp
};
constexpr EnumNames<MotionEvidenceVariant, 2> enum_names(MotionEvidenceVariant) {
  return {{{MotionEvidenceVariant::speed_gate, "speed_gate"}, {MotionEvidenceVariant::free_space, "free_space"}}};
}

struct TrackerParams {
  struct Preprocess {
    MedianMode median_mode = MedianMode::centered;  ///< eq. (2); centered is the paper's
    template <class A>
    void serialize(A& a) {
      a.field("median_mode", median_mode, "", "", "eq. (2): which scans the 3x3 median reads");
    }
  } preprocess;

  struct Segmentation {
    double robot_width = 0.354;  ///< [m] W, eq. (3)-(5): Turtlebot-2 width, 2 * 0.177 m (paper IV)
    double t_d = 10.0;           ///< [m] T_d, eq. (4)
    double k_near = 0.15;        ///< [-] k for mean range <= T_d, eq. (4)
    /// eq. (4) as printed (the paper's); `growing` does what the text of III-A-2 says
    SegmentationVariant variant = SegmentationVariant::printed;
    /// [points] ours: smaller blocks are dropped as noise (2 returns cannot tell a leg from
    /// speckle; a 0.12 m leg at 7 m still gives 3 beams at 0.35 deg)
    int min_block_points = 3;
    template <class A>
    void serialize(A& a) {
      a.field("robot_width", robot_width, "m", "(0, inf)", "eq. (3)-(5) W: Turtlebot-2 width (paper IV)");
      a.field("t_d", t_d, "m", "(0, inf)", "eq. (4) T_d");
      a.field("k_near", k_near, "-", "(0, inf)", "eq. (4): k for mean range <= T_d");
      a.field("variant", variant, "", "", "eq. (4) as printed; growing: as the text of III-A-2 says");
      a.field("min_block_points", min_block_points, "points", "[1, inf)", "ours: smaller blocks are noise");
    }
  } segmentation;

  struct Classification {
    int t_n = 10;                ///< [points] T_N, Algorithm 1
    double split_ratio = 0.2;    ///< [-] D_max < split_ratio |S| is a line, Algorithm 1
    /// which split test Algorithm 1 uses; see SplitCriterion and the README
    SplitCriterion split_criterion = SplitCriterion::relative_chord;
    double max_split_distance = 0.2;      ///< [m] obstacle_detector max_split_distance (absolute)
    double distance_proportion = 0.00628;  ///< [m/m] obstacle_detector distance_proportion (absolute)
    double t_io = 1.0;           ///< [-] T_io, Algorithm 2. ours: convex when inside > outside
    /// [m] safety margin added to the radius. Paper: "a margin value defined as a safe
    /// distance", no value; obstacle_detector radius_enlargement = 0.25
    double safety_margin = 0.25;
    CircleVariant circle_variant = CircleVariant::chord_midpoint;  ///< paper's, see README
    /// Algorithm 1 (the paper's): circles are blocks under T_N points. At 0.36 deg a walking
    /// person closer than ~5 m gives >= T_N points and becomes a line, never tracked;
    /// point_count_or_chord (ours) also makes short-chord blocks circles
    CircleRule circle_rule = CircleRule::point_count;
    double max_circle_chord = 0.7;  ///< [m] ours (point_count_or_chord): a walking person's two legs, side on
    /// [m] ours: a least-squares fit larger than this is ill-posed (nearly straight arc);
    /// fall back to the chord midpoint (obstacle_detector max_circle_radius = 0.6)
    double max_fit_radius = 0.6;
    /// [m] circles whose centres are closer than this are one obstacle (a person whose legs
    /// are more than W apart gives two blocks). 0 (the paper: no merging) turns it off; the
    /// experiments use 0.45 (ours; obstacle_detector also merges overlapping circles)
    double circle_merge_distance = 0.0;
    /// how a static detection reaches the planner; surface_hull samples Circle::surface
    StaticShape static_shape = StaticShape::circle;
    /// [m] ours (surface_hull): a circle fits its detection, and stays, when every sampled return
    /// lies within this of it; 0 = always the hull (docs/robustness.md measures 0 and 0.05)
    double circle_fit_tolerance = 0.0;
    template <class A>
    void serialize(A& a) {
      a.field("t_n", t_n, "points", "[1, inf)", "Algorithm 1 T_N");
      a.field("split_ratio", split_ratio, "-", "(0, inf)",
              "Algorithm 1: a line when D_max < split_ratio |S|");
      a.field("split_criterion", split_criterion, "", "",
              "Algorithm 1's split test; absolute: obstacle_detector");
      a.field("max_split_distance", max_split_distance, "m", "[0, inf)",
              "obstacle_detector max_split_distance");
      a.field("distance_proportion", distance_proportion, "m/m", "[0, inf)",
              "obstacle_detector distance_proportion");
      a.field("t_io", t_io, "-", "(0, inf)", "Algorithm 2 T_io; ours: convex when inside > outside");
      a.field("safety_margin", safety_margin, "m", "[0, inf)",
              "III-A-3 margin; obstacle_detector radius_enlargement");
      a.field("circle_variant", circle_variant, "", "", "III-A-3: how a small block becomes a circle");
      a.field("circle_rule", circle_rule, "", "", "Algorithm 1: which blocks become circles");
      a.field("max_circle_chord", max_circle_chord, "m", "(0, inf)",
              "ours (point_count_or_chord): a person side on");
      a.field("max_fit_radius", max_fit_radius, "m", "(0, inf)",
              "ours: larger fits fall back; obstacle_detector 0.6");
      a.field("circle_merge_distance", circle_merge_distance, "m", "[0, inf)",
              "ours: closer circles merge; 0 = paper");
      a.field("static_shape", static_shape, "", "",
              "ours: a static detection to the planner as its circle (paper) or its surface hull");
      a.field("circle_fit_tolerance", circle_fit_tolerance, "m", "[0, inf)",
              "ours (surface_hull): a circle farther than this from a return misfits");
    }
  } classification;

  struct Background {
    /// [m] ours: a point within this distance of an occupied cell lies on known structure
    /// (two 0.05 m cells: map quantisation plus the Hokuyo's +-30 mm)
    double tolerance = 0.1;
    /// [-] ours: a circle is background when at least this share of its points is on structure
    double min_fraction = 0.5;
    template <class A>
    void serialize(A& a) {
      a.field("tolerance", tolerance, "m", "[0, inf)",
              "ours: two 0.05 m cells (map quantisation + lidar noise)");
      a.field("min_fraction", min_fraction, "-", "[0, 1]", "ours: share of a circle's points on structure");
    }
  } background;

  struct Association {
    double position_threshold = 5.0;  ///< [m] position distance gate, III-B-1a ("5")
    double radius_threshold = 3.0;    ///< [m] radius distance gate, III-B-1a ("3")
    double t_max = 5.0;               ///< [m] T_max on M_{n->o}, M_{o->n}, III-B-1a
    /// the paper's gates. With 5 m gates every new person near an old track is a fission of
    /// it; the motion_gate and mahalanobis variants (ours) add a tighter test
    GateVariant gate = GateVariant::paper;
    double max_speed = 2.5;   ///< [m/s] ours (motion_gate): fastest obstacle we expect (a jogger)
    double gate_slack = 0.3;  ///< [m] ours (motion_gate): detection noise + leg swing allowance
    /// [-] ours (mahalanobis): chi-square quantile for 2 degrees of freedom at 99 %
    double innovation_gate = 9.21;
    /// ours: after the gates, a confirmed track left unmatched takes the nearest detection left
    /// unmatched within the motion gate (max_speed x time since its last hit + gate_slack, around
    /// where it stood at that hit), and
    /// its velocity variance restarts at initial_speed_std^2: a walker that turns, stops or
    /// starts leaves a constant-velocity prediction's covariance but not the reach of a person
    bool maneuver_recovery = false;
    template <class A>
    void serialize(A& a) {
      a.field("position_threshold", position_threshold, "m", "(0, inf)", "III-B-1a position gate (5)");
      a.field("radius_threshold", radius_threshold, "m", "(0, inf)", "III-B-1a radius gate (3)");
      a.field("t_max", t_max, "m", "(0, inf)", "III-B-1a T_max");
      a.field("gate", gate, "", "", "III-B-1a gates; motion_gate and mahalanobis are ours");
      a.field("max_speed", max_speed, "m/s", "(0, inf)", "ours (motion_gate): a jogger");
      a.field("gate_slack", gate_slack, "m", "[0, inf)", "ours (motion_gate): detection noise + leg swing");
      a.field("innovation_gate", innovation_gate, "-", "(0, inf)",
              "ours (mahalanobis): chi-square 2 dof, 99 %");
      a.field("maneuver_recovery", maneuver_recovery, "", "",
              "ours: a lost confirmed track takes a leftover detection in the motion gate, velocity variance reset");
    }
  } association;

  struct Kalman {
    double accel_std = 1.0;         ///< [m/s^2] ours: std of w for x and y, eq. (7)/(12) (walking people: smooth, they turn and stop)
    double radius_rate_std = 0.2;   ///< [m/s^2] ours: std of w for r (legs swing in and out of the block)
    double position_std = 0.15;     ///< [m] ours: std of v for x, y, eq. (10)/(12) (circle centre jumps as legs swing and the median eats them)
    double radius_std = 0.05;       ///< [m] ours: std of v for r
    double initial_speed_std = 1.0; ///< [m/s] ours: std of the first velocity (walking speed)
    double initial_radius_rate_std = 0.1;  ///< [m/s] ours
    /// [-] ours, maneuver detection by noise-level switching (Bar-Shalom, Li, Kirubarajan 2001,
    /// Sec. 11.2): a hit whose position innovation's squared Mahalanobis distance under the
    /// prediction exceeds this has its last prediction redone with maneuver_accel_std before the
    /// update, so a walker that starts, stops or turns is followed within a few scans instead of
    /// lagging. 0 (the paper: one fixed Q) turns it off; 5.99 is chi-square 2 dof at 95 %
    double maneuver_nis = 0.0;
    double maneuver_accel_std = 3.0;  ///< [m/s^2] ours (maneuver_nis): a walker's start or turn-back
    template <class A>
    void serialize(A& a) {
      a.field("accel_std", accel_std, "m/s^2", "(0, inf)", "ours: eq. (7)/(12) process noise of x, y");
      a.field("radius_rate_std", radius_rate_std, "m/s^2", "(0, inf)", "ours: process noise of r");
      a.field("position_std", position_std, "m", "(0, inf)", "ours: eq. (10)/(12) measurement noise of x, y");
      a.field("radius_std", radius_std, "m", "(0, inf)", "ours: measurement noise of r");
      a.field("initial_speed_std", initial_speed_std, "m/s", "(0, inf)",
              "ours: first velocity (walking speed)");
      a.field("initial_radius_rate_std", initial_radius_rate_std, "m/s", "(0, inf)", "ours");
      a.field("maneuver_nis", maneuver_nis, "-", "[0, inf)",
              "ours (Bar-Shalom 2001 11.2): innovation above this redoes the prediction with maneuver_accel_std; 0 = off");
      a.field("maneuver_accel_std", maneuver_accel_std, "m/s^2", "(0, inf)",
              "ours (maneuver_nis): process noise of a start or turn-back");
    }
  } kalman;

  struct Management {
    int confirmation_count = 3;  ///< [scans] ours: "continuously detected more than predefined times" (III-B)
    double deletion_time = 1.0;  ///< [s] ours: coast this long unmatched, then die (obstacle_detector: 2.0, ghosts walk too far)
    double dynamic_speed = 0.3;  ///< [m/s] ours: speed gate, static -> dynamic above (KF speed noise of a still object ~0.1)
    double static_speed = 0.15;  ///< [m/s] ours: dynamic -> static below (hysteresis)
    template <class A>
    void serialize(A& a) {
      a.field("confirmation_count", confirmation_count, "scans", "[1, inf)",
              "ours: III-B \"more than predefined times\"");
      a.field("deletion_time", deletion_time, "s", "(0, inf)", "ours: coast this long, then die");
      a.field("dynamic_speed", dynamic_speed, "m/s", "[0, inf)", "ours: static -> dynamic above");
      a.field("static_speed", static_speed, "m/s", "[0, inf)", "ours: dynamic -> static below (hysteresis)");
    }
  } management;

  /// Free-space violation (tracker/motion_evidence.hpp); all values ours.
  struct MotionEvidence {
    MotionEvidenceVariant variant = MotionEvidenceVariant::speed_gate;  ///< speed_gate: today's rule
    double min_age = 0.25;  ///< [s] youngest earlier scan compared (a walker moves > margin by then)
    double max_age = 0.6;   ///< [s] oldest earlier scan compared
    int max_scans = 3;      ///< [scans] earlier scans compared, spread over [min_age, max_age]
    double margin = 0.1;    ///< [m] a beam must reach this far beyond a point (Hokuyo +-30 mm, leg swing)
    /// [m] beams passing this close beside a point must reach beyond it too: a leg radius plus
    /// a beam gap, so the edge of a leg or a wall seen at a grazing angle is not "free"
    double lateral_clearance = 0.1;
    int min_free_points = 2;       ///< [points] of a surface sample seen free to count as violation
    double surface_interval = 0.25;  ///< [s] a track keeps one earlier surface about this often
    double hold_time = 0.5;  ///< [s] a dynamic track turns static when its last violation is older
    /// ours: an unmatched track whose predicted disc this scan sees free (the beams at and beside
    /// its centre reach past it by its radius + margin) is not there and ends; a track behind an occluder is not seen
    /// free and keeps coasting. false: coasting tracks end by deletion_time only
    bool end_coasting_seen_free = false;
    template <class A>
    void serialize(A& a) {
      a.field("variant", variant, "", "", "ours: speed_gate (Kalman speed only) or free_space (DATMO evidence too)");
      a.field("min_age", min_age, "s", "[0, inf)", "ours: youngest earlier scan compared");
      a.field("max_age", max_age, "s", "[0, inf)", "ours: oldest earlier scan compared");
      a.field("max_scans", max_scans, "scans", "[1, inf)", "ours: earlier scans compared");
      a.field("margin", margin, "m", "[0, inf)", "ours: a beam reaches this far beyond a free point");
      a.field("lateral_clearance", lateral_clearance, "m", "[0, inf)", "ours: free space beside the point too");
      a.field("min_free_points", min_free_points, "points", "[1, inf)", "ours: seen-free points for a violation");
      a.field("surface_interval", surface_interval, "s", "(0, inf)", "ours: a track keeps a surface this often");
      a.field("hold_time", hold_time, "s", "[0, inf)", "ours: dynamic without new violation this long, then static");
      a.field("end_coasting_seen_free", end_coasting_seen_free, "", "",
              "ours: a coasting track whose predicted disc is seen free ends");
    }
  } motion_evidence;

  template <class A>
  void serialize(A& a) {
    a.group("preprocess", preprocess);
    a.group("segmentation", segmentation);
    a.group("classification", classification);
    a.group("background", background);
    a.group("association", association);
    a.group("kalman", kalman);
    a.group("management", management);
    a.group("motion_evidence", motion_evidence);
  }
};

}  // namespace sidestep::tracker
