#include "unicycle_shooting.h"

#include <cmath>

namespace saferpath::mpc {
namespace {

// Tracking error of state `x` against reference `r`: (dx, dy, wrapped dtheta).
std::array<double, 3> tracking_error(const Pose2& x, const Pose2& r) {
  return {x.x - r.x, x.y - r.y, wrap_angle(x.theta - r.theta)};
}

const std::array<double, 3>& state_weight(const MpcProblem& p, int k) {
  return k < p.horizon ? p.weights.q : p.weights.q_terminal;
}

}  // namespace

bool MpcProblem::is_consistent() const {
  const auto n = static_cast<std::size_t>(variables());
  return horizon >= 1 && dt > 0.0 && reference.size() == static_cast<std::size_t>(horizon) + 1 &&
         lower.size() == n && upper.size() == n;
}

std::vector<Pose2> rollout(const MpcProblem& problem, const double* u) {
  std::vector<Pose2> x(static_cast<std::size_t>(problem.horizon) + 1);
  x[0] = problem.initial;
  for (int k = 0; k < problem.horizon; ++k) {
    const Pose2& s = x[k];
    const double v = u[2 * k], w = u[2 * k + 1];
    x[k + 1] = {s.x + v * std::cos(s.theta) * problem.dt, s.y + v * std::sin(s.theta) * problem.dt,
                s.theta + w * problem.dt};
  }
  return x;
}

double cost_and_gradient(const MpcProblem& problem, const double* u, double* gradient) {
  const int K = problem.horizon;
  const double dt = problem.dt;
  const MpcWeights& w = problem.weights;
  const std::vector<Pose2> x = rollout(problem, u);

  double J = 0.0;
  for (int k = 0; k <= K; ++k) {
    const auto e = tracking_error(x[k], problem.reference[k]);
    const auto& q = state_weight(problem, k);
    J += q[0] * e[0] * e[0] + q[1] * e[1] * e[1] + q[2] * e[2] * e[2];
  }
  for (int k = 0; k < K; ++k) {
    for (int c = 0; c < 2; ++c) {
      const double uk = u[2 * k + c];
      const double prev = k == 0 ? problem.previous_control[c] : u[2 * (k - 1) + c];
      J += w.r[c] * uk * uk + w.r_rate[c] * (uk - prev) * (uk - prev);
    }
  }
  if (gradient == nullptr) return J;

  // Control and control-rate terms.
  for (int k = 0; k < K; ++k) {
    for (int c = 0; c < 2; ++c) {
      const double uk = u[2 * k + c];
      const double prev = k == 0 ? problem.previous_control[c] : u[2 * (k - 1) + c];
      double g = 2.0 * w.r[c] * uk + 2.0 * w.r_rate[c] * (uk - prev);
      if (k + 1 < K) g -= 2.0 * w.r_rate[c] * (u[2 * (k + 1) + c] - uk);
      gradient[2 * k + c] = g;
    }
  }
  // Adjoint recursion: lambda_k = dJ/dx_k including everything downstream of x_k.
  auto e = tracking_error(x[K], problem.reference[K]);
  double lx = 2.0 * w.q_terminal[0] * e[0], ly = 2.0 * w.q_terminal[1] * e[1], lt = 2.0 * w.q_terminal[2] * e[2];
  for (int k = K - 1; k >= 0; --k) {
    const double c = std::cos(x[k].theta), s = std::sin(x[k].theta);
    const double v = u[2 * k];
    gradient[2 * k] += (lx * c + ly * s) * dt;
    gradient[2 * k + 1] += lt * dt;
    if (k == 0) break;
    e = tracking_error(x[k], problem.reference[k]);
    const double lt_next = lt + (-lx * v * s + ly * v * c) * dt;
    lx += 2.0 * w.q[0] * e[0];
    ly += 2.0 * w.q[1] * e[1];
    lt = lt_next + 2.0 * w.q[2] * e[2];
  }
  return J;
}

std::vector<double> cost_hessian(const MpcProblem& problem, const double* u, double factor) {
  const int K = problem.horizon, n = 2 * K;
  const double dt = problem.dt, dt2 = dt * dt;
  const MpcWeights& w = problem.weights;
  const std::vector<Pose2> x = rollout(problem, u);
  std::vector<double> H(static_cast<std::size_t>(n) * n, 0.0);
  auto at = [&](int i, int j) -> double& { return H[static_cast<std::size_t>(i) * n + j]; };

  std::vector<double> jx(n), jy(n), jt(n);
  for (int k = 1; k <= K; ++k) {
    const auto& q = state_weight(problem, k);
    const auto e = tracking_error(x[k], problem.reference[k]);
    const double gx = 2.0 * q[0] * e[0], gy = 2.0 * q[1] * e[1];
    const int m = 2 * k;  // only controls before step k influence x_k
    for (int j = 0; j < k; ++j) {
      jx[2 * j] = std::cos(x[j].theta) * dt;
      jy[2 * j] = std::sin(x[j].theta) * dt;
      jt[2 * j] = 0.0;
      jx[2 * j + 1] = -dt * (x[k].y - x[j + 1].y);
      jy[2 * j + 1] = dt * (x[k].x - x[j + 1].x);
      jt[2 * j + 1] = dt;
    }
    // Gauss-Newton part 2 J^T Q J.
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        at(a, b) += 2.0 * (q[0] * jx[a] * jx[b] + q[1] * jy[a] * jy[b] + q[2] * jt[a] * jt[b]);
      }
    }
    // Second derivatives of the positions, weighted by dJ/dx_k.
    for (int j = 1; j < k; ++j) {
      const double vw = dt2 * (-gx * std::sin(x[j].theta) + gy * std::cos(x[j].theta));
      for (int i = 0; i < j; ++i) {
        at(2 * j, 2 * i + 1) += vw;
        at(2 * i + 1, 2 * j) += vw;
      }
    }
    for (int i = 0; i < k; ++i) {
      for (int l = 0; l < k; ++l) {
        const int M = i > l ? i : l;
        at(2 * i + 1, 2 * l + 1) += -dt2 * (gx * (x[k].x - x[M + 1].x) + gy * (x[k].y - x[M + 1].y));
      }
    }
  }
  for (int k = 0; k < K; ++k) {
    for (int c = 0; c < 2; ++c) {
      at(2 * k + c, 2 * k + c) += 2.0 * w.r[c] + 2.0 * w.r_rate[c] + (k + 1 < K ? 2.0 * w.r_rate[c] : 0.0);
      if (k + 1 < K) {
        at(2 * k + c, 2 * (k + 1) + c) -= 2.0 * w.r_rate[c];
        at(2 * (k + 1) + c, 2 * k + c) -= 2.0 * w.r_rate[c];
      }
    }
  }
  if (factor != 1.0) {
    for (double& h : H) h *= factor;
  }
  return H;
}

}  // namespace saferpath::mpc
