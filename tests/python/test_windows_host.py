"""Both archives of every model run by one host program on three platforms and compared bit for
bit: the FMI 2.0 archive (dist/<id>.fmu: win64, linux64) and the FMI 3.0 archive
(dist/fmi3/<id>.fmu: x86_64-windows, x86_64-linux, aarch64-linux). The Windows binaries run under a
Windows host under wine, the aarch64 one under an aarch64 host under qemu-aarch64, each compared
with the x86_64 Linux binary of the same archive run by the same host program built for Linux;
and each FMI 3.0 run prints the numbers of the FMI 2.0 run of the same model on the same
platform, so that one model gives the same outputs to the bit through either standard on any
platform.

The host is tests/fmu_host (Rust, std only): LoadLibraryW/GetProcAddress on Windows, dlopen/dlsym on
Linux; it reads the standard from the archive's modelDescription.xml. It instantiates
(co-simulation) with the archive's GUID / instantiation token and its resources (FMI 2.0: a
`file:///C:/fmu%20host/<id>/resources` URI, the archive unpacked into the wine prefix's C: drive
under a folder with a space; FMI 3.0: the path `C:\\fmu host\\fmi3\\<id>\\resources\\`), sets a
parameter and an input, steps through the default experiment, prints every output at eleven times
(an FMI 3.0 array element by element under its elements' FMI 2.0 names), saves, serializes,
restores the FMU state and checks the rerun ends bit-identical, and checks that a wrong token, a
resource location naming no folder and a NaN input are refused with a message, and (FMI 3.0) that
every fmi3DoStep answers lastSuccessfulTime = the step's end and earlyReturn false. See
tests/fmu_host/src/main.rs.

Bit for bit: every transcendental function of the models comes from one pure-Rust math library
(src/numerics/math.rs, the `libm` crate), not from the platform's C library (glibc, mingw-w64),
and the rest is IEEE 754 arithmetic, so the three platforms print the same shortest round-trip
decimals for every output, the integrators' work counters included. With the platforms' own
libraries this test fails for three models: win64 differed from linux64 in 392 of cplane's 506
printed outputs, by up to 1.6e-8 of the unit's scale (the largest magnitude of any output of the
same unit in the run), catamaran by 1.4e-13 and flying_yacht by 2.0e-13, and aarch64's glibc from
x86_64's by 8.1e-9 in cplane, since the libraries round sin, exp and atan2 differently in the last
bit and the error-controlled integrators take different step-size decisions from it
(docs/platforms.md).

aarch64: FMI 2.0 names no aarch64 platform, so the FMI 2.0 archives carry none and the aarch64 host
runs the FMI 3.0 archive alone, through the fmi3 functions, from its own
`binaries/aarch64-linux/<id>.so`. Five runs per model: qemu (some 40 times slower than native)
runs while the two native and the two wine runs follow one another.

Wine 8 (Debian 12) lacks bcryptprimitives.dll, which Rust's standard library imports
(ProcessPrng, Windows 10 and later): tests/fmu_host/bcryptprimitives/ builds a test-only stand-in
that sits beside fmu_host.exe, never inside an FMU.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from fmpy import read_model_description

REPO = Path(__file__).resolve().parents[2]
TARGET = REPO / os.environ.get("CARGO_TARGET_DIR", "target")  # an absolute CARGO_TARGET_DIR replaces REPO
WIN_TARGET = "x86_64-pc-windows-gnu"
# The same flags fmu-build uses for the FMU's DLL (fmu-build/src/main.rs).
WIN_RUSTFLAGS = "-C target-feature=+crt-static -C link-arg=-Wl,--no-insert-timestamp"
WINEPREFIX = TARGET / "wine"
WIN_FOLDER = "fmu host"  # under C:\, with a space: the URI must be percent-encoded and decoded
ARM_TARGET = "aarch64-unknown-linux-gnu"
ARM_LINKER = "aarch64-linux-gnu-gcc"  # Debian's gcc-aarch64-linux-gnu
ARM_SYSROOT = "/usr/aarch64-linux-gnu"  # its glibc and loader, for qemu-aarch64 -L
# The platform folders, in each standard's names: the first of each is the reference.
FMI2_PLATFORMS = ("linux64", "win64")  # FMI 2.0 names no aarch64 platform
FMI3_PLATFORMS = ("x86_64-linux", "x86_64-windows", "aarch64-linux")
SAME_PLATFORM = {"x86_64-linux": "linux64", "x86_64-windows": "win64"}  # FMI 3.0's name: FMI 2.0's

LINUX64_ONLY = os.environ.get("FMU_BUILD_LINUX64_ONLY", "") not in ("", "0")
pytestmark = pytest.mark.skipif(LINUX64_ONLY, reason="FMU_BUILD_LINUX64_ONLY: archives hold linux64 only")

TIMINGS: dict[tuple[str, str], float] = {}  # wall-clock time per (FMU, platform) (s)


def wine_binary() -> str:
    for candidate in (shutil.which("wine64"), "/usr/lib/wine/wine64", shutil.which("wine")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    pytest.fail("wine64 not found: run `bash tests/setup_cross.sh --wine` (installs Debian's wine64)", pytrace=False)


def wine_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["WINEPREFIX"] = str(WINEPREFIX)
    env["WINEDEBUG"] = "-all"
    env["WINEDLLOVERRIDES"] = "mscoree,mshtml="  # no Mono or Gecko installer at the first start
    return env


def required(tool: str) -> str:
    found = shutil.which(tool)
    if found is None:
        pytest.fail(f"{tool} not found: run `bash tests/setup_cross.sh --wine`", pytrace=False)
    return found


@dataclass
class Hosts:
    linux: Path
    windows: Path
    wine: str
    arm: Path  # the aarch64 host program
    qemu: str


@pytest.fixture(scope="session")
def hosts() -> Hosts:
    gcc = required("x86_64-w64-mingw32-gcc")
    wine = wine_binary()
    arm_linker = required(ARM_LINKER)
    qemu = required("qemu-aarch64")
    cargo = os.environ.get("CARGO", "cargo")
    subprocess.run([cargo, "build", "--release", "-q", "-p", "fmu_host"], cwd=REPO, check=True)
    env = dict(os.environ)
    env["CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS"] = WIN_RUSTFLAGS
    env["CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER"] = gcc
    env["CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER"] = arm_linker
    subprocess.run(
        [cargo, "build", "--release", "-q", "-p", "fmu_host", "--target", WIN_TARGET], cwd=REPO, check=True, env=env
    )
    # The aarch64 host, which runs the FMI 3.0 archives.
    subprocess.run(
        [cargo, "build", "--release", "-q", "-p", "fmu_host", "--target", ARM_TARGET], cwd=REPO, check=True, env=env
    )
    folder = TARGET / "fmu_host_win64"
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy2(TARGET / WIN_TARGET / "release" / "fmu_host.exe", folder / "fmu_host.exe")
    stand_in = REPO / "tests" / "fmu_host" / "bcryptprimitives" / "bcryptprimitives.c"
    subprocess.run(
        [gcc, "-shared", "-O2", "-o", str(folder / "bcryptprimitives.dll"), str(stand_in), "-ladvapi32"], check=True
    )
    if not (WINEPREFIX / "system.reg").exists():
        start = time.monotonic()
        subprocess.run([wine, "wineboot", "-i"], env=wine_env(), check=True, capture_output=True, timeout=300)
        out = REPO / "out" / "tests"
        out.mkdir(parents=True, exist_ok=True)
        (out / "wineboot.txt").write_text(f"wineboot -i (a new wine prefix) {time.monotonic() - start:.1f} s\n")
    return Hosts(TARGET / "release" / "fmu_host", folder / "fmu_host.exe", wine,
                 TARGET / ARM_TARGET / "release" / "fmu_host", qemu)


def fmi3_archive(fmu: Path, identifier: str) -> Path:
    """`fmu`'s FMI 3.0 sibling (dist/fmi3/<id>.fmu), checked to hold the binaries of three platforms."""
    fmi3 = fmu.parent / "fmi3" / fmu.name
    if not fmi3.is_file():
        pytest.fail(f"{fmi3} is missing: run `cargo run --release -p fmu-build`", pytrace=False)
    with zipfile.ZipFile(fmi3) as z:
        names = set(z.namelist())
    for platform in FMI3_PLATFORMS:
        binary = f"binaries/{platform}/{identifier}.{'dll' if 'windows' in platform else 'so'}"
        if binary not in names:
            pytest.fail(f"{fmi3} has no {binary}: a linux64-only build? rerun `cargo run --release -p fmu-build`",
                        pytrace=False)
    return fmi3


