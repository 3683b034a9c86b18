mocap_add_gtest(TestMocapGapFill
  SOURCES TestMocapGapFill.cxx
  LINK MocapVTK::FiltersInterpolation MocapVTK::CommonCore MocapVTK::IOBVH MocapVTK::IOC3D
  LABELS unit)
