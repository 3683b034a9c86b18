// mocap-convert IN OUT: a take from one format to another, chosen by OUT's extension.
#include "MocapApplication.h"
#include "MocapOutputs.h"
#include "MocapTakeIO.h"

#include <algorithm>

int main(int argc, char** argv)
{
  CLI::App cli("Convert a take between formats; OUT's extension chooses the format (.h5 the "
               "native file, .csv a sensor table with one row per frame, ...).",
    "mocap-convert");
  std::string input;
  std::string output;
  bool overwriteInput = false;
  mocap::app::ReadOptions options;
  cli.add_option("IN", input, "the take to read")->required();
  cli.add_option("OUT", output, "the file to write (replaced atomically)")->required();
  mocap::app::AddReadOptions(cli, options);
  cli.add_flag("--overwrite-input", overwriteInput,
    "allow OUT to be the same file as IN (it is replaced only after a complete write)");
  return mocap::app::Run(cli, argc, argv, [&] {
    const auto writable = mocap::app::WritableExtensions();
    if (std::find(writable.begin(), writable.end(), mocap::app::Extension(output)) ==
      writable.end())
    {
      std::string known;
      for (const auto& e : writable)
      {
        known += (known.empty() ? "." : ", .") + e;
      }
      throw mocap::app::UsageError(
        output + ": cannot write '" + mocap::app::Extension(output) + "' files (writable: " +
        known + ")");
    }
    if (!overwriteInput && mocap::app::SameFile(input, output))
    {
      throw mocap::app::UsageError(output + ": is the input file; refusing to overwrite it "
                                            "(give --overwrite-input to allow that)");
    }
    mocap::app::LoadedTake loaded;
    std::string error;
    vtkNew<mocap::app::TerminalProgress> progress;
    progress->SetLabel("reading");
    bool ok = mocap::app::ReadTake(input, options, loaded, error, progress);
    progress->Finish();
    if (!ok)
    {
      throw mocap::app::InputError(error);
    }
    progress->SetLabel("writing");
    ok = mocap::app::WriteTake(loaded, output, error, progress);
    progress->Finish();
    if (!ok)
    {
      throw mocap::app::InputError(error);
    }
  });
}
