# mocap_add_gtest(<name> SOURCES <file>... LINK <target>... LABELS <label>... [TIMEOUT <s>])
#
# One GoogleTest executable named after the class it tests, each TEST registered with ctest by
# gtest_discover_tests. Every test fails when VTK logs an error it did not expect
# (Testing/Support). The corpus, source and scratch folders are compiled into the test support
# library (an environment variable of the same name overrides each): gtest_discover_tests
# cannot pass a list of several ENVIRONMENT entries through to the tests it discovers.
set(MOCAP_TEST_TIMEOUT_SCALE 1 CACHE STRING
  "Factor applied to the TIMEOUT of mocap_add_gtest tests (a whole number)")
function (mocap_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "SOURCES;LINK;LABELS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE MocapTestSupport ${arg_LINK})
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/bin")
  list(LENGTH arg_LABELS label_count)
  if (NOT label_count EQUAL 1)
    message(FATAL_ERROR "mocap_add_gtest(${name}): give exactly one label (unit, data, ...)")
  endif ()
  # TIMEOUT bounds each test of the program: for tests of bounded work on hostile input, where
  # the old cost was minutes. Scaled by MOCAP_TEST_TIMEOUT_SCALE (the debug preset's sanitized
  # -O0 build runs these tests several times slower).
  set(timeout_property)
  if (arg_TIMEOUT)
    math(EXPR timeout "${arg_TIMEOUT} * ${MOCAP_TEST_TIMEOUT_SCALE}")
    set(timeout_property TIMEOUT ${timeout})
  endif ()
  gtest_discover_tests(${name}
    TEST_PREFIX "${name}."
    PROPERTIES LABELS "${arg_LABELS}" ${timeout_property}
    DISCOVERY_TIMEOUT 60)
endfunction ()

# mocap_add_fuzzer(<name> SOURCES <file>... LINK <target>...)
#
# A libFuzzer target (LLVMFuzzerTestOneInput) for a parser kernel, built only in the `fuzz`
# preset (clang, MOCAP_BUILD_FUZZERS=ON). Run it for a bounded time with Testing/Fuzzing/run.sh.
function (mocap_add_fuzzer name)
  if (NOT MOCAP_BUILD_FUZZERS)
    return ()
  endif ()
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINK")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/fuzz")
endfunction ()

# mocap_add_benchmark(<name> SOURCES <file>... LINK <target>...)
#
# A Google Benchmark program in build/Testing/benchmarks (not a test: run it by hand, see
# Testing/Benchmarks/README.md for the commands and the latest figures).
function (mocap_add_benchmark name)
  if (NOT MOCAP_BUILD_BENCHMARKS)
    return ()
  endif ()
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINK")
  find_package(benchmark REQUIRED)
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${arg_LINK})
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/benchmarks")
endfunction ()
