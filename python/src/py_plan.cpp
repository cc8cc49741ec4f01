// grasp.load_mesh, grasp.plan and the objects they return: the struct API of
// grasp/plan/plan_mesh.hpp, with the CLI's options and defaults as keywords.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"
#include "grasp/io/hand_json.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/io/plan_json.hpp"
#include "grasp/plan/options.hpp"
#include "grasp/plan/plan_mesh.hpp"
#include "py_common.hpp"

namespace grasp::python {
namespace {

// ---- meshes ------------------------------------------------------------------

struct Mesh {
  std::shared_ptr<const LoadedMesh> loaded;
  const MeshInfo& info() const { return loaded->info; }
};

// A str or os.PathLike as a path.
std::string path_arg(py::handle path, const char* field) {
  if (py::isinstance<py::str>(path) || py::hasattr(path, "__fspath__"))
    return py::str(py::module_::import("os").attr("fspath")(path));
  throw InputError(std::string(field) + ": must be a path (str or os.PathLike), got " +
                   py::repr(path).cast<std::string>());
}

Mesh load(py::handle path, const std::optional<std::string>& units, std::optional<double> scale,
          std::optional<std::size_t> max_triangles) {
  PlanRequest req;
  req.mesh_path = path_arg(path, "path");
  if (units) req.units = *units;
  req.scale = scale;
  if (max_triangles) req.max_triangles = *max_triangles;
  check_request(req, Spelling::kPython);
  units_to_metres(req.units);  // an unknown unit fails before the file is read
  py::gil_scoped_release release;
  return Mesh{std::make_shared<const LoadedMesh>(load_plan_mesh(req))};
}

// A read-only (rows, 3) view of `data`, kept alive by `owner`.
template <typename T>
py::array view3(const T* data, std::size_t rows, py::handle owner) {
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(rows), py::ssize_t{3}},
              {static_cast<py::ssize_t>(3 * sizeof(T)), static_cast<py::ssize_t>(sizeof(T))}, data,
              owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

void bind_mesh(py::module_& m) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "packed vertices");
  static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(int), "packed triangles");
  py::class_<Mesh>(m, "Mesh", "A mesh file read and checked by grasp.load_mesh (metres, frame O).")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const Mesh& mesh = self.cast<const Mesh&>();
            return view3(mesh.loaded->mesh.vertices.data()->data(),
                         mesh.loaded->mesh.vertices.size(), self);
          },
          "(V, 3) float64 vertex positions [m], read-only, after welding.")
      .def_property_readonly(
          "triangles",
          [](py::object self) {
            const Mesh& mesh = self.cast<const Mesh&>();
            return view3(mesh.loaded->mesh.triangles.data()->data(),
                         mesh.loaded->mesh.triangles.size(), self);
          },
          "(T, 3) int32 vertex indices, read-only, counter-clockwise from outside when closed.")
      .def_property_readonly("file", [](const Mesh& s) { return s.info().file; })
      .def_property_readonly("sha256", [](const Mesh& s) { return s.info().sha256; })
      .def_property_readonly(
          "format", [](const Mesh& s) { return s.info().format; },
          "assimp's format id, e.g. 'obj'.")
      .def_property_readonly("units", [](const Mesh& s) { return s.info().units; })
      .def_property_readonly(
          "scale", [](const Mesh& s) { return s.info().scale; }, "Metres per file unit.")
      .def_property_readonly("bbox_min", [](const Mesh& s) { return vec3(s.info().bbox_min_O); })
      .def_property_readonly("bbox_max", [](const Mesh& s) { return vec3(s.info().bbox_max_O); })
      .def_property_readonly(
          "closed", [](const Mesh& s) { return s.info().closed; },
          "Bounds a solid: every edge has two triangles, oriented outward.")
      .def_property_readonly(
          "watertight", [](const Mesh& s) { return s.info().watertight; }, "Closed and manifold.")
      .def_property_readonly("reoriented", [](const Mesh& s) { return s.info().reoriented; })
      .def_property_readonly("components", [](const Mesh& s) { return s.info().components; })
      .def_property_readonly("degenerate_dropped",
                             [](const Mesh& s) { return s.info().degenerate_dropped; })
      .def_property_readonly("warnings", [](const Mesh& s) { return s.loaded->warnings; })
      .def("__repr__", [](const Mesh& s) {
        return "<grasp.Mesh '" + s.info().file + "': " + std::to_string(s.info().triangles) +
               " triangles, " + (s.info().closed ? "closed" : "open") + ">";
      });

  m.def("load_mesh", &load, py::arg("path"), py::kw_only(), py::arg("units") = py::none(),
        py::arg("scale") = py::none(), py::arg("max_triangles") = py::none(),
        R"(Reads a mesh file (STL, OBJ, PLY, OFF, glTF/GLB, COLLADA, 3MF...) as grasp plan does.

units: "m" (default), "cm", "mm" or "in": the unit of the file's numbers.
scale: metres per file unit (overrides units).
max_triangles: refuse larger meshes (default 5,000,000).
Raises OSError for a missing or unreadable file, ValueError for bad content.)");
}

