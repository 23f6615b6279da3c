#include "safety_nlp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace saferpath::refiner {

SafetyNlp::SafetyNlp(const Trajectory& reference, const ScoreField& field, const SafetyNlpSettings& settings,
                     std::vector<double> initial_controls)
    : reference_(reference),
      field_(field),
      settings_(settings),
      initial_(std::move(initial_controls)),
      horizon_(reference.size() - 1) {
  const TubeSpec& t = settings_.tube;
  const int lateral = std::max(1, t.lateral_points);
  const auto add = [&](std::size_t state, double s) {
    for (int j = 0; j < lateral; ++j)
      stations_.push_back({state, s, lateral == 1 ? 0.0 : t.width * (static_cast<double>(j) / (lateral - 1) - 0.5)});
  };
  // The same stations as append_tube_points(): poses >= first_pose, and interpolated stations
  // inside every segment that ends at or after first_pose.
  for (std::size_t k = 0; k <= horizon_; ++k) {
    if (k >= t.first_pose) add(k, 0.0);
    if (k < horizon_ && k + 1 >= t.first_pose)
      for (int j = 1; j <= t.interpolation; ++j) add(k, static_cast<double>(j) / (t.interpolation + 1));
  }
}

bool SafetyNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                             IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(2 * horizon_);
  m = static_cast<Ipopt::Index>(constraints());
  nnz_jac_g = n * m;  // dense: small problems, and causality zeros are cheap to keep
  nnz_h_lag = 0;      // limited-memory Hessian
  index_style = TNLP::C_STYLE;
  return true;
}

bool SafetyNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (Ipopt::Index i = 0; i < n; i += 2) {
    x_l[i] = settings_.v_min;
    x_u[i] = settings_.v_max;
    x_l[i + 1] = -settings_.w_max;
    x_u[i + 1] = settings_.w_max;
  }
  const Ipopt::Index tube_rows = static_cast<Ipopt::Index>(stations_.size());
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = -1e19;  // Ipopt's "minus infinity"
    g_u[i] = settings_.threshold - settings_.search_margin;
  }
  if (m > tube_rows) g_u[tube_rows] = -settings_.min_forward;  // -x_K <= -min_forward
  return true;
}

bool SafetyNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                                   Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) {
  if (init_x)
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = initial_[static_cast<std::size_t>(i)];
  return true;
}

void SafetyNlp::update(const Ipopt::Number* x, bool new_x) {
  if (!new_x && evaluated_) return;
  evaluated_ = true;
  const double dt = reference_.dt;
  rollout_.compute(reference_.poses[0], x, horizon_, dt);
  const std::size_t n = 2 * horizon_;
  const std::size_t m = stations_.size();
  points_.resize(m);
  scores_.resize(m);
  gradients_.resize(m);
  point_jacobian_.assign(m * n, 0.0);
  // Positions and their Jacobians, station by station.
  std::vector<double> dpx(n), dpy(n);
  // The core tube (append_tube_points): pose stations across the state's heading, interpolated
  // ones across their segment's direction (the state's heading for a degenerate segment).
  const auto across = [&](const Station& st, double& nx, double& ny, double& length) {
    const Pose2& a = rollout_.state(st.state);
    const Pose2& b = rollout_.state(std::min(st.state + 1, horizon_));
    length = std::hypot(b.x - a.x, b.y - a.y);
    if (st.s > 0 && length > 1e-12) {
      nx = -(b.y - a.y) / length;
      ny = (b.x - a.x) / length;
    } else {
      nx = -std::sin(a.theta);
      ny = std::cos(a.theta);
      length = 0.0;  // the normal follows the heading
    }
  };
  for (std::size_t i = 0; i < m; ++i) {
    const Station& st = stations_[i];
    const Pose2& a = rollout_.state(st.state);
    const Pose2& b = rollout_.state(std::min(st.state + 1, horizon_));
    double nx = 0, ny = 0, length = 0;
    across(st, nx, ny, length);
    points_[i] = {a.x + st.s * (b.x - a.x) + st.alpha * nx, a.y + st.s * (b.y - a.y) + st.alpha * ny};
  }
  field_.score_with_gradient(points_.data(), m, scores_.data(), gradients_.data());
  lookups_ += static_cast<long>(m);
  max_constraint_ = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const Station& st = stations_[i];
    const std::size_t b_index = std::min(st.state + 1, horizon_);
    const double s = st.s;
    double nx = 0, ny = 0, length = 0;
    across(st, nx, ny, length);
    const double *ax = rollout_.dx(st.state), *ay = rollout_.dy(st.state), *at = rollout_.dtheta(st.state);
    const double *bx = rollout_.dx(b_index), *by = rollout_.dy(b_index);
    double* row = &point_jacobian_[i * n];
    for (std::size_t j = 0; j < n; ++j) {
      const double ddx = bx[j] - ax[j], ddy = by[j] - ay[j];
      double dnx, dny;
      if (length > 0) {  // n = R90 d/|d|: dn = R90 (I - u u^T) dd / |d|, u = d/|d| = (ny, -nx)
        const double ux = ny, uy = -nx, along = ux * ddx + uy * ddy;
        dnx = -(ddy - uy * along) / length;
        dny = (ddx - ux * along) / length;
      } else {  // n = (-sin theta, cos theta)
        dnx = -ny * at[j];
        dny = nx * at[j];
      }
      dpx[j] = ax[j] + s * ddx + st.alpha * dnx;
      dpy[j] = ay[j] + s * ddy + st.alpha * dny;
      row[j] = gradients_[i].x * dpx[j] + gradients_[i].y * dpy[j];
    }
    max_constraint_ = std::max(max_constraint_, scores_[i]);
  }
}

