// Where nurbs-plan writes its CSV: a file appears only once the program has planned to its end (it
// is written beside its place and renamed), but a pipe or device given as the CSV is written as it is,
// and stays what it was (renaming over /dev/null once replaced the device with a file).

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <algorithm>
#include <string>
#include <thread>

#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

TEST(NurbsPlanOutput, APipeGivenAsTheCsvIsWrittenAndStaysAPipe) {
  const auto dir = temp_dir("output");
  const std::string ngc = write_file(dir / "line.ngc", "G21 G90 G54\nG1 X10 F3000\nM2\n");
  const std::filesystem::path fifo = dir / "rows.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Read and write ends held here (O_RDWR never blocks on a FIFO), so the reader stops at a marker the
  // test writes after nurbs-plan is done, whether or not nurbs-plan ever wrote to the pipe.
  const int fd = ::open(fifo.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  const std::string marker = "#end of test\n";
  std::string rows;
  std::thread reader([&] {
    char buf[4096];
    while (rows.size() < marker.size() || rows.compare(rows.size() - marker.size(), marker.size(), marker) != 0) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n <= 0) break;
      rows.append(buf, static_cast<std::size_t>(n));
    }
  });
  const RunResult r = run_nurbs_plan(ngc + " --machine " + NURBSD_GANTRY_TOML + " --csv " + fifo.string());
  ASSERT_EQ(::write(fd, marker.data(), marker.size()), static_cast<ssize_t>(marker.size()));
  reader.join();
  ::close(fd);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(rows.rfind("t,x,y,z,feed,line", 0), 0u) << rows.substr(0, 80);
  EXPECT_GT(std::count(rows.begin(), rows.end(), '\n'), 100);
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_FALSE(std::filesystem::exists(fifo.string() + ".part"));
}

}  // namespace
}  // namespace nurbsd::test
