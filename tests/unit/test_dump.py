"""Dump parsing: columns by name, rows by id, loud on anything odd."""

import numpy as np
import pytest

from mastercurve.io.dump import DumpError, read_frames, read_last_frame

from conftest import FIXTURES

FIXTURE = FIXTURES / "good.dump"
GOOD = FIXTURE.read_text()


def write(tmp_path, text, name="x.dump"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_good_dump_sorted_by_id():
    frame = read_last_frame(FIXTURE, required=("id", "type", "z", "vz"), n_atoms=3)
    assert frame.timestep == 200
    assert frame.columns["id"].tolist() == [1, 2, 3]
    # values copied by hand from the file; parsing keeps all 17 digits (atol 0)
    assert frame.columns["z"][0] == 0.00088241143791050814
    assert frame.columns["vz"][1] == 4.2412070237964414


def test_columns_by_name_not_position(tmp_path):
    text = GOOD.replace("id type z vz", "id type vz z")
    frame = read_last_frame(write(tmp_path, text), required=("z", "vz"))
    assert frame.columns["vz"][0] == 0.00088241143791050814


def test_two_frames(tmp_path):
    frames = read_frames(write(tmp_path, GOOD + GOOD.replace("\n200\n", "\n300\n")))
    assert [f.timestep for f in frames] == [200, 300]


@pytest.mark.parametrize("text, match", [
    ("", "empty"),
    (GOOD.rsplit("\n", 2)[0] + "\n", "truncated: 2 of 3"),
    (GOOD.split("ITEM: ATOMS")[0], "truncated"),
    (GOOD.replace("id type z vz", "id type z vz fx"), "4 values per line for 5 columns"),
    (GOOD.replace("id type z vz", "id type x vx"), r"columns \['z', 'vz'\] missing"),
    (GOOD.replace("4.334096930036325", "nan"), "non-finite value in atom line 3"),
    (GOOD.replace("4.334096930036325", "4.33x"), "malformed"),
    (GOOD + GOOD.replace("NUMBER OF ATOMS\n3", "NUMBER OF ATOMS\n2").rsplit("\n", 2)[0] + "\n",
     "atom count changed from 3 to 2"),
    ("garbage\n", "expected 'ITEM: TIMESTEP'"),
])
def test_broken_dumps(tmp_path, text, match):
    with pytest.raises(DumpError, match=match) as err:
        read_frames(write(tmp_path, text), required=("id", "z", "vz"))
    assert "x.dump" in str(err.value)  # the message names the file


def test_missing_file(tmp_path):
    with pytest.raises(DumpError, match="missing"):
        read_frames(tmp_path / "none.dump")


def test_expected_atom_count(tmp_path):
    with pytest.raises(DumpError, match="expected 4"):
        read_last_frame(FIXTURE, n_atoms=4)
    assert np.isfinite(read_last_frame(FIXTURE).columns["z"]).all()
