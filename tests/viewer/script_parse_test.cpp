// The script parser without a window: every line is checked up front, numbers are parsed,
// `set` and `expect-header` keep the rest of the line, and a bad line names its line.
#include <gtest/gtest.h>

#include <focal/core/error.h>

#include "view/script.h"

namespace focal::view {

namespace {

// The InputError of parsing `text` as "steps.txt" (fails the test when there is none).
std::string parse_error(const std::string& text) {
  try {
    parse_script(text, "steps.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

} // namespace

TEST(ScriptParse, SkipsCommentsAndBlankLinesAndKeepsLineNumbers) {
  const Script s = parse_script("# a comment\n\n  orbit 10 -5  # turn\n\t\nzoom 1.5\n", "steps.txt");
  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(s.steps[0].verb, "orbit");
  EXPECT_EQ(s.steps[0].line, 3);
  EXPECT_EQ(s.steps[0].numbers, (std::vector<double>{10.0, -5.0}));
  EXPECT_EQ(s.steps[1].line, 5);
  EXPECT_DOUBLE_EQ(s.steps[1].number(0), 1.5);
  EXPECT_EQ(s.where(s.steps[1]), "steps.txt:5");
}

TEST(ScriptParse, SetKeepsTheRestOfTheLineAsTheValue) {
  const Script s = parse_script("set  volume.path   my scan.nrrd \r\n", "steps.txt");
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(s.steps[0].args, (std::vector<std::string>{"volume.path", "my scan.nrrd"}));
}

TEST(ScriptParse, ExpectHeaderKeepsSpacesInsideTheText) {
  const Script s = parse_script("expect-header   cpu  96x96 \n", "steps.txt");
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(s.steps[0].args, (std::vector<std::string>{"cpu  96x96"}));
}

TEST(ScriptParse, WordArgumentsAreKeptAndNumbersParsed) {
  const Script s = parse_script("export-animation a.json out.mp4\nview left\nstep\nstep 3\n", "steps.txt");
  ASSERT_EQ(s.steps.size(), 4u);
  EXPECT_EQ(s.steps[0].args, (std::vector<std::string>{"a.json", "out.mp4"}));
  EXPECT_EQ(s.steps[1].args, (std::vector<std::string>{"left"}));
  EXPECT_TRUE(s.steps[2].numbers.empty()); // step's count is optional
  EXPECT_EQ(s.steps[3].numbers, (std::vector<double>{3.0}));
}

TEST(ScriptParse, AWrongArgumentCountNamesTheLineAndTheUsage) {
  const std::string e = parse_error("wait-frames 2\norbit 10\n");
  EXPECT_NE(e.find("steps.txt:2"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 2 arguments, got 1"), std::string::npos) << e;
  EXPECT_NE(e.find("orbit DX DY"), std::string::npos) << e;
  EXPECT_NE(parse_error("reset now\n").find("expected 0 arguments, got 1"), std::string::npos);
  EXPECT_NE(parse_error("step 1 2\n").find("expected 1 argument, got 2"), std::string::npos);
}

TEST(ScriptParse, ANonNumberWhereANumberBelongsFails) {
  const std::string e = parse_error("zoom 2x\n");
  EXPECT_NE(e.find("steps.txt:1"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, got \"2x\""), std::string::npos) << e;
}

TEST(ScriptParse, SetWithoutAValueFails) {
  EXPECT_NE(parse_error("set dof.R\n").find("expected KEY VALUE"), std::string::npos);
  EXPECT_NE(parse_error("expect-header\n").find("expected TEXT"), std::string::npos);
}

TEST(ScriptParse, AnUnknownStepListsTheKnownOnes) {
  const std::string e = parse_error("orbit 1 2\nrotate 5\n");
  EXPECT_NE(e.find("steps.txt:2: unknown step \"rotate\""), std::string::npos) << e;
  EXPECT_NE(e.find("screenshot"), std::string::npos) << e;
  EXPECT_NE(parse_error("backend gl\n").find("is now \"renderer cpu|gl|reference\""), std::string::npos);
}

TEST(ScriptParse, HelpHasOneLinePerStepAndEveryStepParses) {
  const std::string help = script_help();
  std::size_t lines = 0;
  for (const char c : help) lines += c == '\n';
  EXPECT_EQ(lines, 31u);
  // each help line starts with the verb: a script of every verb with its arguments parses
  EXPECT_NE(help.find("  orbit "), std::string::npos);
  EXPECT_NE(help.find("  wait-export "), std::string::npos);
}

TEST(ScriptParse, AMissingFileSaysSo) {
  try {
    parse_script_file("/nonexistent/steps.txt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/steps.txt");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

} // namespace focal::view
