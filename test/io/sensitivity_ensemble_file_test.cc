// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Sensitivity-ensemble files: exact round trip (relative and absolute), a hand-written file,
/// every class of bad file rejected with "file:line: what" and the offending value, invalid
/// ensembles not written, and the file of a learned estimate (replicas relative to the
/// reference, unusable replicas dropped, the point estimate as the last resort).
#include <pliant/io/sensitivity_ensemble_file.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include <support/config_error_message.h>
#include <support/expect_throws_message.h>
#include <support/scratch_dir_test.h>

namespace pliant::io {
namespace {

namespace fs = std::filesystem;

class SensitivityEnsembleFileTest : public test::ScratchDirTest {
 protected:
  SensitivityEnsembleFileTest() : ScratchDirTest("pliant_ensemble_test") {}
};

SensitivityEnsembleFile ExampleEnsemble() {
  SensitivityEnsembleFile f;
  f.object_ids = {5, 1, 3};
  f.names = {{1, "L1"}, {5, "H1 (high)"}};
  f.replicas.resize(3, 3);
  f.replicas << 9.0 / 7.0, 1.0, 1e-300, 3.0, 1.0, 0.0, 1.0 / 3.0, 1.0, 12345.678901234567;
  f.reference = 1;
  f.scenario = "probe_insertion";
  f.source = "pliant learn, rule active, seed 1";
  f.notes = "2 of 5 replicas dropped; # not a comment inside a value";
  return f;
}

void ExpectSame(const SensitivityEnsembleFile& r, const SensitivityEnsembleFile& f) {
  EXPECT_EQ(r.object_ids, f.object_ids);
  EXPECT_EQ(r.names, f.names);
  EXPECT_EQ(r.replicas, f.replicas);  // 17 digits: exact
  EXPECT_EQ(r.reference, f.reference);
  EXPECT_EQ(r.scenario, f.scenario);
  EXPECT_EQ(r.source, f.source);
  EXPECT_EQ(r.notes, f.notes);
}

TEST_F(SensitivityEnsembleFileTest, RoundTripKeepsEveryValue) {
  const SensitivityEnsembleFile f = ExampleEnsemble();
  WriteSensitivityEnsemble(Path("a.ens"), f);
  ExpectSame(ReadSensitivityEnsemble(Path("a.ens")), f);
  // Absolute values, no names, no provenance.
  SensitivityEnsembleFile g;
  g.object_ids = {7};
  g.replicas = Eigen::MatrixXd::Constant(1, 1, 0.25);
  WriteSensitivityEnsemble(Path("b.ens"), g);
  ExpectSame(ReadSensitivityEnsemble(Path("b.ens")), g);
  EXPECT_FALSE(ReadSensitivityEnsemble(Path("b.ens")).reference.has_value());
}

TEST_F(SensitivityEnsembleFileTest, ReadsAHandWrittenFile) {
  const SensitivityEnsembleFile f = ParseSensitivityEnsemble(
      "pliant-sensitivities 1\r\n# by hand\n\n  objects =  2 4\nreference=4\nname.02 = wall\nreplicas = 2\n"
      "0.5  1\n# a comment between rows\n\t3e-1 1\n",
      "hand.ens");
  ASSERT_EQ(f.replicas.rows(), 2);
  EXPECT_EQ(f.object_ids, (std::vector<std::uint32_t>{2, 4}));
  EXPECT_EQ(f.names.at(2), "wall");
  EXPECT_EQ(f.reference, std::optional<std::uint32_t>(4));
  EXPECT_EQ(f.replicas(1, 0), 0.3);
}

TEST_F(SensitivityEnsembleFileTest, MissingFileIsAFileError) {
  EXPECT_EQ(test::FileErrorOf([&] { ReadSensitivityEnsemble(Path("missing.ens")); }),
            Path("missing.ens") + ": cannot open the sensitivity-ensemble file: no such file");
}

TEST_F(SensitivityEnsembleFileTest, BadFilesNameFileLineAndProblem) {
  const std::string m = "pliant-sensitivities 1\n";
  const std::string h = m + "reference = none\nobjects = 1 2\nreplicas = 2\n";  // rows start on line 5
  const std::string rows = "1 2\n3 4\n";
  const struct {
    std::string text, message;
  } cases[] = {
      // magic and version
      {"", "e.ens:1: empty file"},
      {"pliant-demonstration 1\n" + rows,
       "e.ens:1: not a sensitivity-ensemble file: the first line must be "
       "'pliant-sensitivities 1'"},
      {"pliant-sensitivities\n", "e.ens:1: expected 'pliant-sensitivities VERSION' with an integer version"},
      {"pliant-sensitivities 2\n" + rows,
       "e.ens:1: unsupported sensitivity-ensemble format version 2 (this reader reads version 1)"},
      // header keys
      {h + "colour = red\n" + rows, "e.ens:5: unknown key 'colour'"},
      {h + "replicas = 3\n" + rows, "e.ens:5: duplicate key 'replicas' (first on line 4)"},
      {h + " = 3\n" + rows, "e.ens:5: a header line needs a key before '='"},
      {m + "objects = 1 2\nreplicas = 2\n" + rows, "e.ens:4: missing header key 'reference' before the replicas"},
      {m + "reference = none\nreplicas = 2\n" + rows, "e.ens:4: missing header key 'objects'"},
      {m + "reference = none\nobjects = 1 2\n" + rows, "e.ens:4: missing header key 'replicas'"},
      {m + "reference = none\nobjects = 1 2\n", "e.ens:3: missing header key 'replicas'"},
      {h + rows + "notes = late\n", "e.ens:7: header line 'notes = ...' after the replicas (they start on line 5)"},
      // ids
      {m + "objects = 1 x\n", "e.ens:2: key 'objects' value 'x': expected an object id"},
      {m + "objects = 1 -2\n", "e.ens:2: key 'objects' value '-2': expected an object id"},
      {m + "objects = 4294967296\n", "e.ens:2: key 'objects' value '4294967296': expected an object id"},
      {m + "objects = \n", "e.ens:2: key 'objects' is empty"},
      {m + "objects = 3 1 3\n", "e.ens:2: key 'objects': object id 3 is repeated"},
      {m + "reference = one\n", "e.ens:2: key 'reference' (an object id or 'none') value 'one'"},
      {m + "reference = 9\nobjects = 1 2\nreplicas = 2\n" + rows,
       "e.ens:2: key 'reference': object 9 is not one of the objects (1 2)"},
      {m + "name.7 = wall\nreference = none\nobjects = 1 2\nreplicas = 2\n" + rows,
       "e.ens:2: key 'name.7': object 7 is not one of the objects (1 2)"},
      {h + "name.1 = a\nname.01 = b\n" + rows, "e.ens:6: duplicate key 'name.01' (object 1 is already named)"},
      {h + "name.x = a\n" + rows, "e.ens:5: key 'name.x' (name.ID) value 'x': expected an object id"},
      {h + "name.1 =\n" + rows, "e.ens:5: key 'name.1' is empty"},
      // counts
      {m + "replicas = 0\n", "e.ens:2: key 'replicas' value '0': expected the number of replica rows, an integer >= 1"},
      {h, "e.ens:4: no replicas: expected 2 rows of 2 values"},
      {h + "1 2\n", "e.ens:4: key 'replicas' says 2 rows, the file has 1"},
      {h + rows + "5 6\n", "e.ens:4: key 'replicas' says 2 rows, the file has 3"},
      {h + "1 2\n3\n", "e.ens:6: replica 2 has 1 value, expected 2 (objects 1 2)"},
      {h + "1 2 3\n", "e.ens:5: replica 1 has 3 values, expected 2 (objects 1 2)"},
      // values
      {h + "1 -0.5\n3 4\n", "e.ens:5: replica 1, object 2: value '-0.5': a sensitivity must be >= 0"},
      {h + "1 2\nnan 4\n", "e.ens:6: replica 2, object 1: value 'nan': NaN is not allowed"},
      {h + "1 2\n3 inf\n", "e.ens:6: replica 2, object 2: value 'inf': must be finite"},
      {h + "1 2\n3 1e999\n", "e.ens:6: replica 2, object 2: value '1e999': number out of range"},
      {h + "1 2\n3 4,5\n", "e.ens:6: replica 2, object 2: value '4,5': expected a number"},
      {m + "reference = 2\nobjects = 1 2\nreplicas = 2\n1 1\n2 0.5\n",
       "e.ens:6: replica 2, object 2: value '0.5': the reference object's value must be 1"},
  };
  for (const auto& c : cases) {
    Write("e.ens", c.text);
    const std::string what = test::ConfigErrorOf([&] { ReadSensitivityEnsemble(Path("e.ens")); });
    EXPECT_NE(what.find(c.message), std::string::npos) << "file:\n" << c.text << "\nmessage: " << what;
    EXPECT_EQ(what.rfind(Path("e.ens") + ":", 0), 0u) << what;  // starts with the path
  }
  // The location and the offending value are also in the fields.
  try {
    ParseSensitivityEnsemble(h + "1 2\n3 -4\n", "x.ens");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "x.ens");
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.value(), "-4");
  }
}

