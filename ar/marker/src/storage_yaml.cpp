// The YAML of OpenCV's FileStorage: block maps and lists by indentation, flow collections ([...],
// {...}) that may run over several lines, and FileStorage's habit of writing "key:value" without
// a space inside flow maps.

#include "storage_text.h"

#include <optional>

namespace posable::ar::detail {
namespace {

using nlohmann::json;

class YamlReader {
 public:
  explicit YamlReader(std::string_view text) : s_(text) {}

  Result<json> document() {
    json root = nullptr;
    // Directives ("%YAML:1.0") and the document start ("---") before the content.
    for (int indent = next_line(); indent >= 0; indent = next_line()) {
      at_ += static_cast<std::size_t>(indent);
      if (peek() == '%') {
        skip_line();
      } else if (document_marker(at_) && peek() == '-') {
        at_ += 3;
        skip_space();
        if (!line_end()) {
          root = block_at(column());
          break;
        }
      } else {
        root = block_at(indent);
        break;
      }
    }
    if (ok()) {
      const int after = next_line();
      if (after >= 0) {
        at_ += static_cast<std::size_t>(after);
        if (rest().substr(0, 3) != "...") fail("more content after the document");
      }
    }
    if (!ok()) return Result<json>::failure(error_);
    return root;
  }

 private:
  std::string_view s_;
  std::size_t at_ = 0;
  int depth_ = 0;
  std::string error_;

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] char peek(std::size_t ahead = 0) const {
    return at_ + ahead < s_.size() ? s_[at_ + ahead] : '\0';
  }
  [[nodiscard]] std::string_view rest() const { return s_.substr(std::min(at_, s_.size())); }
  [[nodiscard]] bool ends_token(std::size_t i) const {
    return i >= s_.size() || s_[i] == ' ' || s_[i] == '\t' || s_[i] == '\n' || s_[i] == '\r';
  }

  json fail(const std::string& message) {
    if (ok()) error_ = at_line(s_, at_, message);
    at_ = s_.size();  // stop every loop
    return nullptr;
  }

  [[nodiscard]] int column() const {
    const std::size_t start = s_.rfind('\n', at_ == 0 ? 0 : at_ - 1);
    const std::size_t begin = start == std::string_view::npos || at_ == 0 ? 0 : start + 1;
    return static_cast<int>(at_ - begin);
  }

  void skip_space() {
    while (peek() == ' ' || peek() == '\t') ++at_;
  }
  // A comment starts at "#" after a space or at the start of a line.
  [[nodiscard]] bool comment_here() const {
    return peek() == '#' &&
           (at_ == 0 || s_[at_ - 1] == ' ' || s_[at_ - 1] == '\t' || s_[at_ - 1] == '\n');
  }
  [[nodiscard]] bool line_end() const {
    return at_ >= s_.size() || peek() == '\n' || peek() == '\r' || comment_here();
  }
  void skip_line() {
    while (at_ < s_.size() && s_[at_] != '\n') ++at_;
    if (at_ < s_.size()) ++at_;
  }
  // After a value: only spaces and a comment may follow on its line.
  void end_line() {
    skip_space();
    if (!line_end()) {
      fail("unexpected \"" + std::string(rest().substr(0, 12)) + "\"");
      return;
    }
    skip_line();
  }

  // From the start of a line (or the end of one), moves to the start of the next line with
  // content and returns its indentation without consuming it; -1 at the end of the text.
  int next_line() {
    while (at_ < s_.size()) {
      if (at_ > 0 && s_[at_ - 1] != '\n') {
        skip_line();
        continue;
      }
      std::size_t i = at_;
      while (i < s_.size() && s_[i] == ' ') ++i;
      if (i < s_.size() && s_[i] == '\t') {
        at_ = i;
        fail("a tab in the indentation");
        return -1;
      }
      if (i >= s_.size()) break;
      if (s_[i] == '\n' || s_[i] == '\r' || s_[i] == '#') {
        at_ = i;
        skip_line();
        continue;
      }
      return static_cast<int>(i - at_);
    }
    at_ = s_.size();
    return -1;
  }

