#include "grasp/batch/batch.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "grasp/io/atomic_file.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/io/plan_json.hpp"

namespace grasp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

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

// Appends one line with a single write(2), retrying only on EINTR.
void append_line(int fd, const std::string& line, const std::string& path) {
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(fd, line.data() + done, line.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw OutputError(path + ": cannot write: " + std::strerror(errno));
    }
    done += static_cast<size_t>(w);
  }
}

}  // namespace

const std::vector<std::string>& mesh_extensions() {
  static const std::vector<std::string> kExt = {"obj", "stl", "ply", "off", "gltf", "glb",
                                                "dae", "3mf", "fbx", "3ds", "x3d", "amf"};
  return kExt;
}

std::vector<std::string> collect_meshes(const std::vector<std::string>& inputs) {
  std::set<std::string> out;
  const auto& ext = mesh_extensions();
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      for (auto it = fs::recursive_directory_iterator(in, fs::directory_options::skip_permission_denied, ec);
           it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) break;
        if (it->is_regular_file(ec) &&
            std::find(ext.begin(), ext.end(), lower_extension(it->path())) != ext.end())
          out.insert(it->path().lexically_normal().string());
      }
    } else if (fs::exists(in, ec)) {
      out.insert(fs::path(in).lexically_normal().string());
    } else {
      throw std::invalid_argument(in + ": no such file or folder");
    }
  }
  return {out.begin(), out.end()};
}

std::vector<std::string> read_list_file(const std::string& path) {
  std::istringstream in(read_text_file(path));
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line);
  }
  return out;
}

std::uint64_t path_hash(const std::string& path) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : path) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool in_shard(const std::string& path, const Shard& shard) {
  return path_hash(path) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index);
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    size_t a = 0, b = 0;
    s.index = std::stoi(text.substr(0, slash), &a);
    s.count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: '" + text + "' is not I/N (e.g. 0/4)");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard: need 0 <= I < N, got " + text);
  return s;
}

std::vector<ordered_json> read_complete_records(const std::string& path, bool truncate_torn) {
  std::vector<ordered_json> records;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t pos = 0, good_end = 0, line_no = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    ++line_no;
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(pos, complete ? nl - pos : std::string::npos);
    ordered_json rec;
    bool valid = complete;
    if (valid) {
      try {
        rec = ordered_json::parse(line);
        valid = rec.is_object() && rec.contains("mesh") && rec.contains("status");
      } catch (const json::exception&) {
        valid = false;
      }
    }
    if (!valid) {
      const bool last = !complete || nl + 1 >= text.size();
      if (!last)
        throw std::invalid_argument(path + ": line " + std::to_string(line_no) +
                                    " is not a grasp batch record; is this the right file?");
      break;  // a torn last line: dropped
    }
    records.push_back(std::move(rec));
    pos = nl + 1;
    good_end = pos;
  }
  if (truncate_torn && good_end < text.size()) fs::resize_file(path, good_end);
  return records;
}

ordered_json plan_record(const PlanRequest& request, double* elapsed_s) {
  const auto t0 = Clock::now();
  ordered_json rec;
  rec["mesh"] = request.mesh_path;
  try {
    const MeshPlan mesh_plan = plan_mesh(request);
    ordered_json plan = plan_json(mesh_plan);
    rec["status"] = "ok";
    rec["elapsed_s"] = 0.0;
    rec["warnings"] = mesh_plan.warnings;
    rec["mesh_info"] = std::move(plan["mesh"]);
    for (const char* key : {"load", "hand", "settings", "stats", "grasps"}) rec[key] = std::move(plan[key]);
  } catch (const std::exception& e) {
    rec = ordered_json();
    rec["mesh"] = request.mesh_path;
    rec["status"] = "error";
    rec["error"] = e.what();
    rec["error_cause"] = cause_of(e.what(), request.mesh_path);
    rec["error_kind"] = dynamic_cast<const std::invalid_argument*>(&e) ? "invalid_input" : "internal";
    rec["elapsed_s"] = 0.0;
  }
  *elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  rec["elapsed_s"] = *elapsed_s;
  return rec;
}

