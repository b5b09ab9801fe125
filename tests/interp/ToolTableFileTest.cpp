// The tool table file (LinuxCNC's tool.tbl): LinuxCNC's own lines read as it reads them, a G10 L1
// of one job seen by the next through the file, comments and pockets kept, bad lines named.

#include "interp/ToolTableFile.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

class ToolTableFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nurbsd-tools-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string text_of(const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }
  std::string error_of(const std::string& text) {
    try {
      read_tool_table_file(write("bad.tbl", text));
    } catch (const ToolTableFileError& e) {
      return e.what();
    }
    return "read without an error";
  }
  fs::path dir_;
};

// As LinuxCNC 2.9 writes them (tooldata_format_toolline: "T%-3d P%-3d", signed values, zeros left
// out) and as its test suite's tables have them (lower case, no spaces before ';').
TEST_F(ToolTableFileTest, ReadsLinuxCncsLines) {
  const fs::path file = write("tool.tbl",
                              "T1   P1   D+0.125000 Z+1.000000 ;1/8 end mill\n"
                              ";a comment line\n"
                              "\n"
                              "t2 p7 x0.5 y-0.25 z0.7 d0.0625;last\n"
                              "T99999 P50 Z+2.000000 A0 I0 J0 Q0 ;\n");
  const std::optional<ToolTableFile> read = read_tool_table_file(file, 25.4);  // rs274's inch
  ASSERT_TRUE(read);
  ASSERT_EQ(read->tools.tools().size(), 3u);
  EXPECT_EQ(read->tools.find(1)->offset_mm, Vector3d(0, 0, 25.4));
  EXPECT_DOUBLE_EQ(read->tools.find(1)->diameter_mm, 3.175);
  EXPECT_EQ(read->tools.find(2)->offset_mm, Vector3d(12.7, -6.35, 0.7 * 25.4));
  EXPECT_DOUBLE_EQ(read->tools.find(2)->diameter_mm, 1.5875);
  EXPECT_EQ(read->tools.find(99999)->offset_mm, Vector3d(0, 0, 50.8));
  EXPECT_EQ(read->notes.at(1).comment, "1/8 end mill");
  EXPECT_EQ(read->notes.at(2).pocket, 7);
  EXPECT_EQ(read->notes.at(2).comment, "last");
  EXPECT_FALSE(read_tool_table_file(dir_ / "none.tbl"));  // absent: the machine file's tools stand
}

// Job 1 shortens tool 1 by G10 L1; job 2, reading the file job 1 left, applies the new length.
TEST_F(ToolTableFileTest, AG10L1CarriesToTheNextJobThroughTheFile) {
  const fs::path file = write("tool.tbl", "T1 P5 Z50 D6 ;6 mm drill\nT2 P2 Z20 D3\n");
  std::optional<ToolTableFile> table = read_tool_table_file(file);
  ASSERT_TRUE(table);
  {
    InterpreterSettings first;
    first.tools = table->tools;
    std::istringstream in("G10 L1 P1 Z30\nM2\n");
    GcodeInterpreter job(in, "first.ngc", first);
    while (job.next_block()) {
    }
    write_tool_table_file(file, {job.tools(), table->notes});
  }
  // The pocket and the comment stay; tool 2 as it was.
  EXPECT_EQ(text_of(file), "T1 P5 Z30 D6 ;6 mm drill\nT2 P2 Z20 D3\n");
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  InterpreterSettings next;
  next.tools = read_tool_table_file(file)->tools;
  std::istringstream in("G43 H1 G0 Z0\nM2\n");
  GcodeInterpreter job(in, "second.ngc", next);
  std::optional<Vector3d> end;
  while (auto b = job.next_block())
    if (const auto* r = std::get_if<RapidMove>(&b->payload)) end = r->end + b->modal.work_offset_mm + b->modal.tool_offset_mm;
  ASSERT_TRUE(end);
  EXPECT_EQ(*end, Vector3d(0, 0, 30));  // program Z0 with a 30 mm tool: machine Z 30 (50 before)
}

TEST_F(ToolTableFileTest, BadLinesNameTheirLine) {
  EXPECT_NE(error_of("T1 Z1\nT2 Z1 K4\n").find("bad.tbl:2: expected a word of T P X Y Z D"), std::string::npos)
      << error_of("T1 Z1\nT2 Z1 K4\n");
  EXPECT_NE(error_of("Z1 D2\n").find("bad.tbl:1: expected T, the tool number"), std::string::npos);
  EXPECT_NE(error_of("T1 Z1\n\nT1 Z2\n").find("bad.tbl:3: tool 1 again: line 1 gave it already"), std::string::npos);
  EXPECT_NE(error_of("T1 Zten\n").find("bad.tbl:1:"), std::string::npos);
  EXPECT_NE(error_of("T0 Z1\n").find("bad.tbl:1: expected T and a whole number from 1"), std::string::npos);
  // An offset nurbsd has no axis for would be lost when the file is written back.
  EXPECT_NE(error_of("T1 Z1 A5\n").find("bad.tbl:1: 'A5': nurbsd's machines have X Y Z only"), std::string::npos);
}

TEST_F(ToolTableFileTest, AFailedWriteLeavesTheOldFile) {
  const fs::path file = write("tool.tbl", "T1 P1 Z50 D6\n");
  ToolTable tools;
  tools.set(1, Tool{Vector3d(0, 0, 30), 6});
  EXPECT_THROW(write_tool_table_file(dir_ / "missing" / "tool.tbl", {tools, {}}), ToolTableFileError);
  EXPECT_EQ(text_of(file), "T1 P1 Z50 D6\n");
  EXPECT_FALSE(fs::exists(dir_ / "missing" / "tool.tbl.tmp"));
}

}  // namespace
}  // namespace nurbsd::interp
