// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of gradient_trrt_planner.h: the OMPL space adapter of the core and the planner.
#include <pliant/ompl_bridge/gradient_trrt_planner.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The core's Space concept over an OMPL SpaceInformation and the cost-model seam
/// (planning/gradient_trrt.h). States are shared handles to OMPL states, freed by the space
/// information when the last handle goes; tangents are the cost model's.
struct OmplCostSpace {
  using State = std::shared_ptr<ob::State>;
  using Tangent = Eigen::VectorXd;

  ob::SpaceInformationPtr si;
  StateCostModel cost;
  ob::StateSamplerPtr sampler;
  ob::OptimizationObjectivePtr objective;
  const ob::Goal* goal = nullptr;                       // set by every solve()
  const ob::GoalSampleableRegion* goal_region = nullptr;  // null if the goal cannot be sampled

  State New() const {
    ob::SpaceInformationPtr owner = si;
    return State(si->allocState(), [owner](ob::State* s) { owner->freeState(s); });
  }
  State Copy(const ob::State* s) const {
    State out = New();
    si->copyState(out.get(), s);
    return out;
  }

  State SampleUniform(core::Rng&) {
    State s = New();
    sampler->sampleUniform(s.get());
    return s;
  }
  std::optional<State> SampleGoal(core::Rng&) {
    if (goal_region == nullptr || !goal_region->canSample()) return std::nullopt;
    State s = New();
    goal_region->sampleGoal(s.get());
    return s;
  }
  double Distance(const State& a, const State& b) const { return si->distance(a.get(), b.get()); }
  State Interpolate(const State& from, const State& to, double t) const {
    State s = New();
    si->getStateSpace()->interpolate(from.get(), to.get(), t, s.get());
    return s;
  }
  double StateCost(const State& s) const {
    if (!si->isValid(s.get())) return kInfinity;
    const double c = objective->stateCost(s.get()).value();
    return std::isnan(c) ? kInfinity : c;
  }
  /// Eq. 3.2 in the cost model's tangent space.
  Tangent CostGradient(const State& s) const { return cost.model().ComputeCostGradient(cost.Configuration(s.get())); }
  /// The cost model's q ⊕ step.
  State Retract(const State& s, const Tangent& step) const {
    State out = New();
    cost.map().FromConfiguration(cost.model().Integrate(cost.Configuration(s.get()), step), out.get());
    return out;
  }
  bool CheckMotion(const State& a, const State& b) const { return si->checkMotion(a.get(), b.get()); }
  double MotionCost(const State& a, const State& b) const {
    return objective->motionCost(a.get(), b.get()).value();
  }
  bool IsGoal(const State& s, double* distance) const { return goal->isSatisfied(s.get(), distance); }
};

/// OMPL's default nearest-neighbour structure for a planner (GNAT on metric spaces) behind the
/// core's OMPL-free interface.
class OmplNearestNeighbors final : public planning::NearestNeighborIndex<OmplCostSpace::State> {
 public:
  OmplNearestNeighbors(const ob::Planner* planner, ob::SpaceInformationPtr si)
      : nn_(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Entry>(planner)) {
    nn_->setDistanceFunction([si](const Entry& a, const Entry& b) { return si->distance(a.state, b.state); });
  }
  void Add(planning::NodeIndex index, const OmplCostSpace::State& state) override {
    nn_->add(Entry{index, state.get()});  // the tree keeps the state alive
  }
  planning::NodeIndex Nearest(const OmplCostSpace::State& query) const override {
    return nn_->nearest(Entry{planning::kNoParent, query.get()}).index;
  }
  void Clear() override { nn_->clear(); }
  std::size_t size() const override { return nn_->size(); }

 private:
  struct Entry {
    planning::NodeIndex index;
    const ob::State* state;
    bool operator==(const Entry& other) const { return index == other.index && state == other.state; }
    bool operator!=(const Entry& other) const { return !(*this == other); }
  };
  std::unique_ptr<ompl::NearestNeighbors<Entry>> nn_;
};

}  // namespace

struct GradientTrrtPlanner::Impl {
  using Core = planning::GradientTrrt<OmplCostSpace>;
  ompl::RNG ompl_rng;  // seeded from OMPL's process seed at construction
  core::Rng rng{static_cast<std::uint64_t>(ompl_rng.uniformInt(0, std::numeric_limits<int>::max()))};
  ob::OptimizationObjectivePtr objective;
  std::unique_ptr<Core> core;
  std::optional<planning::NodeIndex> goal_node;
};

