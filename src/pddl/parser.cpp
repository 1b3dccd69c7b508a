#include "pddl/parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <set>
#include <unordered_map>

#include "core/error.h"
#include "core/files.h"
#include "pddl/lexer.h"

namespace di::pddl {

namespace {

using detail::Lexer;
using detail::Token;
using detail::TokenKind;

// Conjunctions nest by recursion; real files nest two or three levels, so this only stops hostile
// input from exhausting the stack.
constexpr int kMaxDepth = 64;

// Flags and constructs outside the subset, refused by name with what they belong to.
struct Refusal {
  std::string_view word;
  std::string_view feature;
};

constexpr std::array kSupportedRequirements = {
    std::string_view(":strips"), std::string_view(":typing"),
    std::string_view(":negative-preconditions"), std::string_view(":equality"),
    // ADL is accepted as a flag (many STRIPS files declare it); its constructs are refused when
    // used.
    std::string_view(":adl")};

constexpr std::array kKnownRequirements = {std::string_view(":disjunctive-preconditions"),
                                           std::string_view(":existential-preconditions"),
                                           std::string_view(":universal-preconditions"),
                                           std::string_view(":quantified-preconditions"),
                                           std::string_view(":conditional-effects"),
                                           std::string_view(":fluents"),
                                           std::string_view(":numeric-fluents"),
                                           std::string_view(":object-fluents"),
                                           std::string_view(":durative-actions"),
                                           std::string_view(":duration-inequalities"),
                                           std::string_view(":continuous-effects"),
                                           std::string_view(":derived-predicates"),
                                           std::string_view(":timed-initial-literals"),
                                           std::string_view(":preferences"),
                                           std::string_view(":constraints"),
                                           std::string_view(":action-costs"),
                                           std::string_view(":time"),
                                           std::string_view(":open-world"),
                                           std::string_view(":true-negation"),
                                           std::string_view(":ucpop")};

constexpr std::array kRefusedConstructs = {
    Refusal{"or", "disjunctive preconditions"},
    Refusal{"imply", "disjunctive preconditions"},
    Refusal{"exists", "existential preconditions"},
    Refusal{"forall", "universal quantification"},
    Refusal{"when", "conditional effects"},
    Refusal{"increase", "action costs and numeric fluents"},
    Refusal{"decrease", "numeric fluents"},
    Refusal{"assign", "numeric fluents"},
    Refusal{"scale-up", "numeric fluents"},
    Refusal{"scale-down", "numeric fluents"},
    Refusal{"<", "numeric fluents"},
    Refusal{">", "numeric fluents"},
    Refusal{"<=", "numeric fluents"},
    Refusal{">=", "numeric fluents"},
    Refusal{"preference", "preferences"},
    Refusal{"at-most-once", "constraints"},
    Refusal{"sometime", "constraints"},
    Refusal{"always", "constraints"},
};

constexpr std::array kRefusedSections = {
    Refusal{":functions", "numeric fluents"},
    Refusal{":durative-action", "durative actions"},
    Refusal{":derived", "derived predicates"},
    Refusal{":constraints", "constraints"},
    Refusal{":process", "processes"},
    Refusal{":event", "events"},
    Refusal{":metric", "action costs"},
    Refusal{":length", "plan length constraints"},
    Refusal{":timed-initial-literals", "timed initial literals"},
};

constexpr std::array kReservedPredicateNames = {std::string_view("and"), std::string_view("not"),
                                                std::string_view("either"), std::string_view("=")};

template <std::size_t N>
const Refusal* find_refusal(const std::array<Refusal, N>& table, std::string_view word) {
  for (const Refusal& r : table) {
    if (r.word == word)
      return &r;
  }
  return nullptr;
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& table, std::string_view word) {
  return std::find(table.begin(), table.end(), word) != table.end();
}

std::string plural(int n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

std::string type_list_name(const Domain& domain, const std::vector<TypeId>& types) {
  auto name = [&](TypeId t) {
    return t >= 0 && t < static_cast<int>(domain.types.size())
               ? domain.types[static_cast<std::size_t>(t)].name
               : std::string("?");
  };
  if (types.size() == 1)
    return fmt::format("'{}'", name(types[0]));
  std::string s = "(either";
  for (TypeId t : types)
    s += " " + name(t);
  return s + ")";
}

// Name lookup that stays a linear scan for the small sets planners usually see and switches to a
// hash map when a set grows large.
class NameIndex {
 public:
  void add(std::string_view name, int id) {
    names_.push_back(std::string(name));
    ids_.push_back(id);
    if (!map_.empty() || names_.size() > kLinearLimit) {
      if (map_.empty()) {
        for (std::size_t i = 0; i < names_.size(); ++i)
          map_.emplace(names_[i], ids_[i]);
      } else {
        map_.emplace(names_.back(), id);
      }
    }
  }
  std::optional<int> find(std::string_view name) const {
    if (!map_.empty()) {
      auto it = map_.find(std::string(name));
      if (it == map_.end())
        return std::nullopt;
      return it->second;
    }
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name)
        return ids_[i];
    }
    return std::nullopt;
  }

