/**
 * @class   vtkMocapHDF5Writer
 * @brief   Writes a take (and optionally its analog channels) to the project's take file, .h5.
 *
 * Input port 0: a take (vtkPolyData, see vtkMocapTake); it is checked with
 * vtkMocapTake::Validate and a broken take is refused with that message. Input port 1
 * (optional): a vtkTable of analog channels, stored with its columns in order.
 *
 * Output: the HDF5 file FileName holding the take as the group `/takes/<TakeName>`, laid out
 * as Documentation/HDF5Schema.md describes. Lossless: the points, every point-data and
 * field-data array (any numeric VTK type, vtkBitArray, vtkStringArray; names, order, component
 * counts and names, active attributes) and the analog table round-trip bit-identically through
 * vtkMocapHDF5Reader. Cells and cell data are not part of a take and are not stored (a warning
 * says so when present).
 *
 * The file is written atomically: into a temporary file in the target's folder, flushed to
 * disk, then renamed over the target. When writing fails for any reason the target is left
 * exactly as it was and no temporary file remains.
 *
 * Settings:
 * - FileName: the .h5 file to write (required).
 * - TakeName: the take's group name, default "take" (non-empty, no '/', not "." or "..").
 * - Mode: ReplaceFile (default) writes a file holding only this take; AddTake keeps the other
 *   takes of an existing take file and adds this one, replacing a take of the same name in
 *   its place (the old file is copied into the new one, never modified in place).
 * - CompressionLevel: deflate level 0-9, default 4 (0: chunked but not compressed).
 * - ChunkFrames: frames per HDF5 chunk, default 1024.
 * - Compact: 1 (default) writes format 1.1's compact storage: float64 arrays of short
 *   decimals (BVH channels, TRC coordinates) as exact integers, and a BVH take's points and
 *   orientations not at all when the reader's forward kinematics of its channels gives them
 *   back bit for bit (the reader recomputes them). 0 writes format 1.0's layout (every array
 *   as it is in memory; version "1.0", read by 1.0 readers). CompressionLevel 0 implies 0.
 * - DecimalCompressionLevel: deflate level 0-9 of the compact storage's decimal-encoded
 *   arrays, default 0 (stored undeflated: a BVH take's file is then about half its text, and
 *   reads in about half the time it takes deflated; HDF5Schema.md, "Performance").
 */
#ifndef vtkMocapHDF5Writer_h
#define vtkMocapHDF5Writer_h

#include "MocapVTKIOHDF5Module.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkAlgorithmOutput;
class vtkPolyData;
class vtkTable;

class MOCAPVTKIOHDF5_EXPORT vtkMocapHDF5Writer : public vtkWriter
{
public:
  static vtkMocapHDF5Writer* New();
  vtkTypeMacro(vtkMocapHDF5Writer, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WriteModes
  {
    ReplaceFile = 0,
    AddTake = 1
  };

  ///@{
  /// The file to write.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// The name of the take's group in the file, default "take".
  vtkSetStringMacro(TakeName);
  vtkGetStringMacro(TakeName);
  ///@}

  ///@{
  /// ReplaceFile (default) or AddTake.
  vtkSetClampMacro(Mode, int, ReplaceFile, AddTake);
  vtkGetMacro(Mode, int);
  void SetModeToReplaceFile() { this->SetMode(ReplaceFile); }
  void SetModeToAddTake() { this->SetMode(AddTake); }
  ///@}

  ///@{
  /// Deflate level, 0 (none) to 9, default 4.
  vtkSetClampMacro(CompressionLevel, int, 0, 9);
  vtkGetMacro(CompressionLevel, int);
  ///@}

  ///@{
  /// Frames per chunk, default 1024.
  vtkSetClampMacro(ChunkFrames, int, 1, 1 << 24);
  vtkGetMacro(ChunkFrames, int);
  ///@}

  ///@{
  /// Format 1.1's compact storage (1, the default) or format 1.0's layout (0).
  vtkSetClampMacro(Compact, vtkTypeBool, 0, 1);
  vtkGetMacro(Compact, vtkTypeBool);
  vtkBooleanMacro(Compact, vtkTypeBool);
  ///@}

  ///@{
  /// Deflate level of decimal-encoded arrays, default 0 (not deflated).
  vtkSetClampMacro(DecimalCompressionLevel, int, 0, 9);
  vtkGetMacro(DecimalCompressionLevel, int);
  ///@}

  ///@{
  /// The analog channels (input port 1, optional).
  void SetAnalogData(vtkTable* analog);
  void SetAnalogConnection(vtkAlgorithmOutput* output);
  ///@}

  /// The take on input port 0.
  vtkPolyData* GetInput();

  /// The message of the last failed Write(), "" after a successful one.
  const std::string& GetLastError() const { return this->LastError; }

protected:
  vtkMocapHDF5Writer();
  ~vtkMocapHDF5Writer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* TakeName = nullptr;
  int Mode = ReplaceFile;
  int CompressionLevel = 4;
  int ChunkFrames = 1024;
  vtkTypeBool Compact = 1;
  int DecimalCompressionLevel = 0;

private:
  vtkMocapHDF5Writer(const vtkMocapHDF5Writer&) = delete;
  void operator=(const vtkMocapHDF5Writer&) = delete;

  bool WriteFile(vtkPolyData* take, vtkTable* analog, std::string& error);
  void Fail(unsigned long code, const std::string& message);

  std::string LastError;
};

#endif
