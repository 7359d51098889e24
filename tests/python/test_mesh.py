"""memshell.Mesh: files, arrays, generators, info (against `memshell mesh info --json`),
repair and write, and the refusals of meshes that cannot be used."""
import warnings

import numpy as np
import pytest

import memshell
from conftest import cli, cli_json, source

TETRA_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


@pytest.mark.parametrize("name", ["disk.obj", "annulus.obj", "icosphere3.obj", "torus_clifford.obj"])
def test_info_of_a_file_equals_the_command_line(name):
    path = source("meshes", name)
    assert memshell.Mesh.read(path).info() == cli_json("mesh", "info", path)


@pytest.mark.parametrize("spec", ["icosphere:R=10,level=2", "disk:R=80,h=20",
                                  "tube:R=1,L=4,h=0.5,jitter=0.2,seed=3",
                                  "torus:R=3,r=1,n=12,m=8"])
def test_info_of_a_generator_equals_the_command_line(spec):
    assert memshell.generate(spec).info() == cli_json("mesh", "info", spec)


def test_generators_build_the_spec_of_their_arguments():
    assert memshell.icosphere(R=10, level=2).source == "icosphere:R=10,level=2"
    assert memshell.icosphere(level=2).vertex_count == 10 * 4**2 + 2
    assert memshell.cube_sphere(R=2.0, n=3).vertex_count == 6 * 3**2 + 2
    assert memshell.torus(R=3, r=1, n=12, m=8).info()["genus"] == 1
    assert memshell.tube(R=1, L=4, h=0.5).named_loops.keys() == {"bottom", "top"}
    assert memshell.disk(R=80, h=20).named_loops.keys() == {"outer"}
    assert memshell.annulus(r=0.5, R=1, h=0.1).named_loops.keys() == {"inner", "outer"}
    graded = memshell.disk(R=1, h=0.05, h_outer=0.2)
    assert graded.vertex_count < memshell.disk(R=1, h=0.05).vertex_count
    s = memshell.random_sphere(R=2, n=200, seed=4)
    assert s.vertex_count == 200
    assert np.allclose(np.linalg.norm(s.vertices, axis=1), 2.0)
    flipped = memshell.icosphere(level=2, flips=0.3, seed=2)
    assert flipped.info()["valence_histogram"] != memshell.icosphere(level=2).info()["valence_histogram"]


def test_a_bad_generator_option_names_its_key():
    with pytest.raises(memshell.InputError) as e:
        memshell.icosphere(level=9)
    assert e.value.key == "level" and "[0, 8]" in str(e.value)
    with pytest.raises(memshell.InputError) as e:
        memshell.generate("icosphere:R=1,foo=2")
    assert e.value.key == "foo"
    with pytest.raises(memshell.InputError) as e:
        memshell.torus(R=1, r=2)
    assert e.value.key == "R"


def test_vertices_and_faces_are_read_only_views():
    m = memshell.icosphere(R=3, level=1)
    v, f = m.vertices, m.faces
    assert v.shape == (42, 3) and v.dtype == np.float64 and not v.flags.writeable
    assert f.shape == (80, 3) and f.dtype == np.int32 and not f.flags.writeable
    assert not v.flags.owndata and np.shares_memory(v, m.vertices)
    assert np.allclose(np.linalg.norm(v, axis=1), 3.0)
    with pytest.raises(ValueError):
        v[0, 0] = 1.0


def test_from_arrays_takes_a_valid_mesh_as_given():
    m = memshell.Mesh.from_arrays(TETRA_V, TETRA_F, source="tetra")
    assert np.array_equal(m.vertices, TETRA_V) and np.array_equal(m.faces, TETRA_F)
    assert repr(m) == "Mesh('tetra', 4 vertices, 4 faces)"
    info = m.info()
    assert info["closed"] and info["genus"] == 0 and info["file"] == "tetra"
    assert info["volume"] == pytest.approx(1 / 6)


def test_from_arrays_reorients_inward_faces_with_a_warning():
    with pytest.warns(memshell.MemshellWarning, match="inward normals"):
        m = memshell.Mesh.from_arrays(TETRA_V, TETRA_F[:, ::-1])
    assert m.info()["volume"] == pytest.approx(1 / 6)
    assert [p["kind"] for p in m.info()["problems"]] == ["inward_orientation"]


def test_a_nan_coordinate_is_refused_naming_the_vertex():
    V = TETRA_V.copy()
    V[2, 1] = np.nan
    with pytest.raises(memshell.MeshError) as e:
        memshell.Mesh.from_arrays(V, TETRA_F)
    assert e.value.element == "vertex 2" and "non-finite" in str(e.value)
    V[2, 1] = np.inf
    with pytest.raises(memshell.MeshError, match="vertex 2"):
        memshell.Mesh.from_arrays(V, TETRA_F)


def test_a_non_manifold_edge_is_refused_naming_the_edge():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1.0]])
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    with pytest.raises(memshell.MeshError) as e:
        memshell.Mesh.from_arrays(V, F)
    assert e.value.element == "edge (0, 1)" and "shared by 3 faces" in str(e.value)