// ---- plans -------------------------------------------------------------------

double number_arg(py::handle v, const char* field);

// A plan and its JSON document, shared by the Plan and its Grasp objects.
struct PlanData {
  MeshPlan plan;
  std::string json;  // what `grasp plan` prints
};

struct Plan {
  std::shared_ptr<const PlanData> data;
};

struct Grasp {
  std::shared_ptr<const PlanData> data;
  std::size_t index{0};
  const PlannedGrasp& g() const { return data->plan.result.grasps[index]; }
};

struct Contacts {
  Grasp grasp;
};

// A URDF hand's moving joints (mimic ones too) with their values at q, as the
// plan's JSON lists them; empty for the fingertip model.
std::vector<std::string> joint_names(const Grasp& g) {
  std::vector<std::string> names;
  if (const KinematicHand* k = g.data->plan.hand.kinematic.get())
    for (const HandJoint& j : k->joints)
      if (j.dof >= 0) names.push_back(j.name);
  return names;
}
py::array_t<double> joint_array(const Grasp& g, const Eigen::VectorXd& q, bool efforts) {
  std::vector<double> out;
  const KinematicHand* k = g.data->plan.hand.kinematic.get();
  if (k != nullptr && g.g().kinematic.valid) {
    const Eigen::VectorXd v = efforts ? g.g().kinematic.effort : joint_values(*k, q);
    for (size_t i = 0; i < k->joints.size(); ++i)
      if (k->joints[i].dof >= 0) out.push_back(i < static_cast<size_t>(v.size()) ? v[static_cast<int>(i)] : kNaN);
  }
  py::array_t<double> a(static_cast<py::ssize_t>(out.size()));
  std::copy(out.begin(), out.end(), a.mutable_data());
  return a;
}

// Per-contact values as the JSON writes them: the applied (refined) forces' when
// the refinement found them, else the paper's.
double normal_force(const PlannedGrasp& g, int i) {
  return g.applies_optimal() ? g.applied.normal_force[i] : g.forces.contacts[i].normal_force_actual;
}
double tan_phi(const PlannedGrasp& g, int i) {
  return g.applies_optimal() ? g.applied.tan_phi[i] : g.forces.contacts[i].tan_phi_actual;
}

HandModel hand_arg(py::handle hand) {
  if (py::isinstance<py::str>(hand)) return load_hand(hand.cast<std::string>());
  if (py::isinstance<py::dict>(hand)) return parse_hand_json(json_dumps(hand), "hand");
  throw InputError(
      "hand: must be a preset name ('parallel-jaw', 'three-finger', 'four-finger', "
      "'fingertips'), a hand file's path, or a dict of fingertip-model fields");
}

