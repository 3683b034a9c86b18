// vtkMocapHDF5Reader on bad input: each kind gives one error that names the file and the
// problem, an error code, empty outputs and no crash. Plus versions and caching.
#include "MocapHDF5File.h"
#include "MocapHDF5Kinematics.h"
#include "MocapHDF5TestTakes.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapHDF5Writer.h"
#include "vtkMocapTake.h"

#include "vtkAlgorithm.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

using namespace mocap::testing;

namespace
{
std::string WriteGoodFile(const std::string& name, vtkIdType frames = 40, int joints = 3)
{
  const std::string path = TemporaryFile(name);
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(MakeTake(frames, joints, false, true, 1));
  writer->SetFileName(path.c_str());
  writer->SetChunkFrames(8);
  EXPECT_EQ(writer->Write(), 1);
  return path;
}

// Reads `path`, expecting failure; returns the VTK messages.
std::string ReadFails(const std::string& path, const char* takeName = "")
{
  return mocap::testing::ExpectRejected<vtkMocapHDF5Reader>(
    path, path + ": ", [takeName](vtkMocapHDF5Reader* r) { r->SetTakeName(takeName); })
    .Messages;
}

void Contains(const std::string& text, const std::string& part)
{
  EXPECT_NE(text.find(part), std::string::npos) << "expected '" << part << "' in: " << text;
}
} // namespace

TEST(MocapHDF5Reader, MissingFile)
{
  const std::string path = TemporaryFile("missing.h5");
  Contains(ReadFails(path), "no such file");
}

TEST(MocapHDF5Reader, Directory)
{
  const std::string path = TemporaryFile("folder.h5");
  std::filesystem::create_directories(path);
  Contains(ReadFails(path), "is a directory");
}

TEST(MocapHDF5Reader, EmptyFile)
{
  const std::string path = WriteTemporaryFile("empty.h5", "");
  Contains(ReadFails(path), "empty");
}

TEST(MocapHDF5Reader, BinaryGarbage)
{
  std::mt19937 random(12345);
  std::string bytes(8192, '\0');
  for (char& c : bytes)
  {
    c = static_cast<char>(random() & 0xff);
  }
  const std::string path = WriteTemporaryFile("garbage.h5", bytes);
  Contains(ReadFails(path), "not an HDF5 file");
}

TEST(MocapHDF5Reader, TruncatedFile)
{
  const std::string good = WriteGoodFile("good.h5");
  const std::string bytes = FileBytes(good);
  ASSERT_GT(bytes.size(), 1000u);
  for (double fraction : { 0.1, 0.5, 0.9, 0.999 })
  {
    const std::string path = WriteTemporaryFile(
      "truncated" + std::to_string(fraction) + ".h5",
      bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction)));
    Contains(ReadFails(path), "truncated");
  }
}

TEST(MocapHDF5Reader, PlainHDF5FileIsNotATake)
{
  const std::string path = TemporaryFile("plain.h5");
  ASSERT_TRUE(WritePlainHDF5(path));
  Contains(ReadFails(path), "not a MocapVTK take file");
}

TEST(MocapHDF5Reader, NewerMajorVersionIsRefused)
{
  const std::string path = WriteGoodFile("v2.h5");
  ASSERT_TRUE(SetStringAttribute(path, "/", "mocapvtk_format_version", "2.0"));
  const std::string text = ReadFails(path);
  Contains(text, "format version 2.0");
  Contains(text, "newer");
  vtkNew<vtkStringArray> names;
  ExpectVTKMessages expect;
  EXPECT_FALSE(vtkMocapHDF5Reader::ListTakes(path.c_str(), names));
  Contains(expect.Text(), "2.0");
}

TEST(MocapHDF5Reader, MalformedVersionIsRefused)
{
  const std::string path = WriteGoodFile("vbad.h5");
  ASSERT_TRUE(SetStringAttribute(path, "/", "mocapvtk_format_version", "one"));
  Contains(ReadFails(path), "malformed format version 'one'");
}

