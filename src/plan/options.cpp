#include "grasp/plan/options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "grasp/common/errors.hpp"

namespace grasp {
namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A set of weights: their option and terms, in the order messages list them.
template <class Weights>
struct WeightTerms {
  const char* option;
  std::vector<std::pair<const char*, double Weights::*>> terms;
};

const WeightTerms<HeuristicWeights>& terms_of(const HeuristicWeights*) {
  static const WeightTerms<HeuristicWeights> kTerms{
      "weights",
      {{"concurrency", &HeuristicWeights::concurrency},
       {"axis", &HeuristicWeights::axis},
       {"friction", &HeuristicWeights::friction},
       {"force", &HeuristicWeights::force},
       {"isotropy", &HeuristicWeights::isotropy}}};
  return kTerms;
}

const WeightTerms<RankingWeights>& terms_of(const RankingWeights*) {
  static const WeightTerms<RankingWeights> kTerms{"rank_weights",
                                                  {{"posture", &RankingWeights::posture},
                                                   {"epsilon", &RankingWeights::epsilon},
                                                   {"force", &RankingWeights::force}}};
  return kTerms;
}

template <class Weights>
std::string term_list(const WeightTerms<Weights>& t) {
  std::string all;
  for (const auto& term : t.terms) all += (all.empty() ? "" : ", ") + std::string(term.first);
  return all;
}

template <class Weights>
void set_term(Weights* w, const std::string& term, double value, Spelling spelling) {
  const WeightTerms<Weights>& t = terms_of(w);
  const std::string option = option_name(t.option, spelling);
  for (const auto& [name, member] : t.terms) {
    if (term != name) continue;
    w->*member = value;  // its range is check_weights's, which check_request runs
    return;
  }
  throw InputError(option + ": unknown term '" + term + "'; use " + term_list(t));
}

template <class Weights>
void check_weights(const Weights& w, Spelling spelling) {
  const WeightTerms<Weights>& t = terms_of(&w);
  double total = 0;
  for (const auto& [name, member] : t.terms) {
    const double v = w.*member;
    if (!(v >= 0 && v <= 1e6))
      throw InputError(option_name(t.option, spelling) + ": " + name +
                       ": must be a number in [0, 1e6], got " + number_text(v));
    total += v;
  }
  if (!(total > 0))
    throw InputError(option_name(t.option, spelling) + ": at least one weight must be > 0");
}

// The checks of one request, in the order of the CLI's help.
class RequestCheck {
 public:
  explicit RequestCheck(Spelling spelling) : spelling_(spelling) {}

  // v in (0, hi]: the upper bounds keep the arithmetic far from overflow.
  void positive(double v, double hi, const char* option, const char* what) const {
    if (!(v > 0 && v <= hi))
      fail(option, "must be a positive number, at most " + number_text(hi) + " (" + what + ")", v);
  }
  void within(double v, double lo, double hi, const char* option, const char* what = "") const {
    if (!(v >= lo && v <= hi))
      fail(option,
           "must be in [" + number_text(lo) + ", " + number_text(hi) + "]" +
               (*what != '\0' ? std::string(" (") + what + ")" : ""),
           v);
  }
  // Each component finite and within [-hi, hi].
  void bounded(const Eigen::Vector3d& v, double hi, const char* option, const char* what) const {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(v[i]) <= hi))
        throw InputError(option_name(option, spelling_) + ": component " + std::to_string(i) +
                         " must be a number within +-" + number_text(hi) + " (" + what + "), got " +
                         number_text(v[i]));
  }

 private:
  [[noreturn]] void fail(const char* option, const std::string& what, double v) const {
    throw InputError(option_name(option, spelling_) + ": " + what + ", got " + number_text(v));
  }
  Spelling spelling_;
};

void check_mesh_and_load(const PlanRequest& r, const RequestCheck& c) {
  if (r.scale) c.positive(*r.scale, 1e6, "scale", "metres per file unit, e.g. 0.001");
  c.within(static_cast<double>(r.max_triangles), 1, 1e12, "max_triangles");
  if (r.mass) c.positive(*r.mass, 1e6, "mass", "kilograms, e.g. 0.35");
  c.positive(r.density, 1e6, "density", "kg/m^3, e.g. 1000 for water");
  c.bounded(r.gravity_O, 1e4, "gravity", "m/s^2");
  if (r.com_O) c.bounded(*r.com_O, 1e6, "com", "m");
  if (r.load) {
    c.bounded(r.load->force_O, kMaxLoad, "load", "force [N]");
    c.bounded(r.load->p_OP, kMaxCoordinate, "load", "point [m]");
    c.bounded(r.load->couple_O, kMaxLoad, "load", "couple [N m]");
  }
}

}  // namespace

