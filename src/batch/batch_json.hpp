#pragma once
// The batch stage's JSON, private to src/batch/: records and the summary. The
// public headers see only BatchRecord (with its line as text) and strings.

#include <optional>
#include <string>
#include <vector>

#include "grasp/batch/batch.hpp"
#include "grasp/batch/record.hpp"
#include "grasp/plan/plan_mesh.hpp"

namespace grasp::batch_json {

/// The record of a planned mesh (see BatchRecord for the keys).
BatchRecord ok_record(const std::string& mesh, const MeshPlan& plan, double elapsed_s);

/// The record of a mesh that could not be planned; a worker killed by a signal adds
/// "signal" (its number) and "signal_name" ("SIGSEGV").
BatchRecord error_record(const std::string& mesh, const std::string& error,
                         const std::string& cause, const std::string& kind, double elapsed_s,
                         int signal = 0);
/// "SIGSEGV" for 11 (else "signal N").
std::string signal_name(int signal);

/// The record of a plan that ran out of memory (std::bad_alloc: under --max-memory,
/// the worker's address-space limit): kind "out_of_memory".
BatchRecord out_of_memory_record(const std::string& mesh, double elapsed_s);

/// How the settings that shape a planned record (its "settings", "hand", the mesh
/// units and scale, and the load's source, mass and gravity) differ from those
/// `request` would give, one "FIELD: RECORD -> REQUEST" a difference; none for an
/// error record, which carries no settings.
std::vector<std::string> settings_differences(const BatchRecord& record,
                                              const PlanRequest& request);

/// The record on one line of a JSON Lines file; nullopt when the line is not JSON,
/// not an object, or lacks a string "mesh" or "status".
std::optional<BatchRecord> parse_record(const std::string& line);

/// {"objects", "resumed", "ok", "failed", "failed_by_cause": {CAUSE: N}, "grasps",
/// "interrupted", "seconds"}, indented, with a final newline.
std::string summary_text(const BatchSummary& s);

}  // namespace grasp::batch_json
