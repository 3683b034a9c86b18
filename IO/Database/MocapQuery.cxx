#include "MocapQuery.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace mocap
{
namespace db
{
struct Query::Node
{
  enum Kind
  {
    And,
    Or,
    Not,
    Compare
  } Type = Compare;
  std::unique_ptr<Node> Left, Right;
  std::string Field;
  std::string Op;
  bool NumberField = true;
  double Number = 0;
  std::string Text;
};

namespace
{
struct Token
{
  enum Kind
  {
    Word,   // field, keyword or bare value
    Quoted, // 'text' or "text"
    Op,
    Open,
    Close,
    End
  } Type = End;
  std::string Text;
  std::size_t Position = 0; // 1-based
};

std::string Lower(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

bool Tokenise(const std::string& text, std::vector<Token>& tokens, std::string& error)
{
  std::size_t i = 0;
  while (i < text.size())
  {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c)))
    {
      ++i;
      continue;
    }
    Token t;
    t.Position = i + 1;
    if (c == '(' || c == ')')
    {
      t.Type = c == '(' ? Token::Open : Token::Close;
      t.Text = std::string(1, c);
      ++i;
    }
    else if (c == '\'' || c == '"')
    {
      const std::size_t close = text.find(c, i + 1);
      if (close == std::string::npos)
      {
        error = "unterminated text starting at character " + std::to_string(i + 1);
        return false;
      }
      t.Type = Token::Quoted;
      t.Text = text.substr(i + 1, close - i - 1);
      i = close + 1;
    }
    else if (c == '<' || c == '>' || c == '=' || c == '!' || c == '~')
    {
      t.Type = Token::Op;
      t.Text = std::string(1, c);
      ++i;
      if (i < text.size() && text[i] == '=' && c != '~')
      {
        t.Text += '=';
        ++i;
      }
      if (t.Text == "!")
      {
        error = "'!' must be '!=' at character " + std::to_string(t.Position);
        return false;
      }
    }
    else
    {
      t.Type = Token::Word;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
        std::string("()<>=!~'\"").find(text[i]) == std::string::npos)
      {
        t.Text += text[i++];
      }
    }
    tokens.push_back(t);
  }
  Token end;
  end.Position = text.size() + 1;
  tokens.push_back(end);
  return true;
}

struct Parser
{
  const std::vector<Token>& Tokens;
  bool (*IsField)(const std::string&, bool&);
  std::string& Error;
  std::size_t Next = 0;

  const Token& Peek() const { return this->Tokens[this->Next]; }
  bool IsKeyword(const char* word) const
  {
    return this->Peek().Type == Token::Word && Lower(this->Peek().Text) == word;
  }
  std::string Where(const Token& t) const
  {
    return t.Type == Token::End ? "at the end" : "at character " + std::to_string(t.Position);
  }

  std::unique_ptr<Query::Node> Expression()
  {
    auto left = this->AndExpression();
    while (left && this->IsKeyword("or"))
    {
      ++this->Next;
      auto right = this->AndExpression();
      if (!right)
      {
        return nullptr;
      }
      auto node = std::make_unique<Query::Node>();
      node->Type = Query::Node::Or;
      node->Left = std::move(left);
      node->Right = std::move(right);
      left = std::move(node);
    }
    return left;
  }

  std::unique_ptr<Query::Node> AndExpression()
  {
    auto left = this->Unary();
    while (left && this->IsKeyword("and"))
    {
      ++this->Next;
      auto right = this->Unary();
      if (!right)
      {
        return nullptr;
      }
      auto node = std::make_unique<Query::Node>();
      node->Type = Query::Node::And;
      node->Left = std::move(left);
      node->Right = std::move(right);
      left = std::move(node);
    }
    return left;
  }

  std::unique_ptr<Query::Node> Unary()
  {
    if (this->IsKeyword("not"))
    {
      ++this->Next;
      auto inner = this->Unary();
      if (!inner)
      {
        return nullptr;
      }
      auto node = std::make_unique<Query::Node>();
      node->Type = Query::Node::Not;
      node->Left = std::move(inner);
      return node;
    }
    if (this->Peek().Type == Token::Open)
    {
      ++this->Next;
      auto inner = this->Expression();
      if (!inner)
      {
        return nullptr;
      }
      if (this->Peek().Type != Token::Close)
      {
        this->Error = "expected ')' " + this->Where(this->Peek());
        return nullptr;
      }
      ++this->Next;
      return inner;
    }
    return this->Comparison();
  }

