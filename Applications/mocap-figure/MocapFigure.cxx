#include "MocapFigure.h"

#include "MocapTakeArrays.h"
#include "MocapTakeView.h"

#include "vtkMocapAngleChart.h"
#include "vtkMocapBodyJoints.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapIndexChart.h"
#include "vtkMocapIndexDerivative.h"
#include "vtkMocapKeyFrames.h"
#include "vtkMocapKeyPoseView.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkAxis.h"
#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkChartLegend.h"
#include "vtkColorLegend.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMocapStripPlot.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPointData.h"
#include "vtkPlot.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mocap
{
namespace figure
{
const std::vector<std::string>& PartNames()
{
  static const std::vector<std::string> names = { "index", "velocity", "acceleration", "poses",
    "angles" };
  return names;
}

struct Figure::Internals
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> ChartRenderer;
  vtkNew<vtkContextActor> ChartActor;
  std::vector<vtkSmartPointer<vtkMocapIndexChart>> Strips;
  vtkSmartPointer<vtkMocapAngleChart> Angles;
  vtkSmartPointer<vtkMocapKeyPoseView> Poses;
  vtkSmartPointer<vtkImageData> Index;
  std::vector<vtkSmartPointer<vtkObject>> Keep;
  std::vector<std::string> Notes;
};

Figure::Figure(vtkRenderWindow* window)
  : Impl(new Internals)
{
  Internals& in = *this->Impl;
  in.Window = window;
  if (!in.Window)
  {
    in.Window = vtkSmartPointer<vtkRenderWindow>::New();
  }
  in.Window->SetOffScreenRendering(1);
  in.Window->SetMultiSamples(0);
  in.ChartRenderer->SetBackground(1, 1, 1);
  in.ChartRenderer->AddActor(in.ChartActor);
  in.ChartActor->GetScene()->SetRenderer(in.ChartRenderer);
  in.Window->AddRenderer(in.ChartRenderer);
}

Figure::~Figure()
{
  Internals& in = *this->Impl;
  if (in.Poses)
  {
    in.Poses->Clear();
  }
  in.Window->RemoveRenderer(in.ChartRenderer);
}

vtkRenderWindow* Figure::Window()
{
  return this->Impl->Window;
}

const std::vector<std::string>& Figure::Notes() const
{
  return this->Impl->Notes;
}

vtkImageData* Figure::Index()
{
  return this->Impl->Index;
}

void Figure::SetCursor(double t)
{
  Internals& in = *this->Impl;
  for (auto& strip : in.Strips)
  {
    strip->GetMarks()->SetCursorTime(t);
  }
  if (in.Angles)
  {
    in.Angles->GetMarks()->SetCursorTime(t);
  }
}

namespace
{
void StyleAxes(vtkChartXY* chart, double s)
{
  for (int a : { vtkAxis::LEFT, vtkAxis::BOTTOM })
  {
    vtkAxis* axis = chart->GetAxis(a);
    axis->GetLabelProperties()->SetFontSize(static_cast<int>(std::lround(12 * s)));
    axis->GetTitleProperties()->SetFontSize(static_cast<int>(std::lround(13 * s)));
    axis->GetLabelProperties()->SetColor(0.1, 0.1, 0.1);
    axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
    axis->GetTitleProperties()->BoldOff();
  }
  chart->GetTitleProperties()->SetFontSize(static_cast<int>(std::lround(13 * s)));
  chart->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  chart->GetTitleProperties()->BoldOn();
}

vtkSmartPointer<vtkTextActor> Text(const std::string& s, double size, const double rgb[3])
{
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->SetInput(s.c_str());
  text->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(size)));
  text->GetTextProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  return text;
}
} // namespace