Eigen::Vector3d vec3_arg(py::handle v, const std::string& field) {
  const DoubleArray a = array_arg(v, 1, 3, field, "(3,)");
  return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
}

template <typename Weights>
Weights weights_arg(py::handle arg, const char* field) {
  Weights w;
  if (arg.is_none()) return w;
  if (!py::isinstance<py::dict>(arg))
    throw InputError(std::string(field) + ": must be a dict of term: weight");
  for (const auto& item : py::reinterpret_borrow<py::dict>(arg)) {
    const std::string term = py::str(item.first);
    set_weight(&w, term, number_arg(item.second, (std::string(field) + "." + term).c_str()),
               Spelling::kPython);
  }
  return w;
}

std::vector<Strategy> strategies_arg(py::handle arg) {
  std::vector<Strategy> out;
  if (arg.is_none()) return PlanOptions{}.sampler.strategies;
  if (py::isinstance<py::str>(arg))
    throw InputError("strategies: must be a list of names, e.g. ['random', 'symmetric']");
  for (py::handle s : arg) out.push_back(value_named(strategy_names(), py::str(s), "strategies"));
  return out;
}

// The keywords plan() was given, unconverted: each is checked here, by name.
struct PlanKwargs {
  py::object fingers, hand, load, units, scale, mass, com, strategies, weights, rank_weights,
      max_triangles, mu, density, safety, seed, top, candidates, refine, threads, gravity, method,
      interaction;
};

std::string repr_of(py::handle v) { return py::repr(v).cast<std::string>(); }

double number_arg(py::handle v, const char* field) {
  if (!py::isinstance<py::bool_>(v) && !py::isinstance<py::str>(v)) {
    try {
      return v.cast<double>();
    } catch (const py::cast_error&) {
    }
  }
  throw InputError(std::string(field) + ": must be a number, got " + repr_of(v));
}

// An integer in [lo, hi]; a bool, a float or a string is refused.
long long integer_arg(py::handle v, const char* field, long long lo, long long hi) {
  if (!py::isinstance<py::bool_>(v) && py::hasattr(v, "__index__")) {
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    if (i && i >= py::int_(lo) && i <= py::int_(hi)) return i.cast<long long>();
  }
  PyErr_Clear();
  throw InputError(std::string(field) + ": must be an integer in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got " + repr_of(v));
}

std::string text_arg(py::handle v, const char* field) {
  if (!py::isinstance<py::str>(v))
    throw InputError(std::string(field) + ": must be a string, got " + repr_of(v));
  return v.cast<std::string>();
}

std::uint64_t seed_arg(py::handle v) {
  if (!py::isinstance<py::bool_>(v) && py::hasattr(v, "__index__")) {
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    if (i && i >= py::int_(0) && i <= py::int_(std::numeric_limits<std::uint64_t>::max()))
      return i.cast<std::uint64_t>();
  }
  PyErr_Clear();
  throw InputError("seed: must be an integer in [0, 2**64 - 1], got " + repr_of(v));
}

void mesh_kwargs(const PlanKwargs& k, PlanRequest* r) {
  if (!k.units.is_none()) r->units = text_arg(k.units, "units");
  if (!k.scale.is_none()) r->scale = number_arg(k.scale, "scale");
  if (!k.max_triangles.is_none())
    r->max_triangles = static_cast<std::size_t>(
        integer_arg(k.max_triangles, "max_triangles", 1, 1'000'000'000'000));
  if (!k.mass.is_none()) r->mass = number_arg(k.mass, "mass");
  r->density = number_arg(k.density, "density");
  r->gravity_O = vec3_arg(k.gravity, "gravity");
  if (!k.com.is_none()) r->com_O = vec3_arg(k.com, "com");
  if (py::isinstance<py::str>(k.load) || py::hasattr(k.load, "__fspath__")) {
    r->load_source = path_arg(k.load, "load");
    r->load = read_load_file(r->load_source);
  } else if (!k.load.is_none()) {
    r->load = wrench_arg(k.load, "load");
    r->load_source = "<python>";
  }
}