TEST(MocapHDF5Reader, NewerMinorVersionIsRead)
{
  const std::string path = WriteGoodFile("v1_7.h5");
  ASSERT_TRUE(SetStringAttribute(path, "/", "mocapvtk_format_version", "1.7"));
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 120);
}

TEST(MocapHDF5Reader, VariableLengthStringsAreRefused)
{
  // The format stores fixed-length strings only: HDF5 1.10 crashes or hangs on damaged
  // variable-length data (found by flipping bytes in good files), so the reader never reads any.
  const std::string path = WriteGoodFile("vlen.h5");
  ASSERT_TRUE(SetStringAttribute(path, "/", "mocapvtk_format_version", "1.0", true));
  Contains(ReadFails(path), "variable-length strings");
}

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer's suppression of HDF5's own leak on damaged files (Testing/Sanitizers/lsan.supp)
// names a function of libhdf5, which is built without frame pointers: only a full unwind of
// each allocation finds that frame (the fast unwinder stops at HDF5's first frame). This
// program only; ASAN_OPTIONS given by the caller still override it.
extern "C" const char* __asan_default_options()
{
  return "fast_unwind_on_malloc=0";
}
#endif

namespace
{
// For the damaged-file tests below. HDF5 1.10.8 leaks a few metadata-cache blocks by itself
// when it opens some damaged files (Testing/Sanitizers/hdf5-damaged-open-leak.c shows it with
// HDF5's C API alone); LeakSanitizer's suppression for that (Testing/Sanitizers/lsan.supp) can
// only match true allocation stacks, and HDF5's free lists hand out recycled blocks that carry
// the stack of their first use. With every limit 0 a freed block goes back to malloc at once.
void ReleaseHDF5BlocksAtOnce()
{
  ASSERT_GE(H5set_free_list_limits(0, 0, 0, 0, 0, 0), 0);
}

// After each read, nothing of the file is left open: what LeakSanitizer cannot see (an open
// identifier stays reachable through HDF5's tables) is checked here.
void ExpectNoHDF5ObjectOpen(const std::string& path)
{
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << path;
}
} // namespace

TEST(MocapHDF5Reader, DamagedFilesGiveErrorsNotCrashes)
{
  // 200 copies of a good file, each with 1 to 16 random bytes overwritten (a fixed seed): every
  // read either succeeds or fails with a message naming the file; none crashes or hangs.
  ReleaseHDF5BlocksAtOnce();
  const std::string good = FileBytes(WriteGoodFile("damage_source.h5", 20, 3));
  ASSERT_FALSE(good.empty());
  std::mt19937 random(2024);
  int failures = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    std::string bad = good;
    const int flips = 1 + static_cast<int>(random() % 16);
    for (int k = 0; k < flips; ++k)
    {
      bad[random() % bad.size()] = static_cast<char>(random() & 0xff);
    }
    const std::string path = WriteTemporaryFile("damaged.h5", bad);
    vtkNew<vtkMocapHDF5Reader> reader;
    reader->SetFileName(path.c_str());
    ExpectVTKMessages expect;
    reader->Update();
    if (reader->GetErrorCode() != vtkErrorCode::NoError)
    {
      ++failures;
      EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
      EXPECT_NE(expect.Text().find(path), std::string::npos) << expect.Text();
    }
    else
    {
      EXPECT_EQ(vtkMocapTake::Validate(reader->GetOutput()), "");
    }
    ExpectNoHDF5ObjectOpen(path);
  }
  EXPECT_GT(failures, 0);
}

TEST(MocapHDF5Reader, UnknownTakeNameListsTheTakes)
{
  const std::string path = WriteGoodFile("names.h5");
  const std::string text = ReadFails(path, "nope");
  Contains(text, "no take named 'nope'");
  Contains(text, "(it holds: take)");
}

