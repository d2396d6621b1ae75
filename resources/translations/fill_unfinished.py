#!/usr/bin/env python3
"""Fills the messages of a .ts file that are still marked unfinished from a table of
translations, and touches nothing else: the .ts is the master (Qt Linguist edits and
lupdate's source locations survive byte for byte). For a batch of new strings, where a
table is quicker to write than clicking through Linguist; one-off tables are not kept.

Usage: fill_unfinished.py TABLE.py accelnav_es.ts
TABLE.py defines T = {context: {source: text}} and, for plural messages,
NUMERUS = {(context, source): [one, many]}.

Reports the table entries that match no message (a source that changed or a typo), and
the messages still unfinished afterwards; exits 1 if there are any of either."""
import html
import re
import sys
import xml.etree.ElementTree as ET

CONTEXT = re.compile(r'<context>.*?</context>', re.S)
MESSAGE = re.compile(r'<message\b[^>]*>.*?</message>', re.S)
UNFINISHED = re.compile(r'<translation type="unfinished"\s*(?:/>|>.*?</translation>)', re.S)


def escape(text):
    """As lupdate writes text: &amp; &lt; &gt; &apos; &quot;."""
    return html.escape(text, quote=True).replace('&#x27;', '&apos;')


def filled(translation):
    """The translation element for a message, from a string or a list of plural forms."""
    if isinstance(translation, list):
        forms = ''.join(f'\n            <numerusform>{escape(f)}</numerusform>' for f in translation)
        return f'<translation>{forms}\n        </translation>'
    return f'<translation>{escape(translation)}</translation>'


def fill(ts_text, texts, numerus):
    used = set()
    unfinished = []

    def fill_context(context_match):
        block = context_match.group(0)
        name = ET.fromstring(re.search(r'<name>.*?</name>', block, re.S).group(0)).text

        def fill_message(message_match):
            message = message_match.group(0)
            if not UNFINISHED.search(message):
                return message
            source = ET.fromstring(re.search(r'<source>.*?</source>', message, re.S).group(0)).text or ''
            plural = 'numerus="yes"' in message.split('>', 1)[0]
            translation = numerus.get((name, source)) if plural else texts.get(name, {}).get(source)
            if translation is None:
                unfinished.append((name, source))
                return message
            used.add((name, source))
            return UNFINISHED.sub(lambda _: filled(translation), message, count=1)

        return MESSAGE.sub(fill_message, block)

    result = CONTEXT.sub(fill_context, ts_text)
    table = {(c, s) for c, entries in texts.items() for s in entries} | set(numerus)
    return result, sorted(table - used - already_translated(ts_text, table)), unfinished


def already_translated(ts_text, table):
    """Table entries whose message exists and is finished already (not an error: Linguist won)."""
    present = set()
    for context in CONTEXT.finditer(ts_text):
        root = ET.fromstring(context.group(0))
        name = root.find('name').text
        for message in root.findall('message'):
            key = (name, message.find('source').text or '')
            if key in table and message.find('translation').get('type') != 'unfinished':
                present.add(key)
    return present


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print('usage: fill_unfinished.py TABLE.py FILE.ts', file=sys.stderr)
        return 2
    table_path, ts_path = sys.argv[1], sys.argv[2]
    scope = {}
    with open(table_path, encoding='utf-8') as f:
        exec(f.read(), scope)
    with open(ts_path, encoding='utf-8') as f:
        ts_text = f.read()
    result, unmatched, unfinished = fill(ts_text, scope.get('T', {}), scope.get('NUMERUS', {}))
    if result != ts_text:
        with open(ts_path, 'w', encoding='utf-8') as f:
            f.write(result)
    for context, source in unmatched:
        print(f'{table_path}: matches no message: {context}: {source!r}')
    for context, source in unfinished:
        print(f'{ts_path}: still unfinished: {context}: {source!r}')
    return 1 if unmatched or unfinished else 0


if __name__ == '__main__':
    sys.exit(main())
