"""Meshes from arrays and files: round trips through every format and through
meshio, and bad input raising ValueError with a clear message."""
import numpy as np
import pytest

import tetopt

FORMATS = [".mesh", ".msh", ".vtk", ".vtu", ".node"]


def unit_cube():
    """The cube [0,1]^3 as five positively oriented tets."""
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                       [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=np.float64)
    tets = np.array([[0, 1, 3, 4], [1, 2, 3, 6], [1, 4, 5, 6], [3, 6, 7, 4], [1, 3, 4, 6]])
    return points, tets


def same_mesh(a, b):
    assert np.array_equal(a.points, b.points)
    assert np.array_equal(a.tets, b.tets)
    assert np.array_equal(a.region_tags, b.region_tags)
    # Boundary faces may come back in another order and rotation.
    def faces(m):
        return sorted((tuple(sorted(f)), t) for f, t in zip(m.boundary_faces.tolist(), m.boundary_tags.tolist()))
    assert faces(a) == faces(b)


def test_mesh_from_arrays_keeps_the_arrays():
    points, tets = unit_cube()
    m = tetopt.Mesh(points, tets, region_tags=np.arange(5))
    assert m.num_points == 8 and m.num_tets == 5
    assert np.array_equal(m.points, points)
    assert np.array_equal(m.tets, tets)
    assert m.points.dtype == np.float64 and m.tets.dtype == np.int64
    assert np.array_equal(m.region_tags, np.arange(5))
    assert m.boundary_faces.shape == (12, 3)
    assert tetopt.quality(m)["tets"] == 5


def test_arrays_are_copies():
    points, tets = unit_cube()
    m = tetopt.Mesh(points, tets)
    p = m.points
    p[0] = 99.0
    points[1] = 42.0
    assert np.array_equal(m.points[0], [0, 0, 0]) and np.array_equal(m.points[1], [1, 0, 0])


def test_int32_and_strided_input():
    points, tets = unit_cube()
    wide = np.zeros((8, 6))
    wide[:, ::2] = points
    m = tetopt.Mesh(wide[:, ::2], tets.astype(np.int32))
    assert np.array_equal(m.points, points) and np.array_equal(m.tets, tets)


def test_negative_mesh_is_flipped():
    points, tets = unit_cube()
    m = tetopt.Mesh(points, tets[:, [1, 0, 2, 3]])
    assert m.flipped
    assert tetopt.quality(m)["volume"] == pytest.approx(1.0, rel=1e-15)


@pytest.mark.parametrize("ext", FORMATS)
def test_round_trip_through_every_format(rand1, tmp_path, ext):
    m = tetopt.read(rand1)
    path = str(tmp_path / ("out" + ext))
    tetopt.write(m, path)
    same_mesh(m, tetopt.read(path))


def test_round_trip_gmsh22(rand1, tmp_path):
    m = tetopt.read(rand1)
    path = str(tmp_path / "out.msh")
    tetopt.write(m, path, gmsh22=True)
    assert open(path).read().startswith("$MeshFormat\n2.2")
    same_mesh(m, tetopt.read(path))


@pytest.mark.parametrize("ext", [".mesh", ".msh", ".vtk", ".vtu"])
def test_hex_round_trip(hexgrid, tmp_path, ext):
    h = tetopt.read(hexgrid)
    assert isinstance(h, tetopt.HexMesh)
    path = str(tmp_path / ("out" + ext))
    tetopt.write(h, path)
    back = tetopt.read(path)
    assert np.array_equal(h.points, back.points) and np.array_equal(h.hexes, back.hexes)
    rebuilt = tetopt.HexMesh(h.points, h.hexes)
    assert tetopt.quality(rebuilt)["hexes"] == h.num_hexes


