#include "vtkMocapTrajectories.h"

#include "MocapSkeletonKernels.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMocapTrajectories);

vtkMocapTrajectories::~vtkMocapTrajectories()
{
  this->SetJoints(nullptr);
}

int vtkMocapTrajectories::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMocapTrajectories::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* take = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error))
  {
    vtkErrorMacro("input is not a take: " << (take ? error : std::string("no input")));
    return 0;
  }
  std::vector<int> chosen;
  const std::string list = this->Joints ? this->Joints : "";
  if (list.empty())
  {
    for (int j = 0; j < view.Joints(); ++j)
    {
      chosen.push_back(j);
    }
  }
  else
  {
    std::stringstream in(list);
    std::string name;
    while (std::getline(in, name, ','))
    {
      const int j = view.JointIndex(name);
      if (j < 0)
      {
        vtkErrorMacro("the take has no joint named '" << name << "'");
        return 0;
      }
      chosen.push_back(j);
    }
  }
  const double rate = view.FrameRate() > 0.0 ? view.FrameRate() : 1.0;
  long long begin = 0, end = view.Frames();
  if (this->EndTime >= this->StartTime)
  {
    begin = static_cast<long long>(std::ceil((this->StartTime - view.StartTime()) * rate - 1e-9));
    end = static_cast<long long>(std::floor((this->EndTime - view.StartTime()) * rate + 1e-9)) + 1;
    begin = std::max(0LL, begin);
    end = std::min<long long>(end, view.Frames());
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(mocap::arrays::Valid);
  vtkNew<vtkCellArray> lines, verts;
  struct CellInfo
  {
    int Joint;
  };
  std::vector<CellInfo> lineJoints, vertJoints;
  for (int j : chosen)
  {
    if (begin >= end)
    {
      break;
    }
    const auto runs =
      mocap::skeleton::PresentRuns(view.Valid() + j, view.Joints(), begin, end);
    for (const auto& run : runs)
    {
      const vtkIdType first = points->GetNumberOfPoints();
      for (long long f = run.first; f <= run.second; ++f)
      {
        const auto p = view.Position(f, j);
        points->InsertNextPoint(p[0], p[1], p[2]);
        time->InsertNextValue(view.StartTime() + static_cast<double>(f) / rate);
        valid->InsertNextValue(view.Valid(f, j));
      }
      const vtkIdType n = points->GetNumberOfPoints() - first;
      std::vector<vtkIdType> ids(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i)
      {
        ids[i] = first + i;
      }
      if (n == 1)
      {
        verts->InsertNextCell(1, ids.data());
        vertJoints.push_back({ j });
      }
      else
      {
        lines->InsertNextCell(n, ids.data());
        lineJoints.push_back({ j });
      }
    }
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetPointData()->AddArray(time);
  output->GetPointData()->SetScalars(valid);
  // Cells are ordered vertices first, then lines (vtkPolyData's order).
  vtkNew<vtkIntArray> jointIndex;
  jointIndex->SetName("JointIndex");
  vtkNew<vtkStringArray> jointName;
  jointName->SetName("JointName");
  for (const auto* group : { &vertJoints, &lineJoints })
  {
    for (const auto& c : *group)
    {
      jointIndex->InsertNextValue(c.Joint);
      jointName->InsertNextValue(view.JointNames()[c.Joint]);
    }
  }
  output->GetCellData()->AddArray(jointIndex);
  output->GetCellData()->AddArray(jointName);
  for (const char* name : { mocap::arrays::Units, mocap::arrays::UpAxis })
  {
    if (vtkAbstractArray* a = take->GetFieldData()->GetAbstractArray(name))
    {
      output->GetFieldData()->AddArray(a);
    }
  }
  return 1;
}

void vtkMocapTrajectories::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Joints: " << (this->Joints ? this->Joints : "(all)") << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
}
