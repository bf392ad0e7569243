"""`import granudamp` as a user meets it: cases, a run, a study, frames (issue 18).

Run by ctest (label python) with PYTHONPATH at the build's python/ folder.
"""

import json
import os
import threading
import time

import numpy
import pytest

import granudamp

TABLE1 = os.path.join(granudamp.CASES, "table1.json")
# A short run of Table 1's 200 spheres: about a second.
SHORT = {"time.settle": 0.05, "time.duration": 0.2}


def test_load_case_gives_the_derived_values_and_the_resolved_case():
    case = granudamp.load_case(TABLE1, set=SHORT)
    derived = case.derived
    assert derived["particle_count"] == 200
    assert derived["alpha"] == pytest.approx(0.077)
    # Tsuji's alpha 0.077 is the restitution 0.9 of Table 1 (eq. 8), to 1e-3.
    assert derived["restitution"] == pytest.approx(0.9, abs=1e-3)
    assert 0 < derived["time_step"] <= derived["step_limit"]
    assert derived["placement_capacity"] >= 200
    resolved = case.to_dict()
    assert resolved["time"]["duration"] == 0.2
    assert resolved["primary"]["mass"] == 0.293
    # The resolved case is itself a valid case, and a dict loads like a file.
    again = granudamp.load_case(resolved)
    assert again.derived == derived


def test_bad_key_raises_case_error_naming_the_file_and_the_key():
    with pytest.raises(granudamp.CaseError) as error:
        granudamp.load_case(TABLE1, set={"cavity.lenght": 0.05})
    message = str(error.value)
    assert "table1.json" in message
    assert "cavity.lenght" in message and "did you mean 'cavity.length'" in message
    with pytest.raises(granudamp.CaseError, match="/primary/mass: must be > 0"):
        granudamp.load_case({"schema_version": 1, "primary": {"mass": -1}})
    assert issubclass(granudamp.CaseError, ValueError)


def test_run_returns_result_json_as_attributes_and_writes_it_with_out(tmp_path):
    case = granudamp.load_case(TABLE1, set=SHORT)
    result = granudamp.run(case, out=tmp_path / "run")
    written = json.loads((tmp_path / "run" / "result.json").read_text())
    assert result.json == written
    assert result.rms_displacement == written["rms_displacement"] > 0
    # 0.2 s hold too few periods for an interval: None, never a zero-width one that reads as exact.
    assert result.interval_batches < 2
    assert result.rms_ci_low is None and result.rms_ci_high is None and result.rms_ci_rel is None
    assert isinstance(result.measurement_window, numpy.ndarray)
    assert result.measurement_window[1] == pytest.approx(0.2)
    # The same bits as the command line's run of the same case (docs/results.md's hash).
    assert result.state_hash == "b2da2232e2460863"
    # Without out the run is the same (its files in a folder that is removed).
    assert granudamp.run(case).state_hash == result.state_hash


def test_run_gives_the_time_series_as_arrays_that_agree_with_result_json(tmp_path):
    result = granudamp.run(granudamp.load_case(TABLE1, set=SHORT), out=tmp_path)
    series = result.timeseries
    assert series.dtype.names == ("t", "x", "v", "u", "force", "power", "bed_kinetic",
                                  "floor_contacts", "wall_work", "drive_force")
    assert series["t"][0] == 0 and series["t"][-1] == pytest.approx(0.2)
    start, end = result.measurement_window
    window = series[(series["t"] > start + 1e-12) & (series["t"] <= end + 1e-12)]
    # 48 rows a period: the window's r.m.s. within 1.5% of every step's over one period.
    assert numpy.sqrt(numpy.mean(window["x"] ** 2)) == pytest.approx(
        result.rms_displacement, rel=0.015)
    assert series["wall_work"][-1] == pytest.approx(result.energy["wall_work"], rel=1e-8)
    numpy.save(tmp_path / "series.npy", series)
    assert (numpy.load(tmp_path / "series.npy") == series).all()


def test_a_run_leaves_the_interpreter_free():
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    ticker = threading.Thread(target=tick)
    ticker.start()
    started = time.monotonic()
    granudamp.run(granudamp.load_case(TABLE1, set=SHORT))
    ended = time.monotonic()
    stop.set()
    ticker.join()
    during = [t for t in ticks if started < t < ended]
    # About one tick each 10 ms while the simulation ran: the GIL was not held.
    assert len(during) >= 0.3 * (ended - started) / 0.01


def two_point_study():
    return {
        "schema_version": 1,
        "kind": "frequency_response",
        "title": "two points",
        "base": TABLE1,
        "set": {"particles.count": 20, "time.settle": 0.05},
        "x": {"key": "excitation.frequency", "values": [11.0, 12.0]},
        "steady_state": {"max_time": 0.5, "starts": 1},
        "curves": [{"label": "20 spheres", "set": {}}],
    }


def test_study_returns_points_and_curves_and_resumes_from_its_cache(tmp_path):
    out = tmp_path / "study"
    points, curves = granudamp.study(two_point_study(), out=out, jobs=2)
    assert [p["excitation.frequency"] for p in points] == [11.0, 12.0]
    assert all(p["rms_ci_low"] <= p["rms_displacement"] <= p["rms_ci_high"] for p in points)
    assert len(curves) == 1
    assert list(curves[0]["x"]) == [11.0, 12.0]
    assert list(curves[0]["y"]) == [p["rms_displacement"] for p in points]
    assert (out / "report.json").exists() and (out / "points.csv").exists()
    # Again into the same folder: every point from the cache, the same numbers.
    again, _ = granudamp.study(two_point_study(), out=out, jobs=1)
    assert [p["rms_displacement"] for p in again] == [p["rms_displacement"] for p in points]
    summary = json.loads((out / "report.json").read_text())["summary"]
    assert (summary["ran"], summary["reused"]) == (0, 2)


