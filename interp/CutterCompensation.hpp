#pragma once
// Cutter radius compensation (G41/G42, G41.1/G42.1, G40) as LinuxCNC's RS274/NGC interpreter does
// it, in the program's coordinates and in the plane of G17 or G18: the tool centre runs one radius
// left or right of the programmed path; the entry move ends tangent to the path's offset, a convex
// corner is rounded by an arc about the programmed corner, a concave one ends the previous move
// where the two offset paths meet. Since a move's end depends on the next move, every move is held
// until the next one is known (with the blocks that come between them, so that the order stays),
// which is one move of lookahead and memory that does not grow with the program.
//
// A gouge (an offset that crosses itself, an arc or a corner the tool does not fit in, an entry
// move no longer than the radius) is a ProgramError at the move that reveals it, in LinuxCNC's words.

#include <Eigen/Core>
#include <cstddef>
#include <variant>
#include <vector>

#include "interp/ArcCentre.hpp"
#include "interp/MotionBlock.hpp"
#include "interp/SourceLocation.hpp"

namespace nurbsd::interp {

enum class CompSide { left, right };

// A move of the compensated path, in program coordinates (mm).
struct CompensatedMove {
  enum class Kind { rapid, feed, arc };
  Kind kind = Kind::feed;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();   // set when the move is released
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // arc: at the start's height along the normal
  int turn = 1;                                      // arc: +n counter-clockwise, -n clockwise, n turns
  SourceLocation at;
  MotionModal modal;
};

// What comes out, in program order: compensated moves and the blocks that were held behind them.
using CompensatedItem = std::variant<CompensatedMove, MotionBlock>;

class CutterCompensation {
 public:
  // radius_mm > 0. `tool` is where the tool stands (program coordinates); inches only chooses
  // LinuxCNC's gouge tolerance.
  void turn_on(CompSide side, double radius_mm, Plane plane, const Eigen::Vector3d& tool, bool inches);
  // G40: what is held goes out where it stands; the tool stays at the compensated point.
  void turn_off(const SourceLocation& at);
  // The end of the program: what is held goes out.
  void finish();

  bool on() const { return on_; }
  bool moved() const { return on_ && !first_move_; }  // the entry move has been made
  bool holding() const { return !queue_.empty(); }
  void hold(MotionBlock block);

  // What may stand between two moves in the plane (blocks, moves along the normal) before the
  // program is refused: what is held is bounded, as the program streams.
  static constexpr std::size_t max_held = 10000;

  // A programmed move from `from` to `to` (program coordinates). For an arc, `centre` is the
  // programmed centre (at from's height), turn as in CompensatedMove.
  void line(bool rapid, const Eigen::Vector3d& from, const Eigen::Vector3d& to, const SourceLocation& at,
            const MotionModal& modal);
  void arc(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& centre, int turn,
           const SourceLocation& at, const MotionModal& modal);

  // Released items, oldest first; the caller empties it.
  std::vector<CompensatedItem>& released() { return released_; }

 private:
  struct Held {
    CompensatedItem item;
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // a line's direction as first queued
    double sweep = 0;                                     // an arc's programmed sweep, rad
  };

  Eigen::Vector2d flat(const Eigen::Vector3d& p) const { return {p[axes_.first], p[axes_.second]}; }
  Eigen::Vector3d lift(const Eigen::Vector2d& p, double height) const;
  double height(const Eigen::Vector3d& p) const { return p[axes_.normal]; }
  const CompensatedMove* front_move() const;
  void check_room(const SourceLocation& at) const;
  void enqueue(CompensatedMove move, const Eigen::Vector2d& direction = Eigen::Vector2d::Zero(), double sweep = 0);
  void release_all();
  void set_endpoint(const Eigen::Vector2d& p) {
    endpoint_ = p;
    endpoint_valid_ = true;
  }
  void move_endpoint_and_release(const Eigen::Vector2d& p, const SourceLocation& at);
  void first_line(bool rapid, const Eigen::Vector3d& to, const SourceLocation& at, const MotionModal& modal);
  void first_arc(const Eigen::Vector3d& to, const Eigen::Vector3d& centre, int turn, const SourceLocation& at,
                 const MotionModal& modal);
  void corner_arc(const Eigen::Vector2d& corner, const Eigen::Vector2d& to, const SourceLocation& at,
                  const MotionModal& modal);

  bool on_ = false;
  bool first_move_ = true;
  CompSide side_ = CompSide::left;
  double radius_ = 0;
  double gouge_sweep_tolerance_ = 0.0254;
  PlaneAxes axes_{0, 1, 2};
  Eigen::Vector3d tool_ = Eigen::Vector3d::Zero();          // the end of the last move queued
  Eigen::Vector3d released_end_ = Eigen::Vector3d::Zero();  // the end of the last move released
  Eigen::Vector2d endpoint_ = Eigen::Vector2d::Zero();      // where the held moves start
  bool endpoint_valid_ = false;
  std::vector<Held> queue_;
  std::vector<CompensatedItem> released_;
};

}  // namespace nurbsd::interp
