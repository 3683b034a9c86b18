mocap_add_gtest(TestMocapC3DReader
  SOURCES TestMocapC3DReader.cxx
  LINK MocapVTK::IOC3D MocapVTK::CommonCore
  LABELS data)
mocap_add_gtest(TestMocapC3DWriter
  SOURCES TestMocapC3DWriter.cxx
  LINK MocapVTK::IOC3D MocapVTK::CommonCore
  LABELS data)
mocap_add_gtest(TestMocapC3DBadInput
  SOURCES TestMocapC3DBadInput.cxx
  LINK MocapVTK::IOC3D MocapVTK::CommonCore
  LABELS unit
  TIMEOUT 60)
