// The Q column of rfgo_replay's RTKLIB .pos output says what went into each solution: 5 a GNSS-only fix, 4 fused
// GNSS/IMU (DEGRADED ones too), 7 dead reckoning (no GNSS: an outage bridged by the IMU or the vehicle
// constraints, a prediction to a missing epoch), and the record read back carries it.
#include <gtest/gtest.h>

#include <sstream>

#include "rfgo/app/replay_outputs.h"
#include "rfgo/common/geodesy.h"
#include "rfgo/eval/rtklib_pos.h"

namespace rfgo::app {
namespace {

estimator::EpochSolution solutionWith(estimator::EstimatorState state, estimator::StatusReason reason, bool gnss_only) {
  estimator::EpochSolution solution;
  solution.valid = true;
  solution.time = gnss::GnssTime::fromGpsWeekSeconds(2300, 352800.0);
  solution.position_geodetic = geodesy::Geodetic{geodesy::degToRad(22.3), geodesy::degToRad(114.2), 10.0};
  solution.position_std_enu_m = Eigen::Vector3d(1.0, 1.0, 2.0);
  solution.gnss_only = gnss_only;
  estimator::describeSolution(state, reason, "", &solution);
  return solution;
}

int writtenQuality(const estimator::EpochSolution& solution) {
  std::stringstream stream;
  writePosFileHeader(stream, "barron");
  writePosFileRecord(stream, solution);
  const eval::RtklibPosFile file = eval::readRtklibPos(stream, "test.pos");
  EXPECT_EQ(file.records.size(), 1u);
  return file.records.empty() ? -1 : file.records.front().quality;
}

TEST(PosFileQuality, SaysWhatWentIntoEachSolution) {
  using estimator::EstimatorState;
  using estimator::StatusReason;
  EXPECT_EQ(writtenQuality(solutionWith(EstimatorState::kAligning, StatusReason::kAligningWaitingForMotion, true)),
            eval::kQualitySingle);
  EXPECT_EQ(writtenQuality(solutionWith(EstimatorState::kRunning, StatusReason::kTracking, false)), eval::kQualityDgps);
  EXPECT_EQ(writtenQuality(solutionWith(EstimatorState::kDegraded, StatusReason::kSolveNotConverged, false)),
            eval::kQualityDgps);
  EXPECT_EQ(writtenQuality(solutionWith(EstimatorState::kDegraded, StatusReason::kGnssOutage, false)),
            eval::kQualityDeadReckoning);
  EXPECT_EQ(writtenQuality(solutionWith(EstimatorState::kDegraded, StatusReason::kGnssOutageVehicleConstrained, false)),
            eval::kQualityDeadReckoning);
  EXPECT_EQ(writtenQuality(solutionWith(EstimatorState::kDegraded, StatusReason::kPredictedThroughOutage, false)),
            eval::kQualityDeadReckoning);
}

}  // namespace
}  // namespace rfgo::app
