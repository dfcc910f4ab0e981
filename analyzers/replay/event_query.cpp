#include "analyzers/replay/event_query.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <functional>

namespace skillscope::replay {

enum class FieldType { kText, kNumber, kBool };
enum class Op { kEq, kNe, kLt, kLe, kGt, kGe };

struct EventQuery::Node {
  enum class Type { kAnd, kOr, kNot, kCompare, kTruth } type = Type::kTruth;
  std::string field;
  FieldType field_type = FieldType::kText;
  Op op = Op::kEq;
  std::string text;  // lower case
  double number = 0;
  std::shared_ptr<const Node> a, b;
};

namespace {

using Node = EventQuery::Node;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

struct FieldDef {
  const char* name;
  FieldType type;
};
constexpr FieldDef kFields[] = {
    {"kind", FieldType::kText},
    {"team", FieldType::kText},
    {"robot", FieldType::kNumber},
    {"outcome", FieldType::kText},
    {"skill", FieldType::kText},
    {"sda_skill", FieldType::kText},
    {"threat_at_start", FieldType::kBool},
    {"agrees", FieldType::kBool},
    {"shot", FieldType::kBool},
    {"set_piece", FieldType::kBool},
    {"half", FieldType::kText},
    {"t", FieldType::kNumber},
    {"t_end", FieldType::kNumber},
    {"duration", FieldType::kNumber},
    {"e", FieldType::kNumber},
};

std::string text_of(const EventRow& r, const std::string& f) {
  if (f == "kind") return row_kind_name(r.kind);
  if (f == "team") return r.team ? team_name(*r.team) : "";
  if (f == "outcome") return lower(r.outcome);
  if (f == "skill") return lower(r.skill);
  if (f == "sda_skill") return lower(r.sda_skill);
  return r.half;
}

std::optional<double> number_of(const EventRow& r, const std::string& f) {
  if (f == "robot") return r.robot < 0 ? std::nullopt : std::optional<double>(r.robot);
  if (f == "t") return r.t;
  if (f == "t_end") return r.t_end;
  if (f == "duration") return r.t_end - r.t;
  return r.e;
}

std::optional<bool> bool_of(const EventRow& r, const std::string& f) {
  if (f == "threat_at_start") return r.threat_at_start;
  if (f == "agrees") {
    if (r.sda_skill.empty() || r.skill.empty()) return std::nullopt;
    return lower(r.sda_skill) == lower(r.skill);
  }
  if (f == "shot") return r.shot;
  return r.set_piece;
}

template <typename T>
bool compare(const T& a, Op op, const T& b) {
  switch (op) {
    case Op::kEq: return a == b;
    case Op::kNe: return a != b;
    case Op::kLt: return a < b;
    case Op::kLe: return a <= b;
    case Op::kGt: return a > b;
    case Op::kGe: return a >= b;
  }
  return false;
}

bool eval(const Node& n, const EventRow& r) {
  switch (n.type) {
    case Node::Type::kAnd: return eval(*n.a, r) && eval(*n.b, r);
    case Node::Type::kOr: return eval(*n.a, r) || eval(*n.b, r);
    case Node::Type::kNot: return !eval(*n.a, r);
    case Node::Type::kTruth:
      if (n.field_type == FieldType::kBool) return bool_of(r, n.field).value_or(false);
      return !text_of(r, n.field).empty();
    case Node::Type::kCompare: break;
  }
  switch (n.field_type) {
    case FieldType::kText: return compare(text_of(r, n.field), n.op, n.text);
    case FieldType::kNumber: {
      auto v = number_of(r, n.field);
      return v && compare(*v, n.op, n.number);
    }
    case FieldType::kBool: {
      auto v = bool_of(r, n.field);
      return v && compare(*v, n.op, n.number != 0);
    }
  }
  return false;
}

struct Token {
  enum class Kind { kWord, kNumber, kOp, kOpen, kClose, kEnd } kind = Kind::kEnd;
  std::string text;
  std::size_t column = 0;  // 1-based
};

Result<std::vector<Token>> tokenize(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  auto err = [&](std::size_t col, const std::string& what) {
    return Error::of(ErrorCode::kInvalidArgument, "query", std::nullopt,
                     "column " + std::to_string(col) + ": " + what);
  };
  while (i < s.size()) {
    const char c = s[i];
    const std::size_t col = i + 1;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(' || c == ')') {
      out.push_back({c == '(' ? Token::Kind::kOpen : Token::Kind::kClose, std::string(1, c), col});
      ++i;
    } else if (c == '=' || c == '!' || c == '<' || c == '>') {
      std::string op(1, c);
      if (i + 1 < s.size() && s[i + 1] == '=') op += '=';
      if (op == "!") return err(col, "expected '!=' after '!'");
      i += op.size();
      if (op == "==") op = "=";
      out.push_back({Token::Kind::kOp, op, col});
    } else if (c == '"' || c == '\'') {
      const std::size_t end = s.find(c, i + 1);
      if (end == std::string::npos) return err(col, "the quoted value is not closed");
      out.push_back({Token::Kind::kWord, s.substr(i + 1, end - i - 1), col});
      i = end + 1;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' ||
                              s[j] == '-' || s[j] == '.')) {
        ++j;
      }
      std::string w = s.substr(i, j - i);
      double v = 0;
      auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
      const bool number = ec == std::errc() && p == w.data() + w.size();
      out.push_back({number ? Token::Kind::kNumber : Token::Kind::kWord, w, col});
      i = j;
    } else {
      return err(col, std::string("unexpected character '") + c + "'");
    }
  }
  out.push_back({Token::Kind::kEnd, "", s.size() + 1});
  return out;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : t_(std::move(tokens)) {}

  Result<std::shared_ptr<const Node>> parse() {
    auto e = expr();
    if (!e) return e;
    if (peek().kind != Token::Kind::kEnd) return error("expected 'and', 'or' or the end");
    return e;
  }

 private:
  const Token& peek() const { return t_[pos_]; }
  bool keyword(const char* k) const {
    return peek().kind == Token::Kind::kWord && lower(peek().text) == k;
  }
  Error error(const std::string& expected) const {
    const Token& tok = peek();
    const std::string found = tok.kind == Token::Kind::kEnd ? "the end" : "'" + tok.text + "'";
    return Error::of(ErrorCode::kInvalidArgument, "query", std::nullopt,
                     "column " + std::to_string(tok.column) + ": " + expected + ", found " + found);
  }
  static std::shared_ptr<const Node> join(Node::Type type, std::shared_ptr<const Node> a,
                                          std::shared_ptr<const Node> b) {
    auto n = std::make_shared<Node>();
    n->type = type;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }

  Result<std::shared_ptr<const Node>> expr() {
    auto left = conjunction();
    while (left && keyword("or")) {
      ++pos_;
      auto right = conjunction();
      if (!right) return right;
      left = join(Node::Type::kOr, *left, *right);
    }
    return left;
  }

  Result<std::shared_ptr<const Node>> conjunction() {
    auto left = unary();
    while (left && keyword("and")) {
      ++pos_;
      auto right = unary();
      if (!right) return right;
      left = join(Node::Type::kAnd, *left, *right);
    }
    return left;
  }

  Result<std::shared_ptr<const Node>> unary() {
    if (keyword("not")) {
      ++pos_;
      auto inner = unary();
      if (!inner) return inner;
      return join(Node::Type::kNot, *inner, nullptr);
    }
    if (peek().kind == Token::Kind::kOpen) {
      ++pos_;
      auto inner = expr();
      if (!inner) return inner;
      if (peek().kind != Token::Kind::kClose) return error("expected ')'");
      ++pos_;
      return inner;
    }
    return comparison();
  }

  Result<std::shared_ptr<const Node>> comparison() {
    if (peek().kind != Token::Kind::kWord) return error("expected a field");
    const std::string name = lower(peek().text);
    const FieldDef* def = nullptr;
    for (const FieldDef& f : kFields) {
      if (name == f.name) def = &f;
    }
    if (!def) {
      std::string known;
      for (const std::string& f : query_fields()) known += (known.empty() ? "" : ", ") + f;
      return error("expected a field (" + known + ")");
    }
    ++pos_;
    auto n = std::make_shared<Node>();
    n->field = def->name;
    n->field_type = def->type;
    if (peek().kind != Token::Kind::kOp) {
      if (def->type == FieldType::kNumber)
        return error("expected a comparison after '" + name + "'");
      n->type = Node::Type::kTruth;
      return std::shared_ptr<const Node>(n);
    }
    const std::string op = peek().text;
    n->op = op == "="    ? Op::kEq
            : op == "!=" ? Op::kNe
            : op == "<"  ? Op::kLt
            : op == "<=" ? Op::kLe
            : op == ">"  ? Op::kGt
                         : Op::kGe;
    if (def->type != FieldType::kNumber && n->op != Op::kEq && n->op != Op::kNe) {
      return error("expected '=' or '!=' after '" + name + "'");
    }
    ++pos_;
    n->type = Node::Type::kCompare;
    if (auto s = value(*n); !s) return s.error();
    ++pos_;
    return std::shared_ptr<const Node>(n);
  }

  Status value(Node& n) const {
    const Token& tok = peek();
    if (tok.kind != Token::Kind::kWord && tok.kind != Token::Kind::kNumber)
      return error("expected a value");
    const std::string v = lower(tok.text);
    switch (n.field_type) {
      case FieldType::kNumber:
        if (tok.kind != Token::Kind::kNumber) return error("expected a number");
        std::from_chars(tok.text.data(), tok.text.data() + tok.text.size(), n.number);
        return {};
      case FieldType::kBool:
        if (v != "true" && v != "false" && v != "1" && v != "0")
          return error("expected true or false");
        n.number = v == "true" || v == "1" ? 1 : 0;
        return {};
      case FieldType::kText: break;
    }
    if (n.field == "kind" && !parse_row_kind(v)) {
      std::string kinds;
      for (int k = 0; k < kRowKindCount; ++k)
        kinds += (k ? ", " : "") + std::string(row_kind_name(RowKind(k)));
      return error("expected a kind (" + kinds + ")");
    }
    if (n.field == "team" && v != "yellow" && v != "blue") return error("expected yellow or blue");
    n.text = v;
    return {};
  }

  std::vector<Token> t_;
  std::size_t pos_ = 0;
};

