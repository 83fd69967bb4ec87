// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// io::LoadRobot on generated serial chains of 1 000, 10 000 and 100 000 revolute links without
/// geometry (issue 11's target: a 100 000-link chain loads in under 1 s), wall time per load,
/// with the file's size. The file is written once per size into the temp folder.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include <pliant/io/robot_loader.h>

namespace pliant::bench {
namespace {

const std::string& ChainFile(int links) {
  static std::map<int, std::string> files;
  std::string& path = files[links];
  if (!path.empty()) return path;
  path = (std::filesystem::temp_directory_path() / ("pliant_chain_" + std::to_string(links) + ".urdf")).string();
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  for (int i = 0; i <= links; ++i) out << "  <link name=\"l" << i << "\"/>\n";
  for (int i = 0; i < links; ++i)
    out << "  <joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i << "\"/><child link=\"l"
        << i + 1 << "\"/><origin xyz=\"0.001 0 0\"/><axis xyz=\"0 0 1\"/>"
        << "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n";
  out << "</robot>\n";
  return path;
}

void BM_LoadChain(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const std::string& path = ChainFile(links);
  for (auto _ : state) {
    model::KinematicTree tree = io::LoadRobot(path);
    benchmark::DoNotOptimize(tree.num_links());
  }
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_LoadChain)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pliant::bench

BENCHMARK_MAIN();
