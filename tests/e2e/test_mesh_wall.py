"""End to end: a sphere dropped on a mesh wall (a two-triangle STL written by the project) rebounds
exactly as on a primitive zplane of the same material (real LIGGGHTS, model hooke, dt 1e-7 s).

Why identical: LIGGGHTS computes a face contact as a plane contact with the particle's radius and
mass (see docs/walls.md: tri_mesh_I.h resolveFaceContactBary,
fix_wall_gran_base.h compute_force).  For a face in z = 0 with normal (0, 0, 1) every operation
gives the same double as the plane's, so the final frame is compared for exact equality
(tolerance 0: all 17 printed digits).  The sphere lands inside a face (barycentric coordinates
all positive), never on an edge or a corner, which are not covered.
"""

import shutil

import pytest

from mastercurve.io.deckread import read_deck
from mastercurve.io.dump import read_last_frame
from mastercurve.io.runner import run_liggghts
from mastercurve.io.stl import plane_triangles, read_stl, write_stl

pytestmark = pytest.mark.skipif(shutil.which("liggghts") is None, reason="LIGGGHTS not installed")

DT_S = 1e-7
N_STEPS = 6000  # the contact lasts about 3,800 steps (t_c = pi sqrt(m / kn) = 3.8e-4 s)
RADIUS_M = 0.0015

DECK = """units si
atom_style sphere
atom_modify map array sort 0 0
boundary f f f
newton off
communicate single vel yes
processors 1 1 1
region domain block -0.02 0.02 -0.02 0.02 -0.01 0.02 units box
create_box 2 domain
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6 7e7
fix m2 all property/global poissonsRatio peratomtype 0.25 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.6 0.7 0.7 0.8
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global characteristicVelocity scalar 1.0
{wall}
create_atoms 1 single {x} {y} {z0} units box
set type 1 diameter {diameter} density 2500
velocity all set 0.0 0.0 -1.0 units box
fix gravity all gravity 9.81 vector 0.0 0.0 -1.0
fix integrate all nve/sphere
timestep {dt}
thermo 0
run {steps}
write_dump all custom rebound.dump id type z vz modify format "%d %d %.17g %.17g"
"""
MESH_WALL = ("fix plane all mesh/surface file plane.stl type 2\n"
             "fix wall all wall/gran model hooke tangential history mesh n_meshes 1 meshes plane")
PLANE_WALL = "fix wall all wall/gran model hooke tangential history primitive type 2 zplane 0.0"


def run(tmp_path, name, wall, x, y):
    work = tmp_path / name
    work.mkdir()
    write_stl(work / "plane.stl", plane_triangles((-0.01, 0.01), (-0.01, 0.01), 0.0), name="plane")
    deck = work / "drop.in"
    deck.write_text(DECK.format(wall=wall, x=x, y=y, z0=RADIUS_M + 1e-5, diameter=2 * RADIUS_M, dt=DT_S,
                                steps=N_STEPS))
    run_liggghts(deck, work, work / "liggghts.log", label=name)
    return deck, read_last_frame(work / "rebound.dump", ("id", "z", "vz"), n_atoms=1).columns


@pytest.mark.parametrize("x, y", [(0.003, -0.002), (-0.004, 0.001)], ids=["lower face", "upper face"])
def test_mesh_face_rebound_equals_zplane(tmp_path, x, y):
    mesh_deck, mesh = run(tmp_path, "mesh", MESH_WALL, x, y)
    _, plane = run(tmp_path, "plane", PLANE_WALL, x, y)
    z_mesh, vz_mesh = float(mesh["z"][0]), float(mesh["vz"][0])
    z_plane, vz_plane = float(plane["z"][0]), float(plane["vz"][0])
    assert vz_plane > 0.3  # it rebounded (e about 0.7 at 1 m/s) and left the wall
    assert (z_mesh, vz_mesh) == (z_plane, vz_plane)  # tolerance 0: identical doubles, all 17 digits
    # the reader sees the same material on the mesh wall: type 2, face normal +z
    (wall,) = read_deck(mesh_deck).walls
    assert (wall.wall_style, wall.wall_type, wall.fix_id, wall.mesh_id) == ("mesh", 2, "wall", "plane")
    assert wall.normal == (0.0, 0.0, 1.0)
    assert read_stl(mesh_deck.parent / "plane.stl").n_triangles == 2


def test_mesh_scene_equals_plane_scene_through_the_planner(tmp_path):
    """The registry's scene mesh_contact (drop_mesh.in, the project's plane.stl scaled to the segment) gives
    the primitive contact scene's final frame to the last bit (tolerance 0), for 8 spheres of one segment
    (the face spans the whole row) and every law; the 1-D replica reproduces both."""
    from mastercurve.io.batch import simulate_batch
    from mastercurve.pipeline.plan import plan_cases
    from mastercurve.pipeline.references import compute_references

    material = {"youngs_modulus": [5.0e6, 5.0e7], "poisson_ratio": 0.25, "youngs_modulus_wall": 7.0e7,
                "poisson_ratio_wall": 0.3, "e": [0.5, 0.8]}
    laws = {"hooke/stiffness": {"kappa": [1.0e3, 1.0e4], "eta": [0.0, 0.02]},
            "hooke": dict(material, characteristic_velocity=1.0), "hertz": material,
            "hertz/stiffness": {"kn": [5.0e7, 5.0e8], "gamman": [0.0, 2.0e8]}}
    groups = [dict(values, name=f"{scene}{k}", scene=scene, model=model, rho=2500.0, diameter=[1.0e-3, 3.0e-3],
                   h0=0.05) for scene in ("contact", "mesh_contact") for k, (model, values) in enumerate(laws.items())]
    plan = plan_cases({"groups": groups, "timestep": {"steps_per_contact": 256}, "min_batches": 1,
                       "dt_bin_ratio": 1.0e3})  # one segment per law and scene
    states = simulate_batch(plan, tmp_path / "batch").set_index("case_id")
    refs = compute_references(plan).set_index("case_id")
    key = ["model", "kappa", "eta", "youngs_modulus", "e_requested", "kn_hertz", "gamman_hertz", "diameter"]
    mesh = plan[plan["scene"] == "mesh_contact"].sort_values(key)
    plane = plan[plan["scene"] == "contact"].sort_values(key)
    assert len(mesh) == len(plane) == 32 and plan[plan["scene"] == "mesh_contact"]["sphere"].max() == 8
    for c in ("z", "vz"):
        assert states.loc[mesh["case_id"], c].tolist() == states.loc[plane["case_id"], c].tolist()  # tolerance 0
        assert states.loc[mesh["case_id"], c].tolist() == refs.loc[mesh["case_id"], f"{c}_numpy"].tolist()
    assert (states.loc[mesh["case_id"], "vz"] > 0).all()  # every sphere rebounded off the face
