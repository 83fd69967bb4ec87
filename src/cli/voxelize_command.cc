// SPDX-License-Identifier: BSD-3-Clause
// `pliant voxelize`: a mesh file into a grid file of materials.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>
#include <pliant/core/parallel_for.h>
#include <pliant/io/grid_file.h>
#include <pliant/io/mesh_loader.h>
#include <pliant/model/voxelize.h>

#include "cli_support.h"
#include "commands.h"

namespace pliant::cli {
namespace {

/// One `--material` value: a node name (empty: every part not named elsewhere) and a material.
struct MaterialRule {
  std::string node;
  deform::DeformationVoxel material;
};

/// Parses "D,S,ID" (S may be inf).
deform::DeformationVoxel ParseMaterial(const std::string& text, const std::string& option) {
  std::vector<std::string> fields(1);
  for (char c : text) {
    if (c == ',') fields.emplace_back();
    else if (c != ' ') fields.back() += c;
  }
  if (fields.size() != 3)
    throw ArgumentError(option + ": expected D,S,ID (deformability, sensitivity, object id), got '" + text + "'");
  auto number = [&](const std::string& field, const char* what, core::InfPolicy inf) {
    const std::optional<double> v = core::ParseDouble(field, inf);
    if (!v) throw ArgumentError(option + ": " + what + " '" + field + "' is not a number");
    return *v;
  };
  const double d = number(fields[0], "deformability", core::InfPolicy::kReject);
  const double s = number(fields[1], "sensitivity", core::InfPolicy::kAllow);
  const std::optional<std::uint32_t> id = core::ParseInteger<std::uint32_t>(fields[2]);
  if (!id) throw ArgumentError(option + ": object id '" + fields[2] + "' must be an integer in [0, 4294967295]");
  const deform::DeformationVoxel v{static_cast<float>(d), static_cast<float>(s), *id};
  deform::ValidateDeformationVoxel(v, option);
  if (!v.is_material())
    throw ArgumentError(option + ": material '" + text + "' occupies nothing (it needs D 0 or S > 0)");
  return v;
}

/// The whole-mesh rule first (default: rigid, S 1, id 1), then the named ones in order.
std::vector<MaterialRule> ParseRules(const std::vector<std::string>& items) {
  std::vector<MaterialRule> rules;
  MaterialRule whole{"", deform::DeformationVoxel::Rigid(1.0f, 1u)};
  bool have_default = false;
  for (const std::string& item : items) {
    const std::string option = "--material '" + item + "'";
    const std::size_t eq = item.find('=');
    MaterialRule rule;
    if (eq != std::string::npos) {
      rule.node = item.substr(0, eq);
      if (rule.node.empty()) throw ArgumentError(option + ": empty node name before '='");
      for (const MaterialRule& r : rules)
        if (r.node == rule.node) throw ArgumentError(option + ": node '" + rule.node + "' is given twice");
    } else if (have_default) {
      throw ArgumentError(option + ": a material for the whole mesh (D,S,ID without NODE=) is given twice");
    } else {
      have_default = true;
    }
    rule.material = ParseMaterial(eq == std::string::npos ? item : item.substr(eq + 1), option);
    if (rule.node.empty()) whole = rule;
    else rules.push_back(rule);
  }
  rules.insert(rules.begin(), whole);
  return rules;
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void CheckOptions(const VoxelizeOptions& options) {
  if (!(std::isfinite(options.resolution) && options.resolution > 0.0))
    throw ArgumentError("--resolution must be finite and > 0, got " + FormatNumber(options.resolution));
  if (!(std::isfinite(options.padding) && options.padding >= 0.0))
    throw ArgumentError("--padding must be finite and >= 0, got " + FormatNumber(options.padding));
  if (options.margin < 0) throw ArgumentError("--margin must be >= 0, got " + std::to_string(options.margin));
}

io::MeshLoadOptions LoadOptions(const VoxelizeOptions& options) {
  io::MeshLoadOptions load;
  load.scale = options.scale;
  if (options.frame == "zup") load.frame = io::MeshFrame::kZUp;
  else if (options.frame == "assimp") load.frame = io::MeshFrame::kAsImported;
  else throw ArgumentError("--frame must be zup or assimp, got '" + options.frame + "'");
  return load;
}

/// The mesh's parts grouped by rule (the whole-mesh rule first, then the named ones in the
/// order given, so a named node's material overwrites the default where they meet), with the
/// totals the summary reports.
struct PartGroups {
  std::vector<model::TriangleMesh> meshes;  ///< One per rule.
  std::vector<std::string> names;           ///< Every part's name, in file order.
  Eigen::AlignedBox3d bounds;
  std::size_t triangles = 0, vertices = 0;
};

/// @throws ArgumentError for a rule naming no part.
PartGroups GroupParts(const std::vector<io::MeshPart>& parts, const std::vector<MaterialRule>& rules,
                      const std::string& mesh_file) {
  PartGroups g;
  g.meshes.resize(rules.size());
  std::vector<bool> used(rules.size(), false);
  for (const io::MeshPart& part : parts) {
    g.names.push_back(part.name);
    std::size_t rule = 0;
    for (std::size_t r = 1; r < rules.size(); ++r)
      if (rules[r].node == part.name) rule = r;
    model::AppendMesh(part.mesh, &g.meshes[rule]);
    used[rule] = true;
    g.bounds.extend(model::ComputeBounds(part.mesh));
    g.triangles += part.mesh.num_triangles();
    g.vertices += part.mesh.num_vertices();
  }
  for (std::size_t r = 0; r < rules.size(); ++r)
    if (!rules[r].node.empty() && !used[r]) {
      std::string known;
      for (const std::string& n : g.names) known += (known.empty() ? "" : ", ") + n;
      throw ArgumentError("--material: no part of " + mesh_file + " is named '" + rules[r].node + "' (parts: " +
                          known + ")");
    }
  return g;
}

/// The grid bounding the parts (margin and padding cells around them), each group rasterized
/// with its rule's material.
grid::VoxelGrid<deform::DeformationVoxel> Rasterize(const PartGroups& groups, const std::vector<MaterialRule>& rules,
                                                    const VoxelizeOptions& options) {
  // In double first: --padding 1e30 used to overflow int and reach the grid as a negative margin.
  constexpr double kMaxMarginCells = 1 << 20;  // far past any grid GridGeometry accepts
  const double margin = options.margin + std::ceil(options.padding / options.resolution - 1e-9);
  if (margin > kMaxMarginCells)
    throw ArgumentError("--padding " + FormatNumber(options.padding) + " and --margin " +
                        std::to_string(options.margin) + " put " + FormatNumber(margin) + " cells of " +
                        FormatNumber(options.resolution) + " m around the mesh, more than a grid can hold (at most " +
                        std::to_string(static_cast<long>(kMaxMarginCells)) + " per side)");
  const grid::GridGeometry geometry =
      model::BoundingGridGeometry(groups.bounds, options.resolution, static_cast<int>(margin));
  grid::VoxelGrid<deform::DeformationVoxel> grid(geometry, deform::DeformationVoxel::Empty());
  model::MeshRasterizeParams raster;
  raster.fill_interior = !options.shell_only;
  raster.padding = options.padding;
  raster.num_threads = options.threads > 0 ? options.threads : core::HardwareThreads();
  for (std::size_t r = 0; r < rules.size(); ++r)
    if (!groups.meshes[r].triangles.empty()) model::RasterizeMesh(groups.meshes[r], rules[r].material, raster, &grid);
  return grid;
}

/// Cells per distinct material, and the occupied total.
nlohmann::json MaterialCounts(const grid::VoxelGrid<deform::DeformationVoxel>& grid, std::int64_t* occupied) {
  std::map<std::tuple<float, float, std::uint32_t>, std::int64_t> counts;
  *occupied = 0;
  for (const deform::DeformationVoxel& v : grid.values())
    if (v != deform::DeformationVoxel::Empty()) {
      ++counts[{v.deformability, v.sensitivity, v.object_id}];
      ++*occupied;
    }
  nlohmann::json materials = nlohmann::json::array();
  for (const auto& [key, n] : counts)
    materials.push_back({{"deformability", std::get<0>(key)}, {"sensitivity", std::get<1>(key)},
                         {"object_id", std::get<2>(key)}, {"cells", n}});
  return materials;
}

void PrintSummary(const nlohmann::json& j, const VoxelizeOptions& options, std::ostream& out) {
  const auto vec = [](const nlohmann::json& v) {
    return "(" + FormatNumber(v[0].get<double>()) + ", " + FormatNumber(v[1].get<double>()) + ", " +
           FormatNumber(v[2].get<double>()) + ")";
  };
  const nlohmann::json& g = j["grid"];
  const std::size_t parts = j["parts"].size();
  out << "mesh       " << options.mesh << ": " << j["triangles"].get<std::size_t>() << " triangles, "
      << j["vertices"].get<std::size_t>() << " vertices, " << parts << " part" << (parts == 1 ? "" : "s") << "\n"
      << "bounds     " << vec(j["bounds"]["min"]) << " .. " << vec(j["bounds"]["max"]) << " m\n"
      << "grid       " << g["dims"][0].get<long long>() << " x " << g["dims"][1].get<long long>() << " x "
      << g["dims"][2].get<long long>() << " cells of " << FormatNumber(g["resolution"].get<double>()) << " m, origin "
      << vec(g["origin"]) << "\n"
      << "occupied   " << j["occupied_cells"].get<std::int64_t>() << " of " << g["cells"].get<std::int64_t>()
      << " cells" << (options.shell_only ? " (shell only)" : "") << ", in "
      << FormatNumber(j["voxelize_s"].get<double>()) << " s\n";
  for (const auto& m : j["materials"])
    out << "material   D " << FormatNumber(m["deformability"].get<double>()) << ", S "
        << FormatNumber(m["sensitivity"].get<double>()) << ", id " << m["object_id"].get<std::uint32_t>() << ": "
        << m["cells"].get<std::int64_t>() << " cells\n";
  out << "wrote      " << options.out << " (" << j["bytes"].get<std::uintmax_t>() << " bytes)" << std::endl;
}

}  // namespace

int RunVoxelize(const VoxelizeOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckOptions(options);
  const std::vector<MaterialRule> rules = ParseRules(options.materials);
  const std::vector<io::MeshPart> parts = io::LoadMeshParts(options.mesh, LoadOptions(options));
  const PartGroups groups = GroupParts(parts, rules, options.mesh);
  const grid::VoxelGrid<deform::DeformationVoxel> grid = Rasterize(groups, rules, options);
  const double voxelize_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CreateOutputFolder(std::filesystem::path(options.out).parent_path().string());
  io::WriteGridFile(options.out, grid);

  const grid::GridGeometry& geometry = grid.geometry();
  std::int64_t occupied = 0;
  nlohmann::json j;
  j["mesh"] = options.mesh;
  j["triangles"] = groups.triangles;
  j["vertices"] = groups.vertices;
  j["parts"] = groups.names;
  j["bounds"] = {{"min", Vec(groups.bounds.min())}, {"max", Vec(groups.bounds.max())}};
  j["grid"] = {{"dims", {geometry.dims().x(), geometry.dims().y(), geometry.dims().z()}},
               {"resolution", geometry.resolution()},
               {"origin", Vec(geometry.X_WG().translation())},
               {"cells", geometry.num_cells()}};
  j["materials"] = MaterialCounts(grid, &occupied);
  j["occupied_cells"] = occupied;
  j["out"] = options.out;
  j["bytes"] = std::filesystem::file_size(options.out);
  j["voxelize_s"] = voxelize_s;
  if (options.json)
    std::cout << j.dump() << std::endl;
  else
    PrintSummary(j, options, std::cout);
  return 0;
}

}  // namespace pliant::cli
