#!/usr/bin/env python3
"""Writes scenes/stability/leak-wall-*.json: the light-leaking cases of `svo stability`.

Two rooms side by side, 0.5 m each way, open towards -z where the camera looks in, split by a
solid wall T voxels thick at depth 6 of the 1.02 m grid (T = 0.25, 0.5, 1, 2, 4); a point light
in the left room. With one bounce the right room receives nothing (its surfaces see the left
room only through the wall), so whatever the cones gather there leaked through the wall.
Usage: tools/make-leak-scenes.py [OUT_DIR]   (default: scenes/stability)
"""
import json, os, sys
out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', 'scenes', 'stability')
def box(x0, y0, z0, x1, y1, z1):
    # the six faces of an axis-aligned box, outward winding irrelevant (two-sided)
    return [
        [[x0,y0,z0],[x1,y0,z0],[x1,y0,z1],[x0,y0,z1]], [[x0,y1,z0],[x0,y1,z1],[x1,y1,z1],[x1,y1,z0]],
        [[x0,y0,z0],[x0,y0,z1],[x0,y1,z1],[x0,y1,z0]], [[x1,y0,z0],[x1,y1,z0],[x1,y1,z1],[x1,y0,z1]],
        [[x0,y0,z0],[x0,y1,z0],[x1,y1,z0],[x1,y0,z0]], [[x0,y0,z1],[x1,y0,z1],[x1,y1,z1],[x0,y1,z1]]]
depth = 6
lo, hi = -0.01, 1.01          # grid bounds: 1.02 m cube
voxel = (hi - lo) / 2**depth
for t in [0.25, 0.5, 1, 2, 4]:
    w = t * voxel
    scene = {
      "description": "Light leaking: two rooms side by side, open towards the camera, split by a wall %g voxel%s thick at depth %d (%.4f m of a %.2f m grid); the point light is in the left room. With one bounce the right room receives nothing: whatever the cones gather there came through the wall. Written by tools/make-leak-scenes.py." % (t, '' if t == 1 else 's', depth, w, hi - lo),
      "materials": {"white": {"albedo": [0.75, 0.75, 0.75], "roughness": 1.0}},
      "meshes": [
        {"name": "left_floor", "material": "white", "quads": [[[0,0,0],[0.5 - w/2,0,0],[0.5 - w/2,0,0.5],[0,0,0.5]]]},
        {"name": "left_ceiling", "material": "white", "quads": [[[0,0.5,0],[0,0.5,0.5],[0.5 - w/2,0.5,0.5],[0.5 - w/2,0.5,0]]]},
        {"name": "left_back", "material": "white", "quads": [[[0,0,0.5],[0.5 - w/2,0,0.5],[0.5 - w/2,0.5,0.5],[0,0.5,0.5]]]},
        {"name": "left_side", "material": "white", "quads": [[[0,0,0],[0,0,0.5],[0,0.5,0.5],[0,0.5,0]]]},
        {"name": "wall", "material": "white", "quads": box(0.5 - w/2, 0, 0, 0.5 + w/2, 0.5, 0.5)},
        {"name": "right_floor", "material": "white", "quads": [[[0.5 + w/2,0,0],[1,0,0],[1,0,0.5],[0.5 + w/2,0,0.5]]]},
        {"name": "right_ceiling", "material": "white", "quads": [[[0.5 + w/2,0.5,0],[0.5 + w/2,0.5,0.5],[1,0.5,0.5],[1,0.5,0]]]},
        {"name": "right_back", "material": "white", "quads": [[[0.5 + w/2,0,0.5],[1,0,0.5],[1,0.5,0.5],[0.5 + w/2,0.5,0.5]]]},
        {"name": "right_side", "material": "white", "quads": [[[1,0,0],[1,0.5,0],[1,0.5,0.5],[1,0,0.5]]]}
      ],
      "lights": [{"type": "point", "position": [0.25, 0.3, 0.25], "color": [1, 1, 1], "intensity": 0.05}],
      "camera": {"position": [0.5, 0.25, -1.2], "target": [0.5, 0.25, 0.25], "up": [0, 1, 0], "fov_y_degrees": 35},
      "voxels": {"bounds": {"min": [lo, lo, lo], "max": [hi, hi, hi]}, "depth": depth}
    }
    name = "leak-wall-%s.json" % (str(t).replace('.', 'p'))
    with open(os.path.join(out_dir, name), 'w') as f:
        json.dump(scene, f, indent=1)
        f.write('\n')
    print(name)