const Names<Method>& method_names() {
  static const Names<Method> kNames{{"I", Method::kI}, {"II", Method::kII}};
  return kNames;
}

const Names<Interaction>& interaction_names() {
  static const Names<Interaction> kNames{{"paper", Interaction::kPaper},
                                         {"combinatorial", Interaction::kCombinatorial},
                                         {"lp", Interaction::kLp},
                                         {"centroid", Interaction::kCentroid}};
  return kNames;
}

const Names<Strategy>& strategy_names() {
  static const Names<Strategy> kNames{{"random", Strategy::kRandom},
                                      {"antipodal", Strategy::kAntipodal},
                                      {"symmetric", Strategy::kSymmetric},
                                      {"closing", Strategy::kClosing}};
  return kNames;
}

std::string option_name(const std::string& snake, Spelling spelling) {
  if (spelling == Spelling::kPython) return snake;
  std::string s = "--" + snake;
  for (char& ch : s)
    if (ch == '_') ch = '-';
  return s;
}

void set_weight(HeuristicWeights* w, const std::string& term, double value, Spelling spelling) {
  set_term(w, term, value, spelling);
}

void set_weight(RankingWeights* w, const std::string& term, double value, Spelling spelling) {
  set_term(w, term, value, spelling);
}

void check_request(const PlanRequest& r, Spelling spelling) {
  const RequestCheck c(spelling);
  check_mesh_and_load(r, c);
  const PlanOptions& p = r.plan;
  c.within(p.sampler.fingers, 2, kMaxFingers, "fingers");
  c.within(p.sampler.candidates, 1, 1e7, "candidates");
  c.positive(p.sampler.mu, 10, "mu", "the friction coefficient, e.g. 0.5");
  if (p.sampler.strategies.empty())
    throw InputError(option_name("strategies", spelling) + ": give at least one strategy");
  for (std::size_t i = 0; i < p.sampler.strategies.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (p.sampler.strategies[i] == p.sampler.strategies[j])
        throw InputError(option_name("strategies", spelling) + ": " +
                         to_string(p.sampler.strategies[i]) +
                         " is given twice; give each strategy once");
  const bool antipodal_only = std::all_of(p.sampler.strategies.begin(), p.sampler.strategies.end(),
                                          [](Strategy s) { return s == Strategy::kAntipodal; });
  if (antipodal_only && p.sampler.fingers != 2)
    throw InputError(option_name("strategies", spelling) +
                     ": antipodal makes two-finger grasps only, and " +
                     option_name("fingers", spelling) + " is " + std::to_string(p.sampler.fingers) +
                     "; add random or symmetric, or plan with 2 fingers");
  // Closing needs a URDF hand of 3 or more fingers: alone, anything else gets nothing.
  const bool closing_only = std::all_of(p.sampler.strategies.begin(), p.sampler.strategies.end(),
                                        [](Strategy s) { return s == Strategy::kClosing; });
  const bool closes = r.hand && r.hand->kinematic && p.sampler.fingers >= 3;
  if (closing_only && !closes)
    throw InputError(option_name("strategies", spelling) +
                     ": closing needs a URDF hand of 3 or more fingers (parallel-jaw and the "
                     "fingertip model have none); add random or symmetric");
  c.within(p.safety_factor, 1, 100, "safety", "1 = the paper exactly");
  c.within(p.top, 1, 1e6, "top");
  c.within(p.refine, 1, 1e6, "refine");
  c.within(p.threads, 0, 1024, "threads", "0: all cores");
  c.within(p.lp_pyramid_sides, 3, 4096, "lp_pyramid_sides");
  c.within(p.quality_pyramid_sides, 3, 64, "quality_pyramid_sides");
  c.positive(p.solve.feasibility_tolerance, 0.1, "feasibility_tolerance", "e.g. 1e-9");
  check_weights(p.weights, spelling);
  check_weights(p.ranking, spelling);
}

}  // namespace grasp
