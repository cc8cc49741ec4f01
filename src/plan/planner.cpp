#include "grasp/plan/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <Eigen/Dense>

#include "grasp/common/frames.hpp"
#include "grasp/common/geometry.hpp"
#include "grasp/common/parallel.hpp"
#include "grasp/common/timing.hpp"
#include "plan/kinematic_reach.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

// One candidate's evaluation, written by exactly one worker.
struct Evaluation {
  Rejection rejection{Rejection::kNone};
  bool solved{false};     ///< the paper's solver found a distribution
  bool refinable{false};  ///< the refinement may find one (solved, or soft fingers)
  PlannedGrasp grasp;
  double t_reach{0}, t_solve{0}, t_score{0}, t_refine{0};
};

}  // namespace

HandPose make_pose(const Vector3d& p_O, const Eigen::Matrix3d& R_O) {
  HandPose pose;
  pose.p_OH = p_O;
  pose.R_OH = R_O;
  pose.q_OH = Eigen::Quaterniond(R_O).normalized();
  if (pose.q_OH.w() < 0) pose.q_OH.coeffs() *= -1.0;
  return pose;
}

void add_pregrasp_and_retreat(double pregrasp_distance, double retreat_distance, const Wrench& load,
                              GraspFrames* frames) {
  GraspFrames& f = *frames;
  f.pregrasp_distance = pregrasp_distance;
  f.pregrasp_tcp_O = f.tcp.p_OH - pregrasp_distance * f.approach_O;
  f.pregrasp_flange_O = f.flange.p_OH - pregrasp_distance * f.approach_O;
  f.retreat_distance = retreat_distance;
  const double force = load.force_O.norm();
  f.retreat_direction_O = force > 0.0 ? Vector3d(load.force_O / force) : Vector3d(-f.approach_O);
}

HandPose hand_pose(const FingerPlacement* fingers, int n, const Vector3d& p_Ocom,
                   const Wrench& load) {
  Vector3d O = Vector3d::Zero();
  for (int i = 0; i < n; ++i) O += fingers[i].p_OC / n;
  // Which way is "away from the object": from the COM to the centroid, or else
  // along the load force (against gravity for a held object), or else +z.
  Vector3d away = O - p_Ocom;
  double scale = 0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, (fingers[i].p_OC - O).norm());
  if (away.norm() < 1e-6 * scale) away = load.force_O;
  if (away.norm() == 0.0) away = Vector3d::UnitZ();
  away.normalize();
  Vector3d x, y, z;
  if (n == 2) {
    y = (fingers[1].p_OC - fingers[0].p_OC).normalized();
    z = away - away.dot(y) * y;
    if (z.norm() < 1e-9) z = frame_with_z(y).col(0);
    z.normalize();
    x = y.cross(z);
  } else {
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; ++i) C += (fingers[i].p_OC - O) * (fingers[i].p_OC - O).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
    z = eig.eigenvectors().col(0);  // smallest spread: the plane normal
    if (z.dot(away) < 0) z = -z;
    x = fingers[0].p_OC - O;
    x = (x - x.dot(z) * z).normalized();
    y = z.cross(x);
  }
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return make_pose(O, R);
}

GraspFrames grasp_frames(const HandPose& pose, const FingerPlacement* fingers, int n,
                         const HandModel& hand, const Wrench& load) {
  GraspFrames f;
  const Eigen::Matrix3d& R = pose.R_OH;
  Eigen::Matrix3d R_OT;
  R_OT.col(0) = -R.col(0);
  R_OT.col(1) = R.col(1);
  R_OT.col(2) = -R.col(2);  // a half turn about y_H: z_T points into the object
  f.approach_O = R_OT.col(2);
  f.tcp = make_pose(pose.p_OH, R_OT);
  f.flange = make_pose(pose.p_OH - hand.tcp_to_flange * f.approach_O, R_OT);
  add_pregrasp_and_retreat(hand.pregrasp_distance, hand.retreat_distance, load, &f);
  if (n == 2) {
    f.opening = (fingers[1].p_OC - fingers[0].p_OC).norm();
    f.pregrasp_opening = std::min(hand.aperture, f.opening + 2.0 * hand.pregrasp_opening_margin);
  }
  return f;
}

