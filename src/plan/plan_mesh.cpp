#include "grasp/plan/plan_mesh.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include "grasp/io/json_io.hpp"
#include "grasp/surface/surface.hpp"

namespace grasp {
namespace {

using Clock = std::chrono::steady_clock;
using Eigen::Vector3d;
using nlohmann::ordered_json;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

ordered_json matrix_json(const Eigen::Matrix3d& R) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({num_json(R(r, 0)), num_json(R(r, 1)), num_json(R(r, 2))});
  return rows;
}

ordered_json hand_json(const HandModel& h, int fingers) {
  ordered_json j;
  j["name"] = h.name;
  j["fingers"] = fingers;
  j["finger_radius"] = h.finger_radius;
  j["finger_length"] = h.finger_length;
  j["aperture"] = h.aperture;
  j["clearance"] = h.clearance;
  j["palm"] = h.has_palm ? ordered_json{{"radius", h.palm_radius},
                                        {"thickness", h.palm_thickness},
                                        {"offset", h.palm_offset}}
                         : ordered_json(nullptr);
  return j;
}

ordered_json axis_json(const WrenchAxis& a) {
  const char* kind = a.kind == WrenchKind::kScrew        ? "screw"
                     : a.kind == WrenchKind::kPureCouple ? "pure_couple"
                                                         : "zero";
  return {{"kind", kind},
          {"direction", vec_json(a.direction_O)},
          {"point", vec_json(a.p_OA)},
          {"pitch", num_json(a.pitch)}};
}

ordered_json grasp_json(const PlannedGrasp& g, int rank, double mu) {
  ordered_json j;
  j["rank"] = rank;
  j["score"] = g.score;
  j["holds"] = holds(g.terms);
  j["strategy"] = to_string(g.strategy);
  j["heuristic"] = {{"normal_concurrency_deg", num_json(g.terms.normal_concurrency_deg)},
                    {"axis_offset", num_json(g.terms.axis_offset)},
                    {"worst_friction_ratio", num_json(g.terms.worst_friction_ratio)},
                    {"max_finger_force", num_json(g.terms.max_finger_force)},
                    {"grasp_matrix_min_singular_value",
                     num_json(g.terms.grasp_matrix_min_singular_value)}};
  j["centroid"] = vec_json(g.forces.centroid_O);
  j["wrench_axis"] = axis_json(g.forces.axis);
  const Eigen::Quaterniond& q = g.pose.q_OH;
  j["pose"] = {{"position", vec_json(g.pose.p_OH)},
               {"quaternion_xyzw", {num_json(q.x()), num_json(q.y()), num_json(q.z()), num_json(q.w())}},
               {"matrix", matrix_json(g.pose.R_OH)}};
  j["scale"] = num_json(g.forces.scale);
  ordered_json contacts = ordered_json::array();
  for (int i = 0; i < g.n; ++i) {
    const ContactForces& c = g.forces.contacts[i];
    contacts.push_back({{"position", vec_json(g.fingers[i].p_OC)},
                        {"normal", vec_json(g.fingers[i].normal_O)},
                        {"approach", vec_json(g.fingers[i].approach_O)},
                        {"force", vec_json(c.force_O)},
                        {"equilibrating_force", vec_json(c.equilibrating_force_O)},
                        {"interaction_force", vec_json(c.interaction_force_O)},
                        {"tan_phi_predicted", num_json(c.tan_phi_predicted)},
                        {"tan_phi_actual", num_json(c.tan_phi_actual)},
                        {"mu", mu}});
  }
  j["contacts"] = contacts;
  return j;
}

}  // namespace

double units_to_metres(const std::string& units) {
  if (units == "m") return 1.0;
  if (units == "cm") return 0.01;
  if (units == "mm") return 0.001;
  if (units == "in") return 0.0254;
  throw std::invalid_argument("--units: unknown unit '" + units + "'; use m, cm, mm or in");
}

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open to hash");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    EVP_DigestUpdate(ctx, buf, static_cast<size_t>(in.gcount()));
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx, digest, &len);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  char two[3];
  for (unsigned int i = 0; i < len; ++i) {
    std::snprintf(two, sizeof two, "%02x", digest[i]);
    hex += two;
  }
  return hex;
}

