// SPDX-License-Identifier: BSD-3-Clause
// Mesh files through assimp. All assimp types stay in this file.
#include <pliant/io/mesh_loader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unordered_map>

#include <assimp/Importer.hpp>
#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <pliant/core/error.h>

#include "input_file.h"
#include "ply_header.h"
#include "xml_depth.h"

namespace pliant::io {
namespace {

/// A format we accept: extension and the name assimp's importer reports in the scene metadata.
struct MeshFormat {
  const char* extension;
  const char* importer;
  bool y_up;  ///< assimp returns the scene in its Y-up convention (Collada rotates it there).
};

constexpr std::array<MeshFormat, 5> kFormats{{
    {".dae", "Collada Importer", true},
    {".stl", "Stereolithography (STL) Importer", false},
    {".obj", "Wavefront Object Importer", false},
    {".ply", "Stanford Polygon Library (PLY) Importer", false},
    {".off", "OFF Importer", false},
}};

/// Deepest node nesting we follow (assimp scenes are trees; this bounds the recursion).
constexpr int kMaxNodeDepth = 256;

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const MeshFormat& FormatOf(const std::string& path) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  for (const MeshFormat& f : kFormats)
    if (ext == f.extension) return f;
  std::string known;
  for (const MeshFormat& f : kFormats) known += std::string(known.empty() ? "" : ", ") + f.extension;
  throw FileError(path, "unsupported mesh format '" + ext + "' (supported: " + known + ")");
}

/// Size checks before assimp sees the file.
void CheckFile(const std::string& path, const MeshLoadOptions& options) {
  if (const std::optional<std::string> why = internal::NotARegularFile(path))
    throw FileError(path, "cannot open mesh file (" + *why + ")");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path, "cannot read the size of the mesh file: " + ec.message());
  if (size == 0) throw FileError(path, "the mesh file is empty");
  if (size > options.max_file_bytes)
    throw FileError(path, "the mesh file has " + std::to_string(size) + " bytes, above the limit of " +
                              std::to_string(options.max_file_bytes) + " (MeshLoadOptions::max_file_bytes)");
}

/// assimp reads a truncated ASCII STL without complaint; require its closing `endsolid` line.
void CheckStlComplete(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open mesh file");
  std::array<char, 84> head{};
  in.read(head.data(), head.size());
  const std::streamsize got = in.gcount();
  in.clear();
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  if (got == 84) {
    std::uint32_t count = 0;
    for (int b = 0; b < 4; ++b) count |= static_cast<std::uint32_t>(static_cast<unsigned char>(head[80 + b])) << (8 * b);
    if (size == 84 + 50 * static_cast<std::uint64_t>(count)) return;  // a consistent binary STL
  }
  std::size_t first = 0;
  while (first < static_cast<std::size_t>(got) && std::isspace(static_cast<unsigned char>(head[first]))) ++first;
  if (static_cast<std::size_t>(got) < first + 5 || Lower(std::string(head.data() + first, 5)) != "solid")
    return;  // not ASCII; assimp checks binary sizes itself
  const std::uint64_t tail = std::min<std::uint64_t>(size, 4096);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.seekg(static_cast<std::streamoff>(size - tail));
  in.read(end.data(), static_cast<std::streamsize>(tail));
  while (!end.empty() && std::isspace(static_cast<unsigned char>(end.back()))) end.pop_back();
  const std::size_t line = end.find_last_of("\r\n");
  std::string last = line == std::string::npos ? end : end.substr(line + 1);
  last.erase(0, last.find_first_not_of(" \t"));
  if (Lower(last).rfind("endsolid", 0) != 0)
    throw FileError(path, "truncated ASCII STL: the file does not end with an 'endsolid' line");
}

Eigen::Affine3d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = static_cast<double>(m[static_cast<unsigned>(r)][static_cast<unsigned>(c)]);
  return Eigen::Affine3d(out);
}

/// Exact-coordinate vertex welding within one part.
struct VertexKey {
  std::array<std::uint64_t, 3> bits;
  bool operator==(const VertexKey& o) const { return bits == o.bits; }
};
struct VertexKeyHash {
  std::size_t operator()(const VertexKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};
VertexKey KeyOf(const Eigen::Vector3d& p) {
  VertexKey k{};
  for (int d = 0; d < 3; ++d) {
    const double v = p[d] + 0.0;  // -0.0 and 0.0 weld
    std::memcpy(&k.bits[static_cast<std::size_t>(d)], &v, sizeof v);
  }
  return k;
}

class SceneReader {
 public:
  /// With `mean_wanted`, Collect also sums every vertex for VertexMean (OMPL.app robots only).
  SceneReader(const std::string& path, const aiScene& scene, const MeshLoadOptions& options, bool mean_wanted)
      : path_(path), scene_(scene), options_(options), mean_wanted_(mean_wanted) {}

