#include "io/json_fields.h"

#include "io/text_fields.h"

#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace accelnav::io::json {

namespace {

/// Qt's parse errors in accelnav's words, so messages do not change with the Qt version.
[[nodiscard]] const char* describe(QJsonParseError::ParseError error)
{
    switch (error) {
    case QJsonParseError::NoError: return "no error";
    case QJsonParseError::UnterminatedObject: return "unterminated object";
    case QJsonParseError::MissingNameSeparator: return "missing ':' after a name";
    case QJsonParseError::UnterminatedArray: return "unterminated array";
    case QJsonParseError::MissingValueSeparator: return "missing ',' between values";
    case QJsonParseError::IllegalValue: return "illegal value";
    case QJsonParseError::TerminationByNumber: return "document ends inside a number";
    case QJsonParseError::IllegalNumber:
        return "illegal number (JSON has no NaN or infinity and no number beyond double range)";
    case QJsonParseError::IllegalEscapeSequence: return "illegal escape sequence";
    case QJsonParseError::IllegalUTF8String: return "invalid UTF-8 in a string";
    case QJsonParseError::UnterminatedString: return "unterminated string";
    case QJsonParseError::MissingObject: return "expected an object";
    case QJsonParseError::DeepNesting: return "nested too deeply";
    case QJsonParseError::DocumentTooLarge: return "document too large";
    case QJsonParseError::GarbageAtEnd: return "text after the end of the document";
    }
    return "unknown error";
}

[[nodiscard]] std::int64_t lineAt(const QByteArray& bytes, qsizetype offset)
{
    const qsizetype end = std::clamp<qsizetype>(offset, 0, bytes.size());
    return 1 + static_cast<std::int64_t>(std::count(bytes.cbegin(), bytes.cbegin() + end, '\n'));
}

} // namespace

std::string formatNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        return "null";
    std::array<char, 400> buffer{};
    char* const first = buffer.data();
    char* const last = first + buffer.size();
    const std::to_chars_result result = decimals < 0
                                          ? std::to_chars(first, last, value)
                                          : std::to_chars(first, last, value, std::chars_format::fixed, decimals);
    if (result.ec != std::errc())
        return std::to_string(value);
    std::string text(first, result.ptr);
    if (decimals >= 0 && text.find('.') != std::string::npos) {
        while (text.back() == '0')
            text.pop_back();
        if (text.back() == '.')
            text.pop_back();
    }
    if (text == "-0")
        text = "0";
    return text;
}

std::string quoteString(std::string_view text)
{
    std::string out;
    out.reserve(text.size() + 2);
    out += '"';
    for (const char c : text) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                std::array<char, 8> escape{};
                std::snprintf(escape.data(), escape.size(), "\\u%04x", static_cast<unsigned>(c));
                out += escape.data();
            } else {
                out += c;
            }
        }
    }
    out += '"';
    return out;
}

TextWriter::TextWriter(Layout layout)
    : m_layout(layout)
{
}

void TextWriter::newline()
{
    if (m_layout == Layout::Compact)
        return;
    m_text += '\n';
    m_text.append(2 * m_scopes.size(), ' ');
}

void TextWriter::beforeValue()
{
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (m_scopes.empty())
        return;
    Scope& scope = m_scopes.back();
    if (scope.count > 0)
        m_text += (scope.inlineScope && m_layout == Layout::Indented) ? ", " : ",";
    if (!scope.inlineScope)
        newline();
    ++scope.count;
}

void TextWriter::beginObject(bool inlineScope)
{
    beforeValue();
    m_text += '{';
    const bool parentInline = !m_scopes.empty() && m_scopes.back().inlineScope;
    m_scopes.push_back(Scope{inlineScope || parentInline, 0});
}

void TextWriter::endObject()
{
    const Scope scope = m_scopes.back();
    m_scopes.pop_back();
    if (!scope.inlineScope && scope.count > 0)
        newline();
    m_text += '}';
}

void TextWriter::beginArray(bool inlineScope)
{
    beforeValue();
    m_text += '[';
    const bool parentInline = !m_scopes.empty() && m_scopes.back().inlineScope;
    m_scopes.push_back(Scope{inlineScope || parentInline, 0});
}

void TextWriter::endArray()
{
    const Scope scope = m_scopes.back();
    m_scopes.pop_back();
    if (!scope.inlineScope && scope.count > 0)
        newline();
    m_text += ']';
}

void TextWriter::key(std::string_view name)
{
    beforeValue();
    m_text += quoteString(name);
    const bool spaced = m_layout == Layout::Indented;
    m_text += spaced ? ": " : ":";
    m_afterKey = true;
}

