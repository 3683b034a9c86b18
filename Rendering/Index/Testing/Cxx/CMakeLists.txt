mocap_add_gtest(TestMocapIndexChart
  SOURCES TestMocapIndexChart.cxx
  LINK MocapVTK::RenderingIndex MocapVTK::RenderingCharts MocapVTK::FiltersMotionIndex
    MocapVTK::CommonCore VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D
    VTK::RenderingCore VTK::IOImage VTK::ImagingCore
  LABELS unit)
target_compile_definitions(TestMocapIndexChart PRIVATE
  "MOCAP_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\"")
if (TARGET MocapVTK::IOBVH)
  target_link_libraries(TestMocapIndexChart PRIVATE MocapVTK::IOBVH)
  target_compile_definitions(TestMocapIndexChart PRIVATE MOCAP_HAVE_BVH=1)
endif ()
vtk_module_autoinit(TARGETS TestMocapIndexChart
  MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
    VTK::InteractionStyle)
target_link_libraries(TestMocapIndexChart PRIVATE VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