 private:
  static constexpr std::size_t kLinearLimit = 24;
  std::vector<std::string> names_;
  std::vector<int> ids_;
  std::unordered_map<std::string, int> map_;
};

// Parsing machinery shared by domains, problems and plans.
class ParserBase {
 protected:
  ParserBase(std::string_view text, const std::string& file) : lex_(text, file) {}

  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    lex_.fail(at, message);
  }
  [[noreturn]] void fail_expected(const Token& at, std::string_view what) const {
    if (at.kind == TokenKind::kEnd)
      fail(at, fmt::format("unexpected end of file: expected {}", what));
    fail(at, fmt::format("expected {} but found {}", what, detail::describe(at)));
  }

  Token expect_open() {
    if (!lex_.at(TokenKind::kOpen))
      fail_expected(lex_.peek(), "'('");
    return lex_.next();
  }
  Token expect_close() {
    if (!lex_.at(TokenKind::kClose))
      fail_expected(lex_.peek(), "')'");
    return lex_.next();
  }
  Token expect_symbol(std::string_view what) {
    if (!lex_.at(TokenKind::kSymbol))
      fail_expected(lex_.peek(), what);
    return lex_.next();
  }
  void expect_word(std::string_view word) {
    if (!lex_.at(TokenKind::kSymbol) || lex_.peek().text != word) {
      fail_expected(lex_.peek(), fmt::format("'{}'", word));
    }
    lex_.next();
  }
  // A name: a symbol that is not a variable, a keyword or the type dash.
  Token expect_name(std::string_view what) {
    Token t = expect_symbol(what);
    check_name(t, what);
    return t;
  }
  void check_name(const Token& t, std::string_view what) const {
    char c = t.text[0];
    if (c == '?' || c == ':' || t.text == "-") {
      fail(t, fmt::format("expected {} but found '{}'", what, t.text));
    }
  }
  void expect_end() {
    if (!lex_.at(TokenKind::kEnd)) {
      fail(lex_.peek(), fmt::format("unexpected {} after the end of the definition",
                                    detail::describe(lex_.peek())));
    }
  }

  void refuse_construct(const Token& head) const {
    if (const Refusal* r = find_refusal(kRefusedConstructs, head.text)) {
      fail(head, fmt::format("'{}' ({}) is not supported", head.text, r->feature));
    }
  }

  // A conjunction of literals: "()", an atom, "(not atom)", or "(and ...)" of them, nested at
  // most kMaxDepth deep. For each literal, on_literal(head, positive) reads the rest of its atom
  // after the head token (`what` names what a head may be, for messages).
  template <class OnLiteral>
  void parse_conjunction(std::string_view what, const OnLiteral& on_literal, int depth = 0) {
    Token open = expect_open();
    if (depth > kMaxDepth)
      fail(open, fmt::format("nesting deeper than {} levels", kMaxDepth));
    if (lex_.at(TokenKind::kClose)) {
      lex_.next();
      return;
    }
    Token head = expect_symbol(what);
    if (head.text == "and") {
      while (!lex_.at(TokenKind::kClose))
        parse_conjunction(what, on_literal, depth + 1);
      expect_close();
      return;
    }
    const bool positive = head.text != "not";
    if (!positive) {
      expect_open();
      head = expect_symbol("an atom after 'not'");
      if (head.text == "and" || head.text == "not")
        fail(head, "'not' may only negate an atom");
    }
    on_literal(head, positive);
    if (!positive)
      expect_close();
  }

