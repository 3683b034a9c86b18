#include "vtkMocapSkeletonView.h"

#include "MocapSkeletonKernels.h"
#include "MocapSkeletonScene.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkConeSource.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGlyph3D.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTubeFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkMocapSkeletonView);

struct vtkMocapSkeletonView::Internals
{
  vtkSmartPointer<vtkPolyData> Skeleton;
  vtkNew<vtkPolyData> Joints;
  vtkNew<vtkPolyData> Bones;
  vtkNew<vtkSphereSource> Sphere;
  vtkNew<vtkGlyph3D> Glyphs;
  vtkNew<vtkTubeFilter> Tubes;
  vtkNew<vtkConeSource> Nose;
  vtkNew<vtkPolyData> Ground;
  vtkNew<vtkActor> JointActor, BoneActor, NoseActor, GroundActor;
  Eigen::Vector3d Up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d Facing = Eigen::Vector3d::Zero();
  bool HasFacing = false;
  // From FitToTake: the body height, the floor along up, the ground rectangle's corners in
  // the ground plane (two axes A, B) and whether they were given.
  bool Fitted = false;
  double Height = 0.0;
  double Floor = 0.0;
  double GroundMin[2] = { 0, 0 }, GroundMax[2] = { 0, 0 };
};

namespace
{
void GroundAxes(const Eigen::Vector3d& up, Eigen::Vector3d& a, Eigen::Vector3d& b)
{
  a = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  a = (a - a.dot(up) * up).normalized();
  b = up.cross(a);
}

unsigned char Byte(double c)
{
  return static_cast<unsigned char>(std::lround(std::min(1.0, std::max(0.0, c)) * 255.0));
}
} // namespace

vtkMocapSkeletonView::vtkMocapSkeletonView()
  : Impl(new Internals)
{
  Internals& in = *this->Impl;
  in.Sphere->SetThetaResolution(16);
  in.Sphere->SetPhiResolution(12);
  in.Glyphs->SetSourceConnection(in.Sphere->GetOutputPort());
  in.Glyphs->SetInputData(in.Joints);
  in.Glyphs->SetScaleModeToScaleByScalar();
  in.Glyphs->SetColorModeToColorByScalar();
  in.Glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Scale");
  in.Glyphs->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Colour");
  in.Glyphs->OrientOff();
  in.Tubes->SetInputData(in.Bones);
  in.Tubes->SetNumberOfSides(12);
  in.Tubes->CappingOn();
  vtkNew<vtkPolyDataMapper> jm, bm, nm, gm;
  jm->SetInputConnection(in.Glyphs->GetOutputPort());
  jm->SetScalarModeToUsePointFieldData();
  jm->SelectColorArray("Colour");
  jm->SetColorModeToDirectScalars();
  bm->SetInputConnection(in.Tubes->GetOutputPort());
  bm->SetScalarModeToUseCellFieldData();
  bm->SelectColorArray("Colour");
  bm->SetColorModeToDirectScalars();
  nm->SetInputConnection(in.Nose->GetOutputPort());
  gm->SetInputData(in.Ground);
  in.JointActor->SetMapper(jm);
  in.BoneActor->SetMapper(bm);
  in.NoseActor->SetMapper(nm);
  in.NoseActor->GetProperty()->SetColor(0.15, 0.15, 0.15);
  in.GroundActor->SetMapper(gm);
  in.GroundActor->GetProperty()->SetColor(0.62, 0.62, 0.62);
  in.GroundActor->GetProperty()->SetLineWidth(1.0);
  in.GroundActor->GetProperty()->LightingOff();
  in.GroundActor->PickableOff();
  for (vtkActor* a : { in.JointActor.Get(), in.BoneActor.Get(), in.NoseActor.Get() })
  {
    a->GetProperty()->SetSpecular(0.3);
    a->GetProperty()->SetSpecularPower(20);
  }
  in.NoseActor->VisibilityOff();
}

vtkMocapSkeletonView::~vtkMocapSkeletonView() = default;

