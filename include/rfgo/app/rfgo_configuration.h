#pragma once
/// @file rfgo_configuration.h
/// The whole configuration file (config/rfgo.yaml format), one part per module: the estimator's options
/// and the sections that only some programs read. The keys are in rfgo_configuration_schema.h, which composes
/// the modules' schemas; configuration_loader.h reads and writes the file.

#include "rfgo/app/node_options.h"
#include "rfgo/baselines/baseline_options.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/gnss/ubx/ubx_stream_decoder.h"

namespace rfgo::app {

struct RfgoConfiguration {
  /// The sliding-window estimator (every key outside the three sections below), for every program that runs it.
  estimator::EstimatorOptions estimator;
  /// `node`: rfgo_node's outputs, queues and monitoring.
  NodeOptions node;
  /// `baselines`: the comparison baselines of rfgo_benchmark (EKF and batch settings beyond `estimator`).
  baselines::BaselineOptions baselines;
  /// `ubx`: the u-blox UBX decoder (the --ubx inputs of rfgo_spp, rfgo_replay, rfgo_benchmark; rfgo_ubx2rinex).
  gnss::ubx::UbxStreamDecoderOptions ubx;
};

}  // namespace rfgo::app