  // The predicate an atom's head names (kEquality for "=") and its arity; `find` looks a predicate
  // name up in `domain`.
  template <class Find>
  std::pair<PredicateId, int> atom_head(const Token& head, const Domain& domain,
                                        const Find& find) const {
    if (head.text == "=")
      return {kEquality, 2};
    refuse_construct(head);
    check_name(head, "a predicate name");
    auto id = find(head.text);
    if (!id)
      fail(head, fmt::format("unknown predicate '{}'", head.text));
    return {*id, domain.predicates[static_cast<std::size_t>(*id)].arity()};
  }

  // (:requirements :a :b ...) after the keyword; refuses flags outside the subset.
  std::vector<std::string> parse_requirements() {
    std::vector<std::string> flags;
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("a requirement flag such as ':strips'");
      if (t.text[0] != ':')
        fail_expected(t, "a requirement flag such as ':strips'");
      if (!contains(kSupportedRequirements, t.text)) {
        if (contains(kKnownRequirements, t.text)) {
          fail(t, fmt::format("requirement '{}' is not supported (supported: :strips, :typing, "
                              ":negative-preconditions, :equality)",
                              t.text));
        }
        fail(t, fmt::format("unknown requirement '{}'", t.text));
      }
      flags.emplace_back(t.text);
    }
    expect_close();
    return flags;
  }

  Lexer lex_;
};

// ---------------------------------------------------------------------------------------------
// Domains

class DomainParser : ParserBase {
 public:
  DomainParser(std::string_view text, const std::string& file, DomainSource* source)
      : ParserBase(text, file), source_(source) {}

  Domain parse() {
    expect_open();
    expect_word("define");
    expect_open();
    expect_word("domain");
    const Token name = expect_name("a domain name");
    domain_.name = std::string(name.text);
    expect_close();
    type_index_.add("object", kObjectType);
    if (source_) {
      *source_ = {};
      source_->domain = at(name);
      source_->types.push_back({lex_.file(), 0, 0});  // "object"
    }
    bool seen_requirements = false, seen_types = false, seen_constants = false,
         seen_predicates = false;
    auto once = [&](bool& seen, const Token& t) {
      if (seen)
        fail(t, fmt::format("duplicate '{}' section", t.text));
      seen = true;
    };
    while (!lex_.at(TokenKind::kClose)) {
      expect_open();
      Token section = expect_symbol("a section such as ':predicates' or ':action'");
      if (section.text == ":requirements") {
        once(seen_requirements, section);
        domain_.requirements = parse_requirements();
      } else if (section.text == ":types") {
        once(seen_types, section);
        parse_types();
      } else if (section.text == ":constants") {
        once(seen_constants, section);
        parse_constants();
      } else if (section.text == ":predicates") {
        once(seen_predicates, section);
        parse_predicates();
      } else if (section.text == ":action") {
        parse_action();
      } else if (const Refusal* r = find_refusal(kRefusedSections, section.text)) {
        fail(section, fmt::format("'{}' ({}) is not supported", section.text, r->feature));
      } else {
        fail(section, fmt::format("unknown domain section '{}'", section.text));
      }
    }
    expect_close();
    expect_end();
    return std::move(domain_);
  }

 private:
  SourceLocation at(const Token& t) const { return {lex_.file(), t.line, t.column}; }
  void record(std::vector<SourceLocation> DomainSource::*list, const Token& t) {
    if (source_)
      (source_->*list).push_back(at(t));
  }

  TypeId declare_type(const Token& token) {
    auto id = static_cast<TypeId>(domain_.types.size());
    domain_.types.push_back(Type{std::string(token.text), kObjectType});
    type_index_.add(token.text, id);
    record(&DomainSource::types, token);
    return id;
  }

  TypeId resolve_type(const Token& t) const {
    check_name(t, "a type name");
    if (auto id = type_index_.find(t.text))
      return *id;
    fail(t, fmt::format("unknown type '{}'", t.text));
  }

  // After '-': a type name or (either t1 t2 ...).
  std::vector<TypeId> parse_type_spec(bool allow_either) {
    if (lex_.at(TokenKind::kOpen)) {
      Token open = lex_.next();
      if (!allow_either)
        fail(open, "'either' is not allowed here: an object has exactly one type");
      expect_word("either");
      std::vector<TypeId> types;
      while (!lex_.at(TokenKind::kClose))
        types.push_back(resolve_type(expect_symbol("a type name")));
      if (types.empty())
        fail(lex_.peek(), "'either' needs at least one type");
      expect_close();
      return types;
    }
    return {resolve_type(expect_symbol("a type name after '-'"))};
  }

