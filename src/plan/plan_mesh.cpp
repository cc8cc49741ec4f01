#include "grasp/plan/plan_mesh.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "grasp/common/errors.hpp"
#include "grasp/common/geometry.hpp"
#include "grasp/common/timing.hpp"
#include "grasp/io/file_hash.hpp"
#include "grasp/mesh/mesh.hpp"
#include "grasp/surface/hole_filling.hpp"
#include "grasp/surface/surface.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

HandModel checked_hand(const PlanRequest& req) {
  const int n = req.plan.sampler.fingers;
  if (n < 2 || n > kMaxFingers)
    throw InputError("--fingers: must be 2 to 5, got " + std::to_string(n));
  HandModel hand = req.hand ? *req.hand : default_hand(n);
  if (n < hand.min_fingers || n > hand.max_fingers)
    throw InputError("--fingers: hand '" + hand.name + "' takes " +
                     std::to_string(hand.min_fingers) + " to " + std::to_string(hand.max_fingers) +
                     " fingers, got " + std::to_string(n) + "; choose another --hand or --fingers");
  return hand;
}

// Fills what MeshInfo says about the loaded file.
void describe_loaded(const PlanRequest& req, const LoadOptions& lo, const LoadReport& report,
                     const TriangleMesh& mesh, const MeshCheck& check, MeshInfo* out) {
  MeshInfo& info = *out;
  info.file = req.mesh_path;
  info.format = report.format;
  info.triangles = mesh.triangles.size();
  info.vertices = mesh.vertices.size();
  info.units = req.scale ? "scale" : req.units;
  info.scale = lo.scale;
  const Eigen::AlignedBox3d box = bounding_box(mesh.vertices);
  info.bbox_min_O = box.min();
  info.bbox_max_O = box.max();
  info.closed = check.closed && check.outward;
  info.watertight = info.closed && check.manifold;
  info.reoriented = check.reoriented;
  info.components = check.components;
  info.degenerate_dropped = report.degenerate_dropped;
}

// A warning when the object's size is outside what a hand grasps (under 5 mm or
// over 2 m across): usually the wrong unit. Names the unit that would make it
// 1 cm to 1 m, if one does.
std::optional<std::string> size_warning(const MeshInfo& info) {
  const double across = (info.bbox_max_O - info.bbox_min_O).maxCoeff();  // [m]
  if (!(across < 0.005 || across > 2.0)) return std::nullopt;
  std::ostringstream os;
  os.precision(3);
  os << info.file << ": the object is " << (across >= 1.0 ? across : across * 1000)
     << (across >= 1.0 ? " m" : " mm") << " across, " << (across < 0.005 ? "smaller" : "larger")
     << " than a hand grasps";
  // The unit that makes the object nearest 10 cm across, of those giving 1 cm to 1 m.
  const double per_unit = info.scale;  // metres per file unit as read
  const char* best = nullptr;
  double best_distance = 0;
  for (const char* unit : {"mm", "cm", "in", "m"}) {
    const double as_unit = across / per_unit * units_to_metres(unit);
    const double distance = std::abs(std::log10(as_unit / 0.1));
    if (as_unit >= 0.01 && as_unit <= 1.0 && units_to_metres(unit) != per_unit &&
        (best == nullptr || distance < best_distance)) {
      best = unit;
      best_distance = distance;
    }
  }
  if (best != nullptr) {
    const std::string u = best;
    os << "; it looks like "
       << (u == "mm"   ? "millimetres"
           : u == "cm" ? "centimetres"
           : u == "in" ? "inches"
                       : "metres")
       << ": try --units " << u;
    return os.str();
  }
  os << "; check --units or --scale";
  return os.str();
}

// Whether a volume is a solid's, not rounding off zero (flat or self-cancelling).
bool encloses_volume(double volume, const MeshInfo& info) {
  return volume > 1e-15 * std::pow((info.bbox_max_O - info.bbox_min_O).norm(), 3);
}

std::string holes_text(std::size_t n) { return std::to_string(n) + (n == 1 ? " hole" : " holes"); }

