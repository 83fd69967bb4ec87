// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The one cost-model seam: the deformation cost of a robot's configuration, whether the robot
/// is a rigid body (R^3, SE(2), SE(3)) or a kinematic tree (R^n). Every layer that speaks to "a
/// robot in an environment" (the OMPL seams, the planners, the simulator, the path metric)
/// takes a CostModel and never asks which kind it is.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis): the state cost is Σ over the robot's points of the
/// pair cost of Eq. 3.1 (§3.2.2); the configuration-space gradient is Eq. 3.2, Σ_i J_i(q)^T g_i
/// over the contact points, each point's workspace SDF gradient weighted by its cost (§3.2.4).
///
/// A robot is a set of bodies (one for a rigid body, one per link for an arm), each a
/// deform::DeformationCostModel over one shared environment, posed by the configuration q.
/// Configurations have num_positions() coordinates; tangent vectors (gradients, steps) have
/// num_velocities() (they differ for SE(3): 7 coordinates x, y, z, qx, qy, qz, qw; 6 tangent
/// components, a world-frame twist). The Pinocchio model/data split: a CostModel is immutable
/// and every const method is safe from many threads.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/path_cost.h>

namespace pliant::model {

/// A configuration (num_positions() coordinates) or a tangent vector (num_velocities()).
using ConfigurationRef = Eigen::Ref<const Eigen::VectorXd>;

/// A contact (deform::PointContact) of one body of a robot.
struct LinkContact {
  int link = 0;                  ///< Body index (0 for a rigid body; the link index for an arm).
  deform::PointContact contact;  ///< Point index into that body, p_W, cost, SDF gradient.
};

/// The deformation cost of a robot configuration (see the file comment). Public methods check
/// the sizes of their arguments once and call the protected Do* hooks (NVI).
class CostModel {
 public:
  virtual ~CostModel() = default;

  /// Number of configuration coordinates.
  int num_positions() const { return DoNumPositions(); }
  /// Number of tangent components (of gradients and of Integrate's step).
  int num_velocities() const { return DoNumVelocities(); }
  /// Number of bodies; body i is posed by BodyPoses(q)[i].
  int num_bodies() const { return DoNumBodies(); }
  /// Cost model of body i (in its own frame), or nullptr if the body has no points.
  /// @throws std::invalid_argument for i outside [0, num_bodies()).
  const deform::DeformationCostModel* body_model(int i) const {
    PLIANT_THROW_UNLESS(i >= 0 && i < num_bodies(), "CostModel::body_model: index " << i << " outside [0, "
                                                                                    << num_bodies() << ")");
    return DoBodyModel(i);
  }
  /// The cost model of the first body with points (every body shares its environment).
  const deform::DeformationCostModel& environment_model() const;
  /// The environment grid.
  const grid::VoxelGrid<deform::DeformationVoxel>& environment() const { return environment_model().environment(); }
  /// The environment grid's resolution, metres: the default step of motion checks.
  double resolution() const { return environment().geometry().resolution(); }

  /// World poses of the bodies at q (the configuration → pose map).
  std::vector<Eigen::Isometry3d> BodyPoses(const ConfigurationRef& q) const {
    CheckConfiguration(q, "BodyPoses");
    std::vector<Eigen::Isometry3d> poses;
    DoBodyPoses(q, &poses);
    return poses;
  }

  /// Cost, feasibility and counts at q: Σ over the bodies of DeformationCostModel::EvaluateState,
  /// stopping at the first infeasible body (counts are then lower bounds, as for one body). A
  /// non-finite q is infeasible.
  deform::StateCost EvaluateState(const ConfigurationRef& q) const {
    CheckConfiguration(q, "EvaluateState");
    return DoEvaluateState(q);
  }
  /// EvaluateState(q).feasible.
  bool IsFeasible(const ConfigurationRef& q) const { return EvaluateState(q).feasible; }
  /// c(q), or +inf if q is infeasible.
  double StateCostOrInfinity(const ConfigurationRef& q) const {
    const deform::StateCost c = EvaluateState(q);
    return c.feasible ? c.cost : std::numeric_limits<double>::infinity();
  }

  /// Contacts of every body at q (DeformationCostModel::ComputeContacts), body by body.
  std::vector<LinkContact> ComputeContacts(const ConfigurationRef& q) const;

