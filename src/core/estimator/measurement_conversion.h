#pragma once
// Internal: from the GNSS engine's prepared measurements to the estimator's factor inputs.
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/gnss_measurement.h"
#include "rfgo/gnss/measurement_model.h"

namespace rfgo::estimator::internal {

/// The factor input of a usable prepared measurement: its values copied (satellite state at transmission,
/// corrected pseudorange and range rate, sigmas, az/el).
GnssMeasurement toGnssMeasurement(const gnss::PreparedMeasurement& prepared);

/// The usage category of a measurement rejection.
SignalUsage usageFromRejection(gnss::MeasurementRejection rejection);

}  // namespace rfgo::estimator::internal
