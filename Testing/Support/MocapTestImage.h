// Image tests: render a window, compare it with a baseline PNG under an explicit threshold.
// Header-only; a test that includes it links VTK::RenderingCore, VTK::IOImage and
// VTK::ImagingCore. Without a display (DISPLAY unset) the test is skipped: Debian's VTK aborts
// the process when it cannot open one.
#ifndef MocapTestImage_h
#define MocapTestImage_h

#include "MocapTestSupport.h"

#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

/// Skip the current test when there is no X display to render on.
#define MOCAP_DISPLAY_OR_SKIP()                                                                  \
  if (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY"))                                       \
  {                                                                                              \
    GTEST_SKIP() << "no DISPLAY: run the image tests under xvfb-run";                            \
  }

namespace mocap
{
namespace testing
{
/**
 * Compare `image` with the baseline `baselinePath` (a PNG). The picture is always written to
 * the temporary folder as `<name>.png` so it can be looked at (and copied as a new baseline
 * after it was looked at). Returns the vtkImageDifference thresholded error (mean colour
 * difference per pixel after its 2-pixel shift search), or -1 when the baseline is missing or
 * of another size.
 */
inline double CompareWithBaseline(
  vtkImageData* image, const std::string& baselinePath, const std::string& name)
{
  const std::string written = TemporaryFile(name + ".png");
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(written.c_str());
  writer->Write();
  if (!std::ifstream(baselinePath).good())
  {
    return -1.0;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baselinePath.c_str());
  reader->Update();
  int a[3], b[3];
  image->GetDimensions(a);
  reader->GetOutput()->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1])
  {
    return -1.0;
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(image);
  difference->SetImageData(reader->GetOutput());
  difference->Update();
  return difference->GetThresholdedError();
}

/// Capture a render window's colour buffer (RGB).
inline vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}
} // namespace testing
} // namespace mocap

#endif
