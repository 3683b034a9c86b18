// Round trips through vtkMocapHDF5Writer and vtkMocapHDF5Reader, several takes per file, and
// the atomic write. Takes are built by hand (MocapHDF5TestTakes), so every expected value is
// the value that was put in: the comparison is memcmp of the arrays' bytes, NaN payloads too.
#include "MocapAtomicFile.h"
#include "MocapHDF5File.h"
#include "MocapHDF5TestTakes.h"
#include "MocapTakeArrays.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapHDF5Writer.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <hdf5.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace mocap::testing;

namespace
{
bool Write(vtkPolyData* take, const std::string& path, const char* name = "take",
  int mode = vtkMocapHDF5Writer::ReplaceFile, vtkTable* analog = nullptr, int chunkFrames = 1024)
{
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  if (analog)
  {
    writer->SetAnalogData(analog);
  }
  writer->SetFileName(path.c_str());
  writer->SetTakeName(name);
  writer->SetMode(mode);
  writer->SetChunkFrames(chunkFrames);
  return writer->Write() == 1 && writer->GetErrorCode() == vtkErrorCode::NoError;
}

vtkSmartPointer<vtkMocapHDF5Reader> Read(const std::string& path, const char* name = "")
{
  auto reader = vtkSmartPointer<vtkMocapHDF5Reader>::New();
  reader->SetFileName(path.c_str());
  reader->SetTakeName(name);
  reader->Update();
  return reader;
}

std::vector<std::string> Names(vtkStringArray* names)
{
  std::vector<std::string> out;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    out.push_back(names->GetValue(i));
  }
  return out;
}

std::string Folder(const std::string& path)
{
  return std::filesystem::path(path).parent_path().string();
}
} // namespace

// A scratch folder of the test's own for `name`: the writer's temporaries are counted there
// (other tests write atomically in the shared scratch folder at the same time).
static std::string OwnFolderFile(const std::string& name)
{
  const std::string folder = TemporaryFile("folder");
  std::filesystem::create_directories(folder);
  return folder + "/" + name;
}

// Temporary files a writer left beside `path` (the lock file of AddTake mode stays by design).
static int Leftovers(const std::string& path)
{
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(Folder(path)))
  {
    const std::string name = entry.path().filename().string();
    count += mocap::IsAtomicFileLitter(name) && name.rfind(".mocap-lock-", 0) != 0 ? 1 : 0;
  }
  return count;
}

TEST(MocapHDF5Writer, RoundTripIsBitIdentical)
{
  auto take = MakeTake(50, 4, false, true, 1);
  ASSERT_EQ(vtkMocapTake::Validate(take), "");
  const std::string path = TemporaryFile("take.h5");
  ASSERT_TRUE(Write(take, path));
  auto reader = Read(path);
  ASSERT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  vtkPolyData* back = reader->GetOutput();
  EXPECT_EQ(CompareTakes(take, back), "");
  EXPECT_EQ(vtkMocapTake::Validate(back), "");
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(back), 50);
  EXPECT_EQ(vtkMocapTake::GetNumberOfJoints(back), 4);
  EXPECT_EQ(vtkMocapTake::GetJointName(back, 1), "joint_1_Höfte");
  EXPECT_EQ(vtkMocapTake::GetJointParent(back, 3), 2);
  EXPECT_EQ(vtkMocapTake::GetFrameRate(back), 120.0);
  EXPECT_EQ(vtkMocapTake::GetUnits(back), "mm");
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(back),
    vtkMocapTake::GetNumberOfMissingSamples(take));
  // A missing sample keeps the very NaN that was written, payload and all.
  double p[3];
  back->GetPoints()->GetPoint(2, p);
  const double nan = PayloadNaN();
  EXPECT_EQ(std::memcmp(&p[0], &nan, sizeof nan), 0);
  // Names that HDF5 cannot use as links, an unnamed array, NUL bytes inside a string.
  vtkFieldData* fd = back->GetFieldData();
  ASSERT_NE(fd->GetAbstractArray("ANALOG/DESCRIPTIONS"), nullptr);
  auto* raw = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ANALOG/DESCRIPTIONS"));
  ASSERT_NE(raw, nullptr);
  EXPECT_EQ(raw->GetValue(0), std::string("nul\0inside", 10));
  EXPECT_EQ(raw->GetNumberOfComponents(), 2);
  EXPECT_EQ(fd->GetAbstractArray(fd->GetNumberOfArrays() - 1)->GetName(), nullptr);
  // Active attribute and component names.
  ASSERT_NE(back->GetPointData()->GetScalars(), nullptr);
  EXPECT_STREQ(back->GetPointData()->GetScalars()->GetName(), "Residual");
  EXPECT_STREQ(back->GetPointData()->GetArray("Wrench")->GetComponentName(4), "My");
  EXPECT_EQ(reader->GetAnalogOutput()->GetNumberOfColumns(), 0);
  EXPECT_STREQ(reader->GetCurrentTakeName(), "take");
}

