mocap_add_gtest(TestMocapEditKernels
  SOURCES TestMocapEditKernels.cxx
  LINK MocapVTK::FiltersEditing MocapVTK::CommonCore
  LABELS unit)
if (TARGET MocapVTK::IOBVH AND TARGET MocapVTK::IOC3D AND TARGET MocapVTK::IOHDF5)
  mocap_add_gtest(TestMocapEditList
    SOURCES TestMocapEditList.cxx
    LINK MocapVTK::FiltersEditing MocapVTK::IOBVH MocapVTK::IOC3D MocapVTK::IOHDF5
      MocapVTK::CommonCore
    LABELS data)
endif ()
if (TARGET MocapVTK::IOBVH AND TARGET MocapVTK::IOC3D)
  mocap_add_gtest(TestMocapEditFilters
    SOURCES TestMocapEditFilters.cxx
    LINK MocapVTK::FiltersEditing MocapVTK::IOBVH MocapVTK::IOC3D MocapVTK::CommonCore
    LABELS data)
endif ()
