// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of planner_registry.h.
#include <pliant/ompl_bridge/planner_registry.h>

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/TRRT.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

class PlannerRegistryTest : public ::testing::Test {
 protected:
  PlannerRegistryTest() : p_(testing::MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3)) {}
  std::unique_ptr<testing::Problem> p_;
  PlannerRegistry registry_ = PlannerRegistry::Default();
};

TEST_F(PlannerRegistryTest, DefaultHasTheStockPlannersAndAllocatesThem) {
  for (const char* name : {"trrt", "bitrrt", "lbtrrt", "rrtstar", "informedrrtstar", "prmstar", "prm", "lazyprmstar",
                           "rrtconnect", "rrt", "est", "kpiece", "bkpiece", "sbl", "fmt", "bitstar", "prrt",
                           "cforest"}) {
    EXPECT_TRUE(registry_.Contains(name)) << name;
  }
  const std::vector<std::string> names = registry_.Names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const std::string& name : names) {
    const ob::PlannerPtr planner = registry_.Allocate(name, p_->si);
    ASSERT_NE(planner, nullptr) << name;
    EXPECT_EQ(planner->getSpaceInformation(), p_->si) << name;
  }
  EXPECT_NE(dynamic_cast<og::TRRT*>(registry_.Allocate(" TRRT ", p_->si).get()), nullptr);  // any case, trimmed
}

TEST_F(PlannerRegistryTest, UnknownPlannerListsKnownNames) {
  const std::string m = MessageOf([&] { registry_.Allocate("rrtstart", p_->si); });
  EXPECT_NE(m.find("unknown planner 'rrtstart'"), std::string::npos) << m;
  EXPECT_NE(m.find("rrtstar"), std::string::npos) << m;
  EXPECT_NE(m.find("trrt"), std::string::npos) << m;
}

TEST_F(PlannerRegistryTest, UnknownParameterListsThePlannersParameters) {
  // MoveIt's stale T-RRT key (research/ompl.md §4.1): OMPL would skip it silently.
  const std::string m = MessageOf([&] { registry_.Allocate("trrt", p_->si, {{"max_states_failed", "10"}}); });
  EXPECT_NE(m.find("'trrt' has no parameter 'max_states_failed'"), std::string::npos) << m;
  EXPECT_NE(m.find("temp_change_factor"), std::string::npos) << m;
  EXPECT_NE(m.find("frontier_threshold"), std::string::npos) << m;
}

// OMPL.app's "aps" (AnytimePathShortening): its planner list is checked (OMPL 1.5.2 would log an
// unknown name and crash on its parameters) and reads back its own getter's spelling.
TEST_F(PlannerRegistryTest, AnytimePathShorteningChecksItsPlannerList) {
  for (const char* bad : {"RRTConnect,Nope", "Nope[range=1]", "RRTConnect[range]", "RRT[range=1"})
    EXPECT_THROW(registry_.Allocate("aps", p_->si, {{"planners", bad}}), std::invalid_argument) << bad;
  const ob::PlannerPtr aps = registry_.Allocate("aps", p_->si, {{"planners", "RRTConnect[range=0.5],LBKPIECE1"}});
  std::string list;
  ASSERT_TRUE(aps->params().getParam("planners", list));
  EXPECT_EQ(list.rfind("RRTConnect[", 0), 0u) << list;
  EXPECT_NE(list.find("range=0.5"), std::string::npos) << list;
  EXPECT_NE(list.find(",LBKPIECE1"), std::string::npos) << list;
  EXPECT_NO_THROW(registry_.Allocate("aps", p_->si, {{"planners", list}, {"num_planners", "2"}}));
}

TEST_F(PlannerRegistryTest, BadValueNamesPlannerKeyAndValue) {
  // ompl::stod throws std::runtime_error out of setParam for these.
  for (const char* bad : {"abc", "0.5x", "1e"}) {
    const std::string m = MessageOf([&] { registry_.Allocate("rrtstar", p_->si, {{"range", bad}}); });
    EXPECT_NE(m.find("'rrtstar' parameter 'range': invalid value '" + std::string(bad) + "'"), std::string::npos) << m;
  }
  const std::string m = MessageOf([&] { registry_.Allocate("rrtstar", p_->si, {{"use_k_nearest", ""}, {"range", "?"}}); });
  EXPECT_NE(m.find("'range'"), std::string::npos) << m;
}

