#pragma once

namespace nurbsd::planner {

// Sense of rotation seen from the tip of the normal: G3 is counter-clockwise about +Z in G17.
enum class ArcDirection { counter_clockwise, clockwise };

}  // namespace nurbsd::planner
