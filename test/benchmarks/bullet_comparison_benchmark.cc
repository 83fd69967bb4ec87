// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Our deformation cost (DeformationCostModel::EvaluateState, Phillips-Grafflin 2017 Eq. 3.1)
/// against a Bullet 3.24 soft-body simulation of the same cube and wall (thesis §3.3.4–3.3.5):
/// per-assessment time side by side, and Spearman's rank correlation of the two answers along
/// paths through the wall. Scene: data/scenarios/cube_wall.cfg (test::CubeWall); Bullet set-up:
/// research/bullet_anchor.md §1. Prints tables; `--help` lists the options.
///
/// Mapping: Bullet length = world metres × 10 (one Bullet unit = the 0.1 m cube edge, as in the
/// anchor), same axes. The anchor's wall normal +x becomes our +z (the cube_wall wall spans
/// z ∈ [0.22, 0.26) m), so the towing cross sits on the cube's −z (back) face.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/deform/calibration.h>
#include <pliant/deform/internal/state_cost_kernel.h>
#include <pliant/io/scenario.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/app/scenario_problem.h>

#include "bullet_soft_cube.h"
#include "paired_timer.h"
#include "support/rank_correlation.h"
#include "support/test_scenes.h"

namespace pliant::bench {
namespace {

constexpr double kUnitsPerMetre = 10.0;  // Bullet unit = cube edge = 0.1 m

struct Options {
  int poses = 200;           // timed press poses
  int warmup = 10;           // untimed press poses first
  int repeats = 500;         // EvaluateState calls per pose (ours is ~µs; Bullet ~ms)
  double path_step = 0.005;  // m between states of the straight hole-A paths
  bool plan = true;          // add a seeded BiTRRT path (hard case)
  double plan_time = 10.0;   // s
  unsigned seed = 1;
  std::string scenario = PLIANT_CUBE_WALL_CFG;
  std::string csv;  // per-state rows of the paths, if set
  BulletSettings bullet;  // solver and material (--piterations, --kvc, --kmt)
  int hexes = 4;          // soft cube hexes per edge (6 tets each)
};

/// One side of the comparison: Bullet scene factory and our two point bodies.
struct Case {
  std::string name;                          // "hard" / "soft"
  deform::DeformationCostModel ours125;      // cube_wall.cfg body: 5³ points, 2 cm
  deform::DeformationCostModel ours1000;     // the thesis' 1000-voxel cube: 10³ points, 1 cm
};

// ---- our side ---------------------------------------------------------------------------

/// The cube_wall environment with every wall voxel replaced by `material` (ids kept).
std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> WallOf(const test::TestScene& scene,
                                                                  const deform::DeformationVoxel& material) {
  auto env = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(*scene.environment);
  for (std::int64_t i = 0; i < env->num_cells(); ++i)
    if ((*env)[i].object_id == 1) (*env)[i] = {material.deformability, material.sensitivity, 1};
  return env;
}

/// 10×10×10 points 1 cm apart (±4.5 cm), shell D 0.5 S 1, central 2×2×2 rigid D 0 S 2.
std::shared_ptr<deform::PointBody> ThousandPointCube() {
  std::vector<Eigen::Vector3d> p;
  std::vector<deform::DeformationVoxel> m;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        p.emplace_back(0.01 * (i - 4.5), 0.01 * (j - 4.5), 0.01 * (k - 4.5));
        const bool core = i >= 4 && i <= 5 && j >= 4 && j <= 5 && k >= 4 && k <= 5;
        m.push_back(core ? deform::DeformationVoxel{0.0f, 2.0f, 0} : deform::DeformationVoxel{0.5f, 1.0f, 0});
      }
  return std::make_shared<deform::PointBody>(p, m);
}

Case MakeCase(const std::string& name) {
  const test::TestScene scene = test::CubeWall(false);
  const auto env = name == "hard" ? WallOf(scene, test::Rigid(1)) : WallOf(scene, test::Soft(1));
  deform::DeformationCostModelParams params;
  params.out_of_bounds = deform::OutOfBoundsPolicy::kInfeasible;  // as cube_wall.cfg
  return Case{name, deform::DeformationCostModel(env, scene.body, params),
              deform::DeformationCostModel(env, ThousandPointCube(), params)};
}

/// Our cost at X (metres); nullopt if infeasible.
std::optional<double> OurCost(const deform::DeformationCostModel& model, const Eigen::Isometry3d& X) {
  const deform::StateCost c = model.EvaluateState(X);
  return c.feasible ? std::optional<double>(c.cost) : std::nullopt;
}

/// Mean thread-CPU ns of one state evaluation at X over `repeats` calls, on the kernel path
/// EvaluateState takes on this CPU (kBest: AVX2 where the CPU has it) or on a forced one.
double TimeOurs(const deform::DeformationCostModel& model, const Eigen::Isometry3d& X, int repeats,
                deform::internal::StateKernelPath path = deform::internal::StateKernelPath::kBest) {
  const double t0 = ThreadCpuNanoseconds();
  for (int r = 0; r < repeats; ++r) {
    const deform::StateCost c = path == deform::internal::StateKernelPath::kBest
                                    ? model.EvaluateState(X)
                                    : deform::internal::EvaluateStateKernel(model, X, path);
    benchmark::DoNotOptimize(c);
  }
  return (ThreadCpuNanoseconds() - t0) / repeats;
}

// ---- Bullet side ------------------------------------------------------------------------

Eigen::Isometry3d ToBullet(const Eigen::Isometry3d& X_m) {
  Eigen::Isometry3d X = X_m;
  X.translation() *= kUnitsPerMetre;
  return X;
}

/// n×n×n hexes of a unit cube centred on B, 6 tets each (n = 4: 125 nodes, 384 tets).
TetMesh CubeMesh(int hexes) {
  const std::vector<double> b = Breakpoints(-0.5, 0.5, hexes);
  return MakeKuhnLattice({b, b, b}, [](int, int, int) { return true; });
}

/// The back-face cross: nodes at (0, 0), (±¼, 0), (0, ±¼) of the −z face.
std::vector<int> AnchorNodes(const TetMesh& cube) {
  std::vector<int> ids;
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.25, 0), Eigen::Vector2d(-0.25, 0),
                                   Eigen::Vector2d(0, 0.25), Eigen::Vector2d(0, -0.25)}) {
    const Eigen::Vector3d target(xy.x(), xy.y(), -0.5);
    int best = 0;
    for (int n = 1; n < static_cast<int>(cube.nodes.size()); ++n)
      if ((cube.nodes[n] - target).norm() < (cube.nodes[best] - target).norm()) best = n;
    ids.push_back(best);
  }
  return ids;
}