  std::unique_ptr<Query::Node> Comparison()
  {
    const Token& field = this->Peek();
    if (field.Type != Token::Word)
    {
      this->Error = "expected a field name " + this->Where(field);
      return nullptr;
    }
    auto node = std::make_unique<Query::Node>();
    node->Field = field.Text;
    if (!this->IsField(node->Field, node->NumberField))
    {
      this->Error = "unknown field '" + field.Text + "' " + this->Where(field) +
        " (see Documentation/Database.md for the fields)";
      return nullptr;
    }
    ++this->Next;
    const Token& op = this->Peek();
    if (op.Type != Token::Op)
    {
      this->Error = "expected an operator (< <= > >= = != ~) after '" + field.Text + "' " +
        this->Where(op);
      return nullptr;
    }
    node->Op = op.Text == "==" ? "=" : op.Text;
    const bool ordering = node->Op[0] == '<' || node->Op[0] == '>';
    if (node->NumberField && node->Op == "~")
    {
      this->Error = "'~' compares texts, and '" + field.Text + "' is a number " + this->Where(op);
      return nullptr;
    }
    if (!node->NumberField && ordering)
    {
      this->Error = "'" + op.Text + "' compares numbers, and '" + field.Text + "' is a text " +
        this->Where(op);
      return nullptr;
    }
    ++this->Next;
    const Token& value = this->Peek();
    if (value.Type != Token::Word && value.Type != Token::Quoted)
    {
      this->Error = "expected a value after '" + field.Text + " " + op.Text + "' " +
        this->Where(value);
      return nullptr;
    }
    if (node->NumberField)
    {
      char* end = nullptr;
      node->Number = std::strtod(value.Text.c_str(), &end);
      if (value.Text.empty() || *end != '\0' || !std::isfinite(node->Number))
      {
        this->Error = "'" + field.Text + "' is a number, and '" + value.Text + "' is not " +
          this->Where(value);
        return nullptr;
      }
    }
    node->Text = value.Text;
    ++this->Next;
    return node;
  }
};

bool Evaluate(const Query::Node& node, const QueryRecord& record)
{
  switch (node.Type)
  {
    case Query::Node::And:
      return Evaluate(*node.Left, record) && Evaluate(*node.Right, record);
    case Query::Node::Or:
      return Evaluate(*node.Left, record) || Evaluate(*node.Right, record);
    case Query::Node::Not:
      return !Evaluate(*node.Left, record);
    case Query::Node::Compare:
      break;
  }
  if (node.NumberField)
  {
    const auto it = record.Numbers.find(node.Field);
    if (it == record.Numbers.end() || std::isnan(it->second))
    {
      return false;
    }
    const double v = it->second, x = node.Number;
    if (node.Op == "<")
      return v < x;
    if (node.Op == "<=")
      return v <= x;
    if (node.Op == ">")
      return v > x;
    if (node.Op == ">=")
      return v >= x;
    if (node.Op == "=")
      return v == x;
    return v != x;
  }
  const auto it = record.Texts.find(node.Field);
  if (it == record.Texts.end())
  {
    return false;
  }
  bool any = false;
  for (const std::string& v : it->second)
  {
    if (node.Op == "~" ? v.find(node.Text) != std::string::npos : v == node.Text)
    {
      any = true;
      break;
    }
  }
  return node.Op == "!=" ? !any : any;
}
} // namespace

Query::Query() = default;
Query::~Query() = default;
Query::Query(Query&&) noexcept = default;
Query& Query::operator=(Query&&) noexcept = default;

bool Query::Parse(const std::string& text, bool (*isField)(const std::string&, bool&),
  std::string& error)
{
  this->Root.reset();
  std::vector<Token> tokens;
  if (!Tokenise(text, tokens, error))
  {
    return false;
  }
  if (tokens.size() == 1)
  {
    return true; // empty: matches everything
  }
  Parser parser{ tokens, isField, error };
  auto root = parser.Expression();
  if (!root)
  {
    return false;
  }
  if (parser.Peek().Type != Token::End)
  {
    error = "expected 'and', 'or' or the end " + parser.Where(parser.Peek()) + ", found '" +
      parser.Peek().Text + "'";
    return false;
  }
  this->Root = std::move(root);
  return true;
}

bool Query::Matches(const QueryRecord& record) const
{
  return !this->Root || Evaluate(*this->Root, record);
}
} // namespace db
} // namespace mocap
