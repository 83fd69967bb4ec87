// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `pliant pareto` and `pliant calibrate`: run as a user would run them.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_output.h"
#include "support/cli_run.h"
#include "support/data_files.h"

namespace {

using pliant::test::CliRun;
using pliant::test::RunPliant;

using pliant::test::DataScenario;

using pliant::test::FreshDir;
using pliant::test::ReadText;

TEST(ParetoCli, WritesTheTablesThePlotAndOnePicturePerClass) {
  const std::filesystem::path dir = FreshDir("pliant_pareto_cli_test_out");
  const CliRun run =
      RunPliant("pareto " + DataScenario("triple_wall.cfg") + " --p 0,0.01,0.02,0.05,0.1,0.9 --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("classes"), std::string::npos) << run.out;
  std::ifstream csv(dir / "pareto.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("p,status,states,length_cells,length_m,deformation_cost,objective", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 6);
  const std::string classes = ReadText(dir / "classes.csv");
  EXPECT_EQ(classes.rfind("class,signature,runs", 0), 0u) << classes;
  const std::string svg = ReadText(dir / "pareto.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("path length (cells)"), std::string::npos);
  EXPECT_NE(svg.find("<circle"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // Classes of these weights (pareto_sweep_test): 0, 0.01, 0.02, 0.05 each alone, 0.1 with 0.9.
  for (int c = 0; c < 5; ++c) EXPECT_TRUE(std::filesystem::exists(dir / ("class_" + std::to_string(c) + ".svg"))) << c;
  EXPECT_FALSE(std::filesystem::exists(dir / "class_5.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir / "pareto.svg.tmp"));
}

TEST(ParetoCli, JsonIsOneObjectWithTheSweep) {
  const CliRun run = RunPliant("pareto " + DataScenario("triple_wall.cfg") + " --p 0:0.05:0.1 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);  // fails on anything but one JSON value
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["scenario"], "triple_wall");
  EXPECT_EQ(j["weights"], 3);
  EXPECT_TRUE(j["all_solved"].get<bool>());
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["runs"][0]["p"], 0.0);
  EXPECT_EQ(j["runs"][1]["p"], 0.05);
  EXPECT_EQ(j["runs"][2]["p"], 0.1);
  EXPECT_EQ(j["runs"][0]["states"], 55);
  EXPECT_EQ(j["runs"][0]["deformation_cost"], 1062.0);
  EXPECT_EQ(j["runs"][2]["deformation_cost"], 16.0);
  EXPECT_EQ(j["start_cell"], nlohmann::json::array({24, 6, 24}));
  EXPECT_GT(j["total_expansions"].get<long long>(), 0);
  EXPECT_GE(j["classes"].size(), 2u);
  EXPECT_EQ(j["front_p"].size(), 3u);
}

TEST(ParetoCli, BadArgumentsExitWithOneAndAMessage) {
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"pareto " + DataScenario("triple_wall.cfg") + " --p 0:0:1", "STEP must be > 0"},
      {"pareto " + DataScenario("triple_wall.cfg") + " --p 0.5:0.1:1.5", "outside [0, 1]"},
      {"pareto " + DataScenario("triple_wall.cfg") + " --p x", "not a finite number"},
      {"pareto " + DataScenario("cube_wall.cfg"), "se3"},
      {"pareto /nonexistent/scene.cfg", "scene.cfg"},
      {"pareto " + DataScenario("triple_wall.cfg") + " -D pliant.grid:nonsense=1", "nonsense"},
  };
  for (const auto& c : cases) {
    const CliRun run = RunPliant(c.args, true);
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.args << "\n" << run.out;
  }
}

// Samples with the structure of the §1.9 table: three paths × 2 runs, the "lowest" one free of
// computed cost; measured = −30·computed ("middle") and −50·computed ("worst") plus noise 2.
void WriteSamples(const std::filesystem::path& file) {
  std::ofstream out(file);
  out << "# calibration samples\npath,run,state,computed,measured\n";
  for (int run = 1; run <= 2; ++run) {
    for (int k = 0; k < 4; ++k) out << "lowest," << run << ',' << k << ",0,-" << (k % 2 ? 3 : 1) << '\n';
    for (int k = 0; k < 4; ++k) out << "middle," << run << ',' << k << ',' << k << ",-" << 30 * k + 2 << '\n';
    for (int k = 0; k < 4; ++k) out << "worst," << run << ',' << k << ',' << 2 * k << ",-" << 100 * k + 2 << '\n';
  }
}

TEST(CalibrateCli, JsonGivesTheFactorsAndExcludesTheFreePath) {
  const std::filesystem::path dir = FreshDir("pliant_calibrate_cli_test");
  std::filesystem::create_directories(dir);
  WriteSamples(dir / "samples.csv");
  const CliRun run = RunPliant("calibrate " + (dir / "samples.csv").string() + " --noise-floor 2 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["samples"], 24);
  EXPECT_EQ(j["chosen_paths"], nlohmann::json::array({"middle", "worst"}));
  EXPECT_DOUBLE_EQ(j["factor"].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(j["median_factor"].get<double>(), 40.0);
  ASSERT_EQ(j["paths"].size(), 3u);
  EXPECT_TRUE(j["paths"][0]["mean_ratio"].is_null());
  EXPECT_FALSE(j["paths"][0]["chosen"].get<bool>());
  const CliRun table = RunPliant("calibrate " + (dir / "samples.csv").string() + " --paths worst");
  ASSERT_EQ(table.exit_code, 0) << table.out;
  EXPECT_NE(table.out.find("factor     50"), std::string::npos) << table.out;
}

TEST(CalibrateCli, BadInputsExitWithOneAndAMessage) {
  const std::filesystem::path dir = FreshDir("pliant_calibrate_cli_bad");
  std::filesystem::create_directories(dir);
  WriteSamples(dir / "samples.csv");
  {
    std::ofstream bad(dir / "bad.csv");
    bad << "path,run,computed,measured\nmiddle,1,0.5,-3\nmiddle,1,abc,-3\n";
  }
  const std::string samples = (dir / "samples.csv").string();
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"calibrate " + (dir / "bad.csv").string(), "bad.csv:3:10: column 'computed' value 'abc': not a number"},
      {"calibrate " + (dir / "missing.csv").string(), "cannot open"},
      {"calibrate " + samples + " --paths nowhere", "'nowhere' is not in the samples"},
      {"calibrate " + samples + " --paths lowest", "'lowest' has no state"},
      {"calibrate " + samples + " --noise-floor 1000", "no path has a state"},
  };
  for (const auto& c : cases) {
    const CliRun run = RunPliant(c.args, true);
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.args << "\n" << run.out;
  }
  EXPECT_NE(RunPliant("calibrate " + samples + " --noise-floor -1", true).exit_code, 0);
}

}  // namespace
