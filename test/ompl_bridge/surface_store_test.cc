// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of surface_store.h: exact-bit keys, LRU eviction at the capacity, replacement.
#include <pliant/ompl_bridge/surface_store.h>

#include <cmath>

#include <gtest/gtest.h>

#include "ompl_bridge/probe_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::ProbeScene;

TEST(SurfaceStore, KeysAreTheExactBitsOfTheState) {
  const ProbeScene scene;
  const auto a = scene.At(Eigen::Vector3d(0.1, 0.1, 0.1));
  auto b = scene.At(Eigen::Vector3d(0.1, 0.1, 0.1));
  EXPECT_EQ(MakeStateKey(*scene.si->getStateSpace(), a.get()), MakeStateKey(*scene.si->getStateSpace(), b.get()));
  EXPECT_EQ(MakeStateKey(*scene.si->getStateSpace(), a.get()).size(), 7u);  // x, y, z and the quaternion
  // Closer than any decimal key could tell apart: one unit in the last place of x.
  b[0] = std::nextafter(b[0], 1.0);
  EXPECT_NE(MakeStateKey(*scene.si->getStateSpace(), a.get()), MakeStateKey(*scene.si->getStateSpace(), b.get()));
}

TEST(SurfaceStore, EvictsTheLeastRecentlyUsed) {
  const ProbeScene scene;
  const auto surfaces = std::make_shared<const deform::ObjectSurfaces>(scene.Probe().intact());
  SurfaceStore store(2);
  store.Insert({1}, surfaces);
  store.Insert({2}, surfaces);
  EXPECT_NE(store.Find({1}), nullptr);  // 1 becomes the most recently used
  store.Insert({3}, surfaces);          // evicts 2
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(store.evictions(), 1u);
  EXPECT_EQ(store.Find({2}), nullptr);
  EXPECT_NE(store.Find({1}), nullptr);
  EXPECT_NE(store.Find({3}), nullptr);
  // Insert of a present key replaces, without eviction.
  auto other = std::make_shared<deform::ObjectSurfaces>(scene.Probe().intact());
  other->Carve({Eigen::Vector3d(0.105, 0.105, 0.045)});
  store.Insert({3}, other);
  EXPECT_EQ(store.Find({3}), other);
  EXPECT_EQ(store.evictions(), 1u);
  store.Clear();
  EXPECT_EQ(store.size(), 0u);
}

TEST(SurfaceStore, RejectsBadInput) {
  EXPECT_THROW(SurfaceStore(0), std::invalid_argument);
  SurfaceStore store(1);
  EXPECT_THROW(store.Insert({1}, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