PlanRequest build_request(const PlanKwargs& k) {
  PlanRequest r;
  mesh_kwargs(k, &r);
  PlanOptions& p = r.plan;
  p.sampler.mu = number_arg(k.mu, "mu");
  p.sampler.seed = seed_arg(k.seed);
  p.sampler.candidates = static_cast<int>(integer_arg(k.candidates, "candidates", 1, 10'000'000));
  p.sampler.strategies = strategies_arg(k.strategies);
  p.safety_factor = number_arg(k.safety, "safety");
  p.top = static_cast<int>(integer_arg(k.top, "top", 1, 1'000'000));
  p.refine = static_cast<int>(integer_arg(k.refine, "refine", 1, 1'000'000));
  p.threads = static_cast<int>(integer_arg(k.threads, "threads", 0, 1024));
  p.weights = weights_arg<HeuristicWeights>(k.weights, "weights");
  p.ranking = weights_arg<RankingWeights>(k.rank_weights, "rank_weights");
  p.solve.method = value_named(method_names(), text_arg(k.method, "method"), "method");
  p.solve.interaction =
      value_named(interaction_names(), text_arg(k.interaction, "interaction"), "interaction");
  if (!k.fingers.is_none())
    p.sampler.fingers = static_cast<int>(integer_arg(k.fingers, "fingers", 2, kMaxFingers));
  if (!k.hand.is_none()) {  // as --hand: without fingers, the hand's own count if 3 does not fit
    r.hand = hand_arg(k.hand);
    int& n = p.sampler.fingers;
    if (k.fingers.is_none() && (n < r.hand->min_fingers || n > r.hand->max_fingers))
      n = r.hand->min_fingers;
  } else {
    r.hand = load_hand(default_hand_name(p.sampler.fingers));
  }
  check_request(r, Spelling::kPython);
  return r;
}

Plan run_plan(py::handle mesh, const PlanKwargs& k) {
  PlanRequest req = build_request(k);
  std::shared_ptr<const LoadedMesh> loaded;
  if (py::isinstance<Mesh>(mesh)) {
    if (!k.units.is_none() || !k.scale.is_none() || !k.max_triangles.is_none())
      throw InputError(
          "units, scale, max_triangles: the mesh is already loaded; give them to "
          "grasp.load_mesh");
    loaded = mesh.cast<const Mesh&>().loaded;
  } else if (py::isinstance<py::str>(mesh) || py::hasattr(mesh, "__fspath__")) {
    req.mesh_path = path_arg(mesh, "mesh");
  } else {
    throw InputError("mesh: must be a path or a grasp.Mesh from grasp.load_mesh, got " +
                     py::repr(mesh).cast<std::string>());
  }
  auto data = std::make_shared<PlanData>();
  {
    py::gil_scoped_release release;
    data->plan = loaded ? plan_mesh(req, *loaded) : plan_mesh(req);
    data->json = dump_pretty(plan_json(data->plan));
  }
  return Plan{std::move(data)};
}

py::object section(const Plan& p, const char* key) { return json_loads(p.data->json)[key]; }

