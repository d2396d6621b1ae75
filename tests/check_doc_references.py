#!/usr/bin/env python3
"""Checks that every citation of the design documents resolves inside the repository.

The code cites docs/ by file and section number ("docs/formats.md §2", "docs/cli.md §5, §6",
"docs/protocols.md §1–§5") or by heading anchor ("docs/formats.md#2-session-file-csv");
docs/ itself links its files to each other the same way. This fails, naming file and line,
when a citation names a file or a section that does not exist, and when a citation of the
founding specification (which is not part of the repository) is left.

    check_doc_references.py REPO         check that the checker finds planted mistakes,
                                         then check the tree at REPO
    check_doc_references.py --self-test  only the first part
"""
import pathlib
import re
import sys
import tempfile

ROOTS = ("core", "ui", "app", "tests", "resources", "README.md", "docs")
# This file's own examples and planted mistakes are not citations.
SELF = pathlib.Path(__file__).name
SECTION = r"§\s*\d+(?:\.\d+)*"
# docs/NAME.md, then an anchor or a section list: "§5, §6", "§2 and §3", "§1–§5".
CITATION = re.compile(r"docs/([A-Za-z0-9_.-]+\.md)(#[A-Za-z0-9_-]+|\s*" + SECTION
                      + r"(?:\s*(?:–|,|and|or)\s*" + SECTION + r")*)?")
# Markdown links between the documents: [text](pipeline.md#3-calibration), [text](#1-conventions).
RELATIVE_LINK = re.compile(r"\]\(([A-Za-z0-9_.-]+\.md)?(#[A-Za-z0-9_-]+)?\)")
SPEC_CITATION = re.compile(r"SPEC\s*\u00a7")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*$")
NUMBERED = re.compile(r"^(\d+(?:\.\d+)*)\.?\s")


def slug(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces as '-'."""
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


class Document:
    def __init__(self, path):
        self.sections = set()
        self.anchors = set()
        in_code = False
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.startswith("```"):
                in_code = not in_code
                continue
            match = None if in_code else HEADING.match(line)
            if not match:
                continue
            title = match.group(1)
            self.anchors.add(slug(title))
            number = NUMBERED.match(title)
            if number:
                self.sections.add(number.group(1))


def text_files(repo):
    for root in ROOTS:
        base = repo / root
        candidates = [base] if base.is_file() else sorted(p for p in base.rglob("*") if p.is_file())
        for path in candidates:
            try:
                yield path, path.read_text(encoding="utf-8")
            except (UnicodeDecodeError, OSError):
                continue   # binary fixtures and pictures cite nothing


def check_target(documents, name, tail, where, problems):
    document = documents.get(name)
    if document is None:
        problems.append(f"{where}: docs/{name} does not exist")
        return
    if not tail:
        return
    tail = tail.strip()
    if tail.startswith("#"):
        if tail[1:] not in document.anchors:
            problems.append(f"{where}: docs/{name} has no heading with anchor {tail}")
        return
    for number in re.findall(r"§\s*(\d+(?:\.\d+)*)", tail):
        if number not in document.sections:
            problems.append(f"{where}: docs/{name} has no section §{number}")


def check(repo):
    repo = pathlib.Path(repo)
    documents = {p.name: Document(p) for p in sorted((repo / "docs").glob("*.md"))}
    problems = []
    for path, text in text_files(repo):
        relative = path.relative_to(repo)
        if relative == pathlib.Path("tests", SELF):
            continue
        in_docs = relative.parts[0] == "docs"
        for number, line in enumerate(text.splitlines(), start=1):
            where = f"{relative}:{number}"
            if SPEC_CITATION.search(line):
                problems.append(f"{where}: cites the specification, which is not in the repository; "
                                "cite the docs/ section that holds it")
            for match in CITATION.finditer(line):
                check_target(documents, match.group(1), match.group(2), where, problems)
            if in_docs:
                for match in RELATIVE_LINK.finditer(line):
                    name = match.group(1) or path.name
                    if match.group(1) is None and match.group(2) is None:
                        continue
                    check_target(documents, name, match.group(2), where, problems)
    return problems


def self_test():
    """Plants good citations and five bad ones, and expects exactly the five."""
    with tempfile.TemporaryDirectory() as directory:
        repo = pathlib.Path(directory)
        (repo / "docs").mkdir()
        (repo / "core").mkdir()
        (repo / "docs" / "a.md").write_text("# A\n\n## 1. One thing\n\n### 1.2 Part\n\n[ok](#1-one-thing) [bad](#two)\n",
                                             encoding="utf-8")
        spec = "SPEC " + "\u00a7" + "3"
        (repo / "core" / "x.h").write_text(
            "// docs/a.md §1, docs/a.md §1.2, docs/a.md §1 and §1.2, docs/a.md#1-one-thing: good\n"
            "// docs/a.md §2: no such section\n"
            "// docs/b.md: no such file\n"
            "// docs/a.md#nope: no such anchor\n"
            f"// {spec}: outside the repository\n",
            encoding="utf-8")
        problems = check(repo)
    expected = ["core/x.h:2", "core/x.h:3", "core/x.h:4", "core/x.h:5", "docs/a.md:7"]
    found = sorted(p.split(": ")[0] for p in problems)
    if found != expected:
        print("self-test failed: expected problems at", expected, "found", problems, file=sys.stderr)
        return 1
    print(f"self-test: the {len(expected)} planted mistakes were found")
    return 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    if self_test() != 0:
        return 1
    problems = check(argv[0])
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"{len(problems)} citation(s) of docs/ do not resolve", file=sys.stderr)
        return 1
    print("every citation of docs/ resolves")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