  /// Counts triangles and vertices over node instances, refusing oversized scenes.
  void CheckCounts(const aiNode& node, int depth) {
    if (depth > kMaxNodeDepth) throw FileError(path_, "scene nodes nested deeper than " + std::to_string(kMaxNodeDepth));
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      if (node.mMeshes[m] >= scene_.mNumMeshes) throw FileError(path_, "a node refers to a mesh that does not exist");
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[m]];
      triangles_ += mesh.mNumFaces;
      vertices_ += mesh.mNumVertices;
    }
    if (triangles_ > options_.max_triangles)
      throw FileError(path_, "more than " + std::to_string(options_.max_triangles) +
                                 " triangles (MeshLoadOptions::max_triangles)");
    if (vertices_ > options_.max_vertices)
      throw FileError(path_, "more than " + std::to_string(options_.max_vertices) +
                                 " vertices (MeshLoadOptions::max_vertices)");
    for (unsigned c = 0; c < node.mNumChildren; ++c) CheckCounts(*node.mChildren[c], depth + 1);
  }

  /// Depth-first walk collecting one part per node that holds triangles.
  void Collect(const aiNode& node, const Eigen::Affine3d& X_FP, std::vector<MeshPart>* parts) {
    const int index = node_index_++;
    const Eigen::Affine3d X_FN = X_FP * ToEigen(node.mTransformation);
    if (!X_FN.matrix().allFinite()) throw FileError(path_, "node '" + std::string(node.mName.C_Str()) + "' has a non-finite transform");
    MeshPart part;
    part.name = node.mName.length > 0 ? std::string(node.mName.C_Str()) : "node" + std::to_string(index);
    const bool mirror = X_FN.linear().determinant() < 0.0;
    std::unordered_map<VertexKey, int, VertexKeyHash> welded;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[m]];
      if (mesh.mVertices == nullptr && mesh.mNumVertices > 0) throw FileError(path_, "a mesh has no vertex array");
      for (unsigned v = 0; mean_wanted_ && v < mesh.mNumVertices; ++v) {  // every vertex, as OMPL.app's scene::extractVertices
        const aiVector3D& q = mesh.mVertices[v];
        vertex_sum_ += X_FN * Eigen::Vector3d(q.x, q.y, q.z);
      }
      vertex_count_ += mesh.mNumVertices;
      std::vector<int> map(mesh.mNumVertices, -1);
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines (triangulation leaves no polygons)
        Eigen::Vector3i tri;
        for (unsigned c = 0; c < 3; ++c) {
          const unsigned v = face.mIndices[c];
          if (v >= mesh.mNumVertices)
            throw FileError(path_, "mesh '" + std::string(mesh.mName.C_Str()) + "' face " + std::to_string(f) +
                                       " refers to vertex " + std::to_string(v) + " of " + std::to_string(mesh.mNumVertices));
          if (map[v] < 0) {
            const aiVector3D& q = mesh.mVertices[v];
            const Eigen::Vector3d p = X_FN * Eigen::Vector3d(q.x, q.y, q.z);
            if (!p.allFinite())
              throw FileError(path_, "mesh '" + std::string(mesh.mName.C_Str()) + "' vertex " + std::to_string(v) +
                                         " is not finite");
            const auto [it, inserted] = welded.emplace(KeyOf(p), static_cast<int>(part.mesh.vertices.size()));
            if (inserted) part.mesh.vertices.push_back(p);
            map[v] = it->second;
          }
          tri[static_cast<int>(c)] = map[v];
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;  // collapsed by welding
        if (mirror) std::swap(tri[1], tri[2]);
        part.mesh.triangles.push_back(tri);
      }
    }
    if (!part.mesh.triangles.empty()) parts->push_back(std::move(part));
    for (unsigned c = 0; c < node.mNumChildren; ++c) Collect(*node.mChildren[c], X_FN, parts);
  }

  /// Mean of every vertex of every mesh instance Collect visited (node transforms applied).
  Eigen::Vector3d VertexMean() const { return vertex_count_ > 0 ? Eigen::Vector3d(vertex_sum_ / double(vertex_count_)) : Eigen::Vector3d::Zero(); }

 private:
  const std::string& path_;
  const aiScene& scene_;
  const MeshLoadOptions& options_;
  bool mean_wanted_;
  Eigen::Vector3d vertex_sum_ = Eigen::Vector3d::Zero();
  std::int64_t vertex_count_ = 0;
  std::int64_t triangles_ = 0;
  std::int64_t vertices_ = 0;
  int node_index_ = 0;
};

}  // namespace

std::vector<std::string> SupportedMeshExtensions() {
  std::vector<std::string> out;
  for (const MeshFormat& f : kFormats) out.emplace_back(f.extension);
  return out;
}

