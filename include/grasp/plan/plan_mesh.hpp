#pragma once
/// @file
/// `grasp plan` for one mesh file, end to end: load, check, mass properties, the
/// load, the hand, planning, and the documented JSON. Shared by `plan` and `batch`.

#include <optional>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/reach/hand.hpp"
#include "grasp/mesh/mesh.hpp"
#include "grasp/plan/planner.hpp"
#include "grasp/solve/wrench.hpp"

namespace grasp {

struct PlanRequest {
  std::string mesh_path;
  std::string units{"m"};                 ///< m, cm, mm or in (ignored when scale is set)
  std::optional<double> scale;            ///< metres per file unit
  std::size_t max_triangles{5'000'000};
  std::optional<double> mass;             ///< [kg]; else density * volume
  double density{1000.0};                 ///< [kg/m^3] (water)
  Eigen::Vector3d gravity_O{0.0, 0.0, -9.81};  ///< [m/s^2], mesh frame
  std::optional<Eigen::Vector3d> com_O;   ///< [m]; required for an open mesh
  std::optional<Wrench> load;             ///< replaces the weight when set
  std::string load_source;                ///< file the load came from, for the output
  std::string hand{""};                   ///< preset or file; "" = by finger count
  PlanOptions plan;
};


/// Plans one mesh and returns the `grasp plan` JSON. `found` is set to whether any
/// grasp survived. Warnings (open mesh, missing materials) go to `warnings`.
/// @throws std::invalid_argument for bad input (file, units, hand, load...).
nlohmann::ordered_json plan_mesh(const PlanRequest& request, bool* found,
                                 std::vector<std::string>* warnings);

/// Metres per unit for "m", "cm", "mm", "in". @throws std::invalid_argument.
double units_to_metres(const std::string& units);

/// The SHA-256 of a file as lowercase hex. @throws std::invalid_argument.
std::string sha256_file(const std::string& path);

}  // namespace grasp
