// The m-estimators against Ceres's own losses and finite differences; the factory and the adjustable
// loss in a real Ceres problem whose kernel changes between solves.
#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <cmath>
#include <functional>
#include <vector>

#include "rfgo/robust/robust_kernels.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::robust {
namespace {

std::vector<double> squaredResiduals() {
  std::vector<double> values = {0.0};
  for (int i = -40; i <= 32; ++i) values.push_back(std::pow(10.0, i / 4.0));
  return values;
}

// absolute_tolerance covers Ceres's own rounding (CauchyLoss evaluates log(1 + s/a²) without log1p).
void expectSameLoss(const ceres::LossFunction& expected, const RobustKernelOptions& options, double tolerance,
                    double absolute_tolerance = 0.0) {
  for (double s : squaredResiduals()) {
    double reference[3];
    double ours[3];
    expected.Evaluate(s, reference);
    evaluateKernel(options, s, ours);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ours[k], reference[k], tolerance * (std::fabs(reference[k]) + 1e-300) + absolute_tolerance)
          << kernelName(options.type) << " s=" << s << " k=" << k;
    }
  }
}

TEST(RobustKernels, MatchCeresHuberCauchyTukey) {
  for (double a : {0.5, 1.345, 4.6851}) {
    expectSameLoss(ceres::HuberLoss(a), makeKernelOptions("huber", 0.0, a), 1e-14);
    expectSameLoss(ceres::CauchyLoss(a), makeKernelOptions("cauchy", 0.0, a), 1e-13, 4e-16 * a * a);
    expectSameLoss(ceres::TukeyLoss(a), makeKernelOptions("tukey", 0.0, a), 1e-12, 4e-16 * a * a);
    expectSameLoss(ceres::TrivialLoss(), makeKernelOptions("l2"), 0.0);
  }
}

TEST(RobustKernels, PaperEquations3To5) {
  // The Ceres cost ½ρ(r²) must be the paper's ζ(r).
  const double a = 1.7;
  for (double r : {0.0, 0.3, 1.0, 1.69, 1.71, 3.0, 40.0}) {
    double out[3];
    evaluateHuber(r * r, a, out);
    const double huber = std::fabs(r) <= a ? 0.5 * r * r : a * std::fabs(r) - 0.5 * a * a;
    EXPECT_NEAR(0.5 * out[0], huber, 1e-13);
    evaluateTukey(r * r, a, out);
    const double tukey = std::fabs(r) <= a ? a * a / 6 * (1 - std::pow(1 - r * r / (a * a), 3)) : a * a / 6;
    EXPECT_NEAR(0.5 * out[0], tukey, 1e-13);
    evaluateCauchy(r * r, a, out);
    EXPECT_NEAR(0.5 * out[0], a * a / 2 * std::log(1 + r * r / (a * a)), 1e-13);
  }
}

TEST(RobustKernels, DerivativesMatchFiniteDifferencesAndStayFinite) {
  for (const std::string& name : kernelNames()) {
    const RobustKernelOptions options = makeKernelOptions(name, -0.75, 1.3);
    for (double s : squaredResiduals()) {
      double out[3];
      evaluateKernel(options, s, out);
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(out[k])) << name << " s=" << s;
      for (double huge : {1e200, std::numeric_limits<double>::max()}) {
        double far[3];
        evaluateKernel(options, huge, far);
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(far[k])) << name << " s=" << huge;
      }
      if (s == 0.0) {
        EXPECT_EQ(out[0], 0.0) << name;
        EXPECT_NEAR(out[1], 1.0, 1e-15) << name;  // unit curvature: Barron is scaled like every kernel
        continue;
      }
      const double a2 = 1.3 * 1.3;
      // Huber and Tukey have a kink in ρ'' at s = a²: skip that neighbourhood.
      if ((name == "huber" || name == "tukey") && std::fabs(s - a2) < 0.01 * a2) continue;
      const double h_wanted = 1e-4 * std::min(s, a2);
      const double h = (s + h_wanted) - s;
      auto at = [&](double x, int k) {
        double value[3];
        evaluateKernel(options, x, value);
        return value[k];
      };
      const double fd1 = (at(s + h, 0) - at(s - h, 0)) / (2 * h);
      const double fd2 = (at(s + h, 1) - at(s - h, 1)) / (2 * h);
      // Central differences: truncation ~h²·|ρ'''|/6, rounding ~eps·|f|/h.
      EXPECT_NEAR(out[1], fd1, 1e-6 * std::fabs(out[1]) + 1e-14 * out[0] / h + 1e-300) << name << " s=" << s;
      EXPECT_NEAR(out[2], fd2, 1e-6 * std::fabs(out[2]) + 1e-14 * out[1] / h + 1e-300) << name << " s=" << s;
    }
  }
}

