// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A Bullet 3.24 soft-body scene for the simulator comparison of Phillips-Grafflin 2017
/// §3.3.4–3.3.5: a tetrahedral soft cube towed by a kinematic anchor against a static rigid
/// wall (boxes) or a soft slab with pinned border, settled at each pose. The set-up (material,
/// solver, anchor on the back face, windowed-deformation settle test) is the one measured in
/// research/bullet_anchor.md §1. Bullet is used by this benchmark only, never by the library.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <Eigen/Geometry>

#include <pliant/core/error.h>

namespace pliant::bench {

/// Nodes and positively oriented tetrahedra (node indices).
struct TetMesh {
  std::vector<Eigen::Vector3d> nodes;    ///< Node positions.
  std::vector<std::array<int, 4>> tets;  ///< Tetrahedra, signed volume > 0.
};

/// `n + 1` evenly spaced breakpoints from `lo` to `hi`.
inline std::vector<double> Breakpoints(double lo, double hi, int n) {
  std::vector<double> b;
  for (int i = 0; i <= n; ++i) b.push_back(lo + (hi - lo) * i / n);
  return b;
}

/// Signed volume of tetrahedron (a, b, c, d).
inline double SignedVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

/// A tensor-product hex lattice on the breakpoints of each axis, keeping the hexes for which
/// `keep(i, j, k)` holds, each split into 6 tetrahedra along its main diagonal (Kuhn /
/// Freudenthal: every tet runs 000 → e_a → e_a + e_b → 111, so neighbours conform). Nodes of
/// dropped hexes only are not emitted.
inline TetMesh MakeKuhnLattice(const std::array<std::vector<double>, 3>& breaks,
                               const std::function<bool(int, int, int)>& keep) {
  const int nx = static_cast<int>(breaks[0].size()), ny = static_cast<int>(breaks[1].size()),
            nz = static_cast<int>(breaks[2].size());
  PLIANT_THROW_UNLESS(nx >= 2 && ny >= 2 && nz >= 2, "MakeKuhnLattice: need >= 2 breakpoints per axis");
  std::map<int, int> renumber;  // lattice node id -> mesh node index
  TetMesh mesh;
  auto node = [&](int i, int j, int k) {
    const int id = (k * ny + j) * nx + i;
    const auto [it, inserted] = renumber.emplace(id, static_cast<int>(mesh.nodes.size()));
    if (inserted) mesh.nodes.emplace_back(breaks[0][i], breaks[1][j], breaks[2][k]);
    return it->second;
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        if (!keep(i, j, k)) continue;
        for (const auto& p : perms) {
          std::array<int, 3> c = {i, j, k};
          std::array<int, 4> t{};
          t[0] = node(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[s + 1] = node(c[0], c[1], c[2]);
          }
          const auto& x = mesh.nodes;
          if (SignedVolume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]) < 0.0) std::swap(t[2], t[3]);
          mesh.tets.push_back(t);
        }
      }
  return mesh;
}

/// An axis-aligned static box, Bullet units.
struct StaticBox {
  Eigen::Vector3d min;  ///< Lower corner.
  Eigen::Vector3d max;  ///< Upper corner.
};

/// Solver, material and settling settings (research/bullet_anchor.md §1 and §2 defaults).
struct BulletSettings {
  double dt = 1.0 / 240.0;  ///< Fixed step, s.
  int min_move_steps = 4;   ///< Steps that tow the anchor to a new pose, at least.
  double max_speed = 2.0;   ///< Anchor speed limit, units/s (more move steps for long moves).
  int window = 10;          ///< Settle test: steps per averaging window.
  double tol_rel = 0.01;    ///< Settle test: relative change of consecutive window means.
  double tol_abs = 1e-4;    ///< Settle test: absolute slack (cube volume = 1).
  int max_steps = 600;      ///< Settle cap (steps after the move phase).
  float klst = 0.8f;        ///< Link stiffness.
  int piterations = 2;      ///< Position solver iterations.
  float kvc = 20.0f;        ///< Volume conservation.
  float kmt = 0.0f;         ///< Pose (shape) matching toward the rest shape; 0 = off.
  float kdp = 0.05f;        ///< Damping.
  float kdf = 0.5f;         ///< Dynamic friction.
  float kkhr = 1.0f;        ///< Contact hardness against static/kinematic bodies.
  float margin = 0.05f;     ///< Collision margin of the soft bodies.
  float wall_friction = 1.0f;  ///< Friction of the rigid wall boxes.
};

