// The epoch sequencer that both rfgo_node and the offline replay drive: IMU lead, wall-time wait limit,
// IMU-only outputs on the epoch grid across GNSS gaps, out-of-order inputs, the IMU time offset and flush.
// Runs the real estimator on the exact synthetic drive.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rfgo/estimator/epoch_sequencer.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {

EstimatorOptions exactOptions(const test::SyntheticDrive& drive) {
  EstimatorOptions options;
  options.spp.measurement.apply_ionosphere = false;
  options.spp.measurement.apply_troposphere = false;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 10;
  options.solver.max_solver_time_s = 1e9;  // iteration limit only: results comparable bit for bit
  return options;
}

gnss::NavigationData navigationOf(const test::SyntheticDrive& drive) {
  gnss::NavigationData navigation;
  navigation.kepler = drive.ephemerides;
  return navigation;
}

double positionError(const test::SyntheticDrive& drive, const EpochSolution& solution) {
  const geodesy::LocalEnuFrame truth(drive.origin);
  return (truth.ecefToEnu(solution.position_ecef_m) - drive.positionEnu(solution.time - drive.start)).norm();
}

/// Pushes the drive in time order (an epoch before the IMU samples of its time) with the data time as the
/// clock, as the offline replay does, and flushes at the end.
std::vector<EpochSolution> runInTimeOrder(EpochSequencer* sequencer, const std::vector<gnss::ObservationEpoch>& epochs,
                                          const std::vector<imu::ImuSample>& imu, double imu_offset_s = 0.0) {
  std::vector<EpochSolution> outputs;
  const auto append = [&](const std::vector<EpochSolution>& released) {
    outputs.insert(outputs.end(), released.begin(), released.end());
  };
  std::size_t e = 0;
  for (const imu::ImuSample& sample : imu) {
    const double t = sample.time_s + imu_offset_s;
    while (e < epochs.size() && epochs[e].time.gpsSeconds() <= t) {
      sequencer->addEpoch(epochs[e], epochs[e].time.gpsSeconds());
      append(sequencer->release(epochs[e++].time.gpsSeconds()));
    }
    sequencer->addImu(sample);
    append(sequencer->release(t));
  }
  for (; e < epochs.size(); ++e) sequencer->addEpoch(epochs[e], epochs[e].time.gpsSeconds());
  append(sequencer->flush());
  return outputs;
}

void expectSameSolutions(const std::vector<EpochSolution>& a, const std::vector<EpochSolution>& b, double tolerance_m) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].time, b[i].time) << i;
    EXPECT_EQ(a[i].state, b[i].state) << i;
    EXPECT_EQ(a[i].valid, b[i].valid) << i;
    EXPECT_LE((a[i].position_ecef_m - b[i].position_ecef_m).norm(), tolerance_m) << i;
  }
}

class EpochSequencerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    drive_.duration_s = 20.0;
    drive_.generate();
  }
  test::SyntheticDrive drive_;
};

TEST_F(EpochSequencerTest, AnEpochWaitsUntilTheImuHasPassedItByTheLead) {
  EpochSequencer sequencer(exactOptions(drive_));
  sequencer.addNavigation(navigationOf(drive_));
  const gnss::ObservationEpoch& epoch = drive_.epochs[3];
  const double epoch_s = epoch.time.gpsSeconds();
  std::size_t i = 0;
  for (; drive_.imu[i].time_s < epoch_s - 1.0; ++i) sequencer.addImu(drive_.imu[i]);
  ASSERT_TRUE(sequencer.addEpoch(epoch, 0.0));
  // IMU up to (not including) epoch + lead: the epoch waits.
  for (; drive_.imu[i].time_s < epoch_s + sequencer.options().imu_lead_s; ++i) {
    sequencer.addImu(drive_.imu[i]);
    EXPECT_TRUE(sequencer.release(0.1).empty()) << "released with the IMU at " << drive_.imu[i].time_s - epoch_s;
  }
  EXPECT_EQ(sequencer.pendingEpochs(), 1u);
  sequencer.addImu(drive_.imu[i]);  // the first sample at or past epoch + lead
  const std::vector<EpochSolution> released = sequencer.release(0.1);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].time, epoch.time);
  EXPECT_EQ(sequencer.pendingEpochs(), 0u);
  EXPECT_EQ(sequencer.processedEpochs(), 1u);
}