void vtkMocapSkeletonView::SetSkeleton(vtkPolyData* skeleton)
{
  this->Impl->Skeleton = skeleton;
  this->Modified();
}

vtkPolyData* vtkMocapSkeletonView::GetSkeleton()
{
  return this->Impl->Skeleton;
}

void vtkMocapSkeletonView::FitToTake(vtkPolyData* take)
{
  Internals& in = *this->Impl;
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error) || view.Samples() == 0)
  {
    return;
  }
  in.Up = mocap::scene::UpVector(vtkMocapTake::GetUpAxis(take));
  Eigen::Vector3d a, b;
  GroundAxes(in.Up, a, b);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double amin = lo, amax = hi, bmin = lo, bmax = hi;
  const auto positions = view.Positions();
  const std::uint8_t* valid = view.Valid();
  // A long take: every sample still counts for the floor, but a stride keeps this fast.
  const vtkIdType n = view.Samples();
  const vtkIdType step = std::max<vtkIdType>(1, n / 2000000);
  for (vtkIdType i = 0; i < n; i += step)
  {
    if (valid[i] == mocap::Missing || !positions.col(i).allFinite())
    {
      continue;
    }
    const Eigen::Vector3d p = positions.col(i);
    const double u = p.dot(in.Up), pa = p.dot(a), pb = p.dot(b);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    amin = std::min(amin, pa);
    amax = std::max(amax, pa);
    bmin = std::min(bmin, pb);
    bmax = std::max(bmax, pb);
  }
  if (!(hi >= lo))
  {
    return;
  }
  in.Fitted = true;
  in.Floor = lo;
  // A body lying flat (or a chain on the floor): its size, not its height, scales the view.
  const double flat = std::max(amax - amin, bmax - bmin);
  in.Height = std::max(hi - lo < 0.1 * flat ? flat : hi - lo, 1e-9);
  const double margin = 0.5 * in.Height;
  in.GroundMin[0] = amin - margin;
  in.GroundMin[1] = bmin - margin;
  in.GroundMax[0] = amax + margin;
  in.GroundMax[1] = bmax + margin;
  this->Modified();
}

