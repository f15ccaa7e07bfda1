#pragma once
/// @file configuration_loader.h
/// The one place where rfgo's YAML configuration file is read. Every program (rfgo_replay, rfgo_node,
/// rfgo_benchmark, rfgo_spp, rfgo_ubx2rinex, rfgo_config) loads the same file format into RfgoConfiguration
/// and takes the parts it uses. The keys, their defaults, units and ranges are defined once, in the schema
/// (rfgo_configuration_schema.h and the modules' schemas it composes); config/rfgo.yaml lists every key with
/// its default (`rfgo_config` prints it). Every key is optional (the default applies); an unknown key, a wrong
/// type or an out-of-range value is an rfgo::InputError naming the file, the line and the key.

#include <string>

#include "rfgo/app/rfgo_configuration.h"

namespace rfgo::app {

/// Reads a configuration file. Relative paths inside it (imu.noise_file) are relative to the file.
RfgoConfiguration loadRfgoConfiguration(const std::string& path);

/// Reads a configuration from YAML text (`source_name` is used in error messages; relative paths are
/// relative to `base_directory`).
RfgoConfiguration parseRfgoConfiguration(const std::string& yaml_text, const std::string& source_name,
                                         const std::string& base_directory = ".");

/// Every option as YAML text in the same format (for logs and reproducibility): reading it back gives the
/// same configuration. With comments, each key carries its unit/meaning and its allowed range.
std::string rfgoConfigurationToYaml(const RfgoConfiguration& configuration, bool with_comments = false);

}  // namespace rfgo::app
