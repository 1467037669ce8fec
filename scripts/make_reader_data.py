#!/usr/bin/python3
"""Writes tests/data/readers/: small files as real exporters write them, for tests/core/readers_test.cpp,
tests/imaging/surface_reconstruction_test.cpp and tests/cli/cli_test.py (case readers_*).

Deterministic, so re-running it reproduces the committed files byte for byte.
Usage: /usr/bin/python3 scripts/make_reader_data.py
"""
import base64
import json
import pathlib
import struct
import zipfile

OUT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data" / "readers"

CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
# Outward (counter-clockwise seen from outside) triangles of the unit cube, two per side.
CUBE_F = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
          (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def write(name, content):
    path = OUT / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())


# ------------------------------------------------------------------------------------------ glTF

def cube_buffer(stride_normals=False, index_type="I"):
    """Positions (optionally interleaved with zero normals, stride 24) then indices."""
    data = b""
    for p in CUBE_V:
        data += struct.pack("<3f", *p)
        if stride_normals:
            data += struct.pack("<3f", 0, 0, 1)
    while len(data) % 4:
        data += b"\0"
    index_offset = len(data)
    for f in CUBE_F:
        data += struct.pack("<3" + index_type, *f)
    while len(data) % 4:
        data += b"\0"
    return data, index_offset


