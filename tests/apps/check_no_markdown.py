"""Fails when any string in the given JSON or JSON Lines files holds markdown: a table row, a
heading, bold or a list item. The commands' JSON reports and records hold data; tables and prose
are the renderer's (scripts/report.py). Usage: check_no_markdown.py FILE..."""
import json
import re
import sys

MARKDOWN = re.compile(r"^\s*\|.*\|\s*$|^\s*\|?\s*:?-{3,}|^#{1,6} |\*\*|^\s*[-*] ", re.M)


def strings(v):
    if isinstance(v, str):
        yield v
    elif isinstance(v, dict):
        for k, x in v.items():
            yield k
            yield from strings(x)
    elif isinstance(v, list):
        for x in v:
            yield from strings(x)


def documents(path):
    with open(path) as f:
        text = f.read()
    try:
        yield json.loads(text)
    except json.JSONDecodeError:
        for line in text.splitlines():
            if line.strip():
                yield json.loads(line)


found = []
for path in sys.argv[1:]:
    n = 0
    for doc in documents(path):
        n += 1
        found += [f"{path}: {s[:60]!r}" for s in strings(doc) if MARKDOWN.search(s)]
    assert n > 0, f"{path}: empty"
assert not found, "markdown in JSON:\n" + "\n".join(found[:10])
print("no-markdown-ok")
