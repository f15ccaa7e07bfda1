#include "rfgo/estimator/config_loader.h"

#include <filesystem>

#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"
#include "rfgo/estimator/estimator_options_schema.h"

namespace rfgo::estimator {

EstimatorOptions parseEstimatorOptions(const std::string& yaml_text, const std::string& source_name,
                                       const std::string& base_directory) {
  const YAML::Node root = yaml::parseText(yaml_text, source_name);
  EstimatorOptions options;
  schema::YamlOptionsReader reader(yaml::Section(root, source_name, ""), base_directory);
  visit(reader, options);
  reader.finish();
  return options;
}

EstimatorOptions loadEstimatorOptions(const std::string& path) {
  const YAML::Node root = yaml::loadFile(path, "configuration file");
  EstimatorOptions options;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  schema::YamlOptionsReader reader(yaml::Section(root, path, ""), base.empty() ? "." : base);
  visit(reader, options);
  reader.finish();
  return options;
}

std::string estimatorOptionsToYaml(const EstimatorOptions& options, bool with_comments) {
  EstimatorOptions copy = options;  // visit() takes a mutable reference (the reader fills it)
  schema::YamlOptionsWriter writer(with_comments);
  visit(writer, copy);
  return writer.text();
}

}  // namespace rfgo::estimator