BatchSummary run_batch(const std::vector<std::string>& meshes, const BatchOptions& options,
                       const std::atomic<bool>& stop,
                       const std::function<void(const BatchEvent&, const BatchSummary&)>& on_event) {
  const auto t0 = Clock::now();
  BatchSummary summary;
  summary.objects = static_cast<int>(meshes.size());
  std::map<std::string, int> causes;

  std::set<std::string> done;
  if (options.resume) {
    for (const ordered_json& r : read_complete_records(options.output, true)) {
      const std::string m = r["mesh"].get<std::string>();
      if (std::find(meshes.begin(), meshes.end(), m) == meshes.end() || !done.insert(m).second) continue;
      ++summary.resumed;
      if (r["status"] == "ok") {
        ++summary.ok;
        if (r.contains("grasps")) summary.grasps += static_cast<int>(r["grasps"].size());
      } else {
        ++summary.failed;
        ++causes[r.value("error_cause", std::string("error"))];
      }
    }
  }
  const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (options.resume ? 0 : O_TRUNC);
  const int fd = ::open(options.output.c_str(), flags, 0666);
  if (fd < 0) throw OutputError(options.output + ": cannot open for writing: " + std::strerror(errno));

  std::vector<const std::string*> todo;
  for (const std::string& m : meshes)
    if (!done.count(m)) todo.push_back(&m);

  std::mutex mu;
  std::exception_ptr write_error;
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (;;) {
      if (stop.load()) return;
      const size_t k = next++;
      if (k >= todo.size()) return;
      PlanRequest req = options.plan;
      req.mesh_path = *todo[k];
      req.plan.threads = 1;  // parallel over objects; each plan is then deterministic
      double elapsed = 0;
      const ordered_json rec = plan_record(req, &elapsed);
      const std::string line = rec.dump() + "\n";
      std::lock_guard<std::mutex> lock(mu);
      if (write_error) return;
      try {
        append_line(fd, line, options.output);
      } catch (...) {
        write_error = std::current_exception();
        return;
      }
      BatchEvent ev;
      ev.mesh = req.mesh_path;
      ev.ok = rec["status"] == "ok";
      ev.elapsed_s = elapsed;
      if (ev.ok) {
        ++summary.ok;
        ev.grasps = static_cast<int>(rec["grasps"].size());
        summary.grasps += ev.grasps;
      } else {
        ++summary.failed;
        ev.error = rec["error"].get<std::string>();
        ++causes[rec["error_cause"].get<std::string>()];
      }
      if (on_event) on_event(ev, summary);
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  const bool sync_ok = ::fsync(fd) == 0;
  ::close(fd);
  if (write_error) std::rethrow_exception(write_error);
  if (!sync_ok) throw OutputError(options.output + ": fsync failed: " + std::strerror(errno));
  summary.interrupted = summary.ok + summary.failed < summary.objects;
  summary.failures_by_cause.assign(causes.begin(), causes.end());
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return summary;
}

ordered_json summary_json(const BatchSummary& s) {
  ordered_json causes = ordered_json::object();
  for (const auto& [cause, count] : s.failures_by_cause) causes[cause] = count;
  return {{"objects", s.objects}, {"resumed", s.resumed}, {"ok", s.ok},
          {"failed", s.failed},   {"failed_by_cause", causes},
          {"grasps", s.grasps},   {"interrupted", s.interrupted},
          {"seconds", s.seconds}};
}

std::string records_csv(const std::vector<ordered_json>& records) {
  auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::ostringstream os;
  os.precision(10);
  os << "mesh,status,error,elapsed_s,triangles,grasps,holding,best_score,best_strategy\n";
  for (const ordered_json& r : records) {
    const bool ok = r["status"] == "ok";
    os << quote(r["mesh"].get<std::string>()) << "," << r["status"].get<std::string>() << ","
       << quote(ok ? "" : r.value("error", "")) << "," << r.value("elapsed_s", 0.0) << ",";
    if (ok) {
      const auto& g = r["grasps"];
      os << r["mesh_info"].value("triangles", 0) << "," << g.size() << ","
         << r["stats"].value("holding", 0) << ",";
      if (!g.empty()) os << g[0]["score"].get<double>() << "," << g[0]["strategy"].get<std::string>();
      else os << ",";
    } else {
      os << ",,,,";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace grasp
