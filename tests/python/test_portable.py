"""The packaged FMUs load on old Linux systems and stay lean (issue 16).

Reads each archive's binaries/linux64 binary as a user's importer would find it and checks,
the way auditwheel checks a manylinux2014 wheel, that it needs no symbol version newer than
the baseline (glibc 2.17), only the system libraries every Linux has, that it is stripped
(its debug info split off beside the FMU in target/) and that each .fmu is within its size
budget. The ELF reader is this file's own (no binutils, no pyelftools), so the check does not
depend on the tools that made the binary.
"""

import os
import pathlib
import re
import struct
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT


# manylinux2014 (PEP 599): the newest symbol versions allowed per version namespace.
BASELINE = {
    "GLIBC": (2, 17),
    "GCC": (4, 8, 0),
    "GLIBCXX": (3, 4, 19),
    "CXXABI": (1, 3, 7),
}
# The libraries a manylinux2014 binary may need (the rest must be linked in).
SYSTEM_LIBRARIES = {
    "libc.so.6", "libm.so.6", "libdl.so.2", "librt.so.1", "libpthread.so.0", "libgcc_s.so.1",
    "libstdc++.so.6", "libutil.so.1", "libnsl.so.1", "libresolv.so.2", "ld-linux-x86-64.so.2",
}
# Size budgets of the archives, bytes (docs/fmi.md: what they were and are).
BUDGET = {"GantryCrane": 2_000_000, "CraneDriveController": 600_000, "CraneDriveTrain": 600_000}
FMI2_FUNCTIONS = 34

SHT_DYNSYM, SHT_DYNAMIC = 11, 6
SHT_GNU_VERNEED = 0x6FFFFFFE
DT_NEEDED = 1


class Elf:
    """The parts of an x86-64 ELF shared object this check reads."""

    def __init__(self, data: bytes):
        assert data[:4] == b"\x7fELF", "not an ELF file"
        assert data[4] == 2 and data[5] == 1, "not a 64-bit little-endian ELF file"
        self.data = data
        (self.machine,) = struct.unpack_from("<H", data, 18)
        shoff, = struct.unpack_from("<Q", data, 0x28)
        shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
        self.sections = []
        for i in range(shnum):
            name, kind, _flags, _addr, offset, size, link, _info, _align, entsize = \
                struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize)
            self.sections.append(dict(name=name, type=kind, offset=offset, size=size,
                                      link=link, entsize=entsize))
        names = self.sections[shstrndx]
        for s in self.sections:
            s["name"] = self._string(names, s["name"])

    def _string(self, table, offset):
        start = table["offset"] + offset
        return self.data[start:self.data.index(b"\0", start)].decode()

    def section_names(self):
        return [s["name"] for s in self.sections]

    def version_needs(self):
        """(library, version) for every symbol version the binary needs (.gnu.version_r)."""
        needs = []
        for s in self.sections:
            if s["type"] != SHT_GNU_VERNEED:
                continue
            strings = self.sections[s["link"]]
            at = s["offset"]
            while True:
                _version, count, file, aux, nxt = struct.unpack_from("<HHIII", self.data, at)
                library = self._string(strings, file)
                a = at + aux
                for _ in range(count):
                    _hash, _flags, _other, name, anext = struct.unpack_from("<IHHII", self.data, a)
                    needs.append((library, self._string(strings, name)))
                    a += anext
                if nxt == 0:
                    break
                at += nxt
        return needs

    def needed_libraries(self):
        for s in self.sections:
            if s["type"] == SHT_DYNAMIC:
                strings = self.sections[s["link"]]
                for at in range(s["offset"], s["offset"] + s["size"], 16):
                    tag, value = struct.unpack_from("<qQ", self.data, at)
                    if tag == DT_NEEDED:
                        yield self._string(strings, value)

    def exported_functions(self):
        """Names of the defined global functions in .dynsym."""
        for s in self.sections:
            if s["type"] != SHT_DYNSYM:
                continue
            strings = self.sections[s["link"]]
            for at in range(s["offset"], s["offset"] + s["size"], s["entsize"]):
                name, info, _other, shndx, _value, _size = struct.unpack_from("<IBBHQQ", self.data, at)
                if shndx != 0 and info >> 4 in (1, 2) and info & 0xF == 2:  # GLOBAL/WEAK FUNC
                    yield self._string(strings, name)


