// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of puncture_motion_validator.h on the synthetic probe scene (probe_fixture.h): pushing
/// into the block is valid, cutting through the slab is a puncture, path dependence through the
/// store, the store's key, CheckPath on a spliced path, lastValid, and concurrent calls.
#include <pliant/ompl_bridge/puncture_motion_validator.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_bridge/probe_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::ProbeScene;
using V3 = Eigen::Vector3d;

TEST(PunctureMotionValidator, PushingIntoTheBlockIsValid) {
  const ProbeScene scene;
  const auto above = scene.At(V3(0.105, 0.105, 0.1005)), inside = scene.At(V3(0.105, 0.105, 0.0705));
  ASSERT_TRUE(scene.si->isValid(above.get()));
  ASSERT_TRUE(scene.si->isValid(inside.get()));
  EXPECT_TRUE(scene.validator().checkMotion(above.get(), inside.get()));
  // The child's surfaces hold the carved column: the stick's lower end went 2.5 cm into the block.
  const SurfaceStore::Surfaces stored = scene.validator().StoredSurfaces(inside.get());
  ASSERT_NE(stored, nullptr);
  EXPECT_EQ(stored->RemovedVoxels(2).size(), 3u);
  EXPECT_TRUE(stored->RemovedVoxels(1).empty());
  EXPECT_FALSE(stored->Punctured());
}

TEST(PunctureMotionValidator, CuttingThroughTheSlabIsAPuncture) {
  const ProbeScene scene;
  const auto above = scene.At(V3(0.105, 0.105, 0.1755)), below = scene.At(V3(0.105, 0.105, 0.1005));
  ASSERT_TRUE(scene.si->isValid(above.get()));
  ASSERT_TRUE(scene.si->isValid(below.get()));
  EXPECT_FALSE(scene.validator().checkMotion(above.get(), below.get()));
  EXPECT_EQ(scene.validator().StoredSurfaces(below.get()), nullptr);  // nothing stored for a rejected motion
  // Stopping inside the slab's top layer is a dimple, not a tunnel.
  const auto dimple = scene.At(V3(0.105, 0.105, 0.1495));
  EXPECT_TRUE(scene.validator().checkMotion(above.get(), dimple.get()));
}

TEST(PunctureMotionValidator, ChildStartsFromItsParentsCarving) {
  // A grooves the slab's top layer along x at y = 0.105 (the stick's lower end in it, the rest
  // above); B1 moves down outside the slab; B2 grooves the bottom layer along the same row from
  // below (the stick's upper end in it). Each groove alone leaves the slab whole; both
  // cut it in two.
  const ProbeScene scene;
  const auto a0 = scene.At(V3(0.015, 0.105, 0.1495)), a1 = scene.At(V3(0.185, 0.105, 0.1495));
  const auto b1 = scene.At(V3(0.185, 0.105, 0.1105)), b2 = scene.At(V3(0.015, 0.105, 0.1105));
  {
    const PunctureMotionValidator alone(scene.si, scene.Probe());
    EXPECT_TRUE(alone.checkMotion(b1.get(), b2.get())) << "the bottom groove alone";
  }
  const PunctureMotionValidator& v = scene.validator();
  EXPECT_TRUE(v.checkMotion(a0.get(), a1.get()));
  EXPECT_TRUE(v.checkMotion(a1.get(), b1.get()));
  ASSERT_NE(v.StoredSurfaces(b1.get()), nullptr);
  EXPECT_EQ(v.StoredSurfaces(b1.get())->RemovedVoxels(1).size(), 12u);  // the top groove, carried
  EXPECT_FALSE(v.checkMotion(b1.get(), b2.get()));
  // The re-check of the whole path agrees and names the slab.
  const PathCheckResult r = v.CheckPath({a0.get(), a1.get(), b1.get(), b2.get()});
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.segment, 2u);
  EXPECT_EQ(r.violation, ProbeViolation::kPuncture);
  EXPECT_EQ(r.punctured_objects, std::vector<std::uint32_t>{1});
  EXPECT_NE(r.reason.find("punctures object 1"), std::string::npos) << r.reason;
}

TEST(PunctureMotionValidator, StoreIsKeyedByTheStatesExactBits) {
  const ProbeScene scene;
  const auto above = scene.At(V3(0.105, 0.105, 0.1005)), inside = scene.At(V3(0.105, 0.105, 0.0705));
  ASSERT_TRUE(scene.validator().checkMotion(above.get(), inside.get()));
  // A bitwise copy (what OMPL's trees hold) finds the surfaces.
  ob::State* copy = scene.si->allocState();
  scene.si->copyState(copy, inside.get());
  EXPECT_NE(scene.validator().StoredSurfaces(copy), nullptr);
  // One bit less in the last coordinate does not.
  auto* se3 = copy->as<ob::SE3StateSpace::StateType>();
  se3->rotation().w = std::nextafter(se3->rotation().w, 0.0);
  EXPECT_EQ(scene.validator().StoredSurfaces(copy), nullptr);
  EXPECT_NE(MakeStateKey(*scene.si->getStateSpace(), copy), MakeStateKey(*scene.si->getStateSpace(), inside.get()));
  scene.si->freeState(copy);
  scene.validator().ClearStore();
  EXPECT_EQ(scene.validator().StoredSurfaces(inside.get()), nullptr);
}

