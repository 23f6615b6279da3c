#include "scaling_tnlp.h"

#include <cmath>

namespace saferpath::refiner {

ScalingTnlp::ScalingTnlp(ScalingProblem& problem, std::array<double, 4> bounds, std::array<double, 2> start)
    : problem_(problem), bounds_(bounds), start_(start) {}

bool ScalingTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = 2;
  m = static_cast<Ipopt::Index>(problem_.constraints());
  nnz_jac_g = 2 * m;
  nnz_h_lag = 0;  // limited-memory Hessian
  index_style = TNLP::C_STYLE;
  return true;
}

bool ScalingTnlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                  Ipopt::Number* g_l, Ipopt::Number* g_u) {
  x_l[0] = bounds_[0];
  x_u[0] = bounds_[1];
  x_l[1] = bounds_[2];
  x_u[1] = bounds_[3];
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = -1e19;  // Ipopt's "minus infinity"
    g_u[i] = problem_.limit();
  }
  return true;
}

bool ScalingTnlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                                     Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) {
  if (init_x) {
    x[0] = start_[0];
    x[1] = start_[1];
  }
  return true;
}

bool ScalingTnlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) {
  f = problem_.cost(x);
  return std::isfinite(f);
}

bool ScalingTnlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) {
  problem_.derivatives(x, grad, nullptr);
  return std::isfinite(grad[0]) && std::isfinite(grad[1]);
}

bool ScalingTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  problem_.scores(x, g);
  return true;
}

bool ScalingTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                             Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    for (Ipopt::Index i = 0; i < m; ++i)
      for (Ipopt::Index j = 0; j < 2; ++j) {
        iRow[2 * i + j] = i;
        jCol[2 * i + j] = j;
      }
    return true;
  }
  double gradient[2];
  problem_.derivatives(x, gradient, values);  // row-major m x 2: Ipopt's order above
  return true;
}

void ScalingTnlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                                    const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                                    Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  problem_.cost(x);  // the final point is a candidate like every evaluated one
}

}  // namespace saferpath::refiner
