// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of contact_simulator.h.
#include <pliant/sim/contact_simulator.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/QR>

#include <pliant/core/error.h>
#include <pliant/grid/signed_distance_field.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::sim {

namespace {

// Lipschitz bound of the trilinear SDF: the cell-centre samples change by at most 2 cells per
// cell along an axis (±1 cell on both sides of a surface), so the interpolant's gradient has at
// most 2 per axis, 2√3 in norm.
constexpr double kSdfLipschitz = 3.4641016151377544;

void CheckPositive(double value, const char* name) {
  PLIANT_THROW_UNLESS(std::isfinite(value) && value > 0.0,
                      "ContactSimulatorParams: " << name << " must be finite and > 0, got " << value);
}
void CheckFraction(double value, const char* name) {
  PLIANT_THROW_UNLESS(std::isfinite(value) && value > 0.0 && value <= 1.0,
                      "ContactSimulatorParams: " << name << " must be in (0, 1], got " << value);
}
void CheckNonNegative(const std::optional<double>& value, const char* name) {
  PLIANT_THROW_UNLESS(!value || (std::isfinite(*value) && *value >= 0.0),
                      "ContactSimulatorParams: " << name << " must be finite and >= 0, got " << *value);
}

}  // namespace

void Validate(const ContactSimulatorParams& p) {
  Validate(p.controller);
  CheckPositive(p.controller_frequency, "controller_frequency");
  CheckPositive(p.duration, "duration");
  CheckFraction(p.micro_step_cells, "micro_step_cells");
  PLIANT_THROW_UNLESS(
      std::isfinite(p.collision_tolerance_cells) && p.collision_tolerance_cells >= 0.0 &&
          p.collision_tolerance_cells < 1.0,
      "ContactSimulatorParams: collision_tolerance_cells must be in [0, 1), got " << p.collision_tolerance_cells);
  PLIANT_THROW_UNLESS(
      p.max_resolver_iterations >= 1,
      "ContactSimulatorParams: max_resolver_iterations must be >= 1, got " << p.max_resolver_iterations);
  PLIANT_THROW_UNLESS(p.scale_decay_interval >= 1,
                      "ContactSimulatorParams: scale_decay_interval must be >= 1, got " << p.scale_decay_interval);
  CheckFraction(p.scale_decay, "scale_decay");
  CheckFraction(p.min_scale, "min_scale");
  CheckNonNegative(p.reached_distance, "reached_distance");
  CheckNonNegative(p.shortcut_distance, "shortcut_distance");
  CheckNonNegative(p.stall_cells, "stall_cells");
  const double steps = std::floor(p.duration * p.controller_frequency);
  PLIANT_THROW_UNLESS(steps <= 1e7, "ContactSimulatorParams: duration × controller_frequency = "
                                        << steps << " control steps, more than 1e7");
}

const char* StopName(SimulationStop stop) {
  switch (stop) {
    case SimulationStop::kDuration:
      return "duration";
    case SimulationStop::kShortcut:
      return "shortcut";
    case SimulationStop::kResolveFailed:
      return "resolve_failed";
    case SimulationStop::kContactForbidden:
      return "contact_forbidden";
  }
  return "?";
}

/// Scratch of one Simulate call.
struct ContactSimulator::Workspace {
  std::vector<Eigen::Isometry3d> poses, previous;
  std::vector<Penetration> penetrations;
  Eigen::MatrixXd J;
  Eigen::VectorXd c;
  PointBounds bounds;

  // q changed from `from` to `to`: every point moved at most DisplacementBound.
  void Moved(const model::CostModel& robot, const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    bounds.travel += robot.DisplacementBound(from, to);
  }
};