TEST_F(SensitivityEnsembleFileTest, InvalidEnsemblesAreNotWritten) {
  const auto expect_refused = [&](const SensitivityEnsembleFile& f, const std::string& message) {
    PLIANT_EXPECT_INVALID_ARGUMENT(WriteSensitivityEnsemble(Path("x.ens"), f), message);
    EXPECT_FALSE(fs::exists(Path("x.ens"))) << message;
  };
  SensitivityEnsembleFile f = ExampleEnsemble();
  f.replicas.resize(0, 3);
  expect_refused(f, "empty");
  f = ExampleEnsemble();
  f.object_ids = {5, 1};
  expect_refused(f, "2 object ids for 3 columns");
  f = ExampleEnsemble();
  f.object_ids = {5, 1, 5};
  expect_refused(f, "object id 5 is repeated");
  f = ExampleEnsemble();
  f.replicas(2, 2) = -1.0;
  expect_refused(f, "replica 2, object 3: value must be finite and >= 0, got -1");
  f = ExampleEnsemble();
  f.replicas(0, 0) = std::numeric_limits<double>::quiet_NaN();
  expect_refused(f, "replica 0, object 5");
  f = ExampleEnsemble();
  f.replicas(0, 2) = std::numeric_limits<double>::infinity();
  expect_refused(f, "got inf");
  f = ExampleEnsemble();
  f.reference = 4;
  expect_refused(f, "reference object 4 is not one of the objects (5 1 3)");
  f = ExampleEnsemble();
  f.replicas(1, 1) = 2.0;
  expect_refused(f, "replica 1: the reference object 1 must be 1");
  f = ExampleEnsemble();
  f.names[8] = "ghost";
  expect_refused(f, "object 8, which is not one of the objects");
  f = ExampleEnsemble();
  f.source = "two\nlines";
  expect_refused(f, "must be one line");
  f = ExampleEnsemble();
  f.names[3] = " padded";
  expect_refused(f, "the name of object 3");
}

