// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// KinematicTreeBuilder's validation and KinematicTree's non-template members (kinematic_tree.h).

#include <pliant/model/kinematic_tree.h>

#include <cmath>
#include <sstream>
#include <unordered_map>

#include <pliant/core/error.h>

namespace pliant::model {
namespace internal {

/// Throws unless X is finite with an orthonormal, right-handed rotation (tolerance 1e-6).
void CheckRigidTransform(const Eigen::Isometry3d& X, const std::string& who) {
  PLIANT_THROW_UNLESS(X.matrix().allFinite(), who << " has non-finite entries:\n" << X.matrix());
  const Eigen::Matrix3d R = X.linear();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  PLIANT_THROW_UNLESS(
      orthogonality <= 1e-6 && R.determinant() > 0.0 && X.matrix().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 0.0),
      who << " is not a rigid transform (|R^T R - I| = " << orthogonality << ", det R = " << R.determinant() << ")");
}

/// Throws unless `g` is a valid collision geometry; `who` names its link.
void CheckCollisionGeometry(const CollisionGeometry& g, const std::string& who_link) {
  const std::string who =
      who_link + ": " + ToString(g.type) + " collision" + (g.name.empty() ? "" : " '" + g.name + "'");
  CheckRigidTransform(g.X_LG, who + " origin");
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  switch (g.type) {
    case GeometryType::kBox:
      PLIANT_THROW_UNLESS(g.size.allFinite() && (g.size.array() > 0.0).all(),
                          who << ": size must be finite and > 0, got (" << g.size.transpose() << ")");
      break;
    case GeometryType::kCylinder:
      PLIANT_THROW_UNLESS(positive(g.radius), who << ": radius must be finite and > 0, got " << g.radius);
      PLIANT_THROW_UNLESS(positive(g.length), who << ": length must be finite and > 0, got " << g.length);
      break;
    case GeometryType::kSphere:
      PLIANT_THROW_UNLESS(positive(g.radius), who << ": radius must be finite and > 0, got " << g.radius);
      break;
    case GeometryType::kMesh:
      PLIANT_THROW_UNLESS(!g.mesh_path.empty(), who << ": mesh path is empty");
      PLIANT_THROW_UNLESS(g.mesh_scale.allFinite() && (g.mesh_scale.array() > 0.0).all(),
                          who << ": mesh scale must be finite and > 0, got (" << g.mesh_scale.transpose() << ")");
      break;
  }
}

/// Throws unless the joint's own numbers are valid; returns the normalised axis.
Eigen::Vector3d CheckJointNumbers(const JointDescription& j) {
  const std::string who = "KinematicTree: joint '" + j.name + "'";
  CheckRigidTransform(j.X_PJ, who + ": origin");
  PLIANT_THROW_UNLESS(j.axis.allFinite(), who << ": axis has non-finite entries (" << j.axis.transpose() << ")");
  if (j.type == JointType::kFixed) return j.axis;
  const double norm = j.axis.norm();
  PLIANT_THROW_UNLESS(std::abs(norm - 1.0) <= 1e-3,
                      who << ": axis must be a unit vector, got (" << j.axis.transpose() << ") of norm " << norm);
  const JointLimits& l = j.limits;
  if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
    PLIANT_THROW_UNLESS(std::isfinite(l.lower) && std::isfinite(l.upper),
                        who << ": position limits must be finite, got [" << l.lower << ", " << l.upper << "]");
    PLIANT_THROW_UNLESS(l.lower <= l.upper,
                        who << ": lower limit " << l.lower << " is greater than upper limit " << l.upper);
  }
  PLIANT_THROW_UNLESS(!std::isnan(l.velocity) && l.velocity >= 0.0,
                      who << ": velocity limit must be >= 0, got " << l.velocity);
  PLIANT_THROW_UNLESS(!std::isnan(l.effort) && l.effort >= 0.0, who << ": effort limit must be >= 0, got " << l.effort);
  if (j.mimic) {
    PLIANT_THROW_UNLESS(
        std::isfinite(j.mimic->multiplier) && std::isfinite(j.mimic->offset),
        who << ": mimic multiplier and offset must be finite, got " << j.mimic->multiplier << ", " << j.mimic->offset);
  }
  return j.axis / norm;
}

}  // namespace internal

