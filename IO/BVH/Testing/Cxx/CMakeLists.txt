mocap_add_gtest(TestMocapBVHReader
  SOURCES TestMocapBVHReader.cxx
  LINK MocapVTK::IOBVH MocapVTK::CommonCore
  LABELS data)
mocap_add_gtest(TestMocapBVHWriter
  SOURCES TestMocapBVHWriter.cxx
  LINK MocapVTK::IOBVH MocapVTK::CommonCore
  LABELS data)
mocap_add_gtest(TestMocapBVHKinematics
  SOURCES TestMocapBVHKinematics.cxx
  LINK MocapVTK::IOBVH MocapVTK::CommonCore
  LABELS data)
# The Portable arithmetic again with glibc told to use its SSE2 maths instead of its FMA maths
# (which the Libm arithmetic's last bits depend on): the same pinned bits, on any CPU.
add_test(NAME TestMocapBVHKinematics.WithoutFMA
  COMMAND TestMocapBVHKinematics --gtest_filter=-*Libm*)
set_tests_properties(TestMocapBVHKinematics.WithoutFMA PROPERTIES LABELS unit
  ENVIRONMENT "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F")
