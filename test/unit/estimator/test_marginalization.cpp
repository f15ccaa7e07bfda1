// Marginalization: on a linear problem the prior must reproduce exactly the information that the removed
// states carried about the kept ones (Schur complement), and solving with the prior must give the same
// estimate as solving the full problem.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "rfgo/estimator/marginalization.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {
namespace {

// r = sum_b A_b x_b - z, for Euclidean blocks.
class LinearFactor final : public ceres::CostFunction {
 public:
  LinearFactor(std::vector<Eigen::MatrixXd> matrices, Eigen::VectorXd target)
      : matrices_(std::move(matrices)), target_(std::move(target)) {
    set_num_residuals(static_cast<int>(target_.size()));
    for (const auto& matrix : matrices_) mutable_parameter_block_sizes()->push_back(static_cast<int>(matrix.cols()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    Eigen::Map<Eigen::VectorXd> r(residuals, target_.size());
    r = -target_;
    for (std::size_t b = 0; b < matrices_.size(); ++b) {
      r += matrices_[b] * Eigen::Map<const Eigen::VectorXd>(parameters[b], matrices_[b].cols());
      if (jacobians && jacobians[b]) {
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            jacobians[b], matrices_[b].rows(), matrices_[b].cols()) = matrices_[b];
      }
    }
    return true;
  }

 private:
  std::vector<Eigen::MatrixXd> matrices_;
  Eigen::VectorXd target_;
};

struct ToyProblem {
  // Three 3-D states in a chain x0 - x1 - x2, with measurements on each, and a 1-D "clock" c0 seen with x0 only.
  std::vector<std::vector<double>> states{std::vector<double>(3, 0.0), std::vector<double>(3, 0.0),
                                          std::vector<double>(3, 0.0), std::vector<double>(1, 0.0)};
  std::vector<std::unique_ptr<LinearFactor>> factors;
  std::vector<std::vector<int>> factor_blocks;

  explicit ToyProblem(unsigned seed) {
    std::mt19937 generator(seed);
    std::normal_distribution<double> normal;
    auto random_matrix = [&](int rows, int cols) {
      Eigen::MatrixXd m(rows, cols);
      for (int i = 0; i < m.size(); ++i) m(i) = normal(generator);
      return m;
    };
    auto random_vector = [&](int size) {
      Eigen::VectorXd v(size);
      for (int i = 0; i < size; ++i) v(i) = 5.0 * normal(generator);
      return v;
    };
    add({0}, {random_matrix(3, 3)}, random_vector(3));                                   // prior on x0
    add({0, 3}, {random_matrix(4, 3), random_matrix(4, 1)}, random_vector(4));          // x0 with the clock
    add({0, 1}, {random_matrix(3, 3), random_matrix(3, 3)}, random_vector(3));          // x0 - x1
    add({1, 2}, {random_matrix(3, 3), random_matrix(3, 3)}, random_vector(3));          // x1 - x2
    add({1}, {random_matrix(2, 3)}, random_vector(2));                                   // on x1
    add({2, 3}, {random_matrix(3, 3), random_matrix(3, 1)}, random_vector(3));          // x2 with the clock
  }
  void add(std::vector<int> blocks, std::vector<Eigen::MatrixXd> matrices, Eigen::VectorXd target) {
    factors.push_back(std::make_unique<LinearFactor>(std::move(matrices), std::move(target)));
    factor_blocks.push_back(std::move(blocks));
  }
  std::vector<double*> pointers(const std::vector<int>& blocks) {
    std::vector<double*> result;
    for (int b : blocks) result.push_back(states[b].data());
    return result;
  }
  // Information matrix (order x0, x1, x2, c0) of the factors that touch block `touching`.
  Eigen::MatrixXd informationOfFactorsTouching(int touching) {
    const int offsets[] = {0, 3, 6, 9};
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(10, 10);
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const auto& blocks = factor_blocks[f];
      if (std::find(blocks.begin(), blocks.end(), touching) == blocks.end()) continue;
      const int rows = factors[f]->num_residuals();
      std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jacobians(blocks.size());
      std::vector<double*> jacobian_pointers;
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        jacobians[b].resize(rows, static_cast<int>(states[blocks[b]].size()));
        jacobian_pointers.push_back(jacobians[b].data());
      }
      Eigen::VectorXd residual(rows);
      auto parameter_pointers = pointers(blocks);
      factors[f]->Evaluate(parameter_pointers.data(), residual.data(), jacobian_pointers.data());
      for (std::size_t a = 0; a < blocks.size(); ++a) {
        for (std::size_t b = 0; b < blocks.size(); ++b) {
          h.block(offsets[blocks[a]], offsets[blocks[b]], jacobians[a].cols(), jacobians[b].cols()) +=
              jacobians[a].transpose() * jacobians[b];
        }
      }
    }
    return h;
  }
};

