// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Benchmark config reader: `[benchmark]` and `[planner]` as in OMPL.app 1.5.2, the scenario by
/// reference or inline (ReadScenario), and the per-run seed.
#include <pliant/io/benchmark_config.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario_internal.h"

namespace fs = std::filesystem;

namespace pliant::io {
namespace {

constexpr const char* kScenarioKey = "pliant.scenario";
constexpr const char* kSensitivitiesKey = "pliant.sensitivities";

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

const std::vector<std::string>& BenchmarkKeys() {
  static const std::vector<std::string> keys = {
      "time_limit",  "mem_limit",    "run_count",        "output",      "save_paths",
      "simplify",    kScenarioKey,   "pliant.objective", "pliant.p",    "pliant.variant",
      "pliant.seed", "pliant.grace", kSensitivitiesKey,  "pliant.risk", "pliant.cvar_alpha"};
  return keys;
}

// `path` relative to the folder of `config` (absolute paths stay).
std::string Resolve(const std::string& config, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  const fs::path folder = fs::path(config).parent_path();
  return (folder / p).lexically_normal().string();
}

bool IsAliasChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == '+' || c == '*';  // '*': OMPL.app's own configs name "PRM*", "RRT*"
}

BenchmarkSettings ReadBenchmarkSection(const IniSection& s, const std::string& config_file) {
  s.MarkConsumed();
  for (const IniEntry& e : s.entries()) {
    const auto& keys = BenchmarkKeys();
    if (std::find(keys.begin(), keys.end(), e.key) == keys.end())
      e.Fail("unknown key in [benchmark] (known: " + Join(keys) + ")");
  }
  BenchmarkSettings b;
  const IniEntry& time = s.Get("time_limit");
  b.time_limit = time.AsDouble();
  if (!(b.time_limit > 0.0)) time.Fail("time_limit must be > 0 seconds");
  const IniEntry& mem = s.Get("mem_limit");
  b.mem_limit = mem.AsDouble();
  if (!(b.mem_limit > 0.0)) mem.Fail("mem_limit must be > 0 MB");
  const IniEntry& runs = s.Get("run_count");
  b.run_count = runs.AsInt();
  if (b.run_count < 1)
    runs.Fail("run_count must be >= 1 (OMPL's 0, 'as many runs as fit in time_limit', is not supported)");
  if (b.run_count > kMaxRunCount)
    runs.Fail("run_count must be <= " + std::to_string(kMaxRunCount) + " (runs are planned up front)");
  b.output = fs::path(config_file).parent_path().lexically_normal().string();
  if (const IniEntry* e = s.Find("output")) b.output = Resolve(config_file, e->AsString());
  if (const IniEntry* e = s.Find("save_paths")) {
    const std::size_t choice = e->AsChoice({"none", "all", "shortest", "best"});
    b.save_paths = choice == 0 ? SavePaths::kNone : choice == 1 ? SavePaths::kAll : SavePaths::kShortest;
  }
  if (const IniEntry* e = s.Find("simplify")) {
    if (e->AsBool())
      e->Fail(
          "pliant bench measures each planner's unmodified path (OMPL 1.5.2's simplifier ignores the "
          "objective and can raise the cost); set simplify = 0 or remove the key");
  }
  if (const IniEntry* e = s.Find(kScenarioKey)) b.scenario_file = Resolve(config_file, e->AsString());
  if (const IniEntry* e = s.Find("pliant.objective"))
    b.objective = std::vector<std::string>{"auto", "weighted", "work", "integral"}.at(
        e->AsChoice({"auto", "weighted", "work", "integral"}));
  if (const IniEntry* e = s.Find("pliant.p")) {
    b.p = e->AsDouble();
    if (b.p < 0.0 || b.p > 1.0) e->Fail("the Pareto weight p must be in [0, 1]");
  }
  if (const IniEntry* e = s.Find("pliant.variant"))
    b.variant = e->AsChoice({"swept", "per_state"}) == 0 ? "swept" : "per_state";
  if (const IniEntry* e = s.Find("pliant.seed")) {
    const int seed = e->AsInt();
    if (seed < 0) e->Fail("the base seed must be in [0, 2147483647]");
    b.seed = static_cast<std::uint32_t>(seed);
  }
  if (const IniEntry* e = s.Find("pliant.grace")) {
    b.grace = e->AsDouble();
    if (b.grace < 0.0) e->Fail("pliant.grace must be >= 0 seconds");
  }
  // The learned objective (pliant plan --sensitivities): the weighted swept-once objective.
  if (const IniEntry* e = s.Find(kSensitivitiesKey)) {
    b.sensitivities = Resolve(config_file, e->AsString());
    if (b.variant != "swept") e->Fail("the learned objective charges each cell once: set pliant.variant = swept");
  }
  if (const IniEntry* e = s.Find("pliant.risk")) {
    if (b.sensitivities.empty()) e->Fail("pliant.risk needs pliant.sensitivities");
    b.risk = std::vector<std::string>{"mean", "worst", "cvar"}.at(e->AsChoice({"mean", "worst", "cvar"}));
  }
  if (const IniEntry* e = s.Find("pliant.cvar_alpha")) {
    if (b.risk != "cvar") e->Fail("pliant.cvar_alpha needs pliant.sensitivities and pliant.risk = cvar");
    b.cvar_alpha = e->AsDouble();
    if (!(b.cvar_alpha > 0.0 && b.cvar_alpha <= 1.0)) e->Fail("the CVaR tail fraction must be in (0, 1]");
  }
  return b;
}

BenchmarkSetting ToSetting(const IniEntry& e, std::string key) {
  return BenchmarkSetting{std::move(key), e.value, e.file, e.line};
}

void CheckContextValue(const IniEntry& e, const std::string& key) {
  if (key == "objective.threshold") (void)e.AsDouble();
  if (key == "longest_valid_segment_fraction") {
    const double v = e.AsDouble();
    if (!(v > 0.0 && v <= 1.0)) e.Fail("must be in (0, 1]");
  }
  if (key == "valid_segment_count_factor" && e.AsInt() < 1) e.Fail("must be >= 1");
  if (key == "projection.cellsize_factor" && !(e.AsDouble() > 0.0)) e.Fail("must be > 0");
  if (key == "sampler") (void)e.AsChoice({"uniform", "gaussian", "obstacle_based", "max_clearance", "bridge_test"});
}

// OMPL.app's [planner] rules (BenchmarkOptions.cpp): `p =` adds a config of planner p;
// `p.param = v` sets a parameter of the last config of p (adding one if there is none);
// `p.name = Alias` renames it; `problem.key = v` overrides the context of the most recent
// config, or of the next one if none exists yet. pliant adds `p.pliant.p = w` (the last
// config's Pareto weight).
std::vector<BenchmarkPlanner> ReadPlannerSections(const IniFile& ini, const std::vector<std::string>& known) {
  std::vector<BenchmarkPlanner> planners;
  std::vector<BenchmarkSetting> pending_context;
  const IniSection* first = nullptr;
  const auto add = [&](const IniEntry& e, const std::string& planner) -> BenchmarkPlanner& {
    if (!known.empty() && std::find(known.begin(), known.end(), planner) == known.end())
      e.Fail("unknown planner '" + planner + "' (known: " + Join(known) + ")");
    if (planners.size() >= static_cast<std::size_t>(kMaxPlannerConfigs))
      e.Fail("more than " + std::to_string(kMaxPlannerConfigs) +
             " planner configs (each builds its problem before the first run)");
    BenchmarkPlanner p;
    p.planner = planner;
    p.file = e.file;
    p.line = e.line;
    p.context = std::move(pending_context);
    pending_context.clear();
    planners.push_back(std::move(p));
    return planners.back();
  };
  const auto last_of = [&](const IniEntry& e, const std::string& planner) -> BenchmarkPlanner& {
    for (auto it = planners.rbegin(); it != planners.rend(); ++it)
      if (it->planner == planner) return *it;
    return add(e, planner);
  };
  for (const IniSection& s : ini.sections()) {
    if (s.name() != "planner") continue;
    s.MarkConsumed();
    if (first == nullptr) first = &s;
    for (const IniEntry& e : s.entries()) {
      e.MarkConsumed();
      const std::size_t dot = e.key.find('.');
      const std::string head = e.key.substr(0, dot);
      const std::string tail = dot == std::string::npos ? "" : e.key.substr(dot + 1);
      if (dot != std::string::npos && tail.empty()) e.Fail("expected <planner>.<parameter>");
      if (head == "problem") {
        const auto& keys = PlannerContextKeys();
        if (std::find(keys.begin(), keys.end(), tail) == keys.end())
          e.Fail("unknown per-planner problem key '" + tail + "' (known: " + Join(keys) + ")");
        CheckContextValue(e, tail);
        (planners.empty() ? pending_context : planners.back().context).push_back(ToSetting(e, tail));
      } else if (dot == std::string::npos) {
        if (!e.value.empty()) e.Fail("a planner line takes an empty value ('" + e.key + " =')");
        add(e, head);
      } else if (tail == "name") {
        const std::string alias = e.AsString();
        if (!std::all_of(alias.begin(), alias.end(), IsAliasChar))
          e.Fail("a planner name may use letters, digits and _ - . + * only");
        last_of(e, head).alias = alias;
      } else if (tail.rfind("pliant.", 0) == 0) {
        // pliant's per-config keys; everything else after `<planner>.` is an OMPL parameter.
        if (tail != "pliant.p") e.Fail("unknown per-planner pliant key '" + tail + "' (known: pliant.p)");
        BenchmarkPlanner& p = last_of(e, head);
        if (p.p) e.Fail("pliant.p set twice for this planner config (first at line " + std::to_string(p.p_line) + ")");
        const double weight = e.AsDouble();
        if (!(weight >= 0.0 && weight <= 1.0)) e.Fail("the Pareto weight p must be in [0, 1]");
        p.p = weight;
        p.p_line = e.line;
      } else {
        BenchmarkPlanner& p = last_of(e, head);
        for (const BenchmarkSetting& other : p.params)
          if (other.key == tail)
            e.Fail("parameter set twice for this planner config (first at line " + std::to_string(other.line) + ")");
        p.params.push_back(ToSetting(e, tail));
      }
    }
  }
  if (first == nullptr) throw ConfigError(ini.name() + ": missing section [planner]", ini.name(), 0);
  if (!pending_context.empty()) {
    const BenchmarkSetting& c = pending_context.front();
    throw ConfigError(c.file + ":" + std::to_string(c.line) + ": [planner] problem." + c.key + " = '" + c.value +
                          "': no planner follows it",
                      c.file, c.line);
  }
  if (planners.empty()) first->Fail("lists no planners (add e.g. 'trrt =')");
  return planners;
}

// Overrides of [benchmark]/[planner] go to the config, the rest to the scenario.
void SplitOverrides(const std::vector<std::string>& all, std::vector<std::string>* config,
                    std::vector<std::string>* scenario) {
  for (const std::string& o : all) {
    const std::string section = o.substr(0, o.find(':'));
    const bool ours = section == "benchmark" || section == "planner";
    (ours ? config : scenario)->push_back(o);
  }
}

BenchmarkConfig ReadWithOverrides(IniFile ini, const std::vector<std::string>& overrides,
                                  const std::vector<std::string>& known) {
  std::vector<std::string> config_overrides, scenario_overrides;
  SplitOverrides(overrides, &config_overrides, &scenario_overrides);
  ini.ApplyOverrides(config_overrides);
  const IniSection* benchmark = ini.FindSection("benchmark");
  const bool referenced = benchmark != nullptr && benchmark->Has(kScenarioKey);
  if (!referenced) ini.ApplyOverrides(scenario_overrides);
  BenchmarkConfig config =
      ReadBenchmarkConfig(ini, referenced ? scenario_overrides : std::vector<std::string>{}, known);
  ini.CheckAllConsumed();
  return config;
}

}  // namespace

