// vtkMocapTakeReader through a small format made for the test ("frames joints rate start" on
// the first line, then one line of joints x 3 numbers per frame): information without reading
// the samples, one read per unchanged file, refusal of what is not a regular file, error codes,
// unit conversion.
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapTake.h"
#include "vtkMocapTakeReader.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

class vtkTestLinesReader : public vtkMocapTakeReader
{
public:
  static vtkTestLinesReader* New();
  vtkTypeMacro(vtkTestLinesReader, vtkMocapTakeReader);

  int HeaderReads = 0;
  int DataReads = 0;
  bool HeaderOnly = true;   // false: use the base's ReadInformation (a whole read)
  bool ThrowBadAlloc = false;

protected:
  vtkTestLinesReader() = default;

  bool ReadHeader(const std::string& fileName, TakeInformation& information)
  {
    std::ifstream in(fileName);
    if (!(in >> information.Frames >> information.Joints >> information.FrameRate >>
          information.StartTime))
    {
      return this->Fail(vtkErrorCode::FileFormatError, "line 1: not 'frames joints rate start'");
    }
    return true;
  }

  bool ReadInformation(const std::string& fileName, TakeInformation& information) override
  {
    if (!this->HeaderOnly)
    {
      return this->Superclass::ReadInformation(fileName, information);
    }
    ++this->HeaderReads;
    return this->ReadHeader(fileName, information);
  }

  bool ReadData(const std::string& fileName, vtkPolyData* take,
    const std::vector<vtkDataObject*>& outputs) override
  {
    ++this->DataReads;
    EXPECT_EQ(outputs.size(), 1u);
    EXPECT_EQ(outputs[0], take);
    if (this->ThrowBadAlloc)
    {
      throw std::bad_alloc();
    }
    TakeInformation h;
    if (!this->ReadHeader(fileName, h))
    {
      return false;
    }
    std::ifstream in(fileName);
    std::string first;
    std::getline(in, first);
    vtkMocapTake::Initialize(take, h.Frames, h.Joints, false);
    for (vtkIdType i = 0; i < h.Frames * h.Joints; ++i)
    {
      double p[3];
      if (!(in >> p[0] >> p[1] >> p[2]))
      {
        return this->Fail(vtkErrorCode::PrematureEndOfFileError, "too few samples");
      }
      take->GetPoints()->SetPoint(i, p);
    }
    vtkMocapTake::SetFrameRate(take, h.FrameRate);
    vtkMocapTake::SetStartTime(take, h.StartTime);
    vtkMocapTake::SetUnits(take, "mm");
    return true;
  }

private:
  vtkTestLinesReader(const vtkTestLinesReader&) = delete;
  void operator=(const vtkTestLinesReader&) = delete;
};
vtkStandardNewMacro(vtkTestLinesReader);

namespace
{
const char* const TwoFrames = "2 1 50 0.5\n1 2 3\n4 5 6\n";

void Touch(const std::string& path)
{
  std::filesystem::last_write_time(
    path, std::filesystem::last_write_time(path) + std::chrono::seconds(2));
}
} // namespace

TEST(TakeReader, InformationWithoutReadingTheSamples)
{
  const std::string path = mocap::testing::WriteTemporaryFile("lines.txt", TwoFrames);
  vtkNew<vtkTestLinesReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->HeaderReads, 1);
  EXPECT_EQ(reader->DataReads, 0);
  vtkIdType frames = 0;
  int joints = 0;
  double rate = 0.0, start = 0.0;
  ASSERT_TRUE(vtkMocapTake::GetTakeInformation(
    reader->GetOutputInformation(0), frames, joints, rate, start));
  EXPECT_EQ(frames, 2);
  EXPECT_EQ(joints, 1);
  EXPECT_DOUBLE_EQ(rate, 50.0);
  EXPECT_DOUBLE_EQ(start, 0.5);
  // A whole-take output is time-independent: no TIME_STEPS.
  EXPECT_FALSE(
    reader->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));

  reader->Update();
  EXPECT_EQ(reader->DataReads, 1);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);
}

TEST(TakeReader, ReadsAnUnchangedFileOnce)
{
  const std::string path = mocap::testing::WriteTemporaryFile("once.txt", TwoFrames);
  vtkNew<vtkTestLinesReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->DataReads, 1);
  // The pipeline runs again; the file and the settings have not changed, so the take is
  // handed out again, not read.
  reader->Modified();
  reader->Update();
  EXPECT_EQ(reader->HeaderReads, 1);
  EXPECT_EQ(reader->DataReads, 1);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);

  // same size, later time: read again
  mocap::testing::WriteTemporaryFile("once.txt", "2 1 50 0.5\n7 8 9\n4 5 6\n");
  Touch(path);
  reader->Modified();
  reader->Update();
  EXPECT_EQ(reader->DataReads, 2);
  double p[3];
  reader->GetOutput()->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 7.0);

  // a setting changes: read again
  reader->SetOutputUnits("m");
  reader->Update();
  EXPECT_EQ(reader->DataReads, 3);
}

