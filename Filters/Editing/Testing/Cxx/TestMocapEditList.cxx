// The edit list on corpus takes: frame counts, times, events and analog samples after each
// action; seams; cut + paste identity; undo and redo bit for bit; C3D -> edit -> C3D keeping
// every parameter group; the history through HDF5; bad lists that change nothing.
#include "MocapEditKernels.h"
#include "MocapTakeArrays.h"
#include "MocapTakeSplice.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapC3DWriter.h"
#include "vtkMocapEditList.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapHDF5Writer.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

namespace
{
struct Loaded
{
  vtkSmartPointer<vtkPolyData> Take;
  vtkSmartPointer<vtkTable> Analog;
};

Loaded ReadC3D(const std::string& path)
{
  vtkNew<vtkMocapC3DReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  Loaded l;
  l.Take = vtkSmartPointer<vtkPolyData>::New();
  l.Take->ShallowCopy(r->GetOutput());
  l.Analog = vtkSmartPointer<vtkTable>::New();
  l.Analog->ShallowCopy(r->GetAnalogOutput());
  return l;
}

vtkSmartPointer<vtkPolyData> ReadBVH(const std::string& path)
{
  vtkNew<vtkMocapBVHReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  auto t = vtkSmartPointer<vtkPolyData>::New();
  t->ShallowCopy(r->GetOutput());
  return t;
}

std::vector<double> Events(vtkPolyData* take)
{
  std::vector<double> times;
  auto* t = vtkDataArray::SafeDownCast(take->GetFieldData()->GetAbstractArray("EventTimes"));
  for (vtkIdType i = 0; t && i < t->GetNumberOfTuples(); ++i)
  {
    times.push_back(t->GetTuple1(i));
  }
  return times;
}

// Bytes of frames [f0, f1) of a take's positions, orientations and Valid.
bool SameFrames(vtkPolyData* a, long long fa, vtkPolyData* b, long long fb, long long n)
{
  const int J = vtkMocapTake::GetNumberOfJoints(a);
  auto block = [&](vtkDataArray* x, vtkDataArray* y, int width, std::size_t size)
  {
    if (!x || !y)
    {
      return x == y;
    }
    const char* px = static_cast<const char*>(x->GetVoidPointer(0));
    const char* py = static_cast<const char*>(y->GetVoidPointer(0));
    return std::memcmp(px + fa * J * width * size, py + fb * J * width * size,
                       n * J * width * size) == 0;
  };
  return block(a->GetPoints()->GetData(), b->GetPoints()->GetData(), 3, 8) &&
    block(a->GetPointData()->GetArray("Orientation"), b->GetPointData()->GetArray("Orientation"), 4,
          8) &&
    block(a->GetPointData()->GetArray("Valid"), b->GetPointData()->GetArray("Valid"), 1, 1);
}

// Every sample array of two takes byte for byte, and the field data array by array.
void ExpectIdentical(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(a), vtkMocapTake::GetNumberOfFrames(b));
  EXPECT_TRUE(SameFrames(a, 0, b, 0, vtkMocapTake::GetNumberOfFrames(a)));
  ASSERT_EQ(a->GetFieldData()->GetNumberOfArrays(), b->GetFieldData()->GetNumberOfArrays());
  for (int i = 0; i < a->GetFieldData()->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetFieldData()->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetFieldData()->GetAbstractArray(x->GetName());
    ASSERT_TRUE(y) << x->GetName();
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << x->GetName();
    for (vtkIdType k = 0; k < x->GetNumberOfValues(); ++k)
    {
      ASSERT_EQ(x->GetVariantValue(k).ToString(), y->GetVariantValue(k).ToString())
        << x->GetName() << " value " << k;
    }
  }
}
} // namespace

