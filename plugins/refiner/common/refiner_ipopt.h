#pragma once
// The Ipopt set-up shared by the Ipopt-based refiners (`ipopt`, `scaling_nlp`): a quiet
// application (no banner, no output, never reading ./ipopt.opt) with MUMPS, a limited-memory
// Hessian and the adaptive barrier update.

#include <coin/IpIpoptApplication.hpp>

namespace saferpath::refiner {

// An initialised application with `max_iterations`, convergence tolerance `tolerance` and, when
// `max_cpu_time` > 0, that CPU-time limit per solve. Throws std::runtime_error when Ipopt
// cannot initialise. Solve with the process-wide lock held (saferpath/ipopt_lock.h).
Ipopt::SmartPtr<Ipopt::IpoptApplication> make_refiner_ipopt(int max_iterations, double tolerance,
                                                             double max_cpu_time);

}  // namespace saferpath::refiner
