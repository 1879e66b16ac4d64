#pragma once
// The incremental MAP solver of the keyframe map (DESIGN.md section 5): iSAM2's behaviour that
// this system relies on, on an assembled block-sparse system and a sparse Cholesky.
//
// Model. Every variable v has a linearisation point θ_v and an offset Δ_v in its tangent space; the
// estimate is θ_v ⊕ Δ_v. Every factor caches its linear model (graph/linear_factor.h) at the θ of
// its keys, so that the whole cost is modelled in the Δ coordinates as
//
//     F(Δ) ≈ Σ_f e_f + g_fᵀ Δ_f + ½ Δ_fᵀ H_f Δ_f,   gradient G = g + H Δ,   Hessian H.
//
// An iteration solves (H + λ·diag H) s = −G (λ = 0 for Gauss–Newton) and moves Δ ← Δ + s. All
// factors on a variable share its θ, so their models live in one tangent space and the assembled
// model is consistent; the approximation is that a cached model is the quadratic about θ rather
// than about the current estimate (the error is second order in Δ, and Δ is kept below a threshold).
//
// Fluid relinearisation. Before each iteration, every variable whose ‖Δ_v‖ exceeds its threshold
// (GraphOptions::relinearize_threshold_*) is moved: θ_v ← θ_v ⊕ Δ_v, Δ_v ← 0, and only the factors
// touching such variables (and new factors) are linearised again; the others keep their cached
// model. With thresholds 0 every moved variable is relinearised and the solver is batch LM / GN.
//
// Step acceptance (Levenberg–Marquardt). The error of a candidate Δ' is the same hybrid: a factor
// with a key that Δ' would move past its threshold is evaluated exactly (Factor::error), the others
// by their cached model. So the cost of evaluating a step grows with what moved, as relinearisation
// does, and a step that relinearises nothing costs no factor evaluation at all. The gain ratio
// (actual / predicted decrease, predicted by the undamped model) accepts or rejects the step and
// adapts λ (Nielsen's rule). λ carries over from one call to the next while the problem stays the
// same (no factor or variable added or removed): a call that starts again from the initial λ would
// try the very step the last one rejected. (Using the trial's new linearisation as its error and keeping it when
// the step is accepted, to save the evaluation, was measured slower on generated scenes, where
// rejected steps then cost full linearisations, and less accurate on the real clip.)
//
// Because no key of a cached model is past its threshold right after relinearisation, the error at
// the current Δ is the assembled quadratic e + gᵀΔ + ½ΔᵀHΔ, and the candidate's is that minus the
// predicted decrease, corrected only for the factors evaluated exactly: no pass over all factors.
//
// Threads. Relinearisation and the exact evaluation of a step run over the factors in parallel
// (GraphOptions::threads; factors are immutable), and their results are summed in factor order.
//
// Structure. New variables or factors rebuild the block pattern, the block elimination order
// (graph/ordering.h) and the symbolic factorisation; iterations on an unchanged structure reuse them
// and refactorise numerically only, and Gauss–Newton reuses the factorisation itself while no factor
// was relinearised. Removing factors keeps the pattern (a superset stays valid). The assembled H and
// g are kept in step with the cached models: a relinearised or removed factor's old model is
// subtracted and the new one added, and a new pattern takes the old values block by block, so an
// update pays for the factors that changed rather than for all of them (a full reassembly bounds
// round-off once as many models were subtracted as there are factors).
//
// Not thread-safe: one thread owns a solver.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "graph/block_hessian.h"
#include "graph/factor.h"
#include "graph/graph_options.h"
#include "graph/sparse_cholesky.h"
#include "graph/values.h"

