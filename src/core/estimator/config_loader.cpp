#include "rfgo/estimator/config_loader.h"

#include <filesystem>

#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"
#include "rfgo/estimator/estimator_options_schema.h"

namespace rfgo::estimator {

namespace {

/// The options of a parsed document; every yaml-cpp exception is an InputError naming `source`.
EstimatorOptions readEstimatorOptions(const YAML::Node& root, const std::string& source,
                                      const std::filesystem::path& base_directory) {
  return yaml::guarded(source, "", [&] {
    EstimatorOptions options;
    schema::YamlOptionsReader reader(yaml::Section(root, source, ""), base_directory);
    visit(reader, options);
    reader.finish();
    return options;
  });
}

}  // namespace

EstimatorOptions parseEstimatorOptions(const std::string& yaml_text, const std::string& source_name,
                                       const std::string& base_directory) {
  return readEstimatorOptions(yaml::parseText(yaml_text, source_name), source_name, base_directory);
}

EstimatorOptions loadEstimatorOptions(const std::string& path) {
  const YAML::Node root = yaml::loadFile(path, "configuration file");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  return readEstimatorOptions(root, path, base.empty() ? "." : base);
}

std::string estimatorOptionsToYaml(const EstimatorOptions& options, bool with_comments) {
  EstimatorOptions copy = options;  // visit() takes a mutable reference (the reader fills it)
  schema::YamlOptionsWriter writer(with_comments);
  visit(writer, copy);
  return writer.text();
}

}  // namespace rfgo::estimator
