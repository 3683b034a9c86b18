/**
 * @class   vtkMocapEditList
 * @brief   A list of edits applied to a source take, with undo and redo and one clipboard.
 *
 * Give it a source take (and optionally its analog table) with SetSource; then apply edits.
 * Each edit makes a new state (take, analog table, clipboard) from the current one; the states
 * are kept, so Undo and Redo move between them any number of steps and give back each earlier
 * take bit for bit. A new edit after an Undo drops the steps that could have been redone.
 *
 * Edits (ranges "A:B" are frames A up to, not including, B; A, B and AT are frame numbers from
 * 0, or times in seconds with an `s` suffix, in the take's own time as events use):
 * - Copy(range): the clipboard gets those frames; the take is unchanged.
 * - Cut(range): the clipboard gets those frames and they are removed; the seam is blended.
 * - Trim(range): only those frames are kept (the rest is dropped).
 * - Paste(at): the clipboard is inserted before frame AT (the take's length appends).
 * - PasteTake(at, take, analog, label) / Append(take, analog, label): another take inserted
 *   before AT / at the end; `label` (e.g. its file name) is what ToText() writes for it.
 * - Resample(hz): a new frame rate over the same duration.
 * - Fill(range): those frames of every joint re-interpolated from the frames around them
 *   (vtkMocapGapFill's frame-range mode with its default method), marked Valid 2; the range
 *   needs a frame before and after it.
 * - ApplyAction(text): one action in mocap-edit's language ("cut 120:240", "paste 2.5s",
 *   "resample 60", "fill 120:240", "paste 300 FILE", "append FILE"; the FILE forms need a
 *   clip loader, C++ only). ApplyActions(text) applies several (one a line, or separated by
 *   ';') all or nothing.
 *
 * A failed edit changes nothing and returns false; GetLastError() says why in one sentence
 * (a range beyond the take, a reversed range, an unknown action, a paste with an empty
 * clipboard, takes with different joints). GetLastNotes() lists what an edit reported
 * (dropped events, a resampled clip).
 *
 * Each state's take carries its History (field data, one line per edit). The takes this class
 * returns are shared with its states: do not modify them (copy first).
 *
 * Settings: BlendFrames (5: frames re-interpolated on each side of a seam), Align (true: a
 * pasted or appended clip is turned and moved horizontally to continue from the take's root
 * position and heading, and the frames after it follow; false inserts it as it is).
 */
#ifndef vtkMocapEditList_h
#define vtkMocapEditList_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector
#ifndef __VTK_WRAP__
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include <functional>        // for std::function
#endif

class vtkPolyData;
class vtkTable;

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapEditList : public vtkObject
{
public:
  static vtkMocapEditList* New();
  vtkTypeMacro(vtkMocapEditList, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Frames re-interpolated on each side of a seam (default 10).
  vtkSetClampMacro(BlendFrames, int, 0, 100000);
  vtkGetMacro(BlendFrames, int);
  ///@}

  ///@{
  /// Align pasted and appended clips to the take's root (default true).
  vtkSetMacro(Align, bool);
  vtkGetMacro(Align, bool);
  vtkBooleanMacro(Align, bool);
  ///@}

  /**
   * Start a new list on `take` (and `analog`, may be null): no steps, empty clipboard. Returns
   * false (and keeps the old list) when `take` is not a take.
   */
  bool SetSource(vtkPolyData* take, vtkTable* analog);
  bool SetSource(vtkPolyData* take) { return this->SetSource(take, nullptr); }

  ///@{
  /// The edits; see the class description. Each returns false and changes nothing on failure.
  bool Copy(const char* range);
  bool Cut(const char* range);
  bool Trim(const char* range);
  bool Paste(const char* at);
  bool Fill(const char* range);
  bool PasteTake(const char* at, vtkPolyData* take, vtkTable* analog, const char* label);
  bool Append(vtkPolyData* take, vtkTable* analog, const char* label);
  bool Resample(double frameRate);
  bool ApplyAction(const char* action);
  bool ApplyActions(const char* actions);
  ///@}

  ///@{
  /// Undo or redo one step; false when there is nothing to undo or redo.
  bool Undo();
  bool Redo();
  bool CanUndo();
  bool CanRedo();
  ///@}

  /// Steps applied (the current state is after this many edits).
  int GetNumberOfSteps();
  /// Steps that Redo can re-apply.
  int GetNumberOfRedoSteps();
  /// The action text of applied step i (0-based), e.g. "cut 120:240"; "" out of range.
  std::string GetStepText(int i);
  /// The applied steps as a list mocap-edit --list reads, one action a line.
  std::string ToText();

  /// The current take (the source before any edit); null before SetSource.
  vtkPolyData* GetOutput();
  /// The current analog table, or null.
  vtkTable* GetAnalogOutput();
  /// The clipboard's take, or null when it is empty.
  vtkPolyData* GetClipboard();

  /// Why the last edit failed ("" after a success).
  std::string GetLastError();
  /// The notes of the last successful edit.
  int GetNumberOfLastNotes();
  std::string GetLastNote(int i);
  /// The output frames where the last edit blended a seam.
  int GetNumberOfLastSeams();
  vtkIdType GetLastSeam(int i);

#ifndef __VTK_WRAP__
  /**
   * How the FILE forms of ApplyAction load a take: fill `take` (and `analog`, may stay null),
   * or return false with `error` naming the file and the problem.
   */
  using ClipLoader = std::function<bool(const std::string& file, vtkSmartPointer<vtkPolyData>& take,
                                        vtkSmartPointer<vtkTable>& analog, std::string& error)>;
  void SetClipLoader(const ClipLoader& loader);
#endif

protected:
  vtkMocapEditList();
  ~vtkMocapEditList() override;

  int BlendFrames = 10;
  bool Align = true;

private:
  vtkMocapEditList(const vtkMocapEditList&) = delete;
  void operator=(const vtkMocapEditList&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
