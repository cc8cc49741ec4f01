// assimp's log, caught: see assimp_log.hpp. One process-wide assimp logger hands
// each message to the thread that is loading.

#include "mesh/assimp_log.hpp"

#include <mutex>
#include <set>

#include <assimp/DefaultLogger.hpp>
#include <assimp/Logger.hpp>

#include "mesh/common.hpp"

namespace grasp::mesh_detail {
namespace {

thread_local std::vector<std::string>* t_log = nullptr;

class CollectingLogger final : public Assimp::Logger {
 public:
  CollectingLogger() : Assimp::Logger(Assimp::Logger::NORMAL) {}
  bool attachStream(Assimp::LogStream*, unsigned int) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* m) override { keep(m); }
  void OnError(const char* m) override { keep(m); }
  static void keep(const char* m) {
    if (t_log != nullptr && m != nullptr) t_log->emplace_back(m);
  }
};

/// assimp's messages that say nothing a user of a grasp planner needs.
bool is_noise(const std::string& m) {
  static const char* const kNoise[] = {
      "Ignored file of unknown type",        // 3MF: package parts it does not use
      "Ignored file of unsupported type",    // 3MF
      "No material specified for subgroup",  // COLLADA
  };
  for (const char* n : kNoise)
    if (m.find(n) != std::string::npos) return true;
  return false;
}

bool is_corruption(const std::string& m) {
  const std::string l = lower(m);
  return l.find("index is out of range") != std::string::npos ||
         l.find("in the header is incorrect") != std::string::npos;
}

constexpr std::size_t kMaxWarnings = 20;

}  // namespace

AssimpLog::AssimpLog() {
  static std::once_flag once;
  std::call_once(once, [] { Assimp::DefaultLogger::set(new CollectingLogger()); });
  t_log = &messages_;
}

AssimpLog::~AssimpLog() { t_log = nullptr; }

std::string AssimpLog::corruption() const {
  for (const std::string& m : messages_)
    if (is_corruption(m)) return trim(m);
  return "";
}

std::vector<std::string> AssimpLog::warnings() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  std::size_t extra = 0;
  for (const std::string& m0 : messages_) {
    const std::string m = trim(m0);
    if (m.empty() || is_noise(m) || !seen.insert(m).second) continue;
    if (seen.size() > kMaxWarnings) {
      ++extra;
      continue;
    }
    out.push_back("assimp: " + m);
  }
  if (extra > 0) out.push_back("assimp: and " + count_str(extra) + " more messages");
  return out;
}

}  // namespace grasp::mesh_detail
