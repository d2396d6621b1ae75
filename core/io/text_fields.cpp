#include "io/text_fields.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace accelnav::io {

namespace {

constexpr std::size_t kMaxQuotedChars = 32;

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

/// Plain decimals ("-0.031250") of at most 19 digits whose digits form an integer below
/// 2^53 with at most 22 after the point: m / 10^k of two exact doubles, which IEEE
/// division rounds correctly, so the result is the same double std::from_chars gives
/// (Clinger's fast path). Anything else (exponents, long mantissas) returns false.
bool parsePlainDecimal(std::string_view text, double& out)
{
    static constexpr std::array<double, 23> kPowersOfTen = {
        1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    constexpr std::uint64_t kMaxExactInteger = std::uint64_t{1} << 53;
    std::size_t i = 0;
    const bool negative = !text.empty() && text[0] == '-';
    if (negative)
        ++i;
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fractionDigits = 0;
    bool point = false;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if (c >= '0' && c <= '9') {
            if (++digits > 19)
                return false;
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
            if (point)
                ++fractionDigits;
        } else if (c == '.' && !point) {
            point = true;
        } else {
            return false;
        }
    }
    if (digits == 0 || mantissa > kMaxExactInteger || fractionDigits >= static_cast<int>(kPowersOfTen.size()))
        return false;
    const double value = static_cast<double>(mantissa) / kPowersOfTen[static_cast<std::size_t>(fractionDigits)];
    out = negative ? -value : value;
    return true;
}

} // namespace

std::string_view trimBlanks(std::string_view text)
{
    while (!text.empty() && isBlank(text.front()))
        text.remove_prefix(1);
    while (!text.empty() && isBlank(text.back()))
        text.remove_suffix(1);
    return text;
}

/// A field as it appears in a message: quoted, and cut if it is long.
std::string quotedForMessage(std::string_view field)
{
    std::string text = "'";
    if (field.size() > kMaxQuotedChars) {
        text.append(field.substr(0, kMaxQuotedChars));
        text += "...";
    } else {
        text.append(field);
    }
    text += '\'';
    return text;
}

/// Shortest text that reads back as the same double.
std::string shortestNumber(double value)
{
    std::array<char, 32> buffer{};
    const std::to_chars_result result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

NumberStatus parseNumber(std::string_view text, double& out)
{
    if (parsePlainDecimal(text, out))
        return NumberStatus::Ok;
    text = trimBlanks(text);
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+')
        text.remove_prefix(1);
    if (text.empty())
        return NumberStatus::NotNumber;
    const char* first = text.data();
    const char* last = first + text.size();
    const std::from_chars_result result = std::from_chars(first, last, out);
    if (result.ec == std::errc::result_out_of_range)
        return NumberStatus::OutOfRange;
    if (result.ec != std::errc() || result.ptr != last)
        return NumberStatus::NotNumber;
    if (!std::isfinite(out))
        return NumberStatus::NotFinite;
    return NumberStatus::Ok;
}

bool parseInteger(std::string_view text, int& out)
{
    text = trimBlanks(text);
    const char* first = text.data();
    const char* last = first + text.size();
    const std::from_chars_result result = std::from_chars(first, last, out);
    return !text.empty() && result.ec == std::errc() && result.ptr == last;
}

std::string systemMessage(int errorNumber)
{
    return std::generic_category().message(errorNumber);
}

/// Length of the valid UTF-8 sequence starting at text[i], or 0 if it is not one.
std::size_t utf8SequenceLength(std::string_view text, std::size_t i)
{
    const auto byteAt = [&text](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byteAt(i);
    std::size_t length = 0;
    unsigned char secondMin = 0x80;
    unsigned char secondMax = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0)
            secondMin = 0xA0;   // no overlong forms
        if (lead == 0xED)
            secondMax = 0x9F;   // no UTF-16 surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0)
            secondMin = 0x90;
        if (lead == 0xF4)
            secondMax = 0x8F;   // nothing above U+10FFFF
    } else {
        return 0;
    }
    if (i + length > text.size())
        return 0;
    if (byteAt(i + 1) < secondMin || byteAt(i + 1) > secondMax)
        return 0;
    for (std::size_t k = i + 2; k < i + length; ++k) {
        if (byteAt(k) < 0x80 || byteAt(k) > 0xBF)
            return 0;
    }
    return length;
}


std::string doubleQuoted(std::string_view text)
{
    std::string out;
    out.reserve(text.size() + 2);
    out += '"';
    out.append(text);
    out += '"';
    return out;
}

std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

} // namespace accelnav::io