TEST(Marginalization, PriorReproducesTheSchurComplementExactly) {
  ToyProblem toy(11);
  // Marginalize x0; the clock stays (it is also seen by x2).
  std::vector<MarginalizationFactor> removed_factors;
  for (std::size_t f = 0; f < toy.factors.size(); ++f) {
    const auto& blocks = toy.factor_blocks[f];
    if (std::find(blocks.begin(), blocks.end(), 0) == blocks.end()) continue;
    removed_factors.push_back({toy.factors[f].get(), nullptr, toy.pointers(blocks)});
  }
  std::vector<MarginalizationBlock> known;
  for (auto& state : toy.states) known.push_back({state.data(), static_cast<int>(state.size()), nullptr});
  const LinearizedPrior prior = marginalize(removed_factors, known, {toy.states[0].data()});
  ASSERT_EQ(prior.blocks.size(), 2u);  // x1 and the clock

  // Reference: the marginal information of (x1, c0) from the factors touching x0, by the textbook formula.
  const Eigen::MatrixXd h = toy.informationOfFactorsTouching(0);
  // Kept order in the prior: x1 (3), then c0 (1), as first seen in the factors after x0.
  std::vector<int> kept_indices;
  for (const auto& block : prior.blocks) {
    const int start = block.data == toy.states[1].data() ? 3 : 9;
    for (int i = 0; i < block.ambient_size; ++i) kept_indices.push_back(start + i);
  }
  Eigen::MatrixXd h_mm = h.topLeftCorner(3, 3);
  Eigen::MatrixXd h_km(kept_indices.size(), 3), h_kk(kept_indices.size(), kept_indices.size());
  for (std::size_t i = 0; i < kept_indices.size(); ++i) {
    h_km.row(i) = h.block(kept_indices[i], 0, 1, 3);
    for (std::size_t j = 0; j < kept_indices.size(); ++j) h_kk(i, j) = h(kept_indices[i], kept_indices[j]);
  }
  const Eigen::MatrixXd expected = h_kk - h_km * h_mm.inverse() * h_km.transpose();
  const Eigen::MatrixXd actual = prior.jacobian.transpose() * prior.jacobian;
  EXPECT_LT((actual - expected).norm() / expected.norm(), 1e-10) << actual << "\n\n" << expected;
}

TEST(Marginalization, SolvingWithThePriorEqualsSolvingTheFullProblem) {
  // Full problem.
  ToyProblem full(23);
  ceres::Problem full_problem;
  for (std::size_t f = 0; f < full.factors.size(); ++f) {
    full_problem.AddResidualBlock(full.factors[f].get(), nullptr, full.pointers(full.factor_blocks[f]));
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = 100;
  solver_options.function_tolerance = 1e-20;
  solver_options.gradient_tolerance = 1e-20;
  solver_options.parameter_tolerance = 1e-20;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &full_problem, &summary);

  // Reduced problem: marginalize x0 at an arbitrary linearization point (exact for a linear problem).
  ToyProblem reduced(23);
  reduced.states[0] = {1.0, -2.0, 0.5};
  reduced.states[1] = {3.0, 0.0, 1.0};
  reduced.states[3] = {7.0};
  std::vector<MarginalizationFactor> removed_factors;
  for (std::size_t f = 0; f < reduced.factors.size(); ++f) {
    const auto& blocks = reduced.factor_blocks[f];
    if (std::find(blocks.begin(), blocks.end(), 0) != blocks.end()) {
      removed_factors.push_back({reduced.factors[f].get(), nullptr, reduced.pointers(blocks)});
    }
  }
  std::vector<MarginalizationBlock> known;
  for (auto& state : reduced.states) known.push_back({state.data(), static_cast<int>(state.size()), nullptr});
  LinearizedPrior prior = marginalize(removed_factors, known, {reduced.states[0].data()});
  std::vector<double*> prior_blocks;
  for (const auto& block : prior.blocks) prior_blocks.push_back(block.data);
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem reduced_problem(options);
  auto prior_factor = std::make_unique<MarginalizationPrior>(std::move(prior));
  reduced_problem.AddResidualBlock(prior_factor.get(), nullptr, prior_blocks);
  for (std::size_t f = 0; f < reduced.factors.size(); ++f) {
    const auto& blocks = reduced.factor_blocks[f];
    if (std::find(blocks.begin(), blocks.end(), 0) == blocks.end()) {
      reduced_problem.AddResidualBlock(reduced.factors[f].get(), nullptr, reduced.pointers(blocks));
    }
  }
  ceres::Solve(solver_options, &reduced_problem, &summary);
  for (int b : {1, 2, 3}) {
    for (std::size_t i = 0; i < full.states[b].size(); ++i) {
      EXPECT_NEAR(reduced.states[b][i], full.states[b][i], 1e-8) << "block " << b << " index " << i;
    }
  }
  // The full problem owns the factors through Ceres by default: release them from the toy to avoid a double free.
  for (auto& factor : full.factors) factor.release();
}

