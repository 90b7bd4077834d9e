#include "storage_text.h"

#include <fast_float/fast_float.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace posable::ar::detail {

using nlohmann::json;

json storage_scalar(std::string_view t) {
  if (t.empty() || t == "~" || t == "null") return nullptr;
  if (t == "true") return true;
  if (t == "false") return false;
  const char* end = t.data() + t.size();
  const std::string_view digits = t.front() == '+' ? t.substr(1) : t;
  long long i = 0;
  if (!digits.empty()) {
    const auto r = std::from_chars(digits.data(), end, i);
    if (r.ec == std::errc() && r.ptr == end) return i;
  }
  double d = 0.0;
  const auto r = fast_float::from_chars(digits.data(), end, d);
  if (!digits.empty() && r.ec == std::errc() && r.ptr == end) return d;
  // YAML's (and OpenCV's) spellings of the special values.
  const std::string_view sign_less = t.front() == '-' || t.front() == '+' ? t.substr(1) : t;
  if (sign_less == ".inf" || sign_less == ".Inf" || sign_less == ".INF") {
    return t.front() == '-' ? -std::numeric_limits<double>::infinity()
                            : std::numeric_limits<double>::infinity();
  }
  if (t == ".nan" || t == ".NaN" || t == ".Nan" || t == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::string(t);
}

std::string at_line(std::string_view text, std::size_t at, const std::string& message) {
  const std::size_t end = std::min(at, text.size());
  const auto breaks =
      std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n');
  return "line " + std::to_string(breaks + 1) + ": " + message;
}

Result<json> parse_storage_text(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const char start = first == std::string_view::npos ? '\0' : text[first];
  if (start == '{') {
    try {
      return json::parse(text);
    } catch (const json::exception& e) {
      return Result<json>::failure(std::string("not valid JSON (") + e.what() + ")");
    }
  }
  if (start == '<') return parse_storage_xml(text);
  return parse_storage_yaml(text);
}

}  // namespace posable::ar::detail