  // A typed list of variables (?x ?y - t ...) up to and including ')'.
  // Predicate declarations may repeat a name (logistics declares "(in ?obj ?obj)"); actions may
  // not.
  std::vector<Parameter> parse_parameters(bool unique_names) {
    std::vector<Parameter> params;
    std::size_t untyped_from = 0;
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("a parameter such as '?x'");
      if (t.text == "-") {
        if (untyped_from == params.size())
          fail(t, "'-' without a parameter before it");
        std::vector<TypeId> types = parse_type_spec(true);
        for (std::size_t i = untyped_from; i < params.size(); ++i)
          params[i].types = types;
        untyped_from = params.size();
        continue;
      }
      if (t.text[0] != '?' || t.text.size() < 2)
        fail_expected(t, "a parameter such as '?x'");
      for (const Parameter& p : params) {
        if (unique_names && p.name == t.text)
          fail(t, fmt::format("duplicate parameter '{}'", t.text));
      }
      params.push_back(Parameter{std::string(t.text), {kObjectType}});
    }
    expect_close();
    return params;
  }

  // Types listed in the section get ids in list order; a parent that is never listed is declared
  // implicitly after them (as IPC files expect), so written domains read back with the same ids.
  void parse_types() {
    struct Entry {
      Token name;
      std::optional<Token> parent;
    };
    std::vector<Entry> entries;
    std::size_t untyped_from = 0;
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("a type name");
      if (t.text == "-") {
        if (untyped_from == entries.size())
          fail(t, "'-' without a type before it");
        if (lex_.at(TokenKind::kOpen))
          fail(lex_.peek(), "'either' is not supported as a parent type");
        Token parent = expect_symbol("a parent type after '-'");
        check_type_name(parent);
        for (std::size_t i = untyped_from; i < entries.size(); ++i)
          entries[i].parent = parent;
        untyped_from = entries.size();
        continue;
      }
      check_type_name(t);
      entries.push_back(Entry{t, std::nullopt});
    }
    expect_close();

    std::vector<Token> declared(domain_.types.size());  // where each type was declared
    for (const Entry& e : entries) {
      if (auto id = type_index_.find(e.name.text)) {
        if (*id != kObjectType)
          fail(e.name, fmt::format("duplicate type '{}'", e.name.text));
        continue;
      }
      declare_type(e.name);
      declared.push_back(e.name);
    }
    for (const Entry& e : entries) {
      if (e.parent && !type_index_.find(e.parent->text)) {
        declare_type(*e.parent);
        declared.push_back(*e.parent);
      }
    }
    for (const Entry& e : entries) {
      TypeId child = *type_index_.find(e.name.text);
      TypeId parent = e.parent ? *type_index_.find(e.parent->text) : kObjectType;
      if (child == kObjectType) {
        if (parent != kObjectType)
          fail(e.name, "type 'object' cannot have a parent");
        continue;
      }
      domain_.types[static_cast<std::size_t>(child)].parent = parent;
    }
    // Every parent chain must reach "object".
    const auto n = domain_.types.size();
    for (std::size_t start = 1; start < n; ++start) {
      TypeId t = static_cast<TypeId>(start);
      for (std::size_t steps = 0; t != kObjectType; ++steps) {
        if (steps > n) {  // after n steps the walk is inside the cycle
          auto at = static_cast<std::size_t>(t);
          fail(declared[at],
               fmt::format("type cycle: '{}' is its own ancestor", domain_.types[at].name));
        }
        t = domain_.types[static_cast<std::size_t>(t)].parent;
      }
    }
  }

  void check_type_name(const Token& t) const {
    check_name(t, "a type name");
    if (t.text == "either")
      fail(t, "'either' is not a type name");
  }

  void parse_constants() {
    std::size_t untyped_from = domain_.constants.size();
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("a constant name");
      if (t.text == "-") {
        if (untyped_from == domain_.constants.size())
          fail(t, "'-' without a constant before it");
        TypeId type = parse_type_spec(false)[0];
        for (std::size_t i = untyped_from; i < domain_.constants.size(); ++i) {
          domain_.constants[i].type = type;
        }
        untyped_from = domain_.constants.size();
        continue;
      }
      check_name(t, "a constant name");
      if (constant_index_.find(t.text))
        fail(t, fmt::format("duplicate constant '{}'", t.text));
      constant_index_.add(t.text, static_cast<int>(domain_.constants.size()));
      domain_.constants.push_back(Object{std::string(t.text), kObjectType});
      record(&DomainSource::constants, t);
    }
    expect_close();
  }

  void parse_predicates() {
    while (!lex_.at(TokenKind::kClose)) {
      expect_open();
      Token name = expect_name("a predicate name");
      if (contains(kReservedPredicateNames, name.text) ||
          find_refusal(kRefusedConstructs, name.text)) {
        fail(name, fmt::format("'{}' is reserved and cannot name a predicate", name.text));
      }
      if (predicate_index_.find(name.text)) {
        fail(name, fmt::format("duplicate predicate '{}'", name.text));
      }
      Predicate p{std::string(name.text), parse_parameters(false)};
      predicate_index_.add(name.text, static_cast<int>(domain_.predicates.size()));
      domain_.predicates.push_back(std::move(p));
      record(&DomainSource::predicates, name);
    }
    expect_close();
  }

  // After "(pred" or "(=": the terms and ')'.
  Atom parse_atom_rest(const Token& head, const std::vector<Parameter>& params) {
    Atom atom;
    const auto [predicate, arity] = atom_head(
        head, domain_, [&](std::string_view name) { return predicate_index_.find(name); });
    atom.predicate = predicate;
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("a parameter or a constant");
      if (t.text[0] == '?') {
        auto it = std::find_if(params.begin(), params.end(),
                               [&](const Parameter& p) { return p.name == t.text; });
        if (it == params.end())
          fail(t, fmt::format("undefined parameter '{}'", t.text));
        atom.args.push_back(Term::parameter(static_cast<int>(it - params.begin())));
      } else {
        check_name(t, "a parameter or a constant");
        auto c = constant_index_.find(t.text);
        if (!c)
          fail(t, fmt::format("unknown constant '{}'", t.text));
        atom.args.push_back(Term::constant(*c));
      }
    }
    expect_close();
    auto got = static_cast<int>(atom.args.size());
    if (got != arity) {
      fail(head, fmt::format("{} '{}' takes {}, got {}",
                             atom.predicate == kEquality ? "equality" : "predicate", head.text,
                             plural(arity, "argument"), got));
    }
    return atom;
  }

  void parse_precondition(const std::vector<Parameter>& params, std::vector<Literal>& out) {
    parse_conjunction("a predicate name, 'and' or 'not'", [&](const Token& head, bool positive) {
      out.push_back(Literal{parse_atom_rest(head, params), positive});
    });
  }

  void parse_effect(const std::vector<Parameter>& params, Action& action) {
    parse_conjunction("a predicate name, 'and' or 'not'", [&](const Token& head, bool positive) {
      if (head.text == "=")
        fail(head, "equality cannot be an effect");
      Atom atom = parse_atom_rest(head, params);
      (positive ? action.add_effects : action.delete_effects).push_back(std::move(atom));
    });
  }

  void parse_action() {
    Token name = expect_name("an action name");
    if (action_index_.find(name.text))
      fail(name, fmt::format("duplicate action '{}'", name.text));
    Action action;
    action.name = std::string(name.text);
    bool seen_parameters = false, seen_precondition = false, seen_effect = false;
    auto once = [&](bool& seen, const Token& t) {
      if (seen)
        fail(t, fmt::format("duplicate '{}' in action '{}'", t.text, action.name));
      seen = true;
    };
    while (!lex_.at(TokenKind::kClose)) {
      Token key = expect_symbol("':parameters', ':precondition', ':effect' or ')'");
      if (key.text == ":parameters") {
        once(seen_parameters, key);
        if (seen_precondition || seen_effect) {
          fail(key, "':parameters' must come before ':precondition' and ':effect'");
        }
        expect_open();
        action.parameters = parse_parameters(true);
      } else if (key.text == ":precondition") {
        once(seen_precondition, key);
        parse_precondition(action.parameters, action.precondition);
      } else if (key.text == ":effect") {
        once(seen_effect, key);
        parse_effect(action.parameters, action);
      } else if (key.text == ":duration" || key.text == ":condition") {
        fail(key, fmt::format("'{}' (durative actions) is not supported", key.text));
      } else {
        fail_expected(key, "':parameters', ':precondition', ':effect' or ')'");
      }
    }
    expect_close();
    action_index_.add(action.name, static_cast<int>(domain_.actions.size()));
    domain_.actions.push_back(std::move(action));
    record(&DomainSource::actions, name);
  }

  Domain domain_;
  NameIndex type_index_, constant_index_, predicate_index_, action_index_;
  DomainSource* source_ = nullptr;
};

