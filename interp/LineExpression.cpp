// LineLexer's values: numbers, parameters, [expressions] with LinuxCNC's binary operators and
// their precedence, and its functions.

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>

#include "interp/LineLexer.hpp"
#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

namespace {

constexpr int max_depth = 64;              // brackets, signs and parameter indirections nested in one value
constexpr double equal_tolerance = 1e-4;   // LinuxCNC's EQ and NE

bool is_letter(char c) { return c >= 'A' && c <= 'Z'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

enum class Op { Power, Times, Divide, Modulo, Plus, Minus, Eq, Ne, Gt, Ge, Lt, Le, And, Or, Xor };

struct OpName {
  std::string_view text;
  Op op;
  int precedence;  // LinuxCNC's: ** above * / MOD above + - above comparisons above AND OR XOR
};
constexpr OpName operators[] = {
    {"**", Op::Power, 6}, {"*", Op::Times, 5},  {"/", Op::Divide, 5}, {"MOD", Op::Modulo, 5},
    {"+", Op::Plus, 4},   {"-", Op::Minus, 4},  {"EQ", Op::Eq, 3},    {"NE", Op::Ne, 3},
    {"GT", Op::Gt, 3},    {"GE", Op::Ge, 3},    {"LT", Op::Lt, 3},    {"LE", Op::Le, 3},
    {"AND", Op::And, 2},  {"OR", Op::Or, 2},    {"XOR", Op::Xor, 2},
};

const OpName* operator_at(std::string_view text) {
  for (const OpName& o : operators)
    if (text.substr(0, o.text.size()) == o.text) return &o;
  return nullptr;
}

}  // namespace

double LineLexer::real_value() {
  if (++depth_ > max_depth) fail(pos_, "value nested too deeply");
  if (pos_ >= text_.size())
    fail(pos_, fmt::format("{} has no value: expected a number, #parameter or [expression]",
                           text_[word_start_]));
  char c = text_[pos_];
  double value = 0;
  if (c == '[') {
    value = bracketed();
  } else if (c == '#') {
    ++pos_;
    value = read_parameter();
  } else if (c == '-' || c == '+') {
    ++pos_;
    value = c == '-' ? -real_value() : real_value();
  } else if (is_digit(c) || c == '.') {
    value = number();
  } else if (is_letter(c)) {
    value = function_call();
  } else {
    fail(pos_, fmt::format("unexpected '{}': expected a number, #parameter or [expression]", c));
  }
  --depth_;
  return value;
}

double LineLexer::number() {
  std::size_t start = pos_;
  bool dot = false;
  while (pos_ < text_.size() && (is_digit(text_[pos_]) || (text_[pos_] == '.' && !dot))) {
    dot = dot || text_[pos_] == '.';
    ++pos_;
  }
  double value = 0;
  const char* first = text_.data() + start;
  const char* last = text_.data() + pos_;
  auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last)
    fail(start, fmt::format("'{}' is not a number", std::string_view(first, last - first)));
  return value;
}

ParameterRef LineLexer::parameter_ref() {
  std::size_t start = pos_;
  if (pos_ < text_.size() && text_[pos_] == '<') {
    std::size_t close = text_.find('>', pos_);
    if (close == std::string::npos) fail(pos_, "expected '>' to close the parameter name #<...>");
    if (close == pos_ + 1) fail(pos_, "the parameter name #<> is empty");
    ParameterRef ref;
    ref.name = text_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return ref;
  }
  if (pos_ >= text_.size()) fail(pos_, "'#' needs a parameter number or <name>");
  double raw = real_value();
  if (!(raw >= ParameterTable::first - 1e-9 && raw <= ParameterTable::last + 1e-9) ||
      std::abs(raw - std::round(raw)) > 1e-9)
    fail(start, fmt::format("parameter number #{} does not exist: expected an integer from {} to {}",
                            raw, ParameterTable::first, ParameterTable::last));
  return ParameterRef{static_cast<int>(std::lround(raw)), {}};
}

double LineLexer::read_parameter() {
  std::size_t start = pos_;
  ParameterRef ref = parameter_ref();
  if (ref.name.empty()) return parameters_->get(ref.index);
  std::optional<double> v = parameters_->named(ref.name);
  if (!v) fail(start - 1, fmt::format("named parameter #<{}> is not defined", ref.name));
  return *v;
}

double LineLexer::bracketed() {
  std::size_t open = pos_++;
  double value = expression(0);
  if (pos_ >= text_.size() || text_[pos_] != ']') {
    if (pos_ < text_.size() && is_letter(text_[pos_])) {
      std::size_t start = pos_;
      while (pos_ < text_.size() && is_letter(text_[pos_])) ++pos_;
      fail(start, fmt::format("{} is not an operator: expected ** * / MOD + - EQ NE GT GE LT LE AND OR XOR "
                              "or ']'",
                              std::string_view(text_).substr(start, pos_ - start)));
    }
    fail(pos_, fmt::format("expected ']' to close the '[' at column {}", columns_[open]));
  }
  ++pos_;
  return value;
}

