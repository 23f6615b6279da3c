#pragma once
// The "all constraints in the MPC" problem of the paper's ablation, as an Ipopt TNLP over the
// unicycle controls of the horizon:
//
//   min_u  sum_{k=1..K} |x_k - r_k|^2_Q (heading error wrapped) + lambda_s sum_p S(p) + r |u|^2
//   s.t.   S(p) <= delta - margin for every tube point p of the rolled-out states, u in bounds
//          [x_K >= min_forward, when set]
//
// The tube points are the core tube's (append_tube_points): pose stations across the state's
// heading, interpolated stations across their segment's direction.
//
// with exact first derivatives (the field's score_with_gradient: exact for bilinear
// interpolation) and Ipopt's limited-memory Hessian.

#include "quiet_ipopt.h"

#include <vector>

#include "control_rollout.h"
#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"
#include "saferpath/tube.h"

namespace saferpath::refiner {

// The NLP's settings. No defaults here: the ipopt refiner's schema holds them
// (ipopt_parameters.h; ipopt_defaults() gives them); a value-initialised struct is all zeros.
struct SafetyNlpSettings {
  double q_x{}, q_y{}, q_theta{};
  double safety_weight{};
  double control_weight{};
  double threshold{};           // δ: what the independent check demands
  double search_margin{};       // the NLP's constraints demand S(p) <= δ - margin
  double min_forward{};         // > 0: one more constraint, the last state's x >= min_forward (robot frame)
  TubeSpec tube;
  double v_min{}, v_max{}, w_max{};  // the robot's limits
  int verify_candidates{};      // best evaluated points that met every constraint, kept for verification
};

// A point the solver evaluated that met every constraint of the NLP.
struct SafetyNlpCandidate {
  double cost = 0.0;
  std::vector<double> controls;
};

class SafetyNlp : public ipopt::TimedTnlp {
 public:
  // `reference` poses 1..K are the targets of states 1..K; state 0 is `start`.
  SafetyNlp(const Trajectory& reference, const ScoreField& field, const SafetyNlpSettings& settings,
            std::vector<double> initial_controls);

  // After a solve: the best controls Ipopt returned, and the largest tube score there.
  const std::vector<double>& solution() const { return solution_; }
  double max_constraint() const { return max_constraint_; }
  std::size_t constraints() const { return stations_.size() + (settings_.min_forward > 0 ? 1 : 0); }
  // The lowest-cost points evaluated during the solve that met every constraint (tube scores
  // <= δ - margin and the forward reach), best first, at most verify_candidates.
  const std::vector<SafetyNlpCandidate>& feasible_candidates() const { return candidates_; }
  long lookups() const { return lookups_; }

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  struct Station {
    std::size_t state;  // the segment's start state (or the state itself when s == 0)
    double s;           // 0 at the state, in (0, 1) inside segment state -> state + 1
    double alpha;       // lateral offset along the normal
  };
  void update(const Ipopt::Number* x, bool new_x);

  const Trajectory& reference_;
  const ScoreField& field_;
  SafetyNlpSettings settings_;
  std::vector<double> initial_;
  std::vector<Station> stations_;
  std::size_t horizon_;
  ControlRollout rollout_;
  std::vector<Point2> points_;
  std::vector<double> scores_;
  std::vector<Point2> gradients_;
  std::vector<double> point_jacobian_;  // d g_i / d u, row-major (m x n)
  std::vector<double> solution_;
  double max_constraint_ = 0.0;
  long lookups_ = 0;
  bool evaluated_ = false;
  std::vector<SafetyNlpCandidate> candidates_;
  // True when the rolled-out state of the last update() meets every constraint.
  bool meets_constraints() const;
};

}  // namespace saferpath::refiner