TEST_F(EpochSequencerTest, WithoutImuAnEpochIsReleasedOnlyAfterTheWaitLimit) {
  EstimatorOptions options = exactOptions(drive_);
  options.sequencer.imu_wait_s = 0.5;
  EpochSequencer sequencer(options);
  sequencer.addNavigation(navigationOf(drive_));
  ASSERT_TRUE(sequencer.addEpoch(drive_.epochs[0], 100.0));  // caller's clock: 100 s at arrival
  EXPECT_TRUE(sequencer.release(100.4).empty());
  EXPECT_TRUE(sequencer.release(100.5).empty());
  const std::vector<EpochSolution> released = sequencer.release(100.51);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].time, drive_.epochs[0].time);
}

TEST_F(EpochSequencerTest, EpochsArePutInOrderAndLateOnesDropped) {
  EpochSequencer sequencer(exactOptions(drive_));
  sequencer.addNavigation(navigationOf(drive_));
  ASSERT_TRUE(sequencer.addEpoch(drive_.epochs[0], 0.0));
  ASSERT_TRUE(sequencer.addEpoch(drive_.epochs[2], 0.0));
  ASSERT_TRUE(sequencer.addEpoch(drive_.epochs[1], 0.0));   // arrives after a newer one: put in place
  EXPECT_FALSE(sequencer.addEpoch(drive_.epochs[1], 0.0));  // a repeat of a pending epoch
  std::vector<EpochSolution> outputs;
  for (const imu::ImuSample& sample : drive_.imu) {
    if (sample.time_s > drive_.epochs[2].time.gpsSeconds() + 0.2) break;
    sequencer.addImu(sample);
    for (const EpochSolution& solution : sequencer.release(0.0)) outputs.push_back(solution);
  }
  ASSERT_EQ(outputs.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) EXPECT_EQ(outputs[e].time, drive_.epochs[e].time);
  EXPECT_FALSE(sequencer.addEpoch(drive_.epochs[1], 0.0)) << "older than the last processed epoch";
  EXPECT_EQ(sequencer.droppedEpochs(), 2u);
  EXPECT_EQ(sequencer.estimator().rejectedImuSamples(), 0u);
}

TEST_F(EpochSequencerTest, OutOfOrderImuSamplesAreDroppedOrReorderedWithinTheWindow) {
  EpochSequencer forwarding(exactOptions(drive_));
  ASSERT_EQ(forwarding.addImu(drive_.imu[1]), ImuVerdict::kAccepted);
  EXPECT_EQ(forwarding.addImu(drive_.imu[0]), ImuVerdict::kDroppedOutOfOrder);  // older than the forwarded one
  EXPECT_EQ(forwarding.addImu(drive_.imu[1]), ImuVerdict::kDroppedDuplicate);   // the forwarded one again
  EXPECT_EQ(forwarding.droppedImuSamples(), 2u);

  // With a reorder window, swapped neighbours reach the estimator in order: the results are the same as
  // for the ordered stream.
  EstimatorOptions reordering = exactOptions(drive_);
  reordering.sequencer.imu_reorder_window_s = 0.02;
  EpochSequencer reordered(reordering);
  reordered.addNavigation(navigationOf(drive_));
  std::vector<imu::ImuSample> swapped = drive_.imu;
  for (std::size_t i = 0; i + 1 < swapped.size(); i += 7) std::swap(swapped[i], swapped[i + 1]);
  const std::vector<EpochSolution> from_swapped = runInTimeOrder(&reordered, drive_.epochs, swapped);
  EXPECT_EQ(reordered.droppedImuSamples(), 0u);
  EXPECT_EQ(reordered.estimator().rejectedImuSamples(), 0u);
  EpochSequencer ordered(reordering);
  ordered.addNavigation(navigationOf(drive_));
  expectSameSolutions(from_swapped, runInTimeOrder(&ordered, drive_.epochs, drive_.imu), 0.0);
}