TEST(MocapHDF5Reader, HugeDeclaredFrameCount)
{
  const std::string path = WriteGoodFile("hugeframes.h5");
  ASSERT_TRUE(SetInt64Attribute(path, "/takes/take", "frames", 1000000000000000LL));
  Contains(ReadFails(path), "do not agree");
  ASSERT_TRUE(SetInt64Attribute(path, "/takes/take", "points", 3000000000000000LL));
  Contains(ReadFails(path), "points");
}

TEST(MocapHDF5Reader, HugeDeclaredDatasetWithoutStorage)
{
  // A dataset that claims 3*10^12 x 3 doubles (72 TB) while the file is a few kB, with group
  // attributes that agree with it: refused before anything is allocated.
  const std::string path = WriteGoodFile("hugedataset.h5");
  ASSERT_TRUE(ReplaceWithUnwrittenDataset(path, "/takes/take/points", 3000000000000ULL, 3));
  ASSERT_TRUE(SetInt64Attribute(path, "/takes/take", "frames", 1000000000000LL));
  ASSERT_TRUE(SetInt64Attribute(path, "/takes/take", "points", 3000000000000LL));
  const std::string text = ReadFails(path);
  Contains(text, "dataset 'points' declares 3000000000000 x 3");
  Contains(text, "stores only");
}

TEST(MocapHDF5Reader, HugeDeclaredStringCount)
{
  const std::string path = WriteGoodFile("hugestrings.h5");
  ASSERT_TRUE(
    ReplaceWithUnwrittenDataset(path, "/takes/take/field_data/JointNames", 100000000000ULL, 1));
  Contains(ReadFails(path), "stores only");
}

TEST(MocapHDF5Reader, PointArrayOfTheWrongLength)
{
  const std::string path = WriteGoodFile("shortvalid.h5");
  ASSERT_TRUE(ReplaceWithDataset(path, "/takes/take/point_data/Valid", 7, 1));
  Contains(ReadFails(path), "Valid");
}

TEST(MocapHDF5Reader, DatasetDisagreeingWithItsAttributes)
{
  const std::string path = WriteGoodFile("attrs.h5");
  ASSERT_TRUE(SetInt64Attribute(path, "/takes/take/point_data/Orientation", "components", 3));
  Contains(ReadFails(path), "disagrees with its attributes");
}

TEST(MocapHDF5Reader, TakeThatFailsValidation)
{
  // Consistent shapes, but joint parents out of range: the take model's own check speaks.
  const std::string path = WriteGoodFile("parents.h5");
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hid_t dataset = H5Dopen2(file, "/takes/take/field_data/JointParents", H5P_DEFAULT);
  ASSERT_GE(dataset, 0);
  const int parents[3] = { -1, 7, 7 };
  ASSERT_GE(H5Dwrite(dataset, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, parents), 0);
  H5Dclose(dataset);
  H5Fclose(file);
  Contains(ReadFails(path), "is not a sound take");
}

TEST(MocapHDF5Reader, UnsupportedArrayType)
{
  const std::string path = TemporaryFile("parents.h5");
  auto take = MakeTake(4, 2, false, false, 1);
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ASSERT_TRUE(SetInt64Attribute(path, "/takes/take/field_data/JointParents", "vtk_data_type", 99));
  Contains(ReadFails(path), "unsupported vtk_data_type 99");
}

TEST(MocapHDF5Reader, ListsTakesOfAGoodFile)
{
  const std::string path = WriteGoodFile("list.h5");
  vtkNew<vtkStringArray> names;
  ASSERT_TRUE(vtkMocapHDF5Reader::ListTakes(path.c_str(), names));
  ASSERT_EQ(names->GetNumberOfValues(), 1);
  EXPECT_EQ(names->GetValue(0), "take");
}

