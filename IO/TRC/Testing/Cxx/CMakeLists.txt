mocap_add_gtest(TestMocapTRCReader
  SOURCES TestMocapTRCReader.cxx
  LINK MocapVTK::IOTRC MocapVTK::CommonCore
  LABELS data)
mocap_add_gtest(TestMocapTRCWriter
  SOURCES TestMocapTRCWriter.cxx
  LINK MocapVTK::IOTRC MocapVTK::CommonCore
  LABELS data)
