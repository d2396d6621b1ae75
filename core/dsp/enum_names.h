#pragma once

// One name table per enum, from which its toString, its parsing from text, the command
// line's choices ("a|b|c") and the console's combo boxes all come, so a name is spelt in
// one place. A table lists every value once, in the order choices are shown:
//
//     inline constexpr EnumNames<ZvcMode, 3> kZvcModeNames = {{{ZvcMode::None, "none"}, …}};
//     constexpr const auto& enumNames(ZvcMode) { return kZvcModeNames; }   // found by ADL
//
// No Qt here: the table is plain constexpr data (core/dsp stays Qt-free).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelnav::dsp {

/// One value of an enum and its stable name (files, command line, settings).
template <typename Enum>
struct EnumName {
    Enum value;
    const char* name;
};

template <typename Enum, std::size_t N>
using EnumNames = std::array<EnumName<Enum>, N>;

/// The name of a value; the table's first name for a value it lacks (a cast int).
template <typename Enum>
[[nodiscard]] constexpr const char* enumName(Enum value)
{
    for (const EnumName<Enum>& entry : enumNames(value))
        if (entry.value == value)
            return entry.name;
    return enumNames(value).front().name;
}

/// The value a name stands for, compared exactly (case matters); none for an unknown name.
template <typename Enum>
[[nodiscard]] constexpr std::optional<Enum> enumFromName(std::string_view name)
{
    for (const EnumName<Enum>& entry : enumNames(Enum{}))
        if (name == entry.name)
            return entry.value;
    return std::nullopt;
}

/// Reads a name into out; false, out untouched, for a name the table lacks.
template <typename Enum>
[[nodiscard]] constexpr bool parseEnum(std::string_view name, Enum& out)
{
    const std::optional<Enum> value = enumFromName<Enum>(name);
    if (value)
        out = *value;
    return value.has_value();
}

/// Every value of the table, in its order.
template <typename Enum>
[[nodiscard]] std::vector<Enum> enumValues()
{
    std::vector<Enum> values;
    for (const EnumName<Enum>& entry : enumNames(Enum{}))
        values.push_back(entry.value);
    return values;
}

/// The names of the given values joined by '|', as usage texts list choices.
template <typename Enum>
[[nodiscard]] std::string enumChoices(const std::vector<Enum>& values)
{
    std::string text;
    for (const Enum value : values)
        text.append(text.empty() ? "" : "|").append(enumName(value));
    return text;
}

/// Every name of the table, in its order, joined by '|'.
template <typename Enum>
[[nodiscard]] std::string enumChoices()
{
    return enumChoices(enumValues<Enum>());
}

} // namespace accelnav::dsp
