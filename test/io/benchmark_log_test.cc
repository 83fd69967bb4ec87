// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the OMPL benchmark log writer: the exact text of a small log, the sorted union of
/// run properties, value formatting, and rejection of what ompl_benchmark_statistics misreads.
#include <pliant/io/benchmark_log.h>

#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::io {
namespace {

BenchmarkLog SmallLog() {
  BenchmarkLog log;
  log.experiment = "triple_wall";
  log.properties = {{"base seed", "INTEGER", "7"}, {"objective", "TEXT", "work"}};
  log.hostname = "host";
  log.start_time = "2024-01-02 03:04:05";
  log.setup = "setup line 1\nsetup line 2";
  log.cpu_info = "CPU(s): 2\n";
  log.seed = 7;
  log.time_limit = 2.5;
  log.memory_limit = 1024;
  log.run_count = 2;
  log.total_duration = 1.25;
  BenchmarkPlannerLog trrt;
  trrt.name = "geometric_TRRT";
  trrt.common = {{"range", "0.1"}, {"goal_bias", "0.05"}};
  trrt.runs = {{{"time REAL", "0.5"}, {"solved BOOLEAN", "1"}, {"deformation cost REAL", "3"}},
               {{"time REAL", "2.5"}, {"solved BOOLEAN", "0"}}};
  log.planners.push_back(trrt);
  BenchmarkPlannerLog empty;
  empty.name = "geometric_RRTstar";
  log.planners.push_back(empty);
  return log;
}

std::string Write(const BenchmarkLog& log) {
  std::ostringstream out;
  WriteBenchmarkLog(log, out);
  return out.str();
}

TEST(BenchmarkLog, WritesOmplFormatExactly) {
  const std::string expected =
      "OMPL version 1.5.2\n"
      "Experiment triple_wall\n"
      "2 experiment properties\n"
      "base seed INTEGER = 7\n"
      "objective TEXT = work\n"
      "Running on host\n"
      "Starting at 2024-01-02 03:04:05\n"
      "<<<|\n"
      "setup line 1\n"
      "setup line 2\n"
      "|>>>\n"
      "<<<|\n"
      "CPU(s): 2\n"
      "|>>>\n"
      "7 is the random seed\n"
      "2.5 seconds per run\n"
      "1024 MB per run\n"
      "2 runs per planner\n"
      "1.25 seconds spent to collect the data\n"
      "1 enum type\n"
      "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|"
      "Exact solution|Crash|Unknown status\n"
      "2 planners\n"
      "geometric_TRRT\n"
      "2 common properties\n"
      "goal_bias = 0.05\n"
      "range = 0.1\n"
      "3 properties for each run\n"
      "deformation cost REAL\n"
      "solved BOOLEAN\n"
      "time REAL\n"
      "2 runs\n"
      "3; 1; 0.5; \n"
      "; 0; 2.5; \n"
      ".\n"
      "geometric_RRTstar\n"
      "0 common properties\n"
      "0 properties for each run\n"
      "0 runs\n"
      ".\n";
  EXPECT_EQ(Write(SmallLog()), expected);
}

TEST(BenchmarkLog, OptionalBlocksAreOmitted) {
  BenchmarkLog log = SmallLog();
  log.properties.clear();
  log.cpu_info.clear();
  log.run_count.reset();
  log.enums.clear();
  const std::string text = Write(log);
  EXPECT_EQ(text.find("experiment properties"), std::string::npos);
  EXPECT_EQ(text.find("runs per planner"), std::string::npos);
  EXPECT_EQ(text.find("enum type"), std::string::npos);
  EXPECT_NE(text.find("|>>>\n7 is the random seed\n"), std::string::npos) << text;
}

TEST(BenchmarkLog, StatusEnumMatchesOmpl152) {
  const BenchmarkEnum e = PlannerStatusEnum();
  EXPECT_EQ(e.name, "status");
  ASSERT_EQ(e.descriptions.size(), 9u);
  EXPECT_EQ(e.descriptions[static_cast<int>(RunStatus::kTimeout)], "Timeout");
  EXPECT_EQ(e.descriptions[static_cast<int>(RunStatus::kExactSolution)], "Exact solution");
  EXPECT_EQ(e.descriptions[static_cast<int>(RunStatus::kCrash)], "Crash");
  EXPECT_EQ(e.descriptions[static_cast<int>(RunStatus::kAbort)], "Unknown status");  // 1.5.2's asString
}

TEST(BenchmarkLog, FormatsValues) {
  EXPECT_EQ(FormatLogValue(0.1), "0.1");
  EXPECT_EQ(FormatLogValue(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(FormatLogValue(60.0), "60");
  EXPECT_EQ(FormatLogValue(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatLogValue(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatLogValue(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatLogValue(true), "1");
  EXPECT_EQ(FormatLogValue(false), "0");
  EXPECT_EQ(FormatLogValue(std::int64_t{2147483647}), "2147483647");
}

TEST(BenchmarkLog, RejectsWhatTheStatisticsScriptMisreads) {
  {
    BenchmarkLog log = SmallLog();
    log.planners[0].runs[0]["Time REAL"] = "1";
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "planner 'geometric_TRRT': property name 'Time' must be lower-case");
  }
  {
    BenchmarkLog log = SmallLog();
    log.planners[0].runs[0]["cost FLOAT"] = "1";
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "property 'cost FLOAT' has type 'FLOAT'");
  }
  {
    BenchmarkLog log = SmallLog();
    log.planners[0].runs[1]["time REAL"] = "1; 2";
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "property 'time REAL': value '1; 2' contains ';'");
  }
  {
    BenchmarkLog log = SmallLog();
    log.experiment = "triple wall";
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "experiment name must be one non-empty word, got 'triple wall'");
  }
  {
    BenchmarkLog log = SmallLog();
    log.setup = "a\n|>>>\nb";
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "setup text has a line starting with '|>>>'");
  }
  {
    BenchmarkLog log = SmallLog();
    log.properties.push_back({"max deformation", "REAL", "a = b"});
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "experiment property 'max deformation' value 'a = b' contains ' = '");
  }
  {
    BenchmarkLog log = SmallLog();
    log.planners[0].common["range"] = "0.1\n2";
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "common property 'range = 0.1\n2' contains a line break");
  }
  {
    BenchmarkLog log = SmallLog();
    log.time_limit = 0.0;
    PLIANT_EXPECT_INVALID_ARGUMENT(Write(log), "time limit must be finite and > 0, got 0");
  }
}

}  // namespace
}  // namespace pliant::io