namespace {

// True iff some triangle of some part has a nonzero area.
bool HasArea(const std::vector<MeshPart>& parts) {
  for (const MeshPart& part : parts)
    for (const Eigen::Vector3i& t : part.mesh.triangles) {
      const Eigen::Vector3d& a = part.mesh.vertices[static_cast<std::size_t>(t[0])];
      if ((part.mesh.vertices[static_cast<std::size_t>(t[1])] - a)
              .cross(part.mesh.vertices[static_cast<std::size_t>(t[2])] - a)
              .squaredNorm() > 0.0)
        return true;
    }
  return false;
}

// LoadMeshParts with extra assimp post-processing steps; *vertex_mean (if given) receives the
// mean of every vertex of every mesh instance in the output frame.
std::vector<MeshPart> LoadParts(const std::string& path, const MeshLoadOptions& options, unsigned extra_steps,
                                Eigen::Vector3d* vertex_mean) {
  PLIANT_THROW_UNLESS(std::isfinite(options.scale) && options.scale > 0.0,
                      "LoadTriangleMesh: scale must be finite and > 0, got " << options.scale);
  const MeshFormat& format = FormatOf(path);
  CheckFile(path, options);
  if (std::strcmp(format.extension, ".stl") == 0) CheckStlComplete(path);
  if (std::strcmp(format.extension, ".ply") == 0)  // before assimp, which allocates what the header declares
    internal::CheckPlyFitsFile(path, options.max_vertices, options.max_triangles);
  if (std::strcmp(format.extension, ".dae") == 0) {  // before assimp, whose recursion a deep file overflows
    std::ifstream in(path, std::ios::binary);
    internal::CheckXmlDepth(in, path);
  }

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure | extra_steps);
  if (scene == nullptr) {
    const std::string error = importer.GetErrorString();
    if (error.find("No meshes remaining") != std::string::npos)  // SortByPType removed every point/line mesh
      throw FileError(path, "the mesh file contains no triangles (only points or lines)");
    throw FileError(path, "cannot import the mesh: " + error);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
    throw FileError(path, "the mesh file contains no triangles (assimp returned an incomplete scene)");
  aiString importer_name;
  if (scene->mMetaData == nullptr || !scene->mMetaData->Get(AI_METADATA_SOURCE_FORMAT, importer_name) ||
      std::strcmp(importer_name.C_Str(), format.importer) != 0)
    throw FileError(path, std::string("the file is not a valid ") + format.extension + " file (assimp read it with '" +
                              importer_name.C_Str() + "')");

  SceneReader reader(path, *scene, options, vertex_mean != nullptr);
  reader.CheckCounts(*scene->mRootNode, 0);
  // X_FA: the output frame F from assimp's frame A. Collada arrives in assimp's Y-up frame
  // (assimp 5.2 has already rotated Z_UP/X_UP scenes there and applied <unit meter>); a fixed
  // rotation takes Y-up back to Z-up, so Z_UP files come back exactly as written.
  Eigen::Affine3d X_FA = Eigen::Affine3d::Identity();
  if (format.y_up && options.frame == MeshFrame::kZUp) {
    Eigen::Matrix3d R_FA;
    R_FA << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // (x, y, z) ↦ (x, −z, y)
    X_FA.linear() = R_FA;
  }
  X_FA.linear() *= options.scale;
  std::vector<MeshPart> parts;
  reader.Collect(*scene->mRootNode, X_FA, &parts);
  if (parts.empty()) throw FileError(path, "the mesh file contains no triangles");
  if (!HasArea(parts))  // nothing to voxelize or collide with: a broken export, not an empty scene
    throw FileError(path, "every triangle of the mesh has zero area (collinear or repeated vertices)");
  if (vertex_mean != nullptr) *vertex_mean = reader.VertexMean();
  return parts;
}

}  // namespace

std::vector<MeshPart> LoadMeshParts(const std::string& path, const MeshLoadOptions& options) {
  return LoadParts(path, options, 0u, nullptr);
}

OmplAppRobotMesh LoadOmplAppRobotMesh(const std::string& path) {
  MeshLoadOptions options;
  options.frame = MeshFrame::kAsImported;
  OmplAppRobotMesh robot;
  // OMPL.app's RigidBodyGeometry::addRobotMesh steps that change the vertex set (its
  // SortByPType and Triangulate are ours too; OptimizeGraph only flattens nodes).
  for (const MeshPart& part :
       LoadParts(path, options, aiProcess_GenNormals | aiProcess_JoinIdenticalVertices, &robot.center))
    model::AppendMesh(part.mesh, &robot.mesh);
  return robot;
}

model::TriangleMesh LoadTriangleMesh(const std::string& path, const MeshLoadOptions& options) {
  model::TriangleMesh mesh;
  for (const MeshPart& part : LoadMeshParts(path, options)) model::AppendMesh(part.mesh, &mesh);
  return mesh;
}

}  // namespace pliant::io
