// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `pliant bench`: every run of every planner config in its own child process (`pliant
/// bench-run`, re-executed from /proc/self/exe), results gathered into one OMPL `.log`.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <ompl/config.h>
#include <ompl/util/RandomNumbers.h>
#include <nlohmann/json.hpp>

#include <pliant/core/number_parser.h>
#include <pliant/io/atomic_file.h>
#include <pliant/io/benchmark_log.h>

#include "bench_internal.h"
#include "cli_support.h"
#include "commands.h"

extern char** environ;

namespace fs = std::filesystem;

namespace pliant::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint32_t kParentSeed = 1;

struct Shard {
  int index = 1;  // 1-based
  int count = 1;
};

Shard ParseShard(const std::string& text) {
  if (text.empty()) return {};
  const std::size_t slash = text.find('/');
  const std::optional<int> index = core::ParseInteger<int>(text.substr(0, slash));
  const std::optional<int> count =
      slash == std::string::npos ? std::nullopt : core::ParseInteger<int>(text.substr(slash + 1));
  PLIANT_THROW_UNLESS(index && count && *count >= 1 && *index >= 1 && *index <= *count,
                      "--shard expects I/N with 1 <= I <= N, got '" << text << "'");
  return {*index, *count};
}

// What became of one child process.
struct ChildOutcome {
  std::string out;          // its stdout
  bool killed = false;      // killed by us at the deadline
  int exit_code = -1;       // if it exited
  int signal = 0;           // if a signal ended it
  double elapsed = 0.0;     // wall time, s
  double max_rss_mb = 0.0;  // peak resident set, MB
};

// Spawns argv with stdout on a pipe (stderr to /dev/null unless verbose), reads it until EOF,
// and SIGKILLs the child once `deadline_s` seconds have passed.
ChildOutcome RunChild(const std::vector<std::string>& args, double deadline_s, bool verbose) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  if (!verbose) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const auto start = Clock::now();
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw std::runtime_error("cannot start '" + args[0] + "': " + std::strerror(rc));
  }
  ChildOutcome outcome;
  char buffer[4096];
  for (;;) {
    const double left = deadline_s - std::chrono::duration<double>(Clock::now() - start).count();
    if (left <= 0.0) {
      kill(pid, SIGKILL);
      outcome.killed = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min(left * 1000.0, 1000.0)) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = read(fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF (or error): the child closed stdout
    outcome.out.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  // Reap it; a child that closed stdout but lives on is still killed at the deadline.
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = wait4(pid, &status, outcome.killed ? 0 : WNOHANG, &usage);
    if (done == pid || (done < 0 && errno != EINTR)) break;
    if (done == 0 && std::chrono::duration<double>(Clock::now() - start).count() >= deadline_s) {
      kill(pid, SIGKILL);
      outcome.killed = true;
    } else if (done == 0) {
      usleep(5000);
    }
  }
  outcome.elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  outcome.max_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
  return outcome;
}

std::string SelfExecutable(const std::string& argv0) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? argv0 : exe.string();
}

std::string Word(std::string text) {
  for (char& c : text)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  return text.empty() ? "NO_NAME" : text;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return Word(name);
}

std::string LocalTime() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

std::string CpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.rfind("processor", 0) == 0) ++count;
    if (model.empty() && line.rfind("model name", 0) == 0) model = line.substr(line.find(':') + 1);
  }
  if (count == 0) return "";
  return "Model name:" + model + "\nCPU(s): " + std::to_string(count) + "\n";
}

std::string Duration(double s) {
  std::ostringstream out;
  const long total = std::lround(std::max(0.0, s));
  if (total >= 3600) out << total / 3600 << "h";
  if (total >= 60) out << (total % 3600) / 60 << "m";
  out << total % 60 << "s";
  return out.str();
}

