#pragma once
// An endless-or-bounded CAM-style G-code program made line by line on demand (a streambuf), so a
// 10-million-line program can be interpreted without being stored anywhere: short G1 moves with
// three decimals, G2/G3 arcs, and now and then a G6.2 NURBS of order 4, the mix a CAM
// post-processor writes.

#include <cmath>
#include <cstdio>
#include <streambuf>
#include <string>
#include <utility>

namespace nurbsd::bench {

class CamProgramSource : public std::streambuf {
 public:
  // setup: the first line (units, plane, offsets, path mode); by default corners are blended (G64 P0.01).
  explicit CamProgramSource(long lines, std::string setup = "G21 G17 G40 G49 G54 G80 G90 G94 G64 P0.01\n")
      : lines_(lines), setup_(std::move(setup)) {}
  long lines_made() const { return made_; }

 protected:
  int_type underflow() override {
    if (made_ >= lines_) return traits_type::eof();
    make_line();
    ++made_;
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_[0]);
  }

 private:
  void printf_line(const char* format, double a = 0, double b = 0, double c = 0, double d = 0) {
    char buf[160];
    int n = std::snprintf(buf, sizeof buf, format, a, b, c, d);
    line_.assign(buf, static_cast<std::size_t>(n));
  }

  void make_line() {
    if (made_ == 0) return line_.assign(setup_), void();
    if (made_ == 1) return line_.assign("G0 X0 Y0 Z5 M3 S12000\n"), void();
    if (made_ == 2) return line_.assign("G1 Z-1 F1200\n"), void();
    long step = made_ % 400;
    if (step >= 380 && step < 396) return nurbs_line(step - 380);
    if (step % 10 == 9) {
      // Quarter circle of radius 2 about a centre to the left of the current point.
      double cx = x_ - 2.0, cy = y_;
      double ex = cx, ey = cy + 2.0;
      printf_line("G3 X%.4f Y%.4f I%.4f J%.4f\n", ex, ey, cx - x_, cy - y_);
      x_ = ex, y_ = ey;
      return;
    }
    angle_ += 0.01;
    x_ += 0.5 * std::cos(angle_);
    y_ += 0.5 * std::sin(angle_);
    if (step % 10 == 0 || step == 396)  // a NURBS leaves no motion mode behind
      printf_line("G1 X%.3f Y%.3f Z%.3f\n", x_, y_, -1.0 + 0.1 * std::sin(angle_));
    else
      printf_line("X%.3f Y%.3f\n", x_, y_);
  }

  // 16 lines: 12 control points (the first at the current position), 4 end knots.
  void nurbs_line(long i) {
    if (i == 0) {
      printf_line("G6.2 X%.4f Y%.4f R1 K0 P4\n", x_, y_);
      return;
    }
    if (i < 12) {
      x_ += 0.3;
      y_ += (i % 2 ? 0.2 : -0.1);
      double knot = i < 4 ? 0.0 : static_cast<double>(i - 3);
      printf_line("X%.4f Y%.4f R%.1f K%.0f\n", x_, y_, 1.0 + 0.1 * static_cast<double>(i % 3), knot);
      return;
    }
    printf_line("K9\n");
  }

  long lines_;
  std::string setup_;
  long made_ = 0;
  double x_ = 0, y_ = 0, angle_ = 0;
  std::string line_;
};

}  // namespace nurbsd::bench