def test_a_bad_study_writes_nothing(tmp_path):
    study = two_point_study()
    study["x"]["key"] = "excitation.frequencyy"
    with pytest.raises(granudamp.CaseError, match="excitation.frequencyy"):
        granudamp.study(study, out=tmp_path / "bad")
    assert not (tmp_path / "bad").exists()


def test_render_yields_frames_as_arrays_and_writes_files(tmp_path):
    case = granudamp.load_case(TABLE1, set=dict(SHORT, **{
        "output.trajectory.enabled": True, "output.trajectory.frames_per_period": 8,
        "output.trajectory.periods": 0.5}))
    granudamp.run(case, out=tmp_path / "run")
    frames = list(granudamp.render(tmp_path / "run", view="side", width=160, height=120))
    assert len(frames) == 4
    for frame in frames:
        assert frame.shape == (120, 160, 3) and frame.dtype == numpy.uint8
    # The top-left corner is the renderer's clear colour (0.97, 0.97, 0.96), and a tenth or
    # more of the frame is the cavity and its spheres.
    background = [247, 247, 245]
    assert frames[0][0, 0].tolist() == background
    assert (frames[0] != background).any(axis=2).mean() > 0.1
    paths = granudamp.render(tmp_path / "run", out=tmp_path / "frames", view="side",
                             width=160, height=120)
    assert [os.path.basename(p) for p in paths][:2] == ["frame_0000.png", "frame_0001.png"]
    assert all(os.path.exists(p) for p in paths)
    with pytest.raises(granudamp.CaseError, match="view"):
        granudamp.render(tmp_path / "run", view="front")
    with pytest.raises(granudamp.CaseError):
        granudamp.render(tmp_path / "no-run")


def test_a_free_decay_gives_its_peaks_and_damping_as_arrays():
    case = {"primary": {"initial_displacement": 0.01}, "excitation": {"mode": "free"},
            "particles": {"count": 0}, "time": {"settle": 0.0, "duration": 3.0}}
    result = granudamp.run(case)
    zeta = 0.116 / (2.0 * (1602.7 * 0.293) ** 0.5)
    ratios = result.decay["equivalent_damping_ratio"]
    assert isinstance(ratios, numpy.ndarray) and len(ratios) >= 30
    assert numpy.all(numpy.abs(ratios / zeta - 1.0) < 0.005)
    assert len(result.decay["t"]) == len(result.decay["amplitude"]) == len(ratios) + 1
    assert result.spectra is None


def test_a_random_drive_gives_its_spectra_as_arrays(tmp_path):
    case = {"excitation": {"signal": "random",
                           "random": {"acceleration_psd": 0.5, "f_low": 5.0, "f_high": 30.0,
                                      "segment": 1.0}},
            "particles": {"count": 0}, "time": {"settle": 0.0, "duration": 8.0}}
    result = granudamp.run(case, out=tmp_path)
    assert (tmp_path / "spectra.csv").exists() and (tmp_path / "transfer.png").exists()
    band = (result.spectra["f"] >= 6.0) & (result.spectra["f"] <= 29.0)
    assert band.sum() >= 20
    # Far above resonance the base drive's x / u is the bare oscillator's |H|, to 10% with 1 s
    # segments (the resonance's 5 s memory leaks into them; verify_drives checks H1 closely).
    f = result.spectra["f"][band]
    w = 2.0 * numpy.pi * f
    h = numpy.abs((1602.7 + 0.116j * w) / (1602.7 - 0.293 * w ** 2 + 0.116j * w))
    far = f > 18.0
    assert numpy.all(numpy.abs(result.spectra["h1_magnitude"][band][far] / h[far] - 1.0) < 0.1)
    assert result.random["band"] == [5.0, 30.0]


def test_predict_gives_a_structures_response_from_a_characterization(tmp_path):
    characterization = {
        "kind": "characterization", "base": TABLE1,
        "set": {"particles.count": 20, "time.settle": 0.1},
        "x": {"key": "excitation.frequency", "values": [8.0, 9.0]},
        "accelerations": [0.5, 2.0],
        "steady_state": {"max_time": 1.0, "starts": 1}}
    points, _ = granudamp.study(characterization, out=tmp_path / "map", jobs=2)
    assert all(p["effective_mass_ci_low"] <= p["effective_mass"] <= p["effective_mass_ci_high"]
               for p in points)
    structure = tmp_path / "structure.json"
    structure.write_text(json.dumps({
        "kind": "frequency_response", "base": TABLE1,
        "set": {"particles.count": 20, "excitation.amplitude": 0.002},
        "x": {"key": "excitation.frequency", "values": [8.0, 9.0]}}))
    predicted, curves, comparison = granudamp.predict(tmp_path / "map", structure,
                                                      out=tmp_path / "predicted")
    assert comparison is None
    assert [p["excitation.frequency"] for p in predicted] == [8.0, 9.0]
    assert list(curves[0]["y"]) == [p["rms_displacement"] for p in predicted]
