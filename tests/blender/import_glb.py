# Imports a GLB in Blender (headless) as an animator would and prints what Blender made of it
# as one JSON line after "EIGENGAIT-JSON ": armatures and their bones, skinned meshes, actions,
# their frame ranges, whether every key lands on a whole frame at the scene's fps, and where a
# few joints are at a few frames (metres, in glTF's axes: Y up) as Blender poses them.
# Usage: blender -b --factory-startup --python tests/blender/import_glb.py -- FILE.glb FPS F1,F2..
import json
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glb_scene import args, open_glb  # noqa: E402

path, fps, frames = args()[:3]
scene = open_glb(path, fps)

armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
skinned = [
    m
    for m in meshes
    if any(mod.type == "ARMATURE" and mod.object in armatures for mod in m.modifiers)
]
actions = []
for a in bpy.data.actions:
    keys = sorted({round(k.co[0], 4) for fc in a.fcurves for k in fc.keyframe_points})
    actions.append(
        {
            "name": a.name,
            "fcurves": len(a.fcurves),
            "frame_range": list(a.frame_range),
            "keys": len(keys),
            "keys_on_whole_frames": all(abs(k - round(k)) < 1e-3 for k in keys),
        }
    )
JOINTS = ["Hips", "LeftToeBase", "RightFoot", "LeftHand", "Head"]
positions = {}
if armatures:
    arm = armatures[0]
    for f in [int(x) for x in frames.split(",")]:
        scene.frame_set(f)
        at = {}
        for name in JOINTS:
            p = arm.matrix_world @ arm.pose.bones[name].head
            at[name] = [p.x, p.z, -p.y]  # Blender is Z up; glTF is Y up
        positions[str(f)] = at

report = {
    "scene_fps": scene.render.fps / scene.render.fps_base,
    "armatures": [
        {"name": a.name, "bones": [b.name for b in a.data.bones]} for a in armatures
    ],
    "skinned_meshes": [
        {
            "name": m.name,
            "vertices": len(m.data.vertices),
            "vertex_groups": len(m.vertex_groups),
            "materials": [s.material.name for s in m.material_slots if s.material],
        }
        for m in skinned
    ],
    "actions": actions,
    "positions": positions,
}
print("EIGENGAIT-JSON " + json.dumps(report))
