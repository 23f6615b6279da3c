#pragma once
// Routes OMPL's log output (process-wide in OMPL) into saferpath Loggers: while an
// OmplLogScope lives on a thread, OMPL messages emitted on that thread go to its logger
// (OMPL Info/Debug as debug, Warn as warn, Error as error); messages from other threads,
// or with no scope, are dropped. Nothing is ever written to stdout.

#include "saferpath/logger.h"

namespace saferpath::route {

// Installs the router on first use (thread-safe) and makes `logger` the current thread's
// destination until destruction. Scopes nest (the previous destination is restored).
// `logger` must outlive the scope.
class OmplLogScope {
 public:
  explicit OmplLogScope(const Logger& logger);
  ~OmplLogScope();
  OmplLogScope(const OmplLogScope&) = delete;
  OmplLogScope& operator=(const OmplLogScope&) = delete;

 private:
  const Logger* previous_;
};

}  // namespace saferpath::route
