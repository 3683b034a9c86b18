/**
 * @class   vtkMocapBatch
 * @brief   Runs one action over many takes: serially, on several threads, and across the ranks
 *          of VTK's MPI controller, with the same results.
 *
 * Input: the items (AddItem: a name, a size in bytes used to share the work out, and a
 * checksum of the item's source used to resume) and, from C++, the action: a function that
 * processes one item and names the output file it wrote (inside OutputDirectory), or returns
 * false with a message. The same list must be given on every rank.
 *
 * Work sharing: items go to ranks by size (mocap::batch::AssignBySize); on each rank, Threads
 * threads (default 1) take that rank's items in turn. Outputs depend only on their item, so
 * they are byte-identical whatever the number of ranks and threads.
 *
 * Output, on rank 0 only: `<OutputDirectory>/batch.json`, one entry per item in the order
 * given (name, status "done" / "skipped" / "failed", output, message), with no times in it,
 * so it is byte-identical between a serial and an MPI run; Run() returns the number of failed
 * items on rank 0. A failing item is reported and the others go on.
 *
 * Resume (default on): after an item succeeds a marker `<OutputDirectory>/.done/<item>` holds
 * its checksum and output; a later run skips an item whose marker matches and whose output
 * exists.
 *
 * Progress: rank 0 writes one line per finished item to stderr ("batch: 12/40 done, 1 failed,
 * 3 skipped") when Verbose is on (default).
 *
 * Controller: SetController; by default the global controller, and when there is none a
 * serial one. InitializeMPI() sets up MPI when the program was started by mpirun (and a
 * serial controller otherwise), so the same command runs with and without MPI.
 */
#ifndef vtkMocapBatch_h
#define vtkMocapBatch_h

#include "MocapVTKParallelBatchModule.h" // for export macro
#include "vtkObject.h"

#include <cstdint>    // for std::uint64_t
#include <functional> // for std::function
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkMultiProcessController;

class MOCAPVTKPARALLELBATCH_EXPORT vtkMocapBatch : public vtkObject
{
public:
  static vtkMocapBatch* New();
  vtkTypeMacro(vtkMocapBatch, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The controller (null: the global one, or serial).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  vtkSetStringMacro(OutputDirectory);
  vtkGetStringMacro(OutputDirectory);
  vtkSetClampMacro(Threads, int, 1, 1024);
  vtkGetMacro(Threads, int);
  vtkSetMacro(Resume, bool);
  vtkGetMacro(Resume, bool);
  vtkBooleanMacro(Resume, bool);
  vtkSetMacro(Verbose, bool);
  vtkGetMacro(Verbose, bool);
  vtkBooleanMacro(Verbose, bool);
  ///@}

  void AddItem(const std::string& name, std::uint64_t size, const std::string& checksum);
  void ClearItems();
  int GetNumberOfItems() const { return static_cast<int>(this->Items.size()); }

#ifndef __VTK_WRAP__
  /// Process item `index`; set `output` (a file name inside OutputDirectory) or `error`.
  using Action = std::function<bool(int index, std::string& output, std::string& error)>;
  void SetAction(Action action) { this->Work = std::move(action); }
#endif

  /**
   * Run the action over every item (collective: call on every rank). Returns the number of
   * failed items on rank 0 (0 on other ranks), or -1 when the run could not start (the
   * output folder cannot be made).
   */
  int Run();

  /// After Run(), on rank 0: "done", "skipped" or "failed" for item `i`.
  std::string GetStatus(int i) const;
  std::string GetMessage(int i) const;

  /**
   * Start MPI when the process was launched by mpirun/mpiexec (OpenMPI, MPICH or PMIx
   * environment), else make a serial controller; either becomes the global controller.
   * Call once at the start of main; FinalizeMPI() at the end.
   */
  static vtkMultiProcessController* InitializeMPI(int* argc, char*** argv);
  static void FinalizeMPI();

protected:
  vtkMocapBatch();
  ~vtkMocapBatch() override;

  vtkMultiProcessController* Controller = nullptr;
  char* OutputDirectory = nullptr;
  int Threads = 1;
  bool Resume = true;
  bool Verbose = true;

private:
  vtkMocapBatch(const vtkMocapBatch&) = delete;
  void operator=(const vtkMocapBatch&) = delete;

  struct Item
  {
    std::string Name;
    std::uint64_t Size = 0;
    std::string Checksum;
  };
  struct Result
  {
    std::string Status;
    std::string Output;
    std::string Message;
  };
  std::vector<Item> Items;
  std::vector<Result> Results;
#ifndef __VTK_WRAP__
  Action Work;
#endif
};

#endif
