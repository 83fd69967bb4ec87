// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A robot as plain data: links with collision geometry, joints with origins, axes and limits,
/// in topological order (the Pinocchio model/data split: this is the immutable model; per-query
/// buffers live in KinematicData, forward_kinematics.h). Built and validated from data by
/// KinematicTreeBuilder; io::LoadRobot fills a builder from a URDF file.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pliant::model {

/// Joint kinds (the URDF ones pliant plans with).
enum class JointType {
  kRevolute,    ///< Rotation about `axis` by q radians, within [lower, upper].
  kContinuous,  ///< Unbounded rotation about `axis` (lower = −inf, upper = +inf).
  kPrismatic,   ///< Translation along `axis` by q metres, within [lower, upper].
  kFixed,       ///< No motion; no configuration coordinate.
};

/// "revolute", "continuous", "prismatic" or "fixed".
inline const char* ToString(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "unknown";
}

/// Position, velocity and effort limits of a joint (URDF `<limit>`).
struct JointLimits {
  double lower = 0.0;  ///< Radians or metres; −inf for continuous joints.
  double upper = 0.0;  ///< Radians or metres, >= lower; +inf for continuous joints.
  double velocity = std::numeric_limits<double>::infinity();  ///< >= 0 (rad/s or m/s); +inf: none.
  double effort = std::numeric_limits<double>::infinity();    ///< >= 0 (N·m or N); +inf: none.
};

/// A joint whose value follows another's: q_this = multiplier · q_source + offset (URDF `<mimic>`).
struct JointMimic {
  std::string joint;        ///< Name of the source joint (moving, not itself a mimic).
  double multiplier = 1.0;  ///< Finite.
  double offset = 0.0;      ///< Finite, radians or metres.
};

/// Collision geometry kinds. Meshes are kept as a file reference (loaded elsewhere).
enum class GeometryType {
  kBox,       ///< `size` = full extents, centred on the geometry origin.
  kCylinder,  ///< `radius`, `length` along the geometry's z, centred on its origin.
  kSphere,    ///< `radius`, centred on its origin.
  kMesh,      ///< `mesh_path` (absolute, resolved by the loader), scaled by `mesh_scale`.
};

/// "box", "cylinder", "sphere" or "mesh".
inline const char* ToString(GeometryType type) {
  switch (type) {
    case GeometryType::kBox:
      return "box";
    case GeometryType::kCylinder:
      return "cylinder";
    case GeometryType::kSphere:
      return "sphere";
    case GeometryType::kMesh:
      return "mesh";
  }
  return "unknown";
}

/// One collision element of a link, posed in the link frame.
struct CollisionGeometry {
  std::string name;                                        ///< URDF collision name (may be empty).
  GeometryType type = GeometryType::kBox;                  ///< Kind.
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< Geometry frame G in the link frame L.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< Box full extents, metres.
  double radius = 0.0;                                     ///< Cylinder or sphere radius, metres.
  double length = 0.0;                                     ///< Cylinder length, metres.
  std::string mesh_path;                                   ///< Mesh file, absolute path.
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();    ///< Per-axis mesh scale, > 0.
};

/// A rigid link of a built tree.
struct Link {
  std::string name;                           ///< Unique name.
  int parent_joint = -1;                      ///< Index into joints(); −1 for the root.
  std::vector<int> child_joints;              ///< Indices into joints(), in insertion order.
  std::vector<CollisionGeometry> collisions;  ///< Collision elements in the link frame.
};

/// A joint of a built tree. The child link frame C is the joint frame J moved by the joint:
/// X_PC = X_PJ · M(q), M = rotation about `axis` by q, translation along `axis` by q, or I.
struct Joint {
  std::string name;                                        ///< Unique name.
  JointType type = JointType::kFixed;                      ///< Kind.
  int parent_link = -1;                                    ///< Index into links().
  int child_link = -1;                                     ///< Index into links(), > parent_link.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< Joint frame in the parent link frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();         ///< Unit axis in J (and C); unused if fixed.
  JointLimits limits;                                      ///< Limits (see JointLimits).
  /// Index of this joint's coordinate in q; the source's index for a mimic joint; −1 if fixed.
  int q_index = -1;
  int mimic_source = -1;          ///< Index into joints() of the mimicked joint, or −1.
  double mimic_multiplier = 1.0;  ///< q_this = multiplier · q[q_index] + offset (1, 0 if no mimic).
  double mimic_offset = 0.0;      ///< See mimic_multiplier.