TEST(TakeReader, DefaultInformationReadsTheTakeOnce)
{
  const std::string path = mocap::testing::WriteTemporaryFile("whole.txt", TwoFrames);
  vtkNew<vtkTestLinesReader> reader;
  reader->HeaderOnly = false;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->DataReads, 1);
  EXPECT_EQ(reader->GetOutputInformation(0)->Get(vtkMocapTake::NUMBER_OF_FRAMES()), 2);
  reader->Update(); // uses what RequestInformation read
  EXPECT_EQ(reader->DataReads, 1);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);
}

TEST(TakeReader, ConvertsUnits)
{
  const std::string path = mocap::testing::WriteTemporaryFile("units.txt", TwoFrames);
  vtkNew<vtkTestLinesReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetOutputUnits("cm");
  reader->Update();
  double p[3];
  reader->GetOutput()->GetPoint(1, p);
  EXPECT_DOUBLE_EQ(p[0], 0.4);
  EXPECT_EQ(vtkMocapTake::GetUnits(reader->GetOutput()), "cm");
}

TEST(TakeReader, RefusesWhatIsNotARegularFile)
{
  using mocap::testing::ExpectRejected;
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(
              mocap::testing::TemporaryFile("no-such.txt"), "no such file").Code,
    vtkErrorCode::FileNotFoundError);
  const std::string dir = mocap::testing::TemporaryFile("reader-dir");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(dir, "is a directory").Code,
    vtkErrorCode::CannotOpenFileError);
  // A named pipe with no writer: opening it would block for ever.
  const std::string fifo = mocap::testing::TemporaryFile("reader.fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(fifo, "not a regular file").Code,
    vtkErrorCode::CannotOpenFileError);
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(
              mocap::testing::WriteTemporaryFile("empty.txt", ""), "is empty").Code,
    vtkErrorCode::PrematureEndOfFileError);
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(
              mocap::testing::WriteTemporaryFile("bad.txt", "two frames\n"), "line 1").Code,
    vtkErrorCode::FileFormatError);
}

TEST(TakeReader, ErrorCodes)
{
  using mocap::testing::ExpectRejected;
  const std::string path = mocap::testing::WriteTemporaryFile("codes.txt", TwoFrames);
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(path, "not enough memory",
              [](vtkTestLinesReader* r) { r->ThrowBadAlloc = true; }).Code,
    vtkMocapTakeReader::OutOfMemoryError);
  EXPECT_EQ(ExpectRejected<vtkTestLinesReader>(path, "unknown OutputUnits 'Mm'",
                                               [](vtkTestLinesReader* r)
                                               { r->SetOutputUnits("Mm"); })
              .Code,
            vtkMocapTakeReader::UnitsError);
  EXPECT_STREQ(vtkMocapTakeReader::GetErrorCodeName(vtkMocapTakeReader::OutOfMemoryError),
    "OutOfMemoryError");
  EXPECT_STREQ(vtkMocapTakeReader::GetErrorCodeName(vtkErrorCode::FileFormatError),
    "FileFormatError");

  // After a failure the reader reads again, and succeeds, once the file is good.
  vtkNew<vtkTestLinesReader> reader;
  {
    mocap::testing::ExpectVTKMessages quiet;
    reader->SetFileName(mocap::testing::TemporaryFile("late.txt").c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::FileNotFoundError);
  }
  mocap::testing::WriteTemporaryFile("late.txt", TwoFrames);
  reader->Modified();
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);
}

TEST(TakeReader, MessagesEscapeDamagedText)
{
  // A file name with a terminal escape and a Latin-1 byte: the message shows them as \xNN.
  const std::string path =
    mocap::testing::TemporaryFile(std::string("bad\x1b[2Jname\xe9.txt"));
  mocap::testing::ExpectVTKMessages expect;
  vtkNew<vtkTestLinesReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(expect.Text().find('\x1b'), std::string::npos) << expect.Text();
  EXPECT_NE(expect.Text().find("bad\\x1B[2Jname\\xE9.txt: no such file"), std::string::npos)
    << expect.Text();
}
