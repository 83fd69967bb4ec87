// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the INI reader: syntax, line numbers, typed getters, consumption and overrides.
#include <pliant/io/ini_file.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <utility>

#include "support/config_error_message.h"
#include "support/data_files.h"

#include <pliant_test/test_data.h>

namespace pliant::io {
namespace {

// The message of the ConfigError thrown by f (fails the test if none is thrown).
using test::ConfigErrorOf;

using test::FixtureScenario;

TEST(IniFile, ParsesSectionsKeysValuesAndLines) {
  const IniFile ini = IniFile::Parse(
      "[problem]\n"
      "name = bump_field\n"
      "  start.x=0.1  \n"
      "\n"
      "[pliant.box.wall1]\n"
      "size = 1 2 3\n"
      "empty_value =\n",
      "test.cfg");
  ASSERT_EQ(ini.sections().size(), 2u);
  EXPECT_EQ(ini.name(), "test.cfg");
  const IniSection& problem = ini.sections()[0];
  EXPECT_EQ(problem.name(), "problem");
  EXPECT_EQ(problem.line(), 1);
  ASSERT_EQ(problem.entries().size(), 2u);
  EXPECT_EQ(problem.entries()[1].key, "start.x");
  EXPECT_EQ(problem.entries()[1].value, "0.1");
  EXPECT_EQ(problem.entries()[1].line, 3);
  const IniSection& box = ini.sections()[1];
  EXPECT_EQ(box.name(), "pliant.box.wall1");
  EXPECT_EQ(box.line(), 5);
  EXPECT_EQ(box.Get("empty_value").value, "");
  EXPECT_EQ(box.Get("size").line, 6);
  EXPECT_EQ(box.Get("size").Where(), "test.cfg:6");
}

TEST(IniFile, CommentsFullLineAndTrailing) {
  const IniFile ini = IniFile::Parse(
      "# full-line hash\n"
      "; full-line semicolon\n"
      "[a]   # comment after a header\n"
      "x = 1   # trailing comment, as OMPL.app files write them\n"
      "y = 2#no space needed\n"
      "   ; indented comment\n"
      "z = a;b\n",
      "c.cfg");
  const IniSection& a = ini.GetSection("a");
  EXPECT_EQ(a.entries().size(), 3u);
  EXPECT_EQ(a.Get("x").value, "1");
  EXPECT_EQ(a.Get("y").value, "2");
  EXPECT_EQ(a.Get("z").value, "a;b");  // ';' only starts full-line comments
}

TEST(IniFile, KeysAreCaseSensitive) {
  const IniFile ini = IniFile::Parse("[a]\nkey = 1\nKey = 2\n", "k.cfg");
  EXPECT_EQ(ini.GetSection("a").Get("key").value, "1");
  EXPECT_EQ(ini.GetSection("a").Get("Key").value, "2");
  EXPECT_EQ(ini.GetSection("a").Find("KEY"), nullptr);
}

TEST(IniFile, AcceptsCrlfAndByteOrderMark) {
  const IniFile ini = IniFile::Parse("\xEF\xBB\xBF[a]\r\nx = 1\r\n", "crlf.cfg");
  EXPECT_EQ(ini.GetSection("a").Get("x").value, "1");
}

TEST(IniFile, KeyBeforeAnySectionIsAnError) {
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Parse("\nx = 1\n[a]\n", "k.cfg"); }),
            "k.cfg:2: key 'x' appears before any [section]");
  EXPECT_NE(ConfigErrorOf([] {
              IniFile::Load(FixtureScenario("key_before_section.cfg"));
            }).find("key_before_section.cfg:2: key 'name'"),
            std::string::npos);
}

TEST(IniFile, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Parse("[a]\nx = 1\njust words\n", "m.cfg"); }),
            "m.cfg:3: malformed line 'just words' (expected 'key = value' or '[section]')");
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Parse("[a\n", "m.cfg"); }),
            "m.cfg:1: malformed section header '[a' (missing ']')");
  EXPECT_NE(ConfigErrorOf([] { IniFile::Parse("[]\n", "m.cfg"); }).find("m.cfg:1: malformed section name"),
            std::string::npos);
  EXPECT_NE(
      ConfigErrorOf([] { IniFile::Parse("[a]\nbad key = 1\n", "m.cfg"); }).find("m.cfg:2: malformed key 'bad key'"),
      std::string::npos);
  EXPECT_NE(ConfigErrorOf([] { IniFile::Parse("[a]\n= 1\n", "m.cfg"); }).find("m.cfg:2: malformed key ''"),
            std::string::npos);
}