namespace {

// What every candidate's evaluation reads.
struct EvaluationContext {
  const Surface& surface;
  const Reachability& reach;
  const Wrench& load;
  const Vector3d& p_Ocom;
  const PlanOptions& options;
  SolveOptions solve;     ///< options.solve without the residual (never reported)
  double load_magnitude;  ///< [N], see plan_grasps
  double torque_length;   ///< [m], half the bounding-box diagonal
  const KinematicHand* kinematic;  ///< the hand's kinematics, or null for the capsule model
  const HandCollision* collision;  ///< its links against the object (kinematic hands)
  /// The closing candidates' own postures, by candidate index (the others: none).
  const std::vector<std::optional<ClosingCandidate>>* closing;
};

// The heuristic's geometric terms when the paper's solver found nothing (a soft
// pinch with a moment about its line): the axis of the load itself, no forces.
HeuristicTerms geometric_terms(const Contact* contacts, int n, const Wrench& load) {
  ForceDistribution geo;
  geo.n = n;
  geo.centroid_O.setZero();
  for (int i = 0; i < n; ++i) geo.centroid_O += contacts[i].p_OC / n;
  geo.axis = wrench_axis(load);
  if (geo.axis.kind == WrenchKind::kPureCouple) geo.axis.p_OA = geo.centroid_O;
  return heuristic_terms(contacts, n, geo);
}

// Reachability, the force solve and the score of one candidate set.
Evaluation evaluate(const CandidateSet& set, int index, const EvaluationContext& ctx) {
  const PlanOptions& options = ctx.options;
  const int n = options.sampler.fingers;
  Evaluation ev;
  PlannedGrasp& g = ev.grasp;
  g.candidate = index;
  g.strategy = set.strategy;
  g.n = n;
  auto t = Clock::now();
  for (int i = 0; i < n; ++i) {
    g.fingers[i].p_OC = set.points[i].p_OS;
    g.fingers[i].normal_O = set.points[i].normal_O;
    g.fingers[i].approach_O = set.points[i].normal_O;
  }
  if (ctx.kinematic != nullptr && n == 2 && !snap_jaw_contacts(*ctx.kinematic, ctx.surface, &g)) {
    ev.rejection = Rejection::kUnreachable;
    ev.t_reach = seconds_since(t);
    return ev;
  }
  g.pose = hand_pose(g.fingers.data(), n, ctx.p_Ocom, ctx.load);
  if (ctx.kinematic != nullptr && (*ctx.closing)[index]) {
    ev.rejection = reach_from(*ctx.kinematic, *(*ctx.closing)[index], &g);
  } else if (ctx.kinematic != nullptr) {
    const GraspFrames guess = grasp_frames(g.pose, g.fingers.data(), n, ctx.reach.hand(), ctx.load);
    ev.rejection = reach_contacts(*ctx.kinematic, guess.tcp, &g);
  } else {
    ev.rejection = ctx.reach.check(g.fingers.data(), n, g.pose.R_OH.col(2));
  }
  ev.t_reach = seconds_since(t);
  if (ev.rejection != Rejection::kNone) return ev;
  t = Clock::now();
  std::array<Contact, kMaxFingers> contacts;
  bool distinct = true;
  for (int i = 0; i < n; ++i) {
    contacts[i].p_OC = g.fingers[i].p_OC;
    contacts[i].normal_O = g.fingers[i].normal_O;
    contacts[i].mu = options.sampler.mu / options.safety_factor;
    for (int j = 0; j < i; ++j) distinct = distinct && contacts[i].p_OC != contacts[j].p_OC;
  }
  if (distinct) solve_force_distribution(contacts.data(), n, ctx.load, ctx.solve, &g.forces);
  ev.t_solve = seconds_since(t);
  ev.solved = distinct && g.forces.feasible;
  ev.refinable = ev.solved || (distinct && ctx.reach.hand().contact_radius > 0.0);
  if (!ev.refinable) return ev;
  t = Clock::now();
  for (int i = 0; i < n; ++i) contacts[i].mu = options.sampler.mu;  // judged by the true mu
  g.terms = ev.solved ? heuristic_terms(contacts.data(), n, g.forces)
                      : geometric_terms(contacts.data(), n, ctx.load);
  g.posture = posture_score(g.terms, options.weights, ctx.load_magnitude);
  ev.t_score = seconds_since(t);
  return ev;
}

// The grasp's contacts with friction coefficient mu.
std::array<Contact, kMaxFingers> contacts_of(const PlannedGrasp& g, double mu) {
  std::array<Contact, kMaxFingers> contacts;
  for (int i = 0; i < g.n; ++i) {
    contacts[i].p_OC = g.fingers[i].p_OC;
    contacts[i].normal_O = g.fingers[i].normal_O;
    contacts[i].mu = mu;
  }
  return contacts;
}

// The refinement of one shortlisted grasp: forces inside the true cones, the
// assessment and the final score.
void refine(const EvaluationContext& ctx, Evaluation* ev) {
  const auto t = Clock::now();
  PlannedGrasp& g = ev->grasp;
  const PlanOptions& options = ctx.options;
  const HandModel& hand = ctx.reach.hand();
  const std::array<Contact, kMaxFingers> contacts = contacts_of(g, options.sampler.mu);
  AssessOptions a;
  a.mu = options.sampler.mu;
  a.safety_factor = options.safety_factor;
  a.max_finger_force = hand.max_finger_force;
  if (ctx.kinematic != nullptr) {
    add_force_limits(*ctx.kinematic, &g);
    a.max_finger_force = *std::min_element(g.kinematic.force_limit.begin(),
                                           g.kinematic.force_limit.begin() + g.n);
  }
  a.contact_radius = hand.contact_radius;
  a.lp_pyramid_sides = options.lp_pyramid_sides;
  a.quality_pyramid_sides = options.quality_pyramid_sides;
  a.torque_length = ctx.torque_length;
  a.with_epsilon = false;  // for the returned grasps only: add_epsilon
  Refinement r = assess_grasp(contacts.data(), g.n, ctx.load, ctx.p_Ocom, a);
  g.assessment = r.assessment;
  g.applied = std::move(r.applied);
  if (ctx.kinematic != nullptr) {
    // The joints must carry the whole force, tangential part included.
    add_efforts(*ctx.kinematic, &g);
    g.assessment.holds = g.assessment.holds && g.kinematic.effort_ratio <= 1.0 + 1e-9;
  }
  if (ev->solved && g.applied.feasible && g.applied.max_normal_force > 0.0)
    g.suboptimality = g.forces.max_normal_force_actual() / g.applied.max_normal_force;
  ev->t_refine = seconds_since(t);
}

// The paper's solve of a returned grasp again, with the diagnostics the candidates
// went without (ctx.solve): the same forces, bit for bit, plus the residual and the
// per-contact interaction magnitudes for callers of the struct API.
void add_diagnostics(const EvaluationContext& ctx, PlannedGrasp* g) {
  if (!g->forces.feasible) return;  // the general path has them already
  const std::array<Contact, kMaxFingers> contacts =
      contacts_of(*g, ctx.options.sampler.mu / ctx.options.safety_factor);
  solve_force_distribution(contacts.data(), g->n, ctx.load, ctx.options.solve, &g->forces);
}

// Epsilon of a returned grasp (force closure is already known), and its score.
void add_epsilon(const EvaluationContext& ctx, double force_reference, PlannedGrasp* g) {
  if (!g->assessment.force_closure) return;
  const PlanOptions& options = ctx.options;
  const std::array<Contact, kMaxFingers> contacts = contacts_of(*g, options.sampler.mu);
  QualityOptions q;
  q.pyramid_sides = options.quality_pyramid_sides;
  q.torque_length = ctx.torque_length;
  q.torsion = soft_contact_torsion(options.sampler.mu, ctx.reach.hand().contact_radius);
  g->assessment.epsilon = grasp_quality(contacts.data(), g->n, ctx.p_Ocom, q).epsilon;
  g->score = ranking_score(g->assessment, g->posture, options.ranking, force_reference);
}

// The first `size` refinable candidates, best posture first (ties: candidate
// order), whose fingertips fit (check_tips, run in parallel batches down that
// order; a misfit counts as that rejection). The tip check runs on these only:
// over every candidate it would add about a tenth to the plan time.
std::vector<size_t> shortlist(const EvaluationContext& ctx, std::vector<Evaluation>* evals,
                              int size, PlanStats* stats) {
  std::vector<Evaluation>& ev = *evals;
  std::vector<size_t> order;
  for (size_t c = 0; c < ev.size(); ++c)
    if (ev[c].rejection == Rejection::kNone && ev[c].refinable) order.push_back(c);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return ev[a].grasp.posture > ev[b].grasp.posture; });
  std::vector<size_t> kept;
  const auto t = Clock::now();
  for (size_t begin = 0; begin < order.size() && kept.size() < static_cast<size_t>(size);) {
    const size_t end = std::min(order.size(), begin + (size - kept.size()) + 16);
    parallel_for(end - begin, ctx.options.threads, [&](size_t k) {
      PlannedGrasp& g = ev[order[begin + k]].grasp;
      ev[order[begin + k]].rejection =
          ctx.kinematic != nullptr ? check_links(*ctx.kinematic, *ctx.collision, &g)
                                   : check_tips(ctx.surface, ctx.reach.hand(), g.fingers.data(), g.n);
    });
    for (size_t k = begin; k < end && kept.size() < static_cast<size_t>(size); ++k) {
      if (ev[order[k]].rejection == Rejection::kNone)
        kept.push_back(order[k]);
      else
        ++stats->rejected[static_cast<int>(ev[order[k]].rejection)];
    }
    begin = end;
  }
  stats->seconds_reachability += seconds_since(t);
  std::sort(kept.begin(), kept.end());  // candidate order, for the ranking's ties
  return kept;
}