TEST(EnsembleOfEstimate, ReplicasRelativeToTheLeastSensitiveObjectWithUnusableOnesDropped) {
  learning::SensitivityEstimate e;
  e.object_ids = {2, 4, 6};
  e.sensitivities = Eigen::Vector3d(0.0, 0.5, 2.0);  // reference: object 4 (smallest positive)
  e.replicas.resize(4, 3);
  e.replicas << 0.1, 0.25, 1.0,                           //
      0.3, 0.0, 1.0,                                      // reference 0: dropped
      0.0, 2.0, 3.0,                                      //
      0.2, 0.5, std::numeric_limits<double>::infinity();  // not finite: dropped
  const EnsembleOfEstimateResult r = EnsembleOfEstimate(e);
  ASSERT_TRUE(r.file.has_value());
  EXPECT_EQ(r.dropped_replicas, 2);
  EXPECT_FALSE(r.point_estimate);
  EXPECT_EQ(r.file->reference, std::optional<std::uint32_t>(4));
  EXPECT_EQ(r.file->object_ids, e.object_ids);
  ASSERT_EQ(r.file->replicas.rows(), 2);
  for (Eigen::Index b = 0; b < 2; ++b) {
    const Eigen::Index source = b == 0 ? 0 : 2;
    EXPECT_EQ(r.file->replicas(b, 1), 1.0);
    for (Eigen::Index k = 0; k < 3; ++k)
      EXPECT_DOUBLE_EQ(r.file->replicas(b, k), e.replicas(source, k) / e.replicas(source, 1));
  }
  EXPECT_NO_THROW(Validate(*r.file));

  // No usable replica: the point estimate, relative to the same object.
  e.replicas.col(1).setZero();
  const EnsembleOfEstimateResult p = EnsembleOfEstimate(e);
  ASSERT_TRUE(p.file.has_value());
  EXPECT_TRUE(p.point_estimate);
  EXPECT_EQ(p.dropped_replicas, 4);
  ASSERT_EQ(p.file->replicas.rows(), 1);
  EXPECT_EQ(p.file->replicas.row(0), Eigen::RowVector3d(0.0, 1.0, 4.0));

  // Nothing positive, or nothing estimated: no file.
  e.sensitivities.setZero();
  e.replicas.setZero();
  EXPECT_FALSE(EnsembleOfEstimate(e).file.has_value());
  EXPECT_FALSE(EnsembleOfEstimate(learning::SensitivityEstimate{}).file.has_value());
}

}  // namespace
}  // namespace pliant::io
