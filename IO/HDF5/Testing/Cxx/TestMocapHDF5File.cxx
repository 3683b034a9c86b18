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

#include <cmath>
#include <random>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <vector>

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

namespace
{
std::uint64_t Bits(double v)
{
  std::uint64_t b;
  std::memcpy(&b, &v, 8);
  return b;
}
} // namespace

// Format 1.1's decimal encoding, by hand: the fewest decimals per column, -0.0 kept, values
// decoded to the same 64 bits, and anything that is not a short decimal refused.
TEST(MocapHDF5File, DecimalEncodingIsExactAndRefusesWhatItCannotHold)
{
  // 3 rows x 4 columns: a BVH-like column, integers, one with -0.0, one with 15 decimals.
  const double values[12] = { 9.3722, 0.0, -0.0, 1e-15, //
    9.3728, 17.0, 0.5, 0.000000000000002, //
    -12.3456, -3.0, -0.0, 0.123456789012345 };
  mocap::hdf5::DecimalEncoding encoding;
  ASSERT_TRUE(mocap::hdf5::EncodeDecimal(values, 3, 4, encoding));
  EXPECT_EQ(encoding.Exponents, (std::vector<std::int64_t>{ 4, 0, 1, 15 }));
  // s = 2q (1 for -0.0), differences down each column.
  EXPECT_EQ(encoding.Deltas[0], 2 * 93722);
  EXPECT_EQ(encoding.Deltas[4], 2 * 93728 - 2 * 93722);
  EXPECT_EQ(encoding.Deltas[8], -2 * 123456 - 2 * 93728);
  EXPECT_EQ(encoding.Deltas[2], 1);
  EXPECT_EQ(encoding.Deltas[6], 10 - 1);
  EXPECT_FALSE(encoding.FitsInt32); // 0.123456789012345 x 10^15 x 2
  std::vector<double> decoded(12);
  std::string error;
  ASSERT_TRUE(mocap::hdf5::DecodeDecimal(
    encoding.Deltas.data(), 3, 4, encoding.Exponents, decoded.data(), 2, error))
    << error;
  for (int i = 0; i < 12; ++i)
  {
    EXPECT_EQ(Bits(decoded[i]), Bits(values[i])) << "value " << i << ": " << values[i];
  }
  // The int32 form decodes the same.
  const double small[4] = { 1.5, -0.25, 2.0, -0.0 };
  ASSERT_TRUE(mocap::hdf5::EncodeDecimal(small, 2, 2, encoding));
  EXPECT_TRUE(encoding.FitsInt32);
  std::vector<std::int32_t> narrow(encoding.Deltas.begin(), encoding.Deltas.end());
  ASSERT_TRUE(mocap::hdf5::DecodeDecimal(
    narrow.data(), 2, 2, encoding.Exponents, decoded.data(), 1, error));
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(Bits(decoded[i]), Bits(small[i]));
  }

  // Not short decimals: stored as doubles instead.
  for (double bad : { 1.0 / 3.0, std::nan(""), HUGE_VAL, 1e300, 0.1 + 0.2, 1e-16 })
  {
    const double column[2] = { 1.25, bad };
    EXPECT_FALSE(mocap::hdf5::EncodeDecimal(column, 2, 1, encoding)) << bad;
    EXPECT_TRUE(encoding.Deltas.empty());
  }
  // What only a damaged file holds: an exponent out of range, an odd sum that is not -0.0.
  const std::vector<std::int64_t> tooMany = { 16 };
  const std::int64_t one[1] = { 2 };
  EXPECT_FALSE(mocap::hdf5::DecodeDecimal(one, 1, 1, tooMany, decoded.data(), 1, error));
  EXPECT_NE(error.find("exponent 16"), std::string::npos) << error;
  const std::int64_t odd[1] = { 3 };
  EXPECT_FALSE(mocap::hdf5::DecodeDecimal(odd, 1, 1, { 0 }, decoded.data(), 1, error));
  EXPECT_NE(error.find("damaged"), std::string::npos) << error;
  // Sums of 2^53 or more either way (q of 2^52), which no encoder writes.
  for (std::int64_t sum : { std::int64_t(1) << 53, -(std::int64_t(1) << 53) })
  {
    const std::int64_t delta[1] = { sum };
    EXPECT_FALSE(mocap::hdf5::DecodeDecimal(delta, 1, 1, { 0 }, decoded.data(), 1, error));
  }
}

// The decoder turns each sum into its double in two 32-bit halves: every magnitude up to the
// encoding's limit (q just below 2^52), either sign, each exponent, through both the int64
// and (where they fit) the int32 forms, gives back the encoded doubles bit for bit.
TEST(MocapHDF5File, DecimalDecodingIsExactAcrossTheWholeRange)
{
  std::mt19937_64 random(52);
  const std::int64_t largest = (std::int64_t(1) << 52) - 1;
  const std::size_t rows = 600, columns = 16;
  std::vector<double> values(rows * columns);
  std::vector<std::int64_t> exponents(columns);
  for (std::size_t c = 0; c < columns; ++c)
  {
    exponents[c] = static_cast<std::int64_t>(c);
  }
  for (std::size_t r = 0; r < rows; ++r)
  {
    for (std::size_t c = 0; c < columns; ++c)
    {
      // q of every size: below 2^b for a random bit count b, either sign, and the limit in
      // the integer column (with decimals the encoder needs v * 10^k to round back to q,
      // which it checks: it keeps q below 2^50 there).
      const int top = c == 0 ? 53 : 51;
      const int bits = static_cast<int>(random() % top);
      const std::int64_t limit = c == 0 ? largest : (std::int64_t(1) << 50) - 1;
      std::int64_t q = r == 0 ? limit
        : r == 1              ? -limit
        : r == 2              ? 0
                              : static_cast<std::int64_t>(random() & ((std::uint64_t(1) << bits) - 1));
      if (r > 2 && random() % 2)
      {
        q = -q;
      }
      values[r * columns + c] = static_cast<double>(q) / std::pow(10.0, static_cast<double>(c));
    }
  }
  mocap::hdf5::DecimalEncoding encoding;
  ASSERT_TRUE(mocap::hdf5::EncodeDecimal(values.data(), rows, columns, encoding));
  std::vector<double> decoded(values.size());
  std::string error;
  for (int threads : { 1, 2, 3 })
  {
    ASSERT_TRUE(mocap::hdf5::DecodeDecimal(encoding.Deltas.data(), rows, columns,
      encoding.Exponents, decoded.data(), threads, error))
      << error;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      ASSERT_EQ(Bits(decoded[i]), Bits(values[i])) << "value " << i << ": " << values[i];
    }
  }
  // The int32 form, on numbers whose differences fit.
  std::vector<double> small(rows * 2);
  for (std::size_t i = 0; i < small.size(); ++i)
  {
    small[i] = static_cast<double>(static_cast<std::int64_t>(random() % 2000001) - 1000000) / 1e4;
  }
  ASSERT_TRUE(mocap::hdf5::EncodeDecimal(small.data(), rows, 2, encoding));
  ASSERT_TRUE(encoding.FitsInt32);
  std::vector<std::int32_t> narrow(encoding.Deltas.begin(), encoding.Deltas.end());
  ASSERT_TRUE(mocap::hdf5::DecodeDecimal(
    narrow.data(), rows, 2, encoding.Exponents, decoded.data(), 2, error));
  for (std::size_t i = 0; i < small.size(); ++i)
  {
    ASSERT_EQ(Bits(decoded[i]), Bits(small[i])) << small[i];
  }
}
