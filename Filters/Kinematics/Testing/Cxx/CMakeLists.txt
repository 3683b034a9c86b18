mocap_add_gtest(TestMocapJointAngles
  SOURCES TestMocapJointAngles.cxx
  LINK MocapVTK::FiltersKinematics MocapVTK::CommonCore MocapVTK::IOBVH MocapVTK::IOC3D
  LABELS unit)
mocap_add_gtest(TestMocapJointLimits
  SOURCES TestMocapJointLimits.cxx
  LINK MocapVTK::FiltersKinematics MocapVTK::CommonCore
  LABELS unit)
mocap_add_gtest(TestMocapBodySegmentFrames
  SOURCES TestMocapBodySegmentFrames.cxx
  LINK MocapVTK::FiltersKinematics MocapVTK::FiltersBody MocapVTK::CommonCore MocapVTK::IOC3D
  LABELS unit)