void vtkMocapSkeletonView::Update()
{
  Internals& in = *this->Impl;
  vtkPolyData* skeleton = in.Skeleton;
  in.Joints->Initialize();
  in.Bones->Initialize();
  in.HasFacing = false;
  if (!skeleton || skeleton->GetNumberOfPoints() == 0)
  {
    in.NoseActor->VisibilityOff();
    in.Ground->Initialize();
    return;
  }
  if (!in.Fitted)
  {
    in.Up = mocap::scene::UpVector(
      vtkMocapTake::GetFieldString(skeleton->GetFieldData(), mocap::arrays::UpAxis));
  }
  const vtkIdType n = skeleton->GetNumberOfPoints();
  vtkDataArray* validArray = skeleton->GetPointData()->GetArray(mocap::arrays::Valid);
  vtkDataArray* sideArray = skeleton->GetPointData()->GetArray("Side");
  vtkDataArray* headArray = skeleton->GetPointData()->GetArray("Head");
  std::vector<std::uint8_t> valid(n, 1), side(n, 0);
  std::vector<double> xyz(3 * n);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType j = 0; j < n; ++j)
  {
    skeleton->GetPoint(j, &xyz[3 * j]);
    valid[j] = validArray ? static_cast<std::uint8_t>(validArray->GetTuple1(j)) : 1;
    side[j] = sideArray ? static_cast<std::uint8_t>(sideArray->GetTuple1(j)) : 0;
    const Eigen::Vector3d p(xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2]);
    if (!p.allFinite())
    {
      valid[j] = mocap::Missing;
    }
    if (valid[j] != mocap::Missing)
    {
      lo = std::min(lo, p.dot(in.Up));
      hi = std::max(hi, p.dot(in.Up));
    }
  }
  const double height = in.Fitted ? in.Height : (hi > lo ? hi - lo : 1.0);
  // Markers without bones are drawn smaller (1 %): a marker set is dense.
  const bool hasBones = skeleton->GetNumberOfLines() > 0;
  const double jointRadius =
    this->JointRadius > 0 ? this->JointRadius : (hasBones ? 0.016 : 0.010) * height;
  const double boneRadius = this->BoneRadius > 0 ? this->BoneRadius : 0.008 * height;

  auto colourOf = [&](vtkIdType j, bool filled, unsigned char rgb[3]) {
    const double* c = this->CentreColour;
    if (this->Ghost)
    {
      c = this->GhostColour;
    }
    else if (filled)
    {
      c = this->FilledColour;
    }
    else if (side[j] == mocap::skeleton::Left)
    {
      c = this->LeftColour;
    }
    else if (side[j] == mocap::skeleton::Right)
    {
      c = this->RightColour;
    }
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] = Byte(c[k]);
    }
  };

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("Scale");
  scale->SetNumberOfValues(n);
  vtkNew<vtkUnsignedCharArray> colour;
  colour->SetName("Colour");
  colour->SetNumberOfComponents(3);
  colour->SetNumberOfTuples(n);
  vtkIdType headJoint = -1;
  for (vtkIdType j = 0; j < n; ++j)
  {
    points->SetPoint(j, &xyz[3 * j]);
    const bool filled = valid[j] == mocap::Filled;
    unsigned char rgb[3];
    colourOf(j, filled, rgb);
    colour->SetTypedTuple(j, rgb);
    // The sphere source has diameter 1.
    scale->SetValue(j, 2.0 * jointRadius * (filled ? 1.3 : 1.0));
    if (valid[j] != mocap::Missing)
    {
      if (headArray && headArray->GetTuple1(j) != 0)
      {
        headJoint = j;
      }
    }
  }
  // The glyph filter draws one sphere per point: keep only the present ones.
  vtkNew<vtkPoints> present;
  present->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> presentScale;
  presentScale->SetName("Scale");
  vtkNew<vtkUnsignedCharArray> presentColour;
  presentColour->SetName("Colour");
  presentColour->SetNumberOfComponents(3);
  for (vtkIdType j = 0; j < n; ++j)
  {
    if (valid[j] != mocap::Missing)
    {
      present->InsertNextPoint(&xyz[3 * j]);
      presentScale->InsertNextValue(scale->GetValue(j));
      unsigned char rgb[3];
      colour->GetTypedTuple(j, rgb);
      presentColour->InsertNextTypedTuple(rgb);
    }
  }
  in.Joints->SetPoints(present);
  in.Joints->GetPointData()->AddArray(presentScale);
  in.Joints->GetPointData()->AddArray(presentColour);
  in.Joints->GetPointData()->SetActiveScalars("Scale");

  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> boneColour;
  boneColour->SetName("Colour");
  boneColour->SetNumberOfComponents(3);
  if (vtkCellArray* cells = skeleton->GetLines())
  {
    vtkNew<vtkIdList> ids;
    cells->InitTraversal();
    while (cells->GetNextCell(ids))
    {
      if (ids->GetNumberOfIds() != 2)
      {
        continue;
      }
      const vtkIdType a = ids->GetId(0), b = ids->GetId(1);
      if (a < 0 || b < 0 || a >= n || b >= n || valid[a] == mocap::Missing ||
        valid[b] == mocap::Missing)
      {
        continue;
      }
      const vtkIdType ends[2] = { a, b };
      lines->InsertNextCell(2, ends);
      unsigned char rgb[3];
      colourOf(b, valid[a] == mocap::Filled || valid[b] == mocap::Filled, rgb);
      boneColour->InsertNextTypedTuple(rgb);
    }
  }
  in.Bones->SetPoints(points);
  in.Bones->SetLines(lines);
  in.Bones->GetCellData()->AddArray(boneColour);
  in.Tubes->SetRadius(boneRadius);
  in.Tubes->SetNumberOfSides(this->TubeSides);
  in.Sphere->SetThetaResolution(this->SphereResolution);
  in.Sphere->SetPhiResolution(std::max(3, (3 * this->SphereResolution + 2) / 4));

  Eigen::Vector3d facing;
  if (mocap::scene::FacingDirection(xyz.data(), side.data(), valid.data(),
        static_cast<int>(n), in.Up, facing))
  {
    in.HasFacing = true;
    in.Facing = facing;
  }
  if (in.HasFacing && headJoint >= 0 && !this->Ghost)
  {
    const Eigen::Vector3d h(xyz[3 * headJoint], xyz[3 * headJoint + 1], xyz[3 * headJoint + 2]);
    const double length = 4.0 * jointRadius;
    const Eigen::Vector3d centre = h + facing * (jointRadius + 0.5 * length);
    in.Nose->SetCenter(centre.x(), centre.y(), centre.z());
    in.Nose->SetDirection(facing.x(), facing.y(), facing.z());
    in.Nose->SetHeight(length);
    in.Nose->SetRadius(1.2 * jointRadius);
    in.Nose->SetResolution(16);
    in.NoseActor->SetVisibility(true);
  }
  else
  {
    in.NoseActor->VisibilityOff();
  }
  for (vtkActor* a : { in.JointActor.Get(), in.BoneActor.Get(), in.NoseActor.Get() })
  {
    a->GetProperty()->SetOpacity(this->Opacity);
  }

  // The ground grid: lines at a round step over the fitted rectangle (or around the body).
  in.Ground->Initialize();
  in.GroundActor->SetVisibility(this->GroundVisibility);
  if (this->GroundVisibility)
  {
    Eigen::Vector3d a, b;
    GroundAxes(in.Up, a, b);
    double amin, amax, bmin, bmax, floor;
    if (in.Fitted)
    {
      amin = in.GroundMin[0];
      bmin = in.GroundMin[1];
      amax = in.GroundMax[0];
      bmax = in.GroundMax[1];
      floor = in.Floor;
    }
    else
    {
      double c[2] = { 0, 0 };
      int m = 0;
      for (vtkIdType j = 0; j < n; ++j)
      {
        if (valid[j] != mocap::Missing)
        {
          const Eigen::Vector3d p(xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2]);
          c[0] += p.dot(a);
          c[1] += p.dot(b);
          ++m;
        }
      }
      c[0] /= std::max(1, m);
      c[1] /= std::max(1, m);
      amin = c[0] - height;
      amax = c[0] + height;
      bmin = c[1] - height;
      bmax = c[1] + height;
      floor = lo;
    }
    const double step = mocap::scene::NiceStep(std::max(amax - amin, bmax - bmin), 12);
    vtkNew<vtkPoints> gp;
    vtkNew<vtkCellArray> gl;
    auto add = [&](double a0, double b0, double a1, double b1) {
      const Eigen::Vector3d p0 = a0 * a + b0 * b + floor * in.Up;
      const Eigen::Vector3d p1 = a1 * a + b1 * b + floor * in.Up;
      const vtkIdType ids[2] = { gp->InsertNextPoint(p0.data()), gp->InsertNextPoint(p1.data()) };
      gl->InsertNextCell(2, ids);
    };
    const double a0 = std::floor(amin / step) * step, a1 = std::ceil(amax / step) * step;
    const double b0 = std::floor(bmin / step) * step, b1 = std::ceil(bmax / step) * step;
    for (double x = a0; x <= a1 + 1e-9 * step; x += step)
    {
      add(x, b0, x, b1);
    }
    for (double y = b0; y <= b1 + 1e-9 * step; y += step)
    {
      add(a0, y, a1, y);
    }
    in.Ground->SetPoints(gp);
    in.Ground->SetLines(gl);
  }
  in.Glyphs->Modified();
  in.Tubes->Modified();
}