TEST(IniFile, DuplicateKeysAndSectionsAreErrors) {
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Parse("[a]\nx = 1\n\nx = 2\n", "d.cfg"); }),
            "d.cfg:4: duplicate key 'x' in [a] (first at line 2)");
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Parse("[a]\n[b]\n[a]\n", "d.cfg"); }),
            "d.cfg:3: duplicate section [a] (first at line 1)");
}

TEST(IniFile, RepeatedKeysKeptInFileOrderWhenAsked) {
  IniParseOptions options;
  options.repeated_key_sections = {"planner"};
  const IniFile ini = IniFile::Parse(
      "[planner]\n"
      "rrtstar=\n"
      "rrtstar.name=RRT*\n"
      "rrtstar=\n"
      "rrtstar.name=RRT*prune\n"
      "[problem]\n"
      "[planner]\n"
      "trrt=\n",
      "p.cfg", options);
  const IniSection& planner = ini.GetSection("planner");
  ASSERT_EQ(planner.entries().size(), 5u);
  EXPECT_EQ(planner.entries()[0].key, "rrtstar");
  EXPECT_EQ(planner.entries()[1].value, "RRT*");
  EXPECT_EQ(planner.entries()[3].value, "RRT*prune");
  EXPECT_EQ(planner.entries()[3].line, 5);
  EXPECT_EQ(planner.entries()[4].key, "trrt");
  EXPECT_EQ(planner.entries()[4].line, 8);
  EXPECT_EQ(planner.Get("rrtstar.name").value, "RRT*");  // Find/Get return the first
  // Other sections still reject repeats.
  EXPECT_NE(ConfigErrorOf([&] { IniFile::Parse("[problem]\nx=1\nx=2\n", "p.cfg", options); }).find("duplicate key"),
            std::string::npos);
}

TEST(IniFile, TypedGettersAcceptGoodValues) {
  const IniFile ini = IniFile::Parse(
      "[a]\n"
      "d = -1.5e-3\n"
      "plus = +2\n"
      "inf = inf\n"
      "i = -42\n"
      "v = 0.1 0.2, 0.3\n"
      "n = 30,66,30\n"
      "t = true\n"
      "f = 0\n"
      "e = rigid\n",
      "t.cfg");
  const IniSection& a = ini.GetSection("a");
  EXPECT_EQ(a.Get("d").AsDouble(), -1.5e-3);
  EXPECT_EQ(a.Get("plus").AsDouble(), 2.0);
  EXPECT_TRUE(std::isinf(a.Get("inf").AsDouble(InfPolicy::kAllow)));
  EXPECT_EQ(a.Get("i").AsInt(), -42);
  EXPECT_EQ(a.Get("v").AsDoubles(3), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(a.Get("n").AsInts(3), (std::vector<int>{30, 66, 30}));
  EXPECT_TRUE(a.Get("t").AsBool());
  EXPECT_FALSE(a.Get("f").AsBool());
  EXPECT_EQ(a.Get("e").AsChoice({"free", "rigid", "infeasible"}), 1u);
}

TEST(IniFile, TypedGettersNameFileLineKeyAndValue) {
  const IniFile ini = IniFile::Parse(
      "[sec]\n"
      "d = 1.0abc\n"
      "nan = nan\n"
      "inf = inf\n"
      "big = 1e999\n"
      "i = 3.5\n"
      "huge = 99999999999\n"
      "v = 1 2\n"
      "w = 1 x 3\n"
      "b = maybe\n"
      "e = soft\n"
      "s =\n",
      "g.cfg");
  const IniSection& s = ini.GetSection("sec");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("d").AsDouble(); }), "g.cfg:2: [sec] d = '1.0abc': expected a number");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("nan").AsDouble(InfPolicy::kAllow); }),
            "g.cfg:3: [sec] nan = 'nan': NaN is not allowed");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("inf").AsDouble(); }), "g.cfg:4: [sec] inf = 'inf': must be finite");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("big").AsDouble(); }), "g.cfg:5: [sec] big = '1e999': number out of range");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("i").AsInt(); }), "g.cfg:6: [sec] i = '3.5': expected an integer");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("huge").AsInt(); }), "g.cfg:7: [sec] huge = '99999999999': integer out of range");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("v").AsDoubles(3); }), "g.cfg:8: [sec] v = '1 2': expected 3 numbers, got 2");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("w").AsDoubles(3); }),
            "g.cfg:9: [sec] w = '1 x 3': item 2 'x': expected a number");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("b").AsBool(); }),
            "g.cfg:10: [sec] b = 'maybe': expected true/false, 1/0, yes/no or on/off");
  EXPECT_EQ(ConfigErrorOf([&] {
              s.Get("e").AsChoice({"free", "rigid"});
            }),
            "g.cfg:11: [sec] e = 'soft': expected one of: free, rigid");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("s").AsString(); }), "g.cfg:12: [sec] s = '': expected a non-empty value");
  EXPECT_EQ(ConfigErrorOf([&] { s.Get("s").AsDouble(); }), "g.cfg:12: [sec] s = '': expected a number");
}

