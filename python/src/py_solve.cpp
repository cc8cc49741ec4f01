// grasp.solve (one grasp) and grasp._solve_batch (the batched solver over NumPy
// arrays, without the GIL).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"
#include "grasp/common/parallel.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/plan/options.hpp"
#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/force_distribution_batch.hpp"
#include "py_common.hpp"

namespace grasp::python {
namespace {

// The library names fields as the JSON does ("contacts[1].mu", "grasps[4]:
// contacts[2].position"); here they are the arguments ("mu[1]", "positions[4, 2]").
std::string argument_names(const std::string& message) {
  static const std::regex batch(R"(grasps\[(\d+)\]: contacts\[(\d+)\]\.(position|normal|mu))");
  static const std::regex one(R"(contacts\[(\d+)\]\.(position|normal|mu))");
  std::string s = std::regex_replace(message, batch, "$3[$1, $2]");
  s = std::regex_replace(s, one, "$2[$1]");
  s = std::regex_replace(s, std::regex(R"(\bposition\[)"), "positions[");
  s = std::regex_replace(s, std::regex(R"(\bnormal\[)"), "normals[");
  return s;
}

template <typename Body>
auto with_argument_names(Body body) {
  try {
    return body();
  } catch (const FileError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw InputError(argument_names(e.what()));
  }
}

// mu as one number, or one per contact (`per` entries), or one per contact of each
// grasp; returns the value for entry (grasp g, contact j).
struct MuArg {
  DoubleArray values;
  double scalar{0};
  int ndim{0};
  double at(py::ssize_t g, py::ssize_t j) const {
    if (ndim == 0) return scalar;
    const double* p = values.data();
    return ndim == 1 ? p[g] : p[g * values.shape(1) + j];
  }
};

MuArg mu_arg(py::handle mu, py::ssize_t grasps, py::ssize_t n, bool batch) {
  MuArg m;
  if (py::isinstance<py::float_>(mu) || py::isinstance<py::int_>(mu)) {
    m.scalar = mu.cast<double>();
    return m;
  }
  DoubleArray a = DoubleArray::ensure(mu);
  if (!a) throw InputError("mu: must be a number or an array of numbers");
  const bool ok = batch ? (a.ndim() == 1 && a.shape(0) == grasps) ||
                              (a.ndim() == 2 && a.shape(0) == grasps && a.shape(1) == n)
                        : a.ndim() == 1 && a.shape(0) == n;
  if (a.ndim() == 0) {
    m.scalar = *a.data();
    return m;
  }
  if (!ok)
    throw InputError(batch ? "mu: must be a number, or have shape (B,) or (B, n) for B = " +
                                 std::to_string(grasps) + " grasps of n = " + std::to_string(n)
                           : "mu: must be a number, or have shape (n,) for n = " +
                                 std::to_string(n) + " contacts");
  m.ndim = static_cast<int>(a.ndim());
  m.values = std::move(a);
  return m;
}

// One grasp's problem from the arguments of grasp.solve.
std::vector<Contact> contacts_arg(py::handle positions, py::handle normals, py::handle mu) {
  const DoubleArray P = array_arg(positions, 2, 3, "positions", "(n, 3)");
  const py::ssize_t n = P.shape(0);
  const bool has_normals = !normals.is_none();
  DoubleArray N;
  if (has_normals) {
    N = array_arg(normals, 2, 3, "normals", "(n, 3)");
    if (N.shape(0) != n)
      throw InputError("normals: must have one row per position (" + std::to_string(n) + "), got " +
                       std::to_string(N.shape(0)));
  }
  const MuArg m = mu_arg(mu, 1, n, false);
  std::vector<Contact> cs(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    Contact& c = cs[static_cast<std::size_t>(i)];
    c.p_OC = Eigen::Vector3d(P.data()[3 * i], P.data()[3 * i + 1], P.data()[3 * i + 2]);
    if (has_normals) {  // as the JSON reader: any non-zero length, normalised
      c.normal_O = Eigen::Vector3d(N.data()[3 * i], N.data()[3 * i + 1], N.data()[3 * i + 2]);
      const double len = c.normal_O.norm();
      if (!(std::isfinite(len) && len >= 1e-9))
        throw InputError("normals[" + std::to_string(i) +
                         "]: must be finite and of non-zero length; give the outward surface "
                         "normal, or no normals at all");
      c.normal_O.normalize();
    }
    c.mu = m.ndim == 0 ? m.scalar : m.values.data()[i];
  }
  return cs;
}

struct Solution {
  std::vector<Contact> contacts;
  SolveOptions options;
  ForceDistribution d;
  int n() const { return d.n; }
  const ContactForces& c(int i) const { return d.contacts[static_cast<std::size_t>(i)]; }
  std::string json() const { return dump_pretty(to_json(d, options)); }
};

Solution solve_one(py::handle positions, py::handle normals, py::handle mu, py::handle load,
                   const std::string& method, const std::string& interaction, double tolerance) {
  Solution s;
  s.options.method = value_named(method_names(), method, "method");
  s.options.interaction = value_named(interaction_names(), interaction, "interaction");
  if (!(std::isfinite(tolerance) && tolerance > 0))
    throw InputError("feasibility_tolerance: must be a positive finite number, got " +
                     std::to_string(tolerance));
  s.contacts = contacts_arg(positions, normals, mu);
  const Wrench w = wrench_arg(load, "load");
  with_argument_names([&] {
    validate_problem(s.contacts.data(), static_cast<int>(s.contacts.size()), w);
    return 0;
  });
  py::gil_scoped_release release;
  solve_force_distribution(s.contacts.data(), static_cast<int>(s.contacts.size()), w, s.options,
                           &s.d);
  return s;
}

// ---- the batch -------------------------------------------------------------

constexpr std::size_t kChunk = 4096;  // grasps per GraspBatch: a few hundred kB, cache-sized

struct BatchIn {
  const double* P{nullptr};  // (B, n, 3)
  const double* N{nullptr};  // (B, n, 3) or null
  MuArg mu;
  const double* L{nullptr};  // (6,) or (B, 6)
  bool load_per_grasp{false};
  std::size_t B{0};
  int n{0};
};

struct BatchOut {
  double* F{nullptr};      // (B, n, 3)
  double* tan{nullptr};    // (B, n): against the normals (NaN without them)
  double* tanp{nullptr};   // (B, n): predicted, against e_i
  double* fn{nullptr};     // (B, n): normal force along the inward normal (NaN without)
  double* inter{nullptr};  // (B, n)
  double* scale{nullptr};  // (B,)
  bool* feasible{nullptr};
  bool* slips{nullptr};  // (B, n)
  std::uint8_t* reason{nullptr};
};

// The length of normal j of grasp g. @throws InputError unless finite and non-zero
// (any length is taken and normalised, as grasp.solve and the JSON reader do).
double normal_length(const BatchIn& in, std::size_t g, int j) {
  const double* v = in.N + (g * in.n + j) * 3;
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(std::isfinite(len) && len >= 1e-9))
    throw InputError("normals[" + std::to_string(g) + ", " + std::to_string(j) +
                     "]: must be finite and of non-zero length; give the outward surface normal");
  return len;
}

// Solves grasps [first, first + count) into `out`. @throws std::invalid_argument
// naming the first bad grasp of the range.
// Grasps [first, first + count) from the (B, n, 3) arrays into the SoA batch.
void pack(const BatchIn& in, std::size_t first, std::size_t count, GraspBatch* b) {
  b->resize(in.n, count);
  for (int j = 0; j < in.n; ++j) {
    double* px = b->px.data() + b->at(j, 0);
    double* py = b->py.data() + b->at(j, 0);
    double* pz = b->pz.data() + b->at(j, 0);
    const double* p = in.P + (first * in.n + j) * 3;
    for (std::size_t k = 0; k < count; ++k, p += 3 * in.n) px[k] = p[0], py[k] = p[1], pz[k] = p[2];
    double* mu = b->mu.data() + b->at(j, 0);
    if (in.mu.ndim == 0) {
      std::fill(mu, mu + count, in.mu.scalar);
    } else {
      const double* m = in.mu.values.data();
      const std::size_t step = in.mu.ndim == 1 ? 1 : static_cast<std::size_t>(in.n);
      const std::size_t at0 = in.mu.ndim == 1 ? first : first * in.n + j;
      for (std::size_t k = 0; k < count; ++k) mu[k] = m[at0 + k * step];
    }
  }
  const double* l = in.L + (in.load_per_grasp ? 6 * first : 0);
  const std::size_t step = in.load_per_grasp ? 6 : 0;
  for (std::size_t k = 0; k < count; ++k, l += step) {
    b->fx[k] = l[0], b->fy[k] = l[1], b->fz[k] = l[2];
    b->mx[k] = l[3], b->my[k] = l[4], b->mz[k] = l[5];
  }
}

void solve_chunk(const BatchIn& in, std::size_t first, std::size_t count, const BatchOut& out) {
  // One batch and result per thread, reused: once sized, solve_batch allocates nothing.
  thread_local GraspBatch b;
  thread_local GraspBatchResult r;
  pack(in, first, count, &b);
  validate_batch(b, first);
  if (in.N)
    for (std::size_t k = 0; k < count; ++k)
      for (int j = 0; j < in.n; ++j) normal_length(in, first + k, j);
  solve_batch(b, &r);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t g = first + k;
    out.feasible[g] = r.feasible[k] != 0;
    out.reason[g] = r.reason[k];
    out.scale[g] = r.scale[k];
    for (int j = 0; j < in.n; ++j) {
      const std::size_t at = r.at(j, k), gj = g * in.n + j;
      const double Fx = r.Fx[at], Fy = r.Fy[at], Fz = r.Fz[at];
      out.F[3 * gj] = Fx, out.F[3 * gj + 1] = Fy, out.F[3 * gj + 2] = Fz;
      out.inter[gj] = r.interaction[at];
      out.tanp[gj] = r.tan_phi_predicted[at];
      if (!in.N) continue;
      out.tan[gj] = out.fn[gj] = kNaN;
      out.slips[gj] = false;
      if (!r.feasible[k]) continue;
      // As the one-grasp solver: the inward component, one sqrt, one division.
      const double* v = in.N + 3 * gj;
      const double len = normal_length(in, g, j);
      const double nv[3] = {v[0] / len, v[1] / len, v[2] / len};
      const double Fn = -(Fx * nv[0] + Fy * nv[1] + Fz * nv[2]);
      const double tang = std::sqrt(std::max(Fx * Fx + Fy * Fy + Fz * Fz - Fn * Fn, 0.0));
      const double tan = Fn > 0 ? tang / Fn : (Fn == 0 && tang == 0 ? 0.0 : kNaN);
      out.fn[gj] = Fn;
      out.tan[gj] = tan;
      out.slips[gj] = !(tan <= in.mu.at(static_cast<py::ssize_t>(g), j) * (1.0 + 1e-9));
    }
  }
}