TEST(MocapHDF5Writer, LargeDatasetsFilteredOnAllCoresReadBackBitIdentical)
{
  // 30,011 frames x 37 joints: Orientation is 35.5 MB and points 26.6 MB, past the 8 MiB at
  // which the writer deflates chunks itself (on all cores) and hands them to H5Dwrite_chunk;
  // 30,011 is not a multiple of the chunk, so the edge chunk is padded. HDF5 verifies each
  // chunk's Fletcher-32 on reading, so a wrong checksum or layout fails here.
  auto take = MakeTake(30011, 37, false, true, 7);
  const std::string path = TemporaryFile("large.h5");
  ASSERT_TRUE(Write(take, path));
  auto reader = Read(path);
  ASSERT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(CompareTakes(take, reader->GetOutput()), "");
}

TEST(MocapHDF5Writer, ADamagedChunkOfALargeDatasetIsAnError)
{
  auto take = MakeTake(30011, 37, false, false, 8);
  const std::string path = TemporaryFile("damaged-large.h5");
  ASSERT_TRUE(Write(take, path));
  // Chunk 3 of the orientations, one byte flipped in its middle.
  ASSERT_TRUE(FlipByteInChunk(path, "/takes/take/point_data/Orientation", 3))
    << "the schema's path of the Orientation dataset";
  ExpectVTKMessages expect;
  auto reader = Read(path);
  EXPECT_NE(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(expect.Text().find("chunk 3 fails its checksum"), std::string::npos) << expect.Text();
}

TEST(MocapHDF5Writer, MarkerOnlyTakeRoundTrips)
{
  auto take = MakeTake(7, 3, true, false, 2);
  const std::string path = TemporaryFile("markers.h5");
  ASSERT_TRUE(Write(take, path, "markers"));
  auto reader = Read(path);
  EXPECT_EQ(CompareTakes(take, reader->GetOutput()), "");
  EXPECT_FALSE(vtkMocapTake::HasOrientation(reader->GetOutput()));
}

TEST(MocapHDF5Writer, EmptyTakeRoundTrips)
{
  auto take = MakeTake(0, 2, false, true, 3);
  ASSERT_EQ(vtkMocapTake::Validate(take), "");
  const std::string path = TemporaryFile("empty.h5");
  ASSERT_TRUE(Write(take, path));
  auto reader = Read(path);
  EXPECT_EQ(CompareTakes(take, reader->GetOutput()), "");
}

TEST(MocapHDF5Writer, AnalogTableRoundTrips)
{
  auto take = MakeTake(20, 2, false, false, 4);
  auto analog = MakeAnalog(200, 4); // 10 analog samples per frame
  const std::string path = TemporaryFile("analog.h5");
  ASSERT_TRUE(Write(take, path, "walk", vtkMocapHDF5Writer::ReplaceFile, analog, 4));
  auto reader = Read(path, "walk");
  EXPECT_EQ(CompareTakes(take, reader->GetOutput()), "");
  vtkTable* back = reader->GetAnalogOutput();
  EXPECT_EQ(back->GetNumberOfRows(), 200);
  EXPECT_EQ(CompareTables(analog, back), "");
  EXPECT_STREQ(back->GetColumn(1)->GetName(), "EMG/1");
}

TEST(MocapHDF5Writer, SeveralTakesAreListedAndReadByName)
{
  auto a = MakeTake(10, 2, false, true, 10);
  auto b = MakeTake(12, 3, true, true, 11);
  auto c = MakeTake(5, 1, false, false, 12);
  const std::string path = TemporaryFile("database.h5");
  ASSERT_TRUE(Write(a, path, "walk"));
  ASSERT_TRUE(Write(b, path, "run fast", vtkMocapHDF5Writer::AddTake));
  ASSERT_TRUE(Write(c, path, "jump", vtkMocapHDF5Writer::AddTake));

  vtkNew<vtkStringArray> names;
  ASSERT_TRUE(vtkMocapHDF5Reader::ListTakes(path.c_str(), names));
  EXPECT_EQ(Names(names), (std::vector<std::string>{ "walk", "run fast", "jump" }));

  EXPECT_EQ(CompareTakes(b, Read(path, "run fast")->GetOutput()), "");
  EXPECT_EQ(CompareTakes(c, Read(path, "jump")->GetOutput()), "");
  auto first = Read(path);
  EXPECT_EQ(CompareTakes(a, first->GetOutput()), "");
  EXPECT_STREQ(first->GetCurrentTakeName(), "walk");
  EXPECT_EQ(Names(first->GetTakeNames()).size(), 3u);
}

TEST(MocapHDF5Writer, AddingTakeReplacesOnlyThatTake)
{
  auto a = MakeTake(10, 2, false, true, 20);
  auto b = MakeTake(12, 3, true, true, 21);
  auto c = MakeTake(5, 1, false, false, 22);
  auto b2 = MakeTake(30, 4, false, true, 23);
  const std::string path = TemporaryFile("replace.h5");
  ASSERT_TRUE(Write(a, path, "a"));
  ASSERT_TRUE(Write(b, path, "b", vtkMocapHDF5Writer::AddTake));
  ASSERT_TRUE(Write(c, path, "c", vtkMocapHDF5Writer::AddTake));
  ASSERT_TRUE(Write(b2, path, "b", vtkMocapHDF5Writer::AddTake));

  vtkNew<vtkStringArray> names;
  ASSERT_TRUE(vtkMocapHDF5Reader::ListTakes(path.c_str(), names));
  EXPECT_EQ(Names(names), (std::vector<std::string>{ "a", "b", "c" }));
  EXPECT_EQ(CompareTakes(a, Read(path, "a")->GetOutput()), "");
  EXPECT_EQ(CompareTakes(b2, Read(path, "b")->GetOutput()), "");
  EXPECT_EQ(CompareTakes(c, Read(path, "c")->GetOutput()), "");
}

TEST(MocapHDF5Writer, ReplaceFileModeDropsTheOtherTakes)
{
  const std::string path = TemporaryFile("single.h5");
  ASSERT_TRUE(Write(MakeTake(3, 2, false, false, 1), path, "a"));
  ASSERT_TRUE(Write(MakeTake(3, 2, false, false, 2), path, "b", vtkMocapHDF5Writer::AddTake));
  ASSERT_TRUE(Write(MakeTake(3, 2, false, false, 3), path, "c"));
  vtkNew<vtkStringArray> names;
  ASSERT_TRUE(vtkMocapHDF5Reader::ListTakes(path.c_str(), names));
  EXPECT_EQ(Names(names), (std::vector<std::string>{ "c" }));
}

TEST(MocapHDF5Writer, InvalidTakeIsRefusedAndTheOldFileKept)
{
  const std::string path = OwnFolderFile("keep.h5");
  ASSERT_TRUE(Write(MakeTake(8, 2, false, true, 5), path));
  const std::string before = FileBytes(path);
  ASSERT_FALSE(before.empty());

  auto broken = MakeTake(8, 2, false, false, 6);
  broken->GetPoints()->SetNumberOfPoints(15); // not frames x joints any more
  const std::string why = vtkMocapTake::Validate(broken);
  ASSERT_NE(why, "");
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(broken);
  writer->SetFileName(path.c_str());
  {
    ExpectVTKMessages expect;
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(expect.Text().find(path), std::string::npos) << expect.Text();
    EXPECT_NE(expect.Text().find(why), std::string::npos) << expect.Text();
  }
  EXPECT_NE(writer->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(FileBytes(path), before);
  EXPECT_EQ(Leftovers(path), 0);
}

TEST(MocapHDF5Writer, MissingFolderFailsCleanly)
{
  const std::string folder = TemporaryFile("no_such_folder");
  const std::string path = folder + "/take.h5";
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(MakeTake(3, 2, false, false, 1));
  writer->SetFileName(path.c_str());
  {
    ExpectVTKMessages expect;
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(expect.Text().find(path), std::string::npos) << expect.Text();
    EXPECT_NE(expect.Text().find("does not exist"), std::string::npos) << expect.Text();
  }
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(MocapHDF5Writer, TargetThatIsADirectoryIsRefused)
{
  const std::string path = OwnFolderFile("a_folder.h5");
  std::filesystem::create_directories(path);
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(MakeTake(3, 2, false, false, 1));
  writer->SetFileName(path.c_str());
  {
    ExpectVTKMessages expect;
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(expect.Text().find("is a directory"), std::string::npos) << expect.Text();
  }
  EXPECT_TRUE(std::filesystem::is_directory(path));
  EXPECT_EQ(Leftovers(path), 0);
}

TEST(MocapHDF5Writer, AddingToAFileThatIsNotATakeFileIsRefused)
{
  const std::string path = OwnFolderFile("notes.h5");
  std::ofstream(path) << "these are my notes, not HDF5\n";
  const std::string before = FileBytes(path);
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(MakeTake(3, 2, false, false, 1));
  writer->SetFileName(path.c_str());
  writer->SetModeToAddTake();
  {
    ExpectVTKMessages expect;
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(expect.Text().find("not an HDF5 file"), std::string::npos) << expect.Text();
  }
  EXPECT_EQ(FileBytes(path), before);
  EXPECT_EQ(Leftovers(path), 0);
}

TEST(MocapHDF5Writer, BadTakeNamesAreRefused)
{
  const std::string path = TemporaryFile("names.h5");
  for (const char* name : { "", "a/b", ".", ".." })
  {
    vtkNew<vtkMocapHDF5Writer> writer;
    writer->SetInputData(MakeTake(3, 2, false, false, 1));
    writer->SetFileName(path.c_str());
    writer->SetTakeName(name);
    ExpectVTKMessages expect;
    EXPECT_EQ(writer->Write(), 0) << name;
    EXPECT_NE(expect.Text().find("take name"), std::string::npos) << expect.Text();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(MocapHDF5Writer, DatasetsAreChunkedAlongFramesAndDeflated)
{
  const int joints = 3;
  auto take = MakeTake(100, joints, false, true, 7);
  const std::string path = TemporaryFile("chunks.h5");
  ASSERT_TRUE(Write(take, path, "take", vtkMocapHDF5Writer::ReplaceFile, nullptr, 16));

  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* dataset : { "/takes/take/points", "/takes/take/point_data/Orientation",
         "/takes/take/point_data/Valid" })
  {
    hid_t d = H5Dopen2(file, dataset, H5P_DEFAULT);
    ASSERT_GE(d, 0) << dataset;
    hid_t dcpl = H5Dget_create_plist(d);
    EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED) << dataset;
    hsize_t chunk[2] = { 0, 0 };
    EXPECT_EQ(H5Pget_chunk(dcpl, 2, chunk), 2);
    EXPECT_EQ(chunk[0], 16u * joints) << dataset; // 16 whole frames per chunk
    bool deflate = false;
    for (int f = 0; f < H5Pget_nfilters(dcpl); ++f)
    {
      unsigned flags = 0;
      size_t n = 0;
      unsigned values[4];
      char name[64];
      unsigned config = 0;
      deflate |= H5Pget_filter2(dcpl, f, &flags, &n, values, sizeof name, name, &config) ==
        H5Z_FILTER_DEFLATE;
    }
    EXPECT_TRUE(deflate) << dataset;
    H5Pclose(dcpl);
    H5Dclose(d);
  }
  hid_t root = H5Gopen2(file, "/", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(root, "mocapvtk_format_version"), 0);
  H5Gclose(root);
  H5Fclose(file);
}

TEST(MocapHDF5Writer, CompressionShrinksARealisticTake)
{
  // 600 frames of 20 joints moving smoothly: compressed it must be well under the raw size.
  auto take = MakeTake(600, 20, false, false, 8);
  const std::string path = TemporaryFile("size.h5");
  ASSERT_TRUE(Write(take, path));
  const double raw = 600.0 * 20 * (3 * 8 + 4 * 8 + 1);
  EXPECT_LT(static_cast<double>(std::filesystem::file_size(path)), 0.9 * raw);
  EXPECT_EQ(CompareTakes(take, Read(path)->GetOutput()), "");
}

// Issue 8 item 1: two programs adding 15 takes each to one file must leave all 30 (+ the first
// take); the lock of AddTake mode makes them take turns (before it, 16 of 31 were left).
TEST(MocapHDF5Writer, ConcurrentAddTakeLosesNoTake)
{
  const std::string path = OwnFolderFile("shared.h5");
  ASSERT_TRUE(Write(MakeTake(20, 3, false, true, 1), path, "base"));
  std::vector<pid_t> children;
  for (const char* prefix : { "a", "b" })
  {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      for (int i = 0; i < 15; ++i)
      {
        const std::string name = prefix + std::to_string(i);
        vtkNew<vtkMocapHDF5Writer> writer;
        writer->SetInputData(MakeTake(20, 3, false, true, i + 2));
        writer->SetFileName(path.c_str());
        writer->SetTakeName(name.c_str());
        writer->SetModeToAddTake();
        if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError)
        {
          ::_exit(3);
        }
      }
      ::_exit(0);
    }
    children.push_back(child);
  }
  for (pid_t child : children)
  {
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  auto reader = Read(path);
  ASSERT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  const auto names = Names(reader->GetTakeNames());
  EXPECT_EQ(names.size(), 31u);
  for (const char* prefix : { "a", "b" })
  {
    for (int i = 0; i < 15; ++i)
    {
      const std::string name = prefix + std::to_string(i);
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    }
  }
  EXPECT_EQ(Leftovers(path), 0);
}

// Issue 8 item 3: replacing a take file keeps its mode and owner; a read-only one is refused.
TEST(MocapHDF5Writer, ReplacingKeepsPermissionsAndRefusesReadOnly)
{
  const std::string path = OwnFolderFile("private.h5");
  ASSERT_TRUE(Write(MakeTake(5, 2, false, true, 1), path));
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  ASSERT_EQ(::chown(path.c_str(), 1234, 4321), 0); // CI runs the tests as root
  ASSERT_TRUE(Write(MakeTake(6, 2, false, true, 2), path));
  struct stat info;
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
  EXPECT_EQ(info.st_uid, 1234u);
  EXPECT_EQ(info.st_gid, 4321u);

  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const std::string before = FileBytes(path);
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(MakeTake(7, 2, false, true, 3));
  writer->SetFileName(path.c_str());
  {
    ExpectVTKMessages expect;
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(expect.Text().find("read-only (mode 0444)"), std::string::npos) << expect.Text();
  }
  EXPECT_EQ(FileBytes(path), before);
  EXPECT_EQ(Leftovers(path), 0);
}

// Issue 8 item 6: when the file cannot grow (a full disk; here the file-size limit with SIGXFSZ
// ignored), the writer reports it and the process exits normally: HDF5's clean-up at exit
// used to crash (exit 139) on the file it could not close. The old file survives.
TEST(MocapHDF5Writer, FullDiskFailsCleanlyAndTheProcessExitsNormally)
{
  const std::string path = OwnFolderFile("full.h5");
  ASSERT_TRUE(Write(MakeTake(4, 2, false, true, 1), path));
  const std::string before = FileBytes(path);
  for (const rlim_t limit : { rlim_t(2048), rlim_t(20000), rlim_t(200000), rlim_t(900000) })
  {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      ::signal(SIGXFSZ, SIG_IGN);
      struct rlimit size = { limit, limit };
      ::setrlimit(RLIMIT_FSIZE, &size);
      vtkNew<vtkMocapHDF5Writer> writer;
      writer->SetInputData(MakeTake(4000, 20, false, true, 2));
      writer->SetFileName(path.c_str());
      writer->SetCompressionLevel(0);
      vtkObject::GlobalWarningDisplayOff();
      const int ok = writer->Write();
      // a normal exit, running every atexit handler (HDF5's among them)
      std::exit(ok == 0 && writer->GetLastError().find("File too large") != std::string::npos
          ? 1
          : 4);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status)) << "limit " << limit << ": killed by signal "
                                   << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << "limit " << limit;
    EXPECT_EQ(FileBytes(path), before);
    EXPECT_EQ(Leftovers(path), 0);
  }
}

