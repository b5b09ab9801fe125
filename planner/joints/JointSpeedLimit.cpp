#include "planner/joints/JointSpeedLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "kinematics/JointRates.hpp"
#include "planner/trajectory/PathError.hpp"

namespace nurbsd::planner {

struct JointSpeedLimit::Move {
  const ArcLengthTable* table;
  const RotationalInterpolation* orientation;
  int line;
  double s_origin;  // table's s at the curve's start
  bool on_the_spot;
};

namespace {

std::string at_point(const Eigen::Vector3d& p) { return fmt::format("({:.3f}, {:.3f}, {:.3f}) mm", p.x(), p.y(), p.z()); }

}  // namespace

JointSpeedLimit::JointSpeedLimit(const kinematics::Kinematics& kinematics, const Eigen::Quaterniond& fixed_orientation,
                                 const JointSpeedLimitOptions& options)
    : kinematics_(&kinematics), fixed_orientation_(fixed_orientation.normalized()), options_(options) {
  if (!(options.path_accel_mm_s2 > 0.0) || !(options.max_spacing_mm > 0.0) || !(options.difference_mm > 0.0) ||
      !(options.min_speed_mm_s > 0.0))
    throw std::invalid_argument("joint speed limit: path acceleration, sample spacing, difference and minimum speed must be > 0");
  q_ = kinematics::JointVector::Zero(kinematics.joint_count());
}

Eigen::Vector3d JointSpeedLimit::point(const Move& move, double u) const {
  const Curve& curve = move.table->curve();
  return curve.point(move.on_the_spot ? curve.u_begin() : u);
}

Eigen::Isometry3d JointSpeedLimit::pose(const Move& move, double u, double& s) const {
  const Curve& curve = move.table->curve();
  const CurveDerivatives d = curve.derivatives(u, move.orientation ? 3 : 0);
  s = move.table->length_at(u) - move.s_origin;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = move.on_the_spot ? point(move, u) : d.point;
  p.linear() = (move.orientation ? move.orientation->orientation(s / move.table->length(), d) : fixed_orientation_)
                   .toRotationMatrix();
  return p;
}

void JointSpeedLimit::solve(const Move& move, double u, const kinematics::JointVector& seed, kinematics::JointVector& q,
                            kinematics::JointVector& dq, double& s) const {
  const kinematics::Kinematics& k = *kinematics_;
  const Eigen::Isometry3d x = pose(move, u, s);
  if (const kinematics::IkResult r = k.inverse(x, seed, q); !r) {
    const std::string what = r.status == kinematics::IkStatus::joint_limit ? "crosses a joint's travel" : "leaves the workspace";
    throw PathError(move.line, r.joint, fmt::format("the path {} at {}: {}", what, at_point(x.translation()), kinematics::describe(r, k)));
  }
  const Curve& curve = move.table->curve();
  kinematics::Twist per_mm = kinematics::Twist::Zero();
  if (!move.on_the_spot) per_mm.head<3>() = curve.derivatives(u, 1).d1.normalized();
  if (move.orientation) {
    // The tool's angular velocity per mm: R(s+h) R(s-h)^T = exp([w] 2h).
    const double du = options_.difference_mm / move.table->speed_at(u);
    double sa = 0.0, sb = 0.0;
    const Eigen::Isometry3d a = pose(move, std::max(u - du, curve.u_begin()), sa);
    const Eigen::Isometry3d b = pose(move, std::min(u + du, curve.u_end()), sb);
    const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
    per_mm.tail<3>() = turn.axis() * (turn.angle() / (sb - sa));
  }
  if (const kinematics::JointRatesResult r = kinematics::joint_rates(k, q, per_mm, dq); !r.ok) {
    const int j = kinematics::most_singular_joint(k, q);
    throw PathError(move.line, j,
                    fmt::format("the path meets a singularity at {}: joint '{}' would need an unbounded speed (the "
                                "Jacobian's smallest singular value is {:.3g})",
                                at_point(x.translation()), k.joints()[std::size_t(j)].name, r.smallest_singular));
  }
}

JointSpeedLimit::Sample JointSpeedLimit::sample(const Move& move, double u, const kinematics::JointVector& seed) const {
  Sample out;
  out.u = u;
  solve(move, u, seed, out.q, out.dq, out.s);
  const Curve& curve = move.table->curve();
  const double du = options_.difference_mm / move.table->speed_at(u);
  kinematics::JointVector qa, qb, dqa, dqb;
  double sa = 0.0, sb = 0.0;
  solve(move, std::max(u - du, curve.u_begin()), out.q, qa, dqa, sa);
  solve(move, std::min(u + du, curve.u_end()), out.q, qb, dqb, sb);
  out.ddq = (dqb - dqa) / (sb - sa);
  return out;
}

double JointSpeedLimit::interval_limit(const Move& move, const kinematics::JointVector& peak_dq,
                                       const kinematics::JointVector& peak_ddq, const Eigen::Vector3d& where) const {
  const auto joints = kinematics_->joints();
  const double a_path = options_.path_accel_mm_s2;
  double v = std::numeric_limits<double>::infinity();
  int binding = -1;
  for (int i = 0; i < kinematics_->joint_count(); ++i) {
    const kinematics::JointLimit& j = joints[std::size_t(i)];
    const double by_speed = peak_dq[i] > 0.0 ? j.max_velocity / peak_dq[i] : std::numeric_limits<double>::infinity();
    const double accel_left = j.max_accel - peak_dq[i] * a_path;
    if (!(accel_left > 0.0) && by_speed >= options_.min_speed_mm_s)
      throw PathError(move.line, i,
                      fmt::format("joint '{}' turns {:.3f} {} per mm of path near {}, so the path acceleration of {} "
                                  "mm/s^2 alone would need {:.1f} {}/s^2 of it, limit {:.1f} {}/s^2: here the path "
                                  "acceleration must stay below {:.1f} mm/s^2 (or the path keep farther from a "
                                  "singularity)",
                                  j.name, kinematics::to_user_units(j, peak_dq[i]), kinematics::user_unit(j), at_point(where), a_path,
                                  kinematics::to_user_units(j, peak_dq[i] * a_path), kinematics::user_unit(j),
                                  kinematics::to_user_units(j, j.max_accel), kinematics::user_unit(j), j.max_accel / peak_dq[i]));
    const double by_accel = peak_ddq[i] > 0.0 ? std::sqrt(std::max(accel_left, 0.0) / peak_ddq[i])
                                              : std::numeric_limits<double>::infinity();
    if (std::min(by_speed, by_accel) < v) v = std::min(by_speed, by_accel), binding = i;
  }
  if (v < options_.min_speed_mm_s) {
    const kinematics::JointLimit& j = joints[std::size_t(binding)];
    throw PathError(move.line, binding,
                    fmt::format("joint '{}' turns {:.3f} {} per mm of path near {} and its rate changes so fast that "
                                "its limits allow only {:.3g} mm/s there: a singularity, or a jump of the joint's rate "
                                "(a curvature jump where the tool turns with the tangent)",
                                j.name, kinematics::to_user_units(j, peak_dq[binding]), kinematics::user_unit(j), at_point(where), v));
  }
  return v;
}

PathError JointSpeedLimit::jump_error(const Move& move, const Sample& a, const Sample& b) const {
  // The joint whose rate asks the most of its speed limit at either end.
  const auto joints = kinematics_->joints();
  int j = 0;
  double worst = -1.0;
  for (int i = 0; i < a.q.size(); ++i) {
    const double load = std::max(std::abs(a.dq[i]), std::abs(b.dq[i])) / joints[std::size_t(i)].max_velocity;
    if (load > worst) worst = load, j = i;
  }
  const kinematics::JointLimit& limit = joints[std::size_t(j)];
  const double rate = std::max(std::abs(a.dq[j]), std::abs(b.dq[j]));
  return PathError(move.line, j,
                   fmt::format("the path passes a singularity near {}: joint '{}' turns {:.4g} {} per mm of path and "
                               "more (unbounded as the path goes on), so its speed limit allows {:.3g} mm/s at most",
                               at_point(point(move, a.u)), limit.name, kinematics::to_user_units(limit, rate),
                               kinematics::user_unit(limit), limit.max_velocity / rate));
}

PathError JointSpeedLimit::failure_after(const Move& move, const Sample& good, double u, const PathError& failure) const {
  // Where between the last good sample and u a joint leaves its travel, and whether the joints
  // swing there; the edge of the workspace is news enough (the arm stretches into it).
  if (failure.joint() < 0) return failure;
  Sample last = good;
  double bad = u;
  for (int k = 0; k < kMaxDepth; ++k) {
    try {
      last = sample(move, 0.5 * (last.u + bad), last.q);
    } catch (const PathError&) {
      bad = 0.5 * (last.u + bad);
    }
  }
  return smooth(good, last) ? failure : jump_error(move, good, last);
}

bool JointSpeedLimit::smooth(const Sample& a, const Sample& b) const {
  const double h = b.s - a.s;
  for (int i = 0; i < a.q.size(); ++i) {
    // The trapezoid rule over h: off by h^3/12 of the next derivative on a smooth stretch.
    const double dq = std::max(std::abs(a.dq[i]), std::abs(b.dq[i]));
    if (std::abs(b.q[i] - a.q[i] - 0.5 * (a.dq[i] + b.dq[i]) * h) > kJointTolerance + kRelativeTolerance * dq * h)
      return false;
    if (std::abs(b.dq[i] - a.dq[i] - 0.5 * (a.ddq[i] + b.ddq[i]) * h) > kRateTolerance + kRelativeTolerance * dq)
      return false;
  }
  return true;
}

void JointSpeedLimit::cover(const Move& move, const Sample& a, const Sample& b, Peaks& peaks, int depth) const {
  if (!smooth(a, b)) {
    // A rate no path speed over min_speed_mm_s can keep is a singularity already: no need to split on.
    const auto joints = kinematics_->joints();
    bool unbounded = depth >= kMaxDepth;
    for (int i = 0; i < a.q.size(); ++i)
      unbounded = unbounded || joints[std::size_t(i)].max_velocity <
                                   options_.min_speed_mm_s * std::max(std::abs(a.dq[i]), std::abs(b.dq[i]));
    if (unbounded) throw jump_error(move, a, b);
    Sample mid;
    try {
      mid = sample(move, 0.5 * (a.u + b.u), a.q);
    } catch (const PathError&) {
      // Both ends were fine and the joints swing between them: the swing, not its end, is the news.
      if (depth >= kSwingDepth) throw jump_error(move, a, b);
      throw;
    }
    cover(move, a, mid, peaks, depth + 1);
    cover(move, mid, b, peaks, depth + 1);
    return;
  }
  // Between a and b, |q'| grows by at most max|q''| h/2 over the nearer sample, |q''| by about half its step.
  const double h = b.s - a.s;
  const kinematics::JointVector ddq = a.ddq.cwiseAbs().cwiseMax(b.ddq.cwiseAbs());
  peaks.dq = peaks.dq.cwiseMax(a.dq.cwiseAbs().cwiseMax(b.dq.cwiseAbs()) + ddq * (0.5 * h));
  peaks.ddq = peaks.ddq.cwiseMax(ddq + 0.5 * (b.ddq - a.ddq).cwiseAbs());
}

std::vector<SpeedLimitInterval> JointSpeedLimit::limits(const ArcLengthTable& table,
                                                        const RotationalInterpolation* orientation, int line,
                                                        bool on_the_spot) {
  const auto& intervals = table.intervals();
  const Move move{&table, orientation, line, intervals.front().s0, on_the_spot};
  std::vector<SpeedLimitInterval> out;
  out.reserve(intervals.size());
  if (!started_) {
    // The machine stands at the first move's start with the fixed tool orientation (as the
    // daemon's drives and nurbs-plan's first setpoint are solved from the zero seed).
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = fixed_orientation_.toRotationMatrix();
    start.translation() = table.curve().point(intervals.front().u0);
    const kinematics::JointVector zero = q_;
    if (const kinematics::IkResult r = kinematics_->inverse(start, zero, q_); !r)
      throw PathError(line, r.joint,
                      fmt::format("the path starts out of reach at {}: {}", at_point(start.translation()),
                                  kinematics::describe(r, *kinematics_)));
    started_ = true;
  }
  Sample prev = sample(move, intervals.front().u0, q_);
  entry_ = {prev.dq, prev.ddq};
  // The same pose solved from the last joints gives them back, unless the orientation jumps here.
  const kinematics::JointVector jump = (prev.q - q_).cwiseAbs();
  if (int j = 0; jump.maxCoeff(&j) > kJointTolerance) {
    const kinematics::JointLimit& limit = kinematics_->joints()[std::size_t(j)];
    throw PathError(line, j,
                    fmt::format("joint '{}' would jump by {:.3f} {} where this move starts at {}: the tool "
                                "orientation changes there (a corner, or the first move's tangent away from the "
                                "fixed tool orientation), and a turn on the spot is not planned",
                                limit.name, kinematics::to_user_units(limit, jump[j]), kinematics::user_unit(limit),
                                at_point(point(move, intervals.front().u0))));
  }
  for (const ArcLengthInterval& in : intervals) {
    const int n = std::max(2, static_cast<int>(std::ceil((in.s1 - in.s0) / options_.max_spacing_mm)));
    Peaks peaks{kinematics::JointVector::Zero(prev.q.size()), kinematics::JointVector::Zero(prev.q.size())};
    for (int k = 1; k <= n; ++k) {
      const double u = k == n ? in.u1 : in.u0 + (in.u1 - in.u0) * k / n;
      Sample cur;
      try {
        cur = sample(move, u, prev.q);
      } catch (const PathError& e) {
        throw failure_after(move, prev, u, e);
      }
      cover(move, prev, cur, peaks, 0);
      prev = std::move(cur);
    }
    const Eigen::Vector3d where = point(move, 0.5 * (in.u0 + in.u1));
    out.push_back({in.s1 - move.s_origin, interval_limit(move, peaks.dq, peaks.ddq, where)});
  }
  out.back().s_end = table.length();
  exit_ = {prev.dq, prev.ddq};
  q_ = prev.q;
  started_ = true;
  return out;
}

}  // namespace nurbsd::planner
