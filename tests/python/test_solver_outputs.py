"""The writers of rigkit.solver on result data made here (no solver run):
energy history files that rigkit.vv reads back, accelerometers in their
rotating frame, nodesin.k, the run report and the all-or-nothing folder."""
import json

import numpy as np
import pytest

import rigkit
import rigkit.solver as solver
import rigkit.vv as vv
from rigkit.solver import outputs
from rigkit.solver._files import Staging


def native_result(**over):
    """A result dict in the layout rigkit._rigkit.run returns."""
    t = np.linspace(0.0, 1.0, 11)
    # Total 100 -> 104 (+4 %), hourglass 3 at the end (3 % of the initial
    # total, 3/40 = 7.5 % of the final internal energy 40).
    kinetic = 100.0 - 64.0 * t
    internal = 40.0 * t
    hourglass = 3.0 * t
    energies = {"time": t, "kinetic": kinetic, "internal": internal, "hourglass": hourglass,
                "damping": np.zeros_like(t), "rigid_wall": 25.0 * t, "external_work": np.zeros_like(t),
                "added_mass": 0.02 * t,
                "part_kinetic": np.column_stack([kinetic * 0.75, kinetic * 0.25]),
                "part_internal": np.column_stack([internal * 0.5, internal * 0.5]),
                "part_hourglass": np.column_stack([hourglass * 0.9, hourglass * 0.1])}
    energies["total"] = kinetic + internal + hourglass + energies["rigid_wall"]
    d = {"status": "completed", "stop_reason": "", "approximations": ["shells: one-point Belytschko-Tsay"],
         "skipped": [], "diagnostics": [], "end_time": 1.0, "time_reached": 1.0, "cycles": 1234,
         "initial_dt": 1e-3, "smallest_dt": 8e-4, "controlling_element": 17, "relaxation_converged": False,
         "relaxation_time": 0.0, "relaxation_cycles": 0, "part_ids": np.array([1, 2]),
         "parts": [{"id": 1, "title": "frame", "formulation": "shell BT", "mass": 3.0, "added_mass": 0.015,
                    "elements": 10, "eroded": 0},
                   {"id": 2, "title": "ballast", "formulation": "rigid", "mass": 1.0, "added_mass": 0.005,
                    "elements": 2, "eroded": 0}],
         "energies": energies, "nodes": [], "accelerometers": [], "rigid_walls": [],
         "final": {"node_id": np.array([1, 2, 3]),
                   "xyz": np.array([[0.1234567890123456789, -1e-17, 3.0], [1.0, 2.0, -7.25], [1e6 / 3, 0.0, 0.5]]),
                   "tc": np.array([0, 7, 3]), "rc": np.array([0, 7, 0])},
         "wall_seconds": 2.5}
    d.update(over)
    return d


def make(**over):
    return solver.RunResult.from_native(native_result(**over), deck="plate.k",
                                        options={"skip_contact": False, "settle": "none"})


def test_energy_history_reads_back_in_both_layouts(tmp_path):
    r = make()
    solver.write_outputs(r, tmp_path / "out")
    csv, js = vv.read_curves(tmp_path / "out" / "energy.csv"), vv.read_curves(tmp_path / "out" / "energy.json")
    for curves in (csv, js):
        # 17 significant digits: every value reads back bit for bit.
        assert np.array_equal(curves["total_energy"].y, r.energies.total)
        assert np.array_equal(curves["kinetic_energy"].t, r.energies.time)
        assert np.array_equal(curves["hourglass_energy"].y, r.energies.hourglass)
        assert np.array_equal(curves["added_mass"].y, r.energies.added_mass)
    assert js.meta["initial_mass"] == 4.0
    assert js.meta["parts"]["1"]["internal_energy"] == 20.0
    assert js.meta["parts"]["1"]["hourglass_energy"] == pytest.approx(2.7)


def test_energy_ratio_only_where_defined():
    r = make()
    ratio = outputs.energy_channels(r)["energy_ratio"]
    # No external work: ratio = total / initial total = 1 + 0.04 t.
    assert ratio == pytest.approx(1 + 0.04 * r.energies.time, rel=1e-14)
    at_rest = native_result()
    at_rest["energies"] = dict(at_rest["energies"], total=np.linspace(0, 1, 11), external_work=np.linspace(0, 1, 11))
    assert "energy_ratio" not in outputs.energy_channels(solver.RunResult.from_native(at_rest))


