// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the calibration samples reader: columns in any order, comments, and the
/// file:line:column messages for every kind of bad input.
#include <pliant/io/calibration_samples.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <support/config_error_message.h>

namespace pliant::io {
namespace {

TEST(CalibrationSamplesTest, ParsesColumnsInAnyOrderWithCommentsAndBlankLines) {
  const std::string text =
      "# header comment\n"
      "\n"
      "measured , computed,path,run,state\r\n"
      "-12.5,0.5,middle,1,0\n"
      "  # a comment row\n"
      "3e2, 0 ,lowest,run 2,17\r\n";
  const auto samples = ParseCalibrationSamples(text, "s.csv");
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].path, "middle");
  EXPECT_EQ(samples[0].run, "1");
  EXPECT_EQ(samples[0].state, 0);
  EXPECT_EQ(samples[0].computed, 0.5);
  EXPECT_EQ(samples[0].measured, -12.5);
  EXPECT_EQ(samples[1].path, "lowest");
  EXPECT_EQ(samples[1].run, "run 2");
  EXPECT_EQ(samples[1].state, 17);
  EXPECT_EQ(samples[1].computed, 0.0);
  EXPECT_EQ(samples[1].measured, 300.0);
  // The state column is optional.
  const auto no_state = ParseCalibrationSamples("path,run,computed,measured\na,1,1,2\n", "t.csv");
  ASSERT_EQ(no_state.size(), 1u);
  EXPECT_EQ(no_state[0].state, -1);
}

TEST(CalibrationSamplesTest, BadInputsNameFileLineColumnAndValue) {
  const std::string h = "path,run,state,computed,measured\n";
  const struct {
    std::string text;
    std::string message;
  } cases[] = {
      {"", "s.csv:0:1: no header line"},
      {"# only a comment\n", "s.csv:1:1: no header line"},
      {h, "s.csv:1:1: no samples after the header"},
      {"path,run,computed\n", "s.csv:1:1: the header has no 'measured' column"},
      {"path,run,computed,measured,colour\n", "s.csv:1:28: unknown column 'colour'"},
      {"path,run,run,computed,measured\n", "s.csv:1:10: column 'run' appears twice"},
      {h + "a,1,0,1\n", "s.csv:2:7: expected 5 fields as in the header, got 4"},
      {h + "a,1,0,1,2,3\n", "s.csv:2:11: expected 5 fields as in the header, got 6"},
      {h + "a,1,0,x,2\n", "s.csv:2:7: column 'computed' value 'x': not a number"},
      {h + "a,1,0,-1,2\n", "s.csv:2:7: column 'computed' value '-1': must be >= 0"},
      {h + "a,1,0,1,nan\n", "s.csv:2:9: column 'measured' value 'nan': must be finite"},
      {h + "a,1,0,1,inf\n", "s.csv:2:9: column 'measured' value 'inf': must be finite"},
      {h + "a,1,0,1,1e999\n", "s.csv:2:9: column 'measured' value '1e999': must be finite"},
      {h + "a,1,0,1,2x\n", "s.csv:2:9: column 'measured' value '2x': not a number"},
      {h + "a,1,0,1,\n", "s.csv:2:9: column 'measured' value '': not a number"},
      {h + ",1,0,1,2\n", "s.csv:2:1: column 'path' value '': empty path id"},
      {h + "a, ,0,1,2\n", "s.csv:2:4: column 'run' value '': empty run id"},
      {h + "a,1,-3,1,2\n", "s.csv:2:5: column 'state' value '-3': expected an integer >= 0"},
      {h + "a,1,2.5,1,2\n", "s.csv:2:5: column 'state' value '2.5': expected an integer >= 0"},
      {h + "\"a\",1,0,1,2\n", "s.csv:2:1: quoted fields are not supported"},
      {h + "a,1,0,0x10,2\n", "s.csv:2:7: column 'computed' value '0x10': not a number"},
      {h + "a,1,0x1,1,2\n", "s.csv:2:5: column 'state' value '0x1': expected an integer >= 0"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(test::ConfigErrorOf([&] { ParseCalibrationSamples(c.text, "s.csv"); }).rfind(c.message, 0), 0u)
        << "input:\n" << c.text << "\nexpected: " << c.message << "\ngot: "
        << test::ConfigErrorOf([&] { ParseCalibrationSamples(c.text, "s.csv"); });
  }
}

TEST(CalibrationSamplesTest, AUtf8ByteOrderMarkIsSkipped) {
  // Spreadsheets write one; it used to make the first column an "unknown column" with the mark
  // invisible in the message.
  const auto samples =
      ParseCalibrationSamples("\xEF\xBB\xBFpath,run,state,computed,measured\na,1,0,1,2\n", "s.csv");
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].measured, 2.0);
}

TEST(CalibrationSamplesTest, ReadsFilesAndReportsMissingOnes) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "pliant_calibration_samples_test.csv";
  {
    std::ofstream out(file);
    out << "path,run,computed,measured\nworst,1,2,-100\nworst,2,2,-98\n";
  }
  const auto samples = ReadCalibrationSamples(file.string());
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[1].measured, -98.0);
  std::filesystem::remove(file);
  const std::string message = test::FileErrorOf([&] { ReadCalibrationSamples(file.string()); });
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
}

}  // namespace
}  // namespace pliant::io
