// The HDF5 kernel's defences (issue 8): links that leave the take are refused, and a write
// that hits the file-size limit (as a full disk does) fails with a message and exit 1, not a
// crash in HDF5's exit handler.
#include "MocapHDF5File.h"
#include "MocapHDF5TestTakes.h"
#include "MocapTestSupport.h"
#include "vtkMocapHDF5Writer.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <hdf5.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
std::string WriteTake(const std::string& name, vtkIdType frames)
{
  const std::string path = mocap::testing::TemporaryFile(name);
  auto take = mocap::testing::MakeTake(frames, 5, false, true, 3);
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  writer->SetFileName(path.c_str());
  writer->Write();
  EXPECT_EQ(writer->GetLastError(), "");
  return path;
}

std::string OpenError(const std::string& path)
{
  std::string version, error;
  mocap::hdf5::Handle file = mocap::hdf5::OpenTakeFile(path, version, error);
  EXPECT_FALSE(file.Valid());
  return error;
}
} // namespace

TEST(MocapHDF5File, AnExternalLinkIsRefusedEvenToANamedPipe)
{
  const std::string path = WriteTake("external.h5", 10);
  const std::string fifo = mocap::testing::TemporaryFile("pipe.h5");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    // replace point_data/Valid by a link into the pipe: following it would block forever
    ASSERT_GE(H5Ldelete(file, "/takes/take/point_data/Valid", H5P_DEFAULT), 0);
    ASSERT_GE(H5Lcreate_external(fifo.c_str(), "/data", file, "/takes/take/point_data/Valid",
                H5P_DEFAULT, H5P_DEFAULT),
      0);
    H5Fclose(file);
  }
  const std::string error = OpenError(path);
  EXPECT_NE(error.find("'/takes/take/point_data/Valid'"), std::string::npos) << error;
  EXPECT_NE(error.find("an external link"), std::string::npos) << error;
  EXPECT_NE(error.find(fifo), std::string::npos) << error;
}

TEST(MocapHDF5File, ASoftLinkIsRefused)
{
  const std::string path = WriteTake("soft.h5", 10);
  {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Lcreate_soft("/takes/take/points", file, "/takes/take/field_data/Stolen",
                H5P_DEFAULT, H5P_DEFAULT),
      0);
    H5Fclose(file);
  }
  const std::string error = OpenError(path);
  EXPECT_NE(error.find("a soft link to '/takes/take/points'"), std::string::npos) << error;
}

TEST(MocapHDF5File, AGoodFileOpens)
{
  const std::string path = WriteTake("good.h5", 10);
  std::string version, error;
  EXPECT_TRUE(mocap::hdf5::OpenTakeFile(path, version, error).Valid()) << error;
}

TEST(MocapHDF5File, TheSameTakeMakesTheSameBytes)
{
  const std::string a = WriteTake("same-a.h5", 50);
  ::sleep(1); // object header times, were they stored, would differ by a second
  const std::string b = WriteTake("same-b.h5", 50);
  std::FILE* fa = std::fopen(a.c_str(), "rb");
  std::FILE* fb = std::fopen(b.c_str(), "rb");
  ASSERT_TRUE(fa && fb);
  std::vector<char> ba(1 << 22), bb(1 << 22);
  const std::size_t na = std::fread(ba.data(), 1, ba.size(), fa);
  const std::size_t nb = std::fread(bb.data(), 1, bb.size(), fb);
  std::fclose(fa);
  std::fclose(fb);
  ASSERT_EQ(na, nb);
  EXPECT_TRUE(std::equal(ba.begin(), ba.begin() + static_cast<long>(na), bb.begin()));
}

TEST(MocapHDF5File, AFullDiskIsAnErrorAndACleanExitNotACrash)
{
  const std::string path = mocap::testing::TemporaryFile("full.h5");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    // As a full disk does: writes beyond 256 KiB fail (EFBIG, the signal ignored).
    std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limit = { 256 * 1024, 256 * 1024 };
    ::setrlimit(RLIMIT_FSIZE, &limit);
    auto take = mocap::testing::MakeTake(20000, 10, false, false, 4);
    mocap::testing::ExpectVTKMessages expected;
    vtkNew<vtkMocapHDF5Writer> writer;
    writer->SetInputData(take);
    writer->SetFileName(path.c_str());
    writer->SetCompressionLevel(0);
    writer->Write();
    // exit(), not _exit(): the atexit handlers, where HDF5 crashed, must run.
    std::exit(writer->GetLastError().empty() ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& entry :
    std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
  {
    EXPECT_EQ(entry.path().filename().string().find(".full.h5.tmp"), std::string::npos)
      << "temporary file left: " << entry.path();
  }
}
