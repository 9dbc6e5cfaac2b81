"""The packaged FMUs load on every system they ship for and stay lean (issues 16 and 21).

Reads each archive's binaries as a user's importer would find them and checks:
- binaries/linux64, the way auditwheel checks a manylinux2014 wheel: no symbol version newer
  than the baseline (glibc 2.17), only the system libraries every Linux has, stripped (its
  debug info split off beside the FMU in target/). The ELF reader is this file's own.
- binaries/win64: a PE32+ x86-64 DLL importing only Windows' own DLLs (no MinGW or MSVC
  runtime to ship).
- binaries/darwin64: a universal Mach-O dylib with an x86_64 and an arm64 slice, each loading
  only libSystem, named @rpath/<modelIdentifier>.dylib, the arm64 slice signed (Apple Silicon
  maps no unsigned code).
- every binary: exactly the 34 fmi2 functions exported, at most 1 MiB compressed.
The win64 and darwin64 checks are in the deep tier, which builds those binaries.
PE and Mach-O are read with LIEF, not with the `object` crate that packaging checks them with,
so neither check rests on the other's reader.
"""

import os
import pathlib
import re
import struct
import subprocess
import sys
import zipfile

import lief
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
# Size budgets of the archives, bytes (docs/fmi.md: what they were and are), and of each binary
# in them, compressed.
BUDGET = {"GantryCrane": 3_000_000, "CraneDriveController": 1_300_000,
          "CraneDriveTrain": 1_300_000}
# darwin64 holds two slices (x86_64 0.58 MB, arm64 0.51 MB compressed on 2026-12-23): over the 1 MiB of the
# others, measured and said in docs/fmi.md (1 205 826 bytes with issue 23's operating events,
# which took it past the 1 200 000 it was held to).
BINARY_BUDGET = {"linux64": 1 << 20, "win64": 1 << 20, "darwin64": 1_300_000}
FMI2_FUNCTIONS = 34
PLATFORMS = {"linux64": ".so", "win64": ".dll", "darwin64": ".dylib"}
# The DLLs a win64 binary may import (docs/fmi.md says what each is for): Windows' own.
WINDOWS_DLLS = {"kernel32.dll", "ntdll.dll", "ws2_32.dll", "userenv.dll", "bcryptprimitives.dll",
                "api-ms-win-core-synch-l1-2-0.dll"}
UCRT = "api-ms-win-crt-"
LIBSYSTEM = "/usr/lib/libSystem.B.dylib"
# The oldest macOS each slice declares it runs on (rustc's defaults for the two targets).
MACOS_MIN = {"X86_64": [10, 12, 0], "ARM64": [11, 0, 0]}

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


def win64_problems(identifier, data):
    """What keeps `data` from being a win64 FMU binary loadable on a bare Windows 10."""
    pe = lief.PE.parse(data)
    if pe is None or pe.format != lief.Binary.FORMATS.PE:
        return [f"{identifier}.dll is not a PE file"]
    problems = []
    if pe.header.machine != lief.PE.Header.MACHINE_TYPES.AMD64 \
            or pe.optional_header.magic != lief.PE.PE_TYPE.PE32_PLUS:
        problems.append(f"{identifier}.dll is not a PE32+ x86-64 file")
    if not pe.header.has_characteristic(lief.PE.Header.CHARACTERISTICS.DLL):
        problems.append(f"{identifier}.dll is not a DLL")
    exported = {e.name for e in pe.get_export().entries} if pe.has_exports else set()
    problems += export_problems(f"{identifier}.dll", exported)
    foreign = sorted(i.name for i in pe.imports
                     if i.name.lower() not in WINDOWS_DLLS and not i.name.lower().startswith(UCRT))
    if foreign:
        problems.append(f"{identifier}.dll imports {', '.join(foreign)}, not part of Windows")
    return problems


def darwin64_problems(identifier, data):
    """What keeps `data` from being a darwin64 FMU binary for Intel and Apple Silicon Macs."""
    fat = lief.MachO.parse(data)
    if fat is None:
        return [f"{identifier}.dylib is not a Mach-O file"]
    if fat.size != 2 or data[:4] != b"\xca\xfe\xba\xbe":
        return [f"{identifier}.dylib is not a universal file of two slices"]
    problems, cpus = [], set()
    for i in range(fat.size):
        b = fat.at(i)
        cpu = b.header.cpu_type.name
        cpus.add(cpu)
        what = f"{identifier}.dylib ({cpu})"
        if b.header.file_type != lief.MachO.Header.FILE_TYPE.DYLIB:
            problems.append(f"{what} is not a dylib")
        exported = {e.name.removeprefix("_") for e in b.exported_functions}
        problems += export_problems(what, exported)
        ids = [l.name for l in b.libraries if l.command.name == "ID_DYLIB"]
        if ids != [f"@rpath/{identifier}.dylib"]:
            problems.append(f"{what} is named {ids}, not @rpath/{identifier}.dylib")
        loaded = [l.name for l in b.libraries if l.command.name != "ID_DYLIB"]
        if loaded != [LIBSYSTEM]:
            problems.append(f"{what} loads {loaded}, not {LIBSYSTEM} alone")
        minimum = (b.build_version.minos if b.has_build_version
                   else b.version_min.version if b.has_version_min else None)
        if minimum != MACOS_MIN.get(cpu):
            problems.append(f"{what} declares macOS {minimum}, not {MACOS_MIN.get(cpu)}")
        if cpu == "ARM64" and not b.has_code_signature:
            problems.append(f"{what} is not signed: Apple Silicon refuses unsigned code")
    if cpus != set(MACOS_MIN):
        problems.append(f"{identifier}.dylib holds {sorted(cpus)}, not x86_64 and arm64")
    return problems


