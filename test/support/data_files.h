// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Paths of the scenario files tests load: one definition for every test file (the copies each
/// file kept would clash in a unity-built test executable).
#pragma once

#include <string>

#include "pliant_test/test_data.h"

namespace pliant::test {

/// A bundled scenario: data/scenarios/NAME.
inline std::string DataScenario(const std::string& name) {
  return std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/" + name;
}

/// A test-only scenario fixture: test/data/scenarios/NAME.
inline std::string FixtureScenario(const std::string& name) {
  return std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/" + name;
}

/// A broken-input fixture: test/data/broken/NAME.
inline std::string BrokenFixture(const std::string& name) {
  return std::string(PLIANT_TEST_FIXTURE_DIR) + "/broken/" + name;
}

/// Third-party data (may be absent: tests using it skip with a message).
inline const std::string kSharedDataDir = PLIANT_SHARED_DATA_DIR;

}  // namespace pliant::test
