#include "window_variance_factor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rfgo::estimator::internal {

InverseOnFactorPattern::InverseOnFactorPattern(const Factor& factor)
    : strictly_lower_(factor.matrixL().nestedExpression()),
      values_(static_cast<std::size_t>(strictly_lower_.nonZeros()), 0.0),
      diagonal_(Eigen::VectorXd::Zero(strictly_lower_.cols())) {
  std::vector<double> sums(static_cast<std::size_t>(strictly_lower_.rows()), 0.0);
  for (Eigen::Index j = strictly_lower_.cols() - 1; j >= 0; --j) computeColumn(j, factor.vectorD(), &sums);
}

Eigen::Index InverseOnFactorPattern::find(Eigen::Index row, Eigen::Index column) const {
  const int* rows = strictly_lower_.innerIndexPtr();
  const int* begin = rows + strictly_lower_.outerIndexPtr()[column];
  const int* end = rows + strictly_lower_.outerIndexPtr()[column + 1];
  const int* found = std::lower_bound(begin, end, static_cast<int>(row));  // a column's rows are ascending
  return found != end && *found == row ? found - rows : -1;
}

double InverseOnFactorPattern::at(Eigen::Index i, Eigen::Index j) const {
  if (i == j) return diagonal_(i);
  const Eigen::Index index = i > j ? find(i, j) : find(j, i);
  return index >= 0 ? values_[static_cast<std::size_t>(index)] : 0.0;
}

// Column j from the columns after it. The rows a < b of L's column j form a clique of the factor's pattern (b is
// in column a's rows), so each pair's Z_ba is read once, by walking column a's rows beside column j's, and serves
// both sums: sum_a += Z_ba L_bj and sum_b += Z_ba L_aj.
void InverseOnFactorPattern::computeColumn(Eigen::Index j, const Eigen::VectorXd& pivots, std::vector<double>* sums) {
  const int* rows = strictly_lower_.innerIndexPtr();
  const double* lower = strictly_lower_.valuePtr();
  const int* outer = strictly_lower_.outerIndexPtr();
  Eigen::Index first = outer[j];
  while (first < outer[j + 1] && rows[first] <= j) ++first;  // the strict lower part only
  const Eigen::Index last = outer[j + 1];
  for (Eigen::Index p = first; p < last; ++p) (*sums)[rows[p]] = diagonal_(rows[p]) * lower[p];
  for (Eigen::Index p = first; p < last; ++p) {
    const int a = rows[p];
    Eigen::Index q = p + 1;  // column j's rows after a
    for (Eigen::Index s = outer[a]; s < outer[a + 1] && q < last; ++s) {
      while (q < last && rows[q] < rows[s]) ++q;
      if (q == last || rows[q] != rows[s]) continue;
      const double z = values_[static_cast<std::size_t>(s)];  // Z_ba, b = rows[s]
      (*sums)[a] += z * lower[q];
      (*sums)[rows[q]] += z * lower[p];
    }
  }
  double diagonal = 1.0 / pivots(j);
  for (Eigen::Index p = first; p < last; ++p) {
    const double z = -(*sums)[rows[p]];
    values_[static_cast<std::size_t>(p)] = z;
    diagonal -= lower[p] * z;
  }
  diagonal_(j) = diagonal;
}

std::vector<double> clusteredRowLeverages(const WindowInformation& window, const Factor& factor,
                                          const Eigen::VectorXd& scale) {
  const InverseOnFactorPattern inverse(factor);  // of the scaled information S H S
  std::vector<double> leverages;
  leverages.reserve(window.clustered_rows.size());
  for (const ClusteredRow& row : window.clustered_rows) {
    if (!std::isfinite(row.model_residual)) {
      leverages.push_back(std::numeric_limits<double>::quiet_NaN());  // not a pseudorange row
      continue;
    }
    double leverage = 0.0;  // j^T H^-1 j = (S j)^T (S H S)^-1 (S j)
    for (const auto& [a, value_a] : row.jacobian) {
      for (const auto& [b, value_b] : row.jacobian) {
        leverage += scale(a) * value_a * inverse.at(a, b) * scale(b) * value_b;
      }
    }
    leverages.push_back(leverage);
  }
  return leverages;
}

double pseudorangeVarianceFactor(const WindowInformation& window, const Factor& factor, const Eigen::VectorXd& scale) {
  const std::vector<double> leverages = clusteredRowLeverages(window, factor, scale);
  std::vector<double> studentized;
  for (std::size_t k = 0; k < window.clustered_rows.size(); ++k) {
    const ClusteredRow& row = window.clustered_rows[k];
    if (!std::isfinite(row.model_residual) || !(leverages[k] <= 0.99)) continue;
    studentized.push_back(std::abs(row.model_residual) / std::sqrt(1.0 - std::max(leverages[k], 0.0)));
  }
  if (studentized.empty()) return 1.0;
  const auto middle = studentized.begin() + static_cast<std::ptrdiff_t>(studentized.size() / 2);
  std::nth_element(studentized.begin(), middle, studentized.end());
  double median = *middle;
  if (studentized.size() % 2 == 0) median = 0.5 * (median + *std::max_element(studentized.begin(), middle));
  const double scale_estimate = 1.4826 * median;  // 1 / Phi^-1(3/4): the normal's sigma from the median |z|
  return std::max(1.0, scale_estimate * scale_estimate);
}

}  // namespace rfgo::estimator::internal
