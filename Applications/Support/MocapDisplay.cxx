#include "MocapDisplay.h"

#include <X11/Xlib.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <poll.h>
#include <fcntl.h>

namespace mocap
{
namespace app
{
namespace
{
pid_t PrivateServer = 0;

void StopPrivateServer()
{
  if (PrivateServer > 0)
  {
    ::kill(PrivateServer, SIGTERM);
    ::waitpid(PrivateServer, nullptr, 0);
    PrivateServer = 0;
  }
}

bool CanOpen(const char* name)
{
  // A quiet probe: Xlib prints nothing on failure to open.
  Display* display = XOpenDisplay(name);
  if (!display)
  {
    return false;
  }
  XCloseDisplay(display);
  return true;
}

std::string FindOnPath(const std::string& program)
{
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
  {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
      ::access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
  }
  return "";
}
} // namespace

bool OnPath(const std::string& program)
{
  return !FindOnPath(program).empty();
}

std::string EnsureDisplay(bool startPrivate, int width, int height)
{
  const char* current = std::getenv("DISPLAY");
  if (current && *current)
  {
    if (CanOpen(current))
    {
      return "";
    }
    return std::string("cannot open the X display '") + current +
      "' (unset DISPLAY to render on a private Xvfb)";
  }
  if (!startPrivate)
  {
    return "no display: DISPLAY is not set (run under xvfb-run, or set DISPLAY)";
  }
  const std::string xvfb = FindOnPath("Xvfb");
  if (xvfb.empty())
  {
    return "no display: DISPLAY is not set and Xvfb is not installed "
           "(install it: apt-get install xvfb, or set DISPLAY)";
  }
  int fds[2];
  if (::pipe(fds) != 0)
  {
    return "cannot start Xvfb: no pipe";
  }
  const pid_t pid = ::fork();
  if (pid < 0)
  {
    ::close(fds[0]);
    ::close(fds[1]);
    return "cannot start Xvfb: fork failed";
  }
  if (pid == 0)
  {
    ::close(fds[0]);
    // Xvfb writes the display number it chose to this descriptor once it accepts clients.
    const std::string fd = std::to_string(fds[1]);
    const std::string screen =
      std::to_string(width) + "x" + std::to_string(height) + "x24";
    const int devnull = ::open("/dev/null", O_WRONLY);
    if (devnull >= 0)
    {
      ::dup2(devnull, STDOUT_FILENO);
      ::dup2(devnull, STDERR_FILENO);
    }
    ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(),
      "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string number;
  pollfd p{ fds[0], POLLIN, 0 };
  // Xvfb starts in about 0.2 s; give it 10 s on a loaded machine.
  for (int waited = 0; waited < 100; ++waited)
  {
    if (::poll(&p, 1, 100) > 0)
    {
      char buffer[32];
      const ssize_t n = ::read(fds[0], buffer, sizeof(buffer) - 1);
      if (n <= 0)
      {
        break;
      }
      number.append(buffer, static_cast<std::size_t>(n));
      if (number.find('\n') != std::string::npos)
      {
        break;
      }
    }
  }
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == ' '))
  {
    number.pop_back();
  }
  if (number.empty())
  {
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
    return "no display: DISPLAY is not set and the private Xvfb did not start";
  }
  PrivateServer = pid;
  std::atexit(StopPrivateServer);
  const std::string display = ":" + number;
  ::setenv("DISPLAY", display.c_str(), 1);
  if (!CanOpen(display.c_str()))
  {
    StopPrivateServer();
    return "no display: the private Xvfb at " + display + " cannot be opened";
  }
  return "";
}
} // namespace app
} // namespace mocap