GradientTrrtPlanner::GradientTrrtPlanner(const ob::SpaceInformationPtr& si, StateCostModel cost)
    : Planner(si, "GradientTRRT"), cost_(std::move(cost)), impl_(std::make_unique<Impl>()) {
  cost_.map().CheckCompatible(*si->getStateSpace());
  requested_.range = 0.0;  // auto
  requested_.expansion.frontier_threshold = 0.0;
  requested_.gradient_step = 0.0;
  specs_.approximateSolutions = true;
  specs_.directed = true;
  specs_.recognizedGoal = ob::GOAL_ANY;
  using P = GradientTrrtPlanner;
  declareParam<double>("range", this, &P::setRange, &P::getRange, "0.:1.:10000.");
  declareParam<double>("goal_bias", this, &P::setGoalBias, &P::getGoalBias, "0.:.05:1.");
  declareParam<double>("temp_change_factor", this, &P::setTempChangeFactor, &P::getTempChangeFactor, "0.:.1:1.");
  declareParam<double>("init_temperature", this, &P::setInitTemperature, &P::getInitTemperature, "0.:1.:10000.");
  declareParam<double>("frontier_threshold", this, &P::setFrontierThreshold, &P::getFrontierThreshold, "0.:.01:1.");
  declareParam<double>("frontier_node_ratio", this, &P::setFrontierNodeRatio, &P::getFrontierNodeRatio, "0.:.1:1.");
  declareParam<double>("cost_threshold", this, &P::setCostThreshold, &P::getCostThreshold, "0.:1.:10000.");
  declareParam<int>("gradient_steps", this, &P::setGradientSteps, &P::getGradientSteps, "0:1:100");
  declareParam<double>("gradient_step", this, &P::setGradientStep, &P::getGradientStep, "0.:.001:0.1");
  declareParam<bool>("reconnect_after_push", this, &P::setReconnectAfterPush, &P::getReconnectAfterPush, "0,1");
  declareParam<bool>("push_goal_extensions", this, &P::setPushGoalExtensions, &P::getPushGoalExtensions, "0,1");
  declareParam<std::string>("push", this, &P::setPush, &P::getPush, "rejected,every");
  declareParam<int>("max_failures", this, &P::setMaxFailures, &P::getMaxFailures, "0:1:100");
  addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(stats().iterations); });
  addPlannerProgressProperty("nodes INTEGER", [this] {
    const std::lock_guard<std::mutex> lock(stats_mutex_);
    return std::to_string(nodes_);
  });
  addPlannerProgressProperty("gradient pushes INTEGER", [this] { return std::to_string(stats().gradient_pushes); });
}

GradientTrrtPlanner::~GradientTrrtPlanner() = default;

void GradientTrrtPlanner::setPush(const std::string& push) {
  PLIANT_THROW_UNLESS(push == "rejected" || push == "every",
                      "GradientTrrtPlanner: push must be 'rejected' or 'every', got '" << push << "'");
  Update([&](Params& p) { p.push = push == "rejected" ? planning::GradientPush::kRejected : planning::GradientPush::kEvery; });
}

std::string GradientTrrtPlanner::getPush() const {
  return core_params().push == planning::GradientPush::kRejected ? "rejected" : "every";
}

ob::PlannerPtr GradientTrrtPlanner::Allocate(const ob::SpaceInformationPtr& si) {
  PLIANT_THROW_UNLESS(si != nullptr, "GradientTrrtPlanner: space information is null");
  const auto checker = std::dynamic_pointer_cast<const DeformationValidityChecker>(si->getStateValidityChecker());
  PLIANT_THROW_UNLESS(checker != nullptr,
                      "GradientTrrtPlanner: the state validity checker of the space information is not a "
                      "pliant::ompl_bridge::DeformationValidityChecker, so there is no cost model; "
                      "construct the planner with (si, StateCostModel) instead");
  return std::make_shared<GradientTrrtPlanner>(si, checker->cost());
}

// ---- parameters ------------------------------------------------------------------------------
planning::GradientTrrtParams GradientTrrtPlanner::ResolveParams(const planning::GradientTrrtParams& requested,
                                                                double extent) const {
  planning::GradientTrrtParams p = requested;
  auto non_negative = [](double value, const char* name) {
    PLIANT_THROW_UNLESS(std::isfinite(value) && value >= 0.0,
                        "GradientTrrtPlanner: " << name << " must be finite and >= 0 (0 = auto), got " << value);
  };
  non_negative(p.range, "range");
  non_negative(p.expansion.frontier_threshold, "frontier_threshold");
  non_negative(p.gradient_step, "gradient_step");
  PLIANT_THROW_UNLESS(!std::isnan(p.transition.cost_threshold), "GradientTrrtPlanner: cost_threshold must not be NaN");
  if (p.range == 0.0) p.range = kAutoRangeFraction * extent;
  if (p.expansion.frontier_threshold == 0.0) p.expansion.frontier_threshold = kAutoFrontierFraction * extent;
  if (p.gradient_step == 0.0) p.gradient_step = kAutoGradientStepCells * cost_.model().resolution();
  try {
    planning::Validate(p);
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(std::string("GradientTrrtPlanner: ") + e.what());
  }
  return p;
}

