// mocap::MappedFile: the bytes of a file, and one sentence for each way a path cannot be mapped.
#include "MocapMappedFile.h"
#include "MocapTestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

TEST(MappedFile, MapsTheBytes)
{
  const std::string content("abc\0def\n", 8);
  const std::string path = mocap::testing::WriteTemporaryFile("mapped.bin", content);
  mocap::MappedFile file;
  std::string error;
  ASSERT_TRUE(file.Open(path, error)) << error;
  ASSERT_EQ(file.Size(), 8u);
  EXPECT_EQ(std::string(file.Data(), file.Size()), content);
  file.Close();
  EXPECT_EQ(file.Data(), nullptr);
  EXPECT_EQ(file.Size(), 0u);
}

TEST(MappedFile, SaysWhyAPathCannotBeMapped)
{
  mocap::MappedFile file;
  std::string error;
  EXPECT_FALSE(file.Open(mocap::testing::TemporaryFile("no-such-file.bin"), error));
  EXPECT_EQ(error, "no such file");

  const std::string dir = mocap::testing::TemporaryFile("mapped-dir");
  std::filesystem::create_directories(dir);
  EXPECT_FALSE(file.Open(dir, error));
  EXPECT_EQ(error, "is a directory, not a file");

  EXPECT_FALSE(file.Open(mocap::testing::WriteTemporaryFile("mapped-empty.bin", ""), error));
  EXPECT_EQ(error, "is empty");

  // A named pipe is refused without opening it (opening would wait for a writer).
  const std::string fifo = mocap::testing::TemporaryFile("mapped.fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(file.Open(fifo, error));
  EXPECT_EQ(error, "is not a regular file");
  EXPECT_EQ(file.Data(), nullptr);

  if (::geteuid() != 0) // root reads anything
  {
    const std::string locked = mocap::testing::WriteTemporaryFile("mapped-locked.bin", "x");
    ::chmod(locked.c_str(), 0);
    EXPECT_FALSE(file.Open(locked, error));
    EXPECT_EQ(error, "cannot be read: Permission denied");
  }
}