namespace df {

/// Identifies a factor inside one solver; ids are never reused. 0 means none.
using FactorId = std::uint64_t;

/// Where the time of one update() or optimize() went [ms, wall clock].
struct UpdateTiming {
  double structure = 0;  ///< ordering, pattern, symbolic factorisation
  double linearize = 0;  ///< Factor::linearize of new and relinearised factors
  double assemble = 0;   ///< H and g from the linear models
  double factorize = 0;  ///< numeric Cholesky
  double solve = 0;      ///< triangular solves and the model's predicted decrease
  double evaluate = 0;   ///< errors of candidate steps
};

/// What one update() or optimize() did.
struct UpdateStats {
  std::vector<FactorId> new_factor_ids;     ///< ids of the added factors, in the order given
  int iterations = 0;                       ///< linear solves (accepted and rejected steps)
  int rejected_steps = 0;                   ///< Levenberg–Marquardt steps that raised the error
  std::vector<int> relinearized_per_iteration;  ///< factors linearised before each iteration
  int factors_relinearized = 0;             ///< their sum
  int variables_relinearized = 0;           ///< variables whose θ moved
  double error_before = 0;                  ///< error at the start (after adding the new factors)
  double error_after = 0;                   ///< error at the end
  bool converged = false;                   ///< a tolerance was met (not just the iteration cap)
  bool failed = false;                      ///< no step could be taken (system not positive definite)
  bool structure_changed = false;           ///< the pattern and symbolic factorisation were rebuilt
  UpdateTiming timing;
};

class IncrementalSolver {
 public:
  explicit IncrementalSolver(const GraphOptions& options = {});
  ~IncrementalSolver();
  IncrementalSolver(const IncrementalSolver&) = delete;
  IncrementalSolver& operator=(const IncrementalSolver&) = delete;

  /// Removes `remove_factors`, adds `new_values` (new keys only) and `new_factors` (whose keys must
  /// all be variables after this call), then runs up to max_iterations_per_update iterations.
  /// Throws std::invalid_argument, with the graph unchanged, on an unknown or repeated factor id, an
  /// existing variable, or a factor on an unknown variable.
  UpdateStats update(const std::vector<std::shared_ptr<const Factor>>& new_factors, const Values& new_values = {},
                     const std::vector<FactorId>& remove_factors = {});
  /// As update() without removals and without any iteration: the variables keep exactly the
  /// values given (e.g. a map read back from a file). Same checks and exceptions as update().
  UpdateStats insert(const std::vector<std::shared_ptr<const Factor>>& new_factors, const Values& new_values);
  /// More iterations on the current graph.
  UpdateStats optimize(int max_iterations);

  /// Marginalises `keys` out: the factors touching them become one LinearPriorFactor on their other
  /// variables (the Schur complement of the current linear model, about the neighbours' current
  /// linearisation points), and the variables and those factors are removed. Returns the prior's id,
  /// 0 when the removed variables had no neighbours. Meant for leaves such as one-way frames, whose
  /// prior is small; any set works.
  FactorId marginalize(const std::vector<Key>& keys);

  /// The marginal covariance of one variable in its tangent space at the linearisation point θ
  /// (units of the tangent: m, rad, code units), from the factorised information matrix: only the
  /// variable's columns of H⁻¹ are solved for. For the covariance at the current estimate rather than
  /// θ, run with small relinearisation thresholds (Δ is then small).
  Eigen::MatrixXd marginal_covariance(Key key);
  /// The joint covariance of a few variables, rows and columns stacked in the order of `keys`.
  Eigen::MatrixXd joint_marginal_covariance(const std::vector<Key>& keys);

  /// θ ⊕ Δ of every variable.
  Values estimate() const;
  Values::Variable estimate(Key key) const;
  SE3d pose(Key key) const;
  Eigen::VectorXd vector(Key key) const;
  /// θ, the points the cached linear models are about.
  const Values& linearization_point() const { return theta_; }

  /// The solver's error at the current estimate (the hybrid of exact and cached models above).
  double error();
  /// The exact error of every factor at the current estimate (evaluates every factor).
  double nonlinear_error() const;
  /// Relinearises every factor at the current estimate (θ ← θ ⊕ Δ, Δ ← 0 for all variables).
  void relinearize_all();

