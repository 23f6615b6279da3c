// NLopt SLSQP back end of the MPC (single shooting, analytic gradient, box bounds).
#include <nlopt.h>

#include <algorithm>
#include <cmath>


#include "mpc_solver.h"

namespace saferpath::mpc {
namespace {

// The optimiser works on z = S u with S = diag(sqrt(H_ii)) from the Hessian at the initial
// guess, so that SLSQP's identity start for its quasi-Newton matrix is well scaled (box bounds
// stay box bounds).
struct Evaluation {
  const MpcProblem* problem = nullptr;
  std::vector<double> scale;  // S
  std::vector<double> u;      // scratch: u = z / S
  int count = 0;
};

double objective(unsigned n, const double* z, double* gradient, void* data) {
  auto* e = static_cast<Evaluation*>(data);
  ++e->count;
  for (unsigned i = 0; i < n; ++i) e->u[i] = z[i] / e->scale[i];
  const double J = cost_and_gradient(*e->problem, e->u.data(), gradient);
  if (gradient != nullptr) {
    for (unsigned i = 0; i < n; ++i) gradient[i] /= e->scale[i];
  }
  return J;
}

const char* result_text(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol reached";
    case NLOPT_XTOL_REACHED: return "xtol reached";
    case NLOPT_MAXEVAL_REACHED: return "iteration limit";
    case NLOPT_MAXTIME_REACHED: return "time limit";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FAILURE: return "generic failure";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_FORCED_STOP: return "forced stop";
    default: return "unknown result";
  }
}

class SlsqpSolver final : public MpcSolver {
 public:
  explicit SlsqpSolver(const SolverLimits& limits) : limits_(limits) {}
  ~SlsqpSolver() override {
    if (opt_ != nullptr) nlopt_destroy(opt_);
  }
  SlsqpSolver(const SlsqpSolver&) = delete;
  SlsqpSolver& operator=(const SlsqpSolver&) = delete;

  SolveReport solve(const MpcProblem& problem, std::vector<double>& u) override {
    SolveReport report;
    report.backend = "slsqp";
    const auto n = static_cast<unsigned>(problem.variables());
    if (!ensure_optimizer(n)) {
      report.message = "nlopt_create failed";
      return report;
    }
    Evaluation eval{&problem, std::vector<double>(n, 1.0), std::vector<double>(n), 0};
    const std::vector<double> H = cost_hessian(problem, u.data());
    std::vector<double> lower(n), upper(n), z(n);
    for (unsigned i = 0; i < n; ++i) {
      const double h = H[static_cast<std::size_t>(i) * n + i];
      eval.scale[i] = std::isfinite(h) && h > 1e-6 ? std::sqrt(h) : 1.0;
      lower[i] = problem.lower[i] * eval.scale[i];
      upper[i] = problem.upper[i] * eval.scale[i];
      z[i] = u[i] * eval.scale[i];
    }
    nlopt_set_lower_bounds(opt_, lower.data());
    nlopt_set_upper_bounds(opt_, upper.data());
    nlopt_set_min_objective(opt_, &objective, &eval);
    double cost = 0.0;
    const nlopt_result r = nlopt_optimize(opt_, z.data(), &cost);
    for (unsigned i = 0; i < n; ++i) u[i] = std::clamp(z[i] / eval.scale[i], problem.lower[i], problem.upper[i]);
    report.message = result_text(r);
    report.iterations = eval.count;
    report.cost = cost;
    if (r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED || r == NLOPT_ROUNDOFF_LIMITED) {
      report.outcome = SolveOutcome::kLimitReached;
    } else if (r > 0) {
      report.outcome = SolveOutcome::kConverged;
    } else {
      report.outcome = SolveOutcome::kFailed;
    }
    return report;
  }

 private:
  bool ensure_optimizer(unsigned n) {
    if (opt_ != nullptr && nlopt_get_dimension(opt_) == n) return true;
    if (opt_ != nullptr) nlopt_destroy(opt_);
    opt_ = nlopt_create(NLOPT_LD_SLSQP, n);
    if (opt_ == nullptr) return false;
    nlopt_set_maxeval(opt_, limits_.max_iterations);
    if (limits_.max_solve_time > 0) nlopt_set_maxtime(opt_, limits_.max_solve_time);
    nlopt_set_ftol_rel(opt_, limits_.tolerance);
    return true;
  }

  SolverLimits limits_;
  nlopt_opt opt_ = nullptr;
};

}  // namespace

std::unique_ptr<MpcSolver> make_slsqp_solver(const SolverLimits& limits) {
  return std::make_unique<SlsqpSolver>(limits);
}

}  // namespace saferpath::mpc