// ---------------------------------------------------------------------------------------------
// Problems and plans: everything ground, names resolve to objects of the problem's object space.

class GroundParser : protected ParserBase {
 protected:
  GroundParser(std::string_view text, const std::string& file, const Domain& domain)
      : ParserBase(text, file), domain_(domain) {
    for (std::size_t i = 0; i < domain.constants.size(); ++i) {
      object_index_.add(domain.constants[i].name, static_cast<int>(i));
    }
  }

  const Object& object(ObjectId id) const {
    auto n = static_cast<ObjectId>(domain_.constants.size());
    return id < n ? domain_.constants[static_cast<std::size_t>(id)]
                  : objects_[static_cast<std::size_t>(id - n)];
  }

  ObjectId resolve_object(const Token& t) const {
    check_name(t, "an object name");
    auto id = object_index_.find(t.text);
    if (!id)
      fail(t, fmt::format("unknown object '{}'", t.text));
    return *id;
  }

  void check_binding(const Token& t, ObjectId id, const Parameter& param) const {
    const Object& o = object(id);
    if (!domain_.fits(o.type, param.types)) {
      fail(t, fmt::format("object '{}' of type '{}' cannot bind parameter {} of type {}", o.name,
                          domain_.types[static_cast<std::size_t>(o.type)].name, param.name,
                          type_list_name(domain_, param.types)));
    }
  }

