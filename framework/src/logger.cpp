#include "saferpath/logger.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace saferpath {

const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kError: return "error";
    case LogLevel::kOff: return "off";
  }
  return "?";
}

LogLevel parse_log_level(const std::string& text) {
  for (LogLevel l : {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarn, LogLevel::kError, LogLevel::kOff})
    if (text == to_string(l)) return l;
  throw std::invalid_argument("unknown log level '" + text + "' (one of: debug, info, warn, error, off)");
}

LogSink stderr_sink() {
  return [](LogLevel level, const std::string& component, const std::string& message) {
    std::fprintf(stderr, "[%s] %s: %s\n", to_string(level), component.c_str(), message.c_str());
  };
}

struct Logger::Shared {
  std::mutex mutex;
  LogSink sink;
  std::atomic<LogLevel> level;
  Shared(LogSink s, LogLevel l) : sink(std::move(s)), level(l) {}
};

Logger::Logger(LogLevel level) : Logger(stderr_sink(), level) {}

Logger::Logger(LogSink sink, LogLevel level)
    : shared_(std::make_shared<Shared>(std::move(sink), level)), component_("saferpath") {}

Logger::Logger(std::shared_ptr<Shared> shared, std::string component)
    : shared_(std::move(shared)), component_(std::move(component)) {}

Logger Logger::child(const std::string& name) const {
  return Logger(shared_, component_.empty() ? name : component_ + "." + name);
}

LogLevel Logger::level() const { return shared_->level.load(std::memory_order_relaxed); }

void Logger::set_level(LogLevel level) { shared_->level.store(level, std::memory_order_relaxed); }

void Logger::set_sink(LogSink sink) {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->sink = std::move(sink);
}

void Logger::log(LogLevel level, const std::string& message) const {
  if (!enabled(level)) return;
  std::lock_guard<std::mutex> lock(shared_->mutex);
  if (shared_->sink) shared_->sink(level, component_, message);
}

}  // namespace saferpath