TEST(IniFile, MissingKeyAndSectionNameTheSectionAndKey) {
  const IniFile ini = IniFile::Parse("# c\n[pliant.grid]\nx = 1\n", "m.cfg");
  EXPECT_EQ(ConfigErrorOf([&] { ini.GetSection("pliant.grid").Get("resolution"); }),
            "m.cfg:2: [pliant.grid] is missing required key 'resolution'");
  EXPECT_EQ(ConfigErrorOf([&] { ini.GetSection("problem"); }), "m.cfg: missing required section [problem]");
}

TEST(IniFile, CheckAllConsumedReportsUnknownKeysAndSections) {
  const IniFile ini = IniFile::Parse("[a]\nknown = 1\nbogus = 2\n[b]\nx = 1\n", "u.cfg");
  const IniSection& a = ini.GetSection("a");
  EXPECT_TRUE(a.Has("bogus"));  // Has does not consume
  (void)a.Get("known");
  EXPECT_EQ(ConfigErrorOf([&] { a.CheckAllConsumed(); }), "u.cfg:3: unknown key 'bogus' in [a]");
  EXPECT_EQ(ConfigErrorOf([&] { ini.CheckAllConsumed(); }), "u.cfg:3: unknown key 'bogus' in [a]");
  (void)a.Get("bogus");
  EXPECT_EQ(ConfigErrorOf([&] { ini.CheckAllConsumed(); }), "u.cfg:4: unknown section [b]");
  ini.GetSection("b").entries()[0].MarkConsumed();
  EXPECT_NO_THROW(ini.CheckAllConsumed());
}

TEST(IniFile, OverridesReplaceOrAddAndSplitAtFirstColonAndEquals) {
  IniFile ini = IniFile::Parse("[problem]\nstart.x = 0\n[pliant.material.wall]\ndeformability = 0.5\n", "o.cfg");
  ini.ApplyOverrides({"problem:start.x=0.25", "pliant.material.wall:deformability = 0",
                      "problem:robot=a=b:c.dae"});
  const IniSection& problem = ini.GetSection("problem");
  EXPECT_EQ(problem.Get("start.x").value, "0.25");
  EXPECT_EQ(problem.Get("robot").value, "a=b:c.dae");
  EXPECT_EQ(ini.GetSection("pliant.material.wall").Get("deformability").value, "0");
  // Errors in overridden values name the override instead of a line.
  ini.ApplyOverrides({"problem:start.x=abc"});
  EXPECT_EQ(ConfigErrorOf([&] { problem.Get("start.x").AsDouble(); }),
            "o.cfg: override 'problem:start.x=abc': [problem] start.x = 'abc': expected a number");
  // A key nobody reads fails the consumption check, naming the override.
  ini.ApplyOverrides({"problem:strat.x=1"});
  (void)problem.Get("robot");
  EXPECT_EQ(ConfigErrorOf([&] { problem.CheckAllConsumed(); }),
            "o.cfg: override 'problem:strat.x=1': unknown key 'strat.x' in [problem]");
}

