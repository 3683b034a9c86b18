# Thin command-line programs over the library. They share Support/ (options, errors, progress,
# reading and writing takes by extension) and land in build/bin.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(Support)
add_subdirectory(mocap-info)
add_subdirectory(mocap-convert)
add_subdirectory(mocap-index)
add_subdirectory(mocap-db)
add_subdirectory(mocap-edit)
add_subdirectory(mocap-figure)
