// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Actuation noise: what a commanded axis velocity becomes when the actuator executes it.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis) ch. 5 and Appendix B; Phillips-Grafflin & Berenson,
/// WAFR 2016. Each model perturbs one axis velocity v (|v| <= v_max, the axis' limit) by a
/// zero-mean draw (research notes §3.1):
///
///   additive      v + TN(σ)·bound                          (WAFR SE(2)/SE(3))
///   proportional  v + TN(σ)·bound·|v|                      (the WAFR R(7) trial)
///   thesis        v + TN(σ)·max(k_prop·|v|, k_min·v_max)   (the thesis' model)
///   binned        v + (actual − commanded) of a uniformly drawn sample of v's bin
///                 (measured pairs binned by commanded velocity; the thesis' Baxter joints)
///
/// TN(σ) is a normal of mean 0 and standard deviation σ truncated to [−1, 1] (drawn by
/// rejection), so additive noise never exceeds `bound`. NoActuationNoise returns v and draws
/// nothing, so a noise-free simulation consumes no random numbers and is bit-identical run to
/// run. Every model is a small value type; the random generator is an explicit argument.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <pliant/core/error.h>
#include <pliant/core/random.h>

namespace pliant::sim {

/// A draw of TN(σ): normal (mean 0, standard deviation `stddev` > 0) truncated to [−1, 1].
/// Rejection sampling; the acceptance rate is at least 68 % for σ <= 1 and falls towards 0 as σ
/// grows, so σ is capped at kMaxTruncatedNormalStddev.
inline constexpr double kMaxTruncatedNormalStddev = 100.0;
inline double SampleTruncatedNormal(double stddev, core::Rng& rng) {
  for (;;) {
    const double x = rng.Normal(0.0, stddev);
    if (x >= -1.0 && x <= 1.0) return x;
  }
}

/// No noise: the commanded velocity is executed exactly.
struct NoActuationNoise {};

/// v + TN(stddev)·bound.
struct AdditiveNoise {
  double stddev = 0.5;  ///< σ of TN, in (0, kMaxTruncatedNormalStddev].
  double bound = 0.0;   ///< Largest perturbation, same units as v, >= 0.
};

/// v + TN(stddev)·bound·|v|.
struct ProportionalNoise {
  double stddev = 0.5;  ///< σ of TN, in (0, kMaxTruncatedNormalStddev].
  double bound = 0.0;   ///< Largest perturbation as a fraction of |v|, >= 0.
};

/// v + TN(stddev)·max(k_prop·|v|, k_min·v_max): proportional, with a floor at low speed.
struct ThesisNoise {
  double stddev = 0.5;  ///< σ of TN, in (0, kMaxTruncatedNormalStddev].
  double k_prop = 0.0;  ///< Fraction of |v|, >= 0.
  double k_min = 0.0;   ///< Fraction of the axis' velocity limit, >= 0.
};

/// One measured pair: the velocity commanded and the one the actuator achieved.
struct VelocitySample {
  double commanded = 0.0;
  double actual = 0.0;
};

/// Data-driven noise: samples sorted into `bins` equal bins of commanded velocity spanning the
/// samples' range; v's bin (v outside the range: the first or last bin) supplies the error
/// actual − commanded of one of its samples, drawn uniformly.
class BinnedNoise final {
 public:
  /// @throws std::invalid_argument for no samples, a non-finite sample, bins < 1, bins > 1 over
  ///         samples that all command the same velocity, or a bin without samples (naming the
  ///         bin and its range: choose fewer bins).
  BinnedNoise(std::vector<VelocitySample> samples, int bins) : bins_(bins) {
    PLIANT_THROW_UNLESS(!samples.empty(), "BinnedNoise: no samples");
    PLIANT_THROW_UNLESS(bins >= 1, "BinnedNoise: bins must be >= 1, got " << bins);
    lo_ = hi_ = samples.front().commanded;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const VelocitySample& s = samples[i];
      PLIANT_THROW_UNLESS(std::isfinite(s.commanded) && std::isfinite(s.actual),
                          "BinnedNoise: sample " << i << " is not finite (commanded " << s.commanded << ", actual "
                                                 << s.actual << ")");
      lo_ = std::min(lo_, s.commanded);
      hi_ = std::max(hi_, s.commanded);
    }
    PLIANT_THROW_UNLESS(bins == 1 || hi_ > lo_, "BinnedNoise: every sample commands " << lo_ << ", so there is no range to cut into "
                                                                          << bins << " bins; use bins = 1");
    errors_.resize(static_cast<std::size_t>(bins));
    for (const VelocitySample& s : samples) errors_[static_cast<std::size_t>(Bin(s.commanded))].push_back(s.actual - s.commanded);
    for (int b = 0; b < bins; ++b)
      PLIANT_THROW_UNLESS(!errors_[static_cast<std::size_t>(b)].empty(),
                          "BinnedNoise: bin " << b << " of " << bins << " (commanded velocity in [" << BinLow(b) << ", "
                                              << BinLow(b + 1) << ")) has no samples; use fewer bins");
  }

