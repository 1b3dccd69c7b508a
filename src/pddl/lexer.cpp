#include "pddl/lexer.h"

#include <fmt/format.h>

namespace di::pddl::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

bool is_symbol_char(unsigned char c) {
  return c > 0x20 && c != 0x7f && c != '(' && c != ')' && c != ';';
}

}  // namespace

Lexer::Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {
  for (char& c : text_) {
    if (c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
  }
  scan();
}

void Lexer::fail(const Token& where, const std::string& message) const {
  throw InputError(SourceLocation{file_, where.line, where.column}, message);
}

void Lexer::scan() {
  const std::size_t n = text_.size();
  while (pos_ < n) {
    char c = text_[pos_];
    if (c == '\n') {
      ++pos_;
      ++line_;
      line_start_ = pos_;
    } else if (is_space(c)) {
      ++pos_;
    } else if (c == ';') {
      while (pos_ < n && text_[pos_] != '\n')
        ++pos_;
    } else {
      break;
    }
  }
  next_.line = line_;
  next_.column = static_cast<int>(pos_ - line_start_) + 1;
  if (pos_ >= n) {
    next_.kind = TokenKind::kEnd;
    next_.text = {};
    return;
  }
  char c = text_[pos_];
  if (c == '(' || c == ')') {
    next_.kind = c == '(' ? TokenKind::kOpen : TokenKind::kClose;
    next_.text = std::string_view(text_).substr(pos_, 1);
    ++pos_;
    return;
  }
  if (!is_symbol_char(static_cast<unsigned char>(c))) {
    fail(next_, fmt::format("unexpected character (code {})", static_cast<unsigned char>(c)));
  }
  // '?' always starts a token, as Fast Downward and VAL read it: "(aircraft?a)" is the predicate
  // "aircraft" applied to the variable "?a".
  std::size_t start = pos_++;
  while (pos_ < n && is_symbol_char(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != '?')
    ++pos_;
  next_.kind = TokenKind::kSymbol;
  next_.text = std::string_view(text_).substr(start, pos_ - start);
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kOpen:
      return "'('";
    case TokenKind::kClose:
      return "')'";
    case TokenKind::kEnd:
      return "end of file";
    case TokenKind::kSymbol:
      break;
  }
  return fmt::format("'{}'", token.text);
}

}  // namespace di::pddl::detail