// Counts the outcomes of every candidate.
void count(const std::vector<Evaluation>& evals, PlanStats* stats) {
  for (const Evaluation& ev : evals) {
    stats->seconds_reachability += ev.t_reach;
    stats->seconds_solve += ev.t_solve;
    stats->seconds_scoring += ev.t_score;
    if (ev.rejection != Rejection::kNone) {
      ++stats->rejected[static_cast<int>(ev.rejection)];
    } else if (!ev.solved) {
      ++stats->infeasible;
    } else {
      ++stats->solved;
      stats->paper_slip_free += holds(ev.grasp.terms);
    }
  }
}

// Keeps the best `top` refined grasps that some solver could load, gathering in
// candidate order so that the result does not depend on the schedule.
void rank(const EvaluationContext& ctx, std::vector<Evaluation>& evals,
          const std::vector<size_t>& refined, int top, PlanResult* result) {
  PlanStats& stats = result->stats;
  std::vector<PlannedGrasp*> ranked;
  for (const size_t c : refined) {
    Evaluation& ev = evals[c];
    ++stats.refined;
    stats.seconds_refine += ev.t_refine;
    stats.holding += ev.grasp.assessment.holds;
    if (ev.solved || ev.grasp.applied.feasible) ranked.push_back(&ev.grasp);
  }
  // The least squeeze any refined grasp needs: the force term's reference.
  double force_reference = std::numeric_limits<double>::infinity();
  for (const size_t c : refined)
    if (evals[c].grasp.applied.feasible)
      force_reference = std::min(force_reference, evals[c].grasp.applied.max_normal_force);
  for (PlannedGrasp* g : ranked)
    g->score = ranking_score(g->assessment, g->posture, ctx.options.ranking, force_reference);
  const auto better = [](const PlannedGrasp& a, const PlannedGrasp& b) {
    return a.score > b.score;
  };
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](const PlannedGrasp* a, const PlannedGrasp* b) { return better(*a, *b); });
  const size_t keep = std::min(ranked.size(), static_cast<size_t>(std::max(0, top)));
  for (size_t i = 0; i < keep; ++i) result->grasps.push_back(*ranked[i]);
  // Epsilon for the returned grasps, which may reorder them within their tiers
  // (ties keep the order above, which breaks ties by candidate index).
  std::vector<PlannedGrasp>& grasps = result->grasps;
  const auto t = Clock::now();
  parallel_for(grasps.size(), ctx.options.threads, [&](size_t k) {
    add_diagnostics(ctx, &grasps[k]);
    grasps[k].frames = ctx.kinematic != nullptr
                           ? kinematic_frames(*ctx.kinematic, grasps[k], ctx.load)
                           : grasp_frames(grasps[k].pose, grasps[k].fingers.data(), grasps[k].n,
                                          ctx.reach.hand(), ctx.load);
    add_epsilon(ctx, force_reference, &grasps[k]);
  });
  stats.seconds_refine += seconds_since(t);
  std::stable_sort(grasps.begin(), grasps.end(), better);
}

}  // namespace

