// libFuzzer target: the YAML configuration loader (the whole options schema) on arbitrary text; what it
// accepts must write back to YAML that reads back to the same text (the rfgo_config round trip).
#include <cstdlib>

#include "fuzz_input.h"
#include "rfgo/app/configuration_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfgo::fuzz::expectOnlyInputErrors([&] {
    // An include (imu.noise_file) of a path taken from the input would read arbitrary files: the base
    // directory is one that does not exist, so relative includes fail with an InputError.
    const rfgo::app::RfgoConfiguration configuration =
        rfgo::app::parseRfgoConfiguration(rfgo::fuzz::text(data, size), "fuzz.yaml", "/nonexistent-rfgo-fuzz");
    const std::string written = rfgo::app::rfgoConfigurationToYaml(configuration);
    const std::string reread =
        rfgo::app::rfgoConfigurationToYaml(rfgo::app::parseRfgoConfiguration(written, "written.yaml"));
    if (reread != written) std::abort();  // the writer and the reader disagree
  });
  return 0;
}
