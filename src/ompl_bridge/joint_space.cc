// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of joint_space.h.
#include <pliant/ompl_bridge/joint_space.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/weighted_real_vector_state_space.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Angle wrapped into [−π, π) (OMPL's SO2 enforceBounds interval).
double WrapAngle(double a) {
  double w = std::remainder(a, 2.0 * kPi);  // [−π, π]
  if (w >= kPi) w -= 2.0 * kPi;
  return w;
}

bool IsContinuous(const model::KinematicTree& tree, int k) {
  return tree.joint(tree.position_joint(k)).type == model::JointType::kContinuous;
}

// The joint space; `weights` empty: OMPL's Euclidean distance, else one weight per coordinate.
ob::StateSpacePtr BuildJointStateSpace(const model::KinematicTree& tree, const std::vector<double>& weights) {
  const JointStateMap map(tree);  // validates and fixes the layout
  const int n = tree.num_positions();
  const bool weighted = !weights.empty();
  PLIANT_THROW_UNLESS(!weighted || static_cast<int>(weights.size()) == n,
                      "MakeJointStateSpace: " << weights.size() << " weights for the " << n << " coordinates of '"
                                              << tree.name() << "'");
  for (std::size_t k = 0; k < weights.size(); ++k)
    PLIANT_THROW_UNLESS(std::isfinite(weights[k]) && weights[k] > 0.0,
                        "MakeJointStateSpace: weight " << k << " ('"
                                                       << tree.joint(tree.position_joint(static_cast<int>(k))).name
                                                       << "') must be finite and > 0, got " << weights[k]);
  int num_real = 0;
  std::vector<double> real_weights;
  for (int k = 0; k < n; ++k) {
    if (map.is_continuous(k)) continue;
    ++num_real;
    if (weighted) real_weights.push_back(weights[static_cast<std::size_t>(k)]);
  }
  std::shared_ptr<ob::RealVectorStateSpace> real;
  if (num_real > 0) {
    real = weighted ? std::make_shared<WeightedRealVectorStateSpace>(std::move(real_weights))
                    : std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(num_real));
    ob::RealVectorBounds bounds(static_cast<unsigned>(num_real));
    for (int k = 0, r = 0; k < n; ++k) {
      if (map.is_continuous(k)) continue;
      double lo = tree.lower_limits()[k], hi = tree.upper_limits()[k];
      if (lo == hi) lo -= 0.5e-9, hi += 0.5e-9;  // OMPL needs low < high
      bounds.setLow(static_cast<unsigned>(r), lo);
      bounds.setHigh(static_cast<unsigned>(r), hi);
      real->setDimensionName(static_cast<unsigned>(r), tree.joint(tree.position_joint(k)).name);
      ++r;
    }
    real->setBounds(bounds);
  }
  if (num_real == n) return real;
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  if (real) compound->addSubspace(real, 1.0);
  for (int k = 0; k < n; ++k) {
    if (!map.is_continuous(k)) continue;
    auto so2 = std::make_shared<ob::SO2StateSpace>();
    so2->setName(tree.joint(tree.position_joint(k)).name);
    compound->addSubspace(so2, weighted ? weights[static_cast<std::size_t>(k)] : 1.0);
  }
  compound->lock();
  return compound;
}

}  // namespace

ob::StateSpacePtr MakeJointStateSpace(const model::KinematicTree& tree) { return BuildJointStateSpace(tree, {}); }

ob::StateSpacePtr MakeJointStateSpace(const model::KinematicTree& tree, const std::vector<double>& weights) {
  PLIANT_THROW_UNLESS(!weights.empty(), "MakeJointStateSpace: no weights for the "
                                            << tree.num_positions() << " coordinates of '" << tree.name() << "'");
  return BuildJointStateSpace(tree, weights);
}