TEST(MocapEditList, CutMovesEventsAndAnalogWithTheirFrames)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "c3d.org/sample_01/Eb015pi.c3d");
  Loaded in = ReadC3D(path);
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(in.Take), 450);
  ASSERT_EQ(Events(in.Take).size(), 3u); // RIC 2.72 s, RHS 5.40 s, RTO 7.32 s (MANIFEST)
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(in.Take, in.Analog));

  // Frames 100-199 (2.0 s to 4.0 s) go: RIC (frame 136) is dropped, the others move 2 s back.
  ASSERT_TRUE(list->Cut("100:200")) << list->GetLastError();
  vtkPolyData* cut = list->GetOutput();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(cut), 350);
  EXPECT_EQ(vtkMocapTake::GetStartTime(cut), 0.0);
  auto events = Events(cut);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NEAR(events[0], 3.40, 1e-5);
  EXPECT_NEAR(events[1], 5.32, 1e-5);
  ASSERT_EQ(list->GetNumberOfLastNotes(), 1);
  EXPECT_NE(list->GetLastNote(0).find("RIC at 2.72"), std::string::npos) << list->GetLastNote(0);
  auto* labels = vtkStringArray::SafeDownCast(cut->GetFieldData()->GetAbstractArray("EventLabels"));
  ASSERT_TRUE(labels);
  EXPECT_EQ(labels->GetValue(0), "RHS");
  // The header's events (C3D:HeaderEventTimes) moved the same way.
  auto* header =
    vtkDataArray::SafeDownCast(cut->GetFieldData()->GetAbstractArray("C3D:HeaderEventTimes"));
  ASSERT_TRUE(header);
  ASSERT_EQ(header->GetNumberOfTuples(), 2);
  EXPECT_NEAR(header->GetTuple1(1), 5.32, 1e-5);

  // Analog: 4 samples a frame; output frame 300 is input frame 400.
  vtkTable* analog = list->GetAnalogOutput();
  ASSERT_TRUE(analog);
  EXPECT_EQ(analog->GetNumberOfRows(), 350 * 4);
  for (int c = 1; c < 4; ++c)
  {
    EXPECT_EQ(analog->GetValue(300 * 4 + 2, c).ToDouble(),
              in.Analog->GetValue(400 * 4 + 2, c).ToDouble());
  }
  EXPECT_NEAR(analog->GetValue(300 * 4 + 2, 0).ToDouble(), 300 * 0.02 + 2 * 0.005, 1e-12);
  // The clipboard holds the 100 frames cut, with RIC, at their own times.
  vtkPolyData* clip = list->GetClipboard();
  ASSERT_TRUE(clip);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(clip), 100);
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(clip), 2.0);
  ASSERT_EQ(Events(clip).size(), 1u);
  EXPECT_NEAR(Events(clip)[0], 2.72, 1e-5);
  // The history says what was done.
  const auto history = mocap::edit::History(cut);
  ASSERT_EQ(history.size(), 1u);
  EXPECT_NE(history[0].find("remove frames 100:200"), std::string::npos) << history[0];

  // Trim to 1 s..6 s: frames 50 to 300 of the 350.
  ASSERT_TRUE(list->Trim("1s:6s")) << list->GetLastError();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(list->GetOutput()), 250);
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(list->GetOutput()), 1.0);
  EXPECT_EQ(list->GetAnalogOutput()->GetNumberOfRows(), 1000);
  events = Events(list->GetOutput());
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NEAR(events[0], 3.40, 1e-5); // times are the take's own: unchanged by a trim
}

TEST(MocapEditList, C3DEditedAndWrittenKeepsEveryParameterGroup)
{
  // Walk1 (Cortex) and Qualisys (QTM, first frame 705, POINT:LONG_FRAMES) edited, written and
  // read back: every parameter group and parameter, the new frame count (the reader warns when
  // a count disagrees with the data, which fails the test), the analog samples.
  for (const char* name : { "c3d.org/sample_00/Motion Analysis Corporation/Walk1.c3d",
                            "ezc3d-testFiles/Qualisys.c3d" })
  {
    MOCAP_CORPUS_FILE_OR_SKIP(path, name);
    Loaded in = ReadC3D(path);
    const vtkIdType F0 = vtkMocapTake::GetNumberOfFrames(in.Take);
    const vtkIdType S = in.Analog->GetNumberOfRows() / F0;
    vtkNew<vtkMocapEditList> list;
    ASSERT_TRUE(list->SetSource(in.Take, in.Analog));
    ASSERT_TRUE(list->ApplyActions("copy 10:40\ncut 100:120; paste 50; trim 5:140"))
      << list->GetLastError();
    const vtkIdType F = vtkMocapTake::GetNumberOfFrames(list->GetOutput());
    EXPECT_EQ(F, 135); // the cut's 20 frames replaced the copied 30 on the clipboard
    const std::string out = mocap::testing::TemporaryFile("edited.c3d");
    vtkNew<vtkMocapC3DWriter> w;
    w->SetFileName(out.c_str());
    w->SetInputData(list->GetOutput());
    w->SetAnalogData(list->GetAnalogOutput());
    ASSERT_EQ(w->Write(), 1);
    Loaded back = ReadC3D(out);
    ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(back.Take), F) << name;
    EXPECT_EQ(back.Analog->GetNumberOfRows(), F * S);
    EXPECT_NEAR(vtkMocapTake::GetStartTime(back.Take),
                vtkMocapTake::GetStartTime(in.Take) + 5 / vtkMocapTake::GetFrameRate(in.Take),
                1e-9);
    auto keys = [](vtkPolyData* t)
    {
      std::set<std::string> g;
      auto* e = vtkStringArray::SafeDownCast(t->GetFieldData()->GetAbstractArray("C3D:Entries"));
      for (vtkIdType i = 0; e && i < e->GetNumberOfValues(); ++i)
      {
        g.insert(e->GetValue(i));
      }
      return g;
    };
    const auto before = keys(in.Take), after = keys(back.Take);
    EXPECT_EQ(before.size(), after.size()) << name;
    for (const auto& key : before)
    {
      EXPECT_TRUE(after.count(key)) << name << ": " << key << " lost";
    }
    for (const char* param : { "C3D:POINT:FRAMES", "C3D:POINT:LONG_FRAMES" })
    {
      for (vtkPolyData* t : { list->GetOutput(), back.Take.GetPointer() })
      {
        auto* a = vtkDataArray::SafeDownCast(t->GetFieldData()->GetAbstractArray(param));
        if (a)
        {
          EXPECT_EQ(a->GetTuple1(0), F) << name << " " << param;
        }
      }
    }
    // Markers outside the blend windows are the file's, to float precision.
    mocap::TakeView a, b;
    std::string error;
    ASSERT_TRUE(a.Bind(list->GetOutput(), error) && b.Bind(back.Take, error)) << error;
    EXPECT_LT((a.Position(20, 0) - b.Position(20, 0)).norm(), 1e-3);
  }
}

