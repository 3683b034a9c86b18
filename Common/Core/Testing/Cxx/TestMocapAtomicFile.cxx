// mocap::AtomicFile: the guarantees of Documentation/DataSafety.md, each made to happen.
#include "MocapAtomicFile.h"
#include "MocapTestSupport.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
std::string Folder(const std::string& name)
{
  const std::string dir = mocap::testing::TemporaryFile(name);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Put(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

bool WriteText(const std::string& target, const std::string& text, std::string& error)
{
  return mocap::WriteStreamAtomically(
    target,
    [&](std::ostream& out, std::string&) {
      out << text;
      return true;
    },
    error);
}

// Entries the writer left in `dir` (its temporaries and lock files).
std::vector<std::string> Litter(const std::string& dir)
{
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    if (mocap::IsAtomicFileLitter(entry.path().filename().string()))
    {
      found.push_back(entry.path().filename().string());
    }
  }
  return found;
}

unsigned Mode(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 ? (info.st_mode & 07777) : 0u;
}

void MakeOld(const std::string& path)
{
  struct timeval times[2] = { { 1000000000, 0 }, { 1000000000, 0 } };
  ::utimes(path.c_str(), times);
}
} // namespace

TEST(TestMocapAtomicFile, NewFileGetsUmaskModeAndNoLitter)
{
  const std::string dir = Folder("new");
  const std::string target = dir + "/a.csv";
  std::string error;
  const mode_t mask = ::umask(022);
  ASSERT_TRUE(WriteText(target, "hello\n", error)) << error;
  ::umask(mask);
  EXPECT_EQ(Slurp(target), "hello\n");
  EXPECT_EQ(Mode(target), 0644u);
  EXPECT_TRUE(Litter(dir).empty());
}

TEST(TestMocapAtomicFile, ReplacingKeepsModeAndOwner)
{
  const std::string dir = Folder("mode");
  const std::string target = dir + "/private.trc";
  Put(target, "old");
  ASSERT_EQ(::chmod(target.c_str(), 0600), 0);
  ASSERT_EQ(::chown(target.c_str(), 1234, 4321), 0); // the tests run as root in CI
  std::string error;
  ASSERT_TRUE(WriteText(target, "new", error)) << error;
  EXPECT_EQ(Slurp(target), "new");
  EXPECT_EQ(Mode(target), 0600u);
  struct stat info;
  ASSERT_EQ(::stat(target.c_str(), &info), 0);
  EXPECT_EQ(info.st_uid, 1234u);
  EXPECT_EQ(info.st_gid, 4321u);
}

TEST(TestMocapAtomicFile, ReadOnlyTargetIsRefused)
{
  const std::string dir = Folder("readonly");
  const std::string target = dir + "/locked.c3d";
  Put(target, "old");
  ASSERT_EQ(::chmod(target.c_str(), 0444), 0);
  std::string error;
  EXPECT_FALSE(WriteText(target, "new", error));
  EXPECT_NE(error.find("read-only (mode 0444)"), std::string::npos) << error;
  EXPECT_EQ(Slurp(target), "old");
  EXPECT_EQ(Mode(target), 0444u);
  EXPECT_TRUE(Litter(dir).empty());
}

