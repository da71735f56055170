"""End to end: our Rayleigh and Hertz fractions equal LIGGGHTS' ``fix check/timestep/gran`` bit for bit.

Three particles of two types (two sizes in type 1), one moving at 0.3 m/s; two fixes, one with the
``vmax 0.5`` keyword.  LIGGGHTS prints ``f_ID[1]``, ``f_ID[2]`` with ``%.17g``; the comparison is
exact (tolerance 0), since mastercurve.physics.timestep_criteria evaluates the fix's expressions
operation for operation.
"""

import shutil

import pytest

from mastercurve.io.runner import run_liggghts
from mastercurve.physics.timestep_criteria import timestep_fractions

pytestmark = pytest.mark.skipif(shutil.which("liggghts") is None, reason="LIGGGHTS not installed")

Y = (5e6, 2e7, 7e7)
NU = (0.25, 0.3, 0.3)
DT_S = 1e-6
DECK = f"""units si
atom_style granular
atom_modify map array sort 0 0
boundary f f f
newton off
communicate single vel yes
region domain block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 3 domain
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {Y[0]!r} {Y[1]!r} {Y[2]!r}
fix m2 all property/global poissonsRatio peratomtype {NU[0]!r} {NU[1]!r} {NU[2]!r}
fix m3 all property/global coefficientRestitution peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5
pair_style gran model hertz tangential history
pair_coeff * *
create_atoms 1 single -0.02 0 0 units box
create_atoms 1 single 0.0 0 0 units box
create_atoms 2 single 0.02 0 0 units box
set type 1 diameter 0.002 density 2500
set type 2 diameter 0.001 density 7800
set atom 2 diameter 0.003
velocity all set 0.0 0.0 0.0 units box
set atom 3 vx 0.3
fix ctg1 all check/timestep/gran 1 0.2 0.2
fix ctg2 all check/timestep/gran 1 0.2 0.2 vmax 0.5
fix integrate all nve/sphere
timestep {DT_S!r}
thermo_style custom step f_ctg1[1] f_ctg1[2] f_ctg2[1] f_ctg2[2]
thermo_modify format float %.17g
thermo 1
run 1
"""


def test_fractions_equal_liggghts(tmp_path):
    deck = tmp_path / "ctg.in"
    deck.write_text(DECK)
    log = run_liggghts(deck, tmp_path, tmp_path / "liggghts.log", label="check/timestep/gran")
    lines = log.read_text().splitlines()
    header = next(k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "ctg1[1]"])
    step1 = lines[header + 2].split()
    assert step1[0] == "1"
    liggghts = [float(w) for w in step1[1:5]]
    radii, densities, types = [0.0015, 0.001, 0.0005], [2500.0, 2500.0, 7800.0], [1, 1, 2]
    ours = (timestep_fractions(DT_S, radii, densities, types, Y, NU, 0.3)
            + timestep_fractions(DT_S, radii, densities, types, Y, NU, 0.3, vmax_keyword_m_per_s=0.5))
    assert list(ours) == liggghts  # tolerance 0: the same doubles
    assert liggghts[1] != liggghts[3]  # the vmax keyword changed the Hertz fraction (v_rel 0.6 -> 1.0 m/s)
