"""memshell.LoopSurface: energy() against `memshell energy --json` bit for bit, and the
limit-surface fields against the sphere's exact values."""
import math

import numpy as np
import pytest

import memshell
from conftest import cli_json, source

# Timings differ from run to run; every other field must be identical.
TIMINGS = {"wall_time_s", "setup_time_s", "integration_time_s"}


def without_timings(d):
    return {k: v for k, v in d.items() if k not in TIMINGS}


@pytest.mark.parametrize("mesh,flags,kwargs,fit", [
    ("icosphere:R=10,level=4", ["--kB", "20"], dict(kB=20), "normal"),
    ("icosphere:R=10,level=3,jitter=0.2,flips=0.2", ["--kB", "20", "--H0", "0.05", "--kG", "-3"],
     dict(kB=20, H0=0.05, kG=-3), "normal"),
    ("torus:R=3,r=1,n=24,m=12", ["--kB", "1.5", "--fit", "control"], dict(kB=1.5), "control"),
    ("disk:R=80,h=10", ["--kB", "40", "--fit", "interpolate"], dict(kB=40), "interpolate"),
    (source("meshes", "vesicle_pear_prolate_v08.obj"), ["--kB", "20", "--fit", "quasi"],
     dict(kB=20), "quasi"),
])
def test_energy_equals_the_command_line_bitwise(mesh, flags, kwargs, fit):
    m = memshell.generate(mesh) if ":" in mesh else memshell.Mesh.read(mesh)
    got = memshell.LoopSurface(m, fit=fit).energy(**kwargs)
    expected = cli_json("energy", mesh, *flags)
    assert without_timings(got) == without_timings(expected)
    assert got.keys() == expected.keys()


def test_energy_of_a_sphere_is_4_pi_kB():
    e = memshell.LoopSurface(memshell.icosphere(R=10, level=4)).energy(kB=20)
    assert e["bending"] == pytest.approx(4 * math.pi * 20, rel=1e-3)
    assert e["gaussian"] == pytest.approx(4 * math.pi, rel=1e-4)
    assert e["volume"] == pytest.approx(4 / 3 * math.pi * 1000, rel=1e-3)
    open_disk = memshell.LoopSurface(memshell.disk(R=80, h=20)).energy()
    assert open_disk["volume"] is None and open_disk["bending"] == pytest.approx(0, abs=1e-9)


def test_quadrature_changes_the_rule():
    m = memshell.icosphere(R=1, level=2)
    default = memshell.LoopSurface(m).energy()
    finer = memshell.LoopSurface(m, quadrature=12).energy()
    assert finer["quadrature_rule"] == 12 and default["quadrature_rule"] != 12
    # 12 points on each of the 260 faces away from the twelve valence-5 vertices; the 60
    # faces at them are integrated over their subdivision rings: 12 (3 depth + 1) points each.
    regular = finer["elements"] - 60
    rings, rest = divmod(finer["quadrature_points"] - 12 * regular, 12 * 60)
    assert rest == 0 and rings > 1 and (rings - 1) % 3 == 0


def test_repr_names_the_source_control_points_and_fit():
    s = memshell.LoopSurface(memshell.icosphere(R=1, level=1), fit="control")
    # A closed mesh: one control point per vertex.
    assert repr(s) == "LoopSurface('icosphere:R=1,level=1', 42 control points, fit=control)"


def test_fields_of_a_sphere():
    R = 5.0
    m = memshell.icosphere(R=R, level=4)
    s = memshell.LoopSurface(m)
    x = s.limit_points()
    n = s.normals()
    H, K = s.H(), s.K()
    assert x.shape == (m.vertex_count, 3) and n.shape == x.shape
    assert H.shape == (m.vertex_count,) and K.shape == H.shape
    assert np.allclose(np.linalg.norm(x, axis=1), R, rtol=2e-3)
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0)
    assert np.all(np.einsum("ij,ij->i", n, x / np.linalg.norm(x, axis=1)[:, None]) > 0.999)
    # The 12 valence-5 vertices (the icosahedron's, first) carry the Loop basis's known
    # curvature error at extraordinary points; the regular ones are close to 1/R, 1/R^2.
    regular = slice(12, None)
    assert np.median(H) == pytest.approx(1 / R, rel=0.01)
    assert np.allclose(H[regular], 1 / R, rtol=0.06)
    assert np.allclose(K[regular], 1 / R**2, rtol=0.12)
    assert s.closed and s.fit == "normal" and s.fit_residual < 0.01 * R
    assert s.control_points.shape == (m.vertex_count, 3)


def test_open_surfaces_have_ghost_control_points():
    m = memshell.disk(R=80, h=20)
    s = memshell.LoopSurface(m)
    assert not s.closed and s.control_points.shape[0] > m.vertex_count
    assert np.allclose(s.limit_points()[:, 2], 0) and np.allclose(s.H(), 0, atol=1e-12)


def test_refined_limit_mesh():
    m = memshell.icosphere(R=2, level=1)
    s = memshell.LoopSurface(m)
    for levels in (0, 1, 2):
        r = s.refined(levels)
        assert r.mesh.face_count == m.face_count * 4**levels
        assert r.H.shape == (r.mesh.vertex_count,) and r.normals.shape == (r.mesh.vertex_count, 3)
        assert r.source_face.shape == (r.mesh.face_count,)
        assert set(np.unique(r.source_face)) == set(range(m.face_count))
    fine = s.refined(3)
    assert np.allclose(np.linalg.norm(fine.mesh.vertices, axis=1), 2.0, rtol=0.02)
    with pytest.raises(memshell.InputError) as e:
        s.refined(7)
    assert e.value.key == "levels"


def test_bad_moduli_and_options_name_their_key():
    s = memshell.LoopSurface(memshell.icosphere(level=1))
    with pytest.raises(memshell.InputError) as e:
        s.energy(kB=-1)
    assert e.value.key == "kB" and "kB = 2 kappa must be >= 0" in str(e.value)
    with pytest.raises(memshell.InputError) as e:
        s.energy(H0=float("nan"))
    assert e.value.key == "H0"
    with pytest.raises(memshell.InputError) as e:
        s.energy(kG=float("inf"))
    assert e.value.key == "kG"
    with pytest.raises(memshell.InputError) as e:
        memshell.LoopSurface(memshell.icosphere(level=1), fit="best")
    assert e.value.key == "--fit"
    with pytest.raises(memshell.InputError) as e:
        memshell.LoopSurface(memshell.icosphere(level=1), quadrature=-1)
    assert e.value.key == "quadrature"
    with pytest.raises(TypeError):
        memshell.LoopSurface("icosphere:R=1")