@dataclass
class Run:
    """What the host printed: facts by kind, outputs by (time, name)."""

    code: int
    lines: list[str]
    outputs: dict[tuple[str, str], str] = field(default_factory=dict)
    checks: dict[str, str] = field(default_factory=dict)

    @staticmethod
    def parse(code: int, text: str) -> "Run":
        run = Run(code, [line.rstrip("\r") for line in text.splitlines()])
        for line in run.lines:
            if line.startswith("out "):
                _, t, name, value = line.split(" ", 3)
                run.outputs[(t, name)] = value
            elif line.startswith("check "):
                # "check <what> <outcome words>: <message>": the outcome is compared, the message
                # (which names platform paths and OS errors) only required.
                head, _, message = line.partition(": ")
                words = head.split(" ")
                run.checks[words[1]] = " ".join(words[2:])
                if "refused" in head:
                    assert message.strip(), f"refusal without a message: {line}"
        return run

    def failures(self) -> list[str]:
        return [line for line in self.lines if line.startswith("FAIL")]


def start_host(command: list[str], env: dict[str, str] | None = None) -> subprocess.Popen:
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def finish_host(p: subprocess.Popen) -> Run:
    stdout, stderr = p.communicate(timeout=600)
    return Run.parse(p.returncode, stdout + ("\n" + stderr if p.returncode else ""))


