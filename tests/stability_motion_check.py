#!/usr/bin/env python3
"""stability_motion_check.py STABILITY_JSON STEPS: the motion case of `svo stability` has, for
each store and each surface that is not a mover, one value per step from the rays and from the
cones, all positive; the camera sees the same points of the ceiling panel at every step (the
mover never hides it, so a change is the light's, not the sample's); and the panel's true
light (the rays) changes by less than 1% per 1/8-voxel step, as the scene was built for. The
cones' change is printed, measured (docs/stability.md), not bounded."""
import json
import sys

data = json.load(open(sys.argv[1]))
steps = int(sys.argv[2])
rows = data["motion"]
assert rows, "no motion case in the JSON"
for row in rows:
    assert row["scene"] == "motion-cube.json", row["scene"]
    assert row["steps"] == steps, row["steps"]
    surfaces = row["surfaces"]
    assert set(surfaces) == {"floor", "panel"}, sorted(surfaces)
    for name, s in surfaces.items():
        for key in ("rays", "cones", "points"):
            assert len(s[key]) == steps, (name, key, len(s[key]))
        assert all(v > 0 for v in s["rays"] + s["cones"]), (name, s)
    panel = surfaces["panel"]
    assert len(set(panel["points"])) == 1 and panel["points"][0] > 0, panel["points"]
    assert panel["rays_step_change"] < 0.01, panel["rays_step_change"]
    print("%s %s: panel rays step %.2f%%, cones step %.2f%% (max %.2f%%)" % (
        row["scene"], row["store"], 100 * panel["rays_step_change"],
        100 * panel["cones_step_change"], 100 * panel["cones_max_change"]))
