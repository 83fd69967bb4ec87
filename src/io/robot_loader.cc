// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of robot_loader.h: the only file that sees urdfdom, console_bridge and TinyXML.
#include <pliant/io/robot_loader.h>

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

#include <pliant/io/file_error.h>

#include "input_file.h"
#include "xml_depth.h"

namespace pliant::io {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxUrdfBytes = 64u << 20;

[[noreturn]] void Fail(const std::string& message) { throw std::runtime_error(message); }
[[noreturn]] void FailFile(const std::string& path, const std::string& problem) { throw FileError(path, problem); }

// ---- Resources ----------------------------------------------------------------------------

std::vector<std::string> PackageRoots(const RobotLoaderOptions& options) {
  std::vector<std::string> roots = options.package_paths;
  if (options.use_ros_package_path) {
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::stringstream in(env);
      for (std::string root; std::getline(in, root, ':');)
        if (!root.empty()) roots.push_back(root);
    }
  }
  return roots;
}

std::optional<fs::path> FindPackage(const std::string& package, const std::vector<std::string>& roots) {
  std::error_code ec;
  for (const std::string& root : roots) {
    fs::path r = fs::path(root).lexically_normal();
    if (!r.has_filename()) r = r.parent_path();  // "a/pkg/" names "pkg"
    if (r.filename() == package && fs::is_directory(r, ec)) return r;
    if (fs::is_directory(r / package, ec)) return r / package;
  }
  return std::nullopt;
}

std::string Absolute(const fs::path& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal().string();
}

// ---- urdfdom log capture ------------------------------------------------------------------

// Collects urdfdom's console_bridge messages during one parse. console_bridge's handler is
// process-global, so parses are serialised and the previous handler is restored afterwards.
class CapturedLog final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

std::mutex& UrdfParseMutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& path, const std::string& xml) {
  const std::lock_guard<std::mutex> lock(UrdfParseMutex());
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  std::string exception;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    exception = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (model) {
    // urdfdom holds child links by shared_ptr and accepts some cyclic files (a link with two
    // parent joints); break the links' references now so such a model does not leak. Only
    // the maps are read below.
    for (const auto& [name, link] : model->links_) {
      if (!link) continue;
      link->child_links.clear();
      link->child_joints.clear();
      link->parent_joint.reset();
    }
    return model;
  }
  std::ostringstream message;
  message << "urdfdom could not parse the URDF";
  const std::vector<std::string>& reasons = log.errors.empty() ? log.warnings : log.errors;
  constexpr std::size_t kMaxReasons = 5;
  for (std::size_t i = 0; i < reasons.size() && i < kMaxReasons; ++i) message << "; " << reasons[i];
  if (reasons.size() > kMaxReasons) message << "; (" << reasons.size() - kMaxReasons << " more)";
  if (!exception.empty()) message << "; " << exception;
  if (reasons.empty() && exception.empty()) message << " (no reason given)";
  FailFile(path, message.str());
}

std::string ReadUrdfFile(const std::string& path) {
  if (const std::optional<std::string> why = internal::NotARegularFile(path)) {
    if (*why == "no such file") FailFile(path, "file does not exist");
    if (*why == "a directory") FailFile(path, "is a directory, not a URDF file");
    FailFile(path, "is " + *why + ", not a URDF file");
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxUrdfBytes)
    FailFile(path, "file is " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxUrdfBytes) +
                       "-byte limit of a URDF");
  std::ifstream in(path, std::ios::binary);
  if (!in) FailFile(path, "cannot open the file for reading");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) FailFile(path, "read error");
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) FailFile(path, "file is empty");
  const std::size_t nul = xml.find('\0');
  if (nul != std::string::npos)
    FailFile(path, "file contains a NUL byte at offset " + std::to_string(nul) + " (not a text URDF)");
  std::istringstream scan(xml);
  internal::CheckXmlDepth(scan, path);  // before TinyXML, whose recursion a deep file overflows
  return xml;
}

