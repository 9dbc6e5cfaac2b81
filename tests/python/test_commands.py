"""The commands the README and docs/ name: each names something that exists (a module that
runs as `python -m`, a script, a console command of the package, a Cargo example, bench, test
or package), and every console command the package installs answers --help.

What the commands do is tested where their subject is (test_drive_system runs
`python -m gantrycrane.cosim.drive.run_fmpy` exactly as written; .ci/run runs scripts/test and
scripts/test-deep); this file catches a document that names a command nobody can run, and (in
the deep tier) runs every command of the README's table exactly as written."""

import pathlib
import re
import subprocess
import sys
import time
import tomllib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCUMENTS = [ROOT / "README.md", ROOT / "ARCHITECTURE.md", *sorted((ROOT / "docs").glob("*.md"))]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
CONSOLE = PROJECT["scripts"]


def code_of(text):
    """The text of the code blocks and inline code spans of a Markdown document."""
    blocks = re.findall(r"^```[^\n]*\n(.*?)^```", text, flags=re.S | re.M)
    rest = re.sub(r"^```[^\n]*\n.*?^```", "", text, flags=re.S | re.M)
    return blocks + re.findall(r"`([^`\n]+)`", rest)


def named(pattern):
    """{name: [documents naming it]} for the first group of `pattern` in the documents' code."""
    found = {}
    for doc in DOCUMENTS:
        if not doc.exists():
            continue
        for code in code_of(doc.read_text(encoding="utf-8")):
            for m in re.finditer(pattern, code):
                found.setdefault(m.group(1), set()).add(doc.relative_to(ROOT).as_posix())
    return found


def runs_as_main(module):
    """Whether `python -m module` would run something: a module with a __main__ guard or a
    package with __main__.py (found under python/, where the package lives)."""
    path = ROOT / "python" / pathlib.Path(*module.split("."))
    if (path / "__main__.py").is_file():
        return True
    file = path.with_suffix(".py")
    return file.is_file() and '__name__ == "__main__"' in file.read_text(encoding="utf-8")


def cargo_targets():
    """{kind: names} of the workspace's examples, benches, tests and packages (from the
    manifests and the conventional folders, as Cargo finds them)."""
    members = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["members"]
    targets = {"example": set(), "bench": set(), "test": set(), "package": set()}
    for member in members:
        manifest = tomllib.loads((ROOT / member / "Cargo.toml").read_text())
        targets["package"].add(manifest["package"]["name"])
        for kind, folder in (("example", "examples"), ("bench", "benches"), ("test", "tests")):
            targets[kind] |= {p.stem for p in (ROOT / member / folder).glob("*.rs")}
            targets[kind] |= {t["name"] for t in manifest.get(kind, []) if "name" in t}
    return targets


def test_every_documented_python_module_runs_as_main():
    modules = named(r"python3? -m (gantrycrane[\w.]*)")
    assert "gantrycrane.cosim.drive.run_fmpy" in modules, "the README's fmpy master"
    missing = {m: docs for m, docs in modules.items() if not runs_as_main(m)}
    assert not missing, f"named as `python -m` but not runnable: {missing}"


def test_every_documented_script_exists_and_is_executable():
    scripts = named(r"(?<![\w/.])(?:\./)?(scripts/[\w.-]+)")
    assert "scripts/test" in scripts
    missing = {s: d for s, d in scripts.items() if not (ROOT / s).exists()}
    assert not missing, f"named but absent: {missing}"
    plain = {s: d for s, d in scripts.items()
             if (ROOT / s).is_file() and not s.endswith(".py") and not (ROOT / s).stat().st_mode & 0o111}
    assert not plain, f"named as a command but not executable: {plain}"


def test_every_documented_console_command_is_installed_by_the_package():
    commands = named(r"(?<![\w/.-])(gantrycrane-[a-z-]+)")
    assert commands, "the docs name the console commands"
    unknown = {c: d for c, d in commands.items() if c not in CONSOLE}
    assert not unknown, f"named but not in pyproject.toml's [project.scripts]: {unknown}"


def test_every_documented_cargo_target_exists():
    targets = cargo_targets()
    flags = {"--example": "example", "--bench": "bench", "--test": "test", "-p": "package"}
    wrong = {}
    for line, docs in named(r"(cargo(?: \+\w+)? (?:run|test|bench|build)\b[^\n;&|]*)").items():
        line = line.split(" -- ")[0]  # what follows `--` is the program's
        for flag, name in re.findall(r"(--example|--bench|--test|-p) ([\w-]+)", line):
            if name not in targets[flags[flag]]:
                wrong[f"{flag} {name}"] = docs
    assert not wrong, f"no such Cargo {', '.join(wrong)}: {wrong}"


