# Blender's automatic weights (bone heat) alone, on a mesh and the joints posable-rig chose for it.
#
#   blender -b --factory-startup -noaudio --python-exit-code 1 -P blender_weights.py -- \
#       MESH REPORT.json
#
# One bone per joint: its head at the joint, its tail at the mean of its children (a leaf points
# on from its parent by its radius), parented as the joints are, so Blender solves for as many
# bones as posable-rig has joints. Prints "blender_weights_seconds S" for the parenting with
# automatic weights only (not the import or start-up).
import json
import os
import sys
import time

import bpy
from mathutils import Vector

# Only Blender's glTF importer needs numpy, which Debian's Blender takes from the system
# (python3-numpy), and Debian's Blender 3.4 importer still uses numpy.bool, which numpy 1.24
# removed.
try:
    import numpy
except ImportError:
    numpy = None
if numpy is not None and "bool" not in numpy.__dict__:
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
mesh_path, report_path = args[0], args[1]
with open(report_path) as f:
    joints = json.load(f)["joints"]

bpy.ops.wm.read_factory_settings(use_empty=True)
ext = os.path.splitext(mesh_path)[1].lower()
# Keep the file's own coordinates (the joints are in them): no axis conversion where the importer
# allows it; glTF is always turned from +Y up to +Z up, so the joints are turned the same way.
convert = lambda p: Vector(p)
if ext == ".obj":
    bpy.ops.wm.obj_import(filepath=mesh_path, forward_axis="Y", up_axis="Z")
elif ext == ".ply":
    bpy.ops.import_mesh.ply(filepath=mesh_path)
elif ext == ".stl":
    bpy.ops.import_mesh.stl(filepath=mesh_path, axis_forward="Y", axis_up="Z")
elif ext in (".glb", ".gltf"):
    if numpy is None:
        sys.exit("blender_weights.py: Blender's glTF importer needs numpy (Debian: python3-numpy)")
    bpy.ops.import_scene.gltf(filepath=mesh_path)
    convert = lambda p: Vector((p[0], -p[2], p[1]))
else:
    sys.exit("blender_weights.py: cannot import " + ext)

meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
if not meshes:
    sys.exit("blender_weights.py: no mesh in " + mesh_path)
for o in bpy.context.scene.objects:
    o.select_set(o.type == "MESH")
bpy.context.view_layer.objects.active = meshes[0]
if len(meshes) > 1:
    bpy.ops.object.join()
mesh = bpy.context.view_layer.objects.active
# Bake object transforms (glTF nodes) into the vertices, where the joints are.
bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)

armature_data = bpy.data.armatures.new("rig")
armature = bpy.data.objects.new("rig", armature_data)
bpy.context.scene.collection.objects.link(armature)
bpy.ops.object.select_all(action="DESELECT")
bpy.context.view_layer.objects.active = armature
armature.select_set(True)
bpy.ops.object.mode_set(mode="EDIT")
heads = [convert(j["position"]) for j in joints]
children = [[] for _ in joints]
for i, j in enumerate(joints):
    if j["parent"] >= 0:
        children[j["parent"]].append(i)
bones = []
for i, j in enumerate(joints):
    bone = armature_data.edit_bones.new("joint_%d" % i)
    head = heads[i]
    if children[i]:
        tail = sum((heads[c] for c in children[i]), Vector()) / len(children[i])
    elif j["parent"] >= 0:
        away = head - heads[j["parent"]]
        tail = head + away.normalized() * max(j["radius"], 1e-4) if away.length > 0 else None
    else:
        tail = None
    if tail is None or (tail - head).length < 1e-6:
        tail = head + Vector((0, 0, max(j["radius"], 1e-3)))
    bone.head, bone.tail = head, tail
    bones.append(bone)
for i, j in enumerate(joints):
    if j["parent"] >= 0:
        bones[i].parent = bones[j["parent"]]
bpy.ops.object.mode_set(mode="OBJECT")

bpy.ops.object.select_all(action="DESELECT")
mesh.select_set(True)
armature.select_set(True)
bpy.context.view_layer.objects.active = armature
start = time.perf_counter()
bpy.ops.object.parent_set(type="ARMATURE_AUTO")
seconds = time.perf_counter() - start
print("blender_weights_seconds %.6f bones %d vertices %d" %
      (seconds, len(armature_data.bones), len(mesh.data.vertices)))
