#include "grasp/io/plan_json.hpp"

#include <nlohmann/json.hpp>

#include "grasp/io/hand_json.hpp"
#include "grasp/io/json_io.hpp"

namespace grasp {
namespace {

using nlohmann::ordered_json;

ordered_json mesh_json(const MeshInfo& m) {
  return {{"file", m.file},
          {"sha256", m.sha256},
          {"format", m.format},
          {"triangles", m.triangles},
          {"vertices", m.vertices},
          {"units", m.units},
          {"scale", m.scale},
          {"bbox", {{"min", vec_json(m.bbox_min_O)}, {"max", vec_json(m.bbox_max_O)}}},
          {"watertight", m.watertight},
          {"holes_filled", m.holes_filled},
          {"reoriented", m.reoriented},
          {"components", m.components},
          {"volume", num_json(m.volume)},
          {"center_of_mass", vec_json(m.center_of_mass_O)},
          {"degenerate_dropped", m.degenerate_dropped}};
}

ordered_json load_json(const PlanLoad& l) {
  ordered_json j = {{"force", vec_json(l.wrench.force_O)},
                    {"point", vec_json(l.wrench.p_OP)},
                    {"couple", vec_json(l.wrench.couple_O)},
                    {"source", l.from_file ? "file" : "weight"},
                    {"mass", num_json(l.mass)},
                    {"gravity", l.from_file ? ordered_json(nullptr) : vec_json(l.gravity_O)}};
  if (l.from_file) j["file"] = l.file;
  return j;
}

ordered_json settings_json(const PlanOptions& o) {
  ordered_json strategies = ordered_json::array();
  for (Strategy s : o.sampler.strategies) strategies.push_back(to_string(s));
  const HeuristicWeights& w = o.weights;
  return {{"seed", o.sampler.seed},
          {"fingers", o.sampler.fingers},
          {"candidates", o.sampler.candidates},
          {"strategies", strategies},
          {"mu", o.sampler.mu},
          {"safety_factor", o.safety_factor},
          {"top", o.top},
          {"method", to_string(o.solve.method)},
          {"interaction", to_string(o.solve.interaction)},
          {"refine", o.refine},
          {"lp_pyramid_sides", o.lp_pyramid_sides},
          {"weights",
           {{"concurrency", w.concurrency},
            {"axis", w.axis},
            {"friction", w.friction},
            {"force", w.force},
            {"isotropy", w.isotropy}}},
          {"rank_weights",
           {{"posture", o.ranking.posture},
            {"epsilon", o.ranking.epsilon},
            {"force", o.ranking.force}}}};
}

ordered_json stats_json(const MeshPlan& plan) {
  const PlanStats& st = plan.result.stats;
  ordered_json made;
  for (Strategy s : {Strategy::kRandom, Strategy::kAntipodal, Strategy::kSymmetric, Strategy::kClosing})
    made[to_string(s)] = st.sampler.made[static_cast<int>(s)];
  ordered_json rejected;
  for (int r = 1; r < kRejectionCount; ++r)
    rejected[to_string(static_cast<Rejection>(r))] = st.rejected[r];
  rejected["infeasible"] = st.infeasible;
  ordered_json j = {{"candidates", st.candidates},
                    {"made", made},
                    {"sampling_misses",
                     {{"antipodal_outside_cone", st.sampler.antipodal_outside_cone},
                      {"ray_missed", st.sampler.ray_missed},
                      {"slice_missed", st.sampler.slice_missed}}},
                    {"rejected", rejected},
                    {"solved", st.solved},
                    {"paper_slip_free", st.paper_slip_free},
                    {"refined", st.refined},
                    {"holding", st.holding},
                    {"returned", plan.result.grasps.size()},
                    {"threads", st.threads},
                    {"seconds",
                     {{"load", plan.seconds.load},
                      {"surface", plan.seconds.surface},
                      {"sampling", st.seconds_sampling},
                      {"reachability", st.seconds_reachability},
                      {"solve", st.seconds_solve},
                      {"scoring", st.seconds_scoring},
                      {"refine", st.seconds_refine},
                      {"total", plan.seconds.total}}}};
  if (!plan.holds()) j["why_none"] = why_none(plan);
  return j;
}

ordered_json contact_json(const PlannedGrasp& g, int i, double mu) {
  const ContactForces& c = g.forces.contacts[i];
  const bool optimal = g.applies_optimal();
  return {{"position", vec_json(g.fingers[i].p_OC)},
          {"normal", vec_json(g.fingers[i].normal_O)},
          {"approach", vec_json(g.fingers[i].approach_O)},
          {"force", vec_json(g.force_to_apply(i))},
          {"normal_force", num_json(optimal ? g.applied.normal_force[i] : c.normal_force_actual)},
          {"torsion", num_json(g.torsion_to_apply(i))},
          {"tan_phi", num_json(optimal ? g.applied.tan_phi[i] : c.tan_phi_actual)},
          {"paper_force", vec_json(c.force_O)},
          {"equilibrating_force", vec_json(c.equilibrating_force_O)},
          {"interaction_force", vec_json(c.interaction_force_O)},
          {"tan_phi_predicted", num_json(c.tan_phi_predicted)},
          {"tan_phi_actual", num_json(c.tan_phi_actual)},
          {"mu", mu}};
}

ordered_json heuristic_json(const PlannedGrasp& g) {
  return {{"posture", g.posture},
          {"normal_concurrency_deg", num_json(g.terms.normal_concurrency_deg)},
          {"axis_offset", num_json(g.terms.axis_offset)},
          {"worst_friction_ratio", num_json(g.terms.worst_friction_ratio)},
          {"max_finger_force", num_json(g.terms.max_finger_force)},
          {"grasp_matrix_min_singular_value", num_json(g.terms.grasp_matrix_min_singular_value)}};
}

ordered_json capacity_json(const GraspAssessment& a, const PlanLoad& load) {
  return {{"load_multiple", num_json(a.capacity)},
          {"mass", load.from_file ? ordered_json(nullptr) : num_json(a.capacity * load.mass)}};
}

// A frame's position, rotation as a quaternion and as a matrix (rows).
ordered_json pose_json(const HandPose& p) {
  const Eigen::Quaterniond& q = p.q_OH;
  return {{"position", vec_json(p.p_OH)},
          {"quaternion_xyzw", {num_json(q.x()), num_json(q.y()), num_json(q.z()), num_json(q.w())}},
          {"matrix", matrix_json(p.R_OH)}};
}

// The same with its 4x4 homogeneous transform X_O? (rows; the last is 0 0 0 1).
ordered_json frame_json(const HandPose& p) {
  ordered_json j = pose_json(p);
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 3; ++r)
    rows.push_back({num_json(p.R_OH(r, 0)), num_json(p.R_OH(r, 1)), num_json(p.R_OH(r, 2)),
                    num_json(p.p_OH(r))});
  rows.push_back({0.0, 0.0, 0.0, 1.0});
  j["transform"] = rows;
  return j;
}

void add_frames_json(const GraspFrames& f, ordered_json* j) {
  (*j)["tcp"] = frame_json(f.tcp);
  (*j)["flange"] = frame_json(f.flange);
  (*j)["approach"] = vec_json(f.approach_O);
  (*j)["pregrasp"] = {{"distance", num_json(f.pregrasp_distance)},
                      {"tcp_position", vec_json(f.pregrasp_tcp_O)},
                      {"flange_position", vec_json(f.pregrasp_flange_O)},
                      {"opening", num_json(f.pregrasp_opening)}};
  (*j)["retreat"] = {{"distance", num_json(f.retreat_distance)},
                     {"direction", vec_json(f.retreat_direction_O)}};
  (*j)["opening"] = num_json(f.opening);
}

// A kinematic grasp: the root link's pose and every moving joint's value.
void add_kinematic_json(const PlannedGrasp& g, const KinematicHand& k, ordered_json* j) {
  const KinematicGrasp& kg = g.kinematic;
  ordered_json palm = frame_json(make_pose(kg.X_OR.translation(), kg.X_OR.linear()));
  palm["link"] = k.links[0].name;
  (*j)["palm"] = palm;
  const Eigen::VectorXd grasp = joint_values(k, kg.q), pregrasp = joint_values(k, kg.q_pregrasp);
  ordered_json names = ordered_json::array(), at = ordered_json::array(),
               pre = ordered_json::array(), effort = ordered_json::array();
  for (size_t i = 0; i < k.joints.size(); ++i) {
    if (k.joints[i].dof < 0) continue;
    names.push_back(k.joints[i].name);
    at.push_back(num_json(grasp[static_cast<int>(i)]));
    pre.push_back(num_json(pregrasp[static_cast<int>(i)]));
    effort.push_back(kg.effort.size() > 0 ? num_json(kg.effort[static_cast<int>(i)]) : ordered_json(nullptr));
  }
  (*j)["joints"] = {{"names", names},
                    {"grasp", at},
                    {"pregrasp", pre},
                    {"effort", effort},
                    {"limiting_joint", kg.limiting_joint >= 0 ? ordered_json(k.joints[kg.limiting_joint].name)
                                                              : ordered_json(nullptr)},
                    {"effort_ratio", num_json(kg.effort_ratio)}};
}

ordered_json grasp_json(const PlannedGrasp& g, int rank, const MeshPlan& plan) {
  const GraspAssessment& a = g.assessment;
  ordered_json j;
  j["rank"] = rank;
  j["score"] = g.score;
  j["holds"] = a.holds;
  j["force_closure"] = a.force_closure;
  j["epsilon"] = a.epsilon;
  j["max_normal_force"] = num_json(a.max_normal_force);
  j["capacity"] = capacity_json(a, plan.load);
  j["forces_from"] = g.applies_optimal() ? "optimal" : "paper";
  j["paper_max_normal_force"] =
      g.forces.feasible ? num_json(g.forces.max_normal_force_actual()) : ordered_json(nullptr);
  j["suboptimality"] = num_json(g.suboptimality);
  j["strategy"] = to_string(g.strategy);
  j["heuristic"] = heuristic_json(g);
  j["centroid"] = vec_json(g.forces.centroid_O);
  j["wrench_axis"] = wrench_axis_json(g.forces.axis);
  j["pose"] = pose_json(g.pose);
  add_frames_json(g.frames, &j);
  j["scale"] = num_json(g.forces.scale);
  ordered_json contacts = ordered_json::array();
  const KinematicHand* k = plan.hand.kinematic.get();
  for (int i = 0; i < g.n; ++i) {
    ordered_json c = contact_json(g, i, plan.settings.sampler.mu);
    if (k != nullptr && g.kinematic.valid) {
      const KinematicFinger& f = k->fingers[g.kinematic.finger[i]];
      c["finger"] = f.name;
      c["link"] = k->links[f.tip_link].name;
      c["force_limit"] = num_json(g.kinematic.force_limit[i]);
    }
    contacts.push_back(c);
  }
  j["contacts"] = contacts;
  if (k != nullptr && g.kinematic.valid) add_kinematic_json(g, *k, &j);
  return j;
}

}  // namespace

ordered_json plan_settings_json(const PlanOptions& options) { return settings_json(options); }

ordered_json plan_json(const MeshPlan& plan) {
  ordered_json out;
  out["mesh"] = mesh_json(plan.mesh);
  out["load"] = load_json(plan.load);
  out["hand"] = hand_json(plan.hand, plan.settings.sampler.fingers);
  out["settings"] = settings_json(plan.settings);
  out["stats"] = stats_json(plan);
  ordered_json grasps = ordered_json::array();
  const auto& gs = plan.result.grasps;
  for (size_t i = 0; i < gs.size(); ++i)
    grasps.push_back(grasp_json(gs[i], static_cast<int>(i) + 1, plan));
  out["grasps"] = grasps;
  return out;
}

}  // namespace grasp
