#include "vtkMocapKeyPoseView.h"

#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapSkeleton.h"
#include "vtkMocapSkeletonView.h"
#include "vtkMocapTake.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapKeyPoseView);

namespace
{
// The first and last frames of `take` in which the body is seen: at least half as many
// present (Valid != 0, finite) joints as in the frame that has the most. False when no frame
// has any.
bool PresentFrames(vtkPolyData* take, vtkIdType& first, vtkIdType& last)
{
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error) || view.Frames() == 0)
  {
    return false;
  }
  std::vector<int> count(view.Frames(), 0);
  for (vtkIdType f = 0; f < view.Frames(); ++f)
  {
    for (int j = 0; j < view.Joints(); ++j)
    {
      count[f] += view.Valid(f, j) != mocap::Missing && view.Position(f, j).allFinite();
    }
  }
  const int most = *std::max_element(count.begin(), count.end());
  if (most == 0)
  {
    return false;
  }
  const int enough = (most + 1) / 2;
  first = 0;
  while (count[first] < enough)
  {
    ++first;
  }
  last = view.Frames() - 1;
  while (count[last] < enough)
  {
    --last;
  }
  return true;
}

// True when `skeleton` (one time of a take) has a joint to draw.
bool HasPresentJoint(vtkPolyData* skeleton)
{
  vtkDataArray* valid = skeleton->GetPointData()->GetArray(mocap::arrays::Valid);
  for (vtkIdType j = 0; j < skeleton->GetNumberOfPoints(); ++j)
  {
    double p[3];
    skeleton->GetPoint(j, p);
    if ((!valid || valid->GetTuple1(j) != 0) && std::isfinite(p[0] + p[1] + p[2]))
    {
      return true;
    }
  }
  return false;
}
} // namespace

struct vtkMocapKeyPoseView::Internals
{
  vtkSmartPointer<vtkPolyData> Take;
  vtkSmartPointer<vtkPolyData> Reference;
  std::vector<double> Times;
  vtkSmartPointer<vtkRenderWindow> Window;
  std::vector<vtkSmartPointer<vtkRenderer>> Renderers;
  std::vector<vtkSmartPointer<vtkPolyData>> Skeletons; // the pose of each renderer
  // Kept alive while the renderers show them.
  std::vector<vtkSmartPointer<vtkObject>> Keep;
};

vtkMocapKeyPoseView::vtkMocapKeyPoseView()
  : Impl(new Internals)
{
}

vtkMocapKeyPoseView::~vtkMocapKeyPoseView()
{
  this->Clear();
}

void vtkMocapKeyPoseView::SetTake(vtkPolyData* take)
{
  this->Impl->Take = take;
  this->Modified();
}

void vtkMocapKeyPoseView::SetReference(vtkPolyData* reference)
{
  this->Impl->Reference = reference;
  this->Modified();
}

void vtkMocapKeyPoseView::AddTime(double t)
{
  this->Impl->Times.push_back(t);
  this->Modified();
}

void vtkMocapKeyPoseView::RemoveAllTimes()
{
  this->Impl->Times.clear();
  this->Modified();
}

int vtkMocapKeyPoseView::GetNumberOfTimes() const
{
  return static_cast<int>(this->Impl->Times.size());
}

double vtkMocapKeyPoseView::GetTime(int i) const
{
  return i >= 0 && i < this->GetNumberOfTimes() ? this->Impl->Times[i] : 0.0;
}