int KinematicTree::LinkIndex(const std::string& name) const {
  const int i = FindLink(name);
  PLIANT_THROW_UNLESS(i >= 0, "KinematicTree '" << name_ << "': no link named '" << name << "'");
  return i;
}

void KinematicTreeBuilder::AddLink(std::string name, std::vector<CollisionGeometry> collisions) {
  links_.push_back(LinkInput{std::move(name), std::move(collisions)});
}

void KinematicTreeBuilder::AddJoint(JointDescription joint) { joints_.push_back(std::move(joint)); }

KinematicTree KinematicTreeBuilder::Build() const {
  const int num_links = static_cast<int>(links_.size());
  const int num_joints = static_cast<int>(joints_.size());
  PLIANT_THROW_UNLESS(num_links > 0, "KinematicTree '" << name_ << "': no links");

  // Names.
  std::unordered_map<std::string, int> link_by_name, joint_by_name;
  for (int i = 0; i < num_links; ++i) {
    const std::string& n = links_[i].name;
    PLIANT_THROW_UNLESS(!n.empty(), "KinematicTree: link " << i << " has an empty name");
    PLIANT_THROW_UNLESS(link_by_name.emplace(n, i).second, "KinematicTree: duplicate link name '" << n << "'");
  }
  std::vector<int> parent_joint(num_links, -1);
  std::vector<std::vector<int>> children(num_links);
  std::vector<int> parent_of(num_joints), child_of(num_joints);
  for (int j = 0; j < num_joints; ++j) {
    const JointDescription& d = joints_[j];
    PLIANT_THROW_UNLESS(!d.name.empty(), "KinematicTree: joint " << j << " has an empty name");
    PLIANT_THROW_UNLESS(joint_by_name.emplace(d.name, j).second,
                        "KinematicTree: duplicate joint name '" << d.name << "'");
    const auto p = link_by_name.find(d.parent_link), c = link_by_name.find(d.child_link);
    PLIANT_THROW_UNLESS(p != link_by_name.end(),
                        "KinematicTree: joint '" << d.name << "': unknown parent link '" << d.parent_link << "'");
    PLIANT_THROW_UNLESS(c != link_by_name.end(),
                        "KinematicTree: joint '" << d.name << "': unknown child link '" << d.child_link << "'");
    PLIANT_THROW_UNLESS(p->second != c->second,
                        "KinematicTree: joint '" << d.name << "' connects link '" << d.parent_link << "' to itself");
    const int previous = parent_joint[c->second];
    PLIANT_THROW_UNLESS(previous < 0, "KinematicTree: link '" << d.child_link << "' is the child of two joints, '"
                                                              << joints_[previous].name << "' and '" << d.name << "'");
    parent_joint[c->second] = j;
    children[p->second].push_back(j);
    parent_of[j] = p->second;
    child_of[j] = c->second;
  }

  // One root; everything reachable from it (otherwise the joints form a cycle).
  std::vector<int> roots;
  for (int i = 0; i < num_links; ++i)
    if (parent_joint[i] < 0) roots.push_back(i);
  PLIANT_THROW_UNLESS(!roots.empty(), "KinematicTree '" << name_ << "': no root link (every link is the child of a "
                                                        << "joint, so the joints form a cycle)");
  if (roots.size() > 1) {
    std::ostringstream names;
    for (std::size_t r = 0; r < roots.size(); ++r) names << (r ? ", '" : "'") << links_[roots[r]].name << "'";
    PLIANT_THROW_UNLESS(false, "KinematicTree '" << name_ << "': " << roots.size() << " root links (" << names.str()
                                                 << "); a tree has exactly one");
  }
  std::vector<int> order;  // old link index in depth-first preorder
  std::vector<int> new_index(num_links, -1);
  for (std::vector<int> stack{roots[0]}; !stack.empty();) {
    const int l = stack.back();
    stack.pop_back();
    new_index[l] = static_cast<int>(order.size());
    order.push_back(l);
    const std::vector<int>& ch = children[l];
    for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(child_of[*it]);
  }
  if (static_cast<int>(order.size()) != num_links) {
    std::ostringstream names;
    for (int i = 0, k = 0; i < num_links && k < 5; ++i)
      if (new_index[i] < 0) names << (k++ ? ", '" : "'") << links_[i].name << "'";
    PLIANT_THROW_UNLESS(false, "KinematicTree '" << name_ << "': links " << names.str()
                                                 << " are not reachable from root '" << links_[roots[0]].name
                                                 << "' (their joints form a cycle)");
  }

  // Assemble in topological order: joint k is the parent joint of link k + 1.
  KinematicTree tree;
  tree.name_ = name_;
  tree.links_.resize(num_links);
  tree.joints_.resize(num_joints);
  std::vector<int> new_joint(num_joints, -1);
  for (int j = 0; j < num_joints; ++j) new_joint[j] = new_index[child_of[static_cast<std::size_t>(j)]] - 1;
  for (int k = 0; k < num_links; ++k) {
    const LinkInput& in = links_[order[static_cast<std::size_t>(k)]];
    Link& link = tree.links_[k];
    link.name = in.name;
    link.collisions = in.collisions;
    for (const CollisionGeometry& g : link.collisions)
      internal::CheckCollisionGeometry(g, "KinematicTree: link '" + in.name + "'");
    link.parent_joint = k - 1;
    for (int j : children[order[static_cast<std::size_t>(k)]]) link.child_joints.push_back(new_joint[j]);
  }
  for (int j = 0; j < num_joints; ++j) {
    const JointDescription& d = joints_[j];
    Joint& joint = tree.joints_[new_joint[static_cast<std::size_t>(j)]];
    joint.name = d.name;
    joint.type = d.type;
    joint.parent_link = new_index[parent_of[static_cast<std::size_t>(j)]];
    joint.child_link = new_index[child_of[static_cast<std::size_t>(j)]];
    joint.X_PJ = d.X_PJ;
    joint.axis = internal::CheckJointNumbers(d);
    joint.limits = d.limits;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (d.type == JointType::kContinuous) joint.limits.lower = -kInf, joint.limits.upper = kInf;
    if (d.type == JointType::kFixed) joint.limits = JointLimits{};
  }
  // Coordinates, then mimics (which share their source's coordinate).
  for (int k = 0; k < num_joints; ++k) {
    Joint& joint = tree.joints_[k];
    const JointDescription& d = joints_[joint_by_name.at(joint.name)];
    if (!joint.is_moving() || d.mimic) continue;
    joint.q_index = static_cast<int>(tree.position_joints_.size());
    tree.position_joints_.push_back(k);
  }
  for (int k = 0; k < num_joints; ++k) {
    Joint& joint = tree.joints_[k];
    const JointDescription& d = joints_[joint_by_name.at(joint.name)];
    if (!d.mimic) continue;
    const std::string who = "KinematicTree: joint '" + joint.name + "': mimic source '" + d.mimic->joint + "'";
    PLIANT_THROW_UNLESS(joint.is_moving(), "KinematicTree: joint '" << joint.name << "' is fixed and cannot mimic");
    const auto s = joint_by_name.find(d.mimic->joint);
    PLIANT_THROW_UNLESS(s != joint_by_name.end(), who << " is not a joint of the tree");
    const Joint& source = tree.joints_[new_joint[static_cast<std::size_t>(s->second)]];
    PLIANT_THROW_UNLESS(source.name != joint.name, who << " is the joint itself");
    PLIANT_THROW_UNLESS(source.q_index >= 0 && !joints_[s->second].mimic,
                        who << " must be a moving joint that is not itself a mimic");
    joint.mimic_source = new_joint[s->second];
    joint.q_index = source.q_index;
    joint.mimic_multiplier = d.mimic->multiplier;
    joint.mimic_offset = d.mimic->offset;
  }
  const int n = tree.num_positions();
  tree.lower_.resize(n);
  tree.upper_.resize(n);
  for (int k = 0; k < n; ++k) {
    tree.lower_[k] = tree.joint(tree.position_joints_[k]).limits.lower;
    tree.upper_[k] = tree.joint(tree.position_joints_[k]).limits.upper;
  }
  return tree;
}

}  // namespace pliant::model
