mocap_add_gtest(TestMocapSkeletonView
  SOURCES TestMocapSkeletonView.cxx
  LINK MocapVTK::RenderingSkeleton MocapVTK::FiltersTemporal MocapVTK::CommonCore
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage VTK::ImagingCore
  LABELS unit)
target_compile_definitions(TestMocapSkeletonView PRIVATE
  "MOCAP_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\"")
if (TARGET MocapVTK::IOBVH AND TARGET MocapVTK::FiltersMotionIndex)
  target_link_libraries(TestMocapSkeletonView PRIVATE MocapVTK::IOBVH
    MocapVTK::FiltersMotionIndex)
  target_compile_definitions(TestMocapSkeletonView PRIVATE MOCAP_HAVE_BVH=1)
endif ()
vtk_module_autoinit(TARGETS TestMocapSkeletonView
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
target_link_libraries(TestMocapSkeletonView PRIVATE VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
