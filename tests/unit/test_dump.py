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


def test_frames_of_one_layout_read_at_once_are_the_frame_by_frame_doubles(tmp_path, monkeypatch):
    """A dump whose frames share one layout is parsed in one array (io.dump._uniform_frames): the same frames,
    values (tolerance 0), dtypes and id order as the frame-by-frame reader; duplicate ids still raise."""
    import mastercurve.io.dump as dump
    rng = np.random.default_rng(5)
    frames_text = []
    for step in range(0, 50, 5):
        ids = rng.permutation(4) + 1
        body = "\n".join(f"{i} 1 {rng.standard_normal():.17g} {-0.0 if i == 2 else rng.random():.17g}" for i in ids)
        frames_text.append(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n"
                           f"0 1\nITEM: ATOMS id type z vz\n{body}\n")
    path = write(tmp_path, "".join(frames_text))
    fast = read_frames(path, required=("z", "vz"))
    with monkeypatch.context() as mp:
        mp.setattr(dump, "_uniform_frames", lambda lines, required: None)
        slow = read_frames(path, required=("z", "vz"))
    assert dump._uniform_frames(path.read_text().splitlines(), ("id",)) is not None  # the one-array path was taken
    assert [f.timestep for f in fast] == [f.timestep for f in slow]
    for a, b in zip(fast, slow):
        assert list(a.columns) == list(b.columns)
        for name in a.columns:
            assert a.columns[name].dtype == b.columns[name].dtype
            assert np.array_equal(a.columns[name], b.columns[name])
            assert np.array_equal(np.signbit(a.columns[name]), np.signbit(b.columns[name]))
    with pytest.raises(DumpError, match="duplicate atom ids"):
        read_frames(write(tmp_path, "".join(frames_text).replace("\n3 1 ", "\n2 1 "), "dup.dump"))
