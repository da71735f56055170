"""STL reading and writing (mastercurve.io.stl), no LIGGGHTS.  Coordinates read back from ASCII are
compared exactly (17 digits give the same double); binary files hold float32, compared to float32."""

import struct

import numpy as np
import pytest

from mastercurve.io.stl import StlError, plane_triangles, read_stl, write_stl

from conftest import DECKS

MESHES = DECKS / "meshes"


def test_ascii_round_trip_is_exact(tmp_path):
    tri = plane_triangles((-0.01, 0.01), (-0.02, 0.03), 0.1)
    tri[0, 0, 0] = 1 / 3  # not representable in few digits
    mesh = read_stl(write_stl(tmp_path / "p.stl", tri, name="p"))
    assert mesh.format == "ascii" and mesh.name == "p" and mesh.n_triangles == 2
    assert np.array_equal(mesh.triangles, tri)


def test_binary_round_trip_is_float32(tmp_path):
    tri = plane_triangles((-0.01, 0.01), (-0.01, 0.01), 0.0)
    mesh = read_stl(write_stl(tmp_path / "p.stl", tri, name="bin", binary=True))
    assert mesh.format == "binary" and mesh.name == "bin"
    assert np.array_equal(mesh.triangles, tri.astype(np.float32).astype(np.float64))


def test_plane_normals_and_fixtures():
    floor = read_stl(MESHES / "floor.stl")
    assert np.array_equal(floor.normals(), [[0.0, 0.0, 1.0]] * 2)
    assert read_stl(MESHES / "floor_binary.stl").format == "binary"
    chute = read_stl(MESHES / "chute.stl")
    # inclined 30 degrees about y: normal (sin 30, 0, cos 30) (1e-15: round-off)
    assert chute.normals()[0] == pytest.approx([0.5, 0.0, np.sqrt(3) / 2], abs=1e-15)
    assert read_stl(MESHES / "hopper.stl").n_triangles == 8


@pytest.mark.parametrize("name, content, message", [
    ("mesh.txt", b"solid x\nendsolid x\n", r"name ends in 'stl'"),
    ("text.stl", b"this file is a README, not a mesh\n", r"neither an ASCII STL"),
    ("zero.stl", b"\0" * 80 + struct.pack("<I", 0), r"0 facets"),
    ("short.stl", b"\0" * 80 + struct.pack("<I", 3) + b"\0" * 100, r"needs 234 bytes, the file has 184"),
    ("four.stl", b"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
                 b"endloop\nendfacet\nendsolid a\n", r"line 2: facet with 4 vertices"),
    ("nan.stl", b"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n", r"line 4: vertex coordinate 'nan'"),
    ("huge.stl", b"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1e300\n", r"line 4: .*beyond 1e\+30"),
    ("junk.stl", b"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n", r"line 4: vertex coordinates"),
    ("open.stl", b"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", r"ends inside a facet"),
    ("empty.stl", b"solid a\nendsolid a\n", r"no facets"),
    ("word.stl", b"solid a\nfacet normal 0 0 1\nbanana\n", r"line 3: 'banana' is not an STL keyword"),
    ("binsolid.stl", b"solid exported " + b"\0" * 65 + struct.pack("<I", 1) + b"\xff" * 50, r"binary STL whose header"),
])
def test_bad_files_name_the_problem(tmp_path, name, content, message):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(StlError, match=message):
        read_stl(path)


def test_missing_and_unreadable(tmp_path):
    with pytest.raises(StlError, match=r"no such file"):
        read_stl(tmp_path / "gone.stl")
    (tmp_path / "dir.stl").mkdir()
    with pytest.raises(StlError, match=r"not a file"):
        read_stl(tmp_path / "dir.stl")


def test_writer_refuses_what_liggghts_cannot_read(tmp_path):
    tri = plane_triangles((0, 1), (0, 1))
    with pytest.raises(ValueError, match=r"must not begin with 'solid'"):
        write_stl(tmp_path / "a.stl", tri, name="solid_thing", binary=True)
    with pytest.raises(ValueError, match=r"one word"):
        write_stl(tmp_path / "a.stl", tri, name="two words")
    with pytest.raises(ValueError, match=r"shape \(n, 3, 3\)"):
        write_stl(tmp_path / "a.stl", np.zeros((0, 3, 3)))
