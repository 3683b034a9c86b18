// The take database (Documentation/Database.md): a folder holding a catalog of takes with their
// features (mocapdb.msgpack), one immutable take file per take (takes/<id>.h5, the project's .h5
// format) and one resampled motion-index series per take (series/<id>.f32) for the similarity
// search.
//
// Safety: the catalog is only ever replaced atomically (written beside, fsynced, renamed), and
// take and series files are written before the catalog names them and never rewritten, so a
// reader always sees a complete catalog whose files exist, and a writer killed at any point
// leaves the database as it was (its half-made files are unnamed leftovers, removed by the next
// writer). Writers exclude each other with flock() on <db>/lock, held from reading the catalog
// to renaming the new one.
#ifndef MocapDatabase_h
#define MocapDatabase_h

#include "MocapVTKIODatabaseModule.h" // for export macro

#include "MocapQuery.h"
#include "MocapQueryIndex.h"
#include "MocapSimilarity.h"
#include "MocapTakeFeatures.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkTable;

namespace mocap
{
namespace db
{
constexpr const char* CatalogFormat = "mocapvtk-database";
constexpr int CatalogMajor = 1;
constexpr int CatalogMinor = 0;

struct TakeRecord
{
  std::string Name;
  std::string Id;     // "000001": names takes/<Id>.h5 and series/<Id>.f32
  std::string Format; // the source's format ("BVH", "C3D", ...)
  std::string Source; // the source file's absolute path when added
  std::string SourceSHA256;
  std::uint64_t SourceSize = 0;
  std::string TakeSHA256;   // of takes/<Id>.h5
  std::string SeriesSHA256; // of series/<Id>.f32 ("" when the take has no motion index)
  std::uint64_t SeriesLength = 0; // samples at SeriesRate
  std::uint64_t SeriesRows = 0;
  std::string Added; // UTC, ISO 8601
  std::vector<std::string> Tags;
  /// The take's small field-data arrays as text (Units, UpAxis, SourceFormat, ...).
  std::vector<std::pair<std::string, std::string>> Metadata;
  TakeFeatures Features;
};

/// Whether `name` is a query field (Documentation/Database.md) and whether it is a number.
MOCAPVTKIODATABASE_EXPORT bool IsQueryField(const std::string& name, bool& isNumber);
/// The fields a query sees of `record`.
MOCAPVTKIODATABASE_EXPORT QueryRecord MakeQueryRecord(const TakeRecord& record);
/// A JSON array of the records (`indent` < 0: one line), the objects `list --json` prints.
MOCAPVTKIODATABASE_EXPORT std::string RecordsToJSON(
  const std::vector<const TakeRecord*>& records, int indent);
/// SHA-256 of a file's bytes as 64 hex digits; false and `error` when it cannot be read.
MOCAPVTKIODATABASE_EXPORT bool FileSHA256(
  const std::string& path, std::string& digest, std::string& error);

/**
 * Features of a take: duration, rate, gaps, and (when a built-in body map fits its joints or
 * markers) the motion index's row statistics, key frames and the resampled series. `series`
 * is left empty when there is no index.
 */
MOCAPVTKIODATABASE_EXPORT bool ComputeFeatures(vtkPolyData* take, TakeFeatures& features,
  std::vector<float>& series, std::size_t& seriesRows, std::string& error);

/**
 * The motion-index series of frames [first, last] of `take` (last < 0: to the end), resampled
 * at SeriesRate, for a similarity query.
 */
MOCAPVTKIODATABASE_EXPORT bool ComputeQuerySeries(vtkPolyData* take, long long first,
  long long last, std::vector<float>& series, std::size_t& rows, std::string& error);

struct SimilarMatch
{
  const TakeRecord* Take = nullptr;
  long long FirstFrame = 0;
  long long LastFrame = 0;
  double Distance = 0;
};

/**
 * A take made ready for a database, not yet in its catalog: its record (without name, id and
 * time added) and its files, written under the database's folder with names that no catalog
 * uses (Database::Prepare). Database::Register names it and moves its files into place. The
 * two halves let `mocap-db add` prepare takes in several processes and register them in order.
 */
struct PreparedTake
{
  TakeRecord Record;
  std::string PendingTakeFile;
  std::string PendingSeriesFile; // "" when the take has no motion index
};
/// `prepared` as bytes (MessagePack, as the catalog: every double kept, NaN too) and back.
MOCAPVTKIODATABASE_EXPORT std::string PreparedTakeToBytes(const PreparedTake& prepared);
MOCAPVTKIODATABASE_EXPORT bool PreparedTakeFromBytes(
  const std::string& bytes, PreparedTake& prepared, std::string& error);

class MOCAPVTKIODATABASE_EXPORT Database
{
public:
  Database() = default;
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Make an empty database folder `path` (which must not exist or be an empty folder).
  static bool Create(const std::string& path, std::string& error);
  /// Whether `path` is a database folder (it has a catalog).
  static bool Exists(const std::string& path);

