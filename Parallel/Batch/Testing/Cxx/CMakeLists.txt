mocap_add_gtest(TestMocapBatch
  SOURCES TestMocapBatch.cxx
  LINK MocapVTK::ParallelBatch VTK::ParallelCore
  LABELS unit)