def too_new(needs):
    """The needed versions newer than BASELINE (or in a namespace it does not allow)."""
    bad = []
    for library, version in needs:
        m = re.fullmatch(r"([A-Z]+)_([0-9.]+)", version)
        if not m or m.group(1) not in BASELINE:
            bad.append(f"{version} ({library})")
            continue
        if tuple(int(x) for x in m.group(2).split(".")) > BASELINE[m.group(1)]:
            bad.append(f"{version} ({library})")
    return bad


def archives(fmu):
    crane = pathlib.Path(fmu)
    return [(crane, "GantryCrane"),
            (crane.with_name("CraneDriveController.fmu"), "CraneDriveController"),
            (crane.with_name("CraneDriveTrain.fmu"), "CraneDriveTrain")]


def linux64_binary(path, identifier):
    with zipfile.ZipFile(path) as z:
        return z.read(f"binaries/linux64/{identifier}.so")


@pytest.fixture(scope="module")
def binaries(fmu):
    return [(identifier, path, Elf(linux64_binary(path, identifier)))
            for path, identifier in archives(fmu)]


def test_the_checker_reads_versions_and_flags_newer_ones():
    """The check itself can fail: a version past the baseline, a private one."""
    assert too_new([("libc.so.6", "GLIBC_2.2.5"), ("libc.so.6", "GLIBC_2.17"),
                    ("libgcc_s.so.1", "GCC_3.0"), ("libgcc_s.so.1", "GCC_4.2.0")]) == []
    assert too_new([("libc.so.6", "GLIBC_2.34"), ("libc.so.6", "GLIBC_2.18"),
                    ("libgcc_s.so.1", "GCC_7.0.0"), ("libc.so.6", "GLIBC_PRIVATE")]) == [
        "GLIBC_2.34 (libc.so.6)", "GLIBC_2.18 (libc.so.6)", "GCC_7.0.0 (libgcc_s.so.1)",
        "GLIBC_PRIVATE (libc.so.6)"]


def test_the_linux64_binaries_need_at_most_glibc_2_17(binaries):
    for identifier, path, elf in binaries:
        needs = elf.version_needs()
        assert any(v.startswith("GLIBC_") for _, v in needs), f"{identifier}: no versions read"
        bad = too_new(needs)
        newest = max((v for _, v in needs if v.startswith("GLIBC_2")),
                     key=lambda v: tuple(int(x) for x in v[6:].split(".")))
        assert not bad, (f"{path}: binaries/linux64/{identifier}.so needs {', '.join(bad)} "
                         f"(newest glibc {newest}); the baseline is glibc 2.17 (manylinux2014)")


def test_the_linux64_binaries_need_only_system_libraries(binaries):
    for identifier, _, elf in binaries:
        assert elf.machine == 62, f"{identifier}: not x86-64"
        needed = set(elf.needed_libraries())
        assert "libc.so.6" in needed
        assert needed <= SYSTEM_LIBRARIES, f"{identifier} needs {needed - SYSTEM_LIBRARIES}"


def test_the_linux64_binaries_export_the_34_fmi2_functions(binaries):
    for identifier, _, elf in binaries:
        fmi2 = {n for n in elf.exported_functions() if n.startswith("fmi2")}
        assert len(fmi2) == FMI2_FUNCTIONS, f"{identifier}: {sorted(fmi2)}"


def test_the_linux64_binaries_are_stripped_with_their_debug_info_beside_the_fmu(binaries):
    for identifier, path, elf in binaries:
        names = elf.section_names()
        assert not [n for n in names if n.startswith(".debug")], f"{identifier}: {names}"
        assert ".symtab" not in names, f"{identifier} keeps its symbol table"
        assert ".gnu_debuglink" in names, f"{identifier}: no link to its debug info"
        debug = path.with_name(f"{identifier}.so.debug")
        assert debug.is_file(), f"the split debug info {debug} is missing"
        assert ".debug_info" in Elf(debug.read_bytes()).section_names()


