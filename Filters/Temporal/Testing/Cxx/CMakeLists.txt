mocap_add_gtest(TestMocapSkeleton
  SOURCES TestMocapSkeleton.cxx
  LINK MocapVTK::FiltersTemporal MocapVTK::CommonCore VTK::FiltersHybrid VTK::FiltersCore
  LABELS unit)
mocap_add_gtest(TestMocapTrajectories
  SOURCES TestMocapTrajectories.cxx
  LINK MocapVTK::FiltersTemporal MocapVTK::CommonCore
  LABELS unit)
if (TARGET MocapVTK::IOBVH AND TARGET MocapVTK::IOTRC)
  mocap_add_gtest(TestMocapSkeletonCorpus
    SOURCES TestMocapSkeletonCorpus.cxx
    LINK MocapVTK::FiltersTemporal MocapVTK::IOBVH MocapVTK::IOTRC MocapVTK::CommonCore
    LABELS data)
endif ()
