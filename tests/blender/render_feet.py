# Renders a GLB's planted left foot close up in Blender (headless), as an animator would look at
# a foot lock: four frames across the left foot's stance, the camera fixed beside the foot at
# its lowest frame, looking a little down on a 10 cm floor grid at the floor's height, 1024x768 each (Workbench).
# A planted foot stays on the same grid square from frame to frame; a sliding one moves.
# Usage: blender -b --factory-startup --python tests/blender/render_feet.py -- FILE.glb FPS OUT
#   writes OUT-1.png .. OUT-4.png
import os
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glb_scene import args, open_glb  # noqa: E402

path, fps, out = args()[:3]
scene = open_glb(path, fps)
armature = next(o for o in bpy.data.objects if o.type == "ARMATURE")
action = armature.animation_data.action
first, last = (int(round(f)) for f in action.frame_range)


def foot(frame):
    scene.frame_set(frame)
    bone = armature.pose.bones["LeftFoot"]
    return armature.matrix_world @ bone.head


# The left foot's stance: from its lowest frame in the first cycle, every 4th frame (0.4 s at
# 30 fps; the clip holds two cycles, so the stance may run into the second).
cycle = (last - first) // 2
low = min(range(first, first + cycle), key=lambda f: foot(f).z)
frames = [low, low + 4, low + 8, low + 12]
at = foot(low)

bpy.ops.mesh.primitive_grid_add(x_subdivisions=40, y_subdivisions=40, size=4.0)
grid = bpy.context.object
grid.location = (at.x, at.y, 0.0)
grid.modifiers.new("lines", "WIREFRAME").thickness = 0.004
bpy.ops.mesh.primitive_plane_add(size=4.0, location=(at.x, at.y, -0.002))

camera = bpy.data.cameras.new("side")
camera.type = "ORTHO"
camera.ortho_scale = 1.1
cam = bpy.data.objects.new("side", camera)
scene.collection.objects.link(cam)
cam.location = Vector((at.x + 2.5, at.y, 0.6))
cam.rotation_euler = (Vector((at.x, at.y, 0.12)) - cam.location).to_track_quat("-Z", "Y").to_euler()
scene.camera = cam
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.color_type = "OBJECT"
scene.render.resolution_x, scene.render.resolution_y = 1024, 768
for i, f in enumerate(frames, 1):
    scene.frame_set(f)
    scene.render.filepath = f"{out}-{i}.png"
    bpy.ops.render.render(write_still=True)
print("EIGENGAIT frames", frames, "left foot lowest at", low, tuple(round(v, 3) for v in at))