TEST_F(EpochSequencerTest, GnssGapGetsImuOnlyOutputsOnTheEpochGrid) {
  std::vector<gnss::ObservationEpoch> with_gap;
  for (std::size_t e = 0; e < drive_.epochs.size(); ++e) {
    if (e < 10 || e > 14) with_gap.push_back(drive_.epochs[e]);  // epochs 10..14 missing
  }
  EpochSequencer sequencer(exactOptions(drive_));
  sequencer.addNavigation(navigationOf(drive_));
  const std::vector<EpochSolution> outputs = runInTimeOrder(&sequencer, with_gap, drive_.imu);
  ASSERT_EQ(outputs.size(), drive_.epochs.size()) << "one output per grid point";
  EXPECT_EQ(sequencer.predictions(), 5u);
  EXPECT_EQ(sequencer.processedEpochs(), with_gap.size());
  EXPECT_NEAR(sequencer.nominalInterval(), 1.0, 1e-6);
  for (std::size_t e = 0; e < outputs.size(); ++e) {
    EXPECT_NEAR(outputs[e].time - drive_.epochs[e].time, 0.0, 1e-9) << e;
    if (e < 5) continue;  // aligning
    EXPECT_TRUE(outputs[e].valid) << e << ": " << outputs[e].state_reason;
    EXPECT_LT(positionError(drive_, outputs[e]), 0.05) << e;
    if (e >= 10 && e <= 14) {
      EXPECT_EQ(outputs[e].state, EstimatorState::kDegraded) << e;
      EXPECT_TRUE(outputs[e].status_reason == StatusReason::kPredictedThroughOutage ||
                  outputs[e].status_reason == StatusReason::kGnssOutage)
          << outputs[e].state_reason;
      EXPECT_EQ(outputs[e].satellites_received, 0);
    } else {
      EXPECT_EQ(outputs[e].state, EstimatorState::kRunning) << e << ": " << outputs[e].state_reason;
    }
  }
}

TEST_F(EpochSequencerTest, LiveOutageIsFilledBeforeTheNextEpochArrives) {
  // The node's view: GNSS stops, the IMU goes on (clock = IMU time, as in real time). A grid point is output
  // once the IMU is half an interval past it and imu_wait_s more have passed, without the next epoch.
  EpochSequencer sequencer(exactOptions(drive_));
  sequencer.addNavigation(navigationOf(drive_));
  std::vector<gnss::ObservationEpoch> first_ten(drive_.epochs.begin(), drive_.epochs.begin() + 10);
  std::vector<imu::ImuSample> imu;
  const double end_s = drive_.epochs[12].time.gpsSeconds() + 0.5 + sequencer.options().imu_wait_s + 0.02;
  for (const imu::ImuSample& sample : drive_.imu) {
    if (sample.time_s <= end_s) imu.push_back(sample);
  }
  std::vector<EpochSolution> outputs;
  std::size_t e = 0;
  for (const imu::ImuSample& sample : imu) {
    while (e < first_ten.size() && first_ten[e].time.gpsSeconds() <= sample.time_s) {
      sequencer.addEpoch(first_ten[e], sample.time_s);
      ++e;
    }
    sequencer.addImu(sample);
    for (const EpochSolution& solution : sequencer.release(sample.time_s)) outputs.push_back(solution);
  }
  ASSERT_EQ(outputs.size(), 13u);  // epochs 0..9 and the grid points 10, 11, 12
  for (std::size_t k = 10; k < 13; ++k) {
    EXPECT_NEAR(outputs[k].time - drive_.epochs[k].time, 0.0, 1e-9);
    EXPECT_EQ(outputs[k].state, EstimatorState::kDegraded) << outputs[k].state_reason;
    EXPECT_LT(positionError(drive_, outputs[k]), 0.05) << k;
  }
}

