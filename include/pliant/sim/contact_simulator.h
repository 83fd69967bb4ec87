// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The fast kinematic contact simulator: where a compliant robot ends up when it is commanded
/// toward a target configuration under actuation noise, sliding along surfaces or getting stuck
/// (Phillips-Grafflin 2017, WPI PhD thesis, Appendix B; research notes §4.4–4.6).
///
/// One command runs for `duration` seconds of simulated time in control steps of
/// 1/controller_frequency. Each control step asks the PID controller for a velocity toward the
/// target (error = target ⊖ q, the robot's Difference), perturbs each axis with its actuation
/// noise model, and integrates the step in micro-steps small enough that no robot point moves
/// more than `micro_step_cells` of a cell. After every micro-step each robot point is tested
/// against the environment's signed distance field; points deeper than the collision tolerance
/// are pushed out by the least-squares contact resolver:
///
///   J·Δq = c,  J = the stacked 3 × n point Jacobians of the penetrating points,
///              c_i = n_i·d_i (n_i: the surface normal looked up with the point's motion,
///                             d_i: its penetration depth),
///
/// solved by column-pivoting Householder QR, limited so that no point moves more than one cell,
/// and applied scaled; the scale halves every `scale_decay_interval` iterations down to
/// `min_scale`. A resolve that needs more than `max_resolver_iterations` fails: the robot goes
/// back to its configuration before the micro-step and (by default) the motion ends. Only the
/// normal component of a commanded push is removed, so sliding along a surface emerges from the
/// resolver; a push into a corner has nothing left and the robot stalls (is stuck).
///
/// Three choices differ from the original code, for reasons of accuracy:
///  - the depth is the SDF value divided by its gradient's norm where that exceeds 1 (a Newton
///    step to the zero level): our SDF is sampled at cell centres, so across a surface its
///    slope is 2 and the raw value would overstate the depth twice;
///  - behind a box or mesh face (a normal with a face plane, SurfaceNormalGrid::Lookup) the
///    depth is the point's distance behind that plane, exact where the trilinear SDF rounds
///    the box's edges;
///  - points outside the environment grid are in contact with the grid's boundary (depth: how
///    far outside, normal: inward), rather than reading whatever the field holds at its border.
///
/// A broad phase (point clusters and cached SDF bounds, decisions.md) skips points that cannot
/// touch material and never changes a result. The trilinear SDF rounds concave corners of free
/// space: a body pressed into one rests up to about a third of a cell off it.
///
/// Every robot speaks through the one cost-model seam (model::CostModel: SE(2), SE(3) rigid
/// bodies and arms alike); all of a body's material points take part (empty body points do
/// not). Environment material of any kind is an obstacle: the simulator is rigid, compliance is
/// the controller's. Self-collision of arms is simulated for the pairs the caller names
/// (ContactSimulatorParams::self_collision_pairs). Immutable; Simulate is safe from many
/// threads, each with its own random generator.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pliant/core/random.h>
#include <pliant/model/cost_model.h>
#include <pliant/sim/actuation_noise.h>
#include <pliant/sim/pid_controller.h>
#include <pliant/sim/surface_normal_grid.h>

