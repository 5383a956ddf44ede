"""The FMI 3.0 archives (dist/fmi3/<id>.fmu) against the FMI 3.0 schema, fmpy's FMI 3.0 validation and
the FMI 2.0 archive of the same model (dist/<id>.fmu): the same variables (an FMI 2.0 scalar is an FMI 3.0
scalar or an element of an FMI 3.0 array) with the same units, causality, variability and start values,
arrays of the declared sizes, the same outputs and states, and the same binaries.

Where the arrays are declared: the FMI 3.0 archive's documentation/index.html lists each array with
its elements (the FMI 2.0 names, in order), written from the model's `ModelInfo::arrays` like the
modelDescription; the tests require the two to agree and every FMI 2.0 variable to appear exactly once.

These tests read the XML only: the FMI 3.0 functions of the binaries are not called here
(fmpy's validate_fmu reads modelDescription.xml and the archive's file names, and loads no binary).
"""

from __future__ import annotations

import re
import zipfile
from functools import cache
from pathlib import Path

import fmpy
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu
from lxml import etree

SCHEMA = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"
FMI3_TYPE = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
# What a full build (not FMU_BUILD_LINUX64_ONLY) puts into each archive.
FULL_FMI2 = ("linux64", "win64")
FULL_FMI3 = ("x86_64-linux", "x86_64-windows", "aarch64-linux")
EM_X86_64, EM_AARCH64 = 62, 183  # ELF e_machine


def fmi3_of(fmu: Path) -> Path:
    path = fmu.parent / "fmi3" / fmu.name
    if not path.is_file():
        pytest.fail(f"{path} is missing beside {fmu}: run `cargo run --release -p fmu-build`", pytrace=False)
    return path


@cache
def descriptions(fmu: Path):
    return read_model_description(str(fmu)), read_model_description(str(fmi3_of(fmu)))


def declared_arrays(fmu3: Path) -> dict[str, list[str]]:
    """The arrays the FMI 3.0 archive's documentation declares: name -> element names, in order."""
    with zipfile.ZipFile(fmu3) as z:
        html = z.read("documentation/index.html").decode()
    arrays = {}
    for name, size, elements in re.findall(r"<li><code>([^<]+)</code> \[(\d+)\]: .*?; elements (.*?)</li>", html):
        arrays[name] = re.findall(r"<code>([^<]+)</code>", elements)
        assert len(arrays[name]) == int(size), f"{name}: [{size}] but {arrays[name]}"
    return arrays


def binaries(fmu: Path) -> dict[str, bytes]:
    """folder under binaries/ -> the binary."""
    with zipfile.ZipFile(fmu) as z:
        return {n.split("/")[1]: z.read(n) for n in z.namelist() if n.startswith("binaries/") and not n.endswith("/")}


def test_the_xml_schema_accepts_it(fmu: Path):
    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    with zipfile.ZipFile(fmi3_of(fmu)) as z:
        document = etree.fromstring(z.read("modelDescription.xml"))
    assert document.get("fmiVersion") == "3.0"
    assert schema.validate(document), "\n".join(f"line {e.line}: {e.message}" for e in schema.error_log)


def test_fmpy_finds_no_problem(fmu: Path):
    assert validate_fmu(str(fmi3_of(fmu))) == []


def test_the_committed_interface_is_the_archives(fmu: Path, repo_root: Path):
    """modelDescription/fmi3/<id>.xml is the archive's, but for the platform list (a linux64-only
    build lists one platform)."""
    with zipfile.ZipFile(fmi3_of(fmu)) as z:
        archived = z.read("modelDescription.xml").decode()
    committed = (repo_root / "modelDescription" / "fmi3" / f"{fmu.stem}.xml").read_text()
    without_platforms = lambda xml: re.sub(r"<Platforms>.*</Platforms>", "", xml, flags=re.S)  # noqa: E731
    assert without_platforms(archived) == without_platforms(committed)


