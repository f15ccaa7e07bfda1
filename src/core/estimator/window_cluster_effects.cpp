#include "window_cluster_effects.h"

namespace rfgo::estimator::internal {

ClusterEffects clusterEffects(const WindowInformation& window, const Eigen::MatrixXd& x, bool metre) {
  ClusterEffects effects;
  using Effect = Eigen::Matrix<double, 9, 1>;
  const auto add = [](std::map<int, Effect>* sums, int cluster, const Effect& v) {
    auto [entry, inserted] = sums->emplace(cluster, Effect::Zero());
    entry->second += v;
  };
  for (const ClusteredRow& row : window.clustered_rows) {
    Effect v = Effect::Zero();
    for (const auto& [column, value] : row.jacobian) v += value * x.row(column).transpose();
    effects.model += v * v.transpose();
    add(&effects.scores, row.cluster, row.residual * v);
    if (row.bias_response == 0.0) continue;
    add(&effects.bias_effects, row.cluster, row.bias_response * v);
    if (metre) add(&effects.metre_effects, row.cluster, row.metre_response * v);
    const double shared2 = row.persistent_response * row.persistent_response +
                           row.multipath_response * row.multipath_response;
    if (shared2 == 0.0) continue;
    add(&effects.persistent_effects, row.cluster, row.persistent_response * v);
    const StreetSideSplit split = streetSideSplit(row.street_side);
    add(&effects.multipath_effects, row.cluster, split.own * row.multipath_response * v);
    (split.side < 0 ? effects.left_side : effects.right_side) += split.shared * row.multipath_response * v;
    effects.shared_independent += shared2 * v * v.transpose();
  }
  // The prior's records of the same errors in the epochs it marginalized (its multipath ones faded with time).
  for (const auto& [key, gradient] : window.prior_shared_error_gradients) {
    const auto& [kind, group] = key;
    const Effect effect = x.transpose() * gradient;
    if (kind == SharedErrorKind::kPersistent) add(&effects.persistent_effects, group, effect);
    if (kind == SharedErrorKind::kMultipath) add(&effects.multipath_effects, group, effect);
    if (kind == SharedErrorKind::kStreetSideMultipath) (group < 0 ? effects.left_side : effects.right_side) += effect;
  }
  return effects;
}

}  // namespace rfgo::estimator::internal
