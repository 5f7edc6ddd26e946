#!/usr/bin/env python3
"""Writes the per-surface cases of `svo stability` into scenes/stability (docs/stability.md):

  case-open-box.json   a closed room with one open side facing a point light outside: the
                       room is lit only through the opening (light entering, and not leaking
                       through the other walls);
  case-corner-step.json  a floor with a step and a wall meeting it in a concave corner, lit
                       from above: self-occlusion and glowing edges along the corner;
  case-furnace.json    energy: a closed box whose walls emit radiance 1 and reflect nothing,
                       the camera inside; every surface's one-bounce E/pi is exactly 1.
  case-thin-fence.json  objects thinner than a voxel: a fence of eight poles a quarter of a
                       voxel thick (4 mm) between a lit floor and a back wall; conservative
                       voxelization makes each a whole voxel column, four times its width.

  case-small-emitter.json  step banding and cone aliasing: a large open room whose only
                       light is an emitter two voxels square under its ceiling.

All at depth 6 of a 1.02 m grid (a voxel is 15.9 mm). Usage: tools/make-case-scenes.py [DIR]
"""
import json, os, sys

out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', 'scenes', 'stability')
lo, hi, depth = -0.01, 1.01, 6
white = {"white": {"albedo": [0.75, 0.75, 0.75], "roughness": 1.0}}
voxels = {"bounds": {"min": [lo, lo, lo], "max": [hi, hi, hi]}, "depth": depth}

def quad(name, corners):
    return {"name": name, "material": "white", "quads": [corners]}

# A room 0.1..0.6 on each axis with its +x side open; the light outside at x = 0.9.
a, b = 0.1, 0.6
open_box = {
    "description": "Stability case: a room open on its +x side, a point light outside facing the opening; the room is lit only through it. Written by tools/make-case-scenes.py.",
    "materials": white,
    "meshes": [
        quad("room_floor", [[a, a, a], [b, a, a], [b, a, b], [a, a, b]]),
        quad("room_ceiling", [[a, b, a], [a, b, b], [b, b, b], [b, b, a]]),
        quad("room_back", [[a, a, b], [b, a, b], [b, b, b], [a, b, b]]),
        quad("room_front", [[a, a, a], [a, b, a], [b, b, a], [b, a, a]]),
        quad("room_far_wall", [[a, a, a], [a, a, b], [a, b, b], [a, b, a]]),
        quad("ground", [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 1.0], [0.0, 0.0, 1.0]]),
    ],
    "lights": [{"type": "point", "position": [0.95, 0.45, 0.35], "color": [1, 1, 1], "intensity": 0.1}],
    "camera": {"position": [0.98, 0.35, 0.35], "target": [0.1, 0.35, 0.35], "up": [0, 1, 0], "fov_y_degrees": 60},
    "voxels": voxels,
}

# A floor, a step 0.1 high over half of it, and a back wall: two concave corners.
step = {
    "description": "Stability case: a floor with a step 0.1 m high over its back half and a wall behind, lit from above; the cones near the concave corners read their own surfaces. Written by tools/make-case-scenes.py.",
    "materials": white,
    "meshes": [
        quad("floor", [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.5], [0.0, 0.0, 0.5]]),
        quad("step_riser", [[0.0, 0.0, 0.5], [1.0, 0.0, 0.5], [1.0, 0.1, 0.5], [0.0, 0.1, 0.5]]),
        quad("step_top", [[0.0, 0.1, 0.5], [1.0, 0.1, 0.5], [1.0, 0.1, 1.0], [0.0, 0.1, 1.0]]),
        quad("back_wall", [[0.0, 0.1, 1.0], [1.0, 0.1, 1.0], [1.0, 1.0, 1.0], [0.0, 1.0, 1.0]]),
    ],
    "lights": [{"type": "point", "position": [0.5, 0.9, 0.3], "color": [1, 1, 1], "intensity": 0.2}],
    "camera": {"position": [0.5, 0.5, -0.6], "target": [0.5, 0.15, 0.6], "up": [0, 1, 0], "fov_y_degrees": 50},
    "voxels": voxels,
}

# The furnace: the closed box of tests/data/cone-check/emissive-box.json on this grid.
glow = {"glow": {"albedo": [0.0, 0.0, 0.0], "emission": [1.0, 1.0, 1.0], "roughness": 1.0}}
def gquad(name, corners):
    return {"name": name, "material": "glow", "quads": [corners]}
