#!/usr/bin/env python3
"""Fills accelnav_es.ts from a table of Spanish texts after `cmake --build <dir> --target
accelnav_ui_lupdate` has refreshed the sources. Messages without a text stay unfinished,
and are listed, so a new string is never shipped untranslated unnoticed.

Usage: apply_translations.py TABLE.py accelnav_es.ts
TABLE.py defines T = {context: {source: text}} and NUMERUS = {(context, source): [one, many]}."""
import sys
import xml.etree.ElementTree as ET


def main():
    table, ts_path = sys.argv[1], sys.argv[2]
    scope = {}
    exec(open(table, encoding='utf-8').read(), scope)
    texts, numerus = scope['T'], scope.get('NUMERUS', {})
    tree = ET.parse(ts_path)
    missing = []
    for context in tree.getroot().findall('context'):
        name = context.find('name').text
        for message in context.findall('message'):
            source = message.find('source').text
            translation = message.find('translation')
            if message.get('numerus') == 'yes':
                forms = numerus.get((name, source))
                if forms is None:
                    missing.append((name, source))
                    continue
                for child in list(translation):
                    translation.remove(child)
                translation.text = None
                for form in forms:
                    ET.SubElement(translation, 'numerusform').text = form
            else:
                text = texts.get(name, {}).get(source)
                if text is None:
                    missing.append((name, source))
                    continue
                translation.text = text
            translation.attrib.pop('type', None)
    tree.write(ts_path, encoding='utf-8', xml_declaration=True)
    with open(ts_path, 'r+', encoding='utf-8') as f:
        body = f.read().replace("<?xml version='1.0' encoding='utf-8'?>", '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>', 1)
        f.seek(0)
        f.write(body + ('' if body.endswith('\n') else '\n'))
        f.truncate()
    for name, source in missing:
        print(f'untranslated: {name}: {source!r}')
    return 1 if missing else 0


if __name__ == '__main__':
    sys.exit(main())
