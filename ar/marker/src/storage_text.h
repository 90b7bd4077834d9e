#pragma once
// The text files OpenCV's FileStorage writes (YAML, JSON or XML) read into a JSON value, without
// OpenCV: its parser loops forever on some broken files and sizes allocations from a matrix's
// header before counting its data. What the calibration and board readers need is a tree of
// maps, lists and numbers; a matrix is the map FileStorage writes for it (rows, cols, dt, data).

#include <base/result.h>

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace posable::ar::detail {

/// Parses a FileStorage text: JSON when it starts with "{", XML when it starts with "<", YAML
/// otherwise (the "%YAML:1.0" header and "!!opencv-matrix" tags allowed and ignored). A plain
/// scalar that reads as an integer or a number becomes one. Fails with the line of the error.
Result<nlohmann::json> parse_storage_text(std::string_view text);

/// Parses the YAML subset FileStorage writes and a person edits: block maps and lists, flow
/// maps and lists over several lines, quoted and plain scalars, comments.
Result<nlohmann::json> parse_storage_yaml(std::string_view text);

/// Parses FileStorage's XML: elements under <opencv_storage>, lists as children named "_", and
/// numbers separated by spaces as lists.
Result<nlohmann::json> parse_storage_xml(std::string_view text);

/// A plain (unquoted) scalar as a value: null for "" or "~", an integer, a number (".Inf" and
/// ".Nan" as OpenCV writes them), true or false, else the text as a string.
nlohmann::json storage_scalar(std::string_view text);

/// `message` prefixed with the line (from 1) that byte `at` of `text` is on, for the parsers'
/// errors.
std::string at_line(std::string_view text, std::size_t at, const std::string& message);

/// Nesting deeper than this is refused before it can exhaust the stack.
inline constexpr int max_storage_depth = 64;

}  // namespace posable::ar::detail
