#pragma once

// Shared plumbing of accelnav's JSON documents (calibration, ground truth): writing them
// in a fixed key order, parsing with messages that name the line, and reading typed
// fields that name their path ("poses[2].mean_raw_g") when they are wrong. Reading and
// writing the files themselves is io/file_io.h.

#include "dsp/types.h"
#include "io/file_error.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace accelnav::io::json {

/// A number as accelnav's documents print it: `decimals` digits after the point with
/// trailing zeros dropped ("1.02", "3"), or the shortest exact form when decimals < 0.
/// Non-finite values give "null" (JSON has no NaN).
[[nodiscard]] std::string formatNumber(double value, int decimals = -1);
/// A JSON string literal with quotes and escapes.
[[nodiscard]] std::string quoteString(std::string_view text);

/// Writes JSON text in the order it is given (QJsonObject would sort the keys), either
/// indented for people or on one line; arrays begun inline stay on one line.
class TextWriter final {
public:
    enum class Layout { Indented, Compact };

    explicit TextWriter(Layout layout = Layout::Indented);

    void beginObject(bool inlineScope = false);
    void endObject();
    void beginArray(bool inlineScope = false);
    void endArray();
    void key(std::string_view name);
    void value(double number, int decimals = -1);
    void value(std::int64_t number);
    void value(int number) { value(static_cast<std::int64_t>(number)); }
    void value(std::string_view text);
    void value(const char* text) { value(std::string_view(text)); }
    void value(bool flag);
    /// A value already formatted as JSON (a stroke object, say).
    void rawValue(std::string_view json);
    void numbers(const dsp::Vec3& vector, int decimals = -1);
    /// One member of an object: key(name), then value(arguments…).
    template <typename... Arguments>
    void field(std::string_view name, Arguments&&... arguments)
    {
        key(name);
        value(std::forward<Arguments>(arguments)...);
    }
    void numbers(const dsp::Mat3& matrix, int decimals = -1);

    [[nodiscard]] const std::string& text() const { return m_text; }

private:
    struct Scope {
        bool inlineScope = false;
        int count = 0;
    };
    void beforeValue();
    void newline();

    Layout m_layout;
    std::string m_text;
    std::vector<Scope> m_scopes;
    bool m_afterKey = false;
};

/// Parses a document whose top level must be an object; syntax errors name the line.
[[nodiscard]] std::optional<FileError> parseObject(const QByteArray& bytes, const std::string& fileName,
                                                   QJsonObject& out);

/// Vec3 as a JSON array of three numbers, Mat3 as three rows.
[[nodiscard]] QJsonArray toJsonArray(const dsp::Vec3& value);
[[nodiscard]] QJsonArray toJsonArray(const dsp::Mat3& value);

/// Whether a field must be present.
enum class Need { Required, Optional };

/// Reads typed fields and keeps the first problem; after it every call returns false,
/// so a reader can go through all its fields and check once.
class FieldReader final {
public:
    explicit FieldReader(std::string fileName);

    [[nodiscard]] bool ok() const { return !m_error; }
    [[nodiscard]] const std::optional<FileError>& error() const { return m_error; }
    /// Records a problem found by the caller (only the first one is kept); returns false.
    bool fail(FileErrorKind kind, std::string reason);

    /// "format" equals expected and "version" equals version.
    bool formatAndVersion(const QJsonObject& object, std::string_view expected, int version);

    // Each reads object[key]; path is what messages call the object ("" at the top,
    // "poses[2]" inside an array). An Optional field that is absent leaves out alone
    // and returns true; a present field of the wrong shape is always an error.
    bool number(const QJsonObject& object, const std::string& path, std::string_view key, double& out, Need need);
    bool integer(const QJsonObject& object, const std::string& path, std::string_view key, std::int64_t& out,
                 Need need, std::int64_t minimum, std::int64_t maximum);
    bool string(const QJsonObject& object, const std::string& path, std::string_view key, std::string& out,
                Need need);
    bool vec3(const QJsonObject& object, const std::string& path, std::string_view key, dsp::Vec3& out, Need need);
    bool mat3(const QJsonObject& object, const std::string& path, std::string_view key, dsp::Mat3& out, Need need);
    bool array(const QJsonObject& object, const std::string& path, std::string_view key, QJsonArray& out, Need need);
    bool object(const QJsonObject& object, const std::string& path, std::string_view key, QJsonObject& out,
                Need need);

    /// A number already read must be > 0 (or >= 0 when zero is allowed).
    bool positive(const std::string& path, std::string_view key, double value, bool allowZero = false);

    /// "path.key", or "key" at the top level, as messages print it.
    [[nodiscard]] static std::string join(const std::string& path, std::string_view key);

private:
    /// The value at key, or nullopt (with an error when required) if it is absent.
    std::optional<QJsonValue> find(const QJsonObject& object, const std::string& path, std::string_view key,
                                   Need need);
    bool readNumber(const QJsonValue& value, const std::string& where, double& out);
    /// An array of 3 numbers at `where`; messages name `where` and its elements.
    bool readVec3(const QJsonValue& value, const std::string& where, dsp::Vec3& out);

    std::string m_fileName;
    std::optional<FileError> m_error;
};

} // namespace accelnav::io::json