def test_every_console_command_answers_help():
    """Each command of [project.scripts], as installed beside this Python (scripts/python-env's
    .venv/bin), prints its usage and exits 0; run side by side, they import the package's
    modules, so a broken entry point or import fails here."""
    bin_dir = pathlib.Path(sys.executable).parent
    runs = {name: subprocess.Popen([str(bin_dir / name), "--help"], stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, cwd=ROOT)
            for name in CONSOLE}
    failed = {}
    for name, p in runs.items():
        out, _ = p.communicate(timeout=300)
        if p.returncode != 0 or "usage" not in out.lower():
            failed[name] = (p.returncode, out[-400:])
    assert not failed, failed


def test_the_distribution_is_named_as_it_imports():
    assert PROJECT["name"] == "gantrycrane"
    for target in CONSOLE.values():
        assert target.startswith("gantrycrane."), target


def slug(heading):
    """GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces as '-'."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_every_relative_link_of_the_documents_resolves():
    """Links between the documents (and to the repository's files) point at something, and a
    link to a heading of a Markdown file at a heading that is there."""
    broken = []
    for doc in DOCUMENTS:
        if not doc.exists():
            continue
        text = re.sub(r"^```.*?^```", "", doc.read_text(encoding="utf-8"), flags=re.S | re.M)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue
            path, _, anchor = target.partition("#")
            file = (doc.parent / path).resolve() if path else doc
            if not file.exists():
                broken.append(f"{doc.relative_to(ROOT)}: {target} (no such file)")
            elif anchor and file.suffix == ".md":
                headings = re.findall(r"^#+ (.+)$", file.read_text(encoding="utf-8"), flags=re.M)
                if anchor not in {slug(h) for h in headings}:
                    broken.append(f"{doc.relative_to(ROOT)}: {target} (no such heading)")
    assert not broken, "\n".join(broken)


def readme_table():
    """The "run" column of the README's table of commands: the code spans of each row."""
    section = (ROOT / "README.md").read_text(encoding="utf-8").split("\n## Commands\n", 1)[1]
    section = section.split("\n## ", 1)[0]
    rows = [line for line in section.splitlines()
            if line.startswith("| ") and not line.startswith(("| to ", "|---"))]
    return [re.findall(r"`([^`]+)`", row.split("|")[2]) for row in rows]


def test_the_readme_table_names_a_script_first_in_every_row():
    rows = readme_table()
    assert len(rows) >= 9
    for spans in rows:
        assert spans and re.match(r"(\./)?scripts/", spans[0]), spans


@pytest.mark.deep
def test_every_command_of_the_readme_table_runs_as_written():
    """Each row's command as the README writes it (`./scripts/sweep paper`, `./scripts/long-run`
    with its default hour), from the repository root, exits 0; the reliability row's three
    scripts are what scripts/test-deep runs (this test runs inside it). The commands regenerate
    docs/figures: the committed figures are put back afterwards (only files that had no local
    change before)."""
    rows = readme_table()
    deep = (ROOT / "scripts" / "test-deep").read_text(encoding="utf-8")
    commands = []
    for spans in rows:
        if all(re.fullmatch(r"scripts/[\w-]+", s) for s in spans):
            for s in spans:
                assert f"./{s}" in deep, f"{s}: named by the README, not run by scripts/test-deep"
        else:
            commands.append(spans[0])
    assert "./scripts/run-default" in commands and "./scripts/sweep paper" in commands

    def changed():
        done = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                              check=True, stdout=subprocess.PIPE, text=True)
        return {line[3:] for line in done.stdout.splitlines()}

    before = changed()
    start = time.time()
    failed = {}
    try:
        for command in commands:
            done = subprocess.run(command, shell=True, cwd=ROOT, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True, timeout=1800)
            if done.returncode != 0:
                failed[command] = (done.returncode, done.stdout[-2000:])
    finally:
        rewritten = sorted(changed() - before)
        if rewritten:
            subprocess.run(["git", "checkout", "--", *rewritten], cwd=ROOT, check=True)
    assert not failed, failed
    for output in ("out/default.csv", "out/default.png"):
        written = (ROOT / output).stat()
        assert written.st_size > 0 and written.st_mtime >= start, f"./scripts/run-default writes {output}"