ContactSimulator::ContactSimulator(std::shared_ptr<const model::CostModel> robot,
                                   std::shared_ptr<const SurfaceNormalGrid> normals, ContactSimulatorParams params)
    : robot_(std::move(robot)), normals_(std::move(normals)), params_(std::move(params)) {
  PLIANT_THROW_UNLESS(robot_ != nullptr, "ContactSimulator: robot is null");
  Validate(params_);
  PLIANT_THROW_UNLESS(params_.controller.velocity_limit.size() == robot_->num_velocities(),
                      "ContactSimulator: the controller has " << params_.controller.velocity_limit.size()
                                                              << " axes, the robot " << robot_->num_velocities());
  const deform::DeformationCostModel& env = robot_->environment_model();
  if (normals_ == nullptr) normals_ = std::make_shared<const SurfaceNormalGrid>(env.sdf_ptr());
  const grid::GridGeometry &ours = normals_->geometry(), &theirs = env.sdf().geometry();
  PLIANT_THROW_UNLESS(ours.dims() == theirs.dims() && ours.resolution() == theirs.resolution() &&
                          ours.X_WG().isApprox(theirs.X_WG(), 0.0),
                      "ContactSimulator: the surface normals are over another grid than the robot's environment");
  resolution_ = theirs.resolution();
  if (!params_.reached_distance) params_.reached_distance = 2.0 * resolution_;
  if (!params_.shortcut_distance) params_.shortcut_distance = 0.5 * *params_.reached_distance;
  if (!params_.stall_cells) params_.stall_cells = params_.micro_step_cells;
  for (int b = 0; b < robot_->num_bodies(); ++b) {
    point_offset_.push_back(num_points_);
    clusters_.emplace_back();
    const deform::DeformationCostModel* m = robot_->body_model(b);
    if (m == nullptr) continue;
    std::vector<int> material;
    for (int i = 0; i < m->body().size(); ++i)
      if (!(m->body().material(i) == deform::DeformationVoxel::Empty())) material.push_back(i);
    BuildClusters(m->body(), std::move(material), b);
    num_points_ += m->body().size();
  }
  BuildBodyFields();
}

void ContactSimulator::BuildBodyFields() {
  const int n = robot_->num_bodies();
  body_fields_.resize(static_cast<std::size_t>(n));
  for (const auto& [a, b] : params_.self_collision_pairs) {
    PLIANT_THROW_UNLESS(a >= 0 && a < n && b >= 0 && b < n && a != b,
                        "ContactSimulatorParams: self_collision_pairs: ("
                            << a << ", " << b << ") is not a pair of two bodies in [0, " << n << ")");
    for (const int i : {a, b}) {
      BodyField& field = body_fields_[static_cast<std::size_t>(i)];
      if (field.sdf != nullptr) continue;
      const deform::DeformationCostModel* m = robot_->body_model(i);
      Eigen::AlignedBox3d box;
      if (m != nullptr)
        for (int k = 0; k < m->body().size(); ++k)
          if (m->body().material(k).is_material()) box.extend(m->body().point(k));
      PLIANT_THROW_UNLESS(!box.isEmpty(),
                          "ContactSimulatorParams: self_collision_pairs: body " << i << " has no material points");
      // A margin of two cells keeps the zero level inside the field; the first point sits on a
      // cell centre, so a body sampled at the environment's resolution fills whole cells.
      constexpr int kMargin = 2;
      const double r = resolution_;
      const Eigen::Vector3d origin = box.min() - Eigen::Vector3d::Constant((kMargin + 0.5) * r);
      const grid::GridIndex dims = ((box.max() - box.min()) / r).array().ceil().cast<int>() + (2 * kMargin + 1);
      grid::VoxelGrid<std::uint8_t> occupancy(
          grid::GridGeometry(Eigen::Isometry3d(Eigen::Translation3d(origin)), r, dims), 0);
      for (int k = 0; k < m->body().size(); ++k)
        if (m->body().material(k).is_material())
          if (const auto cell = occupancy.geometry().WorldToIndex(m->body().point(k))) occupancy.mutable_at(*cell) = 1;
      field.sdf = std::make_shared<const grid::SignedDistanceField>(
          grid::BuildSignedDistanceField(occupancy, [](std::uint8_t v) { return v != 0; }));
      field.centre_B = box.center();
      for (int k = 0; k < m->body().size(); ++k)
        if (m->body().material(k).is_material())
          field.radius = std::max(field.radius, (m->body().point(k) - field.centre_B).norm());
    }
    for (const int moving : {a, b}) {  // the directions a in b, b in a
      self_cluster_offset_.push_back(num_self_clusters_);
      self_point_offset_.push_back(num_self_points_);
      num_self_clusters_ += static_cast<int>(clusters_[static_cast<std::size_t>(moving)].size());
      num_self_points_ += robot_->body_model(moving)->body().size();
    }
  }
}