TEST(MocapHDF5Reader, CachesByFileAndModificationTime)
{
  const std::string path = WriteGoodFile("cache.h5", 10, 2);
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkDataArray* first = reader->GetOutput()->GetPoints()->GetData();
  reader->Modified();
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetPoints()->GetData(), first); // unchanged file: not re-read

  // Replace the file (a new inode, a new modification time): the reader reads it again.
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(MakeTake(11, 2, false, false, 2));
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  reader->Modified();
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 11);
}

TEST(MocapHDF5Reader, RecoversAfterAnError)
{
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(TemporaryFile("not_there.h5").c_str());
  {
    ExpectVTKMessages expect;
    reader->Update();
  }
  const std::string path = WriteGoodFile("recover.h5", 5, 2);
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 10);
}

// Format 1.1 readers keep reading 1.0 files: a file written by the 1.0 writer (committed,
// made from the committed 30-frame CMU 01_01 BVH by mocap-convert before format 1.1) reads
// back as exactly the take the BVH reader makes of that BVH.
// `bvhTake` (the BVH reader's) with its points and orientations as the kernel computed them
// before 2026-12-24, with libm's sin and cos (mocap::bvh::SinCos::Libm): what the files of
// formats 1.0 and 1.1 hold or recompute.
vtkSmartPointer<vtkPolyData> WithLibmKinematics(vtkPolyData* bvhTake)
{
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(bvhTake);
  std::string error;
  EXPECT_TRUE(mocap::hdf5::ComputeBVHForwardKinematics(
    copy, 1.0, mocap::bvh::SinCos::Libm, 1, error))
    << error;
  return copy.Get();
}

// The take of a committed file of IO/HDF5/Testing/Data (a take file checked to be of format
// `version`, or the BVH file with version ""), without its SourceFile (which names the file
// each reader read); null, with a failure, otherwise.
vtkSmartPointer<vtkPolyData> ReadCommitted(const std::string& name, const std::string& version)
{
  const std::string path = std::string(MOCAP_HDF5_TEST_DATA) + "/" + name;
  std::string stored;
  std::string error;
  if (!version.empty() &&
    (!mocap::hdf5::OpenTakeFile(path, stored, error).Valid() || stored != version))
  {
    ADD_FAILURE() << name << ": " << error << " version '" << stored << "'";
    return nullptr;
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".bvh") == 0)
  {
    reader = vtkSmartPointer<vtkMocapBVHReader>::New();
    vtkMocapBVHReader::SafeDownCast(reader)->SetFileName(path.c_str());
  }
  else
  {
    reader = vtkSmartPointer<vtkMocapHDF5Reader>::New();
    vtkMocapHDF5Reader::SafeDownCast(reader)->SetFileName(path.c_str());
  }
  reader->Update();
  auto* take = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (reader->GetErrorCode() != vtkErrorCode::NoError || !take)
  {
    ADD_FAILURE() << name << " does not read";
    return nullptr;
  }
  take->GetFieldData()->RemoveArray("SourceFile");
  return take;
}

// The 1.0 file stores the points and orientations of the libm arithmetic; every array is the
// BVH reader's with those, byte for byte.
TEST(MocapHDF5Reader, AFormat10FileIsRead)
{
  vtkSmartPointer<vtkPolyData> take = ReadCommitted("cmu-01_01-30-format-1.0.h5", "1.0");
  vtkSmartPointer<vtkPolyData> bvh = ReadCommitted("cmu-01_01-30.bvh", "");
  ASSERT_TRUE(take && bvh);
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(bvh), 30);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(take), 30);
  EXPECT_EQ(vtkMocapTake::GetNumberOfJoints(take), 38);
  EXPECT_EQ(CompareTakes(take, WithLibmKinematics(bvh)), "");
}

