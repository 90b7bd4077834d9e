#!/usr/bin/env python3
"""Writes the broken-file corpus beside this script (see README.md). Run from anywhere:
python3 tests/data/bad/make_bad_files.py. Output is deterministic."""
import base64
import json
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))
chair = os.path.join(here, '..', 'meshes', 'kenney_chair.glb')


def write(name, data):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(here, name), 'wb') as f:
        f.write(data)


def triangle_gltf(extra=None, positions=None, indices=None, count=None, mode=4):
    """A one-triangle glTF with its buffer in a data: URI; `extra` is merged into the document."""
    pos = positions or [0, 0, 0, 1, 0, 0, 0, 1, 0]
    blob = struct.pack('<%df' % len(pos), *pos)
    idx = indices
    if idx is not None:
        blob += struct.pack('<%dH' % len(idx), *idx)
        blob += b'\0' * (-len(blob) % 4)
    doc = {
        'asset': {'version': '2.0'},
        'scene': 0,
        'scenes': [{'nodes': [0]}],
        'nodes': [{'mesh': 0}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0}, 'mode': mode}]}],
        'accessors': [{'bufferView': 0, 'componentType': 5126, 'type': 'VEC3',
                       'count': count if count is not None else len(pos) // 3}],
        'bufferViews': [{'buffer': 0, 'byteLength': len(pos) * 4}],
        'buffers': [{'byteLength': len(blob),
                     'uri': 'data:application/octet-stream;base64,' +
                            base64.b64encode(blob).decode()}],
    }
    if idx is not None:
        doc['bufferViews'].append({'buffer': 0, 'byteOffset': len(pos) * 4,
                                   'byteLength': len(idx) * 2})
        doc['accessors'].append({'bufferView': 1, 'componentType': 5123, 'type': 'SCALAR',
                                 'count': len(idx)})
        doc['meshes'][0]['primitives'][0]['indices'] = 1
    for key, value in (extra or {}).items():
        doc[key] = value
    return doc


def textured(uri):
    return triangle_gltf({'images': [{'uri': uri}], 'textures': [{'source': 0}],
                          'materials': [{'pbrMetallicRoughness':
                                         {'baseColorTexture': {'index': 0}}}]})


for ext in ('glb', 'gltf', 'obj', 'ply', 'off', 'stl'):
    write('empty.' + ext, b'')

glb = open(chair, 'rb').read()
write('truncated.glb', glb[:3000])
broken = bytearray(glb)
broken[28:34] = b'!!!!!!'  # inside the JSON chunk, which starts at byte 20
write('bad_json_chunk.glb', bytes(broken))
write('not_a_glb.glb', 'this is plain text, not a binary glTF\n')

write('bad_json.gltf', '{"asset": {"version": "2.0"}, "meshes": [{"primitives": [\n')
write('huge_count.gltf', json.dumps(triangle_gltf(count=1000000000)))
huge_buffer = triangle_gltf()
huge_buffer['buffers'][0]['byteLength'] = 10 ** 15
write('huge_buffer.gltf', json.dumps(huge_buffer))
write('index_out_of_range.gltf', json.dumps(triangle_gltf(indices=[0, 1, 7, 0])))
write('points_only.gltf', json.dumps(triangle_gltf(mode=0)))
cycle = triangle_gltf()
cycle['nodes'] = [{'mesh': 0, 'children': [1]}, {'children': [0]}]
write('node_cycle.gltf', json.dumps(cycle))
write('nan_position.gltf', json.dumps(triangle_gltf(positions=[0, 0, 0, float('nan'), 0, 0, 0, 1, 0])))
deep = triangle_gltf()
write('deep_nesting.gltf', json.dumps(deep)[:-1] + ', "extras": ' + '[' * 5000 + ']' * 5000 + '}')
sparse = triangle_gltf()
sparse['accessors'][0]['sparse'] = {
    'count': 1, 'indices': {'bufferView': 0, 'componentType': 5125},
    'values': {'bufferView': 0}}  # the index read is 0 here; next line makes it out of range
sparse['accessors'][0]['sparse']['indices']['byteOffset'] = 12  # float 1.0 = 0x3f800000
write('sparse_out_of_range.gltf', json.dumps(sparse))

write('uri_traversal.gltf', json.dumps(textured('../../etc/passwd')))
write('uri_absolute.gltf', json.dumps(textured('/etc/passwd')))
write('uri_percent_encoded.gltf', json.dumps(textured('%2E%2E/%2E%2E/etc/passwd')))
write('uri_file_scheme.gltf', json.dumps(textured('file:///etc/passwd')))
buffer_escape = triangle_gltf()
buffer_escape['buffers'][0]['uri'] = '../../../../etc/hostname'
write('buffer_traversal.gltf', json.dumps(buffer_escape))
# Legal: an image that is not an image. The model loads; the texture is dropped with a warning.
write('undecodable_image.gltf', json.dumps(textured(
    'data:image/png;base64,' + base64.b64encode(b'\x89PNG\r\n\x1a\n not really').decode())))

write('nan.obj', 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n')
write('inf.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n')
write('index_out_of_range.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n')
write('texcoord_out_of_range.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/3\n')
write('no_faces.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\n')
write('truncated.off', 'OFF\n100 50 0\n0 0 0\n1 0 0\n0 1 0\n')
# Legal: one edge shared by three triangles, and two triangles meeting at one vertex only.
write('non_manifold.obj', 'v 0 0 0\nv 0 0 1\nv 1 0 0\nv -1 0 0\nv 0 1 0\nv 2 2 2\nv 3 2 2\n'
      'f 1 2 3\nf 2 1 4\nf 1 2 5\nf 3 6 7\n')
# Legal: two separate tetrahedra.
write('islands.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\n'
      'f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\nf 5 7 6\nf 5 6 8\nf 6 7 8\nf 7 5 8\n')

tri = struct.pack('<12fH', 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
write('truncated.stl', b'binary stl'.ljust(80, b' ') + struct.pack('<I', 1000) + tri * 2)
cube = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
body = b''.join(struct.pack('<3f', *v) for v in cube)
body += b''.join(struct.pack('<B4i', 4, *f) for f in faces)
header = ('ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n'
          'property float y\nproperty float z\nelement face 6\n'
          'property list uchar int vertex_indices\nend_header\n').encode()
write('truncated.ply', header + body[:40])
write('face_index_out_of_range.ply', header + body[:-4] + struct.pack('<i', 99))

# Legal controls: they load, and the tests mutate them into many more broken files.
write('control_cube.ply', header + body)
write('control_cube_ascii.ply', 'ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n'
      'property float y\nproperty float z\nelement face 6\nproperty list uchar int vertex_indices\n'
      'end_header\n' + ''.join('%d %d %d\n' % v for v in cube) +
      ''.join('4 %d %d %d %d\n' % f for f in faces))
write('control_cube.off', 'OFF\n8 6 12\n' + ''.join('%d %d %d\n' % v for v in cube) +
      ''.join('4 %d %d %d %d\n' % f for f in faces))
tetra = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
stl = b'control tetrahedron'.ljust(80, b' ') + struct.pack('<I', 4)
for t in [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)]:
    stl += struct.pack('<3f', 0, 0, 0) + b''.join(struct.pack('<3f', *tetra[k]) for k in t) + b'\0\0'
write('control_tetra.stl', stl)
write('control_triangle.gltf', json.dumps(triangle_gltf(indices=[0, 1, 2, 0])))

# Odd but legal files as real writers produce them.
# Cyberware-style strips: one `tristrips` item, -1 restarting a strip, the second strip ending
# in a repeated vertex (a degenerate triangle that only pads). A 4 x 3 grid in the z = 0 plane,
# every triangle facing +z when the winding alternates as it should: 12 triangles.
grid = [(i, j, 0) for j in range(3) for i in range(4)]
def g(i, j):
    return 4 * j + i
strips = []
for r in range(2):
    for i in range(4):
        strips += [g(i, r + 1), g(i, r)]
    strips.append(-1)
strips[-1:] = [strips[-2], -1]
write('tristrips.ply', ('ply\nformat binary_little_endian 1.0\ncomment as Cyberware scans\n'
                        'element vertex %d\nproperty float x\nproperty float y\nproperty float z\n'
                        'element tristrips 1\nproperty list int int vertex_indices\nend_header\n'
                        % len(grid)).encode() +
      b''.join(struct.pack('<3f', *v) for v in grid) +
      struct.pack('<i', len(strips)) + struct.pack('<%di' % len(strips), *strips))
# Big-endian, with double positions, 16-bit colours, a property and elements Posable doesn't use,
# a face flag before the index list, and a list counted by a ushort.
be = ('ply\nformat binary_big_endian 1.0\nelement vertex 8\nproperty double x\n'
      'property double y\nproperty double z\nproperty ushort red\nproperty ushort green\n'
      'property ushort blue\nproperty float32 confidence\nelement material 1\n'
      'property uint8 shininess\nelement face 6\nproperty uchar flags\n'
      'property list uint16 uint32 vertex_indices\nelement edge 2\nproperty int vertex1\n'
      'property int vertex2\nend_header\n').encode()
be += b''.join(struct.pack('>3d3Hf', *v, 65535 * v[0], 0, 65535, 0.5) for v in cube)
be += struct.pack('>B', 7)
be += b''.join(struct.pack('>BH4I', 1, 4, *f) for f in faces)
be += struct.pack('>4i', 0, 1, 1, 3)
write('big_endian_doubles.ply', be)
# MeshLab's per-corner texture coordinates: each face's corners get their own (u, v).
write('corner_texcoords.ply', 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n'
      'property float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\n'
      'property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n'
      '3 0 1 2 6 0 0 0.5 0 0.5 0.5\n3 0 2 3 6 0.5 0.5 1 1 0.5 1\n')
# Two objects whose faces count back from the latest vertex (`f -3 -2 -1`), a material library
# whose name has spaces, a face continued onto the next line with a backslash, comments after
# data, and `v/vt/vn` corners.
write('negative_indices.obj',
      '# written with relative indices\nmtllib my model.mtl\no left\n'
      'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0  # a comment after data\n'
      'vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl wood grain\ns off\n'
      'f -4/-4/-1 -3/-3/-1 -2/-2/-1 \\\n  -1/-1/-1\n'
      'o right\ng part two\nv 5 0 0\nv 6 0 0\nv 6 1 0\nf -3 -2 -1\nf 5 6 -1\n')
# Binary STL whose 80-byte header starts with "solid" and even says "facet", as several CAD
# programs write it; its size is exactly what the triangle count says.
misleading = b'solid Part1 facet normals exported by a CAD program'.ljust(80, b' ')
misleading += struct.pack('<I', 4)
for t in [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)]:
    misleading += struct.pack('<3f', 0, 0, 0)
    misleading += b''.join(struct.pack('<3f', *tetra[k]) for k in t) + b'\0\0'
write('binary_says_solid.stl', misleading)
# ASCII STL with CRLF line ends, two solids, indentation and exponents.
text = ''
for name, dx in (('first one', 0), ('second', 5)):
    text += 'solid %s\r\n' % name
    for t in [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)]:
        text += '  facet normal 0.000000e+00 0.000000e+00 -1.000000e+00\r\n    outer loop\r\n'
        for k in t:
            text += '      vertex %e %e %e\r\n' % (tetra[k][0] + dx, tetra[k][1], tetra[k][2])
        text += '    endloop\r\n  endfacet\r\n'
    text += 'endsolid %s\r\n' % name
