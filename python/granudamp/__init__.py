"""granudamp from Python: cases, runs, studies and frames of a granular impact damper.

    import granudamp
    case = granudamp.load_case("cases/table1.json", set={"time.duration": 1.0})
    print(case.derived["alpha"], case.derived["time_step"])
    result = granudamp.run(case)
    print(result.rms_displacement, result.rms_ci_low, result.rms_ci_high)
    points, curves = granudamp.study("cases/fig5a.json", out="out/fig5a", jobs=2)

The same engine and messages as the command line (docs/python.md): a bad case raises
CaseError naming the file and key, a study caches its points in OUT/points and resumes
there, and the interpreter is free (the GIL released) while a simulation runs.
"""

import json
import os
import tempfile

import numpy

from . import _core

CaseError = _core.CaseError
SimulationError = _core.SimulationError

# The cases shipped with the source (table1.json, fig5a.json, ...).
CASES = _core.cases_directory

__all__ = ["CASES", "Case", "CaseError", "Result", "SimulationError", "load_case",
           "predict", "read_timeseries", "render", "run", "study"]


def _assignments(settings):
    """{"cavity.length": 0.06} as the command line's --set cavity.length=0.06."""
    return ["%s=%s" % (key, json.dumps(value)) for key, value in (settings or {}).items()]


def _document(path_or_dict):
    """(JSON text or "", the file's path or "", the name messages use)."""
    if isinstance(path_or_dict, dict):
        return json.dumps(path_or_dict), "", "<dict>"
    path = os.fspath(path_or_dict)
    return "", path, path


class Case:
    """A case: a document with --set style settings. load_case() validates it."""

    def __init__(self, path_or_dict, settings=None):
        self._text, self._path, self.source = _document(path_or_dict)
        self.settings = dict(settings or {})
        self._resolved = None

    def _args(self):
        return self._text, self._path, _assignments(self.settings), self.source

    def validate(self):
        """Checks every key at once; raises CaseError with the CLI's message. Returns self."""
        self._resolved = json.loads(_core.resolve(*self._args()))
        return self

    @property
    def derived(self):
        """What follows from the case: alpha, restitution, contact_time, time_step,
        placement_capacity, particle_count, mass_ratio, ... (as `granudamp validate`)."""
        if self._resolved is None:
            self.validate()
        return self._resolved["derived"]

    def to_dict(self):
        """The case with every default filled in (itself a valid case)."""
        if self._resolved is None:
            self.validate()
        return self._resolved["resolved"]

    def __repr__(self):
        return "Case(%r, set=%r)" % (self.source, self.settings)


def load_case(path_or_dict, set=None):  # noqa: A002 (the CLI's word)
    """A validated Case from a case file or a dict; `set` as --set KEY=VALUE."""
    return Case(path_or_dict, set).validate()


class Result:
    """A run's result.json: every key as an attribute (result.rms_displacement, ...), lists
    of numbers as numpy arrays, and the whole as result.json. result.timeseries is
    timeseries.csv as a numpy structured array (result.timeseries["x"] a column;
    numpy.save(path, result.timeseries) writes the .npy), None when the case turns it off.
    A free decay's result.decay holds its peaks' "t" and "amplitude" and the
    "equivalent_damping_ratio" against "ratio_amplitude" as arrays; a random drive's
    result.spectra is spectra.csv (f, the PSDs, H1's magnitude and phase, the coherence) as a
    structured array, None for other drives."""

    def __init__(self, document, timeseries=None, spectra=None):
        self.json = document
        for key, value in document.items():
            if key == "decay":  # the decay's peaks and ratios as arrays too
                value = {k: _array_or_value(v) for k, v in value.items()}
            setattr(self, key, _array_or_value(value))
        self.timeseries = timeseries
        self.spectra = spectra

    def __repr__(self):
        return "Result(rms_displacement=%r)" % self.json.get("rms_displacement")


def _array_or_value(value):
    if isinstance(value, list) and all(isinstance(v, (int, float)) for v in value):
        return numpy.asarray(value, dtype=float)
    return value


