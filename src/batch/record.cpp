#include "grasp/batch/record.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <sstream>
#include <stdexcept>

#include "batch/batch_json.hpp"
#include "grasp/common/timing.hpp"

namespace grasp {
namespace {

// The cause of a failure: the message without the leading "path: ", cut at the
// first detail, so that failures group ("cannot open", "not closed", ...).
std::string cause_of(const std::string& message, const std::string& path) {
  std::string m = message;
  if (m.rfind(path + ": ", 0) == 0) m = m.substr(path.size() + 2);
  const size_t cut = m.find_first_of(":;(");
  if (cut != std::string::npos) m = m.substr(0, cut);
  while (!m.empty() && m.back() == ' ') m.pop_back();
  return m.empty() ? "error" : m;
}

std::string quote_csv(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_csv_row(std::ostream& os, const BatchRecord& r) {
  const bool error = r.status == "error";
  os << quote_csv(r.mesh) << "," << r.status << "," << quote_csv(error ? r.error : "") << ","
     << r.elapsed_s << ",";
  if (error) {
    os << ",,,,\n";
    return;
  }
  os << r.triangles << "," << r.grasps << "," << r.holding << ",";
  if (r.grasps > 0) {
    if (r.best_score) os << *r.best_score;
    os << "," << r.best_strategy;
  } else {
    os << ",";
  }
  os << "\n";
}

}  // namespace

bool operator==(const BatchRecord& a, const BatchRecord& b) {
  return a.mesh == b.mesh && a.status == b.status && a.error == b.error &&
         a.error_cause == b.error_cause && a.error_kind == b.error_kind &&
         a.elapsed_s == b.elapsed_s && a.triangles == b.triangles && a.grasps == b.grasps &&
         a.holding == b.holding && a.best_score == b.best_score &&
         a.best_strategy == b.best_strategy && a.line == b.line;
}

std::ostream& operator<<(std::ostream& os, const BatchRecord& r) {
  os << "BatchRecord{" << r.mesh << ": ";
  if (r.status != "error") {
    os << r.status << ", " << r.triangles << " triangles, " << r.grasps << " grasps, " << r.holding
       << " holding";
    if (r.best_score) os << ", best " << *r.best_score << " (" << r.best_strategy << ")";
  } else {
    os << r.error_kind << " error '" << r.error << "' (cause '" << r.error_cause << "')";
  }
  return os << ", " << r.elapsed_s << " s}";
}

BatchRecord plan_record(const PlanRequest& request) {
  const auto t0 = Clock::now();
  const std::string& mesh = request.mesh_path;
  try {
    const MeshPlan plan = plan_mesh(request);
    return batch_json::ok_record(mesh, plan, seconds_since(t0));
  } catch (const std::bad_alloc&) {
    return batch_json::out_of_memory_record(mesh, seconds_since(t0));
  } catch (const std::exception& e) {
    const char* kind =
        dynamic_cast<const std::invalid_argument*>(&e) ? "invalid_input" : "internal";
    return batch_json::error_record(mesh, e.what(), cause_of(e.what(), mesh), kind,
                                    seconds_since(t0));
  }
}

std::vector<BatchRecord> read_complete_records(const std::string& path, bool truncate_torn) {
  std::vector<BatchRecord> records;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t pos = 0;  // the end of the last complete record
  for (size_t line_no = 1; pos < text.size(); ++line_no) {
    const size_t nl = text.find('\n', pos);
    std::optional<BatchRecord> rec;
    if (nl != std::string::npos) rec = batch_json::parse_record(text.substr(pos, nl - pos));
    if (!rec) {
      const bool last = nl == std::string::npos || nl + 1 >= text.size();
      if (!last)
        throw std::invalid_argument(path + ": line " + std::to_string(line_no) +
                                    " is not a grasp batch record; is this the right file?");
      break;  // a torn last line: dropped
    }
    records.push_back(std::move(*rec));
    pos = nl + 1;
  }
  if (truncate_torn && pos < text.size()) std::filesystem::resize_file(path, pos);
  return records;
}

std::string records_csv(const std::vector<BatchRecord>& records) {
  std::ostringstream os;
  os.precision(10);
  os << "mesh,status,error,elapsed_s,triangles,grasps,holding,best_score,best_strategy\n";
  for (const BatchRecord& r : records) write_csv_row(os, r);
  return os.str();
}

}  // namespace grasp
