import json

import numpy as np
import pytest

from planner.base.errors import InputError
from planner.model.rig import rig_json_schema
from planner.rigs.loading import BUILTIN_RIGS, load_rig


def _doc():
    return load_rig("williams2007").to_json_dict()


def test_builtin_rig_matches_paper_geometry(rig, paper_cases):
    r = paper_cases["rig"]
    assert rig.mass == r["mass_kg"] and rig.gravity == r["gravity_m_s2"]
    top = rig.anchors[[0, 2, 4]]
    assert np.allclose(top[:, 2], r["ceiling_height_m"])
    sides = np.linalg.norm(top - np.roll(top, 1, axis=0), axis=1)
    np.testing.assert_allclose(sides, r["ceiling_triangle_side_m"], atol=1e-8)
    assert np.isclose(rig.attachments[6, 2], -r["lower_attachment_below_platform_plane_m"])
    assert "williams2007" in BUILTIN_RIGS


def test_rig_file_round_trip(tmp_path):
    p = tmp_path / "rig.json"
    p.write_text(json.dumps(_doc()))
    r = load_rig(str(p))
    np.testing.assert_array_equal(r.anchors, load_rig("williams2007").anchors)


@pytest.mark.parametrize(
    "mutate, field, words",
    [
        (lambda d: d.update(cables=d["cables"][:5]), "cables", "9 cables"),
        (lambda d: d.update(cables=d["cables"][:6]), "cables", "this rig has 6"),
        (lambda d: d.update(cables=d["cables"][:8]), "cables", "this rig has 8"),
        (lambda d: d.update(cables=d["cables"] + [{"anchor_m": [1.0, 1.0, 3.0], "attachment_m": [0.1, 0.1, 0.0]}]), "cables", "this rig has 10"),
        (lambda d: d.update(cables=d["cables"] + [{"anchor_m": [1.0, 1.0 + i, 3.0], "attachment_m": [0.1, 0.1, 0.0]} for i in range(3)]),
         "cables", "this rig has 12"),
        (lambda d: d["limits"].update(tension_max_N=float("inf")), "limits.tension_max_N", "finite"),
        (lambda d: d["limits"].update(cable_jerk_max_m_s3=float("nan")), "limits.cable_jerk_max_m_s3", "finite"),
        (lambda d: d["limits"].update(cable_speed_max_m_s=1e308), "limits.cable_speed_max_m_s", "less than or equal"),
        (lambda d: d.update(offload_force_N=float("inf")), "offload_force_N", "finite"),
        (lambda d: d.update(mass_kg=float("nan")), "mass_kg", "finite"),
        (lambda d: d["cables"][0].update(anchor_m=[0.0, 1e308, 3.0]), "cables[0].anchor_m[1]", "less than or equal"),
        (lambda d: d["safety"].update(clearance_m=float("inf")), "safety.clearance_m", "finite"),
        (lambda d: d["safety"]["envelope"].pop("y"), "safety", "three rider axes"),
        (lambda d: d.update(ride_limits_widest={"cable_speed_max_m_s": 1.0}), "ride_limits_widest.cable_speed_max_m_s", "tighter"),
        (lambda d: d.update(ride_limits_widest={"tension_min_N": 30.0}), "ride_limits_widest.tension_min_N", "tighter"),
        (lambda d: d["limits"].update(tension_min_N=0.0), "limits.tension_min_N", "must be > 0"),
        (lambda d: d["limits"].update(tension_min_N=-5.0), "limits.tension_min_N", "must be > 0"),
        (lambda d: d["limits"].update(length_min_m=5.0), "limits", "length_min_m"),
        (lambda d: d.update(inertia_kg_m2=[[1, 0, 0], [0, -1, 0], [0, 0, 1]]), "", "positive definite"),
        (lambda d: d.update(inertia_kg_m2=[[1, 2, 0], [0, 1, 0], [0, 0, 1]]), "", "symmetric"),
        (lambda d: d["cables"].__setitem__(1, dict(d["cables"][0])), "", "duplicate cable"),
        (lambda d: [c.update(attachment_m=[0.1 * i, 0.0, 0.0]) for i, c in enumerate(d["cables"])], "", "degenerate platform"),
        (lambda d: d.update(mass_kg=-1), "mass_kg", "greater than 0"),
        (lambda d: d.update(colour="red"), "colour", "Extra inputs"),
        (lambda d: d.update(home_pose=[3.0, 0, 1.5, 0, 0, 0]), "home_pose", "outside"),
        (lambda d: d.update(home_pose=[0, 0, 1.5, 0, 80, 0]), "home_pose", "not wrench-feasible"),
    ],
)
def test_bad_rig_files_name_the_field(mutate, field, words):
    d = _doc()
    mutate(d)
    with pytest.raises(InputError) as ei:
        load_rig(d)
    msg = str(ei.value)
    assert words in msg
    if field:
        assert field in msg


def test_unknown_rig_name():
    with pytest.raises(InputError, match="no built-in rig"):
        load_rig("nope")


def test_bad_yaml(tmp_path):
    p = tmp_path / "r.yaml"
    p.write_text("name: [unclosed")
    with pytest.raises(InputError, match="not valid YAML"):
        load_rig(str(p))


def test_schema_published():
    s = rig_json_schema()
    assert s["additionalProperties"] is False
    assert {"name", "cables", "mass_kg", "cg_m", "inertia_kg_m2", "limits"} <= set(s["required"])


def test_limit_overrides_validated(rig):
    lim = rig.limits.with_overrides({"cable_speed_max_m_s": 1.0})
    assert lim.cable_speed_max_m_s == 1.0 and lim.tension_min_N == rig.limits.tension_min_N
    with pytest.raises(InputError, match="tension_min_N"):
        rig.limits.with_overrides({"tension_min_N": 0.0})


def test_rig_whose_cables_cross_at_home_is_refused():
    """Crossed ceiling cables (the paper rig's six attachments reassigned) meet at the home
    pose, so no track could ever pass the clearance check: the rig file is refused, naming them."""
    import copy

    doc = copy.deepcopy(load_rig("williams2007").to_json_dict())
    pts = [list(p) for p in dict.fromkeys(tuple(c["attachment_m"]) for c in doc["cables"][:6])]
    for i, a in enumerate((0, 1, 0, 2, 1, 2)):
        doc["cables"][i]["attachment_m"] = pts[a]
    doc["name"] = "crossed"
    with pytest.raises(InputError, match="cables 3 and 5 .* at the home pose .* cross or touch") as e:
        load_rig(doc)
    assert e.value.location == "cables"
    doc["safety"] = {"body_box": {"center_m": [0, 0, 0.2], "half_extents_m": [0.6, 0.6, 0.2]}}
    doc["cables"] = load_rig("williams2007").to_json_dict()["cables"]
    with pytest.raises(InputError, match="from the cockpit box at the home pose") as e:
        load_rig(doc)
    assert e.value.location == "safety.body_box"