// The log row of one run. Failures become unsolved rows with a status: never lost.
io::BenchmarkRun ToRun(const ChildOutcome& child, std::uint32_t seed, int run_index, double time_limit,
                       const std::string& label, std::string* path) {
  io::BenchmarkRun row;
  row["seed INTEGER"] = io::FormatLogValue(static_cast<std::int64_t>(seed));
  row["run index INTEGER"] = io::FormatLogValue(static_cast<std::int64_t>(run_index));
  // Peak RSS: the run's own VmHWM; for a run that died, wait4's ru_maxrss (which also counts
  // the parent's RSS at spawn time, so an upper bound).
  row["memory REAL"] = io::FormatLogValue(child.max_rss_mb);
  row["solved BOOLEAN"] = io::FormatLogValue(false);
  nlohmann::json j;
  std::string failure;
  try {
    j = nlohmann::json::parse(child.out);
  } catch (const std::exception&) {
    j = nlohmann::json::object();
  }
  if (child.killed) {
    failure = "killed after " + FormatNumber(child.elapsed) + " s (time limit " + FormatNumber(time_limit) + " s)";
  } else if (child.signal != 0) {
    failure = std::string("died of signal ") + std::to_string(child.signal) + " (" + strsignal(child.signal) + ")";
  } else if (j.contains("error")) {
    failure = j["error"].get<std::string>();
  } else if (child.exit_code != 0 || !j.contains("status")) {
    failure = "exited with code " + std::to_string(child.exit_code) + " without a result";
  }
  if (!failure.empty()) {
    std::cerr << (isatty(STDERR_FILENO) != 0 ? "\r\033[K" : "") << "pliant bench: " << label << ": " << failure << "\n";
    row["status ENUM"] = std::to_string(static_cast<int>(child.killed ? io::RunStatus::kAbort : io::RunStatus::kCrash));
    row["time REAL"] = io::FormatLogValue(child.killed ? child.elapsed : j.value("time", child.elapsed));
    return row;
  }
  const auto real = [&](const nlohmann::json& o, const char* key, const char* column) {
    if (o.contains(key) && o[key].is_number()) row[column] = io::FormatLogValue(o[key].get<double>());
  };
  const auto integer = [&](const nlohmann::json& o, const char* key, const char* column) {
    if (o.contains(key) && o[key].is_number()) row[column] = io::FormatLogValue(o[key].get<std::int64_t>());
  };
  row["status ENUM"] = std::to_string(j["status"].get<int>());
  row["solved BOOLEAN"] = io::FormatLogValue(j["exact"].get<bool>());
  real(j, "time", "time REAL");
  real(j, "memory_mb", "memory REAL");
  integer(j, "graph_states", "graph states INTEGER");
  integer(j, "graph_motions", "graph motions INTEGER");
  real(j, "valid_segment_fraction", "valid segment fraction REAL");
  if (j.contains("solution")) {
    const nlohmann::json& s = j["solution"];
    row["approximate solution BOOLEAN"] = io::FormatLogValue(s["approximate"].get<bool>());
    row["correct solution BOOLEAN"] = io::FormatLogValue(s["correct"].get<bool>());
    real(s, "length", "solution length REAL");
    real(s, "clearance", "solution clearance REAL");
    real(s, "smoothness", "solution smoothness REAL");
    integer(s, "segments", "solution segments INTEGER");
    real(s, "difference", "solution difference REAL");
    real(s, "deformation_cost", "deformation cost REAL");
    real(s, "deformation_cost_per_state", "deformation cost per state REAL");
    real(s, "integral_cost", "integral cost REAL");
    real(s, "best_cost", "best cost REAL");
    if (path != nullptr && s.contains("path")) *path = s["path"].get<std::string>();
  }
  return row;
}

// Planner configs selected by --planner (key, alias or log name); all if none given.
bool Selected(const io::BenchmarkPlanner& p, const BenchPlanner& built, const std::vector<std::string>& filter) {
  if (filter.empty()) return true;
  for (const std::string& f : filter)
    if (f == p.planner || (!p.alias.empty() && f == p.alias) || f == built.log_name || f == built.planner->getName())
      return true;
  return false;
}

struct PlannedRun {
  std::size_t config = 0;  // planner config index
  int run = 0;             // run index
  std::uint32_t seed = 0;
};

// The config with the command line's --runs and --time applied.
io::BenchmarkConfig LoadConfig(const BenchOptions& options) {
  PLIANT_THROW_UNLESS(options.runs >= 0, "--runs must be >= 1 (0: the config's run_count), got " << options.runs);
  PLIANT_THROW_UNLESS(options.runs <= io::kMaxRunCount,
                      "--runs must be <= " << io::kMaxRunCount << " (runs are planned up front), got " << options.runs);
  PLIANT_THROW_UNLESS(options.time >= 0.0 && std::isfinite(options.time),
                      "--time must be finite and > 0 (0: the config's time_limit), got " << options.time);
  io::BenchmarkConfig config = io::LoadBenchmarkConfig(options.config, options.defines, BenchPlannerNames());
  if (options.runs > 0) config.benchmark.run_count = options.runs;
  if (options.time > 0.0) config.benchmark.time_limit = options.time;
  return config;
}

// Every planner config built once: bad parameters fail before any run, and the log's common
// properties come from the set-up planners, as in OMPL's Benchmark. `selected` marks those
// --planner picks; a --planner matching none is an error.
std::vector<BenchPlanner> BuildPlanners(const io::BenchmarkConfig& config, const BenchOptions& options,
                                        std::vector<bool>* selected) {
  std::vector<BenchPlanner> built;
  for (std::size_t k = 0; k < config.planners.size(); ++k) {
    built.push_back(MakeBenchPlanner(config, k));
    selected->push_back(Selected(config.planners[k], built.back(), options.planners));
  }
  for (const std::string& f : options.planners) {
    bool any = false;
    for (std::size_t k = 0; k < built.size(); ++k) any = any || Selected(config.planners[k], built[k], {f});
    PLIANT_THROW_UNLESS(any, "--planner '" << f << "' matches no planner config of " << options.config);
  }
  return built;
}

