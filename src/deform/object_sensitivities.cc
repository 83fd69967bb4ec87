// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of object_sensitivities.h.
#include <pliant/deform/object_sensitivities.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include <pliant/core/error.h>

namespace pliant::deform {

grid::VoxelGrid<DeformationVoxel> WithObjectSensitivities(const grid::VoxelGrid<DeformationVoxel>& environment,
                                                          const std::map<std::uint32_t, double>& sensitivities) {
  for (const auto& [id, s] : sensitivities)
    PLIANT_THROW_UNLESS(!std::isnan(s) && s >= 0.0 && (std::isinf(s) || s <= static_cast<double>(FLT_MAX)),
                        "WithObjectSensitivities: sensitivity of object " << id << " must be finite and >= 0 (at most "
                                                                          << FLT_MAX << ") or +inf, got " << s);
  // Look ids up in a flat table: the copy touches every cell, a map lookup per cell would dominate.
  std::vector<std::uint32_t> ids;
  std::vector<float> values;
  for (const auto& [id, s] : sensitivities) {
    ids.push_back(id);
    values.push_back(static_cast<float>(s));
  }
  grid::VoxelGrid<DeformationVoxel> out = environment;
  std::set<std::uint32_t> seen;
  std::uint32_t last_id = 0;
  std::ptrdiff_t last = -1;  // index into ids of last_id, or -1 for "not in the map"
  bool have_last = false;
  DeformationVoxel* v = out.mutable_data();
  for (std::int64_t c = 0; c < out.num_cells(); ++c) {
    if (!v[c].is_material()) continue;
    if (!have_last || v[c].object_id != last_id) {
      last_id = v[c].object_id;
      have_last = true;
      const auto it = std::lower_bound(ids.begin(), ids.end(), last_id);
      last = it != ids.end() && *it == last_id ? it - ids.begin() : -1;
      if (last >= 0) seen.insert(last_id);
    }
    if (last >= 0) v[c].sensitivity = values[static_cast<std::size_t>(last)];
  }
  std::ostringstream unknown;
  int num_unknown = 0;
  for (const std::uint32_t id : ids)
    if (seen.count(id) == 0) unknown << (num_unknown++ > 0 ? ", " : "") << id;
  PLIANT_THROW_UNLESS(num_unknown == 0, "WithObjectSensitivities: no material voxel has object id"
                                            << (num_unknown > 1 ? "s " : " ") << unknown.str());
  return out;
}

std::map<std::uint32_t, double> ObjectSensitivities(const grid::VoxelGrid<DeformationVoxel>& environment) {
  std::map<std::uint32_t, double> s;
  for (std::int64_t i = 0; i < environment.num_cells(); ++i) {
    const DeformationVoxel& v = environment.data()[i];
    if (!v.is_material() || v.object_id == 0) continue;
    const auto [it, inserted] = s.emplace(v.object_id, static_cast<double>(v.sensitivity));
    PLIANT_THROW_UNLESS(inserted || it->second == static_cast<double>(v.sensitivity),
                        "ObjectSensitivities: object " << v.object_id << " has voxels of sensitivity " << it->second
                                                       << " and " << v.sensitivity);
  }
  return s;
}

}  // namespace pliant::deform
