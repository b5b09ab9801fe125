// A long O-word loop streams: its moves are made as they are read and nothing of them is kept.
// The memory bound holds only without AddressSanitizer, so this program runs on the Release build too
// (label unit-release).

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <sstream>

#include "interp/GcodeInterpreter.hpp"
#include "tests/UnderAddressSanitizer.hpp"

namespace nurbsd::interp {
namespace {

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

TEST(ControlFlow, ALongLoopRunsInBoundedMemory) {
  // 200 000 turns of a loop make as many moves as a 200 000-line file, and keep nothing of them.
  std::istringstream in("F1000\n#1 = 0\no1 while [#1 LT 200000]\nG1 X[#1 MOD 10]\n#1 = [#1 + 1]\no1 endwhile\nM2\n");
  GcodeInterpreter interpreter(in, "loop.ngc");
  std::size_t moves = 0;
  long before = 0;
  while (auto block = interpreter.next_block()) {
    if (++moves == 1000) before = peak_rss_kb();
  }
  EXPECT_EQ(moves, 200000u + 1u);  // the moves and M2
#if defined(NURBSD_UNDER_ASAN)
  (void)before;  // AddressSanitizer keeps freed memory in quarantine: its RSS says nothing here
#else
  EXPECT_LT(peak_rss_kb() - before, 2048) << "memory grew with the iterations";
#endif
}

}  // namespace
}  // namespace nurbsd::interp