// A format 1.1 file written by the 1.1 writer (main fe817d4's mocap-convert of the committed
// BVH): points and orientations derived by "bvh_forward_kinematics", which this reader
// recomputes with libm's sin and cos: the same bits the 1.0 file stores, and every other array
// the BVH reader's.
TEST(MocapHDF5Reader, AFormat11FileIsRead)
{
  vtkSmartPointer<vtkPolyData> take = ReadCommitted("cmu-01_01-30-format-1.1.h5", "1.1");
  vtkSmartPointer<vtkPolyData> format10 = ReadCommitted("cmu-01_01-30-format-1.0.h5", "1.0");
  vtkSmartPointer<vtkPolyData> bvh = ReadCommitted("cmu-01_01-30.bvh", "");
  ASSERT_TRUE(take && format10 && bvh);
  EXPECT_EQ(CompareTakes(take, format10), "");
  EXPECT_EQ(CompareTakes(take, WithLibmKinematics(bvh)), "");
}

// A format 1.1 file whose points are recomputed from the BVH channels, damaged at random: a
// clear error or the take, never a crash, a hang or a take that fails validation.
TEST(MocapHDF5Reader, DamagedCompactBVHFilesGiveErrorsNotCrashes)
{
  ReleaseHDF5BlocksAtOnce();
  vtkNew<vtkMocapBVHReader> bvh;
  bvh->SetFileName((std::string(MOCAP_HDF5_TEST_DATA) + "/cmu-01_01-30.bvh").c_str());
  bvh->Update();
  const std::string source = TemporaryFile("compact_source.h5");
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(bvh->GetOutput());
  writer->SetFileName(source.c_str());
  writer->SetChunkFrames(8);
  ASSERT_EQ(writer->Write(), 1);
  const std::string good = FileBytes(source);
  ASSERT_FALSE(good.empty());
  std::mt19937 random(2026);
  int failures = 0;
  for (int trial = 0; trial < 150; ++trial)
  {
    std::string bad = good;
    const int flips = 1 + static_cast<int>(random() % 16);
    for (int k = 0; k < flips; ++k)
    {
      bad[random() % bad.size()] = static_cast<char>(random() & 0xff);
    }
    const std::string path = WriteTemporaryFile("damaged_compact.h5", bad);
    vtkNew<vtkMocapHDF5Reader> reader;
    reader->SetFileName(path.c_str());
    ExpectVTKMessages expect;
    reader->Update();
    if (reader->GetErrorCode() != vtkErrorCode::NoError)
    {
      ++failures;
      EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
      EXPECT_NE(expect.Text().find(path), std::string::npos) << expect.Text();
    }
    else
    {
      EXPECT_EQ(vtkMocapTake::Validate(reader->GetOutput()), "");
    }
    ExpectNoHDF5ObjectOpen(path);
  }
  EXPECT_GT(failures, 0);
}