BatchIn batch_inputs(py::handle positions, py::handle normals, py::handle mu, py::handle load,
                     DoubleArray* keep) {
  BatchIn in;
  keep[0] = array_arg(positions, 3, 3, "positions", "(B, n, 3)");
  in.B = static_cast<std::size_t>(keep[0].shape(0));
  in.n = static_cast<int>(keep[0].shape(1));
  if (in.n < kBatchMinContacts || in.n > kBatchMaxContacts)
    throw InputError("positions: the batched solver takes 2 to 8 contacts per grasp, got " +
                     std::to_string(in.n) + "; use grasp.solve for more");
  in.P = keep[0].data();
  if (!normals.is_none()) {
    keep[1] = array_arg(normals, 3, 3, "normals", "(B, n, 3)");
    if (keep[1].shape(0) != keep[0].shape(0) || keep[1].shape(1) != keep[0].shape(1))
      throw InputError("normals: must have the shape of positions (B, n, 3)");
    in.N = keep[1].data();
  }
  in.mu = mu_arg(mu, keep[0].shape(0), in.n, true);
  keep[2] = DoubleArray::ensure(load);
  if (!keep[2] ||
      !((keep[2].ndim() == 1 && keep[2].shape(0) == 6) ||
        (keep[2].ndim() == 2 && keep[2].shape(0) == keep[0].shape(0) && keep[2].shape(1) == 6)))
    throw InputError(
        "load: must have shape (6,) or (B, 6): [fx, fy, fz, mx, my, mz], the force [N] and "
        "its moment about the origin [N m]");
  in.L = keep[2].data();
  in.load_per_grasp = keep[2].ndim() == 2;
  return in;
}