TEST(MocapEditList, UndoAndRedoGiveBackEveryStateBitForBit)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  auto take = ReadBVH(path);
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(take));
  std::vector<vtkSmartPointer<vtkPolyData>> copies;
  auto keep = [&]
  {
    auto c = vtkSmartPointer<vtkPolyData>::New();
    c->DeepCopy(list->GetOutput());
    copies.push_back(c);
  };
  keep();
  for (const char* action :
       { "copy 100:300", "cut 1000:1400", "paste 500", "trim 2s:20s", "resample 60", "paste 0" })
  {
    ASSERT_TRUE(list->ApplyAction(action)) << action << ": " << list->GetLastError();
    keep();
  }
  EXPECT_EQ(list->GetNumberOfSteps(), 6);
  EXPECT_EQ(mocap::edit::History(list->GetOutput()).size(), 5u); // copy changes no take
  for (int k = 5; k >= 0; --k)
  {
    ASSERT_TRUE(list->Undo());
    ExpectIdentical(list->GetOutput(), copies[k]);
  }
  EXPECT_FALSE(list->Undo());
  EXPECT_EQ(list->GetOutput(), take.GetPointer());
  for (int k = 1; k <= 6; ++k)
  {
    ASSERT_TRUE(list->Redo());
    ExpectIdentical(list->GetOutput(), copies[k]);
  }
  EXPECT_FALSE(list->Redo());
  // Undo then a new edit drops what could have been redone.
  list->Undo();
  list->Undo();
  ASSERT_TRUE(list->Resample(30));
  EXPECT_EQ(list->GetNumberOfRedoSteps(), 0);
  EXPECT_EQ(list->ToText(), "copy 100:300\ncut 1000:1400\npaste 500\ntrim 2s:20s\nresample 30\n");
  // The source is untouched by all of it.
  auto fresh = ReadBVH(path);
  ExpectIdentical(take, fresh);
}

TEST(MocapEditList, CutThenPasteBackIsTheOriginalOutsideTheBlendWindows)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  auto take = ReadBVH(path);
  vtkNew<vtkMocapEditList> list;
  list->SetBlendFrames(6);
  list->AlignOff();
  ASSERT_TRUE(list->SetSource(take));
  ASSERT_TRUE(list->ApplyActions("cut 1000:1400; paste 1000")) << list->GetLastError();
  vtkPolyData* out = list->GetOutput();
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(out), 2752);
  EXPECT_TRUE(SameFrames(out, 0, take, 0, 994));
  EXPECT_TRUE(SameFrames(out, 1006, take, 1006, 1394 - 1006));
  EXPECT_TRUE(SameFrames(out, 1406, take, 1406, 2752 - 1406));
  EXPECT_FALSE(SameFrames(out, 994, take, 994, 12)); // the window was re-interpolated
  mocap::TakeView v;
  std::string error;
  ASSERT_TRUE(v.Bind(out, error));
  EXPECT_EQ(v.Valid(1000, 0), mocap::Filled);
  EXPECT_EQ(v.Valid(993, 0), mocap::Measured);
}