namespace
{
vtkSmartPointer<vtkPolyData> ReadSmallBVH(const char* outputUnits = nullptr)
{
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName((std::string(MOCAP_HDF5_TEST_DATA) + "/cmu-01_01-30.bvh").c_str());
  if (outputUnits)
  {
    reader->SetFileUnits("cm");
    reader->SetOutputUnits(outputUnits);
  }
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  return reader->GetOutput();
}

struct StoredDataset
{
  hsize_t Rows = 0;
  hsize_t Columns = 0;
  H5T_class_t Class = H5T_NO_CLASS;
  std::size_t Size = 0;
  std::string Derived;
  std::vector<std::int64_t> Exponents;
  std::vector<H5Z_filter_t> Filters; // the dataset's filter pipeline, in order
};

StoredDataset Inspect(const std::string& file, const std::string& path)
{
  StoredDataset out;
  mocap::hdf5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  mocap::hdf5::Handle d(H5Dopen2(f.Get(), path.c_str(), H5P_DEFAULT));
  mocap::hdf5::Handle space(H5Dget_space(d.Get()));
  mocap::hdf5::Handle type(H5Dget_type(d.Get()));
  hsize_t dims[2] = { 0, 0 };
  H5Sget_simple_extent_dims(space.Get(), dims, nullptr);
  out.Rows = dims[0];
  out.Columns = dims[1];
  out.Class = H5Tget_class(type.Get());
  out.Size = H5Tget_size(type.Get());
  mocap::hdf5::Handle dcpl(H5Dget_create_plist(d.Get()));
  for (int i = 0; i < H5Pget_nfilters(dcpl.Get()); ++i)
  {
    unsigned flags = 0;
    std::size_t values = 0;
    out.Filters.push_back(H5Pget_filter2(
      dcpl.Get(), static_cast<unsigned>(i), &flags, &values, nullptr, 0, nullptr, nullptr));
  }
  std::string error;
  if (mocap::hdf5::HasAttribute(d.Get(), "derived"))
  {
    mocap::hdf5::ReadStringAttribute(d.Get(), "derived", out.Derived, error);
  }
  if (mocap::hdf5::HasAttribute(d.Get(), "decimal_exponents"))
  {
    mocap::hdf5::ReadInt64ListAttribute(d.Get(), "decimal_exponents", out.Exponents, 1000, error);
  }
  return out;
}

std::string Version(const std::string& file)
{
  std::string version;
  std::string error;
  mocap::hdf5::Handle f = mocap::hdf5::OpenTakeFile(file, version, error);
  return f.Valid() ? version : error;
}
} // namespace