// The factor's Jacobians (constant: the problem is linear), per block, at the toy's states.
std::vector<Eigen::MatrixXd> jacobiansOf(ToyProblem& toy, std::size_t f) {
  const auto& blocks = toy.factor_blocks[f];
  const int rows = toy.factors[f]->num_residuals();
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jacobians(blocks.size());
  std::vector<double*> pointers;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    jacobians[b].resize(rows, static_cast<int>(toy.states[blocks[b]].size()));
    pointers.push_back(jacobians[b].data());
  }
  Eigen::VectorXd residual(rows);
  auto parameters = toy.pointers(blocks);
  toy.factors[f]->Evaluate(parameters.data(), residual.data(), pointers.data());
  return {jacobians.begin(), jacobians.end()};
}

// The response of the reduced problem over [x2 (3), c0 (1)], the second prior and "x2 with the clock", to one of
// the prior's shared-error residuals: its solution's change.
Eigen::Vector4d reducedResponse(ToyProblem& toy, const LinearizedPrior& prior, const Eigen::VectorXd& shared_residual) {
  const auto offset_in_reduced = [&](const double* block) { return block == toy.states[2].data() ? 0 : 3; };
  Eigen::MatrixXd prior_jacobian = Eigen::MatrixXd::Zero(prior.jacobian.rows(), 4);
  int column = 0;
  for (const auto& block : prior.blocks) {
    prior_jacobian.middleCols(offset_in_reduced(block.data), block.ambient_size) =
        prior.jacobian.middleCols(column, block.ambient_size);
    column += block.ambient_size;
  }
  const std::vector<Eigen::MatrixXd> last = jacobiansOf(toy, 5);
  Eigen::MatrixXd last_jacobian(last[0].rows(), 4);
  last_jacobian << last[0], last[1];
  const Eigen::MatrixXd reduced_information =
      prior_jacobian.transpose() * prior_jacobian + last_jacobian.transpose() * last_jacobian;
  return -reduced_information.ldlt().solve(prior_jacobian.transpose() * shared_residual);
}

// The full problem's response: the change of its solution's [x2, c0] when each factor `shifted`'s residual moves by
// its clock column (parameter 1) x its shift, from the normal equations of all the toy's factors (no marginalization
// involved).
Eigen::Vector4d fullResponse(ToyProblem& toy, const std::vector<std::pair<std::size_t, double>>& shifts) {
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(10, 10);
  const int offsets[] = {0, 3, 6, 9};
  for (std::size_t f = 0; f < toy.factors.size(); ++f) {
    const std::vector<Eigen::MatrixXd> jacobians = jacobiansOf(toy, f);
    const auto& blocks = toy.factor_blocks[f];
    for (std::size_t a = 0; a < blocks.size(); ++a) {
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        information.block(offsets[blocks[a]], offsets[blocks[b]], jacobians[a].cols(), jacobians[b].cols()) +=
            jacobians[a].transpose() * jacobians[b];
      }
    }
  }
  Eigen::VectorXd gradient_change = Eigen::VectorXd::Zero(10);
  for (const auto& [shifted, shift] : shifts) {
    const std::vector<Eigen::MatrixXd> jacobians = jacobiansOf(toy, shifted);
    const Eigen::VectorXd residual_change = jacobians[1].col(0) * shift;
    const int first_block = toy.factor_blocks[shifted][0];
    gradient_change.segment(offsets[first_block], 3) += jacobians[0].transpose() * residual_change;
    gradient_change.segment(9, 1) += jacobians[1].transpose() * residual_change;
  }
  const Eigen::VectorXd full = -information.ldlt().solve(gradient_change);
  Eigen::Vector4d response;
  response << full.segment(6, 3), full(9);
  return response;
}

