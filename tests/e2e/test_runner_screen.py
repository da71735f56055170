"""End to end: Debian's LIGGGHTS 3.8.0 segfaults reading an STL mesh with ``-screen none``;
``run_liggghts`` (screen to a file) runs the same deck.

The crash: ``InputMeshTri::meshtrifile`` (input_mesh_tri.cpp line 121) writes
"Reading STL file ..." with ``fprintf(screen, ...)`` and ``screen`` is NULL under ``-screen none``.
"""

import shutil
import signal
import subprocess

import pytest

from mastercurve.io.runner import LiggghtsError, run_liggghts, screen_path
from mastercurve.io.stl import plane_triangles, write_stl

pytestmark = pytest.mark.skipif(shutil.which("liggghts") is None, reason="LIGGGHTS not installed")

DECK = """units si
atom_style sphere
atom_modify map array sort 0 0
boundary f f f
newton off
region domain block -0.02 0.02 -0.02 0.02 -0.01 0.02 units box
create_box 2 domain
neighbor 0.001 bin
fix m1 all property/global kn peratomtypepair 2 1e4 1e4 1e4 1e4
fix m2 all property/global gamman_abs peratomtypepair 2 0.01 0.01 0.01 0.01
fix m3 all property/global kt peratomtypepair 2 0 0 0 0
fix m4 all property/global gammat_abs peratomtypepair 2 0 0 0 0
fix m5 all property/global coefficientFriction peratomtypepair 2 0 0 0 0
fix cad all mesh/surface file plane.stl type 2
fix wall all wall/gran model hooke/stiffness tangential no_history mesh n_meshes 1 meshes cad absolute_damping on
create_atoms 1 single 0.003 -0.002 0.0015 units box
set type 1 diameter 0.003 density 2500
fix integrate all nve/sphere
timestep 1e-7
run 10
"""


@pytest.fixture
def mesh_deck(tmp_path):
    write_stl(tmp_path / "plane.stl", plane_triangles((-0.01, 0.01), (-0.01, 0.01)), name="plane")
    deck = tmp_path / "mesh.in"
    deck.write_text(DECK)
    return deck


def test_screen_none_segfaults_in_the_stl_reader(mesh_deck, tmp_path):
    # the bug this works around; if a LIGGGHTS build stops crashing, the workaround is harmless
    proc = subprocess.run(["liggghts", "-in", str(mesh_deck), "-log", "none", "-screen", "none", "-nocite"],
                          cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.returncode == -signal.SIGSEGV, proc.stdout[-2000:]
    assert "InputMeshTri" in proc.stdout and "meshtrifile" in proc.stdout


def test_runner_runs_a_mesh_deck(mesh_deck, tmp_path):
    log = run_liggghts(mesh_deck, tmp_path, tmp_path / "liggghts.log", label="mesh")
    screen = screen_path(log)
    assert screen == tmp_path / "liggghts.screen"
    assert "Reading STL file 'plane.stl'" in screen.read_text()
    assert "Loop time" in log.read_text()


def test_runner_names_a_signal(tmp_path, monkeypatch):
    monkeypatch.delenv("MASTERCURVE_LIGGGHTS", raising=False)
    fake = tmp_path / "fake_liggghts"
    fake.write_text("#!/bin/sh\nkill -SEGV $$\n")
    fake.chmod(0o755)
    deck = tmp_path / "any.in"
    deck.write_text("units si\n")
    with pytest.raises(LiggghtsError, match=r"killed by SIGSEGV"):
        run_liggghts(deck, tmp_path, tmp_path / "log", binary=str(fake), label="fake")