namespace pliant::sim {

/// Solver and controller settings (defaults: thesis App. B and the original solver, research
/// notes §4.6; the PID gains have no default, they depend on the robot).
struct ContactSimulatorParams {
  PidParams controller;                      ///< One entry per tangent axis of the robot.
  double controller_frequency = 10.0;        ///< Control steps per simulated second, Hz, > 0.
  double duration = 10.0;                    ///< Simulated seconds per command (the planner's step duration), > 0.
  double micro_step_cells = 0.125;           ///< Largest point motion per micro-step, cells, in (0, 1].
  double collision_tolerance_cells = 0.001;  ///< Penetration allowed without contact, cells, >= 0.
  int max_resolver_iterations = 25;          ///< Resolver iterations before a resolve fails, >= 1.
  int scale_decay_interval = 5;              ///< The correction scale decays every this many iterations, >= 1.
  double scale_decay = 0.5;                  ///< Factor of each decay, in (0, 1].
  double min_scale = 0.03125;                ///< Smallest correction scale, in (0, 1].
  bool stop_on_resolve_failure = true;       ///< A failed resolve ends the motion (else: revert, continue).
  bool allow_contacts = true;                ///< false: the first contact reverts the micro-step and ends the motion.
  /// Configuration distance (model::CostModel::Distance) at which the result counts as having
  /// reached the target. Default: two cells (the thesis' SE(2) goal threshold).
  std::optional<double> reached_distance;
  /// The motion ends once this close to the target. Default: half of reached_distance (the
  /// planner's shortcut distance). 0: never end early.
  std::optional<double> shortcut_distance;
  /// A motion not at its target whose last control step touched material and moved no point
  /// farther than this many cells (an upper bound from DisplacementBound) is stuck. Default:
  /// one micro-step.
  std::optional<double> stall_cells;
  /// The contact controller of §4.5: before each control step, the into-surface motion of points
  /// within 1.5 cells of a surface is reduced so that at most one cell of penetration remains,
  /// through the same stacked Jacobians. Off in the thesis' final configurations.
  bool contact_controller = false;
  /// Body pairs (indices into the robot's bodies, a != b, both with material points) whose
  /// points must not enter each other: an arm's self-collision (app::MakeSimulationProblem
  /// passes the exact checker's pair list, collision::ComputeSelfCollisionPairs). A body's
  /// volume here is the cells, at the environment's resolution in its own frame, that hold its
  /// material points; a point of one body deeper than the tolerance in the other's field is
  /// resolved like an environment contact, through the difference of the two bodies' point
  /// Jacobians. Empty: no self-collision.
  std::vector<std::pair<int, int>> self_collision_pairs;
  bool record_trajectory = false;  ///< Keep the configuration after every control step.
  /// Skip points that cannot touch material (clusters and cached bounds, decisions.md). It never
  /// changes a result; false tests every point at every step (for checking it, slower).
  bool broad_phase = true;
};

/// @throws std::invalid_argument naming the field and its value (the PID parameters through
///         sim::Validate(PidParams)).
void Validate(const ContactSimulatorParams& params);

/// Why a simulated motion ended.
enum class SimulationStop {
  kDuration,          ///< The command's duration elapsed.
  kShortcut,          ///< Within shortcut_distance of the target.
  kResolveFailed,     ///< The resolver could not separate the robot (stop_on_resolve_failure).
  kContactForbidden,  ///< A contact with allow_contacts off: the micro-step was reverted.
};

/// Name of a stop reason: duration, shortcut, resolve_failed, contact_forbidden.
const char* StopName(SimulationStop stop);

/// The outcome of one simulated command.
struct SimulationResult {
  Eigen::VectorXd q;     ///< Final configuration.
  bool contact = false;  ///< Some point penetrated (and was resolved) at some time.
  bool reached = false;  ///< Distance(q, target) <= reached_distance.
  /// Not reached, and it cannot go on: the resolver failed, a forbidden contact stopped it, or
  /// the last control step touched material and moved no point more than stall_cells.
  bool stuck = false;
  SimulationStop stop = SimulationStop::kDuration;  ///< What ended the motion.
  int control_steps = 0;                            ///< Control steps run.
  int micro_steps = 0;                              ///< Micro-steps run.
  int resolver_iterations = 0;                      ///< Resolver iterations over all micro-steps.
  int resolver_failures = 0;                        ///< Failed resolves (> 1 only without stop_on_resolve_failure).
  /// The start and the configuration after every control step (record_trajectory only).
  std::vector<Eigen::VectorXd> trajectory;
};

/// Per-axis actuation noise: empty (noise-free) or one model per tangent axis.
using AxisNoise = std::vector<ActuationNoise>;

/// The simulator (see the file comment).
class ContactSimulator final {
 public:
  /// @param robot the robot and its environment; @param normals the environment's surface
  ///        normals, over the robot's SDF (build them with SurfaceNormalGrid(robot SDF) and
  ///        AddBox for box obstacles), or nullptr for the SDF pass only.
  /// @throws std::invalid_argument for a null robot, normals over another grid, or bad params.
  ContactSimulator(std::shared_ptr<const model::CostModel> robot, std::shared_ptr<const SurfaceNormalGrid> normals,
                   ContactSimulatorParams params);

  /// Simulates one command from `start` toward `target`. `rng` supplies the noise; it may be
  /// null when every axis is noise-free, and a noise-free run draws nothing.
  /// @throws std::invalid_argument for configurations of the wrong size or not finite, a start
  ///         that is not IsFree (naming the point and its depth), noise of the wrong size or
  ///         invalid, noise without a generator, or a bad duration.
  /// `duration` overrides params().duration (simulated seconds, > 0).
  SimulationResult Simulate(const model::ConfigurationRef& start, const model::ConfigurationRef& target,
                            const AxisNoise& noise, core::Rng* rng,
                            std::optional<double> duration = std::nullopt) const;

  /// True iff no material point of the robot at q is deeper in environment material than the
  /// collision tolerance or outside the grid: the configurations Simulate starts from and ends
  /// in. @throws std::invalid_argument for a configuration of the wrong size.
  bool IsFree(const model::ConfigurationRef& q) const;

  /// The robot.
  const model::CostModel& robot() const { return *robot_; }
  /// The surface normals.
  const SurfaceNormalGrid& normals() const { return *normals_; }
  /// Shared pointer to them (to build another simulator over the same environment).
  const std::shared_ptr<const SurfaceNormalGrid>& normals_ptr() const { return normals_; }
  /// The parameters, defaults resolved.
  const ContactSimulatorParams& params() const { return params_; }