TEST(MocapEditList, SeamsJumpNoMoreThanTheTakeMovesInAFrame)
{
  // The measure: the largest frame-to-frame displacement of any joint. At a seam (the blend
  // window and one frame either side) it must not exceed the 99th percentile of that
  // displacement over the frames of the source take.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  auto take = ReadBVH(path);
  mocap::TakeView v;
  std::string error;
  ASSERT_TRUE(v.Bind(take, error));
  const auto typical = mocap::edit::Percentile(
    mocap::edit::FrameJumps(v.Positions().data(), v.Valid(), v.Frames(), v.Joints()), 99);
  ASSERT_GT(typical, 0.0);
  for (const char* actions : { "cut 600:900", "cut 1200:1260", "copy 300:700; paste 2000",
                               "copy 2400:2700; paste 150", "copy 0:500; append_self" })
  {
    vtkNew<vtkMocapEditList> list;
    list->SetBlendFrames(10);
    ASSERT_TRUE(list->SetSource(take));
    const std::string text = actions;
    if (text.find("append_self") != std::string::npos)
    {
      ASSERT_TRUE(list->Append(take, nullptr, "01_01.bvh")) << list->GetLastError();
    }
    else
    {
      ASSERT_TRUE(list->ApplyActions(actions)) << list->GetLastError();
    }
    mocap::TakeView o;
    ASSERT_TRUE(o.Bind(list->GetOutput(), error));
    const auto jumps =
      mocap::edit::FrameJumps(o.Positions().data(), o.Valid(), o.Frames(), o.Joints());
    ASSERT_GT(list->GetNumberOfLastSeams(), 0);
    for (int s = 0; s < list->GetNumberOfLastSeams(); ++s)
    {
      const long long seam = list->GetLastSeam(s);
      double worst = 0.0;
      for (long long f = std::max(1LL, seam - 11); f <= std::min(o.Frames() - 1, seam + 11); ++f)
      {
        worst = std::max(worst, jumps[f]);
      }
      EXPECT_LE(worst, typical) << actions << ": seam at frame " << seam << " jumps " << worst
                                << " against a 99th percentile of " << typical;
    }
  }
}

TEST(MocapEditList, ResampleKeepsCoincidingFramesAndTheDuration)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  auto take = ReadBVH(path);
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(take));
  ASSERT_TRUE(list->Resample(60));
  vtkPolyData* out = list->GetOutput();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(out), 1376); // 2751 / 2 = 1375.5 -> 1375 + 1
  EXPECT_EQ(vtkMocapTake::GetFrameRate(out), 60.0);
  for (long long g : { 0, 1, 700, 1375 })
  {
    EXPECT_TRUE(SameFrames(out, g, take, 2 * g, 1)) << g;
  }
  // Up to 240 Hz and back: the original frames again, bit for bit.
  ASSERT_TRUE(list->Resample(240));
  ASSERT_TRUE(list->Undo());
  ASSERT_TRUE(list->Undo());
  ASSERT_TRUE(list->Resample(240));
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(list->GetOutput()), 5503);
  ASSERT_TRUE(list->Resample(120));
  EXPECT_TRUE(SameFrames(list->GetOutput(), 0, take, 0, 2752));
}

TEST(MocapEditList, C3DResampleAnalogByItsOwnRate)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "c3d.org/sample_01/Eb015pi.c3d");
  Loaded in = ReadC3D(path);
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(in.Take, in.Analog));
  ASSERT_TRUE(list->Resample(100));
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(list->GetOutput()), 899);
  EXPECT_EQ(list->GetAnalogOutput()->GetNumberOfRows(), 899 * 4);
  EXPECT_EQ(vtkMocapTake::GetFieldDouble(list->GetOutput()->GetFieldData(), "AnalogRate", 0), 400);
  // Analog sample 2k at 400 Hz is sample k at 200 Hz.
  for (int k : { 0, 17, 901 })
  {
    EXPECT_EQ(list->GetAnalogOutput()->GetValue(2 * k, 3).ToDouble(),
              in.Analog->GetValue(k, 3).ToDouble());
  }
  EXPECT_EQ(Events(list->GetOutput()).size(), 3u);
}

