#include "MocapTestSupport.h"

#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mocap
{
namespace testing
{
namespace
{
// Collects VTK's error and warning output; a test that did not expect any fails.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override { this->Record("ERROR: ", text); }
  void DisplayWarningText(const char* text) override { this->Record("Warning: ", text); }
  void DisplayGenericWarningText(const char* text) override { this->Record("Warning: ", text); }

  void Record(const char* kind, const char* text)
  {
    const std::string message = std::string(kind) + (text ? text : "");
    if (this->Expecting > 0)
    {
      this->Collected.push_back(message);
    }
    else
    {
      ADD_FAILURE() << "unexpected VTK message: " << message;
    }
  }

  int Expecting = 0;
  std::vector<std::string> Collected;
};
vtkStandardNewMacro(CollectingOutputWindow);

CollectingOutputWindow* Window()
{
  static vtkSmartPointer<CollectingOutputWindow> window = []
  {
    auto w = vtkSmartPointer<CollectingOutputWindow>::New();
    vtkOutputWindow::SetInstance(w);
    return w;
  }();
  return window;
}

std::string EnvironmentOr(const char* name, const std::string& fallback)
{
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : fallback;
}
} // namespace

void InstallVTKMessageCheck()
{
  Window();
}

ExpectVTKMessages::ExpectVTKMessages()
{
  Window()->Expecting++;
  Window()->Collected.clear();
}

ExpectVTKMessages::~ExpectVTKMessages()
{
  Window()->Expecting--;
}

const std::vector<std::string>& ExpectVTKMessages::Messages() const
{
  return Window()->Collected;
}

std::string ExpectVTKMessages::Text() const
{
  std::ostringstream s;
  for (const auto& m : this->Messages())
  {
    s << m << "\n";
  }
  return s.str();
}

std::string CorpusDir()
{
  return EnvironmentOr("MOCAP_DATA_DIR", MOCAP_DEFAULT_DATA_DIR);
}

std::string CorpusFile(const std::string& relative)
{
  const std::string dir = CorpusDir();
  if (dir.empty())
  {
    return std::string();
  }
  const std::filesystem::path path = std::filesystem::path(dir) / relative;
  return std::filesystem::is_regular_file(path) ? path.string() : std::string();
}

std::string ProjectDataFile(const std::string& relative)
{
  return (std::filesystem::path(EnvironmentOr("MOCAP_SOURCE_DIR", MOCAP_DEFAULT_SOURCE_DIR)) /
          "Data" / relative)
    .string();
}

std::string TemporaryFile(const std::string& name)
{
  const std::filesystem::path dir = EnvironmentOr("MOCAP_TEMP_DIR", MOCAP_DEFAULT_TEMP_DIR);
  std::filesystem::create_directories(dir);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string prefix =
    info ? std::string(info->test_suite_name()) + "_" + info->name() + "_" : std::string();
  const std::filesystem::path path = dir / (prefix + name);
  std::error_code ignored;
  std::filesystem::remove_all(path, ignored);
  return path.string();
}

std::string WriteTemporaryFile(const std::string& name, const std::string& content)
{
  const std::string path = TemporaryFile(name);
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

double Correlation(const std::vector<double>& a, const std::vector<double>& b)
{
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}
} // namespace testing
} // namespace mocap