void bind_contacts(py::module_& m) {
  auto n = [](const Contacts& c) { return c.grasp.g().n; };
  py::class_<Contacts>(m, "Contacts", "A grasp's fingertip contacts as arrays, frame O.")
      .def("__len__", n)
      .def_property_readonly(
          "position",
          [n](const Contacts& c) {
            return rows3(n(c), [&](int i) { return c.grasp.g().fingers[i].p_OC; });
          },
          "(n, 3) contact points [m].")
      .def_property_readonly(
          "normal",
          [n](const Contacts& c) {
            return rows3(n(c), [&](int i) { return c.grasp.g().fingers[i].normal_O; });
          },
          "(n, 3) outward unit surface normals.")
      .def_property_readonly(
          "approach",
          [n](const Contacts& c) {
            return rows3(n(c), [&](int i) { return c.grasp.g().fingers[i].approach_O; });
          },
          "(n, 3) unit finger axes, away from the object.")
      .def_property_readonly(
          "force",
          [n](const Contacts& c) {
            return rows3(n(c), [&](int i) { return c.grasp.g().force_to_apply(i); });
          },
          "(n, 3) force each finger applies ON the object [N] (the refined optimum when "
          "forces_from is 'optimal').")
      .def_property_readonly(
          "normal_force",
          [n](const Contacts& c) {
            return values(n(c), [&](int i) { return normal_force(c.grasp.g(), i); });
          },
          "(n,) force along each inward normal [N].")
      .def_property_readonly(
          "torsion",
          [n](const Contacts& c) {
            return values(n(c), [&](int i) { return c.grasp.g().torsion_to_apply(i); });
          },
          "(n,) torque about each outward normal [N m] (soft fingers; else 0).")
      .def_property_readonly(
          "tan_phi",
          [n](const Contacts& c) {
            return values(n(c), [&](int i) { return tan_phi(c.grasp.g(), i); });
          },
          "(n,) tangential over normal force.")
      .def_property_readonly(
          "paper_force",
          [n](const Contacts& c) {
            return rows3(n(c), [&](int i) { return c.grasp.g().forces.contacts[i].force_O; });
          },
          "(n, 3) the paper's (Kumar-Waldron) forces [N].");
}

