// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of pair_selection.h.
#include <pliant/learning/pair_selection.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include <pliant/core/error.h>

namespace pliant::learning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Φ(−1) and Φ(+1): the central interval of one standard deviation of a normal.
constexpr double kLowerSigmaQuantile = 0.15865525393145707;
constexpr double kUpperSigmaQuantile = 1.0 - kLowerSigmaQuantile;

// Nearest-rank quantile of sorted values (no interpolation, so infinite ends stay exact).
double NearestRank(const std::vector<double>& sorted, double p) {
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(p * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

void CheckReplicaEntries(const Eigen::MatrixXd& replicas, const char* who) {
  for (Eigen::Index r = 0; r < replicas.rows(); ++r)
    for (Eigen::Index k = 0; k < replicas.cols(); ++k) {
      const double s = replicas(r, k);
      PLIANT_THROW_UNLESS(std::isfinite(s) && s >= 0.0,
                          who << ": replica " << r << ", column " << k << " must be finite and >= 0, got " << s);
    }
}

// Column of each id; checks the ids and the shape.
std::map<std::uint32_t, Eigen::Index> ColumnsOf(const Eigen::MatrixXd& replicas,
                                                const std::vector<std::uint32_t>& object_ids, const char* who) {
  PLIANT_THROW_UNLESS(object_ids.size() >= 2, who << ": needs at least 2 object ids, got " << object_ids.size());
  PLIANT_THROW_UNLESS(
      replicas.cols() == static_cast<Eigen::Index>(object_ids.size()),
      who << ": replicas has " << replicas.cols() << " columns for " << object_ids.size() << " object ids");
  PLIANT_THROW_UNLESS(replicas.rows() >= 2, who << ": needs at least 2 replicas, got " << replicas.rows());
  CheckReplicaEntries(replicas, who);
  std::map<std::uint32_t, Eigen::Index> column;
  for (std::size_t k = 0; k < object_ids.size(); ++k) {
    PLIANT_THROW_UNLESS(object_ids[k] != 0, who << ": object id 0 (empty space) at position " << k);
    PLIANT_THROW_UNLESS(column.emplace(object_ids[k], static_cast<Eigen::Index>(k)).second,
                        who << ": object id " << object_ids[k] << " appears twice");
  }
  return column;
}

void CheckKnown(const std::map<std::uint32_t, Eigen::Index>& column, const ObjectPair& pair, const char* who,
                const char* list) {
  PLIANT_THROW_UNLESS(column.count(pair.first()) == 1 && column.count(pair.second()) == 1,
                      who << ": " << list << " pair " << pair << " names an object not in object_ids");
}

PairUncertainty Uncertainty(const Eigen::MatrixXd& replicas, const std::map<std::uint32_t, Eigen::Index>& column,
                            const ObjectPair& pair, const std::map<ObjectPair, int>& counts, SpreadMeasure measure) {
  const Eigen::VectorXd a = replicas.col(column.at(pair.first())), b = replicas.col(column.at(pair.second()));
  PairUncertainty u{pair, MeasureLogRatioSpread(a, b, measure), 0, 0};
  const auto found = counts.find(pair);
  u.num_demonstrations = found == counts.end() ? 0 : found->second;
  for (Eigen::Index r = 0; r < a.size(); ++r) u.num_undetermined += (a[r] == 0.0 && b[r] == 0.0) ? 1 : 0;
  return u;
}

std::map<ObjectPair, int> CountDemonstrations(const std::map<std::uint32_t, Eigen::Index>& column,
                                              const std::vector<ObjectPair>& demonstrated, const char* who) {
  std::map<ObjectPair, int> counts;
  for (const ObjectPair& p : demonstrated) {
    CheckKnown(column, p, who, "demonstrated");
    ++counts[p];
  }
  return counts;
}

}  // namespace

const char* ToString(SpreadMeasure measure) {
  return measure == SpreadMeasure::kStandardDeviation ? "stddev" : "central-interval";
}

const char* ToString(PairSelectionStatus status) {
  return status == PairSelectionStatus::kSelected ? "selected" : "stop";
}

void PairSelectionParams::Validate() const {
  PLIANT_THROW_UNLESS(std::isfinite(tolerance) && tolerance > 0.0,
                      "PairSelectionParams: tolerance must be finite and > 0, got " << tolerance);
}

double MeasureLogRatioSpread(const Eigen::VectorXd& a, const Eigen::VectorXd& b, SpreadMeasure measure) {
  PLIANT_THROW_UNLESS(a.size() == b.size(),
                      "MeasureLogRatioSpread: replica vectors differ in size, " << a.size() << " and " << b.size());
  PLIANT_THROW_UNLESS(a.size() >= 2, "MeasureLogRatioSpread: needs at least 2 replicas, got " << a.size());
  Eigen::MatrixXd both(a.size(), 2);
  both << a, b;
  CheckReplicaEntries(both, "MeasureLogRatioSpread");
  std::vector<double> ratios;
  int undetermined = 0;
  for (Eigen::Index r = 0; r < a.size(); ++r) {
    if (a[r] == 0.0 && b[r] == 0.0) {
      ratios.push_back(undetermined++ % 2 == 0 ? -kInf : kInf);
    } else {
      ratios.push_back(std::log(a[r]) - std::log(b[r]));  // log 0 = −inf: one zero gives ∓inf
    }
  }
  if (measure == SpreadMeasure::kStandardDeviation) {
    if (std::any_of(ratios.begin(), ratios.end(), [](double v) { return !std::isfinite(v); })) return kInf;
    double mean = 0.0;
    for (double v : ratios) mean += v;
    mean /= static_cast<double>(ratios.size());
    double sum_sq = 0.0;
    for (double v : ratios) sum_sq += (v - mean) * (v - mean);
    return std::sqrt(sum_sq / static_cast<double>(ratios.size() - 1));
  }
  std::sort(ratios.begin(), ratios.end());
  const double lo = NearestRank(ratios, kLowerSigmaQuantile), hi = NearestRank(ratios, kUpperSigmaQuantile);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return kInf;
  return 0.5 * (hi - lo);
}

std::vector<PairUncertainty> ComputePairUncertainty(const Eigen::MatrixXd& replicas,
                                                    const std::vector<std::uint32_t>& object_ids,
                                                    const std::vector<ObjectPair>& demonstrated,
                                                    const PairSelectionParams& params) {
  params.Validate();
  const auto column = ColumnsOf(replicas, object_ids, "ComputePairUncertainty");
  const auto counts = CountDemonstrations(column, demonstrated, "ComputePairUncertainty");
  std::vector<PairUncertainty> out;
  for (auto i = column.begin(); i != column.end(); ++i)
    for (auto j = std::next(i); j != column.end(); ++j)
      out.push_back(Uncertainty(replicas, column, ObjectPair(i->first, j->first), counts, params.measure));
  return out;
}

PairSelectionResult SelectNextPair(const Eigen::MatrixXd& replicas, const std::vector<std::uint32_t>& object_ids,
                                   const std::vector<ObjectPair>& served_pairs,
                                   const std::vector<ObjectPair>& demonstrated, const PairSelectionParams& params) {
  params.Validate();
  const auto column = ColumnsOf(replicas, object_ids, "SelectNextPair");
  const auto counts = CountDemonstrations(column, demonstrated, "SelectNextPair");
  PLIANT_THROW_UNLESS(!served_pairs.empty(), "SelectNextPair: served_pairs is empty");
  std::set<ObjectPair> seen;
  std::vector<PairUncertainty> served;
  for (const ObjectPair& p : served_pairs) {
    CheckKnown(column, p, "SelectNextPair", "served");
    PLIANT_THROW_UNLESS(seen.insert(p).second, "SelectNextPair: served pair " << p << " appears twice");
    served.push_back(Uncertainty(replicas, column, p, counts, params.measure));
  }
  // Widest spread first; then fewest demonstrations; then the smallest pair (a total order, so
  // the choice does not depend on the order of served_pairs).
  const auto better = [](const PairUncertainty& x, const PairUncertainty& y) {
    if (x.spread != y.spread) return x.spread > y.spread;
    if (x.num_demonstrations != y.num_demonstrations) return x.num_demonstrations < y.num_demonstrations;
    return x.pair < y.pair;
  };
  const PairUncertainty choice = *std::min_element(served.begin(), served.end(), better);
  const bool done =
      std::all_of(served.begin(), served.end(), [&](const PairUncertainty& u) { return u.spread < params.tolerance; });
  return PairSelectionResult{done ? PairSelectionStatus::kStop : PairSelectionStatus::kSelected, choice,
                             std::move(served)};
}

ObjectPair SelectRandomPair(const std::vector<ObjectPair>& served_pairs, core::Rng& rng) {
  PLIANT_THROW_UNLESS(!served_pairs.empty(), "SelectRandomPair: served_pairs is empty");
  return served_pairs[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(served_pairs.size()) - 1))];
}

}  // namespace pliant::learning
