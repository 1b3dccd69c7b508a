// The PDDL tokenizer (internal to the pddl layer): parentheses and symbols over a lower-cased copy
// of the text, with line:column of every token. Hand-written over string_view because the planner
// parses small domains thousands of times and pays for every allocation.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"

namespace di::pddl::detail {

enum class TokenKind : std::uint8_t { kOpen, kClose, kSymbol, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;  // a view into the lexer's lower-cased copy
  int line = 1;
  int column = 1;
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file);
  Lexer(const Lexer&) = delete;
  Lexer& operator=(const Lexer&) = delete;

  const Token& peek() const { return next_; }
  Token next() {
    Token t = next_;
    scan();
    return t;
  }
  bool at(TokenKind kind) const { return next_.kind == kind; }

  [[noreturn]] void fail(const Token& where, const std::string& message) const;
  const std::string& file() const { return file_; }

 private:
  void scan();

  std::string text_;  // lower-cased: PDDL is case-insensitive
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
  Token next_;
};

// A readable rendering of a token for messages: "')'", "'foo'", "end of file".
std::string describe(const Token& token);

}  // namespace di::pddl::detail