TEST(IniFile, BadOverridesAreErrors) {
  IniFile ini = IniFile::Parse("[problem]\nx = 1\n", "o.cfg");
  EXPECT_EQ(ConfigErrorOf([&] { ini.ApplyOverrides({"problem.x=1"}); }),
            "o.cfg: override 'problem.x=1': expected SECTION:KEY=VALUE, e.g. problem:start.x=0.1");
  EXPECT_EQ(ConfigErrorOf([&] { ini.ApplyOverrides({"problem:x"}); }),
            "o.cfg: override 'problem:x': expected SECTION:KEY=VALUE, e.g. problem:start.x=0.1");
  EXPECT_EQ(ConfigErrorOf([&] { ini.ApplyOverrides({"pliant.material.wall:deformability=0"}); }),
            "o.cfg: override 'pliant.material.wall:deformability=0': unknown section [pliant.material.wall] "
            "(not in the file)");
  EXPECT_EQ(ConfigErrorOf([&] { ini.ApplyOverrides({"problem:bad key=1"}); }),
            "o.cfg: override 'problem:bad key=1': malformed key 'bad key'");
  IniParseOptions options;
  options.repeated_key_sections = {"planner"};
  IniFile p = IniFile::Parse("[planner]\nrrt=\nrrt=\n", "p.cfg", options);
  EXPECT_NE(ConfigErrorOf([&] { p.ApplyOverrides({"planner:rrt=1"}); }).find("ambiguous"), std::string::npos);
}

TEST(IniFile, LoadRejectsMissingUnreadableEmptyAndBinaryFiles) {
  // A missing or unreadable file is a FileError; bad content a ConfigError.
  EXPECT_EQ(test::FileErrorOf([] { IniFile::Load("/nonexistent/x.cfg"); }),
            "/nonexistent/x.cfg: cannot open file: no such file");
  const std::string dir = std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios";
  EXPECT_EQ(test::FileErrorOf([&] { IniFile::Load(dir); }), dir + ": cannot read file: it is a directory");
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Load(FixtureScenario("empty.cfg")); }),
            FixtureScenario("empty.cfg") + ": file is empty");
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Load(FixtureScenario("comments_only.cfg")); }),
            FixtureScenario("comments_only.cfg") + ": no [section] in file");
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Load(FixtureScenario("binary_nul.cfg")); }),
            FixtureScenario("binary_nul.cfg") + ":2: NUL byte in line (binary file?)");
  try {
    IniFile::Load(FixtureScenario("binary_nul.cfg"));
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), FixtureScenario("binary_nul.cfg"));
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(IniFile, ConfigErrorsCarryFileLineSectionKeyAndValue) {
  const IniFile ini = IniFile::Parse("[pliant.grid]\nresolution = 0,5\nextra = 1\n", "g.cfg");
  const IniSection& grid = ini.GetSection("pliant.grid");
  try {
    grid.Get("resolution").AsDouble();  // a decimal comma is not a number, whatever the locale
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "g.cfg:2: [pliant.grid] resolution = '0,5': expected a number");
    EXPECT_EQ(e.file(), "g.cfg");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.section(), "pliant.grid");
    EXPECT_EQ(e.key(), "resolution");
    EXPECT_EQ(e.value(), "0,5");
  }
  try {
    grid.CheckAllConsumed();
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "extra");
    EXPECT_EQ(e.value(), "1");
  }
}

TEST(IniFile, ReadsOmplAppBenchmarkConfigs) {
  const std::filesystem::path root = std::filesystem::path(PLIANT_SHARED_DATA_DIR) / "omplapp";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "OMPL.app data not found at " << root;
  IniParseOptions options;
  options.repeated_key_sections = {"planner"};
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".cfg") continue;
    ++files;
    const IniFile ini = IniFile::Load(entry.path().string(), options);
    EXPECT_NE(ini.FindSection("problem"), nullptr) << entry.path();
    EXPECT_NE(ini.FindSection("benchmark"), nullptr) << entry.path();
    const IniSection* planner = ini.FindSection("planner");
    ASSERT_NE(planner, nullptr) << entry.path();
    EXPECT_FALSE(planner->entries().empty());
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace pliant::io