py::dict solve_many(py::handle positions, py::handle normals, py::handle mu, py::handle load,
                    int threads) {
  if (threads < 0 || threads > 1024)
    throw InputError("threads: must be in [0, 1024] (0: all cores), got " +
                     std::to_string(threads));
  DoubleArray keep[3];
  const BatchIn in = batch_inputs(positions, normals, mu, load, keep);
  const auto B = static_cast<py::ssize_t>(in.B), n = static_cast<py::ssize_t>(in.n);
  // Without normals there is no true friction to report: those arrays are None.
  const py::ssize_t nb = in.N ? B : 0;
  py::array_t<double> F({B, n, py::ssize_t{3}}), tanp({B, n}), inter({B, n}), scale(B);
  py::array_t<double> tan({nb, n}), fn({nb, n});
  py::array_t<bool> feasible(B), slips({nb, n});
  py::array_t<std::uint8_t> reason(B);
  const BatchOut out{F.mutable_data(),        tan.mutable_data(),   tanp.mutable_data(),
                     fn.mutable_data(),       inter.mutable_data(), scale.mutable_data(),
                     feasible.mutable_data(), slips.mutable_data(), reason.mutable_data()};
  const std::size_t chunks = (in.B + kChunk - 1) / kChunk;
  std::vector<std::string> errors(chunks);
  {
    py::gil_scoped_release release;
    parallel_for(chunks, threads, [&](std::size_t c) {
      try {
        solve_chunk(in, c * kChunk, std::min(kChunk, in.B - c * kChunk), out);
      } catch (const std::invalid_argument& e) {
        errors[c] = e.what();
      }
    });
  }
  for (const std::string& e : errors)  // the first bad grasp, at any thread count
    if (!e.empty()) throw InputError(argument_names(e));
  py::dict d;
  d["forces"] = F;
  d["feasible"] = feasible;
  d["reason"] = reason;
  d["tan_phi"] = in.N ? py::object(tan) : py::none();
  d["tan_phi_predicted"] = tanp;
  d["normal_force"] = in.N ? py::object(fn) : py::none();
  d["interaction"] = inter;
  d["scale"] = scale;
  d["slips"] = in.N ? py::object(slips) : py::none();
  return d;
}