/// The outcome of one assessment.
struct SettleResult {
  int steps = 0;                  ///< Simulation steps, move phase included.
  double cube_deformation = 0.0;  ///< Σ over the cube's tets of |V − V_rest|.
  double slab_deformation = 0.0;  ///< The same over the slab's tets (0 without a slab).
  int inverted_tets = 0;          ///< Cube tets with V <= 0.
  int rigid_contacts = 0;         ///< Cube node–rigid contacts after the last step.
  int soft_contacts = 0;          ///< Soft–soft contacts after the last step.
  bool capped = false;            ///< The settle cap was hit.
  /// What the planner would pay for: cube plus slab deformation.
  double total() const { return cube_deformation + slab_deformation; }
};

/// What the scene contains.
struct BulletSceneSpec {
  TetMesh cube_B;                    ///< Cube mesh in its own frame B (Bullet units).
  std::vector<int> anchor_nodes;     ///< Cube nodes towed by the anchor.
  Eigen::Isometry3d X_start = Eigen::Isometry3d::Identity();  ///< Initial cube pose (Bullet units).
  std::vector<StaticBox> rigid_boxes;  ///< Static rigid wall pieces (may be empty).
  TetMesh slab;                        ///< Soft slab in the world (no tets: no slab).
  std::vector<int> slab_pins;          ///< Slab nodes with zero mass.
};