  // After "(pred": ground terms and ')', type-checked against the predicate's parameters.
  GroundAtom parse_ground_atom_rest(const Token& head) {
    GroundAtom atom;
    const auto [predicate, arity] = atom_head(
        head, domain_, [&](std::string_view name) { return domain_.find_predicate(name); });
    atom.predicate = predicate;
    const Predicate* pred =
        predicate == kEquality ? nullptr : &domain_.predicates[static_cast<std::size_t>(predicate)];
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("an object name");
      if (t.text[0] == '?')
        fail(t, fmt::format("unexpected parameter '{}' in a ground atom", t.text));
      ObjectId id = resolve_object(t);
      auto i = atom.args.size();
      if (pred && i < pred->parameters.size())
        check_binding(t, id, pred->parameters[i]);
      atom.args.push_back(id);
    }
    expect_close();
    auto got = static_cast<int>(atom.args.size());
    if (got != arity) {
      fail(head, fmt::format("{} '{}' takes {}, got {}", pred ? "predicate" : "equality", head.text,
                             plural(arity, "argument"), got));
    }
    return atom;
  }

  const Domain& domain_;
  std::vector<Object> objects_;
  NameIndex object_index_;
};

class ProblemParser : GroundParser {
 public:
  ProblemParser(std::string_view text, const std::string& file, const Domain& domain)
      : GroundParser(text, file, domain) {}

  Problem parse() {
    expect_open();
    expect_word("define");
    expect_open();
    expect_word("problem");
    problem_.name = std::string(expect_name("a problem name").text);
    expect_close();
    bool seen_domain = false, seen_requirements = false, seen_objects = false, seen_init = false,
         seen_goal = false;
    auto once = [&](bool& seen, const Token& t) {
      if (seen)
        fail(t, fmt::format("duplicate '{}' section", t.text));
      seen = true;
    };
    Token end_of_header = lex_.peek();
    while (!lex_.at(TokenKind::kClose)) {
      expect_open();
      Token section = expect_symbol("a section such as ':objects' or ':init'");
      if (section.text == ":domain") {
        once(seen_domain, section);
        Token name = expect_name("a domain name");
        if (name.text != domain_.name) {
          fail(name, fmt::format("problem is for domain '{}' but the domain is '{}'", name.text,
                                 domain_.name));
        }
        problem_.domain_name = std::string(name.text);
        expect_close();
      } else if (section.text == ":requirements") {
        once(seen_requirements, section);
        parse_requirements();
      } else if (section.text == ":objects") {
        once(seen_objects, section);
        parse_objects();
      } else if (section.text == ":init") {
        once(seen_init, section);
        parse_init();
      } else if (section.text == ":goal") {
        once(seen_goal, section);
        parse_goal();
        expect_close();
      } else if (const Refusal* r = find_refusal(kRefusedSections, section.text)) {
        fail(section, fmt::format("'{}' ({}) is not supported", section.text, r->feature));
      } else {
        fail(section, fmt::format("unknown problem section '{}'", section.text));
      }
    }
    if (!seen_domain)
      fail(end_of_header, "missing '(:domain ...)'");
    expect_close();
    expect_end();
    problem_.objects = std::move(objects_);
    return std::move(problem_);
  }