  /// ∂E/∂v at q, E the penetration-energy surrogate of Eq. 3.2 (contacts and their weights
  /// frozen at q), as a tangent vector of num_velocities() components. Descend along
  /// −gradient (with Integrate) to push the robot out of material. Zero without contacts.
  Eigen::VectorXd ComputeCostGradient(const ConfigurationRef& q) const {
    CheckConfiguration(q, "ComputeCostGradient");
    return DoComputeCostGradient(q);
  }

  /// Smallest signed distance from any body's material points to environment material at q,
  /// metres (negative: penetration; +inf without material points). Approximate (the SDF,
  /// trilinear, at the points).
  double Clearance(const ConfigurationRef& q) const {
    CheckConfiguration(q, "Clearance");
    return DoClearance(q);
  }

  /// q ⊕ v: the configuration reached from q along tangent v (rigid bodies: translate by the
  /// linear part, rotate by exp of the angular part in the world frame about the body origin;
  /// arms: q + v).
  Eigen::VectorXd Integrate(const ConfigurationRef& q, const ConfigurationRef& v) const {
    CheckConfiguration(q, "Integrate");
    PLIANT_THROW_UNLESS(v.size() == num_velocities(),
                        "CostModel::Integrate: step has " << v.size() << " components, expected " << num_velocities());
    return DoIntegrate(q, v);
  }

  /// qb ⊖ qa: the tangent v with Integrate(qa, v) = qb along the shortest geodesic (rigid
  /// bodies: the translation difference and the world-frame rotation vector of R_b·R_aᵀ, angle
  /// in [0, π]; arms: qb − qa, the shorter arc for continuous joints). The compliant
  /// controller's error and the simulator's interpolation use it.
  Eigen::VectorXd Difference(const ConfigurationRef& qa, const ConfigurationRef& qb) const {
    CheckConfiguration(qa, "Difference");
    CheckConfiguration(qb, "Difference");
    return DoDifference(qa, qb);
  }

  /// Configuration distance of the simulator and the belief-space planner (thesis App. B;
  /// research notes §4.2): R^3 |Δt|; SE(2) |Δxy| + |Δθ|; SE(3) |Δt| + the rotation angle; arms
  /// the Euclidean norm of Difference (joint distance). Symmetric, zero iff the configurations
  /// coincide (up to the SE(3) quaternion's sign).
  double Distance(const ConfigurationRef& qa, const ConfigurationRef& qb) const {
    CheckConfiguration(qa, "Distance");
    CheckConfiguration(qb, "Distance");
    return DoDistance(qa, qb);
  }

  /// The 3 × num_velocities() translational Jacobian ∂p_W/∂v of a point fixed in body `body`
  /// that lies at p_W when the bodies are at `poses` = BodyPoses(q): a tangent step v moves the
  /// point by J·v to first order (rigid bodies: [I | −[p_W − o]×] for a world-frame twist about
  /// the body origin o, SE(2) its x, y, ωz columns; arms model::PointJacobian). The contact
  /// resolver of the simulator stacks these (App. B, §B.4).
  /// @throws std::invalid_argument for a bad body index or poses of the wrong count.
  Eigen::Matrix3Xd PointJacobian(const ConfigurationRef& q, const std::vector<Eigen::Isometry3d>& poses, int body,
                                 const Eigen::Vector3d& p_W) const {
    CheckConfiguration(q, "PointJacobian");
    PLIANT_THROW_UNLESS(body >= 0 && body < num_bodies(),
                        "CostModel::PointJacobian: body " << body << " outside [0, " << num_bodies() << ")");
    PLIANT_THROW_UNLESS(static_cast<int>(poses.size()) == num_bodies(), "CostModel::PointJacobian: "
                                                                            << poses.size() << " poses for "
                                                                            << num_bodies() << " bodies");
    return DoPointJacobian(q, poses, body, p_W);
  }

  /// Upper bound (metres) on how far any body point moves along the geodesic interpolation
  /// from qa to qb (linear translation, shortest-arc rotation, linear joints, shortest arc of
  /// continuous joints: what OMPL's state spaces interpolate). Motion checks split a motion
  /// into ceil(bound / resolution) steps.
  double DisplacementBound(const ConfigurationRef& qa, const ConfigurationRef& qb) const {
    CheckConfiguration(qa, "DisplacementBound");
    CheckConfiguration(qb, "DisplacementBound");
    return DoDisplacementBound(qa, qb);
  }