  bool contains(Key key) const { return vars_.count(key) != 0; }
  std::size_t num_variables() const { return vars_.size(); }
  std::size_t num_factors() const { return factors_.size(); }
  std::vector<FactorId> factor_ids() const;
  const Factor& factor(FactorId id) const;
  /// Ids of the factors touching `key`.
  std::vector<FactorId> factors_of(Key key) const;
  const GraphOptions& options() const { return options_; }

 private:
  struct Variable {
    int dim = 0;
    double threshold = 0;
    Eigen::VectorXd delta;
    std::vector<FactorId> factors;
    int block = -1;
    int index = -1;  ///< scratch for rebuild_structure
  };
  struct Slot {
    std::shared_ptr<const Factor> factor;
    LinearFactor linear;
    bool linearized = false;
    bool stale = false;
    bool assembled = false;  ///< `linear` is part of the assembled H and g
    std::vector<Variable*> vars;  ///< the keys' variables (std::map nodes do not move)
    std::vector<int> blocks;
    std::vector<BlockHessian::Scatter> plan;
  };

  void add_values(const Values& values);
  /// update()'s checks and changes, without iterating.
  UpdateStats apply_changes(const std::vector<std::shared_ptr<const Factor>>& new_factors, const Values& new_values,
                            const std::vector<FactorId>& remove_factors);
  FactorId add_factor(std::shared_ptr<const Factor> factor);
  void remove_factor(FactorId id);
  void rebuild_structure();
  /// Moves θ of the variables past their threshold, relinearises stale and new factors; returns
  /// (factors relinearised, variables moved).
  std::pair<int, int> relinearize(bool all = false);
  void assemble();
  /// Adds (sign 1) or takes out (−1) a slot's model from the assembled system.
  void accumulate(Slot& slot, double sign);
  /// Linearises a slot at θ, keeping the assembled system in step.
  void linearize_slot(Slot& slot);
  /// The same for several slots, linearised in parallel (GraphOptions::threads).
  void linearize_slots(const std::vector<Slot*>& slots);
  bool factorize_undamped();
  Eigen::VectorXd stacked_delta() const;
  void scatter_delta(const Eigen::VectorXd& delta);
  /// Blocks whose Δ in `delta` is past their variable's threshold.
  std::vector<char> moved_blocks(const Eigen::VectorXd& delta) const;
  /// Σ over factors touching a moved block of (exact error − cached model) at the stacked Δ.
  double exact_correction(const Eigen::VectorXd& delta, const std::vector<char>& moved) const;
  void prepare();
  UpdateStats iterate(int max_iterations, UpdateStats stats);

  GraphOptions options_;
  bool gauss_newton_ = false;
  Values theta_;
  std::map<Key, Variable> vars_;
  std::map<FactorId, Slot> factors_;
  FactorId next_id_ = 1;

  std::vector<Key> block_keys_;  ///< elimination order: block → key
  BlockHessian hessian_, previous_hessian_;
  Eigen::VectorXd g_;            ///< Σ g_f, stacked in elimination order
  Eigen::VectorXd previous_g_;
  double e_ = 0;                 ///< Σ e_f
  bool assembled_valid_ = false; ///< H, g_ and e_ are the sums over the slots marked assembled
  std::size_t subtractions_ = 0; ///< models taken out since the last full assembly
  std::unique_ptr<SparseCholesky> cholesky_;
  bool structure_dirty_ = true;
  bool undamped_factorized_ = false;  ///< the Cholesky holds H itself (not H + λD)
  double lambda_ = 0;  ///< Levenberg–Marquardt damping, kept between calls on an unchanged problem
  double nu_ = 2;      ///< its growth factor after a rejected step
  bool lm_restart_ = true;  ///< the problem changed (or LM gave up): the next call starts from lm_initial_lambda
};

}  // namespace df
