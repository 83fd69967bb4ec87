// SPDX-License-Identifier: BSD-3-Clause
#include "learning_drawing.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <utility>

#include "scene_drawing.h"

namespace pliant::cli {
namespace {

constexpr double kLearnSvgWidth = 980, kLearnSvgHeight = 520;
constexpr double kTopLeft = 20, kTopTop = 56, kTopWidth = 580, kTopHeight = 430;
constexpr double kChartLeft = 660, kChartTop = 56, kChartWidth = 300, kChartHeight = 410;

std::string EscapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string LearnLabel(std::uint32_t id, const LearningPicture& picture) {
  const auto it = picture.names.find(id);
  return EscapeXml(it == picture.names.end() ? std::to_string(id) : it->second);
}

/// Per object id, the x–y corners (world) of the columns of cells it occupies.
std::map<std::uint32_t, std::vector<Eigen::Vector2d>> ObjectFootprints(
    const grid::VoxelGrid<deform::DeformationVoxel>& environment) {
  const grid::GridGeometry& g = environment.geometry();
  std::map<std::uint32_t, std::set<std::pair<int, int>>> columns;
  for (std::int64_t i = 0; i < environment.num_cells(); ++i) {
    const deform::DeformationVoxel& v = environment[i];
    if (!v.is_material() || v.object_id == 0) continue;
    const grid::GridIndex c = g.IndexOf(i);
    columns[v.object_id].emplace(static_cast<int>(c.x()), static_cast<int>(c.y()));
  }
  std::map<std::uint32_t, std::vector<Eigen::Vector2d>> corners;
  const double h = g.resolution() / 2.0;
  for (const auto& [id, cells] : columns)
    for (const auto& [x, y] : cells) {
      const Eigen::Vector3d centre = g.CellCenter(grid::GridIndex(x, y, 0));
      for (double dx : {-h, h})
        for (double dy : {-h, h}) corners[id].emplace_back(centre.x() + dx, centre.y() + dy);
    }
  return corners;
}

}  // namespace

void WriteLearningSvg(const grid::VoxelGrid<deform::DeformationVoxel>& environment, const LearningPicture& picture,
                      std::ostream& out) {
  out << std::setprecision(6);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kLearnSvgWidth << "\" height=\"" << kLearnSvgHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kTopLeft << "\" y=\"20\" font-size=\"14\">" << EscapeXml(picture.title) << "</text>\n";

  // Top view: the grid's x–y extent (world corners), y up, equal scales.
  const grid::GridGeometry& g = environment.geometry();
  Eigen::AlignedBox2d box;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d e = g.extent();
    const Eigen::Vector3d p_G((corner & 1) ? e.x() : 0.0, (corner & 2) ? e.y() : 0.0, (corner & 4) ? e.z() : 0.0);
    box.extend((g.X_WG() * p_G).head<2>());
  }
  const Eigen::Vector2d size = box.sizes().cwiseMax(1e-12);
  const double scale = std::min(kTopWidth / size.x(), kTopHeight / size.y());
  const auto to_svg = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(kTopLeft + (p.x() - box.min().x()) * scale, kTopTop + (box.max().y() - p.y()) * scale);
  };
  out << "<g><text x=\"" << kTopLeft << "\" y=\"" << kTopTop - 6
      << "\">top view (x right, y up): objects, task targets (red, by task number), probe tip paths (blue)</text>\n"
      << "<rect x=\"" << kTopLeft << "\" y=\"" << kTopTop << "\" width=\"" << size.x() * scale << "\" height=\""
      << size.y() * scale << "\" fill=\"none\" stroke=\"#bbb\"/>\n";
  for (const auto& [id, corners] : ObjectFootprints(environment)) {
    const std::vector<Eigen::Vector2d> hull = ConvexHull2d(corners);
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    out << "<polygon fill=\"#f6dfb8\" stroke=\"#a06a20\" points=\"";
    for (const Eigen::Vector2d& p : hull) {
      const Eigen::Vector2d s = to_svg(p);
      centre += s / static_cast<double>(hull.size());
      out << s.x() << "," << s.y() << " ";
    }
    out << "\"/>\n<text x=\"" << centre.x() << "\" y=\"" << centre.y() << "\" text-anchor=\"middle\" fill=\"#7a4a10\">"
        << LearnLabel(id, picture) << "</text>\n";
  }
  for (const std::vector<Eigen::Vector3d>& path : picture.tip_paths) {
    out << "<polyline fill=\"none\" stroke=\"#2060c0\" stroke-opacity=\"0.6\" stroke-width=\"1.2\" points=\"";
    for (const Eigen::Vector3d& p : path) {
      const Eigen::Vector2d s = to_svg(p.head<2>());
      out << s.x() << "," << s.y() << " ";
    }
    out << "\"/>\n";
  }
  for (std::size_t k = 0; k < picture.targets.size(); ++k) {
    const Eigen::Vector2d s = to_svg(picture.targets[k].head<2>());
    out << "<circle cx=\"" << s.x() << "\" cy=\"" << s.y() << "\" r=\"4\" fill=\"#d02020\"/>\n<text x=\"" << s.x() + 5
        << "\" y=\"" << s.y() - 5 << "\" fill=\"#d02020\" font-size=\"11\">"
        << EscapeXml(k < picture.target_labels.size() ? picture.target_labels[k] : std::to_string(k + 1))
        << "</text>\n";
  }
  out << "</g>\n";

  // Chart: ratios on a log axis.
  out << "<g><text x=\"" << kChartLeft << "\" y=\"" << kChartTop - 20 << "\">S / S_"
      << LearnLabel(picture.reference, picture) << " (log axis; 0 and inf at its ends)</text>\n<text x=\"" << kChartLeft
      << "\" y=\"" << kChartTop - 6
      << "\" font-size=\"11\">estimate and 16-84 % of replicas (blue), truth (black)</text>\n";
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SensitivityBar& b : picture.bars)
    for (double v : {b.value, b.low, b.high, b.truth})
      if (std::isfinite(v) && v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
  if (picture.bars.empty() || !(lo <= hi)) {
    out << "<text x=\"" << kChartLeft << "\" y=\"" << kChartTop + 20 << "\">no estimate</text>\n</g>\n</svg>\n";
    return;
  }
  const double log_lo = std::floor(std::log10(lo) - 0.05), log_hi = std::ceil(std::log10(hi) + 0.05);
  const auto y_of = [&](double v) {
    const double l = std::isfinite(v) && v > 0.0 ? std::log10(v) : (v > 0.0 ? log_hi : log_lo);
    return kChartTop + kChartHeight * (log_hi - std::clamp(l, log_lo, log_hi)) / (log_hi - log_lo);
  };
  out << "<rect x=\"" << kChartLeft << "\" y=\"" << kChartTop << "\" width=\"" << kChartWidth << "\" height=\""
      << kChartHeight << "\" fill=\"none\" stroke=\"#bbb\"/>\n";
  for (double l = log_lo; l <= log_hi + 1e-9; l += 1.0) {
    const double y = y_of(std::pow(10.0, l));
    out << "<line x1=\"" << kChartLeft << "\" x2=\"" << kChartLeft + kChartWidth << "\" y1=\"" << y << "\" y2=\"" << y
        << "\" stroke=\"#eee\"/>\n<text x=\"" << kChartLeft - 4 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\" font-size=\"10\">" << std::pow(10.0, l) << "</text>\n";
  }
  const double step = kChartWidth / static_cast<double>(picture.bars.size());
  for (std::size_t k = 0; k < picture.bars.size(); ++k) {
    const SensitivityBar& b = picture.bars[k];
    const double x = kChartLeft + step * (static_cast<double>(k) + 0.5);
    out << "<line x1=\"" << x - 10 << "\" x2=\"" << x + 10 << "\" y1=\"" << y_of(b.truth) << "\" y2=\"" << y_of(b.truth)
        << "\" stroke=\"black\" stroke-width=\"2\"/>\n"
        << "<line x1=\"" << x + 4 << "\" x2=\"" << x + 4 << "\" y1=\"" << y_of(b.low) << "\" y2=\"" << y_of(b.high)
        << "\" stroke=\"#2060c0\" stroke-width=\"2\"/>\n"
        << "<circle cx=\"" << x + 4 << "\" cy=\"" << y_of(b.value) << "\" r=\"3.5\" fill=\"#2060c0\"/>\n"
        << "<text x=\"" << x << "\" y=\"" << kChartTop + kChartHeight + 16 << "\" text-anchor=\"middle\">"
        << LearnLabel(b.id, picture) << "</text>\n";
  }
  out << "</g>\n</svg>\n";
}

}  // namespace pliant::cli