TEST_F(PlannerRegistryTest, ValuesBelowOmplsSuggestedRangeAreRejected) {
  // OMPL's setters take a negative range or goal bias silently (as "auto" or as is).
  const std::pair<const char*, const char*> bad[] = {{"rrtstar", "range"}, {"rrt", "goal_bias"}, {"trrt", "range"}};
  for (const auto& entry : bad) {
    const std::string planner = entry.first, param = entry.second;  // (a lambda cannot capture a binding in C++17)
    const std::string m = MessageOf([&] { registry_.Allocate(planner, p_->si, {{param, "-1"}}); });
    EXPECT_NE(m.find("'" + std::string(planner) + "' parameter '" + param + "': invalid value '-1' (must be >= 0)"),
              std::string::npos)
        << m;
  }
  // The lower end itself (0 = OMPL's automatic range) and values past the suggested upper end
  // (OMPL.app scenes need ranges over 10000) are taken.
  const ompl::base::PlannerPtr planner = registry_.Allocate("rrtstar", p_->si, {{"range", "0"}});
  EXPECT_EQ(planner->params().getParam("range")->getValue(), "0");
  EXPECT_NO_THROW(registry_.Allocate("rrtstar", p_->si, {{"range", "20000"}}));
}

TEST_F(PlannerRegistryTest, InfinityAsOmplPrintsItIsAccepted) {
  // T-RRT reports cost_threshold as "inf", which OMPL's own parser rejects; the registry reads it
  // (and -inf) as ±1e308 so reported values can be given back.
  std::string reported;
  ASSERT_TRUE(registry_.Allocate("trrt", p_->si)->params().getParam("cost_threshold", reported));
  EXPECT_EQ(reported, "inf");
  const ob::PlannerPtr trrt = registry_.Allocate("trrt", p_->si, {{"cost_threshold", " INF "}});
  EXPECT_DOUBLE_EQ(dynamic_cast<og::TRRT&>(*trrt).getCostThreshold(), 1e308);
  EXPECT_NO_THROW(registry_.Allocate("trrt", p_->si, {{"cost_threshold", "-inf"}}));
}

TEST_F(PlannerRegistryTest, OverridesAreAppliedAndReadBack) {
  const ob::PlannerPtr planner = registry_.Allocate(
      "trrt", p_->si, {{"range", " 0.05 "}, {"goal_bias", "0.2\t"}, {" init_temperature", "1e300"}});
  auto* trrt = dynamic_cast<og::TRRT*>(planner.get());
  ASSERT_NE(trrt, nullptr);
  EXPECT_DOUBLE_EQ(trrt->getRange(), 0.05);
  EXPECT_DOUBLE_EQ(trrt->getGoalBias(), 0.2);
  EXPECT_DOUBLE_EQ(trrt->getInitTemperature(), 1e300);
  std::string value;
  ASSERT_TRUE(planner->params().getParam("goal_bias", value));
  EXPECT_EQ(value, "0.2");
  const ob::PlannerPtr connect = registry_.Allocate("rrtconnect", p_->si, {{"range", "0.125"}});
  EXPECT_DOUBLE_EQ(dynamic_cast<og::RRTConnect&>(*connect).getRange(), 0.125);
}

TEST_F(PlannerRegistryTest, RegisterRejectsDuplicatesAndEmptyEntries) {
  const ob::PlannerAllocator alloc = [](const ob::SpaceInformationPtr& si) {
    return std::make_shared<og::RRTConnect>(si);
  };
  EXPECT_NE(MessageOf([&] { registry_.Register("RRTConnect", alloc); }).find("already registered"),
            std::string::npos);
  EXPECT_THROW(registry_.Register("", alloc), std::invalid_argument);
  EXPECT_THROW(registry_.Register("mine", ob::PlannerAllocator()), std::invalid_argument);
  registry_.Register("MyConnect", alloc);
  EXPECT_TRUE(registry_.Contains("myconnect"));
  EXPECT_NE(dynamic_cast<og::RRTConnect*>(registry_.Allocate("myconnect", p_->si).get()), nullptr);
  PlannerRegistry empty;
  EXPECT_TRUE(empty.Names().empty());
  EXPECT_THROW(empty.Allocate("rrt", p_->si), std::invalid_argument);
  EXPECT_THROW(registry_.Allocate("rrt", nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