namespace {

// The sampler's candidates, then (for a URDF hand that can close) the closing ones,
// their share of --candidates the same as each other strategy's that applies.
std::vector<CandidateSet> sample_candidates(const Surface& surface, const Wrench& load,
                                            const Vector3d& p_Ocom, const PlanOptions& options,
                                            const KinematicHand* hand,
                                            std::vector<std::optional<ClosingCandidate>>* closing,
                                            SamplerStats* stats) {
  SamplerOptions sampler = options.sampler;
  const auto& s = sampler.strategies;
  const bool closes = hand != nullptr && sampler.fingers == static_cast<int>(hand->fingers.size()) &&
                      can_close(*hand) && std::find(s.begin(), s.end(), Strategy::kClosing) != s.end();
  int closing_quota = 0;
  if (closes) {
    const int others = static_cast<int>(std::count_if(s.begin(), s.end(), [&](Strategy x) {
      return x != Strategy::kClosing && (x != Strategy::kAntipodal || sampler.fingers == 2);
    }));
    closing_quota = sampler.candidates / (others + 1);
    sampler.candidates -= closing_quota;
  }
  std::vector<CandidateSet> out = make_candidates(surface, load, p_Ocom, sampler, stats);
  closing->assign(out.size(), std::nullopt);
  if (!closes) return out;
  const int k = static_cast<int>(Strategy::kClosing);
  for (ClosingCandidate& c : closing_candidates(*hand, surface, closing_quota, options.sampler.seed,
                                                options.threads, &stats->attempts[k])) {
    out.push_back(c.set);
    closing->push_back(std::move(c));
    ++stats->made[k];
  }
  return out;
}

}  // namespace

