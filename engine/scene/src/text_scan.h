#pragma once
// Scanning the text formats (OBJ, OFF, ASCII PLY and STL): lines, whitespace-separated tokens and
// numbers, without copying the text. Numbers are parsed as the C locale writes them, whatever
// the process locale is, with fast_float (libc++ 16 has no floating-point std::from_chars).

#include <cstddef>
#include <string_view>
#include <vector>

namespace posable::scene::detail {

/// Walks a text line by line; a line excludes its "\n" or "\r\n".
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// The next line, or false at the end of the text.
  bool next(std::string_view& line);
  /// 1-based number of the line `next` returned last.
  [[nodiscard]] std::size_t number() const { return number_; }
  /// Offset of the first byte after the line `next` returned last.
  [[nodiscard]] std::size_t offset() const { return at_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t number_ = 0;
};

/// The whitespace-separated tokens of `line`, appended to `tokens` (cleared first).
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens);

/// The first token at or after `at`, advancing `at` past it; empty at the end of the text.
std::string_view next_token(std::string_view text, std::size_t& at);

/// A whole token as a decimal integer ("+" allowed).
bool parse_int(std::string_view s, long long& value);

/// A whole token as a number: decimal or scientific, "+" allowed; "nan" and "inf" are read so
/// that the caller can report them.
bool parse_double(std::string_view s, double& value);

/// `s` cut to at most `n` characters, for quoting file content in a message.
std::string_view excerpt(std::string_view s, std::size_t n = 20);

}  // namespace posable::scene::detail