void vtkMocapKeyPoseView::SetTimesFromKeyFrames(vtkTable* keyFrames, int count, bool withEnds)
{
  std::vector<double> keys;
  if (keyFrames && keyFrames->GetColumnByName("Time"))
  {
    for (vtkIdType i = 0; i < keyFrames->GetNumberOfRows(); ++i)
    {
      keys.push_back(keyFrames->GetValueByName(i, "Time").ToDouble());
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<double> times;
  vtkPolyData* take = this->Impl->Take;
  const vtkIdType frames = take ? vtkMocapTake::GetNumberOfFrames(take) : 0;
  const double rate = take ? vtkMocapTake::GetFrameRate(take) : 0.0;
  double start = take ? vtkMocapTake::GetStartTime(take) : 0.0;
  double end = frames > 0 && rate > 0 ? start + (frames - 1) / rate : start;
  // The ends are the first and last frames the body is seen in (a take whose markers appear
  // late would otherwise start the strip with an empty pose).
  vtkIdType first = 0, last = 0;
  if (withEnds && rate > 0 && PresentFrames(take, first, last))
  {
    end = start + last / rate;
    start += first / rate;
  }
  const int inner = std::max(0, count - (withEnds ? 2 : 0));
  if (withEnds)
  {
    times.push_back(start);
  }
  // Key frames where the body is not seen (before the first frame or after the last) are
  // not drawn.
  keys.erase(std::remove_if(keys.begin(), keys.end(),
               [&](double t) { return withEnds && (t < start || t > end); }),
    keys.end());
  const int n = static_cast<int>(keys.size());
  for (int i = 0; i < std::min(inner, n); ++i)
  {
    // Evenly over the list: the i-th of `inner` picks at the middle of its share.
    const int k = std::min(n - 1, static_cast<int>((i + 0.5) * n / std::min(inner, n)));
    times.push_back(keys[k]);
  }
  if (withEnds && end > start)
  {
    times.push_back(end);
  }
  std::sort(times.begin(), times.end());
  // Two poses closer than an eighth of an even spacing show the same picture twice (a key
  // frame at an end): one is kept, and the strip is filled up again at the middles of its
  // widest gaps.
  const double span = times.empty() ? 0.0 : times.back() - times.front();
  if (span > 0 && count > 1)
  {
    const double close = span / (count - 1) / 8.0;
    std::vector<double> kept;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
      const bool lastOne = i + 1 == times.size();
      if (!kept.empty() && times[i] - kept.back() < close)
      {
        if (lastOne)
        {
          kept.back() = times[i]; // keep the end itself
        }
        continue;
      }
      kept.push_back(times[i]);
    }
    while (static_cast<int>(kept.size()) < count)
    {
      std::size_t widest = 0;
      for (std::size_t i = 1; i + 1 < kept.size(); ++i)
      {
        if (kept[i + 1] - kept[i] > kept[widest + 1] - kept[widest])
        {
          widest = i;
        }
      }
      kept.insert(kept.begin() + static_cast<std::ptrdiff_t>(widest) + 1,
        0.5 * (kept[widest] + kept[widest + 1]));
    }
    times = kept;
  }
  this->Impl->Times = times;
  this->Modified();
}

void vtkMocapKeyPoseView::Clear()
{
  Internals& in = *this->Impl;
  if (in.Window)
  {
    for (auto& r : in.Renderers)
    {
      in.Window->RemoveRenderer(r);
    }
  }
  in.Renderers.clear();
  in.Skeletons.clear();
  in.Keep.clear();
  in.Window = nullptr;
}

vtkRenderer* vtkMocapKeyPoseView::GetRenderer(int i)
{
  return i >= 0 && i < static_cast<int>(this->Impl->Renderers.size()) ? this->Impl->Renderers[i]
                                                                       : nullptr;
}

void vtkMocapKeyPoseView::Build(vtkRenderWindow* window, const double viewport[4])
{
  this->Clear();
  Internals& in = *this->Impl;
  if (!window || !in.Take || in.Times.empty())
  {
    return;
  }
  in.Window = window;
  const int n = static_cast<int>(in.Times.size());
  const double width = (viewport[2] - viewport[0]) / n;
  // The camera direction of the strip is the first pose's that has a joint to draw (a pose
  // with none has no camera of its own: it gets that one, centred where the last pose was).
  vtkCamera* reference = nullptr;
  std::vector<vtkRenderer*> empty;
  for (int i = 0; i < n; ++i)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(
      viewport[0] + i * width, viewport[1], viewport[0] + (i + 1) * width, viewport[3]);
    renderer->SetBackground(this->Background);
    vtkNew<vtkMocapSkeleton> skeleton;
    skeleton->SetInputData(in.Take);
    skeleton->UpdateTimeStep(in.Times[i]);
    vtkNew<vtkMocapSkeletonView> view;
    view->FitToTake(in.Take);
    view->SetSkeleton(skeleton->GetOutput());
    view->Update();
    view->AddToRenderer(renderer);
    in.Keep.push_back(skeleton.Get());
    in.Keep.push_back(view.Get());
    in.Skeletons.push_back(skeleton->GetOutput());
    if (in.Reference)
    {
      vtkNew<vtkMocapSkeleton> ghostSkeleton;
      ghostSkeleton->SetInputData(in.Reference);
      ghostSkeleton->UpdateTimeStep(in.Times[i]);
      vtkNew<vtkMocapSkeletonView> ghost;
      ghost->FitToTake(in.Take);
      ghost->SetSkeleton(ghostSkeleton->GetOutput());
      ghost->SetGhost(true);
      ghost->SetOpacity(0.45);
      ghost->SetGroundVisibility(false);
      ghost->Update();
      ghost->AddToRenderer(renderer);
      in.Keep.push_back(ghostSkeleton.Get());
      in.Keep.push_back(ghost.Get());
    }
    const bool present = HasPresentJoint(skeleton->GetOutput());
    if (present)
    {
      view->PlaceCamera(renderer, this->CameraPreset, in.Take);
      if (!reference)
      {
        reference = renderer->GetActiveCamera();
      }
      else
      {
        // One camera direction for the whole strip, each pose centred on itself.
        vtkCamera* camera = renderer->GetActiveCamera();
        double f0[3], p0[3], f[3];
        reference->GetFocalPoint(f0);
        reference->GetPosition(p0);
        camera->GetFocalPoint(f);
        camera->SetPosition(f[0] + p0[0] - f0[0], f[1] + p0[1] - f0[1], f[2] + p0[2] - f0[2]);
        camera->SetViewUp(reference->GetViewUp());
        camera->SetParallelScale(reference->GetParallelScale());
      }
    }
    else
    {
      empty.push_back(renderer);
    }
    // The frame actually shown, not the time asked for.
    const double shown = vtkMocapTake::GetFieldDouble(
      skeleton->GetOutput()->GetFieldData(), "Time", in.Times[i]);
    char text[96];
    std::snprintf(text, sizeof(text), present ? "t = %.2f s" : "t = %.2f s: no joint seen", shown);
    vtkNew<vtkTextActor> label;
    label->SetInput(text);
    label->GetTextProperty()->SetFontSize(this->LabelFontSize);
    label->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
    label->GetTextProperty()->SetJustificationToCentered();
    label->GetTextProperty()->SetVerticalJustificationToTop();
    label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label->GetPositionCoordinate()->SetValue(0.5, 0.97);
    renderer->AddActor2D(label);
    window->AddRenderer(renderer);
    in.Renderers.push_back(renderer.Get());
  }
  if (reference)
  {
    // One scale for the strip, large enough for the widest and the tallest pose (a T-pose
    // seen from the front, a marker cloud wider than it is tall) in its panel.
    const int* size = window->GetSize();
    const double aspect = size[1] > 0 && viewport[3] > viewport[1]
      ? (width * size[0]) / ((viewport[3] - viewport[1]) * size[1])
      : 1.0;
    double scale = reference->GetParallelScale();
    for (int i = 0; i < n; ++i)
    {
      vtkCamera* camera = in.Renderers[i]->GetActiveCamera();
      vtkPolyData* pose = in.Skeletons[i];
      if (std::find(empty.begin(), empty.end(), in.Renderers[i].Get()) != empty.end())
      {
        continue;
      }
      double f[3], p[3], up[3], d[3], right[3];
      camera->GetFocalPoint(f);
      camera->GetPosition(p);
      camera->GetViewUp(up);
      for (int k = 0; k < 3; ++k)
      {
        d[k] = f[k] - p[k];
      }
      right[0] = d[1] * up[2] - d[2] * up[1];
      right[1] = d[2] * up[0] - d[0] * up[2];
      right[2] = d[0] * up[1] - d[1] * up[0];
      const double rn = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
      const double un = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
      if (!(rn > 0) || !(un > 0))
      {
        continue;
      }
      vtkDataArray* valid = pose->GetPointData()->GetArray(mocap::arrays::Valid);
      for (vtkIdType j = 0; j < pose->GetNumberOfPoints(); ++j)
      {
        double x[3];
        pose->GetPoint(j, x);
        if ((valid && valid->GetTuple1(j) == 0) || !std::isfinite(x[0] + x[1] + x[2]))
        {
          continue;
        }
        double across = 0, along = 0;
        for (int k = 0; k < 3; ++k)
        {
          across += (x[k] - f[k]) * right[k] / rn;
          along += (x[k] - f[k]) * up[k] / un;
        }
        // 8 % of margin around the pose.
        scale = std::max(scale, 1.08 * std::abs(along));
        scale = std::max(scale, 1.08 * std::abs(across) / std::max(aspect, 1e-6));
      }
    }
    for (int i = 0; i < n; ++i)
    {
      vtkCamera* camera = in.Renderers[i]->GetActiveCamera();
      if (std::find(empty.begin(), empty.end(), in.Renderers[i].Get()) != empty.end())
      {
        // The floor where the strip's first drawn pose stands, seen the same way.
        camera->DeepCopy(reference);
      }
      camera->SetParallelScale(scale);
    }
  }
}

void vtkMocapKeyPoseView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraPreset: " << this->CameraPreset << "\n";
  os << indent << "Times: " << this->Impl->Times.size() << "\n";
  os << indent << "LabelFontSize: " << this->LabelFontSize << "\n";
}