def test_round_trip_through_meshio(rand1, tmp_path):
    meshio = pytest.importorskip("meshio")
    m = tetopt.read(rand1)
    mm = m.to_meshio()
    assert [b.type for b in mm.cells] == ["triangle", "tetra"]
    same_mesh(m, tetopt.from_meshio(mm))
    # Through files that meshio writes and tetopt reads, and back.
    # meshio writes ASCII VTU coordinates with 12 significant digits, Medit and Gmsh with 17.
    for name, kwargs, tolerance in (("via.vtu", {"binary": False}, 1e-11), ("via.mesh", {}, 0.0),
                                    ("via.msh", {"file_format": "gmsh22", "binary": False}, 0.0)):
        path = str(tmp_path / name)
        meshio.write(path, mm, **kwargs)
        back = tetopt.read(path)
        assert np.abs(back.points - m.points).max() <= tolerance, name
        assert np.array_equal(back.tets, m.tets), name
    path = str(tmp_path / "tetopt.vtu")
    tetopt.write(m, path)
    same_mesh(m, tetopt.from_meshio(meshio.read(path)))
    medit = str(tmp_path / "tags.mesh")
    meshio.write(medit, mm)  # the tags as Medit refs
    assert np.array_equal(tetopt.read(medit).region_tags, m.region_tags)


def test_hex_through_meshio(hexgrid):
    pytest.importorskip("meshio")
    h = tetopt.read(hexgrid)
    back = tetopt.from_meshio(h.to_meshio())
    assert isinstance(back, tetopt.HexMesh)
    assert np.array_equal(back.points, h.points) and np.array_equal(back.hexes, h.hexes)


def bad(match, *args, **kwargs):
    with pytest.raises(ValueError, match=match):
        tetopt.Mesh(*args, **kwargs)


def test_bad_arrays_raise_value_error():
    points, tets = unit_cube()
    nan = points.copy()
    nan[3, 1] = np.nan
    bad("non-finite|NaN|nan", nan, tets)
    high = tets.copy()
    high[2, 3] = 8
    bad(r"tets\[2, 3\] = 8 is out of range", points, high)
    low = tets.copy()
    low[0, 0] = -1
    bad(r"tets\[0, 0\] = -1 is out of range", points, low)
    flat = points.copy()
    flat[4:, 2] = 0.0  # the top face comes down: every tet is flat
    bad("zero|flat|degenerate|orientation", flat, tets)
    mixed = tets.copy()
    mixed[0] = mixed[0, [1, 0, 2, 3]]
    bad("orient", points, mixed)
    bad("duplicate", points, np.vstack([tets, tets[:1]]))
    bad(r"points must have shape \(n, 3\), got \(8, 2\)", points[:, :2], tets)
    bad(r"tets must have shape \(n, 4\), got \(5, 3\)", points, tets[:, :3])
    bad("tets must be an integer array, got dtype float64", points, tets.astype(np.float64))
    bad("points must be a floating-point array, got dtype <U1", np.full((8, 3), "a"), tets)
    bad("tets must be an integer array, got dtype bool", points, tets > 2)
    bad("region_tags must have 5 entries, got 4", points, tets, region_tags=np.zeros(4, dtype=int))
    bad("empty", np.zeros((0, 3)), np.zeros((0, 4), dtype=int))


def test_error_is_a_value_error_naming_file_and_line(tmp_path):
    path = tmp_path / "broken.mesh"
    path.write_text("MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 x 0 0\nEnd\n")
    with pytest.raises(tetopt.Error, match=r"broken\.mesh:6: ") as info:
        tetopt.read(str(path))
    assert isinstance(info.value, ValueError)
    assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match="unknown.*extension|extension"):
        tetopt.read(str(tmp_path / "x.unknown"))


def test_failed_write_leaves_nothing(rand1, tmp_path):
    m = tetopt.read(rand1)
    with pytest.raises(ValueError):
        tetopt.write(m, str(tmp_path / "no" / "such" / "dir.mesh"))
    assert list(tmp_path.iterdir()) == []


def test_quality_is_the_clis(cli, rand1, hexgrid):
    import json
    from conftest import run_cli
    for path in (rand1, hexgrid):
        expected = json.loads(run_cli(cli, "quality", path, "--json").stdout)
        assert tetopt.quality(tetopt.read(path)) == expected, path
