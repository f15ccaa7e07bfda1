#include "rfgo/app/configuration_loader.h"

#include <filesystem>

#include "rfgo/app/rfgo_configuration_schema.h"
#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"

namespace rfgo::app {

namespace {

/// The configuration of a parsed document; every yaml-cpp exception is an InputError naming `source`.
RfgoConfiguration readRfgoConfiguration(const YAML::Node& root, const std::string& source,
                                        const std::filesystem::path& base_directory) {
  return yaml::guarded(source, "", [&] {
    RfgoConfiguration configuration;
    schema::YamlOptionsReader reader(yaml::Section(root, source, ""), base_directory);
    visit(reader, configuration);
    reader.finish();
    return configuration;
  });
}

}  // namespace

RfgoConfiguration parseRfgoConfiguration(const std::string& yaml_text, const std::string& source_name,
                                         const std::string& base_directory) {
  return readRfgoConfiguration(yaml::parseText(yaml_text, source_name), source_name, base_directory);
}

RfgoConfiguration loadRfgoConfiguration(const std::string& path) {
  const YAML::Node root = yaml::loadFile(path, "configuration file");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  return readRfgoConfiguration(root, path, base.empty() ? "." : base);
}

std::string rfgoConfigurationToYaml(const RfgoConfiguration& configuration, bool with_comments) {
  RfgoConfiguration copy = configuration;  // visit() takes a mutable reference (the reader fills it)
  schema::YamlOptionsWriter writer(with_comments);
  visit(writer, copy);
  return writer.text();
}

}  // namespace rfgo::app
