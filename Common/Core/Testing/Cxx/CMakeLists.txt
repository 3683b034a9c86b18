mocap_add_gtest(TestMocapTakeView
  SOURCES TestMocapTakeView.cxx
  LINK MocapVTK::CommonCore VTK::FiltersCore
  LABELS unit)

mocap_add_gtest(TestMocapTakeFilter
  SOURCES TestMocapTakeFilter.cxx
  LINK MocapVTK::CommonCore
  LABELS unit)

mocap_add_gtest(TestMocapAtomicFile
  SOURCES TestMocapAtomicFile.cxx
  LINK MocapVTK::CommonCore
  LABELS unit)
mocap_add_gtest(TestMocapTakeReader
  SOURCES TestMocapTakeReader.cxx
  LINK MocapVTK::CommonCore
  LABELS unit)
mocap_add_gtest(TestMocapTextLines
  SOURCES TestMocapTextLines.cxx
  LINK MocapVTK::CommonCore
  LABELS unit)
mocap_add_gtest(TestMocapParallel
  SOURCES TestMocapParallel.cxx
  LINK MocapVTK::CommonCore
  LABELS unit)
mocap_add_gtest(TestMocapMappedFile
  SOURCES TestMocapMappedFile.cxx
  LINK MocapVTK::CommonCore
  LABELS unit)
