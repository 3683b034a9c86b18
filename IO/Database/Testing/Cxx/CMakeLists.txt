mocap_add_gtest(TestMocapQuery
  SOURCES TestMocapQuery.cxx
  LINK MocapVTK::IODatabase
  LABELS unit)
mocap_add_gtest(TestMocapSimilarity
  SOURCES TestMocapSimilarity.cxx
  LINK MocapVTK::IODatabase
  LABELS unit)
mocap_add_gtest(TestMocapTakeFeatures
  SOURCES TestMocapTakeFeatures.cxx
  LINK MocapVTK::IODatabase
  LABELS unit)
mocap_add_gtest(TestMocapDatabase
  SOURCES TestMocapDatabase.cxx
  LINK MocapVTK::IODatabase MocapVTK::IOBVH MocapVTK::IOTRC MocapVTK::CommonCore
    VTK::CommonDataModel
  LABELS unit)
