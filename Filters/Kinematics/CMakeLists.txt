set(classes
  vtkMocapJointAngles
  vtkMocapJointLimits)

set(nowrap_classes
  MocapBodySegmentFrames
  MocapJointAngles
  MocapJointLimits)

vtk_module_add_module(MocapVTK::FiltersKinematics
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(MocapVTK::FiltersKinematics PUBLIC Eigen3::Eigen)
find_package(nlohmann_json 3 REQUIRED)
vtk_module_link(MocapVTK::FiltersKinematics PRIVATE nlohmann_json::nlohmann_json)
