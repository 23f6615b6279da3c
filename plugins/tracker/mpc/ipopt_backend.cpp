// Ipopt back end of the MPC: the same single-shooting problem with the analytic gradient and
// either the exact Hessian or limited-memory BFGS, set up and solved as every Ipopt problem of
// SaferPath's plugins is (quiet_ipopt.h).
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "mpc_solver.h"
#include "quiet_ipopt.h"

namespace saferpath::mpc {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The MPC problem seen through Ipopt's TNLP interface (no general constraints).
class ShootingNlp final : public ipopt::TimedTnlp {
 public:
  ShootingNlp(const MpcProblem& problem, const std::vector<double>& guess) : problem_(problem), guess_(guess) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = problem_.variables();
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    std::copy(problem_.lower.begin(), problem_.lower.begin() + n, x_l);
    std::copy(problem_.upper.begin(), problem_.upper.begin() + n, x_u);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    std::copy(guess_.begin(), guess_.begin() + n, x);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& value) override {
    value = cost_and_gradient(problem_, x, nullptr);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* gradient) override {
    cost_and_gradient(problem_, x, gradient);
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    Index e = 0;
    if (values == nullptr) {
      for (Index i = 0; i < n; ++i) {
        for (Index j = 0; j <= i; ++j, ++e) {
          rows[e] = i;
          cols[e] = j;
        }
      }
      return true;
    }
    const std::vector<double> H = cost_hessian(problem_, x, obj_factor);
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++e) values[e] = H[static_cast<std::size_t>(i) * n + j];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    finalized_ = true;
    status_ = status;
    cost_ = obj_value;
    solution_.assign(x, x + n);
  }

  bool finalized() const { return finalized_; }
  Ipopt::SolverReturn status() const { return status_; }
  double cost() const { return cost_; }
  const std::vector<double>& solution() const { return solution_; }

 private:
  const MpcProblem& problem_;
  const std::vector<double>& guess_;
  bool finalized_ = false;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  double cost_ = 0.0;
  std::vector<double> solution_;
};

const char* status_text(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "success";
    case Ipopt::MAXITER_EXCEEDED: return "iteration limit";
    case Ipopt::CPUTIME_EXCEEDED: return "time limit";
    case Ipopt::STOP_AT_TINY_STEP: return "tiny step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "acceptable point";
    case Ipopt::LOCAL_INFEASIBILITY: return "local infeasibility";
    case Ipopt::USER_REQUESTED_STOP: return "user requested stop";
    case Ipopt::FEASIBLE_POINT_FOUND: return "feasible point found";
    case Ipopt::DIVERGING_ITERATES: return "diverging iterates";
    case Ipopt::RESTORATION_FAILURE: return "restoration failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "error in step computation";
    case Ipopt::INVALID_NUMBER_DETECTED: return "invalid number detected";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "too few degrees of freedom";
    case Ipopt::INVALID_OPTION: return "invalid option";
    case Ipopt::OUT_OF_MEMORY: return "out of memory";
    case Ipopt::INTERNAL_ERROR: return "internal error";
    default: return "unassigned";
  }
}

SolveOutcome outcome_of(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return SolveOutcome::kConverged;
    case Ipopt::MAXITER_EXCEEDED:
    case Ipopt::CPUTIME_EXCEEDED:
    case Ipopt::STOP_AT_TINY_STEP: return SolveOutcome::kLimitReached;
    default: return SolveOutcome::kFailed;
  }
}

class IpoptSolver final : public MpcSolver {
 public:
  IpoptSolver(const SolverLimits& limits, bool exact_hessian)
      : app_(setup_of(limits, exact_hessian)), name_(exact_hessian ? "ipopt-exact" : "ipopt-lbfgs") {}

  SolveReport solve(const MpcProblem& problem, std::vector<double>& u) override {
    SolveReport report;
    report.backend = name_;
    Ipopt::SmartPtr<ShootingNlp> nlp = new ShootingNlp(problem, u);
    const ipopt::SolveResult result = app_.solve(*nlp);
    if (!nlp->finalized() || nlp->solution().size() != u.size()) {
      report.message = "Ipopt returned status " + std::to_string(static_cast<int>(result.status)) + " without a solution";
      return report;
    }
    report.message = result.time_limit ? "time limit" : status_text(nlp->status());
    report.outcome = result.time_limit ? SolveOutcome::kLimitReached : outcome_of(nlp->status());
    report.cost = nlp->cost();
    report.iterations = result.iterations;
    if (report.outcome != SolveOutcome::kFailed) u = nlp->solution();
    return report;
  }

 private:
  static ipopt::Setup setup_of(const SolverLimits& limits, bool exact_hessian) {
    ipopt::Setup setup;
    setup.max_iterations = limits.max_iterations;
    setup.tolerance = limits.tolerance;
    setup.max_solve_time = limits.max_solve_time;
    setup.exact_hessian = exact_hessian;
    return setup;
  }

  ipopt::Application app_;
  std::string name_;
};

}  // namespace

std::unique_ptr<MpcSolver> make_ipopt_solver(const SolverLimits& limits, bool exact_hessian) {
  return std::make_unique<IpoptSolver>(limits, exact_hessian);
}

}  // namespace saferpath::mpc