// Marginalizes x0 (with factors 0-2, `shared` on "x0 with the clock"), then x1 (the first prior, factors 3 and 4,
// and factor 6 with `shared_later` if the toy has it), fading the time-correlated records by `first_correlation`
// and `second_correlation` after each.
LinearizedPrior marginalizeTwice(ToyProblem& toy, const std::vector<SharedError>& shared, double first_correlation,
                                 double second_correlation, const std::vector<SharedError>& shared_later = {}) {
  std::vector<MarginalizationBlock> known;
  for (auto& state : toy.states) known.push_back({state.data(), static_cast<int>(state.size()), nullptr});
  std::vector<MarginalizationFactor> first;
  for (std::size_t f : {0, 1, 2}) first.push_back({toy.factors[f].get(), nullptr, toy.pointers(toy.factor_blocks[f])});
  first[1].shared_error_parameter = 1;  // x0 with the clock, blocks {0, 3}: the clock is parameter 1
  first[1].shared_errors = shared;
  LinearizedPrior prior_one = marginalize(first, known, {toy.states[0].data()});
  EXPECT_EQ(prior_one.shared_error_residuals.size(), shared.size());
  decayTimeCorrelatedSharedErrors(&prior_one, first_correlation);
  MarginalizationPrior prior_one_factor(prior_one);
  std::vector<double*> prior_one_blocks;
  for (const auto& block : prior_one.blocks) prior_one_blocks.push_back(block.data);
  std::vector<MarginalizationFactor> second{{&prior_one_factor, nullptr, prior_one_blocks}};
  for (std::size_t f : {3, 4}) second.push_back({toy.factors[f].get(), nullptr, toy.pointers(toy.factor_blocks[f])});
  if (toy.factors.size() > 6) {  // "x1 with the clock": the clock is parameter 1
    second.push_back({toy.factors[6].get(), nullptr, toy.pointers(toy.factor_blocks[6]), 0.0, 1, shared_later});
  }
  LinearizedPrior prior_two = marginalize(second, known, {toy.states[1].data()});
  decayTimeCorrelatedSharedErrors(&prior_two, second_correlation);
  return prior_two;
}

// A persistent error of one sigma on the measurement of "x0 with the clock" (its response: the clock column
// times sigma), marginalized with x0 and then with x1: the two priors' shared-error residuals must move the
// remaining problem's solution (x2 and the clock) exactly as the error moves the full problem's solution.
TEST(Marginalization, SharedErrorResidualsCarryAPersistentErrorThroughTwoMarginalizations) {
  ToyProblem toy(31);
  constexpr int kGroup = 7;
  constexpr double kSigma = 0.7;
  const LinearizedPrior prior_two = marginalizeTwice(toy, {{SharedErrorKind::kPersistent, kGroup, kSigma}}, 0.5, 0.5);
  ASSERT_EQ(prior_two.shared_error_residuals.size(), 1u);
  EXPECT_EQ(prior_two.shared_error_residuals[0].group, kGroup);
  EXPECT_EQ(prior_two.shared_error_residuals[0].kind, SharedErrorKind::kPersistent);
  const Eigen::Vector4d predicted = reducedResponse(toy, prior_two, prior_two.shared_error_residuals[0].residual);
  const Eigen::Vector4d expected = fullResponse(toy, {{1, kSigma}});  // not faded: a persistent error does not decay
  EXPECT_GT(expected.norm(), 1e-3);
  EXPECT_LT((predicted - expected).norm(), 1e-9 * expected.norm())
      << predicted.transpose() << "\n" << expected.transpose();
}