// Format 1.1 on a real BVH take (the committed first 30 frames of CMU 01_01): the channels
// are stored as integers with 4 decimals, points and orientations as placeholders, and the
// take read back is the BVH reader's take byte for byte.
TEST(MocapHDF5Writer, ACompactBVHTakeStoresChannelsAndRecomputesThePoints)
{
  vtkSmartPointer<vtkPolyData> take = ReadSmallBVH();
  const std::string path = TemporaryFile("compact_bvh.h5");
  ASSERT_TRUE(Write(take, path));
  EXPECT_EQ(Version(path), "1.2");
  const StoredDataset points = Inspect(path, "/takes/take/points");
  EXPECT_EQ(points.Rows, 0u);
  EXPECT_EQ(points.Columns, 3u);
  EXPECT_EQ(points.Derived, "bvh_forward_kinematics_portable");
  const StoredDataset orientation = Inspect(path, "/takes/take/point_data/Orientation");
  EXPECT_EQ(orientation.Rows, 0u);
  EXPECT_EQ(orientation.Derived, "bvh_forward_kinematics_portable");
  const StoredDataset motion = Inspect(path, "/takes/take/field_data/BVH:Motion");
  EXPECT_EQ(motion.Rows, 30u);
  EXPECT_EQ(motion.Columns, 96u);
  EXPECT_EQ(motion.Class, H5T_INTEGER);
  EXPECT_EQ(motion.Size, 4u);
  ASSERT_EQ(motion.Exponents.size(), 96u);
  // 01_01 writes 4 decimals ("9.3722"); a column that is 0 in every frame needs none.
  EXPECT_EQ(motion.Exponents[0], 4);
  EXPECT_EQ(*std::max_element(motion.Exponents.begin(), motion.Exponents.end()), 4);
  // Decimal datasets are not deflated by default (DecimalCompressionLevel 0), only checksummed.
  EXPECT_EQ(motion.Filters, std::vector<H5Z_filter_t>{ H5Z_FILTER_FLETCHER32 });
  EXPECT_EQ(CompareTakes(Read(path)->GetOutput(), take), "");

  // Deflated on request: smaller, and the same take back.
  const std::string deflated = TemporaryFile("compact_bvh_deflated.h5");
  {
    vtkNew<vtkMocapHDF5Writer> writer;
    writer->SetInputData(take);
    writer->SetFileName(deflated.c_str());
    writer->SetDecimalCompressionLevel(4);
    ASSERT_EQ(writer->Write(), 1);
  }
  EXPECT_EQ(Inspect(deflated, "/takes/take/field_data/BVH:Motion").Filters,
    (std::vector<H5Z_filter_t>{ H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE, H5Z_FILTER_FLETCHER32 }));
  EXPECT_LT(std::filesystem::file_size(deflated), std::filesystem::file_size(path));
  EXPECT_EQ(CompareTakes(Read(deflated)->GetOutput(), take), "");

  // The 1.0 layout of the same take is larger, and labelled 1.0.
  const std::string plain = TemporaryFile("plain_bvh.h5");
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  writer->SetFileName(plain.c_str());
  writer->CompactOff();
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(Version(plain), "1.0");
  EXPECT_EQ(Inspect(plain, "/takes/take/points").Rows, 30u * 38u);
  EXPECT_EQ(Inspect(plain, "/takes/take/field_data/BVH:Motion").Class, H5T_FLOAT);
  EXPECT_LT(std::filesystem::file_size(path), std::filesystem::file_size(plain));
  EXPECT_EQ(CompareTakes(Read(plain)->GetOutput(), take), "");
}

