// The project's one way to replace a file: every writer and program goes through it.
//
// A new file is written under a temporary name in the target's folder and renamed over the
// target only when it is complete and on disk, so a reader (or a kill, or a full disk) never
// leaves a half-written or missing target. Documentation/DataSafety.md states the guarantees.
//
// How to use it:
//  * A writer that produces a stream (CSV, TRC, key-frame tables):
//        std::string error;
//        bool ok = mocap::WriteStreamAtomically(path,
//          [&](std::ostream& out, std::string& why) { out << text; return true; }, error);
//    Stream failures (disk full, file-size limit) are detected; `error` names the cause.
//  * A writer whose library creates the file by name (HDF5, vtkPNGWriter):
//        mocap::AtomicFile file;
//        if (!file.Open(path, error)) ...;
//        library_create(file.TemporaryPath());   // write it, close it
//        if (!file.Commit(error)) ...;           // destroying without Commit keeps the target
//    or the one-call form mocap::WriteAtomically(path, [](const std::string& temporary,
//    std::string& why) { ...; return ok; }, error).
//  * A read-modify-write writer (HDF5 add-take, mocap-db add) passes AtomicFile::LockTarget to
//    Open() BEFORE it reads the old file: the advisory lock is held until Commit() or the
//    AtomicFile is destroyed, so concurrent writers of the same target take turns.
// Messages in `error` do not repeat the target's name; callers prefix it ("<file>: <error>").
#ifndef MocapAtomicFile_h
#define MocapAtomicFile_h

#include "MocapVTKCommonCoreModule.h" // for export macro

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

namespace mocap
{
/**
 * One atomic replacement of one file.
 *
 * Open() checks the target (a regular file or absent; not a folder, pipe or device; writable:
 * a file without any write permission bit is refused even for root; a symbolic link is
 * followed to the file it names, which is replaced and the link kept), removes stale
 * temporaries that killed writers left in the folder, and creates the temporary with
 * `O_CREAT|O_EXCL|O_NOFOLLOW` (a planted file or link is never followed or reused) under a
 * fixed-length name, `.mocap-tmp-XXXXXXXX` (19 bytes), so that any file name the file system
 * allows can be written. The temporary is locked (flock) while it lives; a later Open() in
 * the same folder removes temporaries that are unlocked and older than StaleSeconds.
 *
 * Commit() checks that the temporary's name still refers to the file created, fsyncs it,
 * gives it the old target's mode and owner (or the umask's mode for a new file), renames it
 * over the target and fsyncs the folder. Every write, sync and rename is checked.
 */
class MOCAPVTKCOMMONCORE_EXPORT AtomicFile
{
public:
  enum Locking
  {
    NoLock = 0,
    /// Hold an advisory lock on the target from Open() to Commit() (read-modify-write).
    LockTarget = 1
  };

  /// A temporary older than this (and not locked by a live writer) is stale.
  static constexpr int StaleSeconds = 10;
  /// Open() with LockTarget waits at most this long for another writer.
  static constexpr int LockWaitSeconds = 600;

  AtomicFile() = default;
  /// Removes an uncommitted temporary and releases the lock.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Prepare to replace `target`; see the class comment. False and `error` on a problem.
  bool Open(const std::string& target, std::string& error, Locking locking = NoLock);

  /// The open temporary file, for writers that stream into it (see Write()).
  int Descriptor() const { return this->Fd; }
  /**
   * A path that opens the temporary file itself (`/proc/self/fd/N` where /proc is mounted,
   * so a name swapped in the folder is not followed), for libraries that create files by
   * name. They may truncate and rewrite it; they must close it before Commit().
   */
  const std::string& TemporaryPath() const { return this->OpenPath; }
  /// The name of the temporary in the target's folder (for messages and tests).
  const std::string& TemporaryName() const { return this->TempName; }
  /// The file that will be replaced (the file a symbolic link named, if it was one).
  const std::string& Target() const { return this->ResolvedTarget; }
  /// Whether the target existed when Open() ran.
  bool TargetExisted() const { return this->Existed; }

  /// Write all of `data` at the current offset, retrying short writes; false and `error`
  /// (e.g. "No space left on device") when the system refuses.
  bool Write(const void* data, std::size_t size, std::string& error);

  /// Flush, keep permissions, rename over the target, flush the folder. See the class comment.
  bool Commit(std::string& error);

  /// Remove the temporary and release the lock now (the destructor does it too).
  void Abandon();

  /**
   * Whether Commit() fsyncs the new file and its folder (default true), for the whole
   * process. A caller that writes many files and then makes them durable at once (the take
   * database: one syncfs before its catalog names them) turns it off around those writes;
   * the rename stays atomic, only durability after a power cut is deferred to that caller.
   */
  static void SetSyncOnCommit(bool sync);
  static bool GetSyncOnCommit();

private:
  void Close();

  std::string ResolvedTarget;
  std::string Folder;
  std::string Name;
  std::string TempName;
  std::string OpenPath;
  int DirFd = -1;
  int Fd = -1;
  int LockFd = -1;
  bool Existed = false;
  unsigned long long TargetMode = 0;
  unsigned long long TargetUid = 0;
  unsigned long long TargetGid = 0;
  unsigned long long TempDevice = 0;
  unsigned long long TempInode = 0;
};

/**
 * Replace `target` with what `write` puts into the stream. `write` returns false (setting
 * its `error`) to abandon; a stream failure abandons too, with the system's reason.
 */
MOCAPVTKCOMMONCORE_EXPORT bool WriteStreamAtomically(const std::string& target,
  const std::function<bool(std::ostream& out, std::string& error)>& write, std::string& error,
  AtomicFile::Locking locking = AtomicFile::NoLock);

/**
 * Replace `target` with the file that `write(temporaryPath)` creates and fills (for code that
 * opens files by name; see AtomicFile::TemporaryPath()).
 */
MOCAPVTKCOMMONCORE_EXPORT bool WriteAtomically(const std::string& target,
  const std::function<bool(const std::string& temporaryPath, std::string& error)>& write,
  std::string& error, AtomicFile::Locking locking = AtomicFile::NoLock);

/**
 * Write all `size` bytes of `data` to the descriptor `fd` (a file or a pipe), retrying short
 * and interrupted writes; false and `error` (the system's reason, e.g. "writing failed: No
 * space left on device") when the system refuses.
 */
MOCAPVTKCOMMONCORE_EXPORT bool WriteAll(
  int fd, const void* data, std::size_t size, std::string& error);

/// Whether `fileName` (no folder) is the name of one of AtomicFile's temporaries or locks.
MOCAPVTKCOMMONCORE_EXPORT bool IsAtomicFileLitter(const std::string& fileName);
} // namespace mocap

#endif