// What a 1.1 reader does not know is refused by name, not misread.
TEST(MocapHDF5Reader, UnknownDerivationOrEncodingIsRefused)
{
  vtkNew<vtkMocapBVHReader> bvh;
  bvh->SetFileName((std::string(MOCAP_HDF5_TEST_DATA) + "/cmu-01_01-30.bvh").c_str());
  bvh->Update();
  const std::string path = TemporaryFile("unknown_derivation.h5");
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(bvh->GetOutput());
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ASSERT_TRUE(SetStringAttribute(path, "/takes/take/points", "derived", "spline_of_markers"));
  Contains(ReadFails(path), "is derived by 'spline_of_markers', which this reader does not know");
  ASSERT_EQ(writer->Write(), 1);
  ASSERT_TRUE(
    SetStringAttribute(path, "/takes/take/field_data/BVH:Motion", "encoding", "zigzag"));
  Contains(ReadFails(path), "has encoding 'zigzag', which this reader does not know");
  // The channels the points are recomputed from are gone: said so, no crash.
  ASSERT_EQ(writer->Write(), 1);
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Ldelete(file, "/takes/take/field_data/BVH:Motion", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  Contains(ReadFails(path), "cannot recompute its points and orientations from the BVH channels");
}

namespace
{
// The frames 0, stride, 2 stride, ... of `array` (rowsPerFrame tuples per frame), by hand.
vtkSmartPointer<vtkAbstractArray> EveryKthFrame(
  vtkAbstractArray* array, vtkIdType frames, vtkIdType rowsPerFrame, vtkIdType stride)
{
  auto kept = vtkSmartPointer<vtkAbstractArray>::Take(array->NewInstance());
  kept->SetName(array->GetName());
  kept->SetNumberOfComponents(array->GetNumberOfComponents());
  for (int c = 0; c < array->GetNumberOfComponents(); ++c)
  {
    if (array->GetComponentName(c))
    {
      kept->SetComponentName(c, array->GetComponentName(c));
    }
  }
  for (vtkIdType f = 0; f < frames; f += stride)
  {
    for (vtkIdType r = 0; r < rowsPerFrame; ++r)
    {
      kept->InsertNextTuple(f * rowsPerFrame + r, array);
    }
  }
  return kept;
}

// Reads `path` whole and with FrameStride `stride`; the strided take must be the whole take's
// frames 0, stride, 2 stride, ..., array by array and byte for byte, at rate / stride.
void ExpectStridedRead(const std::string& path, int stride)
{
  SCOPED_TRACE(path + ", stride " + std::to_string(stride));
  vtkNew<vtkMocapHDF5Reader> whole, strided;
  whole->SetFileName(path.c_str());
  whole->Update();
  strided->SetFileName(path.c_str());
  strided->SetFrameStride(stride);
  strided->UpdateInformation();
  vtkPolyData* a = whole->GetOutput();
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(a);
  const vtkIdType joints = vtkMocapTake::GetNumberOfJoints(a);
  const vtkIdType kept = (frames + stride - 1) / stride;
  EXPECT_EQ(strided->GetOutputInformation(0)->Get(vtkMocapTake::NUMBER_OF_FRAMES()), kept);
  strided->Update();
  ASSERT_EQ(strided->GetErrorCode(), vtkErrorCode::NoError);
  vtkPolyData* b = strided->GetOutput();
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(b), kept);
  ASSERT_EQ(vtkMocapTake::GetNumberOfJoints(b), joints);
  EXPECT_EQ(vtkMocapTake::GetFrameRate(b), vtkMocapTake::GetFrameRate(a) / stride);
  EXPECT_EQ(vtkMocapTake::GetStartTime(b), vtkMocapTake::GetStartTime(a));
  EXPECT_EQ(CompareArrays(b->GetPoints()->GetData(),
              EveryKthFrame(a->GetPoints()->GetData(), frames, joints, stride)),
    "");
  ASSERT_EQ(b->GetPointData()->GetNumberOfArrays(), a->GetPointData()->GetNumberOfArrays());
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = a->GetPointData()->GetAbstractArray(i);
    EXPECT_EQ(CompareArrays(b->GetPointData()->GetAbstractArray(i),
                EveryKthFrame(array, frames, joints, stride)),
      "");
  }
  int perFrame = 0;
  ASSERT_EQ(b->GetFieldData()->GetNumberOfArrays(), a->GetFieldData()->GetNumberOfArrays());
  for (int i = 0; i < a->GetFieldData()->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = a->GetFieldData()->GetAbstractArray(i);
    const std::string name = array->GetName() ? array->GetName() : "";
    if (name == "FrameRate" || name == "BVH:FrameTime")
    {
      continue; // checked above / scaled
    }
    const bool frameArray = array->GetNumberOfTuples() == frames;
    perFrame += frameArray;
    EXPECT_EQ(CompareArrays(b->GetFieldData()->GetAbstractArray(i),
                frameArray ? EveryKthFrame(array, frames, 1, stride).Get() : array),
      "")
      << name;
  }
  EXPECT_GE(perFrame, 1); // BVH:Motion, or the hand-made take's per-frame int array
}
} // namespace