  /// v plus one error drawn from v's bin.
  double Perturb(double v, core::Rng& rng) const {
    const std::vector<double>& e = errors_[static_cast<std::size_t>(Bin(v))];
    return v + e[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(e.size()) - 1))];
  }

  /// Bin of a commanded velocity (clamped to [0, bins)).
  int Bin(double v) const {
    if (!(hi_ > lo_)) return 0;
    const double t = (v - lo_) / (hi_ - lo_) * bins_;
    return std::clamp(static_cast<int>(std::floor(t)), 0, bins_ - 1);
  }
  /// Lower edge of bin b (b = bins: the upper edge of the last bin).
  double BinLow(int b) const { return lo_ + (hi_ - lo_) * b / bins_; }
  int bins() const { return bins_; }
  /// The errors actual − commanded of bin b, in sample order.
  const std::vector<double>& errors(int b) const { return errors_.at(static_cast<std::size_t>(b)); }

 private:
  int bins_ = 1;
  double lo_ = 0.0, hi_ = 0.0;
  std::vector<std::vector<double>> errors_;
};

/// One axis' noise model.
using ActuationNoise = std::variant<NoActuationNoise, AdditiveNoise, ProportionalNoise, ThesisNoise, BinnedNoise>;

/// The model's name: none, additive, proportional, thesis, binned.
inline std::string NoiseName(const ActuationNoise& noise) {
  static const char* const kNames[] = {"none", "additive", "proportional", "thesis", "binned"};
  return kNames[noise.index()];
}

/// @throws std::invalid_argument naming the model, the field and its value.
inline void Validate(const ActuationNoise& noise) {
  const auto stddev_ok = [](double s) { return std::isfinite(s) && s > 0.0 && s <= kMaxTruncatedNormalStddev; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (const auto* a = std::get_if<AdditiveNoise>(&noise)) {
    PLIANT_THROW_UNLESS(stddev_ok(a->stddev), "additive noise: stddev must be in (0, 100], got " << a->stddev);
    PLIANT_THROW_UNLESS(non_negative(a->bound), "additive noise: bound must be finite and >= 0, got " << a->bound);
  } else if (const auto* p = std::get_if<ProportionalNoise>(&noise)) {
    PLIANT_THROW_UNLESS(stddev_ok(p->stddev), "proportional noise: stddev must be in (0, 100], got " << p->stddev);
    PLIANT_THROW_UNLESS(non_negative(p->bound), "proportional noise: bound must be finite and >= 0, got " << p->bound);
  } else if (const auto* t = std::get_if<ThesisNoise>(&noise)) {
    PLIANT_THROW_UNLESS(stddev_ok(t->stddev), "thesis noise: stddev must be in (0, 100], got " << t->stddev);
    PLIANT_THROW_UNLESS(non_negative(t->k_prop), "thesis noise: k_prop must be finite and >= 0, got " << t->k_prop);
    PLIANT_THROW_UNLESS(non_negative(t->k_min), "thesis noise: k_min must be finite and >= 0, got " << t->k_min);
  }
}

/// The velocity the actuator executes for commanded v on an axis with velocity limit v_max
/// (see the file comment). The model must be valid (Validate).
inline double PerturbVelocity(const ActuationNoise& noise, double v, double v_max, core::Rng& rng) {
  switch (noise.index()) {
    case 0: return v;
    case 1: {
      const auto& a = std::get<AdditiveNoise>(noise);
      return v + SampleTruncatedNormal(a.stddev, rng) * a.bound;
    }
    case 2: {
      const auto& p = std::get<ProportionalNoise>(noise);
      return v + SampleTruncatedNormal(p.stddev, rng) * p.bound * std::abs(v);
    }
    case 3: {
      const auto& t = std::get<ThesisNoise>(noise);
      return v + SampleTruncatedNormal(t.stddev, rng) * std::max(t.k_prop * std::abs(v), t.k_min * v_max);
    }
    default: return std::get<BinnedNoise>(noise).Perturb(v, rng);
  }
}

}  // namespace pliant::sim