bool ContactSimulator::FindSelfPenetrations(const std::vector<Eigen::Isometry3d>& poses, int a, int b, int direction,
                                            std::vector<Penetration>* out, PointBounds* bounds) const {
  const BodyField &fa = body_fields_[static_cast<std::size_t>(a)], &fb = body_fields_[static_cast<std::size_t>(b)];
  const Eigen::Isometry3d &X_Wa = poses[static_cast<std::size_t>(a)], &X_Wb = poses[static_cast<std::size_t>(b)];
  const Eigen::Isometry3d X_ba = X_Wb.inverse() * X_Wa;
  const auto d = static_cast<std::size_t>(direction);
  // The broad phase as for the environment (cached bounds, CannotPenetrate), in b's field, with
  // the pair's own travel: how far any point of a can have moved in b's frame, summed over the
  // changes of X_ba seen (|Δ(X_ba·c)| + angle(ΔR)·radius). Links close in the chain move little
  // relative to each other while the arm swings.
  double* travel = nullptr;
  if (bounds != nullptr) {
    travel = &bounds->self_travel[d];
    if (bounds->self_seen[d]) {
      const Eigen::Isometry3d& last = bounds->self_last[d];
      *travel += (X_ba * fa.centre_B - last * fa.centre_B).norm() +
                 Eigen::AngleAxisd(last.linear().transpose() * X_ba.linear()).angle() * fa.radius;
    }
    bounds->self_last[d] = X_ba;
    bounds->self_seen[d] = 1;
  }
  // The field of b is positive farther than its margin from b's points.
  if ((X_Wa * fa.centre_B - X_Wb * fb.centre_B).norm() > fa.radius + fb.radius + 2.0 * resolution_) return true;
  const grid::SignedDistanceField& sdf = *fb.sdf;
  const double tolerance = params_.collision_tolerance_cells * resolution_;
  const deform::PointBody& body = robot_->body_model(a)->body();
  // `lower`/`stamp` hold a value and the pair's travel when it was read.
  const auto skip = [&](double* lower, double* stamp, double radius, const Eigen::Vector3d& centre_a) {
    if (lower != nullptr && CannotPenetrate(*lower, radius, *travel - *stamp)) return true;
    const double value = sdf.Value(X_ba * centre_a);
    if (lower != nullptr) {
      *lower = value;
      *stamp = *travel;
    }
    return CannotPenetrate(value, radius, 0.0);
  };
  if (params_.broad_phase && skip(bounds ? &bounds->self_body_lower[d] : nullptr,
                                  bounds ? &bounds->self_body_stamp[d] : nullptr, fa.radius, fa.centre_B))
    return true;
  bool resolvable = true;
  const std::vector<PointCluster>& clusters = clusters_[static_cast<std::size_t>(a)];
  for (const PointCluster& cluster : clusters) {
    const auto kc = static_cast<std::size_t>(self_cluster_offset_[d] + cluster.index - clusters.front().index);
    if (params_.broad_phase &&
        skip(bounds ? &bounds->self_cluster_lower[kc] : nullptr, bounds ? &bounds->self_cluster_stamp[kc] : nullptr,
             cluster.radius, cluster.centre_B))
      continue;
    for (int j = cluster.begin; j < cluster.end; ++j) {
      const int i = cluster_points_[static_cast<std::size_t>(j)];
      const auto k = static_cast<std::size_t>(self_point_offset_[d] + i);
      if (bounds != nullptr && params_.broad_phase &&
          CannotPenetrate(bounds->self_lower[k], 0.0, *travel - bounds->self_stamp[k]))
        continue;
      const Eigen::Vector3d p_b = X_ba * body.point(i);
      double value = sdf.Value(p_b);
      if (bounds != nullptr) {
        bounds->self_lower[k] = value;
        bounds->self_stamp[k] = *travel;
      }
      if (!(value < -tolerance)) continue;
      Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
      sdf.ValueAndGradient(p_b, &value, &gradient);
      const double slope = gradient.norm();
      if (slope == 0.0) {
        resolvable = false;
        continue;
      }
      // b's outward normal, in the world: a's point moves along it relative to b.
      out->push_back(Penetration{a, X_Wb * p_b, X_Wb.linear() * gradient / slope * (-value / std::max(1.0, slope)), b});
    }
  }
  return resolvable;
}

