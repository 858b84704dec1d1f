# Shared by the Blender scripts here: the script's arguments after "--", and a GLB imported into
# an empty scene as an animator would (the scene at the file's fps first, since the importer
# turns key times into frames at the scene's rate).
import sys

import bpy
import numpy

# Blender 3.4's glTF add-on still says numpy.bool, which numpy 1.24 (Debian 12) removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def args():
    return sys.argv[sys.argv.index("--") + 1 :]


def open_glb(path, fps):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = int(fps), 1.0
    bpy.ops.import_scene.gltf(filepath=path)
    return scene
