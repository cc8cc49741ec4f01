#include "batch/batch_json.hpp"

#include <cstring>

#include <nlohmann/json.hpp>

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
  r.ok = j["status"] == "ok";
  if (!r.ok) {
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
  rec["status"] = "ok";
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
    const char* abbrev = sigabbrev_np(signal);
    rec["signal_name"] = abbrev ? std::string("SIG") + abbrev : std::to_string(signal);
  }
  rec["elapsed_s"] = elapsed_s;
  return from_json(rec, rec.dump());
}

BatchRecord out_of_memory_record(const std::string& mesh, double elapsed_s) {
  return error_record(mesh,
                      mesh + ": ran out of memory while planning it (an allocation failed); "
                             "raise --max-memory, or lower --max-triangles",
                      "out of memory", "out_of_memory", elapsed_s);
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
      {"objects", s.objects},         {"resumed", s.resumed},      {"ok", s.ok},
      {"failed", s.failed},           {"failed_by_cause", causes}, {"grasps", s.grasps},
      {"interrupted", s.interrupted}, {"seconds", s.seconds}};
  return dump_pretty(doc);
}

}  // namespace grasp::batch_json
