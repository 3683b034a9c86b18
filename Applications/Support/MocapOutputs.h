// What every program does with the files it writes: check them against its inputs, then
// replace each atomically (mocap::AtomicFile). Use these instead of writing files by hand:
//
//   mocap::app::CheckOutputs({ input }, { output, csv, keyFrames });   // before any work
//   ...
//   std::string error;
//   if (!mocap::app::WritePNG(image, output, error)) throw mocap::app::InputError(error);
//   if (!csv.empty() && !mocap::app::WriteTableCSV(table, csv, error)) throw ...;
//
// Errors from the writers are one line, "<file>: <problem>".
#ifndef MocapOutputs_h
#define MocapOutputs_h

#include <string>
#include <vector>

class vtkImageData;
class vtkTable;

namespace mocap
{
namespace app
{
/// Whether `a` and `b` name the same file: std::filesystem::equivalent when both exist (so
/// hard and symbolic links are caught), the same absolute, normalised path otherwise.
bool SameFile(const std::string& a, const std::string& b);

/**
 * Throw UsageError (exit 2) when an output is one of the inputs, or two outputs are one file
 * (issue 8: `mocap-index b.bvh b.png --csv b.bvh` overwrote its input). Empty names (options
 * not given) are skipped. `overwriteInputs`: outputs may be inputs (a program's explicit
 * --overwrite-input option); two outputs that are one file are refused all the same.
 * `optionNames` (parallel to `outputs`, may be shorter) names each output in the message.
 */
void CheckOutputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
  bool overwriteInputs = false, const std::vector<std::string>& optionNames = {});

/**
 * Write `table` as CSV, replacing `path` atomically: a header row of the column names, then one
 * row per table row. Numbers are the shortest text that reads back to the same double ("nan"
 * where not finite), strings are quoted where needed; a column of N > 1 components becomes N
 * columns `<name>[k]`. False and `error` ("<path>: <problem>") on failure.
 */
bool WriteTableCSV(vtkTable* table, const std::string& path, std::string& error);

/// Write `image` as PNG (vtkPNGWriter), replacing `path` atomically. False and `error`.
bool WritePNG(vtkImageData* image, const std::string& path, std::string& error);
} // namespace app
} // namespace mocap

#endif