def test_verification_table_is_that_of_rigkit_verify(tmp_path):
    r, _ = solver.verify_run(make())
    values = [row.value_percent for row in r.rows]
    # The closed forms of native_result: +4 %, 3 % of 100, 3/40 = 7.5 %;
    # part 1 holds most hourglass energy: 2.7 / 20 = 13.5 % (fails the 10 %);
    # added mass 0.02 / 4 = 0.5 %; part 1 0.015 / 3 = 0.5 %.
    assert values[0] == pytest.approx(4.0)
    assert values[1] == pytest.approx(3.0)
    assert values[2] == pytest.approx(7.5)
    assert values[3] == pytest.approx(13.5) and r.rows[3].passed is False
    assert values[4] == pytest.approx(0.5)
    assert values[5] == pytest.approx(0.5)
    assert r.rows[8].passed is True        # completed without a negative-volume report
    assert r.rows[7].passed is None        # shooting nodes: not assessed
    result = make()
    result.verification, _ = solver.verify_run(result)
    solver.write_outputs(result, tmp_path / "out")
    from_file = vv.verify_solution(tmp_path / "out" / "energy.json")
    report = json.loads((tmp_path / "out" / "run.json").read_text())
    assert [row["value_percent"] for row in report["verification"]["rows"]] == \
        pytest.approx([row.value_percent for row in from_file.rows], nan_ok=True)
    assert report["verification"]["passed"] is False is from_file.passed


def test_short_history_gives_no_table_but_a_reason():
    d = native_result()
    d["energies"] = {k: (np.asarray(v)[:1]) for k, v in d["energies"].items()}
    table, why = solver.verify_run(solver.RunResult.from_native(d))
    assert table is None and "1 sample" in why


def test_nodesin_reads_back_exactly_with_constraints(tmp_path):
    r = make()
    solver.write_outputs(r, tmp_path / "out")
    deck = rigkit.Deck.load(str(tmp_path / "out" / "nodesin.k"))
    assert deck.nodes.ids.tolist() == [1, 2, 3]
    assert np.array_equal(deck.nodes.xyz, r.final_xyz)
    # TC and RC are the last two fields of each *NODE line.
    lines = (tmp_path / "out" / "nodesin.k").read_text().splitlines()
    rows = [ln.split() for ln in lines[lines.index(next(x for x in lines if x.startswith("*NODE"))) + 1:-1]]
    assert [(int(f[-2]), int(f[-1])) for f in rows] == [(0, 0), (7, 7), (3, 0)]
    assert deck.check()["errors"] == 0


def test_report_lists_what_a_reader_needs(tmp_path):
    r = make()
    r.verification, r.verification_error = solver.verify_run(r)
    solver.write_outputs(r, tmp_path / "out")
    report = json.loads((tmp_path / "out" / "run.json").read_text())
    assert report["status"] == "completed" and report["cycles"] == 1234
    assert report["time_step"] == {"initial": 1e-3, "smallest": 8e-4, "controlling_element": 17}
    assert report["dynamic_relaxation"]["converged"] is False
    assert report["parts"][1]["formulation"] == "rigid"
    assert report["mass"] == {"total": 4.0, "added": pytest.approx(0.02)}
    assert "shells: one-point Belytschko-Tsay" in report["approximations"]
    assert set(report["outputs"]) >= {"energy.csv", "energy.json", "nodesin.k", "run.json", "run.txt"}
    text = (tmp_path / "out" / "run.txt").read_text()
    assert text.splitlines()[0] == "Contacts: run as the deck defines them."
    assert "Analysis Solution Verification Table" in text and "ballast" in text


def test_first_line_says_contacts_were_skipped():
    d = native_result(skipped=["*CONTACT_AUTOMATIC_SINGLE_SURFACE at main.k:12"])
    r = solver.RunResult.from_native(d, options={"skip_contact": True})
    first = solver.report_text(r).splitlines()[0]
    assert first.startswith("CONTACTS SKIPPED: 1 contact keyword(s)")
    assert solver.report_dict(r)["contacts_skipped"] is True