void bind_grasp(py::module_& m) {
  auto pose = [](const HandPose& p) { return transform4(p.R_OH, p.p_OH); };
  py::class_<Grasp>(m, "Grasp", "One planned grasp (an entry of Plan.grasps, best first).")
      .def_property_readonly("rank", [](const Grasp& g) { return g.index + 1; })
      .def_property_readonly("score", [](const Grasp& g) { return g.g().score; })
      .def_property_readonly("holds", [](const Grasp& g) { return g.g().assessment.holds; })
      .def_property_readonly("force_closure",
                             [](const Grasp& g) { return g.g().assessment.force_closure; })
      .def_property_readonly(
          "epsilon", [](const Grasp& g) { return g.g().assessment.epsilon; },
          "Ferrari-Canny L1 epsilon [N/N].")
      .def_property_readonly(
          "max_normal_force", [](const Grasp& g) { return g.g().assessment.max_normal_force; },
          "The least largest normal force that applies the load [N].")
      .def_property_readonly(
          "capacity", [](const Grasp& g) { return g.g().assessment.capacity; },
          "Multiples of the load the grasp carries within max_finger_force.")
      .def_property_readonly(
          "posture", [](const Grasp& g) { return g.g().posture; },
          "The paper's posture heuristic, in [0, 1].")
      .def_property_readonly("suboptimality", [](const Grasp& g) { return g.g().suboptimality; })
      .def_property_readonly("strategy",
                             [](const Grasp& g) { return std::string(to_string(g.g().strategy)); })
      .def_property_readonly(
          "forces_from",
          [](const Grasp& g) { return std::string(g.g().applies_optimal() ? "optimal" : "paper"); })
      .def_property_readonly("n", [](const Grasp& g) { return g.g().n; })
      .def_property_readonly("contacts", [](const Grasp& g) { return Contacts{g}; })
      .def_property_readonly(
          "pose", [pose](const Grasp& g) { return pose(g.g().pose); },
          "4x4 hand frame H in O (origin at the contact centroid).")
      .def_property_readonly(
          "tcp", [pose](const Grasp& g) { return pose(g.g().frames.tcp); },
          "4x4 TCP frame in O: z along the approach, into the object.")
      .def_property_readonly(
          "flange", [pose](const Grasp& g) { return pose(g.g().frames.flange); },
          "4x4 flange frame in O: the TCP moved tcp_to_flange back.")
      .def_property_readonly("approach",
                             [](const Grasp& g) { return vec3(g.g().frames.approach_O); })
      .def_property_readonly("pregrasp_tcp",
                             [](const Grasp& g) { return vec3(g.g().frames.pregrasp_tcp_O); })
      .def_property_readonly("retreat_direction",
                             [](const Grasp& g) { return vec3(g.g().frames.retreat_direction_O); })
      .def_property_readonly(
          "opening", [](const Grasp& g) { return g.g().frames.opening; },
          "Two fingers: the jaw opening at the grasp [m]; else NaN.")
      .def_property_readonly(
          "palm",
          [pose](const Grasp& g) -> py::object {
            const KinematicGrasp& kg = g.g().kinematic;
            if (!kg.valid) return py::none();
            return pose(make_pose(kg.X_OR.translation(), kg.X_OR.linear()));
          },
          "URDF hands: 4x4 pose of the URDF's root link in O; None for the fingertip model.")
      .def_property_readonly("joint_names", &joint_names,
                             "URDF hands: every moving joint (mimic ones too); [] otherwise.")
      .def_property_readonly(
          "joints", [](const Grasp& g) { return joint_array(g, g.g().kinematic.q, false); },
          "URDF hands: joint_names' values at the grasp (radians or metres).")
      .def_property_readonly(
          "pregrasp_joints",
          [](const Grasp& g) { return joint_array(g, g.g().kinematic.q_pregrasp, false); },
          "URDF hands: joint_names' values at the pre-grasp.")
      .def_property_readonly(
          "joint_efforts", [](const Grasp& g) { return joint_array(g, {}, true); },
          "URDF hands: each joint's effort for the forces to apply (tau = J^T f) [N m or N].")
      .def(
          "to_dict",
          [](const Grasp& g) -> py::object {
            const py::object doc = json_loads(g.data->json);
            return doc["grasps"][py::int_(g.index)];
          },
          "This grasp's entry of the plan's JSON.")
      .def("__repr__", [](const Grasp& g) {
        return "<grasp.Grasp rank " + std::to_string(g.index + 1) + ", " + std::to_string(g.g().n) +
               " fingers, score " + std::to_string(g.g().score) +
               (g.g().assessment.holds ? ", holds>" : ", does not hold>");
      });
}

void bind_plan_class(py::module_& m) {
  py::class_<Plan>(m, "Plan", "The result of grasp.plan: ranked grasps and what was planned.")
      .def_property_readonly(
          "grasps",
          [](const Plan& p) {
            py::list out;
            for (std::size_t i = 0; i < p.data->plan.result.grasps.size(); ++i)
              out.append(Grasp{p.data, i});
            return out;
          },
          "The grasps, best first.")
      .def_property_readonly(
          "holds", [](const Plan& p) { return p.data->plan.holds(); },
          "Whether any grasp holds (grasp plan exits 1 when not).")
      .def_property_readonly(
          "why_none",
          [](const Plan& p) -> py::object {
            if (p.data->plan.holds()) return py::none();
            return py::str(why_none(p.data->plan));
          },
          "Why no grasp holds, with what to try; None when one does.")
      .def_property_readonly("warnings", [](const Plan& p) { return p.data->plan.warnings; })
      .def_property_readonly("mesh", [](const Plan& p) { return section(p, "mesh"); })
      .def_property_readonly("load", [](const Plan& p) { return section(p, "load"); })
      .def_property_readonly("hand", [](const Plan& p) { return section(p, "hand"); })
      .def_property_readonly("settings", [](const Plan& p) { return section(p, "settings"); })
      .def_property_readonly("stats", [](const Plan& p) { return section(p, "stats"); })
      .def(
          "to_json", [](const Plan& p) { return p.data->json; },
          "The JSON document `grasp plan` prints (schema/plan.schema.json).")
      .def(
          "to_dict", [](const Plan& p) { return json_loads(p.data->json); }, "to_json() parsed.")
      .def("__len__", [](const Plan& p) { return p.data->plan.result.grasps.size(); })
      .def("__repr__", [](const Plan& p) {
        return "<grasp.Plan '" + p.data->plan.mesh.file +
               "': " + std::to_string(p.data->plan.result.grasps.size()) + " grasps" +
               (p.data->plan.holds() ? "" : ", none holds") + ">";
      });
}

}  // namespace