write('ascii_two_solids.stl', text)
# Geomview colours as 0-255 integers with alpha.
write('colour_cube.off', 'COFF\n8 6 0\n' +
      ''.join('%d %d %d %d %d %d 255\n' % (v + (255 * v[0], 0, 255)) for v in cube) +
      ''.join('4 %d %d %d %d\n' % f for f in faces))

# Broken ones that the readers must refuse with a reason.
write('strip_index_out_of_range.ply',
      ('ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n'
       'property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n'
       '0 0 0\n1 0 0\n0 1 0\n5 0 1 2 -1 7\n'))
write('list_past_end.ply', header.replace(b'element face 6', b'element face 1') +
      body[:96] + struct.pack('<B', 200) + struct.pack('<3i', 0, 1, 2))
write('unknown_type.ply', 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\n'
      'property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n')
write('vertex_count_past_end.ply', 'ply\nformat ascii 1.0\nelement vertex 2000000000\n'
      'property float x\nproperty float y\nproperty float z\nelement face 1\n'
      'property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n')
write('zero_index.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n')
write('bad_vertex.stl', 'solid broken\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n'
      'vertex 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid broken\n')

# glTF extensions Posable can't read, and ones it reads.
write('draco_required.gltf', json.dumps(triangle_gltf({
    'extensionsUsed': ['KHR_draco_mesh_compression'],
    'extensionsRequired': ['KHR_draco_mesh_compression']})))