PlanResult plan_grasps(const Surface& surface, const Reachability& reach, const Wrench& load,
                       const Vector3d& p_Ocom, const PlanOptions& options,
                       const HandCollision* collision) {
  const KinematicHand* kinematic = reach.hand().kinematic.get();
  if (kinematic != nullptr && collision == nullptr)
    throw std::invalid_argument("plan_grasps: a kinematic hand needs its HandCollision");
  PlanResult result;
  PlanStats& stats = result.stats;
  const auto t0 = Clock::now();
  std::vector<std::optional<ClosingCandidate>> closing;
  const std::vector<CandidateSet> candidates =
      sample_candidates(surface, load, p_Ocom, options, kinematic, &closing, &stats.sampler);
  stats.seconds_sampling = seconds_since(t0);
  stats.candidates = static_cast<int>(candidates.size());

  // The load's size in newtons: |F| plus its moment about the COM over the
  // object's half-diagonal, so a pure couple has a size too.
  double half_diagonal = 0.0;
  for (const Vector3d& v : surface.mesh().vertices)
    half_diagonal = std::max(half_diagonal, (v - p_Ocom).norm());
  const Eigen::AlignedBox3d box = bounding_box(surface.mesh().vertices);
  SolveOptions solve = options.solve;
  solve.diagnostics = false;
  const EvaluationContext ctx{
      surface,
      reach,
      load,
      p_Ocom,
      options,
      solve,
      load.force_O.norm() + load.moment_about(p_Ocom).norm() / std::max(half_diagonal, 1e-12),
      std::max(0.5 * box.diagonal().norm(), 1e-12),
      kinematic,
      collision,
      &closing};

  std::vector<Evaluation> evals(candidates.size());
  stats.threads = std::max(1, parallel_for(candidates.size(), options.threads, [&](size_t c) {
                             evals[c] = evaluate(candidates[c], static_cast<int>(c), ctx);
                           }));
  count(evals, &stats);
  const std::vector<size_t> refined =
      shortlist(ctx, &evals, std::max(options.refine, options.top), &stats);
  parallel_for(refined.size(), options.threads, [&](size_t k) { refine(ctx, &evals[refined[k]]); });
  rank(ctx, evals, refined, options.top, &result);
  return result;
}

}  // namespace grasp
