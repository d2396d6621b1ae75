#pragma once

// The one set of text helpers of accelnav's file formats: trimming and parsing the
// fields of a line, quoting them in messages and in CSV, and printing numbers so they
// read back exactly. Plain std::string, no Qt.

#include <cstddef>
#include <string>
#include <string_view>

namespace accelnav::io {

/// Without leading and trailing blanks (space, tab, CR).
[[nodiscard]] std::string_view trimBlanks(std::string_view text);

/// A field as it appears in a message: in single quotes, cut after 32 characters ("...").
[[nodiscard]] std::string quotedForMessage(std::string_view field);
/// A name as JSON messages print it: in double quotes, whole.
[[nodiscard]] std::string doubleQuoted(std::string_view text);
/// A CSV field: as it is, or in double quotes (quotes doubled) when it holds , " CR or LF.
[[nodiscard]] std::string csvField(const std::string& text);

/// Shortest text that reads back as the same double.
[[nodiscard]] std::string shortestNumber(double value);

enum class NumberStatus { Ok, NotNumber, NotFinite, OutOfRange };

/// A decimal number over a trimmed field, locale-independent ('.'); a leading '+' is
/// accepted as spreadsheets write it. Plain decimals ("-0.031250") take an exact fast
/// path that gives the same double as std::from_chars.
[[nodiscard]] NumberStatus parseNumber(std::string_view text, double& out);
/// A whole field as an int (blanks around it allowed).
[[nodiscard]] bool parseInteger(std::string_view text, int& out);

/// Length of the valid UTF-8 sequence starting at text[i], or 0 if it is not one.
[[nodiscard]] std::size_t utf8SequenceLength(std::string_view text, std::size_t i);

/// The C library's words for an errno value.
[[nodiscard]] std::string systemMessage(int errorNumber);

} // namespace accelnav::io
