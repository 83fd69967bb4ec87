// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Demonstration files: exact round trip, a folder read in name order, and every class of bad
/// file rejected with "file:line: what".
#include <pliant/io/demonstration_file.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <support/config_error_message.h>
#include <support/expect_throws_message.h>
#include <support/scratch_dir_test.h>

namespace pliant::io {
namespace {

namespace fs = std::filesystem;

class DemonstrationFileTest : public test::ScratchDirTest {
 protected:
  DemonstrationFileTest() : ScratchDirTest("pliant_demo_test") {}
};

learning::Demonstration ExampleDemonstration() {
  learning::Demonstration d;
  d.task_id = "target-03";
  d.task_name = "probe to the M1/H2 gap";
  d.target = Eigen::Vector3d(0.1, -2.5, 1.0 / 3.0);
  d.tolerance = 0.25;
  d.source = learning::DemonstrationSource::kPlanner;
  d.planner = "rrtstar";
  d.true_sensitivities = {{1, 0.5}, {2, 1.0 / 7.0}, {6, 9.0}};
  d.notes = "seed 7; # not a comment inside a value";
  for (int t = 0; t < 5; ++t) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(0.37 * t, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(0.1 * t, 1e-7 * t, -3.0 + t / 3.0);
    d.poses.push_back(X);
  }
  return d;
}

TEST_F(DemonstrationFileTest, RoundTripKeepsEveryValue) {
  const learning::Demonstration d = ExampleDemonstration();
  WriteDemonstration(Path("a.demo"), d);
  const learning::Demonstration r = ReadDemonstration(Path("a.demo"));
  EXPECT_EQ(r.task_id, d.task_id);
  EXPECT_EQ(r.task_name, d.task_name);
  EXPECT_EQ(r.target, d.target);  // 17 digits: exact
  EXPECT_EQ(r.tolerance, d.tolerance);
  EXPECT_EQ(r.source, d.source);
  EXPECT_EQ(r.planner, d.planner);
  EXPECT_EQ(r.true_sensitivities, d.true_sensitivities);
  EXPECT_EQ(r.notes, d.notes);
  ASSERT_EQ(r.poses.size(), d.poses.size());
  for (std::size_t i = 0; i < d.poses.size(); ++i) {
    EXPECT_EQ(r.poses[i].translation(), d.poses[i].translation());
    EXPECT_LT((r.poses[i].linear() - d.poses[i].linear()).cwiseAbs().maxCoeff(), 1e-14);  // via a quaternion
  }
  // A person's demonstration has no planner.
  learning::Demonstration p = ExampleDemonstration();
  p.source = learning::DemonstrationSource::kPerson;
  p.planner.clear();
  p.true_sensitivities.clear();
  p.task_name.clear();
  p.notes.clear();
  WriteDemonstration(Path("b.demo"), p);
  const learning::Demonstration q = ReadDemonstration(Path("b.demo"));
  EXPECT_EQ(q.source, learning::DemonstrationSource::kPerson);
  EXPECT_TRUE(q.planner.empty());
  EXPECT_EQ(q.poses.size(), 5u);
}

TEST_F(DemonstrationFileTest, ReadsAHandWrittenFileAndNormalisesQuaternions) {
  const learning::Demonstration d = ParseDemonstration(
      "pliant-demonstration 1\r\n# by hand\n\ntask_id = t1\n  target = 1 2 3\ntolerance=0.5\nsource = person\n"
      "0 0 0  0 0 0 1\n# a comment between poses\n1 0 0  0 0 0.7071 0.7071\n",
      "hand.demo");
  ASSERT_EQ(d.poses.size(), 2u);
  EXPECT_EQ(d.target, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR((d.poses[1].linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.poses[1].linear().determinant(), 1.0, 1e-12);
}

TEST_F(DemonstrationFileTest, ReadsAFolderInNameOrder) {
  learning::Demonstration d = ExampleDemonstration();
  for (const char* id : {"c", "a", "b"}) {
    d.task_id = id;
    WriteDemonstration(Path(std::string(id) + ".demo"), d);
  }
  Write("notes.txt", "not a demonstration");
  fs::create_directories(dir_ / "sub.demo");  // a directory is not a file
  const std::vector<learning::Demonstration> all = ReadDemonstrations(dir_.string());
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].task_id, "a");
  EXPECT_EQ(all[1].task_id, "b");
  EXPECT_EQ(all[2].task_id, "c");
  PLIANT_EXPECT_THROWS_MESSAGE(ReadDemonstrations(Path("nowhere")), FileError, "no such directory");
  PLIANT_EXPECT_THROWS_MESSAGE(ReadDemonstrations(Path("notes.txt")), FileError, "not a directory");
}

TEST_F(DemonstrationFileTest, MissingFileIsAFileError) {
  EXPECT_EQ(test::FileErrorOf([&] { ReadDemonstration(Path("missing.demo")); }),
            Path("missing.demo") + ": cannot open the demonstration file: no such file");
}

TEST_F(DemonstrationFileTest, BadFilesNameFileLineAndProblem) {
  const std::string m = "pliant-demonstration 1\n";
  const std::string h = m + "task_id = t\ntarget = 0 0 0\ntolerance = 0.1\nsource = planner\nplanner = rrt\n";
  const std::string p = "0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n";
  const struct {
    std::string text, message;
  } cases[] = {
      // magic and version
      {"", "d.demo:1: empty file"},
      {"pliant-grid 1\n" + p, "d.demo:1: not a demonstration file: the first line must be 'pliant-demonstration 1'"},
      {"# comment first\n" + h.substr(m.size()) + p, "d.demo:1: not a demonstration file"},
      {"pliant-demonstration\n" + p, "d.demo:1: expected 'pliant-demonstration VERSION' with an integer version"},
      {"pliant-demonstration one\n" + p, "d.demo:1: expected 'pliant-demonstration VERSION'"},
      {"pliant-demonstration 2\n" + p,
       "d.demo:1: unsupported demonstration format version 2 (this reader reads version 1)"},
      // header keys
      {h + "colour = red\n" + p, "d.demo:7: unknown key 'colour'"},
      {h + "tolerance = 0.2\n" + p, "d.demo:7: duplicate key 'tolerance' (first on line 4)"},
      {h + "true_sensitivity.1 = 1\ntrue_sensitivity.01 = 2\n" + p, "d.demo:8: duplicate key 'true_sensitivity.01'"},
      {h + "true_sensitivity.x = 1\n" + p, "d.demo:7: key 'true_sensitivity.x': expected 'true_sensitivity.ID'"},
      {h + " = 3\n" + p, "d.demo:7: a header line needs a key before '='"},
      {m + "target = 0 0 0\ntolerance = 0.1\nsource = person\n" + p, "d.demo:5: missing header key 'task_id'"},
      {m + "task_id = t\ntolerance = 0.1\nsource = person\n" + p, "d.demo:5: missing header key 'target'"},
      {m + "task_id = a b\n", "d.demo:2: key 'task_id' value 'a b': expected one word"},
      {m + "task_id = t\ntarget = 0 0 0\ntolerance = 0.1\nsource = robot\n",
       "d.demo:5: key 'source' value 'robot': expected 'planner' or 'person'"},
      {m + "task_id = t\ntarget = 0 0 0\ntolerance = 0.1\nsource = planner\n" + p,
       "d.demo:5: source = planner needs a 'planner = NAME' line"},
      {m + "task_id = t\ntarget = 0 0 0\ntolerance = 0.1\nsource = person\nplanner = rrt\n" + p,
       "d.demo:6: key 'planner' is only for source = planner"},
      {h + p + "notes = late\n", "d.demo:9: header line 'notes = ...' after the poses (they start on line 7)"},
      // numbers
      {m + "task_id = t\ntarget = 0 zero 0\n", "d.demo:3: key 'target' value 'zero': expected a number"},
      {m + "task_id = t\ntarget = 0 0\n", "d.demo:3: key 'target' value '0 0': expected 3 numbers, got 2"},
      {m + "task_id = t\ntarget = 0 0 inf\n", "d.demo:3: key 'target' value 'inf': must be finite"},
      {m + "task_id = t\ntarget = 0 0 nan\n", "d.demo:3: key 'target' value 'nan': NaN is not allowed"},
      {m + "tolerance = -1\n", "d.demo:2: key 'tolerance' value '-1': must be >= 0"},
      {h + "true_sensitivity.2 = -0.5\n" + p, "d.demo:7: key 'true_sensitivity.2' value '-0.5': must be >= 0"},
      // poses
      {h + "0 0 0 0 0 1\n",
       "d.demo:7: expected a pose 'x y z qx qy qz qw' (7 numbers) or a 'key = value' header "
       "line, got 6 fields"},
      {h + "0 0 0 0 0 0 1 0\n", "got 8 fields"},
      {h + "task_id: t\n",
       "d.demo:7: expected a pose 'x y z qx qy qz qw' (7 numbers) or a 'key = value' header "
       "line, got 2 fields"},
      {h + "0 0 0 0 0 0 1\n0 0 1,5 0 0 0 1\n", "d.demo:8: pose field 3 (z) value '1,5': expected a number"},
      {h + "0 0 0 0 0 0 1\n0 0 0 0 0 0 inf\n", "d.demo:8: pose field 7 (qw) value 'inf': must be finite"},
      {h + "0 0 0 0 0 0 1\n0 0 0 0 0 0 1.01\n",
       "d.demo:8: the quaternion (qx qy qz qw) has norm 1.01, not 1 (tolerance 0.001)"},
      {h + "0 0 0 0 0 0 0\n", "d.demo:7: the quaternion (qx qy qz qw) has norm 0, not 1"},
      {h + "0 0 0 0 0 0 1\n", "d.demo:7: a demonstration needs at least 2 poses, got 1"},
      {h, "d.demo:6: a demonstration needs at least 2 poses, got 0"},
  };
  for (const auto& c : cases) {
    Write("d.demo", c.text);
    const std::string what = test::ConfigErrorOf([&] { ReadDemonstration(Path("d.demo")); });
    EXPECT_NE(what.find(c.message), std::string::npos) << "file:\n" << c.text << "\nmessage: " << what;
    EXPECT_EQ(what.rfind(Path("d.demo") + ":", 0), 0u) << what;  // starts with the path
  }
  // The location is also in the fields.
  try {
    ParseDemonstration(h + "tolerance = 0.2\n" + p, "x.demo");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "x.demo");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "tolerance");
    EXPECT_EQ(e.value(), "0.2");
  }
}

TEST_F(DemonstrationFileTest, InvalidDemonstrationsAreNotWritten) {
  learning::Demonstration d = ExampleDemonstration();
  d.poses.resize(1);
  PLIANT_EXPECT_INVALID_ARGUMENT(WriteDemonstration(Path("x.demo"), d), "at least 2 poses");
  d = ExampleDemonstration();
  d.notes = "two\nlines";
  PLIANT_EXPECT_INVALID_ARGUMENT(WriteDemonstration(Path("x.demo"), d), "notes must be one line");
  d = ExampleDemonstration();
  d.poses[1].linear() *= 2.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(WriteDemonstration(Path("x.demo"), d), "pose 1 has a rotation");
  d = ExampleDemonstration();
  d.notes = " padded";
  PLIANT_EXPECT_INVALID_ARGUMENT(WriteDemonstration(Path("x.demo"), d), "leading or trailing blanks");
  d = ExampleDemonstration();
  d.source = learning::DemonstrationSource::kPerson;
  PLIANT_EXPECT_INVALID_ARGUMENT(WriteDemonstration(Path("x.demo"), d), "has no planner");
  EXPECT_FALSE(fs::exists(Path("x.demo")));
}

}  // namespace
}  // namespace pliant::io
