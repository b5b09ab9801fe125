#include "CanonTrace.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <istream>
#include <numbers>
#include <sstream>

namespace nurbsd::interp::test {

namespace {

constexpr double print_rounding = 5e-5;  // rs274 prints 4 decimals

std::vector<double> numbers_of(const std::string& args) {
  std::vector<double> out;
  std::string token;
  std::istringstream in(args);
  while (in >> token) {
    while (!token.empty() && (token.back() == ',')) token.pop_back();
    try {
      std::size_t used = 0;
      double v = std::stod(token, &used);
      if (used == token.size()) out.push_back(v);
    } catch (const std::exception&) {
    }
  }
  return out;
}

struct CanonState {
  double unit = 1.0;  // mm per program unit
  Eigen::Vector3d g5x = Eigen::Vector3d::Zero();
  Eigen::Vector3d g92 = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();
  double rotation_deg = 0;
  int plane = 2;  // normal axis
  double feed = 0;
  Eigen::Vector3d program = Eigen::Vector3d::Zero();  // the last end point, program units
  // How far the printed offsets may be from the true ones, mm (4 decimals in the unit of their time).
  double g5x_rounding = 0, g92_rounding = 0, tool_rounding = 0;

  double rounding_mm() const {
    // The end point's own rounding and G92's go through the rotation, which may mix X and Y.
    return std::sqrt(2.0) * (print_rounding * unit + g92_rounding) + g5x_rounding + tool_rounding;
  }

  Eigen::Vector3d to_machine(const Eigen::Vector3d& p) const {
    Eigen::Matrix3d r = Eigen::AngleAxisd(rotation_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return r * (p * unit + g92) + g5x + tool;
  }
};

}  // namespace

std::string describe(const CanonStep& s) {
  auto p = [](const Eigen::Vector3d& v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x(), v.y(), v.z()); };
  switch (s.kind) {
    case CanonStep::Kind::traverse: return "traverse to " + p(s.end) + " mm";
    case CanonStep::Kind::feed: return fmt::format("feed to {} mm at {:.4f} mm/min", p(s.end), s.feed_mm_min);
    case CanonStep::Kind::arc:
      return fmt::format("arc to {} about {} (normal {}, turn {}) at {:.4f} mm/min", p(s.end), p(s.centre),
                         "XYZ"[s.normal_axis], s.turn, s.feed_mm_min);
    case CanonStep::Kind::dwell: return fmt::format("dwell {:.4f} s", s.seconds);
    case CanonStep::Kind::message: return fmt::format("message \"{}\"", s.text);
  }
  return "?";
}

std::vector<CanonStep> parse_canon(std::istream& in) {
  std::vector<CanonStep> steps;
  CanonState st;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::size_t n = line.find("N..... ");
    if (n == std::string::npos) continue;
    std::string call = line.substr(n + 7);
    std::size_t open = call.find('(');
    if (open == std::string::npos || call.back() != ')') continue;
    std::string name = call.substr(0, open);
    std::string args = call.substr(open + 1, call.size() - open - 2);
    std::vector<double> v = numbers_of(args);
    CanonStep s;
    s.origin_line = number;
    s.unit_mm = st.unit;
    s.rounding_mm = st.rounding_mm();
    if (name == "USE_LENGTH_UNITS") {
      st.unit = args.find("INCHES") != std::string::npos ? 25.4 : 1.0;
    } else if (name == "SET_G5X_OFFSET" && v.size() >= 4) {
      st.g5x = Eigen::Vector3d(v[1], v[2], v[3]) * st.unit;
      st.g5x_rounding = print_rounding * st.unit;
    } else if (name == "SET_G92_OFFSET" && v.size() >= 3) {
      st.g92 = Eigen::Vector3d(v[0], v[1], v[2]) * st.unit;
      st.g92_rounding = print_rounding * st.unit;
    } else if (name == "SET_XY_ROTATION" && !v.empty()) {
      st.rotation_deg = v[0];
    } else if (name == "USE_TOOL_LENGTH_OFFSET" && v.size() >= 3) {
      st.tool = Eigen::Vector3d(v[0], v[1], v[2]) * st.unit;
      st.tool_rounding = print_rounding * st.unit;
    } else if (name == "SELECT_PLANE") {
      st.plane = args.find("XZ") != std::string::npos ? 1 : args.find("YZ") != std::string::npos ? 0 : 2;
    } else if (name == "SET_FEED_RATE" && !v.empty()) {
      st.feed = v[0];
    } else if ((name == "STRAIGHT_TRAVERSE" || name == "STRAIGHT_FEED") && v.size() >= 3) {
      st.program = Eigen::Vector3d(v[0], v[1], v[2]);
      s.kind = name == "STRAIGHT_FEED" ? CanonStep::Kind::feed : CanonStep::Kind::traverse;
      s.end = st.to_machine(st.program);
      s.feed_mm_min = st.feed * st.unit;
      steps.push_back(s);
    } else if (name == "ARC_FEED" && v.size() >= 6) {
      // first_end, second_end, first_axis, second_axis, rotation, axis_end_point: in the plane's
      // order, X Y (G17), Z X (G18), Y Z (G19).
      int first = st.plane == 2 ? 0 : st.plane == 1 ? 2 : 1;
      int second = st.plane == 2 ? 1 : st.plane == 1 ? 0 : 2;
      Eigen::Vector3d end, centre = st.program;
      end[first] = v[0];
      end[second] = v[1];
      end[st.plane] = v[5];
      centre[first] = v[2];
      centre[second] = v[3];
      s.kind = CanonStep::Kind::arc;
      s.end = st.to_machine(end);
      s.centre = st.to_machine(centre);
      s.normal_axis = st.plane;
      s.turn = static_cast<int>(v[4]);
      s.feed_mm_min = st.feed * st.unit;
      st.program = end;
      steps.push_back(s);
    } else if (name == "DWELL" && !v.empty()) {
      s.kind = CanonStep::Kind::dwell;
      s.seconds = v[0];
      steps.push_back(s);
    } else if (name == "MESSAGE") {
      s.kind = CanonStep::Kind::message;
      std::size_t q1 = args.find('"'), q2 = args.rfind('"');
      s.text = q1 != std::string::npos && q2 > q1 ? args.substr(q1 + 1, q2 - q1 - 1) : args;
      steps.push_back(s);
    }
  }
  return steps;
}

