// Test helpers shared by all modules' GoogleTest programs.
#ifndef MocapTestSupport_h
#define MocapTestSupport_h

#include <string>
#include <vector>

namespace mocap
{
namespace testing
{
/// The corpus folder (MOCAP_DATA_DIR), or "" when the tests run without it.
std::string CorpusDir();
/// `relative` inside the corpus; "" when there is no corpus or the file is not there.
std::string CorpusFile(const std::string& relative);
/// A file shipped in the project's own Data/ folder (always present).
std::string ProjectDataFile(const std::string& relative);
/// A fresh path in the build's temporary folder for a test's output.
std::string TemporaryFile(const std::string& name);
/// Write `content` to a temporary file and return its path.
std::string WriteTemporaryFile(const std::string& name, const std::string& content);
/// Pearson's correlation of two series of the same length (for curves checked by shape).
double Correlation(const std::vector<double>& a, const std::vector<double>& b);

/**
 * While one of these lives, VTK errors and warnings are collected instead of failing the test.
 * Use it around a call that must report an error, then assert on Messages().
 */
class ExpectVTKMessages
{
public:
  ExpectVTKMessages();
  ~ExpectVTKMessages();
  ExpectVTKMessages(const ExpectVTKMessages&) = delete;
  ExpectVTKMessages& operator=(const ExpectVTKMessages&) = delete;
  const std::vector<std::string>& Messages() const;
  /// All collected messages, one per line.
  std::string Text() const;
};
} // namespace testing
} // namespace mocap

/// Skip the current test (not fail it) when a corpus file is unavailable.
#define MOCAP_CORPUS_FILE_OR_SKIP(var, relative)                                                 \
  const std::string var = ::mocap::testing::CorpusFile(relative);                                \
  if (var.empty())                                                                               \
  {                                                                                              \
    GTEST_SKIP() << "corpus file not available (set MOCAP_DATA_DIR): " << (relative);           \
  }

#endif
