// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/learning/insertion_demonstrator.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <pliant/core/error.h>
#include <pliant/deform/object_sensitivities.h>

namespace pliant::learning {

namespace {

constexpr double kInsertionPi = 3.14159265358979323846;

// A rotation taking body +z to `axis` (unit), by the shortest arc.
Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

// Two unit vectors completing `a` to an orthonormal frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Perpendiculars(const Eigen::Vector3d& a) {
  const Eigen::Vector3d helper = std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = a.cross(helper).normalized();
  return {u, a.cross(u)};
}

}  // namespace

void InsertionDemonstratorParams::Validate() const {
  PLIANT_THROW_UNLESS(
      approach.allFinite() && approach.norm() > 0.0,
      "InsertionDemonstratorParams: approach must be finite and non-zero, got " << approach.transpose());
  PLIANT_THROW_UNLESS(std::isfinite(max_tilt) && max_tilt >= 0.0 && max_tilt < 0.5 * kInsertionPi,
                      "InsertionDemonstratorParams: max_tilt must be in [0, pi/2), got " << max_tilt);
  PLIANT_THROW_UNLESS(num_directions >= 1,
                      "InsertionDemonstratorParams: num_directions must be >= 1, got " << num_directions);
  PLIANT_THROW_UNLESS(num_offsets >= 1, "InsertionDemonstratorParams: num_offsets must be >= 1, got " << num_offsets);
  PLIANT_THROW_UNLESS(std::isfinite(entry_clearance) && entry_clearance > 0.0,
                      "InsertionDemonstratorParams: entry_clearance must be finite and > 0, got " << entry_clearance);
  PLIANT_THROW_UNLESS(std::isfinite(step) && step > 0.0,
                      "InsertionDemonstratorParams: step must be finite and > 0, got " << step);
  PLIANT_THROW_UNLESS(std::isfinite(p) && p >= 0.0 && p <= 1.0,
                      "InsertionDemonstratorParams: p must be in [0, 1], got " << p);
  PLIANT_THROW_UNLESS(std::isfinite(features.metric.rotation_weight) && features.metric.rotation_weight >= 0.0,
                      "InsertionDemonstratorParams: features.metric.rotation_weight must be finite and >= 0, got "
                          << features.metric.rotation_weight);
}

InsertionDemonstrator::InsertionDemonstrator(std::shared_ptr<const deform::DeformationCostModel> model,
                                             ProbeTaskParams task, const Eigen::Isometry3d& X_start,
                                             InsertionDemonstratorParams params, SampleAcceptance accept)
    : model_(std::move(model)),
      task_(std::move(task)),
      X_start_(X_start),
      params_(std::move(params)),
      accept_(std::move(accept)) {
  PLIANT_THROW_UNLESS(model_ != nullptr, "InsertionDemonstrator: the model must not be null");
  params_.Validate();
  PLIANT_THROW_UNLESS(X_start_.matrix().allFinite(), "InsertionDemonstrator: the start pose must be finite");
  PLIANT_THROW_UNLESS(static_cast<bool>(accept_), "InsertionDemonstrator: the acceptance predicate is empty");
  params_.approach.normalize();
  truth_ = deform::ObjectSensitivities(model_->environment());
  const auto& env = model_->environment();
  const double half = 0.5 * env.geometry().resolution();
  for (std::int64_t i = 0; i < env.num_cells(); ++i) {
    if (!env.data()[i].is_material()) continue;
    const Eigen::Vector3d c = env.geometry().CellCenter(env.geometry().IndexOf(i));
    material_box_.extend(c - Eigen::Vector3d::Constant(half));
    material_box_.extend(c + Eigen::Vector3d::Constant(half));
  }
  PLIANT_THROW_UNLESS(!material_box_.isEmpty(), "InsertionDemonstrator: the environment has no material");
  // The truth's weights over the feature columns (length, then the objects), once.
  const std::vector<std::uint32_t> ids = MaterialObjectIds(env);
  weights_.resize(1 + static_cast<Eigen::Index>(ids.size()));
  weights_(0) = 1.0 - params_.p;
  for (std::size_t k = 0; k < ids.size(); ++k)
    weights_(1 + static_cast<Eigen::Index>(k)) = params_.p * truth_.at(ids[k]);
}

