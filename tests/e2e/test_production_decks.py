"""End to end: the production-style test decks are real LIGGGHTS decks (Debian's LIGGGHTS 3.8.0 runs
them through our runner), and a data file LIGGGHTS writes is read back as written.

read_data.in uses mesh/surface/stress, a style of other LIGGGHTS versions; for Debian's binary it is
run with that one fix as mesh/surface (the reader reports the style as not in 3.8.0).
"""

import shutil

import pytest

from mastercurve.io.datafile import read_data_file
from mastercurve.io.deckread import read_deck
from mastercurve.io.runner import run_liggghts

from conftest import DECKS

pytestmark = pytest.mark.skipif(shutil.which("liggghts") is None, reason="LIGGGHTS not installed")


@pytest.mark.parametrize("name", ["mesh_chute.in", "box_cohesion.in", "read_data.in"])
def test_production_decks_run_in_liggghts(tmp_path, name):
    work = tmp_path / "decks"
    shutil.copytree(DECKS, work)
    deck = work / name
    text = deck.read_text()
    if name == "read_data.in":
        text = text.replace("mesh/surface/stress", "mesh/surface").replace(" stress on reference_point 0 0 0", "")
        deck.write_text(text)
    log = run_liggghts(deck, work, work / "liggghts.log", label=name)
    assert "Loop time" in log.read_text()
    assert read_deck(DECKS / name).walls  # and the reader finds its walls


def test_liggghts_write_data_is_read_back(tmp_path):
    deck = tmp_path / "write.in"
    deck.write_text("""units si
atom_style granular
atom_modify map array sort 0 0
boundary f f f
newton off
region domain block -0.05 0.05 -0.05 0.05 0.0 0.1 units box
create_box 3 domain
create_atoms 1 single -0.02 0 0.01 units box
create_atoms 2 single 0.01 0 0.01 units box
create_atoms 3 single 0.03 0 0.01 units box
set type 1 diameter 0.002 density 2500
set type 2 diameter 0.0030000000000000001 density 7800.5
set type 3 diameter 1.2345678901234567e-3 density 1000
velocity all set 0.0 0.0 -1.0 units box
write_data out.data
""")
    run_liggghts(deck, tmp_path, tmp_path / "liggghts.log", label="write_data")
    data = read_data_file(tmp_path / "out.data", atom_style="granular")
    # write_data prints %.16e (17 significant digits): diameters come back exactly (tolerance 0)
    assert data.types.tolist() == [1, 2, 3] and data.n_atom_types == 3
    assert data.diameters_m.tolist() == [0.002, 0.003, 1.2345678901234567e-3]
    # the density is written as rmass / (4/3 pi r^3), recomputed from the mass: round-off (1e-15 relative;
    # measured: 1000 comes back as 999.9999999999999)
    assert data.densities_kg_per_m3.tolist() == pytest.approx([2500.0, 7800.5, 1000.0], rel=1e-15)
