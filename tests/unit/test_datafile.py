"""read_data files (mastercurve.io.datafile), no LIGGGHTS.  tests/fixtures/decks/particles.data was
written by Debian's LIGGGHTS 3.8.0 (write_data); values are compared exactly (the same text gives the
same double)."""

import numpy as np
import pytest

from mastercurve.io.datafile import DataFileError, read_data_file

from conftest import DECKS

FIXTURE = DECKS / "particles.data"
HEADER = "LAMMPS data file\n\n{n} atoms\n2 atom types\n\n-1 1 xlo xhi\n-1 1 ylo yhi\n-1 1 zlo zhi\n\nAtoms # sphere\n\n"


def test_liggghts_data_file():
    data = read_data_file(FIXTURE, atom_style="granular")
    assert data.n_atoms == 6 and data.n_atom_types == 3
    assert data.types.tolist() == [1, 1, 1, 2, 2, 3]
    assert data.diameters_m.tolist() == [0.002, 0.002, 0.002, 0.003, 0.004, 0.001]
    assert data.per_type() == {1: (3, 0.002, 0.002, 2500.0, 2500.0), 2: (2, 0.003, 0.004, 2500.0, 2500.0),
                               3: (1, 0.001, 0.001, 7800.0, 7800.0)}


def test_seven_columns_and_other_sections_skipped(tmp_path):
    path = tmp_path / "a.data"
    path.write_text(HEADER.format(n=2) + "1 1 0.001 1000 0 0 0\n2 2 0.002 2000 0.1 0 0\n\n"
                    "Velocities\n\n1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n")
    data = read_data_file(path)
    assert np.array_equal(data.densities_kg_per_m3, [1000.0, 2000.0])


@pytest.mark.parametrize("body, message", [
    ("1 1 0.001 1000 0 0 0\n", r"ends after 1 of 2 lines"),
    ("1 1 0.001 1000 0 0 0\n2 3 0.001 1000 0 0 0\n", r"line 13: atom type 3 is outside 1..2"),
    ("1 1 0.001 1000 0 0 0\n2 1 nan 1000 0 0 0\n", r"line 13: diameter 'nan' is not a finite number"),
    ("1 1 0.001 1000 0 0 0\n2 1 0 1000 0 0 0\n", r"line 13: diameter 0 must be in"),
    ("1 1 0.001 1000 0 0 0\n2 1 0.001 1e300 0 0 0\n", r"line 13: density 1e300 must be in"),
    ("1 1 0.001 1000 0 0 0\n2 1 0.001 1000 0 0\n", r"line 13: .* 7 or 10 values"),
    ("1 1 0.001 1000 0 0 0\n1 1 0.001 1000 0 0 0\n", r"line 13: atom id 1 appears twice"),
    ("1 1 0.001 1000 0 0 0\nx 1 0.001 1000 0 0 0\n", r"line 13: atom id and type must be integers"),
    ("1 1 0.001 1000 0 0 0\n\n2 1 0.001 1000 0 0 0\n", r"line 13: blank line inside section Atoms"),
])
def test_bad_atoms_lines(tmp_path, body, message):
    path = tmp_path / "bad.data"
    path.write_text(HEADER.format(n=2) + body)
    with pytest.raises(DataFileError, match=message):
        read_data_file(path)


@pytest.mark.parametrize("text, message", [
    ("", r"empty file"),
    ("title\n\n2 atoms\n\nAtoms\n\n", r"no 'N atom types'"),
    ("title\n\nmany atoms\n", r"line 3: atoms = 'many': not an integer"),
    ("title\n\n2 atoms\n1 atom types\n0 inf xlo xhi\n", r"line 5: xlo xhi value 'inf'"),
    ("title\n\n2 atoms\n1 atom types\nbanana\n", r"line 5: header line 'banana' is not understood"),
    ("title\n\n2 atoms\n1 atom types\n\nAtoms # ellipsoid\n\n", r"line 6: Atoms are written for atom_style "
                                                                  r"'ellipsoid'"),
    ("title\n\n2 atoms\n1 atom types\n\nPotatoes\n\n", r"line 6: header line 'Potatoes' is not understood"),
    ("title\n\n2 atoms\n1 atom types\n\nMasses\n\n1 1.0\n", r"the header says 2 atoms but there is no Atoms"),
])
def test_bad_headers(tmp_path, text, message):
    path = tmp_path / "bad.data"
    path.write_text(text)
    with pytest.raises(DataFileError, match=message):
        read_data_file(path)


def test_missing_file_and_style(tmp_path):
    with pytest.raises(DataFileError, match=r"no such file"):
        read_data_file(tmp_path / "none.data")
    with pytest.raises(DataFileError, match=r"atom_style 'atomic'"):
        read_data_file(FIXTURE, atom_style="atomic")
