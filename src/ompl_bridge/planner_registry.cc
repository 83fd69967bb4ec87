// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of planner_registry.h.
#include <pliant/ompl_bridge/planner_registry.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>
#include <pliant/ompl_bridge/deformation_astar_planner.h>
#include <pliant/ompl_bridge/gradient_trrt_planner.h>
#include <pliant/ompl_bridge/probe_insertion_planner.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The lower end of an OMPL range suggestion "lo:hi" or "lo:step:hi"; nullopt for other forms
// (e.g. the boolean "0,1") or a suggestion that does not start with a number.
std::optional<double> SuggestedMinimum(const std::string& suggestion) {
  const std::size_t colon = suggestion.find(':');
  if (colon == std::string::npos) return std::nullopt;
  return core::ParseDouble(suggestion.substr(0, colon));
}

// OMPL 1.5.2's AnytimePathShortening with a checked `planners` parameter: its setPlanners skips
// an unknown planner name with only a log message and then dereferences an empty list when that
// name carries parameters (and an empty list, its own getter's value before setup, crashes the
// same way); and its getter writes the KPIECE family as getName() does ("LBKPIECE1"), which its
// setter does not take. Here the getter's names are read back, an unknown name or a malformed
// parameter is an error, and an empty list means "num_planners default planners", as before any
// list was set.
class CheckedAnytimePathShortening final : public og::AnytimePathShortening {
 public:
  explicit CheckedAnytimePathShortening(const ob::SpaceInformationPtr& si) : AnytimePathShortening(si) {
    Planner::declareParam<std::string>("planners", this, &CheckedAnytimePathShortening::SetPlannerList,
                                       &AnytimePathShortening::getPlanners);
  }

 private:
  void SetPlannerList(const std::string& list) {
    static const char* const kKnown[] = {"BFMT",        "BiEST",   "BiTRRT",   "BITstar",   "BKPIECE",    "EST",
                                         "FMT",         "KPIECE",  "LazyLBTRRT", "LazyPRM", "LazyPRMstar", "LazyRRT",
                                         "LBKPIECE",    "LBTRRT",  "PDST",     "PRM",       "PRMstar",    "ProjEST",
                                         "RRT",         "RRTConnect", "RRTstar", "RRTXstatic", "SBL",      "SPARS",
                                         "SPARStwo",    "SST",     "STRIDE",   "TRRT"};
    if (list.empty()) {
      planners_.clear();
      return;
    }
    std::string accepted;  // the list with the getter's planner names in the setter's spelling
    std::size_t begin = 0;
    while (begin <= list.size()) {
      const std::size_t end = std::min(list.find(',', begin), list.size());
      const std::string item = list.substr(begin, end - begin);
      const std::size_t bracket = item.find('[');
      std::string name = item.substr(0, bracket);
      if (name == "KPIECE1" || name == "BKPIECE1" || name == "LBKPIECE1") name.pop_back();
      accepted += (accepted.empty() ? "" : ",") + name + (bracket == std::string::npos ? "" : item.substr(bracket));
      PLIANT_THROW_UNLESS(std::find(std::begin(kKnown), std::end(kKnown), name) != std::end(kKnown),
                          "aps: planners: unknown planner '" << name << "' in '" << list << "'");
      if (bracket != std::string::npos) {
        PLIANT_THROW_UNLESS(item.back() == ']', "aps: planners: '" << item << "' lacks its closing ']'");
        std::size_t p = bracket + 1;
        while (p < item.size() - 1) {
          const std::size_t q = std::min(item.find(' ', p), item.size() - 1);
          const std::string kv = item.substr(p, q - p);
          PLIANT_THROW_UNLESS(kv.empty() || (kv.find('=') != std::string::npos && kv.front() != '='),
                              "aps: planners: parameter '" << kv << "' of " << name << " is not KEY=VALUE");
          p = q + 1;
        }
      }
      begin = end + 1;
    }
    setPlanners(accepted);
  }
};

std::string Lowercase(const std::string& s) {
  std::string out = s;
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string Trim(const std::string& s) {
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  auto begin = std::find_if_not(s.begin(), s.end(), blank);
  auto end = std::find_if_not(s.rbegin(), std::string::const_reverse_iterator(begin), blank).base();
  return std::string(begin, end);
}

template <typename Range>
std::string Join(const Range& names) {
  std::ostringstream out;
  bool first = true;
  for (const std::string& n : names) {
    out << (first ? "" : ", ") << n;
    first = false;
  }
  return out.str();
}

template <typename T>
ob::PlannerAllocator Make() {
  return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<T>(si); };
}

}  // namespace