// The global run index g = k * run_count + r orders all runs of the config; shard I/N keeps
// those with g mod N == I - 1.
std::vector<PlannedRun> PlanRuns(const io::BenchmarkConfig& config, const std::vector<bool>& selected, Shard shard) {
  const io::BenchmarkSettings& b = config.benchmark;
  std::vector<PlannedRun> plan;
  for (std::size_t k = 0; k < config.planners.size(); ++k)
    for (int r = 0; r < b.run_count; ++r) {
      const std::size_t g = k * static_cast<std::size_t>(b.run_count) + static_cast<std::size_t>(r);
      if (selected[k] && g % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index - 1))
        plan.push_back({k, r, io::RunSeed(b.seed, k, static_cast<std::size_t>(r))});
    }
  return plan;
}

// --out, or <output>/<config stem>[.shardIofN].log; its folder is created.
std::string LogFile(const BenchOptions& options, const io::BenchmarkConfig& config, Shard shard) {
  std::string out = options.out;
  if (out.empty()) {
    const std::string stem = fs::path(config.source).stem().string();
    const std::string file = options.shard.empty() ? stem + ".log"
                                                   : stem + ".shard" + std::to_string(shard.index) + "of" +
                                                         std::to_string(shard.count) + ".log";
    out = (fs::path(config.benchmark.output) / file).string();
  }
  const fs::path dir = fs::path(out).parent_path();
  CreateOutputFolder(dir.string());
  return out;
}

// The log's header, experiment properties and one entry per selected planner config (no runs
// yet); `log_index[k]` is config k's entry.
io::BenchmarkLog LogHeader(const io::BenchmarkConfig& config, const std::vector<BenchPlanner>& built,
                           const std::vector<bool>& selected, Shard shard, std::vector<std::size_t>* log_index) {
  const io::BenchmarkSettings& b = config.benchmark;
  io::BenchmarkLog log;
  log.ompl_version = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                     std::to_string(OMPL_PATCH_VERSION);  // Debian's OMPL_VERSION string is empty
  log.experiment = Word(config.scenario.problem.name);
  log.hostname = HostName();
  log.start_time = LocalTime();
  log.cpu_info = CpuInfo();
  log.seed = b.seed;
  log.time_limit = b.time_limit;
  log.memory_limit = b.mem_limit;
  log.run_count = b.run_count;
  log.properties = {{"config", "TEXT", Word(fs::path(config.source).filename().string())},
                    {"objective", "TEXT", b.sensitivities.empty() ? b.objective : std::string("learned")},
                    {"p", "REAL", io::FormatLogValue(b.p)},
                    {"variant", "TEXT", b.variant},
                    {"base seed", "INTEGER", std::to_string(b.seed)},
                    {"shard", "INTEGER", std::to_string(shard.index)},
                    {"shards", "INTEGER", std::to_string(shard.count)}};
  std::ostringstream setup_text;
  setup_text << "pliant bench " << config.source << " (scenario " << config.scenario.source << ")\n";
  if (!built.empty()) built.front().setup().print(setup_text);
  setup_text << "Properties of benchmarked planners:\n";
  log_index->assign(built.size(), 0);
  for (std::size_t k = 0; k < built.size(); ++k) {
    if (!selected[k]) continue;
    built[k].planner->printProperties(setup_text);
    built[k].planner->printSettings(setup_text);
    (*log_index)[k] = log.planners.size();
    log.planners.push_back({built[k].log_name, built[k].common, {}});
  }
  std::string setup = setup_text.str();
  for (std::size_t at = setup.find("\n|>>>"); at != std::string::npos; at = setup.find("\n|>>>", at))
    setup[at + 1] = ' ';  // a line starting "|>>>" would end the log's setup block
  log.setup = setup;
  return log;
}

// The `pliant bench-run` command line of one run.
std::vector<std::string> ChildArgs(const std::string& exe, const io::BenchmarkConfig& config, const PlannedRun& run,
                                   const BenchOptions& options) {
  const io::BenchmarkSettings& b = config.benchmark;
  std::vector<std::string> args = {exe, "bench-run", config.source, "--index", std::to_string(run.config),
                                   "--run", std::to_string(run.run), "--seed", std::to_string(run.seed),
                                   "--time", io::FormatLogValue(b.time_limit), "--mem-limit",
                                   io::FormatLogValue(b.mem_limit)};
  for (const std::string& d : options.defines) args.insert(args.end(), {"-D", d});
  if (b.save_paths != io::SavePaths::kNone) args.push_back("--save-path");
  if (options.verbose) args.push_back("--verbose");
  return args;
}