 private:
  void parse_objects() {
    const auto base = static_cast<ObjectId>(domain_.constants.size());
    std::size_t untyped_from = objects_.size();
    // Problems may list a domain constant again (IPC files do); it stays the constant.
    std::vector<std::pair<Token, ObjectId>> repeated;
    std::size_t repeated_from = 0;
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("an object name");
      if (t.text == "-") {
        if (untyped_from == objects_.size() && repeated_from == repeated.size()) {
          fail(t, "'-' without an object before it");
        }
        if (lex_.at(TokenKind::kOpen)) {
          fail(lex_.peek(), "'either' is not allowed here: an object has exactly one type");
        }
        Token type_token = expect_symbol("a type name after '-'");
        check_name(type_token, "a type name");
        auto type = domain_.find_type(type_token.text);
        if (!type)
          fail(type_token, fmt::format("unknown type '{}'", type_token.text));
        for (std::size_t i = untyped_from; i < objects_.size(); ++i)
          objects_[i].type = *type;
        for (std::size_t i = repeated_from; i < repeated.size(); ++i) {
          check_repeated_constant(repeated[i].first, repeated[i].second, *type);
        }
        untyped_from = objects_.size();
        repeated_from = repeated.size();
        continue;
      }
      check_name(t, "an object name");
      if (auto id = object_index_.find(t.text)) {
        if (*id >= base)
          fail(t, fmt::format("duplicate object '{}'", t.text));
        repeated.emplace_back(t, *id);
        continue;
      }
      object_index_.add(t.text, base + static_cast<ObjectId>(objects_.size()));
      objects_.push_back(Object{std::string(t.text), kObjectType});
    }
    for (std::size_t i = repeated_from; i < repeated.size(); ++i) {
      check_repeated_constant(repeated[i].first, repeated[i].second, kObjectType);
    }
    expect_close();
  }

  void check_repeated_constant(const Token& t, ObjectId id, TypeId type) const {
    const Object& c = domain_.constants[static_cast<std::size_t>(id)];
    if (c.type != type && type != kObjectType) {
      fail(t, fmt::format("duplicate object '{}': it is a domain constant of type '{}'", c.name,
                          domain_.types[static_cast<std::size_t>(c.type)].name));
    }
  }

  void parse_init() {
    while (!lex_.at(TokenKind::kClose)) {
      expect_open();
      Token head = expect_symbol("a ground atom");
      if (head.text == "not")
        fail(head, "negative literals are not allowed in ':init'");
      if (head.text == "=")
        fail(head, "'=' in ':init' (numeric fluents) is not supported");
      problem_.init.push_back(parse_ground_atom_rest(head));
    }
    expect_close();
  }

  void parse_goal() {
    parse_conjunction("a ground atom, 'and' or 'not'", [&](const Token& head, bool positive) {
      problem_.goal.push_back(GroundLiteral{parse_ground_atom_rest(head), positive});
    });
  }

  Problem problem_;
};

// Plans and traces: ground actions (and, in traces, states) over a problem's objects.
class ExecutionParser : protected GroundParser {
 protected:
  ExecutionParser(std::string_view text, const std::string& file, const Domain& domain,
                  const Problem& problem)
      : GroundParser(text, file, domain) {
    const auto base = static_cast<ObjectId>(domain.constants.size());
    for (std::size_t i = 0; i < problem.objects.size(); ++i) {
      object_index_.add(problem.objects[i].name, base + static_cast<ObjectId>(i));
    }
    objects_ = problem.objects;
  }

