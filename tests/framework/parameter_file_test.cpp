// Parameter files (framework/io/parameter_file.h): what `tune --out` writes reads back
// exactly, bad files are FILE:LINE errors, and numbers round-trip bit for bit.
#include "framework/io/parameter_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace parameter_file_test {

using ::testing::HasSubstr;
using testing::write_file;

std::string error_of(const std::string& path) {
  try {
    read_parameter_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterFile, WrittenFileReadsBackTheSameEntriesAndProvenance) {
  ParameterFile f;
  f.diagram = "closed_loop_cascade";
  f.doc = "tuned \"gains\" <&>";
  f.entries = {{"Kp", format_number(153.25), "V/m", "position gain", 0},
               {"plant/Cf", "0.7", "", "", 0},
               {"Kd", "2*8.5", "", "", 0}};
  f.tuning = {{"objective", "1*itae[ML=2.5] + 10*rmse[...]"}, {"value", "0.0123"}};
  std::string path = (testing::scratch_dir() / "gains.xml").string();
  write_parameter_file(path, f);
  ParameterFile g = read_parameter_file(path);
  EXPECT_EQ(g.diagram, f.diagram);
  EXPECT_EQ(g.doc, f.doc);
  ASSERT_EQ(g.entries.size(), 3u);
  EXPECT_EQ(g.entries[0].name, "Kp");
  EXPECT_EQ(g.entries[0].value, "153.25");
  EXPECT_EQ(g.entries[0].unit, "V/m");
  EXPECT_EQ(g.entries[1].name, "plant/Cf");
  EXPECT_EQ(g.entries[2].value, "2*8.5");
  EXPECT_EQ(g.tuning, f.tuning);
  std::vector<std::pair<std::string, std::string>> expected{{"Kp", "153.25"}, {"plant/Cf", "0.7"}, {"Kd", "2*8.5"}};
  EXPECT_EQ(g.overrides(), expected);
}

TEST(ParameterFile, NumbersRoundTripExactly) {
  for (double v : {126.82, 0.1 + 0.2, 1e-300, -3.0e8, 1.0 / 3.0, std::numeric_limits<double>::max()}) {
    std::string text = format_number(v);
    EXPECT_EQ(std::stod(text), v) << text;
  }
  EXPECT_EQ(format_number(126.82), "126.82");
  EXPECT_EQ(format_number(1e-6), "1e-06");
}

TEST(ParameterFile, MalformedFilesAreErrorsWithFileAndLine) {
  auto file = [](const std::string& name, const std::string& body) {
    return write_file(name, "<?xml version=\"1.0\"?>\n" + body);
  };
  std::string p = file("root.xml", "<diagram/>\n");
  EXPECT_THAT(error_of(p), HasSubstr(p + ":2: error: a parameter file's root element must be <parameters>"));
  p = file("novalue.xml", "<parameters>\n  <param name=\"Kp\"/>\n</parameters>\n");
  EXPECT_THAT(error_of(p), HasSubstr(p + ":3: error: <param name=\"Kp\"> needs a 'value' attribute"));
  p = file("twice.xml", "<parameters>\n<param name=\"Kp\" value=\"1\"/>\n<param name=\"Kp\" value=\"2\"/>\n</parameters>\n");
  EXPECT_THAT(error_of(p), HasSubstr(p + ":4: error: parameter 'Kp' is given twice"));
  p = file("attr.xml", "<parameters>\n<param name=\"Kp\" valu=\"1\"/>\n</parameters>\n");
  EXPECT_THAT(error_of(p), HasSubstr(p + ":3: error: unknown attribute 'valu' on <param>"));
  p = file("element.xml", "<parameters>\n<set name=\"Kp\" value=\"1\"/>\n</parameters>\n");
  EXPECT_THAT(error_of(p), HasSubstr(p + ":3: error: unexpected <set> in <parameters>"));
  p = file("broken.xml", "<parameters>\n<param name=\"Kp\" value=\"1\">\n</parameters>\n");
  EXPECT_THAT(error_of(p), HasSubstr(p + ":"));
  EXPECT_THAT(error_of(p), HasSubstr("malformed XML"));
  EXPECT_THAT(error_of("/nonexistent/gains.xml"), HasSubstr("cannot open parameter file '/nonexistent/gains.xml'"));
}

}  // namespace
}  // namespace blocksim
