#pragma once
/// @file benchmark_methods.h
/// The methods of the paper's comparison and how rfgo_benchmark runs each of them on the same data:
///   WLS            plain weighted least squares SPP per epoch (gnss::solveSpp, no IRLS, no RAIM: the paper's WLS)
///   RTKLIB SPP     rnx2rtkp -p 0 on the same files, when /usr/bin/rnx2rtkp exists (its own availability)
///   EKF, EKF-<k>   the tightly coupled error-state EKF (baselines/tc_ekf.h), L2 or robustly reweighted
///   SFGO, FGO-<k>, RFGO, RFGO adaptive
///                  the sliding window (app::runReplay) with the loss l2 / huber / cauchy / tukey / barron /
///                  barron with the online α; "N=10" variants change only the window size
///   SFGO+TDCP, RFGO+TDCP
///                  SFGO and RFGO with the time-differenced carrier-phase factors (the configuration's
///                  carrier_phase settings, enabled); every other row runs without carrier phase, as in the paper
///   RFGO+NHC, RFGO+wheel+NHC
///                  RFGO with the vehicle constraints (non-holonomic; and the wheel speed), only on data with a
///                  wheel-speed file (a vehicle): every other row runs without them
///   LC FGO         the sliding window with position/velocity factors from the SPP fix (loosely coupled)
///   batch SFGO / batch RFGO
///                  the whole trajectory in one Ceres problem (baselines/batch_factor_graph.h), initialized
///                  from the SFGO sliding-window run
/// Every method gets the same EstimatorOptions (the dataset's YAML): models, masks, noise, initialization;
/// the EKF and the batch also their own `baselines` settings.

#include <functional>
#include <string>
#include <vector>

#include "rfgo/baselines/baseline_options.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/gnss/ephemeris.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/imu_sample.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::app {

enum class MethodKind { kWls, kRtklibSpp, kEkf, kSlidingWindow, kLooselyCoupled, kBatch };

struct BenchmarkMethod {
  std::string name;                         ///< row name in the tables and legends
  MethodKind kind = MethodKind::kSlidingWindow;
  std::string loss = "barron";              ///< pseudorange loss (l2 = none); EKF: l2 = plain EKF
  double alpha = -0.75, scale = 1.2;        ///< Barron α and the kernel scale (whitened units)
  bool adaptive = false;                    ///< online α (sliding window)
  int window_size = 0;                      ///< 0: the configuration's
  bool carrier_phase = false;               ///< TDCP factors (sliding window); the paper's rows have none
  /// With `adaptive`: how the loss adapts (the online Barron α, or the fitted line-of-sight / outlier mixture).
  estimator::AdaptiveShapeOptions::Method adaptive_method = estimator::AdaptiveShapeOptions::Method::kTruncatedLikelihood;
  bool non_holonomic = false, wheel_speed = false;  ///< vehicle constraints (sliding window); the paper's rows have none
};

/// The data every method runs on (already restricted to the evaluation span).
struct BenchmarkData {
  std::vector<gnss::ObservationEpoch> epochs;
  gnss::NavigationData navigation;
  std::vector<imu::ImuSample> imu_samples;   ///< stamps as recorded (imu_time_offset_s not applied)
  std::vector<vehicle::WheelSpeedSample> wheel_speed;  ///< empty: not a vehicle with wheel odometry
  std::string observation_path;              ///< for RTKLIB
  std::vector<std::string> navigation_paths;
};

struct MethodRun {
  BenchmarkMethod method;
  std::vector<estimator::EpochSolution> solutions;  ///< in output order (valid or not)
  /// CPU time of the running thread per processed epoch [s]: IMU handling + the epoch's estimation, from one
  /// processed epoch to the next (batch: CPU time of construction + solve / nodes; RTKLIB: wall time / solutions).
  std::vector<double> epoch_time_s;
  double total_time_s = 0.0;                        ///< wall time of the whole run [s]
  std::string note;                                 ///< e.g. why a method did not run
};

/// The paper's rows (WLS, RTKLIB SPP, EKF, robust EKF, LC FGO, SFGO, FGO-Huber/Cauchy/Tukey, RFGO fixed,
/// RFGO adaptive, N = 10 variants of SFGO and RFGO, batch SFGO and batch RFGO), with the fixed kernels at the
/// configuration's scale. `with_batch`: include the batch rows (slow on long data).
std::vector<BenchmarkMethod> paperMethods(const estimator::EstimatorOptions& options, bool with_batch);

/// The rows with the vehicle constraints (RFGO+NHC, RFGO+wheel+NHC), for data with wheel odometry.
std::vector<BenchmarkMethod> vehicleMethods(const estimator::EstimatorOptions& options);

/// Called after every epoch with (epochs done, epochs total).
using MethodProgress = std::function<void(std::size_t, std::size_t)>;

/// Runs one method. `baseline_options` are the EKF's and the batch's own settings (the configuration's
/// `baselines` section); `initial` is the run the batch starts from (the SFGO run); `work_directory` holds
/// RTKLIB's files. Throws std::runtime_error when a required input is missing.
MethodRun runMethod(const BenchmarkMethod& method, const BenchmarkData& data, const estimator::EstimatorOptions& options,
                    const baselines::BaselineOptions& baseline_options, const MethodRun* initial,
                    const std::string& work_directory, const MethodProgress& progress = {});

/// The estimator options of a sliding-window / EKF method: `options` with the method's loss, α, window.
estimator::EstimatorOptions methodOptions(const BenchmarkMethod& method, const estimator::EstimatorOptions& options);

}  // namespace rfgo::app