/// The cube_wall wall (z ∈ [2.2, 2.6] units, holes A and B) as 7 overlapping static boxes:
/// overlapping, so few box faces lie inside the wall where they could push a node the wrong way.
std::vector<StaticBox> WallBoxes() {
  const double z0 = 2.2, z1 = 2.6, ax0 = 1.3, ax1 = 1.9, ay0 = 2.1, ay1 = 2.7;  // hole A
  const double bx0 = 2.8375, bx1 = 3.9625, by0 = 1.8375, by1 = 2.9625;          // hole B
  auto box = [&](double x0, double x1, double y0, double y1) {
    return StaticBox{Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)};
  };
  return {box(0, ax0, 0, 4.8),   box(ax1, bx0, 0, 4.8),  box(0, bx0, 0, ay0),   box(0, bx0, ay1, 4.8),
          box(bx0, 4.8, 0, by0), box(bx0, 4.8, by1, 4.8), box(bx1, 4.8, 0, 4.8)};
}

/// A soft patch of the wall (hexes of 0.3 × 0.3 × 0.2 units, lateral border pinned).
/// `around_hole_a`: x ∈ [0.4, 2.8], y ∈ [1.2, 3.6] with hole A cut out (720 tets); else the
/// solid patch x ∈ [0.9, 3.9], y ∈ [0, 1.8] where the press poses are (720 tets).
void SoftPatch(bool around_hole_a, BulletSceneSpec* spec) {
  const std::vector<double> xs = around_hole_a ? Breakpoints(0.4, 2.8, 8) : Breakpoints(0.9, 3.9, 10);
  const std::vector<double> ys = around_hole_a ? Breakpoints(1.2, 3.6, 8) : Breakpoints(0.0, 1.8, 6);
  spec->slab = MakeKuhnLattice({xs, ys, Breakpoints(2.2, 2.6, 2)}, [around_hole_a](int i, int j, int) {
    return !(around_hole_a && (i == 3 || i == 4) && (j == 3 || j == 4));
  });
  for (int n = 0; n < static_cast<int>(spec->slab.nodes.size()); ++n) {
    const Eigen::Vector3d& x = spec->slab.nodes[n];
    auto on = [](double v, double a) { return std::abs(v - a) < 1e-9; };
    if (on(x.x(), xs.front()) || on(x.x(), xs.back()) || on(x.y(), ys.front()) || on(x.y(), ys.back()))
      spec->slab_pins.push_back(n);
  }
}