void bind_solution(py::module_& m) {
  py::class_<Solution>(m, "Solution", "One grasp's forces, from grasp.solve.")
      .def_property_readonly(
          "feasible", [](const Solution& s) { return s.d.feasible; },
          "Whether the contacts can apply the load.")
      .def_property_readonly(
          "reason",
          [](const Solution& s) -> py::object {
            if (s.d.feasible) return py::none();
            return py::str(describe(s.d.reason));
          },
          "Why not, as a sentence; None when feasible.")
      .def_property_readonly("n", &Solution::n, "Number of contacts.")
      .def_property_readonly(
          "forces",
          [](const Solution& s) { return rows3(s.n(), [&](int i) { return s.c(i).force_O; }); },
          "(n, 3) force of each finger ON the object, frame O [N].")
      .def_property_readonly(
          "equilibrating_forces",
          [](const Solution& s) {
            return rows3(s.n(), [&](int i) { return s.c(i).equilibrating_force_O; });
          },
          "(n, 3) the equilibrating part [N].")
      .def_property_readonly(
          "interaction_forces",
          [](const Solution& s) {
            return rows3(s.n(), [&](int i) { return s.c(i).interaction_force_O; });
          },
          "(n, 3) the interaction part, -F_iI e_i [N].")
      .def_property_readonly(
          "interaction",
          [](const Solution& s) {
            return values(s.n(), [&](int i) { return s.c(i).interaction_magnitude; });
          },
          "(n,) F_iI, the squeeze along -e_i [N].")
      .def_property_readonly(
          "normal_force",
          [](const Solution& s) {
            return values(s.n(), [&](int i) { return s.c(i).normal_force_actual; });
          },
          "(n,) force along each inward normal [N]; NaN without normals.")
      .def_property_readonly(
          "tan_phi",
          [](const Solution& s) {
            return values(s.n(), [&](int i) { return s.c(i).tan_phi_actual; });
          },
          "(n,) tangential over normal force against the normals; NaN without normals or where "
          "a finger would pull.")
      .def_property_readonly(
          "tan_phi_predicted",
          [](const Solution& s) {
            return values(s.n(), [&](int i) { return s.c(i).tan_phi_predicted; });
          },
          "(n,) the same against e_i, the direction to the centroid (the paper's).")
      .def_property_readonly(
          "slips",
          [](const Solution& s) {
            py::array_t<bool> a(s.n());
            for (int i = 0; i < s.n(); ++i) a.mutable_at(i) = s.c(i).slips;
            return a;
          },
          "(n,) whether each finger slips (tan_phi > mu) or pulls.")
      .def_property_readonly(
          "centroid", [](const Solution& s) { return vec3(s.d.centroid_O); },
          "(3,) the contact centroid [m].")
      .def_property_readonly(
          "scale", [](const Solution& s) { return s.d.scale; }, "The interaction scale s [N/m].")
      .def_property_readonly(
          "residual_relative", [](const Solution& s) { return s.d.residual_relative; },
          "Relative equilibrium residual (infeasible above 1e-9).")
      .def_property_readonly(
          "max_normal_force",
          [](const Solution& s) { return s.d.feasible ? s.d.max_normal_force_actual() : kNaN; },
          "Largest normal force along the normals [N]; NaN without normals or when "
          "infeasible.")
      .def("to_json", &Solution::json, "The JSON `grasp solve` prints for the same problem.")
      .def(
          "to_dict", [](const Solution& s) { return json_loads(s.json()); },
          "to_json() as Python objects.")
      .def("__repr__", [](const Solution& s) {
        return std::string("<grasp.Solution n=") + std::to_string(s.n()) +
               (s.d.feasible ? " feasible>" : " infeasible>");
      });
}

}  // namespace