  /// True unless fixed.
  bool is_moving() const { return type != JointType::kFixed; }
};

/// A joint as the builder receives it: links named, not indexed.
struct JointDescription {
  std::string name;                                        ///< Unique, non-empty.
  JointType type = JointType::kFixed;                      ///< Kind.
  std::string parent_link;                                 ///< Name of the parent link.
  std::string child_link;                                  ///< Name of the child link.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< Rigid, finite.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();         ///< Unit within 1e-3 (normalised), moving joints.
  JointLimits limits;                                      ///< Checked for revolute and prismatic.
  std::optional<JointMimic> mimic;                         ///< Follows another joint.
};

/// An immutable, validated kinematic tree. Invariants: one root (links()[0]); links() and
/// joints() are in depth-first topological order (children in insertion order), so a joint's
/// parent link precedes its child link and link i > 0 has a parent joint; q indices are
/// assigned to moving non-mimic joints in that order. Safe to share between threads.
class KinematicTree final {
 public:
  /// Robot name (may be empty).
  const std::string& name() const { return name_; }
  /// Links in topological order; links()[0] is the root.
  const std::vector<Link>& links() const { return links_; }
  /// Joints in topological order.
  const std::vector<Joint>& joints() const { return joints_; }
  /// Link i. @pre 0 <= i < num_links().
  const Link& link(int i) const { return links_[static_cast<std::size_t>(i)]; }
  /// Joint i. @pre 0 <= i < num_joints().
  const Joint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  /// Number of links.
  int num_links() const { return static_cast<int>(links_.size()); }
  /// Number of joints (num_links() − 1).
  int num_joints() const { return static_cast<int>(joints_.size()); }
  /// Dimension n of q.
  int num_positions() const { return static_cast<int>(position_joints_.size()); }
  /// Joint index owning coordinate k of q, k in [0, num_positions()).
  int position_joint(int k) const { return position_joints_[static_cast<std::size_t>(k)]; }
  /// Lower position limits, one per coordinate (−inf for continuous joints).
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  /// Upper position limits, one per coordinate (+inf for continuous joints).
  const Eigen::VectorXd& upper_limits() const { return upper_; }

  /// Index of the link named `name`, or −1.
  int FindLink(const std::string& name) const { return Find(links_, name); }
  /// Index of the joint named `name`, or −1.
  int FindJoint(const std::string& name) const { return Find(joints_, name); }
  /// Index of the link named `name`. @throws std::invalid_argument naming it if absent.
  int LinkIndex(const std::string& name) const;

 private:
  friend class KinematicTreeBuilder;
  KinematicTree() = default;
  template <typename T>
  static int Find(const std::vector<T>& items, const std::string& name) {
    for (std::size_t i = 0; i < items.size(); ++i)
      if (items[i].name == name) return static_cast<int>(i);
    return -1;
  }

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> position_joints_;
  Eigen::VectorXd lower_, upper_;
};

/// Collects links and joints in any order and validates them into a KinematicTree.
///
/// Build() rejects, with a message naming the link or joint: empty or duplicate names; a
/// joint whose parent or child link is unknown, or equal; a link with two parent joints;
/// zero or several roots; cycles; non-finite or non-rigid origins; zero, non-finite or
/// non-unit axes (|‖a‖ − 1| > 1e-3; smaller deviations are normalised); non-finite or
/// reversed (lower > upper) limits of revolute and prismatic joints; negative or NaN
/// velocity/effort limits; bad mimics (unknown, fixed, mimic or self source; non-finite
/// factors); invalid collision geometry (non-positive or non-finite sizes, empty mesh path,
/// non-positive mesh scale, non-rigid origin).
class KinematicTreeBuilder final {
 public:
  /// @param robot_name name of the tree (for messages; may be empty).
  explicit KinematicTreeBuilder(std::string robot_name = {}) : name_(std::move(robot_name)) {}
  /// Adds a link with its collision geometry (in the link frame).
  void AddLink(std::string name, std::vector<CollisionGeometry> collisions = {});
  /// Adds a joint.
  void AddJoint(JointDescription joint);
  /// Validates and builds. @throws std::invalid_argument (see the class comment).
  KinematicTree Build() const;

 private:
  struct LinkInput {
    std::string name;
    std::vector<CollisionGeometry> collisions;
  };
  std::string name_;
  std::vector<LinkInput> links_;
  std::vector<JointDescription> joints_;
};

}  // namespace pliant::model