const std::vector<std::string>& PlannerContextKeys() {
  static const std::vector<std::string> keys = {"longest_valid_segment_fraction", "valid_segment_count_factor",
                                                "projection.cellsize_factor", "sampler", "objective.threshold"};
  return keys;
}

BenchmarkConfig ReadBenchmarkConfig(const IniFile& ini, const std::vector<std::string>& scenario_overrides,
                                    const std::vector<std::string>& known_planners) {
  BenchmarkConfig config;
  config.source = ini.name();
  config.benchmark = ReadBenchmarkSection(ini.GetSection("benchmark"), ini.name());
  const std::string& scenario_file = config.benchmark.scenario_file;
  if (!scenario_file.empty()) {
    const IniEntry* key = ini.GetSection("benchmark").Find(kScenarioKey);
    if (ini.FindSection("problem") != nullptr)
      key->Fail("the config has its own [problem]; give the scenario inline or by reference, not both");
    if (!fs::is_regular_file(scenario_file))
      throw FileError(scenario_file, "no such scenario file (named at " + key->Where() + ": [benchmark] " + key->key +
                                         " = '" + key->value + "')");
    if (IsRobotScenario(scenario_file)) {
      config.robot = LoadRobotScenario(scenario_file, scenario_overrides);
      config.scenario.source = config.robot->source;
      config.scenario.problem.name = config.robot->name;
    } else {
      config.scenario = LoadScenario(scenario_file, scenario_overrides);
    }
  } else {
    if (!scenario_overrides.empty())
      throw ConfigError(ini.name() + ": the scenario is inline; apply the overrides to the file instead ('" +
                            scenario_overrides.front() + "')",
                        ini.name(), 0);
    config.scenario = ReadScenario(ini);
  }
  // `[problem] objective` is OMPL.app's key; `pliant.objective` names the same choice.
  const std::string& problem_objective = config.scenario.problem.objective;
  if (!problem_objective.empty()) {
    const std::vector<std::string> choices = {"auto",      "weighted",          "work",
                                              "integral",  "length",            "max min clearance",
                                              "max_min_clearance", "mechanical work", "mechanical_work"};
    const std::string where = config.scenario.source + ": [problem] objective = '" + problem_objective + "': ";
    if (std::find(choices.begin(), choices.end(), problem_objective) == choices.end())
      throw ConfigError(where + "pliant bench supports " + Join(choices), config.scenario.source, 0);
    const IniEntry* ours = ini.GetSection("benchmark").Find("pliant.objective");
    if (ours != nullptr && ours->value != problem_objective)
      ours->Fail("contradicts [problem] objective = " + problem_objective);
    config.benchmark.objective = problem_objective;
  }
  if (!config.benchmark.sensitivities.empty() && config.benchmark.objective != "auto" &&
      config.benchmark.objective != "weighted")
    ini.GetSection("benchmark")
        .Find(kSensitivitiesKey)
        ->Fail("the learned objective is weighted; the config asks for the " + config.benchmark.objective +
               " objective");
  config.planners = ReadPlannerSections(ini, known_planners);
  return config;
}

BenchmarkConfig ParseBenchmarkConfig(const std::string& text, const std::string& name,
                                     const std::vector<std::string>& overrides,
                                     const std::vector<std::string>& known_planners) {
  return ReadWithOverrides(IniFile::Parse(text, name, internal::ScenarioIniOptions()), overrides, known_planners);
}

BenchmarkConfig LoadBenchmarkConfig(const std::string& path, const std::vector<std::string>& overrides,
                                    const std::vector<std::string>& known_planners) {
  return ReadWithOverrides(IniFile::Load(path, internal::ScenarioIniOptions()), overrides, known_planners);
}

std::uint32_t RunSeed(std::uint32_t base_seed, std::size_t config_index, std::size_t run_index) {
  // SplitMix64 (Steele, Lea, Flood 2014): a bijective 64-bit finalizer.
  const auto mix = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  std::uint64_t z = mix(base_seed);
  z = mix(z ^ static_cast<std::uint64_t>(config_index));
  z = mix(z ^ static_cast<std::uint64_t>(run_index));
  const auto seed = static_cast<std::uint32_t>(z >> 33);  // 31 bits: fits every signed column
  return seed == 0 ? 1 : seed;
}

}  // namespace pliant::io