std::vector<double> ReachJointWeights(const std::vector<double>& lever_arms) {
  PLIANT_THROW_UNLESS(!lever_arms.empty(), "ReachJointWeights: lever_arms is empty");
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < lever_arms.size(); ++k) {
    PLIANT_THROW_UNLESS(std::isfinite(lever_arms[k]) && lever_arms[k] >= 0.0,
                        "ReachJointWeights: lever_arms[" << k << "] must be finite and >= 0, got " << lever_arms[k]);
    if (lever_arms[k] > 0.0) smallest = std::min(smallest, lever_arms[k]);
  }
  if (!std::isfinite(smallest)) smallest = 1.0;
  std::vector<double> weights = lever_arms;
  for (double& w : weights)
    if (w == 0.0) w = smallest;
  return weights;
}

JointStateMap::JointStateMap(const model::KinematicTree& tree) {
  const int n = tree.num_positions();
  PLIANT_THROW_UNLESS(n > 0, "JointStateMap: tree '" << tree.name() << "' has no moving joints");
  slots_.resize(static_cast<std::size_t>(n));
  int num_so2 = 0;
  for (int k = 0; k < n; ++k) num_so2 += IsContinuous(tree, k) ? 1 : 0;
  num_real_ = n - num_so2;
  compound_ = num_so2 > 0;
  for (int k = 0, r = 0, c = num_real_ > 0 ? 1 : 0; k < n; ++k) {
    if (IsContinuous(tree, k))
      slots_[static_cast<std::size_t>(k)].so2 = c++;
    else
      slots_[static_cast<std::size_t>(k)].real = r++;
  }
}

void JointStateMap::ToConfiguration(const ob::State* state, Eigen::VectorXd* q) const {
  q->resize(num_positions());
  if (!compound_) {
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int k = 0; k < num_positions(); ++k) (*q)[k] = v[k];
    return;
  }
  const auto* s = state->as<ob::CompoundStateSpace::StateType>();
  const double* v = num_real_ > 0 ? s->as<ob::RealVectorStateSpace::StateType>(0)->values : nullptr;
  for (int k = 0; k < num_positions(); ++k) {
    const Slot& slot = slots_[static_cast<std::size_t>(k)];
    (*q)[k] =
        slot.real >= 0 ? v[slot.real] : s->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(slot.so2))->value;
  }
}

void JointStateMap::FromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, ob::State* state) const {
  PLIANT_THROW_UNLESS(q.size() == num_positions(), "JointStateMap::FromConfiguration: q has "
                                                       << q.size() << " entries, the space has " << num_positions());
  if (!compound_) {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int k = 0; k < num_positions(); ++k) v[k] = q[k];
    return;
  }
  auto* s = state->as<ob::CompoundStateSpace::StateType>();
  double* v = num_real_ > 0 ? s->as<ob::RealVectorStateSpace::StateType>(0)->values : nullptr;
  for (int k = 0; k < num_positions(); ++k) {
    const Slot& slot = slots_[static_cast<std::size_t>(k)];
    if (slot.real >= 0)
      v[slot.real] = q[k];
    else
      s->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(slot.so2))->value = WrapAngle(q[k]);
  }
}

void JointStateMap::CheckCompatible(const ob::StateSpace& space) const {
  const int num_so2 = num_positions() - num_real_;
  auto is_real = [&](const ob::StateSpace* s) {
    const auto* r = dynamic_cast<const ob::RealVectorStateSpace*>(s);
    return r != nullptr && static_cast<int>(r->getDimension()) == num_real_;
  };
  bool ok;
  if (!compound_) {
    ok = is_real(&space);
  } else {
    const auto* c = dynamic_cast<const ob::CompoundStateSpace*>(&space);
    const int offset = num_real_ > 0 ? 1 : 0;
    ok = c != nullptr && static_cast<int>(c->getSubspaceCount()) == offset + num_so2 &&
         (offset == 0 || is_real(c->getSubspace(0).get()));
    for (int i = offset; ok && i < offset + num_so2; ++i)
      ok = dynamic_cast<const ob::SO2StateSpace*>(c->getSubspace(static_cast<unsigned>(i)).get()) != nullptr;
  }
  PLIANT_THROW_UNLESS(ok, "JointStateMap: state space '" << space.getName() << "' (dimension " << space.getDimension()
                                                         << ") is not the joint space of " << num_real_
                                                         << " bounded and " << num_so2 << " continuous coordinates");
}

}  // namespace pliant::ompl_bridge
