// rfgo_config: prints the configuration (app::RfgoConfiguration), every key with its value, unit and allowed range.
//   rfgo_config                    the built-in defaults (this is config/rfgo.yaml)
//   rfgo_config --config FILE      FILE checked and completed with the defaults (what rfgo_replay/rfgo_node use)
//   --plain                        without comments
// Exit status 1 with "file:line: key: message" when FILE is invalid.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "rfgo/app/configuration_loader.h"

namespace {

constexpr const char* kHeader =
    "# rfgo configuration: every key with its default, unit and allowed range (printed by `rfgo_config`; the\n"
    "# keys are defined in include/rfgo/estimator/estimator_options_schema.h). rfgo_node (param `config_file`)\n"
    "# and rfgo_replay (--config) read this format. Every key is optional; an unknown key, a wrong type or an\n"
    "# out-of-range value is an error that names the file, the line and the key.\n\n";

void usage() {
  std::fprintf(stderr, "usage: rfgo_config [--config FILE] [--plain]\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  bool with_comments = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--config") == 0 && i + 1 < argc) {
      config_path = argv[++i];
    } else if (std::strcmp(argv[i], "--plain") == 0) {
      with_comments = false;
    } else {
      usage();
      return 2;
    }
  }
  try {
    const rfgo::app::RfgoConfiguration configuration =
        config_path.empty() ? rfgo::app::RfgoConfiguration() : rfgo::app::loadRfgoConfiguration(config_path);
    if (with_comments) std::fputs(kHeader, stdout);
    std::fputs(rfgo::app::rfgoConfigurationToYaml(configuration, with_comments).c_str(), stdout);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rfgo_config: %s\n", error.what());
    return 1;
  }
  return 0;
}
