#include <filesystem>

#include "rfgo/common/input_error.h"
#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"
#include "rfgo/imu/imu_options_schema.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::imu {

ImuNoiseParameters loadImuNoiseYaml(const std::string& path) {
  const YAML::Node root = yaml::loadFile(path, "IMU noise file");
  return yaml::guarded(path, "", [&] {
    ImuNoiseParameters noise;
    schema::YamlOptionsReader reader(yaml::Section(root, path, ""), std::filesystem::path(path).parent_path());
    visit(reader, noise);
    // The densities describe one sensor: none may silently fall back to a default. The rate may.
    for (const std::string& key : reader.missingKeys()) {
      if (key != "rate_hz") reader.yamlSection().failHere(key, "missing key");
    }
    reader.finish();
    return noise;
  });
}

}  // namespace rfgo::imu