std::string BridgeMissingJoints(vtkPolyData* joints)
{
  mocap::TakeView view;
  std::string error;
  auto* parents =
    vtkIntArray::SafeDownCast(joints->GetFieldData()->GetAbstractArray("JointParents"));
  if (!parents || !view.Bind(joints, error))
  {
    return "";
  }
  const int n = view.Joints();
  std::vector<bool> never(n, true);
  for (vtkIdType f = 0; f < view.Frames(); ++f)
  {
    for (int j = 0; j < n; ++j)
    {
      never[j] = never[j] && view.Valid(f, j) == mocap::Missing;
    }
  }
  vtkNew<vtkIntArray> bridged;
  bridged->DeepCopy(parents);
  std::string names;
  for (int j = 0; j < n && j < bridged->GetNumberOfValues(); ++j)
  {
    int p = bridged->GetValue(j);
    if (never[j] || p < 0 || p >= n || !never[p])
    {
      continue;
    }
    while (p >= 0 && p < n && never[p])
    {
      names += (names.empty() ? "" : ", ") + vtkMocapTake::GetJointName(joints, p);
      p = parents->GetValue(p);
    }
    bridged->SetValue(j, p >= 0 && p < n ? p : -1);
  }
  if (names.empty())
  {
    return "";
  }
  bridged->SetName("JointParents");
  joints->GetFieldData()->AddArray(bridged);
  vtkNew<vtkStringArray> list; // for the figure's key
  list->SetName("BridgedJoints");
  list->InsertNextValue(names);
  joints->GetFieldData()->AddArray(list);
  return "not in the marker set: " + names + " (a straight bone is drawn across)";
}

vtkSmartPointer<vtkPolyData> SkeletonTake(
  vtkPolyData* take, const std::string& bodyMapFile, std::string& note)
{
  note.clear();
  auto* parents =
    vtkIntArray::SafeDownCast(take->GetFieldData()->GetAbstractArray("JointParents"));
  for (vtkIdType j = 0; parents && j < parents->GetNumberOfValues(); ++j)
  {
    if (parents->GetValue(j) >= 0)
    {
      return take;
    }
  }
  vtkNew<vtkMocapBodyMap> map;
  if (!bodyMapFile.empty() && !map->ReadJSONFile(bodyMapFile.c_str()))
  {
    return take;
  }
  vtkNew<vtkMocapBodyJoints> body;
  body->SetInputData(take);
  body->SetBodyMap(map);
  // No map fits: expected for many marker sets, and the index already says which rows miss.
  vtkNew<vtkCallbackCommand> quiet;
  quiet->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  body->AddObserver(vtkCommand::ErrorEvent, quiet);
  body->AddObserver(vtkCommand::WarningEvent, quiet);
  body->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  if (!body->GetExecutive()->Update() || body->GetOutput()->GetNumberOfPoints() == 0)
  {
    return take;
  }
  // Valid 2 there means "computed from the markers" (every joint centre), not a filled gap:
  // drawn as measured, so the magenta of filled samples keeps its meaning.
  auto joints = vtkSmartPointer<vtkPolyData>::New();
  joints->ShallowCopy(body->GetOutput());
  if (vtkDataArray* valid = joints->GetPointData()->GetArray("Valid"))
  {
    vtkSmartPointer<vtkDataArray> shown;
    shown.TakeReference(valid->NewInstance());
    shown->DeepCopy(valid);
    for (vtkIdType i = 0; i < shown->GetNumberOfTuples(); ++i)
    {
      if (shown->GetTuple1(i) == 2)
      {
        shown->SetTuple1(i, 1);
      }
    }
    joints->GetPointData()->RemoveArray("Valid");
    joints->GetPointData()->SetScalars(shown);
  }
  auto* name =
    vtkStringArray::SafeDownCast(joints->GetFieldData()->GetAbstractArray("BodyMap"));
  note = std::string("poses: the body model's joints and bones (") +
    (name && name->GetNumberOfValues() > 0 ? name->GetValue(0) + " map" : "body map") +
    "), not the markers";
  const std::string bridged = BridgeMissingJoints(joints);
  if (!bridged.empty())
  {
    note += "; " + bridged;
  }
  return joints;
}

