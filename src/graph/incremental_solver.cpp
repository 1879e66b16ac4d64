#include "graph/incremental_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/parallel_over.h"
#include "graph/linear_prior_factor.h"
#include "graph/marginalization.h"
#include "graph/ordering.h"

namespace df {

IncrementalSolver::IncrementalSolver(const GraphOptions& options) : options_(options) {
  options_.validate();
  gauss_newton_ = options_.algorithm == "gauss_newton";
  cholesky_ = make_sparse_cholesky(parse_cholesky_backend(options_.linear_solver));
}

IncrementalSolver::~IncrementalSolver() = default;

// ---------------------------------------------------------------------------------------------
// Graph edits

void IncrementalSolver::add_values(const Values& values) {
  for (const auto& [key, value] : values) {
    if (vars_.count(key)) throw std::invalid_argument("IncrementalSolver: variable " + key.str() + " exists");
    theta_.insert(key, value);
    Variable v;
    v.dim = tangent_dim(value);
    v.threshold = std::holds_alternative<SE3d>(value) ? options_.relinearize_threshold_pose
                                                      : options_.relinearize_threshold_vector;
    v.delta = Eigen::VectorXd::Zero(v.dim);
    vars_.emplace(key, std::move(v));
    structure_dirty_ = true;
  }
}

FactorId IncrementalSolver::add_factor(std::shared_ptr<const Factor> factor) {
  if (!factor) throw std::invalid_argument("IncrementalSolver: null factor");
  for (Key k : factor->keys())
    if (!vars_.count(k)) throw std::invalid_argument("IncrementalSolver: factor on unknown variable " + k.str());
  const FactorId id = next_id_++;
  Slot slot;
  for (Key k : factor->keys()) {
    Variable& v = vars_.at(k);
    v.factors.push_back(id);
    slot.vars.push_back(&v);
  }
  slot.factor = std::move(factor);
  factors_.emplace(id, std::move(slot));
  structure_dirty_ = true;
  return id;
}

void IncrementalSolver::remove_factor(FactorId id) {
  auto it = factors_.find(id);
  if (it == factors_.end()) throw std::invalid_argument("IncrementalSolver: no factor " + std::to_string(id));
  for (Key k : it->second.factor->keys()) {
    auto& list = vars_.at(k).factors;
    list.erase(std::remove(list.begin(), list.end(), id), list.end());
  }
  if (it->second.assembled) accumulate(it->second, -1);  // the pattern stays a valid superset
  factors_.erase(it);
}

UpdateStats IncrementalSolver::update(const std::vector<std::shared_ptr<const Factor>>& new_factors,
                                      const Values& new_values, const std::vector<FactorId>& remove_factors) {
  return iterate(options_.max_iterations_per_update, apply_changes(new_factors, new_values, remove_factors));
}

UpdateStats IncrementalSolver::insert(const std::vector<std::shared_ptr<const Factor>>& new_factors,
                                      const Values& new_values) {
  return iterate(0, apply_changes(new_factors, new_values, {}));
}

UpdateStats IncrementalSolver::apply_changes(const std::vector<std::shared_ptr<const Factor>>& new_factors,
                                             const Values& new_values, const std::vector<FactorId>& remove_factors) {
  // Check everything first, so that a bad request leaves the graph as it was.
  std::vector<FactorId> removed = remove_factors;
  std::sort(removed.begin(), removed.end());
  if (std::adjacent_find(removed.begin(), removed.end()) != removed.end())
    throw std::invalid_argument("IncrementalSolver: a factor is removed twice");
  for (FactorId id : removed)
    if (!factors_.count(id)) throw std::invalid_argument("IncrementalSolver: no factor " + std::to_string(id));
  for (const auto& kv : new_values)
    if (vars_.count(kv.first)) throw std::invalid_argument("IncrementalSolver: variable " + kv.first.str() + " exists");
  for (const auto& f : new_factors) {
    if (!f) throw std::invalid_argument("IncrementalSolver: null factor");
    for (Key k : f->keys())
      if (!vars_.count(k) && !new_values.contains(k))
        throw std::invalid_argument("IncrementalSolver: factor on unknown variable " + k.str());
  }

  // A changed problem starts Levenberg–Marquardt's damping again (iterate()).
  if (!new_factors.empty() || !new_values.empty() || !remove_factors.empty()) lm_restart_ = true;
  for (FactorId id : remove_factors) remove_factor(id);
  add_values(new_values);
  UpdateStats stats;
  for (const auto& f : new_factors) stats.new_factor_ids.push_back(add_factor(f));
  return stats;
}

UpdateStats IncrementalSolver::optimize(int max_iterations) { return iterate(max_iterations, UpdateStats()); }

// ---------------------------------------------------------------------------------------------
// Structure, linearisation, assembly

void IncrementalSolver::rebuild_structure() {
  // Blocks start in Key order (deterministic), then take the fill-reducing order.
  std::vector<Key> keys;
  keys.reserve(vars_.size());
  for (auto& [key, v] : vars_) {
    v.index = int(keys.size());
    keys.push_back(key);
  }
  std::vector<std::pair<int, int>> edges;
  for (const auto& [id, slot] : factors_) {
    const auto& fv = slot.vars;
    for (std::size_t a = 0; a < fv.size(); ++a)
      for (std::size_t b = a + 1; b < fv.size(); ++b) edges.emplace_back(fv[a]->index, fv[b]->index);
  }
  const std::vector<int> order = block_elimination_order(int(keys.size()), edges);
  std::vector<int> position(keys.size()), dims(keys.size()), old_block(keys.size());
  block_keys_.resize(keys.size());
  for (std::size_t p = 0; p < order.size(); ++p) {
    position[order[p]] = int(p);
    block_keys_[p] = keys[order[p]];
    Variable& v = vars_.at(keys[order[p]]);
    old_block[p] = v.block;  // −1 for a new variable
    v.block = int(p);
    dims[p] = v.dim;
  }
  for (auto& [a, b] : edges) a = position[a], b = position[b];

  // Two buffers swap roles, so that their memory is reused from update to update.
  hessian_.swap(previous_hessian_);
  const BlockHessian& old = previous_hessian_;
  g_.swap(previous_g_);
  hessian_.build(dims, edges);
  g_.setZero(hessian_.dim());
  if (assembled_valid_) {
    // Keep what is assembled: values move to the new pattern block by block.
    hessian_.copy_from(old, old_block);
    for (std::size_t p = 0; p < old_block.size(); ++p)
      if (old_block[p] >= 0)
        g_.segment(hessian_.block_start(int(p)), dims[p]) =
            previous_g_.segment(old.block_start(old_block[p]), dims[p]);
  }
  for (auto& [id, slot] : factors_) {
    slot.blocks.clear();
    for (const Variable* v : slot.vars) slot.blocks.push_back(v->block);
    slot.plan = hessian_.plan(slot.blocks);
    if (!assembled_valid_) slot.assembled = false;
  }
  if (!assembled_valid_) e_ = 0;
  assembled_valid_ = true;
  std::vector<int> block_start(hessian_.num_blocks() + 1);
  for (int b = 0; b <= hessian_.num_blocks(); ++b)
    block_start[b] = b < hessian_.num_blocks() ? hessian_.block_start(b) : hessian_.dim();
  cholesky_->analyze(hessian_.matrix(), block_start);
  structure_dirty_ = false;
  undamped_factorized_ = false;
}

void IncrementalSolver::accumulate(Slot& slot, double sign) {
  if (!assembled_valid_) return;
  hessian_.add(slot.linear, slot.blocks, slot.plan, sign);
  for (std::size_t k = 0; k < slot.blocks.size(); ++k) {
    auto seg = g_.segment(hessian_.block_start(slot.blocks[k]), slot.linear.dims[k]);
    const auto src = slot.linear.g.segment(slot.linear.offsets[k], slot.linear.dims[k]);
    if (sign > 0)
      seg += src;
    else
      seg -= src;
  }
  e_ += sign * slot.linear.error;
  slot.assembled = sign > 0;
  if (sign < 0) ++subtractions_;
  undamped_factorized_ = false;
}

void IncrementalSolver::linearize_slots(const std::vector<Slot*>& slots) {
  std::vector<LinearFactor> models(slots.size());
  parallel_over(int(slots.size()), options_.threads,
                [&](int k) { models[k] = slots[k]->factor->linearize(theta_); });
  // Into the assembled system in factor order, so the sums do not depend on the thread count.
  for (std::size_t k = 0; k < slots.size(); ++k) {
    Slot& slot = *slots[k];
    // An assembled slot's plan refers to the current (possibly not yet rebuilt) pattern, so its
    // old model can always be taken out; a new slot simply waits for assemble().
    const bool in_system = slot.assembled;
    if (in_system) accumulate(slot, -1);
    slot.linear = std::move(models[k]);
    slot.linearized = true;
    slot.stale = false;
    if (in_system) accumulate(slot, 1);
  }
}

void IncrementalSolver::linearize_slot(Slot& slot) { linearize_slots({&slot}); }

std::pair<int, int> IncrementalSolver::relinearize(bool all) {
  int moved = 0;
  for (auto& [key, v] : vars_) {
    const double norm = v.delta.norm();
    if (norm == 0 || (!all && norm <= v.threshold)) continue;
    theta_.retract(key, v.delta);
    v.delta.setZero();
    ++moved;
    for (FactorId id : v.factors) factors_.at(id).stale = true;
  }
  std::vector<Slot*> todo;
  for (auto& [id, slot] : factors_)
    if (!slot.linearized || slot.stale) todo.push_back(&slot);
  linearize_slots(todo);
  return {int(todo.size()), moved};
}

void IncrementalSolver::assemble() {
  // Bound the round-off of repeated subtractions with a full reassembly now and then.
  if (subtractions_ > factors_.size()) assembled_valid_ = false;
  if (!assembled_valid_) {
    hessian_.set_zero();
    g_.setZero(hessian_.dim());
    e_ = 0;
    for (auto& [id, slot] : factors_) slot.assembled = false;
    assembled_valid_ = true;
    subtractions_ = 0;
  }
  for (auto& [id, slot] : factors_)
    if (!slot.assembled) accumulate(slot, 1);
}

void IncrementalSolver::prepare() {
  if (structure_dirty_) rebuild_structure();
}

bool IncrementalSolver::factorize_undamped() {
  if (undamped_factorized_) return true;
  undamped_factorized_ = cholesky_->factorize(hessian_.matrix());
  return undamped_factorized_;
}

Eigen::VectorXd IncrementalSolver::stacked_delta() const {
  Eigen::VectorXd d(hessian_.dim());
  for (const auto& [key, v] : vars_) d.segment(hessian_.block_start(v.block), v.dim) = v.delta;
  return d;
}

void IncrementalSolver::scatter_delta(const Eigen::VectorXd& d) {
  for (auto& [key, v] : vars_) v.delta = d.segment(hessian_.block_start(v.block), v.dim);
}

std::vector<char> IncrementalSolver::moved_blocks(const Eigen::VectorXd& delta) const {
  std::vector<char> moved(hessian_.num_blocks(), 0);
  for (const auto& [key, v] : vars_)
    moved[v.block] = delta.segment(hessian_.block_start(v.block), v.dim).norm() > v.threshold;
  return moved;
}

double IncrementalSolver::exact_correction(const Eigen::VectorXd& delta, const std::vector<char>& moved) const {
  if (std::none_of(moved.begin(), moved.end(), [](char m) { return m != 0; })) return 0;
  Values candidate;  // the keys of exactly evaluated factors, at θ ⊕ Δ
  std::vector<const Slot*> exact;
  std::vector<Eigen::VectorXd> deltas;
  for (const auto& [id, slot] : factors_) {
    bool is_exact = false;
    for (int b : slot.blocks) is_exact = is_exact || moved[b];
    if (!is_exact) continue;
    Eigen::VectorXd d(slot.linear.dim());
    for (std::size_t k = 0; k < slot.blocks.size(); ++k) {
      const Key key = slot.factor->keys()[k];
      const auto dk = delta.segment(hessian_.block_start(slot.blocks[k]), slot.linear.dims[k]);
      d.segment(slot.linear.offsets[k], slot.linear.dims[k]) = dk;
      if (!candidate.contains(key)) candidate.insert(key, df::retract(theta_.at(key), dk));
    }
    exact.push_back(&slot);
    deltas.push_back(std::move(d));
  }
  std::vector<double> corrections(exact.size());
  parallel_over(int(exact.size()), options_.threads, [&](int k) {
    corrections[k] = exact[k]->factor->error(candidate) - exact[k]->linear.model_error(deltas[k]);
  });
  double total = 0;
  for (double c : corrections) total += c;  // in factor order: independent of the thread count
  return total;
}

// ---------------------------------------------------------------------------------------------
// Iterations

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

UpdateStats IncrementalSolver::iterate(int max_iterations, UpdateStats stats) {
  using Clock = std::chrono::steady_clock;
  auto t = Clock::now();
  stats.structure_changed = structure_dirty_;
  prepare();
  stats.timing.structure += ms_since(t);
  // The damping goes on from where the last call left it while the problem is the same: starting
  // again from lm_initial_lambda would propose, and reject, the very step the last call rejected
  // (a mapping step after a one-way frame did so three times over on generated loops).
  if (lm_restart_) lambda_ = options_.lm_initial_lambda, nu_ = 2, lm_restart_ = false;
  double& nu = nu_;
  bool first = true;
  double F0 = 0;
  Eigen::VectorXd delta, G, Hx, s, rhs, candidate;
  Eigen::MatrixXd S;
  bool need_model = true;  // rebuild Δ, G and F0 (after a relinearisation or an accepted step)
  for (int it = 0; it < max_iterations; ++it) {
    if (need_model) {
      t = Clock::now();
      const auto [relinearized, moved] = relinearize();
      stats.relinearized_per_iteration.push_back(relinearized);
      stats.factors_relinearized += relinearized;
      stats.variables_relinearized += moved;
      stats.timing.linearize += ms_since(t);
      t = Clock::now();
      assemble();
      delta = stacked_delta();
      // No key is past its threshold now, so the error is the assembled quadratic.
      if (delta.isZero(0.0)) {
        G = g_;
        F0 = e_;
      } else {
        hessian_.multiply(delta, Hx);
        G = g_ + Hx;
        F0 = e_ + g_.dot(delta) + 0.5 * delta.dot(Hx);
      }
      stats.timing.assemble += ms_since(t);
      if (first) stats.error_before = F0, stats.error_after = F0, first = false;
      need_model = false;
      if (hessian_.dim() == 0 || G.squaredNorm() == 0) {  // nothing to improve
        stats.converged = true;
        break;
      }
    } else {
      stats.relinearized_per_iteration.push_back(0);
    }

    t = Clock::now();
    bool ok;
    if (gauss_newton_) {
      ok = factorize_undamped();
    } else {
      hessian_.add_damping(lambda_, options_.lm_min_diagonal, options_.lm_max_diagonal);
      undamped_factorized_ = false;
      ok = cholesky_->factorize(hessian_.matrix());
      hessian_.remove_damping();
    }
    stats.timing.factorize += ms_since(t);
    ++stats.iterations;
    if (!ok) {
      if (gauss_newton_ || lambda_ * nu > options_.lm_max_lambda) {
        stats.failed = true;
        lm_restart_ = true;
        break;
      }
      lambda_ *= nu, nu *= 2;  // more damping makes H + λD positive definite
      ++stats.rejected_steps;
      continue;
    }
    t = Clock::now();
    rhs = -G;
    cholesky_->solve(rhs, S);
    s = S.col(0);
    // The undamped model's decrease −(Gᵀs + ½ sᵀHs), with (H + λD)s = −G giving
    // sᵀHs = −Gᵀs − λ sᵀDs: no product with H needed.
    const double damping_term = gauss_newton_ ? 0.0 : lambda_ * s.dot(hessian_.damping().cwiseProduct(s));
    const double predicted = -0.5 * G.dot(s) + 0.5 * damping_term;
    stats.timing.solve += ms_since(t);
    t = Clock::now();
    candidate = delta + s;
    const double F1 = F0 - predicted + exact_correction(candidate, moved_blocks(candidate));
    stats.timing.evaluate += ms_since(t);
    const double actual = F0 - F1;
    // At the optimum both decreases are round-off: nothing left to gain.
    const double noise = 1e-14 * std::max(1.0, std::abs(F0));
    if (!gauss_newton_ && predicted <= noise && std::abs(actual) <= 10 * noise) {
      stats.converged = true;
      break;
    }
    const double rho = predicted > 0 ? actual / predicted : -1;
    if (gauss_newton_ || rho > options_.lm_min_gain_ratio) {
      scatter_delta(candidate);
      need_model = true;
      stats.error_after = F1;
      if (!gauss_newton_) {
        lambda_ *= std::max(1.0 / 3.0, 1.0 - std::pow(2 * rho - 1, 3));
        lambda_ = std::max(lambda_, options_.lm_min_lambda);
        nu = 2;
      }
      if (std::abs(actual) <= options_.relative_error_tolerance * F0 || s.norm() <= options_.step_tolerance) {
        stats.converged = true;
        break;
      }
    } else {
      ++stats.rejected_steps;
      if (lambda_ * nu > options_.lm_max_lambda) {
        stats.converged = true;  // no decrease is possible any more: a (local) minimum
        lm_restart_ = true;
        break;
      }
      lambda_ *= nu, nu *= 2;
    }
  }
  return stats;
}

// ---------------------------------------------------------------------------------------------
// Marginalisation and covariances

FactorId IncrementalSolver::marginalize(const std::vector<Key>& keys) {
  for (Key k : keys)
    if (!vars_.count(k)) throw std::invalid_argument("marginalize: no variable " + k.str());
  prepare();
  relinearize();  // the cached models must be about the current θ before they are folded
  std::vector<FactorId> ids;
  for (Key k : keys) {
    const auto& f = vars_.at(k).factors;
    ids.insert(ids.end(), f.begin(), f.end());
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<const LinearFactor*> linear;
  for (FactorId id : ids) linear.push_back(&factors_.at(id).linear);
  LinearFactor prior = marginalize_linear_factors(linear, keys);

  // The removed variables' offsets Δ_m are dropped with them; the prior is over the kept
  // variables' Δ relative to their θ, exactly as their cached models were.
  std::shared_ptr<const Factor> prior_factor;
  if (!prior.keys.empty()) prior_factor = std::make_shared<LinearPriorFactor>(prior, theta_);
  for (FactorId id : ids) remove_factor(id);
  for (Key k : keys) {
    vars_.erase(k);
    theta_.erase(k);
  }
  structure_dirty_ = true;
  lm_restart_ = true;
  if (!prior_factor) return 0;
  const FactorId id = add_factor(prior_factor);
  Slot& slot = factors_.at(id);
  slot.linear = std::move(prior);  // its linearisation at θ is the Schur complement itself
  slot.linearized = true;
  return id;
}

Eigen::MatrixXd IncrementalSolver::marginal_covariance(Key key) { return joint_marginal_covariance({key}); }

Eigen::MatrixXd IncrementalSolver::joint_marginal_covariance(const std::vector<Key>& keys) {
  for (Key k : keys)
    if (!vars_.count(k)) throw std::invalid_argument("covariance: no variable " + k.str());
  prepare();
  for (auto& [id, slot] : factors_)
    if (!slot.linearized) linearize_slot(slot);
  assemble();
  if (!factorize_undamped()) throw std::runtime_error("covariance: the information matrix is not positive definite");
  // Columns of H⁻¹ for the requested variables only: H X = E.
  int m = 0;
  for (Key k : keys) m += vars_.at(k).dim;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(hessian_.dim(), m);
  int c = 0;
  for (Key k : keys) {
    const Variable& v = vars_.at(k);
    for (int i = 0; i < v.dim; ++i) E(hessian_.block_start(v.block) + i, c++) = 1;
  }
  Eigen::MatrixXd X;
  cholesky_->solve(E, X);
  Eigen::MatrixXd cov(m, m);
  int r = 0;
  for (Key k : keys) {
    const Variable& v = vars_.at(k);
    cov.middleRows(r, v.dim) = X.middleRows(hessian_.block_start(v.block), v.dim);
    r += v.dim;
  }
  return 0.5 * (cov + cov.transpose());
}

// ---------------------------------------------------------------------------------------------
// Queries

Values IncrementalSolver::estimate() const {
  Values out = theta_;
  for (const auto& [key, v] : vars_)
    if (!v.delta.isZero(0.0)) out.retract(key, v.delta);
  return out;
}

Values::Variable IncrementalSolver::estimate(Key key) const {
  return df::retract(theta_.at(key), vars_.at(key).delta);
}
SE3d IncrementalSolver::pose(Key key) const { return std::get<SE3d>(estimate(key)); }
Eigen::VectorXd IncrementalSolver::vector(Key key) const { return std::get<Eigen::VectorXd>(estimate(key)); }

double IncrementalSolver::error() {
  prepare();
  for (auto& [id, slot] : factors_)
    if (!slot.linearized) linearize_slot(slot);
  assemble();
  const Eigen::VectorXd delta = stacked_delta();
  Eigen::VectorXd Hd;
  hessian_.multiply(delta, Hd);
  return e_ + g_.dot(delta) + 0.5 * delta.dot(Hd) + exact_correction(delta, moved_blocks(delta));
}

double IncrementalSolver::nonlinear_error() const {
  const Values x = estimate();
  double total = 0;
  for (const auto& [id, slot] : factors_) total += slot.factor->error(x);
  return total;
}

void IncrementalSolver::relinearize_all() {
  prepare();
  relinearize(true);
}

std::vector<FactorId> IncrementalSolver::factor_ids() const {
  std::vector<FactorId> ids;
  for (const auto& kv : factors_) ids.push_back(kv.first);
  return ids;
}

const Factor& IncrementalSolver::factor(FactorId id) const { return *factors_.at(id).factor; }

std::vector<FactorId> IncrementalSolver::factors_of(Key key) const {
  std::vector<FactorId> ids = vars_.at(key).factors;
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace df