bool ContactSimulator::CannotPenetrate(double value, double radius, double travel) const {
  // value: the SDF at a centre, read `travel` metres of robot motion ago; the points lie within
  // `radius` of it. Two bounds, either suffices:
  //  - the trilinear SDF is kSdfLipschitz-Lipschitz: every point's value is at least
  //    value − L·(radius + travel);
  //  - the distance D to the nearest material cell centre is 1-Lipschitz and at least
  //    value − √3 cells (each of the 8 samples a value blends is at most D + √3 cells), and a
  //    point with D > √3 cells has 8 free samples around it, so a positive value: far points
  //    stay skipped for as long as they have travelled less than their distance.
  const double tolerance = params_.collision_tolerance_cells * resolution_;
  const double diagonal = std::sqrt(3.0) * resolution_;
  return value - kSdfLipschitz * (radius + travel) > -tolerance || value - diagonal - radius - travel > diagonal;
}

void ContactSimulator::BuildClusters(const deform::PointBody& body, std::vector<int> points, int b) {
  // Median splits along the longest axis down to kClusterSize points.
  constexpr std::size_t kClusterSize = 32;
  std::vector<std::vector<int>> stack{std::move(points)};
  while (!stack.empty()) {
    std::vector<int> set = std::move(stack.back());
    stack.pop_back();
    if (set.empty()) continue;
    Eigen::AlignedBox3d box;
    for (int i : set) box.extend(body.point(i));
    if (set.size() > kClusterSize) {
      int axis = 0;
      box.sizes().maxCoeff(&axis);
      const auto middle = set.begin() + static_cast<std::ptrdiff_t>(set.size() / 2);
      std::nth_element(set.begin(), middle, set.end(),
                       [&](int l, int r) { return body.point(l)[axis] < body.point(r)[axis]; });
      stack.emplace_back(set.begin(), middle);
      stack.emplace_back(middle, set.end());
      continue;
    }
    PointCluster cluster;
    cluster.centre_B = box.center();
    cluster.half_B = 0.5 * box.sizes();
    for (int i : set) cluster.radius = std::max(cluster.radius, (body.point(i) - cluster.centre_B).norm());
    cluster.begin = static_cast<int>(cluster_points_.size());
    cluster_points_.insert(cluster_points_.end(), set.begin(), set.end());
    cluster.end = static_cast<int>(cluster_points_.size());
    cluster.index = num_clusters_++;
    clusters_[static_cast<std::size_t>(b)].push_back(cluster);
  }
}