def test_rotating_accelerometer_frame():
    # N1 on a circle of radius R about the z axis with angle θ = ½ α t²;
    # N2 radially outward of N1, N3 ahead of it (tangential). In that frame
    # the acceleration of N1 is (-R ω², R α, 0) with ω = α t: the closed
    # form of circular motion, while its global components rotate.
    R, L, alpha = 2.0, 0.5, 3.0
    t = np.linspace(0, 2, 201)
    th, w = 0.5 * alpha * t**2, alpha * t
    radial, tangential = np.column_stack([np.cos(th), np.sin(th), 0 * t]), np.column_stack([-np.sin(th), np.cos(th), 0 * t])
    p1 = R * radial
    a1 = -R * w[:, None] ** 2 * radial + R * alpha * tangential
    def history(p, a):
        return {"time": t, "x": p[:, 0], "y": p[:, 1], "z": p[:, 2], "ax": a[:, 0], "ay": a[:, 1], "az": a[:, 2]}
    nodes = {1: history(p1, a1), 2: history(p1 + L * radial, 0 * a1), 3: history(p1 + L * radial + 0.3 * tangential, 0 * a1)}
    local = solver.local_history({"id": 9, "nodes": (1, 2, 3)}, nodes)
    # Only rounding separates the two (1e-12 relative to |a| ~ R α² t² <= 72).
    assert local["ax"] == pytest.approx(-R * w**2, abs=1e-12 * 72)
    assert local["ay"] == pytest.approx(np.full_like(t, R * alpha), abs=1e-12 * 72)
    assert local["az"] == pytest.approx(np.zeros_like(t), abs=1e-12 * 72)


def test_accelerometer_frame_uses_n3_only_for_the_plane():
    rot = solver.frames([0, 0, 0], [2, 0, 0], [1, 5, 0])[0]
    assert rot == pytest.approx(np.eye(3))
    with pytest.raises(ValueError, match="N3 lies on the line"):
        solver.frames([0, 0, 0], [1, 0, 0], [3, 0, 0])


def test_accelerometer_file_and_missing_nodes(tmp_path):
    t = np.linspace(0, 1, 3)
    h = lambda x, y: {"time": t, **{k: np.full(3, v) for k, v in zip(("x", "y", "z"), (x, y, 0.0))},
                      **{k: np.full(3, v) for k, v in (("vx", 0), ("vy", 0), ("vz", 0), ("ax", 1.0), ("ay", 2.0), ("az", 3.0))}}
    d = native_result(nodes=[{"node_id": 1, **h(0, 0)}, {"node_id": 2, **h(0, 1)}, {"node_id": 3, **h(-1, 0)}],
                      accelerometers=[{"id": 5, "nodes": (1, 2, 3)}, {"id": 6, "nodes": (1, 2, 99)}])
    r = solver.RunResult.from_native(d)
    solver.write_outputs(r, tmp_path / "out")
    acc = vv.read_curves(tmp_path / "out" / "histories" / "accelerometer_5.csv")
    # local x = global y, local y = -global x (N3 at -x), local z = global z.
    assert acc["ax"].y == pytest.approx([2.0] * 3) and acc["ay"].y == pytest.approx([-1.0] * 3)
    assert acc["az"].y == pytest.approx([3.0] * 3)
    assert (tmp_path / "out" / "histories" / "node_2.csv").exists()
    assert not (tmp_path / "out" / "histories" / "accelerometer_6.csv").exists()
    report = json.loads((tmp_path / "out" / "run.json").read_text())
    assert any("node(s) 99" in d["message"] for d in report["diagnostics"])


def test_rigid_wall_history(tmp_path):
    t = np.linspace(0, 1, 4)
    d = native_result(rigid_walls=[{"id": 3, "time": t, "normal_force": 9.81 * t, "fx": 0 * t, "fy": 0 * t,
                                    "fz": 9.81 * t}])
    solver.write_outputs(solver.RunResult.from_native(d), tmp_path / "out")
    wall = vv.read_curves(tmp_path / "out" / "histories" / "rigidwall_3.csv")
    assert np.array_equal(wall["normal_force"].y, 9.81 * t)


def test_failed_write_leaves_no_folder(tmp_path, monkeypatch):
    def broken(stage, result):
        stage.write_text("nodesin.k", "*KEYWORD\n")
        raise OSError("disk full")
    monkeypatch.setattr(outputs, "write_nodesin", broken)
    with pytest.raises(OSError, match="disk full"):
        solver.write_outputs(make(), tmp_path / "out")
    assert list(tmp_path.iterdir()) == []