TEST(PunctureMotionValidator, CheckPathFindsTheBadSegmentOfASplicedPath) {
  const ProbeScene scene;
  const auto p0 = scene.At(V3(0.105, 0.105, 0.1755)), p1 = scene.At(V3(0.025, 0.105, 0.1755));
  const auto p2 = scene.At(V3(0.025, 0.105, 0.1005)), p3 = scene.At(V3(0.105, 0.105, 0.1005));
  const auto p4 = scene.At(V3(0.105, 0.105, 0.0705));
  const PunctureMotionValidator& v = scene.validator();
  // Around the slab, then into the block: valid.
  EXPECT_TRUE(v.CheckPath({p0.get(), p1.get(), p2.get(), p3.get(), p4.get()}).valid);
  // Spliced: straight down through the slab.
  const PathCheckResult through = v.CheckPath({p0.get(), p3.get(), p4.get()});
  EXPECT_FALSE(through.valid);
  EXPECT_EQ(through.segment, 0u);
  EXPECT_EQ(through.violation, ProbeViolation::kPuncture);
  EXPECT_GT(through.fraction, 0.0);
  EXPECT_LT(through.fraction, 1.0);  // located at the sub-state that opened the tunnel
  // Into the rigid wall: a sub-state the checker rejects.
  const auto wall = scene.At(V3(0.105, 0.185, 0.1005));
  const PathCheckResult collision = v.CheckPath({p2.get(), p3.get(), wall.get()});
  EXPECT_FALSE(collision.valid);
  EXPECT_EQ(collision.segment, 1u);
  EXPECT_EQ(collision.violation, ProbeViolation::kInfeasible);
  // Down to the table: the tail crosses the plane.
  const auto low = scene.At(V3(0.025, 0.105, 0.0185));
  const PathCheckResult constraint = v.CheckPath({p1.get(), p2.get(), low.get()});
  EXPECT_FALSE(constraint.valid);
  EXPECT_EQ(constraint.segment, 1u);
  EXPECT_EQ(constraint.violation, ProbeViolation::kConstraint);
  EXPECT_NE(constraint.reason.find("behind collision plane 0"), std::string::npos) << constraint.reason;
  // An invalid first state is segment 0 at fraction 0.
  const PathCheckResult first = v.CheckPath({low.get(), p2.get()});
  EXPECT_FALSE(first.valid);
  EXPECT_EQ(first.segment, 0u);
  EXPECT_EQ(first.fraction, 0.0);
  // CheckPath neither reads nor writes the store.
  EXPECT_EQ(v.store().size(), 0u);
}

TEST(PunctureMotionValidator, LastValidStopsBeforeThePuncture) {
  const ProbeScene scene;
  const auto above = scene.At(V3(0.105, 0.105, 0.1755)), below = scene.At(V3(0.105, 0.105, 0.1005));
  ob::ScopedState<> last(scene.si);
  std::pair<ob::State*, double> last_valid{last.get(), -1.0};
  EXPECT_FALSE(scene.validator().checkMotion(above.get(), below.get(), last_valid));
  EXPECT_GT(last_valid.second, 0.0);
  EXPECT_LT(last_valid.second, 1.0);
  // The stick's lower end stops above the slab's bottom layer: carving up to it does not puncture.
  EXPECT_GE(last[2] - 0.015, 0.12);
  const PunctureMotionValidator fresh(scene.si, scene.Probe());
  EXPECT_TRUE(fresh.checkMotion(above.get(), last.get()));
  EXPECT_EQ(scene.validator().getInvalidMotionCount(), 1u);
  // A valid motion leaves lastValid alone.
  std::pair<ob::State*, double> untouched{nullptr, -1.0};
  EXPECT_TRUE(scene.validator().checkMotion(above.get(), last.get(), untouched));
  EXPECT_EQ(untouched.second, -1.0);
}

TEST(PunctureMotionValidator, EverySubStateOptionAgreesOnTheseMotions) {
  const ProbeScene scene;
  PunctureMotionValidatorParams params;
  params.check_every_sub_state = true;
  const PunctureMotionValidator every(scene.si, scene.Probe(), params);
  const auto above = scene.At(V3(0.105, 0.105, 0.1755)), below = scene.At(V3(0.105, 0.105, 0.1005));
  const auto inside = scene.At(V3(0.105, 0.105, 0.0705));
  EXPECT_FALSE(every.checkMotion(above.get(), below.get()));
  EXPECT_TRUE(every.checkMotion(below.get(), inside.get()));
}

TEST(PunctureMotionValidator, RejectsBadParams) {
  const ProbeScene scene;
  PunctureMotionValidatorParams params;
  params.resolution = -0.01;
  EXPECT_THROW(PunctureMotionValidator(scene.si, scene.Probe(), params), std::invalid_argument);
  params.resolution = 0.0;
  params.store_capacity = 0;
  EXPECT_THROW(PunctureMotionValidator(scene.si, scene.Probe(), params), std::invalid_argument);
  EXPECT_THROW(PunctureMotionValidator(nullptr, scene.Probe()), std::invalid_argument);
}

TEST(PunctureMotionValidator, ConcurrentChecksAgreeWithSerialOnes) {
  const ProbeScene scene;
  const auto above = scene.At(V3(0.105, 0.105, 0.1755)), below = scene.At(V3(0.105, 0.105, 0.1005));
  const auto inside = scene.At(V3(0.105, 0.105, 0.0705));
  const PunctureMotionValidator& v = scene.validator();
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  constexpr int kThreads = 4, kRounds = 20;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < kRounds; ++i) {
        if (v.checkMotion(above.get(), below.get())) ++wrong;
        if (!v.checkMotion(below.get(), inside.get())) ++wrong;
        if (v.StoredSurfaces(inside.get()) == nullptr) ++wrong;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(v.getValidMotionCount(), static_cast<unsigned>(kThreads * kRounds));
  EXPECT_EQ(v.getInvalidMotionCount(), static_cast<unsigned>(kThreads * kRounds));
}

}  // namespace
}  // namespace pliant::ompl_bridge
