// String conversions and small helpers of the value types (guidance, refinement, decision).
#include <cmath>
#include <sstream>

#include "saferpath/decision.h"
#include "saferpath/guidance.h"
#include "saferpath/refinement.h"

namespace saferpath {

const char* to_string(Guidance::Status status) {
  switch (status) {
    case Guidance::Status::kOk: return "ok";
    case Guidance::Status::kNoGuidance: return "no guidance";
    case Guidance::Status::kFailed: return "failed";
  }
  return "?";
}

const char* to_string(Guidance::SampleChoice choice) {
  switch (choice) {
    case Guidance::SampleChoice::kAsProposed: return "as_proposed";
    case Guidance::SampleChoice::kSafest: return "safest";
    case Guidance::SampleChoice::kSafestFeasible: return "safest_feasible";
  }
  return "?";
}

std::string Refinement::brief_report() const {
  std::ostringstream out;
  out << (feasible ? "feasible" : "infeasible") << " status=" << (status.empty() ? "-" : status)
      << " cost=" << cost << " iterations=" << iterations << " evaluations=" << evaluations
      << " params=[";
  for (std::size_t i = 0; i < parameters.size(); ++i) out << (i ? ", " : "") << parameters[i];
  out << "]";
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

const char* to_string(Decision::Action action) {
  switch (action) {
    case Decision::Action::kTrack: return "track";
    case Decision::Action::kRotate: return "rotate";
    case Decision::Action::kStop: return "stop";
  }
  return "?";
}

Decision Decision::track(Trajectory trajectory, std::string reason) {
  Decision d;
  d.action = Action::kTrack;
  d.trajectory = std::move(trajectory);
  d.reason = std::move(reason);
  return d;
}

Decision Decision::rotate(double omega, std::string reason) {
  Decision d;
  d.action = Action::kRotate;
  d.omega = omega;
  d.emergency = true;
  d.reason = std::move(reason);
  return d;
}

Decision Decision::stop(std::string reason) {
  Decision d;
  d.action = Action::kStop;
  d.reason = std::move(reason);
  return d;
}

}  // namespace saferpath