/// The scene of one case, the cube starting at X_start (metres).
std::unique_ptr<BulletSoftScene> MakeBulletScene(const Options& o, const std::string& name, bool around_hole_a,
                                                 const Eigen::Isometry3d& X_start) {
  BulletSceneSpec spec;
  spec.cube_B = CubeMesh(o.hexes);
  spec.anchor_nodes = AnchorNodes(spec.cube_B);
  spec.X_start = ToBullet(X_start);
  if (name == "hard") spec.rigid_boxes = WallBoxes();
  else SoftPatch(around_hole_a, &spec);
  return std::make_unique<BulletSoftScene>(std::move(spec), o.bullet);
}

// ---- pose sets --------------------------------------------------------------------------

Eigen::Isometry3d At(double x, double y, double z, double yaw = 0.0) {
  return test::At(Eigen::Vector3d(x, y, z), Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

/// research/bullet_anchor.md §1 poses mapped onto solid wall: overlap f_k = 2–30 % of the edge
/// into the wall (+z), sliding ±4 cm in x and ±1.5 cm in y (the anchor's ±3 cm lateral amplitude
/// is halved to stay on the soft patch). Five press-in/press-out cycles.
std::vector<Eigen::Isometry3d> PressPoses(int n) {
  std::vector<Eigen::Isometry3d> poses;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < n; ++k) {
    const double f = 0.02 + 0.28 * (0.5 - 0.5 * std::cos(2 * pi * k / 40));
    poses.push_back(At(0.24 + 0.04 * std::sin(2 * pi * k / 120), 0.09 + 0.015 * std::sin(2 * pi * k / 60 + 0.7),
                       0.17 + 0.1 * f));
  }
  return poses;
}

/// A path: name, case restriction and poses (metres).
struct PathSpec {
  std::string name;
  bool soft_too = true;  // the soft patch covers hole A only
  std::vector<Eigen::Isometry3d> poses;
};

/// Straight lines from z 0.10 to 0.38 m through hole A (x 0.16, y 0.24): x offsets 0–2 cm,
/// and one with the cube turned 30° about z.
std::vector<PathSpec> HolePaths(double step) {
  std::vector<PathSpec> paths;
  auto line = [step](double dx, double yaw) {
    std::vector<Eigen::Isometry3d> poses;
    const int n = static_cast<int>(std::round((0.38 - 0.10) / step));
    for (int i = 0; i <= n; ++i) poses.push_back(At(0.16 + dx, 0.24, 0.10 + (0.38 - 0.10) * i / n, yaw));
    return poses;
  };
  for (const double dx : {0.0, 0.005, 0.01, 0.015, 0.02}) {
    char name[48];
    std::snprintf(name, sizeof(name), "hole A, dx %.1f cm", 100 * dx);
    paths.push_back({name, true, line(dx, 0.0)});
  }
  paths.push_back({"hole A, dx 0, yaw 30 deg", true, line(0.0, 3.14159265358979323846 / 6)});
  return paths;
}

/// A seeded og::BiTRRT solution on the cube_wall scenario, sampled at the grid resolution.
std::optional<PathSpec> PlannedPath(const Options& o) {
  ompl::RNG::setSeed(o.seed);  // before any OMPL RNG exists
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const io::Scenario scenario = io::LoadScenario(o.scenario);
  app::ProblemOptions options;
  options.planner_name = "bitrrt";
  const app::DeformationProblem problem = app::MakeDeformationProblem(scenario, options);
  problem.setup->setPlanner(ompl_bridge::PlannerRegistry::Default().Allocate("bitrrt", problem.setup->getSpaceInformation()));
  problem.setup->setup();
  if (!problem.setup->solve(o.plan_time) || !problem.setup->haveExactSolutionPath()) return std::nullopt;
  const ompl_bridge::PathReport report = app::EvaluatePath(problem, problem.setup->getSolutionPath());
  const std::vector<Eigen::Isometry3d> poses = problem.Poses(report.configurations);
  char name[64];
  std::snprintf(name, sizeof(name), "BiTRRT seed %u (%zu states)", o.seed, poses.size());
  return PathSpec{name, false, poses};
}

// ---- running ----------------------------------------------------------------------------

/// Per-assessment times of one pose sequence.
struct Timing {
  std::vector<double> bullet_ms, steps, ours125_ns, ours1000_ns, ours1000_lanes4_ns;
  int capped = 0, no_contact = 0;
  void Add(const Timing& t) {
    for (auto [a, b] : {std::pair{&bullet_ms, &t.bullet_ms}, {&steps, &t.steps}, {&ours125_ns, &t.ours125_ns},
                        {&ours1000_ns, &t.ours1000_ns}, {&ours1000_lanes4_ns, &t.ours1000_lanes4_ns}})
      a->insert(a->end(), b->begin(), b->end());
    capped += t.capped;
    no_contact += t.no_contact;
  }
};

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// One assessment per pose on both sides (interleaved), recording times and answers.
struct Sample {
  SettleResult bullet;
  std::optional<double> ours125, ours1000;
};

Sample Assess(BulletSoftScene* scene, const Case& c, const Eigen::Isometry3d& X, int repeats, Timing* timing) {
  Sample s;
  const double t0 = ThreadCpuNanoseconds();
  s.bullet = scene->MoveAndSettle(ToBullet(X));
  const double bullet_ns = ThreadCpuNanoseconds() - t0;
  s.ours125 = OurCost(c.ours125, X);
  s.ours1000 = OurCost(c.ours1000, X);
  if (timing != nullptr) {
    timing->bullet_ms.push_back(1e-6 * bullet_ns);
    timing->steps.push_back(s.bullet.steps);
    timing->ours125_ns.push_back(TimeOurs(c.ours125, X, repeats));
    timing->ours1000_ns.push_back(TimeOurs(c.ours1000, X, repeats));
    timing->ours1000_lanes4_ns.push_back(TimeOurs(c.ours1000, X, repeats, deform::internal::StateKernelPath::kLanes4));
    timing->capped += s.bullet.capped ? 1 : 0;
    const bool touching = c.name == "hard" ? s.bullet.rigid_contacts > 0 : s.bullet.soft_contacts > 0;
    timing->no_contact += touching ? 0 : 1;
  }
  return s;
}

/// The headline is the thesis' 1000-point cube on both kernel paths (EvaluateState's, AVX2 on
/// a CPU that has it, and the 4-lane SSE2 path every x86-64 has); the 125-point body follows.
void PrintTiming(const std::string& label, const Timing& t) {
  std::vector<double> r1000, r1000_lanes4, r125;
  for (std::size_t i = 0; i < t.bullet_ms.size(); ++i) {
    r1000.push_back(1e6 * t.bullet_ms[i] / t.ours1000_ns[i]);
    r1000_lanes4.push_back(1e6 * t.bullet_ms[i] / t.ours1000_lanes4_ns[i]);
    r125.push_back(1e6 * t.bullet_ms[i] / t.ours125_ns[i]);
  }
  const double ms = Mean(t.bullet_ms), steps = Mean(t.steps);
  std::printf("%-22s %5zu %8.3f %8.3f %7.1f %5.0f %8.4f %4d %4d | %7.0f %7.0f %7.0f | %7.0f %7.0f %7.0f %7.0f | %7.0f\n",
              label.c_str(), t.bullet_ms.size(), ms, Median(t.bullet_ms), steps, Median(t.steps), ms / steps,
              t.capped, t.no_contact, Mean(t.ours1000_ns), Mean(t.ours1000_lanes4_ns), Mean(t.ours125_ns),
              1e6 * ms / Mean(t.ours1000_ns), Median(r1000), 1e6 * ms / Mean(t.ours1000_lanes4_ns),
              Median(r1000_lanes4), 1e6 * ms / Mean(t.ours125_ns));
}

std::string Rho(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2) return "   n/a";
  const std::optional<double> r = test::SpearmanRankCorrelation(a, b);
  char s[16];
  std::snprintf(s, sizeof(s), "%6.3f", r.value_or(std::nan("")));
  return r ? s : "   n/a";
}