  /// Read the catalog of the database at `path` (a consistent snapshot; takes no lock).
  bool Open(const std::string& path, std::string& error);
  const std::string& Path() const { return this->Folder; }
  const std::vector<TakeRecord>& Takes() const { return this->Records; }
  const TakeRecord* Find(const std::string& name) const;
  std::string TakeFile(const TakeRecord& record) const;
  std::string SeriesFile(const TakeRecord& record) const;

  /// The takes matching `query` (an empty query: all), in catalog order.
  bool Select(const std::string& query, std::vector<const TakeRecord*>& out,
    std::string& error) const;

  ///@{
  /**
   * Writing. Lock() takes the writers' lock (waiting for another writer) and re-reads the
   * catalog; Add/Remove/Tag change the catalog in memory (Add writes the take's files at
   * once); Commit() replaces the catalog atomically and Unlock() (or the destructor) releases
   * the lock. Without Commit nothing a reader sees changes.
   */
  bool Lock(std::string& error);
  /**
   * Add `take` (and `analog`, may be null) read from `source` in `format`. The name is `name`,
   * or `name-2`, `name-3`, ... when taken. A source whose checksum is already in the database
   * is not added again: `skipped` is then set to the existing take's name and true returned.
   * `sourceSHA256` may be given when the caller has it, else it is computed.
   */
  bool Add(vtkPolyData* take, vtkTable* analog, const std::string& source,
    const std::string& format, const std::string& name, const std::string& sourceSHA256,
    std::string& addedName, std::string& skipped, std::string& error);
  /// The name of the take whose source has checksum `sourceSHA256` (added under `name`, or
  /// under any name when `name` is empty), or "" when there is none.
  std::string FindSource(const std::string& sourceSHA256, const std::string& name) const;
  /**
   * Add's first half, which changes nothing the catalog or another writer sees: the features
   * and the files of `take` (from `source`, checksum `sourceSHA256`, in `format`). Needs the
   * writers' lock held by this process or the one that forked it.
   */
  bool Prepare(vtkPolyData* take, vtkTable* analog, const std::string& source,
    const std::string& format, const std::string& sourceSHA256, PreparedTake& prepared,
    std::string& error) const;
  /**
   * Add's second half: name `prepared` (as Add names), give it the next id, move its files into
   * place. A source already in the database is not added again: its files are removed,
   * `skipped` set to the existing take's name and true returned.
   */
  bool Register(PreparedTake& prepared, const std::string& name, std::string& addedName,
    std::string& skipped, std::string& error);
  /// Remove the files of a take that was prepared and will not be registered.
  static void Discard(const PreparedTake& prepared);
  bool Remove(const std::string& name, std::string& error);
  /// Add (`remove` false) or remove tags of take `name`.
  bool Tag(const std::string& name, const std::vector<std::string>& tags, bool remove,
    std::string& error);
  bool Commit(std::string& error);
  void Unlock();
  ///@}

  /**
   * Verify every take: its files exist and their SHA-256 sums hold; with `deep`, also read each
   * take file in full (HDF5 verifies every chunk's Fletcher-32). `damaged` gets one line per
   * damaged take, naming it and the problem; `notes` gets leftover files and the like.
   */
  bool Check(bool deep, std::vector<std::string>& damaged, std::vector<std::string>& notes,
    std::string& error) const;

  /// Read take `name` back (take and analog table).
  bool Extract(const std::string& name, vtkPolyData* take, vtkTable* analog,
    std::string& error) const;

  /**
   * The takes whose motion-index series is closest to `query` (`rows` values per sample at
   * SeriesRate), each take's best window, ranked. `candidates` limits the search (null: all).
   */
  bool Similar(const std::vector<float>& query, std::size_t rows, const SearchOptions& options,
    const std::vector<const TakeRecord*>* candidates, std::vector<SimilarMatch>& matches,
    SearchStatistics* statistics, std::string& error) const;

  /// Load the series of `records` (for repeated searches and benchmarks).
  bool LoadSeries(const std::vector<const TakeRecord*>& records,
    std::vector<std::vector<float>>& series, std::string& error) const;

private:
  bool ReadCatalog(std::string& error);
  bool WriteQueryIndex(std::string& error) const;
  std::string NewId();

  std::string Folder;
  std::vector<TakeRecord> Records;
  std::uint64_t NextId = 1;
  int LockDescriptor = -1;
  bool Dirty = false;
  std::vector<std::string> Removed; // files to delete once the catalog no longer names them
};
} // namespace db
} // namespace mocap

#endif