def run_host(command: list[str], env: dict[str, str] | None = None) -> Run:
    return finish_host(start_host(command, env))


def unpack(fmu: Path, folder: Path) -> Path:
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(folder)
    return folder


def units(fmu: Path) -> dict[str, str]:
    md = read_model_description(str(fmu))
    return {v.name: (v.unit or v.type) for v in md.modelVariables if v.causality == "output"}


def differences(linux: Run, other: Run, name: str, unit_of: dict[str, str],
                reference: str = "linux64") -> tuple[list[str], float]:
    """Every output of `other` that is not the reference run's to the bit (the host prints shortest
    round-trip decimals, so equal text is equal bits), and the largest difference relative to the
    largest magnitude of any output of the same unit in the run (the scale an engineer reads it
    against)."""
    problems = []
    if set(linux.outputs) != set(other.outputs):
        problems.append(f"different output points: {sorted(set(linux.outputs) ^ set(other.outputs))[:5]}")
    scale: dict[str, float] = {}
    for (t, var), value in linux.outputs.items():
        try:
            scale[unit_of[var]] = max(scale.get(unit_of[var], 0.0), abs(float(value)))
        except ValueError:
            pass
    worst = 0.0
    for key, a in linux.outputs.items():
        b = other.outputs.get(key)
        if b is None or a == b:
            continue
        try:
            x, y = float(a), float(b)
        except ValueError:  # Boolean, String
            problems.append(f"t = {key[0]} {key[1]}: {a} on {reference}, {b} on {name}")
            continue
        rel = abs(x - y) / (scale[unit_of[key[1]]] or 1.0)
        worst = max(worst, rel)
        problems.append(f"t = {key[0]} {key[1]}: {a} on {reference}, {b} on {name} "
                        f"({rel:.2e} of the {unit_of[key[1]]} scale)")
    return problems, worst


RUNS: dict[Path, dict[str, Run]] = {}