void TextWriter::value(double number, int decimals)
{
    beforeValue();
    m_text += formatNumber(number, decimals);
}

void TextWriter::value(std::int64_t number)
{
    beforeValue();
    m_text += std::to_string(number);
}

void TextWriter::value(std::string_view text)
{
    beforeValue();
    m_text += quoteString(text);
}

void TextWriter::value(bool flag)
{
    beforeValue();
    m_text += flag ? "true" : "false";
}

void TextWriter::rawValue(std::string_view json)
{
    beforeValue();
    m_text += json;
}

void TextWriter::numbers(const dsp::Vec3& vector, int decimals)
{
    beginArray(true);
    for (Eigen::Index i = 0; i < 3; ++i)
        value(vector[i], decimals);
    endArray();
}

void TextWriter::numbers(const dsp::Mat3& matrix, int decimals)
{
    beginArray();
    for (Eigen::Index row = 0; row < 3; ++row) {
        const dsp::Vec3 rowValues = matrix.row(row).transpose();
        numbers(rowValues, decimals);
    }
    endArray();
}

std::optional<FileError> parseObject(const QByteArray& bytes, const std::string& fileName, QJsonObject& out)
{
    if (bytes.trimmed().isEmpty() || bytes == "\xEF\xBB\xBF")
        return makeFileError(FileErrorKind::EmptyFile, fileName, 0, "empty file");
    const qsizetype nul = bytes.indexOf('\0');
    if (nul >= 0) {
        FileError error = makeFileError(FileErrorKind::BinaryData, fileName, lineAt(bytes, nul),
                                        "binary data: NUL byte, not a JSON text file");
        error.byteOffset = nul;
        return error;
    }
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        FileError error = makeFileError(FileErrorKind::InvalidJson, fileName, lineAt(bytes, parseError.offset),
                                        std::string("invalid JSON: ") + describe(parseError.error));
        // Qt puts an unterminated string one past the end; the message names a byte of the file.
        error.byteOffset = std::clamp<qsizetype>(parseError.offset, 0, bytes.size());
        return error;
    }
    if (!document.isObject())
        return makeFileError(FileErrorKind::WrongFormat, fileName, 0, "top level must be a JSON object");
    out = document.object();
    return std::nullopt;
}

QJsonArray toJsonArray(const dsp::Vec3& value)
{
    return QJsonArray{value.x(), value.y(), value.z()};
}

QJsonArray toJsonArray(const dsp::Mat3& value)
{
    QJsonArray rows;
    for (Eigen::Index row = 0; row < 3; ++row)
        rows.append(QJsonArray{value(row, 0), value(row, 1), value(row, 2)});
    return rows;
}

FieldReader::FieldReader(std::string fileName)
    : m_fileName(std::move(fileName))
{
}

bool FieldReader::fail(FileErrorKind kind, std::string reason)
{
    if (!m_error)
        m_error = makeFileError(kind, m_fileName, 0, std::move(reason));
    return false;
}

std::string FieldReader::join(const std::string& path, std::string_view key)
{
    if (path.empty())
        return std::string(key);
    return path + "." + std::string(key);
}

std::optional<QJsonValue> FieldReader::find(const QJsonObject& object, const std::string& path, std::string_view key,
                                            Need need)
{
    if (!ok())
        return std::nullopt;
    const QJsonValue value = object.value(QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size())));
    if (value.isUndefined()) {
        if (need == Need::Required)
            fail(FileErrorKind::MissingField, "missing field " + doubleQuoted(join(path, key)));
        return std::nullopt;
    }
    return value;
}

bool FieldReader::readNumber(const QJsonValue& value, const std::string& where, double& out)
{
    if (!value.isDouble())
        return fail(FileErrorKind::WrongType, doubleQuoted(where) + " must be a number");
    const double number = value.toDouble();
    if (!std::isfinite(number))
        return fail(FileErrorKind::NonFinite, doubleQuoted(where) + " is not finite");
    out = number;
    return true;
}

bool FieldReader::formatAndVersion(const QJsonObject& object, std::string_view expected, int version)
{
    std::string format;
    if (!string(object, "", "format", format, Need::Required))
        return false;
    if (format != expected)
        return fail(FileErrorKind::WrongFormat,
                    "format must be " + doubleQuoted(expected) + ", found " + doubleQuoted(format));
    std::int64_t found = 0;
    if (!integer(object, "", "version", found, Need::Required, std::numeric_limits<std::int64_t>::min(),
                 std::numeric_limits<std::int64_t>::max()))
        return false;
    if (found != version)
        return fail(FileErrorKind::UnsupportedVersion, "unsupported version " + std::to_string(found)
                                                           + " (this build reads " + std::to_string(version) + ")");
    return true;
}