TEST_F(EpochSequencerTest, ALateEpochIsNotPreemptedByAGapOutput) {
  // Accelerated playback: the IMU runs 1.5 s of data ahead of a GNSS epoch within a few ms of wall time.
  // The epoch is late, not missing: no IMU-only output takes its place.
  EpochSequencer sequencer(exactOptions(drive_));
  sequencer.addNavigation(navigationOf(drive_));
  std::vector<EpochSolution> outputs;
  std::size_t e = 0;
  for (const imu::ImuSample& sample : drive_.imu) {
    if (sample.time_s > drive_.epochs[12].time.gpsSeconds() + 0.2) break;
    // Epochs 0..9 arrive 50 ms of data after their time, epochs 10.. 1.5 s after it.
    const double delay_s = e < 10 ? 0.05 : 1.5;
    while (e < drive_.epochs.size() && drive_.epochs[e].time.gpsSeconds() + delay_s <= sample.time_s) {
      sequencer.addEpoch(drive_.epochs[e++], 1.0);
    }
    sequencer.addImu(sample);
    for (const EpochSolution& solution : sequencer.release(1.0 + 1e-3 * (sample.time_s - drive_.imu.front().time_s))) {
      outputs.push_back(solution);
    }
  }
  EXPECT_EQ(sequencer.predictions(), 0u);
  ASSERT_EQ(outputs.size(), 11u);  // epochs 0..10 (11 arrives after the loop ends)
  for (std::size_t k = 0; k < outputs.size(); ++k) EXPECT_EQ(outputs[k].time, drive_.epochs[k].time) << k;
}

TEST_F(EpochSequencerTest, OutputDependsOnTheDataNotOnTheArrivalInterleaving) {
  // Every epoch first, then the whole IMU stream: the lead rule releases them exactly as in time order.
  EpochSequencer in_order(exactOptions(drive_));
  in_order.addNavigation(navigationOf(drive_));
  const std::vector<EpochSolution> reference = runInTimeOrder(&in_order, drive_.epochs, drive_.imu);
  EpochSequencer epochs_first(exactOptions(drive_));
  epochs_first.addNavigation(navigationOf(drive_));
  for (const gnss::ObservationEpoch& epoch : drive_.epochs) epochs_first.addEpoch(epoch, 0.0);
  std::vector<EpochSolution> outputs;
  for (const imu::ImuSample& sample : drive_.imu) {
    epochs_first.addImu(sample);
    for (const EpochSolution& solution : epochs_first.release(0.0)) outputs.push_back(solution);
  }
  for (const EpochSolution& solution : epochs_first.flush()) outputs.push_back(solution);
  expectSameSolutions(outputs, reference, 0.0);
}

TEST_F(EpochSequencerTest, FlushReleasesEveryPendingEpoch) {
  EpochSequencer sequencer(exactOptions(drive_));
  sequencer.addNavigation(navigationOf(drive_));
  const double last_s = drive_.epochs[8].time.gpsSeconds();
  for (const imu::ImuSample& sample : drive_.imu) {
    if (sample.time_s < last_s - 2.0) sequencer.addImu(sample);  // the IMU ends 2 s early
  }
  for (std::size_t e = 0; e <= 8; ++e) sequencer.addEpoch(drive_.epochs[e], 0.0);
  const std::size_t released_early = sequencer.release(0.0).size();
  EXPECT_EQ(released_early, 6u) << "epochs 0..5 have the IMU past them";
  const std::vector<EpochSolution> flushed = sequencer.flush();
  ASSERT_EQ(flushed.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(flushed[k].time, drive_.epochs[6 + k].time);
  EXPECT_EQ(sequencer.pendingEpochs(), 0u);
  EXPECT_TRUE(sequencer.flush().empty());
}

TEST_F(EpochSequencerTest, ImuTimeOffsetShiftsTheStampsToGnssTime) {
  // IMU stamps 0.25 s early, declared by imu_time_offset_s: the same solutions as the aligned stream.
  const double offset_s = 0.25;
  std::vector<imu::ImuSample> early = drive_.imu;
  for (imu::ImuSample& sample : early) sample.time_s -= offset_s;
  EstimatorOptions options = exactOptions(drive_);
  options.imu_time_offset_s = offset_s;
  EpochSequencer shifted(options);
  shifted.addNavigation(navigationOf(drive_));
  EpochSequencer aligned(exactOptions(drive_));
  aligned.addNavigation(navigationOf(drive_));
  const std::vector<EpochSolution> from_shifted = runInTimeOrder(&shifted, drive_.epochs, early, offset_s);
  const std::vector<EpochSolution> from_aligned = runInTimeOrder(&aligned, drive_.epochs, drive_.imu);
  expectSameSolutions(from_shifted, from_aligned, 1e-4);
  EXPECT_EQ(from_aligned.back().state, EstimatorState::kRunning);
}

}  // namespace
}  // namespace rfgo::estimator