def test_identity_time_and_interfaces(fmu: Path):
    md2, md3 = descriptions(fmu)
    assert md3.instantiationToken and md3.instantiationToken != md2.guid
    assert md3.coSimulation.modelIdentifier == md3.modelExchange.modelIdentifier == md2.coSimulation.modelIdentifier
    assert (md3.defaultExperiment.startTime, md3.defaultExperiment.stopTime, md3.defaultExperiment.stepSize) == (
        md2.defaultExperiment.startTime, md2.defaultExperiment.stopTime, md2.defaultExperiment.stepSize)
    independent = [v for v in md3.modelVariables if v.causality == "independent"]
    assert [(v.name, v.type, v.unit, v.valueReference) for v in independent] == [
        ("time", "Float64", "s", len(md2.modelVariables))]


def test_every_fmi2_variable_is_an_fmi3_scalar_or_array_element_with_the_same_attributes(fmu: Path):
    md2, md3 = descriptions(fmu)
    arrays = declared_arrays(fmi3_of(fmu))
    by_name3 = {v.name: v for v in md3.modelVariables}
    # FMI 2.0 name -> (FMI 3.0 variable, index in it)
    where = {}
    for name, elements in arrays.items():
        assert name in by_name3, f"array {name} is not in the modelDescription"
        for k, element in enumerate(elements):
            assert element not in where, f"{element} is in two arrays"
            where[element] = (by_name3[name], k)
    table_size = len(md2.modelVariables)
    for v in md3.modelVariables:
        if v.valueReference < table_size and v.name not in arrays:
            where[v.name] = (v, 0)
    names2 = [v.name for v in md2.modelVariables]
    assert sorted(where) == sorted(names2), "the FMI 3.0 variables are not the FMI 2.0 ones, each once"
    for v2 in md2.modelVariables:
        v3, k = where[v2.name]
        label = f"{v2.name} (FMI 3.0 {v3.name}[{k}])" if v3.dimensions else v2.name
        assert v3.type == FMI3_TYPE[v2.type], label
        assert (v3.causality, v3.variability, v3.initial) == (v2.causality, v2.variability, v2.initial), label
        assert (v3.unit, v3.displayUnit) == (v2.unit, v2.displayUnit), label
        assert (v3.min, v3.max) == (v2.min, v2.max), label
        if v3.dimensions:
            assert v3.shape == (len(arrays[v3.name]),), f"{v3.name}: shape {v3.shape}"
            first = md2.modelVariables[v3.valueReference]
            assert first.name == arrays[v3.name][0], f"{v3.name} takes the value reference of {first.name}"
        else:
            assert v3.valueReference == v2.valueReference and v3.description == v2.description, label
        if v2.start is None:
            assert v3.start is None, label
            continue
        assert v3.start is not None, f"{label}: no start"
        if v3.dimensions:
            starts = v3.start.split()
            assert len(starts) == len(arrays[v3.name]), f"{v3.name}: {len(starts)} starts"
            start = starts[k]
        else:
            start = v3.start
        if v2.type == "Real":
            assert float(start) == float(v2.start), label
        elif v2.type == "Integer":
            assert int(start) == int(v2.start), label
        else:
            assert start == v2.start, label


def test_the_outputs_are_the_output_variables_each_once(fmu: Path):
    md2, md3 = descriptions(fmu)
    listed = [u.variable.name for u in md3.outputs]
    assert listed == [v.name for v in md3.modelVariables if v.causality == "output"]
    assert len(set(listed)) == len(listed)
    # ... and they are the FMI 2.0 outputs, arrays counted by their elements.
    arrays = declared_arrays(fmi3_of(fmu))
    elements = [e for name in listed for e in arrays.get(name, [name])]
    assert sorted(elements) == sorted(u.variable.name for u in md2.outputs)


