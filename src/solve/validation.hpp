#pragma once
// The problem checks behind validate_problem and validate_batch (one set of
// rules and messages for both), and the batch size check solve_batch runs.

#include <cstddef>
#include <optional>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/force_distribution_batch.hpp"

namespace grasp::detail {

// Throws std::invalid_argument as validate_problem documents; with a grasp index
// the message starts "grasps[g]: ", as validate_batch documents.
void check_problem(const Contact* contacts, int n, const Wrench& load,
                   std::optional<std::size_t> grasp = std::nullopt);

// Throws std::invalid_argument unless n is in 2..8 and the arrays have the sizes
// n, count and stride imply.
void check_batch_sizes(const GraspBatch& batch);

}  // namespace grasp::detail