ordered_json plan_mesh(const PlanRequest& req, bool* found, std::vector<std::string>* warnings) {
  const auto t_start = Clock::now();
  const int n = req.plan.sampler.fingers;
  if (n < 2 || n > kMaxFingers)
    throw std::invalid_argument("--fingers: must be 2 to 5, got " + std::to_string(n));

  // The hand first: a bad --hand should fail before any heavy work.
  const std::string hand_name = req.hand.empty() ? (n == 2 ? "parallel-jaw" : "three-finger") : req.hand;
  const HandModel hand = load_hand(hand_name);
  if (n < hand.min_fingers || n > hand.max_fingers)
    throw std::invalid_argument("--fingers: hand '" + hand.name + "' takes " +
                                std::to_string(hand.min_fingers) + " to " +
                                std::to_string(hand.max_fingers) + " fingers, got " +
                                std::to_string(n) + "; choose another --hand or --fingers");

  // Load and check the mesh.
  auto t = Clock::now();
  LoadOptions lo;
  lo.scale = req.scale ? *req.scale : units_to_metres(req.units);
  lo.max_triangles = req.max_triangles;
  LoadReport report;
  TriangleMesh mesh = load_mesh(req.mesh_path, lo, &report);
  for (const std::string& w : report.warnings) warnings->push_back(req.mesh_path + ": " + w);
  const MeshCheck check = check_and_orient(&mesh);
  const double t_load = seconds_since(t);

  Vector3d lo_b = Vector3d::Constant(INFINITY), hi_b = Vector3d::Constant(-INFINITY);
  for (const Vector3d& v : mesh.vertices) {
    lo_b = lo_b.cwiseMin(v);
    hi_b = hi_b.cwiseMax(v);
  }
  const bool watertight = check.closed && check.manifold;
  MassProperties mp;
  if (watertight) {
    mp = mass_properties(mesh);
    if (!(mp.volume > 1e-15 * std::pow((hi_b - lo_b).norm(), 3)))
      throw std::invalid_argument(req.mesh_path + ": the mesh encloses zero volume (flat or "
                                  "self-cancelling); give a solid object");
  } else {
    warnings->push_back(req.mesh_path +
                        ": the mesh is not closed (or not manifold); planning it as a surface, "
                        "and its mass properties come from --com and --mass");
    if (!req.com_O && !req.load)
      throw std::invalid_argument(req.mesh_path +
                                  ": open mesh: its centre of mass is unknown; give --com X,Y,Z "
                                  "(and --mass), or a --load");
  }
  const Vector3d com = req.com_O ? *req.com_O : mp.center_of_mass_O;

  // The load the fingers apply: minus the weight through the COM, or --load.
  Wrench load;
  double mass = kNaN;
  if (req.load) {
    load = *req.load;
  } else {
    if (req.mass) mass = *req.mass;
    else if (watertight) mass = req.density * mp.volume;
    else
      throw std::invalid_argument(req.mesh_path + ": open mesh: give --mass (its volume, and so "
                                  "--density, is undefined)");
    load.force_O = -mass * req.gravity_O;
    load.p_OP = com;
    load.couple_O.setZero();
  }

  // The CGAL and FCL trees are independent: build them on two threads, unless
  // the caller asked for one (batch runs one plan per core).
  t = Clock::now();
  std::unique_ptr<Reachability> reach_ptr;
  std::exception_ptr reach_error;
  const bool one_thread = req.plan.threads == 1;
  auto build_reach = [&] {
    try {
      reach_ptr = std::make_unique<Reachability>(mesh, hand, one_thread ? 1 : 0);
    } catch (...) {
      reach_error = std::current_exception();
    }
  };
  std::thread builder;
  if (one_thread) build_reach();
  else builder = std::thread(build_reach);
  std::unique_ptr<Surface> surface_ptr;
  try {
    surface_ptr = std::make_unique<Surface>(mesh);
  } catch (...) {
    if (builder.joinable()) builder.join();
    throw;
  }
  if (builder.joinable()) builder.join();
  if (reach_error) std::rethrow_exception(reach_error);
  const Surface& surface = *surface_ptr;
  const Reachability& reach = *reach_ptr;
  const double t_surface = seconds_since(t);

  PlanOptions options = req.plan;
  const PlanResult plan = plan_grasps(surface, reach, load, com, options);
  *found = !plan.grasps.empty();

  ordered_json out;
  out["mesh"] = {{"file", req.mesh_path},
                 {"sha256", sha256_file(req.mesh_path)},
                 {"format", report.format},
                 {"triangles", mesh.triangles.size()},
                 {"vertices", mesh.vertices.size()},
                 {"units", req.scale ? "scale" : req.units},
                 {"scale", lo.scale},
                 {"bbox", {{"min", vec_json(lo_b)}, {"max", vec_json(hi_b)}}},
                 {"watertight", watertight},
                 {"reoriented", check.reoriented},
                 {"components", check.components},
                 {"volume", watertight ? num_json(mp.volume) : ordered_json(nullptr)},
                 {"center_of_mass", vec_json(com)},
                 {"degenerate_dropped", report.degenerate_dropped}};
  out["load"] = {{"force", vec_json(load.force_O)},
                 {"point", vec_json(load.p_OP)},
                 {"couple", vec_json(load.couple_O)},
                 {"source", req.load ? "file" : "weight"},
                 {"mass", num_json(mass)},
                 {"gravity", req.load ? ordered_json(nullptr) : vec_json(req.gravity_O)}};
  if (req.load) out["load"]["file"] = req.load_source;
  out["hand"] = hand_json(hand, n);
  ordered_json strategies = ordered_json::array();
  for (Strategy s : options.sampler.strategies) strategies.push_back(to_string(s));
  const HeuristicWeights& w = options.weights;
  out["settings"] = {{"seed", options.sampler.seed},
                     {"fingers", n},
                     {"candidates", options.sampler.candidates},
                     {"strategies", strategies},
                     {"mu", options.sampler.mu},
                     {"safety_factor", options.safety_factor},
                     {"top", options.top},
                     {"method", to_string(options.solve.method)},
                     {"interaction", to_string(options.solve.interaction)},
                     {"weights",
                      {{"concurrency", w.concurrency},
                       {"axis", w.axis},
                       {"friction", w.friction},
                       {"force", w.force},
                       {"isotropy", w.isotropy}}}};
  const PlanStats& st = plan.stats;
  ordered_json made;
  for (Strategy s : {Strategy::kRandom, Strategy::kAntipodal, Strategy::kSymmetric})
    made[to_string(s)] = st.sampler.made[static_cast<int>(s)];
  ordered_json rejected;
  for (int r = 1; r < kRejectionCount; ++r)
    rejected[to_string(static_cast<Rejection>(r))] = st.rejected[r];
  rejected["infeasible"] = st.infeasible;
  out["stats"] = {{"candidates", st.candidates},
                  {"made", made},
                  {"sampling_misses",
                   {{"antipodal_outside_cone", st.sampler.antipodal_outside_cone},
                    {"ray_missed", st.sampler.ray_missed},
                    {"slice_missed", st.sampler.slice_missed}}},
                  {"rejected", rejected},
                  {"solved", st.solved},
                  {"holding", st.holding},
                  {"returned", plan.grasps.size()},
                  {"threads", st.threads},
                  {"seconds",
                   {{"load", t_load},
                    {"surface", t_surface},
                    {"sampling", st.seconds_sampling},
                    {"reachability", st.seconds_reachability},
                    {"solve", st.seconds_solve},
                    {"scoring", st.seconds_scoring},
                    {"total", seconds_since(t_start)}}}};
  if (plan.grasps.empty()) {
    out["stats"]["why_none"] =
        st.candidates == 0 ? "no candidate could be made on this surface"
                           : "every candidate was rejected (see stats.rejected)";
  }
  ordered_json grasps = ordered_json::array();
  for (size_t i = 0; i < plan.grasps.size(); ++i) grasps.push_back(grasp_json(plan.grasps[i], static_cast<int>(i) + 1, options.sampler.mu));
  out["grasps"] = grasps;
  return out;
}

}  // namespace grasp