// A Gauss-Markov multipath error on the same measurement, beside its persistent error and a street side's share,
// and the same satellite's multipath again on a measurement of x1 (marginalized second): faded by the correlation
// after each marginalization, each record must move the remaining problem's solution as the errors times the
// correlations since their epochs move the full problem's (the first measurement's by both, the second's by the
// second), each kind and group apart, and the persistent record unfaded. A correlation of 0 removes the
// time-correlated records and keeps the persistent one.
TEST(Marginalization, MultipathRecordsFadeWithTheirCorrelationAndKeepTheirGroups) {
  ToyProblem toy(31);
  std::mt19937 generator(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd on_x1(2, 3), on_clock(2, 1);
  for (int i = 0; i < on_x1.size(); ++i) on_x1(i) = normal(generator);
  for (int i = 0; i < on_clock.size(); ++i) on_clock(i) = normal(generator);
  toy.add({1, 3}, {on_x1, on_clock}, Eigen::Vector2d(1.0, -2.0));  // factor 6: x1 with the clock
  constexpr double kPersistent = 0.7, kMultipath = 1.3, kSide = 0.4, kLaterMultipath = 0.9;
  constexpr double kFirst = 0.8, kSecond = 0.6;
  const std::vector<SharedError> shared{{SharedErrorKind::kPersistent, 7, kPersistent},
                                        {SharedErrorKind::kMultipath, 7, kMultipath},
                                        {SharedErrorKind::kStreetSideMultipath, -1, kSide}};
  const LinearizedPrior prior =
      marginalizeTwice(toy, shared, kFirst, kSecond, {{SharedErrorKind::kMultipath, 7, kLaterMultipath}});
  ASSERT_EQ(prior.shared_error_residuals.size(), 3u);
  for (const auto& entry : prior.shared_error_residuals) {
    std::vector<std::pair<std::size_t, double>> shifts{{1, kPersistent}};
    if (entry.kind == SharedErrorKind::kMultipath) {
      shifts = {{1, kFirst * kSecond * kMultipath}, {6, kSecond * kLaterMultipath}};
    }
    if (entry.kind == SharedErrorKind::kStreetSideMultipath) {
      EXPECT_EQ(entry.group, -1);
      shifts = {{1, kFirst * kSecond * kSide}};
    } else {
      EXPECT_EQ(entry.group, 7);
    }
    const Eigen::Vector4d predicted = reducedResponse(toy, prior, entry.residual);
    const Eigen::Vector4d expected = fullResponse(toy, shifts);
    EXPECT_GT(expected.norm(), 1e-4);
    EXPECT_LT((predicted - expected).norm(), 1e-9 * expected.norm()) << static_cast<int>(entry.kind);
  }
  const LinearizedPrior faded = marginalizeTwice(toy, shared, kFirst, 0.0);
  ASSERT_EQ(faded.shared_error_residuals.size(), 1u);
  EXPECT_EQ(faded.shared_error_residuals[0].kind, SharedErrorKind::kPersistent);
  EXPECT_LT((faded.shared_error_residuals[0].residual - prior.shared_error_residuals[0].residual).norm(),
            1e-12 * prior.shared_error_residuals[0].residual.norm());
}

// Turning the window about the vertical: a whole turn keeps the records, a half turn swaps the street sides' groups
// (the residuals unchanged), a quarter turn drops every time-correlated record and keeps the persistent one.
TEST(Marginalization, StreetSideRecordsFollowATurnOfTheWindow) {
  LinearizedPrior prior;
  const Eigen::Vector3d a(1.0, 2.0, 3.0), b(-1.0, 0.5, 0.0), c(0.2, 0.0, -0.7), d(0.0, 4.0, 1.0);
  prior.shared_error_residuals = {{SharedErrorKind::kPersistent, 7, a},
                                  {SharedErrorKind::kMultipath, 7, b},
                                  {SharedErrorKind::kStreetSideMultipath, -1, c},
                                  {SharedErrorKind::kStreetSideMultipath, 1, d}};
  LinearizedPrior whole = prior;
  turnSharedErrorsAboutVertical(&whole, 2.0 * M_PI);
  ASSERT_EQ(whole.shared_error_residuals.size(), 4u);
  EXPECT_EQ(whole.shared_error_residuals[2].group, -1);
  LinearizedPrior half = prior;
  turnSharedErrorsAboutVertical(&half, -M_PI);
  ASSERT_EQ(half.shared_error_residuals.size(), 4u);
  EXPECT_EQ(half.shared_error_residuals[0].group, 7);
  EXPECT_EQ(half.shared_error_residuals[1].group, 7);
  EXPECT_EQ(half.shared_error_residuals[2].group, 1);
  EXPECT_EQ(half.shared_error_residuals[2].residual, c);
  EXPECT_EQ(half.shared_error_residuals[3].group, -1);
  EXPECT_EQ(half.shared_error_residuals[3].residual, d);
  LinearizedPrior quarter = prior;
  turnSharedErrorsAboutVertical(&quarter, 0.5 * M_PI);
  ASSERT_EQ(quarter.shared_error_residuals.size(), 1u);
  EXPECT_EQ(quarter.shared_error_residuals[0].kind, SharedErrorKind::kPersistent);
  EXPECT_EQ(quarter.shared_error_residuals[0].residual, a);
}

TEST(Marginalization, ManifoldBlocksUseTheirTangentSpace) {
  // A quaternion observed directly, marginalized away from a 1-D block it is coupled with; the prior must be
  // 1 x 3 in the quaternion's tangent space and vanish at the linearization point's optimum.
  ceres::EigenQuaternionManifold manifold;
  double quaternion[4] = {0.0, 0.0, 0.0, 1.0};
  double scalar[1] = {2.0};
  // r = [scalar - 2 ; 3 * (tangent of q relative to identity)], written with the ambient coordinates x, y, z.
  class CoupledFactor final : public ceres::SizedCostFunction<2, 4, 1> {
   public:
    bool Evaluate(double const* const* p, double* r, double** j) const override {
      r[0] = p[1][0] - 2.0 + p[0][2];
      r[1] = 3.0 * p[0][0];
      if (j && j[0]) {
        for (int i = 0; i < 8; ++i) j[0][i] = 0.0;
        j[0][2] = 1.0;
        j[0][4] = 3.0;
      }
      if (j && j[1]) {
        j[1][0] = 1.0;
        j[1][1] = 0.0;
      }
      return true;
    }
  } factor;
  std::vector<MarginalizationBlock> known = {{quaternion, 4, &manifold}, {scalar, 1, nullptr}};
  const LinearizedPrior prior = marginalize({{&factor, nullptr, {quaternion, scalar}}}, known, {scalar});
  ASSERT_EQ(prior.blocks.size(), 1u);
  EXPECT_EQ(prior.tangentSize(), 3);
  MarginalizationPrior cost(prior);
  std::vector<double> residual(cost.num_residuals());
  const double* parameters[] = {quaternion};
  cost.Evaluate(parameters, residual.data(), nullptr);
  for (double value : residual) EXPECT_NEAR(value, 0.0, 1e-12);
  // Ceres's quaternion tangent is Plus(q, d) = [sin|d| d/|d|, cos|d|] * q, so PlusJacobian at the identity is
  // [I; 0]: the tangent x-axis carries 3^2 = 9 from r[1], and the z-axis shares r[0] with the removed scalar,
  // so marginalizing the scalar leaves no information on it.
  const Eigen::MatrixXd information = prior.jacobian.transpose() * prior.jacobian;
  EXPECT_NEAR(information(0, 0), 9.0, 1e-9);
  EXPECT_NEAR(information(2, 2), 0.0, 1e-9);
  EXPECT_NEAR(information(1, 1), 0.0, 1e-12);
}


// A 1-D "pseudorange" z = x0 + x1 (two blocks), marginalizing x0 which also has a plain prior. With a
// robust loss the factor enters the prior with its weight rho'(s) at the estimate passed in, computed here
// from the Cauchy formula rho(s) = c^2 log(1 + s / c^2), rho'(s) = 1 / (1 + s / c^2), independently of the
// loss implementation; below MarginalizationOptions::minimum_robust_weight it is left out entirely.
TEST(Marginalization, RobustFactorsCarryTheirWeightAtTheEstimateOrAreLeftOut) {
  std::vector<double> x0{0.0}, x1{0.0};
  LinearFactor prior_on_x0({Eigen::MatrixXd::Constant(1, 1, 2.0)}, Eigen::VectorXd::Zero(1));  // information 4
  LinearFactor range({Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1)}, Eigen::VectorXd::Constant(1, 10.0));
  constexpr double kScale = 1.0;
  ceres::CauchyLoss cauchy(kScale);
  const std::vector<MarginalizationBlock> known{{x0.data(), 1, nullptr}, {x1.data(), 1, nullptr}};
  std::vector<MarginalizationFactor> factors{{&prior_on_x0, nullptr, {x0.data()}},
                                             {&range, &cauchy, {x0.data(), x1.data()}}};

  // Information on x1 left by marginalizing x0 from factors with information a (prior) and w (range):
  // the Schur complement of [[a + w, w], [w, w]] is w - w^2 / (a + w) = a w / (a + w).
  const auto expected_information = [](double w) { return 4.0 * w / (4.0 + w); };
  for (const double estimate_x1 : {9.0, 7.0, 0.0}) {  // residuals -1, -3, -10 with x0 = 0
    x1[0] = estimate_x1;
    const double squared_residual = std::pow(estimate_x1 - 10.0, 2);
    const double weight = 1.0 / (1.0 + squared_residual / (kScale * kScale));
    const LinearizedPrior prior = marginalize(factors, known, {x0.data()});
    ASSERT_EQ(prior.blocks.size(), 1u);
    const double information = (prior.jacobian.transpose() * prior.jacobian)(0, 0);
    EXPECT_NEAR(information, expected_information(weight), 1e-12) << "x1 = " << estimate_x1;
    EXPECT_EQ(prior.factors_left_out, 0u);
  }

  // At x1 = 0 the weight is 1/101: with a threshold of 0.5 the range factor is an outlier and is left out,
  // and nothing is known about x1 any more (the prior on x0 alone says nothing about it).
  factors[1].minimum_robust_weight = 0.5;
  x1[0] = 0.0;
  const LinearizedPrior without_outlier = marginalize(factors, known, {x0.data()});
  EXPECT_EQ(without_outlier.factors_left_out, 1u);
  EXPECT_TRUE(without_outlier.empty());
  // Near the solution (weight 1/2 at |r| = 1 is not below 0.5) the same factor is kept.
  x1[0] = 9.0;
  const LinearizedPrior with_inlier = marginalize(factors, known, {x0.data()});
  EXPECT_EQ(with_inlier.factors_left_out, 0u);
  ASSERT_FALSE(with_inlier.empty());
  EXPECT_NEAR((with_inlier.jacobian.transpose() * with_inlier.jacobian)(0, 0), expected_information(0.5), 1e-12);
}

