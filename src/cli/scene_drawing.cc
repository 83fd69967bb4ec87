// SPDX-License-Identifier: BSD-3-Clause
#include "scene_drawing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>

namespace pliant::cli {

std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> pts) {
  using Point2 = Eigen::Vector2d;
  std::sort(pts.begin(), pts.end(), [](const Point2& a, const Point2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Point2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

namespace {

using Point2 = Eigen::Vector2d;

/// RGB of a material: rigid grey, soft orange scaled by sensitivity relative to `max_s`.
std::array<int, 3> MaterialColour(const deform::DeformationVoxel& v, double max_s) {
  if (v.is_rigid()) return {90, 90, 100};
  const double s = std::isfinite(v.sensitivity) ? std::min(1.0, v.sensitivity / std::max(max_s, 1e-12)) : 1.0;
  return {static_cast<int>(250 - 60 * s), static_cast<int>(200 - 140 * s), static_cast<int>(90 - 60 * s)};
}

std::string Hex(const std::array<int, 3>& c) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

double MaxFiniteSensitivity(const grid::VoxelGrid<deform::DeformationVoxel>& env) {
  double max_s = 0.0;
  for (const auto& v : env.values())
    if (std::isfinite(v.sensitivity)) max_s = std::max(max_s, static_cast<double>(v.sensitivity));
  return max_s;
}

}  // namespace

void WriteSceneSvg(const deform::DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& path,
                   const std::string& title, std::ostream& out) {
  // Swept outline: the material points at (at most ~60) path states.
  std::vector<std::vector<Eigen::Vector3d>> outlines_W;
  const std::size_t stride = std::max<std::size_t>(1, path.size() / 60);
  for (std::size_t k = 0; k < path.size(); k += stride) {
    outlines_W.emplace_back();
    for (int i = 0; i < model.body().size(); ++i)
      if (model.body().material(i).is_material()) outlines_W.back().push_back(path[k] * model.body().point(i));
  }
  std::vector<Eigen::Vector3d> path_W;
  for (const auto& X : path) path_W.push_back(X.translation());
  WriteSceneSvgOutlines(model.environment(), outlines_W, path_W, title, out);
}

void WriteSceneSvgOutlines(const grid::VoxelGrid<deform::DeformationVoxel>& env,
                           const std::vector<std::vector<Eigen::Vector3d>>& outlines_W,
                           const std::vector<Eigen::Vector3d>& path_W, const std::string& title, std::ostream& out) {
  WriteSceneSvgTraces(env, outlines_W, path_W.empty() ? std::vector<std::vector<Eigen::Vector3d>>{}
                                                      : std::vector<std::vector<Eigen::Vector3d>>{path_W},
                      title, out);
}

void WriteSceneSvgTraces(const grid::VoxelGrid<deform::DeformationVoxel>& env,
                         const std::vector<std::vector<Eigen::Vector3d>>& outlines_W,
                         const std::vector<std::vector<Eigen::Vector3d>>& traces_W, const std::string& title,
                         std::ostream& out) {
  const grid::GridGeometry& g = env.geometry();
  const Eigen::Vector3i n = g.dims();
  const double max_s = MaxFiniteSensitivity(env);
  // Views: (horizontal axis, vertical axis, depth axis).
  const std::array<std::array<int, 3>, 3> views = {{{0, 1, 2}, {0, 2, 1}, {1, 2, 0}}};
  const std::array<const char*, 3> names = {"top (x right, y up)", "front (x right, z up)", "side (y right, z up)"};
  const double px = std::clamp(360.0 / std::max({n.x(), n.y(), n.z()}), 1.0, 16.0);
  const double margin = 30.0;
  std::array<double, 3> offset_x{};
  double width = margin, height = 0.0;
  for (int v = 0; v < 3; ++v) {
    offset_x[v] = width;
    width += n[views[v][0]] * px + margin;
    height = std::max(height, n[views[v][1]] * px);
  }
  height += 2 * margin + 20;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << margin << "\" y=\"18\" font-size=\"14\">" << title << "</text>\n";
  for (int v = 0; v < 3; ++v) {
    const int ha = views[v][0], va = views[v][1], da = views[v][2];
    const double ox = offset_x[v], oy = margin + 10;
    const double view_h = n[va] * px;
    out << "<g>\n<text x=\"" << ox << "\" y=\"" << oy - 4 << "\">" << names[v] << "</text>\n";
    out << "<rect x=\"" << ox << "\" y=\"" << oy << "\" width=\"" << n[ha] * px << "\" height=\"" << view_h
        << "\" fill=\"none\" stroke=\"#444\"/>\n";
    out << "<g shape-rendering=\"crispEdges\">\n";
    for (int a = 0; a < n[ha]; ++a)
      for (int b = 0; b < n[va]; ++b) {
        int count = 0;
        deform::DeformationVoxel shown = deform::DeformationVoxel::Empty();
        for (int d = 0; d < n[da]; ++d) {
          grid::GridIndex c;
          c[ha] = a;
          c[va] = b;
          c[da] = d;
          const auto& cell = env[g.LinearIndex(c)];
          if (!cell.is_material()) continue;
          ++count;
          if (cell.is_rigid() || (!shown.is_rigid() && cell.sensitivity > shown.sensitivity)) shown = cell;
        }
        if (count == 0) continue;
        const double opacity = 0.25 + 0.75 * static_cast<double>(count) / n[da];
        out << "<rect x=\"" << ox + a * px << "\" y=\"" << oy + view_h - (b + 1) * px << "\" width=\"" << px
            << "\" height=\"" << px << "\" fill=\"" << Hex(MaterialColour(shown, max_s)) << "\" fill-opacity=\""
            << std::setprecision(3) << opacity << "\"/>\n";
      }
    out << "</g>\n";
    auto to_svg = [&](const Eigen::Vector3d& p_W) {
      const Eigen::Vector3d u = (g.X_GW() * p_W) / g.resolution();
      return Point2(ox + u[ha] * px, oy + view_h - u[va] * px);
    };
    // Outlines: hull of each projected point set.
    for (const std::vector<Eigen::Vector3d>& outline : outlines_W) {
      std::vector<Point2> pts;
      for (const Eigen::Vector3d& p_W : outline) pts.push_back(to_svg(p_W));
      if (pts.empty()) continue;
      const std::vector<Point2> hull = ConvexHull2d(pts);
      out << "<polygon fill=\"#2a7fff\" fill-opacity=\"0.08\" stroke=\"#2a7fff\" stroke-opacity=\"0.35\" "
             "stroke-width=\"0.6\" points=\"";
      for (const Point2& p : hull) out << p.x() << ',' << p.y() << ' ';
      out << "\"/>\n";
    }
    // One trace: a bold path; many (particles): thin, translucent, each end a small dot.
    const bool single = traces_W.size() == 1;
    for (const std::vector<Eigen::Vector3d>& trace : traces_W) {
      if (trace.empty()) continue;
      out << "<polyline fill=\"none\" stroke=\"#0a3\" stroke-width=\"" << (single ? 2.0 : 0.8)
          << "\" stroke-opacity=\"" << (single ? 1.0 : 0.5) << "\" points=\"";
      for (const Eigen::Vector3d& x_W : trace) {
        const Point2 p = to_svg(x_W);
        out << p.x() << ',' << p.y() << ' ';
      }
      out << "\"/>\n";
      const Point2 e = to_svg(trace.back());
      out << "<circle cx=\"" << e.x() << "\" cy=\"" << e.y() << "\" r=\"" << (single ? 4 : 2) << "\" fill=\"#c00\"/>\n";
    }
    if (!traces_W.empty() && !traces_W.front().empty()) {
      const Point2 s = to_svg(traces_W.front().front());
      out << "<circle cx=\"" << s.x() << "\" cy=\"" << s.y() << "\" r=\"4\" fill=\"#0a3\"/>\n";
    }
    out << "</g>\n";
  }
  out << "<text x=\"" << margin << "\" y=\"" << height - 8
      << "\">grey: rigid, orange: soft (darker = more sensitive), blue: body outline, green: "
      << (traces_W.size() > 1 ? "trajectories (start green dot, ends red dots)" : "path (start green dot, goal red dot)")
      << "</text>\n</svg>\n";
}

void WriteScenePly(const deform::DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& path,
                   std::ostream& out) {
  const auto& env = model.environment();
  const grid::GridGeometry& g = env.geometry();
  const double max_s = MaxFiniteSensitivity(env);
  struct Vertex {
    Eigen::Vector3d p;
    std::array<int, 3> rgb;
  };
  std::vector<Vertex> vertices;
  for (std::int64_t i = 0; i < g.num_cells(); ++i)
    if (env[i].is_material()) vertices.push_back({g.CellCenter(g.IndexOf(i)), MaterialColour(env[i], max_s)});
  const std::size_t stride = std::max<std::size_t>(1, path.size() / 20);
  for (std::size_t k = 0; k < path.size(); k += stride)
    for (int i = 0; i < model.body().size(); ++i)
      if (model.body().material(i).is_material()) vertices.push_back({path[k] * model.body().point(i), {42, 127, 255}});
  const std::size_t first_path_vertex = vertices.size();
  for (const auto& X : path) vertices.push_back({X.translation(), {0, 170, 50}});
  const std::size_t num_edges = path.size() > 1 ? path.size() - 1 : 0;
  out << "ply\nformat ascii 1.0\ncomment pliant scene: environment cells, body samples, path\n"
      << "element vertex " << vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element edge " << num_edges << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  out << std::setprecision(7);
  for (const Vertex& v : vertices)
    out << v.p.x() << ' ' << v.p.y() << ' ' << v.p.z() << ' ' << v.rgb[0] << ' ' << v.rgb[1] << ' ' << v.rgb[2]
        << '\n';
  for (std::size_t e = 0; e < num_edges; ++e) out << first_path_vertex + e << ' ' << first_path_vertex + e + 1 << '\n';
}

}  // namespace pliant::cli