def cube_gltf(buffer_uri, nodes, scene_nodes, stride_normals=False, index_type="I", byte_length=None,
              index_count=36, position_count=8):
    """One cube mesh, instanced by `nodes`; returns (json dict, binary buffer)."""
    data, index_offset = cube_buffer(stride_normals, index_type)
    component = {"B": 5121, "H": 5123, "I": 5125}[index_type]
    buffer = {"byteLength": len(data) if byte_length is None else byte_length}
    if buffer_uri is not None:
        buffer["uri"] = buffer_uri
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": index_offset},
             {"buffer": 0, "byteOffset": index_offset, "byteLength": len(data) - index_offset}]
    if stride_normals:
        views[0]["byteStride"] = 24
    attributes = {"POSITION": 0}
    accessors = [{"bufferView": 0, "componentType": 5126, "count": position_count, "type": "VEC3",
                  "min": [0, 0, 0], "max": [1, 1, 1]},
                 {"bufferView": 1, "componentType": component, "count": index_count, "type": "SCALAR"}]
    if stride_normals:
        accessors.append({"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 8, "type": "VEC3"})
        attributes["NORMAL"] = 2
    doc = {"asset": {"version": "2.0", "generator": "grainshape scripts/make_reader_data.py"},
           "scene": 0, "scenes": [{"nodes": scene_nodes}], "nodes": nodes,
           "meshes": [{"name": "cube", "primitives": [{"attributes": attributes, "indices": 1, "mode": 4}]}],
           "accessors": accessors, "bufferViews": views, "buffers": [buffer]}
    return doc, data


def glb(doc, data, pad_json=True):
    """GLB container (glTF 2.0 section 4.4); pad_json=False writes the JSON chunk unpadded, as an older
    Python exporter did."""
    text = json.dumps(doc, separators=(",", ":")).encode()
    if pad_json:
        while len(text) % 4:
            text += b" "
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if data is not None:
        body += struct.pack("<II", len(data), 0x004E4942) + data
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


# ------------------------------------------------------------------------------------------- 3MF

RELS = ('<?xml version="1.0" encoding="UTF-8"?>\n<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/'
        'relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" '
        'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>\n')
CONTENT_TYPES = ('<?xml version="1.0" encoding="UTF-8"?>\n<Types xmlns="http://schemas.openxmlformats.org/package/2006/'
                 'content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.'
                 'relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-'
                 '3dmodel+xml"/></Types>\n')


def zip_bytes(entries):
    """A zip archive with fixed timestamps (reproducible)."""
    import io
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in entries:
            info = zipfile.ZipInfo(name, date_time=(2024, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, text)
    return out.getvalue()


def three_mf(model_xml, rels=True):
    entries = [("[Content_Types].xml", CONTENT_TYPES)]
    if rels:
        entries.append(("_rels/.rels", RELS))
    entries.append(("3D/3dmodel.model", model_xml))
    return zip_bytes(entries)


def mesh_xml(vertices, faces, triangle_attrs=""):
    v = "".join(f'<vertex x="{x}" y="{y}" z="{z}"/>' for x, y, z in vertices)
    t = "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"{triangle_attrs}/>' for a, b, c in faces)
    return f"<mesh><vertices>{v}</vertices><triangles>{t}</triangles></mesh>"


def model(resources, build):
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<model unit="millimeter" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02" '
            'xmlns:m="http://schemas.microsoft.com/3dmanufacturing/material/2015/02">'
            f"<resources>{resources}</resources><build>{build}</build></model>\n")


def main():
    OUT.mkdir(parents=True, exist_ok=True)

    # ASCII PLY as MeshLab's VCG writes it: face lines carry values beyond the declared properties
    # (and one vertex line too).
    ply = ("ply\nformat ascii 1.0\ncomment VCGLIB generated\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n")
    for i, p in enumerate(CUBE_V):
        ply += " ".join(str(c) for c in p) + (" 0.5" if i == 3 else "") + " \n"
    for f in CUBE_F:
        ply += "3 " + " ".join(str(i) for i in f) + " 0 0 \n"
    write("vcg_extra_values.ply", ply)

    # OBJ with '\' line continuation, LF and CRLF.
    obj = "# unit cube, statements continued over lines\r\n"
    for x, y, z in CUBE_V:
        obj += f"v {x} \\\n{y} \\\r\n{z}\n"
    for a, b, c in CUBE_F:
        obj += f"f {a + 1} {b + 1}\\\r\n {c + 1}\r\n"
    write("continuation.obj", obj)

    # OBJ faces referring to normals and texture coordinates that are never defined.
    obj = "# unit cube; faces name vn and vt that the file never defines\n"
    obj += "".join(f"v {x} {y} {z}\n" for x, y, z in CUBE_V)
    for k, (a, b, c) in enumerate(CUBE_F):
        if k % 2 == 0:
            obj += f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}\n"
        else:
            obj += f"f {a + 1}/{a + 1}/{a + 1} {b + 1}/{b + 1}/{b + 1} {c + 1}/{c + 1}/{c + 1}\n"
    write("dangling_normals.obj", obj)

    # CloudCompare's ASCII export: x y z r g b a; and with a header naming normals among colours.
    pts = [(0.25 * i, 0.5 * (i % 3), 1.0 + 0.125 * (i % 5)) for i in range(12)]
    write("cloudcompare_rgba.xyz", "".join(f"{x} {y} {z} 200 {10 * i} 30 255\n" for i, (x, y, z) in enumerate(pts)))
    write("cloudcompare_rgb.xyz", "".join(f"{x} {y} {z} 200 {10 * i} 30\n" for i, (x, y, z) in enumerate(pts)))
    write("cloudcompare_header.xyz",
          "//X,Y,Z,R,G,B,Nx,Ny,Nz,Scalar_field\n" +
          "".join(f"{x},{y},{z},200,{10 * i},30,0,0,1,{0.5 * i}\n" for i, (x, y, z) in enumerate(pts)))

    # GLB with an unpadded JSON chunk; the cube under a translated, scaled node.
    doc, data = cube_gltf(None, [{"name": "moved", "translation": [10, 20, 30], "scale": [2, 2, 2], "mesh": 0}], [0])
    text = json.dumps(doc, separators=(",", ":")).encode()
    if len(text) % 4 == 0:  # make sure the chunk really is unpadded
        doc["asset"]["copyright"] = "x"
    write("unpadded_json.glb", glb(doc, data, pad_json=False))

    # glTF with a base64 data URI: node hierarchy with a matrix parent and a TRS child (rotation of 90
    # degrees about z), interleaved positions and normals (byteStride 24), uint8 indices; and a second
    # root instancing the mesh untransformed.
    s = 2 ** -0.5
    nodes = [{"name": "parent", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1], "children": [1]},
             {"name": "child", "rotation": [0, 0, s, s], "translation": [0, 3, 0], "mesh": 0},
             {"name": "plain", "mesh": 0}]
    doc, data = cube_gltf("", nodes, [0, 2], stride_normals=True, index_type="B")
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    write("hierarchy_data_uri.gltf", json.dumps(doc, indent=1) + "\n")

    # glTF with an external .bin buffer, uint16 indices, mirrored by a negative scale.
    doc, data = cube_gltf("external buffer.bin", [{"name": "mirrored", "scale": [-1, 1, 1], "mesh": 0}], [0],
                          index_type="H")
    doc["buffers"][0]["uri"] = "external%20buffer.bin"
    write("external_buffer.gltf", json.dumps(doc, indent=1) + "\n")
    write("external buffer.bin", data)

    # 3MF with the material extension (colour group, base materials on objects and triangles), an object
    # made of components and two build items with transforms.
    coloured = mesh_xml(CUBE_V, CUBE_F, ' pid="2" p1="0"')
    res = ('<basematerials id="1"><base name="Red" displaycolor="#FF0000FF"/></basematerials>'
           '<m:colorgroup id="2"><m:color color="#00A0E8FF"/></m:colorgroup>'
           f'<object id="3" type="model" pid="1" pindex="0" name="cube">{coloured}</object>'
           '<object id="4" type="model" name="pair"><components>'
           '<component objectid="3"/>'
           '<component objectid="3" transform="1 0 0 0 1 0 0 0 1 2 0 0"/>'
           '</components></object>'
           '<object id="5" type="support" name="support">' + mesh_xml(CUBE_V, CUBE_F) + '</object>')
    build = ('<item objectid="3" transform="0 1 0 -1 0 0 0 0 1 10 20 30"/>'
             '<item objectid="4" transform="2 0 0 0 2 0 0 0 2 0 0 -5"/>'
             '<item objectid="5"/>')
    write("materials_components.3mf", three_mf(model(res, build)))


if __name__ == "__main__":
    main()
