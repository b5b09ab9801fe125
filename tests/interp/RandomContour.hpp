#pragma once
// Random closed contours cut with cutter radius compensation, for rs274 and nurbsd to run alike:
// star-shaped polygons (so both convex and concave corners) whose edges are lines or arcs of
// either turn and any sweep (centre I J K or radius R), in G17 or G18, in mm or inches, edges in
// G90 or G91, G41/G42 with D from the tool table or G41.1/G42.1 with D as a diameter (negative at
// times: the other side), an entry from outside, a Z step or a feed change or coolant between moves
// at times, and the exit after G40. Some of them gouge; then
// both interpreters must refuse them at the same line.

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace nurbsd::interp::test {

class RandomContour {
 public:
  explicit RandomContour(unsigned seed) : rng_(seed) {}

  // Tool 1 of the tool table the program may use (G41 D1): its diameter, mm.
  static constexpr double tool1_diameter_mm = 3.0;

  std::string generate() {
    const bool zx = pick(4) == 0;
    a_ = zx ? 'Z' : 'X';
    b_ = zx ? 'X' : 'Y';
    ia_ = zx ? 'K' : 'I';
    ib_ = zx ? 'I' : 'J';
    const char normal = zx ? 'Y' : 'Z';
    unit_ = pick(4) == 0 ? 25.4 : 1.0;
    out_ = fmt::format("{} G90 G94 G40 G80 G54 {}\nF600\n", unit_ == 1.0 ? "G21" : "G20", zx ? "G18" : "G17");
    const int n = 3 + pick(6);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(value(0, 2 * std::numbers::pi));
    std::sort(angles.begin(), angles.end());
    if (pick(2)) std::reverse(angles.begin(), angles.end());
    std::vector<std::pair<double, double>> points;
    for (double t : angles) {
      const double r = value(6, 20);
      points.emplace_back(std::round(r * std::cos(t) * 1000) / 1000, std::round(r * std::sin(t) * 1000) / 1000);
    }
    const double out_angle = std::atan2(points[0].second, points[0].first);
    const double out_r = value(28, 35);
    out_ += fmt::format("G0 {}{} {}{} {}5\nG1 {}-1\n", a_, len(std::round(out_r * std::cos(out_angle) * 1000) / 1000),
                        b_, len(std::round(out_r * std::sin(out_angle) * 1000) / 1000), normal, normal);
    const char* side = pick(2) ? "41" : "42";
    switch (pick(3)) {
      case 0: out_ += fmt::format("G{} D1\n", side); break;
      case 1: out_ += fmt::format("G{}.1 D{}\n", side, len(value(0.2, 4))); break;
      default: out_ += fmt::format("G{}.1 D-{}\n", side, len(value(0.2, 4))); break;
    }
    const std::pair<double, double> start{std::round(out_r * std::cos(out_angle) * 1000) / 1000,
                                          std::round(out_r * std::sin(out_angle) * 1000) / 1000};
    if (pick(6) == 0)
      edge(start, points[0], true);  // an entry arc
    else
      out_ += fmt::format("G1 {}{} {}{}\n", a_, len(points[0].first), b_, len(points[0].second));
    for (int i = 1; i <= n; ++i) {
      between(normal);
      edge(points[i - 1], points[i % n]);
    }
    out_ += "G40\n";
    out_ += fmt::format("G1 {}{} {}{}\n", a_, len(out_r * std::cos(out_angle)), b_, len(out_r * std::sin(out_angle)));
    out_ += fmt::format("G0 {}5\nM2\n", normal);
    return out_;
  }

 private:
  double value(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  void between(char normal) {
    switch (pick(12)) {
      case 0: out_ += fmt::format("G1 {}-{}\n", normal, len(value(1, 3))); break;
      case 1: out_ += fmt::format("F{}\n", 300 + pick(600)); break;
      case 2: out_ += "M8\n"; break;
      case 3: out_ += "(a comment between two moves)\n"; break;
      default: break;
    }
  }

  void edge(std::pair<double, double> from, std::pair<double, double> to, bool arc = false) {
    // Absolute, or incremental from the programmed point.
    const bool incremental = pick(4) == 0;
    const double ea = incremental ? to.first - from.first : to.first, eb = incremental ? to.second - from.second : to.second;
    const std::string end = fmt::format("{}{} {}{}", a_, len(ea), b_, len(eb));
    const char* mode = incremental ? "G91 " : "";
    const char* back = incremental ? "G90\n" : "";
    if (!arc && pick(5) < 3) {
      out_ += fmt::format("{}G1 {}\n{}", mode, end, back);
      return;
    }
    // An arc through both ends: its centre on the chord's bisector, either side.
    const double ca = to.first - from.first, cb = to.second - from.second;
    const double length = std::hypot(ca, cb);
    const double h = value(-1.5, 1.5) * length;
    const double centre_a = from.first + ca / 2 - h * cb / length;
    const double centre_b = from.second + cb / 2 + h * ca / length;
    const int code = pick(2) ? 2 : 3;
    if (pick(3) == 0)  // R: the interpreters find the centre; negative asks for the longer arc
      out_ += fmt::format("{}G{} {} R{}{}\n{}", mode, code, end, pick(2) ? "-" : "",
                          len(std::hypot(centre_a - from.first, centre_b - from.second)), back);
    else
      out_ += fmt::format("{}G{} {} {}{} {}{}\n{}", mode, code, end, ia_, len(centre_a - from.first, 4), ib_,
                          len(centre_b - from.second, 4), back);
  }

  // A length in mm as the program writes it (mm or inches).
  std::string len(double mm, int decimals = 3) const {
    return fmt::format("{:.{}f}", mm / unit_, unit_ == 1.0 ? decimals : decimals + 1);
  }

  std::mt19937 rng_;
  std::string out_;
  char a_ = 'X', b_ = 'Y', ia_ = 'I', ib_ = 'J';
  double unit_ = 1.0;  // mm per program unit
};

}  // namespace nurbsd::interp::test
