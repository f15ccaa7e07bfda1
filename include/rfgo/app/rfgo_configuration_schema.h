#pragma once
/// @file rfgo_configuration_schema.h
/// The schema of the whole configuration file (see common/options_schema.h): the top level of
/// config/rfgo.yaml, composed of the modules' schemas. The keys of each part are defined by its module:
///   estimator/estimator_options_schema.h   the estimator (with the gnss, imu and robust modules' keys)
///   gnss/ubx/ubx_options_schema.h          `ubx`
///   app/node_options_schema.h              `node`
///   baselines/baseline_options_schema.h    `baselines`

#include "rfgo/app/node_options_schema.h"
#include "rfgo/app/rfgo_configuration.h"
#include "rfgo/baselines/baseline_options_schema.h"
#include "rfgo/common/options_schema.h"
#include "rfgo/estimator/estimator_options_schema.h"
#include "rfgo/gnss/ubx/ubx_options_schema.h"

namespace rfgo::app {

/// The sections in the order of the file: the estimator's first keys, `ubx`, the estimator's other keys,
/// `node`, `baselines`.
template <typename Visitor>
void visit(Visitor& v, RfgoConfiguration& o) {
  estimator::visitWindowAndMeasurementKeys(v, o.estimator);
  schema::nested(v, "ubx", "u-blox UBX decoder (--ubx inputs of rfgo_spp, rfgo_replay; rfgo_ubx2rinex)", o.ubx);
  estimator::visitStateAndSolverKeys(v, o.estimator);
  schema::nested(v, "node", "rfgo_node: outputs, queues, monitoring (frames are ROS parameters)", o.node);
  schema::nested(v, "baselines", "comparison baselines of rfgo_benchmark", o.baselines);
}

}  // namespace rfgo::app