/// Paired answers (ours 125, ours 1000, Bullet) of a set of states.
struct Series {
  std::vector<double> ours125, ours1000, bullet;
  void Add(const Series& a) {
    ours125.insert(ours125.end(), a.ours125.begin(), a.ours125.end());
    ours1000.insert(ours1000.end(), a.ours1000.begin(), a.ours1000.end());
    bullet.insert(bullet.end(), a.bullet.begin(), a.bullet.end());
  }
};

/// The single factor that turns our state cost into Bullet's deformed volume in m³ (the
/// thesis' "Calib. cost (m³)", §3.3.5): deform::Calibrate's mean ratio over the press poses
/// where both are non-zero. Bullet's D is in units³ of 0.1 m.
void PrintCalibration(const std::string& name, const Series& press) {
  for (const auto& [body, ours] : {std::pair{"125 pts", &press.ours125}, std::pair{"1000 pts", &press.ours1000}}) {
    std::vector<deform::CalibrationSample> samples;
    for (std::size_t i = 0; i < ours->size(); ++i)
      samples.push_back({"press", "1", static_cast<std::int64_t>(i), (*ours)[i],
                         press.bullet[i] / (kUnitsPerMetre * kUnitsPerMetre * kUnitsPerMetre)});
    deform::CalibrationResult r;
    try {
      r = deform::Calibrate(samples, deform::CalibrationParams{});
    } catch (const std::invalid_argument& e) {
      std::printf("  %-5s %-8s no factor: %s\n", name.c_str(), body, e.what());
      continue;
    }
    std::printf("  %-5s %-8s factor %.4g m^3 per cost unit (median ratio %.4g, least squares %.4g, R^2 %s)\n",
                name.c_str(), body, r.factor, r.median_factor, r.least_squares_scale,
                r.r_squared ? std::to_string(*r.r_squared).c_str() : "n/a");
  }
}