bool passes_filter(const EventRow& r, const EventFilter& f) {
  if (!f.kinds.empty() && std::find(f.kinds.begin(), f.kinds.end(), r.kind) == f.kinds.end())
    return false;
  if (f.team && r.team != f.team) return false;
  if (f.robot && r.robot != *f.robot) return false;
  if (f.outcome && lower(r.outcome) != lower(*f.outcome)) return false;
  if (f.skill && lower(r.skill) != lower(*f.skill)) return false;
  if (f.half && r.half != *f.half) return false;
  if (f.from && r.t < *f.from) return false;
  if (f.to && r.t > *f.to) return false;
  return f.query.matches(r);
}

}  // namespace

const std::vector<std::string>& query_fields() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const FieldDef& f : kFields) v.emplace_back(f.name);
    return v;
  }();
  return names;
}

Result<EventQuery> EventQuery::parse(const std::string& text) {
  EventQuery q;
  if (std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); }))
    return q;
  auto tokens = tokenize(text);
  if (!tokens) return tokens.error();
  auto root = Parser(std::move(*tokens)).parse();
  if (!root) return root.error();
  q.root_ = *root;
  return q;
}

bool EventQuery::matches(const EventRow& row) const { return !root_ || eval(*root_, row); }

std::vector<std::size_t> filter_rows(const std::vector<EventRow>& rows, const EventFilter& filter) {
  std::vector<std::size_t> out;
  out.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (passes_filter(rows[i], filter)) out.push_back(i);
  }
  return out;
}

