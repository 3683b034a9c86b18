// Angle plots: the series of an index, titles and units, export as PNG, SVG and PDF, and
// CMU 01_01's feature angles against a baseline.
#include "MocapTestImage.h"
#include "MocapTestSupport.h"
#include "vtkMocapAngleChart.h"
#include "vtkMocapChartExport.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkAxis.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#ifdef MOCAP_HAVE_BVH
#include "vtkMocapBVHReader.h"
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace
{
std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace

TEST(AngleChart, SeriesOfAnIndex)
{
  vtkNew<vtkImageData> index;
  index->SetDimensions(4, 2, 1);
  index->SetSpacing(0.5, 1, 1);
  index->SetOrigin(1.0, 0, 0);
  vtkNew<vtkDoubleArray> angle;
  angle->SetName("AngularVelocity");
  for (double v : std::initializer_list<double>{ 1.0, 2.0, std::nan(""), 4.0, -1.0, -2.0, -3.0, -4.0 })
  {
    angle->InsertNextValue(v);
  }
  index->GetPointData()->AddArray(angle);
  vtkNew<vtkStringArray> names;
  names->SetName("RowNames");
  names->InsertNextValue("RightKnee");
  names->InsertNextValue("LeftKnee");
  index->GetFieldData()->AddArray(names);
  vtkMocapTake::SetFieldString(index->GetFieldData(), "ValueArray", "AngularVelocity");
  vtkNew<vtkMocapAngleChart> chart;
  ASSERT_TRUE(chart->SetIndex(index));
  vtkTable* table = chart->GetSeriesTable();
  ASSERT_EQ(table->GetNumberOfColumns(), 3);
  EXPECT_STREQ(table->GetColumnName(2), "LeftKnee");
  EXPECT_DOUBLE_EQ(table->GetValue(3, 0).ToDouble(), 2.5);
  EXPECT_DOUBLE_EQ(table->GetValue(1, 2).ToDouble(), -2.0);
  EXPECT_EQ(std::string(chart->GetAxis(vtkAxis::LEFT)->GetTitle()),
    "angular velocity (\xC2\xB0/s)");
  EXPECT_EQ(std::string(chart->GetAxis(vtkAxis::BOTTOM)->GetTitle()), "time (s)");
  // Two lines and the marks.
  EXPECT_EQ(chart->GetNumberOfPlots(), 3);
}

TEST(AngleChart, EventsFromTheTake)
{
  vtkNew<vtkFieldData> fd;
  vtkNew<vtkDoubleArray> times;
  times->SetName("EventTimes");
  times->InsertNextValue(2.72);
  times->InsertNextValue(5.40);
  fd->AddArray(times);
  vtkNew<vtkStringArray> labels;
  labels->SetName("EventLabels");
  labels->InsertNextValue("RIC");
  labels->InsertNextValue("RHS");
  fd->AddArray(labels);
  vtkNew<vtkMocapTimeMarks> marks;
  marks->SetEventsFromTake(fd);
  EXPECT_EQ(marks->GetNumberOfEvents(), 2);
  double bounds[4];
  marks->GetBounds(bounds);
  EXPECT_GT(bounds[0], bounds[1]); // no bounds: never widens the axes
}

TEST(ChartExport, PNGSVGAndPDF)
{
  MOCAP_DISPLAY_OR_SKIP();
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> t, y;
  t->SetName("Time");
  y->SetName("RightElbow");
  for (int i = 0; i <= 100; ++i)
  {
    t->InsertNextValue(0.01 * i);
    y->InsertNextValue(45.0 * std::sin(6.283 * 0.01 * i));
  }
  table->AddColumn(t);
  table->AddColumn(y);
  vtkNew<vtkMocapAngleChart> chart;
  ASSERT_TRUE(chart->SetSeries(table, "Angle"));
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(500, 300);
  view->GetScene()->AddItem(chart);
  for (const char* ext : { "png", "svg", "pdf" })
  {
    const std::string path = mocap::testing::TemporaryFile(std::string("chart.") + ext);
    EXPECT_EQ(vtkMocapChartExport::Write(view->GetRenderWindow(), path), "") << ext;
    const std::string bytes = Slurp(path);
    ASSERT_GT(bytes.size(), 200u) << ext;
    if (std::string(ext) == "svg")
    {
      EXPECT_NE(bytes.find("<svg"), std::string::npos);
      EXPECT_NE(bytes.find("time (s)"), std::string::npos);
    }
    if (std::string(ext) == "pdf")
    {
      EXPECT_EQ(bytes.rfind("%PDF", 0), 0u);
    }
    if (std::string(ext) == "png")
    {
      EXPECT_EQ(bytes.substr(1, 3), "PNG");
    }
  }
  EXPECT_NE(vtkMocapChartExport::Write(view->GetRenderWindow(), "x.tiff").find("unknown"),
    std::string::npos);
  EXPECT_NE(vtkMocapChartExport::Write(view->GetRenderWindow(), "/no/such/dir/x.png"), "");
}

#ifdef MOCAP_HAVE_BVH
TEST(AngleChart, CMU0101AgainstTheBaseline)
{
  MOCAP_DISPLAY_OR_SKIP();
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputConnection(reader->GetOutputPort());
  index->SetRows("RightKnee,LeftKnee,Waist");
  index->Update();
  vtkNew<vtkMocapAngleChart> chart;
  ASSERT_TRUE(chart->SetIndex(index->GetOutput()));
  chart->GetMarks()->AddEvent(10.0, "turn", "");
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(800, 300);
  view->GetScene()->AddItem(chart);
  auto image = mocap::testing::Capture(view->GetRenderWindow());
  const double error = mocap::testing::CompareWithBaseline(
    image, MOCAP_BASELINE_DIR "/AngleChart_0101_legs.png", "AngleChart_0101_legs");
  EXPECT_GE(error, 0.0) << "baseline missing or of another size";
  EXPECT_LT(error, 10.0);
}
#endif