def export_problems(what, exported):
    fmi2 = {n for n in exported if n.startswith("fmi2")}
    problems = []
    if len(fmi2) != FMI2_FUNCTIONS:
        problems.append(f"{what} exports {len(fmi2)} of the {FMI2_FUNCTIONS} fmi2 functions")
    others = sorted(exported - fmi2)
    if others:
        problems.append(f"{what} exports {len(others)} symbols besides the fmi2 functions, "
                        f"such as {others[:3]}")
    return problems


def archive_problems(path, identifier):
    """Every platform's binary present, within its compressed budget and passing its checks
    (linux64's own are the tests below)."""
    problems = []
    with zipfile.ZipFile(path) as z:
        for platform, suffix in PLATFORMS.items():
            name = f"binaries/{platform}/{identifier}{suffix}"
            try:
                info = z.getinfo(name)
            except KeyError:
                problems.append(f"{path.name}: no {name}")
                continue
            if info.compress_size > BINARY_BUDGET[platform]:
                problems.append(f"{name} takes {info.compress_size} bytes compressed, over "
                                f"{BINARY_BUDGET[platform]}")
            check = {"win64": win64_problems, "darwin64": darwin64_problems}.get(platform)
            if check:
                problems += check(identifier, z.read(name))
    return problems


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


# The win64 and darwin64 binaries are built in the deep tier (scripts/test builds linux64 only).
@pytest.mark.deep
def test_every_archive_holds_binaries_for_linux_windows_and_macos(fmu):
    for path, identifier in archives(fmu):
        assert archive_problems(path, identifier) == []


def rewritten(path, out, replace):
    """A copy of the archive at `path` with {member: bytes} replaced."""
    with zipfile.ZipFile(path) as a, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as b:
        for item in a.infolist():
            b.writestr(item, replace.get(item.filename, a.read(item)))
    return out


@pytest.mark.deep
def test_the_checker_refuses_wrong_binaries(fmu, tmp_path):
    """The checks can fail: each wrong archive a release could plausibly hold is refused,
    naming what is wrong."""
    crane = pathlib.Path(fmu)
    with zipfile.ZipFile(crane) as z:
        dll = z.read("binaries/win64/GantryCrane.dll")
        so = z.read("binaries/linux64/GantryCrane.so")
        fat = lief.MachO.parse(z.read("binaries/darwin64/GantryCrane.dylib"))
        controller_dll = zipfile.ZipFile(crane.with_name("CraneDriveController.fmu")).read(
            "binaries/win64/CraneDriveController.dll")
    thin = tmp_path / "thin.dylib"
    fat.at(1).write(str(thin))
    incompressible = os.urandom(BINARY_BUDGET["win64"] + 1)
    cases = {
        "the Linux binary in win64": ({"binaries/win64/GantryCrane.dll": so},
                                      "GantryCrane.dll is not a PE file"),
        "one architecture in darwin64": ({"binaries/darwin64/GantryCrane.dylib":
                                          thin.read_bytes()}, "not a universal file"),
        "a binary over its budget": ({"binaries/win64/GantryCrane.dll": incompressible},
                                     "over 1048576"),
    }
    # Stand-ins built by the pinned zig: one exports a Rust internal besides the 34, one needs
    # MSVC's C runtime, which a bare Windows lacks.
    functions = fmi2_names()
    extra = stub_library(tmp_path, "x86_64-windows-gnu", "dll", "",
                         functions + ["rust_begin_unwind"], name="extra")
    stub_library(tmp_path, "x86_64-windows-gnu", "dll", "", ["memmove_stub"],
                 name="vcruntime140")
    # zig writes a DLL's import library beside it, named after its source file.
    needs_runtime = stub_library(tmp_path, "x86_64-windows-gnu", "dll", "", functions,
                                 name="needs-runtime",
                                 calls=("memmove_stub", tmp_path / "vcruntime140-dll.lib"))
    cases["an export list that did not reach the linker"] = (
        {"binaries/win64/GantryCrane.dll": extra.read_bytes()},
        "exports 1 symbols besides the fmi2 functions, such as ['rust_begin_unwind']")
    cases["MSVC's runtime DLL"] = ({"binaries/win64/GantryCrane.dll": needs_runtime.read_bytes()},
                                   "imports vcruntime140.dll, not part of Windows")
    for case, (replace, expected) in cases.items():
        problems = archive_problems(rewritten(crane, tmp_path / "wrong.fmu", replace),
                                    "GantryCrane")
        assert any(expected in p for p in problems), (case, problems)
    # Another FMU's DLL exports the same 34 names: refused only by packaging's guid check;
    # here it passes, which shows the exports check reads the names, not the file's size.
    assert win64_problems("CraneDriveController", controller_dll) == []
    assert win64_problems("GantryCrane", dll) == []


