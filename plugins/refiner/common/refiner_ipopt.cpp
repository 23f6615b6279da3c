#include "refiner_ipopt.h"

#include <stdexcept>

namespace saferpath::refiner {

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_refiner_ipopt(int max_iterations, double tolerance,
                                                             double max_cpu_time) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("sb", "yes");  // no banner on stdout
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("linear_solver", "mumps");
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetIntegerValue("max_iter", max_iterations);
  if (max_cpu_time > 0) o.SetNumericValue("max_cpu_time", max_cpu_time);
  o.SetNumericValue("tol", tolerance);
  o.SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize("") != Ipopt::Solve_Succeeded)  // "": never read ./ipopt.opt
    throw std::runtime_error("Ipopt failed to initialise");
  return app;
}

}  // namespace saferpath::refiner
