#include "rfgo/estimator/sliding_window_estimator.h"

#include "estimator_core.h"

namespace rfgo::estimator {

std::string estimatorStateName(EstimatorState state) {
  switch (state) {
    case EstimatorState::kWaitingForEphemeris: return "waiting_for_ephemeris";
    case EstimatorState::kAligning: return "aligning";
    case EstimatorState::kRunning: return "running";
    case EstimatorState::kDegraded: return "degraded";
    case EstimatorState::kReinitializing: return "reinitializing";
  }
  return "unknown";
}

SlidingWindowEstimator::SlidingWindowEstimator(const EstimatorOptions& options)
    : core_(std::make_unique<internal::EstimatorCore>(options)) {}
SlidingWindowEstimator::~SlidingWindowEstimator() = default;

void SlidingWindowEstimator::addNavigation(const gnss::NavigationData& navigation) { core_->ephemerides().add(navigation); }
bool SlidingWindowEstimator::addEphemeris(const gnss::KeplerEphemeris& ephemeris, std::string* problems) {
  return core_->ephemerides().add(ephemeris, problems);
}
bool SlidingWindowEstimator::addEphemeris(const gnss::GlonassEphemeris& ephemeris, std::string* problems) {
  return core_->ephemerides().add(ephemeris, problems);
}
const gnss::EphemerisStore& SlidingWindowEstimator::ephemerides() const { return core_->ephemeridesView(); }
void SlidingWindowEstimator::setIonosphere(const gnss::IonosphereCoefficients& coefficients) {
  core_->ephemerides().setIonosphere(coefficients);
}
void SlidingWindowEstimator::addImuSample(const imu::ImuSample& sensor_sample) { core_->addImuSample(sensor_sample); }
void SlidingWindowEstimator::setImuTimeOffsetUncertainty(double std_s) { core_->setImuTimeOffsetUncertainty(std_s); }

bool SlidingWindowEstimator::addWheelSpeedSample(const vehicle::WheelSpeedSample& sample) {
  return core_->addWheelSpeedSample(sample);
}
EpochSolution SlidingWindowEstimator::processMissingEpoch(const gnss::GnssTime& time, double nominal_interval_s) {
  return core_->processMissingEpoch(time, nominal_interval_s);
}
EpochSolution SlidingWindowEstimator::processEpoch(const gnss::ObservationEpoch& epoch) { return core_->processEpoch(epoch); }
EpochSolution SlidingWindowEstimator::processPositionFix(const PositionFix& fix) { return core_->processPositionFix(fix); }
EpochSolution SlidingWindowEstimator::predict(const gnss::GnssTime& time, double nominal_interval_s,
                                              bool epoch_missing) const {
  return core_->predictAt(time, nominal_interval_s, epoch_missing);
}
std::optional<PredictionSnapshot> SlidingWindowEstimator::predictionSnapshot() const { return core_->predictionSnapshot(); }
EstimatorState SlidingWindowEstimator::state() const { return core_->state(); }
const EstimatorOptions& SlidingWindowEstimator::options() const { return core_->options(); }
std::size_t SlidingWindowEstimator::rejectedImuSamples() const { return core_->rejectedImuSamples(); }

}  // namespace rfgo::estimator
