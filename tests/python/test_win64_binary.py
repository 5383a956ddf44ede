"""The win64 binary in every archive: present beside the linux64 one, importing only DLLs that
Windows ships (the C runtime is linked statically), exporting every fmi2 function by its plain name.

Read with mingw's objdump (`x86_64-w64-mingw32-objdump -p`). Each check is also run on a DLL made
here that it must reject, so that a check that cannot fail does not pass for one.
With FMU_BUILD_LINUX64_ONLY set (a linux64-only build, for quick work) these tests are skipped.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from fmi_helpers import fmi3_function_names
from test_fmi_misuse import ALL_FMI2_FUNCTIONS

OBJDUMP = "x86_64-w64-mingw32-objdump"
MINGW_GCC = "x86_64-w64-mingw32-gcc"

# DLLs in the System32 folder of every Windows 10 and later (api-ms-win-* are API-set names the
# loader resolves to them). Anything else would have to be shipped beside the FMU.
SYSTEM_DLLS = {
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
}

LINUX64_ONLY = os.environ.get("FMU_BUILD_LINUX64_ONLY", "") not in ("", "0")
pytestmark = pytest.mark.skipif(LINUX64_ONLY, reason="FMU_BUILD_LINUX64_ONLY: archives hold linux64 only")


def require_tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} not found: run `bash tests/setup_cross.sh` (installs gcc-mingw-w64-x86-64)", pytrace=False)
    return path


def objdump(dll: Path) -> str:
    return subprocess.run([require_tool(OBJDUMP), "-p", str(dll)], check=True, capture_output=True, text=True).stdout


def pe_imports(dll: Path) -> list[str]:
    """The DLLs a PE file imports, as its import table names them."""
    return [line.split(":", 1)[1].strip() for line in objdump(dll).splitlines() if line.strip().startswith("DLL Name:")]


def pe_exports(dll: Path) -> list[str]:
    """The names in a PE file's export name table."""
    names, inside = [], False
    for line in objdump(dll).splitlines():
        if line.startswith("[Ordinal/Name Pointer] Table"):
            inside = True
        elif inside and line.strip().startswith("["):
            names.append(line.split("]", 1)[1].strip())
        elif inside:
            break
    return names


def non_system_imports(dll: Path) -> list[str]:
    return [name for name in pe_imports(dll) if name.lower() not in SYSTEM_DLLS]


def missing_fmi2_exports(dll: Path) -> list[str]:
    exported = set(pe_exports(dll))
    return [f for f in ALL_FMI2_FUNCTIONS if f not in exported]


def win64_dll(fmu: Path, tmp_path: Path) -> Path:
    identifier = fmu.stem
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        assert f"binaries/win64/{identifier}.dll" in names, f"{fmu.name} holds no win64 binary: {sorted(names)}"
        out = tmp_path / f"{identifier}.dll"
        out.write_bytes(z.read(f"binaries/win64/{identifier}.dll"))
    return out


def test_every_archive_holds_both_binaries(fmu: Path):
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
    for required in (f"binaries/linux64/{fmu.stem}.so", f"binaries/win64/{fmu.stem}.dll"):
        assert required in names, f"{required} missing from {fmu.name}: {sorted(names)}"


def test_win64_binary_imports_only_what_windows_ships(fmu: Path, tmp_path: Path):
    dll = win64_dll(fmu, tmp_path)
    imports = pe_imports(dll)
    assert "KERNEL32.dll" in imports, f"no import table read from {dll.name}: {imports}"
    assert non_system_imports(dll) == [], f"{dll.name} imports {imports}"


def test_win64_binary_exports_every_fmi2_and_fmi3_function_by_its_plain_name(fmu: Path, tmp_path: Path):
    # One library serves both standards: the FMI 2.0 and the FMI 3.0 archive carry the same DLL.
    dll = win64_dll(fmu, tmp_path)
    exports = pe_exports(dll)
    assert sorted(exports) == sorted(ALL_FMI2_FUNCTIONS + fmi3_function_names()), f"{dll.name} exports {exports}"


def pe_timestamp(dll: Path) -> int:
    """TimeDateStamp of the PE file header (e_lfanew at 0x3c; "PE\\0\\0", machine, sections, stamp)."""
    data = dll.read_bytes()
    pe = int.from_bytes(data[0x3C:0x40], "little")
    assert data[pe : pe + 4] == b"PE\0\0", "not a PE file"
    return int.from_bytes(data[pe + 8 : pe + 12], "little")


def test_win64_binary_has_no_link_timestamp(fmu: Path, tmp_path: Path):
    # The linker writes the link time into the PE header unless told not to (--no-insert-timestamp):
    # the one difference between two builds of the same sources, which would break reproducibility.
    assert pe_timestamp(win64_dll(fmu, tmp_path)) == 0


def test_the_checks_reject_a_dll_with_a_foreign_import_and_missing_exports(tmp_path: Path):
    # helper.dll is not a Windows DLL; user.dll imports it and exports one fmi2 function.
    gcc = require_tool(MINGW_GCC)
    (tmp_path / "helper.c").write_text("__declspec(dllexport) int helper(void) { return 1; }\n")
    (tmp_path / "user.c").write_text(
        "__declspec(dllimport) int helper(void);\n"
        "__declspec(dllexport) int fmi2DoStep(void) { return helper(); }\n"
    )
    subprocess.run([gcc, "-shared", "-o", "helper.dll", "helper.c"], cwd=tmp_path, check=True)
    subprocess.run([gcc, "-shared", "-o", "user.dll", "user.c", "helper.dll"], cwd=tmp_path, check=True)
    user = tmp_path / "user.dll"
    assert non_system_imports(user) == ["helper.dll"], pe_imports(user)
    missing = missing_fmi2_exports(user)
    assert "fmi2DoStep" not in missing and "fmi2Instantiate" in missing
    assert len(missing) == len(ALL_FMI2_FUNCTIONS) - 1
    # mingw's ld stamps the link time when not told otherwise.
    assert pe_timestamp(user) != 0
