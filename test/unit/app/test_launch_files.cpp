// The launch and rostest files are well-formed XML as roslaunch parses them: comments without "--" inside (an
// XML error roslaunch refuses the whole file for), every element closed in order, attribute values quoted.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

// The first problem of `text` as XML (line number and what), or an empty string.
std::string xmlProblem(const std::string& text) {
  std::vector<std::string> open;
  std::size_t i = 0;
  const auto line_of = [&](std::size_t at) { return std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n')); };
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      if (end == std::string::npos) return "line " + line_of(i) + ": comment not closed";
      const std::size_t dashes = text.find("--", i + 4);
      if (dashes < end) return "line " + line_of(dashes) + ": \"--\" inside a comment";
      i = end + 3;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0) {
      i = text.find("?>", i);
      if (i == std::string::npos) return "processing instruction not closed";
      continue;
    }
    std::size_t end = i + 1;
    char quote = 0;
    for (; end < text.size() && (quote || text[end] != '>'); ++end) {
      if (!quote && (text[end] == '"' || text[end] == '\'')) quote = text[end];
      else if (quote && text[end] == quote) quote = 0;
      else if (!quote && text[end] == '<') return "line " + line_of(end) + ": '<' inside a tag";
    }
    if (end >= text.size()) return "line " + line_of(i) + ": tag not closed";
    const std::string tag = text.substr(i + 1, end - i - 1);
    const bool closing = !tag.empty() && tag[0] == '/';
    const bool empty_element = !tag.empty() && tag.back() == '/';
    std::string name = tag.substr(closing ? 1 : 0);
    name = name.substr(0, name.find_first_of(" \t\r\n/"));
    if (closing) {
      if (open.empty() || open.back() != name) return "line " + line_of(i) + ": </" + name + "> closes nothing open";
      open.pop_back();
    } else if (!empty_element) {
      open.push_back(name);
    }
    i = end + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  return "";
}

TEST(LaunchFiles, EveryLaunchAndRostestFileIsWellFormedXml) {
  int checked = 0;
  for (const char* folder : {"launch", "test/ros"}) {
    for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(RFGO_SOURCE_DIR) / folder)) {
      const std::string extension = entry.path().extension().string();
      if (extension != ".launch" && extension != ".test") continue;
      std::ifstream file(entry.path());
      std::stringstream text;
      text << file.rdbuf();
      EXPECT_EQ(xmlProblem(text.str()), "") << entry.path();
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST(LaunchFiles, TheCheckFindsWhatRoslaunchRefuses) {
  EXPECT_NE(xmlProblem("<launch>\n  <!-- rfgo_make_bag --wheel-speed -->\n</launch>"), "");
  EXPECT_NE(xmlProblem("<launch><arg name=\"a\"></launch>"), "");
  EXPECT_NE(xmlProblem("<launch><arg name=\"a/></launch>"), "");
  EXPECT_EQ(xmlProblem("<launch>\n  <!-- a comment -->\n  <arg name=\"a\" default=\"b\"/>\n</launch>\n"), "");
}

}  // namespace