void sort_rows(const std::vector<EventRow>& rows, std::vector<std::size_t>& indices,
               RowColumn column, bool ascending) {
  auto key_less = [column](const EventRow& a, const EventRow& b) {
    switch (column) {
      case RowColumn::kTime: return a.t < b.t;
      case RowColumn::kKind: return a.kind < b.kind;
      case RowColumn::kTeam: return a.team < b.team;
      case RowColumn::kRobot: return a.robot < b.robot;
      case RowColumn::kOutcome: return a.outcome < b.outcome;
      case RowColumn::kSkill: return a.skill < b.skill;
      case RowColumn::kSkillConfidence: return a.skill_confidence < b.skill_confidence;
      case RowColumn::kSdaSkill: return a.sda_skill < b.sda_skill;
      case RowColumn::kThreat: return a.threat_at_start < b.threat_at_start;
      case RowColumn::kE: return a.e < b.e;
      case RowColumn::kHalf: return a.half < b.half;
      case RowColumn::kDuration: return a.t_end - a.t < b.t_end - b.t;
    }
    return false;
  };
  std::stable_sort(indices.begin(), indices.end(), [&](std::size_t x, std::size_t y) {
    return ascending ? key_less(rows[x], rows[y]) : key_less(rows[y], rows[x]);
  });
}

}  // namespace skillscope::replay