def runs_of(hosts: Hosts, fmu: Path, tmp_path: Path) -> dict[str, Run]:
    """The host's runs of both archives of `fmu` (once per session), by platform folder: the FMI
    2.0 archive on linux64 and under wine, the FMI 3.0 one on x86_64-linux, under wine and under
    qemu-aarch64; the printouts and the times go to out/tests/."""
    if fmu in RUNS:
        return RUNS[fmu]
    identifier = read_model_description(str(fmu)).coSimulation.modelIdentifier
    fmi3 = fmi3_archive(fmu, identifier)
    # qemu (some 40 times slower than native) runs while the others start and run: wall time, not CPU.
    start = time.monotonic()
    arm = start_host([hosts.qemu, "-L", ARM_SYSROOT, str(hosts.arm), str(unpack(fmi3, tmp_path / "aarch64" / fmu.stem))])
    result = {}
    for name, archive, folder in (("linux64", fmu, "linux"), ("x86_64-linux", fmi3, "linux3")):
        native_start = time.monotonic()
        result[name] = run_host([str(hosts.linux), str(unpack(archive, tmp_path / folder / fmu.stem))])
        TIMINGS[(fmu.stem, name)] = time.monotonic() - native_start
    for name, archive, folder in (("win64", fmu, fmu.stem), ("x86_64-windows", fmi3, f"fmi3\\{fmu.stem}")):
        unpack(archive, WINEPREFIX / "drive_c" / WIN_FOLDER / folder.replace("\\", "/"))
        wine_start = time.monotonic()
        result[name] = run_host([hosts.wine, str(hosts.windows), f"C:\\{WIN_FOLDER}\\{folder}"], env=wine_env())
        TIMINGS[(fmu.stem, name)] = time.monotonic() - wine_start
    result["aarch64-linux"] = finish_host(arm)
    TIMINGS[(fmu.stem, "aarch64-linux")] = time.monotonic() - start
    out = REPO / "out" / "tests"
    out.mkdir(parents=True, exist_ok=True)
    for name, run in result.items():
        (out / f"host_{fmu.stem}_{name}.txt").write_text("\n".join(run.lines) + "\n")
    RUNS[fmu] = result
    return result


@pytest.fixture
def runs(hosts: Hosts, fmu: Path, tmp_path: Path) -> dict[str, Run]:
    return runs_of(hosts, fmu, tmp_path)


def assert_ran(run: Run, name: str) -> None:
    assert run.code == 0 and not run.failures(), f"{name}: " + "\n".join(run.failures() or run.lines[-20:])
    assert f"platform {name}" in run.lines, run.lines[:3]
    assert "state restored: the second half ends bit-identical" in run.lines
    assert "freed" in run.lines
    assert len(run.outputs) > 0


def lines_of(run: Run, kind: str) -> list[str]:
    return [line for line in run.lines if line.startswith(kind + " ")]


def agreement(runs: dict[str, Run], platforms: tuple[str, ...], fmu: Path) -> tuple[list[str], list[str]]:
    """Every platform's run of one archive against the first platform's: the checks' outcomes and the
    values set equal, each output to the bit. The problems found, and a line per platform."""
    reference = runs[platforms[0]]
    unit_of = units(fmu)
    report, problems = [], []
    for name in platforms[1:]:
        other = runs[name]
        # Refusals: the same answer on every platform, each an error with a message (Run.parse).
        assert other.checks == reference.checks, name
        assert lines_of(other, "set") == lines_of(reference, "set"), name
        found, worst = differences(reference, other, name, unit_of, platforms[0])
        problems += found
        report.append(f"{name}: {len(other.outputs) - len(found)} of {len(reference.outputs)} outputs bit-identical "
                      f"with {platforms[0]}'s, largest difference {worst:.3e} of the unit's scale, "
                      f"{TIMINGS[(fmu.stem, name)]:.2f} s (the {platforms[0]} run {TIMINGS[(fmu.stem, platforms[0])]:.2f} s)")
    return problems, report


