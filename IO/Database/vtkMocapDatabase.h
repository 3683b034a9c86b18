/**
 * @class   vtkMocapDatabase
 * @brief   A take database (mocap-db's folder) from VTK and Python: list, query, extract, and
 *          the motion-similarity search.
 *
 * Input: the database folder Path (made by `mocap-db create`, filled by `mocap-db add`).
 * Open() reads its catalog (a consistent snapshot; no lock is taken, a writer may be adding).
 *
 * Output: tables filled by the calls below; each returns false and sets GetLastError() on a
 * problem.
 * - Query(expression, table): one row per matching take, columns Name, Frames, FrameRate,
 *   Duration, Format, Source, Tags (comma-separated). The syntax is Documentation/Database.md's.
 * - Similar(clip, first, last, table): the takes whose motion index is closest to frames
 *   [first, last] of `clip` (last = -1: to its end), ranked: columns Name, FirstFrame,
 *   LastFrame, Distance (RMS degrees along the DTW path). Settings: NumberOfResults
 *   (default 10), Band (Sakoe-Chiba band as a fraction of the clip, default 0.1).
 * - Extract(name, take): the stored take, as it was read from its source.
 * - AddTake(take, source, format, name): add a take read from file `source` (the database
 *   folder is made when missing; name "" = the source's stem), under the writers' lock.
 */
#ifndef vtkMocapDatabase_h
#define vtkMocapDatabase_h

#include "MocapVTKIODatabaseModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkPolyData;
class vtkTable;
namespace mocap
{
namespace db
{
class Database;
}
}

class MOCAPVTKIODATABASE_EXPORT vtkMocapDatabase : public vtkObject
{
public:
  static vtkMocapDatabase* New();
  vtkTypeMacro(vtkMocapDatabase, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The database folder.
  vtkSetStringMacro(Path);
  vtkGetStringMacro(Path);
  ///@}

  ///@{
  /// Ranked takes Similar() returns (0: all), default 10.
  vtkSetClampMacro(NumberOfResults, int, 0, 1 << 30);
  vtkGetMacro(NumberOfResults, int);
  ///@}

  ///@{
  /// DTW band as a fraction of the clip's length, default 0.1.
  vtkSetClampMacro(Band, double, 0.0, 1.0);
  vtkGetMacro(Band, double);
  ///@}

  /// Read the catalog. False (see GetLastError) when Path is not a database.
  bool Open();
  int GetNumberOfTakes();
  /// Name of take `i` (catalog order), "" when out of range.
  std::string GetTakeName(int i);

  bool Query(const char* expression, vtkTable* result);
  bool Similar(vtkPolyData* clip, vtkIdType first, vtkIdType last, vtkTable* result);
  bool Extract(const char* name, vtkPolyData* take);
  bool AddTake(vtkPolyData* take, const char* source, const char* format, const char* name);

  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkMocapDatabase();
  ~vtkMocapDatabase() override;

  char* Path = nullptr;
  int NumberOfResults = 10;
  double Band = 0.1;

private:
  vtkMocapDatabase(const vtkMocapDatabase&) = delete;
  void operator=(const vtkMocapDatabase&) = delete;

  bool EnsureOpen();
  std::unique_ptr<mocap::db::Database> Data;
  std::string OpenedPath;
  std::string LastError;
};

#endif