bool ContactSimulator::FindPenetrations(const std::vector<Eigen::Isometry3d>& poses,
                                        const std::vector<Eigen::Isometry3d>& previous, std::vector<Penetration>* out,
                                        PointBounds* bounds) const {
  out->clear();
  if (!params_.broad_phase) bounds = nullptr;
  const grid::SignedDistanceField& sdf = normals_->sdf();
  const grid::GridGeometry& g = sdf.geometry();
  const Eigen::Vector3d extent = g.extent();
  const double tolerance = params_.collision_tolerance_cells * resolution_;
  bool resolvable = true;
  for (int b = 0, n = robot_->num_bodies(); b < n; ++b) {
    const deform::DeformationCostModel* m = robot_->body_model(b);
    if (m == nullptr) continue;
    const deform::PointBody& body = m->body();
    const Eigen::Isometry3d& X = poses[static_cast<std::size_t>(b)];
    const int offset = point_offset_[static_cast<std::size_t>(b)];
    const Eigen::Isometry3d X_GB = g.X_GW() * X;
    for (const PointCluster& cluster : clusters_[static_cast<std::size_t>(b)]) {
      // Broad phase per cluster of points: all lie within `radius` of its centre and the
      // trilinear SDF changes by at most kSdfLipschitz per metre, so a cluster inside the grid
      // whose centre is that far clear of material has no penetrating point. Its bound is
      // cached like a point's.
      const Eigen::Vector3d c_G = X_GB * cluster.centre_B;
      // The grid-frame bounds of the cluster's (rotated) box: exact along axes it does not
      // turn about, so an SE(2) body as thick as its grid stays inside.
      const Eigen::Vector3d half_G = X_GB.linear().cwiseAbs() * cluster.half_B;
      const bool inside = ((c_G - half_G).array() >= 0.0).all() && ((c_G + half_G).array() <= extent.array()).all();
      const std::size_t kc = static_cast<std::size_t>(cluster.index);
      if (inside && bounds != nullptr &&
          CannotPenetrate(bounds->cluster_lower[kc], cluster.radius, bounds->travel - bounds->cluster_stamp[kc]))
        continue;
      if (inside && params_.broad_phase) {
        const double value = sdf.Value(g.X_WG() * c_G);
        if (bounds != nullptr) {
          bounds->cluster_lower[kc] = value;
          bounds->cluster_stamp[kc] = bounds->travel;
        }
        if (CannotPenetrate(value, cluster.radius, 0.0)) continue;
      }
      for (int j = cluster.begin; j < cluster.end; ++j) {
        const int i = cluster_points_[static_cast<std::size_t>(j)];
        const std::size_t k = static_cast<std::size_t>(offset + i);
        const Eigen::Vector3d p_B = body.point(i);
        // Outside the grid: the boundary is a wall (tested exactly: it costs a transform).
        const Eigen::Vector3d p_G = X_GB * p_B;
        const Eigen::Vector3d below = (-p_G).cwiseMax(0.0), above = (p_G - extent).cwiseMax(0.0);
        if (below.maxCoeff() > tolerance || above.maxCoeff() > tolerance) {
          const Eigen::Vector3d push_G = below - above;  // inward, by how far the point is out
          out->push_back(Penetration{b, X * p_B, g.X_WG().linear() * push_G});
          continue;
        }
        if (bounds != nullptr && CannotPenetrate(bounds->lower[k], 0.0, bounds->travel - bounds->stamp[k]))
          continue;  // cannot have reached material since its SDF was last read
        const Eigen::Vector3d p_W = g.X_WG() * p_G;
        const double value = sdf.Value(p_W);
        if (bounds != nullptr) {
          bounds->lower[k] = value;
          bounds->stamp[k] = bounds->travel;
        }
        if (!(value < -tolerance)) continue;
        double value_again = 0.0;
        Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
        sdf.ValueAndGradient(p_W, &value_again, &gradient);
        const double slope = gradient.norm();
        double depth = -value / std::max(1.0, slope);
        const Eigen::Vector3d motion = previous.empty()
                                           ? Eigen::Vector3d::Zero()
                                           : Eigen::Vector3d(p_W - previous[static_cast<std::size_t>(b)] * p_B);
        const std::optional<SurfaceNormal> surface = normals_->Lookup(p_W, motion);
        if (!surface && !(slope > 0.0)) {
          resolvable = false;
          continue;
        }
        const Eigen::Vector3d normal = surface ? surface->normal : Eigen::Vector3d(gradient / slope);
        // Behind a box or mesh face the face's own depth, exact where the SDF rounds edges.
        if (surface && surface->depth && *surface->depth > tolerance) depth = *surface->depth;
        out->push_back(Penetration{b, p_W, normal * depth});
      }
    }
  }
  // Self-collision, both ways (each body's points against the other's cells).
  for (std::size_t pair = 0; pair < params_.self_collision_pairs.size(); ++pair) {
    const auto [a, b] = params_.self_collision_pairs[pair];
    const int d = 2 * static_cast<int>(pair);
    resolvable = FindSelfPenetrations(poses, a, b, d, out, bounds) && resolvable;
    resolvable = FindSelfPenetrations(poses, b, a, d + 1, out, bounds) && resolvable;
  }
  return resolvable;
}

