# Shared by every GoogleTest executable: a main() that fails any test during which VTK logs an
# error or warning the test did not announce, and helpers to find corpus files.
add_library(MocapTestSupport STATIC MocapTestSupport.cxx MocapTestMain.cxx)
target_include_directories(MocapTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MocapTestSupport PUBLIC GTest::gtest VTK::CommonCore)
target_compile_definitions(MocapTestSupport PRIVATE
  "MOCAP_DEFAULT_DATA_DIR=\"${MOCAP_DATA_DIR}\""
  "MOCAP_DEFAULT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
  "MOCAP_DEFAULT_TEMP_DIR=\"${PROJECT_BINARY_DIR}/Testing/Temporary\"")