/// One Bullet world with a towed soft cube. Not copyable; single-threaded.
class BulletSoftScene final {
 public:
  /// Builds the world (classic position-based btSoftRigidDynamicsWorld, gravity 0).
  BulletSoftScene(BulletSceneSpec spec, const BulletSettings& settings)
      : spec_(std::move(spec)), settings_(settings) {
    PLIANT_THROW_UNLESS(!spec_.cube_B.tets.empty(), "BulletSoftScene: the cube has no tetrahedra");
    world_ = std::make_unique<btSoftRigidDynamicsWorld>(&dispatcher_, &broadphase_, &solver_, &configuration_);
    world_->setGravity(btVector3(0, 0, 0));
    btSoftBodyWorldInfo& info = world_->getWorldInfo();
    info.m_gravity.setZero();
    info.air_density = 0;
    info.m_broadphase = &broadphase_;
    info.m_dispatcher = &dispatcher_;
    info.m_sparsesdf.Initialize();
    for (const StaticBox& b : spec_.rigid_boxes) {
      const Eigen::Vector3d half = 0.5 * (b.max - b.min), centre = 0.5 * (b.max + b.min);
      shapes_.push_back(std::make_unique<btBoxShape>(ToBt(half)));
      auto body = std::make_unique<btRigidBody>(0.0f, nullptr, shapes_.back().get());
      body->setWorldTransform(btTransform(btQuaternion::getIdentity(), ToBt(centre)));
      body->setFriction(settings_.wall_friction);
      world_->addRigidBody(body.get());
      bodies_.push_back(std::move(body));
    }
    // The towing anchor: kinematic, not in the world (research/bullet_anchor.md §1).
    shapes_.push_back(std::make_unique<btSphereShape>(0.01f));
    anchor_ = std::make_unique<btRigidBody>(0.0f, nullptr, shapes_.back().get());
    anchor_->setCollisionFlags(anchor_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    anchor_->setWorldTransform(ToBt(spec_.X_start));
    pose_ = spec_.X_start;
    TetMesh cube_W = spec_.cube_B;
    for (Eigen::Vector3d& x : cube_W.nodes) x = spec_.X_start * x;
    cube_ = MakeSoftBody(cube_W, {});
    for (int n : spec_.anchor_nodes) cube_->appendAnchor(n, anchor_.get(), true, 1.0f);
    cube_rest_ = RestVolumes(spec_.cube_B);
    if (!spec_.slab.tets.empty()) {
      slab_ = MakeSoftBody(spec_.slab, spec_.slab_pins);
      slab_rest_ = RestVolumes(spec_.slab);
    }
  }

  BulletSoftScene(const BulletSoftScene&) = delete;
  BulletSoftScene& operator=(const BulletSoftScene&) = delete;

  ~BulletSoftScene() {
    if (slab_) world_->removeSoftBody(slab_.get());
    world_->removeSoftBody(cube_.get());
    for (auto& b : bodies_) world_->removeRigidBody(b.get());
  }

  /// One assessment: tows the anchor from the current pose to `X_target` (Bullet units) in
  /// max(min_move_steps, distance / (max_speed · dt)) steps, then steps with the anchor held
  /// until the windowed deformation settles (research/bullet_anchor.md §1).
  SettleResult MoveAndSettle(const Eigen::Isometry3d& X_target) {
    const Eigen::Isometry3d X_from = pose_;
    const Eigen::Quaterniond q0(X_from.linear()), q1(X_target.linear());
    const double distance = (X_target.translation() - X_from.translation()).norm() +
                            0.5 * q0.angularDistance(q1);  // rotation: ≤ half an edge of arc per radian
    const int moves = std::max(settings_.min_move_steps,
                               static_cast<int>(std::ceil(distance / (settings_.max_speed * settings_.dt))));
    SettleResult r;
    Eigen::Isometry3d X_prev = X_from;
    for (int s = 1; s <= moves; ++s) {
      const double t = static_cast<double>(s) / moves;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = q0.slerp(t, q1).toRotationMatrix();
      X.translation() = (1.0 - t) * X_from.translation() + t * X_target.translation();
      const Eigen::AngleAxisd w(X.linear() * X_prev.linear().transpose());
      anchor_->setWorldTransform(ToBt(X));
      anchor_->setLinearVelocity(ToBt((X.translation() - X_prev.translation()) / settings_.dt));
      anchor_->setAngularVelocity(ToBt(w.axis() * (w.angle() / settings_.dt)));
      Step();
      X_prev = X;
    }
    anchor_->setLinearVelocity(btVector3(0, 0, 0));
    anchor_->setAngularVelocity(btVector3(0, 0, 0));
    pose_ = X_target;
    r.steps = moves;
    // Settle: windows of W steps; settled when two consecutive window means of the total
    // deformation differ by < tol_rel · mean + tol_abs.
    double previous_mean = -1.0;
    int settle_steps = 0;
    while (true) {
      double sum = 0.0;
      for (int s = 0; s < settings_.window; ++s) {
        Step();
        sum += Deformation(*cube_, cube_rest_) + (slab_ ? Deformation(*slab_, slab_rest_) : 0.0);
      }
      settle_steps += settings_.window;
      const double mean = sum / settings_.window;
      if (previous_mean >= 0.0 && std::abs(mean - previous_mean) < settings_.tol_rel * mean + settings_.tol_abs) break;
      if (settle_steps >= settings_.max_steps) {
        r.capped = true;
        break;
      }
      previous_mean = mean;
    }
    r.steps += settle_steps;
    r.cube_deformation = Deformation(*cube_, cube_rest_, &r.inverted_tets);
    r.slab_deformation = slab_ ? Deformation(*slab_, slab_rest_) : 0.0;
    r.rigid_contacts = cube_->m_rcontacts.size();
    r.soft_contacts = cube_->m_scontacts.size() + (slab_ ? slab_->m_scontacts.size() : 0);
    return r;
  }

  /// The cube's node count, tet count, link count and boundary face count.
  std::array<int, 4> cube_size() const {
    return {cube_->m_nodes.size(), cube_->m_tetras.size(), cube_->m_links.size(), cube_->m_faces.size()};
  }
  /// The slab's tet count (0 without a slab).
  int slab_tets() const { return slab_ ? slab_->m_tetras.size() : 0; }

 private:
  static btVector3 ToBt(const Eigen::Vector3d& v) {
    return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
  }
  static btTransform ToBt(const Eigen::Isometry3d& X) {
    const Eigen::Quaterniond q(X.linear());
    return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                    static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                       ToBt(Eigen::Vector3d(X.translation())));
  }
  static Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