TEST(MocapHDF5Writer, ACompactBVHTakeInOtherUnitsKeepsItsScale)
{
  vtkSmartPointer<vtkPolyData> take = ReadSmallBVH("mm"); // cm in the file, x10
  const std::string path = TemporaryFile("compact_bvh_mm.h5");
  ASSERT_TRUE(Write(take, path));
  EXPECT_EQ(Inspect(path, "/takes/take/points").Derived, "bvh_forward_kinematics_portable");
  EXPECT_EQ(CompareTakes(Read(path)->GetOutput(), take), "");
}

// A take whose points are no longer the channels' forward kinematics (one coordinate moved,
// as an editing filter would) stores its points: nothing is recomputed that would differ.
TEST(MocapHDF5Writer, AnEditedBVHTakeStoresItsPoints)
{
  vtkSmartPointer<vtkPolyData> take = ReadSmallBVH();
  auto* points = vtkDoubleArray::SafeDownCast(take->GetPoints()->GetData());
  points->SetComponent(17 * 38 + 5, 1, points->GetComponent(17 * 38 + 5, 1) + 1e-9);
  const std::string path = TemporaryFile("edited_bvh.h5");
  ASSERT_TRUE(Write(take, path));
  const StoredDataset stored = Inspect(path, "/takes/take/points");
  EXPECT_EQ(stored.Rows, 30u * 38u);
  EXPECT_EQ(stored.Derived, "");
  EXPECT_EQ(CompareTakes(Read(path)->GetOutput(), take), "");
}
