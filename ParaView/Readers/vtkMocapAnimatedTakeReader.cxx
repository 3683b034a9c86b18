#include "vtkMocapAnimatedTakeReader.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>

vtkStandardNewMacro(vtkMocapAnimatedTakeReader);

vtkMocapAnimatedTakeReader::vtkMocapAnimatedTakeReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(3);
}

vtkMocapAnimatedTakeReader::~vtkMocapAnimatedTakeReader()
{
  this->SetReader(nullptr);
  this->SetSkeleton(nullptr);
  this->SetBodyJoints(nullptr);
}

namespace
{
// Whether a take has a bone: a JointParents entry that is a joint.
bool HasBones(vtkPolyData* take)
{
  auto* parents =
    take ? vtkIntArray::SafeDownCast(take->GetFieldData()->GetAbstractArray("JointParents"))
         : nullptr;
  if (!parents)
  {
    return false;
  }
  for (vtkIdType j = 0; j < parents->GetNumberOfValues(); ++j)
  {
    if (parents->GetValue(j) >= 0)
    {
      return true;
    }
  }
  return false;
}

// Holds `value` in `member` with a reference; returns false when it was held already.
bool Hold(vtkObject* owner, vtkAlgorithm*& member, vtkAlgorithm* value)
{
  if (value == member)
  {
    return false;
  }
  vtkAlgorithm* old = member;
  member = value;
  if (value)
  {
    value->Register(owner);
  }
  if (old)
  {
    old->UnRegister(owner);
  }
  return true;
}
}

void vtkMocapAnimatedTakeReader::SetReader(vtkAlgorithm* reader)
{
  if (Hold(this, this->Reader, reader))
  {
    this->Connect();
  }
}

void vtkMocapAnimatedTakeReader::SetSkeleton(vtkAlgorithm* skeleton)
{
  if (Hold(this, this->Skeleton, skeleton))
  {
    this->Connect();
  }
}

void vtkMocapAnimatedTakeReader::SetBodyJoints(vtkAlgorithm* bodyJoints)
{
  if (Hold(this, this->BodyJoints, bodyJoints))
  {
    this->Connect();
  }
}

void vtkMocapAnimatedTakeReader::Connect()
{
  // ParaView updates the sub-proxies' pipeline information by themselves: each has an input.
  vtkAlgorithmOutput* take = this->Reader ? this->Reader->GetOutputPort(0) : nullptr;
  if (this->Skeleton)
  {
    this->Skeleton->SetInputConnection(take);
  }
  if (this->BodyJoints)
  {
    this->BodyJoints->SetInputConnection(take);
  }
  this->Modified();
}

vtkMTimeType vtkMocapAnimatedTakeReader::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Reader)
  {
    time = std::max(time, this->Reader->GetMTime());
  }
  if (this->Skeleton)
  {
    time = std::max(time, this->Skeleton->GetMTime());
  }
  if (this->BodyJoints)
  {
    time = std::max(time, this->BodyJoints->GetMTime());
  }
  return time;
}

int vtkMocapAnimatedTakeReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkMocapAnimatedTakeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Reader || !this->Skeleton)
  {
    vtkErrorMacro("no " << (this->Reader ? "Skeleton" : "Reader") << " is set");
    return 0;
  }
  // The file is read here, once (as a reader parses in RequestInformation), so that the
  // Skeleton can take the frame times from the take even where the Reader publishes no take
  // information keys; later time requests re-execute the Skeleton only.
  if (!this->Reader->GetExecutive()->Update(0))
  {
    return 0;
  }
  // Connections are set once each, to what they already are on a re-run: setting one anew
  // would modify the Skeleton and so this reader on every request.
  this->ShowsBodyJoints = false;
  if (this->BodyJoints && this->UseBodyJoints &&
    !HasBones(vtkPolyData::SafeDownCast(this->Reader->GetOutputDataObject(0))))
  {
    // A take without bones: the body model's joints when a body map recognises the take. Its
    // error (no map fits) is expected here and not shown; the Skeleton then shows the take.
    this->BodyJoints->SetInputConnection(this->Reader->GetOutputPort(0));
    vtkNew<vtkCallbackCommand> quiet;
    quiet->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
    const unsigned long a = this->BodyJoints->AddObserver(vtkCommand::ErrorEvent, quiet);
    const unsigned long b = this->BodyJoints->AddObserver(vtkCommand::WarningEvent, quiet);
    vtkExecutive* executive = this->BodyJoints->GetExecutive();
    const unsigned long c = executive->AddObserver(vtkCommand::ErrorEvent, quiet);
    const int ok = executive->Update(0);
    this->BodyJoints->RemoveObserver(a);
    this->BodyJoints->RemoveObserver(b);
    executive->RemoveObserver(c);
    auto* joints = vtkPolyData::SafeDownCast(this->BodyJoints->GetOutputDataObject(0));
    this->ShowsBodyJoints = ok && joints && joints->GetNumberOfPoints() > 0;
  }
  this->Skeleton->SetInputConnection(this->ShowsBodyJoints
      ? this->BodyJoints->GetOutputPort(0)
      : this->Reader->GetOutputPort(0));
  if (!this->Skeleton->GetExecutive()->UpdateInformation())
  {
    return 0;
  }
  vtkInformation* skeletonInfo = this->Skeleton->GetOutputInformation(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  outInfo->CopyEntry(skeletonInfo, vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->CopyEntry(skeletonInfo, vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

int vtkMocapAnimatedTakeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* skeleton = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* take = vtkPolyData::GetData(outputVector, 1);
  vtkTable* analog = vtkTable::GetData(outputVector, 2);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  int ok = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    ok = this->Skeleton->UpdateTimeStep(
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }
  else
  {
    ok = this->Skeleton->GetExecutive()->Update();
  }
  if (!ok)
  {
    return 0;
  }
  vtkDataObject* skeletonOut = this->Skeleton->GetOutputDataObject(0);
  skeleton->ShallowCopy(skeletonOut);
  if (skeletonOut->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    skeleton->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      skeletonOut->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }
  // The Skeleton's update brought the Reader up to date; its take and table are not re-read.
  take->ShallowCopy(this->Reader->GetOutputDataObject(0));
  if (this->Reader->GetNumberOfOutputPorts() > 1)
  {
    if (!this->Reader->GetExecutive()->Update(1))
    {
      return 0;
    }
    if (vtkTable* table = vtkTable::SafeDownCast(this->Reader->GetOutputDataObject(1)))
    {
      analog->ShallowCopy(table);
    }
  }
  return 1;
}

void vtkMocapAnimatedTakeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Reader: " << (this->Reader ? this->Reader->GetClassName() : "(none)") << "\n";
  os << indent << "Skeleton: " << (this->Skeleton ? this->Skeleton->GetClassName() : "(none)")
     << "\n";
  os << indent << "BodyJoints: "
     << (this->BodyJoints ? this->BodyJoints->GetClassName() : "(none)") << "\n";
  os << indent << "UseBodyJoints: " << this->UseBodyJoints << "\n";
  os << indent << "ShowsBodyJoints: " << this->ShowsBodyJoints << "\n";
}
