// The take database's query language (Documentation/Database.md):
//
//   expr       := and-expr ("or" and-expr)*
//   and-expr   := unary ("and" unary)*
//   unary      := "not" unary | "(" expr ")" | comparison
//   comparison := FIELD OP VALUE        OP: < <= > >= = == != ~ (~: the text contains VALUE)
//   VALUE      := a number | 'text' | "text" | a bare word
//
// e.g. `duration > 10 and frame_rate >= 100 and RightKnee.max > 60 and tag = gait`.
// Keywords are case-insensitive. A record has numbers and texts by field name; a text field
// may hold several values (tags): `tag = gait` holds when one of them is "gait", `tag != gait`
// when none is. A comparison with a field the record lacks (a take without a motion index
// has no RightKnee.max) is false, whatever the operator.
#ifndef MocapQuery_h
#define MocapQuery_h

#include "MocapVTKIODatabaseModule.h" // for export macro

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mocap
{
namespace db
{
/// What a query sees of one take.
struct QueryRecord
{
  std::map<std::string, double> Numbers;
  std::map<std::string, std::vector<std::string>> Texts;
};

class MOCAPVTKIODATABASE_EXPORT Query
{
public:
  Query();
  ~Query();
  Query(Query&&) noexcept;
  Query& operator=(Query&&) noexcept;
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;

  /**
   * Parse `text`. `isField(name, isNumber)` says whether `name` is a field and of which kind
   * (numbers take < <= > >=; texts take ~); an unknown field, a misplaced operator or a
   * syntax error fails with a message naming it and its position (1-based character).
   */
  bool Parse(const std::string& text,
    bool (*isField)(const std::string& name, bool& isNumber), std::string& error);

  /// Whether `record` satisfies the parsed query (an empty query matches everything).
  bool Matches(const QueryRecord& record) const;

  struct Node;

private:
  std::unique_ptr<Node> Root;
};
} // namespace db
} // namespace mocap

#endif
