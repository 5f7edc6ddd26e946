#!/usr/bin/env python3
"""stability_motion_check.py STABILITY_JSON STEPS: the motion cases of `svo stability`.

For each case, store and surface that is not a mover: one value per step from the rays and
from the cones, all positive.

motion-cube.json (a cube moves): the camera sees the same points of the ceiling panel at every
step (the mover never hides it, so a change is the light's, not the sample's), and the panel's
true light (the rays) changes by less than 1% per 1/8-voxel step, as the scene was built for.
The cones' change is printed, measured (docs/stability.md), not bounded.

motion-light.json (the light moves): nothing hides anything, so every surface keeps its points;
the rays change by less than 0.5% per step (at stride 4 and 256 rays per cone 0.02% mean and
0.05% max; at the suite's stride 16 and 32 rays 0.08-0.17%, their own sampling), and
the cones' largest change on any surface stays below 1% per step (measured 0.18% in the octree,
0.05% in the dense store at stride 4, 0.13-0.16% in the suite's octree run): the light's injection into the voxels must follow a
light moving by 1/8 voxel without jumps.

motion-camera.json (the camera moves; the scene does not): every step measured; a surface point's
light does not depend on the camera, so the cones change only where the pixels' points move
along the surfaces. In the suite's run (stride 16, 32 rays, 4 steps) every surface keeps its
points and the cones' largest change is 0.01-0.05% per step (the rays' own sampling 0.09-0.20%);
bound 0.5%, so that anything the camera does to the voxels (a view-dependent injection or
update) fails. At stride 4 the points change (255-266 on the back wall) and so do both
estimates, alike (docs/stability.md)."""
import json
import sys

data = json.load(open(sys.argv[1]))
steps = int(sys.argv[2])
rows = data["motion"]
scenes = {row["scene"] for row in rows}
assert scenes == {"motion-camera.json", "motion-cube.json", "motion-light.json"}, sorted(scenes)
for row in rows:
    assert row["steps"] == steps, row["steps"]
    surfaces = row["surfaces"]
    for name, s in surfaces.items():
        for key in ("rays", "cones", "points"):
            assert len(s[key]) == steps, (name, key, len(s[key]))
        assert all(v > 0 for v in s["rays"] + s["cones"]), (name, s)
    if row["scene"] == "motion-cube.json":
        assert row["moves"] == "meshes", row["moves"]
        assert set(surfaces) == {"floor", "panel"}, sorted(surfaces)
        panel = surfaces["panel"]
        assert len(set(panel["points"])) == 1 and panel["points"][0] > 0, panel["points"]
        assert panel["rays_step_change"] < 0.01, panel["rays_step_change"]
        print("%s %s: panel rays step %.2f%%, cones step %.2f%% (max %.2f%%)" % (
            row["scene"], row["store"], 100 * panel["rays_step_change"],
            100 * panel["cones_step_change"], 100 * panel["cones_max_change"]))
    elif row["scene"] == "motion-camera.json":
        assert row["moves"] == "camera", row["moves"]
        assert set(surfaces) == {"back_wall", "floor", "panel"}, sorted(surfaces)
        for name, s in surfaces.items():
            assert len(set(s["points"])) == 1 and s["points"][0] > 0, (name, s["points"])
            assert s["cones_max_change"] < 0.005, (name, s["cones_max_change"])
            print("%s %s %s: rays step %.3f%% (max %.3f%%), cones step %.3f%% (max %.3f%%)" % (
                row["scene"], row["store"], name, 100 * s["rays_step_change"],
                100 * s["rays_max_change"], 100 * s["cones_step_change"],
                100 * s["cones_max_change"]))
    else:
        assert row["moves"] == "lights", row["moves"]
        assert set(surfaces) == {"back_wall", "floor", "panel"}, sorted(surfaces)
        for name, s in surfaces.items():
            assert len(set(s["points"])) == 1 and s["points"][0] > 0, (name, s["points"])
            assert s["rays_max_change"] < 0.005, (name, s["rays_max_change"])
            assert s["cones_max_change"] < 0.01, (name, s["cones_max_change"])
            print("%s %s %s: rays step %.3f%% (max %.3f%%), cones step %.3f%% (max %.3f%%)" % (
                row["scene"], row["store"], name, 100 * s["rays_step_change"],
                100 * s["rays_max_change"], 100 * s["cones_step_change"],
                100 * s["cones_max_change"]))
