"""Validation errors: every one listed, where it is in the file, and a "did you mean"."""

import pytest
import yaml

from planner.base.errors import InputError
from planner.base.locations import locate
from planner.model.ride import ride_from_document

TEXT = """name: x
keyframes:
  - pose: [0, 0, 1.5, 0, 0, 0]
  - motion: sine
    duration: 3
"""


def test_locate_keys_items_and_missing_keys():
    assert locate(TEXT, ("name",)) == (1, 1)
    assert locate(TEXT, ("keyframes", 0, "pose")) == (3, 5)
    assert locate(TEXT, ("keyframes", 1, "motion", "duration"), skip=frozenset({"motion"})) == (5, 5)  # a tag that is also a key
    assert locate(TEXT, ("keyframes", 1, "amplitude")) == (4, 5)  # missing: the item
    assert locate(TEXT, ("nothing", "deeper")) == (1, 1)
    assert locate("a: [", ("a",)) is None


def test_all_errors_listed_with_lines_and_suggestions(tmp_path):
    doc = {"format": "vss-ride/1", "name": "x", "planing": {}, "safety": {"clearence_m": 0.1},
           "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0], "hodl": 1}, {"motion": "sine", "duraton": 2, "amplitude": [0] * 6,
                                                                      "omega_rad_s": [0] * 6}]}
    text = yaml.safe_dump(doc, sort_keys=False)
    with pytest.raises(InputError) as e:
        ride_from_document(text, source="r.yaml")
    errs = {x["loc"]: x for x in e.value.errors}
    assert "did you mean 'planning'?" in errs["planing"]["msg"]
    assert "did you mean 'clearance_m'?" in errs["safety.clearence_m"]["msg"]
    assert "did you mean 'hold'?" in errs["keyframes[0].hodl"]["msg"]
    assert "did you mean 'duration'?" in errs["keyframes[1].duraton"]["msg"]
    assert all(x["file"] == "r.yaml" and x["line"] >= 1 for x in e.value.errors)
    lines = [x["line"] for x in e.value.errors]
    assert lines == sorted(lines)  # in file order
    msg = str(e.value)
    assert msg.startswith("r.yaml:") and f"(and {len(errs) - 1} more: " in msg and all(k in msg for k in errs)


def test_a_mapping_has_no_lines_but_the_same_suggestions():
    with pytest.raises(InputError) as e:
        ride_from_document({"name": "x", "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0], "hodl": 1}]})
    (err,) = e.value.errors
    assert err["loc"] == "keyframes[0].hodl" and "did you mean 'hold'?" in err["msg"] and "line" not in err
    assert str(e.value).startswith("keyframes[0].hodl: ")


def test_rig_file_typos(tmp_path):
    from planner.rigs import load_rig

    doc = load_rig("williams2007").to_json_dict()
    doc["limits"]["tension_mn_N"] = doc["limits"].pop("tension_min_N")
    doc["masskg"] = doc.pop("mass_kg")
    p = tmp_path / "rig.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(InputError) as e:
        load_rig(str(p))
    msg = str(e.value)
    assert "did you mean 'mass_kg'?" in msg and "did you mean 'tension_min_N'?" in msg and f"{p}:" in msg
