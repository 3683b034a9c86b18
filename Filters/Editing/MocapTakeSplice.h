// Edits of whole takes, shared by the edit filters (vtkMocapExtractFrames ...) and by
// vtkMocapEditList: each builds a new take (and its analog table) from frame ranges of its
// inputs, and carries everything that belongs to those frames along: point data, per-frame
// field data (e.g. BVH:Motion), events (moved with their frames, or dropped with a note), the
// analog channels at their own rate, the C3D parameters that count frames or list events, and
// a line in the take's `History`. Seams are re-interpolated over a blend window. Nothing is
// changed in the inputs: arrays that pass through unchanged are shared, everything else is new.
#ifndef MocapTakeSplice_h
#define MocapTakeSplice_h

#include "MocapEditKernels.h"
#include "MocapVTKFiltersEditingModule.h" // for export macro

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPolyData;
class vtkTable;

namespace mocap
{
namespace edit
{
/// A take and its analog channels (a vtkTable as vtkMocapC3DReader gives, or null).
struct Clip
{
  vtkSmartPointer<vtkPolyData> Take;
  vtkSmartPointer<vtkTable> Analog;
};

/// Field-data name of the edit history: one string per edit, oldest first.
constexpr const char* HistoryArray = "History";

struct EditSettings
{
  /// Frames re-interpolated on each side of a seam (0: none).
  long long BlendFrames = 10;
  /// Paste and append: move the clip (and the rest of the destination after it) so that its
  /// root continues from the destination's root position and heading.
  bool Align = true;
};

/// What an edit reports besides its result: notes (dropped events, resampling) for warnings.
struct EditReport
{
  std::vector<std::string> Notes;
  /// The output frames where a seam was blended (first frame after each join).
  std::vector<long long> Seams;
};

/// The frames [range) of `in`. StartTime moves with the first frame kept.
MOCAPVTKFILTERSEDITING_EXPORT bool ExtractFrames(const Clip& in, const FrameRange& range, Clip& out,
                                                 EditReport& report, std::string& error);

/// `in` without the frames [range); the seam where it closes up is blended.
MOCAPVTKFILTERSEDITING_EXPORT bool RemoveFrames(const Clip& in, const FrameRange& range,
                                                const EditSettings& settings, Clip& out,
                                                EditReport& report, std::string& error);

/**
 * `clip` inserted into `destination` before frame `at` (0..frames; frames appends). The clip
 * must have the same joints; one at another frame rate is resampled first (with a note). Both
 * seams are blended.
 */
MOCAPVTKFILTERSEDITING_EXPORT bool InsertTake(const Clip& destination, const Clip& clip,
                                              long long at, const EditSettings& settings, Clip& out,
                                              EditReport& report, std::string& error);

/// `in` resampled to `rate` Hz over the same duration (positions cubic, orientations slerp).
MOCAPVTKFILTERSEDITING_EXPORT bool ResampleTake(const Clip& in, double rate, Clip& out,
                                                EditReport& report, std::string& error);

/**
 * "" when `a` and `b` have the same joints (names and parents, in order) and orientations
 * alike; otherwise a sentence naming the joints that differ.
 */
MOCAPVTKFILTERSEDITING_EXPORT std::string CompareSkeletons(vtkPolyData* a, vtkPolyData* b);

/// Append `line` to the take's History (the take's own array is replaced, not changed).
MOCAPVTKFILTERSEDITING_EXPORT void AppendHistory(vtkPolyData* take, const std::string& line);
/// The take's History lines.
MOCAPVTKFILTERSEDITING_EXPORT std::vector<std::string> History(vtkPolyData* take);

/**
 * True when field-data array `name` with `tuples` tuples is per-frame in a take of `frames`
 * frames: it has one tuple per frame (frames > 1) and is not one of the take's per-joint
 * arrays (JointNames, JointParents, BVH:Offsets, BVH:Channels, BVH:EndSite), the History, an
 * event list (Event*) or a C3D parameter (C3D:*).
 */
MOCAPVTKFILTERSEDITING_EXPORT bool IsPerFrameFieldArray(const std::string& name, long long tuples,
                                                        long long frames);

/**
 * Re-interpolate `window` of `take` for all joints (Valid 2) with the gap filler of
 * Filters/Interpolation in its frame-range mode (linear positions, slerp orientations).
 */
MOCAPVTKFILTERSEDITING_EXPORT bool BlendSeam(vtkPolyData* take, const FrameRange& window,
                                             std::string& error);
} // namespace edit
} // namespace mocap

#endif