PlannerRegistry PlannerRegistry::Default() {
  PlannerRegistry r;
  r.Register("trrt", Make<og::TRRT>());
  r.Register("bitrrt", Make<og::BiTRRT>());
  r.Register("lbtrrt", Make<og::LBTRRT>());
  r.Register("rrtstar", Make<og::RRTstar>());
  r.Register("informedrrtstar", Make<og::InformedRRTstar>());
  r.Register("sorrtstar", Make<og::SORRTstar>());
  r.Register("rrtsharp", Make<og::RRTsharp>());
  r.Register("rrtxstatic", Make<og::RRTXstatic>());
  r.Register("prmstar", Make<og::PRMstar>());
  r.Register("prm", Make<og::PRM>());
  r.Register("lazyprm", Make<og::LazyPRM>());
  r.Register("lazyprmstar", Make<og::LazyPRMstar>());
  r.Register("rrtconnect", Make<og::RRTConnect>());
  r.Register("rrt", Make<og::RRT>());
  r.Register("lazyrrt", Make<og::LazyRRT>());
  r.Register("est", Make<og::EST>());
  r.Register("biest", Make<og::BiEST>());
  r.Register("projest", Make<og::ProjEST>());
  r.Register("kpiece", Make<og::KPIECE1>());
  r.Register("bkpiece", Make<og::BKPIECE1>());
  r.Register("lbkpiece", Make<og::LBKPIECE1>());
  r.Register("sbl", Make<og::SBL>());
  r.Register("stride", Make<og::STRIDE>());
  r.Register("pdst", Make<og::PDST>());
  r.Register("fmt", Make<og::FMT>());
  r.Register("bfmt", Make<og::BFMT>());
  r.Register("bitstar", Make<og::BITstar>());
  r.Register("abitstar", Make<og::ABITstar>());
  r.Register("aitstar", Make<og::AITstar>());
  r.Register("sst", Make<og::SST>());
  r.Register("spars", Make<og::SPARS>());
  r.Register("spars2", Make<og::SPARStwo>());
  r.Register("prrt", Make<og::pRRT>());
  r.Register("psbl", Make<og::pSBL>());
  r.Register("cforest", Make<og::CForest>());
  r.Register("aps", Make<CheckedAnytimePathShortening>());  // OMPL.app's benchmark configs use it
  r.Register("deformationastar", &DeformationAStarPlanner::Allocate);
  r.Register("gradienttrrt", &GradientTrrtPlanner::Allocate);
  r.Register("probeinsertion", &ProbeInsertionPlanner::Allocate);
  return r;
}

void PlannerRegistry::Register(const std::string& name, ob::PlannerAllocator allocator) {
  const std::string key = Lowercase(Trim(name));
  PLIANT_THROW_UNLESS(!key.empty(), "PlannerRegistry::Register: empty planner name '" << name << "'");
  PLIANT_THROW_UNLESS(static_cast<bool>(allocator), "PlannerRegistry::Register: empty allocator for '" << key << "'");
  PLIANT_THROW_UNLESS(allocators_.count(key) == 0,
                      "PlannerRegistry::Register: planner '" << key << "' is already registered");
  allocators_.emplace(key, std::move(allocator));
}

bool PlannerRegistry::Contains(const std::string& name) const {
  return allocators_.count(Lowercase(Trim(name))) > 0;
}

ob::PlannerPtr PlannerRegistry::Allocate(const std::string& name, const ob::SpaceInformationPtr& si,
                                         const std::map<std::string, std::string>& params) const {
  const std::string key = Lowercase(Trim(name));
  const auto it = allocators_.find(key);
  PLIANT_THROW_UNLESS(it != allocators_.end(),
                      "PlannerRegistry: unknown planner '" << name << "' (known: " << Join(Names()) << ")");
  PLIANT_THROW_UNLESS(si != nullptr, "PlannerRegistry: space information is null for planner '" << key << "'");
  ob::PlannerPtr planner = it->second(si);
  PLIANT_THROW_UNLESS(planner != nullptr, "PlannerRegistry: the allocator of '" << key << "' returned null");
  ob::ParamSet& set = planner->params();
  for (const auto& [raw_key, raw_value] : params) {
    const std::string param = Trim(raw_key);
    std::string value = Trim(raw_value);
    // OMPL prints an infinite double parameter (e.g. T-RRT's cost_threshold) as "inf" but its
    // parser rejects "inf"; read it as the largest decade a double holds, so what a planner
    // reports can be given back.
    const std::string lower = Lowercase(value);
    if (lower == "inf" || lower == "+inf" || lower == "infinity") value = "1e308";
    if (lower == "-inf" || lower == "-infinity") value = "-1e308";
    if (!set.hasParam(param)) {
      std::vector<std::string> known;
      set.getParamNames(known);
      std::sort(known.begin(), known.end());
      PLIANT_THROW_UNLESS(false, "PlannerRegistry: planner '" << key << "' has no parameter '" << param
                                                              << "' (its parameters: " << Join(known) << ")");
    }
    // OMPL declares most numeric parameters with a range suggestion "lo:step:hi" but its
    // setters do not enforce it: a negative range or goal bias was silently taken as "auto".
    // A suggestion starting at 0 or above makes a negative value an error. The suggestion itself
    // is no bound: LazyPRM's max_nearest_neighbors suggests 8 and defaults to 0, and OMPL.app
    // scenes need ranges past the suggested 10000.
    if (const std::optional<double> lo = SuggestedMinimum(set.getParam(param)->getRangeSuggestion())) {
      const std::optional<double> v = core::ParseDouble(value);
      PLIANT_THROW_UNLESS(!v || *lo < 0.0 || *v >= 0.0, "PlannerRegistry: planner '"
                                                            << key << "' parameter '" << param << "': invalid value '"
                                                            << value << "' (must be >= 0)");
    }
    bool accepted = false;
    std::string reason = "OMPL rejected the value";
    try {
      accepted = set.setParam(param, value);
    } catch (const std::exception& e) {  // ompl::stod throws std::runtime_error for non-numbers.
      reason = e.what();
    }
    PLIANT_THROW_UNLESS(accepted, "PlannerRegistry: planner '" << key << "' parameter '" << param << "': invalid value '"
                                                               << value << "' (" << reason << ")");
  }
  return planner;
}

std::vector<std::string> PlannerRegistry::Names() const {
  std::vector<std::string> names;
  names.reserve(allocators_.size());
  for (const auto& entry : allocators_) names.push_back(entry.first);
  return names;
}

}  // namespace pliant::ompl_bridge
