// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a scenario file. Every input must either parse or throw
// io::ConfigError / std::invalid_argument / io::FileError (mesh paths); anything else (crash, other exception,
// sanitizer report, hang) is a bug. Build with -DPLIANT_BUILD_FUZZERS=ON and clang (docs/conventions.md).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <pliant/io/file_error.h>
#include <pliant/io/ini_file.h>
#include <pliant/io/scenario.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    pliant::io::Scenario scenario = pliant::io::ParseScenario(text, "fuzz.cfg");
    // Building the grid is where sizes turn into memory: it must respect the cap, not crash. A
    // 4 MB cap (~350 000 cells) keeps mutants of the large simulator scenes (112³ cells) from
    // spending the whole run rasterising under ASan: they take the cap's refusal instead.
    if (scenario.grid)
      scenario.grid->max_memory_bytes = std::min<std::size_t>(scenario.grid->max_memory_bytes, 4u << 20);
    (void)pliant::io::BuildEnvironment(scenario);
    (void)pliant::io::BuildBody(scenario);
  } catch (const pliant::io::ConfigError&) {
  } catch (const std::invalid_argument&) {
  } catch (const pliant::io::FileError&) {  // a `world`/`robot` mesh path that does not load
  }
  return 0;
}