/// Spearman inputs of one path or of a pool of paths: all feasible states, and the entry part
/// (body origin not past the wall's mid-plane z = 0.24 m, i.e. while the cube is pushed in).
struct Answers {
  Series all, entry;
  int infeasible = 0;
  int inverted_at_end = 0;  // Bullet cube tets inverted after the last state
  void Add(const Answers& a) {
    all.Add(a.all);
    entry.Add(a.entry);
    infeasible += a.infeasible;
    inverted_at_end = std::max(inverted_at_end, a.inverted_at_end);
  }
  void Push(const Sample& x, bool is_entry) {
    if (!x.ours125 || !x.ours1000) {
      ++infeasible;  // rigid–rigid in our model: no cost to rank
      return;
    }
    for (Series* series : {&all, &entry}) {
      if (series == &entry && !is_entry) continue;
      series->ours125.push_back(*x.ours125);
      series->ours1000.push_back(*x.ours1000);
      series->bullet.push_back(x.bullet.total());
    }
    inverted_at_end = x.bullet.inverted_tets;
  }
};

void PrintAnswers(const std::string& label, const Answers& a) {
  const std::vector<double>& d = a.all.bullet;
  std::printf("  %-30s %4zu %3d  %s  %s | %4zu  %s  %s | %6.3f %4d\n", label.c_str(), d.size(), a.infeasible,
              Rho(a.all.ours125, d).c_str(), Rho(a.all.ours1000, d).c_str(), a.entry.bullet.size(),
              Rho(a.entry.ours125, a.entry.bullet).c_str(), Rho(a.entry.ours1000, a.entry.bullet).c_str(),
              d.empty() ? 0.0 : *std::max_element(d.begin(), d.end()), a.inverted_at_end);
}

