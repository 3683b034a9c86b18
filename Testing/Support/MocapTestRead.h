// A reader run on one file and its output bound to a checked view: the opening of most reader
// tests. Header-only, so test programs of every module can use it with their own reader class.
#ifndef MocapTestRead_h
#define MocapTestRead_h

#include "MocapTakeView.h"
#include "MocapTestSupport.h"
#include "vtkMocapTake.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace mocap
{
namespace testing
{
template <class ReaderT>
struct ReadTake
{
  vtkNew<ReaderT> Reader;
  vtkPolyData* Take = nullptr;
  mocap::TakeView View;

  explicit ReadTake(const std::string& path)
  {
    this->Reader->SetFileName(path.c_str());
    this->Reader->Update();
    this->Take = this->Reader->GetOutput();
  }

  /// Bind the view; a take that fails validation fails the test (and returns false).
  bool Bind()
  {
    std::string error;
    const bool ok = this->View.Bind(this->Take, error);
    EXPECT_TRUE(ok) << error;
    return ok;
  }

  /// The first value of field-data string array `name` ("" when there is none).
  std::string Field(const char* name) const
  {
    return vtkMocapTake::GetFieldString(this->Take->GetFieldData(), name);
  }

  /// Value i of numeric field-data array `name`; -12345 when there is no such value.
  double FieldValue(const char* name, vtkIdType i) const
  {
    auto* a = vtkDataArray::SafeDownCast(this->Take->GetFieldData()->GetAbstractArray(name));
    return a && i < a->GetNumberOfTuples() ? a->GetTuple1(i) : -12345.0;
  }

  /// Tuples of field-data array `name`; -1 when there is none.
  vtkIdType FieldTuples(const char* name) const
  {
    auto* a = this->Take->GetFieldData()->GetAbstractArray(name);
    return a ? a->GetNumberOfTuples() : -1;
  }
};

/// What a reader said when it refused a file.
struct Rejection
{
  unsigned long Code = 0; ///< its GetErrorCode()
  std::string Messages;   ///< every VTK message, one per line
};

/**
 * Run a ReaderT on `path` (set up by `configure` first, when given) and expect it to refuse
 * the file as every reader must: an error code, every output port empty, and an error message
 * that names the file and contains `what` (may be ""). Returns the code and the messages, so
 * that a test can check more. The "reader must reject this file" helper of every format.
 */
template <class ReaderT>
Rejection ExpectRejected(const std::string& path, const std::string& what = "",
  const std::function<void(ReaderT*)>& configure = nullptr)
{
  ExpectVTKMessages expect;
  vtkNew<ReaderT> reader;
  reader->SetFileName(path.c_str());
  if (configure)
  {
    configure(reader);
  }
  reader->Update();
  const std::string text = expect.Text();
  EXPECT_NE(reader->GetErrorCode(), vtkErrorCode::NoError) << path;
  for (int port = 0; port < reader->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* output = reader->GetOutputDataObject(port);
    EXPECT_TRUE(!output ||
      (output->GetNumberOfElements(vtkDataObject::POINT) +
          output->GetNumberOfElements(vtkDataObject::ROW) ==
        0 && output->GetFieldData()->GetNumberOfArrays() == 0))
      << path << ": output port " << port << " is not empty";
  }
  EXPECT_FALSE(reader->GetLastError().empty()) << path;
  EXPECT_NE(text.find("ERROR"), std::string::npos) << text;
  EXPECT_NE(text.find(path), std::string::npos) << text;
  EXPECT_NE(text.find(what), std::string::npos) << "expected '" << what << "' in: " << text;
  return { reader->GetErrorCode(), text };
}
} // namespace testing
} // namespace mocap

#endif
