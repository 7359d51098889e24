"""memshell.Case: case files and dicts through the case file's own schema, with the command
line's messages and the key path of every mistake."""
import copy
import tomllib

import numpy as np
import pytest

import memshell
from conftest import cli, source

DEMO = source("cases", "demo.toml")


def demo_dict():
    with open(DEMO, "rb") as f:
        return tomllib.load(f)


def test_load_reads_the_case():
    c = memshell.Case.load(DEMO)
    assert c.name == "demo" and c.file == DEMO
    assert c.parameter == "load.0.value" and c.values == [0.0, 0.4, 0.8, 1.2, 1.6, 2.0]
    assert "Clamped disk" in c.description and c.overrides == []
    assert c.get("material.kB") == 40.0 and c.get("boundary.0.loop") == "outer"
    with pytest.raises(KeyError):
        c.get("material.kG")  # not in the file: defaults are not filled in


def test_load_applies_set_arguments_as_the_command_line():
    c = memshell.Case.load(DEMO, set=["material.kB=40", "mesh.fit=control"])
    assert c.get("material.kB") == 40 and c.get("mesh.fit") == "control"
    assert c.overrides == [("material.kB", "40"), ("mesh.fit", "control")]
    with pytest.raises(memshell.InputError) as e:
        memshell.Case.load(DEMO, set=["material.kB"])
    assert e.value.key == "--set"


def test_load_refusals_name_file_and_line(in_tmp):
    with pytest.raises(memshell.InputError, match="cannot open case file"):
        memshell.Case.load("missing.toml")
    (in_tmp / "bad.toml").write_text("[case]\nname = \"x\"\n[material\n")
    with pytest.raises(memshell.InputError) as e:
        memshell.Case.load("bad.toml")
    assert e.value.line == 3 and "TOML syntax error" in str(e.value) and e.value.file == "bad.toml"


def test_from_dict_is_the_file():
    c = memshell.Case.from_dict(demo_dict(), file=DEMO)
    assert c.to_dict() == memshell.Case.load(DEMO).to_dict() == demo_dict()
    assert c.values == memshell.Case.load(DEMO).values
    assert tomllib.loads(c.to_toml()) == demo_dict()


@pytest.mark.parametrize("key,value", [
    ("material.kBB", "1"),
    ("material.kB", "-1"),
    ("material.kB", '"soft"'),
    ("boundary.0.condition", "\"glued\""),
    ("continuation.steps", "0"),
    ("mesh.generator", "\"cone\""),
])
def test_a_bad_key_raises_the_command_lines_message(in_tmp, key, value):
    d = demo_dict()
    parts = key.split(".")
    node = d
    for p in parts[:-1]:
        node = node[int(p)] if p.isdigit() else node[p]
    node[parts[-1]] = tomllib.loads("v = " + value)["v"]
    with pytest.raises(memshell.InputError) as e:
        memshell.Case.from_dict(d)
    assert e.value.file == "<dict>"
    assert e.value.key.replace("[", ".").replace("]", "") == key
    code, _, err = cli("run", DEMO, "--set", key + "=" + value, "--out", "out", check=False)
    assert code == 2
    message = str(e.value).split(": ", 1)[1]  # after "<dict>: "
    assert message in err
    # The same mistake made with set() on a valid case names the same key.
    c = memshell.Case.from_dict(demo_dict())
    with pytest.raises(memshell.InputError) as e2:
        c.set(key, tomllib.loads("v = " + value)["v"])
    assert e2.value.key == e.value.key


def test_set_validates_and_records_the_override():
    c = memshell.Case.load(DEMO)
    c.set("material.kB", 40)
    c.set("load.0.direction", np.array([0, 0, -1.0]))
    c.set("output.refine", np.int64(1))
    c.set("solver.threads", 1)
    assert c.get("material.kB") == 40 and c.get("load.0.direction") == [0.0, 0.0, -1.0]
    assert c.overrides == [("material.kB", "40"), ("load.0.direction", "[0.0, 0.0, -1.0]"),
                           ("output.refine", "1"), ("solver.threads", "1")]
    before = c.to_dict()
    with pytest.raises(memshell.InputError) as e:
        c.set("material.kB", -5.0)
    assert e.value.key == "material.kB" and "must be >= 0" in str(e.value)
    assert c.to_dict() == before and len(c.overrides) == 4  # unchanged on an error


def test_set_refuses_paths_and_values_it_cannot_take():
    c = memshell.Case.load(DEMO)
    with pytest.raises(memshell.InputError) as e:
        c.set("boundary.5.loop", "inner")
    assert e.value.key == "boundary.5.loop" and "out of range" in str(e.value)
    with pytest.raises(memshell.InputError) as e:
        c.set("material.kB.x", 1)
    assert "is a value, not a table" in str(e.value)
    with pytest.raises(memshell.InputError) as e:
        c.set("material.kB", None)
    assert e.value.key == "material.kB" and "NoneType" in str(e.value)
    with pytest.raises(memshell.InputError) as e:
        memshell.Case.from_dict({"case": {"name": "x"}, "material": {1: 2}})
    assert e.value.key == "material"
    with pytest.raises(TypeError):
        memshell.Case.from_dict([("case", {})])


def test_copy_is_independent():
    a = memshell.Case.load(DEMO)
    b = a.copy()
    b.set("material.kB", 50)
    assert a.get("material.kB") == 40.0 and b.get("material.kB") == 50
    c = copy.copy(a)
    assert c.to_dict() == a.to_dict()
    assert "demo" in repr(a) and "6 steps" in repr(a)


def test_update_validates_the_keys_together():
    c = memshell.Case.load(DEMO)
    with pytest.raises(memshell.InputError) as e:
        c.set("mesh.radius", 10.0)  # the edge length 20 nm does not fit a 10 nm disk
    assert e.value.key.startswith("mesh.")
    c.update({"mesh.radius": 10.0, "mesh.edge_length": 2.5})
    assert c.get("mesh.radius") == 10.0 and c.get("mesh.edge_length") == 2.5
    assert c.overrides == [("mesh.radius", "10.0"), ("mesh.edge_length", "2.5")]
    with pytest.raises(memshell.InputError):
        c.update({"mesh.edge_length": 1.0, "material.kB": -1})
    assert c.get("mesh.edge_length") == 2.5 and len(c.overrides) == 2
