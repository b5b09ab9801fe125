#pragma once
// Random closed contours cut with cutter radius compensation, for rs274 and nurbsd to run alike:
// star-shaped polygons (so both convex and concave corners) whose edges are lines or arcs of
// either turn and any sweep, in G17 or G18, G41/G42 with D from the tool table or G41.1/G42.1
// with D as a diameter (negative at times: the other side), an entry from outside, a Z step or a
// feed change or coolant between moves at times, and the exit after G40. Some of them gouge; then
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
    out_ = fmt::format("G21 G90 G94 G40 G80 G54 {}\nF600\n", zx ? "G18" : "G17");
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
    out_ += fmt::format("G0 {}{:.3f} {}{:.3f} {}5\nG1 {}-1\n", a_, out_r * std::cos(out_angle), b_,
                        out_r * std::sin(out_angle), normal, normal);
    const char* side = pick(2) ? "41" : "42";
    switch (pick(3)) {
      case 0: out_ += fmt::format("G{} D1\n", side); break;
      case 1: out_ += fmt::format("G{}.1 D{:.3f}\n", side, value(0.2, 4)); break;
      default: out_ += fmt::format("G{}.1 D{:.3f}\n", side, -value(0.2, 4)); break;
    }
    out_ += fmt::format("G1 {}{:.3f} {}{:.3f}\n", a_, points[0].first, b_, points[0].second);
    for (int i = 1; i <= n; ++i) {
      between(normal);
      edge(points[i - 1], points[i % n]);
    }
    out_ += "G40\n";
    out_ += fmt::format("G1 {}{:.3f} {}{:.3f}\n", a_, out_r * std::cos(out_angle), b_, out_r * std::sin(out_angle));
    out_ += fmt::format("G0 {}5\nM2\n", normal);
    return out_;
  }

 private:
  double value(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  void between(char normal) {
    switch (pick(12)) {
      case 0: out_ += fmt::format("G1 {}-{:.3f}\n", normal, value(1, 3)); break;
      case 1: out_ += fmt::format("F{}\n", 300 + pick(600)); break;
      case 2: out_ += "M8\n"; break;
      case 3: out_ += "(a comment between two moves)\n"; break;
      default: break;
    }
  }

  void edge(std::pair<double, double> from, std::pair<double, double> to) {
    if (pick(5) < 3) {
      out_ += fmt::format("G1 {}{:.3f} {}{:.3f}\n", a_, to.first, b_, to.second);
      return;
    }
    // An arc through both ends: its centre on the chord's bisector, either side.
    const double ca = to.first - from.first, cb = to.second - from.second;
    const double length = std::hypot(ca, cb);
    const double h = value(-1.5, 1.5) * length;
    const double centre_a = from.first + ca / 2 - h * cb / length;
    const double centre_b = from.second + cb / 2 + h * ca / length;
    out_ += fmt::format("G{} {}{:.3f} {}{:.3f} {}{:.4f} {}{:.4f}\n", pick(2) ? 2 : 3, a_, to.first, b_, to.second, ia_,
                        centre_a - from.first, ib_, centre_b - from.second);
  }

  std::mt19937 rng_;
  std::string out_;
  char a_ = 'X', b_ = 'Y', ia_ = 'I', ib_ = 'J';
};

}  // namespace nurbsd::interp::test
