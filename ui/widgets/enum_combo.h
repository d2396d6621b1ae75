#pragma once

// Combo boxes filled from an enum's name table (core/dsp/enum_names.h), so the console
// offers the same values, in the same order, as the command line. Each item's data is
// the value as an int.

#include "dsp/enum_names.h"

#include <QComboBox>
#include <QString>

namespace accelnav::ui {

/// One item per table entry; the text is label(value), e.g. a tr() of the value.
template <typename Enum, typename Label>
void addEnumItems(QComboBox& combo, Label label)
{
    for (const dsp::EnumName<Enum>& entry : enumNames(Enum{}))
        combo.addItem(label(entry.value), static_cast<int>(entry.value));
}

/// One item per table entry, shown by its name (names that are not translated).
template <typename Enum>
void addEnumItems(QComboBox& combo)
{
    addEnumItems<Enum>(combo, [](Enum value) { return QString::fromLatin1(dsp::enumName(value)); });
}

} // namespace accelnav::ui