  // "---" or "..." in the first column ends the document's content.
  [[nodiscard]] bool document_marker(std::size_t i) const {
    const std::string_view t = s_.substr(i, 3);
    return (i == 0 || s_[i - 1] == '\n') && (t == "---" || t == "...") && ends_token(i + 3);
  }

  [[nodiscard]] bool dash_item() const { return peek() == '-' && ends_token(at_ + 1); }

  // Whether the text at the cursor is "key:" (a block map's entry), and where the colon is.
  [[nodiscard]] std::optional<std::size_t> key_colon() const {
    std::size_t i = at_;
    if (peek() == '"' || peek() == '\'') {
      const char q = peek();
      for (++i; i < s_.size() && s_[i] != q && s_[i] != '\n'; ++i) {
        if (q == '"' && s_[i] == '\\') ++i;
      }
      if (i >= s_.size() || s_[i] != q) return std::nullopt;
      ++i;
      while (i < s_.size() && s_[i] == ' ') ++i;
      if (i < s_.size() && s_[i] == ':' && ends_token(i + 1)) return i;
      return std::nullopt;
    }
    if (peek() == '[' || peek() == '{') return std::nullopt;
    for (; i < s_.size() && s_[i] != '\n' && s_[i] != '\r'; ++i) {
      if (s_[i] == '#' && i > at_ && (s_[i - 1] == ' ' || s_[i - 1] == '\t')) return std::nullopt;
      if (s_[i] == ':' && ends_token(i + 1)) return i;
    }
    return std::nullopt;
  }

  struct Deeper {
    explicit Deeper(YamlReader& r) : reader(r) { ++reader.depth_; }
    ~Deeper() { --reader.depth_; }
    Deeper(const Deeper&) = delete;
    Deeper& operator=(const Deeper&) = delete;
    YamlReader& reader;
  };
  [[nodiscard]] bool too_deep() const { return depth_ > max_storage_depth; }

  // The node whose first line starts at the cursor, in column `indent`.
  json block_at(int indent) {
    const Deeper deeper(*this);
    if (too_deep()) return fail("nested too deeply");
    if (dash_item()) return block_list(indent);
    if (key_colon()) return block_map(indent);
    json value = inline_value();
    end_line();
    return value;
  }

  json block_map(int indent) {
    json map = json::object();
    while (ok()) {
      std::string key;
      if (peek() == '"' || peek() == '\'') {
        key = quoted();
        skip_space();
      } else {
        const std::size_t colon = key_colon().value_or(at_);
        std::string_view k = s_.substr(at_, colon - at_);
        while (!k.empty() && (k.back() == ' ' || k.back() == '\t')) k.remove_suffix(1);
        key = std::string(k);
        at_ = colon;
      }
      if (peek() != ':') return fail("expected \":\" after the key \"" + key + "\"");
      ++at_;
      if (map.contains(key)) return fail("the key \"" + key + "\" appears twice");
      map[key] = value_after_key(indent);
      const int next = next_line();
      if (next < indent || (next == 0 && document_marker(at_))) break;
      if (next > indent) return fail("unexpected indentation");
      at_ += static_cast<std::size_t>(next);
      if (!key_colon()) return fail("expected \"key: value\"");
    }
    return map;
  }

  json value_after_key(int indent) {
    skip_space();
    if (peek() == '!') {  // a tag such as !!opencv-matrix says nothing the content does not
      while (!ends_token(at_)) ++at_;
      skip_space();
    }
    if (!line_end()) {
      json value = inline_value();
      end_line();
      return value;
    }
    const int next = next_line();
    if (next > indent ||
        (next == indent && next >= 0 && s_[at_ + next] == '-' && ends_token(at_ + next + 1))) {
      at_ += static_cast<std::size_t>(next);
      return block_at(next);
    }
    return nullptr;
  }

