// libFuzzer target for the take-file reader: the bytes become a file (HDF5 reads files, not
// buffers: an anonymous memory file named through /proc/self/fd), which vtkMocapHDF5Reader
// reads whole, takes and analog table. Any bytes must give a take or an error, never a crash,
// a hang or an allocation beyond what the file really stores. Run: Testing/Fuzzing/run.sh 300 HDF5
#include "vtkMocapHDF5Reader.h"

#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkStringArray.h"

#include <cstdint>
#include <cstdlib>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = [] {
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)quiet;
  const int fd = ::memfd_create("fuzz.h5", MFD_CLOEXEC);
  if (fd < 0)
  {
    std::abort();
  }
  std::size_t done = 0;
  while (done < size)
  {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0)
    {
      std::abort();
    }
    done += static_cast<std::size_t>(n);
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  // every take of a file that opened, not only the first
  if (vtkStringArray* names = reader->GetTakeNames())
  {
    for (vtkIdType i = 1; i < names->GetNumberOfValues() && i < 8; ++i)
    {
      reader->SetTakeName(names->GetValue(i).c_str());
      reader->Update();
    }
  }
  ::close(fd);
  return 0;
}