std::optional<CanonStep> canon_step(const MotionBlock& block) {
  CanonStep s;
  s.origin_line = block.source.line;
  s.unit_mm = block.modal.program_in_inches ? 25.4 : 1.0;
  const Eigen::Vector3d shift = block.modal.work_offset_mm + block.modal.tool_offset_mm;
  s.feed_mm_min = block.modal.feed_mm_s * 60.0;
  if (const auto* r = std::get_if<RapidMove>(&block.payload)) {
    s.kind = CanonStep::Kind::traverse;
    s.end = r->end + shift;
  } else if (const auto* l = std::get_if<LinearMove>(&block.payload)) {
    s.kind = CanonStep::Kind::feed;
    s.end = l->end + shift;
  } else if (const auto* a = std::get_if<ArcMove>(&block.payload)) {
    s.kind = CanonStep::Kind::arc;
    s.end = a->end + shift;
    s.centre = a->centre + shift;
    Eigen::Index axis = 0;
    a->normal.cwiseAbs().maxCoeff(&axis);
    s.normal_axis = static_cast<int>(axis);
    int turns = a->extra_turns + 1;
    s.turn = a->direction == ArcDirection::counter_clockwise ? turns : -turns;
  } else if (const auto* d = std::get_if<Dwell>(&block.payload)) {
    s.kind = CanonStep::Kind::dwell;
    s.seconds = d->seconds;
  } else if (const auto* m = std::get_if<OperatorMessage>(&block.payload)) {
    s.kind = CanonStep::Kind::message;
    s.text = m->text;
  } else {
    return std::nullopt;
  }
  return s;
}

std::optional<std::string> compare_steps(const std::vector<CanonStep>& expected, const std::vector<CanonStep>& actual,
                                         double tolerance) {
  for (std::size_t i = 0; i < std::max(expected.size(), actual.size()); ++i) {
    if (i >= expected.size())
      return fmt::format("step {}: nurbsd has more: {} (program line {})", i + 1, describe(actual[i]), actual[i].origin_line);
    if (i >= actual.size())
      return fmt::format("step {}: nurbsd stops before LinuxCNC's {} (expected line {})", i + 1, describe(expected[i]),
                         expected[i].origin_line);
    const CanonStep& e = expected[i];
    const CanonStep& a = actual[i];
    const double tol_mm = tolerance * e.unit_mm + e.rounding_mm;
    bool same = e.kind == a.kind;
    if (same && e.kind != CanonStep::Kind::message && e.kind != CanonStep::Kind::dwell)
      same = (e.end - a.end).cwiseAbs().maxCoeff() <= tol_mm;
    if (same && (e.kind == CanonStep::Kind::feed || e.kind == CanonStep::Kind::arc))
      same = std::abs(e.feed_mm_min - a.feed_mm_min) <= print_rounding * e.unit_mm + 1e-9 * e.feed_mm_min;
    if (same && e.kind == CanonStep::Kind::arc) {
      // The centre in the plane: its height along the normal is a convention of each side.
      Eigen::Vector3d d = (e.centre - a.centre).cwiseAbs();
      d[e.normal_axis] = 0.0;
      same = d.maxCoeff() <= tol_mm && e.turn == a.turn && e.normal_axis == a.normal_axis;
    }
    if (same && e.kind == CanonStep::Kind::dwell) same = std::abs(e.seconds - a.seconds) <= print_rounding;
    if (same && e.kind == CanonStep::Kind::message) same = e.text == a.text;
    if (!same)
      return fmt::format("step {}: LinuxCNC {} (expected line {}), nurbsd {} (program line {})", i + 1, describe(e),
                         e.origin_line, describe(a), a.origin_line);
  }
  return std::nullopt;
}

}  // namespace nurbsd::interp::test