def test_each_state_derivative_names_its_state_by_value_reference(fmu: Path):
    md2, md3 = descriptions(fmu)
    pairs2 = [(u.variable.name, u.variable.derivative.name) for u in md2.derivatives]
    pairs3 = [(u.variable.name, u.variable.derivative.name) for u in md3.derivatives]
    assert pairs3 == pairs2
    with zipfile.ZipFile(fmi3_of(fmu)) as z:
        document = etree.fromstring(z.read("modelDescription.xml"))
    vr_of = {e.get("name"): int(e.get("valueReference")) for e in document.find("ModelVariables")}
    for u in md3.derivatives:
        element = document.find(f"ModelVariables/*[@name='{u.variable.name}']")
        assert int(element.get("derivative")) == vr_of[u.variable.derivative.name]
        assert u.variable.derivative.dimensions == [] and u.variable.dimensions == []
    initial = {u.variable.name for u in md3.initialUnknowns}
    for derivative, state in pairs3:
        for name in (derivative, state):
            v = next(v for v in md3.modelVariables if v.name == name)
            assert (name in initial) == (v.initial in ("approx", "calculated")), name


def test_event_indicators_are_declared_variables(fmu: Path):
    md2, md3 = descriptions(fmu)
    indicators = [u.variable for u in md3.eventIndicators]
    assert len(indicators) == md2.numberOfEventIndicators
    for i, v in enumerate(indicators):
        assert (v.name, v.type, v.causality, v.variability, v.unit) == (
            f"event_indicator_{i + 1}", "Float64", "local", "continuous", None)
        assert v.description and v.valueReference == len(md2.modelVariables) + 1 + i


def test_the_archive_holds_the_binaries_and_documentation_of_the_fmi2_archive(fmu: Path):
    fmu3 = fmi3_of(fmu)
    md3 = read_model_description(str(fmu3))
    identifier = md3.coSimulation.modelIdentifier
    bins2, bins3 = binaries(fmu), binaries(fmu3)
    with zipfile.ZipFile(fmu3) as z:
        names3 = set(z.namelist())
    for folder, extension in (("x86_64-linux", "so"), ("x86_64-windows", "dll"), ("aarch64-linux", "so")):
        if folder in bins3:
            assert f"binaries/{folder}/{identifier}.{extension}" in names3, folder
    assert set(bins3) <= set(FULL_FMI3), sorted(bins3)
    assert bins3["x86_64-linux"] == bins2["linux64"], "not the FMI 2.0 archive's library"
    assert bins3["x86_64-linux"][:4] == b"\x7fELF" and int.from_bytes(bins3["x86_64-linux"][18:20], "little") == EM_X86_64
    if "win64" in bins2:
        assert set(bins3) == set(FULL_FMI3), f"a full build, but the FMI 3.0 archive holds {sorted(bins3)}"
        assert bins3["x86_64-windows"] == bins2["win64"], "not the FMI 2.0 archive's DLL"
        assert bins3["x86_64-windows"][:2] == b"MZ"
        arm = bins3["aarch64-linux"]
        assert arm[:4] == b"\x7fELF" and int.from_bytes(arm[18:20], "little") == EM_AARCH64
    else:
        assert set(bins2) == {"linux64"} and set(bins3) == {"x86_64-linux"}
    with zipfile.ZipFile(fmu) as z2, zipfile.ZipFile(fmu3) as z3:
        docs2 = {n for n in z2.namelist() if n.startswith("documentation/")}
        assert docs2 == {n for n in names3 if n.startswith("documentation/")}
        for name in docs2 - {"documentation/index.html"}:
            assert z2.read(name) == z3.read(name), name
        resources = {n for n in z2.namelist() if n.startswith("resources/")}
        assert all(z2.read(n) == z3.read(n) for n in resources) and resources <= names3
    if "win64" not in bins2:
        pytest.skip("FMU_BUILD_LINUX64_ONLY build: dist holds x86_64 Linux binaries only; "
                    "the x86_64-windows and aarch64-linux binaries were not checked")
