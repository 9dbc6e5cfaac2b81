#!/usr/bin/env python3
"""Insert ScalarVariables into a model description after named ones, renumbering the index
comments (1-based) and the ModelStructure's Unknown indices (and dependencies) to match.

    scripts/xml-insert.py FILE AFTER_NAME SNIPPET_FILE [AFTER_NAME SNIPPET_FILE ...]

A snippet is one `<ScalarVariable ...>...</ScalarVariable>` element without its index comment; an
output is also listed in the ModelStructure's Outputs and InitialUnknowns.
"""
import re
import sys


def variables(text):
    """(start, end, name) of each ScalarVariable with its index comment, in order."""
    pattern = re.compile(
        r"    <!-- \d+ --><ScalarVariable name=\"([^\"]+)\".*?</ScalarVariable>\n", re.S
    )
    return [(m.start(), m.end(), m.group(1)) for m in pattern.finditer(text)]


def insert(text, after, snippet):
    found = variables(text)
    position = next(i for i, (_, _, name) in enumerate(found) if name == after)
    end = found[position][1]
    text = text[:end] + "    <!-- 0 -->" + snippet.strip() + "\n" + text[end:]
    # Index comments 1..n in order.
    counter = iter(range(1, 10**6))
    head, sep, tail = text.partition("<ModelStructure>")
    head = re.sub(r"    <!-- \d+ --><ScalarVariable", lambda m: f"    <!-- {next(counter)} --><ScalarVariable", head)
    shift = lambda i: i + 1 if i > position + 1 else i
    tail = re.sub(r'index="(\d+)"', lambda m: f'index="{shift(int(m.group(1)))}"', tail)
    tail = re.sub(
        r'dependencies="([\d ]*)"',
        lambda m: 'dependencies="' + " ".join(str(shift(int(d))) for d in m.group(1).split()) + '"',
        tail,
    )
    if 'causality="output"' in snippet:
        # A new output is listed in Outputs and InitialUnknowns, in index order.
        new = position + 2
        def listed(m):
            indices = sorted([int(i) for i in re.findall(r'index="(\d+)"', m.group(2))] + [new])
            rows = "".join(f'      <Unknown index="{i}"/>\n' for i in indices)
            return m.group(1) + rows + m.group(3)
        tail = re.sub(r"(<(?:Outputs|InitialUnknowns)>\n)((?:      <Unknown index=\"\d+\"/>\n)*)(    </)",
                      listed, tail)
    return head + sep + tail


def main(argv):
    path = argv[1]
    text = open(path, encoding="utf-8").read()
    for after, snippet in zip(argv[2::2], argv[3::2]):
        text = insert(text, after, open(snippet, encoding="utf-8").read())
    open(path, "w", encoding="utf-8").write(text)


if __name__ == "__main__":
    main(sys.argv)
