#pragma once
/// @file config_loader.h
/// The one place where rfgo's YAML configuration is read. rfgo_replay and rfgo_node load the same file
/// format into EstimatorOptions. The keys, their defaults, units and ranges are defined once, in the schema
/// (estimator_options_schema.h); config/rfgo.yaml lists every key with its default (`rfgo_config` prints it).
/// Every key is optional (the default applies); an unknown key, a wrong type or an out-of-range value is
/// an rfgo::InputError naming the file, the line and the key.

#include <string>

#include "rfgo/estimator/estimator_options.h"

namespace rfgo::estimator {

/// Reads a configuration file. Relative paths inside it (imu.noise_file) are relative to the file.
EstimatorOptions loadEstimatorOptions(const std::string& path);

/// Reads a configuration from YAML text (`source_name` is used in error messages; relative paths are
/// relative to `base_directory`).
EstimatorOptions parseEstimatorOptions(const std::string& yaml_text, const std::string& source_name,
                                       const std::string& base_directory = ".");

/// Every option as YAML text in the same format (for logs and reproducibility): reading it back gives the
/// same options. With comments, each key carries its unit/meaning and its allowed range.
std::string estimatorOptionsToYaml(const EstimatorOptions& options, bool with_comments = false);

}  // namespace rfgo::estimator
