#include "MocapApplication.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <iostream>
#include <mutex>

#include <unistd.h>

namespace mocap
{
namespace app
{
namespace
{
std::string ProgramName = "mocap";
std::string LastError;
std::mutex LastErrorMutex; // mocap-editor reads a take on a second thread

// VTK messages look like "ERROR: In file.cxx, line 73\nvtkClass (0x1234): the message\n\n";
// keep only "the message".
std::string StripVTKPreamble(const char* text)
{
  std::string message = text ? text : "";
  const std::size_t object = message.find("): ");
  if (object != std::string::npos)
  {
    message = message.substr(object + 3);
  }
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

class OneLineOutputWindow : public vtkOutputWindow
{
public:
  static OneLineOutputWindow* New();
  vtkTypeMacro(OneLineOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    const std::string message = StripVTKPreamble(text);
    // The executive repeats every algorithm failure in its own words; the first is the one
    // that names the file.
    if (message.find("Algorithm ") == 0 && message.find("returned failure") != std::string::npos)
    {
      return;
    }
    const std::lock_guard<std::mutex> lock(LastErrorMutex);
    if (LastError.empty())
    {
      LastError = message;
    }
  }
  void DisplayWarningText(const char* text) override
  {
    std::cerr << ProgramName << ": warning: " << StripVTKPreamble(text) << "\n";
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override { std::cerr << (text ? text : ""); }
};
vtkStandardNewMacro(OneLineOutputWindow);
} // namespace

std::string LastVTKError()
{
  const std::lock_guard<std::mutex> lock(LastErrorMutex);
  return LastError;
}

void ClearVTKError()
{
  const std::lock_guard<std::mutex> lock(LastErrorMutex);
  LastError.clear();
}

int Run(CLI::App& cli, int argc, char** argv, const std::function<void()>& body)
{
  ProgramName = cli.get_name();
  vtkNew<OneLineOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  // VTK also logs every error through its logger on stderr; the output window above is the
  // one channel users see.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  try
  {
    cli.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return cli.exit(e);
  }
  catch (const CLI::CallForAllHelp& e)
  {
    return cli.exit(e);
  }
  catch (const CLI::CallForVersion& e)
  {
    return cli.exit(e);
  }
  catch (const CLI::ParseError& e)
  {
    std::cerr << ProgramName << ": " << e.what() << "\n"
              << "Run with --help for more information.\n";
    return BadUsage;
  }
  try
  {
    body();
  }
  catch (const UsageError& e)
  {
    std::cerr << ProgramName << ": " << e.what() << "\n";
    return BadUsage;
  }
  catch (const InputError& e)
  {
    std::cerr << ProgramName << ": " << e.what() << "\n";
    return BadInput;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << ProgramName << ": out of memory\n";
    return BadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << ProgramName << ": " << e.what() << "\n";
    return BadInput;
  }
  std::cout.flush();
  if (!std::cout)
  {
    std::cerr << ProgramName << ": cannot write to standard output\n";
    return BadInput;
  }
  return Success;
}

vtkStandardNewMacro(TerminalProgress);

TerminalProgress::TerminalProgress()
  : Enabled(::isatty(STDERR_FILENO) == 1)
{
}

void TerminalProgress::Execute(vtkObject*, unsigned long event, void* data)
{
  if (!this->Enabled || event != vtkCommand::ProgressEvent || !data)
  {
    return;
  }
  const double fraction = *static_cast<double*>(data);
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (percent == this->LastPercent)
  {
    return;
  }
  this->LastPercent = percent;
  constexpr int width = 30;
  const int filled = percent * width / 100;
  std::string bar(filled, '#');
  bar.append(width - filled, ' ');
  std::fprintf(stderr, "\r%s [%s] %3d%%", this->Label.c_str(), bar.c_str(), percent);
  std::fflush(stderr);
  this->Drawn = true;
}

void TerminalProgress::Finish()
{
  if (this->Drawn)
  {
    std::fprintf(stderr, "\n");
    this->Drawn = false;
    this->LastPercent = -1;
  }
}
} // namespace app
} // namespace mocap