void vtkMocapSkeletonView::AddToRenderer(vtkRenderer* renderer)
{
  Internals& in = *this->Impl;
  for (vtkActor* a :
    { in.GroundActor.Get(), in.BoneActor.Get(), in.JointActor.Get(), in.NoseActor.Get() })
  {
    renderer->AddActor(a);
  }
}

void vtkMocapSkeletonView::RemoveFromRenderer(vtkRenderer* renderer)
{
  Internals& in = *this->Impl;
  for (vtkActor* a :
    { in.GroundActor.Get(), in.BoneActor.Get(), in.JointActor.Get(), in.NoseActor.Get() })
  {
    renderer->RemoveActor(a);
  }
}

void vtkMocapSkeletonView::PlaceCamera(
  vtkRenderer* renderer, int preset, vtkPolyData* take, double zoom)
{
  Internals& in = *this->Impl;
  vtkPolyData* skeleton = in.Skeleton;
  if (!renderer || !skeleton || skeleton->GetNumberOfPoints() == 0)
  {
    return;
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int m = 0;
  vtkDataArray* validArray = skeleton->GetPointData()->GetArray(mocap::arrays::Valid);
  for (vtkIdType j = 0; j < skeleton->GetNumberOfPoints(); ++j)
  {
    Eigen::Vector3d p;
    skeleton->GetPoint(j, p.data());
    if ((validArray && validArray->GetTuple1(j) == 0) || !p.allFinite())
    {
      continue;
    }
    centre += p;
    ++m;
  }
  if (m == 0)
  {
    return;
  }
  centre /= m;
  const double height = in.Fitted ? in.Height : skeleton->GetLength() * 0.6;
  // Centre the body's height on the picture: half way between the floor and the top.
  if (in.Fitted)
  {
    centre += (in.Floor + 0.5 * height - centre.dot(in.Up)) * in.Up;
  }
  Eigen::Vector3d facing = in.HasFacing ? in.Facing : Eigen::Vector3d::Zero();
  if (!in.HasFacing)
  {
    Eigen::Vector3d a, b;
    GroundAxes(in.Up, a, b);
    facing = a;
  }
  Eigen::Vector3d motion = facing;
  bool motionMatters = false;
  mocap::TakeView view;
  std::string error;
  if (take && view.Bind(take, error) && view.Frames() > 1)
  {
    double extent = 0.0;
    Eigen::Vector3d direction;
    if (mocap::scene::MainDirection(view.Position(0, 0).data(), view.Frames(),
          3 * view.Joints(), view.Valid(), view.Joints(), in.Up, direction, extent))
    {
      motion = direction;
      motionMatters = extent > 0.5 * height;
    }
  }
  Eigen::Vector3d toCamera, viewUp;
  mocap::scene::CameraFrame(preset, in.Up, facing, motion, motionMatters, toCamera, viewUp);
  vtkCamera* camera = renderer->GetActiveCamera();
  const Eigen::Vector3d eye = centre + toCamera * (10.0 * height);
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(eye.data());
  camera->SetViewUp(viewUp.data());
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.62 * height / std::max(zoom, 1e-6));
  camera->SetClippingRange(0.1 * height, 30.0 * height);
}

void vtkMocapSkeletonView::GetUp(double up[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    up[k] = this->Impl->Up[k];
  }
}

bool vtkMocapSkeletonView::GetFacing(double facing[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    facing[k] = this->Impl->Facing[k];
  }
  return this->Impl->HasFacing;
}

double vtkMocapSkeletonView::GetBodyHeight() const
{
  return this->Impl->Height;
}

double vtkMocapSkeletonView::GetFloor() const
{
  return this->Impl->Floor;
}

void vtkMocapSkeletonView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "JointRadius: " << this->JointRadius << "\n";
  os << indent << "BoneRadius: " << this->BoneRadius << "\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "Ghost: " << this->Ghost << "\n";
  os << indent << "GroundVisibility: " << this->GroundVisibility << "\n";
  os << indent << "SphereResolution: " << this->SphereResolution << "\n";
  os << indent << "TubeSides: " << this->TubeSides << "\n";
}