  /// The two path-cost variants (deform/path_cost.h) over a sequence of configurations, all
  /// bodies together: kPerState sums EvaluateState; kSweptOnce charges each environment cell
  /// once over the sequence, whichever body touched it. charge_first_state = false: the first
  /// configuration's cells are removed without being charged (it was paid by the motion that
  /// reached it).
  deform::PathCost EvaluatePathCost(const std::vector<Eigen::VectorXd>& path, deform::PathCostVariant variant,
                                    bool charge_first_state = true) const {
    for (const Eigen::VectorXd& q : path) CheckConfiguration(q, "EvaluatePathCost");
    return DoEvaluatePathCost(path, variant, charge_first_state);
  }

 protected:
  CostModel() = default;
  CostModel(const CostModel&) = default;
  CostModel& operator=(const CostModel&) = default;

  virtual int DoNumPositions() const = 0;
  virtual int DoNumVelocities() const = 0;
  virtual int DoNumBodies() const = 0;
  virtual const deform::DeformationCostModel* DoBodyModel(int i) const = 0;
  virtual void DoBodyPoses(const ConfigurationRef& q, std::vector<Eigen::Isometry3d>* poses) const = 0;
  virtual Eigen::VectorXd DoComputeCostGradient(const ConfigurationRef& q) const = 0;
  virtual Eigen::VectorXd DoIntegrate(const ConfigurationRef& q, const ConfigurationRef& v) const = 0;
  virtual double DoDisplacementBound(const ConfigurationRef& qa, const ConfigurationRef& qb) const = 0;
  virtual Eigen::VectorXd DoDifference(const ConfigurationRef& qa, const ConfigurationRef& qb) const = 0;
  virtual double DoDistance(const ConfigurationRef& qa, const ConfigurationRef& qb) const = 0;
  virtual Eigen::Matrix3Xd DoPointJacobian(const ConfigurationRef& q, const std::vector<Eigen::Isometry3d>& poses,
                                           int body, const Eigen::Vector3d& p_W) const = 0;
  /// Default: every body with points at its pose, summed, stopping at the first infeasible one.
  virtual deform::StateCost DoEvaluateState(const ConfigurationRef& q) const;
  /// Default: the smallest DeformationCostModel::Clearance over the bodies.
  virtual double DoClearance(const ConfigurationRef& q) const;
  /// Default: deform::EvaluatePathCost over every body's poses.
  virtual deform::PathCost DoEvaluatePathCost(const std::vector<Eigen::VectorXd>& path,
                                              deform::PathCostVariant variant, bool charge_first_state) const;

  /// Σ over the bodies with points of evaluate(i, poses[i]) (a deform::StateCost), stopping at
  /// the first infeasible one: cost 0 and the counts so far (lower bounds) then.
  template <typename Evaluate>
  deform::StateCost SumBodyCosts(const std::vector<Eigen::Isometry3d>& poses, Evaluate&& evaluate) const {
    deform::StateCost total;
    for (int i = 0, n = static_cast<int>(poses.size()); i < n; ++i) {
      if (DoBodyModel(i) == nullptr) continue;
      const deform::StateCost c = evaluate(i, poses[static_cast<std::size_t>(i)]);
      total.num_infeasible_points += c.num_infeasible_points;
      total.num_out_of_bounds_points += c.num_out_of_bounds_points;
      if (!c.feasible) {
        total.feasible = false;
        total.cost = 0.0;
        return total;
      }
      total.cost += c.cost;
    }
    return total;
  }

  /// Contacts of every body at `poses` (one per body), body by body.
  std::vector<LinkContact> ContactsAt(const std::vector<Eigen::Isometry3d>& poses) const;

  /// @throws std::invalid_argument unless q has num_positions() coordinates.
  void CheckConfiguration(const ConfigurationRef& q, const char* who) const {
    PLIANT_THROW_UNLESS(q.size() == num_positions(), "CostModel::" << who << ": configuration has " << q.size()
                                                                   << " coordinates, expected " << num_positions());
  }
};

}  // namespace pliant::model
