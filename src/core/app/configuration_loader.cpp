#include "rfgo/app/configuration_loader.h"

#include <filesystem>

#include "rfgo/app/rfgo_configuration_schema.h"
#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"

namespace rfgo::app {

RfgoConfiguration parseRfgoConfiguration(const std::string& yaml_text, const std::string& source_name,
                                         const std::string& base_directory) {
  const YAML::Node root = yaml::parseText(yaml_text, source_name);
  RfgoConfiguration configuration;
  schema::YamlOptionsReader reader(yaml::Section(root, source_name, ""), base_directory);
  visit(reader, configuration);
  reader.finish();
  return configuration;
}

RfgoConfiguration loadRfgoConfiguration(const std::string& path) {
  const YAML::Node root = yaml::loadFile(path, "configuration file");
  RfgoConfiguration configuration;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  schema::YamlOptionsReader reader(yaml::Section(root, path, ""), base.empty() ? "." : base);
  visit(reader, configuration);
  reader.finish();
  return configuration;
}

std::string rfgoConfigurationToYaml(const RfgoConfiguration& configuration, bool with_comments) {
  RfgoConfiguration copy = configuration;  // visit() takes a mutable reference (the reader fills it)
  schema::YamlOptionsWriter writer(with_comments);
  visit(writer, copy);
  return writer.text();
}

}  // namespace rfgo::app