// Why filled_mass_properties gave no solid, for the error message.
std::string why_not_solid(const FilledMassProperties& f) {
  if (f.holes_filled < f.holes)
    return std::to_string(f.holes_filled) + " of " + holes_text(f.holes) + " filled";
  if (!f.closed) return "the filled mesh is not closed";
  return "the filled mesh encloses zero volume";
}

// The solid a closed mesh bounds.
void closed_mass_properties(const TriangleMesh& mesh, MeshInfo* info) {
  const MassProperties mp = mass_properties(mesh);
  if (!encloses_volume(mp.volume, *info))
    throw InputError(info->file +
                     ": the mesh encloses zero volume (flat or "
                     "self-cancelling); give a solid object");
  info->volume = mp.volume;
  info->center_of_mass_O = mp.center_of_mass_O;
}

// An open mesh: what --com and --mass do not give is estimated from the mesh with
// its holes filled; the plan still uses the original surface.
void open_mass_properties(const TriangleMesh& mesh, const PlanRequest& req, MeshPlan* plan) {
  MeshInfo& info = plan->mesh;
  const std::string open = info.file + ": the mesh is not closed (or not orientable); ";
  if (req.com_O && (req.mass || req.load)) {
    plan->warnings.push_back(open +
                             "planning it as a surface, its mass properties from --com and "
                             "--mass (or --load)");
    return;
  }
  const FilledMassProperties f = filled_mass_properties(mesh);
  if (f.closed && encloses_volume(f.mass.volume, info)) {
    info.volume = f.mass.volume;
    info.center_of_mass_O = f.mass.center_of_mass_O;
    info.holes_filled = f.holes_filled;
    plan->warnings.push_back(
        open + "its volume and centre of mass are an estimate from the solid with its " +
        holes_text(f.holes_filled) +
        " filled (the grasps use only the original surface); "
        "give --com X,Y,Z and --mass KG to override");
    return;
  }
  if (!req.load)
    throw InputError(info.file + ": open mesh whose holes could not be filled to a solid (" +
                     why_not_solid(f) +
                     "): its centre of mass is unknown; give --com X,Y,Z and --mass, or a --load");
  plan->warnings.push_back(open + "planning it as a surface; its centre of mass is unknown (" +
                           why_not_solid(f) + "), give --com X,Y,Z");
}

// Volume and centre of mass: from the solid when it is closed, else from --com and
// --mass or an estimate; --com wins.
void mass_properties_of(const TriangleMesh& mesh, const PlanRequest& req, MeshPlan* plan) {
  if (plan->mesh.closed)
    closed_mass_properties(mesh, &plan->mesh);
  else
    open_mass_properties(mesh, req, plan);
  if (req.com_O) plan->mesh.center_of_mass_O = *req.com_O;
}

// The load the fingers apply: minus the weight through the centre of mass, or --load.
PlanLoad object_load(const PlanRequest& req, const MeshInfo& info) {
  PlanLoad load;
  if (req.load) {
    load.wrench = *req.load;
    load.from_file = true;
    load.file = req.load_source;
    return load;
  }
  if (req.mass)
    load.mass = *req.mass;
  else if (std::isfinite(info.volume))
    load.mass = req.density * info.volume;
  else
    throw InputError(info.file +
                     ": open mesh: give --mass (its volume, and so "
                     "--density, is undefined)");
  load.gravity_O = req.gravity_O;
  load.wrench.force_O = -load.mass * req.gravity_O;
  load.wrench.p_OP = info.center_of_mass_O;
  load.wrench.couple_O.setZero();
  return load;
}

// One spatial index per mesh: the Surface's face tree, which the reachability
// checks share.
struct SearchTrees {
  std::unique_ptr<Surface> surface;
  std::unique_ptr<Reachability> reach;
  std::unique_ptr<HandCollision> collision;  ///< kinematic hands: FCL's BVH of the object
};
SearchTrees build_trees(const TriangleMesh& mesh, const HandModel& hand) {
  SearchTrees trees;
  trees.surface = std::make_unique<Surface>(mesh);
  trees.reach = std::make_unique<Reachability>(*trees.surface, hand);
  if (hand.kinematic) trees.collision = std::make_unique<HandCollision>(mesh, *hand.kinematic);
  return trees;
}

}  // namespace

