#include "ompl_log_router.h"

#include <ompl/util/Console.h>

namespace saferpath::route {
namespace {

thread_local const Logger* current_logger = nullptr;

class RoutingHandler final : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override {
    const Logger* logger = current_logger;
    if (logger == nullptr) return;
    switch (level) {
      case ompl::msg::LOG_ERROR: logger->error("OMPL: ", text); break;
      case ompl::msg::LOG_WARN: logger->warn("OMPL: ", text); break;
      default: logger->debug("OMPL: ", text); break;
    }
  }
};

// Installed once per load of this plugin library; uninstalled (OMPL then prints nothing) when
// the library is unloaded, so OMPL never keeps a pointer into unloaded code.
struct Installation {
  RoutingHandler handler;
  Installation() {
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
  }
  ~Installation() {
    if (ompl::msg::getOutputHandler() == &handler) ompl::msg::noOutputHandler();
  }
};

void install_once() { static Installation installation; }

}  // namespace

OmplLogScope::OmplLogScope(const Logger& logger) : previous_(current_logger) {
  install_once();
  current_logger = &logger;
}

OmplLogScope::~OmplLogScope() { current_logger = previous_; }

}  // namespace saferpath::route
