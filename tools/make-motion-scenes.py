#!/usr/bin/env python3
"""Writes the motion cases of `svo stability` into scenes/stability (docs/stability.md):

  motion-cube.json   a bright cube three voxels wide standing on a floor under a low ceiling
                     panel, lit from the side; `svo stability` moves every mesh whose name
                     starts with "mover" along +x in steps of 1/8 voxel and measures each
                     receiver's one-bounce E/pi at every step, rays against cones: the rays
                     change smoothly, the cones jump where the cube crosses voxel boundaries
                     (flicker under motion).
  motion-light.json  a floor, a back wall and a ceiling panel lit by a point light that
                     `svo stability` moves along +x in steps of 1/8 voxel (every light of a
                     motion-light*.json file moves): the true light on every surface changes
                     smoothly; what the cones add to that change comes from the light's
                     injection into the voxels.
  motion-camera.json the same floor, back wall and panel, with the light fixed; `svo stability`
                     moves the camera (position and target) along +x in steps of 1/8 voxel
                     (the camera of a motion-camera*.json file moves). Nothing in the scene
                     changes, so each surface point's light does not either: what changes is
                     which points the pixels see, for the rays and the cones alike.

Depth 6 of a 1.02 m grid (a voxel is 15.9 mm). Usage: tools/make-motion-scenes.py [DIR]
"""
import json, os, sys

out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', 'scenes', 'stability')
lo, hi, depth = -0.01, 1.01, 6
voxel = (hi - lo) / 2 ** depth
materials = {"white": {"albedo": [0.75, 0.75, 0.75], "roughness": 1.0},
             "bright": {"albedo": [0.9, 0.9, 0.9], "roughness": 1.0}}

def quad(name, material, corners):
    return {"name": name, "material": material, "quads": [corners]}

# Every face winds counter-clockwise seen from outside (normal = cross(v1 - v0, v2 - v0)).
s = 3 * voxel                      # the cube's side: three voxels
x0, z0 = 0.47, 0.28
x1, z1, h = x0 + s, z0 + s, s
cube = [
    quad("mover_top", "bright", [[x0, h, z0], [x0, h, z1], [x1, h, z1], [x1, h, z0]]),
    quad("mover_x1", "bright", [[x1, 0, z0], [x1, h, z0], [x1, h, z1], [x1, 0, z1]]),
    quad("mover_x0", "bright", [[x0, 0, z0], [x0, 0, z1], [x0, h, z1], [x0, h, z0]]),
    quad("mover_z1", "bright", [[x0, 0, z1], [x1, 0, z1], [x1, h, z1], [x0, h, z1]]),
    quad("mover_z0", "bright", [[x0, 0, z0], [x0, h, z0], [x1, h, z0], [x1, 0, z0]]),
]
py = 0.15                          # the ceiling panel's height, facing down
scene = {
    "description": "Stability case (motion): a bright cube three voxels wide on a floor under a low ceiling panel, lit from the side; svo stability moves the meshes named mover* along +x by 1/8 voxel per step. Written by tools/make-motion-scenes.py.",
    "materials": materials,
    "meshes": [
        quad("floor", "white", [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 0.0, 0.0]]),
        quad("panel", "white", [[0.3, py, 0.15], [0.8, py, 0.15], [0.8, py, 0.45], [0.3, py, 0.45]]),
    ] + cube,
    "lights": [{"type": "point", "position": [0.5, 0.1, 0.02], "color": [1, 1, 1], "intensity": 0.05}],
    "camera": {"position": [0.12, 0.035, 0.3], "target": [0.6, 0.15, 0.3], "up": [0, 1, 0], "fov_y_degrees": 60},
    "voxels": {"bounds": {"min": [lo, lo, lo], "max": [hi, hi, hi]}, "depth": depth},
}

with open(os.path.join(out_dir, "motion-cube.json"), "w") as f:
    json.dump(scene, f, indent=1)

# The light motion case: the same grid; the light hangs between the floor and the panel and
# moves along +x; the camera sees the floor, the back wall and the panel from the front.
wall_z, ph = 0.62, 0.3
light_scene = {
    "description": "Stability case (motion of the light): a floor, a back wall and a ceiling panel lit by a point light; svo stability moves every light of a motion-light*.json file along +x by 1/8 voxel per step. Written by tools/make-motion-scenes.py.",
    "materials": materials,
    "meshes": [
        quad("floor", "white", [[0.1, 0.0, 0.0], [0.1, 0.0, wall_z], [0.9, 0.0, wall_z], [0.9, 0.0, 0.0]]),
        quad("back_wall", "white", [[0.1, 0.0, wall_z], [0.1, 0.45, wall_z], [0.9, 0.45, wall_z], [0.9, 0.0, wall_z]]),
        quad("panel", "white", [[0.2, ph, 0.2], [0.8, ph, 0.2], [0.8, ph, wall_z], [0.2, ph, wall_z]]),
    ],
    "lights": [{"type": "point", "position": [0.47, 0.16, 0.4], "color": [1, 1, 1], "intensity": 0.05}],
    "camera": {"position": [0.5, 0.2, -0.55], "target": [0.5, 0.15, 0.4], "up": [0, 1, 0], "fov_y_degrees": 50},
    "voxels": {"bounds": {"min": [lo, lo, lo], "max": [hi, hi, hi]}, "depth": depth},
}

with open(os.path.join(out_dir, "motion-light.json"), "w") as f:
    json.dump(light_scene, f, indent=1)

# The camera motion case: the light motion case's scene, nothing moving but the camera.
camera_scene = dict(light_scene)
camera_scene["description"] = "Stability case (motion of the camera): a floor, a back wall and a ceiling panel lit by a point light; svo stability moves the camera of a motion-camera*.json file (position and target) along +x by 1/8 voxel per step. Written by tools/make-motion-scenes.py."
with open(os.path.join(out_dir, "motion-camera.json"), "w") as f:
    json.dump(camera_scene, f, indent=1)
    f.write("\n")
