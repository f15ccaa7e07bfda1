// The clustered rows' effects on the newest state (window_cluster_effects.h) on a hand-made window whose answer is
// written out: each pseudorange's multipath error split into its satellite's own share sqrt(1 - s^2) and its street
// side's |s| (s < 0 left), and the marginalization prior's records of each kind of shared error added to the same
// error's effect: persistent to the satellite's persistent effect, multipath to its multipath effect, a street
// side's to that side's. A record of a satellite that is only in the prior makes its own effect.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "estimator/window_cluster_effects.h"

namespace rfgo::estimator::internal {
namespace {

constexpr int kColumns = 12;

Eigen::VectorXd randomVector(int size, std::mt19937* random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = normal(*random);
  return v;
}

ClusteredRow pseudorangeRow(int cluster, double persistent, double multipath, double side, std::mt19937* random) {
  ClusteredRow row;
  row.cluster = cluster;
  row.residual = randomVector(1, random)(0);
  row.bias_response = 1.0;
  row.metre_response = 0.5;
  row.persistent_response = persistent;
  row.multipath_response = multipath;
  row.street_side = side;
  const Eigen::VectorXd jacobian = randomVector(kColumns, random);
  for (int column = 0; column < kColumns; ++column) row.jacobian.emplace_back(column, jacobian(column));
  return row;
}

Eigen::VectorXd denseJacobian(const ClusteredRow& row) {
  Eigen::VectorXd jacobian = Eigen::VectorXd::Zero(kColumns);
  for (const auto& [column, value] : row.jacobian) jacobian(column) += value;
  return jacobian;
}

void expectNear(const Eigen::Matrix<double, 9, 1>& actual, const Eigen::Matrix<double, 9, 1>& expected,
                const char* what) {
  EXPECT_GT(expected.norm(), 1e-3) << what;
  EXPECT_LT((actual - expected).norm(), 1e-12 * expected.norm()) << what << "\n"
                                                                 << actual.transpose() << "\n"
                                                                 << expected.transpose();
}

TEST(WindowClusterEffects, SplitMultipathBySideAndAddThePriorsRecordsToTheSameErrors) {
  std::mt19937 random(17);
  WindowInformation window;
  window.columns = kColumns;
  window.first_requested_column = kColumns - 9;
  const ClusteredRow left = pseudorangeRow(3, 0.5, 0.8, -0.6, &random);   // satellite 3, left of the heading
  const ClusteredRow right = pseudorangeRow(6, 0.4, 1.1, 0.8, &random);   // satellite 6, right
  ClusteredRow doppler = pseudorangeRow(4, 0.0, 0.0, 0.0, &random);       // no shared error
  doppler.bias_response = 0.0;
  window.clustered_rows = {left, right, doppler};
  const Eigen::VectorXd persistent3 = randomVector(kColumns, &random), multipath3 = randomVector(kColumns, &random),
                        multipath9 = randomVector(kColumns, &random), left_side = randomVector(kColumns, &random),
                        right_side = randomVector(kColumns, &random);
  window.prior_shared_error_gradients = {{{SharedErrorKind::kPersistent, 3}, persistent3},
                                         {{SharedErrorKind::kMultipath, 3}, multipath3},
                                         {{SharedErrorKind::kMultipath, 9}, multipath9},
                                         {{SharedErrorKind::kStreetSideMultipath, -1}, left_side},
                                         {{SharedErrorKind::kStreetSideMultipath, 1}, right_side}};
  Eigen::MatrixXd x(kColumns, 9);
  for (int c = 0; c < 9; ++c) x.col(c) = randomVector(kColumns, &random);

  const ClusterEffects effects = clusterEffects(window, x, true);
  using Effect = Eigen::Matrix<double, 9, 1>;
  const Effect v_left = x.transpose() * denseJacobian(left), v_right = x.transpose() * denseJacobian(right),
               v_doppler = x.transpose() * denseJacobian(doppler);
  expectNear(effects.multipath_effects.at(3), std::sqrt(1.0 - 0.36) * 0.8 * v_left + x.transpose() * multipath3,
             "satellite 3's multipath");
  expectNear(effects.multipath_effects.at(6), std::sqrt(1.0 - 0.64) * 1.1 * v_right, "satellite 6's multipath");
  expectNear(effects.multipath_effects.at(9), x.transpose() * multipath9, "satellite 9's multipath, prior only");
  expectNear(effects.persistent_effects.at(3), 0.5 * v_left + x.transpose() * persistent3, "satellite 3's persistent");
  expectNear(effects.persistent_effects.at(6), 0.4 * v_right, "satellite 6's persistent");
  EXPECT_EQ(effects.persistent_effects.count(9), 0u) << "a multipath record is not a persistent one";
  expectNear(effects.left_side, 0.6 * 0.8 * v_left + x.transpose() * left_side, "left side");
  expectNear(effects.right_side, 0.8 * 1.1 * v_right + x.transpose() * right_side, "right side");
  const Eigen::Matrix<double, 9, 9> independent = (0.25 + 0.64) * v_left * v_left.transpose() +
                                                  (0.16 + 1.21) * v_right * v_right.transpose();
  EXPECT_LT((effects.shared_independent - independent).norm(), 1e-12 * independent.norm());
  const Eigen::Matrix<double, 9, 9> model =
      v_left * v_left.transpose() + v_right * v_right.transpose() + v_doppler * v_doppler.transpose();
  EXPECT_LT((effects.model - model).norm(), 1e-12 * model.norm());
  expectNear(effects.scores.at(4), doppler.residual * v_doppler, "the Doppler's score");
  EXPECT_EQ(effects.multipath_effects.count(4), 0u) << "a row without a bias response has no shared error";
  expectNear(effects.metre_effects.at(3), 0.5 * v_left, "satellite 3's metre response");
}

}  // namespace
}  // namespace rfgo::estimator::internal
