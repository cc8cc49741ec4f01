#pragma once
/// @file
/// The plan options a user types, by name, and their checks: shared by the CLI
/// (`--max-triangles`) and the Python module (`max_triangles=`), so that both
/// accept the same values and say the same thing about the others.

#include <string>
#include <utility>
#include <vector>

#include "grasp/common/errors.hpp"
#include "grasp/plan/plan_mesh.hpp"

namespace grasp {

/// Option values by name, in the order help lists them.
template <typename E>
using Names = std::vector<std::pair<std::string, E>>;

const Names<Method>& method_names();            ///< I, II
const Names<Interaction>& interaction_names();  ///< paper, combinatorial, lp, centroid
const Names<Strategy>& strategy_names();        ///< random, antipodal, symmetric

/// How an option is spelled in messages.
enum class Spelling {
  kCli,     ///< --max-triangles
  kPython,  ///< max_triangles
};

/// `snake` ("max_triangles") as the user typed it.
std::string option_name(const std::string& snake, Spelling spelling);

/// The value named `name`. @throws InputError "OPTION: unknown value 'x'; use a, b".
template <typename E>
E value_named(const Names<E>& names, const std::string& name, const std::string& option) {
  std::string all;
  for (const auto& [key, value] : names) {
    if (key == name) return value;
    all += (all.empty() ? "" : ", ") + key;
  }
  throw InputError(option + ": unknown value '" + name + "'; use " + all);
}

/// Sets one term of the posture weights (`weights`) or of the ranking weights
/// (`rank_weights`) by name. @throws InputError naming the option for an unknown
/// term. The value's range is checked by check_request.
void set_weight(HeuristicWeights* w, const std::string& term, double value, Spelling spelling);
void set_weight(RankingWeights* w, const std::string& term, double value, Spelling spelling);

/// Checks every number of a request against its range (finite, positive where it
/// must be, counts within their limits, at least one weight > 0).
/// @throws InputError "OPTION: must be ..., got VALUE".
void check_request(const PlanRequest& request, Spelling spelling);

}  // namespace grasp