def test_the_host_runs_both_archives_under_wine_and_qemu_as_on_linux_to_the_bit(runs, fmu: Path):
    for name in FMI2_PLATFORMS + FMI3_PLATFORMS:
        assert_ran(runs[name], name)
    assert lines_of(runs["win64"], "resources") == [f"resources file:///C:/fmu%20host/{fmu.stem}/resources"]
    assert lines_of(runs["x86_64-windows"], "resources") == [f"resources C:\\fmu host\\fmi3\\{fmu.stem}\\resources\\"]
    assert lines_of(runs["aarch64-linux"], "loaded")[0].endswith("with all 75 fmi3 functions")
    assert runs["win64"].checks["wrong_guid"] == "refused"
    assert runs["x86_64-windows"].checks["wrong_token"] == "refused"
    for name in ("win64", "x86_64-windows"):
        assert runs[name].checks.get("nan_input", "refused") in ("refused", "")  # "": the model has no Real input
    problems, report = agreement(runs, FMI2_PLATFORMS, fmu)
    found, more = agreement(runs, FMI3_PLATFORMS, fmu)
    (REPO / "out" / "tests" / f"host_{fmu.stem}_agreement.txt").write_text("\n".join(report + more) + "\n")
    assert problems + found == [], "\n".join((problems + found)[:10])


def test_the_fmi3_archive_prints_the_fmi2_archives_numbers_on_each_platform(runs, fmu: Path):
    unit_of = units(fmu)
    for fmi3, fmi2 in SAME_PLATFORM.items():
        a, b = runs[fmi2], runs[fmi3]
        assert_ran(b, fmi3)
        # The same parameter and input set to the same values (an array's element under its FMI
        # 2.0 name), every output at every time equal to the bit, in the same order.
        assert lines_of(b, "set") == lines_of(a, "set"), fmi3
        problems, _ = differences(a, b, fmi3, unit_of, fmi2)
        assert problems == [], "\n".join(problems[:10])
        assert lines_of(b, "out") == lines_of(a, "out"), fmi3
        # The same refusals (the token's check is named for the standard; FMI 3.0 takes a path,
        # not a URI, so not_a_file_uri is FMI 2.0's alone), and the same number of steps, every
        # FMI 3.0 one answering as a completed step.
        same = {k: v for k, v in a.checks.items() if k not in ("wrong_guid", "not_a_file_uri", "steps")}
        assert {k: v for k, v in b.checks.items() if k not in ("wrong_token", "steps")} == same, fmi3
        assert (a.checks["wrong_guid"], b.checks["wrong_token"]) == ("refused", "refused")
        steps = a.checks["steps"].split(" ")[0]
        assert b.checks["steps"] == (f"{steps} answered fmi3OK, lastSuccessfulTime the step's end, earlyReturn, "
                                     "eventHandlingNeeded and terminateSimulation false"), b.checks["steps"]


def test_a_model_that_reads_its_resources_at_instantiation_is_refused_without_them(hosts: Hosts, fmu_paths, tmp_path):
    # cplane reads its tables at instantiation; ocean only for current_profile = 3. At least one
    # FMU must show the refusal under wine in each standard, or the resource checks above test
    # nothing. The runs are the ones the tests above made (or made here, once).
    outcomes = {}
    for fmu in fmu_paths:
        with zipfile.ZipFile(fmu) as z:
            if not any(n.startswith("resources/") for n in z.namelist()):
                continue
        runs = runs_of(hosts, fmu, tmp_path)
        outcomes[fmu.stem] = (runs["win64"].checks.get("missing_resources"),
                              runs["x86_64-windows"].checks.get("missing_resources"))
    for standard in (0, 1):
        assert "refused at instantiation" in [o[standard] for o in outcomes.values()], outcomes


def test_the_comparison_rejects_an_output_one_ulp_off(runs, fmu: Path):
    linux = runs["linux64"]
    unit_of = units(fmu)
    reals = [(k, v) for k, v in linux.outputs.items() if v not in ("true", "false") and not v.startswith('"')]
    assert reals, "no Real output to perturb"
    key, value = max(reals, key=lambda kv: abs(float(kv[1])))
    perturbed = Run(linux.code, linux.lines, dict(linux.outputs), linux.checks)
    perturbed.outputs[key] = repr(math.nextafter(float(value), math.inf))
    problems, worst = differences(linux, perturbed, "perturbed", unit_of)
    assert len(problems) == 1 and key[1] in problems[0] and 0 < worst < 1e-15, problems
    missing = Run(linux.code, linux.lines, dict(linux.outputs), linux.checks)
    del missing.outputs[key]
    assert differences(linux, missing, "missing", unit_of)[0]
