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
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  in >> s.index >> slash >> s.count;
  PLIANT_THROW_UNLESS(in && in.peek() == EOF && slash == '/' && s.count >= 1 && s.index >= 1 && s.index <= s.count,
                      "--shard expects I/N with 1 <= I <= N, got '" << text << "'");
  return s;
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

}  // namespace

int RunBench(const BenchOptions& options, const std::string& argv0) {
  RouteOmplLogToStderr(options.verbose);
  // Runs are seeded in their own processes. This seed makes the parent's set-up (OMPL samples
  // projection cell sizes, which the log's common properties show) the same in every shard, so
  // the planner configs of merged shards match.
  ompl::RNG::setSeed(kParentSeed);
  const Shard shard = ParseShard(options.shard);
  PLIANT_THROW_UNLESS(options.runs >= 0, "--runs must be >= 1, got " << options.runs);
  PLIANT_THROW_UNLESS(options.time >= 0.0 && std::isfinite(options.time), "--time must be > 0, got " << options.time);
  io::BenchmarkConfig config = io::LoadBenchmarkConfig(options.config, options.defines, BenchPlannerNames());
  io::BenchmarkSettings& b = config.benchmark;
  if (options.runs > 0) b.run_count = options.runs;
  if (options.time > 0.0) b.time_limit = options.time;

  // Build every planner config once here: bad parameters fail before any run, and the log's
  // common properties come from the set-up planners, as in OMPL's Benchmark.
  std::vector<BenchPlanner> built;
  std::vector<bool> selected;
  for (std::size_t k = 0; k < config.planners.size(); ++k) {
    built.push_back(MakeBenchPlanner(config, k));
    selected.push_back(Selected(config.planners[k], built.back(), options.planners));
  }
  for (const std::string& f : options.planners) {
    bool any = false;
    for (std::size_t k = 0; k < built.size(); ++k) any = any || Selected(config.planners[k], built[k], {f});
    PLIANT_THROW_UNLESS(any, "--planner '" << f << "' matches no planner config of " << options.config);
  }

  // The global run index g = k * run_count + r orders all runs of the config; shard I/N keeps
  // those with g mod N == I - 1.
  std::vector<PlannedRun> plan;
  for (std::size_t k = 0; k < config.planners.size(); ++k)
    for (int r = 0; r < b.run_count; ++r) {
      const std::size_t g = k * static_cast<std::size_t>(b.run_count) + static_cast<std::size_t>(r);
      if (selected[k] && g % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index - 1))
        plan.push_back({k, r, io::RunSeed(b.seed, k, static_cast<std::size_t>(r))});
    }

  const std::string stem = fs::path(config.source).stem().string();
  std::string out = options.out;
  if (out.empty()) {
    const std::string file = options.shard.empty() ? stem + ".log"
                                                   : stem + ".shard" + std::to_string(shard.index) + "of" +
                                                         std::to_string(shard.count) + ".log";
    out = (fs::path(b.output) / file).string();
  }
  const fs::path out_dir = fs::path(out).parent_path();
  if (!out_dir.empty()) fs::create_directories(out_dir);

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
                    {"objective", "TEXT", b.objective},
                    {"p", "REAL", io::FormatLogValue(b.p)},
                    {"variant", "TEXT", b.variant},
                    {"base seed", "INTEGER", std::to_string(b.seed)},
                    {"shard", "INTEGER", std::to_string(shard.index)},
                    {"shards", "INTEGER", std::to_string(shard.count)}};
  std::ostringstream setup_text;
  setup_text << "pliant bench " << config.source << " (scenario " << config.scenario.source << ")\n";
  if (!built.empty()) built.front().problem.setup->print(setup_text);
  setup_text << "Properties of benchmarked planners:\n";
  std::vector<std::size_t> log_index(built.size(), 0);
  for (std::size_t k = 0; k < built.size(); ++k) {
    if (!selected[k]) continue;
    built[k].planner->printProperties(setup_text);
    built[k].planner->printSettings(setup_text);
    log_index[k] = log.planners.size();
    log.planners.push_back({built[k].log_name, built[k].common, {}});
  }
  std::string setup = setup_text.str();
  for (std::size_t at = setup.find("\n|>>>"); at != std::string::npos; at = setup.find("\n|>>>", at))
    setup[at + 1] = ' ';
  log.setup = setup;

  // Runs, one process each, in order.
  const std::string exe = SelfExecutable(argv0);
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::vector<std::pair<double, std::string>> shortest(built.size(), {INFINITY, ""});
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlannedRun& run = plan[i];
    std::vector<std::string> args = {exe,
                                     "bench-run",
                                     config.source,
                                     "--index",
                                     std::to_string(run.config),
                                     "--run",
                                     std::to_string(run.run),
                                     "--seed",
                                     std::to_string(run.seed),
                                     "--time",
                                     io::FormatLogValue(b.time_limit),
                                     "--mem-limit",
                                     io::FormatLogValue(b.mem_limit)};
    for (const std::string& d : options.defines) args.insert(args.end(), {"-D", d});
    if (b.save_paths != io::SavePaths::kNone) args.push_back("--save-path");
    if (options.verbose) args.push_back("--verbose");
    const std::string label = built[run.config].log_name + " run " + std::to_string(run.run);
    if (tty) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      std::cerr << "\r\033[K[" << i << "/" << plan.size() << "] " << label;
      if (i > 0) std::cerr << ", ETA " << Duration(elapsed / double(i) * double(plan.size() - i));
      std::cerr << std::flush;
    }
    const ChildOutcome child = RunChild(args, b.time_limit + b.grace, options.verbose);
    std::string path;
    io::BenchmarkRun row = ToRun(child, run.seed, run.run, b.time_limit, label, &path);
    if (!path.empty()) {
      const std::string file =
          stem + "_" + built[run.config].planner->getName() + "_" + std::to_string(run.run) + ".path";
      const auto length = row.find("solution length REAL");
      const bool exact = row["solved BOOLEAN"] == "1";
      if (b.save_paths == io::SavePaths::kAll) {
        WriteFileAtomically((out_dir / file).string(), [&](std::ostream& o) { o << path; });
      } else if (exact && length != row.end()) {
        const std::optional<double> l = core::ParseDouble(length->second);  // written by bench-run
        if (l && *l < shortest[run.config].first) shortest[run.config] = {*l, path};
      }
    }
    log.planners[log_index[run.config]].runs.push_back(std::move(row));
  }
  if (tty) std::cerr << "\r\033[K";
  for (std::size_t k = 0; k < built.size(); ++k) {
    if (shortest[k].second.empty()) continue;
    const std::string file = stem + "_" + built[k].planner->getName() + "_shortest.path";
    WriteFileAtomically((out_dir / file).string(), [&](std::ostream& o) { o << shortest[k].second; });
  }
  log.total_duration = std::chrono::duration<double>(Clock::now() - t0).count();
  WriteFileAtomically(out, [&](std::ostream& o) { io::WriteBenchmarkLog(log, o); });
  std::cout << "wrote " << out << " (" << plan.size() << " runs of " << log.planners.size() << " planner configs"
            << (options.shard.empty() ? "" : ", shard " + options.shard) << ")\n";
  return 0;
}

}  // namespace pliant::cli