bool FieldReader::number(const QJsonObject& object, const std::string& path, std::string_view key, double& out,
                         Need need)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    return readNumber(*value, join(path, key), out);
}

bool FieldReader::integer(const QJsonObject& object, const std::string& path, std::string_view key,
                          std::int64_t& out, Need need, std::int64_t minimum, std::int64_t maximum)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    const std::string where = join(path, key);
    if (!value->isDouble())
        return fail(FileErrorKind::WrongType, doubleQuoted(where) + " must be an integer");
    // Qt keeps integer literals exact up to 64 bits; toInteger() refuses fractions.
    constexpr qint64 kNotInteger = std::numeric_limits<qint64>::min();
    const qint64 number = value->toInteger(kNotInteger);
    if (number == kNotInteger)
        return fail(FileErrorKind::WrongType, doubleQuoted(where) + " must be an integer");
    if (number < minimum || number > maximum)
        return fail(FileErrorKind::InvalidValue, doubleQuoted(where) + " must be from " + std::to_string(minimum) + " to "
                                                     + std::to_string(maximum) + ", found " + std::to_string(number));
    out = number;
    return true;
}

bool FieldReader::string(const QJsonObject& object, const std::string& path, std::string_view key, std::string& out,
                         Need need)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    if (!value->isString())
        return fail(FileErrorKind::WrongType, doubleQuoted(join(path, key)) + " must be a string");
    out = value->toString().toStdString();
    return true;
}

bool FieldReader::readVec3(const QJsonValue& value, const std::string& where, dsp::Vec3& out)
{
    if (!value.isArray())
        return fail(FileErrorKind::WrongType, doubleQuoted(where) + " must be an array of 3 numbers");
    const QJsonArray items = value.toArray();
    if (items.size() != 3)
        return fail(FileErrorKind::WrongArrayLength,
                    doubleQuoted(where) + " must have 3 elements, found " + std::to_string(items.size()));
    dsp::Vec3 result;
    for (qsizetype i = 0; i < 3; ++i) {
        if (!readNumber(items.at(i), where + "[" + std::to_string(i) + "]", result[static_cast<Eigen::Index>(i)]))
            return false;
    }
    out = result;
    return true;
}

bool FieldReader::vec3(const QJsonObject& object, const std::string& path, std::string_view key, dsp::Vec3& out,
                       Need need)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    return readVec3(*value, join(path, key), out);
}

bool FieldReader::mat3(const QJsonObject& object, const std::string& path, std::string_view key, dsp::Mat3& out,
                       Need need)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    const std::string where = join(path, key);
    if (!value->isArray())
        return fail(FileErrorKind::WrongType, doubleQuoted(where) + " must be an array of 3 rows of 3 numbers");
    const QJsonArray rows = value->toArray();
    if (rows.size() != 3)
        return fail(FileErrorKind::WrongArrayLength,
                    doubleQuoted(where) + " must have 3 rows, found " + std::to_string(rows.size()));
    dsp::Mat3 result;
    for (qsizetype row = 0; row < 3; ++row) {
        dsp::Vec3 rowValues;
        if (!readVec3(rows.at(row), where + "[" + std::to_string(row) + "]", rowValues))
            return false;
        result.row(static_cast<Eigen::Index>(row)) = rowValues.transpose();
    }
    out = result;
    return true;
}

bool FieldReader::array(const QJsonObject& object, const std::string& path, std::string_view key, QJsonArray& out,
                        Need need)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    if (!value->isArray())
        return fail(FileErrorKind::WrongType, doubleQuoted(join(path, key)) + " must be an array");
    out = value->toArray();
    return true;
}

bool FieldReader::object(const QJsonObject& object, const std::string& path, std::string_view key, QJsonObject& out,
                         Need need)
{
    const std::optional<QJsonValue> value = find(object, path, key, need);
    if (!value)
        return ok();
    if (!value->isObject())
        return fail(FileErrorKind::WrongType, doubleQuoted(join(path, key)) + " must be an object");
    out = value->toObject();
    return true;
}

bool FieldReader::positive(const std::string& path, std::string_view key, double value, bool allowZero)
{
    if (!ok())
        return false;
    if (value > 0.0 || (allowZero && value == 0.0))
        return true;
    return fail(FileErrorKind::InvalidValue, doubleQuoted(join(path, key)) + " must be "
                                                 + (allowZero ? "zero or positive" : "positive") + ", found "
                                                 + shortestNumber(value));
}

} // namespace accelnav::io::json