p, q = 0.0, 1.0
furnace = {
    "description": "Stability case (energy): a closed box whose six faces emit radiance 1 and reflect nothing, seen from inside; every direction from every point sees radiance 1, so each surface's one-bounce E/pi is exactly 1. Written by tools/make-case-scenes.py.",
    "materials": glow,
    "meshes": [
        gquad("floor", [[p, p, p], [q, p, p], [q, p, q], [p, p, q]]),
        gquad("ceiling", [[p, q, p], [p, q, q], [q, q, q], [q, q, p]]),
        gquad("wall_x0", [[p, p, p], [p, p, q], [p, q, q], [p, q, p]]),
        gquad("wall_x1", [[q, p, p], [q, q, p], [q, q, q], [q, p, q]]),
        gquad("wall_z0", [[p, p, p], [p, q, p], [q, q, p], [q, p, p]]),
        gquad("wall_z1", [[p, p, q], [q, p, q], [q, q, q], [p, q, q]]),
    ],
    "lights": [{"type": "point", "position": [0.5, 0.5, 0.5], "color": [1, 1, 1], "intensity": 0.01}],
    "camera": {"position": [0.5, 0.5, 0.05], "target": [0.5, 0.45, 1.0], "up": [0, 1, 0], "fov_y_degrees": 80},
    "voxels": voxels,
}

# A fence of thin poles (a quarter of a voxel square, 0.4 m tall) in front of a back wall.
def pole(name, x, z, w, h):
    x0, x1, z0, z1 = x - w / 2, x + w / 2, z - w / 2, z + w / 2
    return {"name": name, "material": "white", "quads": [
        [[x0, 0.0, z0], [x1, 0.0, z0], [x1, h, z0], [x0, h, z0]],
        [[x1, 0.0, z0], [x1, 0.0, z1], [x1, h, z1], [x1, h, z0]],
        [[x1, 0.0, z1], [x0, 0.0, z1], [x0, h, z1], [x1, h, z1]],
        [[x0, 0.0, z1], [x0, 0.0, z0], [x0, h, z0], [x0, h, z1]],
    ]}
voxel = (hi - lo) / 2 ** depth
fence = {
    "description": "Stability case (thin objects): eight poles a quarter of a voxel thick between a lit floor and a back wall; conservative voxelization makes each a whole voxel column. Written by tools/make-case-scenes.py.",
    "materials": white,
    "meshes": [quad("floor", [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 1.0], [0.0, 0.0, 1.0]]),
               quad("back_wall", [[0.0, 0.0, 0.8], [1.0, 0.0, 0.8], [1.0, 1.0, 0.8], [0.0, 1.0, 0.8]])]
              + [{"name": "fence", "material": "white",
                  "quads": [q for i in range(8) for q in pole("fence", 0.15 + 0.1 * i, 0.55, voxel / 4, 0.4)["quads"]]}],
    "lights": [{"type": "point", "position": [0.5, 0.9, 0.2], "color": [1, 1, 1], "intensity": 0.2}],
    "camera": {"position": [0.5, 0.45, -0.5], "target": [0.5, 0.25, 0.7], "up": [0, 1, 0], "fov_y_degrees": 50},
    "voxels": voxels,
}

# A large room (1 m wide and deep, 0.6 m high, open towards the camera) lit only by a small
# bright emitter under the middle of its ceiling, two voxels square, facing down: wide cones see
# it as a small part of their footprint, so where the samples fall along a cone decides what they
# gather of it (step banding, cone aliasing). The scene's point light gives nothing
# (intensity 0), so that the emitter is the only source and no default light is added.
e, ey, ew = 0.5, 0.599, voxel
emitter = {
    "description": "Stability case (step banding, cone aliasing): a large room open towards the camera whose only light is an emitter two voxels square under the middle of its ceiling, facing down. Written by tools/make-case-scenes.py.",
    "materials": {"white": white["white"],
                  "lamp": {"albedo": [0.0, 0.0, 0.0], "emission": [100.0, 100.0, 100.0], "roughness": 1.0}},
    "meshes": [quad("floor", [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 0.0, 0.0]]),
               quad("ceiling", [[0.0, 0.6, 0.0], [1.0, 0.6, 0.0], [1.0, 0.6, 1.0], [0.0, 0.6, 1.0]]),
               quad("back_wall", [[0.0, 0.0, 1.0], [0.0, 0.6, 1.0], [1.0, 0.6, 1.0], [1.0, 0.0, 1.0]]),
               quad("left_wall", [[0.0, 0.0, 0.0], [0.0, 0.6, 0.0], [0.0, 0.6, 1.0], [0.0, 0.0, 1.0]]),
               quad("right_wall", [[1.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 0.6, 1.0], [1.0, 0.6, 0.0]]),
               {"name": "emitter", "material": "lamp",
                "quads": [[[e - ew, ey, e - ew], [e + ew, ey, e - ew], [e + ew, ey, e + ew], [e - ew, ey, e + ew]]]}],
    "lights": [{"type": "point", "position": [0.5, 0.3, 0.5], "color": [1, 1, 1], "intensity": 0.0}],
    "camera": {"position": [0.5, 0.35, -0.6], "target": [0.5, 0.2, 0.6], "up": [0, 1, 0], "fov_y_degrees": 60},
    "voxels": voxels,
}

for name, scene in (("case-open-box.json", open_box), ("case-corner-step.json", step), ("case-furnace.json", furnace),
                    ("case-thin-fence.json", fence), ("case-small-emitter.json", emitter)):
    with open(os.path.join(out_dir, name), "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    print(name)
