#include "vtkMocapKeyPoseView.h"

#include "vtkMocapSkeleton.h"
#include "vtkMocapSkeletonView.h"
#include "vtkMocapTake.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cstdio>
#include <vector>

vtkStandardNewMacro(vtkMocapKeyPoseView);

struct vtkMocapKeyPoseView::Internals
{
  vtkSmartPointer<vtkPolyData> Take;
  vtkSmartPointer<vtkPolyData> Reference;
  std::vector<double> Times;
  vtkSmartPointer<vtkRenderWindow> Window;
  std::vector<vtkSmartPointer<vtkRenderer>> Renderers;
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
  const double start = take ? vtkMocapTake::GetStartTime(take) : 0.0;
  const double end = frames > 0 && rate > 0 ? start + (frames - 1) / rate : start;
  const int inner = std::max(0, count - (withEnds ? 2 : 0));
  if (withEnds)
  {
    times.push_back(start);
  }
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
    view->PlaceCamera(renderer, this->CameraPreset, in.Take);
    if (!in.Renderers.empty())
    {
      // One camera direction for the whole strip (the first pose's), each centred on its pose.
      vtkCamera* first = in.Renderers.front()->GetActiveCamera();
      vtkCamera* camera = renderer->GetActiveCamera();
      double f0[3], p0[3], f[3];
      first->GetFocalPoint(f0);
      first->GetPosition(p0);
      camera->GetFocalPoint(f);
      camera->SetPosition(f[0] + p0[0] - f0[0], f[1] + p0[1] - f0[1], f[2] + p0[2] - f0[2]);
      camera->SetViewUp(first->GetViewUp());
      camera->SetParallelScale(first->GetParallelScale());
    }
    // The frame actually shown, not the time asked for.
    const double shown = vtkMocapTake::GetFieldDouble(
      skeleton->GetOutput()->GetFieldData(), "Time", in.Times[i]);
    char text[64];
    std::snprintf(text, sizeof(text), "t = %.2f s", shown);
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
}

void vtkMocapKeyPoseView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraPreset: " << this->CameraPreset << "\n";
  os << indent << "Times: " << this->Impl->Times.size() << "\n";
  os << indent << "LabelFontSize: " << this->LabelFontSize << "\n";
}