// FrameStride: every k-th frame, bit for bit, of a format 1.1 BVH take (decimal channels read
// in blocks across chunk boundaries, points and orientations recomputed for the kept frames)
// and of a take with arrays of every kind (bits, strings, several numeric types, NaNs).
TEST(MocapHDF5Reader, FrameStrideKeepsEveryKthFrame)
{
  vtkNew<vtkMocapBVHReader> bvh;
  bvh->SetFileName((std::string(MOCAP_HDF5_TEST_DATA) + "/cmu-01_01-30.bvh").c_str());
  bvh->Update();
  const std::string compact = TemporaryFile("stride_bvh.h5");
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(bvh->GetOutput());
  writer->SetFileName(compact.c_str());
  writer->SetChunkFrames(4);
  ASSERT_EQ(writer->Write(), 1);
  const std::string plain = WriteGoodFile("stride_extras.h5", 40, 3);
  for (int stride : { 1, 2, 3, 7, 29, 30, 31 })
  {
    ExpectStridedRead(compact, stride);
    ExpectStridedRead(plain, stride);
  }
  // The 30 frames at stride 4: frames 0, 4, ..., 28 at 30 Hz.
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(compact.c_str());
  reader->SetFrameStride(4);
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 8);
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetFrameRate(reader->GetOutput()), 30.0);
}

// FrameStride on a take large enough (points decimal-encoded, 10.7 MB of integers; orientations
// 14.2 MB) that the strided read inflates the writer's chunks itself, a block of 64 small
// chunks at a time on two threads (the last block partial), or one chunk at a time, skipping
// those without a kept frame, at long strides: every k-th frame, bit for bit, as from the
// whole read. A damaged chunk is still reported as such.
TEST(MocapHDF5Reader, FrameStrideOfALargeTakeInflatesItsChunksInBlocks)
{
  auto take = MakeTake(12011, 37, false, true, 9);
  vtkDataArray* points = take->GetPoints()->GetData();
  for (vtkIdType i = 0; i < points->GetNumberOfValues(); ++i)
  {
    // Short decimals, as from a text file: the writer stores them as integer deltas.
    // (The missing samples' NaN payloads cannot be: 0 here, Valid still says missing.)
    const double v = points->GetComponent(i / 3, i % 3);
    points->SetComponent(i / 3, i % 3, std::isfinite(v) ? std::round(v * 1e3) / 1e3 : 0.0);
  }
  const std::string path = TemporaryFile("stride_large.h5");
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  writer->SetFileName(path.c_str());
  writer->SetChunkFrames(64);
  ASSERT_EQ(writer->Write(), 1);
  {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    hid_t dataset = H5Dopen2(file, "/takes/take/points", H5P_DEFAULT);
    ASSERT_GE(dataset, 0);
    EXPECT_GT(H5Aexists(dataset, mocap::hdf5::schema::Encoding), 0) << "points not decimal";
    hid_t type = H5Dget_type(dataset);
    EXPECT_EQ(H5Tget_size(type), 8u); // 12011 x 37 x 3 int64 deltas: 10.7 MB, past 1 MiB
    H5Tclose(type);
    hid_t dcpl = H5Dget_create_plist(dataset); // undeflated, checksummed only
    EXPECT_EQ(H5Pget_nfilters(dcpl), 1);
    H5Pclose(dcpl);
    H5Dclose(dataset);
    H5Fclose(file);
  }
  for (int stride : { 7, 100 })
  {
    ExpectStridedRead(path, stride);
  }
  // Flip a byte in the middle of chunk 40 of the points: the strided read says which chunk.
  ASSERT_TRUE(FlipByteInChunk(path, "/takes/take/points", 40));
  ExpectVTKMessages expect;
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(path.c_str());
  reader->SetFrameStride(7);
  reader->Update();
  EXPECT_NE(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(expect.Text().find("chunk 40 fails its checksum"), std::string::npos) << expect.Text();
}