void bind_solve(py::module_& m) {
  bind_solution(m);
  m.def("solve", &solve_one, py::arg("positions"), py::arg("normals") = py::none(),
        py::arg("mu") = 0.5, py::kw_only(), py::arg("load"), py::arg("method") = "I",
        py::arg("interaction") = "paper", py::arg("feasibility_tolerance") = 1e-9,
        R"(Solves one grasp's finger forces (Kumar & Waldron, as `grasp solve`).

positions: (n, 3) contact points in the object frame O [m], 2 to 16 contacts.
normals: (n, 3) OUTWARD surface normals (any non-zero length: each is normalised,
    as the JSON reader does), or None (then tan_phi and normal_force are NaN and
    slips False: only the paper's predicted friction is known).
mu: friction coefficient, one number or (n,).
load: the wrench the fingers must apply together, as a dict {"force": [N],
    "point": [m], "couple": [N m]} (the JSON's), or six numbers [fx, fy, fz, mx, my,
    mz]: a force through the origin and its moment about the origin.
method: "I" (eq. 2-8) or "II" (eq. 9-12).
interaction: "paper", "combinatorial", "lp" or "centroid" (only n > 4 and coplanar
    n = 4 tell them apart).
Raises ValueError naming the argument ("mu[1]: ...") for bad input.)");

  py::list reasons;  // BatchSolution.reason's codes, as sentences
  for (int r = 0; r <= static_cast<int>(Infeasibility::kNearSingular); ++r)
    reasons.append(describe(static_cast<Infeasibility>(r)));
  m.attr("REASONS") = py::tuple(reasons);

  m.def("_solve_batch", &solve_many, py::arg("positions"), py::arg("normals"), py::arg("mu"),
        py::arg("load"), py::arg("threads"),
        "The batched solver over arrays; grasp.solve_batch wraps it.");
}

}  // namespace grasp::python
