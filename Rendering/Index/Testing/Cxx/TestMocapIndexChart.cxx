// The index-strip view: binning, row order, colour scale, and CMU 01_01 against a baseline.
#include "MocapTestImage.h"
#include "MocapTestSupport.h"
#include "vtkMocapIndexChart.h"
#include "vtkMocapIndexDerivative.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapStripPlot.h"
#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkColorLegend.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#ifdef MOCAP_HAVE_BVH
#include "vtkMocapBVHReader.h"
#endif

#include <gtest/gtest.h>

namespace
{
// Two rows of 10 frames at 10 Hz from t = 2 s: row 0 (RightHand) all +90 (red), row 1
// (LeftHand) all -90 (green) except frame 3, +45.
vtkSmartPointer<vtkImageData> TinyIndex()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(10, 2, 1);
  image->SetSpacing(0.1, 1, 1);
  image->SetOrigin(2.0, 0, 0);
  vtkNew<vtkDoubleArray> angle;
  angle->SetName("Angle");
  vtkNew<vtkUnsignedCharArray> colour;
  colour->SetName("Colour");
  colour->SetNumberOfComponents(3);
  for (int r = 0; r < 2; ++r)
  {
    for (int f = 0; f < 10; ++f)
    {
      const double a = r == 0 ? 90.0 : (f == 3 ? 45.0 : -90.0);
      angle->InsertNextValue(a);
      const unsigned char red[3] = { 255, 0, 0 }, green[3] = { 0, 255, 0 },
                          orange[3] = { 255, 128, 0 };
      colour->InsertNextTypedTuple(r == 0 ? red : (f == 3 ? orange : green));
    }
  }
  image->GetPointData()->AddArray(angle);
  image->GetPointData()->SetScalars(colour);
  vtkNew<vtkStringArray> names;
  names->SetName("RowNames");
  names->InsertNextValue("RightHand");
  names->InsertNextValue("LeftHand");
  image->GetFieldData()->AddArray(names);
  vtkMocapTake::SetFieldString(image->GetFieldData(), "ValueArray", "Angle");
  return image;
}
} // namespace

TEST(IndexChart, StripRowsTimeSpanAndScale)
{
  vtkNew<vtkMocapIndexChart> chart;
  ASSERT_TRUE(chart->SetIndex(TinyIndex()));
  vtkImageData* strip = chart->GetStrip()->GetImage();
  int dims[3];
  strip->GetDimensions(dims);
  EXPECT_EQ(dims[0], 10);
  EXPECT_EQ(dims[1], 2);
  // Row 0 (RightHand, red) is the top row of the picture: image y = 1.
  auto* top = static_cast<unsigned char*>(strip->GetScalarPointer(0, 1, 0));
  EXPECT_EQ(top[0], 255);
  EXPECT_EQ(top[1], 0);
  auto* bottom = static_cast<unsigned char*>(strip->GetScalarPointer(0, 0, 0));
  EXPECT_EQ(bottom[1], 255);
  EXPECT_EQ(bottom[0], 0);
  EXPECT_DOUBLE_EQ(chart->GetStartTime(), 2.0);
  EXPECT_DOUBLE_EQ(chart->GetEndTime(), 3.0);
  EXPECT_DOUBLE_EQ(chart->GetColourScale(), 90.0);
  EXPECT_EQ(chart->GetValueTitle(), "angle (\xC2\xB0)");
}

TEST(IndexChart, BinningKeepsTheLargestMagnitude)
{
  vtkNew<vtkMocapIndexChart> chart;
  chart->SetTargetWidth(5); // two frames a column
  ASSERT_TRUE(chart->SetIndex(TinyIndex()));
  int dims[3];
  chart->GetStrip()->GetImage()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 5);
  // Column 1 holds frames 2 and 3 of LeftHand: -90 (green) beats +45 (orange).
  auto* p = static_cast<unsigned char*>(chart->GetStrip()->GetImage()->GetScalarPointer(1, 0, 0));
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], 255);
}

TEST(IndexChart, PhysicalDerivativeUsesItsColourScale)
{
  auto index = TinyIndex();
  vtkMocapTake::SetFieldDouble(index->GetFieldData(), "FrameRate", 10.0);
  vtkNew<vtkMocapIndexDerivative> velocity;
  velocity->SetInputData(index);
  velocity->SetModeToPhysical();
  velocity->SetVelocityScale(250.0);
  velocity->Update();
  vtkNew<vtkMocapIndexChart> chart;
  ASSERT_TRUE(chart->SetIndex(velocity->GetOutput()));
  EXPECT_DOUBLE_EQ(chart->GetColourScale(), 250.0);
  EXPECT_EQ(chart->GetValueTitle(), "angular velocity (\xC2\xB0/s)");
}

TEST(IndexChart, NotAnIndex)
{
  vtkNew<vtkImageData> empty;
  vtkNew<vtkMocapIndexChart> chart;
  mocap::testing::ExpectVTKMessages messages;
  EXPECT_FALSE(chart->SetIndex(empty));
  EXPECT_NE(messages.Text().find("not a motion index"), std::string::npos);
}

#ifdef MOCAP_HAVE_BVH
TEST(IndexChart, CMU0101AgainstTheBaseline)
{
  MOCAP_DISPLAY_OR_SKIP();
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputConnection(reader->GetOutputPort());
  index->Update();
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(900, 300);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkMocapIndexChart> chart;
  chart->SetTargetWidth(700);
  ASSERT_TRUE(chart->SetIndex(index->GetOutput()));
  chart->GetMarks()->SetCursorTime(10.0);
  const double selection[2] = { 12.0, 15.0 };
  chart->GetMarks()->SetSelectionRange(selection);
  chart->LayOut(110, 50, 700, 220);
  view->GetScene()->AddItem(chart);
  auto image = mocap::testing::Capture(view->GetRenderWindow());
  const double error = mocap::testing::CompareWithBaseline(
    image, MOCAP_BASELINE_DIR "/IndexChart_0101.png", "IndexChart_0101");
  EXPECT_GE(error, 0.0) << "baseline missing or of another size";
  EXPECT_LT(error, 10.0);
  // The cursor moved by 5 s is another picture.
  chart->GetMarks()->SetCursorTime(15.0);
  chart->GetMarks()->SetSelectionRange(0.0, 0.0);
  const double moved = mocap::testing::CompareWithBaseline(mocap::testing::Capture(view->GetRenderWindow()),
    MOCAP_BASELINE_DIR "/IndexChart_0101.png", "IndexChart_0101_moved");
  EXPECT_GT(moved, 10.0);
}
#endif
