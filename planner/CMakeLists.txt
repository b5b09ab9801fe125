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
  AxisJerkLimit.cpp
  CurveSpeedLimit.cpp
  JunctionSpeedLimit.cpp
  MotionLimits.cpp
  PathInterpolator.cpp
  PathPlanner.cpp
  Trajectory.cpp
)
target_include_directories(nurbsd_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_planner PUBLIC Eigen3::Eigen nurbsd_kinematics PRIVATE fmt::fmt)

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
  JointMove.cpp
  PathRelativeOrientation.cpp
  SetpointJoints.cpp
  OrientationSpeedLimit.cpp
  PoseInterpolator.cpp
  RotationalInterpolation.cpp
  ScrewOrientation.cpp
  TangentOrientation.cpp
  ZAxisOrientation.cpp
)

# The joints' limits through the planner: speed limits from q'(s) and q''(s), refusals before motion.
target_sources(nurbsd_planner PRIVATE
  JointSpeedLimit.cpp
  MoveSpeedLimits.cpp
)

# Dense CAM output: runs of short lines fitted with one cubic within a tolerance (issue #4).
target_sources(nurbsd_planner PRIVATE
  LineRunFitter.cpp
  PolylineDeviation.cpp
  SplineFit.cpp
)