TEST(TestMocapAtomicFile, DirectoryAndPipeTargetsAreRefused)
{
  const std::string dir = Folder("kinds");
  fs::create_directories(dir + "/out.c3d");
  std::string error;
  EXPECT_FALSE(WriteText(dir + "/out.c3d", "x", error));
  EXPECT_EQ(error, "is a directory, not a file");
  ASSERT_EQ(::mkfifo((dir + "/pipe.csv").c_str(), 0644), 0);
  EXPECT_FALSE(WriteText(dir + "/pipe.csv", "x", error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_fifo(dir + "/pipe.csv"));
  EXPECT_FALSE(WriteText(dir + "/missing/out.csv", "x", error));
  EXPECT_NE(error.find("/missing' does not exist"), std::string::npos) << error;
  EXPECT_TRUE(Litter(dir).empty());
}

TEST(TestMocapAtomicFile, FailedWriteLeavesTheTarget)
{
  const std::string dir = Folder("fail");
  const std::string target = dir + "/keep.csv";
  Put(target, "precious");
  std::string error;
  EXPECT_FALSE(mocap::WriteStreamAtomically(
    target,
    [](std::ostream& out, std::string& why) {
      out << "half";
      why = "the encoder gave up";
      return false;
    },
    error));
  EXPECT_EQ(error, "the encoder gave up");
  EXPECT_EQ(Slurp(target), "precious");
  EXPECT_TRUE(Litter(dir).empty());
}

TEST(TestMocapAtomicFile, FileSizeLimitIsReportedAndTargetKept)
{
  const std::string dir = Folder("fsize");
  const std::string target = dir + "/big.csv";
  Put(target, "precious");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limit = { 4096, 4096 };
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::string error;
    const bool ok = mocap::WriteStreamAtomically(
      target,
      [](std::ostream& out, std::string&) {
        const std::string line(1000, 'x');
        for (int i = 0; i < 3000; ++i)
        {
          out << line << "\n";
        }
        return true;
      },
      error);
    // 3: refused with the system's reason, as expected
    ::_exit(!ok && error.find("File too large") != std::string::npos ? 3 : 4);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(Slurp(target), "precious");
  EXPECT_TRUE(Litter(dir).empty());
}

TEST(TestMocapAtomicFile, KillDuringWriteLeavesOldFileAndALaterRunCleansUp)
{
  const std::string dir = Folder("kill");
  const std::string target = dir + "/take.h5";
  Put(target, "the old take");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    mocap::AtomicFile file;
    std::string error;
    if (!file.Open(target, error))
    {
      ::_exit(5);
    }
    const std::string half(100000, 'h');
    file.Write(half.data(), half.size(), error);
    const char go = 'g';
    (void)!::write(ready[1], &go, 1);
    ::pause(); // killed here, mid-write
    ::_exit(6);
  }
  char go = 0;
  ASSERT_EQ(::read(ready[0], &go, 1), 1);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(Slurp(target), "the old take");
  const auto left = Litter(dir);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].size(), 19u); // the fixed-length name

  // A temporary of a live writer (locked) and a fresh one are kept; the dead one, once
  // stale, is removed by the next write in the folder.
  const std::string fresh = dir + "/.mocap-tmp-fresh000";
  Put(fresh, "fresh");
  const std::string live = dir + "/.mocap-tmp-live0000";
  Put(live, "live");
  MakeOld(live);
  const int liveFd = ::open(live.c_str(), O_RDONLY);
  ASSERT_EQ(::flock(liveFd, LOCK_EX), 0);
  MakeOld(dir + "/" + left[0]);
  std::string error;
  ASSERT_TRUE(WriteText(target, "the new take", error)) << error;
  EXPECT_EQ(Slurp(target), "the new take");
  EXPECT_FALSE(fs::exists(dir + "/" + left[0]));
  EXPECT_TRUE(fs::exists(fresh));
  EXPECT_TRUE(fs::exists(live));
  ::close(liveFd);
}

TEST(TestMocapAtomicFile, PlantedLinksAreNotFollowed)
{
  const std::string dir = Folder("links");
  const std::string victim = dir + "/victim.txt";
  Put(victim, "victim");
  const std::string target = dir + "/out.c3d";
  Put(target, "old");
  // Links planted at every name a writer has used: today's, and the old ones of issue 8.
  const std::vector<std::string> planted = { dir + "/.mocap-tmp-aaaaaaaa",
    target + ".part-" + std::to_string(::getpid()), target + ".tmp-XXXXXX" };
  for (const auto& link : planted)
  {
    fs::create_symlink(victim, link);
  }
  MakeOld(victim);
  std::string error;
  ASSERT_TRUE(WriteText(target, "new", error)) << error;
  EXPECT_EQ(Slurp(target), "new");
  EXPECT_FALSE(fs::is_symlink(target));
  EXPECT_EQ(Slurp(victim), "victim");
  for (const auto& link : planted)
  {
    EXPECT_TRUE(fs::is_symlink(link)) << link;
  }

  // A link swapped in at the temporary's own name while writing: Commit refuses.
  mocap::AtomicFile file;
  ASSERT_TRUE(file.Open(target, error)) << error;
  ASSERT_TRUE(file.Write("evil", 4, error));
  const std::string temporary = dir + "/" + file.TemporaryName();
  ASSERT_EQ(::unlink(temporary.c_str()), 0);
  fs::create_symlink(victim, temporary);
  EXPECT_FALSE(file.Commit(error));
  EXPECT_NE(error.find("was removed or replaced"), std::string::npos) << error;
  EXPECT_EQ(Slurp(target), "new");
  EXPECT_EQ(Slurp(victim), "victim");
  fs::remove(temporary);
}

