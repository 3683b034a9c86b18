#include "vtkMocapChartExport.h"

#include "MocapAtomicFile.h"

#include "vtkGL2PSExporter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPDFExporter.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>

#include <stdlib.h> // mkstemp
#include <unistd.h> // close

vtkStandardNewMacro(vtkMocapChartExport);

namespace
{
std::string LowerExtension(const std::string& path)
{
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool NonEmptyFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in.good() && in.tellg() > 0;
}
} // namespace

bool vtkMocapChartExport::IsWritable(const std::string& path)
{
  const std::string ext = LowerExtension(path);
  return ext == "png" || ext == "svg" || ext == "pdf";
}

std::string vtkMocapChartExport::Write(vtkRenderWindow* window, const std::string& path)
{
  if (!window)
  {
    return path + ": no window to write";
  }
  const std::string ext = LowerExtension(path);
  if (!IsWritable(path))
  {
    return path + ": unknown picture format (use .png, .svg or .pdf)";
  }
  window->Render();
  std::string error;
  const bool ok = mocap::WriteAtomically(
    path,
    [&](const std::string& temporary, std::string& why) {
      if (ext == "png")
      {
        // The window was just rendered: read its back buffer as it is (no second render).
        vtkNew<vtkWindowToImageFilter> grab;
        grab->SetInput(window);
        grab->SetInputBufferTypeToRGB();
        grab->ReadFrontBufferOff();
        grab->ShouldRerenderOff();
        grab->Update();
        vtkNew<vtkPNGWriter> writer;
        writer->SetInputConnection(grab->GetOutputPort());
        // zlib's fastest level: still lossless, a few times faster than the default (5) for
        // files about 1.3 times as large.
        writer->SetCompressionLevel(1);
        writer->SetFileName(temporary.c_str());
        writer->Write();
        if (writer->GetErrorCode() != 0)
        {
          why = "cannot write the PNG";
          return false;
        }
        return true;
      }
      if (ext == "pdf")
      {
        vtkNew<vtkPDFExporter> exporter;
        exporter->SetRenderWindow(window);
        exporter->SetFileName(temporary.c_str());
        exporter->Write();
      }
      else
      {
        // GL2PS appends the extension to the prefix it is given, so it cannot write into the
        // atomic temporary itself (a /proc/self/fd name): it writes a private side file in
        // the temporary folder whose bytes are then copied into the temporary.
        char side[] = "/tmp/mocap-chart-XXXXXX";
        const int fd = ::mkstemp(side);
        if (fd < 0)
        {
          why = "cannot make a file for the SVG exporter";
          return false;
        }
        ::close(fd);
        const std::string prefix = side;
        vtkNew<vtkGL2PSExporter> exporter;
        exporter->SetRenderWindow(window);
        exporter->SetFileFormatToSVG();
        exporter->CompressOff();
        exporter->SetSortToOff();
        exporter->DrawBackgroundOn();
        exporter->TextAsPathOff();
        exporter->SetFilePrefix(prefix.c_str());
        exporter->Write();
        bool copied = false;
        {
          std::ifstream in(prefix + ".svg", std::ios::binary);
          std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
          if (in && out)
          {
            out << in.rdbuf();
            out.flush();
            copied = static_cast<bool>(out);
          }
        }
        std::remove((prefix + ".svg").c_str());
        std::remove(prefix.c_str());
        if (!copied)
        {
          why = "the SVG exporter wrote nothing";
          return false;
        }
      }
      if (!NonEmptyFile(temporary))
      {
        why = "the " + ext + " exporter wrote nothing";
        return false;
      }
      return true;
    },
    error);
  return ok ? std::string() : path + ": " + error;
}

void vtkMocapChartExport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
