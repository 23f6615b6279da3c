#include "quiet_ipopt.h"

#include <mutex>
#include <stdexcept>

#include <coin/IpSolveStatistics.hpp>

#include "saferpath/ipopt_lock.h"

namespace saferpath::ipopt {

bool TimedTnlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
                                      Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                      Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                      Ipopt::IpoptCalculatedQuantities*) {
  if (deadline_ && std::chrono::steady_clock::now() >= *deadline_) deadline_passed_ = true;
  return !deadline_passed_;
}

Application::Application(const Setup& setup)
    : app_(new Ipopt::IpoptApplication(false)),  // false: no console journal at all
      max_solve_time_(setup.max_solve_time) {
  Ipopt::OptionsList& o = *app_->Options();
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("linear_solver", "mumps");
  o.SetStringValue("hessian_approximation", setup.exact_hessian ? "exact" : "limited-memory");
  o.SetIntegerValue("max_iter", setup.max_iterations);
  o.SetNumericValue("tol", setup.tolerance);
  if (setup.adaptive_barrier) o.SetStringValue("mu_strategy", "adaptive");
  if (setup.acceptable_tolerance > 0) o.SetNumericValue("acceptable_tol", setup.acceptable_tolerance);
  if (setup.acceptable_iterations > 0) o.SetIntegerValue("acceptable_iter", setup.acceptable_iterations);
  if (app_->Initialize("") != Ipopt::Solve_Succeeded)  // "": never read ./ipopt.opt
    throw std::runtime_error("Ipopt failed to initialise (is the MUMPS linear solver installed?)");
}

SolveResult Application::solve(TimedTnlp& problem) {
  SolveResult out;
  Ipopt::SmartPtr<Ipopt::TNLP> held(&problem);  // the caller owns `problem` through its own SmartPtr
  {
    const std::lock_guard<std::mutex> lock(ipopt_mutex());  // sequential MUMPS: one solve at a time
    problem.deadline_passed_ = false;
    problem.deadline_.reset();
    if (max_solve_time_ > 0)
      problem.deadline_ = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(max_solve_time_));
    out.status = app_->OptimizeTNLP(held);
  }
  out.time_limit = problem.deadline_passed() && out.status == Ipopt::User_Requested_Stop;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics(); Ipopt::IsValid(stats)) {
    out.iterations = stats->IterationCount();
    out.final_objective = stats->FinalObjective();
    out.has_statistics = true;
  }
  return out;
}

}  // namespace saferpath::ipopt
