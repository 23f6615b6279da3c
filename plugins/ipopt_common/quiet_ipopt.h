#pragma once
// The one Ipopt set-up of SaferPath's plugins (the `ipopt` and `scaling_nlp` refiners, the `mpc`
// tracker's Ipopt back end): a quiet application (no banner, no console journal, never reading
// ./ipopt.opt) with sequential MUMPS, each solve under the process-wide Ipopt lock
// (saferpath/ipopt_lock.h) and ended by a wall-clock limit of its own.
//
// Time limits: `max_solve_time` is wall-clock time of one solve, counted from when the lock is
// held (waiting for another solve is not solve time). Ipopt's own `max_cpu_time` is not used:
// Debian's Ipopt 3.11 counts the whole process's CPU time there (every thread's), so with
// parallel trials it fired early, and 3.11 has no wall-clock option. The limit is checked once
// per Ipopt iteration (TimedTnlp::intermediate_callback).

#include <chrono>
#include <optional>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

namespace saferpath::ipopt {

// What differs between the plugins' Ipopt problems.
struct Setup {
  int max_iterations = 100;          // Ipopt's max_iter, >= 1
  double tolerance = 1e-8;           // Ipopt's tol, > 0
  double max_solve_time = 0.0;       // s of wall-clock time per solve; 0 = no limit
  bool exact_hessian = false;        // false: the limited-memory (L-BFGS) Hessian approximation
  bool adaptive_barrier = false;     // mu_strategy adaptive (false: Ipopt's monotone default)
  double acceptable_tolerance = 0.0; // acceptable_tol; 0 = Ipopt's default
  int acceptable_iterations = 0;     // acceptable_iter; 0 = Ipopt's default
};

// A TNLP whose solve ends at the deadline Application::solve() sets: derive a problem from this
// instead of Ipopt::TNLP. When the deadline passes, Ipopt stops with User_Requested_Stop
// (finalize_solution sees USER_REQUESTED_STOP) and deadline_passed() is true.
class TimedTnlp : public Ipopt::TNLP {
 public:
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) final;
  bool deadline_passed() const { return deadline_passed_; }

 private:
  friend class Application;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  bool deadline_passed_ = false;
};

// How one solve ended.
struct SolveResult {
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  bool time_limit = false;      // max_solve_time ended it
  int iterations = 0;           // Ipopt iterations (0 when Ipopt kept no statistics)
  double final_objective = 0.0; // objective at the returned point (when `has_statistics`)
  bool has_statistics = false;

  // Solved, or stopped at Ipopt's acceptable level.
  bool converged() const {
    return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  }
  // Ended by the iteration or the time limit before converging: the last iterate exists but is
  // not an optimum.
  bool limit_reached() const { return status == Ipopt::Maximum_Iterations_Exceeded || time_limit; }
};

// An initialised Ipopt application for problems of one plugin instance.
// Thread-safety: one solve at a time per object; solves of different objects are serialised by
// the process-wide lock.
class Application {
 public:
  // Throws std::runtime_error when Ipopt cannot initialise (a broken installation: the plugin's
  // construction fails with that message).
  explicit Application(const Setup& setup);

  // Solves `problem` from its starting point under the process-wide lock, with the deadline
  // now + max_solve_time once the lock is held. `problem` must be owned by an Ipopt::SmartPtr
  // (as Ipopt requires of every TNLP: it holds references during the solve).
  SolveResult solve(TimedTnlp& problem);

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  double max_solve_time_;
};

}  // namespace saferpath::ipopt