TEST(MocapEditList, HistoryIsKeptInTheHDF5File)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "bvh-python/test_mocapbank.bvh");
  auto take = ReadBVH(path);
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(take));
  ASSERT_TRUE(list->ApplyActions("cut 10:50\ntrim 1s:10s\nresample 60")) << list->GetLastError();
  const auto history = mocap::edit::History(list->GetOutput());
  ASSERT_EQ(history.size(), 3u);
  const std::string file = mocap::testing::TemporaryFile("edited-history.h5");
  vtkNew<vtkMocapHDF5Writer> w;
  w->SetFileName(file.c_str());
  w->SetInputData(list->GetOutput());
  ASSERT_EQ(w->Write(), 1);
  mocap::testing::ReadTake<vtkMocapHDF5Reader> back(file);
  EXPECT_EQ(mocap::edit::History(back.Take), history);
  EXPECT_NE(history[2].find("resample"), std::string::npos);
}

TEST(MocapEditList, BadEditsSayWhyAndChangeNothing)
{
  MOCAP_CORPUS_FILE_OR_SKIP(bvh, "bvhio/example.bvh");
  MOCAP_CORPUS_FILE_OR_SKIP(other, "bvh-python/test_mocapbank.bvh");
  auto take = ReadBVH(bvh);
  auto different = ReadBVH(other);
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(take));
  struct Case
  {
    const char* Actions;
    const char* Says;
  };
  for (const Case& c :
       { Case{ "cut 1:5", "beyond the take's 2 frames" }, Case{ "copy 1:0", "reversed" },
         Case{ "splice 0:1", "unknown action 'splice'" }, Case{ "paste 1", "clipboard is empty" },
         Case{ "copy 0:1; paste 9", "outside" }, Case{ "cut 0:2", "no frames" },
         Case{ "resample -3", "not a frame rate" }, Case{ "trim 0:1 0:2", "takes a range" } })
  {
    EXPECT_FALSE(list->ApplyActions(c.Actions)) << c.Actions;
    EXPECT_NE(list->GetLastError().find(c.Says), std::string::npos)
      << c.Actions << ": " << list->GetLastError();
    EXPECT_EQ(list->GetNumberOfSteps(), 0) << c.Actions;
    EXPECT_EQ(list->GetOutput(), take.GetPointer());
  }
  EXPECT_FALSE(list->Append(different, nullptr, "test_mocapbank.bvh"));
  EXPECT_NE(list->GetLastError().find("different joints"), std::string::npos)
    << list->GetLastError();
  EXPECT_NE(list->GetLastError().find("only in the destination: LeftUpArm"), std::string::npos)
    << list->GetLastError();
  EXPECT_NE(list->GetLastError().find("only in the clip: Chest2"), std::string::npos)
    << list->GetLastError();
  EXPECT_EQ(list->GetNumberOfSteps(), 0);
}

TEST(MocapEditList, FillReinterpolatesTheRangeAndUndoes)
{
  MOCAP_CORPUS_FILE_OR_SKIP(bvh, "assimp-BVH/01_01.bvh");
  auto take = ReadBVH(bvh);
  vtkNew<vtkMocapEditList> list;
  ASSERT_TRUE(list->SetSource(take));
  ASSERT_TRUE(list->Fill("600:720")) << list->GetLastError();
  vtkPolyData* filled = list->GetOutput();
  const long long F = vtkMocapTake::GetNumberOfFrames(take);
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(filled), F);
  // Outside the range: the take's bytes; inside: every joint Valid 2 and moved.
  EXPECT_TRUE(SameFrames(take, 0, filled, 0, 600));
  EXPECT_TRUE(SameFrames(take, 720, filled, 720, F - 720));
  const int J = vtkMocapTake::GetNumberOfJoints(take);
  vtkDataArray* valid = filled->GetPointData()->GetArray("Valid");
  vtkIdType twos = 0;
  for (vtkIdType i = 0; i < valid->GetNumberOfTuples(); ++i)
  {
    twos += valid->GetTuple1(i) == 2 ? 1 : 0;
  }
  EXPECT_EQ(twos, 120 * J);
  double a[3], b[3];
  take->GetPoint(660 * J + 20, a); // a hand-side joint mid-range
  filled->GetPoint(660 * J + 20, b);
  EXPECT_GT(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 1e-6);
  EXPECT_EQ(list->GetStepText(0), "fill 600:720");
  EXPECT_NE(list->ToText().find("fill 600:720"), std::string::npos);
  ASSERT_TRUE(list->Undo());
  EXPECT_EQ(list->GetOutput(), take.GetPointer());
  EXPECT_FALSE(list->Fill("0:10"));
  EXPECT_NE(list->GetLastError().find("a frame before and after"), std::string::npos)
    << list->GetLastError();
}