planning::GradientTrrtStats GradientTrrtPlanner::stats() const {
  const std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

void GradientTrrtPlanner::PublishStats(const planning::GradientTrrtStats& stats, std::size_t nodes) {
  const std::lock_guard<std::mutex> lock(stats_mutex_);
  stats_ = stats;
  nodes_ = nodes;
}

// ---- planner ---------------------------------------------------------------------------------
void GradientTrrtPlanner::setup() {
  Planner::setup();
  resolved_ = ResolveParams(requested_, si_->getMaximumExtent());
  if (pdef_ && pdef_->hasOptimizationObjective()) {
    impl_->objective = pdef_->getOptimizationObjective();
  } else {
    OMPL_INFORM("%s: no optimization objective specified; using DeformationWorkObjective", getName().c_str());
    impl_->objective = std::make_shared<DeformationWorkObjective>(si_, cost_);
  }
  InvalidateCore();
}

void GradientTrrtPlanner::InvalidateCore() {
  impl_->core.reset();
  impl_->goal_node.reset();
}

void GradientTrrtPlanner::ResetCore() {
  OmplCostSpace space{si_, cost_, si_->allocStateSampler(), impl_->objective};
  impl_->core = std::make_unique<Impl::Core>(std::move(space), *resolved_, std::make_unique<OmplNearestNeighbors>(this, si_));
  impl_->goal_node.reset();
}

ob::PlannerStatus GradientTrrtPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (!resolved_) setup();  // a setter after setup() asks for a new resolution
  if (!impl_->core) {
    ResetCore();
    pis_.restart();  // a fresh tree takes every start again
  }
  Impl::Core& core = *impl_->core;
  OmplCostSpace& space = core.space();
  space.goal = pdef_->getGoal().get();
  space.goal_region = dynamic_cast<const ob::GoalSampleableRegion*>(space.goal);
  while (const ob::State* start = pis_.nextStart()) core.AddStart(space.Copy(start));
  if (core.tree().empty()) {
    OMPL_ERROR("%s: there are no valid initial states", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  OMPL_INFORM("%s: starting planning with %zu states already in the tree", getName().c_str(), core.tree().size());

  core.ForgetSolution();
  const planning::GradientTrrtResult<OmplCostSpace::State> result = core.Grow(
      [&] {
        PublishStats(core.stats(), core.tree().size());
        return static_cast<bool>(ptc);
      },
      impl_->rng);
  PublishStats(result.stats, result.nodes);
  OMPL_INFORM("%s: created %zu states (%lld iterations, %lld gradient pushes, %lld to zero cost)", getName().c_str(),
              result.nodes, result.stats.iterations, result.stats.gradient_pushes, result.stats.pushes_to_zero_cost);

  // Like og::TRRT, an approximate answer is a path to a node other than a start.
  if (result.path.empty() || (!result.solved && result.path.size() < 2)) return ob::PlannerStatus::TIMEOUT;
  impl_->goal_node = result.last_node;
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (const OmplCostSpace::State& s : result.path) path->append(s.get());
  pdef_->addSolutionPath(path, !result.solved, result.solved ? 0.0 : result.goal_distance, getName());
  return ob::PlannerStatus(true, !result.solved);
}

void GradientTrrtPlanner::clear() {
  Planner::clear();
  if (impl_->core) impl_->core->Clear();
  impl_->goal_node.reset();
  PublishStats({}, 0);
}

void GradientTrrtPlanner::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  if (!impl_->core) return;
  const auto& nodes = impl_->core->tree().nodes();
  if (impl_->goal_node && *impl_->goal_node < nodes.size())
    data.addGoalVertex(ob::PlannerDataVertex(nodes[*impl_->goal_node].state.get()));
  for (const auto& node : nodes) {
    if (node.parent == planning::kNoParent) {
      data.addStartVertex(ob::PlannerDataVertex(node.state.get()));
    } else {
      data.addEdge(ob::PlannerDataVertex(nodes[node.parent].state.get()), ob::PlannerDataVertex(node.state.get()));
    }
  }
}

}  // namespace pliant::ompl_bridge
