// The incremental solver: exact on linear problems, converges on pose graphs with every back end and
// both algorithms, incremental updates reach the batch answer, relinearisation is fluid, factors can
// be removed.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "core/error.h"
#include "graph/incremental_solver.h"
#include "graph/jacobian_factor.h"
#include "graph/linear_prior_factor.h"
#include "graph/pose_prior_factor.h"
#include "graph/between_factor.h"
#include "graph/vector_prior_factor.h"
#include "test_problems.h"

namespace df {
namespace {

const std::vector<std::string> kBackends = {"cholmod_supernodal", "cholmod_simplicial", "eigen_ldlt",
                                            "block_supernodal"};

/// Vector variables x_0..x_{n−1} (dims 3 and 5 alternating) with random quadratic factors on pairs
/// and triples; returns the factors, the zero initial values and the dense optimum.
struct LinearProblem {
  test::Factors factors;
  Values initial;
  std::vector<Key> keys;
  Eigen::VectorXd optimum;  ///< stacked in `keys` order
};

LinearProblem make_linear_problem(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  LinearProblem p;
  std::vector<int> offset;
  int total = 0;
  for (int i = 0; i < n; ++i) {
    const int d = i % 2 ? 5 : 3;
    p.keys.push_back(Key::other(i));
    p.initial.insert(Key::other(i), Eigen::VectorXd(Eigen::VectorXd::Zero(d)));
    offset.push_back(total);
    total += d;
  }
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(total, total);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(total);
  const auto add = [&](std::vector<int> vars) {
    std::vector<Key> keys;
    std::vector<int> dims;
    for (int v : vars) keys.push_back(p.keys[v]), dims.push_back(v % 2 ? 5 : 3);
    LinearFactor lf(keys, dims);
    const Eigen::MatrixXd A = test::random_vector(rng, lf.dim() * lf.dim()).reshaped(lf.dim(), lf.dim());
    lf.H = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(lf.dim(), lf.dim());
    lf.g = test::random_vector(rng, lf.dim());
    lf.error = 10;
    for (std::size_t a = 0; a < vars.size(); ++a) {
      g.segment(offset[vars[a]], dims[a]) += lf.g.segment(lf.offsets[a], dims[a]);
      for (std::size_t b = 0; b < vars.size(); ++b)
        H.block(offset[vars[a]], offset[vars[b]], dims[a], dims[b]) +=
            lf.H.block(lf.offsets[a], lf.offsets[b], dims[a], dims[b]);
    }
    p.factors.push_back(std::make_shared<LinearPriorFactor>(lf, p.initial));
  };
  for (int i = 0; i + 1 < n; ++i) add({i, i + 1});
  for (int i = 0; i + 5 < n; i += 4) add({i, i + 2, i + 5});
  p.optimum = H.llt().solve(-g);
  return p;
}

Eigen::VectorXd stacked(const IncrementalSolver& s, const std::vector<Key>& keys) {
  std::vector<Eigen::VectorXd> parts;
  int n = 0;
  for (Key k : keys) parts.push_back(s.vector(k)), n += int(parts.back().size());
  Eigen::VectorXd out(n);
  int o = 0;
  for (const auto& p : parts) out.segment(o, p.size()) = p, o += int(p.size());
  return out;
}

TEST(IncrementalSolver, SolvesALinearProblemInOneStep) {
  const LinearProblem p = make_linear_problem(30, 1);
  for (const auto& backend : kBackends)
    for (const std::string algorithm : {"gauss_newton", "levenberg_marquardt"}) {
      GraphOptions o = test::batch_options(backend);
      o.algorithm = algorithm;
      IncrementalSolver s(o);
      const UpdateStats st = s.update(p.factors, p.initial);
      EXPECT_FALSE(st.failed);
      EXPECT_LT((stacked(s, p.keys) - p.optimum).norm(), 1e-8 * p.optimum.norm()) << backend << " " << algorithm;
      if (algorithm == "gauss_newton") {
        EXPECT_LE(st.iterations, 2);
      }
      EXPECT_LT(st.error_after, st.error_before);
    }
}

TEST(IncrementalSolver, PoseGraphConvergesWithEveryBackEnd) {
  const test::PoseGraph g = test::make_pose_graph(30, 3, 2);
  Values reference;
  double reference_error = 0;
  for (const auto& backend : kBackends) {
    IncrementalSolver s(test::batch_options(backend));
    const UpdateStats st = s.update(g.factors, g.initial);
    EXPECT_TRUE(st.converged) << backend;
    EXPECT_FALSE(st.failed);
    EXPECT_LT(st.error_after, 0.1 * st.error_before);
    // The solver's error is the exact error once everything is relinearised.
    EXPECT_NEAR(s.error(), s.nonlinear_error(), 1e-9 * s.nonlinear_error());
    if (reference.empty()) {
      reference = s.estimate();
      reference_error = s.nonlinear_error();
    } else {
      EXPECT_LT(test::max_pose_difference(reference, s.estimate()), 1e-7) << backend;
      EXPECT_NEAR(s.nonlinear_error(), reference_error, 1e-9 * reference_error) << backend;
    }
  }
}

TEST(IncrementalSolver, GaussNewtonReachesTheSameOptimum) {
  const test::PoseGraph g = test::make_pose_graph(30, 3, 3);
  IncrementalSolver lm(test::batch_options());
  lm.update(g.factors, g.initial);
  GraphOptions o = test::batch_options();
  o.algorithm = "gauss_newton";
  IncrementalSolver gn(o);
  const UpdateStats st = gn.update(g.factors, g.initial);
  EXPECT_TRUE(st.converged);
  EXPECT_LT(test::max_pose_difference(lm.estimate(), gn.estimate()), 1e-7);
}

/// Feeds the pose graph pose by pose, each new pose initialised from the current estimate of the
/// previous one and the odometry, as the system adds keyframes.
std::unique_ptr<IncrementalSolver> run_incrementally(const test::PoseGraph& g, const GraphOptions& o,
                                                     std::vector<UpdateStats>* log) {
  auto solver = std::make_unique<IncrementalSolver>(o);
  IncrementalSolver& s = *solver;
  const int N = int(g.truth.size());
  std::vector<std::vector<std::shared_ptr<const Factor>>> by_pose(N);
  by_pose[0].push_back(g.factors[0]);
  for (std::size_t e = 0; e < g.edges.size(); ++e) by_pose[g.edges[e].second].push_back(g.factors[e + 1]);
  for (int k = 0; k < N; ++k) {
    Values v;
    if (k == 0) {
      v.insert(Key::keyframe_pose(0), g.initial.pose(Key::keyframe_pose(0)));
    } else {
      const auto& odo = static_cast<const BetweenFactor&>(*g.factors[k]);  // odometry k−1 → k
      v.insert(Key::keyframe_pose(k), s.pose(Key::keyframe_pose(k - 1)) * odo.measured());
    }
    const UpdateStats st = s.update(by_pose[k], v);
    EXPECT_FALSE(st.failed) << "pose " << k;
    if (log) log->push_back(st);
  }
  return solver;
}

TEST(IncrementalSolver, IncrementalUpdatesReachTheBatchAnswer) {
  const test::PoseGraph g = test::make_pose_graph(40, 3, 4);  // 120 poses
  IncrementalSolver batch(test::batch_options());
  batch.update(g.factors, g.initial);

  GraphOptions o;  // the system's defaults: fluid relinearisation
  o.linear_solver = "block_supernodal";
  o.max_iterations_per_update = 3;
  std::vector<UpdateStats> log;
  const auto inc_owner = run_incrementally(g, o, &log);
  IncrementalSolver& inc = *inc_owner;
  inc.optimize(30);
  // Cached models leave an error of the order of the thresholds...
  EXPECT_LT(test::max_pose_difference(batch.estimate(), inc.estimate()), 5e-3);
  // ...which goes once everything is relinearised at the estimate.
  inc.relinearize_all();
  inc.optimize(30);
  EXPECT_LT(test::max_pose_difference(batch.estimate(), inc.estimate()), 1e-5);
  EXPECT_NEAR(inc.nonlinear_error(), batch.nonlinear_error(), 1e-6 * batch.nonlinear_error());

  // Fluid relinearisation: later updates relinearise far fewer factors than the graph holds.
  int relinearized = 0, updates = 0;
  for (std::size_t k = log.size() / 2; k < log.size(); ++k) relinearized += log[k].factors_relinearized, ++updates;
  EXPECT_LT(double(relinearized) / updates, 0.5 * double(g.factors.size()));
}

TEST(IncrementalSolver, RelinearisesOnlyWhatMoved) {
  const test::PoseGraph g = test::make_pose_graph(20, 2, 5);
  GraphOptions o = test::batch_options();
  o.relinearize_threshold_pose = 1e9;  // nothing ever moves past it
  IncrementalSolver s(o);
  const UpdateStats first = s.update(g.factors, g.initial);
  // Only the first linearisation of every factor.
  EXPECT_EQ(first.factors_relinearized, int(g.factors.size()));
  EXPECT_EQ(first.relinearized_per_iteration[0], int(g.factors.size()));
  for (std::size_t i = 1; i < first.relinearized_per_iteration.size(); ++i)
    EXPECT_EQ(first.relinearized_per_iteration[i], 0);
  EXPECT_EQ(first.variables_relinearized, 0);
  // A new factor: only it is linearised.
  const UpdateStats second =
      s.update({std::make_shared<BetweenFactor>(Key::keyframe_pose(0), Key::keyframe_pose(5),
                                                g.truth[0].inverse() * g.truth[5], NoiseModel::isotropic(6, 0.1))});
  EXPECT_EQ(second.factors_relinearized, 1);
  EXPECT_TRUE(second.structure_changed);
  // Relinearising everything puts every factor at the estimate.
  s.relinearize_all();
  EXPECT_NEAR(s.error(), s.nonlinear_error(), 1e-9 * s.nonlinear_error());
}

TEST(IncrementalSolver, ThreadCountDoesNotChangeTheResult) {
  // Factors are linearised and evaluated side by side, but summed in factor order.
  const test::PoseGraph g = test::make_pose_graph(30, 3, 6);
  GraphOptions o;
  o.max_iterations_per_update = 3;
  o.threads = 1;
  const auto one = run_incrementally(g, o, nullptr);
  o.threads = 4;
  const auto four = run_incrementally(g, o, nullptr);
  for (int k = 0; k < int(g.truth.size()); ++k) {
    const Key key = Key::keyframe_pose(k);
    EXPECT_EQ(one->pose(key).matrix(), four->pose(key).matrix()) << "pose " << k;  // bit for bit
  }
  EXPECT_EQ(one->error(), four->error());
}

/// A between factor whose linearisation throws once θ of its second key has moved from the origin.
class ThrowingFactor : public Factor {
 public:
  ThrowingFactor(Key a, Key b) : Factor({a, b}), inner_(a, b, SE3d(), NoiseModel::unit(6)) {}
  LinearFactor linearize(const Values& values) const override {
    if (values.pose(keys()[1]).translation().norm() > 0.5) throw std::runtime_error("linearize failed");
    return inner_.linearize(values);
  }
  double error(const Values& values) const override { return inner_.error(values); }