  // After '(': "name obj ...)", type-checked against the action's parameters.
  PlanStep parse_step_rest() {
    Token head = expect_name("an action name");
    auto action = domain_.find_action(head.text);
    if (!action)
      fail(head, fmt::format("unknown action '{}'", head.text));
    const Action& a = domain_.actions[static_cast<std::size_t>(*action)];
    PlanStep step{*action, {}};
    while (!lex_.at(TokenKind::kClose)) {
      Token t = expect_symbol("an object name or ')'");
      ObjectId id = resolve_object(t);
      auto i = step.args.size();
      if (i < a.parameters.size())
        check_binding(t, id, a.parameters[i]);
      step.args.push_back(id);
    }
    expect_close();
    if (step.args.size() != a.parameters.size()) {
      fail(head, fmt::format("action '{}' takes {}, got {}", a.name,
                             plural(static_cast<int>(a.parameters.size()), "argument"),
                             step.args.size()));
    }
    return step;
  }
};

class PlanParser : ExecutionParser {
 public:
  PlanParser(std::string_view text, const std::string& file, const Domain& domain,
             const Problem& problem)
      : ExecutionParser(text, file, domain, problem) {}

  Plan parse() {
    Plan plan;
    while (!lex_.at(TokenKind::kEnd)) {
      expect_open();
      plan.push_back(parse_step_rest());
    }
    return plan;
  }
};

class TraceParser : ExecutionParser {
 public:
  TraceParser(std::string_view text, const std::string& file, const Domain& domain,
              const Problem& problem)
      : ExecutionParser(text, file, domain, problem) {}

  Trace parse() {
    expect_open();
    expect_word(":trajectory");
    Trace trace;
    while (!lex_.at(TokenKind::kClose)) {
      expect_open();
      Token section = expect_symbol("':state' or ':action'");
      const bool want_state = trace.states.size() == trace.actions.size();
      if (section.text == ":state") {
        if (!want_state)
          fail(section, "two states in a row: expected '(:action ...)' between them");
        trace.states.push_back(parse_state());
      } else if (section.text == ":action") {
        if (want_state) {
          fail(section, trace.states.empty() ? "the trace must start with '(:state ...)'"
                                             : "two actions in a row: expected '(:state ...)' "
                                               "between them");
        }
        expect_open();
        trace.actions.push_back(parse_step_rest());
        expect_close();
      } else {
        fail(section, fmt::format("unknown trace section '{}' (expected ':state' or ':action')",
                                  section.text));
      }
    }
    if (trace.states.empty())
      fail(lex_.peek(), "a trace holds at least one '(:state ...)'");
    if (trace.states.size() == trace.actions.size())
      fail(lex_.peek(), "the trace ends with an action: expected '(:state ...)' after it");
    expect_close();
    expect_end();
    return trace;
  }

 private:
  // After "(:state": ground atoms and ')'.
  std::vector<GroundAtom> parse_state() {
    std::set<GroundAtom> atoms;
    while (!lex_.at(TokenKind::kClose)) {
      expect_open();
      Token head = expect_symbol("a ground atom");
      if (head.text == "not") {
        fail(head,
             "negative literals in a state (partially observed traces) are not supported: a state "
             "lists the atoms that are true");
      }
      if (head.text == "=")
        fail(head, "'=' in a state (numeric fluents) is not supported");
      atoms.insert(parse_ground_atom_rest(head));
    }
    expect_close();
    return {atoms.begin(), atoms.end()};
  }
};

}  // namespace

Domain parse_domain(std::string_view text, const std::string& filename, DomainSource* source) {
  return DomainParser(text, filename, source).parse();
}

Problem parse_problem(std::string_view text, const Domain& domain, const std::string& filename) {
  return ProblemParser(text, filename, domain).parse();
}

Plan parse_plan(std::string_view text, const Domain& domain, const Problem& problem,
                const std::string& filename) {
  return PlanParser(text, filename, domain, problem).parse();
}

Trace parse_trace(std::string_view text, const Domain& domain, const Problem& problem,
                  const std::string& filename) {
  return TraceParser(text, filename, domain, problem).parse();
}

Domain load_domain(const std::string& path, DomainSource* source) {
  return parse_domain(read_file(path), path, source);
}

Problem load_problem(const std::string& path, const Domain& domain) {
  return parse_problem(read_file(path), domain, path);
}

Plan load_plan(const std::string& path, const Domain& domain, const Problem& problem) {
  return parse_plan(read_file(path), domain, problem, path);
}

Trace load_trace(const std::string& path, const Domain& domain, const Problem& problem) {
  return parse_trace(read_file(path), domain, problem, path);
}

}  // namespace di::pddl