TEST(RobustLossFactory, NamesAndValidation) {
  for (const std::string& name : kernelNames()) EXPECT_EQ(kernelName(kernelTypeFromName(name)), name);
  EXPECT_EQ(kernelTypeFromName("Geman-McClure"), KernelType::kGemanMcClure);
  EXPECT_EQ(kernelTypeFromName("NONE"), KernelType::kL2);
  EXPECT_EQ(kernelTypeFromName("charbonnier"), KernelType::kPseudoHuber);
  EXPECT_THROW(kernelTypeFromName("hubber"), std::invalid_argument);
  EXPECT_THROW(makeKernelOptions("huber", 0.0, -1.0), std::invalid_argument);
  EXPECT_THROW(makeKernelOptions("barron", std::nan(""), 1.0), std::invalid_argument);
  RobustLoss loss;
  EXPECT_THROW(loss.setScale(0.0), std::invalid_argument);
  const auto huber = makeRobustLoss("huber", 0.0, 2.0);
  double out[3];
  huber->Evaluate(16.0, out);
  EXPECT_DOUBLE_EQ(out[0], 2.0 * 2.0 * 4.0 - 4.0);
  EXPECT_THROW(makeRobustLoss("nope"), std::invalid_argument);
}

// Robust line fit y = m·x + q with gross outliers; the same Problem is re-solved after changing the kernel.
struct LineResidual {
  LineResidual(double x, double y) : x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* const line, T* residual) const {
    residual[0] = T(y_) - (line[0] * T(x_) + line[1]);
    return true;
  }
  double x_, y_;
};

TEST(RobustLossFactory, KernelChangesBetweenSolvesWithoutRebuildingTheProblem) {
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  RobustLoss loss(makeKernelOptions("l2"));
  double line[2] = {0.0, 0.0};
  for (int i = 0; i < 40; ++i) {
    const double x = 0.25 * i;
    const double noise = 0.05 * std::sin(1.7 * i);
    const double outlier = (i % 5 == 0) ? 30.0 : 0.0;  // 20 % gross outliers, all positive
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LineResidual, 1, 2>(
                                 new LineResidual(x, 2.0 * x + 1.0 + noise + outlier)),
                             &loss, line);
  }
  ceres::Solver::Options solver_options;
  solver_options.max_num_iterations = 100;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  const double l2_offset_error = std::fabs(line[1] - 1.0);
  EXPECT_GT(l2_offset_error, 3.0) << "L2 is pulled by the outliers";

  for (const RobustKernelOptions& options :
       {makeKernelOptions("barron", -2.0, 0.2), makeKernelOptions("tukey", 0.0, 0.5),
        makeKernelOptions("barron", -0.75, 0.2), makeKernelOptions("welsch", 0.0, 0.3)}) {
    loss.setOptions(options);
    ceres::Solve(solver_options, &problem, &summary);
    EXPECT_NEAR(line[0], 2.0, 0.02) << kernelName(options.type) << " alpha=" << options.alpha;
    EXPECT_NEAR(line[1], 1.0, 0.1) << kernelName(options.type) << " alpha=" << options.alpha;
  }
}

// The weight a loss gives, on average, to residuals that follow their model, E[rho'(z^2)] for z ~ N(0, 1), against
// closed forms: 1 for L2; Cauchy (rho' = 1 / (1 + z^2/a^2)) a sqrt(pi/2) exp(a^2/2) erfc(a/sqrt 2); Huber
// (rho' = min(1, a/|z|)) erf(a/sqrt 2) + a E1(a^2/2) / sqrt(2 pi), E1 the exponential integral.
TEST(RobustKernels, ExpectedWeightOfModelResidualsMatchesClosedForms) {
  EXPECT_NEAR(expectedWeightOfModelResiduals(RobustLoss(makeKernelOptions("l2"))), 1.0, 1e-9);
  for (double a : {0.5, 1.0, 2.0}) {
    const double cauchy = a * std::sqrt(M_PI / 2.0) * std::exp(0.5 * a * a) * std::erfc(a / std::sqrt(2.0));
    EXPECT_NEAR(expectedWeightOfModelResiduals(RobustLoss(makeKernelOptions("cauchy", 0.0, a))), cauchy, 1e-6) << a;
    const double huber = std::erf(a / std::sqrt(2.0)) - a * std::expint(-0.5 * a * a) / std::sqrt(2.0 * M_PI);
    EXPECT_NEAR(expectedWeightOfModelResiduals(RobustLoss(makeKernelOptions("huber", 0.0, a))), huber, 1e-4) << a;
  }
}

}  // namespace
}  // namespace rfgo::robust
