#pragma once
// The interface every MPC back end implements, and what a solve reports.

#include <memory>
#include <string>
#include <vector>

#include "unicycle_shooting.h"

namespace saferpath::mpc {

// Limits shared by every back end (from the tracker's schema: no defaults here).
struct SolverLimits {
  int max_iterations{};         // >= 1
  double max_solve_time{};      // s of wall-clock time per solve, >= 0 (0 = no limit)
  double tolerance{};           // relative tolerance on the cost (NLopt) / NLP error (Ipopt), > 0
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

// Ipopt (quiet_ipopt.h: MUMPS, silent, no ipopt.opt read, the wall-clock limit per solve) with
// the analytic gradient and either the exact Hessian (`exact_hessian` true) or its
// limited-memory quasi-Newton approximation. Throws std::runtime_error when Ipopt cannot
// initialise (the tracker's construction fails with it).
std::unique_ptr<MpcSolver> make_ipopt_solver(const SolverLimits& limits, bool exact_hessian);

}  // namespace saferpath::mpc