// Precedence climbing; every operator is left-associative, as in LinuxCNC.
double LineLexer::expression(int min_precedence) {
  double value = real_value();
  for (;;) {
    if (pos_ >= text_.size()) return value;
    const OpName* op = operator_at(std::string_view(text_).substr(pos_));
    if (!op || op->precedence <= min_precedence) return value;
    std::size_t at = pos_;
    pos_ += op->text.size();
    double rhs = expression(op->precedence);
    switch (op->op) {
      case Op::Power:
        if (value < 0 && rhs != std::floor(rhs))
          fail(at, fmt::format("{} ** {}: a negative number to a fractional power", value, rhs));
        value = std::pow(value, rhs);
        break;
      case Op::Times: value *= rhs; break;
      case Op::Divide:
        if (rhs == 0.0) fail(at, "division by zero");
        value /= rhs;
        break;
      case Op::Modulo:
        if (rhs == 0.0) fail(at, "MOD by zero");
        value = std::fmod(value, rhs);
        if (value < 0) value += std::abs(rhs);
        break;
      case Op::Plus: value += rhs; break;
      case Op::Minus: value -= rhs; break;
      case Op::Eq: value = std::abs(value - rhs) < equal_tolerance ? 1.0 : 0.0; break;
      case Op::Ne: value = std::abs(value - rhs) >= equal_tolerance ? 1.0 : 0.0; break;
      case Op::Gt: value = value > rhs ? 1.0 : 0.0; break;
      case Op::Ge: value = value >= rhs ? 1.0 : 0.0; break;
      case Op::Lt: value = value < rhs ? 1.0 : 0.0; break;
      case Op::Le: value = value <= rhs ? 1.0 : 0.0; break;
      case Op::And: value = (value != 0.0 && rhs != 0.0) ? 1.0 : 0.0; break;
      case Op::Or: value = (value != 0.0 || rhs != 0.0) ? 1.0 : 0.0; break;
      case Op::Xor: value = ((value != 0.0) != (rhs != 0.0)) ? 1.0 : 0.0; break;
    }
  }
}

double LineLexer::function_call() {
  std::size_t start = pos_;
  while (pos_ < text_.size() && is_letter(text_[pos_])) ++pos_;
  std::string_view name = std::string_view(text_).substr(start, pos_ - start);
  static constexpr std::string_view known[] = {"SIN", "COS", "TAN", "ATAN", "SQRT", "ABS", "ACOS", "ASIN",
                                               "EXP", "LN",  "FIX", "FUP",  "ROUND", "EXISTS"};
  bool found = false;
  for (auto k : known) found = found || k == name;
  if (!found)
    fail(word_start_, fmt::format("{} has no value: expected a number, #parameter or [expression] after it "
                                  "(functions: ABS ACOS ASIN ATAN COS EXISTS EXP FIX FUP LN ROUND SIN SQRT TAN)",
                                  text_[word_start_]));
  if (pos_ >= text_.size() || text_[pos_] != '[') fail(pos_, fmt::format("expected '[' after {}", name));
  if (name == "EXISTS") {
    // EXISTS[#<name>] whether a named parameter is set; EXISTS[#n] whether n is a parameter number.
    ++pos_;
    if (pos_ >= text_.size() || text_[pos_] != '#') fail(pos_, "EXISTS takes a parameter: EXISTS[#<name>] or EXISTS[#n]");
    ++pos_;
    double exists = 0.0;
    if (pos_ < text_.size() && text_[pos_] == '<') {
      exists = parameters_->named(parameter_ref().name) ? 1.0 : 0.0;
    } else {
      double index = real_value();
      exists = ParameterTable::valid(static_cast<int>(index)) && index == std::floor(index) ? 1.0 : 0.0;
    }
    if (pos_ >= text_.size() || text_[pos_] != ']') fail(pos_, "expected ']' to close EXISTS[");
    ++pos_;
    return exists;
  }
  double arg = bracketed();
  if (name == "ATAN") {
    if (pos_ + 1 >= text_.size() || text_[pos_] != '/' || text_[pos_ + 1] != '[')
      fail(pos_, "ATAN is written ATAN[y]/[x]: expected '/[' here");
    ++pos_;
    double x = bracketed();
    return degrees(std::atan2(arg, x));
  }
  if (name == "SIN") return std::sin(radians(arg));
  if (name == "COS") return std::cos(radians(arg));
  if (name == "TAN") return std::tan(radians(arg));
  if (name == "ABS") return std::abs(arg);
  if (name == "EXP") return std::exp(arg);
  if (name == "FIX") return std::floor(arg);
  if (name == "FUP") return std::ceil(arg);
  if (name == "ROUND") return std::round(arg);
  if (name == "ACOS" || name == "ASIN") {
    if (arg < -1.0 || arg > 1.0) fail(start, fmt::format("{} of {}: expected a value from -1 to 1", name, arg));
    return degrees(name == "ACOS" ? std::acos(arg) : std::asin(arg));
  }
  if (name == "LN") {
    if (arg <= 0) fail(start, fmt::format("LN of {}: expected a positive number", arg));
    return std::log(arg);
  }
  if (arg < 0) fail(start, fmt::format("SQRT of a negative number ({})", arg));
  return std::sqrt(arg);
}

}  // namespace nurbsd::interp
