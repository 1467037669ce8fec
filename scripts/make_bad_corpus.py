#!/usr/bin/python3
"""Writes the bad-input corpus tests/data/bad/ used by tests/core/bad_input_test.cpp.

Deterministic (seeded), so re-running it reproduces the committed files byte for byte.
Usage: /usr/bin/python3 scripts/make_bad_corpus.py
"""
import json
import pathlib
import random
import struct
import sys
import zlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import make_reader_data as readers  # noqa: E402  (glTF, GLB and 3MF builders)

OUT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data" / "bad"

CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
# Outward (counter-clockwise seen from outside) triangles of the unit cube, two per side.
CUBE_F = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
          (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]  # outward


def obj(vertices, faces, comment):
    lines = [f"# {comment}"]
    lines += [f"v {x} {y} {z}" for x, y, z in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def binary_stl(triangles, count=None):
    header = b"grainshape bad-input corpus".ljust(80, b" ")
    data = header + struct.pack("<I", len(triangles) if count is None else count)
    for tri in triangles:
        data += struct.pack("<3f", 0, 0, 0)
        for p in tri:
            data += struct.pack("<3f", *p)
        data += struct.pack("<H", 0)
    return data


def claiming_zip(name, body, size, packed):
    """A zip archive with one stored entry whose local and central headers claim `size` bytes from
    `packed` compressed ones (the CRC is the real body's)."""
    crc = zlib.crc32(body)
    n = name.encode()
    z = struct.pack("<IHHHHHIIIHH", 0x04034B50, 20, 0, 0, 0, 0x21, crc, packed, size, len(n), 0) + n + body
    central = len(z)
    z += struct.pack("<IHHHHHHIIIHHHHHII", 0x02014B50, 20, 20, 0, 0, 0, 0x21, crc, packed, size, len(n),
                     0, 0, 0, 0, 0, 0) + n
    return z + struct.pack("<IHHHHIIH", 0x06054B50, 0, 0, 1, 1, len(z) - central, central, 0)


def write(name, content):
    path = OUT / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    rng = random.Random(20240601)

    write("empty.stl", b"")
    # 10 triangles promised, 4 present.
    tris = [((0, 0, i), (1, 0, i), (0, 1, i)) for i in range(4)]
    write("truncated_binary.stl", binary_stl(tris, count=10))
    write("garbage.bin.stl", bytes(rng.randrange(256) for _ in range(1000)))
    write("garbage.obj", bytes(rng.randrange(256) for _ in range(1000)))
    write("missing_endloop.stl",
          "solid broken\n"
          "  facet normal 0 0 1\n"
          "    outer loop\n"
          "      vertex 0 0 0\n"
          "      vertex 1 0 0\n"
          "      vertex 0 1 0\n"
          "  endfacet\n"
          "endsolid broken\n")
    write("malformed_number.stl",
          "solid broken\n"
          "  facet normal 0 0 1\n"
          "    outer loop\n"
          "      vertex 0 0 0\n"
          "      vertex 1.0.0 0 0\n"
          "      vertex 0 1 0\n"
          "    endloop\n"
          "  endfacet\n"
          "endsolid broken\n")
    write("missing_endsolid.stl",
          "solid broken\n"
          "  facet normal 0 0 1\n"
          "    outer loop\n"
          "      vertex 0 0 0\n"
          "      vertex 1 0 0\n"
          "      vertex 0 1 0\n"
          "    endloop\n"
          "  endfacet\n")
    write("nan_coordinate.obj",
          "# vertex 3 (0-based) is NaN\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 1\nf 1 2 3\nf 1 2 4\n")
    write("inf_coordinate.ply",
          "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
          "0 0 0\n1 0 0\n0 inf 0\n0 0 1\n3 0 1 2\n3 0 1 3\n")
    write("two_vertex_face.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")
    write("single_triangle.stl", binary_stl([((0, 0, 0), (1, 0, 0), (0, 1, 0))]))
    write("collinear.obj", obj([(0, 0, 0), (1, 0, 0), (2, 0, 0)], [(0, 1, 2)], "three collinear vertices"))
    write("duplicated_faces.obj", obj(TET_V, TET_F + TET_F[:2], "tetrahedron with two faces repeated"))
    write("inverted_orientation.obj",
          obj(TET_V, [(a, c, b) for a, b, c in TET_F], "closed tetrahedron, every face reversed (inward)"))
    inner = [(0.25 + 0.5 * x, 0.25 + 0.5 * y, 0.25 + 0.5 * z) for x, y, z in CUBE_V]
    write("nested_shells.obj",
          obj(CUBE_V + inner, CUBE_F + [(a + 8, c + 8, b + 8) for a, b, c in CUBE_F],
              "unit cube with an inverted half-size cube inside (a hollow shell)"))
    write("open_mesh.obj", obj(CUBE_V, CUBE_F[2:], "unit cube without its bottom side"))
    write("non_manifold_edge.obj",
          obj([(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)], [(0, 1, 2), (1, 0, 3), (0, 1, 4)],
              "three triangles sharing the edge 1-2"))
    write("huge_count.stl", binary_stl([], count=2_000_000_000))
    write("huge_count.ply",
          "ply\nformat ascii 1.0\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\n")
    write("huge_count_binary.ply",
          b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          b"property float z\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\n"
          + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0))
    write("huge_count.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n")
    write("index_out_of_range.obj", "# face refers to vertex 9 of 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    write("index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    write("no_faces.obj", "# vertices only\nv 0 0 0\nv 1 0 0\nv 0 1 0\n")
    write("unknown_extension.xyzzy", "this is neither a mesh nor anything assimp knows\n")

    # glTF / GLB / 3MF (our own readers).
    doc, data = readers.cube_gltf(None, [{"mesh": 0}], [0])
    good = readers.glb(doc, data)
    write("truncated.glb", good[:len(good) // 2])  # the header's length is the whole file's
    chunk = bytearray(good)
    struct.pack_into("<I", chunk, 12, 1_000_000)  # JSON chunk length beyond the file
    struct.pack_into("<I", chunk, 8, len(chunk))
    write("chunk_beyond_file.glb", bytes(chunk))
    doc, data = readers.cube_gltf(None, [{"mesh": 0}], [0], position_count=9)  # 9 positions, 8 stored
    write("accessor_out_of_bounds.glb", readers.glb(doc, data))
    doc, data = readers.cube_gltf(None, [{"mesh": 0}], [0])
    data = data[:-4] + struct.pack("<I", 8)  # the last index names vertex 8 of 8
    write("index_out_of_range.glb", readers.glb(doc, data))
    doc, data = readers.cube_gltf("missing.bin", [{"mesh": 0}], [0])
    write("missing_buffer.gltf", json.dumps(doc) + "\n")
    no_vertices = readers.model('<object id="1" type="model"><mesh><triangles><triangle v1="0" v2="1" v3="2"/>'
                                '</triangles></mesh></object>', '<item objectid="1"/>')
    write("missing_vertices.3mf", readers.three_mf(no_vertices))
    write("not_a_3mf.3mf", readers.zip_bytes([("readme.txt", "a zip archive, but no 3D model in it\n")]))
    write("not_a_zip.3mf", "solid this is text, not a zip archive\n")

    # Found with the libFuzzer harnesses (fuzz/, docs/core.md "Fuzzing"); they read fine now.
    # Binary PLY with an element of 2^63 - 1 entries and no properties: the reader looped over them.
    write("zero_property_element.ply",
          b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          b"property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
          b"element pad 9223372036854775807\nend_header\n"
          + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2))
    # XYZ header naming nx and ny but no nz: the reader took the column after ny (past the last value).
    write("header_without_nz.xyz", "# x y z nx ny\n1 2 3 4 5\n")
    # Instancing bombs (found by review while writing the harnesses): a few KiB that expand to billions
    # of vertices. 3MF: a tetrahedron, 1000 x 1000 x 500 times through nested components.
    tet = readers.mesh_xml(TET_V, TET_F)
    resources = f'<object id="1" type="model">{tet}</object>'
    for level, n in ((2, 1000), (3, 1000), (4, 500)):
        components = "".join(f'<component objectid="{level - 1}"/>' for _ in range(n))
        resources += f'<object id="{level}" type="model"><components>{components}</components></object>'
    write("component_bomb.3mf", readers.three_mf(readers.model(resources, '<item objectid="4"/>')))
    # glTF: 2000 uint8 positions, in 92 primitives of one mesh, instanced by 92 nodes (34 million vertices).
    positions = b"".join(struct.pack("<3B", i % 7, (i // 7) % 11, i // 77) for i in range(2000))
    doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(positions)}],
           "bufferViews": [{"buffer": 0, "byteLength": len(positions)}],
           "accessors": [{"bufferView": 0, "componentType": 5121, "count": 2000, "type": "VEC3"}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}] * 92}],
           "nodes": [{"mesh": 0}] * 92, "scenes": [{"nodes": list(range(92))}], "scene": 0}
    write("instance_bomb.glb", readers.glb(doc, positions))
    # A 138-byte zip whose model entry claims 1 GiB (stored): the reader allocated 1 GiB before reading.
    write("claims_huge_entry.3mf", claiming_zip("3D/3dmodel.model", b"<model/>", 1 << 30, 1 << 30))


if __name__ == "__main__":
    main()