Eigen::VectorXd ContactSimulator::SolvePointMotions(const Eigen::VectorXd& q,
                                                    const std::vector<Eigen::Isometry3d>& poses,
                                                    const std::vector<Penetration>& points, Workspace* ws) const {
  const int nv = robot_->num_velocities();
  const Eigen::Index rows = 3 * static_cast<Eigen::Index>(points.size());
  ws->J.resize(rows, nv);
  ws->c.resize(rows);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Index r = 3 * static_cast<Eigen::Index>(k);
    ws->J.middleRows(r, 3) = robot_->PointJacobian(q, poses, points[k].body, points[k].p_W);
    if (points[k].other >= 0)  // relative to the body it entered
      ws->J.middleRows(r, 3) -= robot_->PointJacobian(q, poses, points[k].other, points[k].p_W);
    ws->c.segment<3>(r) = points[k].correction_W;
  }
  return Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(ws->J).solve(ws->c);
}

bool ContactSimulator::Resolve(const std::vector<Eigen::Isometry3d>& previous, bool resolvable, Eigen::VectorXd* q,
                               Workspace* ws, SimulationResult* result) const {
  double scale = 1.0;
  for (int it = 0;; ++it) {
    if (it > 0) {  // the first test is the caller's
      ws->poses = robot_->BodyPoses(*q);
      resolvable = FindPenetrations(ws->poses, previous, &ws->penetrations, &ws->bounds);
    }
    if (ws->penetrations.empty() && resolvable) return true;
    if (it >= params_.max_resolver_iterations) return false;
    ++result->resolver_iterations;
    if (ws->penetrations.empty()) return false;  // only points without a normal remain
    Eigen::VectorXd dq = SolvePointMotions(*q, ws->poses, ws->penetrations, ws);
    if (!dq.allFinite()) return false;
    // No point may move more than one cell per correction.
    const double moved = robot_->DisplacementBound(*q, robot_->Integrate(*q, dq));
    if (moved > resolution_) dq *= resolution_ / moved;
    const Eigen::VectorXd before = *q;
    *q = robot_->Integrate(*q, scale * dq);
    ws->Moved(*robot_, before, *q);
    if ((it + 1) % params_.scale_decay_interval == 0) scale = std::max(params_.min_scale, scale * params_.scale_decay);
  }
}

Eigen::VectorXd ContactSimulator::ContactControllerAdjustment(const Eigen::VectorXd& q, const Eigen::VectorXd& step,
                                                              Workspace* ws) const {
  const grid::SignedDistanceField& sdf = normals_->sdf();
  ws->poses = robot_->BodyPoses(q);
  const std::vector<Eigen::Isometry3d> moved = robot_->BodyPoses(robot_->Integrate(q, step));
  ws->penetrations.clear();
  for (int b = 0, n = robot_->num_bodies(); b < n; ++b) {
    const deform::DeformationCostModel* m = robot_->body_model(b);
    if (m == nullptr) continue;
    const Eigen::Isometry3d &X = ws->poses[static_cast<std::size_t>(b)], &X2 = moved[static_cast<std::size_t>(b)];
    for (int i = 0; i < m->body().size(); ++i) {
      if (m->body().material(i) == deform::DeformationVoxel::Empty()) continue;
      const Eigen::Vector3d p_B = m->body().point(i), p_W = X * p_B;
      double value = 0.0;
      Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
      sdf.ValueAndGradient(p_W, &value, &gradient);
      const double slope = gradient.norm();
      if (value > 1.5 * resolution_ || slope == 0.0) continue;
      const Eigen::Vector3d normal = gradient / slope, d = X2 * p_B - p_W;
      // Into-surface motion beyond "one cell of penetration" is removed.
      const double excess = -normal.dot(d) - (value / std::max(1.0, slope) + resolution_);
      if (excess > 0.0) ws->penetrations.push_back(Penetration{b, p_W, normal * excess});
    }
  }
  if (ws->penetrations.empty()) return Eigen::VectorXd::Zero(step.size());
  const Eigen::VectorXd adjustment = SolvePointMotions(q, ws->poses, ws->penetrations, ws);
  return adjustment.allFinite() ? adjustment : Eigen::VectorXd::Zero(step.size());
}

