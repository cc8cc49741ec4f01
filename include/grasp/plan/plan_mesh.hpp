#pragma once
/// @file
/// `grasp plan` for one mesh file, end to end, as a struct: load and check the
/// mesh, its mass properties, the load, then plan_grasps. No JSON here: the
/// io stage writes a MeshPlan (io/plan_json.hpp). Shared by `plan`, `batch` and
/// any program that links the library.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp/mesh/mesh.hpp"
#include "grasp/plan/planner.hpp"
#include "grasp/reach/hand.hpp"
#include "grasp/solve/wrench.hpp"

namespace grasp {

/// What to plan, and how. Every field has the CLI's default.
struct PlanRequest {
  std::string mesh_path;
  std::string units{"m"};       ///< m, cm, mm or in (ignored when scale is set)
  std::optional<double> scale;  ///< metres per file unit
  std::size_t max_triangles{5'000'000};
  std::optional<double> mass;                  ///< [kg]; else density * volume
  double density{1000.0};                      ///< [kg/m^3] (water)
  Eigen::Vector3d gravity_O{0.0, 0.0, -9.81};  ///< [m/s^2], mesh frame
  std::optional<Eigen::Vector3d> com_O;        ///< [m]; else the solid's (open: filled)
  std::optional<Wrench> load;                  ///< replaces the weight when set
  std::string load_source;                     ///< file the load came from, for the output
  /// The hand; unset: default_hand (the parametric fingertip model).
  /// (io/hand_json.hpp's load_hand reads a preset name or a hand file.)
  std::optional<HandModel> hand;
  PlanOptions plan;
};

/// The mesh as loaded and checked, in the object frame O.
struct MeshInfo {
  std::string file;    ///< as given
  std::string sha256;  ///< of the file's bytes, lowercase hex
  std::string format;  ///< assimp's format id, e.g. "obj"
  std::size_t triangles{0};
  std::size_t vertices{0};
  std::string units;   ///< "m", "cm", "mm", "in", or "scale" when a scale was given
  double scale{kNaN};  ///< metres per file unit
  Eigen::Vector3d bbox_min_O{kNaN, kNaN, kNaN};  ///< [m]
  Eigen::Vector3d bbox_max_O{kNaN, kNaN, kNaN};  ///< [m]
  bool watertight{false};                        ///< closed and manifold
  /// Every edge has two triangles and the mesh is oriented outward: it bounds a
  /// solid, also with pinch vertices (then not watertight).
  bool closed{false};
  bool reoriented{false};  ///< the triangles were turned to face outward
  int components{0};
  /// Holes patched to estimate the mass properties of an open mesh (the plan
  /// uses the original surface); 0 for a closed mesh or when --com and --mass
  /// were given.
  std::size_t holes_filled{0};
  /// [m^3]; of the filled solid when holes_filled > 0; NaN when unknown (an open
  /// mesh with --com and --mass, or whose holes could not be filled with --load).
  double volume{kNaN};
  Eigen::Vector3d center_of_mass_O{kNaN, kNaN, kNaN};  ///< [m]; --com wins
  std::size_t degenerate_dropped{0};
};

/// The load the fingers apply together, and where it came from.
struct PlanLoad {
  Wrench wrench;                                ///< on the object, in O
  bool from_file{false};                        ///< a --load file rather than the weight
  std::string file;                             ///< that file, when from_file
  double mass{kNaN};                            ///< [kg]; NaN for a --load
  Eigen::Vector3d gravity_O{kNaN, kNaN, kNaN};  ///< [m/s^2]; NaN for a --load
};

/// Wall-clock seconds per stage (sampling, reachability, solve and scoring are
/// in result.stats, summed over threads).
struct PlanTimings {
  double load{0};     ///< reading, checking and orienting the mesh
  double surface{0};  ///< the surface's search structures (one CGAL AABB tree)
  double total{0};
};

/// One mesh, planned.
struct MeshPlan {
  MeshInfo mesh;
  PlanLoad load;
  HandModel hand;
  PlanOptions settings;  ///< as used (fingers, seed, mu, weights...)
  PlanResult result;     ///< grasps best first, and the statistics
  PlanTimings seconds;
  /// Plain sentences prefixed with the mesh path: an open mesh, estimated mass
  /// properties, assimp's messages.
  std::vector<std::string> warnings;

  /// Whether any grasp was returned (it may not hold).
  bool found() const { return !result.grasps.empty(); }
  /// Whether any returned grasp holds (the CLI's exit code 1 when not).
  bool holds() const {
    for (const PlannedGrasp& g : result.grasps)
      if (g.assessment.holds) return true;
    return false;
  }
};

/// One sentence on why no returned grasp holds, with what to try ("" when one holds).
std::string why_none(const MeshPlan& plan);

/// A mesh file read, checked and oriented for planning: plan_mesh's first step,
/// kept so that one file can be planned several times (the Python module's
/// load_mesh) without reading it again.
struct LoadedMesh {
  TriangleMesh mesh;  ///< [m], frame O; turned to face outward when closed
  /// What the file gave: everything but the mass properties (volume, centre of
  /// mass, holes_filled), which depend on the request.
  MeshInfo info;
  std::vector<std::string> warnings;  ///< assimp's, prefixed with the path
  double seconds{0};                  ///< reading, checking, orienting and hashing
};

/// Reads request.mesh_path with its units, scale and max_triangles.
/// @throws FileError for a missing or unreadable file; InputError or
///   std::invalid_argument for bad content or units.
LoadedMesh load_plan_mesh(const PlanRequest& request);

/// Plans a mesh loaded by load_plan_mesh; the request's mesh_path, units, scale and
/// max_triangles are not used (the mesh's own are reported). Same result as
/// plan_mesh(request) for the request that loaded it.
MeshPlan plan_mesh(const PlanRequest& request, const LoadedMesh& mesh);

/// Plans one mesh. The result is the same for every thread count. The volume and
/// centre of mass come from the solid a closed mesh bounds; for an open mesh
/// without --com and --mass they are estimated by filling its holes (with a
/// warning); --com and --mass win.
/// @throws InputError or std::invalid_argument for bad input (the mesh file, units,
///   fingers against the hand, an open mesh whose holes cannot be filled to a
///   solid and no --com and --mass, a zero volume);
///   a missing or unreadable mesh file is std::invalid_argument from load_mesh too
///   (only hashing throws FileError so far).
MeshPlan plan_mesh(const PlanRequest& request);

/// The hand used when PlanRequest::hand is unset: the parametric fingertip model,
/// "fingertips-2" for 2 fingers, else "fingertips". (The CLI and Python default to
/// the URDF hands instead: io/hand_json.hpp's default_hand_name.)
HandModel default_hand(int fingers);

/// Metres per unit for "m", "cm", "mm", "in". @throws std::invalid_argument.
double units_to_metres(const std::string& units);

}  // namespace grasp