// What the parsed urdfdom model no longer tells, read from the XML in one TinyXML pass: the
// document order of links and joints (urdfdom keeps them in maps), and the number of <collision>
// children of each link (urdfdom drops a collision element whose <origin> or <geometry> does not
// parse, logging only, so the model alone cannot tell a link without collision geometry from one
// whose geometry was thrown away).
struct DocumentFacts {
  std::vector<std::string> links, joints;
  std::unordered_map<std::string, std::size_t> collisions, visuals;
};

DocumentFacts ReadDocumentFacts(const std::string& xml) {
  DocumentFacts facts;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  for (const TiXmlElement* e = robot ? robot->FirstChildElement() : nullptr; e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;
    if (e->ValueStr() == "joint") {
      facts.joints.emplace_back(name);
    } else if (e->ValueStr() == "link") {
      facts.links.emplace_back(name);
      for (const char* tag : {"collision", "visual"}) {
        std::size_t n = 0;
        for (const TiXmlElement* c = e->FirstChildElement(tag); c; c = c->NextSiblingElement(tag)) ++n;
        (tag[0] == 'c' ? facts.collisions : facts.visuals)[name] = n;
      }
    }
  }
  return facts;
}

// Map values in the order of `order`, then any the order does not mention.
template <typename Map>
std::vector<typename Map::mapped_type> InOrder(const Map& map, const std::vector<std::string>& order) {
  std::vector<typename Map::mapped_type> items;
  std::unordered_set<std::string> seen;
  for (const std::string& name : order) {
    const auto it = map.find(name);
    if (it != map.end() && it->second && seen.insert(name).second) items.push_back(it->second);
  }
  for (const auto& [name, item] : map)
    if (item && seen.insert(name).second) items.push_back(item);
  return items;
}

// ---- Conversion ---------------------------------------------------------------------------

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const urdf::Rotation& r = pose.rotation;
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

model::CollisionGeometry ToGeometry(const urdf::Collision& collision, const std::string& who, const fs::path& base_dir,
                                    const RobotLoaderOptions& options) {
  model::CollisionGeometry g;
  g.name = collision.name;
  g.X_LG = ToIsometry(collision.origin);
  if (!g.X_LG.matrix().allFinite()) Fail(who + ": collision <origin> is not finite");
  const urdf::Geometry* geometry = collision.geometry.get();
  if (geometry == nullptr) Fail(who + ": collision element has no geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      g.type = model::GeometryType::kBox;
      g.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      g.type = model::GeometryType::kCylinder;
      g.radius = cylinder.radius;
      g.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      g.type = model::GeometryType::kSphere;
      g.radius = static_cast<const urdf::Sphere&>(*geometry).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      g.type = model::GeometryType::kMesh;
      g.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      try {
        g.mesh_path = ResolveResourcePath(mesh.filename, base_dir.string(), options);
      } catch (const std::runtime_error& e) {
        Fail(who + ": collision mesh: " + e.what());
      }
      std::error_code ec;
      if (options.require_mesh_files && !fs::is_regular_file(g.mesh_path, ec))
        Fail(who + ": collision mesh '" + mesh.filename + "' resolves to '" + g.mesh_path + "', which does not exist");
      break;
    }
    default:
      Fail(who + ": unknown collision geometry type " + std::to_string(static_cast<int>(geometry->type)));
  }
  return g;
}

model::JointDescription ToJoint(const urdf::Joint& joint) {
  model::JointDescription d;
  d.name = joint.name;
  d.parent_link = joint.parent_link_name;
  d.child_link = joint.child_link_name;
  d.X_PJ = ToIsometry(joint.parent_to_joint_origin_transform);
  d.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      d.type = model::JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      d.type = model::JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      d.type = model::JointType::kPrismatic;
      break;
    case urdf::Joint::FIXED:
      d.type = model::JointType::kFixed;
      break;
    default: {
      const char* name = joint.type == urdf::Joint::FLOATING ? "floating"
                         : joint.type == urdf::Joint::PLANAR ? "planar"
                                                             : "unknown";
      Fail("joint '" + joint.name + "' has type '" + name +
           "', which pliant does not support (supported: revolute, continuous, prismatic, fixed)");
    }
  }
  if (joint.limits) {
    d.limits.lower = joint.limits->lower;
    d.limits.upper = joint.limits->upper;
    d.limits.velocity = joint.limits->velocity;
    d.limits.effort = joint.limits->effort;
  }
  if (joint.mimic) d.mimic = model::JointMimic{joint.mimic->joint_name, joint.mimic->multiplier, joint.mimic->offset};
  return d;
}

}  // namespace

