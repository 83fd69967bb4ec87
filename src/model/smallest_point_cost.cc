// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of smallest_point_cost.h.
#include <pliant/model/smallest_point_cost.h>

#include <optional>
#include <set>
#include <utility>

#include <pliant/deform/pair_cost.h>

namespace pliant::model {
namespace {

using MaterialKey = std::pair<float, float>;  // (deformability, sensitivity): all Eq. 3.1 reads

void InsertMaterial(const deform::DeformationVoxel& v, std::set<MaterialKey>* materials) {
  materials->emplace(v.deformability, v.sensitivity);
}

}  // namespace

double SmallestPointCost(const CostModel& model) {
  std::set<MaterialKey> environment, body;
  const deform::DeformationCostModel& first = model.environment_model();
  const deform::DeformationVoxel* previous = nullptr;  // grids are runs of one material: skip repeats
  for (const deform::DeformationVoxel& v : first.environment().values()) {
    if (previous == nullptr || v.deformability != previous->deformability || v.sensitivity != previous->sensitivity)
      InsertMaterial(v, &environment);
    previous = &v;
  }
  InsertMaterial(first.out_of_bounds_voxel(), &environment);
  for (int b = 0; b < model.num_bodies(); ++b) {
    const deform::DeformationCostModel* m = model.body_model(b);
    if (m == nullptr) continue;
    for (int i = 0; i < m->body().size(); ++i) InsertMaterial(m->body().material(i), &body);
  }
  double smallest = 0.0;
  for (const MaterialKey& e : environment) {
    for (const MaterialKey& r : body) {
      const std::optional<double> c = deform::PairCost({e.first, e.second, 0u}, {r.first, r.second, 0u});
      if (c && *c > 0.0 && (smallest == 0.0 || *c < smallest)) smallest = *c;
    }
  }
  return smallest;
}

}  // namespace pliant::model