std::vector<InsertionCandidate> InsertionDemonstrator::Candidates(const Eigen::Vector3d& target) const {
  PLIANT_THROW_UNLESS(target.allFinite(),
                      "InsertionDemonstrator: the target must be finite, got " << target.transpose());
  const double half_length = 0.5 * task_.params().probe_length;
  const auto [u, v] = Perpendiculars(params_.approach);
  const Eigen::AlignedBox3d clear(material_box_.min() - Eigen::Vector3d::Constant(params_.entry_clearance),
                                  material_box_.max() + Eigen::Vector3d::Constant(params_.entry_clearance));

  std::vector<InsertionCandidate> out;
  const double golden = kInsertionPi * (3.0 - std::sqrt(5.0));
  for (int d = 0; d < params_.num_directions; ++d) {
    // Fibonacci spiral over the cap: equal-area rings in cos(tilt).
    const double c = params_.num_directions == 1
                         ? 1.0
                         : 1.0 - (1.0 - std::cos(params_.max_tilt)) * d / (params_.num_directions - 1.0);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const Eigen::Vector3d axis =
        (c * params_.approach + s * (std::cos(golden * d) * u + std::sin(golden * d) * v)).normalized();
    const auto [a1, a2] = Perpendiculars(axis);
    for (int o = 0; o < params_.num_offsets; ++o) {
      Eigen::Vector3d tip = target;
      if (o > 0) {
        const double phi = 2.0 * kInsertionPi * (o - 1) / (params_.num_offsets - 1.0);
        tip += 0.5 * task_.params().target_tolerance * (std::cos(phi) * a1 + std::sin(phi) * a2);
      }
      // Back the tip out along the axis until it is clear of the material's box.
      double back = 0.0;
      while (clear.contains(tip - back * axis) && back < 1.0) back += params_.step;
      Eigen::Isometry3d X_goal = Eigen::Isometry3d::Identity();
      X_goal.linear() = AxisRotation(axis);
      X_goal.translation() = tip - half_length * axis;
      InsertionCandidate cand;
      cand.axis = axis;
      cand.poses.push_back(X_start_);
      const int n = std::max(1, static_cast<int>(std::ceil(back / params_.step)));
      for (int i = 0; i <= n; ++i) {
        Eigen::Isometry3d X = X_goal;
        X.translation() -= back * (1.0 - static_cast<double>(i) / n) * axis;
        cand.poses.push_back(X);
      }
      const TrajectoryFeatures f = ComputeTrajectoryFeatures(*model_, cand.poses, params_.features);
      cand.length = f.totals(0);
      cand.cost = weights_.dot(f.totals);
      out.push_back(std::move(cand));
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const InsertionCandidate& a, const InsertionCandidate& b) { return a.cost < b.cost; });
  return out;
}

std::optional<InsertionCandidate> InsertionDemonstrator::Best(const Eigen::Vector3d& target) const {
  // The goal region of this target (task_ holds the scenario's own target).
  const double tolerance = task_.params().target_tolerance;
  for (InsertionCandidate& c : Candidates(target))
    if ((task_.Tip(c.poses.back()) - target).norm() <= tolerance && accept_(c.poses)) return std::move(c);
  return std::nullopt;
}

std::optional<Demonstration> InsertionDemonstrator::operator()(const DemonstrationRequest& request) const {
  std::optional<InsertionCandidate> best = Best(request.task.target);
  if (!best) return std::nullopt;
  Demonstration d;
  d.task_id = request.task_id;
  d.task_name = "insert between objects " + std::to_string(request.task.pair.first()) + " and " +
                std::to_string(request.task.pair.second());
  d.target = request.task.target;
  d.tolerance = task_.params().target_tolerance;
  d.source = DemonstrationSource::kPlanner;
  d.planner = "insertion";
  d.true_sensitivities = truth_;
  d.poses = std::move(best->poses);
  return d;
}

}  // namespace pliant::learning
