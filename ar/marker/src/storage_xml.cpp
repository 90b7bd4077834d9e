// The XML of OpenCV's FileStorage: <opencv_storage> holds one element per key; an element holds
// either elements (a map, or a list when every child is named "_") or text, whose
// space-separated words are one scalar or a list of them. Attributes (type_id) are skipped.

#include "storage_text.h"

#include <utility>
#include <vector>

namespace posable::ar::detail {
namespace {

using nlohmann::json;

class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : s_(text) {}

  Result<json> document() {
    skip_misc();
    json root = nullptr;
    if (peek() != '<') {
      fail("expected <opencv_storage>");
    } else {
      ++at_;
      const std::string name = tag_name();
      if (ok() && name != "opencv_storage")
        fail("the root element is <" + name +
             ">, not "
             "<opencv_storage>");
      if (ok()) root = element(name);
      if (ok() && root.is_null()) root = json::object();
      skip_misc();
      if (ok() && at_ < s_.size()) fail("more content after </opencv_storage>");
    }
    if (!ok()) return Result<json>::failure(error_);
    if (!root.is_object()) return Result<json>::failure("<opencv_storage> holds no keys");
    return root;
  }

 private:
  std::string_view s_;
  std::size_t at_ = 0;
  int depth_ = 0;
  std::string error_;

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] char peek() const { return at_ < s_.size() ? s_[at_] : '\0'; }
  [[nodiscard]] bool starts(std::string_view prefix) const {
    return s_.substr(std::min(at_, s_.size())).substr(0, prefix.size()) == prefix;
  }
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  json fail(const std::string& message) {
    if (ok()) error_ = at_line(s_, at_, message);
    at_ = s_.size();
    return nullptr;
  }

  // Skips past `end`, or fails with `what` when the text ends first.
  void skip_past(std::string_view end, const char* what) {
    const std::size_t found = s_.find(end, at_);
    if (found == std::string_view::npos) {
      fail(std::string(what) + " without its end");
      return;
    }
    at_ = found + end.size();
  }

  // Space, comments and the <?xml ...?> declaration between elements.
  void skip_misc() {
    for (;;) {
      while (space(peek())) ++at_;
      if (starts("<?")) {
        skip_past("?>", "a declaration");
      } else if (starts("<!--")) {
        skip_past("-->", "a comment");
      } else {
        return;
      }
    }
  }

  std::string tag_name() {
    const std::size_t begin = at_;
    while (at_ < s_.size() && !space(s_[at_]) && s_[at_] != '>' && s_[at_] != '/' &&
           s_[at_] != '<') {
      ++at_;
    }
    if (at_ == begin) fail("an element without a name");
    return std::string(s_.substr(begin, at_ - begin));
  }

  // After "<name": attributes to ">" or "/>"; returns whether the element is empty ("/>").
  bool end_of_start_tag() {
    for (;;) {
      while (space(peek())) ++at_;
      if (peek() == '>') {
        ++at_;
        return false;
      }
      if (starts("/>")) {
        at_ += 2;
        return true;
      }
      // name="value" or name='value'
      while (at_ < s_.size() && s_[at_] != '=' && s_[at_] != '>' && !space(s_[at_])) ++at_;
      while (space(peek())) ++at_;
      if (peek() != '=') {
        fail("an attribute without a value");
        return true;
      }
      ++at_;
      while (space(peek())) ++at_;
      const char q = peek();
      if (q != '"' && q != '\'') {
        fail("an attribute value without quotes");
        return true;
      }
      ++at_;
      skip_past(std::string_view(&q, 1), "an attribute value");
      if (!ok()) return true;
    }
  }

  // The content of element `name`, its start tag read up to its name.
  json element(const std::string& name) {
    ++depth_;
    if (depth_ > max_storage_depth) return fail("nested too deeply");
    const bool empty = end_of_start_tag();
    json value = nullptr;
    if (!empty && ok()) value = content(name);
    --depth_;
    return value;
  }

  json content(const std::string& name) {
    std::string text;
    std::vector<std::pair<std::string, json>> children;
    while (ok()) {
      if (at_ >= s_.size()) return fail("<" + name + "> without its end tag");
      if (starts("<!--")) {
        skip_past("-->", "a comment");
      } else if (starts("</")) {
        at_ += 2;
        const std::string end = tag_name();
        while (space(peek())) ++at_;
        if (ok() && (end != name || peek() != '>')) {
          std::string message = "</" + end;
          message += "> where </" + name;
          return fail(message + "> was expected");
        }
        ++at_;
        break;
      } else if (peek() == '<') {
        ++at_;
        std::string child = tag_name();
        if (!ok()) break;
        json v = element(child);
        children.emplace_back(std::move(child), std::move(v));
      } else if (peek() == '&') {
        text += entity();
      } else {
        text += s_[at_++];
      }
    }
    if (!ok()) return nullptr;
    return children.empty() ? words(text) : collection(std::move(children), text);
  }

  char entity() {
    static const std::pair<std::string_view, char> known[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    for (const auto& [spelling, c] : known) {
      if (starts(spelling)) {
        at_ += spelling.size();
        return c;
      }
    }
    fail("an unknown entity");
    return ' ';
  }

  json collection(std::vector<std::pair<std::string, json>> children, const std::string& text) {
    if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
      return fail("an element holds both text and elements");
    }
    bool list = true;
    for (const auto& child : children) list = list && child.first == "_";
    if (list) {
      json out = json::array();
      for (auto& child : children) out.push_back(std::move(child.second));
      return out;
    }
    json out = json::object();
    for (auto& [key, value] : children) {
      if (key == "_") return fail("a map element holds a list item <_>");
      if (out.contains(key)) return fail("the key <" + key + "> appears twice");
      out[key] = std::move(value);
    }
    return out;
  }

  // Text as FileStorage writes it: words separated by space, a quoted string kept whole.
  static json words(const std::string& text) {
    std::vector<json> out;
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && space(text[i])) ++i;
      if (i >= text.size()) break;
      if (text[i] == '"') {
        const std::size_t end = text.find('"', i + 1);
        const std::size_t stop = end == std::string::npos ? text.size() : end;
        out.emplace_back(text.substr(i + 1, stop - i - 1));
        i = stop + 1;
        continue;
      }
      const std::size_t begin = i;
      while (i < text.size() && !space(text[i])) ++i;
      out.push_back(storage_scalar(std::string_view(text).substr(begin, i - begin)));
    }
    if (out.empty()) return nullptr;
    if (out.size() == 1) return std::move(out.front());
    return json(std::move(out));
  }
};

}  // namespace

Result<json> parse_storage_xml(std::string_view text) { return XmlReader(text).document(); }

}  // namespace posable::ar::detail
