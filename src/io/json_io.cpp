#include "grasp/io/json_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"
#include "io/json_read.hpp"

namespace grasp {
namespace {

using json_read::fail;
using json_read::type_of;
using nlohmann::json;
using nlohmann::ordered_json;

double read_number(const json& j, const std::string& source, const std::string& field) {
  if (!j.is_number()) fail(source, field, "must be a number, got " + type_of(j) + " " + j.dump());
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(source, field, "must be finite, got " + j.dump());
  return x;
}

Eigen::Vector3d read_vec3(const json& j, const std::string& source, const std::string& field) {
  if (!j.is_array() || j.size() != 3)
    fail(source, field, "must be an array of 3 numbers [x, y, z], got " + j.dump());
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k)
    v(k) = read_number(j[k], source, field + "[" + std::to_string(k) + "]");
  return v;
}

const json* find(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

}  // namespace

namespace {
void dump_into(const ordered_json& j, int depth, std::string* out) {
  const auto scalar_array = [](const ordered_json& a) {
    for (const auto& x : a)
      if (x.is_structured() && !(x.is_array() && x.size() <= 4 &&
                                 std::all_of(x.begin(), x.end(), [](const ordered_json& y) {
                                   return y.is_primitive();
                                 })))
        return false;
    return true;
  };
  const std::string pad(2 * (depth + 1), ' ');
  if (j.is_object() && !j.empty()) {
    *out += "{\n";
    size_t k = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++k) {
      *out += pad + ordered_json(it.key()).dump() + ": ";
      dump_into(it.value(), depth + 1, out);
      *out += k + 1 < j.size() ? ",\n" : "\n";
    }
    *out += std::string(2 * depth, ' ') + "}";
  } else if (j.is_array() && !j.empty() && !scalar_array(j)) {
    *out += "[\n";
    for (size_t k = 0; k < j.size(); ++k) {
      *out += pad;
      dump_into(j[k], depth + 1, out);
      *out += k + 1 < j.size() ? ",\n" : "\n";
    }
    *out += std::string(2 * depth, ' ') + "]";
  } else if (j.is_array()) {
    // Vectors and small matrices of numbers stay on one line.
    *out += "[";
    for (size_t k = 0; k < j.size(); ++k) {
      if (k) *out += ", ";
      dump_into(j[k], depth + 1, out);
    }
    *out += "]";
  } else {
    *out += j.dump();
  }
}
}  // namespace

std::string dump_pretty(const ordered_json& j) {
  std::string out;
  dump_into(j, 0, &out);
  return out + "\n";
}

ordered_json vec_json(const Eigen::Vector3d& v) {
  return ordered_json::array({num_json(v.x()), num_json(v.y()), num_json(v.z())});
}

ordered_json num_json(double x) {
  if (!std::isfinite(x)) return ordered_json(nullptr);
  return ordered_json(x == 0.0 ? 0.0 : x);
}

std::string read_text_file(const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    if (std::cin.bad()) throw FileError("<stdin>: cannot read standard input");
    return ss.str();
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FileError(path + ": cannot read: it is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path + ": cannot open: " + std::strerror(errno));
  try {
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw FileError(path + ": cannot read: " + std::strerror(errno));
    return text;
  } catch (const std::ios_base::failure& e) {
    throw FileError(path + ": cannot read: " + e.what());
  }
}

json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return json_read::parse_unique_keys(text, source);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw std::invalid_argument(source + ": not valid JSON: " + e.what());
  }
}

Wrench parse_wrench(const json& j, const std::string& source, const std::string& field) {
  if (!j.is_object()) fail(source, field, "must be an object, got " + type_of(j));
  Wrench w;
  const json* force = find(j, "force");
  if (!force) fail(source, field + ".force", "missing; give [fx, fy, fz] in newtons");
  w.force_O = read_vec3(*force, source, field + ".force");
  if (const json* pt = find(j, "point")) w.p_OP = read_vec3(*pt, source, field + ".point");
  if (const json* cp = find(j, "couple")) w.couple_O = read_vec3(*cp, source, field + ".couple");
  return w;
}