void bind_plan(py::module_& m) {
  bind_mesh(m);
  bind_contacts(m);
  bind_grasp(m);
  bind_plan_class(m);
  m.def(
      "plan",
      [](py::handle mesh, py::object fingers, py::object mu, py::object seed, py::object top,
         py::object hand, py::object load, py::object units, py::object scale, py::object mass,
         py::object density, py::object gravity, py::object com, py::object candidates,
         py::object safety, py::object strategies, py::object weights, py::object rank_weights,
         py::object refine, py::object threads, py::object method, py::object interaction,
         py::object max_triangles) {
        const PlanKwargs k{fingers, hand,       load,    units,        scale,         mass,
                           com,     strategies, weights, rank_weights, max_triangles, mu,
                           density, safety,     seed,    top,          candidates,    refine,
                           threads, gravity,    method,  interaction};
        return run_plan(mesh, k);
      },
      py::arg("mesh"), py::kw_only(), py::arg("fingers") = py::none(), py::arg("mu") = 0.5,
      py::arg("seed") = 0, py::arg("top") = 10, py::arg("hand") = py::none(),
      py::arg("load") = py::none(), py::arg("units") = py::none(), py::arg("scale") = py::none(),
      py::arg("mass") = py::none(), py::arg("density") = 1000.0,
      py::arg("gravity") = std::vector<double>{0.0, 0.0, -9.81}, py::arg("com") = py::none(),
      py::arg("candidates") = 1000, py::arg("safety") = 1.25, py::arg("strategies") = py::none(),
      py::arg("weights") = py::none(), py::arg("rank_weights") = py::none(),
      py::arg("refine") = 100, py::arg("threads") = 0, py::arg("method") = "I",
      py::arg("interaction") = "paper", py::arg("max_triangles") = py::none(),
      R"(Plans ranked fingertip grasps on a mesh, as `grasp plan` does (same options, same
defaults, same grasps for the same seed at any thread count).

mesh: a path, or a grasp.Mesh from grasp.load_mesh (then units, scale and
    max_triangles belong to load_mesh).
fingers: 2 to 5; default 3, or the hand's own count when 3 does not fit it.
mu: friction coefficient at every fingertip.   seed: the random seed.
top: how many grasps to return.
hand: a preset ("three-finger", "parallel-jaw"), a hand file's path, or a dict of
    the hand file's fields; default "parallel-jaw" for 2 fingers, else "three-finger".
load: the wrench the fingers apply instead of the weight: a dict {"force", "point",
    "couple"}, six numbers [fx, fy, fz, mx, my, mz] (moment about the origin), or a
    --load file's path.
units / scale: the mesh file's unit ("m", "cm", "mm", "in") or metres per unit.
mass [kg] (default density x volume), density [kg/m^3], gravity (3,) [m/s^2],
com (3,) [m]: the weight that is the default load.
candidates, safety, strategies (list of "random", "antipodal", "symmetric", "closing"),
weights (dict: concurrency, axis, friction, force, isotropy), rank_weights (dict:
posture, epsilon, force), refine, threads (0: all cores), method ("I", "II"),
interaction ("paper", "combinatorial", "lp", "centroid"): as the CLI's options.
Raises ValueError naming the argument, OSError for unreadable files.)");
}

}  // namespace grasp::python
