// The schema layer on its own: ranges, enum names, number formatting and the strict YAML section, with a
// small options struct of the test's own.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "rfgo/common/input_error.h"
#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"

namespace rfgo::schema {
namespace {

enum class Mode { kFast, kExact };

struct ToyOptions {
  double gain = 0.5;
  int count = 3;
  bool enabled = true;
  Mode mode = Mode::kFast;
  double inner_m = 2.0;
};

template <typename Visitor>
void visit(Visitor& v, ToyOptions& o) {
  static const Choices<Mode> kModes{{"fast", Mode::kFast}, {"exact", Mode::kExact}, {"precise", Mode::kExact}};
  v.number("gain", o.gain, "a gain", Range::between(0.0, 1.0));
  v.integer("count", o.count, "a count", Range::atLeast(1));
  v.flag("enabled", o.enabled, "a switch");
  v.choice("mode", o.mode, "a mode", kModes);
  v.section("inner", "a nested map", [&](auto& inner) { inner.number("inner_m", o.inner_m, "[m]", Range::positive()); });
}

ToyOptions read(const std::string& text) {
  ToyOptions options;
  YamlOptionsReader reader(yaml::Section(yaml::parseText(text, "toy.yaml"), "toy.yaml", ""), ".");
  visit(reader, options);
  reader.finish();
  return options;
}

TEST(OptionsSchema, RangesRejectNanAndOnlyExtendedAdmitsInfinity) {
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::nonNegative().contains(0.0));
  EXPECT_FALSE(Range::between(0, 90).contains(90.0000001));
  EXPECT_FALSE(Range::finite().contains(std::nan("")));
  EXPECT_FALSE(Range::extended().contains(std::nan("")));
  EXPECT_FALSE(Range::finite().contains(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(Range::extended().contains(-std::numeric_limits<double>::infinity()));
  EXPECT_EQ(Range::between(2, 500).describe(), "[2, 500]");
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::atLeast(1).describe(), ">= 1");
  EXPECT_EQ(Range::between(0.0, 0.25).describe(), "[0, 0.25]");
}

TEST(OptionsSchema, NumbersAreWrittenShortAndReadBackExactly) {
  EXPECT_EQ(YamlOptionsWriter::formatNumber(120.0), "120");
  EXPECT_EQ(YamlOptionsWriter::formatNumber(0.1), "0.1");
  EXPECT_EQ(YamlOptionsWriter::formatNumber(-0.0), "0");
  EXPECT_EQ(YamlOptionsWriter::formatNumber(1e-6), "1e-06");
  EXPECT_EQ(YamlOptionsWriter::formatNumber(-std::numeric_limits<double>::infinity()), "-.inf");
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double value = mantissa(generator) * std::pow(10.0, exponent(generator));
    const std::string text = YamlOptionsWriter::formatNumber(value);
    EXPECT_EQ(YAML::Load(text).as<double>(), value) << text;
  }
}

TEST(OptionsSchema, ReaderAndWriterUseTheSameKeys) {
  ToyOptions changed;
  changed.gain = 0.25;
  changed.count = 7;
  changed.enabled = false;
  changed.mode = Mode::kExact;
  changed.inner_m = 4.5;
  YamlOptionsWriter writer(true);
  visit(writer, changed);
  const ToyOptions reread = read(writer.text());
  EXPECT_EQ(reread.gain, 0.25);
  EXPECT_EQ(reread.count, 7);
  EXPECT_FALSE(reread.enabled);
  EXPECT_EQ(reread.mode, Mode::kExact);
  EXPECT_EQ(reread.inner_m, 4.5);
  EXPECT_NE(writer.text().find("gain: 0.25"), std::string::npos);
  EXPECT_NE(writer.text().find("# a gain; [0, 1]"), std::string::npos) << writer.text();
  EXPECT_NE(writer.text().find("mode: exact"), std::string::npos) << "the first name of a value is written";
  EXPECT_EQ(read("mode: PRECISE").mode, Mode::kExact) << "aliases, any case";
  EXPECT_EQ(read("").count, 3) << "absent keys keep their value";
}

TEST(OptionsSchema, ErrorsNameFileLineAndDottedKey) {
  const auto expectError = [](const std::string& text, std::size_t line, const std::string& field,
                              const std::string& message) {
    try {
      read(text);
      ADD_FAILURE() << text;
    } catch (const InputError& error) {
      EXPECT_EQ(error.issue().source, "toy.yaml");
      EXPECT_EQ(error.issue().line, line) << error.what();
      EXPECT_EQ(error.issue().field, field) << error.what();
      EXPECT_NE(error.issue().message.find(message), std::string::npos) << error.what();
    }
  };
  expectError("gain: 0.5\ncount: 0\n", 2, "count", "must be >= 1, got 0");
  expectError("gain: 2\n", 1, "gain", "[0, 1]");
  expectError("gain: x\n", 1, "gain", "not a number");
  expectError("mode: slow\n", 1, "mode", "fast, exact");
  expectError("inner:\n  inner_m: 1\n  outer_m: 2\n", 3, "inner.outer_m", "unknown key");
  expectError("inner: 5\n", 1, "inner", "map");
  expectError("\n\ncolour: red\n", 3, "colour", "unknown key");
}

/// The issue of the InputError that `body` throws (an empty issue, and a failure, when it throws none).
InputIssue issueOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError& error) {
    return error.issue();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(YamlSection, ComplexKeysAreInputErrorsAtTheirLineAndColumn) {
  // Found by fuzzing: a sequence or a map used as a key ("? - turn: ...") made finish() let yaml-cpp's
  // BadConversion escape, which the tools printed without file or key.
  const InputIssue sequence_key = issueOf([] { read("gain: 0.5\n? - turn: {angle_deg: 90}\n: 3\n"); });
  EXPECT_EQ(sequence_key.source, "toy.yaml");
  EXPECT_EQ(sequence_key.line, 2u);
  EXPECT_EQ(sequence_key.column, 3u);
  EXPECT_EQ(sequence_key.field, "");
  EXPECT_EQ(sequence_key.toString(), "toy.yaml:2:3: a key must be a plain scalar, got a sequence");
  const InputIssue map_key = issueOf([] { read("inner:\n  inner_m: 1\n  ? {a: 1}\n  : 2\n"); });
  EXPECT_EQ(map_key.toString(), "toy.yaml:3:5: inner: a key must be a plain scalar, got a map");
  const InputIssue flow_key = issueOf([] { read("count: 2\ninner: {[a, b]: 1}\n"); });
  EXPECT_EQ(flow_key.toString(), "toy.yaml:2:9: inner: a key must be a plain scalar, got a sequence");
  // A null key is a scalar: an unknown key like any other.
  EXPECT_EQ(issueOf([] { read("gain: 0.5\n~: 1\n"); }).toString(), "toy.yaml:2: null: unknown key");
}

TEST(YamlSection, NonScalarValuesWhereAScalarIsExpectedAreTypeErrors) {
  EXPECT_EQ(issueOf([] { read("gain: [0.5]\n"); }).toString(), "toy.yaml:1: gain: not a number");
  EXPECT_EQ(issueOf([] { read("count: {a: 1}\n"); }).toString(), "toy.yaml:1: count: not an integer");
  EXPECT_EQ(issueOf([] { read("enabled:\n  - true\n"); }).toString(), "toy.yaml:2: enabled: not a boolean (true or false)");
  EXPECT_EQ(issueOf([] { read("mode: [fast]\n"); }).toString(), "toy.yaml:1: mode: not a text value");
  EXPECT_EQ(issueOf([] { read("inner:\n  inner_m: {b: 2}\n"); }).toString(), "toy.yaml:2: inner.inner_m: not a number");
}

TEST(YamlSection, GuardedTurnsEveryYamlCppExceptionIntoAnInputError) {
  const YAML::Node root = YAML::Load("x: [1, 2]\ny: 3\n");
  // YAML::BadConversion, at the node's line and column.
  const InputIssue conversion = issueOf([&] { yaml::guarded("f.yaml", "x", [&] { return root["x"].as<int>(); }); });
  EXPECT_EQ(conversion.toString(), "f.yaml:1:4: x: cannot be read: bad conversion");
  // YAML::BadSubscript: a key looked up in a scalar.
  const InputIssue subscript = issueOf([&] {
    yaml::guarded("f.yaml", "y", [&] {
      YAML::Node scalar = root["y"];
      return scalar["z"].as<int>();
    });
  });
  EXPECT_EQ(subscript.line, 2u);
  EXPECT_EQ(subscript.column, 4u);
  EXPECT_EQ(subscript.field, "y");
  EXPECT_NE(subscript.message.find("operator[] call on a scalar"), std::string::npos) << subscript.toString();
  // YAML::InvalidNode has no mark: the file and the field only.
  const InputIssue invalid = issueOf([&] { yaml::guarded("f.yaml", "absent", [&] { return root["absent"].as<int>(); }); });
  EXPECT_EQ(invalid.line, 0u);
  EXPECT_EQ(invalid.toString().rfind("f.yaml: absent: cannot be read: invalid node", 0), 0u) << invalid.toString();
  // What does not throw is passed through.
  EXPECT_EQ(yaml::guarded("f.yaml", "y", [&] { return root["y"].as<int>(); }), 3);
}

TEST(YamlSection, SyntaxErrorsNameTheLineAndColumn) {
  const InputIssue syntax = issueOf([] { yaml::parseText("gain: 0.5\ncount: a: b\n", "toy.yaml"); });
  EXPECT_EQ(syntax.source, "toy.yaml");
  EXPECT_EQ(syntax.line, 2u);
  EXPECT_GT(syntax.column, 0u);
  EXPECT_EQ(syntax.toString().rfind("toy.yaml:2:" + std::to_string(syntax.column) + ": ", 0), 0u) << syntax.toString();
  const InputIssue alias = issueOf([] { yaml::parseText("gain: *missing\n", "toy.yaml"); });
  EXPECT_EQ(alias.line, 1u);
  EXPECT_NE(alias.message.find("anchor"), std::string::npos) << alias.toString();
}

}  // namespace
}  // namespace rfgo::schema