int Run(const Options& o) {
  std::printf("Bullet %d.%02d (btScalar %zu bytes); cube 5x5x5 and 10x10x10 points vs a %d^3-hex soft cube; "
              "piterations %d, kVC %g, kMT %g\n",
              btGetVersion() / 100, btGetVersion() % 100, sizeof(btScalar), o.hexes, o.bullet.piterations,
              o.bullet.kvc, o.bullet.kmt);
  const std::vector<Eigen::Isometry3d> press = PressPoses(o.warmup + o.poses);
  std::vector<PathSpec> paths = HolePaths(o.path_step);
  if (o.plan) {
    const std::optional<PathSpec> planned = PlannedPath(o);
    if (planned) paths.push_back(*planned);
    else std::printf("BiTRRT found no exact path in %.1f s; planned path skipped\n", o.plan_time);
  }
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    PLIANT_THROW_UNLESS(csv.good(), "--csv: cannot write " << o.csv);
    csv << "case,path,i,x,y,z,ours125,ours1000,bullet_cube,bullet_slab,steps,inverted\n";
  }
  std::vector<std::pair<std::string, Timing>> timings;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, Answers>>>> answers;
  for (const std::string name : {"hard", "soft"}) {
    const Case c = MakeCase(name);
    // Press poses: start 2 cm (0.2 edge) in front of the wall, approach untimed.
    Eigen::Isometry3d X_start = press.front();
    X_start.translation().z() = 0.15;
    std::unique_ptr<BulletSoftScene> scene = MakeBulletScene(o, name, false, X_start);
    if (name == "hard") {
      const auto n = scene->cube_size();
      std::printf("Bullet cube: %d nodes, %d tets, %d links, %d faces; soft patches %d tets\n", n[0], n[1], n[2],
                  n[3], MakeBulletScene(o, "soft", false, X_start)->slab_tets());
    }
    Timing press_timing, path_timing;
    Answers press_answers;
    for (int k = 0; k < static_cast<int>(press.size()); ++k) {
      const Sample x = Assess(scene.get(), c, press[k], o.repeats, k < o.warmup ? nullptr : &press_timing);
      if (k >= o.warmup) press_answers.Push(x, true);
    }
    std::vector<std::pair<std::string, Answers>> per_path = {{"press poses (solid wall)", press_answers}};
    Answers pooled;
    for (const PathSpec& path : paths) {
      if (name == "soft" && !path.soft_too) continue;
      std::unique_ptr<BulletSoftScene> s = MakeBulletScene(o, name, true, path.poses.front());
      Answers a;
      for (std::size_t i = 0; i < path.poses.size(); ++i) {
        const Sample x = Assess(s.get(), c, path.poses[i], o.repeats / 10, &path_timing);
        if (csv.is_open()) {
          const Eigen::Vector3d p = path.poses[i].translation();
          csv << name << ",\"" << path.name << "\"," << i << ',' << p.x() << ',' << p.y() << ',' << p.z() << ','
              << x.ours125.value_or(-1) << ',' << x.ours1000.value_or(-1) << ',' << x.bullet.cube_deformation << ','
              << x.bullet.slab_deformation << ',' << x.bullet.steps << ',' << x.bullet.inverted_tets << '\n';
        }
        a.Push(x, path.poses[i].translation().z() <= 0.24);
      }
      pooled.Add(a);
      per_path.emplace_back(path.name, a);
    }
    per_path.emplace_back("paths pooled", pooled);
    answers.emplace_back(name, per_path);
    timings.emplace_back(name + ", press poses", press_timing);
    timings.emplace_back(name + ", paths", path_timing);
  }

  std::printf("\n== per-assessment time (thread CPU). Bullet: tow 4+ steps from the previous pose, then step until\n"
              "   the windowed deformation settles; ours: one EvaluateState at the pose ==\n");
  std::printf("%-22s %5s %8s %8s %7s %5s %8s %4s %4s | %7s %7s %7s | %7s %7s %7s %7s | %7s\n", "case, poses", "n",
              "B mean", "B med", "steps", "med", "ms/step", "cap", "free", "ns 1k", "ns 1k", "ns 125", "B/1k", "med",
              "B/1k", "med", "B/125");
  std::printf("%-22s %5s %8s %8s %7s %5s %8s %4s %4s | %7s %7s %7s | %7s %7s %7s %7s | %7s\n", "", "", "ms", "ms", "",
              "", "", "", "", "best", "4-lane", "best", "best", "best", "4-lane", "4-lane", "best");
  for (const auto& [label, t] : timings) PrintTiming(label, t);
  std::printf("(B/x = mean Bullet / mean ours; med = median over poses of the per-pose ratio; best = the path\n"
              " EvaluateState takes here (%s), 4-lane = the SSE2 path forced; cap = settle cap hit; free = poses\n"
              " where Bullet reports no cube contact)\n",
              deform::internal::StateKernelPathAvailable(deform::internal::StateKernelPath::kAvx2) ? "AVX2" : "4-lane");

  std::printf("\n== calibration: Bullet's deformed volume ~ factor x our state cost, press poses ==\n");
  for (const auto& [name, per_path] : answers) PrintCalibration(name, per_path.front().second.all);

  std::printf("\n== Spearman rank correlation, our state cost vs Bullet deformation (cube + slab, sum |V - V0|) ==\n");
  for (const auto& [name, per_path] : answers) {
    std::printf("%s:\n  %-30s %4s %3s  %6s  %6s | %4s  %6s  %6s | %6s %4s\n", name.c_str(), "states", "n", "inf",
                "rho125", "rho1k", "nIn", "in125", "in1k", "D max", "inv");
    for (const auto& [label, a] : per_path) PrintAnswers(label, a);
  }
  std::printf("(rho = over all feasible states; in = entry part only, body origin z <= 0.24 m; inf = states our\n"
              " model calls infeasible, left out; inv = Bullet cube tets inverted after the last state)\n");
  return 0;
}