  json block_list(int indent) {
    json list = json::array();
    while (ok()) {
      ++at_;  // the dash
      skip_space();
      if (line_end()) {
        const int next = next_line();
        if (next > indent) {
          at_ += static_cast<std::size_t>(next);
          list.push_back(block_at(next));
        } else {
          list.push_back(nullptr);
        }
      } else {
        list.push_back(block_at(column()));  // "- key: value" or "- - item" on the dash's line
      }
      const int next = next_line();
      if (next < indent || (next == 0 && document_marker(at_))) break;
      if (next > indent) return fail("unexpected indentation");
      if (s_[at_ + static_cast<std::size_t>(next)] != '-' ||
          !ends_token(at_ + static_cast<std::size_t>(next) + 1)) {
        break;  // the parent map's next key, in the same column: left for the map to read
      }
      at_ += static_cast<std::size_t>(next);
    }
    return list;
  }

  // A value that starts and may end on this line: a flow collection or a scalar.
  json inline_value() {
    if (peek() == '[' || peek() == '{') return flow();
    if (peek() == '"' || peek() == '\'') return quoted();
    const std::size_t begin = at_;
    while (!line_end()) ++at_;
    std::string_view t = s_.substr(begin, at_ - begin);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
    return storage_scalar(t);
  }

  std::string quoted() {
    const char q = peek();
    ++at_;
    std::string out;
    while (at_ < s_.size() && s_[at_] != '\n') {
      const char c = s_[at_++];
      if (c == q) {
        if (q == '\'' && peek() == '\'') {  // '' is a quote inside single quotes
          out += '\'';
          ++at_;
          continue;
        }
        return out;
      }
      if (q == '"' && c == '\\') {
        const char e = peek();
        ++at_;
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case '"':
          case '\\':
          case '/':
            out += e;
            break;
          default:
            fail(std::string("an unknown escape \"\\") + e + "\"");
            return out;
        }
        continue;
      }
      out += c;
    }
    fail("a string without its closing quote");
    return out;
  }

  // Spaces, line breaks and comments between the parts of a flow collection.
  void skip_flow_space() {
    for (;;) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++at_;
      } else if (comment_here()) {
        skip_line();
      } else {
        return;
      }
    }
  }

  json flow() {
    const Deeper deeper(*this);
    if (too_deep()) return fail("nested too deeply");
    const bool is_map = peek() == '{';
    const char close = is_map ? '}' : ']';
    ++at_;
    json out = is_map ? json::object() : json::array();
    for (;;) {
      skip_flow_space();
      if (!ok()) return nullptr;
      if (peek() == close) {
        ++at_;
        return out;
      }
      if (at_ >= s_.size())
        return fail(std::string("a list or map without its closing \"") + close + "\"");
      if (is_map) {
        const std::string key = peek() == '"' || peek() == '\'' ? quoted() : flow_plain(true);
        skip_flow_space();
        if (peek() != ':') return fail("expected \":\" after the key \"" + key + "\"");
        ++at_;
        skip_flow_space();
        if (out.contains(key)) return fail("the key \"" + key + "\" appears twice");
        out[key] = peek() == ',' || peek() == '}' ? json(nullptr) : flow_item();
      } else {
        out.push_back(flow_item());
      }
      skip_flow_space();
      if (peek() == ',') {
        ++at_;
      } else if (at_ >= s_.size() && ok()) {
        return fail(std::string("a list or map without its closing \"") + close + "\"");
      } else if (peek() != close) {
        return fail(std::string("expected \",\" or \"") + close + "\"");
      }
    }
  }

  json flow_item() {
    if (peek() == '[' || peek() == '{') return flow();
    if (peek() == '"' || peek() == '\'') return quoted();
    return storage_scalar(flow_plain(false));
  }

  // A plain scalar inside a flow collection: up to ",", "]", "}", a line end or a comment, and
  // for a key up to ":" too.
  std::string flow_plain(bool key) {
    const std::size_t begin = at_;
    while (at_ < s_.size()) {
      const char c = peek();
      if (c == ',' || c == ']' || c == '}' || c == '\n' || c == '\r' || comment_here() ||
          c == '[' || c == '{' || (key && c == ':')) {
        break;
      }
      ++at_;
    }
    std::string_view t = s_.substr(begin, at_ - begin);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
    if (t.empty()) fail("expected a value");
    return std::string(t);
  }
};

}  // namespace

Result<json> parse_storage_yaml(std::string_view text) { return YamlReader(text).document(); }

}  // namespace posable::ar::detail