  static std::vector<double> RestVolumes(const TetMesh& m) {
    std::vector<double> v;
    for (const auto& t : m.tets) v.push_back(SignedVolume(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]));
    return v;
  }

  /// Σ |V − V_rest| over the body's tets (signed volumes, so an inverted tet counts > |V_rest|).
  static double Deformation(const btSoftBody& body, const std::vector<double>& rest, int* inverted = nullptr) {
    double d = 0.0;
    for (int i = 0; i < body.m_tetras.size(); ++i) {
      const btSoftBody::Tetra& t = body.m_tetras[i];
      const double v =
          SignedVolume(FromBt(t.m_n[0]->m_x), FromBt(t.m_n[1]->m_x), FromBt(t.m_n[2]->m_x), FromBt(t.m_n[3]->m_x));
      d += std::abs(v - rest[static_cast<std::size_t>(i)]);
      if (inverted != nullptr && v <= 0.0) ++*inverted;
    }
    return d;
  }

  /// A btSoftBody from nodes and tets, with one link per unique tet edge and boundary faces
  /// (research/bullet_anchor.md §6), the material and solver settings, and zero-mass pins.
  std::unique_ptr<btSoftBody> MakeSoftBody(const TetMesh& mesh, const std::vector<int>& pins) {
    std::vector<btVector3> x;
    for (const Eigen::Vector3d& p : mesh.nodes) x.push_back(ToBt(p));
    auto body = std::make_unique<btSoftBody>(&world_->getWorldInfo(), static_cast<int>(x.size()), x.data(), nullptr);
    body->m_materials[0]->m_kLST = settings_.klst;
    std::set<std::pair<int, int>> edges;
    for (const auto& t : mesh.tets) {
      body->appendTetra(t[0], t[1], t[2], t[3]);
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) edges.emplace(std::min(t[a], t[b]), std::max(t[a], t[b]));
    }
    for (const auto& [a, b] : edges) body->appendLink(a, b);
    btSoftBodyHelpers::generateBoundaryFaces(body.get());
    body->initializeDmInverse();
    // Per-tet scratch (deformation gradients) sized like the tets, as research/bullet_anchor.md
    // §6 does; Bullet's TetraScratch leaves its matrices uninitialised, which GCC flags.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    body->m_tetraScratches.resize(body->m_tetras.size());
    body->m_tetraScratchesTn.resize(body->m_tetras.size());
#pragma GCC diagnostic pop
    body->m_cfg.piterations = settings_.piterations;
    body->m_cfg.kDP = settings_.kdp;
    body->m_cfg.kDF = settings_.kdf;
    body->m_cfg.kVC = settings_.kvc;
    body->m_cfg.kKHR = settings_.kkhr;
    body->m_cfg.collisions = btSoftBody::fCollision::SDF_RS | btSoftBody::fCollision::VF_SS;
    body->getCollisionShape()->setMargin(settings_.margin);
    body->setVolumeMass(1.0f);
    for (int p : pins) body->setMass(p, 0.0f);
    body->m_cfg.kMT = settings_.kmt;
    body->setPose(true, settings_.kmt > 0.0f);
    world_->addSoftBody(body.get());
    return body;
  }

  void Step() {
    world_->stepSimulation(static_cast<btScalar>(settings_.dt), 0, static_cast<btScalar>(settings_.dt));
    world_->getWorldInfo().m_sparsesdf.GarbageCollect();
  }

  BulletSceneSpec spec_;
  BulletSettings settings_;
  btSoftBodyRigidBodyCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_{&configuration_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  std::unique_ptr<btSoftRigidDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::unique_ptr<btRigidBody> anchor_;
  std::unique_ptr<btSoftBody> cube_, slab_;
  std::vector<double> cube_rest_, slab_rest_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
};

}  // namespace pliant::bench