# Binaries built elsewhere (a release assembled from CI runs on other systems): stand-ins with
# the same exports, cross-compiled here with the pinned zig of .venv (scripts/python-env).
def stub_library(tmp, target, suffix, guid, functions, name="stub", calls=None):
    """A shared library exporting `functions` (and the guid, if given); `calls`: (a function,
    the import library of the DLL that has it), called from the first function."""
    source = tmp / f"{name}-{suffix}.c"
    export = '__attribute__((visibility("default")))' if "windows" not in target \
        else "__declspec(dllexport)"
    body = ""
    if calls:
        source.write_text(f"void {calls[0]}(void);\n")
        body = f"{calls[0]}();"
    text = source.read_text() if calls else ""
    text += "".join(f"{export} void {f}(void) {{ {body if i == 0 else ''} }}\n"
                    for i, f in enumerate(functions))
    if guid:
        text += f'{export} const char guid[] = "{guid}";\n'
    source.write_text(text)
    out = tmp / f"{name}.{suffix}"
    extra = [str(calls[1])] if calls else []
    subprocess.run([sys.executable, "-m", "ziglang", "cc", "-target", target, "-shared", "-O1",
                    "-o", str(out), str(source), *extra], check=True, cwd=tmp)
    return out


def fmi2_names():
    text = (ROOT / "fmi2" / "src" / "lib.rs").read_text()
    names = re.findall(r'"(fmi2\w+)"', text.split("pub const FUNCTIONS")[1].split("];")[0])
    assert len(names) == FMI2_FUNCTIONS
    return names


def package(out, *args):
    args = [a for b in args for a in (("--binary", b) if "=" in b else (b,))]
    return subprocess.run(["cargo", "run", "-q", "-p", "packaging", "--",
                           "--out", str(out), *args], cwd=ROOT, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)


@pytest.fixture(scope="module")
def fmi2_functions():
    return fmi2_names()


# In the deep tier (scripts/test-deep): packaging runs four more times.
@pytest.mark.deep
def test_binaries_built_elsewhere_are_checked_and_added(fmu, tmp_path):
    """`--binary ID:PLATFORM=FILE` puts a binary built elsewhere (say by MSVC) in place of the
    one built here, after the same checks; here the archive's own binaries stand in for it."""
    if os.environ.get("GANTRY_CRANE_FMU"):
        pytest.skip("packages the sources' own build; GANTRY_CRANE_FMU names another")
    crane = pathlib.Path(fmu)
    files = {}
    with zipfile.ZipFile(crane) as z:
        for platform, suffix in PLATFORMS.items():
            files[platform] = tmp_path / f"GantryCrane{suffix}"
            files[platform].write_bytes(z.read(f"binaries/{platform}/GantryCrane{suffix}"))
    with zipfile.ZipFile(crane.with_name("CraneDriveController.fmu")) as z:
        other = tmp_path / "CraneDriveController.dll"
        other.write_bytes(z.read("binaries/win64/CraneDriveController.dll"))
    out = tmp_path / "release"
    done = package(out, f"GantryCrane:win64={files['win64']}", "--platforms", "linux64")
    assert done.returncode == 0, done.stderr
    with zipfile.ZipFile(out / "GantryCrane.fmu") as z:
        assert z.read("binaries/win64/GantryCrane.dll") == files["win64"].read_bytes()
        assert sorted(n for n in z.namelist() if n.startswith("binaries/")) == [
            "binaries/linux64/GantryCrane.so", "binaries/win64/GantryCrane.dll"]
    with zipfile.ZipFile(out / "CraneDriveController.fmu") as z:
        assert not [n for n in z.namelist() if "win64" in n or "darwin64" in n]

    # Refused, with the reason: another build's guid, the wrong format, one architecture.
    done = package(out, f"GantryCrane:win64={other}", "--platforms", "linux64")
    assert done.returncode != 0 and "does not contain guid" in done.stderr, done.stderr
    done = package(out, f"GantryCrane:win64={files['linux64']}", "--platforms", "linux64")
    assert done.returncode != 0 and "cannot go into binaries/win64" in done.stderr, done.stderr
    thin = tmp_path / "thin.dylib"
    lief.MachO.parse(files["darwin64"].read_bytes()).at(1).write(str(thin))
    done = package(out, f"GantryCrane:darwin64={thin}", "--platforms", "linux64")
    assert done.returncode != 0 and "an x86_64 and an arm64 slice" in done.stderr, done.stderr