TEST(TestMocapAtomicFile, UserLinkAtTargetIsKeptAndItsFileReplaced)
{
  const std::string dir = Folder("userlink");
  fs::create_directories(dir + "/data");
  Put(dir + "/data/real.csv", "old");
  fs::create_symlink("data/real.csv", dir + "/link.csv");
  std::string error;
  ASSERT_TRUE(WriteText(dir + "/link.csv", "new", error)) << error;
  EXPECT_TRUE(fs::is_symlink(dir + "/link.csv"));
  EXPECT_EQ(Slurp(dir + "/data/real.csv"), "new");
  fs::create_symlink("nowhere.csv", dir + "/dangling.csv");
  EXPECT_FALSE(WriteText(dir + "/dangling.csv", "x", error));
  EXPECT_NE(error.find("symbolic link to a file that does not exist"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/nowhere.csv"));
}

TEST(TestMocapAtomicFile, LongestFileNameIsWritable)
{
  const std::string dir = Folder("long");
  const std::string name = std::string(251, 'n') + ".csv"; // 255 bytes, the limit of ext4
  std::string error;
  ASSERT_TRUE(WriteText(dir + "/" + name, "ok", error)) << error;
  EXPECT_EQ(Slurp(dir + "/" + name), "ok");
  mocap::AtomicFile locked;
  ASSERT_TRUE(locked.Open(dir + "/" + name, error, mocap::AtomicFile::LockTarget)) << error;
}

TEST(TestMocapAtomicFile, PathWritersWriteThroughTemporaryPath)
{
  const std::string dir = Folder("path");
  const std::string target = dir + "/p.png";
  std::string error;
  std::string seen;
  ASSERT_TRUE(mocap::WriteAtomically(
    target,
    [&](const std::string& path, std::string&) {
      seen = path;
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << "by name";
      return static_cast<bool>(out.flush());
    },
    error))
    << error;
  EXPECT_EQ(Slurp(target), "by name");
  EXPECT_EQ(seen.rfind("/proc/self/fd/", 0), 0u) << seen;
  EXPECT_TRUE(Litter(dir).empty());
}

TEST(TestMocapAtomicFile, LockedReadModifyWriteLosesNoUpdate)
{
  const std::string dir = Folder("lock");
  const std::string target = dir + "/counter.txt";
  Put(target, "0");
  constexpr int Writers = 2;
  constexpr int Increments = 40;
  std::vector<pid_t> children;
  for (int w = 0; w < Writers; ++w)
  {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      for (int i = 0; i < Increments; ++i)
      {
        mocap::AtomicFile file;
        std::string error;
        if (!file.Open(target, error, mocap::AtomicFile::LockTarget))
        {
          ::_exit(7);
        }
        const std::string next = std::to_string(std::stoi(Slurp(target)) + 1);
        ::usleep(1000); // widen the window a lost update needs
        if (!file.Write(next.data(), next.size(), error) || !file.Commit(error))
        {
          ::_exit(8);
        }
      }
      ::_exit(0);
    }
    children.push_back(child);
  }
  for (pid_t child : children)
  {
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  EXPECT_EQ(Slurp(target), std::to_string(Writers * Increments));
  // Only the lock file remains (removing it would race with a waiting writer).
  const auto left = Litter(dir);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].rfind(".mocap-lock-", 0), 0u);
}