Wrench read_load_file(const std::string& path) {
  const json doc = parse_json_text(read_text_file(path), path);
  // Either the wrench itself or a document with a "load" key (a solve problem).
  if (doc.is_object() && doc.contains("load")) return parse_wrench(doc["load"], path, "load");
  return parse_wrench(doc, path, "(top level)");
}

SolveProblem parse_solve_problem(const json& doc, const std::string& source) {
  if (!doc.is_object())
    fail(source, "(top level)",
         "must be a JSON object with \"contacts\" and \"load\", got " + type_of(doc));
  SolveProblem p;
  double mu_default = kNaN;
  if (const json* mu = find(doc, "mu")) {
    mu_default = read_number(*mu, source, "mu");
    if (!(mu_default > 0.0)) fail(source, "mu", "must be > 0, got " + mu->dump());
  }

  const json* contacts = find(doc, "contacts");
  if (!contacts) fail(source, "contacts", "missing; give an array of {\"position\": [x,y,z]}");
  if (!contacts->is_array())
    fail(source, "contacts", "must be an array, got " + type_of(*contacts));
  if (contacts->size() < 2)
    fail(source, "contacts", "need at least 2 contacts, got " + std::to_string(contacts->size()));
  if (contacts->size() > static_cast<size_t>(kMaxContacts))
    fail(source, "contacts",
         "at most " + std::to_string(kMaxContacts) + " contacts are supported, got " +
             std::to_string(contacts->size()));
  for (size_t i = 0; i < contacts->size(); ++i) {
    const json& cj = (*contacts)[i];
    const std::string name = "contacts[" + std::to_string(i) + "]";
    if (!cj.is_object()) fail(source, name, "must be an object, got " + type_of(cj));
    Contact c;
    const json* pos = find(cj, "position");
    if (!pos) fail(source, name + ".position", "missing; give [x, y, z] in metres");
    c.p_OC = read_vec3(*pos, source, name + ".position");
    if (const json* nrm = find(cj, "normal"); nrm && !nrm->is_null()) {
      c.normal_O = read_vec3(*nrm, source, name + ".normal");
      if (c.normal_O.norm() < 1e-9)
        fail(source, name + ".normal",
             "has zero length; give the outward unit surface normal or omit it");
      c.normal_O.normalize();  // any length is accepted in JSON
    }
    c.mu = mu_default;
    if (const json* mu = find(cj, "mu")) {
      c.mu = read_number(*mu, source, name + ".mu");
      if (!(c.mu > 0.0)) fail(source, name + ".mu", "must be > 0, got " + mu->dump());
    }
    if (!std::isfinite(c.mu))
      fail(source, name + ".mu", "missing; give a per-contact \"mu\" or a top-level \"mu\"");
    p.contacts.push_back(c);
  }

  const json* load = find(doc, "load");
  if (!load)
    fail(source, "load",
         "missing; give {\"force\": [fx,fy,fz], \"point\": [..], \"couple\": [..]}");
  p.load = parse_wrench(*load, source, "load");

  try {
    validate_problem(p.contacts.data(), static_cast<int>(p.contacts.size()), p.load);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return p;
}

ordered_json wrench_axis_json(const WrenchAxis& a) {
  const char* kind = a.kind == WrenchKind::kScrew        ? "screw"
                     : a.kind == WrenchKind::kPureCouple ? "pure_couple"
                                                         : "zero";
  return {{"kind", kind},
          {"direction", vec_json(a.direction_O)},
          {"point", vec_json(a.p_OA)},
          {"pitch", num_json(a.pitch)}};
}

ordered_json matrix_json(const Eigen::Matrix3d& R) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 3; ++r)
    rows.push_back({num_json(R(r, 0)), num_json(R(r, 1)), num_json(R(r, 2))});
  return rows;
}

