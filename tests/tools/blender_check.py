# Opens a posed, skinned GLB in Blender as a person would (File > Import > glTF 2.0, default
# options) and checks what they would see: the armature's bones point along the skeleton (each
# bone with one child ends where that child starts), and the mesh shows the pose (every vertex,
# after the armature deforms it, sits where the baked export of the same pose has it).
# Prints a JSON summary; exits 1 when a check fails, 2 when a file won't import.
# Usage: blender -b --factory-startup --python blender_check.py -- POSED.glb BAKED.glb
import json
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 importer still uses numpy.bool, which its numpy (1.24) no longer has.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def import_glb(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    try:
        bpy.ops.import_scene.gltf(filepath=path)
    except Exception as e:  # the importer raises on files it cannot read
        print(f"{path}: Blender could not import it ({e})", file=sys.stderr)
        sys.exit(2)
    return list(bpy.context.scene.objects)


def world_vertices(objects):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    out = []
    for o in sorted((o for o in objects if o.type == "MESH"), key=lambda o: o.name):
        evaluated = o.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        out.append([tuple(evaluated.matrix_world @ v.co) for v in mesh.vertices])
        evaluated.to_mesh_clear()
    return out


args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(args) != 2:
    print("usage: blender -b --python blender_check.py -- POSED.glb BAKED.glb", file=sys.stderr)
    sys.exit(2)
posed_path, baked_path = args

failures = []
objects = import_glb(posed_path)
armatures = [o for o in objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    failures.append(f"{len(armatures)} armatures")
bones = list(armatures[0].data.bones) if armatures else []
worst_tail = 0.0
size = 0.0
for bone in bones:
    size = max(size, bone.head_local.length)
for bone in bones:
    if len(bone.children) == 1:
        worst_tail = max(worst_tail, (bone.tail_local - bone.children[0].head_local).length)
if bones and worst_tail > 1e-3 * max(size, 1e-9):
    failures.append(f"a bone's tail is {worst_tail} away from its only child")
posed = world_vertices(objects)

baked = world_vertices(import_glb(baked_path))
worst_vertex = 0.0
if [len(m) for m in posed] != [len(m) for m in baked]:
    failures.append("the posed and baked files have different meshes")
else:
    for a, b in zip(posed, baked):
        for p, q in zip(a, b):
            worst_vertex = max(worst_vertex, max(abs(p[i] - q[i]) for i in range(3)))
extent = max((abs(c) for m in baked for v in m for c in v), default=1.0)
if worst_vertex > 1e-4 * max(extent, 1e-9):
    failures.append(f"the pose Blender shows is off by {worst_vertex}")

print(json.dumps({"file": posed_path, "bones": len(bones), "worst_tail": worst_tail,
                  "worst_vertex": worst_vertex, "extent": extent, "failures": failures}))
sys.exit(1 if failures else 0)