bool SafetyNlp::meets_constraints() const {
  if (max_constraint_ > settings_.threshold - settings_.search_margin) return false;
  return settings_.min_forward <= 0 || rollout_.state(horizon_).x >= settings_.min_forward;
}

bool SafetyNlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) {
  update(x, new_x);
  double cost = 0.0;
  for (std::size_t k = 1; k <= horizon_; ++k) {
    const Pose2& p = rollout_.state(k);
    const Pose2& r = reference_.poses[k];
    const double dx = p.x - r.x, dy = p.y - r.y, dth = wrap_angle(p.theta - r.theta);
    cost += settings_.q_x * dx * dx + settings_.q_y * dy * dy + settings_.q_theta * dth * dth;
  }
  for (double s : scores_) cost += settings_.safety_weight * s;
  for (Ipopt::Index i = 0; i < n; ++i) cost += settings_.control_weight * x[i] * x[i];
  f = cost;
  if (std::isfinite(cost) && meets_constraints()) {  // keep the best few for verification
    const auto at = std::lower_bound(candidates_.begin(), candidates_.end(), cost,
                                     [](const SafetyNlpCandidate& c, double value) { return c.cost < value; });
    if (at - candidates_.begin() < settings_.verify_candidates)
      candidates_.insert(at, {cost, std::vector<double>(x, x + n)});
    if (static_cast<int>(candidates_.size()) > settings_.verify_candidates) candidates_.pop_back();
  }
  return std::isfinite(cost);
}

bool SafetyNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad) {
  update(x, new_x);
  const std::size_t nn = static_cast<std::size_t>(n);
  for (std::size_t j = 0; j < nn; ++j) grad[j] = 2.0 * settings_.control_weight * x[j];
  for (std::size_t k = 1; k <= horizon_; ++k) {
    const Pose2& p = rollout_.state(k);
    const Pose2& r = reference_.poses[k];
    const double gx = 2 * settings_.q_x * (p.x - r.x), gy = 2 * settings_.q_y * (p.y - r.y);
    const double gt = 2 * settings_.q_theta * wrap_angle(p.theta - r.theta);
    const double *jx = rollout_.dx(k), *jy = rollout_.dy(k), *jt = rollout_.dtheta(k);
    for (std::size_t j = 0; j < nn; ++j) grad[j] += gx * jx[j] + gy * jy[j] + gt * jt[j];
  }
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const double* row = &point_jacobian_[i * nn];
    for (std::size_t j = 0; j < nn; ++j) grad[j] += settings_.safety_weight * row[j];
  }
  return true;
}

bool SafetyNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) {
  update(x, new_x);
  const Ipopt::Index tube_rows = static_cast<Ipopt::Index>(stations_.size());
  for (Ipopt::Index i = 0; i < tube_rows; ++i) g[i] = scores_[static_cast<std::size_t>(i)];
  if (m > tube_rows) g[tube_rows] = -rollout_.state(horizon_).x;
  return true;
}

bool SafetyNlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index,
                           Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    Ipopt::Index e = 0;
    for (Ipopt::Index i = 0; i < m; ++i)
      for (Ipopt::Index j = 0; j < n; ++j, ++e) {
        iRow[e] = i;
        jCol[e] = j;
      }
    return true;
  }
  update(x, new_x);
  std::copy(point_jacobian_.begin(), point_jacobian_.end(), values);
  if (static_cast<std::size_t>(m) > stations_.size()) {  // the forward-reach row: -d x_K / d u
    const double* dx = rollout_.dx(horizon_);
    for (Ipopt::Index j = 0; j < n; ++j) values[stations_.size() * static_cast<std::size_t>(n) + j] = -dx[j];
  }
  return true;
}

void SafetyNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                                  const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                                  Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  solution_.assign(x, x + n);
  update(x, true);
}

}  // namespace saferpath::refiner
