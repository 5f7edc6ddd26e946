#!/usr/bin/env python3
"""stability_cases_check.py STABILITY_JSON: the leak and per-surface cases of `svo stability`
as the suite runs them (octree store, stride 16, 32 rays per cone; docs/stability.md).

What must hold by construction: the right room of every leak scene gets no light from the rays
(it sees the lit room only through the wall), and in the furnace every ray sees radiance 1.

What the cones measured when these bounds were set (stop 29, llvmpipe; at stop 30, with
coverage-weighted voxels, in brackets where it moved; the tracer and the
seeded rays are deterministic, so a run repeats these figures), and the bound that makes a
regression fail, each about a quarter above (or below) the measurement: the issue's targets
(a leak under 1% from two voxels on) are not met yet, so these bounds hold the renderer where
it is, not where it should be.
  - leak through walls of 1, 2 and 4 voxels: 7.7%, 6.1%, 4.2%; bounds 9.5%, 7.5%, 5.5%, and
    each thicker wall leaks less than a thinner one;
  - the furnace (energy): cones / rays 0.62-0.68 on every surface; at least 0.55, and never
    above 1 (a cone must not gather more than is there);
  - the open box lit from outside: 0.56-0.85 [0.54-0.82]; at least 0.45, at most 1.05;
  - concave corners (glow): the floor in front of the step 1.86 [1.78], the back wall 1.30
    [1.27]; at most
    2.3 and 1.6;
  - the thin fence: the floor 1.24 [1.22], the back wall 0.73 [0.71]; at most 1.5, at least 0.6.
The small emitter (case-small-emitter.json) is only checked for being measured: its emitter
fills 0.3% of a cone, so the suite's 32 rays per point mostly miss it (the rays' estimate is 0
on most surfaces); its figures come from the run in docs/stability.md, and its flux is checked
by its own cone-check test with 4,096 rays ("the small emitter's voxels emit its flux")."""
import json
import sys

data = json.load(open(sys.argv[1]))
leak = data["leak"]
assert [x["wall_voxels"] for x in leak] == [0.25, 0.5, 1, 2, 4], [x["wall_voxels"] for x in leak]
for x in leak:
    assert x["right_rays"] == 0.0 and x["left_rays"] > 0 and x["left_tracer"] > 0, x
by_wall = {x["wall_voxels"]: x["leak"] for x in leak}
for wall, bound in ((1, 0.095), (2, 0.075), (4, 0.055)):
    assert by_wall[wall] < bound, ("leak through %g voxels" % wall, by_wall[wall], bound)
assert by_wall[4] < by_wall[2] < by_wall[1] < by_wall[0.25], by_wall

cases = {x["scene"]: x["surfaces"] for x in data["cases"]}
assert sorted(cases) == ["case-corner-step.json", "case-furnace.json", "case-open-box.json",
                         "case-small-emitter.json", "case-thin-fence.json"], sorted(cases)
for name, surfaces in cases.items():
    assert len(surfaces) >= (2 if name == "case-thin-fence.json" else 3), (name, surfaces)
    for s, v in surfaces.items():
        assert v["points"] > 0 and v["cones"] > 0, (name, s, v)
        assert v["rays"] > 0 or name == "case-small-emitter.json", (name, s, v)
ratio = {name: {s: v["cones"] / v["rays"] for s, v in surfaces.items()}
         for name, surfaces in cases.items() if name != "case-small-emitter.json"}
for s, v in cases["case-furnace.json"].items():
    assert abs(v["rays"] - 1) < 1e-9, ("furnace rays", s, v["rays"])
    assert 0.55 <= ratio["case-furnace.json"][s] <= 1.0, ("furnace", s, ratio["case-furnace.json"][s])
for s, r in ratio["case-open-box.json"].items():
    assert 0.45 <= r <= 1.05, ("open box", s, r)
corner = ratio["case-corner-step.json"]
assert corner["floor"] <= 2.3 and corner["back_wall"] <= 1.6, ("corner glow", corner)
fence = ratio["case-thin-fence.json"]
assert fence["floor"] <= 1.5 and fence["back_wall"] >= 0.6, ("thin fence", fence)
print("leak " + " ".join("%g: %.1f%%" % (w, 100 * l) for w, l in sorted(by_wall.items())))
for name in sorted(ratio):
    print(name, " ".join("%s %.3f" % (s, r) for s, r in sorted(ratio[name].items())))