def test_missing_deck_is_an_error_and_writes_nothing(tmp_path, capsys):
    from rigkit.cli import main

    code = main(["run", str(tmp_path / "nope.k"), "--out", str(tmp_path / "out")])
    assert code == 1 and "nope.k" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_existing_folder_files_are_replaced(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "energy.csv").write_text("old")
    (out / "mine.txt").write_text("kept")
    with Staging(out) as stage:
        stage.write_text("energy.csv", "new")
    assert (out / "energy.csv").read_text() == "new" and (out / "mine.txt").read_text() == "kept"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_progress_display_plain_text_at_tenths():
    import io

    from rigkit.cli.run import ProgressDisplay

    stream = io.StringIO()
    show = ProgressDisplay(stream)
    assert not show.tty
    show({"time": 0.0, "end_time": 1.0, "dt": 1e-3, "cycle": 0, "energy_ratio": 1.0, "relaxing": True,
          "relaxation_ratio": 0.5})
    for k in range(0, 101):
        assert show({"time": k / 100, "end_time": 1.0, "dt": 1e-3, "cycle": 10 * k, "energy_ratio": 1.0,
                     "relaxing": False}) is True
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("settling (dynamic relaxation)")
    # One line when the transient starts, then one per tenth (0.1 ... 1.0).
    assert len(lines) == 1 + 1 + 10
    assert "t 1/1" in lines[-1] and "energy ratio 1.0000" in lines[-1] and "left 0s" in lines[-1]


def test_nodesin_rounds_only_what_does_not_fit(tmp_path):
    # -1.2345678901234567e-305 needs 24 characters; the long field has 20,
    # which hold 13 significant digits: relative error <= 5e-13.
    wide = -1.2345678901234567e-305
    assert outputs.fit_long_field(0.12345678901234568) == 0.12345678901234568  # 19 characters: kept
    fitted = outputs.fit_long_field(wide)
    assert len(repr(fitted)) <= 20 and abs(fitted - wide) <= 5e-13 * abs(wide)
    d = native_result()
    d["final"] = dict(d["final"], xyz=np.array([[wide, 1.0, 2.0], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]))
    solver.write_outputs(solver.RunResult.from_native(d), tmp_path / "out")
    text = (tmp_path / "out" / "nodesin.k").read_text()
    assert "$ 1 coordinate(s) rounded" in text
    assert rigkit.Deck.load(str(tmp_path / "out" / "nodesin.k")).nodes.xyz[0, 0] == fitted


def test_failed_run_report_names_the_reason_and_negative_volume():
    d = native_result(status="failed", stop_reason="element 12 of part 1: negative volume at t = 0.5")
    r = solver.RunResult.from_native(d)
    assert outputs.negative_volumes(r) is True
    assert outputs.energy_meta(r)["negative_volumes"] is True
    text = solver.report_text(r)
    assert "failed (element 12 of part 1: negative volume at t = 0.5)" in text.splitlines()[1]
    # A run that did not complete proves nothing about negative volumes.
    assert outputs.negative_volumes(solver.RunResult.from_native(native_result(status="stopped"))) is None


def test_progress_display_redraws_one_line_on_a_terminal():
    import io

    from rigkit.cli.run import ProgressDisplay

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    stream = Terminal()
    show = ProgressDisplay(stream)
    show({"time": 0.5, "end_time": 1.0, "dt": 1e-3, "cycle": 500, "energy_ratio": 0.999, "relaxing": False})
    show.close()
    out = stream.getvalue()
    assert out.startswith("\r\x1b[K[############------------] t 0.5/1") and out.endswith("\n")
    assert out.count("\n") == 1


def test_progress_display_plain_text_speaks_up_during_long_relaxation(monkeypatch):
    import io

    from rigkit.cli import run as run_cli

    clock = [100.0]
    monkeypatch.setattr(run_cli.time, "monotonic", lambda: clock[0])
    stream = io.StringIO()
    show = run_cli.ProgressDisplay(stream)
    for k in range(1, 31):  # 30 calls 1 s apart, all in dynamic relaxation
        clock[0] += 1.0
        show({"time": k * 1e-3, "end_time": 1.0, "dt": 1e-4, "cycle": 200 * k, "energy_ratio": 1.0,
              "relaxing": True, "relaxation_ratio": 1.0 / k})
    # The first call, then one every QUIET_SECONDS = 10 s: at 11 s and 21 s.
    lines = stream.getvalue().splitlines()
    assert len(lines) == 3 and all(ln.startswith("settling (dynamic relaxation)") for ln in lines)