void ContactSimulator::CheckStart(const Eigen::VectorXd& start) const {
  std::vector<Penetration> penetrations;
  const bool resolvable = FindPenetrations(robot_->BodyPoses(start), {}, &penetrations);
  PLIANT_THROW_UNLESS(
      penetrations.empty() && resolvable,
      "ContactSimulator::Simulate: the start configuration is in contact: "
          << (penetrations.empty()
                  ? std::string("a point is in material without a surface normal")
                  : "body " + std::to_string(penetrations[0].body) + " has a point at (" +
                        std::to_string(penetrations[0].p_W.x()) + ", " + std::to_string(penetrations[0].p_W.y()) +
                        ", " + std::to_string(penetrations[0].p_W.z()) + ") " +
                        std::to_string(penetrations[0].correction_W.norm()) +
                        (penetrations[0].other >= 0 ? " m deep in body " + std::to_string(penetrations[0].other)
                                                    : std::string(" m deep in material or outside the grid"))));
}

bool ContactSimulator::IsFree(const model::ConfigurationRef& q) const {
  PLIANT_THROW_UNLESS(q.size() == robot_->num_positions(), "ContactSimulator::IsFree: configuration has "
                                                               << q.size() << " coordinates, expected "
                                                               << robot_->num_positions());
  if (!q.allFinite()) return false;
  std::vector<Penetration> penetrations;
  return FindPenetrations(robot_->BodyPoses(q), {}, &penetrations) && penetrations.empty();
}

