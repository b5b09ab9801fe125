# nurbsd_interp: program text -> typed motion blocks (MotionBlock.hpp). No planning here.
add_library(nurbsd_interp
  ArcCentre.cpp
  CodeTable.cpp
  CommentCommand.cpp
  ControlFlow.cpp
  CurveBuilder.cpp
  CutterCompensation.cpp
  DecodedBlock.cpp
  GcodeCannedCycles.cpp
  GcodeCutterComp.cpp
  GcodeInterpreter.cpp
  GcodeNurbsBlocks.cpp
  GcodeOffsets.cpp
  LineExpression.cpp
  MachineCodeCheck.cpp
  LineLexer.cpp
  MotionBlock.cpp
  ParameterFile.cpp
  ParameterTable.cpp
  ReplaceFile.cpp
  ToolTableFile.cpp
  ProgramReader.cpp
  WorkCoordinates.cpp
  NurbsCurveAssembler.cpp
  ProgramCheck.cpp
  ProgramError.cpp
  ProgramFiles.cpp
  ProgramPathSource.cpp
  ProgramSource.cpp
  ProgramStops.cpp
  SubroutinePath.cpp
  UniformNurbsAssembler.cpp
)
target_include_directories(nurbsd_interp PUBLIC ${PROJECT_SOURCE_DIR})
# The curve builder hands the planner its curves: interp sits above planner.
target_link_libraries(nurbsd_interp PUBLIC nurbsd_planner Eigen3::Eigen fmt::fmt)
if(NURBSD_FUZZ)
  # Coverage feedback for the libFuzzer targets comes from the library's own code.
  target_compile_options(nurbsd_interp PRIVATE -fsanitize=fuzzer-no-link)
endif()

# KUKA KRL subset (interp/krl): robot blocks; the NURBS extension is checked with the planner's Nurbs.
target_sources(nurbsd_interp PRIVATE
  krl/KrlInterpreter.cpp
  krl/KrlLineSelection.cpp
  krl/KrlLexer.cpp
  krl/KrlMotionSyntax.cpp
  krl/KrlNurbsBlock.cpp
  krl/KrlPathSource.cpp
  krl/KrlSplineBlock.cpp
  krl/KrlTargets.cpp
  krl/KrlTokenCursor.cpp
  krl/KrlValue.cpp
  krl/KrlValueReader.cpp
  krl/KukaFrame.cpp
  krl/RobotPath.cpp
)
target_link_libraries(nurbsd_interp PUBLIC nurbsd_planner)
# KrlPathSource: PTP targets through the robot's inverse kinematics (S/T), Cartesian motions followed by it.
target_link_libraries(nurbsd_interp PUBLIC nurbsd_kinematics)
