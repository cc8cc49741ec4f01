#pragma once
/// @file
/// One object of a `grasp batch` run as a struct, and the JSON Lines file of them.
/// The JSON itself stays in src/batch/; here each record carries its line as text.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "grasp/plan/plan_mesh.hpp"

namespace grasp {

/// What happened to one mesh. `line` is the record as written: for an ok mesh
/// {"mesh", "status": "ok", "elapsed_s", "warnings", "mesh_info", "load", "hand",
/// "settings", "stats", "grasps"}, the last five exactly as `grasp plan` prints
/// them ("mesh_info" is plan's "mesh"); for a failed one {"mesh", "status":
/// "error", "error", "error_cause", "error_kind", "elapsed_s"}. The other fields
/// are read from it.
struct BatchRecord {
  std::string mesh;  ///< the path as listed
  /// "ok" (planned, and a returned grasp holds), "no_grasp" (planned: the record has
  /// the plan, but no returned grasp holds; stats.why_none says why) or "error".
  std::string status;
  bool ok() const { return status == "ok"; }
  std::string error;        ///< the message, when not ok
  std::string error_cause;  ///< its gist, to group failures ("cannot open"), when not ok
  /// When not ok: "invalid_input", "internal", or from a worker process "crashed"
  /// (the record's "signal" and "signal_name" say by which signal), "timeout",
  /// "out_of_memory".
  std::string error_kind;
  double elapsed_s{0};               ///< [s] wall clock of the plan
  std::size_t triangles{0};          ///< of the checked mesh, when ok
  int grasps{0};                     ///< grasps in the record (at most --top)
  int holding{0};                    ///< candidates that hold, when ok
  std::optional<double> best_score;  ///< of the first grasp, when there is one
  std::string best_strategy;         ///< of the first grasp, when there is one
  std::string line;                  ///< the record as one JSON line, no newline
};
bool operator==(const BatchRecord& a, const BatchRecord& b);
std::ostream& operator<<(std::ostream& os, const BatchRecord& r);

/// Plans one mesh (request.mesh_path) and records the outcome; a mesh that cannot
/// be planned gives an error record ("invalid_input" for std::invalid_argument and
/// its kinds, "out_of_memory" for std::bad_alloc, else "internal"), not an
/// exception.
BatchRecord plan_record(const PlanRequest& request);

/// The complete records of a JSON Lines file, in file order. A torn last line (no
/// newline, or not a record) is dropped, and with `truncate_torn` cut from the
/// file. A missing file gives none.
/// @throws std::invalid_argument "PATH: line N is not a grasp batch record; ..." for
///   a bad line that is not the last.
std::vector<BatchRecord> read_complete_records(const std::string& path, bool truncate_torn);

/// A header and one row per record: mesh, status, error, elapsed_s, triangles,
/// grasps, holding, best_score, best_strategy (text fields quoted).
std::string records_csv(const std::vector<BatchRecord>& records);

}  // namespace grasp