def read_spectra(run_dir):
    """DIR/spectra.csv of a random drive's run as a numpy structured array (None otherwise)."""
    path = os.path.join(os.fspath(run_dir), "spectra.csv")
    if not os.path.exists(path):
        return None
    return numpy.genfromtxt(path, delimiter=",", names=True)


def read_timeseries(run_dir):
    """DIR/timeseries.csv of a run as a numpy structured array (None when there is none)."""
    path = os.path.join(os.fspath(run_dir), "timeseries.csv")
    if not os.path.exists(path):
        return None
    return numpy.genfromtxt(path, delimiter=",", names=True)


def run(case, out=None, threads=1):
    """Runs a case (a Case, a path or a dict); with `out`, writes result.json, timeseries.csv
    (and the trajectory and frames the case asks for) there, as `granudamp run` does; without,
    the run's files go to a temporary folder that is removed."""
    if not isinstance(case, Case):
        case = Case(case)
    text, path, overrides, source = case._args()
    if out is None:
        with tempfile.TemporaryDirectory(prefix="granudamp-run-") as folder:
            return run(case, out=folder, threads=threads)
    document = json.loads(_core.run(text, path, overrides, source, os.fspath(out), threads))
    return Result(document, read_timeseries(out), read_spectra(out))


def study(path_or_dict, out, jobs=1, set=None):  # noqa: A002
    """Runs a study into `out` (its cache: a rerun resumes, as the CLI's). Returns (points,
    curves): the points as a list of dicts, ready for pandas.DataFrame, and report.json's
    curves, each with numpy arrays for its x, y and intervals."""
    text, path, source = _document(path_or_dict)
    report = json.loads(_core.study(text, path, _assignments(set), source, os.fspath(out), jobs))
    curves = []
    for curve in report["curves"]:
        curve = dict(curve)
        for key in ("x", "y", "y_ci_low", "y_ci_high", "peak_frequency"):
            if key in curve:
                curve[key] = numpy.asarray(curve[key], dtype=float)
        curves.append(curve)
    return report["points"], curves


def predict(characterization, structure, out, compare=None, set=None):  # noqa: A002
    """A structure's frequency response predicted from a damper's characterization, as
    `granudamp predict`: `characterization` the --out folder of a characterization study,
    `structure` a frequency_response study file, `compare` the --out folder of its coupled
    study. Returns (points, curves, comparison): as study's, and the comparison (None without
    `compare`)."""
    report = json.loads(_core.predict(os.fspath(characterization), os.fspath(structure),
                                      _assignments(set), os.fspath(out),
                                      os.fspath(compare) if compare else ""))
    curves = []
    for curve in report["curves"]:
        curve = dict(curve)
        for key in ("x", "y", "y_ci_low", "y_ci_high"):
            curve[key] = numpy.asarray(curve[key], dtype=float)
        curves.append(curve)
    return report["points"], curves, report.get("comparison")


def render(run_dir, out=None, view="perspective", width=640, height=360):
    """The frames of a run's trajectory. With `out`: writes frame_NNNN.png, the contact sheet
    and frames.json there and returns the frames' paths. Without: yields each frame as a
    numpy uint8 array of shape (height, width, 3)."""
    if out is not None:
        index = json.loads(_core.render_files(os.fspath(run_dir), os.fspath(out), view,
                                              width, height))
        return [os.path.join(os.fspath(out), f["file"]) for f in index["frames"]]
    # Rendered now (a bad run_dir raises here), read back one frame at a time; the folder
    # goes with the generator.
    folder = tempfile.TemporaryDirectory(prefix="granudamp-frames-")
    index = json.loads(_core.render_files(os.fspath(run_dir), folder.name, view, width, height))
    return _frames(folder, index)


def _frames(folder, index):
    with folder:
        for frame in index["frames"]:
            rows, columns, rgb = _core.read_rgb(os.path.join(folder.name, frame["file"]))
            yield numpy.frombuffer(rgb, dtype=numpy.uint8).reshape(rows, columns, 3)