/// `--key=value` options. @throws std::invalid_argument for unknown keys or bad values.
Options ParseOptions(int argc, char** argv, bool* help) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::size_t eq = arg.find('=');
    const std::string key = arg.substr(0, eq), value = eq == std::string::npos ? "" : arg.substr(eq + 1);
    auto number = [&](double lo) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      PLIANT_THROW_UNLESS(used == value.size() && used > 0 && v >= lo, key << ": bad value '" << value << "'");
      return v;
    };
    if (key == "--help") *help = true;
    else if (key == "--poses") o.poses = static_cast<int>(number(1));
    else if (key == "--warmup") o.warmup = static_cast<int>(number(0));
    else if (key == "--repeats") o.repeats = static_cast<int>(number(10));
    else if (key == "--path-step") o.path_step = number(1e-4);
    else if (key == "--plan-time") o.plan_time = number(0.01);
    else if (key == "--seed") o.seed = static_cast<unsigned>(number(0));
    else if (key == "--no-plan") o.plan = false;
    else if (key == "--scenario") o.scenario = value;
    else if (key == "--csv") o.csv = value;
    else if (key == "--piterations") o.bullet.piterations = static_cast<int>(number(1));
    else if (key == "--kvc") o.bullet.kvc = static_cast<float>(number(0));
    else if (key == "--kmt") o.bullet.kmt = static_cast<float>(number(0));
    else if (key == "--hexes") o.hexes = static_cast<int>(number(1));
    else PLIANT_THROW_UNLESS(false, "unknown option '" << arg << "' (see --help)");
  }
  return o;
}

}  // namespace
}  // namespace pliant::bench

int main(int argc, char** argv) {
  try {
    bool help = false;
    const pliant::bench::Options o = pliant::bench::ParseOptions(argc, argv, &help);
    if (help) {
      std::printf("options: --poses=200 --warmup=10 --repeats=500 --path-step=0.005 --plan-time=10 --seed=1\n"
                  "         --no-plan --scenario=<cube_wall.cfg> --csv=<per-state rows of the paths>\n"
                  "         Bullet: --piterations=2 --kvc=20 --kmt=0 (pose matching, 0 = off) --hexes=4\n");
      return 0;
    }
    return pliant::bench::Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bullet_comparison_benchmark: %s\n", e.what());
    return 1;
  }
}