std::string Figure::Build(vtkPolyData* take, const std::string& title, const Options& options)
{
  Internals& in = *this->Impl;
  const std::string problem = vtkMocapTake::Validate(take);
  if (!problem.empty())
  {
    return problem;
  }
  if (vtkMocapTake::GetNumberOfFrames(take) < 1)
  {
    return "the take has no frames";
  }
  // One time base for the whole figure: the strips and the plot are on the take's rate grid
  // (frame / rate), so the poses must be too. A take whose rows keep times of their own off
  // that grid (OpenSim's std_walking2_markers.trc: every 10th row of a 250 Hz take, times 0 to
  // 4.992 s, DataRate still 250) is drawn on the grid, and the figure says so.
  std::string titled = title;
  vtkSmartPointer<vtkPolyData> onGrid = take;
  if (auto* own = vtkDataArray::SafeDownCast(
        take->GetFieldData()->GetAbstractArray(mocap::arrays::FrameTimes)))
  {
    const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
    const double rate = vtkMocapTake::GetFrameRate(take);
    const double start = vtkMocapTake::GetStartTime(take);
    bool off = false;
    for (vtkIdType f = 0; rate > 0 && f < frames && f < own->GetNumberOfTuples(); ++f)
    {
      off = off || !(std::abs(own->GetComponent(f, 0) - (start + f / rate)) <= 0.5 / rate);
    }
    if (off)
    {
      onGrid = vtkSmartPointer<vtkPolyData>::New();
      onGrid->ShallowCopy(take);
      onGrid->GetFieldData()->RemoveArray(mocap::arrays::FrameTimes);
      char text[256];
      std::snprintf(text, sizeof(text),
        "times are frame / %g Hz: the file's own frame times (%g to %g s) are off that grid",
        rate, own->GetComponent(0, 0), own->GetComponent(own->GetNumberOfTuples() - 1, 0));
      in.Notes.push_back(text);
      titled += std::string("   (") + text + ")";
    }
  }
  take = onGrid;
  const double s = options.Dpi / 96.0;
  const int W = options.Width, H = options.Height;
  in.Window->SetSize(W, H);
  auto wants = [&](const char* part) {
    return std::find(options.Parts.begin(), options.Parts.end(), part) != options.Parts.end();
  };

  // The motion index and its derivatives, when a body map casts the take's joints.
  vtkNew<vtkMocapBodyMap> map;
  if (!options.BodyMapFile.empty() && !map->ReadJSONFile(options.BodyMapFile.c_str()))
  {
    return "cannot read the body map " + options.BodyMapFile;
  }
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->SetBodyMap(map);
  index->SetRows(options.Rows.c_str());
  index->SetPlaneNormal(options.PlaneNormal);
  const bool needIndex = wants("index") || wants("velocity") || wants("acceleration") ||
    wants("angles") || (wants("poses") && options.PoseTimes.empty());
  if (needIndex)
  {
    index->Update();
    if (index->GetOutput()->GetNumberOfPoints() > 0)
    {
      in.Index = index->GetOutput();
    }
    else
    {
      in.Notes.push_back("no motion index: no body map matches the take's joints (give one "
                         "with --body-map); the strips and the angle plot are left out");
    }
  }
  vtkNew<vtkMocapIndexDerivative> velocity, acceleration;
  velocity->SetModeToPhysical();
  acceleration->SetModeToPhysical();
  if (in.Index)
  {
    velocity->SetInputData(in.Index);
    acceleration->SetInputConnection(velocity->GetOutputPort());
  }

  struct Part
  {
    std::string Name;
    double Weight;
    bool Chart;
  };
  std::vector<Part> parts;
  for (const std::string& name : options.Parts)
  {
    const bool chart = name != "poses";
    if (chart && !in.Index)
    {
      continue;
    }
    if (name == "poses" && options.ChartsOnly)
    {
      continue;
    }
    const double weight = name == "poses" ? 2.1 : (name == "angles" ? 1.7 : 1.2);
    parts.push_back({ name, weight, chart });
  }
  if (parts.empty())
  {
    return in.Notes.empty() ? "nothing to draw" : in.Notes.front();
  }

  const double titleBand = 44 * s, left = 125 * s, right = 175 * s;
  const double above = 24 * s, below = 44 * s;
  double overhead = titleBand + 8 * s, weights = 0;
  for (const Part& p : parts)
  {
    overhead += p.Chart ? above + below : 6 * s;
    weights += p.Weight;
  }
  const double free = std::max(40.0, H - overhead);
  double top = H - titleBand;
  const double plotWidth = std::max(50.0, W - left - right);
  vtkContextScene* scene = in.ChartActor->GetScene();
  const double dark[3] = { 0.1, 0.1, 0.1 };

  auto title_ = Text(titled, 18 * s, dark);
  title_->GetTextProperty()->BoldOn();
  title_->SetDisplayPosition(static_cast<int>(12 * s), static_cast<int>(H - 30 * s));
  in.ChartRenderer->AddActor2D(title_);

  for (const Part& p : parts)
  {
    const double h = free * p.Weight / weights;
    if (p.Name == "poses")
    {
      auto poses = vtkSmartPointer<vtkMocapKeyPoseView>::New();
      std::string note;
      const vtkSmartPointer<vtkPolyData> body = SkeletonTake(take, options.BodyMapFile, note);
      poses->SetTake(body);
      if (!note.empty())
      {
        in.Notes.push_back(note);
      }
      poses->SetCameraPreset(options.Camera);
      poses->SetLabelFontSize(static_cast<int>(std::lround(13 * s)));
      if (!options.PoseTimes.empty())
      {
        for (double t : options.PoseTimes)
        {
          poses->AddTime(t);
        }
      }
      else if (in.Index)
      {
        vtkNew<vtkMocapKeyFrames> keys;
        keys->SetInputData(in.Index);
        keys->Update();
        poses->SetTimesFromKeyFrames(keys->GetOutput(), options.Poses, true);
      }
      if (poses->GetNumberOfTimes() == 0)
      {
        // No index: evenly over the take.
        const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
        const double rate = std::max(1e-9, vtkMocapTake::GetFrameRate(take));
        const double start = vtkMocapTake::GetStartTime(take);
        const int n = std::max(1, std::min<int>(options.Poses, static_cast<int>(frames)));
        for (int i = 0; i < n; ++i)
        {
          const double f = n == 1 ? 0.0 : std::round(i * (frames - 1.0) / (n - 1));
          poses->AddTime(start + f / rate);
        }
      }
      const double viewport[4] = { 0.0, (top - 6 * s - h) / H, (W - right) / W, (top - 6 * s) / H };
      poses->Build(in.Window, viewport);
      in.Poses = poses;
      // The colour key of the skeleton, in the right margin beside the poses.
      const double colours[4][3] = { { 0.90, 0.38, 0.0 }, { 0.0, 0.45, 0.74 },
        { 0.45, 0.45, 0.45 }, { 0.85, 0.0, 0.85 } };
      const char* labels[4] = { "left", "right", "centre", "filled (Valid 2)" };
      for (int k = 0; k < 4; ++k)
      {
        auto key = Text(std::string("\xE2\x97\x8F ") + labels[k], 13 * s, colours[k]);
        key->SetDisplayPosition(
          static_cast<int>(W - right + 14 * s), static_cast<int>(top - 6 * s - (k + 1) * 20 * s));
        in.ChartRenderer->AddActor2D(key);
      }
      if (auto* bridged = vtkStringArray::SafeDownCast(
            body->GetFieldData()->GetAbstractArray("BridgedJoints")))
      {
        // Joints the markers do not give: said under the key, one name a line.
        std::string text = "not measured,\nbone drawn across:";
        std::stringstream names(bridged->GetValue(0));
        std::string name;
        while (std::getline(names, name, ','))
        {
          text += "\n  " + name.substr(name.find_first_not_of(' '));
        }
        auto key = Text(text, 11 * s, dark);
        key->GetTextProperty()->SetVerticalJustificationToTop();
        key->SetDisplayPosition(
          static_cast<int>(W - right + 14 * s), static_cast<int>(top - 6 * s - 4 * 20 * s - 8 * s));
        in.ChartRenderer->AddActor2D(key);
      }
      top -= h + 6 * s;
      continue;
    }
    const float x = static_cast<float>(left);
    const float y = static_cast<float>(top - above - h);
    if (p.Name == "angles")
    {
      auto chart = vtkSmartPointer<vtkMocapAngleChart>::New();
      chart->SetIndex(in.Index);
      chart->GetMarks()->SetEventsFromTake(take->GetFieldData());
      chart->SetTitle("feature angles of the motion index");
      StyleAxes(chart, s);
      chart->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
      chart->SetSize(vtkRectf(x, y, static_cast<float>(plotWidth), static_cast<float>(h)));
      // The key in the right margin (VTK's own legend would sit on the lines): one line of
      // text per series in its colour, "- -" for the dashed (left) ones.
      chart->SetShowLegend(false);
      for (vtkIdType i = 0; i < chart->GetNumberOfPlots(); ++i)
      {
        vtkPlot* plot = chart->GetPlot(i);
        if (!plot->GetLegendVisibility() || plot->GetLabel().empty())
        {
          continue;
        }
        double rgb[3];
        plot->GetColor(rgb);
        const bool dashed = plot->GetPen()->GetLineType() != vtkPen::SOLID_LINE;
        auto key = Text(std::string(dashed ? "- - " : "\xE2\x80\x94 ") + plot->GetLabel(), 12 * s, rgb);
        key->SetDisplayPosition(static_cast<int>(W - right + 14 * s),
          static_cast<int>(y + h - (i + 1) * 17 * s));
        in.ChartRenderer->AddActor2D(key);
      }
      scene->AddItem(chart);
      in.Angles = chart;
    }
    else
    {
      vtkImageData* image = in.Index;
      std::string caption = "motion index: feature angles (\xC2\xB0)";
      if (p.Name == "velocity")
      {
        velocity->Update();
        image = velocity->GetOutput();
        caption = "angular velocity of the index (\xC2\xB0/s, Savitzky-Golay)";
      }
      else if (p.Name == "acceleration")
      {
        acceleration->Update();
        image = acceleration->GetOutput();
        caption = "angular acceleration of the index (\xC2\xB0/s\xC2\xB2, Savitzky-Golay)";
      }
      auto strip = vtkSmartPointer<vtkMocapIndexChart>::New();
      strip->SetTargetWidth(static_cast<int>(plotWidth));
      if (!strip->SetIndex(image))
      {
        in.Notes.push_back("the " + p.Name + " strip could not be made");
        continue;
      }
      strip->GetMarks()->SetEventsFromTake(take->GetFieldData());
      strip->SetTitle(caption);
      StyleAxes(strip, s);
      strip->GetColourLegend()->GetLabelProperties()->SetFontSize(
        static_cast<int>(std::lround(11 * s)));
      // Row labels no taller than their rows.
      const int rows = strip->GetStrip()->GetImage()->GetDimensions()[1];
      strip->GetAxis(vtkAxis::LEFT)->GetLabelProperties()->SetFontSize(static_cast<int>(
        std::max(7.0, std::min(12 * s, 0.85 * h / std::max(1, rows)))));
      strip->LayOut(x, y, static_cast<float>(plotWidth), static_cast<float>(h));
      scene->AddItem(strip);
      in.Strips.push_back(strip);
    }
    top -= above + h + below;
  }
  return "";
}
} // namespace figure
} // namespace mocap
