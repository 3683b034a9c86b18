if (BUILD_TESTING)
  add_subdirectory(Cxx)
endif ()