draco = triangle_gltf({'extensionsUsed': ['KHR_draco_mesh_compression']})
del draco['accessors'][0]['bufferView']  # the positions live only in the Draco stream
draco['meshes'][0]['primitives'][0]['extensions'] = {
    'KHR_draco_mesh_compression': {'bufferView': 0, 'attributes': {'POSITION': 0}}}
write('draco_without_fallback.gltf', json.dumps(draco))
meshopt = triangle_gltf({'extensionsUsed': ['EXT_meshopt_compression']})
meshopt['buffers'].append({'byteLength': 36, 'extensions': {'EXT_meshopt_compression':
                                                             {'fallback': True}}})
meshopt['bufferViews'][0] = {'buffer': 1, 'byteLength': 36, 'extensions': {
    'EXT_meshopt_compression': {'buffer': 0, 'byteLength': 20, 'byteStride': 12, 'count': 3,
                                'mode': 'ATTRIBUTES'}}}
write('meshopt_fallback_only.gltf', json.dumps(meshopt))
# Quantized positions (KHR_mesh_quantization): normalized shorts, scaled back by the node.
qpos = [0, 0, 0, 32767, 0, 0, 0, 32767, 0]
qblob = struct.pack('<9h', *qpos) + b'\0\0'
quantized = {
    'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': [0]}],
    'extensionsUsed': ['KHR_mesh_quantization'], 'extensionsRequired': ['KHR_mesh_quantization'],
    'nodes': [{'mesh': 0, 'scale': [2, 2, 2]}],
    'meshes': [{'primitives': [{'attributes': {'POSITION': 0}}]}],
    'accessors': [{'bufferView': 0, 'componentType': 5122, 'normalized': True, 'type': 'VEC3',
                   'count': 3, 'min': [0, 0, 0], 'max': [32767, 32767, 0]}],
    'bufferViews': [{'buffer': 0, 'byteLength': 18}],
    'buffers': [{'byteLength': len(qblob), 'uri': 'data:application/octet-stream;base64,' +
                 base64.b64encode(qblob).decode()}]}
