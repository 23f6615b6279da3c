#pragma once
// The interface every MPC back end implements, and what a solve reports.

#include <memory>
#include <string>
#include <vector>

#include "unicycle_shooting.h"

namespace saferpath::mpc {

// Limits shared by every back end.
struct SolverLimits {
  int max_iterations = 100;     // >= 1
  double max_time = 0.05;       // s of solver time, >= 0 (0 = no time limit)
  double tolerance = 1e-6;      // relative tolerance on the cost (NLopt) / NLP error (Ipopt), > 0
};

// How a solve ended.
enum class SolveOutcome {
  kConverged,     // the solver's convergence test passed
  kLimitReached,  // stopped by the iteration or time limit; `u` is the last (bounded) iterate
  kFailed,        // the solver reported an error; `u` must not be used
};

// What a back end reports.
struct SolveReport {
  SolveOutcome outcome = SolveOutcome::kFailed;
  std::string backend;   // "slsqp", "ipopt-exact", "ipopt-lbfgs"
  std::string message;   // the solver's own status text
  int iterations = 0;    // iterations (Ipopt) or cost evaluations (NLopt)
  double cost = 0.0;     // J at the returned u
};

// Minimises cost_and_gradient() of a problem within its bounds.
// Thread-safety: one thread at a time per object (back ends keep solver state).
class MpcSolver {
 public:
  virtual ~MpcSolver() = default;
  // In: a consistent `problem`; `u` (2K values) the initial guess, inside the bounds.
  // Out: `u` replaced by the solution (or the last iterate); the report says which.
  // Errors: does not throw for solver failures (reported as kFailed); may throw std::bad_alloc.
  virtual SolveReport solve(const MpcProblem& problem, std::vector<double>& u) = 0;
};

// NLopt SLSQP with the analytic gradient.
std::unique_ptr<MpcSolver> make_slsqp_solver(const SolverLimits& limits);

// Ipopt (MUMPS, banner off, no ipopt.opt read) with the analytic gradient and either the exact
// Hessian (`exact_hessian` true) or its limited-memory quasi-Newton approximation.
std::unique_ptr<MpcSolver> make_ipopt_solver(const SolverLimits& limits, bool exact_hessian);

}  // namespace saferpath::mpc
