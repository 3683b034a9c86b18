#include "MocapAtomicFile.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <streambuf>
#include <thread>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mocap
{
namespace
{
constexpr const char TempPrefix[] = ".mocap-tmp-";
constexpr std::size_t TempRandom = 8;
constexpr const char LockPrefix[] = ".mocap-lock-";
constexpr std::size_t LockHash = 16;

std::string SystemError(const std::string& what, int code)
{
  return what + ": " + std::strerror(code);
}

std::string Octal(unsigned long long mode)
{
  char text[16];
  std::snprintf(text, sizeof(text), "%04llo", mode & 07777);
  return text;
}

std::string RandomName()
{
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937_64 generator(std::random_device{}() ^
    (static_cast<std::uint64_t>(::getpid()) << 32) ^
    static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::string name = TempPrefix;
  for (std::size_t i = 0; i < TempRandom; ++i)
  {
    name += alphabet[generator() % (sizeof(alphabet) - 1)];
  }
  return name;
}

std::string LockName(const std::string& target)
{
  // FNV-1a of the target's name: a fixed-length lock name for any target name.
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : target)
  {
    hash = (hash ^ c) * 1099511628211ull;
  }
  char text[LockHash + 1];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return std::string(LockPrefix) + text;
}

std::atomic<bool> SyncOnCommit{ true };

bool IsTemporaryName(const char* name)
{
  const std::size_t prefix = sizeof(TempPrefix) - 1;
  return std::strncmp(name, TempPrefix, prefix) == 0 && std::strlen(name) == prefix + TempRandom;
}

// Remove the temporaries of writers that died: unlocked, ours, and not touched for a while.
void RemoveStaleTemporaries(int dirFd)
{
  const int listFd = ::openat(dirFd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (listFd < 0)
  {
    return;
  }
  DIR* dir = ::fdopendir(listFd);
  if (!dir)
  {
    ::close(listFd);
    return;
  }
  std::vector<std::string> candidates;
  while (const dirent* entry = ::readdir(dir))
  {
    if (IsTemporaryName(entry->d_name))
    {
      candidates.emplace_back(entry->d_name);
    }
  }
  ::closedir(dir);
  const auto now = std::chrono::system_clock::now();
  for (const std::string& name : candidates)
  {
    const int fd = ::openat(dirFd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
    {
      continue;
    }
    struct stat info;
    if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_uid == ::geteuid() &&
      ::flock(fd, LOCK_EX | LOCK_NB) == 0)
    {
      const auto modified = std::chrono::system_clock::from_time_t(info.st_mtime);
      struct stat now_info;
      if (now - modified > std::chrono::seconds(AtomicFile::StaleSeconds) &&
        ::fstatat(dirFd, name.c_str(), &now_info, AT_SYMLINK_NOFOLLOW) == 0 &&
        now_info.st_ino == info.st_ino && now_info.st_dev == info.st_dev)
      {
        ::unlinkat(dirFd, name.c_str(), 0);
      }
    }
    ::close(fd);
  }
}

// A streambuf that writes through AtomicFile::Write and keeps the first failure.
class AtomicBuffer : public std::streambuf
{
public:
  explicit AtomicBuffer(AtomicFile& file)
    : File(file)
    , Buffer(1 << 20)
  {
    this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size());
  }
  const std::string& Error() const { return this->Failure; }

protected:
  int_type overflow(int_type c) override
  {
    if (!this->Drain())
    {
      return traits_type::eof();
    }
    if (!traits_type::eq_int_type(c, traits_type::eof()))
    {
      *this->pptr() = traits_type::to_char_type(c);
      this->pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return this->Drain() ? 0 : -1; }
  std::streamsize xsputn(const char* data, std::streamsize size) override
  {
    if (size >= static_cast<std::streamsize>(this->Buffer.size()))
    {
      if (!this->Drain() || !this->Put(data, static_cast<std::size_t>(size)))
      {
        return 0;
      }
      return size;
    }
    return std::streambuf::xsputn(data, size);
  }

private:
  bool Put(const char* data, std::size_t size)
  {
    if (!this->Failure.empty())
    {
      return false;
    }
    return this->File.Write(data, size, this->Failure);
  }
  bool Drain()
  {
    const std::size_t pending = static_cast<std::size_t>(this->pptr() - this->pbase());
    this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size());
    return pending == 0 ? this->Failure.empty() : this->Put(this->Buffer.data(), pending);
  }

  AtomicFile& File;
  std::vector<char> Buffer;
  std::string Failure;
};
} // namespace

bool IsAtomicFileLitter(const std::string& fileName)
{
  const std::size_t lockPrefix = sizeof(LockPrefix) - 1;
  return IsTemporaryName(fileName.c_str()) ||
    (fileName.compare(0, lockPrefix, LockPrefix) == 0 &&
      fileName.size() == lockPrefix + LockHash);
}

void AtomicFile::SetSyncOnCommit(bool sync)
{
  SyncOnCommit = sync;
}

bool AtomicFile::GetSyncOnCommit()
{
  return SyncOnCommit;
}

AtomicFile::~AtomicFile()
{
  this->Abandon();
}

void AtomicFile::Close()
{
  if (this->Fd >= 0)
  {
    ::close(this->Fd);
    this->Fd = -1;
  }
  if (this->LockFd >= 0)
  {
    ::close(this->LockFd); // releases the flock
    this->LockFd = -1;
  }
  if (this->DirFd >= 0)
  {
    ::close(this->DirFd);
    this->DirFd = -1;
  }
}

void AtomicFile::Abandon()
{
  if (this->Fd >= 0 && this->DirFd >= 0 && !this->TempName.empty())
  {
    // Remove the name only while it is still our file.
    struct stat mine, named;
    if (::fstat(this->Fd, &mine) == 0 &&
      ::fstatat(this->DirFd, this->TempName.c_str(), &named, AT_SYMLINK_NOFOLLOW) == 0 &&
      mine.st_ino == named.st_ino && mine.st_dev == named.st_dev)
    {
      ::unlinkat(this->DirFd, this->TempName.c_str(), 0);
    }
  }
  this->Close();
  this->TempName.clear();
  this->OpenPath.clear();
}

bool AtomicFile::Open(const std::string& target, std::string& error, Locking locking)
{
  namespace fs = std::filesystem;
  this->Abandon();
  if (target.empty())
  {
    error = "no file name given";
    return false;
  }
  fs::path path(target);
  std::error_code ec;
  // A link the user made is kept: the file it names is replaced.
  if (fs::is_symlink(fs::symlink_status(path, ec)))
  {
    fs::path resolved = fs::canonical(path, ec);
    if (ec)
    {
      error = "is a symbolic link to a file that does not exist (" + ec.message() + ")";
      return false;
    }
    path = resolved;
  }
  if (path.filename().empty() || path.filename() == "." || path.filename() == "..")
  {
    error = "does not name a file (it ends in a folder)";
    return false;
  }
  this->ResolvedTarget = path.string();
  this->Folder = path.parent_path().empty() ? std::string(".") : path.parent_path().string();
  this->Name = path.filename().string();

  this->DirFd = ::open(this->Folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (this->DirFd < 0)
  {
    error = errno == ENOENT ? "its folder '" + this->Folder + "' does not exist"
                            : SystemError("cannot open its folder '" + this->Folder + "'", errno);
    this->Close();
    return false;
  }

  if (locking == LockTarget)
  {
    const std::string lockName = LockName(this->Name);
    this->LockFd = ::openat(this->DirFd, lockName.c_str(),
      O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0666);
    if (this->LockFd < 0)
    {
      error = SystemError("cannot create its lock file '" + lockName + "'", errno);
      this->Close();
      return false;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(LockWaitSeconds);
    while (::flock(this->LockFd, LOCK_EX | LOCK_NB) != 0)
    {
      if (errno != EWOULDBLOCK && errno != EINTR)
      {
        error = SystemError("cannot lock it", errno);
        this->Close();
        return false;
      }
      if (std::chrono::steady_clock::now() > deadline)
      {
        error = "another program has been writing it for " + std::to_string(LockWaitSeconds) +
          " s (lock file '" + lockName + "'); not written";
        this->Close();
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  struct stat info;
  this->Existed = false;
  if (::fstatat(this->DirFd, this->Name.c_str(), &info, AT_SYMLINK_NOFOLLOW) == 0)
  {
    if (S_ISDIR(info.st_mode))
    {
      error = "is a directory, not a file";
      this->Close();
      return false;
    }
    if (!S_ISREG(info.st_mode))
    {
      error = "is not a regular file (a pipe, device or socket); refusing to replace it";
      this->Close();
      return false;
    }
    if ((info.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 ||
      ::faccessat(this->DirFd, this->Name.c_str(), W_OK, AT_EACCESS) != 0)
    {
      error = "is read-only (mode " + Octal(info.st_mode) + "); refusing to replace it";
      this->Close();
      return false;
    }
    this->Existed = true;
    this->TargetMode = info.st_mode & 07777;
    this->TargetUid = info.st_uid;
    this->TargetGid = info.st_gid;
  }
  else if (errno != ENOENT)
  {
    error = SystemError("cannot inspect it", errno);
    this->Close();
    return false;
  }

  RemoveStaleTemporaries(this->DirFd);

  for (int attempt = 0; attempt < 100 && this->Fd < 0; ++attempt)
  {
    this->TempName = RandomName();
    this->Fd = ::openat(this->DirFd, this->TempName.c_str(),
      O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (this->Fd < 0 && errno != EEXIST)
    {
      error = SystemError("cannot create a temporary file in '" + this->Folder + "'", errno);
      this->TempName.clear();
      this->Close();
      return false;
    }
  }
  if (this->Fd < 0)
  {
    error = "cannot create a temporary file in '" + this->Folder + "': every name tried exists";
    this->TempName.clear();
    this->Close();
    return false;
  }
  // Locked while it lives, so another writer's clean-up never takes it for a dead one's.
  ::flock(this->Fd, LOCK_EX | LOCK_NB);
  struct stat mine;
  ::fstat(this->Fd, &mine);
  this->TempDevice = mine.st_dev;
  this->TempInode = mine.st_ino;

  const std::string self = "/proc/self/fd/" + std::to_string(this->Fd);
  struct stat viaProc;
  if (::stat(self.c_str(), &viaProc) == 0 && viaProc.st_ino == mine.st_ino &&
    viaProc.st_dev == mine.st_dev)
  {
    this->OpenPath = self;
  }
  else
  {
    this->OpenPath = (fs::path(this->Folder) / this->TempName).string();
  }
  return true;
}

bool AtomicFile::Write(const void* data, std::size_t size, std::string& error)
{
  if (this->Fd < 0)
  {
    error = "the file is not open for writing";
    return false;
  }
  return WriteAll(this->Fd, data, size, error);
}

bool WriteAll(int fd, const void* data, std::size_t size, std::string& error)
{
  const char* bytes = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      error = SystemError("writing failed", errno);
      return false;
    }
    if (n == 0)
    {
      error = "writing failed: the system accepted no bytes";
      return false;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool AtomicFile::Commit(std::string& error)
{
  if (this->Fd < 0 || this->TempName.empty())
  {
    error = "nothing to commit (the file was not opened)";
    return false;
  }
  struct stat named;
  if (::fstatat(this->DirFd, this->TempName.c_str(), &named, AT_SYMLINK_NOFOLLOW) != 0 ||
    named.st_ino != this->TempInode || named.st_dev != this->TempDevice)
  {
    error = "its temporary file '" + this->TempName + "' was removed or replaced while writing";
    this->Abandon();
    return false;
  }
  const bool sync = SyncOnCommit;
  if (sync && ::fsync(this->Fd) != 0)
  {
    error = SystemError("cannot flush the new file to disk", errno);
    this->Abandon();
    return false;
  }
  mode_t mode = 0;
  if (this->Existed)
  {
    mode = static_cast<mode_t>(this->TargetMode);
    if ((named.st_uid != this->TargetUid || named.st_gid != this->TargetGid) &&
      ::fchown(this->Fd, static_cast<uid_t>(this->TargetUid), static_cast<gid_t>(this->TargetGid)) !=
        0)
    {
      error = SystemError("cannot give the new file the old one's owner (uid " +
          std::to_string(this->TargetUid) + ", gid " + std::to_string(this->TargetGid) +
          "); not replaced",
        errno);
      this->Abandon();
      return false;
    }
  }
  else
  {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  if (::fchmod(this->Fd, mode) != 0)
  {
    error = SystemError("cannot set the new file's mode " + Octal(mode), errno);
    this->Abandon();
    return false;
  }
  if (::renameat(this->DirFd, this->TempName.c_str(), this->DirFd, this->Name.c_str()) != 0)
  {
    const int code = errno;
    error = code == EISDIR ? std::string("is a directory, not a file")
                           : SystemError("cannot replace it", code);
    this->Abandon();
    return false;
  }
  this->TempName.clear();
  const bool synced = !sync || ::fsync(this->DirFd) == 0;
  const int code = errno;
  this->Close();
  this->OpenPath.clear();
  if (!synced)
  {
    error = SystemError("was replaced, but its folder could not be flushed to disk", code);
    return false;
  }
  return true;
}

bool WriteStreamAtomically(const std::string& target,
  const std::function<bool(std::ostream& out, std::string& error)>& write, std::string& error,
  AtomicFile::Locking locking)
{
  AtomicFile file;
  if (!file.Open(target, error, locking))
  {
    return false;
  }
  AtomicBuffer buffer(file);
  std::ostream out(&buffer);
  std::string why;
  const bool wrote = write(out, why);
  out.flush();
  if (!buffer.Error().empty())
  {
    error = buffer.Error();
    return false;
  }
  if (!wrote || !out)
  {
    error = why.empty() ? std::string("writing failed") : why;
    return false;
  }
  return file.Commit(error);
}

bool WriteAtomically(const std::string& target,
  const std::function<bool(const std::string& temporaryPath, std::string& error)>& write,
  std::string& error, AtomicFile::Locking locking)
{
  AtomicFile file;
  if (!file.Open(target, error, locking))
  {
    return false;
  }
  std::string why;
  if (!write(file.TemporaryPath(), why))
  {
    error = why.empty() ? std::string("writing failed") : why;
    return false;
  }
  return file.Commit(error);
}
} // namespace mocap
