#pragma once
// Levelled logging through a replaceable sink. Library code logs here, never to stdout.

#include <functional>
#include <memory>
#include <sstream>
#include <string>

namespace saferpath {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

const char* to_string(LogLevel level);
// Parses "debug", "info", "warn", "error", "off"; throws std::invalid_argument otherwise.
LogLevel parse_log_level(const std::string& text);

// Receives every message at or above the logger's level. `component` names the emitter
// ("pipeline", "pipeline.refiner/mp_sves"). Called with an internal mutex held, so a sink
// need not be thread-safe itself but must not log through the same logger.
using LogSink =
    std::function<void(LogLevel level, const std::string& component, const std::string& message)>;

// A sink writing "[level] component: message" lines to stderr.
LogSink stderr_sink();

// A cheap, copyable handle; copies and children share the sink and the level.
// Thread-safe: may be used from several threads at once.
class Logger {
 public:
  // Logs to stderr at `level`.
  explicit Logger(LogLevel level = LogLevel::kInfo);
  Logger(LogSink sink, LogLevel level);

  // A logger for a sub-component: same sink and level, component "<this>.<name>".
  Logger child(const std::string& name) const;

  const std::string& component() const { return component_; }
  LogLevel level() const;
  void set_level(LogLevel level);  // affects every handle sharing this sink
  void set_sink(LogSink sink);     // idem
  bool enabled(LogLevel level) const { return level >= this->level() && level != LogLevel::kOff; }

  void log(LogLevel level, const std::string& message) const;

  template <class... Args>
  void debug(const Args&... args) const { emit(LogLevel::kDebug, args...); }
  template <class... Args>
  void info(const Args&... args) const { emit(LogLevel::kInfo, args...); }
  template <class... Args>
  void warn(const Args&... args) const { emit(LogLevel::kWarn, args...); }
  template <class... Args>
  void error(const Args&... args) const { emit(LogLevel::kError, args...); }

 private:
  struct Shared;
  Logger(std::shared_ptr<Shared> shared, std::string component);

  template <class... Args>
  void emit(LogLevel level, const Args&... args) const {
    if (!enabled(level)) return;
    std::ostringstream out;
    (out << ... << args);
    log(level, out.str());
  }

  std::shared_ptr<Shared> shared_;
  std::string component_;
};

}  // namespace saferpath
