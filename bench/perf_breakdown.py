#!/usr/bin/env python3
"""Where a replay's time goes, from a perf profile: the flat (self-time) profile of `perf report` grouped by
symbol name into residual/Jacobian evaluation, the linear solver (and the LM steps around it), problem
construction, marginalization, IMU preintegration, input/output, and the rest.

Usage: perf record -F 499 -o perf.data rfgo_replay ...; bench/perf_breakdown.py perf.data [perf.data ...]

With a call-graph profile (perf record --call-graph dwarf), it also prints the inclusive share of the
estimator's stages (the Ceres solve and inside it the linear solver and the residual/Jacobian evaluation; the
covariance; problem construction; marginalization; preintegration; reading the inputs), which the flat
grouping cannot tell apart (the covariance's sparse QR runs in the same SuiteSparse as the solver).
"""
import re
import subprocess
import sys

GROUPS = [
    ("residuals+Jacobians", r"Factor::Evaluate|modelledRange|rotateByQuaternion|ResidualBlock::Evaluate|ProgramEvaluator|"
     r"BlockEvaluatePreparer|BlockJacobianWriter|Corrector|[Bb]arron|log1p|expm1|__exp|__log|__pow|IsArrayValid|"
     r"InvalidateEvaluation|MarginalizationPrior::Evaluate|RobustLoss|LossFunction|Manifold|Quaternion|"
     r"evaluateKernel|OrientationManifold"),
    ("linear solver", r"InnerProductComputer|cholmod|SparseNormalCholesky|SparseCholesky|BlockSparseMatrix|"
     r"TypedLinearSolver|CompressedRowSparseMatrix|SchurEliminator|DenseSchur|gebp|gemm|gemv|triangular|"
     r"LevenbergMarquardtStrategy|TrustRegion|LineSearch|Minimizer|amd_|camd|colamd|metis|SuiteSparse|"
     r"ScaleColumns|SquaredColumnNorm|Dogleg|libcholmod|libamd|libcamd|libcolamd|libccolamd|libmetis|libblas|"
     r"liblapack|libopenblas|libsuitesparse"),
    ("problem construction", r"AddResidualBlock|AddParameterBlock|ProblemImpl|Program::|Preprocess|"
     r"ParameterBlock|buildProblem|SetManifold|SetParameterBlockConstant|ReorderProgram|OrderingAnalysis|"
     r"ComputeRecursive|_Rb_tree|HashTable|hash|unordered|ResidualBlock::ResidualBlock|EvaluationCallback"),
    ("marginalization", r"marginaliz|SelfAdjointEigenSolver|tridiagonal|Eigen::internal::.*eigen|householder"),
    ("IMU preintegration", r"rfgo::imu::|Preintegration"),
    ("input/output", r"Rinex|ImuCsv|ReplayOutputWriter|write|snprintf|vfprintf|strtod|istream|getline|ostream"),
    ("memory", r"malloc|free|unlink_chunk|operator new|operator delete|memcpy|memset|memmove"),
]


def profile(path):
    text = subprocess.run(["perf", "report", "-i", path, "--no-children", "--sort", "dso,symbol", "--stdio", "-g", "none"],
                          capture_output=True, text=True, check=True).stdout
    rows = []
    for line in text.splitlines():
        match = re.match(r"\s+([0-9.]+)%\s+(\S+)\s+\[[.k]\]\s+(.*?)\s*$", line)
        if match:  # "library symbol": stripped libraries (cholmod) still count by their name
            rows.append((float(match.group(1)), match.group(2) + " " + match.group(3)))
    return rows


STAGES = [
    ("Ceres solve (all)", "ceres::Solver::Solve"),
    ("  linear solver", "ceres::internal::TypedLinearSolver<ceres::internal::BlockSparseMatrix>::Solve"),
    ("  residuals+Jacobians", "ceres::internal::ProgramEvaluator<ceres::internal::BlockEvaluatePreparer"),
    ("  preprocessing", "ceres::internal::TrustRegionPreprocessor::Preprocess"),
    ("covariance", "rfgo::estimator::internal::newestKeyframeCovariance"),
    ("problem construction", "rfgo::estimator::internal::buildProblem"),
    ("marginalization", "rfgo::estimator::internal::EstimatorCore::marginalizeOldest"),
    ("IMU preintegration", "rfgo::imu::preintegrateBuffer"),
    ("reading RINEX", "rfgo::gnss::RinexObservationReader::Impl::next"),
    ("reading the IMU CSV", "rfgo::imu::ImuCsvReader::next"),
]


def inclusive(path):
    """Inclusive (children) share of each stage; empty without call graphs."""
    text = subprocess.run(["perf", "report", "-i", path, "--children", "--sort", "symbol", "--stdio", "-g", "none"],
                          capture_output=True, text=True, check=True).stdout
    shares = {}
    for line in text.splitlines():
        match = re.match(r"\s+([0-9.]+)%\s+([0-9.]+)%\s+\[[.k]\]\s+(.*?)\s*$", line)
        if not match:
            continue
        for name, prefix in STAGES:
            if match.group(3).startswith(prefix) and name not in shares:
                shares[name] = float(match.group(1))
    return shares


for path in sys.argv[1:]:
    totals = {name: 0.0 for name, _ in GROUPS}
    totals["other"] = 0.0
    for percent, symbol in profile(path):
        for name, pattern in GROUPS:
            if re.search(pattern, symbol):
                totals[name] += percent
                break
        else:
            totals["other"] += percent
    print(path)
    for name, percent in totals.items():
        print(f"  {name:22s} {percent:6.1f} %")
    stages = inclusive(path)
    if stages and stages.get("Ceres solve (all)", 0.0) > 0.0:
        print("  inclusive, by stage (call graph):")
        for name, _ in STAGES:
            print(f"  {name:22s} {stages.get(name, 0.0):6.1f} %")