write('quantized.gltf', json.dumps(quantized))


def png(width, height, depth, colour, raw_rows, plte=b'', trns=b''):
    """A PNG from unfiltered rows (filter byte 0 added here)."""
    import zlib

    def chunk(kind, data):
        return (struct.pack('>I', len(data)) + kind + data +
                struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff))
    ihdr = struct.pack('>IIBBBBB', width, height, depth, colour, 0, 0, 0)
    raw = b''.join(b'\0' + r for r in raw_rows)
    out = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr)
    if plte:
        out += chunk(b'PLTE', plte)
    if trns:
        out += chunk(b'tRNS', trns)
    return out + chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')


def textured_with(png_bytes, extra=None):
    doc = triangle_gltf({'images': [{'uri': 'data:image/png;base64,' +
                                     base64.b64encode(png_bytes).decode()}],
                         'textures': [{'source': 0}],
                         'materials': [{'pbrMetallicRoughness':
                                        {'baseColorTexture': {'index': 0}}}]})
    doc['meshes'][0]['primitives'][0]['material'] = 0
    for key, value in (extra or {}).items():
        doc[key] = value
    return doc


# 16-bit RGB, 2 x 1: (0x1234, 0x8000, 0xffff) and (0, 0x00ff, 0x0100).
png16 = png(2, 1, 16, 2, [struct.pack('>6H', 0x1234, 0x8000, 0xffff, 0, 0x00ff, 0x0100)])
write('texture_png16.gltf', json.dumps(textured_with(png16)))
# A palette PNG, 2 x 2, 4 bits per index, the third entry half transparent.
palette = bytes([255, 0, 0, 0, 255, 0, 0, 0, 255])
png_palette = png(2, 2, 4, 3, [bytes([0x01]), bytes([0x20])], plte=palette,
                  trns=bytes([255, 255, 128]))
write('texture_palette.gltf', json.dumps(textured_with(png_palette)))
# A PNG whose header is sound (4 x 4 RGBA) but whose pixel data is not zlib: the size reads, the
# pixels do not. The model loads; the texture is dropped with a warning where it is decoded.
corrupt = png(4, 4, 8, 6, [bytes(16)] * 4)
idat = corrupt.index(b'IDAT') - 4
corrupt = corrupt[:idat] + struct.pack('>I', 12) + b'IDAT' + b'not zlib at ' + b'\0\0\0\0' + \
    corrupt[corrupt.index(b'IEND') - 4:]
write('texture_corrupt_pixels.gltf', json.dumps(textured_with(corrupt)))
# Basis Universal textures (KTX2), required: the model loads, the texture is left out.
basisu = textured_with(png16, {'extensionsUsed': ['KHR_texture_basisu'],
                               'extensionsRequired': ['KHR_texture_basisu']})
basisu['textures'] = [{'extensions': {'KHR_texture_basisu': {'source': 0}}}]
basisu['images'][0] = {'uri': 'data:image/ktx2;base64,' + base64.b64encode(b'\xabKTX 20\xbb').decode()}
write('texture_basisu.gltf', json.dumps(basisu))
