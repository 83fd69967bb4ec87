// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a calibration-samples CSV (docs/file_formats.md). Every
// input must parse or throw io::ConfigError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include <pliant/io/calibration_samples.h>
#include <pliant/io/ini_file.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)pliant::io::ParseCalibrationSamples(text, "fuzz.csv");
  } catch (const pliant::io::ConfigError&) {
  }
  return 0;
}