def test_a_non_manifold_vertex_is_refused_naming_the_vertex():
    # Two triangles touching only at vertex 0 (a bow tie).
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0.0]])
    F = np.array([[0, 1, 2], [0, 3, 4]])
    with pytest.raises(memshell.MeshError) as e:
        memshell.Mesh.from_arrays(V, F)
    assert e.value.element == "vertex 0"


def test_bad_arrays_are_input_errors():
    with pytest.raises(memshell.MeshError, match="face 0"):
        memshell.Mesh.from_arrays(TETRA_V, TETRA_F + 10)
    with pytest.raises(memshell.InputError) as e:
        memshell.Mesh.from_arrays(TETRA_V, TETRA_F.astype(float))
    assert e.value.key == "faces"
    with pytest.raises(memshell.InputError) as e:
        memshell.Mesh.from_arrays(TETRA_V[:, :2], TETRA_F)
    assert e.value.key == "vertices"
    with pytest.raises(memshell.InputError) as e:
        memshell.Mesh.from_arrays(TETRA_V, TETRA_F[:, :2])
    assert e.value.key == "faces"


def test_read_refuses_what_the_command_line_refuses(in_tmp):
    with pytest.raises(memshell.InputError, match="no such file"):
        memshell.Mesh.read("nope.obj")
    with pytest.raises(memshell.InputError, match="is a directory"):
        memshell.Mesh.read(str(in_tmp))
    (in_tmp / "nan.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n")
    code, _, err = cli("mesh", "info", "nan.obj", check=False)
    with pytest.raises(memshell.MeshError) as e:
        memshell.Mesh.read("nan.obj")
    assert code == 2 and str(e.value) in err and e.value.file == "nan.obj"


def test_write_and_read_back(in_tmp):
    m = memshell.icosphere(R=2, level=2)
    for name, binary in (("s.obj", False), ("s.ply", True), ("s.stl", False)):
        m.write(in_tmp / name, binary=binary)
        back = memshell.Mesh.read(in_tmp / name)
        assert back.vertex_count == m.vertex_count and back.face_count == m.face_count
        assert np.allclose(np.sort(back.vertices, axis=0), np.sort(m.vertices, axis=0), atol=1e-6)
    with pytest.raises(memshell.InputError, match="unknown output mesh format"):
        m.write(in_tmp / "s.xyz")


def test_repair_matches_the_command_line(in_tmp):
    path = source("meshes", "disk.obj")
    repaired = memshell.Mesh.read(path).repair(remesh=0.15)
    cli("mesh", "repair", path, "-o", "cli.obj", "--remesh", "0.15")
    expected = memshell.Mesh.read("cli.obj")
    assert repaired.vertex_count == expected.vertex_count
    assert repaired.face_count == expected.face_count
    assert repaired.info()["boundary_loops"][0]["vertices"] > 0
    same = memshell.Mesh.read(path).repair()
    assert np.array_equal(same.vertices, memshell.Mesh.read(path).vertices)
    with pytest.raises(memshell.InputError) as e:
        memshell.Mesh.read(path).repair(remesh=-1.0)
    assert e.value.key == "remesh"


def test_read_can_remove_degenerate_faces(in_tmp):
    # Vertex 5 lies on edge (2, 3) (1-based): the last face has zero area.
    lines = ["v %g %g %g" % tuple(p) for p in TETRA_V] + ["v 0.5 0.5 0"]
    lines += ["f %d %d %d" % tuple(f + 1) for f in TETRA_F] + ["f 2 3 5"]
    (in_tmp / "degenerate.obj").write_text("\n".join(lines) + "\n")
    with pytest.raises(memshell.MeshError) as e:
        memshell.Mesh.read("degenerate.obj")
    assert e.value.element == "face 4"
    with pytest.warns(memshell.MemshellWarning, match="face 4"):
        m = memshell.Mesh.read("degenerate.obj", remove_degenerate=True)
    assert m.face_count == 4 and m.vertex_count == 4


def test_repairs_are_warnings_that_filters_can_turn_into_errors(in_tmp):
    lines = ["v %g %g %g" % tuple(p) for p in TETRA_V]
    lines += ["f %d %d %d" % tuple(f[::-1] + 1) for f in TETRA_F]  # inward
    (in_tmp / "inward.obj").write_text("\n".join(lines) + "\n")
    with pytest.warns(memshell.MemshellWarning, match="inward.obj: face 0: .*flipped"):
        assert memshell.Mesh.read("inward.obj").info()["volume"] == pytest.approx(1 / 6)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(memshell.MemshellWarning):
            memshell.Mesh.read("inward.obj")


def test_face_groups_of_an_obj_file(in_tmp):
    lines = ["v %g %g %g" % tuple(p) for p in TETRA_V]
    lines += ["g base", "f 1 3 2", "g sides"]
    lines += ["f %d %d %d" % tuple(f + 1) for f in TETRA_F[1:]]
    (in_tmp / "groups.obj").write_text("\n".join(lines) + "\n")
    m = memshell.Mesh.read("groups.obj")
    assert sorted(m.group_names) == ["base", "sides"]
    names = [m.group_names[g] for g in m.face_groups]
    assert sorted(names) == ["base", "sides", "sides", "sides"]
    assert memshell.icosphere(level=1).group_names == []
    assert len(memshell.icosphere(level=1).face_groups) == 0
