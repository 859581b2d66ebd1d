// Internal to //steering:ipopt_collocation: the Hermite-Simpson
// transcription (decision-vector layout, constraints, exact sparse
// derivatives) and the Ipopt TNLP adapter. Include only from
// ipopt_collocation.cc and its tests; the public header never sees Ipopt.
//
// Layout (see ipopt_collocation.h): with stride S = 2n + m,
//   x_k  at k S            (k = 0..N)
//   u_k  at k S + n        (k = 0..N)
//   xm_k at k S + n + m    (k = 0..N-1)
//   tf   at N S + n + m    (the last variable)
// so the variables of interval k, [x_k, u_k, xm_k, x_{k+1}, u_{k+1}], are
// the contiguous range [k S, k S + 3n + 2m), plus tf. Constraints of
// interval k: rows [2kn, 2kn + n) midpoint, [2kn + n, 2(k+1)n) defect.
// Path constraints follow, from row 2nN: for each constraint (in the
// problem's order), for each collocation point where it is imposed (in
// time order), its num_rows() rows.
#ifndef KINOPLAN_STEERING_IPOPT_COLLOCATION_INTERNAL_H_
#define KINOPLAN_STEERING_IPOPT_COLLOCATION_INTERNAL_H_

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <coin/IpTNLP.hpp>

#include "dynamics/running_cost.h"
#include "dynamics/system.h"
#include "steering/ipopt_collocation.h"

namespace kinoplan::internal {

class HermiteSimpsonTranscription {
 public:
  // With `exact_hessian` the system must have second derivatives (else
  // HessianValues must not be called). All references, and the path
  // constraints, must outlive the transcription.
  HermiteSimpsonTranscription(const System& system, const RunningCost& cost, int intervals,
                              bool exact_hessian,
                              std::vector<const PathConstraint*> path_constraints = {});

  int n() const { return n_; }
  int m() const { return m_; }
  int intervals() const { return N_; }
  int num_variables() const { return N_ * stride_ + n_ + m_ + 1; }
  int num_constraints() const { return 2 * n_ * N_ + path_rows_; }
  int num_path_rows() const { return path_rows_; }
  int num_points() const { return 2 * N_ + 1; }
  int x_index(int k) const { return k * stride_; }
  int u_index(int k) const { return k * stride_ + n_; }
  int xm_index(int k) const { return k * stride_ + n_ + m_; }
  int tf_index() const { return N_ * stride_ + n_ + m_; }

  double Objective(const double* z) const;
  void ObjectiveGradient(const double* z, double* grad) const;
  void Constraints(const double* z, double* c) const;

  int jacobian_nonzeros() const { return static_cast<int>(jac_rows_.size()); }
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  void JacobianValues(const double* z, double* values) const;

  // Lower triangle (row >= col) of the Lagrangian's Hessian,
  // sigma * d2J + sum_i lambda_i d2c_i.
  int hessian_nonzeros() const { return static_cast<int>(hess_rows_.size()); }
  const std::vector<int>& hessian_rows() const { return hess_rows_; }
  const std::vector<int>& hessian_cols() const { return hess_cols_; }
  void HessianValues(const double* z, double sigma, const double* lambda,
                     double* values) const;

  // Constraint bounds: 0 for the dynamics rows, the path constraints' own.
  void ConstraintBounds(double* lower, double* upper) const;

  // Variable bounds of `problem` (fixed x_0, fixed terminal components,
  // the system's bounds elsewhere, tf in [tf_min, tf_max]); +-inf as +-1e20.
  // Finite state bounds of x_1..x_N and the midpoints are tightened by
  // `state_margin` (>= 0; the back-off against excursions between samples).
  void VariableBounds(const CollocationProblem& problem, double tf_min, double tf_max,
                      double state_margin, double* lower, double* upper) const;
  // The decision vector of a guess (midpoint states = the guess's, or the
  // knot averages when it has none).
  void Pack(const CollocationGuess& guess, double* z) const;
  // The inverse: knot states, controls, midpoint states and tf of z.
  CollocationGuess ToGuess(const double* z, std::string name) const;

 private:
  // Local variables of interval k: [x_k, u_k, xm_k, x_{k+1}, u_{k+1}, tf],
  // L = 3n + 2m + 1; their global index.
  int Global(int k, int local) const {
    return local == local_size_ - 1 ? tf_index() : k * stride_ + local;
  }
  void Unpack(const double* z, int k, StateVector* xk, ControlVector* uk, StateVector* xm,
              StateVector* xk1, ControlVector* uk1) const;

  // One path constraint imposed at one point: its first row, and for each of
  // its variables the (global column, factor) pairs the variable expands to
  // (a midpoint's control is the average of two knot controls).
  struct PathBlock {
    const PathConstraint* constraint;
    int point, row;
    std::vector<std::vector<std::pair<int, double>>> columns;  // per variable
    int jac_begin;                 // its first Jacobian entry
    std::vector<int> hess_slots;   // per (a, ea, b, eb) with col(a) >= col(b), in loop order
  };
  // The point's (x, u) values of the block's variables.
  void Gather(const double* z, const PathBlock& block, double* v) const;

  const System& system_;
  const RunningCost& cost_;
  bool exact_hessian_;
  int n_, m_, N_, stride_, local_size_;
  std::vector<PathBlock> blocks_;
  int path_rows_ = 0;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
  // hess_slot_[k * L * L + a * L + b] (a >= b): the value slot of local (a, b).
  std::vector<int> hess_slot_;
};

// The Ipopt view of one problem from one starting point.
class CollocationNlp final : public Ipopt::TNLP {
 public:
  // `stop` (may be empty) is polled once per Ipopt iteration; when it
  // returns true the solve ends with User_Requested_Stop.
  explicit CollocationNlp(const HermiteSimpsonTranscription& tr,
                          std::function<bool()> stop = {});
  // The next solve's variable bounds and starting point (Ipopt's
  // ReOptimizeTNLP needs the same TNLP object for every solve).
  void Reset(const std::vector<double>& lower, const std::vector<double>& upper,
             const std::vector<double>& start);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                       Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                             Ipopt::Number obj_value, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du,
                             Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const std::vector<double>& solution() const { return solution_; }
  double objective() const { return objective_; }

 private:
  const HermiteSimpsonTranscription& tr_;
  std::function<bool()> stop_;
  std::vector<double> lower_, upper_, start_, g_lower_, g_upper_;
  std::vector<double> solution_;
  double objective_ = 0.0;
};

// "Solve_Succeeded", "Maximum_Iterations_Exceeded", ...
std::string IpoptStatusName(int application_return_status);

}  // namespace kinoplan::internal

#endif  // KINOPLAN_STEERING_IPOPT_COLLOCATION_INTERNAL_H_
