# nurbsd_planner: geometry, arc length, feed limits, velocity profiles, lookahead and the per-cycle interpolator.
add_library(nurbsd_planner
  ArcLengthTable.cpp
  BlockInterpolator.cpp
  CentripetalLimit.cpp
  ChordErrorLimit.cpp
  CircularArc.cpp
  CurveFrame.cpp
  ExactParameterSolver.cpp
  Line.cpp
  Nurbs.cpp
  ParameterPredictor.cpp
  ReferenceCurves.cpp
  TrapezoidalProfile.cpp
  SCurveProfile.cpp
  PathSpeedLimit.cpp
  LookaheadPlanner.cpp
  # Program path: limits per curve and junction, planning side, real-time side
  CurveSpeedLimit.cpp
  JunctionSpeedLimit.cpp
  MotionLimits.cpp
  PathInterpolator.cpp
  PathPlanner.cpp
  Trajectory.cpp
)
target_include_directories(nurbsd_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_planner PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)

# G64 corner blends: trimmed curves, the quintic blend and its measured deviation, spliced into the path.
target_sources(nurbsd_planner PRIVATE
  TrimmedCurve.cpp
  TrimmedOrientation.cpp
  QuinticBezier.cpp
  CurveDeviation.cpp
  CornerBlend.cpp
  CornerSplice.cpp
)

# Tool-frame interpolation (the paper's five modes) and the interpolating spline of KRL SPLINE blocks.
target_sources(nurbsd_planner PRIVATE
  InterpolatingSpline.cpp
  OrientationSpeedLimit.cpp
  PoseInterpolator.cpp
  RotationalInterpolation.cpp
  ScrewOrientation.cpp
  TangentOrientation.cpp
  ZAxisOrientation.cpp
)