def test_each_fmu_is_within_its_size_budget(fmu):
    for path, identifier in archives(fmu):
        size = path.stat().st_size
        assert size < BUDGET[identifier], \
            f"{path.name} is {size} bytes, over its budget of {BUDGET[identifier]}"


# Binaries built elsewhere (a release assembled from CI runs on other systems): stand-ins with
# the same exports, cross-compiled here with the pinned zig of .venv (scripts/python-env).
def stub_library(tmp, target, suffix, guid, functions):
    source = tmp / f"stub-{suffix}.c"
    export = '__attribute__((visibility("default")))'
    source.write_text("".join(f"{export} void {f}(void) {{}}\n" for f in functions)
                      + f'{export} const char guid[] = "{guid}";\n')
    out = tmp / f"stub.{suffix}"
    subprocess.run([sys.executable, "-m", "ziglang", "cc", "-target", target, "-shared", "-O1",
                    "-o", str(out), str(source)], check=True, cwd=tmp)
    return out


def package(out, *binaries):
    args = [a for b in binaries for a in ("--binary", b)]
    return subprocess.run(["cargo", "run", "-q", "-p", "packaging", "--",
                           "--out", str(out), *args], cwd=ROOT, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)


@pytest.fixture(scope="module")
def fmi2_functions():
    text = (ROOT / "fmi2" / "src" / "lib.rs").read_text()
    names = re.findall(r'"(fmi2\w+)"', text.split("pub const FUNCTIONS")[1].split("];")[0])
    assert len(names) == FMI2_FUNCTIONS
    return names


# In the deep tier (scripts/test-deep): the first Windows stand-in makes zig build its MinGW
# runtime, about 1.5 min on a new machine.
@pytest.mark.deep
def test_binaries_for_other_platforms_are_checked_and_added(md, tmp_path, fmi2_functions):
    if os.environ.get("GANTRY_CRANE_FMU"):
        pytest.skip("packages the sources' own build; GANTRY_CRANE_FMU names another")
    dll = stub_library(tmp_path, "x86_64-windows-gnu", "dll", md.guid, fmi2_functions)
    dylib = stub_library(tmp_path, "x86_64-macos", "dylib", md.guid, fmi2_functions)
    out = tmp_path / "release"
    done = package(out, f"GantryCrane:win64={dll}", f"GantryCrane:darwin64={dylib}")
    assert done.returncode == 0, done.stderr
    with zipfile.ZipFile(out / "GantryCrane.fmu") as z:
        names = set(z.namelist())
        assert z.read("binaries/win64/GantryCrane.dll") == dll.read_bytes()
        assert z.read("binaries/darwin64/GantryCrane.dylib") == dylib.read_bytes()
    assert "binaries/linux64/GantryCrane.so" in names
    with zipfile.ZipFile(out / "CraneDriveController.fmu") as z:
        assert not [n for n in z.namelist() if "win64" in n or "darwin64" in n]

    # Refused, with the reason: a missing function, another build's guid, the wrong format.
    short = stub_library(tmp_path, "x86_64-windows-gnu", "dll", md.guid,
                         [f for f in fmi2_functions if f != "fmi2DoStep"])
    done = package(out, f"GantryCrane:win64={short}")
    assert done.returncode != 0 and "does not export 1 of the 34 fmi2 functions: fmi2DoStep" \
        in done.stderr, done.stderr
    other = stub_library(tmp_path, "x86_64-macos", "dylib", "{00000000-0000-0000-0000-000000000000}",
                         fmi2_functions)
    done = package(out, f"GantryCrane:darwin64={other}")
    assert done.returncode != 0 and "does not contain guid" in done.stderr, done.stderr
    done = package(out, f"GantryCrane:linux64={dylib}")
    assert done.returncode != 0 and "cannot go into binaries/linux64" in done.stderr, done.stderr
