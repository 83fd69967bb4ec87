// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of sensitivity_classes.h.
#include <pliant/learning/sensitivity_classes.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <pliant/core/error.h>

namespace pliant::learning {

std::vector<SensitivityClass> GroupBySensitivity(const std::map<std::uint32_t, double>& sensitivities) {
  PLIANT_THROW_UNLESS(!sensitivities.empty(), "GroupBySensitivity: sensitivities must not be empty");
  std::map<double, std::vector<std::uint32_t>> by_value;  // ascending S; ids stay ascending (map order)
  for (const auto& [id, s] : sensitivities) {
    PLIANT_THROW_UNLESS(std::isfinite(s) && s >= 0.0,
                        "GroupBySensitivity: sensitivity of object " << id << " must be finite and >= 0, got " << s);
    by_value[s].push_back(id);
  }
  std::vector<SensitivityClass> out;
  for (auto& [s, ids] : by_value) out.push_back(SensitivityClass{s, std::move(ids)});
  return out;
}

Eigen::VectorXd ClassDeformationCosts(const TrajectoryFeatures& features,
                                      const std::vector<SensitivityClass>& classes) {
  PLIANT_THROW_UNLESS(features.totals.size() == static_cast<Eigen::Index>(features.object_ids.size()) + 1,
                      "ClassDeformationCosts: features.totals has " << features.totals.size() << " entries, expected "
                                                                    << features.object_ids.size() + 1
                                                                    << " (length and one per object)");
  Eigen::VectorXd costs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(classes.size()));
  std::set<std::uint32_t> seen;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const SensitivityClass& cls = classes[c];
    PLIANT_THROW_UNLESS(
        std::isfinite(cls.sensitivity) && cls.sensitivity >= 0.0,
        "ClassDeformationCosts: sensitivity of class " << c << " must be finite and >= 0, got " << cls.sensitivity);
    double voxels = 0.0;
    for (const std::uint32_t id : cls.object_ids) {
      PLIANT_THROW_UNLESS(seen.insert(id).second,
                          "ClassDeformationCosts: object " << id << " is in more than one class");
      const auto it = std::find(features.object_ids.begin(), features.object_ids.end(), id);
      PLIANT_THROW_UNLESS(it != features.object_ids.end(),
                          "ClassDeformationCosts: object " << id << " of class " << c << " is not a feature column");
      voxels += features.totals(1 + (it - features.object_ids.begin()));
    }
    costs(static_cast<Eigen::Index>(c)) = cls.sensitivity * voxels;
  }
  return costs;
}

}  // namespace pliant::learning