// The prior's residual on an orientation is J Log(q_lin^-1 q); its jacobian must be that of this residual wherever
// q is, not only at q_lin. A window aligned at rest holds its yaw in the prior at the arbitrary alignment heading,
// and turns by the whole heading (here 0.95 rad) when the vehicle first moves: with the jacobian of q_lin (M(q)
// without Jr^-1) the gradient of the tilt information pointed the wrong way and Levenberg-Marquardt stalled.
TEST(Marginalization, OrientationPriorJacobianIsExactAwayFromTheLinearizationPoint) {
  imu::OrientationManifold manifold;
  const Eigen::Quaterniond linearization(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -0.1, 1.0).normalized()));
  const Eigen::Quaterniond turned = linearization * imu::quaternionExp(Eigen::Vector3d(0.04, -0.03, 0.95));
  double orientation[4] = {turned.x(), turned.y(), turned.z(), turned.w()};
  LinearizedPrior linearized;
  linearized.blocks = {{orientation, 4, &manifold}};
  linearized.linearization_points = {{linearization.x(), linearization.y(), linearization.z(), linearization.w()}};
  linearized.jacobian = (Eigen::Matrix3d() << 20.0, 1.0, 0.0, 0.5, 18.0, 0.0, 0.0, 0.0, 0.3).finished();  // tilt stiff, yaw weak
  linearized.residual = Eigen::Vector3d(0.1, -0.2, 0.05);
  const MarginalizationPrior prior(linearized);
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> ambient;
  Eigen::Vector3d residual;
  const double* parameters[] = {orientation};
  double* jacobians[] = {ambient.data()};
  ASSERT_TRUE(prior.Evaluate(parameters, residual.data(), jacobians));
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus_jacobian;
  manifold.PlusJacobian(orientation, plus_jacobian.data());
  const Eigen::Matrix3d analytic = ambient * plus_jacobian;  // d r / d (right tangent)
  Eigen::Matrix3d numeric;
  const double step = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d delta = Eigen::Vector3d::Zero(), forward, backward;
    double moved[4];
    const double* moved_parameters[] = {moved};
    delta(k) = step;
    manifold.Plus(orientation, delta.data(), moved);
    prior.Evaluate(moved_parameters, forward.data(), nullptr);
    delta(k) = -step;
    manifold.Plus(orientation, delta.data(), moved);
    prior.Evaluate(moved_parameters, backward.data(), nullptr);
    numeric.col(k) = (forward - backward) / (2.0 * step);
  }
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6) << "analytic\n" << analytic << "\nnumeric\n" << numeric;
}

}  // namespace
}  // namespace rfgo::estimator
