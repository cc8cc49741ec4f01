#include "batch/batch_json.hpp"

#include <cstring>

#include <nlohmann/json.hpp>

#include "grasp/io/hand_json.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/io/plan_json.hpp"

namespace grasp::batch_json {
namespace {

using nlohmann::ordered_json;

template <typename T>
T value_or(const ordered_json& j, const char* key, T fallback) {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    return fallback;
  }
}

// The struct fields of a record document; `line` is its text.
BatchRecord from_json(const ordered_json& j, std::string line) {
  BatchRecord r;
  r.mesh = j["mesh"].get<std::string>();
  r.status = j["status"].get<std::string>();
  if (r.status == "error") {
    r.error = value_or<std::string>(j, "error", "");
    r.error_cause = value_or<std::string>(j, "error_cause", "error");
    r.error_kind = value_or<std::string>(j, "error_kind", "");
  }
  r.elapsed_s = value_or<double>(j, "elapsed_s", 0.0);
  if (j.contains("mesh_info")) r.triangles = value_or<std::size_t>(j["mesh_info"], "triangles", 0);
  if (j.contains("stats")) r.holding = value_or<int>(j["stats"], "holding", 0);
  const auto grasps = j.find("grasps");
  if (grasps != j.end() && grasps->is_array()) {
    r.grasps = static_cast<int>(grasps->size());
    if (!grasps->empty()) {
      const ordered_json& best = (*grasps)[0];
      if (best.is_object() && best.contains("score") && best["score"].is_number())
        r.best_score = best["score"].get<double>();
      r.best_strategy = value_or<std::string>(best, "strategy", "");
    }
  }
  r.line = std::move(line);
  return r;
}

}  // namespace

BatchRecord ok_record(const std::string& mesh, const MeshPlan& plan, double elapsed_s) {
  ordered_json doc = plan_json(plan);
  ordered_json rec;
  rec["mesh"] = mesh;
  rec["status"] = plan.holds() ? "ok" : "no_grasp";
  rec["elapsed_s"] = elapsed_s;
  rec["warnings"] = plan.warnings;
  rec["mesh_info"] = std::move(doc["mesh"]);
  for (const char* key : {"load", "hand", "settings", "stats", "grasps"})
    rec[key] = std::move(doc[key]);
  return from_json(rec, rec.dump());
}

BatchRecord error_record(const std::string& mesh, const std::string& error,
                         const std::string& cause, const std::string& kind, double elapsed_s,
                         int signal) {
  ordered_json rec;
  rec["mesh"] = mesh;
  rec["status"] = "error";
  rec["error"] = error;
  rec["error_cause"] = cause;
  rec["error_kind"] = kind;
  if (signal > 0) {
    rec["signal"] = signal;
    rec["signal_name"] = signal_name(signal);
  }
  rec["elapsed_s"] = elapsed_s;
  return from_json(rec, rec.dump());
}

std::string signal_name(int signal) {
  const char* abbrev = sigabbrev_np(signal);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

BatchRecord out_of_memory_record(const std::string& mesh, double elapsed_s) {
  return error_record(mesh,
                      mesh +
                          ": ran out of memory while planning it (an allocation failed); "
                          "raise --max-memory, or lower --max-triangles",
                      "out of memory", "out_of_memory", elapsed_s);
}

namespace {

// "FIELD: A -> B" for every key of two objects whose values differ (nested objects
// compared whole).
void compare(const ordered_json& was, const ordered_json& now, const std::string& prefix,
             std::vector<std::string>* out) {
  for (auto it = now.begin(); it != now.end(); ++it) {
    const auto old = was.find(it.key());
    const std::string before = old == was.end() ? "(none)" : old->dump();
    if (before != it.value().dump())
      out->push_back(prefix + it.key() + ": " + before + " -> " + it.value().dump());
  }
}

}  // namespace

std::vector<std::string> settings_differences(const BatchRecord& record,
                                              const PlanRequest& request) {
  std::vector<std::string> out;
  if (record.status == "error") return out;
  const ordered_json j = ordered_json::parse(record.line);
  const PlanOptions& p = request.plan;
  compare(j.value("settings", ordered_json::object()), plan_settings_json(p), "settings.", &out);
  const HandModel hand = request.hand ? *request.hand : default_hand(p.sampler.fingers);
  compare(j.value("hand", ordered_json::object()), hand_json(hand, p.sampler.fingers), "hand.",
          &out);
  const ordered_json info = j.value("mesh_info", ordered_json::object());
  const ordered_json units = {
      {"units", request.scale ? std::string("scale") : request.units},
      {"scale", request.scale ? *request.scale : units_to_metres(request.units)}};
  compare(info, units, "mesh.", &out);
  const ordered_json load = j.value("load", ordered_json::object());
  ordered_json now = {{"source", request.load ? "file" : "weight"}};
  if (!request.load) now["gravity"] = vec_json(request.gravity_O);
  if (request.mass) now["mass"] = *request.mass;
  if (request.load) now["force"] = vec_json(request.load->force_O);
  compare(load, now, "load.", &out);
  return out;
}

std::optional<BatchRecord> parse_record(const std::string& line) {
  ordered_json j;
  try {
    j = ordered_json::parse(line);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  if (!j.is_object() || !j.contains("mesh") || !j["mesh"].is_string() || !j.contains("status") ||
      !j["status"].is_string())
    return std::nullopt;
  return from_json(j, line);
}

std::string summary_text(const BatchSummary& s) {
  ordered_json causes = ordered_json::object();
  for (const auto& [cause, count] : s.failures_by_cause) causes[cause] = count;
  const ordered_json doc = {
      {"objects", s.objects},   {"resumed", s.resumed},         {"ok", s.ok},
      {"no_grasp", s.no_grasp}, {"failed", s.failed},           {"failed_by_cause", causes},
      {"grasps", s.grasps},     {"interrupted", s.interrupted}, {"seconds", s.seconds}};
  return dump_pretty(doc);
}

}  // namespace grasp::batch_json
