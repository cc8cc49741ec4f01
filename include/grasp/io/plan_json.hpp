#pragma once
/// @file
/// The `grasp plan` JSON document (schema/plan.schema.json) from a MeshPlan.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "grasp/plan/plan_mesh.hpp"

namespace grasp {

/// The document `grasp plan` prints: mesh, load, hand, settings, stats, grasps.
nlohmann::ordered_json plan_json(const MeshPlan& plan);

/// The document's "settings" object for these options (what shapes the grasps).
nlohmann::ordered_json plan_settings_json(const PlanOptions& options);

}  // namespace grasp
