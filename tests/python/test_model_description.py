"""The developers' tool that adds variables to a model description
(`gantrycrane-insert-variables`, gantrycrane.model_description): the new variable lands after
the one named, the index comments and the ModelStructure's indices follow, a new output is
listed where FMI 2.0 wants it, and fmpy reads the result as a valid description."""

import pathlib
import re
import shutil

import pytest
from fmpy import read_model_description

from gantrycrane.model_description import main, variables

ROOT = pathlib.Path(__file__).resolve().parents[2]
CRANE = ROOT / "modelDescription" / "modelDescription.xml"
SNIPPET = ('<ScalarVariable name="trolley.newOutput" valueReference="9999" causality="output" '
           'variability="continuous" description="A new output"><Real unit="m/s2"/></ScalarVariable>')


def structure_indices(text, section):
    block = re.search(rf"<{section}>(.*?)</{section}>", text, re.S)
    return [int(i) for i in re.findall(r'<Unknown index="(\d+)"', block.group(1))] if block else []


def test_an_output_inserted_after_a_named_variable_keeps_the_description_valid(tmp_path):
    path = tmp_path / "modelDescription.xml"
    shutil.copy(CRANE, path)
    (tmp_path / "jerk.xml").write_text(SNIPPET)
    before = path.read_text()
    names = [n for _, _, n in variables(before)]
    position = names.index("trolley.v")
    outputs_before = structure_indices(before, "Outputs")

    assert main([str(path), "trolley.v", str(tmp_path / "jerk.xml")]) == 0

    after = path.read_text()
    names_after = [n for _, _, n in variables(after)]
    assert names_after == names[:position + 1] + ["trolley.newOutput"] + names[position + 1:]
    comments = [int(i) for i in re.findall(r"<!-- (\d+) --><ScalarVariable", after)]
    assert comments == list(range(1, len(names) + 2))
    new = position + 2  # 1-based index of the new variable
    shifted = [i + 1 if i >= new else i for i in outputs_before]
    assert structure_indices(after, "Outputs") == sorted(shifted + [new])
    assert new in structure_indices(after, "InitialUnknowns")
    # fmpy checks the ModelStructure's indices against the variables (validate=True).
    md = read_model_description(str(path), validate=True)
    index = {v.name: k + 1 for k, v in enumerate(md.modelVariables)}
    assert index["trolley.newOutput"] == new
    listed = [u.variable.name for u in md.outputs]
    assert listed.count("trolley.newOutput") == 1 and "cable.tension" in listed


def test_an_unknown_variable_to_insert_after_is_refused_naming_it(tmp_path, capsys):
    path = tmp_path / "modelDescription.xml"
    shutil.copy(CRANE, path)
    (tmp_path / "jerk.xml").write_text(SNIPPET)
    with pytest.raises(SystemExit) as e:
        main([str(path), "trolley.nothing", str(tmp_path / "jerk.xml")])
    assert e.value.code == 2
    assert "'trolley.nothing'" in capsys.readouterr().err
    assert path.read_text() == CRANE.read_text(), "the file is left as it was"
