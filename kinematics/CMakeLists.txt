# nurbsd_kinematics: gantry and 6R kinematics behind one interface (Kinematics.hpp).
add_library(nurbsd_kinematics
  DampedLeastSquaresIk.cpp
  GantryXyz.cpp
  IkResult.cpp
  JointLimitCheck.cpp
  JointMotionEstimator.cpp
  JointRates.cpp
  OpwGeometry.cpp
  OpwKinematics.cpp
  SerialChain.cpp
)
target_include_directories(nurbsd_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_kinematics
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model)

# KUKA Status/Turn (KRL S and T) onto the OPW branches.
target_sources(nurbsd_kinematics PRIVATE KukaStatusTurn.cpp)
