# nurbsd_planner: one library, its sources grouped by the subfolders planner/README.md describes.
add_library(nurbsd_planner
  # Curves: lines, arcs and helices, NURBS, the blend quintic, trimmed pieces, curvature and frames,
  # derivatives beside a knot, the corners inside a curve.
  geometry/CircularArc.cpp
  geometry/CurveFrame.cpp
  geometry/DerivativesBeside.cpp
  geometry/InnerCorners.cpp
  geometry/InterpolatingSpline.cpp
  geometry/Line.cpp
  geometry/Nurbs.cpp
  geometry/QuinticBezier.cpp
  geometry/ReferenceCurves.cpp
  geometry/TrimmedCurve.cpp
  # Arc length s(u) and the time-bounded map back from s to u.
  arclength/ArcLengthTable.cpp
  arclength/ExactParameterSolver.cpp
  arclength/ParameterPredictor.cpp
  # What bounds the path speed: chord error, centripetal, axis jerk, orientation, junctions.
  limits/AxisJerkLimit.cpp
  limits/CentripetalLimit.cpp
  limits/ChordErrorLimit.cpp
  limits/CurveSpeedLimit.cpp
  limits/JunctionSpeedLimit.cpp
  limits/KinkSpeedLimit.cpp
  limits/MotionLimits.cpp
  limits/MoveSpeedLimits.cpp
  limits/OrientationSpeedLimit.cpp
  limits/PathSpeedLimit.cpp
  # Velocity profiles and the jerk-limited lookahead over the known path.
  lookahead/AnchorWindow.cpp
  lookahead/LookaheadPlanner.cpp
  lookahead/SCurveProfile.cpp
  lookahead/TrapezoidalProfile.cpp
  # G64 P / C_DIS corner blends and the fitting of dense CAM line runs.
  blending/CornerBlend.cpp
  blending/CornerSplice.cpp
  blending/CurveDeviation.cpp
  blending/LineRunFitter.cpp
  blending/PolylineDeviation.cpp
  blending/SplineFit.cpp
  # Tool-frame interpolation: the paper's five modes.
  orientation/PathRelativeOrientation.cpp
  orientation/RotationalInterpolation.cpp
  orientation/ScrewOrientation.cpp
  orientation/TangentOrientation.cpp
  orientation/TrimmedOrientation.cpp
  orientation/ZAxisOrientation.cpp
  # Joint-space moves (PTP) and the speed the joints allow along a path.
  joints/JointMove.cpp
  joints/JointJunctionLimit.cpp
  joints/JointSpeedLimit.cpp
  joints/SetpointJoints.cpp
  # From a path source to setpoints: the planning side and the real-time side.
  trajectory/BlockInterpolator.cpp
  trajectory/InnerCornerSplit.cpp
  trajectory/PathInterpolator.cpp
  trajectory/PathPlanner.cpp
  trajectory/PoseInterpolator.cpp
  trajectory/Trajectory.cpp
  trajectory/TurnOnSpot.cpp
)
target_include_directories(nurbsd_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_planner PUBLIC Eigen3::Eigen nurbsd_kinematics PRIVATE fmt::fmt)
