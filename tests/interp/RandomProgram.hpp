#pragma once
// Random RS274/NGC programs (LinuxCNC's dialect) that both LinuxCNC's rs274 and nurbsd must
// accept: moves, arcs, units, offsets and rotation, G53, G28, canned cycles, loops, branches,
// subroutines with arguments, named parameters, expressions and debug messages, mixed by a seed.

#include <fmt/format.h>

#include <random>
#include <string>

namespace nurbsd::interp::test {

class RandomProgram {
 public:
  explicit RandomProgram(unsigned seed) : rng_(seed) {}

  std::string generate(int statements = 40) {
    out_ = "G17 G21 G90 G94 G40 G49 G80 G54\nF300\n";
    out_ += "o<step> sub\n  G91 G1 X#1 Y#2\n  G90\n  #<_last> = [#1 + #2]\no<step> endsub [#1 * 2]\n";
    out_ += "G0 X0 Y0 Z5\n";
    for (int i = 0; i < statements; ++i) statement(0);
    out_ += "G92.1\nG10 L2 P1 X0 Y0 Z0 R0\nM2\n";
    return out_;
  }

 private:
  double value(double lo, double hi) {
    double v = std::uniform_real_distribution<double>(lo, hi)(rng_);
    return std::round(v * 1000.0) / 1000.0;
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string num(double lo, double hi) { return fmt::format("{:.3f}", value(lo, hi)); }

  void statement(int depth) {
    switch (pick(depth > 1 ? 14 : 17)) {
      case 0: out_ += fmt::format("G0 X{} Y{}\n", num(-20, 20), num(-20, 20)); break;
      case 1: out_ += fmt::format("G1 X{} Y{} Z{}\n", num(-20, 20), num(-20, 20), num(-5, 5)); break;
      case 2: {
        double a = value(0.5, 5);
        switch (pick(3)) {
          case 0: out_ += fmt::format("G91 G2 X{:.3f} Y0 I{:.3f} J0\nG90\n", 2 * a, a); break;
          case 1: out_ += fmt::format("G91 G3 X0 Y{:.3f} I0 J{:.3f}\nG90\n", 2 * a, a); break;
          default: out_ += fmt::format("G91 G2 X{:.3f} Y{:.3f} I{:.3f} J0\nG90\n", a, a, a); break;
        }
        break;
      }
      // G92.1 first: LinuxCNC's interpreter moves its idea of the position on a rotation change as if no
      // G92/G52 offset were in force, while its canonical layer applies the offset rotated; nurbsd
      // keeps the machine where it is. Not generated, so that a difference here is a real one.
      case 3:
        out_ += fmt::format("G92.1\nG10 L2 P1 X{} Y{} Z{} R{}\n", num(-10, 10), num(-10, 10), num(-3, 3), num(-90, 90));
        break;
      case 4: out_ += fmt::format("G92 X{} Y{}\n", num(-5, 5), num(-5, 5)); break;
      case 5: out_ += pick(2) ? "G92.1\n" : fmt::format("G52 X{} Y{}\n", num(-5, 5), num(-5, 5)); break;
      case 6: out_ += fmt::format("G53 G0 X{} Y{}\n", num(-20, 20), num(-20, 20)); break;
      case 7: out_ += "G28 G91 Z0\nG90\n"; break;
      case 8: {
        double r = value(0, 3);
        out_ += fmt::format("G{} G81 X{} Y{} Z{:.3f} R{:.3f}\nG80\n", pick(2) ? 98 : 99, num(-10, 10), num(-10, 10),
                            r - value(1, 4), r);
        break;
      }
      case 9: {
        double r = value(0, 3);
        out_ += fmt::format("G{} G83 X{} Y{} Z{:.3f} R{:.3f} Q{}\nG80\n", pick(2) ? 98 : 99, num(-10, 10), num(-10, 10),
                            r - value(1, 4), r, num(0.4, 1.5));
        break;
      }
      case 10: out_ += fmt::format("#<v> = [{} * 2 + {} MOD 3]\nG1 X#<v> Y[#<v> / 2]\n", num(-4, 4), num(0, 9)); break;
      case 11: out_ += fmt::format("o<step> call [{}] [{}]\n(debug,ret #<_value> last #<_last> at #5420 #5421)\n",
                                   num(-3, 3), num(-3, 3)); break;
      case 12: out_ += pick(2) ? "G20\n" : "G21\n"; break;
      case 13: out_ += "(debug,pos #5420 #5421 #5422)\n"; break;
      case 14: {
        int label = ++label_;
        out_ += fmt::format("o{} repeat [{}]\n", label, 1 + pick(3));
        statement(depth + 1);
        out_ += fmt::format("o{} endrepeat\n", label);
        break;
      }
      case 15: {
        int label = ++label_;
        out_ += fmt::format("#<i{}> = 0\no{} while [#<i{}> LT {}]\n", label, label, label, 1 + pick(3));
        statement(depth + 1);
        out_ += fmt::format("#<i{}> = [#<i{}> + 1]\no{} endwhile\n", label, label, label);
        break;
      }
      default: {
        int label = ++label_;
        out_ += fmt::format("o{} if [#5420 GT {}]\n", label, num(-5, 5));
        statement(depth + 1);
        out_ += fmt::format("o{} else\n", label);
        statement(depth + 1);
        out_ += fmt::format("o{} endif\n", label);
        break;
      }
    }
  }

  std::mt19937 rng_;
  std::string out_;
  int label_ = 100;
};

}  // namespace nurbsd::interp::test
