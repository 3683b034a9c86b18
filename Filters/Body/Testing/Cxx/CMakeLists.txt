mocap_add_gtest(TestMocapBody
  SOURCES TestMocapBody.cxx
  LINK MocapVTK::FiltersBody MocapVTK::CommonCore
  LABELS unit)
mocap_add_gtest(TestMocapBodyJoints
  SOURCES TestMocapBodyJoints.cxx
  LINK MocapVTK::FiltersBody MocapVTK::CommonCore
  LABELS unit)
