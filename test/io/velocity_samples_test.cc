// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Velocity sample files: per-axis samples that build a sim::BinnedNoise, and bad files that
/// name file, line, column and value.
#include <pliant/io/velocity_samples.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <support/config_error_message.h>

namespace pliant::io {
namespace {

TEST(VelocitySamplesTest, ReadsAxesInFileOrderAndBuildsABinnedModel) {
  const VelocitySamplesByAxis s = ParseVelocitySamples(
      "# Baxter joint log\naxis,commanded,actual\n1, 0.5, 0.45\n0,0.1,0.12\n1,-0.5,-0.52\n\n1,0.0,0.01\n", "v.csv");
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s.at(1).size(), 3u);
  EXPECT_EQ(s.at(1)[1].commanded, -0.5);
  EXPECT_EQ(s.at(1)[1].actual, -0.52);
  EXPECT_EQ(s.at(0)[0].actual, 0.12);
  const sim::BinnedNoise noise(s.at(1), 2);
  EXPECT_EQ(noise.errors(1).size(), 2u);  // commanded 0 and 0.5 are in the upper half of [-0.5, 0.5]
  // Without an axis column every row is axis 0.
  const VelocitySamplesByAxis single = ParseVelocitySamples("actual,commanded\n1.1,1\n", "v.csv");
  ASSERT_EQ(single.count(0), 1u);
  EXPECT_EQ(single.at(0)[0].actual, 1.1);
}

TEST(VelocitySamplesTest, BadInputsNameFileLineColumnAndValue) {
  const std::string h = "axis,commanded,actual\n";
  const struct {
    std::string text;
    std::string message;
  } cases[] = {
      {"", "v.csv:0:1: no header line (expected e.g. 'axis,commanded,actual')"},
      {h, "v.csv:1:1: no samples after the header"},
      {"axis,commanded\n", "v.csv:1:1: the header has no 'actual' column"},
      {"axis,commanded,actual,torque\n", "v.csv:1:23: unknown column 'torque' in the header (known: axis, commanded, actual)"},
      {h + "0,1\n", "v.csv:2:3: expected 3 fields as in the header, got 2"},
      {h + "-1,1,1\n", "v.csv:2:1: column 'axis' value '-1': expected an integer in [0, 2^31)"},
      {h + "1.5,1,1\n", "v.csv:2:1: column 'axis' value '1.5': expected an integer in [0, 2^31)"},
      {h + "3000000000,1,1\n", "v.csv:2:1: column 'axis' value '3000000000': expected an integer in [0, 2^31)"},
      {h + "0,fast,1\n", "v.csv:2:3: column 'commanded' value 'fast': not a number"},
      {h + "0,1,nan\n", "v.csv:2:5: column 'actual' value 'nan': must be finite"},
      {h + "0,\"1\",1\n", "v.csv:2:3: quoted fields are not supported"},
  };
  for (const auto& c : cases) {
    const std::string got = test::ConfigErrorOf([&] { ParseVelocitySamples(c.text, "v.csv"); });
    EXPECT_EQ(got.rfind(c.message, 0), 0u) << "input:\n" << c.text << "\nexpected: " << c.message << "\ngot: " << got;
  }
}

TEST(VelocitySamplesTest, MissingFilesAndDirectoriesAreFileErrors) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string missing = (dir / "pliant_no_such_velocity_samples.csv").string();
  std::string message = test::FileErrorOf([&] { ReadVelocitySamples(missing); });
  EXPECT_NE(message.find("cannot open the velocity samples file: no such file"), std::string::npos) << message;
  message = test::FileErrorOf([&] { ReadVelocitySamples(dir.string()); });
  EXPECT_NE(message.find("it is a directory"), std::string::npos) << message;
  const std::filesystem::path file = dir / "pliant_velocity_samples_test.csv";
  {
    std::ofstream out(file);
    out << "commanded,actual\n0.2,0.25\n";
  }
  EXPECT_EQ(ReadVelocitySamples(file.string()).at(0).size(), 1u);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace pliant::io
