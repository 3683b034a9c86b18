#include "vtkMocapRemoveFrames.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMocapRemoveFrames);

vtkMocapRemoveFrames::vtkMocapRemoveFrames() = default;

void vtkMocapRemoveFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Align: " << this->Align << "\n";
}

bool vtkMocapRemoveFrames::OutputInformation(const mocap::edit::FrameRange& r,
                                             mocap::edit::TakeInfo& info)
{
  if (r.Count() >= info.Frames)
  {
    return false; // nothing would be left
  }
  if (r.Begin == 0)
  {
    info.Start += r.End / info.Rate;
  }
  info.Frames -= r.Count();
  return true;
}

bool vtkMocapRemoveFrames::EditRange(const mocap::edit::Clip& input,
                                     const mocap::edit::FrameRange& r, mocap::edit::Clip& output,
                                     mocap::edit::EditReport& report, std::string& error)
{
  mocap::edit::EditSettings settings;
  settings.BlendFrames = this->BlendFrames;
  settings.Align = this->Align;
  return mocap::edit::RemoveFrames(input, r, settings, output, report, error);
}