std::string ResolveResourcePath(const std::string& uri, const std::string& base_dir,
                                const RobotLoaderOptions& options) {
  if (uri.empty()) Fail("empty resource reference");
  const std::string kPackage = "package://", kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    if (package.empty() || slash == std::string::npos || slash + 1 == rest.size())
      Fail("resource '" + uri + "' is not of the form package://<package>/<path>");
    const std::vector<std::string> roots = PackageRoots(options);
    const std::optional<fs::path> dir = FindPackage(package, roots);
    if (!dir) {
      std::string searched;
      for (const std::string& r : roots) searched += (searched.empty() ? "" : ":") + r;
      Fail("resource '" + uri + "': package '" + package + "' not found in the package paths (" +
           (searched.empty() ? std::string("none given; set RobotLoaderOptions::package_paths or ROS_PACKAGE_PATH")
                             : "searched " + searched) +
           ")");
    }
    return Absolute(*dir / rest.substr(slash + 1));
  }
  std::string path = uri;
  if (uri.rfind(kFile, 0) == 0) {
    path = uri.substr(kFile.size());
  } else {
    const std::size_t scheme = uri.find("://");
    if (scheme != std::string::npos)
      Fail("resource '" + uri + "': URI scheme '" + uri.substr(0, scheme) +
           "' is not supported (use package://, file:// or a path)");
  }
  if (path.empty()) Fail("resource '" + uri + "' names no file");
  const fs::path p(path);
  return Absolute(p.is_absolute() ? p : fs::path(base_dir) / p);
}

model::KinematicTree LoadRobot(const std::string& path, const RobotLoaderOptions& options) {
  const std::string xml = ReadUrdfFile(path);
  const urdf::ModelInterfaceSharedPtr urdf_model = ParseUrdf(path, xml);
  const fs::path base_dir = fs::absolute(fs::path(path)).parent_path();
  try {
    model::KinematicTreeBuilder builder(urdf_model->getName());
    const DocumentFacts facts = ReadDocumentFacts(xml);
    for (const urdf::LinkSharedPtr& link : InOrder(urdf_model->links_, facts.links)) {
      std::vector<model::CollisionGeometry> collisions;
      const std::string who = "link '" + link->name + "'";
      for (const urdf::CollisionSharedPtr& c : link->collision_array)
        if (c) collisions.push_back(ToGeometry(*c, who, base_dir, options));
      if (collisions.empty() && link->collision)
        collisions.push_back(ToGeometry(*link->collision, who, base_dir, options));
      // Visuals are not used, but a file urdfdom half-read is not one to plan with (checked first:
      // urdfdom then drops the link's collisions too).
      const auto v = facts.visuals.find(link->name);
      std::size_t visuals = link->visual_array.size();
      if (visuals == 0 && link->visual) visuals = 1;
      if (v != facts.visuals.end() && visuals < v->second)
        Fail(who + ": " + std::to_string(v->second - visuals) + " of its " + std::to_string(v->second) +
             " <visual> elements could not be read (urdfdom drops one whose <origin> or <geometry> does not parse)");
      const auto n = facts.collisions.find(link->name);
      if (n != facts.collisions.end() && collisions.size() < n->second)
        Fail(who + ": " + std::to_string(n->second - collisions.size()) + " of its " + std::to_string(n->second) +
             " <collision> elements could not be read (urdfdom drops one whose <origin> or <geometry> does not "
             "parse, e.g. a value that is not a finite number)");
      builder.AddLink(link->name, std::move(collisions));
    }
    for (const urdf::JointSharedPtr& joint : InOrder(urdf_model->joints_, facts.joints))
      builder.AddJoint(ToJoint(*joint));
    return builder.Build();
  } catch (const std::exception& e) {
    FailFile(path, e.what());
  }
}

}  // namespace pliant::io
