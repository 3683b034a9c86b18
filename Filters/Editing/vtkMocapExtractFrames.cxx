#include "vtkMocapExtractFrames.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMocapExtractFrames);

vtkMocapExtractFrames::vtkMocapExtractFrames() = default;

void vtkMocapExtractFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

bool vtkMocapExtractFrames::OutputInformation(const mocap::edit::FrameRange& r,
                                              mocap::edit::TakeInfo& info)
{
  info.Start += r.Begin / info.Rate;
  info.Frames = r.Count();
  return true;
}

bool vtkMocapExtractFrames::EditRange(const mocap::edit::Clip& input,
                                      const mocap::edit::FrameRange& r, mocap::edit::Clip& output,
                                      mocap::edit::EditReport& report, std::string& error)
{
  return mocap::edit::ExtractFrames(input, r, output, report, error);
}