 private:
  struct Workspace;
  struct Penetration {
    int body = 0;
    Eigen::Vector3d p_W, correction_W;
    int other = -1;  // the body it penetrates (self-collision), -1 for the environment
  };

  // Each point's (and cluster centre's) SDF value when last read, and the robot's travel then:
  // CannotPenetrate tells from them whether it must be read again (DisplacementBound bounds
  // every point's motion).
  struct PointBounds {
    std::vector<double> lower, stamp;                  // per point
    std::vector<double> cluster_lower, cluster_stamp;  // per PointCluster
    // The same for self-collision, per direction d (2·pair + 0: a in b, 1: b in a): the body,
    // its clusters and its points in the other body's field, stamped with the direction's own
    // travel (a bound on the motion of a's points in b's frame since the first test, summed
    // over the changes of X_ba seen; X_ba when last seen).
    std::vector<double> self_travel;
    std::vector<Eigen::Isometry3d> self_last;
    std::vector<char> self_seen;
    std::vector<double> self_body_lower, self_body_stamp;        // per direction
    std::vector<double> self_cluster_lower, self_cluster_stamp;  // self_cluster_offset_[d] + local cluster
    std::vector<double> self_lower, self_stamp;                  // self_point_offset_[d] + point
    double travel = 0.0;                                         // Σ DisplacementBound over every change of q so far
  };

  // Points of every body at `poses` that penetrate deeper than the tolerance; `previous` (may be
  // empty) gives the poses before the motion, for the normal lookup; `bounds` (may be null)
  // skips points that cannot penetrate. Returns false if a penetrating point has no normal.
  bool FindPenetrations(const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Isometry3d>& previous,
                        std::vector<Penetration>* out, PointBounds* bounds = nullptr) const;
  // Appends the points of body a deeper than the tolerance in body b's field; false if one has
  // no normal.
  bool FindSelfPenetrations(const std::vector<Eigen::Isometry3d>& poses, int a, int b, int direction,
                            std::vector<Penetration>* out, PointBounds* bounds) const;
  void BuildBodyFields();
  // Pushes q out of material (see the file comment); returns false if the resolve failed.
  // ws->poses and ws->penetrations (and `resolvable`) are the caller's test of q.
  bool Resolve(const std::vector<Eigen::Isometry3d>& previous, bool resolvable, Eigen::VectorXd* q, Workspace* ws,
               SimulationResult* result) const;
  // The §4.5 adjustment of a control step's tangent displacement `step` at q.
  Eigen::VectorXd ContactControllerAdjustment(const Eigen::VectorXd& q, const Eigen::VectorXd& step,
                                              Workspace* ws) const;
  // Least-squares Δq for point displacements of `points` (Jacobians at q, poses).
  Eigen::VectorXd SolvePointMotions(const Eigen::VectorXd& q, const std::vector<Eigen::Isometry3d>& poses,
                                    const std::vector<Penetration>& points, Workspace* ws) const;
  void CheckStart(const Eigen::VectorXd& start) const;

  std::shared_ptr<const model::CostModel> robot_;
  std::shared_ptr<const SurfaceNormalGrid> normals_;
  ContactSimulatorParams params_;
  double resolution_ = 0.0;
  // A body's material points in small spatial clusters (the broad phase of FindPenetrations).
  struct PointCluster {
    Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();  // body frame
    Eigen::Vector3d half_B = Eigen::Vector3d::Zero();    // half extents of its points' box
    double radius = 0.0;                                 // every point within it of centre_B
    int begin = 0, end = 0;                              // its points: cluster_points_[begin, end)
    int index = 0;                                       // into PointBounds::cluster_*
  };
  void BuildClusters(const deform::PointBody& body, std::vector<int> points, int b);
  // True if points within `radius` of a centre whose SDF was `value` when the robot had
  // travelled `travel` metres less cannot penetrate now.
  bool CannotPenetrate(double value, double radius, double travel) const;

  // Self-collision: the signed distance field of each paired body's points, in its frame (null
  // for bodies in no pair), and the bounding sphere of its points.
  struct BodyField {
    std::shared_ptr<const grid::SignedDistanceField> sdf;
    Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
    double radius = 0.0;
  };
  std::vector<BodyField> body_fields_;
  std::vector<int> self_cluster_offset_, self_point_offset_;  // per direction, into PointBounds::self_*
  int num_self_clusters_ = 0, num_self_points_ = 0;

  std::vector<int> point_offset_;                    // index of each body's first point in PointBounds
  std::vector<std::vector<PointCluster>> clusters_;  // per body
  std::vector<int> cluster_points_;                  // point indices, cluster by cluster
  int num_clusters_ = 0;
  int num_points_ = 0;
};

}  // namespace pliant::sim
