"""Insert ScalarVariables into a model description after named ones, renumbering the index
comments (1-based) and the ModelStructure's Unknown indices (and dependencies) to match: the
tool for adding a variable to one of the workspace's modelDescription.xml files (the one list
of an FMU's variables; its binding follows in the FMU crate).

    gantrycrane-insert-variables FILE AFTER_NAME SNIPPET_FILE [AFTER_NAME SNIPPET_FILE ...]

A snippet is one `<ScalarVariable ...>...</ScalarVariable>` element without its index comment; an
output is also listed in the ModelStructure's Outputs and InitialUnknowns.
"""
import argparse
import re


def variables(text):
    """(start, end, name) of each ScalarVariable with its index comment, in order."""
    pattern = re.compile(
        r"    <!-- \d+ --><ScalarVariable name=\"([^\"]+)\".*?</ScalarVariable>\n", re.S
    )
    return [(m.start(), m.end(), m.group(1)) for m in pattern.finditer(text)]


def insert(text, after, snippet):
    found = variables(text)
    position = next((i for i, (_, _, name) in enumerate(found) if name == after), None)
    if position is None:
        raise ValueError(f"no ScalarVariable named {after!r} to insert after")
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="the modelDescription.xml to edit in place")
    ap.add_argument("pairs", nargs="+", metavar="AFTER_NAME SNIPPET_FILE",
                    help="the variable to insert after, and the file holding the new ScalarVariable")
    args = ap.parse_args(argv)
    if len(args.pairs) % 2:
        ap.error("AFTER_NAME and SNIPPET_FILE come in pairs")
    text = open(args.file, encoding="utf-8").read()
    for after, snippet in zip(args.pairs[0::2], args.pairs[1::2]):
        try:
            text = insert(text, after, open(snippet, encoding="utf-8").read())
        except ValueError as e:
            ap.error(str(e))
    open(args.file, "w", encoding="utf-8").write(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