// The progress line on a terminal: "[i/n] label, ETA".
void ShowProgress(std::size_t i, std::size_t n, const std::string& label, Clock::time_point t0) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cerr << "\r\033[K[" << i << "/" << n << "] " << label;
  if (i > 0) std::cerr << ", ETA " << Duration(elapsed / double(i) * double(n - i));
  std::cerr << std::flush;
}

// Saved solution paths: every one (save_paths = all), or each planner config's shortest exact one.
class PathKeeper {
 public:
  PathKeeper(const io::BenchmarkConfig& config, const std::vector<BenchPlanner>& built, fs::path dir)
      : mode_(config.benchmark.save_paths), stem_(fs::path(config.source).stem().string()), built_(built),
        dir_(std::move(dir)), shortest_(built.size(), {INFINITY, ""}) {}

  void Add(const PlannedRun& run, const io::BenchmarkRun& row, const std::string& path) {
    if (path.empty()) return;
    if (mode_ == io::SavePaths::kAll) {
      Write(built_[run.config], std::to_string(run.run), path);
      return;
    }
    const auto length = row.find("solution length REAL");
    const auto solved = row.find("solved BOOLEAN");
    if (length == row.end() || solved == row.end() || solved->second != "1") return;
    const std::optional<double> l = core::ParseDouble(length->second);  // written by bench-run
    if (l && *l < shortest_[run.config].first) shortest_[run.config] = {*l, path};
  }

  void WriteShortest() const {
    for (std::size_t k = 0; k < built_.size(); ++k)
      if (!shortest_[k].second.empty()) Write(built_[k], "shortest", shortest_[k].second);
  }

 private:
  void Write(const BenchPlanner& planner, const std::string& tag, const std::string& path) const {
    std::string name = planner.planner->getName();
    for (std::size_t at = name.find('*'); at != std::string::npos; at = name.find('*', at))
      name.replace(at, 1, "star");  // "PRM*" → PRMstar: no glob characters in file names
    const std::string file = stem_ + "_" + name + "_" + tag + ".path";
    WriteFileAtomically((dir_ / file).string(), [&](std::ostream& o) { o << path; });
  }

  io::SavePaths mode_;
  std::string stem_;
  const std::vector<BenchPlanner>& built_;
  fs::path dir_;
  std::vector<std::pair<double, std::string>> shortest_;
};

}  // namespace

int RunBench(const BenchOptions& options, const std::string& argv0) {
  RouteOmplLogToStderr(options.verbose);
  // Runs are seeded in their own processes. This seed makes the parent's set-up (OMPL samples
  // projection cell sizes, which the log's common properties show) the same in every shard, so
  // the planner configs of merged shards match.
  ompl::RNG::setSeed(kParentSeed);
  const Shard shard = ParseShard(options.shard);
  const io::BenchmarkConfig config = LoadConfig(options);
  std::vector<bool> selected;
  const std::vector<BenchPlanner> built = BuildPlanners(config, options, &selected);
  const std::vector<PlannedRun> plan = PlanRuns(config, selected, shard);
  const std::string out = LogFile(options, config, shard);
  { io::AtomicFile preflight(out); }  // a log that cannot be written fails now, not after every run
  std::vector<std::size_t> log_index;
  io::BenchmarkLog log = LogHeader(config, built, selected, shard, &log_index);

  // Runs, one process each, in order.
  const std::string exe = SelfExecutable(argv0);
  const bool tty = isatty(STDERR_FILENO) != 0;
  PathKeeper paths(config, built, fs::path(out).parent_path());
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlannedRun& run = plan[i];
    const std::string label = built[run.config].log_name + " run " + std::to_string(run.run);
    if (tty) ShowProgress(i, plan.size(), label, t0);
    const ChildOutcome child =
        RunChild(ChildArgs(exe, config, run, options), config.benchmark.time_limit + config.benchmark.grace,
                 options.verbose);
    std::string path;
    io::BenchmarkRun row = ToRun(child, run.seed, run.run, config.benchmark.time_limit, label, &path);
    paths.Add(run, row, path);
    log.planners[log_index[run.config]].runs.push_back(std::move(row));
  }
  if (tty) std::cerr << "\r\033[K";
  paths.WriteShortest();
  log.total_duration = std::chrono::duration<double>(Clock::now() - t0).count();
  WriteFileAtomically(out, [&](std::ostream& o) { io::WriteBenchmarkLog(log, o); });
  std::cout << "wrote " << out << " (" << plan.size() << " runs of " << log.planners.size() << " planner configs"
            << (options.shard.empty() ? "" : ", shard " + options.shard) << ")\n";
  return 0;
}

}  // namespace pliant::cli