ordered_json to_json(const ForceDistribution& d, const SolveOptions& options) {
  ordered_json out;
  out["solver"] = "kw";
  out["method"] = to_string(options.method);
  out["interaction"] = to_string(d.interaction_used);
  out["feasible"] = d.feasible;
  if (!d.feasible) out["reason"] = describe(d.reason);
  out["centroid"] = vec_json(d.centroid_O);
  out["wrench_axis"] = wrench_axis_json(d.axis);
  out["body_frame"] = {{"x_axis", vec_json(d.R_OB.col(0))},
                       {"y_axis", vec_json(d.R_OB.col(1))},
                       {"z_axis", vec_json(d.R_OB.col(2))},
                       {"f", num_json(d.f)},
                       {"c", num_json(d.c)},
                       {"axis_crossing", {num_json(d.p_BA_xy.x()), num_json(d.p_BA_xy.y())}}};
  out["scale"] = num_json(d.scale);
  out["residual"] = {{"force", num_json(d.residual_force)},
                     {"moment", num_json(d.residual_moment)},
                     {"relative", num_json(d.residual_relative)}};
  out["max_normal_force"] = {{"predicted", num_json(d.max_normal_force_predicted())},
                             {"actual", num_json(d.max_normal_force_actual())}};
  ordered_json contacts = ordered_json::array();
  for (int i = 0; i < d.n; ++i) {
    const ContactForces& c = d.contacts[i];
    ordered_json cj;
    cj["equilibrating_force"] = vec_json(c.equilibrating_force_O);
    cj["interaction_force"] = vec_json(c.interaction_force_O);
    cj["interaction_magnitude"] = num_json(c.interaction_magnitude);
    cj["force"] = vec_json(c.force_O);
    cj["normal_force_predicted"] = num_json(c.normal_force_predicted);
    cj["normal_force_actual"] = num_json(c.normal_force_actual);
    cj["tan_phi_predicted"] = num_json(c.tan_phi_predicted);
    cj["tan_phi_actual"] = num_json(c.tan_phi_actual);
    cj["mu"] = c.mu;
    cj["slips"] = c.has_normal ? ordered_json(c.slips) : ordered_json(nullptr);
    contacts.push_back(cj);
  }
  out["contacts"] = contacts;
  return out;
}

namespace {
ordered_json solution_json(const OptimalSolution& s, const std::vector<Contact>& contacts) {
  ordered_json out;
  out["feasible"] = s.feasible;
  out["max_normal_force"] = num_json(s.max_normal_force);
  ordered_json cs = ordered_json::array();
  if (s.feasible) {
    for (size_t i = 0; i < s.force_O.size(); ++i) {
      // A finger the optimum leaves idle (zero force) neither slips nor pulls.
      const bool idle = s.force_O[i].squaredNorm() == 0.0;
      const double tan_phi = idle ? 0.0 : s.tan_phi[i];
      const bool slips = !(tan_phi <= contacts[i].mu * (1.0 + 1e-9));
      cs.push_back({{"force", vec_json(s.force_O[i])},
                    {"normal_force", num_json(s.normal_force[i])},
                    {"tan_phi_actual", num_json(tan_phi)},
                    {"mu", contacts[i].mu},
                    {"slips", slips}});
    }
  }
  out["contacts"] = cs;
  return out;
}
}  // namespace

ordered_json to_json(const OptimalResult& r, const std::vector<Contact>& contacts) {
  ordered_json out;
  out["solver"] = "lp";
  out["pyramid_sides"] = r.pyramid_sides;
  out["feasible"] = r.inscribed.feasible;
  if (!r.inscribed.feasible)
    out["reason"] = r.circumscribed.feasible
                        ? "no force distribution fits the inscribed friction pyramids"
                        : "no force distribution balances the load within the friction cones";
  // The inscribed pyramid's forces meet the true cones: they are the answer; the
  // circumscribed optimum is a lower bound on the true-cone optimum.
  out["max_normal_force"] = num_json(r.inscribed.max_normal_force);
  out["max_normal_force_lower_bound"] = num_json(r.circumscribed.max_normal_force);
  out["contacts"] = solution_json(r.inscribed, contacts)["contacts"];
  return out;
}

}  // namespace grasp