SimulationResult ContactSimulator::Simulate(const model::ConfigurationRef& start_ref,
                                            const model::ConfigurationRef& target_ref, const AxisNoise& noise,
                                            core::Rng* rng, std::optional<double> duration) const {
  PLIANT_THROW_UNLESS(
      !duration || (std::isfinite(*duration) && *duration > 0.0 && *duration * params_.controller_frequency <= 1e7),
      "ContactSimulator::Simulate: duration must be finite, > 0 and at most 1e7 control steps, got " << *duration);
  const int nv = robot_->num_velocities();
  PLIANT_THROW_UNLESS(
      start_ref.size() == robot_->num_positions() && start_ref.allFinite(),
      "ContactSimulator::Simulate: the start must have " << robot_->num_positions() << " finite coordinates");
  PLIANT_THROW_UNLESS(
      target_ref.size() == robot_->num_positions() && target_ref.allFinite(),
      "ContactSimulator::Simulate: the target must have " << robot_->num_positions() << " finite coordinates");
  PLIANT_THROW_UNLESS(noise.empty() || static_cast<int>(noise.size()) == nv,
                      "ContactSimulator::Simulate: noise has " << noise.size() << " axes, the robot " << nv
                                                               << " (give none for noise-free runs)");
  bool noisy = false;
  for (const ActuationNoise& axis : noise) {
    Validate(axis);
    noisy = noisy || !std::holds_alternative<NoActuationNoise>(axis);
  }
  PLIANT_THROW_UNLESS(!noisy || rng != nullptr, "ContactSimulator::Simulate: noise needs a random generator");
  const Eigen::VectorXd target = target_ref;
  Eigen::VectorXd q = start_ref;
  CheckStart(q);

  SimulationResult result;
  if (params_.record_trajectory) result.trajectory.push_back(q);
  Workspace ws;
  // Every bound starts "unknown": the first test evaluates every point.
  ws.bounds.lower.assign(static_cast<std::size_t>(num_points_), -std::numeric_limits<double>::infinity());
  ws.bounds.stamp.assign(static_cast<std::size_t>(num_points_), 0.0);
  ws.bounds.cluster_lower.assign(static_cast<std::size_t>(num_clusters_), -std::numeric_limits<double>::infinity());
  ws.bounds.cluster_stamp.assign(static_cast<std::size_t>(num_clusters_), 0.0);
  const std::size_t directions = 2 * params_.self_collision_pairs.size();
  ws.bounds.self_body_lower.assign(directions, -std::numeric_limits<double>::infinity());
  ws.bounds.self_last.assign(directions, Eigen::Isometry3d::Identity());
  ws.bounds.self_travel.assign(directions, 0.0);
  ws.bounds.self_seen.assign(directions, 0);
  ws.bounds.self_body_stamp.assign(directions, 0.0);
  ws.bounds.self_cluster_lower.assign(static_cast<std::size_t>(num_self_clusters_),
                                      -std::numeric_limits<double>::infinity());
  ws.bounds.self_cluster_stamp.assign(static_cast<std::size_t>(num_self_clusters_), 0.0);
  ws.bounds.self_lower.assign(static_cast<std::size_t>(num_self_points_), -std::numeric_limits<double>::infinity());
  ws.bounds.self_stamp.assign(static_cast<std::size_t>(num_self_points_), 0.0);
  PidController pid(params_.controller);
  const double dt = 1.0 / params_.controller_frequency;
  const int steps =
      std::max(1, static_cast<int>(std::floor(duration.value_or(params_.duration) * params_.controller_frequency)));
  const double micro = params_.micro_step_cells * resolution_;
  const Eigen::VectorXd& v_max = params_.controller.velocity_limit;
  double last_step_motion = 0.0;
  bool ended = false, touched_last_step = false;
  for (int step = 0; step < steps && !ended; ++step) {
    Eigen::VectorXd u = pid.Control(robot_->Difference(q, target), dt);
    if (noisy)
      for (int a = 0; a < nv; ++a) u[a] = PerturbVelocity(noise[static_cast<std::size_t>(a)], u[a], v_max[a], *rng);
    Eigen::VectorXd delta = u * dt;
    if (params_.contact_controller) delta += ContactControllerAdjustment(q, delta, &ws);
    const Eigen::VectorXd q_step = q;
    const double span = robot_->DisplacementBound(q, robot_->Integrate(q, delta));
    const int micro_steps = std::max(1, static_cast<int>(std::ceil(span / micro)));
    const Eigen::VectorXd increment = delta / micro_steps;
    touched_last_step = false;
    for (int k = 0; k < micro_steps; ++k) {
      const Eigen::VectorXd q_prev = q;
      ws.previous = robot_->BodyPoses(q_prev);
      q = robot_->Integrate(q, increment);
      ws.Moved(*robot_, q_prev, q);
      ++result.micro_steps;
      ws.poses = robot_->BodyPoses(q);
      const bool resolvable = FindPenetrations(ws.poses, ws.previous, &ws.penetrations, &ws.bounds);
      if (ws.penetrations.empty() && resolvable) continue;
      result.contact = touched_last_step = true;
      if (!params_.allow_contacts) {
        ws.Moved(*robot_, q, q_prev);
        q = q_prev;
        result.stop = SimulationStop::kContactForbidden;
        ended = true;
        break;
      }
      if (Resolve(ws.previous, resolvable, &q, &ws, &result)) continue;
      ++result.resolver_failures;
      ws.Moved(*robot_, q, q_prev);
      q = q_prev;
      if (params_.stop_on_resolve_failure) {
        result.stop = SimulationStop::kResolveFailed;
        ended = true;
        break;
      }
    }
    ++result.control_steps;
    if (params_.record_trajectory) result.trajectory.push_back(q);
    last_step_motion = robot_->DisplacementBound(q_step, q);
    if (!ended && *params_.shortcut_distance > 0.0 && robot_->Distance(q, target) <= *params_.shortcut_distance) {
      result.stop = SimulationStop::kShortcut;
      ended = true;
    }
  }
  result.q = q;
  result.reached = robot_->Distance(q, target) <= *params_.reached_distance;
  const bool stalled = touched_last_step && last_step_motion <= *params_.stall_cells * resolution_;
  result.stuck = !result.reached && (result.stop == SimulationStop::kResolveFailed ||
                                     result.stop == SimulationStop::kContactForbidden || stalled);
  return result;
}

}  // namespace pliant::sim