HandModel default_hand(int fingers) {
  return hand_preset(fingers == 2 ? "fingertips-2" : "fingertips");
}

double units_to_metres(const std::string& units) {
  if (units == "m") return 1.0;
  if (units == "cm") return 0.01;
  if (units == "mm") return 0.001;
  if (units == "in") return 0.0254;
  throw InputError("--units: unknown unit '" + units + "'; use m, cm, mm or in");
}

std::string why_none(const MeshPlan& plan) {
  if (plan.holds()) return "";
  const PlanStats& st = plan.result.stats;
  if (st.candidates == 0) return "no candidate contact set could be made on this surface";
  if (st.refined == 0) {
    std::string counts;
    for (int r = 1; r < kRejectionCount; ++r)
      if (st.rejected[r] > 0)
        counts += (counts.empty() ? "" : ", ") + std::to_string(st.rejected[r]) + " " +
                  to_string(static_cast<Rejection>(r));
    if (st.infeasible > 0)
      counts += (counts.empty() ? "" : ", ") + std::to_string(st.infeasible) + " infeasible";
    return "every one of the " + std::to_string(st.candidates) + " candidates was rejected (" +
           counts + "); try another hand, more --candidates or other --strategies";
  }
  double least = kNaN;
  for (const PlannedGrasp& g : plan.result.grasps)
    if (g.applied.feasible && !(g.applied.max_normal_force >= least))
      least = g.applied.max_normal_force;
  std::ostringstream os;
  os.precision(3);
  if (std::isfinite(least)) {
    os << "no returned grasp holds: the best needs " << least
       << " N per finger, above the hand's max_finger_force of " << plan.hand.max_finger_force
       << " N; use a stronger hand, more fingers, or a lighter load";
  } else {
    os << "no returned grasp can apply the load inside the friction cones of mu/safety = "
       << plan.settings.sampler.mu / plan.settings.safety_factor << " (" << st.refined
       << " refined); try more --candidates, more fingers, or a lower --safety";
  }
  return os.str();
}

LoadedMesh load_plan_mesh(const PlanRequest& req) {
  const auto t = Clock::now();
  LoadOptions lo;
  lo.scale = req.scale ? *req.scale : units_to_metres(req.units);
  lo.max_triangles = req.max_triangles;
  LoadReport report;
  LoadedMesh loaded;
  loaded.mesh = load_mesh(req.mesh_path, lo, &report);
  for (const std::string& w : report.warnings) loaded.warnings.push_back(req.mesh_path + ": " + w);
  const MeshCheck check = check_and_orient(&loaded.mesh);
  describe_loaded(req, lo, report, loaded.mesh, check, &loaded.info);
  if (const auto w = size_warning(loaded.info)) loaded.warnings.push_back(*w);
  loaded.info.sha256 = sha256_file(req.mesh_path);
  loaded.seconds = seconds_since(t);
  return loaded;
}

MeshPlan plan_mesh(const PlanRequest& req) {
  const auto t_start = Clock::now();
  checked_hand(req);  // a bad hand fails before any heavy work
  const LoadedMesh loaded = load_plan_mesh(req);
  MeshPlan plan = plan_mesh(req, loaded);
  plan.seconds.total = seconds_since(t_start);
  return plan;
}

MeshPlan plan_mesh(const PlanRequest& req, const LoadedMesh& loaded) {
  const auto t_start = Clock::now();
  MeshPlan plan;
  plan.hand = checked_hand(req);
  plan.settings = req.plan;
  plan.mesh = loaded.info;
  plan.warnings = loaded.warnings;
  plan.seconds.load = loaded.seconds;
  mass_properties_of(loaded.mesh, req, &plan);
  plan.load = object_load(req, plan.mesh);

  auto t = Clock::now();
  const SearchTrees trees = build_trees(loaded.mesh, plan.hand);
  plan.seconds.surface = seconds_since(t);

  plan.result = plan_grasps(*trees.surface, *trees.reach, plan.load.wrench,
                            plan.mesh.center_of_mass_O, plan.settings, trees.collision.get());
  plan.seconds.total = loaded.seconds + seconds_since(t_start);
  return plan;
}

}  // namespace grasp