 private:
  BetweenFactor inner_;
};

TEST(IncrementalSolver, AFactorThatThrowsWhileLinearisedInParallelFailsTheUpdate) {
  GraphOptions o = test::batch_options();
  o.threads = 2;
  IncrementalSolver s(o);
  Values v;
  test::Factors factors;
  for (int k = 0; k < 8; ++k) {
    v.insert(Key::keyframe_pose(k), SE3d());
    if (k > 0) factors.push_back(std::make_shared<ThrowingFactor>(Key::keyframe_pose(k - 1), Key::keyframe_pose(k)));
  }
  factors.push_back(std::make_shared<PosePriorFactor>(Key::keyframe_pose(0), SE3d(), NoiseModel::unit(6)));
  s.update(factors, v);
  // A prior 1 m away pulls pose 7, and with it the others, past 0.5 m: the trial linearisation of
  // the step throws on a worker thread, and the exception reaches the caller.
  const SE3d far(SO3d(), Eigen::Vector3d(1, 0, 0));
  EXPECT_THROW(s.update({std::make_shared<PosePriorFactor>(Key::keyframe_pose(7), far, NoiseModel::isotropic(6, 1e-3))}),
               std::runtime_error);
}

TEST(IncrementalSolver, RemovingFactorsEqualsNeverAddingThem) {
  const test::PoseGraph g = test::make_pose_graph(30, 2, 6);
  const std::size_t num_odometry = g.truth.size();  // prior + N−1 odometry
  IncrementalSolver s(test::batch_options());
  const UpdateStats st = s.update(g.factors, g.initial);
  std::vector<FactorId> loops(st.new_factor_ids.begin() + num_odometry, st.new_factor_ids.end());
  ASSERT_FALSE(loops.empty());
  s.update({}, {}, loops);
  EXPECT_EQ(s.num_factors(), num_odometry);

  test::Factors no_loops(g.factors.begin(), g.factors.begin() + num_odometry);
  IncrementalSolver reference(test::batch_options());
  reference.update(no_loops, g.initial);
  EXPECT_LT(test::max_pose_difference(reference.estimate(), s.estimate()), 1e-6);
}

TEST(IncrementalSolver, RejectsBadInput) {
  IncrementalSolver s;
  Values v;
  v.insert(Key::keyframe_pose(0), SE3d());
  s.update({}, v);
  EXPECT_THROW(s.update({}, v), std::invalid_argument);  // duplicate variable
  EXPECT_THROW(s.update({std::make_shared<VectorPriorFactor>(Key::keyframe_code(0), Eigen::VectorXd::Zero(3),
                                                             NoiseModel::unit(3))}),
               std::invalid_argument);  // unknown variable
  EXPECT_THROW(s.update({}, {}, {12345}), std::invalid_argument);
  // A rejected update changes nothing.
  Values w;
  w.insert(Key::keyframe_pose(1), SE3d());
  const UpdateStats ok = s.update({std::make_shared<BetweenFactor>(Key::keyframe_pose(0), Key::keyframe_pose(1), SE3d(),
                                                                   NoiseModel::unit(6))},
                                  w);
  EXPECT_THROW(s.update({}, v, ok.new_factor_ids), std::invalid_argument);
  EXPECT_EQ(s.num_factors(), 1u);
  EXPECT_THROW(s.update({}, {}, {ok.new_factor_ids[0], ok.new_factor_ids[0]}), std::invalid_argument);
  EXPECT_EQ(s.num_factors(), 1u);
  GraphOptions bad;
  bad.linear_solver = "dense";
  EXPECT_THROW(IncrementalSolver{bad}, UsageError);
}

TEST(IncrementalSolver, InsertKeepsTheGivenValuesAndThenOptimisesAsUpdate) {
  const LinearProblem p = make_linear_problem(8, 5);
  Values start;
  for (Key k : p.keys) start.insert(k, Eigen::VectorXd(Eigen::VectorXd::Constant(k.index() % 2 ? 5 : 3, 0.25)));
  IncrementalSolver s;
  const UpdateStats in = s.insert(p.factors, start);
  EXPECT_EQ(in.iterations, 0);
  EXPECT_EQ(in.new_factor_ids.size(), p.factors.size());
  for (Key k : p.keys) EXPECT_EQ(s.vector(k), std::get<Eigen::VectorXd>(start.at(k)));  // untouched, bit for bit
  EXPECT_THROW(s.insert({}, start), std::invalid_argument);  // the variables exist
  s.optimize(20);
  EXPECT_LT((stacked(s, p.keys) - p.optimum).cwiseAbs().maxCoeff(), 1e-6);
}

/// r(x) = atan(x₀): from x₀ = 10 the Gauss–Newton step lands near −140, where |r| is larger, so
/// Levenberg–Marquardt must raise λ a good many times before a step is accepted.
class AtanFactor : public JacobianFactor {
 public:
  explicit AtanFactor(Key key) : JacobianFactor({key}, NoiseModel::isotropic(1, 1.0)) {}
  Eigen::VectorXd evaluate(const Values& values, std::vector<Eigen::MatrixXd>* jacobians) const override {
    const double x = values.vector(keys()[0])[0];
    if (jacobians) (*jacobians)[0] = Eigen::MatrixXd::Constant(1, 1, 1.0 / (1.0 + x * x));
    return Eigen::VectorXd::Constant(1, std::atan(x));
  }
};

TEST(IncrementalSolver, ACallGoesOnWithTheDampingTheLastCallLeft) {
  // One iteration per call: a call that started again from lm_initial_lambda would propose and
  // reject the same step every time, and the error would never fall.
  GraphOptions o = test::batch_options();
  o.max_iterations_per_update = 1;
  IncrementalSolver s(o);
  Values start;
  start.insert(Key::other(0), Eigen::VectorXd(Eigen::VectorXd::Constant(1, 10.0)));
  const UpdateStats first = s.update({std::make_shared<AtanFactor>(Key::other(0))}, start);
  EXPECT_EQ(first.rejected_steps, 1);
  const double e0 = s.nonlinear_error();
  int calls = 1;
  while (s.nonlinear_error() >= e0 && calls < 30) s.optimize(1), ++calls;
  EXPECT_LT(s.nonlinear_error(), e0);
  EXPECT_GT(calls, 3);  // it took several raises of λ, spread over the calls
  // A changed problem starts from lm_initial_lambda again: the new factor's first step is a
  // Gauss–Newton step (from x = 10 for the new variable: rejected, as the very first one was).
  Values more;
  more.insert(Key::other(1), Eigen::VectorXd(Eigen::VectorXd::Constant(1, 10.0)));
  const UpdateStats added = s.update({std::make_shared<AtanFactor>(Key::other(1))}, more);
  EXPECT_EQ(added.rejected_steps, 1);
}

TEST(IncrementalSolver, DampingStepsWithAFreeGauge) {
  // Without a prior the pose graph's gauge is free and H singular; Levenberg–Marquardt's damping
  // still takes steps that lower the error.
  const test::PoseGraph g = test::make_pose_graph(10, 2, 7);
  test::Factors no_prior(g.factors.begin() + 1, g.factors.end());
  IncrementalSolver lm(test::batch_options());
  const UpdateStats st = lm.update(no_prior, g.initial);
  EXPECT_FALSE(st.failed);
  EXPECT_LT(st.error_after, 0.1 * st.error_before);
}

}  // namespace
}  // namespace df
